"""Exact computation at a real algebraic number α: the field ℚ(α).

α is given by an irreducible integer polynomial m and an isolating interval (lo, hi).
An element of ℚ(α) is a polynomial g in α reduced modulo m; g(α) = 0 iff m divides g
(m irreducible), and otherwise its sign is the sign of g at any point of an isolating
interval of α narrowed until g has no root in it (exact Sturm counts) — never a float.
On top: Sturm sequences of polynomials with coefficients in ℚ(α), hence the exact
number of real roots of f(y; α) on an interval (:meth:`AlgebraicPoint.positive_roots`).
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

import sympy as sp

from ..errors import InputError, shown
from .isolation import sign_variations
from .realroots import RealRoot, real_roots

__all__ = ["AlgebraicPoint", "points_of", "field_of", "field_inertia", "field_routh",
           "generators", "field_sign"]


class AlgebraicPoint:
    """A real algebraic number α = the root of the irreducible ``minimal`` (a sympy Poly
    over ℤ or ℚ in one generator) isolated by (lo, hi) (lo = hi for a rational)."""

    def __init__(self, minimal: sp.Poly, lo: Fraction, hi: Fraction) -> None:
        self.m = minimal.monic() if minimal.domain.is_Field else \
            minimal.set_domain(sp.QQ).monic()
        self.x = self.m.gen
        self.lo, self.hi = Fraction(lo), Fraction(hi)

    @property
    def rational(self) -> Fraction | None:
        if self.m.degree() == 1:
            c = -self.m.all_coeffs()[1]
            return Fraction(int(c.p), int(c.q))
        return None

    def reduce(self, g: sp.Poly) -> sp.Poly:
        return g.set_domain(sp.QQ).rem(self.m)

    def sign(self, g: sp.Expr | sp.Poly) -> int:
        """The exact sign of g(α) for a polynomial g in the same generator."""
        g = self.reduce(g if isinstance(g, sp.Poly) else sp.Poly(g, self.x, domain=sp.QQ))
        if g.is_zero:
            return 0
        q = self.rational
        if q is not None:
            v = g.eval(sp.Rational(q.numerator, q.denominator))
            return int(sp.sign(v))
        lo, hi = self.lo, self.hi
        mz = self.m.clear_denoms()[1]
        while g.count_roots(_q(lo), _q(hi)) > 0:  # narrow α's interval (exact)
            mid = (lo + hi) / 2
            if mz.eval(_q(mid)) == 0:  # pragma: no cover - m irreducible of degree > 1
                raise ArithmeticError("a rational root of an irreducible polynomial")
            if mz.count_roots(_q(lo), _q(mid)) > 0:
                hi = mid
            else:
                lo = mid
        self.lo, self.hi = lo, hi
        return int(sp.sign(g.eval(_q((lo + hi) / 2))))

    def halve(self) -> None:
        """Halve the isolating interval (exact signs of m)."""
        if self.lo == self.hi:
            return
        mid = (self.lo + self.hi) / 2
        mz = self.m.clear_denoms()[1]
        if mz.eval(_q(mid)) == 0:
            self.lo = self.hi = mid
        elif mz.count_roots(_q(self.lo), _q(mid)) > 0:
            self.hi = mid
        else:
            self.lo = mid

    def positive_roots(self, coeffs: Sequence[sp.Expr], y: sp.Symbol | None = None) -> int:
        """The number of distinct real roots in (0, ∞) of f(y) = Σ coeffs[k](α)·y^k
        (coefficients lowest degree first, polynomials in the generator), exactly; −1
        when f(·; α) is identically zero."""
        f = [self.reduce(sp.Poly(c, self.x, domain=sp.QQ)) for c in coeffs]
        while f and f[-1].is_zero:
            f.pop()
        if not f:
            return -1
        while f[0].is_zero:  # a root at 0 is not in (0, ∞)
            f.pop(0)
        seq = self._sturm(f)
        at_zero = [self.sign(p[0]) for p in seq]
        at_inf = [self.sign(p[-1]) for p in seq]
        return sign_variations(at_zero) - sign_variations(at_inf)

    def leading_sign(self, coeffs: Sequence[sp.Expr]) -> int:
        """The sign of f(y; α) as y → +∞ (0 for f ≡ 0)."""
        for c in reversed(coeffs):
            s = self.sign(sp.Poly(c, self.x, domain=sp.QQ))
            if s:
                return s
        return 0

    # -- polynomials in y over ℚ(α), lowest degree first --------------------------------
    def _inverse(self, c: sp.Poly) -> sp.Poly:
        return c.invert(self.m)

    def _rem(self, f: list[sp.Poly], g: list[sp.Poly]) -> list[sp.Poly]:
        f = list(f)
        inv = self._inverse(g[-1])
        while len(f) >= len(g) and f:
            c = self.reduce(f[-1] * inv)
            shift = len(f) - len(g)
            for k, b in enumerate(g):
                f[shift + k] = self.reduce(f[shift + k] - c * b)
            f.pop()
            while f and f[-1].is_zero:
                f.pop()
        return f

    def _sturm(self, f: list[sp.Poly]) -> list[list[sp.Poly]]:
        d = [self.reduce(k * c) for k, c in enumerate(f)][1:]
        while d and d[-1].is_zero:
            d.pop()
        seq = [f] + ([d] if d else [])
        while len(seq) >= 2 and len(seq[-1]) > 1:
            r = self._rem(seq[-2], seq[-1])
            if not r:
                break
            seq.append([self.reduce(-c) for c in r])
        return seq

    def __repr__(self) -> str:
        return f"AlgebraicPoint({self.m.as_expr()}, {self.lo}, {self.hi})"


def _q(x: Fraction) -> sp.Rational:
    return sp.Rational(x.numerator, x.denominator)


def points_of(poly: sp.Poly) -> list[tuple[AlgebraicPoint, RealRoot]]:
    """Every distinct real root of a polynomial over ℚ, ascending, as an
    :class:`AlgebraicPoint` of its irreducible factor, with the root."""
    out = []
    _, factors = poly.factor_list()
    for factor, _ in factors:
        if factor.degree() <= 0:
            continue
        fz = factor.clear_denoms()[1].set_domain(sp.ZZ)
        for r in real_roots(fz):
            out.append((AlgebraicPoint(fz, r.lo, r.hi), r))
    while True:  # distinct roots of different factors: halve until the intervals part
        out.sort(key=lambda pr: pr[0].lo + pr[0].hi)
        clash = [k for k in range(len(out) - 1) if not out[k][0].hi < out[k + 1][0].lo]
        if not clash:
            return out
        for k in clash:
            out[k][0].halve()
            out[k + 1][0].halve()


# -- polynomials over ℚ(α): the exact inertia of a polynomial with real algebraic
# -- coefficients (the rational algorithm of :mod:`symstab.exact.cauchy`, over the field)
def generators(values) -> list[sp.Expr]:
    """The irrational algebraic atoms (radicals, CRootOf) of the values, in order."""
    gens = []
    for v in values:
        for node in sp.preorder_traversal(sp.sympify(v) if isinstance(v, int) else v):
            if isinstance(node, sp.Expr) and node.is_number and not node.is_Rational and \
                    (node.is_Pow or isinstance(node, sp.CRootOf)):
                gens.append(node)
    return list(dict.fromkeys(gens))


def field_sign(v: sp.Expr) -> int:
    """The exact sign of a real algebraic number, in its number field.

    >>> field_sign(sp.sqrt(2) - sp.Rational(140, 99)), field_sign(sp.sqrt(2) - sp.Rational(99, 70))
    (1, -1)
    """
    if v.is_Rational:
        return int(sp.sign(v))
    found = field_of([v])
    if found is None:
        raise InputError(f"{shown(v, 40)} is not a real algebraic number", value=v)
    theta, (element,) = found
    return theta.sign(element)


def field_of(values) -> tuple[AlgebraicPoint, list[sp.Poly]] | None:
    """(θ, [each value as a polynomial in θ]) for real algebraic numbers: θ a primitive
    element of ℚ(values) (sympy's), isolated exactly among the real roots of its minimal
    polynomial; None when a value is not known to be algebraic (π, e: the certified
    engines take those)."""
    values = [sp.sympify(v) if isinstance(v, int) else v for v in values]
    for v in values:
        if not (v.is_Rational or v.is_algebraic) or v.is_real is not True:
            return None
    gens = generators(values)
    if not gens:
        return None
    K = sp.QQ.algebraic_field(*gens)
    T = sp.Symbol("theta")
    mod = sp.Poly(K.mod.to_list(), T, domain=sp.QQ)
    value = sp.N(K.ext.as_expr(), 60)
    if not value.is_real:
        return None
    v = sp.Rational(value)
    fz = mod.clear_denoms()[1].set_domain(sp.ZZ)
    cands = [AlgebraicPoint(fz, r.lo, r.hi) for r in real_roots(fz)]
    eps = sp.Rational(1, 10**45)
    while True:
        near = [c for c in cands if c.lo - eps <= v <= c.hi + eps]
        if len(near) == 1 and near[0].hi - near[0].lo < sp.Rational(1, 10**30):
            theta = near[0]
            break
        if not near:  # pragma: no cover - θ is one of the real roots
            raise ArithmeticError("the primitive element is not a real root of its polynomial")
        for c in near:
            c.halve()
    images = [sp.Poly(K.from_sympy(g).to_list() or [0], T, domain=sp.QQ) for g in gens]
    dummies = [sp.Dummy() for _ in gens]
    swap = dict(zip(gens, dummies, strict=True))
    elements = []
    for x in values:
        e = x.xreplace(swap)
        if e.is_polynomial(*dummies):  # a polynomial in the generators: evaluate in ℚ(θ)
            acc = sp.Poly(0, T, domain=sp.QQ)
            for monom, c in sp.Poly(e, *dummies, domain=sp.QQ).terms():
                term = sp.Poly(c, T, domain=sp.QQ)
                for img, k in zip(images, monom, strict=True):
                    for _ in range(k):
                        term = theta.reduce(term * img)
                acc = acc + term
            elements.append(theta.reduce(acc))
        else:  # anything else through sympy's field isomorphism
            elements.append(theta.reduce(sp.Poly(K.from_sympy(x).to_list() or [0], T,
                                                 domain=sp.QQ)))
    return theta, elements


def _trim(f: list) -> list:
    f = list(f)
    while f and f[-1].is_zero:
        f.pop()
    return f


def _divmod(pt: AlgebraicPoint, f: list, g: list) -> tuple[list, list]:
    f = list(f)
    q = [sp.Poly(0, pt.x, domain=sp.QQ)] * max(1, len(f) - len(g) + 1)
    inv = g[-1].invert(pt.m)
    while len(f) >= len(g) and f:
        c = pt.reduce(f[-1] * inv)
        shift = len(f) - len(g)
        q[shift] = c
        for k, b in enumerate(g):
            f[shift + k] = pt.reduce(f[shift + k] - c * b)
        f = _trim(f[:-1])
    return _trim(q), f


def _gcd(pt: AlgebraicPoint, f: list, g: list) -> list:
    f, g = _trim(f), _trim(g)
    while g:
        f, g = g, _divmod(pt, f, g)[1]
    inv = f[-1].invert(pt.m)
    return [pt.reduce(c * inv) for c in f]


def _deriv(pt: AlgebraicPoint, f: list) -> list:
    return _trim([pt.reduce(k * c) for k, c in enumerate(f)][1:])


def _sign_at_infinity(pt: AlgebraicPoint, f: list, negative: bool) -> int:
    s = pt.sign(f[-1])
    return -s if negative and (len(f) - 1) % 2 else s


def _cauchy_index(pt: AlgebraicPoint, num: list, den: list) -> int:
    chain = [_trim(den), _trim(num)]
    while chain[-1]:
        r = _divmod(pt, chain[-2], chain[-1])[1]
        chain.append([pt.reduce(-c) for c in r])
    chain.pop()
    low = sign_variations([_sign_at_infinity(pt, p, True) for p in chain])
    high = sign_variations([_sign_at_infinity(pt, p, False) for p in chain])
    return low - high


def _negative_roots_with_multiplicity(pt: AlgebraicPoint, B: list) -> tuple[int, bool]:
    """Σ multiplicities of the negative real roots of B, and whether they are simple
    (Musser's square-free decomposition: z_i, the factors of multiplicity exactly i)."""
    one = [sp.Poly(1, pt.x, domain=sp.QQ)]
    total, simple = 0, True
    g = _gcd(pt, B, _deriv(pt, B)) if len(B) > 2 else one
    w = _divmod(pt, B, g)[0] if len(g) > 1 else B
    mult = 1
    while len(w) > 1:
        y = _gcd(pt, w, g) if len(g) > 1 else one
        z = _divmod(pt, w, y)[0] if len(y) > 1 else w
        if len(z) > 1:
            mirrored = [c if k % 2 == 0 else pt.reduce(-c) for k, c in enumerate(z)]
            count = pt.positive_roots([c.as_expr() for c in mirrored])
            total += mult * count
            if count and mult > 1:
                simple = False
        w = y
        g = _divmod(pt, g, y)[0] if len(y) > 1 else g
        mult += 1
    return total, simple


def field_inertia(pt: AlgebraicPoint, coeffs: list):
    """(left, imaginary, right, simple) of the polynomial with coefficients (highest
    first) in ℚ(θ) — polynomials in θ — exactly: g = gcd(p(λ), p(−λ)) holds the axis roots
    and the symmetric pairs, the rest is counted by the Cauchy index (as
    :func:`symstab.exact.cauchy.cauchy_inertia` does over ℚ)."""
    p = _trim([pt.reduce(c) for c in reversed(coeffs)])  # lowest first
    mirrored = [c if k % 2 == 0 else pt.reduce(-c) for k, c in enumerate(p)]
    g = _gcd(pt, p, mirrored)
    imaginary, pairs, simple = 0, 0, True
    if len(g) > 1:
        k0 = 0
        while g[k0].is_zero:
            k0 += 1
        B = g[k0::2]  # g = λ^k0 B(λ²)
        negative, simple = _negative_roots_with_multiplicity(pt, B)
        imaginary = k0 + 2 * negative
        simple = simple and k0 <= 1
        pairs = (len(B) - 1) - negative
        p = _divmod(pt, p, g)[0]
    m = len(p) - 1
    if m <= 0:
        return pairs, imaginary, pairs, simple
    u = [c if k % 4 == 0 else pt.reduce(-c) for k, c in enumerate(p)]
    u = _trim([c if k % 2 == 0 else sp.Poly(0, pt.x, domain=sp.QQ) for k, c in enumerate(u)])
    v = [c if k % 4 == 1 else pt.reduce(-c) for k, c in enumerate(p)]
    v = _trim([c if k % 2 == 1 else sp.Poly(0, pt.x, domain=sp.QQ) for k, c in enumerate(v)])
    diff = -_cauchy_index(pt, v, u) if m % 2 == 0 else _cauchy_index(pt, u, v)
    right = (m - diff) // 2
    return pairs + m - right, imaginary, pairs + right, simple


def field_routh(pt: AlgebraicPoint, coeffs: list) -> tuple[list[list], bool]:
    """The textbook Routh rows (each a list of elements of ℚ(θ), highest power first) of
    the polynomial with coefficients (highest first) in ℚ(θ), and whether the table is
    regular (no pivot is zero — decided exactly)."""
    zero = sp.Poly(0, pt.x, domain=sp.QQ)
    c = [pt.reduce(x) for x in coeffs]
    n = len(c) - 1
    width = n // 2 + 1
    rows = [c[0::2] + [zero] * (width - len(c[0::2])), c[1::2] + [zero] * (width - len(c[1::2]))]
    for _ in range(2, n + 1):
        a, b = rows[-2], rows[-1]
        if pt.sign(b[0]) == 0:
            return rows, False
        inv = b[0].invert(pt.m)
        row = [pt.reduce((b[0] * a[j + 1] - a[0] * b[j + 1]) * inv) for j in range(width - 1)]
        rows.append(row + [zero])
    if pt.sign(rows[-1][0]) == 0 or any(pt.sign(r[0]) == 0 for r in rows):
        return rows, False
    return rows, True
