"""Cost of one risk run and its parts (reset, trim, flight, metric), and what a campaign takes.

    python bench/risk_run.py [--runs 50] [--duration-sec 100] [--seed 2025] [--sim-rate-hz 60]
    python bench/risk_run.py --per-step [--rounds 20] [--steps 3000]

One :class:`pyicing.risk.flight.RiskFlight` (the model loaded once, as a campaign's worker
keeps it) flies ``--runs`` samples drawn for the bench alone (uniform ice on the wing, tail
and fin, asymmetry, 20 ft wind 0 .. 45 kn, turbulence seeds, the pilot's gain 0.5 .. 2 and
delay 0.2 .. 0.6 s; the campaign's own distributions are pyicing.risk.inputs'), and prints
the median and mean of each part, the run's CPU time, the flight's cost per JSBSim step,
and the time 10,000 runs of 100 s would take on 2 cores from the mean wall time and from
the mean CPU time (issue 25's target: 10 minutes). Wall times measured on a loaded machine
are provisional; CPU times are less affected by the load (not free of it: the caches are shared).

``--per-step`` decomposes the risk flight's cost per JSBSim frame against JSBSim's ``ball``
(issue 25's target: at most 1.5 times the ball), in CPU time of the process (the garbage
collector off, OpenBLAS on one thread, as bench/step_cost.py measures) in ``--rounds``
interleaved rounds (the order rotated), each timing ``--steps`` frames of:

* ``ball``: JSBSim's shipped ball in flight (15,000 ft, 113 KCAS, 120 Hz; bench/common.py);
* ``c208b``: the risk flight's own model (60 Hz, its systems included) trimmed at the clean
  calm nominal climb by a run of one pilot's sample, then bare ``fdm.run()`` frames;
* ``+ turbulence``: the same after a run of the nominal climb in moderate turbulence (20 ft
  wind 30 kn, seed 7): JSBSim's Milspec turbulence on in the bare frames;
* ``risk flight``: that turbulent sample flown by ``RiskFlight.run`` for ``--steps`` frames
  (the pilot, the recorders, the envelope monitor, the metric), less the same run of one
  pilot's sample (its reset and trim): per frame, JSBSim's step and the Python of one
  pilot's sample in three.

The medians of the per-round ratios to the ball are printed for each, and the steps between
them: the model alone, its turbulence, and the Python of the pilot's loop.
"""

from __future__ import annotations

import argparse
import gc
import os
import statistics
import time

# Before numpy is imported (through pyicing): one OpenBLAS thread, so that no idle BLAS
# thread spins on the other core and is counted in the process's CPU time.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np

from pyicing.risk.flight import COST_KEYS, CPU_KEY, SIM_RATE_HZ, RiskFlight

CAMPAIGN_RUNS, CAMPAIGN_CORES, CAMPAIGN_TARGET_SEC = 10_000, 2, 600.0


def bench_samples(runs: int, seed: int) -> list[dict]:
    """The bench's samples: ``runs`` draws from a seeded generator (not the campaign's inputs)."""
    rng = np.random.default_rng(seed)
    return [
        {
            "wing_severity": float(rng.uniform(0, 1)),
            "tail_severity": float(rng.uniform(0, 1)),
            "wing_asymmetry": float(rng.uniform(-0.3, 0.3)),
            "vertical_tail_severity": float(rng.uniform(0, 1)),
            "turbulence_w20_kt": float(rng.uniform(0, 45)),
            "turbulence_seed": int(rng.integers(0, 2**31 - 1)),
            "pilot_gain_factor": float(rng.uniform(0.5, 2.0)),
            "pilot_delay_sec": float(rng.uniform(0.2, 0.6)),
        }
        for _ in range(runs)
    ]


TURBULENT = {"turbulence_w20_kt": 30.0, "turbulence_seed": 7}  # moderate (MIL-F-8785C 3.7.3's 30 kn)


def _frames_cpu_sec(fdm, steps: int) -> float:
    """CPU seconds per frame of ``steps`` bare frames."""
    cpu = time.process_time()
    for _ in range(steps):
        fdm.run()
    return (time.process_time() - cpu) / steps


def per_step(rounds: int, steps: int) -> None:
    """The risk flight's cost per frame decomposed against the ball's (module docstring)."""
    from common import shipped_model

    ball = shipped_model("ball", 15000.0, 113.0)
    flight = RiskFlight()
    sample_sec = 1.0 / 20.0  # one pilot's sample: the run's reset and trim, three frames

    def c208b(sample: dict) -> float:
        flight.run(sample, duration_sec=sample_sec)
        return _frames_cpu_sec(flight.model.fdm, steps)

    def risk() -> float:
        cpu = time.process_time()
        flight.run(TURBULENT, duration_sec=steps / flight.sim_rate_hz)
        full = time.process_time() - cpu
        cpu = time.process_time()
        flight.run(TURBULENT, duration_sec=sample_sec)
        return (full - (time.process_time() - cpu)) / (steps - 3)

    parts = {
        "ball": lambda: _frames_cpu_sec(ball, steps),
        "c208b": lambda: c208b({}),
        "+ turbulence": lambda: c208b(TURBULENT),
        "risk flight": risk,
    }
    names = list(parts)
    cpu: dict[str, list[float]] = {name: [] for name in names}
    gc.disable()
    try:
        for rnd in range(rounds):
            shift = rnd % len(names)
            for name in names[shift:] + names[:shift]:
                cpu[name].append(parts[name]())
    finally:
        gc.enable()
    print(f"{rounds} interleaved rounds x {steps} frames, CPU time per frame (the garbage collector off):")
    previous = None
    for name in names:
        ratios = [a / b for a, b in zip(cpu[name], cpu["ball"], strict=True)]
        q1, _, q3 = statistics.quantiles(ratios, n=4, method="inclusive")
        line = (
            f"  {name:<13} {statistics.median(cpu[name]) * 1e6:6.2f} us/frame, / ball: median"
            f" {statistics.median(ratios):.3f} (quartiles {q1:.3f}-{q3:.3f})"
        )
        if previous is not None:
            steps_up = [(a - b) / c for a, b, c in zip(cpu[name], cpu[previous], cpu["ball"], strict=True)]
            line += f"; its step from {previous}: {statistics.median(steps_up):+.3f} of the ball"
        print(line)
        previous = name
    print("target: risk flight / ball <= 1.5 (issue 25)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--duration-sec", type=float, default=100.0)
    parser.add_argument("--seed", type=int, default=2025)
    parser.add_argument("--sim-rate-hz", type=int, default=SIM_RATE_HZ, help="JSBSim's rate (120: the reference)")
    parser.add_argument("--per-step", action="store_true", help="the cost per frame against the ball, decomposed")
    parser.add_argument("--rounds", type=int, default=20, help="--per-step: interleaved rounds (default 20)")
    parser.add_argument("--steps", type=int, default=3000, help="--per-step: frames per part and round (default 3000)")
    args = parser.parse_args()
    if args.per_step:
        per_step(args.rounds, args.steps)
        return
    start = time.perf_counter()
    flight = RiskFlight(sim_rate_hz=args.sim_rate_hz)
    load_sec = time.perf_counter() - start
    rows = [flight.run(sample, args.duration_sec) for sample in bench_samples(args.runs, args.seed)]
    steps = round(args.duration_sec * flight.sim_rate_hz)
    print(f"model load (once per worker): {load_sec * 1e3:.1f} ms")
    print(f"{args.runs} runs of {args.duration_sec:g} s ({steps} steps), seed {args.seed}:")
    for key in COST_KEYS:
        values = [row[key] for row in rows]
        print(
            f"  {key:<11} median {statistics.median(values) * 1e3:8.1f} ms"
            f"   mean {statistics.mean(values) * 1e3:8.1f} ms"
        )
    cpu = [row[CPU_KEY] for row in rows]
    print(f"  {CPU_KEY:<11} median {statistics.median(cpu) * 1e3:8.1f} ms   mean {statistics.mean(cpu) * 1e3:8.1f} ms")
    totals = [sum(row[k] for k in COST_KEYS) for row in rows]
    flown = [row["flight_sec"] for row in rows if row["status"] != "no_trim"]
    per_step_us = statistics.median(flown) / steps * 1e6 if flown else float("nan")
    print(
        f"  total       median {statistics.median(totals) * 1e3:8.1f} ms   mean {statistics.mean(totals) * 1e3:8.1f} ms"
    )
    print(f"  flight per step (median run): {per_step_us:.2f} us")
    statuses = {s: sum(row["status"] == s for row in rows) for s in sorted({row["status"] for row in rows})}
    print(f"  statuses {statuses}, loss of control in {sum(row['loc'] for row in rows)} of {args.runs}")
    for what, values in (("wall time", totals), ("CPU time", cpu)):
        campaign = CAMPAIGN_RUNS * statistics.mean(values) * (100.0 / args.duration_sec) / CAMPAIGN_CORES
        verdict = "met" if campaign <= CAMPAIGN_TARGET_SEC else "not met"
        print(
            f"10,000 runs of 100 s on {CAMPAIGN_CORES} cores from the mean {what}: {campaign / 60:.1f} min "
            f"(target {CAMPAIGN_TARGET_SEC / 60:.0f} min: {verdict}; no pool overhead)"
        )


if __name__ == "__main__":
    main()
