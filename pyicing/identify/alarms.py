"""The alarm scoring of the recursive estimator's history: when an estimate first stays
above the alarm level, and when a true severity first reaches it (the benchmark's and
``pyicing identify --recursive``'s detection times)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

ALARM_SEVERITY = 0.3  # the alarm level (bench, CLI)
ALARM_HOLD_SEC = 5.0  # an alarm is the estimate above ALARM_SEVERITY for more than this


def alarm_time(history: pd.DataFrame, surface: str, level: float = ALARM_SEVERITY, hold_sec: float = 0.0) -> float:
    """The first time a surface's estimate has stayed above the alarm level long enough.

    The first time ``surface``'s estimate has been above ``level`` for more than
    ``hold_sec`` (0: the first crossing), or NaN if never.

    Parameters
    ----------
    history : pandas.DataFrame
        The recursive estimator's history, indexed by time (s), with a column
        ``<surface>_severity``.
    surface : str
        ``"wing"`` or ``"tail"``.
    level : float, optional
        The alarm severity (default :data:`ALARM_SEVERITY`).
    hold_sec : float, optional
        How long the estimate must stay above ``level`` before it is an alarm, s (default 0:
        the first crossing).

    Returns
    -------
    float
        The alarm's time, s, or NaN if the estimate never stays above ``level`` that long.
    """
    above = history[f"{surface}_severity"].to_numpy() > level
    times = history.index.to_numpy(dtype=float)
    start = None
    for t, up in zip(times, above, strict=True):
        if up:
            start = t if start is None else start
            if t - start > hold_sec or hold_sec == 0.0:
                return float(t)
        else:
            start = None
    return math.nan


def crossing_time(times: np.ndarray, values: np.ndarray, level: float = ALARM_SEVERITY) -> float:
    """The first time ``values`` (a true severity) reaches ``level``, or NaN.

    Parameters
    ----------
    times : numpy.ndarray
        The sample times, s.
    values : numpy.ndarray
        The true severity at each of ``times``.
    level : float, optional
        The alarm severity (default :data:`ALARM_SEVERITY`).

    Returns
    -------
    float
        The first time, s, at which ``values`` is at least ``level``, or NaN if it never is.
    """
    above = np.flatnonzero(np.asarray(values) >= level)
    return float(np.asarray(times)[above[0]]) if len(above) else math.nan
