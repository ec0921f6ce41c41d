"""The symbolic layer: equation of motion, Laplace route, exact solutions, formulas.

Everything here is sympy. :func:`solve` does not call ``dsolve``: it takes the
Laplace route, ``X(s) = (m s x0 + m v0 + r x0 + F(s)) / (m s^2 + r s + k)``, and
inverts each piece through closed forms whose coefficients are computed exactly
(one per damping case, decided by the exact sign of ``d = r^2 - 4 m k``). A force
given as a sympy expression of :data:`t` goes through ``laplace_transform`` and
``inverse_laplace_transform`` instead.

Known traps this module steers clear of:

- :data:`t` is real, not positive (a positive ``t`` makes ``DiracDelta(t)`` vanish);
- an impulse at ``t = 0`` gives the full response (``dsolve`` gives half of it);
- floats are turned into rationals (by their shortest decimal representation)
  before any transform, and the result back into floats ("floats give floats");
- the general solutions of :func:`general_solution` each hold in one damping case
  only, so they are never turned into numeric functions here.

Examples
--------
>>> from oscillation import Oscillator, Impulse
>>> Oscillator(1, 0, 1).solve(x0=2)
Eq(x(t), 2*cos(t))
>>> sol = Oscillator(1, 3, 1).solve(force=Impulse(at=0, strength=1))
>>> sol.rhs.subs(t, 0), sol.rhs.diff(t).subs(t, 0).expand()  # x(0+) = 0, x'(0+) = 1/m
(0, 1)
"""

from __future__ import annotations

import numbers
from typing import TYPE_CHECKING, Any

import sympy
from sympy import (
    Add,
    DiracDelta,
    Eq,
    Float,
    Function,
    Heaviside,
    I,
    Integer,
    Rational,
    Symbol,
    atan2,
    cos,
    exp,
    sin,
    sqrt,
)

from ._numbers import _is_sympy, check_number, exact, is_exact, sign, to_sympy
from .forcing import ELEMENTARY, Force, Harmonic, Impulse, Pulse, Step
from .model import Damping, Oscillator, _check_system

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "F_0",
    "F",
    "X",
    "a",
    "amplitude_phase",
    "classify",
    "d",
    "damping_conditions",
    "delta_eps",
    "delta_eps_area",
    "delta_eps_limit",
    "delta_eps_response",
    "delta_eps_transform",
    "eps",
    "equation",
    "equation_in_d",
    "force_expression",
    "force_transform",
    "general_solution",
    "inverse_laplace",
    "k",
    "lambdify_solution",
    "laplace_equation",
    "laplace_solution",
    "m",
    "magnitude",
    "mass_from_discriminant",
    "omega",
    "peak_amplitude",
    "phase",
    "r",
    "resonance_frequency",
    "s",
    "solve",
    "steady_state",
    "t",
    "transfer_function",
    "v_0",
    "x",
    "x_0",
]

# -- the symbols used in every expression --------------------------------------------
t = Symbol("t", real=True)
"""Time. Real, *not* positive: a positive ``t`` makes ``DiracDelta(t)`` vanish."""
s = Symbol("s")
"""The Laplace variable."""
omega = Symbol("omega", positive=True)
"""The angular frequency of a harmonic force."""
x = Function("x")
"""The displacement ``x(t)``."""
X = Function("X")
"""The Laplace transform ``X(s)`` of the displacement."""
F = Function("F")
"""The Laplace transform ``F(s)`` of the force."""
m, r, k = sympy.symbols("m r k", positive=True)
"""Mass, damping constant and spring constant of the general (symbolic) oscillator."""
x_0, v_0 = sympy.symbols("x_0 v_0", real=True)
"""Initial displacement and velocity of the general solutions."""
d = Symbol("d", real=True)
"""The discriminant ``d = r^2 - 4 m k`` that decides the damping case."""
F_0 = Symbol("F_0", positive=True)
"""The amplitude of a harmonic force in the general formulas."""
eps = Symbol("epsilon", positive=True)
"""The width of the rectangular pulse ``delta_eps``."""
a = Symbol("a", nonnegative=True)
"""The start of a pulse or blow in the general formulas."""


# -- numbers -------------------------------------------------------------------------
def _rational(value: Any) -> Any:
    """An exact sympy number for ``value`` (floats by their shortest decimal form, as
    everywhere in the package: see :func:`oscillation._numbers.exact`)."""
    if _is_sympy(value) or (isinstance(value, numbers.Real) and not isinstance(value, bool)):
        return to_sympy(exact(value))
    raise TypeError(f"expected a real number, got {value!r} ({type(value).__name__})")


def _as_sympy(value: Any) -> Any:
    """``value`` as a sympy number that keeps its kind: floats stay Floats."""
    if _is_sympy(value):
        return value
    if isinstance(value, numbers.Rational) and not isinstance(value, bool):
        return Rational(int(value.numerator), int(value.denominator))
    return Float(float(value))


def _force_numbers(force: Force) -> tuple[Any, ...]:
    if isinstance(force, Impulse):
        return (force.at, force.strength)
    if isinstance(force, Pulse):
        return (force.at, force.width, force.strength)
    if isinstance(force, Step):
        return (force.at, force.amplitude)
    if isinstance(force, Harmonic):
        return (force.amplitude, force.omega)
    return ()


def _check_force(force: Any) -> Any:
    """``force`` if it is None, a known force or a sympy expression of ``t``; else raise."""
    if force is None or isinstance(force, Force):
        for term in () if force is None else force.terms:
            if not isinstance(term, ELEMENTARY):
                raise TypeError(f"force must be a known force class, got {term!r}")
        return force
    if isinstance(force, str):
        raise TypeError(
            f"force must be a Force or a sympy expression of t, got the string {force!r}"
            " (strings are never parsed)"
        )
    if isinstance(force, numbers.Number) and not isinstance(force, bool):
        return _as_sympy(check_number("force", force))
    if not isinstance(force, sympy.Expr):
        raise TypeError(
            f"force must be a Force or a sympy expression of t, got {force!r}"
            f" ({type(force).__name__})"
        )
    if force.has(sympy.core.function.AppliedUndef) or force.has(sympy.Derivative):
        raise ValueError(f"force must be an explicit expression of t, got {force}")
    others = force.free_symbols - {t}
    if others:
        names = ", ".join(sorted(str(v) for v in others))
        raise ValueError(f"force must be an expression of t only, got {force} (also in {names})")
    if force.has(I) or force.is_real is False:
        raise ValueError(f"force must be real, got {force}")
    return force


def _all_exact(system: Oscillator, values: tuple[Any, ...], force: Any) -> bool:
    nums = (system.m, system.r, system.k, *values)
    if isinstance(force, Force):
        for term in force.terms:
            nums += _force_numbers(term)
    elif isinstance(force, sympy.Basic) and force.has(Float):
        return False
    return all(is_exact(v) for v in nums)


def _params(system: Oscillator) -> tuple[Any, Any, Any]:
    return tuple(to_sympy(v) for v in system._exact)


def _to_floats(expr: Any) -> Any:
    """Every number in ``expr`` as a 15-digit Float (integer powers stay integers)."""
    return sympy.nfloat(expr, n=15)


def _tidy(c: Any) -> Any:
    """A coefficient in a plain form: radicals out of denominators, then expanded."""
    if c.is_Rational or not c.has(sympy.Pow):
        return c
    return sympy.expand(sympy.radsimp(c))


# -- the plant 1/(m s^2 + r s + k) ---------------------------------------------------
class _Plant:
    """Inverse transforms of ``(a1 s + a0) / (m s^2 + r s + k)``, one closed form per case."""

    def __init__(self, mm: Any, rr: Any, kk: Any, damping: Damping) -> None:
        self.m, self.r, self.k, self.damping = mm, rr, kk, damping
        disc = rr**2 - 4 * mm * kk
        self.alpha = rr / (2 * mm)
        if damping is Damping.UNDAMPED:
            self.w0 = sqrt(kk / mm)
        elif damping is Damping.UNDERDAMPED:
            self.beta = sqrt(-disc) / (2 * mm)
        elif damping is Damping.OVERDAMPED:
            gamma = sqrt(disc) / (2 * mm)
            self.s1, self.s2 = -self.alpha + gamma, -self.alpha - gamma

    def inverse(self, a1: Any, a0: Any, tau: Any) -> Any:
        """``L^{-1}[(a1 s + a0)/(m s^2 + r s + k)]`` at time ``tau``."""
        mm = self.m
        if self.damping is Damping.UNDAMPED:
            w0 = self.w0
            return _tidy(a1 / mm) * cos(w0 * tau) + _tidy(a0 / (mm * w0)) * sin(w0 * tau)
        if self.damping is Damping.UNDERDAMPED:
            decay = exp(-self.alpha * tau)
            c1 = _tidy(a1 / mm)
            c2 = _tidy((a0 - a1 * self.alpha) / (mm * self.beta))
            return c1 * decay * cos(self.beta * tau) + c2 * decay * sin(self.beta * tau)
        if self.damping is Damping.CRITICAL:
            decay = exp(-self.alpha * tau)
            return _tidy(a1 / mm) * decay + _tidy((a0 - a1 * self.alpha) / mm) * tau * decay
        s1, s2 = self.s1, self.s2
        c1 = _tidy((a1 * s1 + a0) / (mm * (s1 - s2)))
        c2 = _tidy(-(a1 * s2 + a0) / (mm * (s1 - s2)))
        return c1 * exp(s1 * tau) + c2 * exp(s2 * tau)

    def free(self, x0: Any, v0: Any, tau: Any) -> Any:
        """The free motion from ``x(0) = x0``, ``x'(0) = v0``."""
        return self.inverse(self.m * x0, self.m * v0 + self.r * x0, tau)

    def step(self, tau: Any, height: Any = 1) -> Any:
        """The response to ``height * u(t)`` (a step at 0) from rest."""
        c = height / self.k
        return c - self.inverse(c * self.m, c * self.r, tau)

    def harmonic(self, amplitude: Any, w: Any, kind: str) -> Any:
        """The response to ``amplitude * cos(w t)`` (or sin) from rest."""
        mm, rr, kk = self.m, self.r, self.k
        delta = kk - mm * w**2
        denom = delta**2 + (rr * w) ** 2
        if denom == 0:  # undamped resonance: the t sin(w t) growth
            if kind == "cos":
                forced = _tidy(amplitude / (2 * mm * w)) * t * sin(w * t)
            else:
                c = _tidy(amplitude / (2 * mm * w**2))
                forced = c * sin(w * t) - _tidy(c * w) * t * cos(w * t)
            return forced
        if kind == "cos":
            cc, cs = amplitude * delta / denom, amplitude * rr * w / denom
        else:
            cc, cs = -amplitude * rr * w / denom, amplitude * delta / denom
        cc, cs = _tidy(cc), _tidy(cs)
        steady = cc * cos(w * t) + cs * sin(w * t)
        return steady + self.free(-cc, -cs * w, t)


def _shifted(expr_of_tau: Any, tau: Symbol, at: Any) -> Any:
    """``expr(t - at) u(t - at)``; for ``at = 0`` just ``expr(t)`` (t >= 0)."""
    if at == 0:
        return expr_of_tau.subs(tau, t)
    return Heaviside(t - at) * expr_of_tau.subs(tau, t - at)


def _plant(system: Oscillator) -> _Plant:
    return _Plant(*_params(system), system.damping)


# -- the rectangular pulse, shared by the force classes and the paper's delta_eps ------
def _pulse_expression(at: Any, width: Any, strength: Any) -> Any:
    """``strength * (u(t - at) - u(t - at - width)) / width`` from sympy values."""
    return strength / width * (Heaviside(t - at) - Heaviside(t - at - width))


def _pulse_transform(at: Any, width: Any, strength: Any) -> Any:
    """The Laplace transform of :func:`_pulse_expression`."""
    return strength * exp(-at * s) * (1 - exp(-width * s)) / (width * s)


def _pulse_response(plant: _Plant, at: Any, width: Any, strength: Any) -> Any:
    """The response from rest to :func:`_pulse_expression`: two shifted step responses."""
    tau = Symbol("tau", real=True)
    shape = plant.step(tau, strength / width)
    return _shifted(shape, tau, at) - _shifted(shape, tau, at + width)


# -- forces as expressions and transforms ---------------------------------------------
def force_expression(force: Any, *, exact: bool = False) -> Any:
    """The force ``f(t)`` as a sympy expression of :data:`t`.

    Parameters
    ----------
    force : Force, sympy expression of t, number or None
        ``None`` is no force (0).
    exact : bool
        Convert floats to rationals (by their shortest decimal form).

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> from oscillation import Impulse, Pulse, Harmonic
    >>> force_expression(Impulse(at=sympy.pi, strength=5))
    5*DiracDelta(t - pi)
    >>> force_expression(Pulse(at=sympy.pi, width=3, strength=5))
    5*Heaviside(t - pi)/3 - 5*Heaviside(t - pi - 3)/3
    >>> force_expression(Harmonic(2, 2, kind="sin") + Impulse(1))
    2*sin(2*t) + DiracDelta(t - 1)
    >>> force_expression("sin(t)")
    Traceback (most recent call last):
    ...
    TypeError: force must be a Force or a sympy expression of t, got the string 'sin(t)'
    (strings are never parsed)
    """
    force = _check_force(force)
    num = _rational if exact else _as_sympy
    if force is None:
        return Integer(0)
    if isinstance(force, sympy.Expr):
        return sympy.nsimplify(force, rational=True) if exact and force.has(Float) else force
    total = Integer(0)
    for term in force.terms:
        if isinstance(term, Impulse):
            total += num(term.strength) * DiracDelta(t - num(term.at))
        elif isinstance(term, Pulse):
            total += _pulse_expression(num(term.at), num(term.width), num(term.strength))
        elif isinstance(term, Step):
            total += num(term.amplitude) * Heaviside(t - num(term.at))
        else:
            wave = cos if term.kind == "cos" else sin
            total += num(term.amplitude) * wave(num(term.omega) * t)
    return total


def _laplace_of_expression(expr: Any) -> Any:
    transform = sympy.laplace_transform(expr, t, s, noconds=True)
    if transform.has(sympy.LaplaceTransform) or transform.has(sympy.Integral):
        raise ValueError(f"force {expr} has no Laplace transform that sympy can compute")
    return transform


def force_transform(force: Any) -> Any:
    """The Laplace transform ``F(s)`` of a force (exact: floats become rationals).

    Parameters
    ----------
    force : Force, sympy expression of t, number or None
        ``None`` is no force (0); an expression goes through ``laplace_transform``.

    Returns
    -------
    sympy.Expr
        ``F(s)``, an expression of :data:`s`.

    Examples
    --------
    >>> from oscillation import Impulse, Pulse, Harmonic, Step
    >>> force_transform(Impulse(at=sympy.pi, strength=5))
    5*exp(-pi*s)
    >>> force_transform(Pulse(at=0, width=3))
    (1 - exp(-3*s))/(3*s)
    >>> force_transform(Harmonic(2, 2))
    2*s/(s**2 + 4)
    >>> force_transform(t * sympy.exp(-t))
    (s + 1)**(-2)
    """
    force = _check_force(force)
    if force is None:
        return Integer(0)
    if isinstance(force, sympy.Expr):
        return _laplace_of_expression(force_expression(force, exact=True))
    total = Integer(0)
    for term in force.terms:
        if isinstance(term, Impulse):
            total += _rational(term.strength) * exp(-_rational(term.at) * s)
        elif isinstance(term, Pulse):
            total += _pulse_transform(*(_rational(v) for v in _force_numbers(term)))
        elif isinstance(term, Step):
            total += _rational(term.amplitude) * exp(-_rational(term.at) * s) / s
        else:
            amp, w = _rational(term.amplitude), _rational(term.omega)
            total += amp * (s if term.kind == "cos" else w) / (s**2 + w**2)
    return total


# -- the equation of motion and the Laplace route -------------------------------------
def equation(system: Oscillator, force: Any = None) -> Any:
    """The equation of motion ``m x'' + r x' + k x = f(t)`` as a sympy ``Eq``.

    Parameters
    ----------
    system : Oscillator
    force : Force, sympy expression of t, or None

    Returns
    -------
    sympy.Eq

    Examples
    --------
    >>> from oscillation import Oscillator, Impulse
    >>> equation(Oscillator(1, 3, 1), Impulse(at=sympy.pi, strength=5))
    Eq(x(t) + 3*Derivative(x(t), t) + Derivative(x(t), (t, 2)), 5*DiracDelta(t - pi))
    >>> equation(Oscillator(1, 0.25, 4))
    Eq(4*x(t) + 0.25*Derivative(x(t), t) + Derivative(x(t), (t, 2)), 0)
    """
    system = _check_system(system)
    mm, rr, kk = (_as_sympy(v) for v in (system.m, system.r, system.k))
    xt = x(t)
    lhs = mm * xt.diff(t, 2) + rr * xt.diff(t) + kk * xt
    return Eq(lhs, force_expression(force))


def _symbolic_params(system: Oscillator | None) -> tuple[Any, Any, Any]:
    if system is None:
        return m, r, k
    return tuple(_as_sympy(v) for v in (_check_system(system).m, system.r, system.k))


def laplace_equation(system: Oscillator | None = None, force: Any = None) -> Any:
    """The transformed equation of motion, with the initial values ``x(0)``, ``x'(0)``.

    ``m (s^2 X - s x(0) - x'(0)) + r (s X - x(0)) + k X = F(s)``, written out as the
    paper prints it. Without a system it is in the symbols :data:`m`, :data:`r`,
    :data:`k`; without a force the right side is ``F(s)``.

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.
    force : Force, sympy expression of t, or None
        Its transform is the right side; ``None`` leaves ``F(s)``.

    Returns
    -------
    sympy.Eq
        The equation, linear in ``X(s)``.

    Examples
    --------
    >>> laplace_equation()
    Eq(k*X(s) + m*s**2*X(s) - m*s*x(0) - m*Subs(Derivative(x(t), t), t, 0)
       + r*s*X(s) - r*x(0), F(s))
    """
    mm, rr, kk = _symbolic_params(system)
    xs, x00 = X(s), x(0)
    v00 = sympy.Subs(x(t).diff(t), t, 0)
    lhs = sympy.expand(mm * (s**2 * xs - s * x00 - v00) + rr * (s * xs - x00) + kk * xs)
    rhs = F(s) if force is None else force_transform(force)
    return Eq(lhs, rhs)


def laplace_solution(
    system: Oscillator | None = None,
    x0: Any = None,
    v0: Any = None,
    force: Any = None,
) -> Any:
    """``X(s)`` solved from :func:`laplace_equation`.

    ``X(s) = (m s x(0) + m x'(0) + r x(0) + F(s)) / (m s^2 + r s + k)``.

    ``x0``, ``v0`` left as ``None`` stay the symbols ``x(0)``, ``x'(0)``.

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.
    x0, v0 : number or None
        ``x(0)`` and ``x'(0)``; ``None`` keeps the symbols.
    force : Force, sympy expression of t, or None
        Its transform replaces ``F(s)``; ``None`` leaves ``F(s)``.

    Returns
    -------
    sympy.Eq
        ``Eq(X(s), ...)``.

    Examples
    --------
    >>> laplace_solution()
    Eq(X(s), (m*s*x(0) + m*Subs(Derivative(x(t), t), t, 0) + r*x(0) + F(s))/(k + m*s**2 + r*s))
    >>> from oscillation import Oscillator
    >>> laplace_solution(x0=0, v0=0)
    Eq(X(s), F(s)/(k + m*s**2 + r*s))
    >>> from oscillation import Impulse
    >>> laplace_solution(Oscillator(1, 1, 1), x0=2, v0=0, force=Impulse(0, 3))
    Eq(X(s), (2*s + 5)/(s**2 + s + 1))
    """
    eq = laplace_equation(system, force)
    diff = sympy.expand(eq.lhs - eq.rhs)
    coeff = diff.coeff(X(s))
    rest = diff - coeff * X(s)
    subs = {}
    if x0 is not None:
        subs[x(0)] = _as_sympy(check_number("x0", x0))
    if v0 is not None:
        subs[sympy.Subs(x(t).diff(t), t, 0)] = _as_sympy(check_number("v0", v0))
    numerator = sympy.collect(sympy.expand(-rest.subs(subs)), s)
    return Eq(X(s), numerator / sympy.collect(coeff, s))


def transfer_function(system: Oscillator | None = None) -> Any:
    """``H(s) = 1 / (m s^2 + r s + k)``: ``X(s) = H(s) F(s)`` from rest.

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.

    Returns
    -------
    sympy.Expr
        ``H(s)``, a rational function of :data:`s` (floats stay floats).

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> transfer_function(Oscillator(1, 0.25, 4))
    1/(s**2 + 0.25*s + 4)
    >>> transfer_function()
    1/(k + m*s**2 + r*s)
    """
    mm, rr, kk = _symbolic_params(system)
    return 1 / (mm * s**2 + rr * s + kk)


def _split_exponentials(expr: Any) -> list[tuple[Any, Any]]:
    """``expr`` as a list of ``(a, R(s))`` with ``expr = sum R(s) exp(-a s)``."""
    pieces: dict[Any, Any] = {}
    for term in Add.make_args(sympy.expand(expr)):
        shift = Integer(0)
        rest = Integer(1)
        for factor in sympy.Mul.make_args(term):
            if isinstance(factor, exp) and factor.args[0].has(s):
                coeff, indep = factor.args[0].as_independent(s, as_Add=True)
                slope = sympy.cancel(indep / s)
                if slope.has(s):
                    raise ValueError(f"cannot invert {expr}: exp of a non-linear function of s")
                shift += -slope
                if coeff != 0:
                    rest *= exp(coeff)
            else:
                rest *= factor
        pieces[shift] = pieces.get(shift, Integer(0)) + rest
    return list(pieces.items())


def inverse_laplace(transform: Any) -> Any:
    """The inverse Laplace transform for ``t >= 0`` (no ``Heaviside(t)`` factor).

    Each term ``R(s) exp(-a s)`` becomes ``r(t - a) u(t - a)``; the rational parts
    ``R`` are inverted by sympy.

    Parameters
    ----------
    transform : sympy expression of s
        A sum of rational functions of :data:`s` times ``exp(-a s)`` factors.

    Returns
    -------
    sympy.Expr
        The original function of :data:`t`, for ``t >= 0``.

    Raises
    ------
    ValueError
        For a transform sympy cannot invert, or ``exp`` of a non-linear function of s.

    Examples
    --------
    >>> inverse_laplace(5 * sympy.exp(-sympy.pi * s) / (s**2 + 1))  # 5 sin(t - pi) u(t - pi)
    -5*sin(t)*Heaviside(t - pi)
    >>> inverse_laplace(1 / (s + 2))
    exp(-2*t)
    """
    if not isinstance(transform, sympy.Expr):
        raise TypeError(f"transform must be a sympy expression of s, got {transform!r}")
    total = Integer(0)
    tau = Symbol("tau", positive=True)
    for shift, rational in _split_exponentials(transform):
        part = sympy.inverse_laplace_transform(rational, s, tau)
        if part.has(sympy.InverseLaplaceTransform):
            raise ValueError(f"cannot invert {rational} (the transform of a force?)")
        part = part.subs(Heaviside(tau), 1)
        total += _shifted(part, tau, shift)
    return total


# -- solving ---------------------------------------------------------------------------
def solve(system: Oscillator, x0: Any = 0, v0: Any = 0, force: Any = None) -> Any:
    """The exact solution ``Eq(x(t), ...)`` of ``m x'' + r x' + k x = f(t)`` for ``t >= 0``.

    Exact inputs (int, Fraction, sympy numbers) give an exact result; if any input
    is a float the problem is solved in rationals and the result is given in floats.

    Parameters
    ----------
    system : Oscillator
    x0, v0 : number
        ``x(0)`` and ``x'(0)`` (just before any impulse at ``t = 0``).
    force : Impulse, Pulse, Step, Harmonic, their sum, a sympy expression of t, or None

    Returns
    -------
    sympy.Eq
        ``x(t)`` for ``t >= 0``; forces switched on at ``a > 0`` appear through
        ``Heaviside(t - a)``. An impulse at ``t = 0`` acts in full.

    Raises
    ------
    TypeError
        For a force that is neither a known class nor a sympy expression (strings too).
    ValueError
        For an expression with other symbols than ``t``, or without a Laplace transform.

    Examples
    --------
    >>> from oscillation import Oscillator, Impulse, Harmonic
    >>> solve(Oscillator(1, 2, 1), x0=2)
    Eq(x(t), 2*t*exp(-t) + 2*exp(-t))
    >>> solve(Oscillator(1, 3, 1), force=Impulse(sympy.pi, 5))
    Eq(x(t), (-sqrt(5)*exp((-3/2 - sqrt(5)/2)*(t - pi))
              + sqrt(5)*exp((-3/2 + sqrt(5)/2)*(t - pi)))*Heaviside(t - pi))
    >>> solve(Oscillator(1, 0.25, 4), force=Harmonic(2, 2))  # floats give floats
    Eq(x(t), 4.0*sin(2.0*t) - 4.00783546294496*exp(-0.125*t)*sin(1.99608992783391*t))
    >>> solve(Oscillator(1, 0, 4), force=Harmonic(4, 2))  # undamped resonance
    Eq(x(t), t*sin(2*t))
    >>> solve(Oscillator(1, 0, 1), force=sympy.exp(-t))
    Eq(x(t), sin(t)/2 - cos(t)/2 + exp(-t)/2)
    """
    system = _check_system(system)
    x0 = check_number("x0", x0)
    v0 = check_number("v0", v0)
    force = _check_force(force)
    exact_inputs = _all_exact(system, (x0, v0), force)
    plant = _plant(system)
    total = plant.free(_rational(x0), _rational(v0), t)
    total += _forced(plant, force)
    if not exact_inputs:
        total = _to_floats(total)
    return Eq(x(t), total, evaluate=False)


def _forced(plant: _Plant, force: Any) -> Any:
    """The response to ``force`` from rest (t >= 0)."""
    if force is None:
        return Integer(0)
    if isinstance(force, sympy.Expr):
        expr = force_expression(force, exact=True)
        transform = _laplace_of_expression(expr)
        return inverse_laplace(transform / (plant.m * s**2 + plant.r * s + plant.k))
    tau = Symbol("tau", real=True)
    total = Integer(0)
    for term in force.terms:
        if isinstance(term, Impulse):
            shape = plant.inverse(0, _rational(term.strength), tau)
            total += _shifted(shape, tau, _rational(term.at))
        elif isinstance(term, Step):
            shape = plant.step(tau, _rational(term.amplitude))
            total += _shifted(shape, tau, _rational(term.at))
        elif isinstance(term, Pulse):
            total += _pulse_response(plant, *(_rational(v) for v in _force_numbers(term)))
        else:
            total += plant.harmonic(_rational(term.amplitude), _rational(term.omega), term.kind)
    return total


def lambdify_solution(solution: Any) -> Any:
    """A numpy function of ``t`` for one *specific* solution from :func:`solve`.

    Only for a solution with numeric parameters (the general solutions of
    :func:`general_solution` hold in one damping case only and are not for this).
    ``Heaviside`` is evaluated as 1 at its jump, like the numeric core.

    Parameters
    ----------
    solution : sympy.Eq or sympy.Expr
        ``Eq(x(t), ...)`` from :func:`solve`, or its right side: a function of
        :data:`t` only.

    Returns
    -------
    callable
        ``f(times)``: a float array shaped like ``times``, or a ``numpy.float64`` for
        a scalar time (as :meth:`oscillation.Oscillator.response` gives).

    Raises
    ------
    ValueError
        When the solution has other free symbols than :data:`t`.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> f = lambdify_solution(Oscillator(1, 0, 1).solve(x0=2))
    >>> f([0.0, 3.141592653589793]).round(12)
    array([ 2., -2.])
    >>> type(f(0.0)).__name__, float(f(0.0))
    ('float64', 2.0)
    """
    import numpy as np

    expr = solution.rhs if isinstance(solution, sympy.Eq) else solution
    if expr.free_symbols - {t}:
        raise ValueError(f"solution must be a function of t only, got {expr}")
    expr = expr.replace(Heaviside, lambda arg, *rest: Heaviside(arg, 1))
    fn = sympy.lambdify(t, expr, modules="numpy")

    def evaluate(times: np.typing.ArrayLike) -> np.ndarray | np.float64:
        times = np.asarray(times, dtype=float)
        values = np.broadcast_to(np.asarray(fn(times), dtype=float), times.shape).copy()
        return values[()] if values.ndim == 0 else values  # a scalar t gives a np.float64

    return evaluate


# -- the paper's general derivation through d ------------------------------------------
def mass_from_discriminant() -> Any:
    """``m`` solved from ``d = r^2 - 4 m k``: ``(r^2 - d) / (4 k)`` (the paper's ``mv``).

    Returns
    -------
    sympy.Expr
        ``m`` in terms of :data:`d`, :data:`r`, :data:`k`.

    Examples
    --------
    >>> mass_from_discriminant()
    (-d + r**2)/(4*k)
    """
    (solution,) = sympy.solve(Eq(d, r**2 - 4 * m * k), m)
    return solution


def equation_in_d(d_symbol: Any = d) -> Any:
    """The free equation with ``m`` replaced through ``d``, times ``4k``.

    ``(r^2 - d) x'' + 4 k (r x' + k x) = 0``: overdamped for ``d > 0``, critically
    damped for ``d = 0``, underdamped for ``d < 0``.

    Parameters
    ----------
    d_symbol : sympy.Symbol
        The symbol standing for ``d`` (default :data:`d`; one with a sign assumption
        lets sympy pick the case's solutions).

    Returns
    -------
    sympy.Eq
        The equation, in ``x(t)`` and the symbols ``r``, ``k``, ``d``.

    Examples
    --------
    >>> equation_in_d()
    Eq(4*k*(k*x(t) + r*Derivative(x(t), t)) + (-d + r**2)*Derivative(x(t), (t, 2)), 0)
    """
    xt = x(t)
    lead = (r**2 - d_symbol) * xt.diff(t, 2)
    return Eq(lead + 4 * k * (r * xt.diff(t) + k * xt), 0)


def _solve_in_d(d_symbol: Symbol, x0: Any, v0: Any) -> list[tuple[Any, Any, Any, Any]]:
    """Solve :func:`equation_in_d` with ``d``'s sign given by ``d_symbol``'s assumptions.

    Returns the terms ``(c, rate, wave, beta)`` of ``sum c exp(rate t) wave(beta t)``
    (``wave`` is ``cos``, ``sin`` or ``None`` for a plain exponential).
    """
    lead = r**2 - d_symbol
    roots = list(sympy.roots(sympy.Poly(lead * s**2 + 4 * k * r * s + 4 * k**2, s)))
    if d_symbol.is_negative:  # sympy leaves sqrt(d) alone even for a negative d
        root = roots[0].subs(sqrt(d_symbol), I * sqrt(-d_symbol))
        alpha, beta = sympy.factor(sympy.re(root)), sympy.factor(abs(sympy.im(root)))
        c_sin = sympy.factor((v0 - alpha * x0) / beta)
        return [(x0, alpha, cos, beta), (c_sin, alpha, sin, beta)]
    p, q = sorted((sympy.factor(root) for root in roots), key=sympy.default_sort_key)
    c1 = sympy.factor((v0 - q * x0) / (p - q))
    c2 = sympy.factor((p * x0 - v0) / (p - q))
    return [(c1, p, None, 0), (c2, q, None, 0)]


def _assemble(terms: list[tuple[Any, Any, Any, Any]], tidy: Any = None) -> Any:
    total = Integer(0)
    for c, rate, wave, beta in terms:
        if tidy is not None:
            c, rate, beta = tidy(c), tidy(rate), tidy(beta)
        total += c * exp(rate * t) * (1 if wave is None else wave(beta * t))
    return total


def general_solution(
    damping: Damping,
    x0: Any = x_0,
    v0: Any = v_0,
    *,
    in_d: bool = False,
) -> Any:
    """The free motion of each damping case in the symbols ``m, r, k, x_0, v_0``.

    Derived the paper's way: ``m`` is replaced by ``(r^2 - d)/(4k)``, the sign of
    ``d`` is assumed (``d > 0`` overdamped, ``d < 0`` underdamped), the equation is
    solved with ``x(0) = x0``, ``x'(0) = v0``, and then ``d = r^2 - 4 m k`` is put back.
    The critical case is the limit ``d -> 0`` of the overdamped one, after which
    ``r = sqrt(4 m k)`` is put in. The undamped case solves ``m x'' + k x = 0``.

    Each formula holds in its own case only (never evaluate one outside it).

    Parameters
    ----------
    damping : Damping
    x0, v0 : sympy expression
        Initial values; default the symbols :data:`x_0`, :data:`v_0`.
    in_d : bool
        Return the intermediate form in ``d, r, k`` instead (for the critical case,
        the limit in ``r, k``).

    Returns
    -------
    sympy.Eq
        ``Eq(x(t), ...)``.

    Examples
    --------
    >>> general_solution(Damping.UNDAMPED, v0=0)
    Eq(x(t), x_0*cos(sqrt(k)*t/sqrt(m)))
    >>> general_solution(Damping.CRITICAL, v0=0, in_d=True)
    Eq(x(t), x_0*(2*k*t + r)*exp(-2*k*t/r)/r)
    """
    if not isinstance(damping, Damping):
        raise TypeError(f"damping must be a Damping, got {damping!r}")
    if damping is Damping.UNDAMPED:
        w0 = sqrt(k / m)
        return Eq(x(t), x0 * cos(w0 * t) + v0 / w0 * sin(w0 * t))
    back = {d: r**2 - 4 * m * k}
    if damping is Damping.CRITICAL:
        dp = Symbol("d", positive=True)
        over = _assemble(_solve_in_d(dp, x0, v0))
        limit = sympy.factor(sympy.limit(over, dp, 0))
        if in_d:
            return Eq(x(t), limit)
        at_critical = limit.subs(r, sqrt(4 * m * k))
        return Eq(x(t), sympy.factor(sympy.expand(at_critical)))
    signed = (
        Symbol("d", positive=True) if damping is Damping.OVERDAMPED else Symbol("d", negative=True)
    )
    terms = [
        tuple(v.subs(signed, d) if isinstance(v, sympy.Basic) else v for v in term)
        for term in _solve_in_d(signed, x0, v0)
    ]
    if in_d:
        return Eq(x(t), _assemble(terms))

    def tidy(v: Any) -> Any:
        return sympy.factor(sympy.simplify(v.subs(back))) if isinstance(v, sympy.Basic) else v

    return Eq(x(t), _assemble(terms, tidy))


def classify(m: Any, r: Any, k: Any) -> Damping:
    """The damping case from ``r == 0`` and the exact sign of ``d = r^2 - 4 m k``.

    Works on numbers and on sympy expressions whose sign sympy can decide.

    Parameters
    ----------
    m, r, k : number or sympy expression
        Mass, damping and spring constant (a float is read by its shortest decimal
        form, as in :class:`~oscillation.Oscillator`, so the two always agree).

    Returns
    -------
    Damping
        ``UNDAMPED`` for ``r = 0``, else ``OVERDAMPED``, ``CRITICAL`` or ``UNDERDAMPED``
        for ``d > 0``, ``d = 0``, ``d < 0``.

    Raises
    ------
    ValueError
        When sympy cannot decide the sign of ``d``.

    Examples
    --------
    >>> classify(1, 4, 1), classify(1, 2, 1), classify(1, Rational(1, 5), 1)
    (<Damping.OVERDAMPED: 'overdamped'>, <Damping.CRITICAL: 'critically damped'>,
     <Damping.UNDERDAMPED: 'underdamped'>)
    >>> classify(1, 0, 1)
    <Damping.UNDAMPED: 'undamped'>
    >>> classify(sympy.Symbol("m", positive=True), 1, 1)
    Traceback (most recent call last):
    ...
    ValueError: cannot decide the sign of d = r**2 - 4*m*k = 1 - 4*m
    """
    mm, rr, kk = (_rational(v) for v in (m, r, k))
    if rr == 0:
        return Damping.UNDAMPED
    cases = {1: Damping.OVERDAMPED, 0: Damping.CRITICAL, -1: Damping.UNDERDAMPED}
    return cases[sign(sympy.expand(rr**2 - 4 * mm * kk))]


def damping_conditions() -> dict[Damping, Any]:
    """The condition of each damping case, as sympy relations in ``d`` and ``r``.

    Returns
    -------
    dict
        ``{Damping: relation}``: ``r = 0``, ``d > 0``, ``d = 0``, ``d < 0``.

    Examples
    --------
    >>> damping_conditions()[Damping.OVERDAMPED]
    d > 0
    >>> damping_conditions()[Damping.UNDAMPED]  # kept unevaluated: r is a positive symbol
    Eq(r, 0)
    """
    return {
        Damping.UNDAMPED: Eq(r, 0, evaluate=False),
        Damping.OVERDAMPED: sympy.Gt(d, 0),
        Damping.CRITICAL: Eq(d, 0),
        Damping.UNDERDAMPED: sympy.Lt(d, 0),
    }


# -- frequency response ----------------------------------------------------------------
def _mrk(system: Oscillator | None, mm: Any, rr: Any, kk: Any) -> tuple[Any, Any, Any]:
    base = (m, r, k) if system is None else _symbolic_params(system)
    chosen = (mm, rr, kk)
    return tuple(
        b if c is None else (c if isinstance(c, sympy.Basic) else _as_sympy(c))
        for b, c in zip(base, chosen, strict=True)
    )


def _exact_mrk(
    system: Oscillator | None, mm: Any, rr: Any, kk: Any
) -> tuple[tuple[Any, Any, Any], bool]:
    """The parameters as exact sympy values, and whether every one was given exactly.

    A float (the system's or an override) is read by its shortest decimal form, as in
    :class:`~oscillation.Oscillator`, so a branch decided here is the one the numeric
    layer takes; symbols are kept.
    """
    if system is None:
        base, exact_in = (m, r, k), True
    else:
        base = _params(_check_system(system))
        exact_in = all(is_exact(v) for v in (system.m, system.r, system.k))
    values = []
    for b, c in zip(base, (mm, rr, kk), strict=True):
        if c is None:
            values.append(b)
        else:
            values.append(_rational(c))
            exact_in = exact_in and is_exact(c)
    return (values[0], values[1], values[2]), exact_in


def _floats_unless(exact_in: bool, value: Any) -> Any:
    """``value``, or its 15-digit float form when an input was a float."""
    return value if exact_in or not isinstance(value, sympy.Basic) else _to_floats(value)


def _resonance_margin(mm: Any, rr: Any, kk: Any) -> Any:
    """``w_r^2 = k/m - r^2/(2 m^2)``, or None when it is known not to be positive."""
    margin = kk / mm - rr**2 / (2 * mm**2)
    if margin.is_positive is False:
        return None
    if margin.is_number and margin.is_positive is None:  # pragma: no cover - sympy gave up
        raise ValueError(f"cannot decide the sign of 2*m*k - r**2 = {2 * mm * kk - rr**2}")
    return margin


def magnitude(
    system: Oscillator | None = None,
    *,
    m: Any = None,
    r: Any = None,
    k: Any = None,
    w: Any = omega,
) -> Any:
    """``|H(i w)| = 1 / sqrt((k - m w^2)^2 + r^2 w^2)`` as an expression in :data:`omega`.

    Keyword parameters override the system's (or the general symbols), e.g. a
    symbol ``r`` for the paper's families of curves.

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.
    m, r, k : number or sympy expression, optional
        Replace the system's mass, damping or spring constant.
    w : number or sympy expression
        The angular frequency; default the symbol :data:`omega`.

    Returns
    -------
    sympy.Expr
        ``|H(i w)|`` (floats stay floats).

    Examples
    --------
    >>> magnitude(m=1, r=sympy.Symbol("r", positive=True), k=4)
    1/sqrt(omega**4 + omega**2*r**2 - 8*omega**2 + 16)
    """
    mm, rr, kk = _mrk(system, m, r, k)
    return 1 / sqrt(sympy.expand((kk - mm * w**2) ** 2 + rr**2 * w**2))


def phase(
    system: Oscillator | None = None,
    *,
    m: Any = None,
    r: Any = None,
    k: Any = None,
    w: Any = omega,
) -> Any:
    """``arg H(i w) = atan2(-r w, k - m w^2)``, in ``[-pi, 0]``.

    For ``r = 0``, ``H`` is real: the phase is 0 below the natural frequency, ``-pi``
    above it and ``-pi/2`` at it, the limit of ``arg H(i w0)`` as ``r -> 0+`` (as in
    :func:`oscillation.frequency.frequency_response`).

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.
    m, r, k : number or sympy expression, optional
        Replace the system's mass, damping or spring constant.
    w : number or sympy expression
        The angular frequency; default the symbol :data:`omega`.

    Returns
    -------
    sympy.Expr
        ``arg H(i w)``: an ``atan2``, or for ``r = 0`` a ``Piecewise`` in ``w``.

    Examples
    --------
    >>> phase(m=1, r=sympy.Symbol("r", positive=True), k=4)
    atan2(-omega*r, 4 - omega**2)
    >>> phase(m=1, r=Rational(1, 4), k=4, w=2)
    -pi/2
    >>> phase(m=1, r=0, k=4)
    Piecewise((0, omega**2 < 4), (-pi/2, Eq(omega**2, 4)), (-pi, True))
    >>> phase(m=1, r=0, k=4, w=2)
    -pi/2
    """
    mm, rr, kk = _mrk(system, m, r, k)
    if rr == 0:  # H is real: 0 below the natural frequency, -pi above, -pi/2 at it
        return sympy.Piecewise(
            (0, mm * w**2 < kk), (-sympy.pi / 2, Eq(mm * w**2, kk)), (-sympy.pi, True)
        )
    return atan2(-rr * w, kk - mm * w**2)


def amplitude_phase(system: Oscillator, force: Harmonic) -> tuple[Any, Any]:
    """The steady-state amplitude ``F0 |H(i w)|`` and phase ``arg H(i w)`` of a harmonic force.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    force : Harmonic
        The force ``F0 cos(w t)`` (or ``F0 sin(w t)``).

    Returns
    -------
    (sympy.Expr, sympy.Expr)
        The amplitude and the phase; exact for exact inputs, floats otherwise.

    Raises
    ------
    ValueError
        At undamped resonance (``r = 0``, ``w`` the natural frequency): no steady state.

    Examples
    --------
    >>> from oscillation import Oscillator, Harmonic
    >>> amplitude_phase(Oscillator(1, Rational(1, 4), 4), Harmonic(2, 2))
    (4, -pi/2)
    """
    system = _check_system(system)
    if not isinstance(force, Harmonic):
        raise TypeError(f"force must be a Harmonic, got {force!r}")
    mm, rr, kk = _params(system)
    amp, w = _rational(force.amplitude), _rational(force.omega)
    if rr == 0 and kk == mm * w**2:
        raise ValueError(f"no steady state at undamped resonance (omega = {force.omega})")
    result = (
        sympy.radsimp(amp * magnitude(m=mm, r=rr, k=kk, w=w)),
        phase(m=mm, r=rr, k=kk, w=w),
    )
    if not _all_exact(system, (), force):
        result = tuple(_to_floats(v) for v in result)
    return result


def steady_state(system: Oscillator | None = None, force: Harmonic | None = None) -> Any:
    """The steady state ``F0 |H(i w)| cos(w t + arg H(i w))`` (``sin`` for a sine force).

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without it (and without a force), the general formula in
        ``F_0, m, r, k, omega``.
    force : Harmonic or None
        The harmonic force (required with a system).

    Returns
    -------
    sympy.Expr
        The steady state as an expression of :data:`t`.

    Examples
    --------
    >>> from oscillation import Oscillator, Harmonic
    >>> steady_state(Oscillator(1, Rational(1, 4), 4), Harmonic(2, 2))  # 4 cos(2t - pi/2)
    4*sin(2*t)
    >>> steady_state()
    F_0*cos(omega*t + atan2(-omega*r, k - m*omega**2))/sqrt(k**2 - 2*k*m*omega**2
        + m**2*omega**4 + omega**2*r**2)
    """
    if system is None:
        return F_0 * magnitude() * cos(omega * t + phase())
    amplitude, angle = amplitude_phase(system, force)
    w = _as_sympy(force.omega)
    wave = cos if force.kind == "cos" else sin
    return amplitude * wave(w * t + angle)


def resonance_frequency(
    system: Oscillator | None = None, *, m: Any = None, r: Any = None, k: Any = None
) -> Any:
    """``sqrt(k/m - r^2/(2 m^2))``, where ``|H(i w)|`` peaks; ``None`` if ``r^2 >= 2 m k``.

    The case is decided on exact values (a float by its shortest decimal form), so it
    is the one :attr:`oscillation.Oscillator.resonance_frequency` takes, also on the
    boundary ``r^2 = 2 m k``.

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.
    m, r, k : number or sympy expression, optional
        Replace the system's mass, damping or spring constant.

    Returns
    -------
    sympy.Expr or None
        The resonance frequency (exact for exact inputs, a float otherwise), or
        ``None`` when ``r^2 >= 2 m k`` (then ``|H(i w)|`` is largest at ``w = 0``).

    Examples
    --------
    >>> resonance_frequency()
    sqrt(k/m - r**2/(2*m**2))
    >>> resonance_frequency(m=1, r=0, k=4)
    2
    >>> resonance_frequency(m=1, r=3, k=4) is None
    True
    >>> resonance_frequency(m=1, r=0.25, k=4)
    1.99217218131365
    """
    (mm, rr, kk), exact_in = _exact_mrk(system, m, r, k)
    margin = _resonance_margin(mm, rr, kk)
    if margin is None:
        return None
    return _floats_unless(exact_in, sqrt(margin))


def peak_amplitude(
    system: Oscillator | None = None,
    F0: Any = F_0,
    *,
    m: Any = None,
    r: Any = None,
    k: Any = None,
) -> Any:
    """The largest steady-state amplitude over ``w``: ``2 m |F0| / (r sqrt(4 m k - r^2))``.

    That is ``|F0| |H|`` at :func:`resonance_frequency`; when ``r^2 >= 2 m k`` the
    peak is at ``w = 0`` and is ``|F0| / k``. It is ``oo`` when ``r = 0`` (and
    ``F0 != 0``), and 0 when ``F0 = 0``, as in :func:`oscillation.frequency.peak_amplitude`.

    Parameters
    ----------
    system : Oscillator or None
        The oscillator; without one, the symbols :data:`m`, :data:`r`, :data:`k`.
    F0 : number or sympy expression
        The force amplitude (its sign does not matter); default the symbol :data:`F_0`.
    m, r, k : number or sympy expression, optional
        Replace the system's mass, damping or spring constant.

    Returns
    -------
    sympy.Expr
        The peak amplitude: exact for exact inputs, a float otherwise.

    Examples
    --------
    >>> peak_amplitude()
    2*F_0*m/(r*sqrt(4*k*m - r**2))
    >>> peak_amplitude(m=1, r=Rational(1, 4), k=4, F0=2)
    64*sqrt(255)/255
    >>> peak_amplitude(m=1, r=Rational(1, 4), k=4, F0=-2)
    64*sqrt(255)/255
    >>> peak_amplitude(m=1, r=0, k=4, F0=2), peak_amplitude(m=1, r=0, k=4, F0=0)
    (oo, 0)
    """
    (mm, rr, kk), exact_in = _exact_mrk(system, m, r, k)
    if not isinstance(F0, sympy.Basic):
        check_number("F0", F0)
    exact_in = exact_in and is_exact(F0)
    size = abs(_rational(F0))
    if size.is_zero:
        return Integer(0)
    if rr == 0:
        return (
            sympy.oo if size.is_positive else sympy.Piecewise((0, Eq(size, 0)), (sympy.oo, True))
        )
    if _resonance_margin(mm, rr, kk) is None:
        return _floats_unless(exact_in, size / kk)
    peak = 2 * mm * size / (rr * sqrt(4 * mm * kk - rr**2))
    return _floats_unless(exact_in, sympy.radsimp(peak) if peak.is_number else peak)


# -- the rectangular pulse delta_eps ----------------------------------------------------
def _pulse_value(name: str, value: Any, **rule: bool) -> Any:
    """A pulse parameter: a symbol or expression as given, a number checked and exact."""
    if isinstance(value, sympy.Basic) and not value.is_number:
        return value
    return _rational(check_number(name, value, **rule))


def delta_eps(at: Any = a, width: Any = eps) -> Any:
    """The rectangular pulse ``delta_eps(t - a) = (u(t - a) - u(t - a - eps)) / eps``.

    The same expression as :func:`force_expression` gives for ``Pulse(at, width)``.

    Parameters
    ----------
    at : number or sympy expression
        The start ``a`` of the pulse (default the symbol :data:`a`).
    width : number or sympy expression
        Its width ``eps > 0`` (default the symbol :data:`eps`).

    Returns
    -------
    sympy.Expr
        The pulse as an expression of :data:`t` (of height ``1/eps``, area 1).

    Examples
    --------
    >>> delta_eps(sympy.pi, 3)
    Heaviside(t - pi)/3 - Heaviside(t - pi - 3)/3
    >>> delta_eps()
    (Heaviside(-a + t) - Heaviside(-a - epsilon + t))/epsilon
    """
    at = _pulse_value("at", at, nonnegative=True)
    return _pulse_expression(at, _pulse_value("width", width, positive=True), Integer(1))


def delta_eps_area(at: Any = a, width: Any = eps) -> Any:
    """The area of :func:`delta_eps`: 1 for every ``a`` and ``eps``.

    Parameters
    ----------
    at : number or sympy expression
        The start ``a`` of the pulse (default the symbol :data:`a`).
    width : number or sympy expression
        Its width ``eps > 0`` (default the symbol :data:`eps`).

    Returns
    -------
    sympy.Expr
        The integral of the pulse's height ``1/eps`` over ``[a, a + eps]``.

    Examples
    --------
    >>> delta_eps_area()
    1
    """
    at = _pulse_value("at", at, nonnegative=True)
    width = _pulse_value("width", width, positive=True)
    pulse = sympy.Piecewise((1 / width, (t >= at) & (t < at + width)), (0, True))
    return sympy.simplify(sympy.integrate(pulse, (t, at, at + width)))


def delta_eps_transform(at: Any = a, width: Any = eps) -> Any:
    """The Laplace transform of :func:`delta_eps`: ``e^{-a s} (1 - e^{-eps s}) / (eps s)``.

    The same expression as :func:`force_transform` gives for ``Pulse(at, width)``.

    Parameters
    ----------
    at : number or sympy expression
        The start ``a`` of the pulse (default the symbol :data:`a`).
    width : number or sympy expression
        Its width ``eps > 0`` (default the symbol :data:`eps`).

    Returns
    -------
    sympy.Expr
        The transform, an expression of :data:`s`.

    Examples
    --------
    >>> delta_eps_transform()
    (1 - exp(-epsilon*s))*exp(-a*s)/(epsilon*s)
    """
    at = _pulse_value("at", at, nonnegative=True)
    return _pulse_transform(at, _pulse_value("width", width, positive=True), Integer(1))


def delta_eps_response(
    system: Oscillator, at: Any = a, width: Any = eps, strength: Any = 1
) -> Any:
    """The exact response from rest to ``strength * delta_eps(t - a)``, for any ``eps``.

    It is the difference of two step responses, computed as :func:`solve` computes
    it for a ``Pulse``; see :func:`delta_eps_limit` for ``eps -> 0``.

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    at : number or sympy expression
        The start ``a`` of the pulse (default the symbol :data:`a`).
    width : number or sympy expression
        Its width ``eps > 0`` (default the symbol :data:`eps`).
    strength : number or sympy expression
        The pulse's area.

    Returns
    -------
    sympy.Expr
        ``x(t)`` for ``t >= 0``, with ``Heaviside`` factors at ``a`` and ``a + eps``.

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> delta_eps_response(Oscillator(1, 0, 1), 0, 2)
    -(1/2 - cos(t - 2)/2)*Heaviside(t - 2) - cos(t)/2 + 1/2
    """
    plant = _plant(_check_system(system))
    at = _pulse_value("at", at, nonnegative=True)
    width = _pulse_value("width", width, positive=True)
    return _pulse_response(plant, at, width, _pulse_value("strength", strength))


def delta_eps_limit(system: Oscillator, at: Any = a, strength: Any = 1) -> Any:
    """``lim_{eps -> 0}`` of :func:`delta_eps_response` for ``t > a``: the Dirac response.

    After the pulse the response is ``strength * (G(t - a) - G(t - a - eps)) / eps``
    with ``G`` the unit step response; numerator and denominator vanish at
    ``eps = 0``, so by l'Hopital's rule the limit is the numerator's ``eps``-derivative
    there (computed from the pulse response, not from the Dirac formula).

    Parameters
    ----------
    system : Oscillator
        The oscillator.
    at : number or sympy expression
        The time ``a`` of the blow (default the symbol :data:`a`).
    strength : number or sympy expression
        The pulse's area, the blow's impulse.

    Returns
    -------
    sympy.Expr
        The limit, valid for ``t > a`` (no ``Heaviside`` factor).

    Examples
    --------
    >>> from oscillation import Oscillator
    >>> delta_eps_limit(Oscillator(1, 0, 1), 0)
    sin(t)
    """
    plant = _plant(_check_system(system))
    at = _pulse_value("at", at, nonnegative=True)
    strength = _pulse_value("strength", strength)
    tau = Symbol("tau", real=True)
    step = plant.step(tau)
    numerator = step.subs(tau, t - at) - step.subs(tau, t - at - eps)
    if sympy.simplify(numerator.subs(eps, 0)) != 0:  # pragma: no cover - a step is continuous
        raise ArithmeticError("the pulse response has no finite limit")
    return _collect_terms(strength * numerator.diff(eps).subs(eps, 0))


def _collect_terms(expr: Any) -> Any:
    """Sum the terms of ``expr`` that share a function of ``t``, with tidy coefficients."""
    groups: dict[Any, Any] = {}
    for term in Add.make_args(sympy.expand(expr, power_exp=False)):
        coeff, rest = term.as_independent(t, as_Add=False)
        groups[rest] = groups.get(rest, Integer(0)) + coeff
    return Add(*(_tidy(c) * rest for rest, c in groups.items()))
