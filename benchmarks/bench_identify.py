"""Identification: the first call of ``decrement_estimate`` and our peak finder vs scipy's.

The first call is timed in a fresh subprocess (``import oscillation.identify`` and one
``decrement_estimate`` on a 4001-sample record, beyond importing numpy), where it used
to import ``scipy.signal`` (2 s). Then the peak indices with a prominence on a long noisy
record (10^6 samples), ours (numpy and one pass over the candidates) against
``scipy.signal.find_peaks``, with a check that the indices agree.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
from _timing import best_time, report

FIRST_CALL = """
import sys
import time
import numpy as np
t1 = time.perf_counter()
from oscillation.identify import decrement_estimate
t = np.linspace(0, 20, 4001)
decrement_estimate(t, np.exp(-0.1 * t) * np.cos(3 * t))
print(time.perf_counter() - t1, 'scipy' in sys.modules)
"""


def main() -> None:
    from scipy.signal import find_peaks as scipy_peaks

    from oscillation.identify import _peak_indices

    runs = [
        subprocess.run([sys.executable, "-c", FIRST_CALL], capture_output=True, text=True)
        for _ in range(3)
    ]
    times = [float(r.stdout.split()[0]) for r in runs]
    print(
        f"{'identify import + first decrement_estimate':<52s} {min(times):.3f} s beyond numpy "
        f"(best of 3; scipy imported: {runs[0].stdout.split()[1]})",
        flush=True,
    )
    rng = np.random.default_rng(0)
    x = np.sin(np.linspace(0, 2000, 1_000_000)) + 0.1 * rng.standard_normal(1_000_000)
    same = np.array_equal(_peak_indices(x, 0.3), scipy_peaks(x, prominence=0.3)[0])
    ours = best_time(lambda: _peak_indices(x, 0.3), repeat=3)
    theirs = best_time(lambda: scipy_peaks(x, prominence=0.3), repeat=3)
    report("peaks, prominence 0.3, 1e6 noisy samples vs scipy", ours, theirs, f"(same: {same})")
    ours = best_time(lambda: _peak_indices(x), repeat=3)
    theirs = best_time(lambda: scipy_peaks(x), repeat=3)
    report("local maxima, 1e6 noisy samples vs scipy", ours, theirs)


if __name__ == "__main__":
    main()
