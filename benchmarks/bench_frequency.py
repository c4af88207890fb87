"""Benchmarks for the frequency criteria, side by side in one run, ratios printed.

Run:  python benchmarks/bench_frequency.py [--quick]

1. Nyquist verdicts on random lightly damped loops (n = 10 … 40, damping ratios down to
   1e-4, non-minimum-phase zeros, some unstable open-loop poles): python-control's
   ``nyquist_response`` (encirclements counted from the unwrapped phase on its own grid,
   P from numpy poles) against ``symstab.nyquist`` (certified), both on the *same* float
   systems; the truth is the exact closed-loop inertia of those floats read as the exact
   binary rationals they are.
2. Evaluations needed for a correct Mikhailov count by uniform ω, a log-spaced grid,
   uniform t (ω = t/(1 − t)) and the certified engine, on a cubic, a degree-20
   polynomial, a lightly damped degree-40 polynomial and a delayed example.
"""

from __future__ import annotations

import argparse
import math
import random
import time
import warnings
from fractions import Fraction

import numpy as np

import symstab
from symstab.frequency.axis import polynomial_count
from symstab.frequency.loops import _delay_count


def random_loop(n: int, rng: random.Random, zeta=(-4, -1)):
    """Float (num, den): real poles and lightly damped pairs (ζ 1e-4 … 1e-1 by default),
    a few unstable; numerator zeros on both sides."""
    den = np.poly1d([1.0])
    while den.order < n:
        if rng.random() < 0.3 or den.order == n - 1:
            a = rng.uniform(0.1, 10) * (1 if rng.random() < 0.9 else -1)
            den = den * np.poly1d([1.0, a])
        else:
            w = rng.uniform(0.1, 20)
            z = 10 ** rng.uniform(*zeta) * (1 if rng.random() < 0.9 else -1)
            den = den * np.poly1d([1.0, 2 * z * w, w * w])
    num = np.poly1d([rng.uniform(0.5, 5)])
    for _ in range(rng.randint(0, n - 1)):
        num = num * np.poly1d([1.0, rng.uniform(-10, 10)])
    gain = 10 ** rng.uniform(-2, 1)
    return list(num.coeffs * gain), list(den.coeffs)


def truth(num, den) -> int:
    """Closed-loop right-half-plane roots of den + num, exact (floats read exactly)."""
    pad = [0.0] * (len(den) - len(num)) + list(num)
    cl = [Fraction(d) + Fraction(m) for d, m in zip(den, pad, strict=True)]
    return symstab.inertia(cl).right


def python_control_count(num, den):
    import control

    sys = control.tf(num, den)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        resp = control.nyquist_response(sys, warn_encirclements=False, warn_nyquist=False)
    P = int(np.sum(np.real(sys.poles()) > 0))
    return int(resp.count) + P  # Z = N (clockwise) + P


def bench_nyquist(sizes, per_size, seed=7, zeta=(-4, -1)):
    try:
        import control  # noqa: F401
    except ImportError:
        print("python-control not installed (pip install control): section skipped")
        return
    print(f"\n## Nyquist verdicts on random loops, damping ratios 1e{zeta[0]} … 1e{zeta[1]} "
          "(same float systems)")
    print(f"{'n':>3} {'systems':>8} {'control wrong':>14} {'symstab wrong':>14} "
          f"{'control ms':>11} {'symstab ms':>11} {'ratio':>6}")
    rng = random.Random(seed)
    for n in sizes:
        loops = [random_loop(n, rng, zeta) for _ in range(per_size)]
        wrong_pc = wrong_ss = 0
        t_pc = t_ss = 0.0
        for num, den in loops:
            z = truth(num, den)
            t0 = time.perf_counter()
            try:
                z_pc = python_control_count(num, den)
            except Exception:  # noqa: BLE001 - a failure is a wrong verdict too
                z_pc = None
            t_pc += time.perf_counter() - t0
            t0 = time.perf_counter()
            r = symstab.nyquist((num, den))
            t_ss += time.perf_counter() - t0
            wrong_pc += (z_pc is None) or ((z_pc == 0) != (z == 0))
            wrong_ss += (r.closed_loop_right != z)
        k = len(loops)
        print(f"{n:>3} {k:>8} {wrong_pc:>6} ({100 * wrong_pc / k:3.0f}%) "
              f"{wrong_ss:>6} ({100 * wrong_ss / k:3.0f}%) {1e3 * t_pc / k:>11.2f} "
              f"{1e3 * t_ss / k:>11.2f} {t_pc / t_ss:>5.1f}x")


def _grid_count(f, omegas, n, tail_quarters=None):
    """2Φ/π from the unwrapped phase on a grid, rounded (the usual numeric method)."""
    phase = np.unwrap(np.angle(f(omegas)))
    inc = (phase[-1] - phase[0]) * 2 / np.pi
    return round(inc) if tail_quarters is None else round(inc + tail_quarters)


def _needed(count_with, correct, cap=2**22):
    n = 16
    while n <= cap:
        if count_with(n) == correct:
            return n
        n *= 2
    return None


def bench_evaluations():
    print("\n## Evaluations needed for a correct Mikhailov count")
    print(f"{'case':<28} {'uniform w':>10} {'log w':>10} {'uniform t':>10} {'certified':>10}")
    rng = np.random.default_rng(3)
    p20 = np.poly1d([1.0])  # ten stable conjugate pairs
    for a, b in zip(rng.uniform(0.5, 5, 10), rng.uniform(0, 10, 10), strict=True):
        p20 = p20 * np.poly1d([1.0, 2 * a, a * a + b * b])
    p40 = np.poly1d([1.0])  # twenty pairs with damping ratio 1e-4
    for w in rng.uniform(0.5, 30, 20):
        p40 = p40 * np.poly1d([1.0, 2e-4 * w, w * w])
    cases = {"cubic s^3+s^2+2s+1": np.poly1d([1.0, 1, 2, 1]),
             "degree 20 (stable factors)": p20, "degree 40, zeta = 1e-4": p40}
    for name, p in cases.items():
        coeffs = [Fraction(c) for c in p.coeffs]
        cert = polynomial_count(coeffs, None)
        m = cert.quarters
        n = p.order
        roots = np.abs(np.roots(p.coeffs))
        wmax = 1000.0 * roots.max()

        def f(w, p=p):
            return p(1j * w)

        def g(t, p=p, n=n):
            return sum(p.coeffs[n - k] * (1j * t) ** k * (1 - t) ** (n - k)
                       for k in range(n + 1))

        lo_w = np.log10(roots.min()) - 3
        uni = _needed(lambda N, f=f, w=wmax: _grid_count(f, np.linspace(0, w, N), N), m)
        log = _needed(lambda N, f=f, w=wmax, lo=lo_w: _grid_count(f, np.concatenate(
            [[0.0], np.logspace(lo, np.log10(w), N - 1)]), N), m)
        tt = _needed(lambda N, g=g: _grid_count(g, np.linspace(0, 1, N), N), m)
        print(f"{name:<28} {uni or '>4e6':>10} {log or '>4e6':>10} {tt or '>4e6':>10} "
              f"{cert.evaluations:>10}")
    # delayed: s + 1 + 2 e^{-10 s}; the head [0, Ω] sampled, the exact tail added to all
    M, KN, tau = [Fraction(1), Fraction(1)], [Fraction(2)], Fraction(10)
    cert, omega = _delay_count(M, KN, tau, None)
    m = cert.nearest

    def fd(w):
        return 1j * w + 1 + 2 * np.exp(-10j * w)

    om = float(omega)
    from symstab.numeric.argument import QuasiAxisPath, argument_increment

    head = argument_increment(QuasiAxisPath([(M, 0), (KN, tau)]), 0, omega)
    head_true = (head.turns[0] + head.turns[1]) / 2
    rest = m - head_true

    def counted(ws):
        phase = np.unwrap(np.angle(fd(ws)))
        return round((phase[-1] - phase[0]) * 2 / np.pi + rest)

    uni = _needed(lambda N: counted(np.linspace(0, om, N)), m)
    log = _needed(lambda N: counted(np.concatenate([[0.0], np.logspace(-4, math.log10(om),
                                                                        N - 1)])), m)
    tt = _needed(lambda N: counted((lambda t: t / (1 - t))(
        np.linspace(0, om / (1 + om), N))), m)
    print(f"{'s+1+2e^(-10s) (head to ' + str(omega) + ')':<28} {uni or '>4e6':>10} "
          f"{log or '>4e6':>10} {tt or '>4e6':>10} {cert.evaluations:>10}")
    print("(grid counts: smallest power-of-2 grid whose unwrapped phase rounds to the right "
          "count; a grid gives no warning when it is too coarse — the certified engine "
          "proves its count)")


def bench_margins(count=40, seed=11):
    try:
        import control
    except ImportError:
        return
    import mpmath

    print("\n## Gain crossovers: ||W(i w_c)| - 1| checked at 50 digits, random stable loops")
    rng = random.Random(seed)
    ctx = mpmath.mp.clone()
    ctx.dps = 50
    worst_pc = worst_ss = 0.0
    t_pc = t_ss = 0.0
    done = 0
    while done < count:
        num, den = random_loop(rng.randint(3, 12), rng, zeta=(-2, 0))
        if truth(num, den) != 0 or symstab.inertia([Fraction(c) for c in den]).right:
            continue
        done += 1

        def err(w, num=num, den=den):
            z = ctx.polyval([ctx.mpf(c) for c in num], 1j * ctx.mpf(w)) / \
                ctx.polyval([ctx.mpf(c) for c in den], 1j * ctx.mpf(w))
            return float(abs(abs(z) - 1))
        t0 = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            gm, pm, wg, wp = control.margin(control.tf(num, den))
        t_pc += time.perf_counter() - t0
        t0 = time.perf_counter()
        m = symstab.margins((num, den))
        t_ss += time.perf_counter() - t0
        if math.isfinite(wp):
            worst_pc = max(worst_pc, err(wp))
        worst_ss = max([worst_ss] + [err(w) for w in m.gain_crossovers])
    print(f"python-control margin(): worst {worst_pc:.3g}, {1e3 * t_pc / count:.2f} ms each")
    print(f"symstab margins():       worst {worst_ss:.3g}, {1e3 * t_ss / count:.2f} ms each "
          f"(every crossover, unwrapped phase, delay margin)")


def known_cases():
    try:
        import control
    except ImportError:
        return
    print("\n## Known cases")
    num, den = control.pade(10, 5)
    pade = symstab.nyquist((list(np.polymul([2.0], num)), list(np.polymul([1.0, 1.0], den))))
    exact = symstab.nyquist("2 exp(-10 s)/(s + 1)")
    print(f"2e^(-10s)/(s+1): closed-loop RHP roots with Pade(5) {pade.closed_loop_right}, "
          f"exact delay {exact.closed_loop_right}")
    sys = control.tf([1, 0.5], list(np.polymul([1, 0, 1], [1, 2])))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        resp = control.nyquist_response(sys, warn_encirclements=False, warn_nyquist=False)
    P = int(np.sum(np.real(sys.poles()) > 0))
    r = symstab.nyquist("(s + 0.5)/((s^2 + 1)(s + 2))")
    print(f"(s+0.5)/((s^2+1)(s+2)): python-control P = {P} (axis poles by round-off), "
          f"count {resp.count}; symstab k = {r.open_loop_right}, encirclements "
          f"{r.encirclements}, indentation {r.indentation}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pm = control.margin(control.tf([4], [1, 3, 3, 1]) * control.tf(*control.pade(5, 10)))[1]
    m = symstab.margins("4 exp(-5 s)/(s + 1)^3")
    print(f"4e^(-5s)/(s+1)^3: python-control phase margin {pm:.2f} deg (Pade); "
          f"symstab {m.phase_margin:.2f} deg (exact delay; unwrapped "
          f"{m.unwrapped_phase_margins[0]:.2f}), stable: {m.stable}")


def bench_peer_margins(count: int = 20, seed: int = 3) -> None:
    """symstab's margins in the peers' conventions (modulus margin included) against
    python-control's stability_margins, and the exact disk margin against
    python-control's disk_margins on a 10^4-point grid — the same loops, one run."""
    import control
    from bench_periodic import best  # the one timer of the benchmarks

    rng = random.Random(seed)
    print("\n## Margins in the peers' conventions: stability_margins and disk_margins")
    for n in (3, 6, 12):
        rows = []
        for _ in range(count):
            poles = [-rng.uniform(0.2, 5) for _ in range(n)]
            den = list(np.real(np.poly(poles)))
            num = [rng.uniform(0.5, 3) * float(np.prod(np.abs(poles))) * 0.5]
            sys_ = control.tf(num, den)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t_pc = best(lambda sys_=sys_: control.stability_margins(sys_), 3)
                w = np.logspace(-3, 3, 10_000)
                t_dpc = best(lambda sys_=sys_, w=w: control.disk_margins(sys_, w), 1)
                want = control.stability_margins(sys_)
            t_ss = best(lambda num=num, den=den: symstab.stability_margins((num, den)), 3)
            t_d = best(lambda num=num, den=den: symstab.disk_margins((num, den)), 1)
            got = symstab.stability_margins((num, den))
            agree = all(abs(a - b) <= 1e-6 * max(1, abs(b)) for a, b in
                        zip(got[:2], want[:2], strict=True) if math.isfinite(b))
            rows.append((t_ss / t_pc, t_d / t_dpc, agree))
        r1 = sorted(r[0] for r in rows)[len(rows) // 2]
        r2 = sorted(r[1] for r in rows)[len(rows) // 2]
        print(f"n = {n:2d}: stability_margins symstab/python-control median {r1:.1f}x, "
              f"disk margin exact/10^4-point grid {r2:.2g}x, gm and pm agree on "
              f"{sum(r[2] for r in rows)}/{len(rows)}")


def bench_delayed_modulus(count: int = 10, seed: int = 5) -> None:
    """The certified modulus margin of a delayed loop (branch and bound on balls) against
    what a user would otherwise do: sample |1 + L(iω)| with numpy on a dense grid (10^5
    and 10^6 points over the band) — time, and how far each sampled minimum lies above
    the certified one."""
    from bench_periodic import best

    rng = random.Random(seed)
    print("\n## Modulus margin of delayed loops: certified vs numpy sampling")
    rows = []
    for _ in range(count):
        den = list(np.real(np.poly([-rng.uniform(0.3, 3) for _ in range(3)])))
        num = [rng.uniform(0.2, 1.0) * den[-1]]
        tau = rng.uniform(0.2, 2.0)
        t_ss = best(lambda num=num, den=den, tau=tau:
                    symstab.margins((num, den), delay=tau).modulus_margin, 1)
        sm = symstab.margins((num, den), delay=tau).modulus_margin
        errs, times = [], []
        for points in (10**5, 10**6):
            w = np.linspace(0, 200, points)

            def sample(w=w, num=num, den=den, tau=tau):
                z = 1j * w
                return np.min(np.abs(1 + np.polyval(num, z) / np.polyval(den, z)
                                     * np.exp(-1j * w * tau)))
            times.append(best(sample, 3))
            errs.append((sample() - sm) / sm)
        rows.append((t_ss, *times, *errs))
    med = [sorted(r[k] for r in rows)[len(rows) // 2] for k in range(5)]
    worst = [max(r[k] for r in rows) for k in (3, 4)]
    print(f"certified: median {1e3 * med[0]:.0f} ms; numpy 10^5 points {1e3 * med[1]:.1f} ms "
          f"(ratio {med[0] / med[1]:.0f}x), 10^6 points {1e3 * med[2]:.0f} ms "
          f"(ratio {med[0] / med[2]:.1f}x)")
    print(f"sampled minimum above the certified one: worst {worst[0]:.1e} (10^5), "
          f"{worst[1]:.1e} (10^6) relative; never below it: "
          f"{all(r[3] >= -1e-12 and r[4] >= -1e-12 for r in rows)}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    if args.quick:
        bench_nyquist([10, 20], 20)
    else:
        bench_nyquist([10, 20, 30, 40], 50)
        bench_nyquist([10, 20, 30, 40], 50, seed=8, zeta=(-4, -3))
    bench_evaluations()
    bench_margins(15 if args.quick else 40)
    bench_peer_margins(5 if args.quick else 20)
    bench_delayed_modulus(4 if args.quick else 10)
    known_cases()


if __name__ == "__main__":
    main()
