"""JSON-safe dictionaries of results (``to_dict``): exact values as strings."""

from __future__ import annotations

import dataclasses
import enum
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

__all__ = ["render", "value"]


def value(x: Any) -> Any:
    """A JSON-safe form of x: sympy objects as strings, containers recursively."""
    if isinstance(x, float) and x != x:
        return None  # NaN (an undecided chart cell) is not JSON
    if isinstance(x, bool | int | float | str) or x is None:
        return x
    if isinstance(x, complex):
        return {"re": x.real, "im": x.imag}
    if isinstance(x, np.ndarray):
        return value(x.tolist())
    if isinstance(x, np.generic):
        return value(x.item())
    if isinstance(x, enum.Enum):
        return x.name.lower()
    if isinstance(x, sp.Integer):
        return int(x)
    if isinstance(x, sp.MatrixBase):
        return [[value(c) for c in x.row(i)] for i in range(x.rows)]
    if isinstance(x, sp.Basic):
        return sp.sstr(x)
    if isinstance(x, Fraction):
        return str(x)
    if type(x).__name__ in ("mpc", "mpf"):
        return str(x)
    if isinstance(x, dict):
        return {str(k): value(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [value(v) for v in x]
    if dataclasses.is_dataclass(x):
        return x.to_dict() if hasattr(x, "to_dict") else render(x)
    return str(x)


def render(obj: Any) -> dict[str, Any]:
    """Every dataclass field of a result, JSON-safe; the polynomial as a string."""
    out: dict[str, Any] = {"type": type(obj).__name__}
    for f in dataclasses.fields(obj):
        if f.name == "samples":  # drawing data (numpy arrays), not part of the answer
            continue
        v = getattr(obj, f.name)
        if callable(v) and not dataclasses.is_dataclass(v) and not isinstance(v, sp.Basic):
            continue  # compiled functions (A(t)) are not data
        if type(v).__name__ == "Polynomial":
            out[f.name] = {"expr": str(v), "var": str(v.var),
                           "floats_converted": v.floats_converted}
        elif type(v).__name__ == "Conditions":
            out[f.name] = [sp.sstr(c) for c in v.factors]
        else:
            out[f.name] = value(v)
    return out
