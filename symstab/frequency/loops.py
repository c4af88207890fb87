"""Closed loops (P13): Nyquist's criterion and the gain, phase and delay margins.

K·W(λ)·e^{−λτ} in a unit negative-feedback loop, analysed as given (a factor shared by
N and M is kept and reported); counts by the certified argument engine of
:mod:`symstab.frequency.axis`, exact crossover frequencies, unwrapped phase from the exact
low-frequency asymptote.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import partial

import numpy as np
import sympy as sp

from ..errors import DegenerateError, InputError, PrecisionError, shown
from ..exact.cauchy import inertia_of_coefficients
from ..exact.realroots import arb_to_fraction, coprime
from ..input.limits import (
    MAX_FREQUENCY,
    MAX_GRID_POINTS,
    MAX_PHASE_GRID,
    MIN_FREQUENCY,
    check_count,
    check_digits,
    check_magnitude,
)
from ..input.models import TransferFunction, as_fraction, sample_time
from ..input.numbers import exact_real, mp_context, reading_floats
from ..input.parse import as_transfer_function, coerce_number
from ..input.readers import is_mimo
from ..numeric.argument import (
    argument_increment,
    axis_parts,
    imaginary_axis,
)
from ..numeric.extremum import delayed_ratio_minimum
from ..numeric.response import bode_arrays, polynomial_ratio, root_modulus_bounds
from ..options import checked
from ..results import Inertia, Verdict, verdict_from_inertia
from .axis import (
    OMEGA,
    axis_frequencies,
    critical_delay_check,
    exact_count,
    nonnegative_roots,
    padded_sum,
    poly_of,
    polynomial_count,
    qpoly,
    quasi_count,
    refined_fractions,
    refined_roots,
    signs_on,
    values_near,
)
from .discrete import bilinear_loop, discrete_result
from .mimo import loop_at_a_time, mimo_nyquist
from .results import Bode, Margins, MimoNyquist, Nyquist, wrap_degrees

__all__ = ["nyquist", "margins", "bode", "low_frequency_quarters"]


def _loop(W, var, gain, delay, dt=None):
    """(tf, K, M, K·N, τ) of an open loop K·W·e^{−λτ}, exact (for nyquist and margins);
    with ``dt`` the loop is discrete (in z) with that sample time."""
    tf = as_transfer_function(W, var, delay=delay)
    if dt is not None:
        h = sample_time(dt)
        if h is None:
            raise InputError("dt must be a positive sample time", value=dt)
        if tf.dt is not None and tf.dt != h:
            raise InputError(f"the loop has the sample time {tf.dt}, dt={dt} says otherwise",
                             value=dt)
        if tf.delay:
            raise InputError("a delay on a discrete loop: multiply the loop by z^-d "
                             "(d samples) instead", value=delay)
        if tf.var.name == "s" and tf.dt is None:
            raise InputError(f"a loop in s was given a sample time (dt={shown(dt)}): a "
                             "discrete loop is written in z; for a continuous loop leave dt "
                             "out", value=dt)
        tf = TransferFunction(tf.num, tf.den, tf.var, sp.Integer(0), tf.floats_converted, h)
    Kf = exact_real(gain, "gain")
    K = sp.Rational(Kf.numerator, Kf.denominator)
    M = check_magnitude([as_fraction(c) for c in tf.den], "denominator coefficient")
    KN = check_magnitude([Kf * as_fraction(c) for c in tf.num], "coefficient of K N")
    return tf, K, M, KN, check_magnitude([as_fraction(tf.delay)], "delay")[0]


def _delay_count(M: list[Fraction], KN: list[Fraction], tau: Fraction, use_flint):
    """The closed loop M + K N e^{−λτ} of :func:`nyquist`: see :func:`quasi_count`."""
    return quasi_count(M, [(KN, tau)], use_flint)


def _nyquist_samples(tf: TransferFunction, K, count: int = 1500) -> dict:
    num = [float(c) for c in tf.num]
    den = [float(c) for c in tf.den]
    tau = float(tf.delay)
    def W(w):
        with np.errstate(all="ignore"):  # a pole on the axis: an off-scale point
            z = float(K) * polynomial_ratio(num, den, 1j * w) * np.exp(-1j * w * tau)
        z[~np.isfinite(z) | (np.abs(z) > 1e6)] = np.nan
        return z
    r_lo, r_hi = root_modulus_bounds(tf.den)
    lo = max(1e-3 * max(min(r_lo, 1.0), 1e-6), 1e-6)
    hi = 1e3 * max(r_hi, 1.0)
    w = np.logspace(np.log10(lo), np.log10(hi), count)
    t = np.linspace(0.0, 1.0, count, endpoint=False)
    wt = t / (1 - t)
    return {"omega": w, "W": W(w), "t": t, "Wt": W(wt)}


@checked
def nyquist(W: object, var: str | sp.Symbol | None = None, *, gain: object = 1,
            delay: object = 0, method: str = "auto", use_flint: bool | None = None,
            feedback: object = None, dt: object = None,
            floats: str = "binary") -> Nyquist | MimoNyquist:
    """Nyquist's criterion (P13) for K·W(λ)·e^{−λτ} in a unit negative-feedback loop.

    The closed loop is asymptotically stable iff the Nyquist plot encircles −1
    counter-clockwise k times (ω from −∞ to ∞; k/2 times for ω ≥ 0), k the number of
    open-loop poles in the right half-plane.  Here: k by exact inertia of M; the
    closed-loop count Z by the certified argument increment of M + K·N·e^{−λτ} along
    the imaginary axis (finitized for a polynomial; with an exact tail past Ω for a
    delay); encirclements = k − Z, the increment of arg(1 + K W e^{−λτ}) =
    arg(M + K N e^{−λτ}) − arg M along the contour, M's part being exact.

    Parameters
    ----------
    W : str, sympy expression, (num, den) pair, python-control or sympy TransferFunction
        The open loop N/M (coefficient pairs **highest degree first**), proper; an
        exact delay factor ``exp(-tau s)`` may be part of an expression.
    var : str or Symbol, optional
        The Laplace variable when an expression has several symbols.
    gain : number
        K (exact; floats are read as the binary rationals they hold).
    delay : number
        An extra delay τ ≥ 0: the loop is K·W(λ)·e^{−λτ}, no Padé approximation.
    method : {"auto", "certified"}
        For a rational loop, ``"auto"`` takes the increment of arg(M + K N) exactly from
        the closed loop's exact inertia (the Cauchy index; no sampling), ``"certified"``
        from the ball engine along the finitized axis (the independent cross-check).
        With a delay both use the certified engine and its exact tail.
    use_flint : bool, optional
        Force or forbid python-flint balls (same answers).
    feedback : matrix, optional
        For a multi-input multi-output loop (a transfer matrix as rows
        ``"1/(s+1), 2/(s+3); 0, 1/(s+2)"``, nested lists, a sympy Matrix, a
        python-control or sympy transfer matrix, a state-space model with several inputs
        or outputs): u = −K y with this K (default the identity), and the generalized
        Nyquist criterion (:func:`symstab.frequency.mimo.mimo_nyquist`).
    dt : number, optional
        A discrete loop in z with this sample time (a model with a sample time is
        discrete by itself): the path is the unit circle z = e^{iωh}, ω ∈ [0, π/h], the
        counts are outside the circle (:mod:`symstab.frequency.discrete`).
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

    Returns
    -------
    Nyquist or MimoNyquist
        ``open_loop_right`` k, ``encirclements``, ``closed_loop_right`` Z, ``verdict``.

    Examples
    --------
    >>> r = nyquist("2 exp(-10 s)/(s + 1)")
    >>> r.open_loop_right, r.encirclements, r.closed_loop_right, r.verdict.name
    (0, -6, 6, 'UNSTABLE')
    >>> r = nyquist("(s + 0.5)/((s^2 + 1)(s + 2))")
    >>> r.open_loop_axis, r.indentation, r.closed_loop_right
    ((1,), 'right', 0)
    """
    with reading_floats(floats):
        if is_mimo(W) or feedback is not None:
            if coerce_number(gain)[0] != 1 or coerce_number(delay)[0] != 0:
                raise InputError("a multi-input multi-output loop takes feedback=K (no gain= "
                                 "or delay=)", value=W)
            return mimo_nyquist(W, var, feedback=feedback, method=method, use_flint=use_flint)
        if method not in ("auto", "certified"):
            raise InputError(f"unknown method {shown(method)}: use auto or certified", value=method)
        tf, K, M, KN, tau = _loop(W, var, gain, delay, dt)
        if tf.dt is not None:
            r = nyquist(bilinear_loop(tf), gain=K, method=method, use_flint=use_flint)
            return discrete_result(r, tf, K)
        x = tf.var
        hidden = _hidden_modes(tf)
        den = poly_of(M, x)
        inertia_m, _ = inertia_of_coefficients(den.coeffs)
        k = inertia_m.right
        open_axis = axis_frequencies(den) if inertia_m.imaginary else ()
        samples = _nyquist_samples(tf, K)
        omega_cut = None
        if tau == 0:
            CL, cl, inertia, simple = _closed_loop(M, KN, x, K, gain, W)
            if inertia.imaginary:  # roots on the axis: no count of the contour, the verdict
                return Nyquist(tf, K, k, open_axis, None, inertia.right, axis_frequencies(cl),
                               verdict_from_inertia(inertia, simple), None, None, samples,
                               *hidden)
            cert = exact_count(CL, use_flint, inertia) if method == "auto" else \
                polynomial_count(CL, use_flint)
            m, n = cert.quarters, len(CL) - 1
        else:
            if Fraction(M[-1]) + KN[-1] == 0:
                return Nyquist(tf, K, k, open_axis, None, None, (sp.Integer(0),),
                               _delay_zero_verdict(), None, None, samples, *hidden)
            critical_delay_check(M, KN, tau)
            cert, omega = _delay_count(M, KN, tau, use_flint)
            omega_cut = sp.Rational(omega.numerator, omega.denominator)
            n = len(M) - 1
            m = cert.nearest
            if cert.margin <= 0 or (n - m) % 2:
                raise PrecisionError(f"the closed-loop count is not certain (m in {cert.turns})",
                                     value=cert.turns)
        Z = (n - m) // 2
        verdict = Verdict.ASYMPTOTICALLY_STABLE if Z == 0 else Verdict.UNSTABLE
        return Nyquist(tf, K, k, open_axis, k - Z, Z, (), verdict, cert, omega_cut, samples,
                       *hidden)


def _closed_loop(M, KN, x, K, gain, W):
    """M + K·N of a rational loop: (coefficients, Polynomial, exact inertia, whether its
    axis roots are simple); DegenerateError when it loses its leading term or is a
    constant."""
    CL = padded_sum(M, KN)
    if len(CL) < len(M):
        raise DegenerateError(f"the closed loop loses its leading term at K = {K} "
                              "(K·N cancels the leading coefficient of M)", value=gain)
    if len(CL) < 2:
        raise DegenerateError("the closed loop is a constant", value=W)
    cl = poly_of(CL, x)
    inertia, simple = inertia_of_coefficients(cl.coeffs)
    return CL, cl, inertia, simple


def _hidden_modes(tf: TransferFunction) -> tuple[sp.Expr | None, Inertia | None]:
    """The factor N and M share (monic, exact: the model's ``hidden_factor``) and its
    inertia; (None, None) if coprime.

    The loop is analysed as given: the closed-loop polynomial M + K·N keeps the shared
    factor, so the verdict is of internal stability, hidden modes included."""
    g = tf.hidden_factor
    if g.degree() < 1:
        return None, None
    inertia, _ = inertia_of_coefficients(tuple(g.all_coeffs()))
    return g.as_expr(), inertia


def _delay_zero_verdict() -> Verdict:
    raise PrecisionError("the closed loop has the root λ = 0 (M(0) + K N(0) = 0); with a "
                         "delay the rest of the count is left to the delay module",
                         value=0)


def _lowest_sign(q: sp.Poly) -> int:
    c = next(c for c in reversed(q.all_coeffs()) if c != 0)
    return 1 if c > 0 else -1


class _Phase:
    """The continuous phase of P(iω) for ω > 0, P real (coefficients highest first).

    P = A·P0 with A(λ) = i^d·G(−iλ), G = gcd(Re P(iω), Im P(iω)) (the axis roots):
    A(iω) = i^d·G(ω) has phase dπ/2 + arg sign G(0+) and gains +π at each positive root
    of G passed (the contour goes round it on the right); P0 has no axis root and its
    phase is arg P0(0) plus the certified increment of the engine.
    """

    def __init__(self, coeffs: list[Fraction], use_flint) -> None:
        self.use_flint = use_flint
        u, v = axis_parts(coeffs)
        if coprime(u, v):  # no root on the axis (the usual case): no jumps
            self.p0 = list(coeffs)
            self.start = 0 if self.p0[-1] > 0 else 2
            self.jumps = []
            self.path = imaginary_axis(self.p0)
            return
        pu, pv = qpoly(u), qpoly(v)
        G = pu.gcd(pv) if not (pu.is_zero or pv.is_zero) else (pv if pu.is_zero else pu)
        d = G.degree()
        if d == 0:  # no root on the axis (the usual case): P0 = P/G, no jumps
            g = as_fraction(G.LC())
            self.p0 = [c / g for c in coeffs]
            self.start = (0 if g > 0 else 2) + (0 if self.p0[-1] > 0 else 2)
            self.jumps = []
            self.path = imaginary_axis(self.p0)
            return
        x = sp.Dummy("x")
        P = sp.Poly([sp.Rational(c.numerator, c.denominator) for c in coeffs], x, domain=sp.QQ)
        A = sp.Poly(sp.expand(sp.I**d * G.as_expr().subs(OMEGA, -sp.I * x)), x)
        P0, rem = P.div(A.set_domain(sp.QQ))
        assert rem.is_zero
        self.p0 = [as_fraction(c) for c in P0.all_coeffs()]
        self.start = d + (0 if _lowest_sign(G) > 0 else 2) + (0 if self.p0[-1] > 0 else 2)
        self.jumps = [(r, m) for f, m in G.sqf_list()[1] for r in nonnegative_roots(f)
                      if r.lo > 0 or r.value != 0]
        self.path = imaginary_axis(self.p0)

    def quarters_at(self, w: Fraction) -> float:
        """φ(w)·2/π (a float; the increment certified to ~1e-15)."""
        q = float(self.start)
        for r, m in self.jumps:
            if r.hi < w:
                q += 2 * m
        if len(self.p0) > 1:
            cert = argument_increment(self.path, 0, w, use_flint=self.use_flint)
            q += (cert.turns[0] + cert.turns[1]) / 2
        return q


def low_frequency_quarters(num: list[Fraction], den: list[Fraction]) -> int:
    """The exact low-frequency asymptote of the phase of N(iω)/M(iω), in quarter turns.

    N(iω)/M(iω) ≈ c·(iω)^(z_N − z_M) as ω → 0+, with z the number of roots at the origin
    and c the ratio of the lowest non-zero coefficients: the phase starts at
    (z_N − z_M)·90°, plus 180° when c < 0 (MATLAB's and the textbooks' Bode convention:
    −90° per integrator, +90° per differentiator, +180° for a negative gain).

    Examples
    --------
    >>> low_frequency_quarters([Fraction(1)], [Fraction(1), Fraction(1), Fraction(0), Fraction(0)])
    -2
    >>> low_frequency_quarters([Fraction(-2)], [Fraction(1), Fraction(1)])
    2
    """
    def split(c: list[Fraction]) -> tuple[int, Fraction]:
        z = 0
        while c[len(c) - 1 - z] == 0:
            z += 1
        return z, c[len(c) - 1 - z]

    zn, cn = split(num)
    zm, cm = split(den)
    return zn - zm + (2 if (cn > 0) != (cm > 0) else 0)


@checked
def margins(W: object, var: str | sp.Symbol | None = None, *, gain: object = 1,
            delay: object = 0, digits: int = 15, use_flint: bool | None = None,
            channel: int | None = None, dt: object = None,
            floats: str = "binary") -> Margins:
    """Gain, phase and delay margins of K·W(λ)·e^{−λτ}, every crossover, in the
    conventions of MATLAB ``margin``/``allmargin`` and python-control
    ``stability_margins`` (and the unwrapped phase beside them).

    Parameters
    ----------
    W : str, sympy expression, (num, den) pair, python-control or sympy TransferFunction
        The open loop (coefficient pairs **highest degree first**).
    var : str or Symbol, optional
    gain : number
        K.
    delay : number
        Extra delay τ ≥ 0.
    digits : int
        Digits to which crossover frequencies are refined.
    use_flint : bool, optional
    channel : int, optional
        For a multi-input multi-output loop: the loop-at-a-time margins of this channel
        (0-based), the loop broken there with every other loop closed
        (:func:`symstab.frequency.mimo.loop_at_a_time`).
    dt : number, optional
        A discrete loop in z with this sample time: crossovers in rad/s on
        ω ∈ (0, π/h), exact through the bilinear map; the delay margin in seconds
        (``delay_margin``) and in samples (``delay_margin_samples``).
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

    Returns
    -------
    Margins
        Every gain crossover with its unwrapped phase margin, every phase crossover with
        its gain margin, the delay margin and whether the closed loop is stable.

    Examples
    --------
    >>> m = margins("4 exp(-5 s)/(s + 1)^3")
    >>> [round(w, 6) for w in m.gain_crossovers], [round(p, 2) for p in m.phase_margins]
    ([1.232819], [33.97])
    >>> [round(p, 2) for p in m.unwrapped_phase_margins], m.stable, m.delay_margin
    ([-326.03], False, None)
    >>> m = margins("2/(s - 1)")     # as MATLAB margin and python-control report it
    >>> round(m.phase_margin, 6), m.gain_margin, m.gain_margin_frequency, m.stable
    (60.0, 0.5, 0.0, True)
    >>> m = margins("1/(s + 1)^3", gain=4)
    >>> round(m.gain_margin, 12), m.exact_phase_crossovers
    (2.0, (sqrt(3),))
    """
    with reading_floats(floats):

        digits = check_digits(digits)
        if channel is not None or is_mimo(W):
            if channel is None:
                raise InputError("a multi-input multi-output loop: give channel=i for the "
                                 "loop-at-a-time margins of channel i", value=W)
            W, var = loop_at_a_time(W, channel, var), None
        tf, K, M, KN, tau = _loop(W, var, gain, delay, dt)
        if K == 0:
            raise InputError(f"gain must be a non-zero number, got {shown(gain)}", value=gain)
        if tf.dt is not None:
            m = margins(bilinear_loop(tf), gain=K, digits=digits, use_flint=use_flint)
            return discrete_result(m, tf, K)
        ctx = mp_context(digits + 25)
        mu, mv = (qpoly(c) for c in axis_parts(M))
        nu, nv = (qpoly(c) for c in axis_parts(KN))
        mabs, nabs = mu**2 + mv**2, nu**2 + nv**2
        m_c = [ctx.mpf(c.numerator) / c.denominator for c in M]
        n_c = [ctx.mpf(c.numerator) / c.denominator for c in KN]
        t = ctx.mpf(tau.numerator) / tau.denominator

        def loop(w):
            return ctx.polyval(n_c, 1j * w) / ctx.polyval(m_c, 1j * w) * ctx.exp(-1j * w * t)

        # gain crossovers: exact roots of |M|² − |K N|², refined
        h = mabs - nabs
        crossings = [r for r in nonnegative_roots(h) if r.hi > 0 and not r.is_zero] \
            if not h.is_zero else []
        gains_w = refined_roots(h, crossings, ctx)
        phase_n, phase_m = _Phase(KN, use_flint), _Phase(M, use_flint)
        start = low_frequency_quarters(KN, M)
        margins_deg = []
        for w in gains_w:
            b = Fraction(ctx.nstr(w, digits + 20, strip_zeros=False).replace("mpf", ""))
            q = (start + (phase_n.quarters_at(b) - phase_n.start)
                 - (phase_m.quarters_at(b) - phase_m.start))
            phi = q * ctx.pi / 2 - w * t
            margins_deg.append(float(180 + phi * 180 / ctx.pi))
        # phase crossovers: K W(iω) real negative
        if tau == 0:
            im = nv * mu - nu * mv  # Im(K N · conj M)
            roots = []
            if not im.is_zero:  # not where M(iω) = 0 (axis poles) or N(iω) = 0 (W = 0)
                bad = {r.value for r in nonnegative_roots(im.gcd(mabs * nabs))}
                roots = [r for r in nonnegative_roots(im)
                         if r.hi > 0 and not r.is_zero and not (bad and r.value in bad)]
            # there K W(iω) is real, of the sign of Re(K N · conj M), and 1/|K W| = |M|/|K N|:
            # real polynomials in ω (no complex evaluation of the loop)
            re_poly = nu * mu + nv * mv
            signs = signs_on(re_poly, [r.tight or (r.lo, r.hi) for r in roots])
            if signs is not None:  # where Re > 0 for certain: no phase crossover to refine
                roots = [r for r, sign in zip(roots, signs, strict=True) if sign <= 0]
            re = [ctx.mpf(c.p) / c.q for c in re_poly.all_coeffs()]
            m2 = [ctx.mpf(c.p) / c.q for c in mabs.all_coeffs()]
            n2 = [ctx.mpf(c.p) / c.q for c in nabs.all_coeffs()]
            exact_pc, phase_w, gain_margins = [], [], []
            xs = refined_fractions(im, roots, ctx.prec + 8)
            near = values_near((re_poly, mabs, nabs), xs, ctx.prec + 8) or [None] * len(xs)
            for r, x, balls in zip(roots, xs, near, strict=True):
                w = ctx.mpf(x.numerator) / x.denominator
                if balls is not None and 0 not in balls[0] and 0 not in balls[2]:
                    negative = balls[0] < 0
                    gm = math.sqrt(arb_to_fraction(balls[1].mid())
                                   / arb_to_fraction(balls[2].mid()))
                else:  # without flint (or a ball too wide): mpmath at the same digits
                    negative = ctx.polyval(re, w) < 0
                    gm = float(ctx.sqrt(ctx.polyval(m2, w) / ctx.polyval(n2, w)))
                if negative:
                    exact_pc.append(r)
                    phase_w.append(w)
                    gain_margins.append(gm)
        else:
            exact_pc, phase_w = [], _delay_phase_crossovers(loop, mabs, nabs, tau, ctx)
            gain_margins = [float(1 / abs(loop(w))) for w in phase_w]
        if M[-1] != 0 and KN[-1] != 0 and (KN[-1] > 0) != (M[-1] > 0):
            # the DC gain K N(0)/M(0) is finite and negative: a phase crossover at ω = 0
            # (MATLAB and python-control count it; 2/(s − 1) has Gm = 0.5 there)
            exact_pc.insert(0, sp.Integer(0))
            phase_w.insert(0, ctx.mpf(0))
            gain_margins.insert(0, float(abs(Fraction(M[-1]) / Fraction(KN[-1]))))
        if tau == 0:  # the closed loop's exact inertia is the verdict (as in nyquist)
            _, _, inertia, simple = _closed_loop(M, KN, tf.var, K, gain, W)
            verdict = verdict_from_inertia(inertia, simple)
        else:
            verdict = nyquist(tf, gain=K, use_flint=use_flint).verdict
        stable = verdict is Verdict.ASYMPTOTICALLY_STABLE
        modulus = partial(_modulus_margin, M, KN, mabs, ctx) if tau == 0 else \
            partial(delayed_min_abs_ratio, (M, KN), (M, [Fraction(0)]), M, KN, tau,
                    lambda d: 1 - d, use_flint)
        delay_margin = None
        if stable:
            candidates = [float(((ctx.mpf(pm) * ctx.pi / 180) % (2 * ctx.pi)) / w)
                          for pm, w in zip(margins_deg, gains_w, strict=True)]
            delay_margin = min(candidates) if candidates else float("inf")
        return Margins(tf, K, tuple(float(w) for w in gains_w),
                       tuple(wrap_degrees(pm) for pm in margins_deg),
                       tuple(float(w) for w in phase_w), tuple(gain_margins), delay_margin, stable,
                       tuple(crossings), tuple(exact_pc), digits,
                       unwrapped_phase_margins=tuple(margins_deg), modulus_data=modulus)


@checked
def bode(W: object, var: str | sp.Symbol | None = None, *, gain: object = 1,
         delay: object = 0, dt: object = None, omega: object = None, points: int = 1000,
         channel: int | None = None, floats: str = "binary") -> Bode:
    """The frequency response of K·W(iω)e^{−iωτ} (MATLAB ``bode``, python-control
    ``frequency_response``) with the loop's :func:`margins`.

    Parameters
    ----------
    W, var, gain, delay, dt, channel, floats
        As for :func:`margins`.
    omega : sequence of float, optional
        The frequencies (rad/s, positive); by default ``points`` log-spaced frequencies
        from 1/30 of the lowest crossover to 30 × the highest (a discrete loop: up to
        the Nyquist frequency π/h).
    points : int
        How many default frequencies (at most 1,000,000).

    Returns
    -------
    Bode
        ``omega``, ``response`` (complex), ``magnitude``, ``magnitude_db``, ``phase``
        (unwrapped, degrees, anchored on the certified phase at the gain crossover),
        ``wrapped_phase``, ``margins``, ``to_numpy()`` and ``plot()`` (two panels with the
        margins marked).

    Examples
    --------
    >>> b = bode("1/(s (s + 1) (s + 2))", omega=[0.1, 1, 10])
    >>> [round(float(x), 4) for x in b.magnitude], [round(float(p), 2) for p in b.phase]
    ([4.969, 0.3162, 0.001], [-98.57, -161.57, -252.98])
    >>> round(b.margins.gain_margin, 6), round(b.margins.phase_margin, 4)
    (6.0, 53.4108)
    """
    m = margins(W, var, gain=gain, delay=delay, dt=dt, channel=channel, floats=floats)
    points = check_count(points, "points", MAX_GRID_POINTS, low=2)
    if omega is not None:
        omega = _frequencies(omega)
    w, z, phase = bode_arrays(m, omega, points)
    return Bode(m, w, z, phase)


def _frequencies(omega: object) -> np.ndarray:
    """A user's frequencies as a 1-D float array: positive, finite, at most
    ``MAX_GRID_POINTS`` of them (no strings, no nested lists)."""
    if isinstance(omega, str | bytes | bytearray | dict) or isinstance(omega, bool):
        raise InputError(f"omega must be a sequence of positive frequencies, got "
                         f"{shown(omega)}", value=omega)
    try:
        values = np.asarray(omega, dtype=float)
    except (TypeError, ValueError, OverflowError) as exc:
        raise InputError(f"omega must be a sequence of positive frequencies, got "
                         f"{shown(omega)}", value=omega) from exc
    values = np.atleast_1d(values)
    if values.ndim != 1 or not values.size:
        raise InputError("omega must be a non-empty one-dimensional sequence of "
                         "frequencies", value=omega)
    if values.size > MAX_GRID_POINTS:
        raise InputError(f"omega has {values.size} frequencies, beyond the documented "
                         f"{MAX_GRID_POINTS}", value=omega)
    if not (np.isfinite(values).all() and (values > 0).all()):
        raise InputError("omega must be positive finite frequencies (rad/s)", value=omega)
    if values.min() < MIN_FREQUENCY or values.max() > MAX_FREQUENCY:
        raise InputError(f"omega must be within [{MIN_FREQUENCY:g}, {MAX_FREQUENCY:g}] rad/s "
                         "(the documented range: beyond, the response leaves double "
                         "precision)", value=omega)
    return values


def _modulus_margin(M: list[Fraction], KN: list[Fraction], mabs: sp.Poly, ctx):
    """(sm, ω, interior minima) of ``|1 + K W(iω)| = |M + K N| / |M|`` over ω ∈ [0, ∞]: see
    :func:`min_abs_ratio`.  The interior local minima are what python-control's
    ``stability_margins`` reports the smallest of."""
    return min_abs_ratio(padded_sum(M, KN), M, ctx)


def min_abs_ratio(P: list[Fraction], Q: list[Fraction], ctx) -> tuple[float, float, tuple]:
    """(min, ω, interior minima) of ``|P(iω)/Q(iω)|`` over ω ∈ [0, ∞] for real polynomials P,
    Q (coefficients highest degree first), exactly located: |P/Q|² = A/B with A = |P|²,
    B = |Q|² polynomials in ω; the critical points are the real roots of A′B − AB′
    (isolated exactly, refined to the context's precision), compared with the ends ω = 0
    and ω → ∞ (a limit: the frequency is then ``inf``).  0 where P has an axis root;
    the interior local minima (A′B − AB′ from − to +) as (ω, value).

    >>> import mpmath
    >>> from fractions import Fraction as F
    >>> v, w, _ = min_abs_ratio([F(1), F(3), F(3), F(5)], [F(1), F(3), F(3), F(1)],
    ...                         mpmath.mp.clone())
    >>> round(v, 12), round(w, 12)            # |1 + 4/(s + 1)^3| at its minimum, √2
    (0.333333333333, 1.414213562373)
    """
    pu, pv = (qpoly(c) for c in axis_parts(P))
    A = pu**2 + pv**2
    if A.is_zero:
        return 0.0, 0.0, ()
    qu, qv = (qpoly(c) for c in axis_parts(Q))
    B = qu**2 + qv**2
    zeros = nonnegative_roots(A)
    D = A.diff(OMEGA) * B - A * B.diff(OMEGA)
    a2 = [ctx.mpf(c.p) / c.q for c in A.all_coeffs()]
    b2 = [ctx.mpf(c.p) / c.q for c in B.all_coeffs()]
    candidates = []
    if B.eval(0) != 0:
        candidates.append((float(ctx.sqrt(ctx.mpf(A.eval(0).p) / A.eval(0).q /
                                          (ctx.mpf(B.eval(0).p) / B.eval(0).q))), 0.0))
    if A.degree() == B.degree():
        candidates.append((float(ctx.sqrt(ctx.mpf(A.LC().p) / A.LC().q /
                                          (ctx.mpf(B.LC().p) / B.LC().q))), math.inf))
    minima = []
    if not D.is_zero and D.degree() > 0:
        roots = [r for r in nonnegative_roots(D) if r.hi > 0 and not r.is_zero]
        d2 = [ctx.mpf(c.p) / c.q for c in D.diff(OMEGA).all_coeffs()]
        for w in refined_roots(D, roots, ctx):
            b = ctx.polyval(b2, w)
            if b == 0:
                continue
            v = ctx.sqrt(ctx.polyval(a2, w) / b)
            candidates.append((float(v), float(w)))
            if ctx.polyval(d2, w) > 0:
                minima.append((float(w), float(v)))
    if zeros:  # P = 0 on the axis
        return 0.0, float(refined_roots(A, zeros[:1], ctx)[0]), tuple(minima)
    if not candidates:
        return math.inf, math.nan, tuple(minima)
    value, w = min(candidates, key=lambda c: (c[0], c[1]))
    return value, w, tuple(minima)


def delayed_min_abs_ratio(num: tuple, den: tuple, M: list[Fraction], KN: list[Fraction],
                          tau: Fraction, tail, use_flint: bool | None = None) -> tuple:
    """(min, ω, interior minima) over ω ∈ [0, ∞] of ``|A + B e^{−iωτ}| / |C + D e^{−iωτ}|``
    (``num = (A, B)``, ``den = (C, D)``) for a delayed loop K N e^{−sτ}/M, certified: the
    band [0, Ω] with ``|K N/M| ≤ δ`` beyond Ω (Ω bounds the real roots of
    ``|M|² − |K N|²/δ²``, exactly) is enclosed by branch and bound on balls
    (:func:`~symstab.numeric.extremum.delayed_ratio_minimum`, relative 1e-10), and the
    tail by ``tail(δ)``, a lower bound of the ratio where ``|K N/M| ≤ δ``.  δ = 10⁻³,
    then 10⁻⁶ when the band's minimum does not beat the tail's bound; when neither does,
    the infimum is within δ of its value at ∞ and that limit is returned (frequency
    ``inf``).  None for a loop that is not strictly proper (a neutral closed loop).

    >>> from fractions import Fraction as F
    >>> v, w, _ = delayed_min_abs_ratio(([F(1), F(1)], [F(1)]), ([F(1), F(1)], [F(0)]),
    ...                                 [F(1), F(1)], [F(1)], F(1), lambda d: 1 - d)
    >>> round(v, 9), round(w, 6)                  # |1 + e^{-iω}/(iω + 1)|
    (0.544443658, 1.883029)
    """
    while len(KN) > 1 and KN[0] == 0:
        KN = KN[1:]
    if len(KN) >= len(M):
        return None, None, ()
    mu, mv = (qpoly(c) for c in axis_parts(M))
    nu, nv = (qpoly(c) for c in axis_parts(KN))
    mabs, nabs = mu**2 + mv**2, nu**2 + nv**2
    limit = float(tail(0))
    # a loop that stays tiny on the whole axis: the largest |K N/M| (exactly located, as
    # for a rational loop) bounds how far the ratio is from its value at ∞

    peak = min_abs_ratio(M, KN, mp_context(15))[0]  # min |M/(K N)| = 1/max |K N/M|
    if 0 < peak < math.inf and \
            abs(limit - float(tail(Fraction(1) / Fraction(peak)))) <= 1e-10 * limit:
        return limit, math.inf, ()
    best = None
    for delta in (Fraction(1, 1000), Fraction(1, 10**6)):
        small = mabs - nabs * sp.Rational(1, delta**2)
        top = max((r.hi for r in nonnegative_roots(small)), default=Fraction(1))
        top = max(Fraction(top), Fraction(1)) * Fraction(101, 100)
        if best is not None and top * tau / (math.pi / 2) > MAX_PHASE_GRID:
            break
        enc = delayed_ratio_minimum(num, den, tau, top, use_flint=use_flint)
        best = (math.sqrt(enc.upper), enc.omega)
        if best[0] < float(tail(delta)):  # certified: the band holds the minimum
            v, w = best
            return v, w, ((w, v),) if w > 0 else ()
    v, w = best
    if v < limit:
        return v, w, ((w, v),) if w > 0 else ()
    return limit, math.inf, ()


def _delay_phase_crossovers(loop, mabs, nabs, tau: Fraction, ctx) -> list:
    """ω > 0 with K W(iω)e^{−iωτ} real negative, where |K W| ≥ 1e-3 (beyond, gain margins
    exceed 1000): bracketed on a grid finer than the delay's period, then refined.  Not
    certified (the phase is transcendental); the docs say so."""
    small = mabs - 10**6 * nabs
    top = max((r.hi for r in nonnegative_roots(small)), default=Fraction(1))
    top = float(max(top, Fraction(1))) * 1.01
    step = min(np.pi / (16 * float(tau)), top / 4000)
    if top / step > MAX_PHASE_GRID:
        raise InputError(f"the delayed loop turns {top * float(tau) / (2 * np.pi):.3g} times "
                         f"before |K W| < 1e-3: its phase crossovers would need "
                         f"{top / step:.3g} samples, beyond the documented {MAX_PHASE_GRID} "
                         "(a smaller gain or delay; nyquist gives the verdict)", value=tau)
    grid = np.arange(step, top + step, step)
    vals = [ctx.im(loop(ctx.mpf(w))) for w in grid]
    out = []
    for k in range(len(grid) - 1):
        (a, fa), (b, fb) = (grid[k], vals[k]), (grid[k + 1], vals[k + 1])
        if fa == 0 or fa * fb < 0:
            w = ctx.findroot(lambda x: ctx.im(loop(x)), (ctx.mpf(a), ctx.mpf(b)),
                             solver="anderson") if fa != 0 else ctx.mpf(a)
            if ctx.re(loop(w)) < 0:
                out.append(w)
    return out


