"""Live sliders: explore an oscillator in a notebook (as with Maple's Explore, Manipulate).

:func:`explore` returns an :class:`Explorer`, an ipywidgets container that displays
itself in JupyterLab, Jupyter Notebook and VS Code: sliders for ``m``, ``r``, ``k``,
``x0``, ``v0`` (and the force's ``amplitude`` and ``omega``, or the pulse's ``width``),
a time slider ``t``, a figure with the mass-spring drawing at that time, the curve
``x(t)`` and, for a harmonic force, the resonance curves with a marker at the current
``ω``, and a readout of the damping case, ``d``, ``ω0``, ``ζ`` and the steady state.
Every panel shows what the package computes for the sliders' values:
``Oscillator(m, r, k).response(...)`` itself, not an approximation.

Three explorers follow the book's stories: :func:`free` (the four damping cases),
:func:`pulse` (a rectangular pulse of width ``ε`` against the Dirac blow) and
:func:`forced` (a harmonic force through resonance); :func:`explore` picks one from its
arguments and is also reachable as ``explore.free``, ``explore.pulse``, ``explore.forced``.

Needs ipywidgets: ``pip install 'oscillation[notebook]'``. With ipympl as the
matplotlib backend (``%matplotlib widget``) the figure is ipympl's interactive canvas;
otherwise it is drawn by Agg and shown as an image that is replaced on each update.
Only the moving artists are redrawn on an update (the axes are redrawn when their
limits must change), and while a slider is dragged the updates come at most every
``debounce`` seconds; a value set in code updates at once.

Examples
--------
>>> import oscillation as osc
>>> from oscillation.explore import explore
>>> explorer = explore(osc.Oscillator(1, 0.2, 1), x0=2)
>>> sorted(explorer.controls)
['k', 'm', 'r', 't', 'v0', 'x0']
>>> explorer.controls["r"].value = 2  # critical damping: every panel follows
>>> explorer.frame.lines[0]
'critically damped: d = r² − 4mk = 0'
>>> explorer.close()
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from .._docs import fill
from ..forcing import Force, Harmonic, Impulse, Pulse
from ..model import Oscillator
from ._story import Story, forced_story, free_story, general_story, pulse_story

if TYPE_CHECKING:
    from ._widget import Explorer

__all__ = ["Explorer", "explore", "forced", "free", "pulse"]

#: Its doctests build explorers: slow, run by ``make test`` (see ``tests/conftest.py``).
__slow_doctests__ = True

#: How to get ipywidgets, for the ImportError.
EXTRA = "pip install 'oscillation[notebook]'"


def _widget_module() -> Any:
    try:
        from . import _widget
    except ImportError as exc:
        if "ipywidgets" not in str(exc) and getattr(exc, "name", "") != "ipywidgets":
            raise
        raise ImportError(
            f"oscillation.explore needs ipywidgets, from the 'notebook' extra: {EXTRA}"
        ) from exc
    return _widget


def __getattr__(name: str) -> Any:
    """``Explorer`` loads ipywidgets on first use (PEP 562)."""
    if name == "Explorer":
        return _widget_module().Explorer
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _make(story: Story, ranges: Mapping[str, Any] | None, num: int, debounce: float) -> Explorer:
    story = story.with_ranges(ranges)
    if not (isinstance(num, int) and num >= 2):
        raise ValueError(f"num must be an int >= 2, got {num!r}")
    return _widget_module().Explorer(story, num=num, debounce=debounce)


@fill(t_default="about three natural periods, rounded")
def free(
    system: Oscillator | None = None,
    *,
    x0: float = 2,
    v0: float = 0,
    t: float | tuple[float, float] | None = None,
    ranges: Mapping[str, tuple[float, float]] | None = None,
    num: int = 801,
    debounce: float = 0.04,
) -> Explorer:
    """Free motion: drag ``r`` across critical damping and watch the case change.

    Parameters
    ----------
    system : Oscillator, optional
        The starting oscillator (default ``Oscillator(1, 0.2, 1)``, the book's
        underdamped example).
    %(explorer_x0_v0)s
    %(explorer_t)s
    %(explorer_ranges)s
        By default ``r`` runs from 0 to 1.25 times critical damping or more.
    %(explorer_grid)s

    Examples
    --------
    >>> explorer = free()
    >>> explorer.controls["r"].max  # past critical damping r = 2 sqrt(m k) = 2
    2.5
    >>> explorer.close()
    """
    system = Oscillator(1, 0.2, 1) if system is None else system
    return _make(free_story(system, x0, v0, t), ranges, num, debounce)


@fill(t_default="``5 at`` rounded up, 15 when ``at == 0``")
def pulse(
    system: Oscillator | None = None,
    *,
    strength: float = 5,
    width: float = 1,
    at: float = math.pi,
    x0: float = 0,
    v0: float = 0,
    t: float | tuple[float, float] | None = None,
    ranges: Mapping[str, tuple[float, float]] | None = None,
    num: int = 801,
    debounce: float = 0.04,
) -> Explorer:
    """A rectangular pulse ``strength δ_ε(t − at)`` against the blow ``strength δ(t − at)``.

    Drag the width ``ε`` (``controls["width"]``) towards 0: the pulse's response
    approaches the blow's, and the readout gives their largest difference.

    Parameters
    ----------
    system : Oscillator, optional
        The starting oscillator (default ``Oscillator(1, 3, 1)``, the book's chapter 4).
    strength, width, at : float
        The pulse's area, starting width and start (the paper's ``5 δ_ε(t − π)``).
    %(explorer_x0_v0)s
    %(explorer_t)s
    %(explorer_ranges)s
    %(explorer_grid)s

    Examples
    --------
    >>> explorer = pulse()
    >>> explorer.controls["width"].value = 0.1
    >>> explorer.frame.lines[-1]
    'pulse of width ε = 0.1 s against the blow 5 δ(t − 3.142): max |x_ε − x_δ| = 0.2083 m'
    >>> explorer.close()
    """
    system = Oscillator(1, 3, 1) if system is None else system
    story = pulse_story(system, strength, width, at, x0, v0, t)
    return _make(story, ranges, num, debounce)


@fill(t_default="five decay times ``5 / a``, between 6 and 30 periods")
def forced(
    system: Oscillator | None = None,
    *,
    force: Harmonic | None = None,
    x0: float = 0,
    v0: float = 0,
    t: float | tuple[float, float] | None = None,
    ranges: Mapping[str, tuple[float, float]] | None = None,
    num: int = 801,
    debounce: float = 0.04,
) -> Explorer:
    """A harmonic force: drag ``ω`` through resonance, with the transient and the steady state.

    Parameters
    ----------
    system : Oscillator, optional
        The starting oscillator (default ``Oscillator(1, 0.25, 4)``, the book's chapter 5).
    force : Harmonic, optional
        The starting force (default ``Harmonic(amplitude=2, omega=2)``).
    %(explorer_x0_v0)s
    %(explorer_t)s
    %(explorer_ranges)s
    %(explorer_grid)s

    Examples
    --------
    >>> explorer = forced()
    >>> explorer.controls["omega"].value = 1
    >>> explorer.frame.lines[-1]
    'steady state: A = F₀ |H(iω)| = 0.6644 m, φ = arg H(iω) = −0.08314 rad'
    >>> explorer.close()
    """
    system = Oscillator(1, 0.25, 4) if system is None else system
    force = Harmonic(amplitude=2, omega=2) if force is None else force
    return _make(forced_story(system, force, x0, v0, t), ranges, num, debounce)


def explore(
    system: Oscillator | None = None,
    *,
    force: Force | None = None,
    x0: float | None = None,
    v0: float = 0,
    t: float | tuple[float, float] | None = None,
    ranges: Mapping[str, tuple[float, float]] | None = None,
    num: int = 801,
    debounce: float = 0.04,
) -> Explorer:
    """An explorer for ``system`` under ``force``, picked from the arguments.

    No force: :func:`free`; a :class:`~oscillation.Harmonic`: :func:`forced`; a
    :class:`~oscillation.Pulse` or an :class:`~oscillation.Impulse`: :func:`pulse`
    (an impulse starts as a pulse of width ``min(1, at)``, or 1 at ``t = 0``); any
    other force (a step, a sum) stays fixed while the system and the initial state
    are explored.

    Parameters
    ----------
    system : Oscillator, optional
        The starting oscillator (each story has its default).
    force : Force, optional
        The driving force.
    x0 : float, optional
        The starting displacement (default 2 for free motion, else 0).
    v0 : float
        The starting velocity.
    t, ranges, num, debounce
        As in :func:`free`.

    Returns
    -------
    Explorer

    Examples
    --------
    >>> import oscillation as osc
    >>> explorer = explore(osc.Oscillator(1, 0.25, 4), force=osc.Harmonic(2, 2))
    >>> explorer.story.kind, "omega" in explorer.controls
    ('forced', True)
    >>> explorer.close()
    >>> explore.pulse is pulse
    True
    """
    options = {"v0": v0, "t": t, "ranges": ranges, "num": num, "debounce": debounce}
    if force is None:
        return free(system, x0=2 if x0 is None else x0, **options)
    options["x0"] = 0 if x0 is None else x0
    if isinstance(force, Harmonic):
        return forced(system, force=force, **options)
    if isinstance(force, Pulse):
        return pulse(system, strength=force.strength, width=force.width, at=force.at, **options)
    if isinstance(force, Impulse):
        at = float(force.at)
        width = min(1.0, at) if at > 0 else 1.0
        return pulse(system, strength=force.strength, width=width, at=force.at, **options)
    if system is None:
        raise TypeError(f"explore needs a system for the force {force!r}")
    story = general_story(system, force, options.pop("x0"), v0, t)
    return _make(story, ranges, num, debounce)


explore.free = free  # type: ignore[attr-defined]
explore.pulse = pulse  # type: ignore[attr-defined]
explore.forced = forced  # type: ignore[attr-defined]
