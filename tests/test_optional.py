"""A missing dependency is an ImportError that names the package and the pip line."""

from __future__ import annotations

import sys

import pytest

from oscillation._optional import require
from oscillation.plots import _style as style


@pytest.mark.parametrize(
    ("module", "extra", "pip"),
    [
        ("control", None, "pip install control"),
        ("PIL.Image", None, "pip install pillow"),
        (
            "ipywidgets",
            "notebook",
            "pip install ipywidgets (or pip install 'oscillation[notebook]')",
        ),
        ("matplotlib.pyplot", None, "pip install matplotlib"),
    ],
)
def test_missing_package_names_the_install(monkeypatch, module, extra, pip):
    top = module.partition(".")[0]
    if module != top:
        monkeypatch.delitem(sys.modules, module, raising=False)
    monkeypatch.setitem(sys.modules, top, None)  # as if not installed
    with pytest.raises(ImportError, match="needs the package") as exc:
        require(module, extra=extra, purpose="the test")
    assert not isinstance(exc.value, ModuleNotFoundError)
    assert str(exc.value).endswith(f"which is not installed: {pip}")


def test_a_missing_dependency_of_the_package_keeps_its_own_error(monkeypatch, tmp_path):
    (tmp_path / "brokenpkg_h7.py").write_text("import missing_inner_dependency_h7\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(ModuleNotFoundError, match="missing_inner_dependency_h7"):
        require("brokenpkg_h7")


def test_plots_without_matplotlib_say_so(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    with pytest.raises(ImportError, match="pip install matplotlib"):
        style.axes_or_new(None)
    with pytest.raises(ImportError, match="pip install matplotlib"):
        style.new_figure((2, 2), 10)
