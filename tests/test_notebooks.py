"""Every chapter runs top to bottom as a notebook in a fresh kernel.

The book build (the session fixture ``book``) already executes each chapter as a
notebook in a fresh kernel, and fails on a failing cell or on anything written to
stderr. These tests read the notebooks it executed rather than running every chapter a
second time: their code cells are those of the notebook ``make notebooks`` writes with
jupytext (so a reader runs exactly what the book ran), every cell ran, none failed or
wrote to stderr, and every plotting cell shows a figure.
"""

from __future__ import annotations

import json

import pytest
from _book import CHAPTERS, ROOT, BookBuild

jupytext = pytest.importorskip("jupytext")


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_executes(book: BookBuild, chapter: str) -> None:
    notebook = jupytext.read(ROOT / "book" / f"{chapter}.md")  # what `make notebooks` writes
    assert notebook.metadata["kernelspec"]["name"] == "python3"
    executed = book.html / "_sources" / "book" / f"{chapter}.ipynb"  # the .ipynb download
    cells = json.loads(executed.read_text(encoding="utf-8"))["cells"]
    code = [cell for cell in cells if cell["cell_type"] == "code"]
    source = [cell.source for cell in notebook.cells if cell.cell_type == "code"]
    ran = ["".join(cell["source"]).strip() for cell in code]
    assert ran == [s.strip() for s in source], f"{chapter}: the book ran other code"
    for cell in code:
        text = "".join(cell["source"])
        assert cell.get("execution_count"), f"{chapter}: a cell did not run:\n{text[:200]}"
        for output in cell.get("outputs", []):
            assert output.get("output_type") != "error", f"{chapter}: {output.get('ename')}"
            if output.get("output_type") == "stream" and output.get("name") == "stderr":
                pytest.fail(f"{chapter} wrote to stderr: {output.get('text')!r}")
        if "plt." in text or "plot_" in text:
            shown = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
            assert shown, f"{chapter}: a plotting cell shows no figure:\n{text[:200]}"


def _is_formula_image(output: dict) -> bool:
    """An output shown as a PNG that is a formula: SymPy's image printing.

    ``sympy.init_printing()`` with its default ``use_latex`` sends a PNG of the formula
    beside its LaTeX, and the book's HTML picks the PNG; a figure sends no LaTeX.
    """
    data = output.get("data", {})
    return "image/png" in data and "text/latex" in data


def test_a_formula_image_is_seen() -> None:
    figure = {"data": {"image/png": "...", "text/plain": "<Figure size 640x480 with 1 Axes>"}}
    formula = {"data": {"image/png": "...", "text/latex": "$x$", "text/plain": "x"}}
    typeset = {"data": {"text/latex": "$x$", "text/plain": "x"}}
    assert not _is_formula_image(figure)
    assert _is_formula_image(formula)
    assert not _is_formula_image(typeset)


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_formulas_are_typeset_not_images(book: BookBuild, chapter: str) -> None:
    """Every SymPy result reaches the page as LaTeX for MathJax, never as a PNG."""
    executed = book.html / "_sources" / "book" / f"{chapter}.ipynb"
    cells = json.loads(executed.read_text(encoding="utf-8"))["cells"]
    for cell in cells:
        for output in cell.get("outputs", []):
            assert not _is_formula_image(output), (
                f"{chapter}: a formula shown as an image:\n{''.join(cell['source'])[:200]}"
            )
