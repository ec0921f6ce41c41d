"""The frequency response ``H(i w)`` in sympy: ``|H|``, ``arg H``, resonance, steady state.

The branches (a peak at ``w > 0`` or at ``w = 0``, undamped resonance) are decided
on exact values, so they are the ones :mod:`oscillation.frequency` takes.
"""

from __future__ import annotations

from typing import Any

import sympy
from sympy import Eq, Integer, cos, sin, sqrt

from .._docs import fill
from .._force_check import check_harmonic
from .._numbers import check_number, is_exact, to_exact_sympy, to_sympy_as_typed
from ..forcing import Harmonic
from ..model import Oscillator, check_system
from ._forces import all_exact
from ._plant import as_result, plant_parameters
from ._symbols import F_0, omega, t


class atan2(sympy.atan2):  # lower case: the printers find it by the name "atan2"
    r"""sympy's ``atan2``, printed in LaTeX as ``\operatorname{atan2}(y, x)``.

    sympy's own prints ``\operatorname{atan}_{2}``, read as "atan, index 2". This one is
    sympy's function in every other way: ``float()``, ``evalf``, ``lambdify`` (numpy's
    ``arctan2``, mpmath's ``atan2``, found by the class name), derivatives, and it equals
    (and cancels against) ``sympy.atan2`` of the same arguments.

    Examples
    --------
    >>> y, x = sympy.symbols("y x", real=True)
    >>> sympy.latex(atan2(y, x))
    '\\operatorname{atan2}\\left(y, x\\right)'
    >>> atan2(y, x) - sympy.atan2(y, x), float(atan2(-1, -5))
    (0, -2.944197)
    """

    __hash__ = sympy.atan2.__hash__  # the class name is the same: so is the hash

    def __eq__(self, other: object) -> bool:
        if type(other) is sympy.atan2:  # sympy's own atan2 of the same arguments
            return self.args == other.args
        return super().__eq__(other)

    def _latex(self, printer: Any) -> str:
        y, x = (printer._print(v) for v in self.args)
        return rf"\operatorname{{atan2}}\left({y}, {x}\right)"


def _resonance_square(mm: Any, rr: Any, kk: Any) -> Any:
    """``w_r^2 = k/m - r^2/(2 m^2)``, or None when it is known not to be positive."""
    square = kk / mm - rr**2 / (2 * mm**2)
    if square.is_positive is False:
        return None
    if square.is_number and square.is_positive is None:  # pragma: no cover - sympy gave up
        raise ValueError(f"cannot decide the sign of 2*m*k - r**2 = {2 * mm * kk - rr**2}")
    return square


@fill()
def magnitude(
    system: Oscillator | None = None,
    *,
    m: Any = None,
    r: Any = None,
    k: Any = None,
    w: Any = omega,
) -> Any:
    """``|H(i w)| = 1 / sqrt((k - m w^2)^2 + r^2 w^2)`` as an expression in :data:`omega`.

    Keyword parameters override the system's (or the general symbols), e.g. a
    symbol ``r`` for the paper's families of curves.

    Parameters
    ----------
    %(symbolic_system)s
    %(symbolic_mrk)s
    %(symbolic_w)s

    Returns
    -------
    sympy.Expr
        ``|H(i w)|`` (floats stay floats).

    Examples
    --------
    >>> magnitude(m=1, r=sympy.Symbol("r", positive=True), k=4)
    1/sqrt(omega**4 + omega**2*r**2 - 8*omega**2 + 16)
    """
    (mm, rr, kk), _ = plant_parameters(system, (m, r, k), exact=False)
    return 1 / sqrt(sympy.expand((kk - mm * w**2) ** 2 + rr**2 * w**2))


@fill()
def phase(
    system: Oscillator | None = None,
    *,
    m: Any = None,
    r: Any = None,
    k: Any = None,
    w: Any = omega,
) -> Any:
    """``arg H(i w) = atan2(-r w, k - m w^2)``, in ``[-pi, 0]``.

    For ``r = 0``, ``H`` is real: the phase is 0 below the natural frequency, ``-pi``
    above it and ``-pi/2`` at it, the limit of ``arg H(i w0)`` as ``r -> 0+`` (as in
    :func:`oscillation.frequency.frequency_response`).

    Parameters
    ----------
    %(symbolic_system)s
    %(symbolic_mrk)s
    %(symbolic_w)s

    Returns
    -------
    sympy.Expr
        ``arg H(i w)``: an ``atan2``, or for ``r = 0`` a ``Piecewise`` in ``w``.

    Examples
    --------
    >>> from sympy import Rational
    >>> phase(m=1, r=sympy.Symbol("r", positive=True), k=4)
    atan2(-omega*r, 4 - omega**2)
    >>> phase(m=1, r=Rational(1, 4), k=4, w=2)
    -pi/2
    >>> phase(m=1, r=0, k=4)
    Piecewise((0, omega**2 < 4), (-pi/2, Eq(omega**2, 4)), (-pi, True))
    >>> phase(m=1, r=0, k=4, w=2)
    -pi/2
    """
    (mm, rr, kk), _ = plant_parameters(system, (m, r, k), exact=False)
    if rr == 0:  # H is real: 0 below the natural frequency, -pi above, -pi/2 at it
        return sympy.Piecewise(
            (0, mm * w**2 < kk), (-sympy.pi / 2, Eq(mm * w**2, kk)), (-sympy.pi, True)
        )
    return atan2(-rr * w, kk - mm * w**2)


@fill()
def amplitude_phase(system: Oscillator, force: Harmonic) -> tuple[Any, Any]:
    """The steady-state amplitude ``F0 |H(i w)|`` and phase ``arg H(i w)`` of a harmonic force.

    Parameters
    ----------
    %(system)s
    force : Harmonic
        The force ``F0 cos(w t)`` (or ``F0 sin(w t)``).

    Returns
    -------
    (sympy.Expr, sympy.Expr)
        The amplitude and the phase; exact for exact inputs, floats otherwise.

    Raises
    ------
    ValueError
        At undamped resonance (``r = 0``, ``w`` the natural frequency): no steady state.

    Examples
    --------
    >>> from sympy import Rational
    >>> from oscillation import Oscillator, Harmonic
    >>> amplitude_phase(Oscillator(1, Rational(1, 4), 4), Harmonic(2, 2))
    (4, -pi/2)
    """
    system = check_system(system)
    force = check_harmonic(force)
    (mm, rr, kk), _ = plant_parameters(system, exact=True)
    amp, w = to_exact_sympy(force.amplitude), to_exact_sympy(force.omega)
    if rr == 0 and kk == mm * w**2:
        raise ValueError(f"no steady state at undamped resonance (omega = {force.omega})")
    amplitude = sympy.radsimp(amp * magnitude(m=mm, r=rr, k=kk, w=w))
    angle = phase(m=mm, r=rr, k=kk, w=w)
    exact_in = all_exact(system, (), force)
    return as_result(amplitude, exact_in), as_result(angle, exact_in)


def steady_state(
    system: Oscillator | None = None,
    force: Harmonic | None = None,
    *,
    kind: str | None = None,
) -> Any:
    """The steady state ``F0 |H(i w)| cos(w t + phi + arg H(i w))`` (``sin`` for a sine force).

    ``arg H(i w)``, in ``[-pi, 0]``, is the lag behind the force, as
    ``SteadyState.phase`` (:class:`oscillation.response.SteadyState`); the wave is the
    force's own.

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without it (and without a force), the general formula in
        ``F_0, m, r, k, omega``.
    force : Harmonic or None
        The harmonic force (required with a system).
    kind : {"cos", "sin"} or None, keyword-only
        The wave of the general formula: ``F_0 cos(omega t)`` (the default) or
        ``F_0 sin(omega t)``. With a force, its own kind is used (a different one given
        here is an error).

    Returns
    -------
    sympy.Expr
        The steady state as an expression of :data:`t`.

    Raises
    ------
    ValueError
        For a ``kind`` other than "cos" and "sin", or one that is not the force's.

    Examples
    --------
    >>> from sympy import Rational
    >>> from oscillation import Oscillator, Harmonic
    >>> steady_state(Oscillator(1, Rational(1, 4), 4), Harmonic(2, 2))  # 4 cos(2t - pi/2)
    4*sin(2*t)
    >>> steady_state()
    F_0*cos(omega*t + atan2(-omega*r, k - m*omega**2))/sqrt(k**2 - 2*k*m*omega**2
        + m**2*omega**4 + omega**2*r**2)
    >>> steady_state(kind="sin")  # the general formula for F_0 sin(omega t)
    F_0*sin(omega*t + atan2(-omega*r, k - m*omega**2))/sqrt(k**2 - 2*k*m*omega**2
        + m**2*omega**4 + omega**2*r**2)
    """
    if kind is not None and kind not in ("cos", "sin"):
        raise ValueError(f"kind must be 'cos' or 'sin', got {kind!r}")
    if system is None and force is None:
        return F_0 * magnitude() * (cos if kind != "sin" else sin)(omega * t + phase())
    force = check_harmonic(force)
    if kind is not None and kind != force.kind:
        raise ValueError(f"kind must be the force's kind {force.kind!r}, got {kind!r}")
    amplitude, angle = amplitude_phase(system, force)
    w = to_sympy_as_typed(force.omega)
    wave = cos if force.kind == "cos" else sin
    shift = 0 if force.phase == 0 else to_sympy_as_typed(force.phase)  # the force's phase
    if shift != 0 and not all_exact(system, (), force):  # floats give floats
        shift = sympy.Float(float(shift))
    return amplitude * wave(w * t + angle + shift)


@fill()
def resonance_frequency(
    system: Oscillator | None = None, *, m: Any = None, r: Any = None, k: Any = None
) -> Any:
    """``sqrt(k/m - r^2/(2 m^2))``, where ``|H(i w)|`` peaks; ``None`` if ``r^2 >= 2 m k``.

    The case is decided on exact values (a float by its shortest decimal form), so it
    is the one :attr:`oscillation.Oscillator.resonance_frequency` takes, also on the
    boundary ``r^2 = 2 m k``.

    Parameters
    ----------
    %(symbolic_system)s
    %(symbolic_mrk)s

    Returns
    -------
    sympy.Expr or None
        The resonance frequency (exact for exact inputs, a float otherwise), or
        ``None`` when ``r^2 >= 2 m k`` (then ``|H(i w)|`` is largest at ``w = 0``).

    Examples
    --------
    >>> resonance_frequency()
    sqrt(k/m - r**2/(2*m**2))
    >>> resonance_frequency(m=1, r=0, k=4)
    2
    >>> resonance_frequency(m=1, r=3, k=4) is None
    True
    >>> resonance_frequency(m=1, r=0.25, k=4)
    1.99217218131365
    """
    (mm, rr, kk), exact_in = plant_parameters(system, (m, r, k), exact=True)
    square = _resonance_square(mm, rr, kk)
    if square is None:
        return None
    return as_result(sqrt(square), exact_in)


@fill()
def peak_amplitude(
    system: Oscillator | None = None,
    F0: Any = F_0,
    *,
    m: Any = None,
    r: Any = None,
    k: Any = None,
) -> Any:
    """The largest steady-state amplitude over ``w``: ``2 m |F0| / (r sqrt(4 m k - r^2))``.

    That is ``|F0| |H|`` at :func:`resonance_frequency`; when ``r^2 >= 2 m k`` the
    peak is at ``w = 0`` and is ``|F0| / k``. It is ``oo`` when ``r = 0`` (and
    ``F0 != 0``), and 0 when ``F0 = 0``, as in :func:`oscillation.frequency.peak_amplitude`.

    Parameters
    ----------
    %(symbolic_system)s
    F0 : number or sympy expression
        The force amplitude (its sign does not matter); default the symbol :data:`F_0`.
    %(symbolic_mrk)s

    Returns
    -------
    sympy.Expr
        The peak amplitude: exact for exact inputs, a float otherwise.

    Examples
    --------
    >>> from sympy import Rational
    >>> peak_amplitude()
    2*F_0*m/(r*sqrt(4*k*m - r**2))
    >>> peak_amplitude(m=1, r=Rational(1, 4), k=4, F0=2)
    64*sqrt(255)/255
    >>> peak_amplitude(m=1, r=Rational(1, 4), k=4, F0=-2)
    64*sqrt(255)/255
    >>> peak_amplitude(m=1, r=0, k=4, F0=2), peak_amplitude(m=1, r=0, k=4, F0=0)
    (oo, 0)
    """
    (mm, rr, kk), exact_in = plant_parameters(system, (m, r, k), exact=True)
    if not isinstance(F0, sympy.Basic):
        check_number("F0", F0)
    exact_in = exact_in and is_exact(F0)
    size = abs(to_exact_sympy(F0))
    if size.is_zero:
        return Integer(0)
    if rr == 0:
        return (
            sympy.oo if size.is_positive else sympy.Piecewise((0, Eq(size, 0)), (sympy.oo, True))
        )
    if _resonance_square(mm, rr, kk) is None:
        return as_result(size / kk, exact_in)
    peak = 2 * mm * size / (rr * sqrt(4 * mm * kk - rr**2))
    return as_result(sympy.radsimp(peak) if peak.is_number else peak, exact_in)
