"""Matplotlib figures, drawn from stored result data (matplotlib imported lazily)."""

from __future__ import annotations

from typing import Any, NamedTuple

import sympy as sp

from ..numeric.response import bode_arrays
from . import latex
from .figures import PRINT_WIDTH, print_ready
from .figures import mark_origin as _origin
from .figures import new_axes as _axes
from .figures import outside_legend as _outside_legend

__all__ = ["region2d", "mikhailov", "nyquist", "interlacing", "bode", "BodeAxes", "hodograph",
           "save", "save_row", "available", "delay_counts", "roots_map", "floquet", "chart",
           "margin", "characteristic_loci", "delay_region"]




def available() -> bool:
    """Whether matplotlib can be imported (the ``plot`` extra)."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def formats() -> set[str]:
    """The file extensions matplotlib can write (png, pdf, svg, …)."""
    from matplotlib.backend_bases import FigureCanvasBase

    return set(FigureCanvasBase.get_supported_filetypes())


def save(result, path, *, width: float = PRINT_WIDTH, **kwargs) -> None:
    """Draw ``result.plot`` on a standalone figure (no pyplot, no GUI) and save it (to a
    path, or to each of a list of paths), every text at least 8 pt once the image is
    printed ``width`` inches wide (default: the paper job's text width, 17 cm)."""
    _write(print_figure(result, width=width, **kwargs), path)


def print_figure(result, *, width: float = PRINT_WIDTH, **kwargs):
    """The standalone figure :func:`save` writes: ``result.plot`` (a list of results side
    by side; ``pair=True``: the flat and the 3-D hodograph), made print-ready."""
    from matplotlib.figure import Figure

    if isinstance(result, list):
        fig = Figure(figsize=(5 * len(result), 4.5), layout="constrained")
        for k, r in enumerate(result):
            r.plot(ax=fig.add_subplot(1, len(result), k + 1), **kwargs)
    elif kwargs.pop("pair", False):  # Fig. 4: the flat hodograph and its 3-D version
        fig = Figure(figsize=(10, 4.5), layout="constrained")
        result.plot(ax=fig.add_subplot(1, 2, 1))
        result.plot(ax=fig.add_subplot(1, 2, 2, projection="3d"), three_d=True)
    else:
        # a result whose picture is not square says its size (a parameter line is flat)
        fig = Figure(figsize=getattr(result, "figure_size", (6, 5)), layout="constrained")
        # a result whose default figure is 3-D says so (several PID slices stack over kp)
        three_d = kwargs.get("three_d", getattr(result, "plot_3d", False))
        ax = fig.add_subplot(projection="3d") if three_d else fig.add_subplot()
        result.plot(ax=ax, **kwargs)
        fig = ax.figure
    print_ready(fig, width)
    return fig


def save_row(results, path, *, width: float = PRINT_WIDTH, **kwargs) -> None:
    """Several results side by side (e.g. the paper's Fig. 1 pair) in one image, every
    text at least 8 pt at the print width."""
    _write(print_figure(list(results), width=width, **kwargs), path)


def _write(fig, path) -> None:
    """Save to one path, or to each of several (one drawing, e.g. ``.png`` and ``.pdf``)."""
    for target in path if isinstance(path, list | tuple) else [path]:
        fig.savefig(target, dpi=150, bbox_inches="tight")


def region2d(r, ax=None, n: int = 200):
    """Stable region (shaded grid view), boundary curves and certified cell labels."""
    import numpy as np
    import sympy as sp

    ax = _axes(ax)
    k1, k2, stable = r.grid(n)
    (a, b), (c, d) = [(float(lo), float(hi)) for lo, hi in r.bounds]
    ax.imshow(stable.T, origin="lower", extent=(a, b, c, d), aspect="auto",
              cmap="Greens", alpha=0.45, vmin=0, vmax=1.4)
    for name, expr in r.boundaries:
        f = sp.lambdify(r.params, expr, "numpy")
        z = np.broadcast_to(np.asarray(f(k1, k2), dtype=float), k1.shape)
        ax.contour(k1, k2, z, levels=[0], colors="k", linewidths=1)
        ax.plot([], [], "k-", label=f"{name} = 0")
    for cell in r.cells:
        x, y = (float(v) for v in cell.sample)
        ax.annotate(r.cell_label(cell), (x, y), ha="center", va="center", fontsize=8,
                    color="darkgreen" if cell.stable else "darkred")
    ax.set_xlabel(f"${latex.math(r.params[0])}$")
    ax.set_ylabel(f"${latex.math(r.params[1])}$")
    ax.set_title(r.figure_title)
    return ax


def hodograph(ax, z, *, label: str | None = None, arrows: int = 6, color: str = "C0",
              **kwargs) -> None:
    """A complex curve z (numpy array) with direction arrows along it; ``kwargs`` go to
    the line (``linestyle``, ``lw``, …)."""
    import numpy as np

    ax.plot(z.real, z.imag, **{"color": color, "lw": 1.2, "label": label, **kwargs})
    if len(z) < 3:
        return
    for k in np.linspace(0, len(z) - 2, arrows + 2, dtype=int)[1:-1]:
        ax.annotate("", xy=(z[k + 1].real, z[k + 1].imag), xytext=(z[k].real, z[k].imag),
                    arrowprops={"arrowstyle": "->", "color": color, "lw": 1.2})


def _title_of(expr) -> str:
    """A title from the LaTeX of the input (mathtext), shortened when very long."""
    tex = latex.math(expr)
    return f"${tex}$" if len(tex) <= 90 else ""


def mikhailov(m, ax=None, *, finitized: bool = True, **kwargs):
    """Mikhailov's hodograph: the finite spiral g(t) (P6) or f(iω) over [0, ω_max];
    ``kwargs`` (``color``, ``label``, ``linestyle``) go to the curve."""
    ax = _axes(ax)
    z = m.samples["g"] if finitized else m.samples["f"]
    name = r"$(1-t)^n f\left(\frac{it}{1-t}\right)$" if finitized else r"$f(i\omega)$"
    color = kwargs.pop("color", "C0")
    hodograph(ax, z, label=kwargs.pop("label", name), color=color, **kwargs)
    ax.plot([z[0].real], [z[0].imag], "o", color=color, ms=4)
    _origin(ax)
    head = _title_of(m.polynomial.as_expr())
    if m.turns is not None:
        way = "counter-clockwise" if m.turns > 0 else "clockwise" if m.turns < 0 else "none"
        ax.set_title(f"{head}\nm = {m.turns} ({way}), n = {m.n}: {m.right} roots right",
                     fontsize=9)
    else:
        ax.set_title(f"{head}\npasses through 0: roots on the imaginary axis", fontsize=9)
    ax.set_xlabel(r"$\mathrm{Re}\,f$")
    ax.set_ylabel(r"$\mathrm{Im}\,f$")
    _outside_legend(ax)
    return ax


def _loop_response(r, count: int = 2500):
    """(ω, K W(iω)e^{−iωτ}) for ω > 0, log-spaced and dense on both sides of every
    open-loop pole on the axis (where the curve runs off to infinity), and the axis poles
    with their multiplicities."""
    import numpy as np

    tf = r.open_loop
    num = np.array([float(c) for c in tf.num])
    den = np.array([float(c) for c in tf.den])
    poles = np.roots(den) if len(den) > 1 else np.array([])
    mags = np.abs(poles[np.abs(poles) > 1e-12]) if poles.size else np.array([])
    lo = 1e-3 * min(float(mags.min()) if mags.size else 1.0, 1.0)
    hi = 1e3 * max(float(mags.max()) if mags.size else 1.0, 1.0)
    ws = [np.logspace(np.log10(lo), np.log10(hi), count)]
    axis = []
    for w0 in sorted({float(w) for w in r.open_loop_axis}):
        k = int(np.sum(np.abs(poles - 1j * w0) < 1e-6 * max(1.0, w0)))
        axis.append((w0, max(k, 1)))
        if w0 > 0:
            d = w0 * np.logspace(-6, -0.5, 300)
            ws += [w0 - d, w0 + d]
    w = np.unique(np.concatenate(ws))
    w = w[w > 0]
    with np.errstate(all="ignore"):
        z = float(r.gain) * np.polyval(num, 1j * w) / np.polyval(den, 1j * w) \
            * np.exp(-1j * w * float(tf.delay))
    return w, z, axis


def nyquist(r, ax=None, *, finitized: bool = False, compress: bool | None = None,
            radius: float | None = None, xlim=None, ylim=None, scale: str | None = None,
            **kwargs):
    """The Nyquist diagram of K·W(iω)e^{−iωτ}, ω ≥ 0 (solid, with arrows) and its mirror
    ω ≤ 0 (thin), −1 marked at −1.

    The plane is drawn **linearly** inside a radius R that holds −1 and the interesting
    part of the curve (python-control's ``max_curve_magnitude`` idea); beyond it the
    curve is compressed, ``|W| ↦ R(2 − R/|W|)`` (continuous and smooth at R, 2R at infinity),
    and drawn dashed; the circle ``|W| = R`` is drawn and the ticks stop at it, so that no
    tick label reads a compressed distance.  Every open-loop pole on the imaginary axis
    closes the contour with its arc at infinity (drawn at the compressed infinity 2R,
    clockwise through k·180° for a pole of multiplicity k, the direction marked).
    ``compress`` (default: when the curve leaves 20·max(1, |−1|) or a pole lies on the
    axis), ``radius`` R, ``xlim``/``ylim`` override the choices; ``finitized`` draws the
    paper's finite view ω = t/(1 − t) uncompressed; ``kwargs`` (``color``, ``label``,
    ``linestyle``) go to the curve, so that two loops can share one diagram."""
    import numpy as np
    from matplotlib.ticker import MaxNLocator

    ax = _axes(ax)
    if scale is not None:  # the 0.2 option: "log" compressed, "linear" not, "auto" choose
        compress = {"log": True, "linear": False}.get(scale, compress)
    color = kwargs.pop("color", "C0")
    label = kwargs.pop("label", r"$\omega \geq 0$")
    if finitized:
        z = r.samples["Wt"]
        axis, R, compress = [], None, False
    else:
        _, z, axis = _loop_response(r)
        finite = np.abs(z[np.isfinite(z)])
        big = finite.size and (axis or finite.max() > 20)
        compress = bool(big) if compress is None else compress
        R = None
        if compress:
            R = radius if radius is not None else float(
                max(2.0, min(20.0, 1.25 * np.quantile(finite, 0.6)))) if finite.size else 2.0

    def squeeze(v):
        if not compress:
            return v
        with np.errstate(all="ignore"):
            rr = np.abs(v)
            out = np.where(rr > R, v / rr * R * (2 - R / rr), v)
        return np.where(np.isfinite(v), out, np.nan)

    zz = squeeze(z)
    outside = np.abs(z) > R if compress else np.zeros(z.shape, dtype=bool)
    inner = np.where(outside, np.nan, zz)
    hodograph(ax, inner, label=label, color=color, **kwargs)
    mirror = np.conj(zz[::-1])
    mirror_in = np.where(outside[::-1], np.nan, mirror)
    ax.plot(mirror_in.real, mirror_in.imag, color=color, lw=0.8, alpha=0.6,
            label=r"$\omega \leq 0$")
    if compress:
        out_pos = np.where(outside, zz, np.nan)
        out_neg = np.where(outside[::-1], mirror, np.nan)
        ax.plot(out_pos.real, out_pos.imag, "--", color=color, lw=1.0,
                label=rf"$|W| > {R:.3g}$" + "\n(compressed)")
        ax.plot(out_neg.real, out_neg.imag, "--", color=color, lw=0.7, alpha=0.6)
        th = np.linspace(0, 2 * np.pi, 400)
        ax.plot(R * np.cos(th), R * np.sin(th), ":", color="0.6", lw=0.7)
        # the arcs at infinity: each axis pole passed on the right, clockwise k·180°
        for w0, k in axis:
            if w0 == 0:  # from ω → 0− (the mirror's end) to ω → 0+ (the curve's start)
                a1 = np.angle(np.conj(z[np.isfinite(z)][0]))
                a2 = np.angle(z[np.isfinite(z)][0])
            else:
                wgrid, zg, _ = _loop_response(r)
                below = np.isfinite(zg) & (wgrid < w0)
                above = np.isfinite(zg) & (wgrid > w0)
                a1 = np.angle(zg[below][-1])
                a2 = np.angle(zg[above][0])
            sweep = np.degrees(a1 - a2)
            sweep = 180 * k + ((sweep - 180 * k + 180) % 360 - 180)
            arc = np.radians(np.degrees(a1) - np.linspace(0, sweep, 200))
            rad = 2 * R * 0.985
            ax.plot(rad * np.cos(arc), rad * np.sin(arc), "--", color=color, lw=0.9)
            mid = len(arc) // 2
            ax.annotate("", xy=(rad * np.cos(arc[mid + 1]), rad * np.sin(arc[mid + 1])),
                        xytext=(rad * np.cos(arc[mid]), rad * np.sin(arc[mid])),
                        arrowprops={"arrowstyle": "->", "color": color, "lw": 1.2})
            if w0 > 0:  # and its mirror at −ω0
                ax.plot(rad * np.cos(-arc[::-1]), rad * np.sin(-arc[::-1]), "--",
                        color=color, lw=0.6, alpha=0.6)
        lim = 2.1 * R
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        for axis_ in (ax.xaxis, ax.yaxis):  # ticks only where distances are true
            axis_.set_major_locator(MaxNLocator(nbins=5, symmetric=True))
        ax.set_xticks([t for t in ax.get_xticks() if abs(t) <= R + 1e-9])
        ax.set_yticks([t for t in ax.get_yticks() if abs(t) <= R + 1e-9])
        ax.text(0.99, 0.01, f"linear inside |W| = {R:.3g}\ncompressed beyond (dashed)",
                transform=ax.transAxes, ha="right", va="bottom", fontsize=8, color="0.35")
    ax.plot([-1.0], [0], "rx", ms=9, mew=2, label="$-1$")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    if xlim is not None:
        ax.set_xlim(*xlim)
    if ylim is not None:
        ax.set_ylim(*ylim)
    if r.encirclements is not None:
        ax.set_title(f"k = {r.open_loop_right}, N = {r.encirclements} (ccw round $-1$)"
                     f"\nZ = {r.closed_loop_right}: {r.verdict}", fontsize=10)
    else:
        ax.set_title(f"through $-1$: closed-loop roots on the axis\n{r.verdict}",
                     fontsize=10)
    ax.set_xlabel(r"$\mathrm{Re}$")
    ax.set_ylabel(r"$\mathrm{Im}$")
    _outside_legend(ax)
    return ax


def interlacing(r, ax=None):
    """u(ω) and v(ω) (scaled by ω-dependent magnitude for readability) with their exact
    non-negative roots marked, alternating when the polynomial is stable (P5)."""
    import numpy as np
    import sympy as sp

    ax = _axes(ax)
    roots = [float(w) for _, w in r.sequence]
    top = 1.3 * max(roots + [1.0])
    w = np.linspace(0, top, 800)
    omega = sp.Symbol("omega", real=True)
    u = np.asarray(sp.lambdify(omega, r.u, "numpy")(w), dtype=float) * np.ones_like(w)
    v = np.asarray(sp.lambdify(omega, r.v, "numpy")(w), dtype=float) * np.ones_like(w)
    scale = 1 + w ** r.polynomial.degree
    ax.plot(w, u / scale, label=r"$u(\omega) / (1 + \omega^n)$")
    ax.plot(w, v / scale, label=r"$v(\omega) / (1 + \omega^n)$")
    for lab, x in r.sequence:
        ax.plot([float(x)], [0], "o" if lab == "u" else "s", color="C0" if lab == "u" else "C1")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel(r"$\omega$")
    ax.set_title(f"roots {'alternate' if r.alternate else 'do not alternate'}: {r.verdict}",
                 fontsize=10)
    _outside_legend(ax)
    return ax


class BodeAxes(NamedTuple):
    """The two axes of a Bode diagram."""

    gain: Any
    phase: Any


def _bode_axes(ax):
    """(gain axes, phase axes): a new figure with two stacked panels, the given pair, or a
    given single axes split in two (the phase panel appended below it)."""
    if ax is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6, 5.5), layout="constrained")
        top = fig.add_subplot(2, 1, 1)
        return top, fig.add_subplot(2, 1, 2, sharex=top)
    if isinstance(ax, tuple | list) and len(ax) == 2:
        return ax[0], ax[1]
    from mpl_toolkits.axes_grid1 import make_axes_locatable

    return ax, make_axes_locatable(ax).append_axes("bottom", size="100%", pad=0.45,
                                                   sharex=ax)


def bode(m, ax=None, **kwargs) -> BodeAxes:
    """A Bode diagram of K·W(iω)e^{−iωτ} — or of K·W(e^{iωh}) for a discrete loop, up to
    the Nyquist frequency π/h (marked) — in two stacked panels, MATLAB ``margin``'s and
    python-control ``bode_plot(display_margins=True)``'s way: the magnitude in dB with
    the 0 dB line, the phase in degrees (unwrapped, anchored on the certified value; ticks
    every 45° or 90°) with the −180° + k·360° lines it meets, the gain margin as a bar from
    the magnitude to 0 dB at its phase crossover and the phase margin as a bar from the
    −180° line to the phase at its gain crossover, the margins in the title.  ``ax``: a
    pair of axes, or one (split in two); ``kwargs`` go to both curves."""
    import numpy as np
    from matplotlib.ticker import MultipleLocator

    gax, pax = _bode_axes(ax)
    if hasattr(m, "response"):  # a Bode result: its own data
        b, m = m, m.margins
        w, z, phase = b.omega, b.response, b.phase
    else:
        w, z, phase = bode_arrays(m)
    h = getattr(m, "dt", None)
    with np.errstate(all="ignore"):
        mag = 20 * np.log10(np.abs(z))
    color = kwargs.pop("color", "C0")
    gax.semilogx(w, mag, **{"color": color, **kwargs})
    gax.axhline(0, color="0.5", lw=0.8, ls=":")
    gax.set_ylabel("magnitude (dB)")
    gax.grid(True, which="both", lw=0.3, alpha=0.5)
    pax.semilogx(w, phase, **{"color": color, **kwargs})
    finite = phase[np.isfinite(phase)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (-180.0, 0.0)
    refs = [-180 + 360 * k for k in range(int(np.floor((lo + 180) / 360)),
                                            int(np.ceil((hi + 180) / 360)) + 1)
            if lo - 30 <= -180 + 360 * k <= hi + 30]
    for ref in refs if len(refs) <= 12 else []:  # beyond, the bars say where they are
        pax.axhline(ref, color="0.5", lw=0.8, ls=":")
    span = hi - lo
    pax.yaxis.set_major_locator(MultipleLocator(45 if span <= 360 else 90 if span <= 900
                                                else 180 * max(1, round(span / 1800))))
    pax.set_ylabel("phase (deg)")
    pax.set_xlabel(r"$\omega$ (rad/s)")
    pax.grid(True, which="both", lw=0.3, alpha=0.5)
    # the margins, as bars at their crossovers
    wg, gm = m.gain_margin_frequency, m.gain_margin
    if np.isfinite(gm) and 0 < wg < np.inf:
        level = -20 * np.log10(gm)
        gax.plot([wg, wg], [level, 0], color="C3", lw=2, solid_capstyle="butt",
                 label=f"gain margin {20 * np.log10(gm):.3g} dB")
        gax.plot([wg], [level], "o", color="C3", ms=4)
    wp, pm = m.phase_margin_frequency, m.phase_margin
    if np.isfinite(pm) and 0 < wp < np.inf:
        k = min(range(len(m.gain_crossovers)), key=lambda j: abs(m.gain_crossovers[j] - wp))
        unwrapped = m.unwrapped_phase_margins or m.phase_margins
        at = unwrapped[k] - 180  # the certified phase there, not a sample of the curve
        ref = at - pm
        pax.plot([wp, wp], [ref, at], color="C2", lw=2, solid_capstyle="butt",
                 label=f"phase margin {pm:.3g}°")
        pax.plot([wp], [at], "o", color="C2", ms=4)
        gax.axvline(wp, color="C2", lw=0.6, ls="--")
    if h is not None:
        for a in (gax, pax):
            a.axvline(np.pi / float(h), color="0.3", lw=0.8, ls="-.")
        gax.annotate(r"$\pi/h$", (np.pi / float(h), 1), xycoords=("data", "axes fraction"),
                     ha="right", va="top", fontsize=9)
    gtxt = "inf" if not np.isfinite(gm) else (
        f"{20 * np.log10(gm):.3g} dB" + (" at DC" if wg == 0 else f" at {wg:.3g} rad/s"))
    ptxt = "inf" if not np.isfinite(pm) else f"{pm:.3g}° at {wp:.3g} rad/s"
    gax.set_title(f"Gm = {gtxt},  Pm = {ptxt}", fontsize=10)
    for a in (gax, pax):
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=8, loc="best")
    return BodeAxes(gax, pax)


def delay_counts(r, ax=None, **kwargs):
    """Right-half-plane roots N against the delay τ, stable intervals shaded; integer
    ticks for the count; ``kwargs`` go to the step line."""
    from matplotlib.ticker import MaxNLocator

    ax = _axes(ax)
    xs, ys = [], []
    for lo, hi, n in r.intervals:
        xs += [lo, hi]
        ys += [n, n]
        if n == 0:
            ax.axvspan(lo, hi, color="green", alpha=0.15)
    ax.plot(xs, ys, **{"color": "C0", **kwargs})
    for c in r.crossings:
        ax.axvline(c.value, color="C1" if c.direction > 0 else "C2", lw=0.5, ls=":")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylim(bottom=-0.2)
    ax.set_xlabel(f"${latex.math(r.tau)}$")
    ax.set_ylabel("roots in the right half-plane")
    ax.set_title(_title_of(r.quasi.as_expr()) or "stability switches", fontsize=9)
    return ax


def roots_map(r, ax=None, **kwargs):
    """The rightmost roots in the complex plane with the line Re λ = σ below which the
    count was verified (none missed right of it) and the imaginary axis."""
    import numpy as np

    ax = _axes(ax)
    z = np.array([complex(x) for x in r.roots])
    ax.plot(z.real, z.imag, **{"marker": "o", "ls": "none", "color": "C0",
                               "label": "roots", **kwargs})
    ax.axvline(0, color="0.4", lw=0.8)
    ax.axvline(float(r.sigma), color="C2", lw=0.8, ls="--",
               label=rf"$\mathrm{{Re}}\,\lambda = {float(r.sigma):.3g}$"
               + (" (verified)" if r.verified else " (not verified)"))
    ax.set_xlabel(r"$\mathrm{Re}\,\lambda$")
    ax.set_ylabel(r"$\mathrm{Im}\,\lambda$")
    ax.set_title(f"{len(z)} rightmost roots; {r.right} in the right half-plane", fontsize=9)
    _outside_legend(ax)
    return ax


def characteristic_loci(r, ax=None, **kwargs):
    """The characteristic loci of a MIMO loop (eigenvalues of L(iω)K) with −1 marked."""
    import numpy as np

    ax = _axes(ax)
    loci = r.samples.get("loci")
    if loci is not None:
        for j in range(loci.shape[1]):
            z = loci[:, j]
            line, = ax.plot(z.real, z.imag, **{"lw": 1.2, **kwargs,
                                                "label": kwargs.get("label", f"λ{j + 1}")})
            ax.plot(z.real, -z.imag, color=line.get_color(), lw=0.6, ls="--")
    ax.plot([-1], [0], "r+", ms=12, mew=2)
    finite = np.abs(loci[np.isfinite(loci)]) if loci is not None else np.array([1.0])
    lim = min(max(2.0, float(np.percentile(finite, 95)) * 1.1 if finite.size else 2.0), 50)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal", adjustable="box")
    ax.axhline(0, color="0.8", lw=0.5)
    ax.axvline(0, color="0.8", lw=0.5)
    ax.set_xlabel(r"$\mathrm{Re}$")
    ax.set_ylabel(r"$\mathrm{Im}$")
    ax.set_title(f"characteristic loci: P = {r.open_loop_right}, N = {r.encirclements}, "
                 f"Z = {r.closed_loop_right}", fontsize=9)
    _outside_legend(ax)
    return ax


def _cells(ax, r, polylines, names, title, **kwargs):
    """A parameter plane: stable cells shaded, the curves, each cell's count."""
    import numpy as np

    (a, b), (c, d) = r.bounds
    zero = r.counts == 0
    near = zero.copy()  # the pixels of a curve take the shade of a stable neighbour
    for axis in (0, 1):
        for shift in (1, -1):
            near |= np.roll(zero, shift, axis=axis) & (r.counts < 0)
    stable = np.where(near, 1.0, np.nan)
    ax.imshow(stable.T, origin="lower", extent=(a, b, c, d), aspect="auto", cmap="Greens",
              alpha=0.45, vmin=0, vmax=1.4, interpolation="nearest")
    style = {"color": "k", "lw": 0.8, **kwargs}
    for k, (x, y) in enumerate(polylines):
        ax.plot(x, y, **({**style, "label": style.get("label")} if k == 0
                         else {**style, "label": None}))
    for cell in r.cells:
        if cell.area >= 0.004:
            x, y = (float(v) for v in cell.sample)
            ax.annotate(str(cell.right), (x, y), ha="center", va="center", fontsize=8,
                        color="darkgreen" if cell.right == 0 else "darkred")
    ax.set_xlim(a, b)
    ax.set_ylim(c, d)
    ax.set_xlabel(f"${latex.math(names[0])}$")
    ax.set_ylabel(f"${latex.math(names[1])}$")
    ax.set_title(title, fontsize=9)
    return ax


def delay_region(r, ax=None, **kwargs):
    """The (τ1, τ2) plane: crossing curves, stable cells shaded, counts in the cells."""
    return _cells(_axes(ax), r, [(cu.tau1, cu.tau2) for cu in r.curves], r.taus,
                  "stability crossing curves; right-half-plane roots per cell (0: stable)",
                  **kwargs)


def coefficient_region(r, ax=None, **kwargs):
    """The D-subdivision of two gains: the crossing curve and lines, stable cells shaded,
    counts in the cells."""
    from ..numeric.raster import line_points

    _, x, y = r.curve
    lines = [line_points(ln.alpha, ln.beta, ln.gamma, r.bounds, r.resolution)
             for ln in r.lines]
    return _cells(_axes(ax), r, [(x, y), *lines], r.params,
                  "D-subdivision: crossing curve and lines; right-half-plane roots per "
                  "cell (0: stable)", **kwargs)


def floquet(f, ax=None, *, three_d: bool = False):
    """Fig. 4: the hodograph F(α) = det(B − e^{iα}E), α ∈ [0, 2π], flat (with the origin,
    which it winds around once per multiplier inside the circle) or as a 3-D curve with
    z proportional to α (the turns unwound along the axis)."""
    import numpy as np

    alpha, F = f.hodograph()
    if three_d:
        if ax is None:
            import matplotlib.pyplot as plt

            ax = plt.figure(figsize=(6, 5)).add_subplot(projection="3d")
        if not hasattr(ax, "zaxis"):
            raise ValueError("three_d=True needs 3-D axes: add_subplot(projection='3d')")
        ax.plot(F.real, F.imag, alpha / (2 * np.pi), lw=1.2)
        ax.plot([0, 0], [0, 0], [0, 1], "k--", lw=0.8)
        ax.set_zlabel(r"$\alpha / 2\pi$")
    else:
        ax = _axes(ax)
        hodograph(ax, F, label=r"$\det(B - e^{i\alpha}E)$")
        ax.plot([F[0].real], [F[0].imag], "o", color="C0", ms=4)
        _origin(ax)
        _outside_legend(ax)
    ax.set_xlabel(r"$\mathrm{Re}$")
    ax.set_ylabel(r"$\mathrm{Im}$")
    n = len(f.multipliers)
    turns = f.winding if f.winding is not None else f.inside
    ax.set_title(f"{turns} of {n} turns around 0: {f.verdict}\n"
                 f"spectral radius {f.spectral_radius:.6g}", fontsize=10)
    return ax


def chart(c, ax=None, *, threshold: float | None = None):
    """A stability chart.  With verdicts, as the literature draws Ince–Strutt diagrams: the
    regions of each class that occurs filled, the transition curves between stable and
    unstable drawn over them (the contour ρ = 1 of the spectral radius when the chart
    holds radii, else the boundary between the classes), undecided points marked; the
    legend lists only what is drawn.  Without verdicts, the values shaded (log scale for
    spectral radii) with the contour ``threshold`` (default 1 for radii)."""
    import numpy as np

    ax = _axes(ax)
    if (c.verdicts >= 0).any():
        _class_chart(ax, c)
    else:
        extent = (c.x[0], c.x[-1], c.y[0], c.y[-1])
        v = np.array(c.values, dtype=float)
        positive = np.nanmin(v) > 0 if np.isfinite(v).any() else False
        shown = np.log10(v) if positive else v
        im = ax.imshow(shown.T, origin="lower", extent=extent, aspect="auto", cmap="viridis")
        ax.figure.colorbar(im, ax=ax, label=("log10 " if positive else "") + c.label)
        level = threshold if threshold is not None else (1.0 if positive else None)
        if level is not None and len(c.x) > 1 and len(c.y) > 1:
            X, Y = np.meshgrid(c.x, c.y, indexing="ij")
            ax.contour(X, Y, v, levels=[level], colors="w", linewidths=0.8)
    ax.set_xlabel(f"${latex.math(sp.Symbol(c.names[0]))}$")
    ax.set_ylabel(f"${latex.math(sp.Symbol(c.names[1]))}$")
    shown = "stability chart" if (c.verdicts >= 0).any() else c.label
    ax.set_title(f"{shown} over {len(c.x)}×{len(c.y)} points", fontsize=10)
    return ax


_CLASS_COLOURS = {0: ("#4daf4a", "asymptotically stable"), 1: ("#a6d96a", "marginally stable"),
                  2: ("#f4f4f4", "unstable")}


def _class_chart(ax, c) -> None:
    """The verdict classes that occur, filled, with the transition curves over them."""
    import numpy as np
    from matplotlib.colors import ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    codes = np.asarray(c.verdicts)
    values = np.array(c.values, dtype=float)
    present = [k for k in (0, 1, 2) if (codes == k).any()]
    handles = [Patch(facecolor=_CLASS_COLOURS[k][0], edgecolor="0.6", lw=0.5,
                     label=_CLASS_COLOURS[k][1]) for k in present]
    X, Y = np.meshgrid(c.x, c.y, indexing="ij")
    known = codes >= 0
    # a continuous field whose level set is the transition: log ρ (ρ = 1) when the chart
    # holds spectral radii that fall below 1 on the stable side (damped systems), else
    # the unstable class's indicator (undamped systems: ρ = 1 all over the stable side,
    # so the curve is drawn midway between the last stable and first unstable points)
    radii = bool(known.any() and (values[known] > 0).all()
                 and not np.array_equal(values[known], codes[known].astype(float)))
    if radii and 0 in present:
        field = np.where(known, np.log(np.where(known, values, 1.0)), np.nan)
        level, what = 0.0, r"transition curves $\rho = 1$"
    else:
        field = np.where(known, (codes == 2).astype(float), np.nan)
        level, what = 0.5, "transition curves" if radii else "boundary stable / unstable"
    smooth = len(c.x) > 1 and len(c.y) > 1 and 2 in present and len(present) > 1
    if smooth:
        lo = min(float(np.nanmin(field)), level) - 1
        hi = max(float(np.nanmax(field)), level) + 1
        bounded = 0 if 0 in present else 1
        ax.contourf(X, Y, field, levels=[lo, level, hi],
                    colors=[_CLASS_COLOURS[bounded][0], _CLASS_COLOURS[2][0]])
        if 0 in present and 1 in present:  # both stable classes: the marginal cells over it
            marginal = np.ma.masked_where(codes != 1, codes)
            ax.pcolormesh(X, Y, marginal, cmap=ListedColormap([_CLASS_COLOURS[1][0]]),
                          shading="nearest")
        ax.contour(X, Y, field, levels=[level], colors="k", linewidths=1.1)
        handles.append(Line2D([], [], color="k", lw=1.1, label=what))
    else:  # one class, or one row: the cells themselves
        cmap = ListedColormap([_CLASS_COLOURS[k][0] for k in (0, 1, 2)])
        ax.pcolormesh(X, Y, np.ma.masked_where(~known, codes), cmap=cmap, vmin=-0.5,
                      vmax=2.5, shading="nearest")
    if (~known).any():
        ax.plot(X[~known], Y[~known], "x", color="0.35", ms=4, mew=0.8)
        handles.append(Line2D([], [], marker="x", ls="", color="0.35",
                              label=f"undecided ({int((~known).sum())} point"
                                    f"{'s' if (~known).sum() > 1 else ''})"))
    ax.set_xlim(c.x[0], c.x[-1])
    ax.set_ylim(c.y[0], c.y[-1])
    _outside_legend(ax, handles)


def margin(m, ax=None):
    """P12: the roots with the unit circle and the certified radius R (discrete), or with
    the imaginary axis and the certified abscissa (continuous)."""
    import numpy as np

    ax = _axes(ax)
    z = np.array(m.roots, dtype=complex)
    if m.sense == "discrete":
        a = np.linspace(0, 2 * np.pi, 400)
        ax.plot(np.cos(a), np.sin(a), "k--", lw=0.8, label=r"$|\rho| = 1$")
        name = "R0" if m.instability_measure is not None else "r0"
        ax.plot(m.radius * np.cos(a), m.radius * np.sin(a), "C1", lw=1.2,
                label=f"{name} = {m.radius:.10g}")
        ax.set_aspect("equal")
        title = (f"instability measure R0 - 1 = {m.instability_measure:.6g}"
                 if m.instability_measure is not None else f"stability margin r0 = "
                 f"{m.radius:.6g}")
    else:
        ax.axvline(0, color="k", ls="--", lw=0.8, label=r"$\mathrm{Re} = 0$")
        ax.axvline(m.abscissa, color="C1", lw=1.2, label=f"max Re = {m.abscissa:.10g}")
        title = (f"stability degree {m.degree:.6g}" if m.degree is not None else
                 f"spectral abscissa {m.abscissa:.6g}")
    if z.size:
        ax.plot(z.real, z.imag, "x", color="C0", ms=7, label="roots")
    ax.set_xlabel(r"$\mathrm{Re}$")
    ax.set_ylabel(r"$\mathrm{Im}$")
    ax.set_title(f"{title}: {m.verdict}", fontsize=10)
    _outside_legend(ax)
    return ax
