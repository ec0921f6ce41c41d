"""The frequency-response sweeps (the paper's Figs. 16 and 18) as animations.

:func:`resonance_sweep` runs the amplitude curve ``A(ω) = F0 |H(iω)|`` through a list of
damping constants, :func:`phase_sweep` the phase ``arg H(iω)``; both return a
:class:`SweepAnimation`. They are importable from :mod:`oscillation.animation` too.

Examples
--------
>>> anim = phase_sweep([0.25, 1.0], dpi=30)
>>> anim.frame_count, anim.parameter.tolist()
(2, [0.25, 1.0])
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from .._inputs import omega_grid
from ..plots._format import fmt
from ..plots._style import PALETTE, phase_axis, text_size
from ._frame import animation_figure
from ._player import Animation, Panel

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    from ..model import Oscillator

__all__ = ["SweepAnimation", "phase_sweep", "resonance_sweep"]

#: The paper's damping constants in Figs. 15 and 17 (N s/m), with m = 1, k = 4.
PAPER_R = (0.1, 0.25, 0.5, 0.75, 1.0, 1.41)

#: The damping constants of the sweeps in Figs. 16 and 18: r = 0.05 i, i = 1..28 (N s/m).
SWEEP_R = tuple(round(0.05 * i, 2) for i in range(1, 29))


class SweepAnimation(Animation):
    """What :func:`resonance_sweep` and :func:`phase_sweep` return: an :class:`Animation`.

    Parameters
    ----------
    figure, update, moving, times
        As for :class:`Animation`.
    omega : array_like
        The frequency grid.
    curves : list of ndarray
        The curve of each frame, on ``omega``.
    line : matplotlib.lines.Line2D
        The moving curve.
    **options
        The keywords of :class:`Animation` (``fps``, ``caption``, ``number``, ...).

    Each keyword parameter is kept as the attribute of the same name.
    """

    def __init__(
        self,
        figure: Figure,
        update: Callable[[int], None],
        moving: Sequence[Any],
        times: np.typing.ArrayLike,
        *,
        omega: np.typing.ArrayLike,
        curves: list[np.ndarray],
        line: Line2D,
        **options: Any,
    ) -> None:
        super().__init__(figure, update, moving, times, **options)
        self.omega = np.asarray(omega, dtype=float)
        self.curves = curves
        self.line = line


# -- frequency response sweeps (paper Figs. 16 and 18) ----------------------------------------
class _SweepCurves(NamedTuple):
    omega: np.ndarray
    curves: list[np.ndarray]  # one per damping constant
    dots: list[tuple[list[float], list[float]]]  # where each frame's dot goes


def _sweep_curves(
    kind: str,
    r_values: np.ndarray,
    m: float,
    k: float,
    amplitude: float,
    omega_range: tuple[float, float],
) -> _SweepCurves:
    """The amplitude (or phase) curve of each damping constant, and its dot."""
    from ..model import Oscillator

    w = omega_grid(omega_range, 601, m, k)
    w0 = math.sqrt(float(k) / float(m))

    def peak(system: Oscillator) -> tuple[list[float], list[float]]:
        """The resonance peak, or -π/2 at w0 for the phase."""
        if kind != "amplitude":
            return [w0], [-math.pi / 2]
        wr = system.resonance_frequency
        if system.r == 0 or wr is None or not w[0] <= wr <= w[-1]:
            return [], []
        return [wr], [system.peak_amplitude(amplitude)]

    systems = [Oscillator(m, float(r), k) for r in r_values]
    curves = [_sweep_curve(kind, s, w, amplitude) for s in systems]
    return _SweepCurves(w, curves, [peak(s) for s in systems])


def _sweep_curve(kind: str, system: Oscillator, w: np.ndarray, amplitude: float) -> np.ndarray:
    mag, phase = system.frequency_response(w)
    return amplitude * mag if kind == "amplitude" else phase


def _sweep_axes(
    kind: str, ax: Axes, data: _SweepCurves, m: float, k: float, amplitude: float
) -> str:
    """The static part: the paper's six curves in grey, the axes; returns the default title."""
    from ..model import Oscillator

    w = data.omega
    for r in PAPER_R:
        ax.plot(w, _sweep_curve(kind, Oscillator(m, r, k), w, amplitude), color="#c8c8c8",
                linewidth=1.0, zorder=1)  # fmt: skip
    ax.set_xlim(w[0], w[-1])
    ax.set_xlabel("ω (rad/s)")
    if kind == "amplitude":
        top = max(float(np.max(c[np.isfinite(c)])) for c in data.curves)
        ax.set_ylim(0.0, 1.05 * top)
        ax.set_ylabel(f"A = {fmt(amplitude)} |H(iω)| (m)")
        default = f"Displacement resonance: A(ω) as r varies (m = {fmt(m)}, k = {fmt(k)})"
    else:
        phase_axis(ax)
        default = f"Phase shift φ(ω) as r varies (m = {fmt(m)}, k = {fmt(k)})"
    w0 = math.sqrt(float(k) / float(m))
    ax.axvline(w0, color=PALETTE["grey"], linestyle=":", linewidth=1.0)
    return default


def _sweep_panel(ax: Axes, data: _SweepCurves, r_values: np.ndarray) -> Panel:
    """The current curve, its dot and the current r."""
    (line,) = ax.plot(data.omega, data.curves[0], color=PALETTE["blue"], linewidth=2.2, zorder=10)
    (dot,) = ax.plot(
        [], [], marker="o", linestyle="none", color=PALETTE["vermillion"],
        markeredgecolor="black", zorder=10.1,
    )  # fmt: skip
    label = ax.text(
        0.97,
        0.95,
        "",
        transform=ax.transAxes,
        ha="right",
        va="top",
        fontsize=text_size(1.1),
        zorder=10.2,
    )
    labels = [f"r = {r:.2f} N s/m" for r in r_values]

    def update(i: int) -> None:
        line.set_ydata(data.curves[i])
        dot.set_data(*data.dots[i])
        label.set_text(labels[i])

    return Panel([line, dot, label], update)


def _sweep(
    kind: str,
    r_values: Sequence[float],
    m: float,
    k: float,
    amplitude: float,
    omega_range: tuple[float, float],
    options: dict[str, Any],
) -> SweepAnimation:
    r_values = np.asarray(r_values, dtype=float)
    if r_values.ndim != 1 or r_values.size == 0 or not np.all(r_values >= 0):
        raise ValueError(f"r_values must be a non-empty sequence of numbers >= 0, got {r_values}")
    data = _sweep_curves(kind, r_values, m, k, amplitude, omega_range)
    fps, title, caption = options["fps"], options.pop("title"), options.pop("caption")
    fig = animation_figure((6.4, 4.0), options.pop("dpi"))
    ax = fig.add_subplot()
    default = _sweep_axes(kind, ax, data, m, k, amplitude)
    ax.set_title(title or default, fontsize=text_size(1))
    panel = _sweep_panel(ax, data, r_values)
    panel.update(0)
    what = "amplitude A = F0 |H(iω)|" if kind == "amplitude" else "phase shift arg H(iω)"
    if caption is None:
        w = data.omega
        caption = (
            f"Animation of the {what} against ω from {w[0]:g} to {w[-1]:g} rad/s for "
            f"m = {fmt(m)}, k = {fmt(k)}, as the damping constant r runs from "
            f"{r_values[0]:g} to {r_values[-1]:g} N s/m; the paper's six curves stay in grey."
        )
    return SweepAnimation(
        fig, panel.update, panel.moving, np.arange(len(r_values)) / fps, parameter=r_values,
        parameter_name="r", caption=caption, omega=data.omega, curves=data.curves,
        line=panel.moving[0], **options,
    )  # fmt: skip


def resonance_sweep(
    r_values: Sequence[float] = SWEEP_R,
    m: float = 1,
    k: float = 4,
    amplitude: float = 2,
    omega_range: tuple[float, float] = (1.0, 3.0),
    *,
    omega: tuple[float, float] | None = None,
    fps: float = 8.0,
    dpi: float = 100,
    title: str | None = None,
    caption: str | None = None,
    number: int | None = None,
) -> SweepAnimation:
    """The amplitude ``A(ω) = amplitude * |H(iω)|`` as the damping constant r varies.

    The paper's Fig. 16: ``m = 1``, ``k = 4``, ``F0 = 2``, ``r = 0.05 i`` for
    ``i = 1..28``. The current ``r`` is printed and its resonance peak marked;
    the paper's six curves of Fig. 15 stay in grey behind.

    Parameters
    ----------
    r_values : sequence of float
        One damping constant per frame.
    m, k : float
        Mass and spring constant.
    amplitude : float
        ``F0``, the amplitude of the driving force.
    omega_range : (float, float)
        The ω axis.
    omega : (float, float), optional
        The ω axis by the name every plotting function uses (wins over ``omega_range``).
    fps, dpi : float
        Playback rate and resolution.
    title : str, optional
        Axes title (default: what is swept, with m and k).
    caption : str, optional
        Alternative text.
    number : int, optional
        The paper's figure number, when this is one of its figures.

    Returns
    -------
    SweepAnimation
        ``parameter`` holds the r values.

    Examples
    --------
    >>> anim = resonance_sweep([0.1, 1.41], dpi=30)
    >>> anim.set_frame(0)
    >>> round(float(anim.line.get_ydata().max()), 2)  # F0 / (r sqrt(k/m - r^2/4))
    10.01
    """
    options = {"fps": fps, "dpi": dpi, "title": title, "caption": caption, "number": number}
    return _sweep("amplitude", r_values, m, k, amplitude, omega or omega_range, options)


def phase_sweep(
    r_values: Sequence[float] = SWEEP_R,
    m: float = 1,
    k: float = 4,
    omega_range: tuple[float, float] = (1.0, 3.0),
    *,
    omega: tuple[float, float] | None = None,
    fps: float = 8.0,
    dpi: float = 100,
    title: str | None = None,
    caption: str | None = None,
    number: int | None = None,
) -> SweepAnimation:
    """The phase shift ``arg H(iω)`` as the damping constant runs through ``r_values``.

    The paper's Fig. 18 (``m = 1``, ``k = 4``, ``r = 0.05 i``, ``i = 1..28``): every
    curve passes through ``-π/2`` at ``ω = sqrt(k/m)``, and the drop from 0 to
    ``-π`` sharpens as ``r`` decreases.

    Parameters
    ----------
    r_values, m, k, omega_range, omega, fps, dpi, title, caption, number
        As for :func:`resonance_sweep`.

    Returns
    -------
    SweepAnimation
        ``parameter`` holds the r values.

    Examples
    --------
    >>> anim = phase_sweep([0.5], dpi=30)
    >>> anim.set_frame(0)
    >>> i = int(np.argmin(abs(anim.omega - 2.0)))
    >>> round(float(anim.line.get_ydata()[i]), 6)
    -1.570796
    """
    options = {"fps": fps, "dpi": dpi, "title": title, "caption": caption, "number": number}
    return _sweep("phase", r_values, m, k, 1.0, omega or omega_range, options)
