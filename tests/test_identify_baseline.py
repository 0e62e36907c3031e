"""What the maneuver estimator is given (pyicing.identify.experiment.crew_attrs): only what
a crew has, never the truth run's provenance or seeds.

Every expected value comes from the measurements or the experiment flown, never from the
estimator's own output.
"""

from __future__ import annotations

import json
from dataclasses import asdict

import numpy as np
import pytest

from pyicing.identify import identify_maneuver, simulate_experiment
from pyicing.identify.calibration import calibrate
from pyicing.identify.equation_error import EquationError
from pyicing.identify.experiment import IDENTIFICATION_CONDITION, crew_condition, seeds
from pyicing.identify.maneuver import Maneuver
from pyicing.identify.sensors import RESEARCH, Sensor, SensorSuite
from pyicing.identify.turbulence import RANDOM_SEED


@pytest.fixture(scope="module")
def light():
    """Research sensors, light turbulence, ice 0.6 / 0.3, seed 3."""
    return simulate_experiment(0.6, 0.3, turbulence="light", sensor_grade="research", seed=3)


def test_the_measurements_carry_only_what_a_crew_has(light):
    attrs = light.measurements.attrs
    assert set(attrs) == {"condition", "maneuver", "sensors"}
    text = json.dumps(attrs)
    # Nothing of the truth run: no turbulence seed, no property written to the truth's model.
    assert RANDOM_SEED not in text and "provenance" not in text
    assert f'"seed": {light.turbulence.seed}' not in text and light.turbulence.seed != 0


def test_an_encounter_carries_only_what_a_crew_has_too():
    # The recursive estimator's record (finding 6 holds for it as for the maneuver's).
    from pyicing.identify.encounter import CREW_CONDITION_SEC, simulate_encounter

    flight = simulate_encounter(6.0, turbulence="light", seed=4)
    attrs = flight.measurements.attrs
    assert set(attrs) == {"condition", "sensors"}
    text = json.dumps(attrs)
    assert RANDOM_SEED not in text and "provenance" not in text
    m = flight.measurements
    first = m.index.to_numpy() < CREW_CONDITION_SEC
    assert attrs["condition"]["airspeed_kts"] == pytest.approx(
        np.nanmean(m["calibrated_airspeed_kts"][first]), abs=1e-9
    )


def test_the_condition_is_the_measured_one_not_the_truth(light):
    m = light.measurements
    condition = m.attrs["condition"]
    before = m.index.to_numpy() < Maneuver().start_time_sec  # the steady part before the input
    # The mean of the measured samples, to round-off.
    assert condition["airspeed_kts"] == pytest.approx(np.nanmean(m["calibrated_airspeed_kts"][before]), abs=1e-9)
    assert condition["altitude_ft"] == pytest.approx(np.nanmean(m["altitude_ft"][before]), abs=1e-6)
    assert condition["airspeed_type"] == "calibrated"
    # The truth trimmed at exactly 125 KCAS: the measured mean differs by the pitot's bias,
    # the gusts and the noise (research: 0.3 kt bias RMS), never to 1e-6.
    assert abs(condition["airspeed_kts"] - IDENTIFICATION_CONDITION.airspeed_kts) > 1e-6
    # The load sheet's weight and CG are the truth's.
    assert condition["weight_lbs"] == light.condition.weight_lbs
    assert condition["cg_fraction"] == light.condition.cg_fraction


def test_an_estimate_is_unchanged_when_the_truth_is_scrubbed(light):
    # The attrs rebuilt from the crew's own knowledge alone: the same result, provenance included.
    scrubbed = light.measurements.copy()
    scrubbed.attrs = {
        "condition": asdict(crew_condition(scrubbed, Maneuver().start_time_sec, IDENTIFICATION_CONDITION)),
        "maneuver": Maneuver().as_dict(),
        "sensors": light.sensors.as_dict(),
    }
    given = identify_maneuver(light.measurements, method="equation-error")
    crew = identify_maneuver(scrubbed, method="equation-error")
    assert given.as_dict() == crew.as_dict()
    assert RANDOM_SEED not in json.dumps(given.as_dict())


# --- the in-flight calibration baseline (pyicing.identify.calibration) -----------------

# Research noise with a production-like airspeed bias (1.5 kt RMS): seed 3 draws -2.4 kt
# (asserted below), about 0.3 of apparent ice on both surfaces (docs/identify.md: 1 kt looks
# like 0.15-0.16 of ice).
BIASED = SensorSuite(
    "research, 1.5 kt airspeed bias",
    tuple(
        Sensor(s.channel, s.noise_rms, 1.5 if s.channel == "calibrated_airspeed_kts" else s.bias_rms, s.rate_hz, s.what)
        for s in RESEARCH.sensors
    ),
)


@pytest.fixture(scope="module")
def calm_baseline():
    """Calm air, ice 0.6 / 0.3, the biased suite, seed 3, with its calibration segment; one
    3-2-1-1 (the default when these tests were written). With the default two, the
    equation error's tail is 0.029 off at a sigma of 0.014 (2.1 sigma): in calm air its
    error is the noise in the measured states (errors in the variables), which more
    excitation does not shrink and the bound does not hold; ``auto`` keeps the output error
    there (docs/identify-accuracy.md)."""
    return simulate_experiment(0.6, 0.3, sensor_grade=BIASED, seed=3, baseline=True, maneuver=Maneuver("3-2-1-1"))


def test_the_baseline_is_flown_clean_with_the_same_biases_and_other_noise(calm_baseline):
    f = calm_baseline
    drawn = BIASED.bias_draws(seeds(3)[0])
    assert abs(drawn["calibrated_airspeed_kts"]) > 1.5  # the case is a hard one
    for frame, truth in ((f.measurements, f.truth), (f.baseline, f.baseline_truth)):
        error = frame["calibrated_airspeed_kts"] - truth["calibrated_airspeed_kts"].reindex(frame.index)
        # The mean error is the bias drawn, to the noise's 0.2 kt / sqrt(400) = 0.01 kt (5 sigma).
        assert float(error.mean()) == pytest.approx(drawn["calibrated_airspeed_kts"], abs=0.05)
    noise = f.baseline["q_rad_sec"] - f.baseline_truth["q_rad_sec"].reindex(f.baseline.index)
    icing = f.measurements["q_rad_sec"] - f.truth["q_rad_sec"].reindex(f.measurements.index)
    assert not np.allclose(noise.to_numpy(), icing.to_numpy())  # other noise
    assert f.baseline_truth.attrs["provenance"]["parameters"]["icing"]["wing"] == 0.0  # clean
    assert set(f.baseline.attrs) == {"condition", "maneuver", "sensors"}  # a crew's record too


def test_the_calibration_recovers_the_biases_drawn(calm_baseline):
    drawn = BIASED.bias_draws(seeds(3)[0])
    calibration = calibrate(calm_baseline.baseline)
    for channel in ("calibrated_airspeed_kts", "alpha_deg"):
        bias, sigma = calibration.biases[calibration.channels.index(channel)], calibration.sigma(channel)
        # Within 3 sigma of the draw, and the segment informs it: at least as much as the prior
        # (the bias RMS), so a posterior variance at most half the prior's, a sigma below 0.71 of
        # it. (Half the RMS before the calibration's data variance was measured 1.5 times the
        # formula's, docs/identify-accuracy.md: the airspeed's 0.49 of it then, 0.58 now.)
        assert abs(bias - drawn[channel]) <= 3.0 * sigma, (channel, bias, drawn[channel], sigma)
        assert sigma < np.sqrt(0.5) * BIASED.by_channel[channel].bias_rms


def test_the_ice_is_identified_against_the_baseline(calm_baseline):
    f = calm_baseline
    without = identify_maneuver(f.measurements, method="equation-error")
    against = identify_maneuver(f.measurements, method="equation-error", baseline=f.baseline)
    truth = np.array([0.6, 0.3])
    # -2.4 kt of airspeed bias is about 0.35 of severity on both surfaces: the estimate off by
    # more than 0.15 on one; against the baseline, within the research noise's 0.05 and 2 sigma.
    assert np.abs(np.array(without.severities) - truth).max() > 0.15
    errors = np.abs(np.array(against.severities) - truth)
    assert errors.max() < 0.05
    assert (errors <= 2.0 * np.array([against.wing.sigma, against.tail.sigma])).all()
    assert list(against.provenance["parameters"]["calibration"]["channels"]) == ["calibrated_airspeed_kts", "alpha_deg"]


def test_every_considered_bias_is_its_own(light):
    # Each considered prediction is the state shifted by its own bias, and the plain
    # prediction is unchanged after them (the evaluations' cache never returns another state's).
    ee = EquationError(light.measurements, IDENTIFICATION_CONDITION, pitch_gust=False)
    theta = (0.5, 0.5)
    plain = ee.predict(theta).copy()
    airspeed, alpha = ee.considered({"calibrated_airspeed_kts": 0.3, "alpha_deg": 0.1})
    shifted_v, shifted_a = airspeed(theta), alpha(theta)
    assert not np.allclose(shifted_v, shifted_a) and not np.allclose(shifted_a, plain)
    # (Re-evaluated, JSBSim's state carries 1e-4 of the last evaluation; the shift moves it 100x more.)
    assert np.abs(ee.predict(theta) - plain).max() < 0.01 * np.abs(shifted_a - plain).max()


def test_a_bad_baseline_is_refused_in_one_line(light):
    with pytest.raises(ValueError, match="baseline must be a measurement DataFrame") as err:
        identify_maneuver(light.measurements, baseline="yes")
    assert "\n" not in str(err.value)
    with pytest.raises(ValueError, match="baseline must be True or False"):
        simulate_experiment(0.1, 0.1, baseline="yes")


def test_the_command_identifies_against_the_baseline(capsys):
    from pyicing.cli.main import main as cli_main

    args = ["identify", "--wing-severity", "0.6", "--tail-severity", "0.3", "--turbulence", "light", "--seed", "3"]
    assert cli_main([*args, "--baseline", "--json"]) == 0
    calibrated = json.loads(capsys.readouterr().out)
    assert calibrated["result"]["provenance"]["parameters"]["calibration"] is not None
    assert cli_main([*args, "--json"]) == 0
    plain = json.loads(capsys.readouterr().out)
    assert plain["result"]["provenance"]["parameters"]["calibration"] is None
    # Against the baseline the biases are estimated, not merely considered at the grade's
    # RMS, so the severities differ from the plain fit's.
    assert calibrated["result"]["wing"]["severity"] != plain["result"]["wing"]["severity"]


def test_the_recursive_command_flies_probes_against_a_baseline(capsys):
    # Refused before (the in-flight estimator had no baseline): now the estimate the probes
    # were decided on is the one against the clean segment's calibration.
    from pyicing.cli.main import main as cli_main

    argv = ["identify", "--recursive", "--baseline", "--probes", "--duration-sec", "30", "--turbulence", "none"]
    assert cli_main([*argv, "--noise-free", "--wing-severity", "0", "--tail-severity", "0", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["probes"]  # the tail starts flagged: a probe at the first decision
    assert document["result"]["provenance"]["calibration"] is not None


@pytest.mark.slow
def test_the_recursive_command_flies_the_baseline_and_identifies_against_it(capsys):
    """``--recursive --baseline``: the clean 3-2-1-1 flown before the encounter calibrates
    the record (simulate_encounter(baseline=True)); the result says so. The research grade's
    bias spreads (pyicing/identify/sensors.py: airspeed 0.3 kt, vane 0.10 deg RMS) bound the
    estimated biases at 5 sigma; without the option there is no calibration at all."""
    from pyicing.cli.main import main as cli_main

    args = ["identify", "--recursive", "--duration-sec", "30", "--json"]
    assert cli_main([*args, "--baseline"]) == 0
    calibration = json.loads(capsys.readouterr().out)["result"]["provenance"]["calibration"]
    assert calibration["channels"] == ["calibrated_airspeed_kts", "alpha_deg"]
    airspeed_bias_kts, vane_bias_deg = calibration["biases"]
    assert abs(airspeed_bias_kts) < 5 * 0.3 and abs(vane_bias_deg) < 5 * 0.10
    assert cli_main(args) == 0
    assert json.loads(capsys.readouterr().out)["result"]["provenance"].get("calibration") is None
