"""Periodic systems (P10): monodromy matrices, Floquet multipliers and their verdict.

dx/dt = A(t)x with T-periodic A(t) is asymptotically stable iff every Floquet multiplier
(eigenvalue of the monodromy matrix B = X(T), X' = A(t)X, X(0) = E) lies inside the unit
circle.  B is computed numerically with an error estimate; each multiplier gets a
perturbation estimate (its eigenvalue condition number times the error of B), and a
verdict is only given when every multiplier is separated from ``|ρ|`` = 1 by more than that
estimate.  The exception is structural: when ∫₀ᵀ tr A(t) dt = 0 exactly (undamped Hill
equations), det B = 1, and a 2×2 real B with a non-real pair of multipliers has both of
them *exactly* on the circle (ρ₂ = ρ̄₁, ρ₁ρ₂ = 1): bounded, marginally stable solutions.
The paper's alternative, the argument principle for det(B − ρE) along ``|ρ|`` = 1, is run
with the certified engine on the exact characteristic polynomial of the computed B (an
exact count through the bilinear map above degree 16).  Reading the system:
:mod:`symstab.periodic.system`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from ..errors import InputError, PrecisionError, shown
from ..exact.circle import circle_inertia
from ..input.limits import (
    MAX_ESCALATION_DIMENSION,
    check_dps,
)
from ..input.models import Polynomial
from ..numeric.argument import disc_count
from ..numeric.intervals import HAVE_FLINT
from ..numeric.monodromy import EXTRAPOLATION_FROM, monodromy_matrix, mp_monodromy
from ..options import checked
from ..results import ArgumentCertificate, Rendered, Verdict
from .system import PeriodicSystem, companion_matrix, periodic_system

__all__ = ["Monodromy", "Floquet", "PeriodicSystem", "periodic_system", "monodromy",
           "floquet", "companion_matrix", "multiplier_verdict"]

METHODS = ("auto", "collocation", "extrapolation", "taylor", "euler", "rk4", "dop853", "mp")


@dataclass(frozen=True, repr=False)
class Monodromy(Rendered):
    """The monodromy matrix B = X(T) of dx/dt = A(t)x.

    Attributes
    ----------
    matrix : numpy.ndarray
    error : float
        Estimated max-entry error of ``matrix`` (an estimate, see the method).
    method : str
    period : float
    system : PeriodicSystem
    mp : mpmath matrix or None
        The high-precision matrix (method ``"mp"``).
    dps : int or None
        Its digits.
    """

    matrix: np.ndarray = field(compare=False)
    error: float
    method: str
    period: float
    system: PeriodicSystem = field(compare=False)
    mp: Any = field(default=None, compare=False)
    dps: int | None = None

    def to_numpy(self) -> np.ndarray:
        """The monodromy matrix as a float numpy array (a copy)."""
        return np.array(self.matrix, dtype=float)

    @property
    def multipliers(self) -> np.ndarray:
        """Eigenvalues of the matrix (floating point; :func:`floquet` adds the verdict)."""
        return np.linalg.eigvals(self.matrix)

    @property
    def spectral_radius(self) -> float:
        """max ``|ρ|`` over the multipliers."""
        return float(np.max(np.abs(self.multipliers)))

    def __repr__(self) -> str:
        return f"Monodromy(n={self.system.n}, method={shown(self.method)}, error={self.error:.2g})"


@checked
def monodromy(A: object, t: str | sp.Symbol | None = None, T: object = None, *,
              method: str = "auto", dps: int | None = None, steps: int = 1000,
              rtol: float = 1e-12, var: str | sp.Symbol | None = None,
              at: dict | None = None) -> Monodromy:
    """The monodromy matrix of dx/dt = A(t)x over one period (P10), with an error estimate.

    Parameters
    ----------
    A : sympy Matrix in t, nested lists, callable t ↦ array, or a scalar equation
        See :func:`periodic_system`.
    t : str or sympy.Symbol, optional
        The time variable of a symbolic A (default ``t``).
    T : number, sympy expression or string
        The period (``"pi"``, ``2*sp.pi``, ``6.28``).
    method : {"auto", "collocation", "extrapolation", "taylor", "euler", "rk4", "dop853", "mp"}
        Gauss–Legendre collocation (order 16, adaptive pieces), Gragg–Bulirsch–Stoer
        extrapolation (order 14, adaptive pieces: explicit, cheaper for large n), the
        Taylor series of the fundamental matrix (symbolic A(t) = C₀ + Σ φ_k(t) C_k with
        few distinct analytic φ_k: the fastest for large n), the paper's fixed-step Euler
        and Runge–Kutta (``steps``), scipy's DOP853 (``rtol``), or mpmath's Taylor
        integrator (symbolic A only).  ``"auto"`` (default) takes collocation below
        n = 16, and from there the Taylor series for a symbolic A(t) (extrapolation when
        its functions are not analytic) and extrapolation for a callable.
    dps : int, optional
        Digits for ``"mp"`` (giving it implies that method); the estimate compares
        ``dps`` with ``dps + 10``.
    steps : int
        Fixed steps of ``euler`` and ``rk4``.
    rtol : float
        Tolerance of collocation, extrapolation, the Taylor series and DOP853.
    var : str or sympy.Symbol, optional
        The derivative symbol of a scalar equation.
    at : dict, optional
        Parameter values substituted before compiling.

    Returns
    -------
    Monodromy
        ``matrix`` and ``error``: for collocation and extrapolation Richardson's estimate and
        rounding, for the Taylor series its remainder, the functions' coefficient tails
        and rounding, for the others the difference of two resolutions; ``method`` is the
        one used (``"auto"`` resolved).

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> M = monodromy(sp.Matrix([[-1, sp.cos(t)], [0, -2]]), t, 2 * sp.pi)
    >>> round(float(M.matrix[0, 0]), 12), M.error < 1e-12
    (0.001867442732, True)
    """
    system = periodic_system(A, t, T, var=var, at=at)
    if dps is not None:
        check_dps(dps)
        method = "mp"
    if method not in METHODS:
        raise InputError(f"unknown method {shown(method)}; choose one of {', '.join(METHODS)}",
                         value=method)
    auto = method == "auto"
    if auto:
        method = ("collocation" if system.n < EXTRAPOLATION_FROM else
                  "taylor" if getattr(system.A, "structure", None) is not None else
                  "extrapolation")
    if method == "taylor" and getattr(system.A, "structure", None) is None:
        raise InputError("method 'taylor' needs a symbolic A(t) (it reads A as C0 + Σ "
                         "f_k(t) C_k over its distinct functions of t)", value=method)
    if not isinstance(steps, int) or isinstance(steps, bool) or steps < 1:
        raise InputError(f"steps must be a positive integer, got {shown(steps)}", value=steps)
    if not (isinstance(rtol, float | int) and 0 < rtol < 1):
        raise InputError(f"rtol must be a number in (0, 1), got {shown(rtol)}", value=rtol)
    if method == "mp" and system.matrix is None:
        raise InputError("method 'mp' needs A(t) as a sympy matrix (it is recompiled for "
                         "mpmath)")
    if method == "dop853":
        try:
            import scipy  # noqa: F401
        except ImportError:  # pragma: no cover - scipy is in the dev and all extras
            raise InputError("method 'dop853' needs scipy: pip install symstab[scipy]") from None
    T_arg: Any = system.period
    if method == "mp":
        Te = system.period_exact

        def T_arg(ctx):  # the exact period at the working precision
            return ctx.mpf(str(sp.N(Te, ctx.dps + 10)))
    if method == "mp":
        import mpmath

        digits = dps or 30
        _, cols1 = mp_monodromy(system.A.mp, T_arg, system.n, digits)
        X, cols = mp_monodromy(system.A.mp, T_arg, system.n, digits + 10)
        with mpmath.workdps(digits + 10):
            mpB = mpmath.matrix(cols).T
            err = max(abs(a - b) for c1, c2 in zip(cols1, cols, strict=True)
                      for a, b in zip(c1, c2, strict=True))
        return Monodromy(X, float(err), method, system.period, system, mp=mpB, dps=digits)
    try:
        with np.errstate(all="ignore"):
            try:
                X, err = monodromy_matrix(system.A, T_arg, system.n, method=method,
                                          steps=steps, rtol=rtol)
            except ValueError:  # not analytic, or the series does not converge
                if not (auto and method == "taylor"):
                    raise
                method = "extrapolation"
                X, err = monodromy_matrix(system.A, T_arg, system.n, method=method,
                                          steps=steps, rtol=rtol)
    except ValueError as exc:  # the integration did not converge
        raise InputError(f"{exc} (is A(t) finite and smooth on [0, T]?)") from None
    if not (np.isfinite(X).all() and np.isfinite(err)):
        raise InputError("the fundamental matrix is not finite: A(t) is singular or "
                         "overflows on [0, T]")
    return Monodromy(X, float(err), method, system.period, system)


# ---------------------------------------------------------------- multipliers and verdict


def perturbation(B: np.ndarray, error: float) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of B and, for each, cond_i·‖ΔB‖₂ with ‖ΔB‖₂ ≤ n·max``|ΔB_ij|`` (first-order
    perturbation; cond_i = ‖y_i‖‖x_i‖/``|y_i^H x_i|`` from the right and left eigenvectors)."""
    n = B.shape[0]
    rho, V = np.linalg.eig(B)
    try:
        W = np.linalg.inv(V)  # rows: left eigenvectors with y_i^H x_i = 1
        cond = np.linalg.norm(W, axis=1) * np.linalg.norm(V, axis=0)
    except np.linalg.LinAlgError:
        cond = np.full(n, np.inf)
    rounding = np.finfo(float).eps * np.linalg.norm(B, 2)
    return rho, cond * (n * error + rounding)


def perturbation_batch(B: np.ndarray, errors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`perturbation` for a stack of matrices (count, n, n) at once (one chart
    row), the same estimates."""
    n = B.shape[1]
    rho, V = np.linalg.eig(B)
    try:
        W = np.linalg.inv(V)
    except np.linalg.LinAlgError:  # a defective one in the row: each on its own
        pairs = [perturbation(b, float(e)) for b, e in zip(B, errors, strict=True)]
        return np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])
    cond = np.linalg.norm(W, axis=2) * np.linalg.norm(V, axis=1)
    rounding = np.finfo(float).eps * np.linalg.norm(B, 2, axis=(1, 2))
    return rho, cond * (n * np.asarray(errors)[:, None] + rounding[:, None])


def multiplier_verdict(rho: np.ndarray, delta: np.ndarray, *,
                       det_one: bool = False) -> tuple[Verdict | None, str]:
    """The verdict from multipliers and their error estimates, or None when undecided.

    ``det_one``: det B = 1 exactly (∫ tr A = 0) and B real; then a 2×2 B with a non-real
    pair has both multipliers exactly on the circle, and distinct: marginally stable.

    >>> multiplier_verdict(np.array([0.5, 0.99]), np.array([1e-12, 1e-12]))[0].name
    'ASYMPTOTICALLY_STABLE'
    """
    rho = np.asarray(rho)
    return _decide(rho, np.abs(rho) - 1, np.asarray(delta), det_one)


def _exact(x) -> Fraction:
    """A float or an mpmath mpf as the binary rational it holds."""
    if hasattr(x, "man_exp"):
        man, exp = x.man_exp
        return Fraction(int(man)) * Fraction(2) ** int(exp)
    return Fraction(float(x))


def charpoly_fractions(B) -> list[Fraction]:
    """det(ρE − B) for the entries of B (floats, or an mpmath matrix) read exactly,
    highest degree first."""

    if hasattr(B, "tolist") and not isinstance(B, np.ndarray):  # mpmath matrix
        n = B.rows
        entries = [_exact(B[i, j]) for i in range(n) for j in range(n)]
    else:
        n = B.shape[0]
        entries = [_exact(x) for x in np.asarray(B).ravel()]
    if HAVE_FLINT:
        import flint

        M = flint.fmpq_mat(n, n, [flint.fmpq(q.numerator, q.denominator) for q in entries])
        coeffs = M.charpoly().coeffs()[::-1]
        return [Fraction(int(c.p), int(c.q)) for c in coeffs]
    from sympy.polys.matrices import DomainMatrix

    D = DomainMatrix([[sp.QQ(q.numerator, q.denominator) for q in entries[i * n:(i + 1) * n]]
                      for i in range(n)], (n, n), sp.QQ)
    return [Fraction(int(c.numerator), int(c.denominator)) for c in D.charpoly()]


@dataclass(frozen=True, repr=False)
class Floquet(Rendered):
    """Floquet multipliers of a periodic system and the verdict (P10).

    Attributes
    ----------
    monodromy : Monodromy
    multipliers : tuple of complex
        Eigenvalues of B, largest modulus first.
    errors : tuple of float
        Their perturbation estimates (condition number × error of B).
    spectral_radius : float
    verdict : Verdict
    reason : str
        Why the verdict holds (which margin, or the exact structure).
    winding : int or None
        Roots of det(B − ρE) inside ``|ρ|`` < 1 for the computed B (``n`` means stable):
        by the certified argument principle along ``|ρ|`` = 1 (the paper's alternative)
        up to n = ``WINDING_UP_TO``, exactly by the bilinear map and Cauchy indices above
        (the winding of a degree-48 polynomial needs thousands of bits; the exact count
        takes 0.1 s).
    certificate : ArgumentCertificate or None
        The argument principle's pieces (None for the exact count).
    """

    monodromy: Monodromy
    multipliers: tuple[complex, ...]
    errors: tuple[float, ...]
    spectral_radius: float
    verdict: Verdict
    reason: str
    winding: int | None = None
    certificate: ArgumentCertificate | None = None

    def to_numpy(self) -> np.ndarray:
        """The Floquet multipliers as a complex numpy array."""
        return np.array(self.multipliers, dtype=complex)

    @property
    def exponents(self) -> tuple[complex, ...]:
        """Floquet exponents log(ρ)/T (principal branch)."""
        T = self.monodromy.period
        return tuple(complex(np.log(complex(r)) / T) for r in self.multipliers)

    @property
    def inside(self) -> int:
        """Multipliers with ``|ρ|`` < 1 by the eigenvalues (compare ``winding``)."""
        return sum(abs(r) < 1 for r in self.multipliers)

    def hodograph(self, alpha: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(α, F(α) = det(B − e^{iα}E)) for drawing (Fig. 4)."""
        if alpha is None:
            alpha = np.linspace(0, 2 * np.pi, 2001)
        c = np.poly(self.monodromy.matrix)
        n = self.monodromy.matrix.shape[0]
        return alpha, (-1) ** n * np.polyval(c, np.exp(1j * alpha))

    def plot(self, ax=None, *, three_d: bool = False):
        """The hodograph F(α) = det(B − e^{iα}E), flat or in 3-D with z ∝ α (Fig. 4)."""
        from ..render import plots

        return plots.floquet(self, ax=ax, three_d=three_d)

    def __repr__(self) -> str:
        return (f"Floquet(verdict={self.verdict.name}, spectral_radius="
                f"{self.spectral_radius:.6g}, winding={self.winding})")


def _mp_multipliers(M: Monodromy) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Multipliers of a high-precision monodromy matrix, their distance to the circle
    (|ρ| − 1, computed in mpmath) and perturbation estimates (mpmath eigenvectors)."""
    import mpmath

    B, n = M.mp, M.system.n
    with mpmath.workdps(mpmath.mp.dps + 10 if mpmath.mp.dps > 40 else 50):
        E, EL, ER = mpmath.eig(B, left=True, right=True)
        rho, dist, delta = [], [], []
        for i in range(n):
            x = ER[:, i]
            y = EL[i, :]
            cond = mpmath.norm(x) * mpmath.norm(y) / abs((y * x)[0, 0])
            rho.append(complex(E[i]))
            dist.append(float(abs(E[i]) - 1))
            delta.append(float(cond * (n * mpmath.mpf(M.error) + mpmath.eps * 10)))
    return np.array(rho), np.array(dist), np.array(delta)


def _decide(rho, dist, delta, det_one: bool) -> tuple[Verdict | None, str]:
    if np.any(dist - delta > 0):
        k = int(np.argmax(dist - delta))
        return Verdict.UNSTABLE, (f"|ρ| − 1 = {dist[k]:.3g} > 0 by more than its error "
                                  f"estimate {delta[k]:.2g}")
    if np.all(dist + delta < 0):
        return Verdict.ASYMPTOTICALLY_STABLE, (f"every |ρ| < 1 by more than its error "
                                               f"estimate (spectral radius "
                                               f"{1 + dist.max():.6g})")
    if det_one and len(rho) == 2 and np.all(np.abs(rho.imag) > delta):
        return Verdict.MARGINALLY_STABLE, ("det B = 1 exactly (∫ tr A dt = 0) and the two "
                                           "multipliers are a non-real pair: both lie on "
                                           "|ρ| = 1, distinct (bounded, not asymptotically "
                                           "stable)")
    return None, "a multiplier is within its error estimate of |ρ| = 1"


WINDING_UP_TO = 16  # the argument principle's degree; above, the exact count


def winding_count(coeffs: list[Fraction]) -> tuple[int | None, ArgumentCertificate | None]:
    """Roots inside ``|ρ|`` < 1 of a real polynomial with exact coefficients (highest
    first) and the argument principle's certificate: the certified winding along
    ``|ρ|`` = 1 up to degree ``WINDING_UP_TO`` (None when a root is within rounding of the
    circle), the exact count through the bilinear map above (no certificate; a root on
    the circle is counted as not inside)."""
    if len(coeffs) - 1 <= WINDING_UP_TO:
        try:
            return disc_count(coeffs)
        except PrecisionError:
            return None, None  # a multiplier within rounding of the circle
    rho = sp.Dummy("rho")
    counts, _ = circle_inertia(Polynomial(tuple(sp.Rational(c.numerator, c.denominator)
                                                for c in coeffs), rho))
    return counts.inside, None


def floquet_from_monodromy(M: Monodromy, *, winding: bool = True,
                           escalate: bool = True,
                           multipliers: tuple[np.ndarray, np.ndarray] | None = None
                           ) -> Floquet:
    """Multipliers, their error estimates, the verdict and the certified winding of B.

    When no verdict is separated from the circle and A(t) is symbolic, the monodromy
    matrix is recomputed with mpmath at 30, then 60 digits (``escalate``).
    ``multipliers``: (ρ, their error estimates) of B when already computed
    (:func:`perturbation_batch` for a chart row)."""
    B = M.matrix
    ti = M.system.trace_integral
    det_one = ti is not None and ti == 0
    if M.mp is not None:
        rho, dist, delta = _mp_multipliers(M)
    else:
        rho, delta = multipliers if multipliers is not None else perturbation(B, M.error)
        dist = np.abs(rho) - 1
    order = np.argsort(-dist, kind="stable")
    rho, dist, delta = rho[order], dist[order], delta[order]
    verdict, reason = _decide(rho, dist, delta, det_one)
    nxt = 30 if M.dps is None else 60 if M.dps < 60 else None
    if verdict is None and escalate and M.system.matrix is not None and nxt is not None \
            and M.system.n <= MAX_ESCALATION_DIMENSION:
        finer = monodromy(M.system, dps=nxt)
        F = floquet_from_monodromy(finer, winding=winding)
        return replace(F, reason=F.reason + f" (raised to {nxt} digits: B to {finer.error:.1e})")
    count = cert = None
    if winding:
        count, cert = winding_count(charpoly_fractions(B if M.mp is None else M.mp))
    if verdict is None:
        shown_rho = np.round(rho[:8], 12).tolist()
        more = f" and {len(rho) - 8} more" if len(rho) > 8 else ""
        slow = ("" if M.system.n <= MAX_ESCALATION_DIMENSION else
                f" (not raised by itself above n = {MAX_ESCALATION_DIMENSION}: mpmath's "
                f"integration takes minutes from n = 8)")
        raise PrecisionError(
            f"cannot decide: {reason} (multipliers {shown_rho}{more}, error estimates "
            f"{[float(f'{d:.2g}') for d in delta[:8]]}); tighten rtol or use dps={slow}",
            value=float(np.abs(rho).max()))
    if count is not None and verdict is not Verdict.MARGINALLY_STABLE:
        eig_inside = int(np.sum(dist < 0))
        if count != eig_inside:
            raise PrecisionError(f"the certified winding ({count} inside) disagrees with the "
                                 f"eigenvalues ({eig_inside} inside)")
    return Floquet(M, tuple(complex(r) for r in rho), tuple(float(d) for d in delta),
                   float(1 + dist.max()), verdict, reason, count, cert)


@checked
def floquet(A: object, t: str | sp.Symbol | None = None, T: object = None, *,
            method: str = "auto", dps: int | None = None, steps: int = 1000,
            rtol: float = 1e-12, var: str | sp.Symbol | None = None,
            at: dict | None = None, winding: bool = True,
            escalate: bool = True) -> Floquet:
    """Floquet multipliers and the stability verdict of dx/dt = A(t)x (P10).

    Parameters
    ----------
    A, t, T, method, dps, steps, rtol, var, at
        As for :func:`monodromy` (``A`` may also be a :class:`Monodromy`).
    winding : bool
        Also run the certified argument principle for det(B − ρE) on ``|ρ|`` = 1.
    escalate : bool
        When a multiplier is within its error estimate of the circle and A(t) is
        symbolic, recompute B with mpmath at 30, then 60 digits (up to n =
        ``MAX_ESCALATION_DIMENSION``; larger systems raise the PrecisionError at once).

    Returns
    -------
    Floquet

    Raises
    ------
    PrecisionError
        When a multiplier is within its error estimate of the unit circle (after the
        escalation) and no exact structure decides.

    Examples
    --------
    The damped Mathieu equation y'' + 0.2y' + (2 − 0.4 cos 2t)y = 0:

    >>> F = floquet("s^2 + 0.2 s + 2 - 0.4 cos(2t)", "t", "pi")
    >>> F.verdict.name, F.winding, round(F.spectral_radius, 6)
    ('ASYMPTOTICALLY_STABLE', 2, 0.730403)

    Undamped, the stable points are bounded only:

    >>> floquet("s^2 + 2 - 0.4 cos(2t)", "t", "pi").verdict.name
    'MARGINALLY_STABLE'
    """
    M = A if isinstance(A, Monodromy) else monodromy(A, t, T, method=method, dps=dps,
                                                     steps=steps, rtol=rtol, var=var, at=at)
    return floquet_from_monodromy(M, winding=winding, escalate=escalate)
