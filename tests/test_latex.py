"""Every LaTeX output compiles with pdflatex."""

import shutil
import subprocess
from pathlib import Path

import pytest
import sympy as sp

import symstab
from symstab.paper import run
from symstab.render.latex import document


def _compile(tmp_path, body: str, in_ci: bool) -> None:
    if shutil.which("pdflatex") is None:
        if in_ci:
            pytest.fail("pdflatex missing in CI (.ci/run installs texlive)")
        pytest.skip("pdflatex not installed")
    tex = tmp_path / "doc.tex"
    tex.write_text(body, encoding="utf-8")
    result = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error",
                             tex.name], cwd=tmp_path, capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0, result.stdout[-2000:]
    assert (tmp_path / "doc.pdf").exists()


def test_all_results_compile(tmp_path, in_ci):
    fragments = [
        symstab.routh("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10").to_latex(),
        symstab.routh("s^5 + 7s^4 + 6s^3 + 42s^2 + 8s + 56").to_latex(),
        symstab.routh("s^3 + 3s^2 + 2s + K", var="s").to_latex(),
        symstab.hurwitz("a3 s^3 + a2 s^2 + a1 s + a0", var="s").to_latex(),
        symstab.conditions("s^4 + a s^3 + b s^2 + s + 1", var="s").to_latex(),
        symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"),
                       bounds=((-1, 4), (-1, 4))).to_latex(),
        f"${sp.latex(symstab.region('s^2 + (2 - K^2) s + K', 's', 'K'))}$",
        symstab.routh("s^3 + 3s^2 + 2s + K", var="s")._repr_latex_(),
        symstab.mikhailov("s^3 + 3s^2 + 3s + 1").to_latex(),
        symstab.mikhailov("(s^2 + 2)(s + 1)").to_latex(),
        symstab.mikhailov("s^2 + s + 1", method="ode").to_latex(),
        symstab.mikhailov("s^2 + s + 1").certificate.to_latex(),
        symstab.interlacing("s^4 + 10s^3 + 35s^2 + 50s + 24").to_latex(),
        # non-ASCII names: Greek commands, Latin-1 letters as text (never raw in math)
        symstab.routh("s^3 + α s^2 + ß s + k₁", var="s").to_latex(),
        symstab.conditions("s^2 + ω₀ s + é", var="s").to_latex(),
    ]
    _compile(tmp_path, document(*fragments), in_ci)


def test_paper_document_compiles(tmp_path, in_ci, monkeypatch):
    """paper.tex is a real document: sections, floating tables and figures with captions
    and labels, every reference resolved (two passes, no undefined reference); every
    figure's smallest text is at least 8 pt once printed at the text width."""
    printed = {}
    try:
        from symstab.render import figures, plots
    except ImportError:
        plots = None
    if plots is not None and plots.available():
        write = plots._write

        def record(fig, path):
            name = Path(path[0] if isinstance(path, list) else path).stem
            printed[name] = figures.smallest_printed_font(fig)
            write(fig, path)

        monkeypatch.setattr(plots, "_write", record)
    run(tmp_path, echo=lambda *a: None)
    if plots is not None and plots.available():
        assert len(printed) >= 8, printed
        small = {k: round(v, 2) for k, v in printed.items() if v < figures.SMALLEST_FONT}
        assert not small, small
    body = (tmp_path / "paper.tex").read_text()
    assert body.count(r"\section{") >= 6 and r"\begin{table}" in body and r"\caption{" in body
    if (tmp_path / "fig1_mikhailov.pdf").exists():
        assert r"\includegraphics[width=\linewidth]{fig1_mikhailov.pdf}" in body
    assert r"\toprule" in body and "pieces" not in body and "enclosures" not in body
    _compile(tmp_path, body, in_ci)
    result = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error",
                             "doc.tex"], cwd=tmp_path, capture_output=True, text=True,
                            timeout=120)
    log = (tmp_path / "doc.log").read_text(errors="replace")
    assert result.returncode == 0 and "undefined" not in log.lower(), log[-2000:]


def test_latex_document_of_user_results(tmp_path, in_ci):
    body = symstab.latex_document(symstab.routh("s^3 + 3s^2 + 3s + 1"),
                                  r"A paragraph with $x^2$.",
                                  symstab.margins("4/(s + 1)^3"), title="Results")
    assert r"\label{tab:1}" in body and r"\label{tab:2}" in body and r"\title{Results}" in body
    _compile(tmp_path, body, in_ci)


def test_numbers_are_typeset():
    tex = symstab.margins("4/(s + 1)^3").to_latex()
    assert "$0.3842501695$" in tex and "& 1.2" not in tex
    tex = symstab.floquet("s^2 + 0.2 s + 2 - 0.4 cos(2t)", "t", "pi").to_latex()
    assert r"\times 10^{-" in tex and "e-1" not in tex


def test_names_latex_cannot_typeset_are_refused_not_written_raw():
    t = symstab.routh("s^2 + ж s + 1", var="s")
    with pytest.raises(symstab.InputError, match="cannot typeset"):
        t.to_latex()
    assert t._repr_latex_() is None  # the notebook falls back to the text view
    assert "ж" in str(t)


@pytest.mark.parametrize("name", [r"\write18{touch x}", r"\input{x}", "}{", "%x", "a$b",
                                  "a b", "x#1", "k^2", "~"])
def test_symbol_names_with_markup_are_refused_not_typeset(name):
    s = sp.Symbol("s")
    k = sp.Symbol(name)
    table = symstab.routh(s**3 + s**2 + s + k, "s")
    with pytest.raises(symstab.SymstabError, match="not typeset"):
        table.to_latex()
    with pytest.raises(symstab.SymstabError):
        symstab.latex_document(table)


@pytest.mark.parametrize("name, tex", [("k_1", "k_{1}"), ("alpha", r"\alpha"),
                                       ("tau_2", r"\tau_{2}"), ("K", "K"), ("x'", "x'")])
def test_ordinary_names_are_typeset(name, tex):
    from symstab.render.latex_math import math

    assert math(sp.Symbol(name)) == tex


def test_latex_document_checks_its_options():
    t = symstab.routh("s^2 + s + 1")
    for bad in ({"title": 3}, {"captions": "one"}, {"captions": [1]}, {"captions": ["a", "b"]}):
        with pytest.raises(symstab.SymstabError):
            symstab.latex_document(t, **bad)
