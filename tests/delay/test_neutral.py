"""Neutral equations (a delayed top derivative): the certified count with a cut-off that
holds on all of Re λ ≥ 0, against a dense numerical winding number on a large rectangle;
the difference operator's verdicts; refusals where only retarded equations are taken."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.numeric.spectral import spectral_roots


def winding_right(f, X: float = 30.0, Y: float = 300.0, h: float = 0.002) -> float:
    """Roots of f in [0, X] × [−Y, Y] by the unwrapped argument along the rectangle
    (floats, dense: the oracle, not a certificate)."""
    right = X + 1j * np.linspace(-Y, Y, int(2 * Y / h))
    top = np.linspace(X, 0, int(X / h)) + 1j * Y
    left = 1j * np.linspace(Y, -Y, int(2 * Y / h))
    bottom = np.linspace(0, X, int(X / h)) - 1j * Y
    v = f(np.concatenate([right, top, left, bottom]))
    ang = np.unwrap(np.angle(v))
    return (ang[-1] - ang[0]) / (2 * np.pi)


@pytest.mark.parametrize(("text", "f", "right"), [
    ("s (1 + 0.5 exp(-s)) + 1", lambda s: s * (1 + 0.5 * np.exp(-s)) + 1, 0),
    ("s (1 + 0.5 exp(-s)) - 1", lambda s: s * (1 + 0.5 * np.exp(-s)) - 1, 1),
    ("s^2 + s + 1 + 0.9 s^2 exp(-s)", lambda s: s**2 + s + 1 + 0.9 * s**2 * np.exp(-s), 0),
    # PID on e^{-s}/(s + 1): s(s + 1) + (kd s² + kp s + ki) e^{-s}, kd = 1/2
    ("s (s + 1) + (0.5 s^2 + 0.5 s + 0.2) exp(-s)",
     lambda s: s * (s + 1) + (0.5 * s**2 + 0.5 * s + 0.2) * np.exp(-s), 0),
    ("s (s + 1) + (0.5 s^2 + 3 s + 2) exp(-s)",
     lambda s: s * (s + 1) + (0.5 * s**2 + 3 * s + 2) * np.exp(-s), 2),
])
def test_neutral_counts_against_the_winding_number(text, f, right):
    m = symstab.mikhailov(text)
    assert m.right == right and round(winding_right(f)) == right
    assert (symstab.stability(text) is symstab.Verdict.ASYMPTOTICALLY_STABLE) == (right == 0)


@settings(max_examples=12, deadline=None)
@given(st.integers(-9, 9), st.integers(1, 9), st.integers(-9, 9), st.integers(-9, 9),
       st.sampled_from([1, 2]))
def test_random_neutral_equations(q2, a0, a1, q0, tau):
    """s² + a1/4 s + a0 + (q2/10 s² + q0/4) e^{−τs}, |q2/10| < 1."""
    text = f"s^2 + {a1 / 4} s + {a0} + ({q2 / 10} s^2 + {q0 / 4}) exp(-{tau} s)"

    def f(s):
        return s**2 + a1 / 4 * s + a0 + (q2 / 10 * s**2 + q0 / 4) * np.exp(-tau * s)
    try:
        m = symstab.mikhailov(text)
    except symstab.PrecisionError:  # a root on (or too near) the axis: no count
        return
    if m.on_axis:  # roots on the axis: the rectangle's edge passes through them
        return
    w = winding_right(f, X=20.0, Y=200.0, h=0.004)
    if abs(w - round(w)) < 0.05:
        assert m.right == round(w), (text, m.right, w)


def test_the_difference_operator_decides_first():
    assert symstab.stability("s (1 + 2 exp(-s)) + 1") is symstab.Verdict.UNSTABLE
    with pytest.raises(symstab.InputError, match="infinitely many"):
        symstab.mikhailov("s (1 + 2 exp(-s)) + 1")
    with pytest.raises(symstab.InputError, match="not strongly stable"):
        symstab.mikhailov("s (1 + exp(-s)) + 1")


@pytest.mark.parametrize("call", [
    lambda: symstab.delay_independent("s (1 + 0.5 exp(-s tau)) + 1", "s"),
    lambda: symstab.mikhailov("s (1 + 0.5 exp(-s)) + 1", method="ode"),
])
def test_criteria_for_retarded_equations_refuse_neutral_ones_with_the_reason(call):
    with pytest.raises(symstab.InputError, match="neutral"):
        call()


# -- the delay switches, planes and regions of neutral equations -----------------------

def rightmost(terms, N: int = 100) -> np.ndarray:
    """The spectral (Chebyshev collocation) roots: the independent oracle."""
    return spectral_roots(terms, N=N)


def test_collocation_finds_the_chain_of_the_difference_operator():
    # (λ + 1)(1 + b e^{−λ}): the root −1 and the chain λ = ln b + i(2k + 1)π
    for b in (0.3, 0.8):
        ev = rightmost([(0, [1, 1]), (1, [b, b])], N=120)
        chain = ev[(np.abs(ev + 1) > 1e-6) & (np.abs(ev.imag) < 40)]  # resolved by N
        assert len(chain) >= 10
        assert np.allclose(chain.real, np.log(b), atol=1e-8)
        assert np.allclose(np.sort(np.abs(chain.imag))[:2], np.pi, atol=1e-8)
        # the unresolved high frequencies stay near the chain: never a false "unstable"
        assert ev[0].real < np.log(b) / 2


def test_neutral_switches_have_the_closed_form():
    # λ + 1 + (λ/2 + 2)e^{−λτ}: |iω + 1| = |iω/2 + 2| at ω = 2, every crossing
    # destabilising; e^{−iθ} = −P(2i)/Q(2i), τ_m = (θ + 2πm)/2
    r = symstab.delay_intervals("s + 1 + 0.5 s exp(-s tau) + 2 exp(-s tau)", "tau", "s",
                                tau_max=12, check="all")
    assert [float(c.omega) for c in r.crossings[:2]] == [2.0, 2.0]
    w = 2.0
    theta = np.angle(-(1j * w + 1) / (0.5j * w + 2)) % (2 * np.pi)
    theta = (-theta) % (2 * np.pi)  # e^{−iθ} = −P/Q
    assert abs(r.crossings[0].value - theta / w) < 1e-12
    assert [c.direction for c in r.crossings] == [1] * len(r.crossings)
    assert [n for _, _, n in r.intervals][:3] == [0, 2, 4]
    assert abs(symstab.delay_margin("s + 1 + 0.5 s exp(-s tau) + 2 exp(-s tau)", "tau",
                                    "s").value - theta / w) < 1e-12


@settings(max_examples=12, deadline=None)
@given(st.sampled_from([-0.7, -0.4, 0.3, 0.6]), st.integers(1, 4), st.integers(-3, 3),
       st.integers(1, 3))
def test_neutral_delay_intervals_against_collocation(b, a, c, d):
    """x″ + a x′ + d x + b x″(t − τ) + c x(t − τ) = 0: every interval's count (all
    certified) against the collocation roots at its midpoint."""
    f = f"s^2 + {a} s + {d} + ({b} s^2 + {c}) exp(-s tau)"
    try:
        r = symstab.delay_intervals(f, "tau", "s", tau_max=6, check="all")
    except symstab.PrecisionError:
        return  # a root on the axis at τ = 0, or a tangential crossing: reported
    for lo, hi, count in r.intervals:
        if hi - lo < 1e-3:
            continue
        t = (lo + hi) / 2
        ev = rightmost([(0, [1, a, d]), (t, [b, 0, c])])
        near = np.abs(ev.real) < 1e-6
        if near.any():
            continue
        assert int(np.sum(ev.real > 0)) == count, (f, t, ev[:4])


def test_commensurate_neutral_switches_against_collocation():
    f = "s + 1 + 0.3 s exp(-s tau) + 0.2 s exp(-2 s tau) + 1.5 exp(-2 s tau)"
    r = symstab.delay_intervals(f, "tau", "s", check="all", tau_max=8)
    assert [n for _, _, n in r.intervals] == [0, 2, 4, 6]
    for lo, hi, count in r.intervals:
        t = (lo + hi) / 2
        ev = rightmost([(0, [1, 1]), (t, [0.3, 0]), (2 * t, [0.2, 1.5])], N=120)
        assert int(np.sum(ev.real > 0)) == count


def test_the_strong_stability_boundary():
    # |b| < 1 gives intervals; |b| = 1 is refused (chains approach the axis); |b| > 1
    # is unstable for every delay, and the refusal says so
    ok = symstab.delay_intervals("s + 2 + 0.99 s exp(-s tau) + exp(-s tau)", "tau", "s")
    assert ok.stable and ok.stable[0][0] == 0.0
    with pytest.raises(symstab.InputError, match="not strongly stable"):
        symstab.delay_intervals("s + 2 + s exp(-s tau) + exp(-s tau)", "tau", "s")
    with pytest.raises(symstab.InputError, match="unstable for every delay|for every "
                                                 "delay a chain"):
        symstab.delay_intervals("s + 2 + 1.01 s exp(-s tau) + exp(-s tau)", "tau", "s")
    assert symstab.stability("s + 2 + 1.01 s exp(-s) + exp(-s)") is \
        symstab.Verdict.UNSTABLE
    with pytest.raises(symstab.InputError, match="depend on parameters"):
        symstab.delay_region("s + 1 + b s exp(-s tau1) + exp(-s tau2)", var="s",
                             bounds=((0, 1), (0, 1)))


def test_neutral_region_in_one_gain_against_collocation():
    r = symstab.region("s + 1 + 0.5 s exp(-s) + b exp(-s)", "s", "b", bounds=(-5, 5))
    (lo, hi), = r.stable
    assert lo == -1.0  # f(0) = 1 + b
    for a, z, count in r.intervals:  # every interval's count
        b = (a + z) / 2
        ev = rightmost([(0, [1, 1]), (1, [0.5, b])])
        assert int(np.sum(ev.real > 0)) == count, b
    for b in (-4.5, -2.0, 0.0, 1.5, 2.3, 2.4, 4.0):
        ev = rightmost([(0, [1, 1]), (1, [0.5, b])])
        assert (ev[0].real < 0) == (lo < b < hi), b
    # the crossing value is where |iω + 1| = |iω/2 + b| meets the phase condition
    assert 2.33 < hi < 2.34


def test_neutral_coefficient_plane_and_gain_delay_plane_against_collocation():
    r = symstab.region("s + a + 0.5 s exp(-s) + b exp(-s)", "s", ("a", "b"),
                       bounds=((-3, 3), (-3, 3)), resolution=100)
    for a, b in [(1, 0.5), (1, 2.5), (-2, 0), (2.5, -2.0), (0.5, -0.2)]:
        ev = rightmost([(0, [1, a]), (1, [0.5, b])])
        assert r.right_at(a, b) == int(np.sum(ev.real > 0)), (a, b)
    r = symstab.region("s + 1 + 0.5 s exp(-s tau) + K exp(-s tau)", "s", ("K", "tau"),
                       bounds=((-3, 3), (0, 3)), resolution=100)
    for K, tau in [(0.5, 2), (2, 0.2), (2, 2), (-2, 1), (1.5, 2.8)]:
        ev = rightmost([(0, [1, 1]), (tau, [0.5, K])])
        assert r.right_at(K, tau) == int(np.sum(ev.real > 0)), (K, tau)


def test_neutral_delay_plane_against_collocation():
    r = symstab.delay_region("s^2 + s + 2 + exp(-s tau1) + exp(-s tau2) + 0.3 s^2 exp(-s tau1)",
                             var="s", bounds=((0, 6), (0, 6)), resolution=120)
    for x, y in [(0.1, 0.1), (5.5, 5.5), (2, 1), (1, 3), (4, 0.5)]:
        ev = rightmost([(0, [1, 1, 2]), (x, [0.3, 0, 1]), (y, [1])])
        assert r.right_at(x, y) == int(np.sum(ev.real > 0)), (x, y)


def test_pid_on_a_relative_degree_one_plant_with_a_delay():
    # s(s + 1) + (kd s² + kp s + ki)e^{−s}: neutral with b = kd, strongly stable for |kd| < 1
    r = symstab.pid_region("exp(-s)/(s + 1)", kp=[0.5], bounds={"ki": (-1, 3),
                                                               "kd": (-0.9, 0.9)})
    for ki, kd in [(0.5, 0.5), (0.5, -0.5), (2.5, -0.8), (2.5, 0.8), (1.5, -0.8), (0.1, 0.0)]:
        ev = rightmost([(0, [1, 1, 0]), (1, [kd, 0.5, ki])])
        assert r.stable_at(0.5, ki, kd) == bool(ev[0].real < 0), (ki, kd)
    assert "kd in [-0.9, 0.9]" in str(r)
    with pytest.raises(symstab.InputError, match=r"strongly stable only for \|kd\| < 2"):
        symstab.pid_region("exp(-s)/(2 s + 1)", kp=[0.5], bounds={"ki": (0, 1), "kd": (0, 2)})


def test_rightmost_roots_of_a_neutral_equation():
    # (λ + 1)(1 + 0.3 e^{−λ}): −1 and the chain ln 0.3 + i(2k + 1)π, listed by frequency
    r = symstab.roots("(s + 1)(1 + 0.3 exp(-s))", count=3)
    assert abs(complex(r.roots[0]) + 1) < 1e-14
    chain = [complex(z) for z in r.roots[1:]]
    assert all(abs(z.real - np.log(0.3)) < 1e-14 for z in chain)
    assert sorted(abs(z.imag) for z in chain)[:2] == pytest.approx([np.pi, np.pi])
    assert not r.verified  # a line left of the chain has infinitely many roots right of it
    assert "infinitely many roots lie right of any line" in str(r)
    # a chain approached from the right: the roots right of a line between them, all found
    r = symstab.roots("s (1 + 0.5 exp(-s)) + 1", count=6)
    assert r.verified and r.right == 0
    assert all(z.real > np.log(0.5) for z in r.roots)
    for z in r.roots:
        z = complex(z)
        assert abs(z * (1 + 0.5 * np.exp(-z)) + 1) < 1e-12


def test_the_stability_margin_of_a_neutral_equation():
    # a real root right of the chain's line ln 0.5: the abscissa is that root, certified
    m = symstab.stability_margin("s (1 + 0.5 exp(-s)) + 1")
    root = mpmath.findroot(lambda x: x * (1 + 0.5 * mpmath.exp(-x)) + 1, -0.5)
    lo, hi = m.bracket
    assert lo <= Fraction(str(root)) <= hi and hi - lo < 1e-9
    assert m.chain == pytest.approx(np.log(0.5))
    # every root left of the chain's line, approaching it: the supremum is the line itself
    m = symstab.stability_margin("s + 3 + 0.5 s exp(-s)")
    lo, hi = m.bracket
    assert float(lo) <= np.log(0.5) <= float(hi)
    assert "approached and not attained" in str(m)
    ev = rightmost([(0, [1, 3]), (1, [0.5, 0])], N=120)
    resolved = ev[np.abs(ev.imag) < 40]  # collocation strays by ~1e-3 at higher frequencies
    assert np.all(resolved.real < np.log(0.5))
    # rationally independent ones (1 and π): the root of 0.5e^{−γ} + 0.3e^{−πγ} = 1
    # (tests/delay/test_incommensurate_neutral.py against the difference operator's roots)
    m = symstab.stability_margin("s + 3 + 0.5 s exp(-s) + 0.3 s exp(-pi s)")
    gamma = mpmath.findroot(lambda x: 0.5 * mpmath.exp(-x) + 0.3 * mpmath.exp(-mpmath.pi * x)
                            - 1, 0)
    assert m.chain == pytest.approx(float(gamma), abs=1e-14)
    assert float(m.bracket[0]) >= m.chain - 1e-14
    # commensurate ones: the chains' line −ln(min|z_k|) of D = 1 + 0.5z + 0.3z²
    two = symstab.stability_margin("s + 3 + 0.5 s exp(-s) + 0.3 s exp(-2 s)")
    assert abs(two.chain + np.log(min(abs(np.roots([0.3, 0.5, 1]))))) < 1e-12
    assert float(two.bracket[0]) >= two.chain - 1e-12
    with pytest.raises(symstab.InputError, match="infinitely many roots"):
        symstab.roots("s + 3 + 0.5 s exp(-s)", region=-1)
    # bad input on the neutral path is an error at once, not an uncertain count retried
    with pytest.raises(symstab.InputError, match="beyond 2"):
        symstab.stability_margin("s + 1 + 0.5 s exp(-s) + 10^400 exp(-s)")


@settings(max_examples=8, deadline=None)
@given(st.sampled_from([0.2, 0.4, -0.3]), st.integers(1, 4), st.integers(-2, 3))
def test_neutral_margins_against_collocation(b, a, c):
    """λ + a + (bλ + c)e^{−λ}: the certified abscissa against the collocation's rightmost
    root, where that root is well right of the chain (the collocation resolves it)."""
    f = f"s + {a} + ({b} s + {c}) exp(-s)"
    ev = rightmost([(0, [1, a]), (1, [b, c])], N=120)
    chain = np.log(abs(b))
    if ev[0].real < chain + 0.05:
        return
    try:
        m = symstab.stability_margin(f)
    except symstab.PrecisionError:
        return
    lo, hi = (float(x) for x in m.bracket)
    assert lo - 1e-8 <= ev[0].real <= hi + 1e-8, (f, ev[0], m.bracket)


# ---- commensurate delays: a stable difference polynomial that is not strongly stable ----
# D(z) = 1 + b1 z + b2 z² with Σ|b| ≥ 1 and every root outside the unit circle: the
# chains lie at Re λ → −ln|z_k| < 0, the count adds the branch of arg D continuous on
# the disc (Hale & Verduyn Lunel §9.6: stable at these ratios, not strongly stable)

SCHUR = [(-1.5, 0.9), (1.5, 0.9), (-1.2, 0.5), (0.8, 0.7)]


@pytest.mark.parametrize(("b1", "b2"), SCHUR)
@pytest.mark.parametrize(("a0", "q0", "c0"), [(1, -0.5, 0), (2, -1, 0), (1, 0.3, 0.2),
                                              (3, -1, -0.5)])
def test_stable_difference_polynomials_against_the_winding_number(b1, b2, a0, q0, c0):
    assert abs(b1) + abs(b2) >= 1 and min(abs(np.roots([b2, b1, 1]))) > 1
    text = f"s + {a0} + ({q0} + {b1} s) exp(-s) + ({c0} + {b2} s) exp(-2 s)"

    def f(s):
        return s + a0 + (q0 + b1 * s) * np.exp(-s) + (c0 + b2 * s) * np.exp(-2 * s)
    right = symstab.mikhailov(text).right
    assert right == round(winding_right(f, X=20.0, Y=200.0, h=0.004)), text
    assert (symstab.stability(text) is symstab.Verdict.ASYMPTOTICALLY_STABLE) == (right == 0)


@settings(max_examples=15, deadline=None)
@given(st.integers(-19, 19), st.integers(-19, 19), st.integers(1, 9), st.integers(-9, 9),
       st.integers(-9, 9))
def test_random_commensurate_neutral_equations(k1, k2, a0, q0, c0):
    """s + a0/2 + (q0/4 + b1 s) e^{−s} + (c0/4 + b2 s) e^{−2s}, b = k/10: a root of D inside
    the circle is the verdict unstable; outside, the count agrees with the winding number;
    on it, a refusal."""
    b1, b2 = k1 / 10, k2 / 10
    text = f"s + {a0 / 2} + ({q0 / 4} + {b1} s) exp(-s) + ({c0 / 4} + {b2} s) exp(-2 s)"
    radii = abs(np.roots([b2, b1, 1])) if b2 else abs(np.roots([b1, 1])) if b1 else [np.inf]
    if abs(min(radii) - 1) < 1e-9:
        with pytest.raises(symstab.InputError, match="on the unit circle|not strongly"):
            symstab.mikhailov(text)
        return
    if min(radii) < 1:
        assert symstab.stability(text) is symstab.Verdict.UNSTABLE
        with pytest.raises(symstab.InputError, match="inside the unit circle|infinitely"):
            symstab.mikhailov(text)
        return

    def f(s):
        return (s + a0 / 2 + (q0 / 4 + b1 * s) * np.exp(-s)
                + (c0 / 4 + b2 * s) * np.exp(-2 * s))
    try:
        m = symstab.mikhailov(text)
    except symstab.PrecisionError:  # a root on (or too near) the axis
        return
    chain = -np.log(min(radii))
    if m.on_axis or chain > -0.02:  # the rectangle's edge too near the roots
        return
    w = winding_right(f, X=20.0, Y=200.0, h=0.004)
    if abs(w - round(w)) < 0.05:
        assert m.right == round(w), (text, m.right, w)


@settings(max_examples=20, deadline=None)
@given(st.lists(st.integers(-12, 12), min_size=2, max_size=4))
def test_the_chains_line_is_the_least_root_modulus(ks):
    """chain_line(q) = −ln(min |z_k|)/h exactly, against numpy's roots of D."""
    from symstab.frequency.neutral import chain_line
    from symstab.input.parse import as_quasi_polynomial

    bs = [k / 8 for k in ks]
    if not bs[-1]:
        return
    text = "s + 1 + " + " + ".join(f"({b}) s exp(-{j + 1} s)" for j, b in enumerate(bs))
    q = as_quasi_polynomial(text, "s", neutral=True)
    radii = abs(np.roots([*reversed(bs), 1]))
    assert abs(float(chain_line(q)) + np.log(min(radii))) < 1e-9, text


def test_the_lower_bound_of_the_difference_polynomial_on_the_circle():
    from symstab.frequency.neutral import difference_minimum

    for b1, b2 in SCHUR:
        ops = [(Fraction(1), Fraction(b1).limit_denominator()),
               (Fraction(2), Fraction(b2).limit_denominator())]
        m = difference_minimum(ops)
        z = np.exp(1j * np.linspace(0, 2 * np.pi, 100_001))
        true = np.abs(1 + b1 * z + b2 * z * z).min()
        assert 0 < m <= true and m > true / 8, (b1, b2, float(m), true)
    with pytest.raises(ValueError, match="closed unit disc"):
        difference_minimum([(Fraction(1), Fraction(-2)), (Fraction(2), Fraction(1))])


def test_commensurate_neutral_doors_against_collocation():
    """τ-intervals, the one-gain region and the margin of a stable difference polynomial
    1 − 1.5z + 0.9z² (Σ|b| = 2.4), every count against the collocation."""
    f = "s + 1 + (-0.5 - 1.5 s) exp(-s tau) + 0.9 s exp(-2 s tau)"
    r = symstab.delay_intervals(f, "tau", "s", tau_max=4)
    for lo, hi, count in r.intervals:
        t = (lo + hi) / 2
        ev = rightmost([(0, [1, 1]), (t, [-1.5, -0.5]), (2 * t, [0.9, 0])], N=120)
        assert int(np.sum(ev.real > 0)) == count
    assert "not strongly stable" in str(r) and "outside the unit circle" in str(r)
    g = "s + a + (-0.5 - 1.5 s) exp(-s) + 0.9 s exp(-2 s)"
    reg = symstab.region(g, "s", "a", bounds=(-1, 3))
    (lo, hi), = reg.stable
    assert lo == 0.5  # f(0) = a − 1/2
    for x, y, count in reg.intervals:
        a = (x + y) / 2
        ev = rightmost([(0, [1, a]), (1, [-1.5, -0.5]), (2, [0.9, 0])], N=120)
        assert int(np.sum(ev.real > 0)) == count, a
    m = symstab.stability_margin("s + 1 + (-0.5 - 1.5 s) exp(-s) + 0.9 s exp(-2 s)")
    ev = rightmost([(0, [1, 1]), (1, [-1.5, -0.5]), (2, [0.9, 0])], N=120)
    lo, hi = (float(x) for x in m.bracket)
    assert lo - 1e-8 <= ev[0].real <= hi + 1e-8
    assert abs(m.chain - 0.5 * np.log(0.9)) < 1e-12  # −ln|z| with |z|² = 1/0.9


def test_independent_delays_still_need_strong_stability():
    with pytest.raises(symstab.InputError, match="vary independently"):
        symstab.delay_region("s + 1 + (-0.5 - 1.5 s) exp(-s t1) + 0.9 s exp(-s t2)",
                             ("t1", "t2"), bounds=((0, 2), (0, 2)))
