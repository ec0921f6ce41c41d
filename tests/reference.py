"""An independent 50-digit reference for the time responses: matrix exponentials in mpmath.

Nothing here is shared with ``oscillation.response``: the state ``(x, v)`` of
``m x'' + r x' + k x = f`` obeys ``y' = A y + b f`` with ``A = [[0, 1], [-k/m, -r/m]]``,
``b = (0, 1/m)``, and every force is handled by exponentiating an augmented matrix:

- an impulse ``S delta(t - T)`` makes the velocity jump by ``S/m`` at ``T`` (the state
  just after ``T`` includes the jump); afterwards ``y(t) = expm(A (t - T)) (0, S/m)``;
- a constant force ``F`` (a step, or a pulse while it lasts) is a third state with zero
  derivative: ``expm([[A, b F], [0, 0]] tau) (0, 0, 1)``;
- a pulse of width ``W`` leaves the state ``y(T + W)`` computed that way, then moves
  freely: ``expm(A (t - T - W)) y(T + W)``;
- ``F0 cos(w t)`` / ``F0 sin(w t)`` come from two driving states ``(c, s)`` with
  ``c' = -w s``, ``s' = w c``, ``c(0) = 1``, ``s(0) = 0``: a 4x4 matrix exponential.

Floats are taken at their exact binary values (``mpf(float)`` is exact), so the
reference answers the question our float code is asked.
"""

from __future__ import annotations

from collections.abc import Iterable

import mpmath
from mpmath import mp, mpf

DPS = 50


def _expm(matrix: list[list[mpf]], tau: mpf) -> mpmath.matrix:
    return mpmath.expm(mpmath.matrix(matrix) * tau)


def _a(m: mpf, r: mpf, k: mpf) -> list[list[mpf]]:
    return [[mpf(0), mpf(1)], [-k / m, -r / m]]


def state(
    params: tuple[float, float, float],
    t: float,
    x0: float = 0.0,
    v0: float = 0.0,
    force: Iterable[tuple] = (),
) -> tuple[mpf, mpf]:
    """``(x(t), x'(t))`` at 50 digits.

    ``force`` is a sequence of plain tuples (so that nothing of the package is used):
    ``("impulse", at, strength)``, ``("step", at, amplitude)``,
    ``("pulse", at, width, strength)``, ``("harmonic", amplitude, omega, kind)``.
    """
    with mp.workdps(DPS):
        m, r, k = (mpf(p) for p in params)
        t = mpf(t)
        a = _a(m, r, k)
        free = _expm(a, t) * mpmath.matrix([mpf(x0), mpf(v0)])
        x, v = free[0], free[1]
        for term in force:
            kind = term[0]
            if kind == "impulse":
                at, strength = mpf(term[1]), mpf(term[2])
                if t >= at:
                    y = _expm(a, t - at) * mpmath.matrix([mpf(0), strength / m])
                    x, v = x + y[0], v + y[1]
            elif kind == "step":
                at, amp = mpf(term[1]), mpf(term[2])
                if t >= at:
                    y = _constant_force(m, a, amp, t - at)
                    x, v = x + y[0], v + y[1]
            elif kind == "pulse":
                at, width, strength = mpf(term[1]), mpf(term[2]), mpf(term[3])
                end = at + width  # exact: the pulse's area is strength
                height = strength / width
                if at <= t < end:
                    y = _constant_force(m, a, height, t - at)
                    x, v = x + y[0], v + y[1]
                elif t >= end:
                    y_end = _constant_force(m, a, height, end - at)
                    y = _expm(a, t - end) * mpmath.matrix([y_end[0], y_end[1]])
                    x, v = x + y[0], v + y[1]
            elif kind == "harmonic":
                amp, w, wave = mpf(term[1]), mpf(term[2]), term[3]
                drive = [amp / m, mpf(0)] if wave == "cos" else [mpf(0), amp / m]
                big = [
                    [mpf(0), mpf(1), mpf(0), mpf(0)],
                    [-k / m, -r / m, drive[0], drive[1]],
                    [mpf(0), mpf(0), mpf(0), -w],
                    [mpf(0), mpf(0), w, mpf(0)],
                ]
                y = _expm(big, t) * mpmath.matrix([mpf(0), mpf(0), mpf(1), mpf(0)])
                x, v = x + y[0], v + y[1]
            else:  # pragma: no cover - a typo in a test
                raise ValueError(f"unknown force term {term!r}")
        return +x, +v


def _constant_force(m: mpf, a: list[list[mpf]], amp: mpf, tau: mpf) -> mpmath.matrix:
    big = [
        [a[0][0], a[0][1], mpf(0)],
        [a[1][0], a[1][1], amp / m],
        [mpf(0), mpf(0), mpf(0)],
    ]
    return _expm(big, tau) * mpmath.matrix([mpf(0), mpf(0), mpf(1)])


def steady_amplitude(params: tuple[float, float, float], amplitude: float, omega: float) -> float:
    """``|amplitude / (k - m w^2 + i r w)|`` at 50 digits; 0.0 where it is infinite."""
    with mp.workdps(DPS):
        m, r, k = (mpf(p) for p in params)
        w = mpf(omega)
        den = mpmath.mpc(k - m * w * w, r * w)
        return 0.0 if den == 0 else float(abs(mpf(amplitude) / den))


def states(params, times, x0=0.0, v0=0.0, force=()) -> tuple[list[float], list[float]]:
    """:func:`state` at each time, rounded to floats: ``(xs, vs)``."""
    xs, vs = [], []
    for t in times:
        x, v = state(params, t, x0, v0, force)
        xs.append(float(x))
        vs.append(float(v))
    return xs, vs


def sampled_states(
    params: tuple[float, float, float], times, values, out_times
) -> tuple[list[float], list[float]]:
    """``(xs, vs)`` at ``out_times`` under the piecewise-linear force through the samples.

    The force is ``values`` interpolated linearly on ``[times[0], times[-1]]`` and zero
    outside; the system starts from rest. Each piece ``f_j + s_j tau`` is two more
    states, ``f' = s``, ``s' = 0``: ``expm(M h)`` of the 4x4 matrix
    ``[[A, (b, 0)], [0, [[0, 1], [0, 0]]]]`` carries ``(x, v, f_j, s_j)`` across it,
    at 50 digits (one matrix exponential per distinct piece length).
    """
    with mp.workdps(DPS):
        m, r, k = (mpf(p) for p in params)
        big = [
            [mpf(0), mpf(1), mpf(0), mpf(0)],
            [-k / m, -r / m, 1 / m, mpf(0)],
            [mpf(0), mpf(0), mpf(0), mpf(1)],
            [mpf(0), mpf(0), mpf(0), mpf(0)],
        ]
        ts = [mpf(float(v)) for v in times]
        fs = [mpf(float(v)) for v in values]
        cache: dict = {}

        def carry(state, tau):
            if tau not in cache:
                cache[tau] = _expm(big, tau)
            return cache[tau] * mpmath.matrix(state)

        knots = [(mpf(0), mpf(0))]
        for j in range(len(ts) - 1):
            h = ts[j + 1] - ts[j]
            slope = (fs[j + 1] - fs[j]) / h
            y = carry([knots[j][0], knots[j][1], fs[j], slope], h)
            knots.append((y[0], y[1]))
        xs, vs = [], []
        for t in out_times:
            t = mpf(float(t))
            if t < ts[0]:
                xs.append(0.0)
                vs.append(0.0)
                continue
            j = max(i for i in range(len(ts)) if ts[i] <= t)
            if j == len(ts) - 1:
                f = slope = mpf(0)
            else:
                f, slope = fs[j], (fs[j + 1] - fs[j]) / (ts[j + 1] - ts[j])
            y = carry([knots[j][0], knots[j][1], f, slope], t - ts[j])
            xs.append(float(y[0]))
            vs.append(float(y[1]))
        return xs, vs
