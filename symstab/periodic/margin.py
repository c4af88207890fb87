"""Stability margin and instability measure (P12), and the stability degree.

Discrete sense (Floquet multipliers, monodromy matrices, a matrix's or a polynomial's roots
read as multipliers): the radius R = max ``|ρ|`` of the smallest disc about 0 holding every
root.  A stable system has R = r0 < 1, its *stability margin*; an unstable one has the
*instability measure* R0 − 1 > 0.  Both are found as the paper does, by **dichotomy** over
the radius r, each step an exact count of the roots inside ``|ρ|`` < r (the unit-disc
inertia of p(r·w), :func:`scaled_disc_count`: integers, milliseconds at degree 40), so the
result is an exact rational bracket of R.

Continuous sense (polynomials and quasi-polynomials): the spectral abscissa max Re λ by
bisection on the line Re λ = σ — exact counts right of the line for a polynomial (the
inertia of p(λ + σ), :func:`shifted_right_count`), certified ones (the argument
principle) for a quasi-polynomial; for a stable system its negative is the stability
degree.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Literal

import numpy as np
import sympy as sp

from ..algebraic.criteria import is_matrix
from ..delay.roots import roots
from ..errors import InputError, PrecisionError, VariableError, shown
from ..exact.cauchy import inertia_of_coefficients
from ..exact.charpoly import charpoly_coefficients
from ..frequency.axis import has_exp
from ..frequency.hodograph import roots_right_of
from ..frequency.neutral import chain_abscissa, require_strongly_stable
from ..input.limits import MAX_MARGIN_DEGREE, check_magnitude, check_positive_real
from ..input.models import Polynomial, QuasiPolynomial, as_fraction
from ..input.parse import as_matrix, as_polynomial, as_quasi_polynomial
from ..numeric.argument import polyval_exact, shift_poly
from ..options import checked
from ..results import Rendered, Verdict, verdict_from_inertia
from .multipliers import Floquet, Monodromy, charpoly_fractions, perturbation

__all__ = ["Margin", "stability_margin"]


@dataclass(frozen=True, repr=False)
class Margin(Rendered):
    """Stability margin / instability measure (P12) or stability degree.

    Attributes
    ----------
    system : str
    sense : {"discrete", "continuous"}
    verdict : Verdict
        Discrete: every root inside ``|ρ|`` < 1; continuous: every root in Re λ < 0.
    radius : float or None
        Discrete: R = max ``|ρ|`` (the stability margin r0 when R < 1, else R0).
    instability_measure : float or None
        Discrete and unstable: R0 − 1.
    abscissa : float or None
        Continuous: max Re λ (the stability degree is its negative).
    bracket : (Fraction, Fraction)
        A certified enclosure of R (discrete) or of max Re λ (continuous), for the
        polynomial as given (a computed monodromy matrix: for the computed matrix).
    estimate : float
        The same quantity from floating-point eigenvalues or roots (the cross-check).
    input_error : float
        Error estimate of the input (multiplier perturbations of a computed monodromy
        matrix; 0 for exact input): the bracket is exact, the data may not be.
    counts : int
        Certified root counts made by the dichotomy.
    roots : tuple of complex
        Floating-point roots or multipliers, for drawing.
    chain : float or None
        A neutral equation: the line its rightmost chain of roots approaches (ln|b|/τ for
        one neutral delay, −ln min|z_k|/h over the roots of the difference polynomial for
        commensurate ones, the root of Σ|b_j|e^{−γτ_j} = 1 for rationally independent
        ones, :func:`~symstab.frequency.neutral.chain_abscissa`) — max Re λ is a
        supremum at least this; when the bracket reaches down to it, the supremum may be
        the line itself, approached by roots and not attained.  None also when that root
        only bounds the chains from above (groups of commensurate delays among
        incommensurate ones) and a root right of it is the abscissa.
    """

    system: str
    sense: Literal["discrete", "continuous"]
    verdict: Verdict
    radius: float | None
    instability_measure: float | None
    abscissa: float | None
    bracket: tuple[Fraction, Fraction]
    estimate: float
    input_error: float = 0.0
    counts: int = 0
    roots: tuple[complex, ...] = field(default=(), compare=False)
    chain: float | None = None

    def plot(self, ax=None):
        """The roots (floating point), the unit circle or imaginary axis, and the certified
        radius (circle) or abscissa (line)."""
        from ..render import plots

        return plots.margin(self, ax=ax)

    @property
    def degree(self) -> float | None:
        """The stability degree −max Re λ (continuous sense, stable systems)."""
        if self.abscissa is None or self.abscissa >= 0:
            return None
        return -self.abscissa

    def __repr__(self) -> str:
        value = self.radius if self.sense == "discrete" else self.abscissa
        return f"Margin({self.sense}, {self.verdict.name}, {value:.12g})"


def _fractions(coeffs) -> list[Fraction]:
    if len(coeffs) - 1 > MAX_MARGIN_DEGREE:
        raise InputError(f"a stability margin of degree {len(coeffs) - 1} is beyond the "
                         f"documented limit {MAX_MARGIN_DEGREE} (certified counts on circles "
                         "and lines of that degree take minutes); symstab.stability decides "
                         "the verdict exactly", value=len(coeffs) - 1)
    for c in coeffs:
        if not isinstance(c, sp.Rational | int | Fraction):
            raise InputError(f"the dichotomy needs rational coefficients, got {c}", value=c)
    return check_magnitude([as_fraction(c) for c in coeffs], "coefficient")


def _cayley(p: list[Fraction]) -> list[int]:
    """g(s) = (1 − s)^n p((1 + s)/(1 − s)) up to a positive factor, lowest degree first,
    in integers: Horner in u = 1 + s and v = 1 − s, h ← h·u + c_j v^(n−j) — O(n²)
    integer operations (each product by u or v is one pass)."""
    n = len(p) - 1
    lcm = 1
    for c in p:
        lcm = lcm * c.denominator // math.gcd(lcm, c.denominator)
    c = [int(x * lcm) for x in reversed(p)]  # c_j: the coefficient of ρ^j
    h = [c[n]]
    v = [1]  # v^(n − j), lowest degree first
    for j in range(n - 1, -1, -1):
        v = [a - b for a, b in zip(v + [0], [0] + v, strict=True)]  # · (1 − s)
        h = [a + b for a, b in zip(h + [0], [0] + h, strict=True)]  # · (1 + s)
        h = [a + c[j] * b for a, b in zip(h, v, strict=True)]
    while len(h) > 1 and h[-1] == 0:
        h.pop()
    return h


def disc_inertia(coeffs: list[Fraction]) -> tuple[int, int, int, bool]:
    """Exact root counts of a real polynomial (coefficients highest first) inside, on and
    outside the unit circle, and whether the roots on the circle are simple.

    The Cayley map ρ = (1 + s)/(1 − s) sends the unit disc to Re s < 0 and the circle to
    the imaginary axis: g(s) = (1 − s)^n p((1 + s)/(1 − s)) has the exact inertia of p
    with respect to the circle, except the roots at ρ = −1 (s = ∞), split off first.

    >>> disc_inertia([Fraction(1), Fraction(0), Fraction(1)])   # ρ² + 1
    (0, 2, 0, True)
    >>> disc_inertia([Fraction(1), Fraction(-3), Fraction(2)])  # roots 1 and 2
    (0, 1, 1, True)
    """

    p = [Fraction(c) for c in coeffs]
    minus_one = 0
    while len(p) > 1 and polyval_exact(p, Fraction(-1)) == 0:  # divide by (ρ + 1)
        q = [p[0]]
        for c in p[1:-1]:
            q.append(c - q[-1])
        p, minus_one = q, minus_one + 1
    n = len(p) - 1
    if n == 0:
        return 0, minus_one, 0, minus_one <= 1
    g = _cayley(p)
    inertia, simple = inertia_of_coefficients([sp.Integer(c) for c in reversed(g)])
    return inertia.left, inertia.imaginary + minus_one, inertia.right, \
        simple and minus_one <= 1


def discrete_verdict(coeffs: list[Fraction]) -> Verdict:
    """Exact verdict for a real polynomial read in the discrete sense (roots in ``|ρ|`` < 1),
    from :func:`disc_inertia`: roots on the circle make it marginal when simple, unstable
    when repeated.

    >>> discrete_verdict([Fraction(1), Fraction(0), Fraction(1)]).name   # ρ² + 1
    'MARGINALLY_STABLE'
    """
    _, on_circle, outside, simple = disc_inertia(coeffs)
    if outside:
        return Verdict.UNSTABLE
    if not on_circle:
        return Verdict.ASYMPTOTICALLY_STABLE
    return Verdict.MARGINALLY_STABLE if simple else Verdict.UNSTABLE


class _Counts:
    """A certified root count as a function of r (or σ); None where it cannot be
    certified (a root on, or within rounding of, that circle or line); calls counted."""

    def __init__(self, count) -> None:
        self.count, self.calls = count, 0

    def __call__(self, x: Fraction) -> int | None:
        self.calls += 1
        try:
            return self.count(x)
        except PrecisionError:
            return None


def _near(count: _Counts, lo: Fraction, hi: Fraction, tol: Fraction, settled,
          estimate: float | None) -> tuple[Fraction, Fraction]:
    """[lo, hi] shrunk around a floating-point estimate of the answer: the first of the
    relative widths tol/4, 1e-9, 1e-6, 1e-3 whose two ends have certified counts on the
    right sides.  Two counts instead of forty halvings when numpy's roots are good; the
    bracket is certified either way (an estimate that is off only costs two counts)."""
    if estimate is None or not np.isfinite(estimate):
        return lo, hi
    e = Fraction(float(estimate))
    scale = max(abs(e), Fraction(1, 10**6))
    for w in (tol / 4, Fraction(1, 10**9), Fraction(1, 10**6), Fraction(1, 10**3)):
        a, b = e - w * scale, e + w * scale
        if a <= lo or b >= hi:
            continue
        ka, kb = count(a), count(b)
        if ka is not None and kb is not None and settled(kb) and not settled(ka):
            return a, b
    return lo, hi


def _dichotomy(count: _Counts, lo: Fraction, hi: Fraction, tol: Fraction, settled,
               what: str, estimate: float | None = None,
               floor: Fraction | None = None) -> tuple[Fraction, Fraction]:
    """Halve [lo, hi] — ``settled(count(hi))`` holds, at lo it does not — to relative
    width ``tol``, starting near ``estimate`` when it is confirmed (:func:`_near`); a
    midpoint where the count cannot be certified is stepped aside once.  ``floor``: a
    certified lower bound of the answer (a neutral chain's line); where no count can be
    certified the bracket is [floor, hi], wider than ``tol`` but true."""
    lo, hi = _near(count, lo, hi, tol, settled, estimate)
    while hi - lo > tol * max(abs(hi), abs(lo), 1):
        mid = (lo + hi) / 2
        k = count(mid)
        if k is None:
            mid = lo + (hi - lo) * Fraction(5, 8)
            k = count(mid)
            if k is None:
                if floor is not None:
                    return floor, hi
                raise PrecisionError(f"roots within rounding of {what} = {float(mid):.17g}")
        if settled(k):
            hi = mid
        else:
            lo = mid
    return lo, hi


def square_free(coeffs: list[Fraction]) -> list[Fraction]:
    """The square-free part of an exact polynomial (highest degree first): the same
    distinct roots, each simple.

    >>> square_free([Fraction(1), Fraction(4), Fraction(4)])   # (ρ + 2)²
    [Fraction(1, 1), Fraction(2, 1)]
    """
    x = sp.Dummy("x")
    p = sp.Poly([sp.Rational(c.numerator, c.denominator) for c in coeffs], x, domain=sp.QQ)
    return [as_fraction(c) for c in p.sqf_part().monic().all_coeffs()]


def scaled_disc_count(coeffs: list[Fraction], r: Fraction) -> int | None:
    """Exact count of the roots with ``|ρ|`` < r (coefficients highest degree first): the
    unit-disc inertia (:func:`disc_inertia`) of p(r·w), whose roots are those of p divided
    by r; None when a root lies on ``|ρ|`` = r.

    >>> scaled_disc_count([Fraction(1), Fraction(-3), Fraction(2)], Fraction(3, 2))
    1
    """
    n = len(coeffs) - 1
    inside, on, _, _ = disc_inertia([c * r ** (n - k) for k, c in enumerate(coeffs)])
    return None if on else inside


def shifted_right_count(coeffs: list[Fraction], sigma: Fraction) -> int | None:
    """Exact count of the roots with Re λ > σ (coefficients highest degree first): the
    inertia of the Taylor-shifted p(λ + σ); None when a root lies on Re λ = σ.

    >>> shifted_right_count([Fraction(1), Fraction(3), Fraction(2)], Fraction(-3, 2))
    1
    """
    inertia, _ = inertia_of_coefficients([sp.Rational(c.numerator, c.denominator)
                                          for c in shift_poly(coeffs, sigma)])
    return None if inertia.imaginary else inertia.right


def _discrete(coeffs: list[Fraction], tol: Fraction, use_flint, estimate=None) -> tuple[
        Fraction, Fraction, Verdict, int]:
    """Bracket of max ``|root|`` by dichotomy on certified disc counts; and the verdict."""
    while coeffs and coeffs[-1] == 0:  # roots at 0 are inside every disc
        coeffs = coeffs[:-1]
    n = len(coeffs) - 1
    if n <= 0:
        return Fraction(0), Fraction(0), Verdict.ASYMPTOTICALLY_STABLE, 0
    verdict = discrete_verdict(coeffs)
    _, on_circle, outside, _ = disc_inertia(coeffs)
    if on_circle and not outside:  # the largest modulus is exactly 1: no dichotomy
        return Fraction(1), Fraction(1), verdict, 0
    # the dichotomy on the square-free part: the same moduli, and no multiple root for
    # the certified counts to resolve near the bracket ((s + 2)^5 never settled)
    coeffs = square_free(coeffs)
    n = len(coeffs) - 1
    # exact counts on circles: the unit-disc inertia of p(r·w) (a Schur-type count in
    # integers, milliseconds at degree 40), not the argument principle on |ρ| = r
    inside = _Counts(lambda r: scaled_disc_count(coeffs, r))
    hi = 1 + max(abs(c / coeffs[0]) for c in coeffs[1:])  # Cauchy's bound: every |root| < hi
    lo, hi = _dichotomy(inside, Fraction(0), hi, tol, lambda k: k == n, "|ρ|", estimate)
    return lo, hi, verdict, inside.calls


def chain_floor(q: QuasiPolynomial) -> Fraction | None:
    """A rational lower bound (within 2^-60 relative) of the line a neutral equation's
    rightmost chain of roots approaches (ln|b|/τ for one top-degree delayed term
    b·λⁿe^{−λτ}; :func:`~symstab.frequency.neutral.chain_abscissa`): the spectral
    abscissa is at least this.  None when the line only bounds the chains from above.

    >>> from symstab.input.parse import as_quasi_polynomial
    >>> float(chain_floor(as_quasi_polynomial("s + 3 + 0.5 s exp(-s)", neutral=True)))
    -0.6931471805599453
    """
    line = chain_abscissa(q)
    return line.bounds()[0] if line.supremum else None


def _above_bound(right: _Counts, line) -> Fraction:
    """A line Re λ = σ just right of γ*, which bounds the chains of a neutral equation
    from above but is not proved their supremum, with a finite root right of σ: the
    dichotomy's lower end (then the abscissa is that root's real part, attained)."""
    _, top = line.bounds()
    for w in (Fraction(1, 2**40), Fraction(1, 2**20), Fraction(1, 2**10), Fraction(1, 16)):
        sigma = top + w * max(1, abs(top))
        k = right(sigma)
        if k is None:
            continue
        if k:
            return sigma
        break
    raise InputError(f"no root lies right of Re lambda = {float(top):.12g}, the root of "
                     "sum |b_j| exp(-gamma tau_j) = 1 that bounds the neutral chains from "
                     "above; the neutral delays are neither commensurate nor proved "
                     "rationally independent, so the chains' supremum, the spectral "
                     "abscissa, is not computed here", value=float(top))


def _continuous(q: QuasiPolynomial, tol: Fraction, use_flint, estimate=None) -> tuple[
        Fraction, Fraction, Verdict, int]:

    floor = lo = None
    if not q.delays:  # a polynomial: exact counts right of a line (the shifted inertia)
        poly = [as_fraction(c) for c in q.terms[0][1]]
        right = _Counts(lambda s: shifted_right_count(poly, s))
    elif q.difference_operator:  # neutral: the chains' line bounds the abscissa
        # from below; near it the cut-off grows without bound, so a count there may not
        # be certifiable (a PrecisionError): the bracket stops there
        floor = chain_floor(q)
        right = _Counts(lambda s: roots_right_of(q, s, use_flint=use_flint))
        if floor is None:
            lo = _above_bound(right, chain_abscissa(q))
    else:
        right = _Counts(lambda s: roots_right_of(q, s, use_flint=use_flint))
    at_zero = right(Fraction(0))
    hi = Fraction(1)
    while (k := right(hi)) != 0:
        if k is None:
            hi += Fraction(1, 7)
            continue
        hi *= 2
        if hi > 2**40:
            raise PrecisionError("no line Re λ = σ with every root to its left was found")
    if lo is None:  # else a certified count with a root right of it (_above_bound)
        lo = Fraction(-1)
        while (k := right(lo)) in (0, None):
            lo = lo * 2 if k == 0 else lo - Fraction(1, 7)
            if lo < -(2**20):
                raise PrecisionError("no root found right of Re λ = −2^20")
    if floor is not None:
        lo = max(lo, floor)
    lo, hi = _dichotomy(right, lo, hi, tol, lambda k: k == 0, "Re λ", estimate, floor)
    if at_zero == 0 and hi <= 0:
        verdict = Verdict.ASYMPTOTICALLY_STABLE
    elif at_zero:
        verdict = Verdict.UNSTABLE
    elif not q.delays:  # a polynomial with a root on the axis: exact inertia decides

        verdict = verdict_from_inertia(*inertia_of_coefficients(list(q.terms[0][1])))
    else:
        raise PrecisionError("a root lies on the imaginary axis: the abscissa is 0; the "
                             "verdict needs its multiplicity", value=0)
    return lo, hi, verdict, right.calls


@checked
def stability_margin(system: object, var: str | sp.Symbol | None = None, *,
                     sense: Literal["discrete", "continuous"] | None = None,
                     tol: float = 1e-12, at: Mapping | None = None,
                     use_flint: bool | None = None) -> Margin:
    """Stability margin r0 or instability measure R0 − 1 by dichotomy (P12); with
    ``sense="continuous"`` the spectral abscissa (stability degree) instead.

    Parameters
    ----------
    system : Floquet, Monodromy, matrix, polynomial or quasi-polynomial
        A :class:`~symstab.Floquet` result or :class:`~symstab.Monodromy`
        (their multipliers), a numeric matrix (its eigenvalues), a polynomial (string,
        sympy expression, :class:`Polynomial`) or a quasi-polynomial.
    var : str or sympy.Symbol, optional
        The variable of a polynomial given as text.
    sense : {"discrete", "continuous"}, optional
        Default: discrete (roots read as multipliers, the unit circle as the boundary),
        except for quasi-polynomials, which only have the continuous sense.
    tol : float
        Relative width of the final certified bracket.
    at : mapping, optional
        Parameter values.
    use_flint : bool, optional
        Force or forbid python-flint balls.

    Returns
    -------
    Margin

    Examples
    --------
    >>> m = stability_margin("z^2 - z/2 + 1/16")          # double root 1/4
    >>> m.verdict.name, round(m.radius, 10)
    ('ASYMPTOTICALLY_STABLE', 0.25)
    >>> round(stability_margin("z^2 - 3z + 2").instability_measure, 10)
    1.0
    >>> round(stability_margin("s^2 + 3s + 2", sense="continuous").degree, 10)
    1.0
    """

    tolf = Fraction(check_positive_real(tol, "tol", 0.5))
    if tolf < Fraction(1, 10**50):
        raise InputError(f"tol must be at least 1e-50 (the documented limit: each halving is "
                         f"a certified count), got {shown(tol)}", value=tol)
    if isinstance(system, Floquet | Monodromy):

        M = system.monodromy if isinstance(system, Floquet) else system
        if sense == "continuous":
            raise InputError("a monodromy matrix has multipliers: only the discrete sense")
        coeffs = charpoly_fractions(M.matrix if M.mp is None else M.mp)
        if isinstance(system, Floquet):  # its multipliers and estimates are already there
            rho, delta = np.array(system.multipliers), np.array(system.errors)
        else:
            rho, delta = perturbation(M.matrix, M.error)
        description = f"monodromy matrix of {M.system.description}"
        m = _discrete_margin(coeffs, description, rho, float(np.max(delta)), tolf, use_flint)
        if isinstance(system, Floquet) and m.verdict is not system.verdict:
            # the computed matrix is exact for the bracket; the verdict allows for its error
            m = replace(m, verdict=system.verdict, instability_measure=(
                m.radius - 1 if system.verdict is Verdict.UNSTABLE else None))
        return m

    if is_matrix(system):
        A, _ = as_matrix(system)
        A, _ = (A.xreplace({sp.Symbol(str(k)): v for k, v in at.items()}), True) if at else (
            A, False)
        if A.free_symbols:
            raise VariableError(f"the matrix has parameters {sorted(map(str, A.free_symbols))}:"
                                " give their values with at=", value=A)

        coeffs = _fractions(charpoly_coefficients(A)[0])
        lam = np.linalg.eigvals(np.array(A.tolist(), dtype=float))
        if sense == "continuous":
            q = as_quasi_polynomial(sp.Poly([sp.Rational(c.numerator, c.denominator)
                                             for c in coeffs], sp.Symbol("lambda")).as_expr())
            return _continuous_margin(q, "det(A − λE)", lam, tolf, use_flint)
        return _discrete_margin(coeffs, "eigenvalues of the matrix", lam, 0.0, tolf,
                                use_flint)
    if isinstance(system, QuasiPolynomial) or (
            isinstance(system, str | sp.Expr) and has_exp(system)):
        q = system if isinstance(system, QuasiPolynomial) else as_quasi_polynomial(
            system, var, at=at, neutral=True, constants=True)
        if not q.is_numeric:
            names = sorted({str(x) for t, cs in q.terms
                            for x in sp.sympify(t).free_symbols.union(
                                *(c.free_symbols for c in cs))})
            raise VariableError(f"the quasi-polynomial has parameters {', '.join(names)}: "
                                "give their values with at=", value=q)
        require_strongly_stable(q)
        if sense == "discrete":
            raise InputError("a quasi-polynomial has infinitely many roots: only the "
                             "continuous sense (sense='continuous')")
        if not q.delays:  # the delayed terms vanish: still a continuous-time equation
            system, sense = q.delay_free(), "continuous"
        else:

            try:  # the cross-check and the drawing: verified rightmost roots
                lam = np.array([complex(z) for z in roots(q, count=8, dps=15).roots])
            except Exception:  # noqa: BLE001 - the cross-check is optional
                lam = np.array([])
            return _continuous_margin(q, str(q), lam, tolf, use_flint)
    p = system if isinstance(system, Polynomial) else as_polynomial(system, var, at=at)
    if p.params:
        raise VariableError(f"the polynomial has parameters {', '.join(map(str, p.params))}:"
                            " give their values with at=", value=p)
    coeffs = _fractions(p.coeffs)
    lam = np.roots([float(c) for c in coeffs])
    if sense == "continuous":
        q = as_quasi_polynomial(sp.Poly(p.coeffs, p.var).as_expr(), p.var)
        return _continuous_margin(q, str(p), lam, tolf, use_flint)
    return _discrete_margin(coeffs, str(p), lam, 0.0, tolf, use_flint)


def _discrete_margin(coeffs, description, roots, input_error, tol, use_flint) -> Margin:
    estimate = float(np.max(np.abs(roots))) if len(roots) else None
    lo, hi, verdict, counts = _discrete(coeffs, tol, use_flint, estimate)
    R = float((lo + hi) / 2)
    measure = R - 1 if verdict is Verdict.UNSTABLE else None
    estimate = float(np.max(np.abs(roots))) if len(roots) else 0.0
    return Margin(description, "discrete", verdict, R, measure, None, (lo, hi), estimate,
                  input_error, counts, tuple(complex(z) for z in roots))


def _continuous_margin(q, description, roots, tol, use_flint) -> Margin:
    guess = float(np.max(np.real(roots))) if len(roots) else None
    lo, hi, verdict, counts = _continuous(q, tol, use_flint, guess)
    estimate = float(np.max(np.real(roots))) if len(roots) else float("nan")
    floor = chain_floor(q) if q.difference_operator else None
    chain = float(floor) if floor is not None else None
    return Margin(description, "continuous", verdict, None, None, float((lo + hi) / 2),
                  (lo, hi), estimate, 0.0, counts, tuple(complex(z) for z in roots), chain)


