"""The paper's flight conditions as trim requests (:class:`pyicing.flight.trim.TrimRequest`),
built from the paper's data (``pyicing/data/paper_reference.toml``, the one home of its
numbers) and the choices below.

Choices where the paper is silent or inconsistent (docs/results.md, "Choices"):

* FC1 and Table 2 use true airspeed (Table 2's qbar agrees with the Appendix airspeed
  taken as true); Table 2's theta_1 cannot be level flight at its alpha_1, and the
  Appendix's gravity terms fit level flight, so FC1 is trimmed level.
* FC2's weight and CG are not stated: FC1's, which its derivatives fit.
* Table 3's airspeed is calibrated: the 208B's climb speeds are indicated, and only
  the calibrated reading gives the CL of about 0.7 that Fig. 5 plots.
* The paper's "maximum power" climb gives its published initial rate of climb at Table 3;
  with the public engine data our airplane climbs faster at full power, so the paper's
  cases use the power lever that gives that rate ("paper climb power"), and both are
  reported.
"""

from __future__ import annotations

from types import MappingProxyType

from ..flight.trim import TrimRequest
from .numbers import AppendixModel, paper

_PAPER = paper()
PAPER_CLIMB_RATE_FPM = _PAPER.table3.rate_of_climb_fpm  # Section VI, case 1 clean initial rate of climb
TABLE3_AIRSPEED_TYPE = "calibrated"  # the choice above


def _appendix(ref: AppendixModel) -> TrimRequest:
    return TrimRequest(
        altitude_ft=ref.altitude_ft,
        airspeed_kts=ref.airspeed_true_kts,
        airspeed_type="true",
        weight_lbs=ref.weight_lbs,
        cg_fraction=ref.cg_fraction_mac,
        gamma_deg=0.0,
    )


def _table3(**target: float) -> TrimRequest:
    ref = _PAPER.table3
    return TrimRequest(
        altitude_ft=ref.altitude_ft,
        airspeed_kts=ref.airspeed_kts,
        airspeed_type=TABLE3_AIRSPEED_TYPE,
        weight_lbs=ref.weight_lbs,
        cg_fraction=ref.cg_fraction_mac,
        **target,
    )


_CONDITIONS = {
    "FC1": _appendix(_PAPER.fc1),
    "FC2": _appendix(_PAPER.fc2),
    "table3-max-power": _table3(throttle=1.0),
    "table3": _table3(rate_of_climb_fpm=PAPER_CLIMB_RATE_FPM),
}
_CONDITIONS["table2"] = _CONDITIONS["FC1"]

# Paper's printed trim values for each condition (deg), for side-by-side display.
_FC1_TRIM = {"alpha_deg": _PAPER.fc1.alpha_deg, "theta_deg": _PAPER.fc1.theta_deg}
_TABLE3_TRIM = {
    "alpha_deg": _PAPER.table3.alpha_deg,
    "theta_deg": _PAPER.table3.theta_deg,
    "rate_of_climb_fpm": PAPER_CLIMB_RATE_FPM,
}
PAPER_TRIM = MappingProxyType(
    {"FC1": _FC1_TRIM, "table2": _FC1_TRIM, "table3": _TABLE3_TRIM, "table3-max-power": _TABLE3_TRIM}
)

NAMES = tuple(_CONDITIONS)


def condition(name: str) -> TrimRequest:
    """The trim request of one of the paper's flight conditions, by name.

    ``"FC1"`` and ``"FC2"`` are the Appendix's conditions, trimmed level at true
    airspeed (``"table2"`` is FC1); ``"table3"`` is Table 3's climb at calibrated
    airspeed and the paper's initial rate of climb (:data:`PAPER_CLIMB_RATE_FPM`, the
    power lever solved for), ``"table3-max-power"`` the same climb at full power
    (the flight-path angle solved for). The module's docstring gives the choices made
    where the paper is silent.

    Parameters
    ----------
    name : str
        One of :data:`NAMES`: ``"FC1"``, ``"FC2"``, ``"table3-max-power"``,
        ``"table3"``, ``"table2"``.

    Returns
    -------
    TrimRequest
        The request (a frozen value, shared), for :func:`pyicing.flight.trim.trim`.

    Raises
    ------
    ValueError
        An unknown name (the message lists the known ones).
    """
    try:
        return _CONDITIONS[name]
    except KeyError:
        raise ValueError(f"unknown condition {name!r}; known: {', '.join(NAMES)}") from None
