"""Live sliders: the time of one explorer update against the 50 ms goal, and a naive redraw.

Each of the three stories (``explore.free``, ``explore.pulse``, ``explore.forced``, at
their default size and 801 time points) has every slider dragged across its whole range
in 40 steps, as a reader would; each step is one update as a notebook without ipympl
runs it: compute (the package's ``response``, ``steady_state``, ``frequency_response``),
then draw (artists moved in place, the moving ones blitted over the cached background,
into which only the axes whose limits or title (the damping case) changed are redrawn,
and the canvas encoded as the JPEG the view shows). The medians are printed split into
compute and draw, with the 90th percentile and the share of updates that redrew axes.

The comparison is what ``ipywidgets.interact`` with a plotting function does: a new
figure per change, drawn in full and encoded as PNG by ``savefig`` (the inline
backend's output), for the same values.
"""

from __future__ import annotations

import io
import statistics
import time

import numpy as np
from _timing import report
from matplotlib.figure import Figure

from oscillation.explore import explore
from oscillation.explore._panels import Panels

GOAL = 0.050  # s, median update time
STEPS = 40


def _drag(explorer) -> list[dict]:
    """Drag every slider across its range and back to where it was; each update's timings."""
    timings = []
    for slider in explorer.controls.values():
        start = slider.value
        for value in np.linspace(slider.min, slider.max, STEPS):
            slider.value = float(value)
            timings.append(dict(explorer.timings))
        slider.value = start
    return timings


def _naive(explorer, repeat: int = 5) -> float:
    """Median time of a whole new figure for the explorer's current values (PNG)."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        panels = Panels(Figure(dpi=80), explorer.story, num=explorer.panels.num)
        panels.show(panels.compute(explorer.values))
        panels.figure.savefig(io.BytesIO(), format="png")
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    print(f"goal: median update <= {GOAL * 1e3:.0f} ms; {STEPS} steps per slider")
    for name in ("free", "pulse", "forced"):
        explorer = getattr(explore, name)()
        w, h = explorer.figure.canvas.get_width_height()
        timings = _drag(explorer)
        compute = [t["compute"] for t in timings]
        draw = [t["draw"] for t in timings]
        total = [c + d for c, d in zip(compute, draw, strict=True)]
        full = sum(t["full"] for t in timings) / len(timings)
        median = statistics.median(total)
        p90 = float(np.percentile(total, 90))
        verdict = "meets" if median <= GOAL else "MISSES"
        print(
            f"{name:<7s} {w}x{h} px, {len(timings)} updates: median {median * 1e3:6.1f} ms "
            f"(compute {statistics.median(compute) * 1e3:5.2f} ms + draw "
            f"{statistics.median(draw) * 1e3:5.1f} ms), 90th percentile {p90 * 1e3:6.1f} ms, "
            f"axes redrawn in {full:.0%}: {verdict} the {GOAL * 1e3:.0f} ms goal",
            flush=True,
        )
        report(f"{name}: update vs a new figure per change (interact)", median, _naive(explorer))
        explorer.close()


if __name__ == "__main__":
    main()
