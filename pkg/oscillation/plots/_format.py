"""Systems and forces as text, for the titles, labels and captions of pictures.

Shared by :mod:`oscillation.plots` and :mod:`oscillation.animation`, so that static and
animated figures write them alike. Numbers are written by ``_numbers.fmt`` and forces by
their own ``str()`` (each force class writes its formula), so a new force class needs
nothing here.

Examples
--------
>>> from fractions import Fraction
>>> from oscillation import Oscillator, Step
>>> fmt(Fraction(1, 5)), fmt(0.25), fmt(3.0)
('1/5', '0.25', '3')
>>> system_text(Oscillator(1, Fraction(1, 5), 1))
'm = 1, r = 1/5, k = 1'
>>> describe_force(3 * Step(at=1))
'3 u(t − 1)'
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .._docs import fill
from .._numbers import fmt as plain_fmt
from .._numbers import shifted

if TYPE_CHECKING:
    from ..forcing import Force
    from ..model import Oscillator

__all__ = ["describe_force", "fmt", "number", "pulse_text", "system_text"]


def fmt(value: object) -> str:
    """A number as a reader writes it (``1/5``, ``0.25``, ``π``), with a true minus sign.

    Parameters
    ----------
    value : int, float, Fraction or sympy number
        The number.

    Examples
    --------
    >>> fmt(-0.5), fmt(2)
    ('−0.5', '2')
    """
    return plain_fmt(value).replace("-", "−")


def number(value: float, spec: str = ".3g") -> str:
    """``format(value, spec)`` with a true minus sign (U+2212), as on the ticks.

    Parameters
    ----------
    value : float
        The number.
    spec : str
        The format specification.

    Examples
    --------
    >>> number(-1.23456), number(2e-5)
    ('−1.23', '2e−05')
    """
    return format(float(value), spec).replace("-", "−")


@fill()
def system_text(system: Oscillator) -> str:
    """``"m = ..., r = ..., k = ..."`` for an oscillator.

    Parameters
    ----------
    %(system)s

    Returns
    -------
    str
        Its three parameters, each written by ``fmt``.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> system_text(Oscillator(1, 0.25, 4))
    'm = 1, r = 0.25, k = 4'
    """
    return f"m = {fmt(system.m)}, r = {fmt(system.r)}, k = {fmt(system.k)}"


def describe_force(force: Force | None) -> str:
    """A short readable formula for a force, for titles and captions: ``str(force)``.

    Parameters
    ----------
    force : Force or None
        A force, a sum of forces, or ``None`` (no force).

    Returns
    -------
    str
        The force's own text (``5 δ(t − π)``, ``2 sin(2t)``, ``2 (t − 1) u(t − 1)``, terms
        joined by ``" + "`` or ``" − "``), or ``"0"`` for ``None``.

    Examples
    --------
    >>> import math
    >>> from oscillation import Harmonic, Impulse
    >>> describe_force(Impulse(5, at=math.pi) + Harmonic(2, 2, kind="sin"))
    '5 δ(t − π) + 2 sin(2t)'
    >>> describe_force(None)
    '0'
    """
    return "0" if force is None else str(force).replace("-", "−")


def pulse_text(at: object) -> str:
    """The rectangular pulse at ``at`` in mathtext: ``$\\delta_\\varepsilon(t - 3)$``.

    Parameters
    ----------
    at : number
        Where the pulse starts.

    Examples
    --------
    >>> pulse_text(3), pulse_text(0)
    ('$\\\\delta_\\\\varepsilon(t - 3)$', '$\\\\delta_\\\\varepsilon(t)$')
    """
    return "$\\delta_\\varepsilon(" + shifted(at).replace("−", "-") + ")$"
