"""Stability as a function of the delay (P7–P8): f(λ) = P(λ) + Q(λ)e^{−λτ}.

Roots cross the imaginary axis only at frequencies where |P(iω)| = |Q(iω)|: the
positive roots of F(ω) = |P(iω)|² − |Q(iω)|², a real polynomial in ω², isolated
exactly.  At such ω_k, e^{−iω_kτ} = −P(iω_k)/Q(iω_k) fixes θ_k ∈ [0, 2π) and the
critical delays τ_{k,m} = (θ_k + 2πm)/ω_k; the crossing direction is
sign Re dλ/dτ = sign F'(ω_k) (Cooke–van den Driessche), the same for every m.  Starting
from the exact count of the delay-free P + Q at τ = 0+ (no root comes from infinity for
a retarded equation), the count changes by ±2 at each critical delay; every interval's
count is then confirmed by the certified Mikhailov count at an interior point.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import Any

import sympy as sp

from .axis import abs2, certified_right, integer_poly, qpoly, quasi_count
from .errors import InputError, PrecisionError
from .exact.cauchy import inertia_of_coefficients
from .exact.realroots import real_roots, refine_interval, sign_at, simplest_between
from .frequency import mikhailov, roots_right_of
from .limits import (
    MAX_INTERVALS,
    MAX_ROOTS,
    MAX_ROOTS_DEGREE,
    check_count,
    check_digits,
    check_dps,
    check_positive_real,
    check_real,
)
from .numeric.argument import axis_parts
from .numeric.intervals import backend
from .numeric.spectral import spectral_roots
from .parse import as_quasi_polynomial, as_symbol
from .results import Rendered

__all__ = ["delay_intervals", "delay_margin", "DelayIntervals", "Crossing", "CrossingFrequency",
           "crossing_frequencies", "critical_delays", "roots", "Roots",
           "spectral_abscissa"]


class CrossingFrequency:
    """A crossing frequency ω_k > 0 of P + Q e^{−λτ}: a simple root of the integer
    polynomial F(ω) = |P(iω)|² − |Q(iω)|² with a rational isolating interval; the angle
    θ_k ∈ [0, 2π) with e^{−iθ_k} = −P(iω_k)/Q(iω_k), as certified float bounds; and the
    crossing direction sign F'(ω_k).

    The exact ω (a ``CRootOf``) and θ (an ``atan2`` of algebraic numbers) are sympy
    expressions built on first use, never on the hot path."""

    def __init__(self, root, F: sp.Poly, P: list[Fraction], Q: list[Fraction],
                 theta: tuple[float, float], omega: tuple[float, float], direction: int):
        self.root = root
        self.F = F
        self._P, self._Q = P, Q
        self.theta_bounds = theta
        self.omega_bounds = omega
        self.direction = direction

    @cached_property
    def omega(self) -> sp.Expr:
        """ω_k exactly (Rational, radical or CRootOf)."""
        return self.root.value

    @cached_property
    def theta(self) -> sp.Expr:
        """θ_k exactly: atan2(−Im r, Re r) mod 2π, r = −P(iω_k)/Q(iω_k)."""
        w = sp.Dummy("w")
        Pw = sp.expand(sp.Poly([_q(c) for c in self._P], w).as_expr().subs(w, sp.I * w))
        Qw = sp.expand(sp.Poly([_q(c) for c in self._Q], w).as_expr().subs(w, sp.I * w))
        ratio = sp.expand(-Pw / Qw)
        ratio = ratio.subs(w, self.omega)
        theta = sp.atan2(-sp.im(ratio), sp.re(ratio))  # in (−π, π]
        return theta + 2 * sp.pi if sum(self.theta_bounds) > 2 * math.pi else theta

    def __repr__(self) -> str:
        lo, hi = self.omega_bounds
        return f"CrossingFrequency(omega={(lo + hi) / 2!r}, direction={self.direction:+d})"


@dataclass(frozen=True)
class Crossing:
    """A pair of roots ±iω crossing the axis at the critical delay τ = (θ + 2πm)/ω
    ≈ ``value`` (a certified float); ``direction`` +1 into the right half-plane, −1 out
    of it.  ``omega`` and ``tau`` are the exact sympy values, built when first read."""

    frequency: CrossingFrequency = field(repr=False, metadata={"json": False})
    m: int
    value: float
    direction: int

    _json_views = ("omega", "tau")

    @property
    def omega(self) -> sp.Expr:
        return self.frequency.omega

    @property
    def tau(self) -> sp.Expr:
        """The critical delay exactly, (θ_k + 2πm)/ω_k."""
        return (self.frequency.theta + 2 * sp.pi * self.m) / self.frequency.omega


@dataclass(frozen=True, repr=False)
class DelayIntervals(Rendered):
    """Right-half-plane root counts of P + Q e^{−λτ} on τ-intervals (stability switches).

    Attributes
    ----------
    quasi : QuasiPolynomial
        With the delay as a symbol.
    tau : sympy.Symbol
    frequencies : tuple of sympy.Expr
        The crossing frequencies ω_k > 0 (exact).
    crossings : tuple of Crossing
        Every critical delay up to ``tau_max``, ascending.
    intervals : tuple of (lo, hi, right)
        Consecutive τ-intervals (float ends; the exact ends are the crossings) with the
        number of right-half-plane roots; ``right == 0``: asymptotically stable.
    tau_max : float
    checked : bool
        Whether each interval's count was confirmed by the certified Mikhailov count.
    crossing_frequencies : tuple of CrossingFrequency
        The same frequencies with their certified angles and the polynomial F they are
        roots of.
    """

    quasi: Any
    tau: sp.Symbol
    frequencies: tuple[sp.Expr, ...]
    crossings: tuple[Crossing, ...]
    intervals: tuple[tuple[float, float, int], ...]
    tau_max: float
    checked: bool = True
    crossing_frequencies: tuple = field(default=(), repr=False, compare=False,
                                        metadata={"json": False})

    _json_views = ("exact_ends",)

    @property
    def exact_ends(self) -> tuple[sp.Expr, ...]:
        """The exact critical delays (built on first use)."""
        return tuple(c.tau for c in self.crossings)

    @property
    def stable(self) -> tuple[tuple[float, float], ...]:
        """The τ-intervals of asymptotic stability (open, except a closed 0)."""
        return tuple((lo, hi) for lo, hi, n in self.intervals if n == 0)

    def plot(self, ax=None):
        """The number of right-half-plane roots against τ (a step plot)."""
        from .render import plots

        return plots.delay_counts(self, ax=ax)

    def __repr__(self) -> str:
        return f"DelayIntervals({self.quasi}, stable={self.stable})"


def _split(q, tau: sp.Symbol):
    """(P, Q) coefficient lists with f = P + Q e^{−λτ}; one delay, the given symbol."""
    if len(q.terms) != 2 or q.terms[1][0] != tau:
        raise InputError(_several_delays(q, tau), value=q)
    P, Q = q.terms[0][1], q.terms[1][1]
    for c in (*P, *Q):
        if sp.sympify(c).free_symbols:
            raise InputError("the coefficients must be numbers (give values with at=)",
                             value=q)
    return [sp.Rational(c) for c in P], [sp.Rational(c) for c in Q]


def _several_delays(q, tau: sp.Symbol) -> str:
    """Why delay_intervals refuses q, and what answers the question instead."""
    delays = ", ".join(str(d) for d in q.delays)
    head = (f"delay_intervals follows one delay term, f = P(λ) + Q(λ) e^(-λ {tau}); this "
            f"equation has the delays {delays}")
    ratios = [sp.simplify(d / tau) for d in q.delays]
    if all(r.is_Integer and r > 0 for r in ratios):
        return (f"{head}, multiples of one {tau} (commensurate), which it does not follow "
                f"yet. At a fixed {tau}, mikhailov(f, at={{'{tau}': value}}) gives the "
                "certified count and roots(f, at=...) the rightmost roots")
    symbols = sorted({s.name for d in q.delays for s in sp.sympify(d).free_symbols})
    if len(symbols) >= 2:
        pair = ", ".join(f"'{s}'" for s in symbols[:2])
        return (f"{head}, independent delays. symstab.chart(symstab.charts.criterion(f, "
                f"{pair}), (name, lo, hi, n), (name, lo, hi, n)) maps the certified "
                "right-half-plane count over a grid of the two (symstab chart on the "
                "command line); at fixed values mikhailov(f, at=...) decides one point")
    return (f"{head}. At fixed values of the delays mikhailov(f, at=...) gives the "
            "certified count and roots(f, at=...) the rightmost roots")


def delay_intervals(f: object, tau: str | sp.Symbol = "tau",
                    var: str | sp.Symbol | None = None, *, at: Mapping | None = None,
                    tau_max: float | None = None, digits: int = 12,
                    check: bool = True) -> DelayIntervals:
    """The τ-intervals of asymptotic stability of P(λ) + Q(λ)e^{−λτ}, with the number of
    right-half-plane roots on every interval.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
        With the delay as a symbol: ``"s^2 + 0.5 s + 1 + 0.6 exp(-s tau)"``.
    tau : str or Symbol
        The delay symbol.
    var : str or Symbol, optional
        The characteristic variable.
    at : mapping, optional
        Values for other parameters.
    tau_max : float, optional
        How far to follow the switches (default: ten times past the last first-crossing).
    digits : int
        Digits of the float interval ends.
    check : bool
        Confirm each interval's count with the certified Mikhailov count (default).

    Returns
    -------
    DelayIntervals

    Examples
    --------
    >>> r = delay_intervals("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s", tau_max=14)
    >>> [(round(a, 6), round(b, 6)) for a, b in r.stable]
    [(0.0, 1.062781), (3.460185, 6.729437), (12.168675, 12.396094)]
    >>> delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=3).crossings[0].tau
    pi/2
    """
    digits = check_digits(digits)
    if tau_max is not None:
        tau_max = check_positive_real(tau_max, "tau_max")
    t = as_symbol(tau)
    q = as_quasi_polynomial(f, var, at=at)
    if not any(d == t for d in q.delays):
        raise InputError(f"{t} is not the delay of {q}", value=f)
    P, Q = _split(q, t)
    if P[-1] + Q[-1] == 0:
        raise PrecisionError("f(0) = 0 for every delay: lambda = 0 is a root on the "
                             "imaginary axis", value=q)
    inertia, _ = inertia_of_coefficients(q.delay_free().coeffs)
    if inertia.imaginary:
        raise PrecisionError("the delay-free equation (tau = 0) has roots on the axis", value=q)
    data = crossing_frequencies(P, Q)
    firsts = [sum(fr.theta_bounds) / sum(fr.omega_bounds) for fr in data]
    if tau_max is None:
        periods = [4 * math.pi / sum(fr.omega_bounds) for fr in data]
        tau_max = 10 * max([a + p for a, p in zip(firsts, periods, strict=True)] or [1.0])
    # the number of critical delays below tau_max, before any is built
    expected = sum(max(0.0, (tau_max - a) * fr.omega_bounds[1] / (2 * math.pi)) + 1
                   for a, fr in zip(firsts, data, strict=True))
    if expected > MAX_INTERVALS:
        raise InputError(f"tau_max = {tau_max:g} gives about {int(expected)} critical delays; "
                         f"the documented limit is {MAX_INTERVALS} (lower tau_max)",
                         value=tau_max)
    crossings = []
    for fr in data:
        for m, value in enumerate(critical_delays(fr, tau_max)):
            if value > 0:
                crossings.append(Crossing(fr, m, value, fr.direction))
    crossings.sort(key=lambda c: c.value)
    right = inertia.right
    ends = [0.0] + [c.value for c in crossings] + [float(tau_max)]
    counts = [right]
    for c in crossings:
        right += 2 * c.direction
        counts.append(right)
    intervals = []
    for k, n in enumerate(counts):
        lo, hi = ends[k], ends[k + 1]
        if hi > lo:
            intervals.append((round(lo, digits), round(hi, digits), n))
    if check:
        n = len(P) - 1
        for lo, hi, count in intervals:
            mid = simplest_between(Fraction(lo), Fraction(hi))
            cert, _ = quasi_count(P, [(Q, mid)], None)
            got = certified_right(cert, n, q)
            if got != count:
                raise PrecisionError(f"interval ({lo}, {hi}): switches say {count} right roots, "
                                     f"the certified count says {got}", value=(lo, hi))
    return DelayIntervals(q, t, tuple(fr.omega for fr in data), tuple(crossings),
                          tuple(intervals), float(tau_max), check, tuple(data))


def _q(c: Fraction) -> sp.Rational:
    return sp.Rational(c.numerator, c.denominator)


def crossing_frequencies(P: list[Fraction], Q: list[Fraction]) -> list[CrossingFrequency]:
    """The crossing frequencies of P + Q e^{−λτ} (coefficients highest first): positive
    simple roots of F = |P(iω)|² − |Q(iω)|², each with its certified angle θ and the
    direction sign F'(ω) (Cooke–van den Driessche).  A multiple root of F (a tangential
    crossing) is a PrecisionError: the first derivative does not decide it."""
    F = abs2(P) - abs2(Q)
    if F.is_zero:
        raise InputError("|P(i omega)| = |Q(i omega)| for every omega: the equation is "
                         "not retarded-generic (roots on the axis for every delay)", value=P)
    if F.degree() <= 0:
        return []
    Fz = integer_poly(F)
    coeffs = [int(c) for c in Fz.all_coeffs()]
    d_coeffs = [int(c) for c in Fz.diff().all_coeffs()]
    parts = (*axis_parts(P), *axis_parts(Q))  # uP, vP, uQ, vQ
    uP, vP, uQ, vQ = (qpoly(c) for c in parts)
    im = uP * vQ - vP * uQ  # ∝ Im(−P/Q) on the axis
    repeated = _common_roots(Fz, Fz.diff())  # roots of F of multiplicity > 1
    real_at = None if im.is_zero else _common_roots(Fz, im)  # where −P/Q is real
    out = []
    for r in real_roots(Fz):
        if r.hi <= 0:
            continue
        if _root_in(repeated, r):
            raise PrecisionError(f"a tangential crossing at omega = {r.value} (F'(omega) = "
                                 "0): the direction is not decided by the first derivative",
                                 value=r.value)
        # F changes sign at a simple root: sign F'(ω) = sign F just right of it
        direction = sign_at(coeffs, r.hi) if r.lo != r.hi else sign_at(d_coeffs, r.lo)
        exact_real = im.is_zero or _root_in(real_at, r)
        out.append(_angle(r, coeffs, F, P, Q, parts, direction, exact_real))
    return out


def _common_roots(f: sp.Poly, g: sp.Poly) -> list[int] | None:
    """The square-free part of gcd(f, g) as integer coefficients, None if constant."""
    h = f.gcd(g) if g.degree() > 0 else sp.Poly(1, f.gen)
    if h.degree() <= 0:
        return None
    return [int(c) for c in integer_poly(h).sqf_part().all_coeffs()]


def _root_in(s: list[int] | None, r) -> bool:
    """Whether the square-free integer polynomial s vanishes at the root r: s's roots are
    roots of the polynomial r isolates, so it is so iff s changes sign (or is 0) on r's
    isolating interval."""
    if s is None:
        return False
    return sign_at(s, r.lo) == 0 if r.lo == r.hi else sign_at(s, r.lo) * sign_at(s, r.hi) <= 0


def _angle(r, coeffs: list[int], F, P, Q, parts, direction: int, exact_real: bool,
           bits: int = 64) -> CrossingFrequency:
    """θ ∈ [0, 2π) with e^{−iθ} = −P(iω)/Q(iω) at the root r, as a ball: ω's interval
    refined by exact bisection and the ratio evaluated in ball arithmetic, precision
    doubled until the quadrant is certain (``exact_real``: the ratio is real there,
    decided exactly by the caller)."""
    uP, vP, uQ, vQ = parts
    lo, hi = r.tight or (r.lo, r.hi)
    while True:
        lo, hi = refine_interval(coeffs, lo, hi, bits)
        with backend(bits + 32) as B:
            w = B.hull(lo, hi)
            a, b = B.peval(B.poly(uP), w), B.peval(B.poly(vP), w)
            c, d = B.peval(B.poly(uQ), w), B.peval(B.poly(vQ), w)
            den = c * c + d * d
            x = -(a * c + b * d) / den  # Re r,  r = −P/Q = e^{−iθ}
            y = (b * c - a * d) / den   # −Im r
            sx, sy = B.sign(x), B.sign(y)
            pi = B.pi()
            theta = None
            if exact_real:  # y = 0 exactly: θ = 0 or π
                if sx:
                    theta = B.num(Fraction(0)) if sx > 0 else pi
            elif sx and sy:
                base = B.atan(y / x)
                theta = base if sx > 0 and sy > 0 else base + pi if sx < 0 else base + 2 * pi
            elif sy:  # x ≈ 0: θ = π/2 − atan(x/y) (+π when y < 0)
                theta = pi / 2 - B.atan(x / y) + (0 if sy > 0 else pi)
            if theta is not None:
                t_lo, t_hi = B.bounds(theta)
                w_lo, w_hi = B.bounds(w)
                if t_hi - t_lo <= 1e-14 * max(1.0, abs(t_hi)) and w_hi - w_lo <= 1e-14 * w_hi:
                    return CrossingFrequency(r, F, P, Q, (t_lo, t_hi), (w_lo, w_hi), direction)
        bits *= 2
        if bits > 1 << 16:  # pragma: no cover - |r| = 1 keeps one part away from 0
            raise PrecisionError("the angle of a crossing could not be certified", value=r.value)


def critical_delays(fr: CrossingFrequency, tau_max: float) -> list[float]:
    """τ_m = (θ + 2πm)/ω for m = 0, 1, … up to tau_max, as certified floats."""
    out = []
    t_lo, t_hi = fr.theta_bounds
    w_lo, w_hi = fr.omega_bounds
    m = 0
    while True:
        lo = (t_lo + 2 * math.pi * m) / w_hi
        hi = (t_hi + 2 * math.pi * m) / w_lo
        value = (lo + hi) / 2
        if lo > tau_max:
            return out
        out.append(value)
        m += 1


def delay_margin(f: object, tau: str | sp.Symbol = "tau", var: str | sp.Symbol | None = None,
                 *, at: Mapping | None = None) -> sp.Expr:
    """The first critical delay: the supremum of τ* with asymptotic stability on [0, τ*)
    (exact where sympy can write it); ``oo`` when no root ever crosses, 0 when unstable
    at τ = 0.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
    tau : str or Symbol
    var : str or Symbol, optional
    at : mapping, optional

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> delay_margin("s + 2 exp(-s tau)", "tau", "s")
    pi/4
    """
    r = delay_intervals(f, tau, var, at=at, check=False)
    if not r.intervals or r.intervals[0][2] != 0:
        return sp.Integer(0)
    return r.crossings[0].tau if r.crossings else sp.oo


@dataclass(frozen=True, repr=False)
class Roots(Rendered):
    """Rightmost characteristic roots of a quasi-polynomial.

    Attributes
    ----------
    quasi : QuasiPolynomial
    roots : tuple of mpmath.mpc
        Refined by Newton's method to ``dps`` digits (the residual checked), by decreasing real
        part; conjugates both listed.
    dps : int
    right : int
        Roots with Re λ > 0 by the certified Mikhailov count.
    sigma : fractions.Fraction
        A line Re λ = σ below the reported roots and above the next one found.
    verified : bool
        Whether the roots reported with Re λ > σ are exactly as many as the certified
        argument principle on the line Re λ = σ counts: then none is missed there.
    """

    quasi: Any
    roots: tuple
    dps: int
    right: int
    verified: bool
    sigma: Fraction = Fraction(0)

    @property
    def spectral_abscissa(self):
        """The largest real part among the roots found."""
        return max(r.real for r in self.roots)

    def __repr__(self) -> str:
        return f"Roots({self.quasi}, {len(self.roots)} roots, verified={self.verified})"


def roots(f: object, var: str | sp.Symbol | None = None, *, count: int = 6,
          region: float | None = None, dps: int = 30, at: Mapping | None = None,
          N: int = 48) -> Roots:
    """The rightmost roots of a retarded quasi-polynomial, to ``dps`` digits.

    Initial approximations from a Chebyshev collocation of the delay equation
    (:mod:`symstab.numeric.spectral`), refined by Newton's method in mpmath, and
    *verified*: the number of roots right of a line Re λ = σ just below the reported ones
    is counted by the certified argument principle on that line, so none is missed.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
    var : str or Symbol, optional
    count : int
        How many rightmost roots (conjugates counted separately).
    region : float, optional
        Instead of ``count``: every root with Re λ > ``region`` (their number is the
        certified count on that line).
    dps : int
        Digits of the refined roots.
    at : mapping, optional
    N : int
        Collocation points.

    Returns
    -------
    Roots

    Examples
    --------
    >>> r = roots("s + exp(-s)", count=2, dps=25)
    >>> import mpmath
    >>> with mpmath.workdps(30):  # the rightmost pair: Lambert W_0(−1), W_{−1}(−1)
    ...     w = [mpmath.lambertw(-1, k) for k in (0, -1)]
    ...     print(all(min(abs(z - v) for v in w) < 1e-24 for z in r.roots))
    True
    >>> r.verified, r.right
    (True, 0)
    """
    import mpmath

    count = check_count(count, "count", MAX_ROOTS)
    dps = check_dps(dps)
    if region is not None:
        region = check_real(region, "region")
    q = as_quasi_polynomial(f, var, at=at)
    if not q.is_numeric:
        raise InputError("roots needs numeric delays and coefficients (use at=)", value=q)
    if q.degree > MAX_ROOTS_DEGREE:
        raise InputError(f"roots of an equation of degree {q.degree} are beyond the documented "
                         f"limit {MAX_ROOTS_DEGREE}", value=q.degree)
    terms = [(float(t), [float(c) for c in cs]) for t, cs in q.terms]
    guesses = spectral_roots(terms, N=N)[: 4 * count + 12]
    ctx = mpmath.mp.clone()
    ctx.dps = dps + 10
    exact = [(ctx.mpf(sp.Rational(t).p) / sp.Rational(t).q,
              [ctx.mpf(sp.Rational(c).p) / sp.Rational(c).q for c in cs]) for t, cs in q.terms]

    def fn(z):
        return sum(ctx.polyval(c, z) * ctx.exp(-t * z) for t, c in exact)

    found: list = []
    for g in guesses:
        try:
            z = ctx.findroot(fn, ctx.mpc(g.real, g.imag), tol=ctx.mpf(10) ** (-2 * dps))
        except (ValueError, ZeroDivisionError):
            continue
        if abs(fn(z)) > ctx.mpf(10) ** (-dps) * (1 + abs(z)) ** q.degree:
            continue
        if all(abs(z - w) > ctx.mpf(10) ** (-dps // 2) for w in found):
            found.append(z)
    found.sort(key=lambda z: (-float(z.real), float(z.imag)))
    if region is not None:  # every root right of the given line, however many
        sigma = Fraction(region).limit_denominator(10**9)
        want = roots_right_of(q, sigma)
        if want > len(guesses):
            return roots(q, count=want, dps=dps, N=2 * N, region=region)
        keep = [z for z in found if float(z.real) > sigma]
        ctx.dps = dps
        right = mikhailov(q).right if len(q.terms) > 1 else \
            inertia_of_coefficients(q.terms[0][1])[0].right
        return Roots(q, tuple(ctx.mpc(z) for z in keep), dps, right, len(keep) == want,
                     sigma)
    # a line Re λ = σ below the roots reported and above the next one found
    keep = found[:count]
    while len(keep) < len(found) and abs(found[len(keep)].real - keep[-1].real) < 1e-12:
        keep = found[: len(keep) + 1]  # never split a conjugate pair
    last = float(keep[-1].real) if keep else 0.0
    below = [float(z.real) for z in found[len(keep):] if float(z.real) < last - 1e-9]
    sigma = Fraction((last + below[0]) / 2 if below else last - 0.5).limit_denominator(10**6)
    if sigma > 0:
        sigma = Fraction(0)  # at least the right half-plane
    try:
        certified_sigma = roots_right_of(q, sigma)
    except PrecisionError:
        certified_sigma = None
    if len(q.terms) > 1:
        certified = mikhailov(q).right
    else:
        certified = inertia_of_coefficients(q.terms[0][1])[0].right
    ctx.dps = dps
    verified = certified_sigma is not None and \
        sum(1 for z in keep if float(z.real) > sigma) == certified_sigma
    found = keep
    return Roots(q, tuple(ctx.mpc(z) for z in found), dps, certified, bool(verified), sigma)


def spectral_abscissa(f: object, var: str | sp.Symbol | None = None, *,
                      at: Mapping | None = None, dps: int = 20) -> Any:
    """The largest real part of a characteristic root (from :func:`roots`).

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
    var : str or Symbol, optional
    at : mapping, optional
    dps : int

    Returns
    -------
    mpmath.mpf

    Examples
    --------
    >>> float(spectral_abscissa("s + exp(-s)"))  # Re W_0(−1)
    -0.31813150520476413
    """
    return roots(f, var, count=2, dps=check_dps(dps), at=at).spectral_abscissa
