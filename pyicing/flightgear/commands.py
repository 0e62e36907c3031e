"""``pyicing flightgear``: assemble the FlightGear aircraft folder and say how to fly it."""

from __future__ import annotations

import argparse
import shlex
from pathlib import Path

from .assemble import AIRCRAFT_NAME, assemble, default_start, fgfs_command
from .scenarios import scenario_names


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``pyicing flightgear`` to the command line's subparsers.

    Its options' defaults are those of :func:`~pyicing.flightgear.assemble.default_start`.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        What ``add_subparsers`` of the ``pyicing`` parser returned.
    """
    start = default_start()
    p = subparsers.add_parser(
        "flightgear",
        help="assemble a FlightGear aircraft folder (c208b/) from the JSBSim model",
        description=(
            f"Write OUT/{AIRCRAFT_NAME}/: the JSBSim model laid out as FlightGear's JSBSim expects it (system "
            "files in Systems/), the set file, a 3D model and thumbnail built from the model's geometry, the "
            "icing dialog, HUD and Nasal script, and the license. The start is trimmed by pyicing. Fly it with "
            f"fgfs --aircraft={AIRCRAFT_NAME} --fg-aircraft=OUT --in-air (docs/flightgear.md). The model's own "
            "files are only read."
        ),
    )
    p.add_argument("--out", default="out/flightgear", help="the folder that receives c208b/ (fgfs --fg-aircraft)")
    p.add_argument("--root", metavar="DIR", help="the JSBSim root (default: pyicing's own)")
    p.add_argument("--altitude-ft", type=float, default=start.altitude_ft, help="altitude of the trimmed start")
    p.add_argument(
        "--airspeed-kts", type=float, default=start.airspeed_kts, help="calibrated airspeed of the trimmed start"
    )
    p.add_argument("--weight-lbs", type=float, default=start.weight_lbs, help="gross weight of the start")
    p.add_argument(
        "--cg-fraction-mac", type=float, default=start.cg_fraction, help="CG of the start, fraction of the chord"
    )
    p.add_argument(
        "--scenario",
        choices=scenario_names(),
        help="start at this ICTS pushover script's trim instead (its flaps, tail ice and tab); the menu's "
        "'ICTS pushover: push' (Nasal c208b.pushover()) flies the script's push (docs/flightgear.md) "
        "(default: none, the trimmed start of the options above)",
    )
    p.set_defaults(func=_cmd_flightgear)


def _cmd_flightgear(args: argparse.Namespace) -> int:
    start = default_start().with_(
        altitude_ft=args.altitude_ft,
        airspeed_kts=args.airspeed_kts,
        weight_lbs=args.weight_lbs,
        cg_fraction=args.cg_fraction_mac,
    )
    if args.scenario is not None:
        if start != default_start():
            raise ValueError(
                "--scenario starts at its script's trim: give no --altitude-ft, --airspeed-kts, "
                "--weight-lbs or --cg-fraction-mac with it"
            )
        start = None
    done = assemble(Path(args.out), root=args.root, start=start, scenario=args.scenario)
    trim = done.start
    print(f"wrote {done.folder} ({len(done.files)} files)")
    print(
        f"start: {trim.altitude_ft:.0f} ft, {trim.calibrated_airspeed_kts:.1f} KCAS, alpha {trim.alpha_deg:.2f} deg, "
        f"elevator {trim.elevator_cmd_norm:+.4f}, power lever {trim.throttle_norm:.4f}"
    )
    print("fly it: " + shlex.join(fgfs_command(done.folder.parent, trim)))
    return 0
