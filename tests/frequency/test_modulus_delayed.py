"""Modulus and disk margins of delayed loops (certified by branch and bound on balls) and
of discrete loops (through the bilinear map), against dense sampling and python-control."""

from fractions import Fraction as F

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.numeric.extremum import delayed_ratio_minimum
from symstab.numeric.intervals import HAVE_FLINT


def _dense_min(num, den, tau, top, f=lambda L: np.abs(1 + L)):
    """The sampled minimum: a dense grid, then a finer one around its best point."""
    def sample(w):
        z = 1j * w
        with np.errstate(all="ignore"):
            return f(np.polyval(num, z) / np.polyval(den, z) * np.exp(-1j * w * tau))
    w = np.linspace(0, top, 400_001)
    k = np.nanargmin(sample(w))
    step = w[1] - w[0]
    fine = np.linspace(max(w[k] - 2 * step, 0), w[k] + 2 * step, 40_001)
    g = sample(fine)
    j = np.nanargmin(g)
    return g[j], fine[j]


LOOPS = [
    ([1], [1, 1], 1.0),
    ([4], [1, 3, 3, 1], 5.0),
    ([1], [1, 1, 0], 0.1),
    ([2], [1, 0.1, 1], 1.0),
    ([0.5, 1], [1, 2, 2, 1], 0.3),
]


@pytest.mark.parametrize("num, den, tau", LOOPS)
def test_delayed_modulus_margin_equals_dense_sampling(num, den, tau):
    text = f"{np.poly1d(num)} / ({np.poly1d(den)})"
    W = (num, den)
    m = symstab.margins(W, delay=tau)
    ref, w_ref = _dense_min(num, den, tau, 60)
    # the certified minimum is at or below every sample, and the sampled one is close
    assert m.modulus_margin <= ref + 1e-12, text
    assert m.modulus_margin == pytest.approx(ref, rel=1e-6, abs=1e-9)
    assert m.sensitivity_peak == pytest.approx(1 / m.modulus_margin)
    w = m.modulus_margin_frequency
    assert abs(w - w_ref) < 1e-3 * max(1, w_ref)
    # python-control's reading (an interior minimum) is in the list
    assert m.sensitivity_minima and m.sensitivity_minima[0][1] == m.modulus_margin


def test_tiny_loop_gain_and_the_tail():
    m = symstab.margins("0.001 exp(-s)/(s + 1)")
    ref, _ = _dense_min([0.001], [1, 1], 1, 60)
    assert m.modulus_margin == pytest.approx(ref, rel=1e-9)
    assert m.modulus_margin < 1


@pytest.mark.skipif(not HAVE_FLINT, reason="compares the two ball backends")
def test_both_ball_backends_enclose_the_same_minimum():
    args = (([F(1), F(1)], [F(1)]), ([F(1), F(1)], [F(0)]), F(1), F(1000))
    a = delayed_ratio_minimum(*args, use_flint=True)
    b = delayed_ratio_minimum(*args, use_flint=False)
    for e in (a, b):
        assert e.lower <= e.upper <= e.lower * (1 + 1e-9)
    assert max(a.lower, b.lower) <= min(a.upper, b.upper)


@settings(max_examples=12, deadline=None)
@given(st.integers(1, 8), st.integers(1, 9), st.integers(1, 9), st.integers(1, 20))
def test_random_delayed_loops_are_enclosed(k, a, b, t):
    num, den, tau = [k / 4], [1, a / 3, b / 3], t / 10
    m = symstab.margins((num, den), delay=tau)
    ref, _ = _dense_min(num, den, tau, 80)
    assert m.modulus_margin <= ref + 1e-12
    assert m.modulus_margin == pytest.approx(ref, rel=1e-5, abs=1e-8)


def test_delayed_disk_margins_equal_dense_sampling():
    for sigma in (0, 1, -0.5):
        d = symstab.disk_margins("exp(-s)/(s + 1)", skew=sigma)
        ref, w = _dense_min([1], [1, 1], 1, 60, lambda L, sigma=sigma: 2 * np.abs(1 + L) / np.abs(
            (1 + sigma) + (sigma - 1) * L))
        assert d["alpha"] <= ref + 1e-12 and d["alpha"] == pytest.approx(ref, rel=1e-6)
        assert abs(d["frequency"] - w) < 1e-3
    # σ = 1: the disk margin is the modulus margin
    assert symstab.disk_margins("exp(-s)/(s + 1)", skew=1)["alpha"] == pytest.approx(
        symstab.margins("exp(-s)/(s + 1)").modulus_margin, rel=1e-9)


def test_discrete_disk_margins_equal_python_control():
    control = pytest.importorskip("control")
    rng = np.random.default_rng(7)
    for _ in range(10):
        p = rng.uniform(-0.8, 0.8, 2)
        den = np.poly(p)
        num = [rng.uniform(0.1, 0.6), rng.uniform(-0.2, 0.2)]
        G = control.tf(num, den, 0.1)
        d = symstab.disk_margins(G)
        w = np.linspace(1e-4, np.pi / 0.1, 200_001)[:-1]
        alpha = []
        L = G(np.exp(1j * w * 0.1))
        alpha = np.min(2 * np.abs(1 + L) / np.abs(1 - L))
        assert d["alpha"] <= alpha + 1e-9 and d["alpha"] == pytest.approx(alpha, rel=1e-6)
        _, dgm, dpm = control.disk_margins(G, w[::10])
        assert 20 * np.log10(min(1 / d["gain_range"][0], d["gain_range"][1])) == \
            pytest.approx(d["gain_margin_db"])
        assert d["gain_margin_db"] <= dgm + 1e-6 and d["phase_margin"] <= dpm + 1e-6


def test_neutral_delayed_loop_is_said():
    for f in (symstab.margins, symstab.disk_margins):
        with pytest.raises(symstab.InputError, match="neutral"):
            f("(s + 2) exp(-s)/(s + 1)")


def test_huge_delay_and_negligible_gain_are_said_or_exact():
    # a delay whose band would need more intervals than documented: said, not divided by 0
    for f in (symstab.disk_margins, lambda x: symstab.margins(x).modulus_margin):
        with pytest.raises(symstab.InputError, match="documented"):
            f("exp(-1e300 s)/(s + 1)")
    # a loop negligible on the whole axis: |1 + L| within 1e-10 of 1, no band to search
    assert symstab.margins("exp(-s)/(s + 1)", gain=1e-300).modulus_margin == 1.0
    assert symstab.margins("exp(-s)/(s + 1)", gain=1e-12).modulus_margin == 1.0
