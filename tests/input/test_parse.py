"""The strict grammar and the coercion of every accepted input."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

import symstab
from symstab.input.parse import as_matrix, as_polynomial, coerce_number, parse_expr

s, K, lam, tau = sp.symbols("s K lambda tau")


@pytest.mark.parametrize("text, expected", [
    ("2s^2 + 3s + 1", 2 * s**2 + 3 * s + 1),
    ("3 s^2", 3 * s**2),
    ("2(s+1)", 2 * s + 2),
    ("(s+1)(s+2)", (s + 1) * (s + 2)),
    ("s**3 - s^2", s**3 - s**2),
    ("-s^2", -s**2),
    ("2^-1 s", s / 2),
    ("s^2^1", s**2),
    ("λ^2 + 1", lam**2 + 1),
    ("lambda^2 + 1", lam**2 + 1),
    ("exp(-λ τ)", sp.exp(-lam * tau)),
    ("e^(-s tau)", sp.exp(-s * tau)),
    ("sqrt(2) + sin(s) + cos(s)", sp.sqrt(2) + sp.sin(s) + sp.cos(s)),
    ("1.5e-1 s", sp.Rational(3, 20) * s),
    (".5 s + 1/3", s / 2 + sp.Rational(1, 3)),
    ("2 pi", 2 * sp.pi),
])
def test_grammar(text, expected):
    assert sp.expand(parse_expr(text).expr - expected) == 0


def test_decimals_are_exact_and_reported():
    parsed = parse_expr("0.1 s + 1")
    assert parsed.had_decimals
    assert parsed.expr.coeff(s) == sp.Rational(1, 10)
    assert not parse_expr("s + 1").had_decimals


@pytest.mark.parametrize("text, position", [
    ("s^2 + @", 6),
    ("s +", 3),
    ("(s + 1", 6),
    ("s + 1)", 5),
    ("2 3", 2),
    ("exp s", 4),
    ("s ^ 100001", 2),
    ("os.system", 2),
    ("__import__('os')", 11),
    ("s; 1", 1),
    ("1/0", 1),
])
def test_parse_errors_name_the_position(text, position):
    with pytest.raises(symstab.ParseError) as info:
        parse_expr(text)
    assert info.value.position == position
    assert isinstance(info.value, ValueError)
    assert info.value.text == text


def test_no_eval_of_python():
    with pytest.raises(symstab.ParseError):
        parse_expr("().__class__")
    with pytest.raises(symstab.ParseError):
        parse_expr("lambda x: x")  # 'lambda' is λ; ':' is not in the grammar


def test_coefficient_lists_highest_degree_first():
    p = as_polynomial([1, Fraction(1, 2), 0.25, "3/4", sp.Rational(1, 5), np.int64(2)])
    assert p.coeffs == (1, sp.Rational(1, 2), sp.Rational(1, 4), sp.Rational(3, 4),
                        sp.Rational(1, 5), 2)
    assert p.floats_converted
    assert p.var == lam


def test_float_is_the_exact_binary_rational():
    p = as_polynomial([1, 0.1])
    assert p.coeffs[1] == sp.Rational(0.1) != sp.Rational(1, 10)


def test_sympy_inputs():
    assert as_polynomial(sp.Poly(s**2 + 1, s)).coeffs == (1, 0, 1)
    assert as_polynomial(s**2 + K * s + 1, var="s").params == (K,)
    assert as_polynomial(sp.Float(0.5) * s + 1).floats_converted


@pytest.mark.parametrize("bad, error", [
    ("", symstab.ParseError),
    ("0", symstab.DegenerateError),
    ("3", symstab.DegenerateError),
    ([0, 1, 2], symstab.DegenerateError),
    ([], symstab.InputError),
    ([1, float("nan")], symstab.InputError),
    ([1, float("inf")], symstab.InputError),
    ("1/s", symstab.NotPolynomialError),
    ("sin(s)", symstab.NotPolynomialError),
    ("s^(1/2)", symstab.NotPolynomialError),
    ("s^2 + sin(K) s", symstab.VariableError),
    ("s + K", symstab.VariableError),
    ([1, True], symstab.InputError),
    (object(), symstab.InputError),
])
def test_bad_polynomials(bad, error):
    with pytest.raises(error):
        as_polynomial(bad)


def test_non_polynomial_coefficient_in_parameters():
    with pytest.raises(symstab.NotPolynomialError):
        as_polynomial("s^2 + sin(K) s + 1", var="s")


def test_leading_coefficient_vanishing_at_given_values():
    with pytest.raises(symstab.DegenerateError, match="vanishes"):
        as_polynomial("(K - 1) s^2 + s + 1", var="s", at={"K": 1})
    assert as_polynomial("(K - 1) s^2 + s + 1", var="s", at={"K": 2}).coeffs == (1, 1, 1)


def test_variable_not_present():
    with pytest.raises(symstab.VariableError):
        as_polynomial("s^2 + 1", var="z")


def test_matrices():
    M, floats = as_matrix(np.array([[0, 1], [-2, -3]]))
    assert M == sp.Matrix([[0, 1], [-2, -3]]) and not floats
    assert as_matrix([[0.5, 1], [0, 1]])[1]
    with pytest.raises(symstab.MatrixShapeError):
        as_matrix([[1, 2, 3], [4, 5, 6]])
    with pytest.raises(symstab.MatrixShapeError):
        as_matrix([[1, 2], [3]])
    with pytest.raises(symstab.InputError):
        as_matrix("[[1]]")


def test_coerce_number():
    assert coerce_number(3) == (3, False)
    assert coerce_number(0.5) == (sp.Rational(1, 2), True)
    with pytest.raises(symstab.InputError):
        coerce_number(float("nan"))


def test_errors_share_one_base():
    for cls in (symstab.ParseError, symstab.InputError, symstab.NotPolynomialError,
                symstab.VariableError, symstab.DegenerateError, symstab.MatrixShapeError,
                symstab.PrecisionError):
        assert issubclass(cls, symstab.SymstabError)


def test_floats_read_as_binary_or_as_decimal():
    import numpy as np

    c = np.array([1, 0.1, 0.2, 0.3])
    binary = symstab.routh(c)
    decimal = symstab.routh(c, floats="decimal")
    assert decimal.polynomial.coeffs[1] == sp.Rational(1, 10)
    assert binary.polynomial.coeffs[1] == sp.Rational(0.1) != sp.Rational(1, 10)
    assert "0.1*lambda**2" in str(binary) and "3602879701896397" not in str(binary)
    assert "-2.8" in str(decimal) and "≈" in str(binary)  # exact −14/5 vs a long rational
    assert symstab.margins("1/(s + 0.1)^3", gain=0.002, floats="decimal").open_loop.den[-1] \
        == sp.Rational(1, 1000)
    with pytest.raises(symstab.InputError, match="binary.*decimal"):
        symstab.stability([1, 0.5], floats="dec")


def test_structural_polynomials_equal_the_expanded_ones():
    """sums, products and powers built as polynomials: the same coefficients as
    expanding first (parameters, rationals and floats included)."""
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from symstab.input.parse import structural_poly

    s, a = sp.symbols("s a")
    atoms = st.sampled_from([s, s + 1, 2 * s - 3, a * s + 1, sp.Rational(1, 3) * s**2 - a,
                             s**2 + s + 1, sp.Integer(5), a])

    @st.composite
    def exprs(draw, depth=0):
        if depth > 2 or draw(st.booleans()):
            return draw(atoms)
        op = draw(st.sampled_from(["add", "mul", "pow"]))
        x = draw(exprs(depth + 1))
        if op == "pow":
            return x ** draw(st.integers(2, 5))
        y = draw(exprs(depth + 1))
        return x + y if op == "add" else x * y

    @settings(max_examples=60, deadline=None)
    @given(exprs())
    def check(e):
        assert structural_poly(e, s).all_coeffs() == sp.Poly(sp.expand(e), s).all_coeffs()

    check()
