"""Root locus events, exact: axis-crossing gains are the end points of region() in K,
breakaway points are exact roots of N'D − ND'."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab

s = sp.Symbol("s")


def ends(S) -> set:
    out = set()
    for part in (S.args if isinstance(S, sp.Union) else [S]):
        if isinstance(part, sp.Interval):
            out |= {e for e in (part.start, part.end) if e.is_finite}
    return out


@pytest.mark.parametrize("loop", ["1/(s (s + 1) (s + 2))", "(s + 3)/(s (s + 1) (s^2 + 4 s + 8))",
                                  "(s + 1)/(s^2 (s + 4))", "1/((s + 1)^4)"])
def test_crossing_gains_are_the_region_ends(loop):
    r = symstab.root_locus(loop)
    gains = [float(k) for k, _ in r.crossings]
    for e in ends(r.stable):
        assert min(abs(float(e) - g) for g in gains) < 1e-12, (e, gains)


def test_breakaways_are_exact_roots():
    r = symstab.root_locus("1/(s (s + 1) (s + 2))")
    N, D = sp.Integer(1), s * (s + 1) * (s + 2)
    for s0, k in r.breakaways:
        assert sp.simplify((sp.diff(N, s) * D - N * sp.diff(D, s)).subs(s, s0)) == 0
        assert sp.simplify(k + D.subs(s, s0) / N) == 0
    assert r.centroid == -1 and len(r.angles) == 3


@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(0, 6), min_size=3, max_size=5), st.integers(1, 5))
def test_random_loops(den_tail, z):
    den = sp.Poly([1] + den_tail, s)
    loop = (s + z) / den.as_expr()
    try:
        r = symstab.root_locus(loop, "s")
    except symstab.SymstabError:
        return
    gains = [float(k) for k, _ in r.crossings]
    for e in ends(r.stable):
        assert gains and min(abs(float(e) - g) for g in gains) < 1e-9


def test_output_and_refusals(tmp_path):
    r = symstab.root_locus("(s + 3)/(s (s + 1) (s^2 + 4 s + 8))")
    text = str(r)
    assert "CRootOf" not in text and "stable for K" in text
    assert r"\toprule" in r.to_latex()
    ax = r.plot()
    ax.figure.savefig(tmp_path / "rl.png")
    with pytest.raises(symstab.InputError, match="no delay"):
        symstab.root_locus("exp(-s)/(s + 1)")


def test_real_axis_branches_reach_their_zeros_and_breakaways_are_in_the_legend():
    matplotlib = pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    r = symstab.root_locus("(s + 3)/(s (s - 1) (s + 6))")
    last = r.samples["roots"][-1]
    assert np.nanmin(np.abs(last + 3)) < 1e-3  # the −6 → −3 branch ends at the zero
    ax = r.plot(ax=Figure().add_subplot())
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("breakaway" in t for t in labels)
    y0, y1 = ax.get_ylim()
    assert y0 == pytest.approx(-y1)  # the view holds both crossings ±3
    assert matplotlib is not None


def test_batched_branches_are_numpy_roots_at_every_gain():
    """The branches come from one stacked companion eigenvalue call: at every grid gain
    the same root set as numpy.roots of D + K N (to rounding), a degree drop skipped."""
    import numpy as np

    from symstab.design.locus import _branches

    num, den = [1, 3, 2], [1, 4, 7, 8, 2]
    out = _branches(num, den, 100.0, 60)
    for k, roots in zip(out["K"], out["roots"], strict=True):
        want = np.sort_complex(np.roots(np.polyadd(den, k * np.array(num, float))))
        assert np.allclose(np.sort_complex(roots), want, atol=1e-8 * max(1.0, k))
    drop = _branches([-1, 0], [1, 1], 1.0, 50)  # (1 − K) s + 1: the degree drops at K = 1
    assert drop["K"][-1] == 1.0 and np.isnan(drop["roots"][-1]).all()
    assert np.isfinite(drop["roots"][:-1]).all()
