"""Exact inertia of real polynomials without a Routh table.

The roots of p that are symmetric about the origin (in particular every root on
the imaginary axis) are those of g = gcd(p(λ), p(−λ)); g is even or odd,
g = λ^k B(λ²), and its imaginary-axis roots are λ = 0 (k times) and ±i√|μ| for the
negative real roots μ of B, counted exactly by Sturm sequences.  The rest, q = p/g,
has coprime u(ω) = Re q(iω), v(ω) = Im q(iω), and its right-half-plane count follows
from the Cauchy index of v/u (even degree) or u/v (odd degree), computed from the
sign variations of a Sturm sequence at ±∞.

All arithmetic is in QQ through :class:`sympy.Poly` (python-flint underneath when
installed).  A certified ball-arithmetic Routh pass (:mod:`.balls`) decides the
regular cases first.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction

import sympy as sp

from ..results import Inertia, Verdict, verdict_from_inertia
from .balls import HAVE_FLINT, routh_right_count
from .isolation import sign_variations

__all__ = ["complex_inertia", "inertia_of_coefficients", "axis_roots", "cauchy_inertia"]

_W = sp.Dummy("w")


def _sign_at_infinity(p: sp.Poly, negative: bool) -> int:
    lc = p.LC()
    s = 1 if lc > 0 else -1
    return -s if negative and p.degree() % 2 else s


def cauchy_index(num: sp.Poly, den: sp.Poly) -> int:
    """Cauchy index of num/den over (−∞, +∞) from a Sturm sequence.

    Examples
    --------
    >>> w = sp.Symbol("w")
    >>> cauchy_index(sp.Poly(1, w), sp.Poly(w, w))
    1
    """
    chain = [den, num]
    while not chain[-1].is_zero:
        chain.append(-chain[-2].rem(chain[-1]))
    chain.pop()
    low = sign_variations([_sign_at_infinity(p, True) for p in chain])
    high = sign_variations([_sign_at_infinity(p, False) for p in chain])
    return low - high


def _real_imag_parts(q: sp.Poly) -> tuple[sp.Poly, sp.Poly]:
    """u(ω), v(ω) with q(iω) = u + i v, for q with rational coefficients."""
    coeffs = q.all_coeffs()[::-1]  # a_0, a_1, ...
    u = [0] * len(coeffs)
    v = [0] * len(coeffs)
    for k, a in enumerate(coeffs):
        sign = 1 if k % 4 in (0, 1) else -1
        (u if k % 2 == 0 else v)[k] = sign * a
    return (sp.Poly(u[::-1], _W, domain=sp.QQ), sp.Poly(v[::-1], _W, domain=sp.QQ))


def axis_roots(g: sp.Poly) -> tuple[int, int, bool]:
    """For an even or odd polynomial g: (imaginary count, pairs off the axis, simple).

    ``pairs`` counts pairs {r, −r} with r off the imaginary axis (one left root,
    one right root each); ``simple`` says whether every imaginary-axis root is
    simple.
    """
    x = g.gen
    k = 0
    coeffs = g.all_coeffs()
    while coeffs and coeffs[-1] == 0:
        coeffs.pop()
        k += 1
    even = coeffs[::-1][0::2][::-1]  # B(μ) with h(λ) = B(λ²)
    B = sp.Poly(even, x, domain=sp.QQ)
    imaginary, simple = k, k <= 1
    for factor, mult in B.sqf_list()[1]:
        negative = factor.count_roots(None, 0)
        imaginary += 2 * mult * negative
        if negative and mult > 1:
            simple = False
    pairs = B.degree() - (imaginary - k) // 2
    return imaginary, pairs, simple


def symmetric_split(p: sp.Poly) -> tuple[int, int, bool, sp.Poly]:
    """Split p = g·q with g = gcd(p(λ), p(−λ)): (imaginary, pairs, simple) of g, and q.

    g holds every imaginary-axis root of p (with multiplicity) and the pairs {r, −r}
    off the axis (one right root each); q has no two roots symmetric about 0.
    """
    x = p.gen
    if HAVE_FLINT:  # gcd and exact division in C (sympy's took 1.5 s at degree 500)
        import flint

        ints = _integer_coefficients(p.all_coeffs())
        f = flint.fmpz_poly(ints[::-1])
        g = f.gcd(_mirror(f))
        if g.degree() == 0:
            return 0, 0, True, p
        q = f / g  # exact
        gp = sp.Poly.from_list([int(c) for c in reversed(g.coeffs())], x, domain=sp.QQ)
        qp = sp.Poly.from_list([int(c) for c in reversed(q.coeffs())], x, domain=sp.QQ)
        imaginary, pairs, simple = axis_roots(gp)
        return imaginary, pairs, simple, qp
    n = p.degree()
    mirrored = [c if (n - k) % 2 == 0 else -c for k, c in enumerate(p.all_coeffs())]
    g = p.gcd(sp.Poly.from_list(mirrored, x, domain=sp.QQ))
    if g.degree() == 0:
        return 0, 0, True, p
    imaginary, pairs, simple = axis_roots(g)
    return imaginary, pairs, simple, p.quo(g)


def _mirror(f):
    """f(−x) for a python-flint fmpz_poly."""
    import flint

    return flint.fmpz_poly([c if k % 2 == 0 else -c for k, c in enumerate(f.coeffs())])


def has_symmetric_roots(ints: list[int]) -> bool:
    """Whether p(λ) and p(−λ) share a root (an imaginary-axis root or a pair ±r), for
    integer coefficients highest first — one gcd in python-flint.  Without python-flint
    the answer is True, so that callers take the general (exact) path."""
    if not HAVE_FLINT:
        return True
    import flint

    f = flint.fmpz_poly(ints[::-1])
    return f.gcd(_mirror(f)).degree() > 0


def cauchy_inertia(p: sp.Poly, *, use_balls: bool = False,
                   use_flint: bool | None = None) -> tuple[Inertia, bool]:
    """Exact inertia of p (rational coefficients) and whether its axis roots are simple.

    With ``use_balls``, the part q = p/g without symmetric roots is first counted by
    the certified ball Routh pass (it rarely has a zero pivot), and by the Cauchy
    index only where that pass cannot certify.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> cauchy_inertia(sp.Poly((x**2 + 1) * (x - 2) * (x + 3), x))
    (Inertia(left=1, imaginary=2, right=1), True)
    """
    imaginary, pairs, simple, q = symmetric_split(p)
    m = q.degree()
    if m == 0:
        return Inertia(pairs, imaginary, pairs), simple
    found = None
    if use_balls and m < p.degree():
        found = routh_right_count(_integer_coefficients(q.all_coeffs()), use_flint=use_flint)
    if found is not None:
        right = found[0]
    else:
        u, v = _real_imag_parts(q)
        diff = -cauchy_index(v, u) if m % 2 == 0 else cauchy_index(u, v)  # left − right
        right = (m - diff) // 2
    return Inertia(pairs + m - right, imaginary, pairs + right), simple


def _integer_coefficients(coeffs: Sequence) -> list[int]:
    fracs = [Fraction(int(r.p), int(r.q)) for r in map(sp.Rational, coeffs)]
    lcm = math.lcm(*[f.denominator for f in fracs])
    return [int(f * lcm) for f in fracs]


#: degrees from which a polynomial is split into square-free factors first (flint)
SQUARE_FREE_FROM = 12


def _square_free_inertia(ints: list[int], method: str,
                         use_flint: bool | None) -> tuple[Inertia, bool] | None:
    """The inertia from the square-free factors p = c·∏ f_k^k (flint's
    ``factor_squarefree``), each counted once and multiplied: a repeated root costs the
    tables nothing, and a root on the axis of multiplicity > 1 is not simple.  None when
    p is square-free already."""
    import flint

    _, factors = flint.fmpz_poly(ints[::-1]).factor_squarefree()
    if all(e == 1 for _, e in factors):
        return None
    left = imaginary = right = 0
    simple = True
    for f, e in factors:
        inert, ok = inertia_of_coefficients([int(c) for c in f.coeffs()][::-1],
                                            method=method, use_flint=use_flint)
        left, imaginary, right = (left + e * inert.left, imaginary + e * inert.imaginary,
                                  right + e * inert.right)
        simple = simple and ok and (e == 1 or inert.imaginary == 0)
    return Inertia(left, imaginary, right), simple


def inertia_of_coefficients(coeffs: Sequence, *, method: str = "auto",
                            use_flint: bool | None = None) -> tuple[Inertia, bool]:
    """Exact inertia of a polynomial with rational coefficients, highest degree first.

    ``method="auto"`` tries the certified ball Routh pass and falls back to
    :func:`cauchy_inertia`; ``"cauchy"`` goes straight to the exact method.
    """
    ints = _integer_coefficients(coeffs)
    n = len(ints) - 1
    if HAVE_FLINT and n >= SQUARE_FREE_FROM:
        split = _square_free_inertia(ints, method, use_flint)
        if split is not None:
            return split
    if method == "auto" and ints[-1] != 0 and not (HAVE_FLINT and has_symmetric_roots(ints)):
        # symmetric roots make a zero pivot no ball certifies: split them off first
        found = routh_right_count(ints, use_flint=use_flint)
        if found is not None:
            right = found[0]
            return Inertia(n - right, 0, right), True
    return cauchy_inertia(sp.Poly(ints, sp.Dummy("x"), domain=sp.QQ),
                          use_balls=method == "auto", use_flint=use_flint)


def complex_inertia(coeffs: Sequence) -> Inertia:
    """Exact inertia of a polynomial with Gaussian-rational coefficients (highest degree
    first): p·p̄ (p̄ with conjugated coefficients) has real coefficients and the roots of
    p with their conjugates — the same real parts — so each of its counts is twice p's.

    >>> import sympy as sp
    >>> complex_inertia([1, -sp.I])          # s − i: the root i on the axis
    Inertia(left=0, imaginary=1, right=0)
    >>> complex_inertia([1, 1 + sp.I, 2])
    Inertia(left=2, imaginary=0, right=0)
    """
    x = sp.Dummy("x")
    cs = [sp.nsimplify(c) for c in coeffs]
    p = sp.Poly(cs, x, domain=sp.QQ_I)
    q = p * sp.Poly([sp.conjugate(c) for c in cs], x, domain=sp.QQ_I)
    real = [sp.re(c) for c in q.all_coeffs()]
    if any(sp.im(c) != 0 for c in q.all_coeffs()):  # pragma: no cover - p·p̄ is real
        raise ArithmeticError("p times its conjugate is not real")
    inert, _ = inertia_of_coefficients(real)
    return Inertia(inert.left // 2, inert.imaginary // 2, inert.right // 2)


def verdict_of(p) -> Verdict:
    """The exact verdict for a numeric :class:`~symstab.input.models.Polynomial`."""
    inertia, simple = inertia_of_coefficients(p.coeffs)
    return verdict_from_inertia(inertia, simple)
