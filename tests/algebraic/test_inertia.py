"""Inertia from Routh, the Cauchy index, ball arithmetic and root isolation agree."""

import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.balls import routh_right_count
from symstab.exact.cauchy import inertia_of_coefficients
from tests.oracle import X, flint_inertia, known_polynomial


def all_methods(coeffs):
    table = symstab.routh(coeffs)
    auto, simple_auto = inertia_of_coefficients(coeffs)
    cauchy, simple = inertia_of_coefficients(coeffs, method="cauchy")
    return tuple(table.inertia), tuple(auto), tuple(cauchy), table.verdict, simple


@settings(max_examples=1200)
@given(known_polynomial())
def test_constructed_polynomials(case):
    coeffs, expected, simple = case
    routh, auto, cauchy, verdict, simple_found = all_methods(coeffs)
    assert routh == auto == cauchy == expected
    assert simple_found == simple
    L, I, R = expected
    if R:
        assert verdict is symstab.Verdict.UNSTABLE
    elif I:
        assert verdict is (symstab.Verdict.MARGINALLY_STABLE if simple
                           else symstab.Verdict.UNSTABLE)
    else:
        assert verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE


@settings(max_examples=900)
@given(st.lists(st.integers(-20, 20), min_size=2, max_size=41).filter(lambda c: c[0] != 0))
def test_random_coefficients_against_root_isolation(coeffs):
    oracle = flint_inertia(coeffs)
    assume(oracle is not None)
    routh, auto, cauchy, _, _ = all_methods(coeffs)
    assert routh == auto == cauchy == oracle


@settings(max_examples=150)
@given(st.lists(st.integers(-50, 50), min_size=2, max_size=16).filter(lambda c: c[0] != 0))
def test_mpmath_roots_oracle(coeffs):
    """A second, uncertified oracle: mpmath roots at 60 digits, kept when clearly off-axis."""
    import mpmath

    with mpmath.workdps(60):
        try:
            roots, err = mpmath.polyroots(coeffs, maxsteps=400, extraprec=400, error=True)
        except mpmath.libmp.NoConvergence:
            assume(False)
        assume(err < 1e-30 and all(abs(r.real) > 1e-20 for r in roots))
        expected = (sum(r.real < 0 for r in roots), 0, sum(r.real > 0 for r in roots))
    assert tuple(symstab.inertia(coeffs, method="cauchy")) == expected


@settings(max_examples=200)
@given(known_polynomial(max_degree=25))
def test_ball_pass_without_flint_agrees(case):
    coeffs, (L, I, R), _ = case
    found = routh_right_count(coeffs, max_bits=2048, use_flint=False)
    if I == 0 and found is not None:
        assert found[0] == R
    with_flint = routh_right_count(coeffs, max_bits=2048)
    assert (found is None) == (with_flint is None) or I == 0
    if found is not None and with_flint is not None:
        assert found[0] == with_flint[0]


def test_ball_pass_refuses_zero_pivot():
    # s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10 has an exact zero pivot: never certified
    assert routh_right_count([1, 2, 2, 4, 11, 10], max_bits=4096) is None
    assert symstab.inertia([1, 2, 2, 4, 11, 10]) == symstab.Inertia(3, 0, 2)


def test_textbook_cases():
    assert symstab.inertia("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10") == symstab.Inertia(3, 0, 2)
    assert symstab.inertia("s^5 + 7s^4 + 6s^3 + 42s^2 + 8s + 56") == symstab.Inertia(1, 4, 0)


@pytest.mark.slow
def test_high_degree_stable_product():
    x = sp.Symbol("x")
    p = sp.Poly(1, x)
    for k in range(1, 61):
        p *= sp.Poly(x**2 + (k % 7 + 1) * x + k, x)
    coeffs = [int(c) for c in p.all_coeffs()]
    assert symstab.inertia(coeffs) == symstab.Inertia(120, 0, 0)
    unstable = [int(c) for c in (p * sp.Poly(x**2 - x + 3, x)).all_coeffs()]
    assert symstab.inertia(unstable) == symstab.Inertia(120, 0, 2)


def test_inertia_refuses_parameters_and_bad_method():
    with pytest.raises(symstab.VariableError):
        symstab.inertia("s^2 + K", var="s")
    with pytest.raises(symstab.InputError):
        symstab.inertia("s + 1", method="roots")


@settings(max_examples=40, deadline=None)
@given(known_polynomial(max_degree=60))
def test_square_free_split_gives_the_known_counts(case):
    """Past SQUARE_FREE_FROM the inertia is summed over flint's square-free factors: the
    counts and the simplicity of the axis roots are the known ones, and the same as the
    exact Cauchy-index path without the split."""
    coeffs, want, simple = case
    got, ok = inertia_of_coefficients(coeffs)
    assert tuple(got) == want
    if want[1]:
        assert ok == simple


def test_high_multiplicities_are_counted_at_once():
    got, simple = inertia_of_coefficients(sp.Poly((X**2 + 1) ** 3 * (X + 1) ** 400,
                                                  X).all_coeffs())
    assert tuple(got) == (400, 6, 0) and not simple
    assert symstab.stability("(s^2 + s + 1)^250 (s + 3)^500") is \
        symstab.Verdict.ASYMPTOTICALLY_STABLE
