"""Where a commensurate quasi-polynomial can have roots on the imaginary axis, exactly.

f(λ) = Σ_{k=0..K} P_k(λ) z^k with z = e^{−λh}.  A root λ = iω (ω real) needs |z| = 1.
Every point of the unit circle but −c is z = c(1 − iT)/(1 + iT) for one real T, where
c = (a − ib)/r is a rational point of the circle (c = 1 unless −c is itself a crossing
point).  Clearing (1 + iT)^K and the denominators,

    G(ω, T) = r^K (1 + iT)^K f(iω, z) = A(ω, T) + i B(ω, T),   A, B ∈ Z[ω, T],

and the crossings are exactly the *real* solutions (ω, T) of A = B = 0.  They project
onto the real roots of R(ω) = Res_T(A, B); a real root ω_k of R lifts to the common
roots of A(ω_k, ·) and B(ω_k, ·), whose number d is the index of the first principal
subresultant coefficient that does not vanish at ω_k (decided exactly: the gcd of that
coefficient with R, signed on ω_k's isolating interval).  The common roots are the
roots of the subresultant S_d(ω_k, T), a real polynomial: for d = 1 one real T — a
genuine crossing; for d = 2 two real T or a conjugate pair (|z| ≠ 1: a spurious root of
R), told apart by the exact sign of the discriminant.  Nothing here is a float.
"""

from __future__ import annotations

from fractions import Fraction
from math import lcm

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from .realroots import RealRoot, real_roots, sign_at

__all__ = ["UnitCircleSystem", "ROTATIONS", "vanishes_at", "square_free_integer"]

W = sp.Symbol("omega", real=True)
RING = sp.ZZ[W]

#: rational points c = (a − ib)/r of the unit circle, tried in turn so that z = −c is
#: never a crossing point (T = ∞ there)
ROTATIONS = ((1, 0, 1), (3, 4, 5), (5, 12, 13), (8, 15, 17), (7, 24, 25), (20, 21, 29),
             (12, 35, 37), (9, 40, 41))

Gauss = tuple[int, int]


def _gmul(x: Gauss, y: Gauss) -> Gauss:
    return x[0] * y[0] - x[1] * y[1], x[0] * y[1] + x[1] * y[0]


def _gpoly_mul(p: list[Gauss], q: list[Gauss]) -> list[Gauss]:
    """Product of polynomials with Gaussian-integer coefficients, lowest degree first."""
    out = [(0, 0)] * (len(p) + len(q) - 1)
    for i, x in enumerate(p):
        for j, y in enumerate(q):
            re, im = _gmul(x, y)
            out[i + j] = (out[i + j][0] + re, out[i + j][1] + im)
    return out


def _gpower(p: list[Gauss], k: int) -> list[Gauss]:
    out = [(1, 0)]
    for _ in range(k):
        out = _gpoly_mul(out, p)
    return out


_I_POWERS = ((1, 0), (0, 1), (-1, 0), (0, -1))


def _on_axis(coeffs: list[int]) -> list[Gauss]:
    """p(iω) as a polynomial in ω with Gaussian coefficients, lowest degree first."""
    return [_gmul((c, 0), _I_POWERS[j % 4]) for j, c in enumerate(reversed(coeffs))]


def _poly(coeffs_low_first: list[int]) -> sp.Poly:
    return sp.Poly.from_list(list(reversed(coeffs_low_first)) or [0], W, domain=sp.ZZ)


def square_free_integer(p: sp.Poly) -> list[int]:
    """The primitive square-free part of an integer polynomial, highest degree first."""
    return [int(c) for c in p.sqf_part().primitive()[1].all_coeffs()]


def vanishes_at(g: sp.Poly, root: RealRoot, rsqf: sp.Poly) -> bool:
    """Whether the integer polynomial g vanishes at ``root``, a root of the square-free
    rsqf isolated by (root.lo, root.hi): the roots of gcd(g, rsqf) are roots of rsqf, so
    g(root) = 0 iff the square-free gcd changes sign (or is 0) on the interval."""
    if g.is_zero:
        return True
    h = g.gcd(rsqf)
    if h.degree() <= 0:
        return False
    s = square_free_integer(h)
    if root.lo == root.hi:
        return sign_at(s, root.lo) == 0
    return sign_at(s, root.lo) * sign_at(s, root.hi) <= 0


class UnitCircleSystem:
    """A(ω, T), B(ω, T) for f = Σ P_k(λ) z^k (``P[k]``: coefficients of P_k, highest
    degree first, exact) and the rotation c = (a − ib)/r; see the module docstring.

    Attributes
    ----------
    A, B : list of sympy.Poly
        Coefficients of T^0, T^1, … (polynomials in ω over ZZ), trailing zeros removed.
    resultant : sympy.Poly
        R(ω) = Res_T(A, B) (the Sylvester determinant), primitive.
    """

    def __init__(self, P: list[list[Fraction]], rotation: tuple[int, int, int] = (1, 0, 1)):
        K = len(P) - 1
        den = lcm(*(Fraction(c).denominator for p in P for c in p))
        ints = [[int(Fraction(c) * den) for c in p] for p in P]
        a, b, r = rotation
        self.rotation = rotation
        self.K = K
        minus, plus = [(1, 0), (0, -1)], [(1, 0), (0, 1)]  # 1 − iT, 1 + iT
        G: list[list[Gauss]] = [[] for _ in range(K + 1)]  # G[i]: coefficient of T^i
        for k, p in enumerate(ints):
            ck = _gmul(_gpower([(a, -b)], k)[0], (r ** (K - k), 0))
            e = _gpoly_mul(_gpower(minus, k), _gpower(plus, K - k))
            on_axis = _on_axis(p)
            for i, ei in enumerate(e):
                scaled = [_gmul(_gmul(ck, ei), x) for x in on_axis]
                acc = G[i]
                if len(acc) < len(scaled):
                    acc.extend([(0, 0)] * (len(scaled) - len(acc)))
                for j, x in enumerate(scaled):
                    acc[j] = (acc[j][0] + x[0], acc[j][1] + x[1])
        self.A = self._trim([_poly([x[0] for x in g]) for g in G])
        self.B = self._trim([_poly([x[1] for x in g]) for g in G])

    @staticmethod
    def _trim(polys: list[sp.Poly]) -> list[sp.Poly]:
        while polys and polys[-1].is_zero:
            polys.pop()
        return polys

    @property
    def degrees(self) -> tuple[int, int]:
        return len(self.A) - 1, len(self.B) - 1

    def _sylvester_minor(self, j: int, i: int) -> sp.Poly:
        """The coefficient of T^i in the j-th subresultant S_j(A, B) (a Sylvester
        determinant, fraction-free over Z[ω])."""
        p, q = self.degrees
        width = p + q - j
        rows = []
        for poly, shifts in ((self.A, q - j), (self.B, p - j)):
            for s in range(shifts):
                row = [RING.zero] * width  # columns T^{width-1} … T^0
                for e, c in enumerate(poly):
                    col = width - 1 - (e + shifts - 1 - s)
                    row[col] = RING.from_sympy(c.as_expr()) if not c.is_zero else RING.zero
                rows.append(row)
        keep = list(range(width - j - 1)) + [width - 1 - i]
        M = DomainMatrix([[row[c] for c in keep] for row in rows], (len(rows), len(keep)),
                         RING)
        return sp.Poly(RING.to_sympy(M.det()), W, domain=sp.ZZ)

    @property
    def resultant(self) -> sp.Poly:
        p, q = self.degrees
        if p < 0 or q < 0:
            return sp.Poly(0, W, domain=sp.ZZ)
        if p == 0 or q == 0:  # Res(A, B) = lc^deg of the other
            c = (self.A if p == 0 else self.B)[0]
            return c ** max(p, q)
        return self._sylvester_minor(0, 0).primitive()[1]

    def subresultant(self, j: int) -> list[sp.Poly]:
        """S_j(A, B) as coefficients of T^j, …, T^0 (polynomials in ω), 1 ≤ j < min(p, q)."""
        return [self._sylvester_minor(j, i) for i in range(j, -1, -1)]

    def common_factor(self, root: RealRoot, rsqf: sp.Poly) -> list[sp.Poly]:
        """gcd(A(ω_k, ·), B(ω_k, ·)) at the root ω_k of the square-free rsqf (a factor
        of R), as coefficients of T^d, …, T^0 in ω, up to a factor that does not vanish
        at ω_k; the leading one does not vanish at ω_k.  Needs the leading
        coefficients of A and B not both to vanish at ω_k (the rotation sees to it)."""
        p, q = self.degrees
        for j in range(1, min(p, q)):
            S = self.subresultant(j)
            if not vanishes_at(S[0], root, rsqf):
                return S
        # the smaller one divides the larger at ω_k: it is the gcd (with a leading
        # coefficient that does not vanish there)
        small = [self.A, self.B] if p <= q else [self.B, self.A]
        for poly in small:
            if len(poly) - 1 == min(p, q) and not vanishes_at(poly[-1], root, rsqf):
                return list(reversed(poly))
        raise ArithmeticError("both leading coefficients vanish")  # pragma: no cover

    @classmethod
    def for_equation(cls, P: list[list[Fraction]]) -> UnitCircleSystem:
        """The system with the first rotation c for which the leading coefficients of A
        and B (that is, f(iω, −c)) have no common root ω > 0, so that T = ∞ is never a
        solution and the subresultants specialise at every crossing frequency."""
        for rot in ROTATIONS:
            system = cls(P, rot)
            K = system.K
            lead = [p[K] if len(p) == K + 1 else sp.Poly(0, W, domain=sp.ZZ)
                    for p in (system.A, system.B)]
            g = lead[0].gcd(lead[1])
            if not any(r.hi > 0 for r in real_roots(g)):
                return system
        raise ArithmeticError("no rotation avoids the crossing points")  # pragma: no cover
