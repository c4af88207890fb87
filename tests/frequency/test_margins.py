"""Margins: every crossover, unwrapped phase, delay margin, checked at 50 digits."""

import math

import mpmath
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.frequency.loops import margins


def test_unwrapped_phase_margin_of_a_delayed_loop():
    # 4 e^{-5s}/(s+1)^3: |W| = 1 at w = sqrt(4^(2/3) - 1); phase -3 atan w - 5 w, unwrapped
    m = margins("4 exp(-5 s)/(s + 1)^3")
    w = math.sqrt(4 ** (2 / 3) - 1)
    assert m.gain_crossovers == pytest.approx((w,), rel=1e-14)
    expected = 180 - math.degrees(3 * math.atan(w) + 5 * w)
    assert m.unwrapped_phase_margins == pytest.approx((expected,), rel=1e-12)
    assert m.unwrapped_phase_margins[0] < -300
    # the reported margin follows MATLAB and python-control: +33.97 degrees
    assert m.phase_margin == pytest.approx(expected + 360, rel=1e-12)
    assert not m.stable and m.delay_margin is None


def test_exact_gain_margin_and_crossovers():
    m = margins("1/(s + 1)^3", gain=4)
    assert m.exact_phase_crossovers == (sp.sqrt(3),) and m.gain_margin == pytest.approx(2)
    assert m.stable
    w = m.gain_crossovers[0]
    pm = math.radians(m.phase_margin)
    assert m.delay_margin == pytest.approx(pm / w)
    # the delay margin is where the delayed loop becomes critical
    assert symstab.nyquist("4/(s + 1)^3", delay=0.99 * m.delay_margin).verdict.name == \
        "ASYMPTOTICALLY_STABLE"
    assert symstab.nyquist("4/(s + 1)^3", delay=1.01 * m.delay_margin).verdict.name == \
        "UNSTABLE"


def test_integrator_delay_margin_is_pi_over_two():
    m = margins("1/s")
    assert m.gain_crossovers == (1.0,) and m.phase_margins == pytest.approx((90.0,))
    assert m.delay_margin == pytest.approx(math.pi / 2)


def test_axis_poles_do_not_break_margins():
    m = margins("(s + 0.5)/((s^2 + 1)(s + 2))")
    assert len(m.gain_crossovers) == 2 and m.stable
    # the phase drops by 180 degrees across the pole at w = 1 (contour to the right)
    u = m.unwrapped_phase_margins
    assert u[0] - u[1] == pytest.approx(179.66, abs=0.01)


@st.composite
def stable_loops(draw):
    x = sp.Symbol("x")
    den = sp.Poly(1, x)
    for _ in range(draw(st.integers(1, 6))):
        if draw(st.booleans()):
            den *= sp.Poly(x + draw(st.integers(1, 20)), x)
        else:
            w = draw(st.integers(1, 30))
            z = sp.Rational(draw(st.integers(1, 99)), 100)
            den *= sp.Poly(x**2 + 2 * z * w * x + w * w, x)
    num = sp.Poly(draw(st.integers(1, 10**6)), x)
    for _ in range(draw(st.integers(0, den.degree() - 1))):
        num *= sp.Poly(x + draw(st.integers(-10, 10)), x)
    return num.all_coeffs(), den.all_coeffs()


@settings(max_examples=60)
@given(stable_loops())
def test_every_gain_crossover_is_one_to_ten_digits_at_50_digits(loop):
    num, den = loop
    m = margins((num, den))
    ctx = mpmath.mp.clone()
    ctx.dps = 50

    def W(w):
        def mp(c):
            return ctx.mpf(int(sp.Rational(c).p)) / int(sp.Rational(c).q)
        return ctx.polyval([mp(c) for c in num], 1j * ctx.mpf(w)) / \
            ctx.polyval([mp(c) for c in den], 1j * ctx.mpf(w))
    for w in m.gain_crossovers:
        assert abs(abs(W(w)) - 1) <= 1e-10
    for w, gm in zip(m.phase_crossovers, m.gain_margins, strict=True):
        z = W(w)
        assert abs(ctx.im(z)) <= 1e-10 * abs(z) and ctx.re(z) < 0
        assert abs(gm * abs(z) - 1) <= 1e-10


@settings(max_examples=40)
@given(stable_loops())
def test_phase_margins_agree_with_python_control_modulo_360(loop):
    control = pytest.importorskip("control")
    num, den = loop
    m = margins((num, den))
    sys = control.tf([float(c) for c in num], [float(c) for c in den])
    gm, pm, wg, wp = control.margin(sys)
    if len(m.gain_crossovers) == 1 and math.isfinite(pm):
        assert m.gain_crossovers[0] == pytest.approx(wp, rel=1e-6)
        assert (m.phase_margins[0] - pm) % 360 == pytest.approx(0, abs=1e-6) or \
            (m.phase_margins[0] - pm) % 360 == pytest.approx(360, abs=1e-6)


def test_rendering_and_cli(capsys):
    import json

    from symstab.cli import main

    m = margins("1/(s + 1)^3", gain=4)
    assert "gain margin" in str(m) and "toprule" in m.to_latex()
    json.dumps(m.to_dict())
    assert main(["margins", "1/(s + 1)^3", "--gain", "4", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["stable"] is True and abs(data["gain_margins"][0] - 2) < 1e-12
