"""The model's envelope: its limits against the XML, and the monitor's statuses."""

from __future__ import annotations

import math
import pathlib
import xml.etree.ElementTree as ElementTree

import pytest

from pyicing.core.errors import EnvelopeError
from pyicing.flight.icing import Icing
from pyicing.flight.inputs import SHAPES
from pyicing.flight.trim import trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.envelope import LIMITS, STATUSES, EnvelopeMonitor, worse
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions

XML = pathlib.Path(__file__).resolve().parent.parent / "aircraft" / "c208b" / "c208b.xml"

# A sample well inside every limit: the Table 3 climb's values, rounded.
CALM = {
    "simulation/sim-time-sec": 1.0,
    "aero/alpha-deg": 4.6,
    "aero/beta-deg": 0.0,
    "aero/ht/alpha-total-rad": 0.013,
    "aero/wf/stall-margin-deg": 8.9,
    "aero/ht/stall-margin-deg": 15.3,
    "accelerations/Nz": 0.99,
    "velocities/vc-kts": 113.0,
    "velocities/vt-fps": 230.0,
    "velocities/p-rad_sec": 0.0,
    "velocities/q-rad_sec": 0.0,
    "velocities/r-rad_sec": 0.0,
    "position/h-sl-ft": 15000.0,
    "position/h-agl-ft": 15000.0,
    "gear/wow": 0.0,
    "powerplant/beta/blade-norm": 0.0,
}


class _Node:
    def __init__(self, values: dict, name: str):
        self.values, self.name = values, name

    def get_double_value(self) -> float:
        return self.values[self.name]


class _FakeFDM:
    """Just the property-manager surface the monitor reads, with values a test sets."""

    def __init__(self, **overrides):
        self.values = dict(CALM)
        self.values.update(overrides)

    def get_property_manager(self):
        return self

    def hasNode(self, name: str) -> bool:
        return name in self.values

    def get_node(self, name: str) -> _Node:
        return _Node(self.values, name)


def test_limits_match_the_xml():
    root = ElementTree.parse(XML).getroot()
    contacts = root.findall("./ground_reactions/contact/location")
    # Every wheel's contact point is gear_height below the reference line the CG lies on.
    assert {float(c.find("z").text) for c in contacts} == {-LIMITS.gear_height_ft * 12.0}
    assert float(root.find("./mass_balance/location[@name='CG']/z").text) == 0.0
    clean_stall = {p.text.strip(): float(p.get("value")) for p in root.iter("property") if p.get("value")}
    # The limits lie beyond each clean stall angle: a stall is inside the data (status stalled).
    assert LIMITS.alpha_max_deg > clean_stall["aero/wf/alpha-stall-clean-deg"]
    assert LIMITS.tail_alpha_max_deg > clean_stall["aero/ht/alpha-stall-clean-deg"]


def test_limits_are_frozen():
    with pytest.raises(AttributeError):
        LIMITS.alpha_max_deg = 40.0  # type: ignore[misc]


def test_worse_ranks_statuses():
    assert [worse("ok", s) for s in STATUSES] == list(STATUSES)
    assert worse("diverged", "stalled") == "diverged"
    with pytest.raises(ValueError, match="status must be one of"):
        worse("ok", "fine")


def test_missing_nodes_are_named():
    fdm = _FakeFDM()
    del fdm.values["gear/wow"]
    with pytest.raises(ValueError, match="gear/wow"):
        EnvelopeMonitor(fdm)


@pytest.mark.parametrize(
    ("overrides", "status", "words"),
    [
        ({}, "ok", ""),
        ({"aero/wf/stall-margin-deg": -0.5}, "stalled", "wing stall margin -0.50 deg below zero at t = 1.0 s"),
        ({"aero/ht/stall-margin-deg": -1.0}, "stalled", "tail stall margin"),
        ({"aero/alpha-deg": 37.7}, "departed", "alpha 37.7 deg above the data's 30 deg at t = 1.0 s"),
        ({"aero/alpha-deg": -13.0}, "departed", "below the data's -12 deg"),
        ({"aero/ht/alpha-total-rad": -0.6}, "departed", "tail angle of attack 34.4 deg"),
        ({"aero/beta-deg": 16.0}, "departed", "sideslip 16.0 deg"),
        ({"accelerations/Nz": 4.0}, "departed", "load factor 4.00 g above the 3.8 g limit"),
        ({"accelerations/Nz": -1.6}, "departed", "below the -1.52 g limit"),
        ({"velocities/vc-kts": 180.0}, "departed", "above Vmo 175 kt"),
        ({"gear/wow": 1.0}, "departed", "on the ground"),
        ({"position/h-agl-ft": 3.0}, "departed", "on the ground (height 3.0 ft"),
        ({"powerplant/beta/blade-norm": 0.3}, "departed", "propeller blades in BETA or reverse in flight"),
        ({"aero/alpha-deg": math.nan}, "diverged", "aero/alpha-deg is nan"),
        ({"velocities/vt-fps": math.inf}, "diverged", "velocities/vt-fps is inf"),
        ({"velocities/q-rad_sec": 50.0}, "diverged", "body rate 50.0 rad/s"),
        ({"position/h-sl-ft": 2e5}, "diverged", "altitude 200000 ft"),
    ],
)
def test_one_sample_is_classified(overrides, status, words):
    monitor = EnvelopeMonitor(_FakeFDM(**overrides))
    inside = monitor.update()
    assert monitor.status == status
    assert words in monitor.message
    assert inside == (status in ("ok", "stalled"))
    assert math.isnan(monitor.first_exit_time_sec) == inside


def test_worst_status_wins_and_the_first_reason_is_kept():
    fdm = _FakeFDM()
    monitor = EnvelopeMonitor(fdm)
    timeline = [
        (0.0, {}),
        (1.0, {"aero/wf/stall-margin-deg": -1.0}),
        (2.0, {"aero/alpha-deg": 31.0, "aero/wf/stall-margin-deg": -20.0}),
        (3.0, {"aero/alpha-deg": 35.0}),
        (4.0, {"aero/alpha-deg": 5.0}),  # back within the limits: the run stays departed
    ]
    inside = []
    for t, values in timeline:
        fdm.values.update(CALM, **values)
        fdm.values["simulation/sim-time-sec"] = t
        inside.append(monitor.update())
    # A departure stays departed: the sample at 4 s lies within every limit, but the
    # state it holds was reached through data that are not the model's.
    assert inside == [True, True, False, False, False]
    assert not monitor.inside
    assert monitor.status == "departed"
    assert monitor.message == "alpha 31.0 deg above the data's 30 deg at t = 2.0 s"
    assert monitor.first_exit_time_sec == 2.0
    assert monitor.first_stall_time_sec == 1.0
    assert monitor.worst["peak_alpha_deg"] == 35.0
    assert monitor.worst["min_wing_stall_margin_deg"] == -20.0
    assert monitor.summary()["status"] == "departed"
    with pytest.raises(EnvelopeError) as info:
        monitor.check()
    assert info.value.status == "departed" and info.value.time_sec == 2.0
    monitor.fail("trim failed")
    assert monitor.status == "failed" and monitor.message == "trim failed"


def _timeline(monitor: EnvelopeMonitor, fdm: _FakeFDM, samples) -> list[bool]:
    out = []
    for t, values in enumerate(samples):
        fdm.values.update(CALM, **values)
        fdm.values["simulation/sim-time-sec"] = float(t)
        out.append(monitor.update())
    return out


def test_a_stall_inside_the_data_does_not_latch():
    # A stall margin below zero is inside the data (the post-stall break is modeled): the
    # run is still the model's while stalled and after it recovers.
    fdm = _FakeFDM()
    monitor = EnvelopeMonitor(fdm)
    stall = {"aero/wf/stall-margin-deg": -2.0, "aero/alpha-deg": 20.0}
    assert _timeline(monitor, fdm, [{}, stall, stall, {}]) == [True, True, True, True]
    assert monitor.inside and monitor.status == "stalled" and monitor.first_stall_time_sec == 1.0
    assert math.isnan(monitor.first_exit_time_sec)


def test_after_a_departure_a_stall_is_not_reported_but_divergence_is():
    fdm = _FakeFDM()
    monitor = EnvelopeMonitor(fdm)
    samples = [{}, {"aero/alpha-deg": 31.0}, {"aero/wf/stall-margin-deg": -2.0}, {"velocities/q-rad_sec": 50.0}]
    assert _timeline(monitor, fdm, samples) == [True, False, False, False]
    # The stall at t = 2 s came after the data were left: it says nothing about the model.
    assert math.isnan(monitor.first_stall_time_sec) and "stalled" not in monitor.first
    # Divergence is still worse than departure, and the first exit stays the departure's.
    assert monitor.status == "diverged" and monitor.first_exit_time_sec == 1.0


def test_the_worst_values_are_the_extremes_of_the_finite_samples():
    # Independent computation: Python's max and min over each signal's finite samples, which
    # keep the first of equal values (so -0.0 before 0.0 stays -0.0; repr tells them apart).
    # The samples hold a NaN first (no worst yet), the tie of -0.0 and 0.0 as the alpha's
    # peak, an infinity (left out of the worst values; the run is diverged) and a later extreme.
    fdm = _FakeFDM()
    monitor = EnvelopeMonitor(fdm)
    alphas = [math.nan, -0.0, 0.0, -7.5, -2.0, math.inf, -3.25]
    margins = [8.0, 0.0, -0.0, math.nan, 3.0, -1.5, -1.5]
    vcs = [113.0, 120.5, 120.5, 90.0, math.nan, 140.25, 100.0]
    for t, (alpha, margin, vc) in enumerate(zip(alphas, margins, vcs, strict=True)):
        fdm.values.update(CALM)
        fdm.values.update(
            {
                "simulation/sim-time-sec": float(t),
                "aero/alpha-deg": alpha,
                "aero/wf/stall-margin-deg": margin,
                "velocities/vc-kts": vc,
            }
        )
        monitor.update()

    def finite(values):
        return [v for v in values if math.isfinite(v)]

    w = monitor.worst
    assert repr(w["peak_alpha_deg"]) == repr(max(finite(alphas))) == "-0.0"
    assert w["min_alpha_deg"] == min(finite(alphas))
    assert w["min_wing_stall_margin_deg"] == min(finite(margins))
    assert w["max_calibrated_airspeed_kts"] == max(finite(vcs))
    assert monitor.status == "diverged" and monitor.message == "aero/alpha-deg is nan at t = 0.0 s"


def test_a_sentence_is_formatted_only_for_a_sample_that_is_reported(monkeypatch):
    # The monitor runs about 1,000 times per 100 s risk run: inside the limits it formats no
    # message; a stall formats its sentence once (only the first is kept), a departure once.
    import pyicing.jsbsim.envelope as envelope

    calls = []
    real = envelope._at
    monkeypatch.setattr(envelope, "_at", lambda t: calls.append(t) or real(t))
    fdm = _FakeFDM()
    monitor = EnvelopeMonitor(fdm)
    stall = {"aero/wf/stall-margin-deg": -2.0}
    samples = [{}] * 50 + [stall] * 20 + [{}] * 10 + [{"aero/alpha-deg": 31.0}] + [{}] * 10
    _timeline(monitor, fdm, samples)
    assert calls == [50.0, 80.0]
    assert monitor.first["stalled"] == "wing stall margin -2.00 deg below zero at t = 50.0 s"
    assert monitor.message == "alpha 31.0 deg above the data's 30 deg at t = 80.0 s"


def test_a_stall_inside_the_data_passes_check():
    monitor = EnvelopeMonitor(_FakeFDM(**{"aero/wf/stall-margin-deg": -1.0}))
    monitor.update()
    monitor.check()  # stalled is inside the data: a strict run accepts it
    assert monitor.status == "stalled"


def _fly(setup, run_sec: float, severity: float = 0.0) -> EnvelopeMonitor:
    model = C208B()
    Icing(wing=severity, tail=severity).apply(model)
    trim(model, conditions.condition("table3"))
    setup(model)
    monitor = EnvelopeMonitor(model.fdm)
    monitor.update()
    for _ in range(round(run_sec / model.fdm.get_delta_t())):
        model.run()
        monitor.update()
    return monitor


def _climb_pilot(model):
    model.set(P.CLIMB_PILOT_ENGAGE, 1.0)
    model.set(P.CLIMB_PILOT_TARGET, conditions.condition("table3").airspeed_kts)


@pytest.mark.parametrize("severity", [0.0, 1.0])
def test_the_paper_climb_stays_ok(severity):
    # The Table 3 climb, clean and fully iced, is the paper's own flight: it must be inside.
    monitor = _fly(_climb_pilot, 5.0, severity)
    assert monitor.status == "ok", monitor.message
    assert monitor.worst["min_wing_stall_margin_deg"] > 0.0


def _full_up(model):
    model.set(P.ELEVATOR_CMD, -1.0)


def _huge_push(model):
    # The summer clips the command to the stop (+20 deg down), so this is a full push.
    model.fdm[str(P.ELEVATOR_CMD)] = 1e6


def _overshoot_30(model):
    model.set(P.INPUT_SHAPE, float(SHAPES["singlet"]))
    model.set(P.INPUT_AMPLITUDE, -30.0)
    model.set(P.INPUT_START, 0.0)
    model.set(P.INPUT_DURATION, 2.0)


@pytest.mark.parametrize(
    ("setup", "severity", "words"),
    [
        (_full_up, 0.0, "above the data's 30 deg"),
        (_huge_push, 0.0, "below the data's -12 deg"),
        (_overshoot_30, 1.0, "above the data's 30 deg"),
    ],
)
def test_runs_that_leave_the_data_are_not_ok(setup, severity, words):
    # Each reached alpha of 37-175 deg on the old main with status "ok"; 5 s is enough to
    # leave the data (about 0.7 s after the input on this model).
    monitor = _fly(setup, 5.0, severity)
    assert monitor.status == "departed", monitor.message
    assert words in monitor.message
    assert 0.0 < monitor.first_exit_time_sec < 5.0
