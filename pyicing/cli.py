"""Command line: ``pyicing trim``, ``pyicing linear``, ``pyicing derive``."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from . import conditions
from .cases import reset_file_text
from .errors import PyicingError
from .icing import PRESETS, Icing
from .linearize import LONGITUDINAL_INPUTS, LONGITUDINAL_STATES, linearize
from .modal import longitudinal_modes
from .model import C208B
from .paper import load_paper_reference
from .reference import paper_linear_model, paper_modes_fc1
from .trim import TrimResult, trim

_TRIM_ROWS = (
    ("altitude_ft", "altitude", "ft", "{:.0f}"),
    ("true_airspeed_kts", "true airspeed", "kn", "{:.2f}"),
    ("calibrated_airspeed_kts", "calibrated airspeed", "kn", "{:.2f}"),
    ("qbar_psf", "dynamic pressure", "lb/ft^2", "{:.2f}"),
    ("weight_lbs", "weight", "lb", "{:.0f}"),
    ("cg_fraction", "CG", "cbar", "{:.3f}"),
    ("alpha_deg", "alpha", "deg", "{:.3f}"),
    ("theta_deg", "theta", "deg", "{:.3f}"),
    ("gamma_deg", "gamma", "deg", "{:.3f}"),
    ("elevator_deg", "elevator (TE down +)", "deg", "{:.3f}"),
    ("throttle_norm", "power lever", "0..1", "{:.4f}"),
    ("shaft_power_hp", "shaft power", "shp", "{:.1f}"),
    ("thrust_lbs", "thrust", "lbf", "{:.1f}"),
    ("CL", "CL", "-", "{:.4f}"),
    ("CD", "CD", "-", "{:.4f}"),
    ("rate_of_climb_fpm", "rate of climb", "ft/min", "{:.1f}"),
)


def format_trim(result: TrimResult, paper: dict | None = None) -> str:
    paper = paper or {}
    lines = [f"{'quantity':<24}{'unit':<10}{'pyicing':>12}{'paper':>10}"]
    for key, label, unit, fmt in _TRIM_ROWS:
        ref = paper.get(key)
        ref_text = f"{ref:>10.3f}" if ref is not None else f"{'':>10}"
        lines.append(f"{label:<24}{unit:<10}{fmt.format(getattr(result, key)):>12}{ref_text}")
    return "\n".join(lines)


def _matrix_lines(
    title: str, ours: np.ndarray, paper: np.ndarray, rows: Sequence[str], cols: Sequence[str]
) -> list[str]:
    lines = [title, f"{'':<8}" + "".join(f"{c:>30}" for c in cols)]
    lines.append(f"{'':<8}" + "".join(f"{'pyicing':>10}{'paper':>10}{'diff %':>10}" for _ in cols))
    for i, r in enumerate(rows):
        cells = []
        for j in range(len(cols)):
            o, p = ours[i, j], paper[i, j]
            diff = f"{100.0 * (o - p) / abs(p):>10.1f}" if p != 0 else f"{'':>10}"
            cells.append(f"{o:>10.4f}{p:>10.4f}{diff}")
        lines.append(f"{r:<8}" + "".join(cells))
    return lines


def format_linear(name: str, ours, paper) -> str:
    lines = _matrix_lines(
        f"A matrix at {name} (x = [u ft/s, alpha rad, q rad/s, theta rad])",
        ours.A,
        paper.A,
        LONGITUDINAL_STATES,
        LONGITUDINAL_STATES,
    )
    lines.append("")
    lines += _matrix_lines(
        "B matrix (u = [delta_e rad, delta_T]; our delta_T is the power lever 0..1, "
        "the paper's is not normalised: not compared)",
        ours.B,
        paper.B,
        LONGITUDINAL_STATES,
        LONGITUDINAL_INPUTS,
    )
    lines.append("")
    ours_m, paper_m = longitudinal_modes(ours.A), longitudinal_modes(paper.A)
    printed = paper_modes_fc1() if name == "FC1" else None
    header = f"{'mode':<14}{'':<10}{'pyicing':>22}{'paper Appendix':>22}"
    if printed:
        header += f"{'paper Eq. (11)-(12)':>22}"
    lines += ["Modes", header]
    for key in ("short_period", "phugoid"):
        o, p = ours_m.get(key), paper_m.get(key)
        if o is None or p is None:
            lines.append(f"{key:<14} (not an oscillatory pair in one of the models)")
            continue
        prefix = "short_period" if key == "short_period" else "phugoid"
        rows = [
            (
                "eigenvalue",
                f"{o.eigenvalue.real:.4f}+/-{o.eigenvalue.imag:.4f}j",
                f"{p.eigenvalue.real:.4f}+/-{p.eigenvalue.imag:.4f}j",
                printed and f"{printed[prefix + '_real']:.3f}+/-{printed[prefix + '_imag']:.2f}j",
            ),
            (
                "wn rad/s",
                f"{o.natural_frequency_rad_sec:.4f}",
                f"{p.natural_frequency_rad_sec:.4f}",
                printed and f"{printed[prefix + '_wn_rad_sec']:.2f}",
            ),
            (
                "zeta",
                f"{o.damping_ratio:.4f}",
                f"{p.damping_ratio:.4f}",
                printed and f"{printed[prefix + '_zeta']:.3f}",
            ),
        ]
        for label, a, b, c in rows:
            line = f"{key:<14}{label:<10}{a:>22}{b:>22}"
            if printed:
                line += f"{c:>22}"
            lines.append(line)
    return "\n".join(lines)


def _cmd_trim(args: argparse.Namespace) -> int:
    if args.condition:
        kwargs = conditions.condition(args.condition)
        paper = conditions.PAPER_TRIM.get(args.condition)
    else:
        missing = [n for n in ("altitude_ft", "airspeed_kts", "weight_lbs", "cg") if getattr(args, n) is None]
        if missing:
            raise SystemExit(
                f"pyicing trim: give --condition or all of {', '.join('--' + m.replace('_', '-') for m in missing)}"
            )
        kwargs = {
            "altitude_ft": args.altitude_ft,
            "airspeed_kts": args.airspeed_kts,
            "airspeed_type": args.airspeed_type,
            "weight_lbs": args.weight_lbs,
            "cg_fraction": args.cg,
        }
        paper = None
    for key in ("gamma_deg", "rate_of_climb_fpm", "throttle"):
        value = getattr(args, key)
        if value is not None:
            for other in ("gamma_deg", "rate_of_climb_fpm", "throttle"):
                kwargs.pop(other, None)
            kwargs[key] = value
    if not any(k in kwargs for k in ("gamma_deg", "rate_of_climb_fpm", "throttle")):
        kwargs["gamma_deg"] = 0.0
    icing = _icing_from_args(args)
    result = trim(C208B(), **kwargs)
    print(format_trim(result, paper))
    if not icing.is_clean:
        iced_model = C208B()
        icing.apply(iced_model)
        iced = trim(iced_model, **kwargs)
        print()
        print(format_trim_change(result, iced, icing, _paper_case(icing)))
    if args.reset_file:
        write_reset_file(args.reset_file, result, kwargs)
        print(f"\nwrote {args.reset_file}; a script flying it sets, in its <run> section:")
        print(f'  <property value="{result.elevator_cmd_norm!r}">fcs/elevator-cmd-norm</property>')
        print(f'  <property value="{result.throttle_norm!r}">fcs/throttle-cmd-norm</property>')
        print(f'  <property value="{result.weight_lbs!r}">loading/gross-weight-lbs</property>')
        print(f'  <property value="{result.cg_fraction!r}">loading/cg-fraction-mac</property>')
    return 0


def _icing_from_args(args: argparse.Namespace) -> Icing:
    if args.icing and (args.wing is not None or args.tail is not None):
        raise ValueError("give either --icing PRESET or --wing/--tail severities, not both")
    if args.icing:
        return Icing.preset(args.icing)
    return Icing(wing=args.wing or 0.0, tail=args.tail or 0.0)


def _paper_case(icing: Icing) -> dict | None:
    """The paper's case with this icing, if there is one (case 1 full, case 2 distributed)."""
    ref = load_paper_reference()
    for key in ("case1", "case2"):
        case = ref[key]
        if (icing.wing, icing.tail) == (case["wing_severity"], case["tail_severity"]):
            return case
    return None


def format_trim_change(clean: TrimResult, iced: TrimResult, icing: Icing, case: dict | None) -> str:
    """Clean and iced trims side by side, with the paper's published change where it has one."""
    paper = {}
    if case is not None:
        paper = {
            "alpha_deg": case["alpha_increase_deg"],
            "CD": case["drag_increase"],
            "rate_of_climb_fpm": case["initial_climb_rate_iced_fpm"] - case["initial_climb_rate_clean_fpm"],
        }
    title = f"Icing: wing {icing.wing:g}, tail {icing.tail:g}" + (f" ({case['label']})" if case else "")
    lines = [title, f"{'quantity':<24}{'unit':<10}{'clean':>12}{'iced':>12}{'change':>12}{'paper change':>14}"]
    for key, label, unit, fmt in _TRIM_ROWS:
        if key in ("altitude_ft", "weight_lbs", "cg_fraction"):
            continue
        a, b = getattr(clean, key), getattr(iced, key)
        ref = paper.get(key)
        ref_text = f"{ref:>14.4g}" if ref is not None else f"{'':>14}"
        lines.append(f"{label:<24}{unit:<10}{fmt.format(a):>12}{fmt.format(b):>12}{fmt.format(b - a):>12}{ref_text}")
    return "\n".join(lines)


def write_reset_file(path: str, result: TrimResult, request: dict) -> None:
    """A JSBSim initialization file holding a trim point (controls go in the script)."""
    # XML comments may not hold "--", so the request is written as key = value pairs.
    asked = ", ".join(f"{k} = {v}" for k, v in request.items())
    comment = f"""
  Trim point written by pyicing trim ({asked}):
  {result.weight_lbs:.0f} lb at {result.cg_fraction:.3f} cbar, power lever {result.throttle_norm:.6f},
  elevator command {result.elevator_cmd_norm:.6f} ({result.elevator_deg:.4f} deg),
  rate of climb {result.rate_of_climb_fpm:.2f} ft/min. A script using it sets those controls and the
  loading (loading/gross-weight-lbs, loading/cg-fraction-mac) in its <run> section.
"""
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(reset_file_text(result, request, "c208b trim", comment))


def _cmd_linear(args: argparse.Namespace) -> int:
    model = C208B()
    point = trim(model, **conditions.condition(args.condition))
    ours = linearize(model, point)
    print(
        f"Trim at {args.condition}: alpha {point.alpha_deg:.3f} deg, elevator {point.elevator_deg:.3f} deg, "
        f"power lever {point.throttle_norm:.4f}\n"
    )
    print(format_linear(args.condition, ours, paper_linear_model(args.condition)))
    icing = _icing_from_args(args)
    if not icing.is_clean:
        icing.apply(model)
        iced = linearize(model, point)  # the same flight state: no re-trim (Eq. 16-17)
        print()
        print(format_icing_derivatives(ours, iced, icing))
    return 0


_DERIVATIVES = (
    ("X_u", "A", (0, 0), None),
    ("X_alpha", "A", (0, 1), None),
    ("Z_alpha", "A", (1, 1), "CZalpha"),
    ("Z_q", "A", (1, 2), "CZq"),
    ("M_alpha", "A", (2, 1), "Cmalpha"),
    ("M_q", "A", (2, 2), "Cmq"),
    ("X_de", "B", (0, 0), None),
    ("Z_de", "B", (1, 0), "CZde"),
    ("M_de", "B", (2, 0), "Cmde"),
)
F_ICE = {"CZalpha": -0.10, "CZq": -0.014, "CZde": -0.095, "Cmalpha": -0.099, "Cmq": -0.035, "Cmde": -0.10}


def derivative_value(sys, matrix: str, index: tuple[int, int], label: str) -> float:
    value = getattr(sys, matrix)[index]
    # Z_q: the A entry is (U + Z_q)/(U - Z_alphadot); its aerodynamic part is the entry less 1.
    return value - 1.0 if label == "Z_q" else value


def format_icing_derivatives(clean, iced, icing: Icing) -> str:
    lines = [
        f"Icing: wing {icing.wing:g}, tail {icing.tail:g}; derivatives at the same flight state "
        "(Z_q is its A entry less the kinematic 1)",
        f"{'derivative':<12}{'clean':>12}{'iced':>12}{'ratio':>10}{'1+eta f (Table 1, eta equal)':>30}",
    ]
    for label, matrix, index, key in _DERIVATIVES:
        a = derivative_value(clean, matrix, index, label)
        b = derivative_value(iced, matrix, index, label)
        expected = ""
        if key and icing.wing == icing.tail:
            expected = f"{1.0 + icing.wing * F_ICE[key]:.4f}"
        lines.append(f"{label:<12}{a:>12.5f}{b:>12.5f}{b / a:>10.4f}{expected:>30}")
    lines += ["", f"{'mode':<14}{'':<10}{'clean':>12}{'iced':>12}{'change':>12}"]
    cm, im = longitudinal_modes(clean.A), longitudinal_modes(iced.A)
    for key in ("short_period", "phugoid"):
        if key in cm and key in im:
            for label, attr in (("wn rad/s", "natural_frequency_rad_sec"), ("zeta", "damping_ratio")):
                a, b = getattr(cm[key], attr), getattr(im[key], attr)
                lines.append(f"{key:<14}{label:<10}{a:>12.4f}{b:>12.4f}{b - a:>12.4f}")
    return "\n".join(lines)


def _cmd_derive(args: argparse.Namespace) -> int:
    from .derivation import adopt, empty_inertias

    m = adopt()
    f1, f2 = m.implied
    print("Nondimensional derivatives implied by the Appendix (per rad; q, alphadot hats use cbar/2V)")
    print(f"{'quantity':<26}{'FC1':>12}{'FC2':>12}")
    for key in (
        "Iyy_slugft2",
        "CLde",
        "CLq_h",
        "a_h",
        "elevator_effectiveness",
        "CLalpha",
        "CLalpha_wf",
        "CLq_wf",
        "Cmalpha_ref",
        "Cmalpha_wf",
        "CDalpha",
        "CDde",
        "CL1",
        "CD1_from_Xu",
    ):
        print(f"{key:<26}{getattr(f1, key):>12.5g}{getattr(f2, key):>12.5g}")
    print("\nAdopted (written into aircraft/c208b/c208b.xml)")
    for key, value in m.__dict__.items():
        if key in ("geometry", "implied"):
            continue
        text = ", ".join(f"{v:.5g}" for v in value) if isinstance(value, tuple) else f"{value:.5g}"
        print(f"{key:<26}{text:>24}")
    print(f"{'CL0_wf at zero wing angle':<26}{m.CL0_wf_wing_angle:>24.5g}")
    print(f"{'wing incidence i_W, rad':<26}{math.radians(m.geometry.wing_incidence_deg):>24.5g}")
    print(f"{'cm_tail factor -l_H/cbar':<26}{-m.geometry.tail_arm_chords:>24.5g}")
    print(f"{'eta_H S_H / S':<26}{m.geometry.tail_volume_area_ratio:>24.5g}")
    print(f"{'downwash gradient':<26}{m.geometry.downwash_gradient:>24.5g}")
    print("\nMass properties")
    for key, value in empty_inertias(m).items():
        print(f"{key:<26}{value:>24.5g}")
    return 0


def _cmd_run(args: argparse.Namespace) -> int:
    from .cases import CASES, run_script

    out = Path(args.out)
    overrides = {}
    for item in args.set or []:
        name, sep, value = item.partition("=")
        if not sep:
            raise ValueError(f"--set takes NAME=VALUE, got {item!r}")
        overrides[name.strip()] = float(value)
    script = CASES[args.target].script if args.target in CASES else args.target
    data = run_script(script, out, properties=overrides)
    print(f"wrote {out} ({len(data)} rows to {data['time_sec'].iloc[-1]:.1f} s: {', '.join(data.columns)})")
    return 0


def _cmd_reproduce(args: argparse.Namespace) -> int:
    import time

    from .reproduce import run_all, write_report

    start = time.perf_counter()

    def progress(message: str) -> None:
        print(f"[{time.perf_counter() - start:6.1f} s] {message}", file=sys.stderr, flush=True)

    results = run_all(quick=args.quick, progress=progress)
    path = write_report(results, Path(args.out))
    progress(f"wrote {path}")
    print(path.read_text(encoding="utf-8"))
    return 0


def _run_with_progress(points, args: argparse.Namespace, duration_sec: float, **options):
    """run_sweep with a progress bar on the terminal (the library itself prints nothing)."""
    from tqdm import tqdm

    from .sweep import run_sweep

    bar = tqdm(total=len(points), unit="point", file=sys.stderr)

    def progress(done: int, total: int) -> None:
        bar.n = done
        bar.refresh()

    try:
        return run_sweep(
            points,
            Path(args.out),
            duration_sec=duration_sec,
            workers=args.workers,
            scheduler=args.scheduler,
            progress=progress,
            **options,
        )
    finally:
        bar.close()


def _cmd_sweep(args: argparse.Namespace) -> int:
    from .sweep import grid, plot_maps

    table = _run_with_progress(grid(args.wing_steps, args.tail_steps), args, args.duration)
    plot_maps(table[table["status"] == "ok"], Path(args.out) / "severity-maps.png")
    failed = table[table["status"] != "ok"]
    print(f"{len(table)} points in {Path(args.out) / 'sweep.csv'}; {len(failed)} not ok")
    for _, row in failed.iterrows():
        print(f"  wing {row.wing_severity:g} tail {row.tail_severity:g}: {row.status}: {row.message}")
    return 0


def _cmd_overshoot(args: argparse.Namespace) -> int:
    from .sweep import OVERSHOOT_COLUMNS, largest_safe_overshoot, overshoot_grid, overshoot_point, plot_envelope

    points = overshoot_grid(args.sizes, args.durations, args.severities, args.surfaces)
    table = _run_with_progress(
        points,
        args,
        args.run_time,
        point_function=overshoot_point,
        columns=OVERSHOOT_COLUMNS,
        table_name="overshoot.csv",
    )
    plot_envelope(table, Path(args.out) / "overshoot-envelope.png")
    envelope = largest_safe_overshoot(table)
    envelope.to_csv(Path(args.out) / "largest-safe-overshoot.csv", index=False)
    print(envelope.to_string(index=False))
    return 0


def _add_icing_options(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("icing (prints clean and iced side by side)")
    group.add_argument(
        "--icing", choices=tuple(PRESETS), help="a preset: the paper's case 1 'full', case 2 'distributed'"
    )
    group.add_argument("--wing", type=float, help="wing-fuselage severity, 0 (clean) .. 1 (fully iced)")
    group.add_argument("--tail", type=float, help="horizontal-tail severity, 0 .. 1")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pyicing", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p_trim = sub.add_parser("trim", help="trim the airplane and print the trim table")
    p_trim.add_argument("--condition", choices=conditions.NAMES, help="a named condition of the paper")
    p_trim.add_argument("--altitude-ft", type=float)
    p_trim.add_argument("--airspeed-kts", type=float)
    p_trim.add_argument("--airspeed-type", choices=("true", "calibrated", "equivalent"), default="true")
    p_trim.add_argument("--weight-lbs", type=float)
    p_trim.add_argument("--cg", type=float, help="CG as a fraction of the reference chord")
    group = p_trim.add_mutually_exclusive_group()
    group.add_argument("--gamma-deg", type=float, help="flight-path angle (power lever solved for)")
    group.add_argument("--rate-of-climb-fpm", type=float, help="rate of climb (power lever solved for)")
    group.add_argument("--throttle", type=float, help="power lever 0..1 (flight path solved for)")
    p_trim.add_argument("--reset-file", help="also write the trim point as a JSBSim reset (initialize) file")
    _add_icing_options(p_trim)
    p_trim.set_defaults(func=_cmd_trim)

    p_lin = sub.add_parser("linear", help="linearize at FC1 or FC2 and compare with the paper's Appendix")
    p_lin.add_argument("--condition", choices=("FC1", "FC2"), default="FC1")
    _add_icing_options(p_lin)
    p_lin.set_defaults(func=_cmd_linear)

    p_rep = sub.add_parser("reproduce", help="run the paper's cases in JSBSim and the LTI reference; write a report")
    p_rep.add_argument("--out", default="out", help="output directory (report.md, figures, CSVs)")
    p_rep.add_argument("--quick", action="store_true", help="cut every case at 60 s (a smoke test)")
    p_rep.set_defaults(func=_cmd_reproduce)

    p_sw = sub.add_parser("sweep", help="map the case-1 climb over wing x tail severity (parallel, resumable)")
    p_sw.add_argument("--wing-steps", type=int, default=11)
    p_sw.add_argument("--tail-steps", type=int, default=11)
    p_sw.add_argument("--duration", type=float, default=700.0, help="climb duration, s")
    p_sw.add_argument("--out", default="out/sweep", help="output directory (points/, sweep.csv, maps)")
    p_sw.add_argument("--workers", type=int, help="local processes (default: every core)")
    p_sw.add_argument("--scheduler", help="a Dask scheduler address, to run on a cluster")
    p_sw.set_defaults(func=_cmd_sweep)

    p_ov = sub.add_parser("overshoot", help="overcontrol envelope: elevator overshoot x duration x severity")
    p_ov.add_argument(
        "--sizes",
        type=float,
        nargs="+",
        default=[-1, -2, -3, -4, -5, -6, -7, -8, -9, -10],
        help="overshoots, deg (nose up negative)",
    )
    p_ov.add_argument("--durations", type=float, nargs="+", default=[1.0, 2.0, 4.0], help="held for, s")
    p_ov.add_argument("--severities", type=float, nargs="+", default=[0.0, 0.25, 0.5, 0.75, 1.0])
    p_ov.add_argument("--surfaces", choices=("both", "wing", "tail"), default="both")
    p_ov.add_argument("--run-time", type=float, default=30.0, help="seconds flown per point")
    p_ov.add_argument("--out", default="out/overshoot")
    p_ov.add_argument("--workers", type=int)
    p_ov.add_argument("--scheduler", help="a Dask scheduler address")
    p_ov.set_defaults(func=_cmd_overshoot)

    p_run = sub.add_parser("run", help="run a case or any JSBSim script and write its CSV")
    p_run.add_argument("target", help="a case (e.g. case1-iced) or a script path below the JSBSim root")
    p_run.add_argument("--out", default="out", help="directory for the CSV")
    p_run.add_argument("--set", action="append", metavar="NAME=VALUE", help="set a model property after loading")
    p_run.set_defaults(func=_cmd_run)

    p_der = sub.add_parser("derive", help="print the derivation of the model's longitudinal coefficients")
    p_der.set_defaults(func=_cmd_derive)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except (PyicingError, ValueError, FileNotFoundError) as exc:
        print(f"pyicing {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
