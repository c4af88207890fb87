"""The algebraic criteria (P1–P3): the public functions over the exact layer."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Literal

import sympy as sp

from .errors import InputError, VariableError
from .exact.balls import HAVE_FLINT
from .exact.cauchy import inertia_of_coefficients
from .exact.charpoly import (
    charpoly_coefficients,
    charpoly_domain,
    matrix_verdict,
    rational_charpoly,
)
from .exact.hurwitz import hurwitz_table
from .exact.region2d import region_2d
from .exact.regions import lienard_chipart, region_1d
from .exact.routh import routh_table
from .models import Polynomial
from .parse import as_matrix, as_polynomial, as_symbol, rational_rows, substitute
from .results import (
    Conditions,
    HurwitzMatrix,
    Inertia,
    Region2D,
    RouthTable,
    Verdict,
    verdict_from_inertia,
)

__all__ = ["charpoly", "routh", "hurwitz", "inertia", "stability", "conditions", "region"]

Values = Mapping[object, object] | None


def charpoly(A: object, var: str | sp.Symbol = "lambda") -> sp.Poly:
    """The characteristic polynomial det(A − λE) of a square matrix (P1).

    Parameters
    ----------
    A : sympy.Matrix, nested sequence or numpy array
        Entries may be integers, rationals, floats (read exactly) or expressions in
        parameters.
    var : str or sympy.Symbol
        Name of the characteristic variable.

    Returns
    -------
    sympy.Poly
        det(A − λE), with the paper's sign: leading coefficient (−1)^n.

    Raises
    ------
    MatrixShapeError
        For a non-square or ragged matrix.

    Examples
    --------
    >>> charpoly([[0, 1], [-2, -3]])
    Poly(lambda**2 + 3*lambda + 2, lambda, domain='ZZ')
    >>> charpoly([[1, 2, 0], [0, 1, 0], [0, 0, 4]], var="s").all_coeffs()
    [-1, 6, -9, 4]

    Notes
    -----
    Berkowitz's division-free algorithm over the entries' domain: O(n^4) ring
    operations, exact, no expression swell for symbolic entries.
    """
    v = as_symbol(var)
    rows = rational_rows(A) if HAVE_FLINT else None
    if rows is not None:  # plain numbers: straight to flint, no sympy object per entry
        coeffs, integral = rational_charpoly(rows)
        if integral:
            return sp.Poly.from_list([sp.ZZ(c) for c in coeffs], v, domain=sp.ZZ)
        return sp.Poly.from_list([sp.QQ(c.numerator, c.denominator) for c in map(Fraction, coeffs)],
                                 v, domain=sp.QQ)
    M, _ = as_matrix(A)
    coeffs, dm = charpoly_domain(M)
    return sp.Poly.from_list(coeffs, v, domain=dm.domain)


def routh(p: object, var: str | sp.Symbol | None = None, *, at: Values = None) -> RouthTable:
    """The Routh table of a polynomial (P2) and what it says.

    Parameters
    ----------
    p : str, sympy expression or Poly, or coefficient sequence
        Coefficient sequences are **highest degree first**.
    var : str or sympy.Symbol, optional
        The variable; inferred when p has exactly one free symbol.
    at : mapping, optional
        Parameter values to substitute first.

    Returns
    -------
    RouthTable
        ``rows``, ``first_column``, ``special`` events, exact ``inertia`` and
        ``verdict`` for numeric coefficients; ``conditions`` and the parameter values
        where a pivot vanishes (``degenerate_values``) for symbolic ones.

    Examples
    --------
    >>> t = routh("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10")
    >>> t.inertia, t.verdict.name
    (Inertia(left=3, imaginary=0, right=2), 'UNSTABLE')
    >>> [e.kind for e in t.special]
    ['zero_pivot']
    >>> routh("s^3 + 3s^2 + 2s + K", var="s").conditions.factors
    (K, 6 - K)

    Notes
    -----
    Regular tables are fraction-free (O(n²) ring operations, entries are Hurwitz
    minors and their ratios); special cases use the fraction field, with ε signs
    taken exactly as ε → 0+ and axis roots counted by Sturm sequences in ω².
    """
    return routh_table(as_polynomial(p, var, at=at))


def hurwitz(p: object, var: str | sp.Symbol | None = None, *, at: Values = None
            ) -> HurwitzMatrix:
    """The Hurwitz matrix and its leading principal minors Δ1..Δn (P3).

    Parameters
    ----------
    p, var, at
        As for :func:`routh`.

    Returns
    -------
    HurwitzMatrix
        For a_n > 0 the polynomial is stable iff all minors are positive.

    Examples
    --------
    >>> h = hurwitz([1, 3, 3, 1])
    >>> h.minors, h.verdict.name
    ((3, 8, 8), 'ASYMPTOTICALLY_STABLE')
    """
    return hurwitz_table(as_polynomial(p, var, at=at))


def inertia(p: object, var: str | sp.Symbol | None = None, *, at: Values = None,
            method: Literal["auto", "cauchy"] = "auto") -> Inertia:
    """Exact numbers of roots left of, on, and right of the imaginary axis.

    Parameters
    ----------
    p, var, at
        As for :func:`routh`; the coefficients must be numbers.
    method : {"auto", "cauchy"}
        ``"auto"``: a Routh pass in certified ball arithmetic (python-flint ``arb``
        or mpmath intervals), with exact arithmetic where a sign cannot be
        certified; ``"cauchy"``: the exact Cauchy-index method only.

    Returns
    -------
    Inertia

    Examples
    --------
    >>> inertia("(s^2 + 1)(s - 2)(s + 3)")
    Inertia(left=1, imaginary=2, right=1)

    Notes
    -----
    Independent of :func:`routh`: axis and symmetric roots from gcd(p(λ), p(−λ)),
    the rest from the Cauchy index of v/u by Sturm sequences.
    """
    if method not in ("auto", "cauchy"):
        raise InputError(f"unknown method {method!r}; use 'auto' or 'cauchy'", value=method)
    poly = _numeric(as_polynomial(p, var, at=at), "inertia")
    return inertia_of_coefficients(poly.coeffs, method=method)[0]


def _numeric(p: Polynomial, what: str) -> Polynomial:
    if p.params:
        names = ", ".join(s.name for s in p.params)
        raise VariableError(f"{what} needs numeric coefficients; fix {names} with at=",
                            value=p)
    return p


def stability(system: object, var: str | sp.Symbol | None = None, *, at: Values = None
              ) -> Verdict | Conditions:
    """The verdict for a polynomial or a square matrix; conditions if it has parameters.

    Parameters
    ----------
    system : polynomial input (see :func:`routh`) or a matrix (nested lists, sympy
        Matrix, numpy array)
    var, at
        As for :func:`routh`.

    Returns
    -------
    Verdict or Conditions
        For a matrix, ``MARGINALLY_STABLE`` requires semisimple imaginary-axis
        eigenvalues.

    Examples
    --------
    >>> stability([[0, 1], [-1, 0]]).name
    'MARGINALLY_STABLE'
    >>> stability([[0, 1], [0, 0]]).name
    'UNSTABLE'
    >>> stability("s^2 + a s + 1", var="s")
    Conditions(a > 0)
    """
    if is_matrix(system):
        M, floats = as_matrix(system)
        if at:
            M = M.applyfunc(lambda e: substitute(e, at)[0])
        coeffs, _ = charpoly_coefficients(M)
        p = as_polynomial(coeffs, "lambda")
        if p.params:
            return conditions(p)
        inert, _ = inertia_of_coefficients(p.coeffs)
        return matrix_verdict(M, inert, list(p.coeffs))
    p = as_polynomial(system, var, at=at)
    if p.params:
        return conditions(p)
    inert, simple = inertia_of_coefficients(p.coeffs)
    return verdict_from_inertia(inert, simple)


def is_matrix(x: object) -> bool:
    if isinstance(x, sp.MatrixBase):
        return True
    if hasattr(x, "ndim"):
        return x.ndim == 2
    if isinstance(x, Sequence) and not isinstance(x, str) and x:
        return all(isinstance(r, Sequence) and not isinstance(r, str) for r in x)
    return False


def conditions(p: object, var: str | sp.Symbol | None = None,
               params: Sequence[str | sp.Symbol] | None = None, *, at: Values = None
               ) -> Conditions:
    """Necessary and sufficient stability conditions (Liénard–Chipart).

    Parameters
    ----------
    p, var, at
        As for :func:`routh`.
    params : sequence of names, optional
        Check that these are the parameters (the others must be fixed with ``at``).

    Returns
    -------
    Conditions
        Factors that must all be positive: a_0, a_2, … and Δ_{n−1}, Δ_{n−3}, …,
        multiplied by a_n where needed so that either sign of a_n is handled.

    Examples
    --------
    >>> conditions("a3 s^3 + a2 s^2 + a1 s + a0", var="s").factors
    (a0*a3, a2*a3, -a0*a3 + a1*a2)
    >>> conditions("s^3 + 3s^2 + 3s + 1 + K", var="s").factors
    (K + 1, 8 - K)
    """
    poly = as_polynomial(p, var, at=at)
    if params is not None:
        wanted = {as_symbol(s).name for s in params}
        extra = {s.name for s in poly.params} - wanted
        if extra:
            raise VariableError(f"parameters {sorted(extra)} are not among {sorted(wanted)}; "
                                "fix them with at=", value=p)
    return lienard_chipart(poly)


def region(p: object, var: str | sp.Symbol | None = None,
           param: str | sp.Symbol | Sequence[str | sp.Symbol] | None = None, *,
           at: Values = None, bounds: Sequence[Sequence[object]] | None = None
           ) -> sp.Set | Region2D:
    """The exact set of parameter values giving asymptotic stability.

    Parameters
    ----------
    p, var, at
        As for :func:`routh`.
    param : name, or a pair of names
        One parameter: the answer is a ``sympy.Set`` (unions of open intervals with
        exact algebraic endpoints). Two parameters: a :class:`Region2D`.
    bounds : ((lo, hi), (lo, hi)), optional
        The box for two parameters (default ((-10, 10), (-10, 10))).

    Returns
    -------
    sympy.Set or Region2D

    Examples
    --------
    >>> region("s^3 + 3s^2 + 3s + 1 + K", "s", "K")
    Interval.open(-1, 8)
    >>> region("s^2 + K s + K - 2", "s", "K")
    Interval.open(2, oo)
    """
    poly = as_polynomial(p, var, at=at)
    if param is None:
        if len(poly.params) not in (1, 2):
            raise VariableError("name the parameter(s) of the region", value=p)
        names = poly.params
    elif isinstance(param, str | sp.Symbol):
        names = (as_symbol(param),)
    else:
        names = tuple(as_symbol(s) for s in param)
    symbols = {s.name: s for s in poly.params}
    resolved = tuple(symbols.get(s.name, s) for s in names)
    if len(resolved) == 1:
        return region_1d(poly, resolved[0])
    if len(resolved) == 2:
        return region_2d(poly, resolved, bounds)
    raise InputError("region takes one or two parameters", value=param)
