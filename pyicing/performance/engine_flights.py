"""The PT6A-114A flown in the whole airplane: the power-lever step and reverse on the ground.

The powerplant (``engine/pt6a-114a.xml``) in the C208B, for the issue "A real Super
Cargomaster" (docs/powerplant-validation.md, "Step responses, glide and reverse
(figures)"). Everything is computed by JSBSim through :class:`pyicing.jsbsim.model.C208B`; every
write goes through the model's check (:meth:`pyicing.jsbsim.model.C208B.set`); Python only sets
levers, reads properties back and measures times and ratios on them.

Each manoeuvre is a function returning a DataFrame with the time in ``time_sec``,
measured from the lever movement (negative before it), flown by :func:`fly`:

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
* :func:`reverse_on_ground`: the airplane rolling on its gear (JSBSim's ground
  reactions, sea level, no wind, no brakes), the lever from IDLE into full reverse.

The glide with the propeller feathered or windmilling is
:mod:`pyicing.performance.engine_glide`; the figures :mod:`pyicing.performance.engine_figures`;
the command :mod:`pyicing.performance.engine_responses`.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pandas as pd

from ..core.units import FPS_TO_FPM, KTS_TO_FPS
from ..flight.trim import trim
from ..jsbsim import properties as P
from ..jsbsim.envelope import LIMITS
from ..jsbsim.model import C208B
from ..jsbsim.recording import Recorder, fly_steps
from ..paper import conditions

# --- the conditions ------------------------------------------------------------------------

# Table 3 loading (8,704 lb, CG 0.34 cbar), calibrated airspeed (pyicing.paper.conditions).
TABLE3 = conditions.condition("table3")
STEP_CONDITIONS = ((TABLE3.altitude_ft, TABLE3.airspeed_kts), (0.0, 100.0))  # (altitude ft, KCAS): the brief's two
REVERSE_GROUND_SPEED_KTS = 60.0  # a landing roll; Caravan pilots use full reverse down to about 30 kn

# 14 CFR 33.73(b): from flight idle to 95 % of rated takeoff power in not over 5 s (a
# static, stabilized test of the engine).
REGULATION_FRACTION = 0.95
REGULATION_TIME_S = 5.0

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


def fly(model: C208B, lead_s: float, duration_s: float, move: Callable[[C208B], None]) -> pd.DataFrame:
    """Fly ``model`` from its current state: ``lead_s`` seconds as it is, then ``move(model)``
    (the lever movement), then ``duration_s`` seconds, through the one flight loop
    (:func:`pyicing.jsbsim.recording.fly_steps`).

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
    for name, _ in COLUMNS.values():
        model.get(name)  # checked names (an unknown one is refused before the flight)
    frames = Recorder(
        {
            "time_sec": lambda fdm: fdm.get_sim_time(),
            **{caption: (lambda fdm, n=name, f=factor: fdm[n] * f) for caption, (name, factor) in COLUMNS.items()},
        }
    )
    moved_at: list[float] = []
    steps_flown = [0]

    def move_on_time(_fdm) -> None:
        if steps_flown[0] == steps_lead:
            move(model)
            moved_at.append(model.get(P.SIM_TIME))
        steps_flown[0] += 1

    fly_steps(model.fdm, [frames], steps=steps_lead + steps_after, each_step=move_on_time)
    if not moved_at:  # no step after the movement: it is the last thing done
        move(model)
        moved_at.append(model.get(P.SIM_TIME))
    frame = frames.frame()
    frame["time_sec"] -= moved_at[0]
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
    hold_airspeed(model, kcas)
    frame = fly(model, lead_s, duration_s, lambda m: m.set(P.THROTTLE_CMD, 1.0))
    frame.attrs.update(altitude_ft=altitude_ft, kcas=kcas, trim_gamma_deg=start.gamma_deg)
    return frame


def hold_airspeed(model: C208B, kcas: float) -> None:
    """Engage the climb pilot of ``systems/c208b-pilot.xml`` on ``kcas`` from now on.

    Parameters
    ----------
    model : C208B
        The model flown.
    kcas : float
        The calibrated airspeed held with the elevator, kn.
    """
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


# --- 2. reverse on the ground -----------------------------------------------------------------


def reverse_on_ground(
    ground_speed_kts: float = REVERSE_GROUND_SPEED_KTS, lead_s: float = 2.0, duration_s: float = 10.0
) -> pd.DataFrame:
    """The airplane rolling on its gear at ``ground_speed_kts`` (sea level, ISA, no wind,
    flaps up, power lever at IDLE, no brakes), then the lever into full reverse.

    The initial condition puts the CG the gear's height above the runway, wings level, at
    zero pitch; ``lead_s`` lets the gear settle before the lever moves from BETA 0
    (IDLE) to 1 (maximum reverse) in one frame; the blades then travel for 2 s.

    Parameters
    ----------
    ground_speed_kts : float
        The ground speed at the start, kn (default a landing roll's).
    lead_s, duration_s : float
        Seconds rolled before and after the lever moves.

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
