"""The paper's maneuvers: JSBSim scripts, and running them from Python.

Each case is a JSBSim script in ``scripts/`` (``jsbsim --root=. --script=scripts/<name>.xml``
runs it with no Python) and a reset file in ``aircraft/c208b/``. Their trim numbers come
from :func:`case_files`, which trims the model; ``pyicing generate`` writes them and a test
checks that the committed files hold the current trim.

:func:`run_case` runs a case's script in JSBSim from Python and returns its output as a
DataFrame (units in the column names), identical to the standalone run.
"""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass, field
from pathlib import Path

import jsbsim
import numpy as np
import pandas as pd

from . import conditions
from . import properties as P
from .icing import Icing
from .model import C208B
from .paper import load_paper_reference
from .paths import jsbsim_root
from .runs import run_script
from .trim import TrimRequest, TrimResult, trim
from .units import KTS_TO_FPS

DT_S = 1.0 / 120.0
OUTPUT_RATE_HZ = 10

# Output columns: caption (units in the name) and JSBSim property.
COLUMNS: tuple[tuple[str, str], ...] = (
    ("altitude_ft", "position/h-sl-ft"),
    ("true_airspeed_kts", "velocities/vtrue-kts"),
    ("calibrated_airspeed_kts", "velocities/vc-kts"),
    ("alpha_deg", "aero/alpha-deg"),
    ("q_rad_sec", "velocities/q-rad_sec"),
    ("theta_deg", "attitude/theta-deg"),
    ("gamma_deg", "flight-path/gamma-deg"),
    ("rate_of_climb_fps", "velocities/h-dot-fps"),
    ("CL", "aero/CL"),
    ("CD", "aero/CD"),
    ("elevator_deg", "fcs/elevator-pos-deg"),
    ("pilot_elevator_deg", P.PILOT_ELEVATOR.name),
    ("pilot_power_lever_norm", P.PILOT_POWER_LEVER.name),
    ("thrust_lbs", "powerplant/thrust-lbs"),
    ("drag_lbs", "forces/fwx-aero-lbs"),
    ("weight_lbs", "inertia/weight-lbs"),
    ("wing_severity", "icing/wing/severity"),
    ("tail_severity", "icing/tail/severity"),
    ("wing_stall_margin_deg", P.WING_STALL_MARGIN.name),
    ("tail_stall_margin_deg", P.TAIL_STALL_MARGIN.name),
)

SHAPES = {"none": 0, "step": 1, "singlet": 2, "doublet": 3, "ramp": 4, "table": 5}
PILOT_SYSTEM = "systems/c208b-pilot.xml"


@dataclass(frozen=True)
class PilotInput:
    """An input of the pilot system's generator: the elevator (degrees, trailing edge
    down positive) and, with the same shape and timing, the power lever (power lever
    units, added to the commanded lever). ``shape="table"`` flies the time history
    ``pilot/input/history`` of systems/c208b-pilot.xml, scaled to the duration."""

    shape: str = "none"
    amplitude_deg: float = 0.0
    start_time_sec: float = 0.0
    duration_sec: float = 1.0
    power_amplitude_norm: float = 0.0

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ValueError(f"shape must be one of {list(SHAPES)}, got {self.shape!r}")
        for name in ("amplitude_deg", "start_time_sec", "duration_sec", "power_amplitude_norm"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"{name} must be finite")
        if self.start_time_sec < 0 or self.duration_sec <= 0:
            raise ValueError("start_time_sec must be >= 0 and duration_sec > 0")
        if abs(self.power_amplitude_norm) > 1.0:
            raise ValueError("power_amplitude_norm must be within [-1, 1] (the lever's travel)")

    def unit_shape(self, time_sec: np.ndarray) -> np.ndarray:
        """The shape of unit amplitude at ``time_sec``, as the pilot system flies it (the
        table shape read from the system's XML, so the two cannot differ)."""
        t = np.asarray(time_sec, dtype=float) - self.start_time_sec
        fraction = t / max(self.duration_sec, 1e-6)
        started = t >= 0.0
        if self.shape == "none":
            return np.zeros_like(t)
        if self.shape == "step":
            return started * 1.0
        if self.shape == "singlet":
            return (started & (t < self.duration_sec)) * 1.0
        if self.shape == "doublet":
            return (started & (t < self.duration_sec)) * np.where(2.0 * t < self.duration_sec, 1.0, -1.0)
        if self.shape == "ramp":
            return started * np.minimum(1.0, fraction)
        times, values = input_history_table()
        return started * np.interp(fraction, times, values)


def input_history_table() -> tuple[np.ndarray, np.ndarray]:
    """The pilot system's time history ``pilot/input/history`` (fractions of the
    duration, unit values), read from its XML."""
    tree = ElementTree.parse(jsbsim_root() / PILOT_SYSTEM)
    (data,) = tree.getroot().findall(".//table[@name='pilot/input/history']/tableData")
    rows = np.array([float(v) for v in data.text.split()]).reshape(-1, 2)
    return rows[:, 0], rows[:, 1]


@dataclass(frozen=True)
class Case:
    """A maneuver: where it is trimmed, its ice, its pilot, and how long it lasts."""

    name: str
    description: str
    condition: str  # a name of pyicing.conditions: the clean trim
    icing: Icing = field(default_factory=Icing)
    duration_sec: float = 700.0
    climb_pilot: bool = True
    # When the climb pilot starts holding airspeed. Case 3's pilot overcontrols first and
    # holds airspeed only after the overshoot (else the hold would cancel the overshoot).
    climb_pilot_start_sec: float = 0.0
    pilot_input: PilotInput = field(default_factory=PilotInput)
    # Iced cases start from the iced trim at the clean trim's power lever (the paper's
    # clean and iced airplanes fly the same power).
    same_power_as_clean: bool = True

    @property
    def script(self) -> str:
        return f"scripts/{self.name}.xml"

    @property
    def reset(self) -> str:
        return f"reset-{self.name}"


# Case 3's overshoot, the paper's (Section VI): nose up, at the start of the climb.
_CASE3_OVERSHOOT = PilotInput(
    "singlet",
    load_paper_reference()["case3"]["elevator_overshoot_deg"],
    0.0,
    load_paper_reference()["case3"]["overshoot_duration_sec"],
)

CASES: dict[str, Case] = {
    c.name: c
    for c in (
        Case(
            "fc1-singlet",
            "Verification elevator singlet at FC1 (Table 2): -2 deg (nose up) for 1 s at t = 5 s, 60 s, level",
            "FC1",
            duration_sec=60.0,
            climb_pilot=False,
            pilot_input=PilotInput("singlet", -2.0, 5.0, 1.0),
        ),
        Case("case1-clean", "Cases 1-2, clean: Table 3 climb at the paper's climb power, 700 s", "table3"),
        Case("case1-iced", "Case 1, fully iced: the same climb at the same power", "table3", Icing.preset("full")),
        Case("case2-iced", "Case 2, wing 70 % and tail 40 % iced", "table3", Icing.preset("distributed")),
        Case(
            "case3-clean",
            "Case 3, clean: 1.5 deg nose-up elevator overshoot for 4 s at the start of the climb, 100 s",
            "table3",
            duration_sec=100.0,
            climb_pilot_start_sec=_CASE3_OVERSHOOT.duration_sec,
            pilot_input=_CASE3_OVERSHOOT,
        ),
        Case(
            "case3-iced",
            "Case 3, fully iced: the same overshoot",
            "table3",
            Icing.preset("full"),
            duration_sec=100.0,
            climb_pilot_start_sec=_CASE3_OVERSHOOT.duration_sec,
            pilot_input=_CASE3_OVERSHOOT,
        ),
    )
}


def case(name: str) -> Case:
    try:
        return CASES[name]
    except KeyError:
        raise ValueError(f"unknown case {name!r}; cases: {', '.join(CASES)}") from None


def trim_case(c: Case) -> TrimResult:
    """The trim a case starts from (a fresh model each time, so the result is reproducible)."""
    request = TrimRequest.from_condition(c.condition)
    if not c.icing.is_clean and c.same_power_as_clean:
        request = request.with_target(throttle=trim(C208B(), request).throttle_norm)
    model = C208B()
    c.icing.apply(model)
    return dataclasses.replace(trim(model, request), case=c.name)


def reset_file_text(t: TrimResult, request: dict, name: str, comment: str) -> str:
    """A JSBSim initialization (reset) file holding trim point ``t`` (controls go in the
    script). A calibrated-airspeed request is written as such, so JSBSim converts it
    exactly as the trim did. ``comment`` must not hold "--" (XML)."""
    if request.get("airspeed_type") == "calibrated":
        speed = f'<vc unit="KTS"> {request["airspeed_kts"]!r} </vc>'
    else:
        speed = f'<vt unit="FT/SEC"> {t.true_airspeed_kts * KTS_TO_FPS!r} </vt>'
    return f"""<?xml version="1.0"?>
<!--{comment}-->
<initialize name="{name}">
  <altitudeMSL unit="FT"> {t.altitude_ft!r} </altitudeMSL>
  {speed}
  <gamma unit="DEG"> {t.gamma_deg!r} </gamma>
  <alpha unit="DEG"> {t.alpha_deg!r} </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
"""


def trim_reset_text(t: TrimResult, request: dict) -> str:
    """The reset file of a trim point asked with ``request`` (trim's keyword arguments), as
    ``pyicing trim --reset-file`` and ``pyicing generate`` (reset-table2/3.xml) write it."""
    # XML comments may not hold "--", so the request is written as key = value pairs.
    asked = ", ".join(f"{k} = {v}" for k, v in request.items())
    comment = f"""
  Trim point written by pyicing trim ({asked}):
  {t.weight_lbs:.0f} lb at {t.cg_fraction:.3f} cbar, power lever {t.throttle_norm:.6f},
  elevator command {t.elevator_cmd_norm:.6f} ({t.elevator_deg:.4f} deg),
  rate of climb {t.rate_of_climb_fpm:.2f} ft/min. A script using it sets those controls and the
  loading (loading/gross-weight-lbs, loading/cg-fraction-mac) in its <run> section.
"""
    return reset_file_text(t, request, "c208b trim", comment)


def trim_properties_text(t: TrimResult, request: dict, indent: str = "    ") -> str:
    """The ``<run>`` properties a script flying trim point ``t`` sets: the asked loading
    and the trimmed elevator and power lever, each as the exact double (repr)."""
    props = {
        P.GROSS_WEIGHT.name: float(request["weight_lbs"]),
        P.CG_FRACTION.name: float(request["cg_fraction"]),
        P.ELEVATOR_CMD.name: t.elevator_cmd_norm,
        P.THROTTLE_CMD.name: t.throttle_norm,
    }
    return "\n".join(f'{indent}<property value="{v!r}">{k}</property>' for k, v in props.items())


def _reset_text(c: Case, t: TrimResult, request: dict) -> str:
    comment = f" Trim of case {c.name} ({c.description}), written by pyicing generate. "
    return reset_file_text(t, request, c.reset, comment)


def _script_text(c: Case, t: TrimResult) -> str:
    props = {
        P.GROSS_WEIGHT.name: t.weight_lbs,
        P.CG_FRACTION.name: t.cg_fraction,
        P.ELEVATOR_CMD.name: t.elevator_cmd_norm,
        P.THROTTLE_CMD.name: t.throttle_norm,
        **c.icing.properties(),
        P.CLIMB_PILOT_ENGAGE.name: 1.0 if c.climb_pilot else 0.0,
        P.CLIMB_PILOT_START.name: c.climb_pilot_start_sec,
        P.INPUT_SHAPE.name: float(SHAPES[c.pilot_input.shape]),
        P.INPUT_AMPLITUDE.name: c.pilot_input.amplitude_deg,
        P.INPUT_START.name: c.pilot_input.start_time_sec,
        P.INPUT_DURATION.name: c.pilot_input.duration_sec,
        P.INPUT_POWER_AMPLITUDE.name: c.pilot_input.power_amplitude_norm,
    }
    prop_lines = "\n".join(f'    <property value="{v!r}">{k}</property>' for k, v in props.items())
    out_lines = "\n".join(f'    <property caption="{cap}">{prop}</property>' for cap, prop in COLUMNS)
    return f"""<?xml version="1.0"?>
<!--
  {c.description}.
  Written by pyicing generate from the model's trim
  ({t.weight_lbs:.0f} lb at {t.cg_fraction:.3f} cbar, alpha {t.alpha_deg:.4f} deg,
  power lever {t.throttle_norm:.6f}, rate of climb {t.rate_of_climb_fpm:.2f} ft/min).
  Run from the repository root: jsbsim with root . and this script.
-->
<runscript xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
           xsi:noNamespaceSchemaLocation="http://jsbsim.sf.net/JSBSimScript.xsd"
           name="C208B {c.name}">
  <description>{c.description}</description>
  <use aircraft="c208b" initialize="{c.reset}"/>
  <run start="0.0" end="{c.duration_sec!r}" dt="{DT_S!r}">
{prop_lines}
  </run>
  <output name="{c.name}.csv" type="CSV" rate="{OUTPUT_RATE_HZ}">
{out_lines}
  </output>
</runscript>
"""


def case_files(c: Case) -> dict[Path, str]:
    """The reset file and script of a case, as text, keyed by path below the JSBSim root."""
    t = trim_case(c)
    request = conditions.condition(c.condition)
    return {
        Path("aircraft") / "c208b" / f"{c.reset}.xml": _reset_text(c, t, request),
        Path(c.script): _script_text(c, t),
    }


def run_case(
    name: str,
    out_dir: Path | None = None,
    replay_elevator: pd.DataFrame | None = None,
    end_time_sec: float | None = None,
) -> pd.DataFrame:
    """Run a case's script in JSBSim and return its output (time in ``time_sec``).

    ``end_time_sec`` stops the run early (a shortened case, for quick checks).

    With ``replay_elevator`` (a DataFrame from an earlier run), the climb pilot is
    disengaged and the pilot's elevator of that run is flown instead, interpolated in
    time: the paper's comparison of an iced airplane flown like a clean one.
    """
    c = case(name)
    if replay_elevator is None:
        return run_script(c.script, out_dir, end_time_sec=end_time_sec)
    times = replay_elevator["time_sec"].to_numpy()
    history = replay_elevator["pilot_elevator_deg"].to_numpy()

    def replay(fdm: jsbsim.FGFDMExec) -> None:
        fdm[P.REPLAY_ELEVATOR.name] = float(np.interp(fdm.get_sim_time(), times, history))

    overrides = {P.CLIMB_PILOT_ENGAGE.name: 0.0, P.INPUT_SHAPE.name: 0.0, P.REPLAY_ELEVATOR.name: float(history[0])}
    return run_script(c.script, out_dir, properties=overrides, end_time_sec=end_time_sec, each_step=replay)
