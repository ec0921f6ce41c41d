"""The one table of the animations' defaults, after python-control's ``config.defaults``.

Every builder of :mod:`oscillation.animation` takes ``fps=None``, ``dpi=None`` (and
:func:`~oscillation.animation.mass_spring` ``frames=None``) and reads this table when a
value is ``None``; so do :func:`oscillation.figures.figure` and the command line
(``python -m oscillation``). The table is a plain dict: change an entry by assignment
and :func:`reset_defaults` puts every entry back.

Examples
--------
>>> defaults["fps"], defaults["sweep.fps"], defaults["frames"]
(15.0, 8.0, 150)
"""

from __future__ import annotations

from typing import Any

from .._numbers import check_number

__all__ = ["defaults", "frame_rate", "reset_defaults"]

_FACTORY: dict[str, Any] = {
    # Frames per second of an animation in time (the mass on its spring) and the base's.
    "fps": 15.0,
    # The pulse tending to the impulse: one width per frame, a little slower.
    "pulse.fps": 10.0,
    # The sweeps, the blows and the beats show one whole curve per frame: slower still,
    # so that each curve can be read.
    "sweep.fps": 8.0,
    # Frames of an animation in time (mass_spring, the paper's figures, the command line).
    "frames": 150,
    # Dots per inch: at 100 a frame is shown at its own size in the book.
    "dpi": 100,
    # Width and height (inches) of the picture above the band for the video's controls;
    # the builders with more panels make it taller.
    "figsize": (6.4, 4.0),
    # The shape of every animation's picture: None keeps each builder's height; "16:9"
    # (for slides) makes the picture 9/16 of its width, whatever the builder asks.
    "aspect": None,
}

#: The animations' defaults, read by every builder when a keyword is ``None``.
#:
#: ``"fps"`` (frames per second of :func:`~oscillation.animation.mass_spring` and of a
#: bare :class:`~oscillation.animation.Animation`), ``"pulse.fps"``
#: (:func:`~oscillation.animation.pulse_convergence`), ``"sweep.fps"`` (the sweeps,
#: :func:`~oscillation.animation.blows` and :func:`~oscillation.animation.beats_sweep`,
#: which show one curve per frame), ``"frames"``, ``"dpi"``, ``"figsize"`` and
#: ``"aspect"`` (``None``, or ``"16:9"`` for slides: every picture 9/16 of its width).
defaults: dict[str, Any] = dict(_FACTORY)


def reset_defaults() -> None:
    """Put every entry of :data:`defaults` back to its original value.

    Examples
    --------
    >>> import oscillation as osc
    >>> from oscillation.animation import defaults, mass_spring, reset_defaults
    >>> defaults["fps"] = 30
    >>> mass_spring(osc.Oscillator(1, 0, 1), x0=1, frames=2, dpi=20).fps
    30.0
    >>> reset_defaults()
    >>> defaults["fps"]
    15.0
    """
    defaults.clear()
    defaults.update(_FACTORY)


def frame_rate(fps: float | None, key: str = "fps") -> float:
    """``fps``, or the table's entry ``key`` when it is ``None``.

    Parameters
    ----------
    fps : float or None
        The frame rate given.
    key : str
        The table's entry: ``"fps"``, ``"pulse.fps"`` or ``"sweep.fps"``.

    Examples
    --------
    >>> frame_rate(None, "sweep.fps"), frame_rate(24)
    (8.0, 24.0)
    """
    value = defaults[key] if fps is None else fps
    return float(check_number("fps", value, positive=True))
