"""A simulated identification flight: the iced airplane trimmed, the maneuver flown in
turbulence, the sensors read. What ``pyicing identify --true-...`` and the benchmark fly.

The truth (the severities set, the true signals, the turbulence, the exact condition
trimmed at, the runs' provenance and seeds) stays in :class:`Experiment`; the measurements
carry only what a crew would have (:func:`crew_attrs`): the flight condition as they know
it (altitude and airspeed as measured before the input, weight and CG from the load
sheet), the maneuver they flew, the sensors' description.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd

from ..core.checks import whole
from ..flight.icing import Icing
from ..flight.trim import TrimRequest, TrimResult, trim
from ..jsbsim.model import C208B
from ..paper import conditions
from .installation import Installation
from .maneuver import Maneuver
from .sensors import SensorSuite, grade
from .truth_model import TruthModel, fly_and_measure, fly_and_sense
from .turbulence import MAX_SEED, Turbulence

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


@dataclass(frozen=True)
class SimulatedFlight:
    """A simulated flight as an estimator is given it: ``measurements``, and beside them the
    ``truth`` (the flight's true signals), the ice, the turbulence, the sensors and the seed.

    Parameters
    ----------
    measurements : pandas.DataFrame
        What the sensors read (:meth:`pyicing.identify.sensors.SensorSuite.measure`).
    truth : pandas.DataFrame
        The flight's true signals (:func:`pyicing.identify.flight.fly`), never given to an
        estimator.
    icing : Icing
        The ice flown.
    turbulence : Turbulence
        The turbulence flown, with its JSBSim seed.
    sensors : SensorSuite
        The sensors that measured it.
    seed : int
        The seed the sensors' noise and the turbulence came from.
    truth_model : TruthModel or None
        What the flown airplane and sensors differed by from the estimator's model
        (:mod:`pyicing.identify.truth_model`); None: none (an on-model flight).
    """

    measurements: pd.DataFrame
    truth: pd.DataFrame
    icing: Icing
    turbulence: Turbulence
    sensors: SensorSuite
    seed: int
    truth_model: TruthModel | None = None

    def _flown(self) -> dict:
        return {
            "turbulence": self.turbulence.as_dict(),
            "sensors": self.sensors.name,
            "seed": self.seed,
            "envelope": self.truth.attrs.get("envelope"),
            **({} if self.truth_model is None else {"truth_model": self.truth_model.as_dict()}),
        }


@dataclass(frozen=True)
class Experiment(SimulatedFlight):
    """A flown maneuver: its ``measurements`` (for the estimator) and its ``truth``.

    Parameters
    ----------
    measurements, truth, icing, turbulence, sensors, seed, truth_model
        As :class:`SimulatedFlight`.
    condition : TrimRequest, optional
        The exact condition trimmed at (the truth's; the measurements carry the crew's,
        :func:`crew_condition`).
    baseline : pandas.DataFrame, optional
        The clean calibration segment's measurements (``simulate_experiment(baseline=True)``):
        the same maneuver and condition flown clean, the same sensors and bias draws.
    baseline_truth : pandas.DataFrame, optional
        That segment's true signals.
    """

    condition: TrimRequest = IDENTIFICATION_CONDITION
    baseline: pd.DataFrame | None = None
    baseline_truth: pd.DataFrame | None = None

    def truth_dict(self) -> dict:
        """What was flown, for a result row.

        Returns
        -------
        dict
            The true wing and tail severities, the turbulence, the sensors' grade, the seed and
            the envelope summary.
        """
        return {"wing_severity": self.icing.wing, "tail_severity": self.icing.tail, **self._flown()}


def seeds(seed: int) -> tuple[np.random.SeedSequence, int]:
    """The sensors' seed sequence and the turbulence's JSBSim seed, both from ``seed``.

    Parameters
    ----------
    seed : int
        A whole number >= 0.

    Returns
    -------
    sensors : numpy.random.SeedSequence
        The sensors' stream.
    turbulence : int
        JSBSim's turbulence seed, below :data:`pyicing.identify.turbulence.MAX_SEED`.

    Raises
    ------
    ValueError
        ``seed`` is not a whole number >= 0.
    """
    sensors, atmosphere = np.random.SeedSequence(whole("seed", seed)).spawn(2)
    return sensors, int(atmosphere.generate_state(1)[0]) % MAX_SEED


@dataclass(frozen=True)
class FlightSetup:
    """What an identification flight is flown and measured with (:func:`setup_flight`).

    Parameters
    ----------
    suite : SensorSuite
        The sensors.
    sensor_seed : numpy.random.SeedSequence
        Their noise's and biases' stream.
    air : Turbulence
        The turbulence.
    start : TrimResult
        The trim flown from.
    """

    suite: SensorSuite
    sensor_seed: np.random.SeedSequence
    air: Turbulence
    start: TrimResult


def setup_flight(
    icing: Icing,
    sensor_grade: str | SensorSuite,
    turbulence: str,
    seed: int,
    condition: TrimRequest,
    noise: bool,
    truth_model: TruthModel | None = None,
) -> FlightSetup:
    """The sensors (noiseless if ``noise`` is False), their seeds and the turbulence from
    ``seed``, each checked, then the trim with ``icing`` at ``condition``: the common start of
    the maneuver experiment and the recursive estimator's encounter.

    Parameters
    ----------
    icing : Icing
        The ice trimmed with.
    sensor_grade : str or SensorSuite
        ``research`` or ``production``, or a suite.
    turbulence : str
        ``none``, ``light``, ``moderate`` or ``severe``.
    seed : int
        The seed of the sensors and the turbulence (:func:`seeds`).
    condition : TrimRequest
        Where the airplane is trimmed.
    noise : bool
        False: the sensors without noise or bias.
    truth_model : TruthModel, optional
        Trim the truth airplane: its properties written, its weight and CG
        (:meth:`~pyicing.identify.truth_model.TruthModel.flown_condition`).

    Returns
    -------
    FlightSetup
    """
    suite = sensor_grade if isinstance(sensor_grade, SensorSuite) else grade(sensor_grade)
    if not noise:
        suite = suite.noiseless()
    sensor_seed, turbulence_seed = seeds(seed)
    air = Turbulence(turbulence, turbulence_seed)
    if not isinstance(condition, TrimRequest):
        raise ValueError(f"condition must be a TrimRequest, got {condition!r}")
    if truth_model is not None and not isinstance(truth_model, TruthModel):
        raise ValueError(f"truth_model must be a TruthModel or None, got {truth_model!r}")
    model = C208B()
    icing.apply(model)
    flown = condition
    if truth_model is not None:
        for name, value in truth_model.properties().items():
            model.set(name, value)
        flown = truth_model.flown_condition(condition)
    return FlightSetup(suite, sensor_seed, air, trim(model, flown))


def simulate_experiment(
    wing_severity: float,
    tail_severity: float,
    *,
    maneuver: Maneuver | None = None,
    turbulence: str = "none",
    sensor_grade: str | SensorSuite = "research",
    seed: int = 0,
    condition: TrimRequest = IDENTIFICATION_CONDITION,
    noise: bool = True,
    truth_model: TruthModel | None = None,
    baseline: bool = False,
) -> Experiment:
    """Trim the airplane with the ice given, fly ``maneuver`` in ``turbulence``, measure it.

    Parameters
    ----------
    wing_severity, tail_severity : float
        The true ice, 0 clean .. 1 the paper's full ice.
    maneuver : Maneuver, optional
        Default: :class:`Maneuver` () (a -3 deg doublet of 2 s at 1 s, 10 s recorded).
    turbulence : str
        ``none``, ``light``, ``moderate`` or ``severe`` (:mod:`pyicing.identify.turbulence`).
    sensor_grade : str or SensorSuite
        ``research`` or ``production`` (:data:`pyicing.identify.sensors.GRADES`), or a suite.
    seed : int
        Seeds the sensors' noise and biases and the turbulence (independent streams).
    condition : TrimRequest
        Where the airplane is trimmed (default :data:`IDENTIFICATION_CONDITION`): kept in the
        :class:`Experiment`; the measurements' ``attrs`` carry the crew's (:func:`crew_attrs`).
    noise : bool
        False: the sensors' rates without noise or bias (a noise-free experiment).
    truth_model : TruthModel, optional
        Fly an airplane that is not the estimator's (:mod:`pyicing.identify.truth_model`);
        default None: the estimator's model, exactly.
    baseline : bool
        True: also fly the calibration segment (:attr:`Experiment.baseline`): the same maneuver
        at the same condition with the airplane clean, in the same turbulence level (another
        realization), measured by the same sensors with the same bias draws (other noise).

    Returns
    -------
    Experiment
    """
    if not isinstance(baseline, bool):
        raise ValueError(f"baseline must be True or False, got {baseline!r}")
    # Everything is checked before any work.
    icing = Icing(wing=wing_severity, tail=tail_severity)
    flown = Maneuver() if maneuver is None else maneuver
    if not isinstance(flown, Maneuver):
        raise ValueError(f"maneuver must be a Maneuver, got {flown!r}")
    setup = setup_flight(icing, sensor_grade, turbulence, seed, condition, noise, truth_model)
    suite, air = setup.suite, setup.air
    truth, measurements = fly_and_measure(setup, flown.elevator_table(), flown.record_sec, icing, truth_model)
    installed = None if truth_model is None else truth_model.installation()
    measurements.attrs = crew_attrs(measurements, flown, suite, condition, installed)
    segment = {}
    if baseline:
        # Seeds 2 and 3 of the experiment's sequence (0 and 1 are the record's, unchanged).
        noise_seed, atmosphere = np.random.SeedSequence(whole("seed", seed)).spawn(4)[2:]
        clean = setup_flight(Icing(), suite, turbulence, seed, condition, True, truth_model)
        calm = Turbulence(turbulence, int(atmosphere.generate_state(1)[0]) % MAX_SEED)
        # The same airplane (its truth model too), clean, in another realization of the air.
        segment["baseline_truth"], sensed = fly_and_sense(
            replace(clean, air=calm), flown.elevator_table(), flown.record_sec, Icing(), truth_model
        )
        # The same sensors' other noise (the unbiased suite's stream) and the record's bias draws.
        segment["baseline"] = suite.unbiased().measure(sensed, noise_seed)
        for channel, bias in suite.bias_draws(seeds(seed)[0]).items():
            segment["baseline"][channel] += bias
        segment["baseline"].attrs = crew_attrs(segment["baseline"], flown, suite, condition, installed)
    return Experiment(measurements, truth, icing, air, suite, int(seed), truth_model, condition=condition, **segment)


def crew_condition(measurements: pd.DataFrame, before_sec: float, load_sheet: TrimRequest) -> TrimRequest:
    """The flight condition as the crew knows it: the altitude and calibrated airspeed as
    measured, averaged over the record's steady part before the input; the weight and CG
    from the load sheet; the flight path flown (``load_sheet``'s target, level by default).

    Parameters
    ----------
    measurements : pandas.DataFrame
        The measurements (``altitude_ft`` and ``calibrated_airspeed_kts``, NaN between samples).
    before_sec : float
        The samples before this time are averaged (a maneuver's start, s).
    load_sheet : TrimRequest
        The weight, CG and flight-path target the crew has; its altitude and airspeed are not read.

    Returns
    -------
    TrimRequest
        The condition, its airspeed calibrated.

    Raises
    ------
    ValueError
        No finite altitude or airspeed sample before the input.
    """
    before = measurements.index.to_numpy(dtype=float) < before_sec - 1e-9
    means = {}
    for channel in ("altitude_ft", "calibrated_airspeed_kts"):
        values = measurements[channel].to_numpy(dtype=float)[before]
        if not np.isfinite(values).any():
            raise ValueError(f"no {channel} sample before the input at {before_sec:g} s")
        means[channel] = float(np.nanmean(values))
    return replace(
        load_sheet,
        altitude_ft=means["altitude_ft"],
        airspeed_kts=means["calibrated_airspeed_kts"],
        airspeed_type="calibrated",
    )


def crew_attrs(
    measurements: pd.DataFrame,
    maneuver: Maneuver,
    suite: SensorSuite,
    load_sheet: TrimRequest,
    installation: Installation | None = None,
) -> dict:
    """What a record's ``attrs`` may carry to an estimator: what a crew has, nothing of the
    truth run's provenance or seeds.

    Parameters
    ----------
    measurements : pandas.DataFrame
        The measurements (:func:`crew_condition` reads them).
    maneuver : Maneuver
        The maneuver flown.
    suite : SensorSuite
        The sensors' description (their grade's noise and bias RMS, not the draws).
    load_sheet : TrimRequest
        The weight and CG (and flight-path target) of the load sheet.
    installation : Installation, optional
        Where the sensors sit, if off the CG (installation data; default: at the CG).

    Returns
    -------
    dict
        ``condition`` (:func:`crew_condition`, as a dict), ``maneuver``, ``sensors`` and,
        for sensors off the CG, ``installation``.
    """
    return {
        "condition": asdict(crew_condition(measurements, maneuver.start_time_sec, load_sheet)),
        "maneuver": maneuver.as_dict(),
        "sensors": suite.as_dict(),
        **({} if installation is None or installation.at_cg else {"installation": installation.as_dict()}),
    }
