"""Static plots: the curves drawn are the paper's formulas, labelled and greyscale-safe."""

from __future__ import annotations

import inspect
import math
from fractions import Fraction

import matplotlib.pyplot as plt
import matplotlib.text
import numpy as np
import pytest
from _plot_helpers import curves

import oscillation as osc
from oscillation import plots
from oscillation.figures import PAPER_R


def overdamped(r, t, x0=2.0):
    # x0 (s1 e^{s2 t} - s2 e^{s1 t}) / (s1 - s2) for m = k = 1, released at rest.
    g = math.sqrt(r * r - 4)
    s1, s2 = (-r + g) / 2, (-r - g) / 2
    return x0 * (s1 * np.exp(s2 * t) - s2 * np.exp(s1 * t)) / (s1 - s2)


def underdamped(r, t, x0=2.0):
    a, w = r / 2, math.sqrt(1 - r * r / 4)
    return x0 * np.exp(-a * t) * (np.cos(w * t) + a / w * np.sin(w * t))


def test_displacement_curves_are_the_closed_forms():
    ax = plots.plot_displacement([osc.Oscillator(1, r, 1) for r in (4, 7, 10)], x0=2)
    lines = curves(ax)
    assert [line.get_label() for line in lines] == ["r = 4", "r = 7", "r = 10"]
    for r, line in zip((4, 7, 10), lines, strict=True):
        t, x = line.get_data()
        assert t[0] == 0.0
        assert t[-1] == 20.0
        assert np.allclose(x, overdamped(r, t), atol=1e-12)
    assert ax.get_xlabel() == "t (s)"
    assert ax.get_legend() is not None


def test_fractions_are_labelled_as_fractions():
    systems = [osc.Oscillator(1, Fraction(1, 2), 1), osc.Oscillator(1, Fraction(1, 5), 1)]
    ax = plots.plot_displacement(systems, x0=2, label_at=6.5)
    assert [line.get_label() for line in curves(ax)] == ["r = 1/2", "r = 1/5"]
    for r, line in zip((0.5, 0.2), curves(ax), strict=True):
        t, x = line.get_data()
        assert np.allclose(x, underdamped(r, t), atol=1e-12)
    assert {text.get_text() for text in ax.texts} == {"r = 1/2", "r = 1/5"}


def test_plot_uses_the_given_axes_and_opens_no_other_figure():
    fig, ax = plt.subplots()
    assert plots.plot_amplitude(PAPER_R, ax=ax) is ax
    assert plots.plot_phase(PAPER_R, ax=ax) is ax
    assert plt.get_fignums() == [fig.number]


def test_comparison_names_the_damping_cases():
    ax = plots.plot_comparison((7, 2, Fraction(1, 2), Fraction(1, 5)))
    assert [line.get_label() for line in curves(ax)] == [
        "r = 7 (overdamped)",
        "r = 2 (critically damped)",
        "r = 1/2 (underdamped)",
        "r = 1/5 (underdamped)",
    ]
    t, x = curves(ax)[1].get_data()
    assert np.allclose(x, 2 * (1 + t) * np.exp(-t), atol=1e-12)


@pytest.mark.parametrize(
    "make",
    [
        lambda: plots.plot_amplitude(PAPER_R),
        lambda: plots.plot_phase(PAPER_R),
        lambda: plots.plot_comparison(),
        lambda: plots.plot_displacement([osc.Oscillator(1, r, 1) for r in (4, 7, 10)], x0=2),
    ],
)
def test_curves_differ_by_line_style_not_only_colour(make):
    lines = curves(make())
    dashes = [(line.get_linestyle(), str(line._dash_pattern)) for line in lines]
    assert len(set(dashes)) == len(lines)
    assert len({line.get_color() for line in lines}) == len(lines)


def test_amplitude_is_the_papers_formula():
    rs = (0.1, 0.25, 0.5, 0.75, 1, 1.41)
    ax = plots.plot_amplitude(rs, m=1, k=4, amplitude=2)
    assert [line.get_label() for line in curves(ax)] == [f"r = {r:g}" for r in rs]
    for r, line in zip(rs, curves(ax), strict=True):
        w, a = line.get_data()
        assert np.allclose(a, 2 / np.sqrt(w**4 - 8 * w**2 + 16 + r**2 * w**2), rtol=1e-12)


def test_phase_is_the_papers_formula():
    rs = (0.1, 0.25, 0.5, 0.75, 1, 1.41)
    ax = plots.plot_phase(rs)
    for r, line in zip(rs, curves(ax), strict=True):
        w, phi = line.get_data()
        assert np.allclose(phi, np.arctan2(-r * w, 4 - w**2), atol=1e-12)
        assert np.all((phi <= 0) & (phi >= -math.pi))


def test_pulse_has_unit_area_and_the_papers_height():
    ax = plots.plot_pulse(osc.Pulse(width=3, at=math.pi), t=(0, 10))
    t, y = curves(ax)[0].get_data()
    area = sum((t[i + 1] - t[i]) * y[i] for i in range(len(t) - 1) if y[i] == y[i + 1])
    assert area == pytest.approx(1.0)
    assert max(y) == pytest.approx(1 / 3)
    assert t[2] == pytest.approx(math.pi)
    assert t[3] == pytest.approx(math.pi + 3)


def test_forced_response_and_steady_state():
    system, force = osc.Oscillator(1, 0.25, 4), osc.Harmonic(2, 2)
    ax = plots.plot_forced_response(system, force, steady=True)
    t, x = curves(ax)[0].get_data()
    # The paper's solution: 4 sin 2t - 4.007835463 e^{-t/8} sin(1.996089928 t).
    paper = 4 * np.sin(2 * t) - 4.007835463 * np.exp(-0.125 * t) * np.sin(1.996089928 * t)
    assert np.allclose(x, paper, atol=2e-8)
    _, xs = curves(ax)[1].get_data()
    assert np.allclose(xs, 4 * np.sin(2 * t), atol=1e-12)

    ax = plots.plot_steady_state(system, force, t=(30, 39))
    (t, f), (_, xs) = (line.get_data() for line in curves(ax)[:2])
    assert np.allclose(f, 2 * np.cos(2 * t))
    assert np.allclose(xs, 4 * np.cos(2 * t - math.pi / 2), atol=1e-12)
    assert any("φ = −1.57" in text.get_text() for text in ax.texts)


def test_energy_plot_stacks_the_energies():
    # the numbers themselves are tested in test_energy.py
    ax = plots.plot_energy(osc.Oscillator(1, 0.2, 1), x0=2)
    assert len(ax.collections) == 3
    _, total = ax.get_lines()[0].get_data()
    assert np.all(total == 2.0)  # k x0^2 / 2 and no work without a force
    with pytest.raises(ValueError, match="t must start at 0"):
        plots.plot_energy(osc.Oscillator(1, 0.2, 1), x0=2, t=(1.0, 5.0))


@pytest.mark.parametrize(
    "make",
    [
        lambda: plots.plot_forced_response((1, 2, 3), osc.Harmonic(1, 1)),
        lambda: plots.plot_steady_state((1, 2, 3), osc.Harmonic(1, 1)),
        lambda: plots.plot_energy((1, 2, 3)),
        lambda: plots.plot_pulse_error((1, 2, 3), 1.0, [0.1]),
    ],
)
def test_not_a_system_is_a_type_error(make):
    with pytest.raises(TypeError, match=r"system must be an Oscillator, got \(1, 2, 3\)"):
        make()
    assert plt.get_fignums() == []  # checked before any figure is opened


@pytest.mark.parametrize("bad", [(1, 2, 3), [], "r = 1", [osc.Oscillator(1, 1, 1), 3]])
def test_systems_must_be_oscillators(bad):
    for plot in (plots.plot_displacement, plots.plot_phase_portrait):
        with pytest.raises(TypeError, match="systems must be an Oscillator or a non-empty"):
            plot(bad)


def test_phase_axis_is_shared_by_plot_and_sweep():
    from oscillation.animation import phase_sweep

    ax = plots.plot_phase([0.5])
    sweep_ax = phase_sweep(osc.Oscillator(1, 0.5, 4), dpi=30).figure.axes[0]
    for a in (ax, sweep_ax):
        assert a.get_ylim() == pytest.approx((-1.02 * math.pi, 0.05))
        assert [t.get_text() for t in a.get_yticklabels()] == ["−π", "−3π/4", "−π/2", "−π/4", "0"]
        assert a.get_ylabel() == "φ = arg H(iω) (rad)"
    # 10 points from 1 to 3 miss w0 = 2: it is added, and the curve passes through -π/2 there
    w, phi = curves(plots.plot_phase([0.5], num=10))[0].get_data()
    assert len(w) == 11
    assert np.all(np.diff(w) > 0)
    assert phi[w == 2.0].tolist() == [pytest.approx(-math.pi / 2, abs=1e-15)]


def test_phase_portrait_is_a_circle_when_undamped():
    ax = plots.plot_phase_portrait(
        [osc.Oscillator(1, 0, 1), osc.Oscillator(1, 0.2, 1)], x0=2, t=(0, 20)
    )
    x, v = curves(ax)[0].get_data()
    assert np.allclose(x**2 + v**2, 4.0)
    x, v = curves(ax)[1].get_data()
    assert (x[-1] ** 2 + v[-1] ** 2) < 4 * math.exp(-0.2 * 20) * 1.3  # spirals inwards


def test_pulse_error_is_first_order_in_eps():
    system = osc.Oscillator(1, 3, 1)
    widths = np.logspace(-3, -1, 5)
    err = osc.convergence.pulse_errors(system, math.pi, widths, 5, num=20001)
    slope = np.polyfit(np.log(widths), np.log(err), 1)[0]
    assert slope == pytest.approx(1.0, abs=0.1)
    ax = plots.plot_pulse_error(system, math.pi, widths, 5)
    assert ax.get_xscale() == "log"
    assert ax.get_yscale() == "log"


# -- Bode plots, amplitude and phase of Oscillators, log axes ---------------------------------
@pytest.mark.parametrize(("m", "r", "k"), [(1, 0.2, 1), (2, 0.8, 50), (1, 101, 100), (1, 2, 1)])
def test_bode_data_agree_with_python_control(m, r, k):
    import control

    mag_ax, phase_ax = plots.plot_bode(osc.Oscillator(m, r, k))
    w, db = curves(mag_ax)[0].get_data()
    resp = control.frequency_response(control.tf([1], [m, r, k]), w)
    mag, phase = np.squeeze(resp.magnitude), np.squeeze(resp.phase)
    np.testing.assert_allclose(10 ** (db / 20), mag, rtol=1e-12)
    np.testing.assert_allclose(np.radians(curves(phase_ax)[0].get_ydata()), phase, rtol=1e-12)
    assert mag_ax.get_xscale() == phase_ax.get_xscale() == "log"
    assert mag_ax.get_ylabel() == "magnitude (dB)"
    assert phase_ax.get_ylabel() == "phase (deg)"


def test_bode_range_from_the_poles():
    # A decade below the slowest pole to a decade above the fastest, whole decades.
    assert plots.bode_range(osc.Oscillator(1, 0.2, 4)) == (0.1, 100.0)  # |s| = 2
    assert plots.bode_range(osc.Oscillator(1, 1001, 1000)) == (0.1, 10000.0)  # s = -1, -1000
    w, _ = curves(plots.plot_bode(osc.Oscillator(1, 0.2, 4))[0])[0].get_data()
    assert w[0] == pytest.approx(0.1)
    assert w[-1] == pytest.approx(100.0)
    assert 2.0 in w  # the natural frequency is on the grid: the peak is not missed


def test_bode_options_hz_linear_magnitude_radians_and_given_axes():
    _fig, axes = plt.subplots(2, 1)
    system = osc.Oscillator(1, 0.5, 4)
    out = plots.plot_bode(
        [system, osc.Oscillator(1, 2, 4)], omega=(0.1, 10), dB=False, Hz=True, deg=False, ax=axes
    )
    assert tuple(out) == tuple(axes)
    f, mag = curves(axes[0])[0].get_data()
    w = 2 * np.pi * f
    np.testing.assert_allclose(mag, 1 / np.abs(4 - w**2 + 0.5j * w), rtol=1e-12)
    assert axes[0].get_yscale() == "log"
    assert axes[1].get_xlabel() == "frequency (Hz)"
    assert f[0] == pytest.approx(0.1 / (2 * np.pi))
    _, phase = curves(axes[1])[0].get_data()
    assert phase.min() >= -np.pi
    assert phase.max() <= 0
    assert [t.get_text() for t in axes[0].get_legend().get_texts()] == ["r = 0.5", "r = 2"]
    with pytest.raises(TypeError, match="ax must be a pair"):
        plots.plot_bode(system, ax=axes[0])
    with pytest.raises(TypeError, match="systems"):
        plots.plot_bode((1, 2, 3))


def test_amplitude_and_phase_take_oscillators():
    systems = [osc.Oscillator(1, 0.5, 4), osc.Oscillator(2, 1, 2)]
    ax = plots.plot_amplitude(systems, amplitude=1, omega=(0.1, 5))
    for (m, r, k), line in zip([(1, 0.5, 4), (2, 1, 2)], curves(ax), strict=True):
        w, a = line.get_data()
        np.testing.assert_allclose(a, 1 / np.abs(k - m * w**2 + 1j * r * w), rtol=1e-12)
    assert [line.get_label() for line in curves(ax)] == [
        "m = 1, r = 0.5, k = 4",
        "m = 2, r = 1, k = 2",
    ]
    w, phi = curves(plots.plot_phase(osc.Oscillator(1, 0.5, 4)))[0].get_data()
    np.testing.assert_allclose(phi, np.angle(1 / (4 - w**2 + 0.5j * w)), atol=1e-12)
    with pytest.raises(TypeError, match="m and k go with damping constants"):
        plots.plot_amplitude(systems, m=1)
    with pytest.raises(TypeError, match="systems"):
        plots.plot_phase("abc")


def test_amplitude_and_phase_on_a_log_axis():
    _, ax = plt.subplots()
    ax.set_xscale("log")
    system = osc.Oscillator(1, 0.1, 4)
    w, a = curves(plots.plot_amplitude(system, ax=ax))[0].get_data()
    assert w[0] == pytest.approx(0.1)
    assert w[-1] == pytest.approx(100.0)
    assert np.all(np.diff(np.log(w)) < 0.1)  # evenly spread on the log axis
    assert 2.0 in w
    assert a.max() == pytest.approx(system.peak_amplitude(2), rel=1e-3)
    _, ax = plt.subplots()
    ax.set_xscale("log")
    w, phi = curves(plots.plot_phase([0.5, 1.0], omega=(0.5, 8), ax=ax))[0].get_data()
    assert w[0] == 0.5
    assert phi[w == 2.0] == pytest.approx(-np.pi / 2)
    with pytest.raises(ValueError, match="omega must be positive on a log axis"):
        plots.plot_phase([0.5], omega=(0, 3), ax=ax)


def test_undamped_amplitude_is_not_drawn_at_resonance():
    w, a = curves(plots.plot_amplitude(osc.Oscillator(1, 0, 4), omega=(1, 3)))[0].get_data()
    assert np.isnan(a[w == 2.0]).all()
    assert np.isfinite(a[w != 2.0]).all()


# -- text follows rcParams["font.size"] and is never clipped ----------------------------------
def _outside(fig):
    """How far (pixels) what the figure draws reaches out of it, at each side."""
    fig.canvas.draw()
    tight, box = fig.get_tightbbox().transformed(fig.dpi_scale_trans), fig.bbox
    return [box.x0 - tight.x0, box.y0 - tight.y0, tight.x1 - box.x1, tight.y1 - box.y1]


SLIDE_PLOTS = {
    "displacement": lambda: plots.plot_displacement(
        [osc.Oscillator(1, r, 1) for r in (0.5, 2)], x0=2, label_at=3
    ),
    "comparison": lambda: plots.plot_comparison(),
    "pulse": lambda: plots.plot_pulse(osc.Pulse(1, width=3, at=math.pi)),
    "forced": lambda: plots.plot_forced_response(
        osc.Oscillator(1, 0.25, 4), osc.Harmonic(2, 2), steady=True
    ),
    "steady": lambda: plots.plot_steady_state(osc.Oscillator(1, 0.25, 4), osc.Harmonic(2, 2)),
    "amplitude": lambda: plots.plot_amplitude(PAPER_R),
    "phase": lambda: plots.plot_phase(PAPER_R),
    "energy": lambda: plots.plot_energy(osc.Oscillator(1, 0.2, 1), x0=2),
    "portrait": lambda: plots.plot_phase_portrait(osc.Oscillator(1, 0.2, 1), x0=2),
    "pulse_error": lambda: plots.plot_pulse_error(osc.Oscillator(1, 3, 1), 1.0, [0.1, 1.0]),
    "bode": lambda: plots.plot_bode([osc.Oscillator(1, 0.2, 1), osc.Oscillator(1, 3, 1)])[0],
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(SLIDE_PLOTS))
def test_text_follows_font_size_and_is_not_clipped(name, tmp_path):
    import matplotlib as mpl

    with mpl.rc_context({"font.size": 16}):
        ax = SLIDE_PLOTS[name]()
        fig = ax.figure
        fig.savefig(tmp_path / "slide.png")
        assert max(_outside(fig)) <= 0.5
        assert ax.xaxis.label.get_fontsize() == 16
        legend = ax.get_legend()
        if legend is not None:
            assert legend.get_texts()[0].get_fontsize() >= 0.8 * 16


# -- one vocabulary: the system(s) first, then the same keyword-only names everywhere --------
def _public_functions():
    from oscillation import animation

    for package in (plots, animation):
        for name in package.__all__:
            obj = getattr(package, name)
            if inspect.isfunction(obj) and obj.__module__.startswith(package.__name__ + "."):
                yield obj


def test_plotting_options_are_keyword_only_with_the_same_names():
    shared = {"x0", "v0", "force", "t", "ax"}
    seen = set()
    for func in _public_functions():
        params = inspect.signature(func).parameters
        for name in shared & set(params):
            seen.add(name)
            required = params[name].default is inspect.Parameter.empty
            kind = params[name].kind
            # a required force (the forced response, the steady state) may come second
            assert kind is inspect.Parameter.KEYWORD_ONLY or required, (func.__name__, name)
        assert not {"x_0", "v_0", "f", "times", "axes"} & set(params), func.__name__
        assert "omega_range" not in params, func.__name__  # the sweeps' old name: omega only
    assert seen == shared


@pytest.mark.parametrize(
    "call",
    [
        lambda: plots.plot_pulse((1, 2)),
        lambda: plots.plot_displacement((1, 2, 3)),
        lambda: plots.plot_phase_portrait((1, 2, 3)),
        lambda: plots.plot_bode([osc.Oscillator(1, 1, 1), (1, 2, 3)]),
        lambda: plots.plot_amplitude([]),
    ],
)
def test_bad_systems_are_type_errors(call):
    with pytest.raises(TypeError, match=r"systems|pulse"):
        call()


@pytest.mark.parametrize(
    "force",
    [
        osc.Harmonic(2, 2),
        osc.Harmonic(2, 2, kind="sin"),
        osc.Harmonic(2, 1.5, phase=math.pi / 3),
        osc.Harmonic(2, 1.5, kind="sin", phase=-0.4),
    ],
)
def test_steady_state_lag_runs_from_a_crest_of_the_input_to_one_of_the_response(force):
    """The arrow starts where f(t) = F0 and ends where x_ss(t) = A (both crests, by the
    definitions of the force and of the steady state), whatever the kind and phase."""
    system = osc.Oscillator(1, 0.25, 4)
    ax = plots.plot_steady_state(system, force, t=(0, 20))
    (arrow,) = [a for a in ax.texts if isinstance(a, matplotlib.text.Annotation)]
    start, end = arrow.xyann[0], arrow.xy[0]
    ss = system.steady_state(force)
    assert float(force(start)) == pytest.approx(float(force.amplitude), rel=1e-12)
    assert float(ss(end)) == pytest.approx(ss.amplitude, rel=1e-12)
    assert 0 <= end - start < 2 * math.pi / float(force.omega)
