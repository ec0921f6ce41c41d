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
    from .forcing import Force
    from .model import Oscillator

__all__ = ["StepInfo", "settling_time", "step_info"]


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


# -- the settling time of any free or step-driven motion ------------------------------------
def _step_levels(system: Oscillator, force: object) -> list[tuple[float, float]]:
    """``(time, equilibrium)`` from each step on: the steps of ``force`` added up, over ``k``.

    The first entry is ``(0, 0)`` unless a step starts at 0; the last equilibrium is the
    final value. Free motion (``force=None``) is ``[(0, 0)]``.
    """
    from .forcing import Force, ForceSum, Step

    if force is None:
        terms: tuple = ()
    elif isinstance(force, Step):
        terms = (force,)
    elif isinstance(force, ForceSum) and all(isinstance(p, Step) for p in force.terms):
        terms = force.terms
    elif isinstance(force, Force):
        raise ValueError(
            f"force must be None, a Step or a sum of Steps (a force with a final value "
            f"to settle to), got {force!r}"
        )
    else:
        raise TypeError(f"force must be None, a Step or a sum of Steps, got {force!r}")
    levels, total = [(0.0, 0.0)], Fraction(0)
    for at in sorted({exact(step.at) for step in terms}):
        total = total + sum(exact(s.amplitude) for s in terms if exact(s.at) == at)
        level = _x_ss(system, total) if total != 0 else 0.0
        if at == 0:
            levels[0] = (0.0, level)
        else:
            levels.append((float(at), level))
    return levels


def _free_zeros(
    system: Oscillator, z0: float, w: float, horizon: float, first: float = 0.0
) -> list[float]:
    """The times ``first <= s <= horizon`` (``s > 0``) where the free motion from
    ``(z0, w)`` is zero.

    Closed forms: ``s_n = (theta + n pi) / w_d`` underdamped and undamped (and the first
    one after ``horizon`` too, to close a bracket), at most one otherwise. ``horizon``
    may be ``inf`` only when the motion is not oscillating.
    """
    m, r, _ = system.floats
    a = r / (2 * m)
    if z0 == 0 and w == 0:
        return []
    if system.damping in (Damping.UNDAMPED, Damping.UNDERDAMPED):
        wd = system.damped_frequency
        # z = R e^{-as} cos(wd s - phi): zero at wd s = phi + pi/2 (mod pi)
        theta = math.fmod(math.atan2((w + a * z0) / wd, z0) + 1.5 * math.pi, math.pi)
        zeros, n = [], max(0, math.floor(first * wd / math.pi) - 1)
        while True:
            s = (theta + n * math.pi) / wd
            if s > 0 and s >= first:
                zeros.append(s)
                if s > horizon:
                    return zeros
            n += 1
    if system.damping is Damping.CRITICAL:
        slope = w + a * z0
        s = -z0 / slope if slope != 0 else -1.0
    else:
        p1, p2 = (p.real for p in system.poles)
        c1 = (w - p2 * z0) / (p1 - p2)
        ratio = -(z0 - c1) / c1 if c1 != 0 else -1.0
        s = math.log(ratio) / (p1 - p2) if ratio > 0 else -1.0
    return [s] if 0 < s <= horizon else []


def _last_exit(
    system: Oscillator, band: float, offset: float, y0: float, u0: float, length: float
) -> float | None:
    """The last ``s`` in ``[0, length]`` with ``|offset + y(s)| >= band``, ``y`` the free
    motion from ``(y0, u0)``; ``None`` when there is none (``offset = 0`` if infinite).

    ``offset + y`` is monotone between the extrema of ``y`` (the zeros of its velocity,
    in closed form), so the last extremum outside the band starts the one bracket of the
    crossing, which Brent's method finds on the exact response.
    """
    m, r, k = system.floats
    oscillating = system.damping in (Damping.UNDAMPED, Damping.UNDERDAMPED)
    horizon, first = length, 0.0
    if math.isinf(length) and oscillating:
        a, wd = r / (2 * m), system.damped_frequency
        amp = math.hypot(y0, (u0 + a * y0) / wd)  # y = amp e^{-as} cos(wd s - phi)
        if amp < band:
            return None
        if a == 0:
            return math.inf  # undamped: back to amplitude amp >= band each period
        horizon = math.log(amp / band) / a  # after it the envelope is inside the band
        # the extrema are amp (wd / w0) e^{-as}: skip to the last ones outside the band
        first = max(0.0, horizon - math.log(system.natural_frequency / wd) / a - 2 * math.pi / wd)
    zeros = _free_zeros(system, u0, -(r * u0 + k * y0) / m, horizon, first)
    points = [0.0, *zeros] if first == 0 else zeros  # an extremum after first is outside
    if math.isfinite(length):
        points = [p for p in points if p < length] + [length]

    def excess(s: float) -> float:
        return abs(offset + float(system.response(s, x0=y0, v0=u0))) - band

    outside = [i for i, p in enumerate(points) if excess(p) >= 0]
    if not outside:
        return None
    i = outside[-1]
    if i == len(points) - 1:
        if math.isfinite(length) or oscillating:
            return points[i]
        # non-oscillating tail: monotone from the last extremum to 0, inside at last
        slow = min(-p.real for p in system.poles)
        points.append(_upper_bracket(excess, points[i] + 1.0 / slow))
    lo, hi = points[i], points[i + 1]
    side = math.copysign(1.0, offset + float(system.response(lo, x0=y0, v0=u0)))
    return _root(
        lambda s: side * (offset + float(system.response(s, x0=y0, v0=u0))) - band, lo, hi
    )


def settling_time(
    system: Oscillator,
    band: Number,
    *,
    x0: Number = 0,
    v0: Number = 0,
    force: Force | None = None,
) -> float:
    """The last time ``|x(t) - x_final| >= band``: after it ``x`` stays within ``band``.

    ``x_final`` is 0 for free motion and ``(sum of the amplitudes) / k`` under a
    :class:`~oscillation.Step` or a sum of steps (at any times). After the last switch
    the error ``x - x_final`` is a free motion: its extrema (the zeros of the velocity,
    in closed form) are checked from the last one inside the envelope bound
    ``|e| <= A e^{-a t}`` back, and the crossing after the last one outside the band is
    found by Brent's method on the exact response (relative error about 1e-15).
    Critically and overdamped, the error has at most one extremum: at most two
    crossings. Between steps the same search runs on each interval, latest first.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    band : number
        The half-width of the band around ``x_final`` (m), positive (an absolute
        displacement, not a fraction as in :func:`step_info`).
    x0, v0 : number
        The initial displacement (m) and velocity (m/s).
    force : Step or ForceSum of Steps, optional
        The driving force (N); ``None`` for free motion.

    Returns
    -------
    float
        The settling time (s): ``0.0`` when ``|x - x_final| < band`` from the start, and
        ``inf`` for an undamped system whose oscillation about ``x_final`` reaches the
        band (it never settles).

    Raises
    ------
    TypeError
        When ``system`` is not an oscillator, a number is not real, or ``force`` is not
        a force.
    ValueError
        For a band that is not positive, or a force other than steps (a harmonic force,
        a pulse, an impulse...: use :func:`step_info` or the response itself).

    Examples
    --------
    >>> from oscillation import Oscillator, Step
    >>> system = Oscillator(1, 0.4, 4)  # zeta = 0.1, a = 0.2
    >>> round(settling_time(system, 0.02, x0=1), 6)
    19.19164
    >>> round(settling_time(system, 0.02 * 0.25, force=Step(1)), 6)  # step_info's 2 %
    19.19164
    >>> settling_time(Oscillator(1, 0, 1), 0.5, x0=1)  # undamped: never settles
    inf
    """
    system = check_system(system)
    width = float(check_number("band", band, positive=True))
    xs, vs = float(check_number("x0", x0)), float(check_number("v0", v0))
    levels = _step_levels(system, force)
    x_final = levels[-1][1]
    for j in range(len(levels) - 1, -1, -1):
        start, level = levels[j]
        end = levels[j + 1][0] if j + 1 < len(levels) else math.inf
        if j == 0:
            y0, u0 = xs - level, vs
        else:  # the state at the switch, from the exact response
            y0 = float(system.response(start, x0=x0, v0=v0, force=force)) - level
            u0 = float(system.velocity(start, x0=x0, v0=v0, force=force))
        found = _last_exit(system, width, level - x_final, y0, u0, end - start)
        if found is not None:
            return start + found
    return 0.0
