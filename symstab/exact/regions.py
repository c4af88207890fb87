"""Stability conditions (Liénard–Chipart) and exact parameter regions.

Conditions: for a_n > 0, p is Hurwitz stable iff a_0, a_2, a_4, … > 0 and
Δ_{n−1}, Δ_{n−3}, … > 0 (Liénard–Chipart).  Each such quantity is homogeneous of
degree d in the coefficients; multiplying it by a_n when d is odd makes the same
list valid for either sign of a_n.

Regions in one parameter K: a boundary of the stable set can only be at a real zero
of a_0(K) (a root at λ = 0), of Δ_{n−1}(K) (by Orlando's formula Δ_{n−1} is, up to a
power of a_n, the product of λ_i + λ_j over pairs, so it vanishes when a root pair
crosses the imaginary axis) or of a_n(K) (the degree drops).  None of these points is
itself stable (a stable polynomial has a_0 a_n > 0 and Δ_{n−1} ≠ 0; points where the
degree drops are excluded), so the region is the union of the open intervals between
consecutive real zeros whose rational sample point is stable by exact inertia.

Where K enters affinely, p = P + K·Q (a gain), the crossings themselves are cheaper
than the roots of Δ_{n−1}: with p(s) = e(s², K) + s·o(s², K), a root ±iω crosses at K
iff y = −ω² is a common root of e_P + K e_Q and o_P + K o_Q, i.e. a negative root of
w = e_P o_Q − o_P e_Q (free of K), at K = −e_P(y)/e_Q(y).  Only the negative real roots
of w are boundaries (the positive ones are pairs ±√y on the real axis, which Δ_{n−1}
also vanishes at); their values are enclosed by ball evaluation, and defined exactly as
roots of R(K) = Res_y(w, e_P + K e_Q) (:func:`~.subresultants.linear_resultant`).  When
R is square-free its real roots are exactly the values at the real roots of w, which
numbers them without isolating the roots of R — the cost at n = 160, where R has
70,000-bit coefficients.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from ..errors import InputError
from ..input.limits import MAX_EXPANDED_TERMS, MAX_TABLE_DEGREE
from ..input.models import Polynomial
from ..results import Conditions, Verdict
from .balls import HAVE_FLINT
from .cauchy import inertia_of_coefficients, verdict_of
from .domain import integral_coefficients, simplified
from .isolation import flint_sign
from .minors import estimated_terms, hurwitz_matrix, last_minor, lienard_minors
from .realroots import (
    LazyQuadratic,
    LazyRoot,
    arb_to_fraction,
    gaps,
    real_roots,
    sign_at,
    simplest_between,
)
from .subresultants import linear_resultant

__all__ = ["lienard_chipart", "region_1d", "real_roots_of", "boundary_polynomials"]


def lienard_chipart(p: Polynomial, minors: list | None = None,
                    lead_positive: bool = False) -> Conditions:
    """Liénard–Chipart conditions of p, computed in ZZ or ZZ[params].

    ``minors``: Δ1..Δn of ``p.domain_coeffs`` in ``p.domain`` when the caller already has
    them (a regular symbolic Routh table); used when that ring is already integral.
    ``lead_positive``: the caller knows that stability requires a_n > 0 (the bilinear
    transform of a Schur polynomial with a positive leading coefficient): a_n > 0 is then
    one more condition and the others are not multiplied by a_n.
    """
    _check_degree(p)
    ic = integral_coefficients(p)
    ring = ic.ring
    n = p.degree
    reuse = minors is not None and ring == p.domain and tuple(ic.coeffs) == tuple(p.domain_coeffs)
    deltas = {k: minors[k - 1] for k in range(n - 1, 0, -2)} if reuse else \
        lienard_minors(ic.coeffs, ring, max_terms=MAX_EXPANDED_TERMS)
    items: list[tuple[str, object, int]] = []
    for k in range(0, n, 2):  # a_0, a_2, …, below a_n
        items.append((f"a{k}", ic.coeffs[n - k], 1))
    for k in range(n - 1, 0, -2):
        if k in deltas:
            items.append((f"minor {k}", deltas[k], k))
        else:  # too large to expand: det of the Hurwitz matrix of order k, as it is
            H = hurwitz_matrix([ring.to_sympy(c) for c in ic.coeffs])
            det = sp.Determinant(sp.ImmutableMatrix([row[:k] for row in H[:k]]))
            items.append((f"minor {k} (unexpanded determinant: an estimated "
                          f"{_estimate(deltas, n):.1e} terms)", det, k))
    an = ic.coeffs[0]
    an_expr = ring.to_sympy(an)
    if lead_positive and not (an_expr.is_positive or an_expr.is_negative):
        items.append(("a" + str(n), an, 0))
        an_expr = sp.Integer(1)  # from here on: as if a_n > 0
    known = an_expr.is_positive or an_expr.is_negative
    sign = ring.one if an_expr.is_positive or not known else -ring.one
    an_factor = simplified(an, ring)  # an_expr up to a positive constant
    factors: list[sp.Expr] = []
    kinds: list[str] = []
    for kind, f, d in items:
        if isinstance(f, sp.Determinant):
            g = f if ring.to_sympy(sign**d) == 1 else -f
            g = sp.Mul(an_factor, g) if not known and d % 2 else g
            factors.append(g)
            kinds.append(kind)
            continue
        g = simplified(f * sign**d, ring)
        if not known and d % 2:  # either sign of a_n: multiply odd-degree items by a_n
            g = an_factor * g
        if g.is_Number:
            if g > 0:
                continue
            return Conditions(p, (sp.Integer(0),), (kind,))
        g = _assume_positive(g, p)
        if g is sp.true:
            continue
        if g not in factors:
            factors.append(g)
            kinds.append(kind)
    return Conditions(p, tuple(factors), tuple(kinds))


def _estimate(deltas: dict, n: int) -> int:
    """The estimated terms of the Δ_{n−1} that was not expanded."""
    return estimated_terms(deltas[n - 5].terms(), deltas[n - 3].terms())


def _assume_positive(g: sp.Expr, p: Polynomial) -> sp.Expr:
    """Drop factors that the user declared positive (``Symbol(..., positive=True)``)."""
    if not any(s.is_positive or s.is_negative for s in p.params):
        return g  # nothing declared: skip the (costly) assumption queries
    if g.is_Mul:
        kept = [f for f in g.args if not f.is_positive]
        if len(kept) < len(g.args):
            return sp.Mul(*kept) if kept else sp.true
    return sp.true if g.is_positive else g


def real_roots_of(f: sp.Expr, x: sp.Symbol) -> list[sp.Expr]:
    """Exact distinct real roots (Rational, radicals or CRootOf) of a polynomial, sorted."""
    poly = sp.Poly(f, x)
    if poly.degree() <= 0:
        return []
    _, poly = poly.clear_denoms(convert=True)
    return [r.value for r in real_roots(poly)]


def boundary_polynomials(p: Polynomial) -> dict[str, sp.Expr]:
    """a_0, a_n and Δ_{n−1} of p as polynomials in its parameters (denominators cleared)."""
    _check_degree(p)
    ic = integral_coefficients(p)
    ring = ic.ring
    delta = last_minor(ic.coeffs, ring)
    to = ring.to_sympy
    return {"a0": to(ic.coeffs[-1]), "delta": to(delta), "an": to(ic.coeffs[0])}


def _check_degree(p: Polynomial) -> None:
    if p.degree > MAX_TABLE_DEGREE:
        raise InputError(f"Liénard–Chipart conditions of degree {p.degree} are beyond the "
                         f"documented limit {MAX_TABLE_DEGREE} (they are Hurwitz minors); "
                         "symstab.inertia and symstab.stability decide a numeric polynomial "
                         "exactly without them", value=p)


def _is_stable_at(p: Polynomial, param: sp.Symbol, value: sp.Rational) -> bool:
    coeffs = [sp.Rational(c.subs(param, value)) for c in p.coeffs]
    if coeffs[0] == 0:
        return False
    inertia, _ = inertia_of_coefficients(coeffs)
    return inertia.left == p.degree


def region_1d(p: Polynomial, param: sp.Symbol, method: str = "auto") -> sp.Set:
    """Exact set of values of ``param`` for which p is asymptotically stable.

    ``method``: ``"crossings"`` (p affine in the parameter, python-flint: the gain values
    at the negative roots of w, module docstring), ``"minor"`` (the real zeros of a_0,
    a_n and Δ_{n−1}), or ``"auto"`` (the first that applies) — the same set either way;
    the tests check one against the other.

    Examples
    --------
    >>> from symstab.input.models import Polynomial
    >>> s, K = sp.symbols("s K")
    >>> p = Polynomial((1, 3, 3, 1 + K), s, (K,))        # (s + 1)³ + K
    >>> region_1d(p, K), region_1d(p, K, method="minor")
    (Interval.open(-1, 8), Interval.open(-1, 8))
    """
    others = [s for s in p.params if s != param]
    if others:
        names = ", ".join(s.name for s in others)
        raise InputError(f"region in {param} needs the other parameters fixed ({names}); "
                         "give them with at=", value=p)
    if param not in p.params:
        stable = verdict_of(p) is Verdict.ASYMPTOTICALLY_STABLE
        return sp.S.Reals if stable else sp.S.EmptySet
    _check_degree(p)
    if method not in ("auto", "crossings", "minor"):
        raise ValueError(f"unknown method {method!r}")
    if HAVE_FLINT and method != "minor":
        parts = _affine_parts(p, param)
        found = None if parts is None else _affine_region(*parts)
        if found is not None:
            return found
    if method == "crossings":
        raise ValueError("the crossings route needs python-flint and a parameter that "
                         "enters affinely, without a root common to every value")
    bounds = boundary_polynomials(p)
    if bounds["a0"] == 0 or bounds["delta"] == 0:
        return sp.S.EmptySet
    product = sp.Poly(1, param)
    for f in bounds.values():
        product = product.lcm(sp.Poly(f, param))
    pieces = [sp.Interval.open(left, right)
              for left, right, sample in gaps(real_roots(product.sqf_part()))
              if _is_stable_at(p, param, sample)]
    return sp.Union(*pieces) if pieces else sp.S.EmptySet


def _affine_parts(p: Polynomial, param: sp.Symbol) -> tuple[list[int], list[int]] | None:
    """Integer P, Q (highest first) with p = c·(P + K·Q), c > 0; None unless affine."""
    P, Q = [], []
    for c in p.coeffs:
        if not c.is_polynomial(param):  # a rational function of the parameter
            return None
        poly = sp.Poly(c, param)
        if poly.degree() > 1 or not all(v.is_Rational for v in poly.all_coeffs()):
            return None
        a, b = poly.all_coeffs() if poly.degree() == 1 else (0, poly.as_expr())
        Q.append(sp.Rational(a))
        P.append(sp.Rational(b))
    scale = sp.ilcm(*(v.q for v in P + Q))
    return [int(v * scale) for v in P], [int(v * scale) for v in Q]


def _stable_sample(P: list[int], Q: list[int], k: Fraction) -> bool:
    coeffs = [a + k * b for a, b in zip(P, Q, strict=True)]
    if not (all(c > 0 for c in coeffs) or all(c < 0 for c in coeffs)):
        return False  # a stable polynomial has coefficients of one sign (and a_n ≠ 0)
    inertia, _ = inertia_of_coefficients([sp.Rational(c.numerator, c.denominator)
                                          for c in coeffs])
    return inertia.left == len(P) - 1


def _affine_region(P: list[int], Q: list[int]) -> sp.Set | None:
    """The stable set of P + K·Q from the crossings (module docstring); None where this
    route does not apply (a root common to every K, a value of K shared by two roots
    of w, …): the caller then takes Δ_{n−1}."""
    import flint

    fP, fQ = flint.fmpz_poly(P[::-1]), flint.fmpz_poly(Q[::-1])
    if fQ.is_zero() or fP.gcd(fQ).degree() > 0:  # a root common to every K
        return None
    low_p, low_q = P[::-1], Q[::-1]  # a_0, a_1, …
    eP, oP = flint.fmpz_poly(low_p[0::2]), flint.fmpz_poly(low_p[1::2])
    eQ, oQ = flint.fmpz_poly(low_q[0::2]), flint.fmpz_poly(low_q[1::2])
    w = eP * oQ - oP * eQ
    if w.degree() < 1:
        return None
    sqf = flint.fmpz_poly([1])
    for f, _ in w.factor_squarefree()[1]:
        sqf *= f
    w = sqf
    num, den = (eP, eQ) if w.gcd(eQ).degree() == 0 else (oP, oQ)
    if w.gcd(den).degree() > 0:
        return None  # a value without a denominator
    R = linear_resultant(w, num, den)
    factors = [] if R.is_zero() else R.factor()[1]
    if not factors or any(mult > 1 for _, mult in factors):
        return None  # the real roots of R need not all come from real roots of w
    values = _crossing_values(w, num, den)
    if values is None:
        return None
    polys = [f if f.leading_coefficient() > 0 else -f for f, _ in factors]
    lists = [[int(c) for c in f.coeffs()][::-1] for f in polys]  # highest first
    owner = []
    for lo, hi, _, _ in values:  # each enclosure holds exactly one (simple) root of R
        hits = [0] if len(polys) == 1 else \
            [i for i, f in enumerate(polys) if flint_sign(f, lo) * flint_sign(f, hi) < 0]
        if len(hits) != 1:
            return None
        owner.append(hits[0])
    for j, ((lo, hi, crossing, tight), i) in enumerate(zip(values, owner, strict=True)):
        if len(lists[i]) > 2:  # an irrational value: its intervals off 0 (as sympy's are)
            values[j] = (*_off(lists[i], lo, hi, [Fraction(0)]), crossing,
                         _off(lists[i], *tight, [Fraction(0)]))
    points = sorted({Fraction(-a, b) for a, b in ((P[-1], Q[-1]), (P[0], Q[0])) if b})
    edges: list[tuple] = []  # (lo, hi, value or (factor, index)), disjoint
    index = [0] * len(polys)
    for (lo, hi, crossing, _), i in zip(values, owner, strict=True):
        coeffs = lists[i]
        index[i] += 1
        if not crossing:
            continue
        if len(coeffs) == 2:
            edges.append((Fraction(-coeffs[1], coeffs[0]),) * 2 + (None,))
            continue
        edges.append((*_off(coeffs, lo, hi, points), (i, index[i] - 1)))
    edges += [(r, r, None) for r in points if not any(e[0] == r == e[1] for e in edges)]
    edges.sort(key=lambda e: e[0])
    x = sp.Dummy("x")
    intervals = {i: [v[3] for v, o in zip(values, owner, strict=True) if o == i]
                 for i in range(len(polys))}

    def value(edge) -> sp.Expr:
        lo, hi, root = edge
        if root is None:
            return sp.Rational(lo.numerator, lo.denominator)
        i, k = root
        coeffs = lists[i]
        if len(coeffs) == 3:  # radicals, as sympy writes them
            return LazyQuadratic(coeffs, x, k)()
        return LazyRoot(coeffs, x, k, intervals[i])()
    out = []
    for left, right in zip([None, *edges], [*edges, None], strict=True):
        lo = None if left is None else left[1]
        hi = None if right is None else right[0]
        if lo is not None and hi is not None and lo >= hi:
            continue  # a rational end shared by two sides: nothing between
        if _stable_sample(P, Q, simplest_between(lo, hi)):
            out.append(sp.Interval.open(sp.S.NegativeInfinity if left is None else value(left),
                                        sp.S.Infinity if right is None else value(right)))
    return sp.Union(*out) if out else sp.S.EmptySet


def _off(coeffs: list[int], lo: Fraction, hi: Fraction,
         points: list[Fraction]) -> tuple[Fraction, Fraction]:
    """The isolating interval of an irrational root of ``coeffs`` bisected until it holds
    none of the rational ``points``."""
    s_lo = sign_at(coeffs, lo) if any(lo <= r <= hi for r in points) else 0
    while any(lo <= r <= hi for r in points):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if sign_at(coeffs, mid) == s_lo else (lo, mid)
    return lo, hi


def _crossing_values(w, num, den, max_prec: int = 1 << 16):
    """(lo, hi, crossing, tight) for K = −num(y)/den(y) at every real root y of w,
    ascending and pairwise disjoint (rational bounds with few bits; ``tight``: the ball,
    narrower than 2^−60 of the value); ``crossing``: y < 0.  Balls at rising precision;
    None when they do not separate by ``max_prec``."""
    import flint

    old = flint.ctx.prec
    prec = 64
    try:
        while prec <= max_prec:
            flint.ctx.prec = prec
            found = []
            for y, _ in w.complex_roots():
                if not y.imag == 0:
                    continue
                y = y.real
                d = den(y)
                if 0 in d or (0 in y and not y.is_zero()):
                    break  # a value, or crossing or not, undecided at this precision
                k = -num(y) / d
                mid, rad = arb_to_fraction(k.mid()), arb_to_fraction(k.rad())
                tight = 2 * rad * 2**60 <= (1 if 0 in k else abs(mid))
                found.append((mid - rad, mid + rad, bool(y < 0), tight))
            else:
                found.sort()
                # apart, and each ball narrower than 2^−60 of its value: sympy evaluates
                # a CRootOf from the interval it is given, float() without refining
                if all(a[1] < b[0] for a, b in zip(found, found[1:], strict=False)) and \
                        all(f[3] for f in found):
                    return _widened(found)
            prec *= 4
        return None
    finally:
        flint.ctx.prec = old


def _widened(found):
    """The disjoint enclosures widened to the dyadics of fewest bits inside the gaps
    (each still holds exactly its value: no other value lies in a gap), never over 0."""
    seps = [simplest_between(a[1], b[0]) for a, b in zip(found, found[1:], strict=False)]
    out = []
    for i, (lo, hi, crossing, _) in enumerate(found):
        left = simplest_between(seps[i - 1] if i else None, lo)
        right = simplest_between(hi, seps[i] if i < len(seps) else None)
        if left < 0 < right:
            left, right = lo, hi
        out.append((left, right, crossing, (lo, hi)))
    return out
