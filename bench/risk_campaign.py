"""The risk campaign's throughput: N runs on the local process pool and on a Dask LocalCluster.

    python bench/risk_campaign.py [--runs 10000] [--workers 2] [--chunk-size 50] [--model analytic|jsbsim]
                                  [--duration-sec 100] [--seed 1] [--out /tmp/risk-campaign-bench]
                                  [--on both|pool|dask]

Runs the same campaign into fresh stores, on a pool of ``--workers`` processes and on a
LocalCluster of as many single-thread workers (``--on``: both, the default, or one), and
prints for each the wall time (start-up included), the runs per second, the median and
mean of the flights' cost parts (reset, trim, flight, metric; wall time, from the table),
the runs' CPU time (from the table's ``cpu_sec``) and, with both, whether the two tables
are identical (every column but the cost columns, wall and CPU times, bit for bit). The
issue's target: 10,000 runs of 100 s in at most 10 minutes on 2 cores:
``python bench/risk_campaign.py --model jsbsim --runs 10000 --workers 2 --on pool`` flies
them (the pool alone: the Dask run would double the time; its table is the same).

Where the pool's wall time goes beyond the runs' CPU time spread on the cores (the pool's
account): the parent's CPU time (sampling the inputs, the JSON round trip of the rows, the
Parquet chunk written and read back, the table), the workers' CPU time outside the runs
(from the children's ``getrusage``: start-up, model load, pickling), the time to the first
chunk written (the start-up and one chunk) and from the first worker idle to the end (the
last chunks' tail, when one core has no chunk left), from the chunk files' times. ``--model analytic`` flies the
stand-in (no airplane: it measures the campaign's own overhead); ``jsbsim`` needs
``pyicing.risk.flight.RiskFlight``.
"""

from __future__ import annotations

import argparse
import resource
import shutil
import time
from pathlib import Path

import pandas as pd

from pyicing.risk.campaign import COST_COLUMNS, Campaign, default_flight, deterministic, run_campaign
from pyicing.risk.flight import CPU_KEY


def _flight(model: str):
    if model == "analytic":
        from pyicing.risk.standin import AnalyticFlight

        return AnalyticFlight
    return default_flight()


def _children_cpu_sec() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _timed(campaign, out: Path, flight, **where) -> tuple[float, pd.DataFrame, dict]:
    """Wall time, table, and the account: parent's and workers' CPU, the chunks' write times."""
    shutil.rmtree(out, ignore_errors=True)
    children, parent = _children_cpu_sec(), time.process_time()
    start_wall, start = time.time(), time.perf_counter()
    run = run_campaign(campaign, out, flight=flight, **where)
    wall = time.perf_counter() - start
    account = {"parent_cpu_sec": time.process_time() - parent, "workers_cpu_sec": _children_cpu_sec() - children}
    written = sorted(path.stat().st_mtime - start_wall for path in (out / "points").glob("chunk-*.parquet"))
    account["first_chunk_sec"] = written[0] if written else float("nan")
    account["last_chunk_sec"] = written[-1] if written else float("nan")
    return wall, run.table, account


def _print_parts(table: pd.DataFrame, runs: int, workers: int, account: dict | None, wall: float) -> None:
    parts = {c: (float(table[c].median()), float(table[c].mean())) for c in COST_COLUMNS if c in table}
    print(
        "    cost per run, median / mean, ms: "
        + ", ".join(f"{k} {m * 1e3:.1f} / {a * 1e3:.1f}" for k, (m, a) in parts.items())
    )
    if CPU_KEY not in table:
        return
    cpu_sec = float(table[CPU_KEY].sum())
    print(
        f"    the runs' CPU time: {cpu_sec:.1f} s, {cpu_sec / runs * 1e3:.1f} ms per run (mean); spread on"
        f" {workers} cores: {cpu_sec / workers:.1f} s; 10,000 runs from it: {cpu_sec * 10000 / runs / workers:.0f} s"
    )
    if account is None:
        return
    if workers == 1:  # one worker: the runs flown in this process (run_campaign starts no pool)
        print(
            f"    the account: this process's CPU {account['parent_cpu_sec']:.1f} s, of which"
            f" {account['parent_cpu_sec'] - cpu_sec:.1f} s outside the runs (inputs, rows, Parquet, table)"
        )
        return
    outside = account["workers_cpu_sec"] - cpu_sec
    print(
        f"    the pool's account: the workers' CPU {account['workers_cpu_sec']:.1f} s ({outside:.1f} s outside the"
        f" runs: start-up, model load, pickling), the parent's {account['parent_cpu_sec']:.1f} s; first chunk"
        f" written at {account['first_chunk_sec']:.1f} s, last at {account['last_chunk_sec']:.1f} s of {wall:.1f} s;"
        f" a core idle (or shared with other processes) {workers * wall - account['workers_cpu_sec']:.1f} core-s"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--chunk-size", type=int, default=50)
    parser.add_argument("--model", choices=("analytic", "jsbsim"), default="analytic")
    parser.add_argument("--duration-sec", type=float, default=100.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default="/tmp/risk-campaign-bench")
    parser.add_argument("--on", choices=("both", "pool", "dask"), default="both", help="where to fly (default both)")
    args = parser.parse_args()
    campaign = Campaign(runs=args.runs, seed=args.seed, chunk_size=args.chunk_size, duration_sec=args.duration_sec)
    flight = _flight(args.model)
    out = Path(args.out)
    print(
        f"{args.runs} runs of {args.duration_sec:g} s, {args.model}, chunks of {args.chunk_size},"
        f" {args.workers} workers",
        flush=True,
    )
    tables = {}
    if args.on in ("both", "pool"):
        pool_sec, tables["pool"], account = _timed(campaign, out / "pool", flight, workers=args.workers)
        print(f"  pool:  {pool_sec:8.1f} s  {args.runs / pool_sec:8.1f} runs/s (worker start-up included)")
        _print_parts(tables["pool"], args.runs, args.workers, account, pool_sec)
        projected = pool_sec * 10000 / args.runs
        verdict = "met" if projected <= 600.0 else "not met"
        print(
            f"  10,000 runs on the pool: {projected:.0f} s{'' if args.runs == 10000 else ' (projected)'}"
            f" against 600 s: {verdict}",
            flush=True,
        )
    if args.on in ("both", "dask"):
        from distributed import Client, LocalCluster

        start = time.perf_counter()
        local = {"n_workers": args.workers, "threads_per_worker": 1, "processes": True, "dashboard_address": ":0"}
        with LocalCluster(**local) as cluster, Client(cluster) as client:
            cluster_sec = time.perf_counter() - start
            dask_sec, tables["dask"], _ = _timed(campaign, out / "dask", flight, scheduler=client)
        print(
            f"  dask:  {dask_sec:8.1f} s  {args.runs / dask_sec:8.1f} runs/s"
            f" (+ {cluster_sec:.1f} s to start the LocalCluster)"
        )
        _print_parts(tables["dask"], args.runs, args.workers, None, dask_sec)
    if len(tables) == 2:
        identical = deterministic(tables["pool"]).equals(deterministic(tables["dask"]))
        print(f"  tables identical (but the cost columns): {identical}")


if __name__ == "__main__":
    main()
