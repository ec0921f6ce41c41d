"""Blows and beats: the pictures' data against independent references, and bad input.

References: the impulse response ``h(t) = e^{-at} sin(w_d t)/(m w_d)`` (textbook closed
form) in a numpy trapezoid quadrature of the convolution integral, python-control's
``forced_response`` (piecewise-linear input), scipy's ``solve_ivp`` at tight tolerances,
and the textbook beat formulas ``F0 (cos wt - cos w0 t)/(k - m w^2)`` and
``F0 t sin(w0 t)/(2 m w0)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import oscillation as osc
from oscillation.animation import BeatsAnimation, BlowsAnimation, beats_sweep, blows
from oscillation.superposition import as_blows, beat_envelope, plot_beats, plot_blows

M, R, K = 1.0, 0.4, 4.0
SYSTEM = osc.Oscillator(M, R, K)
TAU = np.linspace(0.0, 1.0, 101)
HALF_SINE = osc.Sampled(TAU, 10 * np.sin(np.pi * TAU))


def _h(t: np.ndarray) -> np.ndarray:
    """The textbook impulse response of SYSTEM, zero before t = 0."""
    a = R / (2 * M)
    wd = math.sqrt(K / M - a**2)
    return np.where(t >= 0, np.exp(-a * t) * np.sin(wd * np.maximum(t, 0)) / (M * wd), 0.0)


def _quadrature(force: osc.Force, t: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Trapezoid rule of ``∫ h(t - τ) f(τ) dτ`` on 20 001 points of [lo, hi].

    The force is taken at ``hi`` from the left (a pulse is 0 at its right edge)."""
    tau = np.linspace(lo, hi, 20_001)
    f = force(np.minimum(tau, hi - 1e-12))
    return np.array([np.trapezoid(_h(ti - tau) * f, tau) for ti in t])


T = np.linspace(0.0, 8.0, 41)


def test_blows_of_a_pulse_are_equal_and_at_the_midpoints():
    """Hand count: a pulse of area 2 on [1, 2] as 4 blows of 1/2 at 1.125, 1.375, ..."""
    train = as_blows(osc.Pulse(2, width=1, at=1), 4)
    assert [b.strength for b in train.terms] == [0.5] * 4
    assert [b.at for b in train.terms] == [1.125, 1.375, 1.625, 1.875]


def test_impulses_of_the_force_are_kept():
    force = osc.Pulse(1, width=1) + osc.Impulse(3, at=2)
    train = as_blows(force, 2)
    assert train.terms[-1] == osc.Impulse(3, at=2)
    assert sum(b.strength for b in train.terms) == pytest.approx(4.0)


def test_quadrature_reference_agrees_with_control():
    """The two references agree with each other (so that each can be trusted)."""
    control = pytest.importorskip("control")
    grid = np.linspace(0.0, 8.0, 8001)
    out = control.forced_response(SYSTEM.to_control(), T=grid, U=HALF_SINE(grid))
    ref = _quadrature(HALF_SINE, T, 0.0, 1.0)
    assert np.max(np.abs(np.interp(T, out.time, out.outputs) - ref)) < 1e-6


@pytest.mark.parametrize("force", [HALF_SINE, osc.Pulse(2, width=0.5, at=1)], ids=str)
def test_sum_of_blows_converges_to_the_convolution(force):
    """The error of the midpoint rule falls like 1/N^2 towards the quadrature."""
    lo, hi = (0.0, 1.0) if force is HALF_SINE else (1.0, 1.5)
    ref = _quadrature(force, T, lo, hi)
    errors = [
        np.max(np.abs(SYSTEM.response(T, force=as_blows(force, n)) - ref)) for n in (10, 20, 40)
    ]
    assert errors[0] > 3 * errors[1] > 9 * errors[2]
    assert errors[2] < 2e-3 * np.max(np.abs(ref))
    assert np.max(np.abs(SYSTEM.response(T, force=force) - ref)) < 1e-7  # the exact response


def test_sum_of_blows_converges_to_control():
    control = pytest.importorskip("control")
    grid = np.linspace(0.0, 8.0, 8001)
    out = control.forced_response(SYSTEM.to_control(), T=grid, U=HALF_SINE(grid))
    x400 = SYSTEM.response(grid, force=as_blows(HALF_SINE, 400))
    assert np.max(np.abs(x400 - out.outputs)) < 1e-4


@pytest.fixture(scope="module")
def blows_anim():
    return blows(SYSTEM, HALF_SINE, 12, t_max=8, dpi=30)


def test_blows_animation_frames_and_artists(blows_anim):
    """Frame i's thick curve is the response to the first i + 1 blows; the last is close."""
    assert isinstance(blows_anim, BlowsAnimation)
    assert blows_anim.frame_count == 12
    train = as_blows(HALF_SINE, 12)
    for i in (0, 5, 11):
        blows_anim.set_frame(i)
        first = osc.ForceSum(train.terms[: i + 1])
        expected = SYSTEM.response(blows_anim.t, force=first)
        np.testing.assert_allclose(blows_anim.sum_line.get_ydata(), expected, atol=1e-12)
        assert len(blows_anim.moving[0].get_segments()) == i + 1
    ref = _quadrature(HALF_SINE, blows_anim.t[::30], 0.0, 1.0)
    np.testing.assert_allclose(blows_anim.exact[::30], ref, atol=1e-7)
    assert np.max(np.abs(blows_anim.sums[-1] - blows_anim.exact)) < 0.02


def test_blows_animation_renders_as_a_full_redraw(blows_anim):
    assert np.array_equal(blows_anim.frame(7), blows_anim.redraw_frame(7))
    assert "12 blows" in blows_anim.caption


def test_plot_blows_draws_the_sum_and_the_exact_response():
    _, ax_x = plot_blows(SYSTEM, HALF_SINE, 8, t_max=8)
    curves = {line.get_label(): line for line in ax_x.get_lines()}
    t = curves["exact response"].get_xdata()
    ref = _quadrature(HALF_SINE, t[::60], 0.0, 1.0)
    np.testing.assert_allclose(curves["exact response"].get_ydata()[::60], ref, atol=1e-7)
    assert np.max(np.abs(curves["sum of 8 blows"].get_ydata()[::60] - ref)) < 0.05


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: as_blows(HALF_SINE, 0), ValueError, "count must be a positive integer, got 0"),
        (lambda: as_blows(HALF_SINE, 2.5), TypeError, "count must be a positive integer"),
        (lambda: as_blows(osc.Step(1), 4), ValueError, "span must be given"),
        (lambda: as_blows(osc.Step(1), 4, span=(2, 1)), ValueError, "span must be (start, stop)"),
        (lambda: as_blows(osc.Step(1), 4, span=(-1, 1)), ValueError, "span must be (start, stop)"),
        (lambda: as_blows(lambda t: t, 4), TypeError, "force must be a Force"),
        (lambda: blows((1, 0.4, 4), HALF_SINE), TypeError, "system must be an Oscillator"),
        (lambda: blows(SYSTEM, HALF_SINE, 3, t_max=-1), ValueError, "t_max must be positive"),
    ],
)
def test_blows_bad_input(call, error, message):
    with pytest.raises(error, match=message.replace("(", r"\(").replace(")", r"\)")):
        call()


# -- beats -----------------------------------------------------------------------------------
UNDAMPED = osc.Oscillator(1, 0, 4)
TB = np.linspace(0.0, 60.0, 601)


@pytest.mark.parametrize("w", [1.2, 1.8, 1.99, 2.3])
def test_envelope_of_undamped_beats_is_the_textbook_one(w):
    env = beat_envelope(UNDAMPED, osc.Harmonic(2, w), TB)
    np.testing.assert_allclose(env, 2 * 2 / abs(4 - w**2) * np.abs(np.sin((2 - w) * TB / 2)),
                               rtol=1e-9, atol=1e-12)  # fmt: skip


def test_envelope_at_resonance_is_the_secular_growth():
    np.testing.assert_allclose(beat_envelope(UNDAMPED, osc.Harmonic(2, 2), TB), 2 * TB / 4)


def _ivp(system: osc.Oscillator, force: osc.Harmonic, t: np.ndarray) -> np.ndarray:
    integrate = pytest.importorskip("scipy.integrate")
    m, r, k = system.floats
    f0, w = float(force.amplitude), float(force.omega)
    phi = float(force.phase) - (math.pi / 2 if force.kind == "sin" else 0.0)

    def rhs(s, y):
        return [y[1], (f0 * math.cos(w * s + phi) - r * y[1] - k * y[0]) / m]

    sol = integrate.solve_ivp(rhs, (0, t[-1]), [0, 0], t_eval=t, rtol=1e-11, atol=1e-13)
    return sol.y[0]


@pytest.mark.parametrize(
    ("system", "force"),
    [
        (osc.Oscillator(1, 0.1, 4), osc.Harmonic(2, 1.8)),
        (osc.Oscillator(2, 0.3, 5), osc.Harmonic(1.5, 1.7, kind="sin", phase=0.4)),
        (UNDAMPED, osc.Harmonic(2, 2, kind="sin")),
        (UNDAMPED, osc.Harmonic(2, 2, phase=1.0)),
    ],
    ids=["damped", "damped-sin-phase", "resonant-sin", "resonant-phase"],
)
def test_response_is_the_real_part_of_z_times_the_carrier(system, force):
    """x(t) = |Z| cos(wt + arg Z) against solve_ivp, and |x| <= |Z| everywhere."""
    from oscillation.superposition import _slow_amplitude

    t = np.linspace(0.0, 40.0, 801)
    z = _slow_amplitude(system, force, t)
    x = _ivp(system, force, t)
    np.testing.assert_allclose((z * np.exp(1j * float(force.omega) * t)).real, x, atol=1e-8)
    assert np.all(np.abs(x) <= beat_envelope(system, force, t) + 1e-8)


@pytest.fixture(scope="module")
def sweep():
    return beats_sweep([1.6, 1.8, 1.95, 2.0], t_max=40, dpi=30)


def test_beats_sweep_curves_are_the_textbook_ones(sweep):
    assert isinstance(sweep, BeatsAnimation)
    assert sweep.frame_count == 4
    t = sweep.t
    for i, w in enumerate([1.6, 1.8, 1.95]):
        sweep.set_frame(i)
        expected = 2 * (np.cos(w * t) - np.cos(2 * t)) / (4 - w**2)
        np.testing.assert_allclose(sweep.line.get_ydata(), expected, atol=1e-10)
        envelope = 4 / (4 - w**2) * np.abs(np.sin((2 - w) * t / 2))
        np.testing.assert_allclose(sweep.moving[1].get_ydata(), envelope, atol=1e-10)
        np.testing.assert_allclose(sweep.moving[2].get_ydata(), -envelope, atol=1e-10)
    sweep.set_frame(3)  # at w0: the secular solution of the resonance chapter
    np.testing.assert_allclose(sweep.line.get_ydata(), 2 * t * np.sin(2 * t) / 4, atol=1e-10)
    np.testing.assert_allclose(sweep.secular, 2 * t / 4)
    assert "no beats" in sweep.moving[3].get_text()


def test_beats_sweep_label_and_default_time_axis(sweep):
    sweep.set_frame(1)
    assert sweep.moving[3].get_text() == "ω = 1.800 rad/s, beat period 31.4 s"
    assert beats_sweep([1.5, 1.9], dpi=20).t[-1] == pytest.approx(4 * math.pi / 0.5)
    assert np.array_equal(sweep.frame(2), sweep.redraw_frame(2))


def test_plot_beats_draws_x_inside_the_envelope():
    ax = plot_beats(UNDAMPED, osc.Harmonic(2, 1.8), t=(0, 40), secular=True)
    lines = {line.get_label(): line for line in ax.get_lines()}
    x, env = lines["x(t)"].get_ydata(), lines["envelope ±|Z(t)|"].get_ydata()
    t = lines["x(t)"].get_xdata()
    np.testing.assert_allclose(x, 2 * (np.cos(1.8 * t) - np.cos(2 * t)) / (4 - 1.8**2), atol=1e-10)
    assert np.all(np.abs(x) <= env + 1e-12)
    np.testing.assert_allclose(lines["±F0 t/(2mω0)"].get_ydata(), t / 2)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: beats_sweep([]), TypeError, "omegas must be a non-empty sequence"),
        (lambda: beats_sweep("fast"), TypeError, "omegas must be a non-empty sequence"),
        (lambda: beats_sweep([1.0, -2.0]), ValueError, "omegas must be a non-empty sequence"),
        (lambda: beats_sweep([1.0], r=5), ValueError, "r must give an underdamped system"),
        (lambda: beats_sweep([1.0], t_max=0), ValueError, "t_max must be positive"),
        (lambda: beat_envelope(osc.Oscillator(1, 5, 4), osc.Harmonic(1, 1), [1.0]), ValueError,
         "system must be undamped or underdamped"),
        (lambda: beat_envelope(UNDAMPED, osc.Step(1), [1.0]), TypeError,
         "force must be a Harmonic"),
        (lambda: beat_envelope(UNDAMPED, osc.Harmonic(1, 1), [-1.0]), ValueError, "t"),
    ],
)  # fmt: skip
def test_beats_bad_input(call, error, message):
    with pytest.raises(error, match=message):
        call()
