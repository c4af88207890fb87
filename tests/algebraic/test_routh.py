"""Routh tables: regular, ε-method, rows of zeros, symbolic; rendering."""

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.minors import ff_rows
from symstab.exact.routh import _field_routh

s, K, eps = sp.Symbol("s"), sp.Symbol("K"), sp.Symbol("epsilon", positive=True)
V = symstab.Verdict


def test_zero_pivot_textbook_case():
    t = symstab.routh("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10")
    assert [e.kind for e in t.special] == ["zero_pivot"]
    assert t.special[0].power == 3
    assert t.epsilon is not None and t.rows[2][0] == t.epsilon
    assert t.inertia == symstab.Inertia(3, 0, 2)
    assert t.verdict is V.UNSTABLE


def test_zero_row_textbook_case():
    t = symstab.routh("s^5 + 7s^4 + 6s^3 + 42s^2 + 8s + 56")
    assert [e.kind for e in t.special] == ["zero_row"]
    assert sp.expand(t.special[0].auxiliary - (7 * s**4 + 42 * s**2 + 56)) == 0
    assert t.rows[2] == (28, 84)  # derivative of the auxiliary polynomial
    assert t.inertia == symstab.Inertia(1, 4, 0)
    assert t.verdict is V.MARGINALLY_STABLE


def test_axis_roots_hidden_by_epsilon():
    # the ε-method alone never meets a zero row here and would miss ±i
    t = symstab.routh("(s - 2)(s + 1)^2 (s^2 + 1)")
    assert t.inertia == symstab.Inertia(2, 2, 1)


def test_repeated_axis_roots_are_unstable():
    t = symstab.routh("(s^2 + 1)^2 (s + 1)")
    assert t.inertia == symstab.Inertia(1, 4, 0)
    assert t.verdict is V.UNSTABLE
    assert symstab.routh("s^2 (s + 1)").verdict is V.UNSTABLE
    assert symstab.routh("s (s + 1)").verdict is V.MARGINALLY_STABLE


def test_regular_table_entries():
    t = symstab.routh("s^3 + 3s^2 + 3s + 1")
    assert t.rows == ((1, 3), (3, 1), (sp.Rational(8, 3),), (1,))
    assert t.first_column == (1, 3, sp.Rational(8, 3), 1)
    assert t.verdict is V.ASYMPTOTICALLY_STABLE and not t.special


def test_negative_leading_coefficient():
    assert symstab.routh("-s^2 - 3s - 2").verdict is V.ASYMPTOTICALLY_STABLE
    assert symstab.routh([-1, -3, 2]).inertia == symstab.Inertia(1, 0, 1)


def test_rational_coefficients_shown_as_typed():
    t = symstab.routh("s^2/2 + s + 1")
    assert t.rows[0] == (sp.Rational(1, 2), 1)


def test_symbolic_table_conditions_and_degenerate_values():
    t = symstab.routh("s^3 + 3s^2 + 2s + K", var="s")
    assert t.verdict is None and t.inertia is None
    assert t.rows[2] == (2 - K / 3,)
    assert t.conditions.factors == (K, 6 - K)
    assert t.degenerate_values == (6,)


def test_symbolic_zero_row():
    t = symstab.routh("s^4 + K s^2 + 1", var="s")
    assert [e.kind for e in t.special][0] == "zero_row"
    # all odd coefficients vanish: never asymptotically stable
    assert t.conditions.factors == (0,)
    assert symstab.region("s^4 + K s^2 + 1", "s", "K") == sp.S.EmptySet


@settings(max_examples=200)
@given(st.lists(st.integers(-30, 30), min_size=2, max_size=16).filter(lambda c: c[0] != 0))
def test_fraction_free_rows_are_the_textbook_rows(coeffs):
    """G_i / Δ_{i−1} from the fraction-free recursion equals the field table."""
    ring = sp.ZZ
    rows, regular = ff_rows([ring(c) for c in coeffs], ring)
    if not regular:
        return
    field = _field_routh([sp.QQ(c) for c in coeffs], sp.QQ, s)
    assert not field.events
    for i, row in enumerate(rows):
        scale = 1 if i < 2 else rows[i - 1][0]
        assert [sp.Rational(int(c), int(scale)) for c in row] == \
            [sp.Rational(c) for c in field.rows[i]]


def test_text_rendering_exact():
    assert str(symstab.routh("s^2 + 2s + 3")) == (
        "Routh table of s**2 + 2*s + 3\n"
        "s^2  1  3\n"
        "s^1  2\n"
        "s^0  3\n"
        "roots: left 2, imaginary 0, right 0\n"
        "verdict: asymptotically stable")


def test_latex_rendering_exact():
    assert symstab.routh("s^2 + 2s + 3").to_latex() == (
        "\\begin{tabular}{lcc}\n\\toprule\n"
        "$s^{2}$ & $1$ & $3$ \\\\\n"
        "$s^{1}$ & $2$ &  \\\\\n"
        "$s^{0}$ & $3$ &  \\\\\n"
        "\\bottomrule\n\\end{tabular}\n\n\\smallskip verdict: asymptotically stable")


def test_to_dict_is_json():
    import json

    d = symstab.routh("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10").to_dict()
    text = json.dumps(d)
    assert d["verdict"] == "unstable" and d["inertia"] == {"left": 3, "imaginary": 0,
                                                          "right": 2}
    assert "epsilon" in text


def test_at_substitutes_values():
    assert symstab.routh("s^3 + 3s^2 + 2s + K", var="s", at={"K": 7}).verdict is V.UNSTABLE
    assert symstab.routh("s^3 + 3s^2 + 2s + K", var="s", at={"K": 6}).verdict \
        is V.MARGINALLY_STABLE


@pytest.mark.parametrize("text", ["s^4 + 2s^3 + 3s^2 + 4s + 5", "s^6 + s^5 + 3s^4 + 2s^3 + s + 1"])
def test_routh_agrees_with_hurwitz(text):
    assert symstab.routh(text).verdict is symstab.hurwitz(text).verdict


_MONOMIALS = st.dictionaries(
    st.tuples(*[st.integers(0, 3)] * 5),
    st.fractions(min_value=-9, max_value=9, max_denominator=4).filter(lambda q: q != 0),
    max_size=15)


@settings(max_examples=300)
@given(_MONOMIALS, st.sampled_from([sp.ZZ, sp.QQ]))
def test_fast_expression_builder_is_sympys_canonical_form(terms, ground):
    """poly_expr assembles canonical Mul/Add with _from_args; it must equal as_expr exactly
    (same args, same hash), or cached expressions and conditions would compare unequal."""
    from symstab.exact.domain import poly_expr

    ring = ground[sp.symbols("a b c d e")].ring
    if ground.is_ZZ:
        terms = {m: int(q.numerator) for m, q in terms.items()}
    x = ring.from_dict({m: ground.convert(sp.Rational(str(q))) for m, q in terms.items()})
    fast, ref = poly_expr(ring.symbols, x.items(), ground), x.as_expr()
    assert fast == ref and hash(fast) == hash(ref) and sp.srepr(fast) == sp.srepr(ref)


@settings(max_examples=200)
@given(st.lists(st.tuples(st.sampled_from([1, -1, 2, -3, sp.Rational(3, 7), sp.pi, 0.5]),
                          st.lists(st.tuples(st.sampled_from(list(sp.symbols("a b c x_1"))
                                                             + [sp.Dummy("d")]),
                                             st.sampled_from([1, 2, 3, -1, sp.Rational(1, 2)])),
                                   min_size=1, max_size=4)),
                min_size=1, max_size=25))
def test_the_cached_sort_key_orders_like_basic_compare(terms):
    from sympy.core.basic import _args_sortkey

    from symstab.exact.domain import canonical_key

    exprs = list({sp.Mul(c, *(g**e for g, e in fs)) for c, fs in terms})
    assert sorted(exprs, key=canonical_key) == sorted(exprs, key=_args_sortkey)
