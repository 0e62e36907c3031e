"""What an estimate means for the pilot: the predicted iced wing and tail stall angles and
the 1 g stall speed at the current weight, each with the estimate's interval.

Every number is the model's: the severities are set on a JSBSim model and the XML's own
stall angles are read back (``aero/wf/alpha-stall-rad``, the wing's stall angle of attack,
and ``aero/ht/alpha-stall-rad``, the tail's stall angle of its own angle of attack, both
``clean - severity * icing/<surface>/delta-alpha-stall-deg``: docs/icing.md, "Iced stall");
the stall speed is :func:`pyicing.performance.measure.stall_speed` (the slowest wings-level trim at
flight idle with the wing below its stall angle) at the loading and altitude flown.
Python computes no aerodynamics.

The interval of each prediction is the prediction at the ends of the estimate's 95 %
interval (:class:`~pyicing.identify.result.SurfaceEstimate`: severity +/- 1.96 sigma within
[0, 1]): the stall angles fall as the ice grows, so the angle's low end is at the
severity's high end; the stall speed is taken at both corners (both surfaces at their low
ends, both at their high ends) and at the estimate, its interval the smallest and largest
of the three.

**Published as properties** a display could show (:meth:`StallPrediction.properties`,
:data:`PROPERTIES`): ``identify/wing-severity-est`` with ``-lo`` and ``-hi``, the same for
the tail, ``identify/wing-alpha-stall-est-deg`` (``-lo-deg``, ``-hi-deg``), the tail's,
``identify/stall-speed-est-kcas`` (``-lo-kcas``, ``-hi-kcas``) and
``identify/wing-identifiable``, ``identify/tail-identifiable`` (1 or 0: the surface's sigma
flag, :attr:`~pyicing.identify.result.SurfaceEstimate.identifiable`; a display shows no
number for a 0). :func:`publish` writes them through the model's one write check, which
needs them declared by the model (docs/identify.md, "Stall predictions").
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from ..core.errors import UnknownPropertyError
from ..flight.icing import Icing
from ..flight.trim import TrimRequest
from ..jsbsim.model import C208B
from ..performance.measure import stall_speed
from .result import IdentificationResult, flown_condition

WING_ALPHA_STALL = "aero/wf/alpha-stall-rad"  # the XML's iced wing stall angle of attack (a function)
TAIL_ALPHA_STALL = "aero/ht/alpha-stall-rad"  # the XML's iced tail stall angle of its own angle of attack

# The display's properties: name -> (StallPrediction field, bound), unit in the name.
PROPERTIES: dict[str, tuple[str, str]] = {}
for _field, _stem, _unit in (
    ("wing_severity", "identify/wing-severity", ""),
    ("tail_severity", "identify/tail-severity", ""),
    ("wing_alpha_stall_deg", "identify/wing-alpha-stall", "-deg"),
    ("tail_alpha_stall_deg", "identify/tail-alpha-stall", "-deg"),
    ("stall_speed_kcas", "identify/stall-speed", "-kcas"),
):
    for _bound in ("est", "lo", "hi"):
        PROPERTIES[f"{_stem}-{_bound}{_unit}"] = (_field, _bound)
PROPERTIES["identify/wing-identifiable"] = ("wing_identifiable", "")
PROPERTIES["identify/tail-identifiable"] = ("tail_identifiable", "")


@dataclass(frozen=True)
class Interval:
    """A prediction and its interval (``lo`` <= ``est`` <= ``hi``), in its field's unit.

    Parameters
    ----------
    est : float
        The prediction at the estimate.
    lo, hi : float
        The interval's low and high ends.
    """

    est: float
    lo: float
    hi: float


@dataclass(frozen=True)
class StallPrediction:
    """The stall predictions from an identification (module docstring).

    Parameters
    ----------
    wing_severity, tail_severity : Interval
        The estimate and its 95 % interval.
    wing_alpha_stall_deg : Interval
        The iced wing's stall angle of attack, deg.
    tail_alpha_stall_deg : Interval
        The iced tail's stall angle of its own angle of attack, deg (either sign).
    stall_speed_kcas : Interval or None
        The 1 g stall speed at flight idle, flaps as given, KCAS (None: not computed).
    wing_identifiable, tail_identifiable : bool
        The result's flag (:attr:`~pyicing.identify.result.SurfaceEstimate.identifiable`, the
        one rule of :func:`~pyicing.identify.result.identifiable`).
    weight_lbs : float
        The gross weight the stall speed is for, lb.
    cg_fraction : float
        The CG it is for, fraction of the mean aerodynamic chord.
    altitude_ft : float
        The altitude it is for, ft.
    flaps_norm : float
        The flap lever it is for, 0 (up) .. 1.
    """

    wing_severity: Interval
    tail_severity: Interval
    wing_alpha_stall_deg: Interval
    tail_alpha_stall_deg: Interval
    stall_speed_kcas: Interval | None
    wing_identifiable: bool
    tail_identifiable: bool
    weight_lbs: float
    cg_fraction: float
    altitude_ft: float
    flaps_norm: float

    def properties(self) -> dict[str, float]:
        """The display's properties (:data:`PROPERTIES`) and their values (the stall speed's
        left out when it was not computed).

        Returns
        -------
        dict of str to float
            Each property's name and value (the identifiable flags as 1.0 or 0.0).
        """
        out = {}
        for name, (field, bound) in PROPERTIES.items():
            value = getattr(self, field)
            if value is None:
                continue
            out[name] = float(value) if not bound else float(getattr(value, bound))
        return out

    def as_dict(self) -> dict:
        """The predictions as a plain dict.

        Returns
        -------
        dict
            Each field's name and value, an :class:`Interval` as a dict of ``est``, ``lo``, ``hi``.
        """
        return asdict(self)


def stall_angles_deg(wing_severity: float, tail_severity: float) -> tuple[float, float]:
    """The XML's iced wing and tail stall angles, deg, at these severities (read back from
    JSBSim after one evaluation of the model with that ice).

    Parameters
    ----------
    wing_severity, tail_severity : float
        The wing's and the tail's severity, 0 .. 1.

    Returns
    -------
    wing_deg : float
        The wing's stall angle of attack, deg.
    tail_deg : float
        The tail's stall angle of its own angle of attack, deg.
    """
    model = C208B()
    Icing(wing=wing_severity, tail=tail_severity).apply(model)
    model.evaluate()
    return math.degrees(model.get(WING_ALPHA_STALL)), math.degrees(model.get(TAIL_ALPHA_STALL))


def predict_stall(
    result: IdentificationResult,
    *,
    condition: TrimRequest | None = None,
    flaps_norm: float = 0.0,
    with_stall_speed: bool = True,
) -> StallPrediction:
    """The stall predictions from ``result`` (any estimator's).

    Parameters
    ----------
    result : IdentificationResult
        The estimate and its intervals.
    condition : TrimRequest, optional
        The loading (weight, CG) and altitude flown; default the one the result's
        provenance records.
    flaps_norm : float
        Flap lever for the stall speed, 0 (up, default) .. 1.
    with_stall_speed : bool
        False: the stall angles only (the stall speed takes about 0.5 s of trims per point).

    Returns
    -------
    StallPrediction
    """
    if not isinstance(result, IdentificationResult):
        raise ValueError(f"result must be an IdentificationResult, got {result!r}")
    request = flown_condition(condition, result.provenance.get("parameters") or {}, "loading")
    if isinstance(flaps_norm, bool) or not isinstance(flaps_norm, int | float) or not 0.0 <= flaps_norm <= 1.0:
        raise ValueError(f"flaps_norm must lie in [0, 1], got {flaps_norm!r}")
    w, t = result.wing, result.tail
    severities = {"est": (w.severity, t.severity), "lo": (w.ci_low, t.ci_low), "hi": (w.ci_high, t.ci_high)}
    angles = {bound: stall_angles_deg(*pair) for bound, pair in severities.items()}
    speed = None
    if with_stall_speed:
        speeds = {}
        for pair in severities.values():
            if pair not in speeds:
                model = C208B()
                Icing(wing=pair[0], tail=pair[1]).apply(model)
                speeds[pair] = stall_speed(
                    model,
                    flaps_norm=float(flaps_norm),
                    weight_lbs=request.weight_lbs,
                    cg_fraction=request.cg_fraction,
                    altitude_ft=request.altitude_ft,
                ).calibrated_airspeed_kts
        values = list(speeds.values())
        speed = Interval(speeds[severities["est"]], min(values), max(values))
    return StallPrediction(
        wing_severity=Interval(w.severity, w.ci_low, w.ci_high),
        tail_severity=Interval(t.severity, t.ci_low, t.ci_high),
        # The stall angle falls with the ice: its low end at the severity's high end.
        wing_alpha_stall_deg=Interval(angles["est"][0], angles["hi"][0], angles["lo"][0]),
        tail_alpha_stall_deg=Interval(angles["est"][1], angles["hi"][1], angles["lo"][1]),
        stall_speed_kcas=speed,
        # The result's own flags (result.identifiable, the one rule): the display agrees with
        # the estimator by construction.
        wing_identifiable=w.identifiable,
        tail_identifiable=t.identifiable,
        weight_lbs=request.weight_lbs,
        cg_fraction=request.cg_fraction,
        altitude_ft=request.altitude_ft,
        flaps_norm=float(flaps_norm),
    )


def publish(model: C208B, prediction: StallPrediction) -> None:
    """Write ``prediction``'s display properties into ``model``, each through its one write
    check; none is written unless the model declares them all (UnknownPropertyError).

    Parameters
    ----------
    model : pyicing.jsbsim.model.C208B
        The model to write into; it must declare every property of :data:`PROPERTIES`.
    prediction : StallPrediction
        The predictions written (:meth:`StallPrediction.properties`).

    Raises
    ------
    UnknownPropertyError
        The model does not declare some of the properties; nothing is written.
    """
    values = prediction.properties()
    missing = [name for name in values if not model.has(name)]
    if missing:
        raise UnknownPropertyError(
            f"the model does not declare the identification's display properties {missing}: they need a "
            "<property> each in a system file of the model and a catalog entry (docs/identify.md, "
            "'Stall predictions'); nothing written"
        )
    checked = {name: model.check_write(name, value) for name, value in values.items()}
    for name, value in checked.items():
        model.set(name, value)
