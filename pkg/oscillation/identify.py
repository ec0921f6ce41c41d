"""Natural frequency and damping ratio from a measured record of a free oscillation.

Two ways, as a laboratory does it:

- :func:`decrement_estimate`: the peaks of the record (:func:`find_peaks`), the
  logarithmic decrement ``delta = ln(x_n / x_{n+1})`` as the slope of ``ln x_n``
  against ``n``, the damped period as the slope of the peak times, then
  ``zeta = delta / sqrt(4 pi^2 + delta^2)`` and ``w0 = w_d / sqrt(1 - zeta^2)``;
- :func:`fit_free_response`: a least-squares fit (scipy) of the exact underdamped free
  motion ``exp(-zeta w0 t) (x0 cos w_d t + (v0 + zeta w0 x0) / w_d sin w_d t)`` to every
  sample, with standard errors from the Jacobian at the solution.

Both give standard errors (first-order propagation through the formulas above), so
that an estimate is reported with its uncertainty. numpy at import; scipy inside the
functions that need it.

Examples
--------
>>> import numpy as np
>>> from oscillation import Oscillator
>>> t = np.linspace(0, 20, 4001)
>>> x = Oscillator.from_natural(3.0, 0.05).response(t, x0=1.0)
>>> est = decrement_estimate(t, x)
>>> round(est.damping_ratio, 4), round(est.natural_frequency, 4)
(0.05, 3.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ._docs import fill
from ._numbers import as_array, check_count, check_number, unpack_pair

if TYPE_CHECKING:
    from ._numbers import Number
    from .model import Oscillator

__all__ = [
    "DecrementEstimate",
    "FreeFit",
    "Peaks",
    "damping_ratio_from_decrement",
    "damping_ratio_from_peaks",
    "decrement_estimate",
    "find_peaks",
    "fit_free_response",
]


@dataclass(frozen=True)
class Peaks:
    """The maxima of a sampled record, refined between the samples.

    Parameters
    ----------
    times : numpy.ndarray
        The times of the maxima (s), increasing.
    values : numpy.ndarray
        The values there.
    """

    times: np.ndarray
    values: np.ndarray


def _record(t: np.typing.ArrayLike, x: np.typing.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """``t`` and ``x`` as float arrays, checked: 1-D, same length, ``t`` increasing."""
    ta, _ = as_array("t", t, nonnegative=False)
    xa, _ = as_array("x", x, nonnegative=False)
    if ta.ndim != 1 or ta.size < 5:
        raise ValueError(f"t must be a 1-D array of at least 5 times, got shape {ta.shape}")
    if xa.shape != ta.shape:
        raise ValueError(f"x must have the shape of t {ta.shape}, got {xa.shape}")
    if not np.all(np.diff(ta) > 0):
        raise ValueError("t must be strictly increasing")
    return ta, xa


def _noise_level(x: np.ndarray) -> float:
    """A robust estimate of white noise in ``x``: the MAD of its sixth differences.

    They multiply the variance of white noise by ``C(12, 6) = 924`` and a smooth signal
    by about ``(w dt)^6``, so the signal hardly counts unless it is sampled very coarsely.
    """
    d6 = np.diff(x, 6)
    if d6.size == 0:  # 5 or 6 samples: no estimate (and no numpy warning), every maximum
        return 0.0
    return float(1.4826 * np.median(np.abs(d6 - np.median(d6))) / math.sqrt(924.0))


def _local_maxima(x: np.ndarray) -> np.ndarray:
    """The indices of the local maxima of ``x``, as :func:`scipy.signal.find_peaks` has them.

    A sample (or a run of equal samples: the middle one, rounded down) higher than its
    neighbours on both sides; the first and the last sample never are one.
    """
    starts = np.flatnonzero(np.diff(x)) + 1  # where a run of equal samples starts
    starts = np.concatenate(([0], starts))
    ends = np.append(starts[1:] - 1, x.size - 1)
    value = x[starts]
    top = np.flatnonzero((value[1:-1] > value[:-2]) & (value[1:-1] > value[2:])) + 1
    return (starts[top] + ends[top]) // 2


def _side_minima(heights: list[float], valleys: list[float]) -> list[float]:
    """For each peak, the lowest valley between it and the nearest higher peak before it.

    ``valleys[i]`` is the lowest sample between peak ``i - 1`` and peak ``i`` (from the
    start for ``i = 0``). One pass with a stack of the peaks not yet overtopped, each with
    the lowest valley since the peak that overtops it: linear in the number of peaks.
    """
    stack: list[tuple[float, float]] = []
    out = []
    for height, low in zip(heights, valleys, strict=False):
        while stack and stack[-1][0] <= height:  # equal heights are crossed, as scipy does
            low = min(low, stack.pop()[1])
        out.append(low)
        stack.append((height, low))
    return out


def _peak_indices(x: np.ndarray, prominence: float = 0.0) -> np.ndarray:
    """The indices of the local maxima of ``x`` with at least the given prominence.

    The same indices as ``scipy.signal.find_peaks(x, prominence=prominence)`` (and as
    ``find_peaks(x)`` for ``prominence = 0``), with numpy only, so that identifying a
    record does not import scipy. A peak's prominence is its height above the higher of
    the two lowest points between it and the nearest higher sample on each side (or the
    end of the record).

    Parameters
    ----------
    x : numpy.ndarray
        The samples, 1-D, finite (checked by the caller).
    prominence : float
        The least prominence, ``>= 0``.

    Returns
    -------
    numpy.ndarray
        The indices, increasing (integers).

    Examples
    --------
    >>> x = np.array([0.0, 2.0, 1.0, 1.5, 1.5, 0.0, 3.0, 0.0])
    >>> _peak_indices(x)
    array([1, 3, 6])
    >>> _peak_indices(x, prominence=1.0)
    array([1, 6])
    """
    xa, level = x, prominence
    index = _local_maxima(xa)
    if level == 0 or index.size == 0:
        return index
    valleys = np.minimum.reduceat(xa, np.concatenate(([0], index))).tolist()
    heights = xa[index].tolist()
    left = _side_minima(heights, valleys[:-1])
    right = _side_minima(heights[::-1], valleys[:0:-1])[::-1]
    prom = np.array(heights) - np.maximum(left, right)
    return index[prom >= level]


def find_peaks(
    t: np.typing.ArrayLike,
    x: np.typing.ArrayLike,
    *,
    prominence: Number | None = None,
    window: int | None = None,
) -> Peaks:
    """The maxima of the record ``x(t)``, each refined by a least-squares parabola.

    Candidates are the local maxima of the samples that stand out from the rest by at
    least ``prominence`` (the peaks and prominences of :func:`scipy.signal.find_peaks`,
    computed here with numpy alone, so that scipy is not imported); each is the vertex of
    the parabola fitted to the ``2 window + 1`` samples around it, which places it
    between the samples and averages out noise.

    Parameters
    ----------
    t : array_like
        The sample times (s), 1-D, strictly increasing, at least 5.
    x : array_like
        The record, same shape.
    prominence : number, optional
        How far a peak must rise above its surroundings; default ten times a robust
        estimate of the noise in ``x`` (tiny for an exact record, so every maximum).
    window : int, optional
        Samples on each side for the parabola; default a tenth of the typical spacing
        between the candidates (at least 1).

    Returns
    -------
    Peaks
        Their times and values.

    Raises
    ------
    ValueError
        For a record that is not 1-D, of another shape than ``t``, or with ``t`` not
        increasing; for a negative prominence or a window below 1.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 10, 1001)
    >>> p = find_peaks(t, np.cos(2 * t))
    >>> (p.times / np.pi).round(6), p.values.round(6)
    (array([1., 2., 3.]), array([1., 1., 1.]))
    """
    ta, xa = _record(t, x)
    if prominence is None:
        level = 10.0 * _noise_level(xa)
    else:
        level = float(check_number("prominence", prominence, nonnegative=True))
    index = _peak_indices(xa, level)
    if window is None:
        spacing = np.median(np.diff(index)) if index.size > 1 else 10.0
        window = max(1, int(spacing // 10))
    elif isinstance(window, bool) or not isinstance(window, int | np.integer) or window < 1:
        raise ValueError(f"window must be an integer >= 1, got {window!r}")
    times, values = [], []
    for i in index:
        lo, hi = max(0, i - window), min(xa.size, i + window + 1)
        tc = ta[lo:hi] - ta[i]
        c2, c1, c0 = np.polyfit(tc, xa[lo:hi], 2)
        if c2 < 0 and abs(c1 / (2 * c2)) <= tc.max() - tc.min():
            times.append(ta[i] - c1 / (2 * c2))
            values.append(c0 - c1 * c1 / (4 * c2))
        else:  # a flat or kinked top: the sample itself
            times.append(ta[i])
            values.append(xa[i])
    return Peaks(np.array(times), np.array(values))


@dataclass(frozen=True)
class DecrementEstimate:
    """The logarithmic decrement of a record and what follows from it, with standard errors.

    Parameters
    ----------
    log_decrement : float
        ``delta``, the mean of ``ln(x_n / x_{n+1})`` over successive peaks: minus the
        slope of the straight line through ``ln x_n`` against ``n``, weighted by ``x_n``
        (a small peak's logarithm is the noisier).
    damping_ratio : float
        ``zeta = delta / sqrt(4 pi^2 + delta^2)``.
    damped_frequency : float
        ``w_d = 2 pi / T_d``, ``T_d`` the slope of the peak times (rad/s).
    natural_frequency : float
        ``w0 = w_d / sqrt(1 - zeta^2)`` (rad/s).
    stderr : dict
        The standard error of each of the four, by name (``nan`` with only two peaks).
    peaks : Peaks
        The peaks used.
    """

    log_decrement: float
    damping_ratio: float
    damped_frequency: float
    natural_frequency: float
    stderr: dict[str, float] = field(repr=False)
    peaks: Peaks = field(repr=False)


def _line(n: np.ndarray, y: np.ndarray, weight: np.ndarray) -> tuple[float, float]:
    """The slope of the weighted least-squares line through ``(n, y)``, and its standard error.

    ``weight`` is proportional to ``1 / sd(y)``; the error is scaled by the residuals.
    """
    w2 = weight * weight
    nbar = float(np.sum(w2 * n) / np.sum(w2))
    ybar = float(np.sum(w2 * y) / np.sum(w2))
    sxx = float(np.sum(w2 * (n - nbar) ** 2))
    slope = float(np.sum(w2 * (n - nbar) * (y - ybar))) / sxx
    if n.size < 3:
        return slope, math.nan
    res = y - ybar - slope * (n - nbar)
    s2 = float(np.sum(w2 * res * res)) / (n.size - 2)
    return slope, math.sqrt(s2 / sxx)


def decrement_estimate(
    t: np.typing.ArrayLike,
    x: np.typing.ArrayLike,
    *,
    prominence: Number | None = None,
    window: int | None = None,
) -> DecrementEstimate:
    """``delta``, ``zeta``, ``w_d`` and ``w0`` from the peaks of a free oscillation.

    The peaks of an underdamped free motion are one damped period apart and shrink by
    the factor ``exp(delta)`` each; fitting straight lines to ``ln x_n`` and ``t_n``
    against ``n`` uses all of them at once.

    Parameters
    ----------
    t, x : array_like
        The record, as for :func:`find_peaks`.
    prominence, window
        Passed to :func:`find_peaks`.

    Returns
    -------
    DecrementEstimate

    Raises
    ------
    ValueError
        When fewer than two positive peaks are found (an overdamped record, or too
        short), or for a bad record (see :func:`find_peaks`).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 30, 6001)
    >>> x = np.exp(-0.1 * t) * np.cos(2 * t)
    >>> est = decrement_estimate(t, x, window=2)  # 5 samples per parabola: no noise here
    >>> round(est.log_decrement, 6), round(est.damped_frequency, 6)  # 0.1 * 2 pi / 2
    (0.314159, 2.0)
    """
    peaks = find_peaks(t, x, prominence=prominence, window=window)
    keep = peaks.values > 0
    peaks = Peaks(peaks.times[keep], peaks.values[keep])
    if peaks.values.size < 2:
        raise ValueError(
            f"x has {peaks.values.size} positive peak(s); the decrement needs at least 2"
        )
    n = np.arange(peaks.values.size, dtype=float)
    # a peak of size x_n measured with noise e has sd(ln x_n) ~ e / x_n: weights x_n
    slope, slope_err = _line(n, np.log(peaks.values), peaks.values)
    period, period_err = _line(n, peaks.times, peaks.values)
    delta = -slope
    root = math.hypot(2 * math.pi, delta)
    zeta = delta / root
    wd = 2 * math.pi / period
    w0 = wd * root / (2 * math.pi)  # w_d / sqrt(1 - zeta^2)
    zeta_err = slope_err * (2 * math.pi) ** 2 / root**3  # d zeta / d delta
    wd_err = wd * period_err / period
    # w0 = root / T_d: both errors, independent
    w0_err = math.hypot(w0 * period_err / period, delta / root / period * slope_err)
    stderr = {
        "log_decrement": slope_err,
        "damping_ratio": zeta_err,
        "damped_frequency": wd_err,
        "natural_frequency": w0_err,
    }
    return DecrementEstimate(delta, zeta, wd, w0, stderr, peaks)


@fill()
def damping_ratio_from_decrement(delta: Number) -> float:
    """The damping ratio ``zeta = delta / sqrt(4 pi^2 + delta^2)`` of a logarithmic decrement.

    The inverse of ``delta = 2 pi zeta / sqrt(1 - zeta^2)``
    (:attr:`Oscillator.log_decrement <oscillation.Oscillator.log_decrement>`), exact to
    rounding (``hypot`` in the denominator).

    Parameters
    ----------
    delta : number
        The logarithmic decrement ``ln(x_n / x_{n+1})`` of successive peaks, ``>= 0``.

    %(zeta_returns)s

    Raises
    ------
    TypeError
        When ``delta`` is not a real number.
    ValueError
        For a negative or non-finite ``delta``.

    Examples
    --------
    >>> import math
    >>> delta = 2 * math.pi * 0.1 / math.sqrt(1 - 0.1**2)  # the decrement of zeta = 0.1
    >>> round(damping_ratio_from_decrement(delta), 15)
    0.1
    >>> damping_ratio_from_decrement(0)
    0.0
    """
    d = float(check_number("delta", delta, nonnegative=True))
    return d / math.hypot(2.0 * math.pi, d)


@fill()
def damping_ratio_from_peaks(x1: Number, x2: Number, periods: int = 1) -> float:
    """The damping ratio from two peaks ``periods`` damped periods apart.

    ``delta = ln(x1 / x2) / periods`` (computed as ``log1p((x1 - x2) / x2)``, which keeps
    the digits of close peaks), then :func:`damping_ratio_from_decrement`.

    Parameters
    ----------
    x1, x2 : number
        The earlier and the later peak (m), both positive, ``x2 <= x1``.
    periods : int
        How many damped periods separate them, ``>= 1``.

    %(zeta_returns)s

    Raises
    ------
    TypeError
        For a peak that is not a real number or a ``periods`` that is not an integer.
    ValueError
        For a peak that is not positive, ``x2 > x1`` (a growing record), or
        ``periods < 1``.

    Examples
    --------
    >>> round(damping_ratio_from_peaks(1.0, 0.5), 6)  # delta = ln 2
    0.109653
    >>> round(damping_ratio_from_peaks(1.0, 0.25, periods=2), 6)  # the same decrement
    0.109653
    """
    a = float(check_number("x1", x1, positive=True))
    b = float(check_number("x2", x2, positive=True))
    n = check_count("periods", periods)
    if b > a:
        raise ValueError(f"x2 must not exceed x1 (a growing record), got x1={x1!r}, x2={x2!r}")
    return damping_ratio_from_decrement(math.log1p((a - b) / b) / n)


@dataclass(frozen=True)
class FreeFit:
    """A least-squares fit of the underdamped free motion to a record.

    Parameters
    ----------
    natural_frequency, damping_ratio : float
        ``w0`` (rad/s) and ``zeta`` of the best fit.
    x0, v0 : float
        The displacement and velocity at ``t = 0``.
    stderr : dict
        The standard error of each of the four, by name, from ``s^2 (J^T J)^-1``.
    residual : float
        The root-mean-square residual ``s`` (an estimate of the noise).
    """

    natural_frequency: float
    damping_ratio: float
    x0: float
    v0: float
    stderr: dict[str, float] = field(repr=False)
    residual: float = field(repr=False)

    def oscillator(self, m: Number = 1.0) -> Oscillator:
        """The fitted system for the mass ``m`` (a free motion does not tell ``m``).

        Parameters
        ----------
        m : number
            The mass (kg), weighed separately.

        Examples
        --------
        >>> FreeFit(2.0, 0.1, 1.0, 0.0, {}, 0.0).oscillator(m=2.0)
        Oscillator(m=2.0, r=0.8, k=8.0)
        """
        from .model import Oscillator

        return Oscillator.from_natural(self.natural_frequency, self.damping_ratio, m=m)


def _free(t: np.ndarray, w0: float, zeta: float, x0: float, v0: float) -> np.ndarray:
    a = zeta * w0
    wd = w0 * math.sqrt(1.0 - zeta * zeta)
    return np.exp(-a * t) * (x0 * np.cos(wd * t) + (v0 + a * x0) / wd * np.sin(wd * t))


def _basis(t: np.ndarray, w0: float, zeta: float) -> np.ndarray:
    """The two columns multiplying ``x0`` and ``v0``: the model is linear in them."""
    return np.column_stack([_free(t, w0, zeta, 1.0, 0.0), _free(t, w0, zeta, 0.0, 1.0)])


def _guess(
    t: np.ndarray, x: np.ndarray, guess: tuple[Number, Number] | None
) -> tuple[float, float]:
    """The starting ``(w0, zeta)``: ``guess`` checked, or the decrement estimate."""
    if guess is None:
        est = decrement_estimate(t, x)
        return est.natural_frequency, min(max(est.damping_ratio, 0.0), 0.99)
    w0, zeta = unpack_pair("guess", guess, "(w0, zeta)")
    w0 = float(check_number("guess[0]", w0, positive=True))
    zeta = float(check_number("guess[1]", zeta, nonnegative=True))
    if not zeta < 1:
        raise ValueError(f"guess[1] (zeta) must be below 1, got {guess[1]!r}")
    return w0, zeta


def fit_free_response(
    t: np.typing.ArrayLike,
    x: np.typing.ArrayLike,
    *,
    guess: tuple[Number, Number] | None = None,
) -> FreeFit:
    """Fit ``w0``, ``zeta``, ``x0`` and ``v0`` of an underdamped free motion to a record.

    Minimises the sum of squared residuals over every sample with
    :func:`scipy.optimize.least_squares` (``0 <= zeta < 1``, ``w0 > 0``), starting
    from ``guess`` or the :func:`decrement_estimate`; ``x0`` and ``v0`` start from the
    linear least-squares solution for that guess.

    Parameters
    ----------
    t, x : array_like
        The record (``t = 0`` is the instant of ``x0`` and ``v0``), as for
        :func:`find_peaks`.
    guess : (number, number), optional
        A starting ``(w0, zeta)``.

    Returns
    -------
    FreeFit
        The estimates, their standard errors and the rms residual.

    Raises
    ------
    ValueError
        For a bad record or guess, or when the fit does not converge.

    Examples
    --------
    >>> import numpy as np
    >>> from oscillation import Oscillator
    >>> t = np.linspace(0, 10, 501)
    >>> x = Oscillator.from_natural(2.0, 0.1).response(t, x0=1.0, v0=0.5)
    >>> fit = fit_free_response(t, x)
    >>> [round(v, 8) for v in (fit.natural_frequency, fit.damping_ratio, fit.x0, fit.v0)]
    [2.0, 0.1, 1.0, 0.5]
    """
    from scipy.optimize import least_squares

    ta, xa = _record(t, x)
    w0, zeta = _guess(ta, xa, guess)
    start, *_ = np.linalg.lstsq(_basis(ta, w0, zeta), xa, rcond=None)

    def residuals(p: np.ndarray) -> np.ndarray:
        return _free(ta, *p) - xa

    result = least_squares(
        residuals,
        [w0, zeta, *start],
        bounds=([0.0, 0.0, -np.inf, -np.inf], [np.inf, 1.0 - 1e-12, np.inf, np.inf]),
        x_scale="jac",
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
    )
    if not result.success:
        raise ValueError(f"the fit did not converge: {result.message}")
    dof = max(ta.size - 4, 1)
    s2 = 2.0 * result.cost / dof
    cov = np.linalg.pinv(result.jac.T @ result.jac) * s2
    names = ("natural_frequency", "damping_ratio", "x0", "v0")
    stderr = {
        name: float(math.sqrt(max(c, 0.0))) for name, c in zip(names, np.diag(cov), strict=True)
    }
    w0f, zf, x0f, v0f = (float(v) for v in result.x)
    return FreeFit(w0f, zf, x0f, v0f, stderr, math.sqrt(s2))
