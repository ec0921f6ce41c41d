"""The rectangular pulse and how fast its response tends to the impulse response.

Examples
--------
>>> import oscillation as osc
>>> ax = plot_pulse(osc.Pulse(2, width=0.5, at=1))
>>> round(float(max(ax.get_lines()[0].get_ydata())), 6)
4.0
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .._docs import fill
from ..convergence import pulse_errors
from ..forcing import Pulse
from ..model import Oscillator, check_system
from ._fit import fit_legend
from ._format import fmt, system_text
from ._style import PALETTE, axes_or_new, foreground, line_style, text_size

if TYPE_CHECKING:
    from matplotlib.axes import Axes


__all__ = [
    "plot_pulse",
    "plot_pulse_error",
]


@fill()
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
    %(t_span)s
    %(ax)s

    %(returns_axes)s

    Examples
    --------
    >>> import math, oscillation as osc
    >>> ax = plot_pulse(osc.Pulse(width=3, at=math.pi))
    >>> round(float(max(ax.get_lines()[0].get_ydata())), 6)
    0.333333
    """
    if not isinstance(pulse, Pulse):
        raise TypeError(f"pulse must be a {Pulse.__name__}, got {pulse!r}")
    ax = axes_or_new(ax)
    a, w, height = float(pulse.at), float(pulse.width), pulse.height
    t0, t1 = float(t[0]), float(t[1])
    xs = [t0, a, a, a + w, a + w, t1]
    ys = [0.0, 0.0, height, height, 0.0, 0.0]
    ax.plot(
        xs, ys, color=line_style(0)["color"], linewidth=3, label=r"$\delta_\varepsilon(t - a)$"
    )
    ax.fill_between([a, a + w], [height, height], color=PALETTE["sky"], alpha=0.35, linewidth=0)
    ax.annotate(
        "",
        (a, 0.5 * height),
        (a + w, 0.5 * height),
        arrowprops={"arrowstyle": "<->", "color": foreground()},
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
    ax.set_ylabel(r"$\delta_\varepsilon(t - a)$")
    return ax


@fill()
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
    %(system)s
    at : float
        Start of the pulse.
    widths : array_like, optional
        Pulse widths (default 20 from 0.001 to 3, evenly spaced in log).
    strength : float
        Area of the pulse.
    t_max : float, optional
        End of the time span compared.
    %(ax)s

    %(returns_axes)s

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
    measured = line_style(0) | {"marker": "o", "markevery": None}
    ax.loglog(widths, err, label=r"max $|x_\varepsilon - x_\delta|$", **measured)
    i = int(np.argmin(widths))
    ax.loglog(
        widths, err[i] * widths / widths[i], label="slope 1 (∝ ε)", linewidth=1.0, **line_style(1)
    )
    ax.set_xlabel("pulse width ε")
    ax.set_ylabel("largest difference (m)")
    ax.set_title(
        f"{system_text(system)}: {fmt(strength)} $\\delta_\\varepsilon$ vs {fmt(strength)} δ"
        f" at t = {fmt(at)}",
        fontsize=text_size(1),
        wrap=True,
    )
    fit_legend(ax, fontsize=text_size(0.9))
    return ax
