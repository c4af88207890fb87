"""Input layer: numbers.  Every accepted numeric type converted exactly, or refused.

Floats of every width become the binary rationals they hold; strings go through the
strict grammar; sympy objects are vetted (no NaN, no infinity, no irrational constant
where a rational is needed).  :func:`rational_rows` is the fast door for matrices of
plain numbers.
"""

from __future__ import annotations

import contextvars
import math
import threading
from collections.abc import Iterable, Sequence
from contextlib import contextmanager
from decimal import Decimal
from fractions import Fraction
from numbers import Complex, Integral, Real
from numbers import Rational as _RationalNumber

import mpmath
import numpy as np
import sympy as sp

from ..errors import InputError, MatrixShapeError, shown
from .grammar import parse_expr
from .limits import MAX_MAGNITUDE_EXPONENT, MAX_NUMBER_BITS, MAX_NUMBER_DIGITS

__all__ = ["coerce_number", "reading_floats", "mp_constant", "mp_context",
           "transcendental_constant",
           "from_sympy", "irrational_constant",
           "refuse_irrational", "refuse_system_model", "rational_rows", "exact_matrix",
           "float_fraction", "exact_real", "exact_coefficients"]


_FLOATS: contextvars.ContextVar[str] = contextvars.ContextVar("symstab_floats",
                                                              default="binary")


def exact_real(x: object, name: str) -> Fraction:
    """A user's real number (a gain, a bound) as an exact Fraction within 2^±1000
    (0 allowed); anything else is an InputError naming ``name``.

    >>> exact_real(0.5, "kp"), exact_real("1/3", "kp")
    (Fraction(1, 2), Fraction(1, 3))
    """
    if isinstance(x, bool) or isinstance(x, bytes | bytearray) or \
            isinstance(x, str) and not x.strip():
        raise InputError(f"{name} must be a real number, got {shown(x)}", value=x)
    try:
        value, _ = coerce_number(x)
    except InputError as exc:
        raise InputError(f"{name}: {exc}", value=x) from exc
    if not value.is_Rational:
        raise InputError(f"{name} must be an exact real number, got {shown(x)}", value=x)
    q = Fraction(int(value.p), int(value.q))
    if q != 0:
        e = abs(q.numerator).bit_length() - q.denominator.bit_length()
        if abs(e) > MAX_MAGNITUDE_EXPONENT:
            raise InputError(f"{name} {shown(x)} is beyond 2^±{MAX_MAGNITUDE_EXPONENT} "
                             "(about 1e±301), the documented range", value=x)
    return q


def float_fraction(x: float) -> Fraction:
    """A finite Python float as the exact rational it stands for under the current
    :func:`reading_floats` mode — the one place the mode is applied to a float.

    >>> float_fraction(0.5), float_fraction(0.1) == Fraction(1, 10)
    (Fraction(1, 2), False)
    >>> with reading_floats("decimal"):
    ...     float_fraction(0.1)
    Fraction(1, 10)
    """
    return Fraction(repr(x)) if _FLOATS.get() == "decimal" else Fraction(x)


@contextmanager
def reading_floats(mode: str = "binary"):
    """Within the block, floats are read as the exact binary rationals they hold
    (``"binary"``, the default: 0.1 is 3602879701896397/36028797018963968) or as the
    decimals they print as (``"decimal"``: 0.1 is 1/10, as a string "0.1" always is).

    >>> with reading_floats("decimal"):
    ...     coerce_number(0.1)[0]
    1/10
    """
    if mode not in ("binary", "decimal"):
        raise InputError(f"floats is 'binary' (the exact value of the float) or 'decimal' "
                         f"(the decimal it prints as), got {shown(mode)}", value=mode)
    token = _FLOATS.set(mode)
    try:
        yield
    finally:
        _FLOATS.reset(token)


def coerce_number(x: object) -> tuple[sp.Expr, bool]:
    """One coefficient as an exact sympy object, and whether it was a float.

    Floats of every width (Python, numpy ``float16`` … ``longdouble``, mpmath, gmpy2)
    become the exact binary rational they hold (``as_integer_ratio``), ``Decimal`` the
    exact decimal; decimal strings are read exactly.  NaN, infinities, complex numbers,
    booleans and numbers beyond the documented size are refused.

    Examples
    --------
    >>> coerce_number(0.5)
    (1/2, True)
    >>> coerce_number("3/4")
    (3/4, False)
    >>> import numpy as np
    >>> coerce_number(np.longdouble(1) + np.longdouble(2) ** -60)[0] == 1 + sp.Rational(1, 2**60)
    True
    """
    if isinstance(x, bool | np.bool_):
        raise InputError(f"a boolean is not a coefficient: {shown(x)}", value=x)
    if isinstance(x, sp.Basic):
        return from_sympy(x)
    if isinstance(x, str):
        parsed = parse_expr(x)
        return parsed.expr, parsed.had_decimals
    if isinstance(x, Integral):
        return _sized(sp.Integer(int(x)), x), False
    if isinstance(x, _RationalNumber):
        return _sized(sp.Rational(int(x.numerator), int(x.denominator)), x), False
    if isinstance(x, Decimal):
        if not x.is_finite():
            raise InputError(f"coefficient is not finite: {shown(x)}", value=x)
        if abs(x.as_tuple().exponent) > 4 * MAX_NUMBER_DIGITS:
            raise InputError(f"{shown(x)} is beyond the documented size of numbers", value=x)
        p, q = x.as_integer_ratio()
        return _sized(sp.Rational(p, q), x), True
    if isinstance(x, Real):
        if _FLOATS.get() == "decimal" and isinstance(x, float | np.floating):
            if not math.isfinite(float(x)):
                raise InputError(f"coefficient is not finite: {shown(x)}", value=x)
            return _sized(sp.Rational(repr(float(x))), x), True
        return _sized(_exact_real(x), x), True
    if isinstance(x, Complex | np.complexfloating):
        raise InputError(f"complex coefficient {shown(x)}: only real coefficients are supported",
                         value=x)
    raise InputError(f"unsupported coefficient {shown(x)} of type {type(x).__name__}", value=x)


def _exact_real(x: Real) -> sp.Rational:
    """The exact value of a binary floating-point number of any width."""
    if isinstance(x, mpmath.mpf):
        if not mpmath.isfinite(x):
            raise InputError(f"coefficient is not finite: {shown(x)}", value=x)
        man, exp = x.man_exp
        return sp.Integer(int(man)) * sp.Integer(2) ** int(exp)
    ratio = getattr(x, "as_integer_ratio", None)
    if ratio is None:
        raise InputError(f"cannot convert {shown(x)} of type {type(x).__name__} exactly; give "
                         "it as a float, a Fraction or a string", value=x)
    try:
        p, q = ratio()
    except (OverflowError, ValueError):
        raise InputError(f"coefficient is not finite: {shown(x)}", value=x) from None
    return sp.Rational(int(p), int(q))


def _sized(q: sp.Rational, x: object) -> sp.Rational:
    if max(int(q.p).bit_length(), int(q.q).bit_length()) > MAX_NUMBER_BITS:
        raise InputError(f"number beyond {MAX_NUMBER_BITS} bits (about {MAX_NUMBER_DIGITS} "
                         "digits; the documented limit)", value=x)
    return q


def irrational_constant(c: sp.Expr) -> sp.Expr | None:
    """The first constant in c that is not a rational number (π, e, √2, exp(69), i), or
    None.  Coefficients must be rational (or rational functions of parameters): the exact
    engines count in ℚ.

    >>> irrational_constant(sp.sqrt(2) * sp.Symbol("K") + 1), irrational_constant(sp.Rational(1, 3))
    (sqrt(2), None)
    """
    for node in sp.preorder_traversal(c):
        if isinstance(node, sp.Expr) and node.is_number and not node.is_Rational:
            return node
    return None


def transcendental_constant(c: sp.Expr) -> sp.Expr | None:
    """The first constant in c not known to be algebraic (π, e, log 2), or None: real
    algebraic numbers (√2, 2^(1/3), CRootOf) are computed exactly in their number field.

    >>> transcendental_constant(sp.sqrt(2) + 1), transcendental_constant(sp.pi / 2)
    (None, pi/2)
    """
    for node in sp.preorder_traversal(c):
        if isinstance(node, sp.Expr) and node.is_number and not node.is_Rational and \
                node.is_algebraic is not True:
            return node
    return None


def refuse_irrational(c: sp.Expr, value: object, where: str = "coefficient") -> None:
    """InputError naming an irrational, transcendental or complex constant in c."""
    bad = irrational_constant(c)
    if bad is None:
        return
    kind = "complex" if bad.has(sp.I) else "irrational"
    raise InputError(f"the {where} {c} contains the {kind} constant {bad}: symstab decides "
                     "with exact rational arithmetic; give a rational value (a float or "
                     "decimal is read exactly) or make it a parameter", value=value)


def refuse_system_model(obj: object) -> None:
    """InputError for a system model of python-control, scipy.signal or
    sympy.physics.control that this entry point does not read (state space, MIMO,
    discrete time), naming it — instead of a traceback from inside the object."""
    module = type(obj).__module__ or ""
    top = module.split(".")[0]
    if top in ("control", "scipy", "harold") or module.startswith("sympy.physics.control"):
        raise InputError(
            f"a {type(obj).__name__} model ({module}) is not read here: stability, inertia, "
            "charpoly, routh, hurwitz, conditions and region read system models (state space "
            "or transfer function, continuous or discrete), nyquist and margins continuous "
            "single-input single-output loops; elsewhere pass the characteristic polynomial",
            value=obj)


def from_sympy(x: sp.Basic) -> tuple[sp.Expr, bool]:
    """A sympy object as an exact expression (Floats → the rationals they hold), and
    whether it had Floats; NaN, infinities and non-expressions are refused."""
    if not isinstance(x, sp.Expr):
        refuse_system_model(x)
        shown = " ".join(str(x).split())[:80]
        raise InputError(f"not an expression: a {type(x).__name__} ({shown})", value=x)
    if x.has(sp.nan, sp.oo, -sp.oo, sp.zoo):
        raise InputError(f"expression contains NaN or infinity: {x}", value=x)
    floats = x.atoms(sp.Float)
    if not floats:
        return x, False
    decimal = _FLOATS.get() == "decimal"
    return x.xreplace({f: sp.Rational(repr(float(f))) if decimal else sp.Rational(f)
                       for f in floats}), True


def rational_rows(A: object) -> list[list[int | Fraction]] | None:
    """The rows of a square matrix of plain rational numbers as Python ``int`` and
    ``Fraction`` (floats read exactly), or None when any entry is anything else — then
    :func:`as_matrix` reads it (and gives the errors).  A fast door for numeric
    matrices: no sympy object per entry.

    >>> rational_rows([[1, 0.5], [0, -2]])
    [[1, Fraction(1, 2)], [0, -2]]
    >>> rational_rows([["a", 1], [0, 1]]) is None
    True
    """
    if isinstance(A, np.ndarray):
        if A.ndim != 2 or A.shape[0] != A.shape[1] or not A.size or \
                A.dtype.kind not in "iuf" or A.dtype.itemsize > 8:
            return None
        if A.dtype.kind == "f" and not np.isfinite(A).all():
            return None
        rows = A.tolist()  # Python ints or floats (float32 widens exactly)
    elif isinstance(A, list | tuple) and A and all(isinstance(r, list | tuple) for r in A):
        rows = A
    else:
        return None
    n = len(rows)
    out = []
    for r in rows:
        if len(r) != n:
            return None
        row = []
        for x in r:
            t = type(x)
            if t is int:
                if x.bit_length() > MAX_NUMBER_BITS:
                    return None
                row.append(x)
            elif t is float:
                if not math.isfinite(x):
                    return None
                q = float_fraction(x)
                row.append(q.numerator if q.denominator == 1 else q)
            elif t is Fraction:
                if max(x.numerator.bit_length(), x.denominator.bit_length()) > MAX_NUMBER_BITS:
                    return None
                row.append(x.numerator if x.denominator == 1 else x)
            else:
                return None
        out.append(row)
    return out


def exact_matrix(A: object, *, square: bool = False, what: str = "matrix"
                 ) -> tuple[sp.Matrix, bool]:
    """A matrix of exact entries from a sympy Matrix, nested sequences or a numpy array
    (floats → the binary rationals they hold), and whether it had floats; a 1-D
    sequence of numbers is one column.  Shapes are checked (``square``)."""
    if isinstance(A, np.ndarray) and A.ndim not in (1, 2):
        raise MatrixShapeError(f"a {what} array must be two-dimensional, got shape {A.shape}",
                               value=A)
    if isinstance(A, np.generic):  # a numpy scalar (its tolist is a Python number)
        rows = [[A]]
    elif isinstance(A, sp.MatrixBase) or hasattr(A, "tolist"):
        rows = A.tolist()
    elif isinstance(A, Sequence) and not isinstance(A, str):
        rows = [list(r) if isinstance(r, Iterable) and not isinstance(r, str) else r for r in A]
    elif isinstance(A, int | float | Fraction | sp.Expr | np.generic):
        rows = [[A]]
    else:
        raise InputError(f"not a {what}: {shown(A)}", value=A)
    if rows and not square and all(not isinstance(r, list) for r in rows):
        rows = [[r] for r in rows]  # a vector: one column
    if not rows or not all(isinstance(r, list) for r in rows):
        raise MatrixShapeError(f"a {what} needs at least one row, each a sequence", value=A)
    n, m = len(rows), len(rows[0])
    if square and any(len(r) != n for r in rows):
        lengths = sorted({len(r) for r in rows})
        raise MatrixShapeError(f"{what} is not square: {n} rows of lengths {lengths}", value=A)
    if any(len(r) != m for r in rows):
        raise MatrixShapeError(f"{what} is ragged: rows of lengths "
                               f"{sorted({len(r) for r in rows})}", value=A)
    floats = False
    entries = []
    for r in rows:
        for x in r:
            value, was_float = coerce_number(x)
            floats |= was_float
            entries.append(value)
    return sp.Matrix(n, m, entries), floats


def exact_coefficients(items, what: str, value) -> tuple[list[sp.Rational], bool]:
    """A polynomial's coefficients (highest degree first) as exact rationals, leading
    zeros dropped, and whether any was a float — one call for the whole list; an
    irrational or non-numeric coefficient is refused, naming ``what``.

    >>> exact_coefficients([0, 0.5, "1/3"], "numerator", None)
    ([1/2, 1/3], True)
    """
    out, floats = [], False
    for c in items:
        q, was_float = coerce_number(c)
        floats |= was_float
        if not q.is_Rational:
            refuse_irrational(q, value, f"{what} coefficient")
            raise InputError(f"{what} coefficient {q} is not a number", value=value)
        out.append(q)
    while len(out) > 1 and out[0] == 0:
        out.pop(0)
    if not out:
        raise InputError(f"empty {what}", value=value)
    return out, floats


_CONTEXTS = threading.local()


def mp_context(dps: int):
    """A private mpmath context at ``dps`` digits — one per thread and precision, kept
    (cloning one costs about 1.5 ms, more than a whole small margins call's arithmetic).
    Callers must not change its precision (``workdps`` blocks, which restore it, are
    fine).

    >>> mp_context(30).dps, mp_context(30) is mp_context(30)
    (30, True)
    """
    cache = getattr(_CONTEXTS, "cache", None)
    if cache is None:
        cache = _CONTEXTS.cache = {}
    ctx = cache.get(dps)
    if ctx is None:
        ctx = cache[dps] = mpmath.mp.clone()
        ctx.dps = dps
    return ctx


def mp_constant(ctx, t) -> object:
    """The mpmath number (of context ``ctx``) of an exact constant: a Fraction, a sympy
    Rational, or a vetted real constant such as π (evaluated by sympy to the context's
    precision and 15 digits more)."""
    if isinstance(t, int):
        return ctx.mpf(t)
    if hasattr(t, "numerator") and hasattr(t, "denominator") and not isinstance(t, sp.Basic):
        return ctx.mpf(t.numerator) / t.denominator
    if not isinstance(t, sp.Basic):
        raise TypeError(f"not an exact constant: {t!r}")
    if t.is_Rational:
        return ctx.mpf(int(t.p)) / int(t.q)
    return ctx.mpf(sp.N(t, ctx.dps + 15))
