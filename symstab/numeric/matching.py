"""Branch continuation: match the roots (or eigenvalues) found at one frequency or gain
to those of the step before, so that each drawn branch is one continuous curve.

The match is the optimal assignment — the permutation that minimises the sum of squared
distances — exactly by enumeration for up to 7 branches, by scipy's
``linear_sum_assignment`` (the Hungarian method) beyond when scipy is installed, else by
a greedy assignment over the globally sorted distances.  Greedy matching branch by branch
(the first previous point takes its nearest root) swaps branches where they pass close
to each other.
"""

from __future__ import annotations

from itertools import permutations

import numpy as np

__all__ = ["match_roots"]


def match_roots(prev: np.ndarray, new: np.ndarray,
                before: np.ndarray | None = None) -> np.ndarray:
    """``new`` reordered so that ``new[i]`` continues ``prev[i]``: the optimal assignment
    of the squared distances to the predicted points — ``prev`` itself, or the linear
    prediction 2·prev − before when the step before is given (so that two branches that
    cross keep their directions).

    Examples
    --------
    >>> match_roots(np.array([0, 0.5]), np.array([0.4, -1.0]))  # greedy would swap them
    array([-1. ,  0.4])
    """
    prev = np.asarray(prev)
    new = np.asarray(new)
    n = len(new)
    if n <= 1 or len(prev) != n:
        return new
    target = prev
    if before is not None and len(before) == n and np.isfinite(before).all():
        target = 2 * prev - np.asarray(before)
    cost = np.abs(target[:, None] - new[None, :]) ** 2
    if not np.isfinite(cost).all():
        cost = np.where(np.isfinite(cost), cost, 1e300)
    if n <= 7:
        best = min(permutations(range(n)), key=lambda p: sum(cost[i, p[i]] for i in range(n)))
        return new[list(best)]
    try:
        from scipy.optimize import linear_sum_assignment  # optional: scipy extra
    except ImportError:
        order = [-1] * n
        taken = set()
        for flat in np.argsort(cost, axis=None):
            i, j = divmod(int(flat), n)
            if order[i] < 0 and j not in taken:
                order[i] = j
                taken.add(j)
        return new[order]
    rows, cols = linear_sum_assignment(cost)
    out = np.empty_like(new)
    out[rows] = new[cols]
    return out
