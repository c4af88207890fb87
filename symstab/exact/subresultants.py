"""Principal subresultant coefficients over any coefficient ring (parameters allowed).

psc_j(f, g) is the determinant of the Sylvester submatrix of order m + n − 2j (deg f = m,
deg g = n, formal degrees); f and g have a common factor of degree ≥ k iff
psc_0 = … = psc_{k−1} = 0 (with non-vanishing leading coefficients).  psc_0 is the
resultant.
"""

from __future__ import annotations

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from .balls import HAVE_FLINT

__all__ = ["psc", "resultant", "linear_resultant", "newton_interpolation", "word_primes"]


def psc(f: list, g: list, j: int) -> sp.Expr:
    """psc_j of two polynomials given by coefficient lists (highest degree first, the
    formal degrees ``len − 1``).

    >>> x, a = sp.symbols("x a")
    >>> psc([1, 0, -1], [1, a], 0)   # Res(x² − 1, x + a) = a² − 1
    a**2 - 1
    >>> psc([1, 3, 2], [1, 4, 3], 1)  # (x+1)(x+2), (x+1)(x+3): degree-1 gcd, psc_0 = 0
    1
    """
    m, n = len(f) - 1, len(g) - 1
    if j > min(m, n) or j < 0:
        raise ValueError("j out of range")
    size = m + n - 2 * j
    rows = []
    for i in range(n - j):  # x^(n-j-1-i) f
        rows.append([0] * i + list(f) + [0] * (size - i - m - 1))
    for i in range(m - j):  # x^(m-j-1-i) g
        rows.append([0] * i + list(g) + [0] * (size - i - n - 1))
    # keep the leading `size` columns (the powers x^(m+n-j-1) … x^j)
    if not size:
        return sp.Integer(1)
    # the determinant over the polynomial ring of the entries (fraction-free Bareiss on
    # sparse polynomials), not Berkowitz on expressions expanded at every step
    M = DomainMatrix.from_Matrix(sp.Matrix([r[:size] for r in rows]))
    if M.domain.is_EX:  # pragma: no cover - entries outside a polynomial ring
        return sp.expand(M.to_Matrix().det(method="berkowitz"))
    return sp.expand(M.domain.to_sympy(M.det()))


def resultant(f: sp.Expr, g: sp.Expr, x: sp.Symbol) -> sp.Expr:
    """Res_x(f, g) of two polynomials with rational coefficients in x and any other
    symbols, expanded — by python-flint's multivariate resultant (``fmpq_mpoly``) when
    installed, sympy's subresultant PRS otherwise.

    >>> x, k = sp.symbols("x k")
    >>> resultant(x**2 - 2, x + k, x)
    k**2 - 2
    """
    gens = [x, *sorted((f.free_symbols | g.free_symbols) - {x}, key=lambda v: v.name)]
    if not HAVE_FLINT:
        return sp.expand(sp.resultant(f, g, x))
    import flint

    names = tuple(f"v{i}" for i in range(len(gens)))
    ctx = flint.fmpq_mpoly_ctx.get(names, "lex")

    def mp(e):
        terms = sp.Poly(e, *gens, domain=sp.QQ).terms()
        return ctx.from_dict({m: flint.fmpq(int(c.numerator), int(c.denominator))
                              for m, c in terms})
    r = mp(f).resultant(mp(g), names[0])
    out = sp.Integer(0)
    for monom, c in r.to_dict().items():
        term = sp.Rational(int(c.p), int(c.q))
        for v, e in zip(gens, monom, strict=True):
            if e:
                term *= v**e
        out += term
    return out


def newton_interpolation(values: list[int]):
    """The integer polynomial (python-flint ``fmpz_poly``) of degree < len(values) taking
    ``values[k]`` at k = 0, 1, …: the k-th forward difference over k! (exact: an integer
    polynomial has integer Newton coefficients), then Horner in the falling-factorial
    basis.

    >>> newton_interpolation([1, 2, 5, 10])      # k² + 1
    x^2 + 1
    """
    import flint

    newton = []
    fact = 1
    values = list(values)
    for k in range(len(values)):
        if k:
            fact *= k
        q, r = divmod(values[0], fact)
        if r:
            raise ValueError("the values are not those of an integer polynomial")
        newton.append(q)
        values = [values[i + 1] - values[i] for i in range(len(values) - 1)]
    poly = flint.fmpz_poly([newton[-1]])
    for k in range(len(newton) - 2, -1, -1):
        poly = poly * flint.fmpz_poly([-k, 1]) + newton[k]
    return poly


_PRIMES: list[int] = []


def word_primes(count: int) -> list[int]:
    """The ``count`` largest primes below 2^62 (proved prime by flint), descending.

    >>> len(word_primes(3)), all(p < 2**62 for p in word_primes(3))
    (3, True)
    """
    import flint

    p = _PRIMES[-1] - 2 if _PRIMES else (1 << 62) - 1
    while len(_PRIMES) < count:
        if flint.fmpz(p).is_prime():
            _PRIMES.append(p)
        p -= 2
    return _PRIMES[:count]


def _log2_upper(x) -> int:
    """An integer ≥ log2 of the upper end of the non-negative arb ball x."""
    bits = 0
    for part in (x.mid(), x.rad()):
        man, exp = part.man_exp()
        bits = max(bits, int(man).bit_length() + int(exp))
    return bits + 1


def _crt(residues: list[list[int]], primes: list[int]) -> list[int]:
    """Integers with the given residues modulo the primes (symmetric range), one list of
    residues per prime, combined pairwise up a product tree (flint ``fmpz``)."""
    import flint

    level = [([flint.fmpz(r) for r in res], flint.fmpz(p)) for res, p in zip(residues, primes,
                                                                            strict=True)]
    while len(level) > 1:
        nxt = []
        for i in range(0, len(level) - 1, 2):
            (a, m1), (b, m2) = level[i], level[i + 1]
            inv = flint.fmpz(pow(int(m1 % m2), -1, int(m2)))
            nxt.append(([x + m1 * (((y - x) * inv) % m2) for x, y in zip(a, b, strict=True)],
                        m1 * m2))
        if len(level) % 2:
            nxt.append(level[-1])
        level = nxt
    values, modulus = level[0]
    half = modulus // 2
    return [int(v - modulus) if v > half else int(v) for v in values]


def linear_resultant(w, num, den):
    """R(k) = Res_y(w, num + k·den) for integer polynomials (python-flint ``fmpz_poly``
    in y; w square-free of positive degree) — the polynomial whose roots are the values
    −num/den at the roots of w.

    By evaluation at k = 0 … deg w modulo word primes, the Chinese remainder theorem and
    Newton interpolation over the integers.  The number of primes comes from a certified
    bound on the values, Res(w, h) = lc(w)^m ∏ h(y_j) over the roots y_j of w enclosed by
    flint's complex-root balls: about the size of the answer, where the Hadamard bound of
    the Sylvester matrix (flint's ``resultant`` at each point) is 1.7 times larger.  It
    replaces the subresultant chain over Z[k], which takes minutes at degree 60.

    >>> import flint
    >>> w = flint.fmpz_poly([-2, 0, 1])               # y² − 2
    >>> linear_resultant(w, flint.fmpz_poly([0, 1]), flint.fmpz_poly([1]))   # k² − 2
    x^2 + (-2)
    """
    import flint

    d = w.degree()
    m = max(num.degree(), den.degree())
    if d < 1 or m < 0:
        raise ValueError("w must have positive degree and num + k·den must not vanish")
    bits = m * int(abs(w.leading_coefficient())).bit_length()
    for y, mult in w.complex_roots():
        if mult != 1:
            raise ValueError("w must be square-free")
        bits += _log2_upper(abs(num(y)) + d * abs(den(y)))
    count = (bits + 2) // 61 + 1
    primes, residues = [], []
    w_c, n_c, d_c = ([int(c) for c in f.coeffs()] for f in (w, num, den))
    for p in word_primes(count + 8):
        lw = int(w.leading_coefficient()) % p
        if not lw:
            continue
        W = flint.nmod_poly([c % p for c in w_c], p)
        N = flint.nmod_poly([c % p for c in n_c], p)
        D = flint.nmod_poly([c % p for c in d_c], p)
        row = []
        for k in range(d + 1):
            h = N + D * k
            deg = h.degree()
            if deg < 0:
                row.append(0)
                continue
            # the Sylvester resultant at the formal degree m: lc(w)^(m − deg h) more
            row.append(int(W.resultant(h)) * pow(lw, m - deg, p) % p)
        primes.append(p)
        residues.append(row)
        if len(primes) == count:
            break
    else:  # pragma: no cover - 8 spare primes all dividing lc(w)
        raise ArithmeticError("too many primes divide the leading coefficient")
    return newton_interpolation(_crt(residues, primes))
