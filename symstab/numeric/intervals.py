"""Two interchangeable real-ball backends for the certified engines.

python-flint's ``arb`` (polynomials are ``arb_poly``, evaluated in C) when installed,
mpmath's ``iv`` intervals otherwise.  The engines are written once against this small
interface; a sign is *certified* only when the ball excludes zero, so both backends give
the same integer answers (they may need different subdivisions to get there).

Precision is set inside :func:`backend` (a context manager that restores the previous
global precision of the library on exit), never left changed.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from fractions import Fraction

import sympy as sp

from ..exact.realroots import arb_to_fraction
from ..input.numbers import mp_context

try:  # optional: python-flint
    import flint

    HAVE_FLINT = True
except ImportError:  # pragma: no cover - exercised in the no-flint CI job
    flint = None
    HAVE_FLINT = False

__all__ = ["HAVE_FLINT", "Backend", "backend", "ball_of", "ball_sign", "OutsideDomain",
           "exp_upper", "product_upper", "sqrt_upper", "sqrt_lower"]


class Backend:
    """Ball arithmetic at a fixed precision (``bits``); see :func:`backend`."""

    name = "abstract"

    def __init__(self, bits: int) -> None:
        self.bits = bits

    # The methods below are implemented by both backends.
    def num(self, q: Fraction):  # pragma: no cover - interface
        raise NotImplementedError

    def hull(self, lo: Fraction, hi: Fraction):  # pragma: no cover - interface
        raise NotImplementedError

    def poly(self, coeffs: Sequence[Fraction]):  # pragma: no cover - interface
        """A polynomial from exact coefficients, **lowest degree first**."""
        raise NotImplementedError

    def peval(self, p, x):  # pragma: no cover - interface
        raise NotImplementedError

    def complex_poly(self, coeffs: Sequence[Fraction]):
        """A real polynomial to evaluate at complex balls (:meth:`complex_eval`), from
        exact coefficients **highest degree first**."""
        return [self.num(c) for c in coeffs]

    def complex_eval(self, p, x, y):
        """(Re, Im) of p(x + iy) for real balls x, y, by complex Horner."""
        U, V = p[0], self.num(Fraction(0))
        for c in p[1:]:
            U, V = U * x - V * y + c, U * y + V * x
        return U, V

    def taylor(self, p, c) -> list:  # pragma: no cover - interface
        """Balls of p^(j)(c)/j!, j = 0 … deg p (the coefficients of p(c + h) in h)."""
        raise NotImplementedError

    def taylor_range(self, p, c: Fraction, r: Fraction):
        """A ball holding p(c + h) for every |h| ≤ r: b_0 + Σ_j b_j·[−r, r]^j with the
        Taylor coefficients b_j of p at c (tight even at a near-multiple zero)."""
        b = self.taylor(p, self.num(c))
        acc = b[0]
        for j in range(1, len(b)):
            h = self.hull(-r ** j, r ** j) if j % 2 else self.hull(Fraction(0), r ** j)
            acc = acc + b[j] * h
        return acc

    def sign(self, x) -> int:  # pragma: no cover - interface
        """+1 or −1 when certain, 0 when the ball contains zero."""
        raise NotImplementedError

    def is_zero(self, x) -> bool:  # pragma: no cover - interface
        """Whether the ball is exactly the number 0."""
        raise NotImplementedError

    def sqrt(self, x):  # pragma: no cover - interface
        raise NotImplementedError

    def atan(self, x):  # pragma: no cover - interface
        raise NotImplementedError

    def cos(self, x):  # pragma: no cover - interface
        raise NotImplementedError

    def exp(self, x):  # pragma: no cover - interface
        raise NotImplementedError

    def log(self, x):  # pragma: no cover - interface
        raise NotImplementedError

    def constant(self, c):
        """A ball holding the exact real constant c: a Fraction, an int, or a sympy expression
        of rationals, π, e, +, ×, powers, exp, log, sin and cos (an irrational delay such
        as π or √2), evaluated in ball arithmetic — rigorous at this precision."""
        if isinstance(c, Fraction | int | float):
            return self.num(Fraction(c))
        return ball_of(self, c)

    def sin(self, x):  # pragma: no cover - interface
        raise NotImplementedError

    def pi(self):  # pragma: no cover - interface
        raise NotImplementedError

    def bounds(self, x) -> tuple[float, float]:  # pragma: no cover - interface
        """Floats lo ≤ x ≤ hi (outward by one ulp, for reports only)."""
        raise NotImplementedError

    def exact_bounds(self, x) -> tuple[Fraction, Fraction]:  # pragma: no cover - interface
        """Rationals lo ≤ x ≤ hi: the ball's own ends, exactly."""
        raise NotImplementedError

    def resolution(self, x) -> tuple[float, float]:
        """(a float lower bound of |x|, the ball's radius) — to tell rounding from a
        genuinely small value when deciding whether to raise precision."""
        lo, hi = self.bounds(x)
        low = 0.0 if lo <= 0 <= hi else min(abs(lo), abs(hi))
        return low, (hi - lo) / 2

    def magnitude(self, x) -> float:
        """A float upper bound of |x|."""
        lo, hi = self.bounds(x)
        return max(abs(lo), abs(hi))


class _Flint(Backend):
    name = "flint"

    def num(self, q: Fraction):
        return flint.arb(flint.fmpq(q.numerator, q.denominator))

    def hull(self, lo: Fraction, hi: Fraction):
        return self.num(lo).union(self.num(hi))

    def poly(self, coeffs):
        if all(isinstance(c, Fraction | int) for c in coeffs):
            return flint.arb_poly([flint.fmpq(c.numerator, c.denominator) for c in coeffs])
        return flint.arb_poly([self.constant(c) for c in coeffs])  # irrational constants

    def peval(self, p, x):
        return p(x)

    def complex_poly(self, coeffs):
        return flint.acb_poly([flint.fmpq(c.numerator, c.denominator) for c in coeffs[::-1]])

    def complex_eval(self, p, x, y):
        z = p(flint.acb(x, y))
        return z.real, z.imag

    def taylor(self, p, c) -> list:
        return p(flint.arb_poly([c, 1])).coeffs()

    def taylor_range(self, p, c: Fraction, r: Fraction):
        b = self.taylor(p, self.num(c))
        rr = self.num(r)
        odd = flint.arb_poly([abs(x) if j % 2 else 0 for j, x in enumerate(b)])
        even = flint.arb_poly(b[0::2])
        return even(self.num(Fraction(0)).union(rr * rr)) + odd(rr) * flint.arb(0, 1)

    def sign(self, x) -> int:
        if x > 0:
            return 1
        if x < 0:
            return -1
        return 0

    def is_zero(self, x) -> bool:
        return x.is_zero()

    def atan(self, x):
        return x.atan()

    def sqrt(self, x):
        return x.sqrt()

    def cos(self, x):
        return x.cos()

    def exp(self, x):
        return x.exp()

    def log(self, x):
        return x.log()

    def sin(self, x):
        return x.sin()

    def pi(self):
        return flint.arb.pi()

    def bounds(self, x) -> tuple[float, float]:
        import math

        lo, hi = float(x.lower()), float(x.upper())
        return math.nextafter(lo, -math.inf), math.nextafter(hi, math.inf)

    def exact_bounds(self, x) -> tuple[Fraction, Fraction]:
        return _arb_fraction(x.lower()), _arb_fraction(x.upper())


class _Mpmath(Backend):
    name = "mpmath"

    def __init__(self, bits: int) -> None:
        from mpmath import iv

        super().__init__(bits)
        self.iv = iv

    def num(self, q: Fraction):
        iv = self.iv
        return iv.mpf(q.numerator) / iv.mpf(q.denominator)

    def hull(self, lo: Fraction, hi: Fraction):
        a, b = self.num(lo), self.num(hi)
        return self.iv.mpf([a.a, b.b])

    def poly(self, coeffs):
        return [self.constant(c) for c in coeffs]

    def peval(self, p, x):
        acc = p[-1] if p else self.iv.mpf(0)
        for c in reversed(p[:-1]):
            acc = acc * x + c
        return acc

    def taylor(self, p, c) -> list:
        b = list(p)
        d = len(b)
        for i in range(d - 1):  # repeated synthetic division by (x − c)
            for j in range(d - 2, i - 1, -1):
                b[j] = b[j] + c * b[j + 1]
        return b

    def sign(self, x) -> int:
        if x.a > 0:
            return 1
        if x.b < 0:
            return -1
        return 0

    def is_zero(self, x) -> bool:
        return x.a == 0 and x.b == 0

    def atan(self, x):
        return self.iv.atan2(x, self.iv.mpf(1))

    def sqrt(self, x):
        return self.iv.sqrt(x)

    def cos(self, x):
        return self.iv.cos(x)

    def exp(self, x):
        return self.iv.exp(x)

    def log(self, x):
        return self.iv.log(x)

    def sin(self, x):
        return self.iv.sin(x)

    def pi(self):
        return self.iv.pi

    def bounds(self, x) -> tuple[float, float]:
        import math

        return (math.nextafter(float(x.a), -math.inf), math.nextafter(float(x.b), math.inf))

    def exact_bounds(self, x) -> tuple[Fraction, Fraction]:
        return _mpf_fraction(x._mpi_[0]), _mpf_fraction(x._mpi_[1])


class OutsideDomain(ArithmeticError):
    """An expression undefined at every point of its balls (a logarithm or square root
    of a ball ≤ 0 / < 0)."""


def ball_of(B: Backend, e, env: dict | None = None):
    """The ball of a sympy expression: rationals, π, e, real algebraic numbers
    (``CRootOf``), +, ×, powers, exp, log, sin, cos, atan — and symbols, given balls in
    ``env``.  Rigorous at the backend's precision; :class:`OutsideDomain` where the
    expression is undefined everywhere on the balls."""
    if e.is_Symbol:
        if env is None or e not in env:
            raise ValueError(f"no ball for the symbol {e}")
        return env[e]
    if e.is_Rational:
        return B.num(Fraction(int(e.p), int(e.q)))
    if e is sp.pi:
        return B.pi()
    if e is sp.E:
        return B.exp(B.num(Fraction(1)))
    if e.is_Add or e.is_Mul:
        parts = [ball_of(B, a, env) for a in e.args]
        acc = parts[0]
        for x in parts[1:]:
            acc = acc + x if e.is_Add else acc * x
        return acc
    if e.is_Pow:
        base, ex = e.args
        b = ball_of(B, base, env)
        if ex.is_Integer:
            k = int(ex)
            acc = B.num(Fraction(1))
            for _ in range(abs(k)):
                acc = acc * b
            return acc if k >= 0 else B.num(Fraction(1)) / acc
        if ex == sp.S.Half:
            if B.sign(b) < 0:
                raise OutsideDomain(e)
            return B.sqrt(b)
        if B.sign(b) < 0 or B.is_zero(b):
            raise OutsideDomain(e)
        return B.exp(ball_of(B, ex, env) * B.log(b))
    if isinstance(e, sp.log):
        b = ball_of(B, e.args[0], env)
        if B.sign(b) < 0 or B.is_zero(b):
            raise OutsideDomain(e)
        return B.log(b)
    for f, name in ((sp.exp, "exp"), (sp.sin, "sin"), (sp.cos, "cos"), (sp.atan, "atan")):
        if isinstance(e, f):
            return getattr(B, name)(ball_of(B, e.args[0], env))
    if isinstance(e, sp.CRootOf) and e.is_real:  # its isolating interval, refined
        dx = sp.Rational(1, 2 ** (B.bits + 8))
        q = e.eval_rational(dx=dx, dy=dx)
        c = Fraction(int(q.p), int(q.q))
        return B.hull(c - Fraction(1, 2 ** (B.bits + 8)), c + Fraction(1, 2 ** (B.bits + 8)))
    raise ValueError(f"no ball for {e}")


def _arb_fraction(x) -> Fraction:
    """An end of a ball (an arb of radius 0) as a Fraction, exactly."""
    return arb_to_fraction(x.mid())


def _mpf_fraction(raw: tuple) -> Fraction:
    """An end of an mpmath interval (its raw (sign, mantissa, exponent, bits) tuple) as a
    Fraction, exactly."""
    sign, m, e, _ = raw
    m, e = (-int(m) if sign else int(m)), int(e)
    if not m and e:  # ±inf or nan
        raise ArithmeticError("an unbounded interval end")
    return Fraction(m * 2 ** e) if e >= 0 else Fraction(m, 2 ** -e)


@contextmanager
def backend(bits: int, use_flint: bool | None = None) -> Iterator[Backend]:
    """A :class:`Backend` at ``bits`` of working precision (flint when available, unless
    ``use_flint=False``); the library's global precision is restored on exit."""
    if use_flint is None:
        use_flint = HAVE_FLINT
    if use_flint and not HAVE_FLINT:
        use_flint = False
    if use_flint:
        old = flint.ctx.prec
        flint.ctx.prec = bits
        try:
            yield _Flint(bits)
        finally:
            flint.ctx.prec = old
    else:
        from mpmath import iv

        old = iv.prec
        iv.prec = bits
        try:
            yield _Mpmath(bits)
        finally:
            iv.prec = old


def ball_sign(e, bits: int = 64, cap: int = 4096, retry: tuple = ()) -> int | None:
    """The sign of a real constant expression from its ball (:func:`ball_of`), precision
    doubled from ``bits`` until the ball excludes 0; None when it still holds 0 at
    ``cap`` (the value may be exactly 0, which balls cannot tell).  Exceptions in
    ``retry`` (a division by a ball holding 0) count as undecided at that precision.

    >>> import sympy as sp
    >>> ball_sign(sp.pi - sp.Rational(22, 7)), ball_sign(sp.log(4) - 2 * sp.log(2), cap=256)
    (-1, None)
    """
    while bits <= cap:
        with backend(bits) as B:
            try:
                s = B.sign(ball_of(B, e))
            except retry:
                s = 0
        if s:
            return s
        bits *= 2
    return None


def exp_upper(x: Fraction) -> Fraction:
    """A rational upper bound of e^x (for the cut-off on a shifted line)."""

    ctx = mp_context(30)
    with ctx.workdps(30):
        v = ctx.exp(ctx.mpf(x.numerator) / x.denominator)
    return Fraction(ctx.nstr(v, 25, strip_zeros=False)) * (1 + Fraction(1, 10**18))


def product_upper(k: Fraction, t) -> Fraction:
    """A rational upper bound of k·t (t a delay: a Fraction or an exact constant)."""
    if isinstance(t, Fraction):
        return k * t
    with backend(64) as B:
        return B.exact_bounds(B.num(k) * B.constant(t))[1]


def sqrt_upper(x: Fraction) -> Fraction:
    """A rational upper bound of √x (x ≥ 0)."""
    return Fraction(math.isqrt(x.numerator * x.denominator) + 1, x.denominator)


def sqrt_lower(x: Fraction, bits: int = 64) -> Fraction:
    """A rational lower bound of √x (x ≥ 0), within about 2^−bits relatively."""
    scale = 4 ** (bits + max(0, x.denominator.bit_length() - x.numerator.bit_length()))
    root = math.isqrt(x.numerator * x.denominator * scale)
    return Fraction(root, x.denominator * math.isqrt(scale))
