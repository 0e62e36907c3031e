"""``pyicing sweep`` and ``pyicing overshoot``: the studies on the command line.

Every argument is checked before any work; the store at ``--out`` is reused only by the
same study with the same parameters and model (``--fresh`` sets other results aside in
``<out>/set-aside/``). Ctrl-C stops with one line and exit 130; run the command again to
resume.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..core.checks import positive_int_option
from ..core.errors import EXIT_INTERRUPTED
from ..core.outputs import DEFAULT_DPI, FIGURE_FORMATS, check_output_dir, write_csv
from .climb import DEFAULT_DURATION_SEC, grid, run_climb_map
from .overshoot import DEFAULT_RUN_SEC, SURFACES, largest_safe_overshoot, overshoot_grid, run_overshoot
from .plots import write_envelope, write_maps

_STORE_HELP = (
    "output directory (study.json, points/, the table and figures); a store of other parameters "
    "or another model is refused"
)


def add_figure_options(parser: argparse.ArgumentParser, dpi: int = DEFAULT_DPI) -> None:
    """``--format`` and ``--dpi`` of a command that writes figures.

    They land in ``args.figure_format`` and ``args.dpi``; shared by the studies, ``pyicing
    identify-study`` and ``pyicing reproduce``, so that each refuses a bad value when
    parsed, before any work.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser; the options are added in a ``figures`` group.
    dpi : int, optional
        The default of ``--dpi``, dots per inch (the help says "print quality" when it is
        pyicing's default).
    """
    group = parser.add_argument_group("figures")
    group.add_argument(
        "--format",
        dest="figure_format",
        choices=FIGURE_FORMATS,
        default=FIGURE_FORMATS[0],
        help="file format of the figures",
    )
    group.add_argument(
        "--dpi",
        type=positive_int_option,
        default=dpi,
        help="resolution in dots per inch: a PNG's pixels, the raster parts of an SVG or PDF"
        + ("; the default is print quality" if dpi == DEFAULT_DPI else ""),
    )


def _common(parser: argparse.ArgumentParser, out: str) -> None:
    parser.add_argument("--out", default=out, help=_STORE_HELP)
    parser.add_argument("--fresh", action="store_true", help="set an existing store aside (<out>/set-aside/) first")
    parser.add_argument("--workers", type=int, metavar="N", help="local processes, a count (default: one per core)")
    parser.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="a Dask scheduler address (tcp://host:port), to run on a cluster (default: a local process pool)",
    )
    add_figure_options(parser)


def register(subparsers) -> None:
    """Add ``sweep`` and ``overshoot`` to the ``pyicing`` command's subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        What ``add_subparsers`` of the ``pyicing`` parser returned.
    """
    sw = subparsers.add_parser("sweep", help="map the case-1 climb over wing x tail severity (parallel, resumable)")
    sw.add_argument("--wing-steps", type=int, metavar="N", default=11, help="wing severities, evenly over [0, 1]")
    sw.add_argument("--tail-steps", type=int, metavar="N", default=11, help="tail severities, evenly over [0, 1]")
    sw.add_argument(
        "--duration-sec", type=float, metavar="SEC", default=DEFAULT_DURATION_SEC, help="climb flown per point, s"
    )
    _common(sw, "out/sweep")
    sw.set_defaults(func=cmd_sweep)

    ov = subparsers.add_parser("overshoot", help="overcontrol envelope: elevator overshoot x duration x severity")
    ov.add_argument(
        "--sizes-deg",
        type=float,
        nargs="+",
        metavar="DEG",
        default=[-1, -2, -3, -4, -5, -6, -7, -8, -9, -10],
        help="elevator overshoot sizes, deg (nose up negative)",
    )
    ov.add_argument(
        "--durations-sec",
        type=float,
        nargs="+",
        metavar="SEC",
        default=[1.0, 2.0, 4.0],
        help="how long each overshoot is held, s",
    )
    ov.add_argument(
        "--severities",
        type=float,
        nargs="+",
        metavar="ETA",
        default=[0.0, 0.25, 0.5, 0.75, 1.0],
        help="ice severities, 0 (clean) .. 1 (the paper's fully iced airplane)",
    )
    ov.add_argument("--surfaces", choices=SURFACES, default="both", help="the surfaces that carry the severity")
    ov.add_argument(
        "--run-time-sec", type=float, metavar="SEC", default=DEFAULT_RUN_SEC, help="time flown per point, s"
    )
    _common(ov, "out/overshoot")
    ov.set_defaults(func=cmd_overshoot)


def _run(runner, points, args, parameter) -> object | None:
    """Run with a progress bar on stderr; None after Ctrl-C (reported in one line)."""
    from tqdm import tqdm

    check_output_dir(Path(args.out))
    bar = None

    def progress(done: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, unit="point", file=sys.stderr)
        bar.n = done
        bar.refresh()

    try:
        run = runner(
            points,
            Path(args.out),
            parameter,
            workers=args.workers,
            scheduler=args.scheduler,
            fresh=args.fresh,
            progress=progress,
        )
    except KeyboardInterrupt:
        if bar is not None:
            bar.close()
        print(
            f"pyicing {args.command}: interrupted; the finished points are kept in {args.out} "
            "(run the same command again to resume)",
            file=sys.stderr,
        )
        return None
    finally:
        if bar is not None:
            bar.close()
    if run.set_aside is not None:
        print(f"earlier results set aside in {run.set_aside}", file=sys.stderr)
    resumed = len(run.table) - len(run.computed)
    print(
        f"{len(run.computed)} point(s) computed now, {resumed} read from the store "
        f"(same parameters and model: {args.out}/study.json)",
        file=sys.stderr,
    )
    for path in run.damaged:
        print(f"damaged point file set aside and recomputed: {path}", file=sys.stderr)
    return run


def cmd_sweep(args: argparse.Namespace) -> int:
    """``pyicing sweep``: run (or resume) the climb severity map, write its maps, list the points not ok.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``sweep`` options (``wing_steps``, ``tail_steps``, ``duration_sec``,
        ``out``, ``fresh``, ``workers``, ``scheduler``, ``figure_format``, ``dpi``).

    Returns
    -------
    int
        The exit status: 0, or ``EXIT_INTERRUPTED`` after Ctrl-C.
    """
    points = grid(args.wing_steps, args.tail_steps)  # checks the steps before any work
    run = _run(run_climb_map, points, args, args.duration_sec)
    if run is None:
        return EXIT_INTERRUPTED
    table = run.table
    write_maps(table, Path(args.out), getattr(args, "figure_format", "png"), getattr(args, "dpi", DEFAULT_DPI))
    other = table[table["status"] != "ok"]
    print(f"{len(table)} points in {Path(args.out) / 'sweep.csv'}; {len(other)} not ok")
    for _, row in other.iterrows():
        print(f"  wing {row.wing_severity:g} tail {row.tail_severity:g}: {row.status}: {row.message}")
    return 0


def cmd_overshoot(args: argparse.Namespace) -> int:
    """``pyicing overshoot``: run (or resume) the overcontrol envelope, write its figure and its largest safe sizes.

    The largest safe overshoot per severity and duration is written to
    ``largest-safe-overshoot.csv`` and printed.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``overshoot`` options (``sizes_deg``, ``durations_sec``, ``severities``,
        ``surfaces``, ``run_time_sec``, ``out``, ``fresh``, ``workers``, ``scheduler``,
        ``figure_format``, ``dpi``).

    Returns
    -------
    int
        The exit status: 0, or ``EXIT_INTERRUPTED`` after Ctrl-C.
    """
    points = overshoot_grid(args.sizes_deg, args.durations_sec, args.severities, args.surfaces)
    run = _run(run_overshoot, points, args, args.run_time_sec)
    if run is None:
        return EXIT_INTERRUPTED
    write_envelope(run.table, Path(args.out), getattr(args, "figure_format", "png"), getattr(args, "dpi", DEFAULT_DPI))
    envelope = largest_safe_overshoot(run.table)
    write_csv(Path(args.out) / "largest-safe-overshoot.csv", envelope, run.table.attrs["provenance"])
    print(envelope.to_string(index=False))
    return 0
