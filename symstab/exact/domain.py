"""Coefficient domains: a polynomial's coefficients as elements of an exact ring.

Tables are computed fraction-free over the polynomial ring R = ZZ or ZZ[params]
(rational and rational-function coefficients are first multiplied by a common
denominator, which changes no root); field arithmetic (QQ, QQ(params), and QQ(ε)
for the ε-method) is used only where a special case needs it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from sympy.core import basic
from sympy.core.basic import _args_sortkey
from sympy.polys.domains import Domain

from ..input.models import Polynomial
from .balls import HAVE_FLINT

__all__ = ["IntegralCoefficients", "integral_coefficients", "limit_sign", "ring_factors",
           "simplified", "fast_ring", "FACTOR_TERMS"]


@dataclass(frozen=True)
class IntegralCoefficients:
    """Coefficients (highest degree first) in a ring R with exact division."""

    ring: Domain
    coeffs: tuple
    params: tuple[sp.Symbol, ...]


def integral_coefficients(p: Polynomial) -> IntegralCoefficients:
    """Clear denominators: the coefficients of c·p in ZZ or ZZ[params], c ≠ 0.

    Examples
    --------
    >>> from symstab.input.parse import as_polynomial
    >>> integral_coefficients(as_polynomial("s^2/2 + K s/3 + 1", var="s")).coeffs
    (3, 2*K, 6)
    """
    if not p.params:
        fracs = [sp.Rational(c) for c in p.coeffs]
        lcm = sp.ilcm(*[f.q for f in fracs]) if len(fracs) > 1 else fracs[0].q
        return IntegralCoefficients(sp.ZZ, tuple(sp.ZZ(int(f * lcm)) for f in fracs), ())
    expr = sp.together(p.as_expr())
    num, _den = sp.fraction(expr)
    poly = sp.Poly(num, p.var, *p.params)
    _, poly = poly.clear_denoms(convert=True)
    ring = sp.ZZ[p.params]
    n = p.degree
    terms: list = [ring.zero] * (n + 1)
    gens = ring.gens
    for monom, coeff in poly.terms():
        k, rest = monom[0], monom[1:]
        term = ring(int(coeff))
        for g, e in zip(gens, rest, strict=True):
            if e:
                term *= g**e
        terms[n - k] += term
    return IntegralCoefficients(ring, tuple(terms), p.params)


def limit_sign(x, domain: Domain, sign=None) -> int:
    """Sign of a number, or of a rational function of ε as ε → 0+ (K(ε) elements); the
    signs of K's nonzero numbers by ``sign`` (default: comparison, for ℚ)."""
    sign = sign or _rational_sign
    if domain.is_FractionField:
        return _lowest_sign(x.numer, sign) * _lowest_sign(x.denom, sign)
    if domain.is_PolynomialRing:
        return _lowest_sign(x, sign)
    return sign(x) if x else 0


def _rational_sign(c) -> int:
    return 1 if c > 0 else -1


def _lowest_sign(poly, sign) -> int:
    if not poly:
        return 0
    monom, coeff = min(poly.terms(), key=lambda t: t[0])
    return sign(coeff)


FACTOR_TERMS = 40


def expr_of(ring: Domain, x) -> sp.Expr:
    """``ring.to_sympy(x)``, memoised for polynomial rings (the same minors are shown in
    the table, the pivot list and the conditions; building large sympy expressions is
    the dominant cost of a symbolic table)."""
    if ring.is_PolynomialRing:
        return _expr_cached(ring, frozenset(x.items()))
    return ring.to_sympy(x)


@lru_cache(maxsize=2048)
def _expr_cached(ring: Domain, items: frozenset) -> sp.Expr:
    if ring.domain.is_ZZ or ring.domain.is_QQ:
        return poly_expr(ring.ring.symbols, items, ring.domain)
    return ring.to_sympy(ring.ring.from_dict(dict(items)))


_UNKNOWN = len(basic.ordering_of_classes) + 1
_CLASS_KEYS: dict[type, tuple] = {}


def _class_key(cls: type) -> tuple:
    """The place of a class in ``Basic.compare``'s order (``_cmp_name``)."""
    key = _CLASS_KEYS.get(cls)
    if key is None:
        name = cls.__name__
        try:
            key = (basic.ordering_of_classes.index(name), "")
        except ValueError:
            key = (_UNKNOWN, name)
        _CLASS_KEYS[cls] = key
    return key


def canonical_key(e: sp.Basic) -> tuple:
    """A sort key that orders like ``Basic.compare`` (class, then the length of the
    hashable content, then its items): computed once per term instead of once per
    comparison — sorting the 15,000 terms of a Hurwitz minor took 3 s in ``compare``.
    Raises TypeError on content ``compare`` treats specially (frozensets, non-Basic
    against Basic); :func:`canonical_sort` then falls back to ``compare``."""
    if not isinstance(e, (sp.Mul, sp.Add)):
        return _atom_key(e)  # symbols, powers, numbers: few distinct ones, cached
    return _key(e)


@lru_cache(maxsize=4096)
def _atom_key(e: sp.Basic) -> tuple:
    return _key(e)


def _key(e: sp.Basic) -> tuple:
    content = e._hashable_content()
    items = []
    for item in content:
        if isinstance(item, sp.Basic):
            items.append(canonical_key(item))
        elif isinstance(item, (frozenset, set)):
            raise TypeError("frozenset content")
        else:
            items.append((item,))
    return (_class_key(type(e)), len(content), tuple(items))


def canonical_sort(args: list) -> None:
    """Sort sympy objects in place into the order sympy's ``Add``/``Mul`` keep their
    arguments in (``_args_sortkey``), by :func:`canonical_key`."""
    try:
        args.sort(key=canonical_key)
    except TypeError:  # pragma: no cover - content outside the key's reach
        args.sort(key=_args_sortkey)


def poly_expr(gens, items, ground: Domain) -> sp.Expr:
    """The canonical sympy expression of Σ c·gens^m for ``(m, c)`` in ``items``.

    Equal (same args, same hash) to what ``PolyElement.as_expr`` builds, 2–3× faster:
    every monomial's factors and every sum's terms are put in sympy's canonical order
    once (``Basic.compare``) and assembled with ``_from_args`` instead of being
    flattened term by term, which dominates the cost of a large symbolic table.
    """
    terms, const = [], None
    for m, c in items:
        c = ground.to_sympy(c)
        factors = [g if e == 1 else sp.Pow(g, e) for g, e in zip(gens, m, strict=True) if e]
        if not factors:
            const = c
            continue
        if len(factors) == 1:
            mono = factors[0]
        else:
            canonical_sort(factors)
            mono = sp.Mul._from_args(factors)
        if c == 1:
            terms.append(mono)
        else:
            terms.append(sp.Mul._from_args((c, *(mono.args if mono.is_Mul else (mono,)))))
    if not terms:
        return const if const is not None else sp.S.Zero
    canonical_sort(terms)
    if const is not None:
        terms.insert(0, const)
    return terms[0] if len(terms) == 1 else sp.Add._from_args(terms)


def _factor_list(f, ring: Domain):
    """``f.factor_list()`` in ZZ[params], by python-flint's ``fmpz_mpoly`` when installed."""
    fast, to, back = fast_ring(ring)
    if fast is ring:
        return f.factor_list()
    content, factors = to(f).factor()
    return int(content), [(back(g), int(e)) for g, e in factors]


def ring_factors(f, ring: Domain) -> list[sp.Expr]:
    """Irreducible factors (as expressions) of an element of a polynomial ring.

    Polynomials with more than ``FACTOR_TERMS`` terms are returned whole (primitive
    part): multivariate factorisation of large generic Hurwitz minors costs far more
    than the table itself, and they are irreducible.
    """
    if not ring.is_PolynomialRing or f.is_ground:
        return [ring.to_sympy(f)]
    if not ring.domain.is_ZZ:
        _, f = f.clear_denoms()
    prim = f.primitive()[1]
    if len(prim.terms()) > FACTOR_TERMS:
        return [expr_of(ring, prim)]
    return [expr_of(ring, g) for g, _ in _factor_list(prim, ring)[1]]


def simplified(f, ring: Domain) -> sp.Expr:
    """A condition's factor (a ring element) as a compact expression.

    The positive content is dropped; the sign kept; factored when it has at most
    ``FACTOR_TERMS`` terms.  Numbers become their sign (−1, 0 or 1).
    """
    if not ring.is_PolynomialRing or f.is_ground:
        return sp.sign(ring.to_sympy(f))
    content, prim = f.primitive()
    sign = 1 if content > 0 else -1
    if len(prim.terms()) > FACTOR_TERMS:
        return expr_of(ring, prim * sign)
    c, factors = _factor_list(prim, ring)
    sign *= 1 if c > 0 else -1
    out = sp.Mul(*[g.as_expr() ** e for g, e in factors])
    if sign < 0:
        neg = [g for g, e in factors if e % 2]
        if len(neg) == 1:  # put the sign into the single odd factor: 6 - K, not -(K - 6)
            return sp.Mul(*[(-g if g is neg[0] else g).as_expr() ** e for g, e in factors])
        return -out
    return out


class _FlintPolyRing:
    """ZZ[params] as python-flint ``fmpz_mpoly`` (same answers, far faster division)."""

    def __init__(self, ring: Domain) -> None:
        import flint

        self.sympy_ring = ring
        # flint's names are labels only (terms go over as exponent dicts); ASCII ones,
        # since flint encodes them as ASCII (a parameter α would fail there)
        names = tuple(f"x{i}" for i in range(len(ring.symbols)))
        self.ctx = flint.fmpz_mpoly_ctx.get(names, "lex")
        self.zero = self.ctx.from_dict({})
        self.one = self.ctx.from_dict({(0,) * len(names): 1})

    def is_zero(self, x) -> bool:
        return x.is_zero()

    def exquo(self, a, b):
        return a / b

    def gcd(self, a, b):
        return a.gcd(b)

    def convert(self, x):
        return self.ctx.from_dict({m: int(c) for m, c in x.items()})

    def terms(self, x):
        """(exponents, integer coefficient) of x, without a sympy element."""
        return x.to_dict().items()

    def back(self, x):
        ring = self.sympy_ring.ring
        return ring.from_dict({m: ring.domain(int(c)) for m, c in x.to_dict().items()})


class _FlintUniRing(_FlintPolyRing):
    """ZZ[K] in one parameter as python-flint ``fmpz_poly`` (dense; its products and
    exact divisions are several times faster than ``fmpz_mpoly``'s in one variable)."""

    def __init__(self, ring: Domain) -> None:
        import flint

        self.sympy_ring = ring
        self.fmpz_poly = flint.fmpz_poly
        self.zero = flint.fmpz_poly([])
        self.one = flint.fmpz_poly([1])

    def exquo(self, a, b):
        return a / b  # flint raises DomainError if the division is not exact

    def terms(self, x):
        return (((k,), int(c)) for k, c in enumerate(x.coeffs()) if c)

    def convert(self, x):
        if not x:
            return self.zero
        coeffs = [0] * (x.degree() + 1)
        for (k,), c in x.items():
            coeffs[k] = int(c)
        return self.fmpz_poly(coeffs)

    def back(self, x):
        ring = self.sympy_ring.ring
        zz = ring.domain
        return ring.from_dict({(k,): zz(int(c)) for k, c in enumerate(x.coeffs()) if c})


def _not_exact() -> tuple[type[Exception], ...]:
    errors: tuple[type[Exception], ...] = (sp.polys.polyerrors.ExactQuotientFailed,)
    if HAVE_FLINT:
        from flint.utils.flint_exceptions import DomainError

        errors += (DomainError,)
    return errors


NOT_EXACT = _not_exact()
"""What a ring's ``exquo`` raises when the division is not exact (sympy's and flint's)."""


def exact_quotients(F, xs: list, g) -> list | None:
    """[x/g for x in xs] in the ring F when g divides every x exactly, else None."""
    try:
        return [F.exquo(x, g) for x in xs]
    except NOT_EXACT:
        return None


def fast_ring(ring: Domain):
    """(arithmetic ring, to-fast, from-fast) for fraction-free tables over ``ring``."""
    if HAVE_FLINT and ring.is_PolynomialRing and ring.domain.is_ZZ:
        fr = _FlintUniRing(ring) if len(ring.symbols) == 1 else _FlintPolyRing(ring)
        return fr, fr.convert, fr.back
    return ring, (lambda x: x), (lambda x: x)
