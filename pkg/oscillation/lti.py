"""The bridge to python-control: the oscillator as a ``TransferFunction`` or ``StateSpace``.

``import control`` happens here, on first use, never at ``import oscillation``.
"""

from __future__ import annotations

from typing import Any

from .model import Oscillator, check_system

__all__ = ["to_control"]


def to_control(system: Oscillator, form: str = "tf") -> Any:
    """The oscillator in python-control: force in, displacement out.

    Parameters
    ----------
    system : Oscillator
        The oscillator (its parameters are passed as floats).
    form : {"tf", "ss"}
        ``"tf"``: the transfer function ``1 / (m s^2 + r s + k)``; ``"ss"``: the state-space
        model with the states a student writes, ``(x, v)``: ``A = [[0, 1], [-k/m, -r/m]]``,
        ``B = [[0], [1/m]]``, ``C = [[1, 0]]``, ``D = [[0]]`` (``control.ss`` of the
        transfer function would give a canonical form with other states); the input is
        named ``f``, the output ``x`` and the states ``x`` and ``v``.

    Returns
    -------
    control.TransferFunction or control.StateSpace
        The transfer function has numerator ``[1.0]`` and denominator ``[m, r, k]``.

    Raises
    ------
    ValueError
        For a ``form`` other than ``"tf"`` or ``"ss"``.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> tf = to_control(Oscillator(2, 0.5, 8))
    >>> tf.num[0][0], tf.den[0][0]
    (array([1.]), array([2. , 0.5, 8. ]))
    >>> float(abs(tf(2j)))  # |H(2i)| = 1 / (r w) at w0 = 2
    1.0
    >>> ss = to_control(Oscillator(2, 0.5, 8), "ss")
    >>> ss.A, ss.B.ravel(), ss.C
    (array([[ 0.  ,  1.  ],
           [-4.  , -0.25]]), array([0. , 0.5]), array([[1., 0.]]))
    """
    m, r, k = check_system(system).floats
    if form not in ("tf", "ss"):
        raise ValueError(f"form must be 'tf' or 'ss', got {form!r}")
    import control

    if form == "ss":
        a, b = [[0.0, 1.0], [-k / m, -r / m]], [[0.0], [1.0 / m]]
        names = {"inputs": ["f"], "outputs": ["x"], "states": ["x", "v"]}
        return control.StateSpace(a, b, [[1.0, 0.0]], [[0.0]], **names)
    return control.TransferFunction([1.0], [m, r, k])
