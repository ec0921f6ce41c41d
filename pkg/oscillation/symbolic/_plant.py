"""Shared pieces of the symbolic layer: parameters, result form, and the plant.

The plant ``1/(m s^2 + r s + k)`` is inverted through one closed form per damping
case (:class:`Plant`); responses to forces switched on at ``a > 0`` are shifted
with ``Heaviside(t - a)`` (:func:`shifted_by`).
"""

from __future__ import annotations

from typing import Any

import sympy
from sympy import Float, Heaviside, Symbol, cos, cosh, exp, sin, sinh, sqrt

from .._numbers import is_exact, to_exact_sympy, to_sympy_as_typed
from ..model import Damping, Oscillator, check_system
from ._symbols import k, m, r, t

TAU = Symbol("tau", real=True)
"""The time since a force was switched on, in the shapes that :func:`shifted_by` moves."""


def plant_parameters(
    system: Oscillator | None,
    overrides: tuple[Any, Any, Any] = (None, None, None),
    *,
    exact: bool,
) -> tuple[tuple[Any, Any, Any], bool]:
    """``(m, r, k)`` as sympy values, and whether every number among them was exact.

    The system's parameters (the symbols :data:`m`, :data:`r`, :data:`k` without a
    system), each replaced by its override unless that is None. With ``exact`` every
    number goes through :func:`~oscillation._numbers.to_exact_sympy` (a float by its
    shortest decimal form, as in :class:`~oscillation.Oscillator`, so a branch decided
    here is the one the numeric layer takes); without it numbers keep their kind, for
    display. Symbols and expressions are kept.
    """
    convert = to_exact_sympy if exact else to_sympy_as_typed
    if system is None:
        base, exact_in = (m, r, k), True
    else:
        system = check_system(system)
        values = system.exact if exact else system
        base = tuple(convert(v) for v in (values.m, values.r, values.k))
        exact_in = all(is_exact(v) for v in (system.m, system.r, system.k))
    chosen = []
    for value, override in zip(base, overrides, strict=True):
        if override is None:
            chosen.append(value)
        elif isinstance(override, sympy.Basic) and not exact:
            chosen.append(override)
        else:
            chosen.append(convert(override))
            exact_in = exact_in and is_exact(override)
    return (chosen[0], chosen[1], chosen[2]), exact_in


def as_result(value: Any, exact_in: bool) -> Any:
    """``value``, or with every number a 15-digit Float when an input was a float.

    "Floats give floats": integer powers stay integers.
    """
    if exact_in or not isinstance(value, sympy.Basic):
        return value
    return sympy.nfloat(value, n=15)


def has_float(expr: Any) -> bool:
    return isinstance(expr, sympy.Basic) and expr.has(Float)


def tidied(c: Any) -> Any:
    """A coefficient in a plain form: radicals out of denominators, then expanded."""
    if c.is_Rational or not c.has(sympy.Pow):
        return c
    return sympy.expand(sympy.radsimp(c))


# -- the plant 1/(m s^2 + r s + k) ---------------------------------------------------
class Plant:
    """Inverse transforms of ``(a1 s + a0) / (m s^2 + r s + k)``, one closed form per case."""

    def __init__(
        self, mm: Any, rr: Any, kk: Any, damping: Damping, *, hyperbolic: bool = False
    ) -> None:
        self.m, self.r, self.k, self.damping = mm, rr, kk, damping
        self.hyperbolic = hyperbolic and damping is Damping.OVERDAMPED
        disc = rr**2 - 4 * mm * kk
        self.alpha = rr / (2 * mm)
        if damping is Damping.UNDAMPED:
            self.w0 = sqrt(kk / mm)
        elif damping is Damping.UNDERDAMPED:
            self.beta = sqrt(-disc) / (2 * mm)
        elif damping is Damping.OVERDAMPED:
            self.gamma = gamma = sqrt(disc) / (2 * mm)
            self.s1, self.s2 = -self.alpha + gamma, -self.alpha - gamma

    def inverse(self, a1: Any, a0: Any, tau: Any) -> Any:
        """``L^{-1}[(a1 s + a0)/(m s^2 + r s + k)]`` at time ``tau``."""
        mm = self.m
        if self.damping is Damping.UNDAMPED:
            w0 = self.w0
            return tidied(a1 / mm) * cos(w0 * tau) + tidied(a0 / (mm * w0)) * sin(w0 * tau)
        if self.damping is Damping.UNDERDAMPED:
            decay = exp(-self.alpha * tau)
            c1 = tidied(a1 / mm)
            c2 = tidied((a0 - a1 * self.alpha) / (mm * self.beta))
            return c1 * decay * cos(self.beta * tau) + c2 * decay * sin(self.beta * tau)
        if self.damping is Damping.CRITICAL:
            decay = exp(-self.alpha * tau)
            return tidied(a1 / mm) * decay + tidied((a0 - a1 * self.alpha) / mm) * tau * decay
        if self.hyperbolic:  # e^{-a t} (A cosh(g t) + B sinh(g t)/g): no cancellation
            decay, gamma = exp(-self.alpha * tau), self.gamma
            c1 = tidied(a1 / mm)
            c2 = tidied((a0 - a1 * self.alpha) / (mm * gamma))
            return c1 * decay * cosh(gamma * tau) + c2 * decay * sinh(gamma * tau)
        s1, s2 = self.s1, self.s2
        c1 = tidied((a1 * s1 + a0) / (mm * (s1 - s2)))
        c2 = tidied(-(a1 * s2 + a0) / (mm * (s1 - s2)))
        return c1 * exp(s1 * tau) + c2 * exp(s2 * tau)

    def free(self, x0: Any, v0: Any, tau: Any) -> Any:
        """The free motion from ``x(0) = x0``, ``x'(0) = v0``."""
        return self.inverse(self.m * x0, self.m * v0 + self.r * x0, tau)

    def step(self, tau: Any, height: Any = 1) -> Any:
        """The response to ``height * u(t)`` (a step at 0) from rest."""
        c = height / self.k
        return c - self.inverse(c * self.m, c * self.r, tau)

    def harmonic(self, amplitude: Any, w: Any, kind: str) -> Any:
        """The response to ``amplitude * cos(w t)`` (or sin) from rest."""
        mm, rr, kk = self.m, self.r, self.k
        delta = kk - mm * w**2
        denom = delta**2 + (rr * w) ** 2
        if denom == 0:  # undamped resonance: the t sin(w t) growth
            if kind == "cos":
                forced = tidied(amplitude / (2 * mm * w)) * t * sin(w * t)
            else:
                c = tidied(amplitude / (2 * mm * w**2))
                forced = c * sin(w * t) - tidied(c * w) * t * cos(w * t)
            return forced
        if kind == "cos":
            cc, cs = amplitude * delta / denom, amplitude * rr * w / denom
        else:
            cc, cs = -amplitude * rr * w / denom, amplitude * delta / denom
        cc, cs = tidied(cc), tidied(cs)
        steady = cc * cos(w * t) + cs * sin(w * t)
        return steady + self.free(-cc, -cs * w, t)


def shifted_by(expr_of_tau: Any, tau: Symbol, at: Any) -> Any:
    """``expr(t - at) u(t - at)``; for ``at = 0`` just ``expr(t)`` (t >= 0)."""
    if at == 0:
        return expr_of_tau.subs(tau, t)
    return Heaviside(t - at) * expr_of_tau.subs(tau, t - at)


NEAR_CRITICAL = sympy.Rational(1, 100)
"""``d / r^2`` below which a float overdamped system is solved in the hyperbolic form.

There ``g / a < 1/10``: the two exponentials' coefficients, about ``a / (2 g)`` times
the initial state, would cancel in 15-digit floats.
"""


def make_plant(system: Oscillator) -> Plant:
    system = check_system(system)
    (mm, rr, kk), exact_in = plant_parameters(system, exact=True)
    values = system.exact
    hyperbolic = (
        not exact_in
        and system.damping is Damping.OVERDAMPED
        and values.discriminant < NEAR_CRITICAL * values.r**2
    )
    return Plant(mm, rr, kk, system.damping, hyperbolic=hyperbolic)


def pulse_response(plant: Plant, at: Any, width: Any, strength: Any) -> Any:
    """The response from rest to :func:`pulse_expression`: two shifted step responses."""
    shape = plant.step(TAU, strength / width)
    return shifted_by(shape, TAU, at) - shifted_by(shape, TAU, at + width)
