"""Input layer: coercion of every accepted input to the models.

Strings go through the strict grammar of :mod:`symstab.input.grammar` (no ``eval``,
``sympify`` or ``parse_expr`` of sympy); numbers of every numeric type are converted
exactly or refused; sympy expressions are vetted.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import numpy as np
import sympy as sp

from ..errors import (
    DegenerateError,
    InputError,
    NotPolynomialError,
    VariableError,
    shown,
)
from ..options import checked
from .grammar import (
    Parsed,
    fraction_as_typed,
    is_name,
    is_typed_zero,
    parse_expr,
    split_delay_factor,
    symbol,
    typed_value,
)
from .limits import MAX_DEGREE
from .models import Polynomial, QuasiPolynomial, StateSpace, TransferFunction
from .numbers import (
    coerce_number,
    exact_coefficients,
    exact_matrix,
    from_sympy,
    irrational_constant,
    rational_rows,
    refuse_irrational,
    refuse_system_model,
)
from .readers import is_model, read_model

__all__ = ["parse_expr", "as_polynomial", "as_expr", "as_symbol", "as_matrix", "rational_rows",
           "coerce_number",
           "Parsed", "as_transfer_function", "as_quasi_polynomial", "irrational_constant",
           "refuse_irrational", "refuse_system_model"]

def as_expr(obj: object) -> tuple[sp.Expr, bool]:
    """Any accepted scalar input (string, sympy object, number) as an exact expression."""
    if isinstance(obj, sp.Poly):
        return from_sympy(obj.as_expr())
    return coerce_number(obj)


def as_symbol(var: str | sp.Symbol) -> sp.Symbol:
    """A user's variable name as a symbol (``"λ"`` → ``lambda``)."""
    if isinstance(var, sp.Symbol):
        return var
    if isinstance(var, str) and is_name(var):
        return symbol(var)
    raise VariableError(f"not a variable name: {shown(var)}", value=var)


def as_matrix(A: object) -> tuple[sp.Matrix, bool]:
    """A square matrix from a sympy Matrix, nested sequences or a numpy array."""
    if isinstance(A, str):
        raise InputError("a matrix is given as a sympy Matrix, nested lists or an array, "
                         "or on the command line as rows separated by ';'", value=A)
    refuse_system_model(A)
    return exact_matrix(A, square=True)


def substitute(expr: sp.Expr, at: Mapping[object, object] | None) -> tuple[sp.Expr, bool]:
    """Replace parameters by values (names or symbols as keys)."""
    if at is None or isinstance(at, Mapping) and not at:
        return expr, False
    if not isinstance(at, Mapping):
        raise InputError(f"at= must be a mapping of names to values ({{'K': 2}}), got "
                         f"{shown(at)}", value=at)
    floats = False
    mapping = {}
    for key, value in at.items():
        number, was_float = coerce_number(value)
        floats |= was_float
        if isinstance(key, str):
            key = as_symbol(key)
        elif not isinstance(key, sp.Symbol):
            raise InputError(f"at=: a key is a name or a sympy Symbol, got {shown(key)}",
                             value=key)
        mapping[key] = number
    return expr.xreplace(mapping), floats


def _free_symbols(expr: sp.Expr) -> set[sp.Symbol]:
    return {s for s in expr.free_symbols if isinstance(s, sp.Symbol)}


def _choose_var(expr: sp.Expr, var: str | sp.Symbol | None) -> sp.Symbol:
    symbols = _free_symbols(expr)
    if var is not None:
        v = as_symbol(var)
        if v not in symbols and v.name not in {s.name for s in symbols}:
            raise VariableError(f"variable {v} does not occur in {expr}", value=expr)
        return next(s for s in symbols if s.name == v.name)
    if not symbols:
        raise DegenerateError(f"{expr} is a constant, not a characteristic polynomial",
                              value=expr)
    if len(symbols) > 1:
        names = ", ".join(sorted(s.name for s in symbols))
        raise VariableError(f"several candidate variables ({names}); name one with var=",
                            value=expr)
    return symbols.pop()


def _check_coefficients(coeffs: Sequence[sp.Expr], var: sp.Symbol) -> tuple[sp.Symbol, ...]:
    params: set[sp.Symbol] = set()
    for c in coeffs:
        if c.has(sp.nan, sp.oo, -sp.oo, sp.zoo):
            raise InputError(f"coefficient is not finite: {c}", value=c)
        if var in c.free_symbols:
            raise NotPolynomialError(f"coefficient {c} depends on {var}", value=c)
        refuse_irrational(c, c)
        require_rational_function(c)
        params |= _free_symbols(c)
    return tuple(sorted(params, key=lambda s: s.name))


def require_rational_function(c: sp.Expr) -> None:
    """NotPolynomialError, with the substitution to make, unless the coefficient c is a
    rational function of its parameters (√k, e^k are not)."""
    if c.is_rational_function():
        return
    inner = next((e for e in sp.preorder_traversal(c)
                  if e.free_symbols and not e.is_Symbol and not e.is_Add and
                  not e.is_Mul and not (e.is_Pow and e.exp.is_Integer)), None)
    hint = ""
    if inner is not None:
        sign = " (m >= 0)" if inner.is_Pow and inner.exp == sp.S.Half else \
            " (m > 0)" if isinstance(inner, sp.exp) else ""
        hint = f"; substitute a new parameter m = {inner}{sign} and ask in m"
    raise NotPolynomialError(
        f"coefficient {c} is not a rational function of parameters "
        f"(numbers must be rational; floats are read exactly){hint}", value=c)


def _lead_trim(coeffs: list[sp.Expr], from_list: bool) -> list[sp.Expr]:
    coeffs = [typed_value(c) for c in coeffs]
    if all(c == 0 for c in coeffs):
        raise DegenerateError("the zero polynomial has no stability", value=coeffs)
    if coeffs[0] == 0:
        if from_list:
            raise DegenerateError("leading coefficient is zero (coefficients are highest "
                                  "degree first)", value=coeffs)
        while coeffs[0] == 0:
            coeffs.pop(0)
    if len(coeffs) < 2:
        raise DegenerateError(f"{coeffs[0]} is a constant, not a characteristic polynomial",
                              value=coeffs)
    return coeffs


@checked
def as_polynomial(p: object, var: str | sp.Symbol | None = None, *,
                  at: Mapping[object, object] | None = None) -> Polynomial:
    """Coerce any accepted input to a :class:`~symstab.input.models.Polynomial`.

    Parameters
    ----------
    p : str, sympy.Expr, sympy.Poly, Polynomial or sequence
        A string in the grammar of :func:`parse_expr`, a sympy object, or coefficients
        **highest degree first** (ints, Fractions, floats, decimal strings, sympy
        numbers or expressions in parameters).
    var : str or sympy.Symbol, optional
        The characteristic variable; inferred when the input has exactly one free
        symbol; ``"lambda"`` for coefficient sequences.
    at : mapping, optional
        Values for parameters, substituted before anything else.

    Returns
    -------
    Polynomial
        Exact coefficients, highest degree first, the variable and the parameters.

    Raises
    ------
    ParseError, NotPolynomialError, VariableError, DegenerateError, InputError

    Examples
    --------
    >>> as_polynomial("s^2 + 2s + 1").coeffs
    (1, 2, 1)
    >>> as_polynomial([1, 0.5, 3]).floats_converted
    True
    """
    if isinstance(p, Polynomial):
        if var is None and not at:
            return p
        p = p.as_expr() if var is not None else p
        if isinstance(p, Polynomial):
            return _from_coefficients(list(p.coeffs), p.var, at, p.floats_converted)
    if isinstance(p, str | sp.Basic):
        expr, floats = as_expr(p)
        return _from_expression(expr, var, at, floats)
    if isinstance(p, np.ndarray) and p.ndim != 1:
        what = ("a 0-d array is a number, not a polynomial" if p.ndim == 0 else
                f"a coefficient array must be one-dimensional, got shape {p.shape}")
        raise InputError(what, value=p)
    if isinstance(p, bytes | bytearray | memoryview):
        raise InputError(f"cannot read a polynomial from {type(p).__name__} (give a string "
                         "or a list of coefficients)", value=p)
    if isinstance(p, set | frozenset | Mapping):
        raise InputError(f"a {type(p).__name__} has no order: coefficients are a list, "
                         "highest degree first", value=p)
    if isinstance(p, Iterable):
        if hasattr(p, "__len__") and len(p) > MAX_DEGREE + 1:  # before reading each one
            raise InputError(f"degree {len(p) - 1} is beyond the documented limit "
                             f"{MAX_DEGREE}", value=len(p))
        items = list(p)
        if not items:
            raise InputError("empty coefficient list", value=p)
        if len(items) > MAX_DEGREE + 1:
            raise InputError(f"degree {len(items) - 1} is beyond the documented limit "
                             f"{MAX_DEGREE}", value=len(items))
        values = [coerce_number(c) for c in items]
        floats = any(f for _, f in values)
        v = as_symbol(var) if var is not None else sp.Symbol("lambda")
        return _from_coefficients([c for c, _ in values], v, at, floats)
    refuse_system_model(p)
    raise InputError(f"cannot read a polynomial from {type(p).__name__}: {shown(p)}", value=p)


def structural_poly(expr: sp.Expr, v: sp.Symbol) -> sp.Poly:
    """``sp.Poly(expr, v)`` built along the expression's sums, products and integer
    powers (polynomial arithmetic, repeated squaring) instead of expanding it first:
    "(s^2 + s + 1)^250 (s + 3)^500" takes milliseconds, not the 50 s of ``expand``.
    Expressions with floats go through ``sp.Poly`` itself (the same rounding as before).

    >>> s = sp.Symbol("s")
    >>> e = (s + 1)**3 * (s - 2) + 4
    >>> structural_poly(e, s) == sp.Poly(sp.expand(e), s)
    True
    """
    if expr.has(sp.Float):
        return sp.Poly(expr, v)

    def build(e: sp.Expr) -> sp.Poly:
        if e.is_Add:
            acc = build(e.args[0])
            for a in e.args[1:]:
                acc = acc + build(a)
            return acc
        if e.is_Mul:
            acc = build(e.args[0])
            for a in e.args[1:]:
                acc = acc * build(a)
            return acc
        if e.is_Pow and e.exp.is_Integer and e.exp > 1 and e.base.has(v):
            return build(e.base) ** int(e.exp)
        return sp.Poly(e, v)
    return build(expr)


def _from_expression(expr: sp.Expr, var, at, floats: bool) -> Polynomial:
    if expr == 0:
        raise DegenerateError("the zero polynomial has no stability", value=expr)
    probe = substitute(expr, at)[0] if at else expr
    v = _choose_var(probe, var)
    if not expr.is_polynomial(v):
        hint = ""
        if expr.has(sp.exp):
            hint = (" (a delay equation: mikhailov, delay_intervals or roots decide it; "
                    "region(f, var, param) gives its stable set in one gain, two gains, or "
                    "a gain and the delay, and delay_independent(f) the conditions for "
                    "every delay)")
        raise NotPolynomialError(f"{expr} is not a polynomial in {v}{hint}", value=expr)
    try:
        coeffs = structural_poly(expr, v).all_coeffs()
    except sp.PolynomialError as exc:  # pragma: no cover - guarded by is_polynomial
        raise NotPolynomialError(f"{expr} is not a polynomial in {v}", value=expr) from exc
    return _from_coefficients(coeffs, v, at, floats, from_list=False)


def _from_coefficients(coeffs: list, var: sp.Symbol, at, floats: bool,
                       from_list: bool = True) -> Polynomial:
    lead_before = coeffs[0] if coeffs else None
    if at:
        pairs = [substitute(c, at) for c in coeffs]
        coeffs = [c for c, _ in pairs]
        floats |= any(f for _, f in pairs)
        if lead_before is not None and lead_before != 0 and is_typed_zero(coeffs[0]):
            raise DegenerateError(f"leading coefficient {lead_before} vanishes at {dict(at)}",
                                  value=lead_before)
    if len(coeffs) - 1 > MAX_DEGREE:
        raise InputError(f"degree {len(coeffs) - 1} is beyond the documented limit "
                         f"{MAX_DEGREE}", value=coeffs[0])
    params = _check_coefficients(coeffs, var)
    coeffs = _lead_trim(list(coeffs), from_list)
    return Polynomial(tuple(coeffs), var, params, floats)


def _split_delay(expr: sp.Expr, x: sp.Symbol, value) -> tuple[sp.Expr, sp.Rational]:
    """expr = rest · e^{−τx} with a numeric τ (see :func:`_exp_split`)."""
    rest, tau = split_delay_factor(expr, x, value)
    if not tau.is_Rational:
        what = "a rational number" if tau.is_number else "a number"
        raise InputError(f"the delay {tau} of {value} is not {what}: loops take rational "
                         "delays (a float is read exactly); an irrational delay is for the "
                         "characteristic equation (mikhailov, roots)", value=value)
    return rest, tau


def siso_transfer_function(S: StateSpace, var: sp.Symbol) -> TransferFunction:
    """C (sE − A)^{−1} B + D of a single-input single-output state-space model with
    numeric entries, exactly (numerator and denominator as computed, not cancelled:
    a hidden mode stays a pole)."""
    if S.shape[1:] != (1, 1):
        raise InputError(f"a loop with {S.shape[1]} inputs and {S.shape[2]} outputs: "
                         "nyquist and margins take single-input single-output loops", value=S)
    if S.params:
        raise InputError("the state-space loop has parameters; give values first", value=S)
    n = S.A.rows
    M = var * sp.eye(n) - sp.Matrix(S.A)
    den = M.det(method="berkowitz")
    num = sp.expand((sp.Matrix(S.C) * M.adjugate(method="berkowitz") * sp.Matrix(S.B))[0]
                    + S.D[0] * den)
    return TransferFunction(tuple(sp.Poly(num, var).all_coeffs()),
                            tuple(sp.Poly(den, var).all_coeffs()), var, sp.Integer(0),
                            S.floats_converted)


@checked
def as_transfer_function(W: object, var: str | sp.Symbol | None = None, *,
                         delay: object = 0) -> TransferFunction:
    """Coerce an open loop to a :class:`~symstab.input.models.TransferFunction`.

    Parameters
    ----------
    W : str, sympy expression, (num, den) pair, python-control or sympy TransferFunction
        Coefficient pairs are **highest degree first**.  An expression may carry an
        exact delay factor ``exp(-tau s)`` (``e^(-10 s)``) with a numeric tau.
    var : str or Symbol, optional
        The Laplace variable when an expression has several symbols.
    delay : number
        An extra delay τ ≥ 0 (multiplies W by e^{−λτ}).

    Returns
    -------
    TransferFunction

    Examples
    --------
    >>> as_transfer_function("2 exp(-10 s)/(s + 1)").delay
    10
    >>> as_transfer_function(([1], [1, 3, 2])).den
    (1, 3, 2)
    """
    extra, floats = coerce_number(delay)
    if not extra.is_Rational or extra < 0:
        raise InputError(f"delay must be a rational number >= 0 (a float is read exactly), "
                         f"got {shown(delay)}", value=delay)
    if isinstance(W, TransferFunction) and W.dt is None:
        if extra == 0:
            return W
        return TransferFunction(W.num, W.den, W.var, W.delay + extra,
                                W.floats_converted or floats)
    x = as_symbol(var) if var is not None else sp.Symbol("lambda")
    if is_model(W):
        model = read_model(W, x if var is not None else None)
        if model.dt is not None:
            if extra:
                raise InputError("a delay on a discrete loop: multiply the loop by z^-d "
                                 "(d samples) instead", value=delay)
            if isinstance(model, StateSpace):
                model = siso_transfer_function(model, sp.Symbol("z"))
                return TransferFunction(model.num, model.den, model.var, sp.Integer(0),
                                        model.floats_converted, W.dt if hasattr(W, "dt")
                                        else read_model(W).dt)
            return model
        if isinstance(model, StateSpace):
            model = siso_transfer_function(model, x)
        num, den = list(model.num), list(model.den)
        x = model.var
        floats |= model.floats_converted
        tau = model.delay
    elif isinstance(W, str | sp.Basic):
        # the loop as typed: a factor shared by N and M is kept (a hidden mode)
        if isinstance(W, str):
            parsed = parse_expr(W)
            floats |= parsed.had_decimals
            n_expr, d_expr = parsed.num, parsed.den
        else:
            expr, f = as_expr(W)
            floats |= f
            n_expr, d_expr = fraction_as_typed(expr)
        probe = sp.Mul(n_expr, d_expr).replace(lambda e: isinstance(e, sp.exp),
                                               lambda e: sp.Integer(1))
        x = _choose_var(probe, var)
        n_expr, tau_n = _split_delay(n_expr, x, W)
        d_expr, tau_d = _split_delay(d_expr, x, W)
        tau = tau_n - tau_d
        for part in (n_expr, d_expr):
            if not part.is_polynomial(x):
                raise NotPolynomialError(f"{part} is not a polynomial in {x}", value=W)
        num = sp.Poly(n_expr, x).all_coeffs()
        den = sp.Poly(d_expr, x).all_coeffs()
    elif isinstance(W, Sequence) and len(W) == 2 and all(
            isinstance(c, Iterable) and not isinstance(c, str) for c in W):
        num, den = list(W[0]), list(W[1])
        tau = sp.Integer(0)
    else:
        refuse_system_model(W)
        raise InputError("an open loop is an expression, a (num, den) pair of coefficient "
                         "lists, or a python-control / sympy TransferFunction", value=W)
    num, f1 = exact_coefficients(num, "numerator", W)
    den, f2 = exact_coefficients(den, "denominator", W)
    if all(c == 0 for c in den):
        raise DegenerateError("the denominator is zero", value=W)
    if all(c == 0 for c in num):
        raise DegenerateError("the open loop is zero", value=W)
    tau = tau + extra
    if tau < 0:
        raise InputError("a negative delay (an advance) is not causal", value=W)
    if len(num) > len(den) or (tau > 0 and len(num) == len(den)):
        what = "improper" if len(num) > len(den) else "biproper with a delay (neutral)"
        raise InputError(f"open loop is {what}: need deg N < deg M (or <= without delay)",
                         value=W)
    if len(den) < 2:
        raise DegenerateError("the denominator has no roots: nothing to analyse", value=W)
    return TransferFunction(tuple(num), tuple(den), x, tau, floats or f1 or f2)


#: the functions an irrational delay may be built from (enclosed in balls by the engines)
CONSTANT_FUNCTIONS = (sp.exp, sp.log, sp.sin, sp.cos)


def real_constant(t: sp.Expr, f: object, what: str = "delay") -> sp.Expr:
    """An irrational delay (or coefficient), vetted: a real constant of rationals, π, e,
    +, ×, powers, exp, log, sin and cos (τ = π, √2, log 2, …) — the engines enclose it in
    balls at rising precision; anything else is refused with the reason."""
    def ok(e) -> bool:
        if e.is_Rational or e in (sp.pi, sp.E):
            return True
        if e.is_Add or e.is_Mul or (e.is_Pow and e.args[1].is_Rational) or \
                isinstance(e, CONSTANT_FUNCTIONS):
            return all(ok(a) for a in e.args)
        return False
    if not (t.is_number and ok(t)):
        raise InputError(f"the {what} {t} is not a real constant symstab can enclose "
                         "(rationals, pi, E, sqrt, exp, log, sin, cos)", value=f)
    value = sp.N(t, 30)
    if not (value.is_real and value.is_finite) or (value.is_zero and what == "delay"):
        raise InputError(f"the {what} {t} is not a finite real number", value=f)
    if len(str(t)) > 200:
        raise InputError(f"a {what} expression that long is beyond the documented limit",
                         value=f)
    return t


def _constant_times_parameters(c: sp.Expr) -> bool:
    """Whether c is a polynomial in its parameters with number coefficients (√2·a + π:
    the constants are then taken where ``constants`` allows them; √k is not)."""
    try:
        poly = sp.Poly(c, *sorted(c.free_symbols, key=str))
    except sp.PolynomialError:
        return False
    return all(k.is_number for k in poly.coeffs())


@checked
def as_quasi_polynomial(f: object, var: str | sp.Symbol | None = None, *,
                        at: Mapping[object, object] | None = None,
                        neutral: bool = False, constants: bool = False,
                        time_varying: bool = False) -> QuasiPolynomial:
    """Coerce an expression or string to a :class:`~symstab.input.models.QuasiPolynomial`.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
        Σ_j P_j(λ) e^{−λτ_j}: ``"s^2 + 0.5 s + 1 + 0.6 exp(-s*tau)"``, ``e^(-λτ)``,
        several delays, delays multiplying any lower power.
    var : str or Symbol, optional
        The variable; inferred when one symbol occurs outside the exponentials.
    at : mapping, optional
        Values for parameters (delays included).
    neutral : bool
        Accept a neutral equation (a delayed term of the top degree, as
        λ(1 + 0.5e^{−λ}) + 1) — for the criteria that decide them (the certified count);
        refused by default.
    constants : bool
        Accept irrational real constants as coefficients (√2, π: enclosed in balls by
        the certified count); refused by default, since the exact engines count in ℚ.
    time_varying : bool
        Accept coefficients that are functions of other symbols (cos t: the periodic
        delay equations); by default a coefficient is a rational function of its
        parameters, and √k or e^k is refused with the substitution to make.

    Returns
    -------
    QuasiPolynomial

    Raises
    ------
    InputError
        For an advanced equation, a neutral one unless ``neutral=True``, or a non-delay
        exponential.

    Examples
    --------
    >>> q = as_quasi_polynomial("s^2 + 0.5 s + 1 + 0.6 exp(-s*tau)", "s", at={"tau": 2})
    >>> q.terms, q.is_retarded
    (((0, (1, 1/2, 1)), (2, (3/5,))), True)
    >>> as_quasi_polynomial("λ + exp(-λ)").delay_free().coeffs
    (1, 1)
    """
    if isinstance(f, QuasiPolynomial):
        if not at and (var is None or as_symbol(var) == f.var):
            return f
        f = f.as_expr()
        floats = False
    else:
        f, floats = as_expr(f)
    if at:
        f, fl = substitute(f, at)
        floats |= fl
    probe = f.replace(lambda e: isinstance(e, sp.exp), lambda e: sp.Integer(1))
    x = _choose_var(probe if probe.free_symbols else f, var)
    groups: dict = {}
    for term in sp.Add.make_args(sp.expand(f)):
        poly, tau = split_delay_factor(term, x, f)
        if not poly.is_polynomial(x):
            raise NotPolynomialError(f"{poly} is not a polynomial in {x}", value=f)
        groups[tau] = groups.get(tau, sp.Integer(0)) + poly
    groups = {t: sp.expand(p) for t, p in groups.items() if sp.expand(p) != 0}
    if not groups:
        raise DegenerateError("the zero function has no stability", value=f)
    numeric = all(t.is_number for t in groups)
    if numeric:
        for t in groups:
            if not t.is_Rational:
                real_constant(t, f)
        low = min(groups, key=lambda t: (sp.N(t, 30), sp.default_sort_key(t)))
        groups = {t - low: p for t, p in groups.items()}
        if any(t != 0 and abs(sp.N(t, 30)) < 1e-20 for t in groups):
            raise InputError("two delays are equal but written differently: write them "
                             "alike", value=f)
        if any(t < 0 for t in groups):  # pragma: no cover - shifted above
            raise InputError("negative delay", value=f)
    if 0 not in groups:
        raise InputError("no delay-free term: give the equation with its undelayed part",
                         value=f)
    order = sorted(groups, key=lambda t: (t != 0, float(t) if t.is_number else 0,
                                          sp.default_sort_key(t)))
    terms = []
    for t in order:
        coeffs = sp.Poly(groups[t], x).all_coeffs()
        for c in coeffs:
            if constants and c.is_number and not c.is_Rational:
                real_constant(c, f, "coefficient")
            elif constants and c.free_symbols and _constant_times_parameters(c):
                for k in sp.Poly(c, *sorted(c.free_symbols, key=str)).coeffs():
                    if not k.is_Rational:
                        real_constant(k, f, "coefficient")
            else:
                refuse_irrational(c, f)
            if c.free_symbols and not time_varying:
                require_rational_function(c)
            if x in c.free_symbols:  # pragma: no cover - Poly guarantees it
                raise NotPolynomialError(f"{c} depends on {x}", value=f)
        terms.append((t, tuple(coeffs)))
    n = len(terms[0][1]) - 1
    if n < 1:
        raise DegenerateError("the delay-free part is a constant: no characteristic "
                              "equation of a differential equation", value=f)
    top = max(len(c) - 1 for _, c in terms[1:]) if len(terms) > 1 else -1
    if top > n or (top == n and not neutral):
        kind = "advanced" if top > n else "neutral"
        raise InputError(
            f"{kind} equation: a delayed term has degree {top} >= {n}, the degree of the "
            "undelayed part; "
            + ("this criterion takes retarded ones; mikhailov, stability, roots, "
               "stability_margin, delay_intervals, delay_margin, delay_region, region and "
               "pid_region take neutral ones (whose difference operator keeps the root "
               "chains left of the axis)"
               if kind == "neutral" else "no frequency criterion applies"), value=f)
    return QuasiPolynomial(tuple(terms), x, floats)
