"""Sensors off the CG, and their readings moved back to it (pyicing.identify.installation).

The expected values are hand calculations of rigid-body kinematics (a vane ahead of the CG
in a steady pitch rate, an accelerometer below it in a steady pitch rate), independent of
the module's vector form.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from pyicing.core.units import G_FTPS2, KTS_TO_FPS
from pyicing.identify.installation import Installation, to_cg, true_airspeed_fps
from pyicing.identify.truth_model import at_sensors


def _steady(q_rad_sec: float, n: int = 41, dt: float = 0.025, kcas: float = 125.0, altitude_ft: float = 0.0):
    t = np.arange(n) * dt
    return pd.DataFrame(
        {
            "p_rad_sec": 0.0,
            "q_rad_sec": q_rad_sec,
            "r_rad_sec": 0.0,
            "nx_g": 0.05,
            "nz_g": 1.0,
            "alpha_deg": 3.0,
            "beta_deg": 0.0,
            "calibrated_airspeed_kts": kcas,
            "altitude_ft": altitude_ft,
        },
        index=pd.Index(t, name="time_sec"),
    )


def test_a_vane_ahead_of_the_cg_reads_less_alpha_in_a_pull_up():
    # At sea level true = calibrated: V = 125 kn. A vane 10 ft ahead in q = 0.1 rad/s sees the
    # local flow q x = 1 ft/s more from above: alpha - atan(1 / V), small-angle.
    frame = _steady(0.1)
    speed = 125.0 * KTS_TO_FPS
    moved = at_sensors(frame, (10.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    expected = 3.0 - math.degrees(0.1 * 10.0 / speed)
    assert moved["alpha_deg"].to_numpy() == pytest.approx(expected, abs=1e-12)
    assert to_cg(moved, Installation((10.0, 0.0, 0.0)))["alpha_deg"].to_numpy() == pytest.approx(3.0, abs=1e-12)


def test_an_accelerometer_below_the_cg_senses_the_centripetal_acceleration():
    # 1 ft below the CG (z down) in a steady q: it moves on a circle about the CG, its
    # acceleration q^2 * 1 ft toward the CG (up), so it senses nz + q^2 / g; nx unchanged.
    frame = _steady(0.2)
    moved = at_sensors(frame, (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    assert moved["nz_g"].to_numpy() == pytest.approx(1.0 + 0.2**2 / G_FTPS2, abs=1e-12)
    assert moved["nx_g"].to_numpy() == pytest.approx(0.05, abs=1e-12)
    back = to_cg(moved, Installation(accelerometer_position_ft=(0.0, 0.0, 1.0)))
    assert back["nz_g"].to_numpy() == pytest.approx(1.0, abs=1e-12)


def test_true_airspeed_follows_the_standard_atmosphere():
    # ISA at 15,000 ft: density ratio 0.6295 (U.S. Standard Atmosphere 1976 tables), so
    # true = calibrated / sqrt(0.6295) to the 0.1 % the table's 4 digits allow.
    assert true_airspeed_fps(125.0, 15000.0) == pytest.approx(125.0 * KTS_TO_FPS / math.sqrt(0.6295), rel=1e-3)


def test_each_channel_is_moved_on_its_own_samples():
    # A production-like record: gyros at 20 Hz, the vane at 10 Hz, on a 40 Hz index. The
    # NaN pattern is kept, and a 10 Hz alpha sample is corrected with the rates at its time.
    t = np.arange(0, 2.0 + 1e-9, 0.025)
    q = 0.05 * np.sin(2 * math.pi * 0.5 * t)
    frame = pd.DataFrame(
        {
            "p_rad_sec": 0.0,
            "q_rad_sec": q,
            "r_rad_sec": 0.0,
            "nx_g": 0.0,
            "nz_g": 1.0,
            "alpha_deg": 2.0,
            "beta_deg": 0.0,
            "calibrated_airspeed_kts": 125.0,
            "altitude_ft": 0.0,
        },
        index=pd.Index(t, name="time_sec"),
    )
    steps = np.round(t / 0.025).astype(int)
    for channel in ("p_rad_sec", "q_rad_sec", "r_rad_sec"):
        frame.loc[steps % 2 != 0, channel] = np.nan  # 20 Hz
    frame.loc[steps % 4 != 0, "alpha_deg"] = np.nan  # 10 Hz
    back = to_cg(frame, Installation((10.0, 0.0, 0.0)))
    assert (back["alpha_deg"].isna() == frame["alpha_deg"].isna()).all()
    kept = frame["alpha_deg"].notna().to_numpy()
    expected = 2.0 + np.degrees(q[kept] * 10.0 / (125.0 * KTS_TO_FPS))  # the gyro sampled at those times
    assert back["alpha_deg"].to_numpy()[kept] == pytest.approx(expected, abs=1e-12)


def test_sensors_at_the_cg_leave_the_record_as_it_is():
    frame = _steady(0.1)
    assert to_cg(frame, Installation()).equals(frame)
    assert Installation.from_attrs({}).at_cg


@pytest.mark.parametrize("bad", [(1.0, 2.0), (0.0, math.nan, 0.0), ("a", 0.0, 0.0)])
def test_a_bad_position_is_refused(bad):
    with pytest.raises(ValueError, match="vane_position_ft"):
        Installation(vane_position_ft=bad)


def test_the_recursive_estimator_moves_an_off_cg_record_to_the_cg():
    # The wiring: the record's installation is honoured (moved with to_cg before the filter),
    # so the same record read as if its sensors sat at the CG gives another history.
    from pyicing.identify import identify_recursive
    from pyicing.identify.encounter import simulate_encounter
    from pyicing.identify.truth_model import TruthModel

    flight = simulate_encounter(35.0, turbulence="light", seed=2, truth_model=TruthModel.draw(2, spread=0.0))
    assert "installation" in flight.measurements.attrs
    moved = identify_recursive(flight.measurements).history
    as_if_at_cg = flight.measurements.copy()
    as_if_at_cg.attrs = {k: v for k, v in flight.measurements.attrs.items() if k != "installation"}
    unmoved = identify_recursive(as_if_at_cg).history
    assert not moved["wing_severity"].equals(unmoved["wing_severity"])
    at_cg = to_cg(flight.measurements, Installation.from_attrs(flight.measurements.attrs))
    at_cg.attrs = as_if_at_cg.attrs
    assert identify_recursive(at_cg).history["wing_severity"].equals(moved["wing_severity"])
