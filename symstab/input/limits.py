"""The documented limits on input size and requested work, and their checks.

Every entry point refuses work beyond these bounds at once with an
:class:`~symstab.errors.InputError` that names the limit, instead of hanging, exhausting
memory or failing deep inside a library.  The table is in ``docs/limits.rst``.
"""

from __future__ import annotations

import math
import os
from numbers import Integral, Real

import sympy as sp

from ..errors import InputError, shown

__all__ = [
    "MAX_LENGTH", "MAX_NESTING", "MAX_EXPONENT", "MAX_DEGREE", "MAX_TABLE_DEGREE",
    "MAX_EXPANDED_TERMS",
    "MAX_EPSILON_DEGREE", "MAX_MARGIN_DEGREE", "MAX_NUMBER_DIGITS", "MAX_NUMBER_BITS",
    "MIN_DPS", "MAX_DPS", "MAX_PERIODIC_DIMENSION", "MAX_ESCALATION_DIMENSION",
    "MAX_TAYLOR_ORDER", "MAX_ROOTS_DEGREE",
    "MAX_DIGITS", "MAX_ROOTS", "MAX_MIMO_RATIONAL", "MAX_GRID_POINTS", "MAX_GRID_SIDE",
    "MAX_INTERVALS",
    "MAX_PID_LINES", "MIN_FREQUENCY", "MAX_FREQUENCY", "MAX_DIFFERENCE_DEGREE", "MAX_CHAIN_TURNS",
    "MAX_CHAIN_DEGREE",
    "max_workers", "check_dps", "check_digits", "check_count", "check_positive_real",
    "check_real", "check_workers", "check_magnitude", "MAX_MAGNITUDE_BITS",
]

MAX_LENGTH = 100_000
"""Characters in one input string."""
MAX_NESTING = 64
"""Nested parentheses, function calls and powers in one string."""
MAX_EXPONENT = 2_000
"""The largest k of a numeric exponent ``s^k`` (in absolute value)."""
MAX_DEGREE = 2_000
"""Degree (in all symbols together) of a parsed expression and of a polynomial."""
MAX_TABLE_DEGREE = 300
"""Degree of a polynomial whose full Routh table or Hurwitz matrix is built (the exact
inertia and verdict, :func:`symstab.inertia`, go to MAX_DEGREE)."""
MAX_EXPANDED_TERMS = 40_000
"""Estimated terms of Δ_{n−1} (from the growth of Δ_{n−5}, Δ_{n−3}) past which
:func:`symstab.conditions` gives it as the determinant of its Hurwitz matrix, unexpanded
(the generic degree-14 polynomial: about 10^5 terms, half a minute to expand)."""
MAX_EPSILON_DEGREE = 60
"""Degree of a polynomial whose Routh table needs the ε-method (entries are rational
functions of ε whose size grows with every special row)."""
MAX_PERIODIC_DIMENSION = 128
"""Dimension n of a periodic system x' = A(t)x (an equation of order n): at n = 128
compiling A(t), the monodromy matrix and the exact count of its multipliers take about
5 s together."""
MAX_ESCALATION_DIMENSION = 4
"""Dimension up to which :func:`symstab.floquet` recomputes an undecided monodromy matrix
with mpmath by itself (about 20 s at n = 4, 2 minutes at n = 8: larger systems get a
PrecisionError that says to ask for ``dps=``)."""
MAX_TAYLOR_ORDER = 32
"""Taylor order of :func:`symstab.periodic_delay` (the reduced equation's order)."""
MAX_SEMIDISCRETE_SIZE = 2_000
"""Rows of the semi-discretisation monodromy matrix of a periodic delay equation (the
state times the steps the delay spans)."""
MAX_PHASE_GRID = 100_000
"""Samples of the phase of a delayed loop searched for its phase crossovers (the loop's
turns up to where |K W| < 1e-3, 32 samples per turn)."""
MAX_DELAY_TURNS = 20_000
"""Turns of e^{−iωτ} the certified count of a delay equation follows (up to the
frequency past which the delay-free part dominates)."""
MAX_CHAIN_TURNS = 1_000
"""The same on a line Re λ = σ ≠ 0 near a neutral equation's chains of roots, whose
distance from the line shrinks with it (the count's pieces and precision grow with the
turns there): nearer, the count is a PrecisionError and a margin's bracket stops."""
MAX_CHAIN_DEGREE = 16
"""Degree of a difference polynomial whose chains' line −ln(min|z_k|)/h is computed
exactly (a resultant of that degree, for stability_margin)."""
MAX_DIFFERENCE_DEGREE = 64
"""Degree in z = e^{−λh} of a neutral equation's difference polynomial 1 + Σ_j b_j z^{k_j}
(commensurate delays τ_j = k_j h) whose roots are located exactly."""
MIN_PERIOD, MAX_PERIOD = 1e-9, 1e4
"""The period of a periodic system: the integration's work grows with T (rescale time
for a longer one)."""
MIN_FREQUENCY, MAX_FREQUENCY = 1e-100, 1e100
"""Frequencies (rad/s) a frequency response is evaluated at (``bode(omega=…)``): beyond,
a loop's value leaves double precision."""
MAX_ROOTS_DEGREE = 500
"""Degree of the polynomial part of an equation whose rightmost roots are listed
(:func:`symstab.roots`)."""
MAX_MARGIN_DEGREE = 300
"""Degree of a polynomial (or matrix) whose stability margin is bracketed by certified
counts (:func:`symstab.stability_margin`)."""
MAX_NUMBER_DIGITS = 3_000
"""Decimal digits of a number literal, and its decimal exponent."""
MAX_NUMBER_BITS = 10_000
"""Bits of a number built while parsing (a literal, 9^999, products): about 3,000 digits,
below Python's 4,300-digit limit for printing integers."""
MIN_DPS, MAX_DPS = 5, 1_000
"""Decimal digits of working precision asked with ``dps=``."""
MAX_DIGITS = 1_000
"""Decimal digits to which numbers are refined or printed (``digits=``)."""
MAX_ROOTS = 1_000
"""Roots asked of :func:`symstab.roots` (``count=``)."""
MAX_GRID_SIDE = 4_000
"""Points along one axis of a chart or region grid."""
MAX_GRID_POINTS = 1_000_000
"""Points of a chart grid in all."""
MAX_INTERVALS = 1_000
"""Stability intervals (critical delays) listed by :func:`symstab.delay_intervals`."""
MAX_PID_LINES = 1_000
"""Boundary lines of one PID slice of a plant with a delay (about ΩL/π: the window
decides Ω)."""
MAX_PID_SLICES = 200
"""kp values of one PID call (``kp=`` a sequence, or ``slices=``)."""
MAX_MIMO_SIZE = 6
"""Rows and columns of a multi-input multi-output transfer matrix whose every minor is
formed (channels with delays: the minors' terms are grouped by delay)."""
MAX_MIMO_RATIONAL = 16
"""Rows and columns of a rational (delay-free) transfer matrix: its McMillan denominator
from a right coprime factorization, no minor formed (10 × 10 with entries of degree 3 in
about 3 s; a diagonal matrix up to :data:`MAX_MIMO_DIAGONAL`)."""
MAX_MIMO_DIAGONAL = 64
"""Rows and columns of a diagonal multi-input multi-output transfer matrix."""
MAX_ROBUST_PARAMETERS = 6
"""Uncertain parameters of an affine family (the edge theorem checks p·2^(p−1) edges)."""
MAX_MAGNITUDE_EXPONENT = 1_000
"""A gain, a period or a sample time beyond 2^±1000 (about 1e±301) is refused: the engines
draw and refine in double precision too."""


def max_workers() -> int:
    """Worker processes a chart may start by itself: the CPU count."""
    return os.cpu_count() or 1


def _integer(value: object, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise InputError(f"{name} must be an integer, got {shown(value)}", value=value)
    return int(value)


def check_dps(dps: object, name: str = "dps") -> int:
    """A working precision in decimal digits, within [MIN_DPS, MAX_DPS].

    >>> check_dps(30)
    30
    """
    d = _integer(dps, name)
    if not MIN_DPS <= d <= MAX_DPS:
        raise InputError(f"{name} must be between {MIN_DPS} and {MAX_DPS} (the documented "
                         f"limit), got {d}", value=dps)
    return d


def check_digits(digits: object, name: str = "digits") -> int:
    """A number of decimal digits to refine or print, within [1, MAX_DIGITS].

    >>> check_digits(15)
    15
    """
    d = _integer(digits, name)
    if not 1 <= d <= MAX_DIGITS:
        raise InputError(f"{name} must be between 1 and {MAX_DIGITS} (the documented "
                         f"limit), got {d}", value=digits)
    return d


def check_count(count: object, name: str, limit: int, low: int = 1) -> int:
    """An integer count within [low, limit].

    >>> check_count(6, "count", MAX_ROOTS)
    6
    """
    c = _integer(count, name)
    if not low <= c <= limit:
        raise InputError(f"{name} must be between {low} and {limit} (the documented limit), "
                         f"got {c}", value=count)
    return c


def _real_value(x: object, name: str) -> float:
    """x as a float (±inf beyond double range), or InputError when it is not real."""
    if isinstance(x, sp.Basic) and x.is_number and x.is_extended_real:
        x = float(x)
    if isinstance(x, bool) or not isinstance(x, Real):
        raise InputError(f"{name} must be a real number, got {shown(x)}", value=x)
    try:
        return float(x)
    except (OverflowError, ValueError):
        return math.inf


def check_positive_real(x: object, name: str, limit: float = math.inf,
                        allow_zero: bool = False) -> float:
    """A finite real number > 0 (or ≥ 0), at most ``limit``.

    >>> check_positive_real(14, "tau_max", 1e4)
    14.0
    """
    v = _real_value(x, name)
    if not math.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        need = ">= 0" if allow_zero else "> 0"
        raise InputError(f"{name} must be a finite number {need}, got {shown(x)}", value=x)
    if v > limit:
        raise InputError(f"{name} must be at most {limit:g} (the documented limit), "
                         f"got {shown(x)}", value=x)
    return v


def check_real(x: object, name: str) -> float:
    """A finite real number.

    >>> check_real(-0.5, "region")
    -0.5
    """
    v = _real_value(x, name)
    if not math.isfinite(v):
        raise InputError(f"{name} must be finite, got {shown(x)}", value=x)
    return v


MAX_MAGNITUDE_BITS = 1_000
"""``2^-1000 < abs(x) < 2^1000`` (about 1e±301) for the non-zero coefficients given to the
frequency and margin engines, whose crossovers, figures and refinements are also
drawn and reported in double precision (the exact inertia has no such bound)."""


def check_magnitude(values: list, what: str) -> list:
    """Fractions within the double range of :data:`MAX_MAGNITUDE_BITS`, else InputError.

    >>> from fractions import Fraction
    >>> check_magnitude([Fraction(1, 3), Fraction(0)], "coefficient")
    [Fraction(1, 3), Fraction(0, 1)]
    """
    for x in values:
        if x != 0:
            e = abs(x.numerator).bit_length() - x.denominator.bit_length()
            if abs(e) > MAX_MAGNITUDE_BITS:
                shown = sp.Float(sp.Rational(x.numerator, x.denominator), 3)
                raise InputError(f"{what} {shown} is beyond "
                                 f"2^±{MAX_MAGNITUDE_BITS} (about 1e±301), the documented "
                                 "range of the frequency and margin engines: rescale the "
                                 "variable (s → c·s) or use inertia/stability", value=x)
    return values


def check_workers(workers: object) -> int:
    """A number of worker processes: 1 ≤ workers ≤ the CPU count.

    >>> check_workers(1)
    1
    """
    w = _integer(workers, "workers")
    top = max_workers()
    if not 1 <= w <= top:
        raise InputError(f"workers must be between 1 and {top} (the CPU count; pass an "
                         f"executor= to use more), got {w}", value=workers)
    return w
