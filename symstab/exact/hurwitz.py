"""Hurwitz matrices (P3): the result object of :func:`symstab.hurwitz`.

The minors themselves are computed in :mod:`.minors`.
"""

from __future__ import annotations

import sympy as sp

from ..errors import InputError
from ..input.limits import MAX_TABLE_DEGREE
from ..input.models import Polynomial
from ..results import HurwitzMatrix, Verdict
from .cauchy import verdict_of
from .minors import hurwitz_matrix, ring_minors

__all__ = ["hurwitz_minors", "hurwitz_table"]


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
            verdict = verdict_of(p)
    return HurwitzMatrix(p, matrix, tuple(minors), verdict)
