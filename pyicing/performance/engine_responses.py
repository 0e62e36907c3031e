"""Engine step responses, a feathered glide and reverse thrust of the C208B.

The command that flies the PT6A-114A in the whole airplane
(:mod:`pyicing.performance.engine_flights`: the power-lever step, reverse on the ground;
:mod:`pyicing.performance.engine_glide`: the feathered and windmilling glide), draws
their figures (:mod:`pyicing.performance.engine_figures`) and prints the numbers read off
them (docs/powerplant-validation.md, "Step responses, glide and reverse (figures)").

Run::

    python -m pyicing.performance.engine_responses --out docs/figures

writes ``engine-step.png``, ``engine-feathered-glide.png`` and ``engine-reverse.png``
(provenance in their PNG metadata, :func:`pyicing.core.outputs.write_figure`) and prints the
numbers read off them.
"""

from __future__ import annotations

import argparse
import math
import sys

from ..core.outputs import check_output_dir, write_figure
from ..core.provenance import provenance
from .engine_figures import glide_figure, reverse_figure, step_figure
from .engine_flights import (
    STEP_CONDITIONS,
    reverse_numbers,
    reverse_on_ground,
    step_response,
    step_times,
)
from .engine_glide import GLIDE_ALTITUDE_FT, best_glide_kcas, glide, glide_numbers


def run_all() -> dict:
    """Fly every manoeuvre of the figures.

    Returns
    -------
    dict
        The runs (``steps``, ``feathered``, ``windmilling``, ``reverse``), the best glide
        speed and its trimmed glide ratio, and the numbers read off each run.
    """
    steps = [step_response(h, v) for h, v in STEP_CONDITIONS]
    kcas, ratio = best_glide_kcas()
    feathered = glide(round(kcas, 1), feather=True)
    windmilling = glide(round(kcas, 1), feather=False)
    reverse = reverse_on_ground()
    return {
        "steps": steps,
        "step_numbers": [step_times(s) for s in steps],
        "best_glide_kcas": kcas,
        "best_glide_trim_ratio": ratio,
        "feathered": feathered,
        "windmilling": windmilling,
        "glide_numbers": {"feathered": glide_numbers(feathered), "windmilling": glide_numbers(windmilling)},
        "reverse": reverse,
        "reverse_numbers": reverse_numbers(reverse),
    }


def _rounded(numbers: dict) -> dict:
    return {k: round(v, 3) if isinstance(v, float) and math.isfinite(v) else v for k, v in numbers.items()}


def main(argv: list[str] | None = None) -> int:
    """Write the three figures into ``--out`` and print the numbers read off them.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (``sys.argv[1:]`` by default).

    Returns
    -------
    int
        0.
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs/figures", help="output folder (default docs/figures)")
    parser.add_argument("--dpi", type=float, default=150.0, help="PNG resolution (default 150)")
    args = parser.parse_args(argv)
    out = check_output_dir(args.out, create=True)
    results = run_all()
    common = {
        "script": "pyicing/performance/engine_responses.py",
        "command": "python -m pyicing.performance.engine_responses --out docs/figures",
    }
    step_params = {
        **common,
        "conditions": [{"altitude_ft": h, "kcas": v} for h, v in STEP_CONDITIONS],
        "numbers": [_rounded(n) for n in results["step_numbers"]],
    }
    glide_params = {
        **common,
        "altitude_ft": GLIDE_ALTITUDE_FT,
        "best_glide_kcas": round(results["best_glide_kcas"], 2),
        "numbers": {k: _rounded(v) for k, v in results["glide_numbers"].items()},
    }
    reverse_params = {**common, "numbers": _rounded(results["reverse_numbers"])}
    written = [
        write_figure(out / "engine-step.png", step_figure(results["steps"]), provenance(step_params), args.dpi),
        write_figure(
            out / "engine-feathered-glide.png",
            glide_figure(results["feathered"], results["windmilling"]),
            provenance(glide_params),
            args.dpi,
        ),
        write_figure(
            out / "engine-reverse.png", reverse_figure(results["reverse"]), provenance(reverse_params), args.dpi
        ),
    ]
    for (h, v), n in zip(STEP_CONDITIONS, results["step_numbers"], strict=True):
        print(f"step {h:,.0f} ft {v:.0f} KCAS: {_rounded(n)}")
    print(f"best glide {results['best_glide_kcas']:.2f} KCAS, trim glide ratio {results['best_glide_trim_ratio']:.3f}")
    for k, v in results["glide_numbers"].items():
        print(f"glide {k}: {_rounded(v)}")
    print(f"reverse: {_rounded(results['reverse_numbers'])}")
    for path in written:
        print(f"wrote {path} ({path.stat().st_size / 1024:.0f} KiB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
