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


def _tail_weights(N: int) -> np.ndarray:
    """W with (W v)_k = the Chebyshev coefficients k = N − 2, N − 1, N of the interpolant
    of values v_j at x_j = cos(πj/N): c_k = (v_0 + (−1)^k v_N + 2 Σ_{0<j<N} v_j cos(πjk/N))
    / N, halved for k = N (the discrete cosine transform, only the three the tail test
    reads)."""
    j = np.arange(N + 1)
    k = np.arange(N - 2, N + 1)[:, None]
    W = 2 * np.cos(np.pi * j * k / N) / N
    W[:, 0] /= 2
    W[:, N] /= 2
    W[-1] /= 2
    return W


_CHEB: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def _solve_pieces(At: np.ndarray, a: float, b: float, n: int, N: int
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """X(b) with X' = A(t)X, X(a) = E by collocation at N + 1 Chebyshev points, for a
    stack of systems: ``At`` of shape (count, N, n, n) holds A at the nodes ts[:N].
    Returns X(b), the size of the last Chebyshev coefficients of X (relative to max
    ``|X|``) plus rounding, and max ``|X|`` on the piece (the growth), each per system."""
    count = At.shape[0]
    _, D, W = _nodes(N)
    Dt = D * (2 / (b - a))
    eye = np.eye(n)
    M = np.empty((count, N, n, N, n))
    M[:] = Dt[:N, None, :N, None] * eye[None, :, None, :]   # kron(Dt, E) per system
    idx = np.arange(N)
    M[:, idx, :, idx, :] -= At.transpose(1, 0, 2, 3)
    rhs = -(Dt[:N, N][:, None, None] * eye).reshape(N * n, n)  # the known X(a) = E
    X = np.linalg.solve(M.reshape(count, N * n, N * n), rhs).reshape(count, N, n, n)
    # the last Chebyshev coefficients of X on the nodes, X(a) = E included
    c = np.tensordot(X, W[:, :N], axes=([1], [1])) + W[:, N] * eye[..., None]
    scale = np.maximum(np.max(np.abs(X), axis=(1, 2, 3)), 1.0)
    tail = np.max(np.abs(c), axis=(1, 2, 3)) / scale
    return X[:, 0], tail + 2 * N * np.finfo(float).eps, scale  # + the solve's rounding


def _nodes(N: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Chebyshev points, differentiation matrix and tail weights (cached)."""
    if N not in _CHEB:
        _CHEB[N] = (*chebyshev(N), _tail_weights(N))
    return _CHEB[N]


def _node_times(a: float, b: float, N: int) -> np.ndarray:
    """The collocation nodes on [a, b] except a itself (ts[0] = b)."""
    x = _nodes(N)[0]
    return (a + (b - a) * (x + 1) / 2)[:N]


def _piece(A: Callable, a: float, b: float, n: int, N: int) -> tuple[np.ndarray, float,
                                                                     float]:
    """One system on one piece: see :func:`_solve_pieces`."""
    X, tail, scale = _solve_pieces(sample(A, _node_times(a, b, N), n)[None], a, b, n, N)
    return X[0], float(tail[0]), float(scale[0])


def _propagate(done: list[tuple[np.ndarray, np.ndarray]], n: int
               ) -> tuple[np.ndarray, np.ndarray]:
    """The product of the pieces (stacks of shape (count, n, n), in time order) and its
    error: to first order, the error of piece k (max-entry, absolute) times ‖the later
    pieces‖ and ‖the earlier pieces‖ — the actual partial products, not a product of
    norms."""
    count = done[0][0].shape[0]
    eye = np.broadcast_to(np.eye(n), (count, n, n))
    prefix = [eye]
    for Xp, _ in done:
        prefix.append(Xp @ prefix[-1])
    suffix = eye
    err = np.zeros(count)
    for k in range(len(done) - 1, -1, -1):
        Xp, e = done[k]
        err += (np.linalg.norm(suffix, 2, axis=(1, 2)) * n * e
                * np.linalg.norm(prefix[k], 2, axis=(1, 2)))
        suffix = suffix @ Xp
    X = prefix[-1]
    return X, np.maximum(err, 1e-15 * n * np.max(np.abs(X), axis=(1, 2)))


GROWTH = 8.0  # largest max |X| accepted on one collocation piece
MAX_NODES = 64
TOL_FLOOR = 20 * MAX_NODES * float(np.finfo(float).eps)  # tolerances are not below rounding


def _collocation(A: Callable, T: float, n: int, tol: float, nodes: int | None,
                 max_pieces: int = 4096) -> tuple[np.ndarray, float]:
    start = nodes or 16
    tol = max(tol, TOL_FLOOR)
    stack = [(0.0, float(T))]
    done: list[tuple[np.ndarray, float]] = []  # pieces in time order, absolute errors
    pieces = 0
    last = start
    while stack:
        a, b = stack.pop()
        N = last
        while True:
            Xp, tail, growth = _piece(A, a, b, n, N)
            if tail <= tol or nodes is not None or N >= MAX_NODES:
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
        done.append((Xp[None], np.array([tail * growth])))
        last = N if nodes is None else start  # the next piece is probably alike
    X, err = _propagate(done, n)
    return X[0], float(err[0])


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
    tol = max(tol, TOL_FLOOR)
    h = T / pieces
    ok = np.ones(count, dtype=bool)
    done = []
    for k in range(pieces):
        a, b = k * h, (k + 1) * h
        Xp, tail, scale = _solve_pieces(A_batch(_node_times(a, b, N)), a, b, n, N)
        ok &= (tail <= tol) & (scale <= GROWTH) & np.isfinite(tail)
        done.append((Xp, tail * scale))
    X, err = _propagate(done, n)
    return X, err, ok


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


def mp_monodromy(A_mp: Callable, T, n: int, dps: int):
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
        X1, _ = mp_monodromy(A_mp, T, n, dps)
        X2, _ = mp_monodromy(A_mp, T, n, dps + 10)
        return X2, float(np.max(np.abs(X2 - X1)))
    raise ValueError(f"unknown method {method!r}")
