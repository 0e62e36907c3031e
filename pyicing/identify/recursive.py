"""The recursive estimator: a running estimate of the wing and tail severities during
ordinary flight, turbulence the only excitation, while the ice accretes (docs/identify.md,
"The recursive estimator").

**Method.** A Kalman filter on five states: the two severities, each a random walk (the
ice may grow or shed at any time), and a bias per compared channel (nz, nx, pitch
acceleration: the sensors' biases and the slow offsets of the model's mismatch; random
walks too). The measurement is the equation error of :mod:`pyicing.identify.equation_error`,
*through the model*: at each update the JSBSim model is evaluated (dt = 0,
:func:`pyicing.identify.equations.evaluate_state`) at the measured state (vane alpha and
beta, gyro rates, airspeed, altitude, elevator; the maneuver estimator's Savitzky-Golay
filter of :data:`~pyicing.identify.smoothing.SMOOTHING_SEC`, centred half a window back, so
an estimate lags its data by 0.15 s: half the window and the derivative's two samples),
and its specific forces and pitch acceleration are compared with the accelerometers' and
the smoothed pitch rate's derivative (:func:`pyicing.identify.equations.rate_of`). The
sensitivities to the two severities are JSBSim's too: two more loaded models
at the estimate plus :data:`~pyicing.identify.solver.FD_STEP` of wing or of tail ice
(forward differences, as the solver takes them). Python computes no force.

* **The pitch gust** the vane does not see is reconstructed as the maneuver estimator does
  it, at :attr:`Tuning.gust_rate_hz` (at the update rate its input aliases), its slow
  part taken out (:data:`GUST_HIGH_PASS_SEC`), its sign that of a running least-squares
  gain (:data:`GUST_SIGN_SEC`); it is then an input, as in the maneuver estimator.
* **The start**: the first :attr:`Tuning.burn_in_sec` are a batch fit (one Gauss-Newton
  step, the biases projected out, R re-estimated three times), so ice present from the
  start is found from the fluctuations, not absorbed in the biases.
* **R** (diagonal) is not the sensors': the residuals are the model's mismatch in
  turbulence, colored. Each channel's R is the innovations' mean square over
  :attr:`Tuning.noise_time_sec` times (1 + rho) / (1 - rho), rho their lag-one
  autocorrelation, floored relative to the channel's scale.

**Speed.** Three models stay loaded for the whole record; their ice is moved by two
checked writes (:func:`~pyicing.identify.equations.set_severities`); the filter updates at
:attr:`Tuning.update_rate_hz` (5 Hz: the residuals' correlation makes faster updates
nearly as informative as fewer), three evaluations per update and one per gust sample
(alpha-dot iterated :data:`ALPHADOT_ITERATIONS` times, converged to 1e-15).

**The process noise, and why** (:attr:`Tuning.severity_rate`). A random walk of
intensity q (severity^2 per second) seen with information I (per second) is tracked with
a time constant tau = 1 / sqrt(q I), with an error variance sqrt(q / I) = 1 / (I tau).
The two targets pull q apart: a ramp is followed tau late (the 60 s detection target
needs tau well below 60 s), and the estimate's noise must stay far from 0.3 over an hour
(the no-false-alarm target, over some 3600 / tau independent stretches). In moderate
turbulence the wing's information (a sigma of 0.01-0.03 from 20 s) puts tau at 4-7 s at
sqrt(q) = 0.02 per sqrt(s), 7-12 s at the default, 0.012: detection is limited by the
estimate's noise, not its lag, and that noise is the model's mismatch wandering slowly in
hands-off flight, shifted by the airspeed and vane calibration biases (0.3 kt is 0.05 of
wing severity). The default was chosen on development seeds (ramps 101-104, clean hours
2001-2006, moderate turbulence, research sensors): at 0.012 the ramps were detected 4-6 s
after the truth (0.02: 1-2 s) and the clean hours' largest estimates were 0.04-0.18
(0.02: 0.06-0.21); the detection target leaves 60 s, the false-alarm one no margin to
spare. The biases'
process noise follows their own time constant, :attr:`Tuning.bias_time_sec`, relative to
each channel's R.

**Identifiable or not.** The information of the last :data:`IDENTIFIABLE_WINDOW_SEC`
alone (of the sensitivities' variation: their mean is the biases') gives each severity a
sigma; a surface above :data:`MAX_IDENTIFIABLE_SIGMA` is flagged not identifiable (in the
history's ``wing_identifiable``, ``tail_identifiable``; the result's ``converged`` False and
its message) and held: a Schmidt consider state, its covariance kept, its estimate not
moved, so a weakly seen surface cannot run off with the model's mismatch and pull the
other. Moderate turbulence with research sensors does not inform the tail.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from ..core.provenance import provenance
from ..flight.icing import Icing, Ramp
from ..flight.inputs import ElevatorTable
from ..flight.trim import TrimRequest
from ..jsbsim.columns import TIME_INDEX
from . import equations, smoothing, solver
from .equation_error import EE_MEASURED
from .experiment import IDENTIFICATION_CONDITION, SimulatedFlight, setup_flight
from .flight import SIM_RATE_HZ, check_rate, fly
from .gust import lag_step, lag_time_constant
from .maneuver import as_request
from .result import LOCATION_THRESHOLD, Z_95, ChannelFit, IdentificationResult, SurfaceEstimate, locate
from .sensors import SensorSuite, checked_times

METHOD = "recursive"
CHANNELS = ("nz_g", "nx_g", "qdot_rad_sec2")  # what the filter compares (the equation error's)
# The maneuver estimator's equation-error channels, and the lateral state the evaluations
# take (not the attitude: bank and flight path stay zero, see identify_recursive).
MEASURED = (*EE_MEASURED, "p_rad_sec", "r_rad_sec", "beta_deg")
MIN_RECORD_SEC = 30.0  # the shortest record taken: the burn-in and some filtering after it
MIN_GYRO_RATE_HZ = 20.0  # the pitch acceleration is the gyro's derivative: below 20 Hz it misses the gusts
MAX_IDENTIFIABLE_SIGMA = 0.1  # above it a surface is flagged not identifiable (its 95 % interval wider than +/- 0.2)
IDENTIFIABLE_WINDOW_SEC = 20.0  # the window of the information the flag is judged on
ALARM_SEVERITY = 0.3  # the alarm level (bench, CLI)
ALARM_HOLD_SEC = 5.0  # an alarm is the estimate above ALARM_SEVERITY for more than this
ALPHADOT_ITERATIONS = 3  # an evaluation's alpha-dot iterations: converged to 1e-15 after 3 (measured)
GUST_SIGN_SEC = 60.0  # the pitch gust's sign is judged on the least-squares gain of this long (weighted)
GUST_HIGH_PASS_SEC = 10.0  # the drive's mean is taken over this (the gust's scale time L/V is 3.4 s)
DEFAULT_RAMP = Ramp(onset_time_sec=30.0, transient_time_sec=60.0)  # the model's encounter: full ice over 60 s


def _positive(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a positive number, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class Tuning:
    """The filter's settings (module docstring: why these values).

    ``update_rate_hz`` (Hz, a divisor of the pitch-rate gyro's rate), ``severity_rate``
    (sqrt of the severities' random-walk intensity, severity per sqrt(s)),
    ``bias_time_sec`` (the biases' tracking time constant, s), ``noise_time_sec`` (the
    window of R's estimate, s), ``burn_in_sec`` (the batch fit the filter starts from, s),
    ``prior`` (wing, tail) and ``prior_sigma`` (clean until the data say otherwise, and how
    unsure), ``pitch_gust`` (reconstruct the pitch gust) and ``gust_rate_hz`` (the rate it
    is reconstructed at, a multiple of the update rate)."""

    update_rate_hz: float = 5.0
    severity_rate: float = 0.012
    bias_time_sec: float = 30.0
    noise_time_sec: float = 20.0
    burn_in_sec: float = 20.0
    prior: tuple[float, float] = (0.0, 0.0)
    prior_sigma: float = 0.5
    pitch_gust: bool = True
    gust_rate_hz: float = 10.0

    def __post_init__(self) -> None:
        names = ("update_rate_hz", "gust_rate_hz", "severity_rate", "bias_time_sec", "noise_time_sec", "burn_in_sec")
        for name in names:
            object.__setattr__(self, name, _positive(name, getattr(self, name)))
        check_rate(self.update_rate_hz)
        check_rate(self.gust_rate_hz)
        if not isinstance(self.pitch_gust, bool):
            raise ValueError(f"pitch_gust must be True or False, got {self.pitch_gust!r}")
        prior = tuple(self.prior)
        if len(prior) != 2 or not all(
            isinstance(v, int | float) and not isinstance(v, bool) and 0.0 <= v <= 1.0 for v in prior
        ):
            raise ValueError(f"prior must be two severities in [0, 1], got {self.prior!r}")
        object.__setattr__(self, "prior", (float(prior[0]), float(prior[1])))
        sigma = _positive("prior_sigma", self.prior_sigma)
        if sigma > 1.0:
            raise ValueError(f"prior_sigma must be at most 1 (the severities' range), got {sigma!r}")
        if self.burn_in_sec >= MIN_RECORD_SEC:
            raise ValueError(f"burn_in_sec must be below the shortest record, {MIN_RECORD_SEC:g} s")

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class RecursiveIdentification:
    """What :func:`identify_recursive` returns.

    ``history``: a DataFrame indexed by ``time_sec`` (the time of the newest sample each
    estimate used), columns ``wing_severity``, ``wing_sigma`` (the filter's),
    ``wing_information_sigma`` (the last 20 s alone's), ``wing_identifiable``, the same for
    ``tail``, ``pitch_gust_sign`` and the filter's biases (``bias_nz_g``, ...); ``result``:
    the :class:`~pyicing.identify.result.IdentificationResult` at the end of the record;
    ``identifiable``: both surfaces flagged identifiable at the end; ``estimator_sec``, ``estimator_cpu_sec``: the
    estimator's wall-clock and processor time (for the speed target: on a shared machine
    the processor time is the one core's work)."""

    history: pd.DataFrame
    result: IdentificationResult
    identifiable: bool
    estimator_sec: float
    estimator_cpu_sec: float


# --- input checks ------------------------------------------------------------------------


def _checked(measurements: pd.DataFrame, tuning: Tuning) -> tuple[np.ndarray, dict[str, tuple[np.ndarray, np.ndarray]]]:
    """The gyro's sample times and each measured channel's (times, values); ValueError for
    a record too short, a channel missing, NaN or infinite samples where its rate says one
    is due, rates that do not divide 120 Hz or are irregular."""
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


# --- the filter --------------------------------------------------------------------------


def _informed(info: np.ndarray) -> tuple[list[int], tuple[float, float]]:
    """The severities the information ``info`` (2 x 2) determines to a sigma of at most
    MAX_IDENTIFIABLE_SIGMA, and each one's sigma: jointly if both are, else each alone
    (the other held: a consider state), the better-informed one first."""
    diagonal = np.diag(info)
    alone = tuple(1.0 / math.sqrt(v) if v > 0 else math.inf for v in diagonal)
    try:
        joint = tuple(math.sqrt(v) if v > 0 else math.inf for v in np.diag(np.linalg.inv(info)))
    except np.linalg.LinAlgError:
        joint = (math.inf, math.inf)
    if max(joint) <= MAX_IDENTIFIABLE_SIGMA:
        return [0, 1], joint
    best = int(np.argmax(diagonal))
    if alone[best] <= MAX_IDENTIFIABLE_SIGMA:
        sigmas = list(alone)
        return [best], (sigmas[0], sigmas[1])
    return [], alone


class _Filter:
    """The Kalman filter: the two severities and a bias per channel; tiny dense algebra."""

    def __init__(self, tuning: Tuning, dt: float):
        self.t = tuning
        self.dt = dt
        n = 2 + len(CHANNELS)
        self.x = np.zeros(n)
        self.x[:2] = tuning.prior
        self.p = np.zeros((n, n))
        self.p[0, 0] = self.p[1, 1] = tuning.prior_sigma**2
        self.msq = np.zeros(3)  # innovations' mean square
        self.lag = np.zeros(3)  # and lag-one product
        self.previous = np.zeros(3)
        self.count = 0
        self.floor = np.full(3, 1e-30)  # R's floor (set from the measurements' scale)
        self.info = np.zeros((2, 2))  # the severities' information over IDENTIFIABLE_WINDOW_SEC
        # Its exponentially weighted sums: weight, per channel sum of j / sqrt(r), sum of j j' / r.
        self.sums = (0.0, np.zeros((3, 2)), np.zeros((2, 2)))

    def accumulate(self, sens: np.ndarray, r: np.ndarray) -> None:
        """Add an update's information to the window's: only the sensitivities' variation
        informs (their mean is the biases'), so the information is that of the demeaned
        sensitivities, sum (j - mean j)' R^-1 (j - mean j), exponentially weighted."""
        decay = math.exp(-self.dt / IDENTIFIABLE_WINDOW_SEC)
        n, first, second = self.sums
        scaled = sens / np.sqrt(r)[:, None]
        n = decay * n + 1.0
        first = decay * first + scaled
        second = decay * second + scaled.T @ scaled
        self.sums = (n, first, second)
        self.info = second - first.T @ first / n

    def noise(self) -> np.ndarray:
        rho = np.clip(self.lag / np.maximum(self.msq, 1e-300), 0.0, 0.95)
        return np.maximum(self.msq, self.floor) * (1.0 + rho) / (1.0 - rho)

    def burn_in(self, innovations: np.ndarray, sens: np.ndarray) -> None:
        """Start the filter from a batch fit of the burn-in (the severities held at the prior
        meanwhile): one Gauss-Newton step of the equation error on it, the biases projected
        out as the maneuver estimator's solver does (the airplane need not be clean at the
        start: the ice is found from the fluctuations, not from the mean), the severities
        the data do not inform left at the prior. ``innovations`` (n, 3): measured less
        model at the prior; ``sens`` (n, 3, 2) the sensitivities there."""
        n = len(innovations)
        j = sens - sens.mean(axis=0)
        prior = np.eye(2) / self.t.prior_sigma**2
        delta = np.zeros(2)
        # Three relaxation steps (as the maneuver estimator's solver re-estimates R): R from
        # the residuals at the current step (at the prior they hold the ice's own signal).
        for _ in range(3):
            residual = innovations - np.einsum("nki,i->nk", sens, delta)
            e = residual - residual.mean(axis=0)
            self.msq = (e * e).mean(axis=0)
            self.lag = (e[1:] * e[:-1]).mean(axis=0)
            r = self.noise()
            info = np.einsum("nki,nkj->ij", j, j / r[None, :, None])
            grad = np.einsum("nki,nk->i", j, (innovations - innovations.mean(axis=0)) / r[None, :])
            delta = np.linalg.solve(info + prior, grad)
        free = _informed(info)[0]
        for row in sens:  # the window's information starts with the burn-in's
            self.accumulate(row, r)
        if free:
            sub = np.ix_(free, free)
            kept = np.zeros(2)
            kept[free] = np.linalg.solve(info[sub] + prior[sub], grad[free])
            self.p[sub] = np.linalg.inv(info[sub] + prior[sub])
            delta = kept
        else:
            delta = np.zeros(2)
        theta = np.clip(self.x[:2] + delta, 0.0, 1.0)
        delta = theta - self.x[:2]
        self.x[:2] = theta
        residual = innovations - np.einsum("nki,i->nk", sens, delta)
        self.x[2:] = residual.mean(axis=0)
        e = residual - self.x[2:]
        self.msq = (e * e).mean(axis=0)
        self.lag = (e[1:] * e[:-1]).mean(axis=0)
        self.previous = e[-1]
        # The biases as well known as a mean of the burn-in's (correlated) samples.
        self.p[2:, 2:] = np.diag(self.noise() / n)

    def step(self, z: np.ndarray, h: np.ndarray, sens: np.ndarray) -> np.ndarray:
        """One update with measurement ``z``, the model's ``h`` at the estimate and its
        sensitivities ``sens`` (3 channels x 2 severities); returns the innovation."""
        t = self.t
        r = self.noise()
        q = np.empty(len(self.x))
        q[:2] = t.severity_rate**2 * self.dt
        # A random walk tracked with time constant T by information 1/(R dt) per second: q = R dt / T^2.
        q[2:] = r * self.dt / t.bias_time_sec**2
        self.p += np.diag(q)
        for i in range(2):  # no more unsure than the prior
            if self.p[i, i] > t.prior_sigma**2:
                scale = t.prior_sigma / math.sqrt(self.p[i, i])
                self.p[i, :] *= scale
                self.p[:, i] *= scale
        hm = np.hstack([sens, np.eye(3)])
        nu = z - h - self.x[2:]
        s = hm @ self.p @ hm.T + np.diag(r)
        k = self.p @ hm.T @ np.linalg.inv(s)
        # A surface the data do not inform (its information sigma above the flag's level) is
        # a consider state (Schmidt): its covariance is kept, its estimate not moved, so a
        # weakly seen severity cannot run off with the model's mismatch and pull the other.
        free = _informed(self.info)[0]
        for i in range(2):
            if i not in free:
                k[i, :] = 0.0
        self.x = self.x + k @ nu
        a = np.eye(len(self.x)) - k @ hm
        self.p = a @ self.p @ a.T + k @ np.diag(r) @ k.T
        self.x[:2] = np.clip(self.x[:2], 0.0, 1.0)
        self.accumulate(sens, r)
        # R from the innovations, exponentially weighted over noise_time_sec.
        w = min(1.0, self.dt / t.noise_time_sec)
        self.msq = (1 - w) * self.msq + w * nu * nu
        self.lag = (1 - w) * self.lag + w * nu * self.previous
        self.previous = nu
        self.count += 1
        return nu


RATE_STENCIL = 2  # equations.rate_of's reach, in samples on each side


class _Smoothed:
    """The measured channels on the gyro's samples, smoothed by the maneuver estimator's
    Savitzky-Golay filter (window SMOOTHING_SEC), and the pitch rate's derivative."""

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


def identify_recursive(
    measurements: pd.DataFrame,
    *,
    condition: TrimRequest | dict | None = None,
    tuning: Tuning | None = None,
    threshold: float = LOCATION_THRESHOLD,
) -> RecursiveIdentification:
    """Run the recursive estimator over a record of measurements.

    Every estimate uses only the samples up to its time (the history's index): the record
    is processed as it would be in flight, a window at a time.

    Parameters
    ----------
    measurements : pandas.DataFrame
        Indexed by ``time_sec``, at least :data:`MIN_RECORD_SEC` s, the channels of
        :data:`MEASURED` each at its own uniform rate (NaN between a slower sensor's
        samples, nowhere else), as :meth:`pyicing.identify.sensors.SensorSuite.measure`
        makes them.
    condition : TrimRequest or dict, optional
        The loading flown (weight, CG: what the crew knows); altitude and airspeed are
        measured. Default ``measurements.attrs["condition"]``.
    tuning : Tuning, optional
        The filter's settings (default :class:`Tuning` ()).
    threshold : float
        Severity at or above which a surface counts as iced (default 0.2).

    Returns
    -------
    RecursiveIdentification

    Raises
    ------
    ValueError
        Before any model is loaded: a record too short, a channel missing, NaN or
        infinite samples where a sensor's rate has one, rates that do not divide 120 Hz,
        a gyro slower than 20 Hz, an update rate that does not divide the gyro's; a bad
        condition, tuning or threshold.
    """
    tuning = Tuning() if tuning is None else tuning
    if not isinstance(tuning, Tuning):
        raise ValueError(f"tuning must be a Tuning, got {tuning!r}")
    if isinstance(threshold, bool) or not isinstance(threshold, int | float) or not 0.0 < threshold < 1.0:
        raise ValueError(f"threshold must lie in (0, 1), got {threshold!r}")
    attrs = getattr(measurements, "attrs", {}) or {}
    grid, channels = _checked(measurements, tuning)
    if condition is None and "condition" not in attrs:
        raise ValueError("give the loading (condition=TrimRequest(...)): the measurements do not carry it")
    request = as_request(condition if condition is not None else attrs["condition"])
    clock, cpu = time.perf_counter(), time.process_time()
    data = _Smoothed(grid, channels)
    gyro_every = round(data.dt * SIM_RATE_HZ)  # simulation steps between two gyro samples
    update_every = round(SIM_RATE_HZ / tuning.update_rate_hz) // gyro_every  # gyro samples between updates
    gust_every = max(1, round(SIM_RATE_HZ / tuning.gust_rate_hz) // gyro_every)
    if tuning.pitch_gust and update_every % gust_every:
        raise ValueError(
            f"the gust's rate, {tuning.gust_rate_hz:g} Hz, must be a multiple of the update rate, "
            f"{tuning.update_rate_hz:g} Hz, and divide the gyro's {1.0 / data.dt:g} Hz"
        )
    half = data.window // 2
    dt = update_every * data.dt
    power_lever = float(np.mean(channels["power_lever_norm"][1][: max(1, round(1.0 / data.dt))]))
    models = [
        equations.prepared_model(tuning.prior, request.weight_lbs, request.cg_fraction, power_lever) for _ in range(3)
    ]
    span_ft = models[0].get("metrics/bw-ft")
    kf = _Filter(tuning, dt)
    evaluations = 0

    def state(model, k: int, q_gust: float) -> np.ndarray:
        nonlocal evaluations
        evaluations += 1
        return np.asarray(
            equations.evaluate_state(
                model,
                data.alpha_rad[k],
                data.q_rad_sec[k] - q_gust,
                data.cas[k],
                data.altitude[k],
                data.elevator[k],
                p_rad_sec=data.p_rad_sec[k],
                r_rad_sec=data.r_rad_sec[k],
                beta_rad=data.beta_rad[k],
                # Bank and flight-path angle left at zero (evaluate_state's default): given
                # the measured attitude, the hour of banking flight in moderate turbulence
                # raised 4 and 26 false alarms on two seeds (bench/identify_recursive.py),
                # against none without; the drive's high-pass takes the gravity offset out.
                alphadot_iterations=ALPHADOT_ITERATIONS,
            )
        )

    measured = np.column_stack([data.nz, data.nx, data.qdot])
    # R's floor, relative to each channel's scale as the maneuver estimator's solver sets it:
    # noise-free steady flight leaves residuals of round-off only.
    scale = np.maximum(np.abs(measured).mean(axis=0), measured.std(axis=0))
    kf.floor = (solver.RELATIVE_FLOOR * np.maximum(scale, 1e-12)) ** 2
    n_burn = max(2, round(tuning.burn_in_sec / dt))
    rows, burn = [], []
    gust, drive_mean, updates, gain, sign_sum, previous_drive = 0.0, 0.0, 0, 0.0, 0.0, 0.0
    step_every = gust_every if tuning.pitch_gust else update_every
    for k in range(half, len(grid) - half, step_every):
        theta = kf.x[:2].copy()
        update = (k - half) % update_every == 0
        if update or tuning.pitch_gust:
            equations.set_severities(models[0], theta)
            y0 = state(models[0], k, 0.0)
        if tuning.pitch_gust:
            # The pitch gust, reconstructed as the maneuver estimator does it
            # (pyicing.identify.equation_error.EquationError.update_gust): a first-order lag of
            # time constant 4 b / (pi V) of the model's inertial alpha-dot less the vane's, at
            # gust_rate_hz (at the update rate the lag's input aliases).
            tau = lag_time_constant(span_ft, y0[4])
            drive = y0[3] - data.alphadot_vane[k]
            # The pitch gust has no mean; the drive's slow part is the evaluation's (bank and
            # pitch attitude set to zero move the model's inertial alpha-dot): taken out.
            drive_mean += min(1.0, step_every * data.dt / GUST_HIGH_PASS_SEC) * (drive - drive_mean)
            gust = lag_step(gust, previous_drive, drive - drive_mean, step_every * data.dt, tau)
            previous_drive = drive - drive_mean
        if not update:
            continue
        if tuning.pitch_gust:
            # The gust's sign (module docstring): that of the least-squares gain, over the
            # last GUST_SIGN_SEC, of the pitch acceleration the gust makes on the residual
            # without it; the gust is then an input, as in the maneuver estimator.
            # (The aerodynamics are linear in the pitch rate: the gust of either sign is y0
            # plus or minus the change.)
            change = (state(models[0], k, gust) - y0)[:3]
            residual = measured[k, 2] - y0[2] - kf.x[4]
            decay = math.exp(-dt / GUST_SIGN_SEC)
            sign_sum = decay * sign_sum + change[2] * residual
            gain = 1.0 if sign_sum >= 0.0 else -1.0
            h = y0[:3] + gain * change
        else:
            h = y0[:3]
        moved = []
        for i, model in enumerate(models[1:]):
            step = solver.FD_STEP if theta[i] + solver.FD_STEP <= 1.0 else -solver.FD_STEP
            candidate = theta.copy()
            candidate[i] += step
            equations.set_severities(model, candidate)
            moved.append((state(model, k, gain * gust)[:3] - h) / step)
        sens = np.column_stack(moved)
        if updates < n_burn:
            burn.append((measured[k] - h, sens))
            if updates == n_burn - 1:
                kf.burn_in(np.asarray([b[0] for b in burn]), np.asarray([b[1] for b in burn]))
            updates += 1
            continue
        updates += 1
        kf.step(measured[k], h, sens)
        free, (iw, it) = _informed(kf.info)
        rows.append(
            (
                data.available[k],
                kf.x[0],
                math.sqrt(kf.p[0, 0]),
                iw,
                0 in free,
                kf.x[1],
                math.sqrt(kf.p[1, 1]),
                it,
                1 in free,
                gain,
                *kf.x[2:],
            )
        )
    estimator_sec, estimator_cpu_sec = time.perf_counter() - clock, time.process_time() - cpu
    columns = [
        TIME_INDEX,
        "wing_severity",
        "wing_sigma",
        "wing_information_sigma",
        "wing_identifiable",
        "tail_severity",
        "tail_sigma",
        "tail_information_sigma",
        "tail_identifiable",
        "pitch_gust_sign",
        *(f"bias_{c}" for c in CHANNELS),
    ]
    history = pd.DataFrame(rows, columns=columns).set_index(TIME_INDEX)
    history.index = np.round(history.index.to_numpy() * SIM_RATE_HZ) / SIM_RATE_HZ
    history.index.name = TIME_INDEX
    prov = provenance(
        {
            "function": "pyicing.identify.identify_recursive",
            "tuning": tuning.as_dict(),
            "threshold": threshold,
            "condition": asdict(request),
            "power_lever_norm": power_lever,
            "measurements": {
                "rows": len(measurements),
                "span_sec": float(measurements.index[-1] - measurements.index[0]),
                "sensors": (attrs.get("sensors") or {}).get("name"),
                "provenance": attrs.get("provenance"),
            },
        }
    )
    history.attrs = {"provenance": prov}
    result = _result(kf, threshold, evaluations, prov)
    return RecursiveIdentification(history, result, bool(result.converged), estimator_sec, estimator_cpu_sec)


def _result(kf: _Filter, threshold: float, evaluations: int, prov: dict) -> IdentificationResult:
    vw, vt, cwt = float(kf.p[0, 0]), float(kf.p[1, 1]), float(kf.p[0, 1])
    # The filter has one covariance, already counted for the residuals' correlation: it is
    # reported as both the corrected and the plain one.
    wing = SurfaceEstimate.of(float(kf.x[0]), vw, vw, threshold)
    tail = SurfaceEstimate.of(float(kf.x[1]), vt, vt, threshold)
    correlation = cwt / math.sqrt(vw * vt) if vw > 0 and vt > 0 else 0.0
    certain = all(
        (s.severity - Z_95 * s.sigma >= threshold) or (s.severity + Z_95 * s.sigma < threshold) for s in (wing, tail)
    )
    free = _informed(kf.info)[0]
    unidentified = [name for i, name in enumerate(("wing", "tail")) if i not in free]
    window = f"the last {IDENTIFIABLE_WINDOW_SEC:g} s"
    if unidentified:
        message = (
            f"not identifiable: {' and '.join(unidentified)}: the information of {window} gives a sigma above "
            f"{MAX_IDENTIFIABLE_SIGMA:g} (too little excitation: the estimate is held, no measurement)"
        )
    else:
        message = f"identifiable: the information of {window} gives both sigmas at most {MAX_IDENTIFIABLE_SIGMA:g}"
    rho = np.clip(kf.lag / np.maximum(kf.msq, 1e-300), -1.0, 1.0)
    fits = tuple(
        ChannelFit(c, float(math.sqrt(m)), float(r), float(b))
        for c, m, r, b in zip(CHANNELS, kf.msq, rho, kf.x[2:], strict=True)
    )
    return IdentificationResult(
        wing=wing,
        tail=tail,
        correlation=float(correlation),
        location=locate(wing.severity, tail.severity, threshold),
        location_certain=certain and not unidentified,
        threshold=threshold,
        method=METHOD,
        channels=fits,
        iterations=kf.count,
        evaluations=evaluations,
        converged=not unidentified,
        message=message,
        provenance=prov,
    )


# --- a simulated encounter ---------------------------------------------------------------


@dataclass(frozen=True)
class Encounter(SimulatedFlight):
    """A flight with ice accreting in turbulence: ``measurements`` (for the estimator) and
    ``truth`` (the flight's true signals, with the severities the aerodynamics saw)."""

    def truth_dict(self) -> dict:
        return {"icing": self.icing.as_dict(), **self._flown()}


def simulate_encounter(
    duration_sec: float,
    *,
    icing: Icing | None = None,
    turbulence: str = "moderate",
    sensor_grade: str | SensorSuite = "research",
    seed: int = 0,
    condition: TrimRequest = IDENTIFICATION_CONDITION,
    noise: bool = True,
    elevator: ElevatorTable | None = None,
) -> Encounter:
    """Trim the clean airplane (the ice's severity at t = 0, none before a ramp's onset),
    fly ``duration_sec`` with the controls held in ``turbulence`` while ``icing`` builds
    along its ramp, and measure the flight (:func:`pyicing.identify.flight.fly`, the same
    flight machinery as the maneuver experiment's).

    Parameters
    ----------
    duration_sec : float
        Seconds flown.
    icing : Icing, optional
        Default: full ice on both surfaces along :data:`DEFAULT_RAMP` (onset 30 s, 60 s to
        full ice, as the model's encounter script).
    turbulence, sensor_grade, seed, condition, noise
        As :func:`pyicing.identify.experiment.simulate_experiment`.
    elevator : ElevatorTable, optional
        Elevator (deg, added to the trim's) flown as well; default none: the controls held,
        the turbulence the only excitation.
    """
    duration = _positive("duration_sec", duration_sec)
    ice = Icing(wing=1.0, tail=1.0, ramp=DEFAULT_RAMP) if icing is None else icing
    if not isinstance(ice, Icing):
        raise ValueError(f"icing must be an Icing, got {ice!r}")
    if elevator is not None and not isinstance(elevator, ElevatorTable):
        raise ValueError(f"elevator must be an ElevatorTable or None, got {elevator!r}")
    setup = setup_flight(ice, sensor_grade, turbulence, seed, condition, noise)
    suite, air = setup.suite, setup.air
    truth = fly(setup.start, elevator, duration, ice, rate_hz=suite.max_rate_hz, properties=air.properties() or None)
    measurements = suite.measure(truth, setup.sensor_seed)
    measurements.attrs = {
        "condition": asdict(condition),
        "sensors": suite.as_dict(),
        "provenance": truth.attrs["provenance"]["parameters"].get("run"),
    }
    return Encounter(measurements, truth, ice, air, suite, int(seed))


def alarm_time(history: pd.DataFrame, surface: str, level: float = ALARM_SEVERITY, hold_sec: float = 0.0) -> float:
    """The first time ``surface``'s estimate has been above ``level`` for more than
    ``hold_sec`` (0: the first crossing), or NaN if never."""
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
    """The first time ``values`` (a true severity) reaches ``level``, or NaN."""
    above = np.flatnonzero(np.asarray(values) >= level)
    return float(np.asarray(times)[above[0]]) if len(above) else math.nan
