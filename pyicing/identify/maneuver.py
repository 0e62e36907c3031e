"""The maneuver-based estimator: wing and tail severity from at most 10 s of flight data
with a doublet or a 3-2-1-1 on the elevator.

Two ways of comparing the model with the measurements, the same two parameters (wing,
tail severity in [0, 1]), the same solver (:mod:`pyicing.identify.solver`: bounded
Gauss-Newton with finite-difference sensitivities, a bias per channel, the Cramér-Rao
bound corrected for colored residuals):

* **output error** (``method="output-error"``): for candidate severities the model is
  trimmed at the flight condition with that ice and flown (:func:`pyicing.identify.flight.fly`)
  with the measured elevator (its departure from the steady value before the input,
  added to the candidate's trim elevator); the pitch rate, the specific forces, alpha,
  pitch attitude and airspeed it flies are compared with the measured ones. Exact in calm
  air, unbiased by sensor noise; turbulence, which the model does not fly, accumulates in
  its response and dominates the residuals (docs/identify.md, "Method").
* **equation error** (``method="equation-error"``): for candidate severities the model is
  evaluated (JSBSim, dt = 0, :meth:`pyicing.jsbsim.model.C208B.evaluate`) at every measured
  state (alpha from the vane, pitch rate, airspeed, altitude, elevator, power lever; the
  pitch attitude, bank, sideslip, roll and yaw rates, which move the inertial alpha-dot
  the pitch gust is reconstructed from): its
  specific forces nz, nx and its pitch acceleration are compared with the accelerometers'
  and with the gyro's pitch rate differentiated. The measured air-relative state carries
  the gust, so turbulence does not accumulate; the pitch gust the vane cannot see (the
  gradient of the vertical gust along the airplane, MIL-F-8785C) is reconstructed from
  the vane under the frozen-turbulence hypothesis (``pitch_gust=True``) and scaled by its
  least-squares gain. Sensor noise in the states biases it slightly; noise-free it finds
  the wing to 0.002 and the tail 0.022 low (JSBSim's alpha-dot lags a step in flight, not
  in an evaluation).
* ``auto`` (the default) computes both, the output error started from the equation
  error's estimate, and keeps the one whose larger sigma is the smaller.

Python computes no force: JSBSim computes every prediction, through pyicing.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
from scipy.signal import savgol_filter

from ..core.provenance import provenance
from ..flight.icing import Icing
from ..flight.inputs import ElevatorTable
from ..flight.trim import TrimRequest, trim
from ..jsbsim.model import C208B
from ..paper import conditions
from . import equations, solver
from .flight import SIM_RATE_HZ, check_rate, fly
from .result import LOCATION_THRESHOLD, Z_95, ChannelFit, IdentificationResult, SurfaceEstimate, locate
from .sensors import checked_times

MAX_RECORD_SEC = 10.0  # the maneuver-based estimator takes at most this much flight
MIN_STEADY_SEC = 0.5  # steady flight before the input: the references are taken there
SHAPES = {
    # shape: (levels, widths as fractions of the input's duration)
    "doublet": ((1.0, -1.0), (0.5, 0.5)),
    # The 3-2-1-1 of the pilot system's table shape (systems/c208b-pilot.xml, pilot/input/history).
    "3-2-1-1": ((1.0, -1.0, 1.0, -1.0), (3 / 7, 2 / 7, 1 / 7, 1 / 7)),
}
DEFAULT_INPUT_SEC = {"doublet": 2.0, "3-2-1-1": 3.5}
METHODS = ("auto", "output-error", "equation-error")
OUTPUT_ERROR_CHANNELS = (
    "q_rad_sec",
    "nz_g",
    "nx_g",
    "alpha_deg",
    "theta_deg",
    "calibrated_airspeed_kts",
)
EQUATION_ERROR_CHANNELS = ("nz_g", "nx_g", "qdot_rad_sec2")
# What the equation error reads: the states it evaluates the model at, and what it compares.
EE_MEASURED = (
    "q_rad_sec",
    "nz_g",
    "nx_g",
    "alpha_deg",
    "calibrated_airspeed_kts",
    "altitude_ft",
    "elevator_deg",
    "power_lever_norm",
)
# And, with ``kinematics=True`` (the default), the attitude and the lateral state the
# evaluations are set to: they move the model's inertial alpha-dot (gravity and the
# p-beta, r-beta terms) through which the pitch gust is reconstructed.
_EE_KINEMATICS = ("theta_deg", "phi_deg", "beta_deg", "p_rad_sec", "r_rad_sec")
# The air-data calibration biases the equation error considers (their RMS from the sensors'
# description in the measurements' attrs): airspeed scales the dynamic pressure, alpha
# moves the state along the lift curve.
CONSIDERED_BIASES = ("calibrated_airspeed_kts", "alpha_deg")
# Evaluations per state after the initial condition's own: alpha-dot and the accelerations
# agree after two to 1e-8 of themselves (measured against eight on 200 random states:
# 1e-8 rad/s^2 of pitch acceleration, 2e-8 rad/s of alpha-dot, 1e-9 g), four orders below
# the research sensors' noise; each more costs a fifth of a state's evaluation.
EE_ALPHADOT_ITERATIONS = 2
SMOOTHING_SEC = 0.2
# The equation error reconstructs the pitch gust at an estimate this close to its end (a
# fifth of the light-turbulence error), then solves with it.
GUST_TOLERANCE = 0.01
# The pitch gust's fitted scale at most this, either sign (a bound where the gust changes
# the predictions too little to fit it; the benchmark's gains lie well inside it).
MAX_GUST_GAIN = 2.0  # the Savitzky-Golay window of the equation error (2-3 Hz: the maneuver's band)

# Table 3's altitude and loading (the paper's icing cases) in level flight at 125 KCAS
# (157 kn true): a cruise of the 208B at 15,000 ft, with more stall margin than the
# 113 KCAS climb for the input (full ice: 2.3 deg of wing angle of attack left at the
# peak of the default doublet).
_TABLE3 = conditions.condition("table3")
IDENTIFICATION_CONDITION = TrimRequest(
    altitude_ft=_TABLE3.altitude_ft,
    airspeed_kts=125.0,
    airspeed_type="calibrated",
    weight_lbs=_TABLE3.weight_lbs,
    cg_fraction=_TABLE3.cg_fraction,
    gamma_deg=0.0,
)


def _number(name: str, value, *, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    if positive and value <= 0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class Maneuver:
    """An elevator input flown from a trim, and the record the estimator takes.

    ``shape`` ``doublet`` or ``3-2-1-1`` of ``amplitude_deg`` (trailing edge down positive:
    negative pulls first), starting at ``start_time_sec`` (at least 0.5 s of steady flight
    before it) and lasting ``input_duration_sec`` (default 2 s for a doublet, 3.5 s for a
    3-2-1-1); each change of level takes ``rise_time_sec`` (a pilot's or an autopilot's
    input is not a step, and a sampled record of a step is not the step). The record is
    ``record_sec`` long, at most 10 s. The default is the 3-2-1-1: on the same 200 cases in
    light turbulence it identifies the tail to 0.089 RMS against the doublet's 0.110 at the
    same stall margin (docs/identify-study.md).
    """

    shape: str = "3-2-1-1"
    amplitude_deg: float = -3.0
    start_time_sec: float = 1.0
    input_duration_sec: float | None = None
    record_sec: float = MAX_RECORD_SEC
    rise_time_sec: float = 0.1

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ValueError(f"maneuver shape must be one of {', '.join(SHAPES)}, got {self.shape!r}")
        amplitude = _number("amplitude_deg", self.amplitude_deg)
        if not 0.0 < abs(amplitude) <= 10.0:
            raise ValueError(f"amplitude_deg must be non-zero and within +/- 10 deg, got {amplitude!r}")
        record = _number("record_sec", self.record_sec, positive=True)
        if record > MAX_RECORD_SEC:
            raise ValueError(
                f"record_sec={record!r}: the maneuver-based estimator takes at most {MAX_RECORD_SEC:g} s of flight"
            )
        start = _number("start_time_sec", self.start_time_sec)
        if start < MIN_STEADY_SEC:
            raise ValueError(f"start_time_sec must leave at least {MIN_STEADY_SEC:g} s of steady flight, got {start!r}")
        duration = DEFAULT_INPUT_SEC[self.shape] if self.input_duration_sec is None else self.input_duration_sec
        duration = _number("input_duration_sec", duration, positive=True)
        rise = _number("rise_time_sec", self.rise_time_sec, positive=True)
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
        ``rise_time_sec`` between its levels, zero before and after."""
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
        return asdict(self)

    @classmethod
    def from_dict(cls, values) -> Maneuver:
        try:
            return cls(**dict(values))
        except TypeError as exc:
            raise ValueError(f"maneuver: {exc}") from None


def as_request(condition) -> TrimRequest:
    """The flight condition an estimator is given (a TrimRequest, or its fields as a dict,
    as the measurements' attrs carry it); ValueError for anything else."""
    if isinstance(condition, TrimRequest):
        return condition
    if isinstance(condition, dict):
        try:
            return TrimRequest(**condition)
        except TypeError as exc:
            raise ValueError(f"condition: {exc}") from None
    raise ValueError(f"condition must be a TrimRequest (the flight condition and loading flown), got {condition!r}")


def _checked_measurements(measurements: pd.DataFrame, maneuver: Maneuver, channels: tuple[str, ...]) -> pd.DataFrame:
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
    return measurements


def _steady(times: np.ndarray, values: np.ndarray, until_sec: float) -> float:
    """The mean of a channel's samples before ``until_sec`` (steady flight)."""
    valid = np.isfinite(values) & (times < until_sec - 1e-9)
    if not valid.any():
        raise ValueError(f"no sample before the input starts at {until_sec:g} s")
    return float(values[valid].mean())


def _trimmed(condition: TrimRequest, theta) -> tuple:
    model = C208B()
    icing = Icing(wing=float(theta[0]), tail=float(theta[1]))
    icing.apply(model)
    return trim(model, condition), icing


# --- output error ----------------------------------------------------------------------


class _OutputError:
    """The model flown for candidate severities, at the measurements' samples."""

    def __init__(self, measurements: pd.DataFrame, condition: TrimRequest, maneuver: Maneuver):
        self.condition = condition
        times = measurements.index.to_numpy(dtype=float)
        self.steps = np.round(times * SIM_RATE_HZ).astype(int)
        rate = SIM_RATE_HZ / int(np.gcd.reduce(np.diff(self.steps)))
        check_rate(rate)
        self.rate_hz = rate
        self.duration_sec = float(times[-1])
        elevator = measurements["elevator_deg"].to_numpy(dtype=float)
        valid = np.isfinite(elevator)
        reference = _steady(times, elevator, maneuver.start_time_sec)
        self.elevator = ElevatorTable(tuple(times[valid]), tuple(elevator[valid] - reference))
        self.measured = measurements[list(OUTPUT_ERROR_CHANNELS)].to_numpy(dtype=float)

    def predict(self, theta) -> np.ndarray:
        start, icing = _trimmed(self.condition, theta)
        flown = fly(start, self.elevator, self.duration_sec, icing, rate_hz=self.rate_hz)
        at = np.round(flown.index.to_numpy() * SIM_RATE_HZ).astype(int)
        rows = np.minimum(np.searchsorted(at, self.steps), len(at) - 1)
        if not np.array_equal(at[rows], self.steps):
            raise ValueError("the flight's samples do not include every measured time")
        return flown[list(OUTPUT_ERROR_CHANNELS)].to_numpy(dtype=float)[rows]


# --- equation error ------------------------------------------------------------------


def _savgol(window_samples: int):
    order = 3 if window_samples >= 7 else 2

    def smooth(x: np.ndarray, dt: float, derivative: int = 0) -> np.ndarray:
        smoothed = savgol_filter(x, window_samples, order)
        return equations.rate_of(smoothed, dt) if derivative else smoothed

    return smooth


def lag_step(previous: float, drive_before: float, drive_now: float, dt: float, tau: float) -> float:
    """One step of the first-order lag y' = (u - y) / tau, exact for an input ``u`` linear
    between its samples (a first-order hold). Holding the input at a sample instead shifts
    the output by half a sample: at a 10 Hz evaluation rate, 0.05 s of a 0.25 s lag. With the
    hold the tail was 0.086 off RMS at 10 Hz and 0.052 at 40 Hz; with this step, 0.065 and
    0.051 (30 development cases, light turbulence)."""
    decay = math.exp(-dt / tau)
    return (
        decay * previous + (1.0 - decay) * drive_before + (drive_now - drive_before) * (1.0 - tau / dt * (1.0 - decay))
    )


def evaluation_every(evaluation_rate_hz: float | None, gyro_rate_hz: float, name: str = "evaluation_rate_hz") -> int:
    """Every how many gyro samples the equation error evaluates: ``evaluation_rate_hz``
    must divide the gyro's rate (None: every sample)."""
    if evaluation_rate_hz is None:
        return 1
    rate = _number(name, evaluation_rate_hz, positive=True)
    every = gyro_rate_hz / rate
    if every < 1.0 - 1e-3 or abs(every - round(every)) > 1e-3:  # 13.33 Hz is 40 Hz / 3
        divisors = ", ".join(f"{gyro_rate_hz / k:.4g}" for k in range(1, 9) if gyro_rate_hz / k >= 2.0)
        raise ValueError(f"{name} {rate:g} must divide the pitch-rate gyro's {gyro_rate_hz:g} Hz (e.g. {divisors})")
    return round(every)


def check_evaluation_rate(
    evaluation_rate_hz: float | None, method: str, gyro_rate_hz: float | None = None, name: str = "evaluation_rate_hz"
) -> None:
    """Refuse an evaluation rate the method would ignore, or (the gyro's rate given) one
    that does not divide it."""
    if evaluation_rate_hz is None:
        return
    _number(name, evaluation_rate_hz, positive=True)
    if method == "output-error":
        raise ValueError(f"{name} is the equation error's: the output error flies at the model's rate")
    if gyro_rate_hz is not None:
        evaluation_every(evaluation_rate_hz, gyro_rate_hz, name)


class _EquationError:
    """The model evaluated at each measured state for candidate severities.

    States and compared quantities are on the pitch-rate gyro's samples (other channels
    interpolated onto them), smoothed by one Savitzky-Golay filter; the measured pitch
    acceleration is the same filter's derivative of the pitch rate."""

    def __init__(
        self,
        measurements: pd.DataFrame,
        condition: TrimRequest,
        maneuver: Maneuver,
        pitch_gust: bool,
        kinematics: bool = True,
        evaluation_rate_hz: float | None = None,
    ):
        times = measurements.index.to_numpy(dtype=float)
        q = measurements["q_rad_sec"].to_numpy(dtype=float)
        grid = times[np.isfinite(q)]
        dt = float(np.median(np.diff(grid)))
        window = max(5, round(SMOOTHING_SEC / dt) // 2 * 2 + 1)
        smooth = _savgol(window)

        def channel(name: str) -> np.ndarray:
            values = measurements[name].to_numpy(dtype=float)
            valid = np.isfinite(values)
            return np.interp(grid, times[valid], values[valid])

        raw = {name: channel(name) for name in EE_MEASURED + (_EE_KINEMATICS if kinematics else ())}
        # Airspeed and altitude as the air-data system measures them: the airmass-relative
        # speed, gusts included. (Its calibration bias scales the dynamic pressure, which a
        # lift slope cannot be told from: 1 kt at 125 kt is about 0.17 of wing severity.)
        cas, altitude = raw["calibrated_airspeed_kts"], raw["altitude_ft"]
        # The filter's edges cut; the states evaluated at ``evaluation_rate_hz`` (every
        # ``every``-th smoothed sample), by default at every sample.
        every = evaluation_every(evaluation_rate_hz, 1.0 / dt)
        keep = slice(window, len(grid) - window, every)
        self.states = {
            "alpha_rad": np.radians(smooth(raw["alpha_deg"], dt))[keep],
            "q_rad_sec": smooth(raw["q_rad_sec"], dt)[keep],
            "calibrated_airspeed_kts": smooth(cas, dt)[keep],
            "altitude_ft": smooth(altitude, dt)[keep],
            "elevator_deg": smooth(raw["elevator_deg"], dt)[keep],
        }
        n = len(self.states["alpha_rad"])
        for name, key, scale in (
            ("theta_deg", "theta_rad", math.pi / 180.0),
            ("phi_deg", "phi_rad", math.pi / 180.0),
            ("beta_deg", "beta_rad", math.pi / 180.0),
            ("p_rad_sec", "p_rad_sec", 1.0),
            ("r_rad_sec", "r_rad_sec", 1.0),
        ):
            self.states[key] = scale * smooth(raw[name], dt)[keep] if kinematics else np.zeros(n)
        if kinematics:
            # The flight-path angle that gives the measured pitch attitude with the vane's
            # alpha and beta and the measured bank (JSBSim's initial-condition relation).
            a, b, f, t = (self.states[k] for k in ("alpha_rad", "beta_rad", "phi_rad", "theta_rad"))
            self.states["gamma_rad"] = equations.flight_path_angle(a, b, f, t)
        else:
            self.states["gamma_rad"] = np.zeros(n)
        self.power_lever = float(np.mean(raw["power_lever_norm"]))
        self.alphadot_vane = smooth(np.radians(raw["alpha_deg"]), dt, 1)[keep]
        self.measured = np.column_stack(
            [smooth(raw["nz_g"], dt)[keep], smooth(raw["nx_g"], dt)[keep], smooth(raw["q_rad_sec"], dt, 1)[keep]]
        )
        self.dt = dt * every  # between two evaluated states
        self.weight_lbs, self.cg_fraction = condition.weight_lbs, condition.cg_fraction
        self.pitch_gust = pitch_gust
        self.q_gust = np.zeros(len(self.alphadot_vane))
        self.gust_gain = 0.0  # the reconstruction's scale once reconstructed (update_gust), 0 without
        self.window = window
        self.model: C208B | None = None  # one model for every candidate (set_severities moves its ice)
        self._last: tuple | None = None

    def _evaluate(self, theta, q_gust: np.ndarray) -> np.ndarray:
        # The last evaluation is kept: the gust's reconstruction ends with the one the
        # solver asks for first.
        key = (float(theta[0]), float(theta[1]), q_gust.tobytes())
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        if self.model is None:
            self.model = equations.prepared_model(theta, self.weight_lbs, self.cg_fraction, self.power_lever)
        equations.set_severities(self.model, theta)
        s = self.states
        # The aerodynamics see the airmass-relative pitch rate: the gyro's less the gust's.
        evaluated = equations.evaluate_states(
            self.model,
            s["alpha_rad"],
            s["q_rad_sec"] - q_gust,
            s["calibrated_airspeed_kts"],
            s["altitude_ft"],
            s["elevator_deg"],
            p_rad_sec=s["p_rad_sec"],
            r_rad_sec=s["r_rad_sec"],
            beta_rad=s["beta_rad"],
            phi_rad=s["phi_rad"],
            gamma_rad=s["gamma_rad"],
            alphadot_iterations=EE_ALPHADOT_ITERATIONS,
        )
        self._last = (key, evaluated)
        return evaluated

    def update_gust(self, theta) -> None:
        """Reconstruct the pitch gust at ``theta``.

        MIL-F-8785C's pitch gust is the gradient of the vertical gust along the airplane,
        Dryden-filtered (JSBSim's Milspec form, Yeager eq. 34: a first-order lag of time
        constant 4 b / (pi V)); under the frozen-turbulence hypothesis the gradient is
        w_g-dot / V = alpha-dot (inertial: the model's at the measured state) - alpha-dot
        (of the vane). Its scale is taken from the data: the least-squares gain of the
        predictions' change with the reconstructed gust on the residuals without it
        (within +/- MAX_GUST_GAIN). Its sign is the data's to give: JSBSim 1.3 rotates the
        rotary gusts by the steady wind's direction, which in still air is that of the
        round-off left in a zero wind (+/- 6e-14 ft/s after the initial condition), so
        either sign occurs. Its size is less than the reconstruction's (measured: a median
        gain of 0.7 in light turbulence), because the reconstruction carries the vane's
        noise and the frozen-turbulence hypothesis's error, which the gain shrinks as a
        least-squares fit does; in calm air it tends to zero. (A gain of +/- 1, the sign
        alone, left the tail 0.066 off RMS where the gain leaves it 0.052: 30 development
        cases, light turbulence.)
        """
        if not self.pitch_gust:
            return
        evaluated = self._evaluate(theta, np.zeros(len(self.q_gust)))
        span_ft = self.model.get("metrics/bw-ft")  # loaded by the evaluation above
        tau = 4.0 * span_ft / (math.pi * evaluated[:, 4])
        drive = evaluated[:, 3] - self.alphadot_vane
        gust = np.zeros(len(drive))
        for k in range(1, len(drive)):
            gust[k] = lag_step(gust[k - 1], drive[k - 1], drive[k], self.dt, tau[k])
        without = self.measured - evaluated[:, :3]
        with_gust = self._evaluate(theta, gust)
        change = with_gust[:, :3] - evaluated[:, :3]
        without = without - without.mean(axis=0)
        change = change - change.mean(axis=0)
        weights = 1.0 / np.maximum(without.var(axis=0), 1e-30)
        gain = float(((change * without) * weights).sum() / max(((change * change) * weights).sum(), 1e-300))
        self.gust_gain = float(np.clip(gain, -MAX_GUST_GAIN, MAX_GUST_GAIN))
        self.q_gust = self.gust_gain * gust
        if self.gust_gain != 1.0:  # the gust kept is not the one evaluated last
            self._last = None

    def predict(self, theta) -> np.ndarray:
        return self._evaluate(theta, self.q_gust)[:, :3]

    def considered(self, bias_rms: dict[str, float]) -> list:
        """For each air-data channel with a calibration bias (RMS, from the sensors'
        description), the prediction with one RMS of it removed from the measured state."""
        shifted = []
        for channel in CONSIDERED_BIASES:
            rms = bias_rms.get(channel, 0.0)
            if not rms:
                continue
            key = "alpha_rad" if channel == "alpha_deg" else channel
            delta = math.radians(rms) if channel == "alpha_deg" else rms

            def prediction(theta, key=key, delta=delta) -> np.ndarray:
                saved = self.states[key]
                self.states[key] = saved - delta
                try:
                    return self.predict(theta)
                finally:
                    self.states[key] = saved

            shifted.append(prediction)
        return shifted


# --- the estimator ------------------------------------------------------------------


def _result(
    solution: solver.Solution, method: str, channels, threshold: float, message: str, prov: dict, alternatives=()
) -> IdentificationResult:
    (vw, cwt), (_, vt) = solution.covariance
    (vww, _), (_, vtw) = solution.covariance_white
    wing = SurfaceEstimate.of(solution.theta[0], vw, vww, threshold)
    tail = SurfaceEstimate.of(solution.theta[1], vt, vtw, threshold)
    blind = [name for name, s in (("wing", wing), ("tail", tail)) if not math.isfinite(s.sigma)]
    if blind:
        message = f"not identifiable: {' and '.join(blind)} (the record carries no information on it); {message}"
    denominator = math.sqrt(max(vw, 0.0) * max(vt, 0.0))
    correlation = cwt / denominator if denominator > 0 else 0.0
    certain = all(
        (s.severity - Z_95 * s.sigma >= threshold) or (s.severity + Z_95 * s.sigma < threshold) for s in (wing, tail)
    )
    fits = tuple(
        ChannelFit(name, r, lag, b)
        for name, r, lag, b in zip(
            channels,
            solution.residual_rms,
            solution.residual_lag1,
            solution.biases,
            strict=True,
        )
    )
    return IdentificationResult(
        wing=wing,
        tail=tail,
        correlation=float(correlation),
        location=locate(wing.severity, tail.severity, threshold),
        location_certain=certain,
        threshold=threshold,
        method=method,
        channels=fits,
        iterations=solution.iterations,
        evaluations=solution.evaluations,
        converged=solution.converged,
        message=message,
        alternatives=alternatives,
        provenance=prov,
    )


def _bias_rms(attrs: dict) -> dict[str, float]:
    """Each channel's calibration-bias RMS from the sensors' description, if the
    measurements carry one (:meth:`pyicing.identify.sensors.SensorSuite.as_dict`)."""
    sensors = (attrs.get("sensors") or {}).get("sensors") or ()
    return {s["channel"]: float(s["bias_rms"]) for s in sensors if "channel" in s and "bias_rms" in s}


def _larger_sigma(s: solver.Solution) -> float:
    return math.sqrt(max(s.covariance[0][0], s.covariance[1][1], 0.0))


def identify_maneuver(
    measurements: pd.DataFrame,
    *,
    condition: TrimRequest | dict | None = None,
    maneuver: Maneuver | dict | None = None,
    method: str = "auto",
    pitch_gust: bool = True,
    kinematics: bool = True,
    start: tuple[float, float] = (0.5, 0.5),
    threshold: float = LOCATION_THRESHOLD,
    evaluation_rate_hz: float | None = None,
) -> IdentificationResult:
    """Estimate the wing and tail ice severities from a maneuver's measurements.

    Parameters
    ----------
    measurements : pandas.DataFrame
        Indexed by ``time_sec`` from 0, at most 10 s, the channels of
        :data:`pyicing.identify.flight.SENSED_COLUMNS` (NaN between a slower sensor's
        samples), as :meth:`pyicing.identify.sensors.SensorSuite.measure` makes them.
    condition : TrimRequest or dict, optional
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
        flight path, the estimator of commit f5d4a42); they move the inertial alpha-dot the
        pitch gust is reconstructed from (docs/identify-study.md).
    start : tuple of float
        First guess of (wing, tail) severity (default 0.5, 0.5).
    threshold : float
        Severity at or above which a surface counts as iced (default 0.2).
    evaluation_rate_hz : float, optional
        The rate the equation error evaluates the model at: a divisor of the pitch-rate
        gyro's rate (default: every gyro sample). Lower is faster and a little less
        accurate (docs/identify.md, "Speed").

    Returns
    -------
    IdentificationResult
        Frozen: estimates, sigmas and 95 % intervals, location, residual statistics,
        iterations, provenance.

    Raises
    ------
    ValueError
        Before any work: measurements that span more than 10 s, lack a channel, or are
        not on the simulation's time steps; an unknown method; a bad condition or maneuver.
    TrimError
        The condition cannot be trimmed with some candidate ice.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    for name, flag in (("pitch_gust", pitch_gust), ("kinematics", kinematics)):
        if not isinstance(flag, bool):
            raise ValueError(f"{name} must be True or False, got {flag!r}")
    check_evaluation_rate(evaluation_rate_hz, method)
    threshold = _number("threshold", threshold)
    if not 0.0 < threshold < 1.0:
        raise ValueError(f"threshold must lie in (0, 1), got {threshold!r}")
    first = tuple(_number("start", v) for v in start)
    if len(first) != 2 or not all(0.0 <= v <= 1.0 for v in first):
        raise ValueError(f"start must be two severities in [0, 1], got {start!r}")
    attrs = getattr(measurements, "attrs", {}) or {}
    if condition is None and "condition" not in attrs:
        raise ValueError("give the flight condition (condition=TrimRequest(...)): the measurements do not carry it")
    request = as_request(condition if condition is not None else attrs["condition"])
    if maneuver is None and "maneuver" not in attrs:
        raise ValueError("give the maneuver (maneuver=Maneuver(...)): the measurements do not carry it")
    flown = maneuver if isinstance(maneuver, Maneuver) else Maneuver.from_dict(maneuver or attrs["maneuver"])
    needed = {
        "output-error": (*OUTPUT_ERROR_CHANNELS, "elevator_deg"),
        "equation-error": EE_MEASURED + (_EE_KINEMATICS if kinematics else ()),
    }
    channels = tuple(dict.fromkeys(c for m in needed if method in (m, "auto") for c in needed[m]))
    _checked_measurements(measurements, flown, channels)

    prov = provenance(
        {
            "function": "pyicing.identify.identify_maneuver",
            "method": method,
            "pitch_gust": pitch_gust,
            "kinematics": kinematics,
            "start": list(first),
            "threshold": threshold,
            "evaluation_rate_hz": evaluation_rate_hz,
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
    if method in ("equation-error", "auto"):
        ee = _EquationError(measurements, request, flown, pitch_gust, kinematics, evaluation_rate_hz)
        consider = ee.considered(_bias_rms(attrs))
        ee.update_gust(first)
        if pitch_gust:  # to GUST_TOLERANCE, then to the end with the gust reconstructed there
            near, sensitivities = solver.refine(ee.predict, ee.measured, first, GUST_TOLERANCE)
            ee.update_gust(near)
            ee_solution = solver.solve(ee.predict, ee.measured, near, consider=consider, sensitivities=sensitivities)
        else:
            ee_solution = solver.solve(ee.predict, ee.measured, first, consider=consider)
        if method == "equation-error":
            return _result(ee_solution, method, EQUATION_ERROR_CHANNELS, threshold, ee_solution.message, prov)
        first = ee_solution.theta
    oe = _OutputError(measurements, request, flown)
    oe_solution = solver.solve(oe.predict, oe.measured, first)
    if method == "output-error":
        return _result(oe_solution, method, OUTPUT_ERROR_CHANNELS, threshold, oe_solution.message, prov)
    ee_result = _result(ee_solution, "equation-error", EQUATION_ERROR_CHANNELS, threshold, ee_solution.message, prov)
    oe_result = _result(oe_solution, "output-error", OUTPUT_ERROR_CHANNELS, threshold, oe_solution.message, prov)
    if _larger_sigma(oe_solution) <= _larger_sigma(ee_solution):
        chosen, other, kept = oe_result, ee_result, oe_solution
    else:
        chosen, other, kept = ee_result, oe_result, ee_solution
    why = (
        f"auto: {chosen.method} kept (larger sigma {_larger_sigma_of(chosen):.3g} against "
        f"{_larger_sigma_of(other):.3g} of {other.method}); {kept.message}"
    )
    summary = {k: v for k, v in other.as_dict().items() if k != "provenance"}
    return _result(
        oe_solution if chosen is oe_result else ee_solution,
        chosen.method,
        OUTPUT_ERROR_CHANNELS if chosen is oe_result else EQUATION_ERROR_CHANNELS,
        threshold,
        why,
        prov,
        alternatives=(summary,),
    )


def _larger_sigma_of(result: IdentificationResult) -> float:
    return max(result.wing.sigma, result.tail.sigma)
