"""The certified argument increment of a complex function along a path.

A path function gives, for a parameter interval [lo, hi], a *box* enclosing
{f(γ(t)) : t ∈ [lo, hi]} (its real and imaginary parts as balls), and balls of
f(γ(t)) at single points.  The engine bisects [a, b] until on every piece the real or
the imaginary part has a certified constant sign.  A box that excludes 0 in that way
lies in an open half-plane through the origin, so on each piece the argument stays in
an interval of length π and is the continuous branch of

* ``atan(v/u)`` (+π when u < 0) on a piece where u keeps its sign ("u-chart"),
* ``±π/2 − atan(u/v)`` on a piece where v keeps its sign ("v-chart").

Where consecutive pieces use different charts the two branches differ by exactly
sign(u·v)·π/2, because atan(x) + atan(1/x) = sign(x)·π/2.  The whole increment is
therefore an *exact* number of quarter turns plus ``atan`` terms at the two ends of the
path only — for a polynomial on the finitized axis those are atan(0) = 0, and the count
is exact.  Nothing is summed in floating point.

Pieces that cannot be resolved above a minimal width (the function is too close to 0
there for the working precision) trigger a restart at twice the precision, up to a cap,
past which :class:`~symstab.errors.PrecisionError` is raised rather than a guess.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from math import comb

import numpy as np
import sympy as sp

from ..errors import PrecisionError
from ..results import ArgumentCertificate
from .intervals import Backend, backend

__all__ = ["PolynomialPath", "QuasiAxisPath", "delay_value", "exact_sympy", "exact_value",
           "CirclePath",
           "disc_count", "polyval_exact",
           "Chain", "FinitizedAxis", "finitized_axis", "imaginary_axis", "reversed_axis",
           "finitized_polynomial", "argument_increment"]


class PolynomialPath:
    """f(γ(t)) = u(t) + i·v(t) with exact polynomial u, v (coefficients lowest degree
    first).  Boxes by the mean-value form u(c) + u'([lo, hi])·[−r, r]."""

    def __init__(self, u: Sequence, v: Sequence) -> None:
        self.u = [exact_value(c) for c in u] or [Fraction(0)]
        self.v = [exact_value(c) for c in v] or [Fraction(0)]
        self.du = [k * c for k, c in enumerate(self.u)][1:] or [Fraction(0)]
        self.dv = [k * c for k, c in enumerate(self.v)][1:] or [Fraction(0)]
        self._cache: dict = {}

    def _polys(self, B: Backend):
        key = (B.name, B.bits)
        if key not in self._cache:
            self._cache[key] = tuple(B.poly(c) for c in (self.u, self.v, self.du, self.dv))
        return self._cache[key]

    def value(self, B: Backend, t: Fraction):
        u, v, _, _ = self._polys(B)
        x = B.num(t)
        return B.peval(u, x), B.peval(v, x)

    def enclose(self, B: Backend, lo: Fraction, hi: Fraction):
        u, v, du, dv = self._polys(B)
        c, r = (lo + hi) / 2, (hi - lo) / 2
        x, whole, dev = B.num(c), B.hull(lo, hi), B.hull(-r, r)
        return (B.peval(u, x) + B.peval(du, whole) * dev,
                B.peval(v, x) + B.peval(dv, whole) * dev)

    def enclose_taylor(self, B: Backend, lo: Fraction, hi: Fraction):
        """Boxes by the full Taylor form b_0 + Σ b_j·[−r, r]^j (b_j = u^(j)(c)/j!): tight
        even at a near-multiple zero, where the mean-value form needs tiny pieces."""
        u, v, _, _ = self._polys(B)
        c, r = (lo + hi) / 2, (hi - lo) / 2
        return B.taylor_range(u, c, r), B.taylor_range(v, c, r)

    def floats(self, t: np.ndarray) -> np.ndarray:
        """f(γ(t)) in double precision (for drawing only)."""
        u = np.polynomial.polynomial.polyval(t, [float(c) for c in self.u])
        v = np.polynomial.polynomial.polyval(t, [float(c) for c in self.v])
        return u + 1j * v


def axis_parts(coeffs: Sequence) -> tuple[list[Fraction], list[Fraction]]:
    """Re and Im of p(iω) as polynomials in ω, lowest degree first (coeffs highest first)."""
    a = [exact_value(c) for c in reversed(coeffs)]
    u, v = [Fraction(0)] * len(a), [Fraction(0)] * len(a)
    for k, c in enumerate(a):
        sign = 1 if k % 4 in (0, 1) else -1
        (u if k % 2 == 0 else v)[k] = sign * c
    return u, v


def imaginary_axis(coeffs: Sequence) -> PolynomialPath:
    """p(iω), ω ∈ [0, ∞), for coefficients highest degree first."""
    return PolynomialPath(*axis_parts(coeffs))


def shift_poly(coeffs: Sequence, sigma: Fraction) -> list[Fraction]:
    """Coefficients (highest first) of p(λ + σ), exact (Horner composition)."""
    out: list[Fraction] = []
    for a in coeffs:
        out = [x for x in out] + [Fraction(0)]  # times λ
        for k in range(len(out) - 1, 0, -1):
            out[k] += sigma * out[k - 1]
        out[-1] += exact_value(a)
    return out


def exact_value(c):
    """A coefficient as the engines take it: a Fraction when rational, else the exact
    sympy constant (√2, π, …) that :meth:`Backend.constant` encloses."""
    if isinstance(c, Fraction | int):
        return Fraction(c)
    if isinstance(c, sp.Basic):
        return Fraction(int(c.p), int(c.q)) if c.is_Rational else c
    return Fraction(c)


def exact_sympy(x) -> sp.Expr:
    """The inverse of :func:`delay_value`: a Fraction as a sympy Rational, a sympy
    number as it is."""
    return sp.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else x


def delay_value(tau):
    """A delay as the engines take it: a Fraction when rational, else the exact sympy
    constant (π, √2, …), enclosed in balls by :meth:`Backend.constant`."""
    if isinstance(tau, Fraction | int):
        return Fraction(tau)
    if isinstance(tau, sp.Basic):
        if tau.is_Rational:
            return Fraction(int(tau.p), int(tau.q))
        return tau
    return Fraction(tau)


class QuasiAxisPath:
    """f(σ + iω) = Σ_j P_j(σ + iω) e^{−στ_j} e^{−iωτ_j} for ω on an interval: exact
    polynomials P_j (coefficients highest degree first), exact delays τ_j ≥ 0 and an
    exact abscissa σ (0: the imaginary axis; the factors e^{−στ_j} are balls).

    With Pu + i·Pv = P(iω) and e^{−iωτ} = cos ωτ − i sin ωτ:
    u = Σ Pu cos + Pv sin, v = Σ Pv cos − Pu sin, and for the mean-value boxes
    u' = Σ (Pu' + τPv) cos + (Pv' − τPu) sin, v' = Σ (Pv' − τPu) cos − (Pu' + τPv) sin.
    """

    def __init__(self, terms: Sequence[tuple[Sequence, object]], sigma=0) -> None:
        self.sigma = Fraction(sigma)
        self.terms = []
        for coeffs, tau in terms:
            coeffs = shift_poly(coeffs, self.sigma) if self.sigma else coeffs
            pu, pv = axis_parts(coeffs)
            tau = delay_value(tau)
            du = [k * c for k, c in enumerate(pu)][1:] or [Fraction(0)]
            dv = [k * c for k, c in enumerate(pv)][1:] or [Fraction(0)]
            self.terms.append((pu, pv, du, dv, tau))
        self._cache: dict = {}

    def _polys(self, B: Backend):
        key = (B.name, B.bits)
        if key not in self._cache:  # e^{−στ} scales the term on the line Re λ = σ
            self._cache[key] = [
                (tuple(B.poly(c) for c in t[:4]), B.constant(t[4]), t[4],
                 B.exp(B.num(-self.sigma) * B.constant(t[4])) if self.sigma and t[4]
                 else None)
                for t in self.terms]
        return self._cache[key]

    def _eval(self, B: Backend, x, derivative: bool, centre=None):
        """u + iv at x (a ball), or u' + iv' on x = the hull of centre ± r when
        ``derivative``: the polynomial parts there by their Taylor form at the centre
        (interval Horner over the hull overestimates a high-degree polynomial by its
        whole condition number; the Taylor form only by rounding)."""
        u = v = B.num(Fraction(0))
        for (pu, pv, du, dv), tau, exact_tau, scale in self._polys(B):
            if centre is None:
                a, b = B.peval(pu, x), B.peval(pv, x)
            else:
                a, b = B.taylor_range(pu, *centre), B.taylor_range(pv, *centre)
            if scale is not None:
                a, b = a * scale, b * scale
            if exact_tau:
                c, s = B.cos(x * tau), B.sin(x * tau)
            if derivative:
                if centre is None:
                    da, db = B.peval(du, x), B.peval(dv, x)
                else:
                    da, db = B.taylor_range(du, *centre), B.taylor_range(dv, *centre)
                if scale is not None:
                    da, db = da * scale, db * scale
                if exact_tau:
                    p, q = da + tau * b, db - tau * a
                    u, v = u + p * c + q * s, v + q * c - p * s
                else:
                    u, v = u + da, v + db
            elif exact_tau:
                u, v = u + a * c + b * s, v + b * c - a * s
            else:
                u, v = u + a, v + b
        return u, v

    def value(self, B: Backend, t: Fraction):
        return self._eval(B, B.num(t), False)

    def enclose(self, B: Backend, lo: Fraction, hi: Fraction):
        c, r = (lo + hi) / 2, (hi - lo) / 2
        u0, v0 = self._eval(B, B.num(c), False)
        du, dv = self._eval(B, B.hull(lo, hi), True, (c, r))
        dev = B.hull(-r, r)
        return u0 + du * dev, v0 + dv * dev

    def floats(self, w: np.ndarray) -> np.ndarray:
        out = np.zeros_like(w, dtype=complex)
        for pu, pv, _, _, tau in self.terms:
            p = (np.polynomial.polynomial.polyval(w, [float(c) for c in pu])
                 + 1j * np.polynomial.polynomial.polyval(w, [float(c) for c in pv]))
            out += p * np.exp(-1j * w * float(tau) - float(self.sigma) * float(tau))
        return out


def polyval_exact(coeffs: Sequence, x: Fraction) -> Fraction:
    """p(x) in exact rationals by Horner (coefficients highest degree first)."""
    acc = Fraction(0)
    for c in coeffs:
        acc = acc * x + c
    return acc


class CirclePath:
    """f(ρ) on the upper half of the circle ``|ρ|`` = r: ρ = r·e^{iπs}, s ∈ [0, 1], for a
    polynomial with exact real coefficients (highest degree first) and an exact radius.

    Boxes by the mean-value form with d/ds f = iπρ f'(ρ), ρ and f evaluated by complex
    Horner in balls.  At s = 0 and s = 1 (ρ = ±r) the values are exact rationals with a
    zero imaginary part, so the increment along the half circle is an exact number of
    quarter turns; by conjugate symmetry the whole circle turns twice as much.
    """

    def __init__(self, coeffs: Sequence, r=1) -> None:
        self.coeffs = [Fraction(c) for c in coeffs]
        n = len(self.coeffs) - 1
        self.dcoeffs = [(n - k) * c for k, c in enumerate(self.coeffs[:-1])] or [Fraction(0)]
        self.r = Fraction(r)
        self._cache: dict = {}

    def exact(self, rho: Fraction) -> Fraction:
        return polyval_exact(self.coeffs, rho)

    def _horner(self, B: Backend, which: str, x, y):
        """f (``which`` "f") or f' ("df") at x + iy; the coefficients are read into B's
        balls once per precision (a degree-64 multiplier polynomial has 3,000-bit
        rationals: converting them at every Horner step was most of the count)."""
        key = (B.name, B.bits, which)
        if key not in self._cache:
            self._cache[key] = B.complex_poly(self.coeffs if which == "f" else self.dcoeffs)
        return B.complex_eval(self._cache[key], x, y)

    def _point(self, B: Backend, s):
        angle = B.pi() * s
        rr = B.num(self.r)
        return rr * B.cos(angle), rr * B.sin(angle)

    def value(self, B: Backend, t: Fraction):
        if t == 0 or t == 1:
            return B.num(self.exact(self.r if t == 0 else -self.r)), B.num(Fraction(0))
        x, y = self._point(B, B.num(t))
        return self._horner(B, "f", x, y)

    def enclose(self, B: Backend, lo: Fraction, hi: Fraction):
        c, h = (lo + hi) / 2, (hi - lo) / 2
        u0, v0 = self.value(B, c)
        x, y = self._point(B, B.hull(lo, hi))
        P, Q = self._horner(B, "df", x, y)
        pi = B.pi()
        du, dv = -pi * (x * Q + y * P), pi * (x * P - y * Q)   # iπρ f'(ρ)
        dev = B.hull(-h, h)
        return u0 + du * dev, v0 + dv * dev

    def floats(self, s: np.ndarray) -> np.ndarray:
        rho = float(self.r) * np.exp(1j * np.pi * s)
        return np.polyval([float(c) for c in self.coeffs], rho)


def disc_count(coeffs: Sequence, r=1, *, bits: int = 53, use_flint: bool | None = None,
               max_bits: int = 1024) -> tuple[int, ArgumentCertificate]:
    """The number of roots with ``|ρ|`` < r of a real polynomial (exact coefficients, highest
    degree first) by the certified argument principle on ``|ρ|`` = r, and its certificate.

    Raises :class:`~symstab.errors.PrecisionError` when a root lies on the circle (exactly
    at ±r, detected exactly, or within rounding of it).

    >>> disc_count([1, 0, Fraction(-1, 4)])[0]          # ρ² − 1/4: both roots inside
    2
    >>> disc_count([1, -3, 2], r=Fraction(3, 2))[0]     # roots 1 and 2
    1
    """
    path = CirclePath(coeffs, r)
    for end in (path.r, -path.r):
        if path.exact(end) == 0:
            raise PrecisionError(f"a root lies on the circle |ρ| = {path.r}: ρ = {end}",
                                 value=end)
    try:
        cert = argument_increment(path, 0, 1, bits=bits, use_flint=use_flint,
                                  max_bits=max_bits)
    except PrecisionError as err:
        raise PrecisionError(f"a root lies on the circle |ρ| = {float(path.r):.17g} or within "
                             f"rounding of it ({err})", value=path.r) from None
    if cert.quarters % 2:
        raise AssertionError("half-circle increment must be a whole number of half turns")
    return cert.quarters // 2, cert


def reversed_axis(coeffs: Sequence) -> PolynomialPath:
    """h(μ) = Σ a_k i^k μ^(n−k) = p(iω)/ω^n with μ = 1/ω (coefficients highest first):
    p beyond ω = 1 as a well-conditioned polynomial in μ ∈ [0, 1]."""
    n = len(coeffs) - 1
    hu, hv = [Fraction(0)] * (n + 1), [Fraction(0)] * (n + 1)
    for k, c in enumerate(reversed([exact_value(c) for c in coeffs])):  # i^k a_k μ^(n−k)
        sign = 1 if k % 4 in (0, 1) else -1
        (hu if k % 2 == 0 else hv)[n - k] += sign * c
    return PolynomialPath(hu, hv)


class Chain:
    """A path made of segments ``(function, a, b, reverse)`` traversed in order; a
    reversed segment is traversed from b to a.  Consecutive segments must meet at the
    same complex value (checked by the caller's construction)."""

    def __init__(self, segments) -> None:
        self.segments = [(fn, Fraction(a), Fraction(b), bool(rev)) for fn, a, b, rev in segments]


class FinitizedAxis(Chain):
    """The paper's finite hodograph g(t) = (1 − t)^n f(i t/(1 − t)), t ∈ [0, 1] (P6).

    (1 − t)^n > 0 on [0, 1), so arg g(t) = arg f(iω) with ω = t/(1 − t), and
    g(1) = a_n·i^n.  For conditioning the engine does not expand g in powers of t
    (binomial coefficients cancel badly near t = 1): it follows f(iω) for ω ∈ [0, 1]
    (t ≤ 1/2), then h(μ) = Σ a_k i^k μ^(n−k) = f(iω)/ω^n for μ = 1/ω from 1 down to 0
    (t ≥ 1/2); both differ from g by positive factors, and h(1) = f(i).
    Piece ends are reported in t: t = ω/(1 + ω), resp. t = 1/(1 + μ).
    """

    def __init__(self, coeffs: Sequence) -> None:
        self.coeffs = [Fraction(c) for c in coeffs]  # highest degree first
        super().__init__([(imaginary_axis(self.coeffs), 0, 1, False),
                          (reversed_axis(self.coeffs), 0, 1, True)])

    @staticmethod
    def to_t(segment: int, x: Fraction) -> Fraction:
        return x / (1 + x) if segment == 0 else 1 / (1 + x)

    def floats(self, t: np.ndarray) -> np.ndarray:
        """g(t) = Σ a_k (it)^k (1 − t)^(n−k) in double precision (for drawing)."""
        n = len(self.coeffs) - 1
        a = [float(c) for c in reversed(self.coeffs)]
        return sum(a[k] * (1j * t) ** k * (1 - t) ** (n - k) for k in range(n + 1))


def finitized_axis(coeffs: Sequence) -> FinitizedAxis:
    """The finitized imaginary axis for a polynomial (coefficients highest degree first);
    see :class:`FinitizedAxis`."""
    return FinitizedAxis(coeffs)


def finitized_polynomial(coeffs: Sequence) -> PolynomialPath:
    """g(t) = (1 − t)^n p(i t/(1 − t)) expanded in powers of t (exact coefficients):
    the form the paper integrates (ODE (3)); the engine uses :class:`FinitizedAxis`."""
    au, av = axis_parts(coeffs)
    n = len(coeffs) - 1
    u, v = [Fraction(0)] * (n + 1), [Fraction(0)] * (n + 1)
    for k in range(n + 1):
        for src, dst in ((au, u), (av, v)):
            c = src[k]
            if c:
                for j in range(n - k + 1):  # t^k (1 − t)^(n−k)
                    dst[k + j] += c * comb(n - k, j) * (-1) ** j
    return PolynomialPath(u, v)


class _Unresolved(Exception):
    def __init__(self, where: Fraction, evaluations: int) -> None:
        self.where = where
        self.evaluations = evaluations


_BASE = {("u", 1): 0, ("u", -1): 2, ("v", 1): 1, ("v", -1): -1}


def _subdivide(path, B: Backend, a: Fraction, b: Fraction, max_pieces: int):
    """Bisect [a, b] into certified pieces.  Raises _Unresolved (to raise precision)
    when a piece falls below the minimal width, when a point value is lost in rounding,
    or when the work at this precision exceeds a budget that grows with the precision
    (rounding-limited enclosures would otherwise need ever more, ever smaller pieces)."""
    min_width = (b - a) / 2 ** max(B.bits - 12, 20)
    budget = 2000 * B.bits // 53
    taylor = getattr(path, "enclose_taylor", None)
    stack = [(a, b)]
    pieces: list[tuple[Fraction, Fraction, str, int]] = []
    evaluations = 0
    chart = "u"
    while stack:
        lo, hi = stack.pop()
        U, V = path.enclose(B, lo, hi)
        evaluations += 1
        su, sv = B.sign(U), B.sign(V)
        if not (su or sv) and taylor is not None and hi - lo < (b - a) / 64:
            U, V = taylor(B, lo, hi)
            evaluations += 1
            su, sv = B.sign(U), B.sign(V)
        if su or sv:
            if not (su if chart == "u" else sv):  # keep the chart while it works
                chart = "v" if chart == "u" else "u"
            pieces.append((lo, hi, chart, su if chart == "u" else sv))
            if len(pieces) > max_pieces:  # rounding-limited: more precision, fewer pieces
                raise _Unresolved(lo, evaluations)
            continue
        mid = (lo + hi) / 2
        if hi - lo < min_width or evaluations > budget + 4 * len(pieces):
            raise _Unresolved(lo, evaluations)
        u0, v0 = path.value(B, mid)
        evaluations += 1
        (lu, ru), (lv, rv) = B.resolution(u0), B.resolution(v0)
        if max(lu, lv) <= 4 * max(ru, rv):  # the value itself is lost in rounding
            raise _Unresolved(mid, evaluations)
        stack.append((mid, hi))
        stack.append((lo, mid))
    return pieces, evaluations


def _local(path, B: Backend, t: Fraction, chart: str):
    """The chart's atan term at t (exactly 0 when the other part is an exact zero)."""
    u, v = path.value(B, t)
    num, den = (v, u) if chart == "u" else (u, v)
    if B.sign(den) == 0:
        raise _Unresolved(t, 1)
    if B.is_zero(num):
        return None  # exactly zero
    term = B.atan(num / den)
    return term if chart == "u" else -term


def _chain_pieces(chain: Chain, B: Backend, max_pieces: int):
    """Pieces of every segment in traversal order: (segment, lo, hi, chart, sign)."""
    out, evaluations = [], 0
    for k, (fn, a, b, rev) in enumerate(chain.segments):
        pieces, ev = _subdivide(fn, B, a, b, max_pieces)
        evaluations += ev
        if rev:
            pieces.reverse()
        out += [(k, *p) for p in pieces]
    return out, evaluations


def argument_increment(path, a=None, b=None, *, bits: int = 53, max_bits: int = 1024,
                       use_flint: bool | None = None,
                       max_pieces: int = 20_000) -> ArgumentCertificate:
    """Certified increment of arg f along a path: f(γ(t)) for t from a to b, or a
    :class:`Chain` of segments (such as :func:`finitized_axis`).

    Parameters
    ----------
    path : Chain, PolynomialPath, or an object with ``enclose(B, lo, hi)`` and
        ``value(B, t)``
        The function along the path.
    a, b : rational, optional
        The parameter interval for a single path (not for a chain).
    bits : int
        Starting working precision (53 = double-width balls).
    max_bits : int
        Cap; past it :class:`~symstab.errors.PrecisionError` is raised.
    use_flint : bool or None
        Force or forbid python-flint (default: use it when installed).
    max_pieces : int
        Pieces of one segment allowed at one precision before it is raised.

    Returns
    -------
    ArgumentCertificate
        ``quarters`` (the exact part, in units of π/2), the enclosure ``turns`` of
        2Φ/π, whether it is ``exact``, the pieces, the precision and the evaluations.

    Examples
    --------
    >>> cert = argument_increment(finitized_axis([1, 3, 3, 1]), bits=53)   # (λ + 1)³
    >>> cert.quarters, cert.exact, cert.margin
    (3, True, 1.0)
    >>> lo, hi = argument_increment(imaginary_axis([1, 1]), 0, 1).turns  # arg(1 + i) = π/4
    >>> lo <= 0.5 <= hi and hi - lo < 1e-15
    True
    """
    if isinstance(path, Chain):
        chain = path
    else:
        a, b = Fraction(a), Fraction(b)
        if not a < b:
            raise ValueError("need a < b")
        chain = Chain([(path, a, b, False)])
    spent = 0
    while True:
        with backend(bits, use_flint) as B:
            try:
                pieces, evaluations = _chain_pieces(chain, B, max_pieces)
                fn0, a0, b0, rev0 = chain.segments[0]
                fn1, a1, b1, rev1 = chain.segments[-1]
                start = _local(fn0, B, b0 if rev0 else a0, pieces[0][3])
                end = _local(fn1, B, a1 if rev1 else b1, pieces[-1][3])
            except _Unresolved as stuck:
                spent += stuck.evaluations
                if bits >= max_bits:
                    raise PrecisionError(
                        f"cannot separate the function from 0 near parameter "
                        f"{float(stuck.where):.17g} at {bits} bits: a zero on the path, or "
                        f"within rounding of it", value=bits) from None
                bits = min(2 * bits, max_bits)
                continue
            quarters = 0
            for p1, p2 in zip(pieces, pieces[1:], strict=False):
                (c1, s1), (c2, s2) = p1[3:], p2[3:]
                if c1 != c2:  # switch at the shared point: ±sign(u·v) quarter turns
                    quarters += s1 * s2 if c1 == "u" else -s1 * s2
                # a reversed segment visits its pieces backwards: same rule, same point
            first, last = pieces[0][3:], pieces[-1][3:]
            assert (_BASE[first] + quarters - _BASE[last]) % 4 == 0
            exact = start is None and end is None
            if exact:
                turns = (float(quarters), float(quarters))
            else:
                zero = B.num(Fraction(0))
                local = (end if end is not None else zero) - (start if start is not None else zero)
                lo, hi = B.bounds(local * 2 / B.pi())
                turns = (quarters + lo, quarters + hi)
            to_t = getattr(chain, "to_t", None)
            report = tuple(
                (to_t(k, lo), to_t(k, hi), c, sg) if to_t is not None else (lo, hi, c, sg)
                for k, lo, hi, c, sg in pieces)
            if to_t is not None:
                report = tuple((min(lo, hi), max(lo, hi), c, sg) for lo, hi, c, sg in report)
            return ArgumentCertificate(quarters=quarters, turns=turns, exact=exact, bits=bits,
                                       backend=B.name, pieces=report,
                                       evaluations=evaluations + spent + 2)
