"""Benchmarks for the systems users bring (issue 13), side by side, ratios printed.

Run:  python benchmarks/bench_systems.py [--quick]

1. A 3×3 MIMO loop of total degree 12: the generalized Nyquist verdict (exact) against
   python-control on the same state-space loop (``feedback`` and numpy ``poles``,
   uncertified).
2. Discrete time: the Bistritz table of degree 10 in two parameters; Schur counts of
   random integer polynomials of degree 40 (exact, through the bilinear map) against numpy
   roots and python-flint's certified root isolation.
3. Discrete margins against python-control's ``stability_margins``.
"""

from __future__ import annotations

import argparse
import random
import warnings

import numpy as np
from bench_periodic import best  # the scripts' one timer (best of `repeat`)

import symstab

MIMO = ("4/(s+1)^3, 1/((s+2)(s+3)), 0; 0.5/(s+1), 2/(s^2+s+1), 1/(s+4); "
        "0, 1/((s+5)(s+6)), 3/(s^2+2 s+2)")


def mimo(quick: bool) -> None:
    print("## 3x3 MIMO loop, total degree 12")
    r = symstab.nyquist(MIMO)
    print(f"open-loop poles degree {r.open_loop_poles.degree}, closed loop degree "
          f"{r.closed_loop.degree}: P = {r.open_loop_right}, Z = {r.closed_loop_right}")
    t_str = best(lambda: symstab.nyquist(MIMO), 3 if quick else 7)
    L = symstab.input.readers.as_transfer_matrix(MIMO)
    t_mat = best(lambda: symstab.nyquist(L), 3 if quick else 7)
    print(f"symstab.nyquist: {1e3 * t_str:.1f} ms from the string, {1e3 * t_mat:.1f} ms from a "
          "TransferMatrix (goal 50 ms)")
    rng = np.random.default_rng(1)
    A = np.diag(-rng.uniform(0.5, 5, 12)) + np.diag(rng.uniform(0, 1, 11), 1)
    B = rng.integers(-2, 3, (12, 3)).astype(float)
    C = rng.integers(-2, 3, (3, 12)).astype(float)
    D = np.zeros((3, 3))
    S = symstab.StateSpace(A, B, C, D)
    t_ss = best(lambda: symstab.nyquist(S), 3 if quick else 7)
    try:
        import control
    except ImportError:  # pragma: no cover
        print("python-control not installed")
        return
    sys = control.ss(A, B, C, D)
    t_pc = best(lambda: np.sum(control.feedback(sys, np.eye(3)).poles().real > 0),
                3 if quick else 7)
    print(f"state space, 12 states: symstab {1e3 * t_ss:.1f} ms (exact: the floats as binary "
          f"rationals), python-control feedback + poles {1e3 * t_pc:.2f} ms (numpy, "
          f"uncertified): ratio {t_ss / t_pc:.0f}x")


def discrete(quick: bool) -> None:
    print("\n## Discrete time")
    f = ("z^10 + a z^9 + 0.3 z^8 + b z^7 + 0.1 z^6 + 0.05 z^5 + 0.02 z^4 + 0.01 z^3 "
         "+ 0.005 z^2 + 0.002 z + 0.001")
    symstab.jury("z^2 + a z + b", "z")
    t = best(lambda: symstab.jury(f, "z"), 2 if quick else 5)
    print(f"jury, degree 10 in two parameters: {t:.3f} s (goal 0.5 s)")
    rng = random.Random(3)
    polys = [[rng.randint(-20, 20) or 1 for _ in range(41)] for _ in range(10 if quick else 40)]
    t_s = best(lambda: [symstab.inertia(p, "z", sense="discrete") for p in polys], 1)
    t_n = best(lambda: [np.sum(np.abs(np.roots(p)) < 1) for p in polys], 3)
    wrong = 0
    for p in polys:
        exact = symstab.inertia(p, "z", sense="discrete").inside
        wrong += int(np.sum(np.abs(np.roots(p)) < 1)) != exact
    k = len(polys)
    line = (f"Schur counts, degree 40, {k} polynomials: symstab {1e3 * t_s / k:.1f}"
            f" ms each (exact), numpy roots {1e3 * t_n / k:.2f} ms each "
            f"(disagrees on {wrong})")
    try:
        import flint

        t_f = best(lambda: [flint.fmpz_poly(p[::-1]).complex_roots() for p in polys], 1)
        line += f", flint root isolation {1e3 * t_f / len(polys):.1f} ms each"
    except ImportError:  # pragma: no cover
        pass
    print(line)
    try:
        import control
    except ImportError:  # pragma: no cover
        return
    loops = [([1, 0.5], [1, -1.2, 0.35], 0.05), ([0.05, 0.04], [1, -1.6, 0.64], 0.01),
             ([0.5, 0.1], [1, -1.5, 0.7], 0.2)]
    print("\n## Discrete margins (gain margin, phase margin, time)")
    for num, den, h in loops:
        sys = control.tf(num, den, h)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            gm, pm = control.stability_margins(sys)[:2]
            t_pc = best(lambda sys=sys: control.stability_margins(sys), 5)
        m = symstab.margins(sys)
        t_s = best(lambda sys=sys: symstab.margins(sys), 3)
        print(f"{num}/{den}, h = {h}: python-control gm {gm:.10g} pm {pm:.8g} "
              f"({1e3 * t_pc:.1f} ms); symstab gm {m.gain_margin:.10g} pm {m.phase_margin:.8g} "
              f"({1e3 * t_s:.1f} ms, exact crossovers; delay margin "
              f"{m.delay_margin_samples:.6g} samples)")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    mimo(args.quick)
    discrete(args.quick)


if __name__ == "__main__":
    main()
