"""A simulated identification flight: the iced airplane trimmed, the maneuver flown in
turbulence, the sensors read. What ``pyicing identify --true-...`` and the benchmark fly.

The truth (the severities set, the true signals, the turbulence) stays in
:class:`Experiment`; the measurements carry only what a crew would have: the flight
condition they trimmed at, the maneuver they flew, the sensors' description.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from ..core.checks import whole
from ..flight.icing import Icing
from ..flight.trim import TrimRequest, TrimResult, trim
from ..jsbsim.model import C208B
from ..paper import conditions
from .maneuver import Maneuver
from .sensors import SensorSuite, grade
from .truth_model import TruthModel, fly_and_measure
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
    """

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
        Where the airplane is trimmed (default :data:`IDENTIFICATION_CONDITION`).
    noise : bool
        False: the sensors' rates without noise or bias (a noise-free experiment).
    truth_model : TruthModel, optional
        Fly an airplane that is not the estimator's (:mod:`pyicing.identify.truth_model`);
        default None: the estimator's model, exactly.

    Returns
    -------
    Experiment
    """
    # Everything is checked before any work.
    icing = Icing(wing=wing_severity, tail=tail_severity)
    flown = Maneuver() if maneuver is None else maneuver
    if not isinstance(flown, Maneuver):
        raise ValueError(f"maneuver must be a Maneuver, got {flown!r}")
    setup = setup_flight(icing, sensor_grade, turbulence, seed, condition, noise, truth_model)
    suite, air = setup.suite, setup.air
    truth, measurements = fly_and_measure(setup, flown.elevator_table(), flown.record_sec, icing, truth_model)
    measurements.attrs = {
        "condition": asdict(condition),
        "maneuver": flown.as_dict(),
        "sensors": suite.as_dict(),
        "provenance": truth.attrs["provenance"]["parameters"].get("run"),
    }
    return Experiment(measurements, truth, icing, air, suite, int(seed), truth_model)
