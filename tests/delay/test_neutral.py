"""Neutral equations (a delayed top derivative): the certified count with a cut-off that
holds on all of Re λ ≥ 0, against a dense numerical winding number on a large rectangle;
the difference operator's verdicts; refusals where only retarded equations are taken."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab


def winding_right(f, X: float = 30.0, Y: float = 300.0, h: float = 0.002) -> float:
    """Roots of f in [0, X] × [−Y, Y] by the unwrapped argument along the rectangle
    (floats, dense: the oracle, not a certificate)."""
    right = X + 1j * np.linspace(-Y, Y, int(2 * Y / h))
    top = np.linspace(X, 0, int(X / h)) + 1j * Y
    left = 1j * np.linspace(Y, -Y, int(2 * Y / h))
    bottom = np.linspace(0, X, int(X / h)) - 1j * Y
    v = f(np.concatenate([right, top, left, bottom]))
    ang = np.unwrap(np.angle(v))
    return (ang[-1] - ang[0]) / (2 * np.pi)


@pytest.mark.parametrize(("text", "f", "right"), [
    ("s (1 + 0.5 exp(-s)) + 1", lambda s: s * (1 + 0.5 * np.exp(-s)) + 1, 0),
    ("s (1 + 0.5 exp(-s)) - 1", lambda s: s * (1 + 0.5 * np.exp(-s)) - 1, 1),
    ("s^2 + s + 1 + 0.9 s^2 exp(-s)", lambda s: s**2 + s + 1 + 0.9 * s**2 * np.exp(-s), 0),
    # PID on e^{-s}/(s + 1): s(s + 1) + (kd s² + kp s + ki) e^{-s}, kd = 1/2
    ("s (s + 1) + (0.5 s^2 + 0.5 s + 0.2) exp(-s)",
     lambda s: s * (s + 1) + (0.5 * s**2 + 0.5 * s + 0.2) * np.exp(-s), 0),
    ("s (s + 1) + (0.5 s^2 + 3 s + 2) exp(-s)",
     lambda s: s * (s + 1) + (0.5 * s**2 + 3 * s + 2) * np.exp(-s), 2),
])
def test_neutral_counts_against_the_winding_number(text, f, right):
    m = symstab.mikhailov(text)
    assert m.right == right and round(winding_right(f)) == right
    assert (symstab.stability(text) is symstab.Verdict.ASYMPTOTICALLY_STABLE) == (right == 0)


@settings(max_examples=12, deadline=None)
@given(st.integers(-9, 9), st.integers(1, 9), st.integers(-9, 9), st.integers(-9, 9),
       st.sampled_from([1, 2]))
def test_random_neutral_equations(q2, a0, a1, q0, tau):
    """s² + a1/4 s + a0 + (q2/10 s² + q0/4) e^{−τs}, |q2/10| < 1."""
    text = f"s^2 + {a1 / 4} s + {a0} + ({q2 / 10} s^2 + {q0 / 4}) exp(-{tau} s)"

    def f(s):
        return s**2 + a1 / 4 * s + a0 + (q2 / 10 * s**2 + q0 / 4) * np.exp(-tau * s)
    try:
        m = symstab.mikhailov(text)
    except symstab.PrecisionError:  # a root on (or too near) the axis: no count
        return
    if m.on_axis:  # roots on the axis: the rectangle's edge passes through them
        return
    w = winding_right(f, X=20.0, Y=200.0, h=0.004)
    if abs(w - round(w)) < 0.05:
        assert m.right == round(w), (text, m.right, w)


def test_the_difference_operator_decides_first():
    assert symstab.stability("s (1 + 2 exp(-s)) + 1") is symstab.Verdict.UNSTABLE
    with pytest.raises(symstab.InputError, match="infinitely many"):
        symstab.mikhailov("s (1 + 2 exp(-s)) + 1")
    with pytest.raises(symstab.InputError, match="not strongly stable"):
        symstab.mikhailov("s (1 + exp(-s)) + 1")


@pytest.mark.parametrize("call", [
    lambda: symstab.delay_intervals("s (1 + 0.5 exp(-s tau)) + 1", "tau", "s"),
    lambda: symstab.roots("s (1 + 0.5 exp(-s)) + 1"),
    lambda: symstab.region("s (1 + 0.5 exp(-s)) + b", "s", "b"),
    lambda: symstab.delay_independent("s (1 + 0.5 exp(-s tau)) + 1", "s"),
    lambda: symstab.mikhailov("s (1 + 0.5 exp(-s)) + 1", method="ode"),
])
def test_criteria_for_retarded_equations_refuse_neutral_ones_with_the_reason(call):
    with pytest.raises(symstab.InputError, match="neutral"):
        call()
