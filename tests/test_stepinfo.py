"""Step-response specifications (stepinfo.py) against an independent mpmath reference.

The reference writes the unit step response ``y = x / x_ss`` in closed form in mpmath
(30 digits, the parameters read as typed), locates each crossing and extremum on a
grid and refines it with ``mpmath.findroot``; nothing of the package is used. The
definitions are python-control's ``step_info``; its grid values are checked to agree
with ours within their grid spacing.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest
from mpmath import mpf

from oscillation import Oscillator
from oscillation.stepinfo import StepInfo, step_info

DPS = 30
REL = 1e-10


def _unit_step(m, r, k):
    """``y(t) = x(t) / x_ss`` of ``m x'' + r x' + k x = u(t)`` from rest, in mpmath.

    Also the slowest decay rate (the smallest ``|Re|`` of the poles), 0 undamped.
    """
    m, r, k = (mpf(str(v)) for v in (m, r, k))
    a = r / (2 * m)
    d = r * r - 4 * m * k
    exp, cos, sin = mpmath.exp, mpmath.cos, mpmath.sin
    if d < 0:
        wd = mpmath.sqrt(-d) / (2 * m)
        return (lambda t: 1 - exp(-a * t) * (cos(wd * t) + a / wd * sin(wd * t))), a
    if d == 0:
        return (lambda t: 1 - exp(-a * t) * (1 + a * t)), a
    g = mpmath.sqrt(d) / (2 * m)
    s1, s2 = -a + g, -a - g
    return (lambda t: 1 - (s2 * exp(s1 * t) - s1 * exp(s2 * t)) / (s2 - s1)), -s1


def _refine(fn, lo, hi):
    return mpmath.findroot(fn, (mpf(lo), mpf(hi)), solver="anderson")


def _reference(m, r, k, amplitude=1, band=0.02, rise=(0.1, 0.9)):
    """The specifications from the mpmath closed form: grid, then findroot."""
    with mpmath.workdps(DPS):
        y, slow = _unit_step(m, r, k)
        x_ss = mpf(str(amplitude)) / mpf(str(k))
        # a grid fine enough to see every crossing and extremum, long enough to settle
        scale = 1 / mpmath.sqrt(mpf(str(k)) / mpf(str(m)))
        end = 40 * scale + (10 / slow if slow else 0)
        ts = mpmath.linspace(0, end, 3001)
        ys = [y(t) for t in ts]

        def first_at(level):
            i = next(j for j, v in enumerate(ys) if v >= level)
            return _refine(lambda t: y(t) - level, ts[i - 1], ts[i])

        lo, hi = (mpf(str(v)) for v in rise)
        t_lo, t_hi = first_at(lo), first_at(hi)
        out = [j for j, v in enumerate(ys) if abs(v - 1) >= band]
        i = out[-1]
        side = mpmath.sign(ys[i] - 1)
        t_settle = _refine(lambda t: side * (y(t) - 1) - band, ts[i], ts[i + 1])
        # extrema: where y' = 0 between grid points around the grid's max and min
        dy = lambda t: mpmath.diff(y, t)  # noqa: E731
        j = max(range(len(ys)), key=lambda n: ys[n])
        if ys[j] > 1 and j + 1 < len(ys):
            t_peak = _refine(dy, ts[j - 1], ts[j + 1])
            peak = y(t_peak)
        else:
            t_peak, peak = mpmath.inf, mpf(1)
        after = [n for n in range(len(ys)) if ts[n] >= t_hi]
        n_min = min(after, key=lambda n: ys[n])
        y_min = min(hi, y(_refine(dy, ts[n_min - 1], ts[n_min + 1]))) if n_min > after[0] else hi
        values = [y_min * x_ss, peak * x_ss, x_ss]
        return {
            "rise_time": float(t_hi - t_lo),
            "settling_time": float(t_settle),
            "settling_min": float(min(values)),
            "settling_max": float(max(values)),
            "overshoot": float(100 * (peak - 1)),
            "peak": float(abs(peak * x_ss)),
            "peak_time": float(t_peak),
            "steady_state_value": float(x_ss),
        }


SYSTEMS = [
    pytest.param((1, 0.4, 4), id="underdamped-issue"),  # zeta = 0.1
    pytest.param((2, 0.8, 50), id="underdamped-zeta-0.04"),
    pytest.param((1, 1.2, 1), id="underdamped-zeta-0.6"),
    pytest.param((1, 1.99, 1), id="underdamped-near-critical"),
    pytest.param((1, 1.9999999, 1), id="underdamped-nearer-critical"),
    pytest.param((1, 2.0000001, 1), id="overdamped-near-critical"),
    pytest.param((1, 2, 1), id="critical"),
    pytest.param((2, 0.8, 0.08), id="critical-decimals"),
    pytest.param((1, 4, 1), id="overdamped"),
    pytest.param((0.5, 3, 2), id="overdamped-mild"),
]


@pytest.mark.slow
@pytest.mark.parametrize("params", SYSTEMS)
def test_against_mpmath(params):
    info = step_info(Oscillator(*params))
    expected = _reference(*params)
    for name, value in expected.items():
        got = getattr(info, name)
        if name == "overshoot" and value == 0:
            assert got == 0.0
        elif (
            math.isinf(value)
            and name == "peak_time"
            and params[1] ** 2 < 4 * params[0] * params[2]
        ):
            # underdamped, but the first peak (at pi / w_d) is past the grid: its overshoot
            # exp(-a pi / w_d) underflows to 0
            m, r, k = (mpf(str(v)) for v in params)
            with mpmath.workdps(DPS):
                assert got == pytest.approx(
                    float(2 * m * mpmath.pi / mpmath.sqrt(4 * m * k - r * r))
                )
            assert info.overshoot == 0.0
        elif math.isinf(value):
            assert got == value, name
        else:
            assert got == pytest.approx(value, rel=REL, abs=1e-300), name
    assert info.undershoot == 0.0


@pytest.mark.parametrize(
    ("params", "amplitude", "band", "rise"),
    [
        ((1, 0.4, 4), -3, 0.05, (0.05, 0.95)),
        ((1, 0.4, 4), Fraction(1, 2), 0.001, (0.2, 1)),
        ((1, 4, 1), 2.5, 0.1, (0.1, 0.5)),
        ((1, 1.2, 1), 1, 0.3, (0.1, 0.9)),  # a wide band: settles before the first peak?
    ],
)
def test_options_against_mpmath(params, amplitude, band, rise):
    info = step_info(Oscillator(*params), amplitude=amplitude, settling=band, rise=rise)
    expected = _reference(*params, amplitude=abs(amplitude), band=band, rise=rise)
    sign = 1 if amplitude > 0 else -1
    assert info.steady_state_value == pytest.approx(sign * expected["steady_state_value"])
    assert info.rise_time == pytest.approx(expected["rise_time"], rel=REL)
    assert info.settling_time == pytest.approx(expected["settling_time"], rel=REL)
    assert info.overshoot == pytest.approx(expected["overshoot"], rel=REL, abs=1e-300)
    assert info.peak == pytest.approx(expected["peak"], rel=REL)
    lo, hi = sorted(sign * expected[n] for n in ("settling_min", "settling_max"))
    assert (info.settling_min, info.settling_max) == pytest.approx((lo, hi), rel=REL)


def test_the_issue_example_is_exact_where_python_control_is_grid_limited():
    """m = 1, r = 0.4, k = 4: zeta = 0.1, w_d = sqrt(3.96).

    Textbook closed forms: overshoot 100 exp(-zeta pi / sqrt(1 - zeta^2)) = 72.92 %
    (python-control's default grid: 72.50 %), peak time pi / w_d = 1.579 (1.633).
    """
    info = Oscillator(1, 0.4, 4).step_info()
    with mpmath.workdps(DPS):
        zeta = mpf("0.1")
        overshoot = 100 * mpmath.exp(-zeta * mpmath.pi / mpmath.sqrt(1 - zeta**2))
        peak_time = mpmath.pi / mpmath.sqrt(mpf("3.96"))
    assert info.overshoot == pytest.approx(float(overshoot), rel=1e-13)
    assert info.peak_time == pytest.approx(float(peak_time), rel=1e-13)
    assert f"{info.overshoot:.2f} {info.peak_time:.3f}" == "72.92 1.579"
    assert info.steady_state_value == 0.25
    assert info.peak == pytest.approx(0.25 * (1 + float(overshoot) / 100), rel=1e-13)


@pytest.mark.slow
@pytest.mark.parametrize("params", [(1, 0.4, 4), (1, 2, 1), (1, 4, 1)])
def test_python_control_on_a_fine_grid_agrees_within_its_spacing(params):
    import control

    system = Oscillator(*params)
    info = system.step_info()
    end = 60.0
    t = np.linspace(0, end, 60001)
    theirs = control.step_info(system.to_control(), T=t)
    dt = t[1]
    assert theirs["RiseTime"] == pytest.approx(info.rise_time, abs=2 * dt)
    assert theirs["SettlingTime"] == pytest.approx(info.settling_time, abs=2 * dt)
    assert theirs["Overshoot"] == pytest.approx(info.overshoot, abs=1e-3)
    assert theirs["SteadyStateValue"] == pytest.approx(info.steady_state_value, rel=1e-15)
    if math.isfinite(info.peak_time):
        assert theirs["PeakTime"] == pytest.approx(info.peak_time, abs=dt)


def test_undamped_never_settles():
    """1 - cos(w0 t): rise between acos(1 - level)/w0, peak 2 x_ss at pi/w0, trough 0."""
    info = Oscillator(1, 0, 4).step_info()
    assert info.settling_time == math.inf
    assert info.rise_time == pytest.approx((math.acos(0.1) - math.acos(0.9)) / 2, rel=1e-13)
    assert info.peak_time == pytest.approx(math.pi / 2, rel=1e-15)
    assert (info.peak, info.overshoot, info.steady_state_value) == (0.5, 100.0, 0.25)
    assert (info.settling_min, info.settling_max) == (0.0, 0.5)


def test_monotone_responses_have_no_peak_time():
    info = Oscillator(1, 4, 1).step_info(rise=(0.1, 1))
    assert (info.peak_time, info.peak, info.overshoot) == (math.inf, 1.0, 0.0)
    assert info.rise_time == math.inf  # x_ss itself is never reached


def test_step_info_is_a_frozen_dataclass():
    info = Oscillator(1, 2, 1).step_info()
    assert isinstance(info, StepInfo)
    with pytest.raises(AttributeError):
        info.overshoot = 1.0


@pytest.mark.parametrize(
    ("kwargs", "error", "words"),
    [
        ({"amplitude": 0}, ValueError, "amplitude must be nonzero, got 0"),
        ({"amplitude": "1"}, TypeError, "amplitude must be a real number"),
        ({"settling": 0}, ValueError, "settling must be positive, got 0"),
        ({"settling": 1.5}, ValueError, "settling must be below 1"),
        ({"rise": (0.9, 0.1)}, ValueError, "rise must satisfy 0 < rise[0] < rise[1] <= 1"),
        ({"rise": 0.5}, TypeError, "rise must be a pair"),
    ],
)
def test_bad_options_name_the_parameter(kwargs, error, words):
    with pytest.raises(error) as info:
        Oscillator(1, 0.4, 4).step_info(**kwargs)
    assert str(info.value).startswith(words)


def test_system_is_checked():
    with pytest.raises(TypeError, match="system must be an Oscillator"):
        step_info((1, 2, 3))


# -- settling_time: the last exit from a band, against mpmath ---------------------------------
def _free(m, r, k, x0, v0):
    """The free motion in mpmath, the textbook closed form of each damping case."""
    m, r, k, x0, v0 = (mpf(str(v)) for v in (m, r, k, x0, v0))
    a, d = r / (2 * m), r * r - 4 * m * k
    e = mpmath.exp
    if d < 0:
        wd = mpmath.sqrt(-d) / (2 * m)
        return lambda t: (
            e(-a * t) * (x0 * mpmath.cos(wd * t) + (v0 + a * x0) / wd * mpmath.sin(wd * t))
        )
    if d == 0:
        return lambda t: e(-a * t) * (x0 + (v0 + a * x0) * t)
    g = mpmath.sqrt(d) / (2 * m)
    s1, s2 = -a + g, -a - g
    c1 = (v0 - s2 * x0) / (s1 - s2)
    return lambda t: c1 * e(s1 * t) + (x0 - c1) * e(s2 * t)


def _last_exit_reference(x, band, end, points=2001):
    """The last grid time with ``|x| >= band`` on ``[0, end]``, refined by findroot
    (one band, or a list of them on the one grid)."""
    bands = band if isinstance(band, list) else [band]
    with mpmath.workdps(DPS):
        ts = mpmath.linspace(0, end, points)
        xs = [x(t) for t in ts]
        found = []
        for b in bands:
            out = [i for i, v in enumerate(xs) if abs(v) >= b]
            if not out:
                found.append(0.0)
                continue
            i = out[-1]
            assert i + 1 < len(ts), "the grid does not reach the settled state"
            side, level = mpmath.sign(xs[i]), mpf(str(b))
            # scaled by the band: findroot's tolerance is absolute
            fn = lambda t, s=side, c=level: s * x(t) / c - 1  # noqa: E731
            found.append(float(_refine(fn, ts[i], ts[i + 1])))
    return found if isinstance(band, list) else found[0]


SETTLE_CASES = [
    # (m, r, k), x0, v0, band, grid end
    ((1, 0.4, 4), 1, 0, 0.02, 30),
    ((1, 0.4, 4), 0.3, -2, 0.001, 50),
    ((2, 0.1, 5), -1, 0.5, 0.05, 150),
    ((1, 3, 1), 1, 0, 0.02, 20),  # overdamped, monotone: one crossing
    ((1, 3, 1), 1, -5, 0.02, 20),  # overdamped through 0: out again, a second crossing
    ((1, 2, 1), 1, 0, 0.02, 20),  # critical, monotone
    ((1, 2, 1), 2, -6, 0.01, 30),  # critical through 0
]


@pytest.mark.parametrize(("params", "x0", "v0", "band", "end"), SETTLE_CASES)
def test_settling_time_of_free_motion_is_mpmaths(params, x0, v0, band, end):
    from oscillation.stepinfo import settling_time

    want = _last_exit_reference(_free(*params, x0, v0), band, end)
    got = settling_time(Oscillator(*params), band, x0=x0, v0=v0)
    assert got == pytest.approx(want, rel=1e-13), (params, x0, v0)
    assert Oscillator(*params).settling_time(band, x0=x0, v0=v0) == got


def test_settling_time_of_light_damping_and_tiny_bands():
    """Thousands of periods and a band of 1e-200: the envelope skips to the last ones."""
    from oscillation.stepinfo import settling_time

    for params, x0, band in [((1, 0.4, 4), 1, 1e-200), ((1, 1e-3, 1), 1, 1e-3)]:
        x = _free(*params, x0, 0)
        got = settling_time(Oscillator(*params), band, x0=x0)
        a = mpf(str(params[1])) / 2
        guess = mpmath.log(1 / mpf(str(band))) / a  # the envelope's time: the answer near it
        # the reference: the last extremum outside the band, by a grid on the last periods
        want = _last_exit_reference(
            lambda t, x=x, g=guess: x(t + g - 8), band, 16, points=801
        ) + float(guess - 8)
        assert got == pytest.approx(want, rel=1e-13), params


def test_settling_time_undamped_and_already_settled():
    from oscillation.stepinfo import settling_time

    assert settling_time(Oscillator(1, 0, 4), 0.5, x0=1) == math.inf
    assert settling_time(Oscillator(1, 0, 4), 1.0, x0=1) == math.inf  # reaches 1 each period
    assert settling_time(Oscillator(1, 0, 4), 1.5, x0=1) == 0.0
    assert settling_time(Oscillator(1, 0.4, 4), 2.0, x0=1) == 0.0
    assert settling_time(Oscillator(1, 0.4, 4), 1e-9) == 0.0  # at rest


@pytest.mark.parametrize("params", [(1, 0.4, 4), (1, 2, 1), (1, 4, 1), (2, 0.3, 5)])
def test_settling_time_of_steps_is_mpmaths(params):
    """``Step(2) - Step(1, at=3)`` from ``x0 = 0.5``: the piecewise closed form in mpmath."""
    import oscillation as osc
    from oscillation.stepinfo import settling_time

    k = params[2]
    y, _ = _unit_step(*params)  # x / x_ss of a unit step from rest
    free = _free(*params, 0.5, 0)
    kk = mpf(str(k))
    final = mpf(1) / kk

    def error(t):  # x(t) - x_final
        out = free(t) + 2 * y(t) / kk
        if t > 3:
            out -= y(t - 3) / kk
        return out - final

    force = osc.Step(2) - osc.Step(1, at=3)
    bands = [0.002, 0.05, 0.5]
    for band, want in zip(bands, _last_exit_reference(error, bands, 80), strict=True):
        got = settling_time(Oscillator(*params), band, x0=0.5, force=force)
        assert got == pytest.approx(want, rel=1e-12, abs=1e-14), (params, band)
    # a unit step from rest: step_info's settling time (band 2 % of x_ss)
    info = step_info(Oscillator(*params))
    assert settling_time(Oscillator(*params), 0.02 / k, force=osc.Step(1)) == pytest.approx(
        info.settling_time, rel=1e-14
    )


def test_settling_time_refuses_bad_input():
    import oscillation as osc
    from oscillation.stepinfo import settling_time

    system = Oscillator(1, 0.4, 4)
    with pytest.raises(ValueError, match="band must be positive, got 0"):
        settling_time(system, 0, x0=1)
    with pytest.raises(ValueError, match=r"force must be None, a Step or a sum of Steps"):
        settling_time(system, 0.1, force=osc.Harmonic(1, 2))
    with pytest.raises(ValueError, match=r"force must be None, a Step or a sum of Steps"):
        settling_time(system, 0.1, force=osc.Step(1) + osc.Impulse(at=1))
    with pytest.raises(TypeError, match="force must be None, a Step or a sum of Steps"):
        settling_time(system, 0.1, force=lambda t: 1.0)
    with pytest.raises(TypeError, match="system must be"):
        settling_time("system", 0.1)
    with pytest.raises(TypeError, match="x0 must be a real number"):
        settling_time(system, 0.1, x0="1")
