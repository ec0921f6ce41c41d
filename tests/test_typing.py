"""Type hints: the package is typed (py.typed), and mypy --strict checks a homework script."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "pkg" / "oscillation"

HOMEWORK = """\
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

import oscillation as osc
from oscillation import plots
from oscillation.animation import mass_spring

system = osc.Oscillator(m=Fraction(1, 2), r=0.25, k=4)
blow = osc.Impulse(5, at=math.pi) + osc.Step(2, at=1) + osc.Pulse(1, width=0.1, at=2)
x = system.response(np.linspace(0, 10, 101), x0=1, v0=np.float64(0.5), force=blow)
v = system.velocity([0.0, 1.0], force=osc.Harmonic(2, 2, kind="sin"))
ss = system.steady_state(osc.Harmonic(2, 2))
print(ss.amplitude, ss.phase, system.peak_amplitude(2), system.half_power_band())
print(system.quality_factor, system.decay_rate, system.damped_frequency, x[0], v[0])
print(system.solve(x0=2), system.equation(), system.transfer_function())
ax = plots.plot_amplitude(system, omega=(0.1, 10))
ax2 = plots.plot_phase([system, osc.Oscillator(1, 1, 4)])
ax3 = plots.plot_forced_response(system, osc.Harmonic(2, 2), t=(0, 20), steady=True)
anim = mass_spring(system, x0=2, frames=3, dpi=30)
print(anim.frame_count, ax.get_title(), ax2.get_title(), ax3.get_title())
mag_ax, phase_ax = plots.plot_bode(system)
wr = system.resonance_frequency
if wr is not None:
    print(wr + 1.0, mag_ax.get_ylabel(), phase_ax.get_ylabel())
"""

CARELESS = """\
import oscillation as osc

system = osc.Oscillator(1, 0.25, 4)
print(system.resonance_frequency + 1)
"""


def test_py_typed_marker_is_shipped():
    assert (PACKAGE / "py.typed").is_file()
    config = (ROOT / "pyproject.toml").read_text()
    assert '[tool.setuptools.package-data]\noscillation = ["py.typed"]' in config


def test_numbers_are_typed_not_any():
    source = (PACKAGE / "_numbers.py").read_text()
    assert "Number = Any" not in source
    assert "sympy.Expr" in source


@pytest.mark.slow
def test_mypy_strict_passes_on_homework_and_catches_an_optional(tmp_path):
    pytest.importorskip("mypy")
    (tmp_path / "homework.py").write_text(HOMEWORK)
    (tmp_path / "careless.py").write_text(CARELESS)
    env = {**os.environ, "MYPYPATH": str(ROOT / "pkg")}
    proc = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(tmp_path / "cache"),
         "homework.py", "careless.py"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=False, timeout=600,
    )  # fmt: skip
    lines = proc.stdout.splitlines()
    assert not [line for line in lines if line.startswith("homework.py")], proc.stdout
    assert any(line.startswith("careless.py:4: error") and '"None"' in line for line in lines), (
        proc.stdout
    )
    assert 'Left operand is of type "float | None"' in proc.stdout
    assert "Found 1 error in 1 file" in proc.stdout
