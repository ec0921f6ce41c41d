"""Exact responses to piecewise-linear forces: :class:`~oscillation.Sampled`, sums of steps.

numpy only; :func:`oscillation.response.response` calls :func:`piecewise` and
:func:`sampled_pieces`. A piecewise-linear force
is given by knots ``T_0 < T_1 < ... < T_{n-1}`` and, on each piece
``[T_j, T_{j+1})``, ``f(T_j + tau) = f_j + s_j tau`` (the last piece lasts for ever:
``f = s = 0`` after a sampled force, the total height after a sum of steps). From rest
at ``T_0``, the state ``(X_j, V_j)`` at each knot is carried to the next exactly::

    X_{j+1} = X_j phi0(h) + V_j phi1(h) + (f_j Psi(h) + s_j Psi2(h)) / m
    V_{j+1} = X_j phi0'(h) + V_j phi1'(h) + (f_j phi1(h) + s_j Psi(h)) / m

with ``h = T_{j+1} - T_j``, and between knots the same formulas with ``tau`` for ``h``
give ``x(t)``, ``x'(t)`` from the piece's start state. ``phi0``, ``phi1``, ``Psi``
(the step response times ``m``) and ``Psi2`` (its integral, the ramp response times
``m``) are the stable basis functions of :mod:`oscillation._kernel`.

No difference of two large responses is ever formed: a force that returns to zero
leaves free motion from the state it left, as a :class:`~oscillation.Pulse` does, so
``Step(1) - Step(1, at=2)`` keeps the digits of the pulse. Each piece's coefficients
are computed by numpy for all pieces at once (once per distinct piece length), the
propagation is a blocked scan of the affine maps (``_affine_scan``), and the
evaluation on the output times is vectorized: 1e5 samples take tens of milliseconds.
"""

from __future__ import annotations

import math

import numpy as np

from ._kernel import Consts, free_v, free_x, phi1, psi, psi2

__all__: list[str] = []


def states(
    c: Consts, knots: np.ndarray, level: np.ndarray, slope: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``(X_j, V_j)`` at every knot, from rest at the first (forces in N, slopes in N/s)."""
    n = knots.size
    xs = np.zeros(n)
    vs = np.zeros(n)
    if n < 2:
        return xs, vs
    h = np.diff(knots)
    # uniform samples (np.linspace) have a handful of distinct piece lengths: the basis
    # functions once for each
    lengths, which = np.unique(h, return_inverse=True)
    if lengths.size > h.size // 4:
        lengths, which = h, slice(None)
    p1, p2, q1 = (fn(c, lengths)[which] for fn in (psi, psi2, phi1))
    f, sl = level[:-1], slope[:-1]
    ux = (f * p1 + sl * p2) / c.m
    uv = (f * q1 + sl * p1) / c.m
    a, b = free_x(c, lengths, 1.0, 0.0)[which], free_x(c, lengths, 0.0, 1.0)[which]
    cc, d = free_v(c, lengths, 1.0, 0.0)[which], free_v(c, lengths, 0.0, 1.0)[which]
    xs[1:], vs[1:] = _affine_scan(a, b, cc, d, ux, uv)
    return xs, vs


def _affine_scan(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, ux: np.ndarray, uv: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``y_{j+1} = [[a_j, b_j], [c_j, d_j]] y_j + (ux_j, uv_j)`` from ``y_0 = 0``: all ``y_{j+1}``.

    In blocks of ``L = min(48, sqrt(n))`` maps: the maps are composed from each block's start,
    one column at a time for all blocks at once (``L`` numpy steps on arrays of
    ``n / L``); then the blocks' start states are carried from block to block (``n / L``
    scalar steps); then every state is its block's composite map applied to its block's
    start state (whole arrays). The composite maps are state transitions over at most
    ``L`` pieces, bounded like single ones (the system is stable): nothing grows.
    """
    n = ux.size
    size = max(1, min(48, math.isqrt(n)))  # few numpy steps, few scalar steps
    blocks = -(-n // size)
    pad = blocks * size - n
    ident = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    maps = [
        np.concatenate([arr, np.full(pad, fill)]).reshape(blocks, size)
        for arr, fill in zip((a, b, c, d, ux, uv), ident, strict=True)
    ]
    out = [np.empty((blocks, size)) for _ in range(6)]
    for arr, src in zip(out, maps, strict=True):
        arr[:, 0] = src[:, 0]
    ca, cb, cc, cd, cx, cv = (arr[:, 0].copy() for arr in out)
    for j in range(1, size):
        aj, bj, cj, dj, xj, vj = (src[:, j] for src in maps)
        ca, cb, cc, cd, cx, cv = (
            aj * ca + bj * cc,
            aj * cb + bj * cd,
            cj * ca + dj * cc,
            cj * cb + dj * cd,
            aj * cx + bj * cv + xj,
            cj * cx + dj * cv + vj,
        )
        for arr, col in zip(out, (ca, cb, cc, cd, cx, cv), strict=True):
            arr[:, j] = col
    # the state at each block's start, carried across whole blocks
    last = [arr[:, -1].tolist() for arr in out]
    sx, sv = [0.0], [0.0]
    x = v = 0.0
    for pa, pb, pc, pd, px, pv in zip(*last, strict=True):
        x, v = pa * x + pb * v + px, pc * x + pd * v + pv
        sx.append(x)
        sv.append(v)
    start_x = np.array(sx[:-1])[:, None]
    start_v = np.array(sv[:-1])[:, None]
    ca, cb, cc, cd, cx, cv = out
    ys_x = (ca * start_x + cb * start_v + cx).reshape(-1)[:n]
    ys_v = (cc * start_x + cd * start_v + cv).reshape(-1)[:n]
    return ys_x, ys_v


def piecewise(
    c: Consts,
    knots: np.ndarray,
    level: np.ndarray,
    slope: np.ndarray,
    t: np.ndarray,
    want: str,
) -> np.ndarray:
    """``x(t)`` (``want="x"``) or ``x'(t)`` under the piecewise-linear force, from rest.

    ``t`` is a flat float array; before the first knot the response is 0.
    """
    xs, vs = states(c, knots, level, slope)
    out = np.zeros_like(t)
    j = np.searchsorted(knots, t, side="right") - 1
    inside = j >= 0
    if not inside.any():
        return out
    j = j[inside]
    tau = t[inside] - knots[j]
    values = (xs if want == "x" else vs)[j]  # on a knot: the state carried there
    off = tau != 0.0
    if off.any():
        values[off] = _inside(c, xs, vs, level, slope, j[off], tau[off], want)
    out[inside] = values
    return out


def _inside(
    c: Consts,
    xs: np.ndarray,
    vs: np.ndarray,
    level: np.ndarray,
    slope: np.ndarray,
    j: np.ndarray,
    tau: np.ndarray,
    want: str,
) -> np.ndarray:
    """The response at ``tau > 0`` into piece ``j``, from the piece's start state."""
    f, sl = level[j], slope[j]
    ramps = bool(np.any(sl))
    free = free_x if want == "x" else free_v
    if (j == j[0]).all():  # one piece (a single step, say): one free motion, or none from rest
        x, v = float(xs[j[0]]), float(vs[j[0]])
        part = free(c, tau, x, v) if x or v else 0.0
    else:
        part = xs[j] * free(c, tau, 1.0, 0.0) + vs[j] * free(c, tau, 0.0, 1.0)
    if want == "x":
        forced = f * psi(c, tau)
        if ramps:
            forced += sl * psi2(c, tau)
    else:
        forced = f * phi1(c, tau)
        if ramps:
            forced += sl * psi(c, tau)
    return part + forced / c.m


def sampled_pieces(times: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(level, slope)`` per knot of a sampled force: linear pieces, then 0 after the last."""
    level = values.copy()
    level[-1] = 0.0
    slope = np.zeros_like(values)
    slope[:-1] = np.diff(values) / np.diff(times)
    return level, slope
