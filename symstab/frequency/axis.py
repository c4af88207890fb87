"""Shared ground of the frequency criteria: exact axis polynomials and certified counts.

p(iω) = u(ω) + i·v(ω) as exact polynomials in ω, their non-negative real roots (exact
isolation), the certified argument count of a polynomial on the finitized axis, and of
a retarded quasi-polynomial on the axis with an exact tail past a cut-off frequency.
Used by :mod:`symstab.frequency.hodograph` (Mikhailov, interlacing, counts right of a line) and
:mod:`symstab.frequency.loops` (Nyquist, margins).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from fractions import Fraction

import sympy as sp

from ..errors import InputError, PrecisionError, SymstabError
from ..exact.cauchy import inertia_of_coefficients
from ..exact.realroots import (
    RealRoot,
    real_roots,
    refine_interval,
    refined_midpoints,
    square_free_coefficients,
)
from ..input.limits import MAX_CHAIN_TURNS, MAX_DELAY_TURNS, check_magnitude
from ..input.models import Polynomial, QuasiPolynomial, as_fraction
from ..input.numbers import irrational_constant, mp_constant, mp_context
from ..input.parse import as_polynomial, parse_expr
from ..numeric.argument import (
    Chain,
    QuasiAxisPath,
    argument_increment,
    axis_parts,
    delay_value,
    exact_value,
    finitized_axis,
    imaginary_axis,
    reversed_axis,
    shift_poly,
)
from ..numeric.intervals import HAVE_FLINT, backend, exp_upper, product_upper, sqrt_upper
from ..results import ArgumentCertificate
from .neutral import is_neutral, neutral_cut, schur_cut

__all__ = [
    "refined_fractions", "values_near", "signs_on", "integer_coefficients",
    "OMEGA", "Values", "numeric_polynomial", "bound_cut", "has_constants",
    "fraction_coefficients", "quasi_fractions",
    "axis_uv", "integer_poly", "nonnegative_roots", "axis_frequencies", "polynomial_count",
    "exact_count", "has_exp", "has_irrational_constant", "poly_of", "padded_sum", "abs2",
    "cut_frequency",
    "quasi_count",
    "qpoly", "refined_root", "refined_roots", "critical_delay_check", "certified_right",
]

OMEGA = sp.Symbol("omega", real=True)


Values = Mapping[object, object] | None


def numeric_polynomial(f: object, var, at: Values, what: str) -> Polynomial:
    p = as_polynomial(f, var, at=at)
    if not p.is_numeric:
        raise InputError(f"{what} needs numeric coefficients; {p} has parameters "
                         f"{', '.join(map(str, p.params))} (use conditions() or region(), "
                         "or give values with at=)", value=f)
    return p


def fraction_coefficients(p: Polynomial) -> list[Fraction]:
    return check_magnitude([as_fraction(c) for c in p.coeffs], "coefficient")


def quasi_fractions(q: QuasiPolynomial):
    """(P0, [(P_j, τ_j), …]) of a numeric quasi-polynomial, as Fractions (an irrational
    coefficient or delay as its exact sympy constant, which the engines enclose)."""
    def coefficients(cs):
        values = [exact_value(c) for c in cs]
        check_magnitude([v for v in values if isinstance(v, Fraction)], "coefficient")
        return values

    P0 = coefficients(q.terms[0][1])
    return P0, [(coefficients(cs), delay_value(t)) for t, cs in q.terms[1:]]


def has_constants(P0, delayed) -> bool:
    """Whether a coefficient is an irrational constant (then the cut-off comes from
    coefficient bounds and the exact checks on |P|² are skipped)."""
    return any(not isinstance(c, Fraction) for c in P0) or any(
        not isinstance(c, Fraction) for p, _ in delayed for c in p)


def bound_cut(P0, delayed) -> Fraction:
    """:func:`neutral_cut` for coefficients given as exact constants: rational bounds of
    their moduli from balls (|p_n| from below, the others from above)."""
    with backend(64) as B:
        def upper(c):
            lo, hi = B.exact_bounds(B.constant(c))
            return max(abs(lo), abs(hi))

        lo, hi = B.exact_bounds(B.constant(P0[0]))
        lead = Fraction(0) if lo <= 0 <= hi else min(abs(lo), abs(hi))
        if lead == 0:
            raise PrecisionError("the leading coefficient is not certified nonzero",
                                 value=P0[0])
        return neutral_cut([lead] + [upper(c) for c in P0[1:]],
                           [[upper(c) for c in p] for p, _ in delayed])


def axis_uv(p: Polynomial) -> tuple[sp.Poly, sp.Poly]:
    """u(ω), v(ω) with p(iω) = u + i·v, exact polynomials in ω."""
    u, v = axis_parts(fraction_coefficients(p))
    return qpoly(u), qpoly(v)


def integer_poly(q: sp.Poly) -> sp.Poly:
    return q.clear_denoms()[1].set_domain(sp.ZZ) if q.degree() > 0 else q


def integer_coefficients(q: sp.Poly) -> list[int]:
    """The coefficients of :func:`integer_poly` (highest first) as Python integers,
    without building the sympy polynomial (a sixth of a small margins call went to
    sympy's option processing there)."""
    cs = [as_fraction(c) for c in q.all_coeffs()]
    den = math.lcm(*(c.denominator for c in cs))
    return [c.numerator * (den // c.denominator) for c in cs]


def nonnegative_roots(q: sp.Poly) -> list:
    """The roots ω ≥ 0 of a real polynomial, exactly (RealRoots, ascending).

    Axis polynomials are even or odd in ω (|M(iω)|², Re and Im parts of products):
    then q = ω^e·g(ω²) and the roots are √x for the roots x ≥ 0 of g — isolated at half
    the degree (flint's complex_roots of a degree-80 polynomial was most of the cost of
    margins at n = 40)."""
    if q.is_zero or q.degree() <= 0:
        return []
    coeffs = integer_coefficients(q)
    n = len(coeffs) - 1
    parity = {(n - k) % 2 for k, c in enumerate(coeffs) if c}
    if len(parity) == 1 and n >= 4:
        return _square_roots(coeffs, parity.pop())
    return [r for r in real_roots(integer_poly(q))
            if r.lo >= 0 or (r.hi >= 0 and bool(r.value >= 0))]


def _square_roots(coeffs: list[int], odd: int) -> list:
    """Roots ω ≥ 0 of q(ω) = ω^odd·g(ω²) (coefficients of q highest first, only powers
    of one parity present)."""
    n = len(coeffs) - 1
    g = [c for k, c in enumerate(coeffs) if (n - k) % 2 == odd]  # g(x), highest first
    while g and g[-1] == 0:  # ω² divides: more zero roots
        g.pop()
        odd = 1
    x = sp.Symbol("x")  # ω² (a CRootOf prints its polynomial in x)
    out = [RealRoot(sp.Integer(0), Fraction(0), Fraction(0))] if odd else []
    if len(g) < 2:
        return out
    xs = [r for r in real_roots(sp.Poly(g, x, domain=sp.ZZ))  # g(0) ≠ 0: no root at 0
          if r.hi > 0 and (r.lo >= 0 or bool(r.value > 0))]
    x_ivs = [(r.lo, r.hi) for r in xs]
    if x_ivs and x_ivs[0][0] <= 0 < x_ivs[0][1]:  # a lower end above 0: ω = 0 stays apart
        sq = [int(c) for c in sp.Poly(g, x, domain=sp.ZZ).sqf_part().all_coeffs()]
        lo, hi = x_ivs[0]
        k = 8
        while lo <= 0:
            lo, hi = refine_interval(sq, lo, hi, k)
            k *= 2
        x_ivs[0] = (lo, hi)
    bits = 64
    while True:
        ivs = [(_sqrt_bound(a, bits, False), _sqrt_bound(b, bits, True)) for a, b in x_ivs]
        ends = [(Fraction(0), Fraction(0))] * bool(out) + ivs
        if all(a[1] < b[0] for a, b in zip(ends, ends[1:], strict=False)):
            break
        bits *= 2
    for r, (lo, hi) in zip(xs, ivs, strict=True):
        tight = None
        if r.lo == r.hi:
            root = sp.sqrt(sp.Rational(r.lo.numerator, r.lo.denominator))
            if root.is_Rational:
                lo = hi = Fraction(int(root.p), int(root.q))
        elif r.tight is not None and r.tight[0] > 0:  # √ of flint's ball, for refinement
            tight = (max(lo, _sqrt_bound(r.tight[0], 2 * bits, False)),
                     min(hi, _sqrt_bound(r.tight[1], 2 * bits, True)))
        out.append(RealRoot(_Sqrt(r), lo, hi, tight))
    return out


class _Sqrt:
    """√ of a RealRoot's value, built on first use."""

    __slots__ = ("r",)

    def __init__(self, r) -> None:
        self.r = r

    def __call__(self) -> sp.Expr:
        return sp.sqrt(self.r.value)


def _sqrt_bound(q: Fraction, bits: int, upper: bool) -> Fraction:
    """A rational ≤ √q (or ≥ √q with ``upper``) within 2^−bits relative."""
    if q <= 0:
        return Fraction(0)
    p, d = q.numerator, q.denominator
    scale = 4 ** bits
    s = math.isqrt(p * d * scale)  # √(p/d) = √(p d)/d
    if upper and s * s != p * d * scale:
        s += 1
    return Fraction(s, d * 2**bits)


def axis_frequencies(p: Polynomial) -> tuple[sp.Expr, ...]:
    """The exact ω ≥ 0 with p(iω) = 0: the non-negative real roots of gcd(u, v)."""

    if HAVE_FLINT:  # the common case, gcd = 1, without building sympy polynomials
        import flint

        a, b = axis_parts(fraction_coefficients(p))
        def fq(c):
            return flint.fmpq_poly([flint.fmpq(x.numerator, x.denominator) for x in c])
        fa, fb = fq(a), fq(b)
        if not fa.is_zero() and not fb.is_zero() and fa.gcd(fb).degree() == 0:
            return ()
    u, v = axis_uv(p)
    g = u.gcd(v)
    return tuple(r.value for r in nonnegative_roots(g))


def polynomial_count(coeffs: list[Fraction], use_flint) -> ArgumentCertificate:
    """Certified m for a polynomial (coefficients highest first) on the finitized axis.

    arg p = Σ m_i·arg p_i for the square-free factorisation p = c·Π p_i^(m_i) (exact,
    over QQ), so each factor is counted separately: a repeated root near the axis is
    then a simple one, instead of a flat zero of order m that rounding cannot resolve.
    """
    x = sp.Dummy("x")
    poly = sp.Poly([sp.Rational(c.numerator, c.denominator) for c in coeffs], x, domain=sp.QQ)
    _, factors = poly.sqf_list()
    if len(factors) == 1 and factors[0][1] == 1:
        return argument_increment(finitized_axis(coeffs), use_flint=use_flint)
    certs = [(argument_increment(finitized_axis([as_fraction(c) for c in f.all_coeffs()]),
                                 use_flint=use_flint), m) for f, m in factors if f.degree() > 0]
    quarters = sum(m * c.quarters for c, m in certs)
    return ArgumentCertificate(
        quarters=quarters, turns=(float(quarters), float(quarters)), exact=True,
        bits=max(c.bits for c, _ in certs), backend=certs[0][0].backend,
        pieces=tuple(p for c, _ in certs for p in c.pieces),
        evaluations=sum(c.evaluations for c, _ in certs))


def exact_count(coeffs: list[Fraction], use_flint=None, inertia=None) -> ArgumentCertificate:
    """m = 2Φ/π of a polynomial with no imaginary-axis root (coefficients highest first),
    exactly and without sampling: Φ over ω ∈ [0, ∞) is (π/2)(n − 2R), and the number R
    of right-half-plane roots is the Cauchy index of v/u, here from the exact inertia
    (Routh signs certified by balls, the exact Sturm sequence as fallback), or the
    ``inertia`` the caller already has."""
    if inertia is None:
        inertia, _ = inertia_of_coefficients(coeffs, use_flint=use_flint)
    if inertia.imaginary:  # pragma: no cover - callers remove axis roots first
        raise PrecisionError("a root on the imaginary axis: the increment is undefined",
                             value=coeffs)
    m = inertia.left - inertia.right
    return ArgumentCertificate(quarters=m, turns=(float(m), float(m)), exact=True, bits=0,
                               backend="exact", method="cauchy")


def has_exp(f) -> bool:
    """Whether a typed equation has a delay factor: an exponential of an expression in
    the variables (exp(1) = e is a constant, not a delay)."""
    if isinstance(f, str):
        if "exp" not in f and "e^" not in f and "E" not in f:
            return False
        try:
            f = parse_expr(f).expr
        except SymstabError:
            return True  # the delay parser says what is wrong with it
    if isinstance(f, sp.Basic):
        return any(a.free_symbols for e in f.atoms(sp.exp) for a in e.args) or any(
            e.base is sp.E and e.exp.free_symbols for e in f.atoms(sp.Pow))
    return False


def has_irrational_constant(f) -> bool:
    """Whether a typed equation has an irrational constant (√2, π) — for the criteria
    that take one through the certified count."""
    if isinstance(f, str):
        f = parse_expr(f).expr
    return isinstance(f, sp.Basic) and irrational_constant(f) is not None


def poly_of(coeffs, var) -> Polynomial:
    return Polynomial(tuple(sp.Rational(c) for c in coeffs), var)


def padded_sum(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
    n = max(len(a), len(b))
    a = [Fraction(0)] * (n - len(a)) + a
    b = [Fraction(0)] * (n - len(b)) + b
    out = [x + y for x, y in zip(a, b, strict=True)]
    while len(out) > 1 and out[0] == 0:
        out.pop(0)
    return out


def abs2(coeffs: list[Fraction]) -> sp.Poly:
    """|p(iω)|² as an exact polynomial in ω (coefficients highest first)."""
    u, v = (qpoly(c) for c in axis_parts(coeffs))
    return u**2 + v**2


def cut_frequency(P0: list[Fraction], delayed: list[list[Fraction]],
                   scales: list[Fraction] | None = None) -> Fraction:
    """A rational Ω ≥ 1 with Σ_j c_j|P_j(iω)| < |P0(iω)| for every ω ≥ Ω (retarded), the
    c_j ≥ 0 given by rational upper bounds of their squares ``scales`` (default 1):
    past the largest positive root of |P0|² − J·Σ_j scale_j|P_j|² (Cauchy–Schwarz:
    then (Σ c_j|P_j|)² ≤ J Σ c_j²|P_j|² < |P0|²), isolated exactly."""
    h = abs2(P0)
    scales = scales or [Fraction(1)] * len(delayed)
    for p, c in zip(delayed, scales, strict=True):
        h = h - len(delayed) * sp.Rational(c.numerator, c.denominator) * abs2(p)
    roots = nonnegative_roots(h)
    top = max((r.hi for r in roots), default=Fraction(0))

    return max(Fraction(1), Fraction(math.ceil(top * 17) + 1, 16))  # a short rational


def quasi_count(P0: list[Fraction], delayed: list[tuple[list[Fraction], Fraction]],
                 use_flint, sigma: Fraction = Fraction(0), cut: Fraction | None = None):
    """Certified m = 2Φ/π of g(iω) = f(σ + iω), ω ∈ [0, ∞), f = P0 + Σ_j P_j e^{−λτ_j}:
    the engine on [0, Ω], then the exact tail: g = P0(σ + iω)(1 + r) with |r| < 1 beyond
    Ω, so the rest is P0's increment (certified, in μ = 1/ω) minus the principal
    Arg(1 + r(Ω)).  m = n − 2·(roots with Re λ > σ)."""

    P0s = shift_poly(P0, sigma) if sigma else P0
    shifted = [shift_poly(p, sigma) if sigma else p for p, _ in delayed]
    scales = [exp_upper(product_upper(-2 * sigma, t)) for _, t in delayed] if sigma else None
    # a neutral equation on a shifted line: near the chains' line the bound Ω grows
    # without limit, and a count that cannot be reached there is uncertain, not bad input
    near_chain = bool(sigma) and is_neutral(P0, delayed)
    schur = None
    if cut is not None:
        omega = cut
    elif is_neutral(P0, delayed) and not has_constants(P0s, [(p, 0) for p in shifted]):
        # the bound on all of |λ| ≥ Ω, Re λ ≥ σ (not only the axis): the delayed terms
        # scaled by upper bounds of e^{−στ_j}; the callers checked strong stability or a
        # stable commensurate difference polynomial (then f = P0·D·(1 + e) past Ω)
        factors = [sqrt_upper(x) for x in scales] if sigma else [Fraction(1)] * len(shifted)
        try:
            omega = neutral_cut(P0s, [[c * m for c in p] for p, m in
                                      zip(shifted, factors, strict=True)])
        except ValueError:
            schur = schur_cut(P0, delayed, sigma)
            if schur is None:
                error = PrecisionError if near_chain else InputError
                raise error(f"the difference operator's root chains reach Re lambda = "
                            f"{float(sigma):g} (within the bounds' rounding): the count "
                            "right of it is not finite or not certifiable",
                            value=float(sigma)) from None
            omega = schur.omega
    elif has_constants(P0s, [(p, 0) for p in shifted]):
        omega = bound_cut(P0s, [(p, 0) for p in shifted]) if not sigma else \
            bound_cut(P0s, [([c * s for c in p], 0) for p, s in
                            zip(shifted, [sqrt_upper(x) for x in scales], strict=True)])
    else:
        omega = cut_frequency(P0s, shifted, scales)
    turns_of_delay = float(omega) * float(max((t for _, t in delayed), default=0)) / (2 * math.pi)
    if turns_of_delay > MAX_CHAIN_TURNS and near_chain:
        raise PrecisionError(f"Re lambda = {float(sigma):g} is too near the neutral chains' "
                             f"line: the certified count would follow {turns_of_delay:.3g} "
                             f"turns of e^(-i omega tau) within reach of the chains' roots, "
                             f"beyond the documented {MAX_CHAIN_TURNS}", value=float(sigma))
    if turns_of_delay > MAX_DELAY_TURNS:
        raise InputError(f"the certified count follows e^(-i omega tau) up to omega = "
                         f"{float(omega):.3g}, where the delayed terms stop dominating: "
                         f"{turns_of_delay:.3g} turns, beyond the documented "
                         f"{MAX_DELAY_TURNS} (a gain or delay that large; rescale)",
                         value=float(omega))
    head = argument_increment(QuasiAxisPath([(P0, 0), *delayed], sigma), 0, omega,
                              use_flint=use_flint)
    tail = argument_increment(Chain([(reversed_axis(P0s), 0, 1 / omega, True)]),
                              use_flint=use_flint)
    parts = [head, tail]
    if schur is not None:  # the branch of arg D continuous on the disc, D(z) > 0 at z real
        D = QuasiAxisPath(schur.terms, sigma)
        parts.append(argument_increment(D, 0, omega, use_flint=use_flint))
    bits = max(c.bits for c in parts)
    with backend(bits, use_flint) as B:  # principal Arg(1 + r), r = Σ P_j e/P0, or of
        a, b = QuasiAxisPath(delayed, sigma).value(B, omega)  # (1 + r)/D
        c, d = imaginary_axis(P0s).value(B, omega)
        den = c * c + d * d
        re, im = 1 + (a * c + b * d) / den, (b * c - a * d) / den
        if schur is not None:
            x, y = D.value(B, omega)
            n2 = x * x + y * y
            re, im = (re * x + im * y) / n2, (im * x - re * y) / n2
        assert B.sign(re) > 0
        lo, hi = B.bounds(B.atan(im / re) * 2 / B.pi())
    d_lo, d_hi = parts[2].turns if schur is not None else (0.0, 0.0)
    turns = (math.nextafter(head.turns[0] + tail.turns[0] - hi - d_hi, -math.inf),
             math.nextafter(head.turns[1] + tail.turns[1] - lo - d_lo, math.inf))
    quarters = head.quarters + tail.quarters - (parts[2].quarters if schur is not None else 0)
    cert = ArgumentCertificate(quarters=quarters, turns=turns,
                               exact=False, bits=bits, backend=head.backend,
                               pieces=tuple(x for c in parts for x in c.pieces),
                               evaluations=sum(c.evaluations for c in parts) + 1)
    return cert, omega


def certified_right(cert: ArgumentCertificate, n: int, value: object) -> int:
    """The number of right-half-plane roots (n − m)/2 from a certified m = 2Φ/π of a
    degree-n (quasi-)polynomial; PrecisionError unless m is certain and consistent."""
    m = cert.nearest
    if cert.margin <= 0 or (n - m) % 2 or m > n:
        raise PrecisionError(f"the count is not certain (m in {cert.turns})", value=value)
    return (n - m) // 2


def qpoly(coeffs: list[Fraction]) -> sp.Poly:
    """An exact polynomial in ω from coefficients lowest degree first."""
    QQ = sp.QQ
    return sp.Poly.from_list([QQ(x.numerator, x.denominator) for x in reversed(coeffs)],
                             OMEGA, domain=QQ)


def refined_roots(poly: sp.Poly, roots: list, ctx) -> list:
    """The roots isolated by ``roots`` (RealRoots of poly) to ctx's precision, as mpf:
    certified (flint's isolating balls, or exact bisection), never a non-converging
    iteration."""
    return [ctx.mpf(m.numerator) / m.denominator
            for m in refined_fractions(poly, roots, ctx.prec + 8)]


def refined_fractions(poly: sp.Poly, roots: list, bits: int) -> list[Fraction]:
    """The rationals of :func:`refined_roots`: within 2^−bits·max(1, |x|) of each root."""
    if not roots:
        return []
    coeffs = square_free_coefficients(integer_coefficients(poly))
    return refined_midpoints(coeffs, [r.tight or (r.lo, r.hi) for r in roots], bits)


def values_near(polys: Sequence[sp.Poly], xs: Sequence[Fraction], bits: int) -> list | None:
    """For each rational x of ``xs``: balls (python-flint ``arb``) holding each rational
    polynomial's values on x ± 2^−bits·max(1, |x|) — where :func:`refined_fractions`
    puts a root, so that a sign read from a ball that excludes 0 is the sign at the
    root; None without flint.  The polynomials are turned into arb polynomials once."""
    if not HAVE_FLINT:
        return None
    import flint

    def fq(c: Fraction):
        return flint.fmpq(c.numerator, c.denominator)

    old = flint.ctx.prec
    flint.ctx.prec = bits + 16
    try:
        balls = [flint.arb_poly([flint.arb(flint.fmpq(int(c.p), int(c.q)))
                                 for c in reversed(p.all_coeffs())]) for p in polys]
        out = []
        for x in xs:
            rad = Fraction(max(1, abs(x))) / 2**bits
            ball = flint.arb(fq(x)).union(flint.arb(fq(x + rad))).union(flint.arb(fq(x - rad)))
            out.append([f(ball) for f in balls])
        return out
    finally:
        flint.ctx.prec = old


def signs_on(poly: sp.Poly, intervals: Sequence[tuple[Fraction, Fraction]]
             ) -> list[int] | None:
    """The sign of a rational polynomial on each closed interval where flint's balls make
    it certain (the mean-value form p(m) + p'(X)·(X − m)), 0 where they do not; None
    without flint.  Used to drop roots before refining them: a root of Im(K N conj M)
    where Re > 0 is no phase crossover."""
    if not HAVE_FLINT or poly.is_zero:
        return None
    import flint

    coeffs = [Fraction(int(c.p), int(c.q)) for c in poly.all_coeffs()]
    bits = max((max(abs(c.numerator), c.denominator).bit_length() for c in coeffs),
               default=0)
    old = flint.ctx.prec
    flint.ctx.prec = bits + 64
    try:
        f = flint.arb_poly([flint.arb(flint.fmpq(c.numerator, c.denominator))
                            for c in reversed(coeffs)])
        df = f.derivative()
        out = []
        for lo, hi in intervals:
            m = (lo + hi) / 2
            mid = flint.arb(flint.fmpq(m.numerator, m.denominator))
            r = (hi - lo) / 2
            dev = flint.arb(0, flint.arb(flint.fmpq(r.numerator, r.denominator)).upper())
            X = flint.arb(flint.fmpq(lo.numerator, lo.denominator)).union(
                flint.arb(flint.fmpq(hi.numerator, hi.denominator)))
            v = f(mid) + df(X) * dev
            out.append(1 if v > 0 else -1 if v < 0 else 0)
        return out
    finally:
        flint.ctx.prec = old


def refined_root(poly: sp.Poly, r, ctx):
    """One root of :func:`refined_roots`."""
    return refined_roots(poly, [r], ctx)[0]


def critical_delay_check(M, KN, tau) -> None:
    """With a delay, closed-loop roots on the axis can only sit where |M| = |K N|; if
    one is there to 45 digits the count is undefined: say so instead of guessing."""

    ctx = mp_context(60)
    h = abs2(M) - abs2(KN)
    m_c = [ctx.mpf(c.numerator) / c.denominator for c in M]
    n_c = [ctx.mpf(c.numerator) / c.denominator for c in KN]
    t = mp_constant(ctx, tau)
    for r in nonnegative_roots(h):
        w = refined_root(h, r, ctx)
        scale = abs(ctx.polyval(m_c, 1j * w))
        f = ctx.polyval(m_c, 1j * w) + ctx.polyval(n_c, 1j * w) * ctx.exp(-1j * w * t)
        if abs(f) < ctx.mpf(10) ** -45 * (1 + scale):
            raise PrecisionError(
                f"the closed loop has a root on the imaginary axis at omega = "
                f"{ctx.nstr(w, 15)} (|f| < 1e-45 there): the delay is critical and the "
                "Nyquist plot passes through -1", value=r.value)
