"""The bridge to python-control: the oscillator as a ``control.TransferFunction``.

``import control`` happens here, on first use, never at ``import oscillation``.
"""

from __future__ import annotations

from typing import Any

from .model import Oscillator, check_system

__all__ = ["to_control"]


def to_control(system: Oscillator) -> Any:
    """The transfer function from force to displacement, ``1 / (m s^2 + r s + k)``.

    Parameters
    ----------
    system : Oscillator
        The oscillator (its parameters are passed as floats).

    Returns
    -------
    control.TransferFunction
        With numerator ``[1.0]`` and denominator ``[m, r, k]``.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> tf = to_control(Oscillator(2, 0.5, 8))
    >>> tf.num[0][0], tf.den[0][0]
    (array([1.]), array([2. , 0.5, 8. ]))
    >>> float(abs(tf(2j)))  # |H(2i)| = 1 / (r w) at w0 = 2
    1.0
    """
    m, r, k = check_system(system).floats
    import control

    return control.TransferFunction([1.0], [m, r, k])
