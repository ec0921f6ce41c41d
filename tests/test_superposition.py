"""Blows and beats (``superposition``): against independent references, and bad input.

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
from oscillation.superposition import as_blows, beat_envelope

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


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: as_blows(HALF_SINE, 0), ValueError, "count must be a positive integer, got 0"),
        (lambda: as_blows(HALF_SINE, 2.5), TypeError, "count must be a positive integer"),
        (lambda: as_blows(osc.Step(1), 4), ValueError, "span must be given"),
        (lambda: as_blows(osc.Step(1), 4, span=(2, 1)), ValueError, "span must be (start, stop)"),
        (lambda: as_blows(osc.Step(1), 4, span=(-1, 1)), ValueError, "span must be (start, stop)"),
        (lambda: as_blows(lambda t: t, 4), TypeError, "force must be a Force"),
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


@pytest.mark.slow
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


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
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


# -- the beat period -----------------------------------------------------------------------
def test_beat_period_undamped_is_the_envelopes_period():
    from oscillation.superposition import beat_period

    system, force = osc.Oscillator(1, 0, 4), osc.Harmonic(2, 1.8)
    period = beat_period(system, 1.8)
    assert period == pytest.approx(2 * math.pi / 0.2, rel=1e-14)
    t = np.linspace(0.1, 30, 50)
    env = beat_envelope(system, force, t)
    assert np.allclose(beat_envelope(system, force, t + period), env, rtol=1e-12, atol=0)
    # the hand formula 2 F0 / |k - m w^2| |sin((w0 - w) t / 2)| has that period too
    assert np.allclose(env, 2 * 2 / (4 - 1.8**2) * np.abs(np.sin(0.1 * t)), rtol=1e-12)


@pytest.mark.parametrize(("params", "omega"), [((1, 0.04, 4), 1.8), ((2, 0.1, 5), 1.7)])
def test_beat_period_damped_is_the_period_of_the_fading_term(params, omega):
    """``G(t) = |Z(t)|^2 - |X|^2 = alpha e^{-2at} + beta e^{-at} cos(D t + phi)``, with
    ``|X| = F0 / |k - m w^2 + i r w|`` by hand: ``G_n = G(t + n P)`` satisfies
    ``G_2 - (rho + rho^2) G_1 + rho^3 G_0 = 0`` (``rho = e^{-aP}``) exactly when
    ``P`` is the period of the cosine: ``2 pi / |w_d - w|``, not ``2 pi / |w0 - w|``."""
    from oscillation.superposition import beat_period

    m, r, k = params
    system, force = osc.Oscillator(*params), osc.Harmonic(1.5, omega)
    a = r / (2 * m)
    x_amp2 = 1.5**2 / ((k - m * omega**2) ** 2 + (r * omega) ** 2)

    def residual(period):
        rho = math.exp(-a * period)
        t = np.array([0.3, 2.0, 7.5])
        g = [beat_envelope(system, force, t + n * period) ** 2 - x_amp2 for n in range(3)]
        scale = np.max(np.abs(g))
        return np.max(np.abs(g[2] - (rho + rho**2) * g[1] + rho**3 * g[0])) / scale

    period = beat_period(system, omega)
    wd = math.sqrt(k / m - a * a)
    assert period == pytest.approx(2 * math.pi / abs(wd - omega), rel=1e-14)
    assert residual(period) < 1e-10
    assert residual(2 * math.pi / abs(math.sqrt(k / m) - omega)) > 1e-5  # the undamped one


def test_beat_period_at_resonance_and_bad_input():
    from oscillation.superposition import beat_period

    assert beat_period(osc.Oscillator(1, 0, 4), 2.0) == math.inf
    with pytest.raises(ValueError, match="system must be undamped or underdamped"):
        beat_period(osc.Oscillator(1, 2, 1), 1.0)
    with pytest.raises(ValueError, match="omega must be positive, got 0"):
        beat_period(osc.Oscillator(1, 0, 4), 0)
    with pytest.raises(TypeError, match="system must be"):
        beat_period("system", 1.0)
