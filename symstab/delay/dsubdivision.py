"""D-subdivision of a coefficient plane: f(λ; p, q) = A(λ) + p·B1(λ) + q·B2(λ) with fixed
delays (Neimark's D-partition; Stépán's charts; Hayes' theorem for λ + a + b e^{−λ}).

A root reaches the imaginary axis only on

* the line A(0) + p·B1(0) + q·B2(0) = 0 (a real root through λ = 0), and
* the crossing curve ω ↦ (p(ω), q(ω)), ω > 0, solving p·B1(iω) + q·B2(iω) = −A(iω) —
  two real equations, by Cramer's rule with the determinant
  D(ω) = Im conj B1(iω)·B2(iω) (a real exponential polynomial);
* at a root ω_k of D where the system is still consistent, the whole line
  Re ū·(A + p·B1 + q·B2)(iω_k) = 0 (ū the common direction of B1, B2 there) — the
  straight lines of Stépán's charts for λ² + a + b e^{−λτ} at ω_k = kπ/τ.  A root of D
  is broken out of the curve and, unless certified inconsistent (|Im ū·A| > 0 on its
  bracket), drawn as its line: a line too many only splits a cell, never changes a count.

The curve is drawn from floats refined below half a pixel; the box's cells are the
components of the pixels it leaves free, and every cell's count is the certified count
of the argument principle at a rational sample point (:mod:`symstab.numeric.raster`);
the counts run on an ``executor`` (a process pool, a dask cluster) when given.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from ..errors import DegenerateError, InputError
from ..exact.realroots import real_roots, refine_interval
from ..frequency.neutral import require_strongly_stable
from ..input.limits import MAX_INTERVALS, check_count, check_magnitude
from ..input.models import QuasiPolynomial
from ..numeric.argument import QuasiAxisPath, delay_value, exact_sympy
from ..numeric.intervals import backend
from ..numeric.raster import (
    Box,
    Cell,
    blocked_pixels,
    cell_candidates,
    count_cells,
    label_cells,
    line_points,
    pixel_depth,
)
from ..numeric.trig import RootBracket, brackets, off_grid, point_sign, product, refine
from ..results import Rendered
from .parameters import (
    affine_parts,
    bound_frequency,
    check_reach,
    count_at,
    gain_parts,
    terms_expr,
    value_at_zero,
    window_end,
)

__all__ = ["coefficient_region", "gain_delay_region", "DSubdivision", "CrossingLine"]

#: most ω nodes on the crossing curve (refinement stops there)
MAX_NODES = 400_000


@dataclass(frozen=True)
class CrossingLine:
    """A straight line α·p + β·q + γ = 0 of parameter values with a root ±iω on the axis
    for every point of it (ω = 0: a real root through λ = 0, exact coefficients)."""

    omega: float
    alpha: float
    beta: float
    gamma: float


@dataclass(frozen=True, repr=False)
class DSubdivision(Rendered):
    """Right-half-plane counts in the plane of two gains of a delay equation.

    Attributes
    ----------
    quasi : QuasiPolynomial
    params : (Symbol, Symbol)
    bounds : ((lo, hi), (lo, hi))
    lines : tuple of CrossingLine
        The ω = 0 line and the lines at the roots of D(ω).
    cells : tuple of Cell
        Every cell of at least ``min_pixels`` pixels with its certified count.
    resolution : int
        Pixels per side of the grid the cells were found on.
    split : tuple of expressions
        ``kind == "gains"``: (A, B1, B2) of f = A + p·B1 + q·B2; ``kind ==
        "gain-delay"``: (A0, A1, B0, B1, rτ) of f = A0 + A1 e^{−rλτ} + K (B0 + B1 e^{−rλτ}).
    kind : {"gains", "gain-delay"}
    """

    quasi: Any
    params: tuple[sp.Symbol, sp.Symbol]
    bounds: tuple[tuple[float, float], tuple[float, float]]
    lines: tuple[CrossingLine, ...]
    cells: tuple[Cell, ...]
    resolution: int
    split: tuple[sp.Expr, ...]
    kind: str = "gains"
    curve: Any = field(default=None, repr=False, compare=False, metadata={"json": False})
    counts: Any = field(default=None, repr=False, compare=False, metadata={"json": False})

    @property
    def stable_area(self) -> float:
        """The share of the box where the equation is asymptotically stable."""
        return sum(c.area for c in self.cells if c.right == 0)

    def right_at(self, p: float, q: float) -> int | None:
        """The count of the cell holding (p, q) on the grid (None on a curve)."""
        (a, b), (c, d) = self.bounds
        n = self.resolution
        i = min(n - 1, max(0, int((p - a) / (b - a) * n)))
        j = min(n - 1, max(0, int((q - c) / (d - c) * n)))
        value = self.counts[i, j]
        return None if value < 0 else int(value)

    def plot(self, ax=None, **kwargs):
        """The crossing curve and lines, stable cells shaded, each cell's count."""
        from ..render import plots

        return plots.coefficient_region(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return (f"DSubdivision({self.quasi}, {self.params}, {len(self.cells)} cells, "
                f"stable area {self.stable_area:.3g})")


def _grid_options(resolution, min_pixels, executor) -> tuple[int, int]:
    """The pixel grid's options, checked: resolution ≥ 20, min_pixels within the grid,
    an executor with ``map``."""
    resolution = check_count(resolution, "resolution", 2000)
    if resolution < 20:
        raise InputError("resolution must be at least 20", value=resolution)
    min_pixels = check_count(min_pixels, "min_pixels", resolution * resolution)
    if executor is not None and not callable(getattr(executor, "map", None)):
        raise InputError("executor must be a concurrent.futures.Executor (with .map), such "
                         "as ProcessPoolExecutor or a dask client's get_executor()",
                         value=executor)
    return resolution, min_pixels


def _box(bounds) -> Box:
    try:
        (a, b), (c, d) = bounds
    except (TypeError, ValueError) as e:
        raise InputError("bounds are ((p_lo, p_hi), (q_lo, q_hi)) of finite numbers",
                         value=bounds) from e
    out = tuple((float(window_end(lo)), float(window_end(hi))) for lo, hi in ((a, b), (c, d)))
    for lo, hi in out:
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise InputError("each parameter's bounds must be finite with lo < hi",
                             value=bounds)
    return out


def coefficient_region(q: QuasiPolynomial, params: tuple[sp.Symbol, sp.Symbol], bounds,
                       *, resolution: int = 300, min_pixels: int = 6,
                       executor=None) -> DSubdivision:
    """The D-subdivision of the module notes on the box ``bounds``.

    >>> from symstab.input.parse import as_quasi_polynomial
    >>> q = as_quasi_polynomial("s + a + b exp(-s)", "s")
    >>> r = coefficient_region(q, sp.symbols("a b"), ((-3, 3), (-3, 3)), resolution=120)
    >>> r.right_at(1, 0.5), r.right_at(1, 2.5), r.right_at(-2, 0)  # Hayes: b < 2.26 at a = 1
    (0, 2, 1)
    """
    resolution, min_pixels = _grid_options(resolution, min_pixels, executor)
    box = _box(bounds)
    A, (B1, B2), n = gain_parts(q, params, irrational_delays=True, constants=True)
    lines = _zero_line(A, B1, B2)
    M = Fraction(max(abs(x) for pair in box for x in pair)).limit_denominator(10**6) + 1
    W = bound_frequency(A, B1 + B2, M, n)
    det = product(B2, B1)[1]  # Im B2·conj B1 = Im conj B1·B2
    if det.is_zero:
        raise InputError(f"{params[0]} and {params[1]} enter as one combination (B1/B2 real "
                         "on the axis): the plane has no D-subdivision; use one parameter",
                         value=q)
    paths = [QuasiAxisPath(T) for T in (A, B1, B2)]
    if det.irrational:  # no end on a rational of small denominator
        W = off_grid(W)
    singular = _singular(det, A, B1, B2, W)
    lines += [_line(paths, w) for w, consistent in singular if consistent]
    cuts = [0.0] + [w for w, _ in singular] + [float(W)]
    curve = _curve(paths, cuts, box, resolution)
    polylines = [(curve[1], curve[2])] + [line_points(ln.alpha, ln.beta, ln.gamma, box,
                                                       resolution) for ln in lines]
    blocked = blocked_pixels(polylines, box, resolution)
    labels, count = label_cells(~blocked)
    candidates = cell_candidates(labels, count, pixel_depth(~blocked), box, min_pixels)
    counter = functools.partial(_count_cell, A, B1, B2)
    cells, counts = count_cells(candidates, counter, labels, executor)
    split = tuple(terms_expr(t, q.var) for t in (A, B1, B2))
    return DSubdivision(q, tuple(params), box, tuple(lines), tuple(cells), resolution,
                        split, "gains", curve, counts)


def _count_cell(A, B1, B2, x: Fraction, y: Fraction) -> int:
    return count_at(A, [B1, B2], [x, y])


def _zero_line(A, B1, B2) -> list[CrossingLine]:
    a0, b1, b2 = (sum(c[-1] for c, _ in T) for T in (A, B1, B2))
    if b1 == 0 and b2 == 0:
        if a0 == 0:
            raise DegenerateError("f(0) = 0 for all parameter values: lambda = 0 is a root "
                                  "on the axis", value=0)
        return []
    return [CrossingLine(0.0, float(b1), float(b2), float(a0))]


def _singular(det, A, B1, B2, W: Fraction) -> list[tuple[float, bool]]:
    """The roots ω ∈ (0, W] of D, each with whether the system may be consistent there
    (not certified inconsistent: then it is drawn as a line)."""
    G, quotient = det.algebraic_part()
    check_reach(W, det, "the box", "singular frequencies")
    pieces = [(r.lo, r.hi) for r in brackets(quotient, Fraction(0), W)]
    pieces = [(x, y) if y - x < Fraction(1, 2**40) else _narrow(quotient, x, y)
              for x, y in pieces]
    if len(G) > 1:
        coeffs = [int(c * math.lcm(*(x.denominator for x in G))) for c in reversed(G)]
        poly = sp.Poly(coeffs, sp.Symbol("omega"))
        for r in real_roots(poly):
            if r.hi > 0 and not r.is_zero and r.lo <= W:
                pieces.append(refine_interval(coeffs, r.lo, r.hi, 48) if r.lo != r.hi
                              else (r.lo, r.hi))
    tests = [product(A, B)[1] for B in (B1, B2)]  # Im A·conj B_k: 0 where consistent
    out = []
    for x, y in sorted(pieces):
        with backend(96) as Bk:
            inconsistent = any(Bk.sign(e.range(Bk, x, y)) for e in tests)
        out.append((float((x + y) / 2), not inconsistent))
    return out


def _narrow(g, x: Fraction, y: Fraction) -> tuple[Fraction, Fraction]:
    r = refine(g, RootBracket(x, y, point_sign(g, x, 96, 4096)), Fraction(1, 2**40))
    return r.lo, r.hi


def _line(paths, w: float) -> CrossingLine:
    """The line Re ū·(A + p·B1 + q·B2)(iω) = 0 at a root ω of D (ū the larger of B1, B2)."""
    a, b1, b2 = (complex(pth.floats(np.array([w]))[0]) for pth in paths)
    u = b1 if abs(b1) >= abs(b2) else b2
    u = u.conjugate() / abs(u)
    return CrossingLine(w, (u * b1).real, (u * b2).real, (u * a).real)


def _curve(paths, cuts: list[float], box: Box, n: int):
    """(ω, p, q) arrays of the crossing curve on each piece between consecutive cuts
    (NaN between pieces), nodes refined until each step inside the box is below half a
    pixel."""
    (a, b), (c, d) = box
    px, py = (b - a) / n, (d - c) / n
    out_w, out_x, out_y = [], [], []
    for lo, hi in zip(cuts, cuts[1:], strict=False):
        if not hi > lo:
            continue
        eps = (hi - lo) * 1e-9
        t = np.linspace(0.0, 1.0, 257)
        w = (lo + eps) + (hi - lo - 2 * eps) * (1 - np.cos(np.pi * t)) / 2
        for _ in range(40):
            x, y = _points(paths, w)
            inside = (x >= a) & (x <= b) & (y >= c) & (y <= d)
            near = inside[:-1] | inside[1:] | _crosses(x, y, box)
            step = np.maximum(np.abs(np.diff(x)) / px, np.abs(np.diff(y)) / py)
            bad = near & ~(step <= 0.5)
            if not bad.any() or len(w) > MAX_NODES:
                break
            w = np.sort(np.concatenate([w, (w[:-1][bad] + w[1:][bad]) / 2]))
        x, y = _points(paths, w)
        out_w += [w, [np.nan]]
        out_x += [x, [np.nan]]
        out_y += [y, [np.nan]]
    if not out_w:
        return np.array([]), np.array([]), np.array([])
    return np.concatenate(out_w), np.concatenate(out_x), np.concatenate(out_y)


def _crosses(x: np.ndarray, y: np.ndarray, box: Box) -> np.ndarray:
    """Segments whose ends are on different sides of the box (they may pass through)."""
    (a, b), (c, d) = box

    def side(v, lo, hi):
        return np.where(v < lo, -1, np.where(v > hi, 1, 0))
    sx, sy = side(x, a, b), side(y, c, d)
    same_out = ((sx[:-1] == sx[1:]) & (sx[:-1] != 0)) | ((sy[:-1] == sy[1:]) & (sy[:-1] != 0))
    return ~same_out


def _points(paths, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(p, q) with p·B1 + q·B2 = −A at iω (Cramer's rule)."""
    a, b1, b2 = (pth.floats(w) for pth in paths)
    det = b1.real * b2.imag - b1.imag * b2.real
    with np.errstate(divide="ignore", invalid="ignore"):
        p = (-a.real * b2.imag + a.imag * b2.real) / det
        q = (-b1.real * a.imag + b1.imag * a.real) / det
    return p, q



# -- the plane of a gain and the delay ----------------------------------------------------
def _gain_delay_parts(q: QuasiPolynomial, K: sp.Symbol, tau: sp.Symbol):
    """(A0, A1, B0, B1, r): f = A0 + A1 e^{−rλτ} + K (B0 + B1 e^{−rλτ}), each part a list
    of terms (coefficients, fixed delay h) — a second, independent delay h ≥ 0 may sit
    in any of them (e^{−λh}, e^{−λ(rτ + h)}); coefficients and h Fractions or exact
    constants (π, √2), r a Fraction or an exact constant (√2·τ)."""
    r = None
    rows: dict[int, list] = {0: [], 1: []}
    for d, cs in q.terms:
        d = sp.sympify(d)
        ratio = sp.simplify(sp.diff(d, tau))
        h = sp.simplify(d - ratio * tau)
        fixed = not h.free_symbols and not ratio.free_symbols and bool(h >= 0)
        if not fixed or (ratio != 0 and not ratio.is_positive) or \
                (ratio != 0 and r is not None and sp.simplify(ratio - r) != 0):
            raise InputError(f"the (gain, delay) plane takes one delay {tau} (a positive "
                             f"multiple of it, plus fixed delays); this equation has the "
                             f"delays {', '.join(map(str, q.delays))}", value=q)
        if ratio != 0:
            r = ratio
        rows[0 if ratio == 0 else 1].append((h, cs))
    if r is None:
        raise InputError(f"{tau} is not a delay of {q}", value=q)
    parts = []
    for k in (0, 1):
        fake = QuasiPolynomial(tuple(rows[k]), q.var)
        A, (B,) = affine_parts(fake, (K,), irrational_delays=True, constants=True)
        parts.append((A, B))
    (A0, B0), (A1, B1) = parts
    r = delay_value(r)
    if isinstance(r, Fraction):
        check_magnitude([r], f"the multiple of {tau} in the delay")
    return A0, A1, B0, B1, r


def _later(t, h):
    """The delay t + h, exact (a Fraction when both are)."""
    if isinstance(t, Fraction) and isinstance(h, Fraction):
        return t + h
    return delay_value(exact_sympy(t) + exact_sympy(h))


def _degree(terms) -> int:
    return max((len(c) - 1 for c, _ in terms), default=-1)


def gain_delay_region(q: QuasiPolynomial, K: sp.Symbol, tau: sp.Symbol, bounds, *,
                      resolution: int = 300, min_pixels: int = 6,
                      executor=None) -> DSubdivision:
    """The (K, τ) plane of f = A0 + A1 e^{−rλτ} + K (B0 + B1 e^{−rλτ}), the parts
    quasi-polynomials in fixed delays (a second, independent delay h: e^{−λh},
    e^{−λ(rτ + h)}): at λ = iω the root needs z = e^{−irωτ} = −(A0 + K B0)/(A1 + K B1)
    on the unit circle, i.e. (|B0|² − |B1|²) K² + 2 Re(A0 B̄0 − A1 B̄1) K + |A0|² − |A1|²
    = 0 — at most two gains per frequency, each with the delays
    τ_m = (−arg z + 2πm)/(rω); and the line K = −(A0 + A1)(0)/(B0 + B1)(0) for λ = 0.
    Cells are certified as for :func:`coefficient_region`.

    >>> from symstab.input.parse import as_quasi_polynomial
    >>> q = as_quasi_polynomial("s + 1 + K exp(-s tau)", "s")
    >>> r = gain_delay_region(q, *sp.symbols("K tau"), ((-3, 3), (0, 3)), resolution=100)
    >>> r.right_at(0.5, 2), r.right_at(2, 0.2), r.right_at(2, 2), r.right_at(-2, 1)
    (0, 0, 2, 1)
    """
    resolution, min_pixels = _grid_options(resolution, min_pixels, executor)
    box = _box(bounds)
    if box[1][0] < 0:
        raise InputError("the delay's bounds must be >= 0", value=bounds)
    A0, A1, B0, B1, r = _gain_delay_parts(q, K, tau)
    n = next((len(c) - 1 for c, h in A0 if h == 0), -1)
    if n < 1 or max(_degree(B0), _degree(B1)) >= n or max(_degree(A0), _degree(A1)) > n:
        raise InputError("the equation must be retarded or neutral with the gain on lower "
                         "terms: deg B0, deg B1 < deg A0, deg A1 <= deg A0", value=q)
    # neutral: Σ|b_j| < 1 keeps the chains left for every delay
    require_strongly_stable(q, independent=len(q.difference_operator) > 1)
    if not B0 and not B1:
        raise InputError(f"{K} does not occur in {q}", value=q)
    a0, b0 = value_at_zero(A0 + A1), value_at_zero(B0 + B1)
    if a0 == 0 and b0 == 0:
        raise DegenerateError("f(0) = 0 for every gain and delay: lambda = 0 is a root on "
                              "the axis", value=q)
    lines = [CrossingLine(0.0, float(b0), 0.0, float(a0))] if b0 else []
    M = Fraction(max(abs(x) for x in box[0])).limit_denominator(10**6) + 1
    head = sorted(A0, key=lambda ch: float(ch[1]))  # the delay-free term first
    one = Fraction(1)
    W = bound_frequency(head + [(c, _later(one, h)) for c, h in A1],
                        B0 + [(c, _later(one, h)) for c, h in B1], M, n)
    copies = box[1][1] * float(r) * float(W) / (2 * math.pi)  # τ_max·r·W/2π
    if copies > MAX_INTERVALS:
        raise InputError(f"delays up to {box[1][1]:g} hold about {copies:.3g} copies "
                         f"of the crossing curves, beyond the documented {MAX_INTERVALS} "
                         "(narrow the box)", value=box[1][1])
    polys = [[(np.array([float(c) for c in P]), float(h)) for P, h in T]
             for T in (A0, A1, B0, B1)]
    pieces = _gain_delay_curves(polys, float(r), float(W), box, resolution)
    xs = [x for _, x, _ in pieces]
    ys = [y for _, _, y in pieces]
    ws = [w for w, _, _ in pieces]
    curve = (np.concatenate(ws) if ws else np.array([]),
             np.concatenate(xs) if xs else np.array([]),
             np.concatenate(ys) if ys else np.array([]))
    polylines = [(curve[1], curve[2])] + [line_points(ln.alpha, ln.beta, ln.gamma, box,
                                                       resolution) for ln in lines]
    blocked = blocked_pixels(polylines, box, resolution)
    labels, count = label_cells(~blocked)
    candidates = cell_candidates(labels, count, pixel_depth(~blocked), box, min_pixels)
    counter = functools.partial(_count_gain_delay, A0, A1, B0, B1, r)
    cells, counts = count_cells(candidates, counter, labels, executor)
    x = q.var
    split = tuple(terms_expr(T, x) for T in (A0, A1, B0, B1)) + (exact_sympy(r) * tau,)
    return DSubdivision(q, (K, tau), box, tuple(lines), tuple(cells), resolution, split,
                        "gain-delay", curve, counts)


def _count_gain_delay(A0, A1, B0, B1, r, k: Fraction, t: Fraction) -> int:
    rt = r * t if isinstance(r, Fraction) else delay_value(exact_sympy(r) * exact_sympy(t))
    return count_at(A0 + [(c, _later(rt, h)) for c, h in A1],
                    [B0 + [(c, _later(rt, h)) for c, h in B1]], [k])


def _at(terms, s: np.ndarray) -> np.ndarray:
    """Σ P(s) e^{−s h} over the terms (coefficients, h) — floats, for the curves."""
    out = np.zeros_like(s, dtype=complex)
    for c, h in terms:
        out = out + np.polyval(c, s) * (np.exp(-s * h) if h else 1)
    return out


def _quadratic(polys, w: np.ndarray):
    """The parts at iω and the quadratic (qa, qb, qc) in K with its discriminant."""
    s = 1j * w
    a0, a1, b0, b1 = (_at(p, s) for p in polys)
    qa = np.abs(b0) ** 2 - np.abs(b1) ** 2
    qb = 2 * (a0 * np.conj(b0) - a1 * np.conj(b1)).real
    qc = np.abs(a0) ** 2 - np.abs(a1) ** 2
    return (a0, a1, b0, b1), (qa, qb, qc), qb * qb - 4 * qa * qc


def _folds(polys, w: np.ndarray) -> np.ndarray:
    """Where the two gain branches meet (the discriminant changes sign between nodes):
    each bracket halved in floats to its end with discriminant ≥ 0, so that both
    branches end at the same point of the plane — without it the curve had a gap at the
    fold and two cells merged (s + a + e^{−sτ}: a stable cell leaked into an unstable
    one through K = 0, ω = 1)."""
    _, _, disc = _quadratic(polys, w)
    ok = disc >= 0
    change = np.flatnonzero(ok[:-1] != ok[1:])
    out = []
    for i in change:
        good, bad = (w[i], w[i + 1]) if ok[i] else (w[i + 1], w[i])
        for _ in range(60):
            mid = (good + bad) / 2
            if mid in (good, bad):
                break
            if _quadratic(polys, np.array([mid]))[2][0] >= 0:
                good = mid
            else:
                bad = mid
        out.append(good)
    return np.array(out)


def _gain_roots(polys, w: np.ndarray):
    """The two gains K(ω) (NaN where not real) and z(ω) = −(A0 + K B0)/(A1 + K B1)."""
    (a0, a1, b0, b1), (qa, qb, qc), disc = _quadratic(polys, w)
    out = []
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(np.where(disc >= 0, disc, np.nan))
        scale = np.maximum(np.abs(qa), np.abs(qb) + np.abs(qc))
        linear = np.abs(qa) <= 1e-12 * scale
        for sign in (1, -1):
            k = np.where(linear, np.where(sign == 1, -qc / qb, np.nan),
                         (-qb + sign * root) / (2 * qa))
            z = -(a0 + k * b0) / (a1 + k * b1)
            out.append((k, z))
    return out


def _gain_delay_curves(polys, r: float, W: float, box: Box, n: int):
    """(ω, K, τ) polylines of every branch and copy m meeting the box, nodes refined
    until every step is below half a pixel (NaN at the breaks: a wrap of the angle, a
    jump of the gain past the box)."""
    (a, b), (c, d) = box
    px, py = (b - a) / n, (d - c) / n
    t = np.linspace(0.0, 1.0, 513)
    w = W * 1e-9 + (W - W * 1e-9) * (1 - np.cos(np.pi * t)) / 2
    for _ in range(40):
        w = np.unique(np.concatenate([w, _folds(polys, w)]))  # the branches meet there
        bad = np.zeros(len(w) - 1, dtype=bool)
        for k, z in _gain_roots(polys, w):
            theta = np.mod(-np.angle(z), 2 * np.pi)
            wmin = np.minimum(w[:-1], w[1:])
            dtheta = np.abs(np.angle(np.exp(1j * np.diff(theta))))
            step_t = (dtheta + r * d * np.diff(w)) / (r * wmin) / py
            step_k = np.abs(np.diff(k)) / px
            near = ((k[:-1] >= a) & (k[:-1] <= b)) | ((k[1:] >= a) & (k[1:] <= b)) | \
                ((k[:-1] - a) * (k[1:] - a) < 0) | ((k[:-1] - b) * (k[1:] - b) < 0)
            reach = np.minimum(theta[:-1], theta[1:]) / (r * np.maximum(w[:-1], w[1:])) <= d
            bad |= near & reach & ~((step_t <= 0.5) & (step_k <= 0.5))
        if not bad.any() or len(w) > MAX_NODES:
            break
        w = np.sort(np.concatenate([w, (w[:-1][bad] + w[1:][bad]) / 2]))
    pieces = []
    for k, z in _gain_roots(polys, w):
        theta = np.mod(-np.angle(z), 2 * np.pi)
        ok = np.isfinite(k) & np.isfinite(theta)
        if not ok.any():
            continue
        mmax = int(math.ceil(d * r * float(np.nanmax(np.where(ok, w, np.nan))) /
                             (2 * math.pi))) + 1
        jump = np.zeros(len(w), dtype=bool)
        jump[1:] = (np.abs(np.diff(theta)) > np.pi) | (np.abs(np.diff(k)) > (b - a) / 2)
        for m in range(mmax + 1):
            y = (theta + 2 * np.pi * m) / (r * w)
            inside = ok & (k >= a) & (k <= b) & (y >= c) & (y <= d)
            if not inside.any():
                continue
            keep = inside.copy()
            keep[1:] |= inside[:-1]
            keep[:-1] |= inside[1:]
            keep &= ok & ~jump
            pieces.append((np.where(keep, w, np.nan), np.where(keep, k, np.nan),
                           np.where(keep, y, np.nan)))
    return pieces
