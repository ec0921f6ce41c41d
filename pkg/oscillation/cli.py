"""``python -m oscillation``: export the paper's figures, or animate any mass-spring system.

Three commands (and ``--version``)::

    python -m oscillation figures OUTDIR [--format mp4|gif|webp|png] [--only 3,11]
    python -m oscillation animate --m 1 --r 0.2 --k 1 --x0 2 --out motion.mp4
    python -m oscillation plot bode --m 1 --r 0.2 --k 1 --out bode.svg

``figures`` writes each static figure as ``figNN.png`` and each animation in the
chosen format (``png`` gives a sheet of four frames, as the printed paper shows
them), with a progress bar. ``animate`` renders one system (with a progress bar on a
terminal), ``plot`` draws its displacement, Bode plot, amplitude or phase to PNG, SVG
or PDF (by the suffix of ``--out``). Both take the forces ``--impulse AT STRENGTH``,
``--step AT AMPLITUDE``, ``--pulse AT WIDTH STRENGTH`` (or ``--pulse-height AT WIDTH
HEIGHT``), ``--ramp AT SLOPE`` and ``--harmonic F0 OMEGA``
(``--sin`` for a sine), added together. Numbers on the command line are read as
numbers only: integers, decimals or fractions such as ``1/5`` (never evaluated as
code). Bad input, including impossible physics such as ``--m 0``, an ``--out`` that
cannot be written, or an absurd ``--dpi`` or ``--frames``, ends with a usage message
naming the option and exit status 2.

Examples
--------
>>> parse_number("1/5"), parse_number("0.25"), parse_number("3")
(Fraction(1, 5), 0.25, 3)
"""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .forcing import Force
    from .model import Oscillator

__all__ = ["build_parser", "main", "parse_figure_list", "parse_number"]

_INT = re.compile(r"[+-]?\d+")
_FLOAT = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
FORMATS = ("mp4", "gif", "webp", "png")
KINDS = ("displacement", "bode", "amplitude", "phase")
MAX_DPI = 2000
MAX_FRAMES = 10_000


def parse_number(text: str) -> int | float | Fraction:
    """Read an int, a decimal or a fraction ``p/q``; anything else is an error.

    Parameters
    ----------
    text : str
        What was typed.

    Returns
    -------
    int, float or Fraction

    Raises
    ------
    argparse.ArgumentTypeError
        When ``text`` is not such a number (or is infinite, NaN, or ``p/0``).

    Examples
    --------
    >>> parse_number("-2"), parse_number("1e-3"), parse_number(" 3/4 ")
    (-2, 0.001, Fraction(3, 4))
    >>> parse_number("__import__('os')")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: not a number: "__import__('os')"
    """
    s = text.strip()
    if "/" in s:
        num, _, den = s.partition("/")
        num, den = num.strip(), den.strip()
        if _INT.fullmatch(num) and _INT.fullmatch(den):
            if int(den) == 0:
                raise argparse.ArgumentTypeError(f"zero denominator in {text!r}")
            return Fraction(int(num), int(den))
        raise argparse.ArgumentTypeError(f"not a number: {text!r} (a fraction is p/q, integers)")
    if _INT.fullmatch(s):
        return int(s)
    if _FLOAT.fullmatch(s):
        value = float(s)
        if math.isfinite(value):
            return value
    raise argparse.ArgumentTypeError(f"not a number: {text!r}")


def _frames(text: str) -> int:
    """``--frames``: a number, checked as every frame count is (``_numbers.check_count``)."""
    from ._numbers import check_count

    try:
        count = check_count("frames", parse_number(text))
    except (TypeError, ValueError) as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    if count > MAX_FRAMES:
        raise argparse.ArgumentTypeError(f"at most {MAX_FRAMES} frames, got {text!r}")
    return count


def _positive(text: str) -> int | float | Fraction:
    value = parse_number(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


def _dpi(text: str) -> float:
    """``--dpi``: a resolution in ``(0, MAX_DPI]``."""
    value = parse_number(text)
    if not 0 < value <= MAX_DPI:
        raise argparse.ArgumentTypeError(
            f"expected a resolution above 0 and at most {MAX_DPI}, got {text!r}"
        )
    return float(value)


def parse_figure_list(text: str) -> list[int]:
    """Read ``"3,11"`` or ``"1-5,9"`` into figure numbers (each one of the paper's).

    Parameters
    ----------
    text : str
        Comma-separated figure numbers and ranges ``lo-hi`` (both ends included).

    Returns
    -------
    list of int
        The figure numbers in the order given, each once.

    Raises
    ------
    argparse.ArgumentTypeError
        When ``text`` is not such a list, or names a figure the paper does not have
        (checked against ``oscillation.figures.FIGURES``).

    Examples
    --------
    >>> parse_figure_list("1-3,11")
    [1, 2, 3, 11]
    >>> parse_figure_list("21")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: the paper has figures 1 to 20, got 21
    """
    from .figures import figure_info

    out: list[int] = []
    for part in text.split(","):
        part = part.strip()
        lo, sep, hi = part.partition("-")
        if not _INT.fullmatch(lo) or (sep and not _INT.fullmatch(hi)):
            raise argparse.ArgumentTypeError(f"not a list of figure numbers: {text!r}")
        numbers = range(int(lo), int(hi) + 1) if sep else [int(lo)]
        for n in numbers:
            try:
                figure_info(n)
            except ValueError as exc:
                raise argparse.ArgumentTypeError(str(exc)) from None
            if n not in out:
                out.append(n)
    if not out:
        raise argparse.ArgumentTypeError(f"no figure numbers in {text!r}")
    return out


#: The force options: the flag, the names of its numbers, and its help.
_FORCE_OPTIONS = (
    ("--impulse", ("AT", "STRENGTH"), "a hammer blow STRENGTH*delta(t-AT)"),
    ("--step", ("AT", "AMPLITUDE"), "a constant force AMPLITUDE switched on at t = AT"),
    (
        "--pulse",
        ("AT", "WIDTH", "STRENGTH"),
        "a rectangular pulse of area STRENGTH from AT to AT+WIDTH",
    ),
    (
        "--pulse-height",
        ("AT", "WIDTH", "HEIGHT"),
        "a rectangular pulse of force HEIGHT from AT to AT+WIDTH (area HEIGHT*WIDTH)",
    ),
    ("--ramp", ("AT", "SLOPE"), "a force SLOPE*(t-AT) growing from t = AT"),
    (
        "--harmonic",
        ("F0", "OMEGA"),
        "a driving force F0*cos(OMEGA t) (with --sin: F0*sin(OMEGA t))",
    ),
)


def _system_arguments(parser: argparse.ArgumentParser) -> None:
    """The oscillator, its initial state and the forces, shared by ``animate`` and ``plot``."""
    parser.add_argument("--m", type=parse_number, required=True, help="mass (kg), > 0")
    parser.add_argument("--r", type=parse_number, default=0, help="damping constant, >= 0")
    parser.add_argument("--k", type=parse_number, required=True, help="spring constant, > 0")
    parser.add_argument("--x0", type=parse_number, default=0, help="initial displacement")
    parser.add_argument("--v0", type=parse_number, default=0, help="initial velocity")
    for flag, metavar, text in _FORCE_OPTIONS:
        parser.add_argument(
            flag, type=parse_number, nargs=len(metavar), metavar=metavar, help=text
        )
    parser.add_argument("--sin", action="store_true", help="use sine for --harmonic")


def _dpi_option(parser: argparse.ArgumentParser, default: float) -> None:
    """``--dpi`` of an animating subcommand, with the animations' default resolution."""
    parser.add_argument("--dpi", type=_dpi, default=default,
                        help=f"resolution (default {default})")  # fmt: skip


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``python -m oscillation``.

    Returns
    -------
    argparse.ArgumentParser
        With ``--version`` and the subcommands ``figures``, ``animate`` and ``plot``;
        each parsed namespace carries ``command`` and ``subparser`` (the subcommand's
        parser, for its usage errors).

    Examples
    --------
    >>> args = build_parser().parse_args(["figures", "out", "--only", "3,11"])
    >>> args.only, args.format
    ([3, 11], 'mp4')
    """
    parser = argparse.ArgumentParser(
        prog="python -m oscillation",
        description="Figures and animations of free and forced harmonic oscillations.",
    )
    from . import __version__
    from .animation import defaults

    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    fig = sub.add_parser("figures", help="write the paper's twenty figures to a folder")
    fig.add_argument("outdir", type=Path, help="output folder (created if missing)")
    fig.add_argument(
        "--format", choices=FORMATS, default="mp4",
        help="format of the animations (static figures are always PNG; png writes a "
        "sheet of four frames); default mp4",
    )  # fmt: skip
    fig.add_argument("--only", type=parse_figure_list, help="figure numbers, e.g. 3,11 or 1-5")
    fig.add_argument(
        "--frames", type=_frames,
        help=f"frames per animation (default {defaults['frames']} for the mass-spring "
        "ones, the paper's count for the others)",
    )  # fmt: skip
    _dpi_option(fig, defaults["dpi"])
    fig.add_argument("--quiet", action="store_true", help="no progress bar")
    fig.set_defaults(subparser=fig)

    ani = sub.add_parser("animate", help="animate one mass-spring system")
    _system_arguments(ani)
    ani.add_argument("--duration", type=_positive, default=14, help="seconds simulated")
    ani.add_argument(
        "--frames", type=_frames, default=defaults["frames"],
        help=f"number of frames (default {defaults['frames']})",
    )  # fmt: skip
    ani.add_argument(
        "--fps", type=_positive, default=defaults["fps"],
        help=f"frames per second (default {defaults['fps']:g})",
    )  # fmt: skip
    _dpi_option(ani, defaults["dpi"])
    ani.add_argument("--energy", action="store_true", help="add the energy bar")
    ani.add_argument("--quiet", action="store_true", help="no progress bar")
    ani.add_argument("--out", type=Path, required=True, help="output file: .mp4, .gif or .webp")
    ani.set_defaults(subparser=ani)

    plot = sub.add_parser("plot", help="plot one mass-spring system to PNG, SVG or PDF")
    plot.add_argument(
        "kind", nargs="?", choices=KINDS, default="displacement",
        help="what to plot (default displacement)",
    )  # fmt: skip
    _system_arguments(plot)
    plot.add_argument("--duration", type=_positive, default=20, help="seconds plotted")
    plot.add_argument(
        "--omega", type=parse_number, nargs=2, metavar=("LOW", "HIGH"),
        help="frequency span (rad/s) of bode, amplitude and phase",
    )  # fmt: skip
    plot.add_argument("--dpi", type=_dpi, default=100, help="resolution of a PNG")
    plot.add_argument("--out", type=Path, required=True, help="output file: .png, .svg or .pdf")
    plot.set_defaults(subparser=plot)
    return parser


def _contact_sheet(anim: object, path: Path) -> None:
    """Four evenly spaced frames in a 2 x 2 grid, as the printed paper shows animations."""
    import numpy as np

    from ._optional import require

    Image = require("PIL.Image", purpose="the contact sheet")

    n = anim.frame_count  # type: ignore[attr-defined]
    picks = sorted({round(i * (n - 1) / 3) for i in range(4)})
    frames = [anim.frame(i) for i in picks]  # type: ignore[attr-defined]
    while len(frames) < 4:
        frames.append(np.full_like(frames[0], 255))
    sheet = np.concatenate(
        [np.concatenate(frames[:2], axis=1), np.concatenate(frames[2:], axis=1)], axis=0
    )
    Image.fromarray(sheet).save(path)


def _figures(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    from ._optional import require

    tqdm = require("tqdm", purpose="the progress bar").tqdm

    from .animation import find_ffmpeg
    from .figures import FIGURES, figure

    if args.format == "mp4" and find_ffmpeg() is None:
        parser.error("no ffmpeg found for --format mp4: use --format gif, webp or png")
    try:
        args.outdir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        parser.error(f"cannot create {args.outdir}: {exc.strerror}")
    numbers = args.only or sorted(FIGURES)
    bar = tqdm(numbers, desc="figures", unit="fig", disable=args.quiet, file=sys.stderr)
    for n in bar:
        bar.set_postfix_str(f"Fig. {n}")
        obj = figure(n, frames=args.frames, dpi=args.dpi)
        if not FIGURES[n].animated:
            obj.savefig(args.outdir / f"fig{n:02d}.png")
        elif args.format == "png":
            _contact_sheet(obj, args.outdir / f"fig{n:02d}.png")
        else:
            obj.save(args.outdir / f"fig{n:02d}.{args.format}")
    return 0


def _system_and_force(
    args: argparse.Namespace, parser: argparse.ArgumentParser
) -> tuple[Oscillator, Force | None]:
    """The Oscillator and the sum of the forces given (None for none); a usage error else."""
    from .forcing import Harmonic, Impulse, Pulse, Ramp, Step
    from .model import Oscillator

    if args.sin and args.harmonic is None:
        parser.error("--sin needs --harmonic F0 OMEGA")
    try:
        system = Oscillator(args.m, args.r, args.k)
        terms: list[Force] = []
        if args.impulse is not None:
            terms.append(Impulse(args.impulse[1], at=args.impulse[0]))
        if args.step is not None:
            terms.append(Step(args.step[1], at=args.step[0]))
        if args.pulse is not None:
            at, width, strength = args.pulse
            terms.append(Pulse(strength, width=width, at=at))
        if args.pulse_height is not None:
            at, width, height = args.pulse_height
            terms.append(Pulse(height=height, width=width, at=at))
        if args.ramp is not None:
            terms.append(Ramp(args.ramp[1], at=args.ramp[0]))
        if args.harmonic is not None:
            kind = "sin" if args.sin else "cos"
            terms.append(Harmonic(args.harmonic[0], args.harmonic[1], kind=kind))
    except (ValueError, TypeError) as exc:
        parser.error(str(exc))
    force = terms[0] if len(terms) == 1 else (sum(terms[1:], terms[0]) if terms else None)
    return system, force


def _check_out(path: Path, suffixes: Sequence[str], parser: argparse.ArgumentParser) -> str:
    """The lower-case suffix of ``--out``; a usage error when it cannot be written."""
    suffix = path.suffix.lower()
    if path.is_dir():
        parser.error(f"--out names a folder, not a file: {path}")
    if suffix not in suffixes:
        parser.error(f"--out must end in {', '.join(suffixes)}, got {path.name!r}")
    folder = path.parent
    if not folder.is_dir():
        parser.error(f"the folder of --out does not exist: {folder}")
    if not os.access(folder, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        parser.error(f"--out cannot be written (no permission): {path}")
    return suffix


def _animate(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    from .animation import find_ffmpeg, mass_spring

    suffix = _check_out(args.out, (".mp4", ".gif", ".webp"), parser)
    if suffix == ".mp4" and find_ffmpeg() is None:
        parser.error("no ffmpeg found to write .mp4: use a .gif or .webp file")
    system, force = _system_and_force(args, parser)
    anim = mass_spring(
        system, x0=args.x0, v0=args.v0, force=force, duration=float(args.duration),
        frames=args.frames, fps=float(args.fps), dpi=args.dpi, energy=args.energy,
    )  # fmt: skip
    show = not args.quiet and sys.stderr is not None and sys.stderr.isatty()
    try:
        anim.save(args.out, progress=show)
    except OSError as exc:
        parser.error(f"--out cannot be written: {args.out}: {exc.strerror or exc}")
    print(f"wrote {args.out} ({anim.frame_count} frames)")
    return 0


def _plot(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    import matplotlib.pyplot as plt

    from . import plots
    from .plots._format import describe_force, system_text

    _check_out(args.out, (".png", ".svg", ".pdf"), parser)
    system, force = _system_and_force(args, parser)
    omega = None if args.omega is None else (float(args.omega[0]), float(args.omega[1]))
    try:
        if args.kind == "bode":
            ax = plots.plot_bode(system, omega)[0]
        elif args.kind == "amplitude":
            amplitude = 1 if args.harmonic is None else args.harmonic[0]
            ax = plots.plot_amplitude(system, amplitude=amplitude, omega=omega)
        elif args.kind == "phase":
            ax = plots.plot_phase(system, omega=omega)
        else:
            span = (0.0, float(args.duration))
            ax = plots.plot_displacement(system, x0=args.x0, v0=args.v0, force=force, t=span)
    except ValueError as exc:
        parser.error(str(exc))
    title = system_text(system)
    if args.kind == "displacement":
        title += f", x(0) = {args.x0}, v(0) = {args.v0}, f(t) = {describe_force(force)}"
    ax.set_title(title, wrap=True)
    try:
        ax.figure.savefig(args.out, dpi=args.dpi)
    except OSError as exc:
        parser.error(f"--out cannot be written: {args.out}: {exc.strerror or exc}")
    finally:
        plt.close(ax.figure)
    print(f"wrote {args.out}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (2 for a usage error).

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 on success, 2 for bad arguments (after printing the usage and the reason).

    Examples
    --------
    >>> import contextlib, io
    >>> with contextlib.redirect_stderr(io.StringIO()) as err:
    ...     status = main(["animate", "--m", "-1", "--k", "1", "--out", "x.gif"])
    >>> status, "m must be positive, got -1" in err.getvalue()
    (2, True)
    """
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        run = {"figures": _figures, "animate": _animate, "plot": _plot}[args.command]
        return run(args, args.subparser)
    except SystemExit as exc:
        code = exc.code
        return code if isinstance(code, int) else (0 if code is None else 2)
