"""Every CLI command, in-process; bad input gives one line on stderr and status 2."""

import json

import pytest

from symstab.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_routh(capsys):
    code, out, _ = run(capsys, "routh", "s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10")
    assert code == 0 and "verdict: unstable" in out and "epsilon" in out


def test_routh_json_and_latex(capsys):
    code, out, _ = run(capsys, "routh", "s^2 + 2s + 3", "--json")
    assert code == 0 and json.loads(out)["verdict"] == "asymptotically_stable"
    code, out, _ = run(capsys, "routh", "s^2 + 2s + 3", "--latex")
    assert code == 0 and "\\toprule" in out


def test_hurwitz(capsys):
    code, out, _ = run(capsys, "hurwitz", "s^3 + 3s^2 + 3s + 1")
    assert code == 0 and "D3  8" in out
    code, out, _ = run(capsys, "hurwitz", "s^3 + 3s^2 + 3s + 1", "--latex")
    assert "bmatrix" in out


def test_charpoly(capsys):
    code, out, _ = run(capsys, "charpoly", "0 1; -2 -3")
    assert code == 0 and out.strip() == "lambda**2 + 3*lambda + 2"
    code, out, _ = run(capsys, "charpoly", "[[0, 1], [-2, -3]]", "--var", "s", "--json")
    assert json.loads(out)["coefficients"] == [1, 3, 2]


def test_inertia(capsys):
    code, out, _ = run(capsys, "inertia", "(s^2 + 1)(s - 2)", "--json")
    data = json.loads(out)
    assert code == 0 and data["type"] == "Inertia"
    assert (data["left"], data["imaginary"], data["right"]) == (0, 2, 1)


def test_stability(capsys):
    assert run(capsys, "stability", "0 1; -1 0")[1].strip() == "marginally stable"
    code, out, _ = run(capsys, "stability", "s^2 + a s + 1", "--var", "s")
    assert code == 0 and "a > 0" in out


def test_conditions(capsys):
    code, out, _ = run(capsys, "conditions", "s^3 + 3s^2 + 2s + K", "--var", "s")
    assert code == 0 and "6 - K > 0" in out


def test_region(capsys, tmp_path):
    code, out, _ = run(capsys, "region", "s^3 + 3s^2 + 3s + 1 + K", "--var", "s",
                       "--param", "K")
    assert code == 0 and out.strip() == "Interval.open(-1, 8)"
    code, out, _ = run(capsys, "region", "s^3 + 3s^2 + 3s + 1 + K", "--var", "s",
                       "--param", "K", "--json")
    assert json.loads(out)["region"] == {"set": "interval", "lo": -1, "hi": 8,
                                         "lo_open": True, "hi_open": True}
    code, out, _ = run(capsys, "region", "s^3 + a s^2 + b s + 1", "--var", "s",
                       "--param", "a,b", "--bounds=-1,4,-1,4")
    assert code == 0 and "stable" in out
    pytest.importorskip("matplotlib")
    png = tmp_path / "r.png"
    code, _, _ = run(capsys, "region", "s^3 + a s^2 + b s + 1", "--var", "s",
                     "--param", "a,b", "--plot", str(png))
    assert code == 0 and png.exists()


def test_at_option(capsys):
    code, out, _ = run(capsys, "routh", "s^3 + 3s^2 + 2s + K", "--var", "s", "--at", "K=7")
    assert code == 0 and "verdict: unstable" in out


@pytest.mark.parametrize("argv", [
    ["routh", ""],
    ["routh", "s^2 + @"],
    ["routh", "1/s"],
    ["routh", "s + K"],
    ["routh", "3"],
    ["inertia", "s^2 + K", "--var", "s"],
    ["charpoly", "1 2 3; 4 5 6"],
    ["charpoly", "1 2; 3"],
    ["routh", "(K-1) s^2 + s + 1", "--var", "s", "--at", "K=1"],
    ["routh", "s + 1", "--at", "oops"],
    ["region", "s^2 + a s + K", "--var", "s", "--param", "K"],
    ["mikhailov", "s^2 + k s + 1", "--var", "s"],
    ["interlacing", "s^(1/2) + 1"],
    ["nyquist", "s^2/(s + 1)"],
    ["nyquist", "1/(s + 1)", "--delay", "-2"],
    ["nyquist", "1/(s + 1)", "--gain", "pi"],
])
def test_bad_input_one_line_status_2(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("symstab: error:")
    assert "Traceback" not in err


def test_mikhailov(capsys, tmp_path):
    code, out, _ = run(capsys, "mikhailov", "s^5 + 5s^4 + 10s^3 + 10s^2 + 5s + 1")
    assert code == 0 and "m = 5 quadrants" in out and "asymptotically stable" in out
    code, out, _ = run(capsys, "mikhailov", "s^3 - s + 1", "--json")
    data = json.loads(out)
    assert data["right"] == 2 and data["certificate"]["exact"] is True
    code, out, _ = run(capsys, "mikhailov", "s^2 + 2s + 1", "--latex", "--method", "exact")
    assert code == 0 and "\\toprule" in out
    png = tmp_path / "h.png"
    code, out, _ = run(capsys, "mikhailov", "s^3 + 2s^2 + 2s + 1", "--raw", "--plot", str(png))
    assert code == 0 and png.stat().st_size > 1000


def test_interlacing(capsys, tmp_path):
    code, out, _ = run(capsys, "interlacing", "s^3 + 2 s^2 + 3 s + 1")
    assert code == 0 and "roots alternate: yes" in out and "sqrt(3)" in out
    png = tmp_path / "i.png"
    code, _, _ = run(capsys, "interlacing", "s^4 + 10s^3 + 35s^2 + 50s + 24", "--plot", str(png))
    assert code == 0 and png.stat().st_size > 1000


def test_margins(capsys, tmp_path):
    png = tmp_path / "b.png"
    code, out, _ = run(capsys, "margins", "4 exp(-5 s)/(s + 1)^3", "--plot", str(png))
    assert code == 0 and "-326.03" in out and png.stat().st_size > 1000
    code, out, _ = run(capsys, "margins", "1/(s + 1)^3", "--gain", "4", "--latex")
    assert code == 0 and "delay margin" in out


def test_nyquist(capsys, tmp_path):
    code, out, _ = run(capsys, "nyquist", "2/(s + 1)", "--delay", "10")
    assert code == 0 and "Z = 6" in out
    code, out, _ = run(capsys, "nyquist", "1/(s - 1)", "--gain", "2", "--json")
    data = json.loads(out)
    assert data["encirclements"] == 1 and data["verdict"] == "asymptotically_stable"
    png = tmp_path / "n.png"
    code, out, _ = run(capsys, "nyquist", "(s + 0.5)/((s^2 + 1)(s + 2))", "--plot", str(png),
                       "--latex")
    assert code == 0 and "indented" in out and png.stat().st_size > 1000


def test_unknown_command_is_status_2(capsys):
    with pytest.raises(SystemExit) as info:
        main(["nonsense"])
    assert info.value.code == 2


def test_paper(capsys, tmp_path):
    code, out, _ = run(capsys, "paper", "--out", str(tmp_path))
    assert code == 0
    assert "Interval.open(-1, 8)" in out and "zero pivot" in out
    assert (tmp_path / "paper.tex").exists()
    assert "Fig. 1a" in out and "agrees: True" in out
    assert (tmp_path / "mikhailov_0.tex").exists() and (tmp_path / "fig1_mikhailov.png").exists()
    assert "Fig. 3a" in out and (tmp_path / "fig3_delay.png").exists()
    assert "Fig. 5a" in out and "k = 4" in out and "Uniform t vs uniform omega" in out
    assert (tmp_path / "fig5_nyquist.png").exists() and (tmp_path / "nyquist_1.tex").exists()


def test_version(capsys):
    import symstab

    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    out, _ = capsys.readouterr()
    assert exc.value.code == 0 and out.startswith(f"symstab {symstab.__version__} ")


def test_every_help_example_runs(tmp_path, monkeypatch, capsys):
    """The examples in ``symstab COMMAND --help`` are true: each one exits 0."""
    import shlex

    from symstab.cli.commands import _HELP, main
    from symstab.cli.design import DESIGN_HELP

    monkeypatch.chdir(tmp_path)
    ran = 0
    for _, _, examples in [*_HELP.values(), *DESIGN_HELP.values()]:
        for line in examples:
            argv = shlex.split(line.split("#")[0])[1:]
            assert main(argv) == 0, line
            ran += 1
    capsys.readouterr()
    assert ran >= 25


def test_help_names_the_input_of_each_command(capsys):
    from symstab.cli import main

    for name, needle in (("nyquist", "open loop"), ("jury", "polynomial in z"),
                         ("charpoly", "square matrix"), ("delay", "quasi-polynomial")):
        with pytest.raises(SystemExit):
            main([name, "--help"])
        out = capsys.readouterr().out
        assert needle in out and "examples:" in out, name


def test_every_latex_output_is_latex(capsys):
    from symstab.cli import main

    for argv in (["inertia", "(s^2+1)(s-2)"], ["stability", "s + 1"],
                 ["inertia", "z - 2", "--dt", "1"], ["routh", "s^3 + 3s^2 + 3s + 1"],
                 ["stability", "s^2 + a s + 1", "--var", "s"]):
        assert main([*argv, "--latex"]) == 0
        out = capsys.readouterr().out
        assert "\\" in out or "$" in out, argv


def test_certificate_internals_only_with_verbose(capsys):
    assert main(["nyquist", "2 exp(-10 s)/(s + 1)"]) == 0
    out = capsys.readouterr().out
    assert "enclosures" not in out and "count: certified ball arithmetic" in out
    assert main(["nyquist", "2 exp(-10 s)/(s + 1)", "--verbose"]) == 0
    assert "enclosures" in capsys.readouterr().out
    import symstab  # the Python text view keeps every detail

    assert "enclosures" in str(symstab.nyquist("2 exp(-10 s)/(s + 1)"))


def test_region_of_a_delay_equation(capsys):
    code, out, _ = run(capsys, "region", "s + 1 + b exp(-s)", "--var", "s", "--param", "b",
                       "--bounds=-5,5")
    assert code == 0 and "2.26182633411" in out and "stable" in out and "exact" in out
    code, out, _ = run(capsys, "region", "s + 1 + b exp(-s)", "--param", "b", "--latex")
    assert code == 0 and "\\toprule" in out
    code, _, err = run(capsys, "region", "s + 1 + b exp(-s)", "--param", "b",
                       "--bounds=1,2,3")
    assert code == 2 and "LO,HI" in err
    code, _, err = run(capsys, "region", "s + b^2 + b exp(-s)", "--param", "b")
    assert code == 2 and "nonlinearly" in err and "Traceback" not in err
    code, _, err = run(capsys, "region", "s^2 + K s + 1", "--param", "K", "--bounds=0,1")
    assert code == 2 and "whole line" in err


def test_region_of_a_delay_equation_in_two_gains(capsys, tmp_path):
    out_png = tmp_path / "hayes.png"
    code, out, _ = run(capsys, "region", "s + a + b exp(-s)", "--var", "s", "--param", "a,b",
                       "--bounds=-3,3,-3,3", "--plot", str(out_png))
    assert code == 0 and "crossing line" in out and out_png.stat().st_size > 1000
