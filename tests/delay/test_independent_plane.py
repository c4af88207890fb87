"""Stability for every delay in two parameters: the exact cells of IndependentPlane
against the closed form of x' = −a x − b x(t − τ), a numeric oracle (roots of P + Q and
of F), the one-parameter sets, and the explicit conditions where they exist."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

import symstab
from symstab.cli import main
from symstab.delay.independent import IndependentPlane, delay_independent


def hale(a: float, b: float) -> bool:
    """λ + a + b e^{−λτ} is stable for every τ ≥ 0 iff |b| < a or a = b > 0."""
    return abs(b) < a or (a == b and a > 0)


def test_the_plane_of_the_scalar_equation_against_the_closed_form():
    r = delay_independent("s + a + b exp(-s tau)", "s", param=("a", "b"),
                          bounds=((-2, 2), (-2, 2)))
    plane = r.plane
    assert isinstance(plane, IndependentPlane)
    stable = [c for c in plane.cells if c.stable]
    assert len(stable) == 1 and stable[0].sample == (1, 0)
    rng = np.random.default_rng(5)
    for a, b in rng.uniform(-2, 2, (300, 2)):
        a, b = Fraction(a).limit_denominator(1000), Fraction(b).limit_denominator(1000)
        cell = plane.cell_at(a, b)
        if cell is not None:
            assert cell.stable is hale(a, b), (a, b)
        assert plane.stable_at(a, b) is hale(a, b), (a, b)
    # on the curves, exactly: a = b > 0 stable (F = y), a = −b not (a root at 0)
    assert plane.stable_at(1, 1) and plane.stable_at("1/3", "1/3")
    assert not plane.stable_at(1, -1) and not plane.stable_at(0, 0)
    assert plane.cell_at(1, 1) is None


def _numeric(P, Q, F, a, b) -> tuple[bool, float]:
    """(i) and (ii) in floats at (a, b), and how far from a decision it is."""
    s, y = sp.symbols("s y")
    at = {sp.Symbol("a"): a, sp.Symbol("b"): b}
    pq = np.array([float(c) for c in sp.Poly((P + Q).xreplace(at), s).all_coeffs()])
    roots = np.roots(pq)
    f = np.array([float(c) for c in sp.Poly(F.xreplace(at), y).all_coeffs()])
    fr = np.roots(f)
    positive = fr[(np.abs(fr.imag) < 1e-9) & (fr.real > 0)]
    gap = min(float(np.min(np.abs(roots.real))), float(np.min(np.abs(fr))),
              float(np.min(np.abs(fr.imag[fr.real > 0]), initial=1.0)))
    return bool(np.all(roots.real < 0) and f[0] > 0 and len(positive) == 0), gap


@pytest.mark.slow
def test_a_fourth_degree_condition_against_a_numeric_oracle():
    """deg_y F = 4, where no explicit formula is given: every cell and random points
    against the roots of P + Q and of F in floats, away from the curves."""
    text = "s^4 + a s^3 + 3 s^2 + b s + 1 + 0.2 exp(-s tau)"
    r = delay_independent(text, "s", param=("a", "b"), bounds=((0, 4), (0, 4)))
    assert r.explicit is None and sp.Poly(r.F, sp.Symbol("y")).degree() == 4
    plane = r.plane
    assert any(c.stable for c in plane.cells) and not all(c.stable for c in plane.cells)
    for cell in plane.cells:
        want, gap = _numeric(r.P, r.Q, r.F, *cell.sample)
        if gap > 1e-6:
            assert cell.stable is want, cell
    rng = np.random.default_rng(11)
    checked = 0
    for a, b in rng.uniform(0, 4, (150, 2)):
        a, b = sp.Rational(round(a, 3)), sp.Rational(round(b, 3))
        want, gap = _numeric(r.P, r.Q, r.F, a, b)
        if gap < 1e-3:
            continue
        assert plane.stable_at(a, b) is want, (a, b)
        cell = plane.cell_at(a, b)
        assert cell is None or cell.stable is want
        checked += 1
    assert checked > 100
    # a slice at a = 2 is the exact one-parameter set in b
    line = delay_independent(text, "s", at={"a": 2}).region
    for b in np.linspace(0.01, 3.99, 60):
        b = sp.Rational(round(b, 4))
        assert plane.stable_at(2, b) is bool(line.contains(b)), b


def test_the_explicit_condition_agrees_with_every_cell():
    """deg_y F = 2: condition (ii) as inequalities, (i) as the Liénard–Chipart list —
    their truth at each cell's sample is the cell's answer."""
    r = delay_independent("s^2 + a s + b + 0.5 exp(-s tau)", "s", param=("a", "b"),
                          bounds=((-1, 3), (-1, 3)))
    a, b = sp.symbols("a b")
    assert r.explicit is not None
    for cell in r.plane.cells:
        at = {a: cell.sample[0], b: cell.sample[1]}
        hurwitz = all(bool(c.xreplace(at)) for c in r.hurwitz.inequalities)
        assert cell.stable is (hurwitz and bool(r.explicit.xreplace(at))), cell


def test_renderings_and_the_command_line(capsys, tmp_path):
    r = delay_independent("s + a + b exp(-s tau)", "s", param=("a", "b"),
                          bounds=((-2, 2), (-2, 2)))
    text = str(r)
    assert "exactly, in the plane" in text and "right at τ = 0" in text
    assert "F(0): a**2 - b**2 = 0" in text
    tex = r.to_latex()
    assert "(stable)" in tex and r"\tau" in tex
    d = r.to_dict()
    assert d["plane"]["type"] == "IndependentPlane" and len(d["plane"]["cells"]) == 6
    ax = r.plot()
    assert "every delay" in ax.get_title()
    png = tmp_path / "plane.png"
    assert main(["delay", "s + a + b exp(-s tau)", "--var", "s", "--independent",
                 "--param", "a,b", "--bounds=-2,2,-2,2", "--plot", str(png)]) == 0
    assert png.stat().st_size > 10_000
    assert "0 < a < 2   -a < b < a" in capsys.readouterr().out


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"param": ("a",)}, "one parameter or two"),
    ({"param": ("a", "a")}, "not two parameters"),
    ({"param": ("a", "c")}, "not two parameters"),
    ({"bounds": ((0, 1), (0, 1)), "param": "a"}, "box of the plane"),
    ({"param": ("a", "b"), "bounds": ((1, 0), (0, 1))}, "lo < hi"),
])
def test_refusals(kwargs, message):
    with pytest.raises(symstab.InputError, match=message):
        delay_independent("s + a + b exp(-s tau)", "s", **kwargs)


def test_three_parameters_need_values_for_one():
    with pytest.raises(symstab.InputError, match="give the others with at="):
        delay_independent("s^2 + a s + b + c exp(-s tau)", "s", param=("a", "b"))
    r = delay_independent("s^2 + a s + b + c exp(-s tau)", "s", param=("a", "b"),
                          at={"c": "1/2"}, bounds=((0, 2), (0, 2)))
    assert r.plane.stable_at(1, 1) is delay_independent(
        "s^2 + s + 1 + exp(-s tau)/2", "s").stable
