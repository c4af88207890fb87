"""One-parameter regions of a gain, P + K·Q, from the crossings (the values −P/Q at the
negative roots of w, defined by a modular resultant) against the route through the real
zeros of a_0, a_n and Δ_{n−1}; the modular resultant against the Sylvester determinant."""

import flint
import mpmath
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.regions import region_1d
from symstab.exact.subresultants import linear_resultant, psc
from symstab.input.parse import as_polynomial

s, K, y, k = sp.symbols("s K y k")

small = st.integers(-6, 9)


@st.composite
def gains(draw):
    n = draw(st.integers(1, 6))
    P = [draw(st.integers(1, 3))] + [draw(small) for _ in range(n)]
    m = draw(st.integers(0, n))
    Q = [0] * (n - m) + [draw(st.integers(-4, 4)) for _ in range(m + 1)]
    den = draw(st.sampled_from([1, 1, 2, 3]))
    return sum((sp.Rational(a, den) + K * b) * s ** (n - i)
               for i, (a, b) in enumerate(zip(P, Q, strict=True)))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(gains())
def test_crossings_and_minor_give_the_same_exact_set(expr):
    if K not in sp.expand(expr).free_symbols:
        return
    p = as_polynomial(expr, s)
    assert region_1d(p, K) == region_1d(p, K, method="minor")


@pytest.mark.parametrize("expr", [
    (1 + K) * s**3 + (1 - 2 * K) * s**2 + (4 + 2 * K) * s + 3 + K,  # a_n vanishes at −1
    s**4 + 3 * s**3 + (8 + 2 * K) * s**2 + (K - 3) * s + 1,
    s**3 + s**2 + s + K * (s**2 - s + 1),
    sp.Rational(1, 2) * s**2 + K * s + sp.Rational(1, 3),
])
def test_textbook_gains_use_the_crossings(expr):
    p = as_polynomial(expr, s)
    got = region_1d(p, K, method="crossings")
    assert got == region_1d(p, K, method="minor")


def test_a_root_common_to_every_gain_is_left_to_the_minor():
    p = as_polynomial(sp.expand((s + 1) * (s**2 + s + K)), s)  # gcd(P, Q) = s + 1
    with pytest.raises(ValueError, match="crossings route"):
        region_1d(p, K, method="crossings")
    assert region_1d(p, K) == sp.Interval.open(0, sp.oo)


@pytest.mark.parametrize("n", [30, 60])
def test_the_product_family_matches_the_minor_and_reads_fast(n):
    p = as_polynomial(sp.expand(sp.prod([s + i for i in range(1, n + 1)]) + K), s)
    fast = region_1d(p, K)
    assert fast == region_1d(p, K, method="minor")
    # sympy evaluates the ends from the intervals handed to it (one of them built)
    assert float(fast.sup) == pytest.approx(float(symstab.evalf(fast.sup, 30)), rel=1e-15)
    with mpmath.workdps(40):
        assert abs(mpmath.mpf(str(sp.N(fast.inf, 25))) - mpmath.mpf(str(
            symstab.evalf(fast.inf, 25)))) <= abs(mpmath.mpf(str(sp.N(fast.inf, 25)))) * 1e-23


@pytest.mark.slow
def test_degree_120_region_is_a_certified_interval():
    r = symstab.region(sp.prod([s + i for i in range(1, 121)]) + K, s, K)
    assert isinstance(r, sp.Interval) and r.inf == -sp.factorial(120)
    sup = symstab.evalf(r.sup, 40)
    # stable just below the end, unstable just above (exact inertia at rationals)
    eps = abs(sup) * sp.Rational(1, 10**30)
    poly = sp.Poly(sp.prod([s + i for i in range(1, 121)]), s)
    for value, stable in ((sp.Rational(sup) - eps, True), (sp.Rational(sup) + eps, False)):
        inertia = symstab.inertia(poly.as_expr() + value, s)
        assert (inertia.right == 0) is stable


@settings(max_examples=80, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=2, max_size=7),
       st.lists(st.integers(-20, 20), min_size=1, max_size=6),
       st.lists(st.integers(-5, 5), min_size=1, max_size=6))
def test_linear_resultant_is_the_sylvester_determinant(w, num, den):
    wp = sp.Poly(w, y)
    if wp.degree() < 1:
        return
    wp = wp.sqf_part()
    m = max(len(num), len(den))
    num, den = [0] * (m - len(num)) + num, [0] * (m - len(den)) + den
    while num and num[0] == 0 and den[0] == 0:
        num, den = num[1:], den[1:]
    if not num:
        return
    got = linear_resultant(flint.fmpz_poly([int(c) for c in wp.all_coeffs()][::-1]),
                           flint.fmpz_poly(num[::-1]), flint.fmpz_poly(den[::-1]))
    want = psc([int(c) for c in wp.all_coeffs()], [a + k * b for a, b in zip(num, den,
                                                                              strict=True)], 0)
    assert sp.expand(sum(int(c) * k**i for i, c in enumerate(got.coeffs())) - want) == 0


# ------------------------------------------------------------ unexpanded Δ_{n−1}

def _generic(n):
    return " + ".join(f"a{k} s^{k}" for k in range(n + 1))


def test_a_large_last_minor_is_an_unexpanded_determinant_that_decides_like_inertia(
        monkeypatch):
    import random

    from symstab.exact import regions

    monkeypatch.setattr(regions, "MAX_EXPANDED_TERMS", 100)  # as if degree 14
    c = symstab.conditions(_generic(10), var="s")
    dets = [f for f in c.factors if f.has(sp.Determinant)]
    assert len(dets) == 1 and "unexpanded determinant" in c.kinds[c.factors.index(dets[0])]
    monkeypatch.undo()
    full = symstab.conditions(_generic(10), var="s")
    a = sp.symbols("a0:11")
    rng = random.Random(3)
    agree = 0
    for _ in range(40):
        # (s + 2)^10 with its coefficients moved by up to ±15 %: both verdicts occur
        values = {f"a{k}": sp.binomial(10, k) * 2 ** (10 - k) * sp.Rational(
            rng.randint(85, 115), 100) for k in range(11)}
        stable = symstab.inertia([values[f"a{k}"] for k in range(10, -1, -1)]).left == 10
        assert c.holds(values) == full.holds(values) == stable
        agree += stable
    assert 0 < agree < 40  # both verdicts occur
    # the determinant is Δ_9 itself
    i = c.factors.index(dets[0])
    point = {a[k]: k + 2 for k in range(11)}
    assert dets[0].xreplace(point).doit() == full.factors[i].xreplace(point)


@pytest.mark.slow
def test_generic_degree_14_gives_the_last_minor_unexpanded_and_says_so():
    c = symstab.conditions(_generic(14), var="s")
    kinds = [k for k in c.kinds if "unexpanded" in k]
    assert kinds == [k for k in c.kinds if k.startswith("minor 13")]
    assert "estimated" in kinds[0] and "terms" in kinds[0]
    text = str(c)
    assert "Determinant" in text and "unexpanded determinant" in text
    stable = {f"a{k}": sp.binomial(14, k) for k in range(15)}  # (s + 1)^14
    assert c.holds(stable)
    assert not c.holds({**stable, "a0": 10**6})
