"""Fewer model predictions in the maneuver estimator (issue 22, decision 3): the solver's
sensitivities kept to the end (``confirm=False``), a flight never flown twice, and the output
error's considered calibration errors from one change per calibrated quantity. Each test holds the
cheaper path against the computation it replaces or against an independent one, never against
stored numbers.
"""

from __future__ import annotations

import numpy as np
import pytest

from pyicing.identify import Maneuver, simulate_experiment, solver
from pyicing.identify import output_error as output_error_module
from pyicing.identify.calibration import DERIVATIVES, calibrate, considered_output_error
from pyicing.identify.equation_error import default_evaluation_rate_hz
from pyicing.identify.output_error import OutputError, considered_by_parameter
from pyicing.identify.result import flown_condition


def _affine_problem():
    """One channel, y = 0.3 + 2 wing - 1.5 tail + a little curvature, noise of 0.01 (seeded)."""
    rng = np.random.default_rng(5)
    t = np.linspace(0.0, 1.0, 200)
    basis = np.column_stack([np.sin(6 * t), np.cos(9 * t)])

    def predict(theta):
        w, s = theta
        return (0.3 + basis @ np.array([2.0 * w, -1.5 * s]) + 1e-3 * w * s)[:, None]

    truth = (0.4, 0.7)
    measured = predict(truth) + 0.01 * rng.normal(size=(200, 1))
    return predict, measured, basis


def test_sensitivities_kept_to_the_end_take_fewer_predictions_and_find_the_least_squares_estimate():
    # One channel: the concentrated likelihood's minimum is ordinary least squares with an
    # intercept (the bias projected out). The model is affine to 1e-3 (the 1e-3 w*s term), so
    # the chord's sensitivities find the estimate of the exact ones within the curvature's share
    # of a step (~1e-4 here, 1e-3 times the distance from the start): held to 5e-4. The
    # independent reference: numpy's least squares on the affine part.
    predict, measured, basis = _affine_problem()
    design = np.column_stack([np.ones(200), 2.0 * basis[:, 0], -1.5 * basis[:, 1]])
    reference = np.linalg.lstsq(design, measured[:, 0] - 0.3, rcond=None)[0][1:]
    kept = solver.solve(predict, measured, (0.5, 0.5), confirm=False)
    confirmed = solver.solve(predict, measured, (0.5, 0.5))
    assert np.allclose(kept.theta, reference, atol=5e-4), (kept.theta, reference)
    assert np.allclose(kept.theta, confirmed.theta, atol=5e-4)
    assert kept.evaluations < confirmed.evaluations  # the confirmation's two predictions not made
    assert kept.converged


@pytest.fixture(scope="module")
def calm():
    """Calm air, research sensors, wing 0.4, tail 0.6, the default maneuver and its baseline."""
    experiment = simulate_experiment(0.4, 0.6, turbulence="none", seed=3, baseline=True, maneuver=Maneuver())
    baseline = experiment.baseline
    calibration = calibrate(baseline, evaluation_rate_hz=default_evaluation_rate_hz(baseline), derivatives=DERIVATIVES)
    record = calibration.corrected(experiment.measurements)
    condition = calibration.corrected_condition(flown_condition(None, experiment.measurements.attrs))
    oe = OutputError(record, condition, Maneuver().start_time_sec, properties=calibration.properties())
    return calibration, record, oe


def test_a_flight_is_flown_once_and_a_shifted_airplane_flies_its_own(calm, monkeypatch):
    _, _, oe = calm
    oe = OutputError.__new__(OutputError)
    oe.__dict__.update({**calm[2].__dict__, "_flown": {}})
    flights = []
    original = output_error_module.fly_trimmed

    def counted(*args, **kwargs):
        flights.append(1)
        return original(*args, **kwargs)

    monkeypatch.setattr(output_error_module, "fly_trimmed", counted)
    first = oe.predict((0.4, 0.6))
    again = oe.predict((0.4, 0.6))
    assert len(flights) == 1 and np.array_equal(first, again)
    again[:] = 0.0  # a caller's change never reaches the flight kept
    assert np.array_equal(oe.predict((0.4, 0.6)), first)
    (shifted,) = oe.considered_shifts([{"calibrated_airspeed_kts": 1.0}])
    assert not np.array_equal(shifted((0.4, 0.6)), first)  # its own flight, not the kept one
    assert len(flights) == 2


def test_the_considered_calibration_errors_by_quantity_agree_with_the_joint_errors_flown(calm):
    # The joint errors are the columns of the calibration covariance's square root, each flown
    # (a secant over one sigma); by quantity they are the same errors made from one change per
    # quantity (linear in them). Their covariance added to the severities' must agree: the
    # model's curvature over one sigma (0.25 kt of 125, factors of 1 %) is a fraction of a
    # percent, and the trim's tolerance and round-off add noise to the smallest columns (measured
    # on this record: 0.2 % on the larger sigma, 0.4 % on the consider's part of each); held to
    # 1 % and 2 %. Six flights instead of eight.
    calibration, record, oe = calm
    theta = (0.4, 0.6)
    start = Maneuver().start_time_sec
    joint = considered_output_error(calibration, oe, record, start)
    by_quantity = considered_by_parameter(calibration, oe, record, start)
    assert len(joint) == len(by_quantity) == 8
    base = solver.solve(oe.predict, oe.measured, theta, confirm=False)
    with_joint = solver.solve(oe.predict, oe.measured, theta, confirm=False, consider=joint)
    flights = {"n": 0}
    original = output_error_module.fly_trimmed

    def counted(*args, **kwargs):
        flights["n"] += 1
        return original(*args, **kwargs)

    output_error_module.fly_trimmed = counted
    try:
        with_quantity = solver.solve(oe.predict, oe.measured, theta, confirm=False, consider=by_quantity)
    finally:
        output_error_module.fly_trimmed = original
    assert with_quantity.theta == with_joint.theta == base.theta  # the consider moves no estimate
    assert flights["n"] <= 6  # the airspeed's, four factors', the elevator skew's (the others re-time no input)

    def larger(s):
        return np.sqrt(max(s.covariance[0][0], s.covariance[1][1]))

    assert larger(with_quantity) == pytest.approx(larger(with_joint), rel=0.01)
    part = np.sqrt(np.diag(with_joint.covariance) - np.diag(base.covariance))
    part_by_quantity = np.sqrt(np.diag(with_quantity.covariance) - np.diag(base.covariance))
    assert np.allclose(part_by_quantity, part, rtol=0.02), (part_by_quantity, part)
