"""Benchmarks for the algebraic criteria, side by side with what a user would otherwise
pick (sympy, numpy), printing ratios.  Run:  python benchmarks/bench_algebraic.py [--quick]

Sections: symbolic Routh tables and conditions; one-parameter regions; exact inertia of
integer polynomials (degree 20 … 1000, three families) with and without python-flint,
against numpy.roots and sympy root isolation; charpoly of integer and symbolic matrices.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import random
import time

import numpy as np
import sympy as sp

import symstab
from symstab.exact.cauchy import inertia_of_coefficients

s, K, lam = sp.Symbol("s"), sp.Symbol("K"), sp.Symbol("lambda")


def timed(f, *args, repeat=1):
    best = float("inf")
    out = None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f(*args)
        best = min(best, time.perf_counter() - t)
    return best, out


def _in_process(queue, func, args):
    t = time.perf_counter()
    func(*args)
    queue.put(time.perf_counter() - t)


def with_timeout(func, args, seconds):
    """Time func(*args) in a child process; None when it does not finish in time."""
    queue = mp.Queue()
    proc = mp.Process(target=_in_process, args=(queue, func, args))
    proc.start()
    proc.join(seconds)
    if proc.is_alive():
        proc.terminate()
        proc.join()
        return None
    return queue.get()


def naive_routh(p, x):
    """A straightforward sympy Routh table with cancel per entry (what a user writes)."""
    c = sp.Poly(p, x).all_coeffs()
    rows = [c[0::2], c[1::2]]
    n = len(c) - 1
    for i in range(1, n):
        prev, cur = rows[i - 1], rows[i]
        nxt = []
        for j in range((n - i - 1) // 2 + 1):
            a = prev[j + 1] if j + 1 < len(prev) else 0
            b = cur[j + 1] if j + 1 < len(cur) else 0
            nxt.append(sp.cancel((cur[0] * a - prev[0] * b) / cur[0]))
        rows.append(nxt)
    return rows


def generic(n):
    a = sp.symbols(f"a0:{n + 1}")
    return sum(a[k] * s**k for k in range(n + 1))


def bench_symbolic(ns, naive_cap):
    print("\n## Generic symbolic a_n s^n + … + a_0: Routh table + conditions")
    print(f"{'n':>3} {'symstab table':>14} {'conditions':>11} {'terms':>6} "
          f"{'naive sympy':>12} {'ratio':>7}")
    for n in ns:
        p = generic(n)
        t_table, table = timed(symstab.routh, p, "s")
        t_cond, conds = timed(symstab.conditions, p, "s")
        terms = max(len(sp.Add.make_args(sp.expand(f))) for f in conds.factors)
        t_naive = with_timeout(naive_routh, (p, s), naive_cap) if n <= 9 else None
        naive = f"{t_naive:.3f}" if t_naive else f">{naive_cap}s"
        ratio = f"{t_naive / t_table:.1f}x" if t_naive else "-"
        print(f"{n:>3} {t_table:>13.3f}s {t_cond:>10.3f}s {terms:>6} {naive:>12} {ratio:>7}")


def product_plus_k(n):
    return sp.expand(sp.prod([lam + i for i in range(1, n + 1)]) + K)


def bench_regions(ns, reduce_cap):
    print("\n## Regions of prod_{i=1..n}(lambda + i) + K in K")
    print(f"{'n':>3} {'symstab':>9} {'reduce_inequalities':>20} {'ratio':>7}  region")
    for n in ns:
        p = product_plus_k(n)
        t, reg = timed(symstab.region, p, "lambda", "K")
        other = None
        if n <= 12:
            conds = symstab.conditions(p, "lambda")
            other = with_timeout(
                lambda c: sp.reduce_inequalities(list(c.inequalities), K), (conds,), reduce_cap)
        o = f"{other:.3f}s" if other else f">{reduce_cap}s" if n <= 12 else "not run"
        ratio = f"{other / t:.0f}x" if other else "-"
        print(f"{n:>3} {t:>8.3f}s {o:>20} {ratio:>7}  {sp.N(reg, 6)}")


def stable_product(n, rng, unstable=0):
    x = sp.Symbol("x")
    p = sp.Poly(1, x)
    while p.degree() < n - 2 * unstable:
        if n - 2 * unstable - p.degree() >= 2 and rng.random() < 0.7:
            p *= sp.Poly(x**2 + rng.randint(1, 50) * x + rng.randint(1, 50), x)
        else:
            p *= sp.Poly(x + rng.randint(1, 50), x)
    for _ in range(unstable):
        p *= sp.Poly(x**2 - rng.randint(1, 9) * x + rng.randint(10, 50), x)
    return [int(c) for c in p.all_coeffs()]


def numpy_right(coeffs):
    try:
        values = np.array([float(c) for c in coeffs])
    except OverflowError:  # coefficients beyond 1e308: numpy cannot even read them
        return None
    return int(np.sum(np.roots(values).real > 0))


def bench_inertia(degrees, no_flint_max):
    print("\n## Exact inertia of integer polynomials (right-half-plane count)")
    print(f"{'family':>10} {'deg':>5} {'bits':>6} {'symstab':>9} {'no flint':>9} "
          f"{'numpy.roots':>12} {'numpy R':>8} {'true R':>7}")
    rng = random.Random(7)
    families = {
        "random": lambda n: [1] + [rng.randint(-100, 100) for _ in range(n)],
        "stable": lambda n: stable_product(n, rng),
        "2 right": lambda n: stable_product(n, rng, unstable=1),
    }
    for name, make in families.items():
        for n in degrees:
            c = make(n)
            bits = max(abs(v).bit_length() for v in c)
            t, (inert, _) = timed(inertia_of_coefficients, c)
            t_nf = None
            if n <= no_flint_max:
                t_nf, (inert_nf, _) = timed(
                    lambda v: inertia_of_coefficients(v, use_flint=False), c)
                assert inert_nf == inert
            t_np, r_np = timed(numpy_right, c)
            nf = f"{t_nf:.3f}s" if t_nf is not None else "-"
            flag = " overflow" if r_np is None else "" if r_np == inert.right else " WRONG"
            print(f"{name:>10} {n:>5} {bits:>6} {t:>8.3f}s {nf:>9} {t_np:>11.4f}s "
                  f"{str(r_np):>8} {inert.right:>7}{flag}")
    print("sympy root isolation (count_roots / all_roots) for comparison:")
    for n in (20, 40):
        c = stable_product(n, rng)
        t_iso = with_timeout(lambda v: sp.Poly(v, s).all_roots(), (c,), 60)
        t, _ = timed(inertia_of_coefficients, c)
        iso = f"{t_iso:.2f}s" if t_iso else ">60s"
        print(f"  stable degree {n}: sympy all_roots {iso}, symstab {t:.4f}s")


def bench_charpoly():
    print("\n## charpoly det(A - lambda E)")
    rng = np.random.default_rng(1)
    A = sp.Matrix(rng.integers(-9, 10, size=(12, 12)).tolist())
    t, _ = timed(symstab.charpoly, A)
    t2, _ = timed(lambda M: M.charpoly(lam), A)
    print(f"12x12 integer: symstab {t:.4f}s, sympy Matrix.charpoly {t2:.4f}s "
          f"({t2 / t:.1f}x)")
    a, b, c = sp.symbols("a b c")
    B = sp.Matrix(rng.integers(-3, 4, size=(8, 8)).tolist())
    B[0, 1], B[3, 4], B[6, 2] = a, b, c
    B[2, 2] = a + b
    t, _ = timed(symstab.charpoly, B)
    t2 = with_timeout(lambda M: sp.expand((M - lam * sp.eye(8)).det()), (B,), 120)
    other = f"{t2:.3f}s ({t2 / t:.1f}x)" if t2 else ">120s"
    print(f"8x8 with three parameters: symstab {t:.4f}s, sympy det(A - lambda E) {other}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="small sizes only")
    args = ap.parse_args()
    if args.quick:
        bench_symbolic([4, 6, 8], 30)
        bench_regions([10, 20], 30)
        bench_inertia([20, 100], 100)
    else:
        bench_symbolic([4, 5, 6, 7, 8, 9, 10, 11, 12], 60)
        bench_regions([10, 20, 40, 80], 60)
        bench_inertia([20, 100, 200, 500, 1000], 500)
    bench_charpoly()


if __name__ == "__main__":
    main()
