"""Stability of a delay equation as a function of one parameter: f(λ; a) = A(λ) + a·B(λ)
with fixed delays (A, B quasi-polynomials, the parameter a gain: it enters affinely).

A root crosses the imaginary axis at a value a only through λ = 0 — where
f(0; a) = A(0) + a·B(0) = 0, an exact rational value — or through a pair ±iω, ω > 0,
where A(iω) + a·B(iω) = 0: a = −A(iω)/B(iω) must be real, i.e.

    g(ω) = Im A(iω)·conj B(iω) = 0,   and then   a(ω) = −Re A(iω)·conj B(iω) / |B(iω)|².

g is a real exponential polynomial (:mod:`symstab.numeric.trig`); its roots at algebraic
ω are the real roots of the gcd G of its polynomial coefficients (exact), the others are
transcendental and are bracketed by certified bisection.  Only the crossings with a in
the window [lo, hi] matter: a piece of the axis where |A|² − M²|B|² > 0 certifiably
(M = max |lo|, |hi|) holds none, and beyond a frequency W fixed by the degrees (deg B < deg
A) no piece does.  Between consecutive crossing values the number of right-half-plane
roots is constant; it is the certified count of the argument principle at a rational
sample point of each interval.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import sympy as sp

from ..errors import InputError, PrecisionError, shown
from ..exact.realroots import real_roots, refine_interval, simplest_between
from ..frequency.axis import certified_right, quasi_count
from ..frequency.neutral import difference_minimum, require_strongly_stable
from ..input.limits import MAX_INTERVALS, check_magnitude
from ..input.models import QuasiPolynomial, as_fraction
from ..input.parse import parse_expr
from ..numeric.argument import axis_parts, delay_value, exact_sympy
from ..numeric.intervals import backend, ball_sign
from ..numeric.trig import (
    RootBracket,
    TrigPolynomial,
    brackets,
    components,
    off_grid,
    product,
    refine,
)
from ..results import Rendered

__all__ = ["parameter_intervals", "ParameterIntervals", "CrossingValue",
           "affine_parts", "gain_parts", "count_at", "bound_frequency",
           "terms_expr", "check_reach", "window_end", "value_at_zero"]


BITS, MAX_BITS = 96, 4096


@dataclass(frozen=True)
class CrossingValue:
    """A parameter value at which a root reaches the imaginary axis.

    ``omega`` the crossing frequency (0: a real root through λ = 0), ``value`` the
    parameter value (a certified float: ``bounds`` enclose it), ``exact`` the sympy
    value where it is exact (the ω = 0 crossings, rationals), else None; ``omega_bounds``
    enclose the frequency, a root of Im A(iω)·conj B(iω) (``algebraic``: a root of the
    polynomial ``polynomial`` in ω, else transcendental)."""

    omega: float
    value: float
    bounds: tuple[float, float]
    omega_bounds: tuple[float, float]
    exact: sp.Expr | None = None
    algebraic: bool = False
    polynomial: sp.Expr | None = None
    _refine: Any = field(default=None, repr=False, compare=False, metadata={"json": False})

    def evalf(self, digits: int = 30) -> sp.Float:
        """The value to ``digits`` certified digits (the frequency refined in balls)."""
        if self.exact is not None:
            return sp.Float(self.exact, digits)
        lo, hi = self._refine(digits)
        mid = (lo + hi) / 2
        return sp.Float(sp.Rational(mid.numerator, mid.denominator), digits)

    def __float__(self) -> float:
        return self.value


@dataclass(frozen=True, repr=False)
class ParameterIntervals(Rendered):
    """Right-half-plane root counts of a delay equation on intervals of one parameter.

    Attributes
    ----------
    quasi : QuasiPolynomial
        The equation, the parameter a symbol.
    param : sympy.Symbol
    bounds : (float, float)
        The window searched: every crossing value in it is found.
    ends : tuple of CrossingValue
        The crossing values inside the window, ascending.
    intervals : tuple of (lo, hi, right)
        Consecutive intervals between the window's ends and the crossing values, with
        the number of right-half-plane roots (certified at a rational sample point);
        ``right == 0``: asymptotically stable.
    samples : tuple of Fraction
        The sample point of each interval.
    """

    quasi: Any
    param: sp.Symbol
    bounds: tuple[float, float]
    ends: tuple[CrossingValue, ...]
    intervals: tuple[tuple[float, float, int], ...]
    samples: tuple[Fraction, ...] = field(default=(), repr=False)
    #: True when the window was not given (the default (-10, 10))
    bounds_chosen: bool = False
    #: (A, B) of f = A + a·B, as expressions
    split: tuple[sp.Expr, sp.Expr] = (sp.S.Zero, sp.S.Zero)

    @property
    def stable(self) -> tuple[tuple[float, float], ...]:
        """The open parameter intervals of asymptotic stability (merged across no end)."""
        return tuple((lo, hi) for lo, hi, n in self.intervals if n == 0)

    def holds(self, value: object) -> bool:
        """Whether the equation is asymptotically stable at a parameter value inside the
        window (a value on a crossing is not)."""
        x = window_end(parse_expr(value).expr if isinstance(value, str) else value,
                       "the value")
        for c in self.ends:
            if c.exact is not None and Fraction(c.exact.p, c.exact.q) == x:
                return False
        for k, (lo, hi, n) in enumerate(self.intervals):
            a = Fraction(self.ends[k - 1].bounds[1]) if k else Fraction(lo)
            b = Fraction(self.ends[k].bounds[0]) if k < len(self.ends) else Fraction(hi)
            if a < x < b or (k == 0 and x == a) or (k == len(self.intervals) - 1 and x == b):
                return n == 0
        raise PrecisionError(f"{shown(value)} is within the certified bounds of a crossing "
                             "value, or outside the window", value=value)

    def __repr__(self) -> str:
        return f"ParameterIntervals({self.quasi}, {self.param}, stable={self.stable})"


def gain_parts(q: QuasiPolynomial, params: Sequence[sp.Symbol],
               irrational_delays: bool = False, constants: bool = False
               ) -> tuple[list, list, int]:
    """(A, [B_k], n) of f = A + Σ_k p_k·B_k (:func:`affine_parts`) for the regions in
    gains: every p_k occurs, only on terms below the top degree n (a gain on the top
    would move the leading coefficient or the neutral difference operator), and a
    neutral A has a strongly stable difference operator — the same for every gain."""
    A, Bs = affine_parts(q, params, irrational_delays, constants)
    for p, B in zip(params, Bs, strict=True):
        if not B:
            raise InputError(f"{p} does not occur in {q}", value=q)
    if not A or A[0][1] != 0 or max(len(c) for c, _ in A) > len(A[0][0]):
        raise InputError("the equation must be retarded or neutral: a delay-free term of "
                         "the highest degree, every delayed term of at most that degree",
                         value=q)
    n = len(A[0][0]) - 1
    top = [p for p, B in zip(params, Bs, strict=True) if max(len(c) - 1 for c, _ in B) >= n]
    if top:
        names = ", ".join(str(p) for p in top)
        raise InputError(f"{names} multipl{'ies' if len(top) == 1 else 'y'} the highest "
                         "power of the equation: its leading coefficient (or neutrality) "
                         "would depend on it; the region of a delay equation needs gains on "
                         "lower terms (deg B < deg A for f = A + gain·B)", value=q)
    require_strongly_stable(q)
    return A, Bs, n


def affine_parts(q: QuasiPolynomial, params: Sequence[sp.Symbol],
                 irrational_delays: bool = False, constants: bool = False
                 ) -> tuple[list, list]:
    """f = A + Σ_k p_k·B_k: the terms (coefficients highest degree first, delay) of A and
    of every B_k, coefficients as Fractions, delays exact (Fractions; with
    ``irrational_delays`` also constants such as π), coefficients with ``constants`` also
    exact real constants (√2, π: :func:`~symstab.numeric.trig.components` splits them);
    InputError unless every p_k enters affinely (no products of parameters) and the rest
    is numeric."""
    number = delay_value if constants else _rational
    A: list = []
    Bs: list[list] = [[] for _ in params]
    for tau, cs in q.terms:
        if sp.sympify(tau).free_symbols:
            raise InputError(f"the delay {tau} has a symbol: give its value with at= (or "
                             "use delay_intervals for the delay as the parameter)", value=q)
        if not sp.sympify(tau).is_Rational and not irrational_delays:
            raise InputError(f"this region of a delay equation takes rational delays (the "
                             f"crossing curves' exact frequency equations need them), not "
                             f"{tau}; the region in one parameter, and mikhailov and roots "
                             "at fixed values, take it", value=q)
        ca, cbs = [], [[] for _ in params]
        for c in cs:
            c = sp.expand(c)
            other = c.free_symbols - set(params)
            if other:
                names = ", ".join(sorted(s.name for s in other))
                mine = ", ".join(str(p) for p in params)
                raise InputError(f"the coefficients have parameters other than {mine} "
                                 f"({names}): give their values with at=", value=q)
            try:
                poly = sp.Poly(c, *params)
            except sp.PolynomialError:
                raise InputError(f"a parameter enters the coefficient {c} in a non-polynomial "
                                 "position: substitute a new parameter for the expression "
                                 "in it", value=q) from None
            if poly.total_degree() > 1:
                which = next(p for p in params if poly.degree(p) > 1) if any(
                    poly.degree(p) > 1 for p in params) else params[0]
                raise InputError(f"{which} enters the coefficient {c} nonlinearly: the "
                                 "region of a delay equation needs gains (f = A + "
                                 f"{' + '.join(f'{p}·B' for p in params)}); substitute a "
                                 "new parameter for the expression", value=q)
            ca.append(number(poly.coeff_monomial(1)))
            for k, p in enumerate(params):
                cbs[k].append(number(poly.coeff_monomial(p)))
        numbers = [x for x in ca + [y for cb in cbs for y in cb] if isinstance(x, Fraction)]
        check_magnitude(numbers or [Fraction(0)], "coefficient")  # floats draw the curves
        A.append((_stripped(ca), delay_value(tau)))
        for k in range(len(params)):
            Bs[k].append((_stripped(cbs[k]), delay_value(tau)))
    return ([(c, t) for c, t in A if any(c)],
            [[(c, t) for c, t in B if any(c)] for B in Bs])


def _rational(x: sp.Expr) -> Fraction:
    if not x.is_Rational:
        raise InputError(f"the coefficient {x} is an irrational constant: this region of a "
                         "delay equation takes rational coefficients (the regions in one "
                         "or two gains take constants); give a rational value (a float is "
                         "read exactly)", value=x)
    return as_fraction(x)


def _stripped(cs: list[Fraction]) -> list[Fraction]:
    while len(cs) > 1 and cs[0] == 0:
        cs = cs[1:]
    return cs


def _qq(p: Sequence[Fraction]) -> sp.Poly:
    w = sp.Symbol("omega")
    return sp.Poly.from_list([sp.QQ(c.numerator, c.denominator) for c in reversed(p)] or [0],
                             w, domain=sp.QQ)


def _gcd(polys: Sequence[Sequence[Fraction]]) -> sp.Poly:
    out = _qq(())
    for p in polys:
        out = out.gcd(_qq(p))
        if out.degree() == 0:
            break
    return out if not out.is_zero else _qq(())


def _axis_gcd(terms) -> sp.Poly:
    """gcd of the real and imaginary axis parts of every term: its positive roots are
    the ω where every term vanishes at iω."""
    return _gcd([p for c, _ in terms for part in components(c).values()
                 for p in axis_parts(part) if any(p)])


def check_reach(W: Fraction, g: TrigPolynomial, where: str, what: str) -> None:
    """InputError before any search when the frequencies up to W hold more roots of g
    (about span·W/π, span its largest delay) than the documented ``MAX_INTERVALS``·4 —
    in exact arithmetic, so that a window near 1e300 is refused, not overflowed."""
    span = Fraction(max(float(d) for d in g.frequencies))
    estimate = W * span * Fraction(113, 355)  # · 1/π, a rational just below it
    if estimate > 4 * MAX_INTERVALS:
        def short(x: Fraction) -> sp.Float:
            return sp.Float(sp.Rational(x.numerator, x.denominator), 3)
        raise InputError(f"{where} reaches frequencies up to ω ≈ {short(W)}: about "
                         f"{short(estimate)} {what}, beyond the documented "
                         f"{MAX_INTERVALS} intervals (narrow {where})", value=short(W))


def window_end(x: object, what: str = "bounds") -> Fraction:
    """One end of a parameter window: a finite real number read exactly (a float as the
    value it holds), within 2^±1000; InputError otherwise."""
    if isinstance(x, bool) or not isinstance(x, int | float | Fraction | sp.Basic):
        raise InputError(f"{what} must be numbers, got {shown(x)}", value=x)
    if isinstance(x, float):
        if not math.isfinite(x):
            raise InputError(f"{what} must be finite, got {shown(x)}", value=x)
        v = Fraction(x)
    elif isinstance(x, sp.Basic):
        if not (isinstance(x, sp.Expr) and x.is_Rational):
            raise InputError(f"{what} must be rational numbers (a float is read exactly), "
                             f"got {shown(x)}", value=x)
        v = Fraction(int(x.p), int(x.q))
    else:
        v = Fraction(x)
    check_magnitude([v], what)
    return v


def abs_bounds(x) -> tuple[Fraction, Fraction]:
    """Rational bounds lo ≤ |x| ≤ hi of a rational or an exact real constant (lo = 0 when
    its ball holds 0)."""
    if isinstance(x, Fraction):
        return abs(x), abs(x)
    with backend(64) as B:
        lo, hi = B.exact_bounds(B.constant(x))
    return (Fraction(0) if lo <= 0 <= hi else min(abs(lo), abs(hi))), max(abs(lo), abs(hi))


def bound_frequency(A, B, M: Fraction, n: int) -> Fraction:
    """W with |A(iω)| > M·|B(iω)| for every ω ≥ W (deg B < n = deg A's delay-free part):
    |p_n|·m·ω^n − Σ_{k<n} (c_k + M·b_k) ω^k is positive at W and increasing past it, m a
    lower bound of a neutral equation's difference operator on the axis
    (:func:`~symstab.frequency.neutral.difference_minimum`, 1 for a retarded one; the
    caller checked that it is positive)."""
    lead = abs_bounds(A[0][0][0])[0] if A[0][1] == 0 else None
    assert lead
    lead *= difference_minimum([(t, cs[0] / A[0][0][0]) for cs, t in A
                                if t != 0 and len(cs) == n + 1])
    assert lead > 0
    c = [Fraction(0)] * n
    for cs, _ in A:
        for k, x in enumerate(reversed(cs)):
            if k < n:
                c[k] += abs_bounds(x)[1]
    for cs, _ in B:
        for k, x in enumerate(reversed(cs)):
            c[k] += M * abs_bounds(x)[1]
    W = Fraction(1)
    while lead * W ** n <= sum(ck * W ** k for k, ck in enumerate(c)):
        W *= 2
    return W


def parameter_intervals(q: QuasiPolynomial, a: sp.Symbol, bounds: tuple[object, object],
                        use_flint: bool | None = None, chosen: bool = False
                        ) -> ParameterIntervals:
    """The intervals of the module notes for the parameter ``a`` of ``q`` on the window
    ``bounds`` (exact rationals).

    >>> from symstab.input.parse import as_quasi_polynomial
    >>> q = as_quasi_polynomial("s + 1 + b exp(-s)", "s")
    >>> r = parameter_intervals(q, sp.Symbol("b"), (-5, 5))
    >>> [(round(x, 6), round(y, 6)) for x, y in r.stable]
    [(-1.0, 2.261826)]
    """
    lo, hi = (window_end(x) for x in bounds)
    if not lo < hi:
        raise InputError(f"the window must have lo < hi, got {shown(bounds)}", value=bounds)
    A, (B,), n = gain_parts(q, (a,), irrational_delays=True, constants=True)
    for cs, _ in A + B:
        check_magnitude([x for x in cs if isinstance(x, Fraction)] or [Fraction(0)],
                        "coefficient")
    M = max(abs(lo), abs(hi))
    ends = _crossing_values(A, B, M, n, lo, hi, use_flint)
    cuts = [lo] + [x for c in ends for x in (Fraction(c.bounds[0]), Fraction(c.bounds[1]))] \
        + [hi]
    if len(ends) + 1 > MAX_INTERVALS:
        raise InputError(f"{len(ends)} crossing values in the window: the documented limit "
                         f"is {MAX_INTERVALS} intervals (narrow the window)", value=bounds)
    intervals, samples = [], []
    for k in range(len(ends) + 1):
        x, y = cuts[2 * k], cuts[2 * k + 1]
        s = simplest_between(x, y) if x < y else x
        right = count_at(A, [B], [s], use_flint)
        samples.append(s)
        intervals.append((float(lo) if k == 0 else ends[k - 1].value,
                          float(hi) if k == len(ends) else ends[k].value, right))
    split = tuple(terms_expr(t, q.var) for t in (A, B))
    return ParameterIntervals(q, a, (float(lo), float(hi)), tuple(ends), tuple(intervals),
                              tuple(samples), chosen, split)


def terms_expr(terms, x: sp.Symbol) -> sp.Expr:
    out = sp.S.Zero
    for cs, t in terms:
        p = sp.Add(*[exact_sympy(c) * x ** (len(cs) - 1 - k) for k, c in enumerate(cs)])
        out += p * sp.exp(-exact_sympy(t) * x) if t else p
    return out


def count_at(A, Bs, values: Sequence[Fraction], use_flint=None) -> int:
    """The certified number of right-half-plane roots of A + Σ_k values_k·B_k (terms as
    :func:`affine_parts` gives them); a module-level function, so that it pickles for a
    process pool."""
    terms: dict[Fraction, list[Fraction]] = {}
    for cs, t in A:
        terms[t] = _padd(terms.get(t, [Fraction(0)]), cs)
    for B, v in zip(Bs, values, strict=True):
        for cs, t in B:
            terms[t] = _padd(terms.get(t, [Fraction(0)]), [v * x for x in cs])
    P0 = _stripped([delay_value(c) for c in terms.pop(Fraction(0))])
    delayed = [(_stripped([delay_value(c) for c in cs]), t)
               for t, cs in sorted(terms.items(), key=lambda kv: float(kv[0])) if any(cs)]
    if not delayed:  # every delayed term vanishes at these values
        delayed = [([Fraction(0)], Fraction(1))]
    cert, _ = quasi_count(P0, delayed, use_flint)
    return certified_right(cert, len(P0) - 1, values)


def _padd(p: list[Fraction], r: list[Fraction]) -> list[Fraction]:
    n = max(len(p), len(r))
    p, r = [Fraction(0)] * (n - len(p)) + list(p), [Fraction(0)] * (n - len(r)) + list(r)
    return [x + y for x, y in zip(p, r, strict=True)]


def value_at_zero(terms):
    """Σ P_j(0) of terms (coefficients, delay) — f at λ = 0, exact (a Fraction when
    rational, else the sympy constant)."""
    return delay_value(sp.expand(sum((exact_sympy(c[-1]) for c, _ in terms), sp.S.Zero)))


def _crossing_values(A, B, M: Fraction, n: int, lo: Fraction, hi: Fraction,
                     use_flint) -> list[CrossingValue]:
    out = []
    a0, b0 = value_at_zero(A), value_at_zero(B)
    if b0 == 0 and a0 == 0:
        raise PrecisionError("f(0) = 0 for every value of the parameter: lambda = 0 is a "
                             "root on the imaginary axis", value=0)
    if b0 != 0:
        zero = _zero_crossing(a0, b0, lo, hi)
        if zero is not None:
            out.append(zero)
    re, im = product(A, B)
    if im.is_zero:
        raise InputError("-A(iω)/B(iω) is real at every frequency (f = A + a·B with A/B "
                         "real on the axis): the crossing values form a continuum",
                         value=0)
    bb, _ = product(B, B)
    aa, _ = product(A, A)
    common = _axis_gcd(A).gcd(_axis_gcd(B)) if A else _axis_gcd(B)
    for r in real_roots(common) if common.degree() > 0 else []:
        if r.hi > 0 and not r.is_zero:
            raise PrecisionError(f"f(iω) = 0 at ω = {float(r.value):.12g} for every value of "
                                 "the parameter: a root on the imaginary axis", value=r.value)
    outside = TrigPolynomial.build(
        [(d, R, S, c) for d, R, S, c in aa.terms] +
        [(d, tuple(-M * M * x for x in R), tuple(-M * M * x for x in S), c)
         for d, R, S, c in bb.terms])
    d_out = outside.derivative()
    W = bound_frequency(A, B, M, n)
    if im.irrational:  # an irrational delay: no end on a rational of small denominator
        W = off_grid(W)
    check_reach(W, im, "the window", "crossings")

    def skip(Bk, x: Fraction, y: Fraction) -> bool:  # |A|² > M²|B|²: |a| > M there
        return Bk.sign(outside.enclose(Bk, x, y, d_out)) > 0

    G = _gcd(im.coefficient_polynomials())
    quotient = im.quotient(list(reversed([Fraction(int(c.numerator), int(c.denominator))
                                          for c in G.all_coeffs()]))) if G.degree() > 0 \
        else im
    B_zero = _axis_gcd(B)
    roots: list[_Frequency] = [
        _Frequency(br.lo, br.hi, lambda x, y, w, br=br: _bisected(quotient, br, x, y, w,
                                                                   use_flint), None)
        for br in brackets(quotient, Fraction(0), W, skip=skip, bits=BITS, max_bits=MAX_BITS,
                           use_flint=use_flint)]
    if G.degree() > 0:
        coeffs = [int(c) for c in (G * sp.lcm([sp.Rational(x).q for x in G.all_coeffs()]))
                  .all_coeffs()]
        for r in real_roots(G):
            if r.hi <= 0 or r.is_zero or r.lo > W:
                continue
            if B_zero.degree() > 0 and B_zero.eval(r.value) == 0:
                continue  # B(iω) = 0 and A(iω) ≠ 0: no crossing at any finite value
            roots.append(_Frequency(
                r.lo, r.hi, lambda x, y, w, c=coeffs: refine_interval(
                    c, x, y, max(8, -math.floor(math.log2(w)) + 2)),
                sp.Poly(coeffs, sp.Symbol("omega")).as_expr()))
    if quotient.irrational:
        roots = _without_shared_zeros(roots, quotient)
    ball = _Ball(re, bb, outside, use_flint, quotient if quotient.irrational else None)
    for root in roots:
        value = ball.crossing(root, lo, hi)
        if value is not None:
            out.append(value)
    out.sort(key=lambda c: c.bounds)
    for u, v in zip(out, out[1:], strict=False):
        if not u.bounds[1] < v.bounds[0]:
            raise PrecisionError(f"two crossing values at {u.value:.12g} are not separated "
                                 "(two pairs of roots crossing at one value?)", value=u.value)
    return out


def _zero_crossing(a0, b0, lo: Fraction, hi: Fraction) -> CrossingValue | None:
    """The crossing through λ = 0, f(0) = a0 + a·b0 = 0 at a = −a0/b0 (exact: a rational,
    or an exact constant whose place in the window is decided by balls), None outside the
    open window (at an end, the interval next to it is counted at an inner point)."""
    if isinstance(a0, Fraction) and isinstance(b0, Fraction):
        v = -a0 / b0
        if not lo < v < hi:  # at an end: the window's open interval there is counted
            return None
        return CrossingValue(0.0, float(v), (float(v), float(v)), (0.0, 0.0),
                             sp.Rational(v.numerator, v.denominator))
    if ball_sign(exact_sympy(b0), 64, MAX_BITS) is None:
        raise PrecisionError(f"whether B(0) = {b0} is 0 is not decided (a constant that "
                             "may vanish exactly)", value=b0)
    v = sp.expand(-exact_sympy(a0) / exact_sympy(b0))
    signs = [ball_sign(v - exact_sympy(end), 64, MAX_BITS) for end in (lo, hi)]
    if None in signs:
        raise PrecisionError(f"whether the crossing value {v} (f(0) = 0) is at the window's "
                             "end is not decided", value=v)
    if signs[0] < 0 or signs[1] > 0:
        return None
    with backend(128) as B:
        vlo, vhi = B.exact_bounds(B.constant(v))
    return CrossingValue(0.0, float((vlo + vhi) / 2), (_down(vlo), _up(vhi)), (0.0, 0.0), v)


def _without_shared_zeros(roots: list[_Frequency], quotient: TrigPolynomial
                          ) -> list[_Frequency]:
    """With an irrational delay the quotient g/G may vanish exactly at a rational root ω
    of G (ω cos πω and ω² − 1 at ω = 1): one crossing frequency, found twice.  The
    quotient's bracket around such a root is dropped when the quotient is exactly 0
    there (its exact value at the rational ω)."""
    exact = [f for f in roots if f.polynomial is not None and f.lo == f.hi]
    keep = []
    for f in roots:
        shared = f.polynomial is None and any(
            f.lo < g.lo < f.hi and quotient.exact_at(g.lo) == 0 for g in exact)
        if not shared:
            keep.append(f)
    return keep


def _bisected(g: TrigPolynomial, br: RootBracket, x: Fraction, y: Fraction, width: Fraction,
              use_flint) -> tuple[Fraction, Fraction]:
    r = refine(g, RootBracket(x, y, br.sign_lo), width, BITS, MAX_BITS, use_flint)
    return r.lo, r.hi


@dataclass
class _Frequency:
    """A crossing frequency isolated in (lo, hi), with the way to narrow it
    ``narrow(lo, hi, width)`` and its defining polynomial (algebraic ω) or None."""

    lo: Fraction
    hi: Fraction
    narrow: Any
    polynomial: sp.Expr | None


class _Ball:
    """The crossing value a(ω) = −Re A·conj B/|B|² enclosed over a frequency interval."""

    def __init__(self, re: TrigPolynomial, bb: TrigPolynomial, outside: TrigPolynomial,
                 use_flint, quotient: TrigPolynomial | None = None) -> None:
        self.re, self.bb, self.outside, self.quotient = re, bb, outside, quotient
        self.d = (re.derivative(), bb.derivative(), outside.derivative())
        self.use_flint = use_flint

    def enclose(self, x: Fraction, y: Fraction, bits: int):
        """(far, lo, hi): far when |a| > M certifiably on (x, y), else float bounds of
        the value (None when |B|² is not yet certified positive)."""
        with backend(bits, self.use_flint) as B:
            if B.sign(self.outside.enclose(B, x, y, self.d[2])) > 0:
                return True, None, None
            num = self.re.enclose(B, x, y, self.d[0])
            den = self.bb.enclose(B, x, y, self.d[1])
            if B.sign(den) <= 0:
                return False, None, None
            vlo, vhi = B.exact_bounds(-num / den)
            return False, vlo, vhi

    def narrowed(self, root: _Frequency, rel: Fraction) -> tuple:
        """The frequency narrowed until the value's ball is below ``rel`` relative."""
        x, y = root.lo, root.hi
        width, bits = (y - x) / 4, BITS
        for _ in range(200):
            far, vlo, vhi = self.enclose(x, y, bits)
            if far:
                return x, y, None, None
            if vlo is not None and vhi - vlo <= rel * max(1, abs(vlo), abs(vhi)):
                return x, y, vlo, vhi
            x, y = root.narrow(x, y, width)
            width = (y - x) / 4
            bits = min(MAX_BITS, bits + 16)
        raise PrecisionError(f"the crossing value at ω ≈ {float(x):.12g} is not certified "
                             f"(|B(iω)| near 0?)", value=float(x))

    def _at_an_end(self, root: _Frequency, x: Fraction, y: Fraction, lo: Fraction,
                   hi: Fraction) -> bool:
        """With an irrational delay a crossing may sit exactly at a rational ω with an
        exactly rational value (s² + 5 + K e^{−πs}: ω = 1, K = ±4): whether the simplest
        rational of the frequency's bracket is that root (the quotient exactly 0 there,
        or the exact root of G) and its exact value a window's end."""
        if self.quotient is None:
            return False
        w = root.lo if root.lo == root.hi else simplest_between(x, y)
        if root.polynomial is None and self.quotient.exact_at(w) != 0:
            return False
        den = self.bb.exact_at(w)
        if den == 0:
            return False
        value = sp.expand(-self.re.exact_at(w) / den)
        return any(value == exact_sympy(end) for end in (lo, hi))

    def crossing(self, root: _Frequency, lo: Fraction, hi: Fraction) -> CrossingValue | None:
        rel = Fraction(1, 2 ** 56)
        for _ in range(8):
            x, y, vlo, vhi = self.narrowed(root, rel)
            if vlo is None or vhi < lo or vlo > hi:
                return None
            if lo < vlo and vhi < hi:
                break
            rel /= 2 ** 40
        else:
            if self._at_an_end(root, x, y, lo, hi):
                return None  # exactly at the end: the open interval next to it counts
            raise PrecisionError(f"a crossing value ≈ {float(vlo):.12g} is not separated "
                                 "from the window's end", value=float(vlo))

        def refined(digits: int, root=root) -> tuple[Fraction, Fraction]:
            _, _, a, b = self.narrowed(root, Fraction(1, 10 ** (digits + 2)))
            return a, b

        return CrossingValue(float((x + y) / 2), float((vlo + vhi) / 2),
                             (_down(vlo), _up(vhi)), (float(x), float(y)), None,
                             root.polynomial is not None, root.polynomial, refined)


def _down(x: Fraction) -> float:
    f = float(x)
    return f if Fraction(f) <= x else math.nextafter(f, -math.inf)


def _up(x: Fraction) -> float:
    f = float(x)
    return f if Fraction(f) >= x else math.nextafter(f, math.inf)
