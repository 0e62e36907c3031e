"""Overcontrol envelope: elevator overshoot size x duration x severity, as in case 3.

Each point trims the iced airplane in the Table 3 climb at the clean paper-climb power
lever, pulls an elevator singlet of ``overshoot_deg`` (nose up negative) for
``duration_sec``, and lets the climb pilot hold airspeed from its end, flown for
``run_sec`` under an :class:`~pyicing.jsbsim.envelope.EnvelopeMonitor`. ``stalled`` says a
stall margin went below zero (whatever the status); a size is *safe* when its status is
``ok``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ..core.checks import finite
from ..core.errors import TrimError
from ..flight.icing import Icing
from ..flight.inputs import SHAPES
from ..jsbsim import properties as P
from . import flight
from .runner import Study, StudyRun, run_study
from .store import Column

COLUMNS = (
    Column("overshoot_deg", float),
    Column("overshoot_duration_sec", float),
    Column("wing_severity", float),
    Column("tail_severity", float),
    Column("status", str),
    Column("message", str),
    Column("run_sec", float),
    Column("peak_alpha_deg", float),
    Column("peak_theta_deg", float),
    Column("min_wing_stall_margin_deg", float),
    Column("min_tail_stall_margin_deg", float),
    Column("stalled", bool),
    Column("first_exit_time_sec", float),
)
OVERSHOOT_COLUMNS = tuple(c.name for c in COLUMNS)
SURFACES = ("both", "wing", "tail")
DEFAULT_RUN_SEC = 30.0


@dataclass(frozen=True)
class OvershootPoint:
    """A case-3 overcontrol of ``overshoot_deg`` held ``duration_sec`` at severities ``wing``, ``tail``.

    Each value is checked when the point is made (``ValueError``).

    Parameters
    ----------
    overshoot_deg : float
        The elevator singlet's size, degrees (nose up negative), within the pilot input's travel.
    duration_sec : float
        How long the singlet is held, seconds (> 0); the climb pilot takes over at its end.
    wing : float
        Wing ice severity, 0 (clean) to 1 (the paper's fully iced wing).
    tail : float
        Horizontal-tail ice severity, 0 (clean) to 1.
    """

    overshoot_deg: float
    duration_sec: float
    wing: float
    tail: float

    def __post_init__(self) -> None:
        P.INPUT_AMPLITUDE.check(finite("overshoot size (deg)", self.overshoot_deg))
        finite("overshoot duration (s)", self.duration_sec, positive=True)
        finite("wing severity", self.wing, bounds=(0.0, 1.0))
        finite("tail severity", self.tail, bounds=(0.0, 1.0))

    @property
    def key(self) -> str:
        return f"e{self.overshoot_deg:.4f}_d{self.duration_sec:.3f}_w{self.wing:.6f}_t{self.tail:.6f}"


def overshoot_grid(
    sizes_deg: Sequence[float], durations_sec: Sequence[float], severities: Sequence[float], surfaces: str = "both"
) -> list[OvershootPoint]:
    """Overshoot size x duration x severity; ``surfaces`` 'both', 'wing' or 'tail' carry the severity.

    Every value is checked (finite; sizes within the pilot input's travel, durations > 0,
    severities in [0, 1]) before any point is made.

    Parameters
    ----------
    sizes_deg : sequence of float
        Elevator overshoot sizes, degrees (nose up negative); at least one.
    durations_sec : sequence of float
        How long each overshoot is held, seconds; at least one.
    severities : sequence of float
        Ice severities, 0 (clean) to 1; at least one.
    surfaces : {'both', 'wing', 'tail'}, optional
        The surfaces that carry each severity (the other one is clean).

    Returns
    -------
    list of OvershootPoint
        Every size x duration for each severity in turn, sizes outermost within a severity.
    """
    if surfaces not in SURFACES:
        raise ValueError(f"surfaces must be 'both', 'wing' or 'tail', got {surfaces!r}")
    for label, values in (("sizes", sizes_deg), ("durations", durations_sec), ("severities", severities)):
        if not len(values):
            raise ValueError(f"give at least one of the overshoot {label}")
    for s in sizes_deg:
        P.INPUT_AMPLITUDE.check(finite("overshoot size (deg)", s))
    for d in durations_sec:
        finite("overshoot duration (s)", d, positive=True)
    for s in severities:
        finite("severity", s, bounds=(0.0, 1.0))
    points = []
    for s in severities:
        wing = s if surfaces in ("both", "wing") else 0.0
        tail = s if surfaces in ("both", "tail") else 0.0
        points += [
            OvershootPoint(float(a), float(d), float(wing), float(tail)) for a in sizes_deg for d in durations_sec
        ]
    return points


def parameters(run_sec: float) -> dict:
    """The overcontrol envelope's study-wide parameters, checked.

    Parameters
    ----------
    run_sec : float
        The time flown per point from the start of the overshoot, seconds (finite, > 0;
        else ``ValueError``).

    Returns
    -------
    dict
        ``{"run_sec": run_sec}`` as a float: the parameters that key the store.
    """
    return {"run_sec": finite("run_sec", run_sec, positive=True)}


def prepare(points, params: dict, root: Path | None) -> dict:
    """The clean trim (its power lever), once in the parent.

    Parameters
    ----------
    points : sequence of OvershootPoint
        The points still to compute (not read: every point flies the Table 3 airspeed).
    params : dict
        The study's parameters (not read: the clean trim alone is needed).
    root : Path or None
        The JSBSim root of the model (None: pyicing's).

    Returns
    -------
    dict
        The ``context`` of :func:`overshoot_point`: ``"root"`` (``root`` as a string, or
        None) and ``"references"``, for the Table 3 airspeed (knots) the clean trim (and a
        NaN altitude), or the message of a trim that failed.
    """
    refs = flight.references([flight.table3_airspeed_kcas()], 0.0, root)
    return {"root": None if root is None else str(root), "references": refs}


def overshoot_point(point: OvershootPoint, params: dict, context: dict | None = None) -> dict:
    """Fly one overcontrol; never raises for a physical failure, records it as a status.

    A bad ``params`` is refused (``ValueError``) before the flight, by the study's own check.

    Parameters
    ----------
    point : OvershootPoint
        The overshoot and severities to fly.
    params : dict
        The study's parameters, the keyword arguments of :func:`parameters`.
    context : dict, optional
        What :func:`prepare` returned; without it the clean trim is computed here, with
        pyicing's model.

    Returns
    -------
    dict
        The result row, one value per column of :data:`COLUMNS`: the envelope status and
        message; unless the point ``failed`` (a trim that failed or a bad value) or
        ``diverged``, the peak angle of attack and pitch attitude (deg), the least stall
        margins (deg), and ``stalled`` (a margin went below zero); NaN where not computed.
    """
    run_sec = parameters(**params)["run_sec"]
    context = context or {"root": None, "references": {}}
    root = context["root"]
    airspeed = flight.table3_airspeed_kcas()
    out = flight.new_row(
        OVERSHOOT_COLUMNS,
        overshoot_deg=point.overshoot_deg,
        overshoot_duration_sec=point.duration_sec,
        wing_severity=point.wing,
        tail_severity=point.tail,
        run_sec=run_sec,
        stalled=False,
    )
    try:
        reference = context["references"].get(airspeed) or flight.clean_reference(airspeed, 0.0, root)
        if isinstance(reference, str):
            raise TrimError(f"clean reference: {reference}", {}, {})
        icing = Icing(wing=point.wing, tail=point.tail)
        model, _ = flight.trimmed(icing, airspeed, reference[0].throttle_norm, None if root is None else Path(root))
    except (TrimError, ValueError) as exc:
        out.update(status="failed", message=str(exc)[:500])
        return out
    # As in case 3: the pilot overcontrols, then holds airspeed again.
    model.set(P.CLIMB_PILOT_ENGAGE, 1.0)
    model.set(P.CLIMB_PILOT_START, point.duration_sec)
    model.set(P.INPUT_SHAPE, float(SHAPES["singlet"]))
    model.set(P.INPUT_AMPLITUDE, point.overshoot_deg)
    model.set(P.INPUT_START, 0.0)
    model.set(P.INPUT_DURATION, point.duration_sec)
    props = (P.ALPHA_DEG, P.THETA_DEG, P.WING_STALL_MARGIN, P.TAIL_STALL_MARGIN)
    arr, monitor = flight.record(model, props, run_sec, every=1)  # every step: the peaks are sharp
    out.update(status=monitor.status, message=monitor.message, first_exit_time_sec=monitor.first_exit_time_sec)
    if monitor.status == "diverged":
        return out
    wing_margin, tail_margin = float(arr[:, 2].min()), float(arr[:, 3].min())
    out.update(
        peak_alpha_deg=float(arr[:, 0].max()),
        peak_theta_deg=float(arr[:, 1].max()),
        min_wing_stall_margin_deg=wing_margin,
        min_tail_stall_margin_deg=tail_margin,
        stalled=bool(wing_margin < 0.0 or tail_margin < 0.0),
    )
    return out


OVERSHOOT = Study("overshoot", COLUMNS, "overshoot.csv", overshoot_point, prepare)


def run_overshoot(points, out_dir: Path, run_sec: float = DEFAULT_RUN_SEC, **options) -> StudyRun:
    """Run (or resume) an overcontrol envelope; ``options`` as :func:`~pyicing.studies.runner.run_study`.

    Parameters
    ----------
    points : sequence of OvershootPoint
        The points of the envelope (e.g. :func:`overshoot_grid`).
    out_dir : Path
        The store's directory; the table is written there as ``overshoot.csv``.
    run_sec : float, optional
        The time flown per point, seconds (> 0).
    **options
        ``workers``, ``scheduler``, ``root``, ``fresh``, ``progress``, ``max_new_points`` of
        :func:`~pyicing.studies.runner.run_study`.

    Returns
    -------
    StudyRun
        The table (one row per point of ``points`` finished, in their order), the keys of the
        points this run computed and the damaged files set aside.
    """
    return run_study(OVERSHOOT, points, parameters(run_sec), out_dir, **options)


def largest_safe_overshoot(table: pd.DataFrame) -> pd.DataFrame:
    """Per severity and duration, the largest nose-up overshoot (deg) flown ``ok``, with every
    smaller size of the grid ``ok`` too.

    ``bound`` says how to read it: ``exact`` (the next size of the grid, in
    ``first_unsafe_overshoot_deg``, was not safe), ``at least`` (every size was safe: the
    edge lies beyond the grid), ``none safe`` (not even the smallest size: value NaN), or
    ``unknown`` (no point could be flown). Points that ``failed`` are left out.

    Parameters
    ----------
    table : pandas.DataFrame
        An overcontrol envelope's table (:func:`run_overshoot`): one row per point; a
        point's severity is the larger of its wing and tail severities.

    Returns
    -------
    pandas.DataFrame
        One row per severity and overshoot duration: ``severity``,
        ``overshoot_duration_sec``, ``largest_safe_overshoot_deg`` (a size, positive),
        ``bound`` and ``first_unsafe_overshoot_deg``.
    """
    table = table.assign(severity=table[["wing_severity", "tail_severity"]].max(axis=1))
    rows = []
    for (sev, dur), group in table.groupby(["severity", "overshoot_duration_sec"]):
        sizes = group[group["status"] != "failed"].copy()
        sizes["size"] = sizes["overshoot_deg"].abs()
        sizes = sizes.sort_values("size")
        safe = (sizes["status"] == "ok").to_numpy()
        value, unsafe, bound = math.nan, math.nan, "unknown"
        if len(sizes):
            edge = len(safe) if safe.all() else int(safe.argmin())  # first unsafe size
            bound = "at least" if edge == len(safe) else "none safe" if edge == 0 else "exact"
            if edge > 0:
                value = float(sizes["size"].iloc[edge - 1])
            if edge < len(safe):
                unsafe = float(sizes["size"].iloc[edge])
        rows.append(
            {
                "severity": sev,
                "overshoot_duration_sec": dur,
                "largest_safe_overshoot_deg": value,
                "bound": bound,
                "first_unsafe_overshoot_deg": unsafe,
            }
        )
    return pd.DataFrame(rows)
