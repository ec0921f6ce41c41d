"""``oscillation.symbolic``: every solution checked against its equation and initial state.

Expected values come from independent methods, never from our own output: substitution
into the equation (evaluated to 50 digits on each interval between jumps), sympy's
``checkodesol``, ``dsolve`` and ``laplace_transform``, mpmath, scipy's ``solve_ivp`` and
``minimize_scalar``, and the physics of an impulse (it adds ``strength/m`` to ``x'``).
"""

from __future__ import annotations

import itertools
import math
import re
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar
from sympy import (
    DiracDelta,
    Eq,
    Float,
    Heaviside,
    I,
    Rational,
    checkodesol,
    cos,
    exp,
    pi,
    sin,
    sqrt,
)

import oscillation as osc
from oscillation import Damping, Force, Harmonic, Impulse, Oscillator, Pulse, Step, frequency
from oscillation import symbolic as sym
from oscillation.forcing import ELEMENTARY, Ramp
from oscillation.model import NearCriticalWarning
from oscillation.symbolic import k, m, r, s, t, v_0, x, x_0

SYSTEMS = {
    "undamped": Oscillator(2, 0, 3),
    "overdamped": Oscillator(2, 7, 3),
    "critical": Oscillator(2, 4, 2),
    "underdamped": Oscillator(1, Rational(1, 5), 1),
    "underdamped-m3": Oscillator(3, 1, 2),
}

FORCES = {
    "free": None,
    "impulse-0": Impulse(2, at=0),
    "impulse-pi": Impulse(5, at=pi),
    "step-0": Step(1, at=0),
    "step-1": Step(3, at=1),
    "pulse-0": Pulse(1, width=2, at=0),
    "pulse-1": Pulse(3, width=Rational(1, 2), at=1),
    "cos": Harmonic(2, 2),
    "sin": Harmonic(3, Rational(1, 2), kind="sin"),
    "sum": Impulse(at=1) + Harmonic(1, 3) + Step(-1, at=2),
    "ramp-0": Ramp(2),
    "ramp-1": Ramp(Rational(3, 2), at=1),
    "ramp-fraction": Ramp(Fraction(1, 3), at=Fraction(1, 2)),
    "ramp-stop": Ramp(1) - Ramp(1, at=2),
    "ramp-sum": Ramp(1, at=1) + Step(2, at=Rational(1, 2)) + Impulse(at=2),
}


# -- an independent check: substitution on each interval, jumps, initial values ----------
def _breaks(force) -> list:
    times = set()
    for term in () if force is None else force.terms:
        if isinstance(term, (Impulse, Step, Ramp)):
            times.add(sympy.sympify(term.at))
        elif isinstance(term, Pulse):
            times |= {sympy.sympify(term.at), sympy.sympify(term.at) + term.width}
    return sorted(times, key=float)


def _on(expr, lo):
    """``expr`` on the interval starting at ``lo``: u(t - c) is 1 for c <= lo, else 0."""

    def heaviside(arg, *_):
        c = sympy.solve(arg, t)[0]
        return sympy.Integer(1 if float(c) <= float(lo) + 1e-12 else 0)

    return expr.replace(Heaviside, heaviside).replace(DiracDelta, lambda *_: sympy.Integer(0))


def _impulse_at(force, c):
    return (
        sum(
            (
                sympy.sympify(term.strength)
                for term in force.terms
                if isinstance(term, Impulse) and sympy.sympify(term.at) == c
            ),
            sympy.Integer(0),
        )
        if force is not None
        else 0
    )


def _mp(value) -> mpmath.mpf:
    """A sympy number (or expression of numbers) as an mpmath number of 40 digits."""
    return mpmath.mpf(str(sympy.N(value, 40)))


def _num(expr, point) -> mpmath.mpf:
    return mpmath.mpf(sympy.N(expr.subs(t, point), 50))


def assert_solves(system, x0, v0, force, sol):
    """Residual 0 on every interval, x continuous, x' jumps by (impulse)/m, initial values."""
    mm, rr, kk = (sympy.nsimplify(v) for v in (system.m, system.r, system.k))
    xs = sol.rhs
    f = sym.force_expression(force, exact=True)
    edges = [sympy.Integer(0), *(c for c in _breaks(force) if c != 0)]
    uppers = [*edges[1:], edges[-1] + 5]
    tol = mpmath.mpf(10) ** -30
    for lo, hi in zip(edges, uppers, strict=True):
        piece = _on(xs, lo)
        residual = mm * piece.diff(t, 2) + rr * piece.diff(t) + kk * piece - _on(f, lo)
        for frac in (Rational(1, 7), Rational(1, 2), Rational(6, 7)):
            assert abs(_num(residual, lo + (hi - lo) * frac)) < tol, (lo, residual)
    # initial values just after t = 0 (an impulse at 0 acts in full)
    first = _on(xs, 0)
    assert abs(_num(first, 0) - _num(sympy.sympify(x0), 0)) < tol
    v_after = sympy.sympify(v0) + _impulse_at(force, 0) / mm
    assert abs(_num(first.diff(t), 0) - _num(v_after, 0)) < tol
    # interior breaks: x continuous, x' jumps by strength/m
    for before, c in itertools.pairwise(edges):
        left, right = _on(xs, before), _on(xs, c)
        assert abs(_num(right - left, c)) < tol
        jump = _num(right.diff(t) - left.diff(t), c)
        assert abs(jump - _num(_impulse_at(force, c) / mm, 0)) < tol


@pytest.mark.parametrize("system", SYSTEMS.values(), ids=SYSTEMS.keys())
@pytest.mark.parametrize("force", FORCES.values(), ids=FORCES.keys())
def test_solution_satisfies_equation_and_initial_values(system, force):
    x0, v0 = Rational(1), Rational(-1, 2)
    sol = sym.solve(system, x0=x0, v0=v0, force=force)
    assert sol.lhs == x(t)
    assert not sol.rhs.has(Float)  # exact in, exact out
    assert_solves(system, x0, v0, force, sol)


@pytest.mark.slow
@pytest.mark.parametrize("system", SYSTEMS.values(), ids=SYSTEMS.keys())
def test_free_and_harmonic_pass_checkodesol(system):
    for force in (None, Harmonic(2, 2), Harmonic(1, Rational(1, 3), kind="sin")):
        sol = system.solve(x0=2, v0=1, force=force)
        assert checkodesol(system.equation(force), sol) == (True, 0)


@pytest.mark.parametrize(
    ("system", "force"),
    [
        (Oscillator(1, 0, 4), Harmonic(2, 2)),
        (Oscillator(1, 0, 4), Harmonic(2, 2, kind="sin")),
        (Oscillator(2, 0, 8), Harmonic(Rational(3, 2), 2, kind="sin")),
        (Oscillator(1, 0, 1), Harmonic(1, 1) + Harmonic(1, 2, kind="sin")),
    ],
)
def test_undamped_resonance(system, force):
    # the growing t sin(w t) solution; checked by checkodesol and the initial values
    sol = system.solve(x0=1, v0=0, force=force)
    assert checkodesol(system.equation(force), sol) == (True, 0)
    assert sol.rhs.subs(t, 0) == 1
    assert sol.rhs.diff(t).subs(t, 0) == 0
    assert sol.rhs.has(t * sin(2 * t)) or sol.rhs.has(t * cos(2 * t)) or sol.rhs.has(t * sin(t))


@pytest.mark.slow
def test_matches_dsolve_on_a_forced_case():
    # independent: sympy's dsolve on the same problem
    system = Oscillator(3, 1, 2)
    force = Harmonic(3, Rational(1, 2), kind="sin")
    ours = system.solve(x0=1, v0=2, force=force)
    ref = sympy.dsolve(system.equation(force), x(t), ics={x(0): 1, x(t).diff(t).subs(t, 0): 2})
    assert sympy.simplify(ours.rhs - ref.rhs) == 0


@pytest.mark.slow
def test_impulse_at_zero_acts_in_full():
    # a blow S delta(t) at rest gives x'(0+) = S/m: the free motion from v0 = S/m (dsolve);
    # sympy's own dsolve with DiracDelta(t) would give half of it
    system = Oscillator(2, 3, 1)
    ours = system.solve(force=Impulse(4, at=0)).rhs
    free = sympy.dsolve(system.equation(), x(t), ics={x(0): 0, x(t).diff(t).subs(t, 0): 2}).rhs
    assert sympy.simplify(ours - free) == 0
    same_by_expression = system.solve(force=4 * DiracDelta(t)).rhs
    assert sympy.simplify(same_by_expression - free) == 0


def test_t_is_real_not_positive():
    assert osc.t is t
    assert t.is_real
    assert t.is_positive is None
    assert DiracDelta(t) != 0
    assert osc.s is s
    assert osc.omega.is_positive


# -- forces given as sympy expressions ------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize(
    ("expr", "breaks"),
    [
        (exp(-t), []),
        (t, []),
        (sin(3 * t) + 2, []),
        (t * Heaviside(t - 1), [1]),
        (Heaviside(t - 2) - Heaviside(t - 3), [2, 3]),
    ],
)
def test_expression_forces(expr, breaks):
    system = Oscillator(1, 1, 2)
    sol = sym.solve(system, x0=1, v0=0, force=expr)
    edges = [0, *breaks]
    uppers = [*breaks, (breaks[-1] if breaks else 0) + 4]
    for lo, hi in zip(edges, uppers, strict=True):
        piece = _on(sol.rhs, lo)
        residual = piece.diff(t, 2) + piece.diff(t) + 2 * piece - _on(expr, lo)
        for point in (lo + Rational(1, 3) * (hi - lo), lo + Rational(2, 3) * (hi - lo)):
            assert abs(_num(residual, point)) < 1e-30
    first = _on(sol.rhs, 0)
    assert abs(_num(first, 0) - 1) < 1e-30
    assert abs(_num(first.diff(t), 0)) < 1e-30


@pytest.mark.slow
def test_expression_and_class_forces_agree():
    # two routes: sympy's transforms for the expression, our closed forms for the classes
    system = Oscillator(1, 3, 1)
    for expr, force in [
        (5 * DiracDelta(t - pi), Impulse(5, at=pi)),
        (3 * Heaviside(t - 1), Step(3, at=1)),
        (2 * cos(2 * t), Harmonic(2, 2)),
    ]:
        a = system.solve(x0=1, force=expr).rhs
        b = system.solve(x0=1, force=force).rhs
        for point in (Rational(1, 2), 2, 4, 7):
            assert abs(_num(a - b, point)) < 1e-30


@pytest.mark.slow
def test_expression_force_at_undamped_resonance():
    system = Oscillator(1, 0, 4)
    sol = system.solve(force=2 * cos(2 * t))
    assert checkodesol(system.equation(2 * cos(2 * t)), sol) == (True, 0)
    assert sol.rhs.subs(t, 0) == 0


# -- floats give floats -----------------------------------------------------------------------
def test_floats_give_floats_and_match_the_exact_solution():
    system = Oscillator(1, 0.25, 4)
    sol = system.solve(x0=1.5, v0=0, force=Harmonic(2, 2))
    rationals = [a for a in sol.rhs.atoms(sympy.Rational) if not a.is_Integer]
    assert rationals == []
    assert sol.rhs.has(Float)
    exact = Oscillator(1, Fraction(1, 4), 4).solve(x0=Fraction(3, 2), force=Harmonic(2, 2))
    assert not exact.rhs.has(Float)
    for point in (0.3, 5.0, 31.0):
        assert float(sol.rhs.subs(t, point)) == pytest.approx(
            float(exact.rhs.subs(t, point)), abs=1e-12
        )


@pytest.mark.slow
def test_float_expression_force():
    sol = Oscillator(1, 2, 1).solve(force=0.5 * exp(-3 * t))
    assert sol.rhs.has(Float)
    # independent: dsolve on the rational problem
    ref = sympy.dsolve(
        Eq(x(t).diff(t, 2) + 2 * x(t).diff(t) + x(t), exp(-3 * t) / 2),
        x(t),
        ics={x(0): 0, x(t).diff(t).subs(t, 0): 0},
    ).rhs
    for point in (0.5, 2.0, 6.0):
        assert float(sol.rhs.subs(t, point)) == pytest.approx(float(ref.subs(t, point)), abs=1e-14)


def test_symbolic_parameters_stay_exact():
    sol = Oscillator(1, 0, pi).solve(x0=2)
    assert sol.rhs == 2 * cos(sqrt(pi) * t)
    sol = Oscillator(Rational(1, 2), sqrt(2), 1).solve(x0=1)  # critical: r^2 = 4 m k
    assert checkodesol(Oscillator(Rational(1, 2), sqrt(2), 1).equation(), sol) == (True, 0)


# -- bad input ----------------------------------------------------------------------------------
KNOWN = ", ".join(cls.__name__ for cls in ELEMENTARY)


class Unknown(Force):
    pass


@pytest.mark.parametrize(
    ("force", "error", "match"),
    [
        ("sin(t)", TypeError, "string 'sin\\(t\\)'"),
        (object(), TypeError, "object"),
        (lambda u: u, TypeError, "function"),
        (Unknown(), TypeError, re.escape(f"known force class ({KNOWN})")),
        (Impulse(at=1) + Unknown(), TypeError, "got the term <test_symbolic.Unknown"),
        (Eq(t, 1), TypeError, "Equality"),
        (sin(sympy.Symbol("w") * t), ValueError, "also in w"),
        (x(t), ValueError, "explicit expression"),
        pytest.param(1 / t, ValueError, "no Laplace transform", marks=pytest.mark.slow),
    ],
)
def test_bad_forces(force, error, match):
    with pytest.raises(error, match=match):
        sym.solve(Oscillator(1, 1, 1), force=force)


def test_bad_other_input():
    with pytest.raises(TypeError, match="x0 must be a real number, got '1'"):
        sym.solve(Oscillator(1, 1, 1), x0="1")
    with pytest.raises(TypeError, match="system must be an Oscillator"):
        sym.solve((1, 1, 1))
    with pytest.raises(TypeError, match="string"):
        sym.equation(Oscillator(1, 1, 1), "2*cos(t)")
    with pytest.raises(TypeError, match="Damping"):
        sym.general_solution("overdamped")
    with pytest.raises(TypeError, match="Harmonic"):
        sym.amplitude_phase(Oscillator(1, 1, 1), Step())
    with pytest.raises(ValueError, match="undamped resonance"):
        sym.amplitude_phase(Oscillator(1, 0, 4), Harmonic(1, 2))


# -- the Laplace route --------------------------------------------------------------------------
def test_laplace_equation_matches_sympys_transform():
    # independent: sympy's laplace_transform of the equation of motion
    system = Oscillator(2, 3, 5)
    lhs = system.equation().lhs
    ref = sympy.laplace_transform(lhs, t, s, noconds=True)
    ref = ref.subs(sympy.LaplaceTransform(x(t), t, s), sym.X(s))
    ours = sym.laplace_equation(system, Harmonic(1, 2))
    assert sympy.expand(ours.lhs - ref) == 0
    assert sympy.simplify(ours.rhs - s / (s**2 + 4)) == 0


def test_laplace_solution_matches_sympy_solve():
    eq = sym.laplace_equation()
    (ref,) = sympy.solve(eq, sym.X(s))
    assert sympy.simplify(sym.laplace_solution().rhs - ref) == 0


def test_transfer_function_is_transform_of_impulse_response():
    system = Oscillator(1, 3, 2)
    g = system.solve(force=Impulse(1, at=0)).rhs
    ref = sympy.laplace_transform(g, t, s, noconds=True)
    assert sympy.simplify(ref - system.transfer_function()) == 0
    assert sym.transfer_function(system) == 1 / (s**2 + 3 * s + 2)


@pytest.mark.slow
def test_inverse_laplace_round_trip():
    original = (s + 3) * exp(-2 * s) / ((s + 1) * (s**2 + 4))
    back = sympy.laplace_transform(sym.inverse_laplace(original), t, s, noconds=True)
    assert sympy.simplify(back - original) == 0
    with pytest.raises(TypeError):
        sym.inverse_laplace("1/s")


def test_force_transform_matches_sympy():
    for force in (
        Impulse(3, at=2),
        Step(2, at=1),
        Pulse(3, width=2, at=1),
        Harmonic(2, 3, kind="sin"),
    ):
        ref = sympy.laplace_transform(sym.force_expression(force), t, s, noconds=True)
        assert sympy.simplify(sym.force_transform(force) - ref) == 0


# -- general solutions ----------------------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize("damping", list(Damping))
def test_general_solutions_solve_their_case(damping):
    sol = sym.general_solution(damping)
    if damping is Damping.UNDAMPED:
        eq = Eq(m * x(t).diff(t, 2) + k * x(t), 0)
    elif damping is Damping.CRITICAL:
        eq = Eq(m * x(t).diff(t, 2) + 2 * sqrt(m * k) * x(t).diff(t) + k * x(t), 0)
    else:
        eq = Eq(m * x(t).diff(t, 2) + r * x(t).diff(t) + k * x(t), 0)
    assert checkodesol(eq, sol)[0]
    assert sympy.simplify(sol.rhs.subs(t, 0) - x_0) == 0
    assert sympy.simplify(sol.rhs.diff(t).subs(t, 0) - v_0) == 0


@pytest.mark.slow
@pytest.mark.parametrize(
    ("damping", "values"),
    [
        (Damping.OVERDAMPED, {m: 2, r: 7, k: 3}),
        (Damping.UNDERDAMPED, {m: 3, r: 1, k: 2}),
        (Damping.CRITICAL, {m: 2, k: 2}),
        (Damping.UNDAMPED, {m: 2, k: 3}),
    ],
)
def test_general_solution_specialised_matches_dsolve(damping, values):
    sol = sym.general_solution(damping, x0=2, v0=-1).rhs.subs(values)
    mm, kk = values[m], values[k]
    rr = values.get(r, 2 * sqrt(mm * kk) if damping is Damping.CRITICAL else 0)
    ref = sympy.dsolve(
        Eq(mm * x(t).diff(t, 2) + rr * x(t).diff(t) + kk * x(t), 0),
        x(t),
        ics={x(0): 2, x(t).diff(t).subs(t, 0): -1},
    ).rhs
    for point in (Rational(1, 3), 2, 5):
        assert abs(_num(sol - ref, point)) < 1e-30


FORCED_CASES = {  # (m, r, k) of each damping case, and omega (not w0 when undamped)
    Damping.UNDERDAMPED: ((1, Rational(1, 4), 4), 3),
    Damping.OVERDAMPED: ((2, 7, 3), Rational(3, 2)),
    Damping.CRITICAL: ((2, 4, 2), Rational(1, 2)),
    Damping.UNDAMPED: ((2, 0, 3), 1),
}


@pytest.mark.parametrize("kind", ["cos", "sin"])
@pytest.mark.parametrize("damping", list(FORCED_CASES), ids=[c.name for c in FORCED_CASES])
def test_forced_general_solution_is_the_numeric_response(damping, kind):
    """general_solution(..., force="cos"/"sin") in m, r, k, x_0, v_0, F_0, omega, with numbers
    put in and evaluated to 30 digits, is Oscillator.response (numeric closed forms) to
    1e-12; a Harmonic with a phase puts in its own numbers."""
    (mv, rv, kv), wv = FORCED_CASES[damping]
    sol = sym.general_solution(damping, force=kind)
    assert sol.lhs == x(t)
    assert sol.rhs.free_symbols <= {m, r, k, x_0, v_0, sym.F_0, sym.omega, t}
    assert sol.rhs.has(sym.F_0, sym.omega)
    values = {m: mv, r: rv, k: kv, x_0: Rational(1, 2), v_0: -1, sym.F_0: 2, sym.omega: wv}
    system = Oscillator(mv, rv, kv)
    times = [0.0, 0.7, 3.0, 12.5]
    expected = system.response(times, 0.5, -1.0, Harmonic(2, wv, kind=kind))
    got = [float(sympy.N(sol.rhs.subs(values).subs(t, tv), 30)) for tv in times]
    assert got == pytest.approx(expected, rel=0, abs=1e-12)
    phased = Harmonic(2, wv, kind=kind, phase=Rational(7, 10))
    sol = sym.general_solution(damping, Rational(1, 2), -1, force=phased)
    assert not sol.rhs.has(sym.F_0, sym.omega, x_0, v_0)
    expected = system.response(times, 0.5, -1.0, phased)
    got = [float(sympy.N(sol.rhs.subs({m: mv, r: rv, k: kv}).subs(t, tv), 30)) for tv in times]
    assert got == pytest.approx(expected, rel=0, abs=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["cos", "sin"])
@pytest.mark.parametrize("damping", list(FORCED_CASES), ids=[c.name for c in FORCED_CASES])
def test_forced_general_solution_passes_checkodesol(damping, kind):
    """sympy's checkodesol: the forced general solution solves m x'' + r x' + k x = F_0
    cos/sin(omega t) (r = 2 sqrt(m k) in the critical case, 0 undamped), from x_0, v_0."""
    sol = sym.general_solution(damping, force=kind)
    rr = {Damping.UNDAMPED: 0, Damping.CRITICAL: 2 * sqrt(m * k)}.get(damping, r)
    wave = cos if kind == "cos" else sin
    xt = x(t)
    ode = Eq(m * xt.diff(t, 2) + rr * xt.diff(t) + k * xt, sym.F_0 * wave(sym.omega * t))
    assert checkodesol(ode, sol) == (True, 0)
    assert sympy.simplify(sol.rhs.subs(t, 0) - x_0) == 0
    assert sympy.simplify(sol.rhs.diff(t).subs(t, 0) - v_0) == 0


def test_forced_general_solution_bad_input():
    with pytest.raises(TypeError, match="force must be None, 'cos', 'sin'"):
        sym.general_solution(Damping.UNDERDAMPED, force="tan")
    with pytest.raises(TypeError, match="force must be None, 'cos', 'sin'"):
        sym.general_solution(Damping.UNDERDAMPED, force=Step())
    with pytest.raises(ValueError, match="in_d=True is the free motion's form"):
        sym.general_solution(Damping.UNDERDAMPED, force="cos", in_d=True)


def test_classify():
    for system in SYSTEMS.values():
        assert sym.classify(system.m, system.r, system.k) is system.damping
    assert sym.classify(m, 2 * sqrt(m * k), k) is Damping.CRITICAL
    assert sym.classify(1, 0.25, 4) is Damping.UNDERDAMPED
    # floats are the decimals typed: r^2 = 4 m k on paper, though not in binary
    # (0.2**2 - 4*0.01 is 6.9e-18 in floats, 1.4**2 - 4*0.49 is -2.2e-16)
    for mv, rv, kv in [(1, 0.2, 0.01), (1, 1.4, 0.49), (0.1, 1.2, 3.6), (1, 1.1, 0.3025)]:
        assert rv * rv - 4 * mv * kv != 0
        assert sym.classify(mv, rv, kv) is Damping.CRITICAL
        assert Oscillator(mv, rv, kv).damping is Damping.CRITICAL
    with pytest.raises(ValueError, match="cannot decide"):
        sym.classify(1, r, 1)
    conditions = sym.damping_conditions()
    assert conditions[Damping.OVERDAMPED].subs(sym.d, 12) is sympy.true
    assert conditions[Damping.UNDERDAMPED].subs(sym.d, -1) is sympy.true
    assert conditions[Damping.CRITICAL].subs(sym.d, 0) is sympy.true
    assert conditions[Damping.UNDAMPED].subs(sym.r, 0) is sympy.true
    assert conditions[Damping.UNDAMPED].subs(sym.r, 1) is sympy.false


# -- frequency response ----------------------------------------------------------------
@pytest.mark.parametrize(("mv", "rv", "kv"), [(1, 0.25, 4), (2, 1.5, 3), (0.5, 3.0, 1)])
def test_magnitude_and_phase_match_mpmath(mv, rv, kv):
    system = Oscillator(mv, rv, kv)
    mag, ph = sym.magnitude(system), sym.phase(system)
    for wv in (0.1, 1.0, 1.7, 2.0, 5.0):
        h = 1 / mpmath.mpc(kv - mv * wv**2, rv * wv)
        assert float(mag.subs(osc.omega, wv)) == pytest.approx(float(abs(h)), rel=1e-13)
        assert float(ph.subs(osc.omega, wv)) == pytest.approx(float(mpmath.arg(h)), abs=1e-13)


@pytest.mark.parametrize(("mv", "kv"), [(1, 4), (2, 3), (Rational(1, 2), 5), (0.5, 2.0)])
def test_phase_at_undamped_resonance_is_the_limit_r_to_0(mv, kv):
    # definition: arg H(i w0) for r -> 0+ (sympy limit; mpmath at r = 1e-30), not the
    # -pi of the branch above w0
    rho = sympy.Symbol("rho", positive=True)
    mq, kq = Rational(repr(mv)), Rational(repr(kv))
    w0 = sqrt(kq / mq)
    ref = sympy.limit(sympy.arg(1 / (kq - mq * w0**2 + I * rho * w0)), rho, 0, "+")
    assert ref == -pi / 2
    tiny = mpmath.arg(1 / mpmath.mpc(0, mpmath.mpf("1e-30") * mpmath.sqrt(kv / mv)))
    assert float(tiny) == float(ref)
    system = Oscillator(mv, 0, kv)
    assert sym.phase(system).subs(osc.omega, w0) == ref
    assert sym.phase(m=mv, r=0, k=kv, w=w0) == ref
    # and either side of w0 the r = 0 phase is 0 and -pi (mpmath with r = 1e-30)
    for wv in (w0 / 2, 2 * w0):
        small = mpmath.arg(1 / mpmath.mpc(float(kq - mq * wv**2), 1e-30 * float(wv)))
        assert float(sym.phase(system).subs(osc.omega, wv)) == pytest.approx(float(small))
    # the numeric layer says the same
    assert system.frequency_response(float(w0))[1] == float(ref)


def test_resonance_frequency_is_where_the_magnitude_peaks():
    # independent: d|Q(iw)|^2/dw = 0 solved by sympy
    w = sympy.Symbol("w", positive=True)
    q2 = (k - m * w**2) ** 2 + r**2 * w**2
    (root,) = sympy.solve(sympy.diff(q2, w), w)
    assert sympy.simplify(root - sym.resonance_frequency()) == 0
    assert sym.resonance_frequency(Oscillator(1, 3, 4)) is None


@pytest.mark.parametrize(("mv", "rv", "kv"), [(1, 0.25, 4), (2, 1, 3), (1, 0.01, 4)])
def test_peak_amplitude_matches_numeric_maximum(mv, rv, kv):
    def minus(w):
        return -2 / math.hypot(kv - mv * w * w, rv * w)

    wr = math.sqrt(kv / mv)
    best = minimize_scalar(
        minus, bounds=(0.5 * wr, 1.5 * wr), method="bounded", options={"xatol": 1e-12}
    )
    peak = sym.peak_amplitude(Oscillator(mv, rv, kv), 2)
    assert float(peak) == pytest.approx(-best.fun, rel=1e-9)
    assert float(sym.resonance_frequency(Oscillator(mv, rv, kv))) == pytest.approx(
        best.x, rel=1e-5
    )


BOUNDARY = [  # r^2 = 2 m k to about 16 digits: binary floats misjudge the sign of 2mk - r^2
    (1, 0.1414213562373095, 0.01),
    (0.1, 0.31622776601683794, 0.5),
    (0.7, 1.1832159566199232, 1),
    (0.3, 2.092844953645635, 7.3),
    (1, 0.1, 0.005),  # exactly on the boundary: no resonance
    (2, 2, 1),
]


@pytest.mark.parametrize(("mv", "rv", "kv"), BOUNDARY)
def test_resonance_frequency_on_the_boundary(mv, rv, kv):
    # expected: the typed decimals as sympy Rationals, sqrt(k/m - r^2/(2 m^2)) to 50 digits
    mq, rq, kq = (Rational(repr(v)) for v in (mv, rv, kv))
    margin = kq / mq - rq**2 / (2 * mq**2)
    system = Oscillator(mv, rv, kv)
    ours = sym.resonance_frequency(system)
    again = sym.resonance_frequency(m=mv, r=rv, k=kv)
    if margin <= 0:
        assert ours is None
        assert again is None
        assert system.resonance_frequency is None
        return
    ref = float(sympy.N(sqrt(margin), 50))
    assert float(ours) == pytest.approx(ref, rel=1e-14)
    assert float(again) == pytest.approx(ref, rel=1e-14)
    assert system.resonance_frequency == pytest.approx(ref, rel=1e-14)


def _brute_peak(mv, rv, kv, f0):
    # the largest |F0| |H(iw)| on a grid, then on a fine grid around the best point
    w0 = math.sqrt(float(kv) / float(mv))
    mv, rv, kv = float(mv), float(rv), float(kv)
    grid = np.linspace(0, 3 * w0, 300001)
    amp = abs(f0) / np.hypot(kv - mv * grid**2, rv * grid)
    j = int(amp.argmax())
    fine = np.linspace(grid[max(j - 1, 0)], grid[j + 1], 20001)
    return (abs(f0) / np.hypot(kv - mv * fine**2, rv * fine)).max()


@pytest.mark.parametrize(
    ("mv", "rv", "kv"),
    [(1, 0.25, 4), (2, 1, 3), (1, 3, 4), (1, Rational(1, 4), 4), (0.7, 1.1832159566199232, 1)],
)
@pytest.mark.parametrize("f0", [2, -2, 0, -0.5])
def test_peak_amplitude_agrees_with_numeric_and_brute_force(mv, rv, kv, f0):
    system = Oscillator(mv, rv, kv)
    ours = sym.peak_amplitude(system, f0)
    assert float(ours) == pytest.approx(_brute_peak(mv, rv, kv, f0), rel=1e-12)
    assert float(ours) == pytest.approx(frequency.peak_amplitude(system, f0), rel=1e-14)
    assert float(sym.peak_amplitude(m=mv, r=rv, k=kv, F0=f0)) == float(ours)
    if f0 == 0:
        assert ours == 0


def test_peak_amplitude_limits():
    assert sym.peak_amplitude(Oscillator(1, 0, 4), 2) == sympy.oo
    assert sym.peak_amplitude(Oscillator(1, 0, 4), -2) == sympy.oo
    assert sym.peak_amplitude(Oscillator(1, 0, 4), 0) == 0
    assert frequency.peak_amplitude(Oscillator(1, 0, 4), 0) == 0.0
    # the sign of F0 does not matter: |F0| 2m/(r sqrt(4mk - r^2)) with m = 1, r = 1/4, k = 4
    assert sym.peak_amplitude(m=1, r=Rational(1, 4), k=4, F0=-2) == 16 / sqrt(Rational(255, 16))
    with pytest.raises(TypeError, match="F0 must be a real number"):
        sym.peak_amplitude(Oscillator(1, 1, 1), "2")
    # r^2 >= 2 m k: the largest amplitude is at w = 0, F0/k (a grid of w confirms it)
    peak = sym.peak_amplitude(Oscillator(1, 3, 4), 2)
    grid = np.linspace(0, 10, 100001)
    assert float(peak) == pytest.approx((2 / np.hypot(4 - grid**2, 3 * grid)).max(), rel=1e-12)


@pytest.mark.parametrize("kind", ["cos", "sin"])
def test_general_steady_state_of_either_kind(kind):
    """steady_state(kind=...) is the general particular solution of m x'' + r x' + k x =
    F_0 cos/sin(omega t): the hand formula F_0 (D cos/sin + r w sin/-cos)/(D^2 + r^2 w^2),
    D = k - m w^2, at numbers (mpmath, 30 digits), and its residual is 0."""
    w = sym.omega
    xs = sym.steady_state(kind=kind)
    wave = cos if kind == "cos" else sin
    residual = m * xs.diff(t, 2) + r * xs.diff(t) + k * xs - sym.F_0 * wave(w * t)
    for values in ({m: 1, r: Rational(1, 4), k: 4, w: 3}, {m: 2, r: 3, k: 1, w: Rational(1, 2)}):
        values = {**values, sym.F_0: Rational(3, 2)}
        with mpmath.workdps(30):
            mm, rr, kk, ww, f0 = (_mp(values[v]) for v in (m, r, k, w, sym.F_0))
            de = kk - mm * ww**2
            for tv in (Rational(1, 3), 2, 7):
                c, s_ = mpmath.cos(ww * _mp(tv)), mpmath.sin(ww * _mp(tv))
                top = de * c + rr * ww * s_ if kind == "cos" else de * s_ - rr * ww * c
                hand = f0 * top / (de**2 + (rr * ww) ** 2)
                assert abs(_mp(xs.subs(values).subs(t, tv)) - hand) < mpmath.mpf(10) ** -25
                assert abs(_mp(residual.subs(values).subs(t, tv))) < mpmath.mpf(10) ** -25
    # with a system, the force's kind (the same kind again is accepted)
    system, force = Oscillator(1, Rational(1, 4), 4), Harmonic(2, 2, kind="sin")
    assert sym.steady_state(system, force, kind="sin") == sym.steady_state(system, force)


def test_steady_state_bad_kind():
    with pytest.raises(ValueError, match="kind must be 'cos' or 'sin', got 'tan'"):
        sym.steady_state(kind="tan")
    with pytest.raises(ValueError, match="kind must be the force's kind 'cos', got 'sin'"):
        sym.steady_state(Oscillator(1, 1, 1), Harmonic(1, 1), kind="sin")


def test_phase_prints_as_atan2_and_stays_numeric():
    """LaTeX (MathJax) reads atan2(y, x), not atan_2; the value is mpmath's arg H(i w) by
    float(), lambdify (numpy and mpmath); it is sympy's atan2 of the same arguments."""
    ph, ss = sym.phase(), sym.steady_state()
    for expr in (ph, ss, sym.steady_state(kind="sin")):
        text = sympy.latex(expr)
        assert r"\operatorname{atan2}\left(- \omega r, k - m \omega^{2}\right)" in text
        assert "atan}_{2}" not in text
    assert str(ph) == "atan2(-omega*r, k - m*omega**2)"
    assert ph == sympy.atan2(-r * sym.omega, k - m * sym.omega**2)
    assert sympy.atan2(-r * sym.omega, k - m * sym.omega**2) - ph == 0
    values = {m: 1, r: Rational(1, 4), k: 4, sym.omega: 3}
    expected = mpmath.arg(1 / mpmath.mpc(4 - 9, mpmath.mpf(1) / 4 * 3))  # -2.9927
    assert float(ph.subs(values)) == pytest.approx(float(expected), rel=1e-15)
    f = sympy.lambdify((m, r, k, sym.omega), ph, modules="numpy")
    assert f(1.0, 0.25, 4.0, np.array([3.0]))[0] == pytest.approx(float(expected), rel=1e-15)
    g = sympy.lambdify((m, r, k, sym.omega), ph, modules="mpmath")
    with mpmath.workdps(40):
        precise = mpmath.arg(1 / mpmath.mpc(4 - 9, mpmath.mpf(1) / 4 * 3))
        assert abs(g(1, mpmath.mpf(1) / 4, 4, 3) - precise) < mpmath.mpf(10) ** -35
    assert sympy.diff(ph, r).subs(values) == sympy.diff(sympy.atan2(-r * 3, 4 - 9), r).subs(
        r, Rational(1, 4)
    )


@pytest.mark.slow
def test_steady_state_is_a_particular_solution():
    system = Oscillator(2, 1, 3)
    for force in (Harmonic(2, Rational(3, 2)), Harmonic(1, 2, kind="sin")):
        xs = sym.steady_state(system, force)
        f = sym.force_expression(force)
        residual = 2 * xs.diff(t, 2) + xs.diff(t) + 3 * xs - f
        # the rest of the full solution is free motion: it solves the homogeneous equation
        transient = system.solve(x0=1, force=force).rhs - xs
        free = 2 * transient.diff(t, 2) + transient.diff(t) + 3 * transient
        for point in (Rational(1, 3), 2, 7):
            assert abs(_num(residual, point)) < 1e-30
            assert abs(_num(free, point)) < 1e-30
        assert abs(_num(transient, 200)) < 1e-10  # and it dies out


# -- the rectangular pulse ----------------------------------------------------------------------
def test_delta_eps_transform_matches_sympy():
    for at, width in [(pi, 3), (0, Rational(1, 10)), (2, 1)]:
        ref = sympy.laplace_transform(sym.delta_eps(at, width), t, s, noconds=True)
        assert sympy.simplify(sym.delta_eps_transform(at, width) - ref) == 0


@pytest.mark.slow
def test_delta_eps_transform_with_symbols_matches_sympy():
    ref = sympy.laplace_transform(sym.delta_eps(), t, s, noconds=True)
    assert sympy.simplify(sym.delta_eps_transform() - ref) == 0
    assert sym.delta_eps_transform(sym.a, sym.eps).has(sym.eps, sym.a)


def test_delta_eps_bad_numbers():
    with pytest.raises(ValueError, match="width must be positive, got -1"):
        sym.delta_eps_response(Oscillator(1, 1, 1), 0, -1)
    with pytest.raises(ValueError, match="at must be non-negative"):
        sym.delta_eps(-1, 2)
    with pytest.raises(TypeError, match="width must be a real number"):
        sym.delta_eps_transform(0, "2")


def test_delta_eps_area():
    assert sym.delta_eps_area() == 1
    assert sym.delta_eps_area(2, Rational(1, 7)) == 1


@pytest.mark.slow
@pytest.mark.parametrize("width", [3, 1, Rational(1, 10)])
def test_delta_eps_response_solves_the_equation(width):
    system = Oscillator(1, 3, 1)
    symbolic = sym.delta_eps_response(system, pi, sym.eps, 5)
    response = symbolic.subs(sym.eps, width)
    assert_solves(system, 0, 0, Pulse(5, width=width, at=pi), Eq(x(t), response))


@pytest.mark.parametrize("system", SYSTEMS.values(), ids=SYSTEMS.keys())
def test_delta_eps_limit_is_the_dirac_response(system):
    limit = sym.delta_eps_limit(system, 1, 2)
    dirac = sym.solve(system, force=Impulse(2, at=1)).rhs.subs(Heaviside(t - 1), 1)
    for point in (Rational(3, 2), 3, 6):
        assert abs(_num(limit - dirac, point)) < 1e-30


# -- numeric evaluation ---------------------------------------------------------------------------
def _ivp(system, force, x0, v0, t_end):
    mv, rv, kv = (float(v) for v in (system.m, system.r, system.k))

    def rhs(time, y):
        return [y[1], (float(force(np.array([time]))[0]) - rv * y[1] - kv * y[0]) / mv]

    return solve_ivp(
        rhs, (0, t_end), [x0, v0], rtol=1e-11, atol=1e-12, dense_output=True, max_step=0.01
    )


@pytest.mark.slow
@pytest.mark.parametrize(
    ("system", "force"),
    [
        (Oscillator(1, 3, 1), Pulse(3, width=0.5, at=1)),
        (Oscillator(1, 0.25, 4), Harmonic(2, 2)),
        (Oscillator(1, 2, 1), Step(2, at=1) + Harmonic(1, 3, kind="sin")),
    ],
)
def test_lambdified_solution_matches_solve_ivp(system, force):
    # independent: scipy's solve_ivp on the state equations
    sol = sym.lambdify_solution(system.solve(x0=1, v0=0, force=force))
    ivp = _ivp(system, force, 1.0, 0.0, 12)
    times = np.linspace(0, 12, 61)
    np.testing.assert_allclose(sol(times), ivp.sol(times)[0], atol=2e-7)


def test_lambdified_solution_of_a_scalar_time_is_a_float64():
    # like Oscillator.response: a scalar t gives a numpy.float64, an array its shape
    f = sym.lambdify_solution(Oscillator(1, 0, 1).solve(x0=2))
    value = f(math.pi)
    assert type(value) is np.float64
    assert type(value) is type(Oscillator(1, 0, 1).response(math.pi, x0=2))
    assert value == pytest.approx(-2, abs=1e-15)  # 2 cos(pi)
    assert f(np.array([[0.0, math.pi]])).shape == (1, 2)
    rest = sym.lambdify_solution(Oscillator(1, 1, 1).solve())  # x = 0: a constant
    assert type(rest(1.0)) is np.float64
    assert rest([1.0, 2.0]).tolist() == [0.0, 0.0]


@pytest.mark.slow
def test_lambdify_refuses_general_solutions():
    with pytest.raises(ValueError, match="function of t only"):
        sym.lambdify_solution(sym.general_solution(Damping.OVERDAMPED))


@pytest.mark.parametrize("system", SYSTEMS.values(), ids=SYSTEMS.keys())
@pytest.mark.parametrize(
    "force",
    [
        None,
        Impulse(5, at=math.pi),
        Pulse(3, width=0.5, at=1),
        Step(-1, at=2),
        Harmonic(2, 2),
        Harmonic(1, 0.5, kind="sin") + Impulse(1, at=0),
    ],
    ids=["free", "impulse", "pulse", "step", "cos", "sin+impulse"],
)
def test_agrees_with_numeric_response(system, force):
    # the numeric core (response.py) evaluates its own closed forms with numpy
    times = np.linspace(0, 15, 151)
    ours = sym.lambdify_solution(system.solve(x0=0.5, v0=-1, force=force))(times)
    theirs = system.response(times, x0=0.5, v0=-1, force=force)
    np.testing.assert_allclose(ours, theirs, rtol=1e-9, atol=1e-9)  # x is continuous


@pytest.mark.slow
@pytest.mark.parametrize(
    ("mv", "rv", "kv"),
    [(1, 0.2, 0.01), (0.1, 2.0, 10), (1, 1.4, 0.49), (0.1, 1.2, 3.6)],
)
def test_floats_at_critical_damping_give_the_critical_form(mv, rv, kv):
    # r^2 = 4 m k in the decimals typed (not all in binary): .damping and solve() agree,
    # and the solution is the paper's critical form (x0 + (v0 + a x0) t) e^{-a t},
    # a = r/(2m), with float coefficients
    system = Oscillator(mv, rv, kv)
    assert system.damping is Damping.CRITICAL
    x0, v0 = 1.5, -0.25
    sol = system.solve(x0=x0, v0=v0).rhs
    assert sol.has(Float)
    assert not sol.has(sin, cos)
    rates = {f.args[0].coeff(t) for f in sol.atoms(exp)}
    alpha = Rational(repr(rv)) / (2 * Rational(repr(mv)))  # the decimals, exactly
    assert rates == {-Float(alpha, 15)}
    slope = Rational(repr(v0)) + alpha * Rational(repr(x0))
    expected = (Float(x0, 15) + Float(slope, 15) * t) * exp(-Float(alpha, 15) * t)
    assert sympy.expand(sol - expected) == 0
    # and it solves the equation (scipy's solve_ivp)
    ivp = _ivp(system, Harmonic(0, 1), x0, v0, 10)
    times = np.linspace(0, 10, 21)
    np.testing.assert_allclose(sym.lambdify_solution(sol)(times), ivp.sol(times)[0], atol=1e-9)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("r_value", "damping"),
    [(2.0000000000000004, Damping.OVERDAMPED), (2 - 2e-16, Damping.UNDERDAMPED)],
    ids=["just-overdamped", "just-underdamped"],
)
def test_floats_next_to_critical_damping(r_value, damping):
    # d = r^2 - 4 = +-8.9e-16 in the decimals typed: a NearCriticalWarning, and the case
    # and the form of solve() follow d: e^{-a t} times cosh/sinh (overdamped, the form
    # that does not cancel) or cos/sin (underdamped)
    with pytest.warns(NearCriticalWarning, match="Oscillator.critically_damped"):
        system = Oscillator(1, r_value, 1)
    assert system.damping is damping
    sol = system.solve(x0=1, v0=0.5).rhs
    assert not sol.has(sympy.nan, sympy.zoo, sympy.oo)
    rates = {f.args[0].coeff(t) for f in sol.atoms(exp)}
    assert len(rates) == 1
    if damping is Damping.OVERDAMPED:
        assert sol.has(sympy.sinh)
        assert sol.has(sympy.cosh)
        assert not sol.has(sin, cos)
    else:
        assert sol.has(sin)
        assert sol.has(cos)
    # expected: scipy's solve_ivp
    ivp = _ivp(system, Harmonic(0, 1), 1.0, 0.5, 10)
    times = np.linspace(0, 10, 21)
    np.testing.assert_allclose(sym.lambdify_solution(sol)(times), ivp.sol(times)[0], atol=1e-9)


@pytest.mark.parametrize(
    ("params", "force", "ref_force"),
    [
        ((1, 2 * math.sqrt(0.1), 0.1), None, ()),  # the example, just overdamped
        ((0.1, 2 * math.sqrt(0.05), 0.5), None, ()),  # just underdamped
        ((1, 2.000001, 1), Step(2), (("step", 0.0, 2.0),)),  # near, no warning
        ((1, 2.0000000000000004, 1), Harmonic(1, 2), (("harmonic", 1.0, 2.0, "cos"),)),
        ((2, 4.00002, 2), Impulse(3, at=1), (("impulse", 1.0, 3.0),)),
    ],
    ids=["issue", "under", "step", "harmonic", "impulse"],
)
def test_solve_next_to_critical_is_well_conditioned(params, force, ref_force):
    """The printed formula, evaluated with mpmath at 50 digits, against tests/reference.py.

    In the two exponentials' form the coefficients (about 5e7 here) cancel and leave
    7 digits; the hyperbolic form keeps every digit the 15-digit floats carry.
    """
    import warnings

    import reference as ref

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", NearCriticalWarning)
        system = Oscillator(*params)
    x0, v0 = 1.0, 0.3
    sol = system.solve(x0=x0, v0=v0, force=force).rhs
    fn = sympy.lambdify(t, sol, modules="mpmath")
    with mpmath.workdps(50):
        for when in (0.25, 1.5, 4.0, 12.0, 40.0):
            got = fn(mpmath.mpf(when))
            want, _ = ref.state(params, when, x0, v0, ref_force)
            assert abs(got - want) <= 1e-12 * abs(want), (when, got, want)


# -- the phase of a harmonic force (h6) -----------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize(
    ("system", "wave", "force"),
    [
        (Oscillator(1, Rational(1, 4), 4), 2 * cos(2 * t + pi / 3), Harmonic(2, 2, phase=pi / 3)),
        (
            Oscillator(1, 3, 1),
            sin(t / 2 - pi / 4),
            Harmonic(1, Rational(1, 2), kind="sin", phase=-pi / 4),
        ),
        (Oscillator(1, 2, 1), 3 * cos(t + Rational(1, 2)), Harmonic(3, 1, phase=Rational(1, 2))),
        (  # undamped resonance: t sin growth
            Oscillator(1, 0, 4),
            2 * sin(2 * t + pi / 6),
            Harmonic(2, 2, kind="sin", phase=pi / 6),
        ),
    ],
)
def test_harmonic_phase_solves_the_equation(system, wave, force):
    """Exact, residual 0 (at 50 digits) against the force written out by hand, x(0) = 1,
    x'(0) = 0 (checkodesol takes minutes on these radicals)."""
    sol = system.solve(x0=1, v0=0, force=force)
    assert not sol.rhs.has(Float)
    xs = sol.rhs
    mm, rr, kk = system.m, system.r, system.k
    residual = mm * xs.diff(t, 2) + rr * xs.diff(t) + kk * xs - wave
    for point in (Rational(1, 3), Rational(5, 2), 11):
        assert abs(sympy.N(residual.subs(t, point), 50)) < 1e-40
    assert sympy.N(xs.subs(t, 0) - 1, 50) == 0
    assert abs(sympy.N(xs.diff(t).subs(t, 0), 50)) < 1e-45


@pytest.mark.slow
def test_harmonic_phase_matches_dsolve_and_prints_exactly():
    system = Oscillator(1, 2, 5)
    force = Harmonic(2, 1, phase=pi / 3)
    assert sym.force_expression(force) == 2 * cos(t + pi / 3)
    assert system.equation(force).rhs == 2 * cos(t + pi / 3)
    ours = system.solve(force=force)
    ref = sympy.dsolve(system.equation(force), x(t), ics={x(0): 0, x(t).diff(t).subs(t, 0): 0})
    assert sympy.simplify(ours.rhs - ref.rhs) == 0
    # the transform of 2 cos(t + pi/3), by sympy
    lt = sympy.laplace_transform(2 * cos(t + pi / 3), t, s, noconds=True)
    assert sympy.simplify(sym.force_transform(force) - lt) == 0


def test_phase_zero_prints_as_without_a_phase():
    system = Oscillator(1, Rational(1, 4), 4)
    assert str(system.solve(force=Harmonic(2, 2, phase=0))) == str(
        system.solve(force=Harmonic(2, 2))
    )
    assert str(sym.force_expression(Harmonic(2, 2, kind="sin", phase=0))) == "2*sin(2*t)"


def test_float_phase_gives_floats_close_to_the_numeric_layer():
    system = Oscillator(1, 0.25, 4)
    force = Harmonic(2, 1.5, phase=0.7)
    sol = system.solve(x0=0.5, force=force)
    f = sym.lambdify_solution(sol)
    times = np.array([0.3, 2.0, 9.0])
    # independent: scipy's solve_ivp on the equation with the phase written out
    ivp = solve_ivp(
        lambda tt, y: [y[1], 2 * math.cos(1.5 * tt + 0.7) - 0.25 * y[1] - 4 * y[0]],
        (0, 9),
        [0.5, 0.0],
        t_eval=times,
        rtol=1e-12,
        atol=1e-12,
    )
    assert np.allclose(f(times), ivp.y[0], atol=1e-9)


# -- the student's own Symbol("t") (h6) ------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize(
    "theirs",
    [sympy.Symbol("t"), sympy.Symbol("t", positive=True), sympy.Symbol("t", real=True)],
    ids=["plain", "positive", "real"],
)
def test_a_students_own_t_is_the_time(theirs):
    """The force is read in the package's t, and the result comes back in theirs."""
    system = Oscillator(1, 1, 1)
    force = sympy.sin(theirs) + theirs * sympy.exp(-theirs)
    ours = sin(t) + t * exp(-t)
    back = {theirs: t}
    assert system.equation(force).xreplace(back) == system.equation(ours)
    assert system.solve(x0=1, force=force).xreplace(back) == system.solve(x0=1, force=ours)
    assert checkodesol(system.equation(force), system.solve(x0=1, force=force)) == (True, 0)


@pytest.mark.parametrize(
    "theirs",
    [sympy.Symbol("t"), sympy.Symbol("t", positive=True), sympy.Symbol("t", real=True)],
    ids=["plain", "positive", "real"],
)
def test_a_students_t_comes_back(theirs):
    """The issue's homework: solve() and equation() answer in the student's own t, so that
    subs(t, 1.0), float() and lambdify(t, ...) work; the values are the numeric layer's."""
    system = Oscillator(1, Rational(1, 4), 4)
    sol = system.solve(force=2 * sympy.sin(3 * theirs))
    assert sol.free_symbols == {theirs}
    assert sol.lhs == x(theirs)
    times = [0.3, 1.0, 4.5]
    expected = system.response(times, force=Harmonic(2, 3, kind="sin"))  # numeric closed form
    got = [float(sol.rhs.subs(theirs, tv)) for tv in times]
    assert got == pytest.approx(expected, rel=0, abs=1e-12)
    f = sympy.lambdify(theirs, sol.rhs, modules="mpmath")
    assert [float(f(mpmath.mpf(tv))) for tv in times] == pytest.approx(expected, abs=1e-12)
    assert sym.lambdify_solution(sol)(times) == pytest.approx(expected, abs=1e-12)
    eq = system.equation(2 * sympy.sin(3 * theirs))
    assert eq.free_symbols == {theirs}
    assert eq.lhs.has(sympy.Derivative(x(theirs), (theirs, 2)))
    assert sym.force_expression(2 * sympy.sin(3 * theirs)) == 2 * sympy.sin(3 * theirs)
    # with a force in the package's own t, nothing changes
    assert system.solve(force=2 * sin(3 * t)).free_symbols == {t}


@pytest.mark.parametrize(
    "force",
    [
        lambda v: 3 * sympy.sin(v) + DiracDelta(v) + DiracDelta(v - 1),
        lambda v: DiracDelta(v - 1),
        lambda v: sympy.sin(v) * DiracDelta(v - 2, 1),
    ],
)
@pytest.mark.parametrize("declared", [{"positive": True}, {"nonzero": True, "real": True}])
def test_a_positive_t_with_a_dirac_delta_is_refused(force, declared):
    """sympy makes DiracDelta(t) 0 for a positive t before we see it: refused, said why."""
    theirs = sympy.Symbol("t", **declared)
    assert DiracDelta(theirs) == 0  # the trap itself, in sympy
    system = Oscillator(1, 1, 1)
    for call in (system.solve, system.equation, sym.force_expression):
        with pytest.raises(
            ValueError, match=r"declared .*DiracDelta\(t\) is already 0.*real=True"
        ):
            call(force=force(theirs))


def test_a_real_students_t_keeps_its_impulse_at_zero():
    """With a real (not positive) t of their own the blow at 0 acts: x = e^{-t/2} ... from
    rest is the free motion from (0, 1/m), checked by sympy's dsolve."""
    theirs = sympy.Symbol("t", real=True)
    system = Oscillator(1, 1, 1)
    sol = system.solve(force=DiracDelta(theirs))
    free = sympy.dsolve(
        system.equation().xreplace({t: theirs}),
        x(theirs),
        ics={x(0): 0, x(theirs).diff(theirs).subs(theirs, 0): 1},
    )
    for tv in (Rational(1, 2), 3):
        assert abs(_num(sol.rhs.subs(theirs, tv) - free.rhs.subs(theirs, tv), 0)) < 1e-30


def test_other_symbols_are_still_refused():
    with pytest.raises(ValueError, match=r"expression of t only, got .* \(also in tau\)"):
        Oscillator(1, 1, 1).solve(force=sympy.sin(sympy.Symbol("tau")))


def test_star_import_binds_no_symbols():
    namespace: dict = {"t": "the student's time array"}
    exec("from oscillation import *", namespace)
    assert namespace["t"] == "the student's time array"
    assert "s" not in namespace
    assert "omega" not in namespace
    assert "Sampled" in namespace
    assert "Harmonic" in namespace
    assert osc.t is t
    assert osc.s is s
    assert osc.omega is sym.omega


SYMBOL_NAMES = [
    "t",
    "s",
    "omega",
    "x",
    "X",
    "F",
    "m",
    "r",
    "k",
    "x_0",
    "v_0",
    "d",
    "F_0",
    "eps",
    "a",
]


def test_symbolic_star_import_leaves_a_students_variables_alone():
    """``from oscillation.symbolic import *`` binds the functions, not t, m, r, k, ...;
    the symbols stay importable by name."""
    namespace: dict = {name: f"the student's {name}" for name in SYMBOL_NAMES}
    exec("from oscillation.symbolic import *", namespace)
    for name in SYMBOL_NAMES:
        assert namespace[name] == f"the student's {name}", name
        assert name not in sym.__all__
    assert namespace["solve"] is sym.solve
    assert namespace["general_solution"] is sym.general_solution
    exec("from oscillation.symbolic import t, m, omega", namespace)
    assert namespace["t"] is t
    assert namespace["m"] is m
    assert namespace["t"].is_real
    assert namespace["t"].is_positive is None
    assert namespace["omega"] is sym.omega


@pytest.mark.parametrize("params", [(1, 0, 4), (1, 0.5, 4), (1, 4, 4), (1, 5, 1)])
def test_ramp_solution_is_the_numeric_response(params):
    """The exact ramp solution, lambdified, against the numeric layer (floats in)."""
    system = Oscillator(*params)
    force = Ramp(2, at=1) - Ramp(2, at=3)
    times = np.array([0.5, 1.0, 1.7, 3.0, 4.2, 9.0])
    exact = sym.solve(Oscillator(*(sympy.nsimplify(p) for p in params)), force=force).rhs
    values = [float(sympy.N(exact.subs(t, sympy.nsimplify(v)), 30)) for v in times]
    np.testing.assert_allclose(system.response(times, force=force), values, rtol=1e-12, atol=1e-15)


def test_ramp_expression_and_transform():
    assert sym.force_expression(Ramp(3, at=2)) == 3 * (t - 2) * Heaviside(t - 2)
    assert sym.force_transform(Ramp(Fraction(1, 2), at=1)) == exp(-s) / (2 * s**2)
    assert (
        sympy.simplify(
            sympy.laplace_transform((t - 2) * Heaviside(t - 2), t, s, noconds=True)
            - sym.force_transform(Ramp(1, at=2))
        )
        == 0
    )
