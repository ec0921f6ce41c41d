"""The pulse tending to the impulse: the responses against the paper's closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

import oscillation as osc
from oscillation.convergence import pulse_errors, pulse_responses


def test_impulse_response_is_the_papers_and_the_errors_shrink():
    # The paper's Dirac response of m = 1, r = 3, k = 1 to 5 delta(t - pi):
    # sqrt(5) (e^{(-3+sqrt5)(t-pi)/2} - e^{-(3+sqrt5)(t-pi)/2}) for t >= pi.
    widths = [1.0, 0.1, 0.01]
    out = pulse_responses(osc.Oscillator(1, 3, 1), math.pi, widths, 5, num=4001)
    assert out.t[0] == 0.0
    assert out.t[-1] == pytest.approx(5 * math.pi)  # the default t_max, 5 at
    s5, tau = math.sqrt(5), np.clip(out.t - math.pi, 0, None)
    paper = np.where(
        out.t >= math.pi, s5 * (np.exp((-3 + s5) * tau / 2) - np.exp(-(3 + s5) * tau / 2)), 0.0
    )
    assert np.allclose(out.impulse, paper, atol=1e-9)
    for xp, err in zip(out.pulses, out.errors, strict=True):
        assert err == pytest.approx(np.max(np.abs(xp - paper)), abs=1e-9)
    assert np.all(np.diff(out.errors) < 0)
    assert np.array_equal(pulse_errors(osc.Oscillator(1, 3, 1), math.pi, widths, 5), out.errors)


def test_default_span_without_a_delay():
    assert pulse_responses(osc.Oscillator(1, 1, 1), 0.0, [0.1], num=11).t[-1] == 15.0


def test_bad_input():
    with pytest.raises(ValueError, match="widths"):
        pulse_errors(osc.Oscillator(1, 3, 1), math.pi, [0.1, 0.0])
    with pytest.raises(TypeError, match="system must be an Oscillator"):
        pulse_errors((1, 3, 1), math.pi, [0.1])
