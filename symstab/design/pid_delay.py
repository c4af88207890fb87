r"""PID slices of a plant with a delay, N(s)/D(s)·e^{−Ls}: the same lines, infinitely many.

With δ(s) = A0(s) + (kp A1 + ki B + kd C)(s) e^{−Ls} (A0 = sD for PI/PID, D for PD),
e^{Ls}δ(s) at s = iω times conj N(iω) is e^{iωL}·A0 N̄ + (kp A1 + ki B + kd C) N̄: the gains
part ways as for a rational plant, but the kp-only part

    F(ω) = Im[e^{iωL} A0(iω) N̄(iω)] + kp Im[A1 N̄]     (Re[…] for PD)

is transcendental, with infinitely many real roots.  Only finitely many of their lines
meet a bounded window: at a root |c(ω)| = ω·sqrt(|D/N|² − kp²), which outgrows
max|ki| + max|kd|·ω² beyond a frequency Ω computed exactly (relative degree ≥ 2 for PID
and PD, ≥ 1 for PI: a retarded closed loop; relative degree 1 with PID or PD gives a
neutral loop, whose difference operator 1 + kd(n_m/d_n)e^{−Ls} is strongly stable for
|kd| < |d_n/n_m| — on such a kd window the same Ω exists and every certified count holds).
The roots of F on [0, Ω] are isolated with interval arithmetic (a sign change with a
derivative enclosure free of 0: exactly one root); each cell of the window is decided by
the certified right-half-plane count of the quasi-polynomial at a rational interior point
(the argument engine).
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import sympy as sp

from ..errors import InputError, PrecisionError
from ..exact.realroots import bisect_sign, real_roots
from ..frequency.axis import certified_right, quasi_count
from ..input.limits import MAX_PID_LINES
from ..input.models import as_fraction
from ..numeric.intervals import backend
from ..results import Inertia
from .pid_slices import PidLine, PidPlant, axis_parts, round_bits

__all__ = ["DelayedPidPlant"]

_MAX_PIECES = 200000


def _coeffs_low(p: sp.Poly) -> list[Fraction]:
    return [as_fraction(c) for c in reversed(p.all_coeffs())] if not p.is_zero else [
        Fraction(0)]


def _horner(coeffs_low: list, x):
    """Horner in mpmath (the lines' positions, not the verdicts)."""
    out = mpmath.mpf(0)
    for c in reversed(coeffs_low):
        out = out * x + _num(c)
    return out


def _num(c) -> mpmath.mpf:
    c = Fraction(c)
    return mpmath.mpf(c.numerator) / c.denominator


def _to_fraction(x: mpmath.mpf) -> Fraction:
    """The exact binary value of an mpf."""
    sign, man, exp, _ = x._mpf_
    value = Fraction(int(man)) * Fraction(2) ** int(exp) if man else Fraction(0)
    return -value if sign else value


class DelayedPidPlant(PidPlant):
    """The polynomials of a plant with a delay, the window of the gains (needed: it
    bounds the frequencies that matter) and the certified decisions."""

    def __init__(self, tf, kind: str, window: tuple) -> None:
        super().__init__(tf, kind)
        self.L = as_fraction(tf.delay)
        self.window = window
        n, m = self.D.degree(), self.N.degree()
        if n - m < 1:
            raise InputError(
                f"a {kind} loop around a delayed plant of relative degree {n - m} is of "
                "neutral type with the difference operator set by kp: relative degree "
                ">= 1 is needed here", value=tf.as_expr())
        if n - m == 1 and kind != "PI":
            # neutral: δ = A0 + kd·C·e^{−Ls} + …, deg C = deg A0, b = kd·n_m/d_n; strongly
            # stable (the chains of roots left of the axis) iff |kd| < |d_n/n_m|
            limit = abs(as_fraction(self.D.LC()) / as_fraction(self.N.LC()))
            top = max(abs(Fraction(v)) for v in window[-1])
            if top >= limit:
                raise InputError(
                    f"a {kind} loop around a delayed plant of relative degree 1 is neutral: "
                    f"kd·N(s)e^(-Ls) has the degree of s·D(s), and the difference operator "
                    f"1 + kd·{float(1 / limit):g}·e^(-Ls) is strongly stable only for |kd| < "
                    f"{float(limit):g} (beyond it the loop is unstable for every kp, ki, or "
                    f"not exponentially stable at equality); keep the kd window inside it "
                    f"(it reaches |kd| = {float(top):g})", value=window)
        w = self.w
        if real_roots(self.Q.clear_denoms()[1].set_domain(sp.ZZ)):
            raise InputError("the plant has zeros on the imaginary axis: not handled for "
                             "plants with a delay", value=tf.as_expr())
        self.ints = {}
        divide = kind != "PD"  # F has the factor ω for PI/PID (A0 = sD): divide it out
        for name, poly in (("Z0r", self.Z0[0]), ("Z0i", self.Z0[1]),
                           ("Z1f", self.Z1[self.fixed]), ("Z1o", self.Z1[self.other]),
                           ("Bo", self.GB[self.other]), ("Co", self.GC[self.other]),
                           ("Q", self.Q)):
            self.ints[name] = _coeffs_low(poly)
        if divide:
            for name in ("Z0r", "Z0i", "Z1f"):
                p = sp.Poly(list(reversed(self.ints[name])) or [0], w)
                q, r = sp.div(p, sp.Poly(w, w))
                assert r.is_zero
                self.ints[name + "/w"] = _coeffs_low(q)
        self.divide = divide

    # -- the kp-only part and its roots (certified, in the engines' ball backend) -------
    def _parts(self, B, derivative: bool = False):
        """Z0r, Z0i, Z1 (divided by ω for PI/PID) as ball polynomials, or their
        derivatives."""
        suffix = "/w" if self.divide else ""
        out = []
        for name in ("Z0r", "Z0i", "Z1f"):
            c = self.ints[name + suffix]
            if derivative:
                c = [k * v for k, v in enumerate(c)][1:] or [Fraction(0)]
            out.append(B.poly(c))
        return out

    def _F(self, B, polys, kp, x):
        """F(ω)/ω (PI/PID) or F(ω) (PD) on the ball x."""
        Zr, Zi, Z1 = (B.peval(p, x) for p in polys)
        L = B.num(self.L)
        c, s = B.cos(x * L), B.sin(x * L)
        if self.fixed == 1:
            return Zr * s + Zi * c + kp * Z1
        return Zr * c - Zi * s + kp * Z1

    def _dF(self, B, polys, dpolys, kp, x):
        zr, zi, _ = (B.peval(p, x) for p in polys)
        dzr, dzi, dz1 = (B.peval(p, x) for p in dpolys)
        L = B.num(self.L)
        c, s = B.cos(x * L), B.sin(x * L)
        if self.fixed == 1:  # (Zr s + Zi c)' = Zr' s + Zr L c + Zi' c − Zi L s
            return dzr * s + zr * L * c + dzi * c - zi * L * s + kp * dz1
        return dzr * c - zr * L * s - dzi * s - zi * L * c + kp * dz1

    def omega_max(self, kp: Fraction) -> Fraction:
        """Beyond this frequency no root's line meets the window (exact bound)."""
        w = self.w
        Ki = max(abs(v) for v in self.window[0]) if self.kind != "PD" else Fraction(0)
        Kd = max(abs(v) for v in self.window[-1]) if self.kind != "PI" else Fraction(0)
        q = sp.Rational(kp.numerator, kp.denominator)
        D2 = sum((p**2 for p in axis_parts(self.D, w)), sp.Poly(0, w, domain=sp.QQ))
        Ki_, Kd_ = sp.Rational(Ki.numerator, Ki.denominator), sp.Rational(
            Kd.numerator, Kd.denominator)
        if self.kind == "PD":  # |kd| = |Im(...)|/(ω Q) at a root: ω² Kd² vs |D/N|² − kp²
            H = D2 - q**2 * self.Q - sp.Poly(Kd_**2 * w**2, w) * self.Q
        else:
            H = sp.Poly(w**2, w) * (D2 - q**2 * self.Q) - \
                sp.Poly((Ki_ + Kd_ * w**2) ** 2, w) * self.Q
        if H.LC() <= 0:  # pragma: no cover - excluded by the relative degree
            raise InputError("no frequency bound for this window", value=self.window)
        roots = real_roots(H.clear_denoms()[1].set_domain(sp.ZZ))
        top = max([r.hi for r in roots] + [Fraction(1)])
        return Fraction(int(top) + 1)

    def roots(self, kp: Fraction) -> list[tuple[Fraction, Fraction]]:
        """Isolating intervals of the roots of F on [0, Ω] (certified: each holds exactly
        one root — a sign change and a derivative enclosure free of 0)."""
        top = self.omega_max(kp)
        expected = top * self.L / 3 + self.D.degree() + 2  # the roots come about π/L apart
        if expected > MAX_PID_LINES:
            raise InputError(f"the window needs the boundary lines up to ω = {float(top):.4g}, "
                             f"about {float(expected):.3g} of them (limit MAX_PID_LINES = "
                             f"{MAX_PID_LINES}): narrow the window (bounds=)", value=kp)
        out = []
        stack = [(Fraction(0), top)]
        pieces = 0
        with backend(120) as B:
            polys, dpolys, k = self._parts(B), self._parts(B, True), B.num(kp)

            def sign(a: Fraction) -> int:
                return B.sign(self._F(B, polys, k, B.num(a)))
            if sign(Fraction(0)) == 0:
                raise PrecisionError("F(0) = 0 at this kp: a closed-loop root at s = 0 for "
                                     "every gain, or a tangency at ω = 0", value=kp)
            while stack:
                a, b = stack.pop()
                pieces += 1
                if pieces > _MAX_PIECES:
                    raise PrecisionError("the roots of the kp part could not be isolated "
                                         "(a double root?)", value=kp)
                x = B.hull(a, b)
                if B.sign(self._F(B, polys, k, x)):
                    continue
                if B.sign(self._dF(B, polys, dpolys, k, x)):
                    sa, sb = sign(a), sign(b)
                    if sa and sb:
                        if sa != sb:
                            out.append((a, b))
                        continue
                if b - a < top / 2**60:
                    raise PrecisionError("a double (tangential) root of the kp part: the "
                                         "slice is at a boundary of the kp range", value=kp)
                m = a + (b - a) * Fraction(1021, 2048)  # off-centre: never hit a root twice
                stack += [(m, b), (a, m)]
        out.sort()
        return out

    def boundary(self, kp: Fraction) -> tuple[list[PidLine], str | None]:
        lines = []
        if self.kind != "PD" and self.N.eval(0) != 0:
            lines.append(PidLine(sp.Integer(0), (Fraction(1), Fraction(0), Fraction(0))))
        with mpmath.workprec(200):
            for a, b in self.roots(kp):
                a, b = self._refine(kp, a, b)
                om = (a + b) / 2
                x = mpmath.mpf(om.numerator) / om.denominator
                L = _num(self.L)
                c, s = mpmath.cos(x * L), mpmath.sin(x * L)
                Zr, Zi = (_horner(self.ints[k], x) for k in ("Z0r", "Z0i"))
                other = Zr * c - Zi * s if self.other == 0 else Zr * s + Zi * c
                Q = _horner(self.ints["Q"], x)
                Zo = other + _num(kp) * _horner(self.ints["Z1o"], x)
                coeffs = tuple(round_bits(_to_fraction(v / Q)) for v in
                               (_horner(self.ints["Bo"], x), _horner(self.ints["Co"], x), Zo))
                lines.append(PidLine(sp.Rational(om.numerator, om.denominator), coeffs))
        return lines, None

    def _refine(self, kp, a: Fraction, b: Fraction) -> tuple[Fraction, Fraction]:
        with backend(160) as B:
            polys, k = self._parts(B), B.num(kp)

            def sign(x: Fraction) -> int:
                return B.sign(self._F(B, polys, k, B.num(x)))
            return bisect_sign(sign, a, b, Fraction(1, 2**90) * max(1, b))

    def inertia(self, kp: Fraction, ki: Fraction, kd: Fraction) -> Inertia | None:
        P0 = [as_fraction(c) for c in self.A0.all_coeffs()]
        q = sp.Rational(kp.numerator, kp.denominator)
        P1p = self.A1 * q + self.B * sp.Rational(ki.numerator, ki.denominator) + \
            self.C * sp.Rational(kd.numerator, kd.denominator)
        if P1p.is_zero:
            inert = super().inertia(Fraction(0), Fraction(0), Fraction(0))
            return inert
        P1 = [as_fraction(c) for c in P1p.all_coeffs()]
        n = len(P0) - 1
        if P0[-1] + P1[-1] == 0:
            return None  # a root at s = 0: not asymptotically stable
        cert, _ = quasi_count(P0, [(P1, self.L)], None)
        right = certified_right(cert, n, (kp, ki, kd))
        return Inertia(n - right, 0, right)
