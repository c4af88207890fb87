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
from functools import partial
from itertools import combinations

import sympy as sp

from ..errors import InputError, shown
from ..input.models import Polynomial
from ..input.parse import coerce_number
from ..results import CurveSection, Region2D, RegionCell
from .cauchy import inertia_of_coefficients
from .realroots import gaps, real_roots, roots_inside, sign_at
from .regions import boundary_polynomials, lienard_chipart

__all__ = ["region_2d", "cell_position", "cylindrical_cells", "plane_box", "inertia_at"]


def _rational(x) -> sp.Rational:
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    try:
        value, _ = coerce_number(x)
    except InputError:
        value = None
    if value is None or not value.is_Rational:
        raise InputError(f"bounds must be finite rational numbers, got {shown(x)}", value=x)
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


def _integer_poly(expr, x: sp.Symbol) -> sp.Poly | None:
    q = sp.Poly(expr, x)
    if q.degree() <= 0:
        return None
    return q.clear_denoms(convert=True)[1]


def _roots_in(poly_exprs, x: sp.Symbol, lo: sp.Rational, hi: sp.Rational) -> list:
    """Distinct real roots strictly inside (lo, hi) of the product of univariate
    polynomials (a root whose isolating interval reaches over an end decided exactly)."""
    product = sp.Poly(1, x)
    for e in poly_exprs:
        q = sp.Poly(e, x)
        if q.degree() > 0:
            product = product.lcm(q)
    q = _integer_poly(product.as_expr(), x)
    if q is None:
        return []
    return roots_inside(q, _fraction(lo), _fraction(hi))


def _fraction(x: sp.Rational) -> Fraction:
    return Fraction(int(x.p), int(x.q))


def _sections(factors, k2: sp.Symbol, at: dict, lo: sp.Rational, hi: sp.Rational) -> list:
    """The curve sections over one k1 value inside (lo, hi), ascending: (root, factor
    index, index of the root among that factor's real roots in k2).  At a k1 that is not
    critical the factors have simple, distinct roots, so each root of their product
    belongs to exactly one factor."""
    polys = [_integer_poly(f.as_expr().xreplace(at), k2) for f in factors]
    product = sp.Poly(1, k2)
    for q in polys:
        if q is not None:
            product = product * q
    if product.degree() <= 0:
        return []
    everything = real_roots(product)
    counts = [0] * len(factors)
    out = []
    inside = roots_inside(product, _fraction(lo), _fraction(hi))
    for r in everything:
        owner = None
        for i, q in enumerate(polys):
            if q is None:
                continue
            c = [int(v) for v in q.all_coeffs()]
            if r.lo == r.hi:
                hit = sign_at(c, r.lo) == 0
            else:
                hit = sign_at(c, r.lo) * sign_at(c, r.hi) < 0
            if hit:
                owner = i
                break
        if owner is None:  # pragma: no cover - a simple root of the product changes a sign
            raise AssertionError("a curve section without its curve")
        index = counts[owner]
        counts[owner] += 1
        # roots_inside refines within the same isolating interval: match by inclusion
        match = next((q for q in inside if r.lo <= q.lo and q.hi <= r.hi), None)
        if match is not None:
            out.append((match, owner, index))
    return out


def _section(factor: sp.Poly, index: int, k1: sp.Symbol, k2: sp.Symbol,
             sample: sp.Rational) -> CurveSection:
    """The index-th real root in k2 of factor over a strip: explicit when the factor is
    linear or quadratic in k2 (the branch chosen at the sample; the sign of the leading
    coefficient is constant on a strip)."""
    g = sp.Poly(factor.as_expr(), k2)
    explicit = None
    if g.degree() == 1:
        c1, c0 = g.all_coeffs()
        explicit = sp.factor(-c0 / c1)
    elif g.degree() == 2:
        A, B, C = g.all_coeffs()
        sign = 1 if A.subs(k1, sample) > 0 else -1
        root = (-B + (1 if index == 1 else -1) * sign * _sqrt_on_strip(B**2 - 4 * A * C, k1,
                                                                       sample))
        explicit = sp.cancel(root / (2 * A))
    return CurveSection(factor.as_expr(), index, explicit)


def _sqrt_on_strip(D: sp.Expr, k1: sp.Symbol, sample: sp.Rational) -> sp.Expr:
    """sqrt(D) on a strip where D > 0: squared factors taken out with the sign they
    have there (sqrt(f²) = |f|, and f keeps its sign on the strip)."""
    c, factors = sp.factor_list(sp.expand(D))
    outside, inside = sp.Integer(1), sp.Integer(c)
    for f, e in factors:
        if e // 2:
            value = f.subs(k1, sample)
            outside *= (f if value > 0 else -f) ** (e // 2)
        if e % 2:
            inside *= f
    return outside * sp.sqrt(inside)


def inertia_at(p: Polynomial, at: dict):
    """The exact inertia of p at rational parameter values; None when the degree drops."""
    coeffs = [sp.Rational(c.xreplace(at)) for c in p.coeffs]
    if coeffs[0] == 0:
        return None
    return inertia_of_coefficients(coeffs)[0]


def plane_box(bounds) -> tuple[tuple[sp.Rational, sp.Rational], tuple[sp.Rational, sp.Rational]]:
    """((lo1, hi1), (lo2, hi2)) as exact rationals, checked (default ±10)."""
    if bounds is None:
        bounds = ((-10, 10), (-10, 10))
    try:
        (a, b), (c, d) = bounds
    except (TypeError, ValueError) as exc:
        raise InputError("bounds are ((k1_lo, k1_hi), (k2_lo, k2_hi))", value=bounds) from exc
    box = ((_rational(a), _rational(b)), (_rational(c), _rational(d)))
    if not (box[0][0] < box[0][1] and box[1][0] < box[1][1]):
        raise InputError("each bound must be (lo, hi) with lo < hi", value=bounds)
    return box


def cylindrical_cells(curves, params: tuple[sp.Symbol, sp.Symbol], box, decide
                      ) -> tuple[tuple, tuple, tuple[RegionCell, ...]]:
    """(critical k1 values, irreducible factors, cells) of the cylindrical decomposition
    of ``box`` along the curves (polynomials in the two parameters, exact) — on each
    cell every statement whose truth changes only across the curves has the truth of
    its sample point; ``decide({k1: x, k2: y})`` gives ``(right, stable)`` there (None:
    the cell is skipped)."""
    k1, k2 = params
    (lo1, hi1), (lo2, hi2) = box
    factors = _irreducible_factors(curves, (k1, k2))
    projection = []
    for f in factors:
        g = sp.Poly(f.as_expr(), k2)
        projection.append(g.LC())
        if g.degree() > 1:
            projection.append(sp.discriminant(f.as_expr(), k2))
        if g.degree() > 0:  # where the curve leaves the box through its bottom or top
            projection += [f.as_expr().subs(k2, lo2), f.as_expr().subs(k2, hi2)]
    for f, g in combinations(factors, 2):
        projection.append(sp.resultant(f.as_expr(), g.as_expr(), k2))
    projection = [e for e in projection if sp.sympify(e).free_symbols]
    critical = _roots_in(projection, k1, lo1, hi1)
    cells = []
    for strip, (left, right, s1) in enumerate(gaps(critical, lo1, hi1)):
        sections = _sections(factors, k2, {k1: s1}, lo2, hi2)
        bounds_of = [None] + [_section(factors[i], j, k1, k2, s1) for _, i, j in sections] + \
            [None]
        for pos, (low, high, s2) in enumerate(gaps([r for r, _, _ in sections], lo2, hi2)):
            verdict = decide({k1: s1, k2: s2})
            if verdict is None:  # pragma: no cover - the leading coefficient is a curve
                continue
            cells.append(RegionCell((left, right), (low, high), (s1, s2), verdict[0],
                                    verdict[1], bounds_of[pos], bounds_of[pos + 1], strip,
                                    pos))
    return tuple(critical), tuple(factors), tuple(cells)


def region_2d(p: Polynomial, params: tuple[sp.Symbol, sp.Symbol], bounds=None) -> Region2D:
    """The two-parameter region of p; see :func:`symstab.region`."""
    k1, k2 = params
    others = [s for s in p.params if s not in params]
    if others:
        raise InputError("fix the other parameters with at=: "
                         + ", ".join(s.name for s in others), value=p)
    box = plane_box(bounds)
    curves = boundary_polynomials(p)

    def decide(at):
        inertia = inertia_at(p, at)
        return None if inertia is None else (inertia.right, inertia.left == p.degree)

    critical, factors, cells = cylindrical_cells(curves.values(), (k1, k2), box, decide)
    conds = lienard_chipart(p)
    named = tuple((name, expr) for name, expr in curves.items() if sp.sympify(expr).free_symbols)
    region = Region2D(p, (k1, k2), box, named, cells, conds, critical, factors)
    object.__setattr__(region, "locator", partial(cell_position, region))
    object.__setattr__(region, "inertia_at", lambda x, y: inertia_at(p, {k1: x, k2: y}))
    return region


def cell_position(region: Region2D, x: sp.Rational, y: sp.Rational) -> tuple[int, int] | None:
    """(strip, position) of the open cell of ``region`` that holds the rational point
    (x, y) — exactly: x among the critical values, y among the curve sections over x —
    or None when the point is on a critical line, a curve, or outside the box."""
    (lo1, hi1), (lo2, hi2) = region.bounds
    if not (lo1 < x < hi1 and lo2 < y < hi2):
        return None
    k1, k2 = region.params
    strip = 0
    fx = _fraction(x)
    for r in region.critical:
        lo_r, hi_r = r.lo, r.hi
        if lo_r <= fx <= hi_r:
            if r.value == x:
                return None
            strip += bool(sp.Rational(x) > r.value)
            continue
        strip += hi_r < fx
    factors = region.factors
    if any(f.as_expr().xreplace({k1: x, k2: y}) == 0 for f in factors):
        return None
    sections = _sections(factors, k2, {k1: x}, lo2, hi2)
    position = 0
    fy = _fraction(y)
    for r, _, _ in sections:
        if r.lo == r.hi:
            position += r.lo < fy
        elif r.hi < fy:
            position += 1
        elif r.lo <= fy:
            position += bool(sp.Rational(y) > r.value)
    return strip, position
