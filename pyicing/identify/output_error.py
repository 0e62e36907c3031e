"""The output error of the maneuver estimator: for candidate severities the model is
trimmed at the flight condition with that ice and flown from that trim, in the trim's own
model (:func:`pyicing.identify.flight.fly_trimmed`; one model per estimator, reset between its
flights), with the measured elevator (its departure from the steady value before the input,
added to the candidate's trim elevator); the pitch rate, the specific forces, alpha, pitch
attitude and airspeed it flies are compared with the measured ones.

Nearly exact in calm air (on the model, noise-free, within 6e-4 of the ice: the prediction starts
from the trim's own state, the truth's flight from its script's) and unbiased by sensor noise;
turbulence, which the model does not fly, accumulates in its response and dominates the
residuals (docs/identify-method.md, "Method, and why").
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import numpy as np
import pandas as pd

from ..flight.icing import Icing
from ..flight.inputs import ElevatorTable
from ..flight.trim import TrimRequest, trim
from ..jsbsim.model import C208B
from .flight import SENSED_COLUMNS, SIM_RATE_HZ, check_rate, fly_trimmed

OUTPUT_ERROR_CHANNELS = (
    "q_rad_sec",
    "nz_g",
    "nx_g",
    "alpha_deg",
    "theta_deg",
    "calibrated_airspeed_kts",
)

# The channels' columns in fly_trimmed's rows (time_sec first, then the channels in SENSED's order).
_CHANNEL_COLUMNS = [1 + sorted(OUTPUT_ERROR_CHANNELS, key=SENSED_COLUMNS.index).index(c) for c in OUTPUT_ERROR_CHANNELS]


def _steady(times: np.ndarray, values: np.ndarray, until_sec: float) -> float:
    """The mean of a channel's samples before ``until_sec`` (steady flight)."""
    valid = np.isfinite(values) & (times < until_sec - 1e-9)
    if not valid.any():
        raise ValueError(f"no sample before the input starts at {until_sec:g} s")
    return float(values[valid].mean())


def trimmed(condition: TrimRequest, theta, properties: Mapping[str, float] | None = None) -> tuple:
    """The airplane with the ice ``theta`` = (wing, tail) trimmed at ``condition``, and that ice
    (:func:`trimmed_model`'s trim and ice, its model left out).

    Parameters
    ----------
    condition : pyicing.flight.trim.TrimRequest
        The flight condition to trim at.
    theta : sequence of float
        The (wing, tail) severities, 0 .. 1 (no ramp, no boots).
    properties : mapping of str to float, optional
        Model inputs written before the trim (a calibration's ``aero/uncertainty/k-*``);
        default none: the model as derived.

    Returns
    -------
    start : pyicing.flight.trim.TrimResult
        The trim of a new model with that ice.
    icing : pyicing.flight.icing.Icing
        The ice applied.
    """
    _, start, icing = trimmed_model(condition, theta, properties)
    return start, icing


def trimmed_model(
    condition: TrimRequest, theta, properties: Mapping[str, float] | None = None, model: C208B | None = None
) -> tuple:
    """A model with the ice ``theta`` = (wing, tail) and ``properties``, trimmed at ``condition``:
    the model (left at the trim, :func:`pyicing.identify.flight.fly_trimmed` flies it from there),
    the trim and the ice. A new model, or ``model`` reset to its initial conditions first
    (JSBSim's ``reset_to_initial_conditions(0)``: every model's own reset, the fuel's among them;
    what the previous flight leaves is round-off, ~2e-12 of a flight's values, measured).

    Parameters
    ----------
    condition : pyicing.flight.trim.TrimRequest
        The flight condition to trim at.
    theta : sequence of float
        The (wing, tail) severities, 0 .. 1 (no ramp, no boots).
    properties : mapping of str to float, optional
        Model inputs written before the trim (a calibration's ``aero/uncertainty/k-*``);
        default none: the model as derived.
    model : pyicing.jsbsim.model.C208B, optional
        A model flown before, to reset and trim (default: a new one).

    Returns
    -------
    model : pyicing.jsbsim.model.C208B
        The model, at the trimmed state.
    start : pyicing.flight.trim.TrimResult
        Its trim.
    icing : pyicing.flight.icing.Icing
        The ice applied.
    """
    if model is None:
        model = C208B()
    else:
        model.fdm.reset_to_initial_conditions(0)
    icing = Icing(wing=float(theta[0]), tail=float(theta[1]))
    icing.apply(model)
    for name, value in (properties or {}).items():
        model.set(name, value)
    return model, trim(model, condition), icing


class OutputError:
    """The model flown for candidate severities, at the measurements' samples; the elevator's
    steady value is taken before ``input_start_sec``.

    Parameters
    ----------
    measurements : pandas.DataFrame
        The measured channels indexed by time (s, on the simulation's steps), NaN between a
        channel's samples: at least ``elevator_deg`` and :data:`OUTPUT_ERROR_CHANNELS`.
    condition : pyicing.flight.trim.TrimRequest
        The flight condition trimmed at before the input.
    input_start_sec : float
        When the input starts, s: the elevator's mean before it is the steady value.
    properties : mapping of str to float, optional
        Model inputs trimmed and flown with (a calibration's ``aero/uncertainty/k-*``,
        :mod:`pyicing.identify.calibration`); default none: the model as derived.
    """

    def __init__(
        self,
        measurements: pd.DataFrame,
        condition: TrimRequest,
        input_start_sec: float,
        properties: Mapping[str, float] | None = None,
    ):
        self.condition = condition
        self.properties = {k: float(v) for k, v in (properties or {}).items()}
        measurements = pd.DataFrame(measurements, copy=False)  # no attrs: a column read copies them
        times = measurements.index.to_numpy(dtype=float)
        self.steps = np.round(times * SIM_RATE_HZ).astype(int)
        rate = SIM_RATE_HZ / int(np.gcd.reduce(np.diff(self.steps)))
        check_rate(rate)
        self.rate_hz = rate
        self.duration_sec = float(times[-1])
        elevator = measurements["elevator_deg"].to_numpy(dtype=float)
        valid = np.isfinite(elevator)
        reference = _steady(times, elevator, input_start_sec)
        self.elevator = ElevatorTable(tuple(times[valid]), tuple(elevator[valid] - reference))
        self.measured = measurements[list(OUTPUT_ERROR_CHANNELS)].to_numpy(dtype=float)
        self._flown: dict[tuple[float, float], np.ndarray] = {}  # the flights made, by theta (deterministic)
        # The one JSBSim model this estimator's flights are flown in (loaded at the first, reset before
        # each next one), shared with the estimators made from it (considered_shifts, a skew's re-timed
        # record): made with the estimator, never kept beyond it, so a result is its inputs' alone.
        self._model: list[C208B | None] = [None]

    def predict(self, theta) -> np.ndarray:
        """The channels the model flies with the ice ``theta``, at the measured times.

        The model trimmed with that ice (:func:`trimmed_model`) and flown from that trim in the
        same model (:func:`pyicing.identify.flight.fly_trimmed`) with the measured elevator's
        departure from its steady value; a theta flown before is not flown again. The model is
        this estimator's one (loaded for its first flight, reset before each next one), so the
        same flights in the same order give the same numbers bit for bit: a result is a function
        of the estimator's inputs; a flight's last bits (~2e-12) may depend on the one before it.

        Parameters
        ----------
        theta : sequence of float
            The (wing, tail) severities, 0 .. 1.

        Returns
        -------
        numpy.ndarray
            (N, 6): per measured time, the channels of :data:`OUTPUT_ERROR_CHANNELS`.

        Raises
        ------
        ValueError
            The flight's samples do not include every measured time.
        """
        key = (float(theta[0]), float(theta[1]))
        if key not in self._flown:
            model, _, _ = trimmed_model(self.condition, key, self.properties, self._model[0])
            self._model[0] = model
            flown = fly_trimmed(
                model,
                self.elevator,
                self.duration_sec,
                rate_hz=self.rate_hz,
                properties=self.properties,
                captions=OUTPUT_ERROR_CHANNELS,
            )
            at = np.round(flown[:, 0] * SIM_RATE_HZ).astype(int)
            rows = np.minimum(np.searchsorted(at, self.steps), len(at) - 1)
            if not np.array_equal(at[rows], self.steps):
                raise ValueError("the flight's samples do not include every measured time")
            self._flown[key] = flown[np.ix_(rows, _CHANNEL_COLUMNS)]
        return self._flown[key].copy()

    def considered(self, airspeed_sigma: float) -> list:
        """The prediction with the condition's airspeed off by ``airspeed_sigma`` (kt): the
        output error's ``consider`` (a calibration bias moves the trim it flies from; the
        measured channels' own constant offsets are the solver's biases).

        Parameters
        ----------
        airspeed_sigma : float
            One standard deviation of the airspeed bias, kt (0: nothing considered).

        Returns
        -------
        list of callable
            Empty, or one ``prediction(theta)`` flown from the shifted condition.
        """
        return self.considered_shifts([{"calibrated_airspeed_kts": airspeed_sigma}] if airspeed_sigma else [])

    def considered_shifts(self, shifts) -> list:
        """For each shift, the prediction flown from the condition's airspeed less its
        ``calibrated_airspeed_kts`` (kt) with each property of :attr:`properties` it names
        changed by its value: the ``consider`` of a calibration's joint covariance (the
        vane's bias, ``alpha_deg``, moves no trim: the solver's bias on alpha takes it).

        Parameters
        ----------
        shifts : sequence of mapping of str to float
            One mapping per considered error (:meth:`pyicing.identify.calibration.Calibration.shifts`).

        Returns
        -------
        list of callable
            Each ``prediction(theta)`` flown shifted.

        Raises
        ------
        ValueError
            A property not among :attr:`properties`.
        """
        out = []
        for shift in shifts:
            unknown = sorted(set(shift) - {"calibrated_airspeed_kts", "alpha_deg"} - set(self.properties))
            if unknown:
                raise ValueError(f"a considered shift names {unknown}: neither air data nor a property of the model's")
            shifted = OutputError.__new__(OutputError)
            shifted.__dict__.update(self.__dict__)
            airspeed = self.condition.airspeed_kts - shift.get("calibrated_airspeed_kts", 0.0)
            shifted.condition = replace(self.condition, airspeed_kts=airspeed)
            shifted.properties = {k: v + shift.get(k, 0.0) for k, v in self.properties.items()}
            shifted._flown = {}  # another airplane's flights
            out.append(shifted.predict)
        return out


def considered_by_parameter(calibration, oe: OutputError, record: pd.DataFrame, input_start_sec: float) -> list:
    """The output error's ``consider`` predictions of a calibration's joint errors (the columns of
    :meth:`~pyicing.identify.calibration.Calibration.shifts`, as
    :func:`~pyicing.identify.calibration.considered_output_error` gives them), each made to first
    order from one change per calibrated quantity instead of one flight per joint error.

    Each quantity (the airspeed bias, each factor, each skew) is moved by its own standard deviation:
    the airspeed's and the factors' each fly once (a trim and a flight); a skew re-times the record,
    which flies again only where it moves the elevator (the vane's and the accelerometer's skews change
    only the measured channels they compare with). A joint error's prediction is the prediction plus the
    sum of these changes, each scaled by the error's share of that quantity's standard deviation (the
    model nearly linear in them over one sigma). Six flights where the joint errors take eight.

    Parameters
    ----------
    calibration : pyicing.identify.calibration.Calibration
        The calibration ``record`` was corrected by.
    oe : OutputError
        The estimator of the corrected record.
    record : pandas.DataFrame
        The corrected record (:meth:`~pyicing.identify.calibration.Calibration.corrected`).
    input_start_sec : float
        When the input starts, s (the estimator's).

    Returns
    -------
    list of callable
        Each ``prediction(theta)`` (:func:`pyicing.identify.solver.solve`'s ``consider``).
    """
    from .calibration import SKEW, advanced  # (it builds on this module)

    skewed = {SKEW.format(c): c for c in calibration.skews}
    names = ("calibrated_airspeed_kts", *calibration.factors, *skewed)
    index = [calibration.parameters.index(n) for n in names]
    steps = np.sqrt(np.clip(np.diag(np.array(calibration.covariance, dtype=float))[index], 0.0, None))
    moved = []  # per quantity: its step, the prediction with it moved, the measured channels' change
    for name, step in zip(names, steps, strict=True):
        if step == 0.0:
            moved.append(None)
        elif name in skewed:
            retimed = advanced(record, {skewed[name]: float(step)})
            other = OutputError(retimed, oe.condition, input_start_sec, oe.properties)
            other._model = oe._model  # the call's one model
            change = np.nan_to_num(other.measured - oe.measured)
            moved.append((step, oe.predict if other.elevator == oe.elevator else other.predict, change))
        else:
            (prediction,) = oe.considered_shifts([{name: float(step)}])
            moved.append((step, prediction, 0.0))
    made: dict[tuple, tuple] = {}

    def at(theta) -> tuple:  # the prediction and each quantity's change per unit of it, at theta
        key = (float(theta[0]), float(theta[1]))
        if key not in made:
            y = oe.predict(key)
            units = [np.zeros_like(y) if m is None else (m[1](key) - m[2] - y) / m[0] for m in moved]
            made[key] = (y, units)
        return made[key]

    def joint(shift: dict):
        share = [float(shift[n]) for n in names]

        def shifted(theta) -> np.ndarray:
            y, units = at(theta)
            return y + sum(s * u for s, u in zip(share, units, strict=True))

        return shifted

    return [joint(shift) for shift in calibration.shifts(names)]
