"""Benchmarks of the icing-study workloads, measured side by side in one run.

    python bench/scale.py [--repeats 3] [--skip-map]

Prints, with medians over repeats where it says so:
  1. wall time of a 700 s climb, C208B vs JSBSim's shipped DHC-6, same loop and step
     (target ratio <= 1.2), and the C208B climb's real-time factor (target >= 500);
  2. trim time at 15,000 ft (target median <= 50 ms) and trim success over a grid of
     180 conditions: 500-20,000 ft, 90-160 KCAS, 7,000-8,750 lb, severity 0-1 (target >= 98 %);
  3. the LTI reference, 700 s at h = 0.01 s: modal recursion (pyicing.paper.lti) vs a plain
     Python loop over numpy (target >= 20x faster), with their largest difference;
  4. parallel efficiency of a 4 x 4 sweep on every core vs one core (target >= 80 %);
  5. the time of an 11 x 11 map of 700 s climbs on every core (target < 2 minutes).
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

import jsbsim
import numpy as np
from common import dhc6

from pyicing.core.errors import TrimError
from pyicing.flight.icing import Icing
from pyicing.flight.trim import TrimRequest, max_trimmed_lift_coefficient, trim
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions, lti
from pyicing.paper.lti import WING_AREA_FT2
from pyicing.studies import grid, run_climb_map

STEPS_700S = 700 * 120


def _c208b() -> jsbsim.FGFDMExec:
    model = C208B()
    trim(model, conditions.condition("table3"))
    model.set("pilot/climb/engage", 1.0)
    return model.fdm


def _climb_seconds(fdm: jsbsim.FGFDMExec) -> float:
    start = time.perf_counter()
    for _ in range(STEPS_700S):
        fdm.run()
    return time.perf_counter() - start


def bench_climb(repeats: int) -> None:
    times = {"c208b": [], "DHC6": []}
    _climb_seconds(_c208b())  # warm-up pair, not timed: caches and clocks settle
    _climb_seconds(dhc6())
    for _ in range(repeats):  # interleaved
        times["c208b"].append(_climb_seconds(_c208b()))
        times["DHC6"].append(_climb_seconds(dhc6()))
    c, d = statistics.median(times["c208b"]), statistics.median(times["DHC6"])
    print(f"1. 700 s climb: c208b {c:.2f} s, DHC6 {d:.2f} s (median of {repeats}); ratio {c / d:.3f} (target <= 1.2)")
    print(f"   real-time factor of the c208b climb: {700.0 / c:.0f}x (target >= 500x)")


def bench_trim() -> None:
    model = C208B()
    request = conditions.condition("table3")
    durations = []
    for _ in range(21):
        start = time.perf_counter()
        trim(model, request)
        durations.append(time.perf_counter() - start)
    print(f"2. trim at 15,000 ft: median {statistics.median(durations) * 1e3:.1f} ms over 21 (target <= 50 ms)")
    failures, total = [], 0
    for h in (500.0, 5000.0, 10000.0, 15000.0, 20000.0):
        for v in (90.0, 113.0, 135.0, 160.0):
            for w in (7000.0, 7875.0, 8750.0):
                for s in (0.0, 0.5, 1.0):
                    total += 1
                    m = C208B()
                    Icing(wing=s, tail=s).apply(m)
                    try:
                        trim(
                            m,
                            TrimRequest(
                                altitude_ft=h,
                                airspeed_kts=v,
                                airspeed_type="calibrated",
                                weight_lbs=w,
                                cg_fraction=0.30,
                                throttle=0.8,
                            ),
                        )
                    except TrimError as exc:
                        reason = str(exc).split("}", 2)[-1].lstrip("; ") or "no steady state"
                        cl_max = max_trimmed_lift_coefficient(
                            m, altitude_ft=h, airspeed_kts=v, airspeed_type="calibrated"
                        )
                        cl_needed = w / (m.get("aero/qbar-psf") * WING_AREA_FT2)
                        failures.append((h, v, w, s, reason, cl_needed, cl_max))
    ok = total - len(failures)
    impossible = sum(1 for *_, needed, cl_max in failures if needed > cl_max)
    print(f"   trim success: {ok}/{total} = {100.0 * ok / total:.1f} % at power lever 0.8, CG 0.30 (target >= 98 %)")
    print(
        f"   of the {len(failures)} failures, {impossible} need more lift than the airplane has (below its "
        f"stall speed: no trim exists); where a trim exists: {ok}/{total - impossible} = "
        f"{100.0 * ok / (total - impossible):.1f} %"
    )
    for h, v, w, s, reason, needed, cl_max in failures:
        print(
            f"   failed: {h:.0f} ft, {v:.0f} KCAS, {w:.0f} lb, severity {s:g}: {reason}; level flight needs "
            f"CL {needed:.3f}, the largest CL at which the moment balances is {cl_max:.3f}"
        )


def bench_lti(repeats: int) -> None:
    cond = lti.table3_condition()
    h = 0.01
    steps = int(700 / h)
    inputs = np.zeros((steps, 1))
    inputs[: int(4 / h), 0] = np.radians(-1.5)  # case 3's overshoot
    b = cond.b[:, :1]  # the elevator
    phi, gamma = lti.discretize(cond.a, b, h)

    def plain() -> np.ndarray:
        x = np.zeros(4)
        out = np.empty((steps + 1, 4))
        out[0] = x
        for k in range(steps):
            x = phi @ x + gamma @ inputs[k]
            out[k + 1] = x
        return out

    t_plain, t_modal = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        reference = plain()
        t_plain.append(time.perf_counter() - start)
        start = time.perf_counter()
        ours = lti.simulate_open_loop(cond.a, b, inputs, h)
        t_modal.append(time.perf_counter() - start)
    p, m = statistics.median(t_plain), statistics.median(t_modal)
    diff = np.max(np.abs(ours - reference))
    print(
        f"3. LTI 700 s at h = 0.01 s: plain loop {p * 1e3:.0f} ms, modal recursion {m * 1e3:.1f} ms; "
        f"{p / m:.0f}x faster (target >= 20x); largest difference {diff:.1e}"
    )


def bench_parallel() -> None:
    cores = os.cpu_count() or 1
    times = {}
    for workers in (1, cores):
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            run_climb_map(grid(4, 4), Path(tmp), duration_sec=700.0, workers=workers)
            times[workers] = time.perf_counter() - start
    efficiency = times[1] / (cores * times[cores])
    print(
        f"4. 4 x 4 sweep: 1 core {times[1]:.1f} s, {cores} cores {times[cores]:.1f} s; "
        f"parallel efficiency {100 * efficiency:.0f} % (target >= 80 %)"
    )


def bench_map() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        table = run_climb_map(grid(11, 11), Path(tmp), duration_sec=700.0).table
        elapsed = time.perf_counter() - start
    ok = int((table["status"] == "ok").sum())
    print(f"5. 11 x 11 map of 700 s climbs on {os.cpu_count()} cores: {elapsed:.0f} s, {ok}/121 ok (target < 120 s)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--skip-map", action="store_true", help="skip items 4 and 5 (minutes)")
    args = parser.parse_args()
    bench_climb(args.repeats)
    bench_trim()
    bench_lti(args.repeats)
    if not args.skip_map:
        bench_parallel()
        bench_map()


if __name__ == "__main__":
    main()
