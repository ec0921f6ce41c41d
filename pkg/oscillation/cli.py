"""``python -m oscillation``: export the paper's figures, or animate any mass-spring system.

Two commands::

    python -m oscillation figures OUTDIR [--format mp4|gif|webp|png] [--only 3,11]
    python -m oscillation animate --m 1 --r 0.2 --k 1 --x0 2 --out motion.mp4

``figures`` writes each static figure as ``figNN.png`` and each animation in the
chosen format (``png`` gives a sheet of four frames, as the printed paper shows
them), with a progress bar. Numbers on the command line are read as numbers only:
integers, decimals or fractions such as ``1/5`` (never evaluated as code). Bad
input, including impossible physics such as ``--m 0``, ends with a usage message
and exit status 2.

Examples
--------
>>> parse_number("1/5"), parse_number("0.25"), parse_number("3")
(Fraction(1, 5), 0.25, 3)
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path

__all__ = ["build_parser", "main", "parse_figure_list", "parse_number"]

_INT = re.compile(r"[+-]?\d+")
_FLOAT = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
FORMATS = ("mp4", "gif", "webp", "png")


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
    """``--frames``: a number, checked as every frame count is (style.frame_count)."""
    from .style import frame_count

    try:
        return frame_count(parse_number(text))
    except (TypeError, ValueError) as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _positive(text: str) -> int | float | Fraction:
    value = parse_number(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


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


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``python -m oscillation``.

    Returns
    -------
    argparse.ArgumentParser
        With the subcommands ``figures`` and ``animate``; each parsed namespace
        carries ``command`` and ``subparser`` (the subcommand's parser, for its
        usage errors).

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
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    fig = sub.add_parser("figures", help="write the paper's twenty figures to a folder")
    fig.add_argument("outdir", type=Path, help="output folder (created if missing)")
    fig.add_argument(
        "--format", choices=FORMATS, default="mp4",
        help="format of the animations (static figures are always PNG; png writes a "
        "sheet of four frames); default mp4",
    )  # fmt: skip
    fig.add_argument("--only", type=parse_figure_list, help="figure numbers, e.g. 3,11 or 1-5")
    fig.add_argument("--frames", type=_frames, help="frames per animation")
    fig.add_argument("--dpi", type=_positive, default=100, help="resolution (default 100)")
    fig.add_argument("--quiet", action="store_true", help="no progress bar")
    fig.set_defaults(subparser=fig)

    ani = sub.add_parser("animate", help="animate one mass-spring system")
    ani.add_argument("--m", type=parse_number, required=True, help="mass (kg), > 0")
    ani.add_argument("--r", type=parse_number, default=0, help="damping constant, >= 0")
    ani.add_argument("--k", type=parse_number, required=True, help="spring constant, > 0")
    ani.add_argument("--x0", type=parse_number, default=0, help="initial displacement")
    ani.add_argument("--v0", type=parse_number, default=0, help="initial velocity")
    ani.add_argument(
        "--impulse", type=parse_number, nargs=2, metavar=("AT", "STRENGTH"),
        help="a hammer blow STRENGTH*delta(t-AT)",
    )  # fmt: skip
    ani.add_argument(
        "--harmonic", type=parse_number, nargs=2, metavar=("F0", "OMEGA"),
        help="a driving force F0*cos(OMEGA t) (with --sin: F0*sin(OMEGA t))",
    )  # fmt: skip
    ani.add_argument("--sin", action="store_true", help="use sine for --harmonic")
    ani.add_argument("--duration", type=_positive, default=14, help="seconds simulated")
    ani.add_argument("--frames", type=_frames, default=150, help="number of frames")
    ani.add_argument("--fps", type=_positive, default=15, help="frames per second")
    ani.add_argument("--dpi", type=_positive, default=100, help="resolution")
    ani.add_argument("--energy", action="store_true", help="add the energy bar")
    ani.add_argument("--out", type=Path, required=True, help="output file: .mp4, .gif or .webp")
    ani.set_defaults(subparser=ani)
    return parser


def _contact_sheet(anim: object, path: Path) -> None:
    """Four evenly spaced frames in a 2 x 2 grid, as the printed paper shows animations."""
    import numpy as np
    from PIL import Image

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
    from tqdm import tqdm

    from .figures import FIGURES, figure
    from .player import find_ffmpeg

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
        obj = figure(n, frames=args.frames, dpi=float(args.dpi))
        if not FIGURES[n].animated:
            obj.savefig(args.outdir / f"fig{n:02d}.png")
        elif args.format == "png":
            _contact_sheet(obj, args.outdir / f"fig{n:02d}.png")
        else:
            obj.save(args.outdir / f"fig{n:02d}.{args.format}")
    return 0


def _animate(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    from .animation import mass_spring
    from .forcing import Harmonic, Impulse
    from .model import Oscillator
    from .player import find_ffmpeg

    suffix = args.out.suffix.lower()
    if suffix not in (".mp4", ".gif", ".webp"):
        parser.error(f"--out must end in .mp4, .gif or .webp, got {args.out.name!r}")
    if suffix == ".mp4" and find_ffmpeg() is None:
        parser.error("no ffmpeg found to write .mp4: use a .gif or .webp file")
    if args.sin and args.harmonic is None:
        parser.error("--sin needs --harmonic F0 OMEGA")
    try:
        system = Oscillator(args.m, args.r, args.k)
        terms = []
        if args.impulse is not None:
            terms.append(Impulse(args.impulse[1], at=args.impulse[0]))
        if args.harmonic is not None:
            kind = "sin" if args.sin else "cos"
            terms.append(Harmonic(args.harmonic[0], args.harmonic[1], kind=kind))
        force = sum(terms) if terms else None
    except (ValueError, TypeError) as exc:
        parser.error(str(exc))
    if not args.out.parent.exists():
        parser.error(f"the folder of --out does not exist: {args.out.parent}")
    anim = mass_spring(
        system, x0=args.x0, v0=args.v0, force=force, duration=float(args.duration),
        frames=args.frames, fps=float(args.fps), dpi=float(args.dpi), energy=args.energy,
    )  # fmt: skip
    anim.save(args.out)
    print(f"wrote {args.out} ({anim.frame_count} frames)")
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
        if args.command == "figures":
            return _figures(args, args.subparser)
        return _animate(args, args.subparser)
    except SystemExit as exc:
        code = exc.code
        return code if isinstance(code, int) else (0 if code is None else 2)
