"""Sampled forces (forcing.Sampled, sampled.py) against the reference (tests/reference.py).

The reference (``reference.sampled_states``) integrates the same piecewise-linear input
with Arb's matrix exponential (ball arithmetic) of the state augmented by the force and
its slope; it shares no code with the package.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference as ref

from oscillation import Harmonic, Oscillator, Sampled, Step
from oscillation.plots._format import describe_force


def _near_critical(eps: float) -> tuple[float, float, float]:
    return 0.25, math.sqrt(1.0 / (1.0 - eps)), 1.0


SYSTEMS = [
    ("undamped", (1.0, 0.0, 1.0)),
    ("light-fast", (1e-3, 0.01, 1e4)),
    ("paper-underdamped", (1.0, 0.25, 4.0)),
    ("critical", (1.0, 2.0, 1.0)),
    ("d=-1e-9r2", _near_critical(-1e-9)),
    ("d=+1e-9r2", _near_critical(1e-9)),
    ("zeta-1.1", (1.0, 2.2, 1.0)),
    ("paper-overdamped", (1.0, 4.0, 1.0)),
    ("zeta-1e8", (1.0, 2e8, 1.0)),
]


def _assert_close(ours, theirs, bound, what):
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    amp = np.abs(theirs).max()
    err = np.abs(ours - theirs).max()
    assert err <= bound * amp, f"{what}: error {err:.3g} > {bound:.1e} * {amp:.3g}"


def _case(params, n=25, seed=0):
    """Uniform samples on [t0, t1] a few time scales long (noisy values), and output
    times before, inside, between and after the samples."""
    m, r, k = params
    w0 = math.sqrt(k / m)
    a = r / (2 * m)
    slow = 1 / (w0 * w0 / (a + math.sqrt(a * a + w0 * w0))) if a > w0 else 2 * math.pi / w0
    t0, t1 = 0.1 * slow, 3.0 * slow
    times = np.linspace(t0, t1, n)
    values = np.random.default_rng(seed).normal(size=n)
    h = times[1] - times[0]
    out = np.concatenate(
        [[0.0, 0.5 * t0], times[::4], times[1::6] + 0.3 * h, [t1, t1 + 0.7 * h, 6 * slow]]
    )
    return times, values, np.sort(out), w0 * 6 * slow


@pytest.mark.parametrize(("sid", "params"), SYSTEMS, ids=[s for s, _ in SYSTEMS])
def test_matches_the_50_digit_reference(sid, params):
    """x and x' within (1e-12 + 1e-15 w t) of the reference, relative to the amplitude."""
    times, values, out, phase = _case(params)
    xr, vr = ref.sampled_states(params, times, values, out)
    system = Oscillator(*params)
    force = Sampled(times, values)
    bound = 1e-12 + 1e-15 * phase
    _assert_close(system.response(out, force=force), xr, bound, f"{sid} x")
    _assert_close(system.velocity(out, force=force), vr, bound, f"{sid} v")


def test_200_samples_irregular_times():
    """Irregular sample times (every piece its own length), narrow pieces (1e-7) included."""
    params = (1.0, 0.3, 4.0)
    rng = np.random.default_rng(3)
    times = np.cumsum(rng.uniform(0.01, 0.1, 200))
    times[100] = times[99] + 1e-7
    values = np.sin(times) + 0.2 * rng.normal(size=200)
    out = np.concatenate([times[::7], times[:-1:9] + 0.4 * np.diff(times)[::9], [25.0]])
    xr, vr = ref.sampled_states(params, times, values, out)
    system = Oscillator(*params)
    _assert_close(system.response(out, force=Sampled(times, values)), xr, 1e-12, "x")
    _assert_close(system.velocity(out, force=Sampled(times, values)), vr, 1e-12, "v")


def test_zero_outside_the_samples():
    """Before the first sample nothing moves; after the last, free motion (reference)."""
    params = (1.0, 0.5, 2.0)
    system = Oscillator(*params)
    force = Sampled([1.0, 2.0], [3.0, 3.0])  # a step of 3 switched on at 1, off after 2
    assert np.all(system.response([0.0, 0.5, 1.0], force=force) == 0.0)
    assert force([0.5, 1.0, 1.5, 2.0, 2.5]).tolist() == [0.0, 3.0, 3.0, 3.0, 0.0]
    out = [1.5, 2.0, 4.0, 9.0]
    xr, _ = ref.states(params, out, force=[("pulse", 1.0, 1.0, 3.0)])
    _assert_close(system.response(out, force=force), xr, 1e-13, "x")


def test_sums_and_multiples_superpose():
    """Sampled + Harmonic, and 2 * Sampled: each part's reference, added."""
    params = (1.0, 0.25, 4.0)
    system = Oscillator(*params)
    times, values, out, _ = _case(params, n=9)
    xs, _ = ref.sampled_states(params, times, values, out)
    xh, _ = ref.states(params, out, force=[("harmonic", 1.0, 1.5, "cos")])
    ours = system.response(out, force=2 * Sampled(times, values) + Harmonic(1, 1.5))
    _assert_close(ours, 2 * np.array(xs) + np.array(xh), 1e-12, "x")


def test_agrees_with_python_control():
    """python-control holds the input piecewise linear too: agreement to its accuracy."""
    control = pytest.importorskip("control")
    params = (1.0, 0.4, 3.0)
    t = np.linspace(0.0, 20.0, 2001)
    u = np.sin(1.3 * t) * np.exp(-0.1 * t)
    sys = control.ss([[0, 1], [-3.0, -0.4]], [[0], [1]], [[1, 0]], [[0]])
    theirs = control.forced_response(sys, t, u).outputs
    ours = Oscillator(*params).response(t, force=Sampled(t, u))
    assert np.allclose(ours, theirs, rtol=0, atol=1e-9)


def test_a_steady_sample_is_a_step():
    """A constant sampled force is a step while it lasts (the reference's step)."""
    params = (1.0, 2.0, 1.0)
    out = [0.5, 1.0, 3.0, 7.0]
    xr, vr = ref.states(params, out, force=[("step", 0.5, 2.0)])
    system = Oscillator(*params)
    force = Sampled([0.5, 100.0], [2.0, 2.0])
    _assert_close(system.response(out, force=force), xr, 1e-14, "x")
    _assert_close(system.velocity(out, force=force), vr, 1e-14, "v")


@pytest.mark.parametrize(
    ("times", "values", "error", "match"),
    [
        ([0, 1, 1], [1, 2, 3], ValueError, r"^times must be strictly increasing, got times\[2\]"),
        ([0, 2, 1], [1, 2, 3], ValueError, r"times\[2\] = 1.0 after times\[1\] = 2.0"),
        ([-1, 1], [1, 2], ValueError, r"^times must be non-negative, got times\[0\] = -1.0"),
        ([0, np.nan], [1, 2], ValueError, r"^times must be finite, got times\[1\] = nan"),
        ([0, 1], [1, np.inf], ValueError, r"^values must be finite, got values\[1\] = inf"),
        ([0], [1], ValueError, r"^times must hold at least 2 samples, got 1"),
        ([0, 1, 2], [1, 2], ValueError, r"^values must have as many entries as times \(3\)"),
        ([[0, 1]], [1, 2], TypeError, r"^times must be a 1-d array .* shape \(1, 2\)"),
        ("01", [1, 2], TypeError, r"^times must be a 1-d array of real numbers, got '01'"),
        ([0, 1], ["a", "b"], TypeError, r"^values must be a 1-d array .* dtype <U1"),
        ([0, 1], [1 + 1j, 2], TypeError, r"^values must be a 1-d array .* complex128"),
    ],
)
def test_bad_samples_name_the_parameter_and_the_index(times, values, error, match):
    with pytest.raises(error, match=match):
        Sampled(times, values)


def test_holds_read_only_copies():
    times, values = np.array([0.0, 1.0]), np.array([1.0, 2.0])
    force = Sampled(times, values)
    values[0] = 99.0  # the caller's array changes later: the force does not
    assert force.values.tolist() == [1.0, 2.0]
    with pytest.raises(ValueError, match="read-only"):
        force.times[0] = 5.0
    assert force == Sampled([0, 1], [1, 2])
    assert hash(force) == hash(Sampled([0, 1], [1, 2]))
    assert force != Sampled([0, 1], [1, 3])
    assert force != Step()
    assert repr(force) == "Sampled(<2 samples on [0.0, 1.0]>)"


def test_describe_and_symbolic_layer():
    force = Sampled(np.linspace(0, 2, 5), np.ones(5))
    assert describe_force(force) == "sampled force (5 samples on [0, 2])"
    pytest.importorskip("sympy")
    with pytest.raises(TypeError, match=r"Sampled force, which has no symbolic form.*response\("):
        Oscillator(1, 1, 1).solve(force=force + Step())


def test_large_inputs_are_fast_and_finite():
    """1e5 samples and 2e5 output times: vectorized (the benchmark times it against
    python-control); here only that it finishes and agrees with a sparser evaluation."""
    t = np.linspace(0.0, 100.0, 100_001)
    u = np.sin(t) + 0.1 * np.cos(7 * t)
    system = Oscillator(1, 0.2, 4)
    out = np.linspace(0.0, 120.0, 200_001)
    x = system.response(out, force=Sampled(t, u))
    assert np.all(np.isfinite(x))
    assert np.allclose(x[::1000], system.response(out[::1000], force=Sampled(t, u)), atol=1e-15)


def _assert_close_so_far(ours, theirs, t, w, what):
    """``|error| <= (1e-12 + 1e-15 w t)`` times the largest ``|reference|`` up to ``t``."""
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    scale = np.maximum.accumulate(np.abs(theirs))
    bound = (1e-12 + 1e-15 * w * t) * scale
    err = np.abs(ours - theirs)
    worst = int(np.argmax(err / np.where(bound > 0, bound, 1.0)))
    assert np.all(err <= bound), f"{what}: error {err[worst]:.3g} at t={t[worst]:.6g}"


@pytest.mark.parametrize(
    "params", [(1e-3, 0.0, 1e4), (1e-3, 0.01, 1e4)], ids=["undamped-fast", "light-fast"]
)
def test_slow_force_on_a_fast_system(params):
    """200 samples of a slow sine over 50 s, w0 = 3162: the system follows its
    quasi-static state, x' ~ s/k while w0 x ~ f/(m w0) is 2e4 times larger; each piece is
    790 periods long. x and x' at the bound of the largest value so far, inside pieces
    (just after knots too), on knots and after the samples up to t = 1e5 (the former
    form lost 2 to 3 times the bound in x')."""
    times = np.linspace(0.0, 50.0, 200)
    values = np.sin(0.1 * times)
    h = times[1] - times[0]
    out = np.concatenate(
        [times[::17], times[3::17] + 1e-7, times[5::17] + 1e-4, times[7::17] + 0.37 * h]
    )
    out = np.unique(np.concatenate([out, [50.0 + 1e-7, 50.3, 100.0, 1e3, 1e5]]))
    xr, vr = ref.sampled_states(params, times, values, out)
    system = Oscillator(*params)
    force = Sampled(times, values)
    w = math.sqrt(params[2] / params[0])
    _assert_close_so_far(system.response(out, force=force), xr, out, w, "x")
    _assert_close_so_far(system.velocity(out, force=force), vr, out, w, "v")


@pytest.mark.parametrize(
    "params",
    [(1e-3, 0.0, 1e4), (1e-3, 0.01, 1e4), (1.0, 0.25, 4.0)],
    ids=["undamped-fast", "light-fast", "paper-underdamped"],
)
def test_narrow_spike_on_a_settled_background(params):
    """A spike of area 1 and width 2e-9 on a constant force the system has settled to:
    long pieces (quasi-static form) around two narrow ones (a huge level: the Psi form),
    at full accuracy on both sides of the spike and inside it."""
    times = np.array([0.0, 0.5, 20.0, 20.0 + 1e-9, 20.0 + 2e-9, 25.0, 30.0])
    values = np.array([0.0, 0.5, 0.5, 1e9, 0.5, 0.5, 0.0])
    out = 20.0 + np.array([-1.0, -1e-7, 0.0, 5e-10, 1e-9, 1.5e-9, 2e-9, 3e-9, 1e-6, 0.3, 4.0])
    out = np.concatenate([[0.25, 1.0], out, [25.0, 25.0 + 1e-7, 30.0, 31.0, 100.0]])
    xr, vr = ref.sampled_states(params, times, values, out)
    system = Oscillator(*params)
    force = Sampled(times, values)
    w = math.sqrt(params[2] / params[0])
    _assert_close_so_far(system.response(out, force=force), xr, out, w, "x")
    _assert_close_so_far(system.velocity(out, force=force), vr, out, w, "v")
