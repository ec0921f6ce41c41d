"""The energy of the motion: kinetic, potential, dissipated in the dashpot, work of the force.

Plain numpy on the closed-form responses (no matplotlib): :func:`energies` is what
:func:`oscillation.plots.plot_energy` and the energy bar of
:func:`oscillation.animation.mass_spring` draw.

The dissipated energy ``∫ r v² dt`` and the work ``∫ f v dt`` are exact to rounding and
do not depend on the grid ``t``, which only says where they are reported: the exact
velocity is integrated by Gauss-Legendre quadrature (16 points) on pieces between the
reported times and the force's knots (where it jumps, kinks or starts), each piece
shorter than 4 over twice the fastest rate of the system and the force, where the
integrands are analytic and the rule is exact to rounding. An impulse ``J δ(t − a)``
does the work ``J (v(a⁻) + v(a⁺))/2`` at its instant. A Python callable force is the
one numerical path: adaptive Gauss-Legendre quadrature of ``solve_ivp``'s velocity
(DOP853, ``rtol=1e-10``), good to about 1e-9 of the energy (a jump in the callable
blurs its step, as in :func:`oscillation.response.response`).

Examples
--------
>>> import oscillation as osc
>>> e = energies(osc.Oscillator(1, 0, 1), [0.0, 1.0], x0=2)
>>> (e["kinetic"] + e["potential"]).tolist()  # k x0^2 / 2, conserved without damping
[2.0, 2.0]
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ._docs import fill
from ._force_check import check_force
from ._integrate import force_value
from ._kernel import consts, fastest
from ._numbers import Number, check_number
from .forcing import Force
from .model import check_system

if TYPE_CHECKING:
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


#: Gauss-Legendre nodes and weights on [-1, 1]: ``_ORDER`` points integrate a polynomial
#: of degree ``2 _ORDER - 1`` exactly.
_ORDER = 16
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(_ORDER)
#: The longest piece, times the fastest rate of the integrand: on such a piece the
#: Gauss-Legendre error of ``e^{lambda s}`` is about ``(|lambda| h / 4 n)^{2n}``, 1e-38.
_REACH = 4.0
#: The most halvings of a piece in the adaptive quadrature of a callable force.
_DEPTH = 30
#: Pieces integrated at once (the nodes of a chunk are one call of the velocity).
_CHUNK = 1 << 14


def _rate(system: Oscillator, force: Any) -> float:
    """The fastest rate of ``r v^2`` and ``f v``: twice the fastest of system and force."""
    frequency = force.frequency if isinstance(force, Force) else 0.0
    return 2.0 * max(fastest(consts(system)), frequency)


def _pieces(
    t: np.ndarray, knots: list[float], rate: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pieces to integrate on: between the times and the knots, each ``<= _REACH/rate``.

    Returns the starts and the ends of the pieces and, for each time of ``t``, the
    number of pieces before it.
    """
    end = float(t[-1])
    edges = np.unique(np.concatenate([t, [b for b in knots if 0.0 < b < end]]))
    gaps = np.diff(edges)
    counts = np.maximum(1, np.ceil(gaps * rate / _REACH)).astype(np.int64)
    gap = np.repeat(np.arange(gaps.size), counts)
    before = np.concatenate(([0], np.cumsum(counts)))
    j = np.arange(before[-1]) - before[gap]
    lo = edges[gap] + gaps[gap] * (j / counts[gap])
    hi = np.where(
        j + 1 == counts[gap], edges[gap + 1], edges[gap] + gaps[gap] * ((j + 1) / counts[gap])
    )
    return lo, hi, before[np.searchsorted(edges, t)]


def _exact_integrals(
    system: Oscillator, t: np.ndarray, x0: Any, v0: Any, force: Force | None
) -> tuple[np.ndarray, np.ndarray]:
    """``dissipated`` and ``work`` on ``t`` for a force class: exact to rounding.

    Gauss-Legendre quadrature of ``r v^2`` and ``f v`` on pieces between the times and
    the force's knots, each short against the fastest rate (where the integrands are
    analytic, so the rule is exact to rounding), with the closed-form velocity and force
    at the nodes; an impulse adds ``J (v- + v+)/2`` to the work at its instant.
    """
    r = system.floats[1]
    lo, hi, at_t = _pieces(t, list(force.knots) if force is not None else [], _rate(system, force))
    parts = np.zeros((2, lo.size))
    for start in range(0, lo.size, _CHUNK):
        a, b = lo[start : start + _CHUNK], hi[start : start + _CHUNK]
        half = 0.5 * (b - a)
        nodes = (a + b)[:, None] * 0.5 + half[:, None] * _NODES
        v = system.velocity(nodes, x0=x0, v0=v0, force=force)
        f = force(nodes) if force is not None else np.zeros_like(nodes)
        parts[0, start : start + _CHUNK] = half * ((r * v * v) @ _WEIGHTS)
        parts[1, start : start + _CHUNK] = half * ((f * v) @ _WEIGHTS)
    totals = np.concatenate((np.zeros((2, 1)), np.cumsum(parts, axis=1)), axis=1)[:, at_t]
    dissipated, work = totals
    for at, j, v_after in _blows(system, x0, v0, force):
        work = work + np.where(t >= at, j * (v_after - 0.5 * j / system.floats[0]), 0.0)
    return dissipated, work


def _gauss(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The Gauss-Legendre nodes of each piece ``[lo, hi]`` (a row each) and its half width."""
    half = 0.5 * (hi - lo)
    return (0.5 * (lo + hi))[:, None] + half[:, None] * _NODES, half


def _numerical_integrals(
    system: Oscillator, t: np.ndarray, x0: Any, v0: Any, force: Callable
) -> tuple[np.ndarray, np.ndarray]:
    """``dissipated`` and ``work`` on ``t`` for a callable force: the one numerical path.

    Adaptive quadrature of ``(r v^2, f v)``: on pieces between the times, each at most
    ``_REACH / rate`` long, the Gauss-Legendre rule of a piece is compared with that of
    its two halves; the halves are kept where they agree to 1e-10 of the integrand's
    size, the others halved again (at most ``_DEPTH`` times). The velocity at all the
    nodes of a round is one call of :func:`~oscillation.response.velocity` with the
    callable (``solve_ivp``, DOP853, rtol 1e-10), the force the callable itself.
    """
    r = system.floats[1]
    lo, hi, at_t = _pieces(t, [], _rate(system, None))
    owner, parts, size = np.arange(lo.size), np.zeros((2, lo.size)), 0.0
    for depth in range(_DEPTH + 1):
        if not lo.size:
            break
        mid = 0.5 * (lo + hi)
        nodes, half = _gauss(np.concatenate([lo, lo, mid]), np.concatenate([hi, mid, hi]))
        v = system.velocity(nodes, x0=x0, v0=v0, force=force)
        f = np.array([force_value(force, s) for s in nodes.ravel().tolist()])
        power = np.stack([r * v * v, f.reshape(nodes.shape) * v])
        size = size or max(float(np.abs(power).max()), 1e-300)
        sums = half * (power @ _WEIGHTS)
        whole, halves = np.split(sums, [lo.size], axis=1)
        halves = halves[:, : lo.size] + halves[:, lo.size :]
        done = np.abs(whole - halves).max(axis=0) <= 1e-10 * size * (hi - lo)
        if depth == _DEPTH:
            done[:] = True
        np.add.at(parts, (slice(None), owner[done]), halves[:, done])
        lo, mid, hi, owner = lo[~done], mid[~done], hi[~done], owner[~done]
        lo, hi, owner = np.concatenate([lo, mid]), np.concatenate([mid, hi]), np.tile(owner, 2)
    totals = np.concatenate((np.zeros((2, 1)), np.cumsum(parts, axis=1)), axis=1)[:, at_t]
    return totals[0], totals[1]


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
    ``work = ∫ f v dt`` from 0 are exact to rounding on any grid, however coarse:
    ``t`` only says where they are reported. They are integrated from the closed-form
    velocity by Gauss-Legendre quadrature on short pieces between the times and the
    force's knots (see the module's notes); an impulse ``J δ(t - a)`` adds ``J`` times
    the mean of the velocities just before and after it to the work. A callable force
    is integrated numerically (the velocity from ``solve_ivp``, ``rtol=1e-10``, then
    adaptive quadrature): about 1e-9 of the energy.

    Parameters
    ----------
    %(system)s
    t : array_like
        Times, 1-D, sorted (non-decreasing) and starting at 0.
    x0, v0 : number
        Initial state.
    force : Force or callable, optional
        The driving force: a force class, a sum of them, or a Python callable ``f(t)``.

    Returns
    -------
    dict of ndarray
        Keys ``"kinetic"``, ``"potential"``, ``"dissipated"``, ``"work"``.

    %(energy_raises)s

    Examples
    --------
    >>> import oscillation as osc
    >>> e = energies(osc.Oscillator(1, 0.2, 1), [0.0, 5.0, 10.0], x0=2)
    >>> total = e["kinetic"] + e["potential"] + e["dissipated"]
    >>> bool(np.allclose(total, 2.0, rtol=0, atol=1e-14))  # k x0^2 / 2, on 3 points
    True
    >>> energies(osc.Oscillator(1, 0.2, 1), [0.0, 2.0, 1.0], x0=2)
    Traceback (most recent call last):
    ...
    ValueError: t must be sorted (non-decreasing), got t[2] = 1.0 after 2.0
    """
    system = check_system(system)
    t = _check_times(t)
    force = check_force(force, allow_callable=True)
    m, _, k = system.floats
    x = system.response(t, x0=x0, v0=v0, force=force)
    v = system.velocity(t, x0=x0, v0=v0, force=force)
    if force is None or isinstance(force, Force):
        dissipated, work = _exact_integrals(system, t, x0, v0, force)
    else:
        dissipated, work = _numerical_integrals(system, t, x0, v0, force)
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
        """``kinetic + potential + dissipated - work - initial``: zero to rounding.

        (About 1e-9 of the energy for a callable force, integrated numerically.)
        """
        return self.kinetic + self.potential + self.dissipated - self.work - self.initial


@fill()
def energy(
    system: Oscillator,
    t: np.typing.ArrayLike,
    x0: Number = 0,
    v0: Number = 0,
    force: Force | Callable[[float], float] | None = None,
) -> Energy:
    """The energy budget of the motion on ``t``: :func:`energies` with the initial energy.

    Energy is conserved overall: ``kinetic + potential + dissipated = initial + work``
    at every time. ``dissipated`` and ``work`` are exact to rounding and independent
    of the grid (see :func:`energies`), so :attr:`Energy.balance`, that difference, is
    zero to rounding on any ``t``, however coarse (about 1e-9 of the energy for a
    callable force, the one numerical path).

    Parameters
    ----------
    %(system)s
    %(energy_t)s
    x0, v0 : number
        The state just before ``t = 0``: displacement (m) and velocity (m/s).
    force : Force or callable, optional
        The driving force (N): a force class, a sum of them, or a Python callable
        ``f(t)`` (integrated numerically).

    Returns
    -------
    Energy
        The arrays on ``t`` and the initial energy.

    %(energy_raises)s

    Examples
    --------
    >>> import oscillation as osc
    >>> e = energy(osc.Oscillator(1, 0.2, 1), [0, 5, 10], x0=2)
    >>> e.initial, bool(np.abs(e.balance).max() < 1e-14)
    (2.0, True)
    >>> e = energy(osc.Oscillator(2, 0.5, 3), [0, 5, 10], x0=1)  # exact on 3 points
    >>> e.dissipated.round(6).tolist()
    [0.0, 1.086388, 1.385266]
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
