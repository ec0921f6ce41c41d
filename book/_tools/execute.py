"""Execute the book's chapters into its jupyter cache, several at a time.

Jupyter Book executes the chapters one after another while Sphinx reads them; this runs
them first, on a pool of one process per core (jupyter-cache's ``local-parallel``
executor, each chapter in a fresh kernel in its own folder), so that the build then only
reads their outputs from the cache. A chapter whose code has not changed since it was
cached is not run again; a chapter that fails here is left out of the cache, so that the
build runs it again itself and reports the error.

Usage: ``python book/_tools/execute.py [CACHE]`` from the repository root (``CACHE``:
the build's ``.jupyter_cache`` folder, ``_build/.jupyter_cache`` by default).
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml
from jupyter_cache import get_cache
from jupyter_cache.executors import load_executor

ROOT = Path(__file__).resolve().parents[2]
#: How myst-nb reads a MyST Markdown chapter; the cache must read it the same way.
MYST_READER = {"type": "plugin", "name": "myst_nb_md"}


def chapters() -> list[Path]:
    """The files of _toc.yml's chapters, in its order."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [entry["file"] for entry in part["chapters"]]
    return [ROOT / f"{name}.md" for name in files]


def main(cache_dir: Path) -> int:
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))["execute"]
    cache = get_cache(str(cache_dir))
    for path in chapters():
        if path.read_text(encoding="utf-8").startswith("---\njupytext:"):
            cache.add_nb_to_project(str(path), read_data=MYST_READER)
    executor = load_executor("local-parallel", cache=cache)
    result = executor.run_and_cache(timeout=config["timeout"], allow_errors=False)
    for uri in result.excepted + result.errored:
        print(f"execute.py: {Path(uri).name} failed; the build will run it again", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "_build" / ".jupyter_cache"))
