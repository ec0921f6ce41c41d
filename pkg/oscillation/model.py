"""The mass-spring-dashpot oscillator ``m x'' + r x' + k x = f(t)`` and its derived numbers.

The heavy work lives in other modules (``response``, ``frequency``, ``symbolic``,
``lti``); the methods here only delegate to them, importing each on first use, so
that ``import oscillation`` stays light.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any

from ._numbers import Number, check_number, exact, is_exact, is_sympy, sign, to_sympy

if TYPE_CHECKING:
    import numpy as np

    from .forcing import Force, Harmonic
    from .response import SteadyState

__all__ = ["Damping", "Oscillator"]


class Damping(enum.Enum):
    """The four cases of the free motion, decided by ``r == 0`` and the sign of ``d = r^2 - 4mk``.

    Examples
    --------
    >>> Damping.CRITICAL.value
    'critically damped'
    """

    UNDAMPED = "undamped"
    UNDERDAMPED = "underdamped"
    CRITICAL = "critically damped"
    OVERDAMPED = "overdamped"

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class ExactValues:
    """The exact numbers of an :class:`Oscillator` (its ``exact`` attribute).

    ``m, r, k`` are Fractions, or exact sympy numbers when an input was a sympy
    number; a float is read by its shortest decimal form (``0.1`` is ``1/10``).

    Examples
    --------
    >>> values = Oscillator(1, 0.2, 0.01).exact
    >>> values.r, values.discriminant, values.sign
    (Fraction(1, 5), Fraction(0, 1), 0)
    >>> values.margin  # 2 m k - r^2
    Fraction(-1, 50)
    """

    m: Any
    r: Any
    k: Any

    @cached_property
    def discriminant(self) -> Any:
        """``d = r^2 - 4 m k``, exact."""
        return self.r**2 - 4 * self.m * self.k

    @cached_property
    def margin(self) -> Any:
        """``2 m k - r^2``, exact: positive exactly when ``|H(i w)|`` has a peak at ``w > 0``."""
        return 2 * self.m * self.k - self.r**2

    @cached_property
    def sign(self) -> int:
        """The exact sign (-1, 0 or 1) of :attr:`discriminant`."""
        return sign(self.discriminant)


@dataclass(frozen=True)
class Oscillator:
    """A body of mass ``m`` on a spring of constant ``k`` with a dashpot of constant ``r``.

    Parameters
    ----------
    m : number
        Mass (kg), ``m > 0``.
    r : number
        Damping constant (N s/m), ``r >= 0``.
    k : number
        Spring constant (N/m), ``k > 0``.

    Notes
    -----
    Each parameter may be an int, float, ``fractions.Fraction``, numpy scalar or sympy
    number; exact inputs keep :attr:`discriminant` and :meth:`solve` exact. A float is
    read by its shortest decimal form (``0.1`` is ``1/10``).

    **Internal interface.** For the package's own layers (numeric core, frequency
    response, symbolic layer, plots); students use the public properties. Both are
    computed once and cached:

    ``system.floats``
        ``(m, r, k)`` as Python floats.
    ``system.exact``
        An :class:`ExactValues`: ``m, r, k`` exact (Fractions, or sympy numbers when
        an input was one; a float by its shortest decimal form), ``discriminant``
        (``r^2 - 4 m k``), ``margin`` (``2 m k - r^2``, positive exactly when
        ``|H(i w)|`` peaks at some ``w > 0``) and ``sign`` (the exact sign of the
        discriminant).

    Examples
    --------
    >>> from fractions import Fraction
    >>> Oscillator(1, 2, 1).damping
    <Damping.CRITICAL: 'critically damped'>
    >>> Oscillator(1, Fraction(1, 5), 1).discriminant
    Fraction(-99, 25)
    >>> Oscillator(m=1, r=4, k=1).damping
    <Damping.OVERDAMPED: 'overdamped'>
    >>> Oscillator(1, -1, 1)
    Traceback (most recent call last):
    ...
    ValueError: r must be non-negative, got -1
    """

    m: Number
    r: Number
    k: Number

    def __post_init__(self) -> None:
        check_number("m", self.m, positive=True)
        check_number("r", self.r, nonnegative=True)
        check_number("k", self.k, positive=True)

    # -- the internal interface: exact and float numbers -----------------------------
    @cached_property
    def exact(self) -> ExactValues:
        """The exact numbers of this system (internal interface; see the class docstring)."""
        values = tuple(exact(v) for v in (self.m, self.r, self.k))
        if any(is_sympy(v) for v in values):
            values = tuple(to_sympy(v) for v in values)
        return ExactValues(*values)

    @cached_property
    def floats(self) -> tuple[float, float, float]:
        """``(m, r, k)`` as Python floats (internal interface; see the class docstring)."""
        return float(self.m), float(self.r), float(self.k)

    @property
    def discriminant(self) -> Any:
        """``d = r^2 - 4 m k``: exact for exact inputs, a float if any input is a float.

        Computed exactly in every case (a float is taken at its shortest decimal form,
        the number typed: ``0.1`` is ``1/10``), so its sign, and hence :attr:`damping`,
        involves no rounding and no tolerance.

        Examples
        --------
        >>> Oscillator(1, 4, 1).discriminant
        12
        >>> Oscillator(1, 0.25, 4).discriminant
        -15.9375
        """
        if all(is_exact(v) for v in (self.m, self.r, self.k)):
            if all(isinstance(v, int) for v in (self.m, self.r, self.k)):
                return int(self.exact.discriminant)
            return self.exact.discriminant
        return float(self.exact.discriminant)

    @property
    def damping(self) -> Damping:
        """The damping case: undamped when ``r == 0``, else by the sign of the discriminant.

        Examples
        --------
        >>> Oscillator(1, 0, 1).damping, Oscillator(1, 7, 1).damping
        (<Damping.UNDAMPED: 'undamped'>, <Damping.OVERDAMPED: 'overdamped'>)
        """
        if self.exact.r == 0:
            return Damping.UNDAMPED
        return {1: Damping.OVERDAMPED, 0: Damping.CRITICAL, -1: Damping.UNDERDAMPED}[
            self.exact.sign
        ]

    # -- derived numbers (floats) --------------------------------------------------
    @property
    def natural_frequency(self) -> float:
        """``sqrt(k/m)`` (rad/s), the undamped angular frequency.

        Examples
        --------
        >>> Oscillator(1, 0.25, 4).natural_frequency
        2.0
        """
        m, _, k = self.floats
        return math.sqrt(k / m)

    @property
    def damping_ratio(self) -> float:
        """``zeta = r / (2 sqrt(m k))``: 0 undamped, 1 critical.

        Examples
        --------
        >>> Oscillator(1, 2, 1).damping_ratio
        1.0
        """
        m, r, k = self.floats
        return r / (2.0 * math.sqrt(m) * math.sqrt(k))

    @property
    def decay_rate(self) -> float:
        """``a = r / (2 m)`` (1/s): the free motion decays like ``exp(-a t)``.

        Examples
        --------
        >>> Oscillator(1, 0.2, 1).decay_rate
        0.1
        """
        m, r, _ = self.floats
        return r / (2.0 * m)

    @property
    def damped_frequency(self) -> float:
        """``sqrt(k/m - r^2/(4 m^2))`` when ``d < 0``, else ``0.0``.

        Computed as ``sqrt(-d) / (2 m)`` from the exact discriminant, so it keeps its
        digits next to critical damping.

        Examples
        --------
        >>> from fractions import Fraction
        >>> round(Oscillator(1, Fraction(1, 5), 1).damped_frequency, 12)  # 3 sqrt(11)/10
        0.994987437107
        """
        if self.exact.sign >= 0:
            return 0.0
        return math.sqrt(float(-self.exact.discriminant)) / (2.0 * self.floats[0])

    @property
    def resonance_frequency(self) -> float | None:
        """``sqrt(k/m - r^2/(2 m^2))``, where ``|H(iw)|`` peaks; ``None`` when ``r^2 >= 2 m k``.

        Examples
        --------
        >>> Oscillator(1, 0, 4).resonance_frequency
        2.0
        >>> Oscillator(1, 3, 4).resonance_frequency is None
        True
        """
        margin = self.exact.margin
        if not margin > 0:
            return None
        return math.sqrt(float(margin) / 2.0) / self.floats[0]

    @property
    def quality_factor(self) -> float:
        """``Q = sqrt(m k) / r`` (``inf`` when ``r == 0``).

        Examples
        --------
        >>> Oscillator(1, 0.25, 4).quality_factor
        8.0
        """
        m, r, k = self.floats
        return math.inf if r == 0 else math.sqrt(m * k) / r

    # -- time responses (numpy, response.py) ----------------------------------------
    def response(
        self,
        t: np.typing.ArrayLike,
        x0: Number = 0,
        v0: Number = 0,
        force: Force | Any | None = None,
        **options: Any,
    ) -> np.ndarray:
        """The displacement ``x(t)`` from ``x(0) = x0``, ``x'(0) = v0`` under ``force``.

        Exact closed forms for free motion, every force class and their sums; a
        Python callable ``force(t)`` is integrated numerically (``solve_ivp``).
        See :func:`oscillation.response.response`.

        Parameters
        ----------
        t : array_like
            Times ``>= 0`` (s); a scalar gives a scalar.
        x0, v0 : number
            The initial displacement (m) and velocity (m/s).
        force : Force, optional
            The driving force (N): a force class, a sum of them, or a Python callable ``f(t)``.
        **options
            ``max_step`` and ``breakpoints`` for a callable force, as in
            :func:`oscillation.response.response`.

        Examples
        --------
        >>> Oscillator(1, 0, 1).response([0.0, 3.141592653589793], x0=2).round(12)
        array([ 2., -2.])
        """
        from .response import response

        return response(self, t, x0=x0, v0=v0, force=force, **options)

    def velocity(
        self,
        t: np.typing.ArrayLike,
        x0: Number = 0,
        v0: Number = 0,
        force: Force | Any | None = None,
        **options: Any,
    ) -> np.ndarray:
        """The velocity ``x'(t)``; see :meth:`response` and :func:`oscillation.response.velocity`.

        Parameters
        ----------
        t : array_like
            Times ``>= 0`` (s); a scalar gives a scalar.
        x0, v0 : number
            The initial displacement (m) and velocity (m/s).
        force : Force, optional
            The driving force (N), as in :meth:`response`.
        **options
            ``max_step`` and ``breakpoints`` for a callable force, as in :meth:`response`.

        Examples
        --------
        >>> Oscillator(1, 0, 1).velocity([0.0], x0=0, v0=3)
        array([3.])
        """
        from .response import velocity

        return velocity(self, t, x0=x0, v0=v0, force=force, **options)

    def steady_state(self, force: Harmonic) -> SteadyState:
        """The periodic part of the response to a :class:`~oscillation.Harmonic` force.

        See :func:`oscillation.response.steady_state`.

        Parameters
        ----------
        force : Harmonic
            The periodic force.

        Examples
        --------
        >>> from oscillation import Harmonic
        >>> round(Oscillator(1, 0.25, 4).steady_state(Harmonic(2, 2)).amplitude, 12)
        4.0
        """
        from .response import steady_state

        return steady_state(self, force)

    # -- frequency domain (numpy, frequency.py) -------------------------------------
    def frequency_response(self, omega: np.typing.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """``(|H(i w)|, arg H(i w))`` with the phase in ``[-pi, 0]``.

        See :func:`oscillation.frequency.frequency_response`.

        Parameters
        ----------
        omega : array_like
            Angular frequencies ``>= 0`` (rad/s).

        Examples
        --------
        >>> mag, phase = Oscillator(1, 0, 4).frequency_response([2.0])
        >>> float(phase[0])
        -1.5707963267948966
        """
        from .frequency import frequency_response

        return frequency_response(self, omega)

    def peak_amplitude(self, F0: Number = 1) -> float:
        """The largest steady-state amplitude ``max_w F0 |H(i w)|`` (``inf`` when ``r == 0``).

        See :func:`oscillation.frequency.peak_amplitude`.

        Parameters
        ----------
        F0 : number
            The force amplitude (N).

        Examples
        --------
        >>> round(Oscillator(1, 0.25, 4).peak_amplitude(2), 6)
        4.007835
        """
        from .frequency import peak_amplitude

        return peak_amplitude(self, F0)

    def half_power_band(self) -> tuple[float, float]:
        """The frequencies where ``|H(i w)|`` is its peak divided by ``sqrt(2)``.

        See :func:`oscillation.frequency.half_power_band`.

        Examples
        --------
        >>> lo, hi = Oscillator(1, 0.25, 4).half_power_band()
        >>> round(hi - lo, 3)
        0.25
        """
        from .frequency import half_power_band

        return half_power_band(self)

    # -- symbolic (sympy, symbolic.py) ------------------------------------------------
    def equation(self, force: Force | Any | None = None) -> Any:
        """The equation of motion ``m x'' + r x' + k x = f(t)`` as a sympy ``Eq``.

        See :func:`oscillation.symbolic.equation`.

        Parameters
        ----------
        force : Force, optional
            The driving force (N): a force class, a sum of them, or a sympy expression in ``t``.

        Examples
        --------
        >>> Oscillator(1, 0, 1).equation()
        Eq(x(t) + Derivative(x(t), (t, 2)), 0)
        """
        from .symbolic import equation

        return equation(self, force)

    def solve(self, x0: Number = 0, v0: Number = 0, force: Force | Any | None = None) -> Any:
        """The exact solution ``Eq(x(t), ...)``; exact for exact inputs.

        See :func:`oscillation.symbolic.solve`.

        Parameters
        ----------
        x0, v0 : number
            The initial displacement (m) and velocity (m/s).
        force : Force, optional
            The driving force (N): a force class, a sum of them, or a sympy expression in ``t``.

        Examples
        --------
        >>> Oscillator(1, 0, 1).solve(x0=2)
        Eq(x(t), 2*cos(t))
        """
        from .symbolic import solve

        return solve(self, x0=x0, v0=v0, force=force)

    def transfer_function(self) -> Any:
        """``H(s) = 1/(m s^2 + r s + k)`` as a sympy expression in ``oscillation.s``.

        Examples
        --------
        >>> Oscillator(1, 3, 1).transfer_function()
        1/(s**2 + 3*s + 1)
        """
        from .symbolic import transfer_function

        return transfer_function(self)

    # -- python-control (lti.py) --------------------------------------------------------
    def to_control(self) -> Any:
        """This system as a ``control.TransferFunction`` from force to displacement.

        Examples
        --------
        >>> Oscillator(1, 3, 1).to_control().poles().real.round(6)
        array([-2.618034, -0.381966])
        """
        from .lti import to_control

        return to_control(self)


def check_system(system: Any) -> Oscillator:
    """``system`` itself if it is an :class:`Oscillator`, else a TypeError naming ``system``.

    Examples
    --------
    >>> check_system((1, 2, 3))
    Traceback (most recent call last):
    ...
    TypeError: system must be an Oscillator, got (1, 2, 3) (tuple)
    """
    if not isinstance(system, Oscillator):
        raise TypeError(f"system must be an Oscillator, got {system!r} ({type(system).__name__})")
    return system
