"""Benchmarks for periodic systems, side by side, ratios printed.

Run:  python benchmarks/bench_periodic.py [--quick]

* 2×2 Mathieu monodromy matrix y'' + (a − 2q cos 2t)y = 0 over [0, π] to 1e-12: symstab's
  Chebyshev collocation against scipy's DOP853 at rtol 1e-12 (solve_ivp, what a user
  would write), the paper's RK4, and mpmath at 30 digits as the reference — time and
  relative error.  Goal: ≤ 5 ms.
* the Floquet verdict with the certified winding, and the P12 dichotomy, against a bare
  numpy eigenvalue call;
* a 200 × 200 Mathieu chart (a ∈ [−2, 20], q ∈ [0, 10]) in this process, through a
  2-process pool and through a dask LocalCluster with two workers.  Goal: < 60 s on 2
  cores;
* semi-discretisation of y' = −y(t − 1) (the error against e^{2π W_0(−1)}).
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import sympy as sp

import symstab
from symstab.numeric.monodromy import monodromy_matrix
from symstab.periodic.charts import criterion


def mathieu(a: float, q: float):
    def A(t):
        return np.array([[0.0, 1.0], [-(a - 2 * q * np.cos(2 * t)), 0.0]])

    def batch(ts):
        out = np.zeros((len(ts), 2, 2))
        out[:, 0, 1] = 1.0
        out[:, 1, 0] = -(a - 2 * q * np.cos(2 * ts))
        return out

    A.batch = batch
    return A


def best(f, repeat: int = 7) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def dop853(A, T: float, rtol: float) -> np.ndarray:
    from scipy.integrate import solve_ivp

    sol = solve_ivp(lambda t, y: (A(t) @ y.reshape(2, 2)).ravel(), (0.0, T),
                    np.eye(2).ravel(), method="DOP853", rtol=rtol, atol=rtol * 1e-3)
    return sol.y[:, -1].reshape(2, 2)


def monodromy_table(quick: bool) -> None:
    print("\n2×2 Mathieu monodromy over [0, π], a = 2 (relative max-entry error vs mpmath 30 "
          "digits)")
    print(f"{'q':>4} | {'collocation':>20} | {'DOP853 rtol 1e-12':>22} | {'RK4 2000 steps':>20}"
          f" | ratio DOP853/colloc")
    t = sp.Symbol("t")
    for q in (1.0, 5.0, 20.0):
        A = mathieu(2.0, q)
        ref = symstab.monodromy(sp.Matrix([[0, 1], [-(2 - 2 * sp.Float(q) * sp.cos(2 * t)),
                                                     0]]), t, sp.pi, dps=30).matrix
        scale = np.max(np.abs(ref))
        Xc, _ = monodromy_matrix(A, np.pi, 2)
        tc = best(lambda A=A: monodromy_matrix(A, np.pi, 2))
        Xd = dop853(A, np.pi, 1e-12)
        td = best(lambda A=A: dop853(A, np.pi, 1e-12), 3)
        Xr, _ = monodromy_matrix(A, np.pi, 2, method="rk4", steps=1000)
        tr = best(lambda A=A: monodromy_matrix(A, np.pi, 2, method="rk4", steps=1000), 3)
        ec, ed, er = (np.max(np.abs(X - ref)) / scale for X in (Xc, Xd, Xr))
        print(f"{q:4.0f} | {tc * 1e3:6.2f} ms  {ec:8.1e} | {td * 1e3:7.2f} ms  {ed:9.1e} | "
              f"{tr * 1e3:6.1f} ms  {er:8.1e} | {td / tc:5.1f}×")


def verdict_table() -> None:
    print("\nFloquet verdict and margin (damped Mathieu a = 2, q = 0.2, 2μ = 0.2)")
    A = mathieu(2.0, 0.2)

    def damped(t):
        M = A(t)
        M[1, 1] = -0.2
        return M

    M = symstab.monodromy(damped, T=np.pi)
    t_eig = best(lambda: np.linalg.eigvals(M.matrix), 50)
    t_f = best(lambda: symstab.floquet(M), 20)
    t_fw = best(lambda: symstab.floquet(M, winding=False), 20)
    F = symstab.floquet(M)
    t_m = best(lambda: symstab.stability_margin(F), 5)
    print(f"numpy eigvals {t_eig * 1e6:.0f} µs | floquet (perturbation estimates) "
          f"{t_fw * 1e3:.2f} ms | + certified winding {t_f * 1e3:.2f} ms | "
          f"stability_margin (dichotomy, {symstab.stability_margin(F).counts} certified "
          f"counts) {t_m * 1e3:.0f} ms")
    from symstab.paper import fig4_system

    A7, t, _ = fig4_system()
    F7 = symstab.floquet(A7, t, 2 * sp.pi)
    t7 = best(lambda: symstab.floquet(F7.monodromy), 5)
    m7 = best(lambda: symstab.stability_margin(F7), 3)
    print(f"7th-order Fig. 4 system: floquet with winding {t7 * 1e3:.1f} ms, margin "
          f"{m7 * 1e3:.0f} ms")


def chart_table(quick: bool) -> None:
    n = 60 if quick else 200
    print(f"\nMathieu chart {n}×{n} (a ∈ [−2, 20], q ∈ [0, 10]), verdicts with the exact "
          f"∫ tr A = 0")
    f = criterion("s^2 + a - 2 q cos(2t)", "a", "q", period="pi")
    p1, p2 = ("a", -2, 20, n), ("q", 0, 10, n)
    t0 = time.perf_counter()
    serial = symstab.chart(f, p1, p2, progress=False)
    ts = time.perf_counter() - t0
    t0 = time.perf_counter()
    with ProcessPoolExecutor(2) as pool:
        pooled = symstab.chart(f, p1, p2, executor=pool, progress=False)
    tp = time.perf_counter() - t0
    line = (f"serial {ts:.1f} s ({ts / n / n * 1e3:.2f} ms/point) | process pool (2) "
            f"{tp:.1f} s ({ts / tp:.2f}×)")
    try:
        from distributed import Client, LocalCluster

        t0 = time.perf_counter()
        with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as c, \
                Client(c) as client:
            dasked = symstab.chart(f, p1, p2, executor=client.get_executor(),
                                   progress=False)
        td = time.perf_counter() - t0
        same = np.allclose(dasked.values, serial.values, rtol=1e-10, equal_nan=True)
        line += f" | dask LocalCluster (2) {td:.1f} s incl. start-up (same: {same})"
    except ImportError:
        line += " | dask not installed"
    print(line)
    codes = serial.verdicts
    print(f"cells: {int((codes == 1).sum())} marginally stable, {int((codes == 2).sum())} "
          f"unstable, {serial.undecided} undecided; pool identical: "
          f"{np.array_equal(pooled.values, serial.values, equal_nan=True)}")


def semidiscretisation_table() -> None:
    import mpmath

    lam = complex(mpmath.lambertw(-1))
    exact = np.exp(2 * np.pi * lam.real)
    print("\nsemi-discretisation of y' = −y(t − 1) over T = 2π (spectral radius vs "
          "e^{2π Re W_0(−1)})")
    for steps in (50, 100, 200, 400):
        t = best(lambda s=steps: symstab.delay_floquet("s + exp(-s tau)", 1, var="s",
                                                       steps=s), 2)
        d = symstab.delay_floquet("s + exp(-s tau)", 1, var="s", steps=steps)
        print(f"steps {steps:4d}: {t * 1e3:7.1f} ms, error {abs(d.spectral_radius - exact):.1e}"
              f", estimate {d.error:.1e}")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    monodromy_table(args.quick)
    verdict_table()
    semidiscretisation_table()
    chart_table(args.quick)


if __name__ == "__main__":
    main()
