"""Floquet multipliers and verdicts (P10) against exact oracles."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from mathieu_oracle import hill, stable

from symstab import Verdict
from symstab.errors import InputError, MatrixShapeError, PrecisionError, VariableError
from symstab.periodic.multipliers import floquet, monodromy, periodic_system

t = sp.Symbol("t")


def mathieu(a, q, mu=0.0):
    """y'' + 2μy' + (a − 2q cos 2t)y = 0 as a vectorised callable."""
    def A(s):
        return np.array([[0.0, 1.0], [-(a - 2 * q * np.cos(2 * s)), -2 * mu]])
    return A


MATHIEU = "s^2 + 2 mu s + a - 2 q cos(2t)"


@pytest.mark.parametrize("q", [0.5, 2.0, 5.0, 12.0])
def test_mathieu_verdict_matches_hill_characteristic_values(q):
    checked = 0
    for a in np.linspace(-8, 40, 61):
        inside, dist = stable(a, q)
        if dist < 1e-2:
            continue
        F = floquet(MATHIEU, "t", "pi", at={"a": a, "q": q, "mu": 0})
        expected = Verdict.MARGINALLY_STABLE if inside else Verdict.UNSTABLE
        assert F.verdict is expected, (a, q, F)
        B = F.monodromy.matrix  # Liouville: det B = 1 (up to cancellation in the entries)
        assert abs(np.linalg.det(B) - 1) < 1e-12 * max(1.0, np.max(np.abs(B))) ** 2
        checked += 1
    assert checked > 50


def test_characteristic_values_are_where_tr_b_is_two():
    # at a = a_r(q) or b_r(q) there is a π- or 2π-periodic solution: tr B = ±2
    q = 21.0
    for r in range(7):
        for kind in ("a", "b"):
            if kind == "b" and r == 0:
                continue
            M = monodromy(mathieu(hill(kind, r, q), q), T=np.pi)
            assert abs(abs(np.trace(M.matrix)) - 2) < 1e-6, (kind, r)


def test_boundary_is_not_decided():
    q = 2.0
    with pytest.raises(PrecisionError, match="within its error estimate"):
        floquet(mathieu(hill("a", 1, q), q), T=np.pi)


@pytest.mark.parametrize("a,q,mu", [(2.0, 0.6, 0.1), (5.0, 3.0, 0.05), (0.3, 0.2, 0.4),
                                    (-1.0, 1.0, 0.2), (9.2, 4.0, 0.3)])
def test_damped_mathieu_is_a_scaled_undamped_one(a, q, mu):
    # y = e^{−μt} z: z'' + (a − μ² − 2q cos 2t) z = 0, so ρ = e^{−μπ} ρ_undamped
    damped = floquet(mathieu(a, q, mu), T=np.pi)
    undamped = floquet(MATHIEU, "t", "pi", at={"a": a - mu**2, "q": q, "mu": 0}) if stable(
        a - mu**2, q)[1] > 1e-3 else None
    M0 = monodromy(mathieu(a - mu**2, q), T=np.pi).matrix
    expected = np.sort_complex(np.exp(-mu * np.pi) * np.linalg.eigvals(M0))
    got = np.sort_complex(np.array(damped.multipliers))
    assert np.allclose(got, expected, atol=1e-10)
    expect_stable = np.exp(-mu * np.pi) * max(abs(np.linalg.eigvals(M0))) < 1
    assert (damped.verdict is Verdict.ASYMPTOTICALLY_STABLE) == expect_stable
    assert damped.winding == sum(abs(expected) < 1)
    if undamped is not None:
        assert undamped.verdict is not Verdict.ASYMPTOTICALLY_STABLE


@pytest.mark.parametrize("B", [[[-0.1, 1.0], [-2.0, -0.3]], [[0.05, 1.0], [-1.0, 0.0]],
                               [[-1, 2, 0], [0, -1, 1], [1, 0, -3]]])
def test_periodic_change_of_variables_family(B):
    # x = R(t) z with R a rotation by t in the first plane: multipliers = eig(e^{2πB})
    from scipy.linalg import expm

    B = sp.Matrix(B)
    n = B.rows
    R = sp.eye(n)
    R[0, 0], R[0, 1], R[1, 0], R[1, 1] = sp.cos(t), -sp.sin(t), sp.sin(t), sp.cos(t)
    A = sp.simplify(R.diff(t) * R.T + R * B * R.T)
    F = floquet(A, t, 2 * sp.pi)
    expected = np.linalg.eigvals(expm(2 * np.pi * np.array(B.tolist(), dtype=float)))
    assert np.allclose(np.sort_complex(np.array(F.multipliers)), np.sort_complex(expected),
                       atol=1e-9)
    stable_ = max(abs(expected)) < 1
    assert (F.verdict is Verdict.ASYMPTOTICALLY_STABLE) == stable_
    assert F.winding == sum(abs(expected) < 1) == F.inside


def test_trace_integral_exact():
    S = periodic_system(sp.Matrix([[sp.cos(t), 1], [0, -1 + sp.sin(2 * t)]]), t, 2 * sp.pi)
    assert S.trace_integral == -2 * sp.pi
    M = monodromy(S)
    assert abs(np.linalg.det(M.matrix) - np.exp(-2 * np.pi)) < 1e-14


def test_input_forms_agree():
    a, q, mu = 3.1, 1.3, 0.1
    s1 = floquet(MATHIEU, "t", "pi", at={"a": a, "q": q, "mu": mu})
    s2 = floquet(sp.Matrix([[0, 1], [-(a - 2 * q * sp.cos(2 * t)), -2 * mu]]), t, sp.pi)
    s3 = floquet(mathieu(a, q, mu), T=np.pi)
    s4 = floquet([[0, 1], [f"-({a} - 2*{q}*cos(2t))", -2 * mu]], "t", "pi")
    for other in (s2, s3, s4):
        assert np.allclose(s1.multipliers, other.multipliers, atol=1e-11)
    assert s1.verdict is s2.verdict is s3.verdict is s4.verdict


@pytest.mark.parametrize("method,kw,tol", [("rk4", {"steps": 400}, 1e-8),
                                           ("euler", {"steps": 20000}, 5e-3),
                                           ("dop853", {}, 1e-9), ("mp", {"dps": 25}, 1e-12)])
def test_methods_agree_with_collocation(method, kw, tol):
    A = sp.Matrix([[0, 1], [-(2 - 0.8 * sp.cos(2 * t)), -0.2]])
    ref = monodromy(A, t, sp.pi).matrix
    M = monodromy(A, t, sp.pi, method=method, **kw)
    assert np.max(np.abs(M.matrix - ref)) < tol
    assert M.error < 10 * tol


def test_collocation_error_estimate_is_honest():
    A = sp.Matrix([[0, 1], [-(2 - 40 * sp.cos(2 * t)), 0]])  # q = 20: growth ~1e3
    ref = monodromy(A, t, sp.pi, dps=30)
    M = monodromy(A, t, sp.pi)
    err = np.max(np.abs(M.matrix - ref.matrix))
    scale = np.max(np.abs(ref.matrix))
    assert err / scale < 2e-14          # the matrix: near rounding (5e-15 to 1.1e-14
    #                                     as the nodes round; growth 1e3 × eps is 2e-13)
    assert err <= M.error               # the estimate: never below the error,
    assert M.error / scale < 1e-10      # first-order propagation through the partial
    #                                     products, conservative on oscillating growth


def test_bad_inputs():
    with pytest.raises(InputError, match="period"):
        floquet(MATHIEU, "t", None, at={"a": 1, "q": 1, "mu": 0})
    with pytest.raises(InputError, match="positive"):
        floquet("s^2 + 1", "t", -1)
    with pytest.raises(VariableError, match="free parameters"):
        floquet(sp.Matrix([[0, 1], [-sp.Symbol("k"), 0]]), t, sp.pi)
    with pytest.raises(MatrixShapeError):
        floquet([[0, 1, 2], [1, 0]], t, sp.pi)
    with pytest.raises(InputError, match="method"):
        monodromy("s^2 + 1", "t", "pi", method="magic")
    with pytest.raises(InputError, match="vanishes"):
        floquet("cos(t) s^2 + 1", "t", "2pi")
    with pytest.raises(InputError, match="polynomial"):
        floquet("s^(1/2) + 1", "t", "pi", var="s")
    with pytest.raises(InputError, match="square"):
        floquet(lambda s: np.ones(3), T=1.0)
    with pytest.raises(InputError, match="mp"):
        monodromy(mathieu(1, 1), T=np.pi, dps=30)
    with pytest.raises(InputError, match="steps"):
        monodromy("s^2 + 1", "t", "pi", method="rk4", steps=-3)
    with pytest.raises(InputError, match="rtol"):
        monodromy("s^2 + 1", "t", "pi", rtol=0)
    with pytest.raises(InputError, match="not periodic"):
        floquet("s^2 + 2 - 0.4 cos(2t)", "t", 1)
    with pytest.raises(InputError, match="not periodic"):
        floquet(mathieu(2, 0.2), T=2.0)


def test_paper_fig4_seventh_order_system():
    from symstab.paper import fig4_system
    from symstab.periodic.margin import stability_margin

    A, t, B = fig4_system()
    F = floquet(A, t, 2 * sp.pi)
    exact = np.array([complex(sp.exp(2 * sp.pi * lam)) for lam, k in B.eigenvals().items()
                      for _ in range(k)])
    assert np.allclose(np.sort_complex(np.array(F.multipliers)), np.sort_complex(exact),
                       atol=1e-11)
    assert F.verdict is Verdict.ASYMPTOTICALLY_STABLE and F.winding == 7
    m = stability_margin(F)
    assert m.radius == pytest.approx(float(sp.exp(-sp.pi / 10)), abs=1e-11)


@pytest.mark.slow
@pytest.mark.parametrize("eps,expected", [(sp.Rational(1, 10**15), Verdict.UNSTABLE),
                                          (-sp.Rational(1, 10**15), Verdict.ASYMPTOTICALLY_STABLE)])
def test_borderline_is_decided_at_higher_precision(eps, expected):
    # multipliers e^{2π(ε ± i)}: |ρ| − 1 = 2πε ≈ 6e-15, below the float estimate
    B = sp.Matrix([[eps, 2], [-sp.Rational(1, 2), eps]])
    R = sp.Matrix([[sp.cos(t), -sp.sin(t)], [sp.sin(t), sp.cos(t)]])
    A = (R.diff(t) * R.T + R * B * R.T).applyfunc(sp.simplify)
    with pytest.raises(PrecisionError):
        floquet(A, t, 2 * sp.pi, escalate=False)
    F = floquet(A, t, 2 * sp.pi)
    assert F.verdict is expected
    assert F.monodromy.dps == 30 and "raised to 30 digits" in F.reason
    # (a float near 1 holds |ρ| − 1 to 2e-16 only; the bracket below is exact)
    assert F.spectral_radius - 1 == pytest.approx(float(2 * sp.pi * eps), rel=0, abs=3e-16)
    assert F.winding == (0 if expected is Verdict.UNSTABLE else 2)  # on the 30-digit B
    from symstab.periodic.margin import stability_margin

    m = stability_margin(F, tol=1e-22)  # the dichotomy on the 30-digit matrix
    assert m.verdict is expected
    lo, hi = (float(x - 1) for x in m.bracket)
    assert lo == pytest.approx(float(2 * sp.pi * eps), rel=1e-5, abs=0)
    assert hi == pytest.approx(float(2 * sp.pi * eps), rel=1e-5, abs=0)


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 4).flatmap(lambda n: st.lists(st.integers(-4, 4), min_size=n * n,
                                                     max_size=n * n)))
def test_constant_systems_agree_with_the_exact_verdict(entries):
    # a constant A is periodic with any period; its multipliers are e^{λT}
    from symstab import stability

    n = int(round(len(entries) ** 0.5))
    A = sp.Matrix(n, n, entries)
    exact = stability(A)
    lam = np.linalg.eigvals(np.array(entries, dtype=float).reshape(n, n))
    try:
        F = floquet(A, t, 1, escalate=False)
    except PrecisionError:
        assert exact is not Verdict.ASYMPTOTICALLY_STABLE or np.min(np.abs(lam.real)) < 1e-6
        return
    if exact is Verdict.MARGINALLY_STABLE:
        assert F.verdict is Verdict.MARGINALLY_STABLE
    else:
        assert F.verdict is exact
    if F.winding is not None and np.min(np.abs(lam.real)) > 1e-6:
        assert F.winding == int(np.sum(lam.real < 0))


@pytest.mark.parametrize("seed", range(12))
def test_random_periodic_systems_collocation_against_dop853(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 5))
    C = rng.integers(-3, 4, (n, n)) / 2
    D = rng.integers(-3, 4, (n, n)) / 2
    A = sp.Matrix(C) + sp.Matrix(D) * sp.cos(t)
    ref = monodromy(A, t, 2 * sp.pi, method="dop853", rtol=1e-12)
    try:
        F = floquet(A, t, 2 * sp.pi, escalate=False)
    except PrecisionError:
        return
    rho = np.linalg.eigvals(ref.matrix)
    scale = np.max(np.abs(rho))  # small multipliers are only known to eps·‖B‖
    assert np.allclose(np.sort(np.abs(rho)), np.sort(np.abs(np.array(F.multipliers))),
                       rtol=1e-7, atol=1e-9 * scale)
    if np.all(np.abs(np.abs(rho) - 1) > 1e-6 * scale):
        assert F.winding == int(np.sum(np.abs(rho) < 1))


def test_singular_coefficients_are_refused():
    with pytest.raises(InputError, match="finite"):
        floquet(sp.Matrix([[0, 1], [-1 / (sp.cos(t) - 1 + sp.Rational(1, 10**30)), 0]]), t,
                2 * sp.pi)
    with pytest.raises(InputError, match="finite"):
        monodromy(lambda s: np.array([[np.nan, 0.0], [0.0, 1.0]]), T=1.0)
