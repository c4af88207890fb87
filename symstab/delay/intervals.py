"""Stability as a function of the delay (P7–P8): f(λ) = Σ_k P_k(λ) e^{−kλh}.

One delay (K = 1) or commensurate delays (multiples of one h; a product of single-delay
factors is the everyday case).  Roots cross the imaginary axis only at the crossings
(ω, θ) of :mod:`symstab.delay.crossings` — exact crossing frequencies, certified angles and
the direction of each crossing, the same for every critical delay
h_m = (θ + 2πm)/ω of one crossing.  Starting from the exact count of the delay-free
Σ P_k at τ = 0+ (no root comes from infinity for a retarded equation), the count
changes by ±2 at each critical delay; every interval's count is then confirmed by the
certified Mikhailov count at an interior point.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import sympy as sp

from ..errors import InputError, PrecisionError, shown
from ..exact.cauchy import inertia_of_coefficients
from ..exact.realroots import simplest_between
from ..frequency.axis import certified_right, quasi_count
from ..frequency.neutral import require_strongly_stable
from ..input.limits import MAX_INTERVALS, check_digits, check_positive_real
from ..input.models import as_fraction
from ..input.parse import as_quasi_polynomial, as_symbol
from ..options import checked
from ..results import Rendered, records
from .crossings import (
    CrossingFrequency,
    commensurate_crossings,
    critical_delays,
    crossing_frequencies,
)

__all__ = ["delay_intervals", "delay_margin", "DelayIntervals", "Crossing", "DelayMargin",
           "CrossingFrequency"]


@dataclass(frozen=True)
class Crossing:
    """A critical delay: a pair of roots ±iω crosses the axis at τ = L(θ + 2πm)/ω
    (L = ``frequency.scale``, 1 unless the delays are multiples of τ/L).

    ``value`` is a certified float (``bounds`` enclose the exact τ); ``direction`` +1
    into the right half-plane, −1 out of it; ``frequency`` the crossing frequency with
    its defining polynomial.  ``exact`` (= ``tau``) and ``omega`` are the sympy values,
    built when first read; ``str()`` shows the number and where it comes from.
    """

    frequency: CrossingFrequency = field(repr=False, metadata={"json": False})
    m: int
    value: float
    direction: int
    bounds: tuple[float, float] = field(default=(math.nan, math.nan), repr=False,
                                        compare=False, metadata={"json": False})

    _json_views = ("omega", "tau")

    @property
    def omega(self) -> sp.Expr:
        return self.frequency.omega

    @property
    def tau(self) -> sp.Expr:
        """The critical delay exactly, L(θ + 2πm)/ω."""
        fr = self.frequency
        return sp.Rational(fr.scale.numerator, fr.scale.denominator) * \
            (fr.theta + 2 * sp.pi * self.m) / fr.omega

    @property
    def exact(self) -> sp.Expr:
        return self.tau

    def __float__(self) -> float:
        return self.value

    def __str__(self) -> str:
        from ..render import text

        return text.critical_delay(self)


@dataclass(frozen=True, eq=False, repr=False)
class DelayMargin(Rendered):
    """The delay margin: the supremum of τ* with asymptotic stability on [0, τ*).

    ``value`` a certified float (``inf`` when no root ever crosses, 0 when unstable at
    τ = 0); ``crossing`` the first critical delay (None in those two cases); ``exact``
    the sympy value, built on first use.  Compares equal to its exact value."""

    value: float
    crossing: Crossing | None = None
    _json_views = ("exact",)

    @property
    def exact(self) -> sp.Expr:
        if self.crossing is not None:
            return self.crossing.tau
        return sp.oo if self.value == math.inf else sp.Integer(0)

    def __float__(self) -> float:
        return self.value

    def __eq__(self, other: object) -> bool:
        if isinstance(other, DelayMargin):
            return self.value == other.value and (self.crossing is None) == \
                (other.crossing is None) and self.exact == other.exact
        if isinstance(other, sp.Basic | int | Fraction):
            return bool(self.exact == sp.sympify(other))
        if isinstance(other, float):
            return self.value == other
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]

    def __str__(self) -> str:
        if self.crossing is None:
            return "oo (no root ever crosses)" if self.value == math.inf else \
                "0 (not asymptotically stable at tau = 0)"
        return str(self.crossing)

    def __repr__(self) -> str:
        if self.crossing is None:
            return f"DelayMargin({self.exact})"
        return f"DelayMargin({shown(self.value)})"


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
        How far the switches were followed (``tau_max_chosen``: chosen here, as 10 × the
        largest first switch of the crossing frequencies).
    checked : bool
        Whether any count was confirmed by the certified Mikhailov count.
    confirmed : tuple of int
        The indices in ``intervals`` of the counts confirmed by the certified Mikhailov
        count at a delay inside the interval (``check=``); the others follow from the
        signed switches (exact crossing directions).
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
    #: True when ``tau_max`` was not given and chosen here (10 × the last first switch)
    tau_max_chosen: bool = False
    confirmed: tuple[int, ...] = ()

    _json_views = ("exact_ends",)

    @property
    def exact_ends(self) -> tuple[sp.Expr, ...]:
        """The exact critical delays (built on first use)."""
        return tuple(c.tau for c in self.crossings)

    def to_numpy(self):
        """The critical delays as a numpy structured array (certified floats, ascending):
        ``tau``, ``omega`` (the crossing frequency), ``direction`` (+1 into the right
        half-plane, −1 out of it) and ``m`` (the branch); the counts are in
        :attr:`intervals`.

        >>> r = delay_intervals("s^2 + s + 1 + 2 exp(-s tau)", "tau", tau_max=3)
        >>> [(round(t, 6), round(w, 6), d) for t, w, d, _ in r.to_numpy().tolist()]
        [(0.567638, 1.51749, 1)]
        """
        return records([("tau", "f8"), ("omega", "f8"), ("direction", "i8"), ("m", "i8")],
                       [(c.value, float(c.frequency.value), c.direction, c.m)
                        for c in self.crossings])

    @property
    def stable(self) -> tuple[tuple[float, float], ...]:
        """The τ-intervals of asymptotic stability (open, except a closed 0)."""
        return tuple((lo, hi) for lo, hi, n in self.intervals if n == 0)

    def plot(self, ax=None, **kwargs):
        """The number of right-half-plane roots against τ (a step plot, integer ticks)."""
        from ..render import plots

        return plots.delay_counts(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return f"DelayIntervals({self.quasi}, stable={self.stable})"


def _terms(q, tau: sp.Symbol) -> tuple[list[list[Fraction]], Fraction, list[Fraction]]:
    """f = Σ_k P_k(λ) e^{−kλh} with τ = L·h: (P_0, …, P_K, L, the delays' ratios τ_j/τ).
    Every delay must be a positive rational multiple of the symbol; otherwise the
    refusal says what answers the question instead."""
    ratios = []
    for d, _ in q.terms[1:]:
        r = sp.simplify(d / tau)
        if not (r.is_Rational and r > 0):
            raise InputError(_several_delays(q, tau), value=q)
        ratios.append(Fraction(int(r.p), int(r.q)))
    names = sorted({x.name for _, cs in q.terms for c in cs
                    for x in sp.sympify(c).free_symbols})
    if names:
        plane = f"({names[0]!r}, {tau.name!r})"
        raise InputError(f"the coefficients must be numbers: give a value to "
                         f"{', '.join(names)} with at=, or ask region(f, var, {plane}) for "
                         "the stable cells of the plane of a gain and the delay, or "
                         "delay_independent(f) for every delay", value=q)
    den = math.lcm(*(r.denominator for r in ratios))
    ks = [int(r * den) for r in ratios]
    g = math.gcd(*ks)
    ks = [k // g for k in ks]
    P: list[list[Fraction]] = [[Fraction(0)] for _ in range(max(ks) + 1)]
    P[0] = [as_fraction(c) for c in q.terms[0][1]]
    for k, (_, cs) in zip(ks, q.terms[1:], strict=True):
        P[k] = [as_fraction(c) for c in cs]
    return P, Fraction(den, g), ratios


def _several_delays(q, tau: sp.Symbol) -> str:
    """Why delay_intervals refuses q, and what answers the question instead."""
    delays = ", ".join(str(d) for d in q.delays)
    head = (f"delay_intervals follows delays that are rational multiples of one symbol "
            f"({tau}: f = sum P_k(λ) e^(-k λ {tau})); this equation has the delays {delays}")
    symbols = sorted({s.name for d in q.delays for s in sp.sympify(d).free_symbols})
    if len(symbols) == 2 and len(q.delays) == 2:
        pair = ", ".join(f"'{s}'" for s in symbols)
        return (f"{head}, two independent delays: symstab.delay_region(f, ({pair}), "
                "bounds) gives the stability crossing curves and the stable cells in the "
                "plane of the two (symstab delay F --region on the command line); at fixed "
                "values mikhailov(f, at=...) decides one point")
    return (f"{head}. At fixed values of the delays mikhailov(f, at=...) gives the "
            "certified count and roots(f, at=...) the rightmost roots")


@checked
def delay_intervals(f: object, tau: str | sp.Symbol = "tau",
                    var: str | sp.Symbol | None = None, *, at: Mapping | None = None,
                    tau_max: float | None = None, digits: int = 12,
                    check: bool | str = "spot") -> DelayIntervals:
    """The τ-intervals of asymptotic stability of a retarded equation with one delay or
    commensurate delays, f(λ) = Σ_k P_k(λ) e^{−kλτ}, with the number of right-half-plane
    roots on every interval.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
        With the delay as a symbol: ``"s^2 + 0.5 s + 1 + 0.6 exp(-s tau)"``, or products
        and powers such as ``"(s + 1 + 2 exp(-s tau)) (s + 3 + 4 exp(-s tau))"`` (delays
        τ and 2τ); every delay a positive rational multiple of ``tau``.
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
    check : {"spot", "all", "none"} or bool
        The counts follow from the signed switches (the crossing directions are exact
        signs, Cooke–van den Driessche); ``"spot"`` (default) also confirms the last
        interval's count — the one every switch acts on — by the certified Mikhailov
        count, ``"all"`` (or True) every interval's, ``"none"`` (or False) none.

    Returns
    -------
    DelayIntervals

    Raises
    ------
    InputError
        Delays that are not multiples of one symbol (with what to use instead).
    PrecisionError
        λ = 0 a root for every delay, roots on the axis at τ = 0, or a crossing that
        is tangential or of multiplicity > 1 (reported, never guessed).

    Examples
    --------
    >>> r = delay_intervals("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s", tau_max=14)
    >>> [(round(a, 6), round(b, 6)) for a, b in r.stable]
    [(0.0, 1.062781), (3.460185, 6.729437), (12.168675, 12.396094)]
    >>> delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=3).crossings[0].tau
    pi/2

    Two delayed loops in series: the stable set is the intersection of the factors'.

    >>> r = delay_intervals("(s + 1 + 2 exp(-s tau)) (s + 3 + 4 exp(-s tau))", "tau", "s")
    >>> [(round(a, 6), round(b, 6)) for a, b in r.stable]
    [(0.0, 0.914243)]
    """
    digits = check_digits(digits)
    mode = _check_mode(check)
    if tau_max is not None:
        tau_max = check_positive_real(tau_max, "tau_max")
    t = as_symbol(tau)
    q = as_quasi_polynomial(f, var, at=at, neutral=True)
    if not any(t in sp.sympify(d).free_symbols for d in q.delays):
        raise InputError(f"{t} is not the delay of {q}", value=f)
    P, L, ratios = _terms(q, t)
    require_strongly_stable(q)  # a neutral equation: the chains stay left for every τ
    if sum(p[-1] for p in P) == 0:
        raise PrecisionError("f(0) = 0 for every delay: lambda = 0 is a root on the "
                             "imaginary axis", value=q)
    inertia, _ = inertia_of_coefficients(q.delay_free().coeffs)
    if inertia.imaginary:
        raise PrecisionError("the delay-free equation (tau = 0) has roots on the axis", value=q)
    data = crossing_frequencies(P[0], P[1], L) if len(P) == 2 else \
        commensurate_crossings(P, L)
    firsts = [float(L) * sum(fr.theta_bounds) / sum(fr.omega_bounds) for fr in data]
    chosen = tau_max is None
    if tau_max is None:
        periods = [float(L) * 4 * math.pi / sum(fr.omega_bounds) for fr in data]
        tau_max = 10 * max([a + p for a, p in zip(firsts, periods, strict=True)] or [1.0])
    # the number of critical delays below tau_max, before any is built
    expected = sum(max(0.0, (tau_max - a) * fr.omega_bounds[1] / (2 * math.pi * float(L))) + 1
                   for a, fr in zip(firsts, data, strict=True))
    if expected > MAX_INTERVALS:
        raise InputError(f"tau_max = {tau_max:g} gives about {int(expected)} critical delays; "
                         f"the documented limit is {MAX_INTERVALS} (lower tau_max)",
                         value=tau_max)
    crossings = []
    for fr in data:
        for m, (value, lo, hi) in enumerate(critical_delays(fr, tau_max)):
            if value > 0:
                crossings.append(Crossing(fr, m, value, fr.direction, (lo, hi)))
    crossings.sort(key=lambda c: c.value)
    right = inertia.right
    ends = [0.0] + [c.value for c in crossings] + [float(tau_max)]
    counts = [right]
    for c in crossings:
        right += 2 * c.direction
        counts.append(right)
    bounds = [(0.0, 0.0)] + [c.bounds for c in crossings] + [(float(tau_max),) * 2]
    intervals, raw = [], []
    for k, n in enumerate(counts):
        lo, hi = ends[k], ends[k + 1]
        # an interval between two switches whose certified bounds overlap has no certain
        # ends (their order is within rounding); the count past both is their sum
        if hi > lo and bounds[k][1] < bounds[k + 1][0]:
            intervals.append((round(lo, digits), round(hi, digits), n))
            raw.append((lo, hi))
    confirmed = _confirm(q, P[0], ratios, intervals, raw, mode)
    return DelayIntervals(q, t, tuple(fr.omega for fr in data), tuple(crossings),
                          tuple(intervals), float(tau_max), bool(confirmed), tuple(data),
                          chosen, confirmed)


def _check_mode(check: object) -> str:
    """check= as one of 'spot', 'all', 'none' (True is 'all', False 'none')."""
    if isinstance(check, bool):
        return "all" if check else "none"
    if not isinstance(check, str) or check not in ("all", "spot", "none"):
        raise InputError(f"check must be 'spot', 'all' or 'none' (or True/False), not "
                         f"{shown(check, 40)}", value=check)
    return str(check)


def _confirm(q, P0: list[Fraction], ratios: list[Fraction], intervals: list, raw: list,
             mode: str) -> tuple[int, ...]:
    """Confirm counts read from the signed switches by the certified Mikhailov count at
    a simple rational delay inside the interval: the last interval ("spot": the one every
    switch has acted on), every interval ("all" or True), or none ("none" or False).
    Returns the indices confirmed; a disagreement is a PrecisionError, never a guess."""
    which = {"all": range(len(intervals)), "spot": range(len(intervals) - 1, len(intervals)),
             "none": range(0)}[mode]
    n = len(P0) - 1
    delayed = [[as_fraction(c) for c in cs] for _, cs in q.terms[1:]]
    for k in which:
        (lo, hi, count), (raw_lo, raw_hi) = intervals[k], raw[k]
        mid = simplest_between(Fraction(raw_lo), Fraction(raw_hi))
        cert, _ = quasi_count(P0, [(p, r * mid) for p, r in
                                   zip(delayed, ratios, strict=True)], None)
        got = certified_right(cert, n, q)
        if got != count:
            raise PrecisionError(f"interval ({lo}, {hi}): switches say {count} right roots, "
                                 f"the certified count says {got}", value=(lo, hi))
    return tuple(which)


@checked
def delay_margin(f: object, tau: str | sp.Symbol = "tau", var: str | sp.Symbol | None = None,
                 *, at: Mapping | None = None) -> DelayMargin:
    """The first critical delay: the supremum of τ* with asymptotic stability on [0, τ*);
    ``inf`` when no root ever crosses, 0 when unstable at τ = 0.  One delay or
    commensurate delays, as :func:`delay_intervals`.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
    tau : str or Symbol
    var : str or Symbol, optional
    at : mapping, optional

    Returns
    -------
    DelayMargin
        ``value`` (certified float), ``exact`` (sympy, on demand), ``crossing``.

    Examples
    --------
    >>> m = delay_margin("s + 2 exp(-s tau)", "tau", "s")
    >>> m.exact, round(m.value, 12)
    (pi/4, 0.785398163397)
    >>> m == sp.pi / 4
    True
    """
    r = delay_intervals(f, tau, var, at=at, check=False)
    if not r.intervals or r.intervals[0][2] != 0:
        return DelayMargin(0.0)
    if not r.crossings:
        return DelayMargin(math.inf)
    first = r.crossings[0]
    return DelayMargin(first.value, first)
