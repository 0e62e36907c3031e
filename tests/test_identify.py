"""Ice identification from the response (pyicing.identify): sensors, turbulence, the
maneuver-based estimator and its command.

Every expected severity is the one the experiment flew (the physics of the experiment);
no expected value is taken from the estimator's own output.
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
import pandas as pd
import pytest
import test_cli_help as cli_rule

from pyicing.cli.main import Parser
from pyicing.cli.main import main as cli_main
from pyicing.core.errors import ReadOnlyPropertyError
from pyicing.flight.inputs import input_history_table
from pyicing.identify import (
    GRADES,
    MAX_RECORD_SEC,
    Maneuver,
    commands,
    grade,
    identify_maneuver,
    locate,
    simulate_experiment,
)
from pyicing.identify import equations as equations_module
from pyicing.identify import experiment as experiment_module
from pyicing.identify import flight as flight_module
from pyicing.identify import output_error as output_error_module
from pyicing.identify.flight import SENSED_COLUMNS, check_rate
from pyicing.identify.result import IdentificationResult
from pyicing.identify.sensors import RESEARCH
from pyicing.identify.turbulence import RANDOM_SEED, SEVERITY, TURB_TYPE, WINDSPEED_20FT, Turbulence
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B

# --- the maneuver ---------------------------------------------------------------------


def test_a_maneuver_longer_than_10_s_is_refused_when_made():
    with pytest.raises(ValueError, match="at most 10 s"):
        Maneuver(record_sec=MAX_RECORD_SEC + 0.5)
    with pytest.raises(ValueError, match="after the record"):
        Maneuver("3-2-1-1", input_duration_sec=9.5)
    with pytest.raises(ValueError, match="steady flight"):
        Maneuver(start_time_sec=0.2)
    with pytest.raises(ValueError, match="shape"):
        Maneuver("sine")


def test_the_doublet_and_3211_tables_have_the_shapes_asked():
    doublet = Maneuver("doublet", -2.0, start_time_sec=1.0, input_duration_sec=2.0, rise_time_sec=0.1)
    table = doublet.elevator_table()
    t = np.array(table.time_sec)
    v = np.array(table.pilot_elevator_deg)
    assert np.interp(1.5, t, v) == -2.0 and np.interp(2.5, t, v) == 2.0  # nose up first, then down
    assert np.interp(0.9, t, v) == 0.0 and np.interp(3.2, t, v) == 0.0
    # The 3-2-1-1's level changes are the pilot system's table's (systems/c208b-pilot.xml).
    m = Maneuver("3-2-1-1", 1.0, start_time_sec=1.0, input_duration_sec=7.0, rise_time_sec=0.01)
    times, values = input_history_table()
    mt, mv = np.array(m.elevator_table().time_sec), np.array(m.elevator_table().pilot_elevator_deg)
    for fraction in (0.2, 0.5, 0.8, 0.93):
        assert np.interp(1.0 + 7.0 * fraction, mt, mv) == pytest.approx(np.interp(fraction, times, values))


def test_the_default_is_two_3211s_back_to_back_each_the_pilot_systems_3211():
    """The default maneuver (3-2-1-1x2): the pilot system's 3-2-1-1 twice, each over half the
    input's 7 s, so each is the single 3-2-1-1 of 3.5 s; it ends within the 10 s record."""
    m = Maneuver()
    assert m.shape == "3-2-1-1x2" and m.input_duration_sec == 7.0 and m.amplitude_deg == -3.0
    times, values = input_history_table()
    mt, mv = np.array(m.elevator_table().time_sec), np.array(m.elevator_table().pilot_elevator_deg)
    for fraction in (0.2, 0.5, 0.8, 0.93):  # inside each pulse, clear of the 0.1 s ramps
        for first_sec in (1.0, 4.5):  # the first and the second 3-2-1-1
            expected = -3.0 * np.interp(fraction, times, values)
            assert np.interp(first_sec + 3.5 * fraction, mt, mv) == pytest.approx(expected)
    assert mt[-1] == m.record_sec and np.interp(8.2, mt, mv) == 0.0  # back to trim after 8.1 s


# --- sensors --------------------------------------------------------------------------


def _truth(rate_hz=40.0, seconds=2.0) -> pd.DataFrame:
    times = np.arange(0, round(seconds * rate_hz) + 1) / rate_hz
    frame = pd.DataFrame({c: np.sin(times + i) for i, c in enumerate(SENSED_COLUMNS)}, index=times)
    frame.index.name = "time_sec"
    return frame


def test_sensors_are_deterministic_and_the_stream_gives_the_same_numbers():
    truth = _truth()
    a = RESEARCH.measure(truth, 7)
    b = RESEARCH.measure(truth, 7)
    assert a.equals(b)
    assert not a.equals(RESEARCH.measure(truth, 8))
    stream = RESEARCH.stream(7)
    for time_sec, row in truth.iterrows():
        sampled = stream.sample(time_sec, row.to_dict())
        assert sampled == {c: a.loc[time_sec, c] for c in sampled}


def test_noise_bias_and_rates_are_those_of_the_grade():
    truth = _truth(rate_hz=40.0, seconds=400.0)
    suite = grade("production")
    measured = suite.measure(truth, 3)
    assert float(measured.index[1]) == pytest.approx(1.0 / suite.max_rate_hz)
    for s in suite.sensors:
        column = measured[s.channel]
        valid = column.notna().to_numpy()
        assert valid.sum() == len(np.arange(0, 400.0 + 1e-9, 1.0 / s.rate_hz))  # its own rate
        error = column[valid] - truth[s.channel].reindex(column.index[valid])
        assert error.std() == pytest.approx(s.noise_rms, rel=0.1)  # white noise of the RMS stated
        assert abs(error.mean()) < 4.0 * s.bias_rms + 4.0 * s.noise_rms / math.sqrt(valid.sum())
    noiseless = suite.noiseless().measure(truth, 3)
    assert (noiseless.dropna() - truth.reindex(noiseless.dropna().index)).abs().max().max() == 0.0
    # Unbiased: the grade's noise, no calibration bias (the error's mean is the noise's mean).
    unbiased = suite.unbiased()
    measured = unbiased.measure(truth, 3)
    for s, original in zip(unbiased.sensors, suite.sensors, strict=True):
        assert s.bias_rms == 0.0 and s.noise_rms == original.noise_rms and s.rate_hz == original.rate_hz
        column = measured[s.channel].dropna()
        error = column - truth[s.channel].reindex(column.index)
        assert abs(error.mean()) < 4.0 * s.noise_rms / math.sqrt(len(column))


def test_bad_sensor_requests_are_refused():
    with pytest.raises(ValueError, match="unknown sensor grade"):
        grade("military")
    with pytest.raises(ValueError, match="divide"):
        check_rate(50.0)
    assert set(GRADES) == {"research", "production"}


# --- turbulence -----------------------------------------------------------------------


def test_the_write_check_governs_the_turbulence_properties():
    model = C208B()
    props = Turbulence("light", 5).properties()
    # FGWinds.h's table: Milspec is type 3, light is severity index 3 (docs/identify.md, Turbulence).
    assert props[TURB_TYPE] == 3.0 and props[SEVERITY] == 3.0 and props[RANDOM_SEED] == 5.0
    assert set(props) == {TURB_TYPE, SEVERITY, WINDSPEED_20FT, RANDOM_SEED}
    assert all(name in P.BY_NAME for name in props)  # the catalog's entries
    checked = {name: model.check_write(name, value) for name, value in props.items()}
    assert checked == props
    with pytest.raises(ValueError, match="outside"):
        model.check_write(SEVERITY, 9.0)  # the catalog's bounds: 0 .. 7
    with pytest.raises(ReadOnlyPropertyError):
        model.check_write("atmosphere/q-turb-rad_sec", 0.01)  # the pitch gust FGWinds computes: an output


def test_an_unknown_turbulence_level_fails_before_any_work(monkeypatch):
    monkeypatch.setattr(experiment_module, "trim", _no_work)
    with pytest.raises(ValueError, match="turbulence must be one of"):
        simulate_experiment(0.5, 0.5, turbulence="heavy")


# --- the estimator ------------------------------------------------------------------


def _no_work(*args, **kwargs):
    raise AssertionError("work was done before the bad input was refused")


@pytest.fixture(scope="module")
def calm_both():
    return simulate_experiment(0.7, 0.4, seed=11)


def test_bad_input_is_refused_before_any_work(monkeypatch, calm_both):
    monkeypatch.setattr(output_error_module, "trim", _no_work)
    monkeypatch.setattr(output_error_module, "fly_trimmed", _no_work)
    monkeypatch.setattr(experiment_module, "trim", _no_work)
    measurements = calm_both.measurements
    longer = pd.concat([measurements, measurements.set_axis(measurements.index + 10.025)])
    longer.index.name = "time_sec"
    longer.attrs = measurements.attrs
    with pytest.raises(ValueError, match="at most 10 s"):
        identify_maneuver(longer)
    with pytest.raises(ValueError, match="method must be one of"):
        identify_maneuver(measurements, method="kalman")
    with pytest.raises(ValueError, match="lack the channels"):
        identify_maneuver(measurements.drop(columns=["nz_g"]))
    # The equation error's evaluations take the measured attitude and lateral state.
    with pytest.raises(ValueError, match="lack the channels"):
        identify_maneuver(measurements.drop(columns=["beta_deg"]), method="equation-error")
    with pytest.raises(ValueError, match="kinematics must be True or False"):
        identify_maneuver(measurements, kinematics="yes")
    bare = measurements.copy()
    bare.attrs = {}
    with pytest.raises(ValueError, match="flight condition"):
        identify_maneuver(bare)
    with pytest.raises(ValueError, match="at most 10 s"):
        identify_maneuver(measurements, maneuver={**measurements.attrs["maneuver"], "record_sec": 12.0})
    with pytest.raises(ValueError, match="unknown sensor grade"):
        simulate_experiment(0.5, 0.5, sensor_grade="avionics")


def test_a_bad_evaluation_rate_is_refused_before_any_work(monkeypatch, calm_both):
    monkeypatch.setattr(output_error_module, "trim", _no_work)
    monkeypatch.setattr(equations_module, "evaluate_states", _no_work)
    measurements = calm_both.measurements  # the research gyro: 40 Hz
    for rate, match in (
        (15.0, "must divide the pitch-rate gyro's 40 Hz"),
        (80.0, "must divide"),
        (0.0, "must be > 0"),
        (math.nan, "must be finite"),
    ):
        with pytest.raises(ValueError, match=match):
            identify_maneuver(measurements, evaluation_rate_hz=rate)
    with pytest.raises(ValueError, match="the output error flies at the model's rate"):
        identify_maneuver(measurements, method="output-error", evaluation_rate_hz=10.0)


def test_the_command_refuses_a_bad_evaluation_rate_before_the_flight(monkeypatch, capsys):
    monkeypatch.setattr(commands, "simulate_experiment", _no_work)
    monkeypatch.setattr(commands, "simulate_encounter", _no_work)
    for extra in (["--evaluation-rate-hz", "15"], ["--evaluation-rate-hz", "10", "--recursive"]):
        assert cli_main(["identify", *extra]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "--evaluation-rate-hz" in err[0], err  # the option, by its name


@pytest.mark.slow
@pytest.mark.parametrize(("wing", "tail"), [(0.0, 0.0), (0.7, 0.0), (0.7, 0.4)], ids=["clean", "wing", "both"])
def test_noise_free_calm_air_recovers_the_ice_flown(wing, tail):
    experiment = simulate_experiment(wing, tail, noise=False)
    result = identify_maneuver(experiment.measurements)
    assert isinstance(result, IdentificationResult)
    assert abs(result.wing.severity - wing) < 0.01 and abs(result.tail.severity - tail) < 0.01
    assert result.location == locate(wing, tail) and result.converged


@pytest.mark.slow
@pytest.mark.parametrize(("wing", "tail"), [(0.7, 0.4), (0.2, 0.9)])
def test_noise_free_equation_error_is_off_only_by_the_flights_alpha_dot_lag(wing, tail):
    # The equation error alone (what auto keeps in turbulence), noise-free in calm air, at
    # the gyro's full rate, 40 Hz, and at a quarter of it. The wing within the 0.02; the tail
    # within 0.03: JSBSim's flight computes alpha-dot from the previous step's accelerations
    # and an evaluation from the current ones (the flight's pitch acceleration differs from
    # the evaluation's by 0.37 %, 99.995 % of it explained by that one-step lag), which
    # moves the tail by a constant -0.022 (docs/identify-method.md, "Method").
    experiment = simulate_experiment(wing, tail, noise=False)
    for rate in (40.0, 10.0):
        result = identify_maneuver(experiment.measurements, method="equation-error", evaluation_rate_hz=rate)
        assert abs(result.wing.severity - wing) <= 0.02
        assert abs(result.tail.severity - tail) <= 0.03
        assert result.converged


@pytest.mark.slow
def test_identification_flights_sample_an_attitude_consistent_with_the_rates():
    # Physics: theta-dot = q cos(phi) - r sin(phi). With the identification flights'
    # integrators (flight.INTEGRATORS) the sampled pitch attitude's derivative is the sampled
    # rates' to 0.04 % (RMS over a 3-2-1-1); with JSBSim's rotational default, rectangular
    # Euler, it lags them half a step, 1.6 %, which the equation error read as a pitch gust.
    start = output_error_module.trimmed(experiment_module.IDENTIFICATION_CONDITION, (0.5, 0.5))[0]
    mismatch = {}
    for label, integrators in (("ours", dict(flight_module.INTEGRATORS)), ("euler", None)):
        if integrators is None:
            integrators = {name: 1.0 for name in flight_module.INTEGRATORS}
        flown = flight_module.fly(start, Maneuver().elevator_table(), 6.0, rate_hz=120, properties=integrators)
        theta, phi = np.radians(flown["theta_deg"].to_numpy()), np.radians(flown["phi_deg"].to_numpy())
        rate = flown["q_rad_sec"].to_numpy() * np.cos(phi) - flown["r_rad_sec"].to_numpy() * np.sin(phi)
        window = slice(60, 700)  # from before the input to after it
        error = np.gradient(theta, 1.0 / 120.0)[window] - rate[window]
        mismatch[label] = float(np.sqrt(np.mean(error**2)) / np.std(rate[window]))
    assert mismatch["ours"] < 0.002, mismatch
    assert mismatch["euler"] > 0.01, mismatch  # the check can tell the two apart


@pytest.mark.slow
def test_research_sensors_in_light_turbulence_errors_within_the_intervals():
    """Ten seeds at (0.7, 0.4): each surface within 2 sigma in at least 8, location right in at least 8."""
    wing, tail = 0.7, 0.4
    within, right = np.zeros(2), 0
    for seed in range(10):
        experiment = simulate_experiment(wing, tail, turbulence="light", sensor_grade="research", seed=seed)
        result = identify_maneuver(experiment.measurements)
        errors = np.abs(np.array(result.severities) - [wing, tail])
        within += errors <= 2.0 * np.array([result.wing.sigma, result.tail.sigma])
        right += result.location == locate(wing, tail)
    assert within.min() >= 8, within
    assert right >= 8, right


@pytest.mark.slow
def test_the_same_seed_gives_the_same_result_bit_for_bit():
    a = simulate_experiment(0.3, 0.6, turbulence="light", seed=4)
    b = simulate_experiment(0.3, 0.6, turbulence="light", seed=4)
    c = simulate_experiment(0.3, 0.6, turbulence="light", seed=5)
    assert a.measurements.equals(b.measurements) and a.truth.equals(b.truth)
    assert not a.truth.equals(c.truth)  # another seed, another turbulence
    ra = identify_maneuver(a.measurements, method="equation-error")
    rb = identify_maneuver(b.measurements, method="equation-error")
    # Everything but the provenance, which names each run's own temporary script.
    assert {k: v for k, v in ra.as_dict().items() if k != "provenance"} == {
        k: v for k, v in rb.as_dict().items() if k != "provenance"
    }
    assert ra.severities == rb.severities and ra.wing.sigma == rb.wing.sigma


def test_the_result_is_frozen_and_json_ready(calm_both):
    result = identify_maneuver(calm_both.measurements, method="output-error")
    with pytest.raises(AttributeError):
        result.location = "clean"
    with pytest.raises(TypeError):
        result.provenance["parameters"] = {}
    document = json.loads(json.dumps(result.as_dict()))
    assert document["method"] == "output-error" and document["provenance"]["parameters"]["method"] == "output-error"
    assert 0.0 <= result.wing.ci_low <= result.wing.severity <= result.wing.ci_high <= 1.0


@pytest.mark.parametrize(
    ("wing", "tail", "where"),
    [(0.0, 0.0, "clean"), (0.2, 0.1, "wing only"), (0.1, 0.5, "tail only"), (0.9, 0.2, "both")],
)
def test_location_classes(wing, tail, where):
    assert locate(wing, tail) == where


# --- the command ------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="pyicing")
    sub = parser.add_subparsers(dest="command", required=True)
    commands.register(sub)
    return parser


def test_the_command_follows_the_command_line_rule():
    """tests/test_cli_help.py's rule, on the identify parser (until cli.py adds it)."""
    parser = _parser()
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    command = action.choices["identify"]
    for a in cli_rule._visible(command):
        if not a.option_strings:
            continue
        assert a.help and a.help.strip()
        name = max(a.option_strings, key=len)
        if a.nargs != 0:
            text = cli_rule._rendered(command, a)
            assert "(default: " in text, text
            if a.default is not None and a.default is not False:
                assert f"(default: {cli_rule._typed(a.default)})" in text, text
        suffix = name.rsplit("-", 1)[-1]
        numeric = isinstance(a.default, int | float) and not isinstance(a.default, bool)
        if (cli_rule._takes_a_number(a) or numeric) and name not in cli_rule.COUNTS:
            assert suffix in cli_rule.UNIT_SUFFIXES, name
        if suffix in cli_rule.UNIT_SUFFIXES:
            assert cli_rule._takes_a_number(a), name


def test_the_command_refuses_a_bad_seed_in_one_line(capsys):
    with pytest.raises(SystemExit) as stop:
        _parser().parse_args(["identify", "--seed", "-1"])
    assert stop.value.code == 2 and capsys.readouterr().err.count("\n") == 1


@pytest.mark.parametrize(
    ("command", "seed"),
    [
        ("identify", "²"),  # str.isdigit takes a superscript two, int() does not
        ("identify-study", "²"),
        ("identify-study", str(2**32)),  # one above the study's MAX_SEED, 2**32 - 1
    ],
)
def test_both_seed_options_refuse_a_bad_seed_naming_the_option(capsys, command, seed):
    """'pyicing identify --seed ²' said "invalid literal for int() with base 10" after the
    flight had started, naming no option; both commands now parse --seed with one parser."""
    from pyicing.cli.main import build_parser

    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args([command, "--seed", seed])
    err = capsys.readouterr().err.strip()
    assert stop.value.code == 2 and "\n" not in err and "argument --seed:" in err and repr(seed) in err, err


def _strict_json(text: str):
    """JSON as the standard has it: Python's json.loads takes NaN and Infinity, JSON does not."""

    def refuse(constant):
        raise ValueError(f"{constant} is not JSON")

    return json.loads(text, parse_constant=refuse)


@pytest.mark.slow
def test_the_json_document_is_json_with_an_undefined_number_null(capsys):
    """Issue 20: 'pyicing identify --seed 3 --turbulence light --json' printed NaN (the
    envelope's first exit time of a flight that never left it), which no JSON parser takes.
    An undefined number is null, as in 'pyicing trim --json'."""
    assert cli_main(["identify", "--seed", "3", "--turbulence", "light", "--json"]) == 0
    envelope = _strict_json(capsys.readouterr().out)["truth"]["envelope"]
    assert envelope["status"] == "ok" and envelope["first_exit_time_sec"] is None  # never left: no exit time


def test_both_json_documents_go_through_one_strict_dump():
    """The --recursive document too (its json.dumps(default=...) was never called for a
    float NaN): every non-finite number is null, the rest unchanged."""
    from pyicing.identify import commands as identify_commands

    text = identify_commands._json({"delay_sec": math.nan, "times": [1.5, math.inf, -math.inf], "name": "wing"})
    assert _strict_json(text) == {"delay_sec": None, "times": [1.5, None, None], "name": "wing"}


@pytest.mark.slow
def test_the_command_prints_the_truth_and_the_estimate_as_json(capsys):
    args = _parser().parse_args(
        ["identify", "--wing-severity", "0.7", "--tail-severity", "0.4", "--noise-free", "--json"]
    )
    assert args.func(args) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["truth"]["wing_severity"] == 0.7 and document["truth"]["location"] == "both"
    assert abs(document["result"]["wing"]["severity"] - 0.7) < 0.01
    assert abs(document["result"]["tail"]["severity"] - 0.4) < 0.01
