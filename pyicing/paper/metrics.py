"""Measures of a flown climb, each defined once (the report and the studies share them)."""

from __future__ import annotations

import numpy as np

from ..core.units import FPS_TO_FPM

# "Initial rate of climb" (the paper's 210 ft/min clean): the mean over this window, once
# the airplane has settled from its trim and before the climb has gained much height.
INITIAL_WINDOW_SEC = (30.0, 60.0)
# "after 690 s" (Section VI): the paper's final rate of climb.
FINAL_AFTER_SEC = 690.0


def initial_rate_of_climb_fpm(time_sec, rate_of_climb_fps) -> float:
    """Mean rate of climb over :data:`INITIAL_WINDOW_SEC`; a run that ends before the
    window closes gives the mean over its last second (a shortened run, for checks).

    Parameters
    ----------
    time_sec : array_like
        Time of each sample, s.
    rate_of_climb_fps : array_like
        Rate of climb of each sample, ft/s.

    Returns
    -------
    float
        The mean rate of climb, ft/min.
    """
    t = np.asarray(time_sec, dtype=float)
    roc = np.asarray(rate_of_climb_fps, dtype=float)
    lo, hi = INITIAL_WINDOW_SEC
    window = (t >= lo) & (t <= hi)
    if not window.any():
        window = t >= t[-1] - 1.0
    return float(np.mean(roc[window]) * FPS_TO_FPM)


def final_rate_of_climb_fpm(time_sec, rate_of_climb_fps) -> float:
    """Mean rate of climb from :data:`FINAL_AFTER_SEC` to the end (NaN for a shorter run).

    Parameters
    ----------
    time_sec : array_like
        Time of each sample, s.
    rate_of_climb_fps : array_like
        Rate of climb of each sample, ft/s.

    Returns
    -------
    float
        The mean rate of climb, ft/min; NaN if the run ends before :data:`FINAL_AFTER_SEC`.
    """
    t = np.asarray(time_sec, dtype=float)
    roc = np.asarray(rate_of_climb_fps, dtype=float)
    after = t >= FINAL_AFTER_SEC - 1e-9
    return float(np.mean(roc[after]) * FPS_TO_FPM) if after.any() else float("nan")
