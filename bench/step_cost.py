"""Per-step cost of the C208B against JSBSim's shipped DHC-6, measured side by side.

    python bench/step_cost.py [--steps 20000] [--repeats 5]

Both airplanes fly from an in-flight initial condition with the same loop and step
(1/120 s); the script prints the median wall time per step of each and their ratio
(the model issue's target: C208B / DHC6 <= 1).
"""

from __future__ import annotations

import argparse
import statistics
import time

import jsbsim
from common import dhc6

from pyicing.flight.trim import trim
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions


def _c208b() -> jsbsim.FGFDMExec:
    model = C208B()
    trim(model, conditions.condition("table3"))
    return model.fdm


def _time_steps(fdm: jsbsim.FGFDMExec, steps: int) -> float:
    start = time.perf_counter()
    for _ in range(steps):
        fdm.run()
    return (time.perf_counter() - start) / steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    results: dict[str, list[float]] = {"c208b": [], "DHC6": []}
    for _ in range(args.repeats):  # interleaved, so both see the same machine state
        for name, make in (("c208b", _c208b), ("DHC6", dhc6)):
            results[name].append(_time_steps(make(), args.steps))
    med = {k: statistics.median(v) for k, v in results.items()}
    for name, value in med.items():
        print(f"{name:<6} median {value * 1e6:8.2f} us/step over {args.repeats} x {args.steps} steps")
    print(f"ratio c208b / DHC6 = {med['c208b'] / med['DHC6']:.3f}  (target <= 1)")


if __name__ == "__main__":
    main()
