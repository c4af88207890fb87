"""What every figure shares: a standalone axes, the origin, a legend beside the data."""

from __future__ import annotations

__all__ = ["new_axes", "mark_origin", "outside_legend"]


def new_axes(ax):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt  # headless machines fall back to Agg by themselves

    # constrained layout makes room for the legends set beside the axes
    return plt.figure(figsize=(6, 5), layout="constrained").add_subplot()


def mark_origin(ax) -> None:
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    ax.plot([0], [0], "k+", ms=10, mew=1.5)


def outside_legend(ax) -> None:
    """The legend beside the axes, never on the data."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8,
              frameon=False)
