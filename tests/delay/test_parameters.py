"""The region of a delay equation in one parameter (f = A + a·B, fixed delays): Hayes'
theorem, crossings at algebraic frequencies, refusals, and random equations against an
independent oracle (the spectral collocation roots)."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import symstab
from symstab.delay.parameters import ParameterIntervals, parameter_intervals
from symstab.input.parse import as_quasi_polynomial
from symstab.numeric.spectral import spectral_roots
from symstab.numeric.trig import TrigPolynomial, brackets, product


def hayes_bound(a) -> mpmath.mpf:
    """Hayes (1950): λ + a + b e^{−λ} is stable iff a > −1, a + b > 0 and
    b < √(a² + ω²), ω ∈ (0, π) the root of ω = −a tan ω (ω = π/2 at a = 0)."""
    mpmath.mp.dps = 40
    a = mpmath.mpf(a.p) / a.q
    if a == 0:
        return mpmath.pi / 2
    w = mpmath.findroot(lambda w: w * mpmath.cos(w) + a * mpmath.sin(w),
                        (mpmath.mpf("1e-9") if a < 0 else mpmath.pi / 2 + mpmath.mpf("1e-9"),
                         mpmath.pi - mpmath.mpf("1e-9")), solver="anderson")
    return mpmath.sqrt(a * a + w * w)


@pytest.mark.parametrize("a", ["1", "0", "1/2", "-1/2", "3", "-9/10"])
def test_hayes_region_in_b(a):
    r = symstab.region(f"s + {a} + b exp(-s)", "s", "b", bounds=(-20, 20))
    av = sp.Rational(a)
    assert len(r.stable) == 1
    lo, hi = r.stable[0]
    assert lo == -float(av)  # the exact end at ω = 0: b = −a
    assert next(c for c in r.ends if c.value == lo).exact == -av
    end = next(c for c in r.ends if c.value == hi)
    assert end.exact is None and abs(end.evalf(30) - sp.Float(hayes_bound(av), 30)) < 1e-28


def test_hayes_unstable_for_a_below_minus_one():
    r = symstab.region("s - 2 + b exp(-s)", "s", "b", bounds=(-20, 20))
    assert r.stable == ()
    assert all(n > 0 for _, _, n in r.intervals)


def test_the_region_in_a_is_the_hayes_set_too():
    # b = 1: stable iff a > -1 and (a > 1, or b < √(a² + ω²)): a ∈ (−1, ∞) ∩ ...
    r = symstab.region("s + a + exp(-s)", "s", "a", bounds=(-5, 5))
    assert len(r.stable) == 1 and r.stable[0][1] == 5.0
    lo = r.stable[0][0]
    assert lo == -1.0 and r.ends[0].exact == -1


def test_an_algebraic_crossing_frequency():
    # A(±i) = 0: at a = 0 the roots ±i sit on the axis, a crossing at the algebraic ω = 1
    r = symstab.region("(s + 1)(s^2 + 1) + a (s + 2) exp(-s)", "s", "a", bounds=(-1, 1))
    zero = [c for c in r.ends if c.algebraic]
    assert len(zero) == 1 and zero[0].bounds[0] <= 0 <= zero[0].bounds[1]
    assert zero[0].omega == 1.0 and "omega" in str(zero[0].polynomial)
    k = r.ends.index(zero[0])
    # the pair ±i leaves the axis to one side for a < 0 and to the other for a > 0
    assert sorted((r.intervals[k][2], r.intervals[k + 1][2])) == [0, 2]


def _oracle(q, a_value: Fraction, N: int = 60) -> int:
    terms = []
    for tau, cs in q.terms:
        terms.append((float(tau), [float(sp.sympify(c).subs(q_param, a_value)) for c in cs]))
    ev = spectral_roots(terms, N)
    return int(np.sum(ev.real > 1e-7))


q_param = sp.Symbol("a")


@st.composite
def gains(draw):
    """s^2 + c1 s + c0 + (d1 s + d0) e^{-τ s} with the gain a on one lower term."""
    small = st.integers(-4, 4)
    c1, c0, d0 = draw(st.integers(0, 4)), draw(st.integers(1, 6)), draw(small)
    tau = draw(st.sampled_from(["1", "1/2", "2", "3/2"]))
    where = draw(st.sampled_from(["c0", "c1", "d0", "d1"]))
    text = {"c0": f"s^2 + {c1} s + a + {d0} exp(-{tau} s)",
            "c1": f"s^2 + a s + {c0} + ({d0} + 1) exp(-{tau} s)",
            "d0": f"s^2 + {c1} s + {c0} + a exp(-{tau} s)",
            "d1": f"s^2 + {c1} s + {c0} + (a s + {d0}) exp(-{tau} s)"}[where]
    return text


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(gains(), st.integers(0, 10_000))
def test_counts_agree_with_the_spectral_roots(text, seed):
    q = as_quasi_polynomial(text, "s")
    if all(c == 0 for _, cs in q.terms[1:] for c in cs):  # a polynomial: the exact set
        assert isinstance(symstab.region(text, "s", "a"), sp.Set)
        return
    if sp.expand(sum(cs[-1] for _, cs in q.terms)) == 0:  # f(0) = 0 for every a
        with pytest.raises(symstab.PrecisionError, match="every value"):
            parameter_intervals(q, q_param, (-4, 4))
        return
    r = parameter_intervals(q, q_param, (-4, 4))
    rng = np.random.default_rng(seed)
    for (lo, hi, n), sample in zip(r.intervals, r.samples, strict=True):
        assert lo <= float(sample) <= hi
        if hi - lo < 1e-3:
            continue
        x = Fraction(lo + (hi - lo) * (0.1 + 0.8 * rng.random())).limit_denominator(10**6)
        if not lo + 1e-4 < x < hi - 1e-4:
            continue
        assert _oracle(q, x) == n, (text, x, r.intervals)
    # the count changes across every end: by one through λ = 0, by two through ±iω
    for k, c in enumerate(r.ends):
        jump = abs(r.intervals[k + 1][2] - r.intervals[k][2])
        assert jump in ((1,) if c.exact is not None else (0, 2, 4)), (text, c)


def test_the_ends_evaluate_to_many_digits_and_agree_between_backends():
    q = as_quasi_polynomial("s^2 + 1/10 s + 1 + K exp(-5 s)", "s")
    K = sp.Symbol("K")
    a = parameter_intervals(q, K, (-3, 3))
    b = parameter_intervals(q, K, (-3, 3), use_flint=False)
    assert a.intervals == b.intervals or all(
        x[2] == y[2] and abs(x[0] - y[0]) < 1e-14 and abs(x[1] - y[1]) < 1e-14
        for x, y in zip(a.intervals, b.intervals, strict=True))
    for c in a.ends:
        if c.exact is None:  # K = −Re(A conj B)/|B|² at a root ω of Im(A conj B)
            v = c.evalf(40)
            mpmath.mp.dps = 50
            w = mpmath.findroot(lambda w: (1 - w * w) * mpmath.sin(5 * w) +
                                w / 10 * mpmath.cos(5 * w), c.omega)
            expected = -((1 - w * w) * mpmath.cos(5 * w) - w / 10 * mpmath.sin(5 * w))
            assert abs(v - sp.Float(expected, 40)) < 1e-35


def test_holds_decides_points():
    r = symstab.region("s + 1 + b exp(-s)", "s", "b", bounds=(-5, 5))
    assert r.holds(0) and r.holds(2) and not r.holds(-1) and not r.holds(3)
    assert not r.holds("-2")


def test_the_door_still_gives_polynomials_their_sets():
    assert symstab.region("s^3 + 3s^2 + 3s + 1 + K", "s", "K") == sp.Interval.open(-1, 8)
    assert isinstance(symstab.region("s + 1 + b exp(-s)", "s", "b"), ParameterIntervals)
    # a quasi-polynomial with no delay left is a polynomial
    assert symstab.region("s + K + 0 exp(-s)", "s", "K") == sp.Interval.open(0, sp.oo)


@pytest.mark.parametrize(("text", "param", "message"), [
    ("s + b^2 + b exp(-s)", "b", "nonlinearly"),
    ("s + a b + b exp(-s)", "b", "other than b"),
    ("b s + 1 + exp(-s)", "b", "highest power"),
    ("s + 1 + b exp(-s tau)", "b", "delay"),
    ("s + 1 + exp(-s)", "b", "does not occur"),
    ("s (1 + b exp(-s)) + 1", "b", "neutral"),
])
def test_refusals_say_why(text, param, message):
    with pytest.raises(symstab.InputError, match=message):
        symstab.region(text, "s", param)


def test_windows_are_checked():
    with pytest.raises(symstab.InputError, match="lo < hi"):
        symstab.region("s + 1 + b exp(-s)", "s", "b", bounds=(5, 1))
    with pytest.raises(symstab.InputError, match="narrow the window"):
        symstab.region("s + 1 + b exp(-s)", "s", "b", bounds=(-1e9, 1e9))
    with pytest.raises(symstab.InputError, match="pair"):
        symstab.region("s + 1 + b exp(-s)", "s", "b", bounds=(1, 2, 3))
    with pytest.raises(symstab.InputError, match="a name or a pair"):
        symstab.region("s + a + b exp(-s) + c exp(-2 s)", "s", ("a", "b", "c"))


def test_a_root_for_every_value_is_reported():
    with pytest.raises(symstab.PrecisionError, match="every value"):
        symstab.region("s^2 + s + a s exp(-s)", "s", "a")
    with pytest.raises(symstab.PrecisionError, match="every value"):
        symstab.region("(s^2 + 1)(s + 1) + a (s^2 + 1) exp(-s)", "s", "a")


def test_trig_roots_are_certified_brackets():
    # Im of (iω + 1)·conj(e^{−iω}) = ω cos ω + sin ω: roots at 0, 2.0288, 4.9132, 7.9787
    _, im = product([([1, 1], Fraction(0))], [([1], Fraction(1))])
    assert isinstance(im, TrigPolynomial)
    found = brackets(im, Fraction(0), Fraction(9))
    mpmath.mp.dps = 20
    for br, guess in zip(found, (2.03, 4.91, 7.98), strict=True):
        w = mpmath.findroot(lambda w: w * mpmath.cos(w) + mpmath.sin(w), guess)
        assert mpmath.mpf(br.lo.numerator) / br.lo.denominator < w < \
            mpmath.mpf(br.hi.numerator) / br.hi.denominator


def test_naming_the_parameter_names_the_variable():
    r = symstab.region("s + 1 + b exp(-s)", param="b", bounds=(-5, 5))
    assert r.stable == ((-1.0, 2.2618263341146516),)
    assert symstab.region("s^2 + K s + 1", param="K") == sp.Interval.open(0, sp.oo)


@pytest.mark.parametrize("bounds", [(float("nan"), 1), (-1e308, 1e308), ("x", 1),
                                    (-10**400, 1), (-1e200, 1e200), (sp.pi, 4)])
def test_hostile_windows_are_refused_before_any_search(bounds):
    with pytest.raises(symstab.InputError):
        symstab.region("s + 1 + b exp(-s)", "s", "b", bounds=bounds)


def test_holds_refuses_what_is_not_a_number():
    r = symstab.region("s + 1 + b exp(-s)", "s", "b", bounds=(-5, 5))
    for bad in (float("nan"), float("inf"), "x", [1]):
        with pytest.raises(symstab.InputError):
            r.holds(bad)
    d = symstab.delay_independent("s + a + exp(-s tau)", "s")
    with pytest.raises(symstab.InputError, match="finite"):
        d.holds({"a": float("nan")})


@pytest.mark.parametrize("bounds", [((0, 1), (0, 1e300)), ((-1e300, 1), (0, 1))])
def test_huge_gain_delay_boxes_are_refused(bounds):
    with pytest.raises(symstab.InputError, match="copies"):
        symstab.region("s + 1 + K exp(-s tau)", "s", ("K", "tau"), bounds=bounds)
    with pytest.raises(symstab.InputError):
        symstab.region("s + a + b exp(-s)", "s", ("a", "b"),
                       bounds=((-1e300, 1e300), (0, 1)))


def test_a_window_ending_at_the_zero_crossing_counts_its_open_interval():
    # f(0) = 1 + K vanishes at the window's end K = -1: the interval (-1, …) is counted at
    # an inner point (it was a count at K = -1 itself, a PrecisionError after 1024 bits)
    r = symstab.region("s + 1 + K exp(-s)", "s", "K", bounds=(-1, 5))
    assert [n for *_, n in r.intervals] == [0, 2] and r.stable[0][0] == -1.0
    assert [n for *_, n in symstab.region("s + 1 + K exp(-s)", "s", "K",
                                          bounds=(-5, -1)).intervals] == [1]
