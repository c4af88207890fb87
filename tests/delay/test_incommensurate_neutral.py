"""Neutral equations whose top-degree delays are not commensurate: the chains' line γ*,
the root of Σ_j |b_j| e^{−γτ_j} = 1 (Henry 1974; Avellar and Hale 1980), against roots of
the difference operator found by Newton's method at frequencies where the phases align
(Kronecker), and the stability margin against mpmath roots and collocation."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.frequency.neutral import chain_abscissa, rationally_independent
from symstab.input.parse import as_quasi_polynomial
from symstab.numeric.spectral import spectral_roots


def quasi(text):
    return as_quasi_polynomial(text, "s", neutral=True, constants=True)


@pytest.mark.parametrize(("numbers", "expected"), [
    ([1, sp.pi], True),
    ([1, sp.sqrt(2)], True),
    ([sp.pi, 2 * sp.pi], False),
    ([sp.sqrt(8), sp.sqrt(2)], False),
    ([1, sp.sqrt(2), sp.sqrt(3)], True),
    ([1, sp.sqrt(2), 1 + sp.sqrt(2)], False),
    ([1, 2 ** sp.Rational(1, 3), 4 ** sp.Rational(1, 3)], True),
    ([1, 2 ** sp.Rational(1, 3), 4 ** sp.Rational(1, 3), 1 + 2 ** sp.Rational(1, 3)], False),
    ([sp.pi, sp.sqrt(2) * sp.pi], True),
    ([sp.pi, sp.E], None),                     # open in mathematics: never claimed
    ([sp.log(4), sp.log(2)], None),            # rational (2), not recognised: not claimed
    ([1, (1 + sp.sqrt(2)) ** 2, sp.sqrt(2)], False),
])
def test_rational_independence_is_proved_or_not_claimed(numbers, expected):
    assert rationally_independent(numbers) is expected


def aligned_roots(b1, b2, tau, gamma, count=4):
    """Roots of 1 + b1 e^{−λ} + b2 e^{−τλ} (b1, b2 > 0) by Newton's method started at
    γ + iω where ω ≡ π mod 2π and τω ≡ π mod 2π nearly (the oracle)."""
    k = np.arange(20000)
    w = (2 * k + 1) * np.pi
    miss = np.abs((w * float(tau)) % (2 * np.pi) - np.pi)
    out = []
    with mpmath.workdps(30):
        def D(lam):
            return 1 + b1 * mpmath.exp(-lam) + b2 * mpmath.exp(-tau * lam)
        for j in np.argsort(miss)[:count]:
            z = mpmath.findroot(D, mpmath.mpc(gamma, w[j]))
            assert abs(D(z)) < 1e-20
            out.append(z)
    return out


@pytest.mark.parametrize(("b1", "b2", "tau", "text"), [
    (0.5, 0.25, mpmath.pi, "s + 1 + s exp(-s)/2 + s exp(-pi s)/4"),
    (0.3, 0.2, mpmath.sqrt(2), "s + 1 + 3/10 s exp(-s) + 1/5 s exp(-sqrt(2) s)"),
    (0.6, 0.3, mpmath.e, "s + 2 + 3/5 s exp(-s) + 3/10 s exp(-exp(1) s)"),
])
def test_the_chains_line_is_the_supremum_of_the_difference_roots(b1, b2, tau, text):
    line = chain_abscissa(quasi(text))
    assert line.supremum
    lo, hi = line.bounds()
    assert hi - lo < Fraction(1, 2**45)
    with mpmath.workdps(30):
        gamma = mpmath.findroot(lambda x: b1 * mpmath.exp(-x) + b2 * mpmath.exp(-tau * x) - 1,
                                0)
    assert lo <= Fraction(str(gamma)) <= hi
    roots = aligned_roots(b1, b2, tau, gamma)
    # every root left of γ*, and the aligned ones within 1e-6 of it: γ* is the supremum
    assert all(Fraction(str(z.real)) < hi for z in roots)
    assert max(z.real for z in roots) > gamma - 1e-6


def mp_root(f, z0):
    with mpmath.workdps(50):
        return mpmath.findroot(f, mpmath.mpc(z0))


def test_a_root_right_of_the_chains_is_the_certified_abscissa():
    text = "s + 1 + 3/10 s exp(-s) + 1/5 s exp(-sqrt(2) s)"
    m = symstab.stability_margin(text)
    assert m.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    lo, hi = m.bracket
    assert hi - lo < 1e-9
    ev = spectral_roots([(0, [1, 1]), (1, [0.3, 0]), (float(np.sqrt(2)), [0.2, 0])], N=120)
    root = mp_root(lambda s: s + 1 + 0.3 * s * mpmath.exp(-s)
                   + 0.2 * s * mpmath.exp(-mpmath.sqrt(2) * s), ev[0])
    assert abs(root.imag) < 1e-30                     # the real root −0.5203
    assert lo <= Fraction(str(root.real)) <= hi
    assert m.chain < float(lo)                        # right of the chains' line


def test_unstable_with_a_stable_difference_operator():
    m = symstab.stability_margin("s - 1/10 + s exp(-s)/2 + s exp(-pi s)/4")
    assert m.verdict is symstab.Verdict.UNSTABLE
    root = mp_root(lambda s: s - mpmath.mpf(1) / 10 + s * mpmath.exp(-s) / 2
                   + s * mpmath.exp(-mpmath.pi * s) / 4, 0.06)
    lo, hi = m.bracket
    assert lo <= Fraction(str(root.real)) <= hi and hi - lo < 1e-9


def test_the_supremum_is_the_chains_line_when_no_root_is_right_of_it():
    m = symstab.stability_margin("s + 1 + s exp(-s)/2 + s exp(-pi s)/4")
    lo, hi = (float(x) for x in m.bracket)
    line = float(chain_abscissa(quasi("s + 1 + s exp(-s)/2 + s exp(-pi s)/4")))
    assert m.chain == pytest.approx(line, abs=1e-15)
    assert lo <= line + 1e-15 and hi > line and hi < 0
    assert "approached and not attained" in str(m)
    assert m.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    # roots of the equation itself near the chain, from the difference operator's
    with mpmath.workdps(30):
        gamma = mpmath.mpf(line)
        for z in aligned_roots(0.5, 0.25, mpmath.pi, gamma, count=2):
            r = mpmath.findroot(lambda s: s + 1 + s * mpmath.exp(-s) / 2
                                + s * mpmath.exp(-mpmath.pi * s) / 4, z)
            assert r.real < hi


def test_groups_of_commensurate_delays_bound_the_chains_only_from_above():
    # delays 1, 2 and π: γ* of 0.3e^{−γ} + 0.2e^{−2γ} + 0.1e^{−πγ} = 1 only bounds them
    q = quasi("s - 1 + 3/10 s exp(-s) + 1/5 s exp(-2 s) + 1/10 s exp(-pi s)")
    assert not chain_abscissa(q).supremum
    m = symstab.stability_margin(q)                   # a real root right of the bound
    root = mp_root(lambda s: s - 1 + s * (0.3 * mpmath.exp(-s) + 0.2 * mpmath.exp(-2 * s)
                                          + 0.1 * mpmath.exp(-mpmath.pi * s)), 0.85)
    lo, hi = m.bracket
    assert lo <= Fraction(str(root.real)) <= hi and hi - lo < 1e-9
    assert m.chain is None and m.verdict is symstab.Verdict.UNSTABLE
    with pytest.raises(symstab.InputError, match="not computed here"):
        symstab.stability_margin("s + 1 + 3/10 s exp(-s) + 1/5 s exp(-2 s) "
                                 "+ 1/10 s exp(-pi s)")
    # the count right of a line above the bound is still certified
    assert symstab.stability("s + 1 + 3/10 s exp(-s) + 1/5 s exp(-2 s) + 1/10 s exp(-pi s)") \
        is symstab.Verdict.ASYMPTOTICALLY_STABLE


def test_verdicts_when_the_chains_reach_the_axis():
    # Σ|b_j| > 1 with independent delays: chains right of the axis, unstable
    assert symstab.stability("s + 1 + 0.6 s exp(-s) + 0.5 s exp(-pi s)") \
        is symstab.Verdict.UNSTABLE
    with pytest.raises(symstab.InputError, match="unstable"):
        symstab.stability_margin("s + 1 + 0.6 s exp(-s) + 0.5 s exp(-pi s)")
    roots = aligned_roots(0.6, 0.5, mpmath.pi, 0.1, count=1)
    assert roots[0].real > 0                          # a root of D right of the axis
    # Σ|b_j| = 1: the chains approach the axis, no exponential stability
    with pytest.raises(symstab.InputError, match="approach the axis"):
        symstab.stability("s + 1 + 0.5 s exp(-s) + 0.5 s exp(-pi s)")
    # not proved independent (e and π): no verdict claimed from the chains
    with pytest.raises(symstab.InputError, match="not strongly stable"):
        symstab.stability("s + 1 + 0.6 s exp(-exp(1) s) + 0.5 s exp(-pi s)")


@settings(max_examples=10, deadline=None)
@given(st.sampled_from([(0.3, 0.2), (0.5, -0.25), (-0.4, 0.4), (0.1, 0.6)]),
       st.sampled_from(["pi", "sqrt(2)", "sqrt(3)"]), st.integers(-1, 3), st.integers(-2, 2))
def test_margins_against_collocation(bs, tau, a, c):
    """λ + a + c e^{−λ} + b1 λ e^{−λ} + b2 λ e^{−τλ}: the certified bracket holds the
    collocation's rightmost root where that is well right of the chains' line, and
    otherwise starts no lower than the line."""
    b1, b2 = bs
    text = f"s + {a} + ({b1} s + {c}) exp(-s) + {b2} s exp(-{tau} s)"
    t = float(sp.sympify(tau))
    ev = spectral_roots([(0, [1, a]), (1, [b1, c]), (t, [b2, 0])], N=120)
    try:
        m = symstab.stability_margin(text)
    except symstab.PrecisionError:
        return
    lo, hi = (float(x) for x in m.bracket)
    assert lo >= m.chain - 1e-12
    if ev[0].real > m.chain + 0.05:
        assert lo - 1e-8 <= ev[0].real <= hi + 1e-8, (text, ev[0], m.bracket)


@pytest.mark.parametrize("text", ["s + 1 + 0.3 s exp(-s) + 0.2 s exp(-E s)",   # E: a symbol
                                  "s + 1 + 0.3 s exp(-s) + 0.2 s exp(-h s)",
                                  "s + 1 + a s exp(-s) + 0.2 s exp(-pi s)"])
def test_a_margin_with_symbols_asks_for_their_values(text):
    """A symbol in a delay reached the chains' line as a float conversion (a TypeError
    from deep inside); it is a one-line error naming the symbols."""
    with pytest.raises(symstab.VariableError, match="give their values"):
        symstab.stability_margin(text, "s")
