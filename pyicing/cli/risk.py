"""``pyicing risk run|rare|sobol``: the loss-of-control risk campaign on the command line (docs/risk.md).

Every argument is checked before any run (one line, exit 2). ``run`` streams its runs
into the resumable store at ``--out`` with a progress bar on stderr (Ctrl-C: one line,
exit 130; the same command resumes), then prints P(LOC) and each envelope's probability
with their 95 % Clopper-Pearson intervals and the severity where P(LOC) reaches
``--level``. ``--model analytic`` flies the analytic stand-in of
:mod:`pyicing.risk.standin` (exact probabilities) instead of the airplane.
"""

from __future__ import annotations

import argparse
import json
import sys
from functools import partial
from pathlib import Path

from ..core.checks import finite, positive_int_option, whole
from ..core.errors import EXIT_INTERRUPTED
from ..core.outputs import check_output_dir, write_csv, write_text
from ..risk import campaign as C
from ..risk import inputs, require_extra
from ..risk import probabilities as P
from ..risk.figures import SURFACES, map_figure, severity_figure, worst_runs_figure
from ..studies.commands import add_figure_options

MODELS = ("jsbsim", "analytic")


def _fixed_option(text: str) -> tuple[str, float]:
    name, sep, value = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"a fixed input is NAME=VALUE, got {text!r}")
    try:
        inputs.by_name(name)
        number = float(value)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(
            str(exc) if "unknown input" in str(exc) else f"{name}: not a number, {value!r}"
        ) from None
    return name, number


def _flight(args):
    if args.analytic_beta is not None and args.model != "analytic":
        raise ValueError("--analytic-beta is the analytic stand-in's; add --model analytic")
    if args.model == "analytic":
        from ..risk.standin import AnalyticFlight

        return partial(AnalyticFlight, beta=args.analytic_beta) if args.analytic_beta is not None else AnalyticFlight
    return C.default_flight()


def _common(parser: argparse.ArgumentParser, out: str) -> None:
    parser.add_argument("--seed", type=int, default=0, help="the seed (the same seed, the same result bit for bit)")
    parser.add_argument("--phase", choices=C.PHASES, default="climb", help="the flight phase")
    parser.add_argument("--duration-sec", type=float, default=100.0, metavar="SEC", help="time flown per run, s")
    parser.add_argument(
        "--fix", type=_fixed_option, action="append", default=[], metavar="NAME=VALUE", help="hold an input at a value"
    )
    parser.add_argument("--model", choices=MODELS, default="jsbsim", help="the airplane, or the analytic stand-in")
    parser.add_argument("--analytic-beta", type=float, metavar="BETA", help="the stand-in's beta: P(LOC) = Phi(-beta)")
    parser.add_argument("--out", default=out, help="output directory")
    parser.add_argument(
        "--workers", type=positive_int_option, metavar="N", help="local processes (default: one per core)"
    )
    parser.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler address (tcp://host:port)")


def register(subparsers) -> None:
    """Add ``risk`` (``run``, ``rare``, ``sobol``) to the ``pyicing`` command's subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        What ``add_subparsers`` of the ``pyicing`` parser returned.
    """
    risk = subparsers.add_parser(
        "risk", help="loss-of-control risk in ice and turbulence (campaign, rare events, Sobol)"
    )
    sub = risk.add_subparsers(
        dest="risk_command",
        required=True,
        metavar="RISK_COMMAND",
        help="run: a campaign; rare: a rare-event estimate; sobol: the Sobol indices",
    )
    run = sub.add_parser("run", help="a Monte Carlo campaign into a resumable Parquet store")
    run.add_argument("--runs", type=positive_int_option, default=1000, metavar="N", help="runs in the campaign")
    run.add_argument(
        "--chunk-size", type=positive_int_option, default=C.DEFAULT_CHUNK_SIZE, metavar="N", help="runs per chunk"
    )
    run.add_argument("--level", type=float, default=0.01, help="the P(LOC) whose severity boundary is printed")
    run.add_argument(
        "--worst",
        type=int,
        default=3,
        metavar="N",
        help="the N worst runs flown again for their time histories (0: none)",
    )
    run.add_argument("--fresh", action="store_true", help="set an existing store aside (<out>/set-aside/) first")
    _common(run, "out/risk")
    add_figure_options(run)
    run.set_defaults(func=cmd_run)
    rare = sub.add_parser("rare", help="P(LOC) by subset simulation, importance sampling or Monte Carlo (OpenTURNS)")
    rare.add_argument(
        "--method",
        choices=("subset", "importance", "importance-mixture", "monte-carlo"),
        default="subset",
        help="the estimator: subset simulation; FORM + importance sampling; importance sampling from a defensive "
        "mixture (--proposal; docs/risk.md 'Importance sampling'); Monte Carlo",
    )
    rare.add_argument("--samples", type=positive_int_option, default=1000, metavar="N", help="runs per level / in all")
    rare.add_argument(
        "--proposal",
        default="departure",
        metavar="NAME",
        help="importance-mixture's instrumental mixture (departure: the pilot's gain tail and severe turbulence)",
    )
    rare.add_argument(
        "--levels",
        type=float,
        nargs="+",
        default=None,
        metavar="M",
        help="importance-mixture: further levels estimated from the same runs",
    )
    rare.add_argument(
        "--margin-level",
        type=float,
        default=0.0,
        metavar="M",
        help="the event is loc_margin < M (default 0: a loss of control; below 1)",
    )
    _common(rare, "out/risk-rare")
    rare.set_defaults(func=cmd_rare)
    sobol = sub.add_parser("sobol", help="Sobol indices of loc_margin over the inputs (SALib)")
    sobol.add_argument("--n", type=positive_int_option, default=256, metavar="N", help="base samples, a power of 2")
    _common(sobol, "out/risk-sobol")
    sobol.set_defaults(func=cmd_sobol)


def _campaign(args) -> C.Campaign:
    return C.Campaign(
        runs=args.runs,
        seed=args.seed,
        phase=args.phase,
        duration_sec=args.duration_sec,
        chunk_size=args.chunk_size,
        fixed=dict(args.fix),
    )


def cmd_run(args: argparse.Namespace) -> int:
    """``pyicing risk run``: run (or resume) a campaign, print and write its probabilities and figures.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``risk run`` options.

    Returns
    -------
    int
        0, or ``EXIT_INTERRUPTED`` after Ctrl-C.
    """
    require_extra("pyarrow", "openturns")  # before any work: one line, not a traceback mid-campaign
    from tqdm import tqdm

    campaign = _campaign(args)  # every check before any run
    finite("--level", args.level, bounds=(0.0, 1.0))
    whole("--worst", args.worst, 0)
    out = check_output_dir(Path(args.out))
    flight = _flight(args)
    bar = None

    def progress(done: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, unit="run", file=sys.stderr)
        bar.n = done
        bar.refresh()

    try:
        run = C.run_campaign(
            campaign,
            out,
            flight=flight,
            workers=args.workers,
            scheduler=args.scheduler,
            fresh=args.fresh,
            progress=progress,
        )
    except KeyboardInterrupt:
        print(
            f"pyicing risk run: interrupted; the finished chunks are kept in {args.out} (run it again to resume)",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    finally:
        if bar is not None:
            bar.close()
    table = run.table
    print(f"{len(run.computed)} chunk(s) flown now, the others read from {args.out}", file=sys.stderr)
    for path in run.damaged:
        print(f"damaged chunk set aside and flown again: {path}", file=sys.stderr)
    summary = P.summarize(table)
    prov = table.attrs["provenance"]
    write_csv(out / "summary.csv", summary, prov)
    print(f"{len(table)} runs; status {P.statuses(table)}; 95 % Clopper-Pearson intervals")
    for _, row in summary.iterrows():
        print(f"  {row.event:24s} {row['count']:6d}  P = {row.probability:.4g}  [{row.low:.4g}, {row.high:.4g}]")
    bounds = [P.boundary(table, s, args.level) for s in SURFACES if table[s].nunique() > 1]
    for b in bounds:
        print(f"  {P.describe_boundary(b)}")
    write_text(out / "boundary.json", json.dumps(bounds, indent=1))
    severity_figure(table, out, args.figure_format, args.dpi)
    if table["wing_severity"].nunique() > 1 and table["tail_severity"].nunique() > 1:
        map_figure(table, out, fmt=args.figure_format, dpi=args.dpi)
    if args.worst:
        model = flight(phase=campaign.phase, root=None)
        worst_runs_figure(table, out, model, campaign.duration_sec, args.worst, args.figure_format, args.dpi)
    return 0


def cmd_rare(args: argparse.Namespace) -> int:
    """``pyicing risk rare``: P(LOC) by a rare-event method, with its 95 % interval.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``risk rare`` options.

    Returns
    -------
    int
        0.
    """
    require_extra("pyarrow", "openturns")  # before any work: one line, not a traceback mid-campaign
    from ..risk import importance, rare

    rare.check_level(args.margin_level)  # before any work
    mixture = args.method == importance.METHOD
    if not mixture and (args.levels or args.proposal != "departure"):
        raise ValueError("--levels and --proposal are --method importance-mixture's")
    if mixture:
        importance.check_levels(args.levels)
        if args.proposal not in importance.PROPOSALS:
            raise ValueError(f"--proposal must be one of {', '.join(importance.PROPOSALS)}, got {args.proposal!r}")
    out = check_output_dir(Path(args.out))
    common = {
        "samples": args.samples,
        "seed": args.seed,
        "phase": args.phase,
        "duration_sec": args.duration_sec,
        "fixed": dict(args.fix),
        "flight": _flight(args),
        "workers": args.workers or 1,
        "scheduler": args.scheduler,
        "level": args.margin_level,
    }
    if mixture:
        result = importance.estimate(proposal=args.proposal, levels=args.levels, **common)
    else:
        result = rare.estimate(args.method, **common)
    write_text(out / "rare.json", json.dumps(result.as_dict(), indent=1, sort_keys=True))
    event = "P(LOC)" if args.margin_level == 0 else f"P(loc_margin < {args.margin_level:g})"
    print(
        f"{event} = {result.probability:.4g}  95 %: [{result.low:.4g}, {result.high:.4g}]"
        f"  ({result.method}, {result.runs} runs)"
    )
    if "bound_interval" in result.details:  # subset simulation: the conservative interval too
        low, high = result.details["bound_interval"]
        print(f"  95 % with the levels fully correlated (Au & Beck's bound): [{low:.4g}, {high:.4g}]")
    if mixture:
        rows = [(None, result.details["weights"])]
        rows += [(entry, entry["weights"]) for entry in result.details["levels"]]
        for entry, w in rows:
            if entry is not None:
                print(
                    f"P(loc_margin < {entry['level']:g}) = {entry['probability']:.4g}"
                    f"  95 %: [{entry['low']:.4g}, {entry['high']:.4g}]  (the same runs)"
                )
            print(
                f"  events {w['events']}, effective {w['effective_events']:.1f}, largest weight's share "
                f"{w['largest_event_weight_share'] or 0:.3f}, outside the shifted components "
                f"{w['events_outside_components']}"
            )
    return 0


def cmd_sobol(args: argparse.Namespace) -> int:
    """``pyicing risk sobol``: the Sobol indices of loc_margin, printed and written to ``sobol.csv``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``risk sobol`` options.

    Returns
    -------
    int
        0.
    """
    require_extra("pyarrow", "openturns", "SALib")  # before any work: one line, not a traceback mid-campaign
    from ..core.provenance import provenance
    from ..risk.sensitivity import sobol_indices
    from ..studies.runner import DaskPool, LocalPool

    out = check_output_dir(Path(args.out))
    flight = _flight(args)
    pool = DaskPool(args.scheduler) if args.scheduler else LocalPool(args.workers) if (args.workers or 1) > 1 else None
    try:
        table = sobol_indices(
            args.n,
            seed=args.seed,
            phase=args.phase,
            duration_sec=args.duration_sec,
            fixed=dict(args.fix),
            flight=flight,
            pool=pool,
        )
    finally:
        if pool is not None:
            pool.close()

    write_csv(out / "sobol.csv", table, provenance({"study": "risk-sobol", "n": args.n, "seed": args.seed}))
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print(
        f"{table.attrs['runs']} runs ({table.attrs['non_finite_runs']} without a margin, given the median);"
        " 95 % bootstrap intervals"
    )
    return 0
