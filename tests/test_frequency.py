"""The frequency response, peak and half-power band against 50-digit mpmath and python-control.

Expected values come from mpmath (``1/(k - m w^2 + i r w)`` evaluated at 50 digits at
the floats' exact binary values; peaks and band edges by ``findroot`` at 50 digits),
from python-control, or from the definitions (phase limits). None is copied from
our own output.
"""

from __future__ import annotations

import math
import warnings

import mpmath
import numpy as np
import pytest
from mpmath import mp, mpf

from oscillation import Oscillator
from oscillation.frequency import (
    frequency_response,
    half_power_band,
    half_power_bandwidth,
    peak_amplitude,
    transmissibility,
)

SYSTEMS = [
    (1.0, 0.25, 4.0),
    (1.0, 1e-4, 1.0),
    (1e-3, 0.01, 1e4),
    (1e4, 3.0, 1e-3),
    (2.0, 3.0, 1.5),  # r^2 = 9 >= 2 m k = 6: underdamped but no resonance peak
    (1.0, 1.2, 1.0),  # r^2 = 1.44 in [0.586, 2): lower edge at 0
    (1.0, 2.0, 1.0),  # critical: no peak
    (1.0, 1e3, 1.0),  # far overdamped
]


def _h_mp(params, w):
    m, r, k = (mpf(p) for p in params)
    w = mpf(w)
    return 1 / (k - m * w * w + 1j * r * w)


@pytest.mark.parametrize("params", SYSTEMS)
def test_frequency_response_matches_mpmath(params):
    """|H| and arg H at 50 digits; tolerance = float rounding of w0 (eps k |H|^2) + 1e-14."""
    m, _, k = params
    w0 = math.sqrt(k / m)
    omega = np.concatenate([[0.0], np.geomspace(w0 * 1e-3, w0 * 1e3, 41), [w0, w0 * (1 + 1e-9)]])
    mag, phase = frequency_response(Oscillator(*params), omega)
    with mp.workdps(50):
        ref = [_h_mp(params, w) for w in omega]
        ref_mag = np.array([float(abs(h)) for h in ref])
        ref_phase = np.array([float(mpmath.arg(h)) for h in ref])
    slack = 4e-16 * k * ref_mag  # |d|H|/|H|| from the rounding of k - m w^2 near w0
    assert np.all(np.abs(mag - ref_mag) <= ref_mag * (1e-14 + slack))
    assert np.all(np.abs(phase - ref_phase) <= 1e-14 + slack)


def test_phase_is_exactly_minus_half_pi_at_w0():
    """arg H(i w0) = -pi/2 for damped and undamped systems (the definition)."""
    for params in [(1.0, 0.0, 2.0), (3.0, 0.0, 7.0), (1.0, 0.5, 2.0), (1e-3, 5.0, 1e4)]:
        system = Oscillator(*params)
        _, phase = frequency_response(system, system.natural_frequency)
        assert phase == -math.pi / 2


def test_undamped_phase_and_infinite_peak_without_warning():
    """r = 0: phase 0 below w0 and -pi above, |H(i w0)| = inf, no RuntimeWarning."""
    system = Oscillator(1.0, 0.0, 2.0)
    w0 = system.natural_frequency
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mag, phase = frequency_response(system, [0.5 * w0, w0, 2.0 * w0])
    assert phase.tolist() == [0.0, -math.pi / 2, -math.pi]
    assert mag[1] == math.inf
    assert mag[0] == pytest.approx(1 / (2.0 - 0.25 * 2.0), rel=1e-15)


@pytest.mark.parametrize("params", SYSTEMS)
def test_phase_continuous_and_in_range(params):
    """Phase in [-pi, 0], non-increasing in w (H has no zeros: a continuous arg)."""
    w = np.linspace(0, 20 * math.sqrt(params[2] / params[0]), 20001)
    _, phase = frequency_response(Oscillator(*params), w)
    assert phase.min() >= -math.pi
    assert phase.max() <= 0
    assert np.all(np.diff(phase) <= 0)


def test_scalar_and_shape():
    """A scalar omega gives 0-d results; shapes are kept; |H(i w0)| = 1/(r w0) = 2."""
    system = Oscillator(1, 0.5, 1)
    mag, phase = frequency_response(system, 1.0)
    assert np.ndim(mag) == 0
    assert isinstance(float(phase), float)
    assert frequency_response(system, np.ones((2, 3)))[0].shape == (2, 3)
    assert mag == pytest.approx(2.0, rel=1e-15)  # |H(i)| = 1/(r w) at w0 = 1


def test_agrees_with_python_control():
    """python-control's frequency_response on the same grid (independent tool)."""
    control = pytest.importorskip("control")
    params = (2.0, 0.7, 5.0)
    w = np.geomspace(0.01, 100, 300)
    resp = control.frequency_response(control.tf([1.0], list(params)), w)
    mag, phase = frequency_response(Oscillator(*params), w)
    assert np.allclose(mag, np.squeeze(resp.magnitude), rtol=1e-12)
    assert np.allclose(phase, np.unwrap(np.squeeze(resp.phase)), rtol=0, atol=1e-12)


def _peak_mp(params):
    """(w_peak, |H| at it) by findroot of d|H|^2/dw at 50 digits, or w = 0."""
    m, r, k = (mpf(p) for p in params)
    with mp.workdps(50):

        def inv2(w):
            return (k - m * w * w) ** 2 + (r * w) ** 2

        if r * r < 2 * m * k:
            guess = mpmath.sqrt(k / m)
            wp = mpmath.findroot(lambda w: mpmath.diff(inv2, w), guess * 0.999)
        else:
            wp = mpf(0)
        return wp, 1 / mpmath.sqrt(inv2(wp)), inv2


@pytest.mark.parametrize("params", [p for p in SYSTEMS if p[1] > 0.05])
def test_peak_amplitude_matches_mpmath(params):
    """max_w F0 |H| from findroot at 50 digits (light damping is in the band test below)."""
    _, peak, _ = _peak_mp(params)
    assert peak_amplitude(Oscillator(*params), F0=-2.5) == pytest.approx(2.5 * float(peak), 1e-14)


def test_peak_amplitude_light_damping_and_undamped():
    """Q = 1e4: the peak is 1/(r w_d) (closed form checked at 50 digits); r = 0 gives inf."""
    params = (1.0, 1e-4, 1.0)
    with mp.workdps(50):
        m, r, k = (mpf(p) for p in params)
        peak = 1 / (r * mpmath.sqrt(k / m - r * r / (4 * m * m)))
        wr = mpmath.sqrt(k / m - r * r / (2 * m * m))
        assert abs(abs(_h_mp(params, wr)) - peak) < mpf(10) ** -40
    assert peak_amplitude(Oscillator(*params)) == pytest.approx(float(peak), rel=1e-14)
    assert peak_amplitude(Oscillator(1, 0, 1)) == math.inf


def _band_mp(params):
    """Half-power edges at 50 digits: the positive real roots of the quartic in w,
    ``|H|^-2 - 2 |H_peak|^-2``, by mpmath's general polynomial root finder (``polyroots``),
    then polished by ``findroot`` on the original function."""
    wp, _, inv2 = _peak_mp(params)
    with mp.workdps(50):
        m, r, k = (mpf(p) for p in params)
        target = 2 * inv2(wp)
        coeffs = [m * m, 0, r * r - 2 * m * k, 0, k * k - target]
        roots = mpmath.polyroots(coeffs, maxsteps=200, extraprec=200)
        edges = sorted(
            mpmath.findroot(lambda w: inv2(w) - target, mpmath.re(z))
            for z in roots
            if abs(mpmath.im(z)) < mpf(10) ** -30 and mpmath.re(z) > 0
        )
        if len(edges) == 1:
            return mpf(0), edges[0]
        return edges[0], edges[1]


@pytest.mark.parametrize("params", SYSTEMS)
def test_half_power_band_matches_mpmath(params):
    """The -3 dB band edges from an independent 50-digit root finder."""
    lo_ref, hi_ref = _band_mp(params)
    lo, hi = half_power_band(Oscillator(*params))
    assert lo == pytest.approx(float(lo_ref), rel=1e-14, abs=0)
    assert hi == pytest.approx(float(hi_ref), rel=1e-14)
    width = half_power_bandwidth(Oscillator(*params))
    assert width == pytest.approx(float(hi_ref - lo_ref), rel=1e-13)


def test_band_lower_edge_at_zero_when_dc_is_above_half_power():
    """(2 - sqrt 2) m k <= r^2 < 2 m k: |H(0)| = 1/k > peak/sqrt(2), so lo = 0 (definition)."""
    system = Oscillator(1.0, 1.2, 1.0)
    lo, hi = half_power_band(system)
    assert lo == 0.0
    peak = peak_amplitude(system)
    assert peak / math.sqrt(2) < 1.0  # |H(0)| = 1/k = 1
    mag, _ = frequency_response(system, hi)
    assert mag == pytest.approx(peak / math.sqrt(2), rel=1e-14)


def test_undamped_band_is_degenerate():
    """r = 0: the band shrinks to (w0, w0), its r -> 0 limit (documented)."""
    system = Oscillator(2.0, 0.0, 8.0)
    assert half_power_band(system) == (2.0, 2.0)
    assert half_power_bandwidth(system) == 0.0


def test_bandwidth_light_damping_is_r_over_m():
    """Q = 1e6: hi - lo = r/m to 1e-12 relative (the expansion of the exact band in r)."""
    params = (2.0, 4e-6, 8.0)
    lo_ref, hi_ref = _band_mp(params)
    width = half_power_bandwidth(Oscillator(*params))
    assert width == pytest.approx(float(hi_ref - lo_ref), rel=1e-12)
    assert width == pytest.approx(2e-6, rel=1e-11)


@pytest.mark.parametrize("params", [(1.0, 0.5, 1.0), (1e-3, 1e10, 1e4), (1.0, 0.0, 1.0)])
def test_huge_frequencies_are_finite_and_accurate(params):
    """w up to 1.7e308: no overflow warning; |H| and arg H as mpmath gives them (r w > 0 side)."""
    w = np.array([0.0, 0.5, 3.0, 1e10, 1e100, 1e150, 1e200, 1e300, 1.7e308])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mag, phase = frequency_response(Oscillator(*params), w)
    with mp.workdps(50):
        ref = [_h_mp(params, x) for x in w]
    ref_mag = np.array([float(abs(h)) for h in ref])
    normal = ref_mag > 1e-300  # below that, 0 is as good as a subnormal
    assert np.allclose(mag[normal], ref_mag[normal], rtol=1e-14, atol=0)
    assert np.all(mag[~normal] <= 1e-300)
    assert np.all(np.isfinite(phase))
    if params[1] == 0:  # undamped: exactly -pi above w0
        assert np.all(phase[w > 1e10] == -math.pi)
    # the reference's arg of a negative real is +pi; ours is the limit -pi from above
    ref_phase = np.array([float(mpmath.arg(h)) for h in ref])
    ref_phase[ref_phase > 0] -= 2 * math.pi
    assert np.allclose(phase, ref_phase, rtol=0, atol=1e-14)


# -- transmissibility T(i w) = (k + i r w) / (k - m w^2 + i r w) -------------------------


def _t_mp(params, w):
    m, r, k = (mpf(p) for p in params)
    w = mpf(w)
    return (k + 1j * r * w) / (k - m * w * w + 1j * r * w)


@pytest.mark.parametrize("params", SYSTEMS)
def test_transmissibility_matches_mpmath(params):
    """|T| and arg T against mpmath at 30 digits (the floats' exact binary values), from
    w = 0 to six decades either side of w0; tolerance as for H (rounding of w0)."""
    m, _, k = params
    w0 = math.sqrt(k / m)
    omega = np.concatenate([[0.0], np.geomspace(w0 * 1e-6, w0 * 1e6, 61), [w0, w0 * (1 + 1e-9)]])
    mag, phase = transmissibility(Oscillator(*params), omega)
    with mp.workdps(30):
        ref = [_t_mp(params, w) for w in omega]
        ref_mag = np.array([float(abs(h)) for h in ref])
        ref_phase = np.array([float(mpmath.arg(h)) for h in ref])
    slack = 4e-16 * k * np.abs(frequency_response(Oscillator(*params), omega)[0])
    assert np.all(np.abs(mag - ref_mag) <= ref_mag * (1e-14 + slack))
    assert np.all(np.abs(phase - ref_phase) <= 1e-14 + slack)
    small = np.abs(ref_phase) < 1e-3  # far below w0: small phases keep their relative digits
    assert np.all(np.abs(phase[small] - ref_phase[small]) <= 1e-13 * np.abs(ref_phase[small]))


@pytest.mark.parametrize("zeta", [0.0, 0.01, 0.1, 0.5, 1.0, 3.0])
def test_transmissibility_is_one_at_sqrt2_w0(zeta):
    """|T| = 1 exactly where k^2 = (k - m w^2)^2, w = sqrt(2) w0, for every damping; above
    it |T| < 1, below it |T| > 1 (the isolation chart)."""
    system = Oscillator.from_natural(3.0, zeta, m=2.0)
    w = math.sqrt(2) * 3.0
    mag, _ = transmissibility(system, [w * 0.999, w, w * 1.001])
    assert mag[1] == pytest.approx(1.0, abs=1e-14)
    assert mag[0] > 1 > mag[2]


@pytest.mark.parametrize("zeta", [1e-6, 1e-3, 0.01, 0.2])
def test_transmissibility_peak_limits(zeta):
    """At w0, |T| = sqrt(1 + 4 zeta^2) / (2 zeta) (closed form, mpmath): 1/(2 zeta) as
    zeta -> 0. Its maximum over w is where d|T|^2/du = 0 (u = w^2), the root of
    m r^2 u^2 + 2 m k^2 u - 2 k^3 (by hand), w = w0 sqrt(sqrt(1 + 8 zeta^2) - 1) / (2 zeta),
    a little below w0 (about w0 sqrt(1 - 2 zeta^2)); the peak tends to 1/(2 zeta) too."""
    system = Oscillator.from_natural(2.0, zeta)
    at_w0 = float(transmissibility(system, 2.0)[0])
    with mp.workdps(30):
        z = mpf(zeta)
        exact = mpmath.sqrt(1 + 4 * z * z) / (2 * z)
        top = 2 * mpmath.sqrt(mpmath.sqrt(1 + 8 * z * z) - 1) / (2 * z)
        peak = abs(_t_mp(system.floats, top))
    assert at_w0 == pytest.approx(float(exact), rel=1e-13)
    assert 2.0 * math.sqrt(1 - 2 * zeta**2) <= float(top) < 2.0
    assert float(transmissibility(system, float(top))[0]) == pytest.approx(float(peak), rel=1e-13)
    dense = np.linspace(2.0 * (1 - 4 * zeta), 2.0 * (1 + 4 * zeta), 20001)
    assert transmissibility(system, dense)[0].max() <= float(peak) * (1 + 1e-14)
    assert float(peak) * 2 * zeta == pytest.approx(1.0, rel=3 * zeta + 1e-9)


def test_transmissibility_limits_and_undamped():
    """w = 0: T = 1; r = 0: T = k / (k - m w^2) (real), inf at w0; huge w: r / (m w)."""
    mag, phase = transmissibility(Oscillator(2.0, 0.0, 8.0), [0.0, 1.0, 2.0, 3.0, 1e200])
    assert mag[0] == 1.0
    assert phase[0] == 0.0
    assert mag[1] == pytest.approx(8 / 6, rel=1e-15)
    assert phase[1] == 0.0
    assert mag[2] == math.inf
    assert phase[2] == -math.pi / 2
    assert mag[3] == pytest.approx(8 / 10, rel=1e-15)
    assert phase[3] == -math.pi
    assert mag[4] == pytest.approx(8 / (2 * 1e400), abs=1e-300)
    mag, phase = transmissibility(Oscillator(2.0, 0.5, 8.0), [1e150, 1e300, 1.7e308])
    assert np.all(np.isfinite(mag))
    assert np.all(np.isfinite(phase))
    assert mag[:2] == pytest.approx([0.5 / (2 * 1e150), 0.5 / (2 * 1e300)], rel=1e-15)
    assert phase == pytest.approx(-math.pi / 2, abs=1e-15)
    assert transmissibility(Oscillator(1, 0.5, 4), 0.0)[0].shape == ()


def test_transmissibility_rejects_bad_input():
    with pytest.raises(TypeError, match="system must be an Oscillator"):
        transmissibility((1, 2, 3), [1.0])
    with pytest.raises(ValueError, match=r"omega must be non-negative, got -1\.0"):
        transmissibility(Oscillator(1, 1, 1), [-1.0])
    with pytest.raises(TypeError, match="omega must be"):
        transmissibility(Oscillator(1, 1, 1), "2")


def test_transmissibility_method_delegates():
    system = Oscillator(1, 0.3, 5)
    w = np.linspace(0, 10, 11)
    for ours, ref in zip(system.transmissibility(w), transmissibility(system, w), strict=True):
        assert np.array_equal(ours, ref)


@pytest.mark.parametrize("params", SYSTEMS)
def test_transmissibility_matches_python_control(params):
    """python-control's frequency response of (r s + k) / (m s^2 + r s + k)."""
    control = pytest.importorskip("control")
    m, r, k = params
    w0 = math.sqrt(k / m)
    omega = np.geomspace(w0 * 1e-3, w0 * 1e3, 61)
    mag_c, phase_c, _ = control.frequency_response(control.tf([r, k], [m, r, k]), omega)
    mag, phase = transmissibility(Oscillator(*params), omega)
    assert np.allclose(mag, mag_c, rtol=1e-9)
    assert np.allclose(phase, phase_c, atol=1e-9)


# -- isolation: where |T| stays below a level -------------------------------------------------
def _transmissibility_mp(m, r, k):
    m, r, k = (mpmath.mpf(str(v)) for v in (m, r, k))
    return lambda w: mpmath.sqrt((k * k + (r * w) ** 2) / ((k - m * w * w) ** 2 + (r * w) ** 2))


@pytest.mark.parametrize("level", [0.5, 0.25, 0.1, 1e-3, 1e-8])
def test_isolation_frequency_undamped_is_the_hand_formula(level):
    from oscillation.frequency import isolation_frequency

    for m, k in [(1, 4), (2, 3), (0.5, 10)]:
        w0 = mpmath.sqrt(mpmath.mpf(k) / mpmath.mpf(str(m)))
        want = float(w0 * mpmath.sqrt(1 + 1 / mpmath.mpf(str(level))))
        got = isolation_frequency(Oscillator(m, 0, k), level)
        assert got == pytest.approx(want, rel=4e-16), (m, k, level)


@pytest.mark.parametrize(
    ("params", "level"),
    [
        ((1, 0.4, 4), 0.1),
        ((1, 0.4, 4), 0.5),
        ((2, 3, 5), 0.2),
        ((1, 2, 1), 0.7),
        ((1, 10, 1), 0.9),
    ],
)
def test_isolation_frequency_is_mpmaths_root(params, level):
    """findroot at 30 digits on ``|T(w)| = level`` above ``sqrt(2) w0``; |T| below it after."""
    from oscillation.frequency import isolation_frequency, transmissibility

    system = Oscillator(*params)
    got = isolation_frequency(system, level)
    with mpmath.workdps(30):
        t_mp = _transmissibility_mp(*params)
        lv = mpmath.mpf(str(level))
        want = float(mpmath.findroot(lambda w: t_mp(w) / lv - 1, got * 1.01))
    assert got == pytest.approx(want, rel=1e-14)
    assert float(transmissibility(system, got)[0]) == pytest.approx(level, rel=1e-12)
    above = got * np.linspace(1.0, 100.0, 2001)[1:]
    assert np.all(transmissibility(system, above)[0] < level)
    assert Oscillator(*params).isolation_frequency(level) == got


def test_isolation_frequency_refuses_bad_levels():
    from oscillation.frequency import isolation_frequency

    system = Oscillator(1, 0.4, 4)
    for level in (0, -0.5):
        with pytest.raises(ValueError, match="level must be positive"):
            isolation_frequency(system, level)
    for level in (1, 1.5):
        with pytest.raises(ValueError, match=r"level must be below 1"):
            isolation_frequency(system, level)
    with pytest.raises(TypeError, match="level must be a real number"):
        isolation_frequency(system, "0.1")


def test_half_power_bandwidth_is_exact_not_two_zeta_w0():
    """w0 = 20, zeta = 0.1: the -3 dB edges by mpmath findroot, 4.0415 apart (not 4.0)."""
    m, r, k = (mpmath.mpf(v) for v in (1, 4, 400))
    with mpmath.workdps(30):
        h = lambda w: 1 / abs(k - m * w * w + 1j * r * w)  # noqa: E731
        wr = mpmath.sqrt(k / m - r * r / (2 * m * m))
        half = h(wr) / mpmath.sqrt(2)
        lo = mpmath.findroot(lambda w: h(w) / half - 1, 18)
        hi = mpmath.findroot(lambda w: h(w) / half - 1, 22)
        want = float(hi - lo)
    got = Oscillator(1, 4, 400).half_power_bandwidth()
    assert got == pytest.approx(want, rel=1e-13)
    assert round(got, 4) == 4.0415
