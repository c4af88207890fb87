"""Notebook views: display math that MathJax typesets, and HTML tables.

Both are written from the result's table model (:mod:`.blocks`, built by
:func:`.latex.fragment`), never by re-parsing LaTeX: ``text/latex`` is one MathJax
``array`` per table (MathJax has no ``tabular``, booktabs rules or ``\\multicolumn``),
``text/html`` an HTML ``<table>`` with math in ``\\( … \\)`` for the notebook's MathJax,
its plain form beside it, and the text view folded below.  The heading is math too.
"""

from __future__ import annotations

import sympy as sp

from . import latex, text
from .blocks import SYSTEM_FIELDS, Fragment, Para, m, model_math, to_html, to_mathjax

__all__ = ["notebook_latex", "notebook_html", "heading"]



def _shown(obj):
    """(text, math) pairs of the system a result is about, as its heading may show it."""
    gain = getattr(obj, "gain", None)
    for name in SYSTEM_FIELDS:
        v = getattr(obj, name, None)
        if v is None or not hasattr(v, "as_expr"):
            continue
        expr = v.as_expr()
        if isinstance(gain, sp.Basic) and gain.is_number and gain != 1:
            yield sp.sstr(gain * expr), m(gain * expr)
        elif isinstance(gain, sp.Symbol):
            both = sp.Mul(gain, expr, evaluate=False)
            yield sp.sstr(both), m(both)
        yield str(v), model_math(v)
        yield sp.sstr(expr), m(expr)


def heading(obj) -> tuple:
    """The first line of the text view with the system in it as math (not sympy's
    ``s**4 + 6*s**3``): parts for :func:`.blocks.to_html`."""
    title = text.render(obj).split("\n", 1)[0]
    for shown, math in _shown(obj):
        if len(shown) > 1 and shown in title:
            before, after = title.split(shown, 1)
            return (before, math, after)
    return (title.replace("**", "^"),)


def notebook_latex(obj) -> str:
    """``_repr_latex_``: the heading and the result's table model as display math."""
    return to_mathjax(Fragment([Para(*heading(obj))]) + latex.fragment(obj))


def notebook_html(obj) -> str:
    """``_repr_html_``: the result as an HTML table, readable with or without MathJax."""
    return to_html(latex.fragment(obj), heading(obj), text.render(obj))
