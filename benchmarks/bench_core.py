"""Core numerics: our closed forms against the numpy floor, python-control and scipy.

Time responses on 1e6 points (lightly damped free motion, x(0) = 1): our ``response``
against (a) the bare numpy floor ``exp(-a t) cos(w t)``, (b) python-control's
``initial_response`` / ``forced_response``, (c) scipy's ``solve_ivp`` (DOP853,
rtol 1e-10, atol 1e-12, ``t_eval`` on the grid). Each row gives the other tool's max
error against ours; the accuracy table gives everyone's max error against the ball-
arithmetic reference (tests/reference.py) on 25 of the points. Then the frequency response
on 1e6 frequencies against the numpy complex floor and ``control.frequency_response``.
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
TESTS = str(HERE.parent / "tests")  # tests/reference.py, the Arb reference
if TESTS not in sys.path:
    sys.path.append(TESTS)
N = 1_000_000


# best_time's setup hook for our calls: forget the per-system constants before each one,
# so that our time includes everything a first call does (the competitors cache nothing)
COLD = _consts.cache_clear


def _paired(ours, theirs, rounds=5, repeat=3, setup=None):
    """Best times of two functions measured alternately (the machine's load drifts).

    ``setup`` runs untimed before each call of ``ours``."""
    a = b = float("inf")
    for _ in range(rounds):
        a = min(a, best_time(ours, repeat=repeat, setup=setup))
        b = min(b, best_time(theirs, repeat=repeat))
    return a, b


def _reference(params, times, x0=0.0, v0=0.0, force=()):
    import reference

    return np.array(reference.states(params, times, x0, v0, force)[0])


def _time_responses() -> None:
    import control
    from scipy.integrate import solve_ivp

    params = (1.0, 0.2, 4.0)  # zeta = 0.05
    m, r, k = params
    system = osc.Oscillator(*params)
    t = np.linspace(0.0, 100.0, N)
    a, wd = system.decay_rate, system.damped_frequency
    sample = np.linspace(0, N - 1, 25).astype(int)
    ref = _reference(params, t[sample].tolist(), x0=1.0)

    ours = system.response(t, x0=1.0)
    errors = {"ours": np.abs(ours[sample] - ref).max()}

    # (a) numpy floor: one exp and one cos per point (x0 = 1, v0 = -a makes it exact)
    ours_t, floor_t = _paired(
        lambda: system.response(t, x0=1.0),
        lambda: np.exp(-a * t) * np.cos(wd * t),
        setup=COLD,
    )
    floor = np.exp(-a * t) * np.cos(wd * t)
    ours_floor = system.response(t, x0=1.0, v0=-a)
    report(
        "free response vs numpy exp*cos floor",
        ours_t,
        floor_t,
        f"(floor/ours time {floor_t / ours_t:.2f}; max |floor - ours| "
        f"{np.abs(floor - ours_floor).max():.1e})",
    )

    # (b) python-control, the physical state (x, v)
    plant = control.ss([[0.0, 1.0], [-k / m, -r / m]], [[0.0], [1.0 / m]], [[1.0, 0.0]], [[0.0]])
    ctrl_t = best_time(lambda: control.initial_response(plant, T=t, X0=[1.0, 0.0]), repeat=1)
    ctrl = np.squeeze(control.initial_response(plant, T=t, X0=[1.0, 0.0]).outputs)
    errors["python-control"] = np.abs(ctrl[sample] - ref).max()
    report(
        "free response vs control.initial_response",
        ours_t,
        ctrl_t,
        f"max |control - ours| {np.abs(ctrl - ours).max():.1e}",
    )

    step = osc.Step(1.0, at=0.0)
    ours_step_t = best_time(lambda: system.response(t, force=step), repeat=5, setup=COLD)
    ours_step = system.response(t, force=step)
    u = np.ones_like(t)
    ctrl_step_t = best_time(lambda: control.forced_response(plant, T=t, U=u), repeat=1)
    ctrl_step = np.squeeze(control.forced_response(plant, T=t, U=u).outputs)
    report(
        "step response vs control.forced_response",
        ours_step_t,
        ctrl_step_t,
        f"max |control - ours| {np.abs(ctrl_step - ours_step).max():.1e}",
    )

    # (c) scipy solve_ivp
    def rhs(_s, y):
        return [y[1], (-r * y[1] - k * y[0]) / m]

    def integrate():
        return solve_ivp(
            rhs, (0.0, t[-1]), [1.0, 0.0], method="DOP853", t_eval=t, rtol=1e-10, atol=1e-12
        )

    ivp_t = best_time(integrate, repeat=1)
    ivp = integrate().y[0]
    errors["solve_ivp"] = np.abs(ivp[sample] - ref).max()
    report(
        "free response vs solve_ivp (DOP853, rtol 1e-10)",
        ours_t,
        ivp_t,
        f"max |solve_ivp - ours| {np.abs(ivp - ours).max():.1e}",
    )
    errors["numpy floor"] = np.abs(
        floor[sample] - _reference(params, t[sample].tolist(), x0=1.0, v0=-a)
    ).max()
    print(
        "  max error vs the reference (Arb, 30 digits) on 25 points: "
        + ", ".join(f"{name} {err:.1e}" for name, err in errors.items()),
        flush=True,
    )

    # the hard cases, our time on the same grid (no competitor does them in closed form)
    w0 = system.natural_frequency
    for label, force, sysm in [
        ("harmonic at resonance, zeta 1e-8", osc.Harmonic(1, 1.0), osc.Oscillator(1, 2e-8, 1)),
        ("narrow pulse (width 1e-6)", osc.Pulse(width=1e-6, at=3.0), system),
        ("undamped resonance t sin(wt)", osc.Harmonic(1, w0), osc.Oscillator(1, 0, 4)),
    ]:
        elapsed = best_time(lambda s=sysm, f=force: s.response(t, force=f), repeat=3, setup=COLD)
        print(f"  {label:<40s} {elapsed * 1e3:8.2f} ms for 1e6 points", flush=True)


def _frequency_responses() -> None:
    import control

    params = (1.0, 0.2, 4.0)
    m, r, k = params
    system = osc.Oscillator(*params)
    w = np.linspace(0.0, 10.0, N)

    def floor():
        h = 1.0 / (k - m * w**2 + 1j * r * w)
        return np.abs(h), np.angle(h)

    ours_t, floor_t = _paired(lambda: system.frequency_response(w), floor)
    mag, phase = system.frequency_response(w)
    fmag, fphase = floor()
    report(
        "frequency_response vs numpy complex floor",
        ours_t,
        floor_t,
        f"max rel |H| diff {np.abs(fmag / mag - 1).max():.1e}, "
        f"max phase diff {np.abs(fphase - phase).max():.1e}",
    )
    tf = system.to_control()

    def ctrl():
        # the result computes magnitude and phase lazily, on access: include both
        resp = control.frequency_response(tf, w)
        return resp.magnitude, resp.phase

    ours_t, ctrl_t = _paired(lambda: system.frequency_response(w), ctrl)
    cmag, cphase = (np.squeeze(v) for v in ctrl())
    cphase = np.unwrap(cphase)
    report(
        "frequency_response vs control (incl. .magnitude, .phase)",
        ours_t,
        ctrl_t,
        f"max rel |H| diff {np.abs(cmag / mag - 1).max():.1e}, "
        f"max phase diff {np.abs(cphase - phase).max():.1e}",
    )
    w0 = system.natural_frequency
    print(
        f"  phase at w0: ours {float(system.frequency_response(w0)[1]) / math.pi:+.17f} pi, "
        f"numpy floor {float(np.angle(1 / (k - m * w0**2 + 1j * r * w0))) / math.pi:+.17f} pi",
        flush=True,
    )


def main() -> None:
    _time_responses()
    _frequency_responses()


if __name__ == "__main__":
    sys.path.insert(0, str(HERE))
    main()
