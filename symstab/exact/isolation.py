"""Isolation and refinement of the real roots of integer polynomials, exactly: signs at
rationals, Descartes bisection over python-flint, flint's certified complex roots as
intervals, interval Newton in arb at the coefficients' precision, and exact bisection.
:mod:`symstab.exact.realroots` builds the roots' values (sympy's ``CRootOf``) on these."""

from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp

from .balls import HAVE_FLINT

__all__ = ["sign_at", "flint_sign", "coprime", "square_free_coefficients", "simplest_between",
           "arb_to_fraction", "refine_interval", "bisect_sign", "refined_midpoints",
           "newton_enclosure", "descartes_intervals", "real_intervals", "DESCARTES_BUDGET",
           "sign_variations"]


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


def arb_to_fraction(x) -> Fraction:
    """The exact rational value of an arb midpoint or radius (an arf)."""
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return Fraction(man * 2**exp) if exp >= 0 else Fraction(man, 2**-exp)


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


def sign_variations(values) -> int:
    """Sign changes of a sequence of real numbers (or of signs), zeros skipped.

    >>> sign_variations([1, 0, -3, 2, 2, 0, -1])
    3
    """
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
        v = sign_variations(int(x) for x in flint.fmpz_poly(qc[::-1])(shift).coeffs())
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


def real_intervals(f) -> list[tuple[Fraction, Fraction]]:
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
