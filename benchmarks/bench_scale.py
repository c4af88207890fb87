"""No cliffs (issue 11): each goal measured against its anchor in the same run, ratios
printed.

Run:  python benchmarks/bench_scale.py [--quick] [--only NAME ...]

Sections: delay switches, a delay equation's region in a gain, Floquet in n and the
Mathieu chart, one-parameter regions, charpoly, certified frequency criteria, Routh
tables, inertia with axis roots, start-up, the paper job.  Absolute times vary by
machine and load; the ratios are the figures to read.  Figures of the last run are in
benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import random
import subprocess
import sys
import time

import numpy as np
import sympy as sp
from bench_periodic import best  # the scripts' one timer (best of `repeat`)

import symstab
from symstab.design.locus import _branches  # the numeric part alone, for the ratio
from symstab.numeric.spectral import spectral_roots


def growth_exponent(prev: tuple[float, float] | None, now: tuple[float, float]) -> str:
    """", growth exponent k" from two (size, time) pairs (t ∝ size^k), "" for the first."""
    if prev is None:
        return ""
    return f", growth exponent {np.log(now[1] / prev[1]) / np.log(now[0] / prev[0]):.1f}"


def ms(t: float) -> str:
    return f"{t * 1e3:.1f} ms" if t < 1 else f"{t:.2f} s"


# ------------------------------------------------------------------ delay switches

README = "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)"


def collocation_sweep(points: int = 400) -> list[int]:
    """The anchor: right-half-plane counts on a τ grid by Chebyshev collocation of the
    delay equation (numpy, uncertified) — what one does without switches."""
    out = []
    for tau in np.linspace(0.01, 14, points):
        ev = spectral_roots([(0.0, [1.0, 0.5, 1.0]), (float(tau), [0.6])], N=40)
        out.append(int(np.sum(ev.real > 0)))
    return out


def switch_family(n: int, seed: int):
    """A degree-n P with lightly damped modes and a delayed Q of degree n − 2 that
    crosses it at several frequencies."""
    rng = random.Random(seed)
    s, tau = sp.symbols("s tau")
    P = sp.expand(sp.prod([s**2 + sp.Rational(rng.randint(1, 10), 50) * s
                           + sp.Rational(rng.randint(1, 100), 10) for _ in range(n // 2)])
                  * (s + 1 if n % 2 else 1))
    Q = 3 * sum(sp.Rational(rng.randint(-10, 10), 10) * s**k for k in range(n - 1))
    return P + Q * sp.exp(-s * tau)


def bench_delay(quick: bool) -> None:
    print("\n## Delay switches: delay_intervals (counts from the signed switches, confirmed by "
          "certified counts)")
    symstab.delay_intervals(README, "tau", "s", tau_max=14)  # warm-up
    t_sw = best(lambda: symstab.delay_intervals(README, "tau", "s", tau_max=14), 5)
    t_col = best(lambda: collocation_sweep(100 if quick else 400), 1)
    if quick:
        t_col *= 4
    r = symstab.delay_intervals(README, "tau", "s", tau_max=14)
    print(f"README example: {ms(t_sw)} ({len(r.intervals)} intervals) | 400-point "
          f"collocation sweep {ms(t_col)} | ratio {t_col / t_sw:.0f}x (goal >= 20x)")
    print("Past degree 25 (issue 24): counts from the signed switches, the last interval "
          "confirmed by the certified count (check='spot', the default) and every interval "
          "(check='all'); the anchor is one Chebyshev collocation spectrum (N = 20, numpy) "
          "of the same system at one delay")
    prev = None
    for n in (8, 20, 30, 40) if quick else (8, 20, 30, 40, 60):
        worst = worst_all = anchor = 0.0
        crossings = 0
        for seed in range(2 if quick else 5):
            f = switch_family(n, seed)
            t0 = time.perf_counter()
            r = symstab.delay_intervals(f, "tau", "s", tau_max=10)
            worst = max(worst, time.perf_counter() - t0)
            t0 = time.perf_counter()
            symstab.delay_intervals(f, "tau", "s", tau_max=10, check="all")
            worst_all = max(worst_all, time.perf_counter() - t0)
            crossings = max(crossings, len(r.crossings))
            terms = [(0.0, [float(c) for c in r.quasi.terms[0][1]]),
                     (5.0, [float(c) for c in r.quasi.terms[1][1]])]
            anchor = max(anchor, best(lambda terms=terms: spectral_roots(terms, N=20), 3))
        goal = {8: "1 s", 20: "10 s", 40: "1 s", 60: "5 s"}.get(n)
        growth = growth_exponent(prev, (n, worst))
        print(f"degree {n}: worst {ms(worst)} over {2 if quick else 5} systems (up to "
              f"{crossings} crossings; check='all' {ms(worst_all)}); one collocation "
              f"spectrum {ms(anchor)}, ratio {worst / anchor:.1f}x{growth}"
              + (f" (goal < {goal})" if goal else ""))
        prev = (n, worst)


# ------------------------------------------------------------------ Floquet

def random_periodic(n: int, seed: int = 0, symbolic: bool = False):
    """A0 + A1 cos t + A2 sin 2t, random: a vectorised callable, or (``symbolic``) the
    same matrix as symstab compiles a sympy A(t) (its Taylor engine needs that form)."""
    rng = np.random.default_rng(seed)
    A0, A1, A2 = (rng.normal(size=(n, n)) / np.sqrt(n) for _ in range(3))
    if symbolic:
        t = sp.Symbol("t")
        M = sp.Matrix(A0) + sp.Matrix(A1) * sp.cos(t) + sp.Matrix(A2) * sp.sin(2 * t)
        return symstab.periodic_system(M, t, 2 * sp.pi).A

    def A(t):
        return A0 + A1 * np.cos(t) + A2 * np.sin(2 * t)

    def batch(ts):
        ts = np.asarray(ts)
        return A0[None] + A1[None] * np.cos(ts)[:, None, None] \
            + A2[None] * np.sin(2 * ts)[:, None, None]
    A.batch = batch
    return A


def dop853(A, n: int, T: float, rtol: float) -> np.ndarray:
    from scipy.integrate import solve_ivp

    sol = solve_ivp(lambda t, y: (A(t) @ y.reshape(n, n)).ravel(), (0, T),
                    np.eye(n).ravel(), method="DOP853", rtol=rtol, atol=rtol * 1e-3)
    return sol.y[:, -1].reshape(n, n)


def bare_chart(size: int) -> float:
    """The anchor of the chart: a batched Gauss–Legendre integration of every point of
    the Mathieu grid (8 fixed steps, no error control, no verdict logic)."""
    from symstab.numeric.monodromy import STAGES, _gauss, _step

    c = _gauss(STAGES)[0]
    a_vals = np.linspace(-2, 20, size)
    q_vals = np.linspace(0, 10, size)
    h = np.pi / 8
    t0 = time.perf_counter()
    for a in a_vals:
        X = np.broadcast_to(np.eye(2), (size, 2, 2)).copy()
        for k in range(8):
            ts = k * h + h * c
            At = np.zeros((size, STAGES, 2, 2))
            At[:, :, 0, 1] = 1
            At[:, :, 1, 0] = -(a - 2 * q_vals[:, None] * np.cos(2 * ts)[None, :])
            X = _step(At, h, 2) @ X
        np.abs(np.linalg.eigvals(X)).max(axis=1)
    return time.perf_counter() - t0


def bench_floquet(quick: bool) -> None:
    from symstab.numeric.monodromy import monodromy_matrix

    print("\n## Floquet in n: collocation, extrapolation and Taylor monodromy vs scipy "
          "DOP853 (rtol 1e-12), random n x n, T = 2 pi; errors against DOP853 at rtol 1e-13")
    T = 2 * np.pi
    for n in (2, 8, 16, 32, 48, 64):
        A = random_periodic(n)
        ref = dop853(A, n, T, 1e-13)
        scale = np.max(np.abs(ref))
        tc = best(lambda A=A, n=n: monodromy_matrix(A, T, n), 3)
        te = best(lambda A=A, n=n: monodromy_matrix(A, T, n, method="extrapolation"), 3)
        S = random_periodic(n, symbolic=True)
        tt = best(lambda S=S, n=n: monodromy_matrix(S, T, n, method="taylor"), 3)
        td = best(lambda A=A, n=n: dop853(A, n, T, 1e-12), 3)
        X, _ = monodromy_matrix(A, T, n)
        Z, _ = monodromy_matrix(A, T, n, method="extrapolation")
        W, _ = monodromy_matrix(S, T, n, method="taylor")
        Y = dop853(A, n, T, 1e-12)

        def err(M, ref=ref, scale=scale):
            return f"{np.max(np.abs(M - ref)) / scale:.1e}"
        print(f"n = {n:2d}: collocation {ms(tc)} ({err(X)}) | extrapolation {ms(te)} "
              f"({err(Z)}) | taylor (symbolic A) {ms(tt)} ({err(W)}) | DOP853 {ms(td)} "
              f"({err(Y)}) | /DOP853: collocation {tc / td:.2f}x, extrapolation "
              f"{te / td:.2f}x, taylor {tt / td:.2f}x")
    import sympy as sp

    tsym = sp.Symbol("t")
    rng = np.random.default_rng(0)
    big = sp.Matrix(64, 64, lambda i, j: sp.Rational(int(rng.integers(-99, 100)), 800)
                    * (1 + sp.cos(tsym) * int(rng.integers(-1, 2)))
                    - (1 if i == j else 0))
    t0 = time.perf_counter()
    S = symstab.periodic_system(big, tsym, 2 * sp.pi)
    t1 = time.perf_counter()
    F = symstab.floquet(S)
    t2 = time.perf_counter()
    print(f"floquet of a symbolic 64x64 A(t) (limit now 128): compile {ms(t1 - t0)}, "
          f"monodromy ({F.monodromy.method}) + exact count of the multipliers {ms(t2 - t1)}; "
          f"{F.verdict.name}, {F.winding} inside")
    system = symstab.periodic_system("s^2 + 0.2 s + 2 - 0.4 cos(2t)", "t", "pi")
    t = best(lambda: symstab.floquet(system, winding=False), 5)
    tp = best(lambda: symstab.floquet("s^2 + 0.2 s + 2 - 0.4 cos(2t)", "t", "pi",
                                      winding=False), 5)
    print(f"floquet, 2x2 damped Mathieu, verdict without winding: {ms(t)} (goal < 2 ms); "
          f"from the string, parsing and compiling included, {ms(tp)}")
    size = 60 if quick else 200
    from symstab.periodic.charts import criterion

    f = criterion("s^2 + a - 2 q cos(2t)", "a", "q", period="pi")
    t0 = time.perf_counter()
    chart = symstab.chart(f, ("a", -2, 20, size), ("q", 0, 10, size), progress=False)
    tc = time.perf_counter() - t0
    tb = bare_chart(size)
    print(f"Mathieu chart {size}x{size} serial: {ms(tc)} ({chart.undecided} undecided) | "
          f"bare batched integration without error control {ms(tb)} | ratio "
          f"{tc / tb:.1f}x (goal < 6 s at 200x200)")


# ------------------------------------------------------------------ regions

def flint_anchor(n: int) -> float:
    """The anchor: Δ_{n−1} of ∏(s + i) + K by the fraction-free recursion run on
    python-flint ``fmpz_poly`` entries (symstab's ``ff_rows`` over its flint ring, no
    sympy objects), and flint's root isolation of it."""
    import flint

    from symstab.exact.domain import fast_ring
    from symstab.exact.minors import ff_rows

    ring, _, _ = fast_ring(sp.ZZ[sp.Symbol("K")])
    t0 = time.perf_counter()
    c = flint.fmpz_poly([1])
    for i in range(1, n + 1):
        c *= flint.fmpz_poly([i, 1])
    coeffs = [flint.fmpz_poly([int(v)]) for v in c.coeffs()][::-1]
    coeffs[-1] += flint.fmpz_poly([0, 1])
    rows, _ = ff_rows(coeffs, ring, stop=n - 1)
    delta = rows[n - 1][0]
    for f, _ in delta.factor()[1]:
        f.complex_roots()
    return time.perf_counter() - t0


def bench_regions(quick: bool) -> None:
    print("\n## One-parameter regions of prod(s + i) + K (endpoints exact algebraic numbers)")
    s, K = sp.symbols("s K")
    for n in ((40, 80) if quick else (40, 80, 120, 160)):
        p = sp.expand(sp.prod([s + i for i in range(1, n + 1)]) + K)
        t0 = time.perf_counter()
        reg = symstab.region(p, "s", "K")
        t = time.perf_counter() - t0
        goal = {40: "", 80: " (goal < 5 s)", 120: " (goal < 20 s)", 160: " (goal < 10 s)"}[n]
        parts = len(reg.args) if isinstance(reg, sp.Union) else 1
        if n > 120:  # the anchor's isolation of Δ alone takes half a minute here
            print(f"n = {n:3d}: symstab {ms(t)}{goal} | {parts} interval(s)")
            continue
        ta = flint_anchor(n)
        print(f"n = {n:3d}: symstab {ms(t)}{goal} | flint-only recursion + isolation "
              f"{ms(ta)} | ratio {t / ta:.2f}x | {parts} interval(s)")
    print("Reading an exact end to many digits (issue 24): symstab.evalf (certified interval "
          "Newton) vs sympy.N (secant; minutes past n = 20, so only n = 20 is timed)")
    for n in (20, 40) if quick else (20, 40, 60):
        reg = symstab.region(sp.prod([s + i for i in range(1, n + 1)]) + K, "s", "K")
        t_ev = best(lambda reg=reg: symstab.evalf(reg.sup, 100), 3)
        line = f"n = {n}: evalf(sup, 100) {ms(t_ev)} (goal < 50 ms)"
        if n == 20:
            t0 = time.perf_counter()
            sp.N(reg.sup, 30)
            t_n = time.perf_counter() - t0
            line += f" | sympy.N(sup, 30) {ms(t_n)}, ratio {t_n / t_ev:.0f}x"
        print(line)


# ------------------------------------------------------------------ charpoly

def bench_charpoly() -> None:
    import flint
    from sympy.polys.matrices import DomainMatrix

    print("\n## charpoly")
    rng = random.Random(2)
    for n in (40, 80):
        rows = [[rng.randint(-9, 9) for _ in range(n)] for _ in range(n)]
        t = best(lambda rows=rows: symstab.charpoly(rows), 5)
        tf = best(lambda rows=rows: flint.fmpz_mat(rows).charpoly(), 5)
        M = sp.Matrix(rows)
        ts = best(lambda M=M: DomainMatrix.from_Matrix(M).charpoly(), 1)
        print(f"{n} x {n} integer: symstab {ms(t)} | flint fmpz_mat {ms(tf)} | ratio "
              f"{t / tf:.2f}x (goal <= 2x) | sympy DomainMatrix {ms(ts)}")
    lam = sp.Symbol("lambda")
    for n, names in ((8, "a b c"), (10, "a b")):
        syms = sp.symbols(names)
        M = sp.Matrix([[rng.choice([0, 1, -1, 2, 3])
                        + (rng.choice(syms) if rng.random() < 0.3 else 0) for _ in range(n)]
                       for _ in range(n)])
        t = best(lambda M=M: symstab.charpoly(M), 3)
        tb = best(lambda M=M: M.charpoly(lam), 3)
        td = best(lambda M=M: DomainMatrix.from_Matrix(M).charpoly(), 3)
        print(f"{n} x {n}, {len(syms)} parameters: symstab {ms(t)} | sympy Matrix.charpoly "
              f"{ms(tb)} | DomainMatrix.charpoly {ms(td)} | ratio to the best "
              f"{t / min(tb, td):.2f}x (goal <= 1x)")


# ------------------------------------------------------------------ frequency criteria

def random_loop(n: int, rng: random.Random):
    s = sp.Symbol("s")
    den = sp.Poly(sp.prod([s + sp.Rational(rng.randint(1, 30), 10) for _ in range(n)]), s)
    num = sp.Poly(sum(rng.randint(-5, 5) * s**k for k in range(n // 2)) + 1, s)
    return num.all_coeffs(), den.all_coeffs()


def margin_loop(n: int, rng: random.Random):
    poles: list[complex] = []
    while len(poles) < n:
        if n - len(poles) >= 2 and rng.random() < 0.5:
            w, z = rng.uniform(0.5, 5), rng.uniform(0.05, 0.7)
            poles += [complex(-z * w, w * np.sqrt(1 - z * z)),
                      complex(-z * w, -w * np.sqrt(1 - z * z))]
        else:
            poles.append(-rng.uniform(0.2, 5))
    den = np.real(np.poly(poles))
    num = np.array([rng.uniform(0.5, 3) * np.prod(np.abs(poles)) * 0.5])
    return num, den


def bench_frequency(quick: bool) -> None:
    import control

    print("\n## Certified frequency criteria against the exact inertia of the same input")
    rng = random.Random(3)
    for n in (10, 200):
        num, den = random_loop(n, rng)
        cl = [a + b for a, b in zip(den, [0] * (len(den) - len(num)) + num, strict=True)]
        ti = best(lambda cl=cl: symstab.inertia(cl, "s"), 5)
        tn = best(lambda num=num, den=den: symstab.nyquist((num, den), "s"), 5)
        tm = best(lambda cl=cl: symstab.mikhailov(cl, "s"), 5)
        tc = best(lambda num=num, den=den: symstab.nyquist((num, den), "s",
                                                           method="certified"), 1)
        print(f"n = {n:3d}: inertia {ms(ti)} | nyquist {ms(tn)} ({tn / ti:.1f}x) | mikhailov "
              f"{ms(tm)} ({tm / ti:.1f}x) (goal <= 3x at n = 200) | nyquist "
              f"method='certified' {ms(tc)}")
    print("\n## margins vs python-control stability_margins")
    rng = random.Random(5)
    for n in (5, 40):
        ratios, ours, theirs = [], [], []
        for _ in range(3 if quick else 10):
            num, den = margin_loop(n, rng)
            sys_ = control.tf(num, den)
            t = best(lambda num=num, den=den: symstab.margins((list(num), list(den)), "s"), 3)
            tc = best(lambda sys_=sys_: control.stability_margins(sys_), 3)
            ours.append(t)
            theirs.append(tc)
            ratios.append(t / tc)
        print(f"n = {n:2d}: symstab {ms(float(np.median(ours)))} | python-control "
              f"{ms(float(np.median(theirs)))} | median ratio {np.median(ratios):.1f}x "
              f"(goal <= 5x at n = 40)")
    print("cold (sympy caches cleared before every call), median over the same loops:")
    from sympy.core.cache import clear_cache

    def cold(num, den):
        clear_cache()
        t0 = time.perf_counter()
        symstab.margins((list(num), list(den)), "s")
        return time.perf_counter() - t0
    rng = random.Random(5)
    for n in (5, 40, 100):
        ratios = []
        for _ in range(3 if quick else 5):
            num, den = margin_loop(n, rng)
            sys_ = control.tf(num, den)
            t = min(cold(num, den) for _ in range(3))
            ratios.append(t / best(lambda sys_=sys_: control.stability_margins(sys_), 3))
        print(f"n = {n:3d}: cold median ratio {np.median(ratios):.1f}x (goal <= 5x)")


# ------------------------------------------------------------------ tables, inertia

def bench_tables() -> None:
    print("\n## routh() of the generic polynomial a_n s^n + ... + a_0")
    s = sp.Symbol("s")
    for n in (6, 7, 8):
        a = sp.symbols(f"a0:{n + 1}")
        p = sum(a[k] * s**k for k in range(n + 1))

        def run(p=p):
            sp.core.cache.clear_cache()
            symstab.routh(p, "s")
        print(f"n = {n}: {ms(best(run, 3))}")
    print("\n## conditions() of the generic polynomial: Δ_{n−1} by Orlando's resultant, the "
          "table stopped at Δ_{n−3}, against the full fraction-free table's minors")
    from symstab.exact.minors import ring_minors

    for n in (11, 12, 13):
        a = sp.symbols(f"a0:{n + 1}")
        p = sum(a[k] * s**k for k in range(n + 1))
        R = sp.ZZ[a]

        def cond(p=p):
            sp.core.cache.clear_cache()
            symstab.conditions(p, "s")
        t = best(cond, 1)
        tt = best(lambda R=R: ring_minors(list(reversed(R.gens)), R), 1)
        print(f"n = {n}: conditions {ms(t)} | the full table's minors alone {ms(tt)} | "
              f"ratio {tt / t:.1f}x")
    # n = 14: Δ_13 (an estimated 9e4 terms) is given as its unexpanded determinant; the
    # anchor is the flint arithmetic of the table to Δ_11, without sympy expressions
    from symstab.exact.domain import fast_ring
    from symstab.exact.minors import ff_rows

    n = 14
    a = sp.symbols(f"a0:{n + 1}")
    p = sum(a[k] * s**k for k in range(n + 1))
    R = sp.ZZ[a]

    def cond14(p=p):
        sp.core.cache.clear_cache()
        return symstab.conditions(p, "s")
    t0 = time.perf_counter()
    c = cond14()
    t = time.perf_counter() - t0
    fast, to, _ = fast_ring(R)
    coeffs = [to(g) for g in reversed(R.gens)]
    ta = best(lambda: ff_rows(coeffs, fast, stop=n - 3), 1)
    kind = next(k for k in c.kinds if k.startswith("minor 13"))
    print(f"n = 14: conditions {ms(t)} (goal < 10 s) | flint table to Δ_11 alone {ms(ta)} | "
          f"ratio {t / ta:.1f}x | [{kind}]")
    print("\n## Exact inertia with imaginary-axis roots vs the stable family, same degree")
    for n in (100, 500):
        stable = sp.Poly(sp.prod([s + sp.Rational(k % 7 + 1, 3) for k in range(n)]), s)
        axis = sp.Poly(sp.prod([s**2 + k * k for k in range(1, 3)])
                       * sp.prod([s + sp.Rational(k % 7 + 1, 3) for k in range(n - 4)]), s)
        t1 = best(lambda stable=stable: symstab.inertia(stable.all_coeffs(), "s"), 3)
        t2 = best(lambda axis=axis: symstab.inertia(axis.all_coeffs(), "s"), 3)
        print(f"degree {n}: stable {ms(t1)} | with axis roots {ms(t2)} | ratio "
              f"{t2 / t1:.2f}x (goal <= 2x)")


# ------------------------------------------------------------------ start-up, paper

def wall(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    return time.perf_counter() - t0


def bench_startup() -> None:
    print("\n## Start-up (fresh interpreters, best of 5)")
    py = sys.executable
    t_sympy = min(wall([py, "-c", "import sympy"]) for _ in range(5))
    t_pkg = min(wall([py, "-c", "import symstab"]) for _ in range(5))
    t_both = min(wall([py, "-c", "import sympy, symstab"]) for _ in range(5))
    t_cli = min(wall([py, "-m", "symstab", "routh", "s^2+s+1"]) for _ in range(5))
    print(f"import sympy {ms(t_sympy)} | import symstab {ms(t_pkg)} | import sympy, symstab "
          f"{ms(t_both)} (adds {ms(t_both - t_sympy)}, goal <= 150 ms) | symstab routh "
          f"\"s^2+s+1\" {ms(t_cli)} (goal < 1 s)")


def bench_paper() -> None:
    import tempfile

    print("\n## symstab paper")
    with tempfile.TemporaryDirectory() as d:
        t = wall([sys.executable, "-m", "symstab", "paper", "--out", d])
    print(f"symstab paper: {ms(t)} (goal < 15 s)")


def bench_margin(quick: bool) -> None:
    """stability_margin of a numeric n×n matrix (the exact dichotomy: charpoly, then exact
    disc counts) against numpy's eigvals of the same matrix — the anchor a user has, with
    no certificate — and the growth exponent from paired sizes."""
    print("\n## stability_margin of a numeric n×n matrix (spectral radius 0.9) vs numpy eigvals")
    rng = np.random.default_rng(1)
    symstab.stability_margin([[0.5, 0], [0, 0.2]])  # warm
    sizes = (10, 20, 40) if quick else (10, 20, 40, 100)
    prev = None
    for n in sizes:
        A = rng.normal(size=(n, n))
        A = np.round(A / np.max(np.abs(np.linalg.eigvals(A))) * 0.9, 4)
        rows = A.tolist()
        t_ss = best(lambda rows=rows: symstab.stability_margin(rows), 1 if n >= 100 else 3)
        t_np = best(lambda A=A: np.max(np.abs(np.linalg.eigvals(A))), 5)
        m = symstab.stability_margin(rows)
        growth = growth_exponent(prev, (n, t_ss))
        print(f"n = {n:3d}: {ms(t_ss)} (numpy eigvals {ms(t_np)}, ratio {t_ss / t_np:.0f}x); "
              f"bracket width {float(m.bracket[1] - m.bracket[0]):.1e}{growth}")
        prev = (n, t_ss)


def jury_family(n: int, seed: int = 0) -> sp.Expr:
    """z^n with n rational roots in (−1/2, 1/2), plus a·z^(n/2) + b: Jury in two
    parameters."""
    rng = random.Random(seed)
    z, a, b = sp.symbols("z a b")
    p = sp.expand(sp.prod([z - sp.Rational(rng.randint(-9, 9), 20) for _ in range(n)]))
    return p + a * z ** (n // 2) + b


def bench_jury(quick: bool) -> None:
    """jury in two parameters (fraction-free rows over flint's polynomial ring, and the
    conditions) against the same rows in sympy's fraction field (the path it replaced),
    which is only run where it ends in reasonable time."""
    from symstab.exact.jury import _rows  # the field computation, the anchor
    from symstab.input.parse import as_polynomial

    print("\n## jury in two parameters vs the rows in sympy's fraction field QQ(a, b)")
    prev = None
    for n in (10, 16) if quick else (10, 16, 24):
        f = jury_family(n)
        t = best(lambda f=f: symstab.jury(f, "z"), 1)
        line = f"degree {n}: symstab.jury {ms(t)}"
        if n <= 16:
            poly = as_polynomial(f, var="z")
            K = poly.domain.get_field() if poly.domain.is_Ring else poly.domain
            coeffs = [K.convert_from(c, poly.domain) for c in poly.domain_coeffs]
            t_f = best(lambda coeffs=coeffs, K=K: _rows(coeffs, K), 1)
            line += f" | field rows alone {ms(t_f)}, ratio {t_f / t:.1f}x"
        print(line + growth_exponent(prev, (n, t)) + (" (goal < 2 s)" if n == 24 else ""))
        prev = (n, t)


def bench_pid(quick: bool) -> None:
    """pid_region(...).kp_range by plant degree — exact critical values from a resultant
    and interval matching, events by subresultants over flint — against one exact slice
    of the same plant (the anchor: the range costs this many slices)."""
    print("\n## PID kp range by plant degree: (s^2 - 2 s + 5)/prod(s + i) vs one exact slice")
    s = sp.Symbol("s")
    prev = None
    for n in (4, 6, 8) if quick else (4, 6, 8, 10):
        plant = f"(s^2 - 2 s + 5)/({sp.expand(sp.prod([s + k for k in range(1, n + 1)]))})"
        t_slice = best(lambda plant=plant: symstab.pid_region(plant, kp=1), 3)
        t_range = best(lambda plant=plant: symstab.pid_region(plant, kp=1).kp_range, 1)
        (k,) = symstab.pid_region(plant, kp=1).kp_range
        growth = growth_exponent(prev, (n, t_range))
        goal = {8: " (goal < 2 s)", 10: " (goal < 10 s)"}.get(n, "")
        print(f"degree {n}: kp range {k} {ms(t_range)}; one slice {ms(t_slice)}, ratio "
              f"{t_range / t_slice:.1f}x{growth}{goal}")
        prev = (n, t_range)


def mimo_loop(m: int, seed: int = 0) -> tuple[str, sp.Matrix]:
    """An m×m loop, every entry c/((s + a)(s² + b s + e)) (degree 3): the string and the
    sympy matrix."""
    rng = random.Random(seed)
    s = sp.Symbol("s")
    rows, mat = [], []
    for _ in range(m):
        row, mrow = [], []
        for _ in range(m):
            den = sp.expand((s + rng.randint(1, 4)) * (s**2 + rng.randint(1, 3) * s
                                                       + rng.randint(1, 5)))
            c = rng.randint(-3, 3) or 1
            row.append(f"({c})/({den})")
            mrow.append(c / den)
        rows.append(", ".join(row))
        mat.append(mrow)
    return "; ".join(rows), sp.Matrix(mat)


def bench_mimo(quick: bool) -> None:
    """MIMO nyquist (exact generalized Nyquist verdict: McMillan denominator from a coprime
    factorization, no minors) against numpy's det(I + L(iω)) on 1000 frequencies (a
    picture, no count)."""
    print("\n## MIMO nyquist, entries of degree 3, vs numpy det(I + L(iw)) on 1000 points")
    prev = None
    s = sp.Symbol("s")
    for m in (4, 6, 8) if quick else (4, 6, 8, 10):
        text, M = mimo_loop(m)
        t = best(lambda text=text: symstab.nyquist(text), 1 if m >= 8 else 3)
        f = sp.lambdify(s, M, "numpy")
        w = np.logspace(-2, 2, 1000)
        t_np = best(lambda f=f, m=m, w=w: [np.linalg.det(np.eye(m) + np.array(f(1j * x),
                                                                          dtype=complex))
                                      for x in w], 3)
        growth = growth_exponent(prev, (m, t))
        goal = {6: " (goal < 0.3 s)", 10: " (goal < 3 s)"}.get(m, "")
        print(f"{m}x{m}: {ms(t)}{goal}; numpy det on 1000 points {ms(t_np)}, ratio "
              f"{t / t_np:.1f}x{growth}")
        prev = (m, t)


def locus_loop(n: int, seed: int = 0) -> str:
    """A degree-n loop with n − 3 zeros: poles and zeros rational, some complex."""
    rng = random.Random(seed)
    s = sp.Symbol("s")
    den = sp.expand(sp.prod([s**2 + sp.Rational(rng.randint(1, 20), 10) * s
                             + rng.randint(1, 9) for _ in range(n // 2)])
                    * (s + 1 if n % 2 else 1))
    num = sp.expand(sp.prod([s + sp.Rational(rng.randint(1, 30), 10) for _ in range(n - 3)]))
    return f"({num})/({den})"


def bench_locus(quick: bool) -> None:
    """root_locus (exact events + numeric branches) against python-control's
    root_locus_map (numeric branches only) on the same loop."""
    try:
        import control
    except ImportError:
        print("\n## Root locus: python-control not installed, no comparison")
        return
    print("\n## Root locus by degree vs python-control root_locus_map (branches only)")
    for n in (12, 16) if quick else (12, 16, 20):
        text = locus_loop(n)
        r = symstab.root_locus(text)
        t = best(lambda text=text: symstab.root_locus(text), 3)
        tf = control.tf([float(c) for c in r.loop.num], [float(c) for c in r.loop.den])
        t_c = best(lambda tf=tf: control.root_locus_map(tf), 3)
        t_b = best(lambda r=r: _branches(r.loop.num, r.loop.den, 1e4, 700), 3)
        print(f"degree {n}: symstab {ms(t)} ({len(r.crossings)} crossings, "
              f"{len(r.breakaways)} breakaways, exact) of which the branches {ms(t_b)} | "
              f"python-control {ms(t_c)} | branches ratio {t_b / t_c:.1f}x (goal <= 2x), "
              f"whole ratio {t / t_c:.1f}x")


def bench_parameter(quick: bool) -> None:
    """region of a delay equation in one gain (every crossing value in the window,
    certified counts per interval) against the sweep a user would otherwise run: the
    rightmost roots by Chebyshev collocation (numpy, uncertified, N = 40) at 200 gains of
    the window — which can miss an interval narrower than the grid step."""
    cases = [("s + 1 + K exp(-s)", [1.0, 1.0], 1.0, (-10, 10)),
             ("s^2 + 0.1 s + 1 + K exp(-5 s)", [1.0, 0.1, 1.0], 5.0, (-3, 3)),
             ("s^3 + 3 s^2 + 3 s + 1 + K exp(-10 s)", [1.0, 3.0, 3.0, 1.0], 10.0, (-50, 50)),
             # irrational delays: exponential polynomials with irrational frequencies
             ("s + K exp(-pi s)", [1.0, 0.0], float(np.pi), (-10, 10)),
             ("s^2 + s + 2 + K exp(-sqrt(2) s)", [1.0, 1.0, 2.0], float(np.sqrt(2)), (-10, 10))]
    print("\n## region of a delay equation in one gain vs a 200-point collocation sweep")
    for text, p0, tau, window in cases[:2] + cases[3:4] if quick else cases:
        t = best(lambda text=text, window=window: symstab.region(text, "s", "K",
                                                                    bounds=window), 3)
        r = symstab.region(text, "s", "K", bounds=window)
        grid = np.linspace(window[0], window[1], 200)

        def sweep(grid=grid, p0=p0, tau=tau):
            return [int(np.sum(spectral_roots([(0.0, p0), (tau, [float(k)])], N=40).real
                               > 0)) for k in grid]
        t_s = best(sweep, 1)
        print(f"{text}: symstab.region {ms(t)} ({len(r.ends)} crossing values, "
              f"{len(r.intervals)} certified counts) | collocation sweep {ms(t_s)} | "
              f"ratio {t / t_s:.2f}x")


def bench_plane(quick: bool) -> None:
    """The D-subdivision of two gains (every cell certified) against what one does
    without it: the rightmost roots by collocation (numpy, uncertified, N = 40) on a
    grid of the box — 60 × 60 points, far coarser than the 300² pixels of the cells."""
    cases = [("s + a + b exp(-s)", lambda a, b: [(0.0, [1.0, a]), (1.0, [b])]),
             ("s^2 + a s + 1 + b exp(-s)", lambda a, b: [(0.0, [1.0, a, 1.0]), (1.0, [b])]),
             ("s^2 + 0.1 s + 1 + w (1 - exp(-s tau))", None),
             ("s + a + b exp(-pi s)",  # Hayes' region at an irrational delay
              lambda a, b: [(0.0, [1.0, a]), (float(np.pi), [b])])]
    print("\n## D-subdivision of two parameters vs a 60 x 60 collocation grid")
    for text, terms in cases[:1] if quick else cases:
        if terms is None:  # the (gain, delay) plane of the chatter lobes
            box = ((0, 0.6), (0.5, 40))
            t = best(lambda text=text, box=box: symstab.region(text, "s", ("w", "tau"),
                                                                bounds=box), 1)

            def sweep(box=box):
                return [int(np.sum(spectral_roots([(0.0, [1.0, 0.1, 1.0 + w]), (tau, [-w])],
                                                  N=40).real > 0))
                        for w in np.linspace(*box[0], 60) for tau in np.linspace(*box[1], 60)]
        else:
            box = ((-3, 3), (-3, 3))
            t = best(lambda text=text, box=box: symstab.region(text, "s", ("a", "b"),
                                                                bounds=box), 1)

            def sweep(terms=terms):
                return [int(np.sum(spectral_roots(terms(a, b), N=40).real > 0))
                        for a in np.linspace(-3, 3, 60) for b in np.linspace(-3, 3, 60)]
        t_s = best(sweep, 1)
        print(f"{text}: symstab.region (300² pixels, certified cells) {ms(t)} | "
              f"collocation on 60 x 60 points {ms(t_s)} | ratio {t / t_s:.3f}x")


def bench_field(quick: bool) -> None:
    """Exact inertia with real algebraic coefficients (ℚ(√2, √3), Sturm over the field)
    against what a user would otherwise run: sympy's numerical roots at 30 digits of the
    same polynomial (uncertified), and numpy's roots of its float rounding."""
    x = sp.Symbol("s")
    r2, r3 = sp.sqrt(2), sp.sqrt(3)
    print("\n## inertia in a number field vs sympy nroots and numpy roots")
    for n in (4, 6) if quick else (4, 6, 8):
        p = sp.expand(sp.prod([x + k * r2 / 3 + (r3 if k % 2 else 1) for k in range(1, n)])
                      * (x**2 + r2 * x + r3))
        text = str(p).replace("**", "^")
        t = best(lambda text=text: symstab.inertia(text), 3)
        coeffs = sp.Poly(p, x).all_coeffs()
        t_s = best(lambda coeffs=coeffs: sp.Poly(coeffs, x).nroots(n=30), 3)
        floats = [float(c) for c in coeffs]
        t_n = best(lambda floats=floats: np.roots(floats), 3)
        print(f"degree {n + 1}: symstab.inertia (exact) {ms(t)} | sympy nroots(30) {ms(t_s)} "
              f"(ratio {t / t_s:.2f}x) | numpy roots {ms(t_n)}")


SECTIONS = {"delay": bench_delay, "parameter": bench_parameter, "plane": bench_plane,
            "field": bench_field,
            "pid": bench_pid, "mimo": bench_mimo, "jury": bench_jury,
            "locus": bench_locus,
            "margin": bench_margin,
            "floquet": bench_floquet,
            "regions": bench_regions, "charpoly": bench_charpoly,
            "frequency": bench_frequency, "tables": bench_tables, "startup": bench_startup,
            "paper": bench_paper}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", nargs="*", choices=sorted(SECTIONS))
    args = ap.parse_args()
    for name, fn in SECTIONS.items():
        if args.only and name not in args.only:
            continue
        if fn.__code__.co_argcount:
            fn(args.quick)
        else:
            fn()


if __name__ == "__main__":
    main()
