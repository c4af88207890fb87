"""Stability conditions in parameters of polynomials with real algebraic constants
(√2, 2^(1/3)): exact, with the constants in them, and their signs decided in the number
field."""

from __future__ import annotations

import sympy as sp

from ..errors import SymstabError, VariableError
from ..exact.number_field import field_sign, generators
from ..input.models import Polynomial
from ..input.numbers import irrational_constant, transcendental_constant
from ..input.parse import as_symbol, parse_expr
from ..results import Conditions

__all__ = ["algebraic_in_parameters", "conditions_over_field"]


def algebraic_in_parameters(p: object, var) -> list[sp.Expr] | None:
    """The real algebraic constants (√2, 2^(1/3)) of a typed polynomial that also has
    parameters, or None (no constant, a transcendental one, a delay, no parameter)."""
    if not isinstance(p, str | sp.Expr):
        return None
    try:
        expr = parse_expr(p).expr if isinstance(p, str) else p
    except SymstabError:
        return None
    if irrational_constant(expr) is None or transcendental_constant(expr) is not None or \
            expr.has(sp.exp) or expr.has(sp.I):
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


def conditions_over_field(p, var, params, at, sense, gens, conditions) -> Conditions:
    """Conditions of a polynomial in parameters with real algebraic constants: each
    constant θ taken as one more parameter t (Liénard–Chipart holds for every real t;
    ``conditions`` is the criterion computing them), then t = θ put back — the conditions
    are exact, with θ in them."""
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
    pairs = [(f, k) for f, k in pairs if not (f.is_number and f.is_positive)] or pairs[:1]
    factors = tuple(f for f, _ in pairs)
    kinds = tuple(k for _, k in pairs) if inner.kinds else ()
    source = None
    if inner.source is not None:
        src = inner.source
        source = Polynomial(tuple(sp.expand(c.xreplace(back)) for c in src.coeffs), src.var,
                            tuple(x for x in src.params if x not in back),
                            src.floats_converted)
    return Conditions(Polynomial(coeffs, poly.var, free, poly.floats_converted), factors,
                      kinds, inner.sense, source, field_sign)
