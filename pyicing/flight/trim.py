"""Steady trim of the C208B, solved on JSBSim's own accelerations: wings-level, or
with the lateral controls and bank or sideslip solved as well (:class:`LateralTrimRequest`).

JSBSim's built-in trim cannot be used: the airplane's powerplant is a system, not a
JSBSim engine, so JSBSim has no throttle to trim with. Here the unknowns are
(alpha, elevator command, and either the power lever or the flight-path angle); each
residual evaluation writes the state as initial conditions and lets JSBSim compute
the accelerations with dt = 0 (:meth:`C208B.evaluate`). Python computes no force.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, replace
from typing import Literal

import numpy as np
from scipy.optimize import brentq, least_squares

from ..core.checks import finite
from ..core.errors import TrimError
from ..core.units import G_FTPS2, KTS_TO_FPS
from ..jsbsim import properties as P
from ..jsbsim.model import C208B
from .icing import Icing

AirspeedType = Literal["true", "calibrated", "equivalent"]

# Search box: the linear aerodynamics hold from -5 to 16 deg alpha; elevator and power
# lever over their full travel; climb/descent within +/- 20 deg.
ALPHA_BOUNDS_RAD = (math.radians(-5.0), math.radians(16.0))
ELEVATOR_BOUNDS = P.ELEVATOR_CMD.bounds  # the controls' full travel, from the catalog
THROTTLE_BOUNDS = P.THROTTLE_CMD.bounds
ALTITUDE_BOUNDS_FT = P.IC_ALTITUDE.bounds
GAMMA_BOUNDS_RAD = (math.radians(-20.0), math.radians(20.0))
# The slowest airspeed a request may ask, of any type. No wing trims there: at 1 kn and sea
# level the dynamic pressure is 0.0034 psf, and the lightest loading (5,901 lb on the wing's
# 279 ft^2, 21 psf) would need a lift coefficient over 6,000 where a wing gives about 2. So
# the bound refuses no trim that exists, and a slow but real request (40 kn, below the
# stall) still reaches the solver and fails there with its residuals (TrimError). Below it
# the numbers stop meaning anything: JSBSim converts a calibrated 1e-6 kn at 15,000 ft to a
# true airspeed of exactly 0, and the residuals divide by the speed and its square. A
# calibrated or equivalent 1 kn is still 0.98 kn true at the lowest altitude (-1,000 ft).
MIN_AIRSPEED_KTS = 1.0
# Trim only in free flight: the wheels hang envelope.LIMITS.gear_height_ft (4.6 ft) below
# the CG; 10 ft keeps them clear with room.
MIN_HEIGHT_ABOVE_TERRAIN_FT = 10.0
# Converged when every scaled residual is below this: 1e-7 g of speed change, 1e-7 rad/s
# of alpha rate and 1e-7 rad/s^2 of pitch acceleration, far below anything a 700 s run
# could accumulate into a visible drift.
TOLERANCE = 1e-7
# The solver's own stopping tolerances (x, f and gradient), far below TOLERANCE: it polishes
# the trim to the last bits it can reach, so a trim repeats bit for bit on one machine.
# Those last bits follow the BLAS kernel and differ between machines (about 1e-13 deg).
SOLVER_TOLERANCE = 1e-14
# The start of the search: alpha, elevator command, and power lever (or flight-path angle).
INITIAL_ALPHA_RAD = math.radians(4.0)
INITIAL_ELEVATOR_CMD = 0.0
INITIAL_THROTTLE = 0.6
INITIAL_GAMMA_RAD = 0.0

# What a trim's numbers mean, on any machine. TOLERANCE bounds the residuals and, through
# their Jacobian, the unknowns: at every trim `pyicing generate` writes, a residual of
# TOLERANCE is at most 7e-6 deg of alpha, 4e-7 of elevator command, 2e-6 of power lever and
# 3e-5 deg of flight-path angle (the iced cases' gamma, through the clean trim's power
# lever); tests/test_portability.py computes that bound from JSBSim. Two trims of one request, on
# any two machines, so agree within TRIM_AGREEMENT (degrees, ft/s and control fractions
# alike), with margin above that bound; any change of the model that matters moves a trim
# by far more (a severity of 0.01 moves alpha by about 0.008 deg).
TRIM_AGREEMENT = 1e-4
# Files hold a trim to WRITTEN_DECIMALS places: rounding moves each residual by at most
# about 2e-9 (q-dot, through the elevator), 50 times below TOLERANCE, so the file's state
# is still a trim; and machines whose trims differ in the last bits write the same text,
# except for a number within 1e-13 of a rounding boundary (about one in 5,000), which the
# freshness check allows for.
WRITTEN_DECIMALS = 9


TARGETS = ("gamma_deg", "rate_of_climb_fpm", "throttle")


@dataclass(frozen=True)
class TrimRequest:
    """What to trim at: altitude, airspeed (``airspeed_type`` true, calibrated or
    equivalent), loading, and exactly one target: ``gamma_deg`` or ``rate_of_climb_fpm``
    (the power lever is solved for) or ``throttle`` (the flight path is solved for).

    Validated when made, so a bad request fails before anything is written to a model.
    The terrain clearance is checked by :func:`trim` (it depends on the model's terrain).
    The paper's conditions are :func:`pyicing.paper.conditions.condition`.

    Parameters
    ----------
    altitude_ft : float
        Altitude above sea level, feet, within the initial condition's range
        (:data:`ALTITUDE_BOUNDS_FT`, -1,000 .. 30,000 ft).
    airspeed_kts : float
        Airspeed, knots, of the type ``airspeed_type``; at least
        :data:`MIN_AIRSPEED_KTS` (1 kn).
    weight_lbs : float
        Gross weight, pounds (the loading limits are checked by the model,
        :meth:`pyicing.jsbsim.model.C208B.set_loading`).
    cg_fraction : float
        CG position, a fraction of the mean aerodynamic chord (likewise checked by the
        model: 0.10 .. 0.50).
    airspeed_type : {"true", "calibrated", "equivalent"}, optional
        What ``airspeed_kts`` is (default ``"true"``); converted to true airspeed with
        JSBSim's atmosphere.
    gamma_deg : float, optional
        Target flight-path angle, degrees, climb positive, within +/- 20 deg; the power
        lever is solved for.
    rate_of_climb_fpm : float, optional
        Target rate of climb, feet per minute; converted to the flight-path angle at
        the trim's true airspeed (within +/- 20 deg, checked by :func:`trim`); the power
        lever is solved for.
    throttle : float, optional
        Target power lever, 0 (flight idle) .. 1 (maximum power); the flight-path angle
        is solved for.

    Raises
    ------
    ValueError
        A number that is not finite, not exactly one target given, an unknown
        ``airspeed_type``, or a value outside the ranges above.
    """

    altitude_ft: float
    airspeed_kts: float
    weight_lbs: float
    cg_fraction: float
    airspeed_type: AirspeedType = "true"
    gamma_deg: float | None = None
    rate_of_climb_fpm: float | None = None
    throttle: float | None = None

    def __post_init__(self) -> None:
        for name in ("altitude_ft", "airspeed_kts", "weight_lbs", "cg_fraction", *TARGETS):
            value = getattr(self, name)
            if name in TARGETS and value is None:
                continue
            object.__setattr__(self, name, finite(name, value))
        given = [name for name in TARGETS if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError(
                "give exactly one of gamma_deg or rate_of_climb_fpm (throttle is solved for) or throttle "
                f"(gamma is solved for); got {given or 'none'}"
            )
        if self.airspeed_type not in ("true", "calibrated", "equivalent"):
            raise ValueError(f"airspeed_type must be 'true', 'calibrated' or 'equivalent', got {self.airspeed_type!r}")
        if not self.airspeed_kts >= MIN_AIRSPEED_KTS:
            raise ValueError(
                f"airspeed_kts must be at least {MIN_AIRSPEED_KTS:g} kn (no airplane trims slower), "
                f"got {self.airspeed_kts!r}"
            )
        lo, hi = ALTITUDE_BOUNDS_FT
        if not lo <= self.altitude_ft <= hi:
            raise ValueError(f"altitude_ft={self.altitude_ft} outside the model's range [{lo:g}, {hi:g}]")
        if self.throttle is not None and not THROTTLE_BOUNDS[0] <= self.throttle <= THROTTLE_BOUNDS[1]:
            raise ValueError(f"throttle={self.throttle} outside [0, 1]")
        if (
            self.gamma_deg is not None
            and not GAMMA_BOUNDS_RAD[0] <= math.radians(self.gamma_deg) <= GAMMA_BOUNDS_RAD[1]
        ):
            raise ValueError(f"gamma_deg={self.gamma_deg} outside [-20, 20]")

    @property
    def target(self) -> str:
        """Which of :data:`TARGETS` is given: ``"gamma_deg"``, ``"rate_of_climb_fpm"`` or ``"throttle"``."""
        return next(name for name in TARGETS if getattr(self, name) is not None)

    def with_target(self, **target: float) -> TrimRequest:
        """The same request with another target, e.g. ``with_target(throttle=0.7)``.

        Parameters
        ----------
        **target : float
            Exactly one of ``gamma_deg``, ``rate_of_climb_fpm`` or ``throttle`` (units as
            in :class:`TrimRequest`); the other two are cleared.

        Returns
        -------
        TrimRequest
            The new request (validated); this one is unchanged.

        Raises
        ------
        ValueError
            Not exactly one target, or a value the request refuses.
        """
        if len(target) != 1 or next(iter(target)) not in TARGETS:
            raise ValueError(f"with_target takes exactly one of {', '.join(TARGETS)}, got {sorted(target)}")
        return replace(self, **{**dict.fromkeys(TARGETS), **target})

    def with_(self, **changes) -> TrimRequest:
        """The same request with other fields (validated again).

        Parameters
        ----------
        **changes
            Fields of :class:`TrimRequest` and their new values
            (``dataclasses.replace``). Changing the target this way must leave exactly
            one target: :meth:`with_target` clears the others.

        Returns
        -------
        TrimRequest
            The new request; this one is unchanged.

        Raises
        ------
        ValueError
            A value the request refuses.
        TypeError
            A name that is not a field.
        """
        return replace(self, **changes)

    @classmethod
    def from_fields(cls, fields: Mapping) -> TrimRequest:
        """The request a record carries as its fields (``dataclasses.asdict`` of it, as the
        measurements' ``attrs`` and the results' provenance hold it): the one reader of
        that form.

        Parameters
        ----------
        fields : Mapping
            Field names and values, as ``dataclasses.asdict`` wrote them.

        Returns
        -------
        TrimRequest

        Raises
        ------
        ValueError
            A name that is not a field, or a value the request refuses.
        """
        if not isinstance(fields, Mapping):
            raise ValueError(f"a recorded condition is a mapping of a TrimRequest's fields, got {fields!r}")
        unknown = sorted(set(fields) - {f.name for f in dataclasses.fields(cls)})
        if unknown:
            raise ValueError(f"not fields of a TrimRequest: {', '.join(map(str, unknown))}")
        return cls(**fields)

    def as_kwargs(self) -> dict:
        """The request's fields as keyword arguments, the target alone among the three.

        Returns
        -------
        dict
            ``altitude_ft``, ``airspeed_kts``, ``weight_lbs``, ``cg_fraction``,
            ``airspeed_type`` and the one target given (:attr:`target`) with its value.
        """
        out = {k: v for k, v in asdict(self).items() if k not in TARGETS}
        out[self.target] = getattr(self, self.target)
        return out


@dataclass(frozen=True)
class TrimResult:
    """A trimmed, wings-level steady state. Angles in degrees, speeds as named.

    Made by :func:`trim`, which reads each quantity back from JSBSim at the solution.

    Parameters
    ----------
    altitude_ft : float
        Altitude above sea level, feet.
    true_airspeed_fps : float
        True airspeed, feet per second: exactly the initial-condition speed the trim was
        solved at.
    true_airspeed_kts, calibrated_airspeed_kts, equivalent_airspeed_kts : float
        True, calibrated and equivalent airspeed, knots.
    weight_lbs : float
        Gross weight, pounds.
    cg_fraction : float
        CG position, a fraction of the mean aerodynamic chord.
    alpha_deg, theta_deg, gamma_deg : float
        Angle of attack, pitch attitude and flight-path angle (climb positive), degrees.
    elevator_deg : float
        Elevator deflection, degrees.
    elevator_cmd_norm : float
        Elevator command, -1 (pull) .. 1 (push).
    throttle_norm : float
        Power lever, 0 (flight idle) .. 1 (maximum power).
    CL, CD : float
        Airplane lift and drag coefficients.
    thrust_lbs : float
        Propeller thrust, pounds.
    shaft_power_hp : float
        Engine shaft power, horsepower; NaN if the model has no such property.
    rate_of_climb_fpm : float
        Rate of climb, feet per minute.
    qbar_psf : float
        Dynamic pressure, pounds per square foot.
    max_residual : float
        The largest absolute scaled residual (V-dot / g, alpha-dot, q-dot) at the
        solution, below the trim's tolerance.
    request : TrimRequest or None, optional
        What was asked (default None).
    icing : Icing or None, optional
        The ice the model had, read from it (default None: a model without ice
        properties).
    case : str or None, optional
        The maneuver (:mod:`pyicing.paper.cases`) this trim starts, if any (default
        None).
    """

    altitude_ft: float
    true_airspeed_fps: float  # exactly the initial-condition speed the trim was solved at
    true_airspeed_kts: float
    calibrated_airspeed_kts: float
    equivalent_airspeed_kts: float
    weight_lbs: float
    cg_fraction: float
    alpha_deg: float
    theta_deg: float
    gamma_deg: float
    elevator_deg: float
    elevator_cmd_norm: float
    throttle_norm: float
    CL: float
    CD: float
    thrust_lbs: float
    shaft_power_hp: float
    rate_of_climb_fpm: float
    qbar_psf: float
    max_residual: float
    # What was asked and the ice the model had: a result carries its identity.
    request: TrimRequest | None = None
    icing: Icing | None = None
    case: str | None = None  # the maneuver (pyicing.paper.cases) this trim starts, if any

    def as_dict(self) -> dict[str, float]:
        """The trimmed quantities (the request and the ice are attributes).

        Returns
        -------
        dict of str to float
            Each field's name and value, ``request``, ``icing`` and ``case`` left out.
        """
        return {k: v for k, v in asdict(self).items() if k not in ("request", "icing", "case")}


def _set_state(model: C208B, vt_fps: float, altitude_ft: float, alpha: float, gamma: float) -> None:
    model.set(P.IC_ALTITUDE, altitude_ft)
    model.set(P.IC_TRUE_AIRSPEED, vt_fps)
    model.set(P.IC_BETA, 0.0)
    model.set(P.IC_PHI, 0.0)
    model.set(P.IC_P, 0.0)
    model.set(P.IC_Q, 0.0)
    model.set(P.IC_R, 0.0)
    model.set(P.IC_GAMMA, gamma)
    model.set(P.IC_ALPHA, alpha)


# The symmetric trim's evaluation: what each residual evaluation writes, in this order (the
# controls, then the initial condition as _set_state writes it), and what it reads back.
_TRIM_INPUTS = (
    P.ELEVATOR_CMD,
    P.PITCH_TRIM_CMD,
    P.THROTTLE_CMD,
    P.IC_ALTITUDE,
    P.IC_TRUE_AIRSPEED,
    P.IC_BETA,
    P.IC_PHI,
    P.IC_P,
    P.IC_Q,
    P.IC_R,
    P.IC_GAMMA,
    P.IC_ALPHA,
)
_TRIM_OUTPUTS = (P.U_BODY, P.W_BODY, P.UDOT, P.WDOT, P.QDOT)


def _scaled(u: float, w: float, udot: float, wdot: float, qdot: float) -> np.ndarray:
    """Scaled (V-dot / g, alpha-dot, q-dot) from JSBSim's body velocities and accelerations
    (ft/s, ft/s^2, rad/s^2)."""
    v = math.hypot(u, w)
    vdot = (u * udot + w * wdot) / v
    alphadot = (u * wdot - w * udot) / (v * v)
    return np.array([vdot / G_FTPS2, alphadot, qdot])


def _residuals(model: C208B) -> np.ndarray:
    """Scaled (V-dot / g, alpha-dot, q-dot) from JSBSim's body accelerations."""
    return _scaled(*(model.get(name) for name in _TRIM_OUTPUTS))


def true_airspeed_fps(model: C208B, airspeed_kts: float, airspeed_type: AirspeedType, altitude_ft: float) -> float:
    """Convert an airspeed to true airspeed with JSBSim's own atmosphere.

    A calibrated or equivalent airspeed is written to ``model``'s initial condition (with
    the altitude) and the true airspeed read back; a true airspeed is only converted to
    feet per second, the model untouched.

    Parameters
    ----------
    model : C208B
        The model whose atmosphere converts (its initial-condition altitude and airspeed
        are set).
    airspeed_kts : float
        The airspeed, knots, of the type ``airspeed_type``.
    airspeed_type : {"true", "calibrated", "equivalent"}
        What ``airspeed_kts`` is.
    altitude_ft : float
        Altitude above sea level, feet.

    Returns
    -------
    float
        True airspeed, feet per second.

    Raises
    ------
    ValueError
        An unknown ``airspeed_type``.
    """
    if airspeed_type == "true":
        return airspeed_kts * KTS_TO_FPS
    model.set(P.IC_ALTITUDE, altitude_ft)
    if airspeed_type == "calibrated":
        model.set(P.IC_CALIBRATED_AIRSPEED, airspeed_kts)
    elif airspeed_type == "equivalent":
        model.set(P.IC_EQUIVALENT_AIRSPEED, airspeed_kts)
    else:
        raise ValueError(f"airspeed_type must be 'true', 'calibrated' or 'equivalent', got {airspeed_type!r}")
    return model.get(P.IC_TRUE_AIRSPEED)


def max_trimmed_lift_coefficient(
    model: C208B,
    *,
    altitude_ft: float,
    airspeed_kts: float,
    airspeed_type: AirspeedType = "true",
    step_deg: float = 0.1,
) -> float:
    """The largest airplane CL at which the model balances its pitching moment within
    trim's search box (alpha in ALPHA_BOUNDS_RAD, elevator in ELEVATOR_BOUNDS), at the
    given altitude and airspeed, for the loading and ice already set on ``model``; NaN
    if the moment balances nowhere.

    Read from JSBSim (q-dot and CL at each alpha, the elevator that zeroes q-dot found by
    Brent's method), not computed here: it tells a trim that cannot exist, because the
    weight needs more lift than the iced airplane gives, from a solver failure.

    Parameters
    ----------
    model : C208B
        The model, its loading and ice set; its initial condition, elevator and pitch
        trim commands are written (pitch trim to 0) and left at the last alpha tried.
    altitude_ft : float
        Altitude above sea level, feet.
    airspeed_kts : float
        Airspeed, knots, of the type ``airspeed_type``.
    airspeed_type : {"true", "calibrated", "equivalent"}, optional
        What ``airspeed_kts`` is (default ``"true"``).
    step_deg : float, optional
        The alpha step of the sweep, degrees (default 0.1), wings level and the flight
        path level.

    Returns
    -------
    float
        The largest lift coefficient at which q-dot is zeroed, or NaN if at no alpha.

    Raises
    ------
    ValueError
        An unknown ``airspeed_type``.
    """
    vt = true_airspeed_fps(model, airspeed_kts, airspeed_type, altitude_ft)
    model.set(P.PITCH_TRIM_CMD, 0.0)

    def pitch_acceleration(elevator: float, alpha: float) -> float:
        model.set(P.ELEVATOR_CMD, elevator)
        _set_state(model, vt, altitude_ft, alpha, 0.0)
        model.evaluate()
        return model.get(P.QDOT)

    best = math.nan
    for alpha in np.arange(ALPHA_BOUNDS_RAD[0], ALPHA_BOUNDS_RAD[1] + 1e-12, math.radians(step_deg)):
        lo, hi = (pitch_acceleration(e, float(alpha)) for e in ELEVATOR_BOUNDS)
        if lo * hi > 0.0:
            continue
        elevator = brentq(pitch_acceleration, *ELEVATOR_BOUNDS, args=(float(alpha),), xtol=1e-6)
        pitch_acceleration(elevator, float(alpha))
        cl = model.get(P.CL)
        best = cl if math.isnan(best) else max(best, cl)
    return best


def _trimmed_state(model: C208B) -> dict[str, float]:
    """The longitudinal quantities every trim result reads back from the trimmed model."""
    return {
        "alpha_deg": math.degrees(model.get(P.ALPHA)),
        "theta_deg": math.degrees(model.get(P.THETA)),
        "gamma_deg": math.degrees(model.get(P.GAMMA)),
        "elevator_deg": model.get(P.ELEVATOR_POS_DEG),
        "elevator_cmd_norm": model.get(P.ELEVATOR_CMD),
        "throttle_norm": model.get(P.THROTTLE_CMD),
        "CL": model.get(P.CL),
        "CD": model.get(P.CD),
        "thrust_lbs": model.get(P.THRUST),
        "shaft_power_hp": model.get(P.SHAFT_POWER) if model.has(P.SHAFT_POWER) else float("nan"),
        "rate_of_climb_fpm": model.get(P.CLIMB_RATE) * 60.0,
        "qbar_psf": model.get(P.QBAR),
    }


def trim(model: C208B, request: TrimRequest, /, *, max_evaluations: int = 400, **fields: object) -> TrimResult:
    """Trim wings-level as ``request`` asks (or, for a :class:`LateralTrimRequest`, with
    the aileron, rudder and its sideslip or bank solved as well): at its flight-path angle or rate of climb
    (power lever solved for), or at its power lever (flight-path angle solved for). The
    paper's conditions are :func:`pyicing.paper.conditions.condition`; any other is a
    :class:`TrimRequest` made by hand.

    Loads the model to the request's weight and CG, then solves for alpha, the elevator
    command and the power lever (or flight-path angle) by bounded least squares on
    JSBSim's own accelerations (V-dot / g, alpha-dot, q-dot), within the search box
    (alpha -5 .. 16 deg, the controls' full travel, gamma +/- 20 deg). The ice is the
    model's as it stands (:meth:`pyicing.flight.icing.Icing.apply` it first); the pitch
    trim command is set to 0; the elevator's trim tab is then set for zero column force
    (``fcs/elevator-tab-cmd-deg``, within its +/- 25 deg: the tab moves the hinge moment
    only, so the trim is the same with or without it). Leaves ``model`` at the trimmed
    state (as its initial condition) and returns the trimmed quantities.

    Parameters
    ----------
    model : C208B
        The model to trim, with its ice already set; its loading, controls and
        initial conditions are written.
    request : TrimRequest
        What to trim at (positional only).
    max_evaluations : int, optional
        Most residual evaluations the solver may make (keyword only, default 400).
    **fields : object
        Refused: a request's fields given loose (``trim(model, altitude_ft=...)``, the
        form before requests were one type) raise a TypeError saying how to ask.

    Returns
    -------
    TrimResult
        The trimmed state (angles in degrees, the speeds, the controls, CL, CD, thrust,
        shaft power, rate of climb, qbar and the largest scaled residual), with
        ``request`` and the model's ``icing`` (None for a model without the icing
        system).

    Raises
    ------
    TypeError
        A request's fields given as keywords (``**fields``).
    ValueError
        ``request`` is not a :class:`TrimRequest`, its altitude is less than
        :data:`MIN_HEIGHT_ABOVE_TERRAIN_FT` (10 ft) above the model's terrain, or its
        rate of climb needs a flight path beyond +/- 20 deg.
    LoadingError
        A weight or CG the airplane cannot be loaded to.
    TrimError
        No steady state within the search box: a scaled residual at or above
        :data:`TOLERANCE` (the message names the condition, the residuals, the unknowns
        at their limits and a stalled surface).
    """
    if fields:
        raise TypeError(
            f"trim takes one TrimRequest, not its fields ({', '.join(sorted(fields))}): "
            "trim(model, TrimRequest(...)), or trim(model, pyicing.paper.conditions.condition(name)) for the paper's"
        )
    if not isinstance(request, TrimRequest):
        raise ValueError(
            "request must be a TrimRequest (pyicing.paper.conditions.condition(name) gives the paper's), "
            f"got {request!r}"
        )
    if isinstance(request, LateralTrimRequest):
        return _lateral_trim(model, request, max_evaluations)
    altitude_ft, airspeed_kts, airspeed_type = request.altitude_ft, request.airspeed_kts, request.airspeed_type
    weight_lbs, cg_fraction = request.weight_lbs, request.cg_fraction
    gamma_deg, rate_of_climb_fpm, throttle = request.gamma_deg, request.rate_of_climb_fpm, request.throttle
    terrain = model.get(P.IC_TERRAIN_ELEVATION)
    if altitude_ft - terrain < MIN_HEIGHT_ABOVE_TERRAIN_FT:
        raise ValueError(
            f"altitude_ft={altitude_ft} is less than {MIN_HEIGHT_ABOVE_TERRAIN_FT:.0f} ft above the terrain "
            f"({terrain} ft): the gear would touch it; trim is for free flight (lower ic/terrain-elevation-ft)"
        )
    model.set_loading(weight_lbs, cg_fraction)
    vt = true_airspeed_fps(model, airspeed_kts, airspeed_type, altitude_ft)
    if rate_of_climb_fpm is not None:
        sin_gamma = rate_of_climb_fpm / 60.0 / vt
        if not abs(sin_gamma) <= math.sin(GAMMA_BOUNDS_RAD[1]):
            raise ValueError(f"rate_of_climb_fpm={rate_of_climb_fpm} needs a flight path beyond +/- 20 deg")
        gamma_deg = math.degrees(math.asin(sin_gamma))
    condition = {
        "altitude_ft": altitude_ft,
        "airspeed_kts": airspeed_kts,
        "airspeed_type": airspeed_type,
        "weight_lbs": weight_lbs,
        "cg_fraction": cg_fraction,
        "gamma_deg": gamma_deg,
        "rate_of_climb_fpm": rate_of_climb_fpm,
        "throttle": throttle,
    }
    solve_gamma = throttle is not None
    gamma_fixed = None if solve_gamma else math.radians(gamma_deg)
    # Each evaluation writes the property nodes directly, each value checked against its
    # input's bounds (C208B.state_evaluator: the checks of C208B.set, the names resolved
    # once), and evaluates as C208B.evaluate does: the same writes, in _set_state's order.
    evaluate = model.state_evaluator(_TRIM_INPUTS, _TRIM_OUTPUTS)

    def fun(x: np.ndarray) -> np.ndarray:
        alpha, elevator, third = x
        gamma, power = (third, throttle) if solve_gamma else (gamma_fixed, third)
        return _scaled(*evaluate((elevator, 0.0, power, altitude_ft, vt, 0.0, 0.0, 0.0, 0.0, 0.0, gamma, alpha)))

    x0 = np.array([INITIAL_ALPHA_RAD, INITIAL_ELEVATOR_CMD, INITIAL_GAMMA_RAD if solve_gamma else INITIAL_THROTTLE])
    third_bounds = GAMMA_BOUNDS_RAD if solve_gamma else THROTTLE_BOUNDS
    lower = np.array([ALPHA_BOUNDS_RAD[0], ELEVATOR_BOUNDS[0], third_bounds[0]])
    upper = np.array([ALPHA_BOUNDS_RAD[1], ELEVATOR_BOUNDS[1], third_bounds[1]])
    sol = least_squares(
        fun,
        x0,
        bounds=(lower, upper),
        method="trf",
        xtol=SOLVER_TOLERANCE,
        ftol=SOLVER_TOLERANCE,
        gtol=SOLVER_TOLERANCE,
        max_nfev=max_evaluations,
    )
    res = fun(sol.x)
    worst = float(np.max(np.abs(res)))
    if not worst < TOLERANCE:
        names = ("vdot_g", "alphadot_rad_sec", "qdot_rad_sec2")
        residuals = dict(zip(names, (float(r) for r in res), strict=True))
        at_bounds = [
            label
            for label, xi, lo, hi in zip(
                ("alpha", "elevator", "gamma" if solve_gamma else "throttle"), sol.x, lower, upper, strict=True
            )
            if xi <= lo + 1e-9 or xi >= hi - 1e-9
        ]
        detail = f"; at its limit: {', '.join(at_bounds)}" if at_bounds else ""
        stalled = [
            surface
            for surface, prop in (("wing", P.WING_STALL_MARGIN), ("tail", P.TAIL_STALL_MARGIN))
            if model.has(prop) and model.get(prop) < 0.5
        ]
        if stalled:
            detail += f"; the {' and '.join(stalled)} at its stall angle: below the stall speed for this weight and ice"
        raise TrimError(
            f"trim failed at {condition}: residuals {residuals}{detail}",
            condition=condition,
            residuals=residuals,
        )
    result = TrimResult(
        altitude_ft=altitude_ft,
        true_airspeed_fps=vt,
        true_airspeed_kts=model.get(P.TRUE_AIRSPEED_KTS),
        calibrated_airspeed_kts=model.get(P.CALIBRATED_AIRSPEED),
        equivalent_airspeed_kts=model.get(P.EQUIVALENT_AIRSPEED),
        weight_lbs=model.get(P.WEIGHT),
        cg_fraction=model.get(P.CG_FRACTION),
        **_trimmed_state(model),
        max_residual=worst,
        request=request,
        icing=Icing.from_model(model) if model.has("icing/wing/severity-final") else None,
    )
    _trim_tab(model)
    return result


def _trim_tab(model: C208B) -> None:
    """Set the elevator's trim tab for zero column force at the trimmed state, within its
    travel, and evaluate the model there (systems/c208b-elevator.xml computes the tab).

    The tab moves only the hinge moment, not the aerodynamics, so the trimmed state and
    everything read above are unchanged; a model without the elevator system is left as it is.
    """
    if not model.has(P.ELEVATOR_TAB_CMD):
        return
    lo, hi = P.ELEVATOR_TAB_CMD.bounds
    model.set(P.ELEVATOR_TAB_CMD, min(hi, max(lo, model.get(P.ELEVATOR_TAB_ZERO_FORCE))))
    model.evaluate()


LATERAL_MODES = ("wings-level", "zero-sideslip", "sideslip")
# The lateral unknowns' search box: the controls' full travel; sideslip within +/- 20 deg,
# bank within +/- 30 deg (a steady straight flight needs far less; beyond it is a turn).
# "sideslip" holds a given sideslip (a crosswind's steady-heading slip) and solves the bank.
AILERON_BOUNDS = P.AILERON_CMD.bounds
RUDDER_BOUNDS = P.RUDDER_CMD.bounds
LATERAL_ANGLE_BOUNDS_RAD = {
    "wings-level": math.radians(20.0),
    "zero-sideslip": math.radians(30.0),
    "sideslip": math.radians(30.0),
}
_V_BODY = "velocities/v-fps"  # body y velocity, ft/s
_VDOT_BODY = "accelerations/vdot-ft_sec2"
IC_THETA = "ic/theta-rad"  # initial pitch attitude, rad (the sideslip mode sets it last)


@dataclass(frozen=True)
class LateralTrimRequest(TrimRequest):
    """A :class:`TrimRequest` that also solves the lateral-directional balance: the
    aileron and rudder commands and, as ``lateral`` says, the sideslip (``"wings-level"``:
    bank 0) or the bank (``"zero-sideslip"``: sideslip 0; ``"sideslip"``: the sideslip
    ``sideslip_deg``, a crosswind's steady-heading slip), in steady straight flight
    (p = q = r = 0). For an airplane with asymmetric ice (issue 23; docs/lateral-ice.md).
    A plain :class:`TrimRequest` trims wings level at zero sideslip with the lateral
    controls as they are set, as before.

    Parameters
    ----------
    altitude_ft, airspeed_kts, weight_lbs, cg_fraction, airspeed_type : optional
        As :class:`TrimRequest`.
    gamma_deg, rate_of_climb_fpm, throttle : float, optional
        As :class:`TrimRequest` (exactly one).
    lateral : {"wings-level", "zero-sideslip", "sideslip"}, optional
        Which lateral unknown is solved with the controls (default ``"wings-level"``;
        ``"sideslip"`` solves the bank at ``sideslip_deg``).
    sideslip_deg : float, optional
        The sideslip held by ``"sideslip"``, degrees, nose left of the wind positive
        (JSBSim's beta: the wind from the right), within +/- 20 deg; 0 for the other modes
        (default 0).

    Raises
    ------
    ValueError
        As :class:`TrimRequest`, an unknown ``lateral``, or a sideslip that is not finite,
        beyond +/- 20 deg, or given to another mode.
    """

    lateral: str = "wings-level"
    sideslip_deg: float = 0.0

    def __post_init__(self) -> None:
        if self.lateral not in LATERAL_MODES:
            raise ValueError(f"lateral must be 'wings-level', 'zero-sideslip' or 'sideslip', got {self.lateral!r}")
        beta = finite("sideslip_deg", self.sideslip_deg, bounds=(-20.0, 20.0))
        if beta != 0.0 and self.lateral != "sideslip":
            raise ValueError(f"sideslip_deg={beta!r} is held only by lateral='sideslip', not {self.lateral!r}")
        object.__setattr__(self, "sideslip_deg", beta)
        super().__post_init__()


@dataclass(frozen=True)
class LateralTrimResult(TrimResult):
    """A trimmed steady straight flight with its lateral controls: a :class:`TrimResult`
    and the lateral unknowns (made by :func:`trim` for a :class:`LateralTrimRequest`).

    Parameters
    ----------
    altitude_ft, true_airspeed_fps, true_airspeed_kts, calibrated_airspeed_kts : float
        As :class:`TrimResult`.
    equivalent_airspeed_kts, weight_lbs, cg_fraction, alpha_deg, theta_deg, gamma_deg : float
        As :class:`TrimResult`.
    elevator_deg, elevator_cmd_norm, throttle_norm, CL, CD, thrust_lbs : float
        As :class:`TrimResult`.
    shaft_power_hp, rate_of_climb_fpm, qbar_psf, max_residual : float
        As :class:`TrimResult` (``max_residual`` over the six residuals).
    request, icing, case : optional
        As :class:`TrimResult`.
    aileron_cmd_norm, rudder_cmd_norm : float
        Aileron and rudder commands, -1 .. 1 (aileron positive: right roll).
    aileron_deg, rudder_deg : float
        Their deflections, degrees.
    beta_deg, phi_deg : float
        Sideslip and bank angle, degrees.
    """

    aileron_cmd_norm: float = 0.0
    rudder_cmd_norm: float = 0.0
    aileron_deg: float = 0.0
    rudder_deg: float = 0.0
    beta_deg: float = 0.0
    phi_deg: float = 0.0


def _lateral_residuals(model: C208B) -> np.ndarray:
    """Scaled (V-dot / g, alpha-dot, q-dot, beta-dot, p-dot, r-dot) from JSBSim's body accelerations."""
    u, v, w = model.get(P.U_BODY), model.get(_V_BODY), model.get(P.W_BODY)
    udot, vdot, wdot = model.get(P.UDOT), model.get(_VDOT_BODY), model.get(P.WDOT)
    vt = math.sqrt(u * u + v * v + w * w)
    uw2 = u * u + w * w
    vtdot = (u * udot + v * vdot + w * wdot) / vt
    alphadot = (u * wdot - w * udot) / uw2
    betadot = (vdot * vt - v * vtdot) / (vt * math.sqrt(uw2))
    return np.array([vtdot / G_FTPS2, alphadot, model.get(P.QDOT), betadot, model.get(P.PDOT), model.get(P.RDOT)])


def _set_sideslip(model: C208B, alpha: float, beta: float, phi: float, gamma: float) -> None:
    """Sideslip and bank at once, the flight path kept (radians). JSBSim's initial condition
    keeps alpha and beta when the bank or the pitch attitude is set and moves the flight path,
    so the pitch attitude is set last, for ``gamma``: sin(gamma) = a sin(theta) - b cos(theta),
    a = cos(alpha) cos(beta), b = sin(beta) sin(phi) + sin(alpha) cos(beta) cos(phi) (the
    wind axis's vertical component in the body's Euler angles). The heading is set to 0
    first: setting the sideslip turns it, and the Earth's rotation seen in the body axes
    follows it (about 1e-5 rad/s of alpha-dot per 0.2 rad), so each evaluation starts from
    the same heading and repeats bit for bit."""
    model.set(P.IC_PSI, 0.0)
    model.set(P.IC_BETA, beta)
    model.set(P.IC_PHI, phi)
    a = math.cos(alpha) * math.cos(beta)
    b = math.sin(beta) * math.sin(phi) + math.sin(alpha) * math.cos(beta) * math.cos(phi)
    model.set(IC_THETA, math.atan2(b, a) + math.asin(math.sin(gamma) / math.hypot(a, b)))


def _lateral_trim(model: C208B, request: LateralTrimRequest, max_evaluations: int) -> LateralTrimResult:
    """The lateral trim: the symmetric trim's answer as the start, then all six unknowns."""
    model.set(P.AILERON_CMD, 0.0)
    model.set(P.RUDDER_CMD, 0.0)
    start = trim(model, TrimRequest(**{k: getattr(request, k) for k in _TRIM_FIELDS}), max_evaluations=max_evaluations)
    vt = start.true_airspeed_fps
    solve_gamma = request.throttle is not None
    gamma_fixed = math.radians(start.gamma_deg)
    bank = request.lateral in ("zero-sideslip", "sideslip")

    def apply(x: np.ndarray) -> None:
        alpha, elevator, third, aileron, rudder, angle = x
        model.set(P.ELEVATOR_CMD, elevator)
        model.set(P.PITCH_TRIM_CMD, 0.0)
        model.set(P.THROTTLE_CMD, request.throttle if solve_gamma else third)
        model.set(P.AILERON_CMD, aileron)
        model.set(P.RUDDER_CMD, rudder)
        gamma = third if solve_gamma else gamma_fixed
        _set_state(model, vt, request.altitude_ft, alpha, gamma)
        if request.lateral == "sideslip":
            _set_sideslip(model, alpha, math.radians(request.sideslip_deg), angle, gamma)
        else:
            model.set(P.IC_PHI if bank else P.IC_BETA, angle)
        model.evaluate()

    def fun(x: np.ndarray) -> np.ndarray:
        apply(x)
        return _lateral_residuals(model)

    x0 = np.array(
        [
            math.radians(start.alpha_deg),
            start.elevator_cmd_norm,
            gamma_fixed if solve_gamma else start.throttle_norm,
            0.0,
            0.0,
            0.0,
        ]
    )
    third_bounds = GAMMA_BOUNDS_RAD if solve_gamma else THROTTLE_BOUNDS
    limit = LATERAL_ANGLE_BOUNDS_RAD[request.lateral]
    lower = np.array(
        [ALPHA_BOUNDS_RAD[0], ELEVATOR_BOUNDS[0], third_bounds[0], AILERON_BOUNDS[0], RUDDER_BOUNDS[0], -limit]
    )
    upper = np.array(
        [ALPHA_BOUNDS_RAD[1], ELEVATOR_BOUNDS[1], third_bounds[1], AILERON_BOUNDS[1], RUDDER_BOUNDS[1], limit]
    )
    sol = least_squares(
        fun,
        np.clip(x0, lower, upper),
        bounds=(lower, upper),
        method="trf",
        xtol=SOLVER_TOLERANCE,
        ftol=SOLVER_TOLERANCE,
        gtol=SOLVER_TOLERANCE,
        max_nfev=max_evaluations,
    )
    apply(sol.x)
    res = _lateral_residuals(model)
    worst = float(np.max(np.abs(res)))
    if not worst < TOLERANCE:
        names = ("vdot_g", "alphadot_rad_sec", "qdot_rad_sec2", "betadot_rad_sec", "pdot_rad_sec2", "rdot_rad_sec2")
        residuals = dict(zip(names, (float(r) for r in res), strict=True))
        labels = (
            "alpha",
            "elevator",
            "gamma" if solve_gamma else "throttle",
            "aileron",
            "rudder",
            "bank" if bank else "sideslip",
        )
        at_bounds = [
            label
            for label, xi, lo, hi in zip(labels, sol.x, lower, upper, strict=True)
            if xi <= lo + 1e-9 or xi >= hi - 1e-9
        ]
        detail = f"; at its limit: {', '.join(at_bounds)}" if at_bounds else ""
        raise TrimError(
            f"lateral trim ({request.lateral}) failed at {asdict(request)}: residuals {residuals}{detail}",
            condition=asdict(request),
            residuals=residuals,
        )
    fields = {k: v for k, v in asdict(start).items() if k not in ("request", "icing", "case")}
    fields.update(
        **_trimmed_state(model),
        max_residual=worst,
        aileron_cmd_norm=model.get(P.AILERON_CMD),
        rudder_cmd_norm=model.get(P.RUDDER_CMD),
        aileron_deg=math.degrees(model.get(P.AILERON_POS)),
        rudder_deg=math.degrees(model.get(P.RUDDER_POS)),
        beta_deg=math.degrees(model.get(P.BETA)),
        phi_deg=math.degrees(model.get(P.PHI)),
    )
    result = LateralTrimResult(**fields, request=request, icing=start.icing)
    _trim_tab(model)
    return result


_TRIM_FIELDS = tuple(f.name for f in dataclasses.fields(TrimRequest))
