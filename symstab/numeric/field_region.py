"""The exact one-parameter stability region of a polynomial whose coefficients have real
algebraic constants (√2, 2^(1/3)) besides the parameter.

The region's ends are among the real zeros of its boundary factors (Liénard–Chipart's,
with the constants in them).  A factor g(a) with coefficients in ℚ(θ) vanishes only at
real roots of its norm N(a) = Res_T(g(a, T), m(T)) ∈ ℚ[a] (m the minimal polynomial of a
primitive element θ): those roots, exact, cut the line; every gap is decided by the
exact inertia at a rational point in it.  A cut point is a root of some factor (then
the polynomial is not stable there) or only of a conjugate's (then nothing changes there
and it merges back into its intervals): told apart by the ball of each factor at the
point, precision raised until it excludes zero — and a factor whose ball holds zero at
the cap is a root of it, since the point is a root of its norm.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from ..exact.cauchy import inertia_of_coefficients
from ..exact.number_field import field_inertia, field_of
from ..exact.regions import real_roots_of
from .intervals import ball_sign

__all__ = ["field_region_1d"]


def _stable_at(coeffs: Sequence[sp.Expr], param: sp.Symbol, value: sp.Expr) -> bool:
    """Whether the polynomial (coefficients in ℚ(θ)[param]) is Hurwitz at param = value
    (a rational or a real algebraic number): exact inertia, in the number field."""
    at = [sp.expand(c.xreplace({param: value})) for c in coeffs]
    if at[0] == 0:
        return False  # the degree drops: not stable of full degree
    if all(c.is_Rational for c in at):
        inertia, _ = inertia_of_coefficients(at)
        return inertia.imaginary == 0 and inertia.right == 0
    found = field_of(at)
    if found is None:
        raise ArithmeticError(f"coefficients {at} are not real algebraic numbers")
    _, imaginary, right, _ = field_inertia(*found)
    return imaginary == 0 and right == 0


def _norm(g: sp.Expr, param: sp.Symbol) -> sp.Expr:
    """N(a) ∈ ℚ[a], zero wherever g(a) (coefficients in ℚ(θ)) is: the resultant in T of
    g written over ℚ(θ) ≅ ℚ[T]/m(T) and m."""
    coeffs = sp.Poly(sp.expand(g), param).all_coeffs()
    found = field_of(coeffs)
    if found is None:  # rational coefficients already
        return sp.expand(g)
    theta, elements = found
    T = sp.Dummy("T")
    m = theta.m.as_expr().subs(theta.m.gens[0], T)
    n = len(elements) - 1
    G = sum(e.as_expr().subs(e.gens[0], T) * param ** (n - k)
            for k, e in enumerate(elements))
    return sp.resultant(sp.expand(G), m, T)


def _vanishes(g: sp.Expr, param: sp.Symbol, r: sp.Expr, cap: int = 4096) -> bool:
    """Whether g(r) = 0, for r a root of g's norm: the ball of g(r) excludes zero at some
    precision (then no), or holds it up to the cap (then r is a root of g itself)."""
    num = sp.numer(sp.together(g))
    if not num.has(param):
        return num == 0
    e = sp.expand(num).xreplace({param: r})
    return ball_sign(e, 128, cap, (ValueError, ArithmeticError, ZeroDivisionError)) is None


def field_region_1d(coeffs: Sequence[sp.Expr], param: sp.Symbol,
                    boundaries: Sequence[sp.Expr]) -> sp.Set:
    """The exact set of values of ``param`` where the polynomial with these coefficients
    (highest degree first; in ℚ(θ)[param]) is Hurwitz."""
    cuts: set[sp.Expr] = set()
    for g in [*boundaries, coeffs[0]]:
        num = sp.numer(sp.together(g))
        if num.has(param):
            cuts |= set(real_roots_of(_norm(num, param), param))
    points = sorted(cuts, key=lambda r: sp.N(r, 40))
    if not points:
        return sp.Reals if _stable_at(coeffs, param, sp.Integer(0)) else sp.EmptySet
    samples = [sp.floor(sp.N(points[0], 30)) - 1]
    for lo, hi in zip(points, points[1:], strict=False):
        mid = sp.Rational(sp.N((lo + hi) / 2, 40))
        if not lo < mid < hi:  # pragma: no cover - 40 digits separate distinct roots
            raise ArithmeticError("two cut points too close to separate")
        samples.append(mid)
    samples.append(sp.ceiling(sp.N(points[-1], 30)) + 1)
    ends = [-sp.oo, *points, sp.oo]
    parts = []
    for k, x in enumerate(samples):
        if _stable_at(coeffs, param, sp.Rational(x)):
            parts.append(sp.Interval.open(ends[k], ends[k + 1]))
    for k, r in enumerate(points):
        both = _stable_at(coeffs, param, sp.Rational(samples[k])) and \
            _stable_at(coeffs, param, sp.Rational(samples[k + 1]))
        if both and not any(_vanishes(g, param, r) for g in [*boundaries, coeffs[0]]):
            parts.append(sp.FiniteSet(r))
    return sp.Union(*parts) if parts else sp.EmptySet
