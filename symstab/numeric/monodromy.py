"""Monodromy matrices of periodic linear systems dx/dt = A(t)x (P10).

Gauss–Legendre collocation (on each piece of [0, T] the solution is the polynomial
through the 8 Gauss points that satisfies the equation there — an implicit Runge–Kutta
step of order 16, one linear system of size 8n), Gragg–Bulirsch–Stoer extrapolation
(the explicit midpoint rule at 2, 4, 6, 8, 12, 16 and 24 steps extrapolated in h² to
order 14: products of n × n matrices only, the cheaper one for large n), both computed
as one step and as two half steps with pieces halved until Richardson's estimate of the
half steps' error is below the tolerance; the paper's fixed-step methods (Euler,
classical Runge–Kutta), scipy's DOP853 (optional), and mpmath's Taylor integrator at
``dps`` digits for verification.  Every method returns an error estimate: Richardson's,
or the difference of two resolutions (or two tolerances)."""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction

import numpy as np

from ..errors import shown

__all__ = ["monodromy_matrix", "monodromy_batch", "sample", "EXTRAPOLATION_FROM",
           "NotAnalytic"]

EXTRAPOLATION_FROM = 16  # "auto": extrapolation from this dimension (collocation's dense
# stage solves of size 8n cost 3·(8n)³/3 a piece, extrapolation's products 72·2n³)


def sample(A: Callable, ts: np.ndarray, n: int) -> np.ndarray:
    """A(t) at every t of ``ts`` as an array of shape (len(ts), n, n); uses ``A.batch``
    when the callable provides a vectorised form."""
    batch = getattr(A, "batch", None)
    if batch is not None:
        return batch(ts)
    return np.array([np.asarray(A(float(t)), dtype=float).reshape(n, n) for t in ts])


STAGES = 8  # Gauss–Legendre collocation points per piece: order 16


def _gauss(s: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Gauss–Legendre collocation on [0, 1] with s points: nodes c, weights b and the
    matrix a_ij = ∫_0^{c_i} ℓ_j (ℓ_j the Lagrange basis at the nodes), integrated by an
    s-point Gauss rule on [0, c_i] (exact for degree s − 1; no Vandermonde solve)."""
    if s not in _GAUSS:
        x, w = np.polynomial.legendre.leggauss(s)
        c, b = (x + 1) / 2, w / 2
        a = np.empty((s, s))
        for i in range(s):
            tau = c[i] * c  # the same rule mapped to [0, c_i]
            for j in range(s):
                others = np.delete(c, j)
                ell = np.prod((tau[:, None] - others) / (c[j] - others), axis=1)
                a[i, j] = c[i] * np.dot(b, ell)
        _GAUSS[s] = (c, b, a)
    return _GAUSS[s]


_GAUSS: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def _step(At: np.ndarray, h: float | np.ndarray, n: int) -> np.ndarray:
    """Propagators P with X(t + h) = P X(t) by s-stage Gauss–Legendre collocation, for a
    stack of systems: ``At`` of shape (count, s, n, n) holds A at the nodes.  The stage
    derivatives K_i = A_i (E + h Σ_j a_ij K_j) are one linear system of size s·n with n
    right-hand sides; P = E + h Σ_i b_i K_i.  Cost s³n³ per step — linear in the number
    of steps, cubic in n (a dense collocation over a whole piece is (N n)³).  ``h`` is
    one step length, or one per system."""
    count, s = At.shape[:2]
    _, b, a = _gauss(s)
    eye = np.eye(n)
    h = np.reshape(np.asarray(h, dtype=float), (-1, 1, 1, 1, 1))
    # (E_sn − h·blockdiag(A_i)·(a ⊗ E)) K = [A_i]
    M = -h * a[None, :, None, :, None] * At[:, :, :, None, :]      # (count, s, n, s, n)
    M = M.reshape(count, s * n, s * n)
    M[:, np.arange(s * n), np.arange(s * n)] += 1.0
    K = np.linalg.solve(M, At.reshape(count, s * n, n)).reshape(count, s, n, n)
    return eye + h[:, :, :, 0, 0] * np.einsum("i,kijl->kjl", b, K)


def _solve_pieces(A_at: Callable, a: float, b: float, n: int, count: int,
                  full: np.ndarray | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """X(b) with X' = A(t)X, X(a) = E for a stack of ``count`` systems (``A_at(ts)`` of
    shape (count, len(ts), n, n)): one Gauss–Legendre step over [a, b] (or ``full``,
    already known) and two half steps.  Returns the two-half-step propagator, its error
    estimate relative to max |X|, max |X| (the growth), and the two half-step
    propagators (the full steps of the halves, should the piece be split).

    The estimate is Richardson's: a step of order 2s errs by C h^(2s+1), two half steps
    by C h^(2s+1)/2^(2s), so the error of the half steps is |P2 − P1|/(2^(2s) − 1) —
    plus rounding.  It is an estimate, valid once the step is in the asymptotic range;
    a difference above ``ASYMPTOTIC`` (the step clearly too long) is returned as it is,
    so that the caller splits the piece."""
    s = STAGES
    c = _gauss(s)[0]
    h = b - a
    mid = a + h / 2
    times = [a + h / 2 * c, mid + h / 2 * c] + ([] if full is not None else [a + h * c])
    At = A_at(np.concatenate(times))
    left, right = _step(At[:, :s], h / 2, n), _step(At[:, s:2 * s], h / 2, n)
    P1 = full if full is not None else _step(At[:, 2 * s:], h, n)
    P2 = right @ left
    scale = np.maximum(np.max(np.abs(P2), axis=(1, 2)), 1.0)
    diff = np.max(np.abs(P2 - P1), axis=(1, 2)) / scale
    est = np.where(diff <= ASYMPTOTIC, diff / (2.0 ** (2 * s) - 1), diff)
    return P2, est + ROUNDING * n * np.finfo(float).eps, scale, (left, right)


BATCH_FLOATS = 1 << 22  # floats per batched call (32 MB): pieces are cut into chunks


def _chunks(count: int, per_piece: int) -> list[slice]:
    size = max(1, BATCH_FLOATS // max(per_piece, 1))
    return [slice(k, min(k + size, count)) for k in range(0, count, size)]


def _collocation_pieces(A: Callable, spans: np.ndarray, n: int) -> np.ndarray:
    """Gauss–Legendre propagators over the pieces ``spans`` (shape (P, 2)) of one
    system, all at once: A sampled once for every node, the stage systems solved as one
    stack (in chunks of ``BATCH_FLOATS``)."""
    s = STAGES
    c = _gauss(s)[0]
    a, h = spans[:, 0], spans[:, 1] - spans[:, 0]
    out = np.empty((len(spans), n, n))
    for part in _chunks(len(spans), (s * n) ** 2):
        ts = (a[part, None] + h[part, None] * c[None, :]).ravel()
        At = sample(A, ts, n).reshape(-1, s, n, n)
        out[part] = _step(At, h[part], n)
    return out


def _richardson(propagate: Callable, A: Callable, spans: np.ndarray, fulls: list, n: int,
                order: int, rounding: float):
    """Every piece as one step and two half steps (``propagate(A, spans, n)`` computes
    the steps of many pieces at once; a full step already known from a split is in
    ``fulls``).  Returns the two-half-step propagators, Richardson's estimate of their
    error relative to max |X| — |P2 − P1|/(2^order − 1) plus ``rounding``·n·eps — the
    growth max |X| (at least 1), and the half steps (the full steps of the halves,
    should a piece be split).  A difference above ``ASYMPTOTIC`` (the step clearly too
    long, outside the asymptotic range) is returned as it is, so that the piece is
    split."""
    mid = (spans[:, 0] + spans[:, 1]) / 2
    need = [k for k, f in enumerate(fulls) if f is None]
    halves = np.concatenate([np.stack([spans[:, 0], mid], 1), np.stack([mid, spans[:, 1]], 1),
                             spans[need]])
    steps = propagate(A, halves, n)
    count = len(spans)
    left, right = steps[:count], steps[count:2 * count]
    P1 = np.empty_like(left)
    P1[need] = steps[2 * count:]
    for k, f in enumerate(fulls):
        if f is not None:
            P1[k] = f
    P2 = right @ left
    scale = np.maximum(np.max(np.abs(P2), axis=(1, 2)), 1.0)
    diff = np.max(np.abs(P2 - P1), axis=(1, 2)) / scale
    est = np.where(diff <= ASYMPTOTIC, diff / (2.0 ** order - 1), diff)
    return P2, est + rounding * n * np.finfo(float).eps, scale, (left, right)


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
        err += _norm2(suffix) * n * e * _norm2(prefix[k])
        suffix = suffix @ Xp
    X = prefix[-1]
    return X, np.maximum(err, 1e-15 * n * np.max(np.abs(X), axis=(1, 2)))


def _norm2(X: np.ndarray) -> np.ndarray:
    """Spectral norms of a stack of matrices: closed form for 2 × 2 (the charts' case,
    no SVD), else numpy's SVD-based norm."""
    if X.shape[-1] == 2:
        f2 = np.sum(X * X, axis=(-2, -1))
        det = X[..., 0, 0] * X[..., 1, 1] - X[..., 0, 1] * X[..., 1, 0]
        return np.sqrt((f2 + np.sqrt(np.maximum(f2 * f2 - 4 * det * det, 0.0))) / 2)
    return np.linalg.norm(X, 2, axis=(-2, -1))


GROWTH = 8.0  # largest max |X| accepted on one piece
ASYMPTOTIC = 1e-6  # a larger one-step/two-half-step difference: the step is too long
PIECE_MARGIN = 0.01  # each piece is held to 1 % of the tolerance: the product of the
# pieces then stays well inside it (one more halving costs little at order 16)
ROUNDING = 8  # rounding of one piece, in units of n·eps (the stage systems are well
# conditioned: ‖h·a ⊗ A‖ is small on an accepted piece)
TOL_FLOOR = 1e-14  # tolerances are not below rounding


def _limit(tol: float, n: int, rounding: float = ROUNDING) -> float:
    """The estimate a piece must meet: 1 % of the tolerance, but not below twice its
    rounding (``rounding`` units of n·eps)."""
    return max(tol * PIECE_MARGIN, 2 * rounding * n * float(np.finfo(float).eps))


def _adaptive(A: Callable, T: float, n: int, tol: float, pieces_hint: int | None,
              propagate: Callable, order: int, rounding: float,
              max_pieces: int = 1 << 16) -> tuple[np.ndarray, float]:
    """Pieces of [0, T] halved until Richardson's estimate (:func:`_richardson`) meets
    the limit and the growth on every piece is at most ``GROWTH``; the product and its
    propagated error.  The pieces of one halving level are computed together (one
    batched call), so the cost is the arithmetic, not a Python loop per piece."""
    tol = max(tol, TOL_FLOOR)
    count = pieces_hint or 4
    level = [(k * T / count, (k + 1) * T / count, None) for k in range(count)]
    done: list[tuple[float, np.ndarray, float]] = []  # (start, propagator, absolute error)
    splits = 0
    limit = _limit(tol, n, rounding)
    while level:
        spans = np.array([(a, b) for a, b, _ in level], dtype=float)
        X, est, growth, (left, right) = _richardson(propagate, A, spans,
                                                    [f for *_, f in level], n, order,
                                                    rounding)
        following = []
        for k, (a, b, _) in enumerate(level):
            # a piece whose solution grows a lot is ill-conditioned: the product of short,
            # well-conditioned pieces is accurate instead
            too_big = growth[k] > GROWTH and (b - a) > T / 2**20
            if (not est[k] <= limit or too_big) and pieces_hint is None:
                splits += 1
                if splits > max_pieces:
                    raise ValueError("the integration does not converge: A(t) is not "
                                     "smooth enough, or the tolerance is below rounding")
                mid = (a + b) / 2
                following += [(a, mid, left[k]), (mid, b, right[k])]
            else:
                done.append((a, X[k], float(est[k] * growth[k])))
        level = following
    done.sort(key=lambda d: d[0])
    X, err = _propagate([(x[None], np.array([e])) for _, x, e in done], n)
    return X[0], float(err[0])


def _collocation(A: Callable, T: float, n: int, tol: float, pieces_hint: int | None
                 ) -> tuple[np.ndarray, float]:
    return _adaptive(A, T, n, tol, pieces_hint, _collocation_pieces, 2 * STAGES, ROUNDING)


# Bulirsch's step numbers: the extrapolated value has order 14 from 72 evaluations of
# A(t)·X per piece, and its Lagrange weights at h² = 0 sum in modulus to 7.4 (the
# harmonic 2, 4, …, 16 reaches order 16 with 72 but amplifies rounding by 119)
BULIRSCH = (2, 4, 6, 8, 12, 16, 24)


def _weights(steps: tuple[int, ...]) -> np.ndarray:
    """Lagrange weights at h² = 0 for the nodes h_j² = (1/m_j)²: Σ_j w_j T_j is the
    polynomial extrapolation (Aitken–Neville) of the values T_j."""
    x = [Fraction(1, m * m) for m in steps]
    w = []
    for j, xj in enumerate(x):
        p = Fraction(1)
        for i, xi in enumerate(x):
            if i != j:
                p *= xi / (xi - xj)
        w.append(float(p))
    return np.array(w)


_W_FULL = _weights(BULIRSCH)
LEBESGUE = float(np.sum(np.abs(_W_FULL)))  # rounding amplification of the extrapolation


def _gragg(A: Callable, spans: np.ndarray, n: int) -> np.ndarray:
    """X(b) with X(a) = E over every piece (a, b) of ``spans`` by Gragg's explicit
    midpoint rule at the step numbers ``BULIRSCH``, extrapolated in h² (Bulirsch–Stoer
    without smoothing: the midpoint rule's error has an expansion in even powers of h
    for an even number of steps).  All pieces and all step numbers run in lockstep, one
    stacked product A(t)·z per substep, A sampled once: 72 products n×n·n×n per piece,
    against collocation's dense solve of size 8n."""
    steps = np.array(BULIRSCH)
    K, total = len(steps), int(np.sum(steps))
    offsets = np.concatenate(([0], np.cumsum(steps)))[:K]
    frac = np.concatenate([np.arange(m) / m for m in steps])  # every substep's start
    out = np.empty((len(spans), n, n))
    for part in _chunks(len(spans), total * n * n):
        a, H = spans[part, 0], spans[part, 1] - spans[part, 0]
        P = len(a)
        As = sample(A, (a[:, None] + H[:, None] * frac[None, :]).ravel(), n)
        As = As.reshape(P, total, n, n)
        h = (H[:, None] / steps[None, :])[:, :, None, None]
        prev = np.broadcast_to(np.eye(n), (P, K, n, n)).copy()
        z = prev + h * As[:, :1]  # every sequence starts at t = a: A(a)·E
        for i in range(1, int(steps[-1])):
            j0 = int(np.searchsorted(steps, i, side="right"))  # the sequences still running
            new = prev[:, j0:] + 2 * h[:, j0:] * (As[:, offsets[j0:] + i] @ z[:, j0:])
            prev[:, j0:] = z[:, j0:]
            z[:, j0:] = new
        out[part] = np.einsum("j,pjkl->pkl", _W_FULL, z)
    return out


class NotAnalytic(ValueError):
    """The structured A(t) is not analytic near the real axis (the Taylor engine's
    circle samples say so): the caller integrates it otherwise."""


TAYLOR_NODES = 64  # samples of each φ_k on a circle: its Taylor coefficients by FFT
TAYLOR_USED = 40  # coefficients of φ_k taken (the rest, with aliasing, is the tail)
TAYLOR_TERMS = 80  # at most this many terms of the solution's series on a piece


def _taylor_piece(structure, a: float, b: float, n: int):
    """The propagator over [a, b] of X' = A(t)X for A(t) = C₀ + Σ_k φ_k(t) C_k
    (``structure`` = (φ, C₀, C): φ evaluates the φ_k at complex points), by the Taylor
    series of the fundamental matrix at the midpoint.

    With t = c + hτ/2: the Taylor coefficients of each φ_k in τ come from its values on
    |τ| = 1 by one FFT; then (m + 1)X_{m+1} = (h/2)(C₀X_m + Σ_k C_k Σ_j a_kj X_{m−j}),
    one product of n × (K+1)n by (K+1)n × n per term — (K + 1) matrix products a term
    where a Runge–Kutta stage costs one, but the series converges in 20–40 terms over a
    piece a Runge–Kutta method takes 10–30 steps of 12 stages for.  X(τ = ±1) are the
    sums with signs; the propagator is X(1)X(−1)^{−1}.

    Returns (P, estimate relative to max |P|, growth) — the estimate being the series'
    remainder (the last terms, where they decrease), the coefficients' tail times the
    matrices C_k, and rounding — or None when the series does not converge on the piece
    (it is then split).  Raises :class:`NotAnalytic` when the φ_k are not real-analytic
    there."""
    phi, C0, C = structure
    K = C.shape[0]
    c, half = (a + b) / 2, (b - a) / 2
    theta = 2 * np.pi * np.arange(TAYLOR_NODES) / TAYLOR_NODES
    with np.errstate(all="ignore"):
        vals = phi(c + half * np.exp(1j * theta)).reshape(K, TAYLOR_NODES)
    if not np.all(np.isfinite(vals)):
        raise NotAnalytic("A(t) is not finite near the real axis")
    coef = np.fft.fft(vals, axis=1) / TAYLOR_NODES  # a_j, j < TAYLOR_NODES (aliased)
    size = np.maximum(np.max(np.abs(vals), axis=1), 1e-300)
    if np.any(np.max(np.abs(coef.imag), axis=1) > 1e-9 * size):
        raise NotAnalytic("A(t) is not real on the real axis, or not analytic there")
    used = coef.real[:, :TAYLOR_USED]
    tail = np.max(np.abs(coef[:, TAYLOR_USED:]), axis=1)  # the dropped ones, aliases in
    # at a few real points the used coefficients must give the function back
    taus = np.array([-1.0, -0.5, 0.0, 0.5, 1.0])
    back = np.polynomial.polynomial.polyval(taus, used.T) if K else np.zeros((0, 5))
    with np.errstate(all="ignore"):
        real = phi(c + half * taus).reshape(K, len(taus)).real
    if np.any(np.abs(back - real) > 1e-10 * size[:, None]):
        raise NotAnalytic("the Taylor coefficients of A(t) do not reproduce it")
    stacked = np.concatenate([C0[None], C], axis=0).transpose(1, 0, 2).reshape(n, (K + 1) * n)
    terms = np.empty((TAYLOR_TERMS + 1, n, n))
    terms[0] = np.eye(n)
    right = np.empty((K + 1, n, n))
    plus, minus = np.eye(n), np.eye(n)
    small = 0
    for m in range(TAYLOR_TERMS):
        j = min(m + 1, TAYLOR_USED)
        right[0] = terms[m]
        if K:  # Σ_j a_kj X_{m−j}: the stored terms X_m … X_{m−j+1}, a view
            right[1:] = np.einsum("kj,jab->kab", used[:, :j], terms[m - j + 1:m + 1][::-1])
        nxt = (half / (m + 1)) * (stacked @ right.reshape((K + 1) * n, n))
        terms[m + 1] = nxt
        plus = plus + nxt
        minus = minus + (nxt if m % 2 else -nxt)
        scale = max(float(np.max(np.abs(plus))), float(np.max(np.abs(minus))), 1.0)
        last = float(np.max(np.abs(nxt))) / scale
        small = small + 1 if last < 1e-18 else 0
        if small >= 2 and m >= 4:
            break
    else:
        return None
    try:
        P = np.linalg.solve(minus.T, plus.T).T
    except np.linalg.LinAlgError:
        return None
    growth = max(scale, float(np.max(np.abs(P))), 1.0)
    cond = float(np.linalg.cond(minus))
    Cmax = np.max(np.abs(C), axis=(1, 2)) if K else np.zeros(0)
    coefficient = float(np.sum(tail * Cmax)) * n * 2 * half * growth
    remainder = float(np.sum(np.max(np.abs(terms[m - 1:m + 2]), axis=(1, 2)))) / scale
    rounding = ROUNDING * n * float(np.finfo(float).eps) * cond
    return P, remainder + coefficient + rounding, growth


def _taylor(structure, T: float, n: int, tol: float, pieces_hint: int | None,
            max_pieces: int = 1 << 12) -> tuple[np.ndarray, float]:
    """Pieces of [0, T] halved until the Taylor engine's estimate meets the limit and the
    growth is at most ``GROWTH``; the product and its propagated error."""
    tol = max(tol, TOL_FLOOR)
    count = pieces_hint or 4
    stack = [(k * T / count, (k + 1) * T / count) for k in range(count)][::-1]
    done: list[tuple[np.ndarray, np.ndarray]] = []
    splits = 0
    # the rounding of X(1)X(−1)^{−1} (n·eps times the condition of X(−1), at most about
    # GROWTH²) is carried in the estimate, not a reason to split: the limit is above it
    limit = _limit(tol, n, ROUNDING * GROWTH**2)
    while stack:
        a, b = stack.pop()
        got = _taylor_piece(structure, a, b, n)
        long = (b - a) > T / 2**20
        if got is None or ((not got[1] <= limit or got[2] > GROWTH) and long
                           and pieces_hint is None):
            splits += 1
            if splits > max_pieces or not long:
                raise ValueError("the Taylor series does not converge: A(t) is not smooth "
                                 "enough, or the tolerance is below rounding")
            mid = (a + b) / 2
            stack += [(mid, b), (a, mid)]
            continue
        P, est, growth = got
        done.append((P[None], np.array([est * growth])))
    X, err = _propagate(done, n)
    return X[0], float(err[0])


def _extrapolation(A: Callable, T: float, n: int, tol: float, pieces_hint: int | None
                   ) -> tuple[np.ndarray, float]:
    return _adaptive(A, T, n, tol, pieces_hint, _gragg, 2 * len(BULIRSCH),
                     LEBESGUE * ROUNDING)


def monodromy_batch(A_batch: Callable, T: float, n: int, count: int, *, pieces: int = 8,
                    tol: float = 1e-12) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Collocation monodromy matrices of ``count`` systems at once (a chart row).

    ``A_batch(ts)`` returns shape (count, len(ts), n, n).  Every system gets the same
    ``pieces`` uniform pieces, one batched Gauss–Legendre step and two half steps per
    piece.  Returns (X, error, ok): ``ok[k]`` says whether system k met the same
    acceptance rules as :func:`monodromy_matrix` (estimate below ``tol``, growth ≤ 8 on
    every piece); the others must be recomputed one by one.  The error estimate is the
    same first-order propagation through the partial products.
    """
    tol = max(tol, TOL_FLOOR)
    h = T / pieces
    ok = np.ones(count, dtype=bool)
    done = []
    for k in range(pieces):
        a, b = k * h, (k + 1) * h
        Xp, est, scale, _ = _solve_pieces(A_batch, a, b, n, count)
        ok &= (est <= _limit(tol, n)) & (scale <= GROWTH) & np.isfinite(est)
        done.append((Xp, est * scale))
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

    ``collocation`` (default) takes Gauss–Legendre steps (order 16) on pieces of
    [0, T], halving pieces until Richardson's estimate (one step against two half steps)
    is below 1 % of ``rtol`` and the growth on a piece is at most 8 (``nodes``: exactly
    that many uniform pieces, no splitting); the estimate is propagated through the
    product.  ``extrapolation`` does the same with Gragg–Bulirsch–Stoer steps (order 14);
    ``taylor`` sums the Taylor series of a structured A (``A.structure``, see
    :func:`_taylor_piece`) on pieces halved until its estimate meets the limit.  ``euler``
    and ``rk4`` compare ``steps`` with ``2·steps`` (the estimate is the
    difference scaled by the method's order); ``dop853`` compares 100·rtol with rtol;
    ``mp`` integrates at ``dps`` and ``dps + 10`` digits (``A_mp(ctx, t)`` an mpmath
    matrix).
    """
    if method == "collocation":
        return _collocation(A, T, n, rtol, nodes)
    if method == "extrapolation":
        return _extrapolation(A, T, n, rtol, nodes)
    if method == "taylor":
        structure = getattr(A, "structure", None)
        if structure is None:
            raise ValueError("method 'taylor' needs A(t) as C0 + sum of f_k(t) C_k "
                             "(a symbolic A with few distinct functions of t)")
        return _taylor(structure, T, n, rtol, nodes)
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
    raise ValueError(f"unknown method {shown(method)}")
