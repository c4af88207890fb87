"""Input layer: a delay equation given by its matrices or in the paper's form (2), coerced
to the :class:`~symstab.input.models.QuasiPolynomial` as a typed string is
(:func:`~symstab.input.parse.as_quasi_polynomial`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import sympy as sp

from ..errors import DegenerateError, InputError, MatrixShapeError, shown
from ..options import checked
from .limits import MAX_DEGREE
from .models import QuasiPolynomial
from .numbers import coerce_number
from .parse import as_matrix, as_quasi_polynomial, as_symbol

__all__ = ["quasi_from_matrices", "quasi_from_form2"]


@checked
def quasi_from_matrices(A0: object, delayed: Sequence[tuple[object, object]], *,
                        var: str | sp.Symbol = "lambda") -> QuasiPolynomial:
    """det(λE − A0 − Σ_j A_j e^{−λτ_j}) of x'(t) = A0 x(t) + Σ_j A_j x(t − τ_j), exact.

    Parameters
    ----------
    A0 : matrix
    delayed : sequence of (A_j, tau_j)
    var : str or Symbol

    Returns
    -------
    QuasiPolynomial

    Examples
    --------
    >>> str(quasi_from_matrices([[0, 1], [-1, 0]], [([[0, 0], [0, -1]], 1)]).as_expr())
    'lambda**2 + lambda*exp(-lambda) + 1'
    """
    M0, floats = as_matrix(A0)
    x = as_symbol(var)
    n = M0.rows
    delayed = _pairs(delayed, "delayed", "(matrix, delay)")
    zs = sp.symbols(f"_z0:{len(delayed)}")
    total = x * sp.eye(n) - M0
    taus = []
    for z, (A, tau) in zip(zs, delayed, strict=True):
        Aj, fl = as_matrix(A)
        floats |= fl
        if Aj.shape != M0.shape:
            raise MatrixShapeError("delayed matrices must have the shape of A0", value=A)
        t, fl = coerce_number(tau)
        floats |= fl
        taus.append(t)
        total -= z * Aj
    det = sp.expand(total.det(method="berkowitz"))  # division-free, n is small here
    expr = det.subs({z: sp.exp(-t * x) for z, t in zip(zs, taus, strict=True)})
    q = as_quasi_polynomial(expr, x)
    return QuasiPolynomial(q.terms, q.var, floats)


def _pairs(items: object, what: str, pair: str) -> list[tuple[object, object]]:
    """A sequence of pairs, checked before anything is read from it."""
    if isinstance(items, str | bytes | Mapping) or not isinstance(items, Sequence):
        raise InputError(f"{what} must be a sequence of pairs {pair}, got {shown(items)}",
                         value=items)
    if len(items) > MAX_DEGREE:
        raise InputError(f"{what}: {len(items)} terms, beyond the documented limit "
                         f"{MAX_DEGREE}", value=len(items))
    out = []
    for item in items:
        if isinstance(item, str | bytes) or not isinstance(item, Sequence) or len(item) != 2:
            raise InputError(f"{what}: each term is a pair {pair}, got {shown(item)}",
                             value=item)
        out.append((item[0], item[1]))
    return out


@checked
def quasi_from_form2(a: Sequence, b: Mapping[int, Sequence[tuple[object, object]]], *,
                     var: str | sp.Symbol = "lambda") -> QuasiPolynomial:
    """The paper's form (2): f(λ) = λ^n + Σ_{k<n} λ^k (a_k + Σ_j b_{k,j} e^{−λτ_{k,j}}).

    Parameters
    ----------
    a : sequence
        a_0, a_1, …, a_{n−1} (**lowest degree first**, as the paper indexes them); n is
        ``len(a)``.
    b : mapping
        k ↦ [(b_{k,j}, τ_{k,j}), …] for the delayed terms of y^(k) (k < n).
    var : str or Symbol

    Returns
    -------
    QuasiPolynomial

    Examples
    --------
    >>> q = quasi_from_form2([1, "0.5"], {0: [("0.6", 2)]})  # y'' + 0.5y' + y + 0.6y(t-2)
    >>> str(q.as_expr())
    'lambda**2 + lambda/2 + 1 + 3*exp(-2*lambda)/5'
    """
    x = as_symbol(var)
    if isinstance(a, str | bytes | Mapping) or not isinstance(a, Sequence):
        raise InputError(f"a must be a sequence a_0, a_1, …, got {shown(a)}", value=a)
    if not isinstance(b, Mapping):
        raise InputError(f"b must be a mapping k -> [(b_kj, tau_kj), …], got {shown(b)}",
                         value=b)
    n = len(a)
    if n < 1:
        raise DegenerateError("form (2) needs at least a_0", value=a)
    if n > MAX_DEGREE:
        raise InputError(f"degree {n} is beyond the documented limit {MAX_DEGREE}", value=n)
    expr = x**n
    floats = False
    for k, ak in enumerate(a):
        c, fl = coerce_number(ak)
        floats |= fl
        expr += c * x**k
    for k, items in b.items():
        if not isinstance(k, int) or isinstance(k, bool):
            raise InputError(f"b's keys are the orders k of the derivatives (integers), got "
                             f"{shown(k)}", value=k)
        items = _pairs(items, f"b[{k}]", "(b_kj, tau_kj)")
        if not 0 <= int(k) < n:
            raise InputError(f"b_k needs 0 <= k < n = {n}, got k = {k} (a delayed top "
                             "derivative makes the equation neutral)", value=b)
        for bk, tau in items:
            c, fl1 = coerce_number(bk)
            t, fl2 = coerce_number(tau)
            floats |= fl1 or fl2
            expr += c * x ** int(k) * sp.exp(-t * x)
    q = as_quasi_polynomial(expr, x)
    return QuasiPolynomial(q.terms, q.var, floats or q.floats_converted)
