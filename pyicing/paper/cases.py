"""The paper's maneuvers: JSBSim scripts, and running them from Python.

Each case is a JSBSim script in ``scripts/`` (``jsbsim --root=. --script=scripts/<name>.xml``
runs it with no Python) and a reset file in ``aircraft/c208b/``. Their trim numbers come
from :func:`case_files`, which trims the model; ``pyicing generate`` writes them and a test
checks that the committed files hold the current trim.

:func:`run_case` runs a case's script in JSBSim from Python and returns its output as a
DataFrame indexed by ``time_sec`` (units in the column names, :data:`UNITLESS_COLUMNS`
the exceptions), identical to the standalone run, with the case, its ice, its trim and
the run's provenance in ``attrs``. :func:`pyicing.flight.simulate.simulate` flies any trim (or
a case) with any input the same way.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from ..flight.icing import Icing
from ..flight.inputs import ElevatorTable, PilotInput, input_attrs
from ..flight.script_files import flight_script_text, reset_file_text
from ..flight.trim import TrimResult, trim
from ..jsbsim import properties as P
from ..jsbsim.columns import time_indexed
from ..jsbsim.model import C208B
from ..jsbsim.runs import run_script
from . import conditions
from .numbers import paper


@dataclass(frozen=True)
class Case:
    """A maneuver: where it is trimmed, its ice, its pilot, and how long it lasts.

    Its script is ``scripts/<name>.xml`` (:attr:`script`) and its reset file
    ``aircraft/c208b/reset-<name>.xml`` (:attr:`reset`); the paper's are :data:`CASES`.

    Parameters
    ----------
    name : str
        The case's name, which names its files.
    description : str
        What the maneuver is, in words (also the script's description; not holding
        "--").
    condition : str
        A name of :mod:`pyicing.paper.conditions`: the clean trim it starts from.
    icing : Icing, optional
        Its ice, set from t = 0 (default clean).
    duration_sec : float, optional
        How long it is flown, seconds (default 700).
    climb_pilot : bool, optional
        Engage the climb pilot (default True).
    climb_pilot_start_sec : float, optional
        When the climb pilot starts holding airspeed, seconds (default 0). Case 3's
        pilot overcontrols first and holds airspeed only after the overshoot.
    pilot_input : PilotInput, optional
        The pilot's elevator (and power) input (default :class:`PilotInput`'s, none).
    same_power_as_clean : bool, optional
        An iced case starts from the iced trim at the clean trim's power lever, the
        paper's clean and iced airplanes flying the same power (default True); False:
        trimmed to the condition's own target.
    """

    name: str
    description: str
    condition: str  # a name of pyicing.paper.conditions: the clean trim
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
    paper().case3.elevator_overshoot_deg,
    0.0,
    paper().case3.overshoot_duration_sec,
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
    """The case of a name, from :data:`CASES`.

    Parameters
    ----------
    name : str
        A key of :data:`CASES` (e.g. ``"case1-iced"``).

    Returns
    -------
    Case
        The case.

    Raises
    ------
    ValueError
        An unknown name (the message lists the cases).
    """
    try:
        return CASES[name]
    except KeyError:
        raise ValueError(f"unknown case {name!r}; cases: {', '.join(CASES)}") from None


def trim_case(c: Case) -> TrimResult:
    """The trim a case starts from (a fresh model each time, so the result is reproducible).

    The case's condition is trimmed with its ice; an iced case with
    ``same_power_as_clean`` is trimmed at the clean trim's power lever (the flight path
    solved for).

    Parameters
    ----------
    c : Case
        The case whose starting trim is made: its condition, ice and power rule.

    Returns
    -------
    TrimResult
        The trim, its ``case`` the case's name.

    Raises
    ------
    TrimError
        The trim did not converge.
    """
    request = conditions.condition(c.condition)
    if not c.icing.is_clean and c.same_power_as_clean:
        request = request.with_target(throttle=trim(C208B(), request).throttle_norm)
    model = C208B()
    c.icing.apply(model)
    return dataclasses.replace(trim(model, request), case=c.name)


def _reset_text(c: Case, t: TrimResult, request: dict) -> str:
    comment = f" Trim of case {c.name} ({c.description}), written by pyicing generate. "
    return reset_file_text(t, request, c.reset, comment)


def _script_text(c: Case, t: TrimResult) -> str:
    return flight_script_text(
        t,
        name=f"C208B {c.name}",
        description=c.description,
        reset=c.reset,
        icing=c.icing,
        pilot_input=c.pilot_input,
        climb_pilot=c.climb_pilot,
        climb_pilot_start_sec=c.climb_pilot_start_sec,
        duration_sec=c.duration_sec,
        output=f"{c.name}.csv",
        fuel_burn=False,  # the paper's cases hold the weight (its linear models are at one weight)
    )


def case_files(c: Case) -> dict[Path, str]:
    """The reset file and script of a case, as text, keyed by path below the JSBSim root.

    The case is trimmed (:func:`trim_case`); the script holds the weight (no fuel burn).

    Parameters
    ----------
    c : Case
        The case whose two files are written (named by its ``reset`` and ``script``).

    Returns
    -------
    dict of pathlib.Path to str
        ``aircraft/c208b/reset-<name>.xml`` and ``scripts/<name>.xml``, each file's text.

    Raises
    ------
    TrimError
        The trim did not converge.
    """
    t = trim_case(c)
    request = conditions.condition(c.condition)
    return {
        Path("aircraft") / "c208b" / f"{c.reset}.xml": _reset_text(c, t, request),
        Path(c.script): _script_text(c, t),
    }


def trim_attrs(t: TrimResult) -> dict:
    """A trim as plain dicts (for ``attrs``): the request (None if it was not kept), the
    trimmed values, the ice the model had and the case it starts.

    Parameters
    ----------
    t : TrimResult
        The trim.

    Returns
    -------
    dict
        ``request`` (the request's fields, or None), ``values`` (:meth:`TrimResult.as_dict`),
        ``icing`` (the ice's fields, or None) and ``case`` (its name, or None).
    """
    return {
        "request": None if t.request is None else dataclasses.asdict(t.request),
        "values": t.as_dict(),
        "icing": None if t.icing is None else t.icing.as_dict(),
        "case": t.case,
    }


def run_case(
    name: str,
    out_dir: Path | None = None,
    replay_elevator: pd.DataFrame | None = None,
    end_time_sec: float | None = None,
) -> pd.DataFrame:
    """Run a case's script in JSBSim and return its output.

    Parameters
    ----------
    name : str
        A case of :data:`CASES`.
    out_dir : Path, optional
        Also write the CSV there (as :func:`pyicing.jsbsim.runs.run_script`: ``time_sec`` first,
        provenance in comment lines).
    replay_elevator : pandas.DataFrame, optional
        A DataFrame from an earlier run (its ``pilot_elevator_deg`` against its
        ``time_sec`` index or column): the climb pilot is disengaged and that elevator is
        flown instead, interpolated in time (:class:`ElevatorTable`), the paper's
        comparison of an iced airplane flown like a clean one.
    end_time_sec : float, optional
        Stop the run early (a shortened case, for quick checks).

    Returns
    -------
    pandas.DataFrame
        Indexed by ``time_sec`` (10 Hz), units in the column names; ``attrs`` holds
        ``case``, ``icing`` (the case's, a plain dict), ``trim`` (:func:`trim_attrs` of
        the trim the case's script was generated from: :func:`trim_case`, which a test
        holds the committed script to), ``inputs``, ``climb_pilot``, and the run's
        ``provenance`` and ``envelope``.
    """
    c = case(name)
    inputs: PilotInput | ElevatorTable = c.pilot_input
    climb_pilot = c.climb_pilot
    overrides: dict[str, float] | None = None
    each_step = None
    if replay_elevator is not None:
        inputs = ElevatorTable.from_frame(replay_elevator)
        climb_pilot = False
        each_step = inputs.each_step()
        overrides = {
            P.CLIMB_PILOT_ENGAGE.name: 0.0,
            P.INPUT_SHAPE.name: 0.0,
            P.REPLAY_ELEVATOR.name: inputs.pilot_elevator_deg[0],
        }
    data = run_script(c.script, out_dir, properties=overrides, end_time_sec=end_time_sec, each_step=each_step)
    return time_indexed(
        data,
        case=c.name,
        icing=c.icing.as_dict(),
        trim=trim_attrs(trim_case(c)),
        inputs=input_attrs(inputs),
        climb_pilot={"engaged": climb_pilot, "start_time_sec": c.climb_pilot_start_sec},
    )
