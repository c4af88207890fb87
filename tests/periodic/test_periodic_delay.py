"""Periodic delays (P11): the Taylor reduction, its failure, and the direct check."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from symstab import Verdict, mikhailov, stability
from symstab.errors import InputError, VariableError
from symstab.periodic.delays import delay_floquet, periodic_delay

s = sp.Symbol("s")
RATES = [(Fraction(1), Fraction(1, 2)), (Fraction(2), Fraction(3, 10)), (Fraction(1, 2), 3),
         (Fraction(3), Fraction(1, 5)), (Fraction(1), Fraction(6, 5)), (Fraction(5, 4), 1)]


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("c,tau", RATES)
def test_one_or_two_terms_give_stable_iff_c_tau_below_one(order, c, tau):
    r = periodic_delay("s + c exp(-s tau)", str(tau), order=order, var="s", at={"c": str(c)})
    c_, t_ = sp.Rational(c), sp.Rational(tau)
    series = sum((-t_ * s) ** m / sp.factorial(m) for m in range(order + 1))
    assert sp.expand(r.equation - (s + c_ * series)) == 0
    expected = Verdict.ASYMPTOTICALLY_STABLE if c * tau < 1 else Verdict.UNSTABLE
    assert stability(r.equation, "s") is expected  # exact (Routh)
    assert r.floquet().verdict is expected           # through the periodic machinery


@pytest.mark.parametrize("order", [3, 4, 5])
@pytest.mark.parametrize("c,tau", RATES)
def test_three_or_more_terms_give_unstable_for_all(order, c, tau):
    r = periodic_delay("s + c exp(-s tau)", str(tau), order=order, var="s", at={"c": str(c)})
    assert stability(r.equation, "s") is Verdict.UNSTABLE


def test_order_one_conditions_are_c_tau_below_one():
    # the same reduction with symbolic c, τ (done by hand here: the function needs numbers)
    c, tau = sp.symbols("c tau", positive=True)
    from symstab import conditions

    eq = sp.expand(s + c * (1 - tau * s))
    factors = conditions(eq, "s").factors
    assert any(sp.simplify(f - (1 - c * tau)) == 0 for f in factors)


@pytest.mark.parametrize("c,tau", [(1, "0.5"), (1, "1.2"), (1, "1.5"), (1, "1.65"), (2, "1")])
def test_check_compares_with_the_delay_equation(c, tau):
    r = periodic_delay("s + c exp(-s tau)", tau, order=2, var="s", at={"c": c})
    ch = r.check()
    truth = Verdict.ASYMPTOTICALLY_STABLE if c * float(tau) < np.pi / 2 else Verdict.UNSTABLE
    assert ch.direct is truth
    reduced = Verdict.ASYMPTOTICALLY_STABLE if c * float(tau) < 1 else Verdict.UNSTABLE
    assert ch.reduction is reduced
    assert ch.agree == (truth is reduced)
    if not ch.agree:
        assert "DISAGREE" in ch.message and "not a bound" in ch.message


def test_semidiscretisation_converges_to_the_exponential_of_the_root():
    # y' = −y(t − 1): λ0 = W_0(−1); over the period 2π the multiplier is e^{2πλ0}
    import mpmath

    lam = complex(mpmath.lambertw(-1))
    errors = []
    for steps in (100, 200, 400):
        d = delay_floquet("s + exp(-s tau)", 1, var="s", steps=steps)
        errors.append(abs(d.spectral_radius - np.exp(2 * np.pi * lam.real)))
        assert errors[-1] <= 2 * d.error + 1e-12
    assert errors[1] / errors[2] > 3  # second order


def _mathieu_closed_form(delta: float, b: float) -> bool:
    """ÿ + δy = b·y(t − 2π) (delayed Mathieu with ε = κ = 0) is asymptotically stable iff
    k²/4 < δ < (k + 1)²/4, (−1)^k b > 0 and |b| < min(δ − k²/4, (k + 1)²/4 − δ) for some
    k ≥ 0 (Insperger and Stépán 2002: the triangles of the stability chart)."""
    if delta <= 0:
        return False
    k = int(np.floor(2 * np.sqrt(delta)))
    return (-1) ** k * b > 0 and abs(b) < min(delta - k**2 / 4, (k + 1) ** 2 / 4 - delta)


POINTS = [(0.1, 0.05), (0.1, -0.05), (0.2, 0.02), (0.6, -0.2), (0.6, 0.2), (0.9, -0.05),
          (1.5, 0.2), (1.5, -0.2), (2.5, -0.1), (0.125, 0.2), (3.0, 0.5), (-0.5, 0.1),
          (0.6, -0.4), (1.8, 0.3)]


@pytest.mark.parametrize("delta,b", POINTS)
def test_delayed_mathieu_closed_form(delta, b):
    expected = _mathieu_closed_form(delta, b)
    f = f"s^2 + {delta} - ({b}) exp(-s tau)"
    d = delay_floquet(f, "2 pi", var="s", steps=200)
    assert d.verdict is (Verdict.ASYMPTOTICALLY_STABLE if expected else Verdict.UNSTABLE)
    # and the certified quasi-polynomial count for the constant-coefficient case, in the
    # time unit 2π (μ = 2πλ: μ² + 4π²δ − 4π²b e^{−μ}; 4π² to 25 digits, points are far
    # from the boundaries)
    k = sp.N(4 * sp.pi**2, 25)
    m = mikhailov(f"s^2 + {sp.N(k * delta, 25)} - ({sp.N(k * b, 25)}) exp(-s)", "s")
    assert (m.verdict is Verdict.ASYMPTOTICALLY_STABLE) == expected


def test_periodic_delay_reduction_and_check_agree_for_short_delays():
    r = periodic_delay("s + exp(-s tau)", "0.1", "0.05", 3, order=2, var="s")
    ch = r.check()
    assert ch.agree and ch.direct is Verdict.ASYMPTOTICALLY_STABLE
    assert r.error_estimate == pytest.approx(0.15**3 / 6, rel=1e-6)


def test_bad_inputs():
    with pytest.raises(InputError, match="a| < τ0|\\|a\\|"):
        periodic_delay("s + exp(-s tau)", 1, 2, var="s")
    with pytest.raises(InputError, match="order"):
        periodic_delay("s + exp(-s tau)", 1, order=0, var="s")
    with pytest.raises(InputError, match="one delay"):
        periodic_delay("s + exp(-s tau) + exp(-2 s)", 1, var="s")
    with pytest.raises(VariableError):
        periodic_delay("s + c exp(-s tau)", 1, var="s")
    with pytest.raises(InputError, match="neutral"):
        delay_floquet("s + s exp(-s tau) + 1", 1, var="s")
    with pytest.raises(InputError, match="not periodic"):
        delay_floquet("s^2 + 1 + cos(3 t / 2) - 0.1 exp(-s tau)", 1, omega=1, var="s")
    with pytest.raises(InputError, match="steps"):
        delay_floquet("s + exp(-s tau)", 1, var="s", steps=3)
