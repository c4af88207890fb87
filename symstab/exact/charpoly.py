"""Characteristic polynomials det(A − λE) (P1) and exact matrix verdicts.

det(A − λE) comes from sympy's ``DomainMatrix.charpoly`` (division-free Berkowitz
over the entries' domain: ZZ, QQ or a polynomial ring of parameters), never from a
symbolic determinant.  det(A − λE) = (−1)^n det(λE − A).
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from ..results import Inertia, Verdict, verdict_from_inertia
from .balls import HAVE_FLINT

__all__ = ["charpoly_coefficients", "charpoly_domain", "rational_charpoly", "matrix_verdict",
           "poly_at_matrix", "boundary_semisimple"]


def charpoly_domain(A: sp.Matrix) -> tuple[list, DomainMatrix]:
    """Coefficients of det(A − λE) as elements of A's domain (ZZ, QQ, ZZ[params], …),
    highest degree first, and A as a DomainMatrix."""
    M = DomainMatrix.from_Matrix(A)
    if M.domain.is_EX or M.domain.is_EXRAW:
        M = M.convert_to(M.domain)
    coeffs = _flint_charpoly(M) if HAVE_FLINT and (M.domain.is_ZZ or M.domain.is_QQ) \
        else M.charpoly()
    if A.rows % 2:
        coeffs = [-c for c in coeffs]
    return coeffs, M


def charpoly_coefficients(A: sp.Matrix) -> tuple[list[sp.Expr], DomainMatrix]:
    """Coefficients of det(A − λE), highest degree first, and A as a DomainMatrix.

    Integer and rational matrices go to python-flint's ``fmpz_mat``/``fmpq_mat``
    ``charpoly`` when it is installed (exact, 10–100× faster than the pure-Python
    Berkowitz at n = 40); everything else to ``DomainMatrix.charpoly``.
    """
    coeffs, M = charpoly_domain(A)
    return [M.domain.to_sympy(c) for c in coeffs], M


def rational_charpoly(rows: list[list]) -> tuple[list, bool]:
    """det(A − λE) of a matrix of Python ints and Fractions by python-flint: the
    coefficients (highest first, ints or Fractions) and whether they are all integers.

    >>> rational_charpoly([[0, 1], [-2, -3]])
    ([1, 3, 2], True)
    """
    import flint

    n = len(rows)
    sign = -1 if n % 2 else 1
    if all(type(x) is int for row in rows for x in row):
        poly = flint.fmpz_mat(rows).charpoly()
        return [sign * int(c) for c in reversed(poly.coeffs())], True
    mat = flint.fmpq_mat(n, n, [flint.fmpq(x.numerator, x.denominator)
                                for row in rows for x in row])
    out = []
    for c in reversed(mat.charpoly().coeffs()):
        p, q = int(c.p), int(c.q)
        out.append(sign * p if q == 1 else Fraction(sign * p, q))
    return out, all(type(c) is int for c in out)


def _flint_charpoly(M: DomainMatrix) -> list:
    """det(λE − M) by python-flint, as elements of M's domain (ZZ or QQ), highest first."""
    import flint

    K = M.domain
    rows = M.to_list()
    if K.is_ZZ:
        poly = flint.fmpz_mat([[int(x) for x in row] for row in rows]).charpoly()
        return [K(int(c)) for c in reversed(poly.coeffs())]
    mat = flint.fmpq_mat(M.shape[0], M.shape[1],
                         [flint.fmpq(int(x.numerator), int(x.denominator))
                          for row in rows for x in row])
    poly = mat.charpoly()
    return [K(int(c.p), int(c.q)) for c in reversed(poly.coeffs())]


def poly_at_matrix(coeffs: list, M: DomainMatrix) -> DomainMatrix:
    n = M.shape[0]
    K = M.domain
    result = DomainMatrix.zeros((n, n), K)
    eye = DomainMatrix.eye(n, K)
    for c in coeffs:  # Horner, highest degree first
        result = result * M + eye * K.convert(c)
    return result


def matrix_verdict(A: sp.Matrix, inertia: Inertia, coeffs: list[sp.Expr]) -> Verdict:
    """The exact verdict for a numeric matrix with the given characteristic inertia.

    Marginal stability needs the imaginary-axis eigenvalues to be semisimple, i.e.
    simple roots of the minimal polynomial.  With no right-half-plane root, the
    roots of h = gcd(p(λ), p(−λ)) are exactly the axis eigenvalues; with s the
    square-free part of h, ker s(A) is the sum of their eigenspaces, so they are
    semisimple iff rank s(A) = n − deg h.
    """
    if inertia.right or not inertia.imaginary:
        return verdict_from_inertia(inertia, True)
    x = sp.Dummy("x")
    p = sp.Poly(coeffs, x, domain=sp.QQ)
    h = p.gcd(sp.Poly(p.as_expr().subs(x, -x), x, domain=sp.QQ))
    return Verdict.MARGINALLY_STABLE if boundary_semisimple(A, h) else Verdict.UNSTABLE


def boundary_semisimple(A: sp.Matrix, h: sp.Poly) -> bool:
    """Whether the eigenvalues of A that are roots of h (the boundary factor of its
    characteristic polynomial) are semisimple: with s the square-free part of h,
    ker s(A) is the sum of their eigenspaces, so they are iff rank s(A) = n − deg h."""
    M = DomainMatrix.from_Matrix(A).convert_to(sp.QQ)
    return poly_at_matrix(h.sqf_part().all_coeffs(), M).rank() == A.rows - h.degree()
