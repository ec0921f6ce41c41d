"""Energies of the motion against independent formulas; the checks of their input."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

import oscillation as osc
from oscillation import plots
from oscillation.energy import energies


def test_free_undamped_conserves_half_k_x0_squared():
    # m = 1, k = 4, r = 0, from x0 = 2 at rest: x = 2 cos 2t, v = -4 sin 2t (closed form).
    t = np.linspace(0, 10, 2001)
    e = energies(osc.Oscillator(1, 0, 4), t, x0=2)
    assert np.allclose(e["potential"], 0.5 * 4 * (2 * np.cos(2 * t)) ** 2, atol=1e-12)
    assert np.allclose(e["kinetic"], 0.5 * (4 * np.sin(2 * t)) ** 2, atol=1e-12)
    assert np.allclose(e["kinetic"] + e["potential"], 0.5 * 4 * 2**2, atol=1e-12)
    assert np.all(e["dissipated"] == 0)
    assert np.all(e["work"] == 0)


def test_dissipated_energy_of_critical_damping_is_the_integral_of_r_v_squared():
    # m = k = 1, r = 2, x0 = 2: x = 2 (1 + t) e^-t, so v = -2 t e^-t; mpmath integrates r v^2.
    t = np.linspace(0, 8, 16001)
    e = energies(osc.Oscillator(1, 2, 1), t, x0=2)
    mpmath.mp.dps = 30
    for big_t in (0.5, 1.0, 3.0, 8.0):
        exact = mpmath.quad(lambda s: 2 * (-2 * s * mpmath.exp(-s)) ** 2, [0, big_t])
        i = int(np.flatnonzero(t == big_t)[0])
        assert e["dissipated"][i] == pytest.approx(float(exact), abs=1e-7)
    # and in all, the initial energy k x0^2 / 2 = 2 is what is kinetic, potential or gone
    assert np.allclose(e["kinetic"] + e["potential"] + e["dissipated"], 2.0, atol=1e-6)


def test_energy_balance_with_a_force_and_with_a_blow():
    t = np.linspace(0, 20, 40001)
    force = osc.Harmonic(2, 2)
    e = energies(osc.Oscillator(1, 0.25, 4), t, force=force)
    assert np.allclose(e["kinetic"] + e["potential"] + e["dissipated"], e["work"], atol=1e-5)
    # A blow 5 delta(t - pi) on a mass at rest gives it m v^2 / 2 = 12.5 J at once.
    e = energies(osc.Oscillator(1, 3, 1), t, force=osc.Impulse(5, at=math.pi))
    assert np.allclose(e["work"][t >= math.pi], 12.5)
    assert np.allclose(e["kinetic"] + e["potential"] + e["dissipated"], e["work"], atol=1e-3)


def test_energy_of_two_blows():
    # m = k = 1, r = 0, at rest, blows of 1 at t = 1 and t = 2: x = sin(t - 1) + sin(t - 2)
    # after both. The first blow does work 1/2; the second meets v = cos 1 and leaves
    # cos 1 + 1, so it does 1 * (cos 1 + (cos 1 + 1)) / 2; in all 1 + cos 1 = (x^2 + v^2)/2.
    t = np.linspace(0, 4, 4001)
    force = osc.Impulse(1, at=2) + osc.Impulse(1, at=1)  # out of time order on purpose
    e = energies(osc.Oscillator(1, 0, 1), t, force=force)
    assert np.all(e["work"][t < 1] == 0)
    assert np.allclose(e["work"][(t >= 1) & (t < 2)], 0.5)
    assert np.allclose(e["work"][t >= 2], 1 + math.cos(1))
    late = t > 2
    x = np.sin(t[late] - 1) + np.sin(t[late] - 2)
    v = np.cos(t[late] - 1) + np.cos(t[late] - 2)
    assert np.allclose(e["kinetic"][late] + e["potential"][late], (x**2 + v**2) / 2)
    assert np.allclose(e["kinetic"] + e["potential"], e["work"], atol=1e-9)
    assert np.all(e["dissipated"] == 0)


def test_repeated_times_are_allowed():
    t = np.array([0.0, 0.5, 0.5, 1.0])
    e = energies(osc.Oscillator(1, 1, 1), t, x0=1)
    assert e["dissipated"][1] == e["dissipated"][2]
    assert np.all(np.diff(e["dissipated"]) >= 0)


@pytest.mark.parametrize(
    ("t", "message"),
    [
        ([0.0, 2.0, 1.0], r"t must be sorted \(non-decreasing\), got t\[2\] = 1.0 after 2.0"),
        ([0.5, 1.0], r"t must start at 0, got t\[0\] = 0.5"),
        ([[0.0, 1.0]], r"t must be a non-empty 1-D sequence of times, got shape \(1, 2\)"),
        ([], r"got shape \(0,\)"),
        (0.0, r"got shape \(\)"),
        ([0.0, math.nan], r"t must be finite, got t\[1\] = nan"),
    ],
)
def test_bad_times_are_a_value_error_naming_t(t, message):
    with pytest.raises(ValueError, match=message):
        energies(osc.Oscillator(1, 0.5, 1), t, x0=1)


def test_not_a_system_is_a_type_error():
    with pytest.raises(TypeError, match=r"system must be an Oscillator, got \(1, 2, 3\)"):
        energies((1, 2, 3), [0.0, 1.0])
    with pytest.raises(TypeError, match="system must be an Oscillator"):
        plots.plot_energy((1, 2, 3))


def test_the_numeric_modules_and_the_picture_packages_load_numpy_only():
    import json
    import subprocess
    import sys

    code = (
        "import sys, json, numpy as np, oscillation as osc\n"
        "from oscillation import animation, convergence, energy, plots\n"
        "energy.energies(osc.Oscillator(1, 1, 1), np.linspace(0, 1, 5), x0=1)\n"
        "convergence.pulse_errors(osc.Oscillator(1, 3, 1), 1.0, [0.1])\n"
        "print(json.dumps(sorted(sys.modules)))"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    modules = json.loads(out.stdout.strip().splitlines()[-1])
    heavy = ("sympy", "matplotlib", "scipy", "control")
    assert [m for m in modules if m.split(".")[0] in heavy] == []


# -- the Energy result of energy() and Oscillator.energy ---------------------------------------
def test_energy_balance_from_an_initial_state_under_a_force():
    # initial energy by hand: m v0^2/2 + k x0^2/2 = 2 * 0.25 / 2 + 3 * 1.5^2 / 2 = 3.625
    t = np.linspace(0, 20, 40001)
    system = osc.Oscillator(2, 0.3, 3)
    e = system.energy(t, x0=1.5, v0=-0.5, force=osc.Harmonic(2, 1.3))
    assert isinstance(e, osc.energy.Energy)
    assert e.initial == 3.625
    assert np.array_equal(e.t, t)
    assert np.abs(e.balance).max() < 1e-5
    assert np.array_equal(e.total, e.kinetic + e.potential)
    parts = energies(system, t, x0=1.5, v0=-0.5, force=osc.Harmonic(2, 1.3))
    for name, values in parts.items():
        assert np.array_equal(getattr(e, name), values)
    with pytest.raises(AttributeError):
        e.initial = 0.0


def test_energy_of_a_blow_at_zero_counts_from_the_state_before_it():
    # x0 = 1, v0 = 0.5 just before a blow 2 delta(t) (m = 1): it leaves v = 2.5, doing the
    # work (2.5^2 - 0.5^2)/2 = 3 at once; the initial energy is that of the state before
    t = np.linspace(0, 10, 20001)
    e = osc.Oscillator(1, 0.5, 1).energy(t, x0=1, v0=0.5, force=osc.Impulse(2))
    assert e.initial == 0.5 * 0.5**2 + 0.5 * 1**2
    assert e.work[0] == pytest.approx(3.0, rel=1e-15)
    assert e.kinetic[0] == pytest.approx(0.5 * 2.5**2, rel=1e-15)
    assert np.abs(e.balance).max() < 1e-6


def test_energy_checks_its_times_and_system():
    with pytest.raises(ValueError, match=r"t must start at 0, got t\[0\] = 1.0"):
        osc.Oscillator(1, 0.5, 1).energy([1.0, 2.0])
    with pytest.raises(TypeError, match="system must be an Oscillator"):
        osc.energy.energy((1, 2, 3), [0.0, 1.0])
    with pytest.raises(TypeError, match="x0 must be a real number"):
        osc.Oscillator(1, 0.5, 1).energy([0.0, 1.0], x0="1")


# -- dissipated and work exact on any grid (the grid only says where values are reported) ----
def test_dissipated_on_a_coarse_grid_is_the_integral_of_r_v_squared():
    # m = 2, r = 0.5, k = 3 from x0 = 1 at rest, underdamped: with a = r / 2m and
    # w = sqrt(k/m - a^2), x = e^-at (cos wt + a/w sin wt), so v = -(k/m)/w e^-at sin wt.
    # mpmath integrates r v^2 at 30 digits (the trapezoid on [0, 5, 10] gave 0.061 J at 10).
    m, r, k = 2, 0.5, 3
    e = osc.Oscillator(m, r, k).energy([0, 5, 10], x0=1)
    with mpmath.workdps(30):
        a = mpmath.mpf(r) / (2 * m)
        w = mpmath.sqrt(mpmath.mpf(k) / m - a**2)

        def power(s):
            return r * ((k / mpmath.mpf(m)) / w * mpmath.exp(-a * s) * mpmath.sin(w * s)) ** 2

        first, second = mpmath.quad(power, [0, 2.5, 5]), mpmath.quad(power, [5, 7.5, 10])
        exact = [0, first, first + second]
    assert float(exact[2]) == pytest.approx(1.385, abs=5e-4)  # at t = 10
    assert np.abs(e.dissipated - np.array(exact, dtype=float)).max() < 1e-12 * e.initial
    assert np.abs(e.balance).max() < 1e-12 * e.initial


def _free_state(m, r, k, x0, v0, t):
    """(x, v) of the free motion by hand at 40 digits: x = c1 e^{s1 t} + c2 e^{s2 t}
    (complex roots when underdamped), or (x0 + (v0 + a x0) t) e^{-a t} at critical."""
    m, r, k, x0, v0, t = (mpmath.mpf(q) for q in (m, r, k, x0, v0, t))
    a = r / (2 * m)
    d = r * r - 4 * m * k
    if d == 0:
        c = v0 + a * x0
        return (x0 + c * t) * mpmath.exp(-a * t), (c - a * (x0 + c * t)) * mpmath.exp(-a * t)
    root = mpmath.sqrt(mpmath.mpc(d)) / (2 * m)
    s1, s2 = -a + root, -a - root
    c1 = (v0 - s2 * x0) / (s1 - s2)
    c2 = x0 - c1
    x = c1 * mpmath.exp(s1 * t) + c2 * mpmath.exp(s2 * t)
    v = c1 * s1 * mpmath.exp(s1 * t) + c2 * s2 * mpmath.exp(s2 * t)
    return mpmath.re(x), mpmath.re(v)


@pytest.mark.parametrize(
    ("params", "times"),
    [
        ((2, 0.5, 3), [0, 5, 10]),  # the coarse grid
        ((1, 0.01, 100), [0, 0.05, 300, 1000]),  # light damping, a long span
        ((1, 30, 2), [0, 0.01, 1, 40]),  # heavy damping: a fast and a slow decay
        ((1, 2, 1), [0, 3, 8]),  # critical
        ((1, 2 + 1e-9, 1), [0, 3, 8]),  # near critical, overdamped
        ((1, 2 - 1e-9, 1), [0, 3, 8]),  # near critical, underdamped
    ],
)
def test_dissipated_of_free_motion_is_what_the_energy_lost(params, times):
    # Without a force, dissipated(t) = initial - kinetic(t) - potential(t) exactly; the
    # state comes from the hand formula of _free_state at 40 digits.
    m, r, k = params
    e = osc.Oscillator(m, r, k).energy(times, x0=1, v0=-0.5)
    with mpmath.workdps(40):
        initial = mpmath.mpf(m) * 0.25 / 2 + mpmath.mpf(k) / 2
        lost = []
        for b in times:
            x, v = _free_state(m, r, k, 1, -0.5, b)
            lost.append(float(initial - m * v * v / 2 - k * x * x / 2))
    assert np.abs(e.dissipated - lost).max() < 1e-12 * e.initial
    assert np.all(e.work == 0)


def _reference(params, force, times, x0=0.0, v0=0.0):
    """``solve_ivp`` (DOP853, rtol 1e-12) of the augmented system ``(x, v, E_diss, W)``,
    ``E_diss' = r v^2``, ``W' = f v``, piece by piece between the force's knots (the force
    evaluated inside each piece); each impulse J makes v jump by J/m and adds
    J (v- + v+)/2 to W. Fully independent of the package's responses."""
    from scipy.integrate import solve_ivp

    m, r, k = params
    blows = [(float(b.at), float(b.strength)) for b in force.impulses]
    knots = {b for b, _ in blows}
    for term in force.terms:
        if isinstance(term, (osc.Step, osc.Ramp)):
            knots.add(float(term.at))
        elif isinstance(term, osc.Pulse):
            knots |= {float(term.at), float(term.at) + float(term.width)}
        elif isinstance(term, osc.Sampled):
            knots |= set(term.times.tolist())
    end = float(times[-1])
    edges = sorted({0.0, end} | {b for b in knots if 0 < b < end})
    times = np.asarray(times, dtype=float)
    out = np.empty((4, times.size))
    state = np.array([x0, v0, 0.0, 0.0])
    for i, lo in enumerate(edges):
        for at, j in blows:
            if at == lo:
                before = state[1]
                state[1] += j / m
                state[3] += j * (before + state[1]) / 2
        out[:, times == lo] = state[:, None]
        if i + 1 == len(edges):
            break
        hi = edges[i + 1]
        inside = (times > lo) & (times < hi)
        inner = (np.nextafter(lo, hi), np.nextafter(hi, lo))

        def rhs(s, y, inner=inner):
            f = float(force(min(max(s, inner[0]), inner[1])))
            return [y[1], (f - r * y[1] - k * y[0]) / m, r * y[1] ** 2, f * y[1]]

        sol = solve_ivp(
            rhs, (lo, hi), state, method="DOP853", t_eval=[*times[inside], hi],
            rtol=1e-12, atol=1e-15,
        )  # fmt: skip
        out[:, inside] = sol.y[:, :-1]
        state = sol.y[:, -1]
    return out


FORCED = [
    ((1, 0.25, 4), osc.Harmonic(2, 2), [0, 5, 10]),  # light damping at resonance
    ((2, 16, 800), osc.Harmonic(1, 1, kind="sin"), [0, 1]),  # the system
    ((1, 30, 2), osc.Harmonic(3, 7, phase=0.4), [0, 0.3, 6]),  # heavy damping
    ((1, 2 + 1e-9, 1), osc.Step(2, at=0.5) - osc.Step(2, at=3.25), [0, 5, 10]),  # near crit
    ((1, 0.3, 2), osc.Ramp(0.5, at=1) - osc.Ramp(0.5, at=2), [0, 4, 9]),
    ((1, 0.3, 2), osc.Pulse(2, width=0.3, at=1.1), [0, 1.2, 5]),  # a report inside the pulse
    ((1, 0.3, 2), osc.Impulse(2, at=1) + osc.Impulse(-1, at=4), [0, 1, 4, 10]),
    ((3, 1, 5), osc.Sampled([0.5, 1, 2.5, 3], [1, -2, 0.5, 2]), [0, 2, 7]),
    ((1, 0.4, 3), osc.Harmonic(1, 1.5) + osc.Impulse(1, at=2) + osc.Step(-1, at=6), [0, 10]),
]


@pytest.mark.slow  # an augmented solve_ivp at rtol 1e-12 per case: about a second each
@pytest.mark.parametrize(("params", "force", "times"), FORCED)
def test_dissipated_and_work_against_the_augmented_ode(params, force, times):
    ref = _reference(params, force, times, x0=0.5, v0=0.25)
    e = osc.Oscillator(*params).energy(times, x0=0.5, v0=0.25, force=force)
    scale = max(e.initial, np.abs(ref[2]).max(), np.abs(ref[3]).max())
    assert np.abs(e.dissipated - ref[2]).max() < 1e-11 * scale
    assert np.abs(e.work - ref[3]).max() < 1e-11 * scale
    assert np.abs(e.balance).max() < 1e-12 * scale


@pytest.mark.parametrize(("params", "force", "times"), FORCED)
def test_a_coarse_grid_reports_what_a_fine_grid_does(params, force, times):
    fine = np.union1d(np.linspace(0, times[-1], 2001), times)
    system = osc.Oscillator(*params)
    coarse = system.energy(times, x0=0.5, v0=0.25, force=force)
    dense = system.energy(fine, x0=0.5, v0=0.25, force=force)
    scale = max(coarse.initial, np.abs(dense.dissipated).max(), np.abs(dense.work).max())
    at = np.searchsorted(fine, times)
    assert np.abs(coarse.dissipated - dense.dissipated[at]).max() < 1e-12 * scale
    assert np.abs(coarse.work - dense.work[at]).max() < 1e-12 * scale
    assert np.abs(dense.balance).max() < 1e-12 * scale


def test_work_of_a_harmonic_force_by_quad_of_a_cross_checked_velocity():
    # The integrand f v uses the package's velocity, first checked against the Arb
    # reference (tests/reference.py) at 9 points; scipy's quad integrates it with a tiny
    # epsabs on each second, the ten parts added by math.fsum.
    from reference import states
    from scipy.integrate import quad

    system, force = osc.Oscillator(1, 0.25, 4), osc.Harmonic(2, 2)
    probe = np.linspace(0, 10, 9)
    _, vs = states((1, 0.25, 4), probe.tolist(), force=[("harmonic", 2.0, 2.0, "cos")])
    assert np.abs(system.velocity(probe, force=force) - vs).max() < 1e-12 * max(map(abs, vs))

    def power(s):
        return 2 * math.cos(2 * s) * float(system.velocity(s, force=force))

    parts = [quad(power, a, a + 1, epsabs=1e-13, epsrel=1e-13) for a in range(10)]
    exact = math.fsum(value for value, _ in parts)
    assert max(error for _, error in parts) < 1e-12
    e = system.energy([0, 10], force=force)
    assert e.work[-1] == pytest.approx(exact, rel=1e-12)


def test_a_callable_force_agrees_with_the_same_force_as_a_class():
    # The issue: a lambda raised AttributeError ('function' object has no attribute
    # 'terms'). Its energies now come from quad of solve_ivp's velocity (rtol 1e-10).
    system, t = osc.Oscillator(2, 16, 800), np.linspace(0, 1, 11)
    numeric = system.energy(t, force=lambda s: math.sin(s))
    exact = system.energy(t, force=osc.Harmonic(1, 1, kind="sin"))
    scale = max(np.abs(exact.work).max(), np.abs(exact.dissipated).max())
    for name in ("kinetic", "potential", "dissipated", "work"):
        assert np.abs(getattr(numeric, name) - getattr(exact, name)).max() < 1e-8 * scale, name
    assert np.abs(numeric.balance).max() < 1e-8 * scale
