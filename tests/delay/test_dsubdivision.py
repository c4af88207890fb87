"""The D-subdivision of two gains of a delay equation: Hayes' plane, the delayed
oscillator's straight lines (Stépán's chart), counts against the spectral collocation
oracle, the executor, refusals."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import sympy as sp

import symstab
from symstab.numeric.spectral import spectral_roots


def _hayes_stable(a: float, b: float) -> bool | None:
    """Hayes (1950) for λ + a + b e^{−λ}: a > −1, a + b > 0, b < √(a² + ω²) with ω ∈ (0, π)
    the root of ω = −a tan ω; None within 0.05 of the boundary."""
    from scipy.optimize import brentq

    if a <= -1 or a + b <= 0:
        return None if abs(a + 1) < 0.05 or abs(a + b) < 0.05 else False
    if a == 0:
        w = np.pi / 2
    else:
        w = brentq(lambda w: w * np.cos(w) + a * np.sin(w), 1e-9 if a < 0 else np.pi / 2,
                   np.pi - 1e-12)
    bound = np.hypot(a, w)
    return None if abs(b - bound) < 0.05 else bool(b < bound)


def test_hayes_plane():
    pytest.importorskip("scipy")
    r = symstab.region("s + a + b exp(-s)", "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
                       resolution=200)
    assert sorted(c.right for c in r.cells) == [0, 1, 2]
    assert r.lines[0].omega == 0 and (r.lines[0].alpha, r.lines[0].beta) == (1.0, 1.0)
    rng = np.random.default_rng(1)
    checked = 0
    for a, b in rng.uniform(-3, 3, size=(200, 2)):
        expected = _hayes_stable(float(a), float(b))
        got = r.right_at(a, b)
        if expected is None or got is None:
            continue
        assert (got == 0) == expected, (a, b, got)
        checked += 1
    assert checked > 150


def test_the_delayed_oscillator_has_straight_lines_at_k_pi():
    # λ² + a + b e^{−λ}: at ω = kπ the whole line a + (−1)^k b = (kπ)² crosses
    r = symstab.region("s^2 + a + b exp(-s)", "s", ("a", "b"), bounds=((-5, 40), (-20, 20)))
    singular = [ln for ln in r.lines if ln.omega > 0]
    assert [round(ln.omega / np.pi, 9) for ln in singular][:4] == [1, 2, 3, 4]
    for k, ln in enumerate(singular, start=1):
        assert abs(ln.alpha - 1) < 1e-12 and abs(ln.beta - (-1) ** k) < 1e-12
        assert abs(ln.gamma + (k * np.pi) ** 2) < 1e-9
    # the two stable triangles of the chart (Stépán 1989, Fig. 2.5)
    assert r.right_at(5, -2) == 0 and r.right_at(25, 5) == 0 and r.right_at(25, -5) == 2


def _oracle(text: str, a: float, b: float) -> int:
    s = sp.Symbol("s")
    q = symstab.as_quasi_polynomial(text, "s", at={"a": sp.Rational(a), "b": sp.Rational(b)})
    terms = [(float(t), [float(c) for c in cs]) for t, cs in q.terms]
    del s
    return int(np.sum(spectral_roots(terms, 60).real > 1e-7))


@pytest.mark.parametrize("text", ["s^2 + a s + 1 + b exp(-s)",
                                  "s^2 + 0.3 s + a + b s exp(-2 s)",
                                  "s^3 + 2 s^2 + a s + 1 + b exp(-s/2) + 0.2 exp(-3 s)"])
def test_cells_agree_with_the_spectral_roots(text):
    r = symstab.region(text, "s", ("a", "b"), bounds=((-4, 4), (-4, 4)), resolution=150)
    for cell in r.cells:
        x, y = (float(v) for v in cell.sample)
        assert _oracle(text, x, y) == cell.right, (text, cell)


def test_an_executor_gives_the_same_cells():
    text = "s^2 + a s + 1 + b exp(-s)"
    plain = symstab.region(text, "s", ("a", "b"), bounds=((-4, 4), (-4, 4)), resolution=100)
    with ThreadPoolExecutor(2) as pool:
        pooled = symstab.region(text, "s", ("a", "b"), bounds=((-4, 4), (-4, 4)),
                                resolution=100, executor=pool)
    assert pooled.cells == plain.cells


@pytest.mark.slow
def test_a_process_pool_runs_the_cells():
    from concurrent.futures import ProcessPoolExecutor

    text = "s + a + b exp(-s)"
    plain = symstab.region(text, "s", ("a", "b"), bounds=((-3, 3), (-3, 3)), resolution=60)
    with ProcessPoolExecutor(2) as pool:
        pooled = symstab.region(text, "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
                                resolution=60, executor=pool)
    assert pooled.cells == plain.cells


def test_renderings():
    r = symstab.region("s + a + b exp(-s)", "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
                       resolution=60)
    text = str(r)
    assert "crossing line 1·a + 1·b + 0 = 0 (λ = 0 a root)" in text and "stable" in text
    assert "\\toprule" in r.to_latex()
    d = r.to_dict()
    assert d["type"] == "DSubdivision" and {c["right"] for c in d["cells"]} == {0, 1, 2}


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"param": ("a", "a")}, "different"),
    ({"param": ("a", "b"), "bounds": ((1, 0), (0, 1))}, "lo < hi"),
    ({"param": ("a", "b"), "resolution": 5}, "at least 20"),
    ({"param": ("a", "b"), "executor": 3}, "Executor"),
    ({"param": "a", "resolution": 50}, "two parameters"),
])
def test_refusals(kwargs, message):
    with pytest.raises(symstab.InputError, match=message):
        symstab.region("s + a + b exp(-s)", "s", **kwargs)


def test_one_combination_and_products_are_refused():
    with pytest.raises(symstab.InputError, match="one combination"):
        symstab.region("s + a + b + exp(-s)", "s", ("a", "b"))
    with pytest.raises(symstab.InputError, match="nonlinearly"):
        symstab.region("s + a b + exp(-s)", "s", ("a", "b"))
    with pytest.raises(symstab.InputError, match="exact"):
        symstab.region("s^2 + a s + b", "s", ("a", "b"), resolution=50)


# -- the (gain, delay) plane ---------------------------------------------------------------
def _first_order_stable(K: float, tau: float, a: float = 1.0) -> bool | None:
    """λ + a + K e^{−λτ} (a > 0): stable iff K > −a and (K ≤ a or
    τ < arccos(−a/K)/√(K² − a²)); None within 0.03 of the boundary."""
    if abs(K + a) < 0.03:
        return None
    if K < -a:
        return False
    if K <= a:
        return None if K > a - 0.03 else True
    bound = np.arccos(-a / K) / np.sqrt(K * K - a * a)
    return None if abs(tau - bound) < 0.03 else bool(tau < bound)


def test_the_gain_delay_plane_of_a_first_order_loop():
    r = symstab.region("s + 1 + K exp(-s tau)", "s", ("K", "tau"), bounds=((-3, 3), (0, 3)),
                       resolution=200)
    assert r.kind == "gain-delay" and r.lines[0].omega == 0
    rng = np.random.default_rng(2)
    checked = 0
    for K, tau in zip(rng.uniform(-3, 3, 300), rng.uniform(0, 3, 300), strict=True):
        expected, got = _first_order_stable(K, tau), r.right_at(K, tau)
        if expected is None or got is None:
            continue
        assert (got == 0) == expected, (K, tau, got)
        checked += 1
    assert checked > 200


@pytest.mark.parametrize("a,text", [(np.pi, "pi"), (np.sqrt(2), "sqrt(2)"),
                                    (np.e - 1, "exp(1) - 1")])
def test_the_gain_delay_plane_with_an_irrational_coefficient(a, text):
    """Issue 25: the (K, τ) plane takes exact constants as coefficients (the gains per
    frequency come from ball evaluation; the cells from the certified count)."""
    r = symstab.region(f"s + {text} + K exp(-s tau)", "s", ("K", "tau"),
                       bounds=((-6, 6), (0, 3)), resolution=160)
    assert abs(r.lines[0].gamma / r.lines[0].alpha - a) < 1e-12  # the line K = −a
    rng = np.random.default_rng(5)
    checked = 0
    for K, tau in zip(rng.uniform(-6, 6, 300), rng.uniform(0, 3, 300), strict=True):
        expected, got = _first_order_stable(K, tau, a), r.right_at(K, tau)
        if expected is None or got is None:
            continue
        assert (got == 0) == expected, (K, tau, got)
        checked += 1
    assert checked > 200


@pytest.mark.parametrize("text,r", [("sqrt(2)", np.sqrt(2)), ("pi", np.pi)])
def test_the_gain_delay_plane_with_an_irrational_multiple_of_the_delay(text, r):
    """e^{−rλτ} with r = √2 or π: the plane of λ + 1 + K e^{−λτ'} with τ' = rτ."""
    R = symstab.region(f"s + 1 + K exp(-{text} s tau)", "s", ("K", "tau"),
                       bounds=((-3, 3), (0, 3)), resolution=160)
    rng = np.random.default_rng(4)
    checked = 0
    for K, tau in zip(rng.uniform(-3, 3, 300), rng.uniform(0, 3, 300), strict=True):
        expected, got = _first_order_stable(K, r * tau), R.right_at(K, tau)
        if expected is None or got is None:
            continue
        assert (got == 0) == expected, (K, tau, got)
        checked += 1
    assert checked > 200
    assert str(R.split[-1]) == f"{text}*tau"


def test_a_second_order_gain_delay_plane_with_constants_against_spectral_roots():
    r = symstab.region("s^2 + pi/4 s + sqrt(2) + K exp(-s tau)", "s", ("K", "tau"),
                       bounds=((-2, 3), (0, 6)), resolution=150)
    checked = 0
    for cell in r.cells:
        if cell.area < 0.01:
            continue
        K, tau = (float(v) for v in cell.sample)
        terms = [(0.0, [1.0, np.pi / 4, np.sqrt(2)]), (tau, [K])]
        assert int(np.sum(spectral_roots(terms, 80).real > 1e-7)) == cell.right, (K, tau)
        checked += 1
    assert checked >= 4


def test_the_stability_lobes_of_regenerative_chatter():
    """m x'' + c x' + k x = −w (x(t) − x(t − τ)) (Tobias; Tlusty; Altintas 2012, §3.2):
    the lobes' lowest points are the absolute limit w_lim = −1/(2 min Re G(iω)), which
    for G = 1/(k(1 − r² + 2iζr)) is 2kζ(1 + ζ)."""
    zeta, k = sp.Rational(1, 20), 1
    r = symstab.region(f"s^2 + {2 * zeta} s + {k} + w (1 - exp(-s tau))", "s", ("w", "tau"),
                       bounds=((0, 0.6), (0.5, 40)), resolution=300)
    w_lim = float(2 * k * zeta * (1 + zeta))
    _, w, tau = r.curve
    finite = np.isfinite(w)
    assert abs(np.min(w[finite]) - w_lim) < 1e-3 * w_lim
    # below the limit stable at every spindle period, above it unstable inside a lobe
    for t in np.linspace(1, 39, 40):
        assert r.right_at(0.97 * w_lim, t) == 0
    lowest = tau[finite][np.argsort(w[finite])[:1]][0]
    assert r.right_at(1.5 * w_lim, lowest) == 2
    for cell in r.cells:
        x, y = (float(v) for v in cell.sample)
        if cell.area > 0.01:
            assert _oracle_gain_delay(x, y, float(2 * zeta)) == cell.right


def _oracle_gain_delay(w: float, tau: float, c: float) -> int:
    terms = [(0.0, [1.0, c, 1.0 + w]), (tau, [-w])]
    return int(np.sum(spectral_roots(terms, 80).real > 1e-7))


def test_the_gain_delay_plane_refuses_what_it_cannot_draw():
    with pytest.raises(symstab.InputError, match="one delay"):
        symstab.region("s + 1 + K exp(-s tau) + exp(-2 s tau)", "s", ("K", "tau"))
    with pytest.raises(symstab.InputError, match="gain first"):
        symstab.region("s + 1 + K exp(-s tau)", "s", ("tau", "K"))
    with pytest.raises(symstab.InputError, match=">= 0"):
        symstab.region("s + 1 + K exp(-s tau)", "s", ("K", "tau"), bounds=((0, 1), (-1, 1)))


@pytest.mark.parametrize("text,params", [("s + a + 10^400 b exp(-s)", ("a", "b")),
                                         ("s + 10^400 + K exp(-s tau)", ("K", "tau")),
                                         ("s + 1 + K exp(-1e-400 s tau)", ("K", "tau"))])
def test_the_planes_refuse_numbers_beyond_double_range(text, params):
    """A coefficient or delay multiple past 2^±1000 is an InputError (was OverflowError
    and a divide-by-zero grid): the curves are drawn in floats."""
    with pytest.raises(symstab.InputError, match="beyond"):
        symstab.region(text, "s", params)


def _oracle_at(text: str, K: float, tau: float) -> tuple[int, float]:
    """Right-half-plane roots of f at (K, τ) by collocation, and the distance of the
    rightmost root from the axis (the oracle is trusted only away from it)."""
    q = symstab.as_quasi_polynomial(text, "s", at={"K": sp.Rational(K), "tau": sp.Rational(tau)},
                                    constants=True, neutral=True)
    terms = [(float(t), [float(c) for c in cs]) for t, cs in q.terms]
    ev = spectral_roots(terms, 80)
    return int(np.sum(ev.real > 0)), float(np.min(np.abs(ev.real[:6])))


@pytest.mark.parametrize("text", [
    "s + 1 + 0.5 exp(-pi s) + K exp(-s tau)",              # an irrational second delay
    "s^2 + 0.5 s + 1 + 0.4 exp(-s) + K s exp(-s tau)",
    "s + 1 + K exp(-s tau) + 0.5 K exp(-s (tau + 1))",      # delays τ and τ + 1
    "s + 1 + 0.3 s exp(-s) + K exp(-s tau)",                # neutral in the fixed delay
])
def test_the_gain_delay_plane_with_a_second_independent_delay(text):
    """Cells and random points against collocation: a fixed delay h sits in the parts
    A0, A1, B0, B1 of f = A0 + A1 e^{−λτ} + K (B0 + B1 e^{−λτ}) as e^{−λh}."""
    r = symstab.region(text, "s", ("K", "tau"), bounds=((-3, 3), (0, 4)), resolution=150)
    for cell in r.cells:
        if cell.area < 0.005:
            continue
        K, tau = (float(v) for v in cell.sample)
        assert _oracle_at(text, K, tau)[0] == cell.right, (text, cell)
    rng = np.random.default_rng(7)
    checked = 0
    for K, tau in zip(rng.uniform(-3, 3, 60), rng.uniform(0.05, 4, 60), strict=True):
        K, tau = round(K, 3), round(tau, 3)
        right, gap = _oracle_at(text, K, tau)
        got = r.right_at(K, tau)
        if gap < 1e-3 or got is None:
            continue
        assert got == right, (text, K, tau)
        checked += 1
    assert checked > 40


def test_a_fixed_delay_added_to_tau_shifts_the_plane():
    """s + 2 + K e^{−λ(τ + 1)} is the plane of s + 2 + K e^{−λτ'} moved down by 1."""
    shifted = symstab.region("s + 2 + K exp(-s (tau + 1))", "s", ("K", "tau"),
                             bounds=((-4, 4), (0, 3)), resolution=150)
    plain = symstab.region("s + 2 + K exp(-s tau)", "s", ("K", "tau"),
                           bounds=((-4, 4), (0, 4)), resolution=150)
    rng = np.random.default_rng(3)
    checked = 0
    for K, tau in zip(rng.uniform(-4, 4, 300), rng.uniform(0, 3, 300), strict=True):
        a, b = shifted.right_at(K, tau), plain.right_at(K, tau + 1)
        if a is None or b is None:
            continue
        assert a == b, (K, tau)
        checked += 1
    assert checked > 250
    assert "exp(-s)" in str(shifted.split[3]) and shifted.split[1] == 0  # B1 = e^{−λ}


def test_a_parameter_in_delay_intervals_names_the_plane_that_answers():
    """The issue's first example: delay_intervals with a free coefficient refuses, and the
    call it names gives the (a, τ) plane (Hayes: λ + a + e^{−λτ} is stable for every τ
    when a ≥ 1, for no τ when a ≤ −1)."""
    with pytest.raises(symstab.InputError, match=r"region\(f, var, \('a', 'tau'\)\)"):
        symstab.delay_intervals("s + a + exp(-s tau)", "tau", "s", tau_max=5)
    r = symstab.region("s + a + exp(-s tau)", "s", ("a", "tau"), bounds=((-2, 3), (0, 5)),
                       resolution=120)
    assert r.right_at(2, 4) == 0 and r.right_at(-1.5, 1) == 1
    assert r.right_at(0.5, 0.5) == 0 and r.right_at(0.5, 4.5) == 2


def _tau_star(a: float) -> float:
    """λ + a + e^{−λτ}, |a| < 1: the first crossing delay arccos(−a)/√(1 − a²)."""
    return float(np.arccos(-a) / np.sqrt(1 - a * a))


def test_the_gain_on_the_undelayed_part_closes_the_fold():
    """(a, τ) plane of λ + a + e^{−λτ}: the two gain branches a = ±√(1 − ω²) meet at
    ω = 1, a = 0.  The drawn curve had a gap there, the stable cell leaked into the
    unstable one, and (0.5, 4.5) — two roots right — read as stable."""
    r = symstab.region("s + a + exp(-s tau)", "s", ("a", "tau"), bounds=((-2, 3), (0, 5)),
                       resolution=120)
    assert sorted(c.right for c in r.cells) == [0, 1, 2]
    assert r.right_at(0.5, 4.5) == 2 and r.right_at(0, 1) == 0 and r.right_at(0, 2) == 2
    rng = np.random.default_rng(2)
    checked = 0
    for a, tau in zip(rng.uniform(-2, 3, 400), rng.uniform(0, 5, 400), strict=True):
        if a <= -1:
            want = 1 if abs(a + 1) > 0.03 else None
        elif a >= 1:
            want = 0
        else:
            star = _tau_star(a)
            want = None if abs(tau - star) < 0.05 else (0 if tau < star else None)
            if tau > star + 0.05 and tau < 2 * np.pi / np.sqrt(1 - a * a) + star - 0.05:
                want = 2  # before the second crossing of the same frequency
        got = r.right_at(a, tau)
        if want is None or got is None:
            continue
        assert got == want, (a, tau, got)
        checked += 1
    assert checked > 300


def test_a_gap_in_the_curves_is_an_error_not_a_merged_cell(monkeypatch):
    """The safeguard behind every plane: each cell's count is confirmed at a probe far
    across it.  With the fold points removed the gap reopens, and the probe refuses."""
    from symstab.delay import dsubdivision

    monkeypatch.setattr(dsubdivision, "_folds", lambda polys, w: np.array([]))
    with pytest.raises(symstab.PrecisionError, match="leave a gap"):
        symstab.region("s + a + exp(-s tau)", "s", ("a", "tau"), bounds=((-2, 3), (0, 5)),
                       resolution=120)
