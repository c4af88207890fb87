"""Exact values to many digits: symstab.evalf against independent high-precision roots
(mpmath's polyroots at several hundred digits), and its refusals."""

import mpmath
import pytest
import sympy as sp

import symstab

s, K, x = sp.symbols("s K x")


def _mp_real_root(root: sp.CRootOf, dps: int):
    coeffs = [int(c) for c in root.poly.all_coeffs()]
    with mpmath.workdps(dps):
        rs = sorted(mpmath.re(r) for r in mpmath.polyroots(coeffs, maxsteps=2000,
                                                           extraprec=4 * dps)
                    if abs(mpmath.im(r)) < mpmath.mpf(10) ** (-dps // 2))
        return rs[root.index]


@pytest.mark.parametrize("n", [12, 30])
def test_region_ends_to_a_hundred_digits_match_mpmath(n):
    r = symstab.region(sp.prod([s + i for i in range(1, n + 1)]) + K, s, K)
    got = symstab.evalf(r.sup, 100)
    with mpmath.workdps(130):
        want = _mp_real_root(r.sup, 130)
        assert abs(mpmath.mpf(str(got)) - want) <= abs(want) * mpmath.mpf(10) ** -98
    assert float(got) == pytest.approx(float(r.sup), rel=1e-15)


def test_small_roots_get_relative_digits_and_expressions_are_checked():
    tiny = sp.CRootOf(10**30 * x**3 + x - 10**-0, 0)  # ≈ 1e-10
    v = symstab.evalf(tiny, 40)
    with mpmath.workdps(80):
        want = _mp_real_root(tiny, 80)
        assert abs(mpmath.mpf(str(v)) - want) <= abs(want) * mpmath.mpf(10) ** -38
    r = sp.CRootOf(x**3 - 3 * x + 1, 1)
    e = (r**2 + 1) / (r - 3)
    with mpmath.workdps(60):
        rr = _mp_real_root(r, 60)
        want = (rr**2 + 1) / (rr - 3)
        assert abs(mpmath.mpf(str(symstab.evalf(e, 50))) - want) < mpmath.mpf(10) ** -48
    assert str(symstab.evalf(sp.Rational(2, 7), 5)) == "0.28571"
    assert symstab.evalf(sp.oo) == sp.oo


@pytest.mark.parametrize("bad", ["1/3", K, sp.I + 1, sp.nan, 1.5, None, True, [1]])
def test_refusals(bad):
    with pytest.raises(symstab.InputError):
        symstab.evalf(bad, 10)
    with pytest.raises(symstab.InputError):
        symstab.evalf(sp.Rational(1, 3), 0)
