"""The README's homework example runs as printed, and its two commands exist."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_readme_python_example_runs(capsys):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})  # our own file, not user input
    printed = capsys.readouterr().out
    assert printed.startswith("underdamped Eq(x(t), ")


def test_readme_commands_are_make_targets():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    for target in ("book", "test", "notebooks", "bench"):
        assert f"make {target}" in readme
        assert re.search(rf"^{target}:", makefile, flags=re.M), target
