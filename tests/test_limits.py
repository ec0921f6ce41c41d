"""The size limits of CONTRIBUTING.md: modules of at most 700 lines, functions of at most 60
lines of code (the docstring, blank lines and comment lines not counted).

Every module of the package is found with ``pkgutil.walk_packages``; nothing is listed.
"""

from __future__ import annotations

import ast
import importlib.util
import pkgutil
from pathlib import Path

import pytest

import oscillation

MAX_MODULE_LINES = 700
MAX_FUNCTION_LINES = 60


def _module_files() -> dict[str, Path]:
    found = {}
    for info in pkgutil.walk_packages(oscillation.__path__, "oscillation."):
        spec = importlib.util.find_spec(info.name)
        found[info.name] = Path(spec.origin)
    return found


MODULES = _module_files()


def code_lines(node: ast.FunctionDef | ast.AsyncFunctionDef, source: list[str]) -> int:
    """Lines of code of a function: its span, less its docstring, blank and comment lines."""
    body = node.body
    skip: set[int] = set()
    first = body[0]
    value = getattr(first, "value", None) if isinstance(first, ast.Expr) else None
    if isinstance(value, ast.Constant) and isinstance(value.value, str):
        skip = set(range(first.lineno, first.end_lineno + 1))
    start = min([d.lineno for d in node.decorator_list] + [node.lineno])
    count = 0
    for number in range(start, node.end_lineno + 1):
        text = source[number - 1].strip()
        if number in skip or not text or text.startswith("#"):
            continue
        count += 1
    return count


def long_functions(text: str) -> list[tuple[str, int]]:
    source = text.splitlines()
    return [
        (node.name, code_lines(node, source))
        for node in ast.walk(ast.parse(text))
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
        and code_lines(node, source) > MAX_FUNCTION_LINES
    ]


def test_the_walk_finds_the_packages_modules():
    assert {
        "oscillation.model",
        "oscillation.plots._time",
        "oscillation.animation._player",
    } <= set(MODULES)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_module_and_its_functions_are_small(name):
    text = MODULES[name].read_text(encoding="utf-8")
    assert len(text.splitlines()) <= MAX_MODULE_LINES, name
    assert long_functions(text) == []


def test_the_count_skips_the_docstring_and_comments():
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_FUNCTION_LINES - 1))
    short = f'def f():\n    """Doc.\n\n    More.\n    """\n    # a note\n\n{body}\n'
    assert long_functions(short) == []  # the def line and 59 more: 60
    assert long_functions(short.replace("    # a note", "    y = 0")) == [("f", 61)]
