"""Superposition: a force as a sum of blows, and the envelope of beats.

The equation of motion is linear, so responses add. :func:`as_blows` replaces a force by
``count`` sharp blows (the midpoint rule of the convolution integral
``x(t) = ∫ h(t − τ) f(τ) dτ``); the response to them tends to the exact one as ``count``
grows. :func:`beat_envelope` is the slowly varying amplitude ``|Z(t)|`` of a
harmonically driven response written as ``x(t) = Re(Z(t) e^{iωt})``. Their pictures and
animations are in :mod:`oscillation.plots` and :mod:`oscillation.animation`.

Examples
--------
>>> import oscillation as osc
>>> train = as_blows(osc.Pulse(2, width=1, at=1), 4)
>>> [(b.strength, b.at) for b in train.terms]
[(0.5, 1.125), (0.5, 1.375), (0.5, 1.625), (0.5, 1.875)]
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ._docs import fill
from ._force_check import check_harmonic
from ._numbers import Number, as_array, check_count, check_number
from .forcing import Force, ForceSum, Harmonic, Impulse
from .model import Oscillator, check_system

__all__ = ["as_blows", "beat_envelope", "beat_period"]


# -- a force as a sum of blows -------------------------------------------------------------
def _check_span(span: Any) -> tuple[float, float]:
    try:
        a, b = (float(check_number("span", v, nonnegative=True)) for v in span)
    except (TypeError, ValueError) as error:
        message = f"span must be (start, stop) with 0 <= start < stop, got {span!r}"
        raise type(error)(message) from None
    if not a < b:
        raise ValueError(f"span must be (start, stop) with 0 <= start < stop, got {span!r}")
    return a, b


def as_blows(force: Force, count: int, *, span: tuple[float, float] | None = None) -> ForceSum:
    """``force`` replaced by ``count`` sharp blows: the midpoint rule of the convolution.

    ``span`` is cut into ``count`` equal intervals of width ``Δτ``; the force on the
    interval around its midpoint ``τ_j`` becomes the blow ``f(τ_j) Δτ δ(t − τ_j)``, the
    impulse it delivers there. Impulses of ``force`` stay what they are. By linearity the
    response to the blows is ``Σ f(τ_j) Δτ h(t − τ_j)``, which tends to the convolution
    ``∫ h(t − τ) f(τ) dτ``, the exact response, as ``count`` grows.

    Parameters
    ----------
    force : Force
        The force: any force class or a sum of them.
    count : int
        The number of blows, ``>= 1``.
    span : (float, float), optional
        The interval ``[start, stop]`` that is cut into blows (default: the interval
        outside which ``force`` vanishes; required for a step or a harmonic force).

    Returns
    -------
    ForceSum
        The blows, :class:`~oscillation.Impulse` terms in time order (the force's own
        impulses after them).

    Examples
    --------
    >>> import oscillation as osc
    >>> half_sine = osc.Sampled([0, 0.5, 1], [0.0, 1.0, 0.0])
    >>> [(b.strength, b.at) for b in as_blows(half_sine, 2).terms]
    [(0.25, 0.25), (0.25, 0.75)]
    >>> as_blows(osc.Step(1), 3)
    Traceback (most recent call last):
    ...
    ValueError: span must be given for a force that lasts for ever, got span=None for \
Step(amplitude=1, at=0)
    """
    if not isinstance(force, Force):
        raise TypeError(f"force must be a Force, got {force!r} ({type(force).__name__})")
    count = check_count("count", count)
    if span is None and force.support is None:
        raise ValueError(
            f"span must be given for a force that lasts for ever, got span=None for {force!r}"
        )
    a, b = force.support if span is None else _check_span(span)
    edges = np.linspace(a, b, count + 1)
    taus = 0.5 * (edges[:-1] + edges[1:])
    strengths = force(taus) * np.diff(edges)
    train = [Impulse(float(s), at=float(tau)) for s, tau in zip(strengths, taus, strict=True)]
    train += force.impulses
    return ForceSum(tuple(train))


# -- beats ---------------------------------------------------------------------------------
def _slow_amplitude(system: Oscillator, force: Harmonic, t: np.ndarray) -> np.ndarray:
    """``Z(t)`` with ``x(t) = Re(Z(t) e^{iωt})`` for the response from rest (complex)."""
    m, r = system.floats[:2]
    w, w0 = float(force.omega), system.natural_frequency
    if not math.isfinite(float(system.frequency_response(w)[0])):  # undamped, at resonance
        phi = float(force.phase) - (math.pi / 2 if force.kind == "sin" else 0.0)
        f0 = float(force.amplitude)  # F0 t sin(w0 t + phi)/(2 m w0) minus a free motion
        secular = f0 * t / (2 * m * w0) * np.exp(1j * (phi - math.pi / 2))
        return secular + 1j * f0 * math.sin(phi) / (2 * m * w0**2)
    steady = system.steady_state(force)
    theta = float(force.phase) - (math.pi / 2 if force.kind == "sin" else 0.0)
    big_x = steady.amplitude * np.exp(1j * (steady.phase + theta))  # x_ss = Re(X e^{iωt})
    a, wd = r / (2 * m), system.damped_frequency
    c = -big_x.real  # the transient starts at -x_ss(0) with velocity -x_ss'(0)
    b = c - 1j * (w * big_x.imag + a * c) / wd
    # X + B e^{zt} as (X + B) + B (e^{zt} - 1): no cancellation while the beat is young
    return (big_x + b) + b * np.expm1((-a + 1j * (wd - w)) * t)


def _check_oscillating(system: Oscillator) -> Oscillator:
    """``system``, checked, if its free motion oscillates (undamped or underdamped)."""
    system = check_system(system)
    if system.damping not in (system.damping.UNDAMPED, system.damping.UNDERDAMPED):
        raise ValueError(
            f"system must be undamped or underdamped (beats need a free oscillation), "
            f"got {system!r}, which is {system.damping}"
        )
    return system


@fill()
def beat_envelope(system: Oscillator, force: Harmonic, t: np.typing.ArrayLike) -> np.ndarray:
    """The envelope ``|Z(t)|`` of the response from rest, ``x(t) = Re(Z(t) e^{iωt})``.

    For ``f = F0 cos(ωt + φ)`` the response from rest is the steady state
    ``Re(X e^{iωt})``, ``X = F0 H(iω) e^{iφ}``, plus a free oscillation
    ``Re(B e^{(−a + iω_d)t})`` (``a = r/2m``), so ``x = Re(Z e^{iωt})`` with the slowly
    varying ``Z(t) = X + B e^{(−a + i(ω_d − ω))t}``: ``|x| <= |Z|``, with equality once
    per half period of the force. Undamped and off resonance this is the beat envelope
    ``2 F0/|k − mω²| |sin((ω0 − ω)t/2)|``; at ``ω = ω0`` the secular ``F0 t/(2mω0)``
    (for ``φ = 0``).

    Parameters
    ----------
    system : Oscillator
        An undamped or underdamped oscillator (its free motion oscillates), at rest at
        ``t = 0``.
    force : Harmonic
        The driving force.
    %(times)s

    Returns
    -------
    ndarray
        ``|Z(t)|`` on ``t`` (m).

    Examples
    --------
    >>> import oscillation as osc
    >>> undamped, f = osc.Oscillator(1, 0, 4), osc.Harmonic(2, 1.8)
    >>> env = beat_envelope(undamped, f, [0.0, 5 * math.pi])  # half a beat period
    >>> env.round(6).tolist(), round(2 * 2 / (4 - 1.8**2), 6)
    ([0.0, 5.263158], 5.263158)
    """
    system = _check_oscillating(system)
    force = check_harmonic(force)
    arr, scalar = as_array("t", t)
    out = np.abs(_slow_amplitude(system, force, arr))
    return out[()] if scalar else out


def beat_period(system: Oscillator, omega: Number) -> float:
    """The period of the beats of the response from rest to a force of frequency ``omega``.

    Undamped, the envelope :func:`beat_envelope` is ``|sin((w0 - w) t / 2)|`` times a
    constant: it repeats every ``2 pi / |w0 - w|``. With damping the free part of the
    response rotates at ``w_d``, so ``Z(t) = X + B e^{(-a + i(w_d - w)) t}`` and
    ``|Z|^2 = |X|^2 + |B|^2 e^{-2at} + 2 |X B| e^{-at} cos((w_d - w) t + phi)``: the
    beats fade as ``e^{-at}``, and what repeats is their phase. The period returned for
    ``r > 0`` is ``2 pi / |w_d - w|``, the exact period of the oscillating term (the
    spacing of the envelope's maxima tends to it as the beats fade); it is not
    ``2 pi / |w0 - w|``.

    Parameters
    ----------
    system : Oscillator
        An undamped or underdamped oscillator.
    omega : number
        The angular frequency of the force (rad/s), positive.

    Returns
    -------
    float
        ``2 pi / |w_d - w|`` (s), ``w_d = w0`` when ``r = 0``; ``inf`` at ``w = w_d``
        (no beats: resonance undamped, a plain decay of the transient damped).

    Raises
    ------
    TypeError
        When ``system`` is not an oscillator or ``omega`` not a real number.
    ValueError
        For ``omega <= 0``, or a critically or overdamped system (no free oscillation).

    Examples
    --------
    >>> import oscillation as osc
    >>> round(beat_period(osc.Oscillator(1, 0, 4), 1.8), 12)  # 2 pi / 0.2 = 10 pi
    31.415926535898
    >>> round(beat_period(osc.Oscillator(1, 0.4, 4), 1.8), 6)  # w_d = sqrt(3.96)
    33.07377
    """
    system = _check_oscillating(system)
    w = float(check_number("omega", omega, positive=True))
    detune = abs(system.damped_frequency - w)
    return 2 * math.pi / detune if detune > 0 else math.inf
