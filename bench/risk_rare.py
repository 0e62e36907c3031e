"""Rare events on the airplane: brute force against subset simulation at about 1e-3, and
subset simulation at or below 1e-4 (docs/risk.md, "Rare events on the airplane").

    python bench/risk_rare.py [--brute-runs 12000] [--brute-seed 7001] [--duration-sec 25]
                              [--level 0] [--deep-level -5] [--samples 500]
                              [--subset-seeds 101 102] [--deep-seeds 201 202] [--importance-seed 0]
                              [--short-seeds 207 208] [--short-duration-sec 18] [--short-level -6]
                              [--short-samples 1000]
                              [--out /tmp/risk-rare-bench] [--brute-store DIR]

The event is ``loc_margin < level`` in the first ``--duration-sec`` of the paper's climb, every
input random from the campaign's distributions (the defaults are the documented events: E3, a
loss of control within 25 s, level 0; E4, the deep one, level -5). Brute force is a campaign (``pyicing risk
run``, its resumable store at ``<out>/brute``: a killed bench resumes it, and a store with
more runs is read, not flown again) counted below the level, with its Clopper-Pearson
interval; subset simulation (OpenTURNS, ``--samples`` runs per level) runs once per seed at
the level and at the deep level, with its log-normal interval (OpenTURNS' normal one
beside it, ``pyicing.risk.rare.log_normal_interval``); ``--importance-seed`` above 0
adds FORM + importance sampling at the level; ``--short-seeds`` (none by default: about
6,000 runs each) adds E7, the departure within the first ``--short-duration-sec`` (18 s,
``loc_margin < --short-level``, -6), by subset simulation with ``--short-samples`` runs per
level (1,000), the pre-registered runs of docs/risk.md. Prints one line per estimate (the estimate,
its 95 % interval, the runs and the wall time) and whether each subset estimate lies in
brute force's interval and brute force's in the subset's; writes ``<out>/rare.json``.
Everything runs in this process, one flight (``--workers 1``): the times are of a shared
machine unless it was quiet.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from pyicing.core.checks import finite
from pyicing.risk import rare
from pyicing.risk.campaign import Campaign, run_campaign


def _line(name: str, result, wall_sec: float) -> str:
    line = (
        f"{name:28s} P = {result.probability:.3e}  95 %: [{result.low:.3e}, {result.high:.3e}]"
        f"  runs {result.runs:6d}  {wall_sec:7.0f} s"
    )
    if "normal_interval" in result.details:  # subset simulation: OpenTURNS' normal interval beside it
        low, high = result.details["normal_interval"]
        line += f"  (OpenTURNS' normal: [{low:.3e}, {high:.3e}])"
    return line


def _timed(fn, *args, **kwargs):
    start = time.perf_counter()
    result = fn(*args, **kwargs)
    return result, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--brute-runs", type=int, default=12000)
    parser.add_argument("--brute-seed", type=int, default=7001)
    parser.add_argument("--duration-sec", type=float, default=25.0)
    parser.add_argument("--level", type=float, default=0.0)
    parser.add_argument("--deep-level", type=float, default=-5.0)
    parser.add_argument("--samples", type=int, default=500)
    parser.add_argument("--subset-seeds", type=int, nargs="*", default=[101, 102])
    parser.add_argument("--deep-seeds", type=int, nargs="*", default=[201, 202])
    parser.add_argument("--importance-seed", type=int, default=0)
    parser.add_argument("--short-seeds", type=int, nargs="*", default=[])
    parser.add_argument("--short-duration-sec", type=float, default=18.0)
    parser.add_argument("--short-level", type=float, default=-6.0)
    parser.add_argument("--short-samples", type=int, default=1000)
    parser.add_argument("--out", default="/tmp/risk-rare-bench")
    parser.add_argument("--brute-store", help="the brute-force campaign's store (default <out>/brute)")
    args = parser.parse_args()
    for level in (args.level, args.deep_level, args.short_level):
        rare.check_level(level)  # before any run
    finite("--short-duration-sec", args.short_duration_sec, positive=True)
    campaign = Campaign(runs=args.brute_runs, seed=args.brute_seed, duration_sec=args.duration_sec, chunk_size=100)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    common = {"samples": args.samples, "duration_sec": args.duration_sec}
    report: dict = {"arguments": vars(args), "estimates": []}

    def keep(name: str, result, wall_sec: float) -> None:
        print(_line(name, result, wall_sec), flush=True)
        report["estimates"].append({"name": name, "wall_sec": wall_sec, **result.as_dict()})

    store = Path(args.brute_store) if args.brute_store else out / "brute"
    run, wall = _timed(run_campaign, campaign, store)
    brute = rare.from_campaign(run.table, args.level, seed=args.brute_seed)
    keep(f"brute force, seed {args.brute_seed}", brute, wall)
    print(f"  {brute.details['events']} events of {brute.runs} runs; {len(run.computed)} chunk(s) flown now")
    for seed in args.subset_seeds:
        subset, wall = _timed(rare.estimate, "subset", seed=seed, level=args.level, **common)
        keep(f"subset, seed {seed}", subset, wall)
        inside = brute.low <= subset.probability <= brute.high
        around = subset.low <= brute.probability <= subset.high
        print(f"  subset in brute force's interval: {inside}; brute force in the subset's: {around}")
    if args.importance_seed > 0:
        importance, wall = _timed(rare.estimate, "importance", seed=args.importance_seed, level=args.level, **common)
        keep(f"importance, seed {args.importance_seed}", importance, wall)
    deep_brute = rare.from_campaign(run.table, args.deep_level, seed=args.brute_seed)
    keep("brute force at the deep level", deep_brute, 0.0)
    for seed in args.deep_seeds:
        deep, wall = _timed(rare.estimate, "subset", seed=seed, level=args.deep_level, **common)
        keep(f"subset deep, seed {seed}", deep, wall)
    short = {"samples": args.short_samples, "duration_sec": args.short_duration_sec}
    for seed in args.short_seeds:
        result, wall = _timed(rare.estimate, "subset", seed=seed, level=args.short_level, **short)
        keep(f"subset short, seed {seed}", result, wall)
        low, high = result.details["bound_interval"]
        print(f"  Au & Beck's bound: [{low:.3e}, {high:.3e}]")
    (out / "rare.json").write_text(json.dumps(report, indent=1, sort_keys=True, default=str))


if __name__ == "__main__":
    main()
