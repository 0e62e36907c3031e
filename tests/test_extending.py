"""The paths docs/architecture.md gives for extending pyicing, each walked once.

The icing-factor path (the TOML's Table 1 -> the generated system) is walked by
tests/test_generate.py, the report-row path (a row id keeps its target) by
tests/test_report.py; this file walks the two that need a new definition in code: a
maneuver, flown from its generated script on a copy of the JSBSim root, and a study, on
the generic resumable runner.
"""

from __future__ import annotations

import math
import shutil
from dataclasses import dataclass

import pytest
from conftest import REPO

from pyicing import conditions
from pyicing.cases import Case, PilotInput, case_files
from pyicing.icing import Icing
from pyicing.model import C208B
from pyicing.runs import run_script
from pyicing.studies.runner import Study, run_study
from pyicing.studies.store import Column
from pyicing.trim import TrimRequest, trim

pytestmark = pytest.mark.slow


def _root_copy(tmp_path):
    root = tmp_path / "root"
    for folder in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO / folder, root / folder)
    return root


def test_a_new_maneuver_is_one_case_definition(tmp_path):
    """'add a maneuver': a Case in pyicing/cases.py, whose files pyicing generate writes.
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
    request = TrimRequest.from_condition("table3").with_(airspeed_kts=point.airspeed_kcas).with_target(gamma_deg=0.0)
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
    points = [SpeedPoint(v) for v in (100.0, 120.0, 140.0)]
    first = run_study(LEVEL_POWER, points, {"altitude": "table3"}, tmp_path, workers=1)
    # Physics, not our output: beyond the minimum-power speed the power for level flight
    # grows with speed. The model's level trims at 90-140 KCAS fit CD = 0.037 + 0.043 CL^2,
    # whose minimum power is at CL = sqrt(3 CD0 / k) = 1.6; 100 KCAS flies at CL 0.91, so
    # the lever rises monotonically from 100 to 140 KCAS.
    levers = first.table.set_index("airspeed_kcas")["power_lever"]
    assert levers.is_monotonic_increasing and all(0.0 < v < 1.0 for v in levers)
    assert sorted(first.computed) == sorted(p.key for p in points)
    again = run_study(LEVEL_POWER, points, {"altitude": "table3"}, tmp_path, workers=1)
    assert again.computed == [] and again.table.equals(first.table)  # resumed, not recomputed
    assert not math.isnan(again.table["power_lever"].iloc[0])
