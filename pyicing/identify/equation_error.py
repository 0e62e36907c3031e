"""The equation error of the maneuver estimator: the JSBSim model evaluated (dt = 0,
:mod:`pyicing.identify.equations`) at every measured state, its specific forces and pitch
acceleration compared with the accelerometers' and the differentiated pitch rate.

The states (vane alpha, pitch rate, airspeed, altitude, elevator, power lever; with
``kinematics`` the pitch attitude, bank, sideslip, roll and yaw rates, which move the
inertial alpha-dot) are smoothed by one Savitzky-Golay filter (:mod:`pyicing.identify.smoothing`)
on the pitch-rate gyro's samples. The measured air-relative state carries the gust, so
turbulence does not accumulate; the pitch gust the vane cannot see is reconstructed
(:mod:`pyicing.identify.gust`) and scaled by its least-squares gain. The air-data
calibration biases are considered, not estimated.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from contextlib import contextmanager

import numpy as np
import pandas as pd

from ..core.checks import finite
from ..flight.trim import TrimRequest
from ..jsbsim.model import C208B
from . import equations, smoothing, solver
from .flight import SIM_RATE_HZ
from .gust import lag_step, lag_time_constant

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
EE_KINEMATICS = ("theta_deg", "phi_deg", "beta_deg", "p_rad_sec", "r_rad_sec")
# The air-data calibration biases the equation error considers (their RMS from the sensors'
# description in the measurements' attrs): airspeed scales the dynamic pressure, alpha
# moves the state along the lift curve.
CONSIDERED_BIASES = ("calibrated_airspeed_kts", "alpha_deg")
# Evaluations per state after the initial condition's own. The initial condition runs the
# models twice (JSBSim's RunIC: Initialize's pass, then its own), the second with the
# first's accelerations in its alpha-dot terms (a contraction: Z_alphadot / U ~ 1 % a pass);
# each more pass costs a quarter of a state's evaluation (measured: 39 us against the
# initial condition's 85). None more (issue 22's speed; two before): on a light-turbulence
# development record (seed 7) against eight, 1.3e-4 rad/s^2 of pitch acceleration, 1e-5 g
# of nz, 3e-6 g of nx, 0.4 % or less of the residuals' RMS (0.029 rad/s^2, 0.0064 g,
# 0.0024 g; two: 4e-7 rad/s^2); on the 40 development cases (seed 7, light, research,
# against the baseline) the severities moved by at most 0.0002 (wing) and 0.0032 (tail,
# a tenth of its sigma), their RMS, location and 2- and 3-sigma shares as before
# (docs/identify-accuracy.md, "Speed"), in half the equation error's evaluation time.
EE_ALPHADOT_ITERATIONS = 0
# The equation error reconstructs the pitch gust at an estimate this close to its end (a
# fifth of the light-turbulence error), then solves with it.
GUST_TOLERANCE = 0.01
# The equation error's final solve keeps the sensitivities it started with (the gust's refinement's)
# instead of recomputing them at its solution (:func:`pyicing.identify.solver.solve`'s ``confirm``):
# two to five of its 21-24 evaluations fewer; on 40 development cases per turbulence level the estimates
# moved by at most 0.0011, the location the same (docs/identify-accuracy.md, "Speed").
EE_CONFIRM = False
# identify_maneuver's default evaluation rate, Hz, at least (docs/identify-accuracy.md, "Speed").
DEFAULT_EVALUATION_RATE_HZ = 20.0
# The pitch gust's fitted scale at most this, either sign (a bound where the gust changes
# the predictions too little to fit it; the benchmark's gains lie well inside it).
MAX_GUST_GAIN = 2.0


def default_evaluation_rate_hz(measurements: pd.DataFrame) -> float:
    """The rate ``identify_maneuver`` evaluates a record at by default: the pitch-rate gyro's
    (from its samples' steps) over the largest whole k leaving :data:`DEFAULT_EVALUATION_RATE_HZ`.

    Parameters
    ----------
    measurements : pandas.DataFrame
        Indexed by time (s, on the simulation's steps), at least two ``q_rad_sec`` samples (or ValueError).

    Returns
    -------
    float
        The rate, Hz: 20 Hz for the research grade's 40 Hz gyro and the production grade's 20 Hz."""
    times = measurements.index.to_numpy(dtype=float)
    if len(grid := times[np.isfinite(measurements["q_rad_sec"].to_numpy(dtype=float))]) < 2:
        raise ValueError("the pitch-rate gyro (q_rad_sec) needs at least two samples")
    gyro_hz = SIM_RATE_HZ / float(np.median(np.round(np.diff(grid) * SIM_RATE_HZ)))
    return gyro_hz / max(1, math.floor(gyro_hz / DEFAULT_EVALUATION_RATE_HZ + 1e-9))


def evaluation_every(evaluation_rate_hz: float | None, gyro_rate_hz: float, name: str = "evaluation_rate_hz") -> int:
    """Every how many gyro samples the equation error evaluates: ``evaluation_rate_hz``
    must divide the gyro's rate (None: every sample).

    Parameters
    ----------
    evaluation_rate_hz : float or None
        The rate the model is evaluated at, Hz (None: at every gyro sample).
    gyro_rate_hz : float
        The pitch-rate gyro's sample rate, Hz.
    name : str, optional
        The rate's name in an error message (an option's, for the command line).

    Returns
    -------
    int
        The number of gyro samples between two evaluations (1: every sample).

    Raises
    ------
    ValueError
        A rate that is not a finite positive number, or one that does not divide the gyro's.
    """
    if evaluation_rate_hz is None:
        return 1
    rate = finite(name, evaluation_rate_hz, positive=True)
    every = gyro_rate_hz / rate
    if every < 1.0 - 1e-3 or abs(every - round(every)) > 1e-3:  # 13.33 Hz is 40 Hz / 3
        divisors = ", ".join(f"{gyro_rate_hz / k:.4g}" for k in range(1, 9) if gyro_rate_hz / k >= 2.0)
        raise ValueError(f"{name} {rate:g} must divide the pitch-rate gyro's {gyro_rate_hz:g} Hz (e.g. {divisors})")
    return round(every)


def check_evaluation_rate(
    evaluation_rate_hz: float | None, method: str, gyro_rate_hz: float | None = None, name: str = "evaluation_rate_hz"
) -> None:
    """Refuse an evaluation rate the method would ignore, or (the gyro's rate given) one
    that does not divide it.

    Parameters
    ----------
    evaluation_rate_hz : float or None
        The rate asked for, Hz (None: nothing to check).
    method : str
        The estimator (one of :data:`pyicing.identify.maneuver.METHODS`); ``"output-error"``
        evaluates no equation error and refuses a rate.
    gyro_rate_hz : float, optional
        The pitch-rate gyro's sample rate, Hz (default None: the division is not checked).
    name : str, optional
        The rate's name in an error message (an option's, for the command line).

    Raises
    ------
    ValueError
        A rate that is not a finite positive number, one given to the output error, or one
        that does not divide ``gyro_rate_hz``.
    """
    if evaluation_rate_hz is None:
        return
    finite(name, evaluation_rate_hz, positive=True)
    if method == "output-error":
        raise ValueError(f"{name} is the equation error's: the output error flies at the model's rate")
    if gyro_rate_hz is not None:
        evaluation_every(evaluation_rate_hz, gyro_rate_hz, name)


def bias_rms(attrs: dict) -> dict[str, float]:
    """Each channel's calibration-bias RMS from the sensors' description, if the
    measurements carry one (:meth:`pyicing.identify.sensors.SensorSuite.as_dict`).

    Parameters
    ----------
    attrs : dict
        The measurements' ``attrs``, whose ``"sensors"`` entry (if any) is the suite's dict.

    Returns
    -------
    dict of str to float
        The bias RMS per channel name, in the channel's unit (empty without a description).
    """
    sensors = (attrs.get("sensors") or {}).get("sensors") or ()
    return {s["channel"]: float(s["bias_rms"]) for s in sensors if "channel" in s and "bias_rms" in s}


class EquationError:
    """The model evaluated at each measured state for candidate severities.

    States and compared quantities are on the pitch-rate gyro's samples (other channels
    interpolated onto them), smoothed by one Savitzky-Golay filter; the measured pitch
    acceleration is the same filter's derivative of the pitch rate.

    Parameters
    ----------
    measurements : pandas.DataFrame
        The measured channels indexed by time (s), NaN between a channel's samples: at
        least :data:`EE_MEASURED`, and :data:`EE_KINEMATICS` with ``kinematics``.
    condition : pyicing.flight.trim.TrimRequest
        The condition flown: its weight and CG load the model.
    pitch_gust : bool
        Whether to reconstruct the pitch gust (:meth:`update_gust`).
    kinematics : bool, optional
        Whether the evaluations are set to the measured attitude and lateral state (default
        True); without, they are zero.
    evaluation_rate_hz : float, optional
        The rate the model is evaluated at, Hz, a divisor of the gyro's (default None: every
        gyro sample).
    properties : mapping of str to float, optional
        Model inputs written before every evaluation (e.g. the clean-derivative factors
        ``aero/uncertainty/k-*`` of a calibration, :mod:`pyicing.identify.calibration`);
        default none: the model as derived.
    """

    def __init__(
        self,
        measurements: pd.DataFrame,
        condition: TrimRequest,
        pitch_gust: bool,
        kinematics: bool = True,
        evaluation_rate_hz: float | None = None,
        properties: Mapping[str, float] | None = None,
    ):
        # Read through a view without the attrs: each column read of the frame itself deep-copies
        # them (pandas' __finalize__), the provenance among them.
        measurements = pd.DataFrame(measurements, copy=False)
        times = measurements.index.to_numpy(dtype=float)
        q = measurements["q_rad_sec"].to_numpy(dtype=float)
        grid = times[np.isfinite(q)]
        dt = float(np.median(np.diff(grid)))
        window = smoothing.window_samples(dt)
        # The ends (a window at each) are cut below: smoothed without the end fits.
        smooth = smoothing.smoother(window, edges=False)

        def channel(name: str) -> np.ndarray:
            values = measurements[name].to_numpy(dtype=float)
            valid = np.isfinite(values)
            return np.interp(grid, times[valid], values[valid])

        raw = {name: channel(name) for name in EE_MEASURED + (EE_KINEMATICS if kinematics else ())}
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
        self.power_lever = equations.measured_power_lever(raw["power_lever_norm"])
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
        self.properties: dict[str, float] = {k: float(v) for k, v in (properties or {}).items()}
        self._last: tuple | None = None

    def _evaluate(self, theta, q_gust: np.ndarray) -> np.ndarray:
        # The last evaluation is kept: the gust's reconstruction ends with the one the
        # solver asks for first.
        key = (float(theta[0]), float(theta[1]), q_gust.tobytes(), tuple(sorted(self.properties.items())))
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        self._prepared(theta)
        for name, value in self.properties.items():  # written every time: a model may be shared
            self.model.set(name, value)
        equations.set_severities(self.model, theta)
        # The aerodynamics see the airmass-relative pitch rate: the gyro's less the gust's.
        s = {**self.states, "q_rad_sec": self.states["q_rad_sec"] - q_gust}
        # The alpha-dot terms start from the accelerations the model holds (EE_ALPHADOT_ITERATIONS):
        # the first state is evaluated twice and its first result dropped, so that each state
        # follows the one before it in the record, never whatever the model evaluated last.
        s = {k: np.concatenate([v[:1], v]) for k, v in s.items()}
        evaluated = equations.evaluate_states(
            self.model,
            s["alpha_rad"],
            s["q_rad_sec"],
            s["calibrated_airspeed_kts"],
            s["altitude_ft"],
            s["elevator_deg"],
            p_rad_sec=s["p_rad_sec"],
            r_rad_sec=s["r_rad_sec"],
            beta_rad=s["beta_rad"],
            phi_rad=s["phi_rad"],
            gamma_rad=s["gamma_rad"],
            alphadot_iterations=EE_ALPHADOT_ITERATIONS,
        )[1:]
        self._last = (key, evaluated)
        return evaluated

    def update_gust(self, theta) -> None:
        """Reconstruct the pitch gust at ``theta``.

        The lag of :mod:`pyicing.identify.gust` driven by the model's inertial alpha-dot at
        the measured state less the vane's. Its scale is taken from the data: the least-squares gain of the
        predictions' change with the reconstructed gust on the residuals without it
        (within +/- MAX_GUST_GAIN). Its sign is the data's to give: JSBSim 1.3 rotates the
        rotary gusts by the steady wind's direction, which in still air is that of the
        round-off left in a zero wind (+/- 6e-14 ft/s after the initial condition), so
        either sign occurs. Its size is less than the reconstruction's (measured: a median
        gain of 0.7 in light turbulence), because the reconstruction carries the vane's
        noise and the frozen-turbulence hypothesis's error, which the gain shrinks as a
        least-squares fit does; in calm air it tends to zero (docs/identify-method.md, "Method, and why").
        Without ``pitch_gust`` it does nothing.

        Parameters
        ----------
        theta : sequence of float
            The (wing, tail) severities the model is evaluated at.
        """
        if not self.pitch_gust:
            return
        evaluated = self._evaluate(theta, np.zeros(len(self.q_gust)))
        span_ft = self.model.get("metrics/bw-ft")  # loaded by the evaluation above
        tau = lag_time_constant(span_ft, evaluated[:, 4])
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
        """The model's specific forces and pitch acceleration at every evaluated state.

        At the severities ``theta``, with the pitch gust as last reconstructed (:meth:`update_gust`).

        Parameters
        ----------
        theta : sequence of float
            The (wing, tail) severities, 0 .. 1.

        Returns
        -------
        numpy.ndarray
            (N, 3): per evaluated state, nz and nx (g) and the pitch acceleration (rad/s^2), the
            columns of :data:`EQUATION_ERROR_CHANNELS`.
        """
        return self._evaluate(theta, self.q_gust)[:, :3]

    @contextmanager
    def shifted(self, shifts: Mapping[str, float]):
        """Within the block, the measured air data less ``shifts`` (a calibration bias per
        channel of :data:`CONSIDERED_BIASES`, in its unit: deg, kt): the states as if the
        sensors had read that much too high. The evaluations' cache is cleared on entry and
        exit, so a prediction is never another state's.

        Parameters
        ----------
        shifts : mapping of str to float
            The bias per channel (a channel absent: no shift).

        Yields
        ------
        EquationError
            This estimator, its states shifted.

        Raises
        ------
        ValueError
            A channel not among :data:`CONSIDERED_BIASES`.
        """
        unknown = sorted(set(shifts) - set(CONSIDERED_BIASES))
        if unknown:
            raise ValueError(f"only the air data {', '.join(CONSIDERED_BIASES)} can be shifted, not {unknown}")
        saved = {key: self.states[key] for key in ("alpha_rad", "calibrated_airspeed_kts")}
        self.states["alpha_rad"] = saved["alpha_rad"] - math.radians(shifts.get("alpha_deg", 0.0))
        self.states["calibrated_airspeed_kts"] = saved["calibrated_airspeed_kts"] - shifts.get(
            "calibrated_airspeed_kts", 0.0
        )
        self._last = None
        try:
            yield self
        finally:
            self.states.update(saved)
            self._last = None

    @contextmanager
    def modified(self, properties: Mapping[str, float]):
        """Within the block, the model inputs ``properties`` (absolute values, e.g.
        ``aero/uncertainty/k-CLalpha``) in place of :attr:`properties`; restored on exit.
        The evaluations' cache is keyed on them, so a prediction is never another model's.

        Parameters
        ----------
        properties : mapping of str to float
            Input name to the value it takes in the block.

        Yields
        ------
        EquationError
            This estimator, its model modified.
        """
        saved = dict(self.properties)
        for name in set(properties) - set(saved):  # restored on exit to the model's own value
            saved[name] = self._prepared((0.0, 0.0)).get(name)
        self.properties.update({k: float(v) for k, v in properties.items()})
        try:
            yield self
        finally:
            self.properties = saved

    def _prepared(self, theta) -> C208B:
        # The one model of every candidate, prepared at the first evaluation.
        if self.model is None:
            self.model = equations.prepared_model(theta, self.weight_lbs, self.cg_fraction, self.power_lever)
        return self.model

    def considered_shifts(self, shifts) -> list:
        """For each shift (a bias per air-data channel, :meth:`shifted`, and a change of any
        model input of :attr:`properties`, :meth:`modified`), the prediction with it applied:
        the ``consider`` of :func:`pyicing.identify.solver.solve`.

        Parameters
        ----------
        shifts : sequence of mapping of str to float
            One mapping per considered error (e.g. the columns of a calibration covariance's
            square root, :mod:`pyicing.identify.calibration`): a channel of
            :data:`CONSIDERED_BIASES` to its bias, a property of :attr:`properties` to its change.

        Returns
        -------
        list of callable
            Each ``prediction(theta)``: :meth:`predict` within :meth:`shifted` and :meth:`modified`.

        Raises
        ------
        ValueError
            A key neither an air-data channel nor one of :attr:`properties`.
        """
        shifts = [dict(shift) for shift in shifts]
        unknown = sorted({k for shift in shifts for k in shift} - set(CONSIDERED_BIASES) - set(self.properties))
        if unknown:
            raise ValueError(f"a considered shift names {unknown}: neither air data nor a property of the model's")

        def consider(shift):
            biases = {k: v for k, v in shift.items() if k in CONSIDERED_BIASES}
            changed = {k: self.properties[k] + v for k, v in shift.items() if k not in CONSIDERED_BIASES}

            def prediction(theta) -> np.ndarray:
                with self.shifted(biases), self.modified(changed):
                    return self.predict(theta)

            return prediction

        return [consider(dict(shift)) for shift in shifts]

    def considered(self, bias_rms: dict[str, float]) -> list:
        """For each air-data channel with a calibration bias (RMS, from the sensors'
        description), the prediction with one RMS of it removed from the measured state.

        Parameters
        ----------
        bias_rms : dict of str to float
            The bias RMS per channel (:func:`bias_rms`); of :data:`CONSIDERED_BIASES`, a channel
            absent or zero is not considered.

        Returns
        -------
        list of callable
            Each ``prediction(theta)``: :meth:`predict` with the state shifted by one RMS of one
            bias (the ``consider`` of :func:`pyicing.identify.solver.solve`).
        """
        return self.considered_shifts(
            {channel: bias_rms[channel]} for channel in CONSIDERED_BIASES if bias_rms.get(channel, 0.0)
        )

    def solve(self, first, consider) -> solver.Solution:
        """The solver's estimate from ``first`` with the ``consider`` predictions
        (:meth:`considered`); with the pitch gust, solved to :data:`GUST_TOLERANCE`, the
        gust reconstructed there, then to the end.

        Parameters
        ----------
        first : sequence of float
            The first guess of the (wing, tail) severities.
        consider : sequence of callable
            The predictions with a calibration bias applied (:meth:`considered`).

        Returns
        -------
        pyicing.identify.solver.Solution
            The estimate, its covariances and the residuals' statistics.
        """
        self.update_gust(first)
        if self.pitch_gust:
            near, sensitivities = solver.refine(self.predict, self.measured, first, GUST_TOLERANCE)
            self.update_gust(near)
            return solver.solve(
                self.predict, self.measured, near, consider=consider, sensitivities=sensitivities, confirm=EE_CONFIRM
            )
        return solver.solve(self.predict, self.measured, first, consider=consider, confirm=EE_CONFIRM)
