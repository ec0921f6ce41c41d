"""Step-response specifications (rise time, settling time, overshoot, ...) from the exact response.

The definitions are python-control's (``control.step_info``), in snake case, but every
number comes from the closed-form step response, not from samples on a grid:

- the steady state is ``amplitude / k``; the error ``e(t) = x(t) - x_ss`` is the free
  motion from ``x(0) = -x_ss``, ``x'(0) = 0``, computed by :meth:`Oscillator.response`
  with its full relative accuracy even where ``e`` is tiny;
- underdamped, the extrema of ``e`` are at ``t_n = n pi / w_d`` with
  ``|e(t_n)| = |x_ss| exp(-n a pi / w_d)`` (closed form): peak time ``pi / w_d``,
  overshoot ``100 exp(-zeta pi / sqrt(1 - zeta^2))``, and the settling time is the one
  crossing of ``|e| = settling |x_ss|`` after the last extremum outside the band;
- critically and overdamped, ``x`` rises monotonically: no overshoot, and each level is
  crossed once;
- the rise and settling times are roots of the exact ``x(t)`` on brackets where they
  are unique, found by Brent's method (scipy, imported then) to a relative 1e-15.

Examples
--------
>>> from oscillation import Oscillator
>>> info = step_info(Oscillator(1, 0.4, 4))
>>> round(info.overshoot, 4), round(info.peak_time, 4)
(72.9248, 1.5787)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

from ._docs import fill
from ._numbers import Number, check_number, exact, exact_float, is_sympy, to_sympy, unpack_pair
from .model import Damping, check_system

if TYPE_CHECKING:
    from .model import Oscillator

__all__ = ["StepInfo", "step_info"]


@dataclass(frozen=True)
class StepInfo:
    """The specifications of a step response, as :func:`control.step_info` names them.

    Parameters
    ----------
    rise_time : float
        From the first time ``x`` reaches ``rise[0] x_ss`` to the first time it reaches
        ``rise[1] x_ss`` (s); ``inf`` when the upper level is never reached.
    settling_time : float
        The last time ``|x - x_ss| = settling |x_ss|``: after it ``x`` stays in the band
        (s); ``inf`` for an undamped system, which never settles.
    settling_min, settling_max : float
        The smallest and largest ``x`` from the rise time's upper crossing on (and
        ``x_ss`` itself, as python-control includes it).
    overshoot : float
        ``100 (max x - x_ss) / x_ss`` (percent), 0 without overshoot.
    undershoot : float
        Percent of ``x_ss`` by which ``x`` goes to the other side of 0 (0 here: a step
        response from rest never does).
    peak : float
        The largest ``|x|``; without overshoot the supremum ``|x_ss|``, never reached.
    peak_time : float
        The first time of :attr:`peak` (s): ``pi / w_d`` for every underdamped system
        (also where the overshoot underflows to 0), ``inf`` critically and overdamped.
    steady_state_value : float
        ``x_ss = amplitude / k`` (m).

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> Oscillator(1, 2, 1).step_info().overshoot
    0.0
    """

    rise_time: float
    settling_time: float
    settling_min: float
    settling_max: float
    overshoot: float
    undershoot: float
    peak: float
    peak_time: float
    steady_state_value: float


def _check_levels(settling: Number, rise: tuple[Number, Number]) -> tuple[float, float, float]:
    band = float(check_number("settling", settling, positive=True))
    if not band < 1:
        raise ValueError(f"settling must be below 1 (a fraction of x_ss), got {settling!r}")
    lo, hi = unpack_pair("rise", rise, "(low, high) of fractions")
    lo_f = float(check_number("rise[0]", lo, positive=True))
    hi_f = float(check_number("rise[1]", hi, positive=True))
    if not lo_f < hi_f <= 1:
        raise ValueError(f"rise must satisfy 0 < rise[0] < rise[1] <= 1, got {rise!r}")
    return band, lo_f, hi_f


def _root(fn: Callable[[float], float], lo: float, hi: float) -> float:
    """The root of ``fn`` in ``[lo, hi]`` (a sign change there), to a relative 1e-15."""
    from scipy.optimize import brentq

    f_lo, f_hi = fn(lo), fn(hi)
    if f_lo == 0.0:
        return lo
    if f_hi == 0.0:
        return hi
    return float(brentq(fn, lo, hi, xtol=1e-300, rtol=1e-15, maxiter=200))


def _upper_bracket(fn: Callable[[float], float], start: float) -> float:
    """A time ``T >= start`` with ``fn(T) < 0`` for ``fn`` decreasing to a negative limit."""
    t = start
    while fn(t) >= 0.0:
        t *= 2.0
    return t


def _x_ss(system: Oscillator, amplitude: Number) -> float:
    """``amplitude / k``, correctly rounded from the exact values."""
    amp, k = exact(amplitude), system.exact.k
    if is_sympy(amp) or is_sympy(k):
        return exact_float(to_sympy(amp) / to_sympy(k))
    return float(Fraction(amp) / k)


@fill()
def step_info(
    system: Oscillator,
    amplitude: Number = 1,
    settling: Number = 0.02,
    rise: tuple[Number, Number] = (0.1, 0.9),
) -> StepInfo:
    """The step-response specifications of ``system`` under ``amplitude * u(t)`` from rest.

    python-control's definitions (:func:`control.step_info` with
    ``SettlingTimeThreshold=settling``, ``RiseTimeLimits=rise``), computed from the exact
    response: closed forms for the peak, its time and the overshoot, root finding on
    the exact ``x(t)`` for the rise and settling times (relative error about 1e-15).

    Parameters
    ----------
    %(system)s
    %(step_levels)s

    Returns
    -------
    StepInfo
        The specifications; see :class:`StepInfo` for each definition.

    Raises
    ------
    TypeError
        When ``system`` is not an :class:`~oscillation.Oscillator`.
    ValueError
        For a zero amplitude, a band outside ``(0, 1)`` or rise levels out of order.

    Notes
    -----
    An undamped system never settles: ``settling_time`` is ``inf`` (python-control
    reports ``nan`` from its finite grid), the steady state is the mean ``amplitude / k``
    of the oscillation, the peak ``2 x_ss`` at ``pi / w0`` and the overshoot 100 %.
    Critically and overdamped, ``x`` approaches ``x_ss`` from below without reaching it:
    ``peak`` is ``|x_ss|`` at ``peak_time = inf`` (python-control gives its last sample).

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> info = step_info(Oscillator(1, 0.4, 4))  # zeta = 0.1
    >>> round(info.overshoot, 6)  # 100 exp(-zeta pi / sqrt(1 - zeta^2))
    72.924761
    >>> round(info.peak_time, 6), info.steady_state_value  # pi / w_d, amplitude / k
    (1.57871, 0.25)
    >>> step_info(Oscillator(1, 0, 1)).settling_time
    inf
    """
    system = check_system(system)
    check_number("amplitude", amplitude)
    band, lo, hi = _check_levels(settling, rise)
    if exact(amplitude) == 0:
        raise ValueError(f"amplitude must be nonzero, got {amplitude!r}")
    x_ss = _x_ss(system, amplitude)
    scale = abs(x_ss)

    def error(t: float) -> float:  # (x(t) - x_ss) / x_ss: the free motion from x0 = -1
        return -float(system.response(t, x0=1.0))

    if system.damping in (Damping.UNDAMPED, Damping.UNDERDAMPED):
        return _oscillating(system, x_ss, band, lo, hi, error)
    rise_time = _monotone_crossing(error, hi, system) - _monotone_crossing(error, lo, system)
    settling_time = _monotone_crossing(error, 1.0 - band, system)
    low_value = hi * x_ss if hi < 1 else x_ss
    return StepInfo(
        rise_time=rise_time,
        settling_time=settling_time,
        settling_min=min(low_value, x_ss),
        settling_max=max(low_value, x_ss),
        overshoot=0.0,
        undershoot=0.0,
        peak=scale,
        peak_time=math.inf,
        steady_state_value=x_ss,
    )


def _monotone_crossing(error: Callable[[float], float], level: float, system: Oscillator) -> float:
    """The one time the monotone ``y = 1 + error`` reaches ``level < 1`` (``inf`` for 1)."""
    if level >= 1.0:
        return math.inf

    def fn(t: float) -> float:
        return level - 1.0 - error(t)  # decreasing from level > 0 to level - 1 < 0

    slow = -system.poles[0].real  # the slowest rate: 1/slow is the time scale
    return _root(fn, 0.0, _upper_bracket(fn, 1.0 / slow))


def _oscillating(
    system: Oscillator,
    x_ss: float,
    band: float,
    lo: float,
    hi: float,
    error: Callable[[float], float],
) -> StepInfo:
    """:func:`step_info` for the undamped and underdamped cases (extrema at ``n pi/w_d``)."""
    half = math.pi / system.damped_frequency  # time between extrema of e
    rate = system.log_decrement / 2.0 if system.exact.r != 0 else 0.0  # a pi / w_d

    def rise_at(level: float) -> float:  # x rises monotonically on [0, pi/w_d]
        return _root(lambda t: error(t) + 1.0 - level, 0.0, half)

    rise_time = rise_at(hi) - rise_at(lo)
    over = math.exp(-rate)  # |e(pi/w_d)| / |x_ss|
    if rate == 0.0:
        settling_time = math.inf
    else:  # last extremum outside the band: n pi/w_d with exp(-n rate) >= band
        n = math.floor(math.log(1.0 / band) / rate)
        while n > 0 and math.exp(-n * rate) < band:
            n -= 1
        while math.exp(-(n + 1) * rate) >= band:
            n += 1
        sign = -1.0 if n % 2 == 0 else 1.0  # e starts at -1, alternates at the extrema
        settling_time = _root(lambda t: sign * error(t) - band, n * half, (n + 1) * half)
    trough = x_ss * (1.0 - math.exp(-2.0 * rate))  # x at 2 pi / w_d, after the peak
    peak = x_ss * (1.0 + over)
    values = (hi * x_ss, trough, peak, x_ss)
    return StepInfo(
        rise_time=rise_time,
        settling_time=settling_time,
        settling_min=min(values),
        settling_max=max(values),
        overshoot=100.0 * over,
        undershoot=0.0,
        peak=abs(peak),
        peak_time=half,
        steady_state_value=x_ss,
    )
