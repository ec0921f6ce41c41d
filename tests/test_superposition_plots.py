"""The pictures of blows and beats (``superposition_plots``): their data, and bad input.

The curves drawn are checked against the references of tests/test_superposition.py (a
trapezoid quadrature of the convolution with the textbook impulse response) and the
textbook beat formulas ``F0 (cos wt - cos w0 t)/(k - m w^2)`` and ``F0 t sin(w0 t)/(2 m w0)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_superposition import HALF_SINE, SYSTEM, UNDAMPED, _quadrature

import oscillation as osc
from oscillation.animation import BeatsAnimation, BlowsAnimation, beats_sweep, blows
from oscillation.plots import plot_beats, plot_blows
from oscillation.superposition import as_blows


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


@pytest.fixture(scope="module")
def sweep():
    return beats_sweep(UNDAMPED, [1.6, 1.8, 1.95, 2.0], amplitude=2, t_max=40, dpi=30)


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


@pytest.mark.slow
def test_beats_sweep_label_and_default_time_axis(sweep):
    sweep.set_frame(1)
    assert sweep.moving[3].get_text() == "ω = 1.800 rad/s, beat period 31.4 s"
    assert beats_sweep(UNDAMPED, [1.5, 1.9], dpi=20).t[-1] == pytest.approx(4 * math.pi / 0.5)
    assert np.array_equal(sweep.frame(2), sweep.redraw_frame(2))


def test_plot_beats_draws_x_inside_the_envelope():
    ax = plot_beats(UNDAMPED, osc.Harmonic(2, 1.8), t=(0, 40), secular=True)
    lines = {line.get_label(): line for line in ax.get_lines()}
    x, env = lines["x(t)"].get_ydata(), lines["envelope ±|Z(t)|"].get_ydata()
    t = lines["x(t)"].get_xdata()
    np.testing.assert_allclose(x, 2 * (np.cos(1.8 * t) - np.cos(2 * t)) / (4 - 1.8**2), atol=1e-10)
    assert np.all(np.abs(x) <= env + 1e-12)
    np.testing.assert_allclose(lines[r"$\pm F_0 t/(2m\omega_0)$"].get_ydata(), t / 2)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: blows((1, 0.4, 4), HALF_SINE), TypeError, "system must be an Oscillator"),
        (lambda: blows(SYSTEM, HALF_SINE, 3, t_max=-1), ValueError, "t_max must be positive"),
        (lambda: beats_sweep((1, 0, 4), [1.0]), TypeError, "system must be an Oscillator"),
        (lambda: beats_sweep(UNDAMPED, []), TypeError, "omegas must be a non-empty sequence"),
        (lambda: beats_sweep(UNDAMPED, "fast"), TypeError, "omegas must be a non-empty"),
        (lambda: beats_sweep(UNDAMPED, [1.0, -2.0]), ValueError, "omegas must be a non-empty"),
        (
            lambda: beats_sweep(osc.Oscillator(1, 5, 4), [1.0]),
            ValueError,
            r"system must be underdamped \(r\*\*2 < 4 m k\), got m = 1",
        ),
        (lambda: beats_sweep(UNDAMPED, [1.0], t_max=0), ValueError, "t_max must be positive"),
    ],
)
def test_bad_input(call, error, message):
    with pytest.raises(error, match=message):
        call()
