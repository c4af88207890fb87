"""Characteristic polynomials det(A − λE) (P1) and exact matrix verdicts.

det(A − λE) comes from sympy's ``DomainMatrix.charpoly`` (division-free Berkowitz
over the entries' domain: ZZ, QQ or a polynomial ring of parameters), never from a
symbolic determinant.  det(A − λE) = (−1)^n det(λE − A).
"""

from __future__ import annotations

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from ..results import Inertia, Verdict, verdict_from_inertia

__all__ = ["charpoly_coefficients", "matrix_verdict"]


def charpoly_coefficients(A: sp.Matrix) -> tuple[list[sp.Expr], DomainMatrix]:
    """Coefficients of det(A − λE), highest degree first, and A as a DomainMatrix."""
    M = DomainMatrix.from_Matrix(A)
    if M.domain.is_EX or M.domain.is_EXRAW:
        M = M.convert_to(M.domain)
    coeffs = M.charpoly()
    n = A.rows
    sign = -1 if n % 2 else 1
    return [sign * M.domain.to_sympy(c) for c in coeffs], M


def _poly_at_matrix(coeffs: list, M: DomainMatrix) -> DomainMatrix:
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
    s = h.sqf_part()
    M = DomainMatrix.from_Matrix(A).convert_to(sp.QQ)
    rank = _poly_at_matrix(s.all_coeffs(), M).rank()
    semisimple = rank == A.rows - h.degree()
    return Verdict.MARGINALLY_STABLE if semisimple else Verdict.UNSTABLE
