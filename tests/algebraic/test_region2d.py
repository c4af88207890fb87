"""Two-parameter regions: every cell is what it says.  The oracle is the exact inertia
at the point (Cauchy index), the point located in the decomposition through the result
itself (``cell_at``), so that a wrong cell, a missing split or a dropped boundary root
is caught wherever it is."""

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.cauchy import inertia_of_coefficients

a, b, s = sp.symbols("a b s")


def exact_right(poly: str, x, y) -> int | None:
    p = symstab.input.parse.as_polynomial(poly, "s")
    coeffs = [sp.Rational(c.subs({a: x, b: y})) for c in p.coeffs]
    if coeffs[0] == 0:
        return None
    return inertia_of_coefficients(coeffs)[0].right


def test_a_boundary_root_at_the_edge_of_its_interval_is_kept():
    # Δ = −2a² + 6ab − 4a − b² + 6b − 2 runs through the box: not one stable cell
    f = "s^4 + (a+1) s^3 + 6 s^2 + b s + 2"
    r = symstab.region(f, "s", ("a", "b"), bounds=((0, 4), (0, 4)))
    assert len(r.cells) >= 2
    assert r.stable_at(2, sp.Rational(1, 2)) is False   # roots 0.045 ± 0.578i
    assert r.right_at(2, sp.Rational(1, 2)) == exact_right(f, 2, sp.Rational(1, 2)) == 2
    assert r.stable_at(2, 3) is True


def test_strips_split_where_a_curve_leaves_through_the_top_or_bottom():
    f = "s^3 + a s^2 + (2b + 3) s + 2a + b + 1"
    r = symstab.region(f, "s", ("a", "b"), bounds=((0, 4), (0, 4)))
    x, y = sp.Rational(31, 48), sp.Rational(8, 25)
    cell = r.cell_at(x, y)
    assert cell is not None and cell.right == exact_right(f, x, y)
    assert r.stable_at(x, y) is False


def test_cells_are_printed_as_what_they_are():
    r = symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"), bounds=((0, 4), (0, 4)))
    text = str(r)
    assert "1/a < b < 4" in text and "0 < b < 1/a" in text
    assert "b 0..1/2" not in text and "bounded by a*b - 1 = 0" in text
    assert r"\frac{1}{a} < b < 4" in r.to_latex()
    assert r.stable_at(0.5, 1) is False and r.stable_at(2, 1) is True
    assert r.stable_at(1, 1) is False  # on the curve ab = 1: a pair on the axis
    cells = r.to_dict()["cells"]
    assert any(c["lower"] and c["lower"]["explicit"] == "1/a" for c in cells)


def test_a_curve_not_solvable_for_b_is_named_by_its_root():
    r = symstab.region("s^3 + (a + b^3) s^2 + s + b^3 - b + 3", "s", ("a", "b"),
                       bounds=((-2, 2), (-2, 2)))
    sections = [c.upper for c in r.cells if c.upper is not None and c.upper.explicit is None]
    if sections:
        assert "root in b of" in str(r)
    for x, y in [(0, 0), (1, -1), (-1, sp.Rational(1, 3)), (sp.Rational(3, 2), 1)]:
        assert r.right_at(x, y) == exact_right(str(r.polynomial).replace("**", "^"), x, y)


@st.composite
def affine_cubics(draw):
    c = st.integers(-3, 3)
    terms = []
    for power in (2, 1, 0):
        terms.append(f"({draw(c)} + {draw(c)} a + {draw(c)} b) s^{power}")
    lead = draw(st.sampled_from(["1", "(2 + a^2)", "(1 + b^2)"]))
    return f"{lead} s^3 + " + " + ".join(terms)


@settings(max_examples=40, deadline=None)
@given(affine_cubics(), st.integers(-4, 0), st.integers(1, 4), st.integers(-4, 0),
       st.integers(1, 4), st.lists(st.tuples(st.fractions(-4, 4, max_denominator=60),
                                             st.fractions(-4, 4, max_denominator=60)),
                                   min_size=6, max_size=6))
def test_the_cell_holding_a_random_point_has_its_exact_count(f, lo1, hi1, lo2, hi2, points):
    r = symstab.region(f, "s", ("a", "b"), bounds=((lo1, hi1), (lo2, hi2)))
    for x, y in points:
        x, y = sp.Rational(x.numerator, x.denominator), sp.Rational(y.numerator, y.denominator)
        if not (lo1 < x < hi1 and lo2 < y < hi2):
            continue
        want = exact_right(f, x, y)
        cell = r.cell_at(x, y)
        if cell is None:  # on a boundary: the point itself is exact
            assert r.right_at(x, y) == want
            continue
        assert cell.right == want, (f, x, y, cell)
        assert r.stable_at(x, y) is (want == 0 and cell.stable)


def test_point_queries_refuse_what_is_not_a_point():
    r = symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"), bounds=((0, 4), (0, 4)))
    with pytest.raises(symstab.SymstabError):
        r.stable_at("a", 1)
    with pytest.raises(symstab.SymstabError):
        r.stable_at(float("nan"), 1)
