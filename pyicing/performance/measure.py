"""The airplane's published performance, measured on the JSBSim model through trims.

The figures of :mod:`pyicing.performance.published` (the 208B's stall speeds, maximum rate
of climb, maximum cruise speeds and service ceiling, cargo version with pod at 8750 lb and
ISA), measured on the model and set beside the published ones (:func:`measure`). Every
number it reports is read from JSBSim at a trimmed state (:func:`pyicing.flight.trim.trim`):
Python searches over airspeed or altitude and never computes a force.

How each figure is measured (docs/performance.md):

* **stall speed**: the lowest calibrated airspeed at which the model trims in wings-level
  1 g flight with the power lever at flight idle (the flight path solved for) without
  its wing beyond the stall angle: where ``aero/wf/stall-margin-deg`` reaches zero, the
  angle at which the XML's lift curve has its maximum (CLmax). If the trim fails first
  (elevator stop, tail stall), that speed is the minimum and the result says so;
* **maximum rate of climb**: the best rate of climb over calibrated airspeed at full
  power (the model's one rating is its climb rating, docs/powerplant.md);
* **maximum cruise speed**: the fastest level trim at the POH's maximum cruise power.
  The powerplant system has one ITT-limited rating; the maximum cruise power is the
  least of its torque-limited power and ``cruise_power_fraction`` of its ITT-limited
  power (``powerplant/thermo-power-hp``), a fraction the TOML states with its reason
  (1.0, a choice). :func:`max_level_speed` is the same at full power;
* **service ceiling**: the altitude at which the maximum rate of climb is 100 ft/min.

Examples
--------
>>> from pyicing.jsbsim.model import C208B
>>> from pyicing.performance.measure import stall_speed
>>> stall = stall_speed(C208B(), flaps_norm=0.0)  # doctest: +SKIP
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from scipy.optimize import brentq, minimize_scalar

from ..core.checks import finite
from ..core.errors import TrimError
from ..flight.trim import ALTITUDE_BOUNDS_FT, TrimRequest, TrimResult, trim
from ..jsbsim import properties as P
from ..jsbsim.model import C208B, check_loading
from .published import FIGURES, PublishedFigure, poh

# Sea level: the trims fly over terrain lowered to -1000 ft (the bound of
# ic/terrain-elevation-ft) so that a sea-level point is in free flight, and the model has no
# ground effect.
SEA_LEVEL_FT = 0.0
TERRAIN_FT = -1000.0
# Where the searches look (calibrated or true airspeed, kn; altitude, ft). The stall search
# starts below any stall speed of the model (40 kn, the climb pilot's lower bound) and above
# any (110 kn); the climb-speed search spans the 208B's climb speeds with room (Vy is about
# 104 KIAS at sea level); the cruise search spans 130 KTAS (97 KCAS at 20,000 ft: above the
# stall, and the airplane climbs there at full power below its ceiling) to 230 KTAS, beyond
# any level speed.
STALL_SEARCH_KCAS = (40.0, 110.0)
CLIMB_SEARCH_KCAS = (70.0, 150.0)
CRUISE_SEARCH_KTAS = (130.0, 230.0)
CEILING_SEARCH_FT = (10_000.0, 29_000.0)
# Search tolerances: 0.01 kn on a stall speed (a hundredth of the POH's 1 kn resolution),
# 0.05 kn on the best climb speed (the rate of climb is flat there: 1e-3 ft/min), 0.01 kn on
# a cruise speed, 1 ft on a ceiling.
STALL_TOLERANCE_KTS = 0.01
CLIMB_TOLERANCE_KTS = 0.05
CRUISE_TOLERANCE_KTS = 0.01
CEILING_TOLERANCE_FT = 1.0
# A stall margin below this (deg) counts as the stall angle reached; above it at the
# slowest trim, something else (the elevator stop, the tail) limited the speed.
STALL_MARGIN_REACHED_DEG = 0.05
# The climb search starts this factor above the flaps-up stall speed at idle: at full power
# the thrust's lift lowers the stall speed, so every trim of the search is unstalled.
STALL_MARGIN_FACTOR = 1.05


# --- measurements on the model ---------------------------------------------------------------
@dataclass(frozen=True)
class StallSpeed:
    """The slowest wings-level trim at flight idle, and what limited it: ``"wing stall"``
    (the wing's stall margin reached zero) or ``"trim limit"`` (the trim failed first, at
    the elevator stop or the tail stall; at every loading and ice tried, down to 0.10 cbar
    fully iced, the wing stalls first).

    Parameters
    ----------
    calibrated_airspeed_kts : float
        The stall speed, KCAS.
    limited_by : str
        ``"wing stall"`` or ``"trim limit"``.
    stall_margin_deg : float
        The wing's stall margin at that trim, deg.
    flaps_deg : float
        The flap position, deg.
    trim : TrimResult
        The slowest trim.
    """

    calibrated_airspeed_kts: float
    limited_by: str
    stall_margin_deg: float
    flaps_deg: float
    trim: TrimResult


@dataclass(frozen=True)
class Climb:
    """The best rate of climb over airspeed at full power, and the trim that gives it.

    Parameters
    ----------
    rate_of_climb_fpm : float
        The best rate of climb, ft/min.
    calibrated_airspeed_kts : float
        The speed that gives it, KCAS.
    trim : TrimResult
        The trim there.
    """

    rate_of_climb_fpm: float
    calibrated_airspeed_kts: float
    trim: TrimResult


@dataclass(frozen=True)
class Cruise:
    """The fastest level trim at ``power_hp``: shaft power, its torque, and the trim.

    Parameters
    ----------
    true_airspeed_kts : float
        The speed, KTAS.
    power_hp : float
        The shaft power there, shp.
    torque_lbft : float
        The engine torque there, ft-lbf.
    power_fraction : float
        The cruise power over the ITT-limited power asked (1: full power).
    trim : TrimResult
        The level trim.
    """

    true_airspeed_kts: float
    power_hp: float
    torque_lbft: float
    power_fraction: float
    trim: TrimResult


@dataclass(frozen=True)
class Ceiling:
    """The altitude at which the best rate of climb is ``rate_of_climb_fpm``.

    Parameters
    ----------
    altitude_ft : float
        The ceiling, ft.
    rate_of_climb_fpm : float
        The best rate of climb there, ft/min.
    climb : Climb
        The best climb there.
    """

    altitude_ft: float
    rate_of_climb_fpm: float
    climb: Climb


def _prepare(model: C208B, flaps_norm: float = 0.0) -> None:
    """ISA, terrain below sea level, the POH's propeller speed and the flaps asked."""
    conditions = poh().conditions
    model.set(P.IC_TERRAIN_ELEVATION, TERRAIN_FT)
    model.set(P.DELTA_T, conditions.delta_t_isa_r)
    # The propeller lever's travel maps 1600..1900 rpm (engine/pt6a-114a.xml), so 1900 rpm is 1.
    rpm_min, rpm_range = model.get("powerplant/param/prop-rpm-min"), model.get("powerplant/param/prop-rpm-range")
    model.set(P.PROP_LEVER_CMD, (conditions.propeller_rpm - rpm_min) / rpm_range)
    model.set(P.FLAP_CMD, flaps_norm)


def _loading(
    model: C208B, weight_lbs: float | None, cg_fraction: float | None, stall: bool = False
) -> tuple[float, float]:
    """The loading asked (default the POH's), refused before any trim if the airplane cannot
    be loaded to it (:func:`pyicing.jsbsim.model.check_loading`)."""
    c = poh().conditions
    default_cg = c.stall_cg_fraction_mac if stall else c.performance_cg_fraction_mac
    weight = c.weight_lbs if weight_lbs is None else finite("weight_lbs", weight_lbs)
    cg = default_cg if cg_fraction is None else finite("cg_fraction", cg_fraction)
    check_loading(model.fdm, weight, cg)
    return weight, cg


def _altitude(altitude_ft: float) -> float:
    return finite("altitude_ft", altitude_ft, bounds=ALTITUDE_BOUNDS_FT)


def _power_fraction(power_fraction: float | None) -> float:
    """A cruise power as a fraction of the ITT-limited power (default the TOML's): above 0
    (no power flies no level flight) and at most 1 (full power: :func:`max_level_speed`)."""
    if power_fraction is None:
        return poh().conditions.cruise_power_fraction
    return finite("power_fraction", power_fraction, positive=True, bounds=(0.0, 1.0))


def _trim_at(
    model: C208B,
    altitude_ft: float,
    airspeed_kts: float,
    airspeed_type: str,
    weight_lbs: float,
    cg_fraction: float,
    **target: float,
) -> TrimResult:
    """A trim at the figure's loading and airspeed, with ``target`` (a power lever or a flight path)."""
    return trim(
        model,
        TrimRequest(
            altitude_ft=altitude_ft,
            airspeed_kts=airspeed_kts,
            airspeed_type=airspeed_type,
            weight_lbs=weight_lbs,
            cg_fraction=cg_fraction,
            **target,
        ),
    )


def _bisect_lowest(ok: Callable[[float], bool], lo: float, hi: float, tolerance: float) -> float:
    """The lowest x in [lo, hi] with ``ok(x)``, for a predicate false below it and true above."""
    if not ok(hi):
        raise TrimError(f"no trim even at {hi} kn: the search range is wrong", {"speed_kts": hi}, {})
    if ok(lo):
        return lo
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi


def stall_speed(
    model: C208B,
    *,
    flaps_norm: float,
    weight_lbs: float | None = None,
    cg_fraction: float | None = None,
    altitude_ft: float = SEA_LEVEL_FT,
) -> StallSpeed:
    """The stall speed at flight idle: the lowest calibrated airspeed at which the model
    trims wings level (flight path solved for, power lever 0) with its wing below the
    stall angle.

    Parameters
    ----------
    model
        The model to trim (its ice, if any, stays as set).
    flaps_norm
        Flap lever, 0 (up) .. 1 (full, 30 deg).
    weight_lbs, cg_fraction
        Loading; default the POH's weight and the forward CG the TOML states for stalls.
    altitude_ft
        Altitude; stall speeds are published in KCAS, which altitude changes only through
        compressibility (negligible here).

    Returns
    -------
    StallSpeed
        The speed (within :data:`STALL_TOLERANCE_KTS`), the trim there and whether the
        wing's stall angle or the elevator's stop limited it.
    """
    flaps_norm = finite("flaps_norm", flaps_norm, bounds=P.FLAP_CMD.bounds)
    altitude_ft = _altitude(altitude_ft)
    weight_lbs, cg_fraction = _loading(model, weight_lbs, cg_fraction, stall=True)
    _prepare(model, flaps_norm)

    def idle_trim(kcas: float) -> TrimResult | None:
        """The idle trim at ``kcas``, or None where there is none below the stall angle."""
        try:
            result = _trim_at(model, altitude_ft, kcas, "calibrated", weight_lbs, cg_fraction, throttle=0.0)
        except TrimError:
            return None
        return result if model.get(P.WING_STALL_MARGIN) >= 0.0 else None

    kcas = _bisect_lowest(lambda v: idle_trim(v) is not None, *STALL_SEARCH_KCAS, STALL_TOLERANCE_KTS)
    result = idle_trim(kcas)  # leaves the model at the slowest trim
    margin = model.get(P.WING_STALL_MARGIN)
    return StallSpeed(
        calibrated_airspeed_kts=result.calibrated_airspeed_kts,
        limited_by="wing stall" if margin < STALL_MARGIN_REACHED_DEG else "trim limit",
        stall_margin_deg=margin,
        flaps_deg=model.get("fcs/flap-pos-deg"),
        trim=result,
    )


def _climb_trim(model: C208B, altitude_ft: float, kcas: float, weight_lbs: float, cg_fraction: float) -> TrimResult:
    return _trim_at(model, altitude_ft, kcas, "calibrated", weight_lbs, cg_fraction, throttle=1.0)


def max_rate_of_climb(
    model: C208B,
    *,
    altitude_ft: float = SEA_LEVEL_FT,
    weight_lbs: float | None = None,
    cg_fraction: float | None = None,
    min_kcas: float | None = None,
) -> Climb:
    """The best rate of climb over calibrated airspeed at full power, flaps up.

    Parameters
    ----------
    model
        The model to trim.
    altitude_ft
        Altitude (ISA).
    weight_lbs, cg_fraction
        Loading; default the POH's weight and the TOML's performance CG.
    min_kcas
        The slowest speed searched; default :data:`STALL_MARGIN_FACTOR` times the flaps-up
        stall speed at idle at this loading (:func:`stall_speed`), so that no trim of the
        search is stalled (near the ceiling the best climb speed is close to the stall).

    Returns
    -------
    Climb
        The best rate (ft/min), its speed (within :data:`CLIMB_TOLERANCE_KTS`) and trim.
    """
    altitude_ft = _altitude(altitude_ft)
    weight_lbs, cg_fraction = _loading(model, weight_lbs, cg_fraction)
    if min_kcas is not None:
        min_kcas = finite("min_kcas", min_kcas, positive=True)
    else:
        stall = stall_speed(model, flaps_norm=0.0, weight_lbs=weight_lbs, cg_fraction=cg_fraction)
        min_kcas = STALL_MARGIN_FACTOR * stall.calibrated_airspeed_kts
    _prepare(model)

    def sink(kcas: float) -> float:
        return -_climb_trim(model, altitude_ft, kcas, weight_lbs, cg_fraction).rate_of_climb_fpm

    bounds = (max(min_kcas, CLIMB_SEARCH_KCAS[0]), CLIMB_SEARCH_KCAS[1])
    best = minimize_scalar(sink, bounds=bounds, method="bounded", options={"xatol": CLIMB_TOLERANCE_KTS})
    result = _climb_trim(model, altitude_ft, float(best.x), weight_lbs, cg_fraction)
    return Climb(result.rate_of_climb_fpm, result.calibrated_airspeed_kts, result)


def _level_trim(model: C208B, altitude_ft: float, ktas: float, weight_lbs: float, cg_fraction: float) -> TrimResult:
    return _trim_at(model, altitude_ft, ktas, "true", weight_lbs, cg_fraction, gamma_deg=0.0)


def _fastest_level(
    model: C208B, altitude_ft: float, weight_lbs: float, cg_fraction: float, power_fraction: float
) -> Cruise:
    """The fastest level trim at the cruise power ``power_fraction`` defines (1: full power)."""

    def full_power(ktas: float) -> TrimResult:
        return _trim_at(model, altitude_ft, ktas, "true", weight_lbs, cg_fraction, throttle=1.0)

    def full_power_climb(ktas: float) -> float:
        return full_power(ktas).rate_of_climb_fpm

    lo, hi = CRUISE_SEARCH_KTAS
    if full_power_climb(lo) <= 0.0:
        raise TrimError(
            f"no level flight at full power at {altitude_ft:.0f} ft: it does not climb even at {lo:.0f} KTAS",
            {"altitude_ft": altitude_ft, "airspeed_kts": lo},
            {},
        )
    v = brentq(full_power_climb, lo, hi, xtol=CRUISE_TOLERANCE_KTS)
    if power_fraction < 1.0:

        def excess(ktas: float) -> float:
            _level_trim(model, altitude_ft, ktas, weight_lbs, cg_fraction)
            return cruise_power_hp(model, power_fraction) - model.get(P.SHAFT_POWER)

        # The cruise power is never above full power, so its speed is at most the full-power
        # one; just below it the level trim's power lever is off its stop.
        upper = v - CRUISE_TOLERANCE_KTS
        if excess(upper) < 0.0:
            if excess(lo) < 0.0:
                raise TrimError(
                    f"no level flight at {power_fraction:g} of the ITT-limited power at {altitude_ft:.0f} ft: "
                    f"it needs more even at {lo:.0f} KTAS",
                    {"altitude_ft": altitude_ft, "airspeed_kts": lo, "power_fraction": power_fraction},
                    {},
                )
            v = brentq(excess, lo, upper, xtol=CRUISE_TOLERANCE_KTS)
    result = _level_trim(model, altitude_ft, v, weight_lbs, cg_fraction) if power_fraction < 1.0 else full_power(v)
    return Cruise(
        true_airspeed_kts=result.true_airspeed_kts,
        power_hp=model.get(P.SHAFT_POWER),
        torque_lbft=model.get("powerplant/torque-lbft"),
        power_fraction=power_fraction,
        trim=result,
    )


def cruise_power_hp(model: C208B, power_fraction: float | None = None) -> float:
    """Maximum cruise power at the model's current state (shp): the least of its maximum
    power (``powerplant/shaft-power-available-hp``: flat rating, torque limit, ITT limit)
    and ``power_fraction`` (default the TOML's ``cruise_power_fraction``) of its ITT-limited
    power (``powerplant/thermo-power-hp``). Both are read from JSBSim.

    Parameters
    ----------
    model : C208B
        The model, at the state the power is read at.
    power_fraction : float or None
        Cruise over ITT-limited power, above 0 and at most 1; None for the TOML's
        ``cruise_power_fraction``.

    Returns
    -------
    float
        The maximum cruise power, shp.
    """
    fraction = _power_fraction(power_fraction)
    return min(model.get(P.SHAFT_POWER_AVAILABLE), fraction * model.get("powerplant/thermo-power-hp"))


def max_cruise_speed(
    model: C208B,
    *,
    altitude_ft: float,
    power_fraction: float | None = None,
    weight_lbs: float | None = None,
    cg_fraction: float | None = None,
) -> Cruise:
    """The fastest level trim at maximum cruise power (:func:`cruise_power_hp`), flaps up,
    1900 rpm: the POH's maximum cruise speed.

    Parameters
    ----------
    model
        The model to trim.
    altitude_ft
        Altitude (ISA).
    power_fraction
        Cruise over ITT-limited (climb) power; default the TOML's ``cruise_power_fraction``.
    weight_lbs, cg_fraction
        Loading; default the POH's weight and the TOML's performance CG.

    Returns
    -------
    Cruise
        True airspeed (within :data:`CRUISE_TOLERANCE_KTS`), shaft power, torque and trim.
    """
    altitude_ft = _altitude(altitude_ft)
    fraction = _power_fraction(power_fraction)
    weight_lbs, cg_fraction = _loading(model, weight_lbs, cg_fraction)
    _prepare(model)
    return _fastest_level(model, altitude_ft, weight_lbs, cg_fraction, fraction)


def max_level_speed(
    model: C208B, *, altitude_ft: float, weight_lbs: float | None = None, cg_fraction: float | None = None
) -> Cruise:
    """The fastest level trim at full power (the model's maximum level speed, not the POH's
    maximum cruise: :func:`max_cruise_speed`).

    Parameters
    ----------
    model : C208B
        The model to trim.
    altitude_ft : float
        Altitude (ISA), ft.
    weight_lbs, cg_fraction : float or None
        Loading (lb, fraction of the MAC); default the POH's weight and the TOML's
        performance CG.

    Returns
    -------
    Cruise
        True airspeed (within :data:`CRUISE_TOLERANCE_KTS`), shaft power, torque and trim.
    """
    altitude_ft = _altitude(altitude_ft)
    weight_lbs, cg_fraction = _loading(model, weight_lbs, cg_fraction)
    _prepare(model)
    return _fastest_level(model, altitude_ft, weight_lbs, cg_fraction, 1.0)


def service_ceiling(
    model: C208B,
    *,
    rate_of_climb_fpm: float | None = None,
    weight_lbs: float | None = None,
    cg_fraction: float | None = None,
) -> Ceiling:
    """The altitude at which the best rate of climb (:func:`max_rate_of_climb`) is
    ``rate_of_climb_fpm`` (default the TOML's 100 ft/min).

    Parameters
    ----------
    model : C208B
        The model to trim.
    rate_of_climb_fpm : float or None
        The rate of climb that defines the ceiling, ft/min, 0 (the absolute ceiling) or
        more; None for the TOML's ``service_ceiling_rate_fpm``.
    weight_lbs, cg_fraction : float or None
        Loading (lb, fraction of the MAC); default the POH's weight and the TOML's
        performance CG.

    Returns
    -------
    Ceiling
        The altitude (within :data:`CEILING_TOLERANCE_FT`) and the best climb there.
    """
    # A ceiling is where the best climb is still this rate: 0 (the absolute ceiling) or more.
    if rate_of_climb_fpm is None:
        rate = poh().conditions.service_ceiling_rate_fpm
    else:
        rate = finite("rate_of_climb_fpm", rate_of_climb_fpm, bounds=(0.0, math.inf))
    weight_lbs, cg_fraction = _loading(model, weight_lbs, cg_fraction)
    stall = stall_speed(model, flaps_norm=0.0, weight_lbs=weight_lbs, cg_fraction=cg_fraction)
    loading = {"weight_lbs": weight_lbs, "cg_fraction": cg_fraction}
    loading["min_kcas"] = STALL_MARGIN_FACTOR * stall.calibrated_airspeed_kts

    def excess(altitude_ft: float) -> float:
        return max_rate_of_climb(model, altitude_ft=altitude_ft, **loading).rate_of_climb_fpm - rate

    low, high = CEILING_SEARCH_FT
    if excess(low) <= 0.0 or excess(high) >= 0.0:
        raise ValueError(
            f"the service ceiling ({rate:g} ft/min) is not between {low:.0f} and {high:.0f} ft for this "
            "loading and ice (the search's range, pyicing.performance.measure.CEILING_SEARCH_FT)"
        )
    altitude = brentq(excess, low, high, xtol=CEILING_TOLERANCE_FT)
    climb = max_rate_of_climb(model, altitude_ft=altitude, **loading)
    return Ceiling(altitude, climb.rate_of_climb_fpm, climb)


# --- the comparison -------------------------------------------------------------------------
@dataclass(frozen=True)
class Row:
    """One published figure beside the model's: ``difference`` is model minus published.

    Parameters
    ----------
    figure : PublishedFigure
        The published figure.
    model : float
        The model's value, in the figure's unit.
    detail : str
        How the model's value was reached (the trim's speed, power, CD...).
    """

    figure: PublishedFigure
    model: float
    detail: str

    @property
    def difference(self) -> float:
        return self.model - self.figure.value

    @property
    def difference_percent(self) -> float:
        return 100.0 * self.difference / self.figure.value


def measure_figure(key: str, model: C208B | None = None) -> Row:
    """The model's value of the published figure ``key`` (one of :data:`FIGURES`), on
    ``model`` (default a fresh :class:`~pyicing.jsbsim.model.C208B`).

    Parameters
    ----------
    key : str
        The figure's name, one of :data:`FIGURES` (another is a ValueError).
    model : C208B or None
        The model to measure on; None for a fresh one.

    Returns
    -------
    Row
        The published figure, the model's value and how it was reached.
    """
    figure = poh().figure(key)
    model = model or C208B()
    if key in ("stall_flaps_up", "stall_flaps_full"):
        s = stall_speed(model, flaps_norm=0.0 if key == "stall_flaps_up" else 1.0)
        return Row(
            figure,
            s.calibrated_airspeed_kts,
            f"limited by the {s.limited_by}, alpha {s.trim.alpha_deg:.2f} deg, CL {s.trim.CL:.3f}, "
            f"flaps {s.flaps_deg:.0f} deg",
        )
    if key == "max_rate_of_climb_sea_level":
        c = max_rate_of_climb(model)
        return Row(
            figure,
            c.rate_of_climb_fpm,
            f"at {c.calibrated_airspeed_kts:.1f} KCAS, {c.trim.shaft_power_hp:.0f} shp, CD {c.trim.CD:.4f}",
        )
    if key in ("max_cruise_10000_ft", "max_cruise_20000_ft"):
        altitude = 10_000.0 if key == "max_cruise_10000_ft" else 20_000.0
        c = max_cruise_speed(model, altitude_ft=altitude)
        full = max_level_speed(model, altitude_ft=altitude)
        return Row(
            figure,
            c.true_airspeed_kts,
            f"{c.power_hp:.0f} shp ({c.torque_lbft:.0f} ft-lbf), CD {c.trim.CD:.4f}; "
            f"full power ({full.power_hp:.0f} shp): {full.true_airspeed_kts:.1f} KTAS",
        )
    if key == "service_ceiling":
        c = service_ceiling(model)
        return Row(figure, c.altitude_ft, f"best climb at {c.climb.calibrated_airspeed_kts:.1f} KCAS")
    raise ValueError(f"no published figure {key!r}; known: {', '.join(FIGURES)}")


def measure(model: C208B | None = None) -> tuple[Row, ...]:
    """Every published figure beside the model's (:data:`FIGURES`, about 2 s).

    Parameters
    ----------
    model : C208B or None
        The model to measure on (each figure in turn); None for a fresh one.

    Returns
    -------
    tuple of Row
        One per figure, in the order of :data:`FIGURES`.
    """
    model = model or C208B()
    return tuple(measure_figure(key, model) for key in FIGURES)
