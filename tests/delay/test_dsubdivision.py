"""The D-subdivision of two gains of a delay equation: Hayes' plane, the delayed
oscillator's straight lines (Stépán's chart), counts against the spectral collocation
oracle, the executor, refusals."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import sympy as sp

import symstab
from symstab.numeric.spectral import spectral_roots


def _hayes_stable(a: float, b: float) -> bool | None:
    """Hayes (1950) for λ + a + b e^{−λ}: a > −1, a + b > 0, b < √(a² + ω²) with ω ∈ (0, π)
    the root of ω = −a tan ω; None within 0.05 of the boundary."""
    from scipy.optimize import brentq

    if a <= -1 or a + b <= 0:
        return None if abs(a + 1) < 0.05 or abs(a + b) < 0.05 else False
    if a == 0:
        w = np.pi / 2
    else:
        w = brentq(lambda w: w * np.cos(w) + a * np.sin(w), 1e-9 if a < 0 else np.pi / 2,
                   np.pi - 1e-12)
    bound = np.hypot(a, w)
    return None if abs(b - bound) < 0.05 else bool(b < bound)


def test_hayes_plane():
    pytest.importorskip("scipy")
    r = symstab.region("s + a + b exp(-s)", "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
                       resolution=200)
    assert sorted(c.right for c in r.cells) == [0, 1, 2]
    assert r.lines[0].omega == 0 and (r.lines[0].alpha, r.lines[0].beta) == (1.0, 1.0)
    rng = np.random.default_rng(1)
    checked = 0
    for a, b in rng.uniform(-3, 3, size=(200, 2)):
        expected = _hayes_stable(float(a), float(b))
        got = r.right_at(a, b)
        if expected is None or got is None:
            continue
        assert (got == 0) == expected, (a, b, got)
        checked += 1
    assert checked > 150


def test_the_delayed_oscillator_has_straight_lines_at_k_pi():
    # λ² + a + b e^{−λ}: at ω = kπ the whole line a + (−1)^k b = (kπ)² crosses
    r = symstab.region("s^2 + a + b exp(-s)", "s", ("a", "b"), bounds=((-5, 40), (-20, 20)))
    singular = [ln for ln in r.lines if ln.omega > 0]
    assert [round(ln.omega / np.pi, 9) for ln in singular][:4] == [1, 2, 3, 4]
    for k, ln in enumerate(singular, start=1):
        assert abs(ln.alpha - 1) < 1e-12 and abs(ln.beta - (-1) ** k) < 1e-12
        assert abs(ln.gamma + (k * np.pi) ** 2) < 1e-9
    # the two stable triangles of the chart (Stépán 1989, Fig. 2.5)
    assert r.right_at(5, -2) == 0 and r.right_at(25, 5) == 0 and r.right_at(25, -5) == 2


def _oracle(text: str, a: float, b: float) -> int:
    s = sp.Symbol("s")
    q = symstab.as_quasi_polynomial(text, "s", at={"a": sp.Rational(a), "b": sp.Rational(b)})
    terms = [(float(t), [float(c) for c in cs]) for t, cs in q.terms]
    del s
    return int(np.sum(spectral_roots(terms, 60).real > 1e-7))


@pytest.mark.parametrize("text", ["s^2 + a s + 1 + b exp(-s)",
                                  "s^2 + 0.3 s + a + b s exp(-2 s)",
                                  "s^3 + 2 s^2 + a s + 1 + b exp(-s/2) + 0.2 exp(-3 s)"])
def test_cells_agree_with_the_spectral_roots(text):
    r = symstab.region(text, "s", ("a", "b"), bounds=((-4, 4), (-4, 4)), resolution=150)
    for cell in r.cells:
        x, y = (float(v) for v in cell.sample)
        assert _oracle(text, x, y) == cell.right, (text, cell)


def test_an_executor_gives_the_same_cells():
    text = "s^2 + a s + 1 + b exp(-s)"
    plain = symstab.region(text, "s", ("a", "b"), bounds=((-4, 4), (-4, 4)), resolution=100)
    with ThreadPoolExecutor(2) as pool:
        pooled = symstab.region(text, "s", ("a", "b"), bounds=((-4, 4), (-4, 4)),
                                resolution=100, executor=pool)
    assert pooled.cells == plain.cells


@pytest.mark.slow
def test_a_process_pool_runs_the_cells():
    from concurrent.futures import ProcessPoolExecutor

    text = "s + a + b exp(-s)"
    plain = symstab.region(text, "s", ("a", "b"), bounds=((-3, 3), (-3, 3)), resolution=60)
    with ProcessPoolExecutor(2) as pool:
        pooled = symstab.region(text, "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
                                resolution=60, executor=pool)
    assert pooled.cells == plain.cells


def test_renderings():
    r = symstab.region("s + a + b exp(-s)", "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
                       resolution=60)
    text = str(r)
    assert "crossing line 1·a + 1·b + 0 = 0 (λ = 0 a root)" in text and "stable" in text
    assert "\\toprule" in r.to_latex()
    d = r.to_dict()
    assert d["type"] == "CoefficientRegion" and {c["right"] for c in d["cells"]} == {0, 1, 2}


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"param": ("a", "a")}, "different"),
    ({"param": ("a", "b"), "bounds": ((1, 0), (0, 1))}, "lo < hi"),
    ({"param": ("a", "b"), "resolution": 5}, "at least 20"),
    ({"param": ("a", "b"), "executor": 3}, "Executor"),
    ({"param": "a", "resolution": 50}, "two parameters"),
])
def test_refusals(kwargs, message):
    with pytest.raises(symstab.InputError, match=message):
        symstab.region("s + a + b exp(-s)", "s", **kwargs)


def test_one_combination_and_products_are_refused():
    with pytest.raises(symstab.InputError, match="one combination"):
        symstab.region("s + a + b + exp(-s)", "s", ("a", "b"))
    with pytest.raises(symstab.InputError, match="nonlinearly"):
        symstab.region("s + a b + exp(-s)", "s", ("a", "b"))
    with pytest.raises(symstab.InputError, match="exact"):
        symstab.region("s^2 + a s + b", "s", ("a", "b"), resolution=50)
