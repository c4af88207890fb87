"""Stability conditions in parameters of polynomials with real constants: exact, with the
constants in them.  A real algebraic constant (√2, 2^(1/3)) has its signs decided in the
number field; a transcendental one (π, e, log 2) by balls at rising precision — a sign
is accepted only when the ball excludes 0, and one still in doubt at the cap is a
PrecisionError that names the quantity (it may be exactly 0: sin(π))."""

from __future__ import annotations

import sympy as sp

from ..errors import InputError, PrecisionError, SymstabError, VariableError, shown
from ..exact.number_field import field_sign, generators
from ..exact.realroots import simplest_between
from ..input.models import Polynomial
from ..input.numbers import irrational_constant, transcendental_constant
from ..input.parse import as_symbol, parse_expr
from ..numeric.intervals import OutsideDomain, backend, ball_of, ball_sign
from ..results import Conditions

__all__ = ["algebraic_in_parameters", "transcendental_in_parameters", "conditions_over_field",
           "constant_sign", "constant_region_1d"]

#: the working precision at which a transcendental constant's sign is given up
MAX_SIGN_BITS = 4096


def _parsed(p: object) -> sp.Expr | None:
    """The typed polynomial as a sympy expression, or None (another kind of input, or
    one the grammar refuses: the criterion's own parse reports it)."""
    if not isinstance(p, str | sp.Expr):
        return None
    try:
        return parse_expr(p).expr if isinstance(p, str) else p
    except SymstabError:
        return None


def algebraic_in_parameters(p: object, var) -> list[sp.Expr] | None:
    """The real algebraic constants (√2, 2^(1/3)) of a typed polynomial that also has
    parameters, or None (no constant, a transcendental one, a delay, no parameter)."""
    expr = _parsed(p)
    if expr is None or irrational_constant(expr) is None or \
            transcendental_constant(expr) is not None or expr.has(sp.exp) or expr.has(sp.I):
        return None
    gens = generators([expr])
    if not gens or any(g.is_real is not True for g in gens):
        return None
    bare = expr.xreplace({g: sp.Dummy() for g in gens})
    if irrational_constant(bare) is not None:
        return None
    names = {s for s in bare.free_symbols if not s.is_Dummy}
    if var is not None:
        names.discard(as_symbol(var))
    return gens if len(names) >= 1 and (var is not None or len(names) >= 2) else None


def transcendental_in_parameters(p: object, var) -> list[sp.Expr] | None:
    """The real constants of a typed polynomial with a transcendental constant (π, e,
    log 2) and parameters — each maximal constant subexpression (``pi/2 + 1``), taken
    whole — or None (none, only algebraic ones, a delay, a complex constant, no
    parameter)."""
    expr = _parsed(p)
    if expr is None or transcendental_constant(expr) is None or expr.has(sp.exp) and \
            any(not a.is_number for e in expr.atoms(sp.exp) for a in e.args) or \
            expr.has(sp.I):
        return None
    found: list[sp.Expr] = []

    def walk(node) -> None:  # floats stay where they are: reading_floats converts them
        if isinstance(node, sp.Expr) and node.is_number and not node.has(sp.Float):
            if not node.is_Rational:
                found.append(node)
            return
        for a in node.args:
            walk(a)

    walk(expr)
    if any(c.is_real is not True for c in found) or \
            all(transcendental_constant(c) is None for c in found):
        return None
    names = {x for x in expr.free_symbols}
    if var is not None:
        names.discard(as_symbol(var))
    return list(dict.fromkeys(found)) if len(names) >= 1 and (
        var is not None or len(names) >= 2) else None


def constant_sign(v: sp.Expr) -> int:
    """The sign of a real constant: exact for rational and real algebraic numbers (in the
    number field), certified by balls at rising precision for transcendental ones.

    >>> constant_sign(sp.pi - sp.Rational(355, 113)), constant_sign(sp.E - sp.sqrt(7))
    (-1, 1)
    """
    if v.is_Rational:
        return int(sp.sign(v))
    if transcendental_constant(v) is None:
        return field_sign(v)
    try:
        s = ball_sign(v, 64, MAX_SIGN_BITS)
    except (OutsideDomain, ValueError, TypeError) as exc:
        raise InputError(f"the constant {shown(v, 40)} is not a real number the ball "
                         "arithmetic takes", value=v) from exc
    if s is not None:
        return s
    raise PrecisionError(f"the sign of {shown(v, 60)} is not decided at {MAX_SIGN_BITS} bits "
                         f"(|value| < 2^-{MAX_SIGN_BITS // 2} or exactly 0, which balls cannot "
                         "tell): give the constant exactly or as a parameter", value=v)


def conditions_over_field(p, var, params, at, sense, gens, conditions,
                          sign=field_sign) -> Conditions:
    """Conditions of a polynomial in parameters with real constants: each constant θ
    taken as one more parameter t (Liénard–Chipart holds for every real t;
    ``conditions`` is the criterion computing them), then t = θ put back — the conditions
    are exact, with θ in them; ``sign`` decides the sign of a constant (the number
    field's, or :func:`constant_sign`)."""
    expr = parse_expr(p).expr if isinstance(p, str) else p
    ts = [sp.Dummy(f"t{k}", real=True) for k in range(len(gens))]
    back = dict(zip(ts, gens, strict=True))
    inner = conditions(expr.xreplace(dict(zip(gens, ts, strict=True))), var, at=at,
                       sense=sense)
    poly = inner.polynomial
    coeffs = tuple(sp.expand(c.xreplace(back)) for c in poly.coeffs)
    free = tuple(x for x in poly.params if x not in back)
    if params is not None:
        wanted = {as_symbol(x).name for x in ((params,) if isinstance(params, str | sp.Symbol)
                                              else params)}
        extra = {x.name for x in free} - wanted
        if extra:
            raise VariableError(f"parameters {sorted(extra)} are not among {sorted(wanted)}; "
                                "fix them with at=", value=p)
    pairs = [(f.xreplace(back), k) for f, k in zip(inner.factors, inner.kinds or
                                                    [""] * len(inner.factors), strict=True)]
    # t > 0 conditions on the constants themselves are now numbers: a positive one holds
    pairs = [(f, k) for f, k in pairs if not (f.is_number and sign(f) > 0)] or pairs[:1]
    factors = tuple(f for f, _ in pairs)
    kinds = tuple(k for _, k in pairs) if inner.kinds else ()
    source = None
    if inner.source is not None:
        src = inner.source
        source = Polynomial(tuple(sp.expand(c.xreplace(back)) for c in src.coeffs), src.var,
                            tuple(x for x in src.params if x not in back),
                            src.floats_converted)
    return Conditions(Polynomial(coeffs, poly.var, free, poly.floats_converted), factors,
                      kinds, inner.sense, source, sign)


def constant_region_1d(c: Conditions, param: sp.Symbol) -> sp.Set:
    """The exact set of ``param`` where every factor of ``c`` is positive, for factors
    of degree ≤ 2 in it with real constants (π, e) in their coefficients: the ends are
    their real roots in closed form (−c0/c1, the quadratic formula), ordered, and the
    sign of every factor on every gap decided at a rational point by
    :func:`constant_sign`.  Open intervals: a factor is 0 at an end."""
    ends: list[sp.Expr] = []
    for f in c.factors:
        if param not in f.free_symbols:
            continue
        poly = sp.Poly(sp.expand(f), param)
        if poly.degree() > 2:
            raise InputError(f"the boundary factor {shown(f, 60)} has degree {poly.degree()} "
                             f"in {param} with transcendental coefficients: its roots have "
                             "no closed form here; conditions() gives the inequalities, and "
                             "holds(at=) decides any point", value=f)
        coeffs = poly.all_coeffs()
        while coeffs and constant_sign(sp.sympify(coeffs[0])) == 0:
            coeffs = coeffs[1:]
        if len(coeffs) == 2:
            ends.append(-coeffs[1] / coeffs[0])
        elif len(coeffs) == 3:
            a, b, d = coeffs
            disc = sp.expand(b**2 - 4 * a * d)
            sd = constant_sign(disc)
            if sd > 0:
                ends += [(-b - sp.sqrt(disc)) / (2 * a), (-b + sp.sqrt(disc)) / (2 * a)]
            elif sd == 0:
                ends.append(-b / (2 * a))
    ordered: list[sp.Expr] = []
    for e in ends:  # sorted by certified comparisons, repeats merged when equal exactly
        k = 0
        while k < len(ordered):
            if sp.simplify(e - ordered[k]) == 0:
                break
            if constant_sign(sp.expand(e - ordered[k])) < 0:
                ordered.insert(k, e)
                break
            k += 1
        else:
            ordered.append(e)
    pieces = []
    bounds = [None, *ordered, None]
    for lo, hi in zip(bounds, bounds[1:], strict=False):
        sample = _rational_between(lo, hi)
        if c.holds({param: sample}):
            pieces.append(sp.Interval.open(lo if lo is not None else sp.S.NegativeInfinity,
                                           hi if hi is not None else sp.S.Infinity))
    return sp.Union(*pieces) if pieces else sp.S.EmptySet


def _rational_between(lo: sp.Expr | None, hi: sp.Expr | None) -> sp.Rational:
    """A short rational strictly between two real constants (None: ∓∞): the ends'
    balls narrowed until they separate, then the simplest dyadic between them."""
    bits = 64
    while True:
        with backend(bits) as B:
            a = B.exact_bounds(ball_of(B, lo))[1] if lo is not None else None
            b = B.exact_bounds(ball_of(B, hi))[0] if hi is not None else None
        if a is None or b is None or a < b:
            q = simplest_between(a, b)
            return sp.Rational(q.numerator, q.denominator)
        bits *= 2
        if bits > MAX_SIGN_BITS:  # pragma: no cover - distinct ends separate
            raise PrecisionError("two ends of the region could not be separated",
                                 value=(lo, hi))
