"""Figures fit to print: mathtext labels, integer ticks for counts, styles passed to the
lines, both Bode axes, a root map, −1 visible next to axis poles."""

import numpy as np
import pytest

import symstab

matplotlib = pytest.importorskip("matplotlib")
from matplotlib.figure import Figure  # noqa: E402


def ax():
    return Figure().add_subplot()


def test_mathtext_labels_and_titles_from_latex():
    a = symstab.mikhailov("s^3 + 2s^2 + 3s + 1").plot(ax=ax())
    assert a.get_xlabel().startswith("$") and "$" in a.get_title()
    assert all("omega" not in t.get_text() for t in a.get_legend().get_texts())
    b = symstab.delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=6).plot(ax=ax())
    assert b.get_xlabel() == r"$\tau$" and "**" not in b.get_title()


def test_count_axes_have_integer_ticks():
    a = symstab.delay_intervals("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s",
                                tau_max=14).plot(ax=ax())
    ticks = [t for t in a.get_yticks() if a.get_ylim()[0] <= t <= a.get_ylim()[1]]
    assert ticks and all(float(t).is_integer() for t in ticks)


def test_styles_go_to_the_lines_and_two_loops_share_a_diagram():
    a = ax()
    symstab.nyquist("4/(s+1)^3").plot(ax=a, color="C3", label="K = 4", linestyle="-.")
    symstab.nyquist("2/(s+1)^3").plot(ax=a, color="C4", label="K = 2")
    labels = [t.get_text() for t in a.get_legend().get_texts()]
    assert "K = 4" in labels and "K = 2" in labels
    assert any(line.get_linestyle() == "-." for line in a.get_lines())
    assert a.get_legend().get_bbox_to_anchor().x0 > a.bbox.x1 - 1  # beside the data


def test_bode_returns_both_axes_and_discrete_loops_end_at_pi_over_h():
    axes = symstab.margins("4/(s+1)^3").plot(ax=ax())
    assert axes.gain is not axes.phase and "dB" in axes.gain.get_ylabel()
    d = symstab.margins("0.2/(z - 1)", dt=0.1).plot(ax=ax())
    assert max(d.gain.get_lines()[0].get_xdata()) < np.pi / 0.1


def _minus_one(a):
    return next(line for line in a.get_lines() if line.get_marker() == "x")


def test_nyquist_near_axis_poles_is_linear_inside_and_closed_at_infinity():
    r = symstab.nyquist("(s + 0.5)/((s^2 + 1)(s + 2))")
    a = r.plot(ax=ax())
    m = _minus_one(a)
    assert (m.get_xdata()[0], m.get_ydata()[0]) == (-1.0, 0)  # −1 drawn at −1
    x0, x1 = a.get_xlim()
    assert x0 < -1 < x1 and (x1 - x0) < 100
    text = " ".join(t.get_text() for t in a.texts)
    R = float(text.split("|W| = ")[1].split()[0])
    assert all(abs(t) <= R + 1e-9 for t in a.get_xticks())  # no tick on compressed ground
    dashed = [line for line in a.get_lines() if line.get_linestyle() == "--"]
    radii = [np.nanmax(np.abs(line.get_xdata() + 1j * line.get_ydata())) for line in dashed]
    assert any(rr == pytest.approx(2 * R * 0.985, rel=1e-6) for rr in radii)  # the arcs
    # the arc of a simple pole sweeps 180°: its ends are opposite
    arc = next(line for line, rr in zip(dashed, radii, strict=True)
               if rr == pytest.approx(2 * R * 0.985, rel=1e-6))
    ends = arc.get_xdata()[[0, -1]] + 1j * arc.get_ydata()[[0, -1]]
    assert abs(ends[0] + ends[1]) < 1e-6 * R
    assert any(p.arrowprops for p in a.texts if hasattr(p, "arrowprops") and p.arrowprops)


def test_nyquist_double_integrator_arc_is_a_full_turn_and_overrides_work():
    r = symstab.nyquist("(s + 0.1)/(s^2 (s + 1))")
    a = r.plot(ax=ax())
    dashed = [line for line in a.get_lines() if line.get_linestyle() == "--"]
    arcs = [line for line in dashed
            if np.ptp(np.abs(line.get_xdata() + 1j * line.get_ydata())) < 1e-9]
    z = arcs[0].get_xdata() + 1j * arcs[0].get_ydata()
    turn = np.sum(np.angle(z[1:] / z[:-1]))
    # clockwise, 2 × 180° (from the drawn end at the lowest ω sampled to its mirror)
    assert turn == pytest.approx(-2 * np.pi, abs=0.05)
    plain = r.plot(ax=ax(), compress=False, xlim=(-3, 1), ylim=(-2, 2))
    assert plain.get_xlim() == (-3, 1)
    assert not any("compressed" in t.get_text() for t in plain.texts)
    assert (_minus_one(plain).get_xdata()[0]) == -1.0


def test_roots_map():
    a = symstab.roots("s + exp(-s)", count=4).plot(ax=ax())
    assert "verified" in " ".join(t.get_text() for t in a.get_legend().get_texts())


def test_bode_has_two_panels_the_reference_and_the_margin_bars():
    a = symstab.margins("4/(s+1)^3").plot()
    assert a.gain.figure is a.phase.figure
    assert a.gain.get_position().y0 > a.phase.get_position().y0  # magnitude above phase
    refs = [line.get_ydata() for line in a.phase.get_lines() if len(line.get_ydata()) == 2]
    assert any(np.allclose(y, -180) for y in refs)  # the −180° line
    labels = [t.get_text() for t in a.gain.get_legend().get_texts()] + \
        [t.get_text() for t in a.phase.get_legend().get_texts()]
    assert any("gain margin 6.02 dB" in t for t in labels)
    assert any("phase margin 27.1" in t for t in labels)
    bar = next(line for line in a.phase.get_lines() if line.get_color() == "C2"
               and len(line.get_xdata()) == 2)
    lo, hi = sorted(bar.get_ydata())
    assert hi - lo == pytest.approx(27.14, abs=0.2) and lo == pytest.approx(-180, abs=1e-6)
    assert a.gain.title.get_fontsize() >= 8 and "Pm = 27.1" in a.gain.get_title()
    ticks = np.diff(a.phase.get_yticks())
    assert np.allclose(ticks, ticks[0]) and ticks[0] in (45, 90)
    d = symstab.margins("0.2/(z - 1)", dt=0.1).plot()
    assert any(np.allclose(line.get_xdata(), np.pi / 0.1) for line in d.gain.get_lines()
               if len(line.get_xdata()) == 2)  # the Nyquist frequency marked
