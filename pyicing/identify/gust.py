"""The pitch gust the vane cannot see, as both equation errors reconstruct it.

MIL-F-8785C's pitch gust is the gradient of the vertical gust along the airplane,
Dryden-filtered (JSBSim's Milspec form, Yeager eq. 34: a first-order lag of time constant
4 b / (pi V)); under the frozen-turbulence hypothesis the gradient is w_g-dot / V, the
model's inertial alpha-dot at the measured state less the vane's. The estimators drive the
lag with that difference; its sign and scale they take from the data
(:meth:`pyicing.identify.equation_error.EquationError.update_gust`, the recursive
estimator's running gain).
"""

from __future__ import annotations

import math


def lag_time_constant(span_ft, true_airspeed_fps):
    """The pitch gust's lag, 4 b / (pi V), s (numbers or arrays).

    Parameters
    ----------
    span_ft : float or numpy.ndarray
        The wing span b, ft.
    true_airspeed_fps : float or numpy.ndarray
        The true airspeed V, ft/s.

    Returns
    -------
    float or numpy.ndarray
        The lag's time constant, s (an array if either argument is one).
    """
    return 4.0 * span_ft / (math.pi * true_airspeed_fps)


def lag_step(previous: float, drive_before: float, drive_now: float, dt: float, tau: float) -> float:
    """One step of the first-order lag y' = (u - y) / tau, exact for an input ``u`` linear
    between its samples (a first-order hold). Holding the input at a sample instead shifts
    the output by half a sample: at a 10 Hz evaluation rate, 0.05 s of a 0.25 s lag
    (docs/identify-method.md, "Method, and why").

    Parameters
    ----------
    previous : float
        The lag's output y at the previous sample.
    drive_before : float
        The input u at the previous sample.
    drive_now : float
        The input u at this sample.
    dt : float
        The time between the two samples, s.
    tau : float
        The lag's time constant, s (:func:`lag_time_constant`).

    Returns
    -------
    float
        The lag's output y at this sample.
    """
    decay = math.exp(-dt / tau)
    return (
        decay * previous + (1.0 - decay) * drive_before + (drive_now - drive_before) * (1.0 - tau / dt * (1.0 - decay))
    )
