"""Exact real roots of integer polynomials, with certified isolating intervals.

With python-flint, each irreducible factor (``fmpz_poly.factor``) is isolated by
``complex_roots`` (certified balls; real roots come with an exact zero imaginary
part); the balls are turned into rational intervals, checked by exact sign
evaluation, and handed to sympy's ``CRootOf`` so that the endpoints are exact
algebraic numbers without sympy isolating them again.  Without python-flint,
sympy's own isolation is used (same answers, slower on large coefficients).
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp

from ..errors import shown
from .balls import HAVE_FLINT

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


def sign_at(coeffs: list[int], x: Fraction) -> int:
    """Exact sign of the polynomial (highest degree first) at a rational x."""
    num, den = x.numerator, x.denominator
    acc = 0
    scale = 1
    for c in coeffs:  # homogeneous Horner: acc = Σ c_k num^(n-k) den^k
        acc = acc * num + c * scale
        scale *= den
    return (acc > 0) - (acc < 0)


def coprime(u: list[Fraction], v: list[Fraction]) -> bool:
    """Whether two rational polynomials (coefficients lowest first) have no common root:
    by flint's gcd when installed; False without flint (the caller computes the gcd)."""
    if not HAVE_FLINT:
        return False
    import flint

    fu, fv = (flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in p])
              for p in (u, v))
    if fu.is_zero() or fv.is_zero():
        return False
    return fu.gcd(fv).degree() == 0


def square_free_coefficients(coeffs: list[int]) -> list[int]:
    """The square-free part of an integer polynomial (coefficients highest first; the
    same roots, each simple), by flint's square-free factorisation when installed."""
    if HAVE_FLINT and len(coeffs) > 2:
        import flint

        _, factors = flint.fmpz_poly(coeffs[::-1]).factor_squarefree()
        part = flint.fmpz_poly([1])
        for f, _ in factors:
            part *= f
        return [int(c) for c in part.coeffs()][::-1]
    x = sp.Dummy("x")
    return [int(c) for c in sp.Poly(coeffs, x, domain=sp.ZZ).sqf_part().all_coeffs()]


def flint_sign(f, x: Fraction) -> int:
    """Exact sign of the python-flint ``fmpz_poly`` f at a rational x."""
    import flint

    v = f(flint.fmpq(x.numerator, x.denominator))
    return (v > 0) - (v < 0)


def _interval_from_ball(ball, f) -> tuple[Fraction, Fraction]:
    """The real projection of flint's isolating ball of a simple real root of a
    square-free factor: it holds exactly that root, so the signs at its ends differ.

    (The ball is never widened: an absolute floor of 2^-60 and doubling until the signs
    differed looped forever when the ball took in the neighbour −r of a tiny root r.)"""
    def sign(x: Fraction) -> int:  # exact, in flint (the ends carry flint's precision)
        return flint_sign(f, x)

    mid = arb_to_fraction(ball.mid())
    rad = arb_to_fraction(ball.rad())
    lo, hi = mid - rad, mid + rad
    if rad == 0 or sign(lo) * sign(hi) >= 0:
        raise ArithmeticError("flint ball does not isolate the root")  # caught: sympy path
    if lo < 0 < hi:  # sympy's intervals must not contain 0 (never a root here)
        lo, hi = (lo, Fraction(0)) if sign(lo) * sign(Fraction(0)) < 0 else (Fraction(0), hi)
    return lo, hi


def simplest_between(x: Fraction | None, y: Fraction | None) -> Fraction:
    """The dyadic rational of fewest bits in the open interval (x, y) (None: ±∞); 0 when
    the interval contains it.

    Examples
    --------
    >>> simplest_between(Fraction(1, 3), Fraction(2, 5))
    Fraction(3, 8)
    >>> simplest_between(None, Fraction(-5, 2)), simplest_between(Fraction(-1), Fraction(7))
    (Fraction(-3, 1), Fraction(0, 1))
    """
    if (x is None or x < 0) and (y is None or y > 0):
        return Fraction(0)
    if x is None:
        return Fraction(math.ceil(y) - 1)
    if y is None:
        return Fraction(math.floor(x) + 1)
    if not x < y:
        raise ValueError("empty interval")
    k = max(0, (y - x).denominator.bit_length() - (y - x).numerator.bit_length() - 1)
    while True:
        j = math.floor(x * 2**k) + 1
        if Fraction(j, 2**k) < y:
            return Fraction(j, 2**k)
        k += 1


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


def arb_to_fraction(x) -> Fraction:
    """The exact rational value of an arb midpoint or radius (an arf)."""
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return Fraction(man * 2**exp) if exp >= 0 else Fraction(man, 2**-exp)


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


def refine_interval(coeffs: list[int], lo: Fraction, hi: Fraction,
                    bits: int) -> tuple[Fraction, Fraction]:
    """Bisect the isolating interval (lo, hi) of a simple root of the integer polynomial
    (highest degree first) until hi − lo ≤ 2^−bits·max(1, |lo|); exact signs (python-flint
    evaluation when installed).

    >>> lo, hi = refine_interval([1, 0, -2], Fraction(1), Fraction(2), 20)
    >>> float(lo) <= 2 ** 0.5 <= float(hi), float(hi - lo) < 1e-6
    (True, True)
    """
    if lo == hi:
        return lo, hi
    if HAVE_FLINT:
        import flint

        f = flint.fmpz_poly(coeffs[::-1])

        def sign(x: Fraction) -> int:
            return flint_sign(f, x)
    else:
        def sign(x: Fraction) -> int:
            return sign_at(coeffs, x)
    return bisect_sign(sign, lo, hi, Fraction(1, 2**bits) * max(1, abs(lo)))


def bisect_sign(sign, lo: Fraction, hi: Fraction, eps: Fraction) -> tuple[Fraction, Fraction]:
    """Halve (lo, hi), on which ``sign`` (−1, 0, 1; 0 when the point is the root or its
    sign is not certain) changes once, until it is at most ``eps`` wide.

    >>> bisect_sign(lambda x: (x * x > 2) - (x * x < 2), Fraction(1), Fraction(2),
    ...             Fraction(1, 8))
    (Fraction(11, 8), Fraction(3, 2))
    """
    s_lo = sign(lo)
    while hi - lo > eps:
        mid = (lo + hi) / 2
        s = sign(mid)
        if s == 0:
            return mid, mid
        if s == s_lo:
            lo = mid
        else:
            hi = mid
    return lo, hi


def refined_midpoints(coeffs: list[int], intervals: list[tuple[Fraction, Fraction]],
                      bits: int) -> list[Fraction]:
    """A rational within 2^−bits·max(1, |x|) of each real root x of the square-free
    integer polynomial (highest first) isolated by ``intervals``.

    With python-flint: every root at once by ``complex_roots`` at that precision (its
    balls are certified and isolating; the real ball inside each interval is the root);
    otherwise, or if a ball does not fit, exact bisection (:func:`refine_interval`).

    >>> [float(x) for x in refined_midpoints([1, 0, -2], [(Fraction(-2), Fraction(-1)),
    ...                                                   (Fraction(1), Fraction(2))], 60)]
    [-1.4142135623730951, 1.4142135623730951]
    """
    out: list[Fraction | None] = [lo if lo == hi else None for lo, hi in intervals]
    if HAVE_FLINT and any(x is None for x in out) and len(coeffs) > 2:
        import flint

        old = flint.ctx.prec
        # Newton's values near a root cancel the coefficients' own bits: evaluate with
        # them on top of the target (at bits + 32 alone, 19 of 24 roots of a degree-99
        # polynomial with 265-bit coefficients fell back to complex_roots)
        flint.ctx.prec = bits + 32 + max(abs(c).bit_length() for c in coeffs)
        try:
            f = flint.fmpz_poly(coeffs[::-1])
            for i, (lo, hi) in enumerate(intervals):
                if out[i] is None:
                    out[i] = _interval_newton(f, lo, hi, bits)
            flint.ctx.prec = bits + 32
            balls = [] if all(x is not None for x in out) else \
                [b.real for b, _ in f.complex_roots() if b.imag == 0]
        finally:
            flint.ctx.prec = old
        for ball in balls:
            mid, rad = arb_to_fraction(ball.mid()), arb_to_fraction(ball.rad())
            for i, (lo, hi) in enumerate(intervals):
                if out[i] is None and lo <= mid - rad and mid + rad <= hi and \
                        2 * rad <= Fraction(1, 2**bits) * max(1, abs(lo)):
                    out[i] = mid
    return [x if x is not None else sum(refine_interval(coeffs, lo, hi, bits)) / 2
            for x, (lo, hi) in zip(out, intervals, strict=True)]


def _interval_newton(f, lo: Fraction, hi: Fraction, bits: int) -> Fraction | None:
    """Interval Newton in arb on [lo, hi] (isolating a simple root of the fmpz_poly f):
    N(X) = m − f(m)/f'(X) ∩ X until the width is below 2^−bits·max(1, |x|); None when
    f'(X) contains 0 (the caller falls back).  Certified: the root stays in every X.
    Runs at flint's current precision."""
    X = _newton_ball(f, lo, hi, bits)
    return X if X is None or isinstance(X, Fraction) else arb_to_fraction(X.mid())


def newton_enclosure(f, lo: Fraction, hi: Fraction, bits: int
                     ) -> tuple[Fraction, Fraction] | None:
    """A rational interval inside [lo, hi], of relative width at most 2^−bits, holding
    the simple root of the fmpz_poly f that [lo, hi] isolates (interval Newton at the
    coefficients' bits plus ``bits``); None when it does not converge."""
    import flint

    old = flint.ctx.prec
    flint.ctx.prec = bits + 32 + max(abs(int(c)).bit_length() for c in f.coeffs())
    try:
        X = _newton_ball(f, lo, hi, bits)
    finally:
        flint.ctx.prec = old
    if X is None:
        return None
    if isinstance(X, Fraction):
        return X, X
    mid, rad = arb_to_fraction(X.mid()), arb_to_fraction(X.rad())
    return max(lo, mid - rad), min(hi, mid + rad)


def _newton_ball(f, lo: Fraction, hi: Fraction, bits: int):
    """The arb ball of :func:`_interval_newton` (a Fraction when a bisection point is
    the root itself), or None."""
    import flint

    df = f.derivative()

    def sign(x: Fraction) -> int:
        return flint_sign(f, x)

    s_lo = sign(lo)
    for _ in range(64):  # exact bisection until f' has a sign on the interval
        X = flint.arb(flint.fmpq(lo.numerator, lo.denominator)).union(
            flint.arb(flint.fmpq(hi.numerator, hi.denominator)))
        if 0 not in df(X):
            break
        mid = (lo + hi) / 2
        s = sign(mid)
        if s == 0:
            return mid
        lo, hi = (mid, hi) if s == s_lo else (lo, mid)
    else:
        return None
    target = Fraction(1, 2**bits) * max(1, abs(lo), abs(hi))
    for _ in range(4 * bits.bit_length() + 8):
        d = df(X)
        if 0 in d:
            return None
        m = flint.arb(X.mid())
        N = m - f(m) / d
        if not N.overlaps(X):
            return None  # cannot happen for an isolating interval; be safe
        X = N.intersection(X)
        if 2 * arb_to_fraction(X.rad()) <= target:
            return X
    return None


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


def _variations(values) -> int:
    """Sign changes of a sequence, zeros skipped."""
    count, last = 0, 0
    for v in values:
        if v:
            sign = 1 if v > 0 else -1
            if last and sign != last:
                count += 1
            last = sign
    return count


DESCARTES_BUDGET = 8  # nodes per degree before the bisection gives way to complex_roots


def descartes_intervals(f, max_roots: int | None = None
                        ) -> list[tuple[Fraction, Fraction]] | None:
    """Isolating intervals (ascending) of the positive real roots of an irreducible
    python-flint ``fmpz_poly`` of degree ≥ 2 (so no rational root, none at an end),
    by Descartes' rule of signs and bisection (Collins–Akritas): on (0, 1) the number
    of sign changes of (x + 1)ⁿ p(1/(x + 1)) bounds the roots and is exact when 0 or 1.
    Exact integer arithmetic throughout; the cost follows the real roots and the complex
    ones near them, not the degree (the positive roots of a degree-100 crossover
    polynomial: 5–12 ms against 60–130 ms for all its complex roots).  None when the work
    exceeds ``DESCARTES_BUDGET`` nodes per degree (clustered roots) or more than
    ``max_roots`` roots are found: the caller isolates all complex roots instead."""
    import flint

    coeffs = [int(c) for c in f.coeffs()]  # lowest first
    n = len(coeffs) - 1
    lead = abs(coeffs[-1]).bit_length()
    # Fujiwara: every root below 2·max_k |a_{n−k}/a_n|^{1/k}; a power of two above it
    e = 1 + max((-(-(abs(c).bit_length() - lead + 1) // k) for k, c in
                 enumerate(reversed(coeffs[:-1]), start=1) if c), default=0)
    e = max(e, 0)
    p = flint.fmpz_poly([c << (e * i) for i, c in enumerate(coeffs)])  # f(2^e x)
    shift = flint.fmpz_poly([1, 1])
    out: list[tuple[int, int]] = []  # (c, d): the root in (c/2^d, (c + 1)/2^d) of (0, 1)
    stack = [(p, 0, 0)]
    nodes = 0
    while stack:
        q, c, d = stack.pop()
        nodes += 1
        if nodes > DESCARTES_BUDGET * n:
            return None
        qc = [int(x) for x in q.coeffs()]
        v = _variations(int(x) for x in flint.fmpz_poly(qc[::-1])(shift).coeffs())
        if v == 0:
            continue
        if v == 1:
            out.append((c, d))
            if max_roots is not None and len(out) > max_roots:
                return None
            continue
        m = len(qc) - 1
        left = flint.fmpz_poly([x << (m - i) for i, x in enumerate(qc)])  # 2^m q(x/2)
        stack.append((left(shift), 2 * c + 1, d + 1))
        stack.append((left, 2 * c, d + 1))
    scale = Fraction(2**e)
    return sorted((scale * Fraction(c, 2**d), scale * Fraction(c + 1, 2**d)) for c, d in out)


def _apart(intervals: list[tuple[Fraction, Fraction]], coeffs: list[int]
           ) -> list[tuple[Fraction, Fraction]]:
    """Ascending isolating intervals that may share an end (Descartes' dyadics; the end
    is no root) bisected, by exact signs, until each is strictly apart from the next."""
    out = list(intervals)
    for i in range(len(out)):
        lo, hi = out[i]
        s_lo = sign_at(coeffs, lo)
        while (i and lo <= out[i - 1][1]) or (i + 1 < len(out) and hi >= out[i + 1][0]):
            mid = (lo + hi) / 2
            if s_lo * sign_at(coeffs, mid) < 0:
                hi = mid
            else:
                lo = mid
        out[i] = (lo, hi)
    return out


def _real_intervals(f) -> list[tuple[Fraction, Fraction]]:
    """Isolating intervals of every real root of an irreducible fmpz_poly of degree ≥ 2:
    from degree 16 Descartes bisection on both half-lines (within its budget), narrowed
    by interval Newton — when the real roots are at most a quarter of the degree — else
    flint's certified complex roots (which find all n roots: 60–130 ms for a degree-100
    crossover polynomial whose 6 real roots take 10–25 ms; but with 46 real roots of 49
    its tight balls beat 46 Newton refinements)."""
    coeffs = [int(c) for c in f.coeffs()]
    n = len(coeffs) - 1
    if n >= 16:
        import flint

        mirrored = [c if i % 2 == 0 else -c for i, c in enumerate(coeffs)]  # f(−x)
        pos = descartes_intervals(f, n // 4)
        neg = None if pos is None else \
            descartes_intervals(flint.fmpz_poly(mirrored), n // 4 - len(pos))
        if pos is not None and neg is not None:
            ivs = _apart([(-hi, -lo) for lo, hi in reversed(neg)] + pos, coeffs[::-1])
            # narrowed to 64 bits as flint's balls are (the start of later refinements)
            return [newton_enclosure(f, lo, hi, 64) or (lo, hi) for lo, hi in ivs]
    balls = [r for r, _ in f.complex_roots() if r.imag == 0]
    return sorted(_interval_from_ball(b.real, f) for b in balls)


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
        tight = _real_intervals(f)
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
    """Sort and bisect until consecutive intervals are disjoint."""
    roots = sorted(roots, key=lambda r: r.lo)
    changed = True
    while changed:
        changed = False
        for i in range(len(roots) - 1):
            a, b = roots[i], roots[i + 1]
            if a.hi >= b.lo:
                roots[i], roots[i + 1] = _halve(a, coeffs_of), _halve(b, coeffs_of)
                changed = True
        roots.sort(key=lambda r: r.lo)
    return roots


def _halve(r: RealRoot, coeffs_of) -> RealRoot:
    if r.lo == r.hi:
        return r
    coeffs = coeffs_of(r.value)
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
