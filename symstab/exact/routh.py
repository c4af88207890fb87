"""Routh tables (P2), exact over a sympy domain.

The regular table is computed fraction-free over R = ZZ or ZZ[params] with the
recursion (rows G_0, G_1, … of λ^n, λ^(n−1), …)::

    G_{i+1}[j] = (G_i[0] G_{i−1}[j+1] − G_{i−1}[0] G_i[j+1]) / d_i,
    d_1 = d_2 = 1,  d_i = G_{i−2}[0]  (i ≥ 3),

whose divisions are exact; its pivots are the Hurwitz minors, G_i[0] = Δ_i, and the
textbook rows are r_i = G_i / Δ_{i−1}.  Entries never swell: they are Hurwitz-type
determinants.  When a pivot vanishes the table is recomputed in the fraction field
with the special cases: a zero pivot in a non-zero row is replaced by ε (signs are
exact limits as ε → 0+), a row of zeros by the derivative of the auxiliary
polynomial of the row above.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp
from sympy.polys.domains import Domain

from ..errors import InputError
from ..input.limits import MAX_EPSILON_DEGREE, MAX_TABLE_DEGREE
from ..input.models import Polynomial
from ..results import Inertia, RouthEvent, RouthTable, verdict_from_inertia
from .cauchy import symmetric_split
from .domain import FACTOR_TERMS, expr_of, fast_ring, limit_sign, ring_factors
from .minors import ff_rows, ring_minors, split_parity
from .number_field import field_sign, generators
from .regions import lienard_chipart, real_roots_of

__all__ = ["routh_table", "field_epsilon_table"]

EPSILON = sp.Symbol("epsilon", positive=True)


@dataclass
class _FieldTable:
    rows: list[list]
    domain: Domain
    events: list[RouthEvent]


def _field_routh(coeffs, field: Domain, var: sp.Symbol) -> _FieldTable:
    n = len(coeffs) - 1
    domain = field
    rows = list(split_parity(coeffs))
    events: list[RouthEvent] = []
    for i in range(1, n + 1):
        cur, prev = rows[i], rows[i - 1]
        power = n - i
        if all(domain.is_zero(c) for c in cur):
            m = power + 1
            aux = sp.Add(*[domain.to_sympy(c) * var ** (m - 2 * j) for j, c in enumerate(prev)])
            events.append(RouthEvent("zero_row", power, aux))
            cur = [domain.convert(m - 2 * j) * c for j, c in enumerate(prev) if m - 2 * j > 0]
            cur += [domain.zero] * (power // 2 + 1 - len(cur))
            rows[i] = cur
        if domain.is_zero(cur[0]):
            if domain is field:
                domain = field.unify(sp.QQ.frac_field(EPSILON))
                rows = [[domain.convert_from(c, field) for c in r] for r in rows]
                cur, prev = rows[i], rows[i - 1]
            cur[0] = domain.convert(EPSILON)
            events.append(RouthEvent("zero_pivot", power))
        if i == n:
            break
        width = (n - i - 1) // 2 + 1
        nxt = []
        for j in range(width):
            a = prev[j + 1] if j + 1 < len(prev) else domain.zero
            b = cur[j + 1] if j + 1 < len(cur) else domain.zero
            nxt.append(domain.quo(cur[0] * a - prev[0] * b, cur[0]))
        rows.append(nxt)
    return _FieldTable(rows, domain, events)


def field_epsilon_table(coeffs: list[sp.Expr], var: sp.Symbol):
    """The Routh table of a polynomial with real algebraic coefficients (highest first)
    that needs the special cases, over K = ℚ(coefficients) — ε adjoined, K(ε), when a
    pivot vanishes: (rows as sympy expressions, ε or None, events, first-column signs as
    ε → 0+, each sign decided exactly in the number field).

    >>> rows, eps, events, signs = field_epsilon_table(
    ...     [1, 1, 2, 2, sp.sqrt(2)], sp.Symbol("s"))
    >>> rows[2], signs
    ((epsilon, sqrt(2)), [1, 1, 1, -1, 1])
    """
    gens = generators(coeffs)
    K = sp.QQ.algebraic_field(*gens) if gens else sp.QQ
    ft = _field_routh([K.from_sympy(sp.sympify(c)) for c in coeffs], K, var)

    def sign(c) -> int:
        return field_sign(K.to_sympy(c))

    rows = tuple(tuple(sp.expand(ft.domain.to_sympy(c)) if ft.domain is K else
                       sp.factor_terms(sp.cancel(ft.domain.to_sympy(c))) for c in row)
                 for row in ft.rows)
    signs = [limit_sign(row[0], ft.domain, sign) for row in ft.rows]
    return rows, (EPSILON if ft.domain is not K else None), tuple(ft.events), signs


def _right_from_table(ft: _FieldTable) -> int:
    """Sign changes in the first column of an (ε-method) table."""
    signs = [limit_sign(row[0], ft.domain) for row in ft.rows]
    return sum(1 for a, b in zip(signs, signs[1:], strict=False) if a != b)


def _special_inertia(p: Polynomial, ft: _FieldTable) -> tuple[Inertia, bool]:
    """Exact inertia of a numeric polynomial whose table ``ft`` needed a special case.

    The ε-method alone miscounts when p has imaginary-axis roots (for
    (λ − 2)(λ + 1)²(λ² + 1) it never meets a row of zeros and reports no axis root),
    and sign changes below a row of zeros miscount when the auxiliary polynomial has
    repeated roots.  So p is split as g·q with g = gcd(p(λ), p(−λ)) — the auxiliary
    polynomial of the first zero row when there is one: g holds the axis roots (counted
    by Sturm sequences in ω²) and the pairs {r, −r} (one right root each), and q has no
    roots symmetric about 0, where the table with the ε-method counts exactly.
    """
    x = p.var
    imaginary, pairs, simple, q = symmetric_split(sp.Poly(p.coeffs, x, domain=sp.QQ))
    if q.degree() == p.degree:  # nothing split off: ft is already q's table
        right = _right_from_table(ft)
    elif q.degree() > 0:
        qt = _field_routh([sp.QQ.convert(c) for c in q.all_coeffs()], sp.QQ, x)
        right = pairs + _right_from_table(qt)
    else:
        right = pairs
    return Inertia(p.degree - right - imaginary, imaginary, right), simple


def _textbook_rows(ring: Domain, rows: list[list]) -> tuple[tuple[sp.Expr, ...], ...]:
    def to(x):
        return expr_of(ring, x)

    out = [tuple(to(c) for c in rows[0]), tuple(to(c) for c in rows[1])]
    small = ring.is_Numerical or all(len(c.terms()) <= FACTOR_TERMS for r in rows for c in r)
    fast, to_fast, back = fast_ring(ring)
    for i in range(2, len(rows)):
        scale = rows[i - 1][0]
        if not small:
            out.append(tuple(to(c) / to(scale) for c in rows[i]))
        elif ring.is_Numerical:
            field = ring.get_field()
            d = field.convert(scale, ring)
            out.append(tuple(field.to_sympy(field.convert(c, ring) / d) for c in rows[i]))
        else:  # r_i = G_i / Δ_{i−1} in lowest terms: a gcd in the ring, not sympy.cancel
            d = to_fast(scale)
            out.append(tuple(_lowest_terms(ring, fast, to_fast(c), d, back) for c in rows[i]))
    return tuple(out)


def _lowest_terms(ring: Domain, fast, num, den, back) -> sp.Expr:
    """num/den (elements of the fast ring) with their gcd divided out, the denominator's
    leading coefficient positive (sympy's ``cancel`` convention)."""
    if fast.is_zero(num):
        return sp.Integer(0)
    if fast is ring:
        p, q = num.cancel(den)
    else:
        g = num.gcd(den)
        p, q = back(fast.exquo(num, g)), back(fast.exquo(den, g))
        if ring.domain.is_negative(q.LC):
            p, q = -p, -q
    return expr_of(ring, p) / expr_of(ring, q)


def routh_table(p: Polynomial) -> RouthTable:
    """The Routh table of a :class:`Polynomial`; see :func:`symstab.routh`."""
    if p.degree > MAX_TABLE_DEGREE:
        raise InputError(f"a Routh table of degree {p.degree} is beyond the documented limit "
                         f"{MAX_TABLE_DEGREE}; symstab.inertia and symstab.stability decide "
                         "it exactly without the table", value=p)
    ring, coeffs = p.domain, p.domain_coeffs
    if p.is_numeric and ring.is_QQ:  # c·p with integer coefficients: rows over ZZ (fast,
        # no gcd per entry); every textbook row of c·p is c times that of p
        scale = math.lcm(*(int(c.denominator) for c in coeffs))
        ints = [sp.ZZ(int(c.numerator) * (scale // int(c.denominator))) for c in coeffs]
        fast, to, back = fast_ring(sp.ZZ)
        rows, regular = ff_rows([to(c) for c in ints], fast)
        if regular:
            rows = [[back(c) for c in row] for row in rows]
            table = tuple(tuple(c / scale for c in row) for row in _textbook_rows(sp.ZZ, rows))
            signs = [1 if row[0] > 0 else -1 for row in table]
            right = sum(1 for a, b in zip(signs, signs[1:], strict=False) if a != b)
            inertia = Inertia(p.degree - right, 0, right)
            return RouthTable(p, table, inertia=inertia,
                              verdict=verdict_from_inertia(inertia, True))
    fast, to, back = fast_ring(ring)
    rows, regular = ff_rows([to(c) for c in coeffs], fast)
    rows = [[back(c) for c in row] for row in rows]
    if regular and p.is_numeric:
        table = _textbook_rows(ring, rows)
        signs = [1 if row[0] > 0 else -1 for row in table]
        right = sum(1 for a, b in zip(signs, signs[1:], strict=False) if a != b)
        inertia = Inertia(p.degree - right, 0, right)
        return RouthTable(p, table, inertia=inertia, verdict=verdict_from_inertia(inertia, True))
    if regular:
        return _symbolic_table(p, _textbook_rows(ring, rows), rows)
    if p.degree > MAX_EPSILON_DEGREE:
        raise InputError(f"this Routh table needs the epsilon method (a zero pivot or a row of "
                         f"zeros); its entries grow too large beyond degree {MAX_EPSILON_DEGREE} "
                         f"(the documented limit; this one has degree {p.degree}): "
                         "symstab.inertia and symstab.stability decide it exactly", value=p)
    field = ring.get_field()
    ft = _field_routh([field.convert_from(c, ring) for c in coeffs], field, p.var)
    table = tuple(tuple(ft.domain.to_sympy(c) for c in row) for row in ft.rows)
    eps = EPSILON if ft.domain is not field else None
    if not p.is_numeric:
        return _symbolic_table(p, table, None, ft.events, eps)
    inertia, simple = _special_inertia(p, ft)
    return RouthTable(p, table, eps, tuple(ft.events), inertia,
                      verdict_from_inertia(inertia, simple))


def _symbolic_table(p: Polynomial, table, ff, events=(), eps=None) -> RouthTable:
    ring = p.domain
    pivots = [r[0] for r in ff[1:-1]] if ff is not None else \
        ring_minors(p.domain_coeffs, ring)[:-1]
    degenerate: list[sp.Expr] = []
    for m in pivots:
        for f in ring_factors(m, ring):
            if f.free_symbols and f not in degenerate:
                degenerate.append(f)
    values: tuple = ()
    if len(p.params) == 1:
        values = tuple(sorted({r for f in degenerate for r in real_roots_of(f, p.params[0])},
                              key=lambda r: float(r)))
    minors = [r[0] for r in ff[1:]] if ff is not None else None
    return RouthTable(p, table, eps, tuple(events), conditions=lienard_chipart(p, minors),
                      degenerate=tuple(degenerate), degenerate_values=values)
