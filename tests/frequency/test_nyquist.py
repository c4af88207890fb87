"""Nyquist's criterion against exact closed-loop inertia, axis poles, delays, inputs."""

import math
from fractions import Fraction

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.errors import DegenerateError, InputError, PrecisionError
from symstab.numeric.intervals import HAVE_FLINT
from tests.oracle import flint_inertia

X = sp.Symbol("x")


@st.composite
def random_loop(draw, max_degree=40):
    """(num, den, gain): den a product of real poles and (lightly) damped pairs, some of
    them unstable; num with non-minimum-phase zeros; all exact rationals."""
    light = draw(st.booleans())
    den = sp.Poly(1, X)
    target = draw(st.integers(1, max_degree))
    while den.degree() < target:
        if draw(st.booleans()):
            a = sp.Rational(draw(st.integers(-3, 20)), draw(st.integers(1, 4)))
            den *= sp.Poly(X + a, X)
        else:
            w = sp.Rational(draw(st.integers(1, 40)), draw(st.integers(1, 8)))
            exp10 = draw(st.integers(-4, -1)) if light else draw(st.integers(-1, 0))
            zeta = sp.Rational(draw(st.integers(1, 9)), 10) * sp.Integer(10) ** exp10
            sign = -1 if draw(st.integers(0, 5)) == 0 else 1
            den *= sp.Poly(X**2 + 2 * sign * zeta * w * X + w**2, X)
        if den.degree() >= max_degree:
            break
    m = draw(st.integers(0, den.degree() - 1))
    num = sp.Poly(draw(st.integers(1, 5)), X)
    for _ in range(m):
        z = sp.Rational(draw(st.integers(-10, 10)), draw(st.integers(1, 3)))  # either side
        num *= sp.Poly(X + z, X)
    gain = sp.Rational(draw(st.integers(-50, 200)), draw(st.integers(1, 20)))
    return num.all_coeffs(), den.all_coeffs(), gain


DEGREES: list[int] = []


def closed_loop(num, den, gain):
    pad = [0] * (len(den) - len(num)) + list(num)
    return [d + gain * n for d, n in zip(den, pad, strict=True)]


@settings(max_examples=300)
@given(random_loop())
def test_counts_agree_with_exact_closed_loop_inertia(loop):
    num, den, gain = loop
    DEGREES.append(len(den) - 1)
    cl = closed_loop(num, den, gain)
    if cl[0] == 0:
        return
    r = symstab.nyquist((num, den), gain=gain)
    exact = symstab.inertia(cl)
    k = symstab.inertia(den).right
    assert r.open_loop_right == k
    assert r.closed_loop_right == exact.right
    if exact.imaginary:
        assert r.closed_loop_axis and r.encirclements is None
        assert r.verdict is not symstab.Verdict.ASYMPTOTICALLY_STABLE
    else:
        assert r.encirclements == k - exact.right
        assert (r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE) == (exact.right == 0)
    if not HAVE_FLINT:
        return
    oracle = flint_inertia([int(c * math.lcm(*[int(sp.Rational(x).q) for x in cl]))
                            for c in cl])
    if oracle is not None:
        assert oracle[2] == r.closed_loop_right


def test_the_random_loops_reach_degree_40():
    """(runs after the property test) the strategy really produces large loops."""
    if DEGREES:
        assert max(DEGREES) >= 35 and sum(d >= 20 for d in DEGREES) >= 50


def test_axis_poles_are_indented_to_the_right():
    # python-control reports the wrong count here (its indentation follows round-off)
    r = symstab.nyquist("(s + 0.5)/((s^2 + 1)(s + 2))")
    assert r.open_loop_axis == (1,) and r.indentation == "right"
    assert r.open_loop_right == 0 and r.closed_loop_right == 0 and r.encirclements == 0
    assert r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    r = symstab.nyquist("1/(s (s + 1))", gain=3)
    assert r.open_loop_axis == (0,) and r.closed_loop_right == 0


def test_closed_loop_on_the_axis_is_marginal_not_unstable():
    r = symstab.nyquist("1/(s + 1)^3", gain=8)  # closed loop (s + 3)(s^2 + 3)
    assert r.closed_loop_axis == (sp.sqrt(3),) and r.encirclements is None
    assert r.verdict is symstab.Verdict.MARGINALLY_STABLE


def test_unstable_open_loop_stabilised_by_gain():
    assert symstab.nyquist("1/(s - 1)", gain=2).encirclements == 1
    r = symstab.nyquist("1/(s - 1)", gain=Fraction(1, 2))
    assert r.closed_loop_right == 1 and r.verdict is symstab.Verdict.UNSTABLE


def _crossings(tau):
    """Z of s + 1 + 2e^{-s tau}: pairs cross at tau_k = (2π/3 + 2πk)/√3, all rightwards."""
    return 2 * sum(1 for k in range(20) if (2 * math.pi / 3 + 2 * math.pi * k) / math.sqrt(3)
                   < tau)


@pytest.mark.parametrize("tau", [0.5, 1.2, 1.22, 4.8, 4.9, 10, 12.1, 20])
def test_exact_delay_against_the_crossing_delays(tau):
    r = symstab.nyquist("2/(s + 1)", delay=tau)
    assert r.closed_loop_right == _crossings(tau)
    assert r.omega_cut is not None and r.certificate.margin > 0.5


def test_pade_fails_where_the_exact_delay_does_not():
    # 2 e^{-10 s}/(s + 1): six closed-loop roots in the right half-plane
    assert symstab.nyquist("2 exp(-10 s)/(s + 1)").closed_loop_right == 6
    control = pytest.importorskip("control")
    import numpy as np

    num, den = control.pade(10, 5)  # the order-5 Pade approximant of e^{-10 s}
    r = symstab.nyquist((np.polymul([2.0], num), np.polymul([1.0, 1.0], den)))
    assert r.closed_loop_right == 4  # exact count for the approximant: not 6


@pytest.mark.parametrize("tau, stable", [(1.57, True), (1.5708, False), (0.1, True),
                                         (3, False)])
def test_integrator_with_delay(tau, stable):
    # y' = -y(t - tau): stable iff tau < pi/2
    r = symstab.nyquist("1/s", delay=tau)
    assert (r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE) == stable


def test_critical_delay_is_reported_not_guessed():
    tau = sp.Rational(str(sp.N(sp.pi / 2, 80)))
    with pytest.raises(PrecisionError, match="imaginary axis"):
        symstab.nyquist("1/s", delay=tau)


def test_input_forms_agree():
    pytest.importorskip("control")
    import control
    from sympy.physics.control.lti import TransferFunction

    s = sp.Symbol("s")
    forms = [
        "(s + 2)/(s^3 + 3 s^2 + 3 s + 1)",
        ([1, 2], [1, 3, 3, 1]),
        control.tf([1, 2], [1, 3, 3, 1]),
        TransferFunction(s + 2, s**3 + 3 * s**2 + 3 * s + 1, s),
    ]
    results = {(r.open_loop_right, r.closed_loop_right, r.encirclements)
               for r in (symstab.nyquist(w, gain=5) for w in forms)}
    assert len(results) == 1


@pytest.mark.parametrize("W, kw, error", [
    ("s^2/(s + 1)", {}, InputError),
    ("(s + 1)/(s + 2)", {"delay": 1}, InputError),
    ("exp(-s^2)/(s + 1)", {}, InputError),
    ("1/(s + 1)", {"delay": -1}, InputError),
    ("1/(s + k)", {}, symstab.VariableError),
    ("(s + 1)/(s + 2)", {"gain": -1}, DegenerateError),
    (42, {}, InputError),
])
def test_bad_open_loops(W, kw, error):
    with pytest.raises(error):
        symstab.nyquist(W, **kw)


def test_rendering(tmp_path):
    import json

    r = symstab.nyquist("2 exp(-10 s)/(s + 1)")
    assert "encirclements of -1: -6" in str(r)
    json.dumps(r.to_dict())
    assert "toprule" in r.to_latex()
