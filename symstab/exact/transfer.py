"""Transfer matrices exactly: the pole polynomial and the closed-loop polynomial.

For a rational matrix L(λ) the pole polynomial φ_L (the McMillan denominator) is the
least common denominator of all its minors — computed without forming them, as det D of
a right coprime factorization L = N D⁻¹ (Kailath, *Linear Systems*, §6.3): from the
column factorization L = N₀ D₀⁻¹ (D₀ = diag of the columns' common denominators), a
greatest common right divisor R of [D₀; N₀] by unimodular row operations over Q[λ]
(U [D₀; N₀] = [R; 0]), and φ_L = det D₀ / det R.  For a constant feedback K,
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
from ..input.limits import MAX_MIMO_DIAGONAL, MAX_MIMO_RATIONAL, MAX_MIMO_SIZE
from .balls import HAVE_FLINT

__all__ = ["pole_polynomial", "minors_pole_polynomial", "closed_loop_polynomial",
           "closed_loop_matrix"]


def _field_matrix(L: sp.Matrix, x: sp.Symbol) -> tuple[DomainMatrix, object]:
    """L over the field QQ(x) (sparse fraction arithmetic, cancelled by gcds: no sympy
    expression per operation)."""
    K = sp.QQ.frac_field(x)
    return DomainMatrix.from_list_sympy(*L.shape, L.tolist()).convert_to(K), K


def pole_polynomial(L: sp.Matrix, x: sp.Symbol) -> sp.Poly:
    """The least common denominator of every minor of L (monic, exact), as det D of a
    right coprime factorization (see the module docstring): no minor is formed.

    >>> s = sp.Symbol("s")
    >>> pole_polynomial(sp.Matrix([[1/(s + 1), 1/(s + 1)], [1/(s + 1), 1/(s + 1)]]), s)
    Poly(s + 1, s, domain='QQ')
    """
    p, m = L.shape
    diagonal = all(L[i, j] == 0 for i in range(p) for j in range(m) if i != j)
    limit = MAX_MIMO_DIAGONAL if diagonal else MAX_MIMO_RATIONAL
    if max(p, m) > limit:
        raise InputError(f"a {p}×{m} {'diagonal ' if diagonal else ''}loop: at most "
                         f"{limit} rows and columns (the documented limit"
                         + ("" if diagonal else f"; diagonal loops up to {MAX_MIMO_DIAGONAL}")
                         + "); a state-space model has no such limit", value=(p, m))
    ring, cols, N0 = _column_factorization(L, x)
    to, back = _univariate(ring)
    d = [to(c) for c in cols]
    zero = to(ring.zero)
    # The row module of [D0; N0] holds every d_j e_j (a row of D0): adding such rows
    # changes nothing, so the entries of column k are kept reduced modulo d_k, and
    # the elimination cannot grow in degree.
    pool = [[to(c) % d[k] for k, c in enumerate(row)] for row in N0]
    det_r = to(ring.one)
    for j in range(m):  # Euclid on column j: the one nonzero left is the pivot
        unit = [d[j] if k == j else zero for k in range(m)]
        live = [r for r in pool if not _is_zero(r[j])] + [unit]
        rest = [r for r in pool if _is_zero(r[j])]
        while len(live) > 1:
            live.sort(key=lambda r: r[j].degree())
            piv = live[0]
            nxt = [piv]
            for r in live[1:]:
                q = r[j] // piv[j]
                r = [a - q * b if k <= j else (a - q * b) % d[k]
                     for k, (a, b) in enumerate(zip(r, piv, strict=True))]
                (nxt if not _is_zero(r[j]) else rest).append(r)
            live = nxt
        det_r = det_r * live[0][j]
        pool = [r for r in rest if any(not _is_zero(x) for x in r[j + 1:])]
    det_d = to(ring.one)
    for dj in d:
        det_d = det_d * dj
    phi, rem = divmod(det_d, det_r)
    assert _is_zero(rem), "det R divides det D0"
    return sp.Poly(back(phi).monic().as_expr(), x, domain=sp.QQ)


def _column_factorization(L: sp.Matrix, x: sp.Symbol):
    """L = N0·D0⁻¹ with D0 = diag(d_j), d_j the least common denominator of column j:
    (the ring QQ[x], the d_j, the rows of N0), exact."""
    M, K = _field_matrix(L, x)
    ring = K.field.ring
    p, m = L.shape
    cols = []
    for j in range(m):
        d = ring.one
        for i in range(p):
            d = d.lcm(M[i, j].element.denom)
        cols.append(d)
    N0 = [[M[i, j].element.numer * cols[j].exquo(M[i, j].element.denom) for j in range(m)]
          for i in range(p)]
    return ring, cols, N0


def _univariate(ring):
    """(to, back) between sympy's QQ[x] and flint's fmpq_poly (identity without flint)."""
    if not HAVE_FLINT:
        return (lambda a: a), (lambda a: a)
    import flint

    def to(a):
        n = a.degree()
        coeffs = [0] * (max(n, 0) + 1)
        for (k,), c in a.terms():
            coeffs[k] = flint.fmpq(int(c.numerator), int(c.denominator))
        return flint.fmpq_poly(coeffs)

    def back(a):
        return ring.from_dict({(k,): ring.domain(int(c.p), int(c.q))
                               for k, c in enumerate(a.coeffs()) if c != 0})
    return to, back


def _det(rows: list[list], ring):
    """The determinant of a square matrix over QQ[x]: fraction-free Bareiss on flint's
    fmpq_poly (exact divisions) when installed, sympy's DomainMatrix otherwise."""
    m = len(rows)
    if not HAVE_FLINT:
        return DomainMatrix(rows, (m, m), ring.to_domain()).det()
    to, back = _univariate(ring)
    A = [[to(x) for x in row] for row in rows]
    sign, prev = 1, to(ring.one)
    for k in range(m - 1):
        if _is_zero(A[k][k]):
            swap = next((i for i in range(k + 1, m) if not _is_zero(A[i][k])), None)
            if swap is None:
                return ring.zero
            A[k], A[swap] = A[swap], A[k]
            sign = -sign
        for i in range(k + 1, m):
            for j in range(k + 1, m):
                q, r = divmod(A[i][j] * A[k][k] - A[i][k] * A[k][j], prev)
                assert _is_zero(r), "Bareiss divisions are exact"
                A[i][j] = q
        prev = A[k][k]
    det = back(A[m - 1][m - 1])
    return det if sign > 0 else -det


def _is_zero(a) -> bool:
    return a.is_zero() if callable(getattr(a, "is_zero", None)) else not a


def minors_pole_polynomial(L: sp.Matrix, x: sp.Symbol) -> sp.Poly:
    """The least common denominator of every minor of L, from the minors themselves
    (C(p + m, m) − 1 of them; the definition, kept as the oracle of the tests).

    >>> s = sp.Symbol("s")
    >>> minors_pole_polynomial(sp.Matrix([[1/(s + 1), 1/(s + 2)]]), s)
    Poly(s**2 + 3*s + 2, s, domain='QQ')
    """
    p, m = L.shape
    if max(p, m) > MAX_MIMO_SIZE:
        raise InputError(f"a {p}×{m} loop: every minor is formed, at most {MAX_MIMO_SIZE}"
                         f"×{MAX_MIMO_SIZE} (the documented limit)", value=(p, m))
    M, K = _field_matrix(L, x)
    acc = K.field.ring.one
    for k in range(1, min(p, m) + 1):
        for rows in combinations(range(p), k):
            for cols in combinations(range(m), k):
                acc = acc.lcm(M.extract(list(rows), list(cols)).det().denom)
    return sp.Poly(acc.monic().as_expr(), x, domain=sp.QQ)


def closed_loop_polynomial(L: sp.Matrix, K: sp.Matrix, x: sp.Symbol,
                           poles: sp.Poly) -> sp.Poly:
    """φ_L · det(I + L K) as a polynomial (exact): with L = N0 D0⁻¹,
    det(I + L K) = det(I + K L) = det(D0 + K N0)/det D0 — one determinant of a
    polynomial matrix (fraction-free over QQ[x]), no rational-function arithmetic.

    >>> s = sp.Symbol("s")
    >>> L = sp.Matrix([[1/(s + 1), 0], [1/(s + 2), 2/(s + 3)]])
    >>> closed_loop_polynomial(L, sp.eye(2), s, pole_polynomial(L, s))
    Poly(s**3 + 9*s**2 + 24*s + 20, s, domain='QQ')
    """
    ring, cols, N0 = _column_factorization(L, x)
    m = L.shape[1]
    Kq = [[ring(sp.QQ.from_sympy(sp.Rational(K[i, j]))) for j in range(K.shape[1])]
          for i in range(m)]
    rows = [[(cols[i] if i == j else ring.zero)
             + sum((Kq[i][k] * N0[k][j] for k in range(len(N0))), ring.zero)
             for j in range(m)] for i in range(m)]
    det = _det(rows, ring)
    det_d = ring.one
    for d in cols:
        det_d = det_d * d
    num = det * ring.from_expr(poles.as_expr())
    q, r = num.div(det_d)
    if not q or r:
        raise DegenerateError("det(I + L K) vanishes identically, or the pole polynomial "
                              "does not clear it: the loop is not well posed", value=L)
    return sp.Poly(q.as_expr(), x, domain=sp.QQ)


def closed_loop_matrix(A, B, C, D, K) -> tuple[sp.Matrix, sp.Expr]:
    """A_cl = A − B (I + K D)^{−1} K C and det(I + K D) for u = −K y."""
    m = B.cols
    F = sp.eye(m) + K * D
    detF = F.det()
    if detF == 0:
        raise DegenerateError("det(I + K D) = 0: the feedback loop is not well posed",
                              value=D)
    return A - B * F.inv() * K * C, detF
