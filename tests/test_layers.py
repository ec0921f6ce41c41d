"""No module imports from a layer above its own (CONTRIBUTING.md, "Layers").

Every module of the package (``pkgutil.walk_packages``: no list kept by hand) is parsed,
and every import of a package module is read: at module level and inside functions,
``import oscillation.x``, ``from oscillation.x import y``, ``from .x import y``,
``from ..x import y`` and ``from . import x``; the body of an ``if TYPE_CHECKING:`` is
skipped (it never runs). A module's layer is decided by its dotted name (:func:`layer`),
so a new module falls into place by where it lives. Two exceptions: ``oscillation``
itself (``__init__``) may import anything, lazily; ``oscillation._facade``, the base of
``Oscillator`` with its delegating methods, imports numeric, symbolic and lti modules
inside its methods, never at module level.
"""

from __future__ import annotations

import ast
import importlib.util
import pkgutil
from dataclasses import dataclass
from pathlib import Path

import pytest

import oscillation

PARAMETERS, NUMERIC, PICTURES, ANIMATION, APPLICATIONS = range(5)
NAMES = ["parameters", "numeric", "pictures", "animation", "applications"]

#: Modules named one by one, lowest layer first.
MODULES = {
    "oscillation._numbers": PARAMETERS,
    "oscillation._optional": PARAMETERS,
    "oscillation._docs": PARAMETERS,
    "oscillation._near_critical": PARAMETERS,
    "oscillation.model": PARAMETERS,
    "oscillation._facade": PARAMETERS,
    "oscillation.forcing": PARAMETERS,
    "oscillation.figures": APPLICATIONS,
    "oscillation.cli": APPLICATIONS,
    "oscillation._cli_options": APPLICATIONS,
    "oscillation.__main__": APPLICATIONS,
    # the package: it may import anything (it is not checked), and only an application
    # may import from it (``from . import __version__``); a lower layer imports the module
    "oscillation": APPLICATIONS,
}

#: Subpackages: the package and every module in it.
PACKAGES = {
    "oscillation.symbolic": NUMERIC,
    "oscillation.plots": PICTURES,
    "oscillation.animation": ANIMATION,
    "oscillation.explore": APPLICATIONS,
}

#: The facade and the highest layer it may import inside a function.
FACADE = {"oscillation._facade": NUMERIC}


def layer(name: str) -> int:
    """The layer of the module ``name``: by the tables above, else a top-level module is numeric.

    A module of a subpackage missing from :data:`PACKAGES` has no layer: it must be added.
    """
    if name in MODULES:
        return MODULES[name]
    for package, level in PACKAGES.items():
        if name == package or name.startswith(package + "."):
            return level
    if name.count(".") == 1:  # every other top-level module: _kernel, response, lti, ...
        return NUMERIC
    raise ValueError(f"{name} is in a subpackage without a layer: add it to PACKAGES")


@dataclass(frozen=True)
class Import:
    """One import of a package module: the module, its line, and whether inside a function."""

    target: str
    line: int
    in_function: bool


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def package_imports(source: str, name: str, is_package: bool, modules: set[str]) -> list[Import]:
    """Every import of a module of ``oscillation`` in ``source``, the text of module ``name``.

    ``from X import y`` imports the module ``X.y`` when that is one of ``modules``, else
    the module ``X``. ``if TYPE_CHECKING:`` bodies are skipped.
    """
    package = name if is_package else name.rpartition(".")[0]
    found: list[Import] = []

    def visit(node: ast.AST, in_function: bool) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            for child in node.orelse:
                visit(child, in_function)
            return
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = importlib.util.resolve_name("." * node.level + (node.module or ""), package)
            targets = [
                f"{base}.{alias.name}" if f"{base}.{alias.name}" in modules else base
                for alias in node.names
            ]
        else:
            targets = []
        for target in targets:
            if target == "oscillation" or target.startswith("oscillation."):
                found.append(Import(target, node.lineno, in_function))
        inner = in_function or isinstance(
            node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda
        )
        for child in ast.iter_child_nodes(node):
            visit(child, inner)

    visit(ast.parse(source), in_function=False)
    return found


def violations(source: str, name: str, is_package: bool, modules: set[str]) -> list[str]:
    """Each import in ``source`` (module ``name``) of a layer above the module's own."""
    if name == "oscillation":
        return []
    own = layer(name)
    found = []
    for imported in package_imports(source, name, is_package, modules):
        allowed = own
        if imported.in_function and name in FACADE:
            allowed = FACADE[name]
        if layer(imported.target) > allowed:
            where = "inside a function" if imported.in_function else "at module level"
            found.append(
                f"{name} ({NAMES[own]}) imports {imported.target} "
                f"({NAMES[layer(imported.target)]}) on line {imported.line}, {where}"
            )
    return found


def package_modules() -> dict[str, tuple[Path, bool]]:
    """Every module of the package: its name -> (its file, whether it is a package)."""
    found = {"oscillation": (Path(oscillation.__file__), True)}
    for info in pkgutil.walk_packages(oscillation.__path__, "oscillation."):
        spec = importlib.util.find_spec(info.name)
        assert spec is not None
        assert spec.origin is not None
        found[info.name] = (Path(spec.origin), info.ispkg)
    return found


MODULE_FILES = package_modules()


def test_every_module_is_found_and_has_a_layer():
    assert {"oscillation.model", "oscillation.response", "oscillation.symbolic._solver"} <= set(
        MODULE_FILES
    )
    assert {"oscillation.explore._widget", "oscillation.__main__"} <= set(MODULE_FILES)
    for name in MODULE_FILES:
        layer(name)


def test_no_module_imports_from_a_layer_above():
    modules = set(MODULE_FILES)
    found = [
        problem
        for name, (path, is_package) in sorted(MODULE_FILES.items())
        for problem in violations(path.read_text(encoding="utf-8"), name, is_package, modules)
    ]
    assert found == [], "\n".join(found)


# -- the checker itself, on made-up modules --------------------------------------------
SYNTHETIC = {"oscillation.plots", "oscillation.plots._bode", "oscillation.response"}


@pytest.mark.parametrize(
    ("name", "is_package", "source", "expected"),
    [
        # upward, in every spelling, and inside a function too
        ("oscillation.response", False, "from .plots import bode", ["oscillation.plots"]),
        (
            "oscillation.response",
            False,
            "def f():\n    from . import plots",
            ["oscillation.plots"],
        ),
        (
            "oscillation.response",
            False,
            "import oscillation.plots._bode",
            ["oscillation.plots._bode"],
        ),
        (
            "oscillation.forcing",
            False,
            "from oscillation.response import x",
            ["oscillation.response"],
        ),
        ("oscillation.symbolic._solver", False, "from ..plots import x", ["oscillation.plots"]),
        ("oscillation.plots._bode", False, "from ..animation import x", ["oscillation.animation"]),
        ("oscillation.plots", True, "from ..explore import explore", ["oscillation.explore"]),
        ("oscillation.response", False, "from . import __version__", ["oscillation"]),
        # the facade: numeric inside a method, never at module level, never pictures
        ("oscillation._facade", False, "from .response import response", ["oscillation.response"]),
        (
            "oscillation._facade",
            False,
            "def f():\n    from .plots import x",
            ["oscillation.plots"],
        ),
        ("oscillation._facade", False, "def f():\n    from .response import response", []),
        ("oscillation._facade", False, "def f():\n    from .symbolic import solve", []),
        # model is not the facade: not even inside a function
        (
            "oscillation.model",
            False,
            "def f():\n    from .response import r",
            ["oscillation.response"],
        ),
        # allowed: down or level, TYPE_CHECKING, other packages, the package's own names
        ("oscillation.model", False, "if TYPE_CHECKING:\n    from .response import S", []),
        ("oscillation.model", False, "if typing.TYPE_CHECKING:\n    from .plots import S", []),
        ("oscillation.plots._bode", False, "from . import _bode\nfrom ..response import x", []),
        ("oscillation.explore._panels", False, "from .. import plots\nimport numpy", []),
        ("oscillation.cli", False, "from . import __version__", []),
        ("oscillation", True, "from .explore import explore", []),
    ],
)
def test_checker_catches_an_upward_import(name, is_package, source, expected):
    found = violations(source, name, is_package, SYNTHETIC)
    assert [problem.split(" imports ")[1].split(" ")[0] for problem in found] == expected


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("oscillation.forcing", PARAMETERS),
        ("oscillation._kernel", NUMERIC),
        ("oscillation._grids", NUMERIC),
        ("oscillation.lti", NUMERIC),
        ("oscillation.symbolic", NUMERIC),
        ("oscillation.symbolic._paper", NUMERIC),
        ("oscillation.plots", PICTURES),
        ("oscillation.plots._format", PICTURES),
        ("oscillation.animation._player", ANIMATION),
        ("oscillation.explore._widget", APPLICATIONS),
        ("oscillation.cli", APPLICATIONS),
    ],
)
def test_layer_by_dotted_name(name, expected):
    assert layer(name) == expected


def test_a_module_in_an_unknown_subpackage_has_no_layer():
    with pytest.raises(
        ValueError, match=r"oscillation\.new\._x is in a subpackage without a layer"
    ):
        layer("oscillation.new._x")


def test_the_facades_lazy_imports_are_read():
    """The tree's check reads imports inside functions: the facade's methods import response."""
    path, _ = MODULE_FILES["oscillation._facade"]
    found = package_imports(path.read_text(encoding="utf-8"), "oscillation._facade", False, set())
    assert {(i.target, i.in_function) for i in found} >= {
        ("oscillation.response", True),
        ("oscillation.lti", True),
    }


def private_imports(source: str, name: str, is_package: bool, modules: set[str]) -> list[str]:
    """``from .module import _name`` of another module's private name (a module is fine)."""
    package = name if is_package else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.ImportFrom):
            continue
        base = "." * node.level + (node.module or "") if node.level else node.module or ""
        target = importlib.util.resolve_name(base, package) if node.level else base
        if not target.startswith("oscillation"):
            continue
        for alias in node.names:
            private = alias.name.startswith("_") and alias.name != "__version__"
            if private and f"{target}.{alias.name}" not in modules:
                found.append(f"{name} imports {alias.name} from {target}")
    return found


def test_no_module_imports_another_modules_private_names():
    """Private modules share names without an underscore (``_kernel.psi``), never ``_psi``."""
    modules = set(MODULE_FILES)
    found = [
        problem
        for name, (path, is_package) in MODULE_FILES.items()
        for problem in private_imports(path.read_text(encoding="utf-8"), name, is_package, modules)
    ]
    assert found == []


def test_the_private_name_check_sees_one():
    modules = {"oscillation._kernel", "oscillation.plots._style", "oscillation.plots"}
    source = "from ._kernel import _psi, psi\nfrom .plots import _style\nfrom . import _kernel"
    assert private_imports(source, "oscillation.response", False, modules) == [
        "oscillation.response imports _psi from oscillation._kernel"
    ]
