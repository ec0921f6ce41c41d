"""The command line: every figure in one command, numbers read as numbers, usage errors."""

from __future__ import annotations

import argparse
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest
from PIL import Image

from oscillation.animation._frame import CONTROLS_BAND_PX
from oscillation.cli import build_parser, main, parse_figure_list, parse_number
from oscillation.figures import ANIMATED, STATIC


@pytest.mark.parametrize(
    ("text", "value"),
    [("1", 1), ("-3", -3), ("0.25", 0.25), (".5", 0.5), ("1e-3", 0.001), ("1/5", Fraction(1, 5)),
     (" -2 / 4 ", Fraction(-1, 2)), ("7.", 7.0)],
)  # fmt: skip
def test_numbers(text, value):
    got = parse_number(text)
    assert got == value
    assert type(got) is type(value)


@pytest.mark.parametrize(
    "text", ["", "abc", "2**3", "1/0", "1.5/2", "nan", "inf", "1e999", "__import__('os')", "0x10",
             "1/2/3", "pi"],
)  # fmt: skip
def test_not_numbers(text):
    with pytest.raises(argparse.ArgumentTypeError):
        parse_number(text)


def test_figure_lists():
    assert parse_figure_list("3,11") == [3, 11]
    assert parse_figure_list("18-20,1") == [18, 19, 20, 1]
    for bad in ("0", "3,x", "", "5-", "1-21"):
        with pytest.raises(argparse.ArgumentTypeError):
            parse_figure_list(bad)


@pytest.mark.slow
def test_all_twenty_figures_in_one_command(tmp_path, capsys):
    out = tmp_path / "figs"
    assert main(["figures", str(out), "--format", "gif", "--frames", "3", "--dpi", "30"]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(
        [f"fig{n:02d}.png" for n in STATIC] + [f"fig{n:02d}.gif" for n in ANIMATED]
    )
    with Image.open(out / "fig02.gif") as im:
        assert im.n_frames == 3
    assert "20/20" in capsys.readouterr().err  # the progress bar


@pytest.mark.slow
def test_only_and_other_formats(tmp_path):
    assert main(["figures", str(tmp_path), "--only", "3,11", "--frames", "4", "--dpi", "30",
                 "--quiet"]) == 0  # fmt: skip
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig03.png", "fig11.mp4"]
    assert (tmp_path / "fig11.mp4").read_bytes()[4:8] == b"ftyp"
    assert main(["figures", str(tmp_path), "--only", "12", "--format", "png", "--frames", "4",
                 "--dpi", "30", "--quiet"]) == 0  # fmt: skip
    with Image.open(tmp_path / "fig12.png") as sheet:  # four frames, 2 x 2
        # 6.4 x 4 inches at 30 dpi, plus the band kept for the video's controls
        assert sheet.size == (2 * 192, 2 * (120 + CONTROLS_BAND_PX))


@pytest.mark.slow
def test_animate_writes_a_video(tmp_path, capsys):
    out = tmp_path / "motion.mp4"
    argv = ["animate", "--m", "1", "--r", "1/5", "--k", "1", "--x0", "2", "--frames", "8",
            "--duration", "10", "--dpi", "30", "--out", str(out)]  # fmt: skip
    assert main(argv) == 0
    assert out.read_bytes()[4:8] == b"ftyp"
    assert "8 frames" in capsys.readouterr().out
    gif = tmp_path / "blow.gif"
    argv = ["animate", "--m", "1", "--r", "3", "--k", "1", "--impulse", "3.14", "5",
            "--frames", "5", "--dpi", "30", "--energy", "--out", str(gif)]  # fmt: skip
    assert main(argv) == 0
    with Image.open(gif) as im:
        assert im.n_frames == 5


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["animate", "--m", "0", "--k", "1", "--out", "x.mp4"], "m must be positive, got 0"),
        (
            ["animate", "--m", "1", "--r", "-1", "--k", "1", "--out", "x.mp4"],
            "r must be non-negative",
        ),
        (["animate", "--m", "abc", "--k", "1", "--out", "x.mp4"], "not a number: 'abc'"),
        (["animate", "--m", "1", "--k", "1", "--out", "x.avi"], "--out must end in"),
        (
            ["animate", "--m", "1", "--k", "1", "--frames", "2.5", "--out", "x.mp4"],
            "frames must be a positive integer, got 2.5",
        ),
        (
            ["animate", "--m", "1", "--k", "1", "--harmonic", "2", "0", "--out", "x.mp4"],
            "omega must be positive",
        ),
        (["animate", "--m", "1", "--k", "1"], "--out"),
        (["figures", "out", "--only", "25"], "the paper has figures 1 to 20, got 25"),
        (["figures", "out", "--frames", "0"], "frames must be a positive integer, got 0"),
        (["figures", "out", "--format", "avi"], "invalid choice"),
        (["frobnicate"], "invalid choice"),
        (["animate", "--m", "1", "--k", "1", "--dpi", "0", "--out", "x.gif"], "argument --dpi"),
        (["animate", "--m", "1", "--k", "1", "--dpi", "-5", "--out", "x.gif"], "argument --dpi"),
        (["plot", "--m", "1", "--k", "1", "--dpi", "2001", "--out", "x.png"], "argument --dpi"),
        (["figures", "out", "--dpi", "1e6"], "argument --dpi"),
        (
            ["animate", "--m", "1", "--k", "1", "--frames", "10001", "--out", "x.gif"],
            "argument --frames: at most 10000 frames",
        ),
        (["plot", "--m", "1", "--k", "1", "--out", "."], "--out names a folder"),
        (["animate", "--m", "1", "--k", "1", "--out", "/"], "--out names a folder"),
        (["plot", "--m", "1", "--k", "1", "--out", "x.gif"], "--out must end in .png, .svg"),
        (["plot", "--m", "1", "--k", "1", "--out", "nowhere/x.png"], "folder of --out"),
        (["plot", "--m", "1", "--k", "1", "--out", "/proc/x.png"], "--out cannot be written"),
        (
            ["animate", "--m", "1", "--k", "1", "--frames", "2", "--out", "/proc/x.gif"],
            "--out cannot be written",
        ),
        (["plot", "nyquist", "--m", "1", "--k", "1", "--out", "x.png"], "invalid choice"),
        (["plot", "--m", "1", "--k", "1", "--sin", "--out", "x.png"], "--sin needs --harmonic"),
        (
            ["plot", "--m", "1", "--k", "1", "--pulse", "1", "0", "1", "--out", "x.png"],
            "width must be positive",
        ),
        (
            ["plot", "bode", "--m", "1", "--k", "1", "--omega", "0", "10", "--out", "x.png"],
            "omega must be positive on a log axis",
        ),
    ],
)
def test_bad_arguments_are_usage_errors(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "usage:" in err
    assert message in err
    assert "Traceback" not in err


@pytest.mark.slow
def test_module_entry_point_exit_status():
    proc = subprocess.run(
        [sys.executable, "-m", "oscillation", "animate", "--m=-1", "--k", "1", "--out", "a.gif"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert proc.returncode == 2
    assert "m must be positive, got -1" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_version(capsys):
    import oscillation

    with pytest.raises(SystemExit) as exc:
        build_parser().parse_args(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip() == f"python -m oscillation {oscillation.__version__}"
    assert main(["--version"]) == 0


@pytest.mark.slow
@pytest.mark.parametrize("suffix", [".png", ".svg", ".pdf"])
def test_plot_formats(tmp_path, suffix, capsys):
    out = tmp_path / f"x{suffix}"
    assert (
        main(["plot", "--m", "1", "--r", "0.2", "--k", "1", "--x0", "2", "--out", str(out)]) == 0
    )
    head = out.read_bytes()[:200]
    assert {".png": b"\x89PNG", ".svg": b"<svg", ".pdf": b"%PDF"}[suffix] in head
    assert f"wrote {out}" in capsys.readouterr().out


@pytest.mark.slow
def test_plot_kinds_draw_the_system(tmp_path, monkeypatch):
    import matplotlib.figure

    drawn = []
    monkeypatch.setattr(
        matplotlib.figure.Figure, "savefig", lambda fig, *a, **k: drawn.append(fig.axes)
    )
    base = ["--m", "2", "--r", "1", "--k", "8", "--out", str(tmp_path / "x.png")]
    forces = ["--x0", "1", "--impulse", "1", "2", "--step", "3", "1", "--pulse", "5", "1/2", "1",
              "--harmonic", "1", "2", "--sin"]  # fmt: skip
    for kind in ("displacement", "bode", "amplitude", "phase"):
        assert main(["plot", kind, *base, *forces]) == 0
    displacement, bode, amplitude, phase = drawn
    # x(t) under the four forces, against the superposed closed forms (scipy's solve_ivp)
    from scipy.integrate import solve_ivp

    t, x = displacement[0].get_lines()[0].get_data()
    assert t[-1] == 20

    def rhs(time, y, m=2.0, r=1.0, k=8.0):
        f = (time >= 3) + (5 <= time < 5.5) * 2.0 + np.sin(2 * time)
        return [y[1], (f - r * y[1] - k * y[0]) / m]

    y0 = solve_ivp(rhs, (0, 1), [1.0, 0.0], rtol=1e-11, atol=1e-12, max_step=0.01).y[:, -1]
    y0[1] += 2 / 2  # the blow of strength 2 at t = 1 adds 2/m to the velocity
    late = t >= 1
    ref = solve_ivp(rhs, (1, 20), y0, t_eval=t[late], rtol=1e-11, atol=1e-12, max_step=0.01)
    np.testing.assert_allclose(x[late], ref.y[0], atol=1e-6)
    assert "f(t) = " in displacement[0].get_title()
    assert len(bode) == 2
    assert bode[0].get_xscale() == "log"
    w, a = amplitude[0].get_lines()[0].get_data()
    np.testing.assert_allclose(a, 1 / np.abs(8 - 2 * w**2 + 1j * w), rtol=1e-12)
    assert phase[0].get_ylabel().startswith("φ")


@pytest.mark.slow
def test_animate_progress_bar_on_a_terminal_only(tmp_path, capsys, monkeypatch):
    argv = ["animate", "--m", "1", "--k", "1", "--x0", "1", "--frames", "25", "--dpi", "20",
            "--out", str(tmp_path / "a.gif")]  # fmt: skip
    assert main(argv) == 0
    assert "frame" not in capsys.readouterr().err  # not a terminal: no bar
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    assert main(argv) == 0
    assert "/25 [" in capsys.readouterr().err  # tqdm's bar, erased when done
    assert main([*argv, "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_the_defaults_and_their_help_come_from_the_animations_table(monkeypatch):
    from oscillation.animation import defaults
    from oscillation.cli import build_parser

    args = build_parser().parse_args(["animate", "--m", "1", "--k", "1", "--out", "a.gif"])
    assert (args.frames, args.fps, args.dpi) == (
        defaults["frames"],
        defaults["fps"],
        defaults["dpi"],
    )
    monkeypatch.setitem(defaults, "frames", 40)
    monkeypatch.setitem(defaults, "fps", 12.0)
    parser = build_parser()
    args = parser.parse_args(["animate", "--m", "1", "--k", "1", "--out", "a.gif"])
    assert (args.frames, args.fps) == (40, 12.0)
    ani = parser.parse_args(["animate", "--m", "1", "--k", "1", "--out", "a.gif"]).subparser
    text = ani.format_help()
    assert "(default 40)" in text
    assert "(default 12)" in text


def test_pulse_height_and_ramp_options_build_those_forces(monkeypatch, tmp_path):
    """``--pulse-height AT WIDTH HEIGHT`` is the pulse of area HEIGHT*WIDTH, ``--ramp AT SLOPE``
    the force SLOPE*(t - AT): the drawn x(t) equals solve_ivp of the same force by hand."""
    import matplotlib.figure
    from scipy.integrate import solve_ivp

    drawn = []
    monkeypatch.setattr(
        matplotlib.figure.Figure, "savefig", lambda fig, *a, **k: drawn.append(fig.axes)
    )
    argv = ["plot", "--m", "1", "--r", "1/2", "--k", "4", "--pulse-height", "1", "1/2", "6",
            "--ramp", "3", "1/4", "--out", str(tmp_path / "x.png")]  # fmt: skip
    assert main(argv) == 0
    t, x = drawn[0][0].get_lines()[0].get_data()

    def force(s):
        return (6.0 if 1 <= s < 1.5 else 0.0) + (0.25 * (s - 3) if s >= 3 else 0.0)

    sol = solve_ivp(lambda s, y: [y[1], force(s) - 0.5 * y[1] - 4 * y[0]], (0, t[-1]), [0, 0],
                    t_eval=t, rtol=1e-11, atol=1e-13, max_step=0.01)  # fmt: skip
    assert np.max(np.abs(x - sol.y[0])) < 1e-7
    bad = ["plot", "--m", "1", "--k", "1", "--pulse-height", "0", "0", "1", "--out", "x.png"]
    assert main(bad) == 2
