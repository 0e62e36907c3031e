"""The C208B's glide at flight idle, the propeller feathered or windmilling.

From a level trim at 10,000 ft at the model's best glide speed (:func:`best_glide_kcas`),
:func:`glide` moves the power lever to idle and feathers the propeller (or not, for the
windmilling comparison), the climb pilot holding that calibrated airspeed; flown by
:func:`pyicing.performance.engine_flights.fly` (docs/powerplant-validation.md, "Step
responses, glide and reverse (figures)").
"""

from __future__ import annotations

import math

import pandas as pd
from scipy.optimize import minimize_scalar

from ..flight.trim import trim
from ..jsbsim import properties as P
from ..jsbsim.model import C208B
from .engine_flights import TABLE3, fly, hold_airspeed

GLIDE_ALTITUDE_FT = 10000.0
GLIDE_SEARCH_KCAS = (85.0, 130.0)  # above the 10,000 ft idle stall (trims fail at 75-80 KCAS)


def _glide_trim(model: C208B, kcas: float, altitude_ft: float):
    return trim(model, TABLE3.with_(altitude_ft=altitude_ft, airspeed_kts=kcas).with_target(throttle=0.0))


def best_glide_kcas(altitude_ft: float = GLIDE_ALTITUDE_FT) -> tuple[float, float]:
    """The model's own best glide speed: the calibrated airspeed of the shallowest steady
    glide at flight idle with the propeller feathered (Table 3 loading), found on JSBSim
    trims (:func:`pyicing.flight.trim.trim` at power lever 0, flight path solved for).

    Parameters
    ----------
    altitude_ft : float
        Altitude of the trims, ft.

    Returns
    -------
    tuple of float
        The speed (KCAS, to 0.1 kn) and the steady glide ratio there, 1 / tan(-gamma).
    """
    model = C208B()
    model.set(P.FEATHER_CMD, 1)

    def gamma(kcas: float) -> float:
        return -_glide_trim(model, float(kcas), altitude_ft).gamma_deg

    best = minimize_scalar(gamma, bounds=GLIDE_SEARCH_KCAS, method="bounded", options={"xatol": 0.05})
    return float(best.x), 1.0 / math.tan(math.radians(float(best.fun)))


def glide(
    kcas: float,
    feather: bool = True,
    altitude_ft: float = GLIDE_ALTITUDE_FT,
    lead_s: float = 2.0,
    duration_s: float = 180.0,
) -> pd.DataFrame:
    """From a level trim at ``altitude_ft`` and ``kcas``: power lever to flight idle and, if
    ``feather``, the propeller feathered, the climb pilot holding ``kcas``.

    Parameters
    ----------
    kcas : float
        The glide speed held (and the level trim's speed).
    feather : bool
        Feather the propeller (else it windmills at flight idle, 1900 rpm governed).
    altitude_ft, lead_s, duration_s : float
        The trim altitude; seconds flown before and after the levers move.

    Returns
    -------
    pandas.DataFrame
        :func:`~pyicing.performance.engine_flights.fly`'s columns; ``attrs`` hold the condition
        and the steady glide ratio of the trim at ``kcas``, idle, feathered or not
        (:func:`trimmed_glide_ratio`).
    """
    model = C208B()
    trim(model, TABLE3.with_(altitude_ft=altitude_ft, airspeed_kts=kcas).with_target(gamma_deg=0.0))
    hold_airspeed(model, kcas)

    def move(m: C208B) -> None:
        m.set(P.THROTTLE_CMD, 0.0)
        m.set(P.FEATHER_CMD, 1 if feather else 0)

    frame = fly(model, lead_s, duration_s, move)
    frame.attrs.update(
        altitude_ft=altitude_ft,
        kcas=kcas,
        feather=feather,
        trimmed_glide_ratio=trimmed_glide_ratio(kcas, feather, altitude_ft),
    )
    return frame


def trimmed_glide_ratio(kcas: float, feather: bool, altitude_ft: float = GLIDE_ALTITUDE_FT) -> float:
    """The steady glide ratio of the JSBSim trim at flight idle.

    Parameters
    ----------
    kcas : float
        Calibrated airspeed (kn).
    feather : bool
        Propeller feathered or windmilling.
    altitude_ft : float
        Altitude of the trim.

    Returns
    -------
    float
        1 / tan(-gamma) of the trimmed flight-path angle gamma.
    """
    model = C208B()
    model.set(P.FEATHER_CMD, 1 if feather else 0)
    return 1.0 / math.tan(-math.radians(_glide_trim(model, kcas, altitude_ft).gamma_deg))


def glide_ratio(frame: pd.DataFrame, from_s: float = 60.0) -> float:
    """Distance flown over height lost, from ``from_s`` to the end of a glide.

    The distance is JSBSim's distance from the start over the ground
    (``position/distance-from-start-mag-mt``); there is no wind, so it is also the ratio
    through the air.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`glide`.
    from_s : float
        Start of the measurement (s after the levers moved), once the pilot holds the speed.

    Returns
    -------
    float
        The glide ratio.
    """
    part = frame[frame["time_sec"] >= from_s]
    distance = float(part["distance_ft"].iloc[-1] - part["distance_ft"].iloc[0])
    height = float(part["altitude_ft"].iloc[0] - part["altitude_ft"].iloc[-1])
    return distance / height


def glide_numbers(frame: pd.DataFrame, from_s: float = 60.0) -> dict[str, float]:
    """The numbers read off a glide.

    Parameters
    ----------
    frame : pandas.DataFrame
        A :func:`glide`.
    from_s : float
        Start of the steady part (s after the levers moved).

    Returns
    -------
    dict
        :func:`glide_ratio`, the trim's ratio, the mean and spread of the airspeed, the
        mean rate of descent, thrust and rpm from ``from_s`` on, and the height lost over
        the whole glide.
    """
    part = frame[frame["time_sec"] >= from_s]
    return {
        "glide_ratio": glide_ratio(frame, from_s),
        "trimmed_glide_ratio": float(frame.attrs.get("trimmed_glide_ratio", math.nan)),
        "kcas_mean": float(part["kcas"].mean()),
        "kcas_spread_kt": float(part["kcas"].max() - part["kcas"].min()),
        "descent_fpm": float(-part["climb_rate_fpm"].mean()),
        "thrust_lbs": float(part["thrust_lbs"].mean()),
        "rpm": float(part["rpm"].mean()),
        "altitude_lost_ft": float(frame["altitude_ft"].iloc[0] - frame["altitude_ft"].iloc[-1]),
    }
