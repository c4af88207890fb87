"""The doors of ``symstab.stability`` and ``symstab.region`` that take delay equations
too: a polynomial, matrix or model goes to the algebraic criteria; a quasi-polynomial to
the certified count (its verdict), the intervals of one gain
(:mod:`symstab.delay.parameters`) or the D-subdivision of the plane of two
(:mod:`symstab.delay.dsubdivision`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import sympy as sp

from ..algebraic.constants import algebraic_in_parameters, transcendental_in_parameters
from ..algebraic.criteria import algebraic_coefficients
from ..algebraic.criteria import region as polynomial_region
from ..algebraic.criteria import stability as polynomial_stability
from ..errors import InputError, VariableError, shown
from ..frequency.axis import has_exp, has_irrational_constant
from ..frequency.hodograph import mikhailov
from ..frequency.neutral import chain_right_of_axis
from ..input.models import QuasiPolynomial
from ..input.numbers import reading_floats
from ..input.parse import as_quasi_polynomial, as_symbol, parse_expr
from ..options import checked
from ..results import Verdict
from .dsubdivision import coefficient_region, gain_delay_region
from .parameters import parameter_intervals

__all__ = ["region", "stability"]

Values = Mapping[object, object] | None

#: the window of a delay equation's parameter when none is given
DEFAULT_WINDOW = (-10, 10)
#: the box of a delay equation's two parameters when none is given
DEFAULT_BOX = ((-10, 10), (-10, 10))
#: the box of a gain and a delay when none is given
DEFAULT_GAIN_DELAY_BOX = ((-10, 10), (0, 10))


def _is_delay_equation(p: object) -> bool:
    return isinstance(p, QuasiPolynomial) or (isinstance(p, str | sp.Expr) and has_exp(p))


def _certified_only(p: object, var, at) -> bool:
    """A delay equation, or a polynomial with a transcendental constant (π, e): decided by
    the certified count (real algebraic constants are exact in their number field)."""
    if _is_delay_equation(p):
        return True
    return isinstance(p, str | sp.Expr) and has_irrational_constant(p) and \
        algebraic_coefficients(p, var, at) is None and \
        algebraic_in_parameters(p, var) is None and \
        transcendental_in_parameters(p, var) is None  # with parameters: exact conditions


@checked
def stability(system: object, var: str | sp.Symbol | None = None, *, at: Values = None,
              sense: str | None = None, floats: str = "binary") -> Any:
    """The verdict for a polynomial, a square matrix, a system model or a delay equation;
    conditions if a polynomial has parameters.

    Parameters
    ----------
    system : polynomial input (see :func:`routh`), a matrix (nested lists, sympy
        Matrix, numpy array), a system (:class:`~symstab.StateSpace`, python-control,
        scipy.signal, sympy.physics.control models, an ``(A, B, C, D)`` tuple), or a
        retarded or neutral delay equation with numeric delays (``"s + exp(-pi s)"``),
        or an equation with irrational constants (``"s^2 + sqrt(2) s + 1"``): the
        verdict of the certified count (:func:`mikhailov`), the constants enclosed in
        balls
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
    >>> stability("s + exp(-sqrt(2) s)").name, stability("s + exp(-pi s)").name
    ('ASYMPTOTICALLY_STABLE', 'UNSTABLE')
    >>> stability("s^3 + s^2 + pi s + 1").name             # a1·a2 = π > a0·a3 = 1
    'ASYMPTOTICALLY_STABLE'
    """
    with reading_floats(floats):
        if not _certified_only(system, var, at):
            return polynomial_stability(system, var, at=at, sense=sense, floats=floats)
        q = as_quasi_polynomial(system, var, at=at, neutral=True, constants=True)
        irrational = any(c.is_number and not c.is_Rational for _, cs in q.terms for c in cs)
        delays = not all(c == 0 for _, cs in q.terms[1:] for c in cs)
        if not delays and not irrational:
            return polynomial_stability(q.delay_free(), q.var, sense=sense)
        if sense not in (None, "continuous"):
            raise InputError("a delay equation is continuous-time: sense='discrete' does "
                             "not apply", value=sense)
        if not q.is_numeric:
            raise InputError(f"{q} has symbols: a delay equation's stability in its "
                             "parameters is region(f, var, param) (one gain or two), "
                             "delay_intervals(f, tau) (the delay), delay_independent(f) (every "
                             "delay); or give values with at=", value=q)
        if chain_right_of_axis(q):
            return Verdict.UNSTABLE  # an unstable difference operator: a root chain
        return mikhailov(q).verdict


@checked
def region(p: object, var: str | sp.Symbol | None = None,
           param: str | sp.Symbol | Sequence[str | sp.Symbol] | None = None, *,
           at: Values = None, bounds: Sequence[object] | None = None,
           sense: str | None = None, floats: str = "binary",
           resolution: int | None = None, executor: Any = None) -> sp.Set | Any:
    """The exact set of parameter values giving asymptotic stability — of a polynomial
    (a ``sympy.Set``, or a :class:`Region2D` in two parameters), or of a delay equation
    (a :class:`ParameterIntervals` in one gain, a :class:`DSubdivision` — the
    D-subdivision — in two).

    Parameters
    ----------
    p, var, at
        As for :func:`routh`; or a retarded quasi-polynomial with fixed delays,
        ``"s + a + b exp(-s)"`` (the parameter a gain: it enters affinely, and never the
        highest power).
    param : name, or a pair of names
        One parameter: a ``sympy.Set`` (unions of open intervals with exact algebraic
        endpoints) for a polynomial, a :class:`ParameterIntervals` for a delay equation.
        Two parameters: a :class:`Region2D` (polynomials) or a
        :class:`DSubdivision` (delay equations).
    bounds
        Two parameters: the box ((lo, hi), (lo, hi)) (default ((-10, 10), (-10, 10))).
        One parameter of a delay equation: the window (lo, hi) searched (default
        (-10, 10)); every crossing value inside it is found.
    sense : {"continuous", "discrete"}, optional
        ``"discrete"``: the region of Schur stability (see :func:`conditions`).
    floats : {"binary", "decimal"}
        How float input is read: ``"binary"`` (default) the exact value the float holds,
        ``"decimal"`` the decimal it prints as (0.1 → 1/10, as the string "0.1" is).
    resolution : int, optional
        Two parameters of a delay equation: pixels per side of the grid the cells are
        found on (default 300).
    executor : concurrent.futures.Executor, optional
        Two parameters of a delay equation: run the cells' certified counts on it (a
        ``ProcessPoolExecutor``, or a dask client's ``get_executor()``).

    Returns
    -------
    sympy.Set, Region2D, ParameterIntervals or DSubdivision

    Examples
    --------
    >>> region("s^3 + 3s^2 + 3s + 1 + K", "s", "K")
    Interval.open(-1, 8)
    >>> region("s^2 + K s + K - 2", "s", "K")
    Interval.open(2, oo)
    >>> region("z^2 - z + K", "z", "K", sense="discrete")
    Interval.open(0, 1)

    Hayes' equation λ + a + b e^{−λ} at a = 1: stable for −1 < b < 2.2618…, the end a
    root of b = √(a² + ω²) with ω = −a tan ω, certified (the end at ω = 0 is exact):

    >>> r = region("s + 1 + b exp(-s)", "s", "b")
    >>> r.stable
    ((-1.0, 2.2618263341146516),)
    >>> [(c.exact, c.evalf(25)) for c in r.ends if -1 <= c.value <= 3]
    [(-1, -1.000000000000000000000000), (None, 2.261826334114651437542574)]

    The whole (a, b) plane of Hayes' equation, its cells certified:

    >>> r = region("s + a + b exp(-s)", "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
    ...            resolution=120)
    >>> sorted(c.right for c in r.cells), r.right_at(1, 2)
    ([0, 1, 2], 0)
    """
    with reading_floats(floats):
        if var is None and isinstance(param, str | sp.Symbol) and isinstance(p, str):
            names = {x.name for x in parse_expr(p).expr.free_symbols} - \
                {as_symbol(param).name} - {str(k) for k in (at or {})}
            var = names.pop() if len(names) == 1 else None  # the other symbol is λ
        if not _is_delay_equation(p):
            _polynomial_options(resolution, executor)
            return polynomial_region(p, var, param, at=at, bounds=bounds, sense=sense,
                                     floats=floats)
        q = as_quasi_polynomial(p, var, at=at, neutral=True, constants=True)
        if all(c == 0 for _, cs in q.terms[1:] for c in cs):  # no delay after all
            _polynomial_options(resolution, executor)
            return polynomial_region(q.delay_free(), q.var, param, bounds=bounds, sense=sense)
        if sense not in (None, "continuous"):
            raise InputError("a delay equation is continuous-time: sense='discrete' does "
                             "not apply", value=sense)
        symbols = {s.name: s for _, cs in q.terms for c in cs for s in c.free_symbols}
        if param is None:
            if len(symbols) != 1:
                raise VariableError("name the parameter of the region", value=p)
            a = next(iter(symbols.values()))
        elif isinstance(param, str | sp.Symbol):
            a = as_symbol(param)
            a = symbols.get(a.name, a)
        elif isinstance(param, Sequence) and not isinstance(param, bytes) and \
                len(param) == 2:
            delays = {x.name: x for d in q.delays for x in sp.sympify(d).free_symbols}
            pair = tuple(symbols.get(as_symbol(x).name, delays.get(as_symbol(x).name,
                                                                    as_symbol(x)))
                         for x in param)
            if pair[0] == pair[1]:
                raise InputError("the two parameters must be different", value=param)
            box = DEFAULT_BOX if bounds is None else bounds
            res = 300 if resolution is None else resolution
            if pair[1] in delays.values() and pair[0] not in delays.values():
                box = DEFAULT_GAIN_DELAY_BOX if bounds is None else bounds
                return gain_delay_region(q, pair[0], pair[1], box, executor=executor,
                                         resolution=res)
            if pair[0] in delays.values():
                raise InputError("the (gain, delay) plane takes the gain first and the delay "
                                 "second: param=('K', 'tau'); for two delays use "
                                 "delay_region", value=param)
            return coefficient_region(q, pair, box, executor=executor, resolution=res)
        else:
            raise InputError(f"param must be a name or a pair of names, got {shown(param)}",
                             value=param)
        if resolution is not None or executor is not None:
            raise InputError("resolution= and executor= are for two parameters (the plane's "
                             "cells)", value=resolution if executor is None else executor)
        window = DEFAULT_WINDOW if bounds is None else bounds
        if not isinstance(window, Sequence) or isinstance(window, str) or len(window) != 2:
            raise InputError(f"bounds must be a pair (lo, hi), got {shown(bounds)}",
                             value=bounds)
        return parameter_intervals(q, a, tuple(window), chosen=bounds is None)


def _polynomial_options(resolution, executor) -> None:
    if resolution is not None or executor is not None:
        raise InputError("resolution= and executor= are for a delay equation's plane; a "
                         "polynomial's region is exact (cylindrical cells)",
                         value=resolution if executor is None else executor)
