"""Matplotlib figures, drawn from stored result data (matplotlib imported lazily)."""

from __future__ import annotations

__all__ = ["region2d", "save", "available"]


def available() -> bool:
    """Whether matplotlib can be imported (the ``plot`` extra)."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def save(result, path, **kwargs) -> None:
    """Draw ``result.plot`` on a standalone figure (no pyplot, no GUI) and save it."""
    from matplotlib.figure import Figure

    ax = Figure(figsize=(6, 5)).add_subplot()
    result.plot(ax=ax, **kwargs)
    ax.figure.savefig(path, dpi=120, bbox_inches="tight")


def _axes(ax):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt  # headless machines fall back to Agg by themselves

    return plt.figure(figsize=(6, 5)).add_subplot()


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
        ax.annotate(str(cell.right), (x, y), ha="center", va="center", fontsize=8,
                    color="darkgreen" if cell.stable else "darkred")
    ax.set_xlabel(f"${sp.latex(r.params[0])}$")
    ax.set_ylabel(f"${sp.latex(r.params[1])}$")
    ax.set_title("right-half-plane roots per cell (0: stable)")
    return ax
