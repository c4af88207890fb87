"""Pseudospectral (Chebyshev collocation) discretisation of a delay equation's
infinitesimal generator (Breda, Maset and Vermiglio): its eigenvalues approximate the
rightmost characteristic roots.  Floating point, uncertified — used for initial
approximations and as a comparison, never for a verdict on its own.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["chebyshev", "generator_matrix", "companion_system", "spectral_roots"]


def chebyshev(N: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev points x_k = cos(kπ/N) on [−1, 1] (descending) and the differentiation
    matrix (Trefethen, *Spectral Methods in MATLAB*, cheb.m)."""
    if N == 0:
        return np.array([1.0]), np.zeros((1, 1))
    x = np.cos(np.pi * np.arange(N + 1) / N)
    c = np.hstack([2, np.ones(N - 1), 2]) * (-1) ** np.arange(N + 1)
    X = np.tile(x, (N + 1, 1)).T
    dX = X - X.T
    D = np.outer(c, 1 / c) / (dX + np.eye(N + 1))
    D -= np.diag(D.sum(axis=1))
    return x, D


def _lagrange_row(nodes: np.ndarray, t: float) -> np.ndarray:
    """Weights w with p(t) = Σ w_k p(nodes_k) for the interpolating polynomial
    (barycentric form)."""
    n = len(nodes)
    w = np.array([1 / np.prod([nodes[k] - nodes[j] for j in range(n) if j != k])
                  for k in range(n)])
    d = t - nodes
    hit = np.isclose(d, 0, atol=1e-15)
    if hit.any():
        out = np.zeros(n)
        out[np.argmax(hit)] = 1.0
        return out
    terms = w / d
    return terms / terms.sum()


def generator_matrix(A0: np.ndarray, delayed: Sequence[tuple[np.ndarray, float]],
                     N: int, derivative: Sequence[tuple[np.ndarray, float]] = ()) -> np.ndarray:
    """The d(N+1) × d(N+1) collocation matrix of x'(t) = A0 x(t) + Σ A_j x(t − τ_j)
    (+ Σ B_j x'(t − τ_j), ``derivative``, for a neutral equation: the interpolant's
    derivative at −τ_j, exact for the degree-N collocation polynomial)."""
    A0 = np.atleast_2d(np.asarray(A0, dtype=float))
    d = A0.shape[0]
    tmax = max(float(t) for _, t in [*delayed, *derivative])
    x, D = chebyshev(N)
    theta = tmax * (x - 1) / 2  # 0 = θ_0 > … > θ_N = −τ_max
    Dt = D * 2 / tmax
    M = np.zeros((d * (N + 1), d * (N + 1)))
    M[:d, :d] += A0
    rows = [(_lagrange_row(theta, -float(tau)), A) for A, tau in delayed]
    rows += [(_lagrange_row(theta, -float(tau)) @ Dt, B) for B, tau in derivative]
    for row, A in rows:
        for k in range(N + 1):
            M[:d, k * d:(k + 1) * d] += row[k] * np.asarray(A, dtype=float)
    M[d:, :] = np.kron(Dt[1:, :], np.eye(d))
    return M


def companion_system(terms: Sequence[tuple[float, Sequence[float]]]):
    """(A0, [(A_j, τ_j)], [(B_j, τ_j)]) of the first-order system
    X' = A0 X + Σ A_j X(t − τ_j) + Σ B_j X'(t − τ_j) for f = Σ_j P_j(λ)e^{−λτ_j}
    (τ_0 = 0, deg P_0 = n ≥ deg P_j; coefficients highest degree first): B_j is nonzero
    only for a delayed term of degree n (a neutral equation)."""
    (_, p0), rest = terms[0], terms[1:]
    p0 = np.asarray(p0, dtype=float)
    n = len(p0) - 1
    A0 = np.eye(n, k=1)
    A0[-1, :] = -p0[::-1][:n] / p0[0]
    delayed, derivative = [], []
    for tau, p in rest:
        A = np.zeros((n, n))
        c = np.asarray(p, dtype=float)[::-1]  # lowest first
        A[-1, :min(len(c), n)] = -c[:n] / p0[0]
        delayed.append((A, float(tau)))
        if len(c) > n and c[n] != 0:
            B = np.zeros((n, n))
            B[-1, -1] = -c[n] / p0[0]
            derivative.append((B, float(tau)))
    return A0, delayed, derivative


def spectral_roots(terms, N: int = 40) -> np.ndarray:
    """Eigenvalues of the collocation matrix (approximate characteristic roots), sorted
    by decreasing real part.  The rightmost ones converge spectrally in N.  Coefficients
    beyond double precision give no approximation (an empty array): the certified counts
    decide such equations, or refuse them for their magnitude."""
    with np.errstate(all="ignore"):
        A0, delayed, derivative = companion_system(terms)
        M = A0 if not delayed else generator_matrix(A0, delayed, N, derivative)
    if not np.all(np.isfinite(M)):
        return np.array([], dtype=complex)
    if not delayed:
        return np.sort_complex(np.linalg.eigvals(M))[::-1]
    ev = np.linalg.eigvals(M)
    return ev[np.argsort(-ev.real)]
