"""Stability for every delay: f = P(λ) + Q(λ) e^{−λτ}, retarded (deg Q < deg P).

f is asymptotically stable for **every** τ ≥ 0 iff

(i)  P + Q is Hurwitz (τ = 0), and
(ii) F(y) = |P(i√y)|² − |Q(i√y)|² > 0 for every y = ω² > 0

(Hale, Infante and Tsen 1985; Chen and Latchman 1995): a root reaches the axis at some
delay exactly when |P(iω)| = |Q(iω)| for some ω > 0, and F is a polynomial in y.  With
parameters, (i) is the Liénard–Chipart list of P + Q and (ii) the statement that F has no
root in (0, ∞) and a positive leading coefficient; :meth:`DelayIndependent.holds` decides
both exactly at numbers, and in one parameter the set of delay-independent stability is
exact: its ends are real roots of a_0, a_n, Δ_{n−1} of P + Q and of F(0), lc F and
Disc_y F, and every interval *and every end* is decided exactly — the ends in their
number field (:mod:`symstab.exact.number_field`), so a closed end or an isolated point is
found where it exists.  In two parameters the same curves split the plane
cylindrically (:func:`~symstab.exact.region2d.cylindrical_cells`): neither condition
changes inside a cell, so each open cell is decided exactly at its rational sample
point (:class:`IndependentPlane`), whatever the degree of F.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import sympy as sp

from ..algebraic.criteria import conditions as polynomial_conditions
from ..errors import InputError, shown
from ..exact.algebraic import canonical_algebraic
from ..exact.cauchy import inertia_of_coefficients
from ..exact.number_field import AlgebraicPoint, points_of
from ..exact.realroots import simplest_between
from ..exact.region2d import cell_position, cylindrical_cells, inertia_at, plane_box
from ..exact.regions import boundary_polynomials
from ..input.models import Polynomial, QuasiPolynomial
from ..input.parse import as_quasi_polynomial, as_symbol
from ..options import checked
from ..results import Conditions, Region2D, RegionCell, Rendered, parameter_value

__all__ = ["delay_independent", "DelayIndependent", "IndependentPlane"]

Y = sp.Symbol("y")


@dataclass(frozen=True, repr=False)
class DelayIndependent(Rendered):
    """Whether (or where, in the parameters) P + Q e^{−λτ} is stable for every τ ≥ 0.

    Attributes
    ----------
    quasi : QuasiPolynomial
    P, Q : sympy.Expr
        The delay-free part and the delayed one.
    F : sympy.Expr
        ``|P(i√y)|² − |Q(i√y)|²``, a polynomial in y = ω² (and the parameters).
    stable : bool or None
        For numbers: the exact verdict (stable for every delay); None with parameters.
    hurwitz : Conditions or None
        With parameters: condition (i), the Liénard–Chipart list of P + Q.
    param : Symbol or None
        The parameter of ``region``.
    region : sympy.Set or None
        In one parameter: the exact set of delay-independent stability.
    explicit : sympy boolean or None
        With parameters and deg_y F ≤ 3 (P of degree 1, 2 or 3): condition (ii) as
        polynomial inequalities (given a_n ≠ 0, which (i) requires); None beyond, where
        :meth:`holds`, the one-parameter ``region`` and the two-parameter ``plane``
        decide it exactly.
    plane : IndependentPlane or None
        In two parameters (``param=(a, b)``): the exact cells of delay-independent
        stability in the box ``bounds``.
    """

    quasi: Any
    P: sp.Expr
    Q: sp.Expr
    F: sp.Expr
    stable: bool | None
    hurwitz: Conditions | None = None
    param: sp.Symbol | None = None
    region: sp.Set | None = None
    explicit: sp.Basic | None = None
    plane: IndependentPlane | None = None

    def holds(self, at: Mapping[object, object]) -> bool:
        """Whether the equation is stable for every delay at numeric parameter values,
        exactly.

        >>> r = delay_independent("s^2 + a s + 1 + 0.5 exp(-s tau)", "s")
        >>> r.holds({"a": 2}), r.holds({"a": 0.1})
        (True, False)
        """
        if not isinstance(at, Mapping):
            raise InputError(f"holds takes a mapping of parameter values, not {shown(at, 40)}",
                             value=at)
        params = _params(self.quasi)
        names = {p.name: p for p in params}
        subs = {}
        for key, value in at.items():
            sym = names.get(key if isinstance(key, str) else getattr(key, "name", None))
            if sym is None:
                raise InputError(f"{shown(key, 40)} is not a parameter ({', '.join(names)})",
                                 value=key)
            v = parameter_value(value, sym)
            if not v.is_Rational:
                raise InputError(f"the value of {sym} must be a rational number, not "
                                 f"{shown(value, 40)}", value=value)
            subs[sym] = v
        missing = [p.name for p in params if p not in subs]
        if missing:
            raise InputError(f"holds needs a value for {', '.join(missing)}", value=at)
        return _holds_at(self.P + self.Q, self.F, self.quasi.var, subs)

    def plot(self, ax=None, n: int = 200):
        """The plane's figure (two parameters): shaded where stable for every delay,
        the curves, a mark per cell."""
        if self.plane is None:
            raise InputError("a figure needs the plane in two parameters "
                             "(param=(a, b))", value=self.quasi)
        return self.plane.plot(ax=ax, n=n)

    def __repr__(self) -> str:
        if self.plane is not None:
            return f"DelayIndependent({self.quasi}, plane={self.plane!r})"
        if self.stable is not None:
            return f"DelayIndependent({self.quasi}, stable={self.stable})"
        return f"DelayIndependent({self.quasi}, region={self.region})"


def _holds_at(total: sp.Expr, F: sp.Expr, x: sp.Symbol, subs: dict) -> bool:
    """(i) and (ii) at rational values of every parameter, exactly."""
    return _Conditions(total, F, x, tuple(subs))(subs)


class _Conditions:
    """(i) and (ii) compiled for many points: the coefficients of P + Q and of F as
    polynomials in the parameters, evaluated exactly at each point."""

    def __init__(self, total: sp.Expr, F: sp.Expr, x: sp.Symbol, params) -> None:
        self.params = tuple(params)
        self.pq = [self._compiled(c) for c in sp.Poly(total, x).all_coeffs()]
        self.f = [self._compiled(c) for c in sp.Poly(F, Y).all_coeffs()]

    def _compiled(self, c: sp.Expr):
        return sp.Poly(c, *self.params, domain=sp.QQ) if self.params else sp.Rational(c)

    def _value(self, c, values):
        return c(*values) if self.params else c

    def __call__(self, at: dict) -> bool:
        values = [at[p] for p in self.params]
        pq = [self._value(c, values) for c in self.pq]
        while pq and pq[0] == 0:  # a degree drop: the lower-degree equation, as typed
            pq.pop(0)
        f = [self._value(c, values) for c in reversed(self.f)]
        return _hurwitz_coeffs(pq) and _positive_on_axis(f, None)


@dataclass(frozen=True, repr=False)
class IndependentPlane(Region2D):
    """Delay-independent stability in two parameters: the box split cylindrically along
    the curves a_0, Δ_{n−1}, a_n of P + Q and F(0), lc F, Disc_y F, every open cell decided
    exactly at its rational sample point.  A cell's ``right`` is the number of
    right-half-plane roots at τ = 0 (of P + Q), its ``stable`` whether the equation is
    stable for every delay there; :meth:`stable_at` decides any rational point exactly,
    on the curves too.

    >>> r = delay_independent("s + a + b exp(-s tau)", "s", param=("a", "b"),
    ...                       bounds=((-2, 2), (-2, 2)))
    >>> r.plane.stable_at(1, 0.5), r.plane.stable_at(1, 1), r.plane.stable_at(1, -1)
    (True, True, False)
    """

    quasi: Any = None
    F: sp.Expr | None = None
    count_label = "right at τ = 0"
    figure_title = "stable for every delay τ ≥ 0 (✓) or not (×), cell by cell"

    @property
    def heading(self) -> str:
        return f"stability for every delay τ ≥ 0 of {self.quasi}"

    def cell_label(self, cell: RegionCell) -> str:
        return "✓" if cell.stable else "×"

    def stable_at(self, k1: object, k2: object) -> bool:
        """Whether the equation is stable for every delay at (k1, k2), exactly."""
        x, y = self._point(k1, k2)
        a, b = self.params
        return _holds_at(self.polynomial.as_expr(), self.F, self.polynomial.var,
                         {a: x, b: y})

    def grid(self, n: int = 200):
        """A stable mask on an n × n grid for drawing (floats: the Liénard–Chipart
        factors of P + Q positive and F with a positive leading coefficient and no
        root in (0, ∞) by companion eigenvalues); the cells are the certified answer."""
        import numpy as np

        k1, k2, stable = super().grid(n)
        coeffs = sp.Poly(self.F, Y).all_coeffs()
        values = [np.broadcast_to(np.asarray(sp.lambdify(self.params, c, "numpy")(k1, k2),
                                             dtype=float), k1.shape) for c in coeffs]
        lead, rest = values[0], values[1:]
        ok = stable & (lead > 0)
        if rest:
            d = len(rest)
            flat = ok.ravel()
            C = np.zeros((int(flat.sum()), d, d))
            idx = np.flatnonzero(flat)
            for j, v in enumerate(rest):
                C[:, 0, j] = -v.ravel()[idx] / lead.ravel()[idx]
            if d > 1:
                C[:, np.arange(1, d), np.arange(d - 1)] = 1
            roots = np.linalg.eigvals(C) if len(idx) else np.zeros((0, d))
            real_positive = (np.abs(roots.imag) <= 1e-9 * (1 + np.abs(roots))) & \
                (roots.real > 0)
            bad = real_positive.any(axis=1) | (rest[-1].ravel()[idx] <= 0)
            flat = flat.copy()
            flat[idx[bad]] = False
            ok = flat.reshape(ok.shape)
        return k1, k2, ok

    def __repr__(self) -> str:
        return f"IndependentPlane({self.quasi}, params={self.params}, cells={len(self.cells)})"


def _f_edges(F: sp.Expr, params) -> list[tuple[str, sp.Expr]]:
    """The curves where condition (ii) can change: the leading coefficient, the value at
    0 and the discriminant of the square-free part of F in y (and the leading
    coefficient of the repeated part)."""
    Fy = sp.Poly(F, Y)
    g = sp.gcd(Fy, Fy.diff(Y))
    F_sf = sp.Poly(sp.quo(Fy, g), Y) if g.degree() > 0 else Fy
    edges = [("lc F", F_sf.LC()), ("F(0)", F_sf.eval(0) if F_sf.degree() > 0 else F_sf.LC())]
    if F_sf.degree() > 1:
        edges.append(("disc F", sp.discriminant(F_sf.as_expr(), Y)))
    if g.degree() > 0:
        edges.append(("lc gcd(F, F')", sp.Poly(g, Y).LC()))
    return [(name, sp.expand(e)) for name, e in edges
            if sp.sympify(e).free_symbols & set(params)]


def _plane(q: QuasiPolynomial, total: Polynomial, F: sp.Expr, P: sp.Expr, Q: sp.Expr,
           params: tuple[sp.Symbol, sp.Symbol], bounds) -> IndependentPlane:
    box = plane_box(bounds)
    curves = boundary_polynomials(total)
    if any(sp.expand(c) == 0 for c in curves.values()):
        raise InputError("P + Q has a root on the axis (or drops degree) for every value "
                         "of the parameters: nothing is stable", value=q)
    named = [(name, e) for name, e in curves.items() if sp.sympify(e).free_symbols]
    named += _f_edges(F, params)
    holds = _Conditions(total.as_expr(), F, total.var, params)

    def decide(at):
        inertia = inertia_at(total, at)
        if inertia is None:  # pragma: no cover - a_n is a curve
            return None
        return inertia.right, holds(at)

    critical, factors, cells = cylindrical_cells([e for _, e in named], params, box, decide)
    plane = IndependentPlane(total, params, box, tuple(named), cells,
                             polynomial_conditions(total), critical, factors, quasi=q, F=F)
    object.__setattr__(plane, "locator", partial(cell_position, plane))
    object.__setattr__(plane, "inertia_at",
                       lambda u, v: inertia_at(total, {params[0]: u, params[1]: v}))
    return plane


def _params(q: QuasiPolynomial) -> list[sp.Symbol]:
    out = {s for _, cs in q.terms for c in cs for s in sp.sympify(c).free_symbols}
    return sorted(out, key=lambda s: s.name)


def _hurwitz_at(p: sp.Poly) -> bool:
    return _hurwitz_coeffs(p.all_coeffs())


def _hurwitz_coeffs(coeffs: list) -> bool:
    """Every root of the polynomial (coefficients highest degree first) in Re < 0."""
    if len(coeffs) < 2 or coeffs[0] == 0:
        return False
    inertia, _ = inertia_of_coefficients(coeffs)
    return inertia.left == len(coeffs) - 1


def _positive_on_axis(coeffs, point: AlgebraicPoint | None) -> bool:
    """F(y) > 0 for every y > 0 (coefficients lowest degree first; numbers, or
    polynomials in the generator of ``point``)."""
    if point is None:  # rationals: Sturm's count on [0, ∞) (sympy), the root 0 aside
        p = sp.Poly(list(reversed(coeffs)), Y, domain=sp.QQ)
        if p.is_zero:
            return False
        if p.degree() == 0:
            return bool(p.LC() > 0)
        positive = p.count_roots(0, None) - (1 if p.eval(0) == 0 else 0)
        return positive == 0 and bool(p.LC() > 0)
    return point.positive_roots(coeffs) == 0 and point.leading_sign(coeffs) > 0


def _axis_square(coeffs: list[sp.Expr], x: sp.Symbol) -> sp.Expr:
    """|p(iω)|² as a polynomial in y = ω² (coefficients highest degree first, the
    parameters real): p(iω) = U(ω) + iV(ω) with U even and V odd."""
    w = sp.Dummy("w")
    n = len(coeffs) - 1
    U = sp.Add(*[c * (-1) ** ((n - k) // 2) * w ** (n - k)
                 for k, c in enumerate(coeffs) if (n - k) % 2 == 0])
    V = sp.Add(*[c * (-1) ** ((n - k - 1) // 2) * w ** (n - k)
                 for k, c in enumerate(coeffs) if (n - k) % 2 == 1])
    square = sp.Poly(sp.expand(U**2 + V**2), w)
    return sp.Add(*[c * Y ** (m // 2) for (m,), c in square.terms()])


@checked
def delay_independent(f: object, var: str | sp.Symbol | None = None, *,
                      at: Mapping | None = None,
                      param: str | sp.Symbol | Sequence[str | sp.Symbol] | None = None,
                      bounds: Sequence[object] | None = None) -> DelayIndependent:
    """Stability for every delay τ ≥ 0 of a retarded P(λ) + Q(λ)e^{−λτ}: the exact
    verdict for numbers, the conditions in the parameters, and in one parameter the
    exact set.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
        One delayed term (its delay a number or a symbol — the answer is for every
        value of it): ``"s^2 + a s + 1 + b exp(-s tau)"``.
    var : str or Symbol, optional
    at : mapping, optional
        Values for parameters.
    param : str or Symbol, or two of them, optional
        The parameter of the exact ``region`` (default: the only one, if there is one);
        two names give the exact ``plane`` in them.
    bounds : ((lo1, hi1), (lo2, hi2)), optional
        The plane's box (default ±10); giving it with two parameters asks for the plane.

    Returns
    -------
    DelayIndependent

    Examples
    --------
    >>> delay_independent("s + 2 + exp(-s tau)", "s").stable       # |iω + 2| > 1
    True
    >>> delay_independent("s + 1 + 2 exp(-s tau)", "s").stable     # crosses at ω = √3
    False

    In a parameter, x″ + a x′ + x = −x(t − τ)/2: F = y² + (a² − 2)y + 3/4, stable for
    every delay iff a > √(2 − √3), a root of a⁴ − 4a² + 1:

    >>> r = delay_independent("s^2 + a s + 1 + exp(-s tau)/2", "s")
    >>> r.region
    Interval.open(CRootOf(x**4 - 4*x**2 + 1, 2), oo)
    >>> delay_independent("s + a + exp(-s tau)", "s").region   # |iω + a| > 1: a ≥ 1
    Interval(1, oo)
    """
    q = as_quasi_polynomial(f, var, at=at)
    if len(q.terms) != 2:
        raise InputError(f"delay_independent takes one delayed term, P + Q e^(-λτ); {q} "
                         f"has {len(q.terms) - 1}", value=q)
    x = q.var
    (_, pc), (_, qc) = q.terms
    if len(qc) >= len(pc):
        raise InputError("the equation must be retarded (deg Q < deg P)", value=q)
    P = sp.Add(*[c * x ** (len(pc) - 1 - k) for k, c in enumerate(pc)])
    Qe = sp.Add(*[c * x ** (len(qc) - 1 - k) for k, c in enumerate(qc)])
    F = sp.expand(_axis_square(list(pc), x) - _axis_square(list(qc), x))
    params = _params(q)
    total = q.delay_free()
    if not params:
        stable = _hurwitz_at(sp.Poly(total.as_expr(), x)) and \
            _positive_on_axis(sp.Poly(F, Y).all_coeffs()[::-1], None)
        return DelayIndependent(q, P, Qe, F, bool(stable))
    hurwitz = polynomial_conditions(total)
    pair = None
    if param is not None and not isinstance(param, str | sp.Symbol):
        names = [as_symbol(p) for p in param] if isinstance(param, Sequence) else []
        if len(names) != 2:
            raise InputError(f"param takes one parameter or two, got {shown(param, 60)}",
                             value=param)
        pair = tuple(next((s for s in params if s.name == n.name), None) for n in names)
        if None in pair or pair[0] == pair[1]:
            raise InputError(f"{shown(param, 60)} are not two parameters of {q}", value=param)
        param = None
    elif param is None and bounds is not None and len(params) == 2:
        pair = tuple(params)
    if pair is not None:
        if len(params) != 2:
            raise InputError("the plane takes two parameters: give the others with at=",
                             value=params)
        plane = _plane(q, total, F, P, Qe, pair, bounds)
        return DelayIndependent(q, P, Qe, F, None, hurwitz, None, None, _explicit(F), plane)
    if bounds is not None:
        raise InputError("bounds= is the box of the plane in two parameters "
                         "(param=(a, b))", value=bounds)
    a = None
    if param is not None:
        a = as_symbol(param)
        a = next((s for s in params if s.name == a.name), None)
        if a is None:
            raise InputError(f"{param} is not a parameter of {q}", value=param)
    elif len(params) == 1:
        a = params[0]
    region = None
    if a is not None and len(params) == 1:
        region = _region(total, F, a)
    elif a is not None:
        raise InputError("the exact region takes one parameter: give the others with at=",
                         value=param)
    return DelayIndependent(q, P, Qe, F, None, hurwitz, a, region, _explicit(F))


def _quadratic(c2, c1, c0) -> sp.Basic:
    """c2 y² + c1 y + c0 > 0 for every y > 0 (c2 > 0): c0 ≥ 0 and (c1 ≥ 0 or no real
    root)."""
    return sp.And(sp.GreaterThan(c0, 0),
                  sp.Or(sp.GreaterThan(c1, 0),
                        sp.StrictLessThan(sp.expand(c1**2 - 4 * c2 * c0), 0)))


def _explicit(F: sp.Expr) -> sp.Basic | None:
    """F(y) > 0 for every y > 0 as inequalities, for deg_y F ≤ 3 with a positive leading
    coefficient.  Degree 1: c0 ≥ 0.  Degree 2: :func:`_quadratic`.  Degree 3 (Descartes'
    rule and the discriminant, exact): with c0 > 0 the coefficient signs (+, c2, c1, +)
    change 0 or 2 times — none (c2 ≥ 0, c1 ≥ 0): no positive root; two: the roots'
    product −c0/c3 < 0 leaves one negative root and a pair that is complex exactly when
    Disc < 0 (Disc ≥ 0 puts a simple or double root in (0, ∞)); with c0 = 0, F = y·(the
    quadratic); c0 < 0 fails near 0+."""
    Fy = sp.Poly(F, Y)
    if Fy.degree() == 1:
        return sp.GreaterThan(Fy.nth(0), 0)
    if Fy.degree() == 2:
        return _quadratic(*(Fy.nth(k) for k in (2, 1, 0)))
    if Fy.degree() == 3:
        c3, c2, c1, c0 = (Fy.nth(k) for k in (3, 2, 1, 0))
        disc = sp.expand(sp.discriminant(Fy.as_expr(), Y))
        return sp.Or(sp.And(sp.StrictGreaterThan(c0, 0),
                            sp.Or(sp.And(sp.GreaterThan(c2, 0), sp.GreaterThan(c1, 0)),
                                  sp.StrictLessThan(disc, 0))),
                     sp.And(sp.Eq(c0, 0), _quadratic(c3, c2, c1)))
    return None


def _region(total: Polynomial, F: sp.Expr, a: sp.Symbol) -> sp.Set:
    """The exact set of the module notes in the one parameter a."""
    Fy = sp.Poly(F, Y)
    coeffs = [sp.Poly(c, a, domain=sp.QQ) for c in Fy.all_coeffs()[::-1]]
    bounds = boundary_polynomials(total)
    hurwitz_edges = [sp.Poly(b, a, domain=sp.QQ) for b in bounds.values()]
    if any(p.is_zero for p in hurwitz_edges):
        return sp.S.EmptySet  # a root on the axis (or a degree drop) for every value
    edges = hurwitz_edges + [sp.Poly(e, a, domain=sp.QQ) for _, e in _f_edges(F, [a])]
    product = sp.Poly(1, a, domain=sp.QQ)
    for e in edges:
        if not e.is_zero and e.degree() > 0:
            product = product.lcm(e)
    points = points_of(product) if product.degree() > 0 else []
    x = total.var
    P_total = sp.Poly(total.as_expr(), x, a)

    pieces: list[bool] = []  # interval, point, interval, …
    ends = [None] + [pt for pt, _ in points] + [None]
    for k in range(len(points) + 1):
        lo = ends[k].hi if ends[k] is not None else None
        hi = ends[k + 1].lo if ends[k + 1] is not None else None
        sample = simplest_between(lo, hi)
        v = sp.Rational(sample.numerator, sample.denominator)
        H = _hurwitz_at(sp.Poly(P_total.as_expr().subs(a, v), x))  # constant up to an edge
        pieces.append(H and _positive_on_axis([c.eval(v) for c in coeffs], None))
        if k < len(points):
            pt = points[k][0]
            on_edge = any(pt.sign(e) == 0 for e in hurwitz_edges)
            pieces.append(not on_edge and H and
                          _positive_on_axis([c.as_expr() for c in coeffs], pt))
    values = [canonical_algebraic(r.value) for _, r in points]
    return _assemble(pieces, values)


def _assemble(pieces: list[bool], values: list[sp.Expr]) -> sp.Set:
    """The union of the pieces marked True: intervals (even indices) between the points
    (odd indices) values[k] — runs merged, closed where a point belongs."""
    out = []
    k = 0
    n = len(pieces)
    while k < n:
        if not pieces[k]:
            k += 1
            continue
        start = k
        while k + 1 < n and pieces[k + 1]:
            k += 1
        end = k

        def at(i):  # the value at piece i: points are odd
            return values[(i - 1) // 2]

        if start == end and start % 2 == 1:
            out.append(sp.FiniteSet(at(start)))
        else:
            lo = sp.S.NegativeInfinity if start == 0 else at(start if start % 2 else start - 1)
            hi = sp.S.Infinity if end == n - 1 else at(end if end % 2 else end + 1)
            out.append(sp.Interval(lo, hi, left_open=start % 2 == 0,
                                   right_open=end % 2 == 0))
        k += 1
    return sp.Union(*out) if out else sp.S.EmptySet
