"""The maneuver estimate of two codes measured interleaved in one process (issue 22, decision 3).

    python bench/identify_ab.py --old ../main [--cases 40] [--turbulence none light moderate]
                                [--seed 7] [--sensor-grade research]

``--old`` is another checkout of pyicing (its ``pyicing/`` package and its model's folders): its
package is copied into a temporary folder as ``pyicing_old`` (the package's imports are relative)
beside links to that checkout's ``aircraft/``, ``engine/``, ``systems/`` and ``scripts/`` (its own
JSBSim root), and imported beside this checkout's ``pyicing``. Per turbulence level, ``--cases``
cases of ``bench/identify.py`` (the same draws from ``--seed``) are flown once by this checkout
with the clean baseline segment, then calibrated and identified by each code in turn against its
own calibration (``bench/identify.py --baseline``'s estimate: the calibration's fit excluded from the
time), the order alternating between cases; ``time.process_time`` around ``identify_maneuver``
alone. Prints per level and code the estimate's processor time (median, worst, sum) and the
accuracy columns (error RMS, location, within 2 and 3 sigma), then how far the two codes' estimates
and sigmas differ, and in how many cases the location and the method kept are the same. The
machine's other load moves the seconds, not the ratios as much: measure on a quiet machine.
"""

from __future__ import annotations

import argparse
import importlib
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import identify as bench  # bench/identify.py: its cases

import pyicing.identify as new_identify
from pyicing.identify import Maneuver, locate, simulate_experiment

MODEL_FOLDERS = ("aircraft", "engine", "systems", "scripts")


def _old_package(checkout: Path, folder: Path):
    """The other checkout's ``pyicing.identify``, imported as ``pyicing_old.identify``."""
    if not (checkout / "pyicing" / "__init__.py").is_file():
        raise SystemExit(f"--old {checkout}: no pyicing package there")
    shutil.copytree(checkout / "pyicing", folder / "pyicing_old", ignore=shutil.ignore_patterns("__pycache__"))
    for name in MODEL_FOLDERS:
        (folder / name).symlink_to((checkout / name).resolve(), target_is_directory=True)
    sys.path.insert(0, str(folder))
    return importlib.import_module("pyicing_old.identify")


def _estimate(package, case: dict) -> tuple[float, tuple, str, str]:
    """One code's calibration (not timed) and estimate (timed): seconds, (wing, tail, sigmas), location, method."""
    calibration = importlib.import_module(package.__name__ + ".calibration")
    rate = importlib.import_module(package.__name__ + ".equation_error").default_evaluation_rate_hz
    fitted = calibration.calibrate(
        case["baseline"], evaluation_rate_hz=rate(case["baseline"]), derivatives=calibration.DERIVATIVES
    )
    started = time.process_time()
    result = package.identify_maneuver(case["measurements"], baseline=fitted)
    seconds = time.process_time() - started
    return (
        seconds,
        (result.wing.severity, result.tail.severity, result.wing.sigma, result.tail.sigma),
        result.location,
        result.method,
    )


def _accuracy(rows: list[dict], code: str) -> str:
    estimates = np.array([r[code][1] for r in rows])
    truth = np.array([(r["wing"], r["tail"]) for r in rows])
    errors, sigmas = estimates[:, :2] - truth, estimates[:, 2:]
    seconds = np.array([r[code][0] for r in rows])
    located = np.mean([r[code][2] == locate(r["wing"], r["tail"]) for r in rows])
    within2, within3 = (np.abs(errors) <= 2 * sigmas).mean(axis=0), (np.abs(errors) <= 3 * sigmas).mean(axis=0)
    rms = np.sqrt((errors**2).mean(axis=0))
    return (
        f"{code}: median {np.median(seconds):.3f} s, worst {seconds.max():.3f} s, sum {seconds.sum():.2f} s; "
        f"RMS {rms[0]:.4f} / {rms[1]:.4f}, location {100 * located:.1f} %, within 2 sigma {100 * within2[0]:.1f} / "
        f"{100 * within2[1]:.1f} %, within 3 sigma {100 * within3[0]:.1f} / {100 * within3[1]:.1f} %"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--old", type=Path, required=True, help="another pyicing checkout (its package and model)")
    parser.add_argument("--cases", type=int, default=40, help="cases per level (default 40)")
    parser.add_argument("--turbulence", nargs="+", default=["light"], help="levels (default light)")
    parser.add_argument("--seed", type=int, default=7, help="seed of the cases (default 7, a development seed)")
    parser.add_argument("--sensor-grade", default="research", help="sensor grade (default research)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="pyicing-ab-") as tmp:
        old_identify = _old_package(args.old.resolve(), Path(tmp))
        for level in args.turbulence:
            rows = []
            for i, point in enumerate(bench.cases(args.cases, [level], args.seed)):
                flown = simulate_experiment(
                    point.wing,
                    point.tail,
                    maneuver=Maneuver(),
                    turbulence=level,
                    sensor_grade=args.sensor_grade,
                    seed=point.seed,
                    baseline=True,
                )
                case = {"measurements": flown.measurements, "baseline": flown.baseline}
                row = {"wing": point.wing, "tail": point.tail}
                order = (("old", old_identify), ("new", new_identify))
                for code, package in order[::-1] if i % 2 else order:
                    row[code] = _estimate(package, case)
                rows.append(row)
                print(f"{level} {i:3d} old {row['old'][0]:.3f} s new {row['new'][0]:.3f} s {row['new'][3]}", flush=True)
            old_sum, new_sum = (sum(r[c][0] for r in rows) for c in ("old", "new"))
            change = np.array([np.abs(np.subtract(r["old"][1], r["new"][1])) for r in rows]).max(axis=0)
            print(f"{level}, {len(rows)} cases, seed {args.seed}:")
            print("  " + _accuracy(rows, "old"))
            print("  " + _accuracy(rows, "new"))
            print(
                f"  old / new summed {old_sum / new_sum:.2f}x; largest change of the wing, tail estimate "
                f"{change[0]:.4f}, {change[1]:.4f}, of their sigma {change[2]:.4f}, {change[3]:.4f}; "
                f"location the same in {sum(r['old'][2] == r['new'][2] for r in rows)}, "
                f"method in {sum(r['old'][3] == r['new'][3] for r in rows)}; "
                f"identical in {sum(r['old'][1] == r['new'][1] for r in rows)}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
