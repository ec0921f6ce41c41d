"""Hypothesis properties of the time responses: the ODE, initial conditions, superposition, shifts.

The expected values are the equation itself (``m x'' + r x' + k x = f``, checked with
central finite differences of ``response`` and ``velocity``), the initial conditions,
linearity, and for forces that start late the reference (tests/reference.py) at
the shifted times; none comes from our own output at another point.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference as ref
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from oscillation import Harmonic, Impulse, Oscillator, Pulse, Sampled, Step

# systems next to critical damping are built on purpose: their NearCriticalWarning is known
pytestmark = pytest.mark.filterwarnings("ignore::oscillation.model.NearCriticalWarning")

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
    m, r, k = system.floats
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
        st.sampled_from(
            ["impulse", "step", "pulse", "harmonic", "sampled"][: 5 if allow_harmonic else 3]
        )
    )
    at = draw(st.floats(0.0, 2.0)) * slow
    amp = draw(st.floats(-3.0, 3.0).filter(lambda v: abs(v) > 1e-3))
    if kind == "impulse":
        return Impulse(amp * system.floats[0] * fast, at=at)
    if kind == "step":
        return Step(amp * system.floats[2], at=at)
    if kind == "pulse":
        width = 10.0 ** draw(st.floats(-6, 0)) * slow
        return Pulse(amp * system.floats[0] * fast * width, width=width, at=at)
    if kind == "sampled":
        steps = draw(st.lists(st.floats(0.01, 1.0), min_size=1, max_size=6))
        times = at + slow * np.cumsum([0.0, *steps])
        assume(np.all(np.diff(times) > 0))
        values = draw(st.lists(st.floats(-1, 1), min_size=times.size, max_size=times.size))
        return Sampled(times, amp * system.floats[2] * np.array(values))
    w = w0 * 10.0 ** draw(st.floats(-1, 1))
    phase = draw(st.one_of(st.just(0.0), st.floats(-math.pi, math.pi)))
    kind = draw(st.sampled_from(["cos", "sin"]))
    return Harmonic(amp * system.floats[2], w, kind=kind, phase=phase)


def _events(force):
    out = []
    for term in force.terms:
        if isinstance(term, (Impulse, Step)):
            out.append(float(term.at))
        elif isinstance(term, Pulse):
            out += [float(term.at), float(term.at) + float(term.width)]
        elif isinstance(term, Sampled):
            out += term.times.tolist()  # kinks, and the jumps at both ends
    return out


@given(data=st.data())
def test_satisfies_the_equation_of_motion(data):
    """v = dx/dt and (f - r v - k x)/m = dv/dt, by central differences away from events."""
    system = data.draw(systems())
    force = data.draw(forces(system))
    m, r, k = system.floats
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
    # the differences' truncation error h^2 |x'''| / 6 has a term f'/m (and |x''''| one in
    # r f'/m^2): a sampled force's slope, steep next to the motion of a slow system
    slope = np.abs(force(t + h) - force(t - h)).max() / (2 * h)
    v_scale = vs + w * xs + slope / (m * w * w)
    a_scale = np.abs(acc).max() + w * vs + w * w * xs + slope / (m * w)
    # the floor: a relative tolerance means nothing for subnormal motions (v0 = 5e-324)
    assert np.all(np.abs(dx - v) <= 1e-5 * v_scale + 1e-300)
    assert np.all(np.abs(dv - acc) <= 1e-5 * a_scale + 1e-300)


@given(data=st.data())
def test_initial_conditions(data):
    """x(0) = x0 and x'(0) = v0 (plus strength/m for an impulse at t = 0)."""
    system = data.draw(systems())
    force = data.draw(forces(system))
    x0 = data.draw(st.floats(-2, 2))
    v0 = data.draw(st.floats(-2, 2)) * system.natural_frequency
    m = system.floats[0]
    jump = sum(
        float(f.strength) / m for f in force.terms if isinstance(f, Impulse) and float(f.at) == 0
    )
    scale = abs(x0) + abs(v0) / system.natural_frequency + abs(jump) / system.natural_frequency
    if isinstance(force, Harmonic):  # the steady-state size F0 |H(i w)| (inf only at r = 0, w0)
        gain = float(system.frequency_response(float(force.omega))[0])
        scale += abs(float(force.amplitude)) * (gain if math.isfinite(gain) else 0.0)
    assert abs(system.response(0.0, x0, v0, force) - x0) <= 1e-13 * scale + 1e-300
    w = system.natural_frequency
    assert abs(system.velocity(0.0, x0, v0, force) - v0 - jump) <= 1e-13 * scale * w + 1e-300


@given(data=st.data())
def test_superposition(data):
    """x[f1 + f2; x0, v0] = x[f1; x0, 0] + x[f2; 0, v0] and x[c f] = c x[f].

    Each side is within the accuracy bound of test_response.py, (1e-12 + 1e-15 w t) times
    the amplitude, of the true value (the phase w t of a harmonic force is rounded, so a
    sign change moves it); the two sides may differ by twice that bound."""
    system = data.draw(systems())
    f1 = data.draw(forces(system))
    f2 = data.draw(forces(system))
    x0 = data.draw(st.floats(-2, 2))
    v0 = data.draw(st.floats(-2, 2)) * system.natural_frequency
    fast, slow = _rates(system)
    t = np.linspace(0.0, 6.0 * slow, 50)
    w = max([fast] + [float(f.omega) for f in (f1 + f2).terms if isinstance(f, Harmonic)])
    rel = 2 * (1e-12 + 1e-15 * w * t.max())
    for fn in (system.response, system.velocity):
        total = fn(t, x0, v0, f1 + f2)
        parts = fn(t, x0, 0.0, f1) + fn(t, 0.0, v0, f2)
        scale = np.abs(fn(t, x0, 0.0, f1)).max() + np.abs(fn(t, 0.0, v0, f2)).max()
        assert np.all(np.abs(total - parts) <= rel * scale + 1e-300)
    c = data.draw(st.floats(-3, 3))
    for fn in (system.response, system.velocity):  # c * f scales the size: linearity
        scaled, plain = fn(t, force=c * f1), c * fn(t, force=f1)
        assert np.all(np.abs(scaled - plain) <= rel * np.abs(plain).max() + 1e-300)
    doubled = Impulse(1.0, at=0.0) + Impulse(1.0, at=0.0)
    assert np.allclose(
        system.response(t, force=doubled),
        2 * system.response(t, force=Impulse(1.0, at=0.0)),
        rtol=1e-14,
        atol=1e-300,
    )


def _described(force):
    """The reference's plain-tuple description of one of our forces (nothing of ours used)."""
    out = []
    for term in force.terms:
        if isinstance(term, Impulse):
            out.append(("impulse", float(term.at), float(term.strength)))
        elif isinstance(term, Step):
            out.append(("step", float(term.at), float(term.amplitude)))
        elif isinstance(term, Pulse):
            out.append(("pulse", float(term.at), float(term.width), float(term.strength)))
        else:  # F0 cos(wt + p) = F0 cos p cos(wt) - F0 sin p sin(wt); sin likewise
            f0, w, p = float(term.amplitude), float(term.omega), float(term.phase)
            c_part, s_part = (
                (f0 * math.cos(p), -f0 * math.sin(p))
                if term.kind == "cos"
                else (f0 * math.sin(p), f0 * math.cos(p))
            )
            out += [("harmonic", c_part, w, "cos"), ("harmonic", s_part, w, "sin")]
    return out


def _matches_reference_late(system, force, at, taus):
    """x and x' at t = at + tau against the reference, within the bound of test_response.py:
    (1e-12 + 1e-15 w t) * amplitude, the amplitude being the largest reference value over
    the sampled times (two fixed ones among them, a slow time scale apart, so that it is
    never the size of a near-zero sample alone)."""
    fast, slow = _rates(system)
    t = np.array(sorted({at + tau for tau in taus} | {at + 0.37 * slow, at + 1.3 * slow}))
    xr, vr = ref.states(system.floats, t.tolist(), force=_described(force))
    for fn, expected in ((system.response, np.array(xr)), (system.velocity, np.array(vr))):
        got = fn(t, force=force)
        bound = (1e-12 + 1e-15 * fast * t) * np.abs(expected).max()
        assert np.all(np.abs(got - expected) <= bound), (fn.__name__, t, got, expected)


@settings(max_examples=60)
@given(data=st.data())
def test_impulse_time_shift(data):
    """An impulse at T: exactly zero before T, and after it the reference at T + tau."""
    system = data.draw(systems())
    m = system.floats[0]
    fast, slow = _rates(system)
    at = data.draw(st.floats(0.0, 3.0)) * slow
    strength = data.draw(st.floats(0.1, 3.0)) * m * fast
    taus = [tau * slow for tau in data.draw(st.lists(st.floats(0.0, 5.0), min_size=1, max_size=4))]
    shifted = Impulse(strength, at=at)
    _matches_reference_late(system, shifted, at, taus)
    before = np.linspace(0.0, at, 5)
    before = before[before < at]
    assert np.all(system.response(before, force=shifted) == 0.0)
    assert np.all(system.velocity(before, force=shifted) == 0.0)


@settings(max_examples=60)
@given(data=st.data())
def test_pulse_and_step_time_shift(data):
    """Steps, pulses and blows starting at T: the reference at T + tau, zero before T.

    The sampled times include both edges of a pulse and points just after them."""
    system = data.draw(systems())
    force0 = data.draw(forces(system, allow_harmonic=False))
    _, slow = _rates(system)
    at = data.draw(st.floats(0.0, 3.0)) * slow
    shifted = type(force0)(**{**force0.__dict__, "at": at})
    taus = [tau * slow for tau in data.draw(st.lists(st.floats(0.0, 6.0), min_size=1, max_size=3))]
    if isinstance(shifted, Pulse):
        width = float(shifted.width)
        taus += [width, 0.5 * width, width * (1 + 1e-9)]
    _matches_reference_late(system, shifted, at, taus)
    before = np.linspace(0.0, at, 4)
    before = before[before < at]
    assert np.all(system.response(before, force=shifted) == 0.0)
