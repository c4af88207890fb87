"""Frequency criteria (P4–P6, P9): Mikhailov's hodograph and its interlacing form.

The count is the certified argument increment of :mod:`symstab.numeric.argument` on the
finitized axis (exact in units of π/2), the paper's ODE (3) for comparison, or the exact
Cauchy index.  A root on the imaginary axis is found exactly first (gcd of u and v) and
reported, never turned into a count.
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Literal

import numpy as np
import sympy as sp

from .errors import DegenerateError, InputError, PrecisionError
from .exact.cauchy import inertia_of_coefficients, verdict_of
from .exact.realroots import real_roots
from .limits import check_digits, check_dps, check_magnitude, check_positive_real
from .models import Polynomial, QuasiPolynomial, TransferFunction, as_fraction
from .numeric.argument import (
    Chain,
    QuasiAxisPath,
    _axis_parts,
    argument_increment,
    finitized_axis,
    finitized_polynomial,
    imaginary_axis,
    reversed_axis,
)
from .numeric.intervals import backend
from .parse import as_polynomial, as_quasi_polynomial, as_transfer_function, coerce_number
from .results import (
    ArgumentCertificate,
    Inertia,
    Interlacing,
    Margins,
    Mikhailov,
    Nyquist,
    Verdict,
    verdict_from_inertia,
)

__all__ = ["mikhailov", "interlacing", "nyquist", "margins", "roots_right_of"]

OMEGA = sp.Symbol("omega", real=True)
Values = Mapping[object, object] | None


def _numeric(f: object, var, at: Values, what: str) -> Polynomial:
    p = as_polynomial(f, var, at=at)
    if not p.is_numeric:
        raise InputError(f"{what} needs numeric coefficients; {p} has parameters "
                         f"{', '.join(map(str, p.params))} (use conditions() or region(), "
                         "or give values with at=)", value=f)
    return p


def _fractions(p: Polynomial) -> list[Fraction]:
    return check_magnitude([as_fraction(c) for c in p.coeffs], "coefficient")


def _quasi_fractions(q: QuasiPolynomial):
    """(P0, [(P_j, τ_j), …]) of a numeric quasi-polynomial, as Fractions."""
    P0 = check_magnitude([as_fraction(c) for c in q.terms[0][1]], "coefficient")
    return P0, [(check_magnitude([as_fraction(c) for c in cs], "coefficient"),
                 as_fraction(t)) for t, cs in q.terms[1:]]


def _loop(W, var, gain, delay):
    """(tf, K, M, K·N, τ) of an open loop K·W·e^{−λτ}, exact (for nyquist and margins)."""
    tf = as_transfer_function(W, var, delay=delay)
    K, _ = coerce_number(gain)
    if not K.is_Rational:
        raise InputError(f"gain must be a number, got {gain!r}", value=gain)
    Kf = as_fraction(K)
    M = check_magnitude([as_fraction(c) for c in tf.den], "denominator coefficient")
    KN = check_magnitude([Kf * as_fraction(c) for c in tf.num], "coefficient of K N")
    return tf, K, M, KN, check_magnitude([as_fraction(tf.delay)], "delay")[0]


def _uv(p: Polynomial) -> tuple[sp.Poly, sp.Poly]:
    """u(ω), v(ω) with p(iω) = u + i·v, exact polynomials in ω."""
    u, v = _axis_parts(_fractions(p))
    return _qpoly(u), _qpoly(v)


def _integer_poly(q: sp.Poly) -> sp.Poly:
    return q.clear_denoms()[1].set_domain(sp.ZZ) if q.degree() > 0 else q


def _nonnegative_roots(q: sp.Poly) -> list:
    if q.is_zero or q.degree() <= 0:
        return []
    return [r for r in real_roots(_integer_poly(q)) if r.hi >= 0 and bool(r.value >= 0)]


def axis_frequencies(p: Polynomial) -> tuple[sp.Expr, ...]:
    """The exact ω ≥ 0 with p(iω) = 0: the non-negative real roots of gcd(u, v)."""
    from .numeric.intervals import HAVE_FLINT

    if HAVE_FLINT:  # the common case, gcd = 1, without building sympy polynomials
        import flint

        a, b = _axis_parts(_fractions(p))
        def fq(c):
            return flint.fmpq_poly([flint.fmpq(x.numerator, x.denominator) for x in c])
        fa, fb = fq(a), fq(b)
        if not fa.is_zero() and not fb.is_zero() and fa.gcd(fb).degree() == 0:
            return ()
    u, v = _uv(p)
    g = u.gcd(v)
    return tuple(r.value for r in _nonnegative_roots(g))


def _samples(path, pieces, count: int = 800) -> tuple[np.ndarray, np.ndarray]:
    """Parameter points: every piece end, each piece refined, ≥ ``count`` in all."""
    edges = sorted({float(a) for a, _, _, _ in pieces} | {float(b) for _, b, _, _ in pieces})
    per = max(2, count // max(1, len(edges) - 1))
    t = np.unique(np.concatenate([np.linspace(a, b, per) for a, b in zip(edges, edges[1:],
                                                                       strict=False)]))
    return t, path.floats(t)


def _raw_samples(p: Polynomial, omega_max: float | None, count: int = 800):
    coeffs = [float(c) for c in p.coeffs]
    if omega_max is None:  # a little past the largest root modulus (Cauchy bound)
        omega_max = 1.2 * (1 + max(abs(c / coeffs[0]) for c in coeffs[1:]))
        omega_max = min(omega_max, 1e6)
    w = np.linspace(0.0, omega_max, count)
    return w, np.polyval(coeffs, 1j * w)


def _polynomial_count(coeffs: list[Fraction], use_flint) -> ArgumentCertificate:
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


def _ode_turns(p: Polynomial, dps: int) -> tuple[float, float]:
    """The paper's ODE (3) on the finitized axis, φ' = (v' cos φ − u' sin φ)/√(u² + v²),
    integrated by mpmath's Taylor method at ``dps`` digits: returns m = 2φ(1)/π."""
    import mpmath

    path = finitized_polynomial(_fractions(p))
    ctx = mpmath.mp.clone()
    ctx.dps = dps
    coeff = [[ctx.mpf(c.numerator) / c.denominator for c in reversed(cs)]
             for cs in (path.u, path.v, path.du, path.dv)]
    u, v, du, dv = coeff

    def rhs(t, phi):
        U, V = ctx.polyval(u, t), ctx.polyval(v, t)
        return (ctx.polyval(dv, t) * ctx.cos(phi) - ctx.polyval(du, t) * ctx.sin(phi)) \
            / ctx.sqrt(U * U + V * V)

    phi0 = ctx.zero if p.coeffs[-1] > 0 else ctx.pi
    sol = ctx.odefun(rhs, 0, phi0)
    return float(2 * (sol(1) - phi0) / ctx.pi), float(ctx.mpf(10) ** (-dps))


def _ode_certificate(p: Polynomial, dps: int | None) -> ArgumentCertificate:
    """Integrate at two precisions; the paper's rule: decide when the error is < 0.5."""
    d = dps or 15
    m1, _ = _ode_turns(p, d)
    m2, _ = _ode_turns(p, d + 10)
    err = abs(m2 - m1)
    cert = ArgumentCertificate(quarters=round(m2), turns=(m2 - err, m2 + err), exact=False,
                               bits=int((d + 10) * 3.33), backend="mpmath", method="ode")
    if err >= 0.5 or cert.margin <= 0.5:
        raise PrecisionError(f"the ODE method did not settle (m = {m2:.6g} ± {err:.2g}); "
                             "raise dps= or use method='certified'", value=m2)
    return cert


def mikhailov(f: object, var: str | sp.Symbol | None = None, *, finitized: bool = True,
              method: Literal["auto", "certified", "ode", "exact", "epsilon"] = "auto",
              at: Values = None, dps: int | None = None, omega_max: float | None = None,
              use_flint: bool | None = None, eps: float | None = None) -> Mikhailov:
    """Mikhailov's criterion (P4, P6): the argument increment of f(iω) for ω from 0 to ∞.

    f of degree n is asymptotically stable iff the hodograph passes m = n quadrants
    counter-clockwise (Φ = nπ/2); in general m = n − 2·(right-half-plane roots).

    Parameters
    ----------
    f : str, sympy expression or Poly, or coefficient sequence
        Numeric coefficients (sequences **highest degree first**).
    var : str or Symbol, optional
        The variable when f has several symbols.
    finitized : bool
        Draw the finite spiral g(t) = (1 − t)^n f(i t/(1 − t)), t ∈ [0, 1] (P6), or
        f(iω) itself over [0, ``omega_max``].  The count is the same: (1 − t)^n > 0.
    method : {"auto", "certified", "ode", "exact", "epsilon"}
        ``"certified"`` (and ``"auto"``): adaptive ball enclosures, exact in units of
        π/2 (for a quasi-polynomial with the exact tail past a cut-off Ω).  ``"ode"``:
        the paper's ODE (3) with mpmath, decided when two precisions agree to better
        than 0.5 in m.  ``"exact"``: Cauchy index (polynomials).  ``"epsilon"``: the
        paper's P8 cut-off at t = 1 − ε (quasi-polynomials; answers only when m is
        within 0.25 of an integer).
    at : mapping, optional
        Values for parameters in f.
    dps : int, optional
        Digits for the ODE method (default 15, checked against dps + 10).
    omega_max : float, optional
        Range of the raw hodograph drawing (default: past the largest root modulus).
    use_flint : bool, optional
        Force or forbid python-flint balls (same answers).
    eps : float, optional
        ε of ``method="epsilon"`` (default 1e-3).

    Returns
    -------
    Mikhailov
        ``angle``, ``turns`` m, ``n``, ``right``, ``verdict``, ``certificate``, samples.

    Examples
    --------
    >>> r = mikhailov("s^3 + 3 s^2 + 3 s + 1")
    >>> r.turns, r.right, r.verdict.name
    (3, 0, 'ASYMPTOTICALLY_STABLE')
    >>> r.angle
    3*pi/2
    >>> mikhailov("s^4 + s^3 + s^2 + 5 s + 1").right
    2
    >>> mikhailov("(s^2 + 4)(s + 1)").on_axis
    (2,)
    """
    if method not in ("auto", "certified", "ode", "exact", "epsilon"):
        raise InputError(f"unknown method {method!r}: use auto, certified, ode, exact or "
                         "epsilon", value=method)
    if dps is not None:
        dps = check_dps(dps)
    if omega_max is not None:
        omega_max = check_positive_real(omega_max, "omega_max", 1e12)
    if eps is not None:
        eps = check_positive_real(eps, "eps", 0.5)
    if isinstance(f, QuasiPolynomial) or (isinstance(f, str | sp.Basic) and _has_exp(f)):
        q = as_quasi_polynomial(f, var, at=at)
        if len(q.terms) > 1:
            return _mikhailov_quasi(q, method, finitized, omega_max, use_flint, dps, eps)
        f = q.delay_free()
    p = _numeric(f, var, at, "mikhailov")
    n = p.degree
    coeffs = _fractions(p)
    fin = finitized_axis(coeffs)
    on_axis = axis_frequencies(p)
    samples: dict[str, np.ndarray] = {}
    raw_w, raw_f = _raw_samples(p, omega_max)
    samples.update(omega=raw_w, f=raw_f)
    if on_axis:
        inertia, simple = inertia_of_coefficients(p.coeffs)
        t = np.linspace(0.0, 1.0, 801)
        samples.update(t=t, g=fin.floats(t))
        return Mikhailov(p, n, None, None, inertia.right, verdict_from_inertia(inertia, simple),
                         on_axis, "exact" if method == "exact" else method, None, finitized,
                         samples)
    cert = None
    if method == "exact":
        inertia, _ = inertia_of_coefficients(p.coeffs, method="cauchy")
        m = n - 2 * inertia.right
    elif method == "ode":
        cert = _ode_certificate(p, dps)
        m = cert.quarters
    else:
        cert = _polynomial_count(coeffs, use_flint)
        assert cert.exact
        m = cert.quarters
    if (n - m) % 2 or not -n <= m <= n:  # cannot happen for a correct count
        raise PrecisionError(f"inconsistent count m = {m} for degree {n}", value=m)
    pieces = cert.pieces if cert is not None and cert.pieces else \
        _polynomial_count(coeffs, use_flint).pieces
    t, g = _samples(fin, pieces)
    samples.update(t=t, g=g)
    right = (n - m) // 2
    verdict = Verdict.ASYMPTOTICALLY_STABLE if right == 0 else Verdict.UNSTABLE
    return Mikhailov(p, n, sp.Integer(m) * sp.pi / 2, m, right, verdict, (),
                     "certified" if method == "auto" else method, cert, finitized, samples)


def _has_exp(f) -> bool:
    if isinstance(f, str):
        return "exp" in f or "e^" in f
    if isinstance(f, sp.Basic):
        return f.has(sp.exp) or f.has(sp.E)
    return False


def _quasi_ode(P0, delayed, omega: Fraction, dps: int) -> float:
    """m over ω ∈ [0, Ω] by the paper's ODE (3), φ' = (v' cos φ − u' sin φ)/√(u² + v²),
    integrated by mpmath's Taylor method at ``dps`` digits."""
    import mpmath

    ctx = mpmath.mp.clone()
    ctx.dps = dps
    terms = [([ctx.mpf(c.numerator) / c.denominator for c in P0], ctx.zero)]
    terms += [([ctx.mpf(c.numerator) / c.denominator for c in p],
               ctx.mpf(t.numerator) / t.denominator) for p, t in delayed]

    def f_and_df(w):
        z = 1j * w
        f = df = ctx.mpc(0)
        for c, tau in terms:
            e = ctx.exp(-z * tau)
            p = ctx.polyval(c, z)
            dp = ctx.polyval([k * a for k, a in zip(range(len(c) - 1, 0, -1), c[:-1],
                                                  strict=True)], z) if len(c) > 1 else 0
            f += p * e
            df += 1j * (dp - tau * p) * e  # d/dω of P(iω) e^{−iωτ}
        return f, df

    def rhs(w, phi):
        f, df = f_and_df(w)
        return (ctx.im(df) * ctx.cos(phi) - ctx.re(df) * ctx.sin(phi)) / abs(f)

    f0 = f_and_df(ctx.zero)[0]
    phi0 = ctx.zero if ctx.re(f0) > 0 else ctx.pi
    sol = ctx.odefun(rhs, 0, phi0)
    end = ctx.mpf(omega.numerator) / omega.denominator
    return float(2 * (sol(end) - phi0) / ctx.pi)


def _epsilon_method(q, P0, delayed, eps, use_flint, finitized) -> Mikhailov:
    """The paper's P8: the delay-free system must be stable; then m over t ∈ [0, 1 − ε]
    (ω up to (1 − ε)/ε) must be close to n.  It claims an answer only when m is within
    0.25 of an integer of the parity of n; the certificate reports m itself."""
    n = q.degree
    base = inertia_of_coefficients(q.delay_free().coeffs)[0]
    e = Fraction(eps).limit_denominator(10**9) if eps is not None else Fraction(1, 1000)
    top = (1 - e) / e
    head = argument_increment(QuasiAxisPath([(P0, 0), *delayed]), 0, top,
                              use_flint=use_flint)
    lo, hi = head.turns
    k = round((lo + hi) / 2)
    if base.right or base.imaginary:
        raise PrecisionError("the epsilon method needs a stable delay-free system "
                             f"(a_k + sum b_kj): it has {base.right} right roots", value=q)
    if hi - lo > 0.1 or abs((lo + hi) / 2 - k) > 0.25 or (n - k) % 2:
        raise PrecisionError(f"the epsilon cut-off did not settle: m = {(lo + hi) / 2:.4g} "
                             f"at t = 1 - {float(e):g}; use method='certified'", value=lo)
    cert = ArgumentCertificate(quarters=head.quarters, turns=head.turns, exact=False,
                               bits=head.bits, backend=head.backend, pieces=head.pieces,
                               evaluations=head.evaluations, method="epsilon")
    right = (n - k) // 2
    verdict = Verdict.ASYMPTOTICALLY_STABLE if right == 0 else Verdict.UNSTABLE
    return Mikhailov(q, n, sp.Integer(k) * sp.pi / 2, k, right, verdict, (), "epsilon", cert,
                     finitized, {})


def _mikhailov_quasi(q: QuasiPolynomial, method: str, finitized: bool, omega_max,
                     use_flint, dps=None, eps=None) -> Mikhailov:
    """Mikhailov's criterion for a retarded quasi-polynomial (P7): N = (n − m)/2 from the
    certified increment on [0, Ω] and the exact tail beyond Ω."""
    if not q.is_numeric:
        raise InputError(f"mikhailov needs numeric delays and coefficients; {q} has "
                         "symbols (give values with at=)", value=q)
    if method not in ("auto", "certified", "ode", "epsilon"):
        raise InputError(f"method {method!r} is for polynomials; quasi-polynomials use "
                         "certified, ode or epsilon", value=method)
    P0, delayed = _quasi_fractions(q)
    if sum(p[-1] for p, _ in delayed) + P0[-1] == 0:
        raise PrecisionError("f(0) = 0: lambda = 0 is a root on the imaginary axis, and the "
                             "count is undefined there", value=q)
    if len(delayed) == 1:
        _closed_loop_axis_check(P0, delayed[0][0], delayed[0][1])
    n = q.degree
    if method == "epsilon":
        return _epsilon_method(q, P0, delayed, eps, use_flint, finitized)
    cert, omega = _quasi_count(P0, delayed, use_flint)
    if method == "ode":  # the paper's ODE (3) on the head [0, Ω], the same exact tail
        head = argument_increment(QuasiAxisPath([(P0, 0), *delayed]), 0, omega,
                                  use_flint=use_flint)
        tail = (cert.turns[0] + cert.turns[1]) / 2 - (head.turns[0] + head.turns[1]) / 2
        ms = [_quasi_ode(P0, delayed, omega, d) + tail for d in ((dps or 15), (dps or 15) + 10)]
        err = abs(ms[1] - ms[0])
        cert = ArgumentCertificate(quarters=round(ms[1]), turns=(ms[1] - err, ms[1] + err),
                                   exact=False, bits=int(((dps or 15) + 10) * 3.33),
                                   backend="mpmath", method="ode")
        if err >= 0.5 or cert.margin <= 0.5:
            raise PrecisionError(f"the ODE method did not settle (m = {ms[1]:.6g} ± {err:.2g})",
                                 value=ms[1])
    m = cert.nearest
    if cert.margin <= 0 or (n - m) % 2 or m > n:
        raise PrecisionError(f"the count is not certain (m in {cert.turns})", value=q)
    right = (n - m) // 2
    path = QuasiAxisPath([(P0, 0), *delayed])
    top = float(omega_max) if omega_max is not None else 2 * float(omega)
    w = np.linspace(0.0, top, 1600)
    t = np.linspace(0.0, 1.0, 2001)[:-1]
    g = (1 - t) ** n * path.floats(t / (1 - t))
    verdict = Verdict.ASYMPTOTICALLY_STABLE if right == 0 else Verdict.UNSTABLE
    return Mikhailov(q, n, sp.Integer(m) * sp.pi / 2, m, right, verdict, (), "certified", cert,
                     finitized, {"omega": w, "f": path.floats(w), "t": t, "g": g})


def interlacing(p: object, var: str | sp.Symbol | None = None, *,
                at: Values = None) -> Interlacing:
    """The interlacing form of Mikhailov's criterion (P5, Hermite–Biehler).

    Parameters
    ----------
    p : str, sympy expression or Poly, or coefficient sequence
        Numeric coefficients (sequences **highest degree first**).
    var : str or Symbol, optional
    at : mapping, optional
        Values for parameters.

    Returns
    -------
    Interlacing
        u(ω), v(ω), their exact non-negative roots, ``alternate`` and ``verdict``.

    Examples
    --------
    >>> r = interlacing("s^3 + 2 s^2 + 3 s + 1")
    >>> r.u_roots, r.v_roots, r.alternate
    ((sqrt(2)/2,), (0, sqrt(3)), True)
    >>> interlacing("s^3 + s^2 + 2 s + 8").alternate
    False
    """
    q = _numeric(p, var, at, "interlacing")
    u, v = _uv(q)
    ur = _nonnegative_roots(u)
    vr = _nonnegative_roots(v)
    both = _nonnegative_roots(u * v) if not (u * v).is_zero else []
    labels = []
    for r in both:
        in_u = any(r.value == x.value for x in ur)
        in_v = any(r.value == x.value for x in vr)
        labels.append("uv" if in_u and in_v else "u" if in_u else "v")
    expected = ["v" if k % 2 == 0 else "u" for k in range(q.degree)]
    alternate = labels == expected and (not both or both[0].value == 0)
    a0, a1 = q.coeffs[-1], q.coeffs[-2]
    if alternate and a0 * a1 > 0:
        verdict = Verdict.ASYMPTOTICALLY_STABLE
    else:
        verdict = verdict_of(q)
    return Interlacing(q, u.as_expr(), v.as_expr(), tuple(r.value for r in ur),
                       tuple(r.value for r in vr), alternate, verdict)


def _poly_of(coeffs, var) -> Polynomial:
    return Polynomial(tuple(sp.Rational(c) for c in coeffs), var)


def _padded_sum(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
    n = max(len(a), len(b))
    a = [Fraction(0)] * (n - len(a)) + a
    b = [Fraction(0)] * (n - len(b)) + b
    out = [x + y for x, y in zip(a, b, strict=True)]
    while len(out) > 1 and out[0] == 0:
        out.pop(0)
    return out


def _abs2(coeffs: list[Fraction]) -> sp.Poly:
    """|p(iω)|² as an exact polynomial in ω (coefficients highest first)."""
    u, v = (_qpoly(c) for c in _axis_parts(coeffs))
    return u**2 + v**2


def _exp_upper(x: Fraction) -> Fraction:
    """A rational upper bound of e^x (for the cut-off on a shifted line)."""
    import mpmath

    ctx = mpmath.mp.clone()
    ctx.dps = 30
    with ctx.workdps(30):
        v = ctx.exp(ctx.mpf(x.numerator) / x.denominator)
    return Fraction(ctx.nstr(v, 25, strip_zeros=False)) * (1 + Fraction(1, 10**18))


def _cut_frequency(P0: list[Fraction], delayed: list[list[Fraction]],
                   scales: list[Fraction] | None = None) -> Fraction:
    """A rational Ω ≥ 1 with Σ_j c_j|P_j(iω)| < |P0(iω)| for every ω ≥ Ω (retarded), the
    c_j ≥ 0 given by rational upper bounds of their squares ``scales`` (default 1):
    past the largest positive root of |P0|² − J·Σ_j scale_j|P_j|² (Cauchy–Schwarz:
    then (Σ c_j|P_j|)² ≤ J Σ c_j²|P_j|² < |P0|²), isolated exactly."""
    h = _abs2(P0)
    scales = scales or [Fraction(1)] * len(delayed)
    for p, c in zip(delayed, scales, strict=True):
        h = h - len(delayed) * sp.Rational(c.numerator, c.denominator) * _abs2(p)
    roots = _nonnegative_roots(h)
    top = max((r.hi for r in roots), default=Fraction(0))
    import math

    return max(Fraction(1), Fraction(math.ceil(top * 17) + 1, 16))  # a short rational


def _quasi_count(P0: list[Fraction], delayed: list[tuple[list[Fraction], Fraction]],
                 use_flint, sigma: Fraction = Fraction(0)):
    """Certified m = 2Φ/π of g(iω) = f(σ + iω), ω ∈ [0, ∞), f = P0 + Σ_j P_j e^{−λτ_j}:
    the engine on [0, Ω], then the exact tail: g = P0(σ + iω)(1 + r) with |r| < 1 beyond
    Ω, so the rest is P0's increment (certified, in μ = 1/ω) minus the principal
    Arg(1 + r(Ω)).  m = n − 2·(roots with Re λ > σ)."""
    from .numeric.argument import shift_poly

    P0s = shift_poly(P0, sigma) if sigma else P0
    shifted = [shift_poly(p, sigma) if sigma else p for p, _ in delayed]
    scales = [_exp_upper(-2 * sigma * t) for _, t in delayed] if sigma else None
    omega = _cut_frequency(P0s, shifted, scales)
    head = argument_increment(QuasiAxisPath([(P0, 0), *delayed], sigma), 0, omega,
                              use_flint=use_flint)
    tail = argument_increment(Chain([(reversed_axis(P0s), 0, 1 / omega, True)]),
                              use_flint=use_flint)
    with backend(head.bits, use_flint) as B:  # principal Arg(1 + r), r = Σ P_j e/P0
        a, b = QuasiAxisPath(delayed, sigma).value(B, omega)
        c, d = imaginary_axis(P0s).value(B, omega)
        den = c * c + d * d
        re, im = 1 + (a * c + b * d) / den, (b * c - a * d) / den
        assert B.sign(re) > 0
        lo, hi = B.bounds(B.atan(im / re) * 2 / B.pi())
    import math

    turns = (math.nextafter(head.turns[0] + tail.turns[0] - hi, -math.inf),
             math.nextafter(head.turns[1] + tail.turns[1] - lo, math.inf))
    cert = ArgumentCertificate(quarters=head.quarters + tail.quarters, turns=turns, exact=False,
                               bits=max(head.bits, tail.bits), backend=head.backend,
                               pieces=head.pieces + tail.pieces,
                               evaluations=head.evaluations + tail.evaluations + 1)
    return cert, omega


def roots_right_of(q: QuasiPolynomial, sigma, use_flint: bool | None = None) -> int:
    """The number of roots with Re λ > σ of a numeric retarded quasi-polynomial (or a
    polynomial given as one), certified: the argument principle on the line Re λ = σ.

    Parameters
    ----------
    q : QuasiPolynomial
    sigma : rational
    use_flint : bool, optional

    Returns
    -------
    int

    Examples
    --------
    >>> from symstab.parse import as_quasi_polynomial
    >>> roots_right_of(as_quasi_polynomial("s + exp(-s)"), -1)   # W_0(−1) pair: Re −0.318
    2
    """
    sigma = Fraction(sigma)
    P0, delayed = _quasi_fractions(q)
    n = q.degree
    if not delayed:
        from .numeric.argument import shift_poly

        inertia, _ = inertia_of_coefficients([sp.Rational(c.numerator, c.denominator)
                                              for c in shift_poly(P0, sigma)])
        if inertia.imaginary:
            raise PrecisionError(f"a root lies on Re lambda = {sigma}", value=sigma)
        return inertia.right
    cert, _ = _quasi_count(P0, delayed, use_flint, sigma)
    m = cert.nearest
    if cert.margin <= 0 or (n - m) % 2 or m > n:
        raise PrecisionError(f"the count right of {sigma} is not certain", value=sigma)
    return (n - m) // 2


def _delay_count(M: list[Fraction], KN: list[Fraction], tau: Fraction, use_flint):
    """The closed loop M + K N e^{−λτ} of :func:`nyquist`: see :func:`_quasi_count`."""
    return _quasi_count(M, [(KN, tau)], use_flint)


def _refined(poly: sp.Poly, r, ctx):
    """The root in the isolating interval of r to ctx's precision, by exact bisection
    (integer sign evaluations: certified, never a non-converging iteration)."""
    from .exact.realroots import _sign_at

    lo, hi = r.lo, r.hi
    if lo != hi:
        coeffs = [int(c) for c in _integer_poly(poly).sqf_part().all_coeffs()]
        s_lo = _sign_at(coeffs, lo)
        eps = Fraction(1, 2 ** (ctx.prec + 8)) * max(1, abs(lo))
        while hi - lo > eps:
            mid = (lo + hi) / 2
            s_mid = _sign_at(coeffs, mid)
            if s_mid == 0:
                lo = hi = mid
                break
            if s_mid == s_lo:
                lo = mid
            else:
                hi = mid
    mid = (lo + hi) / 2
    return ctx.mpf(mid.numerator) / mid.denominator


def _closed_loop_axis_check(M, KN, tau) -> None:
    """With a delay, closed-loop roots on the axis can only sit where |M| = |K N|; if
    one is there to 45 digits the count is undefined: say so instead of guessing."""
    import mpmath

    ctx = mpmath.mp.clone()
    ctx.dps = 60
    h = _abs2(M) - _abs2(KN)
    m_c = [ctx.mpf(c.numerator) / c.denominator for c in M]
    n_c = [ctx.mpf(c.numerator) / c.denominator for c in KN]
    t = ctx.mpf(tau.numerator) / tau.denominator
    for r in _nonnegative_roots(h):
        w = _refined(h, r, ctx)
        scale = abs(ctx.polyval(m_c, 1j * w))
        f = ctx.polyval(m_c, 1j * w) + ctx.polyval(n_c, 1j * w) * ctx.exp(-1j * w * t)
        if abs(f) < ctx.mpf(10) ** -45 * (1 + scale):
            raise PrecisionError(
                f"the closed loop has a root on the imaginary axis at omega = "
                f"{ctx.nstr(w, 15)} (|f| < 1e-45 there): the delay is critical and the "
                "Nyquist plot passes through -1", value=r.value)


def _nyquist_samples(tf: TransferFunction, K, count: int = 1500) -> dict:
    num = [float(c) for c in tf.num]
    den = [float(c) for c in tf.den]
    tau = float(tf.delay)
    def W(w):
        with np.errstate(divide="ignore", invalid="ignore"):
            z = float(K) * np.polyval(num, 1j * w) / np.polyval(den, 1j * w) \
                * np.exp(-1j * w * tau)
        z[~np.isfinite(z) | (np.abs(z) > 1e6)] = np.nan
        return z
    roots = np.abs(np.roots(den)) if len(den) > 1 else np.array([1.0])
    lo = max(1e-3 * max(roots.min(initial=1.0), 1e-6), 1e-6)
    hi = 1e3 * max(roots.max(initial=1.0), 1.0)
    w = np.logspace(np.log10(lo), np.log10(hi), count)
    t = np.linspace(0.0, 1.0, count, endpoint=False)
    wt = t / (1 - t)
    return {"omega": w, "W": W(w), "t": t, "Wt": W(wt)}


def nyquist(W: object, var: str | sp.Symbol | None = None, *, gain: object = 1,
            delay: object = 0, use_flint: bool | None = None) -> Nyquist:
    """Nyquist's criterion (P13) for K·W(λ)·e^{−λτ} in a unit negative-feedback loop.

    The closed loop is asymptotically stable iff the Nyquist plot encircles −1
    counter-clockwise k times (ω from −∞ to ∞; k/2 times for ω ≥ 0), k the number of
    open-loop poles in the right half-plane.  Here: k by exact inertia of M; the
    closed-loop count Z by the certified argument increment of M + K·N·e^{−λτ} along
    the imaginary axis (finitized for a polynomial; with an exact tail past Ω for a
    delay); encirclements = k − Z, the increment of arg(1 + K W e^{−λτ}) =
    arg(M + K N e^{−λτ}) − arg M along the contour, M's part being exact.

    Parameters
    ----------
    W : str, sympy expression, (num, den) pair, python-control or sympy TransferFunction
        The open loop N/M (coefficient pairs **highest degree first**), proper; an
        exact delay factor ``exp(-tau s)`` may be part of an expression.
    var : str or Symbol, optional
        The Laplace variable when an expression has several symbols.
    gain : number
        K (exact; floats are read as the binary rationals they hold).
    delay : number
        An extra delay τ ≥ 0: the loop is K·W(λ)·e^{−λτ}, no Padé approximation.
    use_flint : bool, optional
        Force or forbid python-flint balls (same answers).

    Returns
    -------
    Nyquist
        ``open_loop_right`` k, ``encirclements``, ``closed_loop_right`` Z, ``verdict``.

    Examples
    --------
    >>> r = nyquist("2 exp(-10 s)/(s + 1)")
    >>> r.open_loop_right, r.encirclements, r.closed_loop_right, r.verdict.name
    (0, -6, 6, 'UNSTABLE')
    >>> r = nyquist("(s + 0.5)/((s^2 + 1)(s + 2))")
    >>> r.open_loop_axis, r.indentation, r.closed_loop_right
    ((1,), 'right', 0)
    """
    tf, K, M, KN, tau = _loop(W, var, gain, delay)
    x = tf.var
    hidden = _hidden_modes(tf)
    den = _poly_of(M, x)
    inertia_m, _ = inertia_of_coefficients(den.coeffs)
    k = inertia_m.right
    open_axis = axis_frequencies(den)
    samples = _nyquist_samples(tf, K)
    omega_cut = None
    if tau == 0:
        CL = _padded_sum(M, KN)
        if len(CL) < len(M):
            raise DegenerateError(f"the closed loop loses its leading term at K = {K} "
                                  "(K·N cancels the leading coefficient of M)", value=gain)
        if len(CL) < 2:
            raise DegenerateError("the closed loop is a constant", value=W)
        cl = _poly_of(CL, x)
        cl_axis = axis_frequencies(cl)
        if cl_axis:
            inertia, simple = inertia_of_coefficients(cl.coeffs)
            return Nyquist(tf, K, k, open_axis, None, inertia.right, cl_axis,
                           verdict_from_inertia(inertia, simple), None, None, samples,
                           *hidden)
        cert = _polynomial_count(CL, use_flint)
        m, n = cert.quarters, len(CL) - 1
    else:
        if Fraction(M[-1]) + KN[-1] == 0:
            return Nyquist(tf, K, k, open_axis, None, None, (sp.Integer(0),),
                           _delay_zero_verdict(), None, None, samples, *hidden)
        _closed_loop_axis_check(M, KN, tau)
        cert, omega = _delay_count(M, KN, tau, use_flint)
        omega_cut = sp.Rational(omega.numerator, omega.denominator)
        n = len(M) - 1
        m = cert.nearest
        if cert.margin <= 0 or (n - m) % 2:
            raise PrecisionError(f"the closed-loop count is not certain (m in {cert.turns})",
                                 value=cert.turns)
    Z = (n - m) // 2
    verdict = Verdict.ASYMPTOTICALLY_STABLE if Z == 0 else Verdict.UNSTABLE
    return Nyquist(tf, K, k, open_axis, k - Z, Z, (), verdict, cert, omega_cut, samples,
                   *hidden)


def _hidden_modes(tf: TransferFunction) -> tuple[sp.Expr | None, Inertia | None]:
    """The factor N and M share (monic, exact) and its inertia; (None, None) if coprime.

    The loop is analysed as given: the closed-loop polynomial M + K·N keeps the shared
    factor, so the verdict is of internal stability, hidden modes included."""
    x = tf.var
    g = sp.Poly(list(tf.num), x, domain=sp.QQ).gcd(sp.Poly(list(tf.den), x, domain=sp.QQ))
    if g.degree() < 1:
        return None, None
    inertia, _ = inertia_of_coefficients(tuple(g.monic().all_coeffs()))
    return g.monic().as_expr(), inertia


def _delay_zero_verdict() -> Verdict:
    raise PrecisionError("the closed loop has the root λ = 0 (M(0) + K N(0) = 0); with a "
                         "delay the rest of the count is left to the delay module",
                         value=0)


def _qpoly(coeffs: list[Fraction]) -> sp.Poly:
    """An exact polynomial in ω from coefficients lowest degree first."""
    return sp.Poly([sp.Rational(x.numerator, x.denominator) for x in reversed(coeffs)], OMEGA,
                   domain=sp.QQ)


def _lowest_sign(q: sp.Poly) -> int:
    c = next(c for c in reversed(q.all_coeffs()) if c != 0)
    return 1 if c > 0 else -1


class _Phase:
    """The continuous phase of P(iω) for ω > 0, P real (coefficients highest first).

    P = A·P0 with A(λ) = i^d·G(−iλ), G = gcd(Re P(iω), Im P(iω)) (the axis roots):
    A(iω) = i^d·G(ω) has phase dπ/2 + arg sign G(0+) and gains +π at each positive root
    of G passed (the contour goes round it on the right); P0 has no axis root and its
    phase is arg P0(0) plus the certified increment of the engine.
    """

    def __init__(self, coeffs: list[Fraction], use_flint) -> None:
        self.use_flint = use_flint
        u, v = _axis_parts(coeffs)
        pu, pv = _qpoly(u), _qpoly(v)
        G = pu.gcd(pv) if not (pu.is_zero or pv.is_zero) else (pv if pu.is_zero else pu)
        d = G.degree()
        x = sp.Dummy("x")
        P = sp.Poly([sp.Rational(c.numerator, c.denominator) for c in coeffs], x, domain=sp.QQ)
        A = sp.Poly(sp.expand(sp.I**d * G.as_expr().subs(OMEGA, -sp.I * x)), x)
        P0, rem = P.div(A.set_domain(sp.QQ))
        assert rem.is_zero
        self.p0 = [as_fraction(c) for c in P0.all_coeffs()]
        self.start = d + (0 if _lowest_sign(G) > 0 else 2) + (0 if self.p0[-1] > 0 else 2)
        self.jumps = [(r, m) for f, m in G.sqf_list()[1] for r in _nonnegative_roots(f)
                      if r.lo > 0 or r.value != 0]
        self.path = imaginary_axis(self.p0)

    def quarters_at(self, w: Fraction) -> float:
        """φ(w)·2/π (a float; the increment certified to ~1e-15)."""
        q = float(self.start)
        for r, m in self.jumps:
            if r.hi < w:
                q += 2 * m
        if len(self.p0) > 1:
            cert = argument_increment(self.path, 0, w, use_flint=self.use_flint)
            q += (cert.turns[0] + cert.turns[1]) / 2
        return q


def low_frequency_quarters(num: list[Fraction], den: list[Fraction]) -> int:
    """The exact low-frequency asymptote of the phase of N(iω)/M(iω), in quarter turns.

    N(iω)/M(iω) ≈ c·(iω)^(z_N − z_M) as ω → 0+, with z the number of roots at the origin
    and c the ratio of the lowest non-zero coefficients: the phase starts at
    (z_N − z_M)·90°, plus 180° when c < 0 (MATLAB's and the textbooks' Bode convention:
    −90° per integrator, +90° per differentiator, +180° for a negative gain).

    Examples
    --------
    >>> low_frequency_quarters([Fraction(1)], [Fraction(1), Fraction(1), Fraction(0), Fraction(0)])
    -2
    >>> low_frequency_quarters([Fraction(-2)], [Fraction(1), Fraction(1)])
    2
    """
    def split(c: list[Fraction]) -> tuple[int, Fraction]:
        z = 0
        while c[len(c) - 1 - z] == 0:
            z += 1
        return z, c[len(c) - 1 - z]

    zn, cn = split(num)
    zm, cm = split(den)
    return zn - zm + (2 if (cn > 0) != (cm > 0) else 0)


def margins(W: object, var: str | sp.Symbol | None = None, *, gain: object = 1,
            delay: object = 0, digits: int = 15, use_flint: bool | None = None) -> Margins:
    """Gain, phase and delay margins of K·W(λ)·e^{−λτ}, every crossover, unwrapped phase.

    Parameters
    ----------
    W : str, sympy expression, (num, den) pair, python-control or sympy TransferFunction
        The open loop (coefficient pairs **highest degree first**).
    var : str or Symbol, optional
    gain : number
        K.
    delay : number
        Extra delay τ ≥ 0.
    digits : int
        Digits to which crossover frequencies are refined.
    use_flint : bool, optional

    Returns
    -------
    Margins
        Every gain crossover with its unwrapped phase margin, every phase crossover with
        its gain margin, the delay margin and whether the closed loop is stable.

    Examples
    --------
    >>> m = margins("4 exp(-5 s)/(s + 1)^3")
    >>> [round(w, 6) for w in m.gain_crossovers], [round(p, 2) for p in m.phase_margins]
    ([1.232819], [-326.03])
    >>> m.stable, m.delay_margin
    (False, None)
    >>> m = margins("1/(s + 1)^3", gain=4)
    >>> round(m.gain_margin, 12), m.exact_phase_crossovers
    (2.0, (sqrt(3),))
    """
    import mpmath

    digits = check_digits(digits)
    tf, K, M, KN, tau = _loop(W, var, gain, delay)
    if K == 0:
        raise InputError(f"gain must be a non-zero number, got {gain!r}", value=gain)
    ctx = mpmath.mp.clone()
    ctx.dps = digits + 25
    mu, mv = (_qpoly(c) for c in _axis_parts(M))
    nu, nv = (_qpoly(c) for c in _axis_parts(KN))
    mabs, nabs = mu**2 + mv**2, nu**2 + nv**2
    m_c = [ctx.mpf(c.numerator) / c.denominator for c in M]
    n_c = [ctx.mpf(c.numerator) / c.denominator for c in KN]
    t = ctx.mpf(tau.numerator) / tau.denominator

    def loop(w):
        return ctx.polyval(n_c, 1j * w) / ctx.polyval(m_c, 1j * w) * ctx.exp(-1j * w * t)

    # gain crossovers: exact roots of |M|² − |K N|², refined
    h = mabs - nabs
    crossings = [r for r in _nonnegative_roots(h) if r.hi > 0 and r.value != 0] \
        if not h.is_zero else []
    gains_w = [_refined(h, r, ctx) for r in crossings]
    phase_n, phase_m = _Phase(KN, use_flint), _Phase(M, use_flint)
    start = low_frequency_quarters(KN, M)
    margins_deg = []
    for w in gains_w:
        b = Fraction(ctx.nstr(w, digits + 20, strip_zeros=False).replace("mpf", ""))
        q = (start + (phase_n.quarters_at(b) - phase_n.start)
             - (phase_m.quarters_at(b) - phase_m.start))
        phi = q * ctx.pi / 2 - w * t
        margins_deg.append(float(180 + phi * 180 / ctx.pi))
    # phase crossovers: K W(iω) real negative
    if tau == 0:
        im = nv * mu - nu * mv  # Im(K N · conj M)
        roots = []
        if not im.is_zero:  # not where M(iω) = 0 (axis poles) or N(iω) = 0 (W = 0)
            bad = {r.value for r in _nonnegative_roots(im.gcd(mabs * nabs))}
            roots = [r for r in _nonnegative_roots(im)
                     if r.hi > 0 and r.value != 0 and r.value not in bad]
        exact_pc, phase_w = [], []
        for r in roots:
            w = _refined(im, r, ctx)
            z = loop(w)
            if ctx.re(z) < 0 and ctx.isfinite(abs(z)):
                exact_pc.append(r.value)
                phase_w.append(w)
    else:
        exact_pc, phase_w = [], _delay_phase_crossovers(loop, mabs, nabs, tau, ctx)
    gain_margins = [float(1 / abs(loop(w))) for w in phase_w]
    verdict = nyquist(tf, gain=K, use_flint=use_flint).verdict
    stable = verdict is Verdict.ASYMPTOTICALLY_STABLE
    delay_margin = None
    if stable:
        candidates = [float(((ctx.mpf(pm) * ctx.pi / 180) % (2 * ctx.pi)) / w)
                      for pm, w in zip(margins_deg, gains_w, strict=True)]
        delay_margin = min(candidates) if candidates else float("inf")
    return Margins(tf, K, tuple(float(w) for w in gains_w), tuple(margins_deg),
                   tuple(float(w) for w in phase_w), tuple(gain_margins), delay_margin, stable,
                   tuple(r.value for r in crossings), tuple(exact_pc), digits)


def _delay_phase_crossovers(loop, mabs, nabs, tau: Fraction, ctx) -> list:
    """ω > 0 with K W(iω)e^{−iωτ} real negative, where |K W| ≥ 1e-3 (beyond, gain margins
    exceed 1000): bracketed on a grid finer than the delay's period, then refined.  Not
    certified (the phase is transcendental); the docs say so."""
    small = mabs - 10**6 * nabs
    top = max((r.hi for r in _nonnegative_roots(small)), default=Fraction(1))
    top = float(max(top, Fraction(1))) * 1.01
    step = min(np.pi / (16 * float(tau)), top / 4000)
    grid = np.arange(step, top + step, step)
    vals = [ctx.im(loop(ctx.mpf(w))) for w in grid]
    out = []
    for k in range(len(grid) - 1):
        (a, fa), (b, fb) = (grid[k], vals[k]), (grid[k + 1], vals[k + 1])
        if fa == 0 or fa * fb < 0:
            w = ctx.findroot(lambda x: ctx.im(loop(x)), (ctx.mpf(a), ctx.mpf(b)),
                             solver="anderson") if fa != 0 else ctx.mpf(a)
            if ctx.re(loop(w)) < 0:
                out.append(w)
    return out
