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
