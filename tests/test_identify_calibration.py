"""The calibration baseline of the clean airplane (pyicing.identify.calibration): the air-data
biases, the clean derivatives' factors and the channels' time skews, estimated jointly on a
segment flown clean, and the ice identified against them.

Every expected value is the truth flown (the truth model's factors, the latencies drawn),
never the estimator's own output; each tolerance is argued where it is used.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from pyicing.identify import identify_maneuver, simulate_experiment
from pyicing.identify.calibration import (
    DERIVATIVES,
    SKEWS,
    Calibration,
    advanced,
    calibrate,
    factor_property,
)
from pyicing.identify.equation_error import EquationError
from pyicing.identify.experiment import IDENTIFICATION_CONDITION
from pyicing.identify.model_error import CG, WEIGHT, ModelUncertainty
from pyicing.identify.truth_model import LONGITUDINAL, SPREADS, TruthModel, delayed

# A truth airplane whose clean lift slope is 8 % high and pitch stiffness 7 % low, both
# within the stated 10 % (truth_model.SPREADS), everything else the model's; sensors at the
# CG, no latency: what differs is the clean derivatives alone.
KNOWN = TruthModel(clean={"CLalpha": 1.08, "Cmalpha": 0.93})
ICE = (0.3, 0.5)


@pytest.fixture(scope="module")
def noise_free():
    """Calm air, no sensor noise or bias, the known truth airplane, with its baseline."""
    return simulate_experiment(*ICE, noise=False, truth_model=KNOWN, baseline=True)


@pytest.fixture(scope="module")
def calm():
    """Calm air, research sensors (noise and biases, seed 5), the known truth airplane."""
    return simulate_experiment(*ICE, seed=5, truth_model=KNOWN, baseline=True)


def _factor(calibration: Calibration, derivative: str) -> tuple[float, float]:
    name = factor_property(derivative)
    return calibration.values[calibration.factors.index(name)], calibration.sigma(name)


def test_the_noise_free_calibration_recovers_the_factors_flown(noise_free):
    c = calibrate(noise_free.baseline)
    assert c.converged, c.message
    # Noise-free and calm the only error is the equation error's own approximation (the
    # smoothing of the states, the finite alpha-dot iterations); 0.5 % of a factor is a
    # twentieth of its stated spread and 0.05 of full ice on it (Table 1's factors are about
    # -0.1): the prior's mean (1) lies 16 and 14 tolerances away, so an uninformed factor, or
    # one the XML does not apply, fails.
    for derivative, flown in (("CLalpha", 1.08), ("Cmalpha", 0.93)):
        assert _factor(c, derivative)[0] == pytest.approx(flown, abs=0.005), derivative
    # The ones flown at 1 stay there, to the same tolerance.
    for derivative in ("Cmq", "Cmde"):
        assert _factor(c, derivative)[0] == pytest.approx(1.0, abs=0.005), derivative


def test_the_noisy_calibration_is_within_its_sigma_and_informed(calm):
    c = calibrate(calm.baseline)
    for derivative, flown in (("CLalpha", 1.08), ("Cmalpha", 0.93), ("Cmq", 1.0), ("Cmde", 1.0)):
        value, sigma = _factor(c, derivative)
        # Within 3 of its own sigma of the truth (a 0.3 % chance each, were the sigma right) ...
        assert abs(value - flown) <= 3.0 * sigma, (derivative, value, sigma)
        # ... and informed: a sigma below half its prior's (the stated half-width / sqrt(3)).
        assert sigma < 0.5 * SPREADS[derivative] / np.sqrt(3.0), derivative


def test_the_skews_drawn_are_recovered():
    # Latencies of the three calibrated channels alone (the model's airplane, sensors at the
    # CG), calm air, no noise: their skews to the gyro and to every other channel are their
    # latencies. The prior's sigma is 20 ms * sqrt(2 / 12) = 8.2 ms; a millisecond is an
    # eighth of it and a twenty-fifth of a research sensor's 40 Hz sample.
    latency = {"alpha_deg": 0.014, "nz_g": 0.006, "elevator_deg": 0.009}
    f = simulate_experiment(0.0, 0.0, noise=False, truth_model=TruthModel(latency_sec=latency), baseline=True)
    c = calibrate(f.baseline)
    assert c.skews == SKEWS
    for channel, skew in zip(c.skews, c.skew_sec, strict=True):
        assert skew == pytest.approx(latency[channel], abs=0.001), channel


def test_main_is_confidently_wrong_where_the_calibrated_model_is_not(calm):
    truth = np.array(ICE)
    # main's baseline: the air-data biases alone against the model's derivatives.
    air_data = identify_maneuver(
        calm.measurements, method="equation-error", baseline=calibrate(calm.baseline, derivatives=(), skews=())
    )
    errors, sigmas = np.abs(np.array(air_data.severities) - truth), np.array([air_data.wing.sigma, air_data.tail.sigma])
    wrong = (errors > 3.0 * sigmas) & (sigmas <= 0.1)
    assert wrong.any(), (air_data.severities, sigmas)  # identifiable and more than 3 sigma off
    joint = identify_maneuver(calm.measurements, method="equation-error", baseline=calm.baseline)
    errors, sigmas = np.abs(np.array(joint.severities) - truth), np.array([joint.wing.sigma, joint.tail.sigma])
    assert (errors <= 3.0 * sigmas).all(), (joint.severities, sigmas)
    recorded = joint.provenance["parameters"]["calibration"]
    assert list(recorded["factors"]) == [factor_property(d) for d in DERIVATIVES]
    assert set(recorded["by_factor"]) == set(recorded["factors"]) and list(recorded["skews"]) == list(SKEWS)


def test_the_estimators_fly_the_factors_as_jsbsim_properties(noise_free):
    # The output error given the truth's factors, at the truth's ice, flies the truth's
    # noise-free flight (the same XML, trim and integrator): its residual is the start's alone,
    # the prediction from the trim's own state and the truth from its script's first frame
    # (1.6e-4 g of nz measured, tests/test_identify_speed_trimmed.py; round-off when both flew
    # the script), held to 5e-4; without them it is the 8 % lift slope's (0.088 g measured).
    from pyicing.identify.output_error import OutputError

    m = noise_free.measurements
    properties = {factor_property(k): v for k, v in KNOWN.clean.items()}
    given = OutputError(m, IDENTIFICATION_CONDITION, 1.0, properties=properties)
    nominal = OutputError(m, IDENTIFICATION_CONDITION, 1.0)
    nz = given.measured[:, 1]
    valid = np.isfinite(nz)
    off_given = np.abs(given.predict(ICE)[:, 1][valid] - nz[valid]).max()
    off_nominal = np.abs(nominal.predict(ICE)[:, 1][valid] - nz[valid]).max()
    assert off_given < 5e-4 < 1e-2 < off_nominal, (off_given, off_nominal)
    # The equation error likewise: the model's lift with the factor is the factor's larger.
    ee = EquationError(m, IDENTIFICATION_CONDITION, pitch_gust=False, properties=properties)
    plain = EquationError(m, IDENTIFICATION_CONDITION, pitch_gust=False)
    with_factor, without = ee.predict(ICE)[:, 0], plain.predict(ICE)[:, 0]
    assert np.abs(with_factor - ee.measured[:, 0]).max() < np.abs(without - ee.measured[:, 0]).max()


def test_advanced_undoes_a_latency():
    # A smooth signal (0.7 and 2.1 Hz, the maneuver's band) delayed by 12.5 ms at 120 Hz, then
    # advanced by the same time, is itself away from the ends. The tolerance is the delay's own
    # error: delayed() interpolates linearly, which is off by at most h^2 |f''| / 8 (h = 1/120 s,
    # |f''| <= (2 pi 0.7)^2 + 0.3 (2 pi 2.1)^2 = 71.6: 6.2e-4); the band-limited advance adds
    # nothing comparable (linear interpolation at both ends, before 24 December 2026, doubles the
    # error: 1.2e-3). This holds the inverse, the next test the noise.
    t = np.arange(0, 10.0, 1 / 120)
    signal = 0.5 + np.sin(2 * np.pi * 0.7 * t) + 0.3 * np.sin(2 * np.pi * 2.1 * t + 1.0)
    frame = pd.DataFrame({"alpha_deg": signal}, index=pd.Index(t, name="time_sec"))
    back = advanced(delayed(frame, {"alpha_deg": 0.0125}), {"alpha_deg": 0.0125})
    inside = (t > 0.1) & (t < t[-1] - 0.1)
    bound = (1 / 120) ** 2 * ((2 * np.pi * 0.7) ** 2 + 0.3 * (2 * np.pi * 2.1) ** 2) / 8
    assert np.abs(back["alpha_deg"][inside] - signal[inside]).max() < 1.5 * bound
    # A line, the first sample held before the start as delayed() does, comes back to 3e-4 deg
    # (the held sample's kink, 0.025 deg, rings at a few per cent of itself 6 samples away).
    line = pd.DataFrame({"alpha_deg": 0.5 + 2.0 * t[:240]}, index=pd.Index(t[:240], name="time_sec"))
    back = advanced(delayed(line, {"alpha_deg": 0.0125}), {"alpha_deg": 0.0125})
    inside = (t[:240] > 0.05) & (t[:240] < t[239] - 0.05)
    assert np.abs(back["alpha_deg"][inside] - line["alpha_deg"][inside]).max() < 3e-4


def test_advanced_keeps_the_noise():
    # A calibrated skew must align the channels, never smooth their noise: advancing white noise
    # by a fraction of its sample step keeps its variance (an all-pass shift). Linear
    # interpolation at half a step averages two samples and leaves (1/2)^2 + (1/2)^2 = 0.5 of it
    # (0.82 at a tenth of a step, 2.5 ms of the research grade's 40 Hz): a fit then lowers its cost
    # by smoothing the vane's and accelerometer's noise, and the on-model skews (truly 0) came
    # out at 2-3 ms, 3 of their sigmas (development seed 7, case 9). Exact here but for the
    # Nyquist bin (one of 2001) and the end line's noise: 1 % is a hundred times those.
    t = np.arange(0, 100.0, 1 / 40)
    noise = np.random.default_rng(7).normal(0.0, 0.05, len(t))
    frame = pd.DataFrame({"alpha_deg": noise}, index=pd.Index(t, name="time_sec"))
    for skew in (0.0025, 0.0125):
        moved = advanced(frame, {"alpha_deg": skew})["alpha_deg"].to_numpy()
        assert np.var(moved) == pytest.approx(np.var(noise), rel=0.01)


def test_what_the_baseline_leaves_uncertain(calm):
    c = calibrate(calm.baseline, derivatives=("CLalpha", "Cmalpha"), skews=())
    left = ModelUncertainty.stated().calibrated(c)
    # The calibrated factors and the loading (absorbed by them) go; the uncalibrated
    # derivatives and every ice factor stay.
    assert factor_property("CLalpha") not in left.sigmas and WEIGHT not in left.sigmas and CG not in left.sigmas
    kept = {factor_property(k) for k in LONGITUDINAL if k not in ("CLalpha", "Cmalpha")}
    assert kept <= set(left.sigmas)
    assert {k for k in left.sigmas if k.startswith("icing/f-ice/")} == {
        k for k in ModelUncertainty.stated().sigmas if k.startswith("icing/f-ice/")
    }
    # The air-data calibration alone calibrates nothing of the model.
    alone = calibrate(calm.baseline, derivatives=(), skews=())
    assert ModelUncertainty.stated().calibrated(alone).sigmas == ModelUncertainty.stated().sigmas


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"derivatives": ("CYbeta",)}, "derivatives must be distinct names of CLalpha"),
        ({"derivatives": "CLalpha"}, "derivatives must be a tuple of names"),
        ({"derivatives": ("CLalpha", "CLalpha")}, "a name twice"),
        ({"skews": ("q_rad_sec",)}, "skews must be distinct names"),
    ],
)
def test_bad_calibration_inputs_are_refused_in_one_line(calm, kwargs, message):
    with pytest.raises(ValueError, match=message) as info:
        calibrate(calm.baseline, **kwargs)
    assert "\n" not in str(info.value)


def test_a_shift_of_something_not_calibrated_is_refused(calm):
    c = calibrate(calm.baseline, derivatives=(), skews=())
    with pytest.raises(ValueError, match="the calibration has no") as info:
        c.shifts(("aero/uncertainty/k-CLalpha",))
    assert "\n" not in str(info.value)
    ee = EquationError(calm.measurements, IDENTIFICATION_CONDITION, pitch_gust=False)
    with pytest.raises(ValueError, match="neither air data nor a property"):
        ee.considered_shifts([{"aero/uncertainty/k-Cmq": 0.01}])


def test_the_factors_absorb_a_weight_off_the_load_sheet():
    # Noise-free, calm: the airplane 1 % heavier than the load sheet, in both segments (the
    # stated assumption). Against the air-data calibration alone the 1 % of lift the model
    # lacks is read as ice (it is a tenth of full ice's 10 % lift loss, a few hundredths of
    # severity); the calibrated factors absorb it to first order (the lift over the weight
    # is what the lift slope's factor scales): what is left of the weight's effect is a
    # small part of it (a quarter allows the equation error's own approximation, which
    # differs between two flights by a few thousandths).
    def errors(truth_model, **kwargs):
        f = simulate_experiment(*ICE, noise=False, truth_model=truth_model, baseline=True)
        c = calibrate(f.baseline, **kwargs)
        r = identify_maneuver(f.measurements, method="equation-error", baseline=c)
        return np.array(r.severities) - np.array(ICE)

    heavy, nominal = TruthModel(weight_factor=1.01), TruthModel()
    air_data = np.abs(errors(heavy, derivatives=(), skews=()) - errors(nominal, derivatives=(), skews=())).max()
    assert air_data > 0.02  # the weight read as ice without the factors
    assert np.abs(errors(heavy) - errors(nominal)).max() < 0.25 * air_data
