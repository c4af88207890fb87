r"""Neutral equations: the difference operator, and what the certified counts need of it.

f(λ) = P0(λ) + Σ_j P_j(λ) e^{−λτ_j} with deg P_j = deg P0 = n for some j is neutral: its
roots approach those of the difference operator D(λ) = 1 + Σ_j b_j e^{−λτ_j}
(b_j = q_j,n/p_n) as \|λ\| grows.  Two conditions keep the roots' chains left of the axis
at a positive distance, and each gives the certified count its cut-off:

* Hale's **strong stability** Σ_j \|b_j\| < 1 — it holds whatever the delays are (what a
  plane of two independent delays needs): Σ_j \|P_j\| < \|P0\| on all of \|λ\| ≥ Ω
  (:func:`neutral_cut`);
* for **commensurate** delays τ_j = k_j h at their given ratios, the difference
  polynomial D(z) = 1 + Σ_j b_j z^{k_j} (z = e^{−λh}) with every root outside the
  closed unit disc, decided exactly (:func:`difference_polynomial`,
  :func:`~symstab.exact.circle.circle_inertia`): then \|D\| ≥ m > 0 on Re λ ≥ 0, and
  f = P0·D·(1 + e) with \|e\| < 1 past a cut-off (:func:`schur_cut`); the count adds the
  branch of arg D that is continuous on the disc.  This is stability at the given
  ratios, not strong stability: a small change of the delays' ratio can move a chain
  right (Hale & Verduyn Lunel 1993, §9.6), and the results say so.

The chains approach the lines Re λ = −ln\|z_k\|/h, z_k the roots of D
(:func:`chain_line`: ln\|b\|/τ for one delay).  For delays that are **rationally
independent** (τ_1/τ_2 irrational, …) the phases ωτ_j fill the torus (Kronecker), so the
real parts of D's roots are dense in the γ where the moduli 1, \|b_j\|e^{−γτ_j} close a
polygon (Henry 1974; Avellar and Hale 1980): their supremum is the root γ* of
Σ_j \|b_j\|e^{−γτ_j} = 1, which is always an upper bound of the chains
(:func:`chain_abscissa`).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy as sp
from sympy.polys.numberfields import primitive_element, to_number_field

from ..errors import InputError, PrecisionError
from ..exact.circle import circle_inertia
from ..input.difference import DifferencePolynomial, difference_polynomial
from ..input.limits import MAX_CHAIN_DEGREE
from ..input.models import Polynomial, QuasiPolynomial, as_fraction
from ..numeric.argument import shift_poly
from ..numeric.intervals import (
    backend,
    ball_of,
    ball_sign,
    exp_upper,
    product_upper,
    sqrt_lower,
)

__all__ = ["neutral_cut", "is_neutral", "require_strongly_stable", "chain_line",
           "chain_abscissa", "ChainLine", "rationally_independent",
           "difference_polynomial", "DifferencePolynomial", "SchurBound", "schur_cut",
           "chain_right_of_axis", "difference_minimum"]

_Z = sp.Symbol("z")


def _disc_counts(coeffs: list[Fraction]):
    """Exact (inside, on, outside) of the unit circle for a polynomial with D(0) = 1."""
    p = list(coeffs)
    while p[0] == 0:
        p.pop(0)
    counts, _ = circle_inertia(Polynomial(tuple(sp.Rational(c) for c in p), _Z))
    return counts


def _disc_minimum(coeffs: list[Fraction]) -> Fraction:
    r"""A rational m > 0 with \|D(z)\| ≥ m on \|z\| ≤ 1, for D with every root outside the
    closed disc (the minimum of \|D\| on the disc is on the circle): r with
    z^K(\|D\|² − r) = D(z)·z^K D(1/z) − r z^K free of roots on the circle (exact count) and
    D(1)² > r, then m = a lower bound of √r."""
    K = len(coeffs) - 1
    theta = np.linspace(0, 2 * np.pi, 64 * K + 257)
    values = np.abs(np.polyval([float(c) for c in coeffs], np.exp(1j * theta))) ** 2
    r = Fraction(float(values.min()) / 2).limit_denominator(2**40) or Fraction(1, 2**60)
    D1 = sum(coeffs)
    rev = list(reversed(coeffs))
    prod = [Fraction(0)] * (2 * K + 1)
    for i, a in enumerate(coeffs):
        for j, b in enumerate(rev):
            prod[i + j] += a * b
    for _ in range(60):
        H = list(prod)
        H[K] -= r
        if D1 * D1 > r and _disc_counts(H).on == 0:
            return sqrt_lower(r)
        r /= 16
    raise PrecisionError("no lower bound of the difference polynomial on the unit circle "
                         "was found (a root too near the circle)", value=coeffs)


def difference_minimum(ops) -> Fraction:
    r"""A rational m > 0 with \|1 + Σ_j b_j e^{−iωτ_j}\| ≥ m for every real ω (and on all of
    Re λ ≥ 0) for rational b_j: 1 − Σ_j\|b_j\| when that is positive (strong stability),
    else the bound of the stable commensurate difference polynomial; ValueError when
    neither holds.

    >>> difference_minimum([(Fraction(1), Fraction(1, 2))])
    Fraction(1, 2)
    """
    if not ops:
        return Fraction(1)
    total = Fraction(0)
    with backend(64) as B:  # an upper bound of Σ|b_j| (exact for rationals)
        for _, b in ops:
            lo, hi = (b, b) if isinstance(b, Fraction) else B.exact_bounds(B.constant(b))
            total += max(abs(lo), abs(hi))
    if total < 1:
        return 1 - total
    dp = difference_polynomial(ops)
    if dp is None:
        raise ValueError("the difference operator is not strongly stable")
    counts = _disc_counts(list(dp.coeffs))
    if counts.inside or counts.on:
        raise ValueError("the difference polynomial has a root in the closed unit disc")
    return _disc_minimum(list(dp.coeffs))


@dataclass(frozen=True)
class SchurBound:
    r"""The cut-off of a neutral equation with a stable commensurate difference
    polynomial: f = P0·D·(1 + e) with \|e\| < 1 on Re λ ≥ σ, \|λ − σ\| ≥ ``omega``; ``terms``
    is D as a quasi-polynomial (((1,), 0), ((b_j,), τ_j), …) and ``minimum`` the lower
    bound of \|D\| used."""

    omega: Fraction
    terms: tuple
    minimum: Fraction


def schur_cut(P0: list[Fraction], delayed: list[tuple[list[Fraction], object]],
              sigma: Fraction = Fraction(0)) -> SchurBound | None:
    r"""The cut-off of :class:`SchurBound` when the neutral terms' delays are commensurate
    and D(z) has no root in \|z\| ≤ ρ, ρ ≥ e^{−σh} a rational bound; None otherwise."""
    n = len(P0) - 1
    lead = P0[0]
    ops = [(t, p[0] / lead) for p, t in delayed if len(p) == len(P0) and p[0] != 0]
    dp = difference_polynomial(ops)
    if dp is None:
        return None
    h = as_fraction(dp.h) if dp.h.is_Rational else dp.h
    rho = exp_upper(product_upper(-sigma, h)) if sigma else Fraction(1)
    D = dp.scaled(rho)
    counts = _disc_counts(D)
    if counts.inside or counts.on:
        return None
    m = _disc_minimum(D)
    P0s = shift_poly(P0, sigma) if sigma else list(P0)
    ratio = {t: b for t, b in ops}
    bound = [Fraction(0)] * n  # Σ_j e^{−στ_j}|P_j − b_j P0| (degree < n), lowest first
    for p, t in delayed:
        ps = shift_poly(p, sigma) if sigma else list(p)
        ps = [Fraction(0)] * (len(P0s) - len(ps)) + list(ps)
        b = ratio.get(t, Fraction(0)) if len(p) == len(P0) else Fraction(0)
        rest = [x - b * y for x, y in zip(ps, P0s, strict=True)]
        assert rest[0] == 0
        weight = exp_upper(product_upper(-sigma, t)) if sigma else Fraction(1)
        for k, x in enumerate(reversed(rest[1:])):
            bound[k] += weight * abs(x)
    c = [abs(x) for x in reversed(P0s)]
    W = Fraction(1)
    while m * (c[n] * W**n - sum(c[k] * W**k for k in range(n))) <= \
            sum(x * W**k for k, x in enumerate(bound)):
        W *= 2
    terms = (([Fraction(1)], Fraction(0)), *(([b], t) for t, b in ops))
    return SchurBound(W, terms, m)


def neutral_cut(P0: list[Fraction], delayed: list[list[Fraction]]) -> Fraction:
    r"""A rational Ω ≥ 1 with Σ_j \|P_j(λ)\| < \|P0(λ)\| for **every** \|λ\| ≥ Ω (not only on the
    axis): \|p_n\|Ω^n − Σ_{k<n}\|p_k\|Ω^k − Σ_j Σ_k \|q_jk\|Ω^k > 0, increasing past Ω when
    Σ_j \|q_jn\| < \|p_n\| (a neutral equation's strongly stable difference operator)."""
    n = len(P0) - 1
    c = [abs(x) for x in reversed(P0)]
    lead = c[n]
    bound = [Fraction(0)] * (n + 1)
    for k in range(n):
        bound[k] += c[k]
    for p in delayed:
        for k, x in enumerate(reversed(p)):
            bound[k] += abs(x)
    if bound[n] >= lead:
        raise ValueError("the difference operator is not strongly stable")
    W = Fraction(1)
    while lead * W**n <= sum(b * W**k for k, b in enumerate(bound)):
        W *= 2
    return W


def is_neutral(P0, delayed) -> bool:
    """Whether a delayed term has the top degree (a neutral equation)."""
    return any(len(p) == len(P0) and p[0] != 0 for p, _ in delayed)


def require_strongly_stable(q: QuasiPolynomial, independent: bool = False) -> None:
    r"""Refuse a neutral equation whose difference operator 1 + Σ_j b_j e^{−λτ_j}
    (b_j = q_j,n/p_n) lets the roots' chains reach the axis, with the reason and — when a
    chain lies right of it — the verdict (unstable).  Passes a retarded equation, Hale's
    strong stability Σ_j \|b_j\| < 1, and (unless the delays vary ``independent``-ly, as in
    a plane of two delays) commensurate delays whose difference polynomial has every root
    outside the closed unit disc."""
    ops = q.difference_operator
    if not ops:
        return
    if any(sp.sympify(b).free_symbols for _, b in ops):
        raise InputError(f"the neutral coefficient(s) {', '.join(str(b) for _, b in ops)} "
                         "depend on parameters: give them values with at=, or keep the "
                         "top-degree delayed coefficient a number", value=q)
    with backend(64) as B:
        lo = hi = Fraction(0)
        for _, b in ops:
            a, c = B.exact_bounds(B.constant(b)) if not b.is_Rational else (as_fraction(b),) * 2
            lo += min(abs(a), abs(c)) if a * c > 0 else Fraction(0)
            hi += max(abs(a), abs(c))
    if hi < 1:
        return
    total = float(hi)
    dp = difference_polynomial(ops) if len(ops) > 1 and not independent else None
    if dp is not None:
        counts = _disc_counts(list(dp.coeffs))
        D = dp.text(q.var)
        if not counts.inside and not counts.on:
            return
        if counts.inside:
            raise InputError(f"the difference polynomial {D} of this neutral equation has "
                             f"{counts.inside} root(s) z inside the unit circle: a chain of "
                             "infinitely many roots approaches Re lambda = -ln|z|/h > 0, so "
                             "the equation is unstable at these delays", value=q)
        raise InputError(f"the difference polynomial {D} of this neutral equation has a "
                         "root on the unit circle: a chain of roots approaches the "
                         "imaginary axis, so no delay gives exponential stability", value=q)
    if len(ops) > 1 and not independent and lo > 1 and chain_abscissa(q).supremum:
        raise InputError(f"the difference operator of this neutral equation has "
                         f"rationally independent delays and sum |b_j| = {total:g} > 1: its "
                         "root chains fill the strip up to Re lambda = gamma* > 0, the root of "
                         "sum |b_j| exp(-gamma tau_j) = 1, so the equation is unstable "
                         "(stability() returns the verdict)", value=q)
    if lo <= 1 <= hi and lo != hi:
        raise PrecisionError("whether the difference operator is strongly stable "
                             "(sum |b_j| < 1) is not certain", value=q)
    if len(ops) == 1 and lo > 1:
        raise InputError(f"the difference operator of this neutral equation is unstable "
                         f"(|b| = |q_n/p_n| = {total:g} > 1): for every delay a chain of "
                         "infinitely many roots lies right of the imaginary axis, so the "
                         "equation is unstable (stability() returns the verdict)", value=q)
    fill = len(ops) > 1 and not independent and lo == hi and chain_abscissa(q).supremum
    why = ("the delays vary independently here, so the chains must stay left for every "
           "ratio of them (Hale's strong stability)" if independent and len(ops) > 1 else
           "the delays are rationally independent, so at sum |b_j| = 1 the chains approach "
           "the axis and no delay gives exponential stability" if fill else
           "the delays' ratios are irrational, and neither commensurate nor proved "
           "independent, or the difference polynomial is out of reach"
           if len(ops) > 1 else "at |b| = 1 the chains approach the axis, so no delay gives "
           "exponential stability")
    raise InputError(f"the difference operator of this neutral equation is not strongly "
                     f"stable (sum |b_j| = sum |q_j,n/p_n| = {total:g} >= 1): its roots "
                     f"may accumulate at or right of the imaginary axis ({why}); the "
                     "certified count needs sum |b_j| < 1", value=q)


def chain_right_of_axis(q: QuasiPolynomial) -> bool:
    r"""Whether a chain of infinitely many roots of a numeric neutral equation certainly
    lies right of the imaginary axis: one delay with \|b\| > 1, or commensurate delays whose
    difference polynomial has a root inside the unit circle (then the equation is
    unstable, and no certified count is needed to say so).

    >>> from symstab.input.parse import as_quasi_polynomial
    >>> chain_right_of_axis(as_quasi_polynomial("s + 1 + 2 s exp(-s)", "s", neutral=True))
    True
    """
    ops = q.difference_operator
    if not ops or any(sp.sympify(b).free_symbols for _, b in ops):
        return False
    if len(ops) == 1:
        return ball_sign(sp.Abs(sp.sympify(ops[0][1])) - 1) == 1
    dp = difference_polynomial(ops)
    if dp is not None:
        return _disc_counts(list(dp.coeffs)).inside > 0
    line = chain_abscissa(q)  # independent delays: the chains fill up to γ* > 0
    return line.supremum and ball_sign(-line.excess(sp.Integer(0)), 64, 1024) == 1


def chain_line(q: QuasiPolynomial) -> sp.Expr | None:
    r"""The line Re λ that the rightmost chain of roots of a neutral equation approaches
    (exact); None for a retarded equation.  One top-degree delayed term b·p_n·λⁿe^{−λτ}:
    ln\|b\|/τ.  Commensurate ones τ_j = k_j h: −ln(min_k \|z_k\|)/h over the roots z_k of the
    difference polynomial, min \|z_k\|² the least positive root of
    Res_z(D(z), z^K D(y/z)) (its roots are the products z_i z_j, none of modulus below
    min \|z_k\|², and \|z_k\|² among them).

    >>> from symstab.input.parse import as_quasi_polynomial
    >>> chain_line(as_quasi_polynomial("s + 1 + (1/2) s exp(-s)", "s", neutral=True))
    -log(2)
    """
    ops = q.difference_operator
    if not ops:
        return None
    if len(ops) == 1:
        (tau, b), = ops
        return sp.log(sp.Abs(b)) / tau
    dp = difference_polynomial(ops)
    if dp is None or len(dp.coeffs) - 1 > MAX_CHAIN_DEGREE:
        raise InputError("several delayed terms of the top degree whose delays' ratios are "
                         "irrational (or whose difference polynomial passes degree "
                         f"{MAX_CHAIN_DEGREE}): the abscissa of their root chains is not "
                         "computed here", value=q)
    y = sp.Symbol("y")
    K = len(dp.coeffs) - 1
    D = sp.Poly([sp.Rational(c) for c in dp.coeffs], _Z)
    E = sp.Poly(sum(sp.Rational(c) * y ** (K - i) * _Z ** i for i, c in enumerate(dp.coeffs)),
                _Z, y)
    R = sp.Poly(sp.resultant(D, E, _Z), y).sqf_part()
    r2 = sp.CRootOf(R, R.count_roots(None, 0))
    return -sp.log(r2) / (2 * dp.h)


_MAX_INDEPENDENT = 6  # delays whose rational independence is decided (number fields)


def rationally_independent(numbers) -> bool | None:
    r"""Whether positive exact numbers are linearly independent over ℚ, when that can be
    proved: their ratios to the first algebraic — the rank of their coordinates in one
    number field (sympy's primitive element); two numbers with a ratio sympy knows to be
    transcendental (π, e^{1/3}) — independent; None when neither applies (e/π: open).

    >>> rationally_independent([1, sp.sqrt(2), sp.sqrt(3)])
    True
    >>> rationally_independent([1, sp.sqrt(2), 1 + sp.sqrt(2)]), rationally_independent([1, sp.pi])
    (False, True)
    """
    gens = [sp.sympify(g) for g in numbers]
    if len(gens) <= 1:
        return True
    ratios = [g / gens[0] for g in gens]
    if any(r.is_Rational for r in ratios[1:]):
        return False
    if all(r.is_algebraic for r in ratios):
        if len(gens) > _MAX_INDEPENDENT:
            return None
        x = sp.Dummy("x")
        try:
            minimal, weights = primitive_element(ratios, x)
            theta = sp.Add(*[c * r for c, r in zip(weights, ratios, strict=True)])
            d = sp.degree(minimal, x)
            rows = [list(to_number_field(r, theta).coeffs()) for r in ratios]
        except (NotImplementedError, ValueError, sp.polys.polyerrors.PolynomialError):
            return None
        M = sp.Matrix([[0] * (d - len(row)) + row for row in rows])
        return M.rank() == len(gens)
    if len(gens) == 2 and ratios[1].is_transcendental:
        return True
    return None


@dataclass(frozen=True)
class ChainLine:
    r"""The line Re λ = γ that a neutral equation's rightmost chain of roots approaches.

    ``value`` is γ in closed form (one neutral delay: ln\|b\|/τ; commensurate ones:
    :func:`chain_line`); otherwise γ is the root γ* of Σ_j \|b_j\|e^{−γτ_j} = 1, with
    ``moduli`` = ((τ_j, \|b_j\|), …) — right of it \|D\| ≥ 1 − Σ_j\|b_j\|e^{−στ_j} > 0, so γ*
    bounds the chains from above, and for rationally independent delays (one term of
    each) it is their supremum.  ``supremum``: γ is the chains' supremum (False: only an
    upper bound — commensurate groups of incommensurate delays, or independence not
    proved).
    """

    value: sp.Expr | None
    moduli: tuple = ()
    supremum: bool = True

    def excess(self, sigma: sp.Expr) -> sp.Expr:
        r"""An exact expression with the sign of σ − γ (for γ*: 1 − Σ_j\|b_j\|e^{−στ_j},
        decreasing in γ)."""
        if self.value is not None:
            return sigma - self.value
        return 1 - sp.Add(*[m * sp.exp(-sigma * t) for t, m in self.moduli])

    def side(self, sigma: Fraction) -> int:
        """The sign of σ − γ, decided by balls; a PrecisionError within rounding."""
        s = ball_sign(self.excess(sp.Rational(sigma.numerator, sigma.denominator)), 64, 1024)
        if s is None:
            raise PrecisionError(f"Re lambda = {float(sigma):g} is within rounding of the "
                                 "neutral chains' line", value=float(sigma))
        return s

    def bounds(self) -> tuple[Fraction, Fraction]:
        """Rational lo < γ < hi, within about 2^-60 relative."""
        return self._enclosure

    @functools.cached_property
    def _enclosure(self) -> tuple[Fraction, Fraction]:
        if self.value is not None:
            with backend(128) as B:
                return B.exact_bounds(ball_of(B, self.value))
        taus = [float(t) for t, _ in self.moduli]
        ms = [float(m) for _, m in self.moduli]

        def g(x):
            return sum(m * np.exp(-x * t) for t, m in zip(taus, ms, strict=True)) - 1

        lo, hi = -1.0, 1.0
        while g(lo) < 0:
            lo *= 2
        while g(hi) > 0:
            hi *= 2
        for _ in range(200):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if g(mid) > 0 else (lo, mid)
        w = Fraction(2) ** -50 * max(1, abs(Fraction(lo)))
        a, b = Fraction(lo) - w, Fraction(hi) + w
        while self.side(a) >= 0:
            a -= 1024 * w
        while self.side(b) <= 0:
            b += 1024 * w
        return a, b

    def __float__(self) -> float:
        lo, hi = self.bounds()
        return float((lo + hi) / 2)


@functools.lru_cache(maxsize=64)  # every certified count of a margin asks it again
def chain_abscissa(q: QuasiPolynomial) -> ChainLine | None:
    r"""The chains' line of a numeric neutral equation (:class:`ChainLine`); None for a
    retarded one.  Closed forms where :func:`chain_line` has one; for delays that are not
    commensurate (or coefficients b_j that are not rational) the root γ* of
    Σ_j \|b_j\|e^{−γτ_j} = 1, the supremum when the neutral delays are rationally
    independent (:func:`rationally_independent`).

    >>> from symstab.input.parse import as_quasi_polynomial
    >>> q = as_quasi_polynomial("s + 1 + s exp(-s)/2 + s exp(-pi s)/4", neutral=True,
    ...                         constants=True)
    >>> line = chain_abscissa(q)
    >>> line.supremum, round(float(line), 12)      # e^{-γ}/2 + e^{-πγ}/4 = 1
    (True, -0.159983303761)
    """
    ops = q.difference_operator
    if not ops:
        return None
    if len(ops) == 1 or difference_polynomial(ops) is not None:
        return ChainLine(chain_line(q))
    classes: list[list] = []
    for t, b in ops:
        for c in classes:
            if (t / c[0][0]).is_Rational:
                c.append((t, b))
                break
        else:
            classes.append([(t, b)])
    single = all(len(c) == 1 for c in classes)
    independent = single and rationally_independent([c[0][0] for c in classes]) is True
    return ChainLine(None, tuple((t, sp.Abs(b)) for t, b in ops), independent)
