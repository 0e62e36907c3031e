"""Figures of the studies: the severity maps of the climb and the overcontrol envelope.

Each map cell is centred on its grid point (``pcolormesh`` over cell edges half a grid step
outside the grid values), the ticks sit at the grid values, a point that is not ``ok`` is
marked by its status (:data:`STATUS_MARKS`) and every colour bar carries its unit. Where
the paper published a value at a point of the map (cases 1-3), a star filled with the
colour of the paper's value sits there, its number beside it: a star that disappears into
its cell is a match. Each figure has one legend, below its panels.

matplotlib's object API only: no backend is selected and pyplot is never imported.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib import patheffects
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..core.outputs import DEFAULT_DPI, figure_file_name, write_figure
from ..core.units import COUNTS_PER_UNIT_CD
from ..paper.cases import CASES
from ..paper.numbers import paper
from .overshoot import largest_safe_overshoot

# (column, title, colour-bar unit)
MAP_PANELS = (
    ("initial_rate_of_climb_fpm", "Initial rate of climb", "ft/min"),
    ("altitude_shortfall_ft", "Altitude shortfall at the end", "ft"),
    ("drag_increase_counts", "Drag increase", "counts"),
    ("trim_alpha_increase_deg", "Trim alpha increase", "deg"),
    ("min_wing_stall_margin_deg", "Min wing stall margin", "deg"),
    ("min_tail_stall_margin_deg", "Min tail stall margin", "deg"),
)
# A point that is not ok: (marker, legend label) by status.
STATUS_MARKS = {
    "stalled": ("o", "stalled (a stall margin below zero)"),
    "departed": ("^", "departed (outside the data or limits)"),
    "diverged": ("x", "failed (no trim) or diverged: no value"),
    "failed": ("x", "failed (no trim) or diverged: no value"),
}
PAPER_LABEL = "published (paper), filled with its value's colour"
BOUNDARY_LABEL = "largest safe overshoot (upper edge of its cell)"
MAPS_FILE = "severity-maps"
ENVELOPE_FILE = "overshoot-envelope"
_OUTLINE = [patheffects.withStroke(linewidth=3, foreground="white")]
_MAX_TICK_LABELS = 11


def cell_edges(values) -> np.ndarray:
    """The edges of cells centred on the grid ``values``.

    Parameters
    ----------
    values : array_like
        Grid values (sorted and made unique here).

    Returns
    -------
    numpy.ndarray
        One more edge than values: midway between neighbours, half a step outside the
        first and the last (a single value: +/- 0.5).
    """
    v = np.unique(np.asarray(values, dtype=float))
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    inner = (v[1:] + v[:-1]) / 2.0
    return np.concatenate(([v[0] - (v[1] - v[0]) / 2.0], inner, [v[-1] + (v[-1] - v[-2]) / 2.0]))


def _ticks(ax, axis: str, values: np.ndarray) -> None:
    """Ticks at the grid ``values``, every one labelled up to :data:`_MAX_TICK_LABELS`."""
    every = int(np.ceil(len(values) / _MAX_TICK_LABELS))
    labels = [f"{v:g}" if i % every == 0 else "" for i, v in enumerate(values)]
    if axis == "x":
        ax.set_xticks(values, labels, fontsize=7)
    else:
        ax.set_yticks(values, labels, fontsize=7)


def _mark_status(ax, table: pd.DataFrame, x: str, y: pd.Series | str) -> None:
    """Mark every point of ``table`` that is not ok by its status."""
    ys = table[y] if isinstance(y, str) else y
    for status, (marker, label) in STATUS_MARKS.items():
        rows = table["status"] == status
        if rows.any():
            ax.plot(
                table.loc[rows, x],
                ys[rows],
                marker,
                color="black",
                mfc="none",
                ms=7,
                mew=1.5,
                label=label,
                path_effects=_OUTLINE,
                clip_on=False,
            )


def _paper_star(ax, mesh, x: float, y: float, value: float, text: str) -> None:
    """The paper's value at (``x``, ``y``): a star filled with the colour it would have (the
    colour bar's end, and "off the scale" beside its number, beyond the map's range); left
    out where (``x``, ``y``) lies outside the map's cells."""
    (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
    if not (x0 <= x <= x1 and y0 <= y <= y1):
        return
    if not mesh.norm.vmin <= value <= mesh.norm.vmax:
        text += " (off the scale)"
    ax.plot(
        [x],
        [y],
        "*",
        ms=15,
        mfc=mesh.cmap(mesh.norm(value)),
        mec="black",
        mew=1.2,
        label=PAPER_LABEL,
        clip_on=False,
        zorder=4,
    )
    right = x > (x0 + x1) / 2  # the number on the inner side, clear of the colour bar
    ax.annotate(
        text,
        (x, y),
        xytext=(-7 if right else 7, -4),
        textcoords="offset points",
        fontsize=7,
        ha="right" if right else "left",
        va="top",
        bbox={"boxstyle": "square,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8},
    )


def _mesh(ax, xs: np.ndarray, ys: np.ndarray, values: np.ndarray, **kwargs):
    """``values`` (rows: ``ys``, columns: ``xs``) as cells centred on the grid points."""
    data = np.ma.masked_invalid(values)
    if data.mask.all():  # nothing to colour: a fixed range, so the norm has limits
        kwargs = {**kwargs, "vmin": 0.0, "vmax": 1.0}
    mesh = ax.pcolormesh(cell_edges(xs), cell_edges(ys), data, shading="flat", **kwargs)
    _ticks(ax, "x", xs)
    _ticks(ax, "y", ys)
    return mesh


def _legend(fig: Figure, extra: tuple = ()) -> None:
    """One legend for the figure, below its panels: every label once (none if nothing to say)."""
    handles: dict[str, object] = {}
    for ax in fig.axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    for handle in extra:
        handles.setdefault(handle.get_label(), handle)
    if PAPER_LABEL in handles:
        handles[PAPER_LABEL] = Line2D([], [], marker="*", ls="none", ms=12, mfc="white", mec="black")
    if handles:
        fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncols=3, fontsize=8)


def _new(fig: Figure | None, size: tuple[float, float]) -> Figure:
    if fig is None:
        return Figure(figsize=size, layout="constrained")
    if fig.get_layout_engine() is None:
        fig.set_layout_engine("constrained")
    return fig


def _paper_map_values(table: pd.DataFrame) -> dict[str, list[tuple[float, float, float, str]]]:
    """The paper's published values at points of the climb map: (wing, tail, value, text)
    by column; the shortfall only when the map flew the paper's 700 s."""
    ref = paper()
    durations = table["duration_sec"].dropna().unique() if "duration_sec" in table else []
    paper_climb = len(durations) == 1 and durations[0] == CASES["case1-clean"].duration_sec
    out: dict[str, list] = {}
    for key, label in (("case1", "case 1"), ("case2", "case 2")):
        c = ref.case(key)
        values = {
            "initial_rate_of_climb_fpm": c.initial_climb_rate_iced_fpm,
            "drag_increase_counts": c.drag_increase * COUNTS_PER_UNIT_CD,
            "trim_alpha_increase_deg": c.alpha_increase_deg,
        }
        if paper_climb:
            values["altitude_shortfall_ft"] = c.altitude_shortfall_ft
        for column, value in values.items():
            out.setdefault(column, []).append((c.wing_severity, c.tail_severity, value, f"{label}: {value:g}"))
    return out


def plot_maps(table: pd.DataFrame, fig: Figure | None = None) -> Figure:
    """Heat maps of the climb map over wing (x) and tail (y) severity.

    Parameters
    ----------
    table : pandas.DataFrame
        The climb map (:func:`pyicing.studies.run_climb_map`'s table): one row per point.
    fig : matplotlib.figure.Figure, optional
        Draw into this (empty) figure; a new one by default.

    Returns
    -------
    matplotlib.figure.Figure
        Six maps, each with its colour bar in its unit; points not ok are marked by status,
        the paper's cases 1-2 by a star; one legend below.
    """
    fig = _new(fig, (13, 8.5))
    ws = np.unique(table["wing_severity"].to_numpy(dtype=float))
    ts = np.unique(table["tail_severity"].to_numpy(dtype=float))
    paper = _paper_map_values(table)
    axes = fig.subplots(2, 3)
    for ax, (col, title, unit) in zip(axes.flat, MAP_PANELS, strict=True):
        values = table.pivot_table(index="tail_severity", columns="wing_severity", values=col, dropna=False)
        values = values.reindex(index=ts, columns=ws)
        mesh = _mesh(ax, ws, ts, values.to_numpy(dtype=float))
        fig.colorbar(mesh, ax=ax, label=unit)
        _mark_status(ax, table, "wing_severity", "tail_severity")
        for wing, tail, value, text in paper.get(col, []):
            _paper_star(ax, mesh, wing, tail, value, text)
        ax.set_title(f"{title} ({unit})", fontsize=10)
        ax.set_xlabel("wing severity")
        ax.set_ylabel("tail severity")
    durations = table["duration_sec"].dropna().unique() if "duration_sec" in table else []
    flown = f", {durations[0]:g} s" if len(durations) == 1 else ""
    fig.suptitle(f"Case-1 climb over wing x tail ice{flown}")
    _legend(fig)
    return fig


def _severity_label(table: pd.DataFrame) -> str:
    wing, tail = table["wing_severity"], table["tail_severity"]
    if (wing == tail).all():
        return "icing severity (wing and tail)"
    return "wing severity (tail clean)" if (tail == 0).all() else "tail severity (wing clean)"


def plot_envelope(table: pd.DataFrame, fig: Figure | None = None) -> Figure:
    """The overcontrol envelope: the largest safe overshoot against severity, then one map per
    duration of the peak alpha over severity (x) and overshoot size (y).

    Parameters
    ----------
    table : pandas.DataFrame
        The overshoot study's table (:func:`pyicing.studies.run_overshoot`).
    fig : matplotlib.figure.Figure, optional
        Draw into this (empty) figure; a new one by default.

    Returns
    -------
    matplotlib.figure.Figure
        The envelope (open triangles: "at least", the grid's top was safe; crosses at zero:
        "none safe") and the maps (points not ok marked by status, the safe edge as a step
        line, the paper's case 3 as a star on its duration's map); one legend below.
    """
    env = largest_safe_overshoot(table)
    durations = np.unique(table["overshoot_duration_sec"].to_numpy(dtype=float))
    panels = 1 + len(durations)
    ncols = 2 if panels > 1 else 1
    nrows = int(np.ceil(panels / ncols))
    fig = _new(fig, (6.0 * ncols, 4.6 * nrows + 0.8))
    axes = np.atleast_1d(fig.subplots(nrows, ncols)).ravel()
    for ax in axes[panels:]:
        ax.set_visible(False)
    table = table.assign(
        severity=table[["wing_severity", "tail_severity"]].max(axis=1), size=table["overshoot_deg"].abs()
    )
    severities = np.unique(table["severity"].to_numpy(dtype=float))
    sizes = np.unique(table["size"].to_numpy(dtype=float))
    xlabel = _severity_label(table)
    _envelope_lines(axes[0], env, severities, sizes, xlabel)
    peaks = table["peak_alpha_deg"].to_numpy(dtype=float)
    finite = peaks[np.isfinite(peaks)]
    norm = {"vmin": float(finite.min()), "vmax": float(finite.max())} if len(finite) else {}
    ref = paper().case3
    case3 = CASES["case3-iced"]
    both = (table["wing_severity"] == table["tail_severity"]).all()
    mesh = None
    for ax, dur in zip(axes[1:panels], durations, strict=True):
        group = table[table["overshoot_duration_sec"] == dur]
        values = group.pivot_table(index="size", columns="severity", values="peak_alpha_deg", dropna=False)
        values = values.reindex(index=sizes, columns=severities)
        mesh = _mesh(ax, severities, sizes, values.to_numpy(dtype=float), **norm)
        _mark_status(ax, group, "severity", "size")
        _boundary(ax, env[env["overshoot_duration_sec"] == dur], severities, sizes)
        if both and dur == ref.overshoot_duration_sec:
            severity = max(case3.icing.wing, case3.icing.tail)
            peak = ref.iced_alpha_peak_deg
            _paper_star(ax, mesh, severity, abs(ref.elevator_overshoot_deg), peak, f"case 3: peak alpha {peak:g}")
        ax.set_title(f"Peak alpha, overshoot held {dur:g} s", fontsize=10)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("nose-up elevator overshoot (deg)")
    if mesh is not None:
        fig.colorbar(mesh, ax=list(axes[1:panels]), label="peak alpha (deg)")
    fig.suptitle("Overcontrol envelope, Table 3 climb")
    extra = []
    if (env["bound"] == "at least").any():
        extra.append(Line2D([], [], marker="^", mfc="none", color="k", ls="none", label="at least (every size safe)"))
    if (env["bound"] == "none safe").any():
        extra.append(Line2D([], [], marker="x", color="k", ls="none", label="none safe"))
    _legend(fig, tuple(extra))
    return fig


def _envelope_lines(ax, env: pd.DataFrame, severities: np.ndarray, sizes: np.ndarray, xlabel: str) -> None:
    """The largest safe overshoot against severity, a line per duration."""
    # Shrinking markers and distinct dashes keep coinciding durations visible.
    styles = itertools.cycle(zip(("-", "--", ":", "-."), (11, 8, 5, 3), strict=True))
    for (dur, group), (line, size) in zip(env.groupby("overshoot_duration_sec"), styles, strict=False):
        (handle,) = ax.plot(
            group["severity"],
            group["largest_safe_overshoot_deg"],
            linestyle=line,
            marker="o",
            markersize=size,
            label=f"held {dur:g} s",
        )
        at_least = group[group["bound"] == "at least"]
        ax.plot(
            at_least["severity"],
            at_least["largest_safe_overshoot_deg"],
            "^",
            mfc="none",
            ms=size + 4,
            color=handle.get_color(),
        )
        none = group[group["bound"] == "none safe"]
        ax.plot(none["severity"], np.zeros(len(none)), "x", ms=size + 2, color=handle.get_color())
    _ticks(ax, "x", severities)
    ax.set_yticks(sizes, [f"{s:g}" for s in sizes], fontsize=7)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("largest nose-up overshoot flown ok (deg)")
    ax.set_title("Largest safe overshoot", fontsize=10)
    ax.grid(True, alpha=0.3)


def _boundary(ax, env: pd.DataFrame, severities: np.ndarray, sizes: np.ndarray) -> None:
    """The edge of the safe overshoots as a step line: over each severity's cell, the upper
    edge of its largest safe size (the lower edge of the grid where none is safe)."""
    y_edges = cell_edges(sizes)
    by_severity = env.set_index("severity")
    levels = []
    for s in severities:
        row = by_severity.loc[s] if s in by_severity.index else None
        if row is None or row["bound"] == "unknown":
            levels.append(np.nan)
        elif row["bound"] == "none safe":
            levels.append(y_edges[0])
        else:
            levels.append(y_edges[int(np.searchsorted(sizes, row["largest_safe_overshoot_deg"])) + 1])
    ax.stairs(levels, cell_edges(severities), baseline=None, color="black", linewidth=2.5, label=BOUNDARY_LABEL)


def figure_path(out_dir: Path | str, stem: str, fmt: str = "png") -> Path:
    """A study figure's file.

    Parameters
    ----------
    out_dir : Path or str
        The study's folder.
    stem : str
        The file name without suffix (:data:`MAPS_FILE`, :data:`ENVELOPE_FILE`).
    fmt : {"png", "svg", "pdf"}
        The format.

    Returns
    -------
    Path
        ``out_dir/stem.fmt``.

    Raises
    ------
    ValueError
        For another format.
    """
    return Path(out_dir) / figure_file_name(stem, fmt)


def write_maps(table: pd.DataFrame, out_dir: Path | str, fmt: str = "png", dpi: float = DEFAULT_DPI) -> Path:
    """Write :func:`plot_maps` of ``table`` to ``out_dir/severity-maps.fmt``.

    Parameters
    ----------
    table : pandas.DataFrame
        The climb map; ``table.attrs["provenance"]`` goes into the file's metadata.
    out_dir : Path or str
        The study's folder.
    fmt : {"png", "svg", "pdf"}
        The format.
    dpi : float
        Resolution; print quality by default.

    Returns
    -------
    Path
        The file written.
    """
    path = figure_path(out_dir, MAPS_FILE, fmt)
    return write_figure(path, plot_maps(table), table.attrs.get("provenance", {}), dpi)


def write_envelope(table: pd.DataFrame, out_dir: Path | str, fmt: str = "png", dpi: float = DEFAULT_DPI) -> Path:
    """Write :func:`plot_envelope` of ``table`` to ``out_dir/overshoot-envelope.fmt``.

    Parameters
    ----------
    table : pandas.DataFrame
        The overshoot study's table; ``table.attrs["provenance"]`` goes into the file's
        metadata.
    out_dir : Path or str
        The study's folder.
    fmt : {"png", "svg", "pdf"}
        The format.
    dpi : float
        Resolution; print quality by default.

    Returns
    -------
    Path
        The file written.
    """
    path = figure_path(out_dir, ENVELOPE_FILE, fmt)
    return write_figure(path, plot_envelope(table), table.attrs.get("provenance", {}), dpi)
