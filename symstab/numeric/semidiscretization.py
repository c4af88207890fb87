"""Semi-discretisation of linear periodic delay equations (Insperger and Stépán).

x'(t) = A(t)x(t) + B(t)x(t − τ(t)), A, B, τ T-periodic, τ > 0.  With Δt = T/k, on
[t_i, t_i + Δt) the coefficients are frozen at the midpoint and the delayed state is the
linear interpolation of the grid values at t_i + Δt/2 − τ_i; the ODE is then solved
exactly:

    x_{i+1} = P_i x_i + R_i ((1 − w_i) x_{j_i} + w_i x_{j_i + 1}),
    P_i = e^{A_i Δt},  R_i = ∫₀^Δt e^{A_i s} ds · B_i

(both blocks of one matrix exponential).  On the state (x_i, x_{i−1}, …, x_{i−m}) this is
a linear map; their product over a period approximates the monodromy operator, and its
eigenvalues the dominant Floquet multipliers.  A direct method for the delay equation —
independent of any Taylor expansion of the delay — at second order in Δt.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["semidiscrete_monodromy"]


def semidiscrete_monodromy(A: Callable, B: Callable, tau: Callable, T: float, n: int,
                           steps: int) -> np.ndarray:
    """The approximate monodromy matrix of x' = A(t)x + B(t)x(t − τ(t)) on the state of
    ``steps`` grid values per period plus the delay's history.

    >>> import numpy as np
    >>> rho = np.linalg.eigvals(semidiscrete_monodromy(lambda t: np.zeros((1, 1)),
    ...     lambda t: -np.ones((1, 1)), lambda t: 1.0, 1.0, 1, 200))
    >>> lam = np.log(max(rho, key=abs))             # y' = −y(t − 1): λ = W_0(−1)
    >>> bool(abs(lam - (-0.3181315 + 1.3372357j)) < 1e-4)
    True
    """
    from scipy.linalg import expm

    dt = T / steps
    mids = (np.arange(steps) + 0.5) * dt
    taus = np.array([float(tau(t)) for t in mids])
    if np.any(taus < dt):
        raise ValueError("the delay must exceed the step: raise steps")
    m = int(np.max(np.ceil(taus / dt))) + 1  # history length in steps
    size = n * (m + 1)
    Phi = np.eye(size)
    for i, t in enumerate(mids):
        Ai = np.asarray(A(t), dtype=float).reshape(n, n)
        Bi = np.asarray(B(t), dtype=float).reshape(n, n)
        E = expm(np.block([[Ai, Bi], [np.zeros((n, 2 * n))]]) * dt)
        P, R = E[:n, :n], E[:n, n:]
        # delayed point in steps back from x_i: t_i + dt/2 − τ = t_i − (τ/dt − 1/2)·dt
        back = taus[i] / dt - 0.5
        j = int(np.floor(back))        # between x_{i−j−1} and x_{i−j}
        w = back - j                   # weight of x_{i−j−1}
        new = P @ Phi[:n]
        new += (1 - w) * (R @ Phi[j * n:(j + 1) * n])
        new += w * (R @ Phi[(j + 1) * n:(j + 2) * n])
        Phi = np.vstack([new, Phi[: size - n]])
    return Phi
