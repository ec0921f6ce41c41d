"""Identification of w0 and zeta from a record, against records made independently.

The records are integrated by scipy's ``solve_ivp`` (DOP853, rtol 1e-13) from the
equation ``x'' + 2 zeta w0 x' + w0^2 x = 0``, not by the package; the expected values
are the parameters the records were made with and the textbook relations
``delta = 2 pi zeta / sqrt(1 - zeta^2)``, ``w_d = w0 sqrt(1 - zeta^2)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from oscillation import Oscillator
from oscillation.identify import decrement_estimate, find_peaks, fit_free_response

CASES = [
    (3.0, 0.05, 1.0, 0.0),
    (2.0, 0.1, 0.5, 1.0),
    (10.0, 0.01, -0.2, 3.0),
    (1.0, 0.3, 1.0, 0.0),
]


def record(w0, zeta, x0, v0, t):
    """The free motion by numerical integration (independent of the package)."""

    def rhs(_, y):
        return [y[1], -2 * zeta * w0 * y[1] - w0 * w0 * y[0]]

    sol = solve_ivp(rhs, (0, t[-1]), [x0, v0], t_eval=t, method="DOP853", rtol=1e-13, atol=1e-15)
    return sol.y[0]


@pytest.mark.parametrize(("w0", "zeta", "x0", "v0"), CASES)
def test_decrement_from_an_exact_record(w0, zeta, x0, v0):
    """Peaks one damped period apart shrinking by exp(delta): with 400 samples per period,
    to 1e-6 from the parabola through 5 samples at each peak, to 3e-4 from the default
    (wider, for noise) window."""
    wd = w0 * math.sqrt(1 - zeta**2)
    periods = min(12, 2.5 / zeta / (2 * math.pi))  # until the peaks are about 8 % of the first
    t = np.linspace(0, max(periods, 3) * 2 * math.pi / wd, int(400 * max(periods, 3)))
    x = record(w0, zeta, x0, v0, t)
    for window, rel in ((2, 1e-6), (None, 3e-4)):
        est = decrement_estimate(t, x, window=window)
        assert est.peaks.values.size >= 2
        assert np.allclose(np.diff(est.peaks.times), 2 * math.pi / wd, rtol=rel)
        delta = 2 * math.pi * zeta / math.sqrt(1 - zeta**2)
        assert est.log_decrement == pytest.approx(delta, rel=rel)
        assert est.damping_ratio == pytest.approx(zeta, rel=rel)
        assert est.damped_frequency == pytest.approx(wd, rel=rel)
        assert est.natural_frequency == pytest.approx(w0, rel=rel)


@pytest.mark.parametrize(("w0", "zeta", "x0", "v0"), CASES)
def test_fit_recovers_an_exact_record(w0, zeta, x0, v0):
    t = np.linspace(0, 8 * 2 * math.pi / w0, 1601)
    fit = fit_free_response(t, record(w0, zeta, x0, v0, t))
    assert fit.natural_frequency == pytest.approx(w0, rel=1e-9)
    assert fit.damping_ratio == pytest.approx(zeta, rel=1e-8)
    assert fit.x0 == pytest.approx(x0, abs=1e-9)
    assert fit.v0 == pytest.approx(v0, abs=1e-8 * w0)
    assert fit.residual < 1e-10
    system = fit.oscillator(m=2.0)
    assert system.floats[2] == pytest.approx(2.0 * w0**2, rel=1e-8)  # k = m w0^2


@pytest.mark.parametrize("seed", range(12))
def test_noisy_records_within_the_stated_errors(seed):
    """Seeded white noise of 1 % of x0 on w0 = 3, zeta = 0.05: both estimates lie within
    5 standard errors of the truth, the fit's errors are the smaller, and its residual
    is the noise level (within 10 %)."""
    w0, zeta, sigma = 3.0, 0.05, 0.01
    t = np.linspace(0, 20, 1001)
    rng = np.random.default_rng(seed)
    x = record(w0, zeta, 1.0, 0.0, t) + sigma * rng.standard_normal(t.size)
    est = decrement_estimate(t, x)
    fit = fit_free_response(t, x)
    assert abs(est.damping_ratio - zeta) < 5 * est.stderr["damping_ratio"]
    assert abs(est.natural_frequency - w0) < 5 * est.stderr["natural_frequency"]
    assert abs(fit.damping_ratio - zeta) < 5 * fit.stderr["damping_ratio"]
    assert abs(fit.natural_frequency - w0) < 5 * fit.stderr["natural_frequency"]
    assert abs(fit.x0 - 1.0) < 5 * fit.stderr["x0"]
    assert fit.stderr["damping_ratio"] < 0.003
    assert fit.stderr["natural_frequency"] < 0.003
    assert fit.stderr["natural_frequency"] < est.stderr["natural_frequency"]
    assert fit.residual == pytest.approx(sigma, rel=0.1)


@pytest.mark.slow
def test_noisy_fit_errors_are_honest():
    """Over 40 seeds, the fit's zeta falls within 2 standard errors about 95 % of the time
    (at least 32 of 40: a binomial tail below 1e-3 if the errors are right)."""
    t = np.linspace(0, 20, 801)
    clean = record(3.0, 0.05, 1.0, 0.0, t)
    inside = 0
    for seed in range(40):
        x = clean + 0.02 * np.random.default_rng(100 + seed).standard_normal(t.size)
        fit = fit_free_response(t, x)
        inside += abs(fit.damping_ratio - 0.05) < 2 * fit.stderr["damping_ratio"]
    assert inside >= 32


def test_peaks_of_a_cosine_between_the_samples():
    """cos(2t) sampled off its peaks: the maxima at n pi, value 1 (closed form)."""
    t = np.linspace(0.013, 13, 777)
    p = find_peaks(t, np.cos(2 * t), window=1)
    assert np.allclose(p.times, np.pi * np.arange(1, 5), atol=1e-5)
    assert np.allclose(p.values, 1.0, atol=1e-8)


def test_guess_is_used():
    t = np.linspace(0, 10, 501)
    x = record(2.0, 0.1, 1.0, 0.0, t)
    fit = fit_free_response(t, x, guess=(1.9, 0.2))
    assert fit.natural_frequency == pytest.approx(2.0, rel=1e-9)


def test_bad_records_are_refused():
    t = np.linspace(0, 10, 101)
    x = np.cos(t)
    with pytest.raises(ValueError, match="t must be strictly increasing"):
        find_peaks(t[::-1], x)
    with pytest.raises(ValueError, match=r"x must have the shape of t \(101,\), got \(100,\)"):
        find_peaks(t, x[:-1])
    with pytest.raises(ValueError, match="t must be a 1-D array of at least 5 times"):
        find_peaks(t[:3], x[:3])
    with pytest.raises(ValueError, match="x must be finite, got nan"):
        find_peaks(t, np.where(t > 5, np.nan, x))
    with pytest.raises(TypeError, match="x must be"):
        find_peaks(t, "cos")
    with pytest.raises(ValueError, match="window must be an integer >= 1, got 0"):
        find_peaks(t, x, window=0)
    with pytest.raises(ValueError, match="prominence must be non-negative"):
        find_peaks(t, x, prominence=-1)


def test_overdamped_record_has_no_decrement():
    t = np.linspace(0, 10, 201)
    x = Oscillator(1, 3, 1).response(t, x0=1.0)
    with pytest.raises(
        ValueError, match=r"x has 0 positive peak\(s\); the decrement needs at least 2"
    ):
        decrement_estimate(t, x)


def test_bad_guesses_are_refused():
    t = np.linspace(0, 10, 101)
    x = np.exp(-0.1 * t) * np.cos(2 * t)
    with pytest.raises(ValueError, match=r"guess\[1\] \(zeta\) must be below 1, got 1.5"):
        fit_free_response(t, x, guess=(2.0, 1.5))
    with pytest.raises(ValueError, match=r"guess\[0\] must be positive"):
        fit_free_response(t, x, guess=(-2.0, 0.1))
    with pytest.raises(TypeError, match="guess must be a pair"):
        fit_free_response(t, x, guess=2.0)


def test_every_peak_of_a_coarse_exact_record():
    """14 samples per period and no noise: every one of the 19 maxima of the closed form
    (at t_n = (n pi - phi) / w_d, one per damped period) is found, not only the tall ones."""
    w0, zeta = 3.0, 0.05
    t = np.linspace(0, 41, 205)
    x = record(w0, zeta, 10.0, 0.0, t)
    wd = w0 * math.sqrt(1 - zeta**2)
    expected = np.arange(1, 41 * wd / (2 * math.pi))  # maxima of x0 e^{-at}(...) at n T_d
    p = find_peaks(t, x)
    assert p.times.size == expected.size == 19
    assert np.allclose(p.times, expected * 2 * math.pi / wd, atol=0.05)


# -- the damping ratio from a decrement or two peaks ----------------------------------------
def test_damping_ratio_from_decrement_inverts_the_textbook_decrement():
    """``delta = 2 pi zeta / sqrt(1 - zeta^2)`` at 40 digits (mpmath), inverted."""
    import mpmath

    from oscillation.identify import damping_ratio_from_decrement

    mpmath.mp.dps = 40
    for zeta in ("0.1", "0.001", "0.5", "0.99"):
        z = mpmath.mpf(zeta)
        delta = float(2 * mpmath.pi * z / mpmath.sqrt(1 - z * z))
        want = float(z)
        assert damping_ratio_from_decrement(delta) == pytest.approx(want, rel=4e-16), zeta
    assert damping_ratio_from_decrement(0) == 0.0
    for params in [(1, 0.4, 4), (2, 0.3, 5), (1, 1.9, 1)]:  # the model's own decrement
        system = Oscillator(*params)
        got = damping_ratio_from_decrement(system.log_decrement)
        assert got == pytest.approx(system.damping_ratio, rel=1e-14), params


def test_damping_ratio_from_peaks_of_an_integrated_record():
    """Two maxima of a solve_ivp record, one and three damped periods apart."""
    from oscillation.identify import damping_ratio_from_peaks

    w0, zeta = 2.0, 0.1
    wd = w0 * math.sqrt(1 - zeta**2)
    td = 2 * math.pi / wd
    t = np.array([0.0, td, 3 * td])
    x = record(w0, zeta, 1.0, -zeta * w0, t)  # maxima at n T_d: x = e^{-a t} cos(wd t)
    assert damping_ratio_from_peaks(x[0], x[1]) == pytest.approx(zeta, rel=1e-11)
    assert damping_ratio_from_peaks(x[0], x[2], periods=3) == pytest.approx(zeta, rel=1e-11)
    # close peaks keep their digits: delta = 1e-12 exactly from x1 = 1 + 1e-12
    assert damping_ratio_from_peaks(1 + 2**-40, 1.0) == pytest.approx(
        math.log1p(2**-40) / (2 * math.pi), rel=1e-15
    )
    assert damping_ratio_from_peaks(1.0, 1.0) == 0.0


def test_damping_ratio_helpers_refuse_bad_input():
    from oscillation.identify import damping_ratio_from_decrement, damping_ratio_from_peaks

    with pytest.raises(ValueError, match=r"delta must be non-negative, got -0\.1"):
        damping_ratio_from_decrement(-0.1)
    with pytest.raises(TypeError, match="delta must be a real number"):
        damping_ratio_from_decrement("0.1")
    with pytest.raises(ValueError, match="delta must be finite"):
        damping_ratio_from_decrement(math.inf)
    with pytest.raises(ValueError, match="x1 must be positive, got 0"):
        damping_ratio_from_peaks(0, 1)
    with pytest.raises(ValueError, match="x2 must be positive, got -1"):
        damping_ratio_from_peaks(1, -1)
    with pytest.raises(ValueError, match=r"x2 must not exceed x1 \(a growing record\)"):
        damping_ratio_from_peaks(1, 2)
    with pytest.raises(TypeError, match=r"periods must be a positive integer, got 1\.5"):
        damping_ratio_from_peaks(2, 1, periods=1.5)
    with pytest.raises(ValueError, match="periods must be a positive integer, got 0"):
        damping_ratio_from_peaks(2, 1, periods=0)


# -- the peak finder: scipy's peaks without scipy ---------------------------------------------
def _records():
    rng = np.random.default_rng(7)
    t = np.linspace(0, 30, 3001)
    decay = np.exp(-0.1 * t) * np.cos(2 * t)
    yield "decay", decay
    yield "noisy decay", decay + 0.01 * rng.standard_normal(t.size)
    yield "plateaus", np.round(4 * np.sin(t), 0)  # flat tops of many lengths
    yield "edges", np.cos(t[:700])  # maxima at both ends of the record
    yield "flat end", np.concatenate([np.sin(t[:500]), np.full(50, np.sin(t[499]))])
    yield "integers", rng.integers(0, 4, 400).astype(float)  # ties everywhere
    yield "constant", np.ones(50)
    yield "noise", rng.standard_normal(5000)


@pytest.mark.parametrize("prominence", [0.0, 0.005, 0.1, 1.0, 2.5])
def test_peak_indices_are_scipys(prominence):
    """The indices of ``scipy.signal.find_peaks(x, prominence=...)`` on every record."""
    from scipy.signal import find_peaks as scipy_peaks

    from oscillation.identify import _peak_indices

    for name, x in _records():
        want, _ = scipy_peaks(x, prominence=prominence if prominence > 0 else None)
        got = _peak_indices(x, prominence)
        assert np.array_equal(got, want), (name, prominence)


def test_random_short_records_have_scipys_peaks():
    """Small integer records: every plateau, tie and edge case, many times."""
    from scipy.signal import find_peaks as scipy_peaks

    from oscillation.identify import _peak_indices

    rng = np.random.default_rng(3)
    for _ in range(500):
        x = rng.integers(0, 4, rng.integers(1, 25)).astype(float)
        for level in (0.0, 1.0, 2.0):
            want, _ = scipy_peaks(x, prominence=level if level > 0 else None)
            assert np.array_equal(_peak_indices(x, level), want), (x, level)


def test_identify_does_not_import_scipy():
    """The decrement estimate needs numpy only (scipy.signal took 2 s to import)."""
    import subprocess
    import sys

    code = (
        "import sys, numpy as np\n"
        "from oscillation.identify import decrement_estimate\n"
        "t = np.linspace(0, 20, 4001)\n"
        "decrement_estimate(t, np.exp(-0.1 * t) * np.cos(3 * t))\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy'))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "[]"


@pytest.mark.parametrize("size", [5, 6, 7, 8, 12])
def test_short_records_raise_without_a_numpy_warning(size):
    """Too few samples for the noise estimate or the peaks: one ValueError, no warning
    (warnings are errors here; numpy's "Mean of empty slice" used to come first)."""
    t = np.linspace(0, 1, size)
    for x in (np.cos(t), np.cos(9 * t), np.zeros(size)):
        with pytest.raises(ValueError, match=r"positive peak\(s\); the decrement needs"):
            decrement_estimate(t, x)
    assert find_peaks(t, np.cos(9 * t)).times.size <= 2
