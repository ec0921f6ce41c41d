"""Helpers shared by the tests of the static plots and of the paper's figures."""

from __future__ import annotations


def curves(ax):
    """The data lines of an Axes (leaving out reference lines such as x = 0)."""
    return [line for line in ax.get_lines() if not line.get_label().startswith("_")]


#: Small frames keep the animation tests fast.
DPI = 40
