"""Icing studies at scale: severity maps of the case-1 climb, run in parallel, resumable.

Each point is a fresh JSBSim model (so a point's result does not depend on which worker
ran it or what it ran before): the iced airplane is trimmed at the clean paper-climb
power lever, the climb pilot engaged, and the climb flown for ``duration_sec``. The
main process writes each finished point atomically to ``<out>/points/<key>.json``; a
sweep started again skips the points already there.
"""

from __future__ import annotations

import itertools
import json
import multiprocessing
import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from functools import lru_cache, partial
from pathlib import Path

import numpy as np
import pandas as pd

from . import conditions
from . import properties as P
from .cases import SHAPES
from .errors import TrimError
from .icing import Icing
from .model import C208B
from .trim import TrimResult, trim

RESULT_COLUMNS = (
    "wing_severity",
    "tail_severity",
    "airspeed_kcas",
    "status",
    "message",
    "duration_sec",
    "initial_rate_of_climb_fpm",
    "altitude_at_end_ft",
    "altitude_shortfall_ft",
    "drag_increase_counts",
    "trim_alpha_increase_deg",
    "min_wing_stall_margin_deg",
    "min_tail_stall_margin_deg",
)
INITIAL_WINDOW_SEC = (30.0, 60.0)
SAMPLE_EVERY = 12  # JSBSim steps per recorded sample: 10 Hz at 120 Hz
# A run has diverged when it leaves these bounds (or produces NaN).
ALPHA_LIMIT_DEG = 30.0
ALTITUDE_BOUNDS_FT = (0.0, 30000.0)


@dataclass(frozen=True)
class ClimbPoint:
    """One point of a map: severities, and the climb's calibrated airspeed."""

    wing: float
    tail: float
    airspeed_kcas: float = 113.0

    @property
    def key(self) -> str:
        return f"w{self.wing:.6f}_t{self.tail:.6f}_v{self.airspeed_kcas:.3f}"


def grid(wing_steps: int, tail_steps: int) -> list[ClimbPoint]:
    """An even grid over [0, 1] x [0, 1], tail fastest."""
    if wing_steps < 1 or tail_steps < 1:
        raise ValueError("a grid needs at least one step per axis")
    ws = np.linspace(0.0, 1.0, wing_steps) if wing_steps > 1 else np.array([0.0])
    ts = np.linspace(0.0, 1.0, tail_steps) if tail_steps > 1 else np.array([0.0])
    return [ClimbPoint(float(w), float(t)) for w in ws for t in ts]


def _request(airspeed_kcas: float) -> dict:
    request = conditions.condition("table3")
    request["airspeed_kts"] = airspeed_kcas
    return request


@lru_cache(maxsize=8)
def _clean(airspeed_kcas: float, duration_sec: float) -> tuple[TrimResult, float]:
    """The clean trim and the clean climb's final altitude (deterministic, cached per process)."""
    clean_trim = trim(C208B(), **_request(airspeed_kcas))
    data = _fly(Icing(), airspeed_kcas, clean_trim.throttle_norm, duration_sec)[1]
    return clean_trim, float(data["altitude_ft"][-1])


def _trimmed(icing: Icing, airspeed_kcas: float, throttle: float) -> tuple[C208B, TrimResult]:
    """A fresh model with ``icing``, trimmed in the Table 3 climb at ``throttle``."""
    model = C208B()
    icing.apply(model)
    request = _request(airspeed_kcas)
    request.pop("rate_of_climb_fpm", None)
    request["throttle"] = throttle
    return model, trim(model, **request)


def _record(model: C208B, props: Sequence, duration_sec: float, every: int = SAMPLE_EVERY) -> np.ndarray:
    """Fly ``duration_sec`` and sample ``props`` every ``every`` steps (names checked once,
    then read from their nodes)."""
    for prop in props:
        model.get(prop)
    pm = model.fdm.get_property_manager()
    nodes = [pm.get_node(str(prop)) for prop in props]
    rows = []
    steps = round(duration_sec / model.fdm.get_delta_t())
    for k in range(steps + 1):
        if k % every == 0 or k == steps:
            rows.append([node.get_double_value() for node in nodes])
        if k < steps and not model.fdm.run():
            break
    return np.array(rows)


def _fly(icing: Icing, airspeed_kcas: float, throttle: float, duration_sec: float):
    """Trim iced at ``throttle`` and fly the climb with the climb pilot; returns the trim and
    the time histories the metrics need."""
    model, t = _trimmed(icing, airspeed_kcas, throttle)
    model.set(P.CLIMB_PILOT_ENGAGE, 1.0)
    model.set(P.CLIMB_PILOT_TARGET, airspeed_kcas)
    names = ("time", "altitude_ft", "roc_fps", "alpha_deg", "wing_margin", "tail_margin")
    props = (P.SIM_TIME, P.ALTITUDE, P.CLIMB_RATE, P.ALPHA_DEG, P.WING_STALL_MARGIN, P.TAIL_STALL_MARGIN)
    arr = _record(model, props, duration_sec)
    return t, {n: arr[:, i] for i, n in enumerate(names)}


def _new_record(columns: Sequence[str], **fields) -> dict:
    """A result row: NaN everywhere but the given fields, status ok until told otherwise."""
    out: dict = dict.fromkeys(columns, float("nan"))
    out.update(status="ok", message="", **fields)
    return out


def _failed(out: dict, exc: Exception) -> dict:
    """Record a point that could not be flown: no trim, or an invalid request."""
    out.update(status="trim_failed" if isinstance(exc, TrimError) else "invalid", message=str(exc)[:500])
    return out


def clean_references(points: Iterable[ClimbPoint], duration_sec: float) -> dict:
    """The clean trim and final altitude for each airspeed of ``points`` (computed once,
    in the calling process, instead of once per worker)."""
    return {v: _clean(v, duration_sec) for v in sorted({p.airspeed_kcas for p in points})}


def climb_point(point: ClimbPoint, duration_sec: float = 700.0, references: dict | None = None) -> dict:
    """Fly one point; never raises for a physical failure, records it as a status.
    ``references`` (from :func:`clean_references`) saves each worker the clean climb."""
    out = _new_record(
        RESULT_COLUMNS,
        wing_severity=point.wing,
        tail_severity=point.tail,
        airspeed_kcas=point.airspeed_kcas,
        duration_sec=duration_sec,
    )
    try:
        icing = Icing(wing=point.wing, tail=point.tail)
        if references is not None and point.airspeed_kcas in references:
            clean_trim, clean_end = references[point.airspeed_kcas]
        else:
            clean_trim, clean_end = _clean(point.airspeed_kcas, duration_sec)
        iced_trim, data = _fly(icing, point.airspeed_kcas, clean_trim.throttle_norm, duration_sec)
    except (TrimError, ValueError) as exc:
        return _failed(out, exc)
    values = np.concatenate([v for v in data.values()])
    if not np.all(np.isfinite(values)):
        out.update(status="diverged", message="NaN or infinite values in the run")
        return out
    if np.max(np.abs(data["alpha_deg"])) > ALPHA_LIMIT_DEG:
        out.update(status="diverged", message=f"|alpha| above {ALPHA_LIMIT_DEG} deg")
        return out
    lo, hi = ALTITUDE_BOUNDS_FT
    if data["altitude_ft"].min() < lo or data["altitude_ft"].max() > hi:
        out.update(status="diverged", message=f"altitude outside [{lo}, {hi}] ft")
        return out
    window = (data["time"] >= INITIAL_WINDOW_SEC[0]) & (data["time"] <= INITIAL_WINDOW_SEC[1])
    if not window.any():  # a short run: its last second
        window = data["time"] >= data["time"][-1] - 1.0
    out.update(
        initial_rate_of_climb_fpm=float(np.mean(data["roc_fps"][window]) * 60.0),
        altitude_at_end_ft=float(data["altitude_ft"][-1]),
        altitude_shortfall_ft=float(clean_end - data["altitude_ft"][-1]),
        drag_increase_counts=float((iced_trim.CD - clean_trim.CD) * 1e4),
        trim_alpha_increase_deg=float(iced_trim.alpha_deg - clean_trim.alpha_deg),
        min_wing_stall_margin_deg=float(np.min(data["wing_margin"])),
        min_tail_stall_margin_deg=float(np.min(data["tail_margin"])),
    )
    return out


OVERSHOOT_COLUMNS = (
    "overshoot_deg",
    "overshoot_duration_sec",
    "wing_severity",
    "tail_severity",
    "status",
    "message",
    "run_sec",
    "peak_alpha_deg",
    "peak_theta_deg",
    "min_wing_stall_margin_deg",
    "min_tail_stall_margin_deg",
    "stalled",
)


@dataclass(frozen=True)
class OvershootPoint:
    """A case-3 overcontrol: an elevator singlet of ``overshoot_deg`` (nose up negative)
    for ``duration_sec`` at the start of the Table 3 climb; the climb pilot holds
    airspeed from the end of the overshoot, as in case 3."""

    overshoot_deg: float
    duration_sec: float
    wing: float
    tail: float

    @property
    def key(self) -> str:
        return f"e{self.overshoot_deg:.4f}_d{self.duration_sec:.3f}_w{self.wing:.6f}_t{self.tail:.6f}"


def overshoot_point(point: OvershootPoint, run_sec: float = 30.0) -> dict:
    """Fly one overcontrol; ``stalled`` when a stall margin went below zero."""
    out = _new_record(
        OVERSHOOT_COLUMNS,
        overshoot_deg=point.overshoot_deg,
        overshoot_duration_sec=point.duration_sec,
        wing_severity=point.wing,
        tail_severity=point.tail,
        run_sec=run_sec,
    )
    try:
        icing = Icing(wing=point.wing, tail=point.tail)
        clean_trim, _ = _clean(113.0, 0.0)
        model, _ = _trimmed(icing, 113.0, clean_trim.throttle_norm)
    except (TrimError, ValueError) as exc:
        return _failed(out, exc)
    # As in case 3: the pilot overcontrols, then holds airspeed again.
    model.set(P.CLIMB_PILOT_ENGAGE, 1.0)
    model.set(P.CLIMB_PILOT_START, point.duration_sec)
    model.set(P.INPUT_SHAPE, float(SHAPES["singlet"]))
    model.set(P.INPUT_AMPLITUDE, point.overshoot_deg)
    model.set(P.INPUT_START, 0.0)
    model.set(P.INPUT_DURATION, point.duration_sec)
    props = (P.ALPHA_DEG, P.THETA_DEG, P.WING_STALL_MARGIN, P.TAIL_STALL_MARGIN)
    # Every step: peaks of a short-period response are sharp.
    arr = _record(model, props, run_sec, every=1)
    if not np.all(np.isfinite(arr)):
        out.update(status="diverged", message="NaN or infinite values in the run")
        return out
    out.update(
        peak_alpha_deg=float(arr[:, 0].max()),
        peak_theta_deg=float(arr[:, 1].max()),
        min_wing_stall_margin_deg=float(arr[:, 2].min()),
        min_tail_stall_margin_deg=float(arr[:, 3].min()),
        stalled=bool(arr[:, 2].min() < 0.0 or arr[:, 3].min() < 0.0),
    )
    return out


def overshoot_grid(
    sizes_deg: Sequence[float], durations_sec: Sequence[float], severities: Sequence[float], surfaces: str = "both"
) -> list[OvershootPoint]:
    """Overshoot size x duration x severity; ``surfaces`` 'both', 'wing' or 'tail' carry the severity."""
    if surfaces not in ("both", "wing", "tail"):
        raise ValueError(f"surfaces must be 'both', 'wing' or 'tail', got {surfaces!r}")
    points = []
    for s in severities:
        wing = s if surfaces in ("both", "wing") else 0.0
        tail = s if surfaces in ("both", "tail") else 0.0
        points += [
            OvershootPoint(float(a), float(d), float(wing), float(tail)) for a in sizes_deg for d in durations_sec
        ]
    return points


def largest_safe_overshoot(table: pd.DataFrame) -> pd.DataFrame:
    """Per severity and duration, the largest nose-up overshoot (deg) flown without a stall."""
    ok = table[table["status"] == "ok"].copy()
    ok["severity"] = ok[["wing_severity", "tail_severity"]].max(axis=1)
    rows = []
    for (sev, dur), group in ok.groupby(["severity", "overshoot_duration_sec"]):
        safe = group[~group["stalled"].astype(bool)]
        rows.append(
            {
                "severity": sev,
                "overshoot_duration_sec": dur,
                "largest_safe_overshoot_deg": float(safe["overshoot_deg"].abs().max()) if len(safe) else 0.0,
            }
        )
    return pd.DataFrame(rows)


def plot_envelope(table: pd.DataFrame, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    env = largest_safe_overshoot(table)
    fig, ax = plt.subplots(figsize=(7, 5))
    # Shrinking markers and distinct dashes keep coinciding durations visible.
    styles = itertools.cycle(zip(("-", "--", ":", "-."), (11, 8, 5, 3), strict=True))
    for (dur, group), (line, size) in zip(env.groupby("overshoot_duration_sec"), styles, strict=False):
        ax.plot(
            group["severity"],
            group["largest_safe_overshoot_deg"],
            linestyle=line,
            marker="o",
            markersize=size,
            label=f"held {dur:g} s",
        )
    ax.set_xlabel("icing severity")
    ax.set_ylabel("largest nose-up elevator overshoot without a stall (deg)")
    ax.set_title("Overcontrol envelope, Table 3 climb")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _write_atomic(path: Path, record: dict) -> None:
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    tmp.write_text(json.dumps(record, sort_keys=True), encoding="utf-8")
    os.replace(tmp, path)  # atomic on POSIX: a point file is whole or absent


def _table(points: Sequence, directory: Path, columns: Sequence[str]) -> pd.DataFrame:
    records = [json.loads((directory / f"{p.key}.json").read_text(encoding="utf-8")) for p in points]
    return pd.DataFrame.from_records(records, columns=list(columns))


def run_sweep(
    points: Iterable[ClimbPoint],
    out_dir: Path,
    duration_sec: float = 700.0,
    workers: int | None = None,
    scheduler: str | object | None = None,
    progress: Callable[[int, int], None] | None = None,
    max_new_points: int | None = None,
    point_function: Callable = climb_point,
    columns: Sequence[str] = RESULT_COLUMNS,
    table_name: str = "sweep.csv",
) -> pd.DataFrame:
    """Run every point not already in ``out_dir/points`` and return the whole table.

    ``point_function(point, duration_sec)`` computes one point (``climb_point`` for
    severity maps, ``overshoot_point`` for overcontrol envelopes) and never raises for
    a physical failure; its dict holds ``columns``.

    ``scheduler``: None for a local process pool (``workers`` processes, default every
    core), a Dask scheduler address, or a ``distributed.Client``. ``max_new_points``
    stops after that many new points (an interrupted sweep, for tests and batches).
    """
    points = list(points)
    if not points:
        raise ValueError("no points to run")
    keys = [p.key for p in points]
    if len(set(keys)) != len(keys):
        raise ValueError("duplicate points in the sweep")
    directory = Path(out_dir) / "points"
    directory.mkdir(parents=True, exist_ok=True)
    todo = [p for p in points if not (directory / f"{p.key}.json").exists()]
    if max_new_points is not None:
        todo = todo[:max_new_points]
    counter = {"done": len(points) - len(todo)}

    def tick() -> None:
        counter["done"] += 1
        if progress:
            progress(counter["done"], len(points))

    if progress:
        progress(counter["done"], len(points))
    if todo and point_function is climb_point:
        try:
            point_function = partial(climb_point, references=clean_references(todo, duration_sec))
        except TrimError:
            pass  # the points report it themselves
    if todo:
        if scheduler is None:
            _run_local(point_function, todo, directory, duration_sec, workers, tick)
        else:
            _run_dask(point_function, todo, directory, duration_sec, scheduler, tick)
    finished = [p for p in points if (directory / f"{p.key}.json").exists()]
    table = _table(finished, directory, columns)
    table.to_csv(Path(out_dir) / table_name, index=False)
    return table


def _run_local(function, todo, directory, duration_sec, workers, tick) -> None:
    workers = workers or os.cpu_count() or 1
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        futures = {pool.submit(function, p, duration_sec): p for p in todo}
        for future in as_completed(futures):
            _write_atomic(directory / f"{futures[future].key}.json", future.result())
            tick()


def _run_dask(function, todo, directory, duration_sec, scheduler, tick) -> None:
    from distributed import Client
    from distributed import as_completed as dask_completed

    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        futures = {client.submit(function, p, duration_sec, pure=False): p for p in todo}
        by_key = {f.key: p for f, p in futures.items()}
        for future in dask_completed(list(futures)):
            _write_atomic(directory / f"{by_key[future.key].key}.json", future.result())
            tick()
    finally:
        if client is not scheduler:
            client.close()


_MAP_PANELS = (
    ("initial_rate_of_climb_fpm", "Initial rate of climb (ft/min)"),
    ("altitude_shortfall_ft", "Altitude shortfall at the end (ft)"),
    ("drag_increase_counts", "Drag increase (counts)"),
    ("trim_alpha_increase_deg", "Trim alpha increase (deg)"),
    ("min_wing_stall_margin_deg", "Min wing stall margin (deg)"),
    ("min_tail_stall_margin_deg", "Min tail stall margin (deg)"),
)


def plot_maps(table: pd.DataFrame, path: Path) -> None:
    """Heat maps of the sweep over wing x tail severity."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ws = np.sort(table["wing_severity"].unique())
    ts = np.sort(table["tail_severity"].unique())
    fig, axes = plt.subplots(2, 3, figsize=(13, 8))
    for ax, (col, title) in zip(axes.flat, _MAP_PANELS, strict=True):
        grid_values = table.pivot_table(index="tail_severity", columns="wing_severity", values=col).reindex(
            index=ts, columns=ws
        )
        mesh = ax.imshow(
            grid_values.to_numpy(),
            origin="lower",
            aspect="auto",
            extent=(ws.min(), ws.max() or 1, ts.min(), ts.max() or 1),
        )
        fig.colorbar(mesh, ax=ax)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("wing severity")
        ax.set_ylabel("tail severity")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
