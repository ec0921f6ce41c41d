"""Timing helpers shared by the benchmarks: best-of-n wall time and a ratio table."""

from __future__ import annotations

import time
from collections.abc import Callable


def best_time(
    fn: Callable[[], object], repeat: int = 5, setup: Callable[[], object] | None = None
) -> float:
    """The fastest of ``repeat`` calls of ``fn`` (seconds).

    ``setup``, if given, is called before each timed call and is not timed (for example
    to clear a cache, so that every call is a cold one).
    """
    best = float("inf")
    for _ in range(repeat):
        if setup is not None:
            setup()
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def report(label: str, ours: float, theirs: float, note: str = "") -> None:
    """Print one row: our time, theirs, and how many times faster we are."""
    print(
        f"{label:<52s} ours {ours * 1e3:9.2f} ms  theirs {theirs * 1e3:9.2f} ms"
        f"  speed-up {theirs / ours:7.2f}x  {note}",
        flush=True,
    )
