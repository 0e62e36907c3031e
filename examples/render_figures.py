"""Render the tutorials' key figures into docs/notebooks/ (docs/notebooks.md shows them).

Executes each notebook of this folder with nbclient, in a temporary working directory,
after a first cell setting 150 dpi, and saves the ``image/png`` output of every cell
tagged ``metadata.pyicing.figure`` as ``docs/notebooks/<figure>.png``. The notebooks
themselves stay as committed (without outputs). Run from anywhere::

    python examples/render_figures.py
"""

from __future__ import annotations

import base64
import sys
import tempfile
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbformat.v4 import new_code_cell

from pyicing.core.outputs import write_atomic

EXAMPLES = Path(__file__).resolve().parent
FIGURES = EXAMPLES.parent / "docs" / "notebooks"
DPI = 150


def render(path: Path, out_dir: Path) -> list[Path]:
    """Execute the notebook at ``path`` and write its tagged figures into ``out_dir``."""
    book = nbformat.read(path, as_version=4)
    book.cells.insert(0, new_code_cell(f'import matplotlib.pyplot as plt\nplt.rcParams["figure.dpi"] = {DPI}'))
    with tempfile.TemporaryDirectory(prefix="pyicing-render-") as tmp:
        NotebookClient(book, kernel_name="python3", timeout=300, resources={"metadata": {"path": tmp}}).execute()
    written = []
    for cell in book.cells:
        name = cell.get("metadata", {}).get("pyicing", {}).get("figure")
        if not name:
            continue
        images = [o["data"]["image/png"] for o in cell.outputs if "image/png" in o.get("data", {})]
        if len(images) != 1:
            raise RuntimeError(f"{path.name}: the cell of figure {name!r} showed {len(images)} images, not 1")
        data = base64.b64decode(images[0])
        written.append(write_atomic(out_dir / f"{name}.png", lambda tmp, data=data: Path(tmp).write_bytes(data)))
    return written


def main() -> int:
    FIGURES.mkdir(parents=True, exist_ok=True)
    for path in sorted(EXAMPLES.glob("*.ipynb")):
        for png in render(path, FIGURES):
            print(png.relative_to(FIGURES.parent.parent))
    return 0


if __name__ == "__main__":
    sys.exit(main())
