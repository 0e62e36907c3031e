"""Measurements as a real airplane has them: each sensed quantity sampled at its sensor's
rate, with a bias constant over a run and white noise.

A sensor *grade* (:data:`GRADES`) gives each channel of :data:`pyicing.identify.flight.SENSED`
its noise (white, RMS), its bias (constant over a run, drawn from a zero-mean normal
distribution of the RMS given) and its sample rate (a divisor of the simulation's
120 Hz). ``research`` is flight-test instrumentation of the kind of the NASA Glenn Twin
Otter icing research aircraft (boom vanes, a rate-gyro and accelerometer package, a
calibrated air-data system, control-position transducers, 40 Hz); ``production`` is the
AHRS and air-data computer of a light turboprop's integrated avionics, with an
angle-of-attack probe added (the 208B has none), at its units' output rates. Every number
is an engineering estimate, stated with its reasoning in docs/identify-method.md ("Sensor
grades"); none is a data sheet's.

Measured value = true value at the sample time + bias + noise. The numbers are drawn from
a :class:`numpy.random.Generator` per channel, spawned from the run's seed by
:class:`numpy.random.SeedSequence` in channel order, each channel drawing its bias and then
its noise sample by sample, so :meth:`SensorSuite.measure` (a whole run's DataFrame) and
:meth:`SensorSuite.stream` (sample by sample, during a run) give the same numbers, and
the same seed gives them bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from types import MappingProxyType

import numpy as np
import pandas as pd

from ..core.checks import finite, whole
from ..jsbsim.columns import TIME_INDEX
from .flight import SENSED_COLUMNS, SIM_RATE_HZ, check_rate


@dataclass(frozen=True)
class Sensor:
    """One channel's sensor: white noise RMS and bias RMS (in the channel's unit) and its
    sample rate (Hz, a divisor of 120 Hz).

    Parameters
    ----------
    channel : str
        The channel measured, one of :data:`pyicing.identify.flight.SENSED_COLUMNS`.
    noise_rms : float
        The white noise's RMS, in the channel's unit (>= 0).
    bias_rms : float
        The RMS of the bias, drawn once per run from a zero-mean normal, in the channel's
        unit (>= 0).
    rate_hz : float
        The sample rate, Hz (a divisor of the simulation's rate).
    what : str
        What the sensor is, in words.

    Raises
    ------
    ValueError
        An unknown channel, a negative or non-finite RMS, or a rate that does not divide the
        simulation's.
    """

    channel: str
    noise_rms: float
    bias_rms: float
    rate_hz: float
    what: str

    def __post_init__(self) -> None:
        if self.channel not in SENSED_COLUMNS:
            raise ValueError(f"unknown channel {self.channel!r}; the channels are {', '.join(SENSED_COLUMNS)}")
        for name in ("noise_rms", "bias_rms"):
            finite(f"{self.channel}: {name}", getattr(self, name), minimum=0.0)
        check_rate(self.rate_hz)


@dataclass(frozen=True)
class SensorSuite:
    """A sensor per channel of :data:`SENSED_COLUMNS`, under a grade's name.

    The sensors are kept in the order of :data:`SENSED_COLUMNS` (that of the random streams).

    Parameters
    ----------
    name : str
        The suite's name (a grade's, e.g. ``"research"``).
    sensors : tuple of Sensor
        One sensor per channel of :data:`SENSED_COLUMNS`, in any order.
    description : str, optional
        What the suite is, in words.

    Raises
    ------
    ValueError
        A channel without a sensor, or with more than one.
    """

    name: str
    sensors: tuple[Sensor, ...]
    description: str = ""

    def __post_init__(self) -> None:
        channels = [s.channel for s in self.sensors]
        if sorted(channels) != sorted(SENSED_COLUMNS):
            missing = sorted(set(SENSED_COLUMNS) - set(channels))
            extra = sorted(c for c in set(channels) if channels.count(c) > 1)
            raise ValueError(f"a sensor suite needs one sensor per channel; missing {missing}, repeated {extra}")
        order = {c: i for i, c in enumerate(SENSED_COLUMNS)}
        object.__setattr__(self, "sensors", tuple(sorted(self.sensors, key=lambda s: order[s.channel])))

    @property
    def by_channel(self) -> Mapping[str, Sensor]:
        return MappingProxyType({s.channel: s for s in self.sensors})

    @property
    def max_rate_hz(self) -> float:
        return max(s.rate_hz for s in self.sensors)

    def noiseless(self) -> SensorSuite:
        """The same rates with no noise and no bias (a noise-free experiment).

        Returns
        -------
        SensorSuite
            The suite named ``"<name> (noise-free)"``.
        """
        return SensorSuite(
            f"{self.name} (noise-free)",
            tuple(Sensor(s.channel, 0.0, 0.0, s.rate_hz, s.what) for s in self.sensors),
            self.description,
        )

    def unbiased(self) -> SensorSuite:
        """The same noise and rates with every calibration bias removed: the limit of a
        perfect calibration (what the biases cost the estimates, docs/identify.md).

        Returns
        -------
        SensorSuite
            The suite named ``"<name> (unbiased)"``.
        """
        return SensorSuite(
            f"{self.name} (unbiased)",
            tuple(Sensor(s.channel, s.noise_rms, 0.0, s.rate_hz, s.what) for s in self.sensors),
            self.description,
        )

    def _generators(self, seed: int | np.random.SeedSequence) -> list[np.random.Generator]:
        sequence = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(_seed(seed))
        return [np.random.default_rng(child) for child in sequence.spawn(len(self.sensors))]

    def measure(self, truth: pd.DataFrame, seed: int | np.random.SeedSequence) -> pd.DataFrame:
        """The measurements of a run recorded by :func:`pyicing.identify.flight.fly`.

        Parameters
        ----------
        truth : pandas.DataFrame
            Indexed by ``time_sec`` (uniform, from 0), the columns of :data:`SENSED_COLUMNS`,
            recorded at a rate every sensor's rate divides.
        seed : int or numpy.random.SeedSequence
            The seed of the noise and biases.

        Returns
        -------
        pandas.DataFrame
            Indexed by ``time_sec`` at the fastest sensor's rate, a column per channel
            (NaN between a slower sensor's samples); ``attrs["sensors"]``: the suite.
        """
        missing = [c for c in SENSED_COLUMNS if c not in truth.columns]
        if missing:
            raise ValueError(f"the run lacks the sensed columns {missing} (record it with pyicing.identify.flight.fly)")
        times = truth.index.to_numpy(dtype=float)
        steps = np.round(times * SIM_RATE_HZ)
        if len(times) < 2 or steps[0] != 0 or not np.all(np.diff(steps) == steps[1] - steps[0]):
            raise ValueError("the run must be sampled uniformly from t = 0")
        recorded_every = int(steps[1] - steps[0])
        fastest_every = check_rate(self.max_rate_hz)
        for s in self.sensors:
            if check_rate(s.rate_hz) % recorded_every:
                raise ValueError(f"{s.channel} is sampled at {s.rate_hz:g} Hz: the run is recorded too slowly")
        keep = steps % fastest_every == 0
        out = pd.DataFrame(index=pd.Index(times[keep], name=TIME_INDEX))
        for s, rng in zip(self.sensors, self._generators(seed), strict=True):
            sampled = steps % check_rate(s.rate_hz) == 0
            bias = rng.normal(0.0, s.bias_rms) if s.bias_rms > 0 else 0.0
            noise = rng.normal(0.0, s.noise_rms, int(sampled.sum())) if s.noise_rms > 0 else 0.0
            column = np.full(len(times), np.nan)
            column[sampled] = truth[s.channel].to_numpy(dtype=float)[sampled] + bias + noise
            out[s.channel] = column[keep]
        out.attrs["sensors"] = self.as_dict()
        return out

    def bias_draws(self, seed: int | np.random.SeedSequence) -> dict[str, float]:
        """The calibration biases :meth:`measure` draws for ``seed`` (each channel's first number).

        Parameters
        ----------
        seed : int or numpy.random.SeedSequence
            The seed of the noise and biases (a SeedSequence not yet spawned from: spawning is
            stateful).

        Returns
        -------
        dict of str to float
            The bias per channel, in its unit (0 where the bias RMS is 0).
        """
        drawn = SensorStream(self, self._generators(seed))._bias
        return dict(zip((s.channel for s in self.sensors), drawn, strict=True))

    def stream(self, seed: int | np.random.SeedSequence) -> SensorStream:
        """A measurer fed sample by sample during a run (:meth:`SensorStream.sample`); it
        gives what :meth:`measure` gives for the same run and seed.

        Parameters
        ----------
        seed : int or numpy.random.SeedSequence
            The seed of the noise and biases (a whole number >= 0).

        Returns
        -------
        SensorStream
            The measurer, its biases drawn.
        """
        return SensorStream(self, self._generators(seed))

    def as_dict(self) -> dict:
        """The suite as a plain dict (what the measurements' ``attrs["sensors"]`` hold).

        Returns
        -------
        dict
            ``name``, ``description`` and ``sensors``, a dict per sensor of its fields.
        """
        return {"name": self.name, "description": self.description, "sensors": [asdict(s) for s in self.sensors]}


class SensorStream:
    """Measurements made as a run goes (for an estimator that runs with the flight).

    Made by :meth:`SensorSuite.stream`; each channel's bias is drawn when made.

    Parameters
    ----------
    suite : SensorSuite
        The sensors measuring.
    generators : list of numpy.random.Generator
        A random generator per sensor of the suite, in its order.
    """

    def __init__(self, suite: SensorSuite, generators: list[np.random.Generator]):
        self.suite = suite
        self._rngs = generators
        self._bias = [
            rng.normal(0.0, s.bias_rms) if s.bias_rms > 0 else 0.0
            for s, rng in zip(suite.sensors, generators, strict=True)
        ]

    def sample(self, time_sec: float, truth: Mapping[str, float]) -> dict[str, float]:
        """The channels due at ``time_sec`` (a multiple of 1/120 s), measured from ``truth``
        (the channel's true values at that time); channels not due are absent.

        Parameters
        ----------
        time_sec : float
            The simulation time, s (on the simulation's steps).
        truth : mapping of str to float
            The true value of each channel at that time.

        Returns
        -------
        dict of str to float
            The measured value of each channel whose sensor samples at ``time_sec``.

        Raises
        ------
        ValueError
            A time that is not a simulation step.
        """
        step = round(time_sec * SIM_RATE_HZ)
        if abs(step - time_sec * SIM_RATE_HZ) > 1e-6:
            raise ValueError(f"time_sec={time_sec!r} is not a simulation step (a multiple of 1/{SIM_RATE_HZ} s)")
        out = {}
        for s, rng, bias in zip(self.suite.sensors, self._rngs, self._bias, strict=True):
            if step % check_rate(s.rate_hz) == 0:
                noise = rng.normal(0.0, s.noise_rms) if s.noise_rms > 0 else 0.0
                out[s.channel] = float(truth[s.channel]) + bias + noise
        return out


def _seed(seed) -> int:
    return whole("seed", seed)


_DEG = math.pi / 180.0


def _suite(name: str, description: str, rows: list[tuple[str, float, float, float, str]]) -> SensorSuite:
    return SensorSuite(name, tuple(Sensor(*row) for row in rows), description)


# (channel, noise RMS, bias RMS, rate Hz, what): engineering estimates, reasoned in docs/identify-method.md.
RESEARCH = _suite(
    "research",
    "flight-test instrumentation of an icing research airplane (NASA Glenn Twin Otter kind), 40 Hz",
    [
        ("p_rad_sec", 0.03 * _DEG, 0.05 * _DEG, 40, "rate gyro, research IMU"),
        ("q_rad_sec", 0.03 * _DEG, 0.05 * _DEG, 40, "rate gyro, research IMU"),
        ("r_rad_sec", 0.03 * _DEG, 0.05 * _DEG, 40, "rate gyro, research IMU"),
        ("nx_g", 0.002, 0.002, 40, "servo accelerometer at the CG"),
        ("nz_g", 0.002, 0.002, 40, "servo accelerometer at the CG"),
        ("alpha_deg", 0.05, 0.10, 40, "boom vane, calibrated for upwash and rate"),
        ("beta_deg", 0.05, 0.10, 40, "boom vane, calibrated for sidewash and rate"),
        ("calibrated_airspeed_kts", 0.2, 0.3, 40, "boom pitot-static, calibrated"),
        ("altitude_ft", 2.0, 10.0, 40, "boom pitot-static, calibrated"),
        ("theta_deg", 0.02, 0.05, 40, "inertial navigation system"),
        ("phi_deg", 0.02, 0.05, 40, "inertial navigation system"),
        ("elevator_deg", 0.03, 0.10, 40, "control-surface position transducer"),
        ("power_lever_norm", 0.002, 0.005, 40, "power-lever position transducer"),
    ],
)
PRODUCTION = _suite(
    "production",
    "integrated avionics of a light turboprop: MEMS AHRS 20 Hz, air-data computer 10 Hz, add-on AoA probe",
    [
        ("p_rad_sec", 0.1 * _DEG, 0.05 * _DEG, 20, "MEMS AHRS rate, bias estimated in flight"),
        ("q_rad_sec", 0.1 * _DEG, 0.05 * _DEG, 20, "MEMS AHRS rate, bias estimated in flight"),
        ("r_rad_sec", 0.1 * _DEG, 0.05 * _DEG, 20, "MEMS AHRS rate, bias estimated in flight"),
        ("nx_g", 0.005, 0.01, 20, "MEMS AHRS acceleration (installed near the CG)"),
        ("nz_g", 0.005, 0.01, 20, "MEMS AHRS acceleration (installed near the CG)"),
        ("alpha_deg", 0.2, 0.5, 10, "add-on AoA probe, installation-calibrated"),
        ("beta_deg", 0.5, 1.0, 10, "no vane on the 208B: a lateral-acceleration estimate"),
        ("calibrated_airspeed_kts", 0.5, 1.5, 10, "air-data computer, uncorrected position error"),
        ("altitude_ft", 5.0, 30.0, 10, "air-data computer"),
        ("theta_deg", 0.1, 0.3, 20, "MEMS AHRS attitude"),
        ("phi_deg", 0.1, 0.3, 20, "MEMS AHRS attitude"),
        ("elevator_deg", 0.2, 0.5, 10, "autopilot pitch-servo position"),
        ("power_lever_norm", 0.01, 0.02, 10, "engine-indication power-lever sensor"),
    ],
)
GRADES: Mapping[str, SensorSuite] = MappingProxyType({"research": RESEARCH, "production": PRODUCTION})


def grade(name: str) -> SensorSuite:
    """The sensor suite of a grade (:data:`GRADES`); an unknown name raises ``ValueError``.

    Parameters
    ----------
    name : str
        ``"research"`` or ``"production"``.

    Returns
    -------
    SensorSuite
        The grade's suite.
    """
    try:
        return GRADES[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown sensor grade {name!r}; the grades are {', '.join(GRADES)}") from None


def checked_times(measurements: pd.DataFrame, channels) -> tuple[np.ndarray, np.ndarray]:
    """A measurement frame's sample times and their simulation steps (1/120 s), after the
    checks every estimator makes first: a DataFrame indexed by ``time_sec``, holding
    ``channels``, strictly increasing, on the simulation's steps; ValueError otherwise.

    Parameters
    ----------
    measurements : pandas.DataFrame
        The measurements, indexed by ``time_sec``.
    channels : iterable of str
        The columns the estimator needs.

    Returns
    -------
    times : numpy.ndarray
        The sample times, s.
    steps : numpy.ndarray
        The same as whole simulation steps (int64).
    """
    if not isinstance(measurements, pd.DataFrame) or measurements.index.name != TIME_INDEX:
        raise ValueError(f"measurements must be a DataFrame indexed by {TIME_INDEX} (pyicing.identify.sensors)")
    missing = [c for c in channels if c not in measurements.columns]
    if missing:
        raise ValueError(f"the measurements lack the channels {missing}")
    times = measurements.index.to_numpy(dtype=float)
    if len(times) < 2 or not np.all(np.diff(times) > 0):
        raise ValueError(f"the measurements' {TIME_INDEX} must be strictly increasing")
    steps = times * SIM_RATE_HZ
    if np.abs(steps - np.round(steps)).max() > 1e-6:
        raise ValueError(f"the measurements' times must lie on the simulation's 1/{SIM_RATE_HZ} s steps")
    return times, np.round(steps).astype(np.int64)


def missing_samples(measurements: pd.DataFrame, channel: str, steps: np.ndarray) -> np.ndarray:
    """The times at which ``channel``'s own rate has a sample due and the measurements hold
    NaN (or no row): the samples a dropout lost. The rate is the smallest spacing of the
    channel's finite samples, its phase that of its first one.

    Parameters
    ----------
    measurements : pandas.DataFrame
        The measurements, indexed by ``time_sec`` (:func:`checked_times`).
    channel : str
        The column to check.
    steps : numpy.ndarray
        The rows' times as whole simulation steps (:func:`checked_times`'s).

    Returns
    -------
    numpy.ndarray
        The missing samples' times, s (empty if none is missing).

    Raises
    ------
    ValueError
        A channel with infinite samples, or with fewer than two finite ones.
    """
    values = measurements[channel].to_numpy(dtype=float)
    if np.isinf(values).any():
        raise ValueError(f"channel {channel} has {int(np.isinf(values).sum())} infinite samples")
    at = steps[np.isfinite(values)]
    if len(at) < 2:
        raise ValueError(f"channel {channel} has fewer than 2 samples")
    every = int(np.diff(at).min())
    due = np.arange(steps[0] + (at[0] - steps[0]) % every, steps[-1] + 1, every)
    return due[~np.isin(due, at)] / SIM_RATE_HZ
