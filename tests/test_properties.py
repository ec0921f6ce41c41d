"""Hypothesis properties of the time responses: the ODE, initial conditions, superposition, shifts.

The expected values are the equation itself (``m x'' + r x' + k x = f``, checked with
central finite differences of ``response`` and ``velocity``), the initial conditions,
linearity and time invariance; none comes from our own output at another point.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import assume, given
from hypothesis import strategies as st

from oscillation import Harmonic, Impulse, Oscillator, Pulse, Step

log_mk = st.floats(-3, 4)  # m, k in [1e-3, 1e4]
zetas = st.one_of(st.just(0.0), st.just(1.0), st.floats(-6, 3).map(lambda e: 10.0**e))


@st.composite
def systems(draw):
    m = 10.0 ** draw(log_mk)
    k = 10.0 ** draw(log_mk)
    zeta = draw(zetas)
    r = 2.0 * zeta * math.sqrt(m * k)
    return Oscillator(m, r, k)


def _rates(system):
    """(fastest rate, slowest time scale) of the free motion."""
    m, r, k = system._floats
    w0 = math.sqrt(k / m)
    a = r / (2 * m)
    if a > w0:
        g = math.sqrt((a - w0) * (a + w0))
        return a + g, (a + g) / (w0 * w0)
    return w0, 2 * math.pi / w0


@st.composite
def forces(draw, system, allow_harmonic=True):
    fast, slow = _rates(system)
    w0 = system.natural_frequency
    kind = draw(
        st.sampled_from(["impulse", "step", "pulse", "harmonic"][: 4 if allow_harmonic else 3])
    )
    at = draw(st.floats(0.0, 2.0)) * slow
    amp = draw(st.floats(-3.0, 3.0).filter(lambda v: abs(v) > 1e-3))
    if kind == "impulse":
        return Impulse(at, amp * system._floats[0] * fast)
    if kind == "step":
        return Step(at, amp * system._floats[2])
    if kind == "pulse":
        width = 10.0 ** draw(st.floats(-6, 0)) * slow
        return Pulse(at, width, amp * system._floats[0] * fast * width)
    w = w0 * 10.0 ** draw(st.floats(-1, 1))
    return Harmonic(amp * system._floats[2], w, draw(st.sampled_from(["cos", "sin"])))


def _events(force):
    out = []
    for term in force.terms:
        if isinstance(term, (Impulse, Step)):
            out.append(float(term.at))
        elif isinstance(term, Pulse):
            out += [float(term.at), float(term.at) + float(term.width)]
    return out


@given(data=st.data())
def test_satisfies_the_equation_of_motion(data):
    """v = dx/dt and (f - r v - k x)/m = dv/dt, by central differences away from events."""
    system = data.draw(systems())
    force = data.draw(forces(system))
    m, r, k = system._floats
    fast, slow = _rates(system)
    w = max(fast, float(getattr(force, "omega", 0.0)))
    h = 1e-3 / w
    x0 = data.draw(st.floats(-2, 2))
    v0 = data.draw(st.floats(-2, 2)) * system.natural_frequency
    t = np.array(data.draw(st.lists(st.floats(0.0, 5.0), min_size=3, max_size=8))) * slow
    events = _events(force)
    t = np.array([s for s in t if s >= 2 * h and all(abs(s - e) > 4 * h for e in events)])
    assume(t.size > 0)
    x = system.response(t, x0, v0, force)
    v = system.velocity(t, x0, v0, force)
    dx = (system.response(t + h, x0, v0, force) - system.response(t - h, x0, v0, force)) / (2 * h)
    dv = (system.velocity(t + h, x0, v0, force) - system.velocity(t - h, x0, v0, force)) / (2 * h)
    acc = (force(t) - r * v - k * x) / m
    grid = np.linspace(0.0, t.max() + h, 400)
    xs = np.abs(system.response(grid, x0, v0, force)).max()
    vs = np.abs(system.velocity(grid, x0, v0, force)).max()
    v_scale = vs + w * xs
    a_scale = np.abs(acc).max() + w * vs + w * w * xs
    assert np.all(np.abs(dx - v) <= 1e-5 * v_scale)
    assert np.all(np.abs(dv - acc) <= 1e-5 * a_scale)


@given(data=st.data())
def test_initial_conditions(data):
    """x(0) = x0 and x'(0) = v0 (plus strength/m for an impulse at t = 0)."""
    system = data.draw(systems())
    force = data.draw(forces(system))
    x0 = data.draw(st.floats(-2, 2))
    v0 = data.draw(st.floats(-2, 2)) * system.natural_frequency
    m = system._floats[0]
    jump = sum(
        float(f.strength) / m for f in force.terms if isinstance(f, Impulse) and float(f.at) == 0
    )
    scale = abs(x0) + abs(v0) / system.natural_frequency + abs(jump) / system.natural_frequency
    if isinstance(force, Harmonic):  # the steady-state size F0 |H(i w)| (inf only at r = 0, w0)
        gain = float(system.frequency_response(float(force.omega))[0])
        scale += abs(float(force.amplitude)) * (gain if math.isfinite(gain) else 0.0)
    assert abs(system.response(0.0, x0, v0, force) - x0) <= 1e-13 * scale
    w = system.natural_frequency
    assert abs(system.velocity(0.0, x0, v0, force) - v0 - jump) <= 1e-13 * scale * w


@given(data=st.data())
def test_superposition(data):
    """x[f1 + f2; x0, v0] = x[f1; x0, 0] + x[f2; 0, v0] and x[c f] = c x[f]."""
    system = data.draw(systems())
    f1 = data.draw(forces(system))
    f2 = data.draw(forces(system))
    x0 = data.draw(st.floats(-2, 2))
    v0 = data.draw(st.floats(-2, 2)) * system.natural_frequency
    _, slow = _rates(system)
    t = np.linspace(0.0, 6.0 * slow, 50)
    for fn in (system.response, system.velocity):
        total = fn(t, x0, v0, f1 + f2)
        parts = fn(t, x0, 0.0, f1) + fn(t, 0.0, v0, f2)
        scale = np.abs(fn(t, x0, 0.0, f1)).max() + np.abs(fn(t, 0.0, v0, f2)).max()
        assert np.all(np.abs(total - parts) <= 1e-12 * scale + 1e-300)
    doubled = Impulse(0.0, 1.0) + Impulse(0.0, 1.0)
    assert np.allclose(
        system.response(t, force=doubled),
        2 * system.response(t, force=Impulse(0.0, 1.0)),
        rtol=1e-14,
        atol=1e-300,
    )


@given(data=st.data())
def test_impulse_time_shift(data):
    """An impulse at T: zero before T, and x(T + tau) = x_{impulse at 0}(tau) = phi1(tau) S/m."""
    system = data.draw(systems())
    m = system._floats[0]
    fast, slow = _rates(system)
    at = data.draw(st.floats(0.0, 3.0)) * slow
    strength = data.draw(st.floats(0.1, 3.0)) * m * fast
    tau = np.array(data.draw(st.lists(st.floats(0.0, 5.0), min_size=1, max_size=6))) * slow
    shifted = Impulse(at, strength)
    t = at + tau
    tau = t - at  # the times the shifted force sees, exactly
    w = fast
    for fn in (system.response, system.velocity):
        late = fn(t, force=shifted)
        early = fn(tau, force=Impulse(0.0, strength))
        free = fn(tau, 0.0, strength / m)  # an impulse at 0 is a velocity kick
        scale = np.abs(fn(np.linspace(0, 5 * slow, 200), force=Impulse(0.0, strength))).max()
        tol = (1e-12 + 1e-15 * w * t) * scale
        assert np.all(np.abs(late - early) <= tol)
        assert np.all(np.abs(early - free) <= tol)
    before = np.linspace(0.0, at, 5)
    before = before[before < at]
    assert np.all(system.response(before, force=shifted) == 0.0)
    assert np.all(system.velocity(before, force=shifted) == 0.0)


@given(data=st.data())
def test_pulse_and_step_time_shift(data):
    """Steps and pulses starting at T are the same responses shifted by T."""
    system = data.draw(systems())
    force0 = data.draw(forces(system, allow_harmonic=False))
    _, slow = _rates(system)
    at = data.draw(st.floats(0.0, 3.0)) * slow
    shifted = type(force0)(**{**force0.__dict__, "at": at})
    unshifted = type(force0)(**{**force0.__dict__, "at": 0.0})
    tau = np.linspace(0.0, 6.0 * slow, 40)
    t = at + tau
    tau = t - at
    for fn in (system.response, system.velocity):
        late = fn(t, force=shifted)
        early = fn(tau, force=unshifted)
        scale = np.abs(early).max()
        # a time shift of one rounding of at + tau: the fastest rate times eps * t
        fast, _ = _rates(system)
        tol = (1e-12 + 1e-15 * fast * t) * scale
        if isinstance(force0, Pulse):  # the pulse edges: t - at may round across them
            tol = np.where(np.abs(tau - float(force0.width)) < 1e-12 * t + 1e-300, np.inf, tol)
        assert np.all(np.abs(late - early) <= tol)
