"""The ICTS pushover offered in FlightGear as a start-up scenario (``pyicing flightgear
--scenario NAME``, docs/flightgear.md "The ICTS pushover").

Always run: the scenario folder's start is its committed script's (the set file's initial
condition, controls, loading and presets are the script's numbers), its Nasal push is the
script's pilot input, timed in the model's frames as the script's (checked against a jsbsim
1.3 run of the script), a script that is not the model's trim or an unknown scenario is
refused before anything is written.

Slow, where FlightGear 2020.3 is installed: FlightGear starts the folder of the full-flaps,
full-tail-ice pushover (and then of flaps 20 clean), flies 2 s hands off, then the menu's
Nasal command flies the push;
FlightGear's samples are compared with the committed script's flight (jsbsim 1.3) at the same
frames of the push.
"""

from __future__ import annotations

import argparse
import math
import shutil
import time
import warnings
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import pandas as pd
import pytest
from conftest import REPO
from test_flightgear import BAD_LOG_LINES, flightgear, flying

from pyicing.core.errors import EnvelopeWarning
from pyicing.flight.tailplane import FELT_FORCE_LBS
from pyicing.flightgear import assemble, register
from pyicing.flightgear.bindings import ENGINE_CONTROLS, set_file_aliases
from pyicing.flightgear.scenarios import (
    FLIGHTGEAR_CONTROLS,
    LEFT_TO_THE_MODEL,
    LOADING,
    PUSH_PROPERTIES,
    hinge_every_frames,
    read_scenario,
    scenario_names,
)
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.jsbsim.recording import Recorder
from pyicing.jsbsim.runs import run_script

ICED = "pushover-flaps30-tail-iced"


@pytest.fixture(scope="module")
def root(tmp_path_factory) -> Path:
    """A JSBSim root whose ``aircraft/`` receives the scenario folder."""
    return tmp_path_factory.mktemp("fg-pushover")


@pytest.fixture(scope="module")
def assembled(root):
    return assemble(root / "aircraft", scenario=ICED)


@pytest.fixture(scope="module")
def scenario():
    return read_scenario(REPO, ICED)


def _set(folder: Path) -> ElementTree.Element:
    return ElementTree.parse(folder / "c208b-set.xml").getroot()


def _flat(element: ElementTree.Element, prefix: str = "") -> dict[str, str]:
    """Every leaf below ``element`` as ``path: text`` (``path`` slash-separated)."""
    out = {}
    for child in element:
        path = f"{prefix}{child.tag}"
        if len(child):
            out.update(_flat(child, path + "/"))
        elif child.get("alias") is None:
            out[path] = (child.text or "").strip()
    return out


# --- the folder ----------------------------------------------------------------------------


def test_the_scenario_folder_starts_at_its_committed_scripts_trim(assembled, scenario):
    """The set file holds the committed script's start: the reset file's angle of attack and
    calibrated airspeed (pitch = alpha, level), the script's controls, flaps and loading, and
    every other <run> property of the script preset, each with the file's exact value (pyicing's
    trim of the start agrees with them to their printing, else the folder is refused)."""
    root = _set(assembled.folder)
    values = scenario.values
    assert float(root.findtext("fdm/jsbsim/ic/alpha-deg")) == scenario.initial["alpha_deg"]
    assert (
        float(root.findtext("sim/presets/pitch-deg")) == scenario.initial["alpha_deg"] + scenario.initial["gamma_deg"]
    )
    assert float(root.findtext("fdm/jsbsim/ic/vc-kts")) == scenario.initial["calibrated_airspeed_kts"]
    for model, control in FLIGHTGEAR_CONTROLS.items():
        path = control.strip("/").replace("engine[0]", "engine")
        assert float(root.findtext(path)) == values[model], model
    for name in LOADING:
        assert float(root.findtext(f"fdm/jsbsim/{name}")) == values[name], name
    presets = _flat(root.find("fdm/jsbsim"))
    expected = {n: v for n, v in scenario.run if n not in (*FLIGHTGEAR_CONTROLS, *LOADING, *PUSH_PROPERTIES)}
    expected = {n: v for n, v in expected.items() if n not in LEFT_TO_THE_MODEL}
    assert expected and all(float(presets[n]) == v for n, v in expected.items()), expected
    assert values["icing/tail/severity-final"] == 1.0 and "fcs/elevator-tab-cmd-deg" in expected
    # The start the command line gives FlightGear: the reset file's altitude and speed.
    assert assembled.start.altitude_ft == scenario.initial["altitude_ft"]
    assert assembled.start.calibrated_airspeed_kts == pytest.approx(scenario.initial["calibrated_airspeed_kts"])


def test_every_preset_is_an_input_the_assembled_model_accepts(root, assembled, scenario):
    # Through the package's one write check (the scripts' lint): an input of the loaded
    # model (the assembled files), its value within the input's bounds.
    model = C208B(root)
    for name, value in scenario.presets.items():
        model.check_write(name, value)


def test_the_menu_offers_the_push_and_the_nasal_is_the_scripts_pilot_input(assembled, scenario):
    items = {i.findtext("label"): i.findtext("binding/script") for i in _set(assembled.folder).iter("item")}
    assert items[f"ICTS pushover: push ({scenario.label})"] == "c208b.pushover()"
    assert items["ICTS pushover: stop the push"] == "c208b.pushover_stop()"
    nasal = (assembled.folder / "Nasal" / "c208b.nas").read_text(encoding="utf-8")
    assert "var pushover = func" in nasal and "var pushover_stop = func" in nasal
    script = ElementTree.parse(REPO / "scripts" / f"{ICED}.xml").getroot()
    run = {p.text.strip(): p.get("value") for p in script.find("run").findall("property")}
    for name in PUSH_PROPERTIES:  # the exact doubles (repr both ways)
        assert f'["{name}", {float(run[name])!r}]' in nasal, name
    assert f"var PUSHOVER_START_FRAME = {scenario.push_start_frame};" in nasal
    assert f"var PUSHOVER_DT_SEC = {float(script.find('run').get('dt'))!r};" in nasal


def test_the_push_is_timed_in_the_models_frames_as_the_scripts():
    """What the Nasal's timing relies on, observed in jsbsim 1.3 flying the committed script:
    the hinge moment is computed at exactly the frames that are multiples of
    hinge_every_frames (read from the elevator system), the script's frame count is its
    clock in steps, and its push starts (the input's time reaching 0) at push_start_frame."""
    scenario = read_scenario(REPO, ICED)
    columns = {
        "t": "simulation/sim-time-sec",
        "frame": "simulation/frame",
        "due": "aero/ht/hinge/due",
        "input_t": "pilot/input/time-in-sec",
    }
    recorder = Recorder(columns, every=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", EnvelopeWarning)
        run_script(f"scripts/{ICED}.xml", end_time_sec=1.0, recorders=[recorder])
    flown = recorder.frame().reset_index(drop=True)
    every = hinge_every_frames(REPO / "systems" / "c208b-elevator.xml")
    assert every > 1
    frames = flown["frame"].astype(int)
    assert (flown["due"] == 1.0).equals(frames % every == 0)
    assert ((flown["t"] / scenario.dt_sec - frames).abs() < 1e-6).all()
    assert int(frames[flown["input_t"] >= -1e-9].iloc[0]) == scenario.push_start_frame


def test_a_script_that_is_not_the_models_trim_is_refused(tmp_path):
    copy = tmp_path / "root"
    for sub in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO / sub, copy / sub)
    script = copy / "scripts" / f"{ICED}.xml"
    value = read_scenario(REPO, ICED).values[P.THROTTLE_CMD.name]
    text = script.read_text(encoding="utf-8")
    assert text.count(f'value="{value!r}"') == 1
    script.write_text(text.replace(f'value="{value!r}"', f'value="{value + 0.01!r}"'), encoding="utf-8")
    with pytest.raises(ValueError, match="not this model's trim"):
        assemble(tmp_path / "out", root=copy, scenario=ICED)
    assert not (tmp_path / "out" / "c208b").exists()


def test_an_unknown_scenario_and_a_scenario_with_a_start_are_refused(tmp_path):
    with pytest.raises(ValueError, match="unknown pushover scenario 'pushover-flaps5-clean'"):
        assemble(tmp_path, scenario="pushover-flaps5-clean")
    parser = argparse.ArgumentParser(prog="pyicing")
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["flightgear", "--out", str(tmp_path), "--scenario", ICED, "--altitude-ft", "9000"])
    with pytest.raises(ValueError, match="--scenario starts at its script's trim"):
        args.func(args)
    assert not (tmp_path / "c208b").exists()
    assert set(scenario_names()) == {f"pushover-flaps{f}-{k}" for f in (0, 10, 20, 30) for k in ("clean", "tail-iced")}


def test_the_command_assembles_a_scenario_and_says_how_to_fly_it(tmp_path, capsys):
    parser = argparse.ArgumentParser(prog="pyicing")
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["flightgear", "--out", str(tmp_path), "--scenario", "pushover-flaps0-clean"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    # The script's start: 5,000 ft and 130 KCAS at flaps 0 (pyicing.flight.tailplane).
    assert "--altitude=5000" in out and "--vc=130" in out
    assert float(_set(tmp_path / "c208b").findtext("controls/flight/flaps")) == 0.0


def test_a_preset_the_set_file_would_write_twice_is_refused():
    # FlightGear would read a folder written twice as two numbered nodes, and a property
    # cannot also be a folder: both refused when the set file's tree is built.
    with pytest.raises(ValueError, match="set twice"):
        set_file_aliases(ENGINE_CONTROLS, values={ENGINE_CONTROLS[0].model[0]: 0.5})
    with pytest.raises(ValueError, match="is a property, not a folder"):
        set_file_aliases((), values={"icing/tail": 1.0, "icing/tail/severity-final": 1.0})
    text = set_file_aliases(ENGINE_CONTROLS, values={"fcs/elevator-tab-cmd-deg": 0.715446316})
    assert text.count("<fcs>") == 1 and '<elevator-tab-cmd-deg type="double">0.715446316</elevator-tab-cmd-deg>' in text


# --- FlightGear ------------------------------------------------------------------------------

HOLD_SEC = 2.0  # hands off at the start, before the push
# The push flown at a quarter of real time (JSBSim's step stays 1/120 s), so that the
# property server's samples, one a frame, resolve it on a loaded machine: measured at a load
# of 20 on 2 cores, 14-21 samples in the push's 3.1 s at real time (one run of several with
# fewer than 8), 80 at a quarter.
PUSH_SPEED_UP = 0.25
END_SEC = 3.1  # of the script's clock: at full flaps the push leaves the data's alpha at 3.2 s
SAMPLED = {
    "t": "/fdm/jsbsim/simulation/sim-time-sec",
    "frame": "/fdm/jsbsim/simulation/frame",
    "nz": "/fdm/jsbsim/forces/load-factor",
    "force": "/fdm/jsbsim/fcs/column-force-lbs",
    "tail_alpha": "/fdm/jsbsim/aero/ht/hinge/alpha-deg",
    "tail_stall_deg": "/fdm/jsbsim/aero/ht/alpha-stall-rad",
    "flaps": "/fdm/jsbsim/fcs/flap-pos-deg",
    "tail": "/fdm/jsbsim/icing/tail/severity",
    "tab": "/fdm/jsbsim/fcs/elevator-tab-pos-deg",
    "thrust": "/fdm/jsbsim/powerplant/thrust-lbs",
    "vt": "/fdm/jsbsim/velocities/vt-fps",
    "alpha": "/fdm/jsbsim/aero/alpha-deg",
    "rho": "/fdm/jsbsim/atmosphere/rho-slugs_ft3",
}
PUSH_INFO = ("command-sec", "command-frame", "start-sec", "start-frame")


CLEAN = "pushover-flaps20-clean"
FLOWN = (ICED, CLEAN)  # full flaps with full tail ice (the reversal), flaps 20 clean (push to 0 g)


@pytest.fixture(scope="module", params=FLOWN)
def pushover_flight(request, tmp_path_factory) -> dict:
    """FlightGear starts the scenario's folder (frozen), flies HOLD_SEC hands off in real time,
    then the menu's Nasal command c208b.pushover() at PUSH_SPEED_UP; sampled until the
    script's END_SEC of the push."""
    name = request.param
    scenario = read_scenario(REPO, name)
    assembled = assemble(tmp_path_factory.mktemp(f"fg-{name}") / "aircraft", scenario=name)
    names = list(SAMPLED)
    with flying(assembled.folder.parent, assembled.start, request, tmp_path_factory) as (client, process, record):
        record.update(name=name, scenario=scenario, assembled=assembled)

        def sample() -> dict:
            if process.poll() is not None:
                raise RuntimeError(f"FlightGear exited; see {record['log_path']}")
            return dict(zip(names, client.get_floats(list(SAMPLED.values())), strict=True))

        record["start"] = sample()
        client.set("/sim/speed-up", 1)
        client.set("/sim/freeze/clock", False)
        client.set("/sim/freeze/master", False)
        rows = [sample()]
        while rows[-1]["t"] < rows[0]["t"] + HOLD_SEC:
            rows.append(sample())
        record["hold"] = rows
        client.set("/sim/speed-up", PUSH_SPEED_UP)
        record["command"] = client.run("nasal", script="c208b.pushover()")
        record["push_info"] = dict(
            zip(PUSH_INFO, client.get_floats([f"/c208b/pushover/{k}" for k in PUSH_INFO]), strict=True)
        )
        end_frame = record["push_info"]["start-frame"] + round(END_SEC / scenario.dt_sec) - scenario.push_start_frame
        rows = [sample()]
        while rows[-1]["frame"] < end_frame:
            rows.append(sample())
        record["push"] = rows
        record["crashed"] = client.get("/sim/crashed")
        client.exit()
    record["elapsed_sec"] = time.monotonic() - record["started"]
    return record


def _script_frames(name: str, end_sec: float) -> pd.DataFrame:
    """The committed script flown by jsbsim 1.3, every frame, indexed by frame."""
    columns = {
        "frame": "simulation/frame",
        "force": P.COLUMN_FORCE.name,
        "nz": P.LOAD_FACTOR.name,
        "tail_alpha": P.HINGE_TAIL_ALPHA_DEG.name,
        "thrust": "powerplant/thrust-lbs",
        "vt": "velocities/vt-fps",
    }
    recorder = Recorder(columns, every=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", EnvelopeWarning)
        run_script(f"scripts/{name}.xml", end_time_sec=end_sec, recorders=[recorder])
    return recorder.frame().reset_index(drop=True).set_index("frame")


@pytest.mark.slow
@flightgear
def test_flightgear_starts_the_scenario_at_the_scripts_state(pushover_flight):
    """FlightGear's start: the script's true airspeed (pyicing's trim, to 1e-3 ft/s) and angle
    of attack (the set file's 9 decimals), the flaps at 30 deg, the tail iced, the script's
    tab, the column force zero and the engine at the script's thrust (within 1 lbf: after a
    mid-flight reset it was at -22 lbf, flight idle). FlightGear's start-up trim of JSBSim
    ends "Failed" here (its air is not JSBSim's standard atmosphere: docs/flightgear.md) and
    FlightGear keeps the initial condition, which is the script's."""
    scenario, assembled = pushover_flight["scenario"], pushover_flight["assembled"]
    assert pushover_flight["returncode"] == 0 and pushover_flight["crashed"] in ("false", "0", "")
    bad = [line for line in pushover_flight["log"].splitlines() if BAD_LOG_LINES.search(line)]
    assert not bad, bad[:10]
    start = pushover_flight["start"]
    script = _script_frames(pushover_flight["name"], 0.1)
    assert start["vt"] == pytest.approx(assembled.start.true_airspeed_fps, abs=1e-3)
    assert start["alpha"] == pytest.approx(scenario.initial["alpha_deg"], abs=1e-8)
    assert start["flaps"] == scenario.flaps_norm * 30.0
    assert start["tail"] == scenario.values["icing/tail/severity-final"]
    assert start["tab"] == scenario.values["fcs/elevator-tab-cmd-deg"]
    assert abs(start["force"]) < 0.01
    assert start["thrust"] == pytest.approx(script.loc[0, "thrust"], abs=1.0)


@pytest.mark.slow
@flightgear
def test_flightgear_holds_the_scenarios_trim_hands_off(pushover_flight):
    """2 s hands off before the push: the column force stays within 0.05 lbf of zero and the
    load factor within 0.005 g of its start (measured: 0.011 lbf, 0.0006 g)."""
    rows = pd.DataFrame(pushover_flight["hold"])
    assert rows["t"].iloc[-1] - rows["t"].iloc[0] >= HOLD_SEC
    assert rows["force"].abs().max() < 0.05
    assert (rows["nz"] - pushover_flight["start"]["nz"]).abs().max() < 0.005


# FlightGear's push against the committed script's at the same frame of the push: FlightGear's
# JSBSim (2020.3's copy) flies the same XML as jsbsim 1.3, and FlightGear's atmosphere at
# 5,000 ft is 0.34 % less dense than JSBSim's standard one (measured), so its dynamic pressure
# is that much lower: 0.0035 g of nz at 1 g and 0.15 lbf of the 48 lbf push (measured 0.0036 g,
# 0.13 lbf, 0.002 deg of tail angle). Tolerances: about three times those, still 1 % of the
# ranges flown (0.05 deg of tail angle: 1 % of the 8 deg the push sweeps).
PUSH_AGREEMENT = {"force": 0.5, "nz": 0.01, "tail_alpha": 0.05}


@pytest.mark.slow
@flightgear
def test_flightgears_pushover_flies_as_the_script(pushover_flight):
    info, scenario = pushover_flight["push_info"], pushover_flight["scenario"]
    assert pushover_flight["command"]
    # The push starts the script's 60 frames after the command and at most 11 more, at the
    # script's phase in the hinge moment's 12-frame schedule.
    every = hinge_every_frames(REPO / "systems" / "c208b-elevator.xml")
    steps = info["start-frame"] - info["command-frame"]
    assert scenario.push_start_frame <= steps < scenario.push_start_frame + every
    assert (info["start-frame"] - scenario.push_start_frame) % every == 0
    rows = pd.DataFrame(pushover_flight["push"])
    rows["script_frame"] = (rows["frame"] - info["start-frame"] + scenario.push_start_frame).astype(int)
    script = _script_frames(pushover_flight["name"], END_SEC)
    rows = rows[rows["script_frame"].between(0, script.index.max())]
    assert len(rows) >= 10, len(rows)  # a sample every 0.3 s of the push at least
    difference = {
        c: float((rows[c] - script.loc[rows["script_frame"], c].to_numpy()).abs().max()) for c in PUSH_AGREEMENT
    }
    assert all(difference[c] < PUSH_AGREEMENT[c] for c in difference), difference


@pytest.mark.slow
@flightgear
def test_flightgears_pushover_reverses_the_iced_force_before_zero_g_and_not_the_clean_one(pushover_flight):
    """The iced reversal in FlightGear: the push felt, then the force through zero with nz
    still above 0, the tail's angle at the reversal (between the last pushing and the first
    reversed sample) within 1 deg of the iced tail's stall angle (the model's, read in flight);
    flaps 20 clean: a push (force above FELT_FORCE_LBS) at every sample from the push felt to
    the first at or below 0 g, as AC 23.1419-2's pushover asks of a clean tail."""
    rows = pd.DataFrame(pushover_flight["push"])
    start = pushover_flight["push_info"]["start-sec"]
    felt = rows[(rows["t"] > start) & (rows["force"] > FELT_FORCE_LBS)]
    assert not felt.empty
    after = rows[rows["t"] > felt["t"].iloc[0]]
    if pushover_flight["name"] == CLEAN:
        zero_g = after.index[after["nz"] <= 0.0]
        assert len(zero_g), rows  # 0 g reached within the push flown
        pushing = after.loc[: zero_g[0] - 1, "force"]
        assert len(pushing) >= 3 and (pushing > FELT_FORCE_LBS).all(), rows
        return
    reversed_at = after.index[after["force"] <= 0.0]
    assert len(reversed_at), rows
    first = rows.loc[reversed_at[0]]
    last_push = rows.loc[reversed_at[0] - 1]
    assert first["nz"] > 0.0
    stall_deg = -math.degrees(first["tail_stall_deg"])  # the iced tail stalls at a negative angle
    assert first["tail_alpha"] - 1.0 <= stall_deg <= last_push["tail_alpha"] + 1.0, (last_push, first, stall_deg)
