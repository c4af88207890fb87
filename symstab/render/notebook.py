"""Notebook views: LaTeX that MathJax typesets and HTML tables.

Jupyter hands ``text/latex`` to MathJax, which has no ``tabular``, no booktabs rules and
no ``\\multicolumn``.  The paper LaTeX (:mod:`.latex`, booktabs) is therefore converted
mechanically: every ``tabular`` becomes a math-mode ``array`` (rules → ``\\hline``, text
cells → ``\\text{…}``, ``\\multicolumn`` → the cell and empty ones), the prose around it
a ``\\text`` line; and the same parsed table becomes an HTML ``<table>`` whose math sits
in ``\\( … \\)`` for the notebook's MathJax.  One parser for every result kind.
"""

from __future__ import annotations

import html
import re

from . import latex, text

__all__ = ["latex_inline", "html_table", "split_math", "parse_fragment", "notebook_latex",
           "notebook_html"]

_MULTI = re.compile(r"\\multicolumn\{(\d+)\}\{[^}]*\}\{(.*)\}\s*$", re.S)


def split_math(text: str) -> list[tuple[bool, str]]:
    """``a $x$ b`` → [(False, "a "), (True, "x"), (False, " b")] (``\\$`` is text)."""
    out, buf, math = [], [], False
    i = 0
    while i < len(text):
        ch = text[i]
        if ch == "\\" and i + 1 < len(text) and text[i + 1] == "$":
            buf.append("$")
            i += 2
            continue
        if ch == "$":
            if buf:
                out.append((math, "".join(buf)))
            buf, math = [], not math
        else:
            buf.append(ch)
        i += 1
    if buf:
        out.append((math, "".join(buf)))
    return out


def _cells(row: str) -> list[str]:
    """Split a tabular row at ``&`` outside math and braces."""
    cells, buf, depth, math = [], [], 0, False
    for i, ch in enumerate(row):
        prev = row[i - 1] if i else ""
        if ch == "$" and prev != "\\":
            math = not math
        elif ch == "{" and prev != "\\":
            depth += 1
        elif ch == "}" and prev != "\\":
            depth -= 1
        if ch == "&" and prev != "\\" and depth == 0 and not math:
            cells.append("".join(buf).strip())
            buf = []
        else:
            buf.append(ch)
    cells.append("".join(buf).strip())
    return cells


def parse_fragment(tex: str) -> list:
    """Blocks of a LaTeX fragment: ``("text", str)`` or ``("table", spec, rows)`` with rows
    a list of ("rule", None) or ("row", cells, header)."""
    blocks: list = []
    pos = 0
    begin = re.compile(r"\\begin\{tabular\}\{([^}]*)\}")
    while True:
        m = begin.search(tex, pos)
        if not m:
            break
        if tex[pos:m.start()].strip():
            blocks.append(("text", tex[pos:m.start()].strip()))
        end = tex.index(r"\end{tabular}", m.end())
        body = tex[m.end():end]
        rows: list = []
        for line in body.split("\n"):
            line = line.strip()
            if not line:
                continue
            if line in (r"\toprule", r"\midrule", r"\bottomrule", r"\hline"):
                rows.append(("rule", line))
                continue
            line = line[:-2].rstrip() if line.endswith(r"\\") else line
            rows.append(("row", _cells(line)))
        # header: the rows between \toprule and a \midrule (if there is one)
        kinds = [k for k, _ in rows]
        header = set()
        if kinds and kinds[0] == "rule" and "rule" in kinds[1:-1]:
            j = kinds.index("rule", 1)
            header = set(range(1, j))
        blocks.append(("table", m.group(1), [(k, v, i in header) for i, (k, v) in
                                            enumerate(rows)]))
        pos = end + len(r"\end{tabular}")
    if tex[pos:].strip():
        blocks.append(("text", tex[pos:].strip()))
    return blocks


_TEXT_MACROS = [(r"\,\%", "%"), (r"\%", "%"), (r"\,", " "), (r"\ldots", "…"), ("--", "–"),
                (r"\&", "&"), (r"\_", "_"), ("~", " "), (r"\qquad", "    "), (r"\quad", "  ")]


def _plain(text: str) -> str:
    for a, b in _TEXT_MACROS:
        text = text.replace(a, b)
    return text


def _tex_text(text: str) -> str:
    """Prose as MathJax ``\\text{…}`` (no macros inside: MathJax shows them raw)."""
    text = re.sub(r"\\[A-Za-z]+\s*", " ", _plain(text))  # other macros: MathJax shows them raw
    text = text.replace("\\", "").replace("{", r"\{").replace("}", r"\}")
    for ch in "%&#$":  # a TeX comment, a column, a parameter, math: escaped, as text
        text = text.replace(ch, "\\" + ch)
    return r"\text{" + text + "}" if text.strip() else ""


def _tex_cell(cell: str) -> str:
    return " ".join(part if math else _tex_text(part) for math, part in split_math(cell)
                    if part.strip())


def _expand(cells: list[str]) -> list[tuple[str, int]]:
    """(cell, span) with ``\\multicolumn{n}{…}{x}`` opened up."""
    out = []
    for c in cells:
        m = _MULTI.match(c)
        out.append((m.group(2), int(m.group(1))) if m else (c, 1))
    return out


def latex_inline(tex: str) -> str:
    """The fragment as display math that MathJax renders (``$$…$$`` blocks)."""
    parts = []
    for block in parse_fragment(tex):
        if block[0] == "text":
            line = _tex_cell(block[1])
            if line:
                parts.append(f"$${line}$$")
            continue
        _, spec, rows = block
        width = len(re.sub(r"[^lcr]", "", spec))
        lines = []
        for kind, value, _ in rows:
            if kind == "rule":
                lines.append(r"\hline")
                continue
            cells = []
            for c, span in _expand(value):
                cells += [_tex_cell(c)] + [""] * (span - 1)
            cells += [""] * (width - len(cells))
            lines.append(" & ".join(cells) + r" \\")
        cols = re.sub(r"[^lcr]", "", spec) or "l"
        parts.append("$$\\begin{array}{" + cols + "}\n" + "\n".join(lines) +
                     "\n\\end{array}$$")
    return "\n".join(parts)


def _html_cell(cell: str) -> str:
    return "".join(rf"\({html.escape(part)}\)" if math else html.escape(_plain(part))
                   for math, part in split_math(cell))


def html_table(tex: str, title: str, details: str) -> str:
    """An HTML view: the title, every table of the fragment as ``<table>`` (math in
    ``\\( … \\)``), prose as paragraphs, and the plain-text rendering folded below."""
    out = ['<div class="symstab-result">', f"<p><b>{html.escape(title)}</b></p>"]
    for block in parse_fragment(tex):
        if block[0] == "text":
            out.append(f"<p>{_html_cell(block[1])}</p>")
            continue
        _, spec, rows = block
        align = {"l": "left", "c": "center", "r": "right"}
        cols = re.sub(r"[^lcr]", "", spec)
        out.append('<table style="border-collapse: collapse">')
        for kind, value, header in rows:
            if kind == "rule":
                continue
            tag = "th" if header else "td"
            cells = []
            col = 0
            for c, span in _expand(value):
                a = align.get(cols[col] if col < len(cols) else "l", "left")
                extra = f' colspan="{span}"' if span > 1 else ""
                cells.append(f'<{tag}{extra} style="text-align: {a}; padding: 2px 8px">'
                             f"{_html_cell(c)}</{tag}>")
                col += span
            out.append("<tr>" + "".join(cells) + "</tr>")
        out.append("</table>")
    out.append(f"<details><summary>text</summary><pre>{html.escape(details)}</pre>"
               "</details>")
    out.append("</div>")
    return "\n".join(out)


def notebook_latex(obj) -> str:
    """``_repr_latex_``: the result's LaTeX as MathJax-safe display math."""


    return latex_inline(latex.render_inline(obj))


def notebook_html(obj) -> str:
    """``_repr_html_``: the result as an HTML table with MathJax math."""


    plain = text.render(obj)
    return html_table(latex.render_inline(obj), plain.split("\n", 1)[0], plain)
