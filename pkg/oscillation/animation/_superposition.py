"""Superposition animated: the blows accumulating into the response, beats approaching resonance.

:func:`blows` animates the blows of :func:`oscillation.plots.plot_blows` adding up,
:func:`beats_sweep` the beats of :func:`oscillation.plots.plot_beats` as the driving
frequency approaches ``ω0``.

Examples
--------
>>> import oscillation as osc
>>> anim = beats_sweep(osc.Oscillator(1, 0, 4), [1.5, 1.8], dpi=20)
>>> anim.frame_count
2
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .._docs import fill
from .._numbers import check_number
from ..forcing import Force, ForceSum, Harmonic
from ..model import Oscillator, check_system
from ..plots._format import describe_force, fmt, system_text
from ..plots._format import number as text_number
from ..plots._style import PALETTE, colour, foreground, text_size
from ..plots._superposition import (
    SECULAR,
    blow_curves,
    box,
    draw_exact,
    draw_force,
    secular_growth,
    time_axis,
)
from ..superposition import as_blows, beat_envelope
from ._defaults import defaults, frame_rate
from ._frame import animation_figure
from ._player import Animation, Panel, compose

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.lines import Line2D

__all__ = ["BeatsAnimation", "BlowsAnimation", "beats_sweep", "blows"]


@fill()
class BlowsAnimation(Animation):
    """What :func:`blows` returns: an :class:`Animation` with the blows and their sums.

    %(animation_handles)s
    %(curves_t)s
    train : ForceSum
        The blows (:func:`~oscillation.superposition.as_blows`).
    sums : ndarray
        Row ``i``: the response to blows ``0..i`` on ``t``.
    exact : ndarray
        The exact response to the force on ``t``.
    sum_line : matplotlib.lines.Line2D
        The running sum (the moving curve).
    """

    t: np.ndarray
    train: ForceSum
    sums: np.ndarray
    exact: np.ndarray
    sum_line: Line2D


def _blows_force_panel(ax: Axes, force: Force, train: ForceSum, t: np.ndarray) -> Panel:
    """The blows so far (blue stems) over the grey ones still to come."""
    draw_force(ax, force, train, t)
    taus = np.array([b.at for b in train.terms])
    heights = force(taus)
    stems = ax.vlines([], [], [], color=colour(0), linewidth=2.0, zorder=10)
    (current,) = ax.plot([], [], "o", color=colour(1), markeredgecolor=foreground(),
                         zorder=10.1)  # fmt: skip
    ax.tick_params(labelbottom=False)

    def update(i: int) -> None:
        done = zip(taus[: i + 1], heights[: i + 1], strict=True)
        stems.set_segments([[(tau, 0.0), (tau, h)] for tau, h in done])
        current.set_data([taus[i]], [heights[i]])

    return Panel([stems, current], update)


def _blows_response_panel(
    ax: Axes, t: np.ndarray, sums: np.ndarray, exact: np.ndarray, train: ForceSum
) -> Panel:
    """The newest blow's response (thin), the running sum (thick) and the count."""
    draw_exact(ax, t, exact, sums)
    (newest,) = ax.plot(t, sums[0], color=colour(1), linewidth=1.0,
                        label="the newest blow's response", zorder=10)  # fmt: skip
    (total,) = ax.plot(t, sums[0], color=colour(0), linewidth=2.2,
                       label="sum of the blows so far", zorder=10.1)  # fmt: skip
    ax.legend(loc="upper right", fontsize=text_size(0.8))
    label = ax.text(0.02, 0.95, "", transform=ax.transAxes, ha="left", va="top",
                    fontsize=text_size(1), zorder=10.2, bbox=box())  # fmt: skip
    n = len(train.terms)

    def update(i: int) -> None:
        newest.set_ydata(sums[i] - (sums[i - 1] if i else 0.0))
        total.set_ydata(sums[i])
        label.set_text(f"blow {i + 1} of {n}")

    return Panel([newest, total, label], update)


@fill(fps_key="sweep.fps")
def blows(
    system: Oscillator,
    force: Force,
    count: int = 40,
    *,
    span: tuple[float, float] | None = None,
    t_max: float | None = None,
    fps: float | None = None,
    dpi: float | None = None,
    title: str | None = None,
    caption: str | None = None,
    number: int | None = None,
) -> BlowsAnimation:
    """The blows accumulating into the response: the convolution integral, animated.

    The force is cut into ``count`` blows (:func:`~oscillation.superposition.as_blows`).
    Frame ``i`` marks blows ``0..i`` on the force (above) and shows, below, the response
    to the newest blow alone (thin), the sum of the responses to all blows so far (thick)
    and the exact response to the force (dashed); in the last frame the sum is the
    midpoint rule of ``∫ h(t − τ) f(τ) dτ``.

    Parameters
    ----------
    system : Oscillator
        The oscillator, at rest before the force.
    force : Force
        The force.
    count : int
        The number of blows, one per frame.
    span, t_max
        As for :func:`oscillation.plots.plot_blows`.
    %(animation_keywords)s

    Returns
    -------
    BlowsAnimation
        With ``sums`` the running sums and ``exact`` the exact response on ``t``.

    Examples
    --------
    >>> import oscillation as osc
    >>> anim = blows(osc.Oscillator(1, 0.2, 4), osc.Pulse(1, width=1), 5, dpi=30)
    >>> anim.frame_count, anim.parameter.tolist()
    (5, [1.0, 2.0, 3.0, 4.0, 5.0])
    """
    system = check_system(system)
    train = as_blows(force, count, span=span)
    t = time_axis(system, train, t_max)
    sums = blow_curves(system, train, t)
    exact = system.response(t, force=force)
    fig = animation_figure(dpi=dpi)
    grid = fig.add_gridspec(2, 1, height_ratios=[1.0, 1.6])
    ax_f = fig.add_subplot(grid[0])
    ax_x = fig.add_subplot(grid[1], sharex=ax_f)
    title = title or f"The response as a sum of blows: {system_text(system)}"
    fig.suptitle(title, fontsize=text_size(1), wrap=True)
    whole = compose(
        [
            _blows_force_panel(ax_f, force, train, t),
            _blows_response_panel(ax_x, t, sums, exact, train),
        ]
    )
    n = len(train.terms)
    if caption is None:
        caption = (
            f"Animation: the response of {system_text(system)}, at rest, to the force "
            f"f(t) = {describe_force(force)} cut into {n} blows; one by one each blow's "
            "response is added to the sum, "
            "which approaches the exact response (dashed)."
        )
    return BlowsAnimation(
        fig, whole.update, whole.moving, fps=frame_rate(fps, "sweep.fps"),
        parameter=np.arange(1, n + 1), parameter_name="blows", title=title, caption=caption,
        number=number, t=t, train=train, sums=sums, exact=exact, sum_line=whole.moving[3],
    )  # fmt: skip


@fill()
class BeatsAnimation(Animation):
    """What :func:`beats_sweep` returns: an :class:`Animation` with its curves.

    %(animation_handles)s
    %(curves_t)s
    responses, envelopes : ndarray
        Row ``i``: ``x(t)`` and ``|Z(t)|`` at the ``i``-th driving frequency.
    secular : ndarray
        ``F0 t/(2 m ω0)`` on ``t``.
    line : matplotlib.lines.Line2D
        The moving ``x(t)``.
    """

    t: np.ndarray
    responses: np.ndarray
    envelopes: np.ndarray
    secular: np.ndarray
    line: Line2D


def _check_omegas(omegas: Any) -> np.ndarray:
    message = f"omegas must be a non-empty sequence of positive numbers, got {omegas!r}"
    try:
        arr = np.asarray(omegas, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(message) from None
    if isinstance(omegas, str) or arr.ndim != 1 or arr.size == 0:
        raise TypeError(message)
    if not np.all(np.isfinite(arr) & (arr > 0)):
        raise ValueError(message)
    return arr


def _beats_panel(
    ax: Axes, t: np.ndarray, data: tuple[np.ndarray, np.ndarray], omegas: np.ndarray, w0: float
) -> Panel:
    responses, envelopes = data
    (line,) = ax.plot(t, responses[0], color=colour(0), linewidth=1.2, zorder=10)
    style = {"color": colour(1), "linestyle": "--", "linewidth": 1.6}
    (upper,) = ax.plot(t, envelopes[0], zorder=10.1, label="envelope ±|Z(t)|", **style)
    (lower,) = ax.plot(t, -envelopes[0], zorder=10.2, **style)
    ax.legend(loc="upper left", fontsize=text_size(0.8))
    label = ax.text(0.98, 0.04, "", transform=ax.transAxes, ha="right", va="bottom",
                    fontsize=text_size(1), zorder=10.3, bbox=box())  # fmt: skip

    def update(i: int) -> None:
        line.set_ydata(responses[i])
        upper.set_ydata(envelopes[i])
        lower.set_ydata(-envelopes[i])
        gap = abs(w0 - omegas[i])
        period = f"beat period {2 * math.pi / gap:.1f} s" if gap > 1e-12 else "no beats"
        label.set_text(f"ω = {omegas[i]:.3f} rad/s, {period}")

    return Panel([line, upper, lower, label], update)


@fill(fps_key="sweep.fps")
def beats_sweep(
    system: Oscillator,
    omegas: Sequence[float],
    *,
    amplitude: float = 1,
    t_max: float | None = None,
    fps: float | None = None,
    dpi: float | None = None,
    title: str | None = None,
    caption: str | None = None,
    number: int | None = None,
) -> BeatsAnimation:
    """Beats from rest as the driving frequency runs through ``omegas`` towards ``ω0``.

    Each frame shows ``x(t)`` for ``m x'' + r x' + k x = F0 cos ωt`` from rest at the
    frame's ``ω``, inside its envelope ``±|Z(t)|``
    (:func:`~oscillation.superposition.beat_envelope`), which for ``r = 0`` is
    ``2 F0/(k − mω²) |sin((ω0 − ω)t/2)|``, with its beat period ``2π/|ω0 − ω|`` (the time
    from one silence to the next); the dotted lines ``±F0 t/(2 m ω0)`` are the limit
    ``ω → ω0``, the secular growth at resonance.

    Parameters
    ----------
    system : Oscillator
        The oscillator, undamped or underdamped (``r**2 < 4 m k``).
    omegas : sequence of float
        The driving frequencies (rad/s), one per frame.
    amplitude : float
        ``F0``, the amplitude of the force (N).
    t_max : float, optional
        End of the time axis (default two beat periods of the first ω, ``4π/|ω0 − ω|``,
        a whole period of the slow factor ``sin((ω0 − ω)t/2)``).
    %(animation_keywords)s

    Returns
    -------
    BeatsAnimation
        ``parameter`` holds the ω values.

    Examples
    --------
    >>> anim = beats_sweep(Oscillator(1, 0, 4), [1.6, 1.9, 2.0], amplitude=2, dpi=30)
    >>> anim.frame_count, round(float(anim.t[-1]), 4)  # 4π/(2 − 1.6)
    (3, 31.4159)
    >>> bool(np.allclose(anim.envelopes[-1], anim.secular))  # at ω = ω0
    True
    """
    system = check_system(system)
    omegas = _check_omegas(omegas)
    if system.damping not in (system.damping.UNDAMPED, system.damping.UNDERDAMPED):
        raise ValueError(f"system must be underdamped (r**2 < 4 m k), got {system_text(system)}")
    w0 = system.natural_frequency
    if t_max is None:
        gap = abs(w0 - omegas[0])
        t_max = 4 * math.pi / gap if gap > 1e-12 else 20 * math.pi / w0
    t = np.linspace(0.0, float(check_number("t_max", t_max, positive=True)), 1201)
    forces = [Harmonic(amplitude, float(w)) for w in omegas]
    responses = np.array([system.response(t, force=f) for f in forces])
    envelopes = np.array([beat_envelope(system, f, t) for f in forces])
    secular = secular_growth(system, amplitude, t)
    width, height = defaults["figsize"]
    fig = animation_figure((width, 0.9 * height), dpi)
    ax = fig.add_subplot()
    ax.plot(t, secular, color=colour(5), linestyle=":", linewidth=1.4, label=SECULAR)
    ax.plot(t, -secular, color=colour(5), linestyle=":", linewidth=1.4)
    top = 1.05 * max(float(np.max(envelopes)), float(np.max(np.abs(responses))))
    ax.set(xlim=(0.0, t[-1]), ylim=(-top, top), xlabel="t (s)", ylabel="x(t) (m)")
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    default = (
        f"Beats as ω → $\\omega_0$ = {text_number(w0)} rad/s ({system_text(system)},"
        f" $F_0$ = {fmt(amplitude)})"
    )
    title = title or default
    ax.set_title(title, fontsize=text_size(1), wrap=True, pad=text_size(0.6))
    panel = _beats_panel(ax, t, (responses, envelopes), omegas, w0)
    if caption is None:
        caption = (
            f"Animation: the response from rest of {system_text(system)} to "
            f"{fmt(amplitude)} cos ωt as ω runs from {omegas[0]:g} to {omegas[-1]:g} rad/s "
            f"(ω0 = {w0:g}); the beats inside the dashed envelope grow longer and taller, "
            "towards the dotted secular growth F0 t/(2 m ω0)."
        )
    return BeatsAnimation(
        fig, panel.update, panel.moving, fps=frame_rate(fps, "sweep.fps"), parameter=omegas,
        parameter_name="omega", title=title, caption=caption, number=number, t=t,
        responses=responses, envelopes=envelopes, secular=secular, line=panel.moving[0],
    )  # fmt: skip
