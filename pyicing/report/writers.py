"""Writing the report: report.md, one CSV per run and the figures, each written to a
temporary name beside its target and moved into place only once complete."""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from ..errors import OutputError
from ..provenance import comment_lines
from . import drag_climb
from .figures import DPI, FIGURES, figure
from .notes import NOTES
from .rows import Row, cell, fmt
from .run import QUICK_END_SEC
from .table import metrics
from .targets import Target, targets

CSV_GROUPS = ("jsbsim", "lti")  # the runs written as CSVs, as <case>-<group>.csv


def check_out_dir(out_dir: Path | str) -> Path:
    """Make sure ``out_dir`` is, or can be made, a writable directory, before any work.

    Raises
    ------
    OutputError
        ``out_dir`` is a file, lies under a file, or cannot be created or written.
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise OutputError(f"output directory {out} is an existing file, not a directory")
    for parent in out.parents:
        if parent.exists():
            if not parent.is_dir():
                raise OutputError(f"output directory {out} is under {parent}, a file, not a directory")
            break
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / f".pyicing-write-check-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise OutputError(f"output directory {out} cannot be written: {exc.strerror or exc}") from None
    return out


def _atomic(path: Path, write: Callable[[Path], None]) -> None:
    """``write`` a temporary file beside ``path``; move it onto ``path`` once complete."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_csv(frame: pd.DataFrame, path: Path, prov: dict) -> None:
    """``frame`` as CSV, headed by ``prov`` as '# key: value' lines."""

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            fh.write("".join(line + "\n" for line in comment_lines(prov)))
            frame.to_csv(fh, index=False, lineterminator="\n")

    _atomic(path, write)


def write_png(fig, path: Path, prov: dict) -> None:
    """``fig`` as PNG with ``prov`` (JSON) as its Description."""
    metadata = {"Description": json.dumps(prov, sort_keys=True)}
    _atomic(path, lambda tmp: fig.savefig(tmp, format="png", dpi=DPI, metadata=metadata))


def write_text(text: str, path: Path) -> None:
    _atomic(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def report_text(results: dict, rows: list[Row], judged: list[Target]) -> str:
    """report.md: the table, the targets, the figures, drag against climb, the notes."""
    quick = f" **Quick run: cases cut at {QUICK_END_SEC:.0f} s.**" if results["quick"] else ""
    lines = [
        "# pyicing reproduce",
        "",
        "Lampton & Valasek (2007) against the pyicing JSBSim model and the LTI reference (the paper's method"
        " reconstructed, `pyicing/lti.py`)." + quick,
        "",
        "Provenance (the CSVs start with the same lines; the figures hold them as PNG metadata):",
        "",
        "```text",
        *comment_lines(results["provenance"]),
        "```",
        "",
        "| quantity | unit | paper | pyicing JSBSim | pyicing LTI | JSBSim - paper | note |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        diff = r.jsbsim - r.paper if (r.jsbsim is not None and r.paper is not None) else None
        lines.append(
            f"| {cell(r.quantity)} | {r.unit} | {fmt(r.paper)} | {fmt(r.jsbsim)} | {fmt(r.lti)} | "
            f"{fmt(diff)} | {cell(r.note)} |"
        )
    lines += [
        "",
        "## The issue's targets",
        "",
        f"{sum(t.met for t in judged)} of {len(judged)} met. Each missed one is explained in the notes below.",
        "",
        "| quantity | model | target | value | met |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {cell(t.quantity)} | {'JSBSim' if t.side == 'jsbsim' else 'LTI'} | {t.goal} | {fmt(t.value)} | "
        f"{'yes' if t.met else '**no**'} |"
        for t in judged
    ]
    lines += ["", "## Figures", ""] + [f"![{title}]({name})" for name, title, _ in FIGURES]
    lines += ["", drag_climb.SECTION.rstrip("\n"), "", "## Notes", "", NOTES]
    return "\n".join(lines) + "\n"


def write_report(results: dict, out_dir: Path | str) -> Path:
    """Write the CSVs, the figures and report.md of ``results`` into ``out_dir``.

    Returns
    -------
    Path
        report.md.
    """
    out = check_out_dir(out_dir)
    prov = results["provenance"]
    for group in CSV_GROUPS:
        for name, data in results[group].items():
            write_csv(data, out / f"{name}-{group}.csv", data.attrs.get("provenance", prov))
    for name, title, runs in FIGURES:
        write_png(figure(results, runs, title), out / name, prov)
    rows = metrics(results)
    path = out / "report.md"
    write_text(report_text(results, rows, targets(rows)), path)
    return path
