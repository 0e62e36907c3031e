"""The paths docs/architecture.md gives for extending pyicing, each walked once.

The icing-factor path (the TOML's Table 1 -> the generated system) is walked by
tests/test_generate.py, the report-row path (a row id keeps its target) by
tests/test_report.py; this file walks the three that need a new definition: a maneuver,
flown from its generated script on a copy of the JSBSim root, a study, on the generic
resumable runner, and a derivative, one function added to a copy of the aircraft XML.
"""

from __future__ import annotations

import math
import shutil
from dataclasses import dataclass

import pytest
from conftest import REPO
from lxml import etree

from pyicing.flight.icing import Icing
from pyicing.flight.inputs import PilotInput
from pyicing.flight.trim import trim
from pyicing.jsbsim.model import C208B
from pyicing.jsbsim.runs import run_script
from pyicing.paper import conditions
from pyicing.paper.cases import Case, case_files
from pyicing.paper.numbers import paper
from pyicing.studies.runner import Study, run_study
from pyicing.studies.store import Column

pytestmark = pytest.mark.slow


def _root_copy(tmp_path):
    root = tmp_path / "root"
    for folder in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO / folder, root / folder)
    return root


def test_a_new_maneuver_is_one_case_definition(tmp_path):
    """'add a maneuver': a Case in pyicing/paper/cases.py, whose files pyicing generate writes.
    Here a 20 s half-iced doublet, defined in the test, written into a copy of the root by
    the same case_files the generator uses, and flown from its script alone."""
    maneuver = Case(
        "exercise-doublet",
        "Exercise: half-iced doublet in the Table 3 climb, 20 s",
        "table3",
        Icing(wing=0.5, tail=0.5),
        duration_sec=20.0,
        climb_pilot=False,
        pilot_input=PilotInput("doublet", 1.0, 5.0, 2.0),
    )
    root = _root_copy(tmp_path)
    for rel, text in case_files(maneuver).items():
        (root / rel).write_text(text, encoding="utf-8")
    data = run_script("scripts/exercise-doublet.xml", root=root).set_index("time_sec")
    # The script holds the case's ice and flies its input: the pilot's elevator is the
    # doublet's +1 deg in its first second and -1 deg in its second (the generator's shape).
    assert data["wing_severity"].eq(0.5).all() and data["tail_severity"].eq(0.5).all()
    assert data.loc[5.5, "pilot_elevator_deg"] == pytest.approx(1.0, abs=1e-12)
    assert data.loc[6.5, "pilot_elevator_deg"] == pytest.approx(-1.0, abs=1e-12)
    assert data.loc[10.0, "pilot_elevator_deg"] == pytest.approx(0.0, abs=1e-12)
    # It starts from its own trim: the iced airplane at the clean airplane's power.
    assert data["alpha_deg"].iloc[0] > conditions.PAPER_TRIM["table3"]["alpha_deg"] - 0.5


# --- 'add a study': a module with a point, a point function and a Study ----------------------
@dataclass(frozen=True)
class SpeedPoint:
    airspeed_kcas: float

    @property
    def key(self) -> str:
        return f"v{self.airspeed_kcas:.3f}"


def level_power_point(point: SpeedPoint, parameters: dict, context: dict | None = None) -> dict:
    """The power lever for level flight at Table 3's altitude and loading (module level:
    the runner pickles it to its workers)."""
    request = conditions.condition("table3").with_(airspeed_kts=point.airspeed_kcas).with_target(gamma_deg=0.0)
    result = trim(C208B(), request)
    return {"airspeed_kcas": point.airspeed_kcas, "status": "ok", "message": "", "power_lever": result.throttle_norm}


LEVEL_POWER = Study(
    kind="exercise-level-power",
    columns=(
        Column("airspeed_kcas", float),
        Column("status", str),
        Column("message", str),
        Column("power_lever", float),
    ),
    table_name="level-power.csv",
    point_function=level_power_point,
)


def test_a_new_study_runs_resumes_and_is_keyed_on_the_generic_store(tmp_path):
    points = [SpeedPoint(v) for v in (100.0, 115.0, 130.0)]
    first = run_study(LEVEL_POWER, points, {"altitude": "table3"}, tmp_path, workers=1)
    # Physics, not our output: beyond the minimum-power speed the power for level flight
    # grows with speed. The model's level trims fit CD = 0.039 + 0.043 CL^2 (docs/model.md),
    # whose minimum power is at CL = sqrt(3 CD0 / k) = 1.6; 100 KCAS flies at CL 0.91, so
    # the lever rises monotonically from 100 to 130 KCAS (near the top speed at 15,000 ft).
    levers = first.table.set_index("airspeed_kcas")["power_lever"]
    assert levers.is_monotonic_increasing and all(0.0 < v < 1.0 for v in levers)
    assert sorted(first.computed) == sorted(p.key for p in points)
    again = run_study(LEVEL_POWER, points, {"altitude": "table3"}, tmp_path, workers=1)
    assert again.computed == [] and again.table.equals(first.table)  # resumed, not recomputed
    assert not math.isnan(again.table["power_lever"].iloc[0])


# --- 'add a derivative': one function in c208b.xml, scaled by its surface's factor ----------
_EXERCISE_TERM = """      <function name="aero/coefficient/CLexercise_wf">
        <description>Exercise: a lift term 0.05 alpha on the wing, iced by Table 1's CZalpha</description>
        <product>
          <property>aero/qbar-area</property>
          <property>aero/alpha-rad</property>
          <value> 0.05 </value>
          <property>icing/wing/k-CZalpha</property>
        </product>
      </function>
"""


def _lift_functions(xml_path) -> list[str]:
    axis = etree.parse(str(xml_path)).find(".//aerodynamics/axis[@name='LIFT']")
    return [f.get("name") for f in axis.findall("function")]


def test_a_new_derivative_is_one_function_in_the_aircraft_xml(tmp_path):
    """'add a derivative': a function in the LIFT axis of aircraft/c208b/c208b.xml, multiplied
    by its surface's icing/<surface>/k-* factor. Added to a copy of the root, the term is
    qbar S 0.05 alpha (1 + eta f_ice) as Eq. (16) says (computed here from the state and
    Table 1), JSBSim sums it into the lift, and the airplane trims at a lower alpha (more
    lift per degree carries the same weight at less angle)."""
    root = _root_copy(tmp_path)
    xml = root / "aircraft" / "c208b" / "c208b.xml"
    text = xml.read_text(encoding="utf-8")
    anchor = '    <axis name="LIFT">\n'
    assert text.count(anchor) == 1
    xml.write_text(text.replace(anchor, anchor + _EXERCISE_TERM), encoding="utf-8")
    assert _lift_functions(xml) == [
        "aero/coefficient/CLexercise_wf",
        *_lift_functions(REPO / "aircraft/c208b/c208b.xml"),
    ]

    request = conditions.condition("table3")
    f_ice = paper().table1.CZalpha
    base_alpha = {}
    for severity in (0.0, 1.0):
        base, extended = C208B(), C208B(root=root)
        for m in (base, extended):
            Icing(wing=severity).apply(m)
        base_alpha[severity] = trim(base, request).alpha_deg
        trimmed = trim(extended, request)
        term = extended.get("aero/coefficient/CLexercise_wf")
        expected = extended.get("aero/qbar-area") * extended.get("aero/alpha-rad") * 0.05 * (1 + severity * f_ice)
        assert term == pytest.approx(expected, rel=1e-12) and term > 0.0
        # JSBSim's wind-axis aerodynamic z force is the sum of the LIFT axis's functions.
        lift = sum(extended.get(name) for name in _lift_functions(xml))
        assert extended.get("forces/fwz-aero-lbs") == pytest.approx(lift, rel=1e-12)
        assert trimmed.alpha_deg < base_alpha[severity] - 0.01  # 0.05 alpha: ~1 % of the lift slope
    assert not C208B().has("aero/coefficient/CLexercise_wf")  # the repository's model is untouched
