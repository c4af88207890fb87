"""Benchmarks for delay equations, side by side, ratios printed.

Run:  python benchmarks/bench_delay.py [--quick]

Random retarded quasi-polynomials of degree ≤ 5 with one to three delays:
* the certified Mikhailov count (engine on [0, Ω] + exact tail) — goal ≤ 50 ms each;
* counting eigenvalues with Re > 0 of a Chebyshev collocation of the delay equation
  (numpy, N = 40 per delay interval): how often it disagrees, and its time;
* the paper's ODE (3) integrated with mpmath over ω ∈ [0, W] with W large instead of
  the exact tail (on a few systems: it is slow), and the ε cut-off (P8);
* neutral equations (a delayed top derivative): the τ-intervals and a PID slice of a
  relative-degree-1 plant against the collocation sweep a user would otherwise run;
* conditions in parameters: the margin of a neutral equation with incommensurate delays,
  the (K, τ) plane with a second fixed delay and the delay-independent plane, against
  the collocation (or numpy root) grids a user would otherwise run.
"""

from __future__ import annotations

import argparse
import random
import time
from fractions import Fraction

import numpy as np
import sympy as sp

import symstab
from symstab.errors import PrecisionError
from symstab.numeric.spectral import spectral_roots


def random_quasi(rng: random.Random):
    n = rng.randint(1, 5)
    p0 = [1] + [round(rng.uniform(0.2, 6), 2) for _ in range(n)]
    terms = [(0, p0)]
    taus = sorted({round(rng.uniform(0.1, 5), 2) for _ in range(rng.randint(1, 3))})
    for tau in taus:
        k = rng.randint(0, n - 1)
        terms.append((tau, [round(rng.uniform(-2, 2), 2) for _ in range(k + 1)]))
    return terms


def expression(terms) -> str:
    parts = []
    for tau, c in terms:
        n = len(c) - 1
        poly = " + ".join(f"({a})*s^{n - k}" for k, a in enumerate(c))
        parts.append(f"({poly})" + (f"*exp(-{tau}*s)" if tau else ""))
    return " + ".join(parts)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    rng = random.Random(5)
    count = 40 if args.quick else 200
    systems = [random_quasi(rng) for _ in range(count)]
    symstab.mikhailov(expression(systems[0]), "s")  # warm-up: imports and caches
    t_cert = t_spec = t_parse = 0.0
    worst = 0.0
    disagree = 0
    done = 0
    for terms in systems:
        t0 = time.perf_counter()
        q = symstab.as_quasi_polynomial(expression(terms), "s")
        t_parse += time.perf_counter() - t0
        t0 = time.perf_counter()
        try:
            r = symstab.mikhailov(q)
        except PrecisionError:
            continue
        dt = time.perf_counter() - t0
        t_cert += dt
        worst = max(worst, dt)
        done += 1
        t0 = time.perf_counter()
        ev = spectral_roots([(float(t), [float(a) for a in c]) for t, c in terms], N=40)
        t_spec += time.perf_counter() - t0
        disagree += int(np.sum(ev.real > 0)) != r.right
    print("## Right-half-plane counts of random retarded quasi-polynomials "
          "(degree <= 5, 1-3 delays)")
    print(f"systems: {done}; parsing the strings (sympy): {1e3 * t_parse / done:.2f} ms mean")
    print(f"certified Mikhailov count: {1e3 * t_cert / done:.2f} ms mean, "
          f"{1e3 * worst:.1f} ms worst (goal 50 ms)")
    print(f"Chebyshev collocation, N = 40: {1e3 * t_spec / done:.2f} ms mean, "
          f"disagrees on {disagree} of {done} (uncertified)")
    # the paper's ways on a few systems
    print("\n## The paper's ways on the first systems (ODE (3) to W = 40 without a tail; "
          "epsilon cut-off at t = 1 - 1e-3)")
    print(f"{'system':>6} {'certified':>10} {'ODE m(W)':>10} {'ODE s':>7} {'epsilon':>9}")
    for i, terms in enumerate(systems[: 3 if args.quick else 6]):
        f = expression(terms)
        r = symstab.mikhailov(f, "s")
        q = symstab.as_quasi_polynomial(f, "s")
        from symstab.frequency.hodograph import _quasi_ode

        P0 = [Fraction(str(c)) for c in q.terms[0][1]]
        delayed = [([Fraction(str(c)) for c in cs], Fraction(str(t))) for t, cs in q.terms[1:]]
        t0 = time.perf_counter()
        m_ode = _quasi_ode(P0, delayed, Fraction(40), 15)
        t_ode = time.perf_counter() - t0
        try:
            eps = symstab.mikhailov(f, "s", method="epsilon").turns
        except PrecisionError:
            eps = "declined"
        print(f"{i:>6} {r.turns:>10} {m_ode:>10.3f} {t_ode:>7.2f} {eps!s:>9}")
    print("(m(W) is not an integer: without the exact tail the increment past W is missing; "
          "the paper reads off the nearest integer)")


def _commensurate(rng: random.Random) -> tuple[str, list]:
    """Degree 4, delays tau and 2 tau (K = 2), stable at tau = 0."""
    while True:
        p0 = [1] + [rng.randint(1, 9) for _ in range(4)]
        p1 = [rng.randint(-3, 3) for _ in range(3)]
        p2 = [rng.randint(-3, 3) for _ in range(2)]
        f = (f"{poly(p0)} + ({poly(p1)}) exp(-s tau) + ({poly(p2)}) exp(-2 s tau)")
        try:
            symstab.delay_intervals(f, "tau", "s", tau_max=1, check=False)
        except symstab.SymstabError:
            continue
        if symstab.inertia(poly(np.add(p0, [0, 0] + list(np.add(p1, [0] + p2)))),
                           "s").right == 0:
            return f, [p0, p1, p2]


def poly(c) -> str:
    n = len(c) - 1
    return " + ".join(f"({int(a)}) s^{n - k}" for k, a in enumerate(c))


def delays_at_full_width(quick: bool) -> None:
    rng = random.Random(11)
    print("\n## Commensurate delays: degree 4, delays tau and 2 tau, tau_max = 10")
    print(f"{'system':>6} {'symstab s':>10} {'intervals':>9} {'sweep 400 s':>12} {'ratio':>7}")
    worst = 0.0
    for i in range(3 if quick else 8):
        f, (p0, p1, p2) = _commensurate(rng)
        t0 = time.perf_counter()
        r = symstab.delay_intervals(f, "tau", "s", tau_max=10)
        dt = time.perf_counter() - t0
        worst = max(worst, dt)
        t0 = time.perf_counter()
        for tau in np.linspace(0.0125, 10, 400):  # what a user would do: a sweep
            spectral_roots([(0.0, p0), (tau, p1), (2 * tau, p2)], N=40)
        ds = time.perf_counter() - t0
        print(f"{i:>6} {dt:>10.3f} {len(r.intervals):>9} {ds:>12.3f} {ds / dt:>7.1f}")
    print(f"worst {worst:.3f} s (goal < 1 s); the sweep resolves nothing finer than 0.025 "
          "and certifies nothing")
    print("\n## Two independent delays: degree 3 in [0, 10]^2")
    f = "s^3 + 2 s^2 + 3 s + 1 + (0.5 s + 0.8) exp(-s tau1) + 0.7 exp(-s tau2)"
    for res in (150, 300):
        t0 = time.perf_counter()
        r = symstab.delay_region(f, bounds=((0, 10), (0, 10)), var="s", resolution=res)
        dt = time.perf_counter() - t0
        print(f"delay_region, {res}^2 grid: {dt:.2f} s, {len(r.cells)} cells, "
              f"{len(r.curves)} curve copies (goal < 10 s)")
    f2 = "s^2 + s + 2 + exp(-s tau1) + exp(-s tau2)"
    t0 = time.perf_counter()
    r = symstab.delay_region(f2, bounds=((0, 10), (0, 10)), var="s")
    dt = time.perf_counter() - t0
    print(f"delay_region of {f2}, 300^2 grid: {dt:.2f} s, {len(r.cells)} cells")
    n = 20 if quick else 40
    t0 = time.perf_counter()
    for x in np.linspace(0.125, 9.875, n):
        for y in np.linspace(0.125, 9.875, n):
            spectral_roots([(0.0, [1, 1, 2]), (x, [1]), (y, [1])], N=40)
    ds = time.perf_counter() - t0
    print(f"collocation chart {n}x{n} (uncertified, grid spacing {9.75 / (n - 1):.2f}): "
          f"{ds:.2f} s — {ds / dt:.1f}x the certified cells")


def neutral(quick: bool) -> None:
    """Neutral equations: delay_intervals with every interval certified (check='all')
    against a 400-point collocation sweep of τ (numpy, uncertified), and a PID slice of
    e^(-s)/(s + 1) (neutral: kd·s²·e^(-s) has the degree of s(s + 1)) against a grid of
    collocation verdicts over the same window."""
    print("\n## Neutral equations: tau-intervals (all certified) vs a 400-point collocation "
          "sweep")
    cases = [("s + 1 + 0.5 s exp(-s tau) + 2 exp(-s tau)", [1.0, 1.0], [0.5, 2.0]),
             ("s^2 + 0.1 s + 1 + (0.3 s^2 + 0.5) exp(-s tau)", [1.0, 0.1, 1.0],
              [0.3, 0.0, 0.5]),
             ("s^3 + 2 s^2 + 3 s + 1 + (0.6 s^3 + 0.4 s + 2) exp(-s tau)",
              [1.0, 2.0, 3.0, 1.0], [0.6, 0.0, 0.4, 2.0])]
    symstab.delay_intervals(cases[0][0], "tau", "s", tau_max=1)  # imports and caches
    for text, p0, p1 in cases[:2] if quick else cases:
        t0 = time.perf_counter()
        r = symstab.delay_intervals(text, "tau", "s", tau_max=20, check="all")
        dt = time.perf_counter() - t0
        t0 = time.perf_counter()
        for tau in np.linspace(0.05, 20, 400):
            spectral_roots([(0.0, p0), (tau, p1)], N=40)
        ds = time.perf_counter() - t0
        print(f"{text}: {dt:.3f} s, {len(r.intervals)} intervals, every count certified | "
              f"sweep {ds:.3f} s | sweep/symstab {ds / dt:.1f}x")
    window = {"ki": (-0.5, 2.0), "kd": (-0.9, 0.9)}
    t0 = time.perf_counter()
    symstab.pid_region("exp(-s)/(s + 1)", kp=0.5, bounds=window)
    dt = time.perf_counter() - t0
    n = 20 if quick else 40
    t0 = time.perf_counter()
    for ki in np.linspace(-0.5, 2.0, n):
        for kd in np.linspace(-0.9, 0.9, n):
            spectral_roots([(0.0, [1.0, 1.0, 0.0]), (1.0, [kd, 0.5, ki])], N=40)
    ds = time.perf_counter() - t0
    print(f"PID slice kp = 0.5 of e^(-s)/(s + 1) (exact polygon, certified cells): "
          f"{dt:.3f} s | collocation {n}x{n} grid {ds:.3f} s | grid/symstab {ds / dt:.1f}x")
    # commensurate delays beyond strong stability: D(z) = 1 - 1.5z + 0.9z², Σ|b| = 2.4
    text = "s + 1 + (-0.5 - 1.5 s) exp(-s tau) + 0.9 s exp(-2 s tau)"
    t0 = time.perf_counter()
    r = symstab.delay_intervals(text, "tau", "s", tau_max=20, check="all")
    dt = time.perf_counter() - t0
    t0 = time.perf_counter()
    for tau in np.linspace(0.05, 20, 400):
        spectral_roots([(0.0, [1.0, 1.0]), (tau, [-1.5, -0.5]), (2 * tau, [0.9, 0.0])], N=40)
    ds = time.perf_counter() - t0
    print(f"{text} (stable difference polynomial, not strongly stable): {dt:.3f} s, "
          f"{len(r.intervals)} intervals, every count certified | sweep {ds:.3f} s | "
          f"sweep/symstab {ds / dt:.1f}x")


def parameters(quick: bool) -> None:
    """Issue 25's last parts, each against what a user would otherwise compute."""
    print("\n## Conditions in parameters")
    # the spectral abscissa of neutral equations with incommensurate delays
    for text, terms in [
            ("s + 1 + 3/10 s exp(-s) + 1/5 s exp(-sqrt(2) s)",
             [(0.0, [1.0, 1.0]), (1.0, [0.3, 0.0]), (float(np.sqrt(2)), [0.2, 0.0])]),
            ("s - 1/10 + s exp(-s)/2 + s exp(-pi s)/4",
             [(0.0, [1.0, -0.1]), (1.0, [0.5, 0.0]), (float(np.pi), [0.25, 0.0])])]:
        t0 = time.perf_counter()
        m = symstab.stability_margin(text)
        dt = time.perf_counter() - t0
        t0 = time.perf_counter()
        ev = spectral_roots(terms, N=120)
        ds = time.perf_counter() - t0
        lo, hi = (float(x) for x in m.bracket)
        print(f"stability_margin of {text}: {dt:.3f} s, max Re in [{lo:.12f}, {hi:.12f}] | "
              f"collocation N = 120 {ds:.3f} s, rightmost {ev[0].real:.12f} (uncertified) | "
              f"symstab/collocation {dt / ds:.1f}x")
    # the (K, tau) plane with a second, fixed delay
    text = "s + 1 + 0.5 exp(-pi s) + K exp(-s tau)"
    t0 = time.perf_counter()
    r = symstab.region(text, "s", ("K", "tau"), bounds=((-3, 3), (0, 4)), resolution=300)
    dt = time.perf_counter() - t0
    n = 20 if quick else 40
    t0 = time.perf_counter()
    for K in np.linspace(-2.95, 2.95, n):
        for tau in np.linspace(0.05, 3.95, n):
            spectral_roots([(0.0, [1.0, 1.0]), (float(np.pi), [0.5]), (tau, [K])], N=40)
    ds = time.perf_counter() - t0
    print(f"(K, tau) plane of {text}, 300^2: {dt:.2f} s, {len(r.cells)} certified cells | "
          f"collocation {n}x{n} grid {ds:.2f} s | grid/symstab {ds / dt:.1f}x")
    # delay-independent stability in two parameters
    for text, box in [("s + a + b exp(-s tau)", ((-2, 2), (-2, 2))),
                      ("s^4 + a s^3 + 3 s^2 + b s + 1 + 0.2 exp(-s tau)", ((0, 4), (0, 4)))]:
        t0 = time.perf_counter()
        r = symstab.delay_independent(text, "s", param=("a", "b"), bounds=box)
        dt = time.perf_counter() - t0
        y, a, b = sp.symbols("y a b")
        Fc = [sp.lambdify((a, b), c) for c in sp.Poly(r.F, y).all_coeffs()]
        PQ = [sp.lambdify((a, b), c) for c in sp.Poly(r.P + r.Q, r.quasi.var).all_coeffs()]
        n = 60 if quick else 200
        t0 = time.perf_counter()
        for x in np.linspace(float(box[0][0]), float(box[0][1]), n):
            for z in np.linspace(float(box[1][0]), float(box[1][1]), n):
                np.roots([f(x, z) for f in PQ])
                np.roots([f(x, z) for f in Fc])
        ds = time.perf_counter() - t0
        print(f"delay-independent plane of {text}: {dt:.2f} s, {len(r.plane.cells)} exact "
              f"cells | numpy roots on a {n}x{n} grid {ds:.2f} s (floats) | "
              f"grid/symstab {ds / dt:.1f}x")


if __name__ == "__main__":
    main()
    delays_at_full_width("--quick" in __import__("sys").argv)
    neutral("--quick" in __import__("sys").argv)
    parameters("--quick" in __import__("sys").argv)
