r"""The difference polynomial of a neutral equation with commensurate delays.

The roots of f(λ) = P0(λ) + Σ_j P_j(λ) e^{−λτ_j} with deg P_j = deg P0 approach those of
the difference operator 1 + Σ_j b_j e^{−λτ_j} (b_j = q_j,n/p_n); when the delays are
commensurate, τ_j = k_j·h, it is the polynomial D(z) = 1 + Σ_j b_j z^{k_j} in
z = e^{−λh}, whose roots z_k put the chains at Re λ → −ln\|z_k\|/h.  Structure only: the
criteria locate the roots (:mod:`symstab.frequency.neutral`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import sympy as sp

from .limits import MAX_DIFFERENCE_DEGREE

__all__ = ["DifferencePolynomial", "difference_polynomial"]


@dataclass(frozen=True)
class DifferencePolynomial:
    """D(z) = 1 + Σ_j b_j z^{k_j} of commensurate neutral delays τ_j = k_j·h: the step
    ``h`` (exact), the powers ``k`` and the coefficients of D, highest degree first."""

    h: object
    k: tuple[int, ...]
    coeffs: tuple[Fraction, ...]

    def text(self, var: object = "s") -> str:
        """D as typed: ``1 - 3/2*z + 9/10*z^2 (z = exp(-h*s))``."""
        K = len(self.coeffs) - 1
        terms = [f"{c}" + (f"*z^{K - i}" if K - i > 1 else "*z" if K - i == 1 else "")
                 for i, c in enumerate(self.coeffs) if c]
        h = "" if self.h == 1 else f"{self.h}*"
        return " + ".join(reversed(terms)).replace("+ -", "- ") + f" (z = exp(-{h}{var}))"

    def scaled(self, rho: Fraction) -> list[Fraction]:
        """The coefficients of D(ρz)."""
        K = len(self.coeffs) - 1
        return [c * rho ** (K - i) for i, c in enumerate(self.coeffs)]


def _exact(x) -> sp.Expr:
    """A model's exact number (a sympy number, a Fraction or an int) as a sympy number."""
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    return sp.Integer(x) if isinstance(x, int) else x


def difference_polynomial(ops) -> DifferencePolynomial | None:
    """The difference polynomial of the neutral terms ``ops`` = ((τ_j, b_j), …), or None
    when a ratio τ_j/τ_1 is irrational, a b_j is not rational, or the degree passes
    MAX_DIFFERENCE_DEGREE.

    >>> d = difference_polynomial([(sp.Integer(1), sp.Rational(-3, 2)),
    ...                            (sp.Integer(2), sp.Rational(9, 10))])
    >>> d.h, d.k, [str(c) for c in d.coeffs]
    (1, (1, 2), ['9/10', '-3/2', '1'])
    """
    if not ops:
        return None
    taus = [_exact(t) for t, _ in ops]
    bs = [_exact(b) for _, b in ops]
    if not all(b.is_Rational for b in bs) or any(t == 0 for t in taus):
        return None
    ratios = [t / taus[0] for t in taus]
    if not all(r.is_Rational for r in ratios):
        return None
    L = math.lcm(*(int(r.q) for r in ratios))
    ints = [int(r * L) for r in ratios]
    g = math.gcd(*ints)
    k = tuple(i // g for i in ints)
    K = max(k)
    if K > MAX_DIFFERENCE_DEGREE:
        return None
    coeffs = [Fraction(0)] * (K + 1)
    coeffs[K] = Fraction(1)
    for kj, b in zip(k, bs, strict=True):
        coeffs[K - kj] += Fraction(int(b.p), int(b.q))
    return DifferencePolynomial(taus[0] * g / L, k, tuple(coeffs))
