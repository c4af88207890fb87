"""Transfer matrices exactly: the pole polynomial and the closed-loop polynomial.

For a rational matrix L(λ) the pole polynomial φ_L (the McMillan denominator) is the
least common denominator of all its minors; for a constant feedback K,
det(I + L K) = Σ (principal minors of L K) has only denominators dividing φ_L
(Cauchy–Binet), so φ_cl = φ_L · det(I + L K) is a polynomial: the closed-loop
characteristic polynomial of a minimal realization (Rosenbrock).  For a state-space
loop (A, B, C, D) with u = −K y, Sylvester's determinant identity gives the same
without minimality: det(I + P(λ)K) = det(λE − A_cl)·det(I + DK)/det(λE − A) with
A_cl = A − B (I + K D)^{−1} K C.
"""

from __future__ import annotations

from itertools import combinations

import sympy as sp

from ..errors import DegenerateError

__all__ = ["pole_polynomial", "closed_loop_polynomial", "closed_loop_matrix"]


def _denominator(e: sp.Expr, x: sp.Symbol) -> sp.Poly:
    return sp.Poly(sp.fraction(sp.cancel(sp.together(e)))[1], x)


def pole_polynomial(L: sp.Matrix, x: sp.Symbol) -> sp.Poly:
    """The least common denominator of every minor of L (monic, exact)."""
    p, m = L.shape
    acc = sp.Poly(1, x, domain=sp.QQ)
    for k in range(1, min(p, m) + 1):
        for rows in combinations(range(p), k):
            for cols in combinations(range(m), k):
                minor = L.extract(list(rows), list(cols)).det(method="berkowitz") \
                    if k > 1 else L[rows[0], cols[0]]
                acc = acc.lcm(_denominator(minor, x).set_domain(sp.QQ))
    return acc.monic()


def closed_loop_polynomial(L: sp.Matrix, K: sp.Matrix, x: sp.Symbol,
                           poles: sp.Poly) -> sp.Poly:
    """φ_L · det(I + L K) as a polynomial (exact)."""
    n = L.rows
    d = (sp.eye(n) + L * K).det(method="berkowitz")
    num, den = sp.fraction(sp.cancel(sp.together(d * poles.as_expr())))
    q, r = sp.div(sp.Poly(num, x, domain=sp.QQ), sp.Poly(den, x, domain=sp.QQ))
    if not r.is_zero or q.is_zero:
        raise DegenerateError("det(I + L K) vanishes identically: the loop is not well "
                              "posed", value=L)
    return q


def closed_loop_matrix(A, B, C, D, K) -> tuple[sp.Matrix, sp.Expr]:
    """A_cl = A − B (I + K D)^{−1} K C and det(I + K D) for u = −K y."""
    m = B.cols
    F = sp.eye(m) + K * D
    detF = F.det()
    if detF == 0:
        raise DegenerateError("det(I + K D) = 0: the feedback loop is not well posed",
                              value=D)
    return A - B * F.inv() * K * C, detF
