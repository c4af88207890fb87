"""The systems users bring: state space and transfer functions from python-control,
scipy.signal, sympy.physics.control and tuples; discrete time (Schur stability).

Oracles: every reader gives the same exact characteristic polynomial and verdict;
discrete counts against python-flint's certified complex root isolation; parametric
discrete regions against the exact counts at sample points.
"""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import flint_counts

import symstab
from symstab import StateSpace
from symstab.errors import InputError

A = [[0, 1], [-2, -3]]
B, C, D = [[0], [1]], [[1, 0]], [[0]]
s, z = sp.symbols("s z")


def continuous_models():
    import sympy.physics.control as spc

    out = [StateSpace(A, B, C, D), (A, B, C, D), spc.StateSpace(sp.Matrix(A), sp.Matrix(B),
                                                                sp.Matrix(C), sp.Matrix(D)),
           spc.TransferFunction(s + 5, s**2 + 3 * s + 2, s)]
    control = pytest.importorskip("control")
    signal = pytest.importorskip("scipy.signal")
    out += [control.ss(A, B, C, D), control.tf([1, 5], [1, 3, 2]), signal.lti([1, 5], [1, 3, 2]),
            signal.StateSpace(A, B, C, D), signal.lti([-5], [-1, -2], 1)]
    return out


def test_every_reader_gives_the_same_characteristic_polynomial_and_verdict():
    for model in continuous_models():
        p = symstab.routh(model).polynomial
        assert sp.Poly(p.as_expr(), p.var).monic().all_coeffs() == [1, 3, 2], model
        assert symstab.stability(model) is symstab.Verdict.ASYMPTOTICALLY_STABLE
        assert tuple(symstab.inertia(model)) == (2, 0, 0)


def test_discrete_readers_agree():
    control = pytest.importorskip("control")
    signal = pytest.importorskip("scipy.signal")
    Ad = [[0, 1], [-0.5, 1]]  # eigenvalues (1 ± i)/2, |λ| = 1/√2
    models = [StateSpace(Ad, B, C, D, dt=0.1), (Ad, B, C, D, 0.1), control.ss(Ad, B, C, D, 0.1),
              signal.dlti([1], [1, -1, 0.5], dt=0.1), control.tf([1], [1, -1, 0.5], 0.1),
              signal.StateSpace(Ad, B, C, D, dt=0.1)]
    for model in models:
        assert symstab.stability(model) is symstab.Verdict.ASYMPTOTICALLY_STABLE, model
        assert tuple(symstab.inertia(model)) == (2, 0, 0)
        with pytest.raises(InputError, match="continuous-time criterion"):
            symstab.routh(model)
    # the same matrices read as continuous: the eigenvalues have Re = 1/2 > 0
    assert symstab.stability(StateSpace(Ad, B, C, D)) is symstab.Verdict.UNSTABLE


def test_floats_are_read_exactly_and_dt_is_exact():
    S = StateSpace([[0.5]], [[1]], [[1]], [[0]], dt=0.1)
    assert S.A[0] == sp.Rational(1, 2) and S.floats_converted
    assert S.dt == sp.Rational(0.1) and S.dt != sp.Rational(1, 10)  # the binary 0.1
    assert StateSpace([[0]], [[1]], [[1]], [[0]], dt=0).dt is None


@pytest.mark.parametrize("make, match", [
    (lambda: StateSpace([[0, 1]], [[1]], [[1]], [[0]]), "square"),
    (lambda: StateSpace([[0]], [[1], [2]], [[1]], [[0]]), "B must have"),
    (lambda: StateSpace([[0]], [[1]], [[1, 2]], [[0]]), "C must have"),
    (lambda: StateSpace([[0]], [[1]], [[1]], [[0, 1]]), "D must be"),
    (lambda: StateSpace([[0]], [[1]], [[1]], [[0]], dt=-1), "positive"),
    (lambda: StateSpace([[0]], [[1]], [[1]], [[0]], dt="0.1"), "sample time"),
    (lambda: StateSpace("0 1; 2 3", [[1]], [[1]], [[0]]), "not a string"),
    (lambda: symstab.stability(StateSpace([[0]], [[1]], [[1]], [[0]], dt=1),
                               sense="continuous"), "discrete-time system"),
    (lambda: symstab.inertia("z - 1", sense="sideways"), "sense is"),
])
def test_bad_input(make, match):
    with pytest.raises(InputError, match=match):
        make()


def test_unspecified_sample_time_is_refused():
    control = pytest.importorskip("control")
    with pytest.raises(InputError, match="unspecified sample time"):
        symstab.stability(control.tf([1], [1, 0.5], True))


def test_discrete_matrix_verdicts():
    rot = StateSpace([[0, -1], [1, 0]], [[0], [1]], [[1, 0]], [[0]], dt=1)
    assert symstab.stability(rot) is symstab.Verdict.MARGINALLY_STABLE  # ±i, semisimple
    jordan = StateSpace([[1, 1], [0, 1]], [[0], [1]], [[1, 0]], [[0]], dt=1)
    assert symstab.stability(jordan) is symstab.Verdict.UNSTABLE  # 1, a Jordan block
    ident = StateSpace([[1, 0], [0, 1]], [[0], [1]], [[1, 0]], [[0]], dt=1)
    assert symstab.stability(ident) is symstab.Verdict.MARGINALLY_STABLE
    assert symstab.stability([[Fraction(1, 2), 3], [0, -0.25]], sense="discrete") is \
        symstab.Verdict.ASYMPTOTICALLY_STABLE


def test_discrete_polynomial_counts_known_cases():
    assert tuple(symstab.inertia("(z - 1/2)(z + 1)(z - 3)", sense="discrete")) == (1, 1, 1)
    assert tuple(symstab.inertia("(z + 1)^2 (z - 1/3)", sense="discrete")) == (1, 2, 0)
    assert symstab.stability("(z + 1)^2 (z - 1/3)", sense="discrete") is \
        symstab.Verdict.UNSTABLE  # a double root on the circle
    assert symstab.stability("(z^2 + 1)(z - 1/3)", sense="discrete") is \
        symstab.Verdict.MARGINALLY_STABLE
    assert tuple(symstab.inertia("z^5", sense="discrete")) == (5, 0, 0)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-20, 20), min_size=2, max_size=41).filter(lambda c: c[0] != 0))
def test_discrete_counts_against_flint_root_isolation(coeffs):
    want = flint_counts(coeffs)
    if want is None:  # a root on (or too near for balls) the circle: no oracle here
        return
    got = symstab.inertia(coeffs, "z", sense="discrete")
    assert tuple(got) == want


def test_discrete_conditions_second_and_third_order():
    c2 = symstab.conditions("z^2 + a z + b", var="z", sense="discrete")
    assert set(c2.factors) == {1 + sp.Symbol("a") + sp.Symbol("b"), 1 - sp.Symbol("b"),
                               1 - sp.Symbol("a") + sp.Symbol("b")}
    assert c2.sense == "discrete" and c2.source.var == z
    c3 = symstab.conditions("z^3 + a z^2 + b z + 1/4", var="z", sense="discrete")
    a, b = sp.symbols("a b")
    for x in range(-3, 4):
        for y in range(-3, 4):
            va, vb = sp.Rational(x, 2), sp.Rational(y, 2)
            ok = all(f.subs({a: va, b: vb}) > 0 for f in c3.factors)
            stable = symstab.stability(f"z^3 + ({va}) z^2 + ({vb}) z + 1/4", sense="discrete")
            assert ok == (stable is symstab.Verdict.ASYMPTOTICALLY_STABLE), (va, vb)


def test_discrete_regions_one_and_two_parameters():
    assert symstab.region("z^2 - z + K", "z", "K", sense="discrete") == sp.Interval.open(0, 1)
    # a discrete PI loop: plant 1/(z − 1/2), controller kp + ki z/(z − 1):
    # characteristic (z − 1/2)(z − 1) + kp (z − 1) + ki z
    f = "(z - 1/2)(z - 1) + kp (z - 1) + ki z"
    r = symstab.region(f, "z", ("kp", "ki"), bounds=((-2, 2), (-2, 3)), sense="discrete")
    assert r.cells
    kp, ki = sp.symbols("kp ki")
    for cell in r.cells:
        x, y = cell.sample
        counts = symstab.inertia(f, "z", at={"kp": x, "ki": y}, sense="discrete")
        assert (counts.inside == 2) == cell.stable


def test_charpoly_of_a_state_space_model():
    assert symstab.charpoly(StateSpace(A, B, C, D)).all_coeffs() == [1, 3, 2]
    with pytest.raises(InputError, match="denominator"):
        symstab.charpoly(symstab.TransferFunction((1,), (1, 1), s))


def test_nyquist_and_margins_read_models():
    control = pytest.importorskip("control")
    loop = control.tf([4], [1, 3, 3, 1])
    assert symstab.nyquist(loop).verdict is symstab.nyquist("4/(s+1)^3").verdict
    m = symstab.margins(control.ss(*control.ssdata(loop)))
    assert m.gain_margins[0] == pytest.approx(2.0)
    d = symstab.nyquist(control.tf([0.25], [1, 0.5], 0.1))  # discrete: z + 3/4, stable
    assert d.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE and d.open_loop.dt is not None


def test_parameters_in_a_state_space_model():
    k = sp.Symbol("k")
    S = StateSpace(sp.Matrix([[0, 1], [-k, -1]]), sp.Matrix([0, 1]), sp.Matrix([[1, 0]]),
                   sp.Matrix([[0]]))
    assert symstab.conditions(S).factors == (k,)
    assert symstab.region(S, param="k") == sp.Interval.open(0, sp.oo)
    Sd = StateSpace(sp.Matrix([[0, 1], [-k, 1]]), sp.Matrix([0, 1]), sp.Matrix([[1, 0]]),
                    sp.Matrix([[0]]), dt=1)
    assert symstab.region(Sd, param="k") == sp.Interval.open(0, 1)


def test_results_back_out():
    pytest.importorskip("control")
    r = symstab.nyquist("4/(s+1)^3")
    assert r.to_control().dcgain() == pytest.approx(4.0)
    closed = r.to_control(closed=True)
    assert sorted(np.round(closed.poles().real, 6)) == sorted(
        np.round(np.roots([1, 3, 3, 5]).real, 6))
    assert r.to_sympy(closed=True).den == s**3 + 3 * s**2 + 3 * s + 5
    m = symstab.margins("0.2/(z - 1)", dt=0.1)
    assert m.to_control().dt == pytest.approx(0.1)
    roots = symstab.roots("s + exp(-s)", count=2).to_numpy()
    assert roots.dtype == complex and roots.shape == (2,)
    F = symstab.floquet("s^2 + 0.2 s + 2 - 0.4 cos(2t)", "t", "pi")
    assert F.to_numpy().shape == (2,) and F.monodromy.to_numpy().shape == (2, 2)
    with pytest.raises(InputError, match="exact delay"):
        symstab.nyquist("exp(-s)/(s+1)").to_control()


def test_sympy_transfer_functions_with_a_parameter_give_conditions():
    from sympy.physics.control import TransferFunction as SymTF

    s, K = sp.symbols("s K")
    G = SymTF(1, s**3 + 3 * s**2 + 2 * s + K, s)
    assert symstab.routh(G).conditions.factors == (K, 6 - K)
    assert symstab.region(G, param="K") == sp.Interval.open(0, 6)
    assert symstab.conditions(G).factors == (K, 6 - K)
    # the same as the string
    assert symstab.region("s^3 + 3 s^2 + 2 s + K", "s", "K") == symstab.region(G, param="K")
