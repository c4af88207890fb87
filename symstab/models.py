"""Models: frozen descriptions of the systems symstab analyses.

A model holds exact data only (sympy objects); it is built by :mod:`symstab.parse`
and read by the exact and numeric engines.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp
from sympy.polys.domains import Domain

__all__ = ["Polynomial", "TransferFunction", "QuasiPolynomial"]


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


@dataclass(frozen=True)
class QuasiPolynomial:
    """A quasi-polynomial f(λ) = Σ_j P_j(λ) e^{−λτ_j} (P7): the characteristic function
    of a linear equation with constant delays.

    Attributes
    ----------
    terms : tuple of (tau, coeffs)
        Delays τ_j ≥ 0 (exact numbers or symbols), ascending, distinct, the first 0;
        coefficients of P_j **highest degree first** (exact).  A common factor e^{−λτ}
        changes no root, so the smallest delay is shifted to 0.
    var : sympy.Symbol
    floats_converted : bool
    """

    terms: tuple[tuple[sp.Expr, tuple[sp.Expr, ...]], ...]
    var: sp.Symbol
    floats_converted: bool = False

    @classmethod
    def parse(cls, f, var=None, *, at=None) -> QuasiPolynomial:
        """From an expression or string; see :func:`symstab.parse.as_quasi_polynomial`.

        >>> QuasiPolynomial.parse("s + exp(-s)").delays
        (1,)
        """
        from .parse import as_quasi_polynomial

        return as_quasi_polynomial(f, var, at=at)

    @classmethod
    def from_form2(cls, a, b, *, var="lambda") -> QuasiPolynomial:
        """The paper's form (2); see :func:`symstab.parse.quasi_from_form2`."""
        from .parse import quasi_from_form2

        return quasi_from_form2(a, b, var=var)

    @classmethod
    def from_matrices(cls, A0, delayed, *, var="lambda") -> QuasiPolynomial:
        """det(λE − A0 − Σ A_j e^{−λτ_j}); see :func:`symstab.parse.quasi_from_matrices`."""
        from .parse import quasi_from_matrices

        return quasi_from_matrices(A0, delayed, var=var)

    @property
    def degree(self) -> int:
        """n: the degree of the delay-free part P_0."""
        return len(self.terms[0][1]) - 1

    @property
    def delays(self) -> tuple[sp.Expr, ...]:
        return tuple(t for t, _ in self.terms[1:])

    @property
    def is_retarded(self) -> bool:
        """Only lower derivatives delayed: deg P_j < deg P_0 for every delayed term."""
        return all(len(c) - 1 < self.degree for _, c in self.terms[1:])

    @property
    def is_numeric(self) -> bool:
        return not any(sp.sympify(t).free_symbols or any(sp.sympify(c).free_symbols
                                                         for c in cs)
                       for t, cs in self.terms)

    def delay_free(self) -> Polynomial:
        """Σ_j P_j — the polynomial with coefficients a_k + Σ_j b_{k,j} (P8): f at τ = 0."""
        n = max(len(c) for _, c in self.terms)
        total = [sp.Integer(0)] * n
        for _, c in self.terms:
            for k, a in enumerate(c):
                total[n - len(c) + k] += a
        while len(total) > 1 and total[0] == 0:
            total.pop(0)
        params = sorted({s for c in total for s in sp.sympify(c).free_symbols},
                        key=lambda s: s.name)
        return Polynomial(tuple(total), self.var, tuple(params), self.floats_converted)

    def as_expr(self) -> sp.Expr:
        x = self.var
        out = sp.Integer(0)
        for tau, c in self.terms:
            p = sp.Add(*[a * x ** (len(c) - 1 - k) for k, a in enumerate(c)])
            out += p * sp.exp(-tau * x) if tau != 0 else p
        return out

    def __str__(self) -> str:
        return str(self.as_expr())
