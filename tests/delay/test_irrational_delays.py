"""Irrational delays (τ = π, √2, log 2, …): enclosed in balls at the working precision of
the certified count, never rounded to a rational; verdicts against the closed-form
thresholds and the spectral collocation oracle."""

import math

import numpy as np
import pytest
import sympy as sp

import symstab
from symstab.numeric.intervals import backend
from symstab.numeric.spectral import spectral_roots


@pytest.mark.parametrize(("text", "tau", "stable"), [
    # λ + e^{−λτ}: stable iff τ < π/2
    ("s + exp(-sqrt(2) s)", math.sqrt(2), True),
    ("s + exp(-pi s)", math.pi, False),
    ("s + exp(-2 log(2) s)", 2 * math.log(2), True),
    ("s + exp(-s pi/3)", math.pi / 3, True),
    ("s + exp(-s (pi/2 + 1/1000))", math.pi / 2 + 1e-3, False),
    ("s + exp(-s (pi/2 - 1/1000))", math.pi / 2 - 1e-3, True),
    # λ + 1 + 2e^{−λτ}: stable iff τ < (2π/3)/√3 = 1.2092
    ("s + 1 + 2 exp(-s/sqrt(2))", 1 / math.sqrt(2), True),
    ("s + 1 + 2 exp(-sqrt(2) s)", math.sqrt(2), False),
    ("s + 1 + 2 exp(-s pi/e)", math.pi / math.e, True),
])
@pytest.mark.parametrize("use_flint", [None, False])
def test_irrational_delays_against_the_thresholds(text, tau, stable, use_flint):
    m = symstab.mikhailov(text, use_flint=use_flint)
    assert (m.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE) is stable
    q = symstab.as_quasi_polynomial(text)
    terms = [(float(t), [float(c) for c in cs]) for t, cs in q.terms]
    assert abs(terms[1][0] - tau) < 1e-12
    assert bool(np.max(spectral_roots(terms, 60).real) < 0) is stable


def test_the_critical_delay_itself_is_reported_not_guessed():
    with pytest.raises(symstab.PrecisionError, match="imaginary axis"):
        symstab.mikhailov("s + exp(-s pi/2)")


def test_roots_are_verified_with_an_irrational_delay():
    r = symstab.roots("s + exp(-pi s)", count=2, dps=30)
    assert r.verified
    z = complex(r.roots[0])
    assert abs(z + np.exp(-np.pi * z)) < 1e-12 and z.real > 0


def test_balls_of_constants_hold_the_value():
    import sympy as sp

    for use_flint in (None, False):
        with backend(200, use_flint) as B:
            for e in (sp.pi, sp.sqrt(2), sp.log(2), sp.E ** sp.Rational(1, 3),
                      sp.pi / sp.E + sp.sqrt(3), sp.sin(1)):
                lo, hi = B.exact_bounds(B.constant(e))
                assert lo <= sp.Rational(sp.N(e, 80)) + sp.Rational(1, 10**70) and \
                    sp.Rational(sp.N(e, 80)) - sp.Rational(1, 10**70) <= hi
                assert hi - lo < sp.Rational(1, 10**50)


@pytest.mark.parametrize(("text", "match"), [
    ("s + exp(-s gamma(2))", "not a polynomial|symbols|numeric"),
    ("s + log(0)", "logarithm"),
    ("s + exp(s log(2))", "neutral|advanced|constant"),
])
def test_bad_constants_are_refused(text, match):
    with pytest.raises(symstab.SymstabError, match=match):
        symstab.mikhailov(text)


def test_where_rational_delays_are_needed_the_refusal_says_so():
    with pytest.raises(symstab.InputError, match="rational multiples of one symbol"):
        symstab.delay_intervals("s + 1 + exp(-s tau) + 0.5 exp(-pi s)", "tau", "s")
    with pytest.raises(symstab.InputError, match="rational"):
        symstab.nyquist("exp(-pi s)/(s + 1)")


def test_stability_takes_delay_equations():
    assert symstab.stability("s + exp(-sqrt(2) s)") is symstab.Verdict.ASYMPTOTICALLY_STABLE
    assert symstab.stability("s + exp(-pi s)") is symstab.Verdict.UNSTABLE
    assert symstab.stability("s + 2 + 0 exp(-s)") is symstab.Verdict.ASYMPTOTICALLY_STABLE
    with pytest.raises(symstab.InputError, match="delay_intervals"):
        symstab.stability("s + exp(-s tau)")
    with pytest.raises(symstab.InputError, match="continuous-time"):
        symstab.stability("s + exp(-s)", sense="discrete")


# ---- the region in one parameter at an irrational delay ----------------------------
# the crossing frequencies are roots of Im A(iω)·conj B(iω), an exponential polynomial
# with irrational frequencies: it may vanish at rationals of small denominator (ω cos πω
# at ω = 1/2), which the bisection's split points avoid (a large prime in their
# denominators); the counts between crossings are the certified ones


def test_the_textbook_region_at_delay_pi():
    """λ + a e^{−πλ}: stable iff 0 < a < π/(2τ) = 1/2, roots crossing at ω = k + 1/2
    (rational: the exponential polynomial ω cos πω vanishes there exactly) at the values
    a = ±(k + 1/2)."""
    r = symstab.region("s + a exp(-pi s)", "s", "a", bounds=(-5, 5))
    (lo, hi), = r.stable
    assert lo == 0.0 and abs(hi - 0.5) < 1e-15
    for c in r.ends:
        if c.omega:
            k = round(c.omega - 0.5)
            assert c.omega_bounds[0] <= k + 0.5 <= c.omega_bounds[1]
            assert c.bounds[0] <= (-1) ** k * (k + 0.5) <= c.bounds[1]
    assert [n for *_, n in r.intervals] == [5, 3, 1, 0, 2, 4, 6]


def test_a_crossing_value_at_delay_pi_to_fifty_digits():
    """λ + a + e^{−πλ} crosses at iω with ω = sin πω, a = −cos πω (Hayes' boundary at
    τ = π, b = 1): the certified crossing value against mpmath at 50 digits."""
    import mpmath

    r = symstab.region("s + a + exp(-pi s)", "s", "a", bounds=(-5, 5))
    mpmath.mp.dps = 60
    w = mpmath.findroot(lambda x: x - mpmath.sin(mpmath.pi * x), 0.74)
    exact = -mpmath.cos(mpmath.pi * w)
    c, = [c for c in r.ends if c.omega]
    assert abs(mpmath.mpf(str(c.evalf(50))) - exact) < mpmath.mpf(10) ** -48
    assert r.stable[0][0] == pytest.approx(float(exact), abs=1e-15)
    mpmath.mp.dps = 15


@pytest.mark.parametrize(("text", "delay", "window"), [
    ("s + 1 + a exp(-sqrt(2) s)", math.sqrt(2), (-5, 5)),
    ("s^2 + s + 2 + a exp(-pi s)", math.pi, (-4, 4)),
    ("s^2 + 0.5 s + 1 + a s exp(-s pi/3)", math.pi / 3, (-3, 3)),
    ("s + 2 + (a - 1) exp(-log(3) s)", math.log(3), (-6, 6)),
])
def test_regions_at_irrational_delays_against_collocation(text, delay, window):
    r = symstab.region(text, "s", "a", bounds=window)
    f = symstab.region  # noqa: F841 - the same call, for the failure message
    q_terms = {
        "s + 1 + a exp(-sqrt(2) s)": lambda a: [(0, [1, 1]), (delay, [a])],
        "s^2 + s + 2 + a exp(-pi s)": lambda a: [(0, [1, 1, 2]), (delay, [a])],
        "s^2 + 0.5 s + 1 + a s exp(-s pi/3)": lambda a: [(0, [1, 0.5, 1]), (delay, [a, 0])],
        "s + 2 + (a - 1) exp(-log(3) s)": lambda a: [(0, [1, 2]), (delay, [a - 1])],
    }[text]
    for x, y, count in r.intervals:
        a = (x + y) / 2
        ev = spectral_roots(q_terms(a), N=80)
        assert int(np.sum(ev.real > 0)) == count, (text, a)


def _hayes_stable(a: float, b: float, tau: float) -> bool | None:
    """Hayes' theorem (Hale & Verduyn Lunel, Thm A.5) for λ + a + b e^{−λτ}; None within
    1e-6 of the boundary (the oracle does not decide there)."""
    import mpmath

    at = a * tau
    if at <= -1 or a + b <= 0:
        return None if abs(at + 1) < 1e-6 or abs(a + b) < 1e-6 else False
    if a == 0:
        xi = mpmath.pi / 2
    else:  # ξ ∈ (0, π) with ξ = −aτ tan ξ, i.e. ξ cos ξ + aτ sin ξ = 0
        g = lambda x: x * mpmath.cos(x) + at * mpmath.sin(x)  # noqa: E731
        lo, hi = (mpmath.mpf(1e-12), mpmath.pi / 2) if at < 0 else (mpmath.pi / 2,
                                                                     mpmath.pi - 1e-12)
        xi = mpmath.findroot(g, (lo, hi), solver="bisect")
    bound = float(xi * mpmath.sin(xi) - at * mpmath.cos(xi))
    margin = bound - b * tau
    return None if abs(margin) < 1e-6 else margin > 0


def _check_hayes_plane(r, tau: float, scale: float = 1.0) -> None:
    """The plane of s + a + scale·b·e^{−τs} against Hayes' theorem at random points, and
    every cell's count against the collocation at its sample."""
    rng = np.random.default_rng(7)
    checked = 0
    for a, b in rng.uniform(-1.9, 1.9, size=(60, 2)):
        want = _hayes_stable(a, scale * b, tau)
        try:
            right = r.right_at(a, b)
        except symstab.SymstabError:  # within a pixel of a curve: no cell
            continue
        if want is None or right is None:
            continue
        assert (right == 0) == want, (a, b, right)
        checked += 1
    assert checked > 40
    for cell in r.cells:
        a, b = (float(x) for x in cell.sample)
        ev = spectral_roots([(0, [1, a]), (tau, [scale * b])], N=80)
        assert int(np.sum(ev.real > 0)) == cell.right


@pytest.mark.parametrize(("tau", "text"), [(math.pi, "pi"), (math.sqrt(2), "sqrt(2)")])
def test_the_coefficient_plane_at_an_irrational_delay_is_hayes_region(tau, text):
    r = symstab.region(f"s + a + b exp(-{text} s)", "s", ("a", "b"),
                       bounds=((-2, 2), (-2, 2)), resolution=120)
    _check_hayes_plane(r, tau)


# ---- irrational and transcendental coefficients in the one-parameter region -------------
# a coefficient c = Σ_κ r_κ·κ (κ the constants sympy keeps apart: π, √2, e, …) makes the
# crossing functions exponential polynomials with exact scales κ_a·κ_b; the ω = 0 end is
# exact, −A(0)/B(0), placed in the window by balls

HAYES_B = 2.26182633411  # s + 1 + b e^{−s}: stable for −1 < b < 2.2618…


def test_a_shifted_gain_has_the_shifted_interval():
    r = symstab.region("s + 1 + (a + pi) exp(-s)", "s", "a", bounds=(-5, 5))
    (lo, hi), = r.stable
    zero, = [c for c in r.ends if c.omega == 0]
    assert zero.exact == -sp.pi - 1 and lo == pytest.approx(-1 - math.pi, abs=1e-15)
    assert hi == pytest.approx(HAYES_B - math.pi, abs=1e-10)
    r = symstab.region("s + 1 + a sqrt(2) exp(-s)", "s", "a", bounds=(-5, 5))
    (lo, hi), = r.stable
    zero, = [c for c in r.ends if c.omega == 0]
    assert zero.exact == -sp.sqrt(2) / 2
    assert hi == pytest.approx(HAYES_B / math.sqrt(2), abs=1e-10)


@pytest.mark.parametrize(("text", "terms", "window"), [
    ("s + a + pi exp(-s)", lambda a: [(0, [1, a]), (1, [math.pi])], (-5, 5)),
    ("s^2 + sqrt(2) s + a + exp(-pi s)", lambda a: [(0, [1, math.sqrt(2), a]),
                                                    (math.pi, [1])], (-3, 3)),
    ("s + a + exp(-s) + exp(1) exp(-2 s)", lambda a: [(0, [1, a]), (1, [1]), (2, [math.e])],
     (-5, 5)),
    ("s^2 + s + 1 + a log(2) s exp(-s)", lambda a: [(0, [1, 1, 1]),
                                                   (1, [a * math.log(2), 0])], (-4, 4)),
])
def test_constant_coefficients_against_collocation(text, terms, window):
    r = symstab.region(text, "s", "a", bounds=window)
    for x, y, count in r.intervals:
        ev = spectral_roots(terms((x + y) / 2), N=80)
        assert int(np.sum(ev.real > 0)) == count, (text, (x + y) / 2)


def test_a_constant_that_is_zero_written_transcendentally():
    # log 4 − 2 log 2 sympy reduces to 0 exactly; 2 sin(π/7) cos(π/7) − sin(2π/7) it does
    # not: inside the window the end is decided by balls, at the window's end it is a
    # PrecisionError naming the value, never a guessed side
    r = symstab.region("s + 1 + (a + log(4) - 2 log(2)) exp(-s)", "s", "a", bounds=(-1, 5))
    assert [n for *_, n in r.intervals] == [0, 2]
    zero = "2 sin(pi/7) cos(pi/7) - sin(2 pi/7)"
    r = symstab.region(f"s + 1 + (a + {zero}) exp(-s)", "s", "a", bounds=(-5, 5))
    assert r.stable[0][0] == pytest.approx(-1.0, abs=1e-15)
    with pytest.raises(symstab.PrecisionError, match="not decided"):
        symstab.region(f"s + 1 + (a + {zero}) exp(-s)", "s", "a", bounds=(-1, 5))


def test_constants_where_the_region_does_not_take_them():
    with pytest.raises(symstab.InputError, match="substitute a new parameter m"):
        symstab.region("s + 1 + sqrt(a) exp(-s)", "s", "a", bounds=(-5, 5))


def test_a_constant_times_the_gain_in_the_gain_delay_plane():
    """s + 1 + πK e^{−sτ} (refused before this round): the plane of s + 1 + K' e^{−sτ}
    with K' = πK, the same counts at every sample."""
    r = symstab.region("s + 1 + pi K exp(-s tau)", "s", ("K", "tau"),
                       bounds=((-2 / math.pi, 2 / math.pi), (0, 2)), resolution=120)
    plain = symstab.region("s + 1 + K exp(-s tau)", "s", ("K", "tau"),
                           bounds=((-2, 2), (0, 2)), resolution=120)
    checked = 0
    for cell in r.cells:
        K, tau = (float(v) for v in cell.sample)
        other = plain.right_at(math.pi * K, tau)
        if other is not None:
            assert other == cell.right, (K, tau)
            checked += 1
    assert checked >= 2


def test_the_coefficient_plane_with_a_constant_coefficient_is_hayes_region_scaled():
    """s + a + πb e^{−s}: Hayes' region in (a, πb) at τ = 1."""
    r = symstab.region("s + a + pi b exp(-s)", "s", ("a", "b"), bounds=((-2, 2), (-2, 2)),
                       resolution=120)
    _check_hayes_plane(r, 1.0, math.pi)


def test_roots_and_margins_with_transcendental_coefficients_against_lambert_w():
    """λ + 1 + π e^{−πλ}: λ = W_k(−π² e^π)/π − 1; λ + log 2 + e^{−λ}: λ = W_k(−2) − log 2
    — the rightmost roots at 40 digits and the certified abscissa against mpmath at 50."""
    import mpmath

    mpmath.mp.dps = 50
    try:
        want = mpmath.lambertw(-mpmath.pi**2 * mpmath.e**mpmath.pi) / mpmath.pi - 1
        r = symstab.roots("s + 1 + pi exp(-pi s)", count=2, dps=40)
        z = r.roots[0]
        assert abs(mpmath.mpc(z) - mpmath.mpc(want.real, abs(want.imag))) < 1e-35 or \
            abs(mpmath.mpc(z) - mpmath.mpc(want.real, -abs(want.imag))) < 1e-35
        ev = spectral_roots([(0, [1, 1]), (math.pi, [math.pi])], N=80)
        assert r.right == int(np.sum(ev.real > 0)) == 4
        m = symstab.stability_margin("s + 1 + pi exp(-pi s)")
        lo, hi = (mpmath.mpf(x.numerator) / x.denominator for x in m.bracket)
        assert lo <= want.real <= hi
        w = mpmath.lambertw(-2) - mpmath.log(2)
        m = symstab.stability_margin("s + log(2) + exp(-s)")
        lo, hi = (mpmath.mpf(x.numerator) / x.denominator for x in m.bracket)
        assert lo <= w.real <= hi and m.verdict.name == "ASYMPTOTICALLY_STABLE"
    finally:
        mpmath.mp.dps = 15


def test_a_vanishing_delayed_term_keeps_the_continuous_sense():
    m = symstab.stability_margin("s + 1 + (log(4) - 2 log(2)) exp(-s)")
    assert m.sense == "continuous" and m.verdict.name == "ASYMPTOTICALLY_STABLE"


def test_a_crossing_frequency_shared_by_the_gcd_and_the_quotient_is_found_once():
    """s² + 1 + K e^{−πs}: Im A·conj B = (1 − ω²) sin πω, whose quotient by the gcd 1 − ω²
    also vanishes at ω = 1 (a rational zero of an irrational frequency): one crossing at
    K = 0, not two that cannot be separated."""
    r = symstab.region("s^2 + 1 + K exp(-pi s)", "s", "K", bounds=(-4, 4))
    assert [round(c.omega, 12) for c in r.ends] == [0.0, 1.0, 2.0]
    for x, y, count in r.intervals:
        ev = spectral_roots([(0, [1, 0, 1]), (math.pi, [(x + y) / 2])], N=100)
        assert int(np.sum(ev[np.abs(ev.imag) < 40].real > 1e-9)) == count


def test_a_crossing_value_exactly_at_the_window_end_at_an_irrational_delay():
    """s² + 5 + K e^{−πs} crosses at ω = 1 with K = ±4 exactly (cos π = −1): a window
    ending there counts the open interval next to it instead of refusing."""
    r = symstab.region("s^2 + 5 + K exp(-pi s)", "s", "K", bounds=(-4, 4))
    assert [n for *_, n in r.intervals] == [2, 0, 2]
    for x, y, count in r.intervals:
        ev = spectral_roots([(0, [1, 0, 5]), (math.pi, [(x + y) / 2])], N=120)
        assert int(np.sum(ev[np.abs(ev.imag) < 40].real > 1e-9)) == count
