"""Animations: frames follow response(), blitting equals a full redraw, small embeds, export."""

from __future__ import annotations

import base64
import math
import re

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

import oscillation as osc
from oscillation.animation import (
    Animation,
    MassSpringAnimation,
    PulseAnimation,
    SweepAnimation,
    mass_spring,
    phase_sweep,
    pulse_convergence,
    resonance_sweep,
)
from oscillation.plots._format import describe_force

DPI = 40  # small frames keep these tests fast


@pytest.fixture(scope="module")
def forced():
    system = osc.Oscillator(1, 0.25, 4)
    force = osc.Harmonic(2, 2, kind="sin")
    return mass_spring(system, force=force, duration=20, frames=12, dpi=DPI), system, force


@pytest.fixture(scope="module")
def blow():
    system = osc.Oscillator(1, 3, 1)
    force = osc.Impulse(5, at=math.pi)
    return mass_spring(system, force=force, duration=14, frames=15, dpi=DPI), system, force


def test_frame_times_and_count(forced):
    anim, _, _ = forced
    assert anim.frame_count == len(anim) == 12
    assert np.array_equal(anim.times, np.linspace(0.0, 20.0, 12))
    assert len(anim.frames) == 12
    w, h = anim.size
    assert anim.frames[0].shape == (h, w, 3)
    assert anim.frames[0].dtype == np.uint8


def test_marker_and_mass_follow_response(forced):
    anim, system, force = forced
    expected = system.response(anim.times, force=force)
    for i, t in enumerate(anim.times):
        anim.set_frame(i)
        mx, my = anim.marker.get_data()
        assert mx[0] == t
        assert my[0] == pytest.approx(expected[i], abs=1e-12)
        left = anim.drawing.mass_left(expected[i])
        assert anim.drawing.mass.get_x() == pytest.approx(left, abs=1e-12)
        assert anim.drawing.spring.get_xdata()[-1] == pytest.approx(left, abs=1e-12)
        _, fy = anim.force_marker.get_data()
        assert fy[0] == pytest.approx(2 * math.sin(2 * t), abs=1e-12)


def test_marker_matches_paper_solution_undamped():
    # Fig. 2's motion is x(t) = 2 cos t: checked against the formula, not our solver.
    anim = mass_spring(osc.Oscillator(1, 0, 1), x0=2, duration=14, frames=8, dpi=DPI)
    for i, t in enumerate(anim.times):
        anim.set_frame(i)
        assert anim.marker.get_ydata()[0] == pytest.approx(2 * math.cos(t), abs=1e-12)
    assert anim.drawing.dashpot is None


def test_hammer_flash_only_right_after_the_blow(blow):
    anim, _, _ = blow
    star, _ = anim.drawing.flash
    dt = anim.times[1] - anim.times[0]
    shown = []
    for i, t in enumerate(anim.times):
        anim.set_frame(i)
        shown.append(star.get_visible())
        assert star.get_visible() == (math.pi <= t < math.pi + 2.5 * dt)
    assert any(shown)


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


@pytest.mark.slow
def test_sweeps_and_pulse_blit_equal_redraw():
    system = osc.Oscillator(1, 3, 1)
    for anim in (
        pulse_convergence(system, math.pi, [3.0, 1.0, 0.1], 5, dpi=DPI),
        resonance_sweep([0.1, 0.7, 1.4], dpi=DPI),
        phase_sweep([0.1, 0.7, 1.4], dpi=DPI),
    ):
        for i in range(anim.frame_count):
            assert np.array_equal(anim.frame(i), anim.redraw_frame(i))


@pytest.mark.slow
def test_pulse_convergence_tends_to_the_impulse_response():
    system = osc.Oscillator(1, 3, 1)
    widths = [3.0, 1.0, 0.3, 0.1]
    anim = pulse_convergence(system, math.pi, widths, 5, t_max=5 * math.pi, dpi=DPI)
    assert anim.parameter.tolist() == widths
    assert anim.parameter_name == "eps"
    assert np.all(np.diff(anim.errors) < 0)
    # The paper's Dirac response: sqrt(5) (e^{(-3+sqrt5)(t-pi)/2} - e^{-(3+sqrt5)(t-pi)/2}).
    t = anim.t
    s5 = math.sqrt(5)
    tau = np.clip(t - math.pi, 0, None)
    paper = np.where(
        t >= math.pi, s5 * (np.exp((-3 + s5) * tau / 2) - np.exp(-(3 + s5) * tau / 2)), 0.0
    )
    delta_line = anim.figure.axes[0].get_lines()[0]
    assert np.allclose(delta_line.get_ydata(), paper, atol=1e-9)
    anim.set_frame(3)
    diff = np.abs(anim.pulse_line.get_ydata() - paper)
    assert np.max(diff) < 0.3  # about strength * eps / 2 at the start of the pulse
    assert np.max(diff[t > math.pi + 1]) < 0.1  # and smaller once it is over
    assert "ε = 0.1" in anim.moving[1].get_text()


def test_resonance_sweep_curves_are_the_amplitude():
    rs = [0.25, 0.5]
    anim = resonance_sweep(rs, m=1, k=4, amplitude=2)
    w = anim.omega
    for i, r in enumerate(rs):
        anim.set_frame(i)
        paper = 2 / np.sqrt(w**4 - 8 * w**2 + 16 + r**2 * w**2)
        assert np.allclose(anim.line.get_ydata(), paper, rtol=1e-12)
        assert f"r = {r:.2f}" in anim.moving[2].get_text()


def test_phase_sweep_curves_are_the_argument():
    rs = [0.25, 1.0]
    anim = phase_sweep(rs, m=1, k=4)
    w = anim.omega
    for i, r in enumerate(rs):
        anim.set_frame(i)
        assert np.allclose(anim.line.get_ydata(), np.arctan2(-r * w, 4 - w**2), atol=1e-12)


def test_no_pyplot_figure_is_left_open(forced):
    plt.close("all")
    mass_spring(osc.Oscillator(1, 1, 1), x0=1, frames=2, dpi=DPI)
    resonance_sweep([0.5], dpi=DPI)
    assert plt.get_fignums() == []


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
            assert im.size == anim.size
    assert mp4.read_bytes()[4:8] == b"ftyp"
    with pytest.raises(ValueError, match="unsupported"):
        anim.save(tmp_path / "a.avi")


def test_missing_ffmpeg_is_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.setenv("OSCILLATION_FFMPEG", "")
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=2, dpi=DPI)
    with pytest.raises(RuntimeError, match="no ffmpeg"):
        anim.save(tmp_path / "a.mp4")


def test_bad_arguments():
    system = osc.Oscillator(1, 1, 1)
    with pytest.raises(ValueError, match="frames must be a positive integer, got 0"):
        mass_spring(system, frames=0)
    for bad in (True, 2.5, "3"):  # one check for every frame count (figure() and the CLI too)
        with pytest.raises(TypeError, match=f"frames must be a positive integer, got {bad!r}"):
            mass_spring(system, frames=bad)
    with pytest.raises(ValueError, match="duration"):
        mass_spring(system, duration=-1)
    with pytest.raises(ValueError, match="widths"):
        pulse_convergence(system, 1.0, [1.0, -1.0])
    with pytest.raises(ValueError, match="r_values"):
        resonance_sweep([])
    anim = resonance_sweep([0.5], dpi=DPI)
    with pytest.raises(IndexError):
        anim.set_frame(1)


def test_describe_force_and_animation_repr():
    assert (
        describe_force(osc.Impulse(5, at=math.pi) + osc.Harmonic(2, 2)) == "5 δ(t − π) + 2 cos(2t)"
    )
    assert describe_force(osc.Step(3, at=1)) == "3 u(t − 1)"
    assert isinstance(resonance_sweep([0.5], dpi=DPI), Animation)
    assert repr(resonance_sweep([0.5, 1], dpi=DPI)).startswith("<Animation: 2 frames")


@pytest.mark.slow
def test_energy_bar_adds_up_to_the_initial_energy():
    system = osc.Oscillator(1, 0.5, 1)
    anim = mass_spring(system, x0=2, duration=10, frames=6, dpi=DPI, energy=True)
    t = anim.times
    x = system.response(t, x0=2)
    v = system.velocity(t, x0=2)
    for i in range(anim.frame_count):
        anim.set_frame(i)
        kinetic, potential, dissipated = (bar.get_width() for bar in anim.energy_bars)
        assert kinetic == pytest.approx(0.5 * v[i] ** 2, abs=1e-12)
        assert potential == pytest.approx(0.5 * x[i] ** 2, abs=1e-12)
        assert kinetic + potential + dissipated == pytest.approx(2.0, abs=1e-4)  # k x0^2 / 2
        assert anim.energy_bars[1].get_x() == pytest.approx(kinetic)
        assert np.array_equal(anim.frame(i), anim.redraw_frame(i))


def test_dropped_frames_in_the_player_are_an_error(monkeypatch):
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=3, dpi=DPI)

    class Truncating:  # what matplotlib returns when it stops at the embed limit
        def to_jshtml(self, fps, default_mode):
            return 'frames[0] = "data:image/png;base64,AAAA"'

    monkeypatch.setattr(anim, "to_funcanimation", Truncating)
    with pytest.raises(RuntimeError, match="holds 1 of 3 frames"):
        anim.to_jshtml()


@pytest.mark.slow
def test_builders_return_their_documented_subclasses():
    system = osc.Oscillator(1, 3, 1)
    anim = mass_spring(system, x0=1, frames=2, dpi=DPI)
    assert isinstance(anim, MassSpringAnimation)
    assert anim.number is None  # set only by figures.figure
    assert anim.force_marker is None  # no continuous force
    assert anim.energy_bars is None
    assert isinstance(pulse_convergence(system, 1.0, [1.0], dpi=DPI), PulseAnimation)
    assert isinstance(phase_sweep([0.5], dpi=DPI), SweepAnimation)


def test_pulse_convergence_errors_are_convergence_pulse_errors():
    # Fig. 11's animation and convergence.pulse_errors measure the same thing, on the same grid.
    system, widths = osc.Oscillator(1, 3, 1), [3.0, 0.5, 0.1]
    anim = pulse_convergence(system, math.pi, widths, 5, dpi=DPI)
    assert anim.t[-1] == pytest.approx(5 * math.pi)  # the default t_max, 5 at
    errors = osc.convergence.pulse_errors(system, math.pi, widths, 5, num=anim.t.size)
    assert np.array_equal(errors, anim.errors)
    with pytest.raises(ValueError, match="widths"):
        osc.convergence.pulse_errors(system, math.pi, [0.1, 0.0])


@pytest.mark.parametrize("r", [0.25, 1.0, 2.0, 2.5, 3.0])
def test_resonance_dot_is_the_papers_peak(r):
    # m = 1, k = 4, F0 = 2: the peak of 2 |H(iw)| is at w_r = sqrt(4 - r^2/2), of height
    # 2 / (r sqrt(4 - r^2/4)); shown only when w_r exists and lies in the axis 1..3.
    anim = resonance_sweep([r], dpi=DPI)
    anim.set_frame(0)
    dot = anim.moving[1]
    wr2 = 4 - r * r / 2
    if wr2 > 1:
        assert dot.get_xdata()[0] == pytest.approx(math.sqrt(wr2), rel=1e-12)
        assert dot.get_ydata()[0] == pytest.approx(2 / (r * math.sqrt(4 - r * r / 4)), rel=1e-12)
        assert max(anim.line.get_ydata()) <= dot.get_ydata()[0] * (1 + 1e-12)
    else:
        assert len(dot.get_xdata()) == 0
    assert anim.moving[2].get_text() == f"r = {r:.2f} N s/m"


def test_phase_dot_marks_minus_half_pi_at_the_natural_frequency():
    anim = phase_sweep([0.25, 1.0], dpi=DPI)
    for i in range(2):
        anim.set_frame(i)
        assert list(anim.moving[1].get_xdata()) == [2.0]
        assert list(anim.moving[1].get_ydata()) == [-math.pi / 2]
        i0 = int(np.flatnonzero(anim.omega == 2.0)[0])  # w0 = 2 lies on the grid
        assert anim.line.get_ydata()[i0] == pytest.approx(-math.pi / 2, abs=1e-15)


def test_not_a_system_is_a_type_error():
    for build in (
        lambda: mass_spring((1, 2, 3)),
        lambda: pulse_convergence((1, 2, 3), 1.0, [0.5]),
    ):
        with pytest.raises(TypeError, match=r"system must be an Oscillator, got \(1, 2, 3\)"):
            build()


def test_the_animation_namespace_holds_its_names():
    from oscillation import animation
    from oscillation.animation import _player

    assert all(hasattr(animation, name) for name in animation.__all__)
    assert "matplotlib" not in _player.__dict__  # the engine imports matplotlib on use only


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
    assert anim.omega.tolist() == [0.0, 1.0]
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


# -- the frame's layout: nothing under the video's controls, nothing clipped or overprinted --
def _text_boxes(anim):
    """(name, window extent) of every label and text of the frame, in display pixels."""
    anim.frame(0)  # a full draw of the background: ticks and aspect are up to date
    fig = anim.figure
    renderer = fig.canvas.get_renderer()
    boxes = [(f"figure text {t.get_text()!r}", t.get_window_extent(renderer)) for t in fig.texts]
    for n, ax in enumerate(fig.axes):
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            box = axis.get_tightbbox(renderer) if ax.axison else None
            if box is not None and box.width > 0:
                boxes.append((f"axes {n} {name} axis (tick labels, label)", box))
        texts = [ax.title, *ax.texts]
        for text in texts:
            if text.get_visible() and text.get_text():
                boxes.append(
                    (f"axes {n} text {text.get_text()!r}", text.get_window_extent(renderer))
                )
        if ax.get_legend() is not None:
            boxes.append((f"axes {n} legend", ax.get_legend().get_window_extent(renderer)))
    return boxes


def _layout_cases():
    from oscillation.figures import ANIMATED, figure

    system = osc.Oscillator(1, 0.2, 4)
    force = osc.Harmonic(2, 2, kind="sin")
    cases = {f"fig{n}": (lambda n=n: figure(n, frames=3)) for n in ANIMATED}
    cases["energy"] = lambda: mass_spring(system, x0=2, frames=3, energy=True)
    cases["energy forced"] = lambda: mass_spring(system, force=force, frames=3, energy=True)
    cases["energy forced, 14 pt"] = lambda: mass_spring(system, force=force, frames=3, energy=True)
    return cases


@pytest.mark.slow
@pytest.mark.parametrize("case", list(_layout_cases()))
def test_labels_clear_the_controls_band_and_each_other(case):
    from oscillation.animation._frame import CONTROLS_BAND_PX

    with mpl.rc_context({"font.size": 14 if "14 pt" in case else 10}):
        anim = _layout_cases()[case]()  # at the book's 100 dpi: a frame pixel is a CSS pixel
        boxes = _text_boxes(anim)
    w, h = anim.size
    assert len(boxes) >= 3
    for name, box in boxes:
        # inside the frame (nothing clipped) and above the band the controls cover
        assert box.x0 >= 0, (name, box)
        assert box.x1 <= w, (name, box)
        assert box.y1 <= h, (name, box)
        assert box.y0 >= CONTROLS_BAND_PX, (name, box)
    for i, (name, box) in enumerate(boxes):  # no text overprints another
        for other, obox in boxes[i + 1 :]:
            if name.split(" ")[:2] == other.split(" ")[:2] and "axis" in name + other:
                continue  # an Axes' own axis and its texts inside it
            assert not box.overlaps(obox), (name, other)


@pytest.mark.slow
def test_the_scale_note_sits_under_the_mechanism_clear_of_the_titles():
    from oscillation.figures import figure

    for n in (19, 20):
        boxes = dict(_text_boxes(figure(n, frames=2)))
        (note,) = [b for name, b in boxes.items() if "displacement drawn" in name]
        (title,) = [b for name, b in boxes.items() if name.startswith("figure text")]
        assert note.y1 < title.y0


def test_energy_legend_and_ticks_are_legible():
    anim = mass_spring(osc.Oscillator(1, 0.2, 1), x0=2, frames=2, energy=True)
    ax = anim.energy_bars[0].axes
    size = mpl.rcParams["font.size"]
    texts = [*ax.get_legend().get_texts(), *ax.get_xticklabels(), ax.yaxis.label]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "kinetic", "potential", "dissipated",
    ]  # fmt: skip
    assert all(t.get_fontsize() >= 0.8 * size for t in texts)


def test_a_layout_engine_runs_once_then_the_layout_is_fixed():
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    from oscillation.animation import animation_figure

    fig = animation_figure((3.0, 2.0), 50)
    ax = fig.add_subplot()
    (dot,) = ax.plot([0.0], [0.0], "o", zorder=10)
    anim = Animation(fig, lambda i: dot.set_data([i], [i]), [dot], times=[0.0, 1.0])
    assert not isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine)
    assert ax.get_position().y0 * anim.size[1] > 44  # above the controls band
    assert np.array_equal(anim.frame(1), anim.redraw_frame(1))
