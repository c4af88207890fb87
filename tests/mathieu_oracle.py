"""Mathieu characteristic values from the tridiagonal Hill matrices (the oracle).

y'' + (a − 2q cos 2t)y = 0 has a solution of period π or 2π exactly at a = a_r(q)
(even, ce_r) and a = b_r(q) (odd, se_r).  Fourier recurrences (DLMF 28.4):
ce_2n: diag (2k)², off-diagonal q, the first one √2·q (symmetrised); ce_2n+1: diag
(2k+1)² with q added to the first; se_2n+1: the same with q subtracted; se_2n+2: diag
(2k+2)².  scipy.special.mathieu_a is not used: mathieu_a(5, 21.0) returns a_3(21).
"""

import numpy as np


def hill(kind: str, r: int, q: float, size: int = 60) -> float:
    """The Mathieu characteristic value a_r(q) (kind "a") or b_r(q) (kind "b")."""
    k = np.arange(size)
    off = np.full(size - 1, q, float)
    if kind == "a" and r % 2 == 0:
        d = (2.0 * k) ** 2
        off[0] = np.sqrt(2) * q
    elif kind == "a":
        d = (2.0 * k + 1) ** 2
        d[0] += q
    elif r % 2 == 1:
        d = (2.0 * k + 1) ** 2
        d[0] -= q
    else:
        d = (2.0 * k + 2) ** 2
    idx = r // 2 - 1 if kind == "b" and r % 2 == 0 else r // 2
    M = np.diag(d) + np.diag(off, 1) + np.diag(off, -1)
    return float(np.sort(np.linalg.eigvalsh(M))[idx])


def stable(a: float, q: float, rmax: int = 30) -> tuple[bool, float]:
    """Whether a_r(q) < a < b_{r+1}(q) for some r (bounded solutions; q > 0), and the
    distance from a to the nearest characteristic value."""
    edges = []
    for r in range(rmax):
        edges.append((hill("a", r, q), hill("b", r + 1, q)))
    inside = any(lo < a < hi for lo, hi in edges)
    dist = min(min(abs(a - lo), abs(a - hi)) for lo, hi in edges)
    return inside, dist
