"""Large periodic systems (issue 24): the shared-function compile of A(t), the
Gragg–Bulirsch–Stoer and Taylor engines against collocation and exact families, the exact
count of the multipliers above the argument principle's degree, and the limits."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symstab import Verdict
from symstab.errors import InputError, PrecisionError
from symstab.input.limits import MAX_ESCALATION_DIMENSION, MAX_PERIODIC_DIMENSION
from symstab.numeric.argument import disc_count
from symstab.numeric.monodromy import EXTRAPOLATION_FROM, LEBESGUE, monodromy_matrix
from symstab.periodic.multipliers import (
    WINDING_UP_TO,
    floquet,
    monodromy,
    periodic_system,
    winding_count,
)

t = sp.Symbol("t")


def random_matrix(n: int, seed: int, shift: float = 0.0) -> sp.Matrix:
    """A0 − shift·E + A1 cos t + A2 sin 2t with rational entries of size 1/√n."""
    rng = np.random.default_rng(seed)
    A0, A1, A2 = (np.round(rng.normal(size=(n, n)) / np.sqrt(n), 3) for _ in range(3))
    q = sp.Rational
    return sp.Matrix(n, n, lambda i, j: q(str(A0[i, j])) - (q(str(shift)) if i == j else 0)
                     + q(str(A1[i, j])) * sp.cos(t) + q(str(A2[i, j])) * sp.sin(2 * t))


def lambdified(M: sp.Matrix, ts: np.ndarray) -> np.ndarray:
    f = sp.lambdify(t, list(M), "numpy")
    n = M.rows
    return np.array([np.array(f(x), dtype=float).reshape(n, n) for x in ts])


def test_shared_functions_compile_agrees_with_lambdify():
    M = sp.Matrix([[sp.Rational(3, 5) + sp.cos(t) / 2 - 2 * sp.sin(2 * t), sp.sqrt(2) * sp.cos(t)],
                   [sp.exp(sp.sin(t)) + 1, (1 + sp.cos(t)) / 2 * sp.cos(t) * sp.sin(t)]])
    S = periodic_system(M, t, 2 * sp.pi)
    ts = np.linspace(-1, 7, 41)
    expect = lambdified(M, ts)
    assert S.A._parts is not None  # the shared form was taken
    assert np.allclose(S.A.batch(ts), expect, rtol=1e-15, atol=1e-15)
    assert np.allclose(S.A(1.3), lambdified(M, np.array([1.3]))[0], rtol=1e-15, atol=1e-15)
    assert S.A.batch(np.zeros((3, 2))).shape == (3, 2, 2, 2)


def test_many_distinct_functions_are_compiled_entry_by_entry():
    n = 9  # 81 entries, each its own frequency: more than MAX_SHARED functions
    M = sp.Matrix(n, n, lambda i, j: sp.cos((i * n + j + 1) * t) / (i + j + 1))
    S = periodic_system(M, t, 2 * sp.pi)
    assert S.A._parts is None
    ts = np.linspace(0, 1, 5)
    assert np.allclose(S.A.batch(ts), lambdified(M, ts), rtol=1e-15, atol=1e-15)


def test_a_large_matrix_is_read_quickly_and_described_by_its_size():
    S = periodic_system(random_matrix(64, 0), t, 2 * sp.pi)
    assert S.description == "a 64×64 A(t)"
    assert S.A._parts is not None and S.A._parts[2].shape == (2, 64 * 64)


def test_extrapolation_on_the_rotating_frame_family():
    # x = R(t)z, z' = Bz: X(2π) = e^{2πB} exactly (R(2π) = E)
    pytest.importorskip("scipy")
    from scipy.linalg import expm

    B = np.array([[-0.1, 1.0], [-2.0, -0.3]])

    def R(s):
        return np.array([[np.cos(s), -np.sin(s)], [np.sin(s), np.cos(s)]])

    def A(s):
        dR = np.array([[-np.sin(s), -np.cos(s)], [np.cos(s), -np.sin(s)]])
        return dR @ R(s).T + R(s) @ B @ R(s).T

    X, est = monodromy_matrix(A, 2 * np.pi, 2, method="extrapolation")
    err = np.max(np.abs(X - expm(2 * np.pi * B)))
    assert err < 1e-13 and err <= est < 1e-10


MATHIEU_Q20 = sp.Matrix([[0, 1], [-(2 - 40 * sp.cos(2 * t)), 0]])  # growth ~1e3


@pytest.fixture(scope="module")
def mathieu_q20_reference():
    return monodromy(MATHIEU_Q20, t, sp.pi, dps=30)


@pytest.mark.parametrize("method", ["extrapolation", "taylor"])
def test_error_estimate_is_honest_at_large_growth(method, mathieu_q20_reference):
    ref = mathieu_q20_reference
    M = monodromy(MATHIEU_Q20, t, sp.pi, method=method)
    err = np.max(np.abs(M.matrix - ref.matrix))
    scale = np.max(np.abs(ref.matrix))
    assert M.method == method
    assert err / scale < 2e-14 and err <= M.error and M.error / scale < 1e-10


@pytest.mark.parametrize("n,seed", [(3, 1), (16, 2), (24, 3), (40, 4)])
def test_extrapolation_agrees_with_collocation(n, seed):
    S = periodic_system(random_matrix(n, seed), t, 2 * sp.pi)
    C = monodromy(S, method="collocation")
    E = monodromy(S, method="extrapolation")
    scale = np.max(np.abs(C.matrix))
    diff = np.max(np.abs(C.matrix - E.matrix))
    assert diff / scale < 1e-12
    assert diff <= C.error + E.error  # both estimates hold the other's value
    assert monodromy(S).method == ("taylor" if n >= EXTRAPOLATION_FROM else "collocation")
    T = monodromy(S, method="taylor")
    assert np.max(np.abs(C.matrix - T.matrix)) <= C.error + T.error
    assert np.max(np.abs(C.matrix - T.matrix)) / scale < 1e-12


def test_extrapolation_weights_amplify_rounding_little():
    assert 7 < LEBESGUE < 8  # Bulirsch's sequence (the harmonic one: 119)


@pytest.mark.parametrize("shift", [0.0, 1.0, 3.0])
def test_floquet_of_a_64_dimensional_system(shift):
    F = floquet(random_matrix(64, 5, shift), t, 2 * sp.pi)
    rho = np.linalg.eigvals(F.monodromy.matrix)
    assert F.monodromy.method == "taylor"
    assert F.certificate is None  # counted exactly: the degree is above WINDING_UP_TO
    assert F.winding == int(np.sum(np.abs(rho) < 1))
    expected = (Verdict.ASYMPTOTICALLY_STABLE if np.all(np.abs(rho) < 1)
                else Verdict.UNSTABLE)
    assert F.verdict is expected
    assert "exact count through the bilinear map" in str(F)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(-20, 20), min_size=WINDING_UP_TO + 2, max_size=40),
       st.integers(1, 9))
def test_exact_count_agrees_with_the_roots(coeffs, lead):
    from fractions import Fraction

    c = [Fraction(lead)] + [Fraction(x, 7) for x in coeffs]
    roots = np.roots([float(x) for x in c])
    if np.min(np.abs(np.abs(roots) - 1)) < 1e-6:
        return  # numpy cannot tell; the exact count is checked where it can
    count, cert = winding_count(c)
    assert cert is None and count == int(np.sum(np.abs(roots) < 1))


@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(-20, 20), min_size=2, max_size=WINDING_UP_TO), st.integers(1, 9))
def test_argument_principle_up_to_its_degree(coeffs, lead):
    from fractions import Fraction

    c = [Fraction(lead)] + [Fraction(x, 7) for x in coeffs]
    count, cert = winding_count(c)
    try:
        direct = disc_count(c)[0]
    except PrecisionError:
        assert count is None
        return
    assert count == direct and cert is not None


def test_dimension_limit():
    assert MAX_PERIODIC_DIMENSION == 128
    with pytest.raises(InputError, match="limit 128"):
        periodic_system(lambda s: np.eye(129), T=1.0)


def test_no_silent_mpmath_escalation_above_its_dimension():
    # a rotation block (multipliers e^{±iT}, on the circle) beside a damped block: the
    # verdict is undecided; above MAX_ESCALATION_DIMENSION it is a PrecisionError at once
    n = MAX_ESCALATION_DIMENSION + 1
    M = sp.zeros(n, n)
    M[0, 1], M[1, 0] = 1, -1
    for k in range(2, n):
        M[k, k] = -1 + sp.cos(3 * t) / 4
    with pytest.raises(PrecisionError, match="not raised by itself"):
        floquet(M, t, 2 * sp.pi / 3)


def test_taylor_of_a_constant_matrix_is_its_exponential():
    pytest.importorskip("scipy")
    from scipy.linalg import expm

    B = sp.Matrix([[-1, 2, 0], [0, -sp.Rational(1, 2), 1], [1, 0, -2]])
    M = monodromy(B, t, 3, method="taylor")
    exact = expm(3 * np.array(B.tolist(), dtype=float))
    err = np.max(np.abs(M.matrix - exact))
    assert err < 1e-13 and err <= M.error


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 6), st.integers(0, 10**6),
       st.sampled_from(["cos(t)", "sin(2*t)", "cos(t)**2", "exp(sin(t))", "cos(3*t)/(2 + cos(t))"]))
def test_taylor_against_collocation(n, seed, g):
    rng = np.random.default_rng(seed)
    A0, A1 = (rng.integers(-4, 5, (n, n)) / 4 for _ in range(2))
    A = sp.Matrix(A0) - sp.eye(n) / 2 + sp.Matrix(A1) * sp.sympify(g, locals={"t": t})
    S = periodic_system(A, t, 2 * sp.pi)
    C = monodromy(S, method="collocation")
    T = monodromy(S, method="taylor")
    scale = max(1.0, np.max(np.abs(C.matrix)))
    assert np.max(np.abs(C.matrix - T.matrix)) <= C.error + T.error + 1e-14 * scale


def test_functions_that_are_not_analytic_fall_back_to_extrapolation():
    n = 16
    A = -sp.eye(n) + sp.Matrix(n, n, lambda i, j: sp.Rational(i - j, 4 * n)) * sp.Abs(sp.sin(t))
    S = periodic_system(A, t, sp.pi)
    auto = monodromy(S)
    assert auto.method == "extrapolation"
    C = monodromy(S, method="collocation")
    assert np.max(np.abs(auto.matrix - C.matrix)) <= 1e-9
    with pytest.raises(InputError, match="smooth"):
        monodromy(S, method="taylor")
    with pytest.raises(InputError, match="symbolic"):
        monodromy(lambda s: -np.eye(2), T=1.0, method="taylor")


def test_a_complex_matrix_is_refused_not_cast():
    """The shared-function compile must not drop an imaginary part (I·cos t)."""
    A = -sp.eye(20) + sp.ones(20, 20) * sp.I * sp.cos(t) / 40
    with pytest.raises(InputError, match="complex"):
        floquet(A, t, 2 * sp.pi)
