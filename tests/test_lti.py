"""python-control agrees with our closed forms: frequency, impulse, initial and forced responses.

python-control is the independent tool here: its responses are computed by its own
discretisation / state-space machinery, not by our formulas.
"""

from __future__ import annotations

import numpy as np
import pytest

from oscillation import Impulse, Oscillator, Step

control = pytest.importorskip("control")

PARAMS = [(1.0, 0.25, 4.0), (1.0, 2.0, 1.0), (2.0, 7.0, 1.5), (1.0, 0.0, 1.0)]


def _physical_ss(m, r, k):
    """State (x, v): the same equations written by hand for python-control."""
    return control.ss([[0.0, 1.0], [-k / m, -r / m]], [[0.0], [1.0 / m]], [[1.0, 0.0]], [[0.0]])


@pytest.mark.parametrize("params", PARAMS)
def test_to_control_is_the_transfer_function(params):
    """1 / (m s^2 + r s + k): numerator [1], denominator [m, r, k] (the definition)."""
    tf = Oscillator(*params).to_control()
    assert isinstance(tf, control.TransferFunction)
    assert tf.num[0][0].tolist() == [1.0]
    assert tf.den[0][0].tolist() == list(params)


@pytest.mark.parametrize("params", PARAMS)
def test_frequency_response_agrees(params):
    """control.frequency_response of to_control() is our (|H|, arg H)."""
    system = Oscillator(*params)
    w = np.geomspace(0.05, 20, 100)  # avoids w0 = 1, where python-control divides by 0
    resp = control.frequency_response(system.to_control(), w)
    mag, phase = system.frequency_response(w)
    assert np.allclose(mag, np.squeeze(resp.magnitude), rtol=1e-11)
    assert np.allclose(phase, np.unwrap(np.squeeze(resp.phase)), rtol=0, atol=1e-11)


@pytest.mark.parametrize("params", PARAMS)
def test_impulse_response_agrees(params):
    """control.impulse_response of 1/(m s^2 + r s + k) is our Impulse(0, 1) response."""
    system = Oscillator(*params)
    t = np.linspace(0, 15, 301)
    resp = control.impulse_response(system.to_control(), T=t)
    ours = system.response(t, force=Impulse(1, at=0))
    assert np.allclose(ours, np.squeeze(resp.outputs), rtol=0, atol=1e-9)


@pytest.mark.parametrize("params", PARAMS)
def test_initial_response_agrees(params):
    """control.initial_response of the hand-written state space from (x0, v0)."""
    system = Oscillator(*params)
    t = np.linspace(0, 15, 301)
    resp = control.initial_response(_physical_ss(*params), T=t, X0=[1.5, -0.5])
    ours = system.response(t, x0=1.5, v0=-0.5)
    assert np.allclose(ours, np.squeeze(resp.outputs), rtol=0, atol=1e-9)


@pytest.mark.parametrize("params", PARAMS)
def test_step_response_agrees(params):
    """A unit force from t = 0: control.forced_response with u = 1 (exact for constant u)."""
    system = Oscillator(*params)
    t = np.linspace(0, 15, 301)
    resp = control.forced_response(_physical_ss(*params), T=t, U=np.ones_like(t))
    ours = system.response(t, force=Step(1, at=0))
    assert np.allclose(ours, np.squeeze(resp.outputs), rtol=0, atol=1e-9)


def test_to_control_rejects_non_oscillator():
    """A clear TypeError naming system (bad input names the parameter)."""
    from oscillation.lti import to_control

    with pytest.raises(TypeError, match="system must be an Oscillator"):
        to_control((1, 2, 3))


@pytest.mark.parametrize("params", PARAMS)
def test_state_space_has_the_states_x_and_v(params):
    """to_control("ss") is the (x, v) model by hand; its response is the package's x(t)."""
    m, r, k = params
    system = Oscillator(*params)
    ss = system.to_control("ss")
    assert isinstance(ss, control.StateSpace)
    by_hand = _physical_ss(m, r, k)
    for name in "ABCD":
        assert np.array_equal(getattr(ss, name), getattr(by_hand, name)), name
    assert (ss.input_labels, ss.output_labels, ss.state_labels) == (["f"], ["x"], ["x", "v"])
    t = np.linspace(0, 10, 201)
    initial = control.initial_response(ss, t, X0=[1.5, -0.5])  # python-control's own solver
    assert np.allclose(initial.outputs, system.response(t, x0=1.5, v0=-0.5), atol=1e-8)
    den = control.ss2tf(ss).den[0][0]
    assert np.allclose(den / den[0], [1.0, r / m, k / m])  # the same poles as 1/(m s^2 + r s + k)


def test_to_control_refuses_another_form():
    with pytest.raises(ValueError, match="form must be 'tf' or 'ss', got 'zpk'"):
        Oscillator(1, 1, 1).to_control("zpk")
