"""The annotated step response: the curve and the marks against the textbook closed forms.

``x(t) = (F/k) (1 - e^{-a t} (cos w_d t + a/w_d sin w_d t))``, the peak at ``pi / w_d``
with ``x_ss (1 + exp(-zeta pi / sqrt(1 - zeta^2)))``, the rise levels crossed where
scipy's ``brentq`` finds the closed form's roots.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import oscillation as osc
from oscillation import plots


def closed_form(t, m, r, k, F=1.0):
    a = r / (2 * m)
    wd = math.sqrt(k / m - a * a)
    return F / k * (1 - np.exp(-a * t) * (np.cos(wd * t) + a / wd * np.sin(wd * t)))


def _line(ax, start):
    return next(ln for ln in ax.get_lines() if ln.get_label().startswith(start))


def test_step_info_plot_underdamped():
    m, r, k, F = 1.0, 0.8, 4.0, 2.0
    ax = plots.plot_step_info(osc.Oscillator(m, r, k), F)
    t, x = _line(ax, "x(t)").get_data()
    assert np.allclose(x, closed_form(t, m, r, k, F), atol=1e-13)
    zeta = r / (2 * math.sqrt(m * k))
    wd = math.sqrt(k / m - (r / (2 * m)) ** 2)
    tp, xp = (v[0] for v in _line(ax, "peak").get_data())
    assert tp == pytest.approx(math.pi / wd, rel=1e-14)
    assert xp == pytest.approx(F / k * (1 + math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2))))
    assert _line(ax, "peak").get_label() == "peak: $t_p$ = 1.6 s, overshoot 52.7 %"
    (t_lo, t_hi), levels = _line(ax, "rise").get_data()
    for level, at in zip((0.1, 0.9), (t_lo, t_hi), strict=True):
        root = brentq(lambda s, lv=level: closed_form(s, m, r, k) - lv / k, 0, math.pi / wd)
        assert at == pytest.approx(root, abs=2e-3)  # the lower crossing read off the grid
    assert levels == pytest.approx([0.1 * F / k, 0.9 * F / k])
    assert _line(ax, "$x_{ss}$").get_label() == "$x_{ss}$ = 0.5 m"
    assert t[-1] == pytest.approx(1.3 * osc.Oscillator(m, r, k).step_info().settling_time)


def test_step_info_plot_overdamped_and_undamped():
    ax = plots.plot_step_info(osc.Oscillator(1, 5, 4), t=(0, 10))
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert not any(lb.startswith("peak") for lb in labels)
    assert any(lb.startswith("settled") for lb in labels)
    ax = plots.plot_step_info(osc.Oscillator(1, 0, 4))
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert not any(lb.startswith("settled") for lb in labels)
    assert ax.get_lines()[0].get_data()[0][-1] == pytest.approx(10 * math.pi)


def test_step_info_plot_refuses_bad_input():
    with pytest.raises(TypeError, match="system must be an Oscillator"):
        plots.plot_step_info((1, 2, 3))
    with pytest.raises(ValueError, match="amplitude must be nonzero"):
        plots.plot_step_info(osc.Oscillator(1, 1, 1), 0)
    with pytest.raises(ValueError, match="settling must be below 1"):
        plots.plot_step_info(osc.Oscillator(1, 1, 1), settling=2)


def test_step_specs_curves():
    """The overshoot against zeta is the closed form; the settling time lies below the
    envelope estimate ln(1 / (0.02 sqrt(1 - zeta^2))) / zeta (the envelope bounds |e|)
    and above the last extremum outside the band, n pi / w_d."""
    zetas = np.array([0.05, 0.2, 0.4, 0.6, 0.8])
    over_ax, settle_ax = plots.plot_step_specs(zetas)
    _, over = over_ax.get_lines()[0].get_data()
    assert np.allclose(over, 100 * np.exp(-zetas * np.pi / np.sqrt(1 - zetas**2)), rtol=1e-12)
    _, ts = settle_ax.get_lines()[0].get_data()
    envelope = np.log(1 / (0.02 * np.sqrt(1 - zetas**2))) / zetas
    assert np.all(ts <= envelope * (1 + 1e-12))
    wd = np.sqrt(1 - zetas**2)
    n = np.floor(np.log(50) * wd / (zetas * np.pi))  # exp(-n zeta pi / w_d) >= 0.02
    assert np.all(ts >= n * np.pi / wd)
    assert settle_ax.get_yscale() == "log"


def test_step_specs_refuses_bad_zeta():
    with pytest.raises(ValueError, match="zeta must be damping ratios strictly between 0 and 1"):
        plots.plot_step_specs([0.5, 1.0])
