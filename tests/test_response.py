"""Time responses against the independent ball-arithmetic reference (tests/reference.py).

Every expected value here comes from ``reference.state`` (matrix exponentials of the
state equations in Arb's ball arithmetic, exact to some 30 digits), from python-control
or scipy, or from the paper; none is copied from our own output. The accuracy bound is
the issue's: ``|error| <= (1e-12 + 1e-15 w t) * amplitude``, with ``w`` the larger of
the natural and the forcing frequency and ``amplitude = max |reference|`` over the
sampled times (the times of the force events are always sampled).
"""

from __future__ import annotations

import math
import warnings
from fractions import Fraction

import numpy as np
import pytest
import reference as ref

import oscillation as osc
from oscillation import Harmonic, Impulse, Oscillator, Pulse, Step
from oscillation.forcing import Ramp

# systems next to critical damping are built on purpose: their NearCriticalWarning is known
pytestmark = pytest.mark.filterwarnings("ignore::oscillation.model.NearCriticalWarning")


def _near_critical(eps: float) -> tuple[float, float, float]:
    """m = 1/4, k = 1 and r with r^2 - 4 m k = eps r^2 (up to the rounding of r)."""
    return 0.25, math.sqrt(1.0 / (1.0 - eps)), 1.0


# (id, (m, r, k), expected sign of d or None for undamped)
SYSTEMS = [
    ("undamped", (1.0, 0.0, 1.0)),
    ("undamped-fast", (1e-3, 0.0, 1e4)),
    ("undamped-slow", (1e4, 0.0, 1e-3)),
    ("zeta-1e-6", (1.0, 2e-6, 1.0)),
    ("light-fast", (1e-3, 0.01, 1e4)),
    ("paper-underdamped", (1.0, 0.25, 4.0)),
    ("zeta-0.9", (1.0, 1.8, 1.0)),
    ("critical", (1.0, 2.0, 1.0)),
    ("critical-2", (0.5, 4.0, 8.0)),
    ("d=-1e-15r2", _near_critical(-1e-15)),
    ("d=+1e-15r2", _near_critical(1e-15)),
    ("d=-1e-9r2", _near_critical(-1e-9)),
    ("d=+1e-9r2", _near_critical(1e-9)),
    ("zeta-1.1", (1.0, 2.2, 1.0)),  # next to critical, g < a/2
    ("zeta-1.2", (1.0, 2.4, 1.0)),  # g > a/2: the two-exponential forms
    ("paper-overdamped", (1.0, 4.0, 1.0)),
    ("zeta-1e4", (1e-3, 2e4 * math.sqrt(10.0), 1e4)),
    ("zeta-1e8", (1.0, 2e8, 1.0)),
    ("zeta-1e8-slow", (1e4, 2e8 * math.sqrt(10.0), 1e-3)),
]
EXPECTED_SIGN = {
    "d=-1e-15r2": -1,
    "d=+1e-15r2": 1,
    "d=-1e-9r2": -1,
    "d=+1e-9r2": 1,
    "critical": 0,
    "critical-2": 0,
}


def _scales(params):
    m, r, k = params
    w0 = math.sqrt(k / m)
    a = r / (2 * m)
    # the slow time scale: a period, or the slow decay time when overdamped
    slow = 1.0 / (w0 * w0 / (a + math.sqrt(a * a + w0 * w0))) if a > w0 else 2 * math.pi / w0
    return w0, slow


def _times(params, events=()):
    """A few dozen times: ten slow time scales, a few large t up to 1e5, the events."""
    _, slow = _scales(params)
    span = min(10 * slow, 1e5)
    times = set(np.linspace(0.0, span, 9).tolist())
    times.update([0.37 * slow, 1e3, 1e5])
    for e in events:
        times.update([e, e + 1e-7 * slow, e + 0.05 * slow])
    return sorted(t for t in times if 0 <= t <= 1e5)


def _forces(params):
    """(id, our force, the reference's description, w_force, event times)."""
    w0, slow = _scales(params)
    at = 0.3 * slow
    wide = 0.2 * slow
    yield "free", None, (), 0.0, ()
    yield "impulse", Impulse(2.0, at=at), [("impulse", at, 2.0)], 0.0, (at,)
    yield "step", Step(3.0, at=at), [("step", at, 3.0)], 0.0, (at,)
    yield (
        "pulse-1e-6",
        Pulse(2.0, width=1e-6, at=at),
        [("pulse", at, 1e-6, 2.0)],
        0.0,
        (at, at + 1e-6),
    )
    yield (
        "pulse-wide",
        Pulse(2.0, width=wide, at=at),
        [("pulse", at, wide, 2.0)],
        0.0,
        (at, at + wide),
    )
    yield "cos-0.7w0", Harmonic(1.5, 0.7 * w0), [("harmonic", 1.5, 0.7 * w0, "cos")], 0.7 * w0, ()
    yield "cos-w0", Harmonic(1.0, w0), [("harmonic", 1.0, w0, "cos")], w0, ()
    yield "sin-w0", Harmonic(1.0, w0, kind="sin"), [("harmonic", 1.0, w0, "sin")], w0, ()
    yield (
        "sin-2.3w0",
        Harmonic(2.0, 2.3 * w0, kind="sin"),
        [("harmonic", 2.0, 2.3 * w0, "sin")],
        (2.3 * w0),
        (),
    )
    # a pulse written as a difference of steps: one piecewise-constant force, exact (the
    # reference adds the two steps at 128 bits or more: their cancellation costs it nothing)
    height, end = 2.0 / 1e-6, at + 1e-6
    yield (
        "steps-1e-6",
        Step(height, at=at) - Step(height, at=end),
        [("step", at, height), ("step", end, -height)],
        0.0,
        (at, end),
    )
    # a phase: A cos(wt + p) = A cos(p) cos(wt) - A sin(p) sin(wt) in the reference
    phi = 2.0
    yield (
        "cos-phase-w0",
        Harmonic(1.0, w0, phase=phi),
        [("harmonic", math.cos(phi), w0, "cos"), ("harmonic", -math.sin(phi), w0, "sin")],
        w0,
        (),
    )
    yield (
        "sin-phase-0.7w0",
        Harmonic(1.5, 0.7 * w0, kind="sin", phase=-0.4),
        [
            ("harmonic", 1.5 * math.sin(-0.4), 0.7 * w0, "cos"),
            ("harmonic", 1.5 * math.cos(-0.4), 0.7 * w0, "sin"),
        ],
        0.7 * w0,
        (),
    )
    total = Impulse(1.0, at=at) + Step(-1.0, at=0.5 * at) + Harmonic(1.0, 1.1 * w0)
    desc = [("impulse", at, 1.0), ("step", 0.5 * at, -1.0), ("harmonic", 1.0, 1.1 * w0, "cos")]
    yield "sum", total, desc, 1.1 * w0, (at, 0.5 * at)
    yield "ramp", Ramp(1.5, at=at), [("ramp", at, 1.5)], 0.0, (at,)
    yield "ramp-0", Ramp(-2.0), [("ramp", 0.0, -2.0)], 0.0, ()
    # a ramp that stops rising: a constant force after t = 2, no two growing responses
    yield (
        "ramp-stop",
        Ramp(1) - Ramp(1, at=2),
        [("ramp", 0.0, 1.0), ("ramp", 2.0, -1.0)],
        0.0,
        (2.0,),
    )
    yield (
        "ramp-stop-1e-6",
        Ramp(1e6, at=at) - Ramp(1e6, at=at + 1e-6),
        [("ramp", at, 1e6), ("ramp", at + 1e-6, -1e6)],
        0.0,
        (at, at + 1e-6),
    )
    mixed = (
        Ramp(0.5, at=0.5 * at) + Step(-1.0, at=at) + Impulse(2.0, at=at) + Step(2.0, at=0.5 * at)
    )
    desc = [
        ("ramp", 0.5 * at, 0.5),
        ("step", at, -1.0),
        ("impulse", at, 2.0),
        ("step", 0.5 * at, 2.0),
    ]
    yield "ramp-step-impulse", mixed, desc, 0.0, (0.5 * at, at)


CASES = [
    pytest.param(
        params,
        fid,
        force,
        desc,
        wf,
        events,
        id=f"{sid}-{fid}",
    )
    for sid, params in SYSTEMS
    for fid, force, desc, wf, events in _forces(params)
]


def _assert_close(ours, theirs, times, w, what, least=0.0):
    """The bound, with ``amplitude = max(max |reference|, least)``.

    ``least`` is the steady-state amplitude of harmonic forcing (the samples may miss
    the crests of a fast oscillation)."""
    ours, theirs, times = np.asarray(ours), np.asarray(theirs), np.asarray(times)
    assert np.all(np.isfinite(ours)), what
    amp = max(np.abs(theirs).max(), least)
    bound = (1e-12 + 1e-15 * w * times) * amp
    err = np.abs(ours - theirs)
    worst = int(np.argmax(err / bound)) if amp > 0 else 0
    assert np.all(err <= bound), (
        f"{what}: error {err[worst]:.3g} at t={times[worst]:.6g} exceeds "
        f"{bound[worst]:.3g} (amplitude {amp:.3g})"
    )


@pytest.mark.parametrize(("params", "fid", "force", "desc", "wf", "events"), CASES)
def test_matches_the_reference(params, fid, force, desc, wf, events):
    """x(t) and x'(t) within (1e-12 + 1e-15 w t) * amplitude of the reference."""
    system = Oscillator(*params)
    x0, v0 = (1.0, -0.5) if fid == "free" else (0.0, 0.0)
    times = _times(params, events)
    xr, vr = ref.states(params, times, x0, v0, desc)
    w = max(math.sqrt(params[2] / params[0]), wf)
    t = np.array(times)
    harmonic = [term for term in desc if term[0] == "harmonic"]
    least_x = sum(ref.steady_amplitude(params, h[1], h[2]) for h in harmonic)
    least_v = sum(ref.steady_amplitude(params, h[1], h[2]) * h[2] for h in harmonic)
    _assert_close(system.response(t, x0, v0, force), xr, t, w, "x", least_x)
    _assert_close(system.velocity(t, x0, v0, force), vr, t, w, "v", least_v)


RAMP_CASES = [case for case in CASES if case.values[1].startswith("ramp")]


@pytest.mark.parametrize(("params", "fid", "force", "desc", "wf", "events"), RAMP_CASES)
def test_ramps_match_the_reference_at_every_time(params, fid, force, desc, wf, events):
    """Ramps at rtol 1e-12 of the largest |x| (|x'|) so far: also where x is still tiny.

    From rest ``x ~ S tau^3 / (6 m)`` just after a ramp starts: the times 1e-7 slow
    time scales after each event check that those first digits are right too.
    """
    system = Oscillator(*params)
    times = sorted(set(_times(params, events)) | {e + 1e-3 for e in events})
    t = np.array(times)
    for ours, theirs in zip(
        (system.response(t, force=force), system.velocity(t, force=force)),
        ref.states(params, times, force=desc),
        strict=True,
    ):
        theirs = np.array(theirs)
        scale = np.maximum.accumulate(np.abs(theirs))
        err = np.abs(ours - theirs)
        w = math.sqrt(params[2] / params[0])
        bound = (1e-12 + 1e-15 * w * t) * scale
        worst = int(np.argmax(err / np.where(bound > 0, bound, 1.0)))
        assert np.all(err <= bound), (fid, times[worst], err[worst], theirs[worst])


def test_ramp_that_stops_on_a_fast_system_until_1e5():
    """``Ramp(1) - Ramp(1, at=2)`` on m = 1e-3, k = 1e4 (w0 = 3162, no damping): after
    1000 periods of the ramp the system sits next to its quasi-static state 2/k, where
    the free motion from it and the constant force's response (w0 x ~ 0.6) would cancel
    to x' ~ 2e-4. At 30 times from t = 2 to 1e5: x and x' at the bound of the largest
    value so far (the former form was 1e-7 off at t = 100, 1e-4 at 1e5)."""
    params = (1e-3, 0.0, 1e4)
    t = np.concatenate([[0.5, 1.0, 2.0, 2.0 + 1e-7, 2.0 + 1e-4], np.geomspace(2.01, 1e5, 30)])
    desc = [("ramp", 0.0, 1.0), ("ramp", 2.0, -1.0)]
    system = Oscillator(*params)
    force = Ramp(1) - Ramp(1, at=2)
    for ours, theirs in zip(
        (system.response(t, force=force), system.velocity(t, force=force)),
        ref.states(params, t.tolist(), force=desc),
        strict=True,
    ):
        scale = np.maximum.accumulate(np.abs(theirs))
        err = np.abs(ours - np.array(theirs))
        bound = (1e-12 + 1e-15 * math.sqrt(1e7) * t) * scale
        worst = int(np.argmax(err / bound))
        assert np.all(err <= bound), (t[worst], err[worst], theirs[worst])


@pytest.mark.parametrize(
    ("sid", "params"),
    [(sid, p) for sid, p in SYSTEMS if sid in ("light-fast", "d=+1e-9r2", "zeta-1e4", "zeta-1e8")],
)
def test_reference_is_mpmaths_matrix_exponential(sid, params):
    """The Arb reference against a second one: mpmath's ``expm`` at 60 digits of the free
    motion plus a ``cos`` force (the 4x4 augmented state), at every time of the matrix."""
    import mpmath

    force = [("harmonic", 1.0, 1.3 * math.sqrt(params[2] / params[0]), "cos")]
    with mpmath.workdps(60):
        m, r, k = (mpmath.mpf(p) for p in params)
        w = mpmath.mpf(force[0][2])
        a = [[0, 1, 0, 0], [-k / m, -r / m, 1 / m, 0], [0, 0, 0, -w], [0, 0, w, 0]]
        big = mpmath.matrix(a)
        for t in _times(params):
            want = mpmath.expm(big * mpmath.mpf(t)) * mpmath.matrix([1, -0.5, 1, 0])
            x, v = ref.state(params, t, 1.0, -0.5, force)
            scale = max(abs(want[0]), abs(want[1]))
            assert abs(x - want[0]) <= 1e-28 * scale, (sid, t, x, want[0])
            assert abs(v - want[1]) <= 1e-28 * scale, (sid, t, v, want[1])


@pytest.mark.parametrize(("sid", "params"), SYSTEMS, ids=[s for s, _ in SYSTEMS])
def test_case_is_the_intended_one(sid, params):
    """The near-critical systems really have the sign of d their name says (exact sign)."""
    system = Oscillator(*params)
    if sid in EXPECTED_SIGN:
        assert system.exact.sign == EXPECTED_SIGN[sid]
    if sid.startswith("undamped"):
        assert system.damping is osc.Damping.UNDAMPED


def test_undamped_resonance_is_t_sin():
    """r = 0, w = w0 = 2: x = F0 t sin(w t) / (2 m w), the paper's growing solution."""
    system = Oscillator(1, 0, 4)
    t = np.linspace(0, 1e3, 2001)
    expected = 3.0 * t * np.sin(2.0 * t) / 4.0
    x = system.response(t, force=Harmonic(3, 2))
    assert np.allclose(x, expected, rtol=0, atol=1e-12 * 3e3 / 4)


def test_light_damping_at_resonance_does_not_cancel():
    """zeta = 1e-10 driven at w_d: no 1/zeta amplification of rounding (the reference)."""
    params = (1.0, 2e-10, 1.0)
    system = Oscillator(*params)
    w = system.damped_frequency
    times = [0.5, 1.0, 7.0, 100.0, 3.3e3]
    xr, vr = ref.states(params, times, force=[("harmonic", 1.0, w, "cos")])
    x = system.response(times, force=Harmonic(1.0, w))
    assert np.allclose(x, xr, rtol=1e-13, atol=0)
    v = system.velocity(times, force=Harmonic(1.0, w))
    assert np.allclose(v, vr, rtol=1e-13, atol=1e-16)


def test_narrow_pulse_tends_to_impulse():
    """Pulses of width 1e-9 give the impulse response up to O(width) (the paper's delta_eps)."""
    system = Oscillator(1, 0.25, 4)
    t = np.linspace(1.1, 30, 200)
    x_pulse = system.response(t, force=Pulse(2, width=1e-9, at=1))
    xr, _ = ref.states((1, 0.25, 4), t[::20].tolist(), force=[("impulse", 1.0, 2.0)])
    assert np.allclose(x_pulse[::20], xr, rtol=0, atol=2e-9)


def test_exact_inputs_agree_with_floats():
    """Fraction and sympy parameters give the float answers (reference at the same values)."""
    sympy = pytest.importorskip("sympy")
    times = [0.0, 0.7, 3.0, 11.0]
    xr, _ = ref.states((1.0, 0.2, 1.0), times, x0=2.0)
    for system in (
        Oscillator(1, Fraction(1, 5), 1),
        Oscillator(sympy.Integer(1), sympy.Rational(1, 5), sympy.Integer(1)),
    ):
        # 0.2 is not 1/5 in binary: allow that difference (relative ~1e-17 * t)
        assert np.allclose(system.response(times, x0=Fraction(2)), xr, rtol=1e-14, atol=1e-15)


def test_exact_and_sympy_harmonic_numbers():
    """Sympy parameters or a sympy omega (pi) take the exact harmonic path (reference)."""
    sympy = pytest.importorskip("sympy")
    times = [0.5, 3.0, 17.0]
    xr, vr = ref.states((1.0, 0.25, 4.0), times, force=[("harmonic", 2.0, math.pi, "cos")])
    for system, force in (
        (Oscillator(sympy.Integer(1), sympy.Rational(1, 4), 4), Harmonic(2, sympy.pi)),
        (Oscillator(1, Fraction(1, 4), 4), Harmonic(2, sympy.pi)),
        (Oscillator(1, Fraction(1, 4), sympy.Integer(4)), Harmonic(Fraction(2), math.pi)),
    ):
        assert np.allclose(system.response(times, force=force), xr, rtol=0, atol=1e-14)
        assert np.allclose(system.velocity(times, force=force), vr, rtol=0, atol=1e-14)


def test_scalar_and_shapes():
    """A scalar t gives a 0-d float; any array shape is kept; empty arrays work."""
    system = Oscillator(1, 0.5, 1)
    x = system.response(1.0, x0=1)
    assert isinstance(x, float)
    assert np.ndim(x) == 0
    grid = np.linspace(0, 3, 12).reshape(3, 4)
    assert system.response(grid, x0=1).shape == (3, 4)
    assert system.velocity(grid, force=Step()).shape == (3, 4)
    assert system.response(np.array([]), x0=1).shape == (0,)
    xr, _ = ref.state((1.0, 0.5, 1.0), 1.0, 1.0, 0.0)
    assert x == pytest.approx(float(xr), rel=1e-14)


def test_impulse_acts_at_its_instant():
    """At t = at, x is continuous (0) and x' already has the jump strength/m (reference)."""
    system = Oscillator(2, 0.5, 3)
    x = system.response([1.5], force=Impulse(4, at=1.5))
    v = system.velocity([1.5], force=Impulse(4, at=1.5))
    xr, vr = ref.state((2, 0.5, 3), 1.5, force=[("impulse", 1.5, 4)])
    assert float(xr) == 0.0
    assert abs(x[0]) <= 1e-16
    assert v[0] == pytest.approx(float(vr)) == 2.0


def test_callable_force_is_integrated():
    """A Python callable is integrated by solve_ivp: it matches the reference."""
    system = Oscillator(1, 0.3, 2)
    times = [0.0, 0.5, 2.0, 9.0]
    xr, vr = ref.states((1, 0.3, 2), times, 0.5, 0.0, [("harmonic", 2.0, 1.3, "sin")])
    x = system.response(times, x0=0.5, force=lambda s: 2.0 * math.sin(1.3 * s))
    v = system.velocity(times, x0=0.5, force=lambda s: 2.0 * math.sin(1.3 * s))
    assert np.allclose(x, xr, rtol=0, atol=1e-8)
    assert np.allclose(v, vr, rtol=0, atol=1e-8)


def test_callable_force_scalar_t_zero():
    """At t = 0 the callable path returns the initial state."""
    system = Oscillator(1, 0.3, 2)
    assert system.response(0.0, x0=0.5, force=lambda s: 1.0) == 0.5
    assert system.velocity([0.0, 0.0], v0=2, force=lambda s: 1.0).tolist() == [2.0, 2.0]


def test_no_warnings_at_extremes():
    """Finite, warning-free results at the extremes (warnings are errors here)."""
    t = np.concatenate([[0.0, 1e-300, 5e-324], np.geomspace(1e-12, 1e5, 60)])
    systems = [p for _, p in SYSTEMS] + [(1e-3, 1e-300, 1e4), (1e4, 2e12, 1e-3)]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", osc.model.NearCriticalWarning)  # built on purpose
        for params in systems:
            system = Oscillator(*params)
            w0 = system.natural_frequency
            force = (
                Impulse(at=1.0)
                + Step(at=2.0)
                + Pulse(width=1e-6, at=3.0)
                + Harmonic(1, w0)
                + Harmonic(1, 3 * w0)
            )
            m, r, _ = params
            rate = max(w0, 3 * w0, r / m)  # the fastest rate: up to 1e300 / rate is valid
            times = np.append(t, [1e250, 0.9e300 / rate])
            for fn in (system.response, system.velocity):
                assert np.all(np.isfinite(fn(times, 1.0, 1.0, force)))


# -- steady state ------------------------------------------------------------------
def test_steady_state_amplitude_and_phase():
    """Amplitude F0 |H(iw)| and phase arg H(iw) from the complex H (numpy complex, independent)."""
    system = Oscillator(2, 0.5, 3)
    for kind in ("cos", "sin"):
        ss = system.steady_state(Harmonic(1.5, 0.8, kind=kind))
        h = 1 / (3 - 2 * 0.8**2 + 1j * 0.5 * 0.8)
        assert ss.amplitude == pytest.approx(1.5 * abs(h), rel=1e-14)
        assert ss.phase == pytest.approx(np.angle(h), rel=1e-14)  # the lag, for either kind
        assert ss.omega == 0.8
        assert ss.kind == kind


@pytest.mark.parametrize("kind", ["cos", "sin"])
@pytest.mark.parametrize("phi", [0.0, 0.7, -2.5])
def test_steady_state_phase_is_the_lag_behind_the_force(kind, phi):
    """phase = arg H(iw) in [-pi, 0] (hand formula atan2(-r w, k - m w^2)) for a sine too;
    the wave is the force's: F0 |H| cos/sin(w t + phi + phase), checked against the Arb
    reference long after the start, and it agrees with symbolic.amplitude_phase."""
    sympy = pytest.importorskip("sympy")
    from oscillation import symbolic

    params = (1.0, 0.25, 4.0)
    system = Oscillator(*params)
    force = Harmonic(2.0, 3.0, kind=kind, phase=phi)
    ss = system.steady_state(force)
    lag = math.atan2(-0.25 * 3.0, 4.0 - 9.0)  # -2.9927 rad (the issue: -4.563 for a sine)
    assert ss.phase == pytest.approx(lag, rel=1e-15)
    assert -math.pi <= ss.phase <= 0
    exact = Oscillator(1, Fraction(1, 4), 4)
    _, angle = symbolic.amplitude_phase(exact, Harmonic(2, 3, kind=kind, phase=Fraction(0)))
    assert float(angle) == pytest.approx(ss.phase, rel=1e-15)
    assert isinstance(angle, sympy.Expr)
    wave = np.cos if kind == "cos" else np.sin
    c, s = math.cos(phi), math.sin(phi)  # the reference knows F0 cos(wt) and F0 sin(wt) only
    parts = (2 * c, -2 * s) if kind == "cos" else (2 * s, 2 * c)
    terms = [("harmonic", parts[0], 3.0, "cos"), ("harmonic", parts[1], 3.0, "sin")]
    late = np.array([300.0, 301.1, 302.5])
    xl, vl = ref.states(params, late, force=terms)
    f0h = 2.0 / abs(complex(4.0 - 9.0, 0.75))
    assert np.allclose(f0h * wave(3.0 * late + phi + lag), xl, rtol=0, atol=1e-11)
    assert np.allclose(ss(late), xl, rtol=0, atol=1e-11)
    assert np.allclose(ss.velocity(late), vl, rtol=0, atol=1e-10)
    times = [0.0, 0.3, 2.0]
    x_all, _ = ref.states(params, times, 0.5, -1.0, terms)
    total = ss(times) + ss.transient(times, x0=0.5, v0=-1.0)
    assert np.allclose(total, x_all, rtol=0, atol=1e-13)


def test_steady_state_plus_transient_is_the_response():
    """ss(t) + transient(t) equals the reference's full response."""
    params = (1.0, 0.3, 2.0)
    system = Oscillator(*params)
    force = Harmonic(2.0, 1.7, kind="sin")
    ss = system.steady_state(force)
    times = [0.0, 0.4, 3.0, 25.0]
    xr, _ = ref.states(params, times, 0.5, -1.0, [("harmonic", 2.0, 1.7, "sin")])
    total = ss(times) + ss.transient(times, x0=0.5, v0=-1.0)
    assert np.allclose(total, xr, rtol=0, atol=1e-14)
    # long after the start the transient has died: the reference is the steady state
    late = [400.0, 401.3]
    xl, vl = ref.states(params, late, force=[("harmonic", 2.0, 1.7, "sin")])
    assert np.allclose(ss(late), xl, rtol=0, atol=4e-12)  # (1e-12 + 1e-15 w t) * amplitude
    assert np.allclose(ss.velocity(late), vl, rtol=0, atol=8e-12)


def test_steady_state_expr_is_the_papers():
    """expr() for m=1, r=1/4, k=4 under 2 cos(2t) is the paper's 4 cos(2t - pi/2), exactly."""
    sympy = pytest.importorskip("sympy")
    from oscillation.symbolic import t

    ss = Oscillator(1, Fraction(1, 4), 4).steady_state(Harmonic(2, 2))
    assert sympy.simplify(ss.expr() - 4 * sympy.cos(2 * t - sympy.pi / 2)) == 0
    sine = Oscillator(1, Fraction(1, 4), 4).steady_state(Harmonic(2, 2, kind="sin"))
    assert sympy.simplify(sine.expr() - 4 * sympy.sin(2 * t - sympy.pi / 2)) == 0


@pytest.mark.parametrize(
    ("params", "force"),
    [
        ((1, 0.5, 1), Harmonic(1, 2)),
        ((2, Fraction(3, 10), 5), Harmonic(Fraction(3, 2), Fraction(7, 4), kind="sin")),
        ((1, 0, 1), Harmonic(3, 2)),
    ],
)
def test_steady_state_expr_is_symbolic_steady_state(params, force):
    """expr() is oscillation.symbolic.steady_state of the same system and force."""
    sympy = pytest.importorskip("sympy")
    from oscillation import symbolic

    expected = symbolic.steady_state(Oscillator(*params), force)
    expr = Oscillator(*params).steady_state(force).expr()
    assert isinstance(expr, sympy.Expr)
    assert expr.free_symbols == {symbolic.t}
    assert sympy.simplify(expr - expected) == 0


def test_steady_state_undamped_at_resonance_raises():
    """r = 0 at w0: no steady state; the message says why."""
    with pytest.raises(ValueError, match="natural frequency"):
        Oscillator(1, 0, 4).steady_state(Harmonic(1, 2))


def test_steady_state_needs_harmonic():
    """Only a Harmonic has a steady state: a TypeError naming force."""
    with pytest.raises(TypeError, match="force must be a Harmonic"):
        Oscillator(1, 0, 4).steady_state(Step())


def test_pulse_as_a_difference_of_steps_keeps_its_digits():
    """``Step(h, at=a) - Step(h, at=a + w)`` is one force: its response meets the bound that
    the naive difference of two step responses fails (the test below), even for w = 1e-9."""
    params = (1.0, 0.25, 4.0)
    system = Oscillator(*params)
    times = [0.5, 1.0, 1.0 + 5e-10, 1.5, 3.0, 7.0, 20.0]
    for width in (1e-9, 1e-6, 0.5):
        height, end = 2.0 / width, 1.0 + width
        xr, vr = ref.states(params, times, force=[("step", 1.0, height), ("step", end, -height)])
        force = Step(height, at=1.0) - Step(height, at=end)
        _assert_close(system.response(times, force=force), xr, times, 2.0, f"x, {width}")
        _assert_close(system.velocity(times, force=force), vr, times, 2.0, f"v, {width}")
    # 3 Step() - Step(at=2): the level drops from 3 to 2 at t = 2
    xr, _ = ref.states(params, times, force=[("step", 0.0, 3.0), ("step", 2.0, -1.0)])
    _assert_close(system.response(times, force=3 * Step() - Step(at=2)), xr, times, 2.0, "3-1")


def test_steady_state_with_a_phase():
    """The force's phase shifts the wave, not the lag: amplitude F0 |H|, phase arg H."""
    params = (1.0, 0.5, 4.0)
    system = Oscillator(*params)
    h = 1 / complex(4 - 1.5**2, 0.5 * 1.5)  # H(1.5 i)
    for kind in ("cos", "sin"):
        ss = system.steady_state(Harmonic(2.0, 1.5, kind=kind, phase=0.7))
        assert ss.amplitude == pytest.approx(2 * abs(h), rel=1e-14)
        assert ss.phase == pytest.approx(math.atan2(h.imag, h.real), rel=1e-14)
        # the total response minus the steady state decays: free motion
        t = np.array([200.0, 201.3])
        assert np.allclose(system.response(t, force=ss.force), ss(t), rtol=0, atol=1e-9)


def test_steady_state_expr_with_an_exact_phase():
    sympy = pytest.importorskip("sympy")
    ss = Oscillator(1, Fraction(1, 4), 4).steady_state(Harmonic(2, 2, phase=sympy.pi / 3))
    assert sympy.simplify(ss.expr() - 4 * sympy.sin(2 * osc.t + sympy.pi / 3)) == 0


def test_callable_returning_numpy_scalars_and_0d_arrays():
    """np.where gives a 0-d array, np.sin a numpy float: both are forces (solve_ivp)."""
    params = (1.0, 0.3, 2.0)
    system = Oscillator(*params)
    times = [0.0, 0.5, 2.0, 4.0]
    xr, _ = ref.states(params, times, force=[("step", 1.0, 2.0)])
    x = system.response(times, force=lambda s: np.where(s >= 1.0, 2.0, 0.0), breakpoints=[1])
    assert np.allclose(x, xr, rtol=0, atol=1e-8)
    xr, _ = ref.states(params, times, force=[("harmonic", 2.0, 1.3, "sin")])
    assert np.allclose(
        system.response(times, force=lambda s: 2 * np.sin(np.float64(1.3) * s)), xr, atol=1e-8
    )


@pytest.mark.slow
def test_breakpoints_find_a_short_burst():
    """A burst shorter than the integrator's step is missed without breakpoints (documented),
    found with them or with max_step; the reference is the equivalent pulse."""
    params = (1.0, 0.2, 4.0)
    system = Oscillator(*params)
    burst = lambda s: 100.0 if 5 <= s < 5.01 else 0.0  # noqa: E731
    times = [1.0, 6.0, 9.0]
    xr, vr = ref.states(params, times, force=[("pulse", 5.0, 0.01, 1.0)])
    assert np.abs(system.response(times, force=burst)).max() == 0.0  # the trap
    x = system.response(times, force=burst, breakpoints=np.array([5.0, 5.01, 50.0]))
    v = system.velocity(times, force=burst, breakpoints=[5.01, 5.0])
    assert np.allclose(x, xr, rtol=0, atol=1e-8)
    assert np.allclose(v, vr, rtol=0, atol=1e-8)
    x = system.response(times, force=burst, max_step=1e-3)
    assert np.allclose(x, xr, rtol=0, atol=1e-4)  # the edges are blurred within a step


@pytest.mark.parametrize(
    ("options", "error", "match"),
    [
        ({"max_step": 0}, ValueError, "^max_step must be positive, got 0"),
        ({"max_step": "1"}, TypeError, "^max_step must be a real number"),
        ({"breakpoints": [1.0, -1.0]}, ValueError, "^breakpoints must be non-negative"),
        ({"breakpoints": "5"}, TypeError, "^breakpoints must be"),
    ],
)
def test_bad_integration_options(options, error, match):
    with pytest.raises(error, match=match):
        Oscillator(1, 0.2, 4).response([1.0], force=lambda s: 1.0, **options)


def test_integration_options_are_for_callables_only():
    with pytest.raises(TypeError, match="max_step and breakpoints are for a callable force"):
        Oscillator(1, 0.2, 4).response([1.0], force=Step(), max_step=0.1)
    with pytest.raises(TypeError, match="max_step and breakpoints are for a callable force"):
        osc.response.velocity(Oscillator(1, 0.2, 4), [1.0], breakpoints=[1.0])


def test_two_subtracted_steps_would_fail_the_bound():
    """The bound is sharp enough to see the cancellation of two subtracted steps.

    A pulse of width 1e-6 written as the difference of two steps loses about six digits;
    our pulse meets (1e-12 + 1e-15 w t) * amplitude against the reference.
    """
    params = (1.0, 0.25, 4.0)
    system = Oscillator(*params)
    at, width, strength = 1.0, 1e-6, 2.0
    times = [1.5, 3.0, 7.0, 20.0]
    xr, _ = ref.states(params, times, force=[("pulse", at, width, strength)])
    height = strength / width
    naive = system.response(times, force=Step(height, at=at)) - system.response(
        times, force=Step(height, at=at + width)
    )
    ours = system.response(times, force=Pulse(strength, width=width, at=at))
    amp = np.abs(xr).max()
    bound = (1e-12 + 1e-15 * 2.0 * np.array(times)) * amp
    assert np.all(np.abs(ours - xr) <= bound)
    assert np.any(np.abs(naive - xr) > 10 * bound)


def test_ramps_agree_with_solve_ivp():
    """A second, independent check: DOP853 at rtol 1e-12 on the ramp, step and impulse."""
    from scipy.integrate import solve_ivp

    params = (1.0, 0.5, 4.0)
    m, r, k = params
    force = Ramp(2, at=1) - Ramp(2, at=3) + Step(-1, at=2)
    times = np.linspace(0.0, 12.0, 61)

    def rhs(s, y):
        f = 2 * max(s - 1, 0) - 2 * max(s - 3, 0) - (1.0 if s >= 2 else 0.0)
        return [y[1], (f - r * y[1] - k * y[0]) / m]

    states, state, done = [], [0.0, 0.0], 0.0
    for lo, hi in ((0.0, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 12.0)):
        keep = times[(times > lo) & (times <= hi)] if lo else times[times <= hi]
        sol = solve_ivp(rhs, (lo, hi), state, "DOP853", t_eval=keep, rtol=1e-12, atol=1e-14)
        states.append(sol.y)
        state, done = sol.y[:, -1], hi
    assert done == 12.0
    x, v = np.concatenate(states, axis=1)
    system = Oscillator(*params)
    np.testing.assert_allclose(system.response(times, force=force), x, rtol=0, atol=1e-11)
    np.testing.assert_allclose(system.velocity(times, force=force), v, rtol=0, atol=1e-11)


def test_ramp_energy_work_is_the_integral_of_f_v():
    """energy() takes a ramp: its work is the trapezoid of f v, here against scipy's quad."""
    from scipy.integrate import quad

    system = Oscillator(1, 0.5, 4)
    coarse = system.energy(np.linspace(0, 5, 11), force=Ramp(2))
    assert np.all(np.isfinite(coarse.work))
    assert coarse.work[0] == 0.0
    t = np.linspace(0, 5, 20001)
    fine = system.energy(t, force=Ramp(2))
    work, _ = quad(lambda s: 2 * s * float(system.velocity(s, force=Ramp(2))), 0, 5, epsabs=1e-13)
    assert fine.work[-1] == pytest.approx(work, rel=1e-7)
    assert np.abs(fine.balance).max() < 1e-6


def test_float32_initial_conditions_are_read_as_typed_like_the_parameters():
    """``np.float32(0.1)`` as x0 is 0.1, as the same float32 mass or damping is read."""
    system = Oscillator(np.float32(1), np.float32(0.1), np.float32(4))
    assert system == Oscillator(np.float32(1), np.float32(0.1), np.float32(4))
    assert system.floats == (1.0, 0.1, 4.0)
    t = np.linspace(0, 5, 11)
    typed = system.response(t, x0=np.float32(0.1), v0=np.float32(0.3))
    assert np.array_equal(typed, Oscillator(1, 0.1, 4).response(t, x0=0.1, v0=0.3))
    binary = Oscillator(1, 0.1, 4).response(t, x0=float(np.float32(0.1)), v0=0.3)
    assert not np.array_equal(typed, binary)  # the binary value would differ by 1.5e-9
