"""Shared picture conventions: colours, line styles, grids, axes and figures, frame counts.

One place for what every picture module (:mod:`~oscillation.plots`,
:mod:`~oscillation.drawing`, :mod:`~oscillation.animation`, :mod:`~oscillation.figures`)
draws the same way, as python-control's ``ctrlplot`` module does for its plots. The
module is meant for those modules; it loads matplotlib only inside the functions that
make figures or axes.

Examples
--------
>>> PALETTE["blue"], line_style(1)
('#0072B2', {'color': '#D55E00', 'linestyle': '--'})
>>> omega_grid((1.0, 3.0), 3, m=1, k=4).tolist()  # sqrt(k/m) = 2 is on the grid already
[1.0, 2.0, 3.0]
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from ._numbers import check_count
from ._optional import require

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from .model import Oscillator

__all__ = [
    "CONTROLS_BAND_PX",
    "PALETTE",
    "PAPER_R",
    "STYLES",
    "SWEEP_R",
    "VIDEO_DPI",
    "animation_figure",
    "as_systems",
    "axes_or_new",
    "controls_band",
    "frame_count",
    "line_style",
    "new_figure",
    "omega_grid",
    "phase_axis",
    "text_size",
    "time_grid",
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

#: The paper's damping constants in Figs. 15 and 17 (N s/m), with m = 1, k = 4.
PAPER_R = (0.1, 0.25, 0.5, 0.75, 1.0, 1.41)

#: The damping constants of the sweeps in Figs. 16 and 18: r = 0.05 i, i = 1..28 (N s/m).
SWEEP_R = tuple(round(0.05 * i, 2) for i in range(1, 29))


#: The height (CSS pixels) of the controls a browser draws over the bottom of a
#: ``<video controls>`` element; every animation's frame keeps a blank band this high.
CONTROLS_BAND_PX = 44

#: At this resolution a frame is shown at its own size (a 6.4-inch frame is 640 px wide,
#: the book's text column about 700 px); above it the page scales the video down.
VIDEO_DPI = 100


def controls_band(dpi: float) -> float:
    """The height (inches) of the blank band at the bottom of an animation's frame.

    The browser's controls cover the bottom :data:`CONTROLS_BAND_PX` CSS pixels of a
    video. Up to :data:`VIDEO_DPI` a frame pixel is a CSS pixel, so the band is that
    many frame pixels; above it the video is shown scaled down to the page, and the
    band grows in proportion (it stays ``CONTROLS_BAND_PX / VIDEO_DPI`` inches).

    Parameters
    ----------
    dpi : float
        The frame's resolution (dots per inch).

    Examples
    --------
    >>> controls_band(100) * 100, controls_band(50) * 50, controls_band(200) * 200
    (44.0, 44.0, 88.0)
    """
    dpi = float(dpi)
    if not (math.isfinite(dpi) and dpi > 0):
        raise ValueError(f"dpi must be a positive number, got {dpi!r}")
    return CONTROLS_BAND_PX / min(dpi, VIDEO_DPI)


def animation_figure(
    figsize: tuple[float, float], dpi: float, figure_class: type[Figure] | None = None
) -> Figure:
    """A figure for an animation: ``figsize`` above a blank band for the video's controls.

    The figure is :func:`controls_band` taller than ``figsize``; its constrained layout
    places every Axes, label and title in the ``figsize`` part above the band, so no
    label is clipped at the frame's edge or covered by the player's controls. The
    :class:`~oscillation.player.Animation` runs the layout once and then fixes it.

    Parameters
    ----------
    figsize : (float, float)
        Width and height (inches) of the picture above the band.
    dpi : float
        Dots per inch.
    figure_class : type, optional
        A subclass of ``matplotlib.figure.Figure``.

    Examples
    --------
    >>> fig = animation_figure((6.4, 4.0), 100)
    >>> fig.canvas.get_width_height()
    (640, 444)
    >>> [round(v, 3) for v in fig.get_layout_engine().get()["rect"]]
    [0.0, 0.099, 1.0, 0.901]
    """
    band = controls_band(dpi)
    width, height = float(figsize[0]), float(figsize[1])
    fig = new_figure((width, height + band), dpi, figure_class)
    low = band / (height + band)
    fig.set_layout_engine("constrained", rect=(0.0, low, 1.0, 1.0 - low))
    return fig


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


def time_grid(t: tuple[float, float] | np.typing.ArrayLike, num: int) -> np.ndarray:
    """``num`` times over the span ``t = (start, stop)``, or the times ``t`` themselves.

    Parameters
    ----------
    t : (float, float) or array_like
        A span ``(start, stop)`` or the times themselves.
    num : int
        How many times in a span.

    Examples
    --------
    >>> time_grid((0, 1), 3).tolist(), time_grid([0.0, 0.5, 2.0], 3).tolist()
    ([0.0, 0.5, 1.0], [0.0, 0.5, 2.0])
    """
    arr = np.asarray(t, dtype=float)
    if arr.shape == (2,):
        return np.linspace(arr[0], arr[1], num)
    return arr


def omega_grid(
    omega: tuple[float, float], num: int, m: Any, k: Any, *, log: bool = False
) -> np.ndarray:
    """``num`` frequencies over ``omega``, plus ``sqrt(k/m)`` when it lies inside.

    With the natural frequency on the grid, a phase curve passes exactly through
    ``-π/2`` there and an amplitude curve of light damping keeps its peak.

    Parameters
    ----------
    omega : (float, float)
        The span ``(low, high)`` (rad/s; ``low > 0`` when ``log``).
    num : int
        How many frequencies, before ``sqrt(k/m)`` is added.
    m, k : number
        The mass and the spring constant.
    log : bool
        Space the frequencies evenly in log (for a log frequency axis).

    Examples
    --------
    >>> omega_grid((1.0, 3.0), 2, m=1, k=4).tolist()
    [1.0, 2.0, 3.0]
    >>> omega_grid((0.1, 10.0), 3, m=1, k=4, log=True).tolist()
    [0.1, 1.0, 2.0, 10.0]
    """
    lo, hi = float(omega[0]), float(omega[1])
    w = np.geomspace(lo, hi, num) if log else np.linspace(lo, hi, num)
    w0 = math.sqrt(float(k) / float(m))
    if w[0] < w0 < w[-1]:
        w = np.union1d(w, [w0])
    return w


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


def as_systems(systems: Any) -> list[Oscillator]:
    """One Oscillator or a sequence of them, as a list; a TypeError naming ``systems``.

    Parameters
    ----------
    systems : Oscillator or sequence of Oscillator
        What a plotting function was given.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> len(as_systems(Oscillator(1, 2, 1))), len(as_systems([Oscillator(1, 2, 1)] * 2))
    (1, 2)
    >>> as_systems((1, 2, 3))
    Traceback (most recent call last):
    ...
    TypeError: systems must be an Oscillator or a non-empty sequence of them, got (1, 2, 3)
    """
    from collections.abc import Sequence

    from .model import Oscillator

    if isinstance(systems, Oscillator):
        return [systems]
    items = list(systems) if isinstance(systems, Sequence) and not isinstance(systems, str) else []
    if not items or not all(isinstance(s, Oscillator) for s in items):
        raise TypeError(
            f"systems must be an Oscillator or a non-empty sequence of them, got {systems!r}"
        )
    return items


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


def frame_count(frames: Any, name: str = "frames") -> int:
    """``frames`` as an ``int >= 1`` (``_numbers.check_count``, the package's one check of
    a count), for the pictures' counts; the parameter is named ``frames`` unless told.

    Parameters
    ----------
    frames : int
        The count to check.
    name : str
        The parameter's name, for the messages.

    Examples
    --------
    >>> frame_count(np.int64(3))
    3
    >>> frame_count(True)
    Traceback (most recent call last):
    ...
    TypeError: frames must be a positive integer, got True
    """
    return check_count(name, frames)
