"""The algebraic criteria (P1–P3): the public functions over the exact layer."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Literal

import sympy as sp

from ..errors import InputError, SymstabError, VariableError, shown
from ..exact.balls import HAVE_FLINT
from ..exact.cauchy import inertia_of_coefficients
from ..exact.charpoly import (
    charpoly_coefficients,
    charpoly_domain,
    matrix_verdict,
    rational_charpoly,
)
from ..exact.circle import cayley, circle_inertia, circle_verdict, matrix_circle_verdict
from ..exact.hurwitz import hurwitz_table
from ..exact.jury import jury_table
from ..exact.number_field import field_inertia, field_of, field_routh, field_sign, generators
from ..exact.region2d import region_2d
from ..exact.regions import lienard_chipart, region_1d
from ..exact.routh import field_epsilon_table, routh_table
from ..exact.transfer import pole_polynomial
from ..input.models import Polynomial, StateSpace, TransferFunction, TransferMatrix
from ..input.numbers import irrational_constant, reading_floats, transcendental_constant
from ..input.parse import (
    as_matrix,
    as_polynomial,
    as_quasi_polynomial,
    as_symbol,
    parse_expr,
    rational_rows,
    substitute,
)
from ..input.readers import is_model, parametric_denominator, read_model
from ..numeric.field_region import field_region_1d
from ..options import checked
from ..results import (
    CircleInertia,
    Conditions,
    HurwitzMatrix,
    Inertia,
    JuryTable,
    Region2D,
    RouthTable,
    Verdict,
    verdict_from_inertia,
)
from .constants import (
    algebraic_in_parameters,
    conditions_over_field,
    constant_region_1d,
    constant_sign,
    transcendental_in_parameters,
)

__all__ = ["charpoly", "routh", "hurwitz", "jury", "inertia", "stability", "conditions",
           "region"]

Values = Mapping[object, object] | None
Sense = Literal["continuous", "discrete"] | None


def _sense(sense: object, own: str | None, what: str) -> str:
    if sense is not None and sense not in ("continuous", "discrete"):
        raise InputError(f"sense is 'continuous' (roots left of the imaginary axis) or "
                         f"'discrete' (inside the unit circle), got {shown(sense)}", value=sense)
    if sense is not None and own is not None and sense != own:
        raise InputError(f"a {own}-time system given to {what} with sense={shown(sense)}",
                         value=sense)
    return sense or own or "continuous"


def algebraic_coefficients(p: object, var, at: Values) -> list[sp.Expr] | None:
    """The coefficients (highest first) of a typed numeric polynomial with real algebraic
    constants (√2, 2^(1/3)), or None when it has none — or a transcendental one, or
    parameters, or delays (those go elsewhere or are refused as before)."""
    if not isinstance(p, str | sp.Expr):
        return None
    expr = parse_expr(p).expr if isinstance(p, str) else p
    if irrational_constant(expr) is None or transcendental_constant(expr) is not None or \
            expr.has(sp.exp):
        return None
    try:
        q = as_quasi_polynomial(expr, var, at=at, constants=True)
    except SymstabError:
        return None
    if len(q.terms) > 1 or not q.is_numeric:
        return None
    return list(q.terms[0][1])


def _field_inertia(coeffs: list[sp.Expr]) -> tuple[Inertia, bool]:
    found = field_of(coeffs)
    if found is None:  # pragma: no cover - algebraic_coefficients checked it
        raise InputError("the coefficients are not real algebraic numbers", value=coeffs)
    left, imaginary, right, simple = field_inertia(*found)
    return Inertia(left, imaginary, right), simple


def _characteristic(p: object, var, at: Values, sense: object, what: str
                    ) -> tuple[Polynomial, str, sp.Matrix | None]:
    """(characteristic polynomial, sense, state matrix or None) of any system input: a
    polynomial, a square matrix, a state-space or transfer-function model (symstab's or
    python-control's, scipy's, sympy's, an (A, B, C, D) tuple)."""
    symbolic = parametric_denominator(p)
    if symbolic is not None:  # a sympy transfer function with parameters: its poles
        den, x = symbolic
        return (as_polynomial(den, var if var is not None else x, at=at),
                _sense(sense, None, what), None)
    if is_model(p):
        model = read_model(p)
        own = "discrete" if model.dt is not None else "continuous"
        if isinstance(model, StateSpace):
            v = var if var is not None else ("z" if own == "discrete" else "lambda")
            poly, M = _matrix_characteristic(sp.Matrix(model.A), at, v)
            return poly, _sense(sense, own, what), M
        if isinstance(model, TransferMatrix):  # its poles: the McMillan denominator
            poles = pole_polynomial(sp.Matrix(model.entries), model.var) * \
                model.hidden_factor  # the entries' shared factors, as typed
            return (as_polynomial(poles.all_coeffs(), var if var is not None else model.var),
                    _sense(sense, own, what), None)
        assert isinstance(model, TransferFunction)
        return (as_polynomial(list(model.den), var if var is not None else model.var, at=at),
                _sense(sense, own, what), None)
    if is_matrix(p):
        poly, M = _matrix_characteristic(as_matrix(p)[0], at, var or "lambda")
        return poly, _sense(sense, None, what), M
    return as_polynomial(p, var, at=at), _sense(sense, None, what), None


def _matrix_characteristic(M: sp.Matrix, at: Values, var) -> tuple[Polynomial, sp.Matrix]:
    """det(M − λE) with the values ``at`` substituted first, and that matrix."""
    if at:
        M = M.applyfunc(lambda e: substitute(e, at)[0])
    coeffs, _ = charpoly_coefficients(M)
    return as_polynomial(coeffs, var), M


def _continuous_only(p: object, var, at: Values, what: str) -> Polynomial:
    poly, sense, _ = _characteristic(p, var, at, None, what)
    if sense == "discrete":
        raise InputError(f"{what} is a continuous-time criterion (roots left of the "
                         "imaginary axis); for a discrete system use stability, inertia, "
                         "conditions or region, which follow the sample time (or "
                         "sense='discrete')", value=p)
    return poly


@checked
def charpoly(A: object, var: str | sp.Symbol = "lambda", *, floats: str = "binary") -> sp.Poly:
    """The characteristic polynomial det(A − λE) of a square matrix (P1).

    Parameters
    ----------
    A : sympy.Matrix, nested sequence or numpy array
        Entries may be integers, rationals, floats (read exactly) or expressions in
        parameters.
    var : str or sympy.Symbol
        Name of the characteristic variable.
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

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
    with reading_floats(floats):
        v = as_symbol(var)
        if is_model(A):
            model = read_model(A)
            if not isinstance(model, StateSpace):
                raise InputError("charpoly takes a matrix or a state-space model; a transfer "
                                 "function's characteristic polynomial is its denominator",
                                 value=A)
            A = sp.Matrix(model.A)
        rows = rational_rows(A) if HAVE_FLINT else None
        if rows is not None:  # plain numbers: straight to flint, no sympy object per entry
            coeffs, integral = rational_charpoly(rows)
            if integral:
                return sp.Poly.from_list([sp.ZZ(c) for c in coeffs], v, domain=sp.ZZ)
            return sp.Poly.from_list([sp.QQ(c.numerator, c.denominator)
                                      for c in map(Fraction, coeffs)], v, domain=sp.QQ)
        M, _ = as_matrix(A)
        coeffs, dm = charpoly_domain(M)
        return sp.Poly.from_list(coeffs, v, domain=dm.domain)


@checked
def routh(p: object, var: str | sp.Symbol | None = None, *, at: Values = None,
          floats: str = "binary") -> RouthTable:
    """The Routh table of a polynomial (P2) and what it says.

    Parameters
    ----------
    p : str, sympy expression or Poly, or coefficient sequence
        Coefficient sequences are **highest degree first**.
    var : str or sympy.Symbol, optional
        The variable; inferred when p has exactly one free symbol.
    at : mapping, optional
        Parameter values to substitute first.
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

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
    with reading_floats(floats):
        algebraic = algebraic_coefficients(p, var, at)
        if algebraic is not None:
            return _field_routh_table(p, var, algebraic)
        return routh_table(_continuous_only(p, var, at, "routh"))


def _field_routh_table(p: object, var, coeffs: list[sp.Expr]) -> RouthTable:
    """The Routh table of a polynomial with real algebraic coefficients, exact in their
    number field (a regular table; a zero pivot there is refused with what decides it)."""
    found = field_of(coeffs)
    if found is None:  # pragma: no cover - algebraic_coefficients checked it
        raise InputError("the coefficients are not real algebraic numbers", value=p)
    pt, elements = found
    x = as_symbol(var) if var is not None else sp.Symbol("s")
    poly = Polynomial(tuple(coeffs), x)
    rows, regular = field_routh(pt, elements)
    if not regular:  # the ε-method over ℚ(θ)(ε); the inertia exact in ℚ(θ) itself
        table, eps, events, _ = field_epsilon_table(coeffs, x)
        left, imaginary, right, simple = field_inertia(pt, elements)
        inertia = Inertia(left, imaginary, right)
        return RouthTable(poly, table, eps, events, inertia,
                          verdict_from_inertia(inertia, simple))
    theta = sp.Symbol("theta")
    K = sp.QQ.algebraic_field(*generators(coeffs))
    def to_expr(e: sp.Poly) -> sp.Expr:
        return sp.expand(K.to_sympy(K.convert(e.as_expr().subs(theta, K.ext.as_expr()))))
    table = tuple(tuple(to_expr(e) for e in row) for row in rows)
    signs = [pt.sign(row[0]) for row in rows]
    right = sum(1 for a, b in zip(signs, signs[1:], strict=False) if a != b)
    left, imaginary, right_exact, simple = field_inertia(pt, elements)
    assert (imaginary, right_exact) == (0, right)
    inertia = Inertia(left, 0, right)
    return RouthTable(poly, table, inertia=inertia, verdict=verdict_from_inertia(inertia, True))


@checked
def hurwitz(p: object, var: str | sp.Symbol | None = None, *, at: Values = None,
            floats: str = "binary") -> HurwitzMatrix:
    """The Hurwitz matrix and its leading principal minors Δ1..Δn (P3).

    Parameters
    ----------
    p, var, at
        As for :func:`routh`.
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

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
    with reading_floats(floats):
        algebraic = algebraic_coefficients(p, var, at)
        if algebraic is not None:
            return _field_hurwitz(var, algebraic)
        return hurwitz_table(_continuous_only(p, var, at, "hurwitz"))


def _field_hurwitz(var, coeffs: list[sp.Expr]) -> HurwitzMatrix:
    """The Hurwitz matrix and minors of a polynomial with real algebraic coefficients:
    the minors as radicals, the verdict from the exact inertia in the number field."""
    n = len(coeffs) - 1
    H = sp.ImmutableMatrix(n, n, lambda i, j: coeffs[2 * j - i + 1]
                           if 0 <= 2 * j - i + 1 <= n else 0)
    minors = tuple(sp.expand(H[:k, :k].det(method="berkowitz")) for k in range(1, n + 1))
    inertia, simple = _field_inertia(coeffs)
    x = as_symbol(var) if var is not None else sp.Symbol("s")
    return HurwitzMatrix(Polynomial(tuple(coeffs), x), H, minors,
                         verdict_from_inertia(inertia, simple))


@checked
def jury(p: object, var: str | sp.Symbol | None = None, *, at: Values = None,
         floats: str = "binary") -> JuryTable:
    """The discrete-time stability table of a polynomial in z (Bistritz's tabulation, the
    modern form of Jury's test): roots inside the unit circle, exactly.

    Parameters
    ----------
    p, var, at
        As for :func:`routh`: a polynomial, a matrix (its characteristic polynomial), or
        a system model; a continuous-time model is refused.
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

    Returns
    -------
    JuryTable
        ``rows`` T_n … T_0, ``values_at_one`` (Schur stable iff one sign), exact
        ``inertia`` (inside / on / outside) and ``verdict``; with parameters the rows in
        them and the ``conditions``.

    Examples
    --------
    >>> t = jury("z^3 - 1.2 z^2 + 0.5 z - 0.1")
    >>> t.verdict.name, t.inertia
    ('ASYMPTOTICALLY_STABLE', CircleInertia(inside=3, on=0, outside=0))
    >>> jury("z^2 + z + 2").inertia
    CircleInertia(inside=0, on=0, outside=2)
    """
    with reading_floats(floats):
        poly, sense, _ = _characteristic(p, var, at, "discrete", "jury")
        table = jury_table(poly)
        if poly.params:
            c = conditions(poly, sense="discrete")
            return JuryTable(table.polynomial, table.rows, table.values_at_one, None, None,
                             table.singular_row, table.singular_kind, c)
        return table


@checked
def inertia(p: object, var: str | sp.Symbol | None = None, *, at: Values = None,
            method: Literal["auto", "cauchy"] = "auto", sense: Sense = None,
            floats: str = "binary") -> Inertia | CircleInertia:
    """Exact numbers of roots left of, on, and right of the imaginary axis — or, in
    discrete time, inside, on and outside the unit circle.

    Parameters
    ----------
    p, var, at
        As for :func:`routh`; the coefficients must be numbers.
    method : {"auto", "cauchy"}
        ``"auto"``: a Routh pass in certified ball arithmetic (python-flint ``arb``
        or mpmath intervals), with exact arithmetic where a sign cannot be
        certified; ``"cauchy"``: the exact Cauchy-index method only.
    sense : {"continuous", "discrete"}, optional
        Default: the system's own (a model with a sample time is discrete), else
        continuous.  Discrete counts come from the bilinear map w = (z − 1)/(z + 1)
        and the exact inertia of the transformed polynomial.
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

    Returns
    -------
    Inertia or CircleInertia

    Examples
    --------
    >>> inertia("(s^2 + 1)(s - 2)(s + 3)")
    Inertia(left=1, imaginary=2, right=1)
    >>> inertia("(z - 1/2)(z + 1)(z - 3)", sense="discrete")
    CircleInertia(inside=1, on=1, outside=1)

    Notes
    -----
    Independent of :func:`routh`: axis and symmetric roots from gcd(p(λ), p(−λ)),
    the rest from the Cauchy index of v/u by Sturm sequences.
    """
    with reading_floats(floats):
        if method not in ("auto", "cauchy"):
            raise InputError(f"unknown method {shown(method)}; use 'auto' or 'cauchy'",
                             value=method)
        algebraic = algebraic_coefficients(p, var, at)
        if algebraic is not None and sense in (None, "continuous"):
            return _field_inertia(algebraic)[0]
        poly, sense, _ = _characteristic(p, var, at, sense, "inertia")
        poly = _numeric(poly, "inertia")
        if sense == "discrete":
            return circle_inertia(poly)[0]
        return inertia_of_coefficients(poly.coeffs, method=method)[0]


def _numeric(p: Polynomial, what: str) -> Polynomial:
    if p.params:
        names = ", ".join(s.name for s in p.params)
        raise VariableError(f"{what} needs numeric coefficients; fix {names} with at=",
                            value=p)
    return p


@checked
def stability(system: object, var: str | sp.Symbol | None = None, *, at: Values = None,
              sense: Sense = None, floats: str = "binary") -> Verdict | Conditions:
    """The verdict for a polynomial, a square matrix or a system model; conditions if it
    has parameters.

    Parameters
    ----------
    system : polynomial input (see :func:`routh`), a matrix (nested lists, sympy
        Matrix, numpy array), or a system: :class:`~symstab.StateSpace`, a
        python-control ``ss``/``tf``, a scipy.signal ``lti``/``dlti``, a
        sympy.physics.control ``TransferFunction``/``StateSpace``, an ``(A, B, C, D)``
        tuple (its characteristic polynomial det(λE − A), or the denominator)
    var, at
        As for :func:`routh`.
    sense : {"continuous", "discrete"}, optional
        Default: the system's own (a sample time makes it discrete: Schur stability,
        eigenvalues inside the unit circle), else continuous.
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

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
    >>> stability(StateSpace(sp.Matrix([[0, 1], [-0.5, 1]]), sp.Matrix([0, 1]),
    ...                      sp.Matrix([[1, 0]]), sp.Matrix([[0]]), dt=1)).name
    'ASYMPTOTICALLY_STABLE'
    """
    with reading_floats(floats):
        algebraic = algebraic_coefficients(system, var, at)
        if algebraic is not None and sense in (None, "continuous"):
            inert, simple = _field_inertia(algebraic)
            return verdict_from_inertia(inert, simple)
        if algebraic_in_parameters(system, var) is not None or \
                transcendental_in_parameters(system, var) is not None:  # √2, π and parameters
            return conditions(system, var, at=at, sense=sense)
        p, sense, M = _characteristic(system, var, at, sense, "stability")
        if p.params:
            return conditions(p, sense=sense)
        if sense == "discrete":
            counts, simple = circle_inertia(p)
            if M is not None:
                return matrix_circle_verdict(M, counts, list(p.coeffs))
            return circle_verdict(counts, simple)
        inert, simple = inertia_of_coefficients(p.coeffs)
        if M is not None:
            return matrix_verdict(M, inert, list(p.coeffs))
        return verdict_from_inertia(inert, simple)


def is_matrix(x: object) -> bool:
    if isinstance(x, sp.MatrixBase):
        return True
    if hasattr(x, "ndim"):
        return x.ndim == 2
    if isinstance(x, Sequence) and not isinstance(x, str) and x:
        return all(isinstance(r, Sequence) and not isinstance(r, str) for r in x)
    return False


@checked
def conditions(p: object, var: str | sp.Symbol | None = None,
               params: Sequence[str | sp.Symbol] | None = None, *, at: Values = None,
               sense: Sense = None, floats: str = "binary") -> Conditions:
    """Necessary and sufficient stability conditions (Liénard–Chipart).

    Parameters
    ----------
    p, var, at
        As for :func:`routh`.
    params : sequence of names, optional
        Check that these are the parameters (the others must be fixed with ``at``).
    sense : {"continuous", "discrete"}, optional
        ``"discrete"``: Schur stability (roots inside the unit circle) — the conditions
        of the bilinear transform q(w) = (1 − w)^n p((1 + w)/(1 − w)), which is Hurwitz
        of full degree exactly when p is Schur.
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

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
    >>> conditions("z^2 + a z + b", var="z", sense="discrete").factors  # the triangle
    (a + b + 1, 1 - b, -a + b + 1)
    """
    with reading_floats(floats):
        constants = algebraic_in_parameters(p, var)
        if constants is not None:
            return conditions_over_field(p, var, params, at, sense, constants, conditions)
        constants = transcendental_in_parameters(p, var)
        if constants is not None:  # π, e: the same conditions, signs certified by balls
            return conditions_over_field(p, var, params, at, sense, constants, conditions,
                                         constant_sign)
        poly, sense, _ = _characteristic(p, var, at, sense, "conditions")
        if params is not None:
            if isinstance(params, str | sp.Symbol):
                params = (params,)
            if not isinstance(params, Sequence) or isinstance(params, bytes):
                raise InputError(f"params must be a sequence of names, got {shown(params)}",
                                 value=params)
            wanted = {as_symbol(s).name for s in params}
            extra = {s.name for s in poly.params} - wanted
            if extra:
                raise VariableError(f"parameters {sorted(extra)} are not among {sorted(wanted)}; "
                                    "fix them with at=", value=p)
        if sense == "discrete":
            lead = poly.coeffs[0]
            flip = bool(lead.is_negative)
            source = Polynomial(tuple(-c for c in poly.coeffs), poly.var, poly.params,
                                poly.floats_converted) if flip else poly
            # with a positive leading coefficient a Schur polynomial has p(1) > 0 and
            # (−1)^n p(−1) > 0: the transform's both ends positive
            c = lienard_chipart(cayley(source), lead_positive=bool(source.coeffs[0].is_positive))
            return Conditions(c.polynomial, c.factors, c.kinds, "discrete", poly)
        return lienard_chipart(poly)


@checked
def region(p: object, var: str | sp.Symbol | None = None,
           param: str | sp.Symbol | Sequence[str | sp.Symbol] | None = None, *,
           at: Values = None, bounds: Sequence[Sequence[object]] | None = None,
           sense: Sense = None, floats: str = "binary") -> sp.Set | Region2D:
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
    sense : {"continuous", "discrete"}, optional
        ``"discrete"``: the region of Schur stability (see :func:`conditions`).
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).

    Returns
    -------
    sympy.Set or Region2D

    Examples
    --------
    >>> region("s^3 + 3s^2 + 3s + 1 + K", "s", "K")
    Interval.open(-1, 8)
    >>> region("s^2 + K s + K - 2", "s", "K")
    Interval.open(2, oo)
    >>> region("z^2 - z + K", "z", "K", sense="discrete")
    Interval.open(0, 1)
    """
    with reading_floats(floats):
        algebraic = algebraic_in_parameters(p, var)
        constants = algebraic or transcendental_in_parameters(p, var)
        if constants is not None:  # √2 or π with the parameter: the conditions' region
            sign = field_sign if algebraic else constant_sign
            c = conditions_over_field(p, var, None, at, sense, constants, conditions, sign)
            names = c.polynomial.params
            if param is not None:
                names = tuple(as_symbol(x) for x in ((param,) if isinstance(
                    param, str | sp.Symbol) else param))
            if len(names) != 1 or names[0] not in c.polynomial.params:
                raise InputError(f"the region of a polynomial with "
                                 f"{'algebraic' if algebraic else 'transcendental'} constants "
                                 "is in one parameter (give the others with at=)",
                                 value=param)
            if algebraic:
                return field_region_1d(c.polynomial.coeffs if c.source is None else
                                       cayley(c.source).coeffs, names[0], c.factors)
            return constant_region_1d(c, names[0])
        poly, sense, _ = _characteristic(p, var, at, sense, "region")
        if sense == "discrete":
            poly = cayley(poly)
        if param is None:
            if len(poly.params) not in (1, 2):
                raise VariableError("name the parameter(s) of the region", value=p)
            names = poly.params
        elif isinstance(param, str | sp.Symbol):
            names = (as_symbol(param),)
        elif isinstance(param, Sequence) and not isinstance(param, bytes):
            names = tuple(as_symbol(s) for s in param)
        else:
            raise InputError(f"param must be a name or a pair of names, got {shown(param)}",
                             value=param)
        symbols = {s.name: s for s in poly.params}
        resolved = tuple(symbols.get(s.name, s) for s in names)
        if len(resolved) == 1:
            return region_1d(poly, resolved[0])
        if len(resolved) == 2:
            return region_2d(poly, resolved, bounds)
        raise InputError("region takes one or two parameters", value=param)
