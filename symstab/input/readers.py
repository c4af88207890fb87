"""Readers for the system models users already have: python-control, scipy.signal,
sympy.physics.control and (A, B, C, D) tuples, as exact symstab models.

Floats become the exact binary rationals they hold (as everywhere); a sample time of 0
(or None) is continuous time, a positive one discrete.  Nothing is evaluated: the
objects' arrays and sympy expressions are read, never strings.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..errors import InputError
from .grammar import fraction_as_typed, parse_expr, split_delay_factor
from .models import StateSpace, TransferFunction, TransferMatrix
from .numbers import coerce_number, exact_matrix, from_sympy

__all__ = ["read_model", "is_model", "is_mimo", "as_transfer_matrix",
           "parametric_denominator"]

_SYSTEM_MODULES = ("control", "scipy.signal", "sympy.physics.control", "harold")


def is_model(obj: object) -> bool:
    """Whether obj is a system model this module reads (or a symstab model)."""
    if isinstance(obj, StateSpace | TransferFunction | TransferMatrix):
        return True
    if _is_abcd(obj):
        return True
    module = type(obj).__module__ or ""
    return any(module == m or module.startswith(m + ".") for m in _SYSTEM_MODULES)


def _is_abcd(obj: object) -> bool:
    if not isinstance(obj, tuple) or len(obj) not in (4, 5):
        return False
    return all(isinstance(m, sp.MatrixBase) or (isinstance(m, np.ndarray) and m.ndim == 2)
               or (isinstance(m, list | tuple) and m and isinstance(m[0], list | tuple))
               for m in obj[:3])


def _dt(value: object) -> object:
    """A foreign sample time: 0/None/False continuous; True ('discrete, unspecified')
    refused; a number exact."""
    if value is None or value is False or (not isinstance(value, bool) and value == 0):
        return None
    if value is True:
        raise InputError("a discrete system with an unspecified sample time (dt=True): give "
                         "the sample time", value=value)
    x, _ = coerce_number(value)
    return x


def _coeffs(values) -> tuple[tuple[sp.Expr, ...], bool]:
    arr = np.atleast_1d(np.asarray(values))
    if arr.ndim != 1:
        raise InputError("a single-input single-output transfer function has 1-D "
                         f"numerator and denominator, got shape {arr.shape}", value=values)
    if np.iscomplexobj(arr):
        if np.any(arr.imag != 0):
            raise InputError("complex transfer-function coefficients", value=values)
        arr = arr.real
    out, floats = [], False
    for c in arr.tolist():
        x, f = coerce_number(c)
        out.append(x)
        floats |= f
    while len(out) > 1 and out[0] == 0:
        out.pop(0)
    return tuple(out), floats


def _tf(num, den, var: sp.Symbol, dt, floats: bool = False) -> TransferFunction:
    (n, f1), (d, f2) = _coeffs(num), _coeffs(den)
    return TransferFunction(n, d, var, sp.Integer(0), floats or f1 or f2, _dt(dt))


def _ss(A, B, C, D, dt) -> StateSpace:
    mats, floats = [], False
    for name, M in zip("ABCD", (A, B, C, D), strict=True):
        arr = M
        if isinstance(M, np.ndarray) and M.ndim < 2:
            arr = np.atleast_2d(M)
        m, f = exact_matrix(arr, what=name)
        mats.append(m)
        floats |= f
    A_, B_, C_, D_ = mats
    if D_.shape == (1, 1) and D_[0] == 0 and (C_.rows, B_.cols) != (1, 1):
        D_ = sp.zeros(C_.rows, B_.cols)  # a scalar 0 for D, as scipy and control allow
    return StateSpace(A_, B_, C_, D_, _dt(dt), floats)


def read_model(obj: object, var: sp.Symbol | None = None):
    """A symstab ``StateSpace`` or ``TransferFunction`` from a foreign model (None if obj
    is not a system model).

    Parameters
    ----------
    obj : python-control ``StateSpace``/``TransferFunction``, scipy.signal ``lti``/``dlti``
        (any of its three forms), sympy.physics.control ``TransferFunction``/``StateSpace``,
        a tuple ``(A, B, C, D)`` or ``(A, B, C, D, dt)``, or a symstab model.
    var : sympy.Symbol, optional
        The variable of a transfer function (``s``, or ``z`` for a discrete one).

    Examples
    --------
    >>> S = read_model(([[0, 1], [-2, -3]], [[0], [1]], [[1, 0]], [[0]]))
    >>> S.A, S.dt
    (Matrix([
    [ 0,  1],
    [-2, -3]]), None)
    """
    if isinstance(obj, StateSpace | TransferFunction | TransferMatrix):
        return obj
    if _is_abcd(obj):
        return _ss(*obj[:4], obj[4] if len(obj) == 5 else None)
    module = type(obj).__module__ or ""
    name = type(obj).__name__
    if module == "control" or module.startswith("control."):
        return _control(obj, name, var)
    if module.startswith("scipy.signal"):
        return _scipy(obj, name, var)
    if module.startswith("sympy.physics.control"):
        return _sympy(obj, name)
    return None


def _variable(var, dt) -> sp.Symbol:
    return var if var is not None else sp.Symbol("z" if dt else "s")


def _control(obj, name: str, var):
    dt = getattr(obj, "dt", 0)
    if hasattr(obj, "A") and hasattr(obj, "B"):
        return _ss(obj.A, obj.B, obj.C, obj.D, dt)
    if hasattr(obj, "num") and hasattr(obj, "den"):
        x = _variable(var, _dt(dt))
        if obj.ninputs != 1 or obj.noutputs != 1:
            tfs = [[_tf(obj.num[i][j], obj.den[i][j], x, dt) for j in range(obj.ninputs)]
                   for i in range(obj.noutputs)]
            return _matrix_of(tfs, x, _dt(dt))
        return _tf(obj.num[0][0], obj.den[0][0], x, dt)
    raise InputError(f"a python-control {name} is not a linear system model this reads",
                     value=obj)


def _scipy(obj, name: str, var):
    dt = getattr(obj, "dt", None)
    if hasattr(obj, "A") and hasattr(obj, "B"):
        return _ss(obj.A, obj.B, obj.C, obj.D, dt)
    if hasattr(obj, "zeros") and hasattr(obj, "poles"):
        obj = obj.to_tf()
    if hasattr(obj, "num") and hasattr(obj, "den"):
        num = np.asarray(obj.num)
        if num.ndim == 2 and num.shape[0] == 1:
            num = num[0]
        return _tf(num, obj.den, _variable(var, _dt(dt)), dt)
    raise InputError(f"a scipy.signal {name} is not a linear system model this reads",
                     value=obj)


def _expr(x: object) -> sp.Expr:
    """A sympy.physics.control numerator or denominator: already a sympy object (a
    number given to its constructor is read exactly, never a string sympified)."""
    if isinstance(x, sp.Basic):
        return x
    value, _ = coerce_number(x)
    return value


def _matrix_of(tfs: list[list[TransferFunction]], x: sp.Symbol, dt) -> TransferMatrix:
    """A transfer matrix of single-input single-output models, each entry as typed
    (its denominator kept: a shared factor is a hidden mode)."""
    nums = [[sp.Poly(tf.num, x).as_expr() for tf in row] for row in tfs]
    dens = [[sp.Poly(tf.den, x).as_expr() for tf in row] for row in tfs]
    n, m = len(tfs), len(tfs[0])
    return TransferMatrix(sp.Matrix(n, m, [a / b for r, q in zip(nums, dens, strict=True)
                                           for a, b in zip(r, q, strict=True)]), x,
                          any(tf.floats_converted for row in tfs for tf in row), dt,
                          denominators=sp.Matrix(dens))


def _sympy(obj, name: str):
    if name == "TransferFunction":
        var = obj.var
        num, f1 = from_sympy(_expr(obj.num))
        den, f2 = from_sympy(_expr(obj.den))
        if not (num.is_polynomial(var) and den.is_polynomial(var)):
            raise InputError(f"{obj} is not a rational function of {var}", value=obj)
        n = sp.Poly(num, var).all_coeffs()
        d = sp.Poly(den, var).all_coeffs()
        return TransferFunction(tuple(n), tuple(d), var, sp.Integer(0), f1 or f2, None)
    if name == "StateSpace":
        return _ss(obj.A, obj.B, obj.C, obj.D, None)
    if name == "TransferFunctionMatrix":
        rows = [[_sympy(tf, "TransferFunction") for tf in row] for row in obj.args[0]]
        return _matrix_of(rows, obj.var, None)
    raise InputError(f"a sympy.physics.control {name} is not a linear system model this "
                     "reads (TransferFunction, TransferFunctionMatrix, StateSpace)", value=obj)


def parametric_denominator(obj: object) -> tuple[sp.Expr, sp.Symbol] | None:
    """(denominator, variable) of a sympy.physics.control ``TransferFunction`` whose
    coefficients hold parameters (python-control has no symbols), for the criteria that
    read a system's characteristic polynomial (``routh``, ``conditions``, ``region`` …);
    None for anything else (read by :func:`read_model`)."""
    module = type(obj).__module__ or ""
    if not module.startswith("sympy.physics.control") or type(obj).__name__ != \
            "TransferFunction":
        return None
    den, _ = from_sympy(_expr(obj.den))
    num, _ = from_sympy(_expr(obj.num))
    if not ((den.free_symbols | num.free_symbols) - {obj.var}):
        return None
    return den, obj.var


def _split_top(text: str, sep: str) -> list[str]:
    """Split at ``sep`` outside parentheses."""
    out, depth, cur = [], 0, []
    for ch in text:
        depth += ch == "("
        depth -= ch == ")"
        if ch == sep and depth == 0:
            out.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    out.append("".join(cur))
    return out


def is_mimo(obj: object) -> bool:
    """Whether obj is a multi-input multi-output loop: a transfer matrix (any form), a
    state-space model with more than one input or output, or rows of transfer functions
    (``"1/(s+1), 2/(s+3); 0, 1/(s+2)"`` or nested lists)."""
    if isinstance(obj, str):
        return len(_split_top(obj, ";")) > 1 or len(_split_top(obj, ",")) > 1
    if isinstance(obj, list | tuple) and obj and all(isinstance(r, list | tuple) for r in obj) \
            and not _is_abcd(obj) and not (len(obj) == 2 and all(
                not isinstance(c, list | tuple | str) for r in obj for c in r)):
        return True
    if isinstance(obj, sp.MatrixBase):
        return True
    if is_model(obj):
        try:
            model = read_model(obj)
        except InputError:
            return False
        if isinstance(model, TransferMatrix):
            return True
        return isinstance(model, StateSpace) and model.shape[1:] != (1, 1)
    return False


def as_transfer_matrix(obj: object, var: sp.Symbol | None = None):
    """A MIMO loop as a :class:`TransferMatrix` or a :class:`StateSpace` (kept: its
    realization is used exactly).  Strings go through the strict grammar, entry by
    entry."""
    if is_model(obj):
        model = read_model(obj, var)
        if isinstance(model, TransferFunction):
            loop = _matrix_of([[model]], model.var, model.dt)
            if model.delay:
                return TransferMatrix(loop.entries, loop.var, loop.floats_converted,
                                      loop.dt, [[model.delay]], loop.denominators)
            return loop
        return model
    if isinstance(obj, str):
        rows = [[cell.strip() for cell in _split_top(r, ",")] for r in _split_top(obj, ";")]
    elif isinstance(obj, sp.MatrixBase):
        rows = obj.tolist()
    elif isinstance(obj, list | tuple):
        rows = [list(r) for r in obj]
    else:
        raise InputError(f"cannot read a transfer matrix from {type(obj).__name__}",
                         value=obj)
    if not rows or any(len(r) != len(rows[0]) for r in rows):
        raise InputError("the rows of a transfer matrix must have the same length",
                         value=obj)
    entries, floats = [], False  # (numerator, denominator) of each entry, as typed
    for r in rows:
        for cell in r:
            if isinstance(cell, str):
                if not cell:
                    raise InputError("an empty entry in the transfer matrix", value=obj)
                parsed = parse_expr(cell)
                entries.append((parsed.num, parsed.den) if parsed.num is not None else
                               fraction_as_typed(parsed.expr))
                floats |= parsed.had_decimals
            else:
                e, f = coerce_number(cell) if not isinstance(cell, sp.Basic) else \
                    from_sympy(cell)
                entries.append(fraction_as_typed(e))
                floats |= f
    symbols = set().union(*(a.free_symbols | b.free_symbols for a, b in entries)) \
        if entries else set()
    symbols = {v for v in symbols if isinstance(v, sp.Symbol)}
    if var is not None:
        x = var
    elif len(symbols) == 1:
        x = next(iter(symbols))
    elif not symbols:
        x = sp.Symbol("s")
    else:
        raise InputError(f"the transfer matrix has the symbols {sorted(map(str, symbols))}: "
                         "name the variable with var=", value=obj)
    parts = [_delayed(a, b, x) for a, b in entries]
    n, m = len(rows), len(rows[0])
    return TransferMatrix(sp.Matrix(n, m, [a / b for a, b, _ in parts]), x, floats,
                          delays=sp.Matrix(n, m, [t for _, _, t in parts]),
                          denominators=sp.Matrix(n, m, [b for _, b, _ in parts]))


def _delayed(num: sp.Expr, den: sp.Expr, x: sp.Symbol) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """An entry n(x)·e^{−τx}/d(x) as typed: (n, d, τ), one exact delay τ ≥ 0 per
    channel (nothing cancelled)."""
    value = num / den
    n, tau_n = split_delay_factor(num, x, value)
    d, tau_d = split_delay_factor(den, x, value)
    tau = tau_n - tau_d
    if not tau.is_Rational or tau < 0:
        raise InputError(f"a channel delay is a factor exp(-tau {x}) with a number tau >= 0, "
                         f"got {value}", value=value)
    for part in (n, d):
        if part.has(sp.exp):
            raise InputError(f"one delay factor per channel: {value}", value=value)
    return n, d, tau
