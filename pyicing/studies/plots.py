"""Figures of the studies (matplotlib's object API: no backend is selected)."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ..outputs import write_png
from .overshoot import largest_safe_overshoot

_MAP_PANELS = (
    ("initial_rate_of_climb_fpm", "Initial rate of climb (ft/min)"),
    ("altitude_shortfall_ft", "Altitude shortfall at the end (ft)"),
    ("drag_increase_counts", "Drag increase (counts)"),
    ("trim_alpha_increase_deg", "Trim alpha increase (deg)"),
    ("min_wing_stall_margin_deg", "Min wing stall margin (deg)"),
    ("min_tail_stall_margin_deg", "Min tail stall margin (deg)"),
)


def _save(fig: Figure, path: Path, prov: dict) -> None:
    write_png(path, fig, prov, dpi=100)


def plot_maps(table: pd.DataFrame, path: Path) -> None:
    """Heat maps over wing x tail severity; points outside the envelope are blank."""
    ws = np.sort(table["wing_severity"].unique())
    ts = np.sort(table["tail_severity"].unique())
    fig = Figure(figsize=(13, 8))
    axes = fig.subplots(2, 3)
    for ax, (col, title) in zip(axes.flat, _MAP_PANELS, strict=True):
        values = table.pivot_table(index="tail_severity", columns="wing_severity", values=col, dropna=False)
        values = values.reindex(index=ts, columns=ws)
        mesh = ax.imshow(
            values.to_numpy(dtype=float),
            origin="lower",
            aspect="auto",
            extent=(ws.min(), ws.max() or 1, ts.min(), ts.max() or 1),
        )
        fig.colorbar(mesh, ax=ax)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("wing severity")
        ax.set_ylabel("tail severity")
    fig.tight_layout()
    _save(fig, path, table.attrs.get("provenance", {}))


def plot_envelope(table: pd.DataFrame, path: Path) -> None:
    """Largest safe overshoot against severity; open triangles mark 'at least' (the grid's
    top was safe), crosses at zero 'none safe'."""
    env = largest_safe_overshoot(table)
    fig = Figure(figsize=(7, 5))
    ax = fig.subplots()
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
    ax.plot([], [], "^", mfc="none", color="k", label="at least (every size safe)")
    ax.plot([], [], "x", color="k", label="none safe")
    ax.set_xlabel("icing severity")
    ax.set_ylabel("largest nose-up elevator overshoot flown ok (deg)")
    ax.set_title("Overcontrol envelope, Table 3 climb")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    _save(fig, path, table.attrs.get("provenance", {}))
