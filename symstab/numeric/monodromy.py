"""Monodromy matrices of periodic linear systems dx/dt = A(t)x (P10).

The paper's fixed-step methods (Euler, classical Runge–Kutta), scipy's DOP853 (optional),
and mpmath's Taylor integrator at ``dps`` digits for verification.  Every method
returns an error estimate from two resolutions (or two tolerances).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["monodromy_matrix"]


def _fixed(A: Callable, T: float, n: int, steps: int, method: str) -> np.ndarray:
    h = T / steps
    X = np.eye(n)
    t = 0.0
    for _ in range(steps):
        if method == "euler":
            X = X + h * (A(t) @ X)
        else:  # classical RK4
            k1 = A(t) @ X
            k2 = A(t + h / 2) @ (X + h / 2 * k1)
            k3 = A(t + h / 2) @ (X + h / 2 * k2)
            k4 = A(t + h) @ (X + h * k3)
            X = X + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
    return X


def _dop853(A: Callable, T: float, n: int, rtol: float) -> np.ndarray:
    from scipy.integrate import solve_ivp

    def rhs(t, y):
        return (A(t) @ y.reshape(n, n)).ravel()

    sol = solve_ivp(rhs, (0.0, T), np.eye(n).ravel(), method="DOP853", rtol=rtol,
                    atol=rtol * 1e-3)
    return sol.y[:, -1].reshape(n, n)


def _mp(A_mp: Callable, T, n: int, dps: int):
    import mpmath

    ctx = mpmath.mp.clone()
    ctx.dps = dps
    cols = []
    for j in range(n):
        e = [ctx.mpf(1) if i == j else ctx.mpf(0) for i in range(n)]
        f = ctx.odefun(lambda t, y: list(A_mp(ctx, t) * ctx.matrix(y)), 0, e)
        cols.append(f(ctx.mpf(T)))
    return np.array([[float(cols[j][i]) for j in range(n)] for i in range(n)]), cols


def monodromy_matrix(A: Callable, T: float, n: int, *, method: str = "rk4",
                     steps: int = 1000, rtol: float = 1e-12, dps: int = 30,
                     A_mp: Callable | None = None) -> tuple[np.ndarray, float]:
    """(X(T), error estimate) for X' = A(t)X, X(0) = E.

    ``euler`` and ``rk4`` compare ``steps`` with ``2·steps`` (the estimate is the
    difference scaled by the method's order); ``dop853`` compares 100·rtol with rtol;
    ``mp`` integrates at ``dps`` and ``dps + 10`` digits (``A_mp(ctx, t)`` an mpmath
    matrix).
    """
    if method in ("euler", "rk4"):
        X1 = _fixed(A, T, n, steps, method)
        X2 = _fixed(A, T, n, 2 * steps, method)
        order = 1 if method == "euler" else 4
        return X2, float(np.max(np.abs(X2 - X1))) / (2**order - 1)
    if method == "dop853":
        X1 = _dop853(A, T, n, min(rtol * 100, 1e-3))
        X2 = _dop853(A, T, n, rtol)
        return X2, float(np.max(np.abs(X2 - X1)))
    if method == "mp":
        if A_mp is None:
            raise ValueError("method 'mp' needs A_mp(ctx, t)")
        X1, _ = _mp(A_mp, T, n, dps)
        X2, _ = _mp(A_mp, T, n, dps + 10)
        return X2, float(np.max(np.abs(X2 - X1)))
    raise ValueError(f"unknown method {method!r}")
