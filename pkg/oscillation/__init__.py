"""oscillation: free and forced harmonic oscillations, exact, symbolic and animated.

A companion to H. Pleym's paper *Visualizing Free and Forced Harmonic Oscillations
using Maple V R5*. ``import oscillation`` loads numpy only; sympy, scipy, matplotlib
and python-control are imported on first use.

Examples
--------
>>> import oscillation as osc
>>> system = osc.Oscillator(m=1, r=2, k=1)
>>> system.damping
<Damping.CRITICAL: 'critically damped'>
>>> float(system.response([1.0], x0=2)[0])  # 2 e^{-t} + 2 t e^{-t} at t = 1
1.4715177646857693
"""

from __future__ import annotations

import importlib
from typing import Any

from . import forcing as _forcing
from .forcing import *  # noqa: F403  (the force classes: forcing.__all__)
from .model import Damping, NearCriticalWarning, Oscillator

__version__ = "0.4.0"

__all__ = ["Damping", "NearCriticalWarning", "Oscillator", *_forcing.__all__]
# t, s and omega (the sympy symbols) are attributes, not in __all__: ``from oscillation
# import *`` must not replace a student's own ``t`` (a time array, say)

_SUBMODULES = {
    # the numeric layer
    "response",
    "sampled",
    "energy",
    "frequency",
    "stepinfo",
    "identify",
    "superposition",
    "convergence",
    "symbolic",
    "lti",
    # the pictures, the paper's figures, the live sliders, the command line
    "plots",
    "animation",
    "figures",
    "explore",
    "cli",
}
_SYMBOLS = {"t", "s", "omega"}


def __getattr__(name: str) -> Any:
    """Load submodules and the sympy symbols ``t``, ``s``, ``omega`` on first use (PEP 562)."""
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    if name in _SYMBOLS:
        return getattr(importlib.import_module(".symbolic", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | _SUBMODULES | _SYMBOLS)
