"""Forces in the symbolic layer: the check, the expression ``f(t)`` and the transform ``F(s)``.

:func:`term_of` is the layer's one dispatch over the force classes: for each
elementary force it gives its numbers, its expression, its Laplace transform and
its response from rest, so that a new force class is one new case there.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy
from sympy import Add, DiracDelta, Float, Heaviside, I, Integer, cos, exp, sin

from .._force_check import check_force, unknown_term
from .._numbers import check_number, is_exact, to_exact_sympy, to_sympy_as_typed
from ..forcing import Force, Harmonic, Impulse, Pulse, Ramp, Sampled, Step
from ..model import Oscillator
from ._plant import TAU, Plant, has_float, pulse_response, shifted_by
from ._symbols import s, t


def check_force_or_expression(force: Any) -> Any:
    """``force`` if it is None, a known force or a sympy expression of ``t``; else raise.

    A plain number is a constant force (a sympy number of its kind).
    """
    force = check_force(force, allow_expression=True)
    if force is None or isinstance(force, Force):
        return force
    if not isinstance(force, sympy.Basic):
        return to_sympy_as_typed(check_number("force", force))
    force = _own_time(force)
    if force.has(sympy.core.function.AppliedUndef) or force.has(sympy.Derivative):
        raise ValueError(f"force must be an explicit expression of t, got {force}")
    others = force.free_symbols - {t}
    if others:
        names = ", ".join(sorted(str(v) for v in others))
        raise ValueError(f"force must be an expression of t only, got {force} (also in {names})")
    if force.has(I) or force.is_real is False:
        raise ValueError(f"force must be real, got {force}")
    return force


def _own_time(expr: Any) -> Any:
    """``expr`` with every other symbol named ``t`` (a student's own) replaced by :data:`t`.

    ``sympy.Symbol("t")`` and ``Symbol("t", positive=True)`` are different symbols from
    the package's real ``t``; the time of a force is meant, whatever its assumptions.
    A ``t`` for which ``DiracDelta(t)`` is already 0 (declared positive, or nonzero)
    is refused in a force that holds a ``DiracDelta``: sympy has dropped any impulse
    at ``t = 0`` before the force reaches us, and what remains cannot show it.
    """
    theirs = _their_times(expr)
    for v in theirs:
        if DiracDelta(v) == 0 and expr.has(DiracDelta):
            raise ValueError(
                f"force {expr} is in a t declared {_declared(v)}, so DiracDelta(t) is "
                "already 0 (an impulse at t = 0 vanished before solve() saw it): use "
                "Symbol('t', real=True) or osc.t"
            )
    return expr.xreplace(dict.fromkeys(theirs, t)) if theirs else expr


def _their_times(expr: Any) -> list[Any]:
    """The symbols named ``t`` in ``expr`` other than :data:`t` (a student's own time)."""
    found = getattr(expr, "free_symbols", set())
    return sorted((v for v in found if v != t and getattr(v, "name", None) == "t"), key=str)


def _declared(v: Any) -> str:
    """How the symbol ``v`` was declared, as far as ``DiracDelta(v) = 0`` goes."""
    return "positive" if v.is_positive else "negative" if v.is_negative else "nonzero"


def their_time(force: Any) -> Any:
    """The student's own time symbol of a force expression, or None.

    It is the one symbol named ``t`` of ``force`` that is not :data:`t`; None for a
    force in :data:`t`, a force class, a number, or a force in two different ``t``.
    """
    theirs = _their_times(force) if isinstance(force, sympy.Basic) else []
    return theirs[0] if len(theirs) == 1 and not force.has(t) else None


def in_their_time(expr: Any, theirs: Any) -> Any:
    """``expr`` (in :data:`t`) written in the student's symbol ``theirs`` (None: as is)."""
    return expr if theirs is None else expr.xreplace({t: theirs})


def _harmonic_term(size: Any, w: Any, kind: str, phi: Any) -> _Term:
    """``size cos(w t + phi)`` (or sin): ``cos(phi)`` and ``sin(phi)`` parts of the two waves."""
    ex = to_exact_sympy
    wave = cos if kind == "cos" else sin
    if phi == 0:  # as before phases existed: the same expressions, printed the same
        return _Term(
            (size, w),
            lambda num: num(size) * wave(num(w) * t),
            lambda: ex(size) * (s if kind == "cos" else ex(w)) / (s**2 + ex(w) ** 2),
            lambda plant: plant.harmonic(ex(size), ex(w), kind),
        )

    def parts() -> tuple[Any, Any]:
        """The amplitudes of ``cos(w t)`` and ``sin(w t)`` in the force, exact."""
        a, p = ex(size), ex(phi)
        if kind == "cos":  # cos(wt + p) = cos p cos wt - sin p sin wt
            return a * cos(p), -a * sin(p)
        return a * sin(p), a * cos(p)  # sin(wt + p) = sin p cos wt + cos p sin wt

    def transform() -> Any:
        c_part, s_part = parts()
        return (c_part * s + s_part * ex(w)) / (s**2 + ex(w) ** 2)

    def response(plant: Plant) -> Any:
        c_part, s_part = parts()
        return plant.harmonic(c_part, ex(w), "cos") + plant.harmonic(s_part, ex(w), "sin")

    return _Term(
        (size, w, phi),
        lambda num: num(size) * wave(num(w) * t + num(phi)),
        transform,
        response,
    )


# -- the rectangular pulse, shared by the force classes and the paper's delta_eps ------
def pulse_expression(at: Any, width: Any, strength: Any) -> Any:
    """``strength * (u(t - at) - u(t - at - width)) / width`` from sympy values."""
    return strength / width * (Heaviside(t - at) - Heaviside(t - at - width))


def pulse_transform(at: Any, width: Any, strength: Any) -> Any:
    """The Laplace transform of :func:`pulse_expression`."""
    return strength * exp(-at * s) * (1 - exp(-width * s)) / (width * s)


def _ramp_response(plant: Plant, tau: Any, slope: Any) -> Any:
    """The response from rest to ``slope * tau``: quasi-static part plus free motion.

    ``slope (tau - r/k) / k`` solves the equation; the free motion from
    ``(slope r / k^2, -slope / k)`` brings it to rest at ``tau = 0``.
    """
    c = slope / plant.k
    return c * (tau - plant.r / plant.k) + plant.free(c * plant.r / plant.k, -c, tau)


# -- the one dispatch over the force classes -------------------------------------------
@dataclass(frozen=True)
class _Term:
    """One elementary force as the symbolic layer sees it."""

    numbers: tuple[Any, ...]
    """The numbers the user gave (to decide whether the result is exact)."""
    expression: Callable[[Callable[[Any], Any]], Any]
    """``f(t)``, its numbers converted by the function given (exact or as typed)."""
    transform: Callable[[], Any]
    """``F(s)``, exact."""
    response: Callable[[Plant], Any]
    """The response from rest of the plant given, exact, for ``t >= 0``."""


def term_of(term: Force) -> _Term:
    """The :class:`_Term` of an elementary force; a TypeError for an unknown class."""
    ex = to_exact_sympy
    match term:
        case Impulse(at=at, strength=size):
            return _Term(
                (at, size),
                lambda num: num(size) * DiracDelta(t - num(at)),
                lambda: ex(size) * exp(-ex(at) * s),
                lambda plant: shifted_by(plant.inverse(0, ex(size), TAU), TAU, ex(at)),
            )
        case Pulse(at=at, width=width, strength=size):
            return _Term(
                (at, width, size),
                lambda num: pulse_expression(num(at), num(width), num(size)),
                lambda: pulse_transform(ex(at), ex(width), ex(size)),
                lambda plant: pulse_response(plant, ex(at), ex(width), ex(size)),
            )
        case Step(at=at, amplitude=size):
            return _Term(
                (at, size),
                lambda num: num(size) * Heaviside(t - num(at)),
                lambda: ex(size) * exp(-ex(at) * s) / s,
                lambda plant: shifted_by(plant.step(TAU, ex(size)), TAU, ex(at)),
            )
        case Ramp(at=at, slope=size):
            return _Term(
                (at, size),
                lambda num: num(size) * (t - num(at)) * Heaviside(t - num(at)),
                lambda: ex(size) * exp(-ex(at) * s) / s**2,
                lambda plant: shifted_by(_ramp_response(plant, TAU, ex(size)), TAU, ex(at)),
            )
        case Harmonic(amplitude=size, omega=w, kind=kind, phase=phi):
            return _harmonic_term(size, w, kind, phi)
        case Sampled():
            raise TypeError(
                f"force {term!r} is a {type(term).__name__} force, which has no symbolic form "
                "here: use response() or velocity() (exact for its piecewise-linear interpolant)"
            )
        case _:
            raise unknown_term(term)


def all_exact(system: Oscillator, values: tuple[Any, ...], force: Any) -> bool:
    """Whether the system, ``values`` and the force hold no float (then results are exact)."""
    nums = (system.m, system.r, system.k, *values)
    if isinstance(force, Force):
        for term in force.terms:
            nums += term_of(term).numbers
    elif has_float(force):
        return False
    return all(is_exact(v) for v in nums)


# -- forces as expressions and transforms ---------------------------------------------
def force_expression(force: Any, *, exact: bool = False) -> Any:
    """The force ``f(t)`` as a sympy expression of :data:`t`.

    Parameters
    ----------
    force : Force, sympy expression of t, number or None
        ``None`` is no force (0). An expression in a student's own
        ``sympy.Symbol("t")`` comes back in that symbol.
    exact : bool
        Convert floats to rationals (by their shortest decimal form).

    Returns
    -------
    sympy.Expr

    Raises
    ------
    ValueError
        For an expression in a ``t`` declared positive (or nonzero) that holds a
        ``DiracDelta``: ``DiracDelta(t)`` of such a ``t`` is already 0.

    Examples
    --------
    >>> from oscillation import Impulse, Pulse, Harmonic
    >>> force_expression(Impulse(5, at=sympy.pi))
    5*DiracDelta(t - pi)
    >>> force_expression(Pulse(5, width=3, at=sympy.pi))
    5*Heaviside(t - pi)/3 - 5*Heaviside(t - pi - 3)/3
    >>> force_expression(Harmonic(2, 2, kind="sin") + Impulse(at=1))
    2*sin(2*t) + DiracDelta(t - 1)
    >>> force_expression(Harmonic(2, 2, phase=sympy.pi / 3))
    2*cos(2*t + pi/3)
    >>> from oscillation.forcing import Ramp
    >>> force_expression(Ramp(2, at=1))
    (2*t - 2)*Heaviside(t - 1)
    >>> force_expression("sin(t)")
    Traceback (most recent call last):
    ...
    TypeError: force must be a Force (Impulse, Pulse, Step, Ramp, Harmonic, Sampled or a sum
    of them) or a sympy expression of t, got the string 'sin(t)' (strings are never parsed)
    """
    theirs = their_time(force)
    force = check_force_or_expression(force)
    num = to_exact_sympy if exact else to_sympy_as_typed
    if force is None:
        return Integer(0)
    if isinstance(force, sympy.Expr):
        rational = exact and force.has(Float)
        return in_their_time(sympy.nsimplify(force, rational=True) if rational else force, theirs)
    return Add(*(term_of(term).expression(num) for term in force.terms))


def laplace_of_expression(expr: Any) -> Any:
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
    >>> force_transform(Impulse(5, at=sympy.pi))
    5*exp(-pi*s)
    >>> force_transform(Pulse(width=3, at=0))
    (1 - exp(-3*s))/(3*s)
    >>> force_transform(Harmonic(2, 2))
    2*s/(s**2 + 4)
    >>> force_transform(Harmonic(2, 2, phase=sympy.pi / 2))  # -2 sin(2t)
    -4/(s**2 + 4)
    >>> from oscillation.forcing import Ramp
    >>> force_transform(Ramp(2, at=1))
    2*exp(-s)/s**2
    >>> force_transform(t * sympy.exp(-t))
    (s + 1)**(-2)
    """
    force = check_force_or_expression(force)
    if force is None:
        return Integer(0)
    if isinstance(force, sympy.Expr):
        return laplace_of_expression(force_expression(force, exact=True))
    return Add(*(term_of(term).transform() for term in force.terms))
