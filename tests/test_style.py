"""The picture conventions (``plots._style``) and the pictures' inputs (``_inputs``)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from oscillation import _inputs, _numbers
from oscillation.plots import _style as style


def test_line_styles_differ_without_colour():
    dashes = [str(style.line_style(i)["linestyle"]) for i in range(len(style.STYLES))]
    assert len(set(dashes)) == len(style.STYLES)
    cycle = math.lcm(len(style.STYLES), len(style.cycle_colours()))
    assert style.line_style(cycle) == style.line_style(0)


def test_omega_grid_holds_the_natural_frequency():
    w = _inputs.omega_grid((1.0, 3.0), 10, m=1, k=4)
    assert len(w) == 11
    assert 2.0 in w
    assert np.all(np.diff(w) > 0)
    assert len(_inputs.omega_grid((2.5, 3.0), 10, m=1, k=4)) == 10  # sqrt(k/m) = 2 lies outside


def test_phase_axis():
    ax = style.new_figure((2, 2), 20).add_subplot()
    style.phase_axis(ax)
    assert ax.get_ylim() == pytest.approx((-1.02 * math.pi, 0.05))


@pytest.mark.parametrize(("bad", "error"), [(0, ValueError), (-2, ValueError), (True, TypeError),
                                            (2.0, TypeError), ("3", TypeError)])  # fmt: skip
def test_a_count_names_its_parameter(bad, error):
    with pytest.raises(error, match=f"steps must be a positive integer, got {bad!r}"):
        _numbers.check_count("steps", bad)


def test_new_figure_is_outside_pyplot():
    import matplotlib.pyplot as plt

    fig = style.new_figure((6.4, 4.0), 10)
    assert fig.canvas.get_width_height() == (64, 40)
    assert plt.get_fignums() == []


def test_no_picture_module_hard_codes_a_text_size():
    import pkgutil
    import re
    from pathlib import Path

    import oscillation

    pattern = re.compile(r"\b(fontsize|labelsize|title_fontsize|size)\s*=\s*[\d'\"]")
    pictures = ("oscillation.plots", "oscillation.animation", "oscillation.explore",
                "oscillation.figures", "oscillation.cli")  # fmt: skip
    modules = [
        info.name
        for info in pkgutil.walk_packages(oscillation.__path__, "oscillation.")
        if info.name.startswith(pictures)
    ]
    assert len(modules) > 15  # the walk found the picture packages' modules
    hits = []
    for name in modules:
        spec = pkgutil.resolve_name(name).__spec__
        for line in Path(spec.origin).read_text().splitlines():
            if pattern.search(line):
                hits.append(f"{name}: {line.strip()}")
    assert hits == []


def test_text_size_scales_with_rcparams():
    import matplotlib as mpl

    assert style.text_size(0.7) == 7.0  # at the default 10 points: no rounding residue
    with mpl.rc_context({"font.size": 16}):
        assert style.text_size() == 16.0
        assert style.text_size(0.9) == pytest.approx(14.4)
