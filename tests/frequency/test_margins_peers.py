"""Margins against the peers: python-control ``stability_margins`` on 220 random loops
(types 0–3, right-half-plane poles and zeros, complex pairs, both signs of the gain) and
MATLAB's documentation examples, to 1e-6 relative.  The reported margins follow their
conventions: the phase margin is 180° + φ(ω_c) with φ modulo 360° into (−360°, 0°], the
one smallest in absolute value; gain margins at every −180° crossing, ω = 0 included;
``inf`` when there is no crossing.

Where python-control differs, the reason is one of its known artefacts, checked here
case by case rather than skipped:

* a tie — two gain crossovers with phase margins ±x (``7s/(s² + 1.6s + 16)``): either
  is "the smallest"; floating-point noise decides python-control's pick, symstab takes
  the lower frequency.  The test accepts the peer's pick when it is in symstab's list
  with the same absolute value.
* a loop that is real and positive at its gain crossover (phase exactly 0°):
  python-control's ``remainder(angle, 360) − 180`` gives −180°, the (−180°, 180°]
  convention +180° (the same margin).
"""

import math
import warnings

import numpy as np
import pytest

import symstab

control = pytest.importorskip("control")


def _loops(count: int = 220, seed: int = 21):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        k = int(rng.integers(0, 4))  # poles at the origin: the loop's type
        den = np.array([1.0])
        for _ in range(k):
            den = np.polymul(den, [1, 0])
        for _ in range(int(rng.integers(1, 4))):
            if rng.random() < 0.6:
                den = np.polymul(den, [1, float(rng.choice([-3, -1, 1, 2, 5, 10]))])
            else:
                w = float(rng.integers(1, 6))
                z = float(rng.choice([-0.3, 0.05, 0.2, 0.7]))
                den = np.polymul(den, [1, 2 * z * w, w * w])
        num = np.array([float(rng.choice([-20, -3, -1, 1, 2, 7, 50]))])
        nz = int(rng.integers(0, 2)) if k == 0 and len(den) > 2 else 0
        for _ in range(nz):
            num = np.polymul(num, [1, 0])
        for _ in range(int(rng.integers(0, max(1, len(den) - 1 - nz)))):
            num = np.polymul(num, [1, float(rng.choice([-2, -1, 1, 3, 8]))])
        yield num.tolist(), den.tolist()


def _close(a: float, b: float, rel: float = 1e-6) -> bool:
    if math.isinf(a) or math.isinf(b):
        return a == b
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


LOOPS = list(_loops())


@pytest.mark.parametrize("num, den", LOOPS)
def test_margins_equal_python_control(num, den):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gm, pm, _, wpc, wgc, _ = control.stability_margins(control.tf(num, den))
    m = symstab.margins((num, den))
    assert _close(m.gain_margin, gm), (m.gain_margin, gm)
    if math.isfinite(gm):
        assert _close(m.gain_margin_frequency, wpc)
    if _close(m.phase_margin, pm):
        if math.isfinite(pm):
            assert _close(m.phase_margin_frequency, wgc)
        return
    if _close(abs(m.phase_margin), 180) and _close(pm, -180):
        return  # the loop is real positive at ω_c: the two ends of one convention
    # a tie: the peer's pick is one of symstab's margins, as small in absolute value
    k = min(range(len(m.gain_crossovers)), key=lambda j: abs(m.gain_crossovers[j] - wgc))
    assert _close(m.gain_crossovers[k], wgc) and _close(m.phase_margins[k], pm)
    assert _close(abs(pm), abs(m.phase_margin))


def test_the_random_loops_cover_what_the_test_says():
    types = {sum(1 for c in reversed(d) if c == 0) for _, d in LOOPS}
    assert types == {0, 1, 2, 3}
    assert any(np.roots(d).real.max() > 0 for _, d in LOOPS)  # unstable open loops
    assert any(len(n) > 1 and np.roots(n).real.max() > 0 for n, _ in LOOPS)  # RHP zeros
    assert {n[0] > 0 for n, _ in LOOPS} == {True, False}  # both signs of the gain
    dc = [n[-1] / d[-1] for n, d in LOOPS if d[-1] != 0 and n[-1] != 0]
    assert any(g < 0 for g in dc) and any(g > 0 for g in dc)


@pytest.mark.parametrize("loop, gm, pm, wgm, wpm, stable", [
    # MATLAB's documented unstable open loops (the issue's reproducers): the peers' numbers
    ("2/(s - 1)", 0.5, 60.0, 0.0, math.sqrt(3), True),
    ("10/((s - 1)(s + 2))", 0.2, 16.0154320658271, 0.0, 2.75896252386261, True),
    ("1/(s + 1)", math.inf, math.inf, math.nan, math.nan, True),  # no crossing: inf
])
def test_unstable_open_loops_and_no_crossover(loop, gm, pm, wgm, wpm, stable):
    m = symstab.margins(loop)
    assert _close(m.gain_margin, gm, 1e-12) and _close(m.phase_margin, pm, 1e-12)
    assert _close(m.gain_margin_frequency, wgm) and _close(m.phase_margin_frequency, wpm)
    assert m.stable is stable
    assert m.to_dict()["gain_margin"] == ({"value": None, "exact": "oo"} if math.isinf(gm)
                                          else pytest.approx(gm))


def test_matlab_margin_documentation_examples():
    # MATLAB `margin`, "Gain and Phase Margins of Open-Loop Transfer Function":
    # sys = tf(1,[1 2 1 0]) -> Gm = 2.0000, Pm = 21.3864, Wcg = 1.0000, Wcp = 0.6823
    m = symstab.margins(([1], [1, 2, 1, 0]))
    assert m.gain_margin == pytest.approx(2.0, abs=5e-5)
    assert m.phase_margin == pytest.approx(21.3864, abs=5e-5)
    assert m.gain_margin_frequency == pytest.approx(1.0, abs=5e-5)
    assert m.phase_margin_frequency == pytest.approx(0.6823, abs=5e-5)
    # "Gain and Phase Margins of Discrete-Time Transfer Function":
    # hd = tf([0.04798 0.0464],[1 -1.81 0.9048],0.1) -> Gm = 2.0517, Pm = 13.5711,
    # Wcg = 5.4374, Wcp = 4.3544 (four decimals, printed from a model whose displayed
    # coefficients are themselves rounded: agreement to 1e-4)
    m = symstab.margins(([0.04798, 0.0464], [1, -1.81, 0.9048]), dt=0.1, floats="decimal")
    assert m.gain_margin == pytest.approx(2.0517, abs=1e-4)
    assert m.phase_margin == pytest.approx(13.5711, abs=1e-4)
    assert m.gain_margin_frequency == pytest.approx(5.4374, abs=1e-4)
    assert m.phase_margin_frequency == pytest.approx(4.3544, abs=1e-4)


def test_the_unwrapped_phase_stays_available():
    m = symstab.margins("2/(s - 1)")
    assert m.unwrapped_phase_margins == pytest.approx((420.0,))
    m = symstab.margins("10/((s - 1)(s + 2))")
    assert m.unwrapped_phase_margins == pytest.approx((376.0154320658271,))
    m = symstab.margins("4 exp(-5 s)/(s + 1)^3")
    assert m.unwrapped_phase_margins[0] == pytest.approx(-326.034929, abs=1e-6)
    assert m.phase_margin == pytest.approx(33.965071, abs=1e-6)
    assert "unwrapped phase: -326.034929" in str(m)


def test_a_gain_margin_below_one_means_reducing_the_gain_destabilises():
    m = symstab.margins("2/(s - 1)")
    assert m.gain_margin < 1 and m.stable
    for factor, verdict in ((0.45, "UNSTABLE"), (0.55, "ASYMPTOTICALLY_STABLE")):
        assert symstab.nyquist("2/(s - 1)", gain=factor).verdict.name == verdict
