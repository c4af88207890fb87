"""Hurwitz minors, fraction-free: the arithmetic shared by Routh tables, Hurwitz
matrices and stability regions.

The minors Δ1..Δn are the pivots of the fraction-free Routh recursion (rows G_0, G_1, …
of λ^n, λ^(n−1), …)::

    G_{i+1}[j] = (G_i[0] G_{i−1}[j+1] − G_{i−1}[0] G_i[j+1]) / d_i,
    d_1 = d_2 = 1,  d_i = G_{i−2}[0]  (i ≥ 3),

whose divisions are exact; when a pivot vanishes identically the remaining minors are
determinants over the coefficient domain (sympy ``DomainMatrix``).  Δ_{n−1} alone (the
boundary of a one-parameter region) has a faster route: :func:`last_minor`.
"""

from __future__ import annotations

from sympy.polys.domains import Domain
from sympy.polys.matrices import DomainMatrix

from .balls import HAVE_FLINT
from .domain import fast_ring

__all__ = ["split_parity", "ff_rows", "hurwitz_matrix", "ring_minors", "last_minor",
           "lienard_minors", "estimated_terms"]


def split_parity(coeffs) -> tuple[list, list]:
    """Coefficients (highest degree first) at even and odd places: the first two rows."""
    even, odd = list(coeffs[0::2]), list(coeffs[1::2])
    return even, odd


def ff_rows(coeffs, ring: Domain, stop: int | None = None) -> tuple[list[list], bool]:
    """Fraction-free Routh rows over ``ring``; stops at the first zero pivot, or after row
    ``stop`` (whose pivot is Δ_stop).

    Returns the rows computed and whether the table is regular (every pivot computed is
    non-zero).

    Examples
    --------
    >>> import sympy as sp
    >>> rows, regular = ff_rows([sp.ZZ(1), sp.ZZ(3), sp.ZZ(3), sp.ZZ(2)], sp.ZZ)
    >>> [r[0] for r in rows], regular
    ([1, 3, 7, 14], True)
    """
    n = len(coeffs) - 1
    rows = list(split_parity(coeffs))
    zero = ring.zero
    if ring.is_zero(rows[1][0]) if rows[1] else True:
        return rows[:1], False
    for i in range(1, n if stop is None else min(n, stop)):
        prev, cur = rows[i - 1], rows[i]
        d = rows[i - 2][0] if i >= 3 else ring.one
        width = (n - i - 1) // 2 + 1
        nxt = []
        for j in range(width):
            a = prev[j + 1] if j + 1 < len(prev) else zero
            b = cur[j + 1] if j + 1 < len(cur) else zero
            value = cur[0] * a - prev[0] * b
            nxt.append(ring.exquo(value, d) if i >= 3 else value)
        rows.append(nxt)
        if ring.is_zero(nxt[0]):
            return rows, False
    return rows, True


def hurwitz_matrix(coeffs: list) -> list[list]:
    """The n × n Hurwitz matrix of coefficients given highest degree first.

    Row i, column j holds a_{n−(2j−i+1)} (zero outside 0..n).

    Examples
    --------
    >>> hurwitz_matrix([1, 2, 3, 4])
    [[2, 4, 0], [1, 3, 0], [0, 2, 4]]
    """
    n = len(coeffs) - 1
    zero = coeffs[0] * 0
    return [[coeffs[2 * j - i + 1] if 0 <= 2 * j - i + 1 <= n else zero for j in range(n)]
            for i in range(n)]


def ring_minors(coeffs, ring) -> list:
    """Δ1..Δn as elements of ``ring`` (fraction-free recursion, determinants as fallback)."""
    n = len(coeffs) - 1
    fast, to, back = fast_ring(ring)
    rows, regular = ff_rows([to(c) for c in coeffs], fast)
    minors = [back(rows[i][0]) for i in range(1, len(rows))]
    if not regular or len(minors) < n:
        H = DomainMatrix(hurwitz_matrix(list(coeffs)), (n, n), ring)
        for k in range(len(minors) + 1, n + 1):
            minors.append(H[:k, :k].det())
    return minors[:n]


#: from this degree on, Δ_{n−1} in one parameter is interpolated from resultants
INTERPOLATE_FROM = 16


def last_minor(coeffs, ring):
    """Δ_{n−1} as an element of ``ring`` (the boundary of the stability region).

    In one parameter K with python-flint, from Orlando's identity
    Δ_{n−1} = (−1)^⌊n/4⌋ Res_x(e, o), p(s) = e(s²) + s·o(s²) (the Sylvester matrix of e
    and o is the Hurwitz matrix of order n − 1 with its rows permuted): the integer
    resultants at K = 0, 1, …, d (d the degree bound) and Newton interpolation — 6× faster
    than the fraction-free table at n = 120, whose entries carry every intermediate
    power of K.  Otherwise the table's pivot (:func:`ring_minors`).

    Examples
    --------
    >>> import sympy as sp
    >>> R = sp.ZZ[sp.Symbol("K")]
    >>> K = R.gens[0]
    >>> last_minor([R(1), R(3), R(3), 1 + K], R)       # s³ + 3s² + 3s + 1 + K
    -K + 8
    >>> c = [R(sp.binomial(20, k)) for k in range(21)]  # (s + 1)^20 + K: interpolated
    >>> c[-1] += K
    >>> last_minor(c, R) == ring_minors(c, R)[-2]
    True
    """
    n = len(coeffs) - 1
    if n < INTERPOLATE_FROM or not _univariate_flint(ring):
        return ring.one if n == 1 else ring_minors(coeffs, ring)[n - 2]
    import flint

    fast, to, back = fast_ring(ring)
    a = [to(c) for c in reversed(coeffs)]  # a_0 … a_n as fmpz_poly in K
    even, odd = a[0::2], a[1::2]
    if even[-1].is_zero() or odd[-1].is_zero():  # formal degree drops: the table
        return ring_minors(coeffs, ring)[n - 2]
    bound = (len(odd) - 1) * max(c.degree() for c in even) + \
        (len(even) - 1) * max(c.degree() for c in odd)
    values = []
    for k in range(bound + 1):
        ek, ok = [c(k) for c in even], [c(k) for c in odd]
        if ek[-1] == 0 or ok[-1] == 0:  # the resultant at k is not the Sylvester one
            return ring_minors(coeffs, ring)[n - 2]
        values.append(int(flint.fmpz_poly(ek).resultant(flint.fmpz_poly(ok))))
    # Newton form at 0, 1, …, d: the k-th forward difference over k! (exact: integer
    # coefficients), then Horner in the falling-factorial basis
    newton = []
    fact = 1
    for k in range(bound + 1):
        if k:
            fact *= k
        newton.append(values[0] // fact)
        assert values[0] % fact == 0
        values = [values[i + 1] - values[i] for i in range(len(values) - 1)]
    poly = flint.fmpz_poly([newton[-1]])
    for k in range(bound - 1, -1, -1):
        poly = poly * flint.fmpz_poly([-k, 1]) + newton[k]
    return back(_orlando_sign(n) * poly)


#: from this degree on, the Liénard–Chipart minors of a multivariate ring take
#: Δ_{n−1} from a resultant and stop the table at Δ_{n−3}
RESULTANT_FROM = 10
#: ... when the ring has at least this many parameters: with fewer, the table's last two
#: rows cost less than the resultant (0.26 s against 0.59 s for the degree-24 Cayley
#: polynomial of a Jury test in two parameters; the generic degree-13 polynomial, 14
#: parameters: 5.8 s against 2.7 s)
RESULTANT_PARAMETERS = 4


def lienard_minors(coeffs, ring, max_terms: int | None = None) -> dict[int, object]:
    """Δ_k for k = n − 1, n − 3, … ≥ 1 (the minors of the Liénard–Chipart criterion) as
    elements of ``ring``.

    ``max_terms``: on the resultant route, Δ_{n−1} is left out (the caller writes it as
    a determinant) when its size, estimated as T(n−3)²/T(n−5) from the terms T of the
    two minors below it, passes this.

    The table's last two rows are its largest (Δ_{n−1} of the generic polynomial has
    14,869 terms at n = 13); with python-flint and at least ``RESULTANT_PARAMETERS``
    parameters, the table stops at Δ_{n−3} and Δ_{n−1} comes from Orlando's identity
    (−1)^⌊n/4⌋ Res_x(e, o), one ``fmpz_mpoly`` resultant — 4× faster at n = 12–13.
    Otherwise the full table.

    Examples
    --------
    >>> import sympy as sp
    >>> R = sp.ZZ[sp.symbols("a0:12")]
    >>> c = list(reversed(R.gens))                        # the generic degree-11 polynomial
    >>> fast = lienard_minors(c, R)
    >>> slow = ring_minors(c, R)
    >>> all(fast[k] == slow[k - 1] for k in fast), sorted(fast)
    (True, [2, 4, 6, 8, 10])
    """
    n = len(coeffs) - 1
    wanted = list(range(n - 1, 0, -2))
    multi = (HAVE_FLINT and ring.is_PolynomialRing and ring.domain.is_ZZ
             and len(ring.symbols) >= RESULTANT_PARAMETERS)
    fast, to, back = fast_ring(ring)
    if n < RESULTANT_FROM or not multi:
        rows, regular = ff_rows([to(c) for c in coeffs], fast, stop=n - 1)
        if regular and len(rows) > n - 1:  # only the wanted pivots leave the fast ring
            return {k: back(rows[k][0]) for k in wanted}
        minors = ring_minors(coeffs, ring)
        return {k: minors[k - 1] for k in wanted}
    a = [to(c) for c in reversed(coeffs)]  # a_0 … a_n
    even, odd = a[0::2], a[1::2]
    rows, regular = ff_rows([to(c) for c in coeffs], fast, stop=n - 3)
    if not regular or even[-1].is_zero() or odd[-1].is_zero():
        minors = ring_minors(coeffs, ring)
        return {k: minors[k - 1] for k in wanted}
    out = {k: back(rows[k][0]) for k in wanted if k <= n - 3}
    if max_terms is None or estimated_terms(rows[n - 5][0], rows[n - 3][0]) <= max_terms:
        out[n - 1] = _orlando(even, odd, fast, back, n)
    return out


def estimated_terms(lower, upper) -> int:
    """T(upper)²/T(lower): the terms of the minor two steps above ``upper`` if the
    growth from ``lower`` to ``upper`` goes on (a lower estimate: it accelerates)."""
    a, b = max(1, len(lower)), len(upper)
    return b * b // a


def _orlando(even, odd, fast, back, n: int):
    """Δ_{n−1} = (−1)^⌊n/4⌋ Res_x(e, o) for coefficient lists (lowest first) in the
    fmpz_mpoly ring ``fast``: the resultant in a context with one more variable."""
    import flint

    names = tuple(fast.ctx.names()) + ("x_res",)
    ctx = flint.fmpz_mpoly_ctx.get(names, "lex")
    k = len(names) - 1

    def lift(p, shift: int):
        return ctx.from_dict({(*m, shift): int(c) for m, c in p.to_dict().items()})

    e = sum((lift(c, j) for j, c in enumerate(even)), ctx.from_dict({}))
    o = sum((lift(c, j) for j, c in enumerate(odd)), ctx.from_dict({}))
    r = _orlando_sign(n) * e.resultant(o, names[-1])
    flat = fast.ctx.from_dict({m[:k]: int(c) for m, c in r.to_dict().items()})
    return back(flat)


def _orlando_sign(n: int) -> int:
    """Δ_{n−1} = (−1)^⌊n/4⌋ Res_x(e, o) for p(s) = e(s²) + s·o(s²) of degree n."""
    return -1 if (n // 4) % 2 else 1


def _univariate_flint(ring) -> bool:
    return bool(HAVE_FLINT and ring.is_PolynomialRing and ring.domain.is_ZZ
                and len(ring.symbols) == 1)
