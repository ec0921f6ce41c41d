"""The oscillator's parameters, validation and derived numbers (model.py, _numbers.py).

Expected values come from the paper (its damping cases for m = k = 1) or from the
defining formulas evaluated independently with mpmath at 50 digits.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy

from oscillation import Damping, Oscillator
from oscillation.model import NearCriticalWarning


@pytest.mark.parametrize(
    ("r", "case"),
    [
        (0, Damping.UNDAMPED),
        (4, Damping.OVERDAMPED),  # paper: d = 12 -> r = 4, Fig. 3
        (7, Damping.OVERDAMPED),  # paper: d = 45 -> r = 7
        (10, Damping.OVERDAMPED),  # paper: d = 96 -> r = 10
        (2, Damping.CRITICAL),  # paper: Figs 5, 6
        (Fraction(1, 2), Damping.UNDERDAMPED),  # paper: Fig. 7
        (Fraction(1, 5), Damping.UNDERDAMPED),  # paper: Figs 7, 8
        (sympy.Rational(1, 5), Damping.UNDERDAMPED),
        (2.0, Damping.CRITICAL),
    ],
)
def test_damping_cases_of_the_paper(r, case):
    assert Oscillator(1, r, 1).damping is case


@pytest.mark.parametrize(("d", "r"), [(12, 4), (45, 7), (96, 10)])
def test_discriminants_of_the_paper_are_exact(d, r):
    """The paper picks d = 12, 45, 96 with m = k = 1, which gives r = 4, 7, 10."""
    value = Oscillator(1, r, 1).discriminant
    assert value == d
    assert type(value) is int


def test_discriminant_stays_exact_for_fractions_and_sympy():
    assert Oscillator(1, Fraction(1, 5), 1).discriminant == Fraction(-99, 25)
    value = Oscillator(sympy.Integer(1), sympy.pi, 1).discriminant
    assert value == sympy.pi**2 - 4
    assert Oscillator(1, 2 * sympy.sqrt(sympy.pi), sympy.pi).damping is Damping.CRITICAL


def test_floats_are_taken_as_typed_without_tolerance():
    """0.2**2 - 4*0.01 is 0 on paper (but not in binary floats): critical, as typed."""
    system = Oscillator(1, 0.2, 0.01)
    assert system.damping is Damping.CRITICAL
    assert system.discriminant == 0.0
    assert system.damped_frequency == 0.0
    # the neighbours on either side, one unit in the last decimal digit away
    with pytest.warns(NearCriticalWarning, match="is overdamped"):
        assert Oscillator(1, 0.20000000000000004, 0.01).damping is Damping.OVERDAMPED
    with pytest.warns(NearCriticalWarning, match="is underdamped"):
        assert Oscillator(1, 0.19999999999999998, 0.01).damping is Damping.UNDERDAMPED
    # a sympy Float is read by its decimal digits too
    assert Oscillator(1, sympy.Float(0.6), sympy.Float(0.09)).damping is Damping.CRITICAL


@pytest.mark.parametrize(
    ("m", "r", "k"),
    [(1, 0.25, 4), (1e-3, 3e-2, 1e4), (2.5, 1e-7, 0.3), (1, 0.2, 1), (7, 1e3, 1e-3)],
)
def test_derived_numbers_against_mpmath(m, r, k):
    mpmath.mp.dps = 50
    M, R, K = (mpmath.mpf(v) for v in (m, r, k))
    system = Oscillator(m, r, k)
    assert system.natural_frequency == pytest.approx(float(mpmath.sqrt(K / M)), rel=1e-15)
    assert system.damping_ratio == pytest.approx(float(R / (2 * mpmath.sqrt(M * K))), rel=1e-15)
    assert system.decay_rate == pytest.approx(float(R / (2 * M)), rel=1e-15)
    assert system.quality_factor == pytest.approx(float(mpmath.sqrt(M * K) / R), rel=1e-15)
    d = R**2 - 4 * M * K
    if d < 0:
        assert system.damped_frequency == pytest.approx(
            float(mpmath.sqrt(-d) / (2 * M)), rel=1e-14
        )
    else:
        assert system.damped_frequency == 0.0
    margin = 2 * M * K - R**2
    if margin > 0:
        assert system.resonance_frequency == pytest.approx(
            float(mpmath.sqrt(margin / 2) / M), rel=1e-14
        )
    else:
        assert system.resonance_frequency is None


def test_damped_frequency_keeps_its_digits_next_to_critical():
    """r = 1.999999999 (m = k = 1): k/m - r^2/4m^2 cancels in floats; sqrt(-d)/2m does not.

    The expected value is mpmath's at 50 digits for r as typed (floats are read by
    their shortest decimal form).
    """
    r = 1.999999999
    mpmath.mp.dps = 50
    expected = mpmath.sqrt(1 - mpmath.mpf("1.999999999") ** 2 / 4)
    assert Oscillator(1, r, 1).damped_frequency == pytest.approx(float(expected), rel=1e-14)


def test_paper_underdamped_frequency():
    """Paper, Fig. 8 text: the dashpot lowers the frequency from 1 to 3 sqrt(11)/10."""
    assert Oscillator(1, Fraction(1, 5), 1).damped_frequency == pytest.approx(
        3 * math.sqrt(11) / 10, rel=1e-15
    )


def test_undamped_quality_factor_is_infinite():
    assert Oscillator(1, 0, 4).quality_factor == math.inf
    assert Oscillator(1, 0, 4).resonance_frequency == 2.0


@pytest.mark.parametrize("name", ["m", "r", "k"])
@pytest.mark.parametrize(
    ("value", "error", "words"),
    [
        (math.nan, ValueError, "finite"),
        (math.inf, ValueError, "finite"),
        (-math.inf, ValueError, "finite"),
        (True, TypeError, "real number"),
        (np.bool_(True), TypeError, "real number"),
        ("1", TypeError, "real number"),
        (None, TypeError, "real number"),
        (1 + 2j, TypeError, "real number"),
        (sympy.I, TypeError, "real number"),
        (sympy.Symbol("m"), TypeError, "real number"),
        (-1, ValueError, ""),
    ],
)
def test_bad_parameters_name_the_parameter_and_value(name, value, error, words):
    params = {"m": 1, "r": 1, "k": 1, name: value}
    with pytest.raises(error) as info:
        Oscillator(**params)
    message = str(info.value)
    assert message.startswith(f"{name} must")
    assert words in message
    assert repr(value) in message


@pytest.mark.parametrize(("name", "words"), [("m", "positive"), ("k", "positive")])
def test_zero_mass_or_spring_is_rejected(name, words):
    params = {"m": 1, "r": 1, "k": 1, name: 0}
    with pytest.raises(ValueError, match=f"{name} must be {words}, got 0"):
        Oscillator(**params)


def test_zero_damping_is_allowed_and_numpy_scalars_work():
    assert Oscillator(np.float64(1.0), np.int64(0), np.float32(4.0)).damping is Damping.UNDAMPED


def test_strings_are_never_evaluated():
    text = "__import__('os').system('false')"
    with pytest.raises(TypeError, match=re.escape(f"got {text!r} (str)")):
        Oscillator(text, 1, 1)


def test_oscillator_is_frozen_and_hashable():
    system = Oscillator(1, 2, 1)
    with pytest.raises(AttributeError):
        system.m = 3
    assert {system: 1}[Oscillator(1, 2, 1)] == 1


# -- the internal interface: system.floats and system.exact ----------------------------------
@pytest.mark.parametrize(
    ("params", "exact", "discriminant", "margin", "sign"),
    [
        # by hand: d = r^2 - 4 m k, margin = 2 m k - r^2, floats read as typed
        ((1, 0.2, 0.01), (1, Fraction(1, 5), Fraction(1, 100)), 0, Fraction(-1, 50), 0),
        ((2, 3, 1), (2, 3, 1), 1, -5, 1),
        ((1, Fraction(1, 5), 1), (1, Fraction(1, 5), 1), Fraction(-99, 25), Fraction(49, 25), -1),
        ((1, 2, 2), (1, 2, 2), -4, 0, -1),  # r^2 = 2 m k: no peak at w > 0
    ],
)
def test_exact_values(params, exact, discriminant, margin, sign):
    values = Oscillator(*params).exact
    assert (values.m, values.r, values.k) == exact
    assert all(isinstance(v, Fraction) for v in (values.m, values.r, values.k))
    assert (values.discriminant, values.margin, values.sign) == (discriminant, margin, sign)


def test_exact_values_of_sympy_inputs_are_sympy():
    values = Oscillator(1, sympy.sqrt(2), 1).exact
    assert values.r == sympy.sqrt(2)
    assert isinstance(values.m, sympy.Integer)
    assert values.discriminant == -2
    assert values.sign == -1
    assert values.margin == 0


def test_floats_and_exact_are_cached_and_frozen():
    system = Oscillator(1, Fraction(1, 4), 4)
    assert system.floats == (1.0, 0.25, 4.0)
    assert all(type(v) is float for v in system.floats)
    assert system.exact is system.exact
    assert system.floats is system.floats
    with pytest.raises(AttributeError):
        system.exact.m = 2
    assert Oscillator(1, Fraction(1, 4), 4).exact == system.exact
