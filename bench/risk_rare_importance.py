"""Importance sampling on the airplane against brute force (docs/risk.md, "Importance sampling").

    python bench/risk_rare_importance.py --brute-store /tmp/lead/rr/brute \\
        --results 25:/tmp/riskis-401 25:/tmp/riskis-402 18:/tmp/riskis-403 18:/tmp/riskis-404

Each ``--results T:DIR`` is the output directory of one ``pyicing risk rare --method
importance-mixture --duration-sec T ...`` run (its ``rare.json``); the brute force is a campaign
store of 25 s runs (``pyicing risk run --duration-sec 25``; the documented one: seed 7001,
12,000 runs). At 25 s its counts below each level are the store's; at 18 s its 40 lowest
25 s margins are flown again for 18 s (a run's margin over 18 s is at least its margin over
25 s, so every other run's 18 s margin is at least the 40th's: the counts are exact below it,
and a level above it is refused). For every level of every run it prints the
importance-sampling estimate and interval, brute force's count, estimate and Clopper-Pearson
interval, whether each estimate lies in the other's interval, and the two-sided Poisson
probability of brute force's count given the importance-sampling estimate (brute force's
noise: its counts are small); then the weight diagnostics. Writes ``--out`` (JSON).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import poisson

from pyicing.risk.flight import KEYS, RiskFlight
from pyicing.risk.probabilities import interval

WORST = 40  # the brute force's lowest 25 s margins flown again for the shorter exposure


def _poisson_two_sided(count: int, expected: float) -> float:
    low, high = poisson.cdf(count, expected), poisson.sf(count - 1, expected)
    return float(min(1.0, 2.0 * min(low, high)))


def _short_margins(table: pd.DataFrame, duration_sec: float) -> tuple[np.ndarray, float]:
    worst = table.nsmallest(WORST, "loc_margin")
    flight = RiskFlight("climb")
    margins = [
        flight.run({k: (int(r[k]) if k == "turbulence_seed" else float(r[k])) for k in KEYS}, duration_sec)[
            "loc_margin"
        ]
        for _, r in worst.iterrows()
    ]
    return np.array(margins, dtype=float), float(worst["loc_margin"].max())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--brute-store", type=Path, required=True, help="a campaign store of 25 s runs")
    parser.add_argument("--results", nargs="+", required=True, metavar="T:DIR")
    parser.add_argument("--out", type=Path, default=Path("/tmp/risk-rare-importance.json"))
    args = parser.parse_args()
    runs = []
    for spec in args.results:
        duration, _, folder = spec.partition(":")
        runs.append((float(duration), json.loads((Path(folder) / "rare.json").read_text())))
    table = pd.read_parquet(args.brute_store / "campaign.parquet")
    n = len(table)
    short: dict[float, tuple[np.ndarray, float]] = {}
    start = time.process_time()
    rows = []
    for duration, result in runs:
        if duration != 25.0 and duration not in short:
            short[duration] = _short_margins(table, duration)
        levels = [{**result, "level": result["details"]["level"], "weights": result["details"]["weights"]}]
        levels += result["details"]["levels"]
        for entry in levels:
            level = float(entry["level"])
            if duration == 25.0:
                count = int(np.sum(table["loc_margin"].to_numpy() < level))
            else:
                margins, floor = short[duration]
                if not level <= floor:
                    raise SystemExit(f"level {level} is above the {duration:g} s counts' floor {floor:.4f}")
                count = int(np.sum(margins < level))
            low, high = interval(count, n)
            p = float(entry["probability"])
            row = {
                "duration_sec": duration,
                "seed": result["seed"],
                "level": level,
                "probability": p,
                "low": float(entry["low"]),
                "high": float(entry["high"]),
                "brute_count": count,
                "brute_runs": n,
                "brute_probability": count / n,
                "brute_low": float(low),
                "brute_high": float(high),
                "is_in_brute": bool(low <= p <= high),
                "brute_in_is": bool(entry["low"] <= count / n <= entry["high"]),
                "poisson_two_sided": _poisson_two_sided(count, n * p),
                "weights": entry["weights"],
            }
            rows.append(row)
            w = row["weights"]
            agree = f"IS in brute {'yes' if row['is_in_brute'] else 'NO'}"
            agree += f", brute in IS {'yes' if row['brute_in_is'] else 'NO'}"
            print(
                f"{duration:4g} s seed {row['seed']} level {level:+6.2f}:"
                f" IS {p:.3e} [{row['low']:.3e}, {row['high']:.3e}]"
                f"  brute {count:3d}/{n} {count / n:.3e} [{low:.3e}, {high:.3e}]  {agree}"
                f"  Poisson p {row['poisson_two_sided']:.2f}  events {w['events']}"
                f" (effective {w['effective_events']:.1f}, outside {w['events_outside_components']})"
            )
    args.out.write_text(json.dumps(rows, indent=1))
    print(f"processor time {time.process_time() - start:.0f} s; {args.out}")


if __name__ == "__main__":
    main()
