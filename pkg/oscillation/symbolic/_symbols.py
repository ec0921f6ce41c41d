"""The sympy symbols of the symbolic layer, made once here for its modules.

They are documented where the reader meets them, in :mod:`oscillation.symbolic`.
"""

from __future__ import annotations

import sympy
from sympy import Function, Symbol

t = Symbol("t", real=True)
s = Symbol("s")
omega = Symbol("omega", positive=True)
x = Function("x")
X = Function("X")
F = Function("F")
m, r, k = sympy.symbols("m r k", positive=True)
x_0, v_0 = sympy.symbols("x_0 v_0", real=True)
d = Symbol("d", real=True)
F_0 = Symbol("F_0", positive=True)
eps = Symbol("epsilon", positive=True)
a = Symbol("a", nonnegative=True)
