"""Stability conditions (Liénard–Chipart) and exact parameter regions.

Conditions: for a_n > 0, p is Hurwitz stable iff a_0, a_2, a_4, … > 0 and
Δ_{n−1}, Δ_{n−3}, … > 0 (Liénard–Chipart).  Each such quantity is homogeneous of
degree d in the coefficients; multiplying it by a_n when d is odd makes the same
list valid for either sign of a_n.

Regions in one parameter K: a boundary of the stable set can only be at a real zero
of a_0(K) (a root at λ = 0), of Δ_{n−1}(K) (by Orlando's formula Δ_{n−1} is, up to a
power of a_n, the product of λ_i + λ_j over pairs, so it vanishes when a root pair
crosses the imaginary axis) or of a_n(K) (the degree drops).  None of these points is
itself stable (a stable polynomial has a_0 a_n > 0 and Δ_{n−1} ≠ 0; points where the
degree drops are excluded), so the region is the union of the open intervals between
consecutive real zeros whose rational sample point is stable by exact inertia.
"""

from __future__ import annotations

import sympy as sp

from ..errors import InputError
from ..input.limits import MAX_TABLE_DEGREE
from ..input.models import Polynomial
from ..results import Conditions, Verdict
from .cauchy import inertia_of_coefficients, verdict_of
from .domain import integral_coefficients, simplified
from .minors import last_minor, lienard_minors
from .realroots import gaps, real_roots

__all__ = ["lienard_chipart", "region_1d", "real_roots_of", "boundary_polynomials"]


def lienard_chipart(p: Polynomial, minors: list | None = None,
                    lead_positive: bool = False) -> Conditions:
    """Liénard–Chipart conditions of p, computed in ZZ or ZZ[params].

    ``minors``: Δ1..Δn of ``p.domain_coeffs`` in ``p.domain`` when the caller already has
    them (a regular symbolic Routh table); used when that ring is already integral.
    ``lead_positive``: the caller knows that stability requires a_n > 0 (the bilinear
    transform of a Schur polynomial with a positive leading coefficient): a_n > 0 is then
    one more condition and the others are not multiplied by a_n.
    """
    if p.degree > MAX_TABLE_DEGREE:
        raise InputError(f"Liénard–Chipart conditions of degree {p.degree} are beyond the "
                         f"documented limit {MAX_TABLE_DEGREE} (they are Hurwitz minors); "
                         "symstab.inertia and symstab.stability decide a numeric polynomial "
                         "exactly without them", value=p)
    ic = integral_coefficients(p)
    ring = ic.ring
    n = p.degree
    reuse = minors is not None and ring == p.domain and tuple(ic.coeffs) == tuple(p.domain_coeffs)
    deltas = {k: minors[k - 1] for k in range(n - 1, 0, -2)} if reuse else \
        lienard_minors(ic.coeffs, ring)
    items: list[tuple[str, object, int]] = []
    for k in range(0, n, 2):  # a_0, a_2, …, below a_n
        items.append((f"a{k}", ic.coeffs[n - k], 1))
    for k in range(n - 1, 0, -2):
        items.append((f"minor {k}", deltas[k], k))
    an = ic.coeffs[0]
    an_expr = ring.to_sympy(an)
    if lead_positive and not (an_expr.is_positive or an_expr.is_negative):
        items.append(("a" + str(n), an, 0))
        an_expr = sp.Integer(1)  # from here on: as if a_n > 0
    known = an_expr.is_positive or an_expr.is_negative
    sign = ring.one if an_expr.is_positive or not known else -ring.one
    an_factor = simplified(an, ring)  # an_expr up to a positive constant
    factors: list[sp.Expr] = []
    kinds: list[str] = []
    for kind, f, d in items:
        g = simplified(f * sign**d, ring)
        if not known and d % 2:  # either sign of a_n: multiply odd-degree items by a_n
            g = an_factor * g
        if g.is_Number:
            if g > 0:
                continue
            return Conditions(p, (sp.Integer(0),), (kind,))
        g = _assume_positive(g, p)
        if g is sp.true:
            continue
        if g not in factors:
            factors.append(g)
            kinds.append(kind)
    return Conditions(p, tuple(factors), tuple(kinds))


def _assume_positive(g: sp.Expr, p: Polynomial) -> sp.Expr:
    """Drop factors that the user declared positive (``Symbol(..., positive=True)``)."""
    if not any(s.is_positive or s.is_negative for s in p.params):
        return g  # nothing declared: skip the (costly) assumption queries
    if g.is_Mul:
        kept = [f for f in g.args if not f.is_positive]
        if len(kept) < len(g.args):
            return sp.Mul(*kept) if kept else sp.true
    return sp.true if g.is_positive else g


def real_roots_of(f: sp.Expr, x: sp.Symbol) -> list[sp.Expr]:
    """Exact distinct real roots (Rational, radicals or CRootOf) of a polynomial, sorted."""
    poly = sp.Poly(f, x)
    if poly.degree() <= 0:
        return []
    _, poly = poly.clear_denoms(convert=True)
    return [r.value for r in real_roots(poly)]


def boundary_polynomials(p: Polynomial) -> dict[str, sp.Expr]:
    """a_0, a_n and Δ_{n−1} of p as polynomials in its parameters (denominators cleared)."""
    if p.degree > MAX_TABLE_DEGREE:
        raise InputError(f"Liénard–Chipart conditions of degree {p.degree} are beyond the "
                         f"documented limit {MAX_TABLE_DEGREE} (they are Hurwitz minors); "
                         "symstab.inertia and symstab.stability decide a numeric polynomial "
                         "exactly without them", value=p)
    ic = integral_coefficients(p)
    ring = ic.ring
    delta = last_minor(ic.coeffs, ring)
    to = ring.to_sympy
    return {"a0": to(ic.coeffs[-1]), "delta": to(delta), "an": to(ic.coeffs[0])}


def _is_stable_at(p: Polynomial, param: sp.Symbol, value: sp.Rational) -> bool:
    coeffs = [sp.Rational(c.subs(param, value)) for c in p.coeffs]
    if coeffs[0] == 0:
        return False
    inertia, _ = inertia_of_coefficients(coeffs)
    return inertia.left == p.degree


def region_1d(p: Polynomial, param: sp.Symbol) -> sp.Set:
    """Exact set of values of ``param`` for which p is asymptotically stable."""
    others = [s for s in p.params if s != param]
    if others:
        names = ", ".join(s.name for s in others)
        raise InputError(f"region in {param} needs the other parameters fixed ({names}); "
                         "give them with at=", value=p)
    if param not in p.params:
        stable = verdict_of(p) is Verdict.ASYMPTOTICALLY_STABLE
        return sp.S.Reals if stable else sp.S.EmptySet
    bounds = boundary_polynomials(p)
    if bounds["a0"] == 0 or bounds["delta"] == 0:
        return sp.S.EmptySet
    product = sp.Poly(1, param)
    for f in bounds.values():
        product = product.lcm(sp.Poly(f, param))
    pieces = [sp.Interval.open(left, right)
              for left, right, sample in gaps(real_roots(product.sqf_part()))
              if _is_stable_at(p, param, sample)]
    return sp.Union(*pieces) if pieces else sp.S.EmptySet

