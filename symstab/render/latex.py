r"""LaTeX views of results: booktabs tables, bmatrix matrices.

Every fragment compiles in a document that loads ``amsmath`` and ``booktabs``
(see :func:`document`).
"""

from __future__ import annotations

import sympy as sp

from ..errors import InputError
from ..options import checked
from . import RENDERERS, latex_design, latex_dynamics, text
from .blocks import (
    FLOATS_AS_TYPED,
    RULE,
    SYSTEM_FIELDS,
    Display,
    Fragment,
    Math,
    Num,
    Para,
    Span,
    Table,
    complex_math,
    m,
    plain,
    text_to_latex,
    to_latex,
)
from .latex_math import latex_name, math

__all__ = ["render", "renderer_for", "fragment", "document", "math", "m", "latex_name",
           "paper_document", "latex_document", "text_to_latex"]




def _l(x) -> str:
    return math(x)


def _var(t) -> Math:
    return m(t.polynomial.var)


def _pair(label, value) -> list:
    """A label & value row."""
    return [label, value]


def _two_column(rows: list) -> Table:
    return Table("ll", rows)


def _routh(t) -> Fragment:
    width = max(len(r) for r in t.rows)
    eps_rows = {e.power for e in t.special if e.kind == "zero_pivot"}
    zero_rows = {e.power for e in t.special if e.kind == "zero_row"}
    rows = []
    for k, row in zip(t.powers, t.rows, strict=True):
        mark = r"{}^{\ast}" if k in eps_rows else r"{}^{\prime}" if k in zero_rows else ""
        head = Math(f"{_var(t).tex}^{{{k}}}{mark}", f"{_var(t).plain}^{k}")
        rows.append([head, *(m(c) for c in row), *[""] * (width - len(row))])
    out = [Table("l" + "c" * width, rows)]
    if eps_rows:
        out.append(Para(Math(r"^{\ast}", "*"), r" zero pivot replaced by ",
                        Math(r"\varepsilon \to 0^{+}", "ε → 0+")))
    if zero_rows:
        out.append(Para(Math(r"^{\prime}", "'"), " row of zeros replaced by the derivative "
                        "of the auxiliary polynomial"))
    if t.verdict is not None:
        out.append(Para(f"verdict: {t.verdict}"))
    if t.conditions is not None:
        parts: list = ["stable iff "]
        for k, f in enumerate(t.conditions.factors):
            parts += ([", "] if k else []) + [Math(f"{_l(f)} > 0", f"{plain(f)} > 0")]
        out.append(Para(*parts))
    return Fragment(out)


def _hurwitz(h) -> Fragment:
    mat = _l(h.matrix).replace(r"\left[\begin{matrix}", r"\begin{bmatrix}").replace(
        r"\end{matrix}\right]", r"\end{bmatrix}")
    minors = r",\quad ".join(rf"\Delta_{{{k}}} = {_l(d)}" for k, d in
                             enumerate(h.minors, start=1))
    out = [Display((f"H = {mat}",), (f"H = {plain(h.matrix.tolist())}",)),
           Display((minors,), (", ".join(f"Δ{k} = {plain(d)}" for k, d in
                                         enumerate(h.minors, start=1)),))]
    if h.verdict is not None:
        out.append(Para(f"verdict: {h.verdict}"))
    return Fragment(out)


def _conditions(c) -> Fragment:
    return Fragment([Display(tuple(f"{_l(f)} > 0" for f in c.factors),
                             tuple(f"{plain(f)} > 0" for f in c.factors))])


def _jury(t) -> Fragment:
    n = t.polynomial.degree
    width = max(len(r) for r in t.rows)
    rows = [[Math(f"T_{{{n - k}}}", f"T{n - k}"), *(m(c) for c in row),
             *[""] * (width - len(row)), m(v)]
            for k, (row, v) in enumerate(zip(t.rows, t.values_at_one, strict=True))]
    return Fragment([Table("l" + "r" * width + "r", rows,
                           header=["row", *[""] * width, Math("T_k(1)", "T_k(1)")])])


def _mimo_nyquist(r) -> Fragment:
    N = "—" if r.encirclements is None else Num(r.encirclements)
    Z = "—" if r.closed_loop_right is None else Num(r.closed_loop_right)
    return Fragment([_two_column([
        [("open-loop poles ", Math(r"\varphi_{ol}", "φ_ol")), m(r.open_loop_poles.as_expr())],
        [("closed loop ", Math(r"\varphi_{cl}", "φ_cl")), m(r.closed_loop.as_expr())],
        [(Math("P", "P"), " (open loop, right)"), Num(r.open_loop_right)],
        [(Math("N", "N"), " (encirclements of 0 by ", Math(r"\det(I + LK)", "det(I + LK)"),
          ")"), N],
        [Math("Z = P - N", "Z = P − N"), Z],
        ["verdict", str(r.verdict)]])])


def _region2d(r) -> Fragment:
    k1, k2 = r.params
    (_, _), (c, d) = r.bounds
    rows = []
    for cell in r.cells:
        lo = text.section_text(cell.lower, k2, c, latex=True)
        hi = text.section_text(cell.upper, k2, d, latex=True)
        lo_t = text.section_text(cell.lower, k2, c)
        hi_t = text.section_text(cell.upper, k2, d)
        rows.append([Math(f"{_l(cell.k1[0])} < {_l(k1)} < {_l(cell.k1[1])}",
                          f"{plain(cell.k1[0])} < {k1} < {plain(cell.k1[1])}"),
                     Math(f"{lo} < {_l(k2)} < {hi}", f"{lo_t} < {k2} < {hi_t}"),
                     Math(f"({_l(cell.sample[0])}, {_l(cell.sample[1])})",
                          f"({cell.sample[0]}, {cell.sample[1]})"),
                     (Num(cell.right), " (stable)" if cell.stable else "")])
    return Fragment([Table("lllr", rows, header=[m(k1), m(k2), "sample", r.count_label])])


def _verification(c) -> Para:
    """How the count was obtained, as a note under the table (the engine's internals —
    pieces, enclosures, margins — stay in the certificate's own table, text and JSON)."""
    if c.method == "ode":
        return Para("Verification: the paper's ODE (3) in ", Num(c.bits), "-bit arithmetic.")
    if c.method == "cauchy":
        return Para("Verification: exact (Cauchy index), no sampling.")
    return Para("Verification: " + ("exact." if c.exact else "certified ball arithmetic."))


def _certificate(c) -> Fragment:
    if c.method == "ode":
        rows = [["method", ("ODE (3), ", Num(c.bits), " bits")],
                [Math("m", "m"), (Num(c.turns[0], 6), Math(r"\ldots", "…"), Num(c.turns[1], 6))],
                ["margin", Num(c.margin, 3)]]
    elif c.method == "cauchy":
        rows = [["method", "exact inertia (Cauchy index), no sampling"],
                [Math("m", "m"), Num(c.quarters)]]
    else:
        rows = [["method", f"certified ({c.backend} balls, {c.bits} bits)"],
                ["quarter turns", (Num(c.quarters), " (exact)" if c.exact else "")],
                ["pieces", Num(len(c.pieces))], ["enclosures", Num(c.evaluations)],
                ["margin", Num(c.margin, 3)]]
    return Fragment([_two_column(rows)])


def _mikhailov(r) -> Fragment:
    rows = [["polynomial", m(r.polynomial.as_expr())], [("degree ", Math("n", "n")), Num(r.n)]]
    if r.on_axis:
        rows.append(["zeros on the axis", Math(r"\omega = " + ", ".join(
            _l(w) for w in r.on_axis), "ω = " + ", ".join(plain(w) for w in r.on_axis))])
    else:
        rows += [[Math(r"\Delta \arg f(i\omega)", "Δ arg f(iω)"), m(r.angle)],
                 [Math("m", "m"), Num(r.turns)], ["right-half-plane roots", Num(r.right)]]
    rows.append(["verdict", str(r.verdict)])
    notes = [_verification(r.certificate)] if r.certificate is not None else []
    return Fragment([_two_column(rows), *notes])


def _interlacing(r) -> Fragment:
    rows = [[Math(lab, lab), m(w), Num(float(w), 6)] for lab, w in r.sequence]
    return Fragment([
        Para(Math(rf"u(\omega) = {_l(r.u)}", f"u(ω) = {plain(r.u)}"), ",  ",
             Math(rf"v(\omega) = {_l(r.v)}", f"v(ω) = {plain(r.v)}")),
        Table("lll", rows, header=["part", ("root ", Math(r"\omega", "ω")), "value"]),
        Para(f"roots alternate: {'yes' if r.alternate else 'no'}; verdict: {r.verdict}")])


def _nyquist(r) -> Fragment:
    rows = [["open loop", m(r.gain * r.open_loop.as_expr())],
            [("open-loop right-half-plane poles ", Math("k", "k")), Num(r.open_loop_right)]]
    if r.open_loop_axis:
        rows.append(["axis poles (indented to the right)", Math(
            r"\omega = " + ", ".join(_l(w) for w in r.open_loop_axis),
            "ω = " + ", ".join(plain(w) for w in r.open_loop_axis))])
    if r.closed_loop_axis:
        rows.append(["closed-loop axis roots", Math(
            r"\omega = " + ", ".join(_l(w) for w in r.closed_loop_axis),
            "ω = " + ", ".join(plain(w) for w in r.closed_loop_axis))])
    else:
        rows.append([("encirclements of ", Math("-1", "−1"), " (ccw)"), Num(r.encirclements)])
    if r.closed_loop_right is not None:
        rows.append([("closed-loop right-half-plane roots ", Math("Z", "Z")),
                     Num(r.closed_loop_right)])
    rows.append(["verdict", str(r.verdict)])
    notes = []
    if r.omega_cut is not None:
        notes.append(Para("The count past ", Math(rf"\Omega = {_l(r.omega_cut)}",
                                                  f"Ω = {plain(r.omega_cut)}"),
                          " is exact (the tail); below it, sampled with a certificate."))
    if r.certificate is not None:
        notes.append(_verification(r.certificate))
    return Fragment([_two_column(rows), *notes])


def _bode(b) -> Fragment:
    w = b.omega
    return _margins(b.margins) + Fragment([Para(
        "frequency response at ", Num(len(w)), " frequencies, ", Math(r"\omega", "ω"),
        " from ", Num(w[0], 4), " to ", Num(w[-1], 4), " rad/s")])


def _margins(r) -> Fragment:
    import math as _m

    rows = []
    unwrapped = r.unwrapped_phase_margins or r.phase_margins
    for w, pm, pu in zip(r.gain_crossovers, r.phase_margins, unwrapped, strict=True):
        extra = (" (unwrapped ", Num(pu, fmt=".4f", unit="°"), ")") if abs(pu - pm) > 1e-9 \
            else ()
        rows.append(["gain", Num(w), (Num(pm, fmt=".4f", unit="°"), *extra)])
    for w, g in zip(r.phase_crossovers, r.gain_margins, strict=True):
        rows.append(["phase", Num(w), (Num(g, 8), " (", Num(20 * _m.log10(g), fmt=".3f"),
                                       " dB)")])
    rows += [RULE, ["delay margin", "", Num(r.delay_margin) if r.delay_margin is not None
                    else "—"]]
    if r.modulus_margin is not None:
        w = r.modulus_margin_frequency
        rows.append([("modulus margin ", Math(r"\min|1 + L|", "min|1 + L|")),
                     Num(w), Num(r.modulus_margin, 8)])
    return Fragment([Table("lrr", rows, header=["crossover", Math(r"\omega", "ω"),
                                                  "margin"])])


def _delay_margin(r) -> Fragment:
    import math as _m

    if r.crossing is None:
        why = ("no root ever crosses",) if r.value == _m.inf else \
            ("not asymptotically stable at ", Math(r"\tau = 0", "τ = 0"))
        return Fragment([Table("lr", [["delay margin", Num(r.value if r.value == _m.inf
                                                            else 0)],
                                      ["reason", why]])])
    c = r.crossing
    fr = c.frequency
    return Fragment([Table("lr", [
        [("delay margin ", Math(r"\tau^*", "τ*")), Num(c.value, 12)],
        [("crossing frequency ", Math(r"\omega", "ω")), Num(fr.value, 12)],
        [("angle ", Math(r"\theta", "θ")), Num(sum(fr.theta_bounds) / 2, 12)],
        [("turns ", Math("m", "m")), Num(c.m)]])])


def _delay_intervals(r) -> Fragment:
    rows = [[Num(lo), Num(hi), (Num(n), " (stable)" if n == 0 else "")]
            for lo, hi, n in r.intervals]
    return Fragment([Table("rrl", rows, header=[(m(r.tau), " from"), "to",
                                                  "right-half-plane roots"])])


def _parameter_intervals(r) -> Fragment:
    def end(value, crossing):  # an exact irrational end as itself (−π − 1), else its float
        exact = getattr(crossing, "exact", None)
        return m(exact) if exact is not None and not exact.is_Rational else Num(value)
    last = len(r.ends)
    rows = [[end(lo, r.ends[k - 1] if k else None), end(hi, r.ends[k] if k < last else None),
             (Num(n), " (stable)" if n == 0 else "")]
            for k, (lo, hi, n) in enumerate(r.intervals)]
    return Fragment([Table("rrl", rows, header=[(m(r.param), " from"), "to",
                                                  "right-half-plane roots"])])


def _delay_independent(r) -> Fragment:
    rows = [[("condition (ii): ", Math("F(y) > 0", "F(y) > 0"), " for ",
              Math("y > 0", "y > 0")), Math(_l(r.F), plain(r.F))]]
    if r.stable is not None:
        rows.append(["stable for every delay", "yes" if r.stable else "no"])
    else:
        for c in r.hurwitz.inequalities:
            rows.append(["condition (i)", Math(_l(c), plain(c))])
        if r.explicit is not None:
            rows.append(["condition (ii)", Math(_l(r.explicit), plain(r.explicit))])
        if r.region is not None:
            rows.append([("exact set of ", m(r.param)), Math(_l(r.region),
                                                               plain(r.region))])
    out = Fragment([Table("ll", rows)])
    return out + _region2d(r.plane) if r.plane is not None else out


def _coefficient_region(r) -> Fragment:
    p, q = r.params
    rows = [[Num(float(cell.sample[0]), 6), Num(float(cell.sample[1]), 6),
             (Num(cell.right), " (stable)" if cell.right == 0 else ""),
             Num(100 * cell.area, fmt=".1f", unit=" %")]
            for cell in sorted(r.cells, key=lambda x: (x.right, -x.area))[:40]]
    return Fragment([Table("rrrr", rows, header=[m(p), m(q), "right-half-plane roots",
                                                   "area"])])


def _delay_region(r) -> Fragment:
    t1, t2 = r.taus
    rows = [[Num(float(cell.sample[0]), 6), Num(float(cell.sample[1]), 6),
             (Num(cell.right), " (stable)" if cell.right == 0 else ""),
             Num(100 * cell.area, fmt=".1f", unit=" %")]
            for cell in sorted(r.cells, key=lambda x: (x.right, -x.area))[:40]]
    return Fragment([Table("rrrr", rows, header=[m(t1), m(t2), "right-half-plane roots",
                                                   "area"])])


def _roots(r) -> Fragment:
    rows = [[Num(float(z.real), 15), Num(float(z.imag), 15)] for z in r.roots]
    return Fragment([Table("rr", rows, header=[Math(r"\operatorname{Re}\lambda", "Re λ"),
                                               Math(r"\operatorname{Im}\lambda", "Im λ")])])


def _monodromy(r) -> Fragment:
    B = r.matrix
    body = r" \\ ".join(" & ".join(f"{x:.10g}" for x in row) for row in B)
    return Fragment([Display((rf"B = \begin{{pmatrix}} {body} \end{{pmatrix}}",),
                             ("B = " + str([[float(f"{x:.10g}") for x in row] for row in B]),)),
                     Para("error ", Math(r"\approx", "≈"), " ", Num(r.error, fmt=".1e"))])


def _floquet(f) -> Fragment:
    rows = [[complex_math(r), Num(abs(r)), Num(d, fmt=".1e")]
            for r, d in zip(f.multipliers, f.errors, strict=True)]
    rows.append(RULE)
    if f.winding is not None:
        how = " (winding)" if f.certificate is not None else " (exact count)"
        rows.append([("roots inside ", Math(r"|\rho| = 1", "|ρ| = 1"), how),
                     Num(f.winding), ""])
    rows.append(["verdict", Span(str(f.verdict), 2, "r")])
    return Fragment([Table("lrr", rows, header=[("multiplier ", Math(r"\rho", "ρ")),
                                                  Math(r"|\rho|", "|ρ|"), "error estimate"])])


def _margin(r) -> Fragment:
    lo, hi = (float(x) for x in r.bracket)
    bracket = Math(rf"[{lo:.15g},\ {hi:.15g}]", f"[{lo:.15g}, {hi:.15g}]")
    if r.sense == "discrete":
        rows = [[Math(r"\max|\rho|", "max|ρ|"), Num(r.radius, 12)],
                ["certified bracket", bracket]]
        rows.append([("instability measure ", Math("R_0 - 1", "R0 − 1")),
                     Num(r.instability_measure, 12)] if r.instability_measure is not None
                    else [("stability margin ", Math("r_0", "r0")), Num(r.radius, 12)])
    else:
        rows = [[Math(r"\max\operatorname{Re}\lambda", "max Re λ"), Num(r.abscissa, 12)],
                ["certified bracket", bracket]]
        if r.degree is not None:
            rows.append(["stability degree", Num(r.degree, 12)])
        if r.chain is not None:  # a neutral equation: the supremum is at least this line
            rows.append([("neutral root chains' line ",
                          Math(r"\operatorname{Re}\lambda", "Re λ")), Num(r.chain, 12)])
    rows.append(["verdict", str(r.verdict)])
    return Fragment([_two_column(rows)])


def _reduction(r) -> Fragment:
    return Fragment([_two_column([
        ["delay", Math(rf"\tau(t) = {_l(r.tau)}", f"τ(t) = {plain(r.tau)}")],
        ["order", Num(r.order)],
        ["reduced equation", Math(f"{_l(r.equation)} = 0", f"{plain(r.equation)} = 0")],
        ["first dropped term", m(r.dropped)],
        ["error estimate (not a bound)", Num(r.error_estimate, 3)]])])


def _delay_check(c) -> Fragment:
    return Fragment([_two_column([
        ["Taylor reduction", str(c.reduction)], ["semi-discretisation", str(c.direct)],
        ["spectral radius", (Num(c.spectral_radius, 6), " ", Math(r"\pm", "±"), " ",
                             Num(c.error, fmt=".1e"))],
        ["agree", "yes" if c.agree else "no"]])])


def _delay_floquet(d) -> Fragment:
    return Fragment([_two_column([
        ["spectral radius", (Num(d.spectral_radius), " ", Math(r"\pm", "±"), " ",
                             Num(d.error, fmt=".1e"))],
        ["steps per period", Num(d.steps)],
        ["verdict", str(d.verdict or "undecided")]])])


def _chart(c) -> Fragment:
    n1, n2 = c.names
    rows = [[m(sp.Symbol(n1)), (Math(f"[{c.x[0]:.6g}, {c.x[-1]:.6g}]",
                                     f"[{c.x[0]:.6g}, {c.x[-1]:.6g}]"), ", ",
                                Num(len(c.x)), " points")],
            [m(sp.Symbol(n2)), (Math(f"[{c.y[0]:.6g}, {c.y[-1]:.6g}]",
                                     f"[{c.y[0]:.6g}, {c.y[-1]:.6g}]"), ", ",
                                Num(len(c.y)), " points")]]
    for k, name in ((0, "asymptotically stable"), (1, "marginally stable"), (2, "unstable")):
        rows.append([name, Num(int((c.verdicts == k).sum()))])
    rows.append(["undecided", Num(c.undecided)])
    return Fragment([_two_column(rows)])


def _typed_floats(obj) -> bool:
    """Whether the system a result is about was typed with floats."""
    return any(getattr(getattr(obj, name, None), "floats_converted", False)
               for name in SYSTEM_FIELDS)


def fragment(obj) -> Fragment:
    """The table model of a result (:mod:`.blocks`): what every LaTeX-like view renders
    (floats typed in the input shown as typed)."""
    token = FLOATS_AS_TYPED.set(_typed_floats(obj))
    try:
        return renderer_for(type(obj).__name__)(obj)
    finally:
        FLOATS_AS_TYPED.reset(token)


def render(obj) -> str:
    """The LaTeX fragment of a result object (or a sympy Set)."""
    if isinstance(obj, sp.Basic):
        return f"${_l(obj)}$"
    return to_latex(fragment(obj))


def renderer_for(kind: str):
    """The table-model builder of a result kind (here, in :mod:`.latex_design` or in
    :mod:`.latex_dynamics`)."""
    name = RENDERERS[kind]
    return globals().get(name) or getattr(latex_design, name.lstrip("_"), None) or \
        getattr(latex_dynamics, name.lstrip("_"))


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


def paper_document(parts: list[tuple], title: str, author: str | None = None) -> str:
    """A complete document from (\"section\", title, text), (\"table\", name, tex, caption),
    (\"figure\", name, caption) and (\"text\", tex) parts: sections, floating tables and
    figures (``name.pdf``) with captions and labels ``tab:name`` / ``fig:name``; the
    ``author`` (plain text, escaped) under the title."""
    who = f"\\author{{{text_to_latex(author)}}}\n" if author else "\\author{}\n"
    out = [_PREAMBLE, f"\\title{{{title}}}\n{who}\\date{{}}\n\\begin{{document}}\n"
           "\\maketitle\n"]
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


def caption_DelayIndependent(r) -> str:  # noqa: N802 - named after the result class
    """The caption of delay-independent stability: the equation in math."""
    return rf"Stability for every delay $\tau \ge 0$ of ${_l(r.quasi.as_expr())}$"


def caption_IndependentPlane(r) -> str:  # noqa: N802 - named after the result class
    """The plane's caption: the equation and the box in math."""
    (a, b), (c, d) = r.bounds
    k1, k2 = r.params
    return (rf"Stability for every delay $\tau \ge 0$ of ${_l(r.quasi.as_expr())}$: exact "
            rf"cells of $({_l(k1)}, {_l(k2)})$ in ${_l(a)} < {_l(k1)} < {_l(b)}$, "
            rf"${_l(c)} < {_l(k2)} < {_l(d)}$")


def _default_caption(result) -> str:
    own = globals().get("caption_" + type(result).__name__) or \
        getattr(latex_design, "caption_" + type(result).__name__, None)
    if own is not None:
        return own(result)
    return text_to_latex(text.render(result).split("\n", 1)[0])


def document(*fragments: str) -> str:
    """A complete LaTeX document holding the fragments (for papers and tests)."""
    body = "\n\n\\bigskip\n\n".join(fragments)
    return ("\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{booktabs}\n"
            "\\usepackage[margin=1cm,landscape]{geometry}\n"
            "\\begin{document}\n" + body + "\n\\end{document}\n")
