"""The in-flight calibration baseline of the maneuver estimator: the air-data biases
estimated from a maneuver flown where the airplane is known clean.

The airspeed and vane calibration biases are constant over a flight, the ice is not. A
calibration segment (the same maneuver at the same condition, flown clean, e.g. right
after take-off, measured by the same sensors) is fitted by the equation error
(:class:`~pyicing.identify.equation_error.EquationError`) with both severities fixed at 0
and the biases of :data:`~pyicing.identify.equation_error.CONSIDERED_BIASES` (the vane's
alpha, the calibrated airspeed) free. The icing record is then identified against that
baseline: the biases subtracted from its air data (and from the crew's condition), their
covariance considered in the severities' (:meth:`AirDataCalibration.shifts`).

Assumptions (docs/identify.md, "The calibration baseline"): the segment is ice-free, the
biases do not change between it and the icing record, the same condition and loading.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd

from ..flight.trim import TrimRequest
from . import solver
from .equation_error import CONSIDERED_BIASES, EE_KINEMATICS, EE_MEASURED, EquationError, bias_rms
from .maneuver import Maneuver, checked_measurements
from .result import flown_condition

# The biases' search range: +/- this many RMS of the sensors' bias (their description), or
# of FALLBACK_RMS when the record carries none; a draw beyond 5 RMS has a chance of 6e-7.
SPAN_RMS = 5.0
FALLBACK_RMS = {"alpha_deg": 0.5, "calibrated_airspeed_kts": 1.5}  # the production grade's
CLEAN = (0.0, 0.0)


@dataclass(frozen=True)
class AirDataCalibration:
    """The air-data biases a clean calibration segment gives, with their covariance.

    Parameters
    ----------
    channels : tuple of str
        The channels calibrated (:data:`CONSIDERED_BIASES`: ``alpha_deg``,
        ``calibrated_airspeed_kts``).
    biases : tuple of float
        Each channel's estimated bias (measured minus true), in its unit (deg, kt).
    covariance : tuple of tuple of float
        Their covariance (corrected for colored residuals), in the channels' units squared.
    converged : bool
        The fit converged.
    message : str
        How the fit ended.
    """

    channels: tuple[str, ...]
    biases: tuple[float, ...]
    covariance: tuple[tuple[float, ...], ...]
    converged: bool
    message: str

    def sigma(self, channel: str) -> float:
        """A channel's bias standard deviation, in its unit.

        Parameters
        ----------
        channel : str
            One of :attr:`channels`.

        Returns
        -------
        float
            The square root of its variance.
        """
        i = self.channels.index(channel)
        return math.sqrt(max(self.covariance[i][i], 0.0))

    def corrected(self, measurements: pd.DataFrame) -> pd.DataFrame:
        """The measurements with the biases subtracted (their ``attrs`` kept).

        Parameters
        ----------
        measurements : pandas.DataFrame
            A record of the same flight (the same sensors).

        Returns
        -------
        pandas.DataFrame
            A copy, each calibrated channel less its bias.
        """
        out = measurements.copy()
        for channel, bias in zip(self.channels, self.biases, strict=True):
            out[channel] = out[channel] - bias
        out.attrs = dict(measurements.attrs)
        return out

    def corrected_condition(self, condition: TrimRequest) -> TrimRequest:
        """The crew's condition with the airspeed bias removed (its airspeed calibrated).

        Parameters
        ----------
        condition : TrimRequest
            The condition as measured (:func:`pyicing.identify.experiment.crew_condition`).

        Returns
        -------
        TrimRequest
            The same with ``airspeed_kts`` less the airspeed bias.
        """
        bias = self.biases[self.channels.index("calibrated_airspeed_kts")]
        return replace(condition, airspeed_kts=condition.airspeed_kts - bias)

    def shifts(self) -> list[dict[str, float]]:
        """The biases' uncertainty as independent shifts of the air data: the columns of the
        covariance's square root, each a one-sigma error (the considered errors).

        Returns
        -------
        list of dict of str to float
            One mapping of channel to shift per independent error.
        """
        values, vectors = np.linalg.eigh(np.array(self.covariance, dtype=float))
        root = vectors * np.sqrt(np.clip(values, 0.0, None))
        return [dict(zip(self.channels, map(float, root[:, k]), strict=True)) for k in range(len(self.channels))]

    def as_dict(self) -> dict:
        """The calibration as plain values (for a result's provenance).

        Returns
        -------
        dict
            Every field, and each channel's bias and sigma by name.
        """
        out = asdict(self)
        pairs = zip(self.channels, self.biases, strict=True)
        out["by_channel"] = {c: {"bias": b, "sigma": self.sigma(c)} for c, b in pairs}
        return out


def calibrate(
    baseline: pd.DataFrame,
    *,
    condition: TrimRequest | None = None,
    maneuver: Maneuver | dict | None = None,
    pitch_gust: bool = True,
    kinematics: bool = True,
    evaluation_rate_hz: float | None = None,
) -> AirDataCalibration:
    """The air-data biases from a calibration segment flown clean.

    Parameters
    ----------
    baseline : pandas.DataFrame
        The segment's measurements, as :func:`pyicing.identify.maneuver.identify_maneuver`
        takes them (at most 10 s, every channel of the equation error).
    condition : TrimRequest, optional
        Its condition (the loading is read). Default: ``baseline.attrs["condition"]``.
    maneuver : Maneuver or dict, optional
        Its maneuver. Default: ``baseline.attrs["maneuver"]``.
    pitch_gust, kinematics, evaluation_rate_hz
        As :func:`~pyicing.identify.maneuver.identify_maneuver`.

    Returns
    -------
    AirDataCalibration
        The biases of :data:`CONSIDERED_BIASES` and their covariance.

    Raises
    ------
    ValueError
        A record the maneuver estimator refuses, or one without its condition or maneuver.
    """
    if not isinstance(baseline, pd.DataFrame):
        raise ValueError(f"baseline must be a measurement DataFrame (the clean calibration segment), got {baseline!r}")
    attrs = baseline.attrs or {}
    request = flown_condition(condition, attrs, "calibration segment's condition")
    if maneuver is None and "maneuver" not in attrs:
        raise ValueError("give the calibration segment's maneuver: its measurements do not carry it")
    flown = maneuver if isinstance(maneuver, Maneuver) else Maneuver.from_dict(maneuver or attrs["maneuver"])
    baseline = checked_measurements(baseline, flown, EE_MEASURED + (EE_KINEMATICS if kinematics else ()))
    ee = EquationError(baseline, request, pitch_gust, kinematics, evaluation_rate_hz)
    rms = bias_rms(attrs)
    spans = np.array([SPAN_RMS * (rms.get(c) or FALLBACK_RMS[c]) for c in CONSIDERED_BIASES])

    def biases(phi) -> dict[str, float]:
        # phi in [0, 1]^2 (the solver's box) maps to +/- spans; 0.5 is no bias.
        return dict(zip(CONSIDERED_BIASES, (2.0 * np.asarray(phi) - 1.0) * spans, strict=True))

    def predict(phi) -> np.ndarray:
        with ee.shifted(biases(phi)):
            return ee.predict(CLEAN)

    def gust_at(phi) -> None:
        with ee.shifted(biases(phi)):
            ee.update_gust(CLEAN)

    first = (0.5, 0.5)
    gust_at(first)
    sensitivities = None
    if pitch_gust:
        first, sensitivities = solver.refine(predict, ee.measured, first, 0.01)
        gust_at(first)
    solution = solver.solve(predict, ee.measured, first, sensitivities=sensitivities)
    scale = np.diag(2.0 * spans)
    covariance = scale @ np.array(solution.covariance) @ scale
    at_bound = any(v in (0.0, 1.0) for v in solution.theta)
    message = solution.message + ("; a bias at the end of its range" if at_bound else "")
    return AirDataCalibration(
        channels=CONSIDERED_BIASES,
        biases=tuple(float(v) for v in biases(solution.theta).values()),
        covariance=tuple(tuple(float(v) for v in row) for row in covariance),
        converged=solution.converged and not at_bound,
        message=message,
    )
