"""Stability charts: serial, process pool and dask give the same grid; Mathieu oracle."""

from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from mathieu_oracle import stable

from symstab import Verdict, chart, monodromy
from symstab.errors import InputError, PrecisionError


def mathieu_radius(a: float, q: float) -> float:
    """Spectral radius of the undamped Mathieu monodromy matrix (module level: picklable)."""
    A = lambda t: np.array([[0.0, 1.0], [-(a - 2 * q * np.cos(2 * t)), 0.0]])  # noqa: E731
    return monodromy(A, T=np.pi).spectral_radius


def verdict_or_error(x: float, y: float):
    if abs(x - y) < 1e-9:
        raise PrecisionError("on the boundary")
    return Verdict.ASYMPTOTICALLY_STABLE if x < y else Verdict.UNSTABLE


P1, P2 = ("a", -2, 12, 15), ("q", 0.1, 6, 9)


def test_mathieu_chart_matches_hill_values():
    c = chart(mathieu_radius, P1, P2, progress=False, label="spectral radius")
    assert c.values.shape == (15, 9)
    for i, a in enumerate(c.x):
        for j, q in enumerate(c.y):
            inside, dist = stable(a, q)
            if dist > 0.05:
                assert (abs(c.values[i, j] - 1) < 1e-8) == inside, (a, q, c.values[i, j])


def test_process_pool_gives_the_same_chart():
    serial = chart(mathieu_radius, P1, P2, progress=False)
    with ProcessPoolExecutor(2) as pool:
        pooled = chart(mathieu_radius, P1, P2, executor=pool, progress=False)
    assert np.array_equal(serial.values, pooled.values)


def test_dask_local_cluster_gives_the_same_chart():
    distributed = pytest.importorskip("distributed")
    serial = chart(mathieu_radius, P1, P2, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        dasked = chart(mathieu_radius, P1, P2, executor=client.get_executor(), progress=False)
    assert np.allclose(serial.values, dasked.values, rtol=1e-12, atol=0)


def test_verdicts_undecided_cells_and_progress(capsys):
    c = chart(verdict_or_error, ("x", 0, 1, 3), ("y", 0, 1, 3), progress=True)
    assert c.verdicts.tolist() == [[-1, 0, 0], [2, -1, 0], [2, 2, -1]]
    assert c.undecided == 3
    assert int(c.stable.sum()) == 3
    err = capsys.readouterr().err
    assert "chart" in err and "3" in err  # tqdm's bar or the plain "chart: 3/3 rows"
    quiet = chart(verdict_or_error, ("x", 0, 1, 3), ("y", 0, 1, 3), progress=False)
    assert capsys.readouterr().err == ""
    assert np.array_equal(quiet.verdicts, c.verdicts)


def test_vectorized():
    c = chart(lambda X, Y: X + Y, ("x", [0, 1]), ("y", [0, 10, 20]), vectorized=True)
    assert c.values.tolist() == [[0, 10, 20], [1, 11, 21]]
    b = chart(lambda X, Y: X < Y, ("x", [0, 1]), ("y", [0.5]), vectorized=True)
    assert b.verdicts.tolist() == [[0], [2]]


def test_plot(tmp_path):
    pytest.importorskip("matplotlib")
    from symstab.render.plots import save

    c = chart(mathieu_radius, ("a", 0, 5, 6), ("q", 0.1, 3, 5), progress=False,
              label="spectral radius")
    save(c, tmp_path / "c.png")
    v = chart(verdict_or_error, ("x", 0, 1, 4), ("y", 0, 1, 4), progress=False)
    save(v, tmp_path / "v.png")
    assert (tmp_path / "c.png").stat().st_size > 1000


def test_bad_inputs():
    with pytest.raises(InputError, match="p1"):
        chart(mathieu_radius, ("a", 0, 1), P2)
    with pytest.raises(InputError, match="integer"):
        chart(mathieu_radius, ("a", 0, 1, 2.5), P2)
    with pytest.raises(InputError, match="numbers"):
        chart(mathieu_radius, ("a", "x", 1, 3), P2)
    with pytest.raises(InputError, match="callable"):
        chart(3, P1, P2)
    with pytest.raises(InputError, match="returned"):
        chart(lambda x, y: "yes", ("a", [0]), ("b", [0]), progress=False)


def test_plain_progress_line_without_tqdm(capsys, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "tqdm", None)  # import tqdm now raises ImportError
    chart(verdict_or_error, ("x", 0, 1, 4), ("y", 0, 1, 2), progress=True)
    err = capsys.readouterr().err
    assert "chart: 4/4 rows" in err and err.endswith("\n")


def test_batched_rows_match_pointwise_criteria():
    from symstab.periodic.charts import criterion

    f = criterion("s^2 + 0.1 s + a - 2 q cos(2t)", "a", "q", period="pi")
    qs = np.linspace(0, 8, 41)
    compared = 0
    for a in (-1.0, 0.7, 3.3, 9.0, 17.5):
        row = f.row(a, qs)
        for q, r in zip(qs, row, strict=True):
            try:
                single = f(a, float(q))
            except PrecisionError:
                assert isinstance(r, PrecisionError)
                continue
            assert not isinstance(r, PrecisionError)
            assert r.verdict is single.verdict
            tol = r.monodromy.error + single.monodromy.error
            assert abs(r.spectral_radius - single.spectral_radius) <= 10 * tol + 1e-12
            compared += 1
    assert compared > 150
    via_rows = chart(f, ("a", -1, 5, 4), ("q", 0, 4, 9), progress=False)
    pointwise = chart(lambda a, q: f(a, q), ("a", -1, 5, 4), ("q", 0, 4, 9), progress=False)
    assert np.array_equal(via_rows.verdicts, pointwise.verdicts)
    assert np.allclose(via_rows.values, pointwise.values, rtol=1e-9, equal_nan=True)


def _legend_labels(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_chart_figure_draws_the_classes_that_occur_and_the_transition_curves():
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from symstab.periodic.charts import criterion

    # damped Mathieu: asymptotically stable and unstable only; the curves are ρ = 1
    f = criterion("s^2 + 0.2 s + a - 2 q cos(2t)", "a", "q", period="pi")
    c = chart(f, ("a", -1, 6, 29), ("q", 0, 4, 17), progress=False)
    ax = c.plot()
    labels = _legend_labels(ax)
    assert "marginally stable" not in labels
    assert {"asymptotically stable", "unstable"} <= set(labels)
    assert any("rho = 1" in t for t in labels)
    from matplotlib.contour import ContourSet

    sets = [cs for cs in ax.collections if isinstance(cs, ContourSet)]
    assert any(cs.filled for cs in sets)  # the regions
    curve = [cs for cs in sets if not cs.filled]
    assert len(curve) == 1 and list(curve[0].levels) == [0.0]  # log ρ = 0
    # the drawn transition curve lies where ρ = 1 is crossed: between a stable and an
    # unstable grid point of the cell it passes through
    pts = np.vstack([seg for seg in curve[0].allsegs[0] if len(seg)])
    for a, q in pts:
        i = min(np.searchsorted(c.x, a, side="right") - 1, len(c.x) - 2)
        j = min(np.searchsorted(c.y, q, side="right") - 1, len(c.y) - 2)
        corners = {int(c.verdicts[i + di, j + dj]) for di in (0, 1) for dj in (0, 1)}
        assert {0, 2} <= corners, (a, q, corners)
    plt.close("all")
    # one class only: no curve, the legend says only that class
    v = chart(lambda x, y: Verdict.UNSTABLE, ("x", 0, 1, 3), ("y", 0, 1, 3), progress=False)
    ax = v.plot()
    assert _legend_labels(ax) == ["unstable"]
    plt.close("all")
    # undecided points are marked and counted, never given a class's colour
    u = chart(verdict_or_error, ("x", 0, 1, 4), ("y", 0, 1, 4), progress=False)
    ax = u.plot()
    assert "undecided (4 points)" in _legend_labels(ax)
    assert "marginally stable" not in _legend_labels(ax)
    plt.close("all")
