"""Pictures of a measured free oscillation: the record, its peaks, the decrement, the fit.

Companions of :mod:`oscillation.identify`: :func:`plot_record` draws the samples with
the peaks found and the fitted free motion, :func:`plot_decrement` the logarithms of
the peaks against their number, whose slope is minus the logarithmic decrement.

Examples
--------
>>> import numpy as np
>>> from oscillation import Oscillator, identify
>>> from oscillation.plots import new_figure
>>> t = np.linspace(0, 20, 801)
>>> x = Oscillator.from_natural(3.0, 0.05).response(t, x0=1.0)
>>> ax = new_figure((6, 4), 50).add_subplot()
>>> ax = plot_record(t, x, peaks=identify.find_peaks(t, x), ax=ax)
>>> [line.get_label() for line in ax.get_lines()][:2]
['record', 'peaks']
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .._docs import fill
from ._fit import fit_legend
from ._format import number
from ._style import PALETTE, axes_or_new, line_style, text_size

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..identify import DecrementEstimate, FreeFit, Peaks

__all__ = ["plot_decrement", "plot_record"]


@fill()
def plot_record(
    t: np.typing.ArrayLike,
    x: np.typing.ArrayLike,
    *,
    peaks: Peaks | None = None,
    fit: FreeFit | None = None,
    ax: Axes | None = None,
) -> Axes:
    """A sampled record ``x(t)`` (dots), with its peaks and a fitted free motion.

    Parameters
    ----------
    t, x : array_like
        The sample times (s) and values.
    peaks : Peaks, optional
        Peaks to mark (from :func:`oscillation.identify.find_peaks`).
    fit : FreeFit, optional
        A fit to draw as a curve (from :func:`oscillation.identify.fit_free_response`).
    %(ax)s

    %(returns_axes)s

    Examples
    --------
    >>> from oscillation.identify import FreeFit
    >>> from oscillation.plots import new_figure
    >>> fit = FreeFit(2.0, 0.1, 1.0, 0.0, {}, 0.0)
    >>> ax = new_figure((6, 4), 50).add_subplot()
    >>> ax = plot_record([0, 1, 2], [1.0, 0.2, -0.5], fit=fit, ax=ax)
    >>> print(ax.get_lines()[1].get_label())
    fit: $\\omega_0$ = 2, ζ = 0.1
    """
    ta, xa = np.asarray(t, dtype=float), np.asarray(x, dtype=float)
    ax = axes_or_new(ax)
    ax.plot(ta, xa, ".", color=PALETTE["grey"], markersize=2.5, label="record")
    if fit is not None:
        fine = np.linspace(ta[0], ta[-1], max(4 * ta.size, 801))
        curve = fit.oscillator().response(fine, x0=fit.x0, v0=fit.v0)
        w0, zeta = number(fit.natural_frequency, ".4g"), number(fit.damping_ratio, ".4g")
        label = f"fit: $\\omega_0$ = {w0}, ζ = {zeta}"
        ax.plot(fine, curve, linewidth=1.4, label=label, **line_style(0))
    if peaks is not None:
        ax.plot(peaks.times, peaks.values, "o", color=PALETTE["vermillion"], markersize=5,
                mfc="none", markeredgewidth=1.4, label="peaks")  # fmt: skip
    ax.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    span = float(ta[-1] - ta[0])
    ax.set_xlim(ta[0] - 0.02 * span, ta[-1] + 0.02 * span)  # each marker whole at the ends
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x(t)")
    fit_legend(ax, fontsize=text_size(0.85), loc="upper right")
    return ax


@fill()
def plot_decrement(estimate: DecrementEstimate, *, ax: Axes | None = None) -> Axes:
    """``ln x_n`` of the peaks against ``n``, and the line of slope ``-delta`` through them.

    Parameters
    ----------
    estimate : DecrementEstimate
        From :func:`oscillation.identify.decrement_estimate`.
    %(ax)s

    %(returns_axes)s

    Examples
    --------
    >>> import numpy as np
    >>> from oscillation import identify
    >>> t = np.linspace(0, 30, 3001)
    >>> est = identify.decrement_estimate(t, np.exp(-0.1 * t) * np.cos(2 * t))
    >>> from oscillation.plots import new_figure
    >>> ax = plot_decrement(est, ax=new_figure((6, 4), 50).add_subplot())
    >>> ax.get_lines()[1].get_label()
    'slope −δ, δ = 0.3142'
    """
    logs = np.log(estimate.peaks.values)
    n = np.arange(logs.size)
    ax = axes_or_new(ax)
    ax.plot(n, logs, "o", color=PALETTE["vermillion"], label=r"$\ln x_n$ of the peaks")
    weight = estimate.peaks.values**2  # the weights of the estimate's line
    mean_n, mean_log = np.average(n, weights=weight), np.average(logs, weights=weight)
    line = mean_log - estimate.log_decrement * (n - mean_n)
    label = f"slope −δ, δ = {number(estimate.log_decrement, '.4g')}"
    ax.plot(n, line, linewidth=1.4, label=label, **line_style(0))
    ax.set_xlabel("peak number n")
    ax.set_ylabel(r"$\ln x_n$")
    ax.grid(True, linewidth=0.4, alpha=0.5)
    fit_legend(ax, fontsize=text_size(0.9))
    return ax
