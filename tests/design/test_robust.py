"""Kharitonov's theorem: exact vertex verdicts against random members of the box, a
closed form for cubics, and the theorem's premise refused when it fails."""

import random

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.cauchy import inertia_of_coefficients


def stable(coeffs) -> bool:
    inert, _ = inertia_of_coefficients([sp.Rational(c) for c in coeffs])
    return inert.left == len(coeffs) - 1


@st.composite
def boxes(draw):
    n = draw(st.integers(1, 8))
    out = [(1, draw(st.integers(1, 3)))]
    for _ in range(n):
        lo = draw(st.integers(1, 12))
        out.append((lo, lo + draw(st.integers(0, 4))))
    return [(sp.Rational(a, 2), sp.Rational(b, 2)) for a, b in out]


@settings(max_examples=60, deadline=None)
@given(boxes(), st.integers(0, 10**6))
def test_random_interval_polynomials(box, seed):
    r = symstab.robust(box)
    if r.robust:
        rng = random.Random(seed)
        for _ in range(200):
            member = [sp.Rational(rng.randint(0, 64), 64) * (hi - lo) + lo for lo, hi in box]
            assert stable(member), member
    else:
        m = r.member.coeffs
        assert all(lo <= c <= hi for c, (lo, hi) in zip(m, box, strict=True))
        assert not stable(m) and (r.member_inertia.right or r.member_inertia.imaginary)


@pytest.mark.parametrize("a2, a1, a0", [((2, 3), (2, 3), (1, 2)), ((2, 3), (2, 3), (1, 5)),
                                        ((1, 4), (3, 5), (2, 3)), ((1, 4), (1, 5), (2, 3)),
                                        ((2, 2), (2, 2), (4, 4))])
def test_cubic_closed_form(a2, a1, a0):
    """s³ + a2 s² + a1 s + a0 with positive intervals: every member is stable iff the
    worst case of the Hurwitz condition a2·a1 > a0 holds, min a2 · min a1 > max a0."""
    r = symstab.robust("s^3 + a2 s^2 + a1 s + a0", {"a2": a2, "a1": a1, "a0": a0}, "s")
    assert r.robust == (a2[0] * a1[0] > a0[1])


def test_output_and_premise():
    r = symstab.robust([(1, 1), (2, 3), (2, 3), (1, 5)])
    assert "NOT ROBUSTLY STABLE" in str(r) and r"\toprule" in r.to_latex()
    assert r.to_dict()["robust"] is False and "never 0" in r.premise
    with pytest.raises(symstab.InputError, match="contains 0"):
        symstab.robust([(-1, 1), (1, 2), (1, 2)])
    shared = symstab.robust("s^2 + a s + a", {"a": (1, 2)}, "s")  # affine: edge theorem
    assert isinstance(shared, symstab.RobustEdges) and shared.robust
    with pytest.raises(symstab.InputError, match="no interval"):
        symstab.robust("s^2 + a s + b", {"a": (1, 2)}, "s")
    with pytest.raises(symstab.InputError, match="lo > hi"):
        symstab.robust([(1, 1), (3, 2), (1, 2)])


@pytest.mark.parametrize("f, box", [
    ("s^3 + (2 + q) s^2 + (1 + q + r) s + r", {"q": (0, 1), "r": (1, 2)}),
    ("s^3 + (1 + q) s^2 + (1 + r) s + 3 r", {"q": (0, 1), "r": (1, 2)}),
    ("s^4 + (3 + q) s^3 + (4 + r) s^2 + (2 + q) s + 1 + r", {"q": (0, 2), "r": (0, 1)}),
    ("s^2 + (q - r) s + 1 + q", {"q": (0, 1), "r": (0, 1)}),
])
def test_edge_theorem_against_a_grid_of_exact_verdicts(f, box):
    r = symstab.robust(f, box, "s")
    grid = []
    (q0, q1), (r0, r1) = box["q"], box["r"]
    for i in range(11):
        for j in range(11):
            q = sp.Rational(q0) + (sp.Rational(q1) - q0) * sp.Rational(i, 10)
            rr = sp.Rational(r0) + (sp.Rational(r1) - r0) * sp.Rational(j, 10)
            grid.append(symstab.stability(f, "s", at={"q": q, "r": rr})
                        is symstab.Verdict.ASYMPTOTICALLY_STABLE)
    if r.robust:
        assert all(grid)
    else:
        assert not stable(r.member.coeffs)
        q, rr = r.point[sp.Symbol("q")], r.point[sp.Symbol("r")]
        assert q0 <= q <= q1 and r0 <= rr <= r1
    # the independent exact check: zero exclusion along ω (and a stable centre)
    z = r.zero_exclusion()
    assert (z.excluded and z.centre_stable) == r.robust, str(z)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(-3, 6), min_size=6, max_size=6), st.integers(0, 3),
       st.integers(1, 3))
def test_zero_exclusion_agrees_with_the_edge_theorem(c, q1, r1):
    """Random affine cubics in (q, r): the exact edge verdict and the exact zero-exclusion
    sweep (plus a stable centre) agree, unless the sweep stops at a value set touching 0
    (a boundary case, where it must have found the family not robust)."""
    f = (f"s^3 + ({c[0] + 4} + q) s^2 + ({c[1] + 4} + {c[2]} q + r) s + "
         f"{c[3] + 4} + {c[4]} q + {c[5]} r")
    try:
        r = symstab.robust(f, {"q": (0, q1), "r": (0, r1)}, "s")
    except symstab.InputError:
        return
    z = r.zero_exclusion()
    if r.robust:
        assert z.excluded and z.centre_stable
    else:
        assert not (z.excluded and z.centre_stable)


def test_edge_theorem_refuses_multilinear_families():
    with pytest.raises(symstab.InputError, match="multilinear"):
        symstab.robust("s^2 + q r s + 1 + q", {"q": (0, 1), "r": (0, 1)}, "s")


@st.composite
def complex_boxes(draw):
    n = draw(st.integers(1, 5))
    out = [((2, 2 + draw(st.integers(0, 2))), (0, draw(st.integers(0, 1))))]
    for _ in range(n):
        lo = draw(st.integers(1, 12))
        blo = draw(st.integers(-3, 3))
        out.append(((lo, lo + draw(st.integers(0, 3))), (blo, blo + draw(st.integers(0, 2)))))
    return [((sp.Rational(a, 2), sp.Rational(b, 2)), (sp.Rational(c, 2), sp.Rational(d, 2)))
            for (a, b), (c, d) in out]


def complex_stable(coeffs) -> bool:
    from symstab.exact.cauchy import complex_inertia

    inert = complex_inertia(coeffs)
    return inert.left == len(coeffs) - 1


@settings(max_examples=40, deadline=None)
@given(complex_boxes(), st.integers(0, 10**6))
def test_complex_interval_polynomials(box, seed):
    """The eight polynomials: when robust, random members (exact, complex) are stable;
    when not, the reported member is exactly not stable and belongs to the box."""
    r = symstab.robust(box)
    assert len(r.kharitonov) == 8 and r.names[0] == "K1+"
    rng = random.Random(seed)
    if r.robust:
        for _ in range(60):
            member = [(sp.Rational(rng.randint(0, 16), 16) * (ah - al) + al) +
                      sp.I * (sp.Rational(rng.randint(0, 16), 16) * (bh - bl) + bl)
                      for (al, ah), (bl, bh) in box]
            assert complex_stable(member), member
    else:
        m = r.member.coeffs
        assert not complex_stable(m)
        for c, ((al, ah), (bl, bh)) in zip(m, box, strict=True):
            assert al <= sp.re(c) <= ah and bl <= sp.im(c) <= bh


def test_complex_family_with_real_box_agrees_with_the_four_polynomials():
    box = [(1, 1), (2, 3), (2, 3), (1, 5)]
    real = symstab.robust(box)
    cplx = symstab.robust([((lo, hi), (0, 0)) for lo, hi in box])
    assert real.robust == cplx.robust is False
    assert {p.coeffs for p in real.kharitonov} == {p.coeffs for p in cplx.kharitonov}


def test_complex_box_found_unstable_by_a_corner():
    # s^2 + s + (1 + iγ): roots (−1 ± sqrt(−3 − 4iγ))/2, stable iff Re sqrt(−3 − 4iγ) < 1,
    # i.e. sqrt(9 + 16γ²) − 3 < 2: |γ| < 1.  The box decides at the boundary exactly.
    g = sp.Rational(99, 100)
    assert symstab.robust([(1, 1), (1, 1), ((1, 1), (-g, g))]).robust
    edge = symstab.robust([(1, 1), (1, 1), ((1, 1), (-1, 1))])
    assert not edge.robust and edge.member_inertia.imaginary == 1
    assert complex_stable([1, 1, 1 + sp.I / 2]) and not complex_stable([1, 1, 1 + 3 * sp.I])
    r = symstab.robust([(1, 1), (1, 1), ((1, 1), (-3, 3))])
    assert not r.robust and not complex_stable(r.member.coeffs)
    assert "K1+" in str(r) and r"K_{1}^{+}" in r.to_latex()


def test_complex_leading_rectangle_with_zero_is_refused():
    with pytest.raises(symstab.InputError, match="rectangle contains 0"):
        symstab.robust([((-1, 1), (-1, 1)), (1, 2)])


def _contains_origin(poly) -> bool:
    n = len(poly)
    crosses = [(poly[(i + 1) % n] - poly[i]).real * (-poly[i].imag) -
               (poly[(i + 1) % n] - poly[i]).imag * (-poly[i].real) for i in range(n)]
    return all(c > 0 for c in crosses)


def test_value_sets_and_zero_exclusion(tmp_path):
    import numpy as np

    good = symstab.robust("s^3 + (2 + q) s^2 + (1 + q + r) s + r", {"q": (0, 1), "r": (1, 2)},
                          "s")
    bad = symstab.robust("s^3 + (1 + q) s^2 + (1 + r) s + 3 r", {"q": (0, 1), "r": (1, 2)},
                         "s")
    omegas = np.linspace(0.01, 4, 400)
    assert not any(_contains_origin(v) for v in good.value_sets(omegas))
    assert any(_contains_origin(v) for v in bad.value_sets(omegas))
    # the destabilising point's polynomial has an axis root where its value set holds 0
    import matplotlib

    matplotlib.use("Agg")
    ax = bad.plot()
    assert "NOT robustly stable" in ax.get_title()


@pytest.mark.parametrize("args,match", [
    (("s^2 + a s + 1", {"a": (1, 2), "b": (0, 1)}, "s"), "b not in the polynomial"),
    (("s^3 + (1 + q) s^2 + q s + 1", {"q": (0, 1), "z": (0, 1)}, "s"), "z not in"),
    (("s^2 + a s + 1", {"a": ()}, "s"), "pair"),
    (([(1, 1), ()],), "pair"),
    (([],), "sequence of coefficient intervals"),
    (("s^2 + a s + 1", {"a": (2, 1)}, "s"), "lo > hi"),
])
def test_bad_boxes(args, match):
    with pytest.raises(symstab.InputError, match=match):
        symstab.robust(*args)


def test_one_derivation_gives_the_textbook_kharitonov_patterns():
    """The four real vertex polynomials come from the complex derivation (no imaginary
    parts); they are the textbook patterns lluu, uull, luul, ullu (lowest degree first)."""
    import random

    import sympy as sp

    from symstab.design.robust import complex_kharitonov_polynomials, kharitonov_polynomials

    patterns = {"K1": "lluu", "K2": "uull", "K3": "luul", "K4": "ullu"}
    rng = random.Random(4)
    for _ in range(40):
        n = rng.randint(0, 9)
        bounds = []
        for _ in range(n + 1):
            lo = sp.Rational(rng.randint(-6, 6), rng.randint(1, 3))
            bounds.append((lo, lo + rng.randint(0, 4)))
        got = kharitonov_polynomials(bounds)
        low_first = list(reversed(bounds))
        for name, pattern in patterns.items():
            want = [lo if pattern[k % 4] == "l" else hi for k, (lo, hi) in
                    enumerate(low_first)]
            assert got[name] == list(reversed(want)), (bounds, name)
        # and the ω ≤ 0 corners of a real family are the same four polynomials
        both = complex_kharitonov_polynomials([(b, (0, 0)) for b in bounds])
        assert {tuple(v) for k, v in both.items() if k.endswith("-")} == \
            {tuple(v) for v in got.values()}
