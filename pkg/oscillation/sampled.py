"""Exact responses to piecewise-linear forces: :class:`~oscillation.Sampled`, sums of steps.

numpy only; :func:`oscillation.response.response` calls ``piecewise`` and
``sampled_pieces``. A piecewise-linear force
is given by knots ``T_0 < T_1 < ... < T_{n-1}`` and, on each piece
``[T_j, T_{j+1})``, ``f(T_j + tau) = f_j + s_j tau`` (the last piece lasts for ever:
``f = s = 0`` after a sampled force, the total height after a sum of steps). From rest
at ``T_0``, the state ``(X_j, V_j)`` at each knot is carried to the next exactly::

    X_{j+1} = X_j phi0(h) + V_j phi1(h) + (f_j Psi(h) + s_j Psi2(h)) / m
    V_{j+1} = X_j phi0'(h) + V_j phi1'(h) + (f_j phi1(h) + s_j Psi(h)) / m

with ``h = T_{j+1} - T_j``, and between knots the same formulas with ``tau`` for ``h``
give ``x(t)``, ``x'(t)`` from the piece's start state. ``phi0``, ``phi1``, ``Psi``
(the step response times ``m``) and ``Psi2`` (its integral, the ramp response times
``m``) are the stable basis functions of ``_kernel``.

That form is the accurate one on short pieces (narrow pulses). On a long piece (``h
rate > 1``, ``settling_rate``: ``w0``, or the slow root ``|s1|`` when overdamped) a
slowly varying force leaves the system next to its quasi-static state, where the terms
above (``w0 X ~ f/(m w0)``) cancel to a small ``x'`` and their phase errors
(``w0 tau`` large) would be amplified. There the particular solution is exact and
simple, ``x_p(tau) = (f - s r/k)/k + s tau/k``, ``x_p' = s/k``, and the response is
``x_p`` plus the free motion from the offset ``z = (X - x_p(0), V - x_p'(0))``::

    x(T_j + tau) = free_x(tau; z_j) + x_p(tau),   x'(T_j + tau) = free_v(tau; z_j) + s_j/k

The offsets are what is carried from knot to knot across long pieces: the increment
``x_p(h) - x_p(0)`` of the next piece is formed from the levels' difference first
(``(f_j - f_{j+1}) + s_j h``, which a continuous force cancels exactly), so that no
big term is multiplied by a phase. Each state is then ``A z_j`` plus the piece's own
part, ``x_p(h)`` on a long piece, the ``Psi`` terms on a short one (and on the first,
which starts from rest). Inside a long piece that starts settled, ``|z| + |x_p(0)| <= 2
|(X, V)|`` in the norm ``w0 |x| + |v|`` (the quasi-static form cannot cancel there), the
quasi-static form is used at every ``tau``; elsewhere the ``Psi`` form, whose terms are
then no larger than the offset's (a step or a ramp that starts from far from its
quasi-static state: both forms carry the same phase errors, the ``Psi`` form fewer
roundings).

No difference of two large responses is ever formed: a force that returns to zero
leaves free motion from the state it left, as a :class:`~oscillation.Pulse` does, so
``Step(1) - Step(1, at=2)`` keeps the digits of the pulse. Each piece's coefficients
are computed by numpy for all pieces at once (once per distinct piece length), the
propagation is a blocked scan of the affine maps (``_affine_scan``), and the
evaluation on the output times is vectorized: 1e5 samples take tens of milliseconds.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ._kernel import Consts, free_v, free_x, phi1, psi, psi2

__all__: list[str] = []


class States(NamedTuple):
    """The state at every knot, twice: as it is and as its offset from the quasi-static one.

    ``xs, vs``: ``(X_j, V_j)``. ``qx, qv``: the particular solution's state at each knot
    on a long piece (``x_p(0) = (f - s r/k)/k``, ``x_p' = s/k``), 0 on a short one;
    ``zx, zv``: ``(X_j - qx_j, V_j - qv_j)``, carried as such; ``long``: the pieces
    with ``h rate > 1`` (:func:`settling_rate`; the last piece is long); ``settled``:
    the long pieces that start next to their quasi-static state, where
    ``|z| + |q| <= 2 |(X, V)|`` in the norm ``w0 |x| + |v|`` (no cancellation in
    ``q + free(z)`` even at small ``tau``).
    """

    xs: np.ndarray
    vs: np.ndarray
    zx: np.ndarray
    zv: np.ndarray
    qx: np.ndarray
    qv: np.ndarray
    long: np.ndarray
    settled: np.ndarray


def settling_rate(c: Consts) -> float:
    """The slowest rate of the free motion: ``w0``, or ``|s1|`` when overdamped.

    A piece with ``h rate > 1`` is long: the state at its end is ``x_p(h)`` plus the
    free motion from the offset ``(X - x_p(0), V - x_p'(0))``, which no longer cancels
    (``1 - phi0(h)`` has its digits); a shorter one keeps the ``Psi`` form.
    """
    return -c.s1 if c.case == "over" else math.sqrt(c.w0sq)


def states(c: Consts, knots: np.ndarray, level: np.ndarray, slope: np.ndarray) -> States:
    """The states at every knot, from rest at the first (forces in N, slopes in N/s)."""
    n = knots.size
    h = np.diff(knots)
    long = np.ones(n, dtype=bool)
    long[:-1] = h * settling_rate(c) > 1.0
    long[0] = False  # from rest: the Psi form is exact (relative accuracy, no phase)
    qx = np.where(long, (level - slope * (c.r / c.k)) / c.k, 0.0)
    qv = np.where(long, slope / c.k, 0.0)
    zx, zv = -qx, -qv  # from rest at the first knot
    xs, vs = np.zeros(n), np.zeros(n)
    if n < 2:
        return _with_settled(c, xs, vs, zx, zv, qx, qv, long)
    # uniform samples (np.linspace) have a handful of distinct piece lengths: the basis
    # functions once for each
    lengths, which = np.unique(h, return_inverse=True)
    if lengths.size > h.size // 4:
        lengths, which = h, slice(None)
    a, b = free_x(c, lengths, 1.0, 0.0)[which], free_x(c, lengths, 0.0, 1.0)[which]
    cc, d = free_v(c, lengths, 1.0, 0.0)[which], free_v(c, lengths, 0.0, 1.0)[which]
    f, sl, lj = level[:-1], slope[:-1], long[:-1]
    # (ex, ev): the piece's part of the state at its end, beside the free motion A z_j.
    # Long: the particular solution there, x_p(h) = x_p(0) + s h/k; short: the response
    # to the piece's force from rest, (f Psi + s Psi2)/m and (f phi1 + s Psi)/m
    ex, ev = qx[:-1] + sl * h / c.k, qv[:-1].copy()
    # (wx, wv) = (ex, ev) - (qx, qv) of the next knot: the offset's increment. Long: the
    # difference of two particular solutions, grouped so that a continuous force's
    # levels cancel exactly first
    f_next = np.where(long[1:], level[1:], 0.0)
    s_next = np.where(long[1:], slope[1:], 0.0)
    wx = ((f - f_next) + sl * h - (sl - s_next) * (c.r / c.k)) / c.k
    wv = (sl - s_next) / c.k
    short = ~lj
    if short.any():
        need = np.zeros(lengths.size, dtype=bool)  # the lengths of the short pieces
        need[which[short] if isinstance(which, np.ndarray) else short] = True
        p1, p2, q1 = (np.zeros_like(lengths) for _ in range(3))
        for arr, fn in ((p1, psi), (p2, psi2), (q1, phi1)):
            arr[need] = fn(c, lengths[need])
        p1, p2, q1 = (arr[which][short] for arr in (p1, p2, q1))
        fs, ss = f[short], sl[short]
        ex[short] = (fs * p1 + ss * p2) / c.m
        ev[short] = (fs * q1 + ss * p1) / c.m
        wx[short] = ex[short] - qx[1:][short]
        wv[short] = ev[short] - qv[1:][short]
    # the offset at the first knot, -(qx_0, qv_0), carried into the first increment
    wx[0] += a[0] * zx[0] + b[0] * zv[0]
    wv[0] += cc[0] * zx[0] + d[0] * zv[0]
    zx[1:], zv[1:] = _affine_scan(a, b, cc, d, wx, wv)
    # each state from its piece's start: A z_j + (ex, ev), no difference of big terms
    xs[1:] = a * zx[:-1] + b * zv[:-1] + ex
    vs[1:] = cc * zx[:-1] + d * zv[:-1] + ev
    return _with_settled(c, xs, vs, zx, zv, qx, qv, long)


def _with_settled(c: Consts, *arrays: np.ndarray) -> States:
    """The :class:`States` of ``xs, vs, zx, zv, qx, qv, long``, and which are settled."""
    xs, vs, zx, zv, qx, qv, long = arrays
    w0 = math.sqrt(c.w0sq)
    near = w0 * (np.abs(zx) + np.abs(qx)) + np.abs(zv) + np.abs(qv)
    settled = long & (near <= 2.0 * (w0 * np.abs(xs) + np.abs(vs)))
    return States(xs, vs, zx, zv, qx, qv, long, settled)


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
    st = states(c, knots, level, slope)
    out = np.zeros_like(t)
    j = np.searchsorted(knots, t, side="right") - 1
    inside = j >= 0
    if not inside.any():
        return out
    j = j[inside]
    tau = t[inside] - knots[j]
    values = (st.xs if want == "x" else st.vs)[j]  # on a knot: the state carried there
    off = tau != 0.0
    if off.any():
        values[off] = _inside(c, st, level, slope, j[off], tau[off], want)
    out[inside] = values
    return out


def _free(
    c: Consts, xs: np.ndarray, vs: np.ndarray, j: np.ndarray, tau: np.ndarray, want: str
) -> np.ndarray:
    """The free motion at ``tau`` into piece ``j`` from the state ``(xs_j, vs_j)``."""
    free = free_x if want == "x" else free_v
    if (j == j[0]).all():  # one piece (a single step, say): one free motion, or none from rest
        x, v = float(xs[j[0]]), float(vs[j[0]])
        return free(c, tau, x, v) if x or v else np.zeros_like(tau)
    return xs[j] * free(c, tau, 1.0, 0.0) + vs[j] * free(c, tau, 0.0, 1.0)


def _inside(
    c: Consts,
    st: States,
    level: np.ndarray,
    slope: np.ndarray,
    j: np.ndarray,
    tau: np.ndarray,
    want: str,
) -> np.ndarray:
    """The response at ``tau > 0`` into piece ``j``, from the piece's start state.

    On a settled piece (:class:`States`): the particular solution plus the free motion
    from the offset, ``x_p(tau) + free(z_j)``; elsewhere the state's free motion plus the
    response to the piece's force from rest.
    """
    late = st.settled[j]
    if late.all():
        return _quasi_static(c, st, slope, j, tau, want)
    if not late.any():
        return _from_start(c, st, level, slope, j, tau, want)
    out = np.empty_like(tau)
    out[late] = _quasi_static(c, st, slope, j[late], tau[late], want)
    early = ~late
    out[early] = _from_start(c, st, level, slope, j[early], tau[early], want)
    return out


def _quasi_static(
    c: Consts, st: States, slope: np.ndarray, j: np.ndarray, tau: np.ndarray, want: str
) -> np.ndarray:
    """``x_p(tau) + free(z_j)``: ``x_p = qx_j + s_j tau/k``, ``x_p' = qv_j``."""
    out = _free(c, st.zx, st.zv, j, tau, want)
    if want == "x":
        out += st.qx[j] + slope[j] * tau / c.k
    else:
        out += st.qv[j]
    return out


def _from_start(
    c: Consts,
    st: States,
    level: np.ndarray,
    slope: np.ndarray,
    j: np.ndarray,
    tau: np.ndarray,
    want: str,
) -> np.ndarray:
    """``free(X_j, V_j) + (f Psi + s Psi2)/m`` (``x'``: ``(f phi1 + s Psi)/m``)."""
    f, sl = level[j], slope[j]
    ramps = bool(np.any(sl))
    out = _free(c, st.xs, st.vs, j, tau, want)
    if want == "x":
        forced = f * psi(c, tau)
        if ramps:
            forced += sl * psi2(c, tau)
    else:
        forced = f * phi1(c, tau)
        if ramps:
            forced += sl * psi(c, tau)
    forced /= c.m
    out += forced
    return out


def sampled_pieces(times: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(level, slope)`` per knot of a sampled force: linear pieces, then 0 after the last."""
    level = values.copy()
    level[-1] = 0.0
    slope = np.zeros_like(values)
    slope[:-1] = np.diff(values) / np.diff(times)
    return level, slope
