"""Rightmost characteristic roots of a retarded or neutral quasi-polynomial, verified by
the certified argument principle on a line Re λ = σ (none missed right of it)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from ..errors import InputError, PrecisionError
from ..exact.cauchy import inertia_of_coefficients
from ..frequency.hodograph import mikhailov, roots_right_of
from ..frequency.neutral import require_strongly_stable
from ..input.limits import MAX_ROOTS, MAX_ROOTS_DEGREE, check_count, check_dps, check_real
from ..input.numbers import mp_constant
from ..input.parse import as_quasi_polynomial
from ..numeric.spectral import spectral_roots
from ..options import checked
from ..results import Rendered

__all__ = ["roots", "Roots", "spectral_abscissa"]


@dataclass(frozen=True, repr=False)
class Roots(Rendered):
    """Rightmost characteristic roots of a quasi-polynomial.

    Attributes
    ----------
    quasi : QuasiPolynomial
    roots : tuple of mpmath.mpc
        Refined by Newton's method to ``dps`` digits (the residual checked), by decreasing real
        part; conjugates both listed.
    dps : int
    right : int
        Roots with Re λ > 0 by the certified Mikhailov count.
    sigma : fractions.Fraction
        A line Re λ = σ below the reported roots and above the next one found.
    verified : bool
        Whether the roots reported with Re λ > σ are exactly as many as the certified
        argument principle on the line Re λ = σ counts: then none is missed there.
    """

    quasi: Any
    roots: tuple
    dps: int
    right: int
    verified: bool
    sigma: Fraction = Fraction(0)

    @property
    def spectral_abscissa(self):
        """The largest real part among the roots found."""
        return max(r.real for r in self.roots)

    def to_numpy(self) -> np.ndarray:
        """The roots as a complex numpy array (rounded to double precision)."""
        return np.array([complex(z) for z in self.roots], dtype=complex)

    def plot(self, ax=None, **kwargs):
        """A root map: the roots, the imaginary axis and the line Re λ = σ right of which
        the count is verified."""
        from ..render import plots

        return plots.roots_map(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return f"Roots({self.quasi}, {len(self.roots)} roots, verified={self.verified})"


@checked
def roots(f: object, var: str | sp.Symbol | None = None, *, count: int = 6,
          region: float | None = None, dps: int = 30, at: Mapping | None = None,
          N: int = 48) -> Roots:
    """The rightmost roots of a retarded quasi-polynomial, to ``dps`` digits.

    Initial approximations from a Chebyshev collocation of the delay equation
    (:mod:`symstab.numeric.spectral`), refined by Newton's method in mpmath, and
    *verified*: the number of roots right of a line Re λ = σ just below the reported ones
    is counted by the certified argument principle on that line, so none is missed.

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
    var : str or Symbol, optional
    count : int
        How many rightmost roots (conjugates counted separately).
    region : float, optional
        Instead of ``count``: every root with Re λ > ``region`` (their number is the
        certified count on that line).
    dps : int
        Digits of the refined roots.
    at : mapping, optional
    N : int
        Collocation points.

    Returns
    -------
    Roots

    Examples
    --------
    >>> r = roots("s + exp(-s)", count=2, dps=25)
    >>> import mpmath
    >>> with mpmath.workdps(30):  # the rightmost pair: Lambert W_0(−1), W_{−1}(−1)
    ...     w = [mpmath.lambertw(-1, k) for k in (0, -1)]
    ...     print(all(min(abs(z - v) for v in w) < 1e-24 for z in r.roots))
    True
    >>> r.verified, r.right
    (True, 0)
    """
    import mpmath

    count = check_count(count, "count", MAX_ROOTS)
    dps = check_dps(dps)
    N = check_count(N, "N", 512, low=8)
    if region is not None:
        region = check_real(region, "region")
    q = as_quasi_polynomial(f, var, at=at, neutral=True, constants=True)
    if not q.is_numeric:
        raise InputError("roots needs numeric delays and coefficients (use at=)", value=q)
    require_strongly_stable(q)  # neutral: the certified counts rest on it
    if q.degree > MAX_ROOTS_DEGREE:
        raise InputError(f"roots of an equation of degree {q.degree} are beyond the documented "
                         f"limit {MAX_ROOTS_DEGREE}", value=q.degree)
    terms = [(float(t), [float(c) for c in cs]) for t, cs in q.terms]
    longest = max(t for t, _ in terms)
    if region is not None and region < 0 and longest * -region > 690:
        raise InputError(f"region = {region:g}: on that line |e^(-lambda tau)| = "
                         f"e^{longest * -region:.3g}, beyond the documented 1e300 (the roots "
                         "of a delay equation run to Re lambda = -oo; ask for count= of them)",
                         value=region)
    guesses = spectral_roots(terms, N=N)[: 4 * count + 12]
    ctx = mpmath.mp.clone()
    ctx.dps = dps + 10
    exact = [(mp_constant(ctx, t), [mp_constant(ctx, c) for c in cs]) for t, cs in q.terms]

    def fn(z):
        return sum(ctx.polyval(c, z) * ctx.exp(-t * z) for t, c in exact)

    found: list = []
    for g in guesses:
        try:
            z = ctx.findroot(fn, ctx.mpc(g.real, g.imag), tol=ctx.mpf(10) ** (-2 * dps))
        except (ValueError, ZeroDivisionError):
            continue
        if abs(fn(z)) > ctx.mpf(10) ** (-dps) * (1 + abs(z)) ** q.degree:
            continue
        if all(abs(z - w) > ctx.mpf(10) ** (-dps // 2) for w in found):
            found.append(z)
    found.sort(key=lambda z: (-float(z.real), abs(float(z.imag)), float(z.imag)))
    if region is not None:  # every root right of the given line, however many
        sigma = Fraction(region).limit_denominator(10**9)
        want = roots_right_of(q, sigma)
        if want == math.inf:
            raise InputError(f"a neutral chain of roots lies right of Re lambda = {region:g}: "
                             "infinitely many roots there (ask for count= of them)",
                             value=region)
        if want > len(guesses):
            return roots(q, count=want, dps=dps, N=2 * N, region=region)
        keep = [z for z in found if float(z.real) > sigma]
        ctx.dps = dps
        right = mikhailov(q).right if len(q.terms) > 1 else \
            inertia_of_coefficients(q.terms[0][1])[0].right
        return Roots(q, tuple(ctx.mpc(z) for z in keep), dps, right, len(keep) == want,
                     sigma)
    # a line Re λ = σ below the roots reported and above the next one found
    keep = found[:count]
    while len(keep) < len(found) and abs(found[len(keep)] - keep[-1].conjugate()) < \
            1e-12 * (1 + abs(keep[-1])):
        keep = found[: len(keep) + 1]  # never split a conjugate pair
    last = float(keep[-1].real) if keep else 0.0
    below = [float(z.real) for z in found[len(keep):] if float(z.real) < last - 1e-9]
    sigma = Fraction((last + below[0]) / 2 if below else last - 0.5).limit_denominator(10**6)
    if sigma > 0:
        sigma = Fraction(0)  # at least the right half-plane
    try:
        certified_sigma = roots_right_of(q, sigma)
    except PrecisionError:  # uncertain, or too near a neutral chain's line
        certified_sigma = None
    if len(q.terms) > 1:
        certified = mikhailov(q).right
    else:
        certified = inertia_of_coefficients(q.terms[0][1])[0].right
    ctx.dps = dps
    verified = certified_sigma is not None and \
        sum(1 for z in keep if float(z.real) > sigma) == certified_sigma
    found = keep
    return Roots(q, tuple(ctx.mpc(z) for z in found), dps, certified, bool(verified), sigma)


@checked
def spectral_abscissa(f: object, var: str | sp.Symbol | None = None, *,
                      at: Mapping | None = None, dps: int = 20) -> Any:
    """The largest real part of a characteristic root (from :func:`roots`).

    Parameters
    ----------
    f : str, sympy expression or QuasiPolynomial
    var : str or Symbol, optional
    at : mapping, optional
    dps : int

    Returns
    -------
    mpmath.mpf

    Examples
    --------
    >>> float(spectral_abscissa("s + exp(-s)"))  # Re W_0(−1)
    -0.31813150520476413
    """
    return roots(f, var, count=2, dps=check_dps(dps), at=at).spectral_abscissa
