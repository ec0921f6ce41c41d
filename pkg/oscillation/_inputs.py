"""The inputs of the pictures, checked and made into arrays: systems, time and frequency grids.

numpy only, in the numeric layer, so that any module can read a picture's arguments the
same way: :func:`as_systems` (one Oscillator or a sequence of them), :func:`time_grid`
(a span or the times themselves) and :func:`omega_grid` (a frequency span with the
natural frequency on it).

Examples
--------
>>> omega_grid((1.0, 3.0), 3, m=1, k=4).tolist()  # sqrt(k/m) = 2 is on the grid already
[1.0, 2.0, 3.0]
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .model import Oscillator

__all__ = ["as_systems", "omega_grid", "time_grid"]


def time_grid(t: tuple[float, float] | np.typing.ArrayLike, num: int) -> np.ndarray:
    """``num`` times over the span ``t = (start, stop)``, or the times ``t`` themselves.

    Parameters
    ----------
    t : (float, float) or array_like
        A span ``(start, stop)`` or the times themselves.
    num : int
        How many times in a span.

    Examples
    --------
    >>> time_grid((0, 1), 3).tolist(), time_grid([0.0, 0.5, 2.0], 3).tolist()
    ([0.0, 0.5, 1.0], [0.0, 0.5, 2.0])
    """
    arr = np.asarray(t, dtype=float)
    if arr.shape == (2,):
        return np.linspace(arr[0], arr[1], num)
    return arr


def omega_grid(
    omega: tuple[float, float], num: int, m: Any, k: Any, *, log: bool = False
) -> np.ndarray:
    """``num`` frequencies over ``omega``, plus ``sqrt(k/m)`` when it lies inside.

    With the natural frequency on the grid, a phase curve passes exactly through
    ``-π/2`` there and an amplitude curve of light damping keeps its peak.

    Parameters
    ----------
    omega : (float, float)
        The span ``(low, high)`` (rad/s; ``low > 0`` when ``log``).
    num : int
        How many frequencies, before ``sqrt(k/m)`` is added.
    m, k : number
        The mass and the spring constant.
    log : bool
        Space the frequencies evenly in log (for a log frequency axis).

    Examples
    --------
    >>> omega_grid((1.0, 3.0), 2, m=1, k=4).tolist()
    [1.0, 2.0, 3.0]
    >>> omega_grid((0.1, 10.0), 3, m=1, k=4, log=True).tolist()
    [0.1, 1.0, 2.0, 10.0]
    """
    lo, hi = float(omega[0]), float(omega[1])
    w = np.geomspace(lo, hi, num) if log else np.linspace(lo, hi, num)
    w0 = math.sqrt(float(k) / float(m))
    if w[0] < w0 < w[-1]:
        w = np.union1d(w, [w0])
    return w


def as_systems(systems: Any) -> list[Oscillator]:
    """One Oscillator or a sequence of them, as a list; a TypeError naming ``systems``.

    Parameters
    ----------
    systems : Oscillator or sequence of Oscillator
        What a plotting function was given.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> len(as_systems(Oscillator(1, 2, 1))), len(as_systems([Oscillator(1, 2, 1)] * 2))
    (1, 2)
    >>> as_systems((1, 2, 3))
    Traceback (most recent call last):
    ...
    TypeError: systems must be an Oscillator or a non-empty sequence of them, got (1, 2, 3)
    """
    from collections.abc import Sequence

    from .model import Oscillator

    if isinstance(systems, Oscillator):
        return [systems]
    items = list(systems) if isinstance(systems, Sequence) and not isinstance(systems, str) else []
    if not items or not all(isinstance(s, Oscillator) for s in items):
        raise TypeError(
            f"systems must be an Oscillator or a non-empty sequence of them, got {systems!r}"
        )
    return items
