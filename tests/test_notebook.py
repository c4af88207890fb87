"""Notebook display: every result's ``_repr_latex_`` goes through a real MathJax
(mathjax-full under node: .ci/run installs it and sets SYMSTAB_MATHJAX) without an
error, and every ``_repr_html_`` is well-formed HTML with its table."""

import html
import json
import os
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest

import symstab
from symstab.render import RENDERERS

HERE = Path(__file__).parent


def every_result():
    """One result (or more) of every kind that has a renderer."""
    out = [
        symstab.routh("s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10"),
        symstab.routh("s^3 + 3s^2 + 2s + K", var="s"),
        symstab.hurwitz("a3 s^3 + a2 s^2 + a1 s + a0", var="s"),
        symstab.conditions("s^4 + a s^3 + b s^2 + s + 1", var="s"),
        symstab.conditions("z^2 + a z + b", var="z", sense="discrete"),
        symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"), bounds=((-1, 4), (-1, 4))),
        symstab.mikhailov("s^3 + 3s^2 + 3s + 1"),
        symstab.mikhailov("s^2 + s + 1", method="ode"),
        symstab.mikhailov("s^2 + s + 1").certificate,
        symstab.interlacing("s^4 + 10s^3 + 35s^2 + 50s + 24"),
        symstab.nyquist("2 exp(-10 s)/(s + 1)"),
        symstab.nyquist("(s + 0.5)/((s^2 + 1)(s + 2))"),
        symstab.nyquist("1/(s+1), 2/(s+3); 0, 1/(s+2)"),
        symstab.margins("4 exp(-5 s)/(s + 1)^3"),
        symstab.margins("0.2/(z - 1)", dt=0.1),
        symstab.bode("4 exp(-5 s)/(s + 1)^3", points=50),
        symstab.routh([1.0, 0.1, 0.3, 0.2]),                   # floats, shown as typed
        symstab.delay_intervals("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s", tau_max=14),
        symstab.region("s + 1 + b exp(-s)", "s", "b", bounds=(-5, 5)),
        symstab.delay_independent("s^2 + a s + 1 + 0.5 exp(-s tau)", "s"),
        symstab.delay_independent("s + a + b exp(-s tau)", "s", param=("a", "b"),
                                  bounds=((-2, 2), (-2, 2))),
        symstab.delay_independent("s + a + b exp(-s tau)", "s", param=("a", "b"),
                                  bounds=((-2, 2), (-2, 2))).plane,
        symstab.region("s + a + b exp(-s)", "s", ("a", "b"), bounds=((-3, 3), (-3, 3)),
                       resolution=60),
        symstab.delay_margin("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s"),
        symstab.delay_margin("s + 2 + exp(-s tau)", "tau", "s"),
        symstab.delay_region("s^2 + s + 2 + exp(-s tau1) + exp(-s tau2)", var="s",
                             bounds=((0, 6), (0, 6)), resolution=60),
        symstab.roots("s + exp(-s)", count=2, dps=15),
        symstab.jury("z^3 - 1.2 z^2 + 0.5 z - 0.1"),
        symstab.jury("z^2 + a z + b", "z"),
        symstab.robust([(1, 1), (2, 3), (2, 3), (1, 5)]),
        symstab.root_locus("1/(s (s + 1) (s + 2))"),
        symstab.pid_region("(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", kp=[-1, 0]),
        symstab.pid_region("1/(s^2 + 3 s + 2)", kp=1, kind="PI"),
        symstab.robust("s^3 + (1 + q) s^2 + (1 + r) s + 3 r", {"q": (0, 1), "r": (1, 2)}, "s"),
        symstab.floquet("s^2 + 0.2 s + 2 - 0.4 cos(2t)", "t", "pi"),
        symstab.stability_margin("s^2 + 3s + 2", sense="continuous"),
        symstab.periodic_delay("s + exp(-s tau)", "1.2", order=2, var="s"),
        symstab.chart(symstab.periodic.charts.criterion("s^2 + a s + b", "a", "b"), ("a", -1, 1, 3),
                      ("b", -1, 1, 3), progress=False),
    ]
    brusselator = "x' = a - (b + 1) x + x^2 y; y' = b x - x^2 y"
    hopf = symstab.bifurcations(brusselator, param="b")
    out += [symstab.model(brusselator), symstab.equilibria(brusselator),
            symstab.equilibria(brusselator)[0], symstab.linearize(brusselator),
            hopf, hopf.hopf_point({"a": 1}),
            symstab.bifurcations("x' = r x (1 - x(t - tau))", {"x": 1}, delay="tau",
                                 at={"r": 1}, count=2)]
    red = out[-9]
    out += [red.check(steps=40), symstab.monodromy([[0, 1], ["-2 + 0.4 cos(2t)", "-0.2"]], "t",
                                                   "pi"),
            symstab.delay_floquet("s + exp(-s tau)", "1.2", "0.1", var="s", steps=40)]
    return out


@pytest.fixture(scope="module")
def results():
    return every_result()


def test_every_kind_is_covered(results):
    kinds = {type(r).__name__ for r in results}
    assert set(RENDERERS) <= kinds, set(RENDERERS) - kinds


def _mathjax() -> Path | None:
    where = os.environ.get("SYMSTAB_MATHJAX")
    for cand in ([Path(where)] if where else []) + [HERE / "js" / "node_modules"]:
        if (cand / "mathjax-full").is_dir():
            return cand
    if where:
        pytest.fail(f"SYMSTAB_MATHJAX={where} has no mathjax-full")
    return None


def _typeset(pieces: list[str], script: str, modules: Path) -> list:
    out = subprocess.run(["node", str(HERE / "js" / script)], input=json.dumps(pieces),
                         capture_output=True, text=True, timeout=600,
                         env={**os.environ, "NODE_PATH": str(modules)})
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout)


def _pieces(results):
    pieces, owners = [], []
    for r in results:
        tex = r._repr_latex_()
        assert tex and r"\begin{tabular}" not in tex and r"\toprule" not in tex, type(r)
        for chunk in tex.split("$$"):
            if chunk.strip():
                pieces.append(chunk)
                owners.append(type(r).__name__)
    return pieces, owners


@pytest.mark.parametrize("version, package, script", [
    (3, "mathjax-full", "mathjax_check.js"), (2, "mathjax-node", "mathjax2_check.js")])
def test_repr_latex_renders_in_mathjax(results, version, package, script):
    """MathJax 3 (JupyterLab) and MathJax 2.7 (nbconvert's default HTML, the classic
    notebook) typeset every display without an error."""
    modules = _mathjax()
    if modules is None or shutil.which("node") is None or not (modules / package).is_dir():
        pytest.skip(f"{package} under node not installed (.ci/run installs it)")
    pieces, owners = _pieces(results)
    errors = [(o, p[:200], e) for o, p, e in zip(owners, pieces,
                                                 _typeset(pieces, script, modules),
                                                 strict=True) if e]
    assert not errors, errors[:5]


def _top_level_ampersands(row: str) -> int:
    """The column separators of an array row (not ``\\&``, not inside braces)."""
    depth, count = 0, 0
    for i, ch in enumerate(row):
        if ch == "{" and row[i - 1:i] != "\\":
            depth += 1
        elif ch == "}" and row[i - 1:i] != "\\":
            depth -= 1
        elif ch == "&" and depth == 0 and row[i - 1:i] != "\\":
            count += 1
    return count


def test_notebook_tables_align_one_array_per_table(results):
    """One ``array`` per table, and every row of it with as many cells as its columns:
    what MathJax 2.7 (which does not pad short rows) needs to align."""
    from symstab.render import latex
    from symstab.render.blocks import Table

    for r in results:
        tables = [b for b in latex.fragment(r).blocks if isinstance(b, Table)]
        tex = r._repr_latex_()
        arrays = re.findall(r"\\begin\{array\}\{([lcr]+)\}(.*?)\\end\{array\}", tex, re.S)
        assert len(arrays) == len(tables), type(r)
        for cols, body in arrays:
            rows = [x.strip() for x in body.split("\\\\")]
            rows = [x.replace("\\hline", "").strip() for x in rows]
            for row in (x for x in rows if x):
                assert _top_level_ampersands(row) == len(cols) - 1, (type(r), row[:120])


def test_html_is_readable_without_mathjax(results):
    """Every math part in the HTML carries its plain form (the element's title); with the
    math taken as that plain form, no TeX command is left in the page's text."""
    for r in results:
        page = r._repr_html_()
        spans = re.findall(r'<span class="symstab-math" title="([^"]*)">\\\((.*?)\\\)</span>',
                           page, re.S)
        plain = re.sub(r'<span class="symstab-math" title="([^"]*)">.*?</span>',
                       lambda mt: mt.group(1), page, flags=re.S)
        plain = re.sub(r"<details>.*?</details>", "", plain, flags=re.S)
        body = html.unescape(re.sub(r"<[^>]+>", "", plain))
        assert not re.search(r"\\[A-Za-z]+", body), (type(r), body[:300])
        assert all(title.strip() for title, _ in spans), type(r)
        assert "**" not in body, (type(r), body[:200])  # headings in math, not sympy text


def test_floats_and_percent_as_typed_in_notebooks():
    t = symstab.routh([1.0, 0.1, 0.3, 0.2])
    assert "3602879701896397" not in t._repr_latex_() and "0.1" in t._repr_latex_()
    assert "3602879701896397" not in t._repr_html_()
    r = symstab.delay_region("s^2 + s + 2 + exp(-s tau1) + exp(-s tau2)", var="s",
                             bounds=((0, 6), (0, 6)), resolution=30)
    tex = r._repr_latex_()
    assert r"\text{\%}" in tex and "%" not in tex.replace(r"\%", "")
    assert " %" in r._repr_html_()


class _Checker(HTMLParser):
    VOID = {"br", "hr", "img", "meta", "input"}

    def __init__(self):
        super().__init__()
        self.stack, self.tags = [], []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, (tag, self.stack)
        self.stack.pop()


def test_repr_html_is_well_formed_with_a_table(results):
    for r in results:
        page = r._repr_html_()
        checker = _Checker()
        checker.feed(page)
        checker.close()
        assert not checker.stack, (type(r), checker.stack)
        assert "details" in checker.tags
        if r"\begin{tabular}" in r.to_latex():
            assert "table" in checker.tags and "td" in checker.tags, type(r)
        assert "$" not in page.replace("\\$", ""), type(r)  # math as \( \), never $


def test_to_latex_stays_booktabs_for_papers(results):
    assert r"\toprule" in symstab.routh("s^3 + 3s^2 + 3s + 1").to_latex()


def test_every_result_compiles_inside_latex_document(results, tmp_path, in_ci):
    """Every kind's to_latex() in one latex_document, compiled by pdflatex."""
    if shutil.which("pdflatex") is None:
        if in_ci:
            pytest.fail("pdflatex missing in CI (.ci/run installs texlive)")
        pytest.skip("pdflatex not installed")
    body = symstab.latex_document(*results, title="every result")
    (tmp_path / "all.tex").write_text(body, encoding="utf-8")
    out = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "all.tex"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout[-3000:]
