"""Discrete open loops: Nyquist's criterion and the margins on the unit circle.

The path is z = e^{iωh}, ω ∈ [0, π/h] (and its mirror).  The bilinear map
z = (1 + w)/(1 − w) takes it to the imaginary axis, w = iν with ν = tan(ωh/2) ∈ [0, ∞),
and the outside of the circle to the right half-plane.  So the loop
L̃(w) = L((1 + w)/(1 − w)) — numerator and denominator transformed exactly, with the
denominator's degree — is a continuous loop with the same counts (open-loop poles
outside the circle = poles of L̃ right of the axis; closed-loop roots likewise), the
same gains and the same *unwrapped* phases at corresponding frequencies: every
crossover is an exact root of a real polynomial in ν, mapped back by
ω = (2/h)·atan ν.  Poles on the circle are passed on the outside (counted inside), as
the continuous contour passes axis poles on the right.  The delay margin is given in
seconds and in sample periods (MATLAB's ``allmargin`` convention for discrete loops).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import sympy as sp

from ..errors import InputError
from ..exact.circle import cayley
from ..input.models import Polynomial, TransferFunction
from ..numeric.response import polynomial_ratio

__all__ = ["bilinear_loop", "to_frequency", "discrete_samples", "discrete_result"]

W = sp.Symbol("w")


def bilinear_loop(tf: TransferFunction) -> TransferFunction:
    """L̃(w) = L((1 + w)/(1 − w)) of a discrete loop, as a continuous transfer function
    in w (exact).  A pole at z = −1 with no zero there makes L̃ improper: refused."""
    n = len(tf.den) - 1
    x = tf.var
    num = cayley(Polynomial(tuple(tf.num), x), W, degree=n)
    den = cayley(Polynomial(tuple(tf.den), x), W, degree=n)
    if num.degree > den.degree:
        raise InputError("the discrete loop has a pole at z = -1 (the Nyquist frequency "
                         "pi/h) without a zero there: its frequency response is unbounded "
                         "at the end of the path", value=tf)
    return TransferFunction(num.coeffs, den.coeffs, W, sp.Integer(0), tf.floats_converted)


class _Mapped:
    """ω = (2/h)·atan ν of an exact root ν (a RealRoot or a number), built on demand."""

    def __init__(self, root, h: sp.Expr) -> None:
        self.root, self.h = root, h

    @property
    def value(self) -> sp.Expr:
        nu = getattr(self.root, "value", self.root)
        return 2 * sp.atan(nu) / self.h


def to_frequency(nu, h: sp.Expr):
    """(2/h)·atan ν for a float ν or an exact frequency."""
    if isinstance(nu, float | int | np.floating):
        return 2 * math.atan(float(nu)) / float(h)
    return _Mapped(nu, h)


def discrete_samples(tf: TransferFunction, K, count: int = 1500) -> dict:
    """K·L(e^{iωh}) on ω ∈ (0, π/h): log-spaced (``W``) and uniform (``Wt``, t = ωh/π)."""
    h = float(tf.dt)
    num = [float(c) for c in tf.num]
    den = [float(c) for c in tf.den]

    def L(w):
        with np.errstate(all="ignore"):
            z = float(K) * polynomial_ratio(num, den, np.exp(1j * w * h))
        z[~np.isfinite(z) | (np.abs(z) > 1e6)] = np.nan
        return z
    top = math.pi / h
    w = np.logspace(math.log10(top) - 4, math.log10(top), count, endpoint=False)
    t = np.linspace(0.0, 1.0, count, endpoint=False)
    return {"omega": w, "W": L(w), "t": t, "Wt": L(t * top)}


def discrete_result(result, tf: TransferFunction, K):
    """A continuous result of L̃ (Nyquist or Margins) restated for the discrete loop:
    frequencies back in rad/s, the loop and its samples on the unit circle."""
    h = tf.dt
    if hasattr(result, "encirclements"):
        axis = tuple(2 * sp.atan(v) / h for v in result.open_loop_axis)
        caxis = tuple(2 * sp.atan(v) / h for v in result.closed_loop_axis)
        return dataclasses.replace(result, open_loop=tf, open_loop_axis=axis,
                                   closed_loop_axis=caxis, samples=discrete_samples(tf, K),
                                   omega_cut=None, hidden_modes=None, hidden_inertia=None)
    gains = tuple(to_frequency(v, h) for v in result.gain_crossovers)
    phases = tuple(to_frequency(v, h) for v in result.phase_crossovers)
    delay = None
    if result.stable:
        candidates = [math.radians(pm % 360) / w for pm, w in zip(result.phase_margins, gains,
                                                                 strict=True) if w > 0]
        delay = min(candidates) if candidates else math.inf
    data = result.modulus_data

    def modulus():  # the same values; the frequencies back on the unit circle
        if data is None:
            return None, None, ()
        v, w, minima = data()
        top = math.pi / float(h)
        back = top if w == math.inf else to_frequency(w, h)
        return v, back, tuple((to_frequency(x, h), y) for x, y in minima)
    return dataclasses.replace(
        result, open_loop=tf, gain_crossovers=gains, phase_crossovers=phases,
        delay_margin=delay, modulus_data=modulus,
        gain_crossover_roots=tuple(_Mapped(r, h) for r in result.gain_crossover_roots),
        phase_crossover_roots=tuple(_Mapped(r, h) for r in result.phase_crossover_roots),
        dt=h)
