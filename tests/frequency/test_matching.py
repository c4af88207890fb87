"""One branch-continuation helper for the root locus and the MIMO characteristic loci:
the optimal assignment, checked on branches that cross and pass close to each other."""

import builtins
from itertools import permutations

import numpy as np
import pytest

import symstab
from symstab.numeric.matching import match_roots


def _cost(prev, new):
    return float(np.sum(np.abs(prev - new) ** 2))


def test_the_optimal_match_where_greedy_swaps_branches():
    prev, new = np.array([0, 0.5]), np.array([0.4, -1.0])
    assert list(match_roots(prev, new)) == [-1.0, 0.4]


def test_two_crossing_branches_stay_continuous():
    t = np.linspace(-1, 1, 201)
    a = t + 0.05j * t**2  # two branches crossing at 0
    b = -t - 0.05j * t**2
    prev, before = np.array([a[0], b[0]]), None
    for k in range(1, len(t)):
        step = match_roots(prev, np.array([b[k], a[k]]), before)  # given swapped
        assert step[0] == pytest.approx(a[k]) and step[1] == pytest.approx(b[k])
        prev, before = step, prev


@pytest.mark.parametrize("n", [3, 7, 9])
def test_the_match_is_the_optimal_assignment(n):
    rng = np.random.default_rng(n)
    for _ in range(20):
        prev = rng.normal(size=n) + 1j * rng.normal(size=n)
        new = prev + 0.3 * (rng.normal(size=n) + 1j * rng.normal(size=n))
        got = match_roots(prev, rng.permutation(new))
        if n <= 7:
            best = min(_cost(prev, new[list(p)]) for p in permutations(range(n)))
            assert _cost(prev, got) == pytest.approx(best)
        assert sorted(got, key=complex.__repr__) == sorted(new, key=complex.__repr__)


def test_without_scipy_the_match_is_still_a_permutation(monkeypatch):
    real = builtins.__import__

    def no_scipy(name, *args, **kwargs):
        if name.startswith("scipy"):
            raise ImportError(name)
        return real(name, *args, **kwargs)
    monkeypatch.setattr(builtins, "__import__", no_scipy)
    prev = np.arange(10) + 0j
    new = prev[::-1] + 0.01
    assert np.allclose(match_roots(prev, new), prev + 0.01)


def test_locus_and_loci_use_it():
    r = symstab.root_locus("1/(s (s + 1) (s + 2))")
    roots = r.samples["roots"] if hasattr(r, "samples") else None
    if roots is not None:
        steps = np.abs(np.diff(roots, axis=0))
        assert np.nanmax(steps) < 1.0  # no branch jumps to another
    m = symstab.nyquist("1/(s+1), 0.5/(s+2); 0.2/(s+1), 2/(s+3)")
    loci = m.samples["loci"]
    jumps = np.nanmax(np.abs(np.diff(loci, axis=0)))
    assert jumps < 0.5
