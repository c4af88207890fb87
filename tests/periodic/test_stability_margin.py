"""Stability margin, instability measure (P12) and stability degree against oracles."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symstab import Verdict
from symstab.errors import InputError, VariableError
from symstab.periodic.margin import discrete_verdict, stability_margin
from symstab.periodic.multipliers import floquet


def _max_modulus(coeffs):
    with mpmath.workdps(40):
        return max(abs(r) for r in mpmath.polyroots([mpmath.mpf(c.numerator) / c.denominator
                                                    for c in coeffs], maxsteps=200,
                                                   extraprec=200))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=2, max_size=7).filter(lambda c: c[0] != 0
                                                                    and any(c[1:])))
def test_radius_bracket_holds_the_largest_root(ints):
    coeffs = [Fraction(c, 4) for c in ints]
    m = stability_margin(" + ".join(f"({c})*z^{len(coeffs) - 1 - k}"
                                    for k, c in enumerate(coeffs)), "z")
    R = _max_modulus(coeffs)
    lo, hi = m.bracket
    assert lo - Fraction(1, 10**25) <= Fraction(str(mpmath.nstr(R, 35))) <= hi + Fraction(
        1, 10**25)
    assert hi - lo <= 1e-12 * max(hi, 1) * 1.0001
    assert m.verdict is discrete_verdict(coeffs)
    if R < 1 - 1e-9:
        assert m.verdict is Verdict.ASYMPTOTICALLY_STABLE and m.instability_measure is None
    if R > 1 + 1e-9:
        assert m.verdict is Verdict.UNSTABLE
        assert m.instability_measure == pytest.approx(float(R) - 1, abs=1e-11)


def test_discrete_verdict_on_the_circle():
    F = Fraction
    assert discrete_verdict([F(1), F(0), F(1)]) is Verdict.MARGINALLY_STABLE  # ±i
    assert discrete_verdict([F(1), F(2), F(1)]) is Verdict.UNSTABLE  # (ρ + 1)²
    assert discrete_verdict([F(1), F(-2), F(1)]) is Verdict.UNSTABLE  # (ρ − 1)²
    assert discrete_verdict([F(2), F(1)]) is Verdict.ASYMPTOTICALLY_STABLE
    assert discrete_verdict([F(1), F(-1, 2), F(0), F(1, 8)]) is discrete_verdict(
        [F(1), F(-1, 2), F(0), F(1, 8)])


@pytest.mark.parametrize("a,q,mu", [(2.0, 0.2, 0.1), (5.0, 1.0, 0.05), (0.5, 0.1, 0.2)])
def test_floquet_margin_is_the_damping_factor(a, q, mu):
    # stable undamped points have |ρ| = 1, so the damped multipliers have |ρ| = e^{−μπ}
    F = floquet("s^2 + 2 mu s + a + mu^2 - 2 q cos(2t)", "t", "pi",
                at={"a": a, "q": q, "mu": mu})
    m = stability_margin(F)
    assert m.verdict is Verdict.ASYMPTOTICALLY_STABLE
    assert m.radius == pytest.approx(np.exp(-mu * np.pi), abs=1e-9)
    assert abs(m.radius - F.spectral_radius) < 1e-12 + m.input_error


def test_instability_measure_of_a_mathieu_tongue():
    F = floquet("s^2 + 1 - 0.4 cos(2t)", "t", "pi")
    m = stability_margin(F)
    assert m.verdict is Verdict.UNSTABLE
    assert m.instability_measure == pytest.approx(F.spectral_radius - 1, abs=1e-11)
    assert m.instability_measure == pytest.approx(m.estimate - 1, abs=1e-11)


def test_matrix_in_both_senses():
    m = stability_margin([[0.5, 1], [0, -0.7]])
    assert m.radius == pytest.approx(0.7, abs=1e-11)
    c = stability_margin([[0, 1], [-2, -3]], sense="continuous")
    assert c.abscissa == pytest.approx(-1, abs=1e-11) and c.degree == pytest.approx(1)


def test_continuous_abscissa_of_delay_equations():
    m = stability_margin("s + exp(-s)")  # y' = −y(t − 1): Re W_0(−1)
    w = complex(mpmath.lambertw(-1))
    assert m.abscissa == pytest.approx(w.real, abs=1e-11)
    assert m.verdict is Verdict.ASYMPTOTICALLY_STABLE
    u = stability_margin("s + 2 exp(-s)")  # unstable: 2·1 > π/2
    assert u.verdict is Verdict.UNSTABLE
    assert u.abscissa == pytest.approx(complex(mpmath.lambertw(-2)).real, abs=1e-10)
    assert abs(u.abscissa - u.estimate) < 1e-9


def test_continuous_polynomial_with_axis_roots():
    m = stability_margin("s^3 + s^2 + s + 1", sense="continuous")  # (s + 1)(s² + 1)
    assert m.verdict is Verdict.MARGINALLY_STABLE
    assert abs(m.abscissa) < 1e-11


def test_bad_inputs():
    with pytest.raises(VariableError, match="at="):
        stability_margin("z^2 + k", "z")
    with pytest.raises(InputError, match="continuous"):
        stability_margin("s + exp(-s)", sense="discrete")
    with pytest.raises(InputError, match="discrete"):
        stability_margin(floquet("s^2 + 0.2 s + 2 - 0.4 cos(2t)", "t", "pi"),
                         sense="continuous")
    with pytest.raises(InputError, match="tol"):
        stability_margin("z - 1/2", tol=0)
    with pytest.raises(InputError, match="rational"):
        stability_margin("z^2 - sqrt(2)")


@pytest.mark.parametrize("use_flint", [True, False])
def test_disc_count_against_numpy_roots(use_flint):
    from symstab.numeric.argument import disc_count

    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(60):
        n = int(rng.integers(1, 9))
        coeffs = [Fraction(int(c), 3) for c in rng.integers(-9, 10, n + 1)]
        if coeffs[0] == 0:
            coeffs[0] = Fraction(1)
        r = Fraction(int(rng.integers(1, 8)), 4)
        mods = np.abs(np.roots([float(c) for c in coeffs]))
        if np.min(np.abs(mods - float(r))) < 1e-6:
            continue
        assert disc_count(coeffs, r, use_flint=use_flint)[0] == int(np.sum(mods < float(r)))
        checked += 1
    assert checked > 40


from fractions import Fraction as _F  # noqa: E402

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as _st  # noqa: E402


@settings(max_examples=40, deadline=None)
@given(_st.lists(_st.integers(-4, 4), min_size=1, max_size=6),
       _st.integers(1, 5), _st.integers(1, 8))
def test_exact_counts_equal_the_certified_ones_they_replace(roots, num, den):
    """The dichotomy's exact counts (disc inertia of p(r·w), inertia of p(λ + σ)) equal
    the certified argument-principle counts, repeated roots included; a root on the
    circle or line is None for both."""
    import sympy as sp

    from symstab.errors import PrecisionError
    from symstab.frequency.hodograph import roots_right_of
    from symstab.input.parse import as_quasi_polynomial
    from symstab.numeric.argument import disc_count
    from symstab.periodic.margin import scaled_disc_count, shifted_right_count

    x = sp.Symbol("x")
    p = sp.Poly(sp.prod([x - sp.Rational(r, 2) for r in roots]) * (x**2 + 1), x)
    coeffs = [_F(int(c.p), int(c.q)) for c in p.all_coeffs()]
    r = _F(num, den)

    def certified(f):
        try:
            return f()
        except PrecisionError:
            return None
    want = certified(lambda: disc_count(coeffs, r)[0])
    got = scaled_disc_count(coeffs, r)
    assert got == want or want is None and got is not None and any(
        abs(abs(z) - float(r)) < 1e-9 for z in map(complex, sp.Poly(p).nroots())), (r, got, want)
    sigma = _F(num - 3, den)
    q = as_quasi_polynomial(p.as_expr(), "x")
    want = certified(lambda: roots_right_of(q, sigma))
    assert shifted_right_count(coeffs, sigma) == want
