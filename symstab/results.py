"""Results: the verdict, inertia and one frozen dataclass per criterion.

Results hold exact data (sympy objects, integers) and never recompute; rendering
(text, LaTeX, JSON, plots) lives in :mod:`symstab.render` and reads them.
This module imports no engine.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import sympy as sp

from .errors import DegenerateError, InputError, shown
from .input.models import Polynomial
from .rendered import Rendered

__all__ = [
    "ArgumentCertificate",
    "Rendered",
    "verdict_from_inertia",
    "parameter_value",
    "Verdict",
    "Inertia",
    "CircleInertia",
    "JuryTable",
    "RouthEvent",
    "RouthTable",
    "HurwitzMatrix",
    "Conditions",
    "Region2D",
    "RegionCell",
    "records",
]


def records(fields: list[tuple[str, str]], rows: list[tuple]):
    """A numpy structured array (one record per row) — the ``to_numpy()`` view of results
    whose rows mix kinds of numbers (a gain and a complex point, an integer count).

    >>> a = records([("k", "f8"), ("right", "i8")], [(1.5, 0), (2.0, 2)])
    >>> a["k"].tolist(), a["right"].tolist()
    ([1.5, 2.0], [0, 2])
    """
    import numpy as np

    return np.array([tuple(r) for r in rows], dtype=np.dtype(fields))


class Verdict(enum.Enum):
    """Stability of a linear system.

    ``MARGINALLY_STABLE``: no root with Re > 0, some on the boundary, each simple (scalar
    equation) or semisimple (matrix); Lyapunov stable but not asymptotically.
    ``UNSTABLE``: a root with Re > 0 or a repeated boundary root.
    """

    ASYMPTOTICALLY_STABLE = "asymptotically stable"
    MARGINALLY_STABLE = "marginally stable"
    UNSTABLE = "unstable"

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class Inertia:
    """Root counts with multiplicity: (left, imaginary, right); they add up to the degree.

    Examples
    --------
    >>> Inertia(2, 0, 1).degree
    3
    >>> left, imaginary, right = Inertia(2, 0, 1)
    """

    left: int
    imaginary: int
    right: int

    def __post_init__(self) -> None:
        for name in ("left", "imaginary", "right"):
            object.__setattr__(self, name, int(getattr(self, name)))

    def __iter__(self) -> Iterator[int]:
        return iter((self.left, self.imaginary, self.right))

    @property
    def degree(self) -> int:
        return self.left + self.imaginary + self.right

    def as_json(self) -> dict[str, int]:
        """The counts alone, as they appear inside other results' JSON."""
        return {"left": self.left, "imaginary": self.imaginary, "right": self.right}

    def to_dict(self) -> dict[str, Any]:
        """The JSON document (``type``, ``symstab`` and the counts), as every result."""
        from .render import jsonable

        return jsonable.render(self)

    def __str__(self) -> str:
        return f"left {self.left}, imaginary {self.imaginary}, right {self.right}"


@dataclass(frozen=True)
class CircleInertia:
    """Root counts with multiplicity relative to the unit circle (discrete time):
    (inside, on, outside); they add up to the degree.

    Examples
    --------
    >>> CircleInertia(2, 0, 1).degree
    3
    """

    inside: int
    on: int
    outside: int

    def __post_init__(self) -> None:
        for name in ("inside", "on", "outside"):
            object.__setattr__(self, name, int(getattr(self, name)))

    def __iter__(self) -> Iterator[int]:
        return iter((self.inside, self.on, self.outside))

    @property
    def degree(self) -> int:
        return self.inside + self.on + self.outside

    def as_json(self) -> dict[str, int]:
        """The counts alone, as they appear inside other results' JSON."""
        return {"inside": self.inside, "on": self.on, "outside": self.outside}

    def to_dict(self) -> dict[str, Any]:
        """The JSON document (``type``, ``symstab`` and the counts), as every result."""
        from .render import jsonable

        return jsonable.render(self)

    def __str__(self) -> str:
        return (f"inside the unit circle {self.inside}, on it {self.on}, "
                f"outside {self.outside}")


def verdict_from_inertia(inertia: Inertia, axis_simple: bool) -> Verdict:
    """The verdict for a root count, given whether the boundary roots are simple."""
    if inertia.right:
        return Verdict.UNSTABLE
    if not inertia.imaginary:
        return Verdict.ASYMPTOTICALLY_STABLE
    return Verdict.MARGINALLY_STABLE if axis_simple else Verdict.UNSTABLE


@dataclass(frozen=True)
class RouthEvent:
    """A special case met while building a Routh table.

    ``kind`` is ``"zero_pivot"`` (a zero first entry in a non-zero row, replaced by ε)
    or ``"zero_row"`` (a row of zeros, replaced by the derivative of the auxiliary
    polynomial ``auxiliary`` formed from the row above). ``power`` is the row label k
    of λ^k.
    """

    kind: Literal["zero_pivot", "zero_row"]
    power: int
    auxiliary: sp.Expr | None = None


@dataclass(frozen=True, repr=False)
class RouthTable(Rendered):
    """The Routh table of a polynomial (P2).

    Attributes
    ----------
    polynomial : Polynomial
    rows : tuple of tuple of sympy.Expr
        Row k (from 0) is the row of λ^(n−k); entries may contain ``epsilon``.
    epsilon : sympy.Symbol or None
        The symbol ε when the ε-method was used; signs are taken as ε → 0+.
    special : tuple of RouthEvent
    inertia : Inertia or None
        Exact root counts (numeric coefficients only).
    verdict : Verdict or None
        None when the answer depends on parameters: see ``conditions``.
    conditions : Conditions or None
        For symbolic coefficients: the necessary and sufficient conditions.
    degenerate : tuple of sympy.Expr
        Polynomials in the parameters whose zeros make a pivot vanish; the symbolic
        table is valid only away from them.
    degenerate_values : tuple of sympy.Expr
        For one parameter: the real values where a pivot vanishes.
    """

    polynomial: Polynomial
    rows: tuple[tuple[sp.Expr, ...], ...]
    epsilon: sp.Symbol | None = None
    special: tuple[RouthEvent, ...] = ()
    inertia: Inertia | None = None
    verdict: Verdict | None = None
    conditions: Conditions | None = None
    degenerate: tuple[sp.Expr, ...] = ()
    degenerate_values: tuple[sp.Expr, ...] = ()

    @property
    def first_column(self) -> tuple[sp.Expr, ...]:
        return tuple(row[0] for row in self.rows)

    @property
    def powers(self) -> tuple[int, ...]:
        n = self.polynomial.degree
        return tuple(range(n, -1, -1))

    def __repr__(self) -> str:
        return f"RouthTable({self.polynomial}, verdict={self.verdict})"


@dataclass(frozen=True, repr=False)
class JuryTable(Rendered):
    """The discrete-time table (Bistritz's tabulation) of a polynomial in z.

    Attributes
    ----------
    polynomial : Polynomial
    rows : tuple of tuples
        T_n, T_{n−1}, …, T_0: symmetric polynomials, coefficients highest degree first.
    values_at_one : tuple
        T_k(1): p is Schur stable iff they all have one sign (normal case).
    inertia : CircleInertia or None
        Exact counts inside / on / outside the unit circle (numeric coefficients).
    verdict : Verdict or None
    singular_row : int or None
        The k where the table became singular (T_k ≡ 0: ``"zero_row"``; T_k(0) = 0:
        ``"zero_constant"``; T_k(1) = 0: ``"zero_at_one"``); the counts then come from
        the exact bilinear map.
    singular_kind : str or None
    conditions : Conditions or None
        With parameters: the Schur stability conditions (see ``conditions``).
    """

    polynomial: Polynomial
    rows: tuple[tuple[sp.Expr, ...], ...]
    values_at_one: tuple[sp.Expr, ...]
    inertia: CircleInertia | None
    verdict: Verdict | None
    singular_row: int | None = None
    singular_kind: str | None = None
    conditions: Conditions | None = None

    def __repr__(self) -> str:
        return (f"JuryTable({self.polynomial}, verdict="
                f"{self.verdict.name if self.verdict else None})")


@dataclass(frozen=True, repr=False)
class HurwitzMatrix(Rendered):
    """The Hurwitz matrix and its leading principal minors Δ1..Δn (P3)."""

    polynomial: Polynomial
    matrix: sp.ImmutableMatrix
    minors: tuple[sp.Expr, ...]
    verdict: Verdict | None = None

    def __repr__(self) -> str:
        return f"HurwitzMatrix({self.polynomial}, verdict={self.verdict})"


def parameter_value(value: object, name: object) -> sp.Expr:
    """A parameter's value for an exact check (``holds``): a float as typed (its shortest
    decimal, numpy's float64 too), other numpy scalars, ints, Fractions and sympy real
    numbers exactly; InputError otherwise.

    >>> parameter_value(0.1, "a"), parameter_value(2, "a")
    (1/10, 2)
    """
    v = None
    if isinstance(value, float):
        if math.isfinite(value):
            v = sp.Rational(repr(float(value)))
    elif not isinstance(value, bool | str | bytes):
        try:
            v = sp.sympify(value, strict=True)
            if isinstance(v, sp.Float) and v.is_finite:  # numpy's float32, longdouble:
                v = sp.Rational(v)  # the binary value they hold
        except (sp.SympifyError, TypeError, ValueError):
            v = None
    if not isinstance(v, sp.Expr) or not v.is_number or v.is_real is not True or \
            not v.is_finite:
        raise InputError(f"the value of {name} must be a finite real number (int, Fraction, "
                         f"float or sympy number), not {shown(value, 40)}", value=value)
    return v


@dataclass(frozen=True, repr=False)
class Conditions(Rendered):
    """Necessary and sufficient stability conditions: every factor must be positive.

    Iterating gives the inequalities ``factor > 0``; the zero sets of the factors are
    the stability boundaries. ``kinds`` says where each one comes from
    (``"coefficient"`` or ``"minor k"``).
    """

    polynomial: Polynomial
    factors: tuple[sp.Expr, ...]
    kinds: tuple[str, ...] = ()
    #: "discrete": Schur stability of ``source`` (roots inside the unit circle), the
    #: conditions being those of ``polynomial`` = its bilinear (Cayley) transform
    sense: str = "continuous"
    source: Polynomial | None = None
    #: the exact sign of an irrational algebraic number (conditions with constants such
    #: as √2: the number field's sign, given by the criterion that built them)
    sign_of: Any = field(default=None, repr=False, compare=False, metadata={"json": False})

    @property
    def inequalities(self) -> tuple[sp.Basic, ...]:
        return tuple(sp.StrictGreaterThan(f, 0) for f in self.factors)

    def __iter__(self) -> Iterator[sp.Basic]:
        return iter(self.inequalities)

    def __len__(self) -> int:
        return len(self.factors)

    def __getitem__(self, i: int) -> sp.Basic:
        return self.inequalities[i]

    def as_boolean(self) -> sp.Basic:
        """The conjunction of all inequalities as a sympy boolean."""
        return sp.And(*self.inequalities)

    def holds(self, at: Mapping[object, object]) -> bool:
        """Whether every condition holds at numeric parameter values — exactly (a factor
        given as an unexpanded determinant is evaluated as a numeric determinant).

        Parameters
        ----------
        at : mapping
            A rational (or exact real) value for every parameter, keyed by symbol or name.

        Examples
        --------
        >>> import symstab
        >>> c = symstab.conditions("s^3 + a s^2 + b s + 1", var="s")
        >>> c.holds({"a": 2, "b": 1}), c.holds({"a": 1, "b": 1})
        (True, False)
        """
        if not isinstance(at, Mapping):
            raise InputError(f"holds takes a mapping of parameter values, not {shown(at, 40)}",
                             value=at)
        names = {p.name: p for p in self.polynomial.params}
        subs = {}
        for key, value in at.items():
            sym = names.get(key if isinstance(key, str) else getattr(key, "name", None))
            if sym is None:
                raise InputError(f"{shown(key, 40)} is not a parameter of the conditions "
                                 f"({', '.join(names) or 'none'})", value=key)
            subs[sym] = parameter_value(value, sym)
        missing = [p.name for p in self.polynomial.params if p not in subs]
        if missing:
            raise InputError(f"holds needs a value for {', '.join(missing)}", value=at)
        for f in self.factors:
            v = sp.sympify(f).xreplace(subs).doit()
            if self.sign_of is not None and v.is_number and not v.is_Rational:
                if self.sign_of(v) <= 0:  # an algebraic number's exact sign
                    return False
                continue
            if not v.is_positive:
                if v.is_positive is None:  # pragma: no cover - exact numbers decide
                    raise InputError(f"the sign of {shown(v, 40)} is not decided", value=v)
                return False
        return True

    def __repr__(self) -> str:
        return f"Conditions({', '.join(str(i) for i in self.inequalities)})"


@dataclass(frozen=True)
class CurveSection:
    """A boundary of a cell in k2 over its strip: the ``index``-th real root (from 0,
    ascending) in k2 of the curve ``factor`` = 0 — ``explicit`` k2 = e(k1) when the
    curve is linear or quadratic in k2, else None."""

    factor: sp.Expr
    index: int
    explicit: sp.Expr | None = None


@dataclass(frozen=True)
class RegionCell:
    """One cell of a two-parameter (cylindrical) decomposition: the points with k1 in
    the open strip ``k1`` and k2 between the curve sections ``lower`` and ``upper``
    over that k1 (None: the box's edge).

    ``k2`` holds the k2-bounds **at the sample's k1 only** (the sections' values there):
    the cell is not a rectangle; ``lower``/``upper`` are its bounds.  ``sample`` is a
    rational point inside, ``right`` the certified number of right-half-plane roots
    there (the same at every point of the cell), ``strip``/``position`` its place in the
    decomposition.
    """

    k1: tuple[sp.Expr, sp.Expr]
    k2: tuple[sp.Expr, sp.Expr]
    sample: tuple[sp.Rational, sp.Rational]
    right: int
    stable: bool
    lower: CurveSection | None = None
    upper: CurveSection | None = None
    strip: int = 0
    position: int = 0


@dataclass(frozen=True, repr=False)
class Region2D(Rendered):
    """A two-parameter stability region (D-decomposition).

    Attributes
    ----------
    polynomial : Polynomial
    params : (Symbol, Symbol)
    bounds : ((lo, hi), (lo, hi))
    boundaries : tuple of (str, sympy.Expr)
        The exact boundary curves: ``("a0", a_0)``, ``("delta", Δ_{n−1})``,
        ``("an", a_n)``; each is zero on its curve.
    cells : tuple of RegionCell
        A cylindrical decomposition of the box along the curves, each cell with its
        certified right-half-plane root count at a rational sample point.
    conditions : Conditions
        Used by :meth:`grid` for a fast vectorised view.
    """

    polynomial: Polynomial
    params: tuple[sp.Symbol, sp.Symbol]
    bounds: tuple[tuple[sp.Rational, sp.Rational], tuple[sp.Rational, sp.Rational]]
    boundaries: tuple[tuple[str, sp.Expr], ...]
    cells: tuple[RegionCell, ...] = field(default_factory=tuple)
    conditions: Conditions | None = None
    #: the critical values of k1 (isolated real roots) and the curves' irreducible
    #: factors, and the engine's exact point location (x, y) -> (strip, position) or
    #: None, and exact inertia at a point: what :meth:`cell_at` and :meth:`right_at` use
    critical: tuple = field(default=(), repr=False, compare=False, metadata={"json": False})
    factors: tuple = field(default=(), repr=False, compare=False, metadata={"json": False})
    locator: Any = field(default=None, repr=False, compare=False, metadata={"json": False})
    inertia_at: Any = field(default=None, repr=False, compare=False, metadata={"json": False})

    def _point(self, k1: object, k2: object) -> tuple[sp.Rational, sp.Rational]:
        from .input.numbers import coerce_number

        x, y = (coerce_number(v)[0] for v in (k1, k2))
        if not (x.is_Rational and y.is_Rational):
            raise InputError(f"the point must have rational (or float) coordinates, got "
                             f"({shown(k1)}, {shown(k2)})", value=(k1, k2))
        return x, y

    def cell_at(self, k1: object, k2: object) -> RegionCell | None:
        """The cell holding the point (k1, k2), located exactly (k1 among the critical
        values, k2 among the curve sections over k1); None on a boundary or outside the
        box.

        >>> import symstab
        >>> r = symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"),
        ...                    bounds=((0, 4), (0, 4)))
        >>> r.cell_at(0.5, 1).stable, r.cell_at(2, 1).stable
        (False, True)
        """
        x, y = self._point(k1, k2)
        where = self.locator(x, y) if self.locator is not None else None
        if where is None:
            return None
        return next((c for c in self.cells if (c.strip, c.position) == where), None)

    def right_at(self, k1: object, k2: object) -> int:
        """The number of right-half-plane roots at (k1, k2): the cell's certified count,
        or the exact inertia at the point when it lies on a boundary or outside the box."""
        cell = self.cell_at(k1, k2)
        if cell is not None:
            return cell.right
        inertia = self.inertia_at(*self._point(k1, k2))
        if inertia is None:
            raise DegenerateError(f"the degree drops at ({k1}, {k2})", value=(k1, k2))
        return inertia.right

    def stable_at(self, k1: object, k2: object) -> bool:
        """Whether the polynomial is asymptotically stable at (k1, k2) (exact).

        >>> import symstab
        >>> r = symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"),
        ...                    bounds=((0, 4), (0, 4)))
        >>> r.stable_at(0.5, 1), r.stable_at(1, 1), r.stable_at(2, 1)
        (False, False, True)
        """
        cell = self.cell_at(k1, k2)
        if cell is not None:
            return cell.stable
        inertia = self.inertia_at(*self._point(k1, k2))
        return inertia is not None and inertia.left == self.polynomial.degree

    @property
    def stable_boundaries(self) -> tuple[sp.Expr, ...]:
        """The curves (irreducible factors) that bound a stable cell."""
        out = []
        for c in self.cells:
            if c.stable:
                for b in (c.lower, c.upper):
                    if b is not None and b.factor not in out:
                        out.append(b.factor)
        return tuple(out)

    def to_numpy(self):
        """The cells as a numpy structured array: ``k1_lo``, ``k1_hi`` (the strip), ``k2_lo``,
        ``k2_hi`` (the cell's k2-bounds at the sample's k1), ``sample`` (2 floats),
        ``right`` and ``stable`` — rounded to double precision (the exact values are in
        :attr:`cells`).

        >>> import symstab
        >>> r = symstab.region("s^2 + a s + b", "s", ("a", "b"), bounds=((-1, 1), (-1, 1)))
        >>> a = r.to_numpy()
        >>> a[a["stable"]][["k1_lo", "k1_hi", "k2_lo", "k2_hi"]].tolist()
        [(0.0, 1.0, 0.0, 1.0)]
        """
        return records([("k1_lo", "f8"), ("k1_hi", "f8"), ("k2_lo", "f8"), ("k2_hi", "f8"),
                        ("sample", "f8", (2,)), ("right", "i8"), ("stable", "?")],
                       [(*(float(x) for x in (*c.k1, *c.k2)),
                         tuple(float(x) for x in c.sample), c.right, c.stable)
                        for c in self.cells])

    def grid(self, n: int = 200):
        """Stable mask on an n × n grid over the bounds (numpy, vectorised).

        Returns ``(k1, k2, stable)`` arrays of shape (n, n), ``stable[i, j]`` at
        ``(k1[i, j], k2[i, j])``.  A view for plotting: points within rounding of a
        boundary may be misclassified; the cells are the certified answer.
        """
        import numpy as np

        (a, b), (c, d) = self.bounds
        x = np.linspace(float(a), float(b), n)
        y = np.linspace(float(c), float(d), n)
        k1, k2 = np.meshgrid(x, y, indexing="ij")
        stable = np.ones_like(k1, dtype=bool)
        assert self.conditions is not None
        for factor in self.conditions.factors:
            f = sp.lambdify(self.params, factor, "numpy")
            stable &= np.broadcast_to(np.asarray(f(k1, k2), dtype=float) > 0, k1.shape)
        return k1, k2, stable

    def plot(self, ax=None, n: int = 200):
        """Draw the grid view, the boundary curves and the cell labels."""
        from .render import plots

        return plots.region2d(self, ax=ax, n=n)

    #: what a cell's count is, in tables, and the figure's title
    count_label = "right"
    figure_title = "right-half-plane roots per cell (0: stable)"

    def cell_label(self, cell: RegionCell) -> str:
        """A cell's label in the figure."""
        return str(cell.right)

    @property
    def heading(self) -> str:
        """The first line of the text view."""
        return f"stability region of {self.polynomial}"

    def __repr__(self) -> str:
        return f"Region2D({self.polynomial}, params={self.params}, cells={len(self.cells)})"


@dataclass(frozen=True, repr=False)
class ArgumentCertificate(Rendered):
    """How a certified argument increment Φ was obtained.

    Attributes
    ----------
    quarters : int
        The exact part of Φ in units of π/2 (the chart switches of the pieces).
    turns : (float, float)
        An enclosure of 2Φ/π: ``quarters`` plus the atan terms at the two ends of the
        path (both exactly 0 for a polynomial on the finitized axis).
    exact : bool
        Whether the end terms vanish exactly, so that Φ = quarters·π/2 exactly.
    bits : int
        The working precision that certified every piece.
    backend : str
        ``"flint"`` (python-flint balls) or ``"mpmath"`` (mpmath intervals).
    pieces : tuple of (lo, hi, chart, sign)
        The parameter intervals (exact dyadic rationals); on each the real part
        (``chart="u"``) or the imaginary part (``"v"``) has the certified ``sign``.
    evaluations : int
        Enclosures computed (including those of discarded lower-precision passes).
    method : str
        ``"certified"`` for this engine; ``"ode"`` for the paper's ODE (3), where
        ``turns`` is the integrated value ± its estimated error; ``"cauchy"`` for the
        exact count of a polynomial from its exact inertia (no pieces, ``backend``
        ``"exact"``).
    """

    quarters: int
    turns: tuple[float, float]
    exact: bool
    bits: int
    backend: str
    pieces: tuple = field(default=(), compare=False)
    evaluations: int = 0
    method: str = "certified"

    @property
    def nearest(self) -> int:
        """The integer nearest to the middle of ``turns``."""
        return round((self.turns[0] + self.turns[1]) / 2)

    @property
    def margin(self) -> float:
        """Distance (in turns, units of π/2) from the enclosure to the nearest *wrong*
        integer: 1.0 for an exact count, > 0.5 needed by the paper's ODE rule."""
        if self.exact:
            return 1.0
        k = self.nearest
        return min(self.turns[0] - (k - 1), (k + 1) - self.turns[1])

    def __repr__(self) -> str:
        return (f"ArgumentCertificate(quarters={self.quarters}, exact={self.exact}, "
                f"pieces={len(self.pieces)}, bits={self.bits}, backend={shown(self.backend)})")
