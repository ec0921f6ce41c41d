"""Static plots: each ``plot_*(..., ax=None)`` draws on ``ax`` (or a new one) and returns it.

Curves are told apart by line style as well as by colour (the Okabe-Ito palette of
:data:`oscillation.style.PALETTE`), so they stay distinct in greyscale and for
colour-blind readers, and each carries a label (``"r = 4"``) for its legend.
Nothing here calls ``plt.show()``.

Examples
--------
>>> import oscillation as osc
>>> ax = plot_displacement([osc.Oscillator(1, r, 1) for r in (4, 7, 10)], x0=2)
>>> [line.get_label() for line in ax.get_lines()[:3]]
['r = 4', 'r = 7', 'r = 10']
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ._format import fmt, system_text
from ._optional import require
from .convergence import pulse_errors
from .energy import energies
from .forcing import Force, Harmonic, Pulse, Step
from .frequency_plots import (
    bode_range,
    plot_amplitude,
    plot_bode,
    plot_phase,
    plot_transmissibility,
)
from .model import Oscillator, check_system
from .style import (
    PALETTE,
    PAPER_R,
    STYLES,
    as_systems,
    axes_or_new,
    line_style,
    text_size,
    time_grid,
)

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from .stepinfo import StepInfo

__all__ = [
    "PAPER_R",
    "STYLES",
    "bode_range",
    "plot_amplitude",
    "plot_bode",
    "plot_comparison",
    "plot_displacement",
    "plot_energy",
    "plot_forced_response",
    "plot_phase",
    "plot_phase_portrait",
    "plot_pulse",
    "plot_pulse_error",
    "plot_steady_state",
    "plot_step_info",
    "plot_step_specs",
    "plot_transmissibility",
]

# plot_amplitude, plot_phase, plot_bode, plot_transmissibility and bode_range live in
# oscillation.frequency_plots.
# energies and pulse_errors moved to the numeric layer (oscillation.energy and
# oscillation.convergence); they stay importable from here, where the book finds them.
# PAPER_R and STYLES live in oscillation.style and stay importable from here too.


def plot_displacement(
    systems: Oscillator | Sequence[Oscillator],
    *,
    x0: Any = 0,
    v0: Any = 0,
    force: Force | None = None,
    t: tuple[float, float] | np.typing.ArrayLike = (0.0, 20.0),
    labels: Sequence[str] | None = None,
    label_at: float | None = None,
    ax: Axes | None = None,
    num: int = 801,
) -> Axes:
    """``x(t)`` of one or several oscillators from the same initial state.

    Parameters
    ----------
    systems : Oscillator or sequence of Oscillator
        One curve each.
    x0, v0 : number
        Initial displacement and velocity.
    force : Force, optional
        The driving force.
    t : (start, stop) or array_like
        The time span (``num`` points) or the times themselves.
    labels : sequence of str, optional
        One per curve (default ``"r = ..."``).
    label_at : float, optional
        Also write each label next to its curve at this time (as the paper does).
    ax : Axes, optional
        Where to draw.
    num : int
        Points per curve when ``t`` is a span.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import oscillation as osc
    >>> ax = plot_displacement(osc.Oscillator(1, 2, 1), x0=2, t=(0, 20))
    >>> float(ax.get_lines()[0].get_ydata()[0])
    2.0
    """
    systems = as_systems(systems)
    ax = axes_or_new(ax)
    tt = time_grid(t, num)
    for i, system in enumerate(systems):
        label = labels[i] if labels is not None else f"r = {fmt(system.r)}"
        x = system.response(tt, x0=x0, v0=v0, force=force)
        ax.plot(tt, x, linewidth=1.8, label=label, **line_style(i))
        if label_at is not None:
            xa = float(system.response([label_at], x0=x0, v0=v0, force=force)[0])
            ax.annotate(
                label,
                (label_at, xa),
                xytext=(4, 4),
                textcoords="offset points",
                fontsize=text_size(0.9),
                color=line_style(i)["color"],
            )
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    ax.set_xlim(tt[0], tt[-1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x(t) (m)")
    if len(systems) > 1:
        ax.legend(fontsize=text_size(0.9))
    return ax


def plot_comparison(
    r_values: Sequence[Any] = (7, 2, 0.5, 0.2),
    *,
    m: Any = 1,
    k: Any = 1,
    x0: Any = 2,
    t: tuple[float, float] = (0.0, 20.0),
    ax: Axes | None = None,
) -> Axes:
    """Overdamped, critically damped and underdamped motion on one set of axes (Fig. 9).

    Each label names the damping case, e.g. ``"r = 2 (critically damped)"``.

    Parameters
    ----------
    r_values : sequence of number
        The damping constants to compare.
    m, k : number
        Mass and spring constant.
    x0 : number
        Initial displacement (released at rest).
    t : (start, stop)
        The time span.
    ax : Axes, optional
        Where to draw.

    Returns
    -------
    Axes

    Examples
    --------
    >>> ax = plot_comparison((7, 2))
    >>> [line.get_label() for line in ax.get_lines()[:2]]
    ['r = 7 (overdamped)', 'r = 2 (critically damped)']
    """
    systems = [Oscillator(m, r, k) for r in r_values]
    labels = [f"r = {fmt(s.r)} ({s.damping})" for s in systems]
    return plot_displacement(systems, x0=x0, t=t, labels=labels, ax=ax)


def plot_pulse(
    pulse: Pulse,
    *,
    t: tuple[float, float] = (0.0, 10.0),
    ax: Axes | None = None,
) -> Axes:
    """The rectangular pulse ``strength * delta_eps(t - at)``, its width and area marked.

    Parameters
    ----------
    pulse : Pulse
        The pulse.
    t : (start, stop)
        The time span.
    ax : Axes, optional
        Where to draw.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import math, oscillation as osc
    >>> ax = plot_pulse(osc.Pulse(width=3, at=math.pi))
    >>> round(float(max(ax.get_lines()[0].get_ydata())), 6)
    0.333333
    """
    if not isinstance(pulse, Pulse):
        raise TypeError(f"pulse must be a Pulse, got {pulse!r}")
    ax = axes_or_new(ax)
    a, w, height = float(pulse.at), float(pulse.width), pulse.height
    t0, t1 = float(t[0]), float(t[1])
    xs = [t0, a, a, a + w, a + w, t1]
    ys = [0.0, 0.0, height, height, 0.0, 0.0]
    ax.plot(xs, ys, color=PALETTE["blue"], linewidth=3, label="δ_ε(t − a)")
    ax.fill_between([a, a + w], [height, height], color=PALETTE["sky"], alpha=0.35, linewidth=0)
    ax.annotate(
        "",
        (a, 0.5 * height),
        (a + w, 0.5 * height),
        arrowprops={"arrowstyle": "<->", "color": PALETTE["black"]},
    )
    ax.text(a + w / 2, 0.5 * height, f"ε = {fmt(pulse.width)}", ha="center", va="bottom")
    ax.text(
        a + w / 2,
        0.2 * height,
        f"area = {fmt(pulse.strength)}",
        ha="center",
        va="bottom",
        fontsize=text_size(0.9),
    )
    ax.text(
        a + w, height, f"  height {fmt(pulse.strength)}/ε", va="center", fontsize=text_size(0.9)
    )
    ax.set_xlim(t0, t1)
    ax.set_ylim(0.0, 1.25 * height)
    ax.set_xticks([t0, a, a + w, t1])
    ax.set_xticklabels([f"{t0:g}", f"a = {fmt(a)}", "a + ε", f"{t1:g}"])
    ax.set_xlabel("t")
    ax.set_ylabel("δ_ε(t − a)")
    return ax


def plot_forced_response(
    system: Oscillator,
    force: Force,
    *,
    t: tuple[float, float] = (0.0, 40.0),
    x0: Any = 0,
    v0: Any = 0,
    steady: bool = False,
    ax: Axes | None = None,
    num: int = 2001,
) -> Axes:
    """``x(t)`` under a driving force; optionally with the steady state for comparison.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    force : Force
        The driving force (a :class:`~oscillation.Harmonic` for ``steady=True``).
    t : (start, stop)
        The time span.
    x0, v0 : number
        Initial state.
    steady : bool
        Also draw the steady-state response (dashed).
    ax : Axes, optional
        Where to draw.
    num : int
        Points on the curve.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import oscillation as osc
    >>> ax = plot_forced_response(osc.Oscillator(1, 0.25, 4), osc.Harmonic(2, 2))
    >>> ax.get_lines()[0].get_label()
    'x(t)'
    """
    system = check_system(system)
    ax = axes_or_new(ax)
    tt = time_grid(t, num)
    ax.plot(tt, system.response(tt, x0=x0, v0=v0, force=force), label="x(t)", **line_style(0))
    if steady:
        ss = system.steady_state(force)
        ax.plot(tt, ss(tt), linewidth=1.4, label="steady state", **line_style(1))
        ax.legend(fontsize=text_size(0.9), loc="lower right")
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    ax.set_xlim(tt[0], tt[-1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x(t) (m)")
    return ax


def plot_steady_state(
    system: Oscillator,
    force: Harmonic,
    *,
    t: tuple[float, float] = (30.0, 39.0),
    ax: Axes | None = None,
    num: int = 1001,
) -> Axes:
    """The input ``f(t)`` and the steady-state response, with the phase lag marked.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    force : Harmonic
        The periodic input.
    t : (start, stop)
        The time span.
    ax : Axes, optional
        Where to draw.
    num : int
        Points per curve.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import oscillation as osc
    >>> ax = plot_steady_state(osc.Oscillator(1, 0.25, 4), osc.Harmonic(2, 2))
    >>> [line.get_label() for line in ax.get_lines()[:2]]
    ['input f(t)', 'steady-state response']
    """
    system = check_system(system)
    ax = axes_or_new(ax)
    tt = time_grid(t, num)
    ss = system.steady_state(force)
    ax.plot(tt, force(tt), linewidth=1.2, label="input f(t)", **line_style(2))
    ax.plot(tt, ss(tt), linewidth=2.4, label="steady-state response", **line_style(0))
    # Mark the lag: from a crest of the input to the next crest of the response.
    # The input is F0 cos(w t + theta) with theta = phase (minus pi/2 for a sine), the
    # response lags it by arg H(i w) = ss.phase - theta.
    w = float(force.omega)
    theta = float(force.phase) - (0.0 if force.kind == "cos" else math.pi / 2)
    arg_h = float(ss.phase) - theta
    period = 2 * math.pi / w
    crest = (-theta / w) + period * math.ceil((tt[0] + theta / w) / period)
    lag = -arg_h / w
    if crest + lag <= tt[-1]:
        y = 1.08 * max(float(ss.amplitude), abs(float(force.amplitude)))
        ax.annotate(
            "",
            (crest + lag, y),
            (crest, y),
            arrowprops={"arrowstyle": "->", "color": PALETTE["black"]},
        )
        ax.text(crest + lag / 2, y, f" φ = {arg_h:.3g} rad", ha="center", va="bottom")
        for x_ in (crest, crest + lag):
            ax.axvline(x_, color=PALETTE["grey"], linestyle=":", linewidth=0.8)
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    top = 1.35 * max(float(ss.amplitude), abs(float(force.amplitude)))
    ax.set_ylim(-top, top)
    ax.set_xlim(tt[0], tt[-1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x(t) (m),  f(t) (N)")
    ax.legend(fontsize=text_size(0.9), loc="lower right")
    return ax


def plot_energy(
    system: Oscillator,
    *,
    x0: Any = 0,
    v0: Any = 0,
    force: Force | None = None,
    t: tuple[float, float] = (0.0, 20.0),
    ax: Axes | None = None,
    num: int = 4001,
) -> Axes:
    """Kinetic, potential and dissipated energy over time, stacked, with their total.

    The total is the initial energy plus the work done by the force: a check on the
    solution that the reader can see.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    x0, v0 : number
        Initial state.
    force : Force, optional
        The driving force.
    t : (start, stop)
        The time span (starting at 0).
    ax : Axes, optional
        Where to draw.
    num : int
        Points on the grid.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import oscillation as osc
    >>> ax = plot_energy(osc.Oscillator(1, 0.2, 1), x0=2)
    >>> [c.get_label() for c in ax.collections]
    ['kinetic m v²/2', 'potential k x²/2', 'dissipated ∫ r v² dt']
    """
    system = check_system(system)
    ax = axes_or_new(ax)
    tt = np.linspace(float(t[0]), float(t[1]), num)
    e = energies(system, tt, x0=x0, v0=v0, force=force)
    ax.stackplot(
        tt, e["kinetic"], e["potential"], e["dissipated"],
        labels=["kinetic m v²/2", "potential k x²/2", "dissipated ∫ r v² dt"],
        colors=[PALETTE["vermillion"], PALETTE["sky"], "#bbbbbb"],
        hatch=["", "//", ".."], edgecolor="white", linewidth=0.3,
    )  # fmt: skip
    m, _, k = system.floats
    e0 = 0.5 * m * float(v0) ** 2 + 0.5 * k * float(x0) ** 2
    ax.plot(tt, e0 + e["work"], color=PALETTE["black"], linestyle="--", label="initial + work")
    ax.set_xlim(tt[0], tt[-1])
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("energy (J)")
    ax.legend(fontsize=text_size(0.8), loc="center right")
    return ax


def plot_phase_portrait(
    systems: Oscillator | Sequence[Oscillator],
    *,
    x0: Any = 0,
    v0: Any = 0,
    force: Force | None = None,
    t: tuple[float, float] = (0.0, 20.0),
    labels: Sequence[str] | None = None,
    ax: Axes | None = None,
    num: int = 2001,
) -> Axes:
    """The trajectory ``(x(t), v(t))`` in the phase plane, its start marked.

    Parameters
    ----------
    systems : Oscillator or sequence of Oscillator
        One trajectory each.
    x0, v0 : number
        Initial state.
    force : Force, optional
        The driving force.
    t : (start, stop)
        The time span.
    labels : sequence of str, optional
        One per trajectory (default ``"r = ..."``).
    ax : Axes, optional
        Where to draw.
    num : int
        Points per trajectory.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import oscillation as osc
    >>> ax = plot_phase_portrait(osc.Oscillator(1, 0, 1), x0=2, t=(0, 6.3))
    >>> x, v = ax.get_lines()[0].get_data()
    >>> bool(np.allclose(x**2 + v**2, 4.0))  # a circle of radius 2
    True
    """
    systems = as_systems(systems)
    ax = axes_or_new(ax)
    tt = time_grid(t, num)
    for i, system in enumerate(systems):
        label = labels[i] if labels is not None else f"r = {fmt(system.r)}"
        x = system.response(tt, x0=x0, v0=v0, force=force)
        v = system.velocity(tt, x0=x0, v0=v0, force=force)
        ax.plot(x, v, linewidth=1.5, label=label, **line_style(i))
    ax.plot([float(x0)], [float(v0)], marker="o", color=PALETTE["black"], linestyle="none")
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    ax.axvline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("v = x' (m/s)")
    ax.legend(fontsize=text_size(0.9))
    return ax


def plot_pulse_error(
    system: Oscillator,
    at: float,
    widths: np.typing.ArrayLike | None = None,
    strength: float = 1.0,
    *,
    t_max: float | None = None,
    ax: Axes | None = None,
) -> Axes:
    """How fast the pulse response approaches the impulse response, on log-log axes.

    Plots :func:`oscillation.convergence.pulse_errors` against ``eps`` with a slope-1
    guide: the error of replacing ``strength * delta_eps(t - a)`` by
    ``strength * delta(t - a)`` is of first order in ``eps``.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    at : float
        Start of the pulse.
    widths : array_like, optional
        Pulse widths (default 20 from 0.001 to 3, evenly spaced in log).
    strength : float
        Area of the pulse.
    t_max : float, optional
        End of the time span compared.
    ax : Axes, optional
        Where to draw.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import math, oscillation as osc
    >>> ax = plot_pulse_error(osc.Oscillator(1, 3, 1), math.pi, [0.01, 0.1, 1.0], 5)
    >>> ax.get_xscale(), ax.get_yscale()
    ('log', 'log')
    """
    system = check_system(system)
    ax = axes_or_new(ax)
    if widths is None:
        widths = np.logspace(-3, math.log10(3), 20)
    widths = np.asarray(widths, dtype=float)
    err = pulse_errors(system, at, widths, strength, t_max)
    ax.loglog(widths, err, marker="o", label="max |x_ε − x_δ|", **line_style(0))
    i = int(np.argmin(widths))
    ax.loglog(
        widths, err[i] * widths / widths[i], label="slope 1 (∝ ε)", linewidth=1.0, **line_style(1)
    )
    ax.set_xlabel("pulse width ε")
    ax.set_ylabel("largest difference (m)")
    ax.set_title(
        f"{system_text(system)}: {fmt(strength)} δ_ε vs {fmt(strength)} δ at t = {fmt(at)}",
        fontsize=text_size(1),
    )
    ax.legend(fontsize=text_size(0.9))
    return ax


def plot_step_info(
    system: Oscillator,
    amplitude: Any = 1,
    *,
    settling: Any = 0.02,
    rise: tuple[Any, Any] = (0.1, 0.9),
    t: tuple[float, float] | None = None,
    ax: Axes | None = None,
    num: int = 1601,
) -> Axes:
    """The step response from rest, annotated with its :meth:`~oscillation.Oscillator.step_info`.

    Draws ``x(t)`` under ``Step(amplitude)``, the steady state ``x_ss`` and the settling
    band ``x_ss (1 ± settling)`` (shaded), the two rise levels with their crossings, the
    peak with its overshoot and the settling time; the legend gives the numbers.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    amplitude : number
        The height of the step (N), nonzero.
    settling : number
        The settling band, a fraction of ``|x_ss|`` in ``(0, 1)``.
    rise : (number, number)
        The rise-time levels, fractions of ``x_ss``.
    t : (start, stop), optional
        The time span; default from 0 to 1.3 times the settling time (ten damped
        periods for an undamped system).
    ax : Axes, optional
        Where to draw.
    num : int
        Points on the curve.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import oscillation as osc
    >>> from oscillation.style import new_figure
    >>> ax = plot_step_info(osc.Oscillator(1, 0.4, 4), ax=new_figure((6, 4), 50).add_subplot())
    >>> [line.get_label() for line in ax.get_lines()][:2]
    ['x(t)', 'x_ss = 0.25 m']
    >>> ax.get_lines()[3].get_label()
    'peak: t_p = 1.58 s, overshoot 72.9 %'
    """
    system = check_system(system)
    info = system.step_info(amplitude, settling=settling, rise=rise)
    ax = axes_or_new(ax)
    if t is None:
        end = info.settling_time * 1.3
        t = (0.0, end if math.isfinite(end) else 10 * system.damped_period)
    tt = time_grid(t, num)
    x = system.response(tt, force=Step(amplitude))
    ss, band, (lo, hi) = info.steady_state_value, float(settling), (float(v) for v in rise)
    ax.plot(tt, x, linewidth=1.8, label="x(t)", **line_style(0))
    grey = PALETTE["grey"]
    ax.axhline(ss, color=grey, linestyle="--", linewidth=1.0, label=f"x_ss = {ss:.3g} m")
    ax.axhspan(ss * (1 - band), ss * (1 + band), color=PALETTE["green"], alpha=0.18,
               label=f"±{100 * band:g} % band")  # fmt: skip
    _mark_step_info(ax, info, tt, x / ss, lo, hi)
    ax.axhline(0.0, color=grey, linewidth=0.6, zorder=0.5)
    ax.set_xlim(tt[0], tt[-1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x(t) (m)")
    ax.legend(fontsize=text_size(0.85), loc="lower right")
    return ax


def _mark_step_info(
    ax: Axes, info: StepInfo, tt: np.ndarray, y: np.ndarray, lo: float, hi: float
) -> None:
    """The rise crossings, the peak with its overshoot and the settling time on ``ax``.

    ``y = x / x_ss`` rises monotonically up to its first peak (or for good), so the lower
    crossing is read off the curve and the upper one is ``rise_time`` later.
    """
    ss = info.steady_state_value
    top = int(np.argmax(y)) + 1 if math.isfinite(info.peak_time) else y.size
    t_lo = float(np.interp(lo, y[:top], tt[:top]))
    t_hi = t_lo + info.rise_time
    ax.plot([t_lo, t_hi], [lo * ss, hi * ss], "s", color=PALETTE["orange"], markersize=5,
            label=f"rise {100 * lo:g}-{100 * hi:g} %: t_r = {info.rise_time:.3g} s")  # fmt: skip
    if math.isfinite(info.peak_time):
        peak = ss * (1 + info.overshoot / 100)
        label = f"peak: t_p = {info.peak_time:.3g} s, overshoot {info.overshoot:.3g} %"
        ax.plot([info.peak_time], [peak], "o", color=PALETTE["vermillion"], ms=6, label=label)
        ax.vlines(info.peak_time, ss, peak, color=PALETTE["vermillion"], linewidth=1.2)
    if math.isfinite(info.settling_time):
        ax.axvline(info.settling_time, color=PALETTE["purple"], linestyle=":", linewidth=1.4,
                   label=f"settled: t_s = {info.settling_time:.3g} s")  # fmt: skip


def plot_step_specs(
    zeta: np.typing.ArrayLike | None = None,
    *,
    settling: Any = 0.02,
    ax: Sequence[Axes] | None = None,
) -> tuple[Axes, Axes]:
    """Overshoot and settling time of the step response against the damping ratio.

    Above, the overshoot of :meth:`~oscillation.Oscillator.step_info` and the closed
    form ``100 exp(-zeta pi / sqrt(1 - zeta^2))`` (dashed); below, the exact settling
    time in units of ``1/w0`` (it jumps where one more extremum leaves the band) and
    the envelope estimate ``ln(1 / (settling sqrt(1 - zeta^2))) / zeta`` (dashed).

    Parameters
    ----------
    zeta : array_like, optional
        Damping ratios in ``(0, 1)``; default 199 of them from 0.005 to 0.995.
    settling : number
        The settling band, a fraction of the steady state.
    ax : (Axes, Axes), optional
        The overshoot and the settling-time axes (default: a new figure, two panels).

    Returns
    -------
    (Axes, Axes)
        The overshoot and the settling-time axes.

    Examples
    --------
    >>> from oscillation.style import new_figure
    >>> axes = new_figure((6, 5), 50).subplots(2)
    >>> over_ax, settle_ax = plot_step_specs([0.1, 0.5, 0.9], ax=axes)
    >>> z, over = over_ax.get_lines()[0].get_data()
    >>> over.round(3)
    array([72.925, 16.303,  0.152])
    """
    z = np.asarray(np.linspace(0.005, 0.995, 199) if zeta is None else zeta, dtype=float)
    if z.ndim != 1 or z.size < 1 or not np.all((z > 0) & (z < 1)):
        raise ValueError(f"zeta must be damping ratios strictly between 0 and 1, got {zeta!r}")
    band = float(settling)
    infos = [Oscillator.from_natural(1.0, float(v)).step_info(settling=settling) for v in z]
    if ax is None:
        plt = require("matplotlib.pyplot", purpose="the plots")
        fig = plt.figure(layout="constrained")
        over_ax, settle_ax = fig.subplots(2, 1, sharex=True)
    else:
        over_ax, settle_ax = ax
    root = np.sqrt(1 - z * z)
    over_ax.plot(z, [i.overshoot for i in infos], label="step_info()", **line_style(0))
    over_ax.plot(z, 100 * np.exp(-z * np.pi / root), label="100 exp(-ζπ/√(1-ζ²))",
                 linewidth=1.0, **line_style(1))  # fmt: skip
    over_ax.set_ylabel("overshoot (%)")
    over_ax.set_ylim(bottom=0.0)
    settle_ax.plot(z, [i.settling_time for i in infos], label="step_info()", **line_style(0))
    settle_ax.plot(z, np.log(1 / (band * root)) / z, label="envelope estimate",
                   linewidth=1.0, **line_style(1))  # fmt: skip
    settle_ax.set_yscale("log")
    settle_ax.set_ylabel(f"ω0 t_s ({100 * band:g} % band)")
    settle_ax.set_xlabel("damping ratio ζ")
    settle_ax.set_xlim(0.0, 1.0)
    for a in (over_ax, settle_ax):
        a.grid(True, which="both", linewidth=0.4, alpha=0.5)
        a.legend(fontsize=text_size(0.85))
    return over_ax, settle_ax
