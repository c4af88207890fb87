"""Stability in the plane of two independent delays: f = P0(λ) + P1(λ)e^{−λτ1} +
P2(λ)e^{−λτ2} (Gu, Niculescu and Chen, Automatica 41, 2005).

A root λ = iω needs P0 + P1 z1 + P2 z2 = 0 with |z1| = |z2| = 1: the three lengths
|P0(iω)|, |P1(iω)|, |P2(iω)| must close a triangle.  With a_k = |P_k(iω)|² that is

    H(ω) = 2a0a1 + 2a1a2 + 2a2a0 − a0² − a1² − a2² ≥ 0,

so the crossing set Ω is a finite union of intervals whose ends are roots of the
polynomial H, isolated exactly.  For ω in Ω the triangle fixes the two angles up to its
reflection (two branches, joined at the ends of Ω where the triangle is flat); with
φ_j = −arg z_j the stability crossing curves are

    τ1 = (φ1 + 2πu)/ω,   τ2 = (φ2 + 2πv)/ω,   u, v = 0, 1, …

and they cut the box into cells in which the number of right-half-plane roots is
constant.  The curves are drawn from floats (refined until each step is below half a
pixel); the cells are found on a pixel grid and each cell's count is the *certified*
count of the argument principle at a sample point deep inside it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from ..errors import DegenerateError, InputError
from ..exact.realroots import refine_interval, sign_at, simplest_between
from ..frequency.axis import (
    abs2,
    certified_right,
    integer_poly,
    nonnegative_roots,
    quasi_count,
)
from ..frequency.neutral import require_strongly_stable
from ..input.limits import check_count
from ..input.models import as_fraction
from ..input.parse import as_quasi_polynomial, as_symbol
from ..numeric.raster import (
    Cell,
    blocked_pixels,
    cell_candidates,
    count_cells,
    label_cells,
    pixel_depth,
)
from ..options import checked
from ..results import Rendered

__all__ = ["delay_region", "DelayRegion", "DelayCell", "CrossingCurve"]

#: most ω nodes on the crossing curves (refinement stops there)
MAX_NODES = 400_000


@dataclass(frozen=True)
class CrossingCurve:
    """One copy (u, v) of one branch (±1) of the stability crossing curves: points
    (τ1, τ2) with the frequency ω of the root iω on the axis there; NaN separates the
    pieces inside the box."""

    branch: int
    u: int
    v: int
    omega: np.ndarray = field(repr=False)
    tau1: np.ndarray = field(repr=False)
    tau2: np.ndarray = field(repr=False)


#: a cell of the plane with its certified count (the raster module's :class:`Cell`)
DelayCell = Cell


@dataclass(frozen=True, repr=False)
class DelayRegion(Rendered):
    """Right-half-plane counts in the plane of two delays.

    Attributes
    ----------
    quasi : QuasiPolynomial
    taus : (Symbol, Symbol)
    bounds : ((lo, hi), (lo, hi))
    crossing_set : tuple of (lo, hi)
        Ω: the frequency intervals where a root can be on the axis (float ends; the
        exact ends are roots of ``heron``).
    heron : sympy.Poly
        H(ω), whose sign decides Ω.
    curves : tuple of CrossingCurve
    cells : tuple of DelayCell
        Every cell of at least ``min_pixels`` pixels, with its certified count.
    resolution : int
        Pixels per side of the grid the cells were found on.
    """

    quasi: Any
    taus: tuple[sp.Symbol, sp.Symbol]
    bounds: tuple[tuple[float, float], tuple[float, float]]
    crossing_set: tuple[tuple[float, float], ...]
    heron: Any = field(metadata={"json": False})
    curves: tuple[CrossingCurve, ...] = field(metadata={"json": False})
    cells: tuple[DelayCell, ...]
    resolution: int
    labels: Any = field(default=None, repr=False, compare=False, metadata={"json": False})
    counts: Any = field(default=None, repr=False, compare=False, metadata={"json": False})

    @property
    def stable_area(self) -> float:
        """The share of the box where the equation is asymptotically stable."""
        return sum(c.area for c in self.cells if c.right == 0)

    def right_at(self, tau1: float, tau2: float) -> int | None:
        """The count of the cell holding (τ1, τ2) on the grid (None on a curve)."""
        (a, b), (c, d) = self.bounds
        n = self.resolution
        i = min(n - 1, max(0, int((tau1 - a) / (b - a) * n)))
        j = min(n - 1, max(0, int((tau2 - c) / (d - c) * n)))
        value = self.counts[i, j]
        return None if value < 0 else int(value)

    def plot(self, ax=None, **kwargs):
        """Curves, stable cells shaded, each cell labelled with its count."""
        from ..render import plots

        return plots.delay_region(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return (f"DelayRegion({self.quasi}, {len(self.cells)} cells, "
                f"stable area {self.stable_area:.3g})")


def _split(q, taus: tuple[sp.Symbol, sp.Symbol]):
    """P0, P1, P2 (Fractions, highest first) and the multipliers r_j with delay_j =
    r_j·τ_j."""
    if len(q.terms) != 3:
        raise InputError(f"delay_region needs f = P0 + P1 e^(-λ {taus[0]}) + P2 e^(-λ "
                         f"{taus[1]}); this equation has the delays "
                         f"{', '.join(map(str, q.delays)) or 'none'}", value=q)
    out, ratios = [q.terms[0][1]], []
    for t in taus:
        match = [(d, cs) for d, cs in q.terms[1:] if t in sp.sympify(d).free_symbols]
        r = sp.simplify(match[0][0] / t) if len(match) == 1 else None
        if r is None or not (r.is_Rational and r > 0):
            raise InputError(f"{t} must appear in exactly one delay, as a positive multiple "
                             f"(delays: {', '.join(map(str, q.delays))})", value=q)
        out.append(match[0][1])
        ratios.append(Fraction(int(r.p), int(r.q)))
    P = []
    for cs in out:
        names = sorted(x.name for c in cs for x in sp.sympify(c).free_symbols)
        if names:
            raise InputError(f"the coefficients must be numbers: give a value to "
                             f"{', '.join(names)} with at=", value=q)
        P.append([as_fraction(c) for c in cs])
    return P, ratios


def _bounds(bounds) -> tuple[tuple[float, float], tuple[float, float]]:
    try:
        (a, b), (c, d) = bounds
        out = ((float(a), float(b)), (float(c), float(d)))
    except (TypeError, ValueError, OverflowError) as e:
        raise InputError("bounds are ((tau1_lo, tau1_hi), (tau2_lo, tau2_hi)) of finite numbers",
                         value=bounds) from e
    for lo, hi in out:
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo < hi):
            raise InputError("each delay's bounds must be finite with 0 <= lo < hi",
                             value=bounds)
    return out


@checked
def delay_region(f: object, taus: Sequence[str | sp.Symbol] = ("tau1", "tau2"),
                 bounds: object = ((0, 10), (0, 10)), var: str | sp.Symbol | None = None,
                 *, at: Mapping | None = None, resolution: int = 300,
                 min_pixels: int = 6) -> DelayRegion:
    """The cells of equal right-half-plane count in the plane of two independent delays,
    f = P0(λ) + P1(λ)e^{−λτ1} + P2(λ)e^{−λτ2}, and the crossing curves between them.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
        Retarded, with the two delays as symbols (each may carry a positive rational
        factor: ``exp(-2 s tau1)``).
    taus : (str, str)
        The two delay symbols, in the order of the axes.
    bounds : ((lo, hi), (lo, hi))
        The box of delays.
    var : str or Symbol, optional
    at : mapping, optional
        Values for other parameters.
    resolution : int
        Pixels per side of the grid the cells are found on.
    min_pixels : int
        Cells smaller than this many pixels are not sampled (they are listed nowhere
        and left unshaded; raise ``resolution`` to see them).

    Returns
    -------
    DelayRegion

    Examples
    --------
    >>> r = delay_region("s + 2 + exp(-s tau1) + 0.5 exp(-s tau2)", bounds=((0, 5), (0, 5)))
    >>> r.crossing_set, [c.right for c in r.cells]  # |1| + |0.5| < |iω + 2|: never crosses
    ((), [0])
    >>> r = delay_region("s^2 + s + 2 + exp(-s tau1) + exp(-s tau2)", var="s",
    ...                  bounds=((0, 6), (0, 6)), resolution=120)
    >>> sorted({c.right for c in r.cells}), r.right_at(0.1, 0.1), r.right_at(5.5, 5.5)
    ([0, 2, 4], 0, 4)
    """
    resolution = check_count(resolution, "resolution", 2000)
    if resolution < 20:
        raise InputError("resolution must be at least 20", value=resolution)
    min_pixels = check_count(min_pixels, "min_pixels", resolution * resolution)
    if isinstance(taus, str | bytes) or not isinstance(taus, Sequence) or len(taus) != 2:
        raise InputError("taus is a pair of delay symbols, e.g. ('tau1', 'tau2')", value=taus)
    t1, t2 = (as_symbol(t) for t in taus)
    if t1 == t2:
        raise InputError("the two delays must be different symbols", value=taus)
    box = _bounds(bounds)
    q = as_quasi_polynomial(f, var, at=at, neutral=True)
    require_strongly_stable(q, independent=True)  # neutral: Σ|b_j| < 1, for every pair
    P, ratios = _split(q, (t1, t2))
    if sum(p[-1] for p in P) == 0:
        raise DegenerateError("f(0) = 0 for all delays: lambda = 0 is a root on the axis",
                              value=q)
    heron, omega_set = _crossing_set(P)
    curves = _curves(P, ratios, omega_set, box, resolution)
    blocked = blocked_pixels(((cu.tau1, cu.tau2) for cu in curves), box, resolution)
    labels, count = label_cells(~blocked)
    candidates = cell_candidates(labels, count, pixel_depth(~blocked), box, min_pixels)
    n = len(P[0]) - 1

    def right(x: Fraction, y: Fraction) -> int:
        cert, _ = quasi_count(P[0], [(P[1], ratios[0] * x), (P[2], ratios[1] * y)], None)
        return certified_right(cert, n, q)

    cells, counts = count_cells(candidates, right, labels)
    return DelayRegion(q, (t1, t2), box, omega_set, heron, tuple(curves), tuple(cells),
                       resolution, labels, counts)


def _crossing_set(P) -> tuple[sp.Poly, tuple[tuple[float, float], ...]]:
    """H(ω) and the intervals of ω > 0 where H ≥ 0 (ends refined to floats)."""
    a0, a1, a2 = (abs2(p) for p in P)
    H = 2 * (a0 * a1 + a1 * a2 + a2 * a0) - a0**2 - a1**2 - a2**2
    if H.is_zero:
        raise InputError("|P0|, |P1|, |P2| close a flat triangle at every frequency: roots "
                         "on the axis for a continuum of delays", value=P)
    Hz = integer_poly(H) if H.degree() > 0 else H
    if H.degree() <= 0:
        return Hz, ((0.0, math.inf),) if H.LC() > 0 else ()
    coeffs = [int(c) for c in Hz.sqf_part().all_coeffs()]
    roots = [r for r in nonnegative_roots(Hz) if not r.is_zero]
    ends = []
    for r in roots:
        lo, hi = refine_interval(coeffs, r.lo, r.hi, 60) if r.lo != r.hi else (r.lo, r.hi)
        ends.append((r, float((lo + hi) / 2)))
    cuts = [Fraction(0)] + [r.hi for r, _ in ends]
    out = []
    full = [int(c) for c in Hz.all_coeffs()]
    edges = [0.0] + [e for _, e in ends] + [math.inf]
    for k in range(len(edges) - 1):
        lo_q = cuts[k]
        hi_q = ends[k][0].lo if k < len(ends) else None
        sample = simplest_between(lo_q, hi_q)
        if sample == lo_q:
            sample = lo_q + 1 if hi_q is None else (lo_q + hi_q) / 2
        if sign_at(full, sample) > 0:
            out.append((edges[k], edges[k + 1]))
    if out and out[-1][1] == math.inf:  # pragma: no cover - H → −a0² at infinity
        raise InputError("the crossing set is unbounded (not a retarded equation?)", value=P)
    return Hz, tuple(out)


def _angles(P, omega: np.ndarray):
    """φ1, φ2 ∈ [0, 2π) on both branches at the frequencies ω (floats)."""
    s = 1j * omega
    vals = [np.polyval([float(c) for c in p], s) for p in P]
    a1, a2 = vals[1] / vals[0], vals[2] / vals[0]
    m1, m2 = np.abs(a1), np.abs(a2)
    with np.errstate(divide="ignore", invalid="ignore"):
        cos1 = np.clip((1 + m1**2 - m2**2) / (2 * m1), -1.0, 1.0)
    theta = np.arccos(cos1)
    out = {}
    for branch in (1, -1):
        A = m1 * np.exp(1j * (np.pi + branch * theta))  # a1 z1
        B = -1 - A                                      # a2 z2
        phi1 = np.mod(np.angle(a1) - np.angle(A), 2 * np.pi)
        phi2 = np.mod(np.angle(a2) - np.angle(B), 2 * np.pi)
        out[branch] = (phi1, phi2)
    return out


def _nodes(P, ratios, lo: float, hi: float, box, resolution: int) -> np.ndarray:
    """ω nodes on [lo, hi] (ends included), refined until every copy's step in the box
    is below half a pixel: with the delay δ = (φ + 2πu)/ω ≤ δ_max in the box,
    |Δδ| ≤ (|Δφ| + δ_max |Δω|)/ω_min on a segment."""
    limits = [float(r) * hi_ for r, (_, hi_) in zip(ratios, box, strict=True)]
    pixels = [float(r) * (hi_ - lo_) / resolution
              for r, (lo_, hi_) in zip(ratios, box, strict=True)]
    start = lo if lo > 0 else hi * 1e-9
    t = np.linspace(0.0, 1.0, 257)
    w = start + (hi - start) * (1 - np.cos(np.pi * t)) / 2
    for _ in range(40):
        ang = _angles(P, w)
        wmin, wmax = np.minimum(w[:-1], w[1:]), np.maximum(w[:-1], w[1:])
        dw = np.diff(w)
        step = np.zeros(len(dw))
        far = np.ones(len(dw), dtype=bool)
        for phis in ang.values():
            for phi, top, pixel in zip(phis, limits, pixels, strict=True):
                dphi = np.abs(np.angle(np.exp(1j * np.diff(phi))))
                step = np.maximum(step, (dphi + top * dw) / wmin / pixel)
            # the u = 0 copy already beyond the box at both ends: no copy is in it
            lowest = [np.minimum(phi[:-1], phi[1:]) / wmax for phi in phis]
            far &= (lowest[0] > limits[0]) | (lowest[1] > limits[1])
        bad = (step > 0.5) & ~far
        if not bad.any() or len(w) > MAX_NODES:
            break
        w = np.sort(np.concatenate([w, (w[:-1][bad] + w[1:][bad]) / 2]))
    return w


def _curves(P, ratios, omega_set, box, resolution) -> list[CrossingCurve]:
    (a, b), (c, d) = box
    out = []
    for lo, hi in omega_set:
        w = _nodes(P, ratios, lo, hi, box, resolution)
        for branch, (phi1, phi2) in _angles(P, w).items():
            umax = int(math.ceil(b * ratios[0] * w.max() / (2 * math.pi))) + 1
            vmax = int(math.ceil(d * ratios[1] * w.max() / (2 * math.pi))) + 1
            for u in range(umax + 1):
                x = (phi1 + 2 * np.pi * u) / w / float(ratios[0])
                if not ((x >= a) & (x <= b)).any():
                    continue
                for v in range(vmax + 1):
                    y = (phi2 + 2 * np.pi * v) / w / float(ratios[1])
                    inside = (x >= a) & (x <= b) & (y >= c) & (y <= d)
                    if not inside.any():
                        continue
                    keep = inside.copy()
                    keep[1:] |= inside[:-1]
                    keep[:-1] |= inside[1:]
                    jump = np.zeros(len(w), dtype=bool)
                    jump[1:] = (np.abs(np.diff(phi1)) > np.pi) | (np.abs(np.diff(phi2)) > np.pi)
                    xs, ys, ws = np.where(keep & ~jump, x, np.nan), \
                        np.where(keep & ~jump, y, np.nan), np.where(keep & ~jump, w, np.nan)
                    out.append(CrossingCurve(branch, u, v, ws, xs, ys))
    return out
