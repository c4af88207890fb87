"""Pixel grids of parameter planes cut by crossing curves (D-subdivision).

The curves are drawn from floats, refined until every step is below half a pixel, so
the pixels they pass through form an 8-connected barrier; the cells are the 4-connected
components of the remaining pixels, and each cell is sampled at its deepest pixels —
those farthest from every curve and from the box's edge — where the domain decides the
count *certified*.  The curves only say where to look; no count comes from them.  Each
count is confirmed at a probe far across its cell (:func:`checked_cell`): curves drawn
with a gap would join two regions into one cell, and the disagreement is then an error.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..errors import PrecisionError
from ..exact.realroots import simplest_between

__all__ = ["Box", "blocked_pixels", "line_points", "label_cells", "pixel_depth",
           "cell_candidates", "Cell", "count_cells", "checked_cell"]

Box = tuple[tuple[float, float], tuple[float, float]]


def blocked_pixels(polylines: Iterable[tuple[np.ndarray, np.ndarray]], box: Box,
                   n: int) -> np.ndarray:
    """The pixels of an n×n grid on ``box`` that the polylines' nodes fall in (NaN nodes
    ignored): a barrier when consecutive nodes are less than half a pixel apart."""
    (a, b), (c, d) = box
    blocked = np.zeros((n, n), dtype=bool)
    for x, y in polylines:
        ok = np.isfinite(x) & np.isfinite(y)
        i = np.floor((x[ok] - a) / (b - a) * n).astype(np.int64)
        j = np.floor((y[ok] - c) / (d - c) * n).astype(np.int64)
        inside = (i >= 0) & (i < n) & (j >= 0) & (j < n)
        blocked[i[inside], j[inside]] = True
    return blocked


def line_points(alpha: float, beta: float, gamma: float, box: Box, n: int
                ) -> tuple[np.ndarray, np.ndarray]:
    """Points of the line α·x + β·y + γ = 0 across the box, a quarter pixel apart."""
    (a, b), (c, d) = box
    if abs(beta) * (d - c) >= abs(alpha) * (b - a):  # y as a function of x
        x = np.linspace(a, b, 4 * n + 1)
        y = -(alpha * x + gamma) / beta
        return x, y
    y = np.linspace(c, d, 4 * n + 1)
    x = -(beta * y + gamma) / alpha
    return x, y


def label_cells(free: np.ndarray) -> tuple[np.ndarray, int]:
    """4-connected components of the free pixels (scipy's when installed)."""
    try:
        from scipy import ndimage
    except ImportError:  # pragma: no cover - exercised in the no-extras CI job
        ndimage = None
    if ndimage is not None:
        labels, count = ndimage.label(free)
        return labels, int(count)
    n, m = free.shape
    labels = np.zeros((n, m), dtype=int)
    count = 0
    for i0, j0 in zip(*np.nonzero(free), strict=True):
        if labels[i0, j0]:
            continue
        count += 1
        labels[i0, j0] = count
        queue = deque([(i0, j0)])
        while queue:
            i, j = queue.popleft()
            for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                a, b = i + di, j + dj
                if 0 <= a < n and 0 <= b < m and free[a, b] and not labels[a, b]:
                    labels[a, b] = count
                    queue.append((a, b))
    return labels, count


def pixel_depth(free: np.ndarray) -> np.ndarray:
    """How many erosions each free pixel survives (its distance, in pixels, to a curve
    or to the edge of the box)."""
    depth = np.zeros(free.shape, dtype=int)
    cur = np.pad(free, 1)
    k = 0
    while cur.any() and k < max(free.shape):
        k += 1
        depth[cur[1:-1, 1:-1]] = k
        nxt = cur.copy()
        nxt[1:, :] &= cur[:-1, :]
        nxt[:-1, :] &= cur[1:, :]
        nxt[:, 1:] &= cur[:, :-1]
        nxt[:, :-1] &= cur[:, 1:]
        cur = nxt
    return depth


def cell_candidates(labels: np.ndarray, count: int, depth: np.ndarray, box: Box,
                    min_pixels: int, tries: int = 5
                    ) -> list[tuple[int, int, list, list]]:
    """(label, pixels, sample points, probes) of every cell of at least ``min_pixels``
    pixels: the simplest rationals inside its ``tries`` deepest pixels, deepest first,
    and inside the ``tries`` pixels at least 2 deep farthest from the deepest."""
    (a, b), (c, d) = box
    n = labels.shape[0]
    hx, hy = (b - a) / n, (d - c) / n
    sizes = np.bincount(labels.ravel(), minlength=count + 1)
    flat_labels, flat_depth = labels.ravel(), depth.ravel()
    order = np.lexsort((-flat_depth, flat_labels))  # by label, deepest first
    starts = np.searchsorted(flat_labels[order], np.arange(count + 2))
    out = []

    def point(flat):
        i, j = divmod(int(flat), n)
        return (simplest_between(Fraction(a + i * hx), Fraction(a + (i + 1) * hx)),
                simplest_between(Fraction(c + j * hy), Fraction(c + (j + 1) * hy)))

    for label in range(1, count + 1):
        if sizes[label] < min_pixels:
            continue
        mine = order[starts[label]:starts[label + 1]]
        points = [point(flat) for flat in mine[:tries]]
        # probes: the pixels at least 2 deep farthest from the sample, a second count
        # that a gap in the curves (two regions merged into one cell) cannot pass
        deep = mine[flat_depth[mine] >= 2]
        probes = []
        if len(deep) > 1:
            i0, j0 = divmod(int(mine[0]), n)
            i, j = np.divmod(deep, n)
            far = deep[np.argsort(-((i - i0) ** 2 + (j - j0) ** 2))[:tries]]
            probes = [point(flat) for flat in far]
        out.append((label, int(sizes[label]), points, probes))
    return out


@dataclass(frozen=True)
class Cell:
    """A cell cut out by the curves: its certified right-half-plane count at the
    rational sample point, and its share of the box (from the pixel grid)."""

    sample: tuple[Fraction, Fraction]
    right: int
    area: float


def _first_certified(count: Callable, points: Sequence[tuple[Fraction, Fraction]]):
    for x, y in points:
        try:
            return (x, y), count(x, y)
        except PrecisionError:
            continue
    x, y = points[-1]
    raise PrecisionError(f"no certified count in the cell around ({x}, {y})", value=(x, y))


def checked_cell(count: Callable, points, probes):
    """The first certified count among ``points``, confirmed by the first certified one
    among ``probes`` (far across the cell): a different count there means the drawn
    curves left a gap and two regions became one cell — a PrecisionError, never a
    count for the wrong region."""
    sample, right = _first_certified(count, points)
    for x, y in probes:
        try:
            other = count(x, y)
        except PrecisionError:
            continue
        if other != right:
            raise PrecisionError(
                f"the cell around ({float(sample[0]):.6g}, {float(sample[1]):.6g}) has "
                f"{right} roots right of the axis there and {other} at ({float(x):.6g}, "
                f"{float(y):.6g}): the drawn crossing curves leave a gap between them "
                "(a finer resolution may close it)", value=(sample, (x, y)))
        break
    return sample, right


def count_cells(candidates, count: Callable[[Fraction, Fraction], int], labels: np.ndarray,
                executor=None) -> tuple[list[Cell], np.ndarray]:
    """The certified count of every candidate cell (``count(x, y)``, confirmed at a probe
    across the cell: :func:`checked_cell`; mapped over ``executor`` when given, so
    ``count`` must then pickle) and the grid of counts (−1 on the curves and in cells too
    small to sample)."""
    n = labels.shape[0]
    jobs = [points for _, _, points, _ in candidates]
    probes = [p for _, _, _, p in candidates]
    results = list(map(checked_cell, [count] * len(jobs), jobs, probes)) \
        if executor is None else \
        list(executor.map(checked_cell, [count] * len(jobs), jobs, probes))
    counts = np.full(labels.shape, -1, dtype=int)
    cells = []
    for (label, size, _, _), (sample, right) in zip(candidates, results, strict=True):
        cells.append(Cell(sample, right, size / n**2))
        counts[labels == label] = right
    return cells, counts
