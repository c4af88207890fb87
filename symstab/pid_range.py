"""The kp range of a PID design.

The frequencies of a slice are the roots of P + kp Q (P = Re(D conj N), Q = |N|²); their
number changes only where kp = −P/Q has a critical value (a real root of P'Q − PQ', or
ω = 0, ∞) and where the degree of δ drops — exact algebraic numbers.  Between them the
slice is probed; a structural interval whose probes disagree is bisected to a bracket.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import sympy as sp

from .exact.realroots import real_roots, simplest_between
from .models import as_fraction
from .numbers import coerce_number
from .pid_slices import PidPlant, auto_window, boundary_lines, slice_at

__all__ = ["KpInterval", "kp_critical", "kp_range"]

@dataclass(frozen=True)
class KpInterval:
    """An open interval of kp with a non-empty stabilising set.  ``lo``/``hi`` are exact
    (sympy; ±oo when unbounded) when ``exact_lo``/``exact_hi``; otherwise the end lies in
    the bracket ``lo_bracket``/``hi_bracket`` (bisection to 2^-30 of the scale)."""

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
    f = data.fixed
    P, Z = data.Z0[f], data.Z1[f]
    out = []
    if not Z.is_zero:
        g = sp.gcd(P, Z)
        P, Z = sp.quo(P, g), sp.quo(Z, g)
        W = P.diff(data.w) * Z - P * Z.diff(data.w)
        if W.degree() > 0:
            for r in real_roots(W.clear_denoms()[1].set_domain(sp.ZZ)):
                if r.hi < 0 or r.is_zero:
                    continue
                z = Z.as_expr().subs(data.w, r.value)
                if sp.simplify(z) == 0:
                    continue
                out.append(sp.nsimplify(-P.as_expr().subs(data.w, r.value) / z)
                           if r.value.is_Rational else -P.as_expr().subs(data.w, r.value) / z)
        if Z.eval(0) != 0:
            out.append(-P.eval(0) / Z.eval(0))
        if P.degree() <= Z.degree():
            out.append(-P.coeff_monomial(data.w**Z.degree()) / Z.LC())
    top = max(data.A0.degree(), data.A1.degree(), data.B.degree(), data.C.degree())
    coeff = [p.coeff_monomial(data.s**top) if not p.is_zero else 0
             for p in (data.A0, data.A1, data.B, data.C)]
    if coeff[2] == 0 and coeff[3] == 0 and coeff[1] != 0:
        out.append(-coeff[0] / coeff[1])
    unique: list[sp.Expr] = []
    for v in sorted(out, key=lambda v: float(sp.N(v, 30))):
        if not unique or abs(float(sp.N(v - unique[-1], 30))) > 1e-25:
            unique.append(v)
    return unique


def _nonempty(data: PidPlant, kp: Fraction) -> bool:
    lines, always = boundary_lines(data, kp)
    if always:
        return False
    return not slice_at(data, kp, lines, None, auto_window([lines], data.kind)).empty


def _probes(lo: Fraction | None, hi: Fraction | None) -> list[Fraction]:
    if lo is None and hi is None:
        return [Fraction(-8), Fraction(-1), Fraction(0), Fraction(1), Fraction(8)]
    if lo is None or hi is None:
        end = hi if lo is None else lo
        s = max(Fraction(1), abs(end))
        sign = -1 if lo is None else 1
        return sorted(end + sign * s * t for t in (Fraction(1, 8), Fraction(1), Fraction(8)))
    return [simplest_between(lo + (hi - lo) * a, lo + (hi - lo) * b)
            for a, b in ((Fraction(1, 16), Fraction(1, 8)), (Fraction(7, 16), Fraction(9, 16)),
                         (Fraction(7, 8), Fraction(15, 16)))]


def _bisect(data: PidPlant, a: Fraction, b: Fraction, good_a: bool) -> tuple[Fraction, Fraction]:
    eps = max(Fraction(1), abs(a), abs(b)) / 2**30
    while b - a > eps:
        m = simplest_between(a + (b - a) / 4, b - (b - a) / 4)
        if _nonempty(data, m) == good_a:
            a = m
        else:
            b = m
    return a, b


def kp_range(data: PidPlant) -> tuple[KpInterval, ...]:
    crit = kp_critical(data)
    approx = [Fraction(sp.Rational(sp.N(c, 40))) if not c.is_Rational else as_fraction(c)
              for c in crit]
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


