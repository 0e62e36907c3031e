"""The ICTS pushover as a FlightGear start-up scenario, from the committed scenario scripts.

A scenario is one of the pushover scripts of :data:`pyicing.studies.icts.SCENARIO_SCRIPTS`
(``scripts/pushover-flaps<F>-<clean|tail-iced>.xml``), read from the JSBSim root the folder
is assembled from: its reset file's initial condition and its ``<run>`` properties. The
folder assembled for it (``pyicing flightgear --scenario NAME``) *starts* at the script's
initial condition, so that FlightGear's start-up trim (the one that works for this model,
docs/flightgear.md) trims it; a mid-flight reset cannot be used (FlightGear 2020.3's JSBSim
cannot trim this model after one). The script's properties split three ways:

* the flight controls and power lever FlightGear writes every frame
  (:data:`FLIGHTGEAR_CONTROLS`): the set file's controls get the script's values, and the
  trim of the start is pyicing's at the script's condition (checked equal to the script's);
* the loading, which the set file presets for every start (:data:`LOADING`);
* the push (:data:`PUSH_PROPERTIES`, the pilot system's elevator input): the Nasal command
  ``c208b.pushover()`` writes them when asked, the start time moved to JSBSim's clock then
  plus the script's own start time, so that the push begins as far after the command as the
  script's after its start;
* everything else (the trim tab, the ice, the fuel burn, the climb pilot off), preset in the
  set file's ``/fdm/jsbsim`` before the model loads (JSBSim keeps a node it finds).

The flaps' position (``fcs/flap-pos-deg``, which the script writes so that its kinematic
starts at the command) is left to the kinematic: FlightGear's start-up trim runs the flight
controls with JSBSim's trim status set, and a kinematic then reaches its command at once.

Nothing is trimmed or computed here: the numbers are the files'.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

from ..core.paths import AIRCRAFT_NAME
from ..flight.trim import TrimRequest, TrimResult
from ..jsbsim import properties as P

# The reset file's elements (pyicing.flight.script_files.reset_file_text writes them): the
# unit the file must give and what the scenario calls it.
_INITIAL = {
    "altitudeMSL": ("FT", "altitude_ft"),
    "vc": ("KTS", "calibrated_airspeed_kts"),
    "gamma": ("DEG", "gamma_deg"),
    "alpha": ("DEG", "alpha_deg"),
    "beta": ("DEG", "beta_deg"),
    "phi": ("DEG", "phi_deg"),
    "psi": ("DEG", "psi_deg"),
}
# The script's inputs FlightGear's JSBSim interface writes every frame from its controls
# (docs/flightgear.md, "Controls and instruments"): the set file's control values instead.
FLIGHTGEAR_CONTROLS = {
    P.ELEVATOR_CMD.name: "/controls/flight/elevator",
    P.FLAP_CMD.name: "/controls/flight/flaps",
    P.THROTTLE_CMD.name: "/controls/engines/engine[0]/throttle",
}
LOADING = (P.GROSS_WEIGHT.name, P.CG_FRACTION.name)
# The push: the pilot system's elevator input (systems/c208b-pilot.xml), written by the
# Nasal command, its start time relative to the command.
PUSH_START = P.INPUT_START.name
PUSH_PROPERTIES = (
    P.INPUT_SHAPE.name,
    P.INPUT_AMPLITUDE.name,
    PUSH_START,
    P.INPUT_DURATION.name,
    P.INPUT_POWER_AMPLITUDE.name,
)
# Left to the model: the flaps' kinematic output (see the module's docstring).
LEFT_TO_THE_MODEL = (P.FLAP_POS.name,)


@dataclass(frozen=True)
class Scenario:
    """One pushover scenario as the FlightGear folder flies it.

    Parameters
    ----------
    name : str
        The script's name, ``pushover-flaps<F>-<clean|tail-iced>``.
    label : str
        In words, e.g. ``flaps 30, tail ice 1``.
    initial : dict of str to float
        The reset file's initial condition (``altitude_ft``, ``calibrated_airspeed_kts``,
        ``gamma_deg``, ``alpha_deg``, ``beta_deg``, ``phi_deg``, ``psi_deg``).
    run : tuple of (str, float)
        The script's ``<run>`` properties, in its order.
    dt_sec : float
        The script's step (its ``<run dt=...>``), s.
    """

    name: str
    label: str
    initial: dict[str, float]
    run: tuple[tuple[str, float], ...]
    dt_sec: float

    @property
    def values(self) -> dict[str, float]:
        """The ``<run>`` properties as a mapping, property to value."""
        return dict(self.run)

    @property
    def presets(self) -> dict[str, float]:
        """The properties the set file presets below ``/fdm/jsbsim`` (the tab, the ice, ...)."""
        skip = (*FLIGHTGEAR_CONTROLS, *LOADING, *PUSH_PROPERTIES, *LEFT_TO_THE_MODEL)
        return {name: value for name, value in self.run if name not in skip}

    @property
    def flaps_norm(self) -> float:
        """The flap command of the start (0 for a script flown flaps up, which names none)."""
        return self.values.get(P.FLAP_CMD.name, 0.0)

    @property
    def push(self) -> dict[str, float]:
        """The push's properties as the script has them (its start time from the script's start)."""
        values = self.values
        return {name: values[name] for name in PUSH_PROPERTIES}

    @property
    def push_start_frame(self) -> int:
        """The script's JSBSim frame at its push's start: its start time in steps (the
        script's clock and frame count both start at 0)."""
        return round(self.values[PUSH_START] / self.dt_sec)


def scenario_names() -> tuple[str, ...]:
    """The pushover scenarios a folder can be assembled for, in
    :data:`pyicing.studies.icts.SCENARIO_SCRIPTS`'s order.

    Returns
    -------
    tuple of str
        Flaps 0, 10, 20, 30, each clean and with full tail ice.
    """
    from ..studies.icts import SCENARIO_SCRIPTS

    return tuple(name for name, (kind, *_) in SCENARIO_SCRIPTS.items() if kind == "pushover")


def read_scenario(root: Path | str, name: str) -> Scenario:
    """The pushover scenario ``name`` from its script and reset file below the JSBSim root.

    Parameters
    ----------
    root : Path or str
        The JSBSim root (``scripts/<name>.xml``, ``aircraft/c208b/<initialize>.xml``).
    name : str
        One of :func:`scenario_names`.

    Returns
    -------
    Scenario
        Its initial condition and ``<run>`` properties.

    Raises
    ------
    ValueError
        An unknown name, a reset-file element or unit the scenario does not know, a
        ``<run>`` property without a value, a number that is not finite, or a script
        without a push.
    """
    if name not in scenario_names():
        raise ValueError(f"unknown pushover scenario {name!r}; scenarios: {', '.join(scenario_names())}")
    root = Path(root)
    script = ElementTree.parse(root / "scripts" / f"{name}.xml").getroot()
    dt_sec = _finite(f"{name}.xml <run dt>", float(script.find("run").get("dt")))
    reset = script.find("use").get("initialize")
    initial = {}
    for element in ElementTree.parse(root / "aircraft" / AIRCRAFT_NAME / f"{reset}.xml").getroot():
        if element.tag not in _INITIAL or element.get("unit") != _INITIAL[element.tag][0]:
            known = ", ".join(f"{tag} in {unit}" for tag, (unit, _) in _INITIAL.items())
            raise ValueError(f"{reset}.xml: <{element.tag} unit={element.get('unit')!r}> is not one of {known}")
        initial[_INITIAL[element.tag][1]] = _finite(f"{reset}.xml <{element.tag}>", float(element.text))
    run = []
    for prop in script.find("run").findall("property"):
        if prop.get("value") is None:
            raise ValueError(f"{name}.xml: <run> property {prop.text.strip()!r} has no value")
        run.append((prop.text.strip(), _finite(f"{name}.xml {prop.text.strip()}", float(prop.get("value")))))
    values = dict(run)
    # A script flown flaps up names no flap command (pyicing.flight.script_files.flap_properties).
    required = (*PUSH_PROPERTIES, *LOADING, *(c for c in FLIGHTGEAR_CONTROLS if c != P.FLAP_CMD.name))
    missing = [p for p in required if p not in values]
    missing += [key for _, key in _INITIAL.values() if key not in initial]
    if missing:
        raise ValueError(f"{name}.xml: no {', '.join(missing)}: not a pushover script")
    flaps = values.get(P.FLAP_CMD.name, 0.0) * P.FLAP_POS.bounds[1]
    tail = values.get("icing/tail/severity-final", 0.0)
    label = f"flaps {flaps:g}, " + (f"tail ice {tail:g}" if tail else "clean")
    return Scenario(name, label, initial, tuple(run), dt_sec)


def scenario_request(scenario: Scenario) -> TrimRequest:
    """The trim request of a scenario's start: its reset file's altitude, calibrated airspeed
    and flight path, its script's loading.

    Parameters
    ----------
    scenario : Scenario
        As :func:`.scenarios.read_scenario` gives it.

    Returns
    -------
    TrimRequest
        What pyicing trims the set file's start at.
    """
    values = scenario.values
    return TrimRequest(
        altitude_ft=scenario.initial["altitude_ft"],
        airspeed_kts=scenario.initial["calibrated_airspeed_kts"],
        weight_lbs=values[P.GROSS_WEIGHT.name],
        cg_fraction=values[P.CG_FRACTION.name],
        airspeed_type="calibrated",
        gamma_deg=scenario.initial["gamma_deg"],
    )


# How closely pyicing's trim of a scenario's start must give the script's numbers: the
# script prints them to 9 digits (alpha in the reset file, the controls in <run>), and the
# trim is deterministic, so a difference beyond the printing means another model wrote them.
SCENARIO_TRIM_TOLERANCE = 1e-8


def check_scenario_trim(scenario: Scenario, result: TrimResult) -> None:
    """Refuse a scenario whose script is not ``result``, pyicing's trim of its start.

    Parameters
    ----------
    scenario : Scenario
        The scenario.
    result : TrimResult
        pyicing's trim at :func:`scenario_request` with the scenario's presets and flaps.

    Raises
    ------
    ValueError
        The trim's alpha, elevator or power lever differs from the script's by more than
        :data:`SCENARIO_TRIM_TOLERANCE` (relative, at least absolute).
    """
    values = scenario.values
    pairs = {
        "alpha_deg": (result.alpha_deg, scenario.initial["alpha_deg"]),
        P.ELEVATOR_CMD.name: (result.elevator_cmd_norm, values[P.ELEVATOR_CMD.name]),
        P.THROTTLE_CMD.name: (result.throttle_norm, values[P.THROTTLE_CMD.name]),
    }
    off = {k: v for k, v in pairs.items() if abs(v[0] - v[1]) > SCENARIO_TRIM_TOLERANCE * max(1.0, abs(v[1]))}
    if off:
        raise ValueError(
            f"{scenario.name}: the script is not this model's trim ({off}: trim, script); regenerate the scripts"
        )


def start_fields(scenario: Scenario) -> dict[str, str]:
    """The set file's start fields of a scenario, each the script's own number exactly (the
    trim of the start agrees with them to their printing, :func:`check_scenario_trim`).

    Parameters
    ----------
    scenario : Scenario
        The scenario.

    Returns
    -------
    dict of str to str
        The template fields ``pitch_deg``, ``alpha_deg``, ``vc_kts``, ``elevator_cmd_norm``
        and ``throttle_norm``, as Python's shortest round-trip text of each double.
    """
    values = scenario.values
    return {
        "pitch_deg": repr(scenario.initial["alpha_deg"] + scenario.initial["gamma_deg"]),
        "alpha_deg": repr(scenario.initial["alpha_deg"]),
        "vc_kts": repr(scenario.initial["calibrated_airspeed_kts"]),
        "elevator_cmd_norm": repr(values[P.ELEVATOR_CMD.name]),
        "throttle_norm": repr(values[P.THROTTLE_CMD.name]),
    }


def _finite(what: str, value: float) -> float:
    if not math.isfinite(value):
        raise ValueError(f"{what}: {value!r} is not finite")
    return value


def hinge_every_frames(elevator_xml: Path | str) -> int:
    """How often the model computes the hinge moment (the column force, the tail angle it
    sees): every Nth frame, N read from the elevator system's schedule
    (``aero/ht/hinge/due``: ``simulation/frame`` modulo N is 0).

    Parameters
    ----------
    elevator_xml : Path or str
        The elevator system file (``systems/c208b-elevator.xml``).

    Returns
    -------
    int
        N (12: JSBSim's 120 Hz to 10 Hz).

    Raises
    ------
    ValueError
        The file's schedule has no ``<mod>`` of ``simulation/frame`` by a positive whole number.
    """
    system = ElementTree.parse(elevator_xml).getroot()
    for function in system.iter("fcs_function"):
        if function.get("name") != "aero/ht/hinge/due":
            continue
        for mod in function.iter("mod"):
            if (mod.findtext("property") or "").strip() == "simulation/frame":
                value = float(mod.findtext("value"))
                if value >= 1 and value == int(value):
                    return int(value)
    raise ValueError(f"{elevator_xml}: no hinge-moment schedule 'simulation/frame' modulo N in aero/ht/hinge/due")


def nasal_push(scenario: Scenario | None, hinge_frames: int = 1) -> str:
    """The Nasal of the push: the table of the pilot input's properties and the commands
    ``c208b.pushover()`` and ``c208b.pushover_stop()``; empty without a scenario.

    ``c208b.pushover()`` starts the script's push as far after the command as the script's
    after its start (its ``start-time-sec``), then up to ``hinge_frames - 1`` frames later:
    at a frame that has the script's phase in the model's hinge-moment schedule (every
    ``hinge_frames``-th frame), so that the column force and the tail angle are computed at
    the same frames of the push as in the script.

    Parameters
    ----------
    scenario : Scenario or None
        The scenario the folder is assembled for.
    hinge_frames : int, optional
        The hinge moment's schedule, :func:`hinge_every_frames`.

    Returns
    -------
    str
        Nasal source, for the template's ``${pushover_nasal}``.
    """
    if scenario is None:
        return ""
    rows = ",\n".join(f'    ["{name}", {float(value)!r}]' for name, value in scenario.push.items())
    return f"""# The ICTS pushover of pyicing's scripts/{scenario.name}.xml ({scenario.label}): this folder
# starts at the script's trim; c208b.pushover() flies the script's push, the pilot system's
# elevator input, its start time moved to JSBSim's clock: the script's {scenario.push_start_frame} steps after
# the command, and up to {hinge_frames - 1} more, to the script's phase in the hinge moment's schedule
# (computed every {hinge_frames}th frame; the script's push starts at its frame {scenario.push_start_frame}).
var PUSHOVER_NAME = "{scenario.name}";
var PUSHOVER = [
{rows}
];
var PUSHOVER_START_FRAME = {scenario.push_start_frame};
var PUSHOVER_DT_SEC = {scenario.dt_sec!r};
var HINGE_EVERY_FRAMES = {hinge_frames};

var pushover = func {{
    var now_sec = getprop(JSBSIM ~ "simulation/sim-time-sec");
    var frame = getprop(JSBSIM ~ "simulation/frame");
    # Frames to the push: the script's, then to a frame of the script's phase (frame + steps
    # and PUSHOVER_START_FRAME the same modulo HINGE_EVERY_FRAMES; frames count up from 0).
    var behind = PUSHOVER_START_FRAME - (frame + PUSHOVER_START_FRAME);
    behind = behind - HINGE_EVERY_FRAMES * math.floor(behind / HINGE_EVERY_FRAMES);
    var steps = PUSHOVER_START_FRAME + behind;
    var start_sec = now_sec + steps * PUSHOVER_DT_SEC;
    foreach (var row; PUSHOVER) {{
        var value = row[1];
        if (row[0] == "{PUSH_START}") value = start_sec;
        setprop(JSBSIM ~ row[0], value);
    }}
    setprop("/c208b/pushover/command-sec", now_sec);
    setprop("/c208b/pushover/command-frame", frame);
    setprop("/c208b/pushover/start-sec", start_sec);
    setprop("/c208b/pushover/start-frame", frame + steps);
    return 1;
}}

# The push off: the pilot system's input off, the elevator back to the pilot's own.
var pushover_stop = func {{
    setprop(JSBSIM ~ "{P.INPUT_SHAPE.name}", 0);
}}

"""


def menu_items(scenario: Scenario | None) -> str:
    """The set file's menu items of the push (none without a scenario).

    Parameters
    ----------
    scenario : Scenario or None
        The scenario the folder is assembled for.

    Returns
    -------
    str
        ``<item>`` elements for the "C208B icing" menu.
    """
    if scenario is None:
        return ""
    items = (
        (f"ICTS pushover: push ({scenario.label})", "c208b.pushover()"),
        ("ICTS pushover: stop the push", "c208b.pushover_stop()"),
    )
    return "".join(
        f"\n          <item>\n            <label>{label}</label>\n            <binding>\n"
        f"              <command>nasal</command>\n              <script>{script}</script>\n"
        "            </binding>\n          </item>"
        for label, script in items
    )
