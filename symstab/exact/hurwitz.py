"""Hurwitz matrices and their leading principal minors (P3), fraction-free.

The minors Δ1..Δn are the pivots of the fraction-free Routh recursion
(:func:`.routh.ff_rows`); when one of them vanishes identically the remaining ones are
computed as determinants over the coefficient domain (sympy ``DomainMatrix``).
"""

from __future__ import annotations

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from ..errors import InputError
from ..limits import MAX_TABLE_DEGREE
from ..models import Polynomial
from ..results import HurwitzMatrix, Verdict

__all__ = ["hurwitz_matrix", "hurwitz_minors", "hurwitz_table"]


def hurwitz_matrix(coeffs: list) -> list[list]:
    """The n × n Hurwitz matrix of coefficients given highest degree first.

    Row i, column j holds a_{n−(2j−i+1)} (zero outside 0..n).

    Examples
    --------
    >>> hurwitz_matrix([1, 2, 3, 4])
    [[2, 4, 0], [1, 3, 0], [0, 2, 4]]
    """
    n = len(coeffs) - 1
    zero = coeffs[0] * 0
    return [[coeffs[2 * j - i + 1] if 0 <= 2 * j - i + 1 <= n else zero for j in range(n)]
            for i in range(n)]


def ring_minors(coeffs, ring) -> list:
    """Δ1..Δn as elements of ``ring`` (fraction-free recursion, determinants as fallback)."""
    from .domain import fast_ring
    from .routh import ff_rows

    n = len(coeffs) - 1
    fast, to, back = fast_ring(ring)
    rows, regular = ff_rows([to(c) for c in coeffs], fast)
    minors = [back(rows[i][0]) for i in range(1, len(rows))]
    if not regular or len(minors) < n:
        H = DomainMatrix(hurwitz_matrix(list(coeffs)), (n, n), ring)
        for k in range(len(minors) + 1, n + 1):
            minors.append(H[:k, :k].det())
    return minors[:n]


def hurwitz_minors(p: Polynomial) -> list[sp.Expr]:
    """Δ1..Δn of p as sympy expressions (of p's own coefficients)."""
    return [p.domain.to_sympy(m) for m in ring_minors(p.domain_coeffs, p.domain)]


def hurwitz_table(p: Polynomial) -> HurwitzMatrix:
    """The :class:`HurwitzMatrix` of p; see :func:`symstab.hurwitz`."""
    if p.degree > MAX_TABLE_DEGREE:
        raise InputError(f"a Hurwitz matrix of degree {p.degree} is beyond the documented "
                         f"limit {MAX_TABLE_DEGREE}; symstab.inertia and symstab.stability "
                         "decide it exactly without it", value=p)
    minors = hurwitz_minors(p)
    matrix = sp.ImmutableMatrix(hurwitz_matrix(list(p.coeffs)))
    verdict = None
    if p.is_numeric:
        sign = 1 if p.coeffs[0] > 0 else -1
        signs = [sign ** (k + 1) * m for k, m in enumerate(minors)]
        if all(s > 0 for s in signs):
            verdict = Verdict.ASYMPTOTICALLY_STABLE
        else:  # marginal or unstable: Hurwitz minors cannot tell; exact inertia can
            from .cauchy import verdict_of

            verdict = verdict_of(p)
    return HurwitzMatrix(p, matrix, tuple(minors), verdict)
