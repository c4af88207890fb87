"""Irrational delays (τ = π, √2, log 2, …): enclosed in balls at the working precision of
the certified count, never rounded to a rational; verdicts against the closed-form
thresholds and the spectral collocation oracle."""

import math

import numpy as np
import pytest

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
    with pytest.raises(symstab.InputError, match="rational delays"):
        symstab.region("s + 1 + b exp(-pi s)", "s", "b")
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
