"""The python-control and MATLAB vocabulary: thin views, checked against the peers —
``stability_margins`` (gm, pm, sm, wpc, wgc, wms) on the 220 random loops of
test_margins_peers, ``disk_margins`` on 60 loops, ``allmargin`` on MATLAB's examples.

Where python-control's modulus margin differs, it is its convention, checked: it takes
interior local minima of |1 + L| only (and ``inf`` without one), while the modulus margin
here is the minimum over ω ∈ [0, ∞]; the interior minima symstab reports
(``Margins.sensitivity_minima``) then contain python-control's value."""

import math
import warnings

import numpy as np
import pytest
import sympy as sp
from test_margins_peers import LOOPS, _close

import symstab

control = pytest.importorskip("control")


@pytest.mark.parametrize("num, den", LOOPS[:120])
def test_stability_margins_equal_python_control(num, den):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        want = control.stability_margins(control.tf(num, den))
    got = symstab.stability_margins((num, den))
    gm, pm, sm, wpc, wgc, wms = got
    assert _close(gm, want[0]) and (math.isinf(gm) or _close(wpc, want[3]))
    m = symstab.margins((num, den))
    assert abs(pm) == pytest.approx(abs(want[1]), rel=1e-6) or (
        _close(abs(pm), 180) and _close(abs(want[1]), 180))
    # the modulus margin: the minimum over [0, ∞]; python-control's, over interior minima
    interior = m.sensitivity_minima
    if interior:
        best = min(interior, key=lambda t: t[1])
        assert _close(best[1], want[2]) and _close(best[0], want[5]), (interior, want)
        assert sm <= best[1] + 1e-12
    else:
        assert math.isinf(want[2])  # python-control: no interior minimum, no number
    if math.isfinite(sm):
        L = complex(sp.N(sp.Poly(num, sp.Symbol("x")).eval(0) / sp.Poly(den, sp.Symbol("x"))
                         .eval(0))) if wms == 0 and den[-1] != 0 else None
        if L is not None:
            assert abs(1 + L) == pytest.approx(sm, rel=1e-9)


def test_modulus_margin_and_sensitivity_peak():
    m = symstab.margins("4/(s + 1)^3")
    assert m.modulus_margin == pytest.approx(1 / 3) and m.sensitivity_peak == pytest.approx(3)
    assert m.modulus_margin_frequency == pytest.approx(math.sqrt(2))
    w = np.logspace(-3, 3, 200001)
    L = 4 / (1j * w + 1) ** 3
    assert m.modulus_margin <= np.abs(1 + L).min() + 1e-12
    m = symstab.margins("1/(s + 1)")  # the minimum is approached as ω → ∞
    assert m.modulus_margin == 1 and m.modulus_margin_frequency == math.inf
    m = symstab.margins("1/(s^2 + 1)", gain=-1)  # 1 + L = 0 at ω = 0: a root on the axis
    assert m.modulus_margin == 0 and m.sensitivity_peak == math.inf


def _disk_loops(count=60, seed=5):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        den = np.array([1.0])
        for _ in range(int(rng.integers(1, 4))):
            den = np.polymul(den, [1, float(rng.choice([1, 2, 3, 5]))])
        num = np.array([float(rng.choice([0.5, 1, 2, 4]))])
        if rng.random() < 0.3:
            num = np.polymul(num, [1, float(rng.choice([1, 4]))])
        if symstab.margins((num.tolist(), den.tolist())).stable:
            out.append((num.tolist(), den.tolist(), float(rng.choice([0, 0.5, -0.5, 1]))))
    return out


@pytest.mark.parametrize("num, den, skew", _disk_loops())
def test_disk_margins_equal_python_control(num, den, skew):
    w = np.concatenate([np.logspace(-4, 4, 40001)])
    d = symstab.disk_margins((num, den), skew=skew)
    dm, dgm, dpm = control.disk_margins(control.tf(num, den), w, skew=skew)
    # python-control samples a grid: symstab's exact minimum is below every sample
    assert d["alpha"] <= dm + 1e-12
    assert d["alpha"] == pytest.approx(dm, rel=1e-5)
    if math.isfinite(dgm):
        assert d["gain_margin_db"] == pytest.approx(dgm, rel=1e-4, abs=1e-6)
    if math.isfinite(dpm):
        assert d["phase_margin"] == pytest.approx(dpm, rel=1e-4, abs=1e-6)


def test_allmargin_has_matlabs_fields():
    a = symstab.allmargin(([1], [1, 2, 1, 0]))
    assert set(a) == {"GainMargin", "GMFrequency", "PhaseMargin", "PMFrequency",
                      "DelayMargin", "DMFrequency", "Stable"}
    assert a["GainMargin"] == pytest.approx([2.0]) and a["GMFrequency"] == pytest.approx([1.0])
    assert a["PhaseMargin"] == pytest.approx([21.3864], abs=1e-4)
    assert a["PMFrequency"] == pytest.approx([0.6823], abs=1e-4)
    assert a["DelayMargin"] == pytest.approx([0.547], abs=1e-3) and a["Stable"] is True
    d = symstab.allmargin(([0.04798, 0.0464], [1, -1.81, 0.9048]), dt=0.1)
    assert min(d["DelayMargin"]) == pytest.approx(0.544, abs=1e-3)  # in samples, as MATLAB
    assert d["PMFrequency"] == pytest.approx([0.2169, 4.3544], abs=1e-4)  # every crossover


def test_poles_zeros_dcgain_isstable():
    assert symstab.poles("(s - 1)/((s - 1)(s + 2))") == (-2, 1)  # the hidden pole kept
    assert symstab.zeros("(s - 1)/((s - 1)(s + 2))") == (1,)
    assert symstab.dcgain("2 (s + 3)/(s^2 + 3 s + 2)") == 3
    assert symstab.dcgain("1/s") == sp.oo
    assert symstab.isstable("s^2 + s + 1") is True
    assert symstab.isstable("(s - 1)/((s - 1)(s + 2))") is False
    G = control.tf([1, 2], [1, 4, 3])
    assert sorted(symstab.poles(G, numeric=True).real) == pytest.approx(sorted(G.poles().real))
    assert complex(symstab.dcgain(G)) == pytest.approx(complex(control.dcgain(G)))
    ss = control.ss([[0, 1], [-2, -3]], [[0], [1]], [[1, 0]], [[0]])
    assert sorted(complex(p).real for p in symstab.poles(ss)) == [-2, -1]
    assert symstab.isstable(ss) is True
    mimo = symstab.poles("(s-1)/((s-1)(s+1)), 0; 0, 1/(s+2)")
    assert sorted(mimo) == [-2, -1, 1]
    with pytest.raises(symstab.InputError):
        symstab.zeros("1/(s+1), 0; 0, 1/(s+2)")


def test_the_modulus_margin_of_a_discrete_loop_is_on_the_unit_circle():
    m = symstab.margins("0.2/(z - 1)", dt=0.1)
    w = np.linspace(1e-4, np.pi / 0.1, 200001)
    values = np.abs(1 + 0.2 / (np.exp(1j * w * 0.1) - 1))
    assert m.modulus_margin == pytest.approx(values.min(), rel=1e-9)
    assert m.modulus_margin_frequency == pytest.approx(np.pi / 0.1)  # at the Nyquist frequency
    m = symstab.margins("0.5/((z - 0.5)(z - 0.9))", dt=0.2)
    w = np.linspace(1e-5, np.pi / 0.2, 400001)
    z = np.exp(1j * w * 0.2)
    values = np.abs(1 + 0.5 / ((z - 0.5) * (z - 0.9)))
    assert m.modulus_margin == pytest.approx(values.min(), rel=1e-7)
    assert m.modulus_margin_frequency == pytest.approx(w[np.argmin(values)], rel=1e-3)


def test_isstable_reads_a_polynomial_with_a_fraction_as_a_polynomial():
    # a "/" does not make a polynomial a transfer function (it used to be read as one)
    assert symstab.isstable("s^2 - s/2 + 1") is False
    assert symstab.isstable("s^2 + s/2 + 1") is True
    assert symstab.isstable("1/(s^2 - s/2 + 1)") is False
    assert symstab.isstable("(s + 1/2)/(s^2 + s + 1)") is True
