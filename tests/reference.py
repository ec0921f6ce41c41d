"""An independent reference for the time responses: matrix exponentials in ball arithmetic.

Nothing here is shared with ``oscillation.response``: the state ``(x, v)`` of
``m x'' + r x' + k x = f`` obeys ``y' = A y + b f`` with ``A = [[0, 1], [-k/m, -r/m]]``,
``b = (0, 1/m)``, and every force is handled by exponentiating an augmented matrix:

- an impulse ``S delta(t - T)`` makes the velocity jump by ``S/m`` at ``T`` (the state
  just after ``T`` includes the jump); afterwards ``y(t) = expm(A (t - T)) (0, S/m)``;
- a constant force ``F`` (a step, or a pulse while it lasts) is a third state with zero
  derivative: ``expm([[A, b F], [0, 0]] tau) (0, 0, 1)``;
- a pulse of width ``W`` leaves the state ``y(T + W)`` computed that way, then moves
  freely: ``expm(A (t - T - W)) y(T + W)``;
- a ramp ``S (t - T) u(t - T)`` is two more states ``(f, f')`` with ``f' = S``
  constant: ``expm([[A, (b, 0)], [0, [[0, 1], [0, 0]]]] tau) (0, 0, 0, S)``;
- ``F0 cos(w t)`` / ``F0 sin(w t)`` come from two driving states ``(c, s)`` with
  ``c' = -w s``, ``s' = w c``, ``c(0) = 1``, ``s(0) = 0``: a 4x4 matrix exponential.

The matrix exponentials are Arb's (python-flint's ``arb_mat.exp``): every number is a
ball certain to contain the exact value. Each result is computed again at twice the
precision until every ball is narrower than ``TOL`` (about 1e-30) of its midpoint, so
the midpoints are the exact responses to some 30 digits, however stiff the system
(a stiff system's exponential loses many digits to its scaling and squaring; the balls
show how many, and the precision grows to cover them).

Floats are taken at their exact binary values (``arb(float)`` is exact), so the
reference answers the question our float code is asked.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import TypeVar

from flint import arb, arb_mat, ctx
from mpmath import mp, mpf

#: A ball is accepted once its radius is at most this fraction of its midpoint (2^-100).
TOL = arb(2) ** -100
START_PREC = 128  # bits (about 38 digits); doubled up to MAX_PREC while a ball is wide
MAX_PREC = 1 << 14
DPS = 50  # the digits of the mpmath numbers `state` returns
T = TypeVar("T")


def _precise(compute: Callable[[], tuple[list[list[arb]], T]]) -> T:
    """``compute()`` at doubling precision until the states it checks are narrow.

    ``compute`` returns ``(states, result)``: ``states`` are lists of balls, each ball
    narrower than ``TOL`` times the largest midpoint of its state (so an ``x`` that is
    crossing zero is as exact as the state it belongs to), and ``result`` is what they
    add up to, at the same precision."""
    saved = ctx.prec
    prec = START_PREC
    try:
        while True:
            ctx.prec = prec
            states, result = compute()
            if all(_narrow(state) for state in states):
                return result
            if prec >= MAX_PREC:  # pragma: no cover - would need a singular system
                raise ArithmeticError(f"no {MAX_PREC}-bit enclosure narrower than TOL")
            prec *= 2
    finally:
        ctx.prec = saved


def _narrow(state: list[arb]) -> bool:
    scale = max(abs(ball.mid()) for ball in state)
    return all(ball.rad() <= TOL * scale for ball in state)


def _apply(matrix: list[list[arb]], tau: arb, vector: Sequence[arb]) -> list[arb]:
    """``expm(matrix tau) vector``, as a list."""
    y = (arb_mat(matrix) * tau).exp() * arb_mat([[c] for c in vector])
    return [y[i, 0] for i in range(y.nrows())]


def _a(m: arb, r: arb, k: arb) -> list[list[arb]]:
    return [[arb(0), arb(1)], [-k / m, -r / m]]


def _constant_force(a: list[list[arb]], m: arb, amp: arb, tau: arb) -> list[arb]:
    big = [
        [a[0][0], a[0][1], arb(0)],
        [a[1][0], a[1][1], amp / m],
        [arb(0), arb(0), arb(0)],
    ]
    return _apply(big, tau, [arb(0), arb(0), arb(1)])[:2]


def _terms(params, t: float, x0: float, v0: float, force: Iterable[tuple]) -> list[list[arb]]:
    """The state ``(x, v)`` at ``t`` of the free motion and of each force term."""
    m, r, k = (arb(p) for p in params)
    t = arb(t)
    a = _a(m, r, k)
    terms = [_apply(a, t, [arb(x0), arb(v0)])]
    for term in force:
        kind = term[0]
        if kind == "impulse":
            at, strength = arb(term[1]), arb(term[2])
            if t >= at:
                terms.append(_apply(a, t - at, [arb(0), strength / m]))
        elif kind == "step":
            at, amp = arb(term[1]), arb(term[2])
            if t >= at:
                terms.append(_constant_force(a, m, amp, t - at))
        elif kind == "pulse":
            at, width, strength = arb(term[1]), arb(term[2]), arb(term[3])
            end = _exact_sum(at, width)  # the pulse's area is strength
            height = strength / width
            if at <= t < end:
                terms.append(_constant_force(a, m, height, t - at))
            elif t >= end:
                y_end = _constant_force(a, m, height, end - at)
                terms.append(_apply(a, t - end, y_end))
        elif kind == "ramp":
            at, slope = arb(term[1]), arb(term[2])
            if t >= at:
                big = [
                    [arb(0), arb(1), arb(0), arb(0)],
                    [-k / m, -r / m, 1 / m, arb(0)],
                    [arb(0), arb(0), arb(0), arb(1)],
                    [arb(0), arb(0), arb(0), arb(0)],
                ]
                terms.append(_apply(big, t - at, [arb(0), arb(0), arb(0), slope])[:2])
        elif kind == "harmonic":
            amp, w, wave = arb(term[1]), arb(term[2]), term[3]
            drive = [amp / m, arb(0)] if wave == "cos" else [arb(0), amp / m]
            big = [
                [arb(0), arb(1), arb(0), arb(0)],
                [-k / m, -r / m, drive[0], drive[1]],
                [arb(0), arb(0), arb(0), -w],
                [arb(0), arb(0), w, arb(0)],
            ]
            terms.append(_apply(big, t, [arb(0), arb(0), arb(1), arb(0)])[:2])
        else:  # pragma: no cover - a typo in a test
            raise ValueError(f"unknown force term {term!r}")
    return terms


def _exact_sum(a: arb, b: arb) -> arb:
    """``a + b`` of two floats, exactly (the exponents of floats differ by under 2100)."""
    saved = ctx.prec
    ctx.prec = 4096
    try:
        total = a + b
    finally:
        ctx.prec = saved
    assert total.rad() == 0, (a, b)
    return total


def _state_balls(params, t, x0=0.0, v0=0.0, force=()) -> tuple[arb, arb]:
    """``(x(t), x'(t))``: the sum of the terms, each narrow (a step and the step that
    cancels it leave a sum that is 0 to within ``TOL`` of either, not a narrow ball)."""

    def compute() -> tuple[list[list[arb]], tuple[arb, arb]]:
        terms = _terms(params, t, x0, v0, force)
        return terms, (sum((y[0] for y in terms), arb(0)), sum((y[1] for y in terms), arb(0)))

    return _precise(compute)


def _mpf(ball: arb) -> mpf:
    man, exp = ball.mid().man_exp()
    return mpf((int(man), int(exp)))


def state(
    params: tuple[float, float, float],
    t: float,
    x0: float = 0.0,
    v0: float = 0.0,
    force: Iterable[tuple] = (),
) -> tuple[mpf, mpf]:
    """``(x(t), x'(t))`` as mpmath numbers of ``DPS`` digits (exact to about 30).

    ``force`` is a sequence of plain tuples (so that nothing of the package is used):
    ``("impulse", at, strength)``, ``("step", at, amplitude)``,
    ``("pulse", at, width, strength)``, ``("ramp", at, slope)``,
    ``("harmonic", amplitude, omega, kind)``.
    """
    x, v = _state_balls(params, t, x0, v0, tuple(force))
    with mp.workdps(DPS):
        return +_mpf(x), +_mpf(v)


def steady_amplitude(params: tuple[float, float, float], amplitude: float, omega: float) -> float:
    """``|amplitude / (k - m w^2 + i r w)|`` as a float; 0.0 where it is infinite (the
    denominator's balls decide that exactly)."""
    m, r, k = (arb(p) for p in params)
    w = arb(omega)
    re, im = _precise(lambda: ([[k - m * w * w, r * w]], (k - m * w * w, r * w)))
    if re == 0 and im == 0:
        return 0.0
    return float((abs(arb(amplitude)) / (re * re + im * im).sqrt()).mid())


def states(params, times, x0=0.0, v0=0.0, force=()) -> tuple[list[float], list[float]]:
    """:func:`state` at each time, rounded to floats: ``(xs, vs)``."""
    force = tuple(force)
    xs, vs = [], []
    for t in times:
        x, v = _state_balls(params, t, x0, v0, force)
        xs.append(float(x.mid()))
        vs.append(float(v.mid()))
    return xs, vs


def sampled_states(
    params: tuple[float, float, float], times, values, out_times
) -> tuple[list[float], list[float]]:
    """``(xs, vs)`` at ``out_times`` under the piecewise-linear force through the samples.

    The force is ``values`` interpolated linearly on ``[times[0], times[-1]]`` and zero
    outside; the system starts from rest. Each piece ``f_j + s_j tau`` is two more
    states, ``f' = s``, ``s' = 0``: ``expm(M h)`` of the 4x4 matrix
    ``[[A, (b, 0)], [0, [[0, 1], [0, 0]]]]`` carries ``(x, v, f_j, s_j)`` across it
    (one matrix exponential per distinct piece length).
    """
    ts = [float(v) for v in times]
    fs = [float(v) for v in values]
    outs = [float(t) for t in out_times]

    def compute() -> tuple[list[list[arb]], list[list[arb]]]:
        m, r, k = (arb(p) for p in params)
        big = arb_mat(
            [
                [arb(0), arb(1), arb(0), arb(0)],
                [-k / m, -r / m, 1 / m, arb(0)],
                [arb(0), arb(0), arb(0), arb(1)],
                [arb(0), arb(0), arb(0), arb(0)],
            ]
        )
        cache: dict[tuple[int, int], arb_mat] = {}

        def carry(x: arb, v: arb, f: arb, slope: arb, tau: arb) -> list[arb]:
            key = tuple(int(n) for n in tau.mid().man_exp())  # exact: a difference of floats
            if key not in cache:
                cache[key] = (big * tau).exp()
            y = cache[key] * arb_mat([[x], [v], [f], [slope]])
            return [y[0, 0], y[1, 0]]

        tb, fb = [arb(v) for v in ts], [arb(v) for v in fs]
        slopes = [(fb[j + 1] - fb[j]) / (tb[j + 1] - tb[j]) for j in range(len(ts) - 1)]
        knots = [[arb(0), arb(0)]]
        for j, slope in enumerate(slopes):
            knots.append(carry(*knots[j], fb[j], slope, tb[j + 1] - tb[j]))
        found = []
        for t in outs:
            if t < ts[0]:
                found.append([arb(0), arb(0)])
                continue
            j = max(i for i in range(len(ts)) if ts[i] <= t)
            f, slope = (arb(0), arb(0)) if j == len(ts) - 1 else (fb[j], slopes[j])
            found.append(carry(*knots[j], f, slope, arb(t) - tb[j]))
        return found, found

    found = _precise(compute)
    return [float(x.mid()) for x, _ in found], [float(v.mid()) for _, v in found]
