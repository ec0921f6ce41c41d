"""``import oscillation`` loads numpy only: sympy, matplotlib, scipy and control load on use."""

from __future__ import annotations

import json
import subprocess
import sys

HEAVY = ("sympy", "matplotlib", "scipy", "control")


def _loaded_after(code: str) -> list[str]:
    script = f"import sys, json\n{code}\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run(
        [sys.executable, "-c", script], check=True, capture_output=True, text=True
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_import_is_light():
    """A fresh interpreter: none of the heavy packages is in sys.modules."""
    modules = _loaded_after("import oscillation")
    heavy = [m for m in modules if m.split(".")[0] in HEAVY]
    assert heavy == []


def test_numeric_use_stays_light():
    """Time and frequency responses use numpy only (no scipy, sympy, control)."""
    code = (
        "import oscillation as osc\n"
        "s = osc.Oscillator(1, 0.5, 2)\n"
        "s.response([0.0, 1.0], 1, 0, osc.Pulse(0.1, 0.2) + osc.Harmonic(1, 1.4))\n"
        "s.velocity([1.0], force=osc.Step())\n"
        "s.frequency_response([1.0]); s.peak_amplitude(); s.half_power_band()\n"
        "s.steady_state(osc.Harmonic(1, 2))(1.0)"
    )
    modules = _loaded_after(code)
    assert [m for m in modules if m.split(".")[0] in HEAVY] == []


def test_heavy_packages_load_on_first_use():
    """The callable-force path loads scipy; to_control loads control."""
    code = (
        "import oscillation as osc\n"
        "s = osc.Oscillator(1, 0.5, 2)\n"
        "s.response([1.0], force=lambda t: 1.0)\n"
        "s.to_control()"
    )
    modules = _loaded_after(code)
    assert "scipy" in modules
    assert "control" in modules
