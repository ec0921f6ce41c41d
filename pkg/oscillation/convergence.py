"""The rectangular pulse tending to the impulse: how close their responses come.

Plain numpy on the closed-form responses (no matplotlib): :func:`pulse_errors` is
what :func:`oscillation.plots.plot_pulse_error` draws, and :func:`pulse_responses`
the curves of :func:`oscillation.animation.pulse_convergence` (the paper's Fig. 11).

Examples
--------
>>> import math, oscillation as osc
>>> err = pulse_errors(osc.Oscillator(1, 3, 1), math.pi, [1.0, 0.1], 5)
>>> bool(err[1] < err[0])
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ._docs import fill
from .forcing import Impulse, Pulse
from .model import check_system

if TYPE_CHECKING:
    from .model import Oscillator

__all__ = ["PulseResponses", "pulse_errors", "pulse_responses"]


class PulseResponses(NamedTuple):
    """What :func:`pulse_responses` returns.

    Parameters
    ----------
    t : numpy.ndarray
        The time grid.
    impulse : numpy.ndarray
        The response to ``strength * delta(t - at)`` on ``t``.
    pulses : list of numpy.ndarray
        The response to each pulse ``strength * delta_eps(t - at)`` on ``t``.
    errors : numpy.ndarray
        ``max_t |pulse - impulse|`` for each width.
    """

    #: The time grid.
    t: np.ndarray
    #: The response to ``strength * delta(t - at)`` on ``t``.
    impulse: np.ndarray
    #: The response to each pulse ``strength * delta_eps(t - at)`` on ``t``.
    pulses: list[np.ndarray]
    #: ``max_t |pulse - impulse|`` for each width.
    errors: np.ndarray


@fill()
def pulse_responses(
    system: Oscillator,
    at: float,
    widths: np.typing.ArrayLike,
    strength: float = 1.0,
    t_max: float | None = None,
    num: int = 4001,
) -> PulseResponses:
    """The responses to the pulses of ``widths`` against the response to the impulse.

    Both come from :meth:`Oscillator.response` (system at rest), on a grid of ``num``
    points over ``[0, t_max]`` (default ``5 at``, or 15 when ``at == 0``).

    Parameters
    ----------
    %(system)s
    %(pulse_at)s
    widths : array_like
        Pulse widths, positive.
    %(pulse_strength)s
    %(pulse_t_max)s
    num : int
        Grid points.

    Returns
    -------
    PulseResponses
        ``(t, impulse, pulses, errors)``.

    Examples
    --------
    >>> import oscillation as osc
    >>> out = pulse_responses(osc.Oscillator(1, 3, 1), 1.0, [0.5, 0.1], num=11)
    >>> float(out.t[-1]), len(out.pulses), out.errors.shape
    (5.0, 2, (2,))
    """
    system = check_system(system)
    widths = np.asarray(widths, dtype=float)
    if widths.ndim != 1 or widths.size == 0 or not np.all(widths > 0):
        raise ValueError(f"widths must be a non-empty sequence of positive numbers, got {widths}")
    at = float(at)
    t_max = float(t_max) if t_max is not None else (5 * at if at > 0 else 15.0)
    t = np.linspace(0.0, t_max, num)
    x_impulse = system.response(t, force=Impulse(strength, at=at))
    x_pulses = [system.response(t, force=Pulse(strength, width=w, at=at)) for w in widths]
    errors = np.array([float(np.max(np.abs(xp - x_impulse))) for xp in x_pulses])
    return PulseResponses(t, x_impulse, x_pulses, errors)


@fill()
def pulse_errors(
    system: Oscillator,
    at: float,
    widths: np.typing.ArrayLike,
    strength: float = 1.0,
    t_max: float | None = None,
    num: int = 4001,
) -> np.ndarray:
    """``max_t |x_pulse(t) - x_impulse(t)|`` for each pulse width ``eps``.

    The ``errors`` of :func:`pulse_responses`, with the same parameters.

    Parameters
    ----------
    %(system)s
    %(pulse_at)s
    widths : array_like
        Pulse widths.
    %(pulse_strength)s
    %(pulse_t_max)s
    num : int
        Grid points.

    Returns
    -------
    ndarray
        One error per width.

    Examples
    --------
    >>> import math, oscillation as osc
    >>> err = pulse_errors(osc.Oscillator(1, 3, 1), math.pi, [0.1, 0.01], 5)
    >>> bool(7 < err[0] / err[1] < 11)  # first order: ten times narrower, ~ten times closer
    True
    """
    return pulse_responses(system, at, widths, strength, t_max, num).errors
