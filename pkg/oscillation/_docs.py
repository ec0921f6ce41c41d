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
    # -- the pictures --------------------------------------------------------------
    "systems": """\
systems : Oscillator or sequence of Oscillator
    One curve each.""",
    "t_span": """\
t : (start, stop)
    The time span (s).""",
    "ax": """\
ax : Axes, optional
    Where to draw (default: new axes on a new figure).""",
    "returns_axes": """\
Returns
-------
Axes
    ``ax``, or the new axes, with the curves drawn.""",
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
        return text.replace("\n", "\n" + indent)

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
