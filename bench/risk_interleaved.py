"""One risk run's CPU on this code against another code's, run by run in one process, and
whether their rows are equal (docs/benchmarks.md, "The risk run bit for bit, cheaper").

    git -C . worktree add /tmp/old-tree main     # or: git archive main | tar -x -C /tmp/old-tree
    python bench/risk_interleaved.py --old /tmp/old-tree [--phase climb] [--start 0] [--stop 100] [--seed 1]

The other code's package (``<old>/pyicing``) is copied to a temporary folder as
``pyicing_old`` and imported beside this one; both fly campaign ``--seed``'s samples
``--start`` .. ``--stop - 1`` of ``--phase`` in turn (ABBA: the order swapped each run, so
that neither is always first after the other's frames), each on its own resident
``RiskFlight`` (the old one on ``<old>``'s JSBSim root). Printed: the runs whose rows differ
in any column but the cost columns (value and type; NaN equal to NaN), the median and
quartiles of the per-run CPU ratios (this / old), the mean CPU of each and the ratio of the
sums. On a machine others share the ratios are what the load moves least; the times are
provisional.
"""

from __future__ import annotations

import argparse
import importlib
import math
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

# Before numpy is imported (through pyicing): one OpenBLAS thread, as bench/risk_run.py.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from pyicing.risk.campaign import COST_COLUMNS, Campaign
from pyicing.risk.flight import RiskFlight


def _same(a, b) -> bool:
    """Equal in value and type, NaN equal to NaN."""
    if type(a) is not type(b):
        return False
    if isinstance(a, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", type=Path, required=True, help="a tree of the other code (pyicing/, aircraft/)")
    parser.add_argument("--phase", default="climb")
    parser.add_argument("--start", type=int, default=0)
    parser.add_argument("--stop", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    old_root = args.old.resolve()
    if not (old_root / "pyicing" / "__init__.py").is_file() or not (old_root / "aircraft").is_dir():
        raise SystemExit(f"--old must be a tree holding pyicing/ and aircraft/, got {old_root}")
    if not 0 <= args.start < args.stop:
        raise SystemExit(f"--start and --stop must satisfy 0 <= start < stop, got {args.start}, {args.stop}")
    with tempfile.TemporaryDirectory(prefix="risk-interleaved-") as tmp:
        shutil.copytree(old_root / "pyicing", Path(tmp) / "pyicing_old", ignore=shutil.ignore_patterns("__pycache__"))
        sys.path.insert(0, tmp)
        old_flight = importlib.import_module("pyicing_old.risk.flight")
        samples = Campaign(runs=args.stop, seed=args.seed, phase=args.phase).samples(args.start, args.stop)
        old = old_flight.RiskFlight(phase=args.phase, root=old_root)
        new = RiskFlight(phase=args.phase)
        differing, cpu = [], {old: [], new: []}
        for k, sample in enumerate(samples):
            rows = {}
            for flight in (old, new) if k % 2 == 0 else (new, old):
                start = time.process_time()
                rows[flight] = flight.run(sample)
                cpu[flight].append(time.process_time() - start)
            a, b = rows[old], rows[new]
            keys = [c for c in a if c not in COST_COLUMNS]
            if keys != [c for c in b if c not in COST_COLUMNS] or not all(_same(a[c], b[c]) for c in keys):
                differing.append((args.start + k, [c for c in keys if not _same(a.get(c), b.get(c))]))
    ratios = [n / o for n, o in zip(cpu[new], cpu[old], strict=True)]
    q1, _, q3 = statistics.quantiles(ratios, n=4, method="inclusive") if len(ratios) > 1 else (ratios[0],) * 3
    print(f"{args.phase} runs {args.start}-{args.stop - 1}, campaign seed {args.seed}:")
    print(f"  rows differing (all but the cost columns): {len(differing)} of {len(samples)}")
    for run, columns in differing[:20]:
        print(f"    run {run}: {', '.join(columns)}")
    print(
        f"  CPU this / old: median {statistics.median(ratios):.3f} (quartiles {q1:.3f}-{q3:.3f}); mean"
        f" {statistics.mean(cpu[new]) * 1e3:.1f} / {statistics.mean(cpu[old]) * 1e3:.1f} ms;"
        f" the sums' ratio {sum(cpu[new]) / sum(cpu[old]):.3f} (provisional on a shared machine)"
    )


if __name__ == "__main__":
    main()
