"""Exact real roots of integer polynomials, with certified isolating intervals.

With python-flint, each irreducible factor (``fmpz_poly.factor``) is isolated by
``complex_roots`` (certified balls; real roots come with an exact zero imaginary
part); the balls are turned into rational intervals, checked by exact sign
evaluation, and handed to sympy's ``CRootOf`` so that the endpoints are exact
algebraic numbers without sympy isolating them again.  Without python-flint,
sympy's own isolation is used (same answers, slower on large coefficients).
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from ..errors import shown
from .balls import HAVE_FLINT
from .isolation import (
    arb_to_fraction,
    bisect_sign,
    coprime,
    descartes_intervals,
    newton_enclosure,
    real_intervals,
    refine_interval,
    refined_midpoints,
    sign_at,
    simplest_between,
    square_free_coefficients,
)

__all__ = ["RealRoot", "real_roots", "roots_inside", "gaps", "refine_interval",
           "square_free_coefficients", "descartes_intervals", "newton_enclosure", "coprime",
           "refined_midpoints", "sign_at", "defining_coefficients", "simplest_between",
           "bisect_sign", "LazyRoot", "injected_interval",
           "LazyQuadratic", "arb_to_fraction"]


class RealRoot:
    """A real root: its exact value and a rational isolating interval (lo, hi).

    ``value`` (a sympy Rational, radical or ``CRootOf``) may be given as a function that
    builds it: it is then built on first use, so that callers who only need the
    interval (refinement, signs, samples) never pay for sympy objects."""

    __slots__ = ("_value", "lo", "hi", "tight")

    def __init__(self, value, lo: Fraction, hi: Fraction,
                 tight: tuple[Fraction, Fraction] | None = None) -> None:
        self._value = value
        self.lo, self.hi = lo, hi
        #: a narrower isolating interval (flint's ball, before it was widened to few
        #: bits), the starting point for refinement; None when (lo, hi) is all there is
        self.tight = tight

    @property
    def value(self) -> sp.Expr:
        if callable(self._value) and not isinstance(self._value, sp.Basic):
            self._value = self._value()
        return self._value

    def narrowed(self, lo: Fraction, hi: Fraction) -> RealRoot:
        """The same root with a narrower isolating interval (its value still lazy)."""
        return RealRoot(self._value, lo, hi)

    def refined(self, bits: int) -> RealRoot:
        """The same root isolated to 2^−bits·max(1, |lo|) by exact bisection on its
        defining polynomial (:func:`refine_interval`); a rational is returned as it is."""
        if self.lo == self.hi:
            return self
        return self.narrowed(*refine_interval(defining_coefficients(self.value),
                                              self.lo, self.hi, bits))

    @property
    def is_zero(self) -> bool:
        """Whether the root is 0, from the interval when it decides."""
        if self.lo == self.hi:
            return self.lo == 0
        if self.lo > 0 or self.hi < 0:
            return False
        return bool(self.value == 0)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, RealRoot) and (self.value, self.lo, self.hi) == \
            (other.value, other.lo, other.hi)

    def __hash__(self) -> int:
        return hash((self.lo, self.hi))

    def __repr__(self) -> str:
        return f"RealRoot({shown(self.value)}, {shown(self.lo)}, {shown(self.hi)})"


def _coarsened(intervals: list[tuple[Fraction, Fraction]],
               coeffs: list[int]) -> list[tuple[Fraction, Fraction]]:
    """Isolating intervals of *all* real roots of a square-free polynomial (ascending,
    disjoint), widened to the dyadics of fewest bits inside the gaps between them.

    flint's balls carry its working precision (thousands of bits for a degree-80
    factor with large coefficients); every later step — sympy's Möbius transform of
    the factor, sign evaluations, sample points of regions — costs in those bits.  A
    widened interval still holds exactly one root: it lies inside the gaps, and every
    real root is in one of the given intervals.  Each end is checked (non-zero sign,
    a sign change); on any failure the given intervals are returned."""
    m = len(intervals)
    if m == 0:
        return intervals
    seps = [simplest_between(intervals[i][1], intervals[i + 1][0]) for i in range(m - 1)]
    out = []
    for i, (lo, hi) in enumerate(intervals):
        left = simplest_between(seps[i - 1] if i else None, lo) if lo != hi else lo
        right = simplest_between(hi, seps[i] if i < m - 1 else None) if lo != hi else hi
        if lo != hi and (left < 0 < right or sign_at(coeffs, left) * sign_at(coeffs, right) >= 0):
            return intervals
        out.append((left, right))
    return out


def _transformed(coeffs: list[int], a: int, b: int, c: int, d: int) -> list:
    """(c x + d)^n f((a x + b)/(c x + d)) as a dense ZZ list, highest degree first —
    sympy's ``dup_transform``, computed by python-flint (its pure-Python loop cost
    70 ms per root at degree 80)."""
    import flint

    p, q = flint.fmpz_poly([b, a]), flint.fmpz_poly([d, c])
    n = len(coeffs) - 1
    h = flint.fmpz_poly([coeffs[0]])
    qk = flint.fmpz_poly([1])
    for coeff in coeffs[1:]:
        qk *= q
        h = h * p + qk * coeff
    zz = sp.ZZ
    out = [zz(int(v)) for v in h.coeffs()][::-1]
    while out and not out[0]:
        out.pop(0)
    assert len(out) <= n + 1
    return out


def _real_interval(lo: Fraction, hi: Fraction, coeffs: list[int]):
    """sympy's ``RealInterval`` for (lo, hi), built as its ``__init__`` does but with
    the Möbius transform from :func:`_transformed`."""
    from sympy.polys.rootisolation import RealInterval

    neg = lo < 0
    if neg:  # f(−x) on (−hi, −lo), as sympy's dup_mirror
        n = len(coeffs) - 1
        coeffs = [c if (n - k) % 2 == 0 else -c for k, c in enumerate(coeffs)]
        lo, hi = -hi, -lo
    a, c, b, d = lo.numerator, lo.denominator, hi.numerator, hi.denominator
    zz = sp.ZZ
    return RealInterval((zz(a), zz(b), zz(c), zz(d), neg), _transformed(coeffs, a, b, c, d),
                        zz)


def _inject(root: sp.Expr, intervals: list[tuple[Fraction, Fraction]]) -> None:
    from sympy.polys import rootoftools

    if not isinstance(root, sp.CRootOf) or root.poly in rootoftools._reals_cache:
        return
    f = [int(c) for c in root.poly.rep.to_list()]
    rootoftools._reals_cache[root.poly] = _LazyIntervals(
        lambda i: _real_interval(*intervals[i], f), intervals)


def injected_interval(root: sp.Expr) -> tuple[Fraction, Fraction] | None:
    """The isolating interval this module handed sympy for a real ``CRootOf`` it built,
    None for any other root — so that refining it needs no second isolation."""
    from sympy.polys import rootoftools

    if not isinstance(root, sp.CRootOf):
        return None
    if root.poly not in rootoftools._reals_cache:
        return None
    cached = rootoftools._reals_cache[root.poly]
    if isinstance(cached, _LazyIntervals) and root.index < len(cached):
        return cached.bounds[root.index]
    return None


class _LazyIntervals(list):
    """sympy's list of isolating intervals of a polynomial's real roots, each built on
    first use: sympy reads one root's interval to evaluate it, and building one is a
    Möbius transform of the whole polynomial (180 ms at degree 80 with 70,000-bit
    coefficients — 14 s for all the roots of a region's boundary polynomial)."""

    def __init__(self, make, bounds: list[tuple[Fraction, Fraction]]) -> None:
        super().__init__([None] * len(bounds))
        self._make = make
        self.bounds = bounds

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        value = list.__getitem__(self, i)
        if value is None:
            value = self._make(i % len(self))
            list.__setitem__(self, i, value)
        return value

    def __iter__(self):
        return (self[i] for i in range(len(self)))


def _crootof(coeffs: list[int], x: sp.Symbol, index: int) -> sp.Expr:
    """CRootOf of an irreducible integer polynomial (coefficients highest first), without
    sympy's rescaling."""
    from sympy.polys.rootoftools import ComplexRootOf

    poly = sp.PurePoly.from_list(coeffs, x, domain=sp.ZZ)
    try:
        return ComplexRootOf._new(poly, index)
    except Exception:  # pragma: no cover - sympy internals changed: public route
        return sp.CRootOf(poly.as_expr(), x, index)


def _flint_roots(poly: sp.Poly) -> list[RealRoot]:
    import flint

    x = poly.gen
    out: list[RealRoot] = []
    ints = [int(c) for c in poly.all_coeffs()]
    _, factors = flint.fmpz_poly(ints[::-1]).factor()
    for f, _ in factors:
        coeffs = [int(c) for c in f.coeffs()][::-1]
        if coeffs[0] < 0:
            coeffs = [-c for c in coeffs]
        if len(coeffs) == 2:
            r = Fraction(-coeffs[1], coeffs[0])
            out.append(RealRoot(sp.Rational(r.numerator, r.denominator), r, r))
            continue
        tight = real_intervals(f)
        intervals = _coarsened(tight, coeffs)
        if len(coeffs) == 3:  # radicals, as sympy writes them (built on first use)
            out.extend(RealRoot(LazyQuadratic(coeffs, x, i), lo, hi)
                       for i, (lo, hi) in enumerate(intervals))
            continue
        for i, (lo, hi) in enumerate(intervals):
            out.append(RealRoot(LazyRoot(coeffs, x, i, intervals), lo, hi, tight[i]))
    return out


class LazyQuadratic:
    """The i-th real root (ascending) of an irreducible quadratic, as sympy's radical."""

    __slots__ = ("coeffs", "x", "index")

    def __init__(self, coeffs, x, index) -> None:
        self.coeffs, self.x, self.index = coeffs, x, index

    def __call__(self) -> sp.Expr:
        x = self.x
        expr = sp.Add(*[c * x ** (2 - k) for k, c in enumerate(self.coeffs)])
        return sorted((r for r in sp.roots(expr, x) if r.is_real), key=sp.N)[self.index]


class LazyRoot:
    """Builds the i-th real root of an irreducible integer polynomial as a CRootOf, its
    isolating intervals handed to sympy (no second isolation)."""

    __slots__ = ("coeffs", "x", "index", "intervals")

    def __init__(self, coeffs, x, index, intervals) -> None:
        self.coeffs, self.x, self.index, self.intervals = coeffs, x, index, intervals

    def __call__(self) -> sp.Expr:
        root = _crootof(self.coeffs, self.x, self.index)
        _inject(root, self.intervals)
        return root


def _sympy_roots(poly: sp.Poly) -> list[RealRoot]:
    out = []
    for (a, b), _ in poly.intervals():
        out.append((Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))))
    values = poly.real_roots(multiple=True)
    distinct = []
    for v in values:
        if not distinct or distinct[-1] != v:
            distinct.append(v)
    return [RealRoot(v, lo, hi) for v, (lo, hi) in zip(distinct, out, strict=True)]


def _separate(roots: list[RealRoot], coeffs_of) -> list[RealRoot]:
    """Sort and bisect until consecutive intervals are disjoint (each root's defining
    polynomial computed once: a radical's is a minimal polynomial)."""
    known: dict = {}

    def cached(root: RealRoot):
        if isinstance(root._value, LazyRoot | LazyQuadratic):  # flint's factor: no sympy
            return root._value.coeffs
        if root.value not in known:
            known[root.value] = coeffs_of(root.value)
        return known[root.value]

    roots = sorted(roots, key=lambda r: r.lo)
    changed = True
    while changed:
        changed = False
        for i in range(len(roots) - 1):
            a, b = roots[i], roots[i + 1]
            if a.hi >= b.lo:
                roots[i], roots[i + 1] = _halve(a, cached), _halve(b, cached)
                changed = True
        roots.sort(key=lambda r: r.lo)
    return roots


def _halve(r: RealRoot, coeffs_of) -> RealRoot:
    """One bisection of r's interval; ``coeffs_of(r)``: its defining polynomial."""
    if r.lo == r.hi:
        return r
    coeffs = coeffs_of(r)
    mid = (r.lo + r.hi) / 2
    s = sign_at(coeffs, mid)
    if s == 0:
        return RealRoot(r._value, mid, mid)
    if s * sign_at(coeffs, r.lo) < 0:
        return RealRoot(r._value, r.lo, mid)
    return RealRoot(r._value, mid, r.hi)


def real_roots(poly: sp.Poly) -> list[RealRoot]:
    """Distinct real roots of a polynomial with integer coefficients, ascending.

    Intervals are pairwise disjoint, so any rational between ``roots[i].hi`` and
    ``roots[i+1].lo`` separates the two roots.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> [r.value for r in real_roots(sp.Poly((x**2 - 2) * (x - 1), x))]
    [-sqrt(2), 1, sqrt(2)]
    """
    if poly.degree() <= 0:
        return []
    try:  # flint's factorisation takes repeated factors apart itself
        roots = _flint_roots(poly) if HAVE_FLINT else _sympy_roots(poly.sqf_part())
    except ArithmeticError:  # a ball that does not isolate: sympy's exact isolation
        roots = _sympy_roots(poly.sqf_part())

    return _separate(roots, defining_coefficients)


def defining_coefficients(value: sp.Expr) -> list[int]:
    """An integer polynomial (highest degree first) with the real algebraic ``value`` as
    a simple root: the CRootOf's own, q·x − p for a rational, the minimal polynomial of a
    radical (sympy writes quadratic roots as sqrt)."""
    if isinstance(value, sp.CRootOf):
        return [int(c) for c in value.poly.all_coeffs()]
    if value.is_Rational:
        return [int(value.q), -int(value.p)]
    m = sp.Poly(sp.minimal_polynomial(value, sp.Dummy("x")))
    return [int(c) for c in m.clear_denoms()[1].all_coeffs()]


def roots_inside(poly: sp.Poly, lo: Fraction, hi: Fraction) -> list[RealRoot]:
    """The distinct real roots of an integer polynomial strictly inside (lo, hi).

    A root whose isolating interval reaches over ``lo`` or ``hi`` is decided exactly:
    the interval is halved (exact signs of the square-free part) until it lies on one
    side, and a root equal to the end is not inside.

    >>> x = sp.Symbol("x")
    >>> [r.value for r in roots_inside(sp.Poly(x * (x - 1) * (3 * x - 1), x), Fraction(0),
    ...                                Fraction(1))]
    [1/3]
    """
    roots = real_roots(poly)
    if not roots:
        return []
    sqf = [int(c) for c in poly.sqf_part().all_coeffs()]
    out = []
    for r in roots:
        a, b = r.lo, r.hi
        if a != b and sign_at(sqf, a) == 0:  # an interval closed at its root
            a = b = a
        elif a != b and sign_at(sqf, b) == 0:
            a = b = b
        for edge in (lo, hi):
            if a < edge < b:
                if sign_at(sqf, edge) == 0:  # the root is the edge itself
                    a = b = edge
                    break
                s_a = sign_at(sqf, a)
                a, b = (a, edge) if s_a * sign_at(sqf, edge) < 0 else (edge, b)
        if a != b and lo <= a and b <= hi:  # strictly inside: ends off lo and hi
            s_a = sign_at(sqf, a)
            while a == lo or b == hi:
                mid = (a + b) / 2
                s_m = sign_at(sqf, mid)
                if s_m == 0:
                    a = b = mid
                elif s_m == s_a:
                    a = mid
                else:
                    b = mid
        if (a == b and lo < a < hi) or (a != b and lo < a and b < hi):
            out.append(RealRoot(r._value, a, b, r.tight) if (a, b) != (r.lo, r.hi) else r)
    return out


def _q(f: Fraction) -> sp.Rational:
    return sp.Rational(f.numerator, f.denominator)


def gaps(roots: list[RealRoot], lo=None, hi=None) -> list[tuple]:
    """(left, right, rational sample) for each gap between lo, the roots and hi.

    ``roots`` as returned by :func:`real_roots` (disjoint, ascending); ``lo``/``hi``
    rational bounds, or None for −∞/+∞.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> [g[2] for g in gaps(real_roots(sp.Poly(x**2 - 4, x)))]
    [-3, 0, 3]
    """
    left = sp.S.NegativeInfinity if lo is None else lo
    right = sp.S.Infinity if hi is None else hi
    edges = [left, *(r.value for r in roots), right]
    if not roots:
        sample = sp.Integer(0) if lo is None and hi is None else \
            (lo + hi) / 2 if lo is not None and hi is not None else \
            (lo + 1 if lo is not None else hi - 1)
        return [(left, right, sample)]
    lows = [lo, *(_q(r.hi) for r in roots)]
    highs = [*(_q(r.lo) for r in roots), hi]
    samples = []
    for a, b in zip(lows, highs, strict=True):
        if a is None:
            samples.append(sp.floor(b) - 1)
        elif b is None:
            samples.append(sp.ceiling(a) + 1)
        else:
            samples.append((a + b) / 2)
    return [(edges[i], edges[i + 1], samples[i]) for i in range(len(samples))]
