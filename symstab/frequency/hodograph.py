"""Frequency criteria (P4–P6, P9): Mikhailov's hodograph and its interlacing form.

The count is the certified argument increment of :mod:`symstab.numeric.argument` on the
finitized axis (exact in units of π/2), the paper's ODE (3) for comparison, or the exact
Cauchy index.  A root on the imaginary axis is found exactly first (gcd of u and v) and
reported, never turned into a count.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Literal

import numpy as np
import sympy as sp

from ..errors import InputError, PrecisionError, shown
from ..exact.cauchy import inertia_of_coefficients, verdict_of
from ..input.limits import check_dps, check_positive_real
from ..input.models import Polynomial, QuasiPolynomial
from ..input.numbers import mp_constant, mp_context
from ..input.parse import as_quasi_polynomial
from ..numeric.argument import (
    QuasiAxisPath,
    argument_increment,
    finitized_axis,
    finitized_polynomial,
    shift_poly,
)
from ..options import checked
from ..results import Verdict, verdict_from_inertia
from .axis import (
    Values,
    axis_frequencies,
    axis_uv,
    certified_right,
    critical_delay_check,
    exact_count,
    fraction_coefficients,
    has_constants,
    has_exp,
    has_irrational_constant,
    nonnegative_roots,
    numeric_polynomial,
    polynomial_count,
    quasi_count,
    quasi_fractions,
)
from .neutral import chain_abscissa, require_strongly_stable
from .results import ArgumentCertificate, Interlacing, Mikhailov

__all__ = ["mikhailov", "interlacing", "roots_right_of"]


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
    with np.errstate(all="ignore"):  # drawing data: an overflow is an off-scale point
        return w, np.polyval(coeffs, 1j * w)


def _ode_turns(p: Polynomial, dps: int) -> tuple[float, float]:
    """The paper's ODE (3) on the finitized axis, φ' = (v' cos φ − u' sin φ)/√(u² + v²),
    integrated by mpmath's Taylor method at ``dps`` digits: returns m = 2φ(1)/π."""

    path = finitized_polynomial(fraction_coefficients(p))
    ctx = mp_context(dps)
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


@checked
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
        ``"auto"``: for a polynomial the exact count without sampling (Φ = (π/2)(n − 2R),
        R from the exact inertia: the Cauchy index of v/u), for a quasi-polynomial the
        certified engine.  ``"certified"``: adaptive ball enclosures along the axis,
        exact in units of π/2 (for a quasi-polynomial with the exact tail past a cut-off
        Ω) — the independent cross-check, and the pieces the figure is drawn from.  ``"ode"``:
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
        raise InputError(f"unknown method {shown(method)}: use auto, certified, ode, exact or "
                         "epsilon", value=method)
    if dps is not None:
        dps = check_dps(dps)
    if omega_max is not None:
        omega_max = check_positive_real(omega_max, "omega_max", 1e12)
    if eps is not None:
        eps = check_positive_real(eps, "eps", 0.5)
    if isinstance(f, QuasiPolynomial) or (isinstance(f, str | sp.Basic) and
                                          (has_exp(f) or has_irrational_constant(f))):
        q = as_quasi_polynomial(f, var, at=at, neutral=True, constants=True)
        irrational = any(not c.is_Rational for _, cs in q.terms for c in cs if c.is_number)
        if len(q.terms) > 1 or irrational:
            return _mikhailov_quasi(q, method, finitized, omega_max, use_flint, dps, eps)
        f = q.delay_free()
    p = numeric_polynomial(f, var, at, "mikhailov")
    n = p.degree
    coeffs = fraction_coefficients(p)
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
    elif method == "auto":
        cert = exact_count(coeffs, use_flint)
        m = cert.quarters
    else:
        cert = polynomial_count(coeffs, use_flint)
        assert cert.exact
        m = cert.quarters
    if (n - m) % 2 or not -n <= m <= n:  # cannot happen for a correct count
        raise PrecisionError(f"inconsistent count m = {m} for degree {n}", value=m)
    if cert is not None and cert.pieces:
        t, g = _samples(fin, cert.pieces)
    else:  # no engine pieces (an exact count): a uniform grid in t, for the figure only
        t = np.linspace(0.0, 1.0, 801)
        g = fin.floats(t)
    samples.update(t=t, g=g)
    right = (n - m) // 2
    verdict = Verdict.ASYMPTOTICALLY_STABLE if right == 0 else Verdict.UNSTABLE
    return Mikhailov(p, n, sp.Integer(m) * sp.pi / 2, m, right, verdict, (),
                     "exact" if method == "auto" else method, cert, finitized, samples)


def _quasi_ode(P0, delayed, omega: Fraction, dps: int) -> float:
    """m over ω ∈ [0, Ω] by the paper's ODE (3), φ' = (v' cos φ − u' sin φ)/√(u² + v²),
    integrated by mpmath's Taylor method at ``dps`` digits."""

    ctx = mp_context(dps)
    terms = [([ctx.mpf(c.numerator) / c.denominator for c in P0], ctx.zero)]
    terms += [([ctx.mpf(c.numerator) / c.denominator for c in p], mp_constant(ctx, t))
              for p, t in delayed]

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
        raise InputError(f"method {shown(method)} is for polynomials; quasi-polynomials use "
                         "certified, ode or epsilon", value=method)
    P0, delayed = quasi_fractions(q)
    if sum(p[-1] for p, _ in delayed) + P0[-1] == 0:
        raise PrecisionError("f(0) = 0: lambda = 0 is a root on the imaginary axis, and the "
                             "count is undefined there", value=q)
    if not q.is_retarded:
        return _mikhailov_neutral(q, P0, delayed, method, finitized, omega_max, use_flint)
    if len(delayed) == 1 and not has_constants(P0, delayed):
        critical_delay_check(P0, delayed[0][0], delayed[0][1])
    if method == "epsilon":
        return _epsilon_method(q, P0, delayed, eps, use_flint, finitized)
    cert, omega = quasi_count(P0, delayed, use_flint)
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
    return _quasi_result(q, P0, delayed, cert, omega, omega_max, finitized)


def _quasi_result(q, P0, delayed, cert, omega, omega_max, finitized) -> Mikhailov:
    """The Mikhailov result of a certified quasi-polynomial count, with the samples the
    figure draws (f(iω) up to 2Ω, and the finite spiral)."""
    n = q.degree
    right = certified_right(cert, n, q)
    m = n - 2 * right
    path = QuasiAxisPath([(P0, 0), *delayed])
    top = float(omega_max) if omega_max is not None else 2 * float(omega)
    w = np.linspace(0.0, top, 1600)
    t = np.linspace(0.0, 1.0, 2001)[:-1]
    g = (1 - t) ** n * path.floats(t / (1 - t))
    verdict = Verdict.ASYMPTOTICALLY_STABLE if right == 0 else Verdict.UNSTABLE
    return Mikhailov(q, n, sp.Integer(m) * sp.pi / 2, m, right, verdict, (), "certified", cert,
                     finitized, {"omega": w, "f": path.floats(w), "t": t, "g": g})


def _mikhailov_neutral(q, P0, delayed, method, finitized, omega_max, use_flint) -> Mikhailov:
    """A neutral equation (P7 with a delayed top derivative): its roots have Re λ bounded
    above by the difference operator's: with Σ_j |q_j,n| < |p_n| (strongly stable) the
    same contour argument holds — f = P0(1 + r) with |r| < 1 on all of Re λ ≥ 0,
    |λ| ≥ Ω, for Ω from the coefficients — so the certified count with that Ω is exact.
    With Σ_j |q_j,n| ≥ |p_n| the difference operator is not strongly stable: for one delay
    |q_n| > |p_n| puts infinitely many roots right of the axis (unstable) and |q_n| = |p_n|
    chains of roots approaching it; several delays are refused there."""
    if method not in ("auto", "certified"):
        raise InputError("a neutral equation takes method='certified' (the default)",
                         value=method)
    require_strongly_stable(q)
    cert, omega = quasi_count(P0, delayed, use_flint)  # the cut bounds all of |λ| ≥ Ω
    return _quasi_result(q, P0, delayed, cert, omega, omega_max, finitized)


def _chain_right_of(q: QuasiPolynomial, sigma: Fraction) -> bool:
    """Whether a neutral equation's chains of roots reach right of the line Re λ = σ
    (then infinitely many roots lie right of it): the sign of σ − γ for the chains' line
    γ (:func:`chain_abscissa`), by balls.  Left of a γ that only bounds the chains from
    above the count is not decided: an InputError."""
    line = chain_abscissa(q)
    if line is None or line.side(sigma) > 0:
        return False
    if line.supremum:
        return True
    raise InputError(f"Re lambda = {float(sigma):g} is left of {float(line):.12g}, the root "
                     "of sum |b_j| exp(-gamma tau_j) = 1 that bounds the neutral chains from "
                     "above; the neutral delays are neither commensurate nor proved "
                     "rationally independent, so whether chains reach the line is not "
                     "decided", value=float(sigma))


@checked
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
    q = numeric_polynomial(p, var, at, "interlacing")
    u, v = axis_uv(q)
    ur = nonnegative_roots(u)
    vr = nonnegative_roots(v)
    both = nonnegative_roots(u * v) if not (u * v).is_zero else []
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


def roots_right_of(q: QuasiPolynomial, sigma, use_flint: bool | None = None) -> int | float:
    """The number of roots with Re λ > σ of a numeric quasi-polynomial (or a polynomial
    given as one), certified: the argument principle on the line Re λ = σ.

    A neutral equation with one top-degree delayed term b·λⁿe^{−λτ} (relative to p_n) has
    a chain of roots approaching Re λ = ln|b|/τ: on or left of that line infinitely many
    roots lie right of it, and the answer is ``math.inf`` (decided by balls; a line
    within rounding of it is a PrecisionError).

    Parameters
    ----------
    q : QuasiPolynomial
    sigma : rational
    use_flint : bool, optional

    Returns
    -------
    int, or math.inf

    Examples
    --------
    >>> from symstab.input.parse import as_quasi_polynomial
    >>> roots_right_of(as_quasi_polynomial("s + exp(-s)"), -1)   # W_0(−1) pair: Re −0.318
    2
    >>> q = as_quasi_polynomial("s (1 + 0.5 exp(-s)) + 1", neutral=True)
    >>> roots_right_of(q, -sp.Rational(69, 100)), roots_right_of(q, -1)   # ln 0.5 = −0.693
    (3, inf)
    """
    sigma = Fraction(sigma)
    P0, delayed = quasi_fractions(q)
    n = q.degree
    if _chain_right_of(q, sigma):
        return math.inf
    if sigma >= 0:  # Cauchy's bound: for Re λ ≥ 0, |e^{−λτ}| ≤ 1, so a root has
        # |λ| ≤ 1 + Σ|coefficients below the top| / |a_n|; right of it there is none
        # (a neutral equation: |λ|^n (|p_n| − Σ|q_j,n|) against the lower terms)
        tops = [cs for cs, _ in delayed if len(cs) == len(P0)]
        lead = abs(P0[0]) - sum(abs(cs[0]) for cs in tops)
        rest = [abs(c) for c in P0[1:]] + [abs(c) for cs, _ in delayed
                                           for c in (cs[1:] if len(cs) == len(P0) else cs)]
        if lead > 0 and sigma > 1 + sum(rest) / lead:
            return 0
    if not delayed:

        inertia, _ = inertia_of_coefficients([sp.Rational(c.numerator, c.denominator)
                                              for c in shift_poly(P0, sigma)])
        if inertia.imaginary:
            raise PrecisionError(f"a root lies on Re lambda = {sigma}", value=sigma)
        return inertia.right
    cert, _ = quasi_count(P0, delayed, use_flint, sigma)
    m = cert.nearest
    if cert.margin <= 0 or (n - m) % 2 or m > n:
        raise PrecisionError(f"the count right of {sigma} is not certain", value=sigma)
    return (n - m) // 2


