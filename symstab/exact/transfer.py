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
from sympy.polys.matrices import DomainMatrix

from ..errors import DegenerateError, InputError
from ..input.limits import MAX_MIMO_DIAGONAL, MAX_MIMO_SIZE

__all__ = ["pole_polynomial", "closed_loop_polynomial", "closed_loop_matrix"]


def _field_matrix(L: sp.Matrix, x: sp.Symbol) -> tuple[DomainMatrix, object]:
    """L over the field QQ(x) (sparse fraction arithmetic, cancelled by gcds: no sympy
    expression per operation)."""
    K = sp.QQ.frac_field(x)
    return DomainMatrix.from_list_sympy(*L.shape, L.tolist()).convert_to(K), K


def pole_polynomial(L: sp.Matrix, x: sp.Symbol) -> sp.Poly:
    """The least common denominator of every minor of L (monic, exact).

    A diagonal L needs no minor: its pole polynomial is the product of its entries'
    denominators.  Otherwise every minor is formed (C(p + m, m) − 1 of them), so the
    size is bounded by :data:`~symstab.input.limits.MAX_MIMO_SIZE`, refused before any work."""
    p, m = L.shape
    if all(L[i, j] == 0 for i in range(p) for j in range(m) if i != j):
        if max(p, m) > MAX_MIMO_DIAGONAL:
            raise InputError(f"a {p}×{m} diagonal loop: at most {MAX_MIMO_DIAGONAL} channels "
                             "(the documented limit)", value=(p, m))
        M, K = _field_matrix(L, x)
        acc = K.field.ring.one
        for i in range(min(p, m)):
            acc = acc * M[i, i].element.denom
        return sp.Poly(acc.monic().as_expr(), x, domain=sp.QQ)
    if max(p, m) > MAX_MIMO_SIZE:
        raise InputError(f"a {p}×{m} loop: its McMillan denominator is formed from every "
                         f"minor, at most {MAX_MIMO_SIZE}×{MAX_MIMO_SIZE} (the documented "
                         "limit; diagonal loops up to "
                         f"{MAX_MIMO_DIAGONAL}); a state-space model has no such limit",
                         value=(p, m))
    M, K = _field_matrix(L, x)
    acc = K.field.ring.one
    for k in range(1, min(p, m) + 1):
        for rows in combinations(range(p), k):
            for cols in combinations(range(m), k):
                acc = acc.lcm(M.extract(list(rows), list(cols)).det().denom)
    return sp.Poly(acc.monic().as_expr(), x, domain=sp.QQ)


def closed_loop_polynomial(L: sp.Matrix, K: sp.Matrix, x: sp.Symbol,
                           poles: sp.Poly) -> sp.Poly:
    """φ_L · det(I + L K) as a polynomial (exact)."""
    M, F = _field_matrix(L, x)
    G = M * DomainMatrix.from_list_sympy(*K.shape, K.tolist()).convert_to(F)
    d = (DomainMatrix.eye(G.shape[0], F) + G).det() * F.from_sympy(poles.as_expr())
    num, den = d.numer.as_expr(), d.denom.as_expr()
    if sp.Poly(den, x).degree() > 0 or num == 0:
        raise DegenerateError("det(I + L K) vanishes identically, or the pole polynomial "
                              "does not clear it: the loop is not well posed", value=L)
    return sp.Poly(num / den, x, domain=sp.QQ)


def closed_loop_matrix(A, B, C, D, K) -> tuple[sp.Matrix, sp.Expr]:
    """A_cl = A − B (I + K D)^{−1} K C and det(I + K D) for u = −K y."""
    m = B.cols
    F = sp.eye(m) + K * D
    detF = F.det()
    if detF == 0:
        raise DegenerateError("det(I + K D) = 0: the feedback loop is not well posed",
                              value=D)
    return A - B * F.inv() * K * C, detF
