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

from .errors import InputError, PrecisionError
from .exact.cauchy import inertia_of_coefficients, verdict_of
from .exact.realroots import real_roots
from .models import Polynomial
from .numeric.argument import (
    _axis_parts,
    argument_increment,
    finitized_axis,
    finitized_polynomial,
)
from .parse import as_polynomial
from .results import ArgumentCertificate, Interlacing, Mikhailov, Verdict, verdict_from_inertia

__all__ = ["mikhailov", "interlacing"]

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
    out = []
    for c in p.coeffs:
        q = sp.Rational(c)
        out.append(Fraction(int(q.p), int(q.q)))
    return out


def _uv(p: Polynomial) -> tuple[sp.Poly, sp.Poly]:
    """u(ω), v(ω) with p(iω) = u + i·v, exact polynomials in ω."""
    u, v = _axis_parts(_fractions(p))
    def poly(c):
        return sp.Poly([sp.Rational(x.numerator, x.denominator) for x in reversed(c)],
                       OMEGA, domain=sp.QQ)
    return poly(u), poly(v)


def _integer_poly(q: sp.Poly) -> sp.Poly:
    return q.clear_denoms()[1].set_domain(sp.ZZ) if q.degree() > 0 else q


def _nonnegative_roots(q: sp.Poly) -> list:
    if q.is_zero or q.degree() <= 0:
        return []
    return [r for r in real_roots(_integer_poly(q)) if r.hi >= 0 and bool(r.value >= 0)]


def axis_frequencies(p: Polynomial) -> tuple[sp.Expr, ...]:
    """The exact ω ≥ 0 with p(iω) = 0: the non-negative real roots of gcd(u, v)."""
    u, v = _uv(p)
    g = u.gcd(v)
    return tuple(r.value for r in _nonnegative_roots(g))


def _samples(path, pieces, count: int = 800) -> tuple[np.ndarray, np.ndarray]:
    """Parameter points: every piece end, each piece refined, ≥ ``count`` in all."""
    edges = sorted({float(a) for a, _, _, _ in pieces} | {float(pieces[-1][1])})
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
              method: Literal["auto", "certified", "ode", "exact"] = "auto",
              at: Values = None, dps: int | None = None, omega_max: float | None = None,
              use_flint: bool | None = None) -> Mikhailov:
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
    method : {"auto", "certified", "ode", "exact"}
        ``"certified"`` (and ``"auto"``): adaptive ball enclosures, exact in units of
        π/2.  ``"ode"``: the paper's ODE (3) with mpmath, decided when two precisions
        agree to better than 0.5 in m.  ``"exact"``: Cauchy index (Sturm sequences).
    at : mapping, optional
        Values for parameters in f.
    dps : int, optional
        Digits for the ODE method (default 15, checked against dps + 10).
    omega_max : float, optional
        Range of the raw hodograph drawing (default: past the largest root modulus).
    use_flint : bool, optional
        Force or forbid python-flint balls (same answers).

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
    if method not in ("auto", "certified", "ode", "exact"):
        raise InputError(f"unknown method {method!r}: use auto, certified, ode or exact",
                         value=method)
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
        cert = argument_increment(fin, use_flint=use_flint)
        assert cert.exact
        m = cert.quarters
    if (n - m) % 2 or not -n <= m <= n:  # cannot happen for a correct count
        raise PrecisionError(f"inconsistent count m = {m} for degree {n}", value=m)
    pieces = cert.pieces if cert is not None and cert.pieces else \
        argument_increment(fin, use_flint=use_flint).pieces
    t, g = _samples(fin, pieces)
    samples.update(t=t, g=g)
    right = (n - m) // 2
    verdict = Verdict.ASYMPTOTICALLY_STABLE if right == 0 else Verdict.UNSTABLE
    return Mikhailov(p, n, sp.Integer(m) * sp.pi / 2, m, right, verdict, (),
                     "certified" if method == "auto" else method, cert, finitized, samples)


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
