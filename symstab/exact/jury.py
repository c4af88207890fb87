"""The discrete-time table (Bistritz's tabulation, the modern Jury test), exact.

For p(z) of degree n with reciprocal p*(z) = zⁿp(1/z), the rows are symmetric
polynomials T_k of degree k:

    T_n = p + p*,   T_{n−1} = (p − p*)/(z − 1),
    T_{k−1} = [δ_k (1 + z) T_k − T_{k+1}] / z,   δ_k = T_{k+1}(0)/T_k(0).

In the normal case (every T_k(0) ≠ 0 and every T_k(1) ≠ 0) p has no root on the unit
circle and exactly ν = Var{T_n(1), …, T_0(1)} roots outside it (Bistritz 1984): p is
Schur stable iff all T_k(1) have one sign.  The arithmetic is exact (the coefficients'
field: rationals, or rational functions of the parameters).  A singular table — a
vanishing T_k(0) or T_k(1), which the test cannot pass — is stopped and marked; the
counts then come from the exact bilinear map (:mod:`symstab.exact.circle`).
"""

from __future__ import annotations

import sympy as sp

from ..input.models import Polynomial
from ..results import JuryTable
from .circle import circle_inertia, circle_verdict
from .domain import exact_quotients, fast_ring, integral_coefficients, poly_expr

__all__ = ["jury_table"]


def _first_rows(coeffs: list, zero) -> tuple[list, list]:
    """T_n = p + p* and T_{n−1} = (p − p*)/(z − 1) (synthetic division: (p − p*)(1) = 0)."""
    ps = list(reversed(coeffs))
    Tn = [a + b for a, b in zip(coeffs, ps, strict=True)]
    q, acc = [], zero
    for a, b in zip(coeffs[:-1], ps[:-1], strict=True):
        acc = acc + (a - b)
        q.append(acc)
    return Tn, q or [zero]


def _times_one_plus_z(T: list, zero) -> list:
    """(1 + z)·T for coefficients highest degree first."""
    return [a + b for a, b in zip([*T, zero], [zero, *T], strict=True)]


def _rows(coeffs: list, K) -> tuple[list[list], int | None, str | None]:
    """T_n, …, T_0 (each highest degree first; symmetric, so either order) over the
    field K, and where/why the table became singular."""
    n = len(coeffs) - 1
    Tn, Tn1 = _first_rows(coeffs, K.zero)
    rows = [Tn, Tn1]
    if n == 0:
        return [Tn], None, None
    for k in range(n - 1, 0, -1):
        Tk, Tk1 = rows[-1], rows[-2]
        if all(x == K.zero for x in Tk):
            return rows, k, "zero_row"
        if Tk[-1] == K.zero:
            return rows, k, "zero_constant"
        delta = K.quo(Tk1[-1], Tk[-1])
        num = [delta * a - b for a, b in zip(_times_one_plus_z(Tk, K.zero), Tk1, strict=True)]
        rows.append(num[1:-1])  # both ends cancel (symmetry): divided by z, degree k − 1
    return rows, None, None


def _rows_fraction_free(coeffs: list, F) -> tuple[list[tuple[list, object]], int | None,
                                                       str | None]:
    """The rows as (R_k, s_k) with T_k = R_k/s_k over a polynomial ring F (python-flint's
    when installed): T_{k−1} = [R_{k+1}(0)(1 + z)R_k − R_k(0)R_{k+1}] / (z·s_{k+1}R_k(0)),
    each row reduced by the gcd of its content and its denominator — one gcd per
    coefficient and row instead of one per field operation."""
    n = len(coeffs) - 1
    Tn, Tn1 = _first_rows(coeffs, F.zero)
    rows = [(Tn, F.one), (Tn1, F.one)]
    if n == 0:
        return rows[:1], None, None
    for k in range(n - 1, 0, -1):
        (Rk, _), (Rk1, sk1) = rows[-1], rows[-2]
        if all(F.is_zero(x) for x in Rk):
            return rows, k, "zero_row"
        if F.is_zero(Rk[-1]):
            return rows, k, "zero_constant"
        a, b = Rk1[-1], Rk[-1]
        # every row is symmetric (x_i = x_{k−i}): half of it computed, then mirrored
        wide, half = _times_one_plus_z(Rk, F.zero), (k + 2) // 2
        num = [a * wide[i] - b * Rk1[i] for i in range(1, half + 1)]
        # the previous row's denominator divides the new numerator in the tables seen
        # (as Bareiss' pivots do); dividing it out first leaves a gcd with b alone
        if sk1 != F.one and (quotients := exact_quotients(F, num, sk1)) is not None:
            num, den = _reduced(F, quotients, b)
        else:
            num, den = _reduced(F, num, sk1 * b)
        rows.append((_mirrored(num, k), den))
    return rows, None, None


def _reduced(F, num: list, den) -> tuple[list, object]:
    """(num, den) divided by g = gcd(den, every entry of num).  One gcd, with the first
    non-zero entry, and exact division of the others by it: when every division is
    exact that gcd is g (it divides den and every entry, and g divides it); otherwise the
    gcd chain over the entries.  (The chain took 12 gcds a row at degree 24, where the
    first one already was g.)"""
    first = next((x for x in num if not F.is_zero(x)), None)
    if first is None:
        return num, den
    g = F.gcd(den, first)
    if g == F.one:
        return num, den
    quotients = exact_quotients(F, num, g)
    if quotients is None:
        for x in num:
            if g == F.one:
                return num, den
            g = F.gcd(g, x)
        quotients = [F.exquo(x, g) for x in num]
    return quotients, F.exquo(den, g)


def _mirrored(half: list, k: int) -> list:
    """The symmetric row of length k (T_{k−1}, degree k − 1) from its first ⌈k/2⌉ entries."""
    return half[:(k + 1) // 2] + half[:k // 2][::-1]


def _symbolic_table(p: Polynomial) -> JuryTable | None:
    """The table of a polynomial in parameters, fraction-free (None when its coefficients
    are rational functions of the parameters: then the field path)."""
    ic = integral_coefficients(p)
    scale = sp.cancel(sp.sympify(ic.ring.to_sympy(ic.coeffs[0])) / p.coeffs[0])
    if not scale.is_Rational:
        return None
    F, to, back = fast_ring(ic.ring)
    rows, stop, kind = _rows_fraction_free([to(c) for c in ic.coeffs], F)
    gens, ground = ic.ring.symbols, ic.ring.domain

    terms = getattr(F, "terms", None)  # flint's rings give their terms directly

    def expr(x) -> sp.Expr:
        if terms is not None:
            return poly_expr(gens, terms(x), sp.ZZ)
        return poly_expr(gens, back(x).items(), ground)

    inverses: dict[int, sp.Expr] = {}  # 1/(den·scale) of each row, built once

    def ratio(num, den) -> sp.Expr:  # num/(den·scale) in lowest terms
        if F.is_zero(num):
            return sp.S.Zero
        g = F.gcd(num, den)
        if g != F.one:
            num, den = F.exquo(num, g), F.exquo(den, g)
            return expr(num) / (expr(den) * scale)
        if id(den) not in inverses:
            inverses[id(den)] = sp.Pow(expr(den) * scale, -1)
        return sp.Mul(expr(num), inverses[id(den)])

    as_expr = tuple(tuple(_mirrored([ratio(x, s) for x in r[:(len(r) + 1) // 2]], len(r)))
                    for r, s in rows)
    at_one = []
    for r, s in rows:
        total = F.zero
        for x in r:
            total = total + x
        at_one.append(ratio(total, s))
    return JuryTable(p, as_expr, tuple(at_one), None, None, stop, kind)


def jury_table(p: Polynomial) -> JuryTable:
    """The Bistritz table of p with its exact verdict (numeric) or the rows in the
    parameters (symbolic)."""
    if p.params:
        table = _symbolic_table(p)
        if table is not None:
            return table
    ring = p.domain
    K = ring.get_field() if ring.is_Ring else ring
    coeffs = [K.convert_from(c, ring) for c in p.domain_coeffs]
    rows, stop, kind = _rows(coeffs, K)
    values = [sum(r, K.zero) for r in rows]  # T_k(1)
    as_expr = [[K.to_sympy(x) for x in r] for r in rows]
    at_one = [K.to_sympy(v) for v in values]
    if p.params:
        return JuryTable(p, tuple(tuple(r) for r in as_expr), tuple(at_one), None, None,
                         stop, kind)
    if stop is None and any(v == 0 for v in at_one):
        stop, kind = next(p.degree - j for j, v in enumerate(at_one) if v == 0), "zero_at_one"
    counts, simple = circle_inertia(p)
    if stop is None:
        outside = sum(1 for a, b in zip(at_one, at_one[1:], strict=False) if (a > 0) != (b > 0))
        assert (counts.inside, counts.on, counts.outside) == (p.degree - outside, 0, outside)
    return JuryTable(p, tuple(tuple(r) for r in as_expr), tuple(at_one), counts,
                     circle_verdict(counts, simple), stop, kind)
