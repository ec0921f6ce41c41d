"""The numpydoc text that many docstrings share, written once, and the decorator that inserts it.

After matplotlib's ``_docstring.interpd`` and scipy's ``doccer``: a docstring names a
shared entry of :data:`SHARED` with a placeholder ``%(name)s``, and :func:`fill` replaces
each placeholder when the function is defined, so that ``__doc__`` is complete at import
(for ``help()``, the doctests, ``tests/test_docstrings.py`` and Sphinx's autodoc). Only
the placeholders are touched: braces (LaTeX, dicts) and a lone ``%`` stay as they are.
An entry's lines after the first are indented as the placeholder's line is, so one entry
serves a function (4 spaces) and a method (8). An entry may hold placeholders itself,
filled from the same names (the animations' ``%(fps_key)s``).

Examples
--------
>>> @fill(extra="z : float\\n    A third one.")
... def f(x0, v0, z):
...     '''Summary.
...
...     Parameters
...     ----------
...     %(x0_v0)s
...     %(extra)s
...     '''
>>> print(f.__doc__.strip())
Summary.
<BLANKLINE>
    Parameters
    ----------
    x0, v0 : number
        Initial displacement (m) and velocity (m/s).
    z : float
        A third one.
"""

from __future__ import annotations

import re
import textwrap
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

__all__ = ["SHARED", "fill", "substitute"]

#: The shared entries, each a numpydoc entry (or several) written at indentation 0.
SHARED: dict[str, str] = {
    # -- the checks of the parameters (_numbers.py) --------------------------------------
    "check_name": """\
name : str
    The parameter's name, for the messages.""",
    # -- the oscillator and its motion ---------------------------------------------
    "system": """\
system : Oscillator
    The oscillator.""",
    "x0_v0": """\
x0, v0 : number
    Initial displacement (m) and velocity (m/s).""",
    "force": """\
force : Force, optional
    The driving force (N).""",
    "omega": """\
omega : float or array_like
    Angular frequencies ``w >= 0`` (rad/s), any shape.""",
    "system_omega_parameters": """\
Parameters
----------
%(system)s
%(omega)s""",
    "harmonic_force": """\
force : Harmonic
    The periodic force, ``F0 cos(w t + phi)`` or ``F0 sin(w t + phi)``.""",
    "peak_F0": """\
F0 : number
    The force amplitude (N; its sign does not matter).""",
    "times": """\
t : array_like
    Times ``>= 0`` (s).""",
    # -- the time responses (response.py and the oscillator's methods) -------------
    "response_t": """\
t : float or array_like
    Times ``t >= 0`` (s), any shape; a scalar gives a scalar.""",
    "response_x0_v0": """\
x0, v0 : number
    The initial displacement (m) and velocity (m/s), just before ``t = 0``: an
    impulse at ``t = 0`` adds to ``v0``.""",
    "response_force": """\
force : Force, callable or None
    An :class:`~oscillation.Impulse`, :class:`~oscillation.Pulse`,
    :class:`~oscillation.Step`, :class:`~oscillation.Harmonic`,
    :class:`~oscillation.Sampled`, a sum or multiple of them, or a Python callable
    ``f(t)`` of one float returning a real number (a numpy scalar or a 0-d array
    such as ``np.where(...)`` too). The force classes have exact closed forms; a
    callable is integrated numerically (``solve_ivp``, DOP853, ``rtol=1e-10``),
    the only non-exact path. The integrator sees the callable only where it
    steps: a force that is nonzero only on an interval shorter than its step
    (``lambda t: 100.0 if 5 <= t < 5.01 else 0.0``) can be missed entirely, and
    a jump blurs the steps around it. Give ``breakpoints`` (or ``max_step``) for
    such a callable, or better an exact force: :class:`~oscillation.Pulse`,
    :class:`~oscillation.Step` or, for measured data, :class:`~oscillation.Sampled`.""",
    "callable_keywords": """\
max_step : float, keyword-only
    For a callable force only: the largest step of ``solve_ivp`` (no limit by
    default).
breakpoints : array_like, keyword-only
    For a callable force only: times (``>= 0``) where it jumps or starts a burst;
    the integration restarts at each, so that no step straddles one.""",
    # -- the damping ratio identified (identify.py) ------------------------------------
    "zeta_returns": """\
Returns
-------
float
    ``zeta`` in ``[0, 1)``.""",
    # -- the energy on a grid (energy.py) --------------------------------------------
    "energy_t": """\
t : array_like
    Times, 1-D, sorted (non-decreasing) and starting at 0 (s).""",
    "energy_raises": """\
Raises
------
TypeError
    When ``system`` is not an :class:`~oscillation.Oscillator`.
ValueError
    When ``t`` is not 1-D, not finite, not sorted, or does not start at 0 (the
    message names ``t`` and the offending value).""",
    # -- the step response (stepinfo.py, the step plot) ------------------------------
    "step_levels": """\
amplitude : number
    The height of the step (N), nonzero.
settling : number
    The settling band as a fraction of ``|x_ss|``, ``0 < settling < 1``.
rise : (number, number)
    The two levels of the rise time, fractions of ``x_ss`` with
    ``0 < rise[0] < rise[1] <= 1``.""",
    # -- the pulse against the impulse (convergence.py, its plot and animation) -------
    "pulse_at": """\
at : float
    Start of the pulse, time of the impulse.""",
    "pulse_strength": """\
strength : float
    Area of the pulse, strength of the impulse.""",
    "pulse_t_max": """\
t_max : float, optional
    End of the time span (default ``5 at``, or 15 when ``at == 0``).""",
    # -- the symbolic layer ----------------------------------------------------------
    "sympy_force": """\
force : Force or sympy expression, optional
    The driving force (N): a force class, a sum of them, or a sympy expression in ``t``.""",
    "delta_eps_at_width": """\
at : number or sympy expression
    The start ``a`` of the pulse (default the symbol :data:`a`).
width : number or sympy expression
    Its width ``eps > 0`` (default the symbol :data:`eps`).""",
    "symbolic_system": """\
system : Oscillator or None
    The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.""",
    "symbolic_mrk": """\
m, r, k : number or sympy expression, optional
    Replace the system's mass, damping or spring constant.""",
    "symbolic_w": """\
w : number or sympy expression
    The angular frequency; default the symbol :data:`omega`.""",
    "delta_eps_parameters": """\
Parameters
----------
%(delta_eps_at_width)s""",
    # -- the pictures --------------------------------------------------------------
    "systems": """\
systems : Oscillator or sequence of Oscillator
    One curve each.""",
    "t_span": """\
t : (start, stop)
    The time span (s).""",
    "num_omega": """\
num : int
    Points per curve when ``omega`` is a span.""",
    "ax": """\
ax : Axes, optional
    Where to draw (default: new axes on a new figure).""",
    "ax_num_returns": """\
%(ax)s
num : int
    %(num_points)s

%(returns_axes)s""",
    "ax_num_omega_returns": """\
%(ax)s
%(num_omega)s

%(returns_axes)s""",
    "returns_axes": """\
Returns
-------
Axes
    ``ax``, or the new axes, with the curves drawn.""",
    # -- the explorers' builders (``%(t_default)s``: the story's time span) -----------
    "explorer_x0_v0": """\
x0, v0 : float
    The starting initial state.""",
    "explorer_t": """\
t : float or (0, T), optional
    The time span (default %(t_default)s).""",
    "explorer_ranges": """\
ranges : dict of str to (min, max), optional
    Slider ranges to use instead of those chosen from the starting values.""",
    "explorer_grid": """\
num : int
    Points on the time grid.
debounce : float
    Seconds between updates while a slider is dragged.

Returns
-------
Explorer""",
    # -- the animations' classes: their handles, given by keyword ------------------
    "animation_handles": """\
Its constructor is :class:`Animation`'s, the handles below given by keyword.

Attributes
----------""",
    "curves_t": """\
t : ndarray
    The time grid of the curves.""",
    # -- the animations' methods: the frame they take, the animation of their examples --
    "frame_index": """\
i : int
    The frame's index (negative counts from the end).""",
    "animation_example": """\
Examples
--------
>>> from oscillation import Oscillator, animation
>>> anim = animation.resonance_sweep(Oscillator(1, 0.5, 4), [0.5, 1.0], dpi=20)""",
    # -- the animations (``%(fps_key)s``: the builder's entry of the defaults table) --
    "animation_keywords": """\
fps : float, optional
    Playback rate, frames per second (default ``defaults["%(fps_key)s"]``, see :data:`defaults`).
dpi : float, optional
    Resolution (default ``defaults["dpi"]``); the picture, ``defaults["figsize"]``
    inches (taller with more panels), sits above a blank band for the video's controls.
title : str, optional
    The title drawn (default: what the animation shows, with the system).
caption : str, optional
    Alternative text (default: a description of the animation).
number : int, optional
    The paper's figure number, when this is one of its figures.""",
}

_PLACEHOLDER = re.compile(r"%\((\w+)\)s")


def substitute(doc: str, entries: Mapping[str, str]) -> str:
    """``doc`` with each placeholder ``%(name)s`` replaced by ``entries[name]``.

    Parameters
    ----------
    doc : str
        A docstring.
    entries : mapping of str to str
        The texts by name, each at indentation 0; its second and later lines are
        indented as the line of its placeholder is.

    Returns
    -------
    str

    Raises
    ------
    KeyError
        For a placeholder that names no entry (a typo is found at import).

    Examples
    --------
    >>> print(substitute("    a\\n    %(two)s, {b}", {"two": "1\\n2"}))
        a
        1
        2, {b}
    """

    def replace(match: re.Match[str]) -> str:
        name = match[1]
        if name not in entries:
            raise KeyError(f"no shared docstring text named {name!r}")
        line_start = doc.rfind("\n", 0, match.start()) + 1
        line = doc[line_start : match.start()]
        indent = line[: len(line) - len(line.lstrip())]
        text = substitute(textwrap.dedent(entries[name]).strip("\n"), entries)
        first, *rest = text.split("\n")
        return "\n".join([first, *(indent + line if line else line for line in rest)])

    return _PLACEHOLDER.sub(replace, doc)


def fill(**entries: str) -> Callable[[F], F]:
    """A decorator: the placeholders of a docstring filled from :data:`SHARED` and ``entries``.

    Parameters
    ----------
    **entries : str
        More texts by name, for this docstring only (they win over :data:`SHARED`).

    Examples
    --------
    >>> @fill()
    ... def g(ax=None):
    ...     '''Summary.
    ...
    ...     Parameters
    ...     ----------
    ...     %(ax)s
    ...     '''
    >>> "Where to draw" in g.__doc__
    True
    """
    table = {**SHARED, **entries}

    def decorate(func: F) -> F:
        if func.__doc__:  # None under python -OO
            func.__doc__ = substitute(func.__doc__, table)
        return func

    return decorate
