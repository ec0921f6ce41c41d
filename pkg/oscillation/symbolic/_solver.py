"""The equation of motion, the Laplace route and :func:`solve`.

:func:`solve` does not call ``dsolve``: it takes the Laplace route,
``X(s) = (m s x0 + m v0 + r x0 + F(s)) / (m s^2 + r s + k)``, and inverts each piece
through the plant's closed forms, whose coefficients are computed exactly (one per
damping case, decided by the exact sign of ``d = r^2 - 4 m k``). A force given as a
sympy expression of :data:`t` goes through ``laplace_transform`` and
``inverse_laplace_transform`` instead.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import sympy
from sympy import Add, Eq, Heaviside, Integer, Symbol, exp

from .._numbers import check_number, to_exact_sympy, to_sympy_as_typed
from ..model import Oscillator, check_system
from ._forces import (
    all_exact,
    check_force_or_expression,
    force_expression,
    force_transform,
    in_their_time,
    laplace_of_expression,
    term_of,
    their_time,
)
from ._plant import Plant, as_result, make_plant, plant_parameters, shifted_by
from ._symbols import F, X, s, t, x

if TYPE_CHECKING:
    import numpy as np


def equation(system: Oscillator, force: Any = None) -> Any:
    """The equation of motion ``m x'' + r x' + k x = f(t)`` as a sympy ``Eq``.

    Parameters
    ----------
    system : Oscillator
    force : Force, sympy expression of t, or None
        An expression in a student's own ``sympy.Symbol("t")`` gives the equation in
        that symbol.

    Returns
    -------
    sympy.Eq

    Raises
    ------
    ValueError
        For an expression in a ``t`` declared positive (or nonzero) that holds a
        ``DiracDelta`` (see :func:`solve`).

    Examples
    --------
    >>> from oscillation import Oscillator, Impulse
    >>> equation(Oscillator(1, 3, 1), Impulse(5, at=sympy.pi))
    Eq(x(t) + 3*Derivative(x(t), t) + Derivative(x(t), (t, 2)), 5*DiracDelta(t - pi))
    >>> equation(Oscillator(1, 0.25, 4))
    Eq(4*x(t) + 0.25*Derivative(x(t), t) + Derivative(x(t), (t, 2)), 0)
    """
    (mm, rr, kk), _ = plant_parameters(check_system(system), exact=False)
    xt = x(t)
    lhs = mm * xt.diff(t, 2) + rr * xt.diff(t) + kk * xt
    return Eq(in_their_time(lhs, their_time(force)), force_expression(force))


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
    (mm, rr, kk), _ = plant_parameters(system, exact=False)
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
    >>> laplace_solution(Oscillator(1, 1, 1), x0=2, v0=0, force=Impulse(3, at=0))
    Eq(X(s), (2*s + 5)/(s**2 + s + 1))
    """
    eq = laplace_equation(system, force)
    diff = sympy.expand(eq.lhs - eq.rhs)
    coeff = diff.coeff(X(s))
    rest = diff - coeff * X(s)
    subs = {}
    if x0 is not None:
        subs[x(0)] = to_sympy_as_typed(check_number("x0", x0))
    if v0 is not None:
        subs[sympy.Subs(x(t).diff(t), t, 0)] = to_sympy_as_typed(check_number("v0", v0))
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
    (mm, rr, kk), _ = plant_parameters(system, exact=False)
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
        total += shifted_by(part, tau, shift)
    return total


# -- solving ---------------------------------------------------------------------------
def solve(system: Oscillator, x0: Any = 0, v0: Any = 0, force: Any = None) -> Any:
    """The exact solution ``Eq(x(t), ...)`` of ``m x'' + r x' + k x = f(t)`` for ``t >= 0``.

    Exact inputs (int, Fraction, sympy numbers) give an exact result; if any input
    is a float the problem is solved in rationals and the result is given in floats.
    A float system just overdamped (``0 < d < r^2/100``) is written
    ``exp(-a t) (A cosh(g t) + B sinh(g t))`` with ``g = sqrt(d)/(2m)``, which keeps
    the digits of its floats, where the two exponentials' coefficients (about
    ``a/(2g)`` times the initial state) would cancel.

    Parameters
    ----------
    system : Oscillator
    x0, v0 : number
        ``x(0)`` and ``x'(0)`` (just before any impulse at ``t = 0``).
    force : Force (any class of ``oscillation.forcing.ELEMENTARY`` but Sampled), a sympy
        expression of t, or None
        An expression may be in :data:`t` or in a student's own ``sympy.Symbol("t")``
        (of any assumptions); the solution then comes back in that same symbol, so
        that ``.subs(t, 1.0)`` and ``sympy.lambdify(t, ...)`` work with it.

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
        For an expression in a ``t`` declared positive (or nonzero) that holds a
        ``DiracDelta``: sympy makes ``DiracDelta(t)`` of such a ``t`` 0 as it is written,
        so an impulse at ``t = 0`` has silently gone before ``solve`` sees the force,
        and the rest may be wrong; use ``Symbol("t", real=True)`` or :data:`t`. (A
        force that was only ``DiracDelta(t)`` arrives as 0, with no ``t`` left to
        show it: that case cannot be detected.)

    Examples
    --------
    >>> from oscillation import Oscillator, Impulse, Harmonic
    >>> solve(Oscillator(1, 2, 1), x0=2)
    Eq(x(t), 2*t*exp(-t) + 2*exp(-t))
    >>> solve(Oscillator(1, 3, 1), force=Impulse(5, at=sympy.pi))
    Eq(x(t), (-sqrt(5)*exp((-3/2 - sqrt(5)/2)*(t - pi))
              + sqrt(5)*exp((-3/2 + sqrt(5)/2)*(t - pi)))*Heaviside(t - pi))
    >>> solve(Oscillator(1, 0.25, 4), force=Harmonic(2, 2))  # floats give floats
    Eq(x(t), 4.0*sin(2.0*t) - 4.00783546294496*exp(-0.125*t)*sin(1.99608992783391*t))
    >>> solve(Oscillator(1, 0, 4), force=Harmonic(4, 2))  # undamped resonance
    Eq(x(t), t*sin(2*t))
    >>> solve(Oscillator(1, 0, 1), force=sympy.exp(-t))
    Eq(x(t), sin(t)/2 - cos(t)/2 + exp(-t)/2)
    >>> theirs = sympy.Symbol("t")  # a student's own t: the solution is in it
    >>> sol = solve(Oscillator(1, sympy.Rational(1, 4), 4), force=2 * sympy.sin(3 * theirs))
    >>> round(float(sol.rhs.subs(theirs, 1.0)), 12)
    0.457114475943
    """
    system = check_system(system)
    x0 = check_number("x0", x0)
    v0 = check_number("v0", v0)
    theirs = their_time(force)
    force = check_force_or_expression(force)
    plant = make_plant(system)
    total = plant.free(to_exact_sympy(x0), to_exact_sympy(v0), t) + _forced(plant, force)
    solution = Eq(x(t), as_result(total, all_exact(system, (x0, v0), force)), evaluate=False)
    return in_their_time(solution, theirs)


def _forced(plant: Plant, force: Any) -> Any:
    """The response to ``force`` from rest (t >= 0)."""
    if force is None:
        return Integer(0)
    if isinstance(force, sympy.Expr):
        expr = force_expression(force, exact=True)
        transform = laplace_of_expression(expr)
        return inverse_laplace(transform / (plant.m * s**2 + plant.r * s + plant.k))
    return Add(*(term_of(term).response(plant) for term in force.terms))


def lambdify_solution(solution: Any) -> Any:
    """A numpy function of ``t`` for one *specific* solution from :func:`solve`.

    Only for a solution with numeric parameters (the general solutions of
    :func:`general_solution` hold in one damping case only and are not for this).
    ``Heaviside`` is evaluated as 1 at its jump, like the numeric core.

    Parameters
    ----------
    solution : sympy.Eq or sympy.Expr
        ``Eq(x(t), ...)`` from :func:`solve`, or its right side: a function of
        :data:`t` only (or of a student's own ``Symbol("t")``, as :func:`solve` gives
        for a force in it).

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
    time = their_time(expr) or t  # a solution in a student's own t is in that t
    if expr.free_symbols - {time}:
        raise ValueError(f"solution must be a function of t only, got {expr}")
    expr = expr.replace(Heaviside, lambda arg, *rest: Heaviside(arg, 1))
    fn = sympy.lambdify(time, expr, modules="numpy")

    def evaluate(times: np.typing.ArrayLike) -> np.ndarray | np.float64:
        times = np.asarray(times, dtype=float)
        values = np.broadcast_to(np.asarray(fn(times), dtype=float), times.shape).copy()
        return values[()] if values.ndim == 0 else values  # a scalar t gives a np.float64

    return evaluate
