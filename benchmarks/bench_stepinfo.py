"""Step-response specifications: our ``step_info`` against ``control.step_info``.

For an underdamped, a critically damped and an overdamped system: the time of one
call of each (python-control on its default grid and on a fine grid of 100 001 points
over the same span, the system converted beforehand) and each one's largest relative
error against the mpmath reference of ``tests/test_stepinfo.py`` (the closed-form step
response at 30 digits, crossings refined with ``findroot``), over the fields with a
finite reference value (rise and settling time, settling min and max, overshoot, peak,
peak time, steady state); an overshoot of 0 counts by its absolute error.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
from _timing import best_time, report

import oscillation as osc
from oscillation._kernel import consts as _consts

HERE = Path(__file__).resolve().parent
TESTS = str(HERE.parent / "tests")  # tests/test_stepinfo.py: the mpmath reference
if TESTS not in sys.path:
    sys.path.append(TESTS)

SYSTEMS = [
    ("underdamped zeta=0.1", (1, 0.4, 4)),
    ("critical", (1, 2, 1)),
    ("overdamped", (1, 4, 1)),
]
FIELDS = {  # ours -> python-control's key
    "rise_time": "RiseTime",
    "settling_time": "SettlingTime",
    "settling_min": "SettlingMin",
    "settling_max": "SettlingMax",
    "overshoot": "Overshoot",
    "peak": "Peak",
    "peak_time": "PeakTime",
    "steady_state_value": "SteadyStateValue",
}


def _error(values: dict[str, float], reference: dict[str, float]) -> tuple[float, str]:
    """The largest relative error over the finite reference fields, and its field."""
    worst, where = 0.0, ""
    for name, want in reference.items():
        if not math.isfinite(want):
            continue
        got = values[name]
        err = abs(got - want) if want == 0 else abs(got - want) / abs(want)
        if err > worst:
            worst, where = err, name
    return worst, where


def main() -> None:
    import control
    from test_stepinfo import _reference

    for label, params in SYSTEMS:
        system = osc.Oscillator(*params)
        tf = system.to_control()
        reference = _reference(*params)
        ours = system.step_info()
        coarse = control.step_info(tf)
        span = float(control.step_response(tf).time[-1])
        fine_t = np.linspace(0.0, span, 100_001)
        fine = control.step_info(tf, T=fine_t)

        t_ours = best_time(system.step_info, repeat=20, setup=_consts.cache_clear)
        t_coarse = best_time(lambda tf=tf: control.step_info(tf), repeat=20)
        t_fine = best_time(lambda tf=tf, t=fine_t: control.step_info(tf, T=t), repeat=2)

        e_ours, f_ours = _error({n: getattr(ours, n) for n in FIELDS}, reference)
        e_coarse, f_coarse = _error({n: coarse[c] for n, c in FIELDS.items()}, reference)
        e_fine, f_fine = _error({n: fine[c] for n, c in FIELDS.items()}, reference)
        report(
            f"step_info {label} vs control default grid",
            t_ours,
            t_coarse,
            f"(max rel error: ours {e_ours:.1e} {f_ours or '-'}, control {e_coarse:.1e} "
            f"{f_coarse})",
        )
        report(
            f"step_info {label} vs control 100001 points",
            t_ours,
            t_fine,
            f"(max rel error: ours {e_ours:.1e}, control {e_fine:.1e} {f_fine})",
        )
        print(
            f"    overshoot % ours {ours.overshoot:.6f}  control {coarse['Overshoot']:.6f} / "
            f"{fine['Overshoot']:.6f}  mpmath {reference['overshoot']:.6f};  settling time "
            f"ours {ours.settling_time:.6f}  control {coarse['SettlingTime']:.6f} / "
            f"{fine['SettlingTime']:.6f}  mpmath {reference['settling_time']:.6f}",
            flush=True,
        )


if __name__ == "__main__":
    sys.path.insert(0, str(HERE))
    main()
