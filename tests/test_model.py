"""Loading, property access, XML validity, loading (mass), gear and determinism."""

from __future__ import annotations

import math

import jsbsim
import numpy as np
import pytest
from conftest import REPO, XSD_DIR
from lxml import etree

from pyicing.core.errors import LoadingError, UnknownPropertyError
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.paper.derivation import MassModel

OUR_XML = sorted(
    [
        *REPO.glob("aircraft/c208b/*.xml"),
        *REPO.glob("engine/*.xml"),
        *REPO.glob("systems/*.xml"),
        *REPO.glob("scripts/*.xml"),
    ]
)


@pytest.mark.parametrize("path", OUR_XML, ids=lambda p: str(p.relative_to(REPO)))
def test_every_xml_file_is_well_formed(path):
    # lxml is stricter than JSBSim's expat about e.g. "--" inside comments.
    etree.parse(str(path))


def _schema(name: str) -> etree.XMLSchema:
    if not XSD_DIR.is_dir():
        pytest.skip(f"JSBSim schemas not found at {XSD_DIR} (../shared is absent outside the workspace)")
    return etree.XMLSchema(etree.parse(str(XSD_DIR / name)))


def test_aircraft_validates_against_jsbsim_schema():
    schema = _schema("JSBSim.xsd")
    doc = etree.parse(str(REPO / "aircraft" / "c208b" / "c208b.xml"))
    assert schema.validate(doc), schema.error_log


@pytest.mark.parametrize("path", sorted(REPO.glob("systems/*.xml")), ids=lambda p: p.name)
def test_systems_validate_against_jsbsim_schema(path):
    schema = _schema("JSBSimSystem.xsd")
    assert schema.validate(etree.parse(str(path))), schema.error_log


def test_model_loads_without_warnings(capfd):
    # At JSBSim's default debug level, warnings go to the console: there must be none.
    jsbsim.FGJSBBase().debug_lvl = 1
    try:
        fdm = jsbsim.FGFDMExec(str(REPO))
        assert fdm.load_model("c208b")
        fdm.run_ic()
    finally:
        jsbsim.FGJSBBase().debug_lvl = 0
    out, err = capfd.readouterr()
    text = (out + err).lower()
    for word in ("warning", "error", "could not", "not found", "does not exist", "unknown"):
        assert word not in text, f"JSBSim printed {word!r} while loading c208b"


def test_catalog_names_exist_in_the_model(model):
    missing = [p.name for p in P.CATALOG if not model.has(p)]
    assert not missing


def test_writing_an_undefined_property_raises(model):
    with pytest.raises(UnknownPropertyError, match="icing/wnig/severity"):
        model.set("icing/wnig/severity", 0.5)
    assert not model.has("icing/wnig/severity")  # and nothing was created


def test_reading_an_undefined_property_raises(model):
    with pytest.raises(UnknownPropertyError):
        model.get("aero/no-such-coefficient")


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_writing_a_non_finite_value_raises(model, value):
    before = model.get(P.ELEVATOR_CMD)
    with pytest.raises(ValueError):
        model.set(P.ELEVATOR_CMD, value)
    assert model.get(P.ELEVATOR_CMD) == before


@pytest.mark.parametrize(("weight", "cg"), [(7591.0, 0.291), (8704.0, 0.340)])
def test_loading_gives_the_papers_weight_and_cg(model, weight, cg):
    model.set_loading(weight, cg)
    model.evaluate()
    # Independent arithmetic: CG station = LEMAC + fraction * chord (64.28 in).
    mass = MassModel()
    assert model.get(P.WEIGHT) == pytest.approx(weight, abs=1e-9)
    assert model.get(P.CG_X) == pytest.approx(mass.lemac_in + cg * 5.3566 * 12.0, abs=0.01)


@pytest.mark.parametrize(("weight", "cg"), [(5000.0, 0.3), (9500.0, 0.3), (8000.0, 0.9), (math.nan, 0.3)])
def test_impossible_loading_raises_and_changes_nothing(model, weight, cg):
    before = (model.get(P.GROSS_WEIGHT), model.get(P.CG_FRACTION))
    with pytest.raises(LoadingError):
        model.set_loading(weight, cg)
    assert (model.get(P.GROSS_WEIGHT), model.get(P.CG_FRACTION)) == before


def test_iyy_at_fc1_loading_is_the_appendix_implied_value(model):
    # The derivation's target, Iyy = m Z_de l_H / M_de averaged over FC1 and FC2,
    # recomputed here from the paper's B matrices (independent of the XML).
    from pyicing.paper.derivation import Geometry, appendix_conditions

    geo = Geometry()
    values = []
    for fc in appendix_conditions():
        m = fc.weight_lbs / 32.174
        values.append(m * fc.B[1, 0] * fc.true_airspeed_fps * fc.B[2, 0] ** -1 * geo.tail_arm_ft)
    model.set_loading(7591.0, 0.291)
    model.evaluate()
    # 2 %: the estimate neglects the alpha-dot corrections the derivation includes.
    assert model.get(P.IYY) == pytest.approx(np.mean(values), rel=0.02)


def test_airplane_sits_on_the_runway(model):
    """Released at rest just above the runway, the airplane settles on its three wheels."""
    model.set_loading(8704.0, 0.34)
    model.set("ic/h-agl-ft", 4.7)
    model.set(P.IC_TRUE_AIRSPEED, 0.0)
    model.set("ic/theta-rad", 0.0)
    model.fdm.run_ic()
    for _ in range(int(10.0 * 120)):
        model.run()
    wow = [model.get(f"gear/unit[{i}]/WOW") for i in range(3)]
    assert wow == [1.0, 1.0, 1.0]
    assert abs(model.get("velocities/h-dot-fps")) < 0.01  # at rest
    assert abs(math.degrees(model.get(P.THETA))) < 2.0  # about level on its gear
    # The gear carries the weight (static equilibrium), within 0.5 %.
    assert -model.get("forces/fbz-gear-lbs") == pytest.approx(8704.0, rel=0.005)


def test_runs_are_deterministic():
    """The same script of inputs on two fresh models gives the same trajectory, bit for bit."""
    trajectories = []
    for _ in range(2):
        m = C208B()
        m.set_loading(8704.0, 0.34)
        m.set(P.IC_ALTITUDE, 15000.0)
        m.set(P.IC_TRUE_AIRSPEED, 240.0)
        m.set(P.IC_ALPHA, 0.05)
        m.set(P.THROTTLE_CMD, 0.8)
        m.fdm.run_ic()
        rows = []
        for k in range(600):
            m.set(P.ELEVATOR_CMD, 0.1 if k < 60 else 0.15)
            m.run()
            rows.append((m.get(P.ALTITUDE), m.get(P.ALPHA), m.get(P.Q_BODY), m.get(P.TRUE_AIRSPEED_FPS)))
        trajectories.append(np.array(rows))
    assert np.array_equal(trajectories[0], trajectories[1])


def _states(n: int, seed: int = 1) -> dict:
    rng = np.random.default_rng(seed)
    return {
        P.REPLAY_ELEVATOR: -2.0 + rng.normal(0.0, 2.0, n),
        P.IC_ALTITUDE: 15000.0 + rng.normal(0.0, 30.0, n),
        P.IC_CALIBRATED_AIRSPEED: 125.0 + rng.normal(0.0, 3.0, n),
        P.IC_Q: rng.normal(0.0, 0.05, n),
        P.IC_ALPHA: np.radians(3.0 + rng.normal(0.0, 2.0, n)),
    }


BATCH_OUTPUTS = ("forces/fbz-total-lbs", P.QDOT, P.ALPHADOT)


def test_a_batch_of_states_is_the_state_by_state_evaluation_bit_for_bit():
    # The independent computation: every write through set (the one write check) and
    # evaluate, state by state, on a second instance loaded the same way.
    states = _states(20)
    batch, single = C208B(), C208B()
    for m in (batch, single):
        m.set_loading(8750.0, 0.30)
    got = batch.evaluate_states(states, BATCH_OUTPUTS, alphadot_iterations=3)
    expected = []
    for k in range(20):
        for name, values in states.items():
            single.set(name, values[k])
        single.evaluate(3)
        expected.append([single.get(name) for name in BATCH_OUTPUTS])
    assert np.array_equal(got, np.array(expected))


@pytest.mark.parametrize(
    "column, bad",
    [
        (P.IC_ALPHA, math.radians(45.0)),  # outside the catalog's +/- 30 deg
        (P.IC_ALPHA, math.nan),
        (P.IC_CALIBRATED_AIRSPEED, -5.0),
    ],
)
def test_a_batch_with_one_bad_value_is_refused_before_any_write(model, column, bad):
    states = _states(10)
    states[column] = np.array(states[column], copy=True)
    states[column][7] = bad  # late in the batch: nothing may have been written before it
    before = {str(name): model.get(name) for name in states}
    with pytest.raises(ValueError, match=str(column)):
        model.evaluate_states(states, BATCH_OUTPUTS)
    assert {str(name): model.get(name) for name in states} == before


def test_a_batch_refuses_a_computed_output_and_columns_of_two_lengths(model):
    with pytest.raises(ValueError, match="computed by the model"):
        model.evaluate_states({P.QDOT: [0.0, 1.0]}, BATCH_OUTPUTS)
    with pytest.raises(ValueError, match="has 3 values"):
        model.evaluate_states({P.IC_Q: [0.0, 0.1], P.IC_ALPHA: [0.0, 0.01, 0.02]}, BATCH_OUTPUTS)
