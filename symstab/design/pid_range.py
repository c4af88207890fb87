"""The kp range of a PID design.

The frequencies of a slice are the roots of P + kp Q (P = Re(D conj N), Q = |N|²); their
number changes only where kp = −P/Q has a critical value (a real root of P'Q − PQ', or
ω = 0, ∞) and where the degree of δ drops; inside those intervals a stabilising polygon
appears or vanishes only where boundary lines meet three at a point (:func:`kp_events`,
by subresultants and resultants).  Between consecutive breakpoints one exact slice decides:
every end is an exact algebraic number.  Beyond the elimination's reach (closed-loop degree
> 9) the intervals are probed and their ends bisected to brackets, flagged.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import sympy as sp

from ..exact.algebraic import distinct_sorted, ratio_roots
from ..exact.realroots import (
    RealRoot,
    real_roots,
    refine_interval,
    simplest_between,
)
from ..exact.subresultants import psc, resultant
from ..input.models import as_fraction
from ..input.numbers import coerce_number
from .pid_slices import PidPlant, auto_window, boundary_lines, slice_at

__all__ = ["KpInterval", "critical_roots", "kp_critical", "kp_events", "kp_range"]

_P, _I, _D = sp.symbols("k_p k_i k_d")
#: elimination only up to this closed-loop degree (beyond it: brackets by bisection)
EVENTS_UP_TO = 9

@dataclass(frozen=True)
class KpInterval:
    """An open interval of kp with a non-empty stabilising set.  ``lo``/``hi`` are exact
    (sympy; ±oo when unbounded) when ``exact_lo``/``exact_hi`` — always, up to closed-loop
    degree 9; otherwise the end lies in the bracket ``lo_bracket``/``hi_bracket``
    (bisection to 2^-30 of the scale)."""

    lo: Any
    hi: Any
    exact_lo: bool = True
    exact_hi: bool = True
    lo_bracket: tuple | None = None
    hi_bracket: tuple | None = None

    def __contains__(self, kp: object) -> bool:
        x = float(coerce_number(kp)[0])
        return float(self.lo) < x < float(self.hi)

    def __str__(self) -> str:
        def end(v, exact, br):
            if exact:
                return sp.sstr(v) if v.is_Rational or v.is_infinite else f"{float(v):.12g}"
            return f"[{float(br[0]):.10g}, {float(br[1]):.10g}]"
        return f"({end(self.lo, self.exact_lo, self.lo_bracket)}, " \
               f"{end(self.hi, self.exact_hi, self.hi_bracket)})"


def kp_critical(data: PidPlant) -> list[sp.Expr]:
    """The kp where the frequencies of a slice change in number (exact, ascending)."""
    return [r.value for r in critical_roots(data)]


def critical_roots(data: PidPlant) -> list[RealRoot]:
    """:func:`kp_critical` as exact real roots with isolating intervals, ascending.

    The critical values of kp(ω) = −P(ω)/Z(ω) (P, Z made coprime): at the real roots
    ω > 0 of W = P′Z − PZ′ where Z ≠ 0 — W with every factor it shares with Z divided
    out, exactly — each value a root of Res_ω(W, P + kZ) picked out by interval
    evaluation (:func:`~symstab.exact.realroots.ratio_roots`); then ω = 0, ω → ∞ and the
    degree drop of δ."""
    f = data.fixed
    P, Z = data.Z0[f], data.Z1[f]
    out: list[RealRoot] = []
    if not Z.is_zero:
        g = sp.gcd(P, Z)
        P, Z = sp.quo(P, g), sp.quo(Z, g)
        W = P.diff(data.w) * Z - P * Z.diff(data.w)
        while W.degree() > 0:  # the roots of W where Z vanishes are not critical values
            c = sp.gcd(W, Z)
            if c.degree() <= 0:
                break
            W = sp.quo(W, c)
        if W.degree() > 0:
            Wz = W.clear_denoms()[1].set_domain(sp.ZZ).sqf_part()
            coeffs = [int(c) for c in Wz.all_coeffs()]
            while coeffs[-1] == 0:  # ω = 0 is no frequency of a slice's change here
                coeffs.pop()
            Wz = sp.Poly(coeffs, data.w)
            roots = []
            for r in real_roots(Wz) if Wz.degree() > 0 else []:
                bits = 8
                while r.lo < 0 < r.hi:  # decide the sign: 0 is not a root
                    r = r.narrowed(*refine_interval(coeffs, r.lo, r.hi, bits))
                    bits *= 2
                if r.lo > 0 or r.hi > 0:
                    roots.append(r)
            out += ratio_roots(coeffs, roots, [-c for c in P.all_coeffs()], Z.all_coeffs())
        if Z.eval(0) != 0:
            out.append(_rational_root(-P.eval(0) / Z.eval(0)))
        if P.degree() <= Z.degree():
            out.append(_rational_root(-P.coeff_monomial(data.w**Z.degree()) / Z.LC()))
    top = max(data.A0.degree(), data.A1.degree(), data.B.degree(), data.C.degree())
    coeff = [p.coeff_monomial(data.s**top) if not p.is_zero else 0
             for p in (data.A0, data.A1, data.B, data.C)]
    if coeff[2] == 0 and coeff[3] == 0 and coeff[1] != 0:
        out.append(_rational_root(sp.Rational(-coeff[0] / coeff[1])))
    return distinct_sorted(out)


def _rational_root(v) -> RealRoot:
    q = as_fraction(sp.Rational(v))
    return RealRoot(sp.Rational(v), q, q)


def _nonempty(data: PidPlant, kp: Fraction) -> bool:
    lines, always = boundary_lines(data, kp)
    if always:
        return False
    return not slice_at(data, kp, lines, None, auto_window([lines], data.kind)).empty


def _probes(lo: Fraction | None, hi: Fraction | None) -> list[Fraction]:
    """Probe points of a structural interval, the first and last within 2^-30 of its
    finite ends (so that an end is called exact only when the set reaches it)."""
    if lo is None and hi is None:
        return [Fraction(-8), Fraction(-1), Fraction(0), Fraction(1), Fraction(8)]
    if lo is None or hi is None:
        end = hi if lo is None else lo
        s = max(Fraction(1), abs(end))
        sign = -1 if lo is None else 1
        near = end + sign * s / 2**30
        return sorted([near, *(end + sign * s * t for t in (Fraction(1, 8), Fraction(1),
                                                            Fraction(8)))])
    eps = (hi - lo) / 2**30
    return [lo + eps, *(simplest_between(lo + (hi - lo) * a, lo + (hi - lo) * b)
                        for a, b in ((Fraction(1, 16), Fraction(1, 8)),
                                     (Fraction(7, 16), Fraction(9, 16)),
                                     (Fraction(7, 8), Fraction(15, 16)))), hi - eps]


def _bisect(data: PidPlant, a: Fraction, b: Fraction, good_a: bool) -> tuple[Fraction, Fraction]:
    eps = max(Fraction(1), abs(a), abs(b)) / 2**30
    while b - a > eps:
        m = simplest_between(a + (b - a) / 4, b - (b - a) / 4)
        if _nonempty(data, m) == good_a:
            a = m
        else:
            b = m
    return a, b


def _even_odd(coeffs: list) -> tuple[list, list]:
    """δ(s) = E(s²) + s·O(s²): the coefficient lists of E and O (highest first)."""
    low = list(reversed(coeffs))
    E = list(reversed(low[0::2])) or [0]
    O = list(reversed(low[1::2])) or [0]
    return E, O


def _trim(c: list) -> list:
    while len(c) > 1 and sp.expand(c[0]) == 0:
        c = c[1:]
    return c


def kp_events(data: PidPlant) -> list[sp.Poly]:
    """Polynomials in kp whose real roots hold every kp where a stabilising polygon
    (interval) can appear or vanish inside a structural interval: boundary lines meeting
    three at a point (two points meeting, for PI/PD).  At such a point δ has the roots of
    the lines at once: s = 0 (ki = 0, the line ω = 0), the degree drop, or two (three)
    pairs ±iω — E and O of δ = E(s²) + sO(s²) share a factor of that degree, i.e. the
    principal subresultant coefficients psc_0 … vanish.  Each case eliminates the free
    gains by resultants; extraneous roots only add probes.
    """
    gains = {"PID": (_I, _D), "PI": (_I,), "PD": (_D,)}[data.kind]
    d = data.A0.as_expr() + _P * data.A1.as_expr() + _I * data.B.as_expr() + \
        _D * data.C.as_expr()
    delta = sp.Poly(d, data.s)
    coeffs = [sp.expand(c) for c in delta.all_coeffs()]
    if len(coeffs) - 1 > EVENTS_UP_TO:
        raise OverflowError("closed loop of high degree: no elimination")
    # the degree-drop line, when the top coefficient is affine in the free gains
    top = coeffs[0]
    drop = None
    free = [g for g in gains if top.has(g)]
    if free:
        drop = {free[-1]: sp.solve(top, free[-1])[0]}
    cases = []  # (substitution, number of pairs, remaining free gains)
    lines_needed = 3 if data.kind == "PID" else 2
    zero_line = data.kind != "PD" and data.N.eval(0) != 0
    for use_zero in ((False, True) if zero_line else (False,)):
        for use_drop in ((False, True) if drop else (False,)):
            sub = {}
            if use_zero:
                sub[_I] = 0
            if use_drop:
                sub.update(drop)
            pairs = lines_needed - use_zero - use_drop
            rest = [g for g in gains if g not in sub]
            if pairs >= 1 and len(rest) == pairs - 1:
                cases.append((sub, pairs, rest))
    out = []
    for sub, pairs, rest in cases:
        c = _trim([sp.expand(x.subs(sub)) for x in coeffs])
        E, O = _even_odd(c)
        if min(len(E), len(O)) - 1 < pairs:
            continue
        eqs = [sp.expand(psc(E, O, j)) for j in range(pairs)]
        eqs = [e for e in eqs if e != 0]
        if not eqs:
            continue
        for g in rest:  # eliminate the free gains one by one
            nxt = []
            for e1, e2 in zip(eqs, eqs[1:], strict=False):
                r = resultant(e1, e2, g) if e1.has(g) and e2.has(g) else \
                    (e1 if not e1.has(g) else e2)
                r = sp.expand(r)
                if r == 0:  # a common factor: a curve of events, not finitely many
                    raise OverflowError("degenerate elimination")
                nxt.append(r)
            eqs = nxt
        for e in eqs:
            if not e.free_symbols <= {_P}:  # pragma: no cover - every gain eliminated
                raise OverflowError("elimination left a gain")
            if e.has(_P):
                out.append(sp.Poly(e, _P))
    return out


def _candidates(data: PidPlant) -> list[RealRoot] | None:
    """Exact real roots of every event polynomial and the structural critical values'
    polynomials, ascending and distinct; None when elimination is out of reach."""
    try:
        polys = kp_events(data)
    except OverflowError:
        return None
    prod = sp.Poly(1, _P)
    for p in polys:
        prod *= p.clear_denoms()[1].primitive()[1]
    if prod.degree() <= 0:
        return []
    sqf = prod.sqf_part().set_domain(sp.ZZ)
    coeffs = [int(c) for c in sqf.all_coeffs()]
    out = []
    for r in real_roots(sqf):  # tight intervals: breakpoints from other sources separate
        lo, hi = refine_interval(coeffs, r.lo, r.hi, 120)
        out.append(RealRoot(r.value, lo, hi))
    return out


def kp_range(data: PidPlant) -> tuple[KpInterval, ...]:
    """The kp with a non-empty stabilising set: open intervals between exact breakpoints
    (structural critical values and the events of :func:`kp_events`), each decided by one
    exact slice; by probes and bisection when elimination is out of reach."""
    crit = critical_roots(data)
    events = _candidates(data)
    if events is None:
        return _kp_range_probed(data, crit)
    points: list[tuple[Fraction, Fraction, Any]] = []  # isolating (lo, hi), exact value
    for c in crit:
        tight = c.refined(120)
        points.append((tight.lo, tight.hi, c))
    points += [(r.lo, r.hi, r) for r in events]
    points.sort(key=lambda t: (t[0] + t[1]) / 2)
    merged_pts: list = []
    for lo, hi, v in points:  # the same number from two sources: one breakpoint
        if merged_pts and lo <= merged_pts[-1][1]:
            a, b, w = merged_pts[-1]
            if _same(v, w):
                merged_pts[-1] = (max(a, lo), min(b, hi), w)
                continue
            return _kp_range_probed(data, crit)  # overlapping, undecided: the safe path
        merged_pts.append((lo, hi, v))
    ends = [None] + merged_pts + [None]
    pieces = []
    for left, right in zip(ends, ends[1:], strict=False):
        a = left[1] if left else None
        b = right[0] if right else None
        probe = simplest_between(a, b)
        if _nonempty(data, probe):
            lo = _exact(left, -sp.oo)
            hi = _exact(right, sp.oo)
            if pieces and pieces[-1][1] is left and _across(data, left):
                pieces[-1] = (pieces[-1][0], right, pieces[-1][2], hi)
            else:
                pieces.append((left, right, lo, hi))
    return tuple(KpInterval(lo, hi) for _, _, lo, hi in pieces)


def _same(v: RealRoot, w: RealRoot) -> bool:
    """Exact: both are canonical (a rational, a radical or the CRootOf of an irreducible
    integer polynomial), so equal numbers are equal objects."""
    return bool(v.value == w.value)


def _exact(point, inf):
    if point is None:
        return inf
    return point[2].value


def _across(data: PidPlant, point) -> bool:
    """Whether the slice at a breakpoint between two non-empty intervals is non-empty
    itself: exact when the breakpoint is rational; at an irrational one, the stable
    measure (area or length, exact) of slices at 2^-40 and 2^-50 of the scale on both
    sides: a piece that shrinks with the distance is one that vanishes at the breakpoint
    (then the intervals stay apart)."""
    lo, hi, v = point
    if lo == hi:
        return _nonempty(data, lo)
    c = (lo + hi) / 2
    scale = max(Fraction(1), abs(c))
    for side in (1, -1):
        near, nearer = (_measure(data, c + side * scale / 2**k) for k in (40, 50))
        if near == 0 or nearer < near / 16:
            return False
    return True


def _measure(data: PidPlant, kp: Fraction) -> Fraction:
    lines, always = boundary_lines(data, kp)
    if always:
        return Fraction(0)
    sl = slice_at(data, kp, lines, None, auto_window([lines], data.kind))
    return sum((p.area for p in sl.polygons), Fraction(0)) + \
        sum((b - a for a, b, _, _ in sl.intervals), Fraction(0))


def _kp_range_probed(data: PidPlant, roots: list[RealRoot]) -> tuple[KpInterval, ...]:
    """The kp range without the event polynomials: each structural interval probed, a
    change between probes bisected to a bracket (flagged), the structural ends exact."""
    approx = [(t.lo + t.hi) / 2 for t in (r.refined(130) for r in roots)]
    crit = [r.value for r in roots]
    ends: list = [None, *approx, None]
    exact_ends: list = [-sp.oo, *crit, sp.oo]
    pieces = []  # (lo, hi, exact_lo, exact_hi, bracket_lo, bracket_hi)
    for i in range(len(ends) - 1):
        lo, hi = ends[i], ends[i + 1]
        probes = _probes(lo, hi)
        good = [_nonempty(data, p) for p in probes]
        start = None  # (value, exact, bracket)
        if good[0]:
            start = (exact_ends[i], True, None)
        for k in range(1, len(probes)):
            if good[k] != good[k - 1]:
                a, b = _bisect(data, probes[k - 1], probes[k], good[k - 1])
                if good[k]:
                    start = (sp.Rational(a.numerator, a.denominator), False, (a, b))
                else:
                    pieces.append((*start[:2], start[2],
                                   sp.Rational(b.numerator, b.denominator), False, (a, b)))
                    start = None
        if start is not None:
            pieces.append((*start[:2], start[2], exact_ends[i + 1], True, None))
    merged: list[list] = []
    for lo, elo, blo, hi, ehi, bhi in pieces:
        if merged and merged[-1][3] == lo and merged[-1][4] and elo and \
                _nonempty(data, approx[crit.index(lo)] if lo in crit else Fraction(0)):
            merged[-1][3:6] = [hi, ehi, bhi]
        else:
            merged.append([lo, elo, blo, hi, ehi, bhi])
    return tuple(KpInterval(m[0], m[3], m[1], m[4], m[2], m[5]) for m in merged)


