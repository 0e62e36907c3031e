"""Writing the report: report.md, one CSV per run and the figures, each written to a
temporary name beside its target and moved into place only once complete."""

from __future__ import annotations

from pathlib import Path

from ..outputs import check_output_dir, write_csv, write_png, write_text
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
    """The report's folder, checked and made before any computation (a bad ``--out``
    fails at once, not after the cases)."""
    return check_output_dir(out_dir, create=True)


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
            write_csv(out / f"{name}-{group}.csv", data, data.attrs.get("provenance", prov))
    for name, title, runs in FIGURES:
        write_png(out / name, figure(results, runs, title), prov, DPI)
    rows = metrics(results)
    path = out / "report.md"
    write_text(path, report_text(results, rows, targets(rows)))
    return path
