"""Stabilising PID gains: the signature method of Ho, Datta and Bhattacharyya, exactly.

The engine is :mod:`symstab.design.pid_slices` (one kp slice: lines, cells, exact checks) and
:mod:`symstab.design.pid_range` (the kp with a non-empty slice); this module is the entry point
and the result.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import sympy as sp

from ..errors import InputError, shown
from ..exact.algebraic import canonical_algebraic
from ..input.limits import MAX_PID_SLICES, check_count
from ..input.numbers import exact_real
from ..input.parse import as_transfer_function
from ..options import checked
from ..results import Rendered, records
from .pid_delay import DelayedPidPlant
from .pid_range import kp_range
from .pid_slices import (
    KINDS,
    PidPlant,
    PidSlice,
    auto_window,
    boundary_lines,
    exact_line,
    padded_range,
    slice_at,
    stable_at,
)

__all__ = ["pid_region", "PidRegion"]

@dataclass(frozen=True, repr=False)
class PidRegion(Rendered):
    """The stabilising (kp, ki, kd) of a plant, slice by slice in kp.

    Attributes
    ----------
    plant : TransferFunction
    kind : str
        ``"PID"``, ``"PI"`` or ``"PD"``.
    window : tuple
        ((ki lo, ki hi), (kd lo, kd hi)) for PID; ((lo, hi),) of the free gain otherwise.
    slices : tuple of PidSlice
    """

    plant: Any
    kind: str
    window: tuple
    slices: tuple[PidSlice, ...]
    _data: Any = field(default=None, compare=False, metadata={"json": False})

    @property
    def _json_views(self) -> tuple[str, ...]:  # the kp range, for rational plants
        return () if self.plant.delay else ("kp_range",)

    @functools.cached_property
    def kp_range(self) -> tuple:
        """The kp for which some (ki, kd) stabilise: open intervals
        (:class:`~symstab.design.pid_range.KpInterval`) with exact algebraic ends (±oo when
        unbounded); see :mod:`symstab.design.pid_range`."""
        if isinstance(self._data, DelayedPidPlant):
            raise InputError("the kp range is computed for rational plants; with a delay, "
                             "give the kp values of the slices")
        return kp_range(self._data)

    def stable_at(self, kp, ki=0, kd=0) -> bool:
        """Exact: is the closed loop asymptotically stable at these gains?"""
        return stable_at(self._data, *(exact_real(v, n) for v, n in
                                     ((kp, "kp"), (ki, "ki"), (kd, "kd"))))

    def exact_vertices(self, slice: int = 0, polygon: int = 0) -> list[tuple[sp.Expr, sp.Expr]]:
        """The vertices (ki, kd) of a stable polygon as exact algebraic numbers (sympy):
        each the intersection of its two exact boundary lines (rational plants).

        Examples
        --------
        >>> r = pid_region("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", kp=-1)
        >>> r.exact_vertices()
        [(0, -sqrt(13)), (0, sqrt(13)), (-3, -4)]
        """
        if self.plant.delay:
            raise InputError("exact vertices are algebraic for rational plants; with a "
                             "delay they are transcendental (the certified values are in "
                             ".vertices)")
        sl = self.slices[slice]
        p = sl.polygons[polygon]
        one, zero = sp.Integer(1), sp.Integer(0)
        (x0, x1), (y0, y1) = ((sp.Rational(a.numerator, a.denominator),
                               sp.Rational(b.numerator, b.denominator)) for a, b in self.window)
        lines = {-1: (one, zero, -x0), -2: (one, zero, -x1), -3: (zero, one, -y0),
                 -4: (zero, one, -y1)}
        out = []
        for i, j in p.vertex_lines:
            for k in (i, j):
                if k not in lines:
                    lines[k] = exact_line(self._data, sl.kp, sl.lines[k])
            (a1, b1, c1), (a2, b2, c2) = lines[i], lines[j]
            det = sp.expand(a1 * b2 - a2 * b1)
            out.append((canonical_algebraic((b1 * c2 - b2 * c1) / det),
                        canonical_algebraic((a2 * c1 - a1 * c2) / det)))
        return out

    def to_numpy(self):
        """The stable pieces as a numpy structured array (floats; the exact values are in
        :attr:`slices` and :meth:`exact_vertices`).  PID: one record per polygon vertex —
        ``kp``, ``polygon`` (its index in the slice), ``ki``, ``kd``, the vertices
        counter-clockwise; PI and PD: one record per stable interval — ``kp``, ``lo``,
        ``hi`` of the free gain.

        >>> r = pid_region("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", kp=-1)
        >>> a = r.to_numpy()
        >>> a.dtype.names, len(a), round(float(a["kd"].min()), 6)
        (('kp', 'polygon', 'ki', 'kd'), 3, -4.0)
        """
        if self.kind == "PID":
            return records([("kp", "f8"), ("polygon", "i8"), ("ki", "f8"), ("kd", "f8")],
                           [(float(sl.kp), j, float(x), float(y))
                            for sl in self.slices for j, p in enumerate(sl.polygons)
                            for x, y in p.vertices])
        return records([("kp", "f8"), ("lo", "f8"), ("hi", "f8")],
                       [(float(sl.kp), float(lo), float(hi))
                        for sl in self.slices for lo, hi, *_ in sl.intervals])

    @property
    def plot_3d(self) -> bool:
        """Whether the default figure is 3-D (several PID slices stacked over kp)."""
        return self.kind == "PID" and len(self.slices) > 1

    def plot(self, ax=None, **kwargs):
        """The stable polygons (intervals) of each slice; several slices stack in 3-D, or
        ``layout="grid"`` draws each slice in its own 2-D panel (returns the figure)."""
        from ..render import plots_design

        return plots_design.pid_region(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        n = sum(len(s.polygons) + len(s.intervals) for s in self.slices)
        return f"PidRegion({self.kind}, {len(self.slices)} slices, {n} stable pieces)"


def _window(bounds, kind: str) -> tuple | None:
    if bounds is None:
        return None
    names = ("ki", "kd") if kind == "PID" else ("ki",) if kind == "PI" else ("kd",)
    if isinstance(bounds, dict):
        unknown = set(bounds) - set(names)
        if unknown:
            raise InputError(f"bounds for {', '.join(sorted(unknown))}: a {kind} slice has "
                             f"the free gains {', '.join(names)}", value=bounds)
        missing = [n for n in names if n not in bounds]
        if missing:
            raise InputError(f"bounds: give {', '.join(missing)} too", value=bounds)
        pairs = [bounds[n] for n in names]
    elif isinstance(bounds, str | bytes) or not isinstance(bounds, Sequence):
        raise InputError(f"bounds: a mapping {{'ki': (lo, hi), …}} or (lo, hi) pairs, got "
                         f"{shown(bounds)}", value=bounds)
    else:
        pairs = [bounds] if len(names) == 1 and len(bounds) == 2 and \
            not isinstance(bounds[0], tuple | list) else list(bounds)
    if len(pairs) != len(names):
        raise InputError(f"bounds: one (lo, hi) for each of {', '.join(names)}", value=bounds)
    out = []
    for n, pair in zip(names, pairs, strict=True):
        if not isinstance(pair, tuple | list) or len(pair) != 2:
            raise InputError(f"bounds for {n}: a pair (lo, hi), got {shown(pair)}",
                             value=bounds)
        lo, hi = (exact_real(v, n) for v in pair)
        if not lo < hi:
            raise InputError(f"bounds for {n}: lo < hi is needed, got {shown(pair)}",
                             value=bounds)
        out.append((lo, hi))
    return tuple(out)


@checked
def pid_region(plant: object, kp: object = None, bounds: object = None, *,
               kind: str = "PID", var: str | sp.Symbol | None = None,
               slices: int = 9) -> PidRegion:
    """The gains that stabilise a plant in unit negative feedback with a PID (PI, PD)
    controller, slice by slice in kp, exactly.

    Parameters
    ----------
    plant : str, (num, den) pair or a transfer-function model
        A proper rational plant N/D (no delay).
    kp : number or sequence of numbers, optional
        The proportional gains of the slices (exact); default: ``slices`` values spread
        over the kp range.
    bounds : mapping or sequence, optional
        The window of the free gains: ``{"ki": (lo, hi), "kd": (lo, hi)}`` (PID),
        ``{"ki": …}`` (PI), ``{"kd": …}`` (PD); default: every vertex and a margin.
    kind : {"PID", "PI", "PD"}
        C = kp + ki/s + kd s, kp + ki/s, kp + kd s.
    var : str or Symbol, optional
    slices : int
        Number of slices when ``kp`` is not given.

    Returns
    -------
    PidRegion
        For each kp the exact boundary lines (crossing frequency, coefficients) and the
        stable convex polygons (intervals for PI/PD), each confirmed by the exact inertia
        of the closed loop at a rational interior point; ``kp_range`` the kp with a
        non-empty set; ``stable_at`` an exact check of any gains.

    Raises
    ------
    InputError
        A plant with a delay or in discrete time, an improper plant, an unknown kind,
        empty or inverted bounds.

    Examples
    --------
    >>> r = pid_region("1/(s^2 + 3 s + 2)", kp=1, kind="PI")
    >>> [(float(lo), float(hi)) for lo, hi, _, _ in r.slices[0].intervals]
    [(0.0, 9.0)]
    >>> r = pid_region("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", kp=-1)
    >>> s = r.slices[0]
    >>> len(s.polygons), r.stable_at(-1, *s.polygons[0].sample)
    (1, True)
    """
    if kind not in KINDS:
        raise InputError(f"kind must be one of {', '.join(KINDS)}, got {shown(kind)}",
                         value=kind)
    tf = as_transfer_function(plant, var)
    if tf.dt is not None:
        raise InputError("pid_region designs continuous-time controllers; the plant is "
                         "discrete", value=plant)
    if all(c == 0 for c in tf.num):
        raise InputError("the plant is zero: no controller acts on it", value=plant)
    if len(tf.num) > len(tf.den):
        raise InputError("the plant is not proper (deg N > deg D)", value=plant)
    window = _window(bounds, kind)
    if tf.delay:
        if window is None or kp is None:
            raise InputError("a plant with a delay has infinitely many boundary lines: give "
                             "the window (bounds=) and the kp values (kp=)", value=plant)
        data = DelayedPidPlant(tf, kind, window)
    else:
        data = PidPlant(tf, kind)
    if kp is None:
        values = _spread(data, check_count(slices, "slices", MAX_PID_SLICES))
    else:
        seq = kp if isinstance(kp, Sequence) and not isinstance(kp, str | bytes) else [kp]
        if not seq:
            raise InputError("kp: give at least one value", value=kp)
        if len(seq) > MAX_PID_SLICES:
            raise InputError(f"kp: {len(seq)} values; at most {MAX_PID_SLICES} slices per "
                             "call (the documented limit)", value=len(seq))
        values = [exact_real(v, "kp") for v in seq]
    found = [boundary_lines(data, v) for v in values]
    wide = window or auto_window([f[0] for f in found], kind)
    out = tuple(slice_at(data, v, lines, always, wide)
                for v, (lines, always) in zip(values, found, strict=True))
    return PidRegion(tf, kind, window or _fitted(out, wide), out, data)


def _fitted(slices: tuple[PidSlice, ...], wide: tuple) -> tuple:
    """The window shown by default: the stable pieces and a quarter of their span (within
    the window they were computed in, which holds every vertex)."""
    if all(sl.empty for sl in slices):
        return wide
    dims = len(wide)
    pts = [v for sl in slices for p in sl.polygons for v in p.vertices]
    pts += [(lo,) for sl in slices for lo, _, _, _ in sl.intervals]
    pts += [(hi,) for sl in slices for _, hi, _, _ in sl.intervals]
    out = []
    for d in range(dims):
        lo, hi = padded_range([p[d] for p in pts])
        out.append((max(wide[d][0], lo), min(wide[d][1], hi)))
    return tuple(out)


def _spread(data: PidPlant, count: int) -> list[Fraction]:
    """``count`` readable kp values across the finite part of the kp range."""
    if count < 1:
        raise InputError(f"slices must be >= 1, got {shown(count)}", value=count)
    ranges = kp_range(data)
    if not ranges:
        return []
    lo, hi = float(ranges[0].lo), float(ranges[-1].hi)
    if math.isinf(lo) and math.isinf(hi):  # every kp: around 0
        lo, hi = -10.0, 10.0
    elif math.isinf(lo):
        lo = hi - max(10.0, abs(hi))
    elif math.isinf(hi):
        hi = lo + max(10.0, abs(lo))
    step = (hi - lo) / (count + 1)
    digits = max(0, 1 - math.floor(math.log10(step))) if step > 0 else 3
    vals = [Fraction(round((lo + step * (k + 1)) * 10**digits), 10**digits)
            for k in range(count)]
    return [v for v in vals if any(v in r for r in ranges)] or vals

