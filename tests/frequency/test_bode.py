"""bode(): the frequency-response data beside the margins (MATLAB bode, python-control
frequency_response), and to_numpy() views of the results that hold numbers."""

import numpy as np
import pytest

import symstab
from symstab import InputError

control = pytest.importorskip("control")

LOOPS = [
    ("1/(s (s + 1) (s + 2))", [1], [1, 3, 2, 0]),
    ("(s + 3)/(s^3 - s^2 + 2 s + 5)", [1, 3], [1, -1, 2, 5]),
    ("10 (s - 1)/((s + 2)(s^2 + 0.4 s + 4))", [10, -10], [1, 2.4, 4.8, 8]),
]


@pytest.mark.parametrize("text, num, den", LOOPS)
def test_response_equals_python_control(text, num, den):
    w = np.logspace(-2, 2, 50)
    b = symstab.bode(text, omega=w)
    ref = control.frequency_response(control.tf(num, den), w)
    assert np.allclose(b.magnitude, ref.magnitude, rtol=1e-10)
    # the same phase modulo 360°
    d = np.mod(b.phase - np.degrees(ref.phase) + 180, 360) - 180
    assert np.allclose(d, 0, atol=1e-8)
    assert np.allclose(b.magnitude_db, 20 * np.log10(ref.magnitude))
    assert (b.wrapped_phase > -180).all() and (b.wrapped_phase <= 180).all()


def test_phase_is_anchored_on_the_certified_value():
    b = symstab.bode("4 exp(-5 s)/(s + 1)^3")
    m = b.margins
    wc = m.gain_crossovers[0]
    k = int(np.argmin(np.abs(b.omega - wc)))
    # the certified unwrapped phase at the crossover is −326.03° − 180°; the curve there
    assert abs(b.phase[k] - (m.unwrapped_phase_margins[0] - 180)) < 2
    assert abs(b.magnitude[k] - 1) < 0.02
    # the delay lowers the phase by ωτ and leaves the magnitude
    free = symstab.bode("4/(s + 1)^3", omega=b.omega)
    assert np.allclose(free.magnitude, b.magnitude)
    assert np.allclose(free.phase - b.phase, np.degrees(5 * b.omega), atol=1e-6)


def test_discrete_loop_runs_to_the_nyquist_frequency():
    b = symstab.bode("(z + 0.5)/(z^2 - 0.5 z + 0.1)", dt=0.1, points=200)
    assert len(b.omega) == 200 and b.omega[-1] < np.pi / 0.1
    ref = control.frequency_response(control.tf([1, 0.5], [1, -0.5, 0.1], 0.1), b.omega)
    assert np.allclose(b.magnitude, ref.magnitude, rtol=1e-10)


def test_to_numpy_and_figure():
    b = symstab.bode("1/(s (s + 1) (s + 2))", points=100)
    a = b.to_numpy()
    assert a.dtype.names == ("omega", "magnitude", "phase") and len(a) == 100
    assert np.array_equal(a["phase"], b.phase)
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    gax, pax = b.plot()
    x, y = gax.lines[0].get_data()
    assert np.array_equal(x, b.omega) and np.allclose(y, b.magnitude_db)
    assert any(abs(line.get_ydata()[0] + 180) < 1e-9 for line in pax.lines[1:])
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.mark.parametrize("omega", ["1, 2", [], [[1, 2]], [1, -2], [1, np.inf], [0.0],
                                   {"a": 1}, np.ones(1_000_001), [1e308], [1e-200]])
def test_bad_frequencies(omega):
    with pytest.raises(InputError, match="omega"):
        symstab.bode("1/(s + 1)", omega=omega)


def test_bad_points():
    with pytest.raises(InputError, match="points"):
        symstab.bode("1/(s + 1)", points=1)


def test_to_numpy_of_results_that_hold_numbers():
    r = symstab.delay_intervals("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s",
                                tau_max=14)
    a = r.to_numpy()
    assert [float(c) for c in r.crossings] == a["tau"].tolist()
    assert set(a["direction"].tolist()) <= {-1, 1}
    assert np.allclose(a["omega"], [float(c.omega) for c in r.crossings])

    loc = symstab.root_locus("(s + 3)/(s (s - 1)(s + 6))")
    a = loc.to_numpy()
    assert len(a) == len(loc.crossings) + len(loc.breakaways)
    for rec, (k, w) in zip(a[a["kind"] == "crossing"], loc.crossings, strict=True):
        assert rec["gain"] == pytest.approx(float(k)) and rec["point"].imag == \
            pytest.approx(float(w))

    pid = symstab.pid_region("1/(s^2 + 3 s + 2)", kp=[0, 1], kind="PI")
    a = pid.to_numpy()
    assert a.dtype.names == ("kp", "lo", "hi") and len(a) == sum(
        len(s.intervals) for s in pid.slices)

    reg = symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"), bounds=((0, 4), (0, 4)))
    a = reg.to_numpy()
    assert len(a) == len(reg.cells)
    for rec, cell in zip(a, reg.cells, strict=True):
        assert rec["stable"] == cell.stable and rec["right"] == cell.right
        assert reg.stable_at(*rec["sample"]) == cell.stable
