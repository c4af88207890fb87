"""Floating-point frequency responses for drawings: N(z)/M(z) without overflow.

Horner's scheme overflows for |z|^n beyond 1e308 (degree 200 at |z| ≈ 35) long before
the ratio does.  For |z| > 1 both polynomials are evaluated in 1/z (reversed
coefficients) and the ratio carries z^(deg N − deg M) explicitly.  Drawing data only:
nothing here decides a count.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction

import numpy as np

__all__ = ["polynomial_ratio", "polynomial_values", "root_modulus_bounds", "bode_arrays"]


def polynomial_ratio(num: Sequence[float], den: Sequence[float], z: np.ndarray) -> np.ndarray:
    """N(z)/M(z) for coefficients highest degree first; non-finite where M(z) = 0.

    >>> polynomial_ratio([1.0], [1.0, 1.0], np.array([1j]))
    array([0.5-0.5j])
    >>> bool(np.isfinite(polynomial_ratio([1.0] * 201, [1.0] * 202, np.array([100j]))).all())
    True
    """
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    z = np.asarray(z, dtype=complex)
    out = np.empty(z.shape, dtype=complex)
    small = np.abs(z) <= 1
    with np.errstate(all="ignore"):
        out[small] = np.polyval(num, z[small]) / np.polyval(den, z[small])
        big = z[~small]
        r = 1 / big
        shift = (len(num) - 1) - (len(den) - 1)
        out[~small] = np.polyval(num[::-1], r) / np.polyval(den[::-1], r) * big ** shift
    return out


def polynomial_values(coeffs: Sequence[float], z: np.ndarray) -> np.ndarray:
    """p(z) by Horner's scheme with floating-point overflow silenced (an off-scale
    point of a drawing, inf, is not an error)."""
    with np.errstate(all="ignore"):
        return np.polyval(np.asarray(coeffs, dtype=float), z)


def _log_abs(c) -> float:
    c = Fraction(c)
    return math.log(abs(c.numerator)) - math.log(c.denominator)


def root_modulus_bounds(coeffs: Sequence) -> tuple[float, float]:
    """(lo, hi) with lo ≤ |r| ≤ hi for every non-zero root r of the polynomial
    (coefficients highest first, exact or float): Fujiwara's bound 2·max_k |a_k/a_n|^(1/k)
    and the same for the reversed polynomial, in logarithms (no overflow at any degree).

    >>> lo, hi = root_modulus_bounds([1, 3, 2])      # roots −1, −2
    >>> lo <= 1 and hi >= 2
    True
    """
    c = [x for x in coeffs]
    while c and c[-1] == 0:  # roots at 0 do not count
        c.pop()
    if len(c) < 2:
        return 1.0, 1.0

    def fujiwara(a) -> float:
        lead = _log_abs(a[0])
        n = len(a) - 1
        best = max(((_log_abs(x) - lead) / k for k, x in enumerate(a[1:], 1) if x != 0),
                   default=0.0)
        return math.log(2) + best if n else 0.0

    hi, inv = fujiwara(c), fujiwara(c[::-1])
    return math.exp(max(min(-inv, 700), -700)), math.exp(max(min(hi, 700), -700))


def bode_arrays(m, omega: Sequence[float] | None = None,
                points: int = 3000) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(ω, K·W(iω)e^{−iωτ}, unwrapped phase in degrees) for a loop's margins ``m`` (read
    duck-typed: the open loop's coefficients, gain, delay, sample time, crossovers).

    The default band runs from 1/30 of the lowest crossover to 30 × the highest (a
    delayed loop: 3 × the gain crossovers, where its phase falls without end; a discrete
    loop: up to the Nyquist frequency π/h), ``points`` log-spaced frequencies.  The phase
    is the continuous one, anchored on the certified unwrapped value at the first gain
    crossover (not on the branch ``np.unwrap`` happens to start on).  Drawing and
    tabulating data: the margins themselves are exact or certified in ``m``.
    """
    tf = m.open_loop
    num = [float(c) for c in tf.num]
    den = [float(c) for c in tf.den]
    h = None if getattr(m, "dt", None) is None else float(m.dt)
    if omega is None:
        marks = [x for x in (*m.gain_crossovers, *m.phase_crossovers) if 0 < x < np.inf]
        marks.append(1.0)
        if h is not None:
            top = np.pi / h
        elif tf.delay:  # the phase falls without end: show the crossovers that matter
            near = [x for x in (*m.gain_crossovers, m.gain_margin_frequency)
                    if 0 < x < np.inf]
            top = 3 * max(near + [1.0])
        else:
            top = max(marks) * 30
        w = np.logspace(np.log10(min(marks) / 30), np.log10(top), points,
                        endpoint=h is None)
    else:
        w = np.asarray(omega, dtype=float)
    point = np.exp(1j * w * h) if h is not None else 1j * w
    tau = float(tf.delay)
    with np.errstate(all="ignore"):
        free = float(m.gain) * polynomial_ratio(num, den, point)
        phase = np.degrees(np.unwrap(np.angle(free))) - np.degrees(w * tau)
        z = free * np.exp(-1j * w * tau) if tau else free
    if m.unwrapped_phase_margins and w.size:  # anchor on the certified unwrapped value
        k = int(np.argmin(np.abs(w - m.gain_crossovers[0])))
        if np.isfinite(phase[k]):  # (a frequency where the float response is defined)
            phase = phase + 360 * round((m.unwrapped_phase_margins[0] - 180 - phase[k]) / 360)
    return w, z, phase
