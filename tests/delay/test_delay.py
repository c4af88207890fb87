"""Stability switches in the delay: exact crossing frequencies, critical delays and the
counts on every interval (confirmed by the certified Mikhailov count)."""

import math

import pytest
import sympy as sp

import symstab
from symstab.errors import InputError


def test_second_order_stability_set_to_ten_digits():
    r = symstab.delay_intervals("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s", tau_max=20)
    expected = [(0, 1.0627809552), (3.4601846197, 6.7294372930),
                (12.1686749645, 12.3960936309)]
    assert len(r.stable) == 3
    for (a, b), (c, d) in zip(r.stable, expected, strict=True):
        assert a == pytest.approx(c, abs=1e-10) and b == pytest.approx(d, abs=1e-10)
    assert r.checked and all(n >= 0 and n % 2 == 0 for _, _, n in r.intervals)
    assert r.intervals[-1][2] > 0  # unstable for good after the last switch


@pytest.mark.parametrize("c", [1, 2, sp.Rational(1, 3)])
def test_first_order_exact_margin(c):
    # y' = -c y(t - tau): stable iff c tau < pi/2, exactly
    f = c * sp.exp(-sp.Symbol("s") * sp.Symbol("tau")) + sp.Symbol("s")
    assert symstab.delay_margin(f, "tau", "s") == sp.pi / (2 * c)
    r = symstab.delay_intervals(f, "tau", "s", tau_max=10 / float(c))
    assert r.stable[0] == (0.0, pytest.approx(math.pi / (2 * float(c)), rel=1e-12))


def test_hayes_boundary_in_the_delay():
    # y' = a y + b y(t - tau) with a = -1, b = -2: stable iff tau < acos(-a/b)/sqrt(b^2-a^2)
    a, b = -1, -2
    tau_star = math.acos(-a / b) / math.sqrt(b * b - a * a)
    r = symstab.delay_intervals(f"s - ({a}) - ({b}) exp(-s tau)", "tau", "s", tau_max=5)
    assert r.stable[0][1] == pytest.approx(tau_star, rel=1e-12)


def test_never_destabilised():
    # |Q| < |P| on the whole axis: no crossing, stable for every delay
    r = symstab.delay_intervals("s + 2 + exp(-s tau)", "tau", "s", tau_max=30)
    assert r.crossings == () and r.stable == ((0.0, 30.0),)
    assert symstab.delay_margin("s + 2 + exp(-s tau)", "tau", "s") == sp.oo


def test_rendering_plot_and_cli(tmp_path, capsys):
    import json

    from symstab.cli import main

    r = symstab.delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=12)
    assert "stable" in str(r) and "toprule" in r.to_latex()
    json.dumps(r.to_dict())
    png = tmp_path / "n.png"
    assert main(["delay", "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "--var", "s", "--intervals",
                 "tau", "--tau-max", "14", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "12.3960936309" in out and png.stat().st_size > 1000


def test_bad_input():
    with pytest.raises(InputError, match="multiples of one symbol"):
        symstab.delay_intervals("s + exp(-s tau) + exp(-sqrt(2) s tau)", "tau", "s")
    with pytest.raises(InputError, match="not the delay"):
        symstab.delay_intervals("s + exp(-s)", "tau", "s")


def test_rightmost_roots_are_lambert_w_values_to_25_digits():
    import mpmath

    r = symstab.roots("s + exp(-s)", count=6, dps=30)
    with mpmath.workdps(40):
        expected = [mpmath.lambertw(-1, k) for k in (0, -1, 1, -2, 2, -3)]
        for z in r.roots:
            assert min(abs(z - w) for w in expected) < mpmath.mpf(10) ** -25
    assert len(r.roots) == 6 and r.verified and r.right == 0
    assert float(r.spectral_abscissa) == pytest.approx(-0.31813150520476413, rel=1e-15)


def test_unstable_roots_match_the_certified_count():
    r = symstab.roots("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "s", at={"tau": 2}, count=4)
    assert r.right == 2 and r.verified
    assert sum(1 for z in r.roots if z.real > 0) == 2


def test_roots_rendering_and_cli(capsys):
    import json

    from symstab.cli import main

    r = symstab.roots("s + exp(-s)", count=2, dps=20)
    assert "all of them found" in str(r) and "toprule" in r.to_latex()
    json.dumps(r.to_dict())
    assert main(["delay", "s + exp(-s)", "--roots", "4", "--dps", "25"]) == 0
    assert "-0.318131505204764135312654" in capsys.readouterr().out


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@st.composite
def retarded(draw):
    n = draw(st.integers(1, 4))
    p0 = [1] + [draw(st.integers(-20, 60)) / 10 for _ in range(n)]
    parts = [f"({' + '.join(f'({a})*s^{n - k}' for k, a in enumerate(p0))})"]
    for _ in range(draw(st.integers(1, 2))):
        tau = draw(st.integers(1, 30)) / 10
        k = draw(st.integers(0, n - 1))
        q = [draw(st.integers(-20, 20)) / 10 for _ in range(k + 1)]
        parts.append(f"({' + '.join(f'({a})*s^{k - j}' for j, a in enumerate(q))})"
                     f"*exp(-{tau}*s)")
    return " + ".join(parts)


@settings(max_examples=30)
@given(retarded())
def test_mikhailov_count_equals_the_verified_roots_in_the_right_half_plane(f):
    try:
        m = symstab.mikhailov(f, "s")
        if m.on_axis:
            return  # roots on the axis: reported by mikhailov, no count to compare
        count = m.right
        r = symstab.roots(f, "s", count=max(2, 2 * count + 2), dps=20)
    except symstab.PrecisionError:
        return  # a root on the axis (or a critical configuration): reported, not counted
    assert r.verified
    assert sum(1 for z in r.roots if z.real > 0) == count == r.right


def test_roots_in_a_region_and_form_2():
    r = symstab.roots("s + exp(-s)", region=-2.5, dps=20)
    assert len(r.roots) == 4 and r.verified  # W_0, W_-1, W_1, W_-2 of -1
    from symstab.input.delay_forms import quasi_from_form2

    q = quasi_from_form2([1, "0.5"], {0: [("0.6", 2)]})
    assert symstab.mikhailov(q).right == 2  # y'' + 0.5y' + y + 0.6y(t - 2): unstable


def test_cli_tau_option(capsys):
    from symstab.cli import main

    assert main(["delay", "s + exp(-s tau)", "--var", "s", "--tau", "1.5"]) == 0
    assert "asymptotically stable" in capsys.readouterr().out


def test_several_delays_are_refused_with_what_to_use():
    """Two independent delays and incommensurate ones: a clear InputError naming what
    answers the question instead (commensurate ones are followed: test_commensurate)."""
    with pytest.raises(symstab.InputError, match="independent delays.*delay_region"):
        symstab.delay_intervals("s + exp(-s tau1) + exp(-s tau2)", "tau1", "s")
    with pytest.raises(symstab.InputError, match="delays tau, 1.*fixed values"):
        symstab.delay_intervals("s + exp(-s tau) + exp(-s)", "tau", "s")


def test_text_shows_frequencies_as_numbers_and_their_polynomial():
    r = symstab.delay_intervals("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s", tau_max=14)
    text = str(r)
    line = next(t for t in text.splitlines() if t.startswith("crossing frequencies"))
    assert "0.721501093576" in line and "1.1087994282" in line
    assert "100ω^4 − 175ω^2 + 64" in line and "CRootOf" not in line
    assert "first critical delay: 1.0627809552" in text
    none = str(symstab.delay_intervals("s + 2 + exp(-s tau)", "tau", "s", tau_max=5))
    assert "crossing frequencies: none" in none


def test_crossing_where_the_ratio_is_exactly_real():
    """At ω = 2, −P(2i)/Q(2i) = −1 exactly (decided by a gcd, not by a ball that can
    never exclude 0): θ = π, τ = π/2 + πm, each a crossing into the right half-plane."""
    r = symstab.delay_intervals("s^3 + s^2 + 4 s + 3 - exp(-s tau)", "tau", "s", tau_max=8)
    at_two = [c for c in r.crossings if c.omega == 2]
    assert [c.tau for c in at_two] == [sp.pi / 2, 3 * sp.pi / 2, 5 * sp.pi / 2]
    assert all(c.direction == 1 for c in at_two)
    assert r.stable[0] == (0.0, round(float(sp.pi / 2), 12))


def test_delay_margin_is_a_rendered_result():
    import json

    d = symstab.delay_margin("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s")
    data = json.loads(json.dumps(d.to_dict(), allow_nan=False))
    assert data["type"] == "DelayMargin" and abs(data["value"] - 1.0627809552) < 1e-9
    assert r"\tau^*" in d.to_latex() and "<table" in d._repr_html_()
    none = symstab.delay_margin("s + 2 + exp(-s tau)", "tau", "s")
    assert none.to_dict()["value"] == {"value": None, "exact": "oo"}
    assert r"\infty" in none.to_latex()


def _switch_family(n: int, seed: int):
    """Degree n with lightly damped modes, a delayed term of degree n − 2 crossing it at
    several frequencies (the family of benchmarks/bench_scale.py)."""
    import random

    rng = random.Random(seed)
    s, tau = sp.symbols("s tau")
    P = sp.expand(sp.prod([s**2 + sp.Rational(rng.randint(1, 10), 50) * s
                           + sp.Rational(rng.randint(1, 100), 10) for _ in range(n // 2)]))
    Q = 3 * sum(sp.Rational(rng.randint(-10, 10), 10) * s**k for k in range(n - 1))
    return P + Q * sp.exp(-s * tau)


def test_counts_from_the_switches_are_confirmed_once_by_default_and_all_on_request():
    f = "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)"
    spot = symstab.delay_intervals(f, "tau", "s", tau_max=14)
    every = symstab.delay_intervals(f, "tau", "s", tau_max=14, check="all")
    none = symstab.delay_intervals(f, "tau", "s", tau_max=14, check=False)
    assert spot.intervals == every.intervals == none.intervals
    assert spot.confirmed == (len(spot.intervals) - 1,) and spot.checked
    assert every.confirmed == tuple(range(len(every.intervals)))
    assert none.confirmed == () and not none.checked
    assert symstab.delay_intervals(f, "tau", "s", tau_max=14, check=True).confirmed == \
        every.confirmed
    assert "confirmed by the certified Mikhailov count" in str(spot)
    assert "signed switches" in str(spot) and "every count" in str(every)
    with pytest.raises(InputError, match="check must be"):
        symstab.delay_intervals(f, "tau", "s", tau_max=14, check="some")


def test_degree_thirty_switches_every_interval_certified():
    # the high-degree case the Taylor-form enclosures made tractable: each of the counts
    # read from the switches agrees with the certified count at a delay inside it
    r = symstab.delay_intervals(_switch_family(30, 0), "tau", "s", tau_max=10, check="all")
    assert len(r.intervals) >= 10 and r.confirmed == tuple(range(len(r.intervals)))
    counts = [n for _, _, n in r.intervals]
    steps = {b - a for a, b in zip(counts, counts[1:], strict=False)}
    assert steps == {2, -2}  # roots cross both ways


@st.composite
def one_delay(draw):
    n = draw(st.integers(1, 5))
    coeff = st.integers(-4, 6)
    P = [1] + [draw(coeff) for _ in range(n)]
    Q = [draw(coeff) for _ in range(draw(st.integers(1, n)))]
    s, tau = sp.symbols("s tau")
    return sp.Poly(P, s).as_expr() + sp.Poly(Q, s).as_expr() * sp.exp(-s * tau)


@settings(max_examples=25, deadline=None)
@given(one_delay())
def test_switch_counts_match_the_certified_count_inside_every_interval(f):
    from fractions import Fraction

    try:
        r = symstab.delay_intervals(f, "tau", "s", tau_max=6, check=False)
    except (InputError, symstab.PrecisionError):  # f(0) = 0, axis roots at τ = 0, …
        return
    for lo, hi, n in r.intervals:
        if hi - lo > 1e-6:
            mid = Fraction((lo + hi) / 2).limit_denominator(10**6)
            assert symstab.mikhailov(f, "s", at={"tau": sp.Rational(mid.numerator,
                                                                    mid.denominator)}
                                     ).right == n
