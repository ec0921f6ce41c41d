"""Shared fixtures: a headless matplotlib reset around every test, the built book, tiers.

Two Hypothesis profiles: ``default`` (200 examples, ``make test``) and ``fast`` (25,
``make check``: ``--hypothesis-profile=fast``). A test that needs the built book (the
``book`` fixture) is marked ``slow`` and put in the xdist group ``book``, so that with
``-n 2 --dist loadgroup`` one worker builds the book once and runs all of them.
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


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Every test that uses the built book is slow and runs in the xdist group ``book``."""
    for item in items:
        if "book" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.slow)
            item.add_marker(pytest.mark.xdist_group("book"))
