"""Coverage of the rare-event 95 % intervals on the analytic stand-in, whose P is exact
(docs/risk.md, "Coverage of the subset intervals" and "Importance sampling").

    python bench/risk_rare_coverage.py --probability 1e-3 --samples 500 --first-seed 2001 --repetitions 200
    python bench/risk_rare_coverage.py --probability 1e-4 --samples 500 --first-seed 1001 --repetitions 200
    python bench/risk_rare_coverage.py --method importance-mixture --shape departure \
        --probability 1e-4 --samples 2000 --first-seed 4001 --repetitions 200

With ``--method importance-mixture`` each repetition is one ``importance.estimate`` (the
``departure`` proposal) on the stand-in of ``--shape``; it counts OpenTURNS' intervals holding
the exact value, and prints the estimates' mean against the exact value (unbiased: within a
few standard errors) and the weight diagnostics' range.

Each repetition is one ``rare.estimate("subset", ...)`` at its own seed on the stand-in with
``P(LOC) = Phi(-beta)``; it counts how many of OpenTURNS' normal intervals, the log-normal
ones (the result's) and Au & Beck's bound intervals hold the exact value, and on which side
the others miss. Writes one JSON line per repetition to ``--out`` (default
``/tmp/risk-rare-coverage-<P>-<N>-<seed>.jsonl``) and prints the counts and the processor time.
"""

from __future__ import annotations

import argparse
import json
import time
from functools import partial
from pathlib import Path

from scipy.stats import norm

from pyicing.risk import importance, rare
from pyicing.risk.standin import AnalyticFlight, exact_probability


def _count(intervals, exact: float) -> str:
    below = sum(exact < low for low, _ in intervals)
    above = sum(exact > high for _, high in intervals)
    return f"{len(intervals) - below - above} hold it (the exact value below {below}, above {above})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--probability", type=float, default=1e-3)
    parser.add_argument("--samples", type=int, default=500)
    parser.add_argument("--first-seed", type=int, default=2001)
    parser.add_argument("--repetitions", type=int, default=200)
    parser.add_argument("--out")
    parser.add_argument("--method", choices=("subset", importance.METHOD), default="subset")
    parser.add_argument("--shape", choices=("ice", "departure"), default="ice", help="the stand-in's weights")
    args = parser.parse_args()
    if not 0.0 < args.probability < 0.5:
        raise SystemExit(f"--probability must be in (0, 0.5), got {args.probability!r}")
    beta = float(-norm.ppf(args.probability))
    flight = partial(AnalyticFlight, beta=beta, shape=args.shape)
    exact = exact_probability(beta)
    if args.method == importance.METHOD:
        _importance(args, flight, exact)
        return
    out = Path(args.out or f"/tmp/risk-rare-coverage-{args.probability:g}-{args.samples}-{args.first_seed}.jsonl")
    intervals: dict[str, list] = {"normal": [], "log-normal": [], "bound": []}
    start = time.process_time()
    with out.open("w") as f:
        for seed in range(args.first_seed, args.first_seed + args.repetitions):
            r = rare.estimate("subset", samples=args.samples, seed=seed, flight=flight)
            row = {
                "seed": seed,
                "probability": r.probability,
                "normal": r.details["normal_interval"],
                "log-normal": [r.low, r.high],
                "bound": r.details["bound_interval"],
                "levels": r.details["levels"],
                "runs": r.runs,
            }
            for name in intervals:
                intervals[name].append(row[name])
            f.write(json.dumps(row) + "\n")
    print(f"P = {exact:.3g}, {args.samples} runs per level, seeds {args.first_seed}-{seed}:")
    for name, rows in intervals.items():
        print(f"  {name:10s} intervals: {_count(rows, exact)}")
    print(f"  processor time {time.process_time() - start:.0f} s; {out}")


def _importance(args, flight, exact: float) -> None:
    import numpy as np

    out = Path(args.out or f"/tmp/risk-rare-coverage-is-{args.probability:g}-{args.samples}-{args.first_seed}.jsonl")
    rows = []
    start = time.process_time()
    with out.open("w") as f:
        for seed in range(args.first_seed, args.first_seed + args.repetitions):
            r = importance.estimate(samples=args.samples, seed=seed, flight=flight)
            row = {"seed": seed, "probability": r.probability, "interval": [r.low, r.high], **r.details["weights"]}
            rows.append(row)
            f.write(json.dumps(row) + "\n")
    p = np.array([r["probability"] for r in rows])
    print(f"P = {exact:.3g}, importance sampling ({args.shape} stand-in), {args.samples} runs,", end=" ")
    print(f"seeds {args.first_seed}-{seed}:")
    print(f"  OpenTURNS' intervals: {_count([r['interval'] for r in rows], exact)}")
    se = p.std(ddof=1) / np.sqrt(p.size)
    print(f"  mean estimate {p.mean():.4g} (exact {exact:.4g}; {(p.mean() - exact) / se:+.2f} standard errors)")
    for key in ("events", "effective_events", "largest_event_weight_share", "events_outside_components"):
        values = [r[key] for r in rows if r[key] is not None]
        print(f"  {key}: {min(values):.3g} .. {max(values):.3g}")
    print(f"  processor time {time.process_time() - start:.0f} s; {out}")


if __name__ == "__main__":
    main()
