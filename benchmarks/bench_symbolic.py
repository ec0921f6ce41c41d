"""``oscillation.symbolic.solve`` against ``sympy.dsolve`` on the paper's problems.

Each problem is solved both ways from a cold sympy cache (``clear_cache()`` before every
call); the row shows the best time of each and their ratio, and the two solutions'
largest difference at a few times (a check that they solve the same problem). Goals:
the median ratio at least 10x, and at least 30x on the rectangular pulse.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable

import sympy
from _timing import best_time, report
from sympy.core.cache import clear_cache

from oscillation import Harmonic, Impulse, Oscillator, Pulse
from oscillation.symbolic import t, x

R = sympy.Rational
PI = sympy.pi

# (label, system, x0, force, the same force as dsolve sees it)
CASES = [
    ("undamped r=0, x0=2 (Fig. 2)", Oscillator(1, 0, 1), 2, None, 0),
    ("overdamped r=4, x0=2 (Fig. 4)", Oscillator(1, 4, 1), 2, None, 0),
    ("overdamped r=7, x0=2 (Fig. 3)", Oscillator(1, 7, 1), 2, None, 0),
    ("overdamped r=10, x0=2 (Fig. 3)", Oscillator(1, 10, 1), 2, None, 0),
    ("critical r=2, x0=2 (Fig. 6)", Oscillator(1, 2, 1), 2, None, 0),
    ("underdamped r=1/5, x0=2 (Fig. 8)", Oscillator(1, R(1, 5), 1), 2, None, 0),
    ("underdamped r=1/2, x0=2 (Fig. 7)", Oscillator(1, R(1, 2), 1), 2, None, 0),
    (
        "hammer blow 5 delta(t - pi) (Fig. 12)",
        Oscillator(1, 3, 1),
        0,
        Impulse(5, at=PI),
        5 * sympy.DiracDelta(t - PI),
    ),
    (
        "forced 2 cos 2t, r=1/4 (Fig. 13)",
        Oscillator(1, R(1, 4), 4),
        0,
        Harmonic(2, 2),
        2 * sympy.cos(2 * t),
    ),
    (
        "forced 2 sin 2t, r=1/4 (Fig. 19)",
        Oscillator(1, R(1, 4), 4),
        0,
        Harmonic(2, 2, kind="sin"),
        2 * sympy.sin(2 * t),
    ),
    (
        "forced 2 sin 2t, r=1/100 (Fig. 20)",
        Oscillator(1, R(1, 100), 4),
        0,
        Harmonic(2, 2, kind="sin"),
        2 * sympy.sin(2 * t),
    ),
]
PULSE = (
    "rectangular pulse 5 delta_eps(t - pi), eps=3 (Fig. 11)",
    Oscillator(1, 3, 1),
    0,
    Pulse(5, width=3, at=PI),
    R(5, 3) * (sympy.Heaviside(t - PI) - sympy.Heaviside(t - PI - 3)),
)


def cold_time(fn: Callable[[], object], repeat: int) -> tuple[float, object]:
    """Best of ``repeat`` calls, each after ``clear_cache()`` (untimed); and the last result."""
    results: list[object] = []
    best = best_time(lambda: results.append(fn()), repeat, setup=clear_cache)
    return best, results[-1]


def _dsolve(system: Oscillator, x0: object, rhs: object) -> object:
    m, r, k = system.m, system.r, system.k
    lhs = m * x(t).diff(t, 2) + r * x(t).diff(t) + k * x(t)
    ics = {x(0): x0, x(t).diff(t).subs(t, 0): 0}
    return sympy.dsolve(sympy.Eq(lhs, rhs), x(t), ics=ics)


def _difference(a: object, b: object) -> float:
    points = (R(1, 2), 2, 5, 9, 13)
    return max(abs(float(sympy.N((a.rhs - b.rhs).subs(t, p), 30))) for p in points)


def run_case(case: tuple, repeat_ours: int = 5, repeat_theirs: int = 3) -> float:
    label, system, x0, force, rhs = case
    ours, sol = cold_time(lambda: system.solve(x0=x0, force=force), repeat_ours)
    theirs, ref = cold_time(lambda: _dsolve(system, x0, rhs), repeat_theirs)
    report(label, ours, theirs, f"max |diff| {_difference(sol, ref):.1e}")
    return theirs / ours


def main() -> None:
    system = Oscillator(1, 1, 1)
    system.solve(x0=1, force=Harmonic(1, 1))  # imports done outside the timings
    _dsolve(system, 1, sympy.cos(t))
    ratios = [run_case(case) for case in CASES]
    print(
        f"median speed-up over dsolve on the paper's cases: {statistics.median(ratios):.1f}x"
        " (goal >= 10x)"
    )
    pulse = run_case(PULSE, repeat_ours=5, repeat_theirs=1)
    print(f"speed-up over dsolve on the rectangular pulse: {pulse:.1f}x (goal >= 30x)")


if __name__ == "__main__":
    main()
