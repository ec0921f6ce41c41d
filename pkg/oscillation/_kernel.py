"""The one kernel of the exact responses: an oscillator's constants and its basis functions.

numpy only; private to the package (its names need no underscore): :mod:`oscillation.response`
and :mod:`oscillation.sampled` build every response from these, and import nothing from
each other's privates. For ``m x'' + r x' + k x = f(t)`` with ``a = r/(2m)``,
``w0^2 = k/m`` and ``d = r^2 - 4 m k``:

- :func:`consts` gives the numbers of one oscillator (:class:`Consts`, cached). The case
  is decided by the exact sign of ``d`` only: ``"ap"`` and ``"under"`` (``d < 0``, also
  every undamped system), ``"crit"`` (``d = 0``), ``"over"`` (``d > 0``).
- The free motion from a state ``(X, V)`` is ``X phi0(tau) + V phi1(tau)``
  (:func:`free_x`, its derivative :func:`free_v`), with ``phi1`` the impulse response
  times ``m`` (:func:`phi1`). All are one :func:`basis`. Underdamped:
  ``e^{-a tau}(P cos(w_d tau) + Q sin(w_d tau)/w_d)`` (one cosine with an amplitude and
  a phase when ``w_d >= a``); critical: ``e^{-a tau}(P + Q tau)``; overdamped:
  ``e^{s1 tau}(P + Q (1 - e^{-2 g tau})/(2 g))`` with ``g = sqrt(d)/(2m)``, the slow
  root ``s1 = -w0^2/(a + g)`` and ``expm1``: no difference of two nearly equal roots,
  no overflow, smooth in ``d`` up to ``d = 0``.
- :func:`psi`, ``Psi(tau) = integral of phi1``, is the displacement under a unit force
  from rest times ``m`` (a unit step's response times ``m``). Next to critical damping it
  is ``1 - phi0`` written as a sum of terms of one sign (with series for small
  arguments: :func:`one_minus_exp_poly`, :func:`sinc_defect`, so that narrow pulses
  keep their digits); far overdamped (``g > a/2``) it is
  ``(expm1(s1 tau)/s1 - expm1(s2 tau)/s2)/(s1 - s2)``.
- :func:`psi2`, ``Psi2(tau) = integral of Psi``, is the response to the force ``m tau``
  from rest (a unit ramp's response times ``m``):

  - for ``tau max(|s2|, a + w0) < 1`` its Taylor series (:func:`psi2_series`, from the
    recursion of the impulse response's coefficients), with full relative accuracy for
    narrow pieces;
  - far overdamped (``g > a/2``): ``(G(s1) - G(s2)) / (s1 - s2)`` with
    ``G(s) = (expm1(s tau) - s tau) / s^2`` (:func:`exp_remainder`), no stiff
    cancellation;
  - otherwise ``(tau - phi1 - 2 a Psi) / w0^2`` (integrate the equation of ``Psi``
    once), which cancels at most a few digits there.

:func:`check_horizon` refuses times at which the phase has no digit left, with the
fastest rate of the system from :func:`fastest`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .model import Oscillator


# -- constants of one oscillator ---------------------------------------------------
@dataclass(frozen=True)
class Consts:
    m: float
    r: float
    k: float
    a: float  # r / (2 m)
    w0sq: float  # k / m
    case: str  # "ap" (underdamped, amplitude-phase), "under", "crit", "over"
    wd: float  # damped frequency (d < 0)
    g: float  # sqrt(d) / (2 m) (d > 0)
    s1: float  # slow root -w0^2 / (a + g) (d >= 0)
    s2: float  # fast root -(a + g) (d >= 0)


@lru_cache(maxsize=256)
def consts(system: Oscillator) -> Consts:
    m, r, k = system.floats
    a = r / (2.0 * m)
    w0sq = k / m
    wd = g = 0.0
    s1 = s2 = -a
    if system.exact.sign < 0:  # also every undamped system: d = -4 m k
        wd = system.damped_frequency
        case = "ap" if wd >= a else "under"
    elif system.exact.sign == 0:
        case = "crit"
    else:
        g = math.sqrt(float(system.exact.discriminant)) / (2.0 * m)
        s2 = -(a + g)
        s1 = -w0sq / (a + g)
        case = "over"
    return Consts(m, r, k, a, w0sq, case, wd, g, s1, s2)


def fastest(c: Consts) -> float:
    return max(math.sqrt(c.w0sq), -c.s2, c.wd)


def check_horizon(flat: np.ndarray, rates: list[float]) -> None:
    """Refuse ``t`` with ``rate * t > 1e300``: the phase has no digit left long before."""
    if flat.size:
        rate = max(rates)
        tmax = float(flat.max())
        if tmax * rate > 1e300:
            raise ValueError(
                f"t must be below 1e300 / {rate:.6g} (the system's fastest rate) so that "
                f"rate * t stays finite, got {tmax!r}"
            )


# -- the free-motion basis ---------------------------------------------------------
def basis(c: Consts, tau: np.ndarray, p: float, q: float) -> np.ndarray:
    """``e^{-a tau}(p cos(w_d tau) + q sin(w_d tau)/w_d)`` and its critical/overdamped forms.

    Overdamped: ``e^{s1 tau}(p + q (1 - e^{-2 g tau})/(2 g))``.
    """
    if c.case == "ap":  # one sinusoid: absolute error ~ eps * amplitude, and fast
        b = q / c.wd
        amp = math.hypot(p, b)
        arg = np.multiply(tau, c.wd)
        if abs(p) >= abs(b):  # p cos + b sin = amp cos(y - atan2(b, p))
            arg -= math.atan2(b, p)
            out = np.cos(arg, out=arg)
        else:  # = amp sin(y + atan2(p, b)): exact at tau = 0 either way
            arg += math.atan2(p, b)
            out = np.sin(arg, out=arg)
        if c.a != 0.0:
            decay = np.multiply(tau, -c.a)
            np.exp(decay, out=decay)
            out *= decay
        out *= amp
        return out
    if c.case == "under":
        arg = tau * c.wd
        return np.exp(-c.a * tau) * (p * np.cos(arg) + (q / c.wd) * np.sin(arg))
    if c.case == "crit":
        return p * np.exp(-c.a * tau) + q * (tau * np.exp(-c.a * tau))
    frac = -np.expm1((-2.0 * c.g) * tau) / (2.0 * c.g)
    return np.exp(c.s1 * tau) * (p + q * frac)


def free_x(c: Consts, tau: np.ndarray, x: float, v: float) -> np.ndarray:
    if c.case == "over":
        return basis(c, tau, x, v - c.s1 * x)
    return basis(c, tau, x, v + c.a * x)


def free_v(c: Consts, tau: np.ndarray, x: float, v: float) -> np.ndarray:
    if c.case == "over":
        if c.g > 0.5 * c.a:  # far from critical: the two exponentials, no late cancellation
            # v = [s1 (v - s2 x) e^{s1 tau} - s2 (v - s1 x) e^{s2 tau}] / (s1 - s2)
            slow = np.exp(c.s1 * tau)
            fast = np.exp((-2.0 * c.g) * tau)
            fast *= -c.s2 * (v - c.s1 * x)
            fast += c.s1 * (v - c.s2 * x)
            fast *= slow
            fast /= 2.0 * c.g
            return fast
        return basis(c, tau, v, c.s2 * (v - c.s1 * x))
    return basis(c, tau, v, -(c.a * v + c.w0sq * x))


def phi1(c: Consts, tau: np.ndarray) -> np.ndarray:
    """``phi1`` with full relative accuracy (also for tiny ``tau``: narrow pulses)."""
    if c.case in ("ap", "under"):
        return np.exp(-c.a * tau) * (np.sin(tau * c.wd) / c.wd)
    return basis(c, tau, 0.0, 1.0)


# -- series for small arguments ----------------------------------------------------
# 1 - e^{-x}(1 + x) = x^2 sum_j (-1)^j (j+1)/(j+2)! x^j
F2 = tuple((-1) ** j * (j + 1) / math.factorial(j + 2) for j in range(22))
# 1 - sin(y)/y = y^2 sum_j (-1)^j y^(2j)/(2j+3)!, and sinh(y)/y - 1 without the signs
SINC = tuple(1.0 / math.factorial(2 * j + 3) for j in range(11))
SINC_ALT = tuple((-1) ** j * c for j, c in enumerate(SINC))


def horner(coeffs: tuple[float, ...], x: np.ndarray) -> np.ndarray:
    acc = np.full_like(x, coeffs[-1])
    for c in coeffs[-2::-1]:
        acc *= x
        acc += c
    return acc


def one_minus_exp_poly(x: np.ndarray) -> np.ndarray:
    """``1 - e^{-x}(1 + x)`` for ``x >= 0``, with full relative accuracy."""
    out = np.empty_like(x)
    small = x < 1.0
    xs = x[small]
    out[small] = xs * xs * horner(F2, xs)
    xl = x[~small]
    out[~small] = -np.expm1(-xl) - xl * np.exp(-xl)
    return out


def sinc_defect(y: np.ndarray) -> np.ndarray:
    """``1 - sin(y)/y`` for ``y >= 0``, with its series for small ``y``."""
    out = np.empty_like(y)
    small = y < 1.0
    y2 = y[small] ** 2
    out[small] = y2 * horner(SINC_ALT, y2)
    yl = y[~small]
    out[~small] = 1.0 - np.sin(yl) / yl
    return out


def psi(c: Consts, tau: np.ndarray) -> np.ndarray:
    """``Psi(tau) = integral_0^tau phi1``: the displacement under a unit force, times m.

    Far overdamped, for ``|s2| tau < 1`` the two ``expm1(s tau)/s = tau + s G(s)`` would
    cancel their ``tau``: there ``(s1 G(s1) - s2 G(s2)) / (s1 - s2)``, which loses at
    most a bit (``|s1| + |s2| = 2 a < 4 g``), so that ``Psi ~ tau^2/2`` keeps its digits.
    """
    if c.case == "over" and c.g > 0.5 * c.a:
        out = np.empty_like(tau)
        small = tau * -c.s2 < 1.0
        ts, tl = tau[small], tau[~small]
        if ts.size:
            early = c.s1 * exp_remainder(c.s1, ts) - c.s2 * exp_remainder(c.s2, ts)
            out[small] = early / (2.0 * c.g)
        out[~small] = (np.expm1(c.s1 * tl) / c.s1 - np.expm1(c.s2 * tl) / c.s2) / (2.0 * c.g)
        return out
    x = c.a * tau
    total = one_minus_exp_poly(x)
    if c.case in ("ap", "under"):
        half = np.sin(0.5 * c.wd * tau)
        total += 2.0 * np.exp(-x) * half * half
        if c.a != 0.0:
            total += x * np.exp(-x) * sinc_defect(c.wd * tau)
    elif c.case == "over":  # next to critical: g <= a/2, so the first term dominates
        y = c.g * tau
        cosh_part = np.exp(-0.5 * (x - y)) * -np.expm1(-y)
        total -= 0.5 * cosh_part * cosh_part
        sinh_part = np.empty_like(y)
        small = y < 1.0
        ys = y[small]
        sinh_part[small] = np.exp(-x[small]) * (ys * ys) * horner(SINC, ys * ys)
        yl, xl = y[~small], x[~small]
        sinh_part[~small] = np.exp(-(xl - yl)) * -np.expm1(-2.0 * yl) / (2.0 * yl) - np.exp(-xl)
        total -= x * sinh_part
    return total / c.w0sq


# -- the ramp response ---------------------------------------------------------------
TERMS = 24


@lru_cache(maxsize=64)
def psi2_series(c: Consts) -> tuple[float, ...]:
    """Coefficients ``b_j`` of ``Psi2(tau) = tau^3 sum_j b_j tau^j``.

    ``phi1 = sum_n c_n tau^n`` with ``c_0 = 0``, ``c_1 = 1`` and
    ``c_{n+2} = -(2 a (n+1) c_{n+1} + w0^2 c_n) / ((n+1)(n+2))``; ``Psi2`` integrates it twice.
    """
    coef = [0.0, 1.0]
    for n in range(TERMS):
        coef.append(-(2.0 * c.a * (n + 1) * coef[n + 1] + c.w0sq * coef[n]) / ((n + 1) * (n + 2)))
    return tuple(coef[j + 1] / ((j + 2) * (j + 3)) for j in range(TERMS))


G_SERIES = tuple(1.0 / math.factorial(n + 2) for n in range(20))


def exp_remainder(s: float, tau: np.ndarray) -> np.ndarray:
    """``G(s, tau) = (expm1(s tau) - s tau) / s^2``, with its series for ``|s| tau < 1``."""
    out = np.empty_like(tau)
    small = tau * abs(s) < 1.0
    ts = tau[small]
    out[small] = ts * ts * horner(G_SERIES, s * ts)
    tl = tau[~small]
    out[~small] = (np.expm1(s * tl) - s * tl) / (s * s)
    return out


def psi2(c: Consts, tau: np.ndarray) -> np.ndarray:
    """``Psi2(tau) = integral_0^tau Psi``: the displacement under the force ``m tau`` from rest."""
    out = np.empty_like(tau)
    rate = max(-c.s2, c.a + math.sqrt(c.w0sq))
    small = tau * rate < 1.0
    ts = tau[small]
    out[small] = ts**3 * horner(psi2_series(c), ts)
    tl = tau[~small]
    if tl.size:
        if c.case == "over" and c.g > 0.5 * c.a:
            out[~small] = (exp_remainder(c.s1, tl) - exp_remainder(c.s2, tl)) / (2.0 * c.g)
        else:
            out[~small] = (tl - phi1(c, tl) - 2.0 * c.a * psi(c, tl)) / c.w0sq
    return out
