"""Two independent delays: crossing set, crossing curves and certified cells.

Oracles: a root exactly on the axis at points of the curves (Newton in mpmath), the
certified Mikhailov count at random points and on a chart() grid, the one-delay
switches along the edge τ2 = 0, and the symmetry of P1 = P2.
"""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.errors import InputError
from symstab.periodic.charts import criterion

F3 = "s^3 + 2 s^2 + 3 s + 1 + (0.5 s + 0.8) exp(-s tau1) + 0.7 exp(-s tau2)"
F2 = "s^2 + s + 2 + exp(-s tau1) + exp(-s tau2)"
s, t1, t2 = sp.symbols("s tau1 tau2")


@pytest.fixture(scope="module")
def sym():
    return symstab.delay_region(F2, bounds=((0, 6), (0, 6)), var="s", resolution=200)


def certified(f, x, y) -> int:
    return symstab.mikhailov(f, "s", at={"tau1": sp.Rational(x), "tau2": sp.Rational(y)}).right


def deep(r, x, y, margin=3) -> bool:
    """(x, y) lies at least ``margin`` pixels inside one cell."""
    (a, b), (c, d) = r.bounds
    hx, hy = (b - a) / r.resolution, (d - c) / r.resolution
    got = {r.right_at(x + i * hx, y + j * hy) for i in range(-margin, margin + 1)
           for j in range(-margin, margin + 1)}
    return len(got) == 1 and None not in got


def test_curves_pass_through_roots_on_the_axis(sym):
    f = sp.sympify("s**2 + s + 2 + exp(-s*tau1) + exp(-s*tau2)")
    fn = sp.lambdify((s, t1, t2), f, "mpmath")
    checked = 0
    for cu in sym.curves:
        ok = np.flatnonzero(np.isfinite(cu.tau1))
        for k in ok[:: max(1, len(ok) // 5)][:5]:
            w, x, y = float(cu.omega[k]), float(cu.tau1[k]), float(cu.tau2[k])
            with mpmath.workdps(30):
                assert abs(fn(1j * w, x, y)) < 1e-9
                z = mpmath.findroot(lambda lam, x=x, y=y: fn(lam, x, y), mpmath.mpc(0, w))
                assert abs(z.real) < 1e-10 and abs(z.imag - w) < 1e-8
            checked += 1
    assert checked >= 10


def test_rightmost_root_is_on_the_axis_on_the_stable_boundary(sym):
    """Where a curve bounds the stable cell, the verified rightmost root has Re λ = 0."""
    (a, b), _ = sym.bounds
    h = (b - a) / sym.resolution
    found = 0
    for cu in sym.curves:
        for k in np.flatnonzero(np.isfinite(cu.tau1))[::40]:
            x, y = float(cu.tau1[k]), float(cu.tau2[k])
            near = {sym.right_at(x + i * h * 3, y + j * h * 3) for i in (-1, 1) for j in (-1, 1)}
            if 0 not in near:
                continue
            f = sp.sympify("s**2 + s + 2 + exp(-s*tau1) + exp(-s*tau2)").subs(
                {t1: sp.Rational(x), t2: sp.Rational(y)})
            r = symstab.roots(f, "s", count=2, dps=30)
            assert r.verified and abs(float(r.spectral_abscissa)) < 1e-10
            found += 1
            if found >= 4:
                return
    assert found >= 2


def test_cells_agree_with_the_certified_count_at_random_points(sym):
    rng = np.random.default_rng(7)
    n = 0
    while n < 15:
        x, y = rng.uniform(0, 6, 2)
        if not deep(sym, x, y):
            continue
        q = Fraction(x).limit_denominator(1000), Fraction(y).limit_denominator(1000)
        assert certified(F2, *q) == sym.right_at(float(q[0]), float(q[1]))
        n += 1


def test_chart_of_the_certified_count_agrees_away_from_the_curves():
    r = symstab.delay_region(F3, bounds=((0, 10), (0, 10)), var="s", resolution=200)
    c = symstab.chart(criterion(F3, "tau1", "tau2", var="s"), ("tau1", 0.5, 9.5, 7),
                      ("tau2", 0.5, 9.5, 7), progress=False)
    compared = 0
    for i, x in enumerate(c.x):
        for j, y in enumerate(c.y):
            if deep(r, x, y):
                assert (c.verdicts[i, j] == 0) == (r.right_at(x, y) == 0)
                compared += 1
    assert compared >= 30
    assert {cell.right for cell in r.cells} == {0, 2}


def test_edge_tau2_zero_is_the_one_delay_problem():
    """At τ2 = 0 the equation is P0 + P2 + P1 e^{−λτ1}: its switches (one-delay code)
    give the counts along the bottom edge."""
    r = symstab.delay_region(F2, bounds=((0, 12), (0, 2)), var="s", resolution=300)
    one = symstab.delay_intervals("s^2 + s + 3 + exp(-s tau1)", "tau1", "s", tau_max=12)
    (_, _), (c, d) = r.bounds
    y = (d - c) / r.resolution / 2  # the first row of pixels
    for lo, hi, n in one.intervals:
        for x in np.linspace(lo, hi, 7)[1:-1]:
            got = r.right_at(x, y)
            if got is not None and abs(x - lo) > 0.1 and abs(x - hi) > 0.1:
                assert got == n


def test_symmetric_delays_give_a_symmetric_picture(sym):
    rng = np.random.default_rng(3)
    for _ in range(40):
        x, y = rng.uniform(0, 6, 2)
        if deep(sym, x, y) and deep(sym, y, x):
            assert sym.right_at(x, y) == sym.right_at(y, x)


def test_empty_crossing_set():
    r = symstab.delay_region("s + 2 + exp(-s tau1) + 0.5 exp(-s tau2)", bounds=((0, 5), (0, 5)))
    assert r.crossing_set == () and [c.right for c in r.cells] == [0]
    assert r.stable_area == pytest.approx(1.0)
    r = symstab.delay_region("s - 2 + exp(-s tau1) + 0.5 exp(-s tau2)", bounds=((0, 5), (0, 5)))
    assert [c.right for c in r.cells] == [1]


def test_text_latex_json_plot(sym, tmp_path):
    text = str(sym)
    assert "crossing set Ω: ω in [0, 1.73205080757]" in text and "stable" in text
    assert "ω^8 − 6ω^6 + 13ω^4 − 12ω^2" in text
    assert r"\begin{tabular}" in sym.to_latex()
    import json

    data = json.loads(json.dumps(sym.to_dict()))
    assert data["type"] == "DelayRegion" and {c["right"] for c in data["cells"]} == {0, 2, 4}
    ax = sym.plot(color="C3")
    assert ax.get_xlabel() == r"$\tau_{1}$"
    ax.figure.savefig(tmp_path / "r.png")
    assert (tmp_path / "r.png").stat().st_size > 5000


def test_cli(capsys, tmp_path):
    from symstab.cli import main

    png = tmp_path / "p.png"
    assert main(["delay", F2, "--var", "s", "--region", "tau1,tau2", "--bounds", "0,6,0,6",
                 "--plot", str(png)]) == 0
    assert "crossing curves" in capsys.readouterr().out and png.stat().st_size > 5000
    assert main(["delay", F2, "--var", "s", "--region", "tau1"]) == 2
    assert main(["delay", F2, "--var", "s", "--region", "tau1,tau2", "--bounds", "0,1"]) == 2


@pytest.mark.parametrize("call, match", [
    (lambda: symstab.delay_region("s + 1 + exp(-s tau1)"), "delays tau1"),
    (lambda: symstab.delay_region(F2, ("tau1", "tau1"), var="s"), "different"),
    (lambda: symstab.delay_region(F2, ("tau1", "tau3"), var="s"), "exactly one delay"),
    (lambda: symstab.delay_region(F2, bounds=((0, 1), (2, 1)), var="s"), "0 <= lo < hi"),
    (lambda: symstab.delay_region(F2, bounds=((-1, 1), (0, 1)), var="s"), "0 <= lo < hi"),
    (lambda: symstab.delay_region(F2, bounds="0,1", var="s"), "bounds are"),
    (lambda: symstab.delay_region(F2, resolution=5, var="s"), "at least 20"),
    (lambda: symstab.delay_region("s^2 + a s + 1 + exp(-s tau1) + exp(-s tau2)", var="s"),
     "numbers"),
])
def test_bad_input(call, match):
    with pytest.raises(InputError, match=match):
        call()


@pytest.mark.slow
@settings(max_examples=8, deadline=None)
@given(st.lists(st.integers(-2, 3), min_size=2, max_size=2),
       st.integers(1, 3), st.integers(-2, 2), st.integers(1, 3))
def test_random_two_delay_equations(p0, b1, c1, b2):
    f = f"s^3 + 3 s^2 + ({p0[0] + 4}) s + ({p0[1] + 2}) + ({b1}) exp(-s tau1) " \
        f"+ ({c1} s + {b2}) exp(-s tau2)"
    try:
        r = symstab.delay_region(f, bounds=((0, 8), (0, 8)), var="s", resolution=120)
    except symstab.SymstabError:
        return
    rng = np.random.default_rng(0)
    n = 0
    for _ in range(30):
        x, y = rng.uniform(0, 8, 2)
        if deep(r, x, y):
            q = Fraction(x).limit_denominator(100), Fraction(y).limit_denominator(100)
            assert certified(f, *q) == r.right_at(float(q[0]), float(q[1]))
            n += 1
        if n >= 4:
            break


def test_the_diagonal_is_the_paper_fig3_one_delay_equation():
    """τ1 = τ2 = τ turns the paper's two-delay split back into Fig. 3's equation."""
    from symstab.paper import FIG3, FIG3_TWO

    one = symstab.delay_intervals(FIG3, "tau", "lambda", tau_max=8)
    r = symstab.delay_region(FIG3_TWO, ("tau1", "tau2"), ((0, 8), (0, 8)), "lambda")
    for lo, hi, n in one.intervals:
        for x in np.linspace(lo + 0.05, hi - 0.05, 9):
            assert r.right_at(x, x) == n
