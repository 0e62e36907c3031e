"""`pyicing reproduce`: the command line of the report."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from .run import QUICK_END_SEC, run_all
from .writers import check_out_dir, write_report


def register(subparsers) -> None:
    """Add ``reproduce`` to the ``pyicing`` command's subparsers."""
    p = subparsers.add_parser(
        "reproduce",
        help="run the paper's cases in JSBSim and the LTI reference; write a report",
        description="Run the paper's cases in JSBSim and the LTI reference; write report.md, "
        "one CSV per run and Figs. 4-7. Progress goes to stderr, the report to stdout.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument("--out", default="out", help="output directory (report.md, figures, CSVs)")
    p.add_argument("--quick", action="store_true", help=f"cut every case at {QUICK_END_SEC:.0f} s (a smoke test)")
    p.set_defaults(func=reproduce)


def reproduce(args: argparse.Namespace) -> int:
    """Run everything, write the report into ``args.out`` and print it."""
    out = check_out_dir(Path(args.out))  # before any computation: a bad --out fails at once
    start = time.perf_counter()

    def progress(message: str) -> None:
        print(f"[{time.perf_counter() - start:6.1f} s] {message}", file=sys.stderr, flush=True)

    results = run_all(quick=args.quick, progress=progress)
    path = write_report(results, out)
    progress(f"wrote {path}")
    print(path.read_text(encoding="utf-8"))
    return 0
