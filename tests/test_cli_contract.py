"""The command line's contract: bad input is one line on stderr and status 2 — never a
traceback, a hang, a silently ignored option or a half-written figure."""

import os
import signal
import subprocess
import sys
import time

import pytest

from symstab.cli import main

BAD = [
    (["mikhailov", "1e309 s + 1"], "beyond"),
    (["margins", "1e309/(s+1)"], "beyond"),
    (["nyquist", "1e-309/(s+1)"], "beyond"),
    (["margin", "1e309 s + 1"], "beyond"),
    (["chart", "0 1; -1 0", "--p1", "a:0:1:3", "--p2", "b:0:1:3"], "does not occur"),
    (["chart", "s^2 + a - 2 q cos(2t)", "--p1", "a:0:1:3", "--p2", "q:0:1:3"], "--period"),
    (["margin", "s^2 + 0.2 s + 2 - 0.4 cos(2t)"], "--period"),
    (["region", "s^3 + a s^2 + b s + 1", "--var", "s", "--param", "a,b", "--bounds", "1,2"],
     "four numbers"),
    (["region", "s^3 + a s^2 + b s + 1", "--var", "s", "--param", "a,b,c"], "one or two"),
    (["stability", "s^2+s+1", "--at=--"], "NAME=VALUE"),
    (["stability", "s^2+s+K", "--at", "k=1"], "no such name"),
    (["stability", "s^2+s+K", "--at", "K=abc"], "real number"),
    (["stability", "s^2+s+K"], "--var"),
    (["delay", "s + exp(-s tau)", "--roots", "3"], "--at NAME=VALUE"),
    (["mikhailov", "s^2+s+1", "--plot", "/nonexistent/dir/x.png"], "does not exist"),
    (["mikhailov", "s^2+s+1", "--plot", "x.xyz"], "format"),
    (["mikhailov", "s^2+s+1", "--plot", ""], "file name"),
    (["region", "s^3 + 3s^2 + 3s + 1 + K", "--var", "s", "--param", "K", "--plot", "r.png"],
     "interval"),
    (["delay", "s + exp(-s)", "--roots", "6", "--dps", "10000000"], "dps"),
    (["delay", "s + exp(-s)", "--roots", "0"], "count"),
    (["margins", "1/(s+1)", "--digits", "-1"], "digits"),
    (["chart", "s^2 + a - 2 q cos(2t)", "--period", "pi", "--p1", "a:0:1:3", "--p2",
      "q:0:1:3", "--workers", "0"], "workers"),
    (["chart", "s^2 + a - 2 q cos(2t)", "--period", "pi", "--p1", "a:0:1:3", "--p2",
      "q:0:1:3", "--workers", "5000"], "workers"),
    (["chart", "s^2 + a - 2 q cos(2t)", "--period", "pi", "--p1", "a:0:1:3", "--p2",
      "a:0:1:3"], "same parameter"),
    (["chart", "s^2 + a - 2 q cos(2t)", "--period", "pi", "--p1", "a:0:1:100000000",
      "--p2", "q:0:1:3"], "limit"),
    (["chart", "s^2 + a s + b", "--p1", "a:0:1:100000", "--p2", "b:0:1:100000"], "limit"),
    (["delay", "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "--var", "s", "--intervals", "tau",
      "--tau-max", "inf"], "finite"),
    (["delay", "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "--var", "s", "--intervals", "tau",
      "--tau-max", "1e6"], "critical delays"),
    (["routh", "s^100 + s + 1"], "inertia"),
    (["stability", "(" * 190 + "s+1" + ")" * 190], "nesting"),
    (["stability", "s³ + ½"], "fraction"),
]


@pytest.mark.parametrize(("argv", "message"), BAD)
def test_bad_input_is_one_line_and_status_two(capsys, tmp_path, monkeypatch, argv, message,
                                              no_engine):
    # limits that bound what a cheap first step computes (see test_contract.OWN_LIMIT)
    no_engine.allow(*{"critical delays": ("inertia_of_coefficients", "crossing_frequencies",
                                          "real_roots", "nonnegative_roots"),
                      "inertia": ("routh_table",)}.get(message, ()))
    monkeypatch.chdir(tmp_path)
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err
    assert not os.listdir(tmp_path)  # no half-written figure


def test_library_advice_is_translated_to_options(capsys):
    assert main(["stability", "s^2 + s + K"]) == 2
    err = capsys.readouterr().err
    assert "--var" in err and "var=" not in err


def _run(*argv, **kw):
    return subprocess.run([sys.executable, "-m", "symstab.cli", *argv], capture_output=True,
                          text=True, timeout=120, **kw)


def test_closed_pipe_is_quiet():
    cmd = (f"{sys.executable} -m symstab.cli margins '1/(s + 1)^3' --gain 4 --json "
           "| head -c 10")
    r = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True,
                       timeout=120)
    assert "Traceback" not in r.stderr and "BrokenPipe" not in r.stderr


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT")
def test_ctrl_c_exits_quietly_with_130():
    p = subprocess.Popen([sys.executable, "-m", "symstab.cli", "chart",
                          "s^2 + a - 2 q cos(2t)", "--period", "pi", "--p1", "a:-2:20:400",
                          "--p2", "q:0:10:400"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True,
                         # a test run in the background inherits SIGINT ignored (POSIX
                         # shells do that to background jobs): the child gets the default
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # interrupt once the chart is under way (its progress line on stderr), not after a
    # fixed sleep that a loaded machine may spend importing
    import select

    first = ""
    deadline = time.monotonic() + 120
    while "chart" not in first and time.monotonic() < deadline:
        ready, _, _ = select.select([p.stderr], [], [], 1.0)
        if ready:
            first += os.read(p.stderr.fileno(), 256).decode(errors="replace")
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert "chart" in first, first
    assert p.returncode == 130 and "Traceback" not in err and "interrupted" in err, err[-500:]


def test_numpy_warnings_do_not_leak(capsys):
    assert main(["floquet", "s^2 + 0.2 s + 2 - 0.4 cos(2t)", "--period", "pi"]) == 0
    assert "Warning" not in capsys.readouterr().err


@pytest.mark.parametrize("argv, hint", [
    (["nyqist", "1/(s+1)"], "did you mean 'nyquist'?"),
    (["nyquist", "1/(s+1)", "--gian", "2"], "did you mean --gain?"),
    (["margins", "1/(s+1)", "--digts", "5"], "did you mean --digits?"),
])
def test_typos_get_the_closest_name(capsys, argv, hint):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2 and hint in err and err.count("\n") == 1


def test_negative_values_and_ranges_are_values(capsys):
    assert main(["pid", "1/(s + 1)^2", "--kp", "-0.5:1:3"]) == 0
    assert "kp = -1/2" in capsys.readouterr().out
    assert main(["margins", "1/(s + 1)^3", "--gain", "-2"]) == 0
    assert "not asymptotically stable" in capsys.readouterr().out


def test_the_input_from_stdin(capsys, monkeypatch):
    import io

    monkeypatch.setattr(sys, "stdin", io.StringIO("s^2 + 3 s + 2\n"))
    assert main(["stability", "-"]) == 0
    assert "asymptotically stable" in capsys.readouterr().out
