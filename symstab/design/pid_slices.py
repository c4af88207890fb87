r"""Stabilising PID gains: the signature method of Ho, Datta and Bhattacharyya, exactly.

For the plant N/D and C(s) = kp + ki/s + kd s the closed loop is
δ(s) = s D(s) + (kd s² + kp s + ki) N(s).  On the imaginary axis, multiplied by
conj N(iω), the gains part ways:

    δ(iω) conj N(iω) = iω (D conj N + kp |N|²) + (ki − kd ω²) |N|²,

so the imaginary part depends on kp alone and the real part is affine in (ki, kd).  For a
fixed kp the closed loop can meet the axis only at the real roots ω ≥ 0 of
F(ω) = ω·(Re(D conj N) + kp |N|²) (the zeros of N on the axis excepted), and there only on
the line

    ki − ω² kd = ω Im(D(iω) conj N(iω)) / |N(iω)|²,

plus the line where the degree of δ drops.  The (ki, kd) plane is cut by finitely many
lines; in each cell the number of right-half-plane roots is constant, so every cell is
decided by the *exact* inertia of δ at one rational interior point.  The stabilising set
is the union of the stable cells: convex polygons, each vertex the intersection of two
exact lines (an algebraic point).  PI (kd = 0) and PD (no integrator: δ = D + (kp + kd s)N,
then kd sits in the imaginary part) are the one-dimensional cases: intervals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import sympy as sp

from ..errors import InputError, PrecisionError
from ..exact.algebraic import ratio_at_root
from ..exact.arrangement import Cell, cells, interior_point
from ..exact.cauchy import inertia_of_coefficients
from ..exact.realroots import RealRoot, real_roots, refine_interval, simplest_between
from ..input.models import as_fraction
from ..numeric.argument import axis_parts as argument_axis_parts
from ..results import Inertia

__all__ = ["PidLine", "PidPolygon", "PidSlice", "PidPlant", "KINDS", "boundary_lines",
           "slice_at", "stable_at", "auto_window", "padded_range", "axis_parts",
           "exact_line", "round_bits"]

_BITS = 96  # frequencies refined to 2^-96: the lines' positions, not the verdicts
_MARGIN = Fraction(1, 2**40)  # cells thinner than this (relative) are not resolved
KINDS = ("PID", "PI", "PD")


@dataclass(frozen=True)
class PidLine:
    """A boundary of a slice: ``a·ki + b·kd + c = 0`` (PI: b = 0; PD: a = 0).

    ``omega`` is the exact crossing frequency (a closed-loop root at iω on the line), or
    None for the line where the degree of δ drops; ``coeffs`` are (a, b, c) to 2^-96.
    """

    omega: Any
    coeffs: tuple[Fraction, Fraction, Fraction]

    @property
    def kind(self) -> str:
        return "degree drop" if self.omega is None else "axis root"


@dataclass(frozen=True)
class PidPolygon:
    """A stable cell: vertices (ki, kd) counter-clockwise, each the meeting point of two
    boundary lines (``vertex_lines``, indices into the slice's lines; −1…−4 the window's
    edges ki = lo, ki = hi, kd = lo, kd = hi), the exact rational ``sample`` point where
    the closed loop was decided and its exact ``inertia`` there.  ``clipped``: the cell
    goes on beyond the window."""

    vertices: tuple[tuple[Fraction, Fraction], ...]
    vertex_lines: tuple[tuple[int, int], ...]
    sample: tuple[Fraction, Fraction]
    inertia: Inertia
    clipped: bool

    @property
    def area(self) -> Fraction:
        """The exact area (shoelace; the vertices are counter-clockwise)."""
        v = self.vertices
        return sum((v[i - 1][0] * v[i][1] - v[i][0] * v[i - 1][1] for i in range(len(v))),
                   Fraction(0)) / 2


@dataclass(frozen=True)
class PidSlice:
    """The stabilising set at one kp: lines and stable polygons (PID), or stable open
    intervals of the free gain (PI: ki, PD: kd)."""

    kp: sp.Rational
    lines: tuple[PidLine, ...]
    polygons: tuple[PidPolygon, ...]
    intervals: tuple[tuple[Fraction, Fraction, Fraction, Inertia], ...]
    unresolved: int
    unstable_because: str | None

    @property
    def empty(self) -> bool:
        return not (self.polygons or self.intervals)


def axis_parts(p: sp.Poly, w: sp.Symbol) -> tuple[sp.Poly, sp.Poly]:
    """Real and imaginary parts of p(iω) as polynomials in ω (exact sympy Polys; the
    engines' :func:`~symstab.numeric.argument.axis_parts` does the work)."""
    u, v = argument_axis_parts([as_fraction(c) for c in p.all_coeffs()])
    return tuple(sp.Poly([sp.Rational(c.numerator, c.denominator) for c in reversed(x)], w,
                         domain=sp.QQ) for x in (u, v))


class PidPlant:
    """The polynomials of one plant and controller kind, independent of kp."""

    def __init__(self, tf, kind: str) -> None:
        s = tf.var
        self.s = s
        self.w = w = sp.Symbol("omega", real=True)
        self.kind = kind
        N = sp.Poly(list(tf.num), s, domain=sp.QQ)
        D = sp.Poly(list(tf.den), s, domain=sp.QQ)
        self.N, self.D = N, D
        S = sp.Poly(s, s, domain=sp.QQ)
        # δ = A0 + kp A1 + ki B + kd C
        if kind == "PD":
            self.A0, self.A1, self.B, self.C = D, N, sp.Poly(0, s, domain=sp.QQ), S * N
        else:
            self.A0, self.A1, self.B = S * D, S * N, N
            self.C = S * S * N if kind == "PID" else sp.Poly(0, s, domain=sp.QQ)
        Nr, Ni = axis_parts(N, w)
        self.Q = Nr**2 + Ni**2

        def times_conj_n(p: sp.Poly) -> tuple[sp.Poly, sp.Poly]:
            pr, pi = axis_parts(p, w)
            return pr * Nr + pi * Ni, pi * Nr - pr * Ni
        self.Z0, self.Z1, self.GB, self.GC = (times_conj_n(p) for p in
                                              (self.A0, self.A1, self.B, self.C))
        # the part (0 real, 1 imaginary) free of the gains gives the frequencies
        self.fixed = 1 if kind != "PD" else 0
        self.other = 1 - self.fixed

    def inertia(self, kp: Fraction, ki: Fraction, kd: Fraction) -> Inertia | None:
        """Exact counts of δ at these gains; None where its degree drops (an ill-posed
        loop).  (A plant with a delay counts by the certified argument instead, and
        raises PrecisionError when a count is not certain.)"""
        coeffs = self.coefficients(kp, ki, kd)
        full = max(self.A0.degree(), self.A1.degree(), self.B.degree(), self.C.degree())
        if len(coeffs) - 1 < full:
            return None
        return inertia_of_coefficients(coeffs)[0]

    def boundary(self, kp: Fraction) -> tuple[list[PidLine], str | None]:
        """The boundary lines of the slice at kp, and why no gain stabilises when one
        reason decides the whole slice (else None)."""
        return _rational_boundary(self, kp)

    def coefficients(self, kp: Fraction, ki: Fraction, kd: Fraction) -> list[Fraction]:
        """δ at these gains, highest degree first."""
        q = sp.Rational(kp.numerator, kp.denominator)
        i = sp.Rational(ki.numerator, ki.denominator)
        d = sp.Rational(kd.numerator, kd.denominator)
        p = self.A0 + self.A1 * q + self.B * i + self.C * d
        return [as_fraction(c) for c in p.all_coeffs()]


def stable_at(data: PidPlant, kp: Fraction, ki: Fraction, kd: Fraction) -> bool:
    """Whether the closed loop is asymptotically stable at these gains (exact, or
    certified for a plant with a delay)."""
    return _is_stable(data.inertia(kp, ki, kd))


def _is_stable(inert: Inertia | None) -> bool:
    return inert is not None and not (inert.right or inert.imaginary)


def _frequencies(data: PidPlant, kp: Fraction) -> list[RealRoot] | None:
    """The real roots ω ≥ 0 of F at this kp; None when F vanishes identically (then
    δ(s)N(−s) is even for every gain: its roots pair off as ±r, and δ, of higher degree
    than N, cannot have them all in the left half-plane)."""
    q = sp.Rational(kp.numerator, kp.denominator)
    F = data.Z0[data.fixed] + data.Z1[data.fixed] * q
    if F.is_zero:
        return None
    if F.degree() <= 0:
        return []
    Fs = F.sqf_part()
    g = sp.gcd(Fs, data.Q)
    if g.degree() > 0:  # the zeros of N on the axis: δ(iω) = A(iω) there, no line
        Fs = sp.quo(Fs, g)
    if Fs.degree() <= 0:
        return []
    ints = Fs.clear_denoms()[1].set_domain(sp.ZZ)
    return [r for r in real_roots(ints)
            if r.lo >= 0 or r.is_zero or (r.hi > 0 and bool(r.value > 0))]


def _value(p: sp.Poly, x: Fraction) -> Fraction:
    out = Fraction(0)
    for c in p.all_coeffs():
        out = out * x + as_fraction(c)
    return out


def round_bits(x: Fraction, bits: int = _BITS) -> Fraction:
    """x to ``bits`` significant bits (a dyadic rational; lines' positions only)."""
    if x == 0 or x.denominator.bit_length() <= bits:
        return x
    e = max(0, bits - max(0, abs(x).numerator.bit_length() - x.denominator.bit_length()))
    return Fraction(round(x * 2**e), 2**e)


def exact_line(data: PidPlant, kp: sp.Rational, line: PidLine) -> tuple[sp.Expr, ...]:
    """The exact coefficients (a, b, c) of a boundary line of a rational plant: at an
    axis root ω (an algebraic number) the ratios of polynomials in ω, reduced modulo its
    minimal polynomial; the degree-drop line is rational already."""
    if line.omega is None:
        return tuple(sp.Rational(v.numerator, v.denominator) for v in line.coeffs)
    o = data.other
    Zo = (data.Z0[o] + data.Z1[o] * kp).as_expr()
    out = []
    for P in (data.GB[o].as_expr(), data.GC[o].as_expr(), Zo):
        v = ratio_at_root(P, data.Q.as_expr(), line.omega, data.w)
        if v is None:  # pragma: no cover - the zeros of N on the axis are not lines
            raise InputError("a boundary line at a zero of N", value=line.omega)
        out.append(v)
    return tuple(out)


def boundary_lines(data: PidPlant, kp: Fraction) -> tuple[list[PidLine], str | None]:
    """The boundary lines of one slice, and why no gain stabilises when that is decided
    for the whole slice at once (else None)."""
    return data.boundary(kp)


def _rational_boundary(data: PidPlant, kp: Fraction) -> tuple[list[PidLine], str | None]:
    q = sp.Rational(kp.numerator, kp.denominator)
    o = data.other
    Zo = data.Z0[o] + data.Z1[o] * q
    Bo, Co = data.GB[o], data.GC[o]
    out, always = [], None
    found = _frequencies(data, kp)
    if found is None:
        return [], "delta(s) N(-s) is even for every gain: its roots pair off as +-r"
    for r in found:
        if r.lo == r.hi:
            om = r.lo
        else:
            lo, hi = _refined(r)
            om = (lo + hi) / 2
        Q = _value(data.Q, om)
        a, b, c = (_value(P, om) / Q for P in (Bo, Co, Zo))
        if om == 0 and a == 0 and b == 0:
            if c == 0:
                always = "a closed-loop root at s = 0 for every gain"
            continue
        out.append(PidLine(r.value, (round_bits(a), round_bits(b), round_bits(c))))
    # the degree-drop line: the top coefficient of δ, affine in the free gains
    top = max(data.A0.degree(), data.A1.degree(), data.B.degree(), data.C.degree())

    def coeff(p: sp.Poly) -> Fraction:
        return as_fraction(p.coeff_monomial(data.s**top)) if not p.is_zero else Fraction(0)
    a, b = coeff(data.B), coeff(data.C)
    c = coeff(data.A0) + kp * coeff(data.A1)
    if a or b:
        out.append(PidLine(None, (a, b, c)))
    elif c == 0:
        always = "the degree of delta drops for every gain (an ill-posed loop)"
    return out, always


def _refined(r: RealRoot) -> tuple[Fraction, Fraction]:
    v = r.value
    coeffs = [int(c) for c in (v.poly.all_coeffs() if isinstance(v, sp.CRootOf) else
                               sp.Poly(sp.minimal_polynomial(v, sp.Dummy("x")))
                               .clear_denoms()[1].all_coeffs())]
    lo, hi = r.tight or (r.lo, r.hi)
    return refine_interval(coeffs, lo, hi, _BITS + 8)


def _nice_end(x: Fraction, up: bool) -> Fraction:
    """x rounded outward to two significant decimal digits (a readable window end)."""
    if x == 0:
        return x
    e = math.floor(math.log10(abs(float(x)))) - 1
    step = Fraction(10) ** e
    k = x / step
    k = math.ceil(k) if up else math.floor(k)
    return k * step


def auto_window(all_lines: list[list[PidLine]], kind: str) -> tuple:
    """A window that holds every vertex of the arrangement (PID) or every boundary point,
    with a quarter of the span around it."""
    pts = []
    for lines in all_lines:
        L = [ln.coeffs for ln in lines]
        if kind == "PID":
            for i in range(len(L)):
                a1, b1, c1 = L[i]
                pts.append((-c1 / a1, Fraction(0)) if a1 else (Fraction(0), -c1 / b1))
                for j in range(i):
                    a2, b2, c2 = L[j]
                    det = a1 * b2 - a2 * b1
                    if det:
                        pts.append(((b1 * c2 - b2 * c1) / det, (a2 * c1 - a1 * c2) / det))
        else:
            pts += [(-c / (a or b),) for a, b, c in L]
    dims = 2 if kind == "PID" else 1
    return tuple(padded_range([p[d] for p in pts] + [Fraction(0)]) for d in range(dims))


def padded_range(vals: list[Fraction]) -> tuple[Fraction, Fraction]:
    """(lo, hi) holding the values with a quarter of their span (1 when they coincide)
    on each side, rounded outward to readable ends."""
    lo, hi = min(vals), max(vals)
    pad = (hi - lo) / 4 if hi > lo else Fraction(1)
    return _nice_end(lo - pad, False), _nice_end(hi + pad, True)


def slice_at(data: PidPlant, kp: Fraction, lines: list[PidLine], always: str | None,
           window: tuple) -> PidSlice:
    q = sp.Rational(kp.numerator, kp.denominator)
    if always:
        return PidSlice(q, tuple(lines), (), (), 0, always)
    zero = Fraction(0)
    if data.kind == "PID":
        L = [ln.coeffs for ln in lines]
        polys, unresolved = [], 0
        for cell in cells(L, window):
            p = interior_point(cell, L, _MARGIN)
            if p is None:
                unresolved += 1
                continue
            try:
                inert = data.inertia(kp, p[0], p[1])
            except PrecisionError:
                unresolved += 1
                continue
            if _is_stable(inert):
                polys.append(_polygon(cell, p, inert))
        return PidSlice(q, tuple(lines), tuple(polys), (), unresolved, None)
    lo, hi = window[0]
    points = sorted({-c / (a or b) for a, b, c in (ln.coeffs for ln in lines)})
    points = [t for t in points if lo < t < hi]
    ends = [lo, *points, hi]
    pieces, unresolved = [], 0
    for left, right in zip(ends, ends[1:], strict=False):
        t = simplest_between(left, right)
        ki, kd = (t, zero) if data.kind == "PI" else (zero, t)
        try:
            inert = data.inertia(kp, ki, kd)
        except PrecisionError:
            unresolved += 1
            continue
        if _is_stable(inert):
            pieces.append((left, right, t, inert))
    return PidSlice(q, tuple(lines), (), tuple(pieces), unresolved, None)


def _polygon(cell: Cell, sample, inert: Inertia) -> PidPolygon:
    pairs = tuple(cell.vertex_lines(k) for k in range(len(cell.vertices)))
    return PidPolygon(cell.vertices, pairs, sample, inert, any(e < 0 for e in cell.edges))


