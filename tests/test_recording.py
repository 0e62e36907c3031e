"""The one recorder and the one flight loop (pyicing.jsbsim.recording, issue 21).

The expected sample times follow from JSBSim's fixed step (1/120 s) and the loop's stated
rule (a sample before step k when ``every`` divides k, and the final state if asked); the
recorded values are checked against JSBSim's own output of the same run, an independent
writer of the same states.
"""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO

from pyicing.core.errors import UnknownPropertyError
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.recording import Recorder, fly_steps
from pyicing.jsbsim.runs import run_script
from pyicing.paper import conditions

DT = 1.0 / 120.0  # the model's step (aircraft/c208b: JSBSim's default rate, 120 Hz)


@pytest.fixture
def trimmed(model):
    from pyicing.flight.trim import trim

    trim(model, conditions.condition("table3"))
    return model


def _times(recorder: Recorder) -> np.ndarray:
    return recorder.array()[:, 0]


def test_samples_before_every_nth_step_and_at_the_end(trimmed):
    every10 = Recorder({"t": P.SIM_TIME}, every=10)
    grid_only = Recorder({"t": P.SIM_TIME}, every=10, final=False)
    end = fly_steps(trimmed.fdm, [every10, grid_only], steps=25)
    assert (end.steps, end.stopped) == (25, False)
    assert end.time_sec == pytest.approx(25 * DT, abs=1e-12)
    # Before steps 0, 10 and 20, then the state after step 25.
    np.testing.assert_allclose(_times(every10), np.array([0, 10, 20, 25]) * DT, rtol=0, atol=1e-12)
    np.testing.assert_allclose(_times(grid_only), np.array([0, 10, 20]) * DT, rtol=0, atol=1e-12)


def test_a_step_of_several_frames_is_those_frames_with_no_sample_between(trimmed):
    # frames_per_step=3: 10 steps are 30 of JSBSim's frames; the samples fall before every
    # third frame, and the state reached is that of 30 single frames, bit for bit.
    from pyicing.flight.trim import trim
    from pyicing.jsbsim.model import C208B

    grid = Recorder({"t": P.SIM_TIME, "theta": P.THETA_DEG})
    end = fly_steps(trimmed.fdm, [grid], steps=10, frames_per_step=3)
    assert (end.steps, end.stopped) == (10, False) and end.time_sec == pytest.approx(30 * DT, abs=1e-12)
    np.testing.assert_allclose(_times(grid), np.arange(11) * 3 * DT, rtol=0, atol=1e-12)
    single = C208B()
    trim(single, conditions.condition("table3"))
    fine = Recorder({"t": P.SIM_TIME, "theta": P.THETA_DEG})
    fly_steps(single.fdm, [fine], steps=30)
    assert fine.array()[::3].tolist() == grid.array().tolist()
    with pytest.raises(ValueError, match="frames_per_step"):
        fly_steps(trimmed.fdm, [], steps=1, frames_per_step=0)


def test_each_step_acts_after_the_sample_and_before_the_step(trimmed):
    # The pilot's write at step 5 is seen from the sample before step 6 on, not at step 5's.
    seen = Recorder({"elevator": P.ELEVATOR_CMD})
    trim_elevator = trimmed.get(P.ELEVATOR_CMD)
    count = [0]

    def pilot(fdm):
        if count[0] == 5:
            fdm[P.ELEVATOR_CMD.name] = trim_elevator + 0.1
        count[0] += 1

    fly_steps(trimmed.fdm, [seen], steps=8, each_step=pilot)
    column = seen.array()[:, 0]
    assert list(column[:6]) == [trim_elevator] * 6
    assert column[6:] == pytest.approx([trim_elevator + 0.1] * 3, abs=1e-12)


def test_end_time_stops_the_flight(trimmed):
    recorder = Recorder({"t": P.SIM_TIME})
    end = fly_steps(trimmed.fdm, [recorder], end_time_sec=0.5)
    assert end.steps == 60  # 0.5 s at 120 Hz
    assert _times(recorder)[-1] == pytest.approx(0.5, abs=1e-12)
    assert len(recorder.rows) == 61  # before each of the 60 steps, and the end


def test_an_unknown_property_is_refused_before_any_step(trimmed):
    recorder = Recorder({"t": P.SIM_TIME, "typo": "velocities/vc-ktss"})
    with pytest.raises(UnknownPropertyError, match="velocities/vc-ktss"):
        fly_steps(trimmed.fdm, [recorder], steps=10)
    assert trimmed.get(P.SIM_TIME) == 0.0


@pytest.mark.parametrize("every", [0, -1, 1.5, True, "2"])
def test_a_bad_rate_is_refused(every):
    with pytest.raises(ValueError, match="must be a whole number >= 1"):
        Recorder({"t": P.SIM_TIME}, every=every)


def test_a_recorder_in_a_script_run_reads_what_jsbsim_writes():
    # JSBSim's output of this script (10 Hz, c208b-table3-60s) is written after each step it
    # is due; a recorder samples before the step, which is the state after the previous one.
    # So a recorder every 12 steps reads the rows JSBSim wrote, to the CSV's printed digits.
    recorder = Recorder({"time": P.SIM_TIME, "alt": P.ALTITUDE, "vc": P.CALIBRATED_AIRSPEED}, every=12)
    data = run_script("scripts/c208b-table3-60s.xml", end_time_sec=5.0, recorders=[recorder])
    rows = recorder.array()
    output = data.set_index("time_sec")
    common = [t for t in rows[:, 0] if np.isclose(output.index.to_numpy(), t, atol=1e-6, rtol=0).any()]
    assert len(common) >= 40  # 5 s at 10 Hz
    for t, alt, vc in rows[np.isin(rows[:, 0], common)]:
        row = output.iloc[int(np.argmin(abs(output.index.to_numpy() - t)))]
        assert alt == pytest.approx(row["altitude_ft"], rel=1e-8)
        assert vc == pytest.approx(row["calibrated_airspeed_kts"], rel=1e-8)


def test_no_other_module_steps_jsbsim():
    # The one flight loop: ``.run()`` is called in pyicing only by recording.fly_steps and
    # by C208B itself (its dt = 0 evaluations and its one-step ``run``).
    # risk/rare.py runs OpenTURNS algorithms (SubsetSampling, FORM: their own ``run()``); it
    # holds no JSBSim object (checked below: it imports neither jsbsim nor the model), the
    # flights it asks for being stepped by RiskFlight through fly_steps.
    # risk/importance.py likewise (OpenTURNS' ProbabilitySimulationAlgorithm).
    allowed = {"jsbsim/recording.py", "jsbsim/model.py", "risk/rare.py", "risk/importance.py"}
    package = Path(REPO) / "pyicing"
    for name in ("rare.py", "importance.py"):
        tree = ast.parse((package / "risk" / name).read_text(encoding="utf-8"))
        imported = {
            (node.module or "") if isinstance(node, ast.ImportFrom) else alias.name
            for node in ast.walk(tree)
            if isinstance(node, ast.Import | ast.ImportFrom)
            for alias in node.names
        }
        assert not any("jsbsim" in name for name in imported), imported
    stepping = []
    for path in sorted(package.rglob("*.py")):
        relative = path.relative_to(package).as_posix()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Attribute)
                and node.func.attr == "run"
                and not node.args
                and relative not in allowed
            ):
                stepping.append(f"{relative}:{node.lineno}")
    assert not stepping, "JSBSim stepped outside the one flight loop: " + ", ".join(stepping)
