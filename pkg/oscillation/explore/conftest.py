"""The doctests of :mod:`oscillation.explore` make widgets: without ipywidgets (the
``notebook`` extra) pytest skips collecting them instead of failing on the import."""

from __future__ import annotations

collect_ignore_glob: list[str] = []
try:
    import ipywidgets  # noqa: F401
except ImportError:
    collect_ignore_glob = ["*.py"]
