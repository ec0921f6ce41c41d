"""The animation engine: blitting equals a full redraw, frames and times, embeds, files, panels."""

from __future__ import annotations

import base64
import re

import matplotlib as mpl
import numpy as np
import pytest
from _plot_helpers import DPI
from PIL import Image

import oscillation as osc
from oscillation.animation import (
    Animation,
    Panel,
    SweepAnimation,
    animation_figure,
    compose,
    defaults,
    mass_spring,
    reset_defaults,
)
from oscillation.animation._player import PROGRESS_FRAMES, _progress
from oscillation.plots import new_figure


def _dot_animation(n=3, **options):
    fig = new_figure((2.0, 1.0), dpi=20)
    ax = fig.add_axes((0, 0, 1, 1), xlim=(0, n), ylim=(0, n))
    (dot,) = ax.plot([0], [0], "o", zorder=10)
    return Animation(fig, lambda i: dot.set_data([i], [i]), [dot], **options), dot


def test_frame_count_times_and_repr():
    anim, _ = _dot_animation(times=[0.0, 0.5, 1.0])
    assert anim.frame_count == len(anim) == 3
    assert anim.times.tolist() == anim.parameter.tolist() == [0.0, 0.5, 1.0]
    assert anim.fps == defaults["fps"]
    assert repr(anim) == "<Animation: 3 frames, 40x20 px, 15 fps>"
    assert anim.frame(0).shape == (20, 40, 3)
    with pytest.raises(IndexError, match="frame index 3 out of range for 3 frames"):
        anim.set_frame(3)
    anim.set_frame(-1)  # negative counts from the end


def test_times_default_to_the_play_time_of_the_parameter():
    anim, _ = _dot_animation(fps=4, parameter=[0.1, 0.2, 0.3, 0.4], parameter_name="r")
    assert anim.times.tolist() == [0.0, 0.25, 0.5, 0.75]  # arange(n) / fps
    assert anim.parameter.tolist() == [0.1, 0.2, 0.3, 0.4]
    assert (anim.fps, anim.dpi, anim.title, anim.caption, anim.number) == (
        4.0,
        20.0,
        None,
        "",
        None,
    )


def test_the_constructor_puts_the_artists_in_frame_zero():
    fig = new_figure((2.0, 1.0), dpi=20)
    ax = fig.add_axes((0, 0, 1, 1), xlim=(0, 3), ylim=(0, 3))
    (dot,) = ax.plot([2], [2], "o", zorder=10)
    Animation(fig, lambda i: dot.set_data([i + 1], [i + 1]), [dot], times=[0.0, 1.0])
    assert list(dot.get_xdata()) == [1]


def test_a_handle_the_class_does_not_declare_is_an_error():
    with pytest.raises(TypeError, match="Animation has no handle 'line'"):
        _dot_animation(times=[0.0], line=None)


def test_the_frame_rate_comes_from_the_table_and_is_checked():
    try:
        defaults["fps"] = 30
        assert _dot_animation(times=[0.0])[0].fps == 30.0
    finally:
        reset_defaults()
    assert defaults["fps"] == 15.0
    with pytest.raises(ValueError, match="fps must be positive, got 0"):
        _dot_animation(times=[0.0], fps=0)


def test_compose_joins_the_panels_in_order():
    seen = []
    a = Panel(["a"], lambda i: seen.append(("a", i)))
    b = Panel(["b", "c"], lambda i: seen.append(("b", i)))
    whole = compose([a, b])
    assert whole.moving == ["a", "b", "c"]
    whole.update(2)
    assert seen == [("a", 2), ("b", 2)]
    assert compose([]).moving == []


def test_the_progress_helper_shows_a_bar_only_when_asked_or_long(capsys):
    assert _progress(3, None, "x") == range(3)  # short, and stderr is not a terminal
    assert _progress(PROGRESS_FRAMES + 1, None, "x") == range(PROGRESS_FRAMES + 1)
    assert _progress(3, False, "x") == range(3)
    bar = _progress(3, True, "frames")
    assert list(bar) == [0, 1, 2]
    assert "frames" in capsys.readouterr().err


@pytest.mark.slow
@pytest.mark.parametrize("which", ["forced", "blow"])
def test_blitted_frames_equal_full_redraw(which, request):
    anim, _, _ = request.getfixturevalue(which)
    anim._frames = None  # blit each frame here, not from another test's cache
    for i in (0, anim.frame_count // 2, anim.frame_count - 1):
        assert np.array_equal(anim.frame(i), anim.redraw_frame(i))
    # blitting again after a full redraw still gives the same pixels
    assert np.array_equal(anim.frame(3), anim.redraw_frame(3))


def test_blitting_differs_between_frames(forced):
    anim, _, _ = forced
    assert not np.array_equal(anim.frames[0], anim.frames[5])


def test_repr_html_is_an_h264_video_with_controls():
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=10, dpi=DPI)
    html = anim._repr_html_()
    assert html.startswith("<video controls")
    data = base64.b64decode(re.search(r"base64,([A-Za-z0-9+/=]+)", html).group(1))
    assert data[4:8] == b"ftyp"  # an MP4 container
    assert b"avc1" in data  # H.264
    assert 'aria-label="Animation of a mass on a spring' in html
    assert anim._repr_html_() is html  # encoded once


@pytest.mark.slow
def test_jshtml_fallback_keeps_every_frame_past_the_embed_limit(monkeypatch):
    monkeypatch.setenv("OSCILLATION_FFMPEG", "")
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=6, dpi=DPI)
    with mpl.rc_context({"animation.embed_limit": 1e-4}):  # far below 6 PNG frames
        html = anim._repr_html_()
        assert mpl.rcParams["animation.embed_limit"] == 1e-4  # raised for that call only
    assert html.count("data:image/png;base64,") == 6
    assert "<video" not in html


def test_video_over_the_embed_limit_is_an_error():
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=4, dpi=DPI)
    with (
        mpl.rc_context({"animation.embed_limit": 1e-4}),
        pytest.raises(ValueError, match="embed_limit"),
    ):
        anim.to_html5_video()


@pytest.mark.slow
def test_save_formats(tmp_path, blow):
    anim, _, _ = blow
    gif = anim.save(tmp_path / "a.gif")
    webp = anim.save(tmp_path / "a.webp")
    mp4 = anim.save(tmp_path / "a.mp4")
    for path in (gif, webp):
        with Image.open(path) as im:
            assert im.n_frames == anim.frame_count
            assert im.size == anim.picture_size  # the picture, without the controls band
    assert mp4.read_bytes()[4:8] == b"ftyp"
    with pytest.raises(ValueError, match="unsupported"):
        anim.save(tmp_path / "a.avi")


def _mp4_size(data: bytes) -> tuple[int, int]:
    """Width and height of an MP4's video track (its ``tkhd`` box, 16.16 fixed point)."""
    at = data.index(b"tkhd") + 4 + 76  # past the type: version, flags, ..., the matrix
    return int.from_bytes(data[at : at + 2], "big"), int.from_bytes(data[at + 4 : at + 6], "big")


def test_files_hold_the_picture_and_the_embedded_video_keeps_the_band(tmp_path):
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=2, dpi=50)
    w, h = anim.size
    band = round(44 / 50 * 50)  # 44 CSS px: 0.88 inch at 50 dpi
    assert anim.band == band
    assert anim.picture_size == (w, h - band)
    assert h - band == round(defaults["figsize"][1] * 50)
    with Image.open(anim.save(tmp_path / "slide.gif")) as im:
        assert im.size == anim.picture_size
        diff = np.abs(np.asarray(im.convert("RGB"), float) - anim.frame(0)[: h - band])
        assert diff.mean() < 2  # the picture's rows (a GIF's palette changes a few pixels)
    assert _mp4_size(anim.save(tmp_path / "slide.mp4").read_bytes()) == (w, h - band)
    html = anim.to_html5_video()
    assert f'height="{h}"' in html
    embedded = base64.b64decode(re.search(r"base64,([A-Za-z0-9+/=]+)", html).group(1))
    assert _mp4_size(embedded) == (w, h)  # the band under the picture for the controls
    assert not np.any(anim.frame(0)[h - band :] < 250)  # and it is blank


def test_a_16_9_picture_for_slides():
    from oscillation.animation._frame import picture_size

    defaults["aspect"] = "16:9"
    try:
        anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=2, dpi=50)
        w, h = anim.picture_size
        assert h / w == pytest.approx(9 / 16, abs=0.01)
        assert picture_size((8.0, 5.0), "4:3") == (8.0, 6.0)
    finally:
        reset_defaults()
    assert picture_size() == defaults["figsize"]
    with pytest.raises(ValueError, match="aspect"):
        picture_size(aspect="wide")


def test_missing_ffmpeg_is_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.setenv("OSCILLATION_FFMPEG", "")
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=2, dpi=DPI)
    with pytest.raises(RuntimeError, match="no ffmpeg"):
        anim.save(tmp_path / "a.mp4")


def test_dropped_frames_in_the_player_are_an_error(monkeypatch):
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=3, dpi=DPI)

    class Truncating:  # what matplotlib returns when it stops at the embed limit
        def to_jshtml(self, fps, default_mode):
            return 'frames[0] = "data:image/png;base64,AAAA"'

    monkeypatch.setattr(anim, "to_funcanimation", Truncating)
    with pytest.raises(RuntimeError, match="holds 1 of 3 frames"):
        anim.to_jshtml()


def test_handles_come_through_the_constructor():
    from oscillation.plots import new_figure

    fig = new_figure((2.0, 1.0), dpi=20)
    ax = fig.add_axes((0, 0, 1, 1), xlim=(0, 3), ylim=(0, 3))
    (line,) = ax.plot([0, 1], [0, 0], zorder=10)
    curves = [np.array([0.0, 1.0]), np.array([2.0, 3.0])]
    anim = SweepAnimation(
        fig, lambda i: line.set_ydata(curves[i]), [line], [0.0, 0.5], fps=2, number=16,
        omega=[0.0, 1.0], curves=curves, line=line, parameter=[0.1, 0.2], parameter_name="r",
    )  # fmt: skip
    assert anim.number == 16
    assert anim.line is line
    assert list(anim.omega) == [0.0, 1.0]
    assert line.get_animated()
    anim.set_frame(1)
    assert line.get_ydata().tolist() == [2.0, 3.0]
    assert np.array_equal(anim.frame(1), anim.redraw_frame(1))
    assert mass_spring(osc.Oscillator(1, 1, 1), frames=2, dpi=DPI, number=4).number == 4


@pytest.mark.slow
def test_save_shows_a_progress_bar_when_asked(tmp_path, capsys):
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=4, dpi=DPI)
    anim.save(tmp_path / "a.gif", progress=True)
    assert "/4 [" in capsys.readouterr().err
    anim.save(tmp_path / "b.gif")  # 4 frames, and stderr is not a terminal: no bar
    anim.save(tmp_path / "c.gif", progress=False)
    assert capsys.readouterr().err == ""
    with pytest.raises(ValueError, match="unsupported animation format"):
        anim.save(tmp_path / "d.avi")


def test_a_layout_engine_runs_once_then_the_layout_is_fixed():
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    fig = animation_figure((3.0, 2.0), 50)
    ax = fig.add_subplot()
    (dot,) = ax.plot([0.0], [0.0], "o", zorder=10)
    anim = Animation(fig, lambda i: dot.set_data([i], [i]), [dot], times=[0.0, 1.0])
    assert not isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine)
    assert ax.get_position().y0 * anim.size[1] > 44  # above the controls band
    assert np.array_equal(anim.frame(1), anim.redraw_frame(1))
