"""Robust stability of interval polynomials: Kharitonov's theorem, exactly.

p(s) = a_n s^n + … + a_0 with every a_k in [l_k, u_k] (independent, exact rationals) is
Hurwitz stable for *every* choice iff the four Kharitonov polynomials are — the vertices
whose coefficients, lowest degree first, follow the patterns

    K1: l l u u l l u u …,   K2: u u l l u u l l …,
    K3: l u u l l u u l …,   K4: u l l u u l l u …,

provided the degree does not drop over the box (0 ∉ [l_n, u_n]).  Each is decided by its
exact inertia; when one is not stable it *is* the certified destabilising member: a
polynomial of the family, with exact coefficients and its exact root counts.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

from .errors import InputError
from .exact.cauchy import inertia_of_coefficients
from .models import Polynomial
from .numbers import coerce_number
from .parse import as_polynomial, as_symbol
from .results import Inertia, Rendered

__all__ = ["robust", "Robust", "kharitonov_polynomials"]

_PATTERNS = {"K1": "lluu", "K2": "uull", "K3": "luul", "K4": "ullu"}


@dataclass(frozen=True, repr=False)
class Robust(Rendered):
    """Kharitonov's test of an interval polynomial.

    Attributes
    ----------
    bounds : tuple of (lo, hi)
        The coefficient intervals, highest degree first (exact).
    var : sympy.Symbol
    kharitonov : tuple of Polynomial
        K1 … K4.
    inertias : tuple of Inertia
        Their exact root counts.
    robust : bool
        Every member of the family is asymptotically stable.
    member : Polynomial or None
        When not robust: a member that is not asymptotically stable (a Kharitonov
        polynomial), with ``member_inertia`` its exact counts.
    premise : str
        The theorem's premise, as checked.
    """

    bounds: tuple[tuple[sp.Rational, sp.Rational], ...]
    var: sp.Symbol
    kharitonov: tuple[Polynomial, ...]
    inertias: tuple[Inertia, ...]
    robust: bool
    member: Polynomial | None
    member_inertia: Inertia | None
    premise: str

    @property
    def verdict(self) -> str:
        return "ROBUSTLY_STABLE" if self.robust else "NOT_ROBUSTLY_STABLE"

    def __repr__(self) -> str:
        return f"Robust({self.verdict}, degree {len(self.bounds) - 1})"


def kharitonov_polynomials(bounds: Sequence[tuple[sp.Rational, sp.Rational]]
                           ) -> dict[str, list[sp.Rational]]:
    """The four vertex polynomials (coefficients highest degree first) of the intervals
    ``bounds`` (highest degree first).

    >>> kharitonov_polynomials([(1, 1), (2, 3), (4, 5)])["K1"]
    [1, 2, 4]
    """
    low_first = list(reversed(bounds))
    out = {}
    for name, pattern in _PATTERNS.items():
        coeffs = [lo if pattern[k % 4] == "l" else hi for k, (lo, hi) in enumerate(low_first)]
        out[name] = list(reversed(coeffs))
    return out


def _interval(x: object, what: str) -> tuple[sp.Rational, sp.Rational]:
    if isinstance(x, tuple | list) and len(x) == 2:
        lo, hi = (coerce_number(v)[0] for v in x)
    else:
        lo = hi = coerce_number(x)[0]
    if not (lo.is_Rational and hi.is_Rational):
        raise InputError(f"{what}: the bounds must be exact real numbers, got {x!r}", value=x)
    if lo > hi:
        raise InputError(f"{what}: lo > hi in {x!r}", value=x)
    return sp.Rational(lo), sp.Rational(hi)


def _from_polynomial(p: object, bounds: Mapping, var) -> tuple[list, sp.Symbol]:
    """Intervals of a polynomial whose coefficients are numbers or single parameters."""
    poly = as_polynomial(p, var)
    names = {as_symbol(k).name: v for k, v in bounds.items()}
    missing = [s.name for s in poly.params if s.name not in names]
    if missing:
        raise InputError(f"no interval for {', '.join(missing)}", value=bounds)
    out = []
    used = set()
    for c in poly.coeffs:
        if c.is_Rational:
            out.append((sp.Rational(c), sp.Rational(c)))
            continue
        if not (isinstance(c, sp.Symbol) and c.name not in used):
            raise InputError(f"the coefficient {c} is not a single parameter: Kharitonov's "
                             "theorem is for independent coefficient intervals (a family "
                             "affine in shared parameters needs the edge theorem)", value=c)
        used.add(c.name)
        out.append(_interval(names[c.name], c.name))
    return out, poly.var


def robust(p: object, bounds: Mapping | None = None, var: str | sp.Symbol | None = None
           ) -> Robust:
    """Is the interval polynomial stable for every coefficient in its box? Kharitonov's
    theorem, each vertex decided by exact inertia.

    Parameters
    ----------
    p : polynomial or sequence
        Either a polynomial whose coefficients are numbers or distinct parameters
        (``"s^3 + a2 s^2 + a1 s + a0"`` with ``bounds={"a2": (2, 3), …}``), or a sequence
        of coefficient intervals ``(lo, hi)`` (or numbers), highest degree first.
    bounds : mapping, optional
        Parameter → (lo, hi), exact numbers.
    var : str or Symbol, optional

    Returns
    -------
    Robust
        ``robust``, the four Kharitonov polynomials with their exact inertias, and when
        not robust a destabilising member with its exact counts.

    Raises
    ------
    InputError
        A box whose leading coefficient can vanish (the degree would drop: the theorem
        does not apply), coefficients that are not independent intervals.

    Examples
    --------
    >>> robust("s^3 + a2 s^2 + a1 s + a0", {"a2": (2, 3), "a1": (2, 3), "a0": (1, 2)},
    ...        "s").robust
    True
    >>> r = robust([(1, 1), (2, 3), (2, 3), (1, 5)])
    >>> r.robust, r.member.coeffs, r.member_inertia.right
    (False, (1, 2, 2, 5), 2)
    """
    if bounds is not None:
        intervals, x = _from_polynomial(p, bounds, var)
    else:
        if isinstance(p, str) or not isinstance(p, Sequence) or len(p) < 2:
            raise InputError("give a polynomial with bounds={name: (lo, hi)}, or a sequence "
                             "of coefficient intervals (lo, hi), highest degree first",
                             value=p)
        intervals = [_interval(c, f"coefficient {k}") for k, c in enumerate(p)]
        x = as_symbol(var) if var is not None else sp.Symbol("s")
    lo, hi = intervals[0]
    if lo <= 0 <= hi:
        raise InputError(f"the leading coefficient's interval [{lo}, {hi}] contains 0: the "
                         "degree drops inside the box and Kharitonov's theorem does not "
                         "apply", value=intervals[0])
    premise = (f"degree {len(intervals) - 1} throughout the box (leading coefficient in "
               f"[{lo}, {hi}], never 0); coefficients independent intervals")
    polys, inertias = [], []
    member = member_inertia = None
    for coeffs in kharitonov_polynomials(intervals).values():
        poly = Polynomial(tuple(coeffs), x)
        inert, _ = inertia_of_coefficients(poly.coeffs)
        polys.append(poly)
        inertias.append(inert)
        if member is None and (inert.right or inert.imaginary):
            member, member_inertia = poly, inert
    return Robust(tuple(intervals), x, tuple(polys), tuple(inertias), member is None, member,
                  member_inertia, premise)
