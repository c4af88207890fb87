"""The unwrapped phase of margins() against an independent oracle: the sum of the
continuous phases of the loop's linear factors, anchored at the exact low-frequency
asymptote (−90° per pole at the origin, +90° per zero there, +180° for a negative
low-frequency gain) — MATLAB's convention."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.frequency.results import wrap_degrees

s = sp.Symbol("s")


def _factor_phase(root: complex, w: float) -> float:
    """arg(iω − r), continuous in ω > 0 for r off the imaginary axis (or r = 0)."""
    a, b = root.real, root.imag
    if abs(root) < 1e-300:
        return math.pi / 2
    if a < 0:
        return math.atan((w - b) / -a)
    return math.pi - math.atan((w - b) / a)


def oracle_phase_margins(num, den, gain=1):
    """180° + the continuous phase at every |K N/M| = 1, from the roots (numpy)."""
    num = [float(c) for c in num]
    den = [float(c) for c in den]
    zeros, poles = np.roots(num), np.roots(den)
    zn = sum(1 for z in zeros if abs(z) < 1e-12)
    zm = sum(1 for p in poles if abs(p) < 1e-12)
    low_n = next(c for c in reversed(num) if c != 0) * gain
    low_m = next(c for c in reversed(den) if c != 0)
    start = 90.0 * (zn - zm) + (180.0 if (low_n > 0) != (low_m > 0) else 0.0)

    def phase(w):
        tot = sum(_factor_phase(z, w) - _factor_phase(z, 1e-300) for z in zeros)
        tot -= sum(_factor_phase(p, w) - _factor_phase(p, 1e-300) for p in poles)
        return start + math.degrees(tot)

    m = symstab.margins((num, den), gain=gain)
    return m, [180.0 + phase(w) for w in m.gain_crossovers]


CASES = [
    # (loop, expected phase margins in degrees, stable) — worked by hand / python-control
    ("(s + 0.1)/(s^2 (s + 1))", [44.4593], True),          # type 2
    ("1/(s^2 (s + 1))", [-40.9853], False),                 # type 2, unstable: negative
    ("(s + 0.5)/(s^2 (s + 2))", [33.8081], True),           # python-control: 33.8
    ("2/((s + 1)(s + 3))", None, True),                     # type 0
    ("10/(s + 1)^3", None, False),                          # type 0, unstable
    ("1/(s (s + 1))", [51.8273], True),                     # type 1
    ("(2s + 1)/(s^2 (s + 1))", None, True),                 # PI on an integrating plant
    ("4(s + 1)^2/(s^2 (s + 5))", None, True),               # PID on a double integrator
    ("(s + 0.2)^3/(s^3 (s + 1))", None, None),              # type 3
    ("5 s/((s + 1)(s + 2))", None, True),                   # a zero at the origin: +90°
    ("-2/(s + 1)", [300.0], False),                         # negative gain: starts at 180°
    ("2/(s - 1)", None, True),                              # unstable open loop, stable CL
]


@pytest.mark.parametrize(("loop", "expected", "stable"), CASES)
def test_phase_margin_convention(loop, expected, stable):
    tf = symstab.input.parse.as_transfer_function(loop)
    m, want = oracle_phase_margins(tf.num, tf.den)
    assert m.unwrapped_phase_margins == pytest.approx(want, abs=1e-7)
    if expected is not None:
        assert m.unwrapped_phase_margins == pytest.approx(expected, abs=1e-4)
    if stable is not None:
        assert m.stable is stable
    assert m.wrapped_phase_margins == pytest.approx([wrap_degrees(p) for p in want], abs=1e-7)
    assert all(-180 < p <= 180 for p in m.wrapped_phase_margins)


def test_unstable_double_integrator_loop_has_negative_margin_and_no_delay_margin():
    m = symstab.margins("1/(s^2 (s + 1))")
    assert m.phase_margin == pytest.approx(-40.98531833, abs=1e-7)
    assert not m.stable and m.delay_margin is None


@pytest.mark.parametrize("gain", [-3, -1, 2])
def test_both_signs_of_gain(gain):
    m, want = oracle_phase_margins([1], [1, 2, 1], gain=gain)
    assert m.unwrapped_phase_margins == pytest.approx(want, abs=1e-7)
    # closed-loop stability of K/(s+1)^2: s^2 + 2s + 1 + K, stable iff K > -1
    assert m.stable is (gain > -1)


def test_the_wrapped_view_matches_python_control():
    control = pytest.importorskip("control")
    for loop in ["(s + 0.1)/(s^2 (s + 1))", "(s + 0.5)/(s^2 (s + 2))", "1/(s^2 (s + 1))"]:
        tf = symstab.input.parse.as_transfer_function(loop)
        m = symstab.margins(tf)
        pm = control.margin(control.tf([float(c) for c in tf.num],
                                       [float(c) for c in tf.den]))[1]
        assert m.wrapped_phase_margins[0] == pytest.approx(pm, abs=1e-6)


@st.composite
def loops_with_integrators(draw):
    """Random real loops: 0–3 poles and 0–2 zeros at the origin, stable and unstable
    poles and zeros, complex pairs, either sign of gain."""
    den = sp.Poly(1, s) * sp.Poly(s, s) ** draw(st.integers(0, 3))
    for _ in range(draw(st.integers(1, 4))):
        if draw(st.booleans()):
            den *= sp.Poly(s + draw(st.sampled_from([-3, -1, 1, 2, 5, 10])), s)
        else:
            w = draw(st.integers(1, 10))
            z = sp.Rational(draw(st.sampled_from([-30, 5, 20, 70])), 100)
            den *= sp.Poly(s**2 + 2 * z * w * s + w * w, s)
    num = sp.Poly(draw(st.sampled_from([-20, -3, -1, 1, 2, 7, 50])), s)
    nz = draw(st.integers(0, min(2, den.degree() - 1)))
    num *= sp.Poly(s, s) ** nz
    for _ in range(draw(st.integers(0, den.degree() - 1 - nz))):
        num *= sp.Poly(s + draw(st.sampled_from([-2, -1, 1, 3, 8])), s)
    return num.all_coeffs(), den.all_coeffs()


@settings(max_examples=60, deadline=None)
@given(loops_with_integrators())
def test_unwrapped_phase_equals_the_factor_oracle(loop):
    num, den = loop
    if sp.gcd(sp.Poly(num, s), sp.Poly(den, s)).degree() > 0:
        return  # a cancelled pair: margins of the loop as given, oracle ambiguous
    m, want = oracle_phase_margins(num, den)
    assert m.unwrapped_phase_margins == pytest.approx(want, abs=1e-6)
