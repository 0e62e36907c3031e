"""The calibration's own intervals hold (issue 22: "make every interval you report hold where you
did not tune"): over clean segments flown on the model in light turbulence, the calibrated air-data
biases, clean-derivative factors and skews are off their truth by as much as their sigmas say.

The truth is what was flown: on the model every factor is 1 and every skew 0, and the biases are
the sensors' draws for the experiment's seed (``SensorSuite.bias_draws``), never the estimator's
output. The seeds (300-314) are neither the benchmark's development draws the variance factor was
measured on (seed 7) nor a held-out seed.
"""

from __future__ import annotations

import numpy as np
import pytest

from pyicing.identify import simulate_experiment
from pyicing.identify.calibration import calibrate
from pyicing.identify.experiment import seeds
from pyicing.identify.sensors import grade

SEEDS = range(300, 315)


@pytest.fixture(scope="module")
def squared_z():
    """z^2 of every calibrated quantity of 30 clean segments: each experiment's record (flown at
    no ice, so a clean segment of its own) and its baseline (another realization of the air and the
    noise, the same bias draws)."""
    suite = grade("research")
    out = []
    for seed in SEEDS:
        flown = simulate_experiment(0.0, 0.0, turbulence="light", seed=seed, baseline=True)
        biases = suite.bias_draws(seeds(seed)[0])
        for segment in (flown.measurements, flown.baseline):
            c = calibrate(segment)
            truth = [biases[ch] for ch in c.channels] + [1.0] * len(c.factors) + [0.0] * len(c.skews)
            value = list(c.biases) + list(c.values) + list(c.skew_sec)
            out.append((np.array(value) - np.array(truth)) ** 2 / np.diag(np.array(c.covariance)))
    return np.array(out)


def test_the_calibrations_intervals_hold_on_the_model(squared_z):
    # Were the sigmas right, the mean z^2 of the 270 (30 segments x 9 quantities) would be 1 with a
    # sampling spread measured on development seed 7 (blocks of 30 segments, the same flights and
    # sensors): 0.89-1.18 with the corrected covariance; main's covariance (the colored-residual
    # formula alone, docs/identify-accuracy.md) gave 1.26-1.64 on the same blocks, sigmas 12-28 %
    # small. So [0.75, 1.22]: main's code fails here (1.34; 0.95 with the correction), and a covariance
    # twice too wide (0.48) fails too.
    mean = float(squared_z.mean())
    assert 0.75 <= mean <= 1.22, mean
    # None of the 270 beyond 4.5 sigma (a normal's chance of any: 0.2 %).
    assert float(np.sqrt(squared_z.max())) < 4.5, np.sqrt(squared_z.max())
