"""Force classes: validation, sums, and their point values (forcing.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from oscillation import ForceSum, Harmonic, Impulse, Pulse, Step


def test_sum_flattens_and_keeps_order():
    total = Impulse(1) + (Step(2) + Harmonic(1, 3))
    assert isinstance(total, ForceSum)
    assert total.terms == (Impulse(1), Step(2), Harmonic(1, 3))
    assert sum([Step(), Step(1)]).terms == (Step(), Step(1))


def test_adding_a_number_is_an_error():
    with pytest.raises(TypeError):
        Impulse() + 1


def test_pulse_has_unit_area_by_default():
    """The paper's delta_eps: height 1/eps on [a, a + eps), area 1 (Fig. 10: a = pi, eps = 3)."""
    pulse = Pulse(at=math.pi, width=3)
    t = np.linspace(0, 10, 2_000_001)
    area = np.sum(pulse(t)) * (t[1] - t[0])
    assert area == pytest.approx(1.0, abs=1e-5)
    assert pulse.height == pytest.approx(1 / 3)


def test_point_values():
    t = np.array([0.0, 1.0, 2.5])
    assert np.array_equal(Step(at=1, amplitude=2)(t), [0.0, 2.0, 2.0])
    assert np.allclose(Harmonic(2, 2)(t), 2 * np.cos(2 * t))
    assert np.allclose(Harmonic(2, 2, kind="sin")(t), 2 * np.sin(2 * t))
    assert np.array_equal(Impulse(1)(t), [0.0, 0.0, 0.0])
    assert np.allclose((Step() + Harmonic(1, 1))(t), 1 + np.cos(t))


@pytest.mark.parametrize(
    ("make", "name", "error"),
    [
        (lambda: Pulse(at=1, width=-0.5), "width", ValueError),
        (lambda: Pulse(at=1, width=0), "width", ValueError),
        (lambda: Pulse(at=-1, width=1), "at", ValueError),
        (lambda: Impulse(at=math.nan), "at", ValueError),
        (lambda: Impulse(strength="5"), "strength", TypeError),
        (lambda: Step(amplitude=None), "amplitude", TypeError),
        (lambda: Harmonic(2, 0), "omega", ValueError),
        (lambda: Harmonic(2, 1j), "omega", TypeError),
        (lambda: Harmonic(True, 2), "amplitude", TypeError),
        (lambda: Harmonic(2, 2, kind="cosine"), "kind", ValueError),
    ],
)
def test_bad_force_fields_name_the_field(make, name, error):
    with pytest.raises(error, match=f"^{name} must"):
        make()


def test_scalar_time_gives_a_numpy_float():
    """A scalar t gives a numpy.float64 (like response()), an array t its shape."""
    value = Harmonic(2, 2)(0.0)
    assert type(value) is np.float64
    assert value == 2.0  # 2 cos(0)
    assert type((Step(1) + Pulse(0, 1, 3))(0.5)) is np.float64
    assert (Step(1) + Pulse(0, 1, 3))(0.5) == 3.0  # only the pulse, height 3 / 1
    assert Step()(np.zeros((2, 3))).shape == (2, 3)


def test_force_sum_checks_its_parts():
    with pytest.raises(TypeError, match="parts must"):
        ForceSum(())
