"""Exact closed-form time responses ``x(t)`` and ``x'(t)`` of ``m x'' + r x' + k x = f(t)``.

numpy only. Every force class of :mod:`oscillation.forcing` and every sum and multiple
of them has a closed form here; a Python callable ``f(t)`` is the one non-exact path (integrated
with scipy's ``solve_ivp``, DOP853, ``rtol=1e-10``).

How the numbers are kept:

- The free motion from a state ``(X, V)`` is ``X phi0(tau) + V phi1(tau)``, with
  ``phi1`` the impulse response times ``m``. The case is decided by the exact sign of
  ``d = r^2 - 4 m k`` only. Underdamped: ``e^{-a tau}(P cos(w_d tau) + Q sin(w_d tau)/w_d)``
  (one cosine with an amplitude and a phase when ``w_d >= a``); critical:
  ``e^{-a tau}(P + Q tau)``; overdamped: ``e^{s1 tau}(P + Q (1 - e^{-2 g tau})/(2 g))``
  with the slow root ``s1 = -w0^2/(a + g)`` and ``expm1``: no difference of two
  nearly equal roots, no overflow, smooth in ``d`` up to ``d = 0``.
- A step's response is ``Psi(tau) = integral of phi1``. Next to critical damping it is
  ``1 - phi0`` written as a sum of terms of one sign (with series for small
  arguments, so narrow pulses keep their digits); far overdamped it is
  ``(expm1(s1 tau)/s1 - expm1(s2 tau)/s2)/(s1 - s2)``.
- A pulse is never two subtracted steps: after the pulse the motion is free motion
  from the state it left, ``(strength/(width m)) (Psi(width), phi1(width))``. The
  steps of a force are summed into one piecewise-constant force carried from step to
  step the same way (:mod:`oscillation.sampled`), so ``Step(1) - Step(1, at=2)`` is as
  exact as the pulse, and so is a :class:`~oscillation.Sampled` force (piecewise
  linear, each piece's ramp response in closed form).
- Harmonic forcing near a sharp resonance is
  ``Re[c/m e^{i w t} (E(z1, t) - E(z2, t)) / (2 i w_d)]`` with
  ``E(z, t) = expm1(z t)/z`` and ``z1 = -a + i (w_d - w)``, ``w_d - w`` computed
  from exact parameters; undamped resonance (``t sin(w t)`` growth) is its
  ``z1 -> 0`` limit. Elsewhere it is the steady state plus free motion from the
  corrected initial state, which is then well conditioned.

An impulse acts at its instant: ``x'`` at ``t = at`` already includes the jump
``strength/m`` (``x0``, ``v0`` are the state just before ``t = 0``).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

from ._numbers import Number, as_array, check_number, exact
from .forcing import (
    Force,
    Harmonic,
    Impulse,
    Pulse,
    Sampled,
    Step,
    check_force,
    check_harmonic,
    unknown_term,
)
from .model import Oscillator, check_system

__all__ = ["SteadyState", "response", "steady_state", "velocity"]


# -- validation --------------------------------------------------------------------
def _finish(out: np.ndarray, scalar: bool) -> np.ndarray:
    return out[()] if scalar else out


# -- constants of one oscillator ---------------------------------------------------
@dataclass(frozen=True)
class _Consts:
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
def _consts(system: Oscillator) -> _Consts:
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
    return _Consts(m, r, k, a, w0sq, case, wd, g, s1, s2)


def _fastest(c: _Consts) -> float:
    return max(math.sqrt(c.w0sq), -c.s2, c.wd)


def _check_horizon(flat: np.ndarray, rates: list[float]) -> None:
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
def _basis(c: _Consts, tau: np.ndarray, p: float, q: float) -> np.ndarray:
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


def _free_x(c: _Consts, tau: np.ndarray, x: float, v: float) -> np.ndarray:
    if c.case == "over":
        return _basis(c, tau, x, v - c.s1 * x)
    return _basis(c, tau, x, v + c.a * x)


def _free_v(c: _Consts, tau: np.ndarray, x: float, v: float) -> np.ndarray:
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
        return _basis(c, tau, v, c.s2 * (v - c.s1 * x))
    return _basis(c, tau, v, -(c.a * v + c.w0sq * x))


def _phi1(c: _Consts, tau: np.ndarray) -> np.ndarray:
    """``phi1`` with full relative accuracy (also for tiny ``tau``: narrow pulses)."""
    if c.case in ("ap", "under"):
        return np.exp(-c.a * tau) * (np.sin(tau * c.wd) / c.wd)
    return _basis(c, tau, 0.0, 1.0)


# -- series for small arguments ----------------------------------------------------
# 1 - e^{-x}(1 + x) = x^2 sum_j (-1)^j (j+1)/(j+2)! x^j
_F2 = tuple((-1) ** j * (j + 1) / math.factorial(j + 2) for j in range(22))
# 1 - sin(y)/y = y^2 sum_j (-1)^j y^(2j)/(2j+3)!, and sinh(y)/y - 1 without the signs
_SINC = tuple(1.0 / math.factorial(2 * j + 3) for j in range(11))
_SINC_ALT = tuple((-1) ** j * c for j, c in enumerate(_SINC))


def _horner(coeffs: tuple[float, ...], x: np.ndarray) -> np.ndarray:
    acc = np.full_like(x, coeffs[-1])
    for c in coeffs[-2::-1]:
        acc *= x
        acc += c
    return acc


def _one_minus_exp_poly(x: np.ndarray) -> np.ndarray:
    """``1 - e^{-x}(1 + x)`` for ``x >= 0``, with full relative accuracy."""
    out = np.empty_like(x)
    small = x < 1.0
    xs = x[small]
    out[small] = xs * xs * _horner(_F2, xs)
    xl = x[~small]
    out[~small] = -np.expm1(-xl) - xl * np.exp(-xl)
    return out


def _sinc_defect(y: np.ndarray) -> np.ndarray:
    """``1 - sin(y)/y`` for ``y >= 0``, with its series for small ``y``."""
    out = np.empty_like(y)
    small = y < 1.0
    y2 = y[small] ** 2
    out[small] = y2 * _horner(_SINC_ALT, y2)
    yl = y[~small]
    out[~small] = 1.0 - np.sin(yl) / yl
    return out


def _psi(c: _Consts, tau: np.ndarray) -> np.ndarray:
    """``Psi(tau) = integral_0^tau phi1``: the displacement under a unit force divided by m."""
    if c.case == "over" and c.g > 0.5 * c.a:
        return (np.expm1(c.s1 * tau) / c.s1 - np.expm1(c.s2 * tau) / c.s2) / (2.0 * c.g)
    x = c.a * tau
    total = _one_minus_exp_poly(x)
    if c.case in ("ap", "under"):
        half = np.sin(0.5 * c.wd * tau)
        total += 2.0 * np.exp(-x) * half * half
        if c.a != 0.0:
            total += x * np.exp(-x) * _sinc_defect(c.wd * tau)
    elif c.case == "over":  # next to critical: g <= a/2, so the first term dominates
        y = c.g * tau
        cosh_part = np.exp(-0.5 * (x - y)) * -np.expm1(-y)
        total -= 0.5 * cosh_part * cosh_part
        sinh_part = np.empty_like(y)
        small = y < 1.0
        ys = y[small]
        sinh_part[small] = np.exp(-x[small]) * (ys * ys) * _horner(_SINC, ys * ys)
        yl, xl = y[~small], x[~small]
        sinh_part[~small] = np.exp(-(xl - yl)) * -np.expm1(-2.0 * yl) / (2.0 * yl) - np.exp(-xl)
        total -= x * sinh_part
    return total / c.w0sq


# -- harmonic forcing --------------------------------------------------------------
def _harmonic_numbers(system: Oscillator, force: Harmonic) -> tuple[float, float, float]:
    """``(w, k - m w^2, w_d^2 - w^2)`` with the differences computed exactly.

    Fraction arithmetic on the exact parameters; when the user gave sympy numbers,
    the same operators make sympy do it (a Fraction operand is converted by sympy).
    """
    values = system.exact
    m, k = values.m, values.k
    w = exact(force.omega)
    detune = k - m * w * w
    wd2_minus_w2 = -values.discriminant / (4 * m * m) - w * w  # w_d^2 = -d / (4 m^2)
    return float(w), float(detune), float(wd2_minus_w2)


def _expm1_over(z: complex, t: np.ndarray, tmax: float) -> np.ndarray:
    """``E(z, t) = (e^{z t} - 1)/z``, with its series when ``|z| t`` is tiny (``E -> t``)."""
    if abs(z) * tmax < 1e-5:
        u = z * t
        return t * (1.0 + u * (0.5 + u * (1.0 / 6.0 + u / 24.0)))
    return np.expm1(z * t) / z


def _phasor(force: Harmonic) -> complex:
    """``cf`` with ``f(t) = Re[cf e^{i w t}]``: ``F0 e^{i phi}``, times ``-i`` for a sine."""
    f0, phi = float(force.amplitude), float(force.phase)
    cf = complex(f0 * math.cos(phi), f0 * math.sin(phi)) if phi else complex(f0)
    return cf if force.kind == "cos" else complex(cf.imag, -cf.real)


def _harmonic(
    system: Oscillator, c: _Consts, force: Harmonic, t: np.ndarray, want: str
) -> np.ndarray:
    w, detune, wd2_minus_w2 = _harmonic_numbers(system, force)
    cf = _phasor(force)  # f = Re[cf e^{iwt}]
    out = np.zeros_like(t)
    near = np.zeros(t.shape, dtype=bool)
    delta = 0.0
    if c.case == "ap":  # a sharp resonance is possible: stable form where it matters
        delta = wd2_minus_w2 / (c.wd + w)
        rate = max(c.a, abs(delta))
        near = t * rate <= 1.0 if rate > 0 else np.ones(t.shape, dtype=bool)
    if near.any():
        tn = t[near]
        tmax = float(tn.max())
        z1 = complex(-c.a, delta)
        z2 = complex(-c.a, -(c.wd + w))
        e1 = _expm1_over(z1, tn, tmax)
        e2 = _expm1_over(z2, tn, tmax)
        if want == "x":
            kern = (e1 - e2) / complex(0.0, 2.0 * c.wd)
        else:
            p1, p2 = complex(-c.a, c.wd), complex(-c.a, -c.wd)
            kern = (p1 * e1 - p2 * e2) / complex(0.0, 2.0 * c.wd)
        wt = w * tn
        rot = np.cos(wt) + 1j * np.sin(wt)
        out[near] = ((cf / c.m) * rot * kern).real
    far = ~near
    if far.any():
        tf = t[far]
        ch = cf / complex(detune, c.r * w)  # c H(i w)
        xs, vs = ch.real, -w * ch.imag  # steady state and its velocity at t = 0
        amp, phase = abs(ch), math.atan2(ch.imag, ch.real)
        if want == "x":
            out[far] = amp * np.cos(w * tf + phase) + _free_x(c, tf, -xs, -vs)
        else:
            out[far] = -w * amp * np.sin(w * tf + phase) + _free_v(c, tf, -xs, -vs)
    return out


# -- assembling the response -------------------------------------------------------
def _closed_form(
    system: Oscillator, t: np.ndarray, x0: float, v0: float, force: Force | None, want: str
) -> np.ndarray:
    from .sampled import _piecewise, _sampled_pieces

    c = _consts(system)
    m = c.m
    free: dict[float, list[float]] = {0.0: [x0, v0]}
    steps: dict[float, float] = {}
    pulses: list[tuple[float, float, float, tuple[float, float]]] = []
    harmonics: list[Harmonic] = []
    sampled: list[Sampled] = []
    for term in force.terms if force is not None else ():
        match term:
            case Impulse():
                free.setdefault(float(term.at), [0.0, 0.0])[1] += float(term.strength) / m
            case Step():
                at = float(term.at)
                steps[at] = steps.get(at, 0.0) + float(term.amplitude)
            case Pulse():
                at, width = float(term.at), float(term.width)
                h = float(term.strength) / width / m
                edge = np.array([width])
                after = (h * float(_psi(c, edge)[0]), h * float(_phi1(c, edge)[0]))
                pulses.append((at, width, h, after))
            case Harmonic():
                harmonics.append(term)
            case Sampled():
                sampled.append(term)
            case _:
                raise unknown_term(term)

    flat = t.reshape(-1)
    _check_horizon(flat, [_fastest(c)] + [float(h.omega) for h in harmonics])
    out: np.ndarray | None = None
    basis = _free_x if want == "x" else _free_v

    def add(at: float, fn: Callable[[np.ndarray], np.ndarray]) -> None:
        nonlocal out
        if at == 0.0:
            out = fn(flat) if out is None else out + fn(flat)
            return
        if out is None:
            out = np.zeros_like(flat)
        idx = flat >= at
        if idx.any():
            out[idx] += fn(flat[idx] - at)

    for at, (x, v) in free.items():
        if x != 0.0 or v != 0.0:
            add(at, lambda tau, x=x, v=v: basis(c, tau, x, v))
    if out is None:
        out = np.zeros_like(flat)
    if len(steps) == 1:  # one step: its response directly, with no pieces to look up
        ((at, amplitude),) = steps.items()
        if amplitude != 0.0:
            forced = _psi if want == "x" else _phi1
            add(at, lambda tau: (amplitude / m) * forced(c, tau))
    elif steps:  # one piecewise-constant force: a step that cancels leaves free motion
        knots = np.array(sorted(steps))
        level = np.cumsum([steps[at] for at in knots])
        out += _piecewise(c, knots, level, np.zeros_like(level), flat, want)
    for term in sampled:
        out += _piecewise(c, term.times, *_sampled_pieces(term.times, term.values), flat, want)
    for at, width, height, (xw, vw) in pulses:
        if height == 0.0:
            continue
        # the time since the pulse began, exact near the pulse; its end at tau = width
        tau = flat - at
        during = (tau >= 0.0) & (tau < width)
        if during.any():
            out[during] += height * (_psi if want == "x" else _phi1)(c, tau[during])
        later = tau >= width
        if later.any():
            out[later] += basis(c, tau[later] - width, xw, vw)
    for term in harmonics:
        if float(term.amplitude) != 0.0:
            out += _harmonic(system, c, term, flat, want)
    return out.reshape(t.shape)


def _force_value(force: Callable, s: float) -> float:
    """``force(s)`` as a float: a number, a numpy scalar or a 0-d array (``np.where``)."""
    value = force(s)
    if (
        isinstance(value, (np.ndarray, np.generic))
        and value.ndim == 0
        and value.dtype.kind in "iuf"
    ):
        value = value.item()
    return float(check_number("force(0)" if s == 0 else f"force({s!r})", value))


def _check_breakpoints(breakpoints: Any) -> list[float]:
    if breakpoints is None:
        return []
    arr, _ = as_array("breakpoints", breakpoints)
    return sorted(set(arr.reshape(-1).tolist()))


def _integrate(
    system: Oscillator,
    t: np.ndarray,
    x0: float,
    v0: float,
    force: Callable,
    want: str,
    options: dict[str, Any],
) -> np.ndarray:
    """The one numerical path: ``solve_ivp`` (DOP853, rtol 1e-10) for a callable force.

    Integrated piece by piece between the sorted breakpoints, the state carried over,
    so that no step straddles a breakpoint.
    """
    from scipy.integrate import solve_ivp

    m, r, k = system.floats
    _force_value(force, 0.0)
    flat = t.reshape(-1)
    if flat.size == 0:
        return np.zeros_like(t)
    grid, where = np.unique(flat, return_inverse=True)
    end = float(grid[-1])
    edges = [0.0] + [b for b in options["breakpoints"] if 0.0 < b < end] + [end]
    if end == 0.0:
        edges = []
    values = np.empty((2, grid.size))
    values[:, grid == 0.0] = np.array([[x0], [v0]])
    state = np.array([x0, v0])
    scale = max(1.0, abs(x0), abs(v0))
    extra = {} if options["max_step"] is None else {"max_step": options["max_step"]}

    def rhs(s: float, y: np.ndarray) -> list[float]:
        return [y[1], (_force_value(force, s) - r * y[1] - k * y[0]) / m]

    for lo, hi in itertools.pairwise(edges):
        inside = (grid > lo) & (grid <= hi)
        pts = grid[inside] if inside.any() else np.array([hi])
        sol = solve_ivp(
            rhs,
            (lo, hi),
            state,
            method="DOP853",
            t_eval=pts if pts[-1] == hi else np.append(pts, hi),
            rtol=1e-10,
            atol=1e-12 * scale,
            **extra,
        )
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed for the callable force: {sol.message}")
        values[:, inside] = sol.y[:, : int(inside.sum())]
        state = sol.y[:, -1]
    row = values[0 if want == "x" else 1]
    return row[where].reshape(t.shape)


def _evaluate(
    system: Any, t: Any, x0: Any, v0: Any, force: Any, want: str, max_step: Any, breakpoints: Any
) -> np.ndarray:
    system = check_system(system)
    arr, scalar = as_array("t", t)
    x0f = float(check_number("x0", x0))
    v0f = float(check_number("v0", v0))
    force = check_force(force, allow_callable=True)
    if max_step is not None:
        max_step = float(check_number("max_step", max_step, positive=True))
    points = _check_breakpoints(breakpoints)
    if force is not None and not isinstance(force, Force):
        options = {"max_step": max_step, "breakpoints": points}
        out = _integrate(system, arr, x0f, v0f, force, want, options)
    else:
        if max_step is not None or breakpoints is not None:
            raise TypeError(
                "max_step and breakpoints are for a callable force only (the force classes "
                f"have exact responses), got force={force!r}"
            )
        out = _closed_form(system, arr, x0f, v0f, force, want)
    return _finish(out, scalar)


def response(
    system: Oscillator,
    t: np.typing.ArrayLike,
    x0: Number = 0,
    v0: Number = 0,
    force: Force | Callable[[float], float] | None = None,
    *,
    max_step: Number | None = None,
    breakpoints: np.typing.ArrayLike | None = None,
) -> np.ndarray:
    """The displacement ``x(t)`` of ``m x'' + r x' + k x = f(t)``, ``x(0) = x0``, ``x'(0) = v0``.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    t : float or array_like
        Times ``t >= 0`` (any shape).
    x0, v0 : number
        The initial displacement and velocity (just before ``t = 0``: an impulse at
        ``t = 0`` adds to ``v0``).
    force : Force, callable or None
        An :class:`~oscillation.Impulse`, :class:`~oscillation.Pulse`,
        :class:`~oscillation.Step`, :class:`~oscillation.Harmonic`,
        :class:`~oscillation.Sampled`, a sum or multiple of them, or a Python callable
        ``f(t)`` of one float returning a real number (a numpy scalar or a 0-d array
        such as ``np.where(...)`` too). The force classes have exact closed forms; a
        callable is integrated numerically (``solve_ivp``, DOP853, ``rtol=1e-10``),
        the only non-exact path. The integrator sees the callable only where it
        steps: a force that is nonzero only on an interval shorter than its step
        (``lambda t: 100.0 if 5 <= t < 5.01 else 0.0``) can be missed entirely, and
        a jump blurs the steps around it. Give ``breakpoints`` (or ``max_step``) for
        such a callable, or better an exact force: :class:`~oscillation.Pulse`,
        :class:`~oscillation.Step` or, for measured data, :class:`~oscillation.Sampled`.
    max_step : float, keyword-only
        For a callable force only: the largest step of ``solve_ivp`` (no limit by
        default).
    breakpoints : array_like, keyword-only
        For a callable force only: times (``>= 0``) where it jumps or starts a burst;
        the integration restarts at each, so that no step straddles one.

    Returns
    -------
    numpy.ndarray
        ``x(t)`` with the shape of ``t``; a scalar ``t`` gives a 0-d value
        (``numpy.float64``, a ``float``).

    Raises
    ------
    ValueError
        For negative or non-finite ``t``, non-finite ``x0``, ``v0``, or ``t`` beyond
        ``1e300 / rate`` (``rate`` the fastest frequency or decay rate of the system
        and its forces: the phase has no significant digit long before that).
    TypeError
        For a ``t``, ``x0``, ``v0`` or ``force`` of the wrong type, or ``max_step``,
        ``breakpoints`` with a force that is not a callable.

    Examples
    --------
    >>> import numpy as np
    >>> from oscillation import Oscillator, Impulse, Harmonic, Pulse
    >>> system = Oscillator(m=1, r=0, k=4)
    >>> response(system, [0.0, np.pi / 4], x0=1).round(12)
    array([1., 0.])
    >>> float(response(system, np.pi / 4, force=Impulse(2, at=0)))  # sin(2t)
    1.0

    Undamped resonance grows like ``t sin(w t) / (2 m w)``:

    >>> x = response(system, 10.25 * np.pi, force=Harmonic(1, 2))
    >>> bool(np.isclose(x, 10.25 * np.pi / 4))
    True

    A short burst in a callable is found only between breakpoints (the exact
    equivalent is ``Pulse(1, width=0.01, at=5)``):

    >>> burst = lambda s: 100.0 if 5 <= s < 5.01 else 0.0
    >>> float(response(system, 8.0, force=burst))  # the integrator steps over it
    0.0
    >>> x = response(system, 8.0, force=burst, breakpoints=[5, 5.01])
    >>> exact = response(system, 8.0, force=Pulse(1, width=0.01, at=5))
    >>> bool(np.isclose(x, exact, rtol=1e-8))
    True
    """
    return _evaluate(system, t, x0, v0, force, "x", max_step, breakpoints)


def velocity(
    system: Oscillator,
    t: np.typing.ArrayLike,
    x0: Number = 0,
    v0: Number = 0,
    force: Force | Callable[[float], float] | None = None,
    *,
    max_step: Number | None = None,
    breakpoints: np.typing.ArrayLike | None = None,
) -> np.ndarray:
    """The velocity ``x'(t)``: the time derivative of :func:`response`, in closed form.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    t : float or array_like
        Times ``t >= 0``.
    x0, v0 : number
        Initial displacement and velocity.
    force : Force, callable or None
        As in :func:`response`. At the instant of an :class:`~oscillation.Impulse`
        the velocity already includes its jump ``strength/m``.
    max_step : float, keyword-only
        As in :func:`response` (callable forces only).
    breakpoints : array_like, keyword-only
        As in :func:`response` (callable forces only).

    Returns
    -------
    numpy.ndarray
        ``x'(t)`` with the shape of ``t`` (0-d for a scalar ``t``).

    Examples
    --------
    >>> from oscillation import Oscillator, Impulse
    >>> system = Oscillator(m=2, r=0, k=8)
    >>> velocity(system, [0.0], v0=3).round(12)
    array([3.])
    >>> velocity(system, [1.0, 1.0 + 1e-300], force=Impulse(4, at=1))
    array([2., 2.])
    """
    return _evaluate(system, t, x0, v0, force, "v", max_step, breakpoints)


# -- steady state ------------------------------------------------------------------
@dataclass(frozen=True)
class SteadyState:
    """The periodic part ``amplitude * cos(omega t + phase)`` of a harmonically driven response.

    For ``Harmonic(F0, w, kind="cos", phase=phi)``, ``amplitude = F0 |H(i w)|`` (signed
    like ``F0``) and ``phase = arg H(i w) + phi`` (``arg H`` in ``[-pi, 0]``); for
    ``kind="sin"``, since ``sin(w t) = cos(w t - pi/2)``, it is ``arg H(i w) + phi - pi/2``.

    Parameters
    ----------
    amplitude, phase, omega : float
        As above.
    system : Oscillator
        The driven oscillator.
    force : Harmonic
        The driving force.

    Examples
    --------
    >>> from oscillation import Oscillator, Harmonic
    >>> ss = Oscillator(1, 0.25, 4).steady_state(Harmonic(2, 2))
    >>> ss.amplitude, ss.phase, ss.omega
    (4.0, -1.5707963267948966, 2.0)
    >>> float(ss(0.0)).__round__(12)
    0.0
    """

    amplitude: float
    phase: float
    omega: float
    system: Oscillator
    force: Harmonic

    def __call__(self, t: np.typing.ArrayLike) -> np.ndarray:
        """The steady-state displacement at ``t >= 0``.

        Parameters
        ----------
        t : array_like
            Times ``>= 0`` (s).

        Examples
        --------
        >>> from oscillation import Oscillator, Harmonic
        >>> ss = Oscillator(1, 0, 1).steady_state(Harmonic(3, 2))  # -cos(2t)
        >>> ss([0.0]).round(12)
        array([-1.])
        """
        arr, scalar = as_array("t", t)
        _check_horizon(arr.reshape(-1), [self.omega])
        return _finish(self.amplitude * np.cos(self.omega * arr + self.phase), scalar)

    def velocity(self, t: np.typing.ArrayLike) -> np.ndarray:
        """The steady-state velocity at ``t >= 0``.

        Parameters
        ----------
        t : array_like
            Times ``>= 0`` (s).

        Examples
        --------
        >>> from oscillation import Oscillator, Harmonic
        >>> ss = Oscillator(1, 0, 1).steady_state(Harmonic(3, 2))
        >>> ss.velocity([0.0]).round(12) + 0.0
        array([0.])
        """
        arr, scalar = as_array("t", t)
        w = self.omega
        _check_horizon(arr.reshape(-1), [w])
        return _finish(-w * self.amplitude * np.sin(w * arr + self.phase), scalar)

    def transient(self, t: np.typing.ArrayLike, x0: Number = 0, v0: Number = 0) -> np.ndarray:
        """Total response minus the steady state: free motion from the corrected state.

        It is computed as the free motion from ``(x0 - x_ss(0), v0 - x_ss'(0))``,
        which equals ``response(t) - self(t)`` without subtracting the two.

        Parameters
        ----------
        t : array_like
            Times ``>= 0`` (s).
        x0, v0 : number
            The initial displacement and velocity of the whole response.

        Examples
        --------
        >>> from oscillation import Oscillator, Harmonic
        >>> ss = Oscillator(1, 0, 1).steady_state(Harmonic(3, 2))
        >>> ss.transient([0.0], x0=0).round(12)  # cancels x_ss(0) = -1
        array([1.])
        """
        arr, scalar = as_array("t", t)
        xs = float(self(0.0))
        vs = float(self.velocity(0.0))
        x = float(check_number("x0", x0)) - xs
        v = float(check_number("v0", v0)) - vs
        flat = arr.reshape(-1)
        c = _consts(self.system)
        _check_horizon(flat, [_fastest(c)])
        out = _free_x(c, flat, x, v).reshape(arr.shape)
        return _finish(out, scalar)

    def expr(self) -> Any:
        """The steady state as a sympy expression in :data:`oscillation.symbolic.t`.

        It is :func:`oscillation.symbolic.steady_state` of the same system and force:
        exact for exact inputs, with 15-digit floats when an input was a float.

        Examples
        --------
        >>> from fractions import Fraction
        >>> from oscillation import Oscillator, Harmonic
        >>> Oscillator(1, 0, 1).steady_state(Harmonic(3, 2)).expr()
        -cos(2*t)
        >>> ss = Oscillator(1, Fraction(1, 4), 4).steady_state(Harmonic(2, 2))
        >>> ss.expr()  # the paper's 4 cos(2t - pi/2)
        4*sin(2*t)
        """
        from .symbolic import steady_state as symbolic_steady_state

        return symbolic_steady_state(self.system, self.force)


def steady_state(system: Oscillator, force: Harmonic) -> SteadyState:
    """The steady-state (periodic) response to a :class:`~oscillation.Harmonic` force.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    force : Harmonic
        ``F0 cos(w t + phi)`` or ``F0 sin(w t + phi)``.

    Returns
    -------
    SteadyState
        With ``amplitude = F0 |H(i w)|``, ``phase = arg H(i w) + phi`` (minus ``pi/2``
        for a sine), ``omega = w``; callable on ``t``.

    Raises
    ------
    TypeError
        If ``force`` is not a Harmonic.
    ValueError
        For an undamped system driven at its natural frequency: there is no steady
        state (the response grows like ``t sin(w t)``; :func:`response` gives it).

    Examples
    --------
    >>> from oscillation import Oscillator, Harmonic
    >>> ss = steady_state(Oscillator(1, 0.5, 1), Harmonic(1, 1, kind="sin"))
    >>> round(ss.amplitude, 12), round(ss.phase, 12)  # H(i) = -2i: 2 sin(t - pi/2)
    (2.0, -3.14159265359)
    """
    from .frequency import frequency_response

    system = check_system(system)
    force = check_harmonic(force)
    w = float(force.omega)
    mag, phase = frequency_response(system, w)
    if not math.isfinite(mag):
        raise ValueError(
            f"no steady state: the undamped system is driven at its natural frequency "
            f"omega = {force.omega!r}; response() gives the growing t sin(w t) solution"
        )
    phase = float(phase) + float(force.phase) - (0.0 if force.kind == "cos" else math.pi / 2)
    return SteadyState(float(force.amplitude) * float(mag), phase, w, system, force)
