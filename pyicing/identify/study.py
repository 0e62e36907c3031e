"""The identification study: accuracy of the maneuver-based estimator against turbulence level,
sensor grade, maneuver type and true ice distribution (docs/identify-study.md).

A point is one simulated identification flight (:func:`~pyicing.identify.experiment.simulate_experiment`)
identified by :func:`~pyicing.identify.maneuver.identify_maneuver`: a turbulence level
(``none``, ``light``, ``moderate``, ``severe``), a sensor grade (``research``,
``production``), a maneuver shape (``doublet``, ``3-2-1-1``) and a true ice distribution
(wing, tail) drawn uniformly on [0, 1]^2. Case ``i`` of a study has the same true
distribution and the same experiment seed at every level, grade and maneuver (a paired
design: the same turbulence realization and sensor draws meet every estimator setting),
both drawn from the study's ``seed``. Per point it records the estimates, their sigmas and
95 % intervals, the errors, whether each interval holds the truth, whether each error is
within 2 sigma, and whether the location (clean / wing only / tail only / both, threshold
0.2) is right.

It runs on the generic resumable study runner (:mod:`pyicing.studies.runner`, a local
process pool or a Dask cluster; one file per point, a killed study resumes, the table is
the same bit for bit whichever ran it). The store is keyed on the study's parameters
(amplitude, method, seed), the model's XML and pyicing's code: a store of an older
estimator is refused, ``fresh=True`` (``--fresh``) sets it aside.

Rerun: ``pyicing identify-study --cases 20 --out out/identify-study`` (every
option: ``--help``); :func:`register` adds the same as ``pyicing identify-study``.
"""

from __future__ import annotations

import argparse
import functools
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ..core.errors import TrimError, finite
from ..core.outputs import DEFAULT_DPI, check_output_dir, figure_file_name, write_csv, write_figure
from ..studies.commands import add_figure_options
from ..studies.runner import Study, StudyRun, run_study
from ..studies.store import Column
from .commands import seed_text
from .experiment import simulate_experiment
from .maneuver import METHODS, SHAPES, Maneuver, identify_maneuver
from .result import LOCATION_THRESHOLD, locate
from .sensors import GRADES
from .turbulence import LEVELS

TURBULENCE_LEVELS = tuple(LEVELS)  # none, light, moderate, severe
SENSOR_GRADES = tuple(GRADES)  # research, production
MANEUVERS = tuple(SHAPES)  # doublet, 3-2-1-1
DEFAULT_CASES = 20
DEFAULT_SEED = 20261215
DEFAULT_AMPLITUDE_DEG = Maneuver().amplitude_deg
MAX_SEED = 2**32 - 1
FIGURE_DPI = 150  # the command's figures, as before (write_figures, from Python, defaults to DEFAULT_DPI)

COLUMNS = (
    Column("case", float),
    Column("turbulence", str),
    Column("sensor_grade", str),
    Column("maneuver", str),
    Column("seed", float),
    Column("true_wing_severity", float),
    Column("true_tail_severity", float),
    Column("wing_severity", float),
    Column("tail_severity", float),
    Column("wing_error", float),
    Column("tail_error", float),
    Column("wing_sigma", float),
    Column("tail_sigma", float),
    Column("wing_ci_low", float),
    Column("wing_ci_high", float),
    Column("tail_ci_low", float),
    Column("tail_ci_high", float),
    Column("wing_in_interval", bool),
    Column("tail_in_interval", bool),
    Column("wing_within_2sigma", bool),
    Column("tail_within_2sigma", bool),
    Column("true_location", str),
    Column("location", str),
    Column("location_right", bool),
    Column("method", str),
    Column("converged", bool),
    Column("evaluations", float),
    Column("status", str),
    Column("message", str),
)
RESULT_COLUMNS = tuple(c.name for c in COLUMNS)


@dataclass(frozen=True)
class IdentifyPoint:
    """One flight of the study: its settings, its true ice and the experiment's seed."""

    turbulence: str
    sensor_grade: str
    maneuver: str
    case: int
    wing: float
    tail: float
    seed: int

    def __post_init__(self) -> None:
        for name, value, allowed in (
            ("turbulence", self.turbulence, TURBULENCE_LEVELS),
            ("sensor_grade", self.sensor_grade, SENSOR_GRADES),
            ("maneuver", self.maneuver, MANEUVERS),
        ):
            if value not in allowed:
                raise ValueError(f"{name} must be one of {', '.join(allowed)}, got {value!r}")
        for name, value in (("case", self.case), ("seed", self.seed)):
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ValueError(f"{name} must be a whole number >= 0, got {value!r}")
        finite("wing severity", self.wing, bounds=(0.0, 1.0))
        finite("tail severity", self.tail, bounds=(0.0, 1.0))

    @property
    def key(self) -> str:
        return f"{self.turbulence}_{self.sensor_grade}_{self.maneuver}_{self.case:04d}"


def _choices(name: str, values: Sequence[str], allowed: tuple[str, ...]) -> tuple[str, ...]:
    values = tuple(values)
    if not values:
        raise ValueError(f"give at least one {name}")
    unknown = [v for v in values if v not in allowed]
    if unknown:
        raise ValueError(f"unknown {name} {unknown}; the choices are {', '.join(allowed)}")
    if len(set(values)) != len(values):
        raise ValueError(f"a {name} is repeated in {list(values)}")
    return values


def _whole(name: str, value, low: int, high: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < low:
        raise ValueError(f"{name} must be a whole number >= {low}, got {value!r}")
    if high is not None and value > high:
        raise ValueError(f"{name} must be at most {high}, got {value!r}")
    return int(value)


def true_distributions(cases: int, seed: int = DEFAULT_SEED) -> list[tuple[float, float, int]]:
    """Case ``i``'s (wing, tail, experiment seed): the severities uniform on [0, 1]^2 and the
    experiment's seed, both from ``seed`` (a case's values do not depend on how many cases
    are drawn, so a larger study keeps the smaller one's cases)."""
    cases = _whole("cases", cases, 1)
    seed = _whole("seed", seed, 0, MAX_SEED)
    out = []
    for child in np.random.SeedSequence(seed).spawn(cases):
        rng = np.random.default_rng(child)
        wing, tail = rng.uniform(0.0, 1.0, size=2)
        experiment_seed = int(rng.integers(0, 2**31 - 1))
        out.append((float(wing), float(tail), experiment_seed))
    return out


def study_grid(
    cases: int = DEFAULT_CASES,
    *,
    turbulence: Sequence[str] = TURBULENCE_LEVELS,
    sensor_grades: Sequence[str] = SENSOR_GRADES,
    maneuvers: Sequence[str] = MANEUVERS,
    seed: int = DEFAULT_SEED,
) -> list[IdentifyPoint]:
    """Turbulence x sensor grade x maneuver x ``cases`` true distributions (case fastest);
    every value is checked before any point is made."""
    levels = _choices("turbulence level", turbulence, TURBULENCE_LEVELS)
    grades = _choices("sensor grade", sensor_grades, SENSOR_GRADES)
    shapes = _choices("maneuver", maneuvers, MANEUVERS)
    draws = true_distributions(cases, seed)
    return [
        IdentifyPoint(level, g, shape, i, wing, tail, s)
        for level in levels
        for g in grades
        for shape in shapes
        for i, (wing, tail, s) in enumerate(draws)
    ]


def parameters(amplitude_deg: float = DEFAULT_AMPLITUDE_DEG, method: str = "auto", seed: int = DEFAULT_SEED) -> dict:
    """The study-wide parameters (they key the store): every maneuver's amplitude, the
    estimator's method, the seed of the true distributions."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    amplitude = finite("amplitude_deg", amplitude_deg)
    for shape in MANEUVERS:
        Maneuver(shape, amplitude)  # checks the amplitude against each shape
    return {"amplitude_deg": amplitude, "method": method, "seed": _whole("seed", seed, 0, MAX_SEED)}


def maneuver_of(point: IdentifyPoint, params: dict) -> Maneuver:
    """The maneuver a point flies: its shape at the study's amplitude, the shape's default
    duration, 10 s recorded."""
    return Maneuver(point.maneuver, params["amplitude_deg"])


def identify_point(point: IdentifyPoint, params: dict, context=None) -> dict:
    """Fly and identify one point; never raises for a physical failure (no trim: ``failed``).
    A bad ``params`` is refused (``ValueError``) before the flight, by the study's own check."""
    params = parameters(**params)
    out = dict.fromkeys(RESULT_COLUMNS, math.nan)
    out.update(
        case=float(point.case),
        turbulence=point.turbulence,
        sensor_grade=point.sensor_grade,
        maneuver=point.maneuver,
        seed=float(point.seed),
        true_wing_severity=point.wing,
        true_tail_severity=point.tail,
        true_location=locate(point.wing, point.tail),
        location="",
        method="",
        message="",
    )
    for flag in ("wing_in_interval", "tail_in_interval", "wing_within_2sigma", "tail_within_2sigma"):
        out[flag] = False
    out.update(location_right=False, converged=False)
    try:
        experiment = simulate_experiment(
            point.wing,
            point.tail,
            maneuver=maneuver_of(point, params),
            turbulence=point.turbulence,
            sensor_grade=point.sensor_grade,
            seed=point.seed,
        )
        result = identify_maneuver(experiment.measurements, method=params["method"])
    except (TrimError, ValueError) as exc:
        out.update(status="failed", message=str(exc)[:500])
        return out
    for surface, true, estimate in (("wing", point.wing, result.wing), ("tail", point.tail, result.tail)):
        error = estimate.severity - true
        out.update(
            {
                f"{surface}_severity": estimate.severity,
                f"{surface}_error": error,
                f"{surface}_sigma": estimate.sigma,
                f"{surface}_ci_low": estimate.ci_low,
                f"{surface}_ci_high": estimate.ci_high,
                f"{surface}_in_interval": bool(estimate.ci_low <= true <= estimate.ci_high),
                f"{surface}_within_2sigma": bool(abs(error) <= 2.0 * estimate.sigma),
            }
        )
    out.update(
        location=result.location,
        location_right=result.location == out["true_location"],
        method=result.method,
        converged=bool(result.converged),
        evaluations=float(result.evaluations),
        status=str(experiment.truth.attrs["envelope"]["status"]),  # the flight's envelope status
        message=result.message[:500],
    )
    return out


IDENTIFY_STUDY = Study("identify-study", COLUMNS, "identify-study.csv", identify_point)


def run_identify_study(
    points: Sequence[IdentifyPoint],
    out_dir: Path,
    *,
    amplitude_deg: float = DEFAULT_AMPLITUDE_DEG,
    method: str = "auto",
    seed: int = DEFAULT_SEED,
    **options,
) -> StudyRun:
    """Run (or resume) the study; ``options`` as :func:`~pyicing.studies.runner.run_study`
    (``workers``, ``scheduler``, ``fresh``, ``progress``, ``max_new_points``)."""
    params = parameters(amplitude_deg, method, seed)
    for p in points:
        if not isinstance(p, IdentifyPoint):
            raise ValueError(f"points must be IdentifyPoint (study_grid), got {p!r}")
    return run_study(IDENTIFY_STUDY, points, params, out_dir, **options)


# --- summaries ---------------------------------------------------------------------------

GROUPS = ("turbulence", "sensor_grade", "maneuver")


def summary(table: pd.DataFrame) -> pd.DataFrame:
    """Per turbulence level, sensor grade and maneuver (in the grid's order): cases, error RMS
    per surface, location right, interval coverage and within 2 sigma per surface (in %),
    failed points (left out of the statistics)."""
    rows = []
    order = {name: {v: i for i, v in enumerate(values)} for name, values in _ORDERS.items()}
    for keys, group in table.groupby(list(GROUPS), sort=False):
        flown = group[group["status"] != "failed"]
        row = dict(zip(GROUPS, keys, strict=True))
        row["cases"] = len(flown)
        for surface in ("wing", "tail"):
            row[f"{surface}_rms"] = float(np.sqrt(np.mean(flown[f"{surface}_error"] ** 2))) if len(flown) else math.nan
        row["location_right_pct"] = _pct(flown["location_right"])
        for surface in ("wing", "tail"):
            row[f"{surface}_interval_pct"] = _pct(flown[f"{surface}_in_interval"])
        for surface in ("wing", "tail"):
            row[f"{surface}_2sigma_pct"] = _pct(flown[f"{surface}_within_2sigma"])
        row["output_error_pct"] = _pct(flown["method"] == "output-error")
        row["failed"] = int((group["status"] == "failed").sum())
        row["not_ok"] = int((~group["status"].isin(("ok", "failed"))).sum())
        rows.append(row)
    out = pd.DataFrame(rows)
    if len(out):
        out = out.sort_values(list(GROUPS), key=lambda c: c.map(order[c.name]), kind="stable").reset_index(drop=True)
    return out


_ORDERS = {"turbulence": TURBULENCE_LEVELS, "sensor_grade": SENSOR_GRADES, "maneuver": MANEUVERS}


def _pct(flags: pd.Series) -> float:
    return 100.0 * float(flags.astype(bool).mean()) if len(flags) else math.nan


def markdown_table(frame: pd.DataFrame) -> str:
    """A summary as a Markdown table (numbers to 3 decimals, percentages to 1)."""
    names = list(frame.columns)
    lines = ["| " + " | ".join(n.replace("_", " ") for n in names) + " |", "|" + "---|" * len(names)]
    for _, row in frame.iterrows():
        cells = []
        for n in names:
            v = row[n]
            if isinstance(v, float):
                cells.append("" if math.isnan(v) else f"{v:.1f}" if n.endswith("_pct") else f"{v:.3f}")
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


# --- figures -----------------------------------------------------------------------------

ACCURACY_FILE = "identify-study-accuracy"
SCATTER_FILE = "identify-study-scatter"
_STYLE = {  # (grade, maneuver): colour, line style, marker
    ("research", "doublet"): ("tab:blue", "-", "o"),
    ("research", "3-2-1-1"): ("tab:blue", "--", "^"),
    ("production", "doublet"): ("tab:orange", "-", "o"),
    ("production", "3-2-1-1"): ("tab:orange", "--", "^"),
}
_LEVEL_COLOURS = {"none": "tab:green", "light": "tab:blue", "moderate": "tab:orange", "severe": "tab:red"}
RMS_TARGET = 0.10  # the target in light turbulence, per surface
LOCATION_TARGET_PCT = 95.0


def plot_accuracy(stats: pd.DataFrame) -> Figure:
    """Error RMS per surface, location right and interval coverage per surface against the
    turbulence level, a line per sensor grade and maneuver, the issue's targets dashed."""
    fig = Figure(figsize=(12.0, 7.0), layout="constrained")
    axes = fig.subplots(2, 3).ravel()
    panels = (
        ("wing_rms", "Wing severity error RMS", "RMS error (severity)", RMS_TARGET),
        ("tail_rms", "Tail severity error RMS", "RMS error (severity)", RMS_TARGET),
        ("location_right_pct", "Location right", "cases (%)", LOCATION_TARGET_PCT),
        ("wing_interval_pct", "Wing: truth inside the 95 % interval", "cases (%)", 95.0),
        ("tail_interval_pct", "Tail: truth inside the 95 % interval", "cases (%)", 95.0),
    )
    levels = [v for v in TURBULENCE_LEVELS if v in set(stats["turbulence"])]
    x = np.arange(len(levels))
    handles = []
    for ax, (column, title, unit, target) in zip(axes, panels, strict=False):
        for (g, shape), (colour, style, marker) in _STYLE.items():
            rows = stats[(stats["sensor_grade"] == g) & (stats["maneuver"] == shape)].set_index("turbulence")
            if not len(rows):
                continue
            y = [rows[column].get(level, math.nan) for level in levels]
            (line,) = ax.plot(x, y, color=colour, linestyle=style, marker=marker, label=f"{g}, {shape}")
            if column == "wing_rms":
                handles.append(line)
        target_line = ax.axhline(target, color="black", linestyle=":", linewidth=1.0, label="target / nominal")
        ax.set_xticks(x, levels)
        ax.set_xlabel("turbulence (JSBSim Milspec, 15,000 ft)")
        ax.set_ylabel(unit)
        ax.set_title(title, fontsize=10)
        ax.grid(True, alpha=0.3)
        if column.endswith("_rms"):
            ax.set_yscale("log")
        else:
            ax.set_ylim(0.0, 102.0)
    axes[-1].axis("off")
    axes[-1].legend(handles=[*handles, target_line], loc="center", title="sensor grade, maneuver", frameon=False)
    cases = int(stats["cases"].min()) if len(stats) else 0
    fig.suptitle(
        f"Maneuver-based ice identification: accuracy against turbulence ({cases} true distributions per line point; "
        "targets: RMS 0.10 per surface, location 95 % in light turbulence)",
        fontsize=10,
    )
    return fig


def plot_scatter(table: pd.DataFrame) -> Figure:
    """True against estimated severity: a row per sensor grade, a column per surface and
    maneuver, coloured by turbulence level, the 95 % intervals as bars."""
    flown = table[table["status"] != "failed"]
    grades = [g for g in SENSOR_GRADES if g in set(flown["sensor_grade"])]
    shapes = [m for m in MANEUVERS if m in set(flown["maneuver"])]
    columns = [(surface, shape) for surface in ("wing", "tail") for shape in shapes]
    fig = Figure(figsize=(3.2 * len(columns), 3.3 * len(grades) + 0.6), layout="constrained")
    axes = np.atleast_2d(fig.subplots(len(grades), len(columns), squeeze=False))
    for r, g in enumerate(grades):
        for c, (surface, shape) in enumerate(columns):
            ax = axes[r, c]
            part = flown[(flown["sensor_grade"] == g) & (flown["maneuver"] == shape)]
            for level in TURBULENCE_LEVELS:
                rows = part[part["turbulence"] == level]
                if not len(rows):
                    continue
                true, est = rows[f"true_{surface}_severity"], rows[f"{surface}_severity"]
                low, high = est - rows[f"{surface}_ci_low"], rows[f"{surface}_ci_high"] - est
                ax.errorbar(
                    true,
                    est,
                    yerr=np.vstack([low.clip(lower=0), high.clip(lower=0)]),
                    fmt="o",
                    markersize=3,
                    elinewidth=0.6,
                    alpha=0.7,
                    color=_LEVEL_COLOURS[level],
                    label=level,
                )
            ax.plot([0, 1], [0, 1], color="black", linewidth=0.8)
            for v in (LOCATION_THRESHOLD,):
                ax.axvline(v, color="grey", linestyle=":", linewidth=0.8)
                ax.axhline(v, color="grey", linestyle=":", linewidth=0.8)
            ax.set_xlim(-0.05, 1.05)
            ax.set_ylim(-0.05, 1.05)
            ax.set_aspect("equal")
            ax.set_title(f"{surface}, {shape}, {g} sensors", fontsize=9)
            ax.set_xlabel(f"true {surface} severity")
            ax.set_ylabel(f"estimated {surface} severity")
            ax.grid(True, alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(
        handles,
        labels,
        loc="outside lower center",
        ncols=len(labels),
        title="turbulence (bars: 95 % interval; dotted: the 0.2 location threshold)",
        frameon=False,
    )
    return fig


def write_figures(table: pd.DataFrame, out_dir: Path, fmt: str = "png", dpi: float = DEFAULT_DPI) -> list[Path]:
    """The accuracy and scatter figures into ``out_dir`` (provenance of the table in their metadata)."""
    out = check_output_dir(Path(out_dir), create=True)
    prov = table.attrs.get("provenance", {})
    return [
        write_figure(out / figure_file_name(ACCURACY_FILE, fmt), plot_accuracy(summary(table)), prov, dpi),
        write_figure(out / figure_file_name(SCATTER_FILE, fmt), plot_scatter(table), prov, dpi),
    ]


# --- command line ------------------------------------------------------------------------

EXIT_INTERRUPTED = 130


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The study's options (shared by ``python -m pyicing.identify.study`` and :func:`register`)."""
    parser.add_argument("--cases", type=int, default=DEFAULT_CASES, help="true ice distributions per setting")
    parser.add_argument(
        "--turbulence", nargs="+", choices=TURBULENCE_LEVELS, default=list(TURBULENCE_LEVELS), help="levels"
    )
    parser.add_argument(
        "--sensor-grades", nargs="+", choices=SENSOR_GRADES, default=list(SENSOR_GRADES), help="sensor grades"
    )
    parser.add_argument("--maneuvers", nargs="+", choices=MANEUVERS, default=list(MANEUVERS), help="input shapes")
    parser.add_argument(
        "--amplitude-deg",
        type=float,
        default=DEFAULT_AMPLITUDE_DEG,
        help="every maneuver's amplitude, deg, trailing edge down positive (negative pulls first)",
    )
    parser.add_argument("--method", choices=METHODS, default="auto", help="estimator (docs/identify.md)")
    parser.add_argument(
        "--seed",
        type=functools.partial(seed_text, maximum=MAX_SEED),
        default=str(DEFAULT_SEED),
        help="seed of the true distributions and the flights",
    )
    parser.add_argument("--out", default="out/identify-study", help="the study's store, table and figures")
    parser.add_argument("--fresh", action="store_true", help="set an existing store aside (<out>/set-aside/) first")
    parser.add_argument("--workers", type=int, metavar="N", help="local processes, a count (default: one per core)")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler address (default: a local pool)")
    # The studies' own --format and --dpi: a --dpi 0 is refused when parsed (it was taken, and
    # refused by the figure writer once the whole study had run and its CSVs were written).
    add_figure_options(parser, dpi=FIGURE_DPI)


def register(subparsers) -> None:
    """Add ``identify-study`` to the ``pyicing`` command's subparsers."""
    p = subparsers.add_parser(
        "identify-study",
        help="accuracy of the ice identification against turbulence, sensor grade, maneuver and true ice",
        description=__doc__.split("\n\n")[0],
    )
    add_arguments(p)
    p.set_defaults(func=main_from_args)


def main_from_args(args: argparse.Namespace) -> int:
    """Run the study the arguments ask for, print its summary, write its table and figures."""
    points = study_grid(
        args.cases,
        turbulence=args.turbulence,
        sensor_grades=args.sensor_grades,
        maneuvers=args.maneuvers,
        seed=int(args.seed),
    )
    out = Path(args.out)
    try:
        run = run_identify_study(
            points,
            out,
            amplitude_deg=args.amplitude_deg,
            method=args.method,
            seed=int(args.seed),
            workers=args.workers,
            scheduler=args.scheduler,
            fresh=args.fresh,
        )
    except KeyboardInterrupt:
        print(f"interrupted; the finished points are kept in {out} (run again to resume)", file=sys.stderr)
        return EXIT_INTERRUPTED
    stats = summary(run.table)
    write_csv(out / "identify-study-summary.csv", stats, run.table.attrs["provenance"])
    write_figures(run.table, out, args.figure_format, args.dpi)
    print(f"{len(run.computed)} point(s) computed now, {len(run.table) - len(run.computed)} read from {out}")
    print(markdown_table(stats))
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m pyicing.identify.study", description=__doc__.split("\n\n")[0])
    add_arguments(parser)
    return main_from_args(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
