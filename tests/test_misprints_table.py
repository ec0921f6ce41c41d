"""The book's table of the paper's misprints names, for each, a test that exists."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "book" / "_data" / "misprints.md"


@pytest.mark.slow
def test_every_misprint_names_an_existing_test():
    named = re.findall(r"`(test_\w+\.py)::(test_\w+)`", TABLE.read_text(encoding="utf-8"))
    assert len(named) >= 19  # the rows about formulas and outputs; Maple-code rows name none
    for filename, function in named:
        tree = ast.parse((ROOT / "tests" / filename).read_text(encoding="utf-8"))
        defined = {node.name for node in ast.walk(tree) if isinstance(node, ast.FunctionDef)}
        assert function in defined, f"{filename}::{function} is named in {TABLE.name}"


def test_rows_are_numbered_in_order():
    numbers = re.findall(r"^\| (\d+) \|", TABLE.read_text(encoding="utf-8"), flags=re.M)
    assert [int(n) for n in numbers] == list(range(1, len(numbers) + 1))
