"""Writing results: where they may go, and how each file gets there whole.

Every file pyicing writes (CSVs, figures, point files, manifests, reports, generated XML)
is written to a temporary file in its own directory and moved onto its name with
``os.replace`` only once complete, so a reader sees the old file or the new one, never
half of one. Output directories are checked before any work starts.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from .errors import OutputError
from .provenance import comment_lines


def check_output_dir(out_dir: Path | str, create: bool = False) -> Path:
    """``out_dir`` made absolute, once a result can be written there: it is not an existing
    file, it is not under one, and its nearest existing folder is writable. With
    ``create`` the folder is made now; otherwise nothing is created (a run that then fails
    leaves no empty folder)."""
    directory = Path(out_dir).expanduser().absolute()
    for parent in (directory, *directory.parents):
        if parent.exists():
            if not parent.is_dir():
                what = "is a file" if parent == directory else f"lies under the file {parent}"
                raise OutputError(f"output directory {directory} {what}")
            if not os.access(parent, os.W_OK | os.X_OK):
                raise OutputError(f"output directory {directory}: {parent} is not writable")
            break
    if create:
        try:
            directory.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputError(f"output directory {directory} cannot be made: {exc.strerror or exc}") from exc
    return directory


def check_output_file(path: Path | str) -> Path:
    """``path`` made absolute, once a file can be written there (not a folder; its folder
    passes :func:`check_output_dir`)."""
    target = Path(path).expanduser().absolute()
    if target.is_dir():
        raise OutputError(f"{target} is a directory, not a file")
    check_output_dir(target.parent)
    return target


def write_atomic(path: Path | str, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp)`` on a temporary file beside ``path`` (a hidden ``.tmp``), then move it
    onto ``path``. The folder is created if needed; an OS error becomes :class:`OutputError`
    and leaves neither the temporary nor a partial ``path``."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        os.close(fd)
    except OSError as exc:
        raise OutputError(f"could not write {path}: {exc.strerror or exc}") from exc
    tmp = Path(name)
    try:
        write(tmp)
        os.replace(tmp, path)
    except OSError as exc:
        raise OutputError(f"could not write {path}: {exc.strerror or exc}") from exc
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_text(path: Path | str, text: str) -> Path:
    """``text`` (UTF-8, ``\\n`` line ends) to ``path``, atomically."""

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)

    return write_atomic(path, write)


def write_csv(path: Path | str, frame: pd.DataFrame, provenance: dict) -> Path:
    """``frame`` as CSV headed by ``provenance`` as ``# key: value`` lines (read it back
    with ``pandas.read_csv(path, comment="#")``), atomically."""

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            fh.write("".join(line + "\n" for line in comment_lines(provenance)))
            frame.to_csv(fh, index=False, lineterminator="\n")

    return write_atomic(path, write)


def write_png(path: Path | str, fig, provenance: dict, dpi: int) -> Path:
    """A matplotlib figure as PNG, ``provenance`` (JSON) in its Description, atomically."""
    metadata = {"Description": json.dumps(provenance, sort_keys=True)}
    return write_atomic(path, lambda tmp: fig.savefig(tmp, format="png", dpi=dpi, metadata=metadata))
