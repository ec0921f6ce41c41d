"""Numbers, systems and forces as text, for the titles, labels and captions of pictures.

Shared by :mod:`oscillation.plots` and :mod:`oscillation.animation` (which re-exports
:func:`describe_force`), so that static and animated figures write them alike.

Examples
--------
>>> from fractions import Fraction
>>> from oscillation import Oscillator
>>> fmt(Fraction(1, 5)), fmt(0.25), fmt(3.0)
('1/5', '0.25', '3')
>>> system_text(Oscillator(1, Fraction(1, 5), 1))
'm = 1, r = 1/5, k = 1'
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from ..forcing import Force, Harmonic, Impulse, Pulse, Sampled, Step, unknown_term

if TYPE_CHECKING:
    from ..model import Oscillator

__all__ = ["describe_force", "fmt", "system_text"]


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


def system_text(system: Oscillator) -> str:
    """``"m = ..., r = ..., k = ..."`` for an oscillator.

    Parameters
    ----------
    system : Oscillator
        The oscillator.

    Returns
    -------
    str
        Its three parameters, each written by :func:`fmt`.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> system_text(Oscillator(1, 0.25, 4))
    'm = 1, r = 0.25, k = 4'
    """
    return f"m = {fmt(system.m)}, r = {fmt(system.r)}, k = {fmt(system.k)}"


def describe_force(force: Force | None) -> str:
    """A short readable formula for a force, for titles and captions.

    Parameters
    ----------
    force : Force or None
        One of the force classes, a sum of them, or ``None`` (no force).

    Returns
    -------
    str
        The terms joined by ``" + "`` (``" − "`` before a negative one; ``"0"`` for
        ``None``): an impulse as ``S δ(t − a)``, a pulse as ``S δ_ε(t − a), ε = w``, a
        step as ``A u(t − a)``, a harmonic force as ``F0 cos(ωt)`` or ``F0 sin(ωt + φ)``,
        a sampled force as ``sampled force (N samples on [t0, t1])``.

    Examples
    --------
    >>> import math
    >>> describe_force(Impulse(5, at=math.pi))
    '5 δ(t − π)'
    >>> describe_force(Harmonic(2, 2, kind="sin"))
    '2 sin(2t)'
    >>> import sympy
    >>> describe_force(Harmonic(2, 2, phase=sympy.pi / 3) - Harmonic(1, 3, phase=-math.pi / 2))
    '2 cos(2t + π/3) − 1 cos(3t − 1.5708)'
    >>> describe_force(Sampled([0, 0.5, 2], [1, 2, 0]))
    'sampled force (3 samples on [0, 2])'
    >>> describe_force(None)
    '0'
    """
    if force is None:
        return "0"
    parts = []
    for term in force.terms:
        match term:
            case Impulse():
                parts.append(f"{fmt(term.strength)} δ(t − {fmt(term.at)})")
            case Pulse():
                parts.append(
                    f"{fmt(term.strength)} δ_ε(t − {fmt(term.at)}), ε = {fmt(term.width)}"
                )
            case Step():
                parts.append(f"{fmt(term.amplitude)} u(t − {fmt(term.at)})")
            case Harmonic():
                shift = ""
                if term.phase != 0:
                    phase = fmt(term.phase)
                    shift = f" − {phase[1:]}" if phase.startswith("-") else f" + {phase}"
                parts.append(f"{fmt(term.amplitude)} {term.kind}({fmt(term.omega)}t{shift})")
            case Sampled():
                t0, t1 = fmt(term.times[0]), fmt(term.times[-1])
                parts.append(f"sampled force ({term.times.size} samples on [{t0}, {t1}])")
            case _:
                raise unknown_term(term)
    text = parts[0]
    for part in parts[1:]:  # a negative term is subtracted: "u(t − 0) − 1 u(t − 2)"
        text += f" − {part[1:]}" if part.startswith("-") else f" + {part}"
    return text
