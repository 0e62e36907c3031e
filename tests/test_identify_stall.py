"""The pilot-facing stall predictions (pyicing.identify.stall): the XML's own stall angles at
the estimate and its interval, the stall speed of pyicing.performance.measure, monotone in the ice,
and their display properties.

Expected values come from JSBSim (a model given the ice, its properties read back) or from
pyicing.performance.measure.stall_speed, never from numbers written here: the lead changes the
airplane's drag and propeller meanwhile.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import asdict

import pytest

from pyicing.flight.icing import Icing
from pyicing.identify import IDENTIFICATION_CONDITION, IdentificationResult, SurfaceEstimate, predict_stall
from pyicing.identify.stall import PROPERTIES, TAIL_ALPHA_STALL, WING_ALPHA_STALL, publish, stall_angles_deg
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.performance.measure import STALL_TOLERANCE_KTS, stall_speed

C = IDENTIFICATION_CONDITION


def _result(wing: float, tail: float, wing_sigma: float = 0.0, tail_sigma: float = 0.0) -> IdentificationResult:
    """An identification result as an estimator returns it, with its loading recorded."""
    return IdentificationResult(
        wing=SurfaceEstimate.of(wing, wing_sigma**2, wing_sigma**2, 0.2),
        tail=SurfaceEstimate.of(tail, tail_sigma**2, tail_sigma**2, 0.2),
        correlation=0.0,
        location="both",
        location_certain=True,
        threshold=0.2,
        method="recursive",
        channels=(),
        iterations=1,
        evaluations=1,
        converged=True,
        message="",
        provenance={"parameters": {"condition": asdict(C)}},
    )


def _jsbsim_angles_deg(wing: float, tail: float) -> tuple[float, float]:
    """The XML's stall angles read back from a model given the ice (an evaluation runs the
    icing system and the aerodynamics' functions)."""
    model = C208B()
    Icing(wing=wing, tail=tail).apply(model)
    model.evaluate()
    return math.degrees(model.get(WING_ALPHA_STALL)), math.degrees(model.get(TAIL_ALPHA_STALL))


def test_the_angles_are_the_xmls_at_the_estimate_and_the_interval_ends():
    result = _result(0.6, 0.3, wing_sigma=0.05, tail_sigma=0.1)
    prediction = predict_stall(result, with_stall_speed=False)
    w, t = result.wing, result.tail
    # Exact: the same JSBSim functions at the same severities.
    assert prediction.wing_alpha_stall_deg.est == _jsbsim_angles_deg(w.severity, t.severity)[0]
    assert prediction.wing_alpha_stall_deg.lo == _jsbsim_angles_deg(w.ci_high, t.ci_high)[0]  # more ice, lower
    assert prediction.wing_alpha_stall_deg.hi == _jsbsim_angles_deg(w.ci_low, t.ci_low)[0]
    assert prediction.tail_alpha_stall_deg.est == _jsbsim_angles_deg(w.severity, t.severity)[1]
    assert prediction.tail_alpha_stall_deg.lo == _jsbsim_angles_deg(w.ci_high, t.ci_high)[1]
    assert prediction.tail_alpha_stall_deg.hi == _jsbsim_angles_deg(w.ci_low, t.ci_low)[1]
    assert prediction.wing_severity.lo == w.ci_low and prediction.tail_severity.hi == t.ci_high


def test_the_angles_fall_with_the_ice_each_with_its_own_surface():
    severities = (0.0, 0.25, 0.5, 0.75, 1.0)
    wing = [stall_angles_deg(s, 0.0)[0] for s in severities]
    tail = [stall_angles_deg(0.0, s)[1] for s in severities]
    assert all(a > b for a, b in itertools.pairwise(wing))
    assert all(a > b for a, b in itertools.pairwise(tail))
    # Each surface's angle is its own ice's: the other surface's ice leaves it.
    assert stall_angles_deg(0.5, 1.0)[0] == stall_angles_deg(0.5, 0.0)[0]
    assert stall_angles_deg(1.0, 0.5)[1] == stall_angles_deg(0.0, 0.5)[1]


def test_the_clean_stall_speed_is_pyicing_performances():
    prediction = predict_stall(_result(0.0, 0.0))
    model = C208B()
    expected = stall_speed(
        model, flaps_norm=0.0, weight_lbs=C.weight_lbs, cg_fraction=C.cg_fraction, altitude_ft=C.altitude_ft
    ).calibrated_airspeed_kts
    # The same search on the same clean model: equal to its tolerance (STALL_TOLERANCE_KTS).
    assert prediction.stall_speed_kcas.est == pytest.approx(expected, abs=STALL_TOLERANCE_KTS)
    assert prediction.stall_speed_kcas.lo == prediction.stall_speed_kcas.hi == prediction.stall_speed_kcas.est


def test_the_stall_speed_rises_with_wing_ice_and_brackets_the_estimate():
    speeds = [predict_stall(_result(w, 0.0)).stall_speed_kcas.est for w in (0.0, 0.5, 1.0)]
    assert speeds[0] < speeds[1] < speeds[2]
    wide = predict_stall(_result(0.5, 0.5, wing_sigma=0.1, tail_sigma=0.1)).stall_speed_kcas
    assert wide.lo < wide.est < wide.hi


def test_the_display_properties_name_their_units_and_are_published_only_where_declared():
    prediction = predict_stall(_result(0.6, 0.3, wing_sigma=0.05, tail_sigma=0.2), with_stall_speed=False)
    values = prediction.properties()
    assert values["identify/wing-alpha-stall-est-deg"] == prediction.wing_alpha_stall_deg.est
    assert values["identify/wing-severity-lo"] == prediction.wing_severity.lo
    assert values["identify/wing-identifiable"] == 1.0 and values["identify/tail-identifiable"] == 0.0
    assert "identify/stall-speed-est-kcas" not in values  # not computed
    assert {n for n in PROPERTIES if "stall-speed" not in n} == set(values)
    model = C208B()
    # systems/c208b-identify.xml declares every one, and the catalog holds them.
    assert all(model.has(name) and name in P.BY_NAME for name in PROPERTIES)
    publish(model, prediction)
    assert all(model.get(name) == value for name, value in values.items())


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="IdentificationResult"):
        predict_stall({"wing": 0.5})
    with pytest.raises(ValueError, match="flaps_norm"):
        predict_stall(_result(0.5, 0.5), flaps_norm=2.0)
    bare = _result(0.5, 0.5)
    bare = IdentificationResult(**{**bare.__dict__, "provenance": {}})
    with pytest.raises(ValueError, match="give the loading"):
        predict_stall(bare)
