"""Real exponential polynomials on the frequency axis, and their certified real roots.

    g(ω) = Σ_d R_d(ω) cos(dω) + S_d(ω) sin(dω),   d ≥ 0 rational, R_d, S_d ∈ ℚ[ω].

They are what the real and imaginary parts of products of quasi-polynomials on the axis
become: with A(iω) = Σ_j A_j(iω) e^{−iωτ_j} and B likewise, A(iω)·conj B(iω) is a sum of
terms e^{−iω(τ_j − σ_k)} whose real and imaginary parts have this form (:func:`product`),
and so is every derivative (:meth:`TrigPolynomial.derivative`).

Exactness where it exists: at a rational ω ≠ 0 the numbers e^{±iωd} (distinct d) are
linearly independent over the algebraic numbers (Lindemann–Weierstrass), so g(ω) = 0 at
an algebraic ω ≠ 0 only where every R_d and S_d vanishes — at the real roots of their gcd
G, which are isolated exactly.  The rest g̃ = g/G has no algebraic root but 0, so a ball
at a rational point excludes zero once the precision suffices: its real roots are found
by bisection with the mean-value enclosure g(c) + g′(I)·[−r, r] and the monotonicity test
0 ∉ g′(I), each returned with an isolating interval over which g changes sign.  A root
where g′ vanishes too (a tangential or multiple root) is never certified and is reported
as a :class:`~symstab.errors.PrecisionError`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np
import sympy as sp

from ..errors import PrecisionError
from .argument import axis_parts, delay_value, exact_sympy
from .intervals import Backend, backend, ball_sign

__all__ = ["TrigPolynomial", "product", "components", "poly_add", "poly_mul", "poly_trim",
           "off_grid"]

Poly = tuple[Fraction, ...]  # coefficients lowest degree first


def poly_trim(p: Iterable[Fraction]) -> Poly:
    out = list(p)
    while out and out[-1] == 0:
        out.pop()
    return tuple(out)


def poly_add(p: Sequence[Fraction], q: Sequence[Fraction], sign: int = 1) -> Poly:
    n = max(len(p), len(q))
    return poly_trim((p[k] if k < len(p) else 0) + sign * (q[k] if k < len(q) else 0)
                     for k in range(n))


def poly_mul(p: Sequence[Fraction], q: Sequence[Fraction]) -> Poly:
    if not p or not q:
        return ()
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        if a:
            for j, b in enumerate(q):
                out[i + j] += a * b
    return poly_trim(out)


def _deriv(p: Sequence[Fraction]) -> Poly:
    return poly_trim(k * c for k, c in enumerate(p))[1:] if len(p) > 1 else ()


def _scale(p: Sequence[Fraction], c: Fraction) -> Poly:
    return poly_trim(c * x for x in p)


Exact = Fraction | sp.Expr  # an exact real: a rational, or an irrational constant (π, √2)


def _times(a: Exact, b: Exact) -> Exact:
    if isinstance(a, Fraction) and isinstance(b, Fraction):
        return a * b
    return delay_value(sp.expand(exact_sympy(a) * exact_sympy(b)))


def _minus(a: Exact, b: Exact) -> Exact:
    if isinstance(a, Fraction) and isinstance(b, Fraction):
        return a - b
    return delay_value(sp.expand(exact_sympy(a) - exact_sympy(b)))


def _negative(d: Exact) -> bool:
    if isinstance(d, Fraction):
        return d < 0
    s = ball_sign(d)
    if s is None:
        raise PrecisionError(f"the sign of the frequency {d} is not decided (is it 0?)",
                             value=d)
    return s < 0


@dataclass(frozen=True)
class TrigPolynomial:
    """g(ω) = Σ c·(R_d(ω) cos(dω) + S_d(ω) sin(dω)): ``terms`` (d, R, S, c), d ≥ 0 exact
    (rational, or an irrational constant such as π for irrational delays), R and S
    rational and lowest degree first (S = () for d = 0), c an exact scale — 1 except for
    the derivatives' factors d of an irrational d (a rational scale is folded into R, S)."""

    terms: tuple[tuple[Exact, Poly, Poly, Exact], ...]
    _balls: dict = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def build(cls, items: Iterable[tuple]) -> TrigPolynomial:
        """Normalised from (d, R, S) or (d, R, S, c): a negative d folded onto −d (cos even,
        sin odd), a rational c folded into R and S, equal (d, c) merged, zero terms
        dropped."""
        acc: dict[tuple, tuple[Poly, Poly]] = {}
        for d, R, S, *c in items:
            d, c = delay_value(d), delay_value(c[0] if c else 1)
            R, S = poly_trim(Fraction(x) for x in R), poly_trim(Fraction(x) for x in S)
            if isinstance(c, Fraction):
                R, S, c = _scale(R, c), _scale(S, c), Fraction(1)
            if _negative(d):
                d, S = _times(d, Fraction(-1)), _scale(S, Fraction(-1))
            if d == 0:
                S = ()
            r0, s0 = acc.get((d, c), ((), ()))
            acc[(d, c)] = (poly_add(r0, R), poly_add(s0, S))
        ordered = sorted(acc.items(), key=lambda kv: (float(kv[0][0]), float(kv[0][1]),
                                                      str(kv[0])))
        return cls(tuple((d, R, S, c) for (d, c), (R, S) in ordered if R or S))

    @property
    def is_zero(self) -> bool:
        return not self.terms

    @property
    def irrational(self) -> bool:
        """Whether a frequency is irrational (then g may vanish at a rational ω ≠ 0 where
        not every R_d, S_d does: cos(πω) at ω = 1/2)."""
        return any(not isinstance(d, Fraction) for d, *_ in self.terms)

    @property
    def frequencies(self) -> list[Exact]:
        return [d for d, *_ in self.terms]

    def coefficient_polynomials(self) -> list[Poly]:
        return [p for _, R, S, _ in self.terms for p in (R, S) if p]

    def derivative(self) -> TrigPolynomial:
        """c(R cos dω + S sin dω)′ = c(R′ cos dω + S′ sin dω) + c·d(S cos dω − R sin dω)."""
        return TrigPolynomial.build(
            [(d, _deriv(R), _deriv(S), c) for d, R, S, c in self.terms] +
            [(d, S, _scale(R, Fraction(-1)), _times(c, d)) for d, R, S, c in self.terms
             if d != 0])

    def quotient(self, G: Sequence[Fraction]) -> TrigPolynomial:
        """g/G for a polynomial G dividing every R_d and S_d (exact division)."""
        return TrigPolynomial(tuple((d, _exact_quotient(R, G), _exact_quotient(S, G), c)
                                    for d, R, S, c in self.terms))

    def algebraic_part(self) -> tuple[Poly, TrigPolynomial]:
        """(G, g/G): G the gcd of every R_d and S_d (lowest degree first, monic; its real
        roots are roots of g, and for rational frequencies g's only algebraic ones), g/G
        a function with none of G's roots but perhaps 0."""
        w = sp.Symbol("omega")

        def poly(p):
            return sp.Poly.from_list([sp.QQ(c.numerator, c.denominator) for c in reversed(p)]
                                     or [0], w, domain=sp.QQ)
        G = poly(())
        for p in self.coefficient_polynomials():
            G = G.gcd(poly(p))
            if G.degree() == 0:
                return (Fraction(1),), self
        if G.is_zero or G.degree() <= 0:
            return (Fraction(1),), self
        coeffs = tuple(Fraction(int(c.numerator), int(c.denominator))
                       for c in reversed(G.monic().all_coeffs()))
        return coeffs, self.quotient(coeffs)

    def at_zero(self) -> Exact:
        """g(0) exactly (cos 0 = 1, sin 0 = 0)."""
        total: Exact = Fraction(0)
        for _, R, _, c in self.terms:
            if R:
                total = total + R[0] if isinstance(c, Fraction) else \
                    exact_sympy(total) + exact_sympy(c) * exact_sympy(R[0])
        return delay_value(sp.expand(total)) if not isinstance(total, Fraction) else total

    def exact_at(self, w: Fraction) -> sp.Expr:
        """g(w) at a rational w as an exact sympy number (cos and sin of rational
        multiples of π evaluate: for an irrational frequency g may vanish there)."""
        x = sp.Rational(w.numerator, w.denominator)
        total = sp.S.Zero
        for d, R, S, c in self.terms:
            r = sum((exact_sympy(k) * x**j for j, k in enumerate(R)), sp.S.Zero)
            t = sum((exact_sympy(k) * x**j for j, k in enumerate(S)), sp.S.Zero)
            dx = exact_sympy(d) * x
            total += exact_sympy(c) * (r * sp.cos(dx) + t * sp.sin(dx))
        return sp.expand(total)

    def degree_count(self) -> int:
        """The number of functions ω^k cos dω, ω^k sin dω spanned (bounds the order of a
        zero, Pólya–Szegő)."""
        return sum(len(R) + len(S) for _, R, S, _ in self.terms)

    # -- balls -----------------------------------------------------------------------
    def _polys(self, B: Backend):
        key = (B.name, B.bits)
        cached = self._balls.get(key)
        if cached is None:  # a cache of the ball polynomials, not state
            cached = self._balls[key] = [
                (B.constant(d), d, B.poly(R or (Fraction(0),)), B.poly(S or (Fraction(0),)),
                 None if c == 1 else B.constant(c))
                for d, R, S, c in self.terms]
        return cached

    def value(self, B: Backend, x) -> object:
        """g at a ball x (Horner on the polynomial parts)."""
        acc = B.num(Fraction(0))
        for dball, d, R, S, cball in self._polys(B):
            if d == 0:
                term = B.peval(R, x)
            else:
                t = x * dball
                term = B.peval(R, x) * B.cos(t) + B.peval(S, x) * B.sin(t)
            acc = acc + (term if cball is None else cball * term)
        return acc

    def range(self, B: Backend, lo: Fraction, hi: Fraction):
        """A ball holding g(ω) for every ω ∈ [lo, hi]: the polynomial parts by their
        Taylor form at the centre, the trigonometric parts on the hull."""
        c, r = (lo + hi) / 2, (hi - lo) / 2
        x = B.hull(lo, hi)
        acc = B.num(Fraction(0))
        for dball, d, R, S, cball in self._polys(B):
            if d == 0:
                term = B.taylor_range(R, c, r)
            else:
                t = x * dball
                term = B.taylor_range(R, c, r) * B.cos(t) + B.taylor_range(S, c, r) * B.sin(t)
            acc = acc + (term if cball is None else cball * term)
        return acc

    def enclose(self, B: Backend, lo: Fraction, hi: Fraction, derivative: TrigPolynomial):
        """The mean-value enclosure g(c) + g′([lo, hi])·[−r, r] (``derivative`` = g′)."""
        c, r = (lo + hi) / 2, (hi - lo) / 2
        return self.value(B, B.num(c)) + derivative.range(B, lo, hi) * B.hull(-r, r)

    def floats(self, w: np.ndarray) -> np.ndarray:
        out = np.zeros_like(w, dtype=float)
        for d, R, S, c in self.terms:
            pr = np.polynomial.polynomial.polyval(w, [float(x) for x in R] or [0.0])
            ps = np.polynomial.polynomial.polyval(w, [float(x) for x in S] or [0.0])
            out += float(c) * (pr * np.cos(float(d) * w) + ps * np.sin(float(d) * w))
        return out


def _exact_quotient(p: Sequence[Fraction], g: Sequence[Fraction]) -> Poly:
    """p/g for polynomials lowest degree first, g dividing p."""
    if not p:
        return ()
    rem = list(p)
    n, m = len(p) - 1, len(g) - 1
    q = [Fraction(0)] * (n - m + 1)
    for k in range(n - m, -1, -1):
        c = rem[k + m] / g[m]
        q[k] = c
        for j, b in enumerate(g):
            rem[k + j] -= c * b
    assert not any(rem), "not a divisor"
    return poly_trim(q)


def components(coeffs: Sequence) -> dict:
    """A coefficient list (highest degree first) whose entries are rationals or exact real
    constants, as Σ_κ κ·(a rational list): the constants κ are the monomials sympy's
    expanded sum of each entry keeps apart (π, √2, π√2, …; Fraction(1) for the rational
    part), so that a product's real and imaginary parts are exponential polynomials with
    rational polynomial parts and exact scales.

    >>> components([Fraction(1), sp.pi + 2])
    {Fraction(1, 1): [Fraction(1, 1), Fraction(2, 1)], pi: [Fraction(0, 1), Fraction(1, 1)]}
    """
    out: dict = {}
    n = len(coeffs)
    for k, c in enumerate(coeffs):
        if isinstance(c, Fraction | int):
            parts = [(Fraction(c), Fraction(1))]
        else:
            parts = []
            for t in sp.Add.make_args(sp.expand(c)):
                r, rest = t.as_coeff_Mul()
                parts.append((Fraction(int(r.p), int(r.q)),
                              Fraction(1) if rest == 1 else rest))
        for r, kappa in parts:
            out.setdefault(kappa, [Fraction(0)] * n)[k] += r
    return out


def product(A: Sequence[tuple[Sequence, object]], B: Sequence[tuple[Sequence, object]]
            ) -> tuple[TrigPolynomial, TrigPolynomial]:
    """Re and Im of A(iω)·conj B(iω) for A = Σ_j A_j(λ) e^{−λτ_j}, B = Σ_k B_k(λ)
    e^{−λσ_k} (coefficients highest degree first, rationals or exact constants — split
    by :func:`components` into exact scales; delays exact)."""
    re, im = [], []
    parts_b = [(axis_parts(cb), kb, delay_value(t)) for c, t in B
               for kb, cb in components(c).items()]
    for c, ta in A:
        for ka, ca in components(c).items():
            au, av = axis_parts(ca)
            for (bu, bv), kb, tb in parts_b:
                # (au + i av)(bu − i bv) e^{−iω(ta − tb)}, e^{−iωd} = cos dω − i sin dω
                x = poly_add(poly_mul(au, bu), poly_mul(av, bv))
                y = poly_add(poly_mul(av, bu), poly_mul(au, bv), -1)
                d = _minus(delay_value(ta), tb)
                scale = _times(ka, kb)
                re.append((d, x, y, scale))
                im.append((d, y, _scale(x, Fraction(-1)), scale))
    return TrigPolynomial.build(re), TrigPolynomial.build(im)


# -- certified real roots ------------------------------------------------------------
@dataclass(frozen=True)
class RootBracket:
    """An interval (lo, hi) holding exactly one root of g, a simple one: g changes sign
    (``sign_lo`` at lo) and g′ has no zero on it."""

    lo: Fraction
    hi: Fraction
    sign_lo: int


def point_sign(g: TrigPolynomial, x: Fraction, bits: int, max_bits: int,
               use_flint: bool | None = None) -> int:
    """The certified sign of g at a rational x where g does not vanish, precision raised
    until the ball excludes zero; PrecisionError at ``max_bits``."""
    while bits <= max_bits:
        with backend(bits, use_flint) as B:
            s = B.sign(g.value(B, B.num(x)))
        if s:
            return s
        bits *= 2
    raise PrecisionError(f"the sign of a frequency function at ω = {float(x):.6g} stays "
                         f"undecided at {max_bits} bits", value=float(x))


def brackets(g: TrigPolynomial, lo: Fraction, hi: Fraction, *,
             skip: Callable[[Backend, Fraction, Fraction], bool] | None = None,
             bits: int = 96, max_bits: int = 2048, max_pieces: int = 200_000,
             use_flint: bool | None = None) -> list[RootBracket]:
    """Every root of g in (lo, hi], each in a :class:`RootBracket`, ascending — except on
    pieces where ``skip(B, a, b)`` certifies that no root there matters.

    g must have no root at a rational point of (lo, hi] (the quotient g̃ of the module
    notes) and none at ``hi``; at ``lo`` it may vanish (0 is a root of every odd g): the
    first piece (lo, lo + h] is cleared by the sign of the first derivative of g that
    does not vanish at lo (exact rationals at lo = 0).  With an irrational frequency g
    may vanish at rationals of small denominator: every split point then carries a large
    prime in its denominator (:func:`off_grid`; ``hi`` is the caller's to choose so)."""
    d1 = g.derivative()
    odd = g.irrational
    out: list[RootBracket] = []
    pieces = 0
    start = _first_piece(g, lo, hi, bits, use_flint) if g.at_zero() == 0 and lo == 0 \
        else lo
    with backend(bits, use_flint) as B:
        todo = [(start, hi)] if start < hi else []  # popped from the end: ascending
        while todo:
            a, b = todo.pop()
            pieces += 1
            if pieces > max_pieces:
                raise PrecisionError(f"frequency roots not separated after {max_pieces} "
                                     f"pieces (a tangential or multiple root near ω = "
                                     f"{float(a):.6g}?)", value=float(a))
            if skip is not None and skip(B, a, b):
                continue
            if B.sign(g.enclose(B, a, b, d1)):
                continue
            if B.sign(d1.range(B, a, b)):
                sa = point_sign(g, a, bits, max_bits, use_flint)
                sb = point_sign(g, b, bits, max_bits, use_flint)
                if sa != sb:
                    out.append(RootBracket(a, b, sa))
                continue
            if b - a < Fraction(1, 2 ** (max_bits // 4)) * max(1, abs(a)):
                raise PrecisionError(f"a root of a frequency function near ω = "
                                     f"{float(a):.12g} where its derivative vanishes too "
                                     "(tangential or multiple): not certified",
                                     value=float(a))
            m = _split(a, b, odd)
            todo.append((m, b))
            todo.append((a, m))
    return out


#: a large prime: the split points of a function with an irrational frequency carry it
#: in their denominators, so that they avoid the rationals of small denominator where such
#: a function may vanish exactly (ω·cos πω at ω = 1/2, sin πω at the integers)
OFF_GRID_PRIME = 2**31 - 1


def off_grid(x: Fraction) -> Fraction:
    """x + 1/(den·P): just right of x, with the prime P in its reduced denominator.

    >>> off_grid(Fraction(8)).denominator == OFF_GRID_PRIME
    True
    """
    return Fraction(x.numerator * OFF_GRID_PRIME + 1, x.denominator * OFF_GRID_PRIME)


def _split(a: Fraction, b: Fraction, odd: bool = False) -> Fraction:
    """A short dyadic point near the middle of (a, b) — or, ``odd``, one with the prime
    P in its denominator (:data:`OFF_GRID_PRIME`)."""
    mid = (a + b) / 2
    w = b - a
    k = max(0, -(w.numerator.bit_length() - w.denominator.bit_length()) + 3)
    if odd:
        scale = 2**k * OFF_GRID_PRIME
        n = round(mid * scale)
        n += n % OFF_GRID_PRIME == 0
        q = Fraction(n, scale)
        return q if a < q < b else mid
    q = Fraction(round(mid * 2 ** k), 2 ** k)
    return q if a < q < b else mid


def _first_piece(g: TrigPolynomial, lo: Fraction, hi: Fraction, bits: int,
                 use_flint) -> Fraction | None:
    """h with no root of g in (0, h]: the first derivative g^(k) not vanishing at 0 has
    one sign on [0, h], so do g^(k−1), …, g there (each vanishes at 0)."""
    d = g
    for _ in range(g.degree_count() + 1):
        if d.at_zero() != 0:
            break
        d = d.derivative()
    else:  # pragma: no cover - an analytic g ≢ 0 has a zero of finite order
        raise PrecisionError("the frequency function vanishes to every order at 0")
    h = hi
    with backend(bits, use_flint) as B:
        for _ in range(400):
            if B.sign(d.range(B, Fraction(0), h)):
                return h
            h /= 2
    raise PrecisionError("the frequency function's zero at ω = 0 is not separated")


def refine(g: TrigPolynomial, r: RootBracket, width: Fraction, bits: int = 96,
           max_bits: int = 2048, use_flint: bool | None = None) -> RootBracket:
    """The bracket halved (certified signs) until it is at most ``width`` wide."""
    lo, hi, s = r.lo, r.hi, r.sign_lo
    while hi - lo > width:
        m = _split(lo, hi, g.irrational)
        sm = point_sign(g, m, bits, max_bits, use_flint)
        lo, hi = (m, hi) if sm == s else (lo, m)
    return RootBracket(lo, hi, s)
