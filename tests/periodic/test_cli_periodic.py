"""The periodic-systems commands: floquet, margin, chart."""

import json

import pytest

from symstab.cli import main

DAMPED = "s^2 + 0.2 s + 2 - 0.4 cos(2t)"


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_floquet_text_json_latex(capsys):
    code, out, _ = run(capsys, "floquet", DAMPED, "--period", "pi")
    assert code == 0 and "verdict: asymptotically stable" in out and "2 of 2" in out
    code, out, _ = run(capsys, "floquet", DAMPED, "--period", "pi", "--json")
    data = json.loads(out)
    assert data["verdict"] == "asymptotically_stable" and data["winding"] == 2
    assert abs(data["spectral_radius"] - 0.7304026910) < 1e-9
    code, out, _ = run(capsys, "floquet", "0, 1; -(2 - 0.4 cos(2t)), -0.2", "--period", "pi",
                       "--latex")
    assert code == 0 and "\\toprule" in out and "asymptotically stable" in out


def test_floquet_methods_and_undamped(capsys):
    code, out, _ = run(capsys, "floquet", "s^2 + 2 - 0.4 cos(2t)", "--period", "pi",
                       "--method", "rk4")
    assert code == 0 and "marginally stable" in out
    code, out, _ = run(capsys, "floquet", DAMPED, "--period", "pi", "--dps", "20")
    assert code == 0 and "(mp, error" in out


def test_floquet_plots(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    for extra in ([], ["--three-d"]):
        path = tmp_path / f"f{len(extra)}.png"
        code, _, err = run(capsys, "floquet", DAMPED, "--period", "pi", "--plot", str(path),
                           *extra)
        assert code == 0, err
        assert path.stat().st_size > 1000


def test_margin(capsys):
    code, out, _ = run(capsys, "margin", DAMPED, "--period", "pi")
    assert code == 0 and "stability margin r0 = 0.7304026910" in out
    code, out, _ = run(capsys, "margin", "z^2 - 3z + 2", "--json")
    assert json.loads(out)["instability_measure"] == pytest.approx(1.0, abs=1e-11)
    code, out, _ = run(capsys, "margin", "s^2 + 3s + 2", "--continuous")
    assert code == 0 and "stability degree 1" in out
    code, out, _ = run(capsys, "margin", "s + exp(-s)", "--latex")
    assert code == 0 and "stability degree" in out


def test_margin_plots(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    for argv in (["z^2 - 3z + 2"], ["s + exp(-s)"], [DAMPED, "--period", "pi"]):
        path = tmp_path / "m.png"
        code, _, err = run(capsys, "margin", *argv, "--plot", str(path))
        assert code == 0, err
        assert path.stat().st_size > 1000
        path.unlink()


def test_chart(capsys, tmp_path):
    code, out, _ = run(capsys, "chart", "s^2 + a - 2 q cos(2t)", "--period", "pi",
                       "--p1", "a:-1:4:11", "--p2", "q:0.1:2:5", "--json")
    data = json.loads(out)
    assert code == 0 and len(data["values"]) == 11 and len(data["values"][0]) == 5
    assert {c for row in data["verdicts"] for c in row} <= {-1, 1, 2}  # undamped: no AS
    path = tmp_path / "c.png"
    code, out, err = run(capsys, "chart", "s^2 + a s + b", "--p1", "a:-1:2:4",
                         "--p2", "b:-1:2:4", "--plot", str(path), "--workers", "2")
    assert code == 0, err
    assert "SSSS" not in out and "S" in out
    pytest.importorskip("matplotlib")
    assert path.stat().st_size > 1000


@pytest.mark.parametrize("argv,message", [
    (["floquet", DAMPED], "--period"),
    (["chart", "s^2 + a s + b", "--p1", "a:0:1", "--p2", "b:0:1:3"], "NAME:LO:HI:N"),
    (["floquet", "s^2 + k - cos(2t)", "--period", "pi"], "derivative"),
    (["margin", "z^2 + k", "--var", "z"], "--at NAME=VALUE"),
    (["floquet", DAMPED, "--period", "-1"], "positive"),
    (["floquet", DAMPED, "--period", "pi", "--dps", "5000"], "dps"),
    (["chart", "s^2 + a s + b", "--p1", "a:0:1:2", "--p2", "c:0:1:2"], "does not occur"),
])
def test_errors_are_one_line(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2 and message in err and err.count("\n") == 1
