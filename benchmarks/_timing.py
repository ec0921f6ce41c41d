"""Timing helpers shared by the benchmarks: best-of-n wall time and a ratio table."""

from __future__ import annotations

import time
from collections.abc import Callable


def best_time(fn: Callable[[], object], repeat: int = 5) -> float:
    """The fastest of ``repeat`` calls of ``fn`` (seconds)."""
    best = float("inf")
    for _ in range(repeat):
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
