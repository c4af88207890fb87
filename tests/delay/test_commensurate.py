"""Commensurate delays f = Σ_k P_k(λ) e^{−kλτ}: exact crossings, directions, intervals.

Oracles: the one-delay code on each factor of a product (the stable set of a product is
the intersection of the factors'), closed forms derived by hand for s + a e^{−sτ} +
b e^{−2sτ}, the certified Mikhailov count on both sides of every critical delay, and a
direct numerical dλ/dτ for the claim that the direction does not depend on m.
"""

import math
from fractions import Fraction

import mpmath
import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import symstab
from symstab.delay.crossings import commensurate_crossings, crossing_frequencies
from symstab.errors import InputError, PrecisionError
from symstab.exact.elimination import UnitCircleSystem, W, square_free_integer
from symstab.exact.realroots import real_roots

s, tau = sp.symbols("s tau")


def certified_right(f, value) -> int:
    return symstab.mikhailov(f, "s", at={"tau": sp.Rational(value)}).right


def intersect(a, b):
    out = []
    for lo1, hi1 in a:
        for lo2, hi2 in b:
            lo, hi = max(lo1, lo2), min(hi1, hi2)
            if hi > lo:
                out.append((lo, hi))
    return out


@pytest.mark.parametrize("g, h", [
    ("s + 1 + 2 exp(-s tau)", "s + 3 + 4 exp(-s tau)"),
    ("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "s + 2 + exp(-s tau)"),
    ("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "s + 1 + 1.5 exp(-s tau)"),
    ("s^2 + s + 2 + exp(-s tau)", "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)"),
])
def test_product_of_one_delay_factors_is_the_intersection(g, h):
    tmax = 14
    a = symstab.delay_intervals(g, "tau", "s", tau_max=tmax)
    b = symstab.delay_intervals(h, "tau", "s", tau_max=tmax)
    both = symstab.delay_intervals(f"({g}) ({h})", "tau", "s", tau_max=tmax)
    assert len(both.quasi.terms) == 3  # delays tau and 2 tau: the commensurate engine
    want = intersect(a.stable, b.stable)
    assert len(both.stable) == len(want)
    for (lo, hi), (lo2, hi2) in zip(both.stable, want, strict=True):
        assert lo == pytest.approx(lo2, abs=1e-10) and hi == pytest.approx(hi2, abs=1e-10)
    # the count is additive over the factors at every point
    for lo, hi, n in both.intervals:
        mid = (lo + hi) / 2
        na = next(k for x, y, k in a.intervals if x <= mid < y)
        nb = next(k for x, y, k in b.intervals if x <= mid < y)
        assert n == na + nb


def test_two_delay_closed_form():
    """s + e^{−sτ} + e^{−2sτ}: at λ = iω, 0 = cos φ + cos 2φ and ω = sin φ + sin 2φ
    (z = e^{−iφ}); cos φ = 1/2, so ω = √3, θ = π/3 and τ* = π/(3√3), into the right
    half-plane."""
    m = symstab.delay_margin("s + exp(-s tau) + exp(-2 s tau)", "tau", "s")
    assert m == sp.sqrt(3) * sp.pi / 9
    assert m.crossing.direction == 1 and m.crossing.omega == sp.sqrt(3)


@pytest.mark.parametrize("a, b", [(1, sp.Rational(1, 2)), (2, -1), (3, 1), (1, 2)])
def test_two_delay_family_against_hand_derivation(a, b):
    """s + a e^{−sτ} + b e^{−2sτ}: Re gives 2b c² + a c − b = 0 (c = cos φ), Im gives
    ω = a sin φ + b sin 2φ; the positive ω from the roots c ∈ [−1, 1] are the crossing
    frequencies and τ_0 = φ/ω the first critical delays."""
    c = sp.Symbol("c")
    want = []
    for root in sp.solve(2 * b * c**2 + a * c - b, c):
        if root.is_real and -1 <= root <= 1:
            for phi in (sp.acos(root), -sp.acos(root)):
                w = a * sp.sin(phi) + b * sp.sin(2 * phi)
                if w > 0:
                    want.append((float(w), float(phi % (2 * sp.pi) / w)))
    r = symstab.delay_intervals(f"s + {a} exp(-s tau) + ({b}) exp(-2 s tau)", "tau", "s",
                                tau_max=10)
    got = sorted((fr.value, float(sum(fr.theta_bounds) / 2 / fr.value))
                 for fr in r.crossing_frequencies)
    assert [x for p in got for x in p] == pytest.approx([x for p in sorted(want) for x in p],
                                                        abs=1e-12)


def test_counts_on_both_sides_of_every_critical_delay():
    f = "(s + 1 + 2 exp(-s tau)) (s^2 + 0.5 s + 1 + 0.6 exp(-s tau))"
    r = symstab.delay_intervals(f, "tau", "s", tau_max=8)
    assert r.crossings
    for c in r.crossings:
        before = next(n for lo, hi, n in r.intervals if hi == round(c.value, 12))
        assert certified_right(f, Fraction(c.value - 1e-6)) == before
        assert certified_right(f, Fraction(c.value + 1e-6)) == before + 2 * c.direction


def _dlambda_dtau(P, omega, t):
    """dλ/dτ = −f_τ/f_λ at λ = iω, τ = t, numerically with the full f_λ (the −τ term
    included), for f = Σ P_k(λ) e^{−kλτ}."""
    with mpmath.workdps(40):
        lam = mpmath.mpc(0, omega)
        z = mpmath.exp(-lam * t)
        f_lam = sum((mpmath.polyval([mpmath.mpf(x) for x in sp.Poly(p, s).diff(s).all_coeffs()]
                                    or [0], lam) - k * t *
                     mpmath.polyval([mpmath.mpf(x) for x in sp.Poly(p, s).all_coeffs()], lam))
                    * z**k for k, p in enumerate(P))
        f_tau = sum(-k * lam * mpmath.polyval([mpmath.mpf(x) for x in
                                               sp.Poly(p, s).all_coeffs()], lam) * z**k
                    for k, p in enumerate(P))
        return complex(-f_tau / f_lam)


@pytest.mark.parametrize("P", [
    [s**2 + s + 3, s + 1, 2 * s + 1],
    [s**3 + 2 * s**2 + 3 * s + 1, s**2 - 1, 2 * s, sp.Integer(1)],
    [s + 1, sp.Integer(1), sp.Integer(1)],
])
def test_direction_is_the_same_for_every_m(P):
    """The root tendency: sign Re dλ/dτ at the critical delays τ_m = (θ + 2πm)/ω of one
    crossing is one sign for every m, and it is the direction reported."""
    f = sum(p * sp.exp(-k * s * tau) for k, p in enumerate(P))
    r = symstab.delay_intervals(f, "tau", "s", tau_max=10, check=False)
    assert r.crossing_frequencies
    for fr in r.crossing_frequencies:
        theta = sum(fr.theta_bounds) / 2
        taus = [(theta + 2 * math.pi * m) / fr.value for m in range(5)]
        signs = {1 if _dlambda_dtau(P, fr.value, t).real > 0 else -1 for t in taus}
        assert signs == {fr.direction}


def test_one_delay_engine_and_commensurate_engine_agree():
    for P, Q in [([1, 0.5, 1], [0.6]), ([1, 1, 4, 3], [-1]), ([1, 2], [3]),
                 ([1, 3, 3, 1], [1, 2])]:
        P = [Fraction(x).limit_denominator() for x in P]
        Q = [Fraction(x).limit_denominator() for x in Q]
        one = crossing_frequencies(P, Q)
        gen = commensurate_crossings([P, Q])
        assert [round(x.value, 12) for x in one] == [round(x.value, 12) for x in gen]
        for x, y in zip(one, gen, strict=True):
            assert x.direction == y.direction
            assert x.theta_bounds[0] == pytest.approx(y.theta_bounds[0], abs=1e-13)


def test_spurious_roots_of_the_resultant_are_discarded_exactly():
    """f = s² + 3 − 3s z + 3z²: the resultant has a positive root where the two roots z
    of f(iω, ·) are a pair z, 1/z̄ off the unit circle (a conjugate pair of T); it is
    discarded by the exact sign of a discriminant, and every crossing kept is a root."""
    P = [[Fraction(1), Fraction(0), Fraction(3)], [Fraction(-3), Fraction(0)], [Fraction(3)]]
    system = UnitCircleSystem.for_equation(P)
    R = sp.Poly(square_free_integer(system.resultant), W)
    positive = [float((r.lo + r.hi) / 2) if r.lo != r.hi else float(r.lo)
                for r in real_roots(R) if r.hi > 0]
    found = commensurate_crossings(P)
    kept = {round(c.value, 9) for c in found}
    assert len(kept) < len(positive)
    f = s**2 + 3 - 3 * s * sp.exp(-s * tau) + 3 * sp.exp(-2 * s * tau)
    for c in found:
        theta = sum(c.theta_bounds) / 2
        assert abs(complex(f.subs({s: sp.I * c.value, tau: theta / c.value}).evalf(30))) < 1e-10
    for r in real_roots(R):  # the discarded ones: both z off the circle, by a margin
        if r.hi <= 0 or any(r.lo <= c.value <= r.hi for c in found):
            continue
        w = sp.Rational(sum(sp.Rational(x) for x in (r.lo, r.hi)) / 2)
        w = sp.nsimplify(r.value)
        zs = sp.Poly(3 * sp.Symbol("z")**2 - 3 * sp.I * w * sp.Symbol("z") + 3 - w**2,
                     sp.Symbol("z")).nroots(n=30)
        assert all(abs(abs(complex(z)) - 1) > 1e-3 for z in zs)


def test_minus_one_is_a_crossing_point_so_the_circle_is_rotated():
    """f(iω, −1) = (iω)² + 1 vanishes at ω = 1: z = −1 is a crossing point (T = ∞ with
    c = 1), so the elimination rotates; the crossing is found, θ = π, τ = π."""
    f = "s^2 + 2 s + 3 + (2 s + 1) exp(-s tau) - exp(-2 s tau)"
    P = [[Fraction(1), Fraction(2), Fraction(3)], [Fraction(2), Fraction(1)], [Fraction(-1)]]
    assert UnitCircleSystem.for_equation(P).rotation != (1, 0, 1)
    r = symstab.delay_intervals(f, "tau", "s", tau_max=10)
    at_one = [c for c in r.crossings if abs(c.frequency.value - 1) < 1e-12]
    assert at_one and at_one[0].value == pytest.approx(float(sp.pi), abs=1e-12)
    assert abs(sp.N(at_one[0].tau - sp.pi, 60)) < 1e-50  # atan(4/3) + 2 atan 2 = π


def test_rational_multiples_of_the_symbol():
    assert symstab.delay_margin("s + 3 exp(-2 s tau)", "tau", "s") == sp.pi / 12
    assert symstab.delay_margin("s + 3 exp(-s tau/2)", "tau", "s") == sp.pi / 3
    r = symstab.delay_intervals("s + exp(-s tau/2) + exp(-s tau)", "tau", "s", tau_max=5)
    assert r.crossing_frequencies[0].scale == 2  # h = τ/2: τ = 2h
    assert r.crossings[0].value == pytest.approx(2 * float(sp.sqrt(3) * sp.pi / 9), abs=1e-12)


def test_reported_not_guessed():
    with pytest.raises(PrecisionError, match="double point|multiplicity"):
        symstab.delay_intervals("(s + 1 + 2 exp(-s tau))^2", "tau", "s", tau_max=3)
    with pytest.raises(PrecisionError, match="tangential"):  # Re dλ/dτ = 0 exactly
        symstab.delay_intervals("s^2 - 2 s + 5 - 3 exp(-s tau) - s exp(-2 s tau) "
                                "- exp(-3 s tau)", "tau", "s")
    with pytest.raises(PrecisionError, match="f\\(0\\) = 0"):
        symstab.delay_intervals("s^2 + s + 1 - exp(-s tau) + exp(-2 s tau) - 1", "tau", "s")


def test_incommensurate_delays_are_refused_with_what_to_use():
    with pytest.raises(InputError, match="multiples of one symbol.*mikhailov"):
        symstab.delay_intervals("s + exp(-s tau) + exp(-sqrt(2) s tau)", "tau", "s")
    with pytest.raises(InputError, match="delay_region"):
        symstab.delay_intervals("s + exp(-s tau1) + exp(-s tau2)", "tau1", "s")
    with pytest.raises(InputError, match="mikhailov"):
        symstab.delay_intervals("s + exp(-s a) + exp(-s b) + exp(-s c)", "a", "s")


def test_readable_values():
    r = symstab.delay_intervals("s + exp(-s tau) + exp(-2 s tau)", "tau", "s", tau_max=5)
    text = str(r)
    assert "CRootOf" not in text and "atan" not in text
    c = r.crossings[0]
    assert str(c).startswith("0.604599788078 = θ/ω, θ = 1.0471975512")
    assert "root of ω^3 − 3ω in (1, 2)" in str(c.frequency)
    assert float(c) == c.value and c.bounds[0] <= float(sp.sqrt(3) * sp.pi / 9) <= c.bounds[1]
    assert sp.simplify(c.exact - sp.sqrt(3) * sp.pi / 9) == 0
    m = symstab.delay_margin("s + 2 + exp(-s tau)", "tau", "s")
    assert m == sp.oo and m.value == float("inf") and "no root ever crosses" in str(m)


@st.composite
def commensurate(draw):
    n = draw(st.integers(1, 4))
    K = draw(st.integers(1, 3))
    coeff = st.integers(-3, 4)
    P0 = [1] + [draw(coeff) for _ in range(n)]
    f = sp.Poly(P0, s).as_expr()
    for k in range(1, K + 1):
        d = draw(st.integers(0, n - 1))
        f += sp.Poly([draw(coeff) for _ in range(d + 1)], s).as_expr() * sp.exp(-k * s * tau)
    return f


@pytest.mark.slow
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(commensurate())
def test_random_commensurate_intervals_match_the_certified_count(f):
    try:
        r = symstab.delay_intervals(f, "tau", "s", tau_max=6, check=False)
    except (InputError, PrecisionError) as e:  # f(0) = 0, axis roots at τ = 0, no τ, …
        assume(False)
        raise AssertionError from e
    for lo, hi, n in r.intervals:
        if hi - lo < 1e-6:
            continue
        mid = Fraction((lo + hi) / 2)
        assert certified_right(f, mid) == n
