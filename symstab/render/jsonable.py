"""JSON documents of results (``to_dict``, ``--json``): one schema for every command.

Every document has ``"type"`` (the result's kind) and ``"symstab"`` (the version) at the
top level; ``symstab/schema.json`` is the JSON Schema they follow.  Numbers:

- an integer or a finite float is a JSON number;
- an exact non-integer number is ``{"value": <float>, "exact": "sqrt(3)"}``;
- ±∞ is ``{"value": null, "exact": "oo"}`` (``"-oo"``) — never the non-JSON ``Infinity``;
- an undecided value (NaN) is ``null``;
- a multiple-precision float is ``{"value": <float>, "decimal": "<all its digits>"}``;
- a complex number is ``{"re": …, "im": …}`` (with ``"exact"`` or ``"decimal"``).

Sets (parameter regions) are structured: ``{"set": "interval", "lo": …, "hi": …,
"lo_open": true, "hi_open": true}``, ``{"set": "union", "parts": […]}``,
``{"set": "empty"}``, ``{"set": "finite", "points": […]}``.  Expressions with symbols
(conditions, polynomials) are strings in sympy's syntax.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ..version import __version__

__all__ = ["render", "value", "document", "real"]


def document(kind: str, **fields: Any) -> dict[str, Any]:
    """A top-level JSON document: its type, the version, then the fields.

    >>> document("Verdict", verdict="unstable")["symstab"] == __version__
    True
    """
    out: dict[str, Any] = {"type": kind, "symstab": __version__}
    out.update({k: value(v) for k, v in fields.items()})
    return out


def _float(x: float) -> Any:
    if math.isnan(x):
        return None
    if math.isinf(x):
        return {"value": None, "exact": "oo" if x > 0 else "-oo"}
    return x


def real(x: Any) -> Any:
    """The JSON form of one real number (see the module's conventions).

    >>> real(sp.sqrt(3)), real(float("inf")), real(sp.Integer(2))
    ({'value': 1.7320508075688772, 'exact': 'sqrt(3)'}, {'value': None, 'exact': 'oo'}, 2)
    """
    if isinstance(x, bool):
        return x
    if isinstance(x, int | np.integer | sp.Integer):
        i = int(x)
        if i.bit_length() > 4000:  # beyond what json.dumps may print: exact as a string
            f = float(i) if i.bit_length() <= 1023 else None
            return {"value": f, "exact": str(i)}
        return i
    if isinstance(x, float | np.floating):
        return _float(float(x))
    if isinstance(x, Fraction):
        return x.numerator if x.denominator == 1 else \
            {"value": x.numerator / x.denominator, "exact": str(x)}
    if _is_mpf(x):
        f = float(x)
        return _float(f) if not math.isfinite(f) else {"value": f, "decimal": str(x)}
    if isinstance(x, sp.Basic):
        if x in (sp.oo, -sp.oo):
            return {"value": None, "exact": sp.sstr(x)}
        if x is sp.nan or x is sp.zoo:
            return None
        f = float(sp.N(x, 17))
        return _float(f) if not math.isfinite(f) else {"value": f, "exact": sp.sstr(x)}
    return x


def _is_mpf(x: Any) -> bool:
    """An mpmath real of any context (clones have their own mpf class)."""
    return isinstance(x, mpmath.mpf) or hasattr(x, "_mpf_") and not isinstance(x, sp.Basic)


def _is_mpc(x: Any) -> bool:
    return isinstance(x, mpmath.mpc) or hasattr(x, "_mpc_") and not isinstance(x, sp.Basic)


def _complex(x: Any) -> dict[str, Any]:
    if _is_mpc(x):
        return {"re": _float(float(x.real)), "im": _float(float(x.imag)), "decimal": str(x)}
    if isinstance(x, sp.Basic):
        re, im = (float(sp.N(c, 17)) for c in x.as_real_imag())
        return {"re": _float(re), "im": _float(im), "exact": sp.sstr(x)}
    return {"re": _float(float(x.real)), "im": _float(float(x.imag))}


def _set(x: sp.Set) -> dict[str, Any]:
    if isinstance(x, sp.Interval):
        return {"set": "interval", "lo": real(x.start), "hi": real(x.end),
                "lo_open": bool(x.left_open), "hi_open": bool(x.right_open)}
    if x is sp.S.Reals:
        return {"set": "interval", "lo": real(-sp.oo), "hi": real(sp.oo), "lo_open": True,
                "hi_open": True}
    if x is sp.S.EmptySet:
        return {"set": "empty"}
    if isinstance(x, sp.Union):
        return {"set": "union", "parts": [_set(a) for a in x.args]}
    if isinstance(x, sp.FiniteSet):
        return {"set": "finite", "points": [value(a) for a in x.args]}
    return {"set": "other", "text": sp.sstr(x)}


def value(x: Any) -> Any:
    """A JSON-safe form of x: numbers as above, containers recursively."""
    if x is None or isinstance(x, bool | str):
        return x
    if isinstance(x, int | float | Fraction | np.integer | np.floating) or _is_mpf(x):
        return real(x)
    if isinstance(x, complex | np.complexfloating) or _is_mpc(x):
        return _complex(x)
    if isinstance(x, np.ndarray):
        return value(x.tolist())
    if isinstance(x, np.generic):
        return value(x.item())
    if isinstance(x, enum.Enum):
        return x.name.lower()
    if isinstance(x, sp.Set):
        return _set(x)
    if isinstance(x, sp.MatrixBase):
        return [[value(c) for c in x.row(i)] for i in range(x.rows)]
    if isinstance(x, sp.Basic):
        if x.is_number:
            return real(x) if x.is_extended_real is not False else _complex(x)
        return sp.sstr(x)
    if isinstance(x, dict):
        return {str(k): value(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [value(v) for v in x]
    if dataclasses.is_dataclass(x):
        if hasattr(x, "as_json"):  # a compact value (an inertia's counts)
            return x.as_json()
        out = x.to_dict() if hasattr(x, "to_dict") else _fields(x)
        out.pop("symstab", None)  # the version is said once, at the top
        for name in getattr(x, "_json_views", ()):
            out[name] = value(getattr(x, name))
        return out
    return str(x)


def _fields(obj: Any) -> dict[str, Any]:
    out: dict[str, Any] = {"type": type(obj).__name__}
    for f in dataclasses.fields(obj):
        if f.name == "samples" or not f.metadata.get("json", True):
            continue  # drawing data (numpy arrays) and engine internals: not the answer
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


def render(obj: Any) -> dict[str, Any]:
    """The JSON document of a result: every dataclass field (and the views its class
    lists in ``_json_views``), JSON-safe, with its type and the version on top."""
    out = _fields(obj)
    for name in getattr(obj, "_json_views", ()):
        out[name] = value(getattr(obj, name))
    out = {"type": out.pop("type"), "symstab": __version__, **out}
    return out
