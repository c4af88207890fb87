"""Cells of an arrangement of lines in a rectangle, in exact rational arithmetic.

A line is ``(a, b, c)``: the set a·x + b·y + c = 0, rational coefficients.  The rectangle
is cut by each line in turn (a convex polygon split by a line is two convex polygons), so
the cells are convex polygons whose vertices are exact rationals, each the intersection
of two named lines (box edges are lines too, with negative indices).  The sign vector of
a cell — on which side of every line it lies — names it.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

__all__ = ["Cell", "cells", "interior_point", "line_value"]

Line = tuple[Fraction, Fraction, Fraction]

#: box edges x = x_lo, x = x_hi, y = y_lo, y = y_hi as line indices
BOX_EDGES = (-1, -2, -3, -4)


@dataclass(frozen=True)
class Cell:
    """A convex cell: its vertices counter-clockwise, and for each the line of the edge
    that starts there (an index into the lines, or a negative box edge); ``signs[j]`` is
    the side (+1/−1) of line j, 0 for a line that does not meet the cell's interior
    (then the side is still decided: see :func:`cells`)."""

    vertices: tuple[tuple[Fraction, Fraction], ...]
    edges: tuple[int, ...]
    signs: tuple[int, ...]

    def vertex_lines(self, k: int) -> tuple[int, int]:
        """The two lines that meet at vertex k."""
        return self.edges[k - 1], self.edges[k]


def line_value(line: Line, p: tuple[Fraction, Fraction]) -> Fraction:
    a, b, c = line
    return a * p[0] + b * p[1] + c


def _intersection(l1: Line, l2: Line) -> tuple[Fraction, Fraction]:
    a1, b1, c1 = l1
    a2, b2, c2 = l2
    det = a1 * b2 - a2 * b1
    return (b1 * c2 - b2 * c1) / det, (a2 * c1 - a1 * c2) / det


def _split(vertices, edges, lookup, j):
    """The parts of a convex polygon on the + and − sides of line j (None when empty);
    ``lookup`` maps every line index (box edges included) to its line."""
    line = lookup[j]
    vals = [line_value(line, p) for p in vertices]
    if all(v >= 0 for v in vals):
        return (vertices, edges), None
    if all(v <= 0 for v in vals):
        return None, (vertices, edges)
    parts = []
    for side in (1, -1):
        vs, es = [], []
        n = len(vertices)
        for i in range(n):
            s, t = side * vals[i], side * vals[(i + 1) % n]
            if s >= 0:
                vs.append(vertices[i])
                es.append(j if s == 0 and t < 0 else edges[i])
            if s > 0 > t or s < 0 < t:  # the edge crosses the line
                vs.append(_intersection(lookup[edges[i]], line))
                es.append(j if s > 0 else edges[i])
        parts.append((tuple(vs), tuple(es)) if len(vs) >= 3 else None)
    return parts[0], parts[1]


def cells(lines: list[Line], box: tuple[tuple[Fraction, Fraction], tuple[Fraction, Fraction]]
          ) -> list[Cell]:
    """The cells of the arrangement of ``lines`` inside ``box`` = ((x_lo, x_hi), (y_lo,
    y_hi)); lines with a = b = 0 are skipped.

    >>> F = Fraction
    >>> cs = cells([(F(1), F(0), F(0)), (F(0), F(1), F(0))], ((F(-1), F(1)), (F(-1), F(1))))
    >>> sorted(c.signs for c in cs)
    [(-1, -1), (-1, 1), (1, -1), (1, 1)]
    """
    (x0, x1), (y0, y1) = box
    one, zero = Fraction(1), Fraction(0)
    lookup = {-1: (one, zero, -x0), -2: (one, zero, -x1), -3: (zero, one, -y0),
              -4: (zero, one, -y1), **dict(enumerate(lines))}
    square = ((x0, y0), (x1, y0), (x1, y1), (x0, y1))
    current = [((square, (-3, -2, -4, -1)), ())]
    for j, line in enumerate(lines):
        if line[0] == 0 and line[1] == 0:
            current = [(pe, signs + (0,)) for pe, signs in current]
            continue
        nxt = []
        for (vs, es), signs in current:
            plus, minus = _split(vs, es, lookup, j)
            if plus is not None and minus is not None:
                nxt += [(plus, signs + (1,)), (minus, signs + (-1,))]
            else:
                side = 1 if plus is not None else -1
                nxt.append((plus or minus, signs + (side,)))
        current = nxt
    return [Cell(vs, es, signs) for (vs, es), signs in current]


def interior_point(cell: Cell, lines: list[Line], margin: Fraction
                   ) -> tuple[Fraction, Fraction] | None:
    """A simple rational point of the cell's interior at relative distance ≥ ``margin``
    from its edges (the vertex mean, rounded to few bits while it stays so), or None when
    the cell is thinner than that.

    >>> F = Fraction
    >>> c = cells([], ((F(0), F(1)), (F(0), F(3))))[0]
    >>> interior_point(c, [], F(1, 1000))
    (Fraction(1, 2), Fraction(3, 2))
    """
    n = len(cell.vertices)
    cx = sum(v[0] for v in cell.vertices) / n
    cy = sum(v[1] for v in cell.vertices) / n
    box = {-1, -2, -3, -4}
    edge_lines = []
    for e in set(cell.edges):
        if e in box:
            x = [v[0] for v in cell.vertices]
            y = [v[1] for v in cell.vertices]
            one, zero = Fraction(1), Fraction(0)
            edge_lines.append({-1: (one, zero, -min(x)), -2: (-one, zero, max(x)),
                               -3: (zero, one, -min(y)), -4: (zero, -one, max(y))}[e])
        else:
            a, b, c = lines[e]
            s = 1 if line_value(lines[e], (cx, cy)) > 0 else -1
            edge_lines.append((s * a, s * b, s * c))

    def depth(p) -> Fraction:
        return min(line_value(ln, p) ** 2 / (ln[0] ** 2 + ln[1] ** 2) *
                   (1 if line_value(ln, p) > 0 else -1) for ln in edge_lines)

    d0 = depth((cx, cy))
    scale = max(abs(v) for p in cell.vertices for v in p) or Fraction(1)
    if d0 <= (margin * scale) ** 2:
        return None
    for bits in range(0, 200, 2):  # the fewest bits that keep a quarter of the depth
        q = 2**bits
        p = (Fraction(round(cx * q), q), Fraction(round(cy * q), q))
        if depth(p) >= d0 / 4:
            return p
    return cx, cy  # pragma: no cover - the exact mean always qualifies eventually
