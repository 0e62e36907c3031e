"""The per-step cost's restructuring of the C208B's XML (issues 23 and 24: at most 1.1
times the DHC-6's per step, ``bench/step_cost.py``; docs/benchmarks.md, "Per-step cost").

The XML computes some terms less often or not at all where they are exactly known, and
these tests hold it to the numbers that restructuring must keep:

* the wing's and the tail's iced stall angles are computed at 10 Hz with the ice (an
  execrate-12 channel of the flight controls, after the icing channels), not by the
  aerodynamics each step: each equals the clean angle less the severity times the fall
  at full ice (the documented model, docs/icing.md "Iced stall"), and a write of the fall
  mid-flight takes effect within one 10 Hz frame (the choice docs/benchmarks.md states);
* the flap terms are computed only with the flaps out of their up position and the stall
  drag rise only past the stall: elsewhere each is exactly 0 (their tables' first row, the
  max of 0 and a negative angle), and where computed each equals its documented product;
* the structure itself, so that a later edit that puts the terms back at every step
  fails here (main's code before this change fails these);
* the icing system's gates (systems/c208b-icing.xml, docs/benchmarks.md "Per-step
  cost"): the wing's, the tail's and the wing halves' channels run only while they can
  differ from the clean airplane's numbers. The reference is the same system with the
  gates taken out (each of those channels back at every 10 Hz frame, as before the
  gates), flown beside it through ice that arrives, ramps and leaves mid-frame: every
  property the same bit for bit but the skipped channels' intermediates, and the ramp
  script's CSV byte for byte;
* the pilot's gate (systems/c208b-pilot.xml): its output channel is skipped while every
  pilot is off and the replay angle is 0; the reference is the same system with the
  gate taken out (the channel at every step), flown beside it through an elevator input
  with a power lever input, the climb pilot, the force pilot and a replay.

That the flights are the same bit for bit is held by the script regressions
(tests/test_regression.py, tests/test_scripts.py and the committed cases' CSVs).
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO, run_script
from lxml import etree

from pyicing.flight.icing import Icing
from pyicing.flight.trim import trim
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions

AIRCRAFT = REPO / "aircraft" / "c208b" / "c208b.xml"
# The documented stall model (c208b.xml's properties, systems/c208b-icing.xml's falls).
WING_CLEAN_DEG, TAIL_CLEAN_DEG = 13.5, 16.0
WING_FALL_DEG, TAIL_FALL_DEG = 4.0, 6.0
# An angle computed by another expression of the same numbers (degrees times pi / 180 in
# another order) agrees to a few units of the last place: 1e-12 rad is far below any
# angle that matters and far above that rounding.
ANGLE_TOL_RAD = 1e-12


def _stall_angles_rad(model: C208B) -> tuple[float, float]:
    return model.get("aero/wf/alpha-stall-rad"), model.get("aero/ht/alpha-stall-rad")


@pytest.fixture(scope="module")
def iced() -> C208B:
    model = C208B()
    Icing(wing=0.5, tail=1.0).apply(model)
    trim(model, conditions.condition("table3"))
    return model


def test_the_stall_angles_follow_the_documented_model_with_ice(iced):
    wing, tail = _stall_angles_rad(iced)
    assert wing == pytest.approx(math.radians(WING_CLEAN_DEG - 0.5 * WING_FALL_DEG), abs=ANGLE_TOL_RAD)
    assert tail == pytest.approx(math.radians(TAIL_CLEAN_DEG - 1.0 * TAIL_FALL_DEG), abs=ANGLE_TOL_RAD)


def test_a_write_of_the_fall_at_full_ice_takes_effect_within_one_10_hz_frame():
    model = C208B()
    Icing(wing=1.0, tail=0.0).apply(model)
    trim(model, conditions.condition("table3"))
    old = math.radians(WING_CLEAN_DEG - WING_FALL_DEG)
    new = math.radians(WING_CLEAN_DEG - 2.0)
    assert model.get("aero/wf/alpha-stall-rad") == pytest.approx(old, abs=ANGLE_TOL_RAD)
    model.set("icing/wing/delta-alpha-stall-deg", 2.0)
    seen = []
    for _ in range(12):  # one 10 Hz frame at JSBSim's 120 Hz
        model.run()
        seen.append(model.get("aero/wf/alpha-stall-rad"))
        # The aerodynamics' stall break reads the same angle as the published one.
        stalled = model.get("aero/alpha-rad") > seen[-1]
        assert model.get("aero/wf/stalled") == float(stalled)
    assert all(v == pytest.approx(old, abs=ANGLE_TOL_RAD) or v == pytest.approx(new, abs=ANGLE_TOL_RAD) for v in seen)
    assert seen[-1] == pytest.approx(new, abs=ANGLE_TOL_RAD)


def test_flap_terms_are_exactly_zero_flaps_up_and_the_table_product_flaps_down():
    model = C208B()
    trim(model, conditions.condition("table3"))
    for term in ("CLflap_wf", "CDflap_wf", "Cmflap_wf"):
        assert model.get(f"aero/coefficient/{term}") == 0.0
    model.set("fcs/flap-cmd-norm", 2.0 / 3.0)  # 20 deg: the flap tables' third row
    for _ in range(1200):  # 10 s: the flaps run 30 deg in 10 s (c208b.xml's kinematic)
        model.run()
    assert model.get("fcs/flap-pos-deg") == pytest.approx(20.0, abs=1e-9)
    qbar_area = model.get("aero/qbar-area")
    k_cd = model.get("icing/wing/k-CD")
    cbar = model.get("metrics/cbarw-ft")
    # c208b.xml's flap tables at 20 deg: CL 0.60, CD 0.025, Cm -0.06 (estimates).
    assert model.get("aero/coefficient/CLflap_wf") == pytest.approx(qbar_area * 0.60, rel=1e-12)
    assert model.get("aero/coefficient/CDflap_wf") == pytest.approx(qbar_area * 0.025 * k_cd, rel=1e-12)
    assert model.get("aero/coefficient/Cmflap_wf") == pytest.approx(qbar_area * cbar * -0.06, rel=1e-12)


def test_the_stall_drag_rise_is_zero_below_the_stall_and_the_documented_square_past_it():
    model = C208B()
    trim(model, conditions.condition("table3"))
    assert model.get("aero/wf/stalled") == 0.0
    assert model.get("aero/coefficient/CDstall_wf") == 0.0
    # Past the clean stall (13.5 deg) at the same airspeed: the drag rise 2.0 (alpha - alpha_stall)^2.
    model.set("ic/alpha-deg", 15.0)
    model.evaluate()
    alpha, stall = model.get("aero/alpha-rad"), model.get("aero/wf/alpha-stall-rad")
    assert model.get("aero/wf/stalled") == 1.0
    expected = model.get("aero/qbar-area") * 2.0 * (alpha - stall) ** 2 * model.get("icing/wing/k-CD")
    assert model.get("aero/coefficient/CDstall_wf") == pytest.approx(expected, rel=1e-12)


def test_the_terms_are_structured_for_the_step_cost():
    tree = etree.parse(str(AIRCRAFT))
    (channel,) = tree.xpath("//flight_control/channel[@name='Iced stall angles']")
    assert channel.get("execrate") == "12"
    names = {f.get("name") for f in channel.findall("fcs_function")}
    assert names == {"aero/wf/alpha-stall-rad", "aero/ht/alpha-stall-rad"}
    assert not tree.xpath("//aerodynamics/function[@name='aero/wf/alpha-stall-rad' or @name='aero/ht/alpha-stall-rad']")
    for term, gate in (
        ("CLflap_wf", "aero/flaps-extended"),
        ("CDflap_wf", "aero/flaps-extended"),
        ("Cmflap_wf", "aero/flaps-extended"),
        ("CDstall_wf", "aero/wf/stalled"),
    ):
        (function,) = tree.xpath(f"//axis/function[@name='aero/coefficient/{term}']")
        (ifthen,) = function.findall("ifthen")
        assert ifthen[0].tag == "property" and ifthen[0].text.strip() == gate, term


ICING = REPO / "systems" / "c208b-icing.xml"
GATED = {"Wing-fuselage icing": "icing/wing/due", "Horizontal tail icing": "icing/tail/due"}
GATED["Wing halves icing"] = "icing/halves/due"
# What a skipped channel leaves at its last value (docs/benchmarks.md says so): the
# ramp's and the boots' intermediates, and the gates' own flags.
SKIPPED_INTERMEDIATES = (
    "accretion-fraction",
    "boots-active",
    "time-since-boot-sec",
    "severity-at-boot",
    "severity-with-boots",
    "severity-no-boots",
    "clean-done",
    "due",
    "gates-dropped",
)
# Set after the Table 3 trim, at steps that are not 10 Hz frames (JSBSim's 120 Hz, the
# channels' 12 steps): ice that arrives, ramps, goes asymmetric, leaves; the fin; boots.
EVENTS = {
    305: {"icing/wing/severity-final": 0.7},
    500: {"icing/tail/severity-final": 1.0, "icing/tail/transient-time-sec": 3.0, "icing/tail/onset-time-sec": 4.2},
    700: {"icing/wing/asymmetric": 1.0, "icing/left-wing/severity-final": 1.0},
    800: {"icing/wing/asymmetric": 0.0},
    901: {"icing/wing/severity-final": 0.0},
    1003: {"icing/tail/severity-final": 0.0},
    1100: {"icing/vertical-tail/severity-final": 0.5},
    1307: {"icing/vertical-tail/severity-final": 0.0},
    1500: {"icing/wing/severity-final": 1.0, "icing/wing/boot-time-sec": 14.0, "icing/wing/boot-period-sec": 2.0},
    # The pilots: a doublet with a power lever input (t = 17 s is step 2040), the climb
    # pilot, the force pilot; then, every pilot off, a replay angle at every step of 2240-2279.
    1801: {"pilot/input/shape": 3, "pilot/input/amplitude-deg": 2.0, "pilot/input/start-time-sec": 15.2},
    1802: {"pilot/input/power-amplitude-norm": -0.1, "pilot/input/duration-sec": 1.5},
    2101: {"pilot/input/shape": 0, "pilot/climb/engage": 1},
    2201: {"pilot/climb/engage": 0, "pilot/force/engage": 1},
    2231: {"pilot/force/engage": 0},
}
REPLAY_STEPS = range(2240, 2280)
STEPS = 2300


def _ungated_root(directory: Path) -> Path:
    """A copy of the JSBSim root with the gates taken out: the icing system's gated
    channels back at execrate 12 with no execute, so that they run at every 10 Hz frame,
    and the pilot's output channel with no execute, at every step."""
    for sub in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO / sub, directory / sub)
    path = directory / "systems" / "c208b-icing.xml"
    tree = etree.parse(str(path))
    for name in GATED:
        (channel,) = tree.xpath(f"//channel[@name='{name}']")
        channel.set("execrate", "12")
        del channel.attrib["execute"]
    tree.write(str(path))
    path = directory / "systems" / "c208b-pilot.xml"
    tree = etree.parse(str(path))
    (channel,) = tree.xpath("//channel[@name='Pilot elevator']")
    del channel.attrib["execute"]
    tree.write(str(path))
    return directory


def _flown(root: Path) -> tuple[list[str], np.ndarray]:
    model = C208B(root)
    trim(model, conditions.condition("table3"))
    names = sorted({line.split(" ")[0] for line in model.fdm.get_property_catalog()})
    # JSBSim leaves the gear's side-friction coefficients unset off the ground (two runs
    # of one model differ there).
    names = [n for n in names if "side_friction" not in n and n.rsplit("/", 1)[-1] not in SKIPPED_INTERMEDIATES]
    rows = []
    for step in range(STEPS):
        for name, value in EVENTS.get(step, {}).items():
            model.set(name, value)
        if step in REPLAY_STEPS or step == REPLAY_STEPS.stop:
            model.set("pilot/replay/elevator-deg", 0.0 if step == REPLAY_STEPS.stop else math.sin(step / 7.0) - 0.5)
        model.run()
        rows.append([model.fdm[n] for n in names])
    return names, np.array(rows)


def test_the_icing_gates_are_structured_for_the_step_cost():
    tree = etree.parse(str(ICING))
    channels = tree.xpath("//channel")
    assert channels[0].get("name") == "Icing gates" and channels[0].get("execrate") == "12"
    assert channels[-1].get("name") == "Icing gates dropped" and channels[-1].get("execrate") == "12"
    dropped = {o.text.strip() for o in channels[-1].iter("output")}
    for name, flag in GATED.items():
        (channel,) = tree.xpath(f"//channel[@name='{name}']")
        assert (channel.get("execrate"), channel.get("execute")) == ("1", flag), name
        assert flag in dropped, name


def test_the_pilot_gate_is_structured_for_the_step_cost():
    tree = etree.parse(str(REPO / "systems" / "c208b-pilot.xml"))
    (channel,) = tree.xpath("//channel[@name='Pilot elevator']")
    assert channel.get("execute") == "pilot/outputs-due"
    (gate,) = tree.xpath("//channel[@name='Pilot elevator gate']/switch")
    assert gate.get("name") == "pilot/outputs-due"


def test_a_clean_airplane_skips_the_gated_channels():
    # The boots' timing is a function of the time while the channel runs: with the
    # final severity 0 it stays where the trim left it (main's code, running the channel
    # at 10 Hz, makes it follow the time and fails here).
    model = C208B()
    model.set("icing/wing/boot-time-sec", 0.0)
    trim(model, conditions.condition("table3"))
    before = model.get("icing/wing/time-since-boot-sec")
    for _ in range(48):
        model.run()
    assert model.get("icing/wing/time-since-boot-sec") == before
    assert model.get("icing/wing/severity") == 0.0 and model.get("icing/wing/k-CZalpha") == 1.0


def test_the_gated_flight_is_the_ungated_one_bit_for_bit(tmp_path):
    names, gated = _flown(REPO)
    reference_names, reference = _flown(_ungated_root(tmp_path))
    assert names == reference_names
    # Bit for bit: the doubles' 64-bit patterns (so that 0 and -0 differ too).
    bits, reference_bits = gated.view(np.int64), reference.view(np.int64)
    differ = [n for j, n in enumerate(names) if not np.array_equal(bits[:, j], reference_bits[:, j])]
    assert differ == []
    # The sequence reached what it is meant to test: the tail's ramp, the asymmetric
    # wing and the fin's ice all changed their factors.
    for factor in ("icing/tail/k-CZalpha", "aero/half-wings/severity-difference", "icing/lateral/k-Cndr"):
        assert len(set(gated[:, names.index(factor)])) > 1, factor
    # And the pilots moved the elevator and the power lever.
    for output in ("pilot/elevator-offset-deg", "fcs/throttle-offset-norm", "pilot/climb/elevator-deg"):
        assert len(set(gated[:, names.index(output)])) > 2, output
    assert gated[-1, names.index("pilot/elevator-offset-deg")] == 0.0


@pytest.mark.slow
def test_the_ramp_script_csv_is_the_ungated_ones_byte_for_byte(tmp_path):
    # scripts/c208b-icing-encounter.xml: ice arriving in flight on a ramp.
    script = "scripts/c208b-icing-encounter.xml"
    (tmp_path / "gated").mkdir()
    (tmp_path / "ungated").mkdir()
    root = _ungated_root(tmp_path / "root")
    gated = run_script(tmp_path / "gated", script)
    ungated = run_script(tmp_path / "ungated", script, root=root)
    assert gated["wing_severity"].max() > 0.0
    name = "c208b-icing-encounter.csv"
    assert (tmp_path / "gated" / name).read_bytes() == (tmp_path / "ungated" / name).read_bytes()
    assert gated.shape == ungated.shape
