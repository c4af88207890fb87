"""Exact inertia of polynomials with real algebraic coefficients (ℚ(α), Sturm sequences
over the field, signs from isolating intervals): against the exact rational inertia of
the norm p·p̄ (the conjugate's counts add up to it), and numpy's roots away from the axis."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.cauchy import inertia_of_coefficients
from symstab.exact.number_field import AlgebraicPoint, field_inertia, field_of, points_of
from symstab.exact.routh import field_epsilon_table

R2 = sp.sqrt(2)
s = sp.Symbol("s")


def _inertia(coeffs):
    left, imaginary, right, simple = field_inertia(*field_of(coeffs))
    return symstab.Inertia(left, imaginary, right), simple


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.integers(-3, 3), st.integers(-2, 2)), min_size=2, max_size=5))
def test_the_counts_of_p_and_its_conjugate_add_up_to_the_norms(pairs):
    coeffs = [sp.Integer(1)] + [a + b * R2 for a, b in pairs]
    if all(b == 0 for _, b in pairs):
        return  # rational: nothing to test here
    conj = [c.subs(R2, -R2) for c in coeffs]
    p, pbar = sp.Poly(coeffs, s), sp.Poly(conj, s)
    norm = (p * pbar).all_coeffs()
    a, _ = _inertia(coeffs)
    b, _ = _inertia(conj)
    exact, _ = inertia_of_coefficients([sp.Rational(c) for c in norm])
    assert (a.left + b.left, a.imaginary + b.imaginary, a.right + b.right) == \
        (exact.left, exact.imaginary, exact.right), (coeffs, a, b, exact)
    roots = np.roots([float(c) for c in coeffs])
    if np.min(np.abs(roots.real)) > 1e-6:
        assert a.right == int(np.sum(roots.real > 0)) and a.imaginary == 0


@pytest.mark.parametrize(("text", "expected", "verdict"), [
    ("s^2 + sqrt(2) s + 1", (2, 0, 0), "ASYMPTOTICALLY_STABLE"),
    ("s^2 - sqrt(2) s + 1", (0, 0, 2), "UNSTABLE"),
    ("s^2 + sqrt(2)", (0, 2, 0), "MARGINALLY_STABLE"),
    ("s^4 + (2 sqrt(2) - 2) s^2 + 3 - 2 sqrt(2)", (0, 4, 0), "UNSTABLE"),  # double ±i·r
    ("s^3 + 2^(1/3) s^2 + s + 1", (3, 0, 0), "ASYMPTOTICALLY_STABLE"),
    ("s^3 + (sqrt(2) + sqrt(3)) s^2 + 5 s + 1", (3, 0, 0), "ASYMPTOTICALLY_STABLE"),
])
def test_stability_and_inertia_are_exact_in_the_field(text, expected, verdict):
    assert tuple(symstab.inertia(text)) == expected
    assert symstab.stability(text).name == verdict


def test_an_algebraic_point_decides_signs_exactly():
    (pt, _), = [(p, r) for p, r in points_of(sp.Poly(s**2 - 2, s)) if p.lo > 0]
    x = pt.x
    assert pt.sign(x - sp.Rational(14142135623730950, 10**16)) == 1
    assert pt.sign(x - sp.Rational(14142135623730951, 10**16)) == -1
    assert pt.sign(x**2 - 2) == 0
    assert isinstance(pt, AlgebraicPoint)


def test_routh_tables_in_the_number_field_match_the_symbolic_table():
    """The rows equal the symbolic table of s³ + c s² + d s + 1 at c = √2, d = √3 (the
    parametric table, substituted), and the verdict agrees with the exact inertia."""
    t = symstab.routh("s^3 + sqrt(2) s^2 + sqrt(3) s + 1")
    c, d = sp.symbols("c d")
    sym = symstab.routh("s^3 + c s^2 + d s + 1", "s")
    for row, srow in zip(t.rows, sym.rows, strict=True):
        srow = list(srow) + [0] * (len(row) - len(srow))
        for x, y in zip(row, srow, strict=True):
            assert sp.simplify(x - sp.sympify(y).subs({c: R2, d: sp.sqrt(3)})) == 0
    assert t.inertia == symstab.Inertia(3, 0, 0) and t.verdict.name == "ASYMPTOTICALLY_STABLE"
    assert "\\sqrt{2}" in t.to_latex()


def test_the_epsilon_method_over_the_number_field():
    # a row of zeros: the auxiliary polynomial √2 s² + 2√2 holds the axis pair ±i√2
    t = symstab.routh("s^3 + sqrt(2) s^2 + 2 s + 2 sqrt(2)")
    assert [e.kind for e in t.special] == ["zero_row"]
    assert t.inertia == symstab.Inertia(1, 2, 0) == \
        symstab.inertia("s^3 + sqrt(2) s^2 + 2 s + 2 sqrt(2)")
    # a zero pivot: ε → 0+, the signs of (2ε − √2)/ε decided in ℚ(√2)
    t = symstab.routh("s^4 + s^3 + 2 s^2 + 2 s + sqrt(2)")
    assert t.epsilon is not None and [e.kind for e in t.special] == ["zero_pivot"]
    assert t.first_column[3] == (2 * t.epsilon - R2) / t.epsilon
    assert t.inertia == symstab.Inertia(2, 0, 2)
    assert t.verdict is symstab.Verdict.UNSTABLE
    rows, eps, events, signs = field_epsilon_table([1, 1, 2, 2, R2], s)
    assert signs == [1, 1, 1, -1, 1]


@settings(max_examples=40, deadline=None)
@given(st.tuples(st.integers(-3, 3), st.integers(-2, 2)),
       st.tuples(st.integers(-3, 3), st.integers(-2, 2)),
       st.tuples(st.integers(-3, 3), st.integers(-2, 2)))
def test_zero_pivots_in_the_number_field_against_numpy(x, y, z):
    """s⁴ + x s³ + y s² + x·y s + z: the s² pivot vanishes (x, y, z ∈ ℚ(√2)); the
    table's inertia against numpy's roots, and the ε-column's sign changes against it
    when no roots are symmetric about 0 (where the ε-method alone is exact)."""
    X, Y, Z = (a + b * R2 for a, b in (x, y, z))
    if X == 0 or Z == 0:
        return
    coeffs = [sp.Integer(1), X, Y, sp.expand(X * Y), Z]
    t = symstab.routh(sp.Add(*[c * s ** (4 - k) for k, c in enumerate(coeffs)]), "s")
    roots = np.roots([float(c) for c in coeffs])
    if np.min(np.abs(roots.real)) < 1e-6:
        assert t.inertia.imaginary > 0 or np.min(np.abs(roots.real)) > 0
        return
    assert t.inertia.right == int(np.sum(roots.real > 0))
    assert t.inertia.left == int(np.sum(roots.real < 0))
    symmetric = min(abs(a + b) for i, a in enumerate(roots) for b in roots[i + 1:])
    if symmetric > 1e-6:
        *_, signs = field_epsilon_table(coeffs, s)
        assert sum(a != b for a, b in zip(signs, signs[1:], strict=False)) == t.inertia.right


def test_hurwitz_minors_with_algebraic_coefficients():
    h = symstab.hurwitz("s^3 + sqrt(2) s^2 + sqrt(3) s + 1")
    assert h.minors == (R2, sp.sqrt(6) - 1, sp.sqrt(6) - 1)
    assert h.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    rational = symstab.hurwitz("s^3 + 2 s^2 + 3 s + 1")
    same = symstab.hurwitz("s^3 + 2 s^2 + 3 s + 1 + sqrt(2) - sqrt(2)")
    assert same.minors == rational.minors
