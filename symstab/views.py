"""The words python-control and MATLAB users already know, as thin views over the
results: ``poles``, ``zeros``, ``dcgain``, ``isstable``, ``stability_margins`` (python-
control's tuple) and ``allmargin`` (MATLAB's fields).  No new engine: each is read off
:func:`symstab.stability`, :func:`symstab.margins` or the exact models.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import sympy as sp

from .algebraic.criteria import stability
from .errors import InputError, NotPolynomialError
from .exact.charpoly import charpoly_coefficients
from .exact.transfer import pole_polynomial
from .frequency.discrete import bilinear_loop, to_frequency
from .frequency.loops import delayed_min_abs_ratio, margins, min_abs_ratio, nyquist
from .input.models import StateSpace, TransferMatrix
from .input.numbers import exact_real, mp_context
from .input.parse import as_transfer_function
from .input.readers import as_transfer_matrix, is_mimo, is_model, read_model
from .options import checked
from .results import Verdict

__all__ = ["poles", "zeros", "dcgain", "isstable", "stability_margins", "allmargin",
           "disk_margins"]


def _model(sys: object, var):
    """A SISO TransferFunction, a TransferMatrix or a StateSpace, as typed."""
    if is_mimo(sys):
        return as_transfer_matrix(sys, sp.Symbol(str(var)) if var is not None else None)
    if is_model(sys):
        model = read_model(sys)
        if isinstance(model, StateSpace):
            return model
    return as_transfer_function(sys, var)


def _roots(p: sp.Poly, numeric: bool):
    if p.degree() < 1:
        return np.array([], dtype=complex) if numeric else ()
    exact = tuple(p.all_roots())
    if numeric:
        return np.array([complex(sp.N(r, 17)) for r in exact])
    return exact


@checked
def poles(sys: object, var: str | sp.Symbol | None = None, *,
          numeric: bool = False) -> tuple | np.ndarray:
    """The poles of a system, exactly (with multiplicity), every mode as typed: the roots
    of a transfer function's denominator (a shared factor is a hidden pole, not
    cancelled), the eigenvalues of a state-space A, the McMillan poles of a transfer
    matrix and its entries' hidden modes.

    Parameters
    ----------
    sys : transfer function, transfer matrix or state-space model, in any form
    var : str or Symbol, optional
    numeric : bool
        A numpy array of complex floats instead of the exact algebraic numbers.

    Returns
    -------
    tuple of sympy.Expr, or numpy.ndarray

    Examples
    --------
    >>> poles("(s - 1)/((s - 1)(s + 2))")
    (-2, 1)
    >>> poles("1/(s^2 + 1)"), poles("1/(s + 0.5)", numeric=True)
    ((-I, I), array([-0.5+0.j]))
    """
    model = _model(sys, var)
    if isinstance(model, StateSpace):
        p = sp.Poly(charpoly_coefficients(sp.Matrix(model.A))[0], sp.Symbol("lambda"))
    elif isinstance(model, TransferMatrix):
        p = pole_polynomial(sp.Matrix(model.entries), model.var) * model.hidden_factor
    else:
        p = sp.Poly(list(model.den), model.var)
    return _roots(p, numeric)


@checked
def zeros(sys: object, var: str | sp.Symbol | None = None, *,
          numeric: bool = False) -> tuple | np.ndarray:
    """The zeros of a single-input single-output system, exactly (with multiplicity): the
    roots of its numerator as typed (a hidden mode is a zero too).

    Parameters
    ----------
    sys : transfer function or SISO state-space model, in any form
    var : str or Symbol, optional
    numeric : bool
        A numpy array of complex floats instead of the exact algebraic numbers.

    Returns
    -------
    tuple of sympy.Expr, or numpy.ndarray

    Examples
    --------
    >>> zeros("(s^2 - 2)/(s^3 + 2 s + 1)")
    (-sqrt(2), sqrt(2))
    """
    if is_mimo(sys):
        raise InputError("zeros(): transmission zeros of a multi-input multi-output system "
                         "are not computed here; give one channel", value=sys)
    tf = as_transfer_function(sys, var)
    if all(c == 0 for c in tf.num):
        raise InputError("the system is zero: every point is a zero", value=sys)
    return _roots(sp.Poly(list(tf.num), tf.var), numeric)


@checked
def dcgain(sys: object, var: str | sp.Symbol | None = None) -> sp.Expr | sp.Matrix:
    """The steady-state gain W(0) (continuous) or W(1) (discrete), exactly; ``oo`` at a
    pole there (python-control gives ``inf``); a matrix for a MIMO system.

    Parameters
    ----------
    sys : system in any form
    var : str or Symbol, optional

    Returns
    -------
    sympy.Expr or sympy.Matrix

    Examples
    --------
    >>> dcgain("2 (s + 3)/(s^2 + 3 s + 2)"), dcgain("1/s")
    (3, oo)
    """
    model = _model(sys, var)
    if isinstance(model, StateSpace):
        x = sp.Symbol("s")
        M = model.transfer_matrix(x)
        at = 1 if model.dt is not None else 0
        return M.applyfunc(lambda e: _value_at(e, x, at))
    if isinstance(model, TransferMatrix):
        at = 1 if model.dt is not None else 0
        return sp.Matrix(model.shape[0], model.shape[1],
                         [_fraction_at(n, d, model.var, at) for n, d in
                          zip(model.numerators, model.denominators, strict=True)])
    x = model.var
    at = 1 if model.dt is not None else 0
    n = sp.Poly(list(model.num), x).eval(at)
    d = sp.Poly(list(model.den), x).eval(at)
    return _ratio(n, d, sp.Poly(list(model.num), x), sp.Poly(list(model.den), x), at)


def _ratio(n, d, N: sp.Poly, D: sp.Poly, at) -> sp.Expr:
    if d != 0:
        return sp.Rational(n) / d
    g = N.gcd(D)  # a shared factor at the point: its limit (the gain of what remains)
    if g.eval(at) == 0:
        N, D = sp.div(N, g)[0], sp.div(D, g)[0]
        return _ratio(N.eval(at), D.eval(at), N, D, at)
    return sp.oo if n != 0 else sp.nan


def _fraction_at(num: sp.Expr, den: sp.Expr, x: sp.Symbol, at) -> sp.Expr:
    N, D = sp.Poly(num, x), sp.Poly(den, x)
    return _ratio(N.eval(at), D.eval(at), N, D, at)


def _value_at(e: sp.Expr, x: sp.Symbol, at) -> sp.Expr:
    num, den = sp.fraction(e)
    return _fraction_at(sp.expand(num), sp.expand(den), x, at)


@checked
def isstable(sys: object, var: str | sp.Symbol | None = None) -> bool:
    """Whether a system (polynomial, matrix, transfer function or state-space model) is
    asymptotically stable — every pole in the open left half-plane (inside the unit
    circle in discrete time), exactly, hidden modes included.

    Parameters
    ----------
    sys : system in any form :func:`symstab.stability` takes
    var : str or Symbol, optional

    Returns
    -------
    bool

    Examples
    --------
    >>> isstable("s^2 + s + 1"), isstable("(s - 1)/((s - 1)(s + 2))")
    (True, False)
    >>> isstable("s^2 + s/2 + 1"), isstable("s^2 - s/2 + 1")   # a "/" in a polynomial
    (True, False)
    """
    if isinstance(sys, str) and not is_mimo(sys):
        try:  # a polynomial (or a matrix) as typed
            return stability(sys, var) is Verdict.ASYMPTOTICALLY_STABLE
        except NotPolynomialError:  # a rational function: its poles, as typed
            sys, var = as_transfer_function(sys, var), None
    return stability(sys, var) is Verdict.ASYMPTOTICALLY_STABLE


@checked
def stability_margins(L: object, var: str | sp.Symbol | None = None, *,
                      gain: object = 1, dt: object = None) -> tuple[float, ...]:
    """python-control's ``stability_margins`` tuple ``(gm, pm, sm, wpc, wgc, wms)``: the
    gain margin and its phase crossover, the phase margin (degrees) and its gain
    crossover, the modulus margin ``min |1 + L|`` and its frequency — read off
    :func:`symstab.margins` (exact crossovers, the peers' conventions).

    The modulus margin is the minimum over ω ∈ [0, ∞] (python-control takes interior
    local minima only, and reports ``inf`` when the minimum is at ω = 0 or ω → ∞; here
    ``wms`` is then 0 or ``inf``).  A delayed loop's is certified by ball arithmetic
    (relative 1e-10; ``nan`` when the loop is not strictly proper).

    Parameters
    ----------
    L : open loop in any form :func:`symstab.margins` takes
    var : str or Symbol, optional
    gain : number
    dt : number, optional

    Returns
    -------
    tuple of float

    Examples
    --------
    >>> gm, pm, sm, wpc, wgc, wms = stability_margins("10/((s - 1)(s + 2))")
    >>> gm, round(pm, 4), round(sm, 4), wpc, round(wgc, 4), round(wms, 4)
    (0.2, 16.0154, 0.2708, 0.0, 2.759, 2.8795)
    """
    m = margins(L, var, gain=gain, dt=dt)
    sm = math.nan if m.modulus_margin is None else m.modulus_margin
    wms = math.nan if m.modulus_margin_frequency is None else m.modulus_margin_frequency
    return (m.gain_margin, m.phase_margin, sm, m.gain_margin_frequency,
            m.phase_margin_frequency, wms)


@checked
def allmargin(L: object, var: str | sp.Symbol | None = None, *, gain: object = 1,
              dt: object = None) -> dict:
    """MATLAB's ``allmargin`` fields: every crossing, not only the smallest margins.

    ``GainMargin`` / ``GMFrequency`` at every −180° crossing (ω = 0 included);
    ``PhaseMargin`` / ``PMFrequency`` at every gain crossover (degrees, in (−180°, 180°]);
    ``DelayMargin`` / ``DMFrequency``: for each gain crossover the extra delay that brings
    the loop to −1 there (seconds; samples for a discrete loop, as MATLAB), ``Stable``
    the closed loop's exact verdict.

    Parameters
    ----------
    L : open loop in any form :func:`symstab.margins` takes
    var : str or Symbol, optional
    gain : number
    dt : number, optional

    Returns
    -------
    dict

    Examples
    --------
    >>> a = allmargin(([1], [1, 2, 1, 0]))       # MATLAB's tf(1, [1 2 1 0])
    >>> a["GainMargin"], a["GMFrequency"], a["Stable"]
    ([2.0], [1.0], True)
    >>> [round(p, 4) for p in a["PhaseMargin"]], [round(d, 4) for d in a["DelayMargin"]]
    ([21.3864], [0.547])
    """
    m = margins(L, var, gain=gain, dt=dt)
    delays = []
    for pm, w in zip(m.phase_margins, m.gain_crossovers, strict=True):
        d = math.radians(pm % 360) / w if w > 0 else math.inf
        delays.append(d / float(m.dt) if m.dt is not None else d)
    return {"GainMargin": list(m.gain_margins), "GMFrequency": list(m.phase_crossovers),
            "PhaseMargin": list(m.phase_margins), "PMFrequency": list(m.gain_crossovers),
            "DelayMargin": delays, "DMFrequency": list(m.gain_crossovers),
            "Stable": m.stable}


@checked
def disk_margins(L: object, var: str | sp.Symbol | None = None, *, skew: object = 0,
                 gain: object = 1) -> dict:
    """The disk margin of a SISO loop (Blight–Dailey–Gangsaas; Seiler–Packard–Gahinet;
    MATLAB ``diskmargin``, python-control ``disk_margins``), exactly located.

    With skew σ, ``α(ω) = 2|1 + L| / |(1 + σ) + (σ − 1)L|`` and α = min over ω ∈ [0, ∞] — the
    minimum of a rational function of ω, at a real root of its derivative (isolated
    exactly) or an end.  The loop tolerates every simultaneous gain and phase change in
    the disk: gains in [γmin, γmax] = [(1 − α(1 − σ)/2)/(1 + α(1 + σ)/2),
    (1 + α(1 − σ)/2)/(1 − α(1 + σ)/2)], phases up to ±acos((1 + γmin γmax)/(γmin + γmax)).
    σ = 0 is the symmetric disk (α = 1/‖S − I/2‖∞ = ``min 2|1 + L| / |1 − L|``), σ = 1 the
    modulus margin (1/‖S‖∞).  Only meaningful for a stable closed loop (``stable``).
    A discrete loop is read on the unit circle through the bilinear map (the same
    values, frequencies back in rad/s up to π/h); a delayed loop's minimum is certified
    by ball arithmetic (:func:`symstab.frequency.loops.delayed_min_abs_ratio`, relative 1e-10).

    Parameters
    ----------
    L : open loop (rational, delayed or discrete) in any form :func:`symstab.margins` takes
    var : str or Symbol, optional
    skew : number
        σ (0: symmetric; 1: the disk of S, gain increases only; −1: of T).
    gain : number

    Returns
    -------
    dict
        ``alpha``, ``frequency``, ``gain_range`` (γmin, γmax), ``gain_margin_db``
        (python-control's DGM: 20 log10 min(1/γmin, γmax)), ``phase_margin`` (degrees,
        python-control's DPM), ``stable``.

    Examples
    --------
    >>> d = disk_margins("4/(s + 1)^3")
    >>> round(d["alpha"], 6), round(d["gain_margin_db"], 4), round(d["phase_margin"], 4)
    (0.377658, 3.3201, 21.3864)
    >>> d = disk_margins("exp(-s)/(s + 1)")            # a delay: certified on balls
    >>> round(d["alpha"], 6), round(d["frequency"], 4), d["stable"]
    (0.742787, 1.8533, True)
    """
    sigma = exact_real(skew, "skew")
    tf = as_transfer_function(L, var)
    K = exact_real(gain, "gain")
    loop = bilinear_loop(tf) if tf.dt is not None else tf  # |1 + L| is the same there
    M = [Fraction(c.p, c.q) for c in map(sp.Rational, loop.den)]
    N = [K * Fraction(c.p, c.q) for c in map(sp.Rational, loop.num)]
    N = [Fraction(0)] * (len(M) - len(N)) + N
    if loop.delay:  # α(ω) = 2|M + K N e| / |(1 + σ)M + (σ − 1)K N e|, certified on balls
        if len(N) > len(M) or (N and N[0] != 0 and len(N) == len(M)):
            raise InputError("disk_margins of a delayed loop that is not strictly proper "
                             "(a neutral closed loop) is not computed", value=L)
        a, b = abs(1 + sigma), abs(1 - sigma)

        def tail(d):  # where |K N/M| ≤ δ: α ≥ 2(1 − δ)/(|1 + σ| + |1 − σ|δ)
            return math.inf if a + b * d == 0 else 2 * (1 - d) / (a + b * d)
        alpha, w, _ = delayed_min_abs_ratio(
            ([2 * m for m in M], [2 * n for n in N]),
            ([(1 + sigma) * m for m in M], [(sigma - 1) * n for n in N]),
            M, N, Fraction(loop.delay), tail)
    else:
        P = [2 * (m + n) for m, n in zip(M, N, strict=True)]
        Q = [(1 + sigma) * m + (sigma - 1) * n for m, n in zip(M, N, strict=True)]
        while len(Q) > 1 and Q[0] == 0:
            Q.pop(0)
        ctx = mp_context(30)
        alpha, w, _ = min_abs_ratio(P, Q, ctx) if any(Q) else (math.inf, math.nan, ())
    if tf.dt is not None and math.isfinite(w):
        w = to_frequency(w, tf.dt) if w != math.inf else math.pi / float(tf.dt)
    s_ = float(sigma)
    lo = (1 - alpha * (1 - s_) / 2) / (1 + alpha * (1 + s_) / 2) if math.isfinite(alpha) else 0.0
    den = 1 - alpha * (1 + s_) / 2
    # the disk's boundary circle meets the real axis at γmin and at γmax — negative when
    # α(1 + σ)/2 > 1 (the disk is then the outside of a circle: every larger gain too)
    edge = (1 + alpha * (1 - s_) / 2) / den if den != 0 and math.isfinite(alpha) else math.inf
    hi = edge if edge > 0 else math.inf
    gm = min(1 / lo if lo > 0 else math.inf, hi)
    # cos of the phase margin: where the circle meets |f| = 1, (1 + γmin γ')/(γmin + γ'),
    # γ' the second real point; it tends to γmin as γ' → ∞ (python-control writes 90°
    # there; the limit is acos γmin)
    c = lo if math.isinf(edge) else (1 + lo * edge) / (lo + edge)
    pm = math.inf if abs(c) >= 1 else math.degrees(math.acos(c))
    return {"alpha": alpha, "frequency": w, "gain_range": (lo, hi),
            "gain_margin_db": 20 * math.log10(gm) if math.isfinite(gm) else math.inf,
            "phase_margin": pm,
            "stable": nyquist(tf, gain=gain).verdict is Verdict.ASYMPTOTICALLY_STABLE}
