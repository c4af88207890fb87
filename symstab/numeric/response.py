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

__all__ = ["polynomial_ratio", "polynomial_values", "root_modulus_bounds"]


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
