"""The in-flight calibration baseline of the maneuver estimator: the air-data biases and the
clean airplane's longitudinal derivatives estimated from a maneuver flown where the airplane
is known clean.

The airspeed and vane calibration biases are constant over a flight, the ice is not; so are
the real airplane's clean derivatives, which the model knows to about 10 %
(:data:`pyicing.identify.truth_model.SPREADS`), as much as the whole of the ice's effect on
them (Table 1's factors are about -0.1). A calibration segment (the same maneuver at the same
condition, flown clean, e.g. right after take-off, measured by the same sensors) is fitted by
the equation error (:class:`~pyicing.identify.equation_error.EquationError`) with both
severities fixed at 0 and free:

* the biases of :data:`~pyicing.identify.equation_error.CONSIDERED_BIASES` (the vane's
  alpha, the calibrated airspeed), and
* the clean-derivative factors ``aero/uncertainty/k-<derivative>`` of :data:`DERIVATIVES`
  (the XML's model-uncertainty inputs: JSBSim computes the aerodynamics with them),

jointly, by maximum a posteriori with a Gaussian prior on each (the a priori weighting of
Maine & Iliff, "Identification of dynamic systems", NASA RP-1138, 1985, ch. 5 and 7): a bias's
is the sensors' description (zero mean, their bias RMS: the biases are drawn so), a factor's
is 1 with the stated spread's sigma (a uniform of half-width a has a sigma of a / sqrt(3)).
With the prior's two moments the draw's, the estimate's error covariance is
(J' R^-1 J + P0^-1)^-1 (corrected for colored residuals, the data's share times the measured
:data:`DATA_VARIANCE_FACTOR`) whatever the shape of the draw, to first order; a box (the
biases' 5 RMS, the factors' stated half-width) only keeps the fit where the model is defined.
The icing record is then identified against that baseline
(:func:`pyicing.identify.maneuver.identify_maneuver`): the biases subtracted from its air data
(and from the crew's condition), the factors written to the estimator's models, their joint
covariance considered in the severities' (:meth:`Calibration.shifts`).

``derivatives=()`` is the air-data calibration alone (the two biases within their box, no
prior), as before the derivatives were calibrated.

Assumptions (docs/identify.md, "The calibration baseline"): the segment is ice-free, the
biases and the airplane (its derivatives, weight and CG: a few minutes' fuel apart) do not
change between it and the icing record, the same condition.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from ..flight.trim import TrimRequest
from . import solver
from .equation_error import (
    CONSIDERED_BIASES,
    EE_KINEMATICS,
    EE_MEASURED,
    EquationError,
    bias_rms,
    default_evaluation_rate_hz,
)
from .maneuver import Maneuver, checked_measurements
from .result import flown_condition
from .truth_model import LONGITUDINAL, SPREADS

# The biases' search range: +/- this many RMS of the sensors' bias (their description), or
# of FALLBACK_RMS when the record carries none; a draw beyond 5 RMS has a chance of 6e-7.
SPAN_RMS = 5.0
FALLBACK_RMS = {"alpha_deg": 0.5, "calibrated_airspeed_kts": 1.5}  # the production grade's
CLEAN = (0.0, 0.0)
# The clean derivatives a clean 10 s 3-2-1-1 informs beyond their prior (docs/identify.md,
# "The calibration baseline": measured, the posterior sigma over the prior's). CD0 is not
# among them: the per-channel bias takes its constant part, and what is left (its share of
# the drag's change with the dynamic pressure, a few percent of 0.12 g) is below nx's noise.
DERIVATIVES = ("CLalpha", "Cmalpha", "Cmq", "Cmde")
FACTOR = "aero/uncertainty/k-{}"  # the XML's model-uncertainty input of a derivative
# The channels whose time skew to the pitch-rate gyro (the equation error's time base) is
# calibrated: those the pitching moment and the lift are fitted from besides the gyro.
SKEWS = ("alpha_deg", "nz_g", "elevator_deg")
SKEW = "skew_sec/{}"  # a skew's name among the calibration's parameters
SKEW_REFERENCE = "q_rad_sec"
# The finite-difference step of every calibrated quantity, in its prior's sigmas (the
# model is nearly affine in each: the factors multiply its terms, the biases shift a state).
FD_PRIOR_SIGMAS = 0.2
# The joint calibration evaluates the model at the maneuver estimator's default rate
# (equation_error.default_evaluation_rate_hz: 20 Hz, every second sample of the research
# gyro): measured on a light-turbulence segment (seed 13), the factors and skews moved by
# less than their sigma and their sigmas by under 15 % against every sample, in half the
# time (docs/identify.md, "The calibration baseline").
# The data's share of the covariance, H^-1 G H^-1 (G the colored-residual information, corrected
# for the fit's leverage), times this: measured on development seed 7 (light turbulence, research
# sensors, on the model, cases 0-79 of bench/identify.py's draws; docs/identify-accuracy.md, "The
# calibration's own intervals"). There each calibration's error is its first-order prediction
# H^-1 (J' R^-1 e - u) at the true values (to 1-3 % of its spread: not the nonlinearity, the
# finite differences or the stopping), and the prior's share is as stated; but the data's share
# H^-1 J' R^-1 e, over the 80 segments, has an RMS 1.07-1.32 times G's (the vane's and the
# accelerometer's skews 1.32 and 1.24, Cm_alpha 1.21; the elevator's skew 0.90), and 0.98-1.28
# times G's computed from the true residuals at every lag untapered: the residuals are not the
# stationary process independent of the sensitivities the formula assumes (the sensitivities'
# own noise, 2 % of their power, and a variance following the maneuver were measured and are not
# it). 1.5 is the variance factor at which the mean z^2 of the nine is 1 on those segments.
DATA_VARIANCE_FACTOR = 1.5
TOLERANCE_PRIOR_SIGMAS = 1e-3  # converged when no quantity moves more than this
MAX_ITERATIONS = 20
MAX_HALVINGS = 12


def advanced(measurements: pd.DataFrame, skew_sec: Mapping[str, float], causal: bool = False) -> pd.DataFrame:
    """Each channel of ``skew_sec`` that many seconds earlier: its value at t + skew, by
    band-limited interpolation between its own samples (a row it had no sample at stays NaN).
    The inverse of a latency (:func:`pyicing.identify.truth_model.delayed`).

    ``causal=True`` interpolates linearly between the two samples around t + skew instead
    (before the first and after the last sample, those held): the shift an estimator running
    in flight can make as the samples arrive (the band-limited one needs the whole record).
    The recursive estimators use it, so that the batch run and the in-flight one are the same
    bit for bit; its smoothing of the noise (below) is theirs.

    The shift is the ideal fractional delay, an all-pass filter (each Fourier component of the
    channel's samples turned by its phase, :func:`fractional_advance`): it keeps the power of
    the sensor's white noise at any skew. Linear interpolation between samples (as before 24
    December 2026) averages two noisy samples at a fraction f of the step, which leaves
    (1 - f)^2 + f^2 of the noise's variance: fitted, a skew then lowers the cost by smoothing
    noise, not by aligning the channels (on-model, where every true skew is 0, the research
    vane's and accelerometer's were calibrated at 2-3 ms with sigmas of 0.6-0.8 ms, and the
    tail moved with them; docs/identify-accuracy.md, "The on-model misses").

    Parameters
    ----------
    measurements : pandas.DataFrame
        Indexed by time, s.
    skew_sec : mapping of str to float
        A channel to its skew, s (positive: the channel lags).
    causal : bool, optional
        Linear interpolation between neighbouring samples (default False: band-limited).

    Returns
    -------
    pandas.DataFrame
        A copy (its ``attrs`` kept).
    """
    bare = pd.DataFrame(measurements, copy=False)  # read without the attrs (a column read copies them)
    out = bare.copy()
    t = measurements.index.to_numpy(dtype=float)
    for channel, skew in skew_sec.items():
        if skew != 0.0:
            values = bare[channel].to_numpy(dtype=float)
            valid = np.isfinite(values)
            if causal:
                out[channel] = np.where(valid, np.interp(t + float(skew), t[valid], values[valid]), np.nan)
                continue
            shifted = np.full(len(values), np.nan)
            samples = t[valid]
            step = float(np.median(np.diff(samples))) if len(samples) > 1 else 1.0
            shifted[valid] = fractional_advance(values[valid], float(skew) / step)
            out[channel] = shifted
    out.attrs = dict(measurements.attrs)
    return out


def fractional_advance(samples: np.ndarray, fraction: float) -> np.ndarray:
    """Uniform ``samples`` advanced by ``fraction`` of their step (any real number): the values
    at n + fraction of the band-limited signal through them, the line through the first and the
    last sample taken out first (so the record's periodic extension has no jump) and added back
    advanced; every other Fourier component turned by its phase, its amplitude kept.

    Parameters
    ----------
    samples : numpy.ndarray
        One channel's samples, uniformly spaced, finite.
    fraction : float
        The advance, in samples (positive: later values brought earlier).

    Returns
    -------
    numpy.ndarray
        The advanced samples, as many.
    """
    x = np.asarray(samples, dtype=float)
    n = len(x)
    if n < 2 or fraction == 0.0:
        return x.copy()
    k = np.arange(n, dtype=float)
    slope = (x[-1] - x[0]) / (n - 1)
    rest = x - (x[0] + slope * k)
    phase = np.exp(2j * np.pi * np.fft.rfftfreq(n) * fraction)
    if n % 2 == 0:  # the Nyquist component is real: its phase cannot be turned, only kept
        phase[-1] = np.cos(np.pi * fraction)
    return np.fft.irfft(np.fft.rfft(rest) * phase, n) + x[0] + slope * (k + fraction)


def factor_property(derivative: str) -> str:
    """The XML input of a clean derivative's factor.

    Parameters
    ----------
    derivative : str
        One of :data:`pyicing.identify.truth_model.LONGITUDINAL`.

    Returns
    -------
    str
        ``aero/uncertainty/k-<derivative>``.
    """
    return FACTOR.format(derivative)


@dataclass(frozen=True)
class Calibration:
    """What a clean calibration segment gives: the air-data biases and the clean-derivative
    factors, with their joint covariance.

    Parameters
    ----------
    channels : tuple of str
        The channels calibrated (:data:`CONSIDERED_BIASES`: ``calibrated_airspeed_kts``,
        ``alpha_deg``).
    biases : tuple of float
        Each channel's estimated bias (measured minus true), in its unit (kt, deg).
    factors : tuple of str
        The factors calibrated (``aero/uncertainty/k-*``, :func:`factor_property`), empty for the
        air-data calibration alone.
    values : tuple of float
        Each factor's estimate (1: the model as derived).
    covariance : tuple of tuple of float
        The joint covariance of :attr:`parameters` (the channels' then the factors'), corrected
        for colored residuals, in their units squared.
    converged : bool
        The fit converged, nothing at the end of its range.
    message : str
        How the fit ended.
    prior_sigmas : tuple of float, optional
        The prior's sigma of each of :attr:`parameters` (empty: no prior, the air-data
        calibration alone).
    skews : tuple of str, optional
        The channels whose time skew to the pitch-rate gyro was calibrated (:data:`SKEWS`).
    skew_sec : tuple of float, optional
        Each one's skew, s (positive: it lags the gyro; :func:`advanced` takes it out).
    """

    channels: tuple[str, ...]
    biases: tuple[float, ...]
    factors: tuple[str, ...]
    values: tuple[float, ...]
    covariance: tuple[tuple[float, ...], ...]
    converged: bool
    message: str
    prior_sigmas: tuple[float, ...] = ()
    skews: tuple[str, ...] = ()
    skew_sec: tuple[float, ...] = ()

    @property
    def parameters(self) -> tuple[str, ...]:
        """The channels, the factors, then the skews (``skew_sec/<channel>``): the covariance's order.

        Returns
        -------
        tuple of str
        """
        return self.channels + self.factors + tuple(SKEW.format(c) for c in self.skews)

    def sigma(self, name: str) -> float:
        """A channel's bias or a factor's standard deviation, in its unit.

        Parameters
        ----------
        name : str
            One of :attr:`parameters`.

        Returns
        -------
        float
            The square root of its variance.
        """
        i = self.parameters.index(name)
        return math.sqrt(max(self.covariance[i][i], 0.0))

    def properties(self) -> dict[str, float]:
        """The factors as model inputs (what the estimators write to their models).

        Returns
        -------
        dict of str to float
            Property to value.
        """
        return dict(zip(self.factors, self.values, strict=True))

    def corrected(self, measurements: pd.DataFrame, causal: bool = False) -> pd.DataFrame:
        """The measurements with the biases subtracted and the skews taken out (:func:`advanced`;
        their ``attrs`` kept).

        Parameters
        ----------
        measurements : pandas.DataFrame
            A record of the same flight (the same sensors).
        causal : bool, optional
            The skews taken out as an estimator in flight can (:func:`advanced`'s ``causal``;
            default False).

        Returns
        -------
        pandas.DataFrame
            A copy, each calibrated channel less its bias, each skewed one advanced.
        """
        out = measurements.copy()
        for channel, bias in zip(self.channels, self.biases, strict=True):
            out[channel] = out[channel] - bias
        out.attrs = dict(measurements.attrs)
        return advanced(out, dict(zip(self.skews, self.skew_sec, strict=True)), causal=causal)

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

    def shifts(self, names: tuple[str, ...] | None = None) -> list[dict[str, float]]:
        """The calibration's uncertainty as independent joint errors: the columns of the
        square root of the covariance of ``names`` (each a one-sigma error of the biases and
        the factors together, the considered errors; their sum of outer products is that
        covariance, the correlations included).

        Parameters
        ----------
        names : tuple of str, optional
            Of :attr:`parameters` (default all): the marginal covariance of these (the output
            error's: the vane's bias moves no trim).

        Returns
        -------
        list of dict of str to float
            One mapping of name to shift (a bias, kt or deg; a factor's change) per error.

        Raises
        ------
        ValueError
            A name not among :attr:`parameters`.
        """
        names = self.parameters if names is None else tuple(names)
        unknown = sorted(set(names) - set(self.parameters))
        if unknown:
            raise ValueError(f"the calibration has no {unknown}: it has {', '.join(self.parameters)}")
        index = [self.parameters.index(n) for n in names]
        values, vectors = np.linalg.eigh(np.array(self.covariance, dtype=float)[np.ix_(index, index)])
        root = vectors * np.sqrt(np.clip(values, 0.0, None))
        return [dict(zip(names, map(float, root[:, k]), strict=True)) for k in range(len(names))]

    def as_dict(self) -> dict:
        """The calibration as plain values (for a result's provenance).

        Returns
        -------
        dict
            Every field, and each channel's bias and each factor's value with its sigma by name.
        """
        out = {
            "channels": list(self.channels),
            "biases": list(self.biases),
            "factors": list(self.factors),
            "values": list(self.values),
            "covariance": [list(row) for row in self.covariance],
            "converged": self.converged,
            "message": self.message,
            "prior_sigmas": list(self.prior_sigmas),
            "skews": list(self.skews),
            "skew_sec": list(self.skew_sec),
        }
        pairs = zip(self.channels, self.biases, strict=True)
        out["by_channel"] = {c: {"bias": b, "sigma": self.sigma(c)} for c, b in pairs}
        out["by_factor"] = {
            f: {"value": v, "sigma": self.sigma(f)} for f, v in zip(self.factors, self.values, strict=True)
        }
        return out


def _checked_names(what: str, names, allowed: tuple[str, ...]) -> tuple[str, ...]:
    if isinstance(names, str):
        raise ValueError(f"{what} must be a tuple of names of {', '.join(allowed)}, got {names!r}")
    out = tuple(names)
    unknown = [d for d in out if d not in allowed]
    if unknown or len(set(out)) != len(out):
        why = f"unknown {unknown}" if unknown else "a name twice"
        raise ValueError(f"{what} must be distinct names of {', '.join(allowed)}: {why} in {out!r}")
    return out


def calibrate(
    baseline: pd.DataFrame,
    *,
    condition: TrimRequest | None = None,
    maneuver: Maneuver | dict | None = None,
    pitch_gust: bool = True,
    kinematics: bool = True,
    evaluation_rate_hz: float | None = None,
    derivatives: tuple[str, ...] = DERIVATIVES,
    skews: tuple[str, ...] = SKEWS,
) -> Calibration:
    """The air-data biases, the clean derivatives' factors and the channels' time skews from a
    calibration segment flown clean.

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
    derivatives : tuple of str, optional
        The clean derivatives whose factors are calibrated, of
        :data:`pyicing.identify.truth_model.LONGITUDINAL` (default :data:`DERIVATIVES`).
    skews : tuple of str, optional
        The channels whose time skew to the pitch-rate gyro is calibrated (default
        :data:`SKEWS`). ``derivatives=()`` and ``skews=()``: the air-data biases alone (no
        prior, as before anything else was calibrated).

    Returns
    -------
    Calibration
        The biases of :data:`CONSIDERED_BIASES`, the factors, the skews, their joint covariance.

    Raises
    ------
    ValueError
        A record the maneuver estimator refuses, one without its condition or maneuver, or
        an unknown or repeated derivative or channel.
    """
    if not isinstance(baseline, pd.DataFrame):
        raise ValueError(f"baseline must be a measurement DataFrame (the clean calibration segment), got {baseline!r}")
    derivatives = _checked_names("derivatives", derivatives, LONGITUDINAL)
    skewable = tuple(c for c in EE_MEASURED + EE_KINEMATICS if c != SKEW_REFERENCE)
    skews = _checked_names("skews", skews, skewable)
    attrs = baseline.attrs or {}
    request = flown_condition(condition, attrs, "calibration segment's condition")
    if maneuver is None and "maneuver" not in attrs:
        raise ValueError("give the calibration segment's maneuver: its measurements do not carry it")
    flown = maneuver if isinstance(maneuver, Maneuver) else Maneuver.from_dict(maneuver or attrs["maneuver"])
    baseline = checked_measurements(baseline, flown, EE_MEASURED + (EE_KINEMATICS if kinematics else ()))
    factors = tuple(factor_property(d) for d in derivatives)
    if evaluation_rate_hz is None and (factors or skews):
        evaluation_rate_hz = default_evaluation_rate_hz(baseline)
    options = (request, pitch_gust, kinematics, evaluation_rate_hz)
    ee = EquationError(baseline, *options, properties=dict.fromkeys(factors, 1.0))
    rms = bias_rms(attrs)
    bias_sigmas = np.array([rms.get(c) or FALLBACK_RMS[c] for c in CONSIDERED_BIASES])
    if not factors and not skews:
        return _air_data(ee, bias_sigmas, pitch_gust)
    n_bias, n_factor = len(CONSIDERED_BIASES), len(factors)
    # The prior: independent biases and factors; each channel's latency uniform on [0, L]
    # and independent (:data:`SPREADS`), so a skew to the gyro, their difference, has a
    # variance of 2 L^2 / 12 and any two share the gyro's L^2 / 12.
    latency_variance = SPREADS["latency_sec"] ** 2 / 12.0
    skew_covariance = latency_variance * (np.eye(len(skews)) + 1.0)
    covariance0 = np.zeros((n_bias + n_factor + len(skews),) * 2)
    covariance0[:n_bias, :n_bias] = np.diag(bias_sigmas**2)
    factor_sigmas = np.array([SPREADS[d] / math.sqrt(3.0) for d in derivatives])
    covariance0[n_bias : n_bias + n_factor, n_bias : n_bias + n_factor] = np.diag(factor_sigmas**2)
    covariance0[n_bias + n_factor :, n_bias + n_factor :] = skew_covariance
    root = np.linalg.cholesky(covariance0)  # the quantities are means + root u, u ~ N(0, I)
    means = np.concatenate([np.zeros(n_bias), np.ones(n_factor), np.zeros(len(skews))])
    # The box, in u (the lower-triangular root leaves the biases and factors their own u):
    # the biases' 5 RMS, the factors' stated half-width; the skews none (their prior holds them).
    upper = np.concatenate([np.full(n_bias, SPAN_RMS), np.full(n_factor, math.sqrt(3.0)), np.full(len(skews), np.inf)])
    reference = ee.measured
    by_skews: dict[tuple, EquationError] = {(0.0,) * len(skews): ee}
    gust = {"q": ee.q_gust}

    def values(u) -> np.ndarray:
        return means + root @ np.asarray(u, dtype=float)

    def estimator(v) -> EquationError:
        # The segment advanced by the skews (one estimator per skew, the model shared).
        key = tuple(float(x) for x in v[n_bias + n_factor :])
        if key not in by_skews:
            shifted = EquationError(advanced(baseline, dict(zip(skews, key, strict=True))), *options)
            shifted.model, shifted.properties = ee._prepared(CLEAN), dict(ee.properties)
            by_skews[key] = shifted
        return by_skews[key]

    def at(v):
        e = estimator(v)
        return (
            e,
            e.shifted(dict(zip(CONSIDERED_BIASES, v[:n_bias], strict=True))),
            dict(zip(factors, v[n_bias : n_bias + n_factor], strict=True)),
        )

    def predict(u) -> np.ndarray:
        e, shifted, properties = at(values(u))
        e.q_gust = gust["q"]
        with shifted, e.modified(properties):
            # The skewed record's own measured quantities: the prediction less their change.
            return e.predict(CLEAN) - (e.measured - reference)

    def gust_at(u) -> None:
        e, shifted, properties = at(values(u))
        with shifted, e.modified(properties):
            e.update_gust(CLEAN)
        gust["q"] = e.q_gust

    u = np.zeros(len(means))
    gust_at(u)
    fit = _PriorFit(predict, reference, -upper, upper)
    if pitch_gust:  # the gust reconstructed near the solution, then solved with it
        u = fit.solve(u, tolerance=0.05, confirm=False)
        gust_at(u)
        fit = _PriorFit(predict, reference, -upper, upper, sensitivities=fit.j)
    u = fit.solve(u, tolerance=TOLERANCE_PRIOR_SIGMAS)
    covariance = root @ fit.covariance(u) @ root.T
    v = values(u)
    names = CONSIDERED_BIASES + factors
    edge = [n for n, x, b in zip(names, u, upper, strict=False) if abs(x) >= b - 1e-9]
    late = [c for c, x in zip(skews, v[n_bias + n_factor :], strict=True) if abs(x) > SPREADS["latency_sec"]]
    message = fit.message + (f"; at the end of its range: {', '.join(edge)}" if edge else "")
    message += f"; a skew beyond the stated latencies: {', '.join(late)}" if late else ""
    return Calibration(
        channels=CONSIDERED_BIASES,
        biases=tuple(float(x) for x in v[:n_bias]),
        factors=factors,
        values=tuple(float(x) for x in v[n_bias : n_bias + n_factor]),
        covariance=tuple(tuple(float(x) for x in row) for row in covariance),
        converged=fit.converged and not edge and not late,
        message=message,
        prior_sigmas=tuple(float(x) for x in np.sqrt(np.diag(covariance0))),
        skews=skews,
        skew_sec=tuple(float(x) for x in v[n_bias + n_factor :]),
    )


def considered_equation_error(
    calibration: Calibration,
    ee: EquationError,
    record: pd.DataFrame,
    condition: TrimRequest,
    *,
    kinematics: bool = True,
    evaluation_rate_hz: float | None = None,
) -> list:
    """The equation error's ``consider`` predictions of a calibration's joint errors
    (:meth:`Calibration.shifts`): each the prediction with the biases' shift applied to the
    states, the factors' to the model and, for a skew's, of the record advanced by it, less
    the change that makes in the measured quantities.

    Parameters
    ----------
    calibration : Calibration
        The calibration ``record`` was corrected by.
    ee : pyicing.identify.equation_error.EquationError
        The estimator of the corrected record (its model carries the calibration's factors).
    record : pandas.DataFrame
        The corrected record (:meth:`Calibration.corrected`).
    condition : TrimRequest
        The estimator's condition.
    kinematics, evaluation_rate_hz
        As the estimator's.

    Returns
    -------
    list of callable
        Each ``prediction(theta)`` (:func:`pyicing.identify.solver.solve`'s ``consider``).
    """

    def rebuild(skew):
        other = EquationError(
            advanced(record, skew), condition, ee.pitch_gust, kinematics, evaluation_rate_hz, properties=ee.properties
        )
        other.model = ee._prepared(CLEAN)  # one model: the shared JSBSim instance

        def follows(prediction):
            def followed(theta) -> np.ndarray:
                other.q_gust = ee.q_gust  # the pitch gust as reconstructed at the estimate
                return prediction(theta)

            return followed

        return other, follows

    return _considered(calibration, ee, rebuild, None)


def considered_output_error(calibration: Calibration, oe, record: pd.DataFrame, input_start_sec: float) -> list:
    """The output error's ``consider`` predictions of a calibration's joint errors: the
    airspeed's moves its trim, the factors' its model, a skew's the record it flies and
    compares with (the vane's bias moves nothing the solver's bias on alpha does not take).

    Parameters
    ----------
    calibration : Calibration
        The calibration ``record`` was corrected by.
    oe : pyicing.identify.output_error.OutputError
        The estimator of the corrected record.
    record : pandas.DataFrame
        The corrected record (:meth:`Calibration.corrected`).
    input_start_sec : float
        When the input starts, s (the estimator's).

    Returns
    -------
    list of callable
        Each ``prediction(theta)``.
    """
    from .output_error import OutputError  # the maneuver module's, imported with it

    def rebuild(skew):
        other = OutputError(advanced(record, skew), oe.condition, input_start_sec, properties=oe.properties)
        return other, lambda prediction: prediction

    names = ("calibrated_airspeed_kts", *calibration.factors, *(SKEW.format(c) for c in calibration.skews))
    return _considered(calibration, oe, rebuild, names)


def _considered(calibration: Calibration, estimator, rebuild, names) -> list:
    """Each joint error's prediction: the estimator's own considered shift without a skew;
    with one, a rebuilt estimator's (the record advanced by it) less its measured change."""
    skewed = {SKEW.format(c): c for c in calibration.skews}
    out = []
    for shift in calibration.shifts(names):
        skew = {skewed[k]: v for k, v in shift.items() if k in skewed}
        rest = {k: v for k, v in shift.items() if k not in skewed}
        if not any(skew.values()):
            out.extend(estimator.considered_shifts([rest]))
            continue
        other, follows = rebuild(skew)
        (prediction,) = other.considered_shifts([rest])
        change = np.nan_to_num(np.asarray(other.measured, dtype=float) - np.asarray(estimator.measured, dtype=float))

        def shifted(theta, prediction=follows(prediction), change=change) -> np.ndarray:  # noqa: B008
            return prediction(theta) - change

        out.append(shifted)
    return out


def _air_data(ee: EquationError, bias_sigmas: np.ndarray, pitch_gust: bool) -> Calibration:
    """The air-data biases alone, within +/- SPAN_RMS of their RMS (no prior): the severities'
    solver on the two biases mapped onto its box."""
    spans = SPAN_RMS * bias_sigmas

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
    return Calibration(
        channels=CONSIDERED_BIASES,
        biases=tuple(float(v) for v in biases(solution.theta).values()),
        factors=(),
        values=(),
        covariance=tuple(tuple(float(v) for v in row) for row in covariance),
        converged=solution.converged and not at_bound,
        message=message,
    )


class _PriorFit:
    """Maximum a posteriori of u (each quantity in its prior's sigmas, prior N(0, I)) within the
    box [lower, upper]: the severities' solver's cost (:mod:`pyicing.identify.solver`: the
    concentrated likelihood, R re-estimated from the residuals, a bias per channel projected
    out) plus u'u, by Gauss-Newton with finite-difference sensitivities kept while the steps
    succeed and recomputed at the solution to confirm it."""

    def __init__(self, predict, measured: np.ndarray, lower: np.ndarray, upper: np.ndarray, sensitivities=None):
        z = np.asarray(measured, dtype=float)
        self.mask = np.isfinite(z)
        self.z0 = np.where(self.mask, z, 0.0)
        self.counts = self.mask.sum(axis=0)
        signal = np.array([np.std(z[self.mask[:, k], k]) for k in range(z.shape[1])])
        self.floor = (solver.RELATIVE_FLOOR * np.maximum(signal, 1e-12)) ** 2
        self.predict, self.lower, self.upper = predict, lower, upper
        self.cache: dict[tuple, np.ndarray] = {}
        self.sensitivities = sensitivities  # a nearby problem's, to start with
        self.converged, self.message = False, f"stopped after {MAX_ITERATIONS} iterations"

    def model(self, u: np.ndarray) -> np.ndarray:
        key = tuple(float(x) for x in u)
        if key not in self.cache:
            y = np.asarray(self.predict(u), dtype=float)
            if y.shape != self.z0.shape or not np.isfinite(y[self.mask]).all():
                raise ValueError(f"the calibration's prediction at {key} is not finite where measured")
            self.cache[key] = np.where(self.mask, y, 0.0)
        return self.cache[key]

    def residuals(self, u: np.ndarray) -> np.ndarray:
        e = self.z0 - self.model(u)
        means = np.where(self.mask, e, 0.0).sum(axis=0) / np.maximum(self.counts, 1)
        return np.where(self.mask, e - means, 0.0)

    def jacobian(self, u: np.ndarray) -> np.ndarray:
        y0 = self.model(u)
        columns = []
        for i in range(len(u)):
            step = FD_PRIOR_SIGMAS if u[i] + FD_PRIOR_SIGMAS <= self.upper[i] else -FD_PRIOR_SIGMAS
            moved = u.copy()
            moved[i] += step
            change = (self.model(moved) - y0) / step
            means = np.where(self.mask, change, 0.0).sum(axis=0) / np.maximum(self.counts, 1)
            columns.append(np.where(self.mask, change - means, 0.0))
        return np.stack(columns)  # (p, N, K)

    def noise(self, e: np.ndarray) -> np.ndarray:
        return np.maximum((e * e).sum(axis=0) / self.counts, self.floor)

    def cost(self, u: np.ndarray, e: np.ndarray) -> float:
        # Twice the negative log posterior, R concentrated out (up to constants).
        return float((self.counts * np.log(self.noise(e))).sum() + u @ u)

    def step(self, u: np.ndarray, e: np.ndarray, j: np.ndarray) -> np.ndarray:
        """The relaxation (R re-estimated, the prior-weighted Gauss-Newton step, repeated) on
        the residuals linearized at ``u``, a quantity at the box's edge that the step would
        push out of it held there."""
        trial = u.copy()
        for _ in range(solver.MAX_RELAXATIONS):
            e_linear = e - np.einsum("i,ink->nk", trial - u, j)
            a = j / self.noise(e_linear)
            info = np.einsum("ink,jnk->ij", a, j) + np.eye(len(u))
            grad = np.einsum("ink,nk->i", a, e_linear) - trial
            free = np.ones(len(u), dtype=bool)
            d = np.zeros(len(u))
            for _ in range(len(u)):
                d = np.zeros(len(u))
                d[free] = np.linalg.solve(info[np.ix_(free, free)], grad[free])
                held = free & (((trial <= self.lower) & (d < 0)) | ((trial >= self.upper) & (d > 0)))
                if not held.any():
                    break
                free &= ~held
            moved = np.clip(trial + d, self.lower, self.upper)
            done = float(np.max(np.abs(moved - trial))) < TOLERANCE_PRIOR_SIGMAS / 100.0
            trial = moved
            if done:
                break
        return trial - u

    def solve(self, start: np.ndarray, tolerance: float, confirm: bool = True) -> np.ndarray:
        """The estimate from ``start`` to ``tolerance`` (prior sigmas); ``confirm``: with the
        sensitivities recomputed at the solution."""
        u = np.clip(np.asarray(start, dtype=float), self.lower, self.upper)
        e = self.residuals(u)
        j, j_at = (self.jacobian(u), u.copy()) if self.sensitivities is None else (self.sensitivities, None)
        confirmed = False  # once: the model is nearly affine, a second confirmation moves nothing
        for _ in range(MAX_ITERATIONS):
            d = self.step(u, e, j)
            now, accepted, moved = self.cost(u, e), False, 0.0
            for _ in range(MAX_HALVINGS):
                trial = np.clip(u + d, self.lower, self.upper)
                moved = float(np.max(np.abs(trial - u)))
                if moved < tolerance:
                    break
                e_trial = self.residuals(trial)
                if self.cost(trial, e_trial) <= now:
                    u, e, accepted = trial, e_trial, True
                    break
                d = d / 2.0
            if moved < tolerance or not accepted:
                if not confirm or confirmed or (j_at is not None and np.array_equal(j_at, u)):
                    self.converged = moved < tolerance
                    self.message = (
                        f"converged: no quantity moved more than {tolerance:g} of its prior sigma"
                        if self.converged
                        else "stopped: no step lowered the cost"
                    )
                    break
                j, j_at, confirmed = self.jacobian(u), u.copy(), True  # confirm at the solution
        self.j, self.j_at = j, j_at
        return u

    def covariance(self, u: np.ndarray) -> np.ndarray:
        """The estimate's error covariance at ``u`` (prior sigmas squared): H^-1 (f G + I) H^-1,
        H = J' R^-1 J + I, G the residuals' colored information (Morelli & Klein 1997, as the
        severities' solver), f :data:`DATA_VARIANCE_FACTOR` (measured), I the prior's."""
        j = self.j if self.j_at is not None and np.array_equal(self.j_at, u) else self.jacobian(u)
        e = self.residuals(u)
        a = j / self.noise(e)
        eye = np.eye(len(u))
        inverse = np.linalg.inv(np.einsum("ink,jnk->ij", a, j) + eye)
        colored = solver._colored_information(
            a, e, self.mask, max_lag=max(1, e.shape[0] // 2), leverage=(j, inverse), prior=True
        )
        out = inverse @ (DATA_VARIANCE_FACTOR * colored + eye) @ inverse
        return 0.5 * (out + out.T)
