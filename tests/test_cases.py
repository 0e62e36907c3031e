"""The paper's maneuvers as JSBSim scripts and Python runs (pyicing.paper.cases)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import REPO

from pyicing.core.errors import DivergenceError, UnknownPropertyError
from pyicing.flight.inputs import PilotInput
from pyicing.flight.trim import trim
from pyicing.jsbsim.model import C208B
from pyicing.jsbsim.runs import run_script
from pyicing.paper import conditions, lti
from pyicing.paper.cases import CASES, case_files, run_case
from pyicing.paper.generate import trim_text_difference

G = 32.174


@pytest.fixture(scope="module")
def runs():
    return {name: run_case(name) for name in CASES}


@pytest.mark.parametrize("name", list(CASES))
def test_committed_case_files_hold_the_current_trim(name):
    """Regenerate with `pyicing generate`. The trim's last bits follow the machine's BLAS
    kernel, so the committed numbers are held to the trim computed here within what the
    trim guarantees (pyicing.flight.trim.TRIM_AGREEMENT), the text between them to the letter."""
    for rel, text in case_files(CASES[name]).items():
        difference = trim_text_difference((REPO / rel).read_text(encoding="utf-8"), text)
        assert difference is None, f"{rel} is stale: {difference}"


@pytest.mark.slow
@pytest.mark.parametrize("name", list(CASES))
def test_standalone_jsbsim_gives_the_python_run(runs, name, tmp_path):
    exe = Path(sys.executable).parent / "jsbsim"
    command = [str(exe)] if exe.exists() else [sys.executable, "-m", "jsbsim.script"]
    subprocess.run(
        [*command, f"--root={REPO}", f"--script=scripts/{name}.xml", f"--outputpath={tmp_path}", "--nohighlight"],
        check=True,
        capture_output=True,
        timeout=300,
        cwd=tmp_path,
    )
    cli = pd.read_csv(tmp_path / f"{name}.csv").rename(columns={"Time": "time_sec"})
    python = runs[name].reset_index().drop(columns="in_envelope")  # pyicing's own column, not the script's
    assert list(cli.columns) == list(python.columns)
    assert np.abs(cli.to_numpy() - python.to_numpy()).max() <= 1e-9


@pytest.mark.parametrize("name", ["case1-clean", "case1-iced", "case2-iced"])
def test_climb_pilot_holds_113_kcas_with_small_inputs(runs, name):
    data = runs[name]
    assert data["calibrated_airspeed_kts"].sub(113.0).abs().max() < 5.0  # the 5 kn
    assert data["pilot_elevator_deg"].abs().max() < 0.5  # "small elevator inputs"


@pytest.mark.parametrize("name", ["case1-clean", "case1-iced", "case2-iced"])
def test_energy_balance_closes_in_the_climb(runs, name):
    """Physics: the specific excess power (T cos(alpha) - D) V / W goes into climb and
    into true airspeed, which grows as the airplane holds 113 KCAS in thinning air:
    dh/dt + (V/g) dV/dt. 5 % as the issue asks (Earth rotation takes 0.35 %)."""
    d = runs[name]
    v = d["true_airspeed_kts"].to_numpy() * 1.6878099
    vdot = np.gradient(v, d.index.to_numpy())
    excess = (d["thrust_lbs"] * np.cos(np.radians(d["alpha_deg"])) - d["drag_lbs"]).to_numpy() * v
    predicted = excess / d["weight_lbs"].to_numpy()
    used = d["rate_of_climb_fps"].to_numpy() + v * vdot / G
    steady = slice(10, -10)  # away from the ends of the finite differences
    assert np.allclose(used[steady], predicted[steady], rtol=0.05, atol=0.05)


def test_clean_climb_starts_at_the_papers_rate(runs):
    assert runs["case1-clean"]["rate_of_climb_fps"].iloc[0] * 60.0 == pytest.approx(210.0, rel=1e-6)


def test_ice_costs_climb_at_the_same_power(runs):
    clean, full, distributed = (runs[n]["altitude_ft"].iloc[-1] for n in ("case1-clean", "case1-iced", "case2-iced"))
    assert full < distributed < clean


def test_singlet_input_is_flown_as_asked(runs):
    d = runs["fc1-singlet"]["pilot_elevator_deg"]
    assert (d.loc[5.0:5.95] == -2.0).all()
    assert (d.loc[:4.95] == 0.0).all() and (d.loc[6.0:] == 0.0).all()


def test_overshoot_raises_the_pitch_attitude(runs):
    for name in ("case3-clean", "case3-iced"):
        d = runs[name]
        assert d["theta_deg"].max() > d["theta_deg"].iloc[0] + 3.0


@pytest.mark.parametrize("name", ["case3-clean", "case3-iced"])
def test_case3_pilot_overcontrols_first_and_holds_airspeed_after(runs, name):
    """The overshoot is flown as asked (-1.5 deg for 4 s, nothing taken off by the speed
    hold); from 4 s the climb pilot holds airspeed again. Same in the LTI reference."""
    d = runs[name]["pilot_elevator_deg"]
    assert (d.loc[:3.95] == -1.5).all()
    assert (d.loc[4.05:] != 0.0).any() and d.loc[4.05:].abs().max() <= 2.0
    r = lti.simulate(lti.table3_condition(), CASES[name]).set_index("time_sec")["pilot_elevator_deg"]
    assert np.allclose(r.loc[:3.95], -1.5) and (r.loc[4.05:] != 0.0).any()


@pytest.mark.parametrize(("name", "paper_deg"), [("case1-iced", 0.7), ("case2-iced", 0.6)])
def test_iced_trim_alpha_increase_is_the_papers(runs, name, paper_deg):
    """Section VI: +0.7 deg (case 1) and +0.6 deg (case 2) at the same power and airspeed;
    the issue's 0.15 deg."""
    d_alpha = runs[name]["alpha_deg"].iloc[0] - runs["case1-clean"]["alpha_deg"].iloc[0]
    assert d_alpha == pytest.approx(paper_deg, abs=0.15)


def test_replay_flies_the_recorded_elevator(runs):
    clean = runs["case1-clean"]
    replay = run_case("case1-iced", replay_elevator=clean)
    # On time: each step flies the history at the time its models see (not one step late,
    # which was 1e-3 deg off), so the replay's output is the recorded one to round-off.
    assert np.allclose(replay["pilot_elevator_deg"], clean["pilot_elevator_deg"], rtol=0.0, atol=1e-12)
    assert replay.attrs["inputs"]["kind"] == "table" and replay.attrs["climb_pilot"]["engaged"] is False
    # Flown like the clean airplane, the iced one climbs less.
    assert replay["altitude_ft"].iloc[-1] < clean["altitude_ft"].iloc[-1]


@pytest.mark.parametrize(
    "kwargs", [{"shape": "sawtooth"}, {"amplitude_deg": float("nan")}, {"duration_sec": 0.0}, {"start_time_sec": -1}]
)
def test_bad_pilot_inputs_raise(kwargs):
    with pytest.raises(ValueError):
        PilotInput(**kwargs)


def test_run_script_runs_any_script_and_keeps_its_csv(tmp_path):
    data = run_script("scripts/c208b-table3-60s.xml", tmp_path)
    assert data["time_sec"].iloc[-1] == pytest.approx(60.0, abs=0.1)
    written = pd.read_csv(tmp_path / "c208b-table3-60s.csv", comment="#")
    assert list(written.columns) == list(data.columns)
    assert np.array_equal(written.to_numpy(), data.to_numpy())
    # Physics: 60 s of the paper's 210 ft/min climb is about 210 ft (the PT6 lapses slowly).
    gain = data["altitude_ft"].iloc[-1] - data["altitude_ft"].iloc[0]
    assert gain == pytest.approx(210.0, rel=0.1)


def test_run_script_refuses_bad_input(tmp_path):
    with pytest.raises(FileNotFoundError):
        run_script("scripts/no-such-script.xml")
    with pytest.raises(UnknownPropertyError, match="elevator-cmd-nrom"):
        run_script("scripts/c208b-table3-60s.xml", properties={"fcs/elevator-cmd-nrom": 0.1})
    silent = tmp_path / "silent.xml"  # a script without an <output>
    text = (REPO / "scripts" / "c208b-table3-60s.xml").read_text(encoding="utf-8")
    silent.write_text(text[: text.index("<output")] + "</runscript>\n", encoding="utf-8")
    with pytest.raises(ValueError, match="writes no output"):
        run_script(silent)


def test_a_diverging_run_raises_with_its_time():
    # A NaN override is refused before the run (the one write check); a NaN that reaches
    # the model during the run (written behind the check's back) is caught in the output.
    with pytest.raises(ValueError, match="non-finite"):
        run_script("scripts/c208b-table3-60s.xml", properties={"fcs/elevator-cmd-norm": float("nan")})

    def poison(fdm):
        if fdm.get_sim_time() >= 2.0:
            fdm["fcs/elevator-cmd-norm"] = float("nan")

    with pytest.raises(DivergenceError) as info:
        run_script("scripts/c208b-table3-60s.xml", each_step=poison, end_time_sec=5.0)
    assert 2.0 <= info.value.time_sec <= 2.2  # the first 10 Hz output row after the NaN


def test_table_shape_flies_the_shipped_3211_multistep():
    """shape "table" flies pilot/input/history, scaled to the duration: the shipped one
    is the 3-2-1-1 multistep (+1 for 3/7, -1 for 2/7, +1 for 1/7, -1 for 1/7, then 0).
    Checked mid-segment, where the 0.1 % transitions do not reach."""
    start, duration, amplitude = 2.0, 7.0, 1.5
    data = run_script(
        "scripts/fc1-singlet.xml",
        properties={
            "pilot/input/shape": 5.0,
            "pilot/input/start-time-sec": start,
            "pilot/input/duration-sec": duration,
            "pilot/input/amplitude-deg": amplitude,
        },
        end_time_sec=12.0,
    ).set_index("time_sec")["pilot_elevator_deg"]
    for step_units, sign in ((1.5, 1.0), (4.0, -1.0), (5.5, 1.0), (6.5, -1.0), (8.0, 0.0), (-1.0, 0.0)):
        t = round((start + step_units * duration / 7.0) * 10.0) / 10.0  # an output sample (10 Hz)
        assert data.loc[t] == pytest.approx(sign * amplitude, abs=1e-12), t
    # Python's copy of the shape reads the same table: the two agree at every sample.
    shape = PilotInput("table", amplitude, start, duration).unit_shape(data.index.to_numpy())
    inner = np.abs(((data.index.to_numpy() - start) / duration * 7.0) % 1.0) > 0.02
    assert np.allclose(data.to_numpy()[inner], amplitude * shape[inner], atol=1e-9)


def test_power_lever_input_reaches_the_engine():
    """The generator's power-lever amplitude is added to the commanded lever from the
    start time: the engine's lever is the command plus 0.1 after it, the command before."""
    model = C208B()
    point = trim(model, conditions.condition("table3"))
    for name, value in {
        "pilot/input/shape": 1.0,  # step
        "pilot/input/start-time-sec": 1.0,
        "pilot/input/power-amplitude-norm": 0.1,
    }.items():
        model.set(name, value)
    model.fdm.run_ic()
    levers = {}
    while model.fdm.get_sim_time() < 2.0:
        model.run()
        levers[round(model.fdm.get_sim_time(), 3)] = model.get("powerplant/throttle-norm")
    assert levers[0.5] == pytest.approx(point.throttle_norm, abs=1e-12)
    assert levers[1.5] == pytest.approx(point.throttle_norm + 0.1, abs=1e-12)


@pytest.mark.parametrize(
    "kwargs", [{"power_amplitude_norm": 1.5}, {"power_amplitude_norm": float("nan")}, {"shape": "tabel"}]
)
def test_bad_power_inputs_raise(kwargs):
    with pytest.raises(ValueError):
        PilotInput(**kwargs)
