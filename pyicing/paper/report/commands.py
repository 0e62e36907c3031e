"""`pyicing reproduce`: the command line of the report."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from ...studies.commands import add_figure_options
from .run import QUICK_END_SEC, run_all
from .table import metrics
from .targets import targets
from .writers import check_out_dir, summary_text, write_report


def register(subparsers) -> None:
    """Add ``reproduce`` to the ``pyicing`` command's subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The subparsers of the ``pyicing`` parser.
    """
    p = subparsers.add_parser(
        "reproduce",
        help="run the paper's cases in JSBSim and the LTI reference; write a report",
        description="Run the paper's cases in JSBSim and the LTI reference; write report.md, "
        "one CSV per run and Figs. 4-7. Progress goes to stderr; stdout gets the verdict, the summary "
        "of the targets and the report's path.",
    )
    p.add_argument("--out", default="out", help="output directory (report.md, figures, CSVs)")
    p.add_argument("--quick", action="store_true", help=f"cut every case at {QUICK_END_SEC:.0f} s (a smoke test)")
    add_figure_options(p)
    p.set_defaults(func=reproduce)


def reproduce(args: argparse.Namespace) -> int:
    """Run everything, write the report into ``args.out`` and print its summary and path.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``out``, ``quick``, ``figure_format`` and ``dpi``.

    Returns
    -------
    int
        The exit status, 0.
    """
    out = check_out_dir(Path(args.out))  # before any computation: a bad --out fails at once
    start = time.perf_counter()

    def progress(message: str) -> None:
        print(f"[{time.perf_counter() - start:6.1f} s] {message}", file=sys.stderr, flush=True)

    results = run_all(quick=args.quick, progress=progress)
    path = write_report(results, out, args.figure_format, args.dpi)
    progress(f"wrote {path}")
    rows = metrics(results)
    print(summary_text(rows, targets(rows)))
    print(f"full report: {path}")
    print(f"figures and CSVs: {out}")
    return 0
