"""Multi-input multi-output loops: the generalized Nyquist criterion, exactly.

For the loop L(λ)K in unit negative feedback (K a constant matrix, the identity by
default) the return difference is det(I + L(λ)K) = φ_cl(λ)/φ_ol(λ) (see
:mod:`symstab.exact.transfer`): φ_ol the open-loop pole polynomial (det(λE − A) for a
state-space loop, every mode; the McMillan denominator for a transfer matrix), φ_cl the
closed-loop characteristic polynomial.  Along the Nyquist contour (poles on the axis
passed on the right) det(I + L K) winds N = P − Z times counter-clockwise round 0, P and
Z the right-half-plane roots of φ_ol and φ_cl; both counts are exact inertia (Cauchy
index), and ``method="certified"`` recounts Z with the certified ball engine.  The
characteristic loci — the eigenvalues of L(iω)K — are the picture.
"""

from __future__ import annotations

import math
from functools import partial
from itertools import combinations

import numpy as np
import sympy as sp

from ..errors import InputError, PrecisionError, shown
from ..exact.cauchy import inertia_of_coefficients
from ..exact.charpoly import charpoly_coefficients
from ..exact.transfer import closed_loop_matrix, closed_loop_polynomial, pole_polynomial
from ..input.limits import MAX_MIMO_SIZE
from ..input.models import StateSpace, TransferFunction, as_fraction
from ..input.numbers import exact_matrix
from ..input.parse import as_quasi_polynomial
from ..input.readers import as_transfer_matrix
from ..numeric.matching import match_roots
from ..results import Verdict, verdict_from_inertia
from .axis import (
    axis_frequencies,
    certified_right,
    exact_count,
    poly_of,
    polynomial_count,
    quasi_count,
    quasi_fractions,
)
from .results import MimoNyquist

__all__ = ["mimo_nyquist", "loop_at_a_time"]


def _feedback(K, size: tuple[int, int]) -> sp.Matrix:
    """K (inputs × outputs) for u = −K y; the identity by default."""
    m, p = size
    if K is None:
        if m != p:
            raise InputError(f"a {p}×{m} loop (outputs × inputs) is not square: give "
                             "feedback=K with K inputs × outputs", value=size)
        return sp.eye(m)
    M, _ = exact_matrix(K, what="feedback")
    if M.shape != (m, p):
        raise InputError(f"feedback must be {m}×{p} (inputs × outputs), got "
                         f"{M.rows}×{M.cols}", value=K)
    if M.free_symbols:
        raise InputError("feedback must be numeric", value=K)
    return M


_Z = sp.Dummy("z")


def _groups(expr: sp.Expr, x: sp.Symbol) -> dict[int, sp.Expr]:
    """A rational function of x and Z = e^{−hx} (Z only in numerators) grouped by the
    power of Z: {k: coefficient, a rational function of x}, each in lowest terms."""
    num, den = sp.fraction(sp.together(expr))
    out = {}
    for (k,), c in sp.Poly(sp.expand(num), _Z).terms():
        out[k] = sp.cancel(c / den)
    return out


def _delayed_loop(loop, K: sp.Matrix, x: sp.Symbol):
    """(φ_ol, the closed-loop quasi-polynomial φ_ol·det(I + L K)) of a loop with channel
    delays, all multiples of h (their gcd): e^{−τx} = Z^{τ/h}.  φ_ol is the lcm of the
    denominators of every minor's terms grouped by delay (differently delayed terms never
    cancel)."""
    taus = [sp.Rational(t) for t in loop.delays if t != 0]
    h = sp.Rational(math.gcd(*(t.p for t in taus)), math.lcm(*(t.q for t in taus)))
    L = sp.Matrix(loop.entries).multiply_elementwise(
        sp.Matrix(loop.delays).applyfunc(lambda t: _Z ** int(t / h)))
    p, m = L.shape
    if max(p, m) > MAX_MIMO_SIZE:
        raise InputError(f"a {p}×{m} loop with channel delays: every minor is formed, at most "
                         f"{MAX_MIMO_SIZE}×{MAX_MIMO_SIZE} (the documented limit)", value=(p, m))
    acc = sp.Poly(1, x, domain=sp.QQ)
    for k in range(1, min(p, m) + 1):
        for rows in combinations(range(p), k):
            for cols in combinations(range(m), k):
                minor = L.extract(list(rows), list(cols)).det(method="berkowitz")
                for r in _groups(minor, x).values():
                    acc = acc.lcm(sp.Poly(sp.fraction(r)[1], x, domain=sp.QQ))
    acc = acc.monic() * loop.hidden_factor  # the entries' shared factors, as typed
    d = (sp.eye(p) + L * K).det(method="berkowitz")
    total = sp.Integer(0)
    for k, r in _groups(d * acc.as_expr(), x).items():
        total += sp.cancel(r) * sp.exp(-k * h * x)
    return acc, as_quasi_polynomial(total, x)


def _polys(loop, K: sp.Matrix, x: sp.Symbol) -> tuple[sp.Poly, sp.Poly]:
    """(φ_ol, φ_cl) exactly, both with rational coefficients."""
    if isinstance(loop, StateSpace):
        if loop.params:
            raise InputError("the state-space loop has parameters; give values first",
                             value=loop)
        A, B, C, D = (sp.Matrix(M) for M in (loop.A, loop.B, loop.C, loop.D))
        Acl, detF = closed_loop_matrix(A, B, C, D, K)
        ol, _ = charpoly_coefficients(A)
        cl, _ = charpoly_coefficients(Acl)
        return (sp.Poly(ol, x, domain=sp.QQ),
                sp.Poly([c * detF for c in cl], x, domain=sp.QQ))
    L = sp.Matrix(loop.entries)
    poles = pole_polynomial(L, x)
    H = loop.hidden_factor  # the entries' shared factors, as typed: in both polynomials
    return poles * H, closed_loop_polynomial(L, K, x, poles) * H


def _loci(loop, K: sp.Matrix, x: sp.Symbol, count: int = 600) -> dict:
    """ω, the eigenvalues of L(iω)K (continued branch by branch) and det(I + L K)."""
    if isinstance(loop, StateSpace):
        A, B, C, D = (np.array(sp.Matrix(M).evalf(), dtype=float)
                      for M in (loop.A, loop.B, loop.C, loop.D))
        n = A.shape[0]
        poles = np.linalg.eigvals(A) if n else np.array([])

        def L_at(w):
            return C @ np.linalg.solve(1j * w * np.eye(n) - A, B) + D
    else:
        entries = sp.Matrix(loop.entries)
        if getattr(loop, "delays", None) is not None:
            entries = entries.multiply_elementwise(
                sp.Matrix(loop.delays).applyfunc(lambda t: sp.exp(-t * x)))
        f = sp.lambdify(x, entries, "numpy")
        den = pole_polynomial(sp.Matrix(loop.entries), x)
        poles = np.roots([float(c) for c in den.all_coeffs()]) if den.degree() > 0 else \
            np.array([])

        def L_at(w):
            return np.array(f(1j * w), dtype=complex)
    Kf = np.array(K.evalf(), dtype=float)
    mags = np.abs(poles[np.abs(poles) > 0]) if len(poles) else np.array([1.0])
    lo = max(1e-3 * (mags.min() if mags.size else 1.0), 1e-6)
    hi = 1e3 * max(mags.max() if mags.size else 1.0, 1.0)
    w = np.logspace(np.log10(lo), np.log10(hi), count)
    p = Kf.shape[1]
    eig = np.full((count, p), np.nan, dtype=complex)
    det = np.full(count, np.nan, dtype=complex)
    prev = before = None
    for k, wk in enumerate(w):
        with np.errstate(all="ignore"):
            try:
                G = L_at(wk) @ Kf
            except np.linalg.LinAlgError:  # a pole on the axis: an off-scale point
                prev = before = None
                continue
        if not np.isfinite(G).all():
            prev = before = None
            continue
        ev = np.linalg.eigvals(G)
        if prev is not None:  # continue each branch from the last points
            ev = match_roots(prev, ev, before)
        before = prev
        eig[k] = ev
        det[k] = np.linalg.det(np.eye(p) + G)
        prev = ev
    return {"omega": w, "loci": eig, "det": det}


def mimo_nyquist(L: object, var: str | sp.Symbol | None = None, *, feedback: object = None,
                 method: str = "auto", use_flint: bool | None = None) -> MimoNyquist:
    """The generalized Nyquist criterion for a multi-input multi-output loop (called by
    :func:`symstab.nyquist` for such loops); see the module docstring."""
    if method not in ("auto", "certified"):
        raise InputError(f"unknown method {shown(method)}: use auto or certified", value=method)
    x = sp.Symbol(str(var)) if var is not None else None
    loop = as_transfer_matrix(L, x)
    if loop.dt is not None:
        raise InputError(f"a discrete-time loop (dt = {loop.dt}): the generalized Nyquist "
                         "criterion here follows continuous loops; stability(...) decides "
                         "the discrete closed loop", value=L)
    if isinstance(loop, TransferFunction):  # pragma: no cover - read as 1×1 above
        raise AssertionError
    if isinstance(loop, StateSpace):
        x = x or sp.Symbol("s")
        size = (loop.shape[1], loop.shape[2])  # inputs, outputs
    else:
        x = loop.var
        size = (loop.shape[1], loop.shape[0])
    K = _feedback(feedback, size)
    if getattr(loop, "delays", None) is not None:
        return _delayed_nyquist(loop, K, x)
    ol, cl = _polys(loop, K, x)
    if cl.degree() < 1:
        raise InputError("the closed-loop polynomial is a constant", value=L)
    ol_p = poly_of([as_fraction(c) for c in ol.all_coeffs()], x)
    cl_coeffs = [as_fraction(c) for c in cl.all_coeffs()]
    cl_p = poly_of(cl_coeffs, x)
    inertia_ol, _ = inertia_of_coefficients(ol_p.coeffs)
    inertia_cl, simple = inertia_of_coefficients(cl_p.coeffs)
    P = inertia_ol.right
    open_axis = axis_frequencies(ol_p) if inertia_ol.imaginary else ()
    samples = partial(_loci, loop, K, x)
    if inertia_cl.imaginary:
        return MimoNyquist(loop, K, ol_p, cl_p, P, open_axis, None, inertia_cl.right,
                           axis_frequencies(cl_p), verdict_from_inertia(inertia_cl, simple),
                           None, samples, *_hidden(loop))
    cert = exact_count(cl_coeffs, use_flint, inertia_cl) if method == "auto" else \
        polynomial_count(cl_coeffs, use_flint)
    n = len(cl_coeffs) - 1
    if (n - cert.quarters) % 2:  # pragma: no cover - the count of a real polynomial
        raise PrecisionError("the closed-loop count is not an integer", value=cert.quarters)
    Z = (n - cert.quarters) // 2
    if Z != inertia_cl.right:
        raise PrecisionError(f"the certified winding says Z = {Z}, the exact inertia "
                             f"{inertia_cl.right}", value=Z)
    verdict = Verdict.ASYMPTOTICALLY_STABLE if Z == 0 else Verdict.UNSTABLE
    return MimoNyquist(loop, K, ol_p, cl_p, P, open_axis, P - Z, Z, (), verdict, cert, samples,
                       *_hidden(loop))


def _delayed_nyquist(loop, K: sp.Matrix, x: sp.Symbol) -> MimoNyquist:
    """The criterion with delays on the channels: Z by the certified count of the
    closed-loop quasi-polynomial (engine on [0, Ω] and the exact tail)."""
    ol, q = _delayed_loop(loop, K, x)
    ol_p = poly_of([as_fraction(c) for c in ol.all_coeffs()], x)
    inertia_ol, _ = inertia_of_coefficients(ol_p.coeffs)
    P = inertia_ol.right
    open_axis = axis_frequencies(ol_p) if inertia_ol.imaginary else ()
    P0, delayed = quasi_fractions(q)
    if sum(c[-1] for c, _ in delayed) + P0[-1] == 0:
        raise PrecisionError("the closed loop has the root λ = 0", value=q)
    cert, _ = quasi_count(P0, delayed, None)
    Z = certified_right(cert, len(P0) - 1, q)
    verdict = Verdict.ASYMPTOTICALLY_STABLE if Z == 0 else Verdict.UNSTABLE
    sampler = partial(_loci, loop, K, x)
    return MimoNyquist(loop, K, ol_p, q, P, open_axis, P - Z, Z, (), verdict, cert, sampler,
                       *_hidden(loop))


def _hidden(loop) -> tuple[sp.Expr | None, object]:
    """(the loop's hidden factor, its inertia), or (None, None): the modes a transfer
    matrix's entries hide as typed (a state-space loop keeps every mode in φ_ol)."""
    H = getattr(loop, "hidden_factor", None)
    if H is None or H.degree() < 1:
        return None, None
    inertia, _ = inertia_of_coefficients(tuple(H.all_coeffs()))
    return H.as_expr(), inertia


def loop_at_a_time(L: object, channel: int, var: str | sp.Symbol | None = None
                   ) -> TransferFunction:
    """The loop seen at channel i with every other loop closed (unit negative
    feedback): l_i = L_ii − L_{i,r} (I + L_{r,r})^{−1} L_{r,i}, exactly, as a
    single-input single-output transfer function (for :func:`symstab.margins`).

    It is written over d_i = φ_ol·det(I + L_{r,r}) — the other loops closed — with the
    numerator n_i = φ_ol·det(I + L) − d_i (Schur's complement: 1 + l_i = det(I + L) /
    det(I + L_{r,r})), so that d_i + k·n_i is the whole closed loop with gain k at
    channel i: its hidden modes (those of the entries, the other loops' closed-loop
    poles) stay in it, and the margins' verdict is of internal stability."""
    x = sp.Symbol(str(var)) if var is not None else None
    loop = as_transfer_matrix(L, x)
    p, m = loop.shape[:2] if not isinstance(loop, StateSpace) else \
        (loop.shape[2], loop.shape[1])
    if p != m:
        raise InputError(f"loop-at-a-time margins need a square loop, got {p}×{m}", value=L)
    if not isinstance(channel, int) or isinstance(channel, bool) or not 0 <= channel < p:
        raise InputError(f"channel must be an integer 0 … {p - 1}, got {shown(channel)}",
                         value=channel)
    if getattr(loop, "delays", None) is not None:
        raise InputError("loop-at-a-time margins of a loop with channel delays are not "
                         "followed; nyquist(...) gives its certified verdict", value=L)
    rest = [k for k in range(p) if k != channel]
    full = sp.eye(p)
    others = sp.diag(*[0 if k == channel else 1 for k in range(p)])
    if isinstance(loop, StateSpace):
        x = x or sp.Symbol("s")
        if loop.params:
            raise InputError("the state-space loop has parameters; give values first",
                             value=loop)
        A, B, C, D = (sp.Matrix(M) for M in (loop.A, loop.B, loop.C, loop.D))

        def closed(K):  # det(λE − A_cl)·det(I + K D) = det(λE − A)·det(I + P K)
            Acl, detF = closed_loop_matrix(A, B, C, D, K)
            cl, _ = charpoly_coefficients(Acl)
            return sp.Poly([c * detF for c in cl], x, domain=sp.QQ)
        phi, d = closed(full), closed(others)
    else:
        x = loop.var
        M = sp.Matrix(loop.entries)
        poles = pole_polynomial(M, x)
        H = loop.hidden_factor
        phi = closed_loop_polynomial(M, full, x, poles) * H
        d = closed_loop_polynomial(M, others, x, poles) * H if rest else poles * H
    n = phi - d
    lead = d.LC()
    return TransferFunction(tuple(c / lead for c in n.all_coeffs()),
                            tuple(c / lead for c in d.all_coeffs()), x, dt=loop.dt)
