"""Exact values to many digits, fast and certified.

The exact numbers the package returns — region ends, crossing frequencies, PID
vertices, root-locus events — are rationals, radicals or sympy ``CRootOf`` objects of
polynomials with large integer coefficients.  ``sympy.N`` of such a root runs a secant
method whose residual test is absolute: with coefficients of 10^18 and more it fails,
narrows the isolating interval by continued fractions and tries again, for seconds or
minutes (60 digits of a region end of degree 40 take more than two minutes).  Here the
root is refined by interval Newton in arb balls from its isolating interval (python-flint;
exact bisection without it), certified: the digits are those of a ball that holds the
root.
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp

from ..errors import InputError, PrecisionError
from ..input.limits import check_digits
from .realroots import injected_interval, real_roots, refined_midpoints

__all__ = ["evalf"]


def _root_digits(root: sp.CRootOf, digits: int) -> sp.Float:
    coeffs = [int(c) for c in root.poly.all_coeffs()]
    known = injected_interval(root)
    if known is not None:
        lo, hi = known
    else:  # CRootOf's real roots are indexed in ascending order, as real_roots has them
        mine = real_roots(sp.Poly(coeffs, sp.Dummy("x"), domain=sp.ZZ))[root.index]
        lo, hi = mine.tight or (mine.lo, mine.hi)
    bits = math.ceil(digits * math.log2(10)) + 16
    mid = refined_midpoints(coeffs, [(lo, hi)], bits)[0]
    if mid != 0 and abs(mid) < 1:  # relative accuracy for small roots
        extra = math.ceil(-math.log2(abs(mid))) + 4
        mid = refined_midpoints(coeffs, [(lo, hi)], bits + extra)[0]
    return sp.Float(sp.Rational(mid.numerator, mid.denominator), digits)


def evalf(value: object, digits: int = 15) -> sp.Expr:
    """An exact real value the package returned, to ``digits`` significant digits.

    A real ``CRootOf`` is refined from its isolating interval by interval Newton in
    ball arithmetic (certified: the result is the rounded centre of a ball, narrower
    than the last digit, that holds the root); a rational is rounded exactly; ±oo is
    returned as it is; an expression in such roots (a vertex P(r)/Q(r), a crossing
    delay θ/ω) is evaluated by sympy with every root replaced by its certified digits,
    twice at rising precision — a PrecisionError if the two disagree in the digits
    asked for (cancellation past the guard digits), never a guess.

    Parameters
    ----------
    value : sympy number, int or Fraction
        Without free symbols.
    digits : int
        Significant digits (1 … :data:`~symstab.input.limits.MAX_DIGITS`).

    Returns
    -------
    sympy.Float (or ±oo)

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> evalf(sp.CRootOf(x**5 - 10**20 * x - 3, 2), 30)    # 10^5 + 3/(4·10^20) + …
    100000.000000000000000000007500
    >>> evalf(1 + sp.CRootOf(x**3 - 2, 0) ** 2, 25)       # 1 + 2^(2/3)
    2.587401051968199474751706
    >>> evalf(sp.Rational(1, 3), 20)
    0.33333333333333333333
    """
    digits = check_digits(digits)
    if isinstance(value, bool) or not isinstance(value, (int, Fraction, sp.Basic)):
        raise InputError(f"evalf takes an exact number the package returned (a sympy "
                         f"number, int or Fraction), not {type(value).__name__}",
                         value=value)
    if isinstance(value, Fraction):
        value = sp.Rational(value.numerator, value.denominator)
    value = sp.sympify(value)
    if not isinstance(value, sp.Expr) or value.free_symbols or value.has(sp.nan, sp.zoo):
        raise InputError(f"evalf takes a number without free symbols, not {value}",
                         value=value)
    if value in (sp.oo, -sp.oo):
        return value
    if value.is_Rational:
        return sp.Float(value, digits)
    if isinstance(value, sp.CRootOf) and value.is_real:
        return _root_digits(value, digits)
    if value.is_real is False:
        raise InputError(f"evalf takes a real number, not {value}", value=value)
    results = []
    for guard in (20, 50):
        subs = {r: _root_digits(r, digits + guard) for r in value.atoms(sp.CRootOf)
                if r.is_real}
        results.append(sp.N(value.xreplace(subs), digits + guard))
    a, b = results
    scale = max(abs(a), abs(b))
    if scale != 0 and abs(a - b) > scale * sp.Float(10) ** (-digits - 2):
        raise PrecisionError(f"the value loses more than 20 digits to cancellation: "
                             f"{sp.N(a, 10)} and {sp.N(b, 10)} at rising precision",
                             value=value)
    return sp.Float(b, digits)
