"""LaTeX views of the design results: robust families, root loci, PID regions (as the
table model of :mod:`.blocks`)."""

from __future__ import annotations

import sympy as sp

from .blocks import Fragment, Math, Num, Para, Table, m
from .latex_math import math
from .tables import as_typed

__all__ = ["robust", "robust_edges", "root_locus", "pid_region", "caption_PidRegion"]


def _l(x) -> str:
    return math(x)


def _member(r) -> Para:
    if r.robust:
        return Para("robustly stable")
    return Para("not robustly stable: ", m(r.member.as_expr()),
                " is not asymptotically stable")


def robust(r) -> Fragment:
    rows = []
    for name, p, i in zip(r.names, r.kharitonov, r.inertias, strict=True):
        sub = name[1:].replace("+", "^{+}").replace("-", "^{-}")
        rows.append([Math(f"K_{{{sub[0]}}}{sub[1:]}", name), m(p.as_expr()), Num(i.right)])
    return Fragment([Table("llr", rows, header=["vertex", "polynomial",
                                                 "right-half-plane roots"]), _member(r)])


def root_locus(r) -> Fragment:
    rows = [[m(k), m(w)] for k, w in r.crossings]
    return Fragment([Table("ll", rows, header=[(m(r.gain), " at the crossing"),
                                               Math(r"\omega", "ω")]),
                     Para("stable for ", Math(f"{_l(r.gain)} \\in {_l(r.stable)}",
                                              f"{r.gain} ∈ {sp.sstr(r.stable)}"))])


def robust_edges(r) -> Fragment:
    rows = []
    for q, fixed, stable in r.edges:
        at: list = []
        for k, (name, v) in enumerate(fixed.items()):
            at += ([", "] if k else []) + [Math(f"{_l(name)} = {_l(v)}", f"{name} = {v}")]
        rows.append([(m(q), " free"), tuple(at), m(stable)])
    return Fragment([Table("lll", rows, header=["edge", "fixed", "stable for"]), _member(r)])


def pid_region(r) -> Fragment:
    free = ("(k_i, k_d)", "(ki, kd)") if r.kind == "PID" else ("k_i", "ki") if \
        r.kind == "PI" else ("k_d", "kd")
    rows = []
    for sl in r.slices:
        pieces = []
        for p in sl.polygons:
            verts: list = []
            for k, (a, b) in enumerate(p.vertices):
                verts += ([", "] if k else []) + ["(", Num(float(a), 6), ", ",
                                                  Num(float(b), 6), ")"]
            pieces.append((tuple(verts), m(sp.Tuple(*(sp.Rational(x) for x in p.sample)))))
        pieces += [(("(", Num(float(lo)), ", ", Num(float(hi)), ")"), m(sp.Rational(t)))
                   for lo, hi, t, _ in sl.intervals]
        if not pieces:
            pieces = [("none", "")]
        for k, (what, at) in enumerate(pieces):
            rows.append([m(sl.kp) if k == 0 else "", what, at])
    head = ("stable " + ("polygon, vertices " if r.kind == "PID" else "interval "),
            Math(*free))
    return Fragment([Table("rlr", rows, header=[Math("k_p", "kp"), head,
                                                 ("certified" if r.plant.delay else "exact")
                                                 + " check at"])])


def caption_PidRegion(r) -> str:  # noqa: N802 - named after the result class
    """The caption of a PID table: the plant and controller in math, the window."""
    names = {"PID": "k_p + k_i/s + k_d s", "PI": "k_p + k_i/s", "PD": "k_p + k_d s"}
    free = ("k_i", "k_d") if r.kind == "PID" else ("k_i",) if r.kind == "PI" else ("k_d",)
    win = ", ".join(f"${n} \\in [{as_typed(lo) or _l(sp.Rational(lo))}, "
                    f"{as_typed(hi) or _l(sp.Rational(hi))}]$"
                    for n, (lo, hi) in zip(free, r.window, strict=True))
    how = ("each cell checked by the certified count of the quasi-polynomial"
           if r.plant.delay else "each cell checked by the exact inertia of the closed loop")
    return (f"Stabilising {r.kind} gains of $G(s) = {_l(r.plant.as_expr())}$ in unit "
            f"negative feedback, $C(s) = {names[r.kind]}$; window {win}; {how}.")
