"""Trim at the paper's conditions, its physics, and its failures."""

from __future__ import annotations

import math

import pytest

from pyicing.cli.formatting import format_trim
from pyicing.core.errors import TrimError
from pyicing.flight.icing import Icing
from pyicing.flight.trim import TrimRequest, max_trimmed_lift_coefficient, trim
from pyicing.jsbsim import properties as P
from pyicing.paper import conditions

G = 32.174


@pytest.mark.parametrize("name", ["table2", "table3", "table3-max-power", "FC2"])
def test_trim_converges_at_the_papers_conditions(model, name, capsys):
    result = trim(model, conditions.condition(name))
    with capsys.disabled():
        print(f"\n{name}\n{format_trim(result, conditions.PAPER_TRIM.get(name))}")
    assert result.max_residual < 1e-7
    # The model is left at the trimmed state: JSBSim's own accelerations are nil there.
    assert abs(model.get(P.QDOT)) < 1e-7
    assert abs(model.get(P.UDOT)) < 1e-5 and abs(model.get(P.WDOT)) < 1e-5


@pytest.mark.parametrize("name", ["table2", "table3", "table3-max-power"])
def test_trim_satisfies_the_equations_of_steady_flight(model, name):
    """Independent physics: along and across the flight path the forces balance."""
    r = trim(model, conditions.condition(name))
    a, g = math.radians(r.alpha_deg), math.radians(r.gamma_deg)
    qs = r.qbar_psf * 279.4
    lift, drag = r.CL * qs, r.CD * qs
    weight = model.get(P.WEIGHT)
    # JSBSim flies a round, rotating WGS-84 Earth (latitude 0 by default): the Earth's
    # rotation takes omega^2 R = 0.35 % off gravity at the equator and a constant-altitude
    # path curves, relieving the lift by another V^2/(g R) <= 0.1 %: hence 0.6 %.
    # Thrust acts along the body x axis.
    assert r.thrust_lbs * math.cos(a) - drag == pytest.approx(weight * math.sin(g), rel=6e-3, abs=0.05)
    assert lift + r.thrust_lbs * math.sin(a) == pytest.approx(weight * math.cos(g), rel=6e-3)
    # Rate of climb is V sin(gamma).
    assert r.rate_of_climb_fpm == pytest.approx(60.0 * r.true_airspeed_kts * 1.6878099 * math.sin(g), rel=1e-6)
    assert r.theta_deg == pytest.approx(r.alpha_deg + r.gamma_deg, abs=1e-9)


def test_table3_is_flown_at_113_kcas_and_climbs_at_the_papers_rate(model):
    r = trim(model, conditions.condition("table3"))
    assert r.calibrated_airspeed_kts == pytest.approx(113.0, abs=1e-6)
    assert r.rate_of_climb_fpm == pytest.approx(210.0, abs=1e-6)  # Section VI, case 1
    # theta - alpha is the flight-path angle; Table 3's 5.48 - 4.66 = 0.82 deg.
    assert r.gamma_deg == pytest.approx(5.48 - 4.66, abs=0.05)
    assert 0.0 < r.throttle_norm < 1.0


def test_maximum_power_climbs_faster_than_the_papers_climb(model):
    paper_climb = trim(model, conditions.condition("table3"))
    max_power = trim(model, conditions.condition("table3-max-power"))
    assert max_power.rate_of_climb_fpm > paper_climb.rate_of_climb_fpm
    assert max_power.shaft_power_hp <= 675.0 + 1e-9  # A37CE flat rating


def test_trim_at_40_kts_raises_trim_error(model):
    with pytest.raises(TrimError) as info:
        trim(
            model,
            TrimRequest(altitude_ft=15000.0, airspeed_kts=40.0, weight_lbs=8704.0, cg_fraction=0.34, gamma_deg=0.0),
        )
    err = info.value
    assert err.condition["airspeed_kts"] == 40.0
    assert set(err.residuals) == {"vdot_g", "alphadot_rad_sec", "qdot_rad_sec2"}
    assert max(abs(v) for v in err.residuals.values()) > 1e-7
    assert "40.0" in str(err)


@pytest.mark.parametrize("severity", [0.0, 1.0])
def test_trim_exists_just_below_the_largest_trimmed_lift_and_not_above(model, severity):
    """Two independent computations on the model agree: the moment-balanced CL sweep
    (Brent's method per alpha) and the least-squares trim. Level flight needing 5 % less
    lift than the sweep's largest CL trims; 5 % more fails. The 5 % covers the thrust's
    share of the lift (T sin alpha, about 1 % of the weight near the stall)."""
    Icing(wing=severity, tail=severity).apply(model)
    model.set_loading(8750.0, 0.30)
    cl_max = max_trimmed_lift_coefficient(model, altitude_ft=10000.0, airspeed_kts=100.0, airspeed_type="equivalent")
    # Plausibility: flaps-up CLmax of a light airplane's wing is 1.4-1.6; the iced wing
    # stalls 4 deg earlier (docs/model.md), which costs about 0.4 of it.
    assert (1.4 < cl_max < 1.6) if severity == 0.0 else (1.0 < cl_max < 1.15)

    def equivalent_airspeed_kts(cl: float) -> float:
        return math.sqrt(2.0 * 8750.0 / (cl * 279.4 * 0.0023769)) / 1.6878099

    request = {"altitude_ft": 10000.0, "airspeed_type": "equivalent", "weight_lbs": 8750.0, "cg_fraction": 0.30}
    ok = trim(model, TrimRequest(airspeed_kts=equivalent_airspeed_kts(0.95 * cl_max), gamma_deg=0.0, **request))
    assert ok.max_residual < 1e-7
    with pytest.raises(TrimError, match="below the stall speed"):
        trim(model, TrimRequest(airspeed_kts=equivalent_airspeed_kts(1.05 * cl_max), gamma_deg=0.0, **request))


@pytest.mark.parametrize(
    "kwargs",
    [
        {"gamma_deg": 0.0, "throttle": 0.5},
        {},
        {"gamma_deg": math.nan},
        {"gamma_deg": 45.0},
        {"throttle": 1.5},
        {"gamma_deg": 0.0, "airspeed_type": "indicated"},
        {"gamma_deg": 0.0, "airspeed_kts": -10.0},
        {"gamma_deg": 0.0, "altitude_ft": math.inf},
        {"gamma_deg": 0.0, "altitude_ft": 5.0},
    ],
)
def test_bad_trim_requests_raise_value_error(model, kwargs):
    request = {"altitude_ft": 15000.0, "airspeed_kts": 113.0, "weight_lbs": 8704.0, "cg_fraction": 0.34} | kwargs
    with pytest.raises(ValueError):
        trim(model, TrimRequest(**request))


def test_airspeed_types_are_converted_by_jsbsim_atmosphere(model):
    # Near sea level in the standard atmosphere calibrated, equivalent and true agree.
    base = {"altitude_ft": 20.0, "airspeed_kts": 120.0, "weight_lbs": 7591.0, "cg_fraction": 0.291, "gamma_deg": 0.0}
    speeds = [
        trim(model, TrimRequest(**base, airspeed_type=t)).true_airspeed_kts
        for t in ("true", "calibrated", "equivalent")
    ]
    assert speeds == pytest.approx([120.0] * 3, rel=1e-3)
    # At 15,000 ft, TAS = EAS / sqrt(sigma), sigma = 0.6295 (ISA tables).
    r = trim(model, TrimRequest(**(base | {"altitude_ft": 15000.0}), airspeed_type="equivalent"))
    assert r.true_airspeed_kts == pytest.approx(120.0 / math.sqrt(0.6295), rel=1e-3)


def test_a_recorded_condition_reads_back_as_the_request_it_was():
    """The one reader of a request's recorded form (the measurements' attrs, a result's
    provenance): asdict and back is the same request; a name that is no field, or a
    record that is no mapping, is one clear error."""
    from dataclasses import asdict

    request = conditions.condition("table3")
    assert TrimRequest.from_fields(asdict(request)) == request
    with pytest.raises(ValueError, match="not fields of a TrimRequest: altitude_m"):
        TrimRequest.from_fields({**asdict(request), "altitude_m": 4572.0})
    with pytest.raises(ValueError, match="mapping of a TrimRequest's fields"):
        TrimRequest.from_fields([("altitude_ft", 15000.0)])


def test_a_requests_fields_given_loose_are_refused_saying_how_to_ask(model):
    """The form before requests were one type, trim(model, altitude_ft=...), is one clear
    error naming the fields and the way to ask, before anything is written to the model."""
    with pytest.raises(TypeError, match=r"not its fields \(airspeed_kts, altitude_ft\): trim\(model, TrimRequest"):
        trim(model, conditions.condition("FC1"), altitude_ft=15000.0, airspeed_kts=113.0)


def test_the_trims_evaluations_are_those_of_the_checked_writes_by_name():
    # trim writes its evaluations' property nodes directly (C208B.state_evaluator). Replaying
    # every evaluation it made on a second model, by name through C208B.set and
    # C208B.evaluate (the checked path of every other write), must give the same outputs,
    # bit for bit: the same doubles written in the same order, the same evaluation.
    from pyicing.jsbsim.model import C208B

    solver, replay = C208B(), C208B()
    calls = []
    real = solver.state_evaluator

    def recording(inputs, outputs):
        evaluate = real(inputs, outputs)

        def recorded(values):
            out = evaluate(values)
            calls.append((inputs, outputs, tuple(values), out))
            return out

        return recorded

    solver.state_evaluator = recording
    # A true airspeed: the trim writes nothing to the initial condition before its
    # evaluations (a calibrated one is converted through it first, which the replay would
    # have to repeat).
    request = TrimRequest(altitude_ft=15000.0, airspeed_kts=130.0, weight_lbs=8000.0, cg_fraction=0.25, gamma_deg=2.0)
    trim(solver, request)
    assert len(calls) > 10  # the solver's evaluations went through the node writes
    replay.set_loading(request.weight_lbs, request.cg_fraction)
    for k, (inputs, outputs, values, out) in enumerate(calls):
        for prop, value in zip(inputs, values, strict=True):
            replay.set(prop, value)
        replay.evaluate()
        assert tuple(replay.get(prop) for prop in outputs) == out, f"evaluation {k}"


def test_a_trim_evaluation_out_of_an_inputs_bounds_is_refused_before_it_is_written(model):
    # The checked write's bounds stay on the direct node writes: 700 kn true at 5,000 ft is
    # 1,181 ft/s, beyond ic/vt-fps's 662 ft/s (properties.py: 240 KEAS at 30,000 ft).
    from pyicing.core.errors import OutOfBoundsError

    request = TrimRequest(altitude_ft=5000.0, airspeed_kts=700.0, weight_lbs=8000.0, cg_fraction=0.25, gamma_deg=0.0)
    with pytest.raises(OutOfBoundsError, match="ic/vt-fps"):
        trim(model, request)
