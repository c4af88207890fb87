"""Polynomials with a known inertia, built from factors, and an independent oracle."""

from __future__ import annotations

import pytest
import sympy as sp
from hypothesis import strategies as st

X = sp.Symbol("x")


@st.composite
def factor(draw):
    """(poly, left, imaginary, right, axis_key) for one factor with known roots."""
    kind = draw(st.sampled_from(["linear", "linear", "axis", "symmetric", "quadratic",
                                 "quadratic", "zero"]))
    if kind == "linear":
        a = draw(st.integers(-9, 9).filter(bool))
        return sp.Poly(X + a, X), int(a > 0), 0, int(a < 0), None
    if kind == "zero":
        return sp.Poly(X, X), 0, 1, 0, ("zero",)
    if kind == "axis":
        k = draw(st.integers(1, 12))
        return sp.Poly(X**2 + k, X), 0, 2, 0, ("axis", k)
    if kind == "symmetric":
        a = draw(st.integers(1, 6))
        return sp.Poly(X**2 - a * a, X), 1, 0, 1, None
    b = draw(st.integers(-9, 9).filter(bool))
    c = draw(st.integers(1, 30))
    return sp.Poly(X**2 + b * X + c, X), 2 * (b > 0), 0, 2 * (b < 0), None


@st.composite
def known_polynomial(draw, max_degree: int = 40):
    """A product of factors (some repeated): (coefficients, (L, I, R), axis simple)."""
    p = sp.Poly(draw(st.sampled_from([1, 2, 3, -1, -2])), X)
    L = I = R = 0
    axis: list = []
    while True:
        f, l, i, r, key = draw(factor())
        times = draw(st.sampled_from([1, 1, 1, 2, 3]))
        if p.degree() + times * f.degree() > max_degree:
            break
        p = p * f**times
        L, I, R = L + times * l, I + times * i, R + times * r
        if key is not None:
            axis += [key] * times
        if p.degree() >= 1 and draw(st.integers(0, 5)) == 0:
            break
    if p.degree() < 1:
        p = p * sp.Poly(X + 1, X)
        L += 1
    simple = len(axis) == len(set(axis))
    return [int(c) for c in p.all_coeffs()], (L, I, R), simple


def flint_inertia(coeffs):
    """Root isolation by python-flint; None when a real part cannot be certified."""
    import flint

    L = I = R = 0
    for root, mult in flint.fmpz_poly(coeffs[::-1]).complex_roots():
        if root.real > 0:
            R += mult
        elif root.real < 0:
            L += mult
        else:
            return None
    return L, I, R


def flint_counts(coeffs):
    """Inside / on / outside by python-flint's certified complex roots (None if a ball
    straddles the circle)."""
    flint = pytest.importorskip("flint")
    p = flint.fmpz_poly(list(reversed(coeffs)))
    inside = on = outside = 0
    for root, mult in p.complex_roots():
        r = abs(root)
        if r < 1:
            inside += mult
        elif r > 1:
            outside += mult
        else:
            return None
    return inside, on, outside
