"""The paper's derivations: the damping cases through ``d``, and the pulse ``delta_eps``.

The general solutions of :func:`general_solution` each hold in one damping case
only, so they are never turned into numeric functions here.
"""

from __future__ import annotations

import functools
from typing import Any

import sympy
from sympy import Add, Eq, I, Integer, Symbol, cos, exp, sin, sqrt

from .._docs import fill
from .._numbers import check_number, sign, to_exact_sympy
from ..forcing import Harmonic
from ..model import Damping, Oscillator, check_system
from ._forces import pulse_expression, pulse_transform
from ._plant import TAU, make_plant, pulse_response, tidied
from ._symbols import F_0, a, d, eps, k, m, omega, r, s, t, v_0, x, x_0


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


def _harmonic_parts(force: Any) -> tuple[Any, Any, Any]:
    """``(w, c, s)`` with the force ``c cos(w t) + s sin(w t)``, exact; a ValueError else.

    ``"cos"`` and ``"sin"`` are ``F_0 cos(omega t)`` and ``F_0 sin(omega t)``; a
    :class:`~oscillation.Harmonic` gives its own numbers (its phase too).
    """
    if isinstance(force, str) and force in ("cos", "sin"):
        return (omega, F_0, Integer(0)) if force == "cos" else (omega, Integer(0), F_0)
    if not isinstance(force, Harmonic):
        raise TypeError(
            f"force must be None, 'cos', 'sin' (F_0 cos or sin of omega t) or a Harmonic, "
            f"got {force!r}"
        )
    size, w, phi = (to_exact_sympy(v) for v in (force.amplitude, force.omega, force.phase))
    if force.kind == "cos":  # cos(wt + p) = cos p cos wt - sin p sin wt
        return w, size * cos(phi), -size * sin(phi)
    return w, size * sin(phi), size * cos(phi)  # sin(wt + p) = sin p cos wt + cos p sin wt


def _particular(damping: Damping, force: Any) -> tuple[Any, Any, Any]:
    """The steady state of a harmonic force in ``m, r, k`` and its ``x(0)``, ``x'(0)``.

    ``x_s = (c (D cos + r w sin) + s (D sin - r w cos)) / (D^2 + r^2 w^2)`` with
    ``D = k - m w^2``; for the critical case ``r = 2 sqrt(m k)`` is put in (then the
    denominator is ``(k + m w^2)^2``), for the undamped one ``r = 0``.
    """
    w, c, s_ = _harmonic_parts(force)
    rr = {Damping.UNDAMPED: Integer(0), Damping.CRITICAL: 2 * sqrt(m * k)}.get(damping, r)
    big_d = k - m * w**2
    denominator = sympy.factor(sympy.expand(big_d**2 + rr**2 * w**2))
    cos_part = (c * big_d - s_ * rr * w) / denominator
    sin_part = (c * rr * w + s_ * big_d) / denominator
    steady = cos_part * cos(w * t) + sin_part * sin(w * t)
    return steady, cos_part, w * sin_part


_START = (Symbol("x_start", real=True), Symbol("v_start", real=True))


@functools.cache
def _free_from(damping: Damping) -> Any:
    """The free motion of the case from the initial state :data:`_START` (derived once)."""
    return general_solution(damping, *_START).rhs


def general_solution(
    damping: Damping,
    x0: Any = x_0,
    v0: Any = v_0,
    *,
    force: Any = None,
    in_d: bool = False,
) -> Any:
    """The motion of each damping case in the symbols ``m, r, k, x_0, v_0`` (free or forced).

    Derived the paper's way: ``m`` is replaced by ``(r^2 - d)/(4k)``, the sign of
    ``d`` is assumed (``d > 0`` overdamped, ``d < 0`` underdamped), the equation is
    solved with ``x(0) = x0``, ``x'(0) = v0``, and then ``d = r^2 - 4 m k`` is put back.
    The critical case is the limit ``d -> 0`` of the overdamped one, after which
    ``r = sqrt(4 m k)`` is put in. The undamped case solves ``m x'' + k x = 0``.

    Each formula holds in its own case only (never evaluate one outside it).

    With a harmonic ``force`` it is the complete forced solution: the steady state
    ``x_s`` (the particular solution of :func:`steady_state`, written with ``cos`` and
    ``sin`` of ``omega t``) plus the free motion of the case from
    ``(x0 - x_s(0), v0 - x_s'(0))``. In the critical case ``r = 2 sqrt(m k)`` is put in
    the steady state too; the undamped formula holds for ``omega^2 != k/m`` only (at
    resonance there is no steady state).

    Parameters
    ----------
    damping : Damping
    x0, v0 : sympy expression
        Initial values; default the symbols :data:`x_0`, :data:`v_0`.
    force : None, "cos", "sin" or Harmonic, keyword-only
        None for the free motion; ``"cos"`` or ``"sin"`` for the force
        ``F_0 cos(omega t)`` or ``F_0 sin(omega t)`` in the symbols :data:`F_0` and
        :data:`omega`; a :class:`~oscillation.Harmonic` puts in its own amplitude,
        frequency and phase (its fields are numbers: ``Harmonic(F_0, omega)`` is
        refused by :class:`~oscillation.Harmonic` itself).
    in_d : bool
        Return the intermediate form in ``d, r, k`` instead (for the critical case,
        the limit in ``r, k``); for the free motion only.

    Returns
    -------
    sympy.Eq
        ``Eq(x(t), ...)``.

    Raises
    ------
    TypeError
        For a ``damping`` that is not a Damping, or a force that is none of the above.
    ValueError
        For ``in_d=True`` with a force.

    Examples
    --------
    >>> general_solution(Damping.UNDAMPED, v0=0)
    Eq(x(t), x_0*cos(sqrt(k)*t/sqrt(m)))
    >>> general_solution(Damping.CRITICAL, v0=0, in_d=True)
    Eq(x(t), x_0*(2*k*t + r)*exp(-2*k*t/r)/r)
    >>> general_solution(Damping.UNDAMPED, 0, 0, force="cos")  # from rest, omega != w0
    Eq(x(t), F_0*cos(omega*t)/(k - m*omega**2) - F_0*cos(sqrt(k)*t/sqrt(m))/(k - m*omega**2))
    """
    if not isinstance(damping, Damping):
        raise TypeError(f"damping must be a Damping, got {damping!r}")
    if force is not None:
        if in_d:
            raise ValueError("in_d=True is the free motion's form: give no force with it")
        steady, xs0, vs0 = _particular(damping, force)
        free = _free_from(damping).xreplace({_START[0]: x0 - xs0, _START[1]: v0 - vs0})
        return Eq(x(t), free + steady)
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


# -- the damping case ------------------------------------------------------------------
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
    >>> from sympy import Rational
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
    mm, rr, kk = (to_exact_sympy(v) for v in (m, r, k))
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


# -- the rectangular pulse delta_eps ----------------------------------------------------
def _pulse_value(name: str, value: Any, **rule: bool) -> Any:
    """A pulse parameter: a symbol or expression as given, a number checked and exact."""
    if isinstance(value, sympy.Basic) and not value.is_number:
        return value
    return to_exact_sympy(check_number(name, value, **rule))


def _pulse_span(at: Any, width: Any) -> tuple[Any, Any]:
    """The start ``at >= 0`` and the width ``> 0`` of a pulse, each checked by ``_pulse_value``."""
    return _pulse_value("at", at, nonnegative=True), _pulse_value("width", width, positive=True)


@fill()
def delta_eps(at: Any = a, width: Any = eps) -> Any:
    """The rectangular pulse ``delta_eps(t - a) = (u(t - a) - u(t - a - eps)) / eps``.

    The same expression as :func:`force_expression` gives for ``Pulse(at, width)``.

    %(delta_eps_parameters)s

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
    return pulse_expression(*_pulse_span(at, width), Integer(1))


@fill()
def delta_eps_area(at: Any = a, width: Any = eps) -> Any:
    """The area of :func:`delta_eps`: 1 for every ``a`` and ``eps``.

    %(delta_eps_parameters)s

    Returns
    -------
    sympy.Expr
        The integral of the pulse's height ``1/eps`` over ``[a, a + eps]``.

    Examples
    --------
    >>> delta_eps_area()
    1
    """
    at, width = _pulse_span(at, width)
    pulse = sympy.Piecewise((1 / width, (t >= at) & (t < at + width)), (0, True))
    return sympy.simplify(sympy.integrate(pulse, (t, at, at + width)))


@fill()
def delta_eps_transform(at: Any = a, width: Any = eps) -> Any:
    """The Laplace transform of :func:`delta_eps`: ``e^{-a s} (1 - e^{-eps s}) / (eps s)``.

    The same expression as :func:`force_transform` gives for ``Pulse(at, width)``.

    %(delta_eps_parameters)s

    Returns
    -------
    sympy.Expr
        The transform, an expression of :data:`s`.

    Examples
    --------
    >>> delta_eps_transform()
    (1 - exp(-epsilon*s))*exp(-a*s)/(epsilon*s)
    """
    return pulse_transform(*_pulse_span(at, width), Integer(1))


@fill()
def delta_eps_response(
    system: Oscillator, at: Any = a, width: Any = eps, strength: Any = 1
) -> Any:
    """The exact response from rest to ``strength * delta_eps(t - a)``, for any ``eps``.

    It is the difference of two step responses, computed as :func:`solve` computes
    it for a ``Pulse``; see :func:`delta_eps_limit` for ``eps -> 0``.

    Parameters
    ----------
    %(system)s
    %(delta_eps_at_width)s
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
    plant = make_plant(check_system(system))
    at, width = _pulse_span(at, width)
    return pulse_response(plant, at, width, _pulse_value("strength", strength))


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
    plant = make_plant(check_system(system))
    at = _pulse_value("at", at, nonnegative=True)
    strength = _pulse_value("strength", strength)
    step = plant.step(TAU)
    numerator = step.subs(TAU, t - at) - step.subs(TAU, t - at - eps)
    if sympy.simplify(numerator.subs(eps, 0)) != 0:  # pragma: no cover - a step is continuous
        raise ArithmeticError("the pulse response has no finite limit")
    return _collect_terms(strength * numerator.diff(eps).subs(eps, 0))


def _collect_terms(expr: Any) -> Any:
    """Sum the terms of ``expr`` that share a function of ``t``, with tidy coefficients."""
    groups: dict[Any, Any] = {}
    for term in Add.make_args(sympy.expand(expr, power_exp=False)):
        coeff, rest = term.as_independent(t, as_Add=False)
        groups[rest] = groups.get(rest, Integer(0)) + coeff
    return Add(*(tidied(c) * rest for rest, c in groups.items()))
