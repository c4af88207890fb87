"""Conditions and regions in parameters of polynomials with real algebraic constants
(issue 25, item 5): exact, the constants kept, every sign decided in the number field."""

import functools
from fractions import Fraction

import mpmath
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab

a = sp.Symbol("a")


@pytest.mark.parametrize("f, factors, region", [
    ("s^2 + sqrt(2) a s + 1", (sp.sqrt(2) * a,), sp.Interval.open(0, sp.oo)),
    ("s^3 + a s^2 + sqrt(2) s + 1", (a, sp.sqrt(2) * a - 1),
     sp.Interval.open(sp.sqrt(2) / 2, sp.oo)),
    ("s^3 + sqrt(2) s^2 + a s + sqrt(3)", None, sp.Interval.open(sp.sqrt(6) / 2, sp.oo)),
    ("s^3 + a s^2 + 2 s + 2^(1/3)", None,
     sp.Interval.open(sp.Rational(1, 2) ** sp.Rational(2, 3), sp.oo)),
])
def test_exact_conditions_and_region(f, factors, region):
    c = symstab.conditions(f, "s")
    if factors is not None:
        assert set(c.factors) == set(factors)
    r = symstab.region(f, "s", "a")
    assert isinstance(r, sp.Interval) and r.left_open
    assert sp.simplify(r.start - region.start) == 0 and r.end == region.end


def test_holds_is_exact_at_the_boundary():
    c = symstab.conditions("s^3 + a s^2 + sqrt(2) s + 1", "s")
    assert not c.holds({"a": sp.sqrt(2) / 2})          # on the boundary: not stable
    assert c.holds({"a": sp.sqrt(2) / 2 + sp.Rational(1, 10 ** 30)})
    assert not c.holds({"a": Fraction(7071067811865475, 10 ** 16)})  # just below √2/2


def test_discrete_sense_with_a_constant():
    assert symstab.region("z^2 + a z + sqrt(2)/2", "z", "a", sense="discrete") == \
        sp.Interval.open(-1 - sp.sqrt(2) / 2, 1 + sp.sqrt(2) / 2)


TWO = "s^3 + a s^2 + (sqrt(2) + a) s + 2^(1/3)"


@functools.cache
def two_constants() -> sp.Set:
    return symstab.region(TWO, "s", "a")


@settings(max_examples=30)
@given(st.fractions(min_value=-3, max_value=3, max_denominator=40))
def test_region_agrees_with_the_exact_verdict_at_points(x):
    f = TWO
    r = two_constants()
    v = sp.Rational(x.numerator, x.denominator)
    stable = symstab.stability(f, "s", at={"a": v}) == symstab.Verdict.ASYMPTOTICALLY_STABLE
    assert stable == bool(r.contains(v))


# -- transcendental constants (π, e, log 2) with parameters: conditions with the constants
# -- in them, every sign of a constant certified by balls, never guessed

@pytest.mark.parametrize(("f", "region"), [
    ("s^3 + a s^2 + pi s + 1", sp.Interval.open(1 / sp.pi, sp.oo)),
    ("s^3 + a s^2 + exp(1) s + a^2", sp.Interval.open(0, sp.E)),
    ("s^4 + 2 s^3 + a s^2 + pi s + 1", sp.Interval.open((4 + sp.pi**2) / (2 * sp.pi), sp.oo)),
    ("s^2 + (a - pi) s + log(2)", sp.Interval.open(sp.pi, sp.oo)),
    ("s^3 + (pi - 3) s^2 + a s + 1", sp.Interval.open(1 / (sp.pi - 3), sp.oo)),
])
def test_transcendental_constants_give_exact_regions(f, region):
    r = symstab.region(f, "s", "a")
    assert isinstance(r, sp.Interval) and r.left_open and r.right_open, r
    assert sp.simplify(r.inf - region.inf) == 0 and (
        r.sup == region.sup or sp.simplify(r.sup - region.sup) == 0), r


def test_transcendental_conditions_at_the_boundary_are_certified():
    c = symstab.conditions("s^3 + a s^2 + pi s + 1", "s")
    assert c.holds({"a": sp.Rational(32, 100)}) and not c.holds({"a": sp.Rational(31, 100)})
    assert not c.holds({"a": 1 / sp.pi})  # exactly on the boundary: 0 > 0 fails, exactly
    assert c.holds({"a": 1 / sp.pi + sp.Rational(1, 10**40)})
    assert not c.holds({"a": 1 / sp.pi - sp.Rational(1, 10**40)})
    # π·a − 1 on the boundary, written another way, is decided by the certified sign
    assert not c.holds({"a": sp.Rational(113, 355)})  # 355/113 > π: π·113/355 < 1


def test_a_transcendental_zero_is_a_precision_error_never_a_sign():
    with pytest.raises(symstab.PrecisionError, match="not decided"):
        symstab.conditions("s^2 + (log(4) - 2 log(2)) s + a", "s")
    # sympy's own exact evaluation takes sin(π) = 0: then the answer is exact
    assert symstab.region("s^2 + sin(pi) s + a", "s", "a") == sp.S.EmptySet


def test_transcendental_regions_refuse_what_has_no_closed_form():
    with pytest.raises(symstab.InputError, match="no closed form"):
        symstab.region("s^3 + a s^2 + a^3 s + pi", "s", "a")
    with pytest.raises(symstab.InputError, match="one parameter"):
        symstab.region("s^3 + a s^2 + b s + pi", "s", ("a", "b"))


@settings(max_examples=30, deadline=None)
@given(st.fractions(min_value=-4, max_value=4, max_denominator=40))
def test_transcendental_region_against_50_digit_roots(x):
    """The verdict from the region at a rational point against mpmath's roots at 50
    digits (π in the coefficients)."""
    r = symstab.region("s^4 + 2 s^3 + a s^2 + pi s + 1", "s", "a")
    a = sp.Rational(x.numerator, x.denominator)
    with mpmath.workdps(50):
        roots = mpmath.polyroots([1, 2, mpmath.mpf(a.p) / a.q, mpmath.pi, 1], maxsteps=200,
                                 extraprec=200)
        top = max(mpmath.re(z) for z in roots)
    if abs(top) < mpmath.mpf(10) ** -30:
        return
    assert (a in r) == (top < 0), (a, top)
