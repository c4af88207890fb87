"""Models: frozen descriptions of the systems symstab analyses.

A model holds exact data only (sympy objects); it is built by :mod:`symstab.input.parse`
and read by the exact and numeric engines.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property

import sympy as sp
from sympy.polys.constructor import construct_domain
from sympy.polys.domains import Domain

from ..errors import InputError, shown
from .difference import DifferencePolynomial, difference_polynomial
from .grammar import fraction_as_typed
from .numbers import coerce_number, exact_matrix

__all__ = ["display_number", "Polynomial", "TransferFunction", "TransferMatrix",
           "QuasiPolynomial", "StateSpace", "exact_entry", "as_fraction", "sample_time",
           "shared_factor"]

_HOW = ("models hold exact sympy data; read strings, floats and other input with "
        "symstab.as_polynomial / as_transfer_function / as_quasi_polynomial (strings go "
        "through the strict grammar, never sympify)")


def display_number(c: sp.Expr, floats_converted: bool = False) -> str:
    """How to show an exact coefficient: sympy's text, except that a binary rational that
    came from a float (``floats_converted``) is shown as that float's shortest decimal
    (``0.1``, not ``3602879701896397/36028797018963968``).

    >>> display_number(sp.Rational(0.1), True), display_number(sp.Rational(1, 3), True)
    ('0.1', '1/3')
    """
    if floats_converted and c.is_Rational and not c.is_Integer:
        q = int(c.q)
        if q & (q - 1) == 0 and q >= 1 << 10:  # a binary fraction of a float
            f = float(c)
            if sp.Rational(f) == c:
                return repr(f)
        while q % 2 == 0:
            q //= 2
        while q % 5 == 0:
            q //= 5
        if q == 1:  # a terminating decimal (typed as "0.1", or floats="decimal")
            f = float(c)
            if sp.Rational(repr(f)) == c and len(repr(f)) <= 14:
                return repr(f)
    return sp.sstr(c)


def exact_entry(x: object, what: str = "coefficient") -> sp.Expr:
    """x as an exact sympy expression for a model: a sympy ``Expr`` without floats, an
    ``int`` or a ``Fraction``.  Anything else — a string above all, which sympy would
    ``sympify`` (evaluate as Python) — is refused.

    >>> exact_entry(3), exact_entry(Fraction(1, 2))
    (3, 1/2)
    """
    if isinstance(x, sp.Expr) and not isinstance(x, sp.Float):
        return x
    if isinstance(x, int) and not isinstance(x, bool):
        return sp.Integer(x)
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    raise InputError(f"{what} {shown(x)} of type {type(x).__name__} is not exact: {_HOW}", value=x)


def as_fraction(c: object) -> Fraction:
    """An exact sympy number (or int, or Fraction) as a :class:`fractions.Fraction`.

    >>> as_fraction(sp.Rational(3, 4))
    Fraction(3, 4)
    """
    if isinstance(c, Fraction):
        return c
    q = sp.Rational(c) if not isinstance(c, sp.Rational) else c
    return Fraction(int(q.p), int(q.q))


def _entries(values: object, what: str) -> tuple[sp.Expr, ...]:
    if isinstance(values, str) or not isinstance(values, tuple | list):
        raise InputError(f"{what} must be a tuple of exact numbers or expressions: {_HOW}",
                         value=values)
    return tuple(exact_entry(x, what) for x in values)


def _flag(x: object, what: str) -> bool:
    """A model's boolean field: True or False, nothing else."""
    if not isinstance(x, bool):
        raise InputError(f"{what} must be True or False, got {shown(x)}", value=x)
    return x


def _symbols(values: object, what: str = "parameter") -> tuple[sp.Symbol, ...]:
    if isinstance(values, str) or not isinstance(values, tuple | list):
        raise InputError(f"{what}s must be a tuple of sympy Symbols, got {shown(values)}",
                         value=values)
    return tuple(_symbol(p, what) for p in values)


def _symbol(x: object, what: str = "variable") -> sp.Symbol:
    if not isinstance(x, sp.Symbol):
        raise InputError(f"the {what} must be a sympy Symbol, got {shown(x)}: {_HOW}", value=x)
    return x


@dataclass(frozen=True)
class Polynomial:
    """A polynomial a_n λ^n + … + a_0 with exact coefficients.

    Attributes
    ----------
    coeffs : tuple of sympy.Expr
        Coefficients, **highest degree first** (a_n, …, a_0); ``coeffs[0] != 0``.
    var : sympy.Symbol
        The characteristic variable.
    params : tuple of sympy.Symbol
        Free parameters of the coefficients, sorted by name.
    floats_converted : bool
        True when floats were replaced by the exact binary rationals they hold (or
        decimal strings by exact decimals), so that the verdict is exact for the
        polynomial as typed.
    """

    coeffs: tuple[sp.Expr, ...]
    var: sp.Symbol
    params: tuple[sp.Symbol, ...] = ()
    floats_converted: bool = False

    def __post_init__(self) -> None:
        coeffs = _entries(self.coeffs, "coefficient")
        if not coeffs:
            raise InputError("a polynomial needs at least one coefficient", value=self.coeffs)
        object.__setattr__(self, "coeffs", coeffs)
        _symbol(self.var)
        object.__setattr__(self, "params", _symbols(self.params))
        _flag(self.floats_converted, "floats_converted")

    @property
    def degree(self) -> int:
        return len(self.coeffs) - 1

    @property
    def is_numeric(self) -> bool:
        """True when no coefficient depends on a parameter."""
        return not self.params

    @cached_property
    def domain(self) -> Domain:
        """The sympy domain of the coefficients: ZZ, QQ, ZZ[a,b], QQ(a,b), …"""
        return self._construct()[0]

    @cached_property
    def domain_coeffs(self) -> tuple:
        """The coefficients as elements of :attr:`domain`, highest degree first."""
        return tuple(self._construct()[1])

    def _construct(self) -> tuple[Domain, list]:
        return construct_domain(list(self.coeffs))

    def as_expr(self) -> sp.Expr:
        """The polynomial as a sympy expression."""
        n = self.degree
        return sp.Add(*[c * self.var ** (n - k) for k, c in enumerate(self.coeffs)])

    def as_poly(self) -> sp.Poly:
        """The polynomial as a :class:`sympy.Poly` in :attr:`var`."""
        return sp.Poly(self.as_expr(), self.var)

    def __str__(self) -> str:
        """Highest degree first, as polynomials are written (``s**3 + 3*s**2 + 2*s + K``,
        not sympy's ``K + s**3 + …``); a float input shown as the user wrote it."""
        n = self.degree
        terms = []
        for k, c in enumerate(self.coeffs):
            if c == 0:
                continue
            e = n - k
            power = "" if e == 0 else str(self.var) if e == 1 else f"{self.var}**{e}"
            sign = ""
            if not c.is_Number and c.could_extract_minus_sign():
                sign, c = "-", -c
            text = display_number(c, self.floats_converted)
            if sign and c.is_Add and not power:
                text = f"({text})"
            if power:
                if text == "1":
                    text = power
                elif text == "-1":
                    text = "-" + power
                else:
                    text = (f"({text})" if c.is_Add else text) + "*" + power
            terms.append(sign + text)
        out = " + ".join(terms) or "0"
        return out.replace("+ -", "- ")


def sample_time(dt: object) -> sp.Rational | None:
    """A sample time as the models keep it: None (or 0) continuous, a positive exact
    rational discrete; anything else is an InputError.

    >>> sample_time(None), sample_time(0), sample_time(Fraction(1, 10))
    (None, None, 1/10)
    """
    if dt is None or (not isinstance(dt, bool) and isinstance(dt, int | Fraction | sp.Rational)
                      and dt == 0):
        return None
    if isinstance(dt, bool) or isinstance(dt, str):
        raise InputError(f"the sample time dt must be None (continuous) or a positive "
                         f"number, got {shown(dt)}", value=dt)
    try:
        value, _ = coerce_number(dt)
    except InputError as exc:
        raise InputError(f"the sample time dt: {exc}", value=dt) from exc
    if not value.is_Rational:
        raise InputError(f"the sample time dt must be a rational number, got {shown(dt)}",
                         value=dt)
    if value == 0:
        return None
    if not value > 0:
        raise InputError(f"the sample time dt must be positive, got {shown(dt)}", value=dt)
    e = int(value.p).bit_length() - int(value.q).bit_length()
    if abs(e) > 1000:
        raise InputError(f"the sample time dt = {shown(dt)} is beyond 2^±1000 (about "
                         "1e±301), the documented range", value=dt)
    return value


@dataclass(frozen=True)
class StateSpace:
    """A linear system x' = Ax + Bu, y = Cx + Du (``dt`` None), or
    x[k+1] = Ax[k] + Bu[k], y[k] = Cx[k] + Du[k] with sample time ``dt`` > 0.

    Attributes
    ----------
    A, B, C, D : sympy.ImmutableMatrix
        Exact entries (numbers or expressions in parameters); A is n × n, B n × m,
        C p × n, D p × m.  Given as sympy matrices, nested lists or numpy arrays;
        floats become the exact binary rationals they hold.
    dt : sympy.Rational or None
        None: continuous time; a positive rational: discrete, with that sample time.
    floats_converted : bool
        True when floats were replaced by the exact binary rationals they hold.

    Examples
    --------
    >>> S = StateSpace(sp.Matrix([[0, 1], [-2, -3]]), sp.Matrix([0, 1]),
    ...                sp.Matrix([[1, 0]]), sp.Matrix([[0]]))
    >>> S.shape, S.is_discrete
    ((2, 1, 1), False)
    """

    A: sp.ImmutableMatrix
    B: sp.ImmutableMatrix
    C: sp.ImmutableMatrix
    D: sp.ImmutableMatrix
    dt: sp.Rational | None = None
    floats_converted: bool = False

    def __post_init__(self) -> None:
        mats = {}
        floats = _flag(self.floats_converted, "floats_converted")
        for name in ("A", "B", "C", "D"):
            M = getattr(self, name)
            if isinstance(M, str):
                raise InputError(f"{name} must be a matrix (a sympy Matrix, nested lists or "
                                 f"an array), not a string", value=M)
            m, f = exact_matrix(M, what=name)
            floats |= f
            mats[name] = sp.ImmutableMatrix(m)
            object.__setattr__(self, name, mats[name])
        object.__setattr__(self, "floats_converted", floats)
        A, B, C, D = (mats[k] for k in "ABCD")
        n = A.rows
        if A.cols != n or n == 0:
            raise InputError(f"A must be square and not empty, got {A.rows}×{A.cols}", value=A)
        if B.rows != n:
            raise InputError(f"B must have n = {n} rows (as A), got {B.rows}", value=B)
        if C.cols != n:
            raise InputError(f"C must have n = {n} columns (as A), got {C.cols}", value=C)
        if D.shape != (C.rows, B.cols):
            raise InputError(f"D must be {C.rows}×{B.cols} (outputs × inputs), got "
                             f"{D.rows}×{D.cols}", value=D)
        object.__setattr__(self, "dt", sample_time(self.dt))

    @property
    def shape(self) -> tuple[int, int, int]:
        """(states, inputs, outputs)."""
        return self.A.rows, self.B.cols, self.C.rows

    @property
    def is_discrete(self) -> bool:
        return self.dt is not None

    @property
    def params(self) -> tuple[sp.Symbol, ...]:
        syms = set().union(*(M.free_symbols for M in (self.A, self.B, self.C, self.D)))
        return tuple(sorted(syms, key=lambda x: x.name))

    def transfer_matrix(self, var: sp.Symbol) -> sp.Matrix:
        """C (var·E − A)^{−1} B + D, exactly (for small systems), each entry over the
        characteristic polynomial det(var·E − A) — every mode kept, nothing cancelled."""
        n = self.A.rows
        M = var * sp.eye(n) - sp.Matrix(self.A)
        det = sp.expand(M.det(method="berkowitz"))
        adj = M.adjugate(method="berkowitz")
        top = (sp.Matrix(self.C) * adj * sp.Matrix(self.B)).applyfunc(sp.expand)
        return (top + sp.Matrix(self.D) * det).applyfunc(sp.expand) / det


def shared_factor(num: tuple, den: tuple, x: sp.Symbol) -> sp.Poly:
    """The monic gcd of a numerator and a denominator given as exact coefficients
    (highest degree first): the factor they share as typed — hidden modes of the loop.

    >>> shared_factor((1, -1), (1, 0, -1), sp.Symbol("s"))
    Poly(s - 1, s, domain='QQ')
    """
    num = tuple(exact_entry(c) for c in num)
    den = tuple(exact_entry(c) for c in den)
    try:
        import flint  # optional: the common coprime case without sympy polynomials
    except ImportError:
        flint = None
    if flint is not None and all(c.is_Rational for c in (*num, *den)):
        def fq(c):
            return flint.fmpq_poly([flint.fmpq(int(sp.Rational(v).p), int(sp.Rational(v).q))
                                    for v in reversed(c)])
        if fq(num).gcd(fq(den)).degree() < 1:
            return sp.Poly(1, x, domain=sp.QQ)
    g = sp.Poly(list(num), x, domain=sp.QQ).gcd(sp.Poly(list(den), x, domain=sp.QQ))
    return g.monic() if g.degree() > 0 else sp.Poly(1, x, domain=sp.QQ)


def _grid(values: object, shape: tuple[int, int], what: str) -> sp.ImmutableMatrix:
    """A matrix of exact entries of the given shape, each read by :func:`exact_entry`
    before sympy sees it (a string is refused, never sympified)."""
    if isinstance(values, sp.MatrixBase):
        rows = values.tolist()
    elif isinstance(values, list | tuple) and all(isinstance(r, list | tuple) for r in values):
        rows = [list(r) for r in values]
    else:
        raise InputError(f"{what} must be a matrix (a sympy Matrix or nested lists) of the "
                         f"entries' shape {shape[0]}×{shape[1]}", value=values)
    if len(rows) != shape[0] or any(len(r) != shape[1] for r in rows):
        raise InputError(f"{what} must have the entries' shape {shape[0]}×{shape[1]}",
                         value=values)
    return sp.ImmutableMatrix(shape[0], shape[1],
                              [exact_entry(v, what) for r in rows for v in r])


@dataclass(frozen=True)
class TransferMatrix:
    """A square or rectangular matrix of proper rational functions of ``var`` with exact
    rational coefficients: a multi-input multi-output open loop L(λ).

    Every entry is kept **as typed**: its numerator and denominator are not cancelled, so
    a factor an entry's numerator and denominator share is a hidden mode of the loop
    (:attr:`hidden_factor`), counted among the open-loop poles and in the closed loop, as
    for a single-input single-output loop.  Sympy merges equal factors of an expression
    when it is built (``(s - 1)/((s - 1)(s + 1))`` typed in Python is already
    ``1/(s + 1)``); the strings, python-control and sympy readers pass the typed
    denominators (``denominators=``) so that nothing is lost.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> L = TransferMatrix(sp.Matrix([[1 / (s + 1), 2 / (s + 3)], [0, 1 / (s + 2)]]), s)
    >>> L.shape
    (2, 2)
    >>> H = TransferMatrix(sp.Matrix([[1 / (s + 1)]]), s, denominators=[[(s - 1) * (s + 1)]])
    >>> H.numerators[0], H.hidden_factor.as_expr()
    (s - 1, s - 1)
    """

    entries: sp.ImmutableMatrix
    var: sp.Symbol
    floats_converted: bool = False
    dt: sp.Rational | None = None
    #: τ_ij ≥ 0: channel (i, j) is entries[i, j]·e^{−λτ_ij} (None: no delays)
    delays: sp.ImmutableMatrix | None = None
    #: the denominators as typed (polynomials in var); None: read off the entries
    denominators: sp.ImmutableMatrix | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.entries, sp.MatrixBase) or 0 in self.entries.shape:
            raise InputError(f"entries must be a non-empty sympy Matrix: {_HOW}",
                             value=self.entries)
        shape = self.entries.shape
        _flag(self.floats_converted, "floats_converted")
        if self.delays is not None:
            D = _grid(self.delays, shape, "delay")
            if any(not (t.is_Rational and t >= 0) for t in D):
                raise InputError("delays must be a matrix of the entries' shape with exact "
                                 "rational delays >= 0", value=self.delays)
            object.__setattr__(self, "delays", None if all(t == 0 for t in D) else D)
        _symbol(self.var)
        x = self.var
        given = None if self.denominators is None else _grid(self.denominators, shape,
                                                             "denominator")
        out, nums, dens = [], [], []
        for k, e in enumerate(self.entries):
            e = exact_entry(e, "entry")
            num, den = fraction_as_typed(e)
            if given is not None:  # the typed denominator d: the numerator is e·d
                d = given[k]
                if not d.is_polynomial(x) or d == 0:
                    raise InputError(f"the denominator {d} is not a non-zero polynomial in "
                                     f"{x}", value=d)
                q, r = sp.div(sp.expand(num * d), sp.expand(den), x)
                if r != 0:
                    raise InputError(f"the denominator {d} does not clear the entry {e}",
                                     value=d)
                num, den = q, d
            num, den = sp.expand(num), sp.expand(den)
            if (num.free_symbols | den.free_symbols) - {x}:
                raise InputError(f"the entry {e} has symbols other than {x}: give values "
                                 "first", value=e)
            if not (num.is_polynomial(x) and den.is_polynomial(x)):
                raise InputError(f"the entry {e} is not a rational function of {x}", value=e)
            if any(not c.is_Rational for c in sp.Poly(num, x).all_coeffs() +
                   sp.Poly(den, x).all_coeffs()):
                raise InputError(f"the entry {e} must have rational coefficients", value=e)
            if num != 0 and sp.degree(num, x) > sp.degree(den, x):
                raise InputError(f"the entry {e} is improper (numerator degree above the "
                                 "denominator's)", value=e)
            out.append(e)
            nums.append(num)
            dens.append(den)
        object.__setattr__(self, "entries", sp.ImmutableMatrix(*shape, out))
        object.__setattr__(self, "denominators", sp.ImmutableMatrix(*shape, dens))
        object.__setattr__(self, "_numerators", sp.ImmutableMatrix(*shape, nums))
        object.__setattr__(self, "dt", sample_time(self.dt))

    @property
    def shape(self) -> tuple[int, int]:
        return self.entries.shape

    @property
    def numerators(self) -> sp.ImmutableMatrix:
        """The numerators as typed (entry × typed denominator)."""
        return self._numerators

    @cached_property
    def hidden_factors(self) -> sp.ImmutableMatrix:
        """Per entry, the monic factor its typed numerator and denominator share (1 when
        coprime)."""
        x = self.var
        return sp.ImmutableMatrix(*self.shape, [
            shared_factor(tuple(sp.Poly(n, x).all_coeffs()) if n != 0 else (0,),
                          tuple(sp.Poly(d, x).all_coeffs()), x).as_expr()
            if n != 0 else sp.Integer(1)
            for n, d in zip(self.numerators, self.denominators, strict=True)])

    @cached_property
    def hidden_factor(self) -> sp.Poly:
        """The product of the entries' shared factors: the loop's hidden modes, each entry
        realized as typed (monic; 1 when every entry is coprime)."""
        out = sp.Poly(1, self.var, domain=sp.QQ)
        for h in self.hidden_factors:
            out = out * sp.Poly(h, self.var, domain=sp.QQ)
        return out


@dataclass(frozen=True)
class TransferFunction:
    """An open loop W(λ) = N(λ)/M(λ) · e^{−λτ} with exact rational coefficients.

    Attributes
    ----------
    num, den : tuple of sympy.Rational
        Coefficients of N and M, **highest degree first**; deg N ≤ deg M (< when
        τ > 0), M's leading coefficient non-zero.
    var : sympy.Symbol
    delay : sympy.Rational
        τ ≥ 0 of an exact delay factor e^{−λτ} (no Padé approximation).
    floats_converted : bool
        True when floats were replaced by the exact binary rationals they hold.
    dt : sympy.Rational or None
        None: continuous time (λ = s); a positive rational: a discrete transfer function
        in z with that sample time.
    """

    num: tuple[sp.Rational, ...]
    den: tuple[sp.Rational, ...]
    var: sp.Symbol
    delay: sp.Rational = sp.Integer(0)
    floats_converted: bool = False
    dt: sp.Rational | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "dt", sample_time(self.dt))
        _flag(self.floats_converted, "floats_converted")
        for name in ("num", "den"):
            values = _entries(getattr(self, name), f"{name} coefficient")
            if not values or any(not c.is_Rational for c in values):
                raise InputError(f"{name} coefficients must be rational numbers: {_HOW}",
                                 value=getattr(self, name))
            object.__setattr__(self, name, values)
        _symbol(self.var)
        delay = exact_entry(self.delay, "delay")
        if not delay.is_Rational or delay < 0:
            raise InputError(f"the delay must be a rational number >= 0, got {delay}",
                             value=self.delay)
        object.__setattr__(self, "delay", delay)

    @cached_property
    def hidden_factor(self) -> sp.Poly:
        """The monic factor the typed numerator and denominator share (1 when coprime):
        the loop's hidden modes, kept in the closed loop (no cancelling)."""
        return shared_factor(self.num, self.den, self.var)

    def as_expr(self) -> sp.Expr:
        """W as a sympy expression."""
        x = self.var

        def poly(c):
            return sp.Add(*[a * x ** (len(c) - 1 - k) for k, a in enumerate(c)])
        w = poly(self.num) / poly(self.den)
        return w * sp.exp(-self.delay * x) if self.delay else w

    def to_control(self):
        """The loop as a python-control ``TransferFunction`` (floats; the delay, which
        python-control cannot hold exactly, refused)."""
        import control  # optional dependency

        if self.delay:
            raise InputError("python-control has no exact delay: use control.pade on the "
                             "rational part, or keep the delay in symstab", value=self)
        args = ([float(c) for c in self.num], [float(c) for c in self.den])
        return control.tf(*args, float(self.dt)) if self.dt is not None else control.tf(*args)

    def to_sympy(self):
        """The loop as a sympy.physics.control ``TransferFunction`` (exact; a delay factor
        kept in the numerator)."""
        from sympy.physics.control import TransferFunction as SympyTF

        x = self.var
        num = sp.Poly(self.num, x).as_expr() * (sp.exp(-self.delay * x) if self.delay else 1)
        return SympyTF(num, sp.Poly(self.den, x).as_expr(), x)

    def __str__(self) -> str:
        return str(self.as_expr())


@dataclass(frozen=True)
class QuasiPolynomial:
    """A quasi-polynomial f(λ) = Σ_j P_j(λ) e^{−λτ_j} (P7): the characteristic function
    of a linear equation with constant delays.

    Attributes
    ----------
    terms : tuple of (tau, coeffs)
        Delays τ_j ≥ 0 (exact numbers or symbols), ascending, distinct, the first 0;
        coefficients of P_j **highest degree first** (exact).  A common factor e^{−λτ}
        changes no root, so the smallest delay is shifted to 0.
    var : sympy.Symbol
    floats_converted : bool
    """

    terms: tuple[tuple[sp.Expr, tuple[sp.Expr, ...]], ...]
    var: sp.Symbol
    floats_converted: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.terms, tuple | list) or not self.terms:
            raise InputError(f"terms must be a tuple of (delay, coefficients): {_HOW}",
                             value=self.terms)
        terms = []
        for item in self.terms:
            if not isinstance(item, tuple | list) or len(item) != 2:
                raise InputError(f"a term is a pair (delay, coefficients): {_HOW}", value=item)
            terms.append((exact_entry(item[0], "delay"), _entries(item[1], "coefficient")))
        object.__setattr__(self, "terms", tuple(terms))
        _symbol(self.var)
        _flag(self.floats_converted, "floats_converted")

    @property
    def degree(self) -> int:
        """n: the degree of the delay-free part P_0."""
        return len(self.terms[0][1]) - 1

    @property
    def delays(self) -> tuple[sp.Expr, ...]:
        return tuple(t for t, _ in self.terms[1:])

    @property
    def is_retarded(self) -> bool:
        """Only lower derivatives delayed: deg P_j < deg P_0 for every delayed term."""
        return all(len(c) - 1 < self.degree for _, c in self.terms[1:])

    @property
    def difference_operator(self) -> tuple[tuple[sp.Expr, sp.Expr], ...]:
        """The neutral part: (τ_j, b_j = q_j,n / p_n) for every delayed term of the top
        degree n (empty for a retarded equation).  The roots of a neutral equation
        approach those of the difference operator 1 + Σ_j b_j e^{−λτ_j} as |λ| grows."""
        lead = self.terms[0][1][0]
        return tuple((t, c[0] / lead) for t, c in self.terms[1:]
                     if len(c) - 1 == self.degree and c[0] != 0)

    @property
    def difference_polynomial(self) -> DifferencePolynomial | None:
        """The difference operator as a polynomial in z = e^{−λh} when the neutral delays
        are commensurate and the b_j rational (:mod:`symstab.input.difference`)."""
        return difference_polynomial(self.difference_operator)

    @property
    def is_numeric(self) -> bool:
        return not any(t.free_symbols or any(c.free_symbols for c in cs)
                       for t, cs in self.terms)

    def delay_free(self) -> Polynomial:
        """Σ_j P_j — the polynomial with coefficients a_k + Σ_j b_{k,j} (P8): f at τ = 0."""
        n = max(len(c) for _, c in self.terms)
        total = [sp.Integer(0)] * n
        for _, c in self.terms:
            for k, a in enumerate(c):
                total[n - len(c) + k] += a
        while len(total) > 1 and total[0] == 0:
            total.pop(0)
        params = sorted({s for c in total for s in c.free_symbols},
                        key=lambda s: s.name)
        return Polynomial(tuple(total), self.var, tuple(params), self.floats_converted)

    def as_expr(self) -> sp.Expr:
        x = self.var
        out = sp.Integer(0)
        for tau, c in self.terms:
            p = sp.Add(*[a * x ** (len(c) - 1 - k) for k, a in enumerate(c)])
            out += p * sp.exp(-tau * x) if tau != 0 else p
        return out

    def __str__(self) -> str:
        return str(self.as_expr())
