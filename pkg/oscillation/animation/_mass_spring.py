"""The mass on its spring, animated: the paper's Figs. 2, 4, 6, 8, 11 and 12.

:func:`mass_spring` is composed of panels: the mechanism, the ``x(t)`` curve, the
``f(t)`` force and the energy bar. Each panel builder takes its Axes and the
precomputed motion and returns its moving artists with their ``update(i)``.

Examples
--------
>>> import oscillation as osc
>>> anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, duration=10, frames=5, dpi=40)
>>> anim.frame_count, anim.times.tolist()
(5, [0.0, 2.5, 5.0, 7.5, 10.0])
>>> anim.frame(0).shape  # 6.4 x 4 inches at 40 dpi, and 44 px kept for the video's controls
(204, 256, 3)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._docs import fill
from .._numbers import check_count
from ..forcing import Force, Impulse
from ..model import check_system
from ..plots._format import describe_force, fmt, system_text
from ..plots._style import PALETTE, background, colour, foreground, text_size
from ._defaults import defaults
from ._frame import animation_figure
from ._player import Animation, Panel, compose

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.gridspec import GridSpec
    from matplotlib.lines import Line2D
    from matplotlib.patches import Rectangle

    from ..model import Oscillator
    from ._drawing import MassSpringDrawing

__all__ = [
    "MassSpringAnimation",
    "mass_spring",
]


@fill()
class MassSpringAnimation(Animation):
    """What :func:`mass_spring` returns: an :class:`Animation` with handles on its parts.

    %(animation_handles)s
    system : Oscillator
        The oscillator animated.
    x : ndarray
        The displacement at each frame time.
    marker : matplotlib.lines.Line2D
        The square on the ``x(t)`` curve that moves with the mass.
    drawing : MassSpringDrawing
        The mechanism.
    force_marker : matplotlib.lines.Line2D or None
        The dot on the ``f(t)`` curve (``None`` without a continuous force).
    energy_bars : list of matplotlib.patches.Rectangle or None
        The kinetic, potential and dissipated parts of the energy bar (``None``
        without ``energy=True``).
    """

    system: Oscillator
    x: np.ndarray
    marker: Line2D
    drawing: MassSpringDrawing
    force_marker: Line2D | None
    energy_bars: list[Rectangle] | None


# -- the mass-spring animation ---------------------------------------------------------------
@dataclass(frozen=True)
class _Motion:
    """What a mass-spring animation shows, computed once: the frames and the curves."""

    duration: float
    times: np.ndarray  # the frame times
    t: np.ndarray  # the curves' grid; it holds every frame time
    at_frames: np.ndarray  # the index in t of each frame time
    x_curve: np.ndarray  # x on t
    amax: float  # the largest |x|
    impulses: list[Impulse]
    f_curve: np.ndarray | None  # the continuous part of the force on t, if any
    f_scale: float  # its largest |f|

    @property
    def x(self) -> np.ndarray:
        return self.x_curve[self.at_frames]

    @property
    def f(self) -> np.ndarray | None:
        return None if self.f_curve is None else self.f_curve[self.at_frames]


def _motion(
    system: Oscillator, x0: Any, v0: Any, force: Force | None, duration: Any, frames: Any
) -> _Motion:
    frames = check_count("frames", defaults["frames"] if frames is None else frames)
    duration = float(duration)
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be positive, got {duration!r}")
    times = np.linspace(0.0, duration, frames)
    # The curve's grid holds every frame time: one evaluation, indexed at the frames.
    t = np.union1d(np.linspace(0.0, duration, 801), times)
    x_curve = np.asarray(system.response(t, x0=x0, v0=v0, force=force), dtype=float)
    impulses = list(force.impulses) if force is not None else []
    f_curve = force(t) if force is not None and len(impulses) < len(force.terms) else None
    return _Motion(
        duration=duration, times=times, t=t, at_frames=np.searchsorted(t, times),
        x_curve=x_curve, amax=float(np.max(np.abs(x_curve))) if x_curve.size else 0.0,
        impulses=impulses, f_curve=f_curve,
        f_scale=float(np.max(np.abs(f_curve))) if f_curve is not None else 0.0,
    )  # fmt: skip


def _mass_spring_axes(
    dpi: float | None, energy: bool, forced: bool
) -> tuple[Figure, GridSpec, Axes, Axes | None, Axes]:
    """The figure and its panels: mechanism, [energy bar], x(t) (and the grid for f(t))."""
    ratios = [1.25] + ([0.35] if energy else []) + [2.0] + ([1.2] if forced else [])
    width, height = defaults["figsize"]
    height += (1.0 if forced else 0.0) + (0.8 if energy else 0.0)
    fig = animation_figure((width, height), dpi)
    grid = fig.add_gridspec(len(ratios), 1, height_ratios=ratios)
    ax_m = fig.add_subplot(grid[0])
    # Axes are drawn in the order they are added; each moving artist must lie above
    # whatever later Axes draw, so the energy bar comes before the x(t) panel.
    ax_e = fig.add_subplot(grid[1]) if energy else None
    ax_x = fig.add_subplot(grid[2 if energy else 1])
    return fig, grid, ax_m, ax_e, ax_x


def _mechanism_panel(
    ax: Axes, motion: _Motion, *, damped: bool
) -> tuple[MassSpringDrawing, Panel]:
    """The mass on its spring; the force arrow and the blow's flash when there are any."""
    from ._drawing import MassSpringDrawing

    drawing = MassSpringDrawing(
        ax, damped=damped, max_displacement=motion.amax, force_arrow=motion.f_curve is not None,
        blow=bool(motion.impulses), animated=True,
    )  # fmt: skip
    if drawing.scale != 1.0:  # under the ground, at the left: clear of the titles
        ax.annotate(
            f"displacement drawn ×{drawing.scale:.2g}", (0.0, 0.0), xycoords="axes fraction",
            xytext=(0, -2), textcoords="offset points", fontsize=text_size(0.8),
            color=PALETTE["grey"], ha="left", va="top",
        )  # fmt: skip
    x, f, times = motion.x, motion.f, motion.times
    dt = motion.duration / max(len(times) - 1, 1)
    strikes = [float(b.at) for b in motion.impulses]
    scale = motion.f_scale

    def update(i: int) -> None:
        blow = any(a <= times[i] < a + 2.5 * dt for a in strikes)
        rel = float(f[i]) / scale if f is not None and scale > 0 else 0.0
        drawing.update(x[i], force=rel, blow=blow)

    return drawing, Panel(list(drawing.moving), update)


def _curve_panel(ax: Axes, motion: _Motion, *, xlabel: bool) -> Panel:
    """``x(t)`` over the whole span, the impulses marked; a square and a clock move."""
    ax.plot(motion.t, motion.x_curve, color=colour(0), linewidth=1.6)
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    # a little room at both ends, so that the square is whole at t = 0 and at the end
    ax.set_xlim(-0.02 * motion.duration, 1.02 * motion.duration)
    pad = 0.08 * (motion.amax or 1.0)
    ax.set_ylim(float(np.min(motion.x_curve)) - pad, float(np.max(motion.x_curve)) + pad)
    ax.set_ylabel("x(t) (m)")
    for blow in motion.impulses:
        ax.axvline(float(blow.at), color=PALETTE["orange"], linestyle="--", linewidth=1.2)
        # before the blow, from rest, the curve is still: the label goes on that side
        left = float(blow.at) > 0.15 * motion.duration
        ax.annotate(
            f"{describe_force(blow)}", (float(blow.at), 1.0),
            xycoords=("data", "axes fraction"), xytext=(-3 if left else 3, -3),
            textcoords="offset points", ha="right" if left else "left", va="top",
            fontsize=text_size(0.8), color=PALETTE["vermillion"],
        )  # fmt: skip
    times, x = motion.times, motion.x
    (marker,) = ax.plot(
        [times[0]], [x[0]], marker="s", markersize=7, linestyle="none",
        color=PALETTE["vermillion"], markeredgecolor=foreground(), zorder=20,
    )  # fmt: skip
    clock = ax.text(
        1.0,
        1.02,
        "",
        transform=ax.transAxes,
        ha="right",
        va="bottom",
        fontsize=text_size(0.9),
        zorder=20.1,
    )
    if xlabel:
        ax.set_xlabel("t (s)")
    else:
        ax.tick_params(labelbottom=False)

    def update(i: int) -> None:
        marker.set_data([times[i]], [x[i]])
        clock.set_text(f"t = {times[i]:.2f} s")

    return Panel([marker, clock], update)


def _force_panel(ax: Axes, motion: _Motion) -> Panel:
    """``f(t)`` (dashed) with a dot at the current time."""
    assert motion.f_curve is not None
    f_curve, f, times = motion.f_curve, motion.f, motion.times
    ax.plot(motion.t, f_curve, color=colour(2), linestyle="--", linewidth=1.4)
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    ax.set_ylabel("f(t) (N)")
    ax.set_xlabel("t (s)")
    fpad = 0.1 * (motion.f_scale or 1.0)
    ax.set_ylim(float(np.min(f_curve)) - fpad, float(np.max(f_curve)) + fpad)
    (dot,) = ax.plot(
        [times[0]], [f[0]], marker="o", markersize=6, linestyle="none",
        color=PALETTE["green"], markeredgecolor=foreground(), zorder=20,
    )  # fmt: skip

    def update(i: int) -> None:
        dot.set_data([times[i]], [f[i]])

    return Panel([dot], update)


def _energy_panel(ax: Axes, parts: Sequence[np.ndarray]) -> Panel:
    """A bar split into the kinetic, potential and dissipated energy at each frame."""
    from matplotlib.patches import Rectangle

    total = float(np.max(parts[0] + parts[1] + parts[2]))
    ax.set_xlim(0.0, 1.02 * total if total > 0 else 1.0)
    ax.set_ylim(0.0, 1.0)
    ax.set_yticks([])
    ax.tick_params(axis="x", labelsize=text_size(0.85), pad=1)
    ax.set_ylabel("E (J)", fontsize=text_size(0.85), rotation=0, ha="right", va="center")
    styles = [
        ("kinetic", PALETTE["vermillion"], ""),
        ("potential", PALETTE["sky"], "////"),
        ("dissipated", "#bbbbbb", ".."),
    ]
    bars = []
    for j, (name, fill_colour, hatch) in enumerate(styles):
        bar = Rectangle(
            (0.0, 0.15), 0.0, 0.7, facecolor=fill_colour, hatch=hatch, edgecolor=background(),
            linewidth=0.3, label=name, zorder=10 + 0.01 * j,
        )  # fmt: skip
        ax.add_patch(bar)
        bars.append(bar)
    ax.legend(
        handles=bars, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=3,
        fontsize=text_size(0.85), frameon=False, borderaxespad=0.1, handlelength=1.5,
        handleheight=1.0, columnspacing=1.5,
    )  # fmt: skip

    def update(i: int) -> None:
        left = 0.0
        for bar, part in zip(bars, parts, strict=True):
            bar.set_x(left)
            bar.set_width(float(part[i]))
            left += float(part[i])

    return Panel(bars, update)


def _energy_parts(
    system: Oscillator, motion: _Motion, x0: Any, v0: Any, force: Force | None
) -> list[np.ndarray]:
    """Kinetic, potential and dissipated energy at the frame times."""
    from ..energy import energies

    e = energies(system, motion.t, x0=x0, v0=v0, force=force)
    return [e[key][motion.at_frames] for key in ("kinetic", "potential", "dissipated")]


def _mass_spring_caption(
    system: Oscillator, x0: Any, v0: Any, force: Force | None, duration: float, damped: bool
) -> str:
    return (
        f"Animation of a mass on a spring{' with a dashpot' if damped else ''} "
        f"({system_text(system)}, x(0) = {fmt(x0)}, x'(0) = {fmt(v0)}"
        f"{', f(t) = ' + describe_force(force) if force is not None else ''}) over "
        f"0 ≤ t ≤ {duration:g} s; below it the displacement x(t) with a square that "
        "moves with the mass."
    )


@fill(fps_key="fps")
def mass_spring(
    system: Oscillator,
    *,
    x0: Any = 0,
    v0: Any = 0,
    force: Force | None = None,
    duration: float = 14.0,
    frames: int | None = None,
    energy: bool = False,
    fps: float | None = None,
    dpi: float | None = None,
    title: str | None = None,
    caption: str | None = None,
    number: int | None = None,
) -> MassSpringAnimation:
    """The mass on its spring (with a dashpot when ``r > 0``) above its displacement curve.

    The top panel is the mechanism, the middle one ``x(t)`` over the whole span with a
    square marker that moves with the mass; a continuous driving force gets a third
    panel ``f(t)`` with its own marker and an arrow on the mass, and an impulse a
    dashed line at its time and a flash on the mass when it strikes.

    Parameters
    ----------
    %(system)s
    x0, v0 : number
        Initial displacement and velocity.
    force : Force, optional
        The driving force (any of the force classes or their sum).
    duration : float
        Simulated time span ``[0, duration]`` (s).
    frames : int, optional
        Number of frames, at the times ``linspace(0, duration, frames)`` (default
        ``defaults["frames"]``).
    energy : bool
        Add a bar under the mechanism splitting the energy into kinetic, potential and
        dissipated parts (see :func:`oscillation.energy.energies`). The picture is 1 inch
        taller with a force panel, 0.8 inch with the energy bar.
    %(animation_keywords)s

    Returns
    -------
    MassSpringAnimation
        With ``marker`` (the moving square), ``drawing`` (the mechanism), the
        per-frame displacements ``x`` and the other handles it lists.

    Examples
    --------
    >>> import oscillation as osc
    >>> anim = mass_spring(osc.Oscillator(1, 3, 1), force=osc.Impulse(5, at=3), frames=4, dpi=30)
    >>> anim.set_frame(3)
    >>> bool(anim.marker.get_xdata()[0] == 14.0)
    True
    """
    system = check_system(system)
    motion = _motion(system, x0, v0, force, duration, frames)
    forced = motion.f_curve is not None
    fig, grid, ax_m, ax_e, ax_x = _mass_spring_axes(dpi, energy, forced)
    drawing, mechanism = _mechanism_panel(ax_m, motion, damped=float(system.r) > 0)
    under = f" under f(t) = {describe_force(force)}" if force is not None else ""
    title = title or f"{system_text(system)}{under}"
    fig.suptitle(title, fontsize=text_size(1), wrap=True)
    curve = _curve_panel(ax_x, motion, xlabel=not forced)
    f_panel = _force_panel(fig.add_subplot(grid[-1], sharex=ax_x), motion) if forced else None
    e_panel = None
    if ax_e is not None:
        e_panel = _energy_panel(ax_e, _energy_parts(system, motion, x0, v0, force))
    whole = compose([p for p in (mechanism, curve, f_panel, e_panel) if p is not None])
    if caption is None:
        caption = _mass_spring_caption(system, x0, v0, force, motion.duration, drawing.damped)
    return MassSpringAnimation(
        fig, whole.update, whole.moving, motion.times, fps=fps, title=title, caption=caption,
        number=number, system=system, x=motion.x, marker=curve.moving[0], drawing=drawing,
        force_marker=f_panel.moving[0] if f_panel is not None else None,
        energy_bars=e_panel.moving if e_panel is not None else None,
    )  # fmt: skip
