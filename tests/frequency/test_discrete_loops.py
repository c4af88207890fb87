"""Discrete open loops: Nyquist on the unit circle and the margins, against
python-control's stability_margins and the exact Schur counts."""

import math

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.errors import InputError

LOOPS = [([1, 0.5], [1, -1.2, 0.35], 0.05), ([0.2], [1, -1], 0.1),
         ([1], [1, -0.3, 0.02], 1.0), ([0.5, 0.1], [1, -1.5, 0.7], 0.2),
         ([0.05, 0.04], [1, -1.6, 0.64], 0.01)]


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # python-control at a pole
@pytest.mark.parametrize("num, den, h", LOOPS)
def test_margins_agree_with_python_control(num, den, h):
    control = pytest.importorskip("control")
    sys = control.tf(num, den, h)
    gm, pm, _, wpc, wgc, _ = control.stability_margins(sys)
    m = symstab.margins(sys)
    if math.isfinite(gm):
        assert m.gain_margin == pytest.approx(gm, rel=1e-9)
        assert wpc == pytest.approx(m.phase_crossovers[m.gain_margins.index(m.gain_margin)],
                                    rel=1e-7)
    else:
        assert m.gain_margin == math.inf
    if math.isfinite(pm):
        assert (m.phase_margin - pm) % 360 == pytest.approx(0, abs=1e-6) or \
            (m.phase_margin - pm) % 360 == pytest.approx(360, abs=1e-6)
        assert wgc == pytest.approx(m.gain_crossovers[m.phase_margins.index(m.phase_margin)],
                                    rel=1e-7)
    assert all(0 < w < math.pi / h for w in m.gain_crossovers)
    assert all(0 <= w < math.pi / h for w in m.phase_crossovers)
    if m.stable:
        assert m.delay_margin_samples == pytest.approx(m.delay_margin / h)
    for w, exact in zip(m.gain_crossovers, m.exact_gain_crossovers, strict=True):
        assert float(exact) == pytest.approx(w, rel=1e-12)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(-4, 4), min_size=1, max_size=3),
       st.lists(st.integers(-4, 4), min_size=2, max_size=3), st.integers(1, 8))
def test_nyquist_count_is_the_exact_schur_count(num, tail, k):
    den = [4] + tail
    if len(num) > len(den) or not any(num):
        return
    z = sp.Symbol("z")
    N, D = sp.Poly(num, z), sp.Poly(den, z)
    if D.eval(-1) == 0:
        return
    K = sp.Rational(k, 4)
    try:
        r = symstab.nyquist((num, den), "z", gain=K, dt=1)
    except symstab.SymstabError:
        return
    cl = (D + K * N).as_expr()
    counts = symstab.inertia(cl, "z", sense="discrete")
    if counts.on:
        assert r.closed_loop_axis
    else:
        assert r.closed_loop_right == counts.outside
        assert r.open_loop_right == symstab.inertia(D.as_expr(), "z", sense="discrete").outside
        assert r.encirclements == r.open_loop_right - r.closed_loop_right


def test_known_loops_and_text():
    r = symstab.nyquist("2/(z - 0.5)", dt=1)
    assert (r.open_loop_right, r.closed_loop_right, r.verdict.name) == (0, 1, "UNSTABLE")
    r = symstab.nyquist("1/(z - 1)", dt=1, gain=0.5)  # an integrator: pole on the circle
    assert r.open_loop_axis == (0,) and r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    text = str(r)
    assert "outside the unit circle" in text and "passed on the outside" in text
    m = symstab.margins("0.2/(z - 1)", dt=0.1)
    assert "samples" in str(m) and "rad/s" in str(m)


def test_bad_input():
    with pytest.raises(InputError, match="pole at z = -1"):
        symstab.nyquist("1/(z + 1)", dt=1)
    with pytest.raises(InputError, match="delay on a discrete loop"):
        symstab.margins("1/(z - 0.5)", dt=1, delay=2)
    with pytest.raises(InputError, match="positive sample time"):
        symstab.nyquist("1/(z - 0.5)", dt=0)
    control = pytest.importorskip("control")
    with pytest.raises(InputError, match="sample time"):
        symstab.nyquist(control.tf([1], [1, -0.5], 0.1), dt=0.2)


def test_cli(capsys):
    from symstab.cli import main

    assert main(["margins", "0.2/(z - 1)", "--dt", "0.1"]) == 0
    assert "samples" in capsys.readouterr().out
    assert main(["nyquist", "2/(z - 0.5)", "--dt", "1"]) == 0
    assert "outside the unit circle: Z = 1" in capsys.readouterr().out
