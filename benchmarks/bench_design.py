"""Benchmarks for robust stability and design (issue 15), side by side, ratios printed.

Run:  python benchmarks/bench_design.py [--quick]

1. Kharitonov for a degree-6 interval polynomial (exact, four vertices) against the
   sampling a user would otherwise do: 200 random members through numpy.roots (which
   proves nothing about the members not drawn).
2. One PID slice of a degree-4 plant (exact polygons) against a 100 × 100 grid of
   numpy.roots verdicts over the same window (a picture, no certificate).
3. One PID slice of a plant with a delay (certified counts) against a Padé grid.
4. A degree-8 root locus with exact events against python-control's root_locus_map
   (numeric branches, no events), when python-control is installed.
"""

from __future__ import annotations

import argparse

import numpy as np
from bench_periodic import best  # the scripts' one timer (best of `repeat`)

import symstab


def kharitonov(quick: bool) -> None:
    print("## Kharitonov, degree 6 (goal 20 ms)")
    box = [(1, 1), (6, 7), (15, 16), (20, 21), (15, 16), (6, 7), (1, 2)]
    r = symstab.robust(box)
    t = best(lambda: symstab.robust(box), 5 if quick else 20)
    rng = np.random.default_rng(0)

    def sample():
        for _ in range(200):
            c = [rng.uniform(lo, hi) for lo, hi in box]
            np.all(np.roots(c).real < 0)
    t_np = best(sample, 3 if quick else 10)
    print(f"verdict {r.verdict}: symstab.robust {1e3 * t:.2f} ms; 200 numpy.roots members "
          f"{1e3 * t_np:.2f} ms (ratio {t_np / t:.2f})")


PLANT4 = "(s^2 - 2 s + 5)/(s^4 + 6 s^3 + 13 s^2 + 12 s + 4)"


def grid_verdicts(num, den, ki, kd, kp: float = 1.0) -> None:
    """The grid a user would otherwise draw: numpy.roots of s·D + (kd s² + kp s + ki)·N at
    every (ki, kd) (uncertified)."""
    for x in ki:
        for y in kd:
            delta = np.polyadd(np.polymul([1, 0], den), np.polymul([y, kp, x], num))
            np.all(np.roots(delta).real < 0)


def pid(quick: bool) -> None:
    print("## One PID slice, degree-4 plant with RHP zeros (goal 0.5 s)")
    r = symstab.pid_region(PLANT4, kp=1)
    t = best(lambda: symstab.pid_region(PLANT4, kp=1), 3 if quick else 10)
    (a, b), (c, d) = r.window
    ki = np.linspace(float(a), float(b), 100)
    kd = np.linspace(float(c), float(d), 100)
    num = np.array([1.0, -2.0, 5.0])
    den = np.array([1.0, 6.0, 13.0, 12.0, 4.0])
    t_grid = best(lambda: grid_verdicts(num, den, ki, kd), 1 if quick else 3)
    n = len(r.slices[0].polygons)
    print(f"{n} exact polygon(s): symstab {1e3 * t:.1f} ms; 100 x 100 numpy.roots grid "
          f"{1e3 * t_grid:.1f} ms (ratio {t_grid / t:.1f})")
    t_range = best(lambda: symstab.pid_region(PLANT4, kp=1).kp_range, 1 if quick else 3)
    print(f"kp range {', '.join(str(k) for k in r.kp_range)}: {1e3 * t_range:.0f} ms")


def pid_delay(quick: bool) -> None:
    print("## One PID slice of a plant with a delay, e^(-s)/(s^2 + 3 s + 2)")
    plant, bounds = "exp(-s)/(s^2 + 3 s + 2)", {"ki": (-1, 3), "kd": (-2, 2)}
    r = symstab.pid_region(plant, kp=1, bounds=bounds)
    t = best(lambda: symstab.pid_region(plant, kp=1, bounds=bounds), 2 if quick else 5)
    # what a user would do otherwise: a Pade approximation and numpy.roots on a grid
    num_p, den_p = np.array([1.0, -6.0, 12.0]), np.array([1.0, 6.0, 12.0])  # Pade (2,2)
    ki = np.linspace(-1, 3, 60)
    kd = np.linspace(-2, 2, 60)
    den = np.polymul([1.0, 3.0, 2.0], den_p)
    t_grid = best(lambda: grid_verdicts(num_p, den, ki, kd), 1 if quick else 3)
    print(f"{len(r.slices[0].lines)} lines, {len(r.slices[0].polygons)} polygon, every cell "
          f"by a certified quasi-polynomial count: symstab {1e3 * t:.0f} ms; a 60 x 60 grid "
          f"of Pade(2,2) + numpy.roots verdicts (uncertified, approximate) {1e3 * t_grid:.0f} ms "
          f"(ratio {t_grid / t:.1f})")


LOOP8 = "(s + 1) (s + 3)/(s (s + 2) (s + 4) (s + 5) (s^2 + 2 s + 5) (s^2 + s + 8))"


def locus(quick: bool) -> None:
    print("## Root locus with exact events, degree 8 (goal 1 s)")
    r = symstab.root_locus(LOOP8)
    t = best(lambda: symstab.root_locus(LOOP8), 2 if quick else 5)
    print(f"{len(r.crossings)} crossings, {len(r.breakaways)} breakaway points, stable for "
          f"K in {r.stable}: symstab {1e3 * t:.0f} ms")
    try:
        import control
    except ImportError:
        print("python-control not installed: no comparison")
        return
    tf = r.loop.to_control() if hasattr(r.loop, "to_control") else None
    if tf is None:
        num = [float(v) for v in r.loop.num]
        den = [float(v) for v in r.loop.den]
        tf = control.tf(num, den)
    fn = getattr(control, "root_locus_map", None)
    if fn is None:
        print("python-control without root_locus_map: no comparison")
        return
    t_c = best(lambda: fn(tf), 2 if quick else 5)
    print(f"python-control root_locus_map (numeric branches, no events) {1e3 * t_c:.0f} ms "
          f"(ratio {t_c / t:.2f})")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    kharitonov(args.quick)
    pid(args.quick)
    pid_delay(args.quick)
    locus(args.quick)
