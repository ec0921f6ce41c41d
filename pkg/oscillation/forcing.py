"""Driving forces ``f(t)``: plain frozen dataclasses; ``+``, ``-`` and ``*`` make new ones.

The numeric and symbolic layers read these fields; the classes know nothing of sympy
and use numpy only to evaluate themselves on an array (:meth:`Force.__call__`) and, for
:class:`Sampled`, to hold the samples. Force algebra is exact: ``c * f`` multiplies the
size of each term (``3 * Step(2, at=1) == Step(6, at=1)``; ints, Fractions and sympy
numbers stay exact), ``-f`` is ``(-1) * f`` and ``f - g`` is ``f + (-1) * g``.

Every layer checks a force with ``_force_check.check_force`` and then handles each
term in one dispatch over the classes of :data:`ELEMENTARY` (a ``match`` statement or a
dict from class to function), whose default raises ``_force_check.unknown_term``; a new
force class is a new case in each layer. As text (``str``), each force is its formula.
"""

from __future__ import annotations

import dataclasses
from dataclasses import KW_ONLY, dataclass
from typing import TYPE_CHECKING, ClassVar

from ._docs import fill
from ._numbers import (
    Number,
    as_array,
    as_typed,
    check_number,
    check_series,
    exact,
    fmt,
    is_real_number,
    shifted,
)

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "Force",
    "ForceSum",
    "Harmonic",
    "Impulse",
    "Pulse",
    "Ramp",
    "Sampled",
    "Step",
]


def _check_factor(factor: object) -> Number:
    """``factor`` if it is a real number (not a bool, a string, a force or an array)."""
    if not is_real_number(factor):
        raise TypeError(
            f"a force can only be multiplied by a real number, got the factor {factor!r} "
            f"({type(factor).__name__})"
        )
    return check_number("factor", factor)


class Force:
    """Base class of the driving forces; ``f + g`` is their :class:`ForceSum`.

    ``c * f`` and ``f * c`` scale a force by a real number ``c``, ``-f`` negates it and
    ``f - g`` is ``f + (-1) * g``; the size of each term is multiplied, so exact
    numbers stay exact.

    Examples
    --------
    >>> total = Impulse(at=1) + Step(at=2) + Harmonic(2, 3)
    >>> len(total.terms)
    3
    >>> sum([Impulse(at=1), Impulse(at=2)]).terms == (Impulse(at=1), Impulse(at=2))
    True
    >>> 3 * Step(2, at=1)
    Step(amplitude=6, at=1)
    >>> (Step() - Step(at=2)).terms
    (Step(amplitude=1, at=0), Step(amplitude=-1, at=2))
    >>> Step() * "3"
    Traceback (most recent call last):
    ...
    TypeError: a force can only be multiplied by a real number, got the factor '3' (str)
    """

    __array_ufunc__ = None  # numpy defers to __rmul__: an array factor is refused there

    #: The field that ``c * force`` multiplies (a class that scales otherwise overrides
    #: ``_scaled``); ``None``: the force cannot be scaled.
    _size: ClassVar[str | None] = None

    @property
    def terms(self) -> tuple[Force, ...]:
        """The elementary forces this force is the sum of: ``(self,)`` for one force.

        Examples
        --------
        >>> Step(at=1).terms
        (Step(amplitude=1, at=1),)
        """
        return (self,)

    @property
    def impulses(self) -> tuple[Impulse, ...]:
        """The sharp blows among the terms, in order (``f(t)`` has no point value for them).

        Examples
        --------
        >>> (Step() + Impulse(2, at=1)).impulses
        (Impulse(strength=2, at=1),)
        """
        return tuple(term for term in self.terms if isinstance(term, Impulse))

    @property
    def support(self) -> tuple[float, float] | None:
        """``(start, stop)``, outside which the force is zero; ``None`` if it lasts for ever.

        Examples
        --------
        >>> (Pulse(1, width=0.5, at=1) + Impulse(at=3)).support
        (1.0, 3.0)
        >>> print((Pulse(1, width=0.5) + Step(at=2)).support)
        None
        """
        spans = [term._span() for term in self.terms]
        if any(span is None for span in spans):
            return None
        return min(a for a, _ in spans), max(b for _, b in spans)

    @property
    def knots(self) -> tuple[float, ...]:
        """The times where the force jumps, bends or strikes, sorted: smooth between them.

        Examples
        --------
        >>> (Pulse(1, width=0.5, at=1) + Ramp(at=3) + Harmonic(1, 2)).knots
        (1.0, 1.5, 3.0)
        """
        return tuple(sorted({knot for term in self.terms for knot in term._knots()}))

    @property
    def frequency(self) -> float:
        """The largest angular frequency among the terms (rad/s); 0 for a force with none.

        Examples
        --------
        >>> (Step() + Harmonic(1, 2) + Harmonic(1, 5)).frequency
        5.0
        """
        return max((term._frequency() for term in self.terms), default=0.0)

    def _span(self) -> tuple[float, float] | None:
        """The interval of one term outside which it vanishes (``None``: never vanishes)."""
        return None

    def _knots(self) -> tuple[float, ...]:
        """The times where one term jumps, bends or strikes (none for a smooth one)."""
        return ()

    def _frequency(self) -> float:
        """The angular frequency of one term (0: it does not oscillate)."""
        return 0.0

    def __add__(self, other: object) -> ForceSum:
        if not isinstance(other, Force):
            return NotImplemented
        return ForceSum(self.terms + other.terms)

    def __radd__(self, other: object) -> Force:
        if isinstance(other, int) and not isinstance(other, bool) and other == 0:
            return self  # so that sum([...]) works
        return NotImplemented

    def __mul__(self, factor: object) -> Force:
        return self._scaled(_check_factor(factor))

    __rmul__ = __mul__

    def __neg__(self) -> Force:
        return self._scaled(-1)

    def __sub__(self, other: object) -> ForceSum:
        if not isinstance(other, Force):
            return NotImplemented
        return self + (-1) * other

    def _scaled(self, factor: Number) -> Force:
        """The force times a checked real number (a new instance: the size multiplied)."""
        field = self._size
        if field is None:
            raise TypeError(f"cannot scale the force {self!r} ({type(self).__name__})")
        return dataclasses.replace(self, **{field: factor * getattr(self, field)})

    @fill()
    def __call__(self, t: np.typing.ArrayLike) -> np.ndarray:
        """The force's value at times ``t >= 0`` (an impulse, having no point values, gives 0).

        ``t`` is checked as in :func:`oscillation.response.response`; the result has its
        shape, and a scalar ``t`` gives a ``numpy.float64``.

        Parameters
        ----------
        %(times)s

        Examples
        --------
        >>> Pulse(4, width=2, at=1)([0.5, 1.5, 3.5])
        array([0., 2., 0.])
        >>> Step(3)(2.0)
        np.float64(3.0)
        >>> Step()(-1.0)
        Traceback (most recent call last):
        ...
        ValueError: t must be non-negative, got -1.0
        """
        import numpy as np

        arr, scalar = as_array("t", t)
        out = np.zeros_like(arr)
        for term in self.terms:
            out += term._values(arr)
        return out[()] if scalar else out

    def _values(self, t: np.ndarray) -> np.ndarray:  # pragma: no cover - overridden
        raise NotImplementedError

    def __str__(self) -> str:
        """The force as a reader writes it; for a class of its own, its name and fields.

        Each force class of this module writes its formula (``5 δ(t − π)``); any other
        subclass is written from its dataclass fields, numbers by
        :func:`~oscillation._numbers.fmt`.

        Examples
        --------
        >>> from dataclasses import dataclass
        >>> @dataclass(frozen=True)
        ... class Wind(Force):
        ...     speed: float = 3.0
        >>> str(Wind())
        'Wind(speed=3)'
        >>> str(Step(2) + Wind(0.5))
        '2 u(t) + Wind(speed=0.5)'
        """
        name = type(self).__name__
        if not dataclasses.is_dataclass(self):
            return f"{name}()"
        shown = []
        for field in dataclasses.fields(self):
            if field.repr:
                value = getattr(self, field.name)
                text = fmt(value) if is_real_number(value) else repr(value)
                shown.append(f"{field.name}={text}")
        return f"{name}({', '.join(shown)})"


@dataclass(frozen=True)
class Impulse(Force):
    """A sharp blow ``strength * delta(t - at)`` (the paper's "hammer blow").

    Parameters
    ----------
    strength : number
        Its impulse (N s): the jump it gives the momentum ``m x'``.
    at : number, keyword-only
        The time of the blow, ``at >= 0``.

    Examples
    --------
    >>> import math
    >>> Impulse(5, at=math.pi)
    Impulse(strength=5, at=3.141592653589793)
    >>> print(Impulse(5, at=math.pi))
    5 δ(t − π)
    """

    _size: ClassVar[str] = "strength"
    strength: Number = 1
    _: KW_ONLY
    at: Number = 0

    def __post_init__(self) -> None:
        check_number("strength", self.strength)
        check_number("at", self.at, nonnegative=True)

    def __str__(self) -> str:
        return f"{fmt(self.strength)} δ({shifted(self.at)})"

    def _span(self) -> tuple[float, float]:
        return float(self.at), float(self.at)

    def _knots(self) -> tuple[float, ...]:
        return (float(self.at),)

    def _values(self, t: np.ndarray) -> np.ndarray:
        import numpy as np

        return np.zeros_like(t)


@dataclass(frozen=True, init=False)
class Pulse(Force):
    """A rectangular pulse ``strength * (u(t - at) - u(t - at - width)) / width``.

    Its area is ``strength`` whatever the width; as ``width -> 0`` it tends to
    ``Impulse(strength, at=at)`` (the paper's ``delta_eps``). Give the area or, for "a
    100 N pulse lasting 0.1 s", the force while it lasts: ``Pulse(height=100, width=0.1)``
    (its area ``height * width`` is exact for exact numbers and for floats as typed).

    Parameters
    ----------
    strength : number, optional
        Area of the pulse (N s); 1 when neither it nor ``height`` is given.
    width : number, keyword-only
        Duration ``eps > 0``.
    at : number, keyword-only
        Start of the pulse, ``at >= 0``.
    height : number, keyword-only, optional
        The force while the pulse lasts (N), instead of ``strength``.

    Examples
    --------
    >>> Pulse(2, width=0.5, at=3).height
    4.0
    >>> Pulse(height=100, width=0.1)
    Pulse(strength=10.0, width=0.1, at=0)
    >>> print(Pulse(2, width=0.5, at=3))
    2 δ_ε(t − 3), ε = 0.5
    >>> Pulse(width=-1, at=3)
    Traceback (most recent call last):
    ...
    ValueError: width must be positive, got -1
    >>> Pulse(5, height=100, width=0.1)
    Traceback (most recent call last):
    ...
    TypeError: give strength (the area) or height (the force), not both: got strength=5, height=100
    """

    _size: ClassVar[str] = "strength"
    strength: Number
    _: KW_ONLY
    width: Number
    at: Number = 0

    def __init__(
        self,
        strength: Number | None = None,
        *,
        width: Number,
        at: Number = 0,
        height: Number | None = None,
    ) -> None:
        check_number("width", width, positive=True)
        if height is not None:
            if strength is not None:
                raise TypeError(
                    "give strength (the area) or height (the force), not both: "
                    f"got strength={strength!r}, height={height!r}"
                )
            check_number("height", height)
            strength = as_typed(exact(height) * exact(width), (height, width))
        object.__setattr__(self, "strength", 1 if strength is None else strength)
        object.__setattr__(self, "width", width)
        object.__setattr__(self, "at", at)
        self.__post_init__()

    def __post_init__(self) -> None:
        check_number("strength", self.strength)
        check_number("width", self.width, positive=True)
        check_number("at", self.at, nonnegative=True)

    @property
    def height(self) -> float:
        """``strength / width``, the force while the pulse lasts.

        Examples
        --------
        >>> Pulse(3, width=0.25).height
        12.0
        """
        return float(self.strength) / float(self.width)

    def __str__(self) -> str:
        return f"{fmt(self.strength)} δ_ε({shifted(self.at)}), ε = {fmt(self.width)}"

    def _span(self) -> tuple[float, float]:
        return float(self.at), float(self.at) + float(self.width)

    def _knots(self) -> tuple[float, ...]:
        return self._span()

    def _values(self, t: np.ndarray) -> np.ndarray:
        import numpy as np

        a, w = float(self.at), float(self.width)
        return np.where((t >= a) & (t < a + w), self.height, 0.0)


@dataclass(frozen=True)
class Step(Force):
    """A constant force switched on at ``at``: ``amplitude * u(t - at)``.

    Parameters
    ----------
    amplitude : number
        The force once switched on (N).
    at : number, keyword-only
        When it is switched on, ``at >= 0``.

    A difference of steps, ``Step(1) - Step(1, at=2)``, is a pulse of full accuracy:
    the numeric layer carries the state from step to step and never subtracts two
    step responses.

    Examples
    --------
    >>> Step(3, at=1)([0.0, 2.0])
    array([0., 3.])
    >>> (Step(2) - Step(2, at=1))([0.5, 1.5])
    array([2., 0.])
    >>> print(Step(2) - Step(2, at=1))
    2 u(t) − 2 u(t − 1)
    """

    _size: ClassVar[str] = "amplitude"
    amplitude: Number = 1
    _: KW_ONLY
    at: Number = 0

    def __post_init__(self) -> None:
        check_number("amplitude", self.amplitude)
        check_number("at", self.at, nonnegative=True)

    def __str__(self) -> str:
        return f"{fmt(self.amplitude)} u({shifted(self.at)})"

    def _knots(self) -> tuple[float, ...]:
        return (float(self.at),)

    def _values(self, t: np.ndarray) -> np.ndarray:
        import numpy as np

        return np.where(t >= float(self.at), float(self.amplitude), 0.0)


@dataclass(frozen=True)
class Ramp(Force):
    """A force growing linearly from ``at``: ``slope * (t - at) * u(t - at)``.

    Parameters
    ----------
    slope : number
        Its rate of growth (N/s).
    at : number, keyword-only
        When it starts, ``at >= 0``.

    A difference of ramps, ``Ramp(1) - Ramp(1, at=2)``, is a force that rises and then
    stays constant; as for steps, the numeric layer carries the state from knot to knot
    and never subtracts two growing ramp responses.

    Examples
    --------
    >>> Ramp(2, at=1)([0.0, 1.0, 2.5])
    array([0., 0., 3.])
    >>> (Ramp(1) - Ramp(1, at=2))([1.0, 3.0, 10.0])
    array([1., 2., 2.])
    >>> print(Ramp(2, at=1))
    2 (t − 1) u(t − 1)
    >>> Ramp(at=-1)
    Traceback (most recent call last):
    ...
    ValueError: at must be non-negative, got -1
    """

    _size: ClassVar[str] = "slope"
    slope: Number = 1
    _: KW_ONLY
    at: Number = 0

    def __post_init__(self) -> None:
        check_number("slope", self.slope)
        check_number("at", self.at, nonnegative=True)

    def __str__(self) -> str:
        at = shifted(self.at)
        return f"{fmt(self.slope)} ({at}) u({at})"

    def _knots(self) -> tuple[float, ...]:
        return (float(self.at),)

    def _values(self, t: np.ndarray) -> np.ndarray:
        import numpy as np

        at = float(self.at)
        return np.where(t >= at, float(self.slope) * (t - at), 0.0)


@dataclass(frozen=True)
class Harmonic(Force):
    """A periodic force ``amplitude * cos(omega t + phase)`` (or ``sin``), from t = 0.

    Parameters
    ----------
    amplitude : number
        ``F0`` (N).
    omega : number
        Angular frequency (rad/s), ``omega > 0``.
    kind : {"cos", "sin"}, keyword-only
        Which of the two.
    phase : number, keyword-only
        The phase ``phi`` (rad) at ``t = 0``; exact numbers such as ``sympy.pi / 3``
        stay exact in the symbolic layer.

    Examples
    --------
    >>> Harmonic(2, 2, kind="sin")([0.0])
    array([0.])
    >>> import math
    >>> Harmonic(2, 1, phase=math.pi / 3)(0.0).round(12)  # 2 cos(pi/3)
    np.float64(1.0)
    >>> print(Harmonic(2, 2, kind="sin"))
    2 sin(2t)
    >>> print(Harmonic(1, 3, phase=-math.pi / 2))
    1 cos(3t − 1.5708)
    >>> Harmonic(2, 2, kind="tan")
    Traceback (most recent call last):
    ...
    ValueError: kind must be 'cos' or 'sin', got 'tan'
    """

    _size: ClassVar[str] = "amplitude"
    amplitude: Number
    omega: Number
    _: KW_ONLY
    kind: str = "cos"
    phase: Number = 0

    def __post_init__(self) -> None:
        check_number("amplitude", self.amplitude)
        check_number("omega", self.omega, positive=True)
        if self.kind not in ("cos", "sin"):
            raise ValueError(f"kind must be 'cos' or 'sin', got {self.kind!r}")
        check_number("phase", self.phase)

    def __str__(self) -> str:
        shift = ""
        if self.phase != 0:
            phase = fmt(self.phase)
            shift = f" − {phase[1:]}" if phase.startswith("-") else f" + {phase}"
        return f"{fmt(self.amplitude)} {self.kind}({fmt(self.omega)}t{shift})"

    def _frequency(self) -> float:
        return float(self.omega)

    def _values(self, t: np.ndarray) -> np.ndarray:
        import numpy as np

        wave = np.cos if self.kind == "cos" else np.sin
        return float(self.amplitude) * wave(float(self.omega) * t + float(self.phase))


@dataclass(frozen=True)
class ForceSum(Force):
    """The sum of elementary forces; made by ``+``, rarely by hand.

    Parameters
    ----------
    parts : tuple of Force
        The elementary forces (no sums), in order.

    Examples
    --------
    >>> (Step() + Impulse(at=2)).terms
    (Step(amplitude=1, at=0), Impulse(strength=1, at=2))
    >>> import sympy
    >>> print(Harmonic(2, 2, phase=sympy.pi / 3) - Harmonic(1, 3) + Impulse(at=2))
    2 cos(2t + π/3) − 1 cos(3t) + 1 δ(t − 2)
    """

    parts: tuple[Force, ...]

    def __post_init__(self) -> None:
        if not self.parts or not all(
            isinstance(p, Force) and not isinstance(p, ForceSum) for p in self.parts
        ):
            raise TypeError(f"parts must be a non-empty tuple of forces, got {self.parts!r}")

    @property
    def terms(self) -> tuple[Force, ...]:
        """The summed forces, in the order they were added (never a nested sum).

        Examples
        --------
        >>> (Impulse(at=1) + (Step() + Impulse(at=2))).terms
        (Impulse(strength=1, at=1), Step(amplitude=1, at=0), Impulse(strength=1, at=2))
        """
        return self.parts

    def _scaled(self, factor: Number) -> ForceSum:
        return ForceSum(tuple(term._scaled(factor) for term in self.parts))

    def __str__(self) -> str:
        texts = [str(term) for term in self.parts]
        text = texts[0]
        for part in texts[1:]:  # a negative term is subtracted: "u(t) − 1 u(t − 2)"
            text += f" − {part[1:]}" if part.startswith("-") else f" + {part}"
        return text


@dataclass(frozen=True, eq=False)
class Sampled(Force):
    """A force given by samples: piecewise linear between them, **zero outside**.

    ``f(t)`` is the linear interpolation of ``values`` on ``[times[0], times[-1]]``
    and 0 elsewhere, so it jumps from 0 to ``values[0]`` at the first sample and
    from ``values[-1]`` to 0 just after the last (append a zero sample to avoid a
    jump). This is the input of MATLAB's ``lsim`` and of python-control's
    ``forced_response(sys, T, U)``, a measured force. Its response is computed
    exactly, segment by segment (:mod:`oscillation.sampled`).

    Parameters
    ----------
    times : array_like
        At least 2 sample times, finite, ``>= 0`` and strictly increasing (s).
    values : array_like
        The force at those times (N), finite, as many as ``times``.

    Examples
    --------
    >>> f = Sampled([0, 1, 2], [0.0, 2.0, 2.0])
    >>> f([0.5, 1.5, 2.0, 2.5])
    array([1., 2., 2., 0.])
    >>> 2 * f == Sampled([0, 1, 2], [0.0, 4.0, 4.0])
    True
    >>> print(Sampled([0, 0.5, 2], [1, 2, 0]))
    sampled force (3 samples on [0, 2])
    >>> Sampled([0, 1, 1], [1, 2, 3])
    Traceback (most recent call last):
    ...
    ValueError: times must be strictly increasing, got times[2] = 1.0 after times[1] = 1.0
    """

    times: np.ndarray
    values: np.ndarray

    def __post_init__(self) -> None:
        times, values = check_series(self.times, self.values)
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "values", values)

    def __eq__(self, other: object) -> bool:
        import numpy as np

        if not isinstance(other, Sampled):
            return NotImplemented
        return bool(
            np.array_equal(self.times, other.times) and np.array_equal(self.values, other.values)
        )

    def __hash__(self) -> int:
        return hash((self.times.tobytes(), self.values.tobytes()))

    def __repr__(self) -> str:
        t0, t1 = float(self.times[0]), float(self.times[-1])
        return f"Sampled(<{self.times.size} samples on [{t0!r}, {t1!r}]>)"

    def __str__(self) -> str:
        t0, t1 = fmt(self.times[0]), fmt(self.times[-1])
        return f"sampled force ({self.times.size} samples on [{t0}, {t1}])"

    def _scaled(self, factor: Number) -> Sampled:
        return Sampled(self.times, float(factor) * self.values)

    def _span(self) -> tuple[float, float]:
        return float(self.times[0]), float(self.times[-1])

    def _knots(self) -> tuple[float, ...]:
        return tuple(self.times.tolist())

    def _values(self, t: np.ndarray) -> np.ndarray:
        import numpy as np

        inside = (t >= self.times[0]) & (t <= self.times[-1])
        return np.where(inside, np.interp(t, self.times, self.values), 0.0)


ELEMENTARY: tuple[type[Force], ...] = (Impulse, Pulse, Step, Ramp, Harmonic, Sampled)
"""The force classes with closed-form responses; every term of a force must be one."""
