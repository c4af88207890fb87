"""Certified global minima over a frequency band of

    F(ω) = |A(iω) + B(iω)e^{−iωτ}|² / |C(iω) + D(iω)e^{−iωτ}|²

(A, B, C, D real polynomials) — the modulus margin ``min |1 + L|`` and the disk margins
of a delayed loop, where F is transcendental and no root isolation applies.

Branch and bound on ball enclosures (:mod:`.intervals`: arb or mpmath intervals): on a
frequency interval each polynomial is enclosed by its Taylor expansion at the midpoint
(tight, :meth:`~.intervals.Backend.taylor_range`), cos ωτ and sin ωτ by ball
arithmetic, so ``lower(I) ≤ F(ω)`` for every ω in I; an upper bound is F enclosed at one
point.  Intervals whose lower bound exceeds the best upper bound are discarded, the
others halved, until the smallest lower bound left is within a relative ``tol`` of the
best value: the minimum is then enclosed, ``lower ≤ min F ≤ upper``, and the point where
``upper`` was found is the minimiser to the resolution reached.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..errors import InputError, PrecisionError
from ..input.limits import MAX_PHASE_GRID
from .argument import axis_parts
from .intervals import backend

__all__ = ["MinimumEnclosure", "delayed_ratio_minimum"]


@dataclass(frozen=True)
class MinimumEnclosure:
    """``lower ≤ min F ≤ upper`` over the band, attained (to ``resolution``) at
    ``omega``; ``boxes``: the intervals enclosed."""

    lower: float
    upper: float
    omega: float
    boxes: int
    resolution: float


def _samples(pairs, tau: float, w: np.ndarray) -> np.ndarray:
    """F at float frequencies (to find good upper bounds fast; never a bound itself)."""
    z = 1j * w
    e = np.exp(-1j * w * tau)
    (A, B), (C, D) = pairs
    with np.errstate(all="ignore"):
        num = np.abs(np.polyval(A, z) + np.polyval(B, z) * e) ** 2
        den = np.abs(np.polyval(C, z) + np.polyval(D, z) * e) ** 2
        return num / den


def delayed_ratio_minimum(num: tuple[Sequence[Fraction], Sequence[Fraction]],
                          den: tuple[Sequence[Fraction], Sequence[Fraction]],
                          tau: Fraction, top: Fraction, *, tol: float = 1e-10,
                          bits: int = 128, budget: int = 200_000,
                          use_flint: bool | None = None) -> MinimumEnclosure:
    """The certified minimum of F over ω ∈ [0, ``top``] (coefficient lists highest degree
    first: ``num = (A, B)``, ``den = (C, D)``).

    >>> from fractions import Fraction as F
    >>> m = delayed_ratio_minimum(([F(1), F(1)], [F(1)]), ([F(1), F(1)], [F(0)]), F(1),
    ...                           F(1000))       # |1 + e^{-iω}/(iω + 1)|², τ = 1
    >>> m.lower <= m.upper <= m.lower * (1 + 1e-9), round(m.upper ** 0.5, 9)
    (True, 0.544443658)
    """
    pairs = tuple(tuple([float(c) for c in p] for p in pair) for pair in (num, den))
    t = float(tau)
    step = Fraction(top) / 64
    if tau > 0:  # a quarter of the delay's period at most (exact: no rounding to zero)
        step = min(step, Fraction(np.pi / 2) / Fraction(tau))
    count = math.ceil(Fraction(top) / step)
    if count > MAX_PHASE_GRID:
        raise InputError(f"the band [0, {float(top):.3g}] holds {count:.3g} quarter turns of "
                         f"the delay, beyond the documented {MAX_PHASE_GRID} (a smaller "
                         "delay or gain)", value=tau)
    edges = [min(step * k, Fraction(top)) for k in range(count + 1)]
    with backend(bits, use_flint) as be:
        parts = [axis_parts(list(p)) for pair in (num, den) for p in pair]
        polys = [[be.poly(part) for part in pq] for pq in parts]
        slopes = [[be.poly([k * c for k, c in enumerate(part)][1:] or [Fraction(0)])
                   for part in pq] for pq in parts]
        tau_b = be.num(Fraction(tau))

        def squares(lo: Fraction, hi: Fraction, derivative: bool):
            """Balls of N = |A + Be|², D = |C + De|² over [lo, hi] (and N′, D′)."""
            c, r = (lo + hi) / 2, (hi - lo) / 2
            theta = be.hull(lo, hi) * tau_b if r else be.num(c) * tau_b
            cs, sn = be.cos(theta), be.sin(theta)
            (au, av), (bu, bv), (cu, cv), (du, dv) = (
                [be.taylor_range(p, c, r) for p in pq] for pq in polys)
            out = []
            for xu, xv, yu, yv in ((au, av, bu, bv), (cu, cv, du, dv)):
                re = xu + yu * cs + yv * sn
                im = xv + yv * cs - yu * sn
                out.append((re, im))
            values = [re * re + im * im for re, im in out]
            if not derivative:
                return values, None
            (au_, av_), (bu_, bv_), (cu_, cv_), (du_, dv_) = (
                [be.taylor_range(p, c, r) for p in pq] for pq in slopes)
            slopes_ = []
            for (re, im), (yu, yv), (xu_, xv_, yu_, yv_) in zip(
                    out, ((bu, bv), (du, dv)),
                    ((au_, av_, bu_, bv_), (cu_, cv_, du_, dv_)), strict=True):
                re_ = xu_ + yu_ * cs - tau_b * yu * sn + yv_ * sn + tau_b * yv * cs
                im_ = xv_ + yv_ * cs - tau_b * yv * sn - yu_ * sn - tau_b * yu * cs
                slopes_.append(2 * (re * re_ + im * im_))
            return values, slopes_

        def lower(lo: Fraction, hi: Fraction) -> float:
            """A lower bound of F on [lo, hi]: the enclosure's, or the mean-value form
            F(c) − r·max|F′| (quadratically tight near the minimum) when better."""
            (n, d), (n_, d_) = squares(lo, hi, True)
            (n_lo, _), (d_lo, d_hi) = be.bounds(n), be.bounds(d)
            naive = float("inf") if d_hi <= 0 else max(n_lo, 0.0) / d_hi
            if d_lo <= 0:
                return naive
            slope = be.bounds((n_ * d - n * d_) / (d * d))
            (nc, dc), _ = squares((lo + hi) / 2, (lo + hi) / 2, False)
            (nc_lo, _), (_, dc_hi) = be.bounds(nc), be.bounds(dc)
            centre = max(nc_lo, 0.0) / dc_hi
            mean_value = centre - float(hi - lo) / 2 * max(abs(slope[0]), abs(slope[1]))
            return max(naive, mean_value)

        def upper(w: Fraction) -> float:
            (n, d), _ = squares(w, w, False)
            (_, n_hi), (d_lo, _) = be.bounds(n), be.bounds(d)
            return n_hi / d_lo if d_lo > 0 else float("inf")

        # good upper bounds first: the float minimum of a fine sampling, each the start
        grid = np.linspace(0.0, float(top), 16 * count + 1)
        vals = _samples(pairs, t, grid)
        best, at = float("inf"), Fraction(0)
        finite = np.where(np.isfinite(vals))[0]
        for k in finite[np.argsort(vals[finite])][:4]:
            w = Fraction(float(grid[k]))
            v = upper(w)
            if v < best:
                best, at = v, w
        heap = [(lower(a, b), a, b) for a, b in zip(edges, edges[1:], strict=False) if b > a]
        heapq.heapify(heap)
        boxes, floor, width = len(heap), best, float(step)
        while heap:
            lb, a, b = heapq.heappop(heap)
            if lb >= best * (1 - tol):
                floor = min(lb, best)
                break
            mid = (a + b) / 2
            v = upper(mid)
            if v < best:
                best, at, width = v, mid, float(b - a)
            for x, y in ((a, mid), (mid, b)):
                child = lower(x, y)
                boxes += 1
                if child < best * (1 - tol):
                    heapq.heappush(heap, (child, x, y))
            if boxes > budget:
                raise PrecisionError(f"the minimum over the band was not enclosed within "
                                     f"{budget} intervals (best {best:.6g}, lower bound "
                                     f"{lb:.6g})")
        else:
            floor = best
        polished = _polished(pairs, t, float(at), width)
        v = upper(Fraction(polished))  # the minimiser to float resolution: a lower value
        if v < best:
            best, at = v, Fraction(polished)
    return MinimumEnclosure(min(floor, best), best, float(at), boxes, width)


def _polished(pairs, tau: float, at: float, width: float) -> float:
    """The minimiser to about the square root of the float resolution: golden-section
    search on float values of F around the certified point (which F is enclosed at)."""
    a, b = max(at - width, 0.0), at + width
    g = (5 ** 0.5 - 1) / 2
    for _ in range(80):
        x1, x2 = b - g * (b - a), a + g * (b - a)
        f1, f2 = _samples(pairs, tau, np.array([x1, x2]))
        if not (np.isfinite(f1) and np.isfinite(f2)):
            return at
        if f1 <= f2:
            b = x2
        else:
            a = x1
        if b - a <= 1e-15 * max(1.0, abs(a)):
            break
    return (a + b) / 2
