"""The three figures of the engine flown in the airplane: the step, the glide, the reverse.

Each takes the runs of :mod:`pyicing.performance.engine_flights` and
:mod:`pyicing.performance.engine_glide` and returns a matplotlib Figure (the object API;
no pyplot), with the public limits drawn on it.
"""

from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from .engine_flights import (
    REGULATION_FRACTION,
    REGULATION_TIME_S,
    power_fraction,
    reverse_numbers,
    step_times,
)
from .engine_glide import glide_numbers

# --- public limits drawn on the figures ----------------------------------------------------

# The regulation's bound (14 CFR 33.73(b)) is REGULATION_FRACTION within REGULATION_TIME_S.
# docs/powerplant.md, "Dynamics": the rig at 15,000 ft ISA, 142 KTAS, equations of motion
# frozen, gives 90 % of the power change at 3.2 s and 95 % at 3.8 s; the time constants
# behind it (the fuel control's rate limit) are estimates, not published PT6 data.
DOCS_ESTIMATE_S = {0.90: 3.2, 0.95: 3.8}
TORQUE_LIMIT_LBFT = 1865.0  # FAA TCDS A37CE, at 1900 rpm


def _axes(fig: Figure, ylabels: list[str]) -> list:
    grid = fig.add_gridspec(2, 2)
    axes = []
    for i, label in enumerate(ylabels):
        ax = fig.add_subplot(grid[divmod(i, 2)], sharex=axes[0] if axes else None)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        if i >= 2:
            ax.set_xlabel("Time from the lever movement (s)")
        axes.append(ax)
    return axes


def _legend(fig: Figure, ncols: int = 3) -> None:
    handles: dict[str, object] = {}
    for ax in fig.axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncols=ncols, fontsize=8)


def step_figure(steps: list[pd.DataFrame]) -> Figure:
    """Power fraction, torque, Ng and thrust against time, with 14 CFR 33.73(b)'s bound and
    the docs' estimated times.

    Parameters
    ----------
    steps : list of pandas.DataFrame
        :func:`~pyicing.performance.engine_flights.step_response` runs (two are coloured; the first sets the time axis).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (matplotlib's object API; no pyplot).
    """
    fig = Figure(figsize=(10, 7.2), layout="constrained")
    ax_p, ax_q, ax_ng, ax_t = _axes(
        fig,
        ["Power fraction, idle -> available (-)", "Propeller torque (ft-lbf)", "Ng (%)", "Thrust (lbf)"],
    )
    styles = (("tab:blue", "-", 2.4), ("tab:red", "--", 1.4))  # the fractions coincide: dashed over solid
    end = float(steps[0]["time_sec"].iloc[-1])
    for frame, (color, style, width) in zip(steps, styles, strict=False):
        n = step_times(frame)
        label = (
            f"{frame.attrs['altitude_ft']:,.0f} ft, {frame.attrs['kcas']:.0f} KCAS: 90 % at {n['t90_s']:.1f} s, "
            f"95 % at {n['t95_s']:.1f} s ({n['t95_takeoff_s']:.1f} s to 95 % of takeoff power); "
            f"airspeed within {n['kcas_excursion_kt']:.1f} kn, altitude {n['altitude_change_ft']:+.0f} ft in 10 s"
        )
        t = frame["time_sec"]
        line = {"color": color, "linestyle": style, "linewidth": width}
        ax_p.plot(t, power_fraction(frame), label=label, **line)
        ax_q.plot(t, frame["torque_lbft"], **line)
        ax_ng.plot(t, frame["ng_pct"], **line)
        ax_t.plot(t, frame["thrust_lbs"], **line)
    ax_p.fill_between(
        [REGULATION_TIME_S, end],
        -0.05,
        REGULATION_FRACTION,
        color="0.85",
        zorder=0,
        label="14 CFR 33.73(b) bound: below 95 % of takeoff power after 5 s from flight idle is not allowed",
    )
    ax_p.axhline(REGULATION_FRACTION, color="k", linestyle=":", linewidth=0.8)
    ax_p.plot(
        list(DOCS_ESTIMATE_S.values()),
        list(DOCS_ESTIMATE_S),
        "D",
        color="tab:green",
        markerfacecolor="none",
        markersize=7,
        label="docs/powerplant.md estimate (rig, 15,000 ft, airframe frozen): 90 % at 3.2 s, 95 % at 3.8 s",
    )
    ax_q.axhline(TORQUE_LIMIT_LBFT, color="k", linestyle=":", linewidth=0.8, label="torque limit 1865 ft-lbf (TCDS)")
    ax_p.set_ylim(-0.05, 1.08)
    ax_p.set_xlim(float(steps[0]["time_sec"].iloc[0]), float(steps[0]["time_sec"].iloc[-1]))
    fig.suptitle(
        "PT6A-114A power lever flight idle -> maximum in the C208B (JSBSim), airspeed held by the climb pilot",
        fontsize=11,
    )
    _legend(fig, ncols=1)
    return fig


def glide_figure(feathered: pd.DataFrame, windmilling: pd.DataFrame, from_s: float = 60.0) -> Figure:
    """Airspeed, rate of descent, propeller rpm and thrust of a feathered and a windmilling glide.

    Parameters
    ----------
    feathered, windmilling : pandas.DataFrame
        :func:`~pyicing.performance.engine_glide.glide` runs at the same speed, feathered and not.
    from_s : float
        Start of the part the glide ratios (in the legend) are measured on.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = Figure(figsize=(10, 7.2), layout="constrained")
    ax_v, ax_h, ax_n, ax_t = _axes(
        fig, ["Calibrated airspeed (kn)", "Rate of descent (ft/min)", "Propeller rpm", "Thrust (lbf)"]
    )
    for frame, color, what in (
        (feathered, "tab:blue", "feathered"),
        (windmilling, "tab:orange", "windmilling, not feathered"),
    ):
        g = glide_numbers(frame, from_s)
        label = (
            f"idle, {what}: glide ratio {g['glide_ratio']:.2f} from {from_s:.0f} s "
            f"(trim {g['trimmed_glide_ratio']:.2f}), {g['descent_fpm']:.0f} ft/min"
        )
        t = frame["time_sec"]
        ax_v.plot(t, frame["kcas"], color=color, label=label)
        ax_h.plot(t, -frame["climb_rate_fpm"], color=color)
        ax_n.plot(t, frame["rpm"], color=color)
        ax_t.plot(t, frame["thrust_lbs"], color=color)
    kcas = feathered.attrs["kcas"]
    ax_v.axhline(kcas, color="k", linestyle="--", linewidth=0.8, label=f"held: {kcas:.1f} KCAS, the model's best glide")
    for ax in (ax_v, ax_h, ax_n, ax_t):
        ax.axvspan(from_s, float(feathered["time_sec"].iloc[-1]), color="0.9", zorder=0)
    ax_t.set_ylim(-60.0, 20.0)
    ax_t.annotate(
        "level flight before: " + f"{feathered['thrust_lbs'].iloc[0]:.0f} lbf",
        xy=(0.02, 0.92),
        xycoords="axes fraction",
        fontsize=8,
    )
    ax_v.set_xlim(float(feathered["time_sec"].iloc[0]), float(feathered["time_sec"].iloc[-1]))
    fig.suptitle(
        f"C208B glide from level flight at {feathered.attrs['altitude_ft']:,.0f} ft: power lever to idle at 0 s "
        "(shaded: where the glide ratio is measured)",
        fontsize=11,
    )
    _legend(fig, ncols=1)
    return fig


def reverse_figure(frame: pd.DataFrame) -> Figure:
    """Thrust (with the BETA blade travel), propeller rpm, Ng and ground speed of the reverse.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`~pyicing.performance.engine_flights.reverse_on_ground`.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = Figure(figsize=(10, 7.2), layout="constrained")
    ax_t, ax_n, ax_ng, ax_v = _axes(fig, ["Thrust (lbf)", "Propeller rpm", "Ng (%)", "Ground speed (kn)"])
    r = reverse_numbers(frame)
    t = frame["time_sec"]
    ax_t.plot(
        t,
        frame["thrust_lbs"],
        color="tab:purple",
        label=f"thrust: {r['thrust_before_lbs']:+.0f} lbf at IDLE -> {r['thrust_final_lbs']:+.0f} lbf, "
        f"negative from {r['t_negative_s']:.1f} s, 90 % at {r['t90_s']:.1f} s",
    )
    ax_t.axhline(0.0, color="k", linewidth=0.6)
    ax_b = ax_t.twinx()
    ax_b.plot(t, frame["beta_blade"], color="0.5", linestyle="--", label="BETA blade travel (right axis, 0 .. 1)")
    ax_b.set_ylabel("BETA blade (-)")
    ax_b.set_ylim(-0.05, 1.05)
    ax_n.plot(t, frame["rpm"], color="tab:purple")
    ax_ng.plot(t, frame["ng_pct"], color="tab:purple")
    ax_v.plot(
        t,
        frame["ground_speed_kts"],
        color="tab:purple",
        linestyle="-.",
        label=f"ground speed: {r['ground_speed_start_kts']:.0f} -> {r['ground_speed_end_kts']:.0f} kn "
        f"({r['deceleration_kt_per_s']:.1f} kn/s over the last 5 s, no brakes)",
    )
    ax_n.set_ylim(1850.0, 1950.0)
    ax_t.set_xlim(float(t.iloc[0]), float(t.iloc[-1]))
    fig.suptitle(
        "C208B on the ground roll, sea level: power lever from IDLE into full reverse (BETA 0 -> 1) at 0 s",
        fontsize=11,
    )
    _legend(fig, ncols=1)
    return fig
