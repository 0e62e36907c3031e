#!/usr/bin/env python3
"""Engine step responses, a feathered glide and reverse thrust of the C208B.

The PT6A-114A powerplant (``engine/pt6a-114a.xml``) flown in the whole airplane, for the
issue "A real Super Cargomaster" (docs/powerplant-validation.md, "Step responses, glide and
reverse (figures)"). Everything is computed by JSBSim through :class:`pyicing.jsbsim.model.C208B`; every
write goes through the model's check (:meth:`pyicing.jsbsim.model.C208B.set`); Python only sets
levers, reads properties back and measures times and ratios on them.

Three manoeuvres, each a function returning a DataFrame with the time in ``time_sec``,
measured from the lever movement (negative before it):

* :func:`step_response`: the power lever from flight idle to maximum, from an idle
  descent trimmed at the given altitude and calibrated airspeed (Table 3 loading). The
  airplane flies on, and the climb pilot of ``systems/c208b-pilot.xml`` holds the
  calibrated airspeed with the elevator, so that the engine sees nearly the airspeed and
  altitude it started at while the airplane changes from descent to climb. The other way
  of isolating the engine, writing the initial condition again at each step, was not
  used: pyicing applies an initial condition with :meth:`pyicing.jsbsim.model.C208B.evaluate`,
  a dt = 0 evaluation under trim status at which the engine's states jump to their
  commands (docs/powerplant.md, "Exactness"), so the step would show no dynamics at all.
  The price of flying is that the airspeed and altitude move a little;
  :func:`step_times` reports by how much.
* :func:`glide`: from a level trim at 10,000 ft at the model's best glide speed
  (:func:`best_glide_kcas`), the power lever to idle and the propeller feathered (or not,
  for the windmilling comparison), the climb pilot holding that calibrated airspeed.
* :func:`reverse_on_ground`: the airplane rolling on its gear (JSBSim's ground
  reactions, sea level, no wind, no brakes), the lever from IDLE into full reverse.

Run::

    python tools/engine_responses.py --out docs/figures

writes ``engine-step.png``, ``engine-feathered-glide.png`` and ``engine-reverse.png``
(provenance in their PNG metadata, :func:`pyicing.core.outputs.write_figure`) and prints the
numbers read off them.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from scipy.optimize import minimize_scalar

from pyicing.core.outputs import check_output_dir, write_figure
from pyicing.core.provenance import provenance
from pyicing.core.units import FPS_TO_FPM, KTS_TO_FPS
from pyicing.flight.trim import trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.envelope import LIMITS
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions

# --- the conditions ------------------------------------------------------------------------

# Table 3 loading (8,704 lb, CG 0.34 cbar), calibrated airspeed (pyicing.paper.conditions).
TABLE3 = conditions.condition("table3")
STEP_CONDITIONS = ((15000.0, 113.0), (0.0, 100.0))  # (altitude ft, KCAS): the brief's two
GLIDE_ALTITUDE_FT = 10000.0
GLIDE_SEARCH_KCAS = (85.0, 130.0)  # above the 10,000 ft idle stall (trims fail at 75-80 KCAS)
REVERSE_GROUND_SPEED_KTS = 60.0  # a landing roll; Caravan pilots use full reverse down to about 30 kn

# --- public limits drawn on the figures ----------------------------------------------------

# 14 CFR 33.73(b): from flight idle to 95 % of rated takeoff power in not over 5 s (a
# static, stabilized test of the engine).
REGULATION_FRACTION = 0.95
REGULATION_TIME_S = 5.0
# docs/powerplant.md, "Dynamics": the rig at 15,000 ft ISA, 142 KTAS, equations of motion
# frozen, gives 90 % of the power change at 3.2 s and 95 % at 3.8 s; the time constants
# behind it (the fuel control's rate limit) are estimates, not published PT6 data.
DOCS_ESTIMATE_S = {0.90: 3.2, 0.95: 3.8}
TORQUE_LIMIT_LBFT = 1865.0  # FAA TCDS A37CE, at 1900 rpm

# --- what is read each frame -----------------------------------------------------------------

ENGINE = "propulsion/engine[0]/"
COLUMNS: dict[str, tuple[str, float]] = {
    # name: (property, factor)
    "kcas": (P.CALIBRATED_AIRSPEED.name, 1.0),
    "ktas": (P.TRUE_AIRSPEED_KTS.name, 1.0),
    "altitude_ft": (P.ALTITUDE.name, 1.0),
    "climb_rate_fpm": (P.CLIMB_RATE.name, FPS_TO_FPM),
    "distance_ft": ("position/distance-from-start-mag-mt", 1.0 / 0.3048),
    "ground_speed_kts": ("velocities/vg-fps", 1.0 / KTS_TO_FPS),
    "pilot_elevator_deg": (P.PILOT_ELEVATOR.name, 1.0),
    "wow": ("gear/wow", 1.0),
    "torque_lbft": (ENGINE + "propeller-torque-ftlb", 1.0),
    "ng_pct": (ENGINE + "n1", 1.0),
    "thrust_lbs": (ENGINE + "thrust-lbs", 1.0),
    "rpm": (ENGINE + "propeller-rpm", 1.0),
    "shaft_power_hp": (ENGINE + "power-hp", 1.0),
    "engine_power_hp": ("powerplant/gas-power-hp", 1.0),
    "power_available_hp": (P.SHAFT_POWER_AVAILABLE.name, 1.0),
    "feather_blade": (P.FEATHER_BLADE.name, 1.0),
    "beta_blade": (P.BETA_BLADE.name, 1.0),
}


def _row(model: C208B) -> list[float]:
    return [model.get(name) * factor for name, factor in COLUMNS.values()]


def fly(model: C208B, lead_s: float, duration_s: float, move: Callable[[C208B], None]) -> pd.DataFrame:
    """Fly ``model`` from its current state: ``lead_s`` seconds as it is, then ``move(model)``
    (the lever movement), then ``duration_s`` seconds.

    Parameters
    ----------
    model : C208B
        A model at its initial condition (trimmed or evaluated), simulation time 0.
    lead_s : float
        Seconds flown before the movement.
    duration_s : float
        Seconds flown after it.
    move : callable
        Writes the levers (through ``model.set``).

    Returns
    -------
    pandas.DataFrame
        ``time_sec`` (0 at the movement) and :data:`COLUMNS`, one row per JSBSim frame and
        one for the initial state. The engine's channel runs at 10 Hz, so its outputs
        change every 0.1 s.
    """
    dt = model.fdm.get_delta_t()
    steps_lead = round(lead_s / dt)
    steps_after = round(duration_s / dt)
    start = model.get(P.SIM_TIME)
    times, rows = [start], [_row(model)]
    for step in range(steps_lead + steps_after):
        if step == steps_lead:
            move(model)
            moved_at = model.get(P.SIM_TIME)
        model.run()
        times.append(model.get(P.SIM_TIME))
        rows.append(_row(model))
    if steps_after == 0:
        move(model)
        moved_at = model.get(P.SIM_TIME)
    frame = pd.DataFrame(rows, columns=list(COLUMNS))
    frame.insert(0, "time_sec", np.asarray(times) - moved_at)
    return frame


def _first_time(frame: pd.DataFrame, values: np.ndarray, level: float) -> float:
    """The first time after the movement at which ``values`` reach ``level`` (inf if never)."""
    after = frame["time_sec"].to_numpy() >= 0.0
    hit = after & (values >= level)
    return float(frame["time_sec"].to_numpy()[np.argmax(hit)]) if hit.any() else math.inf


# --- 1. power-lever step ---------------------------------------------------------------------


def step_response(altitude_ft: float, kcas: float, lead_s: float = 1.0, duration_s: float = 12.0) -> pd.DataFrame:
    """Power lever from flight idle to maximum at ``altitude_ft`` and ``kcas``, airspeed held.

    The airplane is trimmed in the idle descent at that altitude and calibrated airspeed
    (Table 3 loading, ISA), the climb pilot holds the airspeed, and after ``lead_s`` the
    power lever goes from 0 to 1 in one frame.

    Parameters
    ----------
    altitude_ft, kcas : float
        Where: altitude (ft) and calibrated airspeed (kn). At sea level the terrain is put
        1,000 ft lower, so that the trim and the descent are in free flight.
    lead_s, duration_s : float
        Seconds flown before and after the step.

    Returns
    -------
    pandas.DataFrame
        :func:`fly`'s columns; ``attrs`` hold the condition and the trim's flight-path angle.
    """
    model = C208B()
    if altitude_ft < 1000.0:
        model.set(P.IC_TERRAIN_ELEVATION, altitude_ft - 1000.0)
    start = trim(model, TABLE3.with_(altitude_ft=altitude_ft, airspeed_kts=kcas).with_target(throttle=0.0))
    _hold_airspeed(model, kcas)
    frame = fly(model, lead_s, duration_s, lambda m: m.set(P.THROTTLE_CMD, 1.0))
    frame.attrs.update(altitude_ft=altitude_ft, kcas=kcas, trim_gamma_deg=start.gamma_deg)
    return frame


def _hold_airspeed(model: C208B, kcas: float) -> None:
    model.set(P.CLIMB_PILOT_TARGET, kcas)
    model.set(P.CLIMB_PILOT_START, 0.0)
    model.set(P.CLIMB_PILOT_ENGAGE, 1)


def power_fraction(frame: pd.DataFrame) -> np.ndarray:
    """The engine's power as a fraction of its change from flight idle to full power.

    0 is the power before the step (flight idle), 1 the power available at the current
    condition (``powerplant/shaft-power-available-hp``, which follows the small changes of
    airspeed and altitude). It is never more than the fraction of takeoff power available,
    P / P_avail, which 14 CFR 33.73(b) measures, so a 95 % time read on it is the stricter.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`step_response`.

    Returns
    -------
    numpy.ndarray
        The fraction at each row.
    """
    before = frame["time_sec"].to_numpy() < 0.0
    idle = (
        float(frame["engine_power_hp"].to_numpy()[before][-1]) if before.any() else float(frame["engine_power_hp"][0])
    )
    available = frame["power_available_hp"].to_numpy()
    return (frame["engine_power_hp"].to_numpy() - idle) / (available - idle)


def step_times(frame: pd.DataFrame) -> dict[str, float]:
    """The numbers read off a step.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`step_response`.

    Returns
    -------
    dict
        Times (s after the lever moved) to 10, 90 and 95 % of the power change
        (:func:`power_fraction`) and to 95 % of takeoff power available (the regulation's
        measure, ``t95_takeoff_s``); power, torque, Ng and thrust before and at the end;
        the highest propeller speed; and how far the airspeed (largest deviation) and the
        altitude (change) moved in the first 10 s.
    """
    fraction = power_fraction(frame)
    takeoff = frame["engine_power_hp"].to_numpy() / frame["power_available_hp"].to_numpy()
    window = frame[(frame["time_sec"] >= 0.0) & (frame["time_sec"] <= 10.0)]
    kcas0 = float(frame["kcas"].iloc[0])
    return {
        "t10_s": _first_time(frame, fraction, 0.10),
        "t90_s": _first_time(frame, fraction, 0.90),
        "t95_s": _first_time(frame, fraction, 0.95),
        "t95_takeoff_s": _first_time(frame, takeoff, REGULATION_FRACTION),
        "power_idle_hp": float(frame["engine_power_hp"].iloc[0]),
        "power_final_hp": float(frame["engine_power_hp"].iloc[-1]),
        "torque_final_lbft": float(frame["torque_lbft"].iloc[-1]),
        "ng_idle_pct": float(frame["ng_pct"].iloc[0]),
        "ng_final_pct": float(frame["ng_pct"].iloc[-1]),
        "thrust_idle_lbs": float(frame["thrust_lbs"].iloc[0]),
        "thrust_final_lbs": float(frame["thrust_lbs"].iloc[-1]),
        "rpm_max": float(frame["rpm"].max()),
        "kcas_excursion_kt": float((window["kcas"] - kcas0).abs().max()),
        "altitude_change_ft": float(window["altitude_ft"].iloc[-1] - frame["altitude_ft"].iloc[0]),
    }


# --- 2. feathered glide ----------------------------------------------------------------------


def _glide_trim(model: C208B, kcas: float, altitude_ft: float):
    return trim(model, TABLE3.with_(altitude_ft=altitude_ft, airspeed_kts=kcas).with_target(throttle=0.0))


def best_glide_kcas(altitude_ft: float = GLIDE_ALTITUDE_FT) -> tuple[float, float]:
    """The model's own best glide speed: the calibrated airspeed of the shallowest steady
    glide at flight idle with the propeller feathered (Table 3 loading), found on JSBSim
    trims (:func:`pyicing.flight.trim.trim` at power lever 0, flight path solved for).

    Returns
    -------
    tuple of float
        The speed (KCAS, to 0.1 kn) and the steady glide ratio there, 1 / tan(-gamma).
    """
    model = C208B()
    model.set(P.FEATHER_CMD, 1)

    def gamma(kcas: float) -> float:
        return -_glide_trim(model, float(kcas), altitude_ft).gamma_deg

    best = minimize_scalar(gamma, bounds=GLIDE_SEARCH_KCAS, method="bounded", options={"xatol": 0.05})
    return float(best.x), 1.0 / math.tan(math.radians(float(best.fun)))


def glide(
    kcas: float,
    feather: bool = True,
    altitude_ft: float = GLIDE_ALTITUDE_FT,
    lead_s: float = 2.0,
    duration_s: float = 180.0,
) -> pd.DataFrame:
    """From a level trim at ``altitude_ft`` and ``kcas``: power lever to flight idle and, if
    ``feather``, the propeller feathered, the climb pilot holding ``kcas``.

    Parameters
    ----------
    kcas : float
        The glide speed held (and the level trim's speed).
    feather : bool
        Feather the propeller (else it windmills at flight idle, 1900 rpm governed).
    altitude_ft, lead_s, duration_s : float
        The trim altitude; seconds flown before and after the levers move.

    Returns
    -------
    pandas.DataFrame
        :func:`fly`'s columns; ``attrs`` hold the condition and the steady glide ratio
        of the trim at ``kcas``, idle, feathered or not (:func:`trimmed_glide_ratio`).
    """
    model = C208B()
    trim(model, TABLE3.with_(altitude_ft=altitude_ft, airspeed_kts=kcas).with_target(gamma_deg=0.0))
    _hold_airspeed(model, kcas)

    def move(m: C208B) -> None:
        m.set(P.THROTTLE_CMD, 0.0)
        m.set(P.FEATHER_CMD, 1 if feather else 0)

    frame = fly(model, lead_s, duration_s, move)
    frame.attrs.update(
        altitude_ft=altitude_ft,
        kcas=kcas,
        feather=feather,
        trimmed_glide_ratio=trimmed_glide_ratio(kcas, feather, altitude_ft),
    )
    return frame


def trimmed_glide_ratio(kcas: float, feather: bool, altitude_ft: float = GLIDE_ALTITUDE_FT) -> float:
    """The steady glide ratio of the JSBSim trim at flight idle.

    Parameters
    ----------
    kcas : float
        Calibrated airspeed (kn).
    feather : bool
        Propeller feathered or windmilling.
    altitude_ft : float
        Altitude of the trim.

    Returns
    -------
    float
        1 / tan(-gamma) of the trimmed flight-path angle gamma.
    """
    model = C208B()
    model.set(P.FEATHER_CMD, 1 if feather else 0)
    return 1.0 / math.tan(-math.radians(_glide_trim(model, kcas, altitude_ft).gamma_deg))


def glide_ratio(frame: pd.DataFrame, from_s: float = 60.0) -> float:
    """Distance flown over height lost, from ``from_s`` to the end of a glide.

    The distance is JSBSim's distance from the start over the ground
    (``position/distance-from-start-mag-mt``); there is no wind, so it is also the ratio
    through the air.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`glide`.
    from_s : float
        Start of the measurement (s after the levers moved), once the pilot holds the speed.

    Returns
    -------
    float
        The glide ratio.
    """
    part = frame[frame["time_sec"] >= from_s]
    distance = float(part["distance_ft"].iloc[-1] - part["distance_ft"].iloc[0])
    height = float(part["altitude_ft"].iloc[0] - part["altitude_ft"].iloc[-1])
    return distance / height


def glide_numbers(frame: pd.DataFrame, from_s: float = 60.0) -> dict[str, float]:
    """The numbers read off a glide.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`glide`.
    from_s : float
        Start of the steady part (s after the levers moved).

    Returns
    -------
    dict
        :func:`glide_ratio`, the trim's ratio, the mean and spread of the airspeed, the
        mean rate of descent, thrust and rpm from ``from_s`` on, and the height lost over
        the whole glide.
    """
    part = frame[frame["time_sec"] >= from_s]
    return {
        "glide_ratio": glide_ratio(frame, from_s),
        "trimmed_glide_ratio": float(frame.attrs.get("trimmed_glide_ratio", math.nan)),
        "kcas_mean": float(part["kcas"].mean()),
        "kcas_spread_kt": float(part["kcas"].max() - part["kcas"].min()),
        "descent_fpm": float(-part["climb_rate_fpm"].mean()),
        "thrust_lbs": float(part["thrust_lbs"].mean()),
        "rpm": float(part["rpm"].mean()),
        "altitude_lost_ft": float(frame["altitude_ft"].iloc[0] - frame["altitude_ft"].iloc[-1]),
    }


# --- 3. reverse on the ground ----------------------------------------------------------------


def reverse_on_ground(
    ground_speed_kts: float = REVERSE_GROUND_SPEED_KTS, lead_s: float = 2.0, duration_s: float = 10.0
) -> pd.DataFrame:
    """The airplane rolling on its gear at ``ground_speed_kts`` (sea level, ISA, no wind,
    flaps up, power lever at IDLE, no brakes), then the lever into full reverse.

    The initial condition puts the CG the gear's height above the runway, wings level, at
    zero pitch; ``lead_s`` lets the gear settle before the lever moves from BETA 0
    (IDLE) to 1 (maximum reverse) in one frame; the blades then travel for 2 s.

    Returns
    -------
    pandas.DataFrame
        :func:`fly`'s columns.
    """
    model = C208B()
    model.set_loading(TABLE3.weight_lbs, TABLE3.cg_fraction)
    model.set(P.IC_TERRAIN_ELEVATION, 0.0)
    model.set(P.IC_ALTITUDE, LIMITS.gear_height_ft)
    model.set(P.IC_TRUE_AIRSPEED, ground_speed_kts * KTS_TO_FPS)
    for angle in (P.IC_ALPHA, P.IC_BETA, P.IC_GAMMA, P.IC_PHI, P.IC_P, P.IC_Q, P.IC_R):
        model.set(angle, 0.0)
    model.set(P.THROTTLE_CMD, 0.0)
    model.set(P.ELEVATOR_CMD, 0.0)
    model.evaluate()
    frame = fly(model, lead_s, duration_s, lambda m: m.set(P.BETA_CMD, 1.0))
    frame.attrs.update(ground_speed_kts=ground_speed_kts)
    return frame


def reverse_numbers(frame: pd.DataFrame) -> dict[str, float]:
    """The numbers read off the reverse.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`reverse_on_ground`.

    Returns
    -------
    dict
        Thrust before and at the end; the times (s after the lever moved) the thrust turns
        negative and reaches 90 % of its change; Ng and rpm reached; ground speeds and the
        deceleration over the last 5 s; and whether the wheels stayed on the ground after
        the lever moved (``on_gear`` 1).
    """
    thrust = frame["thrust_lbs"].to_numpy()
    before, final = float(thrust[frame["time_sec"].to_numpy() < 0.0][-1]), float(thrust[-1])
    last = frame[frame["time_sec"] >= frame["time_sec"].iloc[-1] - 5.0]
    decel = -(last["ground_speed_kts"].iloc[-1] - last["ground_speed_kts"].iloc[0]) / (
        last["time_sec"].iloc[-1] - last["time_sec"].iloc[0]
    )
    return {
        "thrust_before_lbs": before,
        "thrust_final_lbs": final,
        "t_negative_s": _first_time(frame, -thrust, 1e-9),
        "t90_s": _first_time(frame, (thrust - before) / (final - before), 0.90),
        "ng_final_pct": float(frame["ng_pct"].iloc[-1]),
        "rpm_final": float(frame["rpm"].iloc[-1]),
        "rpm_max": float(frame["rpm"].max()),
        "ground_speed_start_kts": float(frame["ground_speed_kts"].iloc[0]),
        "ground_speed_end_kts": float(frame["ground_speed_kts"].iloc[-1]),
        "deceleration_kt_per_s": float(decel),
        "on_gear": float(frame["wow"][frame["time_sec"] >= 0.0].min()),
    }


# --- figures -------------------------------------------------------------------------------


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
        :func:`step_response` runs (two are coloured; the first sets the time axis).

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
        :func:`glide` runs at the same speed, feathered and not.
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
        A :func:`reverse_on_ground`.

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


# --- command line ------------------------------------------------------------------------------


def run_all() -> dict:
    """Fly every manoeuvre of the figures.

    Returns
    -------
    dict
        The runs (``steps``, ``feathered``, ``windmilling``, ``reverse``), the best glide
        speed and its trimmed glide ratio, and the numbers read off each run.
    """
    steps = [step_response(h, v) for h, v in STEP_CONDITIONS]
    kcas, ratio = best_glide_kcas()
    feathered = glide(round(kcas, 1), feather=True)
    windmilling = glide(round(kcas, 1), feather=False)
    reverse = reverse_on_ground()
    return {
        "steps": steps,
        "step_numbers": [step_times(s) for s in steps],
        "best_glide_kcas": kcas,
        "best_glide_trim_ratio": ratio,
        "feathered": feathered,
        "windmilling": windmilling,
        "glide_numbers": {"feathered": glide_numbers(feathered), "windmilling": glide_numbers(windmilling)},
        "reverse": reverse,
        "reverse_numbers": reverse_numbers(reverse),
    }


def _rounded(numbers: dict) -> dict:
    return {k: round(v, 3) if isinstance(v, float) and math.isfinite(v) else v for k, v in numbers.items()}


def main(argv: list[str] | None = None) -> int:
    """Write the three figures into ``--out`` and print the numbers read off them.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (``sys.argv[1:]`` by default).

    Returns
    -------
    int
        0.
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs/figures", help="output folder (default docs/figures)")
    parser.add_argument("--dpi", type=float, default=150.0, help="PNG resolution (default 150)")
    args = parser.parse_args(argv)
    out = check_output_dir(args.out, create=True)
    results = run_all()
    common = {"script": "tools/engine_responses.py", "command": "python tools/engine_responses.py --out docs/figures"}
    step_params = {
        **common,
        "conditions": [{"altitude_ft": h, "kcas": v} for h, v in STEP_CONDITIONS],
        "numbers": [_rounded(n) for n in results["step_numbers"]],
    }
    glide_params = {
        **common,
        "altitude_ft": GLIDE_ALTITUDE_FT,
        "best_glide_kcas": round(results["best_glide_kcas"], 2),
        "numbers": {k: _rounded(v) for k, v in results["glide_numbers"].items()},
    }
    reverse_params = {**common, "numbers": _rounded(results["reverse_numbers"])}
    written = [
        write_figure(out / "engine-step.png", step_figure(results["steps"]), provenance(step_params), args.dpi),
        write_figure(
            out / "engine-feathered-glide.png",
            glide_figure(results["feathered"], results["windmilling"]),
            provenance(glide_params),
            args.dpi,
        ),
        write_figure(
            out / "engine-reverse.png", reverse_figure(results["reverse"]), provenance(reverse_params), args.dpi
        ),
    ]
    for (h, v), n in zip(STEP_CONDITIONS, results["step_numbers"], strict=True):
        print(f"step {h:,.0f} ft {v:.0f} KCAS: {_rounded(n)}")
    print(f"best glide {results['best_glide_kcas']:.2f} KCAS, trim glide ratio {results['best_glide_trim_ratio']:.3f}")
    for k, v in results["glide_numbers"].items():
        print(f"glide {k}: {_rounded(v)}")
    print(f"reverse: {_rounded(results['reverse_numbers'])}")
    for path in written:
        print(f"wrote {path} ({path.stat().st_size / 1024:.0f} KiB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
