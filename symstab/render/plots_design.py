"""Figures of the design tools: root loci, PID gain regions, value sets of robust
families (matplotlib imported lazily)."""

from __future__ import annotations

import sympy as sp

from . import latex
from .figures import mark_origin, new_axes, outside_legend

__all__ = ["root_locus", "pid_region", "value_sets"]


def root_locus(r, ax=None, **kwargs):
    """The branches with the poles (×), zeros (○) and the exact events marked."""
    import numpy as np

    ax = new_axes(ax)
    roots = r.samples["roots"]
    style = {"color": "C0", "lw": 1.2, **kwargs}
    for j in range(roots.shape[1]):
        ax.plot(roots[:, j].real, roots[:, j].imag, **({**style, "label": style.get("label")}
                                                      if j == 0 else
                                                      {**style, "label": None}))
    tf = r.loop
    poles = np.roots([float(c) for c in tf.den])
    zeros = np.roots([float(c) for c in tf.num]) if len(tf.num) > 1 else np.array([])
    ax.plot(poles.real, poles.imag, "kx", ms=8, label="poles")
    if zeros.size:
        ax.plot(zeros.real, zeros.imag, "ko", mfc="none", ms=7, label="zeros")
    for _, w in r.crossings:
        ax.plot([0, 0], [float(w), -float(w)], "rs", ms=5)
    ax.plot([], [], "rs", ms=5, label="axis crossings (exact)")
    shown = [s0 for s0, k in r.breakaways if float(k) >= 0]  # the K ≥ 0 locus drawn
    for s0 in shown:
        ax.plot([float(s0)], [0], "g^", ms=6)
    if shown:
        ax.plot([], [], "g^", ms=6, label="breakaway points (exact)")
    # the view: the poles, zeros and events with a margin; far branches leave it
    pts = [complex(p) for p in poles] + [complex(z) for z in zeros] + \
        [complex(0, sg * float(w)) for _, w in r.crossings for sg in (1, -1)] + \
        [complex(float(s0)) for s0 in shown]
    xs, ys = [p.real for p in pts] + [0.0], [p.imag for p in pts] + [0.0]
    span = max(max(xs) - min(xs), max(ys) - min(ys), 1.0)
    ax.set_xlim(min(xs) - 0.35 * span, max(xs) + 0.35 * span)
    ax.set_ylim(min(ys) - 0.35 * span, max(ys) + 0.35 * span)
    ax.axvline(0, color="0.6", lw=0.6)
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel(r"$\mathrm{Re}\,s$")
    ax.set_ylabel(r"$\mathrm{Im}\,s$")
    ax.set_title(f"root locus; stable for ${latex.math(r.gain)} \\in {latex.math(r.stable)}$",
                 fontsize=9)
    outside_legend(ax)
    return ax


def pid_region(r, ax=None, *, slice: int | None = None, three_d: bool | None = None,
               layout: str | None = None):
    """One kp slice: the stable polygons shaded, the boundary lines with their crossing
    frequencies, the exact check points; several slices (or ``three_d=True``) stack in
    3-D over kp, or ``layout="grid"`` draws every slice in its own 2-D panel (paste-ready;
    returns the figure).  PI and PD slices are intervals on the gain axis, kp upwards."""
    import numpy as np

    if layout not in (None, "stack", "grid"):
        raise ValueError(f"layout is 'stack' or 'grid', got {layout!r}")
    if layout == "grid" and r.kind == "PID":
        return _pid_grid(r)

    stack = three_d if three_d is not None else (slice is None and len(r.slices) > 1)
    free = ("k_i", "k_d") if r.kind == "PID" else ("k_i",) if r.kind == "PI" else ("k_d",)
    if r.kind != "PID":  # intervals against kp
        ax = new_axes(ax)
        for k, sl in enumerate(r.slices):
            for lo, hi, _, _ in sl.intervals:
                ax.plot([float(lo), float(hi)], [float(sl.kp)] * 2, color="C2", lw=4,
                        solid_capstyle="butt", label="stable" if k == 0 else None)
            for ln in sl.lines:
                a, b, c = ln.coeffs
                t = float(-c / (a or b))
                ax.plot([t], [float(sl.kp)], "k|", ms=8)
        (lo, hi), = r.window
        ax.set_xlim(float(lo), float(hi))
        ax.set_xlabel(f"${free[0]}$")
        ax.set_ylabel("$k_p$")
        ax.set_title(f"stabilising {r.kind} gains of ${latex.math(r.plant.as_expr())}$",
                     fontsize=9)
        return ax
    (x0, x1), (y0, y1) = ((float(a), float(b)) for a, b in r.window)
    if stack:
        if ax is None:
            import matplotlib.pyplot as plt

            ax = plt.figure(figsize=(6.5, 5.5)).add_subplot(projection="3d")
        if not hasattr(ax, "zaxis"):
            raise ValueError("several slices need 3-D axes: add_subplot(projection='3d')")
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        for sl in r.slices:
            z = float(sl.kp)
            faces = [[(float(a), float(b), z) for a, b in p.vertices] for p in sl.polygons]
            if faces:
                ax.add_collection3d(Poly3DCollection(faces, facecolor="C2", alpha=0.55,
                                                     edgecolor="C2", lw=0.8))
        kps = [float(sl.kp) for sl in r.slices]
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_zlim(min(kps), max(kps) if max(kps) > min(kps) else min(kps) + 1)
        ax.set_xlabel("$k_i$")
        ax.set_ylabel("$k_d$")
        ax.set_zlabel("$k_p$")
        ax.set_title(f"stabilising PID gains of ${latex.math(r.plant.as_expr())}$, "
                     f"{len(kps)} slices in $k_p$", fontsize=9)
        return ax
    ax = new_axes(ax)
    sl = r.slices[slice or 0]
    xs = np.array([x0, x1])
    colours = ("C0", "C1", "C3", "C4", "C5", "C6", "C7", "C8", "C9")  # C2 is the fill
    for k, ln in enumerate(sl.lines):
        a, b, c = (float(v) for v in ln.coeffs)
        name = "degree drop" if ln.omega is None else rf"$\omega = {float(ln.omega):.4g}$"
        style = {"color": colours[k % len(colours)], "lw": 0.9,
                 "ls": "--" if ln.omega is None else ":"}
        if abs(b) > 1e-300:
            ax.plot(xs, -(a * xs + c) / b, **style)
        else:
            ax.axvline(-c / a, **style)
        ax.plot([], [], **style, label=name)
    for k, p in enumerate(sl.polygons):
        v = np.array([(float(a), float(b)) for a, b in p.vertices])
        ax.fill(v[:, 0], v[:, 1], color="C2", alpha=0.45, lw=1.2, ec="C2",
                label="stable" if k == 0 else None)
        ax.plot(v[:, 0], v[:, 1], "o", color="C2", ms=3)
        ax.plot([float(p.sample[0])], [float(p.sample[1])], "k+", ms=7,
                label=("checked (certified count)" if r.plant.delay else
                       "checked (exact count)") if k == 0 else None)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel("$k_i$")
    ax.set_ylabel("$k_d$")
    ax.set_title(f"stabilising PID gains at $k_p = {latex.math(sl.kp)}$\n"
                 f"plant ${latex.math(r.plant.as_expr())}$", fontsize=9)
    outside_legend(ax)
    return ax


def _pid_grid(r):
    """Every PID slice in its own panel, one shared window, the kp in each title."""
    import math

    import matplotlib.pyplot as plt

    n = len(r.slices)
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig = plt.figure(figsize=(3.3 * cols, 3.0 * rows + 0.4), layout="constrained")
    seen: dict = {}
    for k in range(n):
        ax = fig.add_subplot(rows, cols, k + 1)
        pid_region(r, ax=ax, slice=k, three_d=False)
        ax.set_title(f"$k_p = {latex.math(r.slices[k].kp)}$", fontsize=9)
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            if not label.startswith(r"$\omega"):  # the frequencies differ by panel
                seen.setdefault(label, handle)
        if ax.get_legend() is not None:  # one legend for the figure, below the panels
            ax.get_legend().remove()
    (proxy,) = fig.axes[0].plot([], [], ":", color="0.4", lw=0.9)
    seen[r"boundary line at a crossing frequency $\omega_j$"] = proxy
    fig.legend(list(seen.values()), list(seen.keys()), loc="outside lower center",
               ncols=min(len(seen), 4), fontsize=8, frameon=False)
    fig.suptitle(f"stabilising PID gains of ${latex.math(r.plant.as_expr())}$", fontsize=10)
    return fig


def value_sets(r, ax=None, *, omegas=None, count: int = 9):
    """Value sets p(iω, box) of an affine family (convex polygons) at ``count``
    frequencies (default up to the root-modulus bound of the centre member), the origin
    marked: zero exclusion at a glance."""
    import numpy as np

    ax = new_axes(ax)
    if omegas is None:
        centre = {q: (lo + hi) / 2 for q, (lo, hi) in zip(r.params, r.box, strict=True)}
        mid = sp.Poly(r.polynomial.as_expr().subs(centre), r.polynomial.var)
        c = [float(v) for v in mid.all_coeffs()]
        top = 1.2 * max(abs(v / c[0]) ** (1 / (k + 1)) for k, v in enumerate(c[1:])) \
            if len(c) > 1 else 1.0
        omegas = np.linspace(0, top, count)
    cmap = __import__("matplotlib").colormaps["viridis"]
    for k, (w, poly) in enumerate(zip(omegas, r.value_sets(omegas), strict=True)):
        z = np.array(poly + poly[:1])
        colour = cmap(k / max(1, len(omegas) - 1))
        ax.fill(z.real, z.imag, color=colour, alpha=0.35, lw=1, ec=colour,
                label=rf"$\omega = {float(w):.3g}$")
    mark_origin(ax)
    verdict = "robustly stable" if r.robust else "NOT robustly stable"
    ax.set_xlabel(r"$\mathrm{Re}\,p(i\omega, q)$")
    ax.set_ylabel(r"$\mathrm{Im}\,p(i\omega, q)$")
    ax.set_title(f"value sets over the box: {verdict} (edge theorem, exact)", fontsize=9)
    outside_legend(ax)
    return ax
