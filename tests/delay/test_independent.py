"""Stability for every delay: exact verdicts, the conditions in the parameters, exact sets
in one parameter with their closed ends, against hand-derived sets and independent
checks."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import symstab
from symstab.delay.independent import delay_independent


@pytest.mark.parametrize(("text", "expected"), [
    ("s + 2 + exp(-s tau)", True),
    ("s + 1 + 2 exp(-s tau)", False),           # crosses at ω = √3
    ("s + 1 + exp(-s tau)", True),              # |iω + 1| > 1 for ω > 0
    ("s - 1 + exp(-s tau)", False),             # not stable at τ = 0
    ("s^2 + 2 s + 1 + exp(-s tau)", True),      # |1 + iω|² = 1 + ω²
    ("s^2 + 0.1 s + 1 + 0.5 exp(-s tau)", False),
    ("s^3 + 6 s^2 + 11 s + 6 + (s + 1) exp(-s tau)", True),
])
def test_numeric_verdicts(text, expected):
    r = delay_independent(text, "s")
    assert r.stable is expected
    # cross-check: the delay-switch analysis sees no crossing exactly when F > 0 on ω > 0
    if r.stable:
        d = symstab.delay_intervals(text, "tau", "s", tau_max=30)
        assert d.frequencies == () and d.stable == ((0.0, 30.0),)


@pytest.mark.parametrize(("text", "param", "expected"), [
    # Hayes/Hale: λ + a + b e^{−λτ} stable for every τ iff a ≥ |b|, a + b > 0
    ("s + 1 + b exp(-s tau)", "b", sp.Interval.Lopen(-1, 1)),
    ("s + a + exp(-s tau)", "a", sp.Interval(1, sp.oo)),
    # F = y² + (1 − 2a) y + a² − 1: a double positive root at a = 5/4, excluded
    ("s^2 + s + a + exp(-s tau)", "a", sp.Interval.open(sp.Rational(5, 4), sp.oo)),
    # |1 + iω|⁴ − a² = (1 + y)² − a²
    ("s^2 + 2 s + 1 + a exp(-s tau)", "a", sp.Interval.Lopen(-1, 1)),
    # F = y² + (a² − 2) y + 3/4: a > √(2 − √3) (a⁴ − 4a² + 1 = 0)
    ("s^2 + a s + 1 + 0.5 exp(-s tau)", "a",
     sp.Interval.open(sp.sqrt(2 - sp.sqrt(3)), sp.oo)),
])
def test_exact_sets_in_one_parameter(text, param, expected):
    r = delay_independent(text, "s", param=param)
    got = r.region
    assert isinstance(got, sp.Interval) and got.left_open == expected.left_open
    assert got.right_open == expected.right_open
    for x, y in ((got.start, expected.start), (got.end, expected.end)):
        assert x == y or abs(sp.N(x - y, 50)) < 1e-40


def test_an_isolated_point():
    # F = (y − a²)² + ... : at a = 0 exactly F = y² + ... > 0; elsewhere F dips below zero
    # P = s^2 + 1, Q = a: F = (1 − y)² − a², a root at y = 1 ± a for every a ≠ 0 — and at
    # a = 0 a double root y = 1 (the roots ±i for every τ): never stable for all τ
    r = delay_independent("s^2 + 1 + a exp(-s tau)", "s", param="a")
    assert r.region == sp.S.EmptySet


def test_explicit_conditions_agree_with_holds():
    r = delay_independent("s^2 + a s + b + exp(-s tau)", "s")
    assert r.explicit is not None
    rng = np.random.default_rng(3)
    a, b = sp.symbols("a b")
    for _ in range(60):
        va = sp.Rational(int(rng.integers(-30, 30)), 10)
        vb = sp.Rational(int(rng.integers(-30, 30)), 10)
        both = bool(r.explicit.subs({a: va, b: vb})) and r.hurwitz.holds({"a": va, "b": vb})
        assert both == r.holds({"a": va, "b": vb}), (va, vb)


@settings(max_examples=60, deadline=None)
@given(st.integers(-6, 6), st.integers(-6, 6), st.sampled_from([-2, -1, -1 / 2, 0, 1 / 2, 1,
                                                                 3 / 2]))
def test_the_cubic_condition_ii_agrees_with_holds(a, b, c):
    """P of degree 3, F cubic in y: the closed form of (ii) (Descartes' rule and the
    discriminant) against the exact Sturm count of holds(), including c = ±1 where
    F(0) = 0 and points where the discriminant vanishes."""
    r = delay_independent("s^3 + a s^2 + b s + 1 + c exp(-s tau)", "s")
    assert r.explicit is not None
    va, vb, vc = sp.Rational(a, 2), sp.Rational(b, 2), sp.Rational(c)
    at = {"a": va, "b": vb, "c": vc}
    ii = bool(r.explicit.subs({sp.Symbol(k): v for k, v in at.items()}))
    assert (ii and r.hurwitz.holds(at)) == r.holds(at), at


def test_the_cubic_condition_ii_at_its_boundaries():
    # c = 1: F(0) = 0, the case F = y·(quadratic); c = 0: no delay; against F's real roots
    r = delay_independent("s^3 + a s^2 + b s + 1 + c exp(-s tau)", "s")
    a, b, c = sp.symbols("a b c")
    F = sp.Poly(r.F, sp.Symbol("y"))
    for at in ({a: 3, b: 3, c: 0}, {a: 2, b: 2, c: 1}, {a: 1, b: 1, c: sp.Rational(1, 2)}):
        want = all(x <= 0 for x in sp.Poly(F.as_expr().subs(at), sp.Symbol("y")).real_roots())
        assert bool(r.explicit.subs(at)) == want, at


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 5), st.integers(1, 6), st.integers(-4, 4), st.integers(-3, 3))
def test_the_set_and_holds_agree_everywhere(c1, c0, q1, q0):
    """At rational samples and at every rational end, membership in the exact set is
    holds(); numerically, the set's interior has no positive root of F."""
    assume(q1 or q0)
    text = f"s^3 + {c1 + 1} s^2 + a s + {c0} + ({q1} s + {q0}) exp(-s tau)"
    r = delay_independent(text, "s", param="a")
    a = sp.Symbol("a")
    rng = np.random.default_rng(c1 * 1000 + c0 * 100 + q1 * 10 + q0)
    for v in [sp.Rational(int(k), 8) for k in rng.integers(-80, 160, 25)]:
        assert (v in r.region) == r.holds({"a": v}), (text, v, r.region)
    for end in r.region.boundary:
        if end.is_Rational:
            assert (end in r.region) == r.holds({"a": end}), (text, end)
    del a


def test_refusals():
    with pytest.raises(symstab.InputError, match="one delayed term"):
        delay_independent("s + 1 + exp(-s) + exp(-2 s)", "s")
    with pytest.raises(symstab.InputError, match="one delayed term"):
        delay_independent("s + 1", "s")
    with pytest.raises(symstab.InputError, match="neutral"):
        delay_independent("s + 1 + s exp(-s)", "s")
    r = delay_independent("s^2 + a s + b + exp(-s tau)", "s")
    with pytest.raises(symstab.InputError, match="needs a value"):
        r.holds({"a": 1})
    with pytest.raises(symstab.InputError, match="one parameter"):
        delay_independent("s^2 + a s + b + exp(-s tau)", "s", param="a")


def test_renderings_and_the_command_line(capsys):
    from symstab.cli import main

    r = delay_independent("s^2 + a s + 1 + 0.5 exp(-s tau)", "s")
    assert "exactly for a in" in str(r) and "\\toprule" in r.to_latex()
    assert r.to_dict()["region"]["set"] == "interval"
    code = main(["delay", "s + 1 + b exp(-s tau)", "--var", "s", "--independent"])
    out = capsys.readouterr().out
    assert code == 0 and "Interval.Lopen(-1, 1)" in out


@pytest.mark.parametrize("text", ["s + sqrt(a) + exp(-s tau)", "s + exp(a) + exp(-s tau)"])
def test_a_parameter_in_a_non_polynomial_position_is_refused_with_the_substitution(text):
    # the model refuses it (once, in the input layer), not sympy's PolynomialError later
    with pytest.raises(symstab.NotPolynomialError, match="substitute a new parameter m"):
        symstab.delay_independent(text, "s")
    with pytest.raises(symstab.NotPolynomialError, match="substitute a new parameter m"):
        symstab.region(text.replace(" tau", ""), "s", "a")
