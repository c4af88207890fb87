"""The root locus of D(s) + K·N(s) with its events exact.

* Axis crossings: D(iω) + K N(iω) = 0 with K and ω real splits into
  D_u + K N_u = 0 and D_v + K N_v = 0 (p(iω) = p_u + i p_v); eliminating K leaves
  D_u N_v − D_v N_u = 0, a real polynomial in ω whose exact roots ω ≥ 0 give the crossing
  gains K = −D(iω)/N(iω) (real there).
* Breakaway and break-in points: the real roots of N'D − N D' (where dK/ds = 0 on the
  real axis), each with its gain K = −D/N.
* Asymptotes: n − m branches leave for infinity along angles (2k + 1)π/(n − m) (K > 0)
  from the centroid (Σ poles − Σ zeros)/(n − m).
* The stable gain set is :func:`symstab.region` of D + K N in K; the crossing gains are
  its end points (tested).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ..algebraic.criteria import region
from ..errors import InputError
from ..exact.algebraic import ratio_at_root
from ..exact.realroots import real_roots
from ..input.limits import check_positive_real
from ..input.parse import as_symbol, as_transfer_function
from ..numeric.matching import match_roots
from ..options import checked
from ..results import Rendered, records

__all__ = ["root_locus", "RootLocus"]


@dataclass(frozen=True, repr=False)
class RootLocus(Rendered):
    """The root locus of the loop K·N/D in unit negative feedback.

    Attributes
    ----------
    loop : TransferFunction
    gain : sympy.Symbol
    crossings : tuple of (K, ω)
        Exact gains where closed-loop roots are on the imaginary axis, with ω ≥ 0.
    breakaways : tuple of (s, K)
        Exact real points where branches meet or leave the real axis, with their gains.
    centroid : sympy.Expr
    angles : tuple of sympy.Expr
        Asymptote angles for K > 0.
    stable : sympy.Set
        The exact set of gains for which the closed loop is asymptotically stable.
    """

    loop: Any
    gain: sp.Symbol
    crossings: tuple[tuple[sp.Expr, sp.Expr], ...]
    breakaways: tuple[tuple[sp.Expr, sp.Expr], ...]
    centroid: sp.Expr | None
    angles: tuple[sp.Expr, ...]
    stable: Any
    samples: dict = field(default_factory=dict, compare=False, metadata={"json": False})

    def to_numpy(self):
        """The exact events as a numpy structured array (floats): ``kind``
        (``"crossing"``: roots ±iω on the axis; ``"breakaway"``: branches meet or leave the
        real axis), ``gain`` K and ``point`` (iω, or the real point s).

        >>> r = root_locus("1/(s (s + 1) (s + 2))")
        >>> [(str(k), round(g, 6), round(p.real, 6), round(p.imag, 6))
        ...  for k, g, p in r.to_numpy().tolist()]        # doctest: +NORMALIZE_WHITESPACE
        [('crossing', 6.0, 0.0, 1.414214), ('crossing', 0.0, 0.0, 0.0),
         ('breakaway', -0.3849, -1.57735, 0.0), ('breakaway', 0.3849, -0.42265, 0.0)]
        """
        rows = [("crossing", float(k), complex(0, float(w))) for k, w in self.crossings]
        rows += [("breakaway", float(k), complex(float(s), 0)) for s, k in self.breakaways]
        return records([("kind", "U9"), ("gain", "f8"), ("point", "c16")], rows)

    def plot(self, ax=None, **kwargs):
        """The branches (numerically, by continuation in K) with poles, zeros and the
        exact events marked."""
        from ..render import plots_design

        return plots_design.root_locus(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return f"RootLocus({self.loop}, stable for {self.gain} in {self.stable})"


def _ratio_float(pairs, root) -> float:
    """num(r)/den(r) for the first pair (of QQ Polys) whose den does not vanish at r, as a
    float at the exact root r: evaluated at 60 digits at a rational within 2^−100 of it
    (its isolating interval bisected) — for ordering and the drawing range
    only (sympy's evalf of the exact expression in CRootOf took most of the time)."""
    tight = root.refined(100)
    mid = (tight.lo + tight.hi) / 2
    with mpmath.workdps(60):
        t = mpmath.mpf(mid.numerator) / mid.denominator
        for num, den in pairs:
            q = mpmath.polyval([mpmath.mpf(c.p) / c.q for c in den.all_coeffs()], t)
            if abs(q) > mpmath.mpf(10) ** -40:
                p = mpmath.polyval([mpmath.mpf(c.p) / c.q for c in num.all_coeffs()], t)
                return float(p / q)
    num, den = pairs[0]
    return float(sp.N(num.as_expr().subs(num.gen, root.value)
                      / den.as_expr().subs(den.gen, root.value), 30))


def _branches(num, den, k_max: float, count: int = 400) -> dict:
    """The closed-loop roots of D + K·N on a gain grid, each branch continued from its
    last points: every grid point's roots at once, as the eigenvalues of a stack of
    companion matrices (what ``numpy.roots`` does one polynomial at a time)."""
    N = np.array([float(c) for c in num])
    D = np.array([float(c) for c in den])
    ks = np.concatenate([[0.0], np.logspace(-3, np.log10(max(k_max, 1e-2)), count)])
    n = len(D) - 1
    out = np.full((len(ks), n), np.nan, dtype=complex)
    polys = np.tile(D, (len(ks), 1))
    polys[:, n - len(N) + 1:] += ks[:, None] * N
    lead = polys[:, 0]
    ok = lead != 0  # a degree drop loses a root: no point there, as before
    if n >= 1 and ok.any():
        comp = np.zeros((int(ok.sum()), n, n))
        comp[:, 0, :] = -polys[ok, 1:] / lead[ok, None]
        if n > 1:
            comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
        out[ok] = np.linalg.eigvals(comp)
    prev = before = None
    for j in range(len(ks)):
        if not ok[j]:
            continue
        r = out[j]
        if prev is not None:  # continue each branch from its last points
            r = match_roots(prev, r, before)
        before = prev
        out[j] = r
        prev = r
    return {"K": ks, "roots": out}


@checked
def root_locus(W: object, var: str | sp.Symbol | None = None, *, gain: str = "K",
               k_max: float | None = None) -> RootLocus:
    """The root locus of K·W(s) in unit negative feedback, its events exact.

    Parameters
    ----------
    W : str, (num, den) pair or a transfer-function model
        The open loop N/D (rational, no delay).
    var : str or Symbol, optional
    gain : str
        The name of the gain in the results.
    k_max : float, optional
        The largest gain drawn (default: beyond every event).

    Returns
    -------
    RootLocus
        Exact crossing gains and frequencies, breakaway points, asymptotes and the exact
        stable gain set.

    Examples
    --------
    >>> r = root_locus("1/(s (s + 1) (s + 2))")
    >>> r.crossings, r.stable
    (((6, sqrt(2)), (0, 0)), Interval.open(0, 6))
    >>> [(s, k) for s, k in r.breakaways if k > 0]  # the breakaway of the K > 0 locus
    [(-1 + sqrt(3)/3, 2*sqrt(3)/9)]
    """
    if k_max is not None:
        k_max = check_positive_real(k_max, "k_max", 1e300)
    tf = as_transfer_function(W, var)
    if tf.delay:
        raise InputError("root_locus takes rational loops (no delay)", value=W)
    if tf.dt is not None:
        raise InputError("root_locus draws continuous loops; for a discrete loop the same "
                         "locus is read against the unit circle (not yet here)", value=W)
    x = tf.var
    K = as_symbol(gain)
    N = sp.Poly(list(tf.num), x, domain=sp.QQ)
    D = sp.Poly(list(tf.den), x, domain=sp.QQ)
    if N.is_zero:
        raise InputError("the loop is zero", value=W)
    w = sp.Symbol("omega", real=True)

    def parts(p: sp.Poly) -> tuple[sp.Expr, sp.Expr]:
        e = sp.expand(p.as_expr().subs(x, sp.I * w))
        return sp.re(e), sp.im(e)
    Du, Dv = parts(D)
    Nu, Nv = parts(N)
    crossing = sp.Poly(sp.expand(Du * Nv - Dv * Nu), w, domain=sp.QQ)
    events = []
    if crossing.is_zero:  # pragma: no cover - N and D share the axis structure
        raise InputError("every frequency is a crossing: N/D is real on the whole axis",
                         value=W)
    if crossing.degree() > 0:
        c = crossing.clear_denoms()[1].set_domain(sp.ZZ)
        pairs = [(sp.Poly(-a, w, domain=sp.QQ), sp.Poly(b, w, domain=sp.QQ))
                 for a, b in ((Du, Nu), (Dv, Nv))]
        for r in real_roots(c):
            if r.hi < 0:
                continue
            om = r.value
            k = ratio_at_root(*pairs[0], om, w)
            if k is None:
                k = ratio_at_root(*pairs[1], om, w)
                if k is None:
                    continue
            events.append((k, om, _ratio_float(pairs, r)))
    elif N.eval(0) != 0:  # constant crossing polynomial: only ω = 0 can cross
        k0 = -D.eval(0) / N.eval(0)
        events.append((k0, sp.Integer(0), float(k0)))
    events.sort(key=lambda e: -e[2])
    dK = sp.Poly(N.diff(x) * D - N * D.diff(x), x)
    breaks = []
    if dK.degree() > 0:
        pair = (-D, N)
        for r in real_roots(dK.clear_denoms()[1].set_domain(sp.ZZ)):
            s0 = r.value
            k = ratio_at_root(*pair, s0, x)
            if k is not None:
                breaks.append((s0, k, _ratio_float([pair], r)))
    n, m = D.degree(), N.degree()
    if n > m:
        dn, nm = D.all_coeffs(), N.all_coeffs()
        poles_sum = -dn[1] / dn[0] if n >= 1 else 0
        zeros_sum = -nm[1] / nm[0] if m >= 1 else 0
        centroid = sp.nsimplify((poles_sum - zeros_sum) / (n - m))
        angles = tuple((2 * k + 1) * sp.pi / (n - m) for k in range(n - m))
    else:
        centroid, angles = None, ()
    stable = region((D + sp.Poly(K, x) * N).as_expr(), x, K)
    finite = [abs(f) for _, _, f in events] + [abs(f) for _, _, f in breaks]
    events = [(k, om) for k, om, _ in events]
    breaks = [(s0, k) for s0, k, _ in breaks]
    top = k_max if k_max is not None else 3 * max(finite + [1.0])
    # drawn well past the last event, so that the branches that end at zeros reach them
    # (the view is fitted to the poles, zeros and events, not to the far branches)
    samples = _branches(tf.num, tf.den, top if k_max is not None else top * 1e4, 700)
    return RootLocus(tf, K, tuple(events), tuple(breaks), centroid, angles, stable, samples)
