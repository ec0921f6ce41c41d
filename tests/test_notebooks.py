"""Every chapter runs top to bottom as a notebook in a fresh kernel (jupytext + nbclient)."""

from __future__ import annotations

import pytest
from _book import CHAPTERS, ROOT

pytestmark = pytest.mark.slow

jupytext = pytest.importorskip("jupytext")
nbclient = pytest.importorskip("nbclient")


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_executes(chapter: str, monkeypatch: pytest.MonkeyPatch) -> None:
    path = ROOT / "book" / f"{chapter}.md"
    notebook = jupytext.read(path)
    assert notebook.metadata["kernelspec"]["name"] == "python3"
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's inline backend shows figures
    client = nbclient.NotebookClient(
        notebook,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
    )
    client.execute()
    code = [cell for cell in notebook.cells if cell.cell_type == "code"]
    for cell in code:
        assert cell.get("execution_count"), f"{chapter}: a cell did not run"
        for output in cell.get("outputs", []):
            assert output.get("output_type") != "error", f"{chapter}: {output.get('ename')}"
            if output.get("output_type") == "stream" and output.get("name") == "stderr":
                pytest.fail(f"{chapter} wrote to stderr: {output.get('text')!r}")
        if "plt." in cell.source or "plot_" in cell.source:
            shown = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
            assert shown, f"{chapter}: a plotting cell shows no figure:\n{cell.source[:200]}"
