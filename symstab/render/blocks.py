r"""One table model for every LaTeX-like view of a result: a fragment of blocks (tables,
paragraphs, display math) whose cells are made of parts tagged as **math**, **text** or a
**number** — rendered three ways from the same model, never by re-parsing LaTeX:

- :func:`to_latex`: booktabs ``tabular`` for papers (text escaped for LaTeX, numbers as
  math with ``\times 10^{k}``);
- :func:`to_mathjax`: display math for a notebook's ``text/latex`` — one ``array`` per
  table, every row with the same number of cells, text as ``\text{…}`` with MathJax's
  own escapes (MathJax 2.7 and 3 both typeset it);
- :func:`to_html`: an HTML ``<table>`` for ``text/html``, math as ``\( … \)`` for the
  notebook's MathJax *and* its plain Unicode form in the element's ``title``, numbers and
  text as plain HTML — readable where no MathJax runs.

>>> frag = Fragment([Table("lr", [[Math("x^2", "x²"), Num(0.5)], [("gain ", Num(2)), "—"]],
...                        header=["value", "at"])])
>>> print(to_latex(frag))
\begin{tabular}{lr}
\toprule
value & at \\
\midrule
$x^2$ & $0.5$ \\
gain $2$ & --- \\
\bottomrule
\end{tabular}
"""

from __future__ import annotations

import contextvars
import html
import math
import re
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass, field

import sympy as sp

from ..errors import InputError
from ..input.models import display_number
from .latex_math import latex_name
from .latex_math import math as latex_math

__all__ = ["Math", "Num", "Span", "Table", "Para", "Display", "Fragment", "RULE", "to_latex",
           "to_mathjax", "to_html", "to_plain", "number_tex", "number_plain", "text_to_latex",
           "m", "model_math", "as_typed", "complex_math", "FLOATS_AS_TYPED", "SYSTEM_FIELDS",
           "plain"]


@dataclass(frozen=True)
class Math:
    """Math-mode LaTeX (no ``$``) and its plain Unicode form (for HTML titles, text)."""

    tex: str
    plain: str = ""

    def text(self) -> str:
        return self.plain or self.tex


#: whether the result being rendered came from float input: its binary rationals are
#: shown as the floats typed (``0.1``), not as ``3602879701896397/36028797018963968``
FLOATS_AS_TYPED: contextvars.ContextVar[bool] = contextvars.ContextVar(
    "symstab_floats_as_typed", default=False)


def as_typed(x):
    """x with every rational that came from a float shown as that float (within a
    rendering whose input had floats; see :data:`FLOATS_AS_TYPED`)."""
    if not FLOATS_AS_TYPED.get() or not isinstance(x, sp.Basic):
        return x
    swap = {}
    for r in x.atoms(sp.Rational):
        if r.is_Integer:
            continue
        shown = display_number(r, True)
        if shown != sp.sstr(r):
            swap[r] = sp.Float(shown, "")
    return x.xreplace(swap) if swap else x


#: the fields a result keeps the system it is about in (its heading shows it; its float
#: input decides :data:`FLOATS_AS_TYPED`)
SYSTEM_FIELDS = ("polynomial", "source", "open_loop", "quasi", "loop", "plant", "family",
                 "system")


def plain(x) -> str:
    """sympy's text of x with powers as ``^``: the plain form of a math part."""
    return sp.sstr(x).replace("**", "^")


def m(x) -> Math:
    """A sympy object as a math part: its LaTeX, and sympy's text as the plain form
    (floats as typed when the input had floats)."""
    x = as_typed(x)
    return Math(latex_math(x, fold=True), plain(x))


def model_math(v) -> Math:
    """A model (polynomial, loop, quasi-polynomial) as typed: highest degree first, float
    coefficients as the floats typed."""
    floats = bool(getattr(v, "floats_converted", False))
    token = FLOATS_AS_TYPED.set(floats or FLOATS_AS_TYPED.get())
    try:
        if hasattr(v, "coeffs") and hasattr(v, "degree") and hasattr(v, "var"):
            n = v.degree
            terms = [as_typed(c) * v.var ** (n - k) for k, c in enumerate(v.coeffs) if c != 0]
            expr = sp.Add(*terms, evaluate=False) if len(terms) > 1 else (
                terms[0] if terms else sp.Integer(0))
            return Math(latex_math(expr, order="none", fold=True),
                        str(v).replace("**", "^"))
        return m(v.as_expr())
    finally:
        FLOATS_AS_TYPED.reset(token)


@dataclass(frozen=True)
class Num:
    """A number, shown to ``digits`` significant digits (``fmt`` overrides: a format
    spec such as ``".4f"``); ``unit`` follows it as text (``"°"``, ``" dB"``, ``" %"``)."""

    value: float | int
    digits: int = 10
    fmt: str = ""
    unit: str = ""


@dataclass(frozen=True)
class Span:
    """A cell spanning ``n`` columns (``\\multicolumn``)."""

    cell: object
    n: int
    align: str = "l"


#: a horizontal rule between groups of body rows
RULE = None


@dataclass(frozen=True)
class Table:
    """Rows of cells (a cell: a str of text, a Math, a Num, a Span or a tuple of those),
    ``None`` rows are rules; ``header`` the column heads; ``align`` one of l/c/r per
    column."""

    align: str
    rows: Sequence
    header: Sequence | None = None


@dataclass(frozen=True)
class Para:
    """A paragraph of prose: parts (text, Math, Num)."""

    parts: tuple

    def __init__(self, *parts) -> None:
        object.__setattr__(self, "parts", parts)


@dataclass(frozen=True)
class Display:
    """Display math: ``lines`` of math-mode LaTeX (one equation per line, as ``gather*``);
    ``plain`` their Unicode form."""

    lines: tuple[str, ...]
    plain: tuple[str, ...] = ()


@dataclass(frozen=True)
class Fragment:
    """The blocks of one result's view, in order."""

    blocks: list = field(default_factory=list)

    def __add__(self, other: Fragment) -> Fragment:
        return Fragment([*self.blocks, *other.blocks])


# --- numbers ------------------------------------------------------------------------------

def _mantissa(value, digits: int, fmt: str) -> tuple[str, int | None]:
    """(mantissa, exponent or None) of a number formatted as asked."""
    if isinstance(value, bool):
        return ("true" if value else "false"), None
    if isinstance(value, int):
        return str(value), None
    v = float(value)
    if math.isnan(v):
        return "nan", None
    if math.isinf(v):
        return ("inf" if v > 0 else "-inf"), None
    s = format(v, fmt or f".{digits}g")
    m = re.fullmatch(r"(-?[\d.]+)e([+-]\d+)", s)
    if m:
        return m.group(1), int(m.group(2))
    return s, None


def number_tex(n: Num) -> str:
    """A number in math mode: ``1.5\\times 10^{-11}``, ``\\infty``, ``-6``."""
    mant, exp = _mantissa(n.value, n.digits, n.fmt)
    if mant in ("inf", "-inf"):
        body = r"\infty" if mant == "inf" else r"-\infty"
    elif mant == "nan":
        body = r"\text{nan}"
    else:
        body = mant if exp is None else rf"{mant}\times 10^{{{exp}}}"
    unit = {"°": r"^\circ", "": ""}.get(n.unit)
    if unit is None:
        return body + r"\ \text{" + _mathjax_text(n.unit.strip()) + "}"
    return body + unit


def complex_math(z: complex, digits: int = 10) -> Math:
    """a ± bi as math, each part a typeset number (``2.4\times 10^{-16}i``, not
    ``2.4e-16i``)."""
    re_, im = Num(z.real, digits), Num(abs(z.imag), digits)
    sign = "-" if z.imag < 0 else "+"
    return Math(f"{number_tex(re_)} {sign} {number_tex(im)}i",
                f"{number_plain(re_)} {sign} {number_plain(im)}i")


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def number_plain(n: Num) -> str:
    """A number as readable Unicode text: ``1.5×10⁻¹¹``, ``∞``, ``−6``."""
    mant, exp = _mantissa(n.value, n.digits, n.fmt)
    mant = {"inf": "∞", "-inf": "−∞"}.get(mant, mant).replace("-", "−")
    body = mant if exp is None else f"{mant}×10{str(exp).translate(_SUPERSCRIPT)}"
    return body + n.unit


_TEXT_SYMBOLS = {"−": "-", "–": "--", "—": "---", "≈": r"$\approx$", "≥": r"$\geq$", "≤": r"$\leq$",
                 "≠": r"$\neq$", "∪": r"$\cup$", "·": r"$\cdot$", "×": r"$\times$",
                 "→": r"$\to$", "…": r"\ldots{}", "²": r"$^2$", "³": r"$^3$", "√": r"$\surd$",
                 "∞": r"$\infty$", "°": r"$^\circ$", "±": r"$\pm$", "∈": r"$\in$"}


def text_to_latex(text: str) -> str:
    """Plain (Unicode) text as LaTeX prose: specials escaped, Greek letters and math signs
    as commands, what pdflatex cannot typeset dropped.

    >>> print(text_to_latex("ω ≈ 0.5 (50% of π/h)"))
    $\\omega$ $\\approx$ 0.5 (50\\% of $\\pi$/h)
    """
    out = []
    for ch in text.replace("**", "^"):
        if ch in "\\":
            out.append(r"\textbackslash{}")
        elif ch in "&%$#_{}":
            out.append("\\" + ch)
        elif ch in "^~":
            out.append(r"\^{}" if ch == "^" else r"\~{}")
        elif ch in _TEXT_SYMBOLS:
            out.append(_TEXT_SYMBOLS[ch])
        elif ch.isascii() or unicodedata.category(ch).startswith("L") and ord(ch) < 0x250 \
                and "GREEK" not in unicodedata.name(ch, ""):
            out.append(ch)
        elif "GREEK" in unicodedata.name(ch, ""):
            try:
                out.append(f"${latex_name(ch)}$")
            except InputError:
                continue
        # anything else (box drawing, CJK, …) is left out
    return "".join(out)


# --- the three writers ------------------------------------------------------------------

def _parts(cell) -> tuple:
    if isinstance(cell, tuple):
        return cell
    return (cell,)


def _latex_text(text: str) -> str:
    return text_to_latex(text)


def _latex_cell(cell) -> str:
    if isinstance(cell, Span):
        return rf"\multicolumn{{{cell.n}}}{{{cell.align}}}{{{_latex_cell(cell.cell)}}}"
    out = []
    for p in _parts(cell):
        if isinstance(p, Math):
            out.append(f"${p.tex}$")
        elif isinstance(p, Num):
            out.append(f"${number_tex(p)}$")
        elif p:
            out.append(_latex_text(str(p)))
    return "".join(out)


def _table_latex(t: Table) -> list[str]:
    lines = [r"\begin{tabular}{" + t.align + "}", r"\toprule"]
    if t.header is not None:
        lines += [" & ".join(_latex_cell(c) for c in t.header) + r" \\", r"\midrule"]
    for row in t.rows:
        lines.append(r"\midrule" if row is RULE else
                     " & ".join(_latex_cell(c) for c in row) + r" \\")
    return lines + [r"\bottomrule", r"\end{tabular}"]


def to_latex(frag: Fragment) -> str:
    """The booktabs LaTeX of a fragment (blocks separated by blank lines; prose after a
    table set off from its bottom rule)."""
    out = []
    previous = None
    for b in frag.blocks:
        if isinstance(b, Table):
            out.append("\n".join(_table_latex(b)))
        elif isinstance(b, Para):
            space = "\\smallskip " if isinstance(previous, Table | Para) else ""
            out.append(space + _latex_cell(b.parts))
        elif isinstance(b, Display):
            if len(b.lines) == 1:
                out.append(f"\\[ {b.lines[0]} \\]")
            else:
                out.append("\\begin{gather*}\n" + " \\\\ ".join(b.lines) + "\n\\end{gather*}")
        previous = b
    return "\n\n".join(out)


_MATHJAX_ESCAPES = {"\\": "", "{": r"\{", "}": r"\}", "%": r"\%", "&": r"\&", "#": r"\#",
                    "$": r"\$", "_": r"\_", "^": r"\^{}", "~": r"\~{}"}


def _mathjax_text(text: str) -> str:
    return "".join(_MATHJAX_ESCAPES.get(ch, ch) for ch in text)


def _mathjax_cell(cell) -> str:
    if isinstance(cell, Span):
        return _mathjax_cell(cell.cell)
    out = []
    for p in _parts(cell):
        if isinstance(p, Math):
            out.append(p.tex)
        elif isinstance(p, Num):
            out.append(number_tex(p))
        elif p:
            out.append(r"\text{" + _mathjax_text(str(p)) + "}")
    return " ".join(out)


def _width(t: Table) -> int:
    return len(re.sub(r"[^lcr]", "", t.align))


def _row_cells(row, width: int, writer) -> list[str]:
    cells = []
    for c in row:
        cells.append(writer(c))
        cells += [""] * ((c.n - 1) if isinstance(c, Span) else 0)
    return cells + [""] * (width - len(cells))


def to_mathjax(frag: Fragment) -> str:
    """Display math that MathJax 2.7 and 3 typeset: one ``$$\\begin{array}…$$`` per table
    (rules as ``\\hline``; every row ``width`` cells), prose as ``$$\\text{…}$$``."""
    parts = []
    for b in frag.blocks:
        if isinstance(b, Table):
            width = _width(b)
            rows = []
            if b.header is not None:
                rows += [" & ".join(_row_cells(b.header, width, _mathjax_cell)) + r" \\",
                         r"\hline"]
            for row in b.rows:
                rows.append(r"\hline" if row is RULE else
                            " & ".join(_row_cells(row, width, _mathjax_cell)) + r" \\")
            parts.append("$$\\begin{array}{" + re.sub(r"[^lcr]", "", b.align) + "}\n\\hline\n"
                         + "\n".join(rows) + "\n\\hline\n\\end{array}$$")
        elif isinstance(b, Para):
            body = _mathjax_cell(b.parts)
            if body:
                parts.append(f"$${body}$$")
        elif isinstance(b, Display):
            parts.append("$$\\begin{gathered}" + r" \\ ".join(b.lines) + "\\end{gathered}$$"
                         if len(b.lines) > 1 else f"$${b.lines[0]}$$")
    return "\n".join(parts)


def _html_cell(cell) -> str:
    if isinstance(cell, Span):
        return _html_cell(cell.cell)
    out = []
    for p in _parts(cell):
        if isinstance(p, Math):
            out.append(f'<span class="symstab-math" title="{html.escape(p.text())}">'
                       rf"\({html.escape(p.tex)}\)</span>")
        elif isinstance(p, Num):
            out.append(html.escape(number_plain(p)))
        elif p:
            out.append(html.escape(str(p)))
    return "".join(out)


def to_html(frag: Fragment, title, details: str) -> str:
    """An HTML view: the title (parts), every table as ``<table>``, prose as paragraphs,
    the plain-text rendering folded below (the whole result readable without MathJax)."""
    align = {"l": "left", "c": "center", "r": "right"}
    out = ['<div class="symstab-result">', f"<p><b>{_html_cell(title)}</b></p>"]
    for b in frag.blocks:
        if isinstance(b, Para):
            out.append(f"<p>{_html_cell(b.parts)}</p>")
        elif isinstance(b, Display):
            for tex, plain in zip(b.lines, b.plain or b.lines, strict=False):
                out.append(f"<p>{_html_cell(Math(tex, plain))}</p>")
        elif isinstance(b, Table):
            cols = re.sub(r"[^lcr]", "", b.align)
            out.append('<table style="border-collapse: collapse">')
            rows = ([("th", b.header)] if b.header is not None else []) + \
                [("td", r) for r in b.rows if r is not RULE]
            for tag, row in rows:
                cells, col = [], 0
                for c in row:
                    span = c.n if isinstance(c, Span) else 1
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


def to_plain(cell) -> str:
    """A cell (or title) as plain Unicode text."""
    out = []
    for p in _parts(cell.cell if isinstance(cell, Span) else cell):
        if isinstance(p, Math):
            out.append(p.text())
        elif isinstance(p, Num):
            out.append(number_plain(p))
        elif p:
            out.append(str(p))
    return "".join(out)
