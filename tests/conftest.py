"""Shared fixtures: a headless matplotlib reset around every test, the built book, tiers.

Three Hypothesis profiles: ``default`` (200 random examples), ``ci`` (the same 200
examples on every run, derandomized: ``make test``, so that CI runs what ran here) and
``fast`` (25 random examples, ``make check``, which keeps exploring new cases). A test
that needs the built book (the ``book`` fixture) is marked ``slow`` and put in the xdist
group ``book``, so that with ``-n 2 --dist loadgroup`` one worker builds the book once
and runs all of them.

Every other slow test (a second or more: sympy's ``dsolve`` and ``checkodesol``, video
encoding, all twenty figures; measured with ``--durations=0``) carries
``@pytest.mark.slow`` in its own file, or ``pytest.param(..., marks=pytest.mark.slow)``
for one parametrized case, so that renaming or moving it keeps it slow. Doctests are
marked by their module: a module that sets ``__slow_doctests__ = True`` (those that
render and encode animations or build explorers) has all its doctests marked ``slow``.
"""

from __future__ import annotations

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import pytest
from _book import BookBuild, build_book
from hypothesis import HealthCheck, settings

settings.register_profile(
    "default",
    deadline=None,
    max_examples=200,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("ci", parent=settings.get_profile("default"), derandomize=True)
settings.register_profile("fast", parent=settings.get_profile("default"), max_examples=25)
settings.load_profile("default")


@pytest.fixture(autouse=True)
def _reset_matplotlib():
    """Close every figure and restore rcParams after each test (python-control's way)."""
    yield
    import sys

    if "matplotlib" in sys.modules:
        import matplotlib as mpl
        import matplotlib.pyplot as plt

        plt.close("all")
        mpl.rcdefaults()


@pytest.fixture(scope="session")
def book(tmp_path_factory: pytest.TempPathFactory) -> BookBuild:
    """The book built once per session (per xdist worker: see the module docstring)."""
    return build_book(tmp_path_factory.mktemp("book"))


#: The module attribute that marks a module's doctests ``slow`` (see the module docstring).
SLOW_DOCTESTS = "__slow_doctests__"


def _has_slow_doctests(item: pytest.Item) -> bool:
    """Whether ``item`` is a doctest of a module that sets ``__slow_doctests__ = True``."""
    dtest = getattr(item, "dtest", None)  # a doctest item: its globals are the module's
    return dtest is not None and dtest.globs.get(SLOW_DOCTESTS) is True


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Tests that use the built book: slow, in the xdist group ``book``; slow doctests: slow."""
    for item in items:
        if "book" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.slow)
            item.add_marker(pytest.mark.xdist_group("book"))
        elif _has_slow_doctests(item):
            item.add_marker(pytest.mark.slow)


# -- two mass-spring animations that the animation and player tests share -------------
@pytest.fixture(scope="module")
def forced():
    """Fig. 19's system driven by ``2 sin 2t``: 12 small frames, with its system and force."""
    from _plot_helpers import DPI

    import oscillation as osc

    system = osc.Oscillator(1, 0.25, 4)
    force = osc.Harmonic(2, 2, kind="sin")
    anim = osc.animation.mass_spring(system, force=force, duration=20, frames=12, dpi=DPI)
    return anim, system, force


@pytest.fixture(scope="module")
def blow():
    """The paper's hammer blow ``5 δ(t − π)`` on ``m = 1, r = 3, k = 1``: 15 small frames."""
    import math

    from _plot_helpers import DPI

    import oscillation as osc

    system = osc.Oscillator(1, 3, 1)
    force = osc.Impulse(5, at=math.pi)
    anim = osc.animation.mass_spring(system, force=force, duration=14, frames=15, dpi=DPI)
    return anim, system, force
