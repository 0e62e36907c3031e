"""The maneuver-based estimator: wing and tail severity from at most 10 s of flight data
with a doublet, a 3-2-1-1 or two 3-2-1-1s on the elevator (:class:`Maneuver`, the input flown).

Two ways of comparing the model with the measurements, the same two parameters (wing,
tail severity in [0, 1]), the same solver (:mod:`pyicing.identify.solver`: bounded
Gauss-Newton with finite-difference sensitivities, a bias per channel, the Cramér-Rao
bound corrected for colored residuals):

* **output error** (``method="output-error"``, :mod:`pyicing.identify.output_error`): the
  model trimmed with the candidate ice and flown with the measured elevator; exact in
  calm air, lost in turbulence, which it does not fly;
* **equation error** (``method="equation-error"``, :mod:`pyicing.identify.equation_error`):
  the model evaluated at every measured state, the pitch gust reconstructed from the
  vane; turbulence does not accumulate, sensor noise in the states biases it slightly;
* ``auto`` (the default) computes both, the output error started from the equation
  error's estimate, and keeps the one whose larger sigma is the smaller, iterating the output
  error only where its sigma, predicted at that estimate, can win (:data:`AUTO_MARGIN`), and
  flying its considered calibration errors only where it still can once iterated (they only
  widen it).

Python computes no force: JSBSim computes every prediction, through pyicing.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from ..core.checks import finite
from ..core.errors import TrimError
from ..core.provenance import provenance
from ..flight.inputs import ElevatorTable
from ..flight.trim import TrimRequest
from . import model_error, solver
from .equation_error import (
    EE_KINEMATICS,
    EE_MEASURED,
    EQUATION_ERROR_CHANNELS,
    EquationError,
    bias_rms,
    check_evaluation_rate,
    default_evaluation_rate_hz,
)
from .flight import SIM_RATE_HZ
from .installation import Installation, to_cg
from .model_error import ModelUncertainty
from .output_error import OUTPUT_ERROR_CHANNELS, OutputError, considered_by_parameter
from .result import LOCATION_THRESHOLD, IdentificationResult, flown_condition
from .result import of_solution as _result
from .sensors import checked_times, missing_samples

MAX_RECORD_SEC = 10.0  # the maneuver-based estimator takes at most this much flight
MIN_STEADY_SEC = 0.5  # steady flight before the input: the references are taken there
SHAPES = {
    # shape: (levels, widths as fractions of the input's duration)
    "doublet": ((1.0, -1.0), (0.5, 0.5)),
    # The 3-2-1-1 of the pilot system's table shape (systems/c208b-pilot.xml, pilot/input/history).
    "3-2-1-1": ((1.0, -1.0, 1.0, -1.0), (3 / 7, 2 / 7, 1 / 7, 1 / 7)),
    # Two of them back to back, each as long as the single one (7 s in all): twice the
    # excitation in the 10 s record at the same peak angle of attack (the first pulse sets
    # it: fully iced, calm air, 2.2 deg of wing stall margin left against the single's 2.36).
    "3-2-1-1x2": ((1.0, -1.0, 1.0, -1.0) * 2, (3 / 14, 2 / 14, 1 / 14, 1 / 14) * 2),
}
DEFAULT_INPUT_SEC = {"doublet": 2.0, "3-2-1-1": 3.5, "3-2-1-1x2": 7.0}
DEFAULT_SHAPE = "3-2-1-1x2"
METHODS = ("auto", "output-error", "equation-error")
# ``auto`` iterates the output error only where its larger sigma linearized at the equation
# error's estimate is at most this many times the equation error's: its iterations moved it by
# 0.92-1.15 of that on 58 turbulent development cases (docs/identify-method.md, "Method, and why").
AUTO_MARGIN = 1.25
# The output error keeps its first sensitivities (in ``auto``, the probe's at the equation error's
# estimate) to the end instead of recomputing them at its solution (:func:`pyicing.identify.solver.solve`'s
# ``confirm``): two to five flights of 12-15 fewer in calm air; on 40 calm-air development cases (with
# EE_CONFIRM) the estimates moved by at most 0.0003 where auto kept the same method (39: a tie moved
# one), the location the same in all (docs/identify-accuracy.md, "Speed").
OE_CONFIRM = False


@dataclass(frozen=True)
class Maneuver:
    """An elevator input flown from a trim, and the record the estimator takes.

    ``shape`` ``doublet``, ``3-2-1-1`` or ``3-2-1-1x2`` (two 3-2-1-1s back to back) of
    ``amplitude_deg`` (trailing edge down positive: negative pulls first), starting at
    ``start_time_sec`` (at least 0.5 s of steady flight before it) and lasting
    ``input_duration_sec`` (default 2 s for a doublet, 3.5 s for a 3-2-1-1, 7 s for two);
    each change of level takes ``rise_time_sec`` (a pilot's or an autopilot's input is not
    a step, and a sampled record of a step is not the step). The record is ``record_sec``
    long, at most 10 s. The default is the ``3-2-1-1x2``: on the development seeds (seed 7,
    40 cases, light turbulence, research sensors, against the baseline) it takes the error
    RMS from 0.031 / 0.034 (one 3-2-1-1) to 0.020 / 0.025 and the location from 92.5 to
    97.5 %, at the same peak angle of attack (docs/identify-method.md, "The experiment").
    Validated when made.

    Parameters
    ----------
    shape : str, optional
        ``"doublet"``, ``"3-2-1-1"`` or ``"3-2-1-1x2"`` (default, :data:`DEFAULT_SHAPE`), a
        key of :data:`SHAPES`.
    amplitude_deg : float, optional
        The input's amplitude, deg of elevator, trailing edge down positive (negative pulls
        first); non-zero, within +/- 10 deg.
    start_time_sec : float, optional
        When the input starts, s from the record's start (at least :data:`MIN_STEADY_SEC`).
    input_duration_sec : float, optional
        The whole input's duration, s (default None: :data:`DEFAULT_INPUT_SEC` of the shape).
    record_sec : float, optional
        The record's length, s (at most :data:`MAX_RECORD_SEC`); the input must end within it.
    rise_time_sec : float, optional
        The time each change of level takes, s (below half the shortest pulse).

    Raises
    ------
    ValueError
        An unknown shape, or a value out of its range as above.
    """

    shape: str = DEFAULT_SHAPE
    amplitude_deg: float = -3.0
    start_time_sec: float = 1.0
    input_duration_sec: float | None = None
    record_sec: float = MAX_RECORD_SEC
    rise_time_sec: float = 0.1

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ValueError(f"maneuver shape must be one of {', '.join(SHAPES)}, got {self.shape!r}")
        amplitude = finite("amplitude_deg", self.amplitude_deg)
        if not 0.0 < abs(amplitude) <= 10.0:
            raise ValueError(f"amplitude_deg must be non-zero and within +/- 10 deg, got {amplitude!r}")
        record = finite("record_sec", self.record_sec, positive=True)
        if record > MAX_RECORD_SEC:
            raise ValueError(
                f"record_sec={record!r}: the maneuver-based estimator takes at most {MAX_RECORD_SEC:g} s of flight"
            )
        start = finite("start_time_sec", self.start_time_sec)
        if start < MIN_STEADY_SEC:
            raise ValueError(f"start_time_sec must leave at least {MIN_STEADY_SEC:g} s of steady flight, got {start!r}")
        duration = DEFAULT_INPUT_SEC[self.shape] if self.input_duration_sec is None else self.input_duration_sec
        duration = finite("input_duration_sec", duration, positive=True)
        rise = finite("rise_time_sec", self.rise_time_sec, positive=True)
        shortest = duration * min(SHAPES[self.shape][1])
        if rise >= shortest / 2:
            raise ValueError(f"rise_time_sec={rise!r} must be below half the shortest pulse ({shortest:g} s)")
        if start + duration + rise > record:
            raise ValueError(
                f"the input ends at {start + duration + rise:g} s, after the record's {record:g} s: "
                "shorten it or start it earlier"
            )
        object.__setattr__(self, "amplitude_deg", amplitude)
        object.__setattr__(self, "record_sec", record)
        object.__setattr__(self, "start_time_sec", start)
        object.__setattr__(self, "input_duration_sec", duration)
        object.__setattr__(self, "rise_time_sec", rise)

    def elevator_table(self) -> ElevatorTable:
        """The input as an elevator history (deg added to the trim elevator), linear ramps of
        ``rise_time_sec`` between its levels, zero before and after.

        Returns
        -------
        pyicing.flight.inputs.ElevatorTable
            The history's times (s from the record's start, to its end) and elevator values (deg).
        """
        levels, widths = SHAPES[self.shape]
        times, values = [0.0, self.start_time_sec], [0.0, 0.0]
        t = self.start_time_sec
        for level, width in zip(levels, widths, strict=True):
            times.append(t + self.rise_time_sec)
            values.append(level * self.amplitude_deg)
            t += width * self.input_duration_sec
            times.append(t)
            values.append(level * self.amplitude_deg)
        times.append(t + self.rise_time_sec)
        values.append(0.0)
        if times[-1] < self.record_sec:
            times.append(self.record_sec)
            values.append(0.0)
        return ElevatorTable(tuple(times), tuple(values))

    def as_dict(self) -> dict:
        """The maneuver as a plain dict (what :meth:`from_dict` reads back).

        Returns
        -------
        dict
            Each field's name and value.
        """
        return asdict(self)

    @classmethod
    def from_dict(cls, values) -> Maneuver:
        """The maneuver a dict describes (:meth:`as_dict`'s, or a record's ``attrs["maneuver"]``).

        Parameters
        ----------
        values : mapping
            Field names and values; a field absent takes its default.

        Returns
        -------
        Maneuver
            The maneuver, validated.

        Raises
        ------
        ValueError
            An unknown field, or a value the constructor refuses.
        """
        try:
            return cls(**dict(values))
        except TypeError as exc:
            raise ValueError(f"maneuver: {exc}") from None


def checked_measurements(measurements: pd.DataFrame, maneuver: Maneuver, channels: tuple[str, ...]) -> pd.DataFrame:
    """``measurements`` after the maneuver estimator's checks (ValueError, one line, otherwise):
    from t = 0, at most 10 s and at least the maneuver's record, 8 samples a channel, none missing.

    Parameters
    ----------
    measurements : pandas.DataFrame
        The record.
    maneuver : Maneuver
        The maneuver flown.
    channels : tuple of str
        The channels the estimator reads.

    Returns
    -------
    pandas.DataFrame
        ``measurements`` (a copy), the readings of sensors off the CG moved to it
        (:func:`pyicing.identify.installation.to_cg`, the positions from
        ``attrs["installation"]``; none: at the CG).
    """
    times, steps = checked_times(measurements, channels)
    if steps[0] != 0:
        raise ValueError(f"the measurements must start at t = 0 on the simulation's 1/{SIM_RATE_HZ} s steps")
    span = times[-1] - times[0]
    if span > MAX_RECORD_SEC + 1e-9:
        raise ValueError(
            f"the measurements span {span:g} s: the maneuver-based estimator takes at most {MAX_RECORD_SEC:g} s"
        )
    if span < maneuver.record_sec - 1e-9:
        raise ValueError(f"the measurements span {span:g} s, shorter than the maneuver's {maneuver.record_sec:g} s")
    for c in channels:
        if int(np.isfinite(measurements[c].to_numpy(dtype=float)).sum()) < 8:
            raise ValueError(f"channel {c} has fewer than 8 samples")
    # A sample its sensor's rate has due and the record lacks (a dropout) is refused, never
    # interpolated over: the fit would read the interpolation as the airplane's response.
    lost = {c: t for c in channels if len(t := missing_samples(measurements, c, steps))}
    if lost:
        spans: dict[tuple, list[str]] = {}  # channels that lost the same samples named together
        for c, t in lost.items():
            spans.setdefault((len(t), float(t.min()), float(t.max())), []).append(c)
        parts = [f"{', '.join(cs)}: {n} samples between {a:.3f} and {b:.3f} s" for (n, a, b), cs in spans.items()]
        raise ValueError(
            f"the measurements miss samples (NaN where a channel's rate has one): {'; '.join(parts)}: "
            "fill or cut the record (the maneuver estimator does not interpolate over them)"
        )
    # The estimators' model is the CG's: readings of sensors off it are moved there.
    return to_cg(measurements, Installation.from_attrs(measurements.attrs or {}))


def _larger_sigma(s: solver.Solution) -> float:
    return math.sqrt(max(s.covariance[0][0], s.covariance[1][1], 0.0))


def identify_maneuver(
    measurements: pd.DataFrame,
    *,
    condition: TrimRequest | None = None,
    maneuver: Maneuver | dict | None = None,
    method: str = "auto",
    pitch_gust: bool = True,
    kinematics: bool = True,
    start: tuple[float, float] = (0.5, 0.5),
    threshold: float = LOCATION_THRESHOLD,
    evaluation_rate_hz: float | None = None,
    model_uncertainty: ModelUncertainty | None = None,
    baseline=None,
) -> IdentificationResult:
    """Estimate the wing and tail ice severities from a maneuver's measurements.

    Parameters
    ----------
    measurements : pandas.DataFrame
        Indexed by ``time_sec`` from 0, at most 10 s, the channels of
        :data:`pyicing.identify.flight.SENSED_COLUMNS` (NaN between a slower sensor's
        samples), as :meth:`pyicing.identify.sensors.SensorSuite.measure` makes them.
    condition : TrimRequest, optional
        The flight condition the airplane was trimmed at before the input (altitude,
        airspeed, loading, flight path): what the crew set and knows. Default:
        ``measurements.attrs["condition"]``.
    maneuver : Maneuver or dict, optional
        The maneuver flown (its start time gives the steady segment; its record length
        is checked). Default: ``measurements.attrs["maneuver"]``.
    method : str
        ``auto`` (default), ``output-error`` or ``equation-error`` (module docstring).
    pitch_gust : bool
        The equation error reconstructs the pitch gust from the vane (default True).
    kinematics : bool
        The equation error evaluates the model at the measured pitch attitude, bank,
        sideslip, roll and yaw rates (default True; False: wings level, no sideslip, zero
        flight path, as the first estimator evaluated it); they move the inertial alpha-dot the
        pitch gust is reconstructed from (docs/identify-study.md).
    start : tuple of float
        First guess of (wing, tail) severity (default 0.5, 0.5).
    threshold : float
        Severity at or above which a surface counts as iced (default 0.2).
    evaluation_rate_hz : float, optional
        The rate the equation error evaluates the model at: a divisor of the pitch-rate
        gyro's rate (default: :func:`~pyicing.identify.equation_error.default_evaluation_rate_hz`,
        20 Hz for both grades). Lower is faster, a little less accurate (docs/identify-accuracy.md, "Speed").
    model_uncertainty : ModelUncertainty, optional
        The model's own uncertainty, considered in the kept estimate's covariance
        (:mod:`pyicing.identify.model_error`; e.g. ``ModelUncertainty.stated()``); default
        None: the record's information alone.
    baseline : pandas.DataFrame or Calibration, optional
        The in-flight calibration (:mod:`pyicing.identify.calibration`): a clean segment's
        measurements, or its :func:`~pyicing.identify.calibration.calibrate`. Its air-data biases
        are subtracted from the record (and from the condition read from its attrs), its
        clean-derivative factors written to the estimators' models, their joint covariance
        considered in the severities'; what it calibrated is taken out of
        ``model_uncertainty`` (:meth:`~pyicing.identify.model_error.ModelUncertainty.calibrated`).
        Default None: the grade's bias RMS considered instead (wider intervals).

    Returns
    -------
    IdentificationResult
        Frozen: estimates, sigmas and 95 % intervals, location, residual statistics,
        iterations, provenance.

    Raises
    ------
    ValueError
        Before any work: measurements that span more than 10 s, lack a channel, or are
        not on the simulation's time steps, or miss samples where a channel's rate has one
        (NaN: refused, never interpolated over); an unknown method; a bad condition or maneuver.
    TrimError
        The condition cannot be trimmed with some candidate ice.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    for name, flag in (("pitch_gust", pitch_gust), ("kinematics", kinematics)):
        if not isinstance(flag, bool):
            raise ValueError(f"{name} must be True or False, got {flag!r}")
    check_evaluation_rate(evaluation_rate_hz, method)
    threshold = finite("threshold", threshold)
    if not 0.0 < threshold < 1.0:
        raise ValueError(f"threshold must lie in (0, 1), got {threshold!r}")
    first = tuple(finite("start", v) for v in start)
    if len(first) != 2 or not all(0.0 <= v <= 1.0 for v in first):
        raise ValueError(f"start must be two severities in [0, 1], got {start!r}")
    attrs = getattr(measurements, "attrs", {}) or {}
    request = flown_condition(condition, attrs)
    options = {"pitch_gust": pitch_gust, "kinematics": kinematics, "evaluation_rate_hz": evaluation_rate_hz}
    if maneuver is None and "maneuver" not in attrs:
        raise ValueError("give the maneuver (maneuver=Maneuver(...)): the measurements do not carry it")
    flown = maneuver if isinstance(maneuver, Maneuver) else Maneuver.from_dict(maneuver or attrs["maneuver"])
    needed = {
        "output-error": (*OUTPUT_ERROR_CHANNELS, "elevator_deg"),
        "equation-error": EE_MEASURED + (EE_KINEMATICS if kinematics else ()),
    }
    channels = tuple(dict.fromkeys(c for m in needed if method in (m, "auto") for c in needed[m]))
    measurements = checked_measurements(measurements, flown, channels)
    if method != "output-error" and evaluation_rate_hz is None:  # the default rate, in the provenance
        options["evaluation_rate_hz"] = evaluation_rate_hz = default_evaluation_rate_hz(measurements)
    calibration, properties = None, {}
    if baseline is not None:
        # (it builds on this module)
        from .calibration import Calibration, calibrate, considered_equation_error

        calibration = baseline if isinstance(baseline, Calibration) else calibrate(baseline, **options)
        measurements = calibration.corrected(measurements)
        request = request if condition is not None else calibration.corrected_condition(request)
        properties = calibration.properties()  # the clean derivatives' factors, JSBSim's inputs
        if model_uncertainty is not None:  # what the baseline calibrated is not uncertain twice
            model_uncertainty = model_uncertainty.calibrated(calibration)

    prov = provenance(
        {
            "function": "pyicing.identify.identify_maneuver",
            "method": method,
            "pitch_gust": pitch_gust,
            "kinematics": kinematics,
            "start": list(first),
            "threshold": threshold,
            "evaluation_rate_hz": evaluation_rate_hz,
            **({} if model_uncertainty is None else {"model_uncertainty": dict(model_uncertainty.sigmas)}),
            "calibration": None if calibration is None else calibration.as_dict(),
            "condition": asdict(request),
            "maneuver": flown.as_dict(),
            "measurements": {
                "rows": len(measurements),
                "span_sec": float(measurements.index[-1]),
                "sensors": (attrs.get("sensors") or {}).get("name"),
                "provenance": attrs.get("provenance"),
            },
        }
    )

    def considered(s: solver.Solution) -> solver.Solution:  # the model's uncertainty, if given, added
        if model_uncertainty is None:
            return s
        return model_error.inflated(s, measurements, request, model_uncertainty, properties)

    if method in ("equation-error", "auto"):
        ee = EquationError(measurements, request, pitch_gust, kinematics, evaluation_rate_hz, properties=properties)
        if calibration:
            consider = considered_equation_error(
                calibration, ee, measurements, request, kinematics=kinematics, evaluation_rate_hz=evaluation_rate_hz
            )
        else:
            consider = ee.considered(bias_rms(attrs))
        ee_solution = ee.solve(first, consider)
        if method == "equation-error":
            return _result(
                considered(ee_solution), method, EQUATION_ERROR_CHANNELS, threshold, ee_solution.message, prov
            )
        first = ee_solution.theta
    oe = OutputError(measurements, request, flown.start_time_sec, properties=properties)

    def oe_considered() -> list:
        # The airspeed bias moves the condition the output error trims at, the factors its model:
        # considered. Made only for an output error that is iterated (a skew's rebuilds the record).
        if calibration:
            return considered_by_parameter(calibration, oe, measurements, flown.start_time_sec)
        return oe.considered(bias_rms(attrs).get("calibrated_airspeed_kts") or 0.0)

    def ee_kept(why: str) -> IdentificationResult:  # auto keeps the equation error, saying why
        s = considered(ee_solution)
        return _result(s, "equation-error", EQUATION_ERROR_CHANNELS, threshold, why + ee_solution.message, prov)

    try:
        known = None
        if method == "auto":  # its iterations flown only where its predicted sigma can win
            probe, ee_sigma = solver.linearized(oe.predict, oe.measured, first), _larger_sigma(ee_solution)
            if probe.larger_sigma > AUTO_MARGIN * ee_sigma:
                return ee_kept(
                    "auto: equation-error kept, the output error not iterated (its larger sigma predicted at the "
                    f"equation error's estimate {probe.larger_sigma:.3g}, over {AUTO_MARGIN:g} x its {ee_sigma:.3g}); "
                )
            known = probe.predictions  # its first three flights, not flown again
        # In auto the output error is solved first without its considered calibration errors: they
        # only widen its covariance (each adds v v'), so an output error whose larger sigma already
        # exceeds the equation error's loses with them too, and they are not flown (six flights);
        # otherwise it is solved again with them, its flights kept (the same solution, bit for bit).
        oe_solution = solver.solve(
            oe.predict,
            oe.measured,
            first,
            consider=() if method == "auto" else oe_considered(),
            predictions=known,
            confirm=OE_CONFIRM,
        )
        unconsidered = method == "auto" and _larger_sigma(oe_solution) > _larger_sigma(ee_solution)
        if method == "auto" and not unconsidered:
            oe_solution = solver.solve(
                oe.predict, oe.measured, first, consider=oe_considered(), predictions=known, confirm=OE_CONFIRM
            )
    except TrimError as exc:
        if method == "output-error":
            raise ValueError(f"the output error cannot fly a candidate ice at this condition: {exc}") from None
        # auto: a candidate that cannot hold the measured condition (it needs more than full
        # power) leaves the output error without a prediction; the equation error, which
        # flies nothing, stands, and says why it alone does.
        return ee_kept(f"auto: equation-error kept (the output error could not trim a candidate: {str(exc)[:160]}); ")
    if method == "output-error":
        return _result(considered(oe_solution), method, OUTPUT_ERROR_CHANNELS, threshold, oe_solution.message, prov)
    ee_result = _result(ee_solution, "equation-error", EQUATION_ERROR_CHANNELS, threshold, ee_solution.message, prov)
    oe_result = _result(oe_solution, "output-error", OUTPUT_ERROR_CHANNELS, threshold, oe_solution.message, prov)
    oe_wins = _larger_sigma(oe_solution) <= _larger_sigma(ee_solution)
    chosen, other, kept = (oe_result, ee_result, oe_solution) if oe_wins else (ee_result, oe_result, ee_solution)
    unflown = ", its considered calibration errors not flown: they only widen it" if unconsidered else ""
    why = (
        f"auto: {chosen.method} kept (larger sigma {_larger_sigma_of(chosen):.3g} against "
        f"{_larger_sigma_of(other):.3g} of {other.method}{unflown}); {kept.message}"
    )
    summary = {k: v for k, v in other.as_dict().items() if k != "provenance"}
    channels = OUTPUT_ERROR_CHANNELS if oe_wins else EQUATION_ERROR_CHANNELS
    return _result(considered(kept), chosen.method, channels, threshold, why, prov, alternatives=(summary,))


def _larger_sigma_of(result: IdentificationResult) -> float:
    return max(result.wing.sigma, result.tail.sigma)
