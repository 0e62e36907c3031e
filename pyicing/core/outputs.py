"""Writing results: where they may go, and how each file gets there whole.

Every file pyicing writes (CSVs, figures, point files, manifests, reports, generated XML)
is written to a temporary file in its own directory and moved onto its name with
``os.replace`` only once complete, so a reader sees the old file or the new one, never
half of one. Output directories are checked before any work starts.
"""

from __future__ import annotations

import json
import math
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
    leaves no empty folder).

    Parameters
    ----------
    out_dir : Path or str
        The output directory (``~`` expanded).
    create : bool, optional
        Make the folder (and its parents) now; default False.

    Returns
    -------
    Path
        The directory, absolute.

    Raises
    ------
    OutputError
        It is a file or under one, its nearest existing folder is not writable, or it
        cannot be made.
    """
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
    passes :func:`check_output_dir`).

    Parameters
    ----------
    path : Path or str
        The file to be written (``~`` expanded).

    Returns
    -------
    Path
        The file's path, absolute.

    Raises
    ------
    OutputError
        It is a directory, or its folder fails :func:`check_output_dir`.
    """
    target = Path(path).expanduser().absolute()
    if target.is_dir():
        raise OutputError(f"{target} is a directory, not a file")
    check_output_dir(target.parent)
    return target


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: Path | str, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp)`` on a temporary file beside ``path`` (a hidden ``.tmp``), then move it
    onto ``path``. The folder is created if needed; an OS error becomes :class:`OutputError`
    and leaves neither the temporary nor a partial ``path``.

    Parameters
    ----------
    path : Path or str
        The file to write.
    write : callable
        Writes the whole content to the temporary file it is given.

    Returns
    -------
    Path
        ``path``.
    """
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
        # mkstemp makes the file private (0600); a result file gets the mode any new file
        # would (0666 less the umask), as open() would have given it.
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except OSError as exc:
        raise OutputError(f"could not write {path}: {exc.strerror or exc}") from exc
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_text(path: Path | str, text: str) -> Path:
    """``text`` (UTF-8, ``\\n`` line ends) to ``path``, atomically.

    Parameters
    ----------
    path : Path or str
        The file to write.
    text : str
        Its whole content.

    Returns
    -------
    Path
        ``path`` (:func:`write_atomic`).
    """

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)

    return write_atomic(path, write)


def write_csv(path: Path | str, frame: pd.DataFrame, provenance: dict) -> Path:
    """``frame`` as CSV headed by ``provenance`` as ``# key: value`` lines (read it back
    with ``pandas.read_csv(path, comment="#")``), atomically.

    Parameters
    ----------
    path : Path or str
        The CSV file to write.
    frame : pandas.DataFrame
        The table, written without its index.
    provenance : dict
        The header (:func:`pyicing.core.provenance.provenance`; a nested dict's keys
        are written as ``key.subkey``).

    Returns
    -------
    Path
        ``path`` (:func:`write_atomic`).
    """

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            fh.write("".join(line + "\n" for line in comment_lines(provenance)))
            frame.to_csv(fh, index=False, lineterminator="\n")

    return write_atomic(path, write)


FIGURE_FORMATS = ("png", "svg", "pdf")  # the formats :func:`write_figure` writes, by file suffix
DEFAULT_DPI = 300  # print quality (a PNG's pixels; the raster parts of an SVG or PDF)


def figure_file_name(stem: str, fmt: str) -> str:
    """``stem`` with the suffix of figure format ``fmt`` (one of :data:`FIGURE_FORMATS`;
    another raises ``ValueError`` before anything is drawn).

    Parameters
    ----------
    stem : str
        The file name, any suffix of which is replaced.
    fmt : str
        The figure format: png, svg or pdf.

    Returns
    -------
    str
        The file name with ``.fmt``.
    """
    if fmt not in FIGURE_FORMATS:
        raise ValueError(f"figure format must be one of {', '.join(FIGURE_FORMATS)}, got {fmt!r}")
    return str(Path(stem).with_suffix(f".{fmt}"))


def figure_metadata(fmt: str, provenance: dict) -> dict:
    """``provenance`` (JSON) as the metadata matplotlib's ``savefig`` writes into a ``fmt`` file.

    PNG: a ``Description`` text chunk. SVG: the Dublin Core ``<dc:description>`` of its
    ``<metadata>``. PDF: the document information's ``Subject``, with ``Keywords`` naming
    it. SVG and PDF carry no date, so a figure of the same run is the same file.

    Parameters
    ----------
    fmt : str
        One of :data:`FIGURE_FORMATS`.
    provenance : dict
        The run's provenance (:func:`pyicing.core.provenance.provenance`).

    Returns
    -------
    dict
        ``metadata=`` for :meth:`matplotlib.figure.Figure.savefig`.
    """
    text = json.dumps(provenance, sort_keys=True)
    if fmt == "png":
        return {"Description": text}
    if fmt == "svg":
        return {"Description": text, "Date": None}
    if fmt == "pdf":
        return {"Subject": text, "Keywords": "pyicing provenance (JSON in Subject)", "CreationDate": None}
    raise OutputError(f"figure format must be one of {', '.join(FIGURE_FORMATS)}, got {fmt!r}")


def write_figure(path: Path | str, fig, provenance: dict, dpi: float = DEFAULT_DPI) -> Path:
    """A matplotlib figure to ``path`` in the format its suffix names (png, svg or pdf), with
    ``provenance`` in the file's metadata (:func:`figure_metadata`), atomically.

    Parameters
    ----------
    path : Path or str
        The file; its suffix chooses the format.
    fig : matplotlib.figure.Figure
        The figure.
    provenance : dict
        Stored as JSON in the file's metadata.
    dpi : int
        Resolution: a PNG's pixels per inch (an SVG's or PDF's raster parts).

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    OutputError
        For another suffix, a ``dpi`` that is not a positive number, or an OS error.
    """
    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    if fmt not in FIGURE_FORMATS:
        raise OutputError(f"{path}: a figure's suffix must be one of .{', .'.join(FIGURE_FORMATS)}")
    if isinstance(dpi, bool) or not isinstance(dpi, int | float) or not (math.isfinite(dpi) and dpi > 0):
        raise OutputError(f"dpi must be a positive number, got {dpi!r}")
    metadata = figure_metadata(fmt, provenance)
    return write_atomic(path, lambda tmp: fig.savefig(tmp, format=fmt, dpi=dpi, metadata=metadata))
