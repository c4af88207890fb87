"""What every figure shares: a standalone axes, the origin, a legend beside the data."""

from __future__ import annotations

import math

__all__ = ["new_axes", "mark_origin", "outside_legend", "print_ready", "smallest_printed_font",
           "PRINT_WIDTH", "SMALLEST_FONT"]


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


def outside_legend(ax, handles=None) -> None:
    """The legend beside the axes, never on the data (of ``handles`` when given, else of
    the labelled artists)."""
    extra = {} if handles is None else {"handles": handles}
    ax.legend(**extra, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
              fontsize=8, frameon=False)


#: the width a saved figure is printed at: the text width of the paper job's document
#: (A4 with 2 cm margins, 17 cm); ``save(..., width=3.4)`` for a two-column journal
PRINT_WIDTH = 17 / 2.54
#: the smallest font size, in points, once the figure is scaled to the print width
SMALLEST_FONT = 8.0


def _printed_scale(fig, width: float) -> float:
    """How much the saved figure (``bbox_inches="tight"``) shrinks when printed ``width``
    inches wide."""
    fig.draw_without_rendering()  # lays out the texts (constrained layout included)
    box = fig.get_tightbbox()
    return width / max(box.width, 1e-9)


def _texts(fig):
    from matplotlib.text import Text

    return [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]


def smallest_printed_font(fig, width: float = PRINT_WIDTH) -> float:
    """The smallest font size (points) of the figure's visible text once it is printed
    ``width`` inches wide (as ``\\includegraphics[width=…]`` scales it)."""
    s = _printed_scale(fig, width)
    return min((t.get_fontsize() * s for t in _texts(fig)), default=math.inf)


def print_ready(fig, width: float = PRINT_WIDTH, smallest: float = SMALLEST_FONT) -> None:
    """Enlarge every text of the figure whose printed size (at ``width`` inches) would be
    below ``smallest`` points — titles, labels, ticks, legends, annotations.  One layout
    pass measures the printed scale; the fonts get 15 % of headroom for the room the
    larger legends then take (``smallest_printed_font`` checks the result)."""
    need = smallest / _printed_scale(fig, width) * 1.15
    for ax in fig.get_axes():  # ticks made later copy the axes' tick parameters
        for axis in ("x", "y") + (("z",) if hasattr(ax, "zaxis") else ()):
            ticks = getattr(ax, f"{axis}axis").get_major_ticks()
            if ticks and ticks[0].label1.get_fontsize() < need:
                ax.tick_params(axis=axis, which="both", labelsize=need)
    for t in _texts(fig):
        if t.get_fontsize() < need:
            t.set_fontsize(need)
