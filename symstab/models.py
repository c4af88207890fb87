"""Models: frozen descriptions of the systems symstab analyses.

A model holds exact data only (sympy objects); it is built by :mod:`symstab.parse`
and read by the exact and numeric engines.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp
from sympy.polys.domains import Domain

__all__ = ["Polynomial", "TransferFunction"]


@dataclass(frozen=True)
class Polynomial:
    """A polynomial a_n λ^n + … + a_0 with exact coefficients.

    Attributes
    ----------
    coeffs : tuple of sympy.Expr
        Coefficients, **highest degree first** (a_n, …, a_0); ``coeffs[0] != 0``.
    var : sympy.Symbol
        The characteristic variable.
    params : tuple of sympy.Symbol
        Free parameters of the coefficients, sorted by name.
    floats_converted : bool
        True when floats were replaced by the exact binary rationals they hold (or
        decimal strings by exact decimals), so that the verdict is exact for the
        polynomial as typed.
    """

    coeffs: tuple[sp.Expr, ...]
    var: sp.Symbol
    params: tuple[sp.Symbol, ...] = ()
    floats_converted: bool = False

    @property
    def degree(self) -> int:
        return len(self.coeffs) - 1

    @property
    def is_numeric(self) -> bool:
        """True when no coefficient depends on a parameter."""
        return not self.params

    @cached_property
    def domain(self) -> Domain:
        """The sympy domain of the coefficients: ZZ, QQ, ZZ[a,b], QQ(a,b), …"""
        return self._construct()[0]

    @cached_property
    def domain_coeffs(self) -> tuple:
        """The coefficients as elements of :attr:`domain`, highest degree first."""
        return tuple(self._construct()[1])

    def _construct(self) -> tuple[Domain, list]:
        from sympy.polys.constructor import construct_domain

        return construct_domain(list(self.coeffs))

    def as_expr(self) -> sp.Expr:
        """The polynomial as a sympy expression."""
        n = self.degree
        return sp.Add(*[c * self.var ** (n - k) for k, c in enumerate(self.coeffs)])

    def as_poly(self) -> sp.Poly:
        """The polynomial as a :class:`sympy.Poly` in :attr:`var`."""
        return sp.Poly(self.as_expr(), self.var)

    def __str__(self) -> str:
        return str(self.as_expr())


@dataclass(frozen=True)
class TransferFunction:
    """An open loop W(λ) = N(λ)/M(λ) · e^{−λτ} with exact rational coefficients.

    Attributes
    ----------
    num, den : tuple of sympy.Rational
        Coefficients of N and M, **highest degree first**; deg N ≤ deg M (< when
        τ > 0), M's leading coefficient non-zero.
    var : sympy.Symbol
    delay : sympy.Rational
        τ ≥ 0 of an exact delay factor e^{−λτ} (no Padé approximation).
    floats_converted : bool
        True when floats were replaced by the exact binary rationals they hold.
    """

    num: tuple[sp.Rational, ...]
    den: tuple[sp.Rational, ...]
    var: sp.Symbol
    delay: sp.Rational = sp.Integer(0)
    floats_converted: bool = False

    def as_expr(self) -> sp.Expr:
        """W as a sympy expression."""
        x = self.var

        def poly(c):
            return sp.Add(*[a * x ** (len(c) - 1 - k) for k, a in enumerate(c)])
        w = poly(self.num) / poly(self.den)
        return w * sp.exp(-self.delay * x) if self.delay else w

    def __str__(self) -> str:
        return str(self.as_expr())
