"""Robust stability of interval polynomials: Kharitonov's theorem, exactly.

p(s) = a_n s^n + … + a_0 with every a_k in [l_k, u_k] (independent, exact rationals) is
Hurwitz stable for *every* choice iff the four Kharitonov polynomials are — the vertices
whose coefficients, lowest degree first, follow the patterns

    K1: l l u u l l u u …,   K2: u u l l u u l l …,
    K3: l u u l l u u l …,   K4: u l l u u l l u …,

provided the degree does not drop over the box (0 ∉ [l_n, u_n]).  Each is decided by its
exact inertia; when one is not stable it *is* the certified destabilising member: a
polynomial of the family, with exact coefficients and its exact root counts.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from itertools import product

import sympy as sp

from ..algebraic.criteria import region
from ..errors import InputError, SymstabError, shown
from ..exact.cauchy import complex_inertia, inertia_of_coefficients
from ..input.limits import MAX_DEGREE, MAX_ROBUST_PARAMETERS
from ..input.models import Polynomial, as_fraction
from ..input.numbers import coerce_number
from ..input.parse import as_polynomial, as_symbol
from ..numeric.argument import axis_parts
from ..options import checked
from ..results import Inertia, Rendered

__all__ = ["robust", "Robust", "RobustEdges", "ZeroExclusion", "kharitonov_polynomials",
           "complex_kharitonov_polynomials"]

@dataclass(frozen=True, repr=False)
class Robust(Rendered):
    """Kharitonov's test of an interval polynomial.

    Attributes
    ----------
    bounds : tuple of (lo, hi)
        The coefficient intervals, highest degree first (exact).
    var : sympy.Symbol
    kharitonov : tuple of Polynomial
        K1 … K4.
    inertias : tuple of Inertia
        Their exact root counts.
    robust : bool
        Every member of the family is asymptotically stable.
    member : Polynomial or None
        When not robust: a member that is not asymptotically stable (a Kharitonov
        polynomial), with ``member_inertia`` its exact counts.
    premise : str
        The theorem's premise, as checked.
    names : tuple of str
        The vertex names: K1…K4, or for complex coefficients K1+…K4+ (the corners of the
        value rectangles for ω ≥ 0) and K1−…K4− (ω ≤ 0).  ``bounds`` then holds
        ((re lo, re hi), (im lo, im hi)) per coefficient.
    """

    bounds: tuple[tuple[sp.Rational, sp.Rational], ...]
    var: sp.Symbol
    kharitonov: tuple[Polynomial, ...]
    inertias: tuple[Inertia, ...]
    robust: bool
    member: Polynomial | None
    member_inertia: Inertia | None
    premise: str
    names: tuple[str, ...] = ("K1", "K2", "K3", "K4")

    @property
    def verdict(self) -> str:
        return "ROBUSTLY_STABLE" if self.robust else "NOT_ROBUSTLY_STABLE"

    def __repr__(self) -> str:
        return f"Robust({self.verdict}, degree {len(self.bounds) - 1})"


def kharitonov_polynomials(bounds: Sequence[tuple[sp.Rational, sp.Rational]]
                           ) -> dict[str, list[sp.Rational]]:
    """The four vertex polynomials (coefficients highest degree first) of the intervals
    ``bounds`` (highest degree first): the corners of the value-set rectangle for ω ≥ 0,
    derived as for complex coefficients (:func:`complex_kharitonov_polynomials` with no
    imaginary parts) — the textbook patterns lluu, uull, luul, ullu (lowest degree first)
    are what that derivation gives.

    >>> kharitonov_polynomials([(1, 1), (2, 3), (4, 5)])["K1"]
    [1, 2, 4]
    """
    zero = (sp.Integer(0), sp.Integer(0))
    corners = complex_kharitonov_polynomials([(b, zero) for b in bounds], signs=(1,))
    return {name[:-1]: [sp.re(c) for c in coeffs] for name, coeffs in corners.items()}


#: i^k for k mod 4, as (real, imaginary)
_UNIT_POWERS = ((1, 0), (0, 1), (-1, 0), (0, -1))


def complex_kharitonov_polynomials(bounds: Sequence, signs: Sequence[int] = (1, -1)
                                   ) -> dict[str, list[sp.Expr]]:
    """The eight vertex polynomials of a complex interval polynomial, each coefficient
    α_k + iβ_k with α_k, β_k in their intervals; ``bounds`` per coefficient (highest
    degree first) ((α lo, α hi), (β lo, β hi)).

    For ω ≥ 0 (and again for ω ≤ 0) the value set p(iω) is a rectangle: its real part
    takes α_k (k even) or β_k (k odd) with the sign of Re(i^k ω^k)/Im, its imaginary part
    the other; each corner is one polynomial (Kharitonov, 1978).  K1 is the (min, min)
    corner, K2 (max, max), K3 (min, max), K4 (max, min); ``signs``: the half-axes
    (+1: ω ≥ 0, −1: ω ≤ 0; a real family needs the first only).

    >>> K = complex_kharitonov_polynomials([((1, 1), (0, 0)), ((1, 2), (0, 1))])
    >>> K["K1+"], K["K2-"]
    ([1, 1], [1, 2 + I])
    """
    low_first = list(reversed(bounds))
    corners = {"K1": (0, 0), "K2": (1, 1), "K3": (0, 1), "K4": (1, 0)}
    out = {}
    for sign in signs:
        tag = "+" if sign > 0 else "-"
        for name, (re_max, im_max) in corners.items():
            coeffs = []
            for k, ((a_lo, a_hi), (b_lo, b_hi)) in enumerate(low_first):
                c, d = _UNIT_POWERS[k % 4]  # (sign·i)^k = c + i·d
                d *= sign if k % 2 else 1
                if c != 0:  # α_k in the real part (times c), β_k in the imaginary (times c)
                    a = (a_hi if (c > 0) == bool(re_max) else a_lo)
                    b = (b_hi if (c > 0) == bool(im_max) else b_lo)
                else:  # β_k in the real part (times −d), α_k in the imaginary (times d)
                    b = (b_hi if (-d > 0) == bool(re_max) else b_lo)
                    a = (a_hi if (d > 0) == bool(im_max) else a_lo)
                coeffs.append(sp.Rational(a) + sp.I * sp.Rational(b) if b else
                              sp.Rational(a))
            out[name + tag] = list(reversed(coeffs))
    return out


def _is_complex_item(x: object) -> bool:
    return isinstance(x, tuple | list) and len(x) == 2 and all(
        isinstance(v, tuple | list) for v in x)


def _robust_complex(items: Sequence, x: sp.Symbol) -> Robust:
    bounds = []
    for k, c in enumerate(items):
        if _is_complex_item(c):
            bounds.append((_interval(c[0], f"coefficient {k} (real part)"),
                           _interval(c[1], f"coefficient {k} (imaginary part)")))
        else:
            bounds.append((_interval(c, f"coefficient {k}"), (sp.Integer(0), sp.Integer(0))))
    (a_lo, a_hi), (b_lo, b_hi) = bounds[0]
    if a_lo <= 0 <= a_hi and b_lo <= 0 <= b_hi:
        raise InputError("the leading coefficient's rectangle contains 0: the degree drops "
                         "inside the box and Kharitonov's theorem does not apply",
                         value=items[0])
    premise = (f"degree {len(bounds) - 1} throughout the box (0 outside the leading "
               "coefficient's rectangle); real and imaginary parts independent intervals")
    polys, inertias, names = [], [], []
    member = member_inertia = None
    for name, coeffs in complex_kharitonov_polynomials(bounds).items():
        poly = Polynomial(tuple(coeffs), x)
        inert = complex_inertia(coeffs)
        polys.append(poly)
        inertias.append(inert)
        names.append(name)
        if member is None and (inert.right or inert.imaginary):
            member, member_inertia = poly, inert
    return Robust(tuple(bounds), x, tuple(polys), tuple(inertias), member is None, member,
                  member_inertia, premise, tuple(names))


def _interval(x: object, what: str) -> tuple[sp.Rational, sp.Rational]:
    if isinstance(x, tuple | list) and len(x) != 2:
        raise InputError(f"{what}: an interval is a pair (lo, hi), got {shown(x)}", value=x)
    if isinstance(x, tuple | list):
        lo, hi = (coerce_number(v)[0] for v in x)
    else:
        lo = hi = coerce_number(x)[0]
    if not (lo.is_Rational and hi.is_Rational):
        raise InputError(f"{what}: the bounds must be exact real numbers, got {shown(x)}", value=x)
    if lo > hi:
        raise InputError(f"{what}: lo > hi in {shown(x)}", value=x)
    return sp.Rational(lo), sp.Rational(hi)


def _from_polynomial(p: object, bounds: Mapping, var) -> tuple[list, sp.Symbol]:
    """Intervals of a polynomial whose coefficients are numbers or single parameters."""
    poly = as_polynomial(p, var)
    names = _bound_names(poly, bounds)
    out = []
    used = set()
    for c in poly.coeffs:
        if c.is_Rational:
            out.append((sp.Rational(c), sp.Rational(c)))
            continue
        if not (isinstance(c, sp.Symbol) and c.name not in used):
            raise _NotInterval(c)
        used.add(c.name)
        out.append(_interval(names[c.name], c.name))
    return out, poly.var


def _bound_names(poly: Polynomial, bounds: Mapping) -> dict:
    """Parameter name → interval; every parameter needs one and every name must occur."""
    names = {as_symbol(k).name: v for k, v in bounds.items()}
    have = {q.name for q in poly.params}
    missing = sorted(have - set(names))
    if missing:
        raise InputError(f"no interval for {', '.join(missing)}", value=bounds)
    extra = sorted(set(names) - have)
    if extra:
        raise InputError(f"{', '.join(extra)} not in the polynomial {poly} (a typo?)",
                         value=bounds)
    return names


class _NotInterval(Exception):
    """A coefficient that is not one independent parameter: not an interval polynomial."""


@dataclass(frozen=True, repr=False)
class RobustEdges(Rendered):
    """The edge theorem for a family affine in parameters over a box.

    Attributes
    ----------
    polynomial : Polynomial
        p(s, q), affine in the parameters.
    params : tuple of Symbol
    box : tuple of (lo, hi)
    edges : tuple of (free parameter, fixed values, stable set of the free parameter)
        Every edge of the box, with the exact set of the free parameter's values for
        which the edge polynomial is asymptotically stable.
    robust : bool
    member : Polynomial or None
        A member (a point of the box) that is not asymptotically stable, with
        ``member_inertia`` its exact counts, and ``point`` the parameter values.
    """

    polynomial: Polynomial
    params: tuple[sp.Symbol, ...]
    box: tuple[tuple[sp.Rational, sp.Rational], ...]
    edges: tuple
    robust: bool
    member: Polynomial | None
    member_inertia: Inertia | None
    point: dict | None

    def value_sets(self, omegas) -> list:
        """The value set {p(iω, q) : q in the box} at each ω: for a family affine in q it
        is the convex polygon spanned by the images of the box's vertices; returned as
        the vertex images (complex numpy arrays, hull order)."""
        import numpy as np

        expr = self.polynomial.as_expr()
        f = sp.lambdify((self.polynomial.var, *self.params), expr, "numpy")
        corners = list(product(*((float(lo), float(hi)) for lo, hi in self.box)))
        out = []
        for w in omegas:
            z = np.array([complex(f(1j * float(w), *c)) for c in corners])
            out.append(_hull(z))
        return out

    def zero_exclusion(self, max_pieces: int = 20000) -> ZeroExclusion:
        """An independent, exact check of the verdict: the centre of the box is stable
        and 0 lies outside every value set p(iω, box), ω in [0, R] (R a root-modulus
        bound of the whole family, beyond which no value set can hold 0).  On each piece
        [a, b] of the ω axis one rational direction d separates all the box vertices'
        images, Re(d̄·p_v(iω)) > 0, proved by an exact Taylor bound around the midpoint;
        pieces that fail are halved.

        Examples
        --------
        >>> r = robust("s^3 + (2 + q) s^2 + (1 + q + r) s + r", {"q": (0, 1), "r": (1, 2)},
        ...            "s")
        >>> z = r.zero_exclusion()
        >>> z.excluded, z.centre_stable
        (True, True)
        """
        return _zero_exclusion(self, max_pieces)

    def plot(self, ax=None, **kwargs):
        """The value sets p(iω, box) at several frequencies with the origin: the family is
        robustly stable iff no value set contains 0 (zero exclusion) — the edge theorem's
        exact verdict is in the title."""
        from ..render import plots_design

        return plots_design.value_sets(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return f"RobustEdges({'ROBUSTLY_STABLE' if self.robust else 'NOT_ROBUSTLY_STABLE'})"


@dataclass(frozen=True)
class ZeroExclusion:
    """The zero-exclusion certificate of an affine family (see
    :meth:`RobustEdges.zero_exclusion`).

    ``excluded``: 0 outside every value set on [0, bound], each of ``pieces`` (a, b)
    certified by the rational direction in ``directions``; ``failed`` the ω-interval
    where separation failed (0 in or within 2^-40 of a value set) when not excluded.
    """

    bound: Fraction
    pieces: tuple[tuple[Fraction, Fraction], ...]
    directions: tuple[tuple[Fraction, Fraction], ...]
    centre_stable: bool
    failed: tuple[Fraction, Fraction] | None

    @property
    def excluded(self) -> bool:
        return self.failed is None

    def __str__(self) -> str:
        if self.failed is None:
            return (f"zero excluded on [0, {float(self.bound):.6g}]: {len(self.pieces)} "
                    "pieces, each separated exactly; the centre of the box is "
                    + ("stable" if self.centre_stable else "NOT stable"))
        a, b = self.failed
        return f"zero not excluded: a value set holds 0 near omega in [{float(a):.10g}, " \
               f"{float(b):.10g}]"


def _taylor_lower(g: list[Fraction], m: Fraction, r: Fraction) -> Fraction:
    """A lower bound of g (lowest degree first) on [m − r, m + r]: the Taylor
    coefficients at m, exactly, then c0 − Σ|c_k| r^k."""
    c = list(g)
    n = len(c)
    for i in range(n):  # Taylor shift by m (synthetic division, exact)
        for j in range(n - 2, i - 1, -1):
            c[j] += m * c[j + 1]
    return c[0] - sum(abs(ck) * r**k for k, ck in enumerate(c) if k)


def _zero_exclusion(r: RobustEdges, max_pieces: int) -> ZeroExclusion:
    params, box = r.params, r.box
    expr = r.polynomial.as_expr()
    x = r.polynomial.var
    verts = []
    for v in product(*box):
        coeffs = sp.Poly(expr.subs(dict(zip(params, v, strict=True))), x).all_coeffs()
        verts.append(axis_parts([as_fraction(c) for c in coeffs]))
    centre = {q: (lo + hi) / 2 for q, (lo, hi) in zip(params, box, strict=True)}
    c_coeffs = sp.Poly(expr.subs(centre), x).all_coeffs()
    inert, _ = inertia_of_coefficients(c_coeffs)
    # a root-modulus bound of every member (Cauchy): 1 + max|a_k| / min|a_n| over the box
    coeff_polys = sp.Poly(expr, x).all_coeffs()
    values = [[abs(as_fraction(sp.sympify(c).subs(dict(zip(params, v, strict=True)))))
               for v in product(*box)] for c in coeff_polys]
    lead = min(values[0])
    bound = 1 + max((max(vs) for vs in values[1:]), default=Fraction(0)) / lead

    def ev(p, w):
        out = Fraction(0)
        for ck in reversed(p):
            out = out * w + ck
        return out
    todo = [(Fraction(0), bound)]
    pieces, dirs = [], []
    floor = bound / 2**40
    while todo:
        a, b = todo.pop()
        m, rad = (a + b) / 2, (b - a) / 2
        near = _nearest_to_origin([complex(float(ev(U, m)), float(ev(V, m)))
                                   for U, V in verts])
        if near is None:  # 0 in the value set at m: not robust near here
            return ZeroExclusion(bound, tuple(pieces), tuple(dirs), not (inert.right or
                                 inert.imaginary), (a, b))
        scale = max(abs(near.real), abs(near.imag))
        dr = Fraction(round(near.real / scale * 2**20), 2**20)
        di = Fraction(round(near.imag / scale * 2**20), 2**20)
        ok = all(_taylor_lower([dr * u + di * v for u, v in zip(U, V, strict=True)], m, rad)
                 > 0 for U, V in verts)
        if ok:
            pieces.append((a, b))
            dirs.append((dr, di))
            continue
        if b - a < floor or len(pieces) + len(todo) > max_pieces:
            return ZeroExclusion(bound, tuple(pieces), tuple(dirs), not (inert.right or
                                 inert.imaginary), (a, b))
        todo += [(m, b), (a, m)]
    pieces_sorted = sorted(zip(pieces, dirs, strict=True))
    return ZeroExclusion(bound, tuple(p for p, _ in pieces_sorted),
                         tuple(d for _, d in pieces_sorted),
                         not (inert.right or inert.imaginary), None)


def _nearest_to_origin(points: list[complex]) -> complex | None:
    """The point of the convex hull nearest to 0 (the best separating direction), None
    when 0 is inside (floats: only a direction; the separation is then proved exactly)."""
    hull = _hull(points)
    if len(hull) >= 3:
        n = len(hull)
        if all(((hull[(i + 1) % n] - hull[i]).conjugate() * (-hull[i])).imag > 0
               for i in range(n)):
            return None
    best = min(hull, key=abs)
    for i in range(len(hull)):
        p, q = hull[i], hull[(i + 1) % len(hull)]
        e = q - p
        if abs(e) == 0:
            continue
        t = max(0.0, min(1.0, -(p.conjugate() * e).real / abs(e) ** 2))
        c = p + t * e
        if abs(c) < abs(best):
            best = c
    return best if abs(best) > 0 else None


def _hull(z):
    """The convex hull of points in the plane (complex), counter-clockwise (monotone
    chain)."""
    pts = sorted(set((float(p.real), float(p.imag)) for p in z))
    if len(pts) <= 2:
        return [complex(*p) for p in pts]

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return [complex(*p) for p in lower[:-1] + upper[:-1]]


def _edges(p: object, bounds: Mapping, var) -> RobustEdges:
    """Every edge of the box checked exactly by the one-parameter region machinery."""
    poly = as_polynomial(p, var)
    params = poly.params
    names = _bound_names(poly, bounds)
    if len(params) > MAX_ROBUST_PARAMETERS:
        raise InputError(f"{len(params)} uncertain parameters: the edge theorem checks "
                         f"p·2^(p−1) edges, at most {MAX_ROBUST_PARAMETERS} parameters (the "
                         "documented limit)", value=len(params))
    for c in poly.coeffs:
        if sp.Poly(c, *params).total_degree() > 1:
            raise InputError(f"the coefficient {c} is not affine in the parameters: the edge "
                             "theorem does not apply (multilinear families); map the box "
                             "with symstab.chart instead", value=c)
    box = tuple(_interval(names[q.name], q.name) for q in params)
    lead = poly.coeffs[0]
    lead_values = [lead.subs(dict(zip(params, v, strict=True)))
                   for v in product(*box)]
    if min(lead_values) <= 0 <= max(lead_values):
        raise InputError("the leading coefficient can vanish on the box: the degree drops "
                         "and the edge theorem does not apply", value=lead)
    edges, member, member_inertia, point = [], None, None, None
    for i, q in enumerate(params):
        others = [j for j in range(len(params)) if j != i]
        for fixed in product(*(box[j] for j in others)):
            values = dict(zip((params[j] for j in others), fixed, strict=True))
            edge = sp.expand(poly.as_expr().subs(values))
            lo, hi = box[i]
            stable = region(edge, poly.var, q) if edge.has(q) else (
                sp.S.Reals if _stable(edge, poly.var) else sp.S.EmptySet)
            edges.append((q, values, stable))
            bad = sp.Interval(lo, hi) - stable
            if member is None and bad is not sp.S.EmptySet:
                t = _a_point(bad)
                here = {**values, q: t}
                m = as_polynomial(sp.expand(poly.as_expr().subs(here)), poly.var)
                inert, _ = inertia_of_coefficients(m.coeffs)
                member, member_inertia, point = m, inert, here
    return RobustEdges(poly, params, box, tuple(edges), member is None, member,
                       member_inertia, point)


def _is_complex_number(c: object) -> bool:
    if isinstance(c, tuple | list | str):
        return False
    try:
        v = coerce_number(c)[0]
    except SymstabError:
        return False
    return bool(v.is_number and not v.is_extended_real)


def _stable(expr: sp.Expr, x: sp.Symbol) -> bool:
    inert, _ = inertia_of_coefficients(as_polynomial(expr, x).coeffs)
    return not (inert.right or inert.imaginary)


def _a_point(S: sp.Set) -> sp.Rational:
    """A rational point of a non-empty set of reals (an end when it belongs)."""
    part = S.args[0] if isinstance(S, sp.Union) else S
    if isinstance(part, sp.FiniteSet):
        return sp.nsimplify(min(part))
    lo, hi = part.start, part.end
    if lo in part and lo.is_Rational:
        return lo
    if hi in part and hi.is_Rational:
        return hi
    mid = (lo + hi) / 2
    return sp.Rational(sp.nsimplify(mid)) if mid.is_Rational else \
        sp.Rational(sp.Float(mid, 30)).limit_denominator(10**12)


@checked
def robust(p: object, bounds: Mapping | None = None, var: str | sp.Symbol | None = None
           ) -> Robust | RobustEdges:
    """Is the interval polynomial stable for every coefficient in its box? Kharitonov's
    theorem, each vertex decided by exact inertia.

    Parameters
    ----------
    p : polynomial or sequence
        Either a polynomial whose coefficients are numbers or distinct parameters
        (``"s^3 + a2 s^2 + a1 s + a0"`` with ``bounds={"a2": (2, 3), …}``), or a sequence
        of coefficient intervals ``(lo, hi)`` (or numbers), highest degree first.
    bounds : mapping, optional
        Parameter → (lo, hi), exact numbers.
    var : str or Symbol, optional

    Returns
    -------
    Robust or RobustEdges
        For an interval polynomial: ``robust``, the four Kharitonov polynomials with their
        exact inertias, and when not robust a destabilising member with its exact counts.
        For coefficients affine in shared parameters: the edge theorem — every edge of the
        box decided exactly by the one-parameter region, and a destabilising point.

    Raises
    ------
    InputError
        A box whose leading coefficient can vanish (the degree would drop: the theorem
        does not apply), coefficients that are not independent intervals.

    Examples
    --------
    >>> robust("s^3 + a2 s^2 + a1 s + a0", {"a2": (2, 3), "a1": (2, 3), "a0": (1, 2)},
    ...        "s").robust
    True
    >>> r = robust([(1, 1), (2, 3), (2, 3), (1, 5)])
    >>> r.robust, r.member.coeffs, r.member_inertia.right
    (False, (1, 2, 2, 5), 2)
    >>> robust("s^3 + (2 + q) s^2 + (1 + q + r) s + r", {"q": (0, 1), "r": (1, 2)},
    ...        "s").robust
    True
    """
    if bounds is not None and not isinstance(bounds, Mapping):
        raise InputError(f"bounds must be a mapping of names to intervals ({{'q': (0, 1)}}), "
                         f"got {shown(bounds)}", value=bounds)
    if isinstance(p, Sequence) and not isinstance(p, str) and len(p) > MAX_DEGREE + 1:
        raise InputError(f"degree {len(p) - 1} is beyond the documented limit {MAX_DEGREE}",
                         value=len(p))
    if bounds is not None:
        try:
            intervals, x = _from_polynomial(p, bounds, var)
        except _NotInterval:  # coefficients share parameters: affine family, edges
            return _edges(p, bounds, var)
    else:
        if isinstance(p, str) or not isinstance(p, Sequence) or len(p) < 2:
            raise InputError("give a polynomial with bounds={name: (lo, hi)}, or a sequence "
                             "of coefficient intervals (lo, hi), highest degree first",
                             value=p)
        x = as_symbol(var) if var is not None else sp.Symbol("s")
        if any(_is_complex_item(c) or _is_complex_number(c) for c in p):
            return _robust_complex(p, x)
        intervals = [_interval(c, f"coefficient {k}") for k, c in enumerate(p)]
    lo, hi = intervals[0]
    if lo <= 0 <= hi:
        raise InputError(f"the leading coefficient's interval [{lo}, {hi}] contains 0: the "
                         "degree drops inside the box and Kharitonov's theorem does not "
                         "apply", value=intervals[0])
    premise = (f"degree {len(intervals) - 1} throughout the box (leading coefficient in "
               f"[{lo}, {hi}], never 0); coefficients independent intervals")
    polys, inertias = [], []
    member = member_inertia = None
    for coeffs in kharitonov_polynomials(intervals).values():
        poly = Polynomial(tuple(coeffs), x)
        inert, _ = inertia_of_coefficients(poly.coeffs)
        polys.append(poly)
        inertias.append(inert)
        if member is None and (inert.right or inert.imaginary):
            member, member_inertia = poly, inert
    return Robust(tuple(intervals), x, tuple(polys), tuple(inertias), member is None, member,
                  member_inertia, premise)
