"""Coefficient domains: a polynomial's coefficients as elements of an exact ring.

Tables are computed fraction-free over the polynomial ring R = ZZ or ZZ[params]
(rational and rational-function coefficients are first multiplied by a common
denominator, which changes no root); field arithmetic (QQ, QQ(params), and QQ(ε)
for the ε-method) is used only where a special case needs it.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.polys.domains import Domain

from ..models import Polynomial

__all__ = ["IntegralCoefficients", "integral_coefficients", "limit_sign"]


@dataclass(frozen=True)
class IntegralCoefficients:
    """Coefficients (highest degree first) in a ring R with exact division."""

    ring: Domain
    coeffs: tuple
    params: tuple[sp.Symbol, ...]

    def to_expr(self, x) -> sp.Expr:
        return self.ring.to_sympy(x)


def integral_coefficients(p: Polynomial) -> IntegralCoefficients:
    """Clear denominators: the coefficients of c·p in ZZ or ZZ[params], c ≠ 0.

    Examples
    --------
    >>> from symstab.parse import as_polynomial
    >>> integral_coefficients(as_polynomial("s^2/2 + K s/3 + 1", var="s")).coeffs
    (3, 2*K, 6)
    """
    if not p.params:
        fracs = [sp.Rational(c) for c in p.coeffs]
        lcm = sp.ilcm(*[f.q for f in fracs]) if len(fracs) > 1 else fracs[0].q
        return IntegralCoefficients(sp.ZZ, tuple(sp.ZZ(int(f * lcm)) for f in fracs), ())
    expr = sp.together(p.as_expr())
    num, _den = sp.fraction(expr)
    poly = sp.Poly(num, p.var, *p.params)
    _, poly = poly.clear_denoms(convert=True)
    ring = sp.ZZ[p.params]
    n = p.degree
    terms: list = [ring.zero] * (n + 1)
    gens = ring.gens
    for monom, coeff in poly.terms():
        k, rest = monom[0], monom[1:]
        term = ring(int(coeff))
        for g, e in zip(gens, rest, strict=True):
            if e:
                term *= g**e
        terms[n - k] += term
    return IntegralCoefficients(ring, tuple(terms), p.params)


def limit_sign(x, domain: Domain) -> int:
    """Sign of a number, or of a rational function of ε as ε → 0+ (QQ(ε) elements)."""
    if domain.is_FractionField:
        return _lowest_sign(x.numer) * _lowest_sign(x.denom)
    if domain.is_PolynomialRing:
        return _lowest_sign(x)
    return 1 if x > 0 else -1 if x < 0 else 0


def _lowest_sign(poly) -> int:
    if not poly:
        return 0
    monom, coeff = min(poly.terms(), key=lambda t: t[0])
    return 1 if coeff > 0 else -1


FACTOR_TERMS = 300


def factors_of(expr: sp.Expr, params) -> list[sp.Expr]:
    """Irreducible factors of a polynomial in the parameters (content dropped).

    Polynomials with more than ``FACTOR_TERMS`` terms are returned whole:
    multivariate factorisation of the generic Hurwitz minors costs more than the
    table itself, and they are irreducible.
    """
    if not params or expr.is_Number:
        return [expr]
    poly = sp.Poly(expr, *params)
    if len(poly.terms()) > FACTOR_TERMS:
        return [poly.primitive()[1].as_expr()]
    return [f.as_expr() for f, _ in poly.factor_list()[1]]


def simplified(expr: sp.Expr, params) -> sp.Expr:
    """A condition's factor in a compact form: factored when small, content removed."""
    if expr.is_Number or not params:
        return sp.sign(expr) if expr.is_Number else expr
    poly = sp.Poly(expr, *params)
    content, prim = poly.primitive()
    sign = 1 if content > 0 else -1
    if len(prim.terms()) > FACTOR_TERMS:
        return sign * prim.as_expr()
    c, factors = prim.factor_list()
    sign = sign * (1 if c > 0 else -1)
    out = sp.Mul(*[f.as_expr() ** e for f, e in factors])
    return (sign * out).as_content_primitive()[1] if sign < 0 else out
