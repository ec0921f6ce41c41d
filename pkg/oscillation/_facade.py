"""The oscillator's methods that delegate to the layers above it: the facade.

:class:`Methods` is the base of :class:`~oscillation.Oscillator`. Each method imports its
function from a numeric, symbolic or python-control module when it is first called and
passes the oscillator on, with the function's own signature (``tests/test_model.py``
compares them). This is the one module that imports from a layer above its own, and only
inside the methods, so that ``import oscillation`` stays light.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ._docs import fill

if TYPE_CHECKING:
    from collections.abc import Callable

    import numpy as np

    from ._numbers import Number
    from .energy import Energy
    from .forcing import Force, Harmonic
    from .model import Oscillator
    from .response import SteadyState
    from .stepinfo import StepInfo

__all__ = ["Methods"]


class Methods:
    """The delegating methods of :class:`~oscillation.Oscillator` (see the module)."""

    __slots__ = ()

    # -- time responses (numpy, response.py) ----------------------------------------
    @fill()
    def response(
        self: Oscillator,
        t: np.typing.ArrayLike,
        x0: Number = 0,
        v0: Number = 0,
        force: Force | Callable[[float], float] | None = None,
        *,
        max_step: Number | None = None,
        breakpoints: np.typing.ArrayLike | None = None,
    ) -> np.ndarray:
        """The displacement ``x(t)`` from ``x(0) = x0``, ``x'(0) = v0`` under ``force``.

        Exact closed forms for free motion, every force class and their sums; a
        Python callable ``force(t)`` is integrated numerically (``solve_ivp``).
        See :func:`oscillation.response.response`.

        Parameters
        ----------
        %(response_t)s
        %(response_x0_v0)s
        %(response_force)s
        %(callable_keywords)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> Oscillator(1, 0, 1).response([0.0, 3.141592653589793], x0=2).round(12)
        array([ 2., -2.])
        """
        from .response import response

        return response(
            self, t, x0=x0, v0=v0, force=force, max_step=max_step, breakpoints=breakpoints
        )

    @fill()
    def velocity(
        self: Oscillator,
        t: np.typing.ArrayLike,
        x0: Number = 0,
        v0: Number = 0,
        force: Force | Callable[[float], float] | None = None,
        *,
        max_step: Number | None = None,
        breakpoints: np.typing.ArrayLike | None = None,
    ) -> np.ndarray:
        """The velocity ``x'(t)``; see :meth:`response` and :func:`oscillation.response.velocity`.

        Parameters
        ----------
        %(response_t)s
        %(response_x0_v0)s
        %(response_force)s
        %(callable_keywords)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> Oscillator(1, 0, 1).velocity([0.0], x0=0, v0=3)
        array([3.])
        """
        from .response import velocity

        return velocity(
            self, t, x0=x0, v0=v0, force=force, max_step=max_step, breakpoints=breakpoints
        )

    @fill()
    def steady_state(self: Oscillator, force: Harmonic) -> SteadyState:
        """The periodic part of the response to a :class:`~oscillation.Harmonic` force.

        See :func:`oscillation.response.steady_state`.

        Parameters
        ----------
        %(harmonic_force)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> from oscillation import Harmonic
        >>> round(Oscillator(1, 0.25, 4).steady_state(Harmonic(2, 2)).amplitude, 12)
        4.0
        """
        from .response import steady_state

        return steady_state(self, force)

    # -- frequency domain (numpy, frequency.py) -------------------------------------
    @fill()
    def frequency_response(
        self: Oscillator, omega: np.typing.ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(|H(i w)|, arg H(i w))`` with the phase in ``[-pi, 0]``.

        See :func:`oscillation.frequency.frequency_response`.

        Parameters
        ----------
        %(omega)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> mag, phase = Oscillator(1, 0, 4).frequency_response([2.0])
        >>> float(phase[0])
        -1.5707963267948966
        """
        from .frequency import frequency_response

        return frequency_response(self, omega)

    @fill()
    def transmissibility(
        self: Oscillator, omega: np.typing.ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(|T(i w)|, arg T(i w))`` of base excitation, ``T = (k + i r w) H(i w)``.

        See :func:`oscillation.frequency.transmissibility`.

        Parameters
        ----------
        %(omega)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> round(float(Oscillator(1, 0, 4).transmissibility(8**0.5)[0]), 12)  # 1 at sqrt(2) w0
        1.0
        """
        from .frequency import transmissibility

        return transmissibility(self, omega)

    @fill()
    def peak_amplitude(self: Oscillator, F0: Number = 1) -> float:
        """The largest steady-state amplitude ``max_w F0 |H(i w)|`` (``inf`` when ``r == 0``).

        See :func:`oscillation.frequency.peak_amplitude`.

        Parameters
        ----------
        %(peak_F0)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> round(Oscillator(1, 0.25, 4).peak_amplitude(2), 6)
        4.007835
        """
        from .frequency import peak_amplitude

        return peak_amplitude(self, F0)

    def half_power_band(self: Oscillator) -> tuple[float, float]:
        """The frequencies where ``|H(i w)|`` is its peak divided by ``sqrt(2)``.

        See :func:`oscillation.frequency.half_power_band`.

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> lo, hi = Oscillator(1, 0.25, 4).half_power_band()
        >>> round(hi - lo, 3)
        0.25
        """
        from .frequency import half_power_band

        return half_power_band(self)

    def half_power_bandwidth(self: Oscillator) -> float:
        """The width ``hi - lo`` of :meth:`half_power_band`, without cancellation.

        See :func:`oscillation.frequency.half_power_bandwidth`; about ``r/m`` for light
        damping.

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> Oscillator(1, 0.25, 4).half_power_bandwidth()
        0.25
        """
        from .frequency import half_power_bandwidth

        return half_power_bandwidth(self)

    # -- step-response specifications and energy (numpy) ------------------------------
    @fill()
    def step_info(
        self: Oscillator,
        amplitude: Number = 1,
        settling: Number = 0.02,
        rise: tuple[Number, Number] = (0.1, 0.9),
    ) -> StepInfo:
        """Rise time, settling time, overshoot, peak... of the step response, exactly.

        python-control's definitions, from the closed-form response (not a grid).
        See :func:`oscillation.stepinfo.step_info`.

        Parameters
        ----------
        %(step_levels)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> info = Oscillator(1, 0.4, 4).step_info()
        >>> round(info.overshoot, 2), round(info.peak_time, 3)  # 100 exp(-0.1 pi / sqrt(0.99))
        (72.92, 1.579)
        """
        from .stepinfo import step_info

        return step_info(self, amplitude=amplitude, settling=settling, rise=rise)

    @fill()
    def energy(
        self: Oscillator,
        t: np.typing.ArrayLike,
        x0: Number = 0,
        v0: Number = 0,
        force: Force | Callable[[float], float] | None = None,
    ) -> Energy:
        """Kinetic, potential and dissipated energy and the work of the force on ``t``.

        See :func:`oscillation.energy.energy`; ``t`` must be sorted and start at 0.

        Parameters
        ----------
        %(energy_t)s
        %(response_x0_v0)s
        %(force)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> e = Oscillator(1, 0.2, 1).energy([0.0, 1.0], x0=2)
        >>> e.initial, bool(abs(e.potential[0] - 2.0) < 1e-15)
        (2.0, True)
        """
        from .energy import energy

        return energy(self, t, x0=x0, v0=v0, force=force)

    # -- symbolic (sympy, symbolic.py) ------------------------------------------------
    @fill()
    def equation(self: Oscillator, force: Any = None) -> Any:
        """The equation of motion ``m x'' + r x' + k x = f(t)`` as a sympy ``Eq``.

        See :func:`oscillation.symbolic.equation`.

        Parameters
        ----------
        %(sympy_force)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> Oscillator(1, 0, 1).equation()
        Eq(x(t) + Derivative(x(t), (t, 2)), 0)
        """
        from .symbolic import equation

        return equation(self, force)

    @fill()
    def solve(self: Oscillator, x0: Any = 0, v0: Any = 0, force: Any = None) -> Any:
        """The exact solution ``Eq(x(t), ...)``; exact for exact inputs.

        See :func:`oscillation.symbolic.solve`.

        Parameters
        ----------
        %(response_x0_v0)s
        %(sympy_force)s

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> Oscillator(1, 0, 1).solve(x0=2)
        Eq(x(t), 2*cos(t))
        """
        from .symbolic import solve

        return solve(self, x0=x0, v0=v0, force=force)

    def transfer_function(self: Oscillator) -> Any:
        """``H(s) = 1/(m s^2 + r s + k)`` as a sympy expression in ``oscillation.s``.

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> Oscillator(1, 3, 1).transfer_function()
        1/(s**2 + 3*s + 1)
        """
        from .symbolic import transfer_function

        return transfer_function(self)

    # -- python-control (lti.py) --------------------------------------------------------
    def to_control(self: Oscillator, form: str = "tf") -> Any:
        """This system in python-control, from force to displacement.

        See :func:`oscillation.lti.to_control`.

        Parameters
        ----------
        form : {"tf", "ss"}
            ``"tf"``: the ``control.TransferFunction`` ``1 / (m s^2 + r s + k)``; ``"ss"``:
            the ``control.StateSpace`` with the states ``(x, v)``.

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> Oscillator(1, 3, 1).to_control().poles().real.round(6)
        array([-2.618034, -0.381966])
        >>> Oscillator(1, 3, 1).to_control("ss").A
        array([[ 0.,  1.],
               [-1., -3.]])
        """
        from .lti import to_control

        return to_control(self, form)

    # -- settling and isolation (numpy, stepinfo.py and frequency.py) -----------------------
    def settling_time(
        self: Oscillator,
        band: Number,
        *,
        x0: Number = 0,
        v0: Number = 0,
        force: Force | None = None,
    ) -> float:
        """The last time ``|x(t) - x_final| >= band``, exactly (``inf`` if never settled).

        See :func:`oscillation.stepinfo.settling_time`.

        Parameters
        ----------
        band : number
            The half-width of the band around the final value (m), positive.
        x0, v0 : number
            The initial displacement (m) and velocity (m/s).
        force : Step or ForceSum of Steps, optional
            The driving force (N); ``None`` for free motion.

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> round(Oscillator(1, 0.4, 4).settling_time(0.02, x0=1), 6)
        19.19164
        """
        from .stepinfo import settling_time

        return settling_time(self, band, x0=x0, v0=v0, force=force)

    def isolation_frequency(self: Oscillator, level: Number) -> float:
        """The frequency above which the transmissibility stays below ``level``, exactly.

        See :func:`oscillation.frequency.isolation_frequency`.

        Parameters
        ----------
        level : number
            The transmissibility to stay below, ``0 < level < 1``.

        Examples
        --------
        >>> from oscillation import Oscillator
        >>> round(Oscillator(1, 0, 4).isolation_frequency(0.25), 12)  # 2 sqrt(1 + 1/0.25)
        4.472135955
        """
        from .frequency import isolation_frequency

        return isolation_frequency(self, level)
