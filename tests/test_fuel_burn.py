"""Fuel burn (systems/c208b-loading.xml): the powerplant's fuel flow drawn from the tanks in
free flight, the weight held when switched off (the paper's cases), nothing burned by a trim."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import REPO, committed_trim
from lxml import etree

from pyicing.flight.linearize import linearize
from pyicing.flight.trim import trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions
from pyicing.paper.cases import CASES

DT_SEC = 1.0 / 120.0  # the model's time step (pyicing.jsbsim.model)


def _fly(model: C208B, seconds: float) -> dict[str, np.ndarray]:
    """Fly from the model's current state; the fuel flow, tanks, weight and payload at every step."""
    keys = ("powerplant/fuel-flow-pps", *[p.name for p in P.TANK_CONTENTS], P.WEIGHT.name, P.FUEL_USED.name)
    rows = []
    model.fdm.run_ic()
    for _ in range(round(seconds / DT_SEC)):
        flow = model.get("powerplant/fuel-flow-pps")  # the flow the coming step burns
        model.run()
        rows.append([flow, *[model.get(k) for k in keys[1:]], model.get("inertia/pointmass-weight-lbs[0]")])
    columns = np.array(rows).T
    return dict(zip((*keys, "payload"), columns, strict=True))


@pytest.fixture(scope="module")
def table3_flight():
    model = C208B()
    trim(model, conditions.condition("table3"))
    start = {p.name: model.get(p.name) for p in P.TANK_CONTENTS}
    weight = model.get(P.WEIGHT)
    payload = model.get("inertia/pointmass-weight-lbs[0]")
    return model, start, weight, payload, _fly(model, 30.0)


def test_the_fuel_burned_is_the_integral_of_the_fuel_flow(table3_flight):
    """Independent of the XML's bookkeeping: the flow recorded at every step, integrated in
    Python, is what left the tanks. The XML burns at 10 Hz (the flow of every 12th step held
    for 12 steps); the flow changes by under 1e-4 of itself in 0.1 s of this flight, so the
    two integrals agree to 1e-4 (and the bookkeeping itself to round-off)."""
    _, start, _, _, run = table3_flight
    burned = float(np.sum(run["powerplant/fuel-flow-pps"]) * DT_SEC)
    left, right = (run[p.name][-1] for p in P.TANK_CONTENTS)
    from_tanks = sum(start.values()) - left - right
    assert from_tanks == pytest.approx(burned, rel=1e-4)
    assert run[P.FUEL_USED.name][-1] == pytest.approx(from_tanks, rel=1e-12)
    # about 340 lb/h at the Table 3 climb power (PSFC 0.64 lb/shp/h): a few lb in 30 s
    assert 1.0 < burned < 5.0
    # both tanks drain alike (loaded alike)
    assert left == pytest.approx(right, rel=1e-12)


def test_the_weight_falls_by_the_fuel_burned_and_the_payload_stays(table3_flight):
    _, _, weight, payload, run = table3_flight
    assert run[P.WEIGHT.name][-1] == pytest.approx(weight - run[P.FUEL_USED.name][-1], abs=1e-6)
    steps = np.diff(run[P.WEIGHT.name])
    assert np.all(steps <= 0.0) and np.count_nonzero(steps) == pytest.approx(len(steps) / 12, abs=1)  # 10 Hz
    # the loaded payload, not refilled by the loading (to the round-off of its bookkeeping)
    assert np.allclose(run["payload"], payload, rtol=0.0, atol=1e-9)


def test_switched_off_the_weight_is_held_bit_for_bit():
    model = C208B()
    trim(model, conditions.condition("table3"))
    model.set(P.FUEL_BURN_ENABLED, 0)
    weight = model.get(P.WEIGHT)
    run = _fly(model, 5.0)
    assert np.all(run[P.WEIGHT.name] == weight)
    assert np.all(run[P.FUEL_USED.name] == 0.0)


def test_trim_and_linearization_burn_nothing():
    """JSBSim's step is 0 while pyicing trims (integration suspended): a trim with the burn on
    is the trim with it off, bit for bit, and so is the linearization."""
    results = {}
    for enabled in (1, 0):
        model = C208B()
        model.set(P.FUEL_BURN_ENABLED, enabled)
        t = trim(model, conditions.condition("table3"))
        contents = [model.get(p) for p in P.TANK_CONTENTS]
        results[enabled] = (t.alpha_deg, t.throttle_norm, t.elevator_cmd_norm, contents, linearize(model, t).A.tolist())
        assert contents == [500.0, 500.0] and model.get(P.FUEL_USED) == 0.0
    assert results[1] == results[0]


def test_the_tanks_run_dry_and_say_so():
    """With 0.05 lb in each tank the fuel lasts well under a second at climb power; the tanks
    stop at zero (not below), the fuel used is what they held, and the flag is set."""
    model = C208B()
    trim(model, conditions.condition("table3"))
    for p in P.TANK_CONTENTS:
        model.set(p, 0.05)
    model.set(P.GROSS_WEIGHT, model.get(P.WEIGHT) - 999.9)  # the same payload, less fuel aboard
    run = _fly(model, 2.0)
    assert run[P.TANK_CONTENTS[0].name].min() >= 0.0 and run[P.TANK_CONTENTS[1].name][-1] == 0.0
    assert run[P.FUEL_USED.name][-1] == pytest.approx(0.1, rel=1e-12)
    assert model.get(P.FUEL_EXHAUSTED) == 1.0


def test_the_paper_cases_hold_the_weight():
    """Every paper case's script switches the burn off (the paper's linear models are at one
    weight); the model's own default is on."""
    for c in CASES.values():
        tree = etree.parse(str(REPO / c.script))
        values = [float(e.get("value")) for e in tree.iterfind(".//run/property") if e.text == P.FUEL_BURN_ENABLED.name]
        assert values == [0.0], c.name
    assert C208B().get(P.FUEL_BURN_ENABLED) == 1.0


def test_simulate_burns_from_a_trim_and_holds_a_case():
    """pyicing.flight.simulate: free flight from a trim burns (the model's default), a paper case holds
    the weight, and fuel_burn= says otherwise for either; the choice is in the attrs."""
    from pyicing.flight.inputs import PilotInput
    from pyicing.flight.simulate import simulate

    fc1 = conditions.condition("FC1")
    singlet = PilotInput("singlet", -1.0, 1.0, 1.0)
    # The start the committed case holds (a fresh trim agrees with it only within
    # TRIM_AGREEMENT on another machine), so that the held flight is the case's to the bit.
    start = committed_trim("fc1-singlet")
    burning, held = simulate(start, singlet, 5.0), simulate(start, singlet, 5.0, fuel_burn=False)
    assert burning.attrs["fuel_burn"] is True and held.attrs["fuel_burn"] is False
    # a lighter airplane on the same path: the same start, then it differs (a little)
    assert burning["alpha_deg"].iloc[0] == held["alpha_deg"].iloc[0]
    assert not burning["alpha_deg"].equals(held["alpha_deg"])
    assert burning["weight_lbs"].is_monotonic_decreasing and held["weight_lbs"].nunique() == 1
    case = simulate("fc1-singlet", singlet, 5.0)
    assert case.attrs["fuel_burn"] is False
    assert case["alpha_deg"].equals(held["alpha_deg"])  # the case is the held flight of its trim
    with pytest.raises(ValueError, match="fuel_burn must be True, False or None"):
        simulate(fc1, singlet, 5.0, fuel_burn="yes")
    with pytest.raises(ValueError, match="set by simulate from its arguments"):
        simulate(fc1, singlet, 5.0, properties={P.FUEL_BURN_ENABLED.name: 0.0})
