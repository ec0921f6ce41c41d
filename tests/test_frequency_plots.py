"""The isolation chart and the Bode asymptotes: the curves drawn are the closed forms.

Expected curves are ``|(k + i r w) / (k - m w^2 + i r w)|`` in numpy complex arithmetic
and the textbook asymptotes ``1/k`` and ``1/(m w^2)`` (-40 dB per decade).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from _plot_helpers import curves

import oscillation as osc
from oscillation import plots


def test_transmissibility_chart_is_the_closed_form():
    systems = [osc.Oscillator.from_natural(10.0, z) for z in (0.02, 0.1, 0.7)]
    ax = plots.plot_transmissibility(systems, omega=(1, 100))
    lines = curves(ax)
    assert [line.get_label() for line in lines] == ["ζ = 0.02", "ζ = 0.1", "ζ = 0.7"]
    for system, line in zip(systems, lines, strict=True):
        w, mag = line.get_data()
        m, r, k = system.floats
        expected = np.abs((k + 1j * r * w) / (k - m * w**2 + 1j * r * w))
        assert np.allclose(mag, expected, rtol=1e-12)
        assert w[0] == 1.0
        assert w[-1] == 100.0
    assert ax.get_xscale() == "log"
    assert ax.get_yscale() == "log"
    refs = [line.get_data() for line in ax.get_lines() if line.get_label().startswith("_")]
    assert any(np.allclose(y, 1.0) for _, y in refs)  # |T| = 1
    assert any(np.allclose(x, 10 * math.sqrt(2)) for x, _ in refs)  # the crossing


def test_transmissibility_chart_in_db_and_mixed_systems():
    systems = [osc.Oscillator(1, 0.5, 4), osc.Oscillator(2, 0.5, 4)]
    ax = plots.plot_transmissibility(systems, omega=(0.1, 10), dB=True)
    lines = curves(ax)
    assert lines[0].get_label() == "m = 1, r = 0.5, k = 4"
    w, db = lines[1].get_data()
    assert np.allclose(db, 20 * np.log10(np.abs((4 + 0.5j * w) / (4 - 2 * w**2 + 0.5j * w))))
    assert ax.get_yscale() == "linear"


def test_transmissibility_chart_refuses_bad_input():
    with pytest.raises(TypeError, match="systems"):
        plots.plot_transmissibility([1, 2])
    with pytest.raises(ValueError, match="omega must be positive on a log axis"):
        plots.plot_transmissibility(osc.Oscillator(1, 1, 1), omega=(0, 10))


def test_bode_asymptotes():
    """Magnitude 1/k, then 1/(m w^2) (-40 dB/decade) from the corner w0; phase 0, then -180."""
    system = osc.Oscillator(2, 0.4, 8)
    mag_ax, phase_ax = plots.plot_bode(system, omega=(0.1, 100), asymptotes=True)
    line = next(ln for ln in mag_ax.get_lines() if ln.get_label() == "asymptotes")
    w, db = line.get_data()
    expected = np.where(w < 2, 20 * np.log10(1 / 8), 20 * np.log10(1 / (2 * w**2)))
    assert np.allclose(db, expected, atol=1e-12)
    hi = w > 10
    slope = np.diff(db[hi]) / np.diff(np.log10(w[hi]))
    assert np.allclose(slope, -40.0)
    phase = [ln for ln in phase_ax.get_lines() if ln.get_linestyle() == "--"]
    w, deg = phase[0].get_data()
    assert np.array_equal(deg, np.where(w < 2, 0.0, -180.0))
    assert mag_ax.get_legend() is not None


def test_bode_without_asymptotes_is_unchanged():
    mag_ax, _ = plots.plot_bode(osc.Oscillator(1, 0.4, 4))
    assert len(mag_ax.get_lines()) == 1
    assert mag_ax.get_legend() is not None  # one labelled curve shows its legend
