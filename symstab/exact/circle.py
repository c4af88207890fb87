"""Discrete time: roots against the unit circle, exactly, through the bilinear map.

w = (z − 1)/(z + 1) takes the inside of the unit circle to the left half-plane, the
circle to the imaginary axis and z = −1 to w = ∞.  The transform

    q(w) = (1 − w)^n p((1 + w)/(1 − w)) = Σ_k a_k (1 + w)^k (1 − w)^{n−k}

has the roots (z_i − 1)/(z_i + 1) for z_i ≠ −1, and its degree drops by the
multiplicity of z = −1.  So the exact inertia of q gives the exact counts inside / on /
outside the circle, and p is Schur stable iff q is Hurwitz stable *of full degree n*
(its leading coefficient is (−1)^n p(−1)); the Liénard–Chipart conditions and the
parameter regions of q are therefore those of p.  No float anywhere.
"""

from __future__ import annotations

import sympy as sp

from ..input.models import Polynomial
from ..results import CircleInertia, Inertia, Verdict, verdict_from_inertia
from .cauchy import inertia_of_coefficients
from .charpoly import boundary_semisimple

__all__ = ["cayley", "circle_inertia", "circle_verdict", "unit_circle_factor",
           "matrix_circle_verdict"]


def cayley(p: Polynomial, var: sp.Symbol | None = None, degree: int | None = None
           ) -> Polynomial:
    """q(w) = (1 − w)^n p((1 + w)/(1 − w)) (exact, parameters kept), full degree n with
    a zero leading coefficient trimmed only when it is identically zero.

    >>> z = sp.Symbol("z")
    >>> cayley(Polynomial((1, sp.Rational(-1, 2)), z)).coeffs  # z − 1/2: root inside
    (3/2, 1/2)
    """
    w = var or sp.Symbol("w")
    n = p.degree if degree is None else degree  # as a polynomial of formal degree n
    if n < p.degree:
        raise ValueError("degree below the polynomial's")  # pragma: no cover
    one_plus, one_minus = sp.Poly(1 + w, w), sp.Poly(1 - w, w)
    total = [sp.Integer(0)] * (n + 1)  # highest degree first
    coeffs_z = [sp.Integer(0)] * (n - p.degree) + list(p.coeffs)
    for k, a in enumerate(coeffs_z):  # a is the coefficient of z^(n − k)
        basis = (one_plus ** (n - k) * one_minus ** k).all_coeffs()
        basis = [0] * (n + 1 - len(basis)) + basis
        total = [t + a * b for t, b in zip(total, basis, strict=True)]
    coeffs = [sp.expand(c) for c in total]
    coeffs = [sp.Integer(0)] * (n + 1 - len(coeffs)) + coeffs
    while len(coeffs) > 1 and coeffs[0] == 0:
        coeffs.pop(0)
    return Polynomial(tuple(coeffs), w, p.params, p.floats_converted)


def circle_inertia(p: Polynomial) -> tuple[CircleInertia, bool]:
    """Exact (inside, on, outside) of a numeric polynomial, and whether the roots on
    the circle are simple."""
    q = cayley(p)
    at_minus_one = p.degree - q.degree
    inert, simple = inertia_of_coefficients(q.coeffs)
    counts = CircleInertia(inert.left, inert.imaginary + at_minus_one, inert.right)
    return counts, simple and at_minus_one <= 1


def circle_verdict(counts: CircleInertia, simple: bool) -> Verdict:
    """The verdict of counts inside / on / outside the circle: the half-plane rule with
    the circle for the axis."""
    return verdict_from_inertia(Inertia(*counts), simple)


def unit_circle_factor(coeffs: list[sp.Expr]) -> sp.Poly:
    """With no root outside the circle: the polynomial whose roots are exactly the
    roots on it, h = gcd(p, z^n p(1/z)) (a root z inside has 1/z outside, not a root)."""
    x = sp.Dummy("x")
    p = sp.Poly(coeffs, x, domain=sp.QQ)
    reflected = sp.Poly(list(reversed(p.all_coeffs())), x, domain=sp.QQ)
    return p.gcd(reflected)


def matrix_circle_verdict(A: sp.Matrix, counts: CircleInertia, coeffs: list) -> Verdict:
    """Schur verdict of a numeric matrix: marginal needs the eigenvalues on the circle
    semisimple — rank s(A) = n − deg h for s the square-free part of h."""
    if counts.outside or not counts.on:
        return circle_verdict(counts, True)
    semisimple = boundary_semisimple(A, unit_circle_factor(coeffs))
    return Verdict.MARGINALLY_STABLE if semisimple else Verdict.UNSTABLE
