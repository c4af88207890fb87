"""LaTeX views of the design results: robust families, root loci, PID regions."""

from __future__ import annotations

import sympy as sp

from .latex_math import math

__all__ = ["robust", "robust_edges", "root_locus", "pid_region", "caption_PidRegion"]


def _l(x) -> str:
    return math(x)

def robust(r) -> str:
    lines = [r"\begin{tabular}{llr}", r"\toprule",
             r"vertex & polynomial & right-half-plane roots \\", r"\midrule"]
    for name, p, i in zip(r.names, r.kharitonov, r.inertias, strict=True):
        sub = name[1:].replace("+", "^{+}").replace("-", "^{-}")
        lines.append(rf"$K_{{{sub[0]}}}{sub[1:]}$ & ${_l(p.as_expr())}$ & {i.right} \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    tail = ("robustly stable" if r.robust else
            f"not robustly stable: ${_l(r.member.as_expr())}$ is not asymptotically stable")
    return "\n".join(lines) + "\n\n" + tail


def root_locus(r) -> str:
    K = _l(r.gain)
    lines = [r"\begin{tabular}{ll}", r"\toprule", rf"${K}$ at the crossing & $\omega$ \\",
             r"\midrule"]
    for k, w in r.crossings:
        lines.append(rf"${_l(k)}$ & ${_l(w)}$ \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines) + f"\n\nstable for ${K} \\in {_l(r.stable)}$"


def robust_edges(r) -> str:
    lines = [r"\begin{tabular}{lll}", r"\toprule", r"edge & fixed & stable for \\",
             r"\midrule"]
    for q, fixed, stable in r.edges:
        at = ", ".join(f"${_l(k)} = {_l(v)}$" for k, v in fixed.items())
        lines.append(rf"${_l(q)}$ free & {at} & ${_l(stable)}$ \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    tail = "robustly stable" if r.robust else \
        f"not robustly stable: ${_l(r.member.as_expr())}$ is not asymptotically stable"
    return "\n".join(lines) + "\n\n" + tail


def pid_region(r) -> str:
    free = "(k_i, k_d)" if r.kind == "PID" else "k_i" if r.kind == "PI" else "k_d"
    lines = [r"\begin{tabular}{rlr}", r"\toprule",
             rf"$k_p$ & stable {'polygon, vertices' if r.kind == 'PID' else 'interval'} "
             rf"${free}$ & {'certified' if r.plant.delay else 'exact'} check at \\",
             r"\midrule"]
    for sl in r.slices:
        pieces = [(", ".join(f"$({float(a):.6g}, {float(b):.6g})$" for a, b in p.vertices),
                   f"$({_l(sp.Rational(p.sample[0]))}, {_l(sp.Rational(p.sample[1]))})$")
                  for p in sl.polygons]
        pieces += [(f"$({float(lo):.10g}, {float(hi):.10g})$", f"${_l(sp.Rational(t))}$")
                   for lo, hi, t, _ in sl.intervals]
        if not pieces:
            pieces = [("none", "")]
        for k, (what, at) in enumerate(pieces):
            lines.append(f"{'$' + _l(sl.kp) + '$' if k == 0 else ''} & {what} & {at} \\\\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)



def caption_PidRegion(r) -> str:  # noqa: N802 - named after the result class
    """The caption of a PID table: the plant and controller in math, the window."""
    names = {"PID": "k_p + k_i/s + k_d s", "PI": "k_p + k_i/s", "PD": "k_p + k_d s"}
    free = ("k_i", "k_d") if r.kind == "PID" else ("k_i",) if r.kind == "PI" else ("k_d",)
    win = ", ".join(f"${n} \\in [{_l(sp.Rational(lo))}, {_l(sp.Rational(hi))}]$"
                    for n, (lo, hi) in zip(free, r.window, strict=True))
    how = ("each cell checked by the certified count of the quasi-polynomial"
           if r.plant.delay else "each cell checked by the exact inertia of the closed loop")
    return (f"Stabilising {r.kind} gains of $G(s) = {_l(r.plant.as_expr())}$ in unit "
            f"negative feedback, $C(s) = {names[r.kind]}$; window {win}; {how}.")
