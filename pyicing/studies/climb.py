"""Severity map of the case-1 climb: wing x tail severity, each point a fresh model.

Each point is trimmed iced at the clean paper-climb power lever (the clean reference,
computed once in the parent by :func:`prepare`), the climb pilot engaged, and the climb
flown for ``duration_sec`` under an :class:`~pyicing.jsbsim.envelope.EnvelopeMonitor`. A point
that left the model's envelope (``departed``, ``diverged``) keeps its status and message
and has no climb figures.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.checks import finite, whole
from ..core.errors import TrimError
from ..core.units import COUNTS_PER_UNIT_CD
from ..flight.icing import Icing
from ..paper import metrics
from . import flight
from .runner import Study, StudyRun, run_study
from .store import Column

COLUMNS = (
    Column("wing_severity", float),
    Column("tail_severity", float),
    Column("airspeed_kcas", float),
    Column("status", str),
    Column("message", str),
    Column("duration_sec", float),
    Column("initial_rate_of_climb_fpm", float),
    Column("altitude_at_end_ft", float),
    Column("altitude_shortfall_ft", float),
    Column("drag_increase_counts", float),
    Column("trim_alpha_increase_deg", float),
    Column("min_wing_stall_margin_deg", float),
    Column("min_tail_stall_margin_deg", float),
    Column("peak_alpha_deg", float),
    Column("first_exit_time_sec", float),
)
RESULT_COLUMNS = tuple(c.name for c in COLUMNS)
DEFAULT_DURATION_SEC = 700.0


@dataclass(frozen=True)
class ClimbPoint:
    """One point of a map: severities, and the climb's calibrated airspeed (Table 3's by default).

    Each value is checked when the point is made (``ValueError``).

    Parameters
    ----------
    wing : float
        Wing ice severity, 0 (clean) to 1 (the paper's fully iced wing).
    tail : float
        Horizontal-tail ice severity, 0 (clean) to 1.
    airspeed_kcas : float, optional
        The climb's calibrated airspeed, knots (> 0); by default the Table 3 climb's.
    """

    wing: float
    tail: float
    airspeed_kcas: float = flight.table3_airspeed_kcas()

    def __post_init__(self) -> None:
        finite("wing severity", self.wing, bounds=(0.0, 1.0))
        finite("tail severity", self.tail, bounds=(0.0, 1.0))
        finite("airspeed_kcas", self.airspeed_kcas, positive=True)

    @property
    def key(self) -> str:
        return f"w{self.wing:.6f}_t{self.tail:.6f}_v{self.airspeed_kcas:.3f}"


def _steps(name: str, value) -> int:
    return whole(name, value, 1)


def grid(wing_steps: int, tail_steps: int) -> list[ClimbPoint]:
    """An even grid over [0, 1] x [0, 1] (a single step: 0), tail fastest.

    Parameters
    ----------
    wing_steps : int
        Wing severities, evenly from 0 to 1 (1: the clean wing alone); a whole number >= 1,
        else ``ValueError``.
    tail_steps : int
        Tail severities, likewise.

    Returns
    -------
    list of ClimbPoint
        ``wing_steps * tail_steps`` points at the default airspeed, the tail severity
        varying fastest.
    """
    wing_steps, tail_steps = _steps("wing steps", wing_steps), _steps("tail steps", tail_steps)
    ws = np.linspace(0.0, 1.0, wing_steps) if wing_steps > 1 else np.array([0.0])
    ts = np.linspace(0.0, 1.0, tail_steps) if tail_steps > 1 else np.array([0.0])
    return [ClimbPoint(float(w), float(t)) for w in ws for t in ts]


def parameters(duration_sec: float) -> dict:
    """The climb map's study-wide parameters, checked.

    Parameters
    ----------
    duration_sec : float
        The climb flown per point, seconds (finite, > 0; else ``ValueError``).

    Returns
    -------
    dict
        ``{"duration_sec": duration_sec}`` as a float: the parameters that key the store.
    """
    return {"duration_sec": finite("duration_sec", duration_sec, positive=True)}


def prepare(points, params: dict, root: Path | None) -> dict:
    """The clean reference per airspeed, once in the parent (instead of once per worker).

    Parameters
    ----------
    points : sequence of ClimbPoint
        The points still to compute; their airspeeds are the ones referenced.
    params : dict
        The study's parameters (:func:`parameters`): the clean climb is flown ``duration_sec``.
    root : Path or None
        The JSBSim root of the model (None: pyicing's).

    Returns
    -------
    dict
        The ``context`` of :func:`climb_point`: ``"root"`` (``root`` as a string, or None)
        and ``"references"``, per airspeed (knots) the clean trim and the clean climb's final
        altitude (ft), or the message of a trim that failed
        (:func:`pyicing.studies.flight.references`).
    """
    refs = flight.references([p.airspeed_kcas for p in points], params["duration_sec"], root)
    return {"root": None if root is None else str(root), "references": refs}


def climb_point(point: ClimbPoint, params: dict, context: dict | None = None) -> dict:
    """Fly one point; never raises for a physical failure, records it as a status.

    A bad ``params`` is refused (``ValueError``) before the flight, by the study's own check.

    Parameters
    ----------
    point : ClimbPoint
        The severities and airspeed to fly.
    params : dict
        The study's parameters, the keyword arguments of :func:`parameters`.
    context : dict, optional
        What :func:`prepare` returned; without it (or without this airspeed's reference)
        the clean reference is computed here, with pyicing's model.

    Returns
    -------
    dict
        The result row, one value per column of :data:`COLUMNS`: the envelope status and
        message; and unless the point ``failed`` (a trim that failed or a bad value,
        message kept), ``departed`` or ``diverged``, the climb's figures against the
        clean reference (NaN where not computed).
    """
    duration_sec = parameters(**params)["duration_sec"]
    context = context or {"root": None, "references": {}}
    root = context["root"]
    out = flight.new_row(
        RESULT_COLUMNS,
        wing_severity=point.wing,
        tail_severity=point.tail,
        airspeed_kcas=point.airspeed_kcas,
        duration_sec=duration_sec,
    )
    try:
        reference = context["references"].get(point.airspeed_kcas)
        if reference is None:
            reference = flight.clean_reference(point.airspeed_kcas, duration_sec, root)
        if isinstance(reference, str):
            raise TrimError(f"clean reference: {reference}", {}, {})
        clean_trim, clean_end = reference
        path = None if root is None else Path(root)
        iced_trim, data, monitor = flight.fly_climb(
            Icing(wing=point.wing, tail=point.tail), point.airspeed_kcas, clean_trim.throttle_norm, duration_sec, path
        )
    except (TrimError, ValueError) as exc:
        out.update(status="failed", message=str(exc)[:500])
        return out
    out.update(
        status=monitor.status,
        message=monitor.message,
        peak_alpha_deg=monitor.worst["peak_alpha_deg"],
        first_exit_time_sec=monitor.first_exit_time_sec,
    )
    if monitor.status in ("departed", "diverged"):
        return out  # outside the data: no climb figures
    out.update(
        initial_rate_of_climb_fpm=metrics.initial_rate_of_climb_fpm(data["time"], data["roc_fps"]),
        altitude_at_end_ft=float(data["altitude_ft"][-1]),
        altitude_shortfall_ft=float(clean_end - data["altitude_ft"][-1]),
        drag_increase_counts=float((iced_trim.CD - clean_trim.CD) * COUNTS_PER_UNIT_CD),
        trim_alpha_increase_deg=float(iced_trim.alpha_deg - clean_trim.alpha_deg),
        min_wing_stall_margin_deg=float(np.min(data["wing_margin"])),
        min_tail_stall_margin_deg=float(np.min(data["tail_margin"])),
    )
    return out


CLIMB_MAP = Study("climb-map", COLUMNS, "sweep.csv", climb_point, prepare)


def run_climb_map(points, out_dir: Path, duration_sec: float = DEFAULT_DURATION_SEC, **options) -> StudyRun:
    """Run (or resume) a severity map; ``options`` as :func:`~pyicing.studies.runner.run_study`.

    Parameters
    ----------
    points : sequence of ClimbPoint
        The points of the map (e.g. :func:`grid`).
    out_dir : Path
        The store's directory; the table is written there as ``sweep.csv``.
    duration_sec : float, optional
        The climb flown per point, seconds (> 0).
    **options
        ``workers``, ``scheduler``, ``root``, ``fresh``, ``progress``, ``max_new_points`` of
        :func:`~pyicing.studies.runner.run_study`.

    Returns
    -------
    StudyRun
        The table (one row per point of ``points`` finished, in their order), the keys of the
        points this run computed and the damaged files set aside.
    """
    return run_study(CLIMB_MAP, points, parameters(duration_sec), out_dir, **options)
