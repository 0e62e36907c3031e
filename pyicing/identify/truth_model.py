"""Off-model experiments: a truth airplane that is not the estimator's.

Without it the truth flight and the estimator share the XML, the integrators, the loading
and the exact condition, so a noise-free recovery is exact by construction. A
:class:`TruthModel` is what the real airplane and its instrumentation differ by from the
estimator's model (docs/identify-method.md, "Off-model experiments"), each drawn uniformly
within a stated half-width (:data:`SPREADS`):

* the clean derivatives, through the XML's model-uncertainty factors
  ``aero/uncertainty/k-<derivative>`` (1 in the model): +/- 10 % on CL_alpha, Cm_alpha, Cm_q,
  Cm_de and CD0, +/- 15 % on the lateral ones;
* the ice's effect: each of Table 1's nonzero factors ``icing/f-ice/*`` (shared by both
  surfaces) times 1 +/- 30 %;
* the loading: the weight flown 1 % and the CG 1 % MAC off the load sheet's (which the
  measurements' condition keeps, as the crew's);
* the sensors: each channel's latency, 0 .. 20 ms, independent (two channels skewed by up
  to 20 ms), and the air-data boom and the accelerometers where they are installed,
  not at the CG (:data:`VANE_POSITION_FT`, :data:`ACCELEROMETER_POSITION_FT`), by
  rigid-body kinematics (:func:`at_sensors`).

The draw has its own stream (:func:`truth_seed`), so the sensors' noise and the turbulence
of a seed are the same with and without it. The estimator keeps the nominal model and the
load sheet; :mod:`pyicing.identify.model_error` carries the model part in its intervals.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType

import numpy as np
import pandas as pd

from ..core.checks import finite, whole
from ..flight.icing import Icing
from ..flight.trim import TrimRequest
from ..jsbsim.model import MAX_WEIGHT_LBS
from ..jsbsim.properties import MODEL_UNCERTAINTY_DERIVATIVES
from ..paper.numbers import paper
from .flight import SENSED_COLUMNS, SIM_RATE_HZ, fly
from .installation import MOVED, RATES, Installation, increments

LONGITUDINAL = ("CLalpha", "Cmalpha", "Cmq", "Cmde", "CD0")
LATERAL = tuple(k for k in MODEL_UNCERTAINTY_DERIVATIVES if k not in LONGITUDINAL)
# The stated half-widths (uniform draws; a uniform of half-width a has a sigma of a / sqrt(3)):
# engineering estimates of what a derived model misses, reasoned in docs/identify-method.md.
SPREADS: Mapping[str, float] = MappingProxyType(
    {
        **{k: 0.10 for k in LONGITUDINAL},  # fraction of the derivative
        **{k: 0.15 for k in LATERAL},
        "ice": 0.30,  # fraction of each Table 1 factor
        "weight": 0.01,  # fraction of the gross weight
        "cg": 0.01,  # fraction of the reference chord
        "latency_sec": 0.020,  # each channel's latency lies in [0, this]
    }
)
# Where the sensors are relative to the CG, ft, body axes (x forward, y right, z down).
# Stated assumptions, from the 208B's public geometry (span 52.1 ft; the wing's leading edge
# at FS 177.6 in, the CG at FS 199.5 in at 0.34 MAC; a high wing about 4 ft above the CG):
# the vanes and the pitot-static head on a boom at the left wing, outboard of the propeller's
# slipstream (20 ft out, 77 % of the half span), its tip 8 ft ahead of the leading edge, so
# 10 ft ahead of the CG; the research IMU on the cabin floor, 1 ft aft of and 1 ft below it.
VANE_POSITION_FT = (10.0, -20.0, -4.0)
ACCELEROMETER_POSITION_FT = (-1.0, 0.0, 1.0)


def truth_seed(seed: int) -> np.random.SeedSequence:
    """The truth model's stream of ``seed``: the third child of its SeedSequence, the sensors'
    and the turbulence's being the first two (:func:`pyicing.identify.experiment.seeds`).

    Parameters
    ----------
    seed : int
        A whole number >= 0.

    Returns
    -------
    numpy.random.SeedSequence
        Independent of the sensors' and the turbulence's streams.
    """
    return np.random.SeedSequence(whole("seed", seed)).spawn(3)[2]


def _ice_factors() -> dict[str, float]:
    """Table 1's factors as the XML has them (generated from the same data), nonzero only."""
    return {k: v for k, v in paper().table1.as_dict().items() if v != 0.0}


@dataclass(frozen=True)
class TruthModel:
    """What the flown airplane and its sensors differ by from the estimator's model.

    Parameters
    ----------
    clean : mapping of str to float
        Factor on each clean derivative (:data:`pyicing.jsbsim.properties.MODEL_UNCERTAINTY_DERIVATIVES`),
        1 none.
    ice : mapping of str to float
        Factor on each Table 1 icing factor (``icing/f-ice/<name>``), 1 none.
    weight_factor : float
        The weight flown over the load sheet's.
    cg_offset : float
        The CG flown less the load sheet's, fraction of the reference chord.
    latency_sec : mapping of str to float
        Each channel's latency, s (>= 0; absent: none).
    vane_position_ft, accelerometer_position_ft : tuple of float
        The air-data boom and the accelerometers, ft from the CG in body axes (x forward,
        y right, z down).
    """

    clean: Mapping[str, float] = field(default_factory=dict)
    ice: Mapping[str, float] = field(default_factory=dict)
    weight_factor: float = 1.0
    cg_offset: float = 0.0
    latency_sec: Mapping[str, float] = field(default_factory=dict)
    vane_position_ft: tuple[float, float, float] = (0.0, 0.0, 0.0)
    accelerometer_position_ft: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for name in self.clean:
            if name not in MODEL_UNCERTAINTY_DERIVATIVES:
                raise ValueError(f"no model-uncertainty factor for {name!r}")
        for name in self.ice:
            if name not in paper().table1.as_dict():
                raise ValueError(f"no Table 1 factor {name!r}")
        for name, value in self.latency_sec.items():
            if name not in SENSED_COLUMNS:
                raise ValueError(f"unknown channel {name!r}")
            finite(f"latency of {name}", value, minimum=0.0)
        finite("weight_factor", self.weight_factor, positive=True)
        finite("cg_offset", self.cg_offset)
        for what in ("vane_position_ft", "accelerometer_position_ft"):
            if len(getattr(self, what)) != 3:
                raise ValueError(f"{what} must be (x, y, z), ft")
        object.__setattr__(self, "clean", MappingProxyType(dict(self.clean)))
        object.__setattr__(self, "ice", MappingProxyType(dict(self.ice)))
        object.__setattr__(self, "latency_sec", MappingProxyType(dict(self.latency_sec)))

    @classmethod
    def draw(cls, seed: int, spread: float = 1.0) -> TruthModel:
        """A truth model drawn from ``seed`` (:func:`truth_seed`'s stream), each quantity
        uniform within ``spread`` times its half-width of :data:`SPREADS`.

        Parameters
        ----------
        seed : int
            The experiment's seed (a whole number >= 0).
        spread : float
            Scale of every half-width (default 1, the stated ones; 0: the nominal model with
            the sensors at their positions).

        Returns
        -------
        TruthModel
            The draws in a fixed order (clean, ice, weight, CG, latencies), so a seed gives
            them bit for bit.
        """
        scale = finite("spread", spread, minimum=0.0)
        rng = np.random.default_rng(truth_seed(seed))

        def uniform(half_width: float) -> float:
            return float(rng.uniform(-1.0, 1.0)) * scale * half_width

        clean = {k: 1.0 + uniform(SPREADS[k]) for k in MODEL_UNCERTAINTY_DERIVATIVES}
        ice = {k: 1.0 + uniform(SPREADS["ice"]) for k in _ice_factors()}
        weight = 1.0 + uniform(SPREADS["weight"])
        cg = uniform(SPREADS["cg"])
        latency = {c: float(rng.uniform(0.0, 1.0)) * scale * SPREADS["latency_sec"] for c in SENSED_COLUMNS}
        return cls(clean, ice, weight, cg, latency, VANE_POSITION_FT, ACCELEROMETER_POSITION_FT)

    def properties(self) -> dict[str, float]:
        """The model inputs of the truth flight: the model-uncertainty factors and the
        perturbed Table 1 factors (absolute values, as ``icing/f-ice/*`` holds them).

        Returns
        -------
        dict of str to float
            Property name to value (the loading is the trim's: :meth:`flown_condition`).
        """
        table1 = paper().table1.as_dict()
        out = {f"aero/uncertainty/k-{k}": float(v) for k, v in self.clean.items()}
        out.update({f"icing/f-ice/{k}": float(table1[k] * v) for k, v in self.ice.items()})
        return out

    def flown_condition(self, condition: TrimRequest) -> TrimRequest:
        """The condition as flown: the load sheet's ``condition`` with the actual weight and CG.

        Parameters
        ----------
        condition : TrimRequest
            The load sheet's condition (what the measurements carry).

        Returns
        -------
        TrimRequest
            The same with ``weight_lbs`` times :attr:`weight_factor` and ``cg_fraction`` plus
            :attr:`cg_offset`; the weight at most the model's maximum ramp weight (8,785 lb:
            Table 3's 8,704 lb is 0.93 % below it, so a heavier draw flies at the maximum).
        """
        return replace(
            condition,
            weight_lbs=min(condition.weight_lbs * self.weight_factor, MAX_WEIGHT_LBS),
            cg_fraction=condition.cg_fraction + self.cg_offset,
        )

    def installation(self) -> Installation:
        """Where this airplane's sensors sit: installation data, which a crew has.

        Returns
        -------
        Installation
            The boom's and the accelerometers' positions.
        """
        return Installation(self.vane_position_ft, self.accelerometer_position_ft)

    def sensed(self, truth: pd.DataFrame) -> pd.DataFrame:
        """What the sensors see of a flight: :func:`at_sensors` then :func:`delayed`.

        Parameters
        ----------
        truth : pandas.DataFrame
            A flight of :func:`pyicing.identify.flight.fly` (best at 120 Hz: the latencies
            are interpolated on its samples).

        Returns
        -------
        pandas.DataFrame
            The same columns, the sensed ones at the sensors and delayed.
        """
        moved = at_sensors(truth, self.vane_position_ft, self.accelerometer_position_ft)
        return delayed(moved, self.latency_sec)

    def as_dict(self) -> dict:
        """The truth model as a plain dict (for a result row or a provenance).

        Returns
        -------
        dict
            Its fields, mappings as dicts and positions as lists.
        """
        return {
            "clean": dict(self.clean),
            "ice": dict(self.ice),
            "weight_factor": self.weight_factor,
            "cg_offset": self.cg_offset,
            "latency_sec": dict(self.latency_sec),
            "vane_position_ft": list(self.vane_position_ft),
            "accelerometer_position_ft": list(self.accelerometer_position_ft),
        }


def at_sensors(truth: pd.DataFrame, vane_ft, accelerometer_ft) -> pd.DataFrame:
    """The flight's air data and specific forces where the sensors are, by rigid-body kinematics
    (:func:`pyicing.identify.installation.increments`). The angular accelerations are the
    central differences of the recorded rates (second order; at 120 Hz within 0.1 % of the
    rate's derivative up to 3 Hz).

    Parameters
    ----------
    truth : pandas.DataFrame
        A flight of :func:`pyicing.identify.flight.fly`.
    vane_ft, accelerometer_ft : sequence of float
        (x, y, z) of the boom and the accelerometers, ft from the CG, body axes.

    Returns
    -------
    pandas.DataFrame
        A copy with ``alpha_deg``, ``beta_deg``, ``calibrated_airspeed_kts``, ``nx_g`` and ``nz_g``
        at the sensors.
    """
    out = truth.copy()
    t = truth.index.to_numpy(dtype=float)
    w = np.stack([truth[c].to_numpy(dtype=float) for c in RATES], axis=1)
    w_dot = np.gradient(w, t, axis=0) if len(t) > 2 else np.zeros_like(w)
    added = increments(
        w,
        w_dot,
        truth["calibrated_airspeed_kts"].to_numpy(dtype=float),
        truth["altitude_ft"].to_numpy(dtype=float),
        vane_ft,
        accelerometer_ft,
    )
    for channel in MOVED:
        out[channel] = truth[channel].to_numpy(dtype=float) + added[channel]
    return out


def delayed(frame: pd.DataFrame, latency_sec: Mapping[str, float]) -> pd.DataFrame:
    """Each channel of ``latency_sec`` as its sensor delivers it: its value ``latency`` earlier,
    linearly interpolated between the samples, the first sample held before the start (the
    flights start trimmed).

    Parameters
    ----------
    frame : pandas.DataFrame
        Indexed by time, s.
    latency_sec : mapping of str to float
        The delay of each channel, s.

    Returns
    -------
    pandas.DataFrame
        A copy with those channels delayed.
    """
    out = frame.copy()
    t = frame.index.to_numpy(dtype=float)
    for channel, lag in latency_sec.items():
        if lag > 0:
            values = frame[channel].to_numpy(dtype=float)
            out[channel] = np.interp(t - float(lag), t, values, left=values[0])
    return out


def recording_rate_hz(truth_model: TruthModel | None, sensor_rate_hz: float) -> float:
    """The rate a flight is recorded at: the sensors' without a truth model, the simulation's
    with one (its latencies are fractions of a sensor's sample).

    Parameters
    ----------
    truth_model : TruthModel or None
        The truth model flown, if any.
    sensor_rate_hz : float
        The fastest sensor's rate, Hz.

    Returns
    -------
    float
        Hz.
    """
    return sensor_rate_hz if truth_model is None else float(SIM_RATE_HZ)


def thinned(truth: pd.DataFrame, rate_hz: float) -> pd.DataFrame:
    """A 120 Hz flight at ``rate_hz`` (every k-th sample from t = 0), its attrs kept: the
    truth an experiment keeps beside the measurements.

    Parameters
    ----------
    truth : pandas.DataFrame
        Recorded at the simulation's rate.
    rate_hz : float
        A divisor of it.

    Returns
    -------
    pandas.DataFrame
    """
    every = round(SIM_RATE_HZ / rate_hz)
    out = truth.iloc[::every].copy()
    out.attrs = truth.attrs
    return out


def fly_and_sense(setup, elevator, duration_sec: float, icing: Icing, truth_model) -> tuple:
    """Fly ``setup``'s trim with ``elevator``: the truth at the sensors' rate, and what the
    sensors see of it (with a truth model, its properties flown, the flight recorded at 120 Hz,
    moved to the sensors and delayed, :meth:`TruthModel.sensed`; without one, the truth).

    Parameters
    ----------
    setup : pyicing.identify.experiment.FlightSetup
        The trim, sensors and turbulence (:func:`pyicing.identify.experiment.setup_flight`).
    elevator : pyicing.flight.inputs.ElevatorTable or None
        The elevator flown (added to the trim's).
    duration_sec : float
        Seconds flown.
    icing : pyicing.flight.icing.Icing
        The ice flown.
    truth_model : TruthModel or None
        The truth model, or None (the flight as before, bit for bit).

    Returns
    -------
    truth : pandas.DataFrame
        The flight's true signals (:func:`pyicing.identify.flight.fly`) at the sensors' rate.
    sensed : pandas.DataFrame
        What the sensors see, for :meth:`pyicing.identify.sensors.SensorSuite.measure`.
    """
    suite, air = setup.suite, setup.air
    written = {**air.properties(), **({} if truth_model is None else truth_model.properties())}
    rate = recording_rate_hz(truth_model, suite.max_rate_hz)
    truth = fly(setup.start, elevator, duration_sec, icing, rate_hz=rate, properties=written or None)
    if truth_model is None:
        return truth, truth
    return thinned(truth, suite.max_rate_hz), truth_model.sensed(truth)


def fly_and_measure(setup, elevator, duration_sec: float, icing: Icing, truth_model) -> tuple:
    """Fly ``setup``'s trim with ``elevator`` (:func:`fly_and_sense`) and measure it with its
    sensors and their seed.

    Parameters
    ----------
    setup : pyicing.identify.experiment.FlightSetup
        The trim, sensors and turbulence.
    elevator : pyicing.flight.inputs.ElevatorTable or None
        The elevator flown (added to the trim's).
    duration_sec : float
        Seconds flown.
    icing : pyicing.flight.icing.Icing
        The ice flown.
    truth_model : TruthModel or None
        The truth model, or None.

    Returns
    -------
    truth : pandas.DataFrame
        The flight's true signals at the sensors' rate.
    measurements : pandas.DataFrame
        What the sensors read, without attrs.
    """
    truth, sensed = fly_and_sense(setup, elevator, duration_sec, icing, truth_model)
    return truth, setup.suite.measure(sensed, setup.sensor_seed)
