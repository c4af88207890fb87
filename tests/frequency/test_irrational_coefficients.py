"""Irrational coefficients (√2, π, e, log 2, 2^(1/3)): through the certified count, the
constants enclosed in balls — verdicts against numpy's roots (well away from the axis),
a root on the axis reported; algebraic constants with parameters give exact conditions,
transcendental ones with parameters are refused with the way out."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab

CONSTANTS = {"sqrt(2)": math.sqrt(2), "pi": math.pi, "e": math.e, "log(2)": math.log(2),
             "2^(1/3)": 2 ** (1 / 3), "1/pi": 1 / math.pi, "sqrt(3)/7": math.sqrt(3) / 7}


@settings(max_examples=25, deadline=None)
@given(st.lists(st.sampled_from(sorted(CONSTANTS)), min_size=3, max_size=4),
       st.lists(st.sampled_from([-1, 1]), min_size=4, max_size=4))
def test_polynomials_with_constants_against_numpy(names, signs):
    coeffs = [1.0] + [s * CONSTANTS[k] for s, k in zip(signs, names, strict=False)]
    text = " + ".join(f"({'-' if s < 0 else ''}{k}) s^{len(names) - 1 - i}"
                      for i, (s, k) in enumerate(zip(signs, names, strict=False)))
    text = f"s^{len(names)} + " + text
    roots = np.roots(coeffs)
    if np.min(np.abs(roots.real)) < 1e-6:
        return  # too near the axis for the float oracle
    expected = int(np.sum(roots.real > 0))
    for use_flint in (None, False):
        m = symstab.mikhailov(text, use_flint=use_flint)
        assert m.right == expected, (text, roots)
    assert (symstab.stability(text) is symstab.Verdict.ASYMPTOTICALLY_STABLE) == \
        (expected == 0)


@pytest.mark.parametrize(("text", "stable"), [
    ("s + sqrt(2) exp(-s)", True),          # λ + b e^{−λ}: stable iff 0 < b < π/2
    ("s + 1.6 exp(-s)", False),
    ("s + (pi/2 - 1/100) exp(-s)", True),
    ("s + (pi/2 + 1/100) exp(-s)", False),
    ("s + log(2) + exp(-s)", True),         # Hayes: b = 1 < √(a² + ω²) ≈ 2.3
    ("s + log(2) + 3 exp(-s)", False),      # b = 3 beyond it
    ("s + 1 + log(2) exp(-pi s)", True),    # |b| < a: stable for every delay
])
def test_delay_equations_with_constants(text, stable):
    assert (symstab.stability(text) is symstab.Verdict.ASYMPTOTICALLY_STABLE) is stable


def test_a_root_on_the_axis_is_reported_not_guessed():
    with pytest.raises(symstab.PrecisionError, match="separate"):
        symstab.mikhailov("s^2 + sqrt(2)")


def test_constants_with_parameters_say_what_to_do():
    # real algebraic constants with parameters: exact conditions (issue 25, item 5)
    a = sp.Symbol("a")
    assert symstab.stability("s^2 + a s + sqrt(2)", "s").factors == (a,)
    assert symstab.conditions("s^2 + sqrt(2) s + a", "s").factors == (a,)
    # transcendental ones with parameters: the same conditions, π kept in them
    assert symstab.stability("s^2 + a s + pi", "s").factors == (a,)
    assert symstab.conditions("s^2 + pi s + a", "s").factors == (a,)
    # a delay equation with a constant and parameters: what answers it instead
    with pytest.raises(symstab.InputError, match="region"):
        symstab.stability("s + a + pi exp(-s)", "s")
    with pytest.raises(symstab.InputError, match="irrational constant"):
        symstab.routh("s^2 + pi s + 1")  # transcendental: no exact table
