"""Principal subresultant coefficients over any coefficient ring (parameters allowed).

psc_j(f, g) is the determinant of the Sylvester submatrix of order m + n − 2j (deg f = m,
deg g = n, formal degrees); f and g have a common factor of degree ≥ k iff
psc_0 = … = psc_{k−1} = 0 (with non-vanishing leading coefficients).  psc_0 is the
resultant.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["psc"]


def psc(f: list, g: list, j: int) -> sp.Expr:
    """psc_j of two polynomials given by coefficient lists (highest degree first, the
    formal degrees ``len − 1``).

    >>> x, a = sp.symbols("x a")
    >>> psc([1, 0, -1], [1, a], 0)   # Res(x² − 1, x + a) = a² − 1
    a**2 - 1
    >>> psc([1, 3, 2], [1, 4, 3], 1)  # (x+1)(x+2), (x+1)(x+3): degree-1 gcd, psc_0 = 0
    1
    """
    m, n = len(f) - 1, len(g) - 1
    if j > min(m, n) or j < 0:
        raise ValueError("j out of range")
    size = m + n - 2 * j
    rows = []
    for i in range(n - j):  # x^(n-j-1-i) f
        rows.append([0] * i + list(f) + [0] * (size - i - m - 1))
    for i in range(m - j):  # x^(m-j-1-i) g
        rows.append([0] * i + list(g) + [0] * (size - i - n - 1))
    # keep the leading `size` columns (the powers x^(m+n-j-1) … x^j)
    M = sp.Matrix([r[:size] for r in rows])
    return sp.expand(M.det(method="berkowitz")) if size else sp.Integer(1)
