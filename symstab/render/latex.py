r"""LaTeX views of results: booktabs tables, bmatrix matrices.

Every fragment compiles in a document that loads ``amsmath`` and ``booktabs``
(see :func:`document`).
"""

from __future__ import annotations

import re
import unicodedata

import sympy as sp

from ..errors import InputError
from ..options import checked
from . import RENDERERS, complex_text, latex_design, text
from .latex_math import latex_name, math

__all__ = ["render", "renderer_for", "render_inline", "document", "math", "latex_name",
           "typeset_numbers", "paper_document", "latex_document", "text_to_latex"]




def _l(x) -> str:
    return math(x)


def _var(t) -> str:
    return math(t.polynomial.var)


def _routh(t) -> str:
    width = max(len(r) for r in t.rows)
    eps_rows = {e.power for e in t.special if e.kind == "zero_pivot"}
    zero_rows = {e.power for e in t.special if e.kind == "zero_row"}
    lines = [r"\begin{tabular}{l" + "c" * width + "}", r"\toprule"]
    for k, row in zip(t.powers, t.rows, strict=True):
        cells = [f"${_l(c)}$" for c in row] + [""] * (width - len(row))
        mark = r"{}^{\ast}" if k in eps_rows else r"{}^{\prime}" if k in zero_rows else ""
        lines.append(f"${_var(t)}^{{{k}}}{mark}$ & " + " & ".join(cells) + r" \\")
    lines.append(r"\bottomrule")
    lines.append(r"\end{tabular}")
    notes = []
    if eps_rows:
        notes.append(r"$^{\ast}$ zero pivot replaced by $\varepsilon \to 0^{+}$")
    if zero_rows:
        notes.append(r"$^{\prime}$ row of zeros replaced by the derivative of the "
                     r"auxiliary polynomial")
    if t.verdict is not None:
        notes.append(f"verdict: {t.verdict}")
    if t.conditions is not None:
        notes.append("stable iff " + ", ".join(f"${_l(f)} > 0$" for f in t.conditions.factors))
    return "\n".join(lines) + "".join("\n\n" + n for n in notes)


def _hurwitz(h) -> str:
    mat = _l(h.matrix).replace(r"\left[\begin{matrix}", r"\begin{bmatrix}").replace(
        r"\end{matrix}\right]", r"\end{bmatrix}")
    minors = r",\quad ".join(rf"\Delta_{{{k}}} = {_l(d)}" for k, d in
                             enumerate(h.minors, start=1))
    out = rf"$H = {mat}$" + "\n\n" + rf"${minors}$"
    if h.verdict is not None:
        out += f"\n\nverdict: {h.verdict}"
    return out


def _conditions(c) -> str:
    body = r" \\ ".join(f"{_l(f)} > 0" for f in c.factors)
    return r"\begin{gather*}" + "\n" + body + "\n" + r"\end{gather*}"


def _jury(t) -> str:
    n = t.polynomial.degree
    width = max(len(r) for r in t.rows)
    lines = [r"\begin{tabular}{l" + "r" * width + "r}", r"\toprule",
             " & ".join(["row", *[""] * width, r"$T_k(1)$"]) + r" \\", r"\midrule"]
    for k, (row, v) in enumerate(zip(t.rows, t.values_at_one, strict=True)):
        cells = [f"${_l(c)}$" for c in row] + [""] * (width - len(row))
        lines.append(" & ".join([f"$T_{{{n - k}}}$", *cells, f"${_l(v)}$"]) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def _mimo_nyquist(r) -> str:
    N = "--" if r.encirclements is None else str(r.encirclements)
    Z = "--" if r.closed_loop_right is None else str(r.closed_loop_right)
    lines = [r"\begin{tabular}{ll}", r"\toprule",
             rf"open-loop poles $\varphi_{{ol}}$ & ${_l(r.open_loop_poles.as_expr())}$ \\",
             rf"closed loop $\varphi_{{cl}}$ & ${_l(r.closed_loop.as_expr())}$ \\",
             rf"$P$ (open loop, right) & {r.open_loop_right} \\",
             rf"$N$ (encirclements of 0 by $\det(I + LK)$) & {N} \\",
             rf"$Z = P - N$ & {Z} \\",
             rf"verdict & {r.verdict} \\", r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def _region2d(r) -> str:
    k1, k2 = r.params
    (_, _), (c, d) = r.bounds
    lines = [r"\begin{tabular}{lllr}", r"\toprule",
             f"${_l(k1)}$ & ${_l(k2)}$ & sample & right \\\\", r"\midrule"]
    for cell in r.cells:
        lo = text.section_text(cell.lower, k2, c, latex=True)
        hi = text.section_text(cell.upper, k2, d, latex=True)
        lines.append(f"${_l(cell.k1[0])} < {_l(k1)} < {_l(cell.k1[1])}$ & "
                     f"${lo} < {_l(k2)} < {hi}$ & "
                     f"$({_l(cell.sample[0])}, {_l(cell.sample[1])})$ & {cell.right} \\\\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def _verification_row(c) -> list[str]:
    """One row saying how the count was obtained (the engine's internals — pieces,
    enclosures, margins — stay in the certificate's own table, text and JSON)."""
    if c.method == "ode":
        return [rf"verification & the paper's ODE (3), {c.bits}-bit arithmetic \\"]
    if c.method == "cauchy":
        return [r"verification & exact (Cauchy index), no sampling \\"]
    what = "exact" if c.exact else "certified ball arithmetic"
    return [rf"verification & {what} \\"]


def _certificate_rows(c) -> list[str]:
    if c.method == "ode":
        return [rf"method & ODE (3), {c.bits} bits \\",
                rf"$m$ & ${c.turns[0]:.6g} \ldots {c.turns[1]:.6g}$ \\",
                rf"margin & {c.margin:.3g} \\"]
    if c.method == "cauchy":
        return [r"method & exact inertia (Cauchy index), no sampling \\",
                rf"$m$ & {c.quarters} \\"]
    return [rf"method & certified ({c.backend} balls, {c.bits} bits) \\",
            rf"quarter turns & {c.quarters}{' (exact)' if c.exact else ''} \\",
            rf"pieces & {len(c.pieces)} \\",
            rf"enclosures & {c.evaluations} \\",
            rf"margin & {c.margin:.3g} \\"]


def _two_column(rows: list[str]) -> str:
    """A booktabs ``ll`` table of label & value rows (each ending in \\)."""
    return "\n".join([r"\begin{tabular}{ll}", r"\toprule", *rows, r"\bottomrule",
                      r"\end{tabular}"])


def _certificate(c) -> str:
    return _two_column(_certificate_rows(c))


def _mikhailov(m) -> str:
    rows = [rf"polynomial & ${_l(m.polynomial.as_expr())}$ \\", rf"degree $n$ & {m.n} \\"]
    if m.on_axis:
        rows.append(r"zeros on the axis & $\omega = "
                    + ", ".join(_l(w) for w in m.on_axis) + r"$ \\")
    else:
        rows += [rf"$\Delta \arg f(i\omega)$ & ${_l(m.angle)}$ \\",
                 rf"$m$ & {m.turns} \\", rf"right-half-plane roots & {m.right} \\"]
    if m.certificate is not None:
        rows += _verification_row(m.certificate)
    rows.append(rf"verdict & {m.verdict} \\")
    return _two_column(rows)


def _interlacing(r) -> str:
    lines = [r"\begin{tabular}{lll}", r"\toprule", r"part & root $\omega$ & value \\",
             r"\midrule"]
    for lab, w in r.sequence:
        lines.append(rf"${lab}$ & ${_l(w)}$ & {float(w):.6g} \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    head = rf"$u(\omega) = {_l(r.u)}$, \quad $v(\omega) = {_l(r.v)}$"
    tail = f"roots alternate: {'yes' if r.alternate else 'no'}; verdict: {r.verdict}"
    return head + "\n\n" + "\n".join(lines) + "\n\n" + tail


def _nyquist(r) -> str:
    rows = [rf"open loop & ${_l(r.gain * r.open_loop.as_expr())}$ \\",
            rf"open-loop right-half-plane poles $k$ & {r.open_loop_right} \\"]
    if r.open_loop_axis:
        rows.append(r"axis poles (indented to the right) & $\omega = "
                    + ", ".join(_l(w) for w in r.open_loop_axis) + r"$ \\")
    if r.closed_loop_axis:
        rows.append(r"closed-loop axis roots & $\omega = "
                    + ", ".join(_l(w) for w in r.closed_loop_axis) + r"$ \\")
    else:
        rows.append(rf"encirclements of $-1$ (ccw) & {r.encirclements} \\")
    if r.closed_loop_right is not None:
        rows.append(rf"closed-loop right-half-plane roots $Z$ & {r.closed_loop_right} \\")
    if r.omega_cut is not None:
        rows.append(rf"exact tail past $\Omega$ & ${_l(r.omega_cut)}$ \\")
    if r.certificate is not None:
        rows += _verification_row(r.certificate)
    rows.append(rf"verdict & {r.verdict} \\")
    return _two_column(rows)


def _bode(b) -> str:
    w = b.omega
    return (_margins(b.margins) + "\n\n" + f"frequency response at {len(w)} frequencies, "
            rf"$\omega$ from {w[0]:.4g} to {w[-1]:.4g} rad/s")


def _margins(m) -> str:
    import math

    lines = [r"\begin{tabular}{lrr}", r"\toprule",
             r"crossover & $\omega$ & margin \\", r"\midrule"]
    unwrapped = m.unwrapped_phase_margins or m.phase_margins
    for w, pm, pu in zip(m.gain_crossovers, m.phase_margins, unwrapped, strict=True):
        extra = rf" (unwrapped ${pu:.4f}^\circ$)" if abs(pu - pm) > 1e-9 else ""
        lines.append(rf"gain & {w:.10g} & ${pm:.4f}^\circ${extra} \\")
    for w, g in zip(m.phase_crossovers, m.gain_margins, strict=True):
        lines.append(rf"phase & {w:.10g} & {g:.8g} ({20 * math.log10(g):.3f} dB) \\")
    dm = f"{m.delay_margin:.10g}" if m.delay_margin is not None else "--"
    lines += [r"\midrule", rf"delay margin & & {dm} \\"]
    if m.modulus_margin is not None:
        w = m.modulus_margin_frequency
        at = r"$\infty$" if w == math.inf else f"{w:.10g}"
        lines.append(rf"modulus margin $\min|1 + L|$ & {at} & {m.modulus_margin:.8g} \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def _delay_margin(r) -> str:
    import math as _m

    if r.crossing is None:
        value = r"\infty" if r.value == _m.inf else "0"
        why = "no root ever crosses" if r.value == _m.inf else \
            "not asymptotically stable at $\\tau = 0$"
        return "\n".join([r"\begin{tabular}{lr}", r"\toprule",
                          rf"delay margin & ${value}$ \\", rf"reason & {why} \\",
                          r"\bottomrule", r"\end{tabular}"])
    c = r.crossing
    fr = c.frequency
    return "\n".join([r"\begin{tabular}{lr}", r"\toprule",
                      rf"delay margin $\tau^*$ & {c.value:.12g} \\",
                      rf"crossing frequency $\omega$ & {fr.value:.12g} \\",
                      rf"angle $\theta$ & {sum(fr.theta_bounds) / 2:.12g} \\",
                      rf"turns $m$ & {c.m} \\",
                      r"\bottomrule", r"\end{tabular}"])


def _delay_intervals(r) -> str:
    lines = [r"\begin{tabular}{rrl}", r"\toprule",
             rf"${_l(r.tau)}$ from & to & right-half-plane roots \\", r"\midrule"]
    for lo, hi, n in r.intervals:
        lines.append(rf"{lo:.10g} & {hi:.10g} & {n}{' (stable)' if n == 0 else ''} \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def _delay_region(r) -> str:
    t1, t2 = r.taus
    lines = [r"\begin{tabular}{rrrr}", r"\toprule",
             rf"${_l(t1)}$ & ${_l(t2)}$ & right-half-plane roots & area \\", r"\midrule"]
    for cell in sorted(r.cells, key=lambda x: (x.right, -x.area))[:40]:
        lines.append(rf"{float(cell.sample[0]):.6g} & {float(cell.sample[1]):.6g} & "
                     rf"{cell.right}{' (stable)' if cell.right == 0 else ''} & "
                     rf"{100 * cell.area:.1f}\,\% \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def _roots(r) -> str:
    import mpmath

    lines = [r"\begin{tabular}{rr}", r"\toprule", r"$\operatorname{Re}\lambda$ & "
             r"$\operatorname{Im}\lambda$ \\", r"\midrule"]
    for z in r.roots:
        lines.append(f"{mpmath.nstr(z.real, 15)} & {mpmath.nstr(z.imag, 15)} \\\\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def _monodromy(m) -> str:
    B = m.matrix
    body = r" \\ ".join(" & ".join(f"{x:.10g}" for x in row) for row in B)
    return rf"$B = \begin{{pmatrix}} {body} \end{{pmatrix}}$ (error $\approx {m.error:.1e}$)"


def _floquet(f) -> str:
    lines = [r"\begin{tabular}{lrr}", r"\toprule",
             r"multiplier $\rho$ & $|\rho|$ & error estimate \\", r"\midrule"]
    for r, d in zip(f.multipliers, f.errors, strict=True):
        lines.append(rf"${complex_text(r)}$ & {abs(r):.10g} & {d:.1e} \\")
    lines.append(r"\midrule")
    if f.winding is not None:
        lines.append(rf"roots inside $|\rho| = 1$ (winding) & {f.winding} & \\")
    lines += [rf"verdict & \multicolumn{{2}}{{r}}{{{f.verdict}}} \\", r"\bottomrule",
              r"\end{tabular}"]
    return "\n".join(lines)


def _margin(m) -> str:
    lo, hi = (float(x) for x in m.bracket)
    if m.sense == "discrete":
        rows = [rf"$\max|\rho|$ & {m.radius:.12g} \\",
                rf"certified bracket & $[{lo:.15g},\ {hi:.15g}]$ \\"]
        rows.append(rf"instability measure $R_0 - 1$ & {m.instability_measure:.12g} \\"
                    if m.instability_measure is not None else
                    rf"stability margin $r_0$ & {m.radius:.12g} \\")
    else:
        rows = [rf"$\max\operatorname{{Re}}\lambda$ & {m.abscissa:.12g} \\",
                rf"certified bracket & $[{lo:.15g},\ {hi:.15g}]$ \\"]
        if m.degree is not None:
            rows.append(rf"stability degree & {m.degree:.12g} \\")
    rows.append(rf"verdict & {m.verdict} \\")
    return _two_column(rows)


def _reduction(r) -> str:
    return _two_column([
        rf"delay & $\tau(t) = {_l(r.tau)}$ \\",
        rf"order & {r.order} \\",
        rf"reduced equation & ${_l(r.equation)} = 0$ \\",
        rf"first dropped term & ${_l(r.dropped)}$ \\",
        rf"error estimate (not a bound) & {r.error_estimate:.3g} \\"])


def _delay_check(c) -> str:
    return _two_column([rf"Taylor reduction & {c.reduction} \\",
                        rf"semi-discretisation & {c.direct} \\",
                        rf"spectral radius & {c.spectral_radius:.6g} $\pm$ {c.error:.1e} \\",
                        rf"agree & {'yes' if c.agree else 'no'} \\"])


def _delay_floquet(d) -> str:
    return _two_column([rf"spectral radius & {d.spectral_radius:.10g} $\pm$ {d.error:.1e} \\",
                        rf"steps per period & {d.steps} \\",
                        rf"verdict & {d.verdict or 'undecided'} \\"])


def _chart(c) -> str:
    n1, n2 = c.names
    rows = [rf"${n1}$ & $[{c.x[0]:.6g}, {c.x[-1]:.6g}]$, {len(c.x)} points \\",
            rf"${n2}$ & $[{c.y[0]:.6g}, {c.y[-1]:.6g}]$, {len(c.y)} points \\"]
    for k, name in ((0, "asymptotically stable"), (1, "marginally stable"), (2, "unstable")):
        rows.append(rf"{name} & {int((c.verdicts == k).sum())} \\")
    rows.append(rf"undecided & {c.undecided} \\")
    return _two_column(rows)


_NUMBER = re.compile(r"(?<![\w.\\{^_])(-?\d+(?:\.\d+)?)(?:e([+-]?\d+))?(?![\w.])")


def _typeset(text: str) -> str:
    """Numbers in prose as math: ``-6`` → ``$-6$``, ``1.0e-11`` → ``$1.0\times10^{-11}$``."""
    def one(m):
        mant, exp = m.group(1), m.group(2)
        body = mant if exp is None else rf"{mant}\times10^{{{int(exp)}}}"
        return f"${body}$"
    return _NUMBER.sub(one, text)


def typeset_numbers(fragment: str) -> str:
    r"""Every number outside math (in table cells and prose) typeset as math; the table
    structure (column specs, ``\multicolumn`` arguments) untouched.

    >>> print(typeset_numbers("gain & -6 & 1.0e-11"))
    gain & $-6$ & $1.0\times10^{-11}$
    """
    out = []
    display = False  # inside a display-math environment (gather*, align*, …)
    for line in fragment.split("\n"):
        if re.match(r"\s*\\begin\{(gather|align|equation|multline)", line):
            display = True
        if display:
            out.append(line)
            display = not re.match(r"\s*\\end\{(gather|align|equation|multline)", line)
            continue
        if line.lstrip().startswith("\\") and not line.lstrip().startswith("\\multicolumn"):
            out.append(line)  # \begin{tabular}{lrr}, \toprule, …
            continue
        parts = []
        for k, piece in enumerate(re.split(r"(?<!\\)\$", line)):
            if k % 2:  # inside $…$
                parts.append(piece)
                continue
            m = re.match(r"(\s*\\multicolumn\{\d+\}\{[^}]*\}\{)(.*)", piece)
            parts.append(m.group(1) + _typeset(m.group(2)) if m else _typeset(piece))
        out.append("$".join(parts))
    return "\n".join(out).replace("$$", "")


def render(obj) -> str:
    """The LaTeX fragment of a result object (or a sympy Set)."""
    if isinstance(obj, sp.Basic):
        return f"${_l(obj)}$"
    return typeset_numbers(renderer_for(type(obj).__name__)(obj))


def renderer_for(kind: str):
    """The LaTeX renderer of a result kind (here, or in :mod:`.latex_design`)."""
    name = RENDERERS[kind]
    return globals().get(name) or getattr(latex_design, name.lstrip("_"))


def render_inline(obj) -> str:
    """For notebooks: the LaTeX of the result in math mode where it is math."""
    kind = type(obj).__name__
    if kind == "Conditions":
        return "$" + r",\ ".join(f"{_l(f)} > 0" for f in obj.factors) + "$"
    if kind == "HurwitzMatrix":
        return "$" + _l(obj.matrix) + "$"
    return render(obj)


_PREAMBLE = ("\\documentclass{article}\n\\usepackage[utf8]{inputenc}\n"
             "\\usepackage{amsmath}\n\\usepackage{amssymb}\n\\usepackage{booktabs}\n"
             "\\usepackage{graphicx}\n\\usepackage[margin=2cm]{geometry}\n")


def _table_env(tex: str, caption: str, label: str) -> str:
    """A result's fragment as a floating table: the tabular (scaled to the text width when
    wider), the notes after it, the caption and the label."""
    body = tex
    if r"\begin{tabular}" in tex:
        start, end = tex.index(r"\begin{tabular}"), tex.index(r"\end{tabular}") + 13
        body = (tex[:start] + "\\resizebox{\\ifdim\\width>\\linewidth\\linewidth"
                "\\else\\width\\fi}{!}{" + tex[start:end] + "}" + tex[end:])
    return ("\\begin{table}[htbp]\n\\centering\n" + body + f"\n\\caption{{{caption}}}"
            f"\\label{{{label}}}\n\\end{{table}}")


def paper_document(parts: list[tuple], title: str) -> str:
    """A complete document from (\"section\", title, text), (\"table\", name, tex, caption),
    (\"figure\", name, caption) and (\"text\", tex) parts: sections, floating tables and
    figures (``name.pdf``) with captions and labels ``tab:name`` / ``fig:name``."""
    out = [_PREAMBLE, f"\\title{{{title}}}\n\\date{{}}\n\\begin{{document}}\n\\maketitle\n"]
    for part in parts:
        kind = part[0]
        if kind == "section":
            out.append(f"\\section{{{part[1]}}}\n{part[2]}\n")
        elif kind == "table":
            out.append(_table_env(part[2], part[3], f"tab:{part[1]}") + "\n")
        elif kind == "figure":
            out.append("\\begin{figure}[htbp]\n\\centering\n\\includegraphics[width="
                       f"\\linewidth]{{{part[1]}.pdf}}\n\\caption{{{part[2]}}}"
                       f"\\label{{fig:{part[1]}}}\n\\end{{figure}}\n")
        else:
            out.append(part[1] + "\n")
    out.append("\\end{document}\n")
    return "\n".join(out)


@checked
def latex_document(*results: object, title: str | None = None,
                   captions: list[str] | None = None) -> str:
    r"""A complete LaTeX document of results — each a floating table with a caption and
    the label ``tab:1``, ``tab:2``, … — for a paper or a report.

    Parameters
    ----------
    results : result objects (anything with ``to_latex``), or strings (LaTeX prose)
    title : str, optional
    captions : sequence of str, optional
        One per result (default: what the result is, from its text view).

    Returns
    -------
    str
        Compiles with pdflatex (amsmath, booktabs, graphicx).

    Examples
    --------
    >>> import symstab
    >>> tex = symstab.latex_document(symstab.routh("s^3 + 3s^2 + 3s + 1"), title="Routh")
    >>> r"\label{tab:1}" in tex and tex.rstrip().endswith(r"\end{document}")
    True
    """
    if title is not None and not isinstance(title, str):
        raise InputError(f"title must be a string (LaTeX), got {type(title).__name__}",
                         value=title)
    if captions is not None and (isinstance(captions, str) or not isinstance(
            captions, list | tuple) or not all(isinstance(c, str) for c in captions)):
        raise InputError("captions must be a list of strings (LaTeX), one per result",
                         value=captions)
    count = sum(1 for item in results if not isinstance(item, str))
    if captions is not None and len(captions) != count:
        raise InputError(f"captions: {len(captions)} given for {count} results",
                         value=captions)
    parts: list[tuple] = []
    k = 0
    for item in results:
        if isinstance(item, str):
            parts.append(("text", item))
            continue
        if type(item).__name__ not in RENDERERS:
            raise InputError(f"latex_document takes symstab results and LaTeX strings, not a "
                             f"{type(item).__name__}", value=item)
        k += 1
        cap = captions[k - 1] if captions is not None else _default_caption(item)
        parts.append(("table", str(k), item.to_latex(), cap))
    head = title or "symstab results"
    return paper_document(parts, head)


_TEXT_SYMBOLS = {"−": "-", "–": "--", "≈": r"$\approx$", "≥": r"$\geq$", "≤": r"$\leq$",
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


def _default_caption(result) -> str:
    own = getattr(latex_design, "caption_" + type(result).__name__, None)
    if own is not None:
        return own(result)
    return text_to_latex(text.render(result).split("\n", 1)[0])


def document(*fragments: str) -> str:
    """A complete LaTeX document holding the fragments (for papers and tests)."""
    body = "\n\n\\bigskip\n\n".join(fragments)
    return ("\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{booktabs}\n"
            "\\usepackage[margin=1cm,landscape]{geometry}\n"
            "\\begin{document}\n" + body + "\n\\end{document}\n")
