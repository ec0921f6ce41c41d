"""Blitted animation frames vs matplotlib's own FuncAnimation full redraws.

The figure is the paper's Fig. 19 (a forced mass-spring animation, three panels) at
100 frames and 100 dpi. Three comparisons, each of the same figure state:

- frames: our blitting (restore the background, draw only the moving artists) vs
  ``FuncAnimation.save`` with a writer that keeps each frame FuncAnimation fully
  redrew (one full draw per frame); the frames are compared pixel for pixel;
- MP4: ``Animation.save`` (blitted frames piped to ffmpeg) vs ``FuncAnimation.save``
  through matplotlib's ``FFMpegWriter``, same ffmpeg binary and encoder settings;
- HTML: our embedded H.264 ``<video>`` vs ``FuncAnimation.to_jshtml`` (PNG frames),
  time and size.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import matplotlib as mpl
import numpy as np
from _timing import best_time, report
from matplotlib.animation import AbstractMovieWriter, FFMpegWriter

from oscillation.animation import VIDEO_OPTIONS, find_ffmpeg
from oscillation.figures import figure

FRAMES = 100
DPI = 100


class _GrabFrames(AbstractMovieWriter):
    """A writer that keeps each frame as FuncAnimation drew it (no encoding, no extra draw).

    ``FuncAnimation.save`` redraws the whole figure after each frame update (its
    ``draw_idle``); this writer only copies that canvas, so the comparison is one full
    redraw per frame against one blit per frame. (Real writers such as ``FFMpegWriter``
    add a second full draw through ``savefig``: see the MP4 row.)
    """

    def setup(self, fig, outfile, dpi=None):
        super().setup(fig, outfile, dpi)
        self.frames = []

    def grab_frame(self, **savefig_kwargs):
        self.frames.append(np.asarray(self.fig.canvas.buffer_rgba())[..., :3].copy())

    def finish(self):
        pass


def main() -> None:
    anim = figure(19, frames=FRAMES, dpi=DPI)
    w, h = anim.size
    print(f"Fig. 19: {anim.frame_count} frames, {w}x{h} px")

    def ours_frames():
        anim._frames = None
        return list(anim.iter_frames())

    grabber = _GrabFrames()

    def theirs_frames():
        with anim.full_redraw():
            anim.to_funcanimation().save("unused", writer=grabber)
        return grabber.frames

    t_ours = best_time(ours_frames, repeat=3)
    t_theirs = best_time(theirs_frames, repeat=1)
    ours = ours_frames()
    same = sum(np.array_equal(a, b) for a, b in zip(ours, grabber.frames, strict=True))
    report(
        f"{FRAMES} frames: blit vs FuncAnimation redraw", t_ours, t_theirs,
        f"pixel-identical frames: {same}/{FRAMES}",
    )  # fmt: skip

    ffmpeg = find_ffmpeg()
    if ffmpeg is None:
        print("no ffmpeg: MP4 and HTML video comparisons skipped")
        return
    with tempfile.TemporaryDirectory() as tmp:
        ours_mp4, theirs_mp4 = Path(tmp, "ours.mp4"), Path(tmp, "theirs.mp4")

        def ours_save():
            anim._frames = None
            anim.save(ours_mp4)

        def theirs_save():
            # FFMpegWriter takes the codec on its own: take "-c:v" and its value out
            # by name, whatever their place in VIDEO_OPTIONS.
            opts = list(VIDEO_OPTIONS)
            i = opts.index("-c:v")
            codec, extra = opts[i + 1], opts[:i] + opts[i + 2 :]
            writer = FFMpegWriter(fps=anim.fps, codec=codec, extra_args=extra)
            with mpl.rc_context({"animation.ffmpeg_path": ffmpeg}), anim.full_redraw():
                anim.to_funcanimation().save(str(theirs_mp4), writer=writer, dpi=DPI)

        t_ours = best_time(ours_save, repeat=3)
        t_theirs = best_time(theirs_save, repeat=1)
        kb = ours_mp4.stat().st_size / 1024, theirs_mp4.stat().st_size / 1024
        report(
            "MP4: Animation.save vs FuncAnimation.save(FFMpegWriter)", t_ours, t_theirs,
            f"{kb[0]:.0f} KB vs {kb[1]:.0f} KB",
        )  # fmt: skip

    html = {}

    def ours_html():
        anim._frames = None
        html["ours"] = anim.to_html5_video()

    def theirs_html():
        with anim.full_redraw():
            html["theirs"] = anim.to_funcanimation().to_jshtml(fps=anim.fps)

    t_ours = best_time(ours_html, repeat=3)
    with mpl.rc_context({"animation.embed_limit": 100.0}):
        t_theirs = best_time(theirs_html, repeat=1)
    frames_kept = html["theirs"].count("data:image/png;base64,")
    report(
        "HTML: <video> embed vs FuncAnimation.to_jshtml", t_ours, t_theirs,
        f"{len(html['ours']) / 1024:.0f} KB vs {len(html['theirs']) / 1024:.0f} KB "
        f"({frames_kept} PNG frames)",
    )  # fmt: skip


if __name__ == "__main__":
    main()
