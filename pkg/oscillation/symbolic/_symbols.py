"""The sympy symbols of the symbolic layer (re-exported by :mod:`oscillation.symbolic`)."""

from __future__ import annotations

import sympy
from sympy import Function, Symbol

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
