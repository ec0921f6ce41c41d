"""Force classes: validation, sums, and their point values (forcing.py)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from oscillation import Force, ForceSum, Harmonic, Impulse, Oscillator, Pulse, Ramp, Step
from oscillation._force_check import check_force
from oscillation.plots._format import describe_force


def test_sum_flattens_and_keeps_order():
    total = Impulse(at=1) + (Step(at=2) + Harmonic(1, 3))
    assert isinstance(total, ForceSum)
    assert total.terms == (Impulse(at=1), Step(at=2), Harmonic(1, 3))
    assert sum([Step(), Step(at=1)]).terms == (Step(), Step(at=1))


def test_adding_a_number_is_an_error():
    with pytest.raises(TypeError):
        Impulse() + 1


def test_pulse_has_unit_area_by_default():
    """The paper's delta_eps: height 1/eps on [a, a + eps), area 1 (Fig. 10: a = pi, eps = 3)."""
    pulse = Pulse(width=3, at=math.pi)
    t = np.linspace(0, 10, 2_000_001)
    area = np.sum(pulse(t)) * (t[1] - t[0])
    assert area == pytest.approx(1.0, abs=1e-5)
    assert pulse.height == pytest.approx(1 / 3)


def test_point_values():
    t = np.array([0.0, 1.0, 2.5])
    assert np.array_equal(Step(2, at=1)(t), [0.0, 2.0, 2.0])
    assert np.allclose(Harmonic(2, 2)(t), 2 * np.cos(2 * t))
    assert np.allclose(Harmonic(2, 2, kind="sin")(t), 2 * np.sin(2 * t))
    assert np.array_equal(Impulse(at=1)(t), [0.0, 0.0, 0.0])
    assert np.allclose((Step() + Harmonic(1, 1))(t), 1 + np.cos(t))


@pytest.mark.parametrize(
    ("make", "name", "error"),
    [
        (lambda: Pulse(width=-0.5, at=1), "width", ValueError),
        (lambda: Pulse(width=0, at=1), "width", ValueError),
        (lambda: Pulse(width=1, at=-1), "at", ValueError),
        (lambda: Impulse(at=math.nan), "at", ValueError),
        (lambda: Impulse("5"), "strength", TypeError),
        (lambda: Step(None), "amplitude", TypeError),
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
    assert type((Step(at=1) + Pulse(3, width=1, at=0))(0.5)) is np.float64
    assert (Step(at=1) + Pulse(3, width=1, at=0))(0.5) == 3.0  # only the pulse, height 3 / 1
    assert Step()(np.zeros((2, 3))).shape == (2, 3)


def test_force_sum_checks_its_parts():
    with pytest.raises(TypeError, match="parts must"):
        ForceSum(())


# -- one check of force terms, one dispatch per layer ---------------------------------------
@dataclass(frozen=True)
class Wind(Force):
    """A force class no layer knows: every layer must refuse it, never take it as a Harmonic."""

    def _values(self, t: np.ndarray) -> np.ndarray:
        return np.ones_like(t)


def _symbolic(name: str):
    sympy = pytest.importorskip("sympy")
    assert sympy
    from oscillation import symbolic

    return getattr(symbolic, name)


LAYERS = {
    "response": lambda f: Oscillator(1, 0.5, 2).response([0.0, 1.0], force=f),
    "velocity": lambda f: Oscillator(1, 0.5, 2).velocity([0.0, 1.0], force=f),
    "solve": lambda f: _symbolic("solve")(Oscillator(1, 1, 1), force=f),
    "equation": lambda f: _symbolic("equation")(Oscillator(1, 1, 1), force=f),
    "force_expression": lambda f: _symbolic("force_expression")(f),
    "force_transform": lambda f: _symbolic("force_transform")(f),
}


@pytest.mark.parametrize("layer", sorted(LAYERS))
@pytest.mark.parametrize("force", [Wind(), Step(at=1) + Wind()], ids=["alone", "in a sum"])
def test_unknown_force_class_is_a_type_error_in_every_layer(layer, force):
    with pytest.raises(TypeError, match=r"known force class .* got the term Wind\(\) \(Wind\)"):
        LAYERS[layer](force)


def test_unknown_term_is_raised_by_each_dispatch_itself():
    """Past check_force too (a dispatch's default case), the term is named, not guessed."""
    from oscillation import symbolic  # noqa: F401  (loads the layer)
    from oscillation.response import _closed_form
    from oscillation.symbolic._forces import term_of

    with pytest.raises(TypeError, match="got the term Wind"):
        term_of(Wind())
    with pytest.raises(TypeError, match="got the term Wind"):
        _closed_form(Oscillator(1, 1, 1), np.zeros(1), 0.0, 0.0, Wind(), "x")


def test_a_force_nothing_knows_still_has_a_readable_title():
    """Titles and captions never fail on a new force: its class and fields are its text."""
    assert describe_force(Wind()) == str(Wind())
    assert describe_force(Step(at=1) + Wind()) == f"1 u(t − 1) + {Wind()}"
    assert "Wind" in describe_force(Wind())


@pytest.mark.parametrize(
    ("kwargs", "accepted"),
    [
        ({}, [None, Step(), Step() + Impulse(at=1)]),
        ({"allow_callable": True}, [None, Step(), math.cos]),
    ],
)
def test_check_force_returns_what_it_accepts(kwargs, accepted):
    for force in accepted:
        assert check_force(force, **kwargs) is force


@pytest.mark.parametrize(
    ("force", "kwargs", "match"),
    [
        ("Step()", {}, r"^force must be a Force \(.*\), got the string 'Step\(\)' \(strings"),
        (math.cos, {}, r"^force must be a Force \(.*\), got <built-in function cos>"),
        (Step, {"allow_callable": True}, r"or a Python callable f\(t\), got <class"),
        (3.0, {}, r"got 3.0 \(float\)$"),
        ([Impulse()], {"allow_expression": True}, r"or a sympy expression of t, got \[Impulse"),
    ],
)
def test_check_force_names_what_it_refuses(force, kwargs, match):
    with pytest.raises(TypeError, match=match):
        check_force(force, **kwargs)


# -- force algebra: exact scaling of the size field ----------------------------------------
def test_scaling_scales_the_size_field():
    from fractions import Fraction

    assert 3 * Step(2, at=1) == Step(6, at=1)
    assert Step(2, at=1) * 3 == Step(6, at=1)
    assert -Impulse(at=2) == Impulse(-1, at=2)
    assert 2 * Pulse(1, width=0.5, at=1) == Pulse(2, width=0.5, at=1)
    assert 0.5 * Harmonic(2, 3, kind="sin", phase=1) == Harmonic(1.0, 3, kind="sin", phase=1)
    exact = Fraction(1, 3) * Step(3)
    assert exact == Step(1)
    assert type(exact.amplitude) is Fraction
    assert type((2 * Step(Fraction(1, 3))).amplitude) is Fraction
    assert type((np.float64(2.0) * Step()).amplitude) is np.float64


def test_scaling_with_sympy_numbers_stays_exact():
    sympy = pytest.importorskip("sympy")
    scaled = sympy.Rational(1, 3) * Impulse(sympy.pi, at=1)
    assert scaled == Impulse(sympy.pi / 3, at=1)
    assert (Step() * sympy.sqrt(2)).amplitude == sympy.sqrt(2)


def test_differences_and_multiples_of_sums():
    a, b = Step(at=1), Impulse(2, at=3)
    assert (a - b).terms == (Step(at=1), Impulse(-2, at=3))
    assert (2 * (a + b)).terms == (Step(2, at=1), Impulse(4, at=3))
    assert (-(a + b)).terms == (Step(-1, at=1), Impulse(-2, at=3))
    assert (3 * Step() - Step(at=2)).terms == (Step(3), Step(-1, at=2))
    t = np.array([0.5, 1.5, 2.5])
    assert np.array_equal((3 * Step() - Step(at=2))(t), [3.0, 3.0, 2.0])


@pytest.mark.parametrize(
    "factor",
    ["3", True, Step(), None, 1j, np.array([1.0, 2.0]), np.array(2.0), [2]],
    ids=["str", "bool", "force", "None", "complex", "array", "0-d array", "list"],
)
def test_scaling_by_a_non_number_is_a_type_error_naming_it(factor):
    for product in (lambda: factor * Step(), lambda: Step() * factor):
        with pytest.raises(TypeError, match=r"multiplied by a real number, got the factor"):
            product()


def test_scaling_refuses_symbols_and_non_finite_numbers():
    sympy = pytest.importorskip("sympy")
    with pytest.raises(TypeError, match="got the factor t"):
        sympy.Symbol("t") * Step()
    with pytest.raises(ValueError, match=r"^factor must be finite, got inf"):
        math.inf * Step()
    with pytest.raises(TypeError):
        Step() - 1


def test_harmonic_phase_point_values():
    t = np.array([0.0, 0.4, 2.5])
    assert np.allclose(Harmonic(2, 3, phase=0.5)(t), 2 * np.cos(3 * t + 0.5), rtol=1e-15)
    assert np.allclose(Harmonic(2, 3, kind="sin", phase=-1)(t), 2 * np.sin(3 * t - 1), rtol=1e-15)
    with pytest.raises(ValueError, match=r"^phase must be finite, got nan"):
        Harmonic(1, 1, phase=math.nan)
    with pytest.raises(TypeError, match=r"^phase must be a real number"):
        Harmonic(1, 1, phase="pi")


def test_describe_force_phase_and_differences():
    sympy = pytest.importorskip("sympy")
    assert describe_force(Harmonic(2, 2, phase=sympy.pi / 3)) == "2 cos(2t + π/3)"
    assert describe_force(Harmonic(2, 2, kind="sin", phase=-0.5)) == "2 sin(2t − 0.5)"
    assert describe_force(Harmonic(2, 2)) == "2 cos(2t)"
    assert describe_force(3 * Step() - Step(at=2)) == "3 u(t) − 1 u(t − 2)"


# -- Ramp and forces as text --------------------------------------------------------------
def test_ramp_fields_scaling_and_values():
    from fractions import Fraction

    assert 3 * Ramp(Fraction(1, 3), at=2) == Ramp(1, at=2)
    assert (-Ramp(2)).slope == -2
    np.testing.assert_array_equal(Ramp(2, at=1)([0.0, 1.0, 3.0]), [0.0, 0.0, 4.0])
    with pytest.raises(ValueError, match="at must be non-negative, got -1"):
        Ramp(at=-1)
    with pytest.raises(TypeError, match="slope"):
        Ramp("1")


def test_the_numeric_dispatch_covers_every_class():
    from oscillation.forcing import ELEMENTARY
    from oscillation.response import _CONTRIBUTIONS

    assert set(_CONTRIBUTIONS) == set(ELEMENTARY)


@pytest.mark.parametrize(
    ("force", "text"),
    [
        (Impulse(5, at=math.pi), "5 δ(t − π)"),
        (Pulse(2, width=0.5, at=1), "2 δ_ε(t − 1), ε = 0.5"),
        (Step(3, at=1), "3 u(t − 1)"),
        (Harmonic(2, 2, kind="sin"), "2 sin(2t)"),
        (Harmonic(1, 3, phase=-math.pi / 2), "1 cos(3t − 1.5708)"),
        (Harmonic(2, 2, phase=math.pi), "2 cos(2t + π)"),
        (Step() - Step(at=2), "1 u(t) − 1 u(t − 2)"),
        (Step() + Impulse(at=2), "1 u(t) + 1 δ(t − 2)"),
        (Wind(), "Wind()"),
    ],
)
def test_forces_as_text(force, text):
    assert str(force) == text


def test_ramp_and_sampled_as_text_and_unknown_fields():
    from dataclasses import dataclass
    from fractions import Fraction

    from oscillation.forcing import Ramp, Sampled

    assert str(Ramp(2, at=1)) == "2 (t − 1) u(t − 1)"
    assert str(Ramp(1) - Ramp(1, at=2)) == "1 (t) u(t) − 1 (t − 2) u(t − 2)"
    assert str(Sampled([0, 0.5, 2], [1, 2, 0])) == "sampled force (3 samples on [0, 2])"

    @dataclass(frozen=True)
    class Gust(Force):
        speed: float
        gain: Fraction
        label: str = "north"

    assert str(Gust(3.0, Fraction(1, 5))) == "Gust(speed=3, gain=1/5, label='north')"
    assert repr(Step(2, at=1)) == "Step(amplitude=2, at=1)"  # the dataclass repr stays


def test_support_and_impulses_of_each_class_and_of_sums():
    """By hand: where each force vanishes, and which terms are blows."""
    from oscillation import Ramp, Sampled

    assert Impulse(2, at=3).support == (3.0, 3.0)
    assert Pulse(1, width=0.25, at=1).support == (1.0, 1.25)
    assert Sampled([0.5, 1, 2], [1, 2, 0]).support == (0.5, 2.0)
    for lasting in (Step(), Ramp(2, at=1), Harmonic(1, 2), Wind()):
        assert lasting.support is None
        assert (Impulse(at=1) + lasting).support is None
    assert (Impulse(at=4) + Pulse(1, width=1, at=0.5)).support == (0.5, 4.0)
    blows = Impulse(1, at=2) + Step() + Impulse(-3, at=1)
    assert blows.impulses == (Impulse(1, at=2), Impulse(-3, at=1))
    assert Step().impulses == ()


def test_knots_and_frequency_of_each_class_and_of_sums():
    """By hand: where each force jumps, bends or strikes, and how fast it oscillates."""
    from oscillation import Ramp, Sampled

    assert Impulse(at=2).knots == Step(at=2).knots == Ramp(at=2).knots == (2.0,)
    assert Pulse(1, width=0.5, at=1).knots == (1.0, 1.5)
    assert Sampled([0, 1, 3], [1, 0, 2]).knots == (0.0, 1.0, 3.0)
    assert Harmonic(1, 3).knots == Wind().knots == ()
    assert (Step(at=3) + Pulse(1, width=2, at=1) + Impulse(at=3)).knots == (1.0, 3.0)
    assert Step().frequency == Wind().frequency == 0.0
    assert (Harmonic(1, 3) + Harmonic(2, 0.5, kind="sin") + Step()).frequency == 3.0


def test_pulse_by_its_height():
    """The issue's "100 N pulse lasting 0.1 s": area 10 N s, by hand."""
    from fractions import Fraction

    pulse = Pulse(height=100, width=0.1)
    assert pulse.strength == 10
    assert pulse.height == 100
    assert Pulse(height=Fraction(1, 3), width=3).strength == 1  # exact: no 0.999...
    assert Pulse(height=100, width=0.1, at=2) == Pulse(10.0, width=0.1, at=2)
    assert Pulse(width=2).strength == 1
    with pytest.raises(TypeError, match=r"not both: got strength=5, height=100"):
        Pulse(5, height=100, width=0.1)
    with pytest.raises(TypeError, match="height must be a real number, got 'a'"):
        Pulse(height="a", width=1)
    with pytest.raises(ValueError, match="width must be positive, got 0"):
        Pulse(height=1, width=0)


@pytest.mark.parametrize(
    ("force", "text"),
    [
        (Step(4), "4 u(t)"),
        (Impulse(), "1 δ(t)"),
        (Ramp(2), "2 (t) u(t)"),
    ],
)
def test_a_term_at_zero_is_written_without_the_shift(force, text):
    assert str(force) == text
