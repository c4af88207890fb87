"""Periodic delays by Taylor expansion (P11), and a direct check by semi-discretisation.

For P0(D)y(t) + P1(D)y(t − τ(t)) = 0 with τ(t) = τ0 + a cos(ωt + θ), 0 ≤ a < τ0, the
paper expands y^(k)(t − τ) = Σ_m (−τ)^m/m! y^(k+m)(t), keeps m ≤ n and obtains the
periodic-coefficient equation P0(s) + P1(s)·Σ_{m≤n} (−τ(t)s)^m/m! = 0 (s the derivative),
analysed by Floquet theory (P10).  The first dropped term P1(s)(−τ s)^{n+1}/(n+1)! and its
largest coefficient over a period are the paper's error estimate.

**The estimate is not a bound, and the reduction can be wrong.**  For y' = −c y(t − τ)
with constant τ: one or two terms give "stable iff cτ < 1", three or more give "unstable
for every c, τ > 0" (a coefficient of the truncated series changes sign), while the delay
equation is stable exactly for cτ < π/2.  :meth:`PeriodicReduction.check` therefore
compares the verdict with a direct method for the delay equation itself
(semi-discretisation, :mod:`symstab.numeric.semidiscretization`) and says when they
disagree.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from ..errors import InputError, SymstabError, VariableError, shown
from ..input.limits import MAX_GRID_SIDE, MAX_SEMIDISCRETE_SIZE, MAX_TAYLOR_ORDER
from ..input.models import QuasiPolynomial
from ..input.numbers import exact_real
from ..input.parse import as_quasi_polynomial, as_symbol, coerce_number
from ..numeric.semidiscretization import semidiscrete_monodromy
from ..options import checked
from ..results import Rendered, Verdict
from .multipliers import Floquet, floquet, multiplier_verdict
from .system import check_period, companion_matrix

__all__ = ["PeriodicReduction", "DelayCheck", "DelayFloquet", "periodic_delay",
           "delay_floquet"]


@dataclass(frozen=True, repr=False)
class DelayCheck(Rendered):
    """The reduction's verdict against a direct method for the delay equation.

    Attributes
    ----------
    reduction : Verdict or None
        The Taylor reduction's Floquet verdict (None when it could not be decided).
    direct : Verdict or None
        Semi-discretisation's verdict (None when its spectral radius is within its error
        estimate of 1).
    spectral_radius : float
        Of the semi-discretised monodromy operator at the finer resolution.
    error : float
        Its change between ``steps`` and ``2·steps`` (second order: the error estimate).
    steps : int
    agree : bool
    message : str
    """

    reduction: Verdict | None
    direct: Verdict | None
    spectral_radius: float
    error: float
    steps: int
    agree: bool
    message: str

    def __repr__(self) -> str:
        return f"DelayCheck(agree={self.agree}, reduction={self.reduction}, direct={self.direct})"


@dataclass(frozen=True, repr=False)
class PeriodicReduction(Rendered):
    """A periodic delay equation reduced to a periodic ODE by Taylor expansion (P11).

    Attributes
    ----------
    quasi : QuasiPolynomial
        P0(s) + P1(s)e^{−sτ} with τ a symbol (coefficients may depend on t).
    tau : sympy.Expr
        τ(t) = τ0 + a cos(ωt + θ).
    t : sympy.Symbol
    order : int
        n: derivatives of the delayed terms kept up to y^(k+n).
    equation : sympy.Expr
        The reduced equation as a polynomial in s (the derivative) with coefficients in t.
    matrix : sympy.Matrix
        Its companion system A(t).
    period : sympy.Expr
        2π/ω (exact).
    dropped : sympy.Expr
        The first dropped term P1(s)(−τ(t)s)^{n+1}/(n+1)!.
    error_estimate : float
        The largest coefficient of ``dropped`` over a period (sampled on 2001 points).
        An *estimate*, not a bound: see :meth:`check`.
    """

    quasi: QuasiPolynomial
    tau: sp.Expr
    t: sp.Symbol
    order: int
    equation: sp.Expr
    matrix: sp.Matrix
    period: sp.Expr
    dropped: sp.Expr
    error_estimate: float
    var: sp.Symbol = field(default=sp.Symbol("s"))

    def floquet(self, **kwargs: Any) -> Floquet:
        """Floquet analysis of the reduced system (keyword arguments of :func:`floquet`)."""
        return floquet(self.matrix, self.t, self.period, **kwargs)

    def check(self, steps: int = 100) -> DelayCheck:
        """Compare the reduction's verdict with semi-discretisation of the delay equation
        at ``steps`` and ``2·steps`` per period (needs scipy); see :func:`delay_floquet`."""
        return _check(self, steps)

    def __repr__(self) -> str:
        return (f"PeriodicReduction(order={self.order}, equation={sp.sstr(self.equation)}, "
                f"error_estimate={self.error_estimate:.3g})")


def _number(x: object, name: str) -> sp.Expr:
    value, _ = coerce_number(x)
    if value.free_symbols or not value.is_real:
        raise InputError(f"{name} must be a real number, got {shown(value)}", value=x)
    if value.is_Rational:  # within the documented range of the engines
        q = exact_real(value, name)
        return sp.Rational(q.numerator, q.denominator)
    f = float(value)
    if not math.isfinite(f) or f != 0 and not 1e-300 < abs(f) < 1e300:
        raise InputError(f"{name} = {shown(value)} is beyond about 1e±300, the documented "
                         "range", value=x)
    return value


@checked
def periodic_delay(f: object, tau0: object, a: object = 0, omega: object = 1,
                   theta: object = 0, *, order: int = 2, var: str | sp.Symbol | None = None,
                   delay: str | sp.Symbol = "tau", t: str | sp.Symbol = "t",
                   at: Mapping | None = None) -> PeriodicReduction:
    """Reduce P0(D)y(t) + P1(D)y(t − τ(t)) = 0, τ(t) = τ0 + a cos(ωt + θ), to a periodic
    ODE by Taylor expansion of the delayed terms (P11).

    Parameters
    ----------
    f : str or sympy expression
        P0(s) + P1(s)·exp(−s·tau) in the derivative ``var`` and the delay symbol ``delay``;
        coefficients may depend on ``t`` (periodic coefficients).
    tau0, a, omega, theta : numbers
        The delay τ0 + a cos(ωt + θ), 0 ≤ ``|a|`` < τ0, ω > 0.
    order : int
        n ≥ 1: keep y^(k+m)(t) for m ≤ n.
    var : str or sympy.Symbol, optional
        The derivative symbol (inferred when it is the only candidate).
    delay : str or sympy.Symbol
        The delay's name in ``f``.
    t : str or sympy.Symbol
        The time variable.
    at : mapping, optional
        Parameter values.

    Returns
    -------
    PeriodicReduction

    Examples
    --------
    y' = −y(t − τ) with τ = 0.5 + 0.1 cos t, one term kept: (1 − τ(t))y' + y = 0.

    >>> r = periodic_delay("s + exp(-s tau)", "1/2", "1/10", order=1, var="s")
    >>> r.equation
    s*(1/2 - cos(t)/10) + 1
    >>> r.floquet().verdict.name
    'ASYMPTOTICALLY_STABLE'
    >>> round(r.error_estimate, 6)                   # max τ(t)²/2 = 0.18
    0.18
    """
    if not isinstance(order, int) or isinstance(order, bool) or not \
            1 <= order <= MAX_TAYLOR_ORDER:
        raise InputError(f"order must be an integer between 1 and {MAX_TAYLOR_ORDER} "
                         f"(the documented limit), got {shown(order)}", value=order)
    tsym = as_symbol(t)
    q, P0c, P1c = _split(f, var, delay, at)
    s = q.var
    tau, period = _delay_law(tau0, a, omega, theta, tsym)
    P0 = sp.Poly(P0c, s).as_expr()
    P1 = sp.Poly(P1c, s).as_expr()
    free = (P0 + P1).free_symbols - {s, tsym}
    if free:
        raise VariableError(f"parameters {', '.join(sorted(map(str, free)))} need values "
                            "(at=)", value=f)
    series = sum((-tau * s) ** m / sp.factorial(m) for m in range(order + 1))
    equation = sp.expand(P0 + P1 * series)
    coeffs = sp.Poly(equation, s).all_coeffs()
    coeffs = [sp.expand(c) for c in coeffs]
    dropped = sp.expand(P1 * (-tau * s) ** (order + 1) / sp.factorial(order + 1))
    grid = np.linspace(0, float(period), 2001)
    magnitude = np.zeros_like(grid)
    for c in sp.Poly(dropped, s).all_coeffs():
        fn = sp.lambdify(tsym, c, "numpy")
        magnitude = np.maximum(magnitude, np.abs(np.broadcast_to(fn(grid), grid.shape)))
    equation = sp.Poly(coeffs, s).as_expr()
    lead = sp.lambdify(tsym, coeffs[0], "numpy")(grid)
    lead = np.broadcast_to(np.asarray(lead, dtype=float), grid.shape)
    if not (np.all(lead > 0) or np.all(lead < 0)):
        raise InputError(f"the reduced equation's leading coefficient {coeffs[0]} vanishes "
                         "on a period: the expansion is not a valid ODE of that order")
    return PeriodicReduction(q, tau, tsym, order, equation, companion_matrix(coeffs), period,
                             dropped, float(magnitude.max()), s)


@dataclass(frozen=True, repr=False)
class DelayFloquet(Rendered):
    """Dominant Floquet multipliers of a periodic delay equation by semi-discretisation.

    Attributes
    ----------
    multipliers : tuple of complex
        The largest few eigenvalues of the discretised monodromy operator (finer grid).
    spectral_radius : float
    error : float
        Change of the spectral radius between ``steps/2`` and ``steps`` per period, times
        4/3 (the method is second order): an estimate.
    verdict : Verdict or None
        None when the spectral radius is within that estimate of 1.
    steps : int
    """

    multipliers: tuple[complex, ...]
    spectral_radius: float
    error: float
    verdict: Verdict | None
    steps: int

    def __repr__(self) -> str:
        return (f"DelayFloquet(spectral_radius={self.spectral_radius:.6g}, error="
                f"{self.error:.2g}, verdict={self.verdict})")


def _split(f, var, delay, at) -> tuple[QuasiPolynomial, list, list]:
    """The quasi-polynomial and the coefficient lists of P0 and P1 (P1 = [0] when the
    delayed term vanishes, e.g. b = 0 on a chart)."""
    dsym = as_symbol(delay)
    q = as_quasi_polynomial(f, var, at=at, time_varying=True)  # coefficients in t
    if len(q.terms) == 1:
        return q, list(q.terms[0][1]), [sp.Integer(0)]
    if len(q.terms) != 2 or q.terms[1][0] != dsym:
        raise InputError(f"expected P0(s) + P1(s)·exp(-s·{dsym}) with one delay {dsym}; got "
                         f"delays {', '.join(map(str, q.delays))}", value=f)
    return q, list(q.terms[0][1]), list(q.terms[1][1])


def _delay_law(tau0, a, omega, theta, tsym) -> tuple[sp.Expr, sp.Expr]:
    t0, amp, w, th = (_number(x, name) for x, name in
                      ((tau0, "tau0"), (a, "a"), (omega, "omega"), (theta, "theta")))
    if not (t0 > 0 and abs(amp) < t0 and w > 0):
        raise InputError(f"need τ0 > 0, |a| < τ0, ω > 0 (got τ0 = {t0}, a = {amp}, ω = {w})")
    return t0 + amp * sp.cos(w * tsym + th), 2 * sp.pi / w


def _direct(P0: list, P1: list, tau: sp.Expr, t: sp.Symbol, period: sp.Expr,
            steps: int) -> DelayFloquet:

    if not isinstance(steps, int) or isinstance(steps, bool) or steps < 4 or steps % 2 or \
            steps > 2 * MAX_GRID_SIDE:
        raise InputError(f"steps must be an even integer between 4 and {2 * MAX_GRID_SIDE} "
                         f"(the documented limit), got {shown(steps)}", value=steps)
    n = len(P0) - 1
    if len(P1) - 1 >= n:
        raise InputError("semi-discretisation covers retarded equations (deg P1 < deg P0); "
                         "this one is neutral")
    free = set().union(*(sp.sympify(c).free_symbols for c in P0 + P1)) - {t}
    if free:
        raise VariableError(f"parameters {', '.join(sorted(map(str, free)))} need values "
                            "(at=)")
    # the history spans max τ / (T/steps) steps: the monodromy matrix is about n·m square
    longest = float(sum(abs(c) for c in sp.Add.make_args(sp.expand(tau))
                        if not c.has(t)) + sum(abs(c.as_coeff_Mul()[0]) for c in
                                               sp.Add.make_args(sp.expand(tau)) if c.has(t)))
    size = n * (math.ceil(longest * steps / float(period)) + 1)
    if size > MAX_SEMIDISCRETE_SIZE:
        raise InputError(f"the delay spans {size // max(n, 1)} steps of the period: the "
                         f"semi-discretisation matrix would be {size}×{size}, beyond the "
                         f"documented {MAX_SEMIDISCRETE_SIZE} (fewer steps, or a delay closer "
                         "to the period)", value=size)
    lead = P0[0]
    A = companion_matrix(P0)
    B = sp.zeros(n, n)
    for j, b in enumerate(reversed(P1)):  # −b_j y^(j)(t − τ)/a_n in the last row
        B[n - 1, j] = -b / lead
    fA = sp.lambdify(t, A, "numpy")
    fB = sp.lambdify(t, B, "numpy")
    ftau = sp.lambdify(t, tau, "numpy")
    T = float(period)

    for fn in (fA, fB):  # the coefficients must share the delay's period 2π/ω
        check_period(fn, T)
    try:
        found = []
        for k in (steps // 2, steps):
            rho = np.linalg.eigvals(semidiscrete_monodromy(fA, fB, ftau, T, n, k))
            found.append(rho[np.argsort(-np.abs(rho))])
    except ImportError:  # pragma: no cover - scipy is in the dev and all extras
        raise InputError("semi-discretisation needs scipy: pip install symstab[scipy]") from None
    except ValueError as exc:
        raise InputError(str(exc)) from None
    r0, r1 = (float(np.abs(x[0])) for x in found)
    err = abs(r1 - r0) * 4 / 3
    verdict, _ = multiplier_verdict(np.array([r1]), np.array([max(err, 1e-12)]))
    return DelayFloquet(tuple(complex(z) for z in found[1][:6]), r1, err, verdict, steps)


@checked
def delay_floquet(f: object, tau0: object, a: object = 0, omega: object = 1,
                  theta: object = 0, *, steps: int = 200, var: str | sp.Symbol | None = None,
                  delay: str | sp.Symbol = "tau", t: str | sp.Symbol = "t",
                  at: Mapping | None = None) -> DelayFloquet:
    """Stability of P0(D)y(t) + P1(D)y(t − τ(t)) = 0 with τ(t) = τ0 + a cos(ωt + θ) and
    periodic coefficients, directly: semi-discretisation of the monodromy operator
    (Insperger–Stépán), no Taylor expansion.

    Parameters
    ----------
    f, tau0, a, omega, theta, var, delay, t, at
        As for :func:`periodic_delay`; coefficients may depend on ``t`` with period 2π/ω.
    steps : int
        Grid points per period (even); the error estimate compares steps/2 with steps.

    Returns
    -------
    DelayFloquet

    Examples
    --------
    The delayed Mathieu equation ÿ + (δ + ε cos t)y = b·y(t − 2π) (Insperger–Stépán):

    >>> d = delay_floquet("s^2 + 0.1 + 0.05 cos(t) - 0.05 exp(-s tau)", "2 pi", var="s")
    >>> d.verdict.name, round(d.spectral_radius, 3)
    ('ASYMPTOTICALLY_STABLE', 0.726)
    """
    tsym = as_symbol(t)
    _, P0, P1 = _split(f, var, delay, at)
    tau, period = _delay_law(tau0, a, omega, theta, tsym)
    return _direct(P0, P1, tau, tsym, period, steps)


def _check(r: PeriodicReduction, steps: int) -> DelayCheck:
    P1 = list(r.quasi.terms[1][1]) if len(r.quasi.terms) > 1 else [sp.Integer(0)]
    d = _direct(list(r.quasi.terms[0][1]), P1, r.tau, r.t, r.period, 2 * steps)
    rho, err, direct = d.spectral_radius, d.error, d.verdict
    try:
        reduced = r.floquet(winding=False).verdict
    except SymstabError:
        reduced = None
    agree = reduced is not None and reduced is direct
    if direct is None:
        message = (f"semi-discretisation cannot decide: spectral radius {rho:.6g} is within "
                   f"its error estimate {err:.2g} of 1 (raise steps)")
    elif reduced is None:
        message = "the reduced system's verdict could not be decided"
    elif agree:
        message = (f"the reduction and semi-discretisation agree: {direct} (spectral radius "
                   f"{rho:.6g} ± {err:.2g})")
    else:
        message = (f"DISAGREE: the Taylor reduction of order {r.order} says {reduced}, "
                   f"semi-discretisation of the delay equation says {direct} (spectral "
                   f"radius {rho:.6g} ± {err:.2g}); the reduction's error estimate "
                   f"{r.error_estimate:.3g} is not a bound")
    return DelayCheck(reduced, direct, rho, err, 2 * steps, agree, message)
