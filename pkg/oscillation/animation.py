"""Animations of the oscillator: fast (blitted) frames, small embedded videos, file export.

Every builder here returns an :class:`Animation`: a matplotlib figure (never shown by
pyplot, so a notebook shows no stray static image), the artists that move, and a
function that puts them in the state of frame ``i``. Frames are rendered by drawing
the static background once and then, per frame, restoring it and drawing only the
moving artists (``copy_from_bbox`` / ``restore_region`` / ``draw_artist``). Each
moving artist lies above everything static in its Axes, so the pixels are those of
a full redraw of the same state (:meth:`Animation.redraw_frame`; the tests compare).

In a notebook the animation shows itself as an H.264 video with play, pause and
scrubbing (ffmpeg from the ``imageio-ffmpeg`` package), or, when no ffmpeg is found,
as matplotlib's frame-by-frame ``to_jshtml`` player.

Examples
--------
>>> import oscillation as osc
>>> anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, duration=10, frames=5, dpi=40)
>>> anim.frame_count, anim.times.tolist()
(5, [0.0, 2.5, 5.0, 7.5, 10.0])
>>> anim.frame(0).shape
(160, 256, 3)
"""

from __future__ import annotations

import base64
import contextlib
import html
import math
import os
import subprocess
import tempfile
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ._format import describe_force, fmt, system_text
from .forcing import Force, Impulse
from .plots import PAPER_R, _omega_grid, _phase_axis, _pulse_responses

if TYPE_CHECKING:
    from matplotlib.animation import FuncAnimation
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Rectangle

    from .drawing import MassSpringDrawing
    from .model import Oscillator

__all__ = [
    "SWEEP_R",
    "Animation",
    "MassSpringAnimation",
    "PulseAnimation",
    "SweepAnimation",
    "describe_force",
    "find_ffmpeg",
    "mass_spring",
    "phase_sweep",
    "pulse_convergence",
    "resonance_sweep",
]

#: Embedded videos are encoded with these ffmpeg settings (H.264, 4:2:0, web-friendly).
VIDEO_OPTIONS = ("-c:v", "libx264", "-preset", "veryfast", "-crf", "30", "-pix_fmt", "yuv420p")

#: The damping constants of the sweeps in Figs. 16 and 18: r = 0.05 i, i = 1..28 (N s/m).
SWEEP_R = tuple(round(0.05 * i, 2) for i in range(1, 29))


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

    The builders return subclasses with handles on what they draw:
    :class:`MassSpringAnimation`, :class:`PulseAnimation` and :class:`SweepAnimation`.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        The figure, with an Agg canvas. Its moving artists must be marked animated.
    update : callable
        ``update(i)`` puts the moving artists in the state of frame ``i``.
    moving : sequence of Artist
        The artists ``update`` changes, in drawing order (increasing z-order, each
        above every static artist of its Axes).
    times : array_like
        The time of each frame: simulated time for a mass-spring animation, play time
        otherwise. Its length is the number of frames.
    fps : float
        Frames per second when played.
    parameter : array_like, optional
        What changes from frame to frame (time, pulse width, damping constant).
    parameter_name : str
        Its name (``"t"``, ``"eps"``, ``"r"``).
    caption : str
        Alternative text: what the animation shows.

    Attributes
    ----------
    number : int or None
        The paper's figure number when :func:`oscillation.figures.figure` built it.

    Examples
    --------
    >>> import oscillation as osc
    >>> anim = resonance_sweep([0.25, 0.5, 1.0], dpi=30)
    >>> anim.parameter_name, anim.parameter.tolist()
    ('r', [0.25, 0.5, 1.0])
    >>> bool(np.array_equal(anim.frame(1), anim.redraw_frame(1)))
    True
    """

    def __init__(
        self,
        figure: Figure,
        update: Callable[[int], None],
        moving: Sequence[Any],
        times: np.typing.ArrayLike,
        *,
        fps: float = 15.0,
        parameter: np.typing.ArrayLike | None = None,
        parameter_name: str = "t",
        caption: str = "",
    ) -> None:
        self.figure = figure
        self._update = update
        self.moving = list(moving)
        self.times = np.asarray(times, dtype=float)
        self.parameter = self.times if parameter is None else np.asarray(parameter, dtype=float)
        self.parameter_name = parameter_name
        self.fps = float(fps)
        self.caption = caption
        self.number: int | None = None
        self._background: Any = None
        self._frames: list[np.ndarray] | None = None
        self._html: str | None = None
        for artist in self.moving:
            artist.set_animated(True)
            artist.set_in_layout(False)

    # -- basic facts ------------------------------------------------------------------
    @property
    def frame_count(self) -> int:
        """The number of frames.

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
        >>> anim.frame_count
        2
        """
        return len(self.times)

    def __len__(self) -> int:
        return self.frame_count

    @property
    def size(self) -> tuple[int, int]:
        """``(width, height)`` of a frame in pixels.

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
        >>> anim.size  # 6.4 x 4 inches at 20 dpi
        (128, 80)
        """
        w, h = self.figure.canvas.get_width_height()
        return int(w), int(h)

    def __repr__(self) -> str:
        w, h = self.size
        return f"<Animation: {self.frame_count} frames, {w}x{h} px, {self.fps:g} fps>"

    # -- rendering ------------------------------------------------------------------------
    def set_frame(self, i: int) -> None:
        """Put the moving artists in the state of frame ``i`` (nothing is drawn).

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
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

    def frame(self, i: int) -> np.ndarray:
        """Frame ``i`` as an ``(height, width, 3)`` uint8 RGB array, rendered by blitting.

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
        >>> anim.frame(-1).shape, anim.frame(0).dtype
        ((80, 128, 3), dtype('uint8'))
        """
        if self._frames is not None:
            return self._frames[i]
        return np.asarray(self._blit(i))[..., :3].copy()

    def iter_frames(self) -> Iterator[np.ndarray]:
        """Every frame in order (RGB arrays), rendered by blitting.

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
        >>> sum(1 for _ in anim.iter_frames())
        2
        """
        for i in range(self.frame_count):
            yield self.frame(i)

    @property
    def frames(self) -> list[np.ndarray]:
        """All frames as RGB arrays (rendered once, then kept).

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
        >>> len(anim.frames), anim.frames[0] is anim.frame(0)
        (2, True)
        """
        if self._frames is None:
            self._frames = list(self.iter_frames())
        return self._frames

    @contextlib.contextmanager
    def full_redraw(self) -> Iterator[None]:
        """Within this context the moving artists are ordinary: a full draw shows them.

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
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

    def redraw_frame(self, i: int) -> np.ndarray:
        """Frame ``i`` rendered by matplotlib's full redraw (slow; for comparisons).

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
        >>> bool(np.array_equal(anim.redraw_frame(0), anim.frame(0)))
        True
        """
        self.set_frame(i)
        with self.full_redraw():
            self.figure.canvas.draw()
            out = np.asarray(self.figure.canvas.buffer_rgba())[..., :3].copy()
        self._background = None  # the canvas now holds the moving artists
        return out

    def to_funcanimation(self) -> FuncAnimation:
        """The same animation as a matplotlib ``FuncAnimation`` that redraws everything.

        Save or render it inside :meth:`full_redraw` (otherwise the moving artists,
        being animated, are left out of each full draw).

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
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
    def _encode(self, path: Path, options: Sequence[str], fps: float) -> None:
        ffmpeg = find_ffmpeg()
        if ffmpeg is None:
            raise RuntimeError(
                "no ffmpeg found: install the imageio-ffmpeg package (or set "
                "OSCILLATION_FFMPEG) to write videos, or save as .gif/.webp"
            )
        w, h = self.size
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
            "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white",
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
                for i in range(self.frame_count):
                    proc.stdin.write(self._frames[i] if cached else self._blit(i))
            except BrokenPipeError:
                pass
            finally:
                proc.stdin.close()
            err = proc.stderr.read().decode(errors="replace")
            code = proc.wait()
        if code != 0:
            raise RuntimeError(f"ffmpeg failed: {err.strip()}")

    def to_mp4(self, fps: float | None = None) -> bytes:
        """The animation as H.264 MP4 bytes (``VIDEO_OPTIONS``; needs ffmpeg).

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
        >>> find_ffmpeg() is None or anim.to_mp4()[4:8] == b"ftyp"
        True
        """
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp, "animation.mp4")
            self._encode(path, VIDEO_OPTIONS, fps or self.fps)
            return path.read_bytes()

    def to_html5_video(self) -> str:
        """A ``<video controls>`` element with the MP4 embedded as base64.

        Raises ``ValueError`` when the video exceeds ``animation.embed_limit`` (MB).

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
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

    def to_jshtml(self) -> str:
        """matplotlib's frame-by-frame HTML player (``FuncAnimation.to_jshtml``).

        ``animation.embed_limit`` is raised explicitly, for this call only, to what the
        frames need, and the result is checked to hold every frame: matplotlib would
        otherwise drop the frames past the limit with only a log message.

        Examples
        --------
        >>> anim = resonance_sweep([0.5, 1.0], dpi=20)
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

    def save(self, path: str | os.PathLike[str], fps: float | None = None) -> Path:
        """Write the animation to ``path``: ``.mp4`` (H.264), ``.gif`` or ``.webp``.

        Parameters
        ----------
        path : str or PathLike
            Output file; the suffix chooses the format.
        fps : float, optional
            Playback rate (default :attr:`fps`).

        Returns
        -------
        pathlib.Path
            The path written.

        Examples
        --------
        >>> import tempfile, oscillation as osc
        >>> anim = mass_spring(osc.Oscillator(1, 0, 1), x0=2, frames=3, dpi=30)
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     anim.save(Path(tmp, "undamped.gif")).stat().st_size > 0
        True
        """
        path = Path(path)
        fps = float(fps or self.fps)
        suffix = path.suffix.lower()
        if suffix == ".mp4":
            self._encode(path, VIDEO_OPTIONS, fps)
        elif suffix in (".gif", ".webp"):
            from PIL import Image

            images = [Image.fromarray(f) for f in self.iter_frames()]
            duration = round(1000.0 / fps)
            if suffix == ".gif":
                images = [im.convert("P", palette=Image.Palette.ADAPTIVE) for im in images]
                extra: dict[str, Any] = {"optimize": False, "disposal": 1}
            else:
                extra = {"quality": 80, "method": 4}
            images[0].save(
                path, save_all=True, append_images=images[1:], duration=duration, loop=0, **extra
            )
        else:
            raise ValueError(
                f"unsupported animation format {path.suffix!r}: use .mp4, .gif or .webp"
            )
        return path


class MassSpringAnimation(Animation):
    """What :func:`mass_spring` returns: an :class:`Animation` with handles on its parts.

    Attributes
    ----------
    system : Oscillator
        The oscillator animated.
    x : ndarray
        The displacement at each frame time.
    marker : matplotlib.lines.Line2D
        The square on the ``x(t)`` curve that moves with the mass.
    force_marker : matplotlib.lines.Line2D or None
        The dot on the ``f(t)`` curve (``None`` without a continuous force).
    drawing : MassSpringDrawing
        The mechanism.
    energy_bars : list of matplotlib.patches.Rectangle or None
        The kinetic, potential and dissipated parts of the energy bar (``None``
        without ``energy=True``).
    """

    system: Oscillator
    x: np.ndarray
    marker: Line2D
    force_marker: Line2D | None
    drawing: MassSpringDrawing
    energy_bars: list[Rectangle] | None


class PulseAnimation(Animation):
    """What :func:`pulse_convergence` returns: an :class:`Animation` with its curves.

    Attributes
    ----------
    t : ndarray
        The time grid of the curves.
    pulse_line : matplotlib.lines.Line2D
        The response to the pulse of the current width (the moving curve).
    errors : ndarray
        The largest difference from the impulse response, one per frame.
    """

    t: np.ndarray
    pulse_line: Line2D
    errors: np.ndarray


class SweepAnimation(Animation):
    """What :func:`resonance_sweep` and :func:`phase_sweep` return: an :class:`Animation`.

    Attributes
    ----------
    omega : ndarray
        The frequency grid.
    curves : list of ndarray
        The curve of each frame, on ``omega``.
    line : matplotlib.lines.Line2D
        The moving curve.
    """

    omega: np.ndarray
    curves: list[np.ndarray]
    line: Line2D


def _frame_count(frames: Any, name: str = "frames") -> int:
    """``frames`` as an ``int >= 1``; the one check of a frame count, for every caller.

    A non-integer (a bool or a float too) is a ``TypeError``, a count below 1 a
    ``ValueError``; both messages name the parameter and the value.

    Examples
    --------
    >>> _frame_count(np.int64(3))
    3
    >>> _frame_count(True)
    Traceback (most recent call last):
    ...
    TypeError: frames must be a positive integer, got True
    """
    if isinstance(frames, bool) or not isinstance(frames, int | np.integer):
        raise TypeError(f"{name} must be a positive integer, got {frames!r}")
    if frames < 1:
        raise ValueError(f"{name} must be a positive integer, got {frames!r}")
    return int(frames)


def _new_figure(
    figsize: tuple[float, float], dpi: float, figure_class: type[Figure] | None = None
) -> Figure:
    """A figure (of ``figure_class``, default ``Figure``) on an Agg canvas, outside pyplot."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = (figure_class or Figure)(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


# -- the mass-spring animation ---------------------------------------------------------------
def mass_spring(
    system: Oscillator,
    x0: Any = 0,
    v0: Any = 0,
    force: Force | None = None,
    duration: float = 14.0,
    frames: int = 100,
    *,
    fps: float = 15.0,
    dpi: float = 100,
    energy: bool = False,
    title: str | None = None,
    caption: str | None = None,
) -> MassSpringAnimation:
    """The mass on its spring (with a dashpot when ``r > 0``) above its displacement curve.

    The top panel is the mechanism, the middle one ``x(t)`` over the whole span with a
    square marker that moves with the mass; a continuous driving force gets a third
    panel ``f(t)`` with its own marker and an arrow on the mass, and an impulse a
    dashed line at its time and a flash on the mass when it strikes.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    x0, v0 : number
        Initial displacement and velocity.
    force : Force, optional
        The driving force (any of the force classes or their sum).
    duration : float
        Simulated time span ``[0, duration]`` (s).
    frames : int
        Number of frames, at the times ``linspace(0, duration, frames)``.
    fps : float
        Playback rate.
    dpi : float
        Resolution; the frame is ``6.4 x 4.0`` inches (``6.4 x 5.0`` with a force panel,
        0.8 inch more with the energy bar).
    energy : bool
        Add a bar under the mechanism splitting the energy into kinetic, potential and
        dissipated parts (see :func:`oscillation.plots.energies`).
    title, caption : str, optional
        Figure title and alternative text (defaults describe the system).

    Returns
    -------
    MassSpringAnimation
        With ``marker`` (the moving square), ``drawing`` (the mechanism), the
        per-frame displacements ``x`` and the other handles it lists.

    Examples
    --------
    >>> import oscillation as osc
    >>> anim = mass_spring(osc.Oscillator(1, 3, 1), force=osc.Impulse(3, 5), frames=4, dpi=30)
    >>> anim.set_frame(3)
    >>> bool(anim.marker.get_xdata()[0] == 14.0)
    True
    """
    from .drawing import PALETTE, MassSpringDrawing

    frames = _frame_count(frames)
    duration = float(duration)
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be positive, got {duration!r}")
    times = np.linspace(0.0, duration, frames)
    # The curve's grid holds every frame time: one evaluation, indexed at the frames.
    t_curve = np.union1d(np.linspace(0.0, duration, 801), times)
    at_frames = np.searchsorted(t_curve, times)
    x_curve = np.asarray(system.response(t_curve, x0=x0, v0=v0, force=force), dtype=float)
    x = x_curve[at_frames]
    terms = force.terms if force is not None else ()
    impulses = [f for f in terms if isinstance(f, Impulse)]
    continuous = [f for f in terms if not isinstance(f, Impulse)]
    f_curve = force(t_curve) if continuous else None
    f_frames = f_curve[at_frames] if f_curve is not None else None
    f_scale = float(np.max(np.abs(f_curve))) if f_curve is not None else 0.0

    ratios = [1.25] + ([0.35] if energy else []) + [2.0] + ([1.2] if continuous else [])
    height = (5.0 if continuous else 4.0) + (0.8 if energy else 0.0)
    fig = _new_figure((6.4, height), dpi)
    grid = fig.add_gridspec(
        len(ratios), 1, height_ratios=ratios, left=0.11, right=0.97, top=1 - 0.48 / height,
        bottom=0.4 / height, hspace=0.4 * 4.0 / height,
    )  # fmt: skip
    ax_m = fig.add_subplot(grid[0])
    # Axes are drawn in the order they are added; each moving artist must lie above
    # whatever later Axes draw, so the energy bar comes before the x(t) panel.
    ax_e = fig.add_subplot(grid[1]) if energy else None
    ax_x = fig.add_subplot(grid[2 if energy else 1])
    amax = float(np.max(np.abs(x_curve))) if x_curve.size else 0.0
    drawing = MassSpringDrawing(
        ax_m,
        damped=float(system.r) > 0,
        max_displacement=amax,
        force_arrow=bool(continuous),
        blow=bool(impulses),
        animated=True,
    )
    forced = f" under f(t) = {describe_force(force)}" if force is not None else ""
    fig.suptitle(title or f"{system_text(system)}{forced}", fontsize=10)
    if drawing.scale != 1.0:
        ax_m.text(
            0.0,
            1.0,
            f"displacement drawn ×{drawing.scale:.2g}",
            transform=ax_m.transAxes,
            fontsize=7,
            color=PALETTE["grey"],
            va="bottom",
        )

    ax_x.plot(t_curve, x_curve, color=PALETTE["blue"], linewidth=1.6)
    ax_x.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
    ax_x.set_xlim(0.0, duration)
    pad = 0.08 * (amax or 1.0)
    ax_x.set_ylim(float(np.min(x_curve)) - pad, float(np.max(x_curve)) + pad)
    ax_x.set_ylabel("x(t) (m)")
    for blow in impulses:
        ax_x.axvline(float(blow.at), color=PALETTE["orange"], linestyle="--", linewidth=1.2)
        ax_x.annotate(
            f"{describe_force(blow)}",
            (float(blow.at), 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(3, -3),
            textcoords="offset points",
            ha="left",
            va="top",
            fontsize=8,
            color=PALETTE["vermillion"],
        )
    marker = ax_x.plot(
        [times[0]],
        [x[0]],
        marker="s",
        markersize=7,
        linestyle="none",
        color=PALETTE["vermillion"],
        markeredgecolor="black",
        zorder=20,
    )[0]
    clock = ax_x.text(
        1.0,
        1.02,
        "",
        transform=ax_x.transAxes,
        ha="right",
        va="bottom",
        fontsize=9,
        zorder=20.1,
    )
    moving = [*drawing.moving, marker, clock]
    f_marker = None
    if continuous:
        ax_f = fig.add_subplot(grid[-1], sharex=ax_x)
        ax_f.plot(t_curve, f_curve, color=PALETTE["green"], linestyle="--", linewidth=1.4)
        ax_f.axhline(0.0, color=PALETTE["grey"], linewidth=0.6, zorder=0.5)
        ax_f.set_ylabel("f(t) (N)")
        ax_f.set_xlabel("t (s)")
        fpad = 0.1 * (f_scale or 1.0)
        ax_f.set_ylim(float(np.min(f_curve)) - fpad, float(np.max(f_curve)) + fpad)
        f_marker = ax_f.plot(
            [times[0]],
            [f_frames[0]],
            marker="o",
            markersize=6,
            linestyle="none",
            color=PALETTE["green"],
            markeredgecolor="black",
            zorder=20,
        )[0]
        moving.append(f_marker)
        ax_x.tick_params(labelbottom=False)
    else:
        ax_x.set_xlabel("t (s)")
    bars = None
    if ax_e is not None:
        from .plots import energies

        e = energies(system, t_curve, x0=x0, v0=v0, force=force)
        parts = [e[key][at_frames] for key in ("kinetic", "potential", "dissipated")]
        total = float(np.max(parts[0] + parts[1] + parts[2]))
        ax_e.set_xlim(0.0, 1.02 * total if total > 0 else 1.0)
        ax_e.set_ylim(0.0, 1.0)
        ax_e.set_yticks([])
        ax_e.tick_params(axis="x", labelsize=7, pad=1)
        ax_e.set_ylabel("E (J)", fontsize=7, rotation=0, ha="right", va="center")
        from matplotlib.patches import Rectangle

        styles = [
            ("kinetic", PALETTE["vermillion"], ""),
            ("potential", PALETTE["sky"], "////"),
            ("dissipated", "#bbbbbb", ".."),
        ]
        bars = []
        for j, (name, colour, hatch) in enumerate(styles):
            bar = Rectangle(
                (0.0, 0.15), 0.0, 0.7, facecolor=colour, hatch=hatch, edgecolor="white",
                linewidth=0.3, label=name, zorder=10 + 0.01 * j,
            )  # fmt: skip
            ax_e.add_patch(bar)
            bars.append(bar)
        ax_e.legend(
            handles=bars, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=3, fontsize=7,
            frameon=False, borderaxespad=0.1, handlelength=1.2,
        )  # fmt: skip
        moving.extend(bars)
    dt = duration / max(len(times) - 1, 1)
    strikes = [float(b.at) for b in impulses]

    def update(i: int) -> None:
        t = times[i]
        blow = any(a <= t < a + 2.5 * dt for a in strikes)
        rel = float(f_frames[i]) / f_scale if f_frames is not None and f_scale > 0 else 0.0
        drawing.update(x[i], force=rel, blow=blow)
        marker.set_data([t], [x[i]])
        clock.set_text(f"t = {t:.2f} s")
        if f_marker is not None:
            f_marker.set_data([t], [f_frames[i]])
        if bars is not None:
            left = 0.0
            for bar, part in zip(bars, parts, strict=True):
                bar.set_x(left)
                bar.set_width(float(part[i]))
                left += float(part[i])

    update(0)
    if caption is None:
        caption = (
            f"Animation of a mass on a spring{' with a dashpot' if drawing.damped else ''} "
            f"({system_text(system)}, x(0) = {fmt(x0)}, x'(0) = {fmt(v0)}"
            f"{', f(t) = ' + describe_force(force) if force is not None else ''}) over "
            f"0 ≤ t ≤ {duration:g} s; below it the displacement x(t) with a square that "
            "moves with the mass."
        )
    anim = MassSpringAnimation(
        fig, update, moving, times, fps=fps, parameter_name="t", caption=caption
    )
    anim.marker = marker
    anim.force_marker = f_marker
    anim.drawing = drawing
    anim.x = x
    anim.system = system
    anim.energy_bars = bars
    return anim


# -- the pulse converging to an impulse (paper Fig. 11) ---------------------------------------
def pulse_convergence(
    system: Oscillator,
    at: float,
    widths: Sequence[float],
    strength: float = 1.0,
    *,
    t_max: float | None = None,
    fps: float = 10.0,
    dpi: float = 100,
    title: str | None = None,
    caption: str | None = None,
) -> PulseAnimation:
    """The response to ``strength * delta_eps(t - at)`` as ``eps`` runs through ``widths``.

    Each frame shows the response to the rectangular pulse of the current width
    (dashed), the response to ``strength * delta(t - at)`` (solid, fixed), and under
    them the pulse itself (its area stays ``strength``), with the current ``eps`` and
    the largest difference between the two responses.

    Parameters
    ----------
    system : Oscillator
        The oscillator (initially at rest).
    at : float
        Start of the pulse and time of the impulse.
    widths : sequence of float
        The pulse widths ``eps``, one per frame.
    strength : float
        Area of the pulse, strength of the impulse.
    t_max : float, optional
        End of the time axis (default ``5 * at``, or 15 when ``at == 0``).
    fps, dpi : float
        Playback rate and resolution (frame ``6.4 x 4.0`` inches).
    title : str, optional
        Figure title (default: the force and the system).
    caption : str, optional
        Alternative text.

    Returns
    -------
    PulseAnimation
        With ``parameter`` the widths, ``pulse_line`` the moving response curve and
        ``errors`` the largest difference per frame.

    Examples
    --------
    >>> import math, oscillation as osc
    >>> anim = pulse_convergence(osc.Oscillator(1, 3, 1), math.pi, [3, 1, 0.1], 5, dpi=30)
    >>> anim.parameter.tolist(), bool(anim.errors[0] > anim.errors[-1])
    ([3.0, 1.0, 0.1], True)
    """
    from .drawing import PALETTE

    widths = np.asarray(widths, dtype=float)
    at = float(at)
    t, x_delta, x_pulses, errors = _pulse_responses(system, at, widths, strength, t_max, 1201)
    t_max = float(t[-1])

    fig = _new_figure((6.4, 4.0), dpi)
    grid = fig.add_gridspec(
        2, 1, height_ratios=[2.2, 1.0], left=0.12, right=0.97, top=0.9, bottom=0.12, hspace=0.12
    )
    ax = fig.add_subplot(grid[0])
    ax_p = fig.add_subplot(grid[1], sharex=ax)
    fig.suptitle(
        title
        or f"Response to {fmt(strength)} δ_ε(t − {fmt(at)}) as ε → 0 ({system_text(system)})",
        fontsize=10,
    )
    ax.plot(
        t,
        x_delta,
        color=PALETTE["blue"],
        linewidth=2.0,
        label=f"{fmt(strength)} δ(t − {fmt(at)})",
    )
    lo = min(float(np.min(x_delta)), min(float(np.min(xp)) for xp in x_pulses))
    hi = max(float(np.max(x_delta)), max(float(np.max(xp)) for xp in x_pulses))
    pad = 0.08 * (hi - lo or 1.0)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_xlim(0.0, t_max)
    ax.set_ylabel("x(t)")
    ax.tick_params(labelbottom=False)
    (line,) = ax.plot(
        t,
        x_pulses[0],
        color=PALETTE["vermillion"],
        linestyle="--",
        linewidth=2.0,
        label=f"{fmt(strength)} δ_ε(t − {fmt(at)})",
        zorder=10,
    )
    ax.legend(loc="upper right", fontsize=8)
    label = ax.text(
        0.98, 0.6, "", transform=ax.transAxes, ha="right", va="top", fontsize=10, zorder=10.1
    )
    heights = strength / widths
    floor = 0.5 * float(np.min(heights))
    ax_p.set_yscale("log")
    ax_p.set_ylim(floor, 2.0 * float(np.max(heights)))
    ax_p.set_ylabel("height")
    ax_p.set_xlabel("t")
    from matplotlib.patches import Polygon

    shape = Polygon(
        np.full((4, 2), floor),
        closed=True,
        facecolor=PALETTE["orange"],
        edgecolor="black",
        alpha=0.8,
        zorder=10,
    )
    ax_p.add_patch(shape)

    def update(i: int) -> None:
        w, hgt = widths[i], heights[i]
        line.set_ydata(x_pulses[i])
        label.set_text(f"ε = {w:.3g}\nmax |difference| = {errors[i]:.3g}")
        shape.set_xy([[at, floor], [at, hgt], [at + w, hgt], [at + w, floor]])

    update(0)
    if caption is None:
        caption = (
            f"Animation: the response of {system_text(system)}, initially at rest, to a "
            f"rectangular pulse of area {fmt(strength)} starting at t = {fmt(at)}, as its "
            f"width ε shrinks from {widths[0]:g} to {widths[-1]:g}, approaching the response "
            f"to {fmt(strength)} δ(t − {fmt(at)}); the pulse is drawn below."
        )
    times = np.arange(len(widths)) / fps
    anim = PulseAnimation(
        fig,
        update,
        [line, label, shape],
        times,
        fps=fps,
        parameter=widths,
        parameter_name="eps",
        caption=caption,
    )
    anim.pulse_line = line
    anim.errors = errors
    anim.t = t
    return anim


# -- frequency response sweeps (paper Figs. 16 and 18) ----------------------------------------
def _sweep(
    kind: str,
    r_values: Sequence[float],
    m: float,
    k: float,
    amplitude: float,
    omega_range: tuple[float, float],
    fps: float,
    dpi: float,
    title: str | None,
    caption: str | None,
) -> SweepAnimation:
    from .drawing import PALETTE
    from .model import Oscillator

    r_values = np.asarray(r_values, dtype=float)
    if r_values.ndim != 1 or r_values.size == 0 or not np.all(r_values >= 0):
        raise ValueError(f"r_values must be a non-empty sequence of numbers >= 0, got {r_values}")
    w = _omega_grid(omega_range, 601, m, k)
    w0 = math.sqrt(float(k) / float(m))

    def curve(system: Oscillator) -> np.ndarray:
        mag, phase = system.frequency_response(w)
        return amplitude * mag if kind == "amplitude" else phase

    def peak(system: Oscillator) -> tuple[list[float], list[float]]:
        """Where the frame's dot goes: the resonance peak, or -π/2 at w0 for the phase."""
        if kind != "amplitude":
            return [w0], [-math.pi / 2]
        wr = system.resonance_frequency
        if system.r == 0 or wr is None or not w[0] <= wr <= w[-1]:
            return [], []
        return [wr], [system.peak_amplitude(amplitude)]

    systems = [Oscillator(m, float(r), k) for r in r_values]
    curves = [curve(system) for system in systems]
    dots = [peak(system) for system in systems]
    labels = [f"r = {r:.2f} N s/m" for r in r_values]

    fig = _new_figure((6.4, 4.0), dpi)
    ax = fig.add_axes((0.12, 0.13, 0.84, 0.75))
    for r in PAPER_R:
        ax.plot(w, curve(Oscillator(m, r, k)), color="#c8c8c8", linewidth=1.0, zorder=1)
    ax.set_xlim(w[0], w[-1])
    ax.set_xlabel("ω (rad/s)")
    if kind == "amplitude":
        top = max(float(np.max(c[np.isfinite(c)])) for c in curves)
        ax.set_ylim(0.0, 1.05 * top)
        ax.set_ylabel(f"A = {fmt(amplitude)} |H(iω)| (m)")
        default = f"Displacement resonance: A(ω) as r varies (m = {fmt(m)}, k = {fmt(k)})"
    else:
        _phase_axis(ax)
        default = f"Phase shift φ(ω) as r varies (m = {fmt(m)}, k = {fmt(k)})"
    ax.axvline(w0, color=PALETTE["grey"], linestyle=":", linewidth=1.0)
    ax.set_title(title or default, fontsize=10)
    (line,) = ax.plot(w, curves[0], color=PALETTE["blue"], linewidth=2.2, zorder=10)
    (dot,) = ax.plot(
        [],
        [],
        marker="o",
        linestyle="none",
        color=PALETTE["vermillion"],
        markeredgecolor="black",
        zorder=10.1,
    )
    label = ax.text(
        0.97, 0.95, "", transform=ax.transAxes, ha="right", va="top", fontsize=11, zorder=10.2
    )

    def update(i: int) -> None:
        line.set_ydata(curves[i])
        dot.set_data(*dots[i])
        label.set_text(labels[i])

    update(0)
    what = "amplitude A = F0 |H(iω)|" if kind == "amplitude" else "phase shift arg H(iω)"
    if caption is None:
        caption = (
            f"Animation of the {what} against ω from {w[0]:g} to {w[-1]:g} rad/s for "
            f"m = {fmt(m)}, k = {fmt(k)}, as the damping constant r runs from "
            f"{r_values[0]:g} to {r_values[-1]:g} N s/m; the paper's six curves stay in grey."
        )
    anim = SweepAnimation(
        fig,
        update,
        [line, dot, label],
        np.arange(len(r_values)) / fps,
        fps=fps,
        parameter=r_values,
        parameter_name="r",
        caption=caption,
    )
    anim.line = line
    anim.omega = w
    anim.curves = curves
    return anim


def resonance_sweep(
    r_values: Sequence[float] = SWEEP_R,
    m: float = 1,
    k: float = 4,
    amplitude: float = 2,
    omega_range: tuple[float, float] = (1.0, 3.0),
    *,
    fps: float = 8.0,
    dpi: float = 100,
    title: str | None = None,
    caption: str | None = None,
) -> SweepAnimation:
    """The amplitude ``A(ω) = amplitude * |H(iω)|`` as the damping constant r varies.

    The paper's Fig. 16: ``m = 1``, ``k = 4``, ``F0 = 2``, ``r = 0.05 i`` for
    ``i = 1..28``. The current ``r`` is printed and its resonance peak marked;
    the paper's six curves of Fig. 15 stay in grey behind.

    Parameters
    ----------
    r_values : sequence of float
        One damping constant per frame.
    m, k : float
        Mass and spring constant.
    amplitude : float
        ``F0``, the amplitude of the driving force.
    omega_range : (float, float)
        The ω axis.
    fps, dpi : float
        Playback rate and resolution.
    title : str, optional
        Axes title (default: what is swept, with m and k).
    caption : str, optional
        Alternative text.

    Returns
    -------
    SweepAnimation
        ``parameter`` holds the r values.

    Examples
    --------
    >>> anim = resonance_sweep([0.1, 1.41], dpi=30)
    >>> anim.set_frame(0)
    >>> round(float(anim.line.get_ydata().max()), 2)  # F0 / (r sqrt(k/m - r^2/4))
    10.01
    """
    return _sweep("amplitude", r_values, m, k, amplitude, omega_range, fps, dpi, title, caption)


def phase_sweep(
    r_values: Sequence[float] = SWEEP_R,
    m: float = 1,
    k: float = 4,
    omega_range: tuple[float, float] = (1.0, 3.0),
    *,
    fps: float = 8.0,
    dpi: float = 100,
    title: str | None = None,
    caption: str | None = None,
) -> SweepAnimation:
    """The phase shift ``arg H(iω)`` as the damping constant runs through ``r_values``.

    The paper's Fig. 18 (``m = 1``, ``k = 4``, ``r = 0.05 i``, ``i = 1..28``): every
    curve passes through ``-π/2`` at ``ω = sqrt(k/m)``, and the drop from 0 to
    ``-π`` sharpens as ``r`` decreases.

    Parameters
    ----------
    r_values : sequence of float
        One damping constant per frame.
    m, k : float
        Mass and spring constant.
    omega_range : (float, float)
        The ω axis.
    fps, dpi : float
        Playback rate and resolution.
    title : str, optional
        Axes title (default: what is swept, with m and k).
    caption : str, optional
        Alternative text.

    Returns
    -------
    SweepAnimation
        ``parameter`` holds the r values.

    Examples
    --------
    >>> anim = phase_sweep([0.5], dpi=30)
    >>> anim.set_frame(0)
    >>> i = int(np.argmin(abs(anim.omega - 2.0)))
    >>> round(float(anim.line.get_ydata()[i]), 6)
    -1.570796
    """
    return _sweep("phase", r_values, m, k, 1.0, omega_range, fps, dpi, title, caption)
