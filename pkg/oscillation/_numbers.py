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
from typing import Any

Number = Any  # int | float | Fraction | numpy scalar | sympy number


def _is_sympy(value: object) -> bool:
    return type(value).__module__.startswith("sympy")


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
    name : str
        The parameter's name, used in the error message.
    value : object
        What the user gave.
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
    if _is_sympy(value):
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


def is_exact(value: Number) -> bool:
    """True for int, Fraction, numpy integers and exact sympy numbers (not floats).

    Examples
    --------
    >>> is_exact(3), is_exact(Fraction(1, 5)), is_exact(0.2)
    (True, True, False)
    """
    if _is_sympy(value):
        return not value.has(sys.modules["sympy"].Float)
    return isinstance(value, numbers.Rational)


def exact(value: Number) -> Fraction | Any:
    """The exact value of a checked number: a Fraction, or an exact sympy number.

    A float is taken at its shortest decimal form, the number that was typed
    (``0.1`` is ``1/10``), so ``Oscillator(1, 0.2, 0.01)`` is critically damped, as
    it is on paper; a sympy Float likewise becomes the Rational of its decimal digits.
    Every layer (the damping case, the numeric core, ``solve()``) uses this one rule.

    Examples
    --------
    >>> exact(0.5), exact(3), exact(0.1)
    (Fraction(1, 2), Fraction(3, 1), Fraction(1, 10))
    """
    if _is_sympy(value):
        sympy = sys.modules["sympy"]
        return sympy.nsimplify(value, rational=True) if value.has(sympy.Float) else value
    if isinstance(value, numbers.Rational):
        return Fraction(int(value.numerator), int(value.denominator))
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
