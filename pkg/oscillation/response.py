"""Exact closed-form time responses ``x(t)`` and ``x'(t)`` of ``m x'' + r x' + k x = f(t)``.

numpy only. Every force class of :mod:`oscillation.forcing` and every sum and multiple
of them has a closed form here; a Python callable ``f(t)`` is the one non-exact path (integrated
with scipy's ``solve_ivp``, DOP853, ``rtol=1e-10``).

How the numbers are kept:

- The free motion ``X phi0 + V phi1``, the step response ``Psi / m`` and the ramp
  response ``Psi2 / m`` are the stable basis functions of ``_kernel``
  (the case decided by the exact sign of ``d = r^2 - 4 m k`` only).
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

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from ._docs import fill
from ._force_check import check_force, check_harmonic, unknown_term
from ._integrate import check_breakpoints, integrate
from ._kernel import Consts, check_horizon, consts, fastest, free_v, free_x, phi1, psi, psi2
from ._numbers import Number, as_array, check_float, check_number, exact
from .forcing import Force, Harmonic, Impulse, Pulse, Ramp, Sampled, Step
from .model import Oscillator, check_system
from .sampled import piecewise, sampled_pieces

__all__ = ["SteadyState", "response", "steady_state", "velocity"]


# -- validation --------------------------------------------------------------------
def _finish(out: np.ndarray, scalar: bool) -> np.ndarray:
    return out[()] if scalar else out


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
    system: Oscillator, c: Consts, force: Harmonic, t: np.ndarray, want: str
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
            out[far] = amp * np.cos(w * tf + phase) + free_x(c, tf, -xs, -vs)
        else:
            out[far] = -w * amp * np.sin(w * tf + phase) + free_v(c, tf, -xs, -vs)
    return out


# -- assembling the response -------------------------------------------------------
_PulseParts = tuple[float, float, float, tuple[float, float]]


@dataclass
class _Parts:
    """A force's terms sorted by how they act, before anything is evaluated.

    ``kicks``: the free motion that starts at each time (the initial state at 0, the
    velocity jump ``strength/m`` of each impulse); ``jumps`` and ``bends``: at each knot
    of the one piecewise-linear force, the jump of its level (the steps) and of its
    slope (the ramps); ``pulses``: ``(at, width, height/m, state at the pulse's end)``;
    the harmonic and sampled terms as they are.
    """

    kicks: dict[float, list[float]]
    jumps: dict[float, float] = field(default_factory=dict)
    bends: dict[float, float] = field(default_factory=dict)
    pulses: list[_PulseParts] = field(default_factory=list)
    harmonics: list[Harmonic] = field(default_factory=list)
    sampled: list[Sampled] = field(default_factory=list)


def _add_impulse(parts: _Parts, c: Consts, term: Impulse) -> None:
    parts.kicks.setdefault(float(term.at), [0.0, 0.0])[1] += float(term.strength) / c.m


def _add_step(parts: _Parts, c: Consts, term: Step) -> None:
    at = float(term.at)
    parts.jumps[at] = parts.jumps.get(at, 0.0) + float(term.amplitude)


def _add_ramp(parts: _Parts, c: Consts, term: Ramp) -> None:
    at = float(term.at)
    parts.bends[at] = parts.bends.get(at, 0.0) + float(term.slope)


def _add_pulse(parts: _Parts, c: Consts, term: Pulse) -> None:
    at, width = float(term.at), float(term.width)
    h = float(term.strength) / width / c.m
    edge = np.array([width])
    after = (h * float(psi(c, edge)[0]), h * float(phi1(c, edge)[0]))
    parts.pulses.append((at, width, h, after))


def _add_harmonic(parts: _Parts, c: Consts, term: Harmonic) -> None:
    parts.harmonics.append(term)


def _add_sampled(parts: _Parts, c: Consts, term: Sampled) -> None:
    parts.sampled.append(term)


_CONTRIBUTIONS: dict[type[Force], Callable[[_Parts, Consts, Any], None]] = {
    Impulse: _add_impulse,
    Pulse: _add_pulse,
    Step: _add_step,
    Ramp: _add_ramp,
    Harmonic: _add_harmonic,
    Sampled: _add_sampled,
}
"""How each force class enters a response: the numeric layer's one dispatch over them."""


def _collect(c: Consts, x0: float, v0: float, force: Force | None) -> _Parts:
    """The :class:`_Parts` of the initial state and the force; unknown terms raise."""
    parts = _Parts({0.0: [x0, v0]})
    for term in force.terms if force is not None else ():
        add = next((fn for cls, fn in _CONTRIBUTIONS.items() if isinstance(term, cls)), None)
        if add is None:
            raise unknown_term(term)
        add(parts, c, term)
    return parts


def _add_at(
    out: np.ndarray | None, t: np.ndarray, at: float, fn: Callable[[np.ndarray], np.ndarray]
) -> np.ndarray:
    """``out + fn(t - at)`` where ``t >= at`` (``out`` is None before the first term)."""
    if at == 0.0:
        return fn(t) if out is None else out + fn(t)
    if out is None:
        out = np.zeros_like(t)
    idx = t >= at
    if idx.any():
        out[idx] += fn(t[idx] - at)
    return out


def _from_rest(c: Consts, tau: np.ndarray, size: float, slope: float, want: str) -> np.ndarray:
    """The response to ``size + slope tau`` switched on at ``tau = 0``, from rest."""
    level_fn, slope_fn = (psi, psi2) if want == "x" else (phi1, psi)
    if not slope:
        return (size / c.m) * level_fn(c, tau)
    ramp = (slope / c.m) * slope_fn(c, tau)
    return ramp if not size else (size / c.m) * level_fn(c, tau) + ramp


def _levels(
    knots: list[float], jumps: dict[float, float], bends: dict[float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """The level and the slope of the piecewise-linear force at each knot.

    Summed in rational arithmetic on the floats, then rounded once: the level at
    ``T_j`` is the sum of the jumps up to ``T_j`` plus each earlier bend times the time
    since it, so that ``Ramp(1) - Ramp(1, at=2)`` is exactly 2 (slope 0) after ``t = 2``.
    """
    level, slope = [], []
    jump = bend = moment = Fraction(0)  # moment: the sum of bend_i T_i
    for at in knots:
        tj = Fraction(at)
        jump += Fraction(jumps.get(at, 0.0))
        db = Fraction(bends.get(at, 0.0))
        bend += db
        moment += db * tj
        level.append(float(jump + bend * tj - moment))
        slope.append(float(bend))
    return np.array(level), np.array(slope)


def _linear(
    c: Consts, parts: _Parts, t: np.ndarray, want: str, out: np.ndarray | None
) -> np.ndarray | None:
    """``out`` plus the response to the steps and ramps, one piecewise-linear force.

    Carried from knot to knot (:func:`oscillation.sampled.piecewise`): a step or a ramp
    that cancels another leaves free motion, not a difference of two responses.
    """
    knots = sorted(parts.jumps.keys() | parts.bends.keys())
    if len(knots) == 1:  # one knot: its response directly, with no pieces to look up
        (at,) = knots
        size, slope = parts.jumps.get(at, 0.0), parts.bends.get(at, 0.0)
        if size != 0.0 or slope != 0.0:
            out = _add_at(out, t, at, lambda tau: _from_rest(c, tau, size, slope, want))
    elif knots:
        level, slope = _levels(knots, parts.jumps, parts.bends)
        if out is None:
            out = np.zeros_like(t)
        out += piecewise(c, np.array(knots), level, slope, t, want)
    return out


def _pulse(c: Consts, pulse: _PulseParts, t: np.ndarray, want: str, out: np.ndarray) -> None:
    """Add a pulse's response to ``out``: ``height Psi`` while it lasts, then free motion."""
    at, width, height, (xw, vw) = pulse
    if height == 0.0:
        return
    tau = t - at  # the time since the pulse began, exact near the pulse; its end at width
    during = (tau >= 0.0) & (tau < width)
    if during.any():
        out[during] += height * (psi if want == "x" else phi1)(c, tau[during])
    later = tau >= width
    if later.any():
        out[later] += (free_x if want == "x" else free_v)(c, tau[later] - width, xw, vw)


def _closed_form(
    system: Oscillator, t: np.ndarray, x0: float, v0: float, force: Force | None, want: str
) -> np.ndarray:
    """The exact response on ``t``: the free motions, the piecewise-linear force, the rest."""
    c = consts(system)
    parts = _collect(c, x0, v0, force)
    flat = t.reshape(-1)
    check_horizon(flat, [fastest(c)] + [float(h.omega) for h in parts.harmonics])
    free = free_x if want == "x" else free_v
    out: np.ndarray | None = None
    for at, (x, v) in parts.kicks.items():
        if x != 0.0 or v != 0.0:
            out = _add_at(out, flat, at, lambda tau, x=x, v=v: free(c, tau, x, v))
    out = _linear(c, parts, flat, want, out)
    if out is None:
        out = np.zeros_like(flat)
    for term in parts.sampled:
        out += piecewise(c, term.times, *sampled_pieces(term.times, term.values), flat, want)
    for pulse in parts.pulses:
        _pulse(c, pulse, flat, want, out)
    for term in parts.harmonics:
        if float(term.amplitude) != 0.0:
            out += _harmonic(system, c, term, flat, want)
    return out.reshape(t.shape)


def _evaluate(
    system: Any, t: Any, x0: Any, v0: Any, force: Any, want: str, max_step: Any, breakpoints: Any
) -> np.ndarray:
    system = check_system(system)
    arr, scalar = as_array("t", t)
    x0f = check_float("x0", x0)
    v0f = check_float("v0", v0)
    force = check_force(force, allow_callable=True)
    if max_step is not None:
        max_step = float(check_number("max_step", max_step, positive=True))
    points = check_breakpoints(breakpoints)
    if force is not None and not isinstance(force, Force):
        options = {"max_step": max_step, "breakpoints": points}
        out = integrate(system, arr, x0f, v0f, force, want, options)
    else:
        if max_step is not None or breakpoints is not None:
            raise TypeError(
                "max_step and breakpoints are for a callable force only (the force classes "
                f"have exact responses), got force={force!r}"
            )
        out = _closed_form(system, arr, x0f, v0f, force, want)
    return _finish(out, scalar)


@fill()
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
    %(system)s
    %(response_t)s
    %(response_x0_v0)s
    %(response_force)s
    %(callable_keywords)s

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


@fill()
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
    %(system)s
    %(response_t)s
    %(response_x0_v0)s
    force : Force, callable or None
        As in :func:`response`. At the instant of an :class:`~oscillation.Impulse`
        the velocity already includes its jump ``strength/m``.
    %(callable_keywords)s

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
    """The periodic part of a harmonically driven response: the force's wave, delayed.

    For ``Harmonic(F0, w, kind=kind, phase=phi)`` the steady state is
    ``amplitude * cos(w t + phi + phase)`` for ``kind="cos"`` and
    ``amplitude * sin(w t + phi + phase)`` for ``kind="sin"``: the force's own wave,
    scaled by ``|H(i w)|`` and shifted by ``phase = arg H(i w)``, in ``[-pi, 0]``, the lag
    behind the force whatever its kind or phase (the angle of
    :func:`oscillation.symbolic.amplitude_phase` and
    :func:`oscillation.frequency.frequency_response`). ``amplitude = F0 |H(i w)|`` is
    signed like ``F0``.

    Parameters
    ----------
    amplitude, phase, omega : float
        As above.
    system : Oscillator
        The driven oscillator.
    force : Harmonic
        The driving force; its ``kind`` and ``phase`` give the wave and the offset ``phi``.

    Examples
    --------
    >>> from oscillation import Oscillator, Harmonic
    >>> ss = Oscillator(1, 0.25, 4).steady_state(Harmonic(2, 2))
    >>> ss.amplitude, ss.phase, ss.omega, ss.kind
    (4.0, -1.5707963267948966, 2.0, 'cos')
    >>> float(ss(0.0)).__round__(12)
    0.0
    >>> sine = Oscillator(1, 0.25, 4).steady_state(Harmonic(2, 3, kind="sin"))
    >>> round(sine.phase, 6), sine.kind  # arg H(3i) = atan2(-0.75, -5): a sine, delayed
    (-2.992703, 'sin')
    """

    amplitude: float
    phase: float
    omega: float
    system: Oscillator
    force: Harmonic

    @property
    def kind(self) -> str:
        """``"cos"`` or ``"sin"``: the force's wave, which the steady state follows."""
        return self.force.kind

    def _angle(self, arr: np.ndarray) -> np.ndarray:
        """``w t + phi + phase``: the argument of the wave at the times ``arr``."""
        return self.omega * arr + (float(self.force.phase) + self.phase)

    @fill()
    def __call__(self, t: np.typing.ArrayLike) -> np.ndarray:
        """The steady-state displacement at ``t >= 0``.

        Parameters
        ----------
        %(times)s

        Examples
        --------
        >>> from oscillation import Oscillator, Harmonic
        >>> ss = Oscillator(1, 0, 1).steady_state(Harmonic(3, 2))  # -cos(2t)
        >>> ss([0.0]).round(12)
        array([-1.])
        """
        arr, scalar = as_array("t", t)
        check_horizon(arr.reshape(-1), [self.omega])
        wave = np.cos if self.kind == "cos" else np.sin
        return _finish(self.amplitude * wave(self._angle(arr)), scalar)

    @fill()
    def velocity(self, t: np.typing.ArrayLike) -> np.ndarray:
        """The steady-state velocity at ``t >= 0``.

        Parameters
        ----------
        %(times)s

        Examples
        --------
        >>> from oscillation import Oscillator, Harmonic
        >>> ss = Oscillator(1, 0, 1).steady_state(Harmonic(3, 2))
        >>> ss.velocity([0.0]).round(12) + 0.0
        array([0.])
        """
        arr, scalar = as_array("t", t)
        w = self.omega
        check_horizon(arr.reshape(-1), [w])
        angle = self._angle(arr)
        slope = -np.sin(angle) if self.kind == "cos" else np.cos(angle)
        return _finish(w * self.amplitude * slope, scalar)

    @fill()
    def transient(self, t: np.typing.ArrayLike, x0: Number = 0, v0: Number = 0) -> np.ndarray:
        """Total response minus the steady state: free motion from the corrected state.

        It is computed as the free motion from ``(x0 - x_ss(0), v0 - x_ss'(0))``,
        which equals ``response(t) - self(t)`` without subtracting the two.

        Parameters
        ----------
        %(times)s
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
        c = consts(self.system)
        check_horizon(flat, [fastest(c)])
        out = free_x(c, flat, x, v).reshape(arr.shape)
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


@fill()
def steady_state(system: Oscillator, force: Harmonic) -> SteadyState:
    """The steady-state (periodic) response to a :class:`~oscillation.Harmonic` force.

    Parameters
    ----------
    %(system)s
    %(harmonic_force)s

    Returns
    -------
    SteadyState
        With ``amplitude = F0 |H(i w)|``, ``phase = arg H(i w)`` (the lag behind the
        force, in ``[-pi, 0]``, for either kind and any ``phi``), ``omega = w``;
        callable on ``t``.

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
    (2.0, -1.570796326795)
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
    return SteadyState(float(force.amplitude) * float(mag), float(phase), w, system, force)
