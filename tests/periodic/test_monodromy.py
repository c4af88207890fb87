"""Monodromy engine (issue 5, first step): convergence orders and an exact family."""

import numpy as np
import pytest

from symstab.numeric.monodromy import monodromy_matrix

ROT = np.array([[0.0, 1.0], [-1.0, 0.0]])


def _order(method, steps=(100, 200, 400)):
    errs = []
    for s in steps:
        X, _ = monodromy_matrix(lambda t: ROT, 2 * np.pi, 2, method=method, steps=s)
        errs.append(np.max(np.abs(X - np.eye(2))))
    return [np.log2(errs[i] / errs[i + 1]) for i in range(len(errs) - 1)]


def test_euler_converges_with_order_one():
    assert all(abs(p - 1) < 0.1 for p in _order("euler"))


def test_rk4_converges_with_order_four():
    assert all(abs(p - 4) < 0.1 for p in _order("rk4"))


def test_error_estimates_bound_the_error():
    for method, steps in (("euler", 2000), ("rk4", 50)):
        X, est = monodromy_matrix(lambda t: ROT, 2 * np.pi, 2, method=method, steps=steps)
        err = np.max(np.abs(X - np.eye(2)))
        assert est == pytest.approx(err, rel=0.2)


def test_periodic_change_of_variables_family():
    # x = R(t) z with R(t) rotation by t: z' = B z => X(T) = R(T) e^{BT} R(0)^{-1};
    # over T = 2π, R(T) = E, so the multipliers are eig(e^{BT})
    B = np.array([[-0.1, 1.0], [-2.0, -0.3]])

    def R(t):
        return np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])

    def dR(t):
        return np.array([[-np.sin(t), -np.cos(t)], [np.cos(t), -np.sin(t)]])

    def A(t):  # x' = (R' R^{-1} + R B R^{-1}) x
        return dR(t) @ R(t).T + R(t) @ B @ R(t).T

    pytest.importorskip("scipy")
    from scipy.linalg import expm

    X, est = monodromy_matrix(A, 2 * np.pi, 2, method="rk4", steps=2000)
    assert np.max(np.abs(X - expm(2 * np.pi * B))) < 1e-10 and est < 1e-10
    X, est = monodromy_matrix(A, 2 * np.pi, 2, method="dop853", rtol=1e-11)
    assert np.max(np.abs(X - expm(2 * np.pi * B))) < 1e-8


def test_mpmath_verification_method():
    def A_mp(ctx, t):
        return ctx.matrix([[0, 1], [-1, 0]])

    X, est = monodromy_matrix(None, 2 * np.pi, 2, method="mp", dps=20, A_mp=A_mp)
    assert np.max(np.abs(X - np.eye(2))) < 1e-12 and est < 1e-12


def test_batch_accepts_most_mathieu_points_and_matches_single_runs():
    from symstab.numeric.monodromy import monodromy_batch

    qs = np.linspace(0.0, 6.0, 25)
    a = 2.5

    def A_batch(ts):
        out = np.zeros((len(qs), len(ts), 2, 2))
        out[:, :, 0, 1] = 1.0
        out[:, :, 1, 0] = -(a - 2 * qs[:, None] * np.cos(2 * ts[None, :]))
        return out

    X, err, ok = monodromy_batch(A_batch, np.pi, 2, len(qs))
    assert ok.sum() >= 20
    for k in np.flatnonzero(ok):
        q = qs[k]
        Y, e = monodromy_matrix(lambda t, q=q: np.array([[0, 1], [-(a - 2 * q * np.cos(2 * t)),
                                                                   0]]), np.pi, 2)
        assert np.max(np.abs(X[k] - Y)) <= err[k] + e
