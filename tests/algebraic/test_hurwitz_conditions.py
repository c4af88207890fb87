"""Hurwitz minors, Liénard–Chipart conditions and parameter regions."""

import functools

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.cauchy import inertia_of_coefficients

s, K = sp.Symbol("s"), sp.Symbol("K")
a0, a1, a2, a3 = sp.symbols("a0 a1 a2 a3")
V = symstab.Verdict


def test_hurwitz_matrix_and_minors():
    h = symstab.hurwitz("s^3 + 3s^2 + 3s + 1")
    assert h.matrix == sp.Matrix([[3, 1, 0], [1, 3, 0], [0, 3, 1]])
    assert h.minors == (3, 8, 8)
    assert h.verdict is V.ASYMPTOTICALLY_STABLE


def test_hurwitz_minors_equal_determinants():
    a = sp.symbols("a0:6")
    p = sum(a[k] * s**k for k in range(6))
    h = symstab.hurwitz(p, var="s")
    for k, minor in enumerate(h.minors, start=1):
        assert sp.expand(minor - h.matrix[:k, :k].det()) == 0


def test_hurwitz_with_a_zero_minor():
    h = symstab.hurwitz("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10")
    assert h.minors == (2, 0, -24, -144, -1440)
    assert h.verdict is V.UNSTABLE
    assert symstab.hurwitz("s^2 + 1").verdict is V.MARGINALLY_STABLE


def test_generic_cubic_conditions():
    pos = sp.Symbol("a3", positive=True)
    conds = symstab.conditions(pos * s**3 + a2 * s**2 + a1 * s + a0, var="s")
    expected = {a0, a2, a1 * a2 - a0 * pos}
    assert {sp.expand(f) for f in conds.factors} == {sp.expand(e) for e in expected}
    general = symstab.conditions("a3 s^3 + a2 s^2 + a1 s + a0", var="s")
    assert len(general) == 3 and a3 * a0 in general.factors


@functools.lru_cache
def generic_conditions(n):
    syms = sp.symbols(f"c0:{n + 1}")
    p = sum(syms[k] * s ** (n - k) for k in range(n + 1))
    return syms, symstab.conditions(p, var="s")


@settings(max_examples=300)
@given(st.lists(st.integers(-6, 6), min_size=3, max_size=8).filter(lambda c: c[0] != 0))
def test_conditions_decide_like_inertia(coeffs):
    """The symbolic conditions, evaluated at numbers, agree with exact inertia."""
    n = len(coeffs) - 1
    syms, conds = generic_conditions(n)
    at = dict(zip(syms, coeffs, strict=True))
    holds = all(f.subs(at) > 0 for f in conds.factors)
    inertia, _ = inertia_of_coefficients(coeffs)
    assert holds == (inertia.left == n)


def test_negative_leading_coefficient_handled():
    conds = symstab.conditions("-s^2 + a s - 1", var="s")
    assert conds.factors == (-sp.Symbol("a"),)


def test_conditions_false_and_true():
    assert symstab.conditions("s^3 + s + K", var="s").factors == (0,)
    assert symstab.conditions("s^2 + 2 s + K^2 + 1", var="s").factors == (K**2 + 1,)


def test_conditions_params_check():
    with pytest.raises(symstab.VariableError):
        symstab.conditions("s^2 + a s + b", var="s", params=["a"])


@pytest.mark.parametrize("text, expected", [
    ("s^3 + 3s^2 + 3s + 1 + K", sp.Interval.open(-1, 8)),
    ("s^2 + K s + K - 2", sp.Interval.open(2, sp.oo)),
    ("s^2 + s + K^2", sp.Union(sp.Interval.open(-sp.oo, 0), sp.Interval.open(0, sp.oo))),
    ("s^2 + 2s + 1 + K^2", sp.S.Reals),
    ("s^2 - s + K", sp.S.EmptySet),
])
def test_region_known_answers(text, expected):
    assert symstab.region(text, "s", "K") == expected


def test_region_irrational_endpoint():
    # s^2 + (2 - K^2) s + K: stable iff 0 < K < sqrt(2)
    got = symstab.region("s^2 + (2 - K^2) s + K", "s", "K")
    assert got == sp.Interval.open(0, sp.sqrt(2))


def test_region_disconnected():
    # (s + 1)(s^2 + (K^2 - 1)(K^2 - 4) s + 1)-like: the s-coefficient must be > 0
    got = symstab.region("s^2 + (K^2 - 1)(K^2 - 4) s + 1", "s", "K")
    expected = sp.Union(sp.Interval.open(-sp.oo, -2), sp.Interval.open(-1, 1),
                        sp.Interval.open(2, sp.oo))
    assert got == expected


def test_region_leading_coefficient_changes_sign():
    # K s^2 + s + 1: stable for K > 0 (K = 0 drops the degree and is excluded)
    assert symstab.region("K s^2 + s + 1", "s", "K") == sp.Interval.open(0, sp.oo)
    # K s^2 - s - 1 : stable iff K < 0 (then -p has positive coefficients)
    assert symstab.region("K s^2 - s - 1", "s", "K") == sp.Interval.open(-sp.oo, 0)


def test_region_endpoints_algebraic_and_checked():
    lam = sp.Symbol("lambda")
    p = sp.expand(sp.prod([lam + i for i in range(1, 11)]) + K)
    reg = symstab.region(p, "lambda", "K")
    assert isinstance(reg, sp.Interval)
    lo, hi = reg.start, reg.end
    assert lo == -sp.factorial(10)
    for value, stable in [(hi - sp.Rational(1, 10**6), True), (hi + sp.Rational(1, 10**6), False)]:
        q = sp.Poly(p.subs(K, sp.nsimplify(sp.N(value, 60), rational=True)), lam)
        inertia, _ = inertia_of_coefficients(q.all_coeffs())
        assert (inertia.left == 10) is stable


@settings(max_examples=60)
@given(st.lists(st.integers(-4, 4), min_size=3, max_size=5).filter(lambda c: c[0] > 0),
       st.integers(0, 3))
def test_region_against_sampling(coeffs, where):
    """Points just inside and outside every interval agree with exact inertia."""
    n = len(coeffs) - 1
    where = min(where, n)
    terms = [c * s ** (n - k) for k, c in enumerate(coeffs)]
    terms[n - where] += K * s**where if where < n else 0
    p = sum(terms) + (K if where == 0 else 0)
    reg = symstab.region(p, "s", "K")
    for x in [sp.Rational(k, 3) for k in range(-15, 16)]:
        q = sp.Poly(p.subs(K, x), s)
        if q.degree() < n:
            continue
        inertia, _ = inertia_of_coefficients(q.all_coeffs())
        assert reg.contains(x) == (inertia.left == n), (p, x)


def test_region_needs_other_parameters_fixed():
    with pytest.raises(symstab.InputError):
        symstab.region("s^2 + a s + K", "s", "K")
    assert symstab.region("s^2 + a s + K", "s", "K", at={"a": 1}) == sp.Interval.open(0, sp.oo)


def test_region_two_parameters():
    r = symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"), bounds=((-5, 5), (-5, 5)))
    a, b = r.params
    assert [name for name, _ in r.boundaries] == ["delta"]
    assert sp.expand(r.boundaries[0][1] - (a * b - 1)) == 0
    stable = [c for c in r.cells if c.stable]
    assert len(stable) == 1 and stable[0].right == 0
    for c in r.cells:  # every cell's sample agrees with the closed form a > 0, ab > 1
        x, y = c.sample
        assert c.stable == (x > 0 and x * y > 1)
    k1, k2, mask = r.grid(50)
    assert mask.shape == (50, 50)
    assert mask[k1.shape[0] - 1, k1.shape[1] - 1] and not mask[0, 0]
    assert "stable" in str(r) and "\\toprule" in r.to_latex()


def test_region_two_parameters_with_leading_coefficient():
    r = symstab.region("a s^2 + s + b", "s", ("a", "b"), bounds=((-2, 2), (-2, 2)))
    names = {name for name, _ in r.boundaries}
    assert names == {"a0", "an"}
    for c in r.cells:
        x, y = c.sample
        assert c.stable == (x > 0 and y > 0)


def test_region2d_plot(tmp_path):
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    r = symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"), bounds=((-1, 4), (-1, 4)))
    ax = r.plot()
    assert ax.get_xlabel() == "$a$"
    ax.figure.savefig(tmp_path / "r.png")
    assert (tmp_path / "r.png").stat().st_size > 1000


def test_same_answers_without_flint(monkeypatch):
    """The pure-sympy paths (root isolation, rings) give the same regions and tables."""
    import symstab.exact.balls as balls
    import symstab.exact.realroots as realroots

    with_flint = (symstab.region("s^2 + (2 - K^2) s + K", "s", "K"),
                  symstab.conditions("a3 s^3 + a2 s^2 + a1 s + a0", var="s").factors)
    monkeypatch.setattr(realroots, "HAVE_FLINT", False)
    monkeypatch.setattr(balls, "HAVE_FLINT", False)
    without = (symstab.region("s^2 + (2 - K^2) s + K", "s", "K"),
               symstab.conditions("a3 s^3 + a2 s^2 + a1 s + a0", var="s").factors)
    assert with_flint == without
    assert symstab.inertia("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10") == symstab.Inertia(3, 0, 2)
