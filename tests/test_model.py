"""The oscillator's parameters, validation and derived numbers (model.py, _numbers.py).

Expected values come from the paper (its damping cases for m = k = 1) or from the
defining formulas evaluated independently with mpmath at 50 digits.
"""

from __future__ import annotations

import inspect
import math
import re
from fractions import Fraction
from pathlib import Path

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


# -- from_natural and critically_damped ------------------------------------------------------
def test_from_natural_exact_inputs_stay_exact():
    """k = m w0^2, r = 2 zeta m w0 (textbook), in exact arithmetic."""
    system = Oscillator.from_natural(2, Fraction(1, 10))
    assert (system.m, system.r, system.k) == (1, Fraction(2, 5), 4)
    assert type(system.k) is int
    system = Oscillator.from_natural(Fraction(3, 2), Fraction(1, 3), m=Fraction(4))
    assert (system.m, system.r, system.k) == (4, 4, 9)  # r = 2 (1/3) 4 (3/2), k = 4 (9/4)
    system = Oscillator.from_natural(sympy.sqrt(2), sympy.Rational(1, 4), m=3)
    assert (system.r, system.k) == (3 * sympy.sqrt(2) / 2, 6)


def test_from_natural_floats_round_trip_against_mpmath():
    mpmath.mp.dps = 50
    system = Oscillator.from_natural(3.7, 0.3, m=2.5)
    assert all(type(v) is float for v in (system.r, system.k))
    assert system.k == float(mpmath.mpf("2.5") * mpmath.mpf("3.7") ** 2)
    assert system.r == float(2 * mpmath.mpf("0.3") * mpmath.mpf("2.5") * mpmath.mpf("3.7"))
    assert system.natural_frequency == pytest.approx(3.7, rel=1e-15)
    assert system.damping_ratio == pytest.approx(0.3, rel=1e-15)


@pytest.mark.parametrize("w0", [0.1, 1 / 3, 2, Fraction(1, 7), math.sqrt(2), sympy.pi])
def test_from_natural_with_zeta_one_is_exactly_critical(w0):
    system = Oscillator.from_natural(w0, 1.0)
    assert system.damping is Damping.CRITICAL
    assert system.damping_ratio == 1.0


@pytest.mark.parametrize(
    ("m", "k", "r"),
    [(2, 8, 8), (1, 1, 2), (Fraction(1, 4), Fraction(1, 9), Fraction(1, 3)), (1, 0.01, 0.2)],
)
def test_critically_damped_rational_roots(m, k, r):
    system = Oscillator.critically_damped(m, k)
    assert system.r == r
    assert type(system.r) is type(r)
    assert system.damping is Damping.CRITICAL


def test_critically_damped_irrational_root_is_a_sympy_square_root():
    system = Oscillator.critically_damped(1, 2)
    assert system.r == 2 * sympy.sqrt(2)
    assert system.damping is Damping.CRITICAL
    assert system.damping_ratio == 1.0
    # floats give floats, in the critical form (1 + a t) e^{-a t}: checked by sympy
    system = Oscillator.critically_damped(1, 0.1)
    sol = system.solve(x0=1).rhs
    t = sol.free_symbols.pop()
    a = sympy.sqrt(sympy.Rational(1, 10))
    expected = (1 + a * t) * sympy.exp(-a * t)
    for tt in (0.5, 3.0, 20.0):
        assert float(sol.subs(t, tt)) == pytest.approx(float(expected.subs(t, tt)), rel=1e-13)
    assert not sol.has(sympy.cos, sympy.cosh, sympy.sin, sympy.sinh)  # not near-critical forms
    assert len(sol.atoms(sympy.exp)) == 1  # one exponential e^{-a t}: the critical form


# -- derived numbers: correctly rounded from the exact values ----------------------------------
@pytest.mark.parametrize(
    ("m", "r", "k"), [(2, 4, 2), (1, 0.2, 0.01), (3, 6, 3), (0.5, 2.0, 2.0), (7, 14, 7)]
)
def test_damping_ratio_is_exactly_one_when_critical(m, r, k):
    system = Oscillator(m, r, k)
    assert system.damping is Damping.CRITICAL
    assert system.damping_ratio == 1.0


@pytest.mark.parametrize(
    ("m", "r", "k"),
    [(2, 0.8, 50), (1, 0.4, 4), (3, 0.1, 7), (0.3, 0.7, 1.9), (1e-3, 3e-2, 1e4), (5, 1e-9, 2)],
)
def test_derived_numbers_are_correctly_rounded(m, r, k):
    """mpmath at 50 digits on the numbers as typed, rounded once to a float: equal."""
    mpmath.mp.dps = 50
    M, R, K = (mpmath.mpf(str(v)) for v in (m, r, k))
    system = Oscillator(m, r, k)
    assert system.damping_ratio == float(R / (2 * mpmath.sqrt(M * K)))
    assert system.natural_frequency == float(mpmath.sqrt(K / M))
    assert system.decay_rate == float(R / (2 * M))
    assert system.quality_factor == float(mpmath.sqrt(M * K) / R)
    assert system.critical_damping == float(2 * mpmath.sqrt(M * K))
    wd = mpmath.sqrt(4 * M * K - R**2) / (2 * M)
    assert system.damped_frequency == float(wd)
    assert system.damped_period == pytest.approx(float(2 * mpmath.pi / wd), rel=4e-16)
    delta = R / (2 * M) * 2 * mpmath.pi / wd  # a T_d
    assert system.log_decrement == pytest.approx(float(delta), rel=4e-16)
    zeta = R / (2 * mpmath.sqrt(M * K))
    assert system.log_decrement == pytest.approx(
        float(2 * mpmath.pi * zeta / mpmath.sqrt(1 - zeta**2)), rel=4e-16
    )


def test_the_issue_damping_ratio_examples():
    assert Oscillator(2, 4, 2).damping_ratio == 1.0
    assert Oscillator(2, 0.8, 50).damping_ratio == 0.04


def test_log_decrement_is_the_log_of_successive_peak_ratios():
    """Peaks of e^{-a t} cos(w_d t) one period apart (mpmath): ln x(t)/x(t + T_d)."""
    mpmath.mp.dps = 30
    m, r, k = 1, 0.4, 4
    a, wd = mpmath.mpf("0.2"), mpmath.sqrt(mpmath.mpf("3.96"))
    x = lambda t: mpmath.exp(-a * t) * mpmath.cos(wd * t)  # noqa: E731
    t1 = mpmath.findroot(lambda t: mpmath.diff(x, t), 3.0)
    system = Oscillator(m, r, k)
    assert system.log_decrement == pytest.approx(
        float(mpmath.log(x(t1) / x(t1 + 2 * mpmath.pi / wd))), rel=1e-14
    )


def test_period_and_decrement_are_infinite_unless_underdamped():
    for system in (Oscillator(1, 2, 1), Oscillator(1, 3, 1)):
        assert system.damped_period == math.inf
        assert system.log_decrement == math.inf
    assert Oscillator(1, 0, 4).log_decrement == 0.0
    assert Oscillator(1, 0, 4).damped_period == pytest.approx(math.pi, rel=1e-15)


@pytest.mark.parametrize(
    ("m", "r", "k"),
    [(1, 0.4, 4), (1, 0, 4), (1, 2, 1), (1, 3, 1), (2, 1e4, 1e-3), (1, 2.000001, 1)],
)
def test_poles_against_mpmath_slow_first(m, r, k):
    mpmath.mp.dps = 50
    M, R, K = (mpmath.mpf(str(v)) for v in (m, r, k))
    disc = mpmath.sqrt(mpmath.mpc(R**2 - 4 * M * K))
    roots = sorted([(-R + disc) / (2 * M), (-R - disc) / (2 * M)], key=lambda z: abs(z.real))
    if R**2 > 4 * M * K:  # the slow root without cancellation: 2k / (-r - sqrt(d))
        roots[0] = 2 * K / (-R - disc)
    poles = Oscillator(m, r, k).poles
    assert all(type(p) is complex for p in poles)
    for got, want in zip(poles, roots, strict=True):
        assert got.real == pytest.approx(float(want.real), rel=1e-14)
        assert got.imag == pytest.approx(float(want.imag), rel=1e-14)
        # each is a root of m s^2 + r s + k
        z = mpmath.mpc(got)
        assert abs(M * z**2 + R * z + K) < 1e-12 * (abs(M * z**2) + K)
    assert abs(poles[0].real) <= abs(poles[1].real)


def test_half_power_bandwidth_against_mpmath():
    """|H|^2 = 1/((k - m u)^2 + r^2 u), u = w^2: at the band edges it is half the peak."""
    mpmath.mp.dps = 50
    m, r, k = mpmath.mpf(1), mpmath.mpf("0.25"), mpmath.mpf(4)
    denom = lambda u: (k - m * u) ** 2 + r**2 * u  # noqa: E731
    u_peak = (2 * m * k - r**2) / (2 * m**2)
    lo = mpmath.findroot(lambda u: denom(u) - 2 * denom(u_peak), 3.5)
    hi = mpmath.findroot(lambda u: denom(u) - 2 * denom(u_peak), 4.5)
    width = mpmath.sqrt(hi) - mpmath.sqrt(lo)
    assert Oscillator(1, 0.25, 4).half_power_bandwidth() == pytest.approx(float(width), rel=1e-14)


# -- float systems next to critical damping ----------------------------------------------------
VALUES = (0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 7.0, 10.0)


def test_every_float_two_sqrt_mk_is_critical_or_warns():
    """r = 2*math.sqrt(m*k) for the 66 pairs: exactly critical, or a NearCriticalWarning."""
    import warnings

    warned = 0
    for i, m in enumerate(VALUES):
        for k in VALUES[i:]:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                system = Oscillator(m, 2 * math.sqrt(m * k), k)
            d = system.exact.discriminant  # exact for the numbers as typed
            if d == 0:
                assert not caught
                assert system.damping is Damping.CRITICAL
                continue
            warned += 1
            assert [w.category for w in caught] == [NearCriticalWarning]
            message = str(caught[0].message)
            assert "Oscillator.critically_damped" in message
            assert str(system.damping) in message
            assert repr(system.r) in message
    assert warned > 0


def test_near_critical_warning_is_once_and_only_for_floats():
    import warnings

    with pytest.warns(NearCriticalWarning, match=r"d = r\*\*2 - 4\*m\*k = 4.25e-17"):
        system = Oscillator(1, 2 * math.sqrt(0.1), 0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert system.damping is Damping.OVERDAMPED  # no second warning
        Oscillator(1, Fraction(2) + Fraction(1, 10**30), 1)  # exact: as typed, no warning
        Oscillator(1, 2.000001, 1)  # far enough: no warning
        Oscillator(1, 0.2, 0.01)  # exactly critical: no warning


def test_float32_reads_as_its_shortest_decimal():
    f32 = np.float32
    system = Oscillator(f32(1), f32(0.2), f32(0.01))
    assert system.damping is Damping.CRITICAL is Oscillator(1.0, 0.2, 0.01).damping
    assert system.exact.r == Fraction(1, 5)
    assert system.floats == (1.0, 0.2, 0.01)
    assert Oscillator(np.float16(1), np.float16(0.2), np.float16(0.01)).damping is (
        Damping.CRITICAL
    )


def test_exact_sqrt_is_correctly_rounded():
    """Against mpmath at 60 digits, rounded once; also huge, tiny and square fractions."""
    from oscillation._numbers import exact_sqrt

    rng = np.random.default_rng(5)
    cases = [Fraction(int(p), int(q)) for p, q in rng.integers(1, 10**18, size=(300, 2))]
    cases += [Fraction(10**300, 3), Fraction(1, 7 * 10**300), Fraction(49, 100), Fraction(2)]
    with mpmath.workdps(60):
        for q in cases:
            expected = float(mpmath.sqrt(mpmath.mpf(q.numerator) / q.denominator))
            assert exact_sqrt(q) == expected, q
    assert exact_sqrt(Fraction(0)) == 0.0


# -- the facade: each delegating method has its function's signature ----------------------
def facade_delegations() -> list[tuple[str, str, str]]:
    """``(method, module, function)`` for each method of the facade that delegates.

    Found by parsing ``_facade.py`` (the base of ``Oscillator``): a method whose body
    imports ``from .module import function`` and calls ``function(self, ...)``. No list
    kept by hand, so a new method is checked too.
    """
    import ast
    import importlib.util

    from oscillation import _facade

    tree = ast.parse(Path(_facade.__file__).read_text(encoding="utf-8"))
    found = []
    for cls in (node for node in tree.body if isinstance(node, ast.ClassDef)):
        for method in (node for node in cls.body if isinstance(node, ast.FunctionDef)):
            imported = {
                alias.asname or alias.name: (
                    importlib.util.resolve_name(
                        "." * node.level + (node.module or ""), "oscillation"
                    ),
                    alias.name,
                )
                for node in ast.walk(method)
                if isinstance(node, ast.ImportFrom) and node.level > 0
                for alias in node.names
            }
            for call in ast.walk(method):
                if (
                    isinstance(call, ast.Call)
                    and isinstance(call.func, ast.Name)
                    and call.func.id in imported
                    and call.args[:1]
                    and isinstance(call.args[0], ast.Name)
                    and call.args[0].id == "self"
                ):
                    module, function = imported[call.func.id]
                    found.append((f"Oscillator.{method.name}", module, function))
    return found


def signature_rows(signature: inspect.Signature, skip_first: bool) -> list[tuple]:
    """Each parameter as ``(name, kind, default, annotation)``, then the return annotation."""
    parameters = list(signature.parameters.values())[skip_first:]
    rows = [(p.name, p.kind, repr(p.default), str(p.annotation)) for p in parameters]
    return [*rows, ("return", str(signature.return_annotation))]


def test_facade_delegations_are_found():
    found = {(method, f"{module}.{function}") for method, module, function in facade_delegations()}
    assert {
        ("Oscillator.response", "oscillation.response.response"),
        ("Oscillator.velocity", "oscillation.response.velocity"),
        ("Oscillator.step_info", "oscillation.stepinfo.step_info"),
        ("Oscillator.solve", "oscillation.symbolic.solve"),
        ("Oscillator.to_control", "oscillation.lti.to_control"),
    } <= found
    assert len(found) >= 14


@pytest.mark.parametrize(
    ("method", "module", "function"), facade_delegations(), ids=lambda value: value
)
def test_facade_method_has_its_functions_signature(method, module, function):
    """Names, kinds, defaults and annotations (as strings), the function's ``system`` dropped."""
    import importlib

    from oscillation import model

    owner, name = method.split(".")
    bound = inspect.signature(getattr(getattr(model, owner), name))
    target = inspect.signature(getattr(importlib.import_module(module), function))
    assert signature_rows(bound, skip_first=True) == signature_rows(target, skip_first=True), (
        f"{method}{bound} != {module}.{function}{target}"
    )


# -- the engineering names: c for r, wn and zeta ------------------------------------------
def test_c_is_the_engineering_name_of_r():
    system = Oscillator(m=2, c=16, k=800)
    assert system == Oscillator(2, 16, 800)
    assert system.r == system.c == 16
    # zeta = c / (2 sqrt(m k)) = 16 / (2 * 40) = 0.2 by hand
    assert system.damping_ratio == 0.2
    with pytest.raises(TypeError, match=r"give r or c .*not both: got r=16, c=16"):
        Oscillator(2, 16, 800, c=16)
    with pytest.raises(TypeError, match=r"r must be a real number, got None \(give r, or .* c\)"):
        Oscillator(m=2, k=800)
    with pytest.raises(ValueError, match="r must be non-negative, got -1"):
        Oscillator(m=2, c=-1, k=800)


def test_from_natural_takes_wn_and_zeta():
    # k = m wn^2 = 2 * 16 = 32 and r = 2 zeta m wn = 2 * 0.2 * 2 * 4 = 3.2, by hand
    system = Oscillator.from_natural(wn=4, zeta=0.2, m=2)
    assert (system.m, system.r, system.k) == (2, 3.2, 32)
    assert system == Oscillator.from_natural(4, 0.2, m=2)
    assert Oscillator.from_natural(4, zeta=0.2) == Oscillator.from_natural(wn=4, damping_ratio=0.2)
    with pytest.raises(TypeError, match="give natural_frequency or wn, not both"):
        Oscillator.from_natural(4, 0.2, wn=4)
    with pytest.raises(TypeError, match=r"needs damping_ratio \(or zeta\)"):
        Oscillator.from_natural(wn=4)
