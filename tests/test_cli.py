"""The command line: every figure in one command, numbers read as numbers, usage errors."""

from __future__ import annotations

import argparse
import subprocess
import sys
from fractions import Fraction

import pytest
from PIL import Image

from oscillation.cli import main, parse_figure_list, parse_number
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


def test_only_and_other_formats(tmp_path):
    assert main(["figures", str(tmp_path), "--only", "3,11", "--frames", "4", "--dpi", "30",
                 "--quiet"]) == 0  # fmt: skip
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig03.png", "fig11.mp4"]
    assert (tmp_path / "fig11.mp4").read_bytes()[4:8] == b"ftyp"
    assert main(["figures", str(tmp_path), "--only", "12", "--format", "png", "--frames", "4",
                 "--dpi", "30", "--quiet"]) == 0  # fmt: skip
    with Image.open(tmp_path / "fig12.png") as sheet:  # four frames, 2 x 2
        assert sheet.size == (2 * 192, 2 * 120)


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
    ],
)
def test_bad_arguments_are_usage_errors(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "usage:" in err
    assert message in err
    assert "Traceback" not in err


def test_module_entry_point_exit_status():
    proc = subprocess.run(
        [sys.executable, "-m", "oscillation", "animate", "--m=-1", "--k", "1", "--out", "a.gif"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert proc.returncode == 2
    assert "m must be positive, got -1" in proc.stderr
    assert "Traceback" not in proc.stderr
