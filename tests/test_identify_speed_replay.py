"""A cheaper identification flight (issue 22, decision 3), bit for bit: the elevator table's
replay interpolated once for the times a run asks (``flight.replay_each_step``) and the specific
forces read through bound nodes (``flight._SpecificForce``). The reference is the computation
each replaces, flown in the same test: ``ElevatorTable.each_step`` (``numpy.interp`` per step)
and ``fdm[name]`` look-ups; the sensed frame must be equal to the last bit (array_equal: the
same doubles written and read, so any difference is a change of the flight, not rounding).
"""

from __future__ import annotations

import numpy as np
import pytest

from pyicing.flight.inputs import ElevatorTable
from pyicing.flight.trim import TrimRequest
from pyicing.identify import flight as flight_module
from pyicing.identify.output_error import trimmed
from pyicing.identify.turbulence import Turbulence


def _condition():
    return TrimRequest(altitude_ft=8000.0, airspeed_kts=140.0, weight_lbs=8000.0, cg_fraction=0.25, gamma_deg=0.0)


def _reference_force(force, _sign):
    # The columns as they were written before: nx = fbx / W, nz = -fbz / W (the sign not taken
    # from the class under test).
    if force == flight_module.FORCE_X:
        return lambda fdm: fdm[flight_module.FORCE_X] / fdm[flight_module.WEIGHT]
    return lambda fdm: -fdm[flight_module.FORCE_Z] / fdm[flight_module.WEIGHT]


@pytest.mark.parametrize("turbulence", ["none", "moderate"])
def test_the_flight_equals_the_per_step_replay_and_look_ups_bit_for_bit(turbulence, monkeypatch):
    start, icing = trimmed(_condition(), (0.3, 0.5))
    # A doublet with ramps between table rows (times not on the 1/120 s grid: interpolated).
    elevator = ElevatorTable((0.0, 1.0, 1.013, 2.0, 2.021, 3.0, 3.017, 6.0), (0, 0, 2.0, 2.0, -2.0, -2.0, 0, 0))
    properties = Turbulence(turbulence, seed=11).properties()
    fast = flight_module.fly(start, elevator, 6.0, icing, rate_hz=120.0, properties=properties)
    monkeypatch.setattr(flight_module, "replay_each_step", lambda table, _duration: table.each_step())
    monkeypatch.setattr(flight_module, "_SpecificForce", _reference_force)
    reference = flight_module.fly(start, elevator, 6.0, icing, rate_hz=120.0, properties=properties)
    assert list(fast.columns) == list(reference.columns)
    assert np.array_equal(fast.to_numpy(), reference.to_numpy()), np.abs(fast.to_numpy() - reference.to_numpy()).max()
    assert np.array_equal(fast.index.to_numpy(), reference.index.to_numpy())
    assert fast["elevator_deg"].std() > 0.5  # the doublet was flown (the test compares a maneuver)


def test_the_replay_precomputes_every_time_a_run_asks_and_falls_back_off_the_clock():
    # JSBSim's clock adds its step before each frame: the times asked are k/120 s sums. Off
    # that clock (a time the table did not precompute) the value is numpy.interp's own.
    elevator = ElevatorTable((0.0, 0.5, 0.51, 1.0), (0.0, 0.0, 1.5, 1.5))
    replay = flight_module.replay_each_step(elevator, 1.0)
    written = {}

    class Fake:
        def __init__(self, t):
            self.t = t

        def get_sim_time(self):
            return self.t

        def get_delta_t(self):
            return flight_module.DT_S

        def get_property_manager(self):  # the replay writes through the node, as fdm[name] = value does
            class Node:
                def __init__(self, name):
                    self.name = name

                def set_double_value(self, value):
                    written[self.name] = value

            class Manager:
                def get_node(self, name):
                    return Node(name)

            return Manager()

    clock, on_clock = 0.0, []
    for _ in range(120):
        on_clock.append(clock + flight_module.DT_S)
        clock += flight_module.DT_S
    assert all(t in replay.precomputed for t in on_clock)  # a run's times: no per-step numpy.interp
    name = flight_module.P.REPLAY_ELEVATOR.name
    for t in (0.0, 0.5, 0.5031, 0.777):
        replay(Fake(t))
        expected = float(np.interp(t + flight_module.DT_S, elevator.time_sec, elevator.pilot_elevator_deg))
        assert written[name] == expected
