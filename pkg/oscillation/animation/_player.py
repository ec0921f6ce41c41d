"""The animation player: a figure, its moving artists and a frame function, blitted.

:class:`Animation` is the engine under every animation of the package (the concrete
ones are in :mod:`oscillation.animation`). Frames are rendered by drawing the static
background once and then, per frame, restoring it and drawing only the moving
artists (``copy_from_bbox`` / ``restore_region`` / ``draw_artist``). Each moving
artist lies above everything static in its Axes, so the pixels are those of a full
redraw of the same state (:meth:`Animation.redraw_frame`; the tests compare).

In a notebook an animation shows itself as an H.264 video with play, pause and
scrubbing (ffmpeg from the ``imageio-ffmpeg`` package, see :func:`find_ffmpeg`), or,
when no ffmpeg is found, as matplotlib's frame-by-frame ``to_jshtml`` player.
:meth:`Animation.save` writes ``.mp4``, ``.gif`` or ``.webp`` files.

Examples
--------
>>> from oscillation.plots import new_figure
>>> fig = new_figure((2.0, 1.0), dpi=20)
>>> ax = fig.add_axes((0, 0, 1, 1), xlim=(0, 2), ylim=(0, 2))
>>> (dot,) = ax.plot([0], [0], "o", zorder=10)
>>> anim = Animation(fig, lambda i: dot.set_data([i], [i]), [dot], times=[0.0, 0.5, 1.0])
>>> anim
<Animation: 3 frames, 40x20 px, 15 fps>
>>> bool(np.array_equal(anim.frame(2), anim.redraw_frame(2)))
True
"""

from __future__ import annotations

import base64
import contextlib
import html
import os
import subprocess
import sys
import tempfile
from collections.abc import Callable, Iterable, Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from .._docs import fill
from .._optional import require
from ._defaults import frame_rate

if TYPE_CHECKING:
    from matplotlib.animation import FuncAnimation
    from matplotlib.figure import Figure

#: Its doctests render and encode videos: slow, run by ``make test`` (see ``tests/conftest.py``).
__slow_doctests__ = True

__all__ = ["PROGRESS_FRAMES", "VIDEO_OPTIONS", "Animation", "Panel", "compose", "find_ffmpeg"]

#: Embedded videos are encoded with these ffmpeg settings (H.264, 4:2:0, web-friendly).
VIDEO_OPTIONS = ("-c:v", "libx264", "-preset", "veryfast", "-crf", "30", "-pix_fmt", "yuv420p")


def find_ffmpeg() -> str | None:
    """The path of an ffmpeg executable, or ``None`` when there is none.

    ``OSCILLATION_FFMPEG`` overrides the search (an empty value means "none", which
    is how the tests exercise the frame-by-frame fallback); otherwise the binary
    shipped by the ``imageio-ffmpeg`` package is used.

    Returns
    -------
    str or None
        The executable to run, or ``None`` when ``OSCILLATION_FFMPEG`` is empty, or
        unset and ``imageio-ffmpeg`` has no binary for this platform.

    Examples
    --------
    >>> path = find_ffmpeg()
    >>> path is None or Path(path).exists()
    True
    """
    override = os.environ.get("OSCILLATION_FFMPEG")
    if override is not None:
        return override or None
    try:
        import imageio_ffmpeg
    except ImportError:  # pragma: no cover - it is a dependency
        return None
    try:
        return imageio_ffmpeg.get_ffmpeg_exe()
    except RuntimeError:  # pragma: no cover - no binary for this platform
        return None


class Animation:
    """A figure, its moving artists and a frame function: renders, embeds and saves.

    Everything it needs comes through the constructor. The builders of
    :mod:`oscillation.animation` return subclasses
    (:class:`~oscillation.animation.MassSpringAnimation`,
    :class:`~oscillation.animation.PulseAnimation`,
    :class:`~oscillation.animation.SweepAnimation`, ...) that declare their handles on
    what they draw as class annotations; the constructor keeps each handle given by
    keyword as the attribute of that name.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        The figure, with an Agg canvas (e.g. :func:`oscillation.animation.animation_figure`,
        which keeps a blank band at the bottom for the video's controls: ``band``, its
        height in pixels, which the book's video keeps and files leave out). A layout
        engine, if it has one, is run once here, in the state of frame 0, and then
        removed, so that every frame has the same layout.
    update : callable
        ``update(i)`` puts the moving artists in the state of frame ``i``; it is called
        here with ``i = 0``.
    moving : sequence of Artist
        The artists ``update`` changes, in drawing order (increasing z-order, each
        above every static artist of its Axes); they are marked animated here.
    times : array_like, optional
        The time of each frame: simulated time for a mass-spring animation, play time
        otherwise; its length is the number of frames. Default: the play time
        ``arange(len(parameter)) / fps``.
    fps : float, optional
        Frames per second when played (default ``defaults["fps"]``).
    parameter : array_like, optional
        What changes from frame to frame (time, pulse width, damping constant); default
        ``times``.
    parameter_name : str
        Its name (``"t"``, ``"eps"``, ``"r"``).
    title : str, optional
        The title drawn (kept, not drawn here).
    caption : str
        Alternative text: what the animation shows.
    number : int, optional
        The paper's figure number, when the animation is one of the paper's figures
        (:func:`oscillation.figures.figure` passes it).
    **handles
        A subclass's handles, each declared as a class annotation of the subclass.

    Examples
    --------
    >>> from oscillation import Oscillator, animation
    >>> anim = animation.resonance_sweep(Oscillator(1, 0.5, 4), [0.25, 0.5, 1.0], dpi=30)
    >>> anim.parameter_name, anim.parameter.tolist(), anim.dpi
    ('r', [0.25, 0.5, 1.0], 30.0)
    >>> bool(np.array_equal(anim.frame(1), anim.redraw_frame(1)))
    True
    """

    def __init__(
        self,
        figure: Figure,
        update: Callable[[int], None],
        moving: Sequence[Any],
        times: np.typing.ArrayLike | None = None,
        *,
        fps: float | None = None,
        parameter: np.typing.ArrayLike | None = None,
        parameter_name: str = "t",
        title: str | None = None,
        caption: str = "",
        number: int | None = None,
        **handles: Any,
    ) -> None:
        self.figure = figure
        self._update = update
        self.moving = list(moving)
        self.fps = frame_rate(fps)
        if times is None:
            times = np.arange(len(np.asarray(parameter))) / self.fps
        self.times = np.asarray(times, dtype=float)
        self.parameter = self.times if parameter is None else np.asarray(parameter, dtype=float)
        self.parameter_name = parameter_name
        self.title = title
        self.caption = caption
        self.number = number
        self._set_handles(handles)
        self._background: Any = None
        self._frames: list[np.ndarray] | None = None
        self._html: str | None = None
        update(0)
        self.band = _fix_layout(figure, self.moving)
        for artist in self.moving:
            artist.set_animated(True)
            artist.set_in_layout(False)

    def _set_handles(self, handles: dict[str, Any]) -> None:
        """Keep each handle as its attribute; a name the class does not declare is an error."""
        declared = {
            name for cls in type(self).__mro__ if cls is not Animation
            for name in vars(cls).get("__annotations__", {})
        }  # fmt: skip
        for name, value in handles.items():
            if name not in declared:
                raise TypeError(f"{type(self).__name__} has no handle {name!r}")
            setattr(self, name, value)

    @property
    def dpi(self) -> float:
        """The resolution of the frames (dots per inch), the figure's.

        Examples
        --------
        >>> from oscillation import Oscillator, animation
        >>> animation.resonance_sweep(Oscillator(1, 0.5, 4), [0.5], dpi=20).dpi
        20.0
        """
        return float(self.figure.dpi)

    # -- basic facts ------------------------------------------------------------------
    @property
    @fill()
    def frame_count(self) -> int:
        """The number of frames.

        %(animation_example)s
        >>> anim.frame_count
        2
        """
        return len(self.times)

    def __len__(self) -> int:
        return self.frame_count

    @property
    @fill()
    def size(self) -> tuple[int, int]:
        """``(width, height)`` of a frame in pixels.

        %(animation_example)s
        >>> anim.size  # 6.4 x 4 inches at 20 dpi, and the band for the video's controls
        (128, 124)
        """
        w, h = self.figure.canvas.get_width_height()
        return int(w), int(h)

    @property
    @fill()
    def picture_size(self) -> tuple[int, int]:
        """``(width, height)`` in pixels of a saved file's frame: the picture, no band.

        The blank band for the browser's controls (``band`` pixels at the bottom)
        belongs to the book's embedded video only.

        %(animation_example)s
        >>> anim.picture_size, anim.band
        ((128, 80), 44)
        """
        w, h = self.size
        return w, h - self.band

    def _picture(self, i: int) -> np.ndarray:
        """Frame ``i`` without the band: the rows of the picture (RGB)."""
        return self.frame(i)[: self.size[1] - self.band]

    def __repr__(self) -> str:
        w, h = self.size
        return f"<Animation: {self.frame_count} frames, {w}x{h} px, {self.fps:g} fps>"

    # -- rendering ------------------------------------------------------------------------
    @fill()
    def set_frame(self, i: int) -> None:
        """Put the moving artists in the state of frame ``i`` (nothing is drawn).

        Parameters
        ----------
        %(frame_index)s

        %(animation_example)s
        >>> anim.set_frame(1)
        >>> anim.moving[2].get_text()
        'r = 1.00 N s/m'
        """
        n = self.frame_count
        if not -n <= i < n:
            raise IndexError(f"frame index {i} out of range for {n} frames")
        self._update(i % n)

    def _draw_background(self) -> None:
        canvas = self.figure.canvas
        canvas.draw()  # animated (moving) artists are skipped
        self._background = canvas.copy_from_bbox(self.figure.bbox)

    def _blit(self, i: int) -> memoryview:
        if self._background is None:
            self._draw_background()
        self.set_frame(i)
        canvas = self.figure.canvas
        canvas.restore_region(self._background)
        for artist in self.moving:
            self.figure.draw_artist(artist)
        return canvas.buffer_rgba()

    @fill()
    def frame(self, i: int) -> np.ndarray:
        """Frame ``i`` as an ``(height, width, 3)`` uint8 RGB array, rendered by blitting.

        Parameters
        ----------
        %(frame_index)s

        %(animation_example)s
        >>> anim.frame(-1).shape, anim.frame(0).dtype  # 80 px and the 44 px controls band
        ((124, 128, 3), dtype('uint8'))
        """
        if self._frames is not None:
            return self._frames[i]
        return np.asarray(self._blit(i))[..., :3].copy()

    @fill()
    def iter_frames(self) -> Iterator[np.ndarray]:
        """Every frame in order (RGB arrays), rendered by blitting.

        %(animation_example)s
        >>> sum(1 for _ in anim.iter_frames())
        2
        """
        for i in range(self.frame_count):
            yield self.frame(i)

    @property
    @fill()
    def frames(self) -> list[np.ndarray]:
        """All frames as RGB arrays (rendered once, then kept).

        %(animation_example)s
        >>> len(anim.frames), anim.frames[0] is anim.frame(0)
        (2, True)
        """
        if self._frames is None:
            self._frames = list(self.iter_frames())
        return self._frames

    @contextlib.contextmanager
    @fill()
    def full_redraw(self) -> Iterator[None]:
        """Within this context the moving artists are ordinary: a full draw shows them.

        %(animation_example)s
        >>> with anim.full_redraw():
        ...     anim.moving[0].get_animated()
        False
        >>> anim.moving[0].get_animated()
        True
        """
        for artist in self.moving:
            artist.set_animated(False)
        try:
            yield
        finally:
            for artist in self.moving:
                artist.set_animated(True)

    @fill()
    def redraw_frame(self, i: int) -> np.ndarray:
        """Frame ``i`` rendered by matplotlib's full redraw (slow; for comparisons).

        Parameters
        ----------
        %(frame_index)s

        %(animation_example)s
        >>> bool(np.array_equal(anim.redraw_frame(0), anim.frame(0)))
        True
        """
        self.set_frame(i)
        with self.full_redraw():
            self.figure.canvas.draw()
            out = np.asarray(self.figure.canvas.buffer_rgba())[..., :3].copy()
        self._background = None  # the canvas now holds the moving artists
        return out

    @fill()
    def to_funcanimation(self) -> FuncAnimation:
        """The same animation as a matplotlib ``FuncAnimation`` that redraws everything.

        Save or render it inside :meth:`full_redraw` (otherwise the moving artists,
        being animated, are left out of each full draw).

        %(animation_example)s
        >>> with anim.full_redraw():
        ...     html = anim.to_funcanimation().to_jshtml()
        >>> html.count("data:image/png;base64,")
        2
        """
        from matplotlib.animation import FuncAnimation

        self._background = None
        return FuncAnimation(
            self.figure,
            self._update,
            frames=self.frame_count,
            interval=1000.0 / self.fps,
            blit=False,
            repeat=False,
            cache_frame_data=False,
        )

    # -- encoding -----------------------------------------------------------------------
    def _encode(
        self,
        path: Path,
        options: Sequence[str],
        fps: float,
        order: Iterable[int] | None = None,
        band: bool = True,
    ) -> None:
        from matplotlib.colors import to_hex

        ffmpeg = find_ffmpeg()
        if ffmpeg is None:
            raise RuntimeError(
                "no ffmpeg found: install the imageio-ffmpeg package (or set "
                "OSCILLATION_FFMPEG) to write videos, or save as .gif/.webp"
            )
        w, h = self.size if band else self.picture_size
        cached = self._frames is not None
        cmd = [
            ffmpeg,
            "-y",
            "-loglevel",
            "error",
            "-f",
            "rawvideo",
            "-pix_fmt",
            "rgb24" if cached else "rgba",
            "-s",
            f"{w}x{h}",
            "-r",
            f"{fps:g}",
            "-i",
            "pipe:0",
            "-vf",
            f"pad=ceil(iw/2)*2:ceil(ih/2)*2:color=0x{to_hex(self.figure.get_facecolor())[1:]}",
            *options,
            "-movflags",
            "+faststart",
            str(path),
        ]
        with subprocess.Popen(
            cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
        ) as proc:
            assert proc.stdin is not None
            assert proc.stderr is not None
            try:
                for i in range(self.frame_count) if order is None else order:
                    data = self._frames[i] if cached else np.asarray(self._blit(i))
                    proc.stdin.write(np.ascontiguousarray(data[:h]))
            except BrokenPipeError:
                pass
            finally:
                proc.stdin.close()
            err = proc.stderr.read().decode(errors="replace")
            code = proc.wait()
        if code != 0:
            raise RuntimeError(f"ffmpeg failed: {err.strip()}")

    @fill()
    def to_mp4(self, fps: float | None = None) -> bytes:
        """The animation as H.264 MP4 bytes (``VIDEO_OPTIONS``; needs ffmpeg).

        Parameters
        ----------
        fps : float, optional
            Frames per second (default: the animation's own).

        %(animation_example)s
        >>> find_ffmpeg() is None or anim.to_mp4()[4:8] == b"ftyp"
        True
        """
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp, "animation.mp4")
            self._encode(path, VIDEO_OPTIONS, fps or self.fps)
            return path.read_bytes()

    @fill()
    def to_html5_video(self) -> str:
        """A ``<video controls>`` element with the MP4 embedded as base64.

        Raises ``ValueError`` when the video exceeds ``animation.embed_limit`` (MB).

        %(animation_example)s
        >>> find_ffmpeg() is None or anim.to_html5_video().startswith("<video controls")
        True
        """
        import matplotlib as mpl

        data = self.to_mp4()
        limit = float(mpl.rcParams["animation.embed_limit"]) * 1024 * 1024
        if len(data) > limit:
            raise ValueError(
                f"the video is {len(data)} bytes, more than animation.embed_limit "
                f"({limit:.0f} bytes); raise that rcParam (in MB) to embed it"
            )
        w, h = self.size
        label = html.escape(self.caption or "animation")
        b64 = base64.b64encode(data).decode("ascii")
        return (
            f'<video controls loop muted playsinline preload="auto" width="{w}" '
            f'height="{h}" aria-label="{label}" title="{label}">\n'
            f'<source type="video/mp4" src="data:video/mp4;base64,{b64}">\n'
            f"{label}\n</video>"
        )

    @fill()
    def to_jshtml(self) -> str:
        """matplotlib's frame-by-frame HTML player (``FuncAnimation.to_jshtml``).

        ``animation.embed_limit`` is raised explicitly, for this call only, to what the
        frames need, and the result is checked to hold every frame: matplotlib would
        otherwise drop the frames past the limit with only a log message.

        %(animation_example)s
        >>> anim.to_jshtml().count("data:image/png;base64,")
        2
        """
        import io

        import matplotlib as mpl

        self.set_frame(0)
        with self.full_redraw():
            buf = io.BytesIO()
            self.figure.savefig(buf, format="png")
        estimate = 1.5 * self.frame_count * len(base64.encodebytes(buf.getvalue())) / 2**20
        found = 0
        for _ in range(2):  # a second try sized from the first, should frames grow
            limit = max(float(mpl.rcParams["animation.embed_limit"]), estimate + 1.0)
            with mpl.rc_context({"animation.embed_limit": limit}), self.full_redraw():
                html = self.to_funcanimation().to_jshtml(fps=self.fps, default_mode="once")
            self._background = None
            found = html.count("data:image/png;base64,")
            if found == self.frame_count:
                return html
            estimate = 2.0 * limit * self.frame_count / max(found, 1)
        raise RuntimeError(
            f"the HTML player holds {found} of {self.frame_count} frames: "
            "animation.embed_limit was exceeded"
        )

    def _repr_html_(self) -> str:
        if self._html is None:
            self._html = self.to_html5_video() if find_ffmpeg() else self.to_jshtml()
        return self._html

    def save(
        self,
        path: str | os.PathLike[str],
        fps: float | None = None,
        *,
        progress: bool | None = None,
    ) -> Path:
        """Write the animation to ``path``: ``.mp4`` (H.264), ``.gif`` or ``.webp``.

        A file holds the picture only (:attr:`picture_size`, for slides and players
        of its own): the blank band for the browser's controls is the book's embedded
        video's (:meth:`to_html5_video`), not the file's.

        Parameters
        ----------
        path : str or PathLike
            Output file; the suffix chooses the format.
        fps : float, optional
            Playback rate (default :attr:`fps`).
        progress : bool, optional
            Show a progress bar (tqdm, on standard error). By default it is shown for
            more than ``PROGRESS_FRAMES`` (20) frames when standard error is a terminal.

        Returns
        -------
        pathlib.Path
            The path written.

        Examples
        --------
        >>> import tempfile, oscillation as osc
        >>> from oscillation.animation import mass_spring
        >>> anim = mass_spring(osc.Oscillator(1, 0, 1), x0=2, frames=3, dpi=30)
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     anim.save(Path(tmp, "undamped.gif")).stat().st_size > 0
        True
        >>> anim.size, anim.picture_size  # the file's frames: no band for the controls
        ((192, 164), (192, 120))
        """
        path = Path(path)
        fps = float(fps or self.fps)
        suffix = path.suffix.lower()
        if suffix not in (".mp4", ".gif", ".webp"):
            raise ValueError(
                f"unsupported animation format {path.suffix!r}: use .mp4, .gif or .webp"
            )
        order = _progress(self.frame_count, progress, path.name)
        if suffix == ".mp4":
            self._encode(path, VIDEO_OPTIONS, fps, order, band=False)
        else:
            Image = require("PIL.Image", purpose="writing .gif and .webp")
            images = [Image.fromarray(self._picture(i)) for i in order]
            duration = round(1000.0 / fps)
            if suffix == ".gif":
                images = [im.convert("P", palette=Image.Palette.ADAPTIVE) for im in images]
                extra: dict[str, Any] = {"optimize": False, "disposal": 1}
            else:
                extra = {"quality": 80, "method": 4}
            images[0].save(
                path, save_all=True, append_images=images[1:], duration=duration, loop=0, **extra
            )
        return path


def _fix_layout(figure: Figure, moving: Sequence[Any]) -> int:
    """Run the figure's layout engine once, in the current (frame 0) state, then drop it.

    Every frame then has the same layout, which blitting needs (the background is
    drawn once), and the moving artists (a clock above an Axes, say) get room too.
    Returns the height (pixels) of the blank band the layout leaves at the bottom for
    the video's controls (its ``rect``, see ``animation_figure``; 0 without one).
    """
    from matplotlib.layout_engine import ConstrainedLayoutEngine, PlaceHolderLayoutEngine

    engine = figure.get_layout_engine()
    if engine is None or isinstance(engine, PlaceHolderLayoutEngine):
        return 0  # no engine, or one fixed already
    low = engine.get()["rect"][1] if isinstance(engine, ConstrainedLayoutEngine) else 0.0
    for artist in moving:
        artist.set_in_layout(True)
    figure.draw_without_rendering()
    figure.set_layout_engine("none")
    return round(low * figure.canvas.get_width_height()[1])


#: :meth:`Animation.save` shows a progress bar (on a terminal) above this many frames.
PROGRESS_FRAMES = 20


def _progress(count: int, show: bool | None, name: str) -> Iterable[int]:
    """``range(count)``, wrapped in a tqdm bar on stderr when ``show`` (default: a long
    animation written from a terminal)."""
    if show is None:
        show = count > PROGRESS_FRAMES and sys.stderr is not None and sys.stderr.isatty()
    if not show:
        return range(count)
    tqdm = require("tqdm", purpose="the progress bar").tqdm
    return tqdm(range(count), desc=name, unit="frame", file=sys.stderr, leave=False)


class Panel(NamedTuple):
    """One part of an animation: its moving artists (in drawing order) and their update.

    Builders of animations make one per Axes (or per group of artists) and join them
    with :func:`compose`; the result gives :class:`Animation` its ``moving`` and
    ``update``.

    Parameters
    ----------
    moving : list of Artist
        The artists the panel moves, in drawing order.
    update : callable
        ``update(i)`` puts them in the state of frame ``i``.

    Examples
    --------
    >>> panel = Panel([], lambda i: None)
    >>> panel.moving
    []
    """

    moving: list[Any]
    update: Callable[[int], None]


def compose(panels: Sequence[Panel]) -> Panel:
    """The panels as one: their moving artists in order, one update calling each in turn.

    Parameters
    ----------
    panels : sequence of Panel
        The panels, in drawing order.

    Returns
    -------
    Panel
        Their moving artists joined, and an update that calls each panel's.

    Examples
    --------
    >>> seen = []
    >>> whole = compose([Panel(["a"], seen.append), Panel(["b", "c"], seen.append)])
    >>> whole.update(3)
    >>> whole.moving, seen
    (['a', 'b', 'c'], [3, 3])
    """

    def update(i: int) -> None:
        for panel in panels:
            panel.update(i)

    return Panel([a for panel in panels for a in panel.moving], update)
