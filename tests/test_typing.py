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

import numpy as np

import oscillation as osc
from oscillation import plots

system = osc.Oscillator(m=1, r=0.25, k=4)
t = np.linspace(0, 40, 801)
x = system.response(t, x0=1, force=osc.Harmonic(2, 2))
peak: float = float(np.max(np.abs(x)))
wr = system.resonance_frequency
if wr is not None:
    print(wr + 1.0)
print(system.damping, system.damping_ratio, system.natural_frequency, peak)
mag_ax, phase_ax = plots.plot_bode(system)
ax = plots.plot_displacement([system, osc.Oscillator(1, 2, 4)], x0=2, t=(0, 20))
print(ax.get_xlabel(), mag_ax.get_ylabel(), phase_ax.get_ylabel())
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
