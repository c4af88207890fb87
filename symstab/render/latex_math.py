"""LaTeX of symbols and expressions: every name typeset, non-ASCII letters included."""

from __future__ import annotations

import re
import unicodedata

import sympy as sp

from ..errors import InputError, shown

__all__ = ["latex_name", "math"]

_GREEK_NAMES = {"lamda": "lambda", "final sigma": "varsigma", "theta symbol": "vartheta",
                "phi symbol": "varphi", "rho symbol": "varrho", "pi symbol": "varpi",
                "lunate epsilon symbol": "epsilon", "kappa symbol": "varkappa"}


_ASCII_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*'*")


def latex_name(name: str) -> str:
    r"""The LaTeX of a symbol name, non-ASCII letters included: Greek letters become their
    commands (``α₁`` was read as ``α1``: ``lpha_{1}``), Latin letters with diacritics
    ``	ext{…}``; a character LaTeX cannot typeset (CJK, Cyrillic, symbols) is refused
    rather than written raw into a document that will not compile.

    Names are typeset from a whitelist — letters, digits, underscores (subscripts),
    Greek — and anything else (a backslash, braces, ``%``, ``$``, ``#``, ``&``, ``^``,
    ``~``, spaces) is refused: a sympy ``Symbol("\\input{x}")`` never reaches a document
    as markup.

    >>> latex_name("α1"), latex_name("ß"), latex_name("K")
    ('\\alpha_{1}', '\\text{ß}', 'K')
    """
    if name.isascii():
        if not _ASCII_NAME.fullmatch(name):
            raise InputError(f"the symbol name {shown(name)} is not typeset: names are letters, "
                             "digits and underscores (Greek letters included); rename the "
                             "symbol", value=name)
        return sp.latex(sp.Symbol(name))
    ascii_name, texts = [], []
    for ch in name:
        if ch.isascii():
            ascii_name.append(ch)
            continue
        uname = unicodedata.name(ch, "").lower()
        m = re.fullmatch(r"greek (small|capital) letter (.+)", uname) or \
            re.fullmatch(r"greek ()(.+)", uname)
        if m and m.group(2) in _GREEK_NAMES or m and re.fullmatch(r"[a-z]+", m.group(2)):
            letter = _GREEK_NAMES.get(m.group(2), m.group(2))
            ascii_name.append(letter.capitalize() if m.group(1) == "capital" else letter)
        elif ch.isalpha() and 0xC0 <= ord(ch) <= 0x17F:
            texts.append(ch)
        else:
            raise InputError(f"the name {shown(name)} has the character {shown(ch)}, which "
                             "LaTeX cannot typeset here: rename the symbol (ASCII or Greek)",
                             value=name)
    if texts:  # a name with Latin-1 letters: upright text, as typed
        return r"\text{" + name + "}"
    return sp.latex(sp.Symbol("".join(ascii_name)))


_PLAIN_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")  # sympy's own LaTeX is right for these


def math(x, order: str | None = None, fold: bool = False) -> str:
    """sympy's LaTeX of x with every symbol name typeset by :func:`latex_name`
    (``order="none"``: the terms as built, e.g. highest degree first; ``fold``: short
    fractions as ``a / b``, readable in a table row, where ``\frac`` is set tiny)."""
    if not isinstance(x, sp.Basic):
        return sp.latex(x)
    opts: dict = {} if order is None else {"order": order}
    if fold:
        opts["fold_short_frac"] = True
    names = {s: latex_name(s.name) for s in x.free_symbols
             if isinstance(s, sp.Symbol) and not (s.name.isascii() and
                                                  _PLAIN_NAME.fullmatch(s.name))}
    for s in x.free_symbols:  # one epsilon glyph in tables and notes: ε
        if isinstance(s, sp.Symbol) and s.name == "epsilon":
            names[s] = r"\varepsilon"
    return sp.latex(x, symbol_names=names, **opts) if names else sp.latex(x, **opts)
