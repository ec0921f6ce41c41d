"""The frequency response ``H(i w) = 1 / (k - m w^2 + i r w)`` and the numbers read off it.

numpy only. Everything is computed in real arithmetic:
``|H| = 1 / hypot(m (w0 - w)(w0 + w), r w)`` and
``arg H = atan(m (w0 - w)(w0 + w) / (r w)) - pi/2``, where ``w0 = sqrt(k/m)`` is the
float natural frequency. This phase is continuous in ``[-pi, 0]``, exactly ``-pi/2``
at ``w = w0`` also when ``r = 0`` (then ``0`` below ``w0`` and ``-pi`` above), and the
magnitude is ``inf`` at ``r = 0``, ``w = w0`` (without a warning).

The transmissibility ``T(i w) = (k + i r w) / (k - m w^2 + i r w)`` of base excitation
is computed from ``k/s^2``, ``r w/s^2`` and ``m (w0 - w)(w0 + w)/s^2`` with ``s = max(w, 1)``,
so that it is finite for every float ``w``; its phase is the angle of
``(k + i r w)(D - i r w)`` with ``D = m (w0 - w)(w0 + w)``, whose imaginary part
``-m r w^3`` has no cancellation.

The peak and the half-power band come in closed form: with ``u = w^2``,
``|H|^-2 = m^2 (u - u_r)^2 + r^2 w_d^2`` when ``r^2 < 2 m k``, so the band edges are
``u = w_r^2 +- r w_d / m``; the lower edge is computed from an exact numerator so that
it keeps its digits.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from ._docs import fill
from ._numbers import Number, as_array, check_number, exact, exact_float, exact_sqrt, is_sympy
from .model import Oscillator, check_system

__all__ = [
    "frequency_response",
    "half_power_band",
    "half_power_bandwidth",
    "isolation_frequency",
    "peak_amplitude",
    "transmissibility",
]


@fill()
def frequency_response(
    system: Oscillator, omega: np.typing.ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Magnitude and phase of ``H(i w) = 1 / (k - m w^2 + i r w)``.

    %(system_omega_parameters)s

    Returns
    -------
    magnitude : numpy.ndarray
        ``|H(i w)|``; ``inf`` where ``r = 0`` and ``w`` is the natural frequency.
    phase : numpy.ndarray
        ``arg H(i w)`` in ``[-pi, 0]``, continuous in ``w``, exactly ``-pi/2`` at the
        natural frequency ``sqrt(k/m)`` (also for ``r = 0``: then ``0`` below it and
        ``-pi`` above). Both have the shape of ``omega`` (0-d for a scalar).

    Examples
    --------
    >>> import numpy as np
    >>> from oscillation import Oscillator
    >>> mag, phase = frequency_response(Oscillator(1, 0.5, 4), [0.0, 2.0])
    >>> mag, phase
    (array([0.25, 1.  ]), array([ 0.        , -1.57079633]))
    >>> frequency_response(Oscillator(1, 0, 4), [1.0, 2.0, 3.0])[1] / np.pi
    array([ 0. , -0.5, -1. ])
    """
    m, r, _ = check_system(system).floats
    arr, scalar = as_array("omega", omega)
    if scalar:
        arr = arr.reshape(1)
    w0 = system.natural_frequency
    top = float(arr.max()) if arr.size else 0.0
    if max(top, w0) > 1e75 or m * (w0 + top) ** 2 >= 1e150 or r * top >= 1e150:
        mag, phase = _huge_frequencies(m, r, w0, arr)
    else:
        # three buffers in all: D = m (w0 - w)(w0 + w), r w, and the phase
        detune = np.subtract(w0, arr)
        damp = np.add(w0, arr)
        detune *= damp
        if m != 1.0:
            detune *= m
        np.multiply(arr, r, out=damp)
        phase = _phase(detune, damp, r)
        mag = np.multiply(detune, detune, out=detune)  # squares cannot overflow here
        mag += np.multiply(damp, damp, out=damp)
        np.sqrt(mag, out=mag)
        with np.errstate(divide="ignore"):  # inf at r = 0, w = w0
            np.divide(1.0, mag, out=mag)
    if scalar:
        return mag[0], phase[0]
    return mag, phase


def _phase(detune: np.ndarray, damp: np.ndarray, r: float) -> np.ndarray:
    """``arg 1/(D + i r w)`` from ``D`` and ``r w`` (or both divided by one positive scale)."""
    if r > 0:  # (r w, D) lies in the right half plane: arctan of the ratio is the angle
        with np.errstate(divide="ignore"):
            phase = np.divide(detune, damp)  # +inf at w = 0, where D = k
        np.arctan(phase, out=phase)
        phase -= math.pi / 2
        return phase
    # r = 0: 0 below w0, -pi above, -pi/2 at w0 exactly
    return np.where(detune > 0, 0.0, np.where(detune < 0, -math.pi, -math.pi / 2))


def _huge_frequencies(
    m: float, r: float, w0: float, arr: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The same for frequencies so large that ``m w^2`` or ``r w`` could overflow.

    Divides ``D`` and ``r w`` by ``s = max(w, 1)`` first; what still overflows is a
    magnitude below the smallest float (0) or a phase at its limit (``-pi``).
    """
    with np.errstate(over="ignore"):
        scale = np.maximum(arr, 1.0)
        detune = m * (w0 - arr) * ((w0 + arr) / scale)
        damp = r * (arr / scale)
        phase = _phase(detune, damp, r)
        with np.errstate(divide="ignore"):
            mag = 1.0 / (scale * np.hypot(detune, damp))
    return mag, phase


@fill()
def peak_amplitude(system: Oscillator, F0: Number = 1) -> float:
    """The largest steady-state amplitude ``max_w |F0| |H(i w)|``.

    With a resonance (``r^2 < 2 m k``) it is ``|F0| / (r w_d)`` at
    ``w_r = sqrt(k/m - r^2/(2 m^2))``, ``w_d`` the damped frequency; otherwise the
    maximum is at ``w = 0``: ``|F0| / k``. It is ``inf`` when ``r = 0`` (and ``F0 != 0``).

    Parameters
    ----------
    %(system)s
    %(peak_F0)s

    Returns
    -------
    float
        The peak steady-state amplitude (m).

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> peak_amplitude(Oscillator(1, 0.5, 1))  # 1 / (0.5 * sqrt(1 - 1/16))
    2.065591117977289
    >>> peak_amplitude(Oscillator(1, 3, 1), F0=2)  # no resonance: 2 / k
    2.0
    >>> peak_amplitude(Oscillator(1, 0, 1))
    inf
    """
    _, rf, kf = check_system(system).floats
    f0 = abs(float(check_number("F0", F0)))
    if rf == 0.0:
        return math.inf if f0 != 0 else 0.0
    if system.resonance_frequency is not None:
        return f0 / (rf * system.damped_frequency)
    return f0 / kf


@fill()
def half_power_band(system: Oscillator) -> tuple[float, float]:
    """The half-power (-3 dB) band: where ``|H(i w)| >= peak / sqrt(2)`` around the peak.

    Solved in closed form from the quadratic in ``u = w^2``. With a resonance
    (``r^2 < 2 m k``) the edges are ``sqrt(w_r^2 -+ r w_d / m)``; when
    ``|H(0)| = 1/k`` already exceeds ``peak/sqrt(2)`` (``r^2 >= (2 - sqrt 2) m k``)
    the band starts at 0. Without a resonance peak (``r^2 >= 2 m k``, the maximum is
    at ``w = 0``) the band is ``[0, w_hi]`` with ``|H(i w_hi)| = 1/(k sqrt 2)``.
    For ``r = 0`` the peak is infinite and the band degenerates to
    ``(w0, w0)``, the limit as ``r -> 0``.

    Parameters
    ----------
    %(system)s

    Returns
    -------
    (float, float)
        The band edges ``(lo, hi)`` in rad/s.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> lo, hi = half_power_band(Oscillator(1, 0.01, 1))
    >>> round(hi - lo, 8)  # about r/m for light damping
    0.01
    >>> half_power_band(Oscillator(1, 0, 4))
    (2.0, 2.0)
    >>> half_power_band(Oscillator(1, 2, 1))  # critical: no peak, [0, w_hi]
    (0.0, 0.6435942529055827)
    """
    mf, rf, kf = check_system(system).floats
    if rf == 0.0:
        w0 = system.natural_frequency
        return w0, w0
    margin = system.exact.margin  # 2 m k - r^2, exact
    wr = system.resonance_frequency
    if wr is not None:
        ur = wr * wr
        half = rf * system.damped_frequency / mf  # r w_d / m
        hi = math.sqrt(ur + half)
        # lo^2 = (w_r^4 - (r w_d/m)^2) / (w_r^2 + r w_d/m); the numerator, exactly, is
        # ((2 m k - r^2)^2 + r^2 d) / (4 m^4)
        m, r = system.exact.m, system.exact.r
        numerator = (margin * margin + r * r * system.exact.discriminant) / (4 * m**4)
        if numerator > 0:
            return math.sqrt(float(numerator) / (ur + half)), hi
        return 0.0, hi
    # peak at w = 0: m^2 u^2 + (r^2 - 2 m k) u - k^2 = 0, the root without cancellation
    b = float(-margin)
    u = 2.0 * kf * kf / (b + math.hypot(b, 2.0 * mf * kf))
    return 0.0, math.sqrt(u)


@fill()
def half_power_bandwidth(system: Oscillator) -> float:
    """The width ``hi - lo`` of :func:`half_power_band`, exact, computed without cancellation.

    This is the exact width of the band where ``|H(i w)| >= peak / sqrt(2)``, for any
    damping with a resonance. The textbook ``2 zeta w0 = r/m = w0/Q`` is its
    small-damping approximation: for ``w0 = 20``, ``zeta = 0.1`` the width is 4.0415,
    not 4.0 (the example below; the relative excess grows like ``zeta^2``).

    Parameters
    ----------
    %(system)s

    Returns
    -------
    float
        ``hi - lo`` in rad/s (``0.0`` when ``r = 0``), from
        ``(hi^2 - lo^2) / (hi + lo)`` with ``hi^2 - lo^2 = 2 r w_d / m``.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> half_power_bandwidth(Oscillator(1, 1e-9, 1))
    1e-09
    >>> half_power_bandwidth(Oscillator(1, 0, 1))
    0.0
    >>> system = Oscillator(1, 4, 400)  # w0 = 20, zeta = 0.1: 2 zeta w0 = r/m = 4.0
    >>> round(half_power_bandwidth(system), 6), 2 * system.damping_ratio * 20
    (4.041461, 4.0)
    """
    lo, hi = half_power_band(system)
    if lo == 0.0 or lo == hi:
        return hi - lo
    mf, rf, _ = system.floats
    span = 2.0 * rf * system.damped_frequency / mf  # hi^2 - lo^2 = 2 r w_d / m
    return span / (hi + lo)


@fill()
def transmissibility(
    system: Oscillator, omega: np.typing.ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Magnitude and phase of the transmissibility ``T(i w) = (k + i r w) / (k - m w^2 + i r w)``.

    ``T`` is the ratio of the motion ``x`` of the mass to a harmonic motion ``y`` of the
    base it stands on (``m x'' + r x' + k x = r y' + k y``), and also of the force the
    spring and dashpot pass to a fixed base to a harmonic force on the mass.
    ``|T| = 1`` at ``w = sqrt(2) w0`` for every damping, ``|T| < 1`` above it.

    %(system_omega_parameters)s

    Returns
    -------
    magnitude : numpy.ndarray
        ``|T(i w)|``: 1 at ``w = 0``, ``inf`` where ``r = 0`` and ``w = w0``, tending to
        ``r / (m w)`` (or ``k / (m w^2)`` when ``r = 0``) at high frequency.
    phase : numpy.ndarray
        ``arg T(i w)`` in ``[-pi, 0]``, continuous in ``w`` for ``r > 0`` (tending to
        ``-pi/2``); for ``r = 0`` it is ``0`` below ``w0``, ``-pi/2`` at it and ``-pi``
        above, as :func:`frequency_response`. Both have the shape of ``omega``.

    Examples
    --------
    >>> import numpy as np
    >>> from oscillation import Oscillator
    >>> mag, phase = transmissibility(Oscillator(1, 0.4, 4), [0.0, 2.0, 2 * np.sqrt(2)])
    >>> mag.round(12)  # 1, sqrt(1 + 4 zeta^2) / (2 zeta) with zeta = 0.1, 1
    array([1.        , 5.09901951, 1.        ])
    >>> float(transmissibility(Oscillator(1, 0, 4), 2.0)[0])
    inf
    """
    m, r, k = check_system(system).floats
    arr, scalar = as_array("omega", omega)
    w0 = system.natural_frequency
    with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
        scale = np.maximum(arr, 1.0)
        q = arr / scale
        a = k / scale / scale  # (k + i r w) / s^2 = a + i b
        b = r * q / scale
        d = m * ((w0 - arr) / scale) * ((w0 + arr) / scale)  # (D + i r w) / s^2 = d + i b
        mag = np.hypot(a, b) / np.hypot(d, b)
        if r > 0:  # (a + i b)(d - i b) = a d + b^2 - i b m q^2
            phase = np.arctan2(-b * (m * q * q), a * d + b * b)
        else:
            phase = np.where(d > 0, 0.0, np.where(d < 0, -math.pi, -math.pi / 2))
        phase += 0.0  # -0.0 at w = 0 becomes 0.0
    if scalar:
        return mag[()], phase[()]
    return mag, phase


def isolation_frequency(system: Oscillator, level: Number) -> float:
    """The frequency above which the transmissibility ``|T(i w)|`` stays below ``level``.

    ``|T|^2 = level^2`` is, with ``u = w^2`` and ``L = level``, the quadratic
    ``L^2 m^2 u^2 + (r^2 (L^2 - 1) - 2 L^2 k m) u + (L^2 - 1) k^2 = 0``; for ``L < 1``
    its constant term is negative, so it has one positive root, and ``|T| < L`` for
    every larger ``w`` (``|T| -> 0`` at high frequency and never equals ``L`` again).
    The root is ``u = (-b + sqrt(b^2 - 4 a c)) / (2 a)`` with ``b < 0``: no
    cancellation; ``b`` and the discriminant are computed exactly from the exact
    ``m, r, k`` and ``level``. For ``r = 0`` it is ``w0 sqrt(1 + 1/level)``.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    level : number
        The transmissibility to stay below, ``0 < level < 1``.

    Returns
    -------
    float
        ``w`` (rad/s) with ``|T(i w)| = level``, above ``sqrt(2) w0``.

    Raises
    ------
    TypeError
        When ``system`` is not an oscillator or ``level`` not a real number.
    ValueError
        For ``level`` outside ``(0, 1)`` (``|T| >= 1`` up to ``sqrt(2) w0``).

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> round(isolation_frequency(Oscillator(1, 0, 4), 0.25), 12)  # 2 sqrt(1 + 4)
    4.472135955
    >>> w = isolation_frequency(Oscillator(1, 0.4, 4), 0.1)
    >>> round(w, 6), round(float(transmissibility(Oscillator(1, 0.4, 4), w)[0]), 12)
    (7.312058, 0.1)
    """
    system = check_system(system)
    check_number("level", level, positive=True)
    if not float(level) < 1:
        raise ValueError(f"level must be below 1 (|T| >= 1 up to sqrt(2) w0), got {level!r}")
    values = (system.exact.m, system.exact.r, system.exact.k, exact(level))
    m, r, k, lv = (Fraction(exact_float(v)) if is_sympy(v) else v for v in values)
    l2 = lv * lv
    a = l2 * m * m
    b = r * r * (l2 - 1) - 2 * l2 * k * m  # negative
    c = (l2 - 1) * k * k  # negative
    u = (float(-b) + exact_sqrt(b * b - 4 * a * c)) / float(2 * a)
    return math.sqrt(u)
