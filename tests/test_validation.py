"""Bad input gets a ValueError or TypeError whose message names the parameter and the value.

The messages read like "m must be positive, got -1"; nothing is passed to sympify or
eval, so a string is a TypeError, never an expression. The oscillator's own parameters
m, r, k (non-numbers, non-finite, zero mass or spring) are tested in test_model.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from oscillation import Harmonic, Impulse, Oscillator, Pulse, Step

BAD_NUMBERS = [
    (math.nan, ValueError, "finite"),
    (math.inf, ValueError, "finite"),
    (-math.inf, ValueError, "finite"),
    (True, TypeError, "real number"),
    ("1", TypeError, "real number"),
    (None, TypeError, "real number"),
    (1 + 2j, TypeError, "real number"),
]
GOOD = {"m": 1.0, "r": 0.5, "k": 2.0}


@pytest.mark.parametrize(
    ("name", "value", "rule"),
    [
        ("m", -1, "positive"),
        ("k", -2.5, "positive"),
        ("r", -0.1, "non-negative"),
    ],
)
def test_out_of_range_parameters(name, value, rule):
    """The whole message, rule included (zero m and k: test_model.py)."""
    kwargs = dict(GOOD, **{name: value})
    with pytest.raises(ValueError, match=rf"^{name} must be {rule}, got {value!r}$"):
        Oscillator(**kwargs)


@pytest.mark.parametrize("fn", ["response", "velocity"])
@pytest.mark.parametrize("name", ["x0", "v0"])
@pytest.mark.parametrize(("value", "exc", "words"), BAD_NUMBERS)
def test_bad_initial_conditions(fn, name, value, exc, words):
    system = Oscillator(1, 0.5, 2)
    with pytest.raises(exc, match=rf"^{name} must be .*{words}"):
        getattr(system, fn)([0.0, 1.0], **{name: value})


@pytest.mark.parametrize("fn", ["response", "velocity"])
@pytest.mark.parametrize(
    ("t", "exc", "pattern"),
    [
        (-1.0, ValueError, r"^t must be non-negative, got -1\.0"),
        ([0.0, 1.0, -0.5], ValueError, r"^t must be non-negative, got -0\.5"),
        ([0.0, math.nan], ValueError, r"^t must be finite, got nan"),
        (np.array([0.0, math.inf]), ValueError, r"^t must be finite, got inf"),
        ("1.0", TypeError, r"^t must be a real number"),
        (None, TypeError, r"^t must be a real number"),
        (True, TypeError, r"^t must be a real number"),
        (1j, TypeError, r"^t must be a real number, got 1j"),
        (np.array([1j]), TypeError, r"^t must be real numbers, got an array of dtype complex"),
        (["a", "b"], TypeError, r"^t must be real numbers"),
        ([None], TypeError, r"^t must be a real number, got None"),
    ],
)
def test_bad_times(fn, t, exc, pattern):
    system = Oscillator(1, 0.5, 2)
    with pytest.raises(exc, match=pattern):
        getattr(system, fn)(t, x0=1)


@pytest.mark.parametrize(
    "force",
    ["Step()", 3.0, [Impulse()], object()],
)
def test_bad_force_type(force):
    system = Oscillator(1, 0.5, 2)
    with pytest.raises(TypeError, match=r"^force must be a Force .* got "):
        system.response([1.0], force=force)


def test_sympy_expression_is_not_a_numeric_force():
    sympy = pytest.importorskip("sympy")
    tt = sympy.Symbol("t")
    with pytest.raises(TypeError, match=r"force must be .*solve\(\) only"):
        Oscillator(1, 0.5, 2).response([1.0], force=sympy.sin(tt))


def test_callable_only_in_time_responses():
    with pytest.raises(TypeError, match=r"^force must be a Harmonic, got <function"):
        Oscillator(1, 0.5, 2).steady_state(lambda s: 1.0)


def test_callable_returning_garbage():
    with pytest.raises(TypeError, match=r"force\(0\) must be a real number, got 'x'"):
        Oscillator(1, 0.5, 2).response([1.0], force=lambda s: "x")


@pytest.mark.parametrize(
    ("make", "exc", "pattern"),
    [
        (lambda: Pulse(width=-1e-3, at=1), ValueError, r"^width must be positive, got -0\.001$"),
        (lambda: Pulse(width=0, at=1), ValueError, r"^width must be positive, got 0$"),
        (lambda: Pulse(width=math.nan, at=1), ValueError, r"^width must be finite, got nan$"),
        (lambda: Impulse(at=-1), ValueError, r"^at must be non-negative, got -1$"),
        (lambda: Impulse("2", at=0), TypeError, r"^strength must be a real number, got '2'"),
        (lambda: Step(None, at=0), TypeError, r"^amplitude must be a real number, got None"),
        (lambda: Harmonic(1, 0), ValueError, r"^omega must be positive, got 0$"),
        (lambda: Harmonic(1j, 1), TypeError, r"^amplitude must be a real number, got 1j"),
        (lambda: Harmonic(1, 1, kind="tan"), ValueError, r"^kind must be 'cos' or 'sin'"),
        (lambda: Harmonic(math.inf, 1), ValueError, r"^amplitude must be finite, got inf$"),
    ],
)
def test_bad_force_fields(make, exc, pattern):
    with pytest.raises(exc, match=pattern):
        make()


@pytest.mark.parametrize(
    ("omega", "exc", "pattern"),
    [
        (-1.0, ValueError, r"^omega must be non-negative, got -1\.0"),
        ([1.0, -2.0], ValueError, r"^omega must be non-negative, got -2\.0"),
        ([math.nan], ValueError, r"^omega must be finite, got nan"),
        ("2", TypeError, r"^omega must be a real number"),
        (None, TypeError, r"^omega must be a real number"),
        (True, TypeError, r"^omega must be a real number"),
        (2j, TypeError, r"^omega must be a real number, got 2j"),
    ],
)
def test_bad_frequencies(omega, exc, pattern):
    with pytest.raises(exc, match=pattern):
        Oscillator(1, 0.5, 2).frequency_response(omega)


@pytest.mark.parametrize(("value", "exc", "words"), BAD_NUMBERS)
def test_bad_peak_force(value, exc, words):
    with pytest.raises(exc, match=rf"^F0 must be .*{words}"):
        Oscillator(1, 0.5, 2).peak_amplitude(value)


def test_bad_steady_state_times_and_initial_conditions():
    ss = Oscillator(1, 0.5, 2).steady_state(Harmonic(1, 1))
    with pytest.raises(ValueError, match=r"^t must be non-negative, got -1"):
        ss(-1)
    with pytest.raises(TypeError, match=r"^x0 must be a real number, got 'a'"):
        ss.transient([1.0], x0="a")


def _layers():
    from oscillation import frequency, lti, response, symbolic

    return {
        "response": lambda bad: response.response(bad, [0.0]),
        "velocity": lambda bad: response.velocity(bad, [0.0]),
        "steady_state": lambda bad: response.steady_state(bad, Harmonic(1, 1)),
        "frequency_response": lambda bad: frequency.frequency_response(bad, [1.0]),
        "peak_amplitude": lambda bad: frequency.peak_amplitude(bad),
        "half_power_band": lambda bad: frequency.half_power_band(bad),
        "half_power_bandwidth": lambda bad: frequency.half_power_bandwidth(bad),
        "to_control": lambda bad: lti.to_control(bad),
        "solve": lambda bad: symbolic.solve(bad),
    }


@pytest.mark.parametrize("name", list(_layers()))
def test_system_must_be_an_oscillator(name):
    """Every layer names ``system`` in one TypeError (not an AttributeError on a private)."""
    with pytest.raises(TypeError, match=r"^system must be an Oscillator, got \(1, 2, 3\)"):
        _layers()[name]((1, 2, 3))


@pytest.mark.parametrize(
    ("t", "exc", "pattern"),
    [
        (-1.0, ValueError, r"^t must be non-negative, got -1\.0$"),
        ([0.0, -0.5], ValueError, r"^t must be non-negative, got -0\.5$"),
        ([0.0, math.nan], ValueError, r"^t must be finite, got nan$"),
        ("1.0", TypeError, r"^t must be a real number or an array of them, got '1\.0'$"),
        (["a"], TypeError, r"^t must be real numbers, got an array of dtype <U1$"),
        (None, TypeError, r"^t must be a real number"),
    ],
)
def test_force_values_check_t_like_response(t, exc, pattern):
    """Force(t) names t, as response() does."""
    for force in (Step(), Pulse(width=1, at=0) + Harmonic(1, 2)):
        with pytest.raises(exc, match=pattern):
            force(t)


def test_time_beyond_the_float_range_of_the_phase():
    """t * rate above 1e300 cannot give a finite phase: a clear ValueError naming t."""
    system = Oscillator(1, 0.0, 4.0)
    with pytest.raises(ValueError, match=r"^t must be below 1e300 / 2 .* got 1e\+300$"):
        system.response([0.0, 1e300])
    with pytest.raises(ValueError, match=r"^t must be below 1e300 / 6 "):
        system.velocity([1e300], force=Harmonic(1, 6.0))
    ss = system.steady_state(Harmonic(1, 3.0))
    for fn in (ss, ss.velocity, ss.transient):
        with pytest.raises(ValueError, match=r"^t must be below 1e300 / "):
            fn([1e300])
