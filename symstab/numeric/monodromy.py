"""Monodromy matrices of periodic linear systems dx/dt = A(t)x (P10).

Chebyshev spectral collocation of the fundamental matrix (the default: on each piece of
[0, T] the solution is a polynomial at Chebyshev points, solved as one linear system;
nodes are doubled and pieces split until the Chebyshev tail is below the tolerance), the
paper's fixed-step methods (Euler, classical Runge–Kutta), scipy's DOP853 (optional),
and mpmath's Taylor integrator at ``dps`` digits for verification.  Every method returns
an error estimate: the Chebyshev tail, or the difference of two resolutions (or two
tolerances).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .spectral import chebyshev

__all__ = ["monodromy_matrix", "monodromy_batch", "sample"]


def sample(A: Callable, ts: np.ndarray, n: int) -> np.ndarray:
    """A(t) at every t of ``ts`` as an array of shape (len(ts), n, n); uses ``A.batch``
    when the callable provides a vectorised form."""
    batch = getattr(A, "batch", None)
    if batch is not None:
        return batch(ts)
    return np.array([np.asarray(A(float(t)), dtype=float).reshape(n, n) for t in ts])


def _chebyshev_coefficients(values: np.ndarray) -> np.ndarray:
    """Chebyshev coefficients of the interpolant of values at x_j = cos(πj/N) (axis 0)."""
    N = values.shape[0] - 1
    ext = np.concatenate([values, values[N - 1:0:-1]], axis=0)
    c = np.real(np.fft.fft(ext, axis=0))[: N + 1] / N
    c[0] /= 2
    c[N] /= 2
    return c


_CHEB: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _piece(A: Callable, a: float, b: float, n: int, N: int) -> tuple[np.ndarray, float,
                                                                     float]:
    """X(b) with X' = A(t)X, X(a) = E by collocation at N + 1 Chebyshev points, the size
    of the last Chebyshev coefficients of X (relative to max ``|X|``) plus rounding, and
    max ``|X|`` on the piece (the growth)."""
    if N not in _CHEB:
        _CHEB[N] = chebyshev(N)
    x, D = _CHEB[N]
    ts = a + (b - a) * (x + 1) / 2          # ts[0] = b, ts[N] = a
    At = sample(A, ts[:N], n)
    Dt = D * (2 / (b - a))
    eye = np.eye(n)
    M = Dt[:N, None, :N, None] * eye[None, :, None, :]   # kron(Dt, E) as a 4-index array
    idx = np.arange(N)
    M[idx, :, idx, :] -= At
    M = M.reshape(N * n, N * n)
    rhs = -(Dt[:N, N][:, None, None] * eye).reshape(N * n, n)  # the known X(a) = E
    X = np.linalg.solve(M, rhs).reshape(N, n, n)
    values = np.concatenate([X, np.eye(n)[None]], axis=0)
    c = _chebyshev_coefficients(values)
    scale = max(float(np.max(np.abs(values))), 1.0)
    tail = float(np.max(np.abs(c[-3:]))) / scale
    return X[0], tail + 2 * N * np.finfo(float).eps, scale  # + the solve's rounding


GROWTH = 8.0  # largest max |X| accepted on one collocation piece


def _collocation(A: Callable, T: float, n: int, tol: float, nodes: int | None,
                 max_nodes: int = 64, max_pieces: int = 4096) -> tuple[np.ndarray, float]:
    start = nodes or 16
    tol = max(tol, 20 * max_nodes * float(np.finfo(float).eps))  # not below rounding
    stack = [(0.0, float(T))]
    done: list[tuple[np.ndarray, float]] = []  # pieces in time order, absolute errors
    pieces = 0
    last = start
    while stack:
        a, b = stack.pop()
        N = last
        while True:
            Xp, tail, growth = _piece(A, a, b, n, N)
            if tail <= tol or nodes is not None or N >= max_nodes:
                break
            N *= 2
        # a piece whose solution grows a lot is ill-conditioned as one linear system:
        # the product of short, well-conditioned pieces is accurate instead
        too_big = growth > GROWTH and (b - a) > T / 2**20
        if (tail > tol or too_big) and nodes is None:
            pieces += 1
            if pieces > max_pieces:
                raise ValueError("collocation does not converge: A(t) is not smooth enough, "
                                 "or the tolerance is below rounding")
            mid = (a + b) / 2
            stack += [(mid, b), (a, mid)]
            continue
        done.append((Xp, tail * growth))
        last = N if nodes is None else start  # the next piece is probably alike
    # first-order propagation through the actual partial products: the error of piece k
    # (tail × its scale, max-entry) is multiplied by ‖later pieces‖ and ‖earlier pieces‖
    prefix = [np.eye(n)]
    for Xp, _ in done:
        prefix.append(Xp @ prefix[-1])
    suffix = np.eye(n)
    err = 0.0
    for k in range(len(done) - 1, -1, -1):
        Xp, e = done[k]
        err += np.linalg.norm(suffix, 2) * n * e * np.linalg.norm(prefix[k], 2)
        suffix = suffix @ Xp
    X = prefix[-1]
    rounding = 1e-15 * n * float(np.max(np.abs(X)))
    return X, max(float(err), rounding)


def monodromy_batch(A_batch: Callable, T: float, n: int, count: int, *, pieces: int = 8,
                    N: int = 32, tol: float = 1e-12) -> tuple[np.ndarray, np.ndarray,
                                                               np.ndarray]:
    """Collocation monodromy matrices of ``count`` systems at once (a chart row).

    ``A_batch(ts)`` returns shape (count, len(ts), n, n).  Every system gets the same
    ``pieces`` uniform pieces of ``N`` nodes, one batched solve per piece.  Returns
    (X, error, ok): ``ok[k]`` says whether system k met the same acceptance rules as
    :func:`monodromy_matrix` (Chebyshev tail below ``tol``, growth ≤ 8 on every piece);
    the others must be recomputed one by one.  The error estimate is the same first-order
    propagation through the partial products.
    """
    if N not in _CHEB:
        _CHEB[N] = chebyshev(N)
    x, D = _CHEB[N]
    tol = max(tol, 20 * 64 * float(np.finfo(float).eps))
    h = T / pieces
    Dt = D * (2 / h)
    eye = np.eye(n)
    base = Dt[:N, None, :N, None] * eye[None, :, None, :]
    rhs = -(Dt[:N, N][:, None, None] * eye).reshape(N * n, n)
    ok = np.ones(count, dtype=bool)
    done = []
    for k in range(pieces):
        a = k * h
        ts = a + h * (x + 1) / 2
        At = A_batch(ts[:N])                                   # (count, N, n, n)
        M = np.broadcast_to(base, (count, *base.shape)).copy()
        for j in range(N):
            M[:, j, :, j, :] -= At[:, j]
        X = np.linalg.solve(M.reshape(count, N * n, N * n), rhs).reshape(count, N, n, n)
        values = np.concatenate([X, np.broadcast_to(eye, (count, 1, n, n))], axis=1)
        c = _chebyshev_coefficients(np.moveaxis(values, 1, 0))  # (N + 1, count, n, n)
        scale = np.maximum(np.max(np.abs(values), axis=(1, 2, 3)), 1.0)
        tail = np.max(np.abs(c[-3:]), axis=(0, 2, 3)) / scale + 2 * N * np.finfo(float).eps
        ok &= (tail <= tol) & (scale <= GROWTH) & np.isfinite(tail)
        done.append((X[:, 0], tail * scale))
    prefix = [np.broadcast_to(eye, (count, n, n))]
    for Xp, _ in done:
        prefix.append(Xp @ prefix[-1])
    suffix = np.broadcast_to(eye, (count, n, n))
    err = np.zeros(count)
    for k in range(len(done) - 1, -1, -1):
        Xp, e = done[k]
        err += (np.linalg.norm(suffix, 2, axis=(1, 2)) * n * e
                * np.linalg.norm(prefix[k], 2, axis=(1, 2)))
        suffix = suffix @ Xp
    X = prefix[-1]
    rounding = 1e-15 * n * np.max(np.abs(X), axis=(1, 2))
    return X, np.maximum(err, rounding), ok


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

    ctx = mpmath.mp  # at dps digits for the whole integration (mpmath's functions read it)
    cols = []
    with mpmath.workdps(dps):
        T = T(ctx) if callable(T) else ctx.mpf(T)
        for j in range(n):
            e = [ctx.mpf(1) if i == j else ctx.mpf(0) for i in range(n)]
            f = ctx.odefun(lambda t, y: list(A_mp(ctx, t) * ctx.matrix(y)), 0, e)
            cols.append(f(T))
    return np.array([[float(cols[j][i]) for j in range(n)] for i in range(n)]), cols


def monodromy_matrix(A: Callable, T: float, n: int, *, method: str = "collocation",
                     steps: int = 1000, rtol: float = 1e-12, dps: int = 30,
                     nodes: int | None = None,
                     A_mp: Callable | None = None) -> tuple[np.ndarray, float]:
    """(X(T), error estimate) for X' = A(t)X, X(0) = E.

    ``collocation`` (default) solves on pieces of [0, T] with 16, 32, 64 Chebyshev
    nodes (or exactly ``nodes``), splitting pieces until the relative Chebyshev tail is
    below ``rtol``; the estimate is that tail propagated through the product.  ``euler``
    and ``rk4`` compare ``steps`` with ``2·steps`` (the estimate is the
    difference scaled by the method's order); ``dop853`` compares 100·rtol with rtol;
    ``mp`` integrates at ``dps`` and ``dps + 10`` digits (``A_mp(ctx, t)`` an mpmath
    matrix).
    """
    if method == "collocation":
        return _collocation(A, T, n, rtol, nodes)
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
