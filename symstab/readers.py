"""Readers for the system models users already have: python-control, scipy.signal,
sympy.physics.control and (A, B, C, D) tuples, as exact symstab models.

Floats become the exact binary rationals they hold (as everywhere); a sample time of 0
(or None) is continuous time, a positive one discrete.  Nothing is evaluated: the
objects' arrays and sympy expressions are read, never strings.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .errors import InputError
from .models import StateSpace, TransferFunction
from .numbers import coerce_number, exact_matrix, from_sympy

__all__ = ["read_model", "is_model"]

_SYSTEM_MODULES = ("control", "scipy.signal", "sympy.physics.control", "harold")


def is_model(obj: object) -> bool:
    """Whether obj is a system model this module reads (or a symstab model)."""
    if isinstance(obj, StateSpace | TransferFunction):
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
    if isinstance(obj, StateSpace | TransferFunction):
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
        if obj.ninputs != 1 or obj.noutputs != 1:
            raise InputError(f"a {obj.noutputs}×{obj.ninputs} python-control transfer "
                             "function: multi-input multi-output transfer matrices are read "
                             "as state space (control.ss(G)) for stability", value=obj)
        return _tf(obj.num[0][0], obj.den[0][0], _variable(var, _dt(dt)), dt)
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


def _sympy(obj, name: str):
    if name == "TransferFunction":
        var = obj.var
        num, f1 = from_sympy(sp.sympify(obj.num))
        den, f2 = from_sympy(sp.sympify(obj.den))
        if not (num.is_polynomial(var) and den.is_polynomial(var)):
            raise InputError(f"{obj} is not a rational function of {var}", value=obj)
        n = sp.Poly(num, var).all_coeffs()
        d = sp.Poly(den, var).all_coeffs()
        return TransferFunction(tuple(n), tuple(d), var, sp.Integer(0), f1 or f2, None)
    if name == "StateSpace":
        return _ss(obj.A, obj.B, obj.C, obj.D, None)
    raise InputError(f"a sympy.physics.control {name}: read as a TransferFunction or "
                     "StateSpace (multi-input transfer matrices: convert to state space)",
                     value=obj)
