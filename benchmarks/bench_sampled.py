"""Sampled forces: our exact piecewise-linear response against ``control.forced_response``.

Speed: 1e5 uniform samples of a measured-looking force (a sine plus a faster ripple and
noise) on a lightly damped system, the response on the same 1e5 times; python-control
holds the input piecewise linear between samples too (its default), so both answer the
same question. Accuracy: 200 samples, both against the ball-arithmetic
reference (``tests/reference.py``, the matrix exponential of the state augmented by the force and
its slope).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from _timing import best_time, report

import oscillation as osc
from oscillation._kernel import consts as _consts

HERE = Path(__file__).resolve().parent
TESTS = str(HERE.parent / "tests")
if TESTS not in sys.path:
    sys.path.append(TESTS)

PARAMS = (1.0, 0.2, 4.0)  # zeta = 0.05


def _force(t: np.ndarray) -> np.ndarray:
    rng = np.random.default_rng(0)
    return np.sin(t) + 0.3 * np.cos(7.3 * t) + 0.05 * rng.normal(size=t.size)


def _speed(n: int = 100_000) -> None:
    import control

    system = osc.Oscillator(*PARAMS)
    sys_c = _control_of(PARAMS)
    t = np.linspace(0.0, 100.0, n)
    u = _force(t)
    force = osc.Sampled(t, u)

    def ours():
        return system.response(t, force=force)

    def theirs():
        return control.forced_response(sys_c, t, u).outputs

    a = b = float("inf")
    for _ in range(2):  # alternately: the machine's load drifts
        a = min(a, best_time(ours, repeat=3, setup=_consts.cache_clear))
        b = min(b, best_time(theirs, repeat=1))
    diff = np.abs(ours() - theirs()).max()
    report(
        f"Sampled, {n:.0e} samples vs control.forced_response",
        a,
        b,
        f"(max |control - ours| {diff:.2e})",
    )


ACCURACY_SYSTEMS = [
    ("zeta 0.05", PARAMS, 20.0),
    ("light, fast (w0 = 100)", (1e-3, 0.01, 1e4), 2.0),
    ("stiff (zeta = 1e4)", (1e-3, 2e4 * 10**0.5, 1e4), 2.0),
]


def _control_of(params):
    import control

    m, r, k = params
    return control.ss([[0.0, 1.0], [-k / m, -r / m]], [[0.0], [1.0 / m]], [[1.0, 0.0]], [[0.0]])


def _accuracy(n: int = 200) -> None:
    import control
    import reference

    for label, params, span in ACCURACY_SYSTEMS:
        t = np.linspace(0.0, span, n)
        u = _force(t * 20.0 / span)
        out = t[::10]
        xr = np.array(reference.sampled_states(params, t, u, out)[0])
        ours = osc.Oscillator(*params).response(t, force=osc.Sampled(t, u))[::10]
        theirs = control.forced_response(_control_of(params), t, u).outputs[::10]
        amp = np.abs(xr).max()
        print(
            f"Sampled accuracy, {n} samples, {label}: max |error| / amplitude against "
            f"the reference (Arb, 30 digits): ours {np.abs(ours - xr).max() / amp:.2e}  "
            f"python-control {np.abs(theirs - xr).max() / amp:.2e}",
            flush=True,
        )


def main() -> None:
    _speed()
    _accuracy()


if __name__ == "__main__":
    main()
