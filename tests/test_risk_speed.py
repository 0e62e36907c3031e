"""The risk run's cost cuts keep every result bit for bit (docs/benchmarks.md, "The risk run
bit for bit, cheaper"): the model envelope's status from recorded samples against the
monitor that updates at each of them, the risk flight's status against that monitor flown
in the same run, and the trim's early-stopping dt = 0 passes against all of them."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pyicing.risk.flight as flight_module
from pyicing.flight.icing import Icing
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.envelope import LIMITS, SAMPLE_NODES, EnvelopeMonitor, status_of
from pyicing.jsbsim.model import C208B
from pyicing.jsbsim.recording import Recorder, fly_steps
from pyicing.risk.campaign import Campaign
from pyicing.risk.flight import MONITOR_RATE_HZ, RiskFlight

# A sample well inside every limit (the Table 3 climb's values, rounded), by monitor key.
CALM = {
    "time": 0.0,
    "alpha": 4.6,
    "beta": 0.0,
    "tail_alpha": 0.013,
    "wing_margin": 8.9,
    "tail_margin": 15.3,
    "nz": 0.99,
    "vc": 113.0,
    "vt": 230.0,
    "p": 0.0,
    "q": 0.0,
    "r": 0.0,
    "h_sl": 15000.0,
    "h_agl": 15000.0,
    "wow": 0.0,
    "beta_blade": 0.0,
}
# Values on, just inside and just beyond each limit of LIMITS (a comparison's edge is where a
# vectorized rewrite would differ from the monitor's), and the numbers that are not finite.
_EDGES = {
    "alpha": [30.0, math.nextafter(30.0, 99.0), -12.0, math.nextafter(-12.0, -99.0), 20.0],
    "tail_alpha": [math.radians(30.0), math.nextafter(math.radians(30.0), 9.0), -math.radians(30.0), -0.6],
    "beta": [15.0, -15.0, math.nextafter(15.0, 99.0), -16.0],
    "nz": [3.8, math.nextafter(3.8, 9.0), -1.52, math.nextafter(-1.52, -9.0)],
    "vc": [175.0, math.nextafter(175.0, 999.0)],
    "wow": [0.5, math.nextafter(0.5, 1.0), 1.0],
    "h_agl": [LIMITS.gear_height_ft, math.nextafter(LIMITS.gear_height_ft, 0.0)],
    "beta_blade": [0.0, -0.0, 5e-324, -0.3],
    "wing_margin": [0.0, -0.0, -5e-324, -2.0],
    "tail_margin": [0.0, -5e-324, -1.0],
    "vt": [1000.0, math.nextafter(1000.0, 2000.0)],
    "q": [10.0, -10.0, math.nextafter(10.0, 99.0)],
    "p": [math.nextafter(-10.0, -99.0)],
    "h_sl": [-2000.0, 100000.0, math.nextafter(100000.0, 1e6), -2001.0],
}
_NOT_FINITE = [math.nan, math.inf, -math.inf]


class _Node:
    def __init__(self, values: dict, name: str):
        self.values, self.name = values, name

    def get_double_value(self) -> float:
        return self.values[self.name]


class _FakeFDM:
    """The property-manager surface the monitor reads, with values the test sets."""

    def __init__(self):
        self.values = {}

    def get_property_manager(self):
        return self

    def hasNode(self, name: str) -> bool:
        return name in SAMPLE_NODES.values()

    def get_node(self, name: str) -> _Node:
        return _Node(self.values, name)


def _random_sample(rng: np.random.Generator) -> dict:
    sample = dict(CALM)
    for _ in range(rng.integers(0, 3)):  # none, one or two values moved to an edge
        key = list(_EDGES)[rng.integers(len(_EDGES))]
        sample[key] = _EDGES[key][rng.integers(len(_EDGES[key]))]
    if rng.random() < 0.03:
        sample[list(CALM)[rng.integers(len(CALM))]] = _NOT_FINITE[rng.integers(3)]
    return sample


def test_the_status_of_recorded_samples_is_the_monitors():
    # Independent computation: the monitor's own update at each sample in turn (the
    # definition, one sample at a time) against status_of on the same samples at once, on
    # 3,000 timelines of 1 to 12 samples whose values sit on, just inside or just beyond
    # the limits (math.nextafter: one ulp), or are not finite. Exactly equal: the same
    # comparisons on the same doubles.
    rng = np.random.default_rng(25)
    seen = set()
    for _ in range(3000):
        fdm = _FakeFDM()
        monitor = EnvelopeMonitor(fdm)
        timeline = [_random_sample(rng) for _ in range(rng.integers(1, 13))]
        for t, sample in enumerate(timeline):
            fdm.values.update({SAMPLE_NODES[key]: value for key, value in sample.items()})
            fdm.values[SAMPLE_NODES["time"]] = float(t)
            monitor.update()
        columns = {key: np.array([sample[key] for sample in timeline]) for key in SAMPLE_NODES if key != "time"}
        columns["time"] = np.arange(len(timeline), dtype=float)
        assert status_of(columns) == monitor.status, timeline
        seen.add(monitor.status)
    assert seen == {"ok", "stalled", "departed", "diverged"}  # every status was exercised


def test_status_of_refuses_missing_or_ragged_samples():
    columns = {key: np.array([value]) for key, value in CALM.items()}
    assert status_of(columns) == "ok"
    with pytest.raises(ValueError, match="needs the samples of wow"):
        status_of({key: value for key, value in columns.items() if key != "wow"})
    with pytest.raises(ValueError, match="one non-zero length"):
        status_of({**columns, "wow": np.array([0.0, 0.0])})
    with pytest.raises(ValueError, match="one non-zero length"):
        status_of({key: np.array([]) for key in CALM})


def test_the_risk_flights_model_envelope_is_the_monitor_updated_in_the_flight(monkeypatch):
    # The risk flight used to update an EnvelopeMonitor at MONITOR_RATE_HZ inside its flight
    # (a recorder every 4 of the pilot's samples, and the final state); it now records the
    # samples and classifies them after. Here both are done in one flight (the monitor's
    # recorder added to the flight's, reading the same states) on campaign seed 1's climb
    # runs whose status on main's code was ok, departed, diverged and stalled (runs 0, 48,
    # 241 and 408 of the 10,000-run table): the statuses must be equal, and all four seen.
    monitors = []

    def with_monitor(fdm, recorders, **kwargs):
        monitor = EnvelopeMonitor(fdm)
        monitors.append(monitor)
        every = round(20 / MONITOR_RATE_HZ)
        watch = Recorder({"inside": lambda _fdm: monitor.update()}, every=every)
        return fly_steps(fdm, [*recorders, watch], **kwargs)

    monkeypatch.setattr(flight_module, "fly_steps", with_monitor)
    flight = RiskFlight()
    campaign = Campaign(runs=409, seed=1)
    statuses = []
    for run in (0, 48, 241, 408):
        row = flight.run(campaign.samples(run, run + 1)[0])
        assert row["model_envelope"] == monitors[-1].status, run
        statuses.append(row["model_envelope"])
    assert statuses == ["ok", "departed", "diverged", "stalled"]


class _CountingFDM:
    """A model's executive that counts its steps, delegating everything else."""

    def __init__(self, fdm):
        self._fdm, self.runs = fdm, 0

    def run(self):
        self.runs += 1
        return self._fdm.run()

    def __getattr__(self, name):
        return getattr(self._fdm, name)


def test_the_early_stopping_passes_give_every_passs_outputs_bit_for_bit():
    # Independent computation: C208B.evaluate_states makes all eight dt = 0 passes; the
    # state evaluator stops once a pass repeats the one before. On iced states about the
    # climb's trim (alpha, elevator, power, speed and flight path varied) both must give
    # the same outputs exactly, and the evaluator must have stopped early on some of them
    # (else this test would not test the stop).
    inputs = [P.ELEVATOR_CMD, P.THROTTLE_CMD, P.IC_ALTITUDE, P.IC_TRUE_AIRSPEED, P.IC_GAMMA, P.IC_ALPHA]
    outputs = [P.U_BODY, P.W_BODY, P.UDOT, P.WDOT, P.QDOT]
    rng = np.random.default_rng(7)
    states = np.column_stack(
        [
            rng.uniform(-0.2, 0.2, 12),
            rng.uniform(0.4, 1.0, 12),
            np.full(12, 15000.0),
            rng.uniform(200.0, 250.0, 12),
            rng.uniform(-0.05, 0.1, 12),
            rng.uniform(0.0, 0.15, 12),
        ]
    )
    models = []
    for _ in range(2):
        model = C208B(dt_s=1.0 / 60.0)
        Icing(wing=0.6, tail=0.8).apply(model)
        model.set_loading(7500.0, 0.25)
        models.append(model)
    reference = models[0].evaluate_states({name: states[:, k] for k, name in enumerate(inputs)}, outputs)
    counting = _CountingFDM(models[1].fdm)
    models[1].fdm = counting
    evaluate = models[1].state_evaluator(inputs, outputs)
    passes = []
    for k, state in enumerate(states):
        before = counting.runs
        assert evaluate(state) == tuple(reference[k]), k
        passes.append(counting.runs - before)
    assert max(passes) <= 8 and min(passes) < 8, passes


def test_fly_steps_samples_in_place_what_sample_records_and_calls_a_subclasss_own_sample():
    # fly_steps appends a plain Recorder's rows itself (no call per sample); the rows must be
    # those Recorder.sample makes (the same reads in the same order), and a subclass that
    # samples its own way must still be called. Independent computation: the same frames
    # flown on a second model with Recorder.sample called by hand before each step.
    columns = {"t": P.SIM_TIME, "alpha": "aero/alpha-deg", "q": "velocities/q-rad_sec"}

    class Counting(Recorder):
        calls = 0

        def sample(self) -> None:
            Counting.calls += 1
            super().sample()

    models = [C208B(dt_s=1.0 / 60.0) for _ in range(2)]
    for model in models:
        model.set(P.IC_ALTITUDE, 15000.0)
        model.set(P.IC_TRUE_AIRSPEED, 220.0)
        model.set(P.ELEVATOR_CMD, 0.1)
        model.fdm.run_ic()
    plain, counting = Recorder(columns), Counting(columns, every=2)
    fly_steps(models[0].fdm, [plain, counting], steps=9, frames_per_step=3)
    by_hand = Recorder(columns)
    by_hand.start(models[1].fdm)
    for _ in range(9):
        by_hand.sample()
        for _ in range(3):
            models[1].run()
    by_hand.sample()
    assert plain.rows == by_hand.rows
    assert counting.rows == by_hand.rows[0:9:2] + by_hand.rows[-1:]
    assert Counting.calls == 6  # steps 0, 2, 4, 6, 8 and the final state
