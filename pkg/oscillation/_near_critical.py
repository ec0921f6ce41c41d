"""The warning for a float system within rounding of critical damping (used by ``model``).

Kept apart from :mod:`oscillation.model` so that the model stays short; the warning
class itself, :class:`oscillation.NearCriticalWarning`, is defined there.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ._numbers import exact_float, is_exact

if TYPE_CHECKING:
    from .model import Oscillator

NEAR_CRITICAL = 8 * 2.0**-52
"""``|d| / (4 m k)`` at or below which a float system warns: rounding of ``2*sqrt(m*k)``."""


def warn_near_critical(system: Oscillator) -> None:
    """Warn (:class:`NearCriticalWarning`) for a float system next to critical damping."""
    if all(is_exact(v) for v in (system.m, system.r, system.k)):
        return
    values = system.exact
    if values.sign == 0 or values.r == 0:
        return
    ratio = exact_float(abs(values.discriminant) / (4 * values.m * values.k))
    if ratio > NEAR_CRITICAL:
        return
    import warnings

    from .model import NearCriticalWarning

    case = "overdamped" if values.sign > 0 else "underdamped"
    warnings.warn(
        f"Oscillator(m={system.m!r}, r={system.r!r}, k={system.k!r}) is {case}: "
        f"d = r**2 - 4*m*k = {exact_float(values.discriminant):.3g} for the numbers as "
        f"typed, only {ratio:.2g} of 4*m*k, within float rounding of critical damping. "
        "For critical damping use Oscillator.critically_damped(m, k) or exact numbers "
        "(int, fractions.Fraction, sympy).",
        NearCriticalWarning,
        stacklevel=4,
    )
