"""The picture conventions: colours, line styles, text sizes, the phase axis, new figures.

One place for what every picture (:mod:`oscillation.plots`, :mod:`oscillation.animation`,
:mod:`oscillation.figures`) draws the same way, as python-control's ``ctrlplot`` module
does for its plots. It loads matplotlib only inside the functions that make figures.

Examples
--------
>>> PALETTE["blue"], line_style(1)
('#0072B2', {'color': '#D55E00', 'linestyle': '--'})
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from .._optional import require

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "PALETTE",
    "STYLES",
    "axes_or_new",
    "line_style",
    "new_figure",
    "phase_axis",
    "text_size",
]


#: Okabe-Ito colours: distinguishable for the common colour-vision deficiencies.
PALETTE = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
    "grey": "#7F7F7F",
}


#: (colour, line style) pairs, distinguishable without colour.
STYLES = [
    (PALETTE["blue"], "-"),
    (PALETTE["vermillion"], "--"),
    (PALETTE["green"], "-."),
    (PALETTE["purple"], ":"),
    (PALETTE["orange"], (0, (5, 1.5, 1, 1.5, 1, 1.5))),
    (PALETTE["black"], (0, (8, 2))),
    (PALETTE["sky"], (0, (1, 1))),
]


def line_style(i: int) -> dict[str, Any]:
    """The colour and line style of curve ``i`` (cycling through :data:`STYLES`).

    Parameters
    ----------
    i : int
        The curve's index.

    Examples
    --------
    >>> line_style(0) == line_style(len(STYLES))
    True
    """
    color, dash = STYLES[i % len(STYLES)]
    return {"color": color, "linestyle": dash}


def text_size(scale: float = 1.0) -> float:
    """``scale`` times ``rcParams["font.size"]``: every size of text in the pictures.

    No picture hard-codes a size in points, so a lecturer's font size of 16 points makes
    every label, legend and title larger in proportion (at matplotlib's default of 10
    points, ``text_size(0.9)`` is 9 points).

    Parameters
    ----------
    scale : float
        The size relative to ``rcParams["font.size"]``.

    Examples
    --------
    >>> import matplotlib as mpl
    >>> with mpl.rc_context({"font.size": 16}):
    ...     text_size(0.5)
    8.0
    """
    import matplotlib as mpl

    return round(float(scale) * float(mpl.rcParams["font.size"]), 6)


def phase_axis(ax: Axes) -> None:
    """The phase axis ``[-π, 0]``: ticks in quarters of π, a dotted line at ``-π/2``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes whose y axis is the phase.

    Examples
    --------
    >>> ax = new_figure((2, 2), 20).add_subplot()
    >>> phase_axis(ax)
    >>> ax.get_ylabel()
    'φ = arg H(iω) (rad)'
    """
    ax.axhline(-math.pi / 2, color=PALETTE["grey"], linestyle=":", linewidth=0.8, zorder=0.5)
    ax.set_ylim(-math.pi * 1.02, 0.05)
    ax.set_yticks([-math.pi, -3 * math.pi / 4, -math.pi / 2, -math.pi / 4, 0.0])
    ax.set_yticklabels(["−π", "−3π/4", "−π/2", "−π/4", "0"])
    ax.set_ylabel("φ = arg H(iω) (rad)")


def new_figure(
    figsize: tuple[float, float], dpi: float, figure_class: type[Figure] | None = None
) -> Figure:
    """A figure (of ``figure_class``, default ``Figure``) on an Agg canvas, outside pyplot.

    Pyplot never sees it, so a notebook shows no stray static image of it.

    Parameters
    ----------
    figsize : (float, float)
        Width and height (inches).
    dpi : float
        Dots per inch.
    figure_class : type, optional
        A subclass of ``matplotlib.figure.Figure``.

    Examples
    --------
    >>> new_figure((6.4, 4.0), 10).canvas.get_width_height()
    (64, 40)
    """
    require("matplotlib", purpose="the pictures")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = (figure_class or Figure)(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def axes_or_new(ax: Axes | None) -> Axes:
    """``ax`` itself, or the Axes of a new pyplot figure (which a notebook shows).

    The new figure has the constrained layout, so that no label is clipped, also
    with a larger ``rcParams["font.size"]``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes or None
        The axes to draw on, if any.

    Examples
    --------
    >>> ax = axes_or_new(None)
    >>> axes_or_new(ax) is ax
    True
    """
    if ax is not None:
        return ax
    plt = require("matplotlib.pyplot", purpose="the plots")
    return plt.figure(layout="constrained").add_subplot()
