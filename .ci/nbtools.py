"""Build and execute the collection's notebooks from their cell lists.

Developer tool (not part of the package): each ``notebooks/NN_*.py`` source
is a list of cells; ``python .ci/nbtools.py`` writes the ``.ipynb`` files and
executes them in place, so the committed notebooks always carry outputs.
Run it after changing a notebook source or code a notebook shows.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ROOT / ".ci" / "notebook_sources"


def build(src: Path) -> Path:
    namespace: dict = {}
    exec(compile(src.read_text(), str(src), "exec"), namespace)
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    for kind, text in namespace["CELLS"]:
        text = text.strip("\n")
        cell = nbformat.v4.new_markdown_cell(text) if kind == "md" else nbformat.v4.new_code_cell(text)
        nb.cells.append(cell)
    out = ROOT / "notebooks" / (src.stem + ".ipynb")
    client = NotebookClient(nb, timeout=int(os.environ.get("NB_TIMEOUT", "600")), kernel_name="python3",
                            resources={"metadata": {"path": str(ROOT / "notebooks")}})
    client.execute()
    for cell in nb.cells:  # stable ids keep diffs small
        cell.pop("id", None)
    nb.nbformat_minor = 4
    nbformat.write(nb, out)
    return out


if __name__ == "__main__":
    names = sys.argv[1:]
    for src in sorted(SOURCES.glob("*.py")):
        if names and not any(n in src.stem for n in names):
            continue
        print("built", build(src).name, flush=True)
