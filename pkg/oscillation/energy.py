"""The energy of the motion: kinetic, potential, dissipated in the dashpot, work of the force.

Plain numpy on the closed-form responses (no matplotlib): :func:`energies` is what
:func:`oscillation.plots.plot_energy` and the energy bar of
:func:`oscillation.animation.mass_spring` draw.

Examples
--------
>>> import oscillation as osc
>>> e = energies(osc.Oscillator(1, 0, 1), [0.0, 1.0], x0=2)
>>> (e["kinetic"] + e["potential"]).tolist()  # k x0^2 / 2, conserved without damping
[2.0, 2.0]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ._docs import fill
from ._numbers import check_number
from .model import check_system

if TYPE_CHECKING:
    from .forcing import Force
    from .model import Oscillator

__all__ = ["Energy", "energies", "energy"]


def _check_times(t: np.typing.ArrayLike) -> np.ndarray:
    """``t`` as a 1-D float array, non-decreasing from 0; a ValueError naming ``t`` if not."""
    arr = np.asarray(t, dtype=float)
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"t must be a non-empty 1-D sequence of times, got shape {arr.shape}")
    if arr[0] != 0.0:
        raise ValueError(f"t must start at 0, got t[0] = {float(arr[0])!r}")
    if not np.all(np.isfinite(arr)):
        bad = int(np.flatnonzero(~np.isfinite(arr))[0])
        raise ValueError(f"t must be finite, got t[{bad}] = {float(arr[bad])!r}")
    down = np.flatnonzero(np.diff(arr) < 0)
    if down.size:
        i = int(down[0]) + 1
        now, before = float(arr[i]), float(arr[i - 1])
        raise ValueError(
            f"t must be sorted (non-decreasing), got t[{i}] = {now!r} after {before!r}"
        )
    return arr


def _blows(
    system: Oscillator, x0: Any, v0: Any, force: Force | None
) -> list[tuple[float, float, float]]:
    """Each impulse of ``force`` as (time, strength, velocity just after it), in time order."""
    impulses = force.impulses if force is not None else ()
    blows = sorted((float(f.at), float(f.strength)) for f in impulses)
    if not blows:
        return []
    after = system.velocity([at for at, _ in blows], x0=x0, v0=v0, force=force)
    return [(at, j, float(va)) for (at, j), va in zip(blows, after, strict=True)]


def _split_at_blows(
    t: np.ndarray, v: np.ndarray, blows: list[tuple[float, float, float]], m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grid to integrate on: ``t`` plus, at each blow, the velocity just before it.

    A zero-width step there carries the jump, so no trapezoid straddles it. Returns
    the times, the velocities and the index in them of each point of ``t``.
    """
    ta, va, keep = t, v, np.arange(t.size)
    for at, j, v_after in blows:
        if not t[0] < at <= t[-1]:
            continue
        i = int(np.searchsorted(ta, at, side="left"))
        insert_t, insert_v = [at, at], [v_after - j / m, v_after]
        if ta[i] == at:
            insert_t, insert_v = insert_t[:1], insert_v[:1]
        ta = np.insert(ta, i, insert_t)
        va = np.insert(va, i, insert_v)
        keep = np.where(keep >= i, keep + len(insert_t), keep)
    return ta, va, keep


@fill()
def energies(
    system: Oscillator,
    t: np.typing.ArrayLike,
    x0: Any = 0,
    v0: Any = 0,
    force: Force | None = None,
) -> dict[str, np.ndarray]:
    """Kinetic, potential and dissipated energy, and the work done by the force, on ``t``.

    ``kinetic = m v²/2``, ``potential = k x²/2``; ``dissipated = ∫ r v² dt`` and
    ``work = ∫ f v dt`` are integrated by the trapezoidal rule on ``t`` (use a fine
    grid), with the velocity jump of each impulse kept out of the trapezoids; an
    impulse ``J δ(t - a)`` adds ``J`` times the mean of the velocities just before and
    after it to the work.

    Parameters
    ----------
    %(system)s
    t : array_like
        Times, 1-D, sorted (non-decreasing) and starting at 0.
    x0, v0 : number
        Initial state.
    force : Force, optional
        The driving force.

    Returns
    -------
    dict of ndarray
        Keys ``"kinetic"``, ``"potential"``, ``"dissipated"``, ``"work"``.

    Raises
    ------
    TypeError
        When ``system`` is not an :class:`~oscillation.Oscillator`.
    ValueError
        When ``t`` is not 1-D, not sorted, or does not start at 0 (the message names
        the offending value).

    Examples
    --------
    >>> import oscillation as osc
    >>> t = np.linspace(0, 10, 20001)
    >>> e = energies(osc.Oscillator(1, 0.2, 1), t, x0=2)
    >>> total = e["kinetic"] + e["potential"] + e["dissipated"]
    >>> bool(np.allclose(total, 2.0, atol=1e-6))  # k x0^2 / 2 is conserved overall
    True
    >>> energies(osc.Oscillator(1, 0.2, 1), [0.0, 2.0, 1.0], x0=2)
    Traceback (most recent call last):
    ...
    ValueError: t must be sorted (non-decreasing), got t[2] = 1.0 after 2.0
    """
    system = check_system(system)
    t = _check_times(t)
    m, r, k = system.floats
    x = system.response(t, x0=x0, v0=v0, force=force)
    v = system.velocity(t, x0=x0, v0=v0, force=force)
    blows = _blows(system, x0, v0, force)
    ta, va, keep = _split_at_blows(t, v, blows, m)

    def cumulative(values: np.ndarray) -> np.ndarray:
        steps = 0.5 * np.diff(ta) * (values[1:] + values[:-1])
        return np.concatenate(([0.0], np.cumsum(steps)))[keep]

    dissipated = cumulative(r * va**2)
    work = np.zeros_like(t)
    if force is not None:
        work = cumulative(force(ta) * va)
        for at, j, v_after in blows:
            work = work + np.where(t >= at, j * (v_after - 0.5 * j / m), 0.0)
    return {
        "kinetic": 0.5 * m * v**2,
        "potential": 0.5 * k * x**2,
        "dissipated": dissipated,
        "work": work,
    }


@dataclass(frozen=True, eq=False)
class Energy:
    """The energies of a motion on the times ``t`` (J), from :func:`energy`.

    Parameters
    ----------
    t : ndarray
        The times (s), sorted, from 0.
    kinetic, potential : ndarray
        ``m v^2 / 2`` and ``k x^2 / 2``.
    dissipated : ndarray
        ``integral of r v^2 dt`` from 0: the energy the dashpot has turned into heat.
    work : ndarray
        ``integral of f v dt`` from 0: the work the force has done (impulses included).
    initial : float
        ``m v0^2 / 2 + k x0^2 / 2``, the energy of the state just before ``t = 0``.

    Examples
    --------
    >>> import oscillation as osc
    >>> e = energy(osc.Oscillator(1, 0, 1), [0.0, 1.0], x0=2)
    >>> e.total.tolist(), e.balance.tolist()
    ([2.0, 2.0], [0.0, 0.0])
    """

    t: np.ndarray
    kinetic: np.ndarray
    potential: np.ndarray
    dissipated: np.ndarray
    work: np.ndarray
    initial: float

    @property
    def total(self) -> np.ndarray:
        """``kinetic + potential``, the mechanical energy."""
        return self.kinetic + self.potential

    @property
    def balance(self) -> np.ndarray:
        """``kinetic + potential + dissipated - work - initial``: zero up to the quadrature."""
        return self.kinetic + self.potential + self.dissipated - self.work - self.initial


@fill()
def energy(
    system: Oscillator,
    t: np.typing.ArrayLike,
    x0: Any = 0,
    v0: Any = 0,
    force: Force | None = None,
) -> Energy:
    """The energy budget of the motion on ``t``: :func:`energies` with the initial energy.

    Energy is conserved overall: ``kinetic + potential + dissipated = initial + work``
    at every time, up to the trapezoidal rule of ``dissipated`` and ``work``
    (:attr:`Energy.balance` is that difference).

    Parameters
    ----------
    %(system)s
    %(energy_t)s
    x0, v0 : number
        The state just before ``t = 0``: displacement (m) and velocity (m/s).
    force : Force, optional
        The driving force (N).

    Returns
    -------
    Energy
        The arrays on ``t`` and the initial energy.

    Raises
    ------
    TypeError
        When ``system`` is not an :class:`~oscillation.Oscillator`.
    ValueError
        When ``t`` is not 1-D, not sorted, or does not start at 0.

    Examples
    --------
    >>> import oscillation as osc
    >>> t = np.linspace(0, 10, 20001)
    >>> e = energy(osc.Oscillator(1, 0.2, 1), t, x0=2)
    >>> e.initial, bool(np.abs(e.balance).max() < 1e-6)
    (2.0, True)
    """
    parts = energies(system, t, x0=x0, v0=v0, force=force)
    m, _, k = system.floats
    xf = float(check_number("x0", x0))
    vf = float(check_number("v0", v0))
    return Energy(
        t=_check_times(t),
        initial=0.5 * m * vf * vf + 0.5 * k * xf * xf,
        **parts,
    )
