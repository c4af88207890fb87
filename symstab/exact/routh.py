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

from dataclasses import dataclass

import sympy as sp
from sympy.polys.domains import Domain

from ..models import Polynomial
from ..results import Inertia, RouthEvent, RouthTable, verdict_from_inertia
from .cauchy import axis_roots
from .domain import factors_of, limit_sign

__all__ = ["routh_table", "ff_rows"]

EPSILON = sp.Symbol("epsilon", positive=True)


def _split(coeffs) -> tuple[list, list]:
    even, odd = list(coeffs[0::2]), list(coeffs[1::2])
    return even, odd


def ff_rows(coeffs, ring: Domain) -> tuple[list[list], bool]:
    """Fraction-free Routh rows over ``ring``; stops at the first zero pivot.

    Returns the rows computed and whether the table is regular (every pivot non-zero).

    Examples
    --------
    >>> rows, regular = ff_rows([sp.ZZ(1), sp.ZZ(3), sp.ZZ(3), sp.ZZ(2)], sp.ZZ)
    >>> [r[0] for r in rows], regular
    ([1, 3, 7, 14], True)
    """
    n = len(coeffs) - 1
    rows = list(_split(coeffs))
    zero = ring.zero
    if ring.is_zero(rows[1][0]) if rows[1] else True:
        return rows[:1], False
    for i in range(1, n):
        prev, cur = rows[i - 1], rows[i]
        d = rows[i - 2][0] if i >= 3 else ring.one
        width = (n - i - 1) // 2 + 1
        nxt = []
        for j in range(width):
            a = prev[j + 1] if j + 1 < len(prev) else zero
            b = cur[j + 1] if j + 1 < len(cur) else zero
            value = cur[0] * a - prev[0] * b
            nxt.append(value if d == ring.one else ring.exquo(value, d))
        rows.append(nxt)
        if ring.is_zero(nxt[0]):
            return rows, False
    return rows, True


@dataclass
class _FieldTable:
    rows: list[list]
    domain: Domain
    events: list[RouthEvent]
    first_auxiliary: tuple[int, list] | None  # (power, coefficients) of the first zero row


def _field_routh(coeffs, field: Domain, var: sp.Symbol) -> _FieldTable:
    n = len(coeffs) - 1
    domain = field
    rows = list(_split(coeffs))
    events: list[RouthEvent] = []
    first_aux = None
    for i in range(1, n + 1):
        cur, prev = rows[i], rows[i - 1]
        power = n - i
        if all(domain.is_zero(c) for c in cur):
            m = power + 1
            aux = sp.Add(*[domain.to_sympy(c) * var ** (m - 2 * j) for j, c in enumerate(prev)])
            events.append(RouthEvent("zero_row", power, aux))
            if first_aux is None:
                first_aux = (m, list(prev))
            cur = [domain.convert(m - 2 * j) * c for j, c in enumerate(prev) if m - 2 * j > 0]
            cur += [domain.zero] * (power // 2 + 1 - len(cur))
            rows[i] = cur
        if domain.is_zero(cur[0]):
            if domain is field:
                domain = field.unify(sp.QQ.frac_field(EPSILON))
                rows = [[domain.convert_from(c, field) for c in r] for r in rows]
                cur, prev = rows[i], rows[i - 1]
                if first_aux is not None:
                    first_aux = (first_aux[0], [domain.convert_from(c, field)
                                                for c in first_aux[1]])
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
    return _FieldTable(rows, domain, events, first_aux)


def _axis_count(table: _FieldTable, var: sp.Symbol) -> tuple[int, bool]:
    if table.first_auxiliary is None:
        return 0, True
    m, coeffs = table.first_auxiliary
    values = [table.domain.to_sympy(c) for c in coeffs]
    if table.domain.is_FractionField:  # limit ε → 0 of the direction of the coefficients
        orders = [_order(v) for v in values]
        low = min(o for o in orders if o is not None)
        values = [sp.limit(v / EPSILON**low, EPSILON, 0, "+") if o == low else 0
                  for v, o in zip(values, orders, strict=True)]
    full = [0] * (m + 1)
    for j, v in enumerate(values):
        full[2 * j] = v
    imaginary, _pairs, simple = axis_roots(sp.Poly(full, var, domain=sp.QQ))
    return imaginary, simple


def _order(v: sp.Expr) -> int | None:
    if v == 0:
        return None
    num, den = sp.fraction(sp.cancel(v))
    low = lambda e: min(m[0] for m in sp.Poly(e, EPSILON).monoms())  # noqa: E731
    return low(num) - low(den)


def _textbook_rows(ring: Domain, rows: list[list]) -> tuple[tuple[sp.Expr, ...], ...]:
    to = ring.to_sympy
    out = [tuple(to(c) for c in rows[0]), tuple(to(c) for c in rows[1])]
    for i in range(2, len(rows)):
        scale = to(rows[i - 1][0])
        out.append(tuple(sp.cancel(to(c) / scale) for c in rows[i]))
    return tuple(out)


def routh_table(p: Polynomial) -> RouthTable:
    """The Routh table of a :class:`Polynomial`; see :func:`symstab.routh`."""
    ring, coeffs = p.domain, p.domain_coeffs
    rows, regular = ff_rows(coeffs, ring)
    if regular and p.is_numeric:
        table = _textbook_rows(ring, rows)
        signs = [1 if row[0] > 0 else -1 for row in table]
        right = sum(1 for a, b in zip(signs, signs[1:], strict=False) if a != b)
        inertia = Inertia(p.degree - right, 0, right)
        return RouthTable(p, table, inertia=inertia, verdict=verdict_from_inertia(inertia, True))
    if regular:
        return _symbolic_table(p, _textbook_rows(ring, rows), rows)
    field = ring.get_field()
    ft = _field_routh([field.convert_from(c, ring) for c in coeffs], field, p.var)
    table = tuple(tuple(ft.domain.to_sympy(c) for c in row) for row in ft.rows)
    eps = EPSILON if ft.domain is not field else None
    if not p.is_numeric:
        return _symbolic_table(p, table, None, ft.events, eps)
    signs = [limit_sign(row[0], ft.domain) for row in ft.rows]
    right = sum(1 for a, b in zip(signs, signs[1:], strict=False) if a != b)
    imaginary, simple = _axis_count(ft, p.var)
    inertia = Inertia(p.degree - right - imaginary, imaginary, right)
    return RouthTable(p, table, eps, tuple(ft.events), inertia,
                      verdict_from_inertia(inertia, simple))


def _symbolic_table(p: Polynomial, table, ff, events=(), eps=None) -> RouthTable:
    from .hurwitz import hurwitz_minors
    from .regions import conditions_from_minors, real_roots_of

    minors = hurwitz_minors(p, ff)
    conds = conditions_from_minors(p, minors)
    degenerate = []
    for m in minors[:-1]:
        for f in factors_of(m, p.params):
            if f.free_symbols and f not in degenerate:
                degenerate.append(f)
    values: tuple = ()
    if len(p.params) == 1:
        values = tuple(sorted({r for f in degenerate for r in real_roots_of(f, p.params[0])},
                              key=lambda r: float(r)))
    return RouthTable(p, table, eps, tuple(events), conditions=conds,
                      degenerate=tuple(degenerate), degenerate_values=values)
