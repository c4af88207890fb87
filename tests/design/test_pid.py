"""Stabilising PID gains (the signature method, exact): random points inside every
polygon are stable by exact inertia and random points outside are not, for plants of
degree ≤ 5 with and without right-half-plane zeros; PI and PD intervals; the kp range
against an independent exact oracle (the two-parameter region of the closed loop)."""

import random
from fractions import Fraction as F

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.exact.cauchy import inertia_of_coefficients

s = sp.Symbol("s")

HDB = "(s^3 - 4 s^2 + s + 2)/(s^5 + 8 s^4 + 32 s^3 + 46 s^2 + 46 s + 17)"


def closed_loop_stable(num, den, kp, ki, kd, kind="PID") -> bool:
    N, D = sp.Poly(num, s), sp.Poly(den, s)
    if kind == "PD":
        delta = D * 1 + sp.Poly(kp + kd * s, s) * N
    else:
        delta = sp.Poly(s, s) * D + sp.Poly(kd * s**2 + kp * s + ki, s) * N
    full = max(D.degree() + (kind != "PD"), N.degree() + (2 if kind == "PID" else 1))
    if delta.degree() < full:
        return False
    inert, _ = inertia_of_coefficients(delta.all_coeffs())
    return not (inert.right or inert.imaginary)


def inside(poly, p) -> bool:
    v = poly.vertices
    return all((v[(i + 1) % len(v)][0] - v[i][0]) * (p[1] - v[i][1]) -
               (v[(i + 1) % len(v)][1] - v[i][1]) * (p[0] - v[i][0]) > 0
               for i in range(len(v)))


def check_slice(r, num, den, rng, points=120):
    (a, b), (c, d) = r.window
    for sl in r.slices:
        for poly in sl.polygons:  # interior points of every polygon: stable
            for _ in range(8):
                w = [rng.random() + 1e-3 for _ in poly.vertices]
                p = tuple(sum(F(wk).limit_denominator(1000) * v[j] for wk, v in
                              zip(w, poly.vertices, strict=True)) /
                          sum(F(wk).limit_denominator(1000) for wk in w) for j in (0, 1))
                assert closed_loop_stable(num, den, sl.kp, *p), (sl.kp, p)
        for _ in range(points):  # points of the window: stable iff in a polygon
            p = (a + (b - a) * F(rng.randint(1, 999), 1000),
                 c + (d - c) * F(rng.randint(1, 999), 1000))
            assert closed_loop_stable(num, den, sl.kp, *p) == \
                any(inside(q, p) for q in sl.polygons), (sl.kp, p)


@pytest.mark.parametrize("plant,kps", [
    (HDB, [-6, -1, 0, 1, 3]),                                # RHP zeros, degree 5
    ("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", [-2, -1, F(-1, 2)]),   # an RHP zero
    ("(s + 2)/(s^4 + 2 s^3 + 3 s^2 + s + 1)", [F(1, 2), 1, 2]),
    ("1/(s^2 - s + 1)", [2, 5]),                             # unstable plant
    ("(s^2 + 2 s + 3)/(s^3 + s^2 + 2 s + 1)", [1, 4]),        # relative degree 1
])
def test_polygons_against_exact_inertia(plant, kps):
    tf = symstab.as_transfer_function(plant, "s")
    num = sp.Poly(list(tf.num), s).as_expr()
    den = sp.Poly(list(tf.den), s).as_expr()
    r = symstab.pid_region(plant, kp=kps)
    assert len(r.slices) == len(kps)
    check_slice(r, num, den, random.Random(7))


@st.composite
def plants(draw):
    n = draw(st.integers(1, 4))
    m = draw(st.integers(0, n - 1))
    den = [1] + [draw(st.integers(-5, 9)) for _ in range(n)]
    num = [draw(st.integers(1, 4)) * draw(st.sampled_from([1, -1]))] + \
        [draw(st.integers(-4, 4)) for _ in range(m)]
    if num[-1] == 0:
        num[-1] = 1
    return num, den


@settings(max_examples=25, deadline=None)
@given(plants(), st.integers(-4, 4), st.integers(0, 10**6))
def test_random_plants(plant, kp, seed):
    num, den = plant
    N = sp.Poly(num, s)
    D = sp.Poly(den, s)
    if sp.gcd(N, D).degree() > 0:
        return
    r = symstab.pid_region((num, den), kp=kp, var="s")
    check_slice(r, N.as_expr(), D.as_expr(), random.Random(seed), points=40)


@pytest.mark.parametrize("kind", ["PI", "PD"])
def test_one_gain_intervals(kind):
    num, den = s**3 - 4 * s**2 + s + 2, s**5 + 8 * s**4 + 32 * s**3 + 46 * s**2 + 46 * s + 17
    r = symstab.pid_region(HDB, kp=[-3, 0, 2], kind=kind)
    (lo, hi), = r.window
    rng = random.Random(3)
    for sl in r.slices:
        for _ in range(150):
            t = lo + (hi - lo) * F(rng.randint(1, 9999), 10000)
            gains = (t, 0) if kind == "PI" else (0, t)
            assert closed_loop_stable(num, den, sl.kp, *gains, kind=kind) == \
                any(a < t < b for a, b, _, _ in sl.intervals), (sl.kp, t)


def test_pi_closed_form():
    # s(s^2 + 3s + 2) + (kp s + ki): s^3 + 3s^2 + (2 + kp)s + ki, stable iff 0 < ki < 3(2 + kp)
    r = symstab.pid_region("1/(s^2 + 3 s + 2)", kp=[0, 1, 4], kind="PI")
    for sl, top in zip(r.slices, [6, 9, 18], strict=True):
        (lo, hi, _, _), = sl.intervals
        assert (lo, hi) == (0, top)


def test_kp_range_exact_ends():
    r = symstab.pid_region(HDB, kp=0)
    (k,) = r.kp_range
    assert k.exact_lo and k.exact_hi
    assert k.lo == sp.Rational(-17, 2)  # the degree-0 end: −D(0)/N(0)
    assert abs(float(k.hi) - 4.2333660975) < 1e-9
    tf = symstab.as_transfer_function(HDB, "s")
    num = sp.Poly(list(tf.num), s).as_expr()
    den = sp.Poly(list(tf.den), s).as_expr()
    # just inside the ends some gains stabilise; just outside none (exact slices)
    eps = F(1, 10**6)
    for kp, expect in [(F(-17, 2) + eps, True), (F(-17, 2) - eps, False),
                       (F(sp.Rational(sp.N(k.hi, 30))) - eps, True),
                       (F(sp.Rational(sp.N(k.hi, 30))) + eps, False)]:
        sl = symstab.pid_region(HDB, kp=kp).slices[0]
        assert (not sl.empty) == expect, kp
        if expect:
            p = sl.polygons[0].sample
            assert closed_loop_stable(num, den, kp, *p)


def test_pi_kp_range_against_the_two_parameter_region():
    plant = "(s^2 - 2 s + 5)/(s^4 + s^3 + 3 s^2 + s + 1)"
    r = symstab.pid_region(plant, kp=0, kind="PI")
    (k,) = r.kp_range
    # the oracle: the exact (kp, ki) region of the closed loop, its stable cells' kp span
    reg = symstab.region("s*(s^4 + s^3 + 3*s^2 + s + 1) + (kp*s + ki)*(s^2 - 2*s + 5)", "s",
                         ["kp", "ki"], bounds=((-1, 1), (-1, 1)))
    spans = [c.k1 for c in reg.cells if c.stable]
    lo = min(float(a) for a, _ in spans)
    hi = max(float(b) for _, b in spans)
    assert k.lo == sp.Rational(-1, 5) and float(k.lo) == lo
    # the upper end is where two boundary points meet (δ with two axis pairs): exact
    assert k.exact_hi and sp.simplify(k.hi - (sp.sqrt(15) / 6 - sp.Rational(1, 2))) == 0
    assert abs(float(k.hi) - hi) < 1e-12


@pytest.mark.parametrize("plant", [HDB, "(s - 1)/(s^3 + 4 s^2 + 5 s + 2)",
                                   "(s^2 - 2 s + 5)/(s^4 + s^3 + 3 s^2 + s + 1)",
                                   "(s + 2)/(s^4 + 2 s^3 + 3 s^2 + s + 1)"])
@pytest.mark.parametrize("kind", ["PID", "PI", "PD"])
def test_kp_range_ends_by_exact_slices(plant, kind):
    """Every end is exact, and exact slices 1e-6 inside are non-empty, 1e-6 outside empty
    (the probing of the first version called the PI range of the second plant
    (−4.07, 2): the set starts at −18/5, where two boundary points meet)."""
    r = symstab.pid_region(plant, kp=0, kind=kind)
    eps = F(1, 10**6)
    for k in r.kp_range:
        assert k.exact_lo and k.exact_hi
        for end, inward in ((k.lo, 1), (k.hi, -1)):
            if end.is_infinite:
                continue
            x = F(sp.Rational(sp.N(end, 40)))
            inside = symstab.pid_region(plant, kp=x + inward * eps, kind=kind).slices[0]
            outside = symstab.pid_region(plant, kp=x - inward * eps, kind=kind).slices[0]
            assert not inside.empty, (end, "inside")
            if not any(float(j.lo) < float(x - inward * eps) < float(j.hi)
                       for j in r.kp_range):
                assert outside.empty, (end, "outside")


def test_pi_range_starts_where_two_points_meet():
    r = symstab.pid_region("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", kp=0, kind="PI")
    (k,) = r.kp_range
    assert (k.lo, k.hi) == (sp.Rational(-18, 5), 2)


def test_principal_subresultants():
    from symstab.exact.subresultants import psc

    f, g = [1, 3, 2], [1, 4, 3]          # (x+1)(x+2), (x+1)(x+3)
    assert psc(f, g, 0) == 0 and psc(f, g, 1) != 0
    x = sp.Symbol("x")
    assert psc([1, 0, -1], [1, 5], 0) == sp.resultant(x**2 - 1, x + 5, x)


def test_vertices_are_exact_line_intersections():
    r = symstab.pid_region(HDB, kp=1)
    sl = r.slices[0]
    (poly,) = sl.polygons
    for (i, j), v in zip(poly.vertex_lines, poly.vertices, strict=True):
        for k in (i, j):
            if k >= 0:  # on the boundary line k, to the lines' precision
                a, b, c = sl.lines[k].coeffs
                assert abs(a * v[0] + b * v[1] + c) < F(1, 2**80)
    # the ki = 0 edge: the ω = 0 line (δ(0) = ki N(0))
    assert sl.lines[0].omega == 0 and sl.lines[0].coeffs[1:] == (0, 0)
    # exact vertices: algebraic numbers, equal to the computed ones to their precision
    for (x, y), v in zip(r.exact_vertices(), poly.vertices, strict=True):
        assert abs(x.evalf(40) - sp.Rational(v[0])) < 1e-25
        assert abs(y.evalf(40) - sp.Rational(v[1])) < 1e-25
    assert symstab.pid_region("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", kp=-1).exact_vertices() \
        == [(0, -sp.sqrt(13)), (0, sp.sqrt(13)), (-3, -4)]


def test_text_latex_json_plot(tmp_path):
    r = symstab.pid_region(HDB, kp=[0, 1])
    text = str(r)
    assert "stable polygon" in text and "kp = 1" in text
    assert r.kp_range
    assert "kp range with stabilising gains: (-17/2, 4.23336609759)" in str(r)
    assert r"\toprule" in r.to_latex()
    doc = r.to_dict()
    assert doc["type"] == "PidRegion" and len(doc["slices"]) == 2
    import matplotlib

    matplotlib.use("Agg")
    ax = r.plot()
    assert hasattr(ax, "zaxis")  # two slices stack in 3-D
    ax = r.plot(slice=1)
    assert ax.get_xlabel() == "$k_i$"


def test_no_stabilising_gains():
    # an integrator-free plant with a zero at the origin: δ(0) = 0 for every gain
    r = symstab.pid_region("s/(s^2 + s + 1)", kp=1)
    assert r.slices[0].empty
    assert "no stabilising gains" in str(r) or "none stable" in str(r)


@pytest.mark.parametrize("plant,kw,match", [
    ("(s^2 + 1)/(s + 1)", {}, "proper"),
    ("1/(s + 1)", {"kind": "PIDF"}, "kind"),
    ("1/(s + 1)", {"bounds": {"ki": (1, 0), "kd": (0, 1)}}, "lo < hi"),
    ("1/(s + 1)", {"bounds": {"ki": (1, 1), "kd": (0, 1)}}, "lo < hi"),
    ("1/(s + 1)", {"bounds": {"kq": (0, 1)}}, "kq"),
    ("1/(s + 1)", {"bounds": {"ki": (0, 1)}}, "kd"),
    ("exp(-s)/(s + 1)", {}, "delay"),
    ("0/(s + 1)", {}, "constant|zero"),
    ("1/(s + 1)", {"kp": []}, "at least one"),
    ("1/(s + 1)", {"kp": "pi"}, "exact"),
])
def test_bad_input(plant, kw, match):
    with pytest.raises(symstab.InputError, match=match):
        symstab.pid_region(plant, **{"kp": 1, **kw})


@settings(max_examples=12, deadline=None)
@given(plants(), st.sampled_from(["PID", "PI", "PD"]))
def test_random_kp_ranges(plant, kind):
    """Random plants: every kp range end exact, the slice just inside non-empty and a kp
    between two ranges (or beyond the last) empty."""
    num, den = plant
    if sp.gcd(sp.Poly(num, s), sp.Poly(den, s)).degree() > 0:
        return
    r = symstab.pid_region((num, den), kp=0, var="s", kind=kind)
    ranges = r.kp_range
    eps = F(1, 10**5)
    for k in ranges:
        assert k.exact_lo and k.exact_hi
        lo = None if k.lo.is_infinite else F(sp.Rational(sp.N(k.lo, 40)))
        hi = None if k.hi.is_infinite else F(sp.Rational(sp.N(k.hi, 40)))
        if lo is not None and hi is not None and hi - lo < 4 * eps:
            continue
        for x in ([lo + eps] if lo is not None else []) + ([hi - eps] if hi is not None else []):
            assert not symstab.pid_region((num, den), kp=x, var="s",
                                          kind=kind).slices[0].empty, (k, x)
    for a, b in zip(ranges, ranges[1:], strict=False):
        gap = (float(a.hi) + float(b.lo)) / 2
        if float(b.lo) - float(a.hi) > 1e-3:
            x = F(gap).limit_denominator(10**6)
            assert symstab.pid_region((num, den), kp=x, var="s",
                                      kind=kind).slices[0].empty, (a, b, x)


DELAYED = [
    ("exp(-s)/(s^2 + 3 s + 2)", "1", "s^2 + 3*s + 2", 1, 1, {"ki": (-1, 3), "kd": (-2, 2)}),
    ("(1 - s) exp(-2 s)/(s^3 + 4 s^2 + 5 s + 2)", "1 - s", "s^3 + 4*s^2 + 5*s + 2", 2,
     F(1, 2), {"ki": (-1, 2), "kd": (-1, 1)}),
]


@pytest.mark.parametrize("plant,num,den,L,kp,bounds", DELAYED)
def test_delayed_plant_against_certified_counts(plant, num, den, L, kp, bounds):
    """With a delay: random points of the window are stable iff inside a polygon, by the
    certified Mikhailov count of the closed-loop quasi-polynomial (parsed afresh)."""
    r = symstab.pid_region(plant, kp=kp, bounds=bounds)
    sl = r.slices[0]
    assert sl.polygons and sl.lines[0].omega == 0
    (a, b), (c, d) = r.window
    rng = random.Random(11)
    for _ in range(25):
        p = (a + (b - a) * F(rng.randint(1, 99), 100), c + (d - c) * F(rng.randint(1, 99), 100))
        if p[0] == 0:  # on the line ki = 0: a root at s = 0
            continue
        f = f"s*({den}) + ({p[1]}*s^2 + {kp}*s + {p[0]})*({num})*exp(-{L}*s)"
        stable = symstab.mikhailov(f, "s").verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
        assert stable == any(inside(q, p) for q in sl.polygons), p
        assert r.stable_at(kp, *p) == stable


@pytest.mark.parametrize("kind,bounds", [("PI", {"ki": (-1, 3)}), ("PD", {"kd": (-3, 3)})])
def test_delayed_pi_pd(kind, bounds):
    plant, num, den, L = "exp(-s)/(s^2 + 3 s + 2)", "1", "s^2 + 3*s + 2", 1
    r = symstab.pid_region(plant, kp=1, bounds=bounds, kind=kind)
    (lo, hi), = r.window
    rng = random.Random(5)
    for _ in range(20):
        t = lo + (hi - lo) * F(rng.randint(1, 999), 1000)
        if t == 0 and kind == "PI":
            continue
        if kind == "PI":
            f = f"s*({den}) + (s + {t})*({num})*exp(-{L}*s)"
        else:
            f = f"{den} + (1 + {t}*s)*({num})*exp(-{L}*s)"
        stable = symstab.mikhailov(f, "s").verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
        assert stable == any(a < t < b for a, b, _, _ in r.slices[0].intervals), t


def test_delayed_plant_limits():
    with pytest.raises(symstab.InputError, match="window"):
        symstab.pid_region("exp(-s)/(s^2 + 3 s + 2)", kp=1)
    with pytest.raises(symstab.InputError, match="MAX_PID_LINES"):
        symstab.pid_region("exp(-s)/(s^2 + 3 s + 2)", kp=1,
                           bounds={"ki": (0, 1), "kd": (0, 10**50)})
    with pytest.raises(symstab.InputError, match="neutral"):
        symstab.pid_region("exp(-s)/(s + 2)", kp=1, bounds={"ki": (0, 1), "kd": (0, 1)})
    r = symstab.pid_region("exp(-s)/(s^2 + 3 s + 2)", kp=1, bounds={"ki": (0, 1),
                                                                     "kd": (0, 1)})
    with pytest.raises(symstab.InputError, match="kp range"):
        _ = r.kp_range
    assert "certified count" in str(r)


def test_probed_kp_range_when_elimination_is_out_of_reach(monkeypatch):
    """Past the elimination's degree the range is probed: the structural ends stay exact,
    an event end is a bracket flagged as such — and it holds the exact end."""
    import symstab.design.pid_range as pr

    plant = "(s - 1)/(s^3 + 4 s^2 + 5 s + 2)"
    exact = symstab.pid_region(plant, kp=0, kind="PI").kp_range
    monkeypatch.setattr(pr, "EVENTS_UP_TO", 0)
    probed = symstab.pid_region(plant, kp=0, kind="PI").kp_range
    (e,), (p,) = exact, probed
    assert p.exact_hi and p.hi == e.hi == 2
    assert not p.exact_lo and p.lo_bracket[0] <= F(-18, 5) <= p.lo_bracket[1]
    assert "[" in str(p)


def test_pid_slices_in_a_grid_of_panels():
    pytest.importorskip("matplotlib")
    r = symstab.pid_region("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", kp=[-1, 0, 0.5])
    fig = r.plot(layout="grid")
    panels = [a for a in fig.axes if a.get_title()]
    assert len(panels) == 3 and all("k_p" in a.get_title() for a in panels)
    assert all(a.get_legend() is None for a in fig.axes)  # one legend, the figure's
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "stable" in labels and not any(t.startswith(r"$\omega =") for t in labels)
    assert all(len(a.collections) + len(a.patches) > 0 for a in panels)  # polygons drawn


@settings(max_examples=25, deadline=None)
@given(plants(), st.sampled_from(["PID", "PI", "PD"]))
def test_critical_kp_values_against_the_numeric_critical_points(plant, kind):
    """The exact critical values (resultant + interval matching, no simplify) against an
    independent computation: -P/Z at mpmath's roots of W = P'Z - PZ' (ω > 0, Z ≠ 0),
    the values at ω = 0 and ω → ∞ added."""
    import mpmath

    from symstab.design.pid_range import critical_roots

    num, den = plant
    if sp.gcd(sp.Poly(num, s), sp.Poly(den, s)).degree() > 0:
        return
    data = symstab.pid_region((num, den), kp=0, var="s", kind=kind)._data
    got = [float(r.value) for r in critical_roots(data)]
    assert got == sorted(got) and len(set(got)) == len(got)
    P, Z = data.Z0[data.fixed], data.Z1[data.fixed]
    if Z.is_zero:
        return
    g = sp.gcd(P, Z)
    P, Z = sp.quo(P, g), sp.quo(Z, g)
    W = P.diff(data.w) * Z - P * Z.diff(data.w)
    want = []
    if W.degree() > 0:
        with mpmath.workdps(60):
            for w in mpmath.polyroots([mpmath.mpf(sp.Rational(c)) for c in W.all_coeffs()],
                                      maxsteps=400, extraprec=400):
                if abs(mpmath.im(w)) < 1e-40 and mpmath.re(w) > 1e-40:
                    z = mpmath.polyval([mpmath.mpf(sp.Rational(c)) for c in Z.all_coeffs()],
                                       mpmath.re(w))
                    if abs(z) > 1e-30:
                        p = mpmath.polyval([mpmath.mpf(sp.Rational(c))
                                            for c in P.all_coeffs()], mpmath.re(w))
                        want.append(float(-p / z))
    for v in want:  # every numeric critical value is among the exact ones
        assert min(abs(v - x) for x in got) <= 1e-9 * max(1.0, abs(v)), (v, got)


def test_degree_eight_kp_range_agrees_with_the_probed_brackets(monkeypatch):
    """The elimination path at closed-loop degree 9 (plant degree 8) against the probes
    and bisection it replaces: the same intervals, each exact end inside the bracket."""
    import symstab.design.pid_range as pr

    den = sp.expand(sp.prod([s + k for k in range(1, 9)]))
    plant = f"(s^2 - 2 s + 5)/({den})"
    exact = symstab.pid_region(plant, kp=1).kp_range
    monkeypatch.setattr(pr, "EVENTS_UP_TO", 0)
    probed = symstab.pid_region(plant, kp=1).kp_range
    assert len(exact) == len(probed) == 1
    (e,), (p,) = exact, probed
    assert e.lo == -8064 and p.lo == e.lo
    if p.exact_hi:  # a structural critical value: exact on both paths, the same number
        assert p.hi == e.hi
    else:
        assert p.hi_bracket[0] <= float(e.hi) <= p.hi_bracket[1]
