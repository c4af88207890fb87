"""Two-parameter stability regions by D-decomposition, certified cell by cell.

The boundary curves are a_0(k1, k2) = 0, Δ_{n−1}(k1, k2) = 0 and a_n(k1, k2) = 0
(see :mod:`.regions`).  The box is split cylindrically along them: the critical
values of k1 are the real zeros of the discriminants, pairwise resultants and
leading coefficients (in k2) of the curves' irreducible factors; on each strip
between critical values the curves do not cross, so the vertical line through a
rational sample k1 meets them in the same order everywhere on the strip.  Each
cell (a strip, between two consecutive curve sections) gets a rational sample point
and its exact number of right-half-plane roots (:mod:`.cauchy`).  Every point of a
cell has that count, so the answer is certified; the numpy grid view is for
drawing only.
"""

from __future__ import annotations

from fractions import Fraction
from itertools import combinations

import sympy as sp

from ..errors import InputError, shown
from ..models import Polynomial
from ..parse import coerce_number
from ..results import Region2D, RegionCell
from .cauchy import inertia_of_coefficients
from .realroots import gaps, real_roots
from .regions import boundary_polynomials, lienard_chipart

__all__ = ["region_2d"]


def _rational(x) -> sp.Rational:
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    value, _ = coerce_number(x)
    if not value.is_Rational:
        raise InputError(f"bounds must be rational numbers, got {shown(x)}", value=x)
    return value


def _irreducible_factors(exprs, gens) -> list[sp.Poly]:
    out: list[sp.Poly] = []
    for e in exprs:
        if e == 0:
            continue
        for f, _ in sp.Poly(e, *gens).factor_list()[1]:
            if f.total_degree() > 0 and all(f != g and f != -g for g in out):
                out.append(f)
    return out


def _roots_in(poly_exprs, x: sp.Symbol, lo: sp.Rational, hi: sp.Rational) -> list:
    """Distinct real roots in (lo, hi) of the product of univariate polynomials."""
    product = sp.Poly(1, x)
    for e in poly_exprs:
        q = sp.Poly(e, x)
        if q.degree() > 0:
            product = product.lcm(q)
    if product.degree() <= 0:
        return []
    _, product = product.clear_denoms(convert=True)
    roots = real_roots(product)
    return [r for r in roots if lo < _rational(r.lo) and _rational(r.hi) < hi or
            (r.lo == r.hi and lo < _rational(r.lo) < hi)]


def _inertia_at(p: Polynomial, at: dict):
    coeffs = [sp.Rational(c.xreplace(at)) for c in p.coeffs]
    if coeffs[0] == 0:
        return None
    return inertia_of_coefficients(coeffs)[0]


def region_2d(p: Polynomial, params: tuple[sp.Symbol, sp.Symbol], bounds=None) -> Region2D:
    """The two-parameter region of p; see :func:`symstab.region`."""
    k1, k2 = params
    others = [s for s in p.params if s not in params]
    if others:
        raise InputError("fix the other parameters with at=: "
                         + ", ".join(s.name for s in others), value=p)
    if bounds is None:
        bounds = ((-10, 10), (-10, 10))
    try:
        (a, b), (c, d) = bounds
    except (TypeError, ValueError) as exc:
        raise InputError("bounds are ((k1_lo, k1_hi), (k2_lo, k2_hi))", value=bounds) from exc
    box = ((_rational(a), _rational(b)), (_rational(c), _rational(d)))
    if not (box[0][0] < box[0][1] and box[1][0] < box[1][1]):
        raise InputError("each bound must be (lo, hi) with lo < hi", value=bounds)
    curves = boundary_polynomials(p)
    factors = _irreducible_factors(curves.values(), (k1, k2))
    projection = []
    for f in factors:
        g = sp.Poly(f.as_expr(), k2)
        projection.append(g.LC())
        if g.degree() > 1:
            projection.append(sp.discriminant(f.as_expr(), k2))
    for f, g in combinations(factors, 2):
        projection.append(sp.resultant(f.as_expr(), g.as_expr(), k2))
    projection = [e for e in projection if sp.sympify(e).free_symbols]
    (lo1, hi1), (lo2, hi2) = box
    strips = gaps(_roots_in(projection, k1, lo1, hi1), lo1, hi1)
    cells = []
    for left, right, s1 in strips:
        on_line = [f.as_expr().subs(k1, s1) for f in factors]
        for low, high, s2 in gaps(_roots_in(on_line, k2, lo2, hi2), lo2, hi2):
            inertia = _inertia_at(p, {k1: s1, k2: s2})
            if inertia is None:  # the degree drops on this whole cell
                continue
            cells.append(RegionCell((left, right), (low, high), (s1, s2), inertia.right,
                                    inertia.left == p.degree))
    conds = lienard_chipart(p)
    named = tuple((name, expr) for name, expr in curves.items() if sp.sympify(expr).free_symbols)
    return Region2D(p, (k1, k2), box, named, tuple(cells), conds)
