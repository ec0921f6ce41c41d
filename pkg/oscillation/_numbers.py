"""Validation of the numbers a user types, and their exact (rational) values.

Every number the API takes may be an ``int``, a ``float``, a ``fractions.Fraction``,
a numpy scalar or a sympy number (``Rational(1, 5)``, ``pi``). Nothing is ever
passed to ``sympify`` or ``eval``: a string is an error, not an expression.
"""

from __future__ import annotations

import math
import numbers
import sys
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from ._docs import fill

__all__ = [
    "Number",
    "as_array",
    "as_typed",
    "check_number",
    "exact",
    "exact_float",
    "exact_sqrt",
    "fmt",
    "is_exact",
    "is_sympy",
    "shifted",
    "sign",
    "to_exact_sympy",
    "to_sympy",
    "to_sympy_as_typed",
    "unpack_pair",
]

#: The parameters of the checks: what to name in a message, and what to check.
_CHECKED = """\
name : str
    The parameter's name, used in the error message.
value : object
    What the user gave."""

if TYPE_CHECKING:
    from typing import TypeAlias

    import numpy
    import numpy as np
    import sympy

    #: What the API takes as a number: for type checkers, the real union.
    Number: TypeAlias = (
        int | float | Fraction | numpy.floating[Any] | numpy.integer[Any] | sympy.Expr
    )
else:
    # At run time a readable stand-in that imports neither numpy nor sympy.
    Number = int | float | Fraction | numbers.Real


def is_sympy(value: object) -> bool:
    """Whether ``value`` is a sympy object (also an applied undefined function like ``x(t)``)."""
    sympy = sys.modules.get("sympy")
    if sympy is not None and isinstance(value, sympy.Basic):
        return True
    return (type(value).__module__ or "").startswith("sympy")


@fill(checked=_CHECKED)
def unpack_pair(name: str, value: Any, what: str) -> tuple[Any, Any]:
    """``value`` as its two items, or a ``TypeError`` naming ``name``.

    Parameters
    ----------
    %(checked)s
    what : str
        What the two items are, for the message: ``"(low, high) of fractions"``.

    Examples
    --------
    >>> unpack_pair("rise", (0.1, 0.9), "(low, high)")
    (0.1, 0.9)
    >>> unpack_pair("rise", 0.5, "(low, high)")
    Traceback (most recent call last):
    ...
    TypeError: rise must be a pair (low, high), got 0.5
    """
    try:
        first, second = value
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a pair {what}, got {value!r}") from None
    return first, second


@fill(checked=_CHECKED)
def check_number(
    name: str,
    value: object,
    *,
    positive: bool = False,
    nonnegative: bool = False,
) -> Number:
    """Return ``value`` unchanged if it is a finite real number, else raise.

    Parameters
    ----------
    %(checked)s
    positive, nonnegative : bool
        Also require ``value > 0`` (or ``value >= 0``).

    Returns
    -------
    number
        ``value`` itself (exact inputs stay exact).

    Raises
    ------
    TypeError
        For bool, str, None, complex and anything that is not a real number.
    ValueError
        For NaN, infinities, and values outside the allowed range.

    Examples
    --------
    >>> check_number("m", 2, positive=True)
    2
    >>> check_number("m", -1, positive=True)
    Traceback (most recent call last):
    ...
    ValueError: m must be positive, got -1
    >>> check_number("r", "0.5")
    Traceback (most recent call last):
    ...
    TypeError: r must be a real number, got '0.5' (str)
    """
    kind = type(value).__name__
    if isinstance(value, bool):
        raise TypeError(f"{name} must be a real number, got {value!r} (bool)")
    if is_sympy(value):
        sympy = sys.modules["sympy"]
        if not (isinstance(value, sympy.Expr) and value.is_number and value.is_real is True):
            raise TypeError(f"{name} must be a real number, got {value!r} (sympy {kind})")
        as_float = float(value)
    elif isinstance(value, numbers.Real):
        as_float = float(value)
    else:
        raise TypeError(f"{name} must be a real number, got {value!r} ({kind})")
    if math.isnan(as_float) or math.isinf(as_float):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if positive and not as_float > 0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    if nonnegative and not as_float >= 0:
        raise ValueError(f"{name} must be non-negative, got {value!r}")
    return value


@fill(checked=_CHECKED)
def check_count(name: str, value: object) -> int:
    """``value`` as an ``int >= 1`` (a number of frames, blows, samples), else raise.

    A non-integer (a bool or a float too) is a ``TypeError``, a count below 1 a
    ``ValueError``; both messages name the parameter and the value. numpy integers are
    integers (``numbers.Integral``).

    Parameters
    ----------
    %(checked)s

    Examples
    --------
    >>> check_count("count", 3)
    3
    >>> check_count("count", 2.0)
    Traceback (most recent call last):
    ...
    TypeError: count must be a positive integer, got 2.0
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be a positive integer, got {value!r}")
    if value < 1:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def as_array(name: str, value: Any, *, nonnegative: bool = True) -> tuple[Any, bool]:
    """``value`` (times or frequencies) as a float64 array, and whether it was a scalar.

    A scalar is checked like any other number (:func:`check_number`); an array must hold
    real numbers (object arrays are checked element by element), all finite, and with
    ``nonnegative`` all ``>= 0``. Float64 arrays pass through without a copy.

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message (``"t"``, ``"omega"``).
    value : float or array_like
        What the user gave.
    nonnegative : bool
        Also require every value to be ``>= 0``.

    Returns
    -------
    (numpy.ndarray, bool)
        The float64 array (0-d for a scalar) and ``True`` when ``value`` was a scalar.

    Raises
    ------
    TypeError
        For bool, str, None, complex and arrays of anything but real numbers.
    ValueError
        For NaN, infinities and (with ``nonnegative``) negative values.

    Examples
    --------
    >>> as_array("t", [0, 1.5])
    (array([0. , 1.5]), False)
    >>> as_array("t", 2)
    (array(2.), True)
    >>> as_array("t", [0.0, -0.5])
    Traceback (most recent call last):
    ...
    ValueError: t must be non-negative, got -0.5
    >>> as_array("omega", "2")
    Traceback (most recent call last):
    ...
    TypeError: omega must be a real number or an array of them, got '2'
    """
    import numpy as np

    if isinstance(value, np.ndarray) and value.dtype == np.float64:
        arr = value
    else:
        if isinstance(value, (bool, np.bool_, str, bytes)) or value is None:
            raise TypeError(f"{name} must be a real number or an array of them, got {value!r}")
        if is_sympy(value) or isinstance(value, numbers.Number):
            check_number(name, value, nonnegative=nonnegative)
            return np.asarray(float(value)), True
        arr = np.asarray(value)
        if arr.dtype.kind == "O":
            for item in arr.flat:
                check_number(name, item)
            arr = np.array([float(v) for v in arr.flat], dtype=np.float64).reshape(arr.shape)
        elif arr.dtype.kind not in "iuf":
            raise TypeError(f"{name} must be real numbers, got an array of dtype {arr.dtype}")
        else:
            arr = arr.astype(np.float64, copy=False)
    if arr.size:
        lo, hi = arr.min(), arr.max()
        if not (hi < math.inf and lo > -math.inf and (lo >= 0 or not nonnegative)):
            finite = np.isfinite(arr)
            if not finite.all():
                raise ValueError(f"{name} must be finite, got {float(arr[~finite].flat[0])!r}")
            raise ValueError(f"{name} must be non-negative, got {float(arr[arr < 0].flat[0])!r}")
    return arr, arr.ndim == 0


def is_exact(value: Number) -> bool:
    """True for int, Fraction, numpy integers and exact sympy numbers (not floats).

    Examples
    --------
    >>> is_exact(3), is_exact(Fraction(1, 5)), is_exact(0.2)
    (True, True, False)
    """
    if is_sympy(value):
        return not value.has(sys.modules["sympy"].Float)
    return isinstance(value, numbers.Rational)


def exact(value: Number) -> Fraction | Any:
    """The exact value of a checked number: a Fraction, or an exact sympy number.

    A float is taken at its shortest decimal form, the number that was typed
    (``0.1`` is ``1/10``), so ``Oscillator(1, 0.2, 0.01)`` is critically damped, as
    it is on paper; a sympy Float likewise becomes the Rational of its decimal digits.
    A numpy float of another width is read by its own shortest decimal form
    (``numpy.float32(0.1)`` is ``1/10`` too, not its binary value
    ``0.100000001490116...``). Every layer (the damping case, the numeric core,
    ``solve()``) uses this one rule.

    Examples
    --------
    >>> exact(0.5), exact(3), exact(0.1)
    (Fraction(1, 2), Fraction(3, 1), Fraction(1, 10))
    >>> import numpy as np
    >>> exact(np.float32(0.1)), exact(np.float16(0.2))
    (Fraction(1, 10), Fraction(1, 5))
    """
    if is_sympy(value):
        sympy = sys.modules["sympy"]
        if isinstance(value, sympy.Float) and value._prec <= 53:  # a float's digits
            return Fraction(repr(float(value)))
        return sympy.nsimplify(value, rational=True) if value.has(sympy.Float) else value
    if isinstance(value, numbers.Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    if isinstance(value, float):  # also numpy.float64, a subclass of float
        return Fraction(repr(float(value)))
    numpy = sys.modules.get("numpy")
    if numpy is not None and isinstance(value, numpy.floating):
        # float32, float16, longdouble: their own shortest decimal (str(float32(0.1)) is
        # '0.1'), the number that was typed, not the binary value 0.100000001490116...
        return Fraction(str(value))
    return Fraction(repr(float(value)))


def sign(value: Fraction | Any) -> int:
    """The exact sign (-1, 0 or 1) of a Fraction or a sympy number; raise if undecidable.

    Examples
    --------
    >>> sign(Fraction(-1, 3)), sign(Fraction(0))
    (-1, 0)
    """
    if isinstance(value, Fraction):
        return (value > 0) - (value < 0)
    if value.is_zero:
        return 0
    if value.is_positive:
        return 1
    if value.is_negative:
        return -1
    raise ValueError(f"cannot decide the sign of d = r**2 - 4*m*k = {value}")


def to_sympy(value: Fraction | Any) -> Any:
    """An exact value (Fraction or sympy number) as a sympy number, without ``sympify``."""
    import sympy

    if isinstance(value, Fraction):
        return sympy.Rational(value.numerator, value.denominator)
    return value


def _check_real(value: object) -> None:
    if not (is_sympy(value) or (isinstance(value, numbers.Real) and not isinstance(value, bool))):
        raise TypeError(f"expected a real number, got {value!r} ({type(value).__name__})")


def to_exact_sympy(value: Number) -> Any:
    """The exact sympy number of a number the user gave: the symbolic layer's one resolver.

    ``to_sympy(exact(value))``: ints, Fractions and sympy Rationals stay exact, a
    float is read by its shortest decimal form (``0.1`` is ``1/10``), and a sympy
    symbol or expression without floats is kept as it is.

    Examples
    --------
    >>> to_exact_sympy(0.1), to_exact_sympy(Fraction(2, 4)), to_exact_sympy(3)
    (1/10, 1/2, 3)
    >>> to_exact_sympy("1")
    Traceback (most recent call last):
    ...
    TypeError: expected a real number, got '1' (str)
    """
    _check_real(value)
    return to_sympy(exact(value))


def to_sympy_as_typed(value: Number) -> Any:
    """``value`` as a sympy number of its own kind: a float becomes a ``Float``.

    For what is shown as the user typed it (``equation()``, ``transfer_function()``);
    every computation that decides anything uses :func:`to_exact_sympy`.

    Examples
    --------
    >>> to_sympy_as_typed(0.25), to_sympy_as_typed(Fraction(1, 4))
    (0.250000000000000, 1/4)
    """
    import sympy

    _check_real(value)
    if is_sympy(value):
        return value
    if isinstance(value, numbers.Rational):
        return sympy.Rational(int(value.numerator), int(value.denominator))
    return sympy.Float(float(value))


def exact_float(value: Fraction | Any) -> float:
    """An exact value (Fraction, or a sympy number) as the nearest float.

    A Fraction is rounded correctly; a sympy number is evaluated at 30 digits first.

    Examples
    --------
    >>> exact_float(Fraction(1, 3))
    0.3333333333333333
    """
    if isinstance(value, (Fraction, int)):
        return float(value)
    import sympy

    return float(sympy.N(value, 30))


@fill()
def check_float(name: str, value: object, **conditions: bool) -> float:
    """A checked number as a float, read as every parameter is (:func:`exact`): as typed.

    So a numpy ``float32(0.1)`` initial condition is ``0.1``, as the same ``float32`` mass
    or damping constant is, not its binary value ``0.10000000149...``.

    Parameters
    ----------
    %(check_name)s
    value : number
        What the user gave.
    **conditions : bool
        As :func:`check_number` (``positive``, ``nonnegative``).

    Examples
    --------
    >>> import numpy as np
    >>> check_float("x0", np.float32(0.1)), float(np.float32(0.1))
    (0.1, 0.10000000149011612)
    """
    return exact_float(exact(check_number(name, value, **conditions)))


def exact_sqrt(value: Fraction | Any) -> float:
    """``sqrt(value)`` of an exact value ``>= 0``, correctly rounded for a Fraction.

    The integer square root of the scaled fraction keeps 57 bits and a sticky bit,
    so the one rounding to a float is the correct one; a sympy number is evaluated
    at 30 digits.

    Examples
    --------
    >>> exact_sqrt(Fraction(4, 9)), exact_sqrt(Fraction(16, 10000))
    (0.6666666666666666, 0.04)
    """
    if not isinstance(value, (Fraction, int)):
        import sympy

        return float(sympy.N(sympy.sqrt(value), 30))
    value = Fraction(value)
    p, q = value.numerator, value.denominator
    if p == 0:
        return 0.0
    if p < 0:
        raise ValueError(f"cannot take the square root of a negative number, got {value}")
    e = max(0, (116 - (p.bit_length() - q.bit_length())) // 2 + 1)
    num, rem = divmod(p << (2 * e), q)
    root = math.isqrt(num)
    inexact = rem != 0 or root * root != num
    return float(Fraction(2 * root + inexact, 1 << (e + 1)))


def as_typed(value: Fraction | Any, inputs: tuple[Number, ...]) -> Number:
    """An exact result in the kind of its inputs: a float if one was, an int if all were.

    Examples
    --------
    >>> as_typed(Fraction(4), (2, 3)), as_typed(Fraction(1, 5), (0.5,))
    (4, 0.2)
    """
    if not all(is_exact(v) for v in inputs):
        return exact_float(value)
    whole = isinstance(value, Fraction) and value.denominator == 1
    if whole and all(isinstance(v, int) for v in inputs):
        return int(value)
    return value


def fmt(value: Any) -> str:
    """A number as a reader writes it: ``1/5``, ``0.25``, ``3``, multiples of pi as ``π``.

    Parameters
    ----------
    value : int, float, Fraction or sympy number
        The number.

    Returns
    -------
    str
        Fractions as ``p/q``, sympy numbers with ``pi`` written ``π``, floats that are
        integer multiples of pi as ``π`` or ``nπ``, other numbers in ``%g`` form.

    Examples
    --------
    >>> import math
    >>> fmt(Fraction(1, 5)), fmt(0.25), fmt(3.0)
    ('1/5', '0.25', '3')
    >>> fmt(math.pi), fmt(2 * math.pi), fmt(1.41), fmt(Fraction(-1, 2))
    ('π', '2π', '1.41', '-1/2')
    """
    if isinstance(value, Fraction):
        return str(value)
    if type(value).__module__.startswith("sympy"):
        return str(value).replace("pi", "π")
    v = float(value)
    if v != 0 and math.isclose(v / math.pi, round(v / math.pi), abs_tol=1e-12):
        n = round(v / math.pi)
        return "π" if n == 1 else f"{n}π"
    return f"{v:g}"


def is_real_number(value: object) -> bool:
    """Whether ``value`` is a real number (not a bool): an int, float, Fraction or sympy number.

    Examples
    --------
    >>> is_real_number(Fraction(1, 5)), is_real_number(True), is_real_number("3")
    (True, False, False)
    """
    if isinstance(value, bool):
        return False
    return isinstance(value, numbers.Real) or (
        is_sympy(value) and bool(getattr(value, "is_number", False))
    )


@fill()
def check_samples(name: str, value: Any) -> np.ndarray:
    """``value`` as a read-only 1-d float64 copy with finite entries, or a clear error.

    Parameters
    ----------
    %(check_name)s
    value : array_like
        What the user gave.

    Examples
    --------
    >>> check_samples("times", [0, 1, 2])
    array([0., 1., 2.])
    >>> check_samples("values", [1.0, float("nan")])
    Traceback (most recent call last):
    ...
    ValueError: values must be finite, got values[1] = nan
    """
    import numpy as np

    if isinstance(value, (str, bytes)) or value is None or is_sympy(value):
        raise TypeError(f"{name} must be a 1-d array of real numbers, got {value!r}")
    arr = np.asarray(value)
    if arr.dtype.kind not in "iuf" or arr.ndim != 1:
        what = f"dtype {arr.dtype}" if arr.ndim == 1 else f"shape {arr.shape}"
        raise TypeError(f"{name} must be a 1-d array of real numbers, got an array of {what}")
    arr = np.array(arr, dtype=np.float64)  # a copy: the caller's array may change later
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"{name} must be finite, got {name}[{i}] = {float(arr[i])!r}")
    arr.flags.writeable = False
    return arr


def check_series(times: Any, values: Any) -> tuple[np.ndarray, np.ndarray]:
    """Samples of a function of time: read-only float arrays, or an error naming the field.

    At least 2 ``times``, ``>= 0`` and strictly increasing, and as many ``values``, all
    finite (:func:`check_samples`).

    Parameters
    ----------
    times, values : array_like
        The sample times (s) and the values at them.

    Examples
    --------
    >>> check_series([0, 1], [2, 3])
    (array([0., 1.]), array([2., 3.]))
    >>> check_series([0, 2, 1], [1, 2, 3])
    Traceback (most recent call last):
    ...
    ValueError: times must be strictly increasing, got times[2] = 1.0 after times[1] = 2.0
    """
    import numpy as np

    times = check_samples("times", times)
    values = check_samples("values", values)
    if times.size < 2:
        raise ValueError(f"times must hold at least 2 samples, got {times.size}")
    if values.size != times.size:
        raise ValueError(
            f"values must have as many entries as times ({times.size}), got {values.size}"
        )
    if times[0] < 0:
        raise ValueError(f"times must be non-negative, got times[0] = {float(times[0])!r}")
    down = np.flatnonzero(np.diff(times) <= 0)
    if down.size:
        i = int(down[0]) + 1
        raise ValueError(
            f"times must be strictly increasing, got times[{i}] = {float(times[i])!r} "
            f"after times[{i - 1}] = {float(times[i - 1])!r}"
        )
    return times, values


def shifted(at: Any) -> str:
    """The argument ``t − at`` as text: ``t`` at 0, ``t + 1`` for ``at = -1``.

    Parameters
    ----------
    at : number
        The time of the force.

    Examples
    --------
    >>> shifted(0), shifted(2), shifted(-1)
    ('t', 't − 2', 't + 1')
    """
    if at == 0:
        return "t"
    text = fmt(at)
    return f"t + {text[1:]}" if text.startswith("-") else f"t − {text}"
