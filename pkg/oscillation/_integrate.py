"""The one numerical path: a Python callable force ``f(t)``, integrated by ``solve_ivp``.

Every force class has an exact closed form (:mod:`oscillation.response`); a callable has
none, so it is integrated with scipy's DOP853 at ``rtol=1e-10``, piece by piece between
the caller's breakpoints (where the force jumps or starts a burst), the state carried
from piece to piece so that no step straddles a breakpoint.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from ._numbers import as_array, check_number

if TYPE_CHECKING:
    from .model import Oscillator

__all__ = ["check_breakpoints", "force_value", "integrate"]


def force_value(force: Callable, s: float) -> float:
    """``force(s)`` as a float: a number, a numpy scalar or a 0-d array (``np.where``)."""
    value = force(s)
    if (
        isinstance(value, (np.ndarray, np.generic))
        and value.ndim == 0
        and value.dtype.kind in "iuf"
    ):
        value = value.item()
    return float(check_number("force(0)" if s == 0 else f"force({s!r})", value))


def check_breakpoints(breakpoints: Any) -> list[float]:
    if breakpoints is None:
        return []
    arr, _ = as_array("breakpoints", breakpoints)
    return sorted(set(arr.reshape(-1).tolist()))


def integrate(
    system: Oscillator,
    t: np.ndarray,
    x0: float,
    v0: float,
    force: Callable,
    want: str,
    options: dict[str, Any],
) -> np.ndarray:
    """The one numerical path: ``solve_ivp`` (DOP853, rtol 1e-10) for a callable force.

    Integrated piece by piece between the sorted breakpoints, the state carried over,
    so that no step straddles a breakpoint.
    """
    from scipy.integrate import solve_ivp

    m, r, k = system.floats
    force_value(force, 0.0)
    flat = t.reshape(-1)
    if flat.size == 0:
        return np.zeros_like(t)
    grid, where = np.unique(flat, return_inverse=True)
    end = float(grid[-1])
    edges = [0.0] + [b for b in options["breakpoints"] if 0.0 < b < end] + [end]
    if end == 0.0:
        edges = []
    values = np.empty((2, grid.size))
    values[:, grid == 0.0] = np.array([[x0], [v0]])
    state = np.array([x0, v0])
    scale = max(1.0, abs(x0), abs(v0))
    extra = {} if options["max_step"] is None else {"max_step": options["max_step"]}

    def rhs(s: float, y: np.ndarray) -> list[float]:
        return [y[1], (force_value(force, s) - r * y[1] - k * y[0]) / m]

    for lo, hi in itertools.pairwise(edges):
        inside = (grid > lo) & (grid <= hi)
        pts = grid[inside] if inside.any() else np.array([hi])
        sol = solve_ivp(
            rhs,
            (lo, hi),
            state,
            method="DOP853",
            t_eval=pts if pts[-1] == hi else np.append(pts, hi),
            rtol=1e-10,
            atol=1e-12 * scale,
            **extra,
        )
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed for the callable force: {sol.message}")
        values[:, inside] = sol.y[:, : int(inside.sum())]
        state = sol.y[:, -1]
    row = values[0 if want == "x" else 1]
    return row[where].reshape(t.shape)
