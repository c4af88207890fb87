"""Principal subresultant coefficients over any coefficient ring (parameters allowed).

psc_j(f, g) is the determinant of the Sylvester submatrix of order m + n − 2j (deg f = m,
deg g = n, formal degrees); f and g have a common factor of degree ≥ k iff
psc_0 = … = psc_{k−1} = 0 (with non-vanishing leading coefficients).  psc_0 is the
resultant.
"""

from __future__ import annotations

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from .balls import HAVE_FLINT

__all__ = ["psc", "resultant"]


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
    if not size:
        return sp.Integer(1)
    # the determinant over the polynomial ring of the entries (fraction-free Bareiss on
    # sparse polynomials), not Berkowitz on expressions expanded at every step
    M = DomainMatrix.from_Matrix(sp.Matrix([r[:size] for r in rows]))
    if M.domain.is_EX:  # pragma: no cover - entries outside a polynomial ring
        return sp.expand(M.to_Matrix().det(method="berkowitz"))
    return sp.expand(M.domain.to_sympy(M.det()))


def resultant(f: sp.Expr, g: sp.Expr, x: sp.Symbol) -> sp.Expr:
    """Res_x(f, g) of two polynomials with rational coefficients in x and any other
    symbols, expanded — by python-flint's multivariate resultant (``fmpq_mpoly``) when
    installed, sympy's subresultant PRS otherwise.

    >>> x, k = sp.symbols("x k")
    >>> resultant(x**2 - 2, x + k, x)
    k**2 - 2
    """
    gens = [x, *sorted((f.free_symbols | g.free_symbols) - {x}, key=lambda v: v.name)]
    if not HAVE_FLINT:
        return sp.expand(sp.resultant(f, g, x))
    import flint

    names = tuple(f"v{i}" for i in range(len(gens)))
    ctx = flint.fmpq_mpoly_ctx.get(names, "lex")

    def mp(e):
        terms = sp.Poly(e, *gens, domain=sp.QQ).terms()
        return ctx.from_dict({m: flint.fmpq(int(c.numerator), int(c.denominator))
                              for m, c in terms})
    r = mp(f).resultant(mp(g), names[0])
    out = sp.Integer(0)
    for monom, c in r.to_dict().items():
        term = sp.Rational(int(c.p), int(c.q))
        for v, e in zip(gens, monom, strict=True):
            if e:
                term *= v**e
        out += term
    return out
