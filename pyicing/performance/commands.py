"""``pyicing performance``: the published performance beside the model's, as a table or JSON."""

from __future__ import annotations

import argparse
import dataclasses
import json

from ..core.provenance import provenance
from .measure import Row, measure
from .published import poh


def format_rows(rows: tuple[Row, ...]) -> str:
    """The comparison as a text table.

    Parameters
    ----------
    rows : tuple of Row
        :func:`pyicing.performance.measure.measure`'s rows.

    Returns
    -------
    str
        One line per figure (label, unit, published, model, difference, difference in
        percent, detail) under a header, then the conditions the figures are for.
    """
    lines = [f"{'figure':<38}{'unit':>8}{'published':>11}{'model':>10}{'diff':>9}{'diff %':>8}  detail"]
    for r in rows:
        f = r.figure
        lines.append(
            f"{f.label:<38}{f.unit:>8}{f.value:>11.0f}{r.model:>10.1f}{r.difference:>+9.1f}"
            f"{r.difference_percent:>+8.1f}  {r.detail}"
        )
    c = poh().conditions
    lines.append(
        f"\n{c.weight_lbs:.0f} lb, ISA; stalls at {c.stall_cg_fraction_mac:.2f} cbar, the rest at "
        f"{c.performance_cg_fraction_mac:.2f}; maximum cruise power {c.cruise_power_fraction:.2f} of the "
        "ITT-limited power (docs/performance.md). Sources: pyicing/data/poh_reference.toml."
    )
    return "\n".join(lines)


def rows_document(rows: tuple[Row, ...]) -> dict:
    """The comparison as a JSON-ready document (units in the key names where they vary).

    Parameters
    ----------
    rows : tuple of Row
        :func:`pyicing.performance.measure.measure`'s rows.

    Returns
    -------
    dict
        ``conditions`` (the POH conditions), ``figures`` (each figure published and
        measured, with its difference, resolution, condition, source and detail) and
        ``provenance``.
    """
    return {
        "conditions": dataclasses.asdict(poh().conditions),
        "figures": [
            {
                "key": r.figure.key,
                "label": r.figure.label,
                "unit": r.figure.unit,
                "published": r.figure.value,
                "model": r.model,
                "difference": r.difference,
                "difference_percent": r.difference_percent,
                "resolution": r.figure.resolution,
                "condition": r.figure.condition,
                "source": r.figure.source,
                "detail": r.detail,
            }
            for r in rows
        ],
        "provenance": provenance({"command": "performance"}),
    }


def _cmd_performance(args: argparse.Namespace) -> int:
    rows = measure()
    if args.json:
        print(json.dumps(rows_document(rows), indent=2, allow_nan=False))
    else:
        print(format_rows(rows))
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``pyicing performance`` to the command line's subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The subparsers of the ``pyicing`` parser.
    """
    p = subparsers.add_parser(
        "performance",
        help="measure the published performance (stall, climb, cruise, ceiling) on the model and compare",
        description="Trim the model at the conditions of the 208B's published performance (cargo version with "
        "pod, 8750 lb, ISA) and print each figure beside the published one with the difference: stall speeds "
        "flaps up and full at idle, maximum rate of climb at sea level, maximum cruise speed at 10,000 and "
        "20,000 ft, service ceiling (about 2 s). The published figures and their sources: "
        "pyicing/data/poh_reference.toml.",
    )
    p.add_argument(
        "--json",
        action="store_true",
        help="print one JSON document instead of the table: each figure, published and model, with its "
        "condition and source, and provenance",
    )
    p.set_defaults(func=_cmd_performance)
