"""The record and decrement pictures draw what they are given."""

from __future__ import annotations

import numpy as np

from oscillation import identify, plots


def test_record_with_peaks_and_fit():
    t = np.linspace(0, 20, 801)
    x = np.exp(-0.15 * t) * np.cos(3 * t)  # w0 = sqrt(9 + 0.0225), zeta = 0.15 / w0
    fit = identify.fit_free_response(t, x)
    peaks = identify.find_peaks(t, x)
    ax = plots.plot_record(t, x, peaks=peaks, fit=fit)
    record, curve, marks = ax.get_lines()[:3]
    assert np.array_equal(record.get_data()[1], x)
    tt, xx = curve.get_data()
    assert np.allclose(xx, np.exp(-0.15 * tt) * np.cos(3 * tt), atol=1e-9)
    assert np.array_equal(marks.get_data()[0], peaks.times)


def test_decrement_line_has_slope_minus_delta():
    t = np.linspace(0, 30, 3001)
    est = identify.decrement_estimate(t, np.exp(-0.1 * t) * np.cos(2 * t))
    ax = plots.plot_decrement(est)
    points, line = ax.get_lines()[:2]
    _, logs = points.get_data()
    assert np.allclose(logs, np.log(est.peaks.values))
    _, y = line.get_data()
    assert np.allclose(np.diff(y), -0.1 * np.pi, rtol=1e-4)  # delta = a T_d = 0.1 pi
