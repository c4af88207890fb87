"""The reproducers of issue 21 that no other test names: each one a regression test."""

import math

import numpy as np
import pytest
from test_fuzz import time_limit

import symstab
from symstab.errors import InputError, SymstabError


def test_a_large_diagonal_loop_needs_no_minor():
    text = "; ".join(", ".join(f"1/(s + {i + 1})" if i == j else "0" for j in range(20))
                     for i in range(20))
    with time_limit(120):
        r = symstab.nyquist(text)
    assert r.verdict.name == "ASYMPTOTICALLY_STABLE" and r.open_loop_poles.degree == 20


def test_a_large_full_loop_is_refused_before_any_work(no_engine):
    # the McMillan denominator no longer forms minors (a coprime factorization), so the
    # limit is MAX_MIMO_RATIONAL = 16 rows and columns; delayed channels keep 6×6
    text = "; ".join(", ".join(f"1/(s + {i + j + 1})" for j in range(17)) for i in range(17))
    with pytest.raises(InputError, match="at most 16 rows and columns"):
        symstab.nyquist(text)
    delayed = "; ".join(", ".join(f"exp(-s)/(s + {i + j + 1})" for j in range(7))
                        for i in range(7))
    with pytest.raises(InputError, match="at most 6"):
        symstab.nyquist(delayed)


def test_robust_limits():
    p = " + ".join(f"(1 + q{k}) s^{k}" for k in range(20))
    with pytest.raises(InputError, match="at most 6 parameters"):
        symstab.robust(p, {f"q{k}": (0, 1) for k in range(20)}, "s")
    with pytest.raises(InputError, match="degree 2001"):
        symstab.robust([(1, 2)] * 2002)


def test_pid_limits():
    with pytest.raises(InputError, match="slices"):
        symstab.pid_region("1/(s + 1)^2", slices=10**6)
    with pytest.raises(InputError, match="at most 200"):
        symstab.pid_region("1/(s + 1)^2", kp=list(range(10**4)))
    for kp in (10**400, 1e309, float("nan")):
        with pytest.raises(InputError):
            symstab.pid_region("1/(s + 1)^2", kp=kp)


@pytest.mark.parametrize("call", [
    lambda: symstab.mikhailov("s + exp(-s 10^300)"),
    lambda: symstab.floquet("s^2 + 1/4", "t", "2 pi"),
    lambda: symstab.floquet(lambda t: np.array([[np.nan, 0.0], [0.0, 1.0]]), T=1),
    lambda: symstab.routh("s^60 + s + 1"),
    lambda: symstab.stability("s^1958 + 1"),
])
def test_old_cliffs_end(call):
    with time_limit(120):  # ends, with an answer or a SymstabError (speed: benchmarks/)
        try:
            call()
        except SymstabError:
            pass


def test_sizes_are_checked_before_every_element_is_read(no_engine):
    with pytest.raises(InputError, match="degree"):
        symstab.stability([1] * 300_000)
    with pytest.raises(SymstabError, match="degree"):
        symstab.stability("s*" * 2000 + "s+1")


def test_sample_times_and_gains():
    with pytest.raises(InputError, match="sample time"):
        symstab.margins("1/(z - 0.5)", dt="1e309")
    with pytest.raises(InputError, match="sample time"):
        symstab.nyquist("1/(z - 0.5)", dt=1e309)
    with pytest.raises(InputError, match="a loop in s was given a sample time"):
        symstab.nyquist("1/(s + 1)", dt=0.1)
    for k in ("1", float("nan"), -1):
        with pytest.raises(InputError, match="k_max"):
            symstab.root_locus("1/(s (s + 1))", k_max=k)


def test_delay_region_latex_escapes_the_percent_sign():
    r = symstab.delay_region("s^2 + s + exp(-s tau1) + 0.5 exp(-s tau2)", ("tau1", "tau2"),
                             ((0, 3), (0, 3)), "s", resolution=60)
    tex = r._repr_latex_()
    assert r"\%" in tex and "{%}" not in tex
    assert all(not line.rstrip().endswith("%") for line in tex.splitlines())


def test_margins_without_a_crossing_are_infinite():
    m = symstab.margins("1/(s + 1)")
    assert m.gain_margin == math.inf and m.phase_margin == math.inf
    assert math.isnan(m.gain_margin_frequency) and math.isnan(m.phase_margin_frequency)
