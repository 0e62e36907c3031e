"""The output error's prediction flown in the trim's own model (issue 22, decision 3):
``flight.fly_trimmed`` against the script flight ``flight.fly`` it replaces (the same airplane, the
same inputs; not bit for bit, the tolerance from what differs), its subset of columns equal to the
full recorder's bit for bit, and ``auto`` leaving the output error's considered calibration errors
unflown where they cannot change what it keeps. Every reference is computed in the test.
"""

from __future__ import annotations

import numpy as np
import pytest

from pyicing.flight.inputs import ElevatorTable
from pyicing.flight.trim import TrimRequest
from pyicing.identify import Maneuver, identify_maneuver, simulate_experiment
from pyicing.identify import flight as flight_module
from pyicing.identify import maneuver as maneuver_module
from pyicing.identify import output_error as output_error_module
from pyicing.identify.output_error import OUTPUT_ERROR_CHANNELS, OutputError, trimmed_model

CONDITION = TrimRequest(altitude_ft=15000.0, airspeed_kts=125.0, weight_lbs=8000.0, cg_fraction=0.25, gamma_deg=0.0)
THETA = (0.3, 0.5)


@pytest.fixture(scope="module")
def both():
    """The same trim flown by the script (``fly``) and in the trim's model (``fly_trimmed``), 10 s, 40 Hz."""
    elevator = Maneuver().elevator_table()
    model, start, icing = trimmed_model(CONDITION, THETA)
    script = flight_module.fly(start, elevator, 10.0, icing, rate_hz=40.0)
    rows = flight_module.fly_trimmed(model, elevator, 10.0, rate_hz=40.0)
    return script, rows


def test_the_trimmed_flight_samples_the_script_flights_times_and_columns(both):
    script, rows = both
    assert rows.shape == (len(script), 1 + len(script.columns))
    assert np.array_equal(rows[:, 0], script.index.to_numpy())  # 0 .. 10 s inclusive, on 1/120 s
    assert script.index[-1] == 10.0


def test_the_trimmed_flight_agrees_with_the_script_flight_within_what_differs(both):
    # What differs: the script starts from the trim written to 9 decimals (trim.WRITTEN_DECIMALS:
    # 1e-9 deg, nothing at this scale) and from its first frame's alpha-dot, computed from no
    # previous acceleration (measured at t = 0: 7.7e-4 rad/s, a pitch acceleration of 3.6e-4
    # rad/s^2), where the trim's model starts with the alpha-dot its trim converged (~1e-16).
    # Measured on this flight: the rates, specific forces and alpha within 2.5e-4 of their
    # excursion, the pitch attitude 5e-4, the airspeed and altitude, which integrate the start's
    # difference, 1.5e-3. Held to 1e-3 and 5e-3: ten times less than the output error's residuals
    # in calm air with research sensors (their noise, 1-2 % of each excursion).
    script, rows = both
    flown = dict(zip(("time_sec", *script.columns), rows.T, strict=True))
    for column, tolerance in (
        ("q_rad_sec", 1e-3),
        ("nz_g", 1e-3),
        ("nx_g", 1e-3),
        ("alpha_deg", 1e-3),
        ("theta_deg", 5e-3),
        ("calibrated_airspeed_kts", 5e-3),
        ("altitude_ft", 5e-3),
    ):
        reference = script[column].to_numpy()
        excursion = np.ptp(reference)
        assert excursion > 0, column
        assert np.max(np.abs(flown[column] - reference)) <= tolerance * excursion, column
    # The elevator flown is the same input on the same trim elevator (its deg to 1e-6).
    assert np.max(np.abs(flown["elevator_deg"] - script["elevator_deg"].to_numpy())) < 1e-6


def test_the_trimmed_flight_starts_from_the_converged_alpha_dot_the_script_does_not():
    # The cause of the difference above, read from JSBSim: aero/alphadot-rad_sec at t = 0.
    seen = {}

    def controller(_recorder):
        def each_step(fdm):
            seen.setdefault("script", fdm["aero/alphadot-rad_sec"])

        return each_step

    model, start, icing = trimmed_model(CONDITION, THETA)
    flight_module.fly(start, None, 0.05, icing, rate_hz=40.0, controller=controller)
    # The trim's model as fly_trimmed starts it: the script's other <run> properties written, run_ic.
    elevator = Maneuver().elevator_table()
    for name, value in {**flight_module._script_run_properties(elevator), **flight_module.INTEGRATORS}.items():
        model.set(name, value)
    model.fdm.run_ic()
    assert abs(seen["script"]) > 1e-4  # the script's first frame (7.7e-4 rad/s measured)
    assert abs(model.get("aero/alphadot-rad_sec")) < 1e-9


def test_the_recorded_subset_equals_the_full_recorders_columns_bit_for_bit():
    elevator = Maneuver().elevator_table()
    full = flight_module.fly_trimmed(trimmed_model(CONDITION, THETA)[0], elevator, 10.0, rate_hz=40.0)
    some = flight_module.fly_trimmed(
        trimmed_model(CONDITION, THETA)[0], elevator, 10.0, rate_hz=40.0, captions=OUTPUT_ERROR_CHANNELS
    )
    names = ("time_sec", *flight_module.SENSED_COLUMNS, *(c for c, _ in flight_module.TRUTH))
    kept = [0, *(i for i, c in enumerate(names) if c in OUTPUT_ERROR_CHANNELS)]
    assert np.array_equal(some, full[:, kept])


def test_the_replay_in_step_order_writes_the_replays_own_values_bit_for_bit(monkeypatch):
    # The trimmed flight writes the replay's precomputed values in step order instead of looking
    # each up by the clock: the same doubles, so the same flight to the last bit (a ramp's rows
    # between table times included: a doublet with ramps off the 1/120 s grid).
    elevator = ElevatorTable((0.0, 1.0, 1.013, 2.0, 2.021, 3.0, 3.017, 10.0), (0, 0, 2.0, 2.0, -2.0, -2.0, 0, 0))
    model = trimmed_model(CONDITION, THETA)[0]
    model.fdm.run_ic()  # as fly_trimmed starts it: at t = 0, the step order's path taken
    assert not hasattr(flight_module._replay_in_step_order(model.fdm, elevator, 10.0), "precomputed")
    ordered = flight_module.fly_trimmed(model, elevator, 10.0, rate_hz=120.0)
    looked_up_replay = flight_module.replay_each_step
    monkeypatch.setattr(flight_module, "_replay_in_step_order", lambda _fdm, table, sec: looked_up_replay(table, sec))
    looked_up = flight_module.fly_trimmed(trimmed_model(CONDITION, THETA)[0], elevator, 10.0, rate_hz=120.0)
    assert np.array_equal(ordered, looked_up)
    names = ("time_sec", *flight_module.SENSED_COLUMNS)
    assert np.ptp(ordered[:, names.index("elevator_deg")]) > 3.0  # the doublet was flown


def test_the_replay_in_step_order_is_the_replay_itself_off_a_start_at_zero():
    class Clock:
        def __init__(self, t):
            self.t = t

        def get_sim_time(self):
            return self.t

        def get_delta_t(self):
            return flight_module.DT_S

    elevator = Maneuver().elevator_table()
    off = flight_module._replay_in_step_order(Clock(0.5), elevator, 10.0)
    assert hasattr(off, "precomputed")  # replay_each_step's, the clock read per step


def test_bad_input_to_the_trimmed_flight_is_refused_before_it_flies():
    model = trimmed_model(CONDITION, THETA)[0]
    elevator = Maneuver().elevator_table()
    with pytest.raises(ValueError, match="not on the 40 Hz grid"):
        flight_module.fly_trimmed(model, elevator, 10.01, rate_hz=40.0)
    with pytest.raises(ValueError, match="records no"):
        flight_module.fly_trimmed(model, elevator, 10.0, captions=("q_rad_sec", "yaw_deg"))
    with pytest.raises(ValueError, match="must divide"):
        flight_module.fly_trimmed(model, elevator, 10.0, rate_hz=7.0)


def test_a_prediction_writes_no_script_and_loads_one_model(monkeypatch):
    # On main each prediction wrote a script and reset file, linted it and loaded a second model
    # for the tab and a third for the script; now the trim's own model flies.
    experiment = simulate_experiment(0.3, 0.5, turbulence="none", seed=2, maneuver=Maneuver())
    oe = OutputError(experiment.measurements, experiment.condition, Maneuver().start_time_sec)

    def no_script(*_args, **_kwargs):
        raise AssertionError("a prediction wrote and ran a script")

    monkeypatch.setattr(flight_module, "fly_trim", no_script)
    loaded = []
    original = output_error_module.C208B

    def counted(*args, **kwargs):
        loaded.append(1)
        return original(*args, **kwargs)

    monkeypatch.setattr(output_error_module, "C208B", counted)
    predicted = oe.predict(THETA)
    assert len(loaded) == 1
    assert predicted.shape == oe.measured.shape and np.isfinite(predicted).all()
    # The estimator's later flights, and those of the estimators made from it, reset that model.
    (shifted,) = oe.considered_shifts([{"calibrated_airspeed_kts": 1.0}])
    oe.predict((0.6, 0.2))
    shifted(THETA)
    assert len(loaded) == 1


def test_a_flight_in_the_estimators_reset_model_is_a_new_models_to_round_off():
    # The reset (JSBSim's reset_to_initial_conditions) leaves of the flight before only round-off:
    # measured ~2e-12 in the flights' values (altitude, 15,000 ft: 1e-16 of it); held to 1e-9 of
    # each channel's excursion, far below any difference the estimator could see (its residuals
    # are 1e-2 of the excursions) and far above what the doubles' arithmetic leaves.
    experiment = simulate_experiment(0.3, 0.5, turbulence="none", seed=2, maneuver=Maneuver())
    start = Maneuver().start_time_sec
    reused = OutputError(experiment.measurements, experiment.condition, start)
    reused.predict((0.9, 0.1))  # another airplane flown first, and a shifted condition
    reused.considered_shifts([{"calibrated_airspeed_kts": 2.0}])[0]((0.9, 0.1))
    after = reused.predict(THETA)
    fresh = OutputError(experiment.measurements, experiment.condition, start).predict(THETA)
    excursion = np.nanmax(fresh, axis=0) - np.nanmin(fresh, axis=0)
    assert (np.abs(after - fresh).max(axis=0) <= 1e-9 * excursion).all()


@pytest.mark.slow
def test_the_estimate_is_its_calls_alone_bit_for_bit():
    # One model per estimator, made in the call: the same call gives the same result to the last
    # bit, again and after a call on another record (main's code loaded a model per flight).
    calm = simulate_experiment(0.4, 0.6, turbulence="none", sensor_grade="research", seed=3)
    other = simulate_experiment(0.8, 0.1, turbulence="none", sensor_grade="research", seed=4)

    def plain(r) -> dict:
        return {k: v for k, v in r.as_dict().items() if k != "provenance"}

    first = identify_maneuver(calm.measurements)
    assert first.method == "output-error"  # the flights were made (calm air: auto iterates it)
    again = identify_maneuver(calm.measurements)
    identify_maneuver(other.measurements)
    after = identify_maneuver(calm.measurements)
    assert plain(first) == plain(again) == plain(after)


@pytest.mark.slow
def test_auto_flies_no_considered_error_for_an_output_error_that_loses_without_them(monkeypatch):
    # The considered errors only add v v' to the output error's covariance, so an output error
    # whose larger sigma exceeds the equation error's without them loses with them too: auto
    # keeps the equation error, its result the equation error's own, and flies none of them
    # (main's code flew them). Light turbulence, where the output error is 5-17x worse
    # (tests/test_identify_auto.py), iterated here by a margin that lets every case through.
    light = simulate_experiment(0.4, 0.6, turbulence="light", sensor_grade="research", seed=3)
    monkeypatch.setattr(maneuver_module, "AUTO_MARGIN", 1e6)
    built = []
    original = OutputError.considered

    def counted(self, *args, **kwargs):
        built.append(1)
        return original(self, *args, **kwargs)

    monkeypatch.setattr(OutputError, "considered", counted)
    result = identify_maneuver(light.measurements)
    assert result.method == "equation-error" and not built
    assert "its considered calibration errors not flown" in result.message
    alone = identify_maneuver(light.measurements, method="equation-error")

    def kept(r) -> dict:
        return {k: v for k, v in r.as_dict().items() if k not in ("provenance", "message", "alternatives")}

    assert kept(result) == kept(alone)
    (other,) = result.alternatives
    assert other["method"] == "output-error"
    assert max(other["wing"]["sigma"], other["tail"]["sigma"]) > max(alone.wing.sigma, alone.tail.sigma)
