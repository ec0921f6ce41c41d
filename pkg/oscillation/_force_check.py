"""What the layers accept as a force: the one check shared by the numeric and symbolic layers.

:func:`check_force` accepts ``None``, a :class:`~oscillation.Force` whose every term is of a
class in :data:`~oscillation.forcing.ELEMENTARY` and, where a layer allows it, a Python
callable or a sympy expression; :func:`unknown_term` is the error of every dispatch's
default case; :func:`check_harmonic` admits the one force with a steady state.
"""

from __future__ import annotations

import numbers
import sys
from typing import Any

from ._numbers import is_sympy
from .forcing import ELEMENTARY, Force, Harmonic

__all__ = ["check_force", "check_harmonic", "unknown_term"]


def unknown_term(term: object) -> TypeError:
    """The error for a force term of no class in :data:`ELEMENTARY` (every dispatch's default).

    Examples
    --------
    >>> print(unknown_term("wind"))
    force must be a known force class (Impulse, Pulse, Step, Ramp, Harmonic, Sampled) or a
    sum of them, got the term 'wind' (str)
    """
    names = ", ".join(cls.__name__ for cls in ELEMENTARY)
    return TypeError(
        f"force must be a known force class ({names}) or a sum of them, "
        f"got the term {term!r} ({type(term).__name__})"
    )


def check_force(
    force: Any, *, allow_callable: bool = False, allow_expression: bool = False
) -> Any:
    """``force`` itself if every layer can take it, else a TypeError naming ``force``.

    The one check of forces shared by the numeric and the symbolic layer.

    Parameters
    ----------
    force : object
        What the user gave.
    allow_callable : bool
        Also accept a Python callable ``f(t)`` (the numeric layer integrates it).
    allow_expression : bool
        Also accept a sympy expression or a real number (the symbolic layer checks
        what the expression contains).

    Returns
    -------
    Force, callable, sympy expression, number or None
        ``force`` unchanged: ``None`` (no force), a :class:`Force` whose every term is
        of a class in :data:`ELEMENTARY`, or (when allowed) a callable or an expression.

    Raises
    ------
    TypeError
        For a term of an unknown class (:func:`unknown_term`) or anything else.

    Examples
    --------
    >>> from oscillation import Impulse, Step
    >>> check_force(Step() + Impulse(at=1)) == Step() + Impulse(at=1)
    True
    >>> check_force("Step()")
    Traceback (most recent call last):
    ...
    TypeError: force must be a Force (Impulse, Pulse, Step, Ramp, Harmonic, Sampled or a
    sum of them), got the string 'Step()' (strings are never parsed)
    """
    if force is None:
        return None
    if isinstance(force, Force):
        for term in force.terms:
            if not isinstance(term, ELEMENTARY):
                raise unknown_term(term)
        return force
    sympy_value = is_sympy(force)
    if allow_callable and callable(force) and not sympy_value and not isinstance(force, type):
        return force
    if allow_expression and (
        (sympy_value and isinstance(force, sys.modules["sympy"].Expr))
        or (isinstance(force, numbers.Number) and not isinstance(force, bool))
    ):
        return force
    what = f"a Force ({', '.join(cls.__name__ for cls in ELEMENTARY)} or a sum of them)"
    if allow_callable:
        what += " or a Python callable f(t)"
    if allow_expression:
        what += " or a sympy expression of t"
    if isinstance(force, str):
        raise TypeError(
            f"force must be {what}, got the string {force!r} (strings are never parsed)"
        )
    note = ""
    if sympy_value and not allow_expression:
        note = " (a sympy expression is accepted by solve() only)"
    raise TypeError(f"force must be {what}, got {force!r} ({type(force).__name__}){note}")


def check_harmonic(force: object) -> Harmonic:
    """``force`` if it is a :class:`Harmonic` (the one force with a steady state), else raise.

    Examples
    --------
    >>> from oscillation import Step
    >>> check_harmonic(Step())
    Traceback (most recent call last):
    ...
    TypeError: force must be a Harmonic, got Step(amplitude=1, at=0) (Step)
    """
    if not isinstance(force, Harmonic):
        name = Harmonic.__name__
        raise TypeError(f"force must be a {name}, got {force!r} ({type(force).__name__})")
    return force
