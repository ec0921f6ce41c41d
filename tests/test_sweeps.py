"""The sweeps: the system first, ``r`` per frame, ``omega`` only; curves from a formula."""

from __future__ import annotations

import inspect
import math

import numpy as np
import pytest

import oscillation as osc
from oscillation.animation import SweepAnimation, defaults, phase_sweep, resonance_sweep

DPI = 30  # small frames keep these tests fast


def amplitude_formula(w, m, r, k, f0):
    """``F0 |H(iω)|`` by the textbook closed form, independent of the package."""
    return f0 / np.sqrt((k - m * w**2) ** 2 + (r * w) ** 2)


@pytest.mark.parametrize(("m", "k"), [(1, 4), (2, 3), (0.5, 8)])
def test_the_amplitude_at_each_frame_is_the_formula(m, k):
    rs = [0.1, 0.5, 1.3]
    anim = resonance_sweep(osc.Oscillator(m, 1, k), rs, amplitude=3, dpi=DPI)
    assert isinstance(anim, SweepAnimation)
    assert anim.parameter.tolist() == rs
    assert anim.parameter_name == "r"
    for i, r in enumerate(rs):
        anim.set_frame(i)
        expected = amplitude_formula(anim.omega, m, r, k, 3)
        assert np.allclose(anim.line.get_ydata(), expected, rtol=1e-12)
        assert np.array_equal(anim.curves[i], anim.line.get_ydata())
        assert anim.moving[2].get_text() == f"r = {r:.2f} N s/m"


def test_the_phase_lies_in_minus_pi_to_zero_and_is_the_argument():
    rs = [0.05, 0.7, 1.4]
    anim = phase_sweep(osc.Oscillator(1, 0.5, 4), rs, omega=(0.1, 6.0), dpi=DPI)
    w = anim.omega
    for i, r in enumerate(rs):
        anim.set_frame(i)
        phi = anim.line.get_ydata()
        assert np.all((phi >= -math.pi) & (phi <= 0))
        assert np.allclose(phi, np.arctan2(-r * w, 4 - w**2), atol=1e-12)
        i0 = int(np.flatnonzero(w == 2.0)[0])  # w0 = 2 lies on the grid
        assert phi[i0] == pytest.approx(-math.pi / 2, abs=1e-15)
        assert list(anim.moving[1].get_xdata()) == [2.0]  # the dot at (w0, -π/2)
        assert list(anim.moving[1].get_ydata()) == [-math.pi / 2]


@pytest.mark.parametrize("r", [0.25, 1.0, 2.0, 2.5, 3.0])
def test_the_resonance_dot_is_the_peak(r):
    # m = 1, k = 4, F0 = 2: the peak of 2 |H(iw)| is at w_r = sqrt(4 - r^2/2), of height
    # 2 / (r sqrt(4 - r^2/4)); shown only when w_r exists and lies in the axis 1..3.
    anim = resonance_sweep(osc.Oscillator(1, r, 4), [r], amplitude=2, dpi=DPI)
    dot = anim.moving[1]
    wr2 = 4 - r * r / 2
    if wr2 > 1:
        assert dot.get_xdata()[0] == pytest.approx(math.sqrt(wr2), rel=1e-12)
        assert dot.get_ydata()[0] == pytest.approx(2 / (r * math.sqrt(4 - r * r / 4)), rel=1e-12)
        assert max(anim.line.get_ydata()) <= dot.get_ydata()[0] * (1 + 1e-12)
    else:
        assert len(dot.get_xdata()) == 0


def test_the_system_keeps_m_and_k_and_gives_the_default_frame_and_axis():
    anim = resonance_sweep(osc.Oscillator(2, 0.3, 8), dpi=DPI)  # w0 = 2
    assert anim.parameter.tolist() == [0.3]  # the system's own r: one frame
    assert (anim.omega[0], anim.omega[-1]) == (1.0, 3.0)  # (w0/2, 3 w0/2)
    assert anim.figure.axes[0].get_title() == (
        "Displacement resonance: A(ω) as r varies (m = 2, k = 8)"
    )
    anim = phase_sweep(osc.Oscillator(1, 0.3, 4), [0.3], omega=(0.5, 5.0), dpi=DPI)
    assert (anim.omega[0], anim.omega[-1]) == (0.5, 5.0)


def test_the_background_curves_are_grey_and_none_by_default():
    system = osc.Oscillator(1, 0.5, 4)
    plain = resonance_sweep(system, [0.5], amplitude=2, dpi=DPI)
    grey = [line for line in plain.figure.axes[0].get_lines() if line.get_color() == "#c8c8c8"]
    assert grey == []
    back = [0.25, 1.0]
    anim = resonance_sweep(system, [0.5], amplitude=2, background=back, dpi=DPI)
    grey = [line for line in anim.figure.axes[0].get_lines() if line.get_color() == "#c8c8c8"]
    assert len(grey) == 2
    for line, r in zip(grey, back, strict=True):
        w, a = line.get_data()
        assert np.allclose(a, amplitude_formula(w, 1, r, 4, 2), rtol=1e-12)
    assert "the curves of r = 0.25, 1 stay in grey" in anim.caption
    phase = phase_sweep(system, [0.5], background=back, dpi=DPI)
    grey = [line for line in phase.figure.axes[0].get_lines() if line.get_color() == "#c8c8c8"]
    w, phi = grey[1].get_data()
    assert np.allclose(phi, np.arctan2(-1.0 * w, 4 - w**2), atol=1e-12)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: resonance_sweep((1, 0.5, 4), [0.5]), TypeError, "system must be an Oscillator"),
        (lambda: phase_sweep(osc.Oscillator(1, 1, 4), []), TypeError, "r must be a sequence"),
        (lambda: phase_sweep(osc.Oscillator(1, 1, 4), "0.5"), TypeError, "r must be a sequence"),
        (lambda: resonance_sweep(osc.Oscillator(1, 1, 4), [0.5, -1]), ValueError, "r must be"),
        (
            lambda: resonance_sweep(osc.Oscillator(1, 1, 4), [0.5], amplitude=0),
            ValueError,
            "amplitude must be positive",
        ),
        (
            lambda: phase_sweep(osc.Oscillator(1, 1, 4), [0.5], background=[-1]),
            ValueError,
            "background must be",
        ),
        (
            lambda: phase_sweep(osc.Oscillator(1, 1, 4), [0.5], fps=-1),
            ValueError,
            "fps must be positive",
        ),
    ],
)
def test_bad_input_names_the_parameter(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_the_signatures_take_the_system_first_and_omega_only():
    for sweep in (resonance_sweep, phase_sweep):
        params = inspect.signature(sweep).parameters
        assert list(params)[:2] == ["system", "r"]
        assert "omega_range" not in params
        assert "m" not in params
        for name in ("omega", "background", "fps", "dpi", "title", "caption", "number"):
            assert params[name].kind is inspect.Parameter.KEYWORD_ONLY
        assert 'defaults["sweep.fps"]' in sweep.__doc__


def test_the_frame_rate_is_the_sweeps_entry_of_the_table():
    anim = phase_sweep(osc.Oscillator(1, 1, 4), [0.5, 1.0], dpi=DPI)
    assert anim.fps == defaults["sweep.fps"]
    assert anim.times.tolist() == [0.0, 1 / defaults["sweep.fps"]]
    assert phase_sweep(osc.Oscillator(1, 1, 4), [0.5], fps=3, dpi=DPI).fps == 3.0


@pytest.mark.slow
def test_the_sweeps_blit_equal_a_full_redraw():
    system = osc.Oscillator(1, 0.5, 4)
    for sweep in (resonance_sweep, phase_sweep):
        anim = sweep(system, [0.1, 0.7, 1.4], background=[0.25, 1.0], dpi=DPI)
        for i in range(anim.frame_count):
            assert np.array_equal(anim.frame(i), anim.redraw_frame(i))
