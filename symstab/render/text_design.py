"""Plain-text views of the design results: robust families, root loci, PID regions."""

from __future__ import annotations

import sympy as sp

from .tables import as_typed, polynomial_text, table

__all__ = ["robust", "robust_edges", "root_locus", "pid_region"]


def _s(x) -> str:
    return sp.sstr(x)

def robust(r) -> str:
    def iv(pair) -> str:
        lo, hi = pair
        if isinstance(lo, tuple):  # complex: real and imaginary intervals
            return f"{iv(lo)} + i{iv(hi)}" if hi != (0, 0) else iv(lo)
        return f"[{_s(lo)}, {_s(hi)}]" if lo != hi else _s(lo)
    ivs = ", ".join(iv(b) for b in r.bounds)
    out = [f"Kharitonov's theorem for the interval polynomial in {r.var} with coefficients "
           f"(highest degree first) {ivs}", f"premise: {r.premise}"]
    rows = [[name, str(p), str(i), "stable" if not (i.right or i.imaginary) else ""]
            for name, p, i in zip(r.names, r.kharitonov, r.inertias, strict=True)]
    out.append(table(["", "vertex polynomial", "roots", ""], rows))
    if r.robust:
        out.append("verdict: ROBUSTLY STABLE (every member of the box is asymptotically "
                   "stable)")
    else:
        out.append(f"verdict: NOT ROBUSTLY STABLE; the member {r.member} has roots "
                   f"{r.member_inertia}")
    return "\n".join(out)


def root_locus(r) -> str:
    K = r.gain
    out = [f"root locus of {K}*({r.loop}) in unit negative feedback"]
    def short(x) -> str:  # the exact value when it reads, else where it is
        if isinstance(x, sp.CRootOf):
            return "root of " + polynomial_text([int(c) for c in x.poly.all_coeffs()],
                                                str(x.poly.gen), terms=5)
        text = _s(x)
        return text if len(text) <= 40 and "CRootOf" not in text else "(algebraic)"
    rows = [[short(k), f"{float(k):.12g}", short(w), f"{float(w):.12g}"]
            for k, w in r.crossings]
    out.append("imaginary-axis crossings (exact; .crossings holds the values):")
    out.append(table([str(K), "", "omega", ""], rows) if rows else "  none")
    if r.breakaways:
        out.append("breakaway / break-in points (real roots of N'D - ND'):")
        out.append(table(["s", "", str(K), ""], [[short(s0), f"{float(s0):.12g}", short(k),
                                                  f"{float(k):.12g}"]
                                                 for s0, k in r.breakaways]))
    if r.centroid is not None:
        out.append(f"asymptotes: centroid {_s(r.centroid)}, angles "
                   + ", ".join(_s(a) for a in r.angles))
    out.append(f"asymptotically stable for {K} in {_s(r.stable)}")
    return "\n".join(out)


def robust_edges(r) -> str:
    box = ", ".join(f"{q} in [{_s(lo)}, {_s(hi)}]" for q, (lo, hi) in
                    zip(r.params, r.box, strict=True))
    out = [f"edge theorem for {r.polynomial} (affine in the parameters), box {box}"]
    rows = []
    for q, fixed, stable in r.edges:
        at = ", ".join(f"{k} = {_s(v)}" for k, v in fixed.items())
        lo, hi = r.box[r.params.index(q)]
        ok = sp.Interval(lo, hi).is_subset(stable)
        rows.append([f"{q} free", at, _s(stable), "stable" if ok else "NOT stable"])
    out.append(table(["edge", "fixed", "stable for", ""], rows))
    if r.robust:
        out.append("verdict: ROBUSTLY STABLE (every exposed edge stable exactly)")
    else:
        at = ", ".join(f"{k} = {_s(v)}" for k, v in r.point.items())
        out.append(f"verdict: NOT ROBUSTLY STABLE; at {at} the member {r.member} has roots "
                   f"{r.member_inertia}")
    return "\n".join(out)


def pid_region(r) -> str:
    names = {"PID": "kp + ki/s + kd s", "PI": "kp + ki/s", "PD": "kp + kd s"}
    free = ("ki", "kd") if r.kind == "PID" else ("ki",) if r.kind == "PI" else ("kd",)
    win = ", ".join(f"{n} in [{as_typed(lo) or _s(lo)}, {as_typed(hi) or _s(hi)}]"
                    for n, (lo, hi) in zip(free, r.window, strict=True))
    out = [f"{r.kind} gains stabilising {r.plant} in unit negative feedback, "
           f"C = {names[r.kind]}; window {win}"]
    if r.plant.delay:
        out.append("(a plant with a delay: the lines of the window's frequencies, each cell "
                   "checked by the certified count of the quasi-polynomial)")
    elif r.kind == "PID":
        out.append("(each cell checked by the exact inertia of the closed loop; the vertices "
                   "as algebraic numbers: .exact_vertices(slice, polygon))")
    for sl in r.slices:
        freq = ", ".join("deg drop" if ln.omega is None else f"{float(ln.omega):.6g}"
                         for ln in sl.lines)
        head = f"kp = {_s(sl.kp)}: boundary lines at omega = {freq or 'none'}"
        if sl.unstable_because:
            out.append(f"{head}; no gain stabilises: {sl.unstable_because}")
            continue
        out.append(head)
        rows = []
        # a delayed loop has infinitely many roots: its count is the right-half-plane one
        def count(inert) -> str:
            return str(inert.right if r.plant.delay else inert.left)
        for k, p in enumerate(sl.polygons):
            verts = "  ".join(f"({float(a):.6g}, {float(b):.6g})" for a, b in p.vertices)
            rows.append([str(k + 1), verts + ("  [clipped]" if p.clipped else ""),
                         f"({_s(p.sample[0])}, {_s(p.sample[1])})", count(p.inertia)])
        for k, (lo, hi, t, inert) in enumerate(sl.intervals):
            edge = "  [clipped]" if lo == r.window[0][0] or hi == r.window[0][1] else ""
            rows.append([str(k + 1), f"({float(lo):.10g}, {float(hi):.10g}){edge}", _s(t),
                         count(inert)])
        header = ["", "stable polygon: vertices (ki, kd)" if r.kind == "PID" else
                  f"stable interval of {free[0]}",
                  "certified check at" if r.plant.delay else "exact check at",
                  "right roots" if r.plant.delay else "left roots"]
        out.append(table(header, rows) if rows else "  no stabilising gains")
        if sl.unresolved:
            out.append(f"  ({sl.unresolved} cells thinner than 2^-40 of the window not "
                       "resolved)")
    if "kp_range" in r.__dict__:
        ranges = r.kp_range
        out.append("kp range with stabilising gains: " + (
            ", ".join(str(k) for k in ranges) if ranges else "empty (no stabilising "
            f"{r.kind} controller)") + ("" if all(k.exact_lo and k.exact_hi for k in ranges)
                                       else "  ([a, b]: an end bracketed by bisection)"))
    return "\n".join(out)
