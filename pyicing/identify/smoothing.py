"""The Savitzky-Golay filter both equation errors read the measurements through (the
maneuver estimator's and the recursive estimator's): its window, and a channel smoothed
or differentiated (the derivative that of the smoothed signal,
:func:`pyicing.identify.equations.rate_of`)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.signal import savgol_filter

from . import equations

SMOOTHING_SEC = 0.2  # the filter's window (2-3 Hz: the maneuver's band)


def window_samples(dt: float) -> int:
    """The window in samples at a sample period ``dt``: :data:`SMOOTHING_SEC`, odd, at least 5.

    Parameters
    ----------
    dt : float
        The sample period, s.

    Returns
    -------
    int
        The window's length in samples (odd, at least 5).
    """
    return max(5, round(SMOOTHING_SEC / dt) // 2 * 2 + 1)


def smoother(window: int) -> Callable[..., np.ndarray]:
    """``smooth(x, dt, derivative=0)``: ``x`` (sampled every ``dt``) filtered with ``window``
    samples (cubic from 7 samples, else quadratic), or with ``derivative`` its rate.

    Parameters
    ----------
    window : int
        The filter's window in samples (odd; :func:`window_samples`).

    Returns
    -------
    callable
        ``smooth(x, dt, derivative=0)``: the array ``x`` (sampled every ``dt`` s) smoothed,
        or, with a nonzero ``derivative``, the rate of the smoothed signal (per s).
    """
    order = 3 if window >= 7 else 2

    def smooth(x: np.ndarray, dt: float, derivative: int = 0) -> np.ndarray:
        smoothed = savgol_filter(x, window, order)
        return equations.rate_of(smoothed, dt) if derivative else smoothed

    return smooth
