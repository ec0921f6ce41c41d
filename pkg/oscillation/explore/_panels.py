"""The explorer's matplotlib figure: built once, then updated in place and blitted.

:class:`Panels` lays out the mass-spring drawing, the ``x(t)`` curves (drawn first by
:mod:`oscillation.plots`, so they follow its labels, palette and styles) and, for a
harmonic force, the amplitude and phase curves with a marker at the current ``ω``.
An update is split in two, to be timed apart:

- :meth:`Panels.compute` evaluates everything with the package's API
  (:meth:`~oscillation.Oscillator.response`, :meth:`~oscillation.Oscillator.frequency_response`,
  :meth:`~oscillation.Oscillator.steady_state`) into a :class:`Frame`;
- :meth:`Panels.show` puts a frame into the artists (``set_data``, never a new artist)
  and :meth:`Panels.render` draws: the axes, ticks and labels are drawn once into a
  cached background, into which an axes is redrawn only when its limits (or the
  drawing's title, the damping case) change; the moving artists are drawn over it
  (blitting).

The moving artists are ordinary (not ``animated``) artists, so ``figure.savefig``
shows the whole picture too.

Examples
--------
>>> import oscillation as osc
>>> from matplotlib.figure import Figure
>>> from oscillation.explore._story import free_story
>>> panels = Panels(Figure(), free_story(osc.Oscillator(1, 0.2, 1), 2, 0))
>>> frame = panels.compute(panels.story.start)
>>> panels.show(frame); panels.render()
True
>>> float(panels.lines["x"].get_ydata()[0])
2.0
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from .. import plots
from ..animation import MassSpringDrawing
from ..forcing import Force, Impulse
from ..model import Oscillator
from ..plots import PALETTE
from ..plots._format import describe_force
from ._story import Story, readout

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["Frame", "Panels"]

#: Its doctests build explorers: slow, run by ``make test`` (see ``tests/conftest.py``).
__slow_doctests__ = True

#: Points on the frequency axis of the resonance curves.
OMEGA_POINTS = 400


@dataclass
class Frame:
    """Everything one state of the controls shows, computed by the package.

    Attributes
    ----------
    values : dict
        The controls' values.
    system : Oscillator
        ``Oscillator(m, r, k)``.
    force : Force or None
        The driving force.
    t : ndarray
        The time grid of the curves.
    curves : dict of str to ndarray
        ``"x"``: the response; for a harmonic force ``"steady"`` and ``"transient"``
        (NaN when there is no steady state); for a pulse ``"blow"``, the blow's response.
    omega, amplitude, phase : ndarray
        The resonance curves ``|H(iω)|`` and ``arg H(iω)`` (harmonic force only): the
        steady state's amplitude per newton of force and its phase.
    marker : (float, float, float)
        ``ω``, ``|H(iω)|`` and ``arg H(iω)`` at the force's frequency.
    lines : list of str
        The readout.
    """

    values: dict[str, float]
    system: Oscillator
    force: Force | None
    t: np.ndarray
    curves: dict[str, np.ndarray]
    omega: np.ndarray | None = None
    amplitude: np.ndarray | None = None
    phase: np.ndarray | None = None
    marker: tuple[float, float, float] | None = None
    lines: list[str] = field(default_factory=list)


def _limits(current: tuple[float, float] | None, lo: float, hi: float) -> tuple[float, float]:
    """Axis limits for data in ``[lo, hi]``: ``current`` while it fits well, else new ones.

    Kept while they contain the data and the data fill at least 20 % of them; new
    limits leave the data 60 % of the axis, so that a slider dragged across its range
    redraws the axes only every factor of two or so.
    """
    if not (math.isfinite(lo) and math.isfinite(hi)):
        lo, hi = -1.0, 1.0
    if hi - lo < 1e-12:
        lo, hi = lo - 1.0, hi + 1.0
    if current is not None:
        c0, c1 = current
        if c0 <= lo and hi <= c1 and (hi - lo) >= 0.2 * (c1 - c0):
            return current
    pad = (hi - lo) / 3
    return (lo - pad, hi + pad)


class Panels:
    """The explorer's figure for a :class:`~oscillation.explore._story.Story`.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        An empty figure; given an Agg canvas here if it has none that can draw.
    story : Story
        What to show.
    num : int
        Points on the time grid.
    """

    def __init__(self, figure: Figure, story: Story, num: int = 801) -> None:
        from matplotlib.backend_bases import FigureCanvasBase

        self.figure = figure
        self.story = story
        self.num = int(num)
        if type(figure.canvas) is FigureCanvasBase:
            from matplotlib.backends.backend_agg import FigureCanvasAgg

            FigureCanvasAgg(figure)
        self.t = np.linspace(0.0, story.span, self.num)
        self.lines: dict[str, Any] = {}
        self.moving: list[Any] = []
        self._background: Any = None
        self._stale: set[Any] = set()  # axes to redraw into the background
        self._boxes: dict[Any, Any] = {}  # each axes' extent (pixels) when last drawn
        self._size: tuple[int, int] | None = None
        self._frame: Frame | None = None
        self._layout()

    # -- building ---------------------------------------------------------------------
    def _layout(self) -> None:
        story, fig = self.story, self.figure
        forced = story.kind == "forced"
        fig.set_size_inches(10.0 if forced else 8.0, 5.6 if forced else 5.0)
        grid = fig.add_gridspec(
            2, 2 if forced else 1, height_ratios=[1, 1.7], left=0.08, right=0.98,
            bottom=0.1, top=0.97, hspace=0.3, wspace=0.28,
        )  # fmt: skip
        self.ax_drawing = fig.add_subplot(grid[0, 0])
        self.ax_x = fig.add_subplot(grid[1, 0])
        start = story.start
        system, force = story.system(start), story.force(start)
        self.drawing = MassSpringDrawing(
            self.ax_drawing, damped=True, max_displacement=2.5, force_arrow=force is not None
        )
        self.moving += self.drawing.moving
        self._x_axes(system, force)
        self.ax_amplitude = self.ax_phase = None
        if forced:
            self._frequency_axes(system, force, grid)
        ax = self.ax_x
        self.cursor = ax.axvline(0.0, color=PALETTE["grey"], linewidth=1.0, linestyle="--")
        (self.dot,) = ax.plot(
            [0.0], [0.0], "o", color=PALETTE["vermillion"], markersize=7, clip_on=False
        )
        # The case as the drawing's title: drawn with the axes, so only a change of case
        # redraws them.
        self.title = self.ax_drawing.set_title("", fontsize=plots.text_size(1.0), loc="left")
        self.moving += [self.cursor, self.dot]

    def _x_axes(self, system: Oscillator, force: Force | None) -> None:
        story, ax, start = self.story, self.ax_x, self.story.start
        span, num = (0.0, story.span), self.num
        init = {"x0": start["x0"], "v0": start["v0"]}
        if story.kind == "forced":
            plots.plot_forced_response(system, force, t=span, ax=ax, num=num, **init)
            self._add_line("steady", "steady state", 1)
            self._add_line("transient", "transient", 2, linewidth=1.0)
        else:
            label = "x_ε(t), pulse of width ε" if story.kind == "pulse" else "x(t)"
            plots.plot_displacement(
                system, force=force, t=span, labels=[label], ax=ax, num=num, **init
            )
            if story.kind == "pulse":
                blow = describe_force(Impulse(story.strength, at=story.at))
                self._add_line("blow", rf"$x_\delta(t)$, blow {blow}", 1)
                self.span = ax.axvspan(story.at, story.at, color=PALETTE["sky"], alpha=0.35)
                self.moving.append(self.span)
        self.lines["x"] = ax.get_lines()[0]
        self.moving.insert(len(self.drawing.moving), self.lines["x"])
        if len(self.lines) > 1:  # above the axes, out of the curves' way (and not redrawn)
            ax.legend(
                fontsize=plots.text_size(0.8), loc="lower right", bbox_to_anchor=(1.0, 1.0),
                ncol=3,
                frameon=False, borderaxespad=0.1, handlelength=2.5,
            )  # fmt: skip

    def _add_line(self, key: str, label: str, style: int, linewidth: float = 1.5) -> None:
        # Colour and dash only: a live line starts empty, and three need no markers.
        shown = {k: plots.line_style(style)[k] for k in ("color", "linestyle")}
        (line,) = self.ax_x.plot([], [], linewidth=linewidth, label=label, **shown)
        self.lines[key] = line
        self.moving.append(line)

    def _frequency_axes(self, system: Oscillator, force: Any, grid: Any) -> None:
        fig, (w_lo, w_hi) = self.figure, self.story.ranges["omega"]
        m, r, k = (float(v) for v in (system.m, system.r, system.k))
        self.ax_amplitude = fig.add_subplot(grid[0, 1])
        self.ax_phase = fig.add_subplot(grid[1, 1], sharex=self.ax_amplitude)
        plots.plot_amplitude(
            [r],
            m,
            k,
            1.0,
            omega=(w_lo, w_hi),
            ax=self.ax_amplitude,
            num=OMEGA_POINTS,
        )
        plots.plot_phase([r], m, k, omega=(w_lo, w_hi), ax=self.ax_phase, num=OMEGA_POINTS)
        for key, ax in (("amplitude", self.ax_amplitude), ("phase", self.ax_phase)):
            ax.get_legend().remove()
            self.lines[key] = ax.get_lines()[0]
            (marker,) = ax.plot([], [], "o", color=PALETTE["vermillion"], markersize=8, zorder=5)
            self.lines[f"{key}_marker"] = marker
            self.moving += [self.lines[key], marker]
        self.ax_amplitude.set_ylabel("|H(iω)| (m/N)")
        self.ax_amplitude.set_xlabel("")
        self.ax_amplitude.tick_params(labelbottom=False)

    def set_range(self, name: str, lo: float, hi: float) -> None:
        """Follow a new slider range: ``"t"`` sets the time span ``[0, hi]`` of the curves,
        ``"omega"`` the frequency span of the resonance curves (others change no axis)."""
        from dataclasses import replace

        ranges = {**self.story.ranges, name: (float(lo), float(hi))}
        if name == "t":
            self.story = replace(self.story, span=float(hi), ranges=ranges)
            self.t = np.linspace(0.0, self.story.span, self.num)
            self.ax_x.set_xlim(0.0, self.story.span)
            self._stale.add(self.ax_x)
        elif name == "omega" and self.ax_amplitude is not None:
            self.story = replace(self.story, ranges=ranges)
            self.ax_amplitude.set_xlim(float(lo), float(hi))  # and the phase axes, shared
            self._stale |= {self.ax_amplitude, self.ax_phase}
        else:
            self.story = replace(self.story, ranges=ranges)

    # -- compute ----------------------------------------------------------------------
    def compute(self, values: Mapping[str, float]) -> Frame:
        """Everything the controls' ``values`` show, from the package's API."""
        story, t = self.story, self.t
        values = dict(values)
        system, force = story.system(values), story.force(values)
        init = {"x0": values["x0"], "v0": values["v0"]}
        curves = {"x": system.response(t, force=force, **init)}
        frame = Frame(values, system, force, t, curves)
        error = None
        if story.kind == "pulse":
            curves["blow"] = system.response(t, force=story.blow(), **init)
            error = float(np.max(np.abs(curves["x"] - curves["blow"])))
        if story.kind == "forced":
            self._compute_forced(frame)
        frame.lines = readout(story, values, error)
        return frame

    def _compute_forced(self, frame: Frame) -> None:
        system, force, t = frame.system, frame.force, frame.t
        try:
            ss = system.steady_state(force)
        except ValueError:  # undamped, driven at w0: no steady state
            frame.curves["steady"] = frame.curves["transient"] = np.full_like(t, np.nan)
        else:
            frame.curves["steady"] = ss(t)
            frame.curves["transient"] = ss.transient(
                t, x0=frame.values["x0"], v0=frame.values["v0"]
            )
        lo, hi = self.story.ranges["omega"]
        w = np.linspace(lo, hi, OMEGA_POINTS)
        peaks = [system.natural_frequency, system.resonance_frequency]
        w = np.union1d(w, [p for p in peaks if p is not None and lo < p < hi])
        mag, phase = system.frequency_response(w)
        mag_w, phase_w = system.frequency_response([float(force.omega)])
        frame.omega, frame.amplitude, frame.phase = w, mag, phase
        frame.marker = (float(force.omega), float(mag_w[0]), float(phase_w[0]))

    def at_time(self, frame: Frame, time: float) -> tuple[float, float]:
        """``x(time)`` from the package, and the force there as a fraction of its largest value."""
        values = frame.values
        x = float(frame.system.response(time, x0=values["x0"], v0=values["v0"], force=frame.force))
        push = 0.0
        if self.story.kind == "pulse":
            push = 1.0 if self.story.at <= time < self.story.at + values["width"] else 0.0
        elif frame.force is not None:
            f = frame.force(self.t)
            top = float(np.max(np.abs(f)))
            push = float(frame.force(time)) / top if top > 0 else 0.0
        return x, push

    # -- show -------------------------------------------------------------------------
    def show(self, frame: Frame) -> None:
        """Put ``frame`` into the artists (in place) and move the time marker to ``t``."""
        self._frame = frame
        t = frame.t
        for key, y in frame.curves.items():
            self.lines[key].set_data(t, y)
        finite = np.concatenate([y[np.isfinite(y)] for y in frame.curves.values()])
        self._set_ylim(self.ax_x, float(finite.min()), float(finite.max()))
        biggest = float(np.max(np.abs(frame.curves["x"])))
        reach = self.drawing.reach
        self.drawing.scale = 1.0 if biggest <= reach else reach / biggest
        if self.story.kind == "pulse":
            self.span.set_x(self.story.at)
            self.span.set_width(frame.values["width"])
        if frame.omega is not None:
            self._show_frequency(frame)
        case = str(frame.system.damping)
        if self.title.get_text() != case:
            self.title.set_text(case)
            self._stale.add(self.ax_drawing)
        self.show_time(frame.values["t"])

    def _show_frequency(self, frame: Frame) -> None:
        amplitude = np.where(np.isfinite(frame.amplitude), frame.amplitude, np.nan)
        self.lines["amplitude"].set_data(frame.omega, amplitude)
        self.lines["phase"].set_data(frame.omega, frame.phase)
        w, a, phi = frame.marker
        self.lines["amplitude_marker"].set_data([w], [a])
        self.lines["phase_marker"].set_data([w], [phi])
        # An undamped peak is infinite: show up to 20 times the static response 1/k.
        top = min(float(np.nanmax(amplitude)), 20 * amplitude[0])
        if math.isfinite(a):
            top = max(top, a)
        self._set_ylim(self.ax_amplitude, 0.0, top, floor=True)

    def _set_ylim(self, ax: Any, lo: float, hi: float, floor: bool = False) -> None:
        current = ax.get_ylim() if self._background is not None else None
        new = _limits(current, lo, hi)
        if floor:  # the amplitude axis starts at 0
            new = (0.0, new[1])
        if new != current:
            ax.set_ylim(*new)
            self._stale.add(ax)

    def show_time(self, time: float) -> None:
        """Move the drawing, the time marker and the dot to ``time`` (the curves stay)."""
        frame = self._frame
        x, push = self.at_time(frame, time)
        self.drawing.update(x, force=push)
        self.cursor.set_xdata([time, time])
        self.dot.set_data([time], [x])
        frame.values["t"] = float(time)

    # -- render -----------------------------------------------------------------------
    def render(self) -> bool:
        """Draw into the canvas' buffer; ``True`` when some axes had to be redrawn.

        The first time (or after a resize) the whole figure is drawn without its moving
        artists and kept as the background; later, only the axes whose limits or title
        changed are redrawn into it (see :meth:`_redraw_stale`), then the moving artists
        are drawn over it.
        """
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        canvas = self.figure.canvas
        size = canvas.get_width_height()
        full = self._background is None or size != self._size
        redrawn = full or bool(self._stale)
        for artist in self.moving:
            artist.set_visible(not redrawn)
        renderer = canvas.get_renderer()
        if full:
            # Agg's own draw: a web canvas (ipympl) would also push this half picture
            FigureCanvasAgg.draw(canvas)
            renderer = canvas.get_renderer()
            self._boxes = {ax: ax.get_tightbbox(renderer) for ax in self.figure.axes}
            self._size = size
        elif self._stale:
            canvas.restore_region(self._background)
            self._redraw_stale(renderer)
        else:
            canvas.restore_region(self._background)
        if redrawn:
            self._background = canvas.copy_from_bbox(self.figure.bbox)
            self._stale = set()
            for artist in self.moving:
                artist.set_visible(True)
        for artist in self.moving:
            artist.draw(renderer)
        return redrawn

    def _redraw_stale(self, renderer: Any) -> None:
        """Blank the stale axes' old and new extents and redraw every axes reaching into them.

        The blanked rectangle grows until no other axes reaches into it, so that each
        axes is drawn once onto blank pixels, as a full draw would draw it.
        """
        from matplotlib.patches import Rectangle
        from matplotlib.transforms import Bbox, IdentityTransform

        todo = set(self._stale)
        while True:
            boxes = [self._boxes[ax] for ax in todo] + [ax.get_tightbbox(renderer) for ax in todo]
            box = Bbox.union(boxes)
            x0, y0 = max(math.floor(box.x0) - 2, 0), max(math.floor(box.y0) - 2, 0)
            x1, y1 = math.ceil(box.x1) + 2, math.ceil(box.y1) + 2
            region = Bbox([[x0, y0], [x1, y1]])
            more = {
                ax for ax in self._boxes if ax not in todo and self._boxes[ax].overlaps(region)
            }
            if not more:
                break
            todo |= more
        blank = Rectangle(
            (x0, y0), x1 - x0, y1 - y0, transform=IdentityTransform(),
            facecolor=self.figure.get_facecolor(), edgecolor="none", antialiased=False,
        )  # fmt: skip
        blank.set_figure(self.figure)
        blank.draw(renderer)
        for ax in sorted(todo, key=lambda a: a.get_zorder()):
            ax.draw(renderer)
            self._boxes[ax] = ax.get_tightbbox(renderer)

    def image(self, format: str = "jpeg") -> bytes:
        """The canvas' buffer as an image (after :meth:`render`): ``"jpeg"`` or ``"png"``."""
        from PIL import Image

        canvas = self.figure.canvas
        pixels = Image.frombuffer(
            "RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1
        )
        buffer = io.BytesIO()
        if format == "png":
            pixels.save(buffer, format="png", compress_level=1)
        else:
            pixels.convert("RGB").save(buffer, format="jpeg", quality=90)
        return buffer.getvalue()
