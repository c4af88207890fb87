"""det(A − λE) and exact matrix verdicts."""

import numpy as np
import pytest
import sympy as sp

import symstab

V = symstab.Verdict
lam = sp.Symbol("lambda")


def test_paper_sign_convention():
    A = [[1, 2], [3, 4]]
    p = symstab.charpoly(A)
    assert p == sp.Poly((sp.Matrix(A) - lam * sp.eye(2)).det(), lam)
    B = [[1, 2, 0], [0, 1, 0], [0, 0, 4]]
    assert symstab.charpoly(B).LC() == -1


def test_symbolic_and_rational_entries():
    a, b = sp.symbols("a b")
    M = sp.Matrix([[a, 1, 0], [0, b, sp.Rational(1, 2)], [1, 0, -1]])
    p = symstab.charpoly(M, var="s")
    s = sp.Symbol("s")
    assert sp.expand(p.as_expr() - (M - s * sp.eye(3)).det()) == 0


def test_numpy_and_floats():
    p = symstab.charpoly(np.array([[0.5, 0], [0, -1.0]]))
    assert p.all_coeffs() == [1, sp.Rational(1, 2), -sp.Rational(1, 2)]


def test_matrix_verdicts():
    assert symstab.stability([[-1, 0], [0, -2]]) is V.ASYMPTOTICALLY_STABLE
    assert symstab.stability([[0, 1], [-1, 0]]) is V.MARGINALLY_STABLE
    assert symstab.stability([[0, 1], [0, 0]]) is V.UNSTABLE  # Jordan block at 0
    assert symstab.stability([[0, 0], [0, 0]]) is V.MARGINALLY_STABLE  # semisimple
    rot = [[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]]
    assert symstab.stability(rot) is V.MARGINALLY_STABLE
    jordan = [[0, 1, 1, 0], [-1, 0, 0, 1], [0, 0, 0, 1], [0, 0, -1, 0]]
    assert symstab.stability(jordan) is V.UNSTABLE
    assert symstab.stability([[1, 0], [0, -1]]) is V.UNSTABLE


def test_semisimple_test_against_jordan_form():
    rng = np.random.default_rng(3)
    for _ in range(20):
        blocks = [sp.Matrix([[0, 1], [-1, 0]]), sp.Matrix([[-1]]), sp.Matrix([[0]])]
        chosen = [blocks[i] for i in rng.integers(0, 3, size=3)]
        J = sp.diag(*chosen)
        if rng.integers(0, 2):
            J[0, J.cols - 1] = 1  # may couple two blocks into a non-semisimple one
        P = sp.Matrix(J.rows, J.cols, lambda i, j: int(rng.integers(-2, 3)))
        if P.det() == 0:
            continue
        A = P * J * P.inv()
        expected = _verdict_by_jordan(J)
        assert symstab.stability(A) is expected


def _verdict_by_jordan(J):
    eig = J.eigenvals()
    if any(sp.re(e) > 0 for e in eig):
        return V.UNSTABLE
    _, jordan = J.jordan_form()
    axis = [e for e in eig if sp.re(e) == 0]
    if not axis:
        return V.ASYMPTOTICALLY_STABLE
    for i in range(jordan.rows - 1):
        if jordan[i, i + 1] != 0 and sp.re(jordan[i, i]) == 0:
            return V.UNSTABLE
    return V.MARGINALLY_STABLE


def test_symbolic_matrix_returns_conditions():
    k = sp.Symbol("k")
    conds = symstab.stability(sp.Matrix([[0, 1], [-k, -1]]))
    assert isinstance(conds, symstab.Conditions) and conds.factors == (k,)


def test_bad_matrices():
    with pytest.raises(symstab.MatrixShapeError):
        symstab.charpoly([[1, 2, 3], [4, 5, 6]])
    with pytest.raises(symstab.MatrixShapeError):
        symstab.charpoly([[1, 2], [3]])
    with pytest.raises(symstab.InputError):
        symstab.charpoly([[1, float("nan")], [0, 1]])
