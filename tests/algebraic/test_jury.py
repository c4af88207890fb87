"""The discrete-time (Bistritz) table: exact rows, counts against the bilinear map and
python-flint's certified roots, singular tables, parameters."""

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import flint_counts

import symstab
from symstab.errors import InputError


def variations(values):
    return sum(1 for a, b in zip(values, values[1:], strict=False) if (a > 0) != (b > 0))


@settings(max_examples=80, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=2, max_size=41).filter(lambda c: c[0] != 0))
def test_table_counts_agree_with_the_bilinear_map_and_flint(coeffs):
    t = symstab.jury(coeffs, "z")
    assert t.inertia == symstab.inertia(coeffs, "z", sense="discrete")
    if t.singular_row is None:  # Bistritz: outside = sign variations of T_k(1)
        assert t.inertia.outside == variations(t.values_at_one) and t.inertia.on == 0
        assert [len(r) for r in t.rows] == list(range(len(coeffs), 0, -1))
        for row in t.rows:  # every row is symmetric
            assert list(row) == list(reversed(row))
    want = flint_counts(coeffs)
    if want is not None:
        assert tuple(t.inertia) == want


def test_known_table():
    t = symstab.jury("z^3 - 1.2 z^2 + 0.5 z - 0.1")
    R = sp.Rational
    assert t.rows[0] == (R(9, 10), R(-7, 10), R(-7, 10), R(9, 10))
    assert t.values_at_one == (R(2, 5), R(8, 5), R(122, 55), R(14, 5))
    assert t.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    assert "T3(1) = 2/5" in str(t) and r"\toprule" in t.to_latex()


@pytest.mark.parametrize("p, kind, counts, verdict", [
    ("(z^2 + 1)(z - 1/3)", "zero_row", (1, 2, 0), "MARGINALLY_STABLE"),
    ("z - 1", "zero_at_one", (0, 1, 0), "MARGINALLY_STABLE"),
    ("z^3 - 3 z^2 - 2 z + 1", "zero_constant", (2, 0, 1), "UNSTABLE"),
    ("(z - 2)(z - 1/2)", "zero_row", (1, 0, 1), "UNSTABLE"),  # self-reciprocal
    ("(z + 1)^2 (z - 1/2)", "zero_row", (1, 2, 0), "UNSTABLE"),
])
def test_singular_tables_are_stopped_and_counted_exactly(p, kind, counts, verdict):
    t = symstab.jury(p)
    assert t.singular_kind == kind and t.singular_row is not None
    assert tuple(t.inertia) == counts and t.verdict.name == verdict
    assert "singular at" in str(t)


def test_parameters_give_the_rows_and_the_conditions():
    t = symstab.jury("z^2 + a z + b", "z")
    a, b = sp.symbols("a b")
    assert t.values_at_one[0] == 2 * a + 2 * b + 2 and t.inertia is None
    assert set(t.conditions.factors) == {a + b + 1, 1 - b, 1 - a + b}
    ten = symstab.jury("z^10 + a z^9 + 0.3 z^8 + b z^7 + 0.1 z^6 + 0.05 z^5 + 0.02 z^4 "
                       "+ 0.01 z^3 + 0.005 z^2 + 0.002 z + 0.001", "z")
    assert len(ten.rows) == 11 and ten.conditions.factors


def test_models_and_refusals():
    S = symstab.StateSpace([[0, 1], [-0.5, 1]], [[0], [1]], [[1, 0]], [[0]], dt=1)
    assert symstab.jury(S).verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    with pytest.raises(InputError, match="continuous-time system"):
        symstab.jury(symstab.StateSpace([[0, 1], [-0.5, 1]], [[0], [1]], [[1, 0]], [[0]]))
    assert symstab.jury([[0.5, 1], [0, 0.25]]).verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=2, max_size=16).filter(lambda c: c[0] != 0))
def test_table_counts_agree_with_the_paper_p10_argument_principle(coeffs):
    """The certified argument principle on |z| = 1 (the paper's P10 engine) counts the
    same roots inside as the exact table."""
    from fractions import Fraction

    from symstab.errors import PrecisionError
    from symstab.numeric.argument import disc_count

    t = symstab.jury(coeffs, "z")
    if t.inertia.on:
        return
    try:
        inside, _ = disc_count([Fraction(c) for c in coeffs])
    except PrecisionError:  # a root within rounding of the circle: the engine declines
        return
    assert inside == t.inertia.inside


@st.composite
def parametric(draw):
    n = draw(st.integers(1, 7))
    a, b = sp.symbols("a b")
    z = sp.Symbol("z")
    coeffs = [draw(st.integers(1, 4))] + [draw(st.integers(-6, 6)) for _ in range(n)]
    p = sum(c * z ** (n - k) for k, c in enumerate(coeffs))
    for g in (a, b)[: draw(st.integers(1, 2))]:
        k = draw(st.integers(0, n - 1))
        p += draw(st.sampled_from([1, -1, sp.Rational(1, 2), 3])) * g * z**k
    if draw(st.booleans()):
        p += a * b * z ** draw(st.integers(0, n - 1))
    return p / draw(st.sampled_from([1, 2, 3]))


@settings(max_examples=40, deadline=None)
@given(parametric())
def test_fraction_free_rows_equal_the_field_rows(p):
    """The fraction-free rows over the polynomial ring (flint's when installed) are the
    rows computed in the fraction field, entry by entry, and so are the values at 1."""
    from symstab.exact.jury import _rows
    from symstab.input.parse import as_polynomial

    poly = as_polynomial(p, var="z")
    table = symstab.jury(p, "z")
    ring = poly.domain
    K = ring.get_field() if ring.is_Ring else ring
    rows, stop, kind = _rows([K.convert_from(c, ring) for c in poly.domain_coeffs], K)
    assert (table.singular_row, table.singular_kind) == (stop, kind)
    assert len(table.rows) == len(rows)
    for got, want in zip(table.rows, rows, strict=True):
        assert len(got) == len(want)
        for x, y in zip(got, want, strict=True):
            assert sp.cancel(x - K.to_sympy(y)) == 0
    for x, r in zip(table.values_at_one, rows, strict=True):
        assert sp.cancel(x - K.to_sympy(sum(r, K.zero))) == 0


@settings(max_examples=25, deadline=None)
@given(parametric())
def test_rows_without_the_exact_division_shortcut_are_the_same(p):
    """Each row's numerator is divided by the previous denominator when that division is
    exact, then by one gcd with the pivot; with every division refused (the general gcd
    chain) the table is the same, entry by entry."""
    from unittest import mock

    from symstab.exact import jury as jury_module

    fast = symstab.jury(p, "z")
    with mock.patch.object(jury_module, "exact_quotients", lambda F, xs, g: None):
        slow = symstab.jury(p, "z")
    for got, want in zip(fast.rows, slow.rows, strict=True):
        for x, y in zip(got, want, strict=True):
            assert sp.cancel(x - y) == 0
    assert fast.conditions == slow.conditions
