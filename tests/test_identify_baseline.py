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
from pyicing.identify.experiment import IDENTIFICATION_CONDITION, crew_condition
from pyicing.identify.maneuver import Maneuver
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
        "condition": asdict(crew_condition(scrubbed, Maneuver(), IDENTIFICATION_CONDITION)),
        "maneuver": Maneuver().as_dict(),
        "sensors": light.sensors.as_dict(),
    }
    given = identify_maneuver(light.measurements, method="equation-error")
    crew = identify_maneuver(scrubbed, method="equation-error")
    assert given.as_dict() == crew.as_dict()
    assert RANDOM_SEED not in json.dumps(given.as_dict())
