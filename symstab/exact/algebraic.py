"""Arithmetic on exact real algebraic numbers, without ``simplify``.

The values the package reads off exact roots — a gain −P(r)/Z(r) at a crossing
frequency, a vertex, a breakaway gain — as exact numbers: reduced modulo the root's
minimal polynomial (:func:`ratio_at_root`), or as a root of a resultant picked out by
exact interval evaluation (:func:`ratio_roots`); written canonically
(:func:`canonical_algebraic`), so that equal numbers are equal objects; ordered by
refining their isolating intervals (:func:`distinct_sorted`).
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp

from .realroots import RealRoot, real_roots
from .subresultants import resultant

__all__ = ["ratio_at_root", "ratio_roots", "distinct_sorted", "canonical_algebraic"]


def _interval_horner(coeffs: list, lo: Fraction, hi: Fraction) -> tuple[Fraction, Fraction]:
    """Exact rational bounds of p on [lo, hi] (coefficients highest first)."""
    a = b = Fraction(coeffs[0])
    for c in coeffs[1:]:
        prods = (a * lo, a * hi, b * lo, b * hi)
        a, b = min(prods) + c, max(prods) + c
    return a, b


def ratio_roots(f: list[int], roots: list[RealRoot], num: list, den: list,
                max_bits: int = 4096) -> list[RealRoot]:
    """num(r)/den(r) at real roots r of the square-free integer polynomial f (highest
    degree first; ``roots`` from :func:`real_roots`), each as an exact real root: a root
    of R(k) = Res_x(f, num − k·den) (:func:`~symstab.exact.subresultants.resultant`),
    picked out by exact interval evaluation on r's refined interval — no ``simplify``, no
    ``CRootOf`` arithmetic.  den must not vanish at the roots (ValueError otherwise).

    >>> x = sp.Symbol("x")
    >>> f = [1, 0, -2]                                # x² − 2
    >>> [r.value for r in ratio_roots(f, real_roots(sp.Poly(f, x)), [1, 1], [1])]
    [1 - sqrt(2), 1 + sqrt(2)]
    """
    if not roots:
        return []
    scale = math.lcm(*(Fraction(c).denominator for c in [*num, *den]))
    num = [int(Fraction(c) * scale) for c in num]
    den = [int(Fraction(c) * scale) for c in den]
    x, k = sp.Dummy("x"), sp.Dummy("k")

    def expr(cs):
        return sp.Poly(cs, x).as_expr()
    R = sp.Poly(resultant(expr(f), expr(num) - k * expr(den), x), k, domain=sp.ZZ)
    if R.is_zero:
        raise ValueError("den vanishes at a root of f")
    candidates = real_roots(R)
    out = []
    for r in roots:
        bits = 32
        while True:
            r = r.refined(bits)
            dlo, dhi = _interval_horner(den, r.lo, r.hi)
            if dlo > 0 or dhi < 0:
                alo, ahi = _interval_horner(num, r.lo, r.hi)
                q = (alo / dlo, alo / dhi, ahi / dlo, ahi / dhi)
                lo, hi = min(q), max(q)
                hits = [c for c in candidates if c.lo <= hi and lo <= c.hi]
                if len(hits) == 1:
                    out.append(hits[0])
                    break
            if bits >= max_bits:
                raise ValueError("den vanishes at a root of f, or the roots are too close")
            bits *= 2
    return out


def distinct_sorted(roots: list[RealRoot], max_bits: int = 4096) -> list[RealRoot]:
    """Real roots from several polynomials in ascending order, each value once: equal
    values are equal as sympy objects (canonical CRootOf of an irreducible polynomial,
    rational or radical); distinct ones are refined until their intervals are apart."""
    out: list[RealRoot] = []
    for r in roots:
        if not any(r.value == s.value for s in out):
            out.append(r)
    bits = 32
    while True:
        out.sort(key=lambda r: (r.lo + r.hi) / 2)
        if all(a.hi < b.lo for a, b in zip(out, out[1:], strict=False)):
            return out
        if bits > max_bits:  # pragma: no cover - distinct algebraic numbers separate
            raise ArithmeticError("could not separate distinct real roots")
        out = [r.refined(bits) for r in out]
        bits *= 2


def ratio_at_root(P, Q, root: sp.Expr, x: sp.Symbol) -> sp.Expr | None:
    """P(root)/Q(root) exactly, None where Q vanishes: the rational function reduced modulo
    the minimal polynomial f of the root (Q·Q⁻¹ ≡ 1 mod f), a polynomial in the root of
    degree < deg f — no ``simplify``.  P and Q: expressions in x, or ``Poly`` over QQ
    (taken as they are: callers that evaluate at many roots build them once).

    >>> x = sp.Symbol("x")
    >>> ratio_at_root(x**3 + 1, x + 1, sp.sqrt(2), x)
    3 - sqrt(2)
    """
    P = P if isinstance(P, sp.Poly) and P.domain == sp.QQ else sp.Poly(P, x, domain=sp.QQ)
    Q = Q if isinstance(Q, sp.Poly) and Q.domain == sp.QQ else sp.Poly(Q, x, domain=sp.QQ)
    if root.is_Rational:
        q = Q.eval(root)
        return None if q == 0 else P.eval(root) / q
    f = sp.Poly.from_list(root.poly.all_coeffs(), P.gen, domain=sp.QQ) \
        if isinstance(root, sp.CRootOf) else sp.Poly(sp.minimal_polynomial(root, x), x,
                                                      domain=sp.QQ)
    if sp.gcd(Q, f).degree() > 0:  # f irreducible: Q(root) = 0
        return None
    value = (P * sp.invert(Q, f)).rem(f).as_expr(root)  # the root for x, no subs
    return value if isinstance(root, sp.CRootOf) else sp.expand(value)


def canonical_algebraic(e: sp.Expr, max_degree: int = 24) -> sp.Expr:
    """A real algebraic number written canonically: a rational, a quadratic surd, or
    ``CRootOf(m, k)`` of its minimal polynomial m — instead of a rational expression in
    several ``CRootOf`` (which sympy does not simplify).  Left as it is when the degrees
    of the roots it involves multiply past ``max_degree``.

    >>> w = sp.Symbol("w")
    >>> a, b = sp.CRootOf(w**4 - 8*w**2 + 3, 2), sp.CRootOf(w**4 - 8*w**2 + 3, 3)
    >>> canonical_algebraic((3*b**2 - 3*a**2)/(b**2 - a**2)), canonical_algebraic(3/b**2 - 4)
    (3, -sqrt(13))
    """
    e = sp.sympify(e)
    if e.is_Rational:
        return e
    roots = e.atoms(sp.CRootOf)
    bound = 1
    for r in roots:
        bound *= r.poly.degree()
    if bound > max_degree:
        return e
    x = sp.Symbol("x")
    m = sp.Poly(sp.minimal_polynomial(e, x), x)
    value = e.evalf(50)
    if m.degree() == 1:
        return -m.all_coeffs()[1] / m.all_coeffs()[0]
    if m.degree() == 2:
        cands = sp.solve(m.as_expr(), x)
    else:
        cands = [sp.CRootOf(m, k) for k in range(sp.polys.polytools.count_roots(m))]
    return min(cands, key=lambda c: abs(c.evalf(50) - value))
