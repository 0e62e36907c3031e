"""The record the recursive estimator reads: checked before any model is loaded, then its
channels interpolated onto the pitch-rate gyro's samples and smoothed
(:mod:`pyicing.identify.smoothing`), the pitch rate differentiated, and for each sample the
latest time any channel contributes to it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import smoothing
from .equation_error import EE_MEASURED
from .flight import SIM_RATE_HZ
from .sensors import checked_times
from .tuning import MIN_RECORD_SEC, Tuning

# The maneuver estimator's equation-error channels, and the lateral state the evaluations
# take (not the attitude: bank and flight path stay zero, see pyicing.identify.recursive).
MEASURED = (*EE_MEASURED, "p_rad_sec", "r_rad_sec", "beta_deg")
MIN_GYRO_RATE_HZ = 20.0  # the pitch acceleration is the gyro's derivative: below 20 Hz it misses the gusts


def checked(measurements: pd.DataFrame, tuning: Tuning) -> tuple[np.ndarray, dict[str, tuple[np.ndarray, np.ndarray]]]:
    """The gyro's sample times and each measured channel's (times, values); ValueError for
    a record too short, a channel missing, NaN or infinite samples where its rate says one
    is due, rates that do not divide 120 Hz or are irregular.

    Parameters
    ----------
    measurements : pandas.DataFrame
        The measured channels indexed by time (s), NaN between a channel's samples: at least
        :data:`MEASURED`.
    tuning : pyicing.identify.tuning.Tuning
        The estimator's settings: its update rate must divide the gyro's.

    Returns
    -------
    grid : numpy.ndarray
        The pitch-rate gyro's sample times, s.
    channels : dict
        Per channel of :data:`MEASURED`, its (times in s, values) where sampled.

    Raises
    ------
    ValueError
        As above, or a gyro slower than :data:`MIN_GYRO_RATE_HZ`, or an update rate that does
        not divide the gyro's.
    """
    times, steps = checked_times(measurements, MEASURED)
    span = float(times[-1] - times[0])
    if span < MIN_RECORD_SEC:
        raise ValueError(
            f"the measurements span {span:g} s: the recursive estimator needs at least {MIN_RECORD_SEC:g} s"
        )
    channels = {}
    for c in MEASURED:
        values = measurements[c].to_numpy(dtype=float)
        if np.isinf(values).any():
            raise ValueError(f"channel {c} has infinite samples")
        valid = np.isfinite(values)
        if valid.sum() < 2:
            raise ValueError(f"channel {c} has no samples")
        at = steps[valid]
        gaps = np.diff(at)
        every = int(gaps.min())
        if SIM_RATE_HZ % every:
            raise ValueError(
                f"channel {c} is sampled every {every}/{SIM_RATE_HZ} s: its rate must divide {SIM_RATE_HZ} Hz"
            )
        if at[0] - steps[0] >= every or steps[-1] - at[-1] >= every or np.any(gaps != every):
            bad = times[valid][1:][gaps != every]
            where = f" after t = {bad[0] - gaps[gaps != every][0] / SIM_RATE_HZ:g} s" if len(bad) else " at an end"
            raise ValueError(
                f"channel {c} misses samples (NaN where its {SIM_RATE_HZ / every:g} Hz rate has one){where}: "
                "fill or cut the record"
            )
        channels[c] = (times[valid], values[valid])
    gyro_rate = SIM_RATE_HZ / int(np.diff(np.round(channels["q_rad_sec"][0] * SIM_RATE_HZ)).min())
    if gyro_rate < MIN_GYRO_RATE_HZ:
        raise ValueError(
            f"the pitch-rate gyro is sampled at {gyro_rate:g} Hz: the estimator needs >= {MIN_GYRO_RATE_HZ:g} Hz"
        )
    ratio = gyro_rate / tuning.update_rate_hz
    if ratio < 1 or abs(ratio - round(ratio)) > 1e-9:
        raise ValueError(f"the update rate, {tuning.update_rate_hz:g} Hz, must divide the gyro's {gyro_rate:g} Hz")
    return channels["q_rad_sec"][0], channels


RATE_STENCIL = 2  # equations.rate_of's reach, in samples on each side


class Smoothed:
    """The measured channels on the gyro's samples, smoothed by the maneuver estimator's
    Savitzky-Golay filter (window SMOOTHING_SEC), and the pitch rate's derivative.

    Also, per sample, ``available``: the latest time any channel contributes to it.

    Parameters
    ----------
    grid : numpy.ndarray
        The pitch-rate gyro's sample times, s (:func:`checked`'s).
    channels : dict
        Per channel of :data:`MEASURED`, its (times in s, values) (:func:`checked`'s).
    """

    def __init__(self, grid: np.ndarray, channels: dict[str, tuple[np.ndarray, np.ndarray]]):
        # The gyro's period from its whole number of simulation steps (a median of the float
        # times' differences would depend on the record's length in its last bits).
        dt = int(np.min(np.diff(np.round(grid * SIM_RATE_HZ)))) / SIM_RATE_HZ
        window = smoothing.window_samples(dt)
        self.window, self.dt = window, dt
        smoother = smoothing.smoother(window)

        def smooth(name: str, derivative: int = 0) -> np.ndarray:
            at, values = channels[name]
            return smoother(np.interp(grid, at, values), dt, derivative)

        self.alpha_rad = np.radians(smooth("alpha_deg"))
        self.alphadot_vane = np.radians(smooth("alpha_deg", 1))
        self.q_rad_sec = smooth("q_rad_sec")
        self.p_rad_sec, self.r_rad_sec = smooth("p_rad_sec"), smooth("r_rad_sec")
        self.beta_rad = np.radians(smooth("beta_deg"))
        self.qdot = smooth("q_rad_sec", 1)
        self.cas = smooth("calibrated_airspeed_kts")
        self.altitude = smooth("altitude_ft")
        self.elevator = smooth("elevator_deg")
        self.nz, self.nx = smooth("nz_g"), smooth("nx_g")
        # The latest sample any channel contributes to a window centred at grid[k]: the
        # window's end, or the next sample of a slower channel (interpolated onto the grid).
        ends = grid + (window // 2 + RATE_STENCIL) * dt  # the rates' stencil reaches two smoothed samples on
        slowest = max(float(np.min(np.diff(at))) for at, _ in channels.values())
        self.available = ends + max(0.0, slowest - dt)
