"""JSBSim's atmospheric turbulence as a property setting: none, light, moderate, severe.

JSBSim 1.3's ``FGWinds`` implements the Dryden turbulence of MIL-F-8785C in two
discretisations (Yeager, NASA CR-1998-206937): ``atmosphere/turb-type`` 3 (Milspec) and
4 (Tustin). Its intensity is set by two properties: above 2000 ft AGL by
``atmosphere/turbulence/milspec/severity``, the index of a probability-of-exceedance
curve of MIL-F-8785C Fig. 7 (0 off, 3 light = 10^-2, 4 moderate = 10^-3, 6 severe =
10^-5); below 1000 ft by ``atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps``
(25, 50, 75 ft/s = 15, 30, 45 kn for light, moderate, severe); in between, both,
interpolated. The reference values are FGWinds.h's table. ``atmosphere/randomseed`` seeds
FGWinds' own random numbers, so a seed gives the same turbulence, bit for bit.

**Milspec, not Tustin**: JSBSim 1.3.3's Tustin form divides by ``tan(dt / (2 tau))``, and
JSBSim evaluates its models once with dt = 0 at the initial condition, so a Tustin run
is NaN from t = 0 (measured: the first row of the output). Milspec is used.

At 15,000 ft, light turbulence is sigma_u = sigma_w = 4.6 ft/s (the table of FGWinds,
MIL-F-8785C Fig. 7), with scale length L = 1750 ft; Milspec also generates the pitch
gust q_g (the gradient of the vertical gust along the span and length of the airplane,
MIL-F-8785C), about 0.02 rad/s RMS at 157 kn true: the largest disturbance an
identification maneuver meets (docs/identify-method.md).

FGWinds rotates the rotary (and horizontal) gusts by the steady wind's direction
``psiw``, recomputed whenever the north wind is not exactly zero; in still air the initial
condition leaves a round-off of about 6e-14 ft/s, whose sign makes ``psiw`` 0 or pi, so the
pitch gust's sign relative to the vertical gust differs between runs (measured). The
equation error of :mod:`pyicing.identify.equation_error` takes that sign from the data.

The properties are JSBSim's own inputs, in the catalog (:mod:`pyicing.jsbsim.properties`:
``TURB_TYPE``, ``TURB_MILSPEC_SEVERITY``, ``TURB_MILSPEC_WINDSPEED_20FT``,
``TURB_RANDOM_SEED``), and written through the model's one write check
(:meth:`pyicing.jsbsim.model.C208B.check_write`).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.checks import whole
from ..jsbsim import properties as P

TURB_TYPE = P.TURB_TYPE.name
SEVERITY = P.TURB_MILSPEC_SEVERITY.name
WINDSPEED_20FT = P.TURB_MILSPEC_WINDSPEED_20FT.name
RANDOM_SEED = P.TURB_RANDOM_SEED.name
MILSPEC = 3  # FGWinds::tType: 0 none, 1 standard, 2 Culp, 3 Milspec, 4 Tustin
MAX_SEED = 2**31 - 1  # FGWinds takes an int


@dataclass(frozen=True)
class Level:
    """A turbulence intensity: the severity index above 2000 ft and the 20 ft wind below.

    Parameters
    ----------
    name : str
        The level's name (a key of :data:`LEVELS`).
    severity : int
        The index of MIL-F-8785C's probability-of-exceedance curve, JSBSim's
        ``atmosphere/turbulence/milspec/severity`` (0: off).
    windspeed_at_20ft_fps : float
        The wind at 20 ft AGL, ft/s, that sets the intensity at low altitude.
    probability_of_exceedance : float
        The curve's probability of exceedance (0 for none).
    """

    name: str
    severity: int
    windspeed_at_20ft_fps: float
    probability_of_exceedance: float


# FGWinds.h's reference table (MIL-F-8785C Fig. 7 and 3.7.3).
LEVELS: dict[str, Level] = {
    "none": Level("none", 0, 0.0, 0.0),
    "light": Level("light", 3, 25.0, 1e-2),
    "moderate": Level("moderate", 4, 50.0, 1e-3),
    "severe": Level("severe", 6, 75.0, 1e-5),
}


@dataclass(frozen=True)
class Turbulence:
    """Turbulence of a run: a level of :data:`LEVELS` and the seed of its random numbers.

    Parameters
    ----------
    level : str, optional
        ``"none"`` (default), ``"light"``, ``"moderate"`` or ``"severe"``.
    seed : int, optional
        The seed of FGWinds' random numbers, a whole number in [0, :data:`MAX_SEED`].

    Raises
    ------
    ValueError
        An unknown level, or a seed that is not a whole number in its range.
    """

    level: str = "none"
    seed: int = 0

    def __post_init__(self) -> None:
        if self.level not in LEVELS:
            raise ValueError(f"turbulence must be one of {', '.join(LEVELS)}, got {self.level!r}")
        whole("turbulence seed", self.seed, 0, MAX_SEED)

    @property
    def is_calm(self) -> bool:
        return self.level == "none"

    def properties(self) -> dict[str, float]:
        """The JSBSim inputs that set this turbulence (none for calm air: JSBSim's default,
        Milspec with severity 0, is off).

        Returns
        -------
        dict of str to float
            Property name and value: the turbulence type, the severity index, the 20 ft wind
            (ft/s) and the random seed; empty for calm air.
        """
        if self.is_calm:
            return {}
        level = LEVELS[self.level]
        return {
            TURB_TYPE: float(MILSPEC),
            SEVERITY: float(level.severity),
            WINDSPEED_20FT: level.windspeed_at_20ft_fps,
            RANDOM_SEED: float(self.seed),
        }

    def as_dict(self) -> dict:
        """The turbulence as a plain dict, with its level's reference values.

        Returns
        -------
        dict
            ``level``, ``seed``, ``model`` (the JSBSim model in words), ``severity_index``,
            ``windspeed_at_20ft_fps`` and ``probability_of_exceedance``.
        """
        level = LEVELS[self.level]
        return {
            "level": self.level,
            "seed": self.seed,
            "model": "none" if self.is_calm else "Milspec (JSBSim FGWinds, MIL-F-8785C Dryden)",
            "severity_index": level.severity,
            "windspeed_at_20ft_fps": level.windspeed_at_20ft_fps,
            "probability_of_exceedance": level.probability_of_exceedance,
        }
