"""Periodic systems dx/dt = A(t)x read for integration (P10): a sympy or nested-list
matrix in t, a callable, or a scalar equation turned into its companion system; the
period checked; A(t) compiled for numpy as C₀ + Σ_k φ_k(t) C_k over its distinct
functions of t, and for mpmath on demand."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..errors import InputError, MatrixShapeError, VariableError, shown
from ..input.limits import MAX_PERIOD, MAX_PERIODIC_DIMENSION, MIN_PERIOD
from ..input.parse import (
    as_matrix,
    as_symbol,
    coerce_number,
    parse_expr,
    refuse_system_model,
    substitute,
)
from ..options import checked

__all__ = ["PeriodicSystem", "periodic_system", "companion_matrix", "read_period",
           "exact_trace_integral", "check_period", "symbolic_matrix", "stack_entries"]


def stack_entries(vals: list, shape: tuple[int, ...], n: int) -> np.ndarray:
    """The n² lambdified entries (arrays broadcastable to ``shape``, or scalars for
    constant entries) as one array of shape (*shape, n, n)."""
    out = np.empty((*shape, n * n))
    for k, v in enumerate(vals):
        out[..., k] = np.broadcast_to(np.asarray(v, dtype=float), shape)
    return out.reshape(*shape, n, n)


def _shared_functions(M: sp.Matrix, t: sp.Symbol, limit: int
                      ) -> tuple[list[sp.Expr], np.ndarray, np.ndarray] | None:
    """(φ_1 … φ_K, C₀, W) with the flattened A(t) = C₀ + Σ_k φ_k(t) W[k], every term of
    every entry a number times one of the φ_k or a constant; None when the entries have
    more than ``limit`` distinct functions of t or a term is not numeric."""
    n2 = M.rows * M.cols
    C0 = np.zeros(n2)
    index: dict[sp.Expr, int] = {}
    cells: list[tuple[int, int, float]] = []
    for pos, entry in enumerate(M):
        for term in sp.Add.make_args(entry):
            coeff, rest = term.as_coeff_Mul()
            if rest.free_symbols - {t}:
                return None
            try:
                if t not in rest.free_symbols:
                    C0[pos] += float(term)
                    continue
                c = float(coeff)
            except TypeError:  # a complex or undefined number: the general path says so
                return None
            k = index.setdefault(rest, len(index))
            if k >= limit:
                return None
            cells.append((k, pos, c))
    W = np.zeros((len(index), n2))
    for k, pos, c in cells:
        W[k, pos] += c
    return list(index), C0, W


class _Compiled:
    """A(t) from a sympy matrix: scalar calls and a vectorised ``batch(ts)``.

    The entries are read as C₀ + Σ_k C_k φ_k(t): each term of an entry is a number times
    a function of t (``3/5 + cos(t)/2 − 2 sin 2t`` has φ = cos t, sin 2t), and only the
    distinct φ_k are compiled — a 64 × 64 matrix with two functions is two compiled
    expressions, not 4,096.  A matrix with more than ``MAX_SHARED`` distinct functions is
    compiled entry by entry."""

    MAX_SHARED = 64

    def __init__(self, M: sp.Matrix, t: sp.Symbol) -> None:
        self.n, self._M, self._t = M.rows, M, t
        self._mp = None  # compiled for mpmath only when asked (dps=, escalation)
        parts = _shared_functions(M, t, self.MAX_SHARED)
        if parts is None:
            self._f = sp.lambdify(t, list(M), "numpy")
            self._parts = None
        else:
            funcs, C0, W = parts
            self._parts = (sp.lambdify(t, funcs, "numpy") if funcs else None, C0, W)

    def __call__(self, t: float) -> np.ndarray:
        if self._parts is not None:
            return self.batch(np.array([float(t)]))[0]
        return np.array(self._f(t), dtype=float).reshape(self.n, self.n)

    def batch(self, ts: np.ndarray) -> np.ndarray:
        ts = np.asarray(ts, dtype=float)
        if self._parts is None:
            return stack_entries(self._f(ts), ts.shape, self.n)
        f, C0, W = self._parts
        flat = ts.ravel()
        out = np.broadcast_to(C0, (flat.size, C0.size)).copy()
        if f is not None:
            raw = [np.asarray(v) for v in f(flat)]
            if any(np.iscomplexobj(v) for v in raw):  # never drop an imaginary part
                raise TypeError("A(t) has complex values")
            vals = np.array([np.broadcast_to(v.astype(float), flat.shape) for v in raw])
            out += vals.T @ W
        return out.reshape(*ts.shape, self.n, self.n)

    @property
    def structure(self):
        """(φ, C₀, C) with A(t) = C₀ + Σ_k φ_k(t) C_k — φ evaluates the distinct functions
        of t at an array of (complex) points, shape (K, points) — for the Taylor engine;
        None when A(t) was compiled entry by entry."""
        if self._parts is None:
            return None
        f, C0, W = self._parts
        n, K = self.n, W.shape[0]

        def phi(ts):
            ts = np.asarray(ts)
            if f is None:
                return np.zeros((0, ts.size))
            return np.array([np.broadcast_to(np.asarray(v, dtype=complex), ts.shape)
                             for v in f(ts)])
        return phi, C0.reshape(n, n), W.reshape(K, n, n)

    def mp(self, ctx, t):
        """A(t) as an mpmath matrix (``ctx`` gives the precision)."""
        if self._mp is None:
            self._mp = sp.lambdify(self._t, list(self._M), "mpmath")
        vals = self._mp(t)  # mpmath's functions at the caller's working precision
        n = self.n
        return ctx.matrix([[ctx.mpf(v) if not isinstance(v, ctx.mpc) else v
                            for v in vals[i * n:(i + 1) * n]] for i in range(n)])


@dataclass(frozen=True)
class PeriodicSystem:
    """dx/dt = A(t)x with period T, ready to integrate.

    Attributes
    ----------
    A : callable
        t ↦ A(t) as an n×n float array (with ``batch`` when vectorised).
    n : int
    period : float
    matrix : sympy.Matrix or None
        The exact A(t) when given symbolically.
    t : sympy.Symbol or None
    trace_integral : sympy.Expr or None
        ∫₀ᵀ tr A(t) dt when known exactly (det B = e^{that}, Liouville).
    description : str
    """

    A: Callable
    n: int
    period: float
    matrix: sp.Matrix | None = None
    t: sp.Symbol | None = None
    period_exact: sp.Expr | None = None
    trace_integral: sp.Expr | None = None
    description: str = ""


def companion_matrix(coeffs: Sequence[sp.Expr]) -> sp.Matrix:
    """The companion system of y^(n) + c_{n−1}y^(n−1) + … + c_0 y = 0 with x = (y, y', …):
    coefficients highest first, the leading one divided out.

    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> companion_matrix([1, 0, 2 - 2 * sp.cos(2 * t)])
    Matrix([
    [               0, 1],
    [2*cos(2*t) - 2, 0]])
    """
    lead = coeffs[0]
    n = len(coeffs) - 1
    if n < 1:
        raise InputError("a periodic equation needs order at least 1", value=coeffs)
    M = sp.zeros(n, n)
    for i in range(n - 1):
        M[i, i + 1] = 1
    for j in range(n):
        M[n - 1, j] = sp.cancel(-coeffs[n - j] / lead)
    return M


def read_period(T: object) -> tuple[float, sp.Expr]:
    if T is None:
        raise InputError("the period T is required")
    if isinstance(T, bool):
        raise InputError(f"the period must be a positive number, got {shown(T)}", value=T)
    value, _ = coerce_number(T)
    if value.free_symbols or not value.is_real or not value.is_positive:
        raise InputError(f"the period must be a positive number, got {shown(value)}",
                         value=T)
    f = float(value)
    if not MIN_PERIOD <= f <= MAX_PERIOD:
        raise InputError(f"the period T = {shown(value)} is outside [{MIN_PERIOD:g}, "
                         f"{MAX_PERIOD:g}], the documented range (rescale time)", value=T)
    return f, value


def exact_trace_integral(M: sp.Matrix, t: sp.Symbol, T: sp.Expr) -> sp.Expr | None:
    """∫₀ᵀ tr A dt exactly when tr A is a constant or a trigonometric polynomial."""
    tr = sp.expand(M.trace())
    if t not in tr.free_symbols:
        return sp.nsimplify(tr * T) if tr.is_Float else tr * T
    try:
        terms = sp.Add.make_args(tr)
        if all(t not in a.free_symbols or isinstance(a.as_independent(t)[1], sp.cos | sp.sin)
               for a in terms):
            value = sp.integrate(tr, (t, 0, T))
            return sp.simplify(value)
    except Exception:  # pragma: no cover - sympy cannot integrate: no exact Liouville value
        return None
    return None


def check_period(A: Callable, T: float) -> None:
    """A(t + T) = A(t) at a few points (a wrong period gives meaningless multipliers)."""
    with np.errstate(all="ignore"):
        for t0 in (0.1234567 * T, 0.5 * T, 0.87654321 * T):
            a, b = (np.asarray(A(x), dtype=float) for x in (t0, t0 + T))
            scale = max(1.0, float(np.max(np.abs(a))))
            if np.all(np.isfinite(a)) and np.max(np.abs(a - b)) > 1e-8 * scale:
                raise InputError(f"A(t) is not periodic with period T = {T:.12g}: "
                                 f"A({t0:.6g}) ≠ A({t0 + T:.6g})", value=T)


def symbolic_matrix(A: object, tsym: sp.Symbol, *, var: str | sp.Symbol | None = None,
                    at: dict | None = None, period: float | None = None,
                    keep: tuple[sp.Symbol, ...] = ()) -> tuple[sp.Matrix, str]:
    """A(t) as an exact sympy matrix (a scalar equation becomes its companion system);
    parameters in ``keep`` may stay free (charts)."""
    if isinstance(A, str | sp.Expr) and not isinstance(A, sp.MatrixBase):
        expr = parse_expr(A).expr if isinstance(A, str) else A
        expr, _ = substitute(expr, at)
        others = sorted((s for s in expr.free_symbols if s != tsym and s not in keep),
                        key=str)
        if var is not None:
            x = as_symbol(var)
        elif len(others) == 1:
            x = others[0]
        else:
            found = ", ".join(map(str, others)) or "none besides " + str(tsym)
            raise VariableError(f"say which symbol is the derivative (var=); the equation "
                                f"has {found}", value=expr)
        try:
            P = sp.Poly(sp.expand(expr), x)
        except sp.PolynomialError:
            raise InputError(f"the equation must be a polynomial in the derivative {x}",
                             value=expr) from None
        coeffs = P.all_coeffs()
        M = companion_matrix(coeffs)
        if coeffs[0].free_symbols - {tsym}:
            samples = np.ones(1)  # parametric: not checked before the values are known
        else:
            lead = sp.lambdify(tsym, coeffs[0], "numpy")
            samples = np.broadcast_to(np.asarray(lead(np.linspace(0, period or 1, 257)),
                                                 dtype=float), 257)
        if not (np.all(samples > 0) or np.all(samples < 0)):
            raise InputError(f"the leading coefficient {coeffs[0]} vanishes on [0, T]",
                             value=expr)
        description = f"{sp.sstr(expr)} = 0 (companion system)"
    else:
        M, _ = as_matrix(A)
        M, _ = substitute(M, at) if at else (M, False)
        text = sp.sstr(M.tolist()) if M.rows <= 4 else ""  # (printing 4,096 entries: 5 s)
        description = (f"A({tsym}) = {text}" if text and len(text) <= 100 else
                       f"a {M.rows}×{M.rows} A({tsym})")
    return M, description


def _check_dimension(n: int) -> None:
    if n > MAX_PERIODIC_DIMENSION:
        raise InputError(f"a periodic system of dimension {n} is beyond the documented limit "
                         f"{MAX_PERIODIC_DIMENSION} (compiling A(t) and counting the "
                         f"multipliers exactly take more than seconds beyond it)",
                         value=n)


@checked
def periodic_system(A: object, t: str | sp.Symbol | None = None, T: object = None, *,
                    var: str | sp.Symbol | None = None,
                    at: dict | None = None) -> PeriodicSystem:
    """Read dx/dt = A(t)x: a sympy/nested-list matrix in ``t``, a callable t ↦ A(t), or a
    scalar equation y^(n) + c_{n−1}(t)y^(n−1) + … + c_0(t)y = 0 written as a polynomial in
    the derivative ``var`` (``"s^2 + 0.2 s + 2 - 2 cos(2t)"``), turned into its companion
    system.

    Parameters
    ----------
    A : sympy Matrix, nested lists, callable, string or sympy expression
        The system matrix, or the scalar equation.
    t : str or sympy.Symbol, optional
        The time variable (default ``t``).
    T : number, sympy expression or string
        The period.
    var : str or sympy.Symbol, optional
        The derivative symbol of a scalar equation (found when it is the only other one).
    at : dict, optional
        Parameter values.

    Returns
    -------
    PeriodicSystem

    Examples
    --------
    >>> sys = periodic_system("s^2 + 2 - 2*cos(2t)", "t", "pi")
    >>> sys.n, sys.period_exact, sys.trace_integral
    (2, pi, 0)
    """
    if isinstance(A, PeriodicSystem):
        return A
    Tf, Te = read_period(T)
    refuse_system_model(A)
    if callable(A) and not isinstance(A, sp.Basic):
        try:
            A0 = np.asarray(A(0.0), dtype=float)
        except Exception as exc:
            raise InputError(f"A(t) could not be evaluated at t = 0: {exc}") from None
        if A0.ndim != 2 or A0.shape[0] != A0.shape[1]:
            raise MatrixShapeError(f"A(0) must be a square matrix, got shape {A0.shape}")
        _check_dimension(A0.shape[0])
        check_period(A, Tf)
        return PeriodicSystem(A, A0.shape[0], Tf, period_exact=Te, description="A(t)")
    tsym = as_symbol(t) if t is not None else sp.Symbol("t")
    M, description = symbolic_matrix(A, tsym, var=var, at=at, period=Tf)
    _check_dimension(M.rows)
    free = sorted((s for s in M.free_symbols if s != tsym), key=str)
    if free:
        raise VariableError(f"A({tsym}) has free parameters {', '.join(map(str, free))}: "
                            f"give their values with at=", value=M)
    compiled = _Compiled(M, tsym)
    try:
        with np.errstate(all="ignore"):
            compiled(0.0)
    except Exception as exc:
        raise InputError(f"A({tsym}) cannot be evaluated numerically: {exc}") from None
    check_period(compiled, Tf)
    return PeriodicSystem(compiled, M.rows, Tf, matrix=M, t=tsym, period_exact=Te,
                          trace_integral=exact_trace_integral(M, tsym, Te),
                          description=description)
