"""Flying one study point: a fresh trimmed model, its time histories and its envelope status."""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

from ..core.errors import TrimError
from ..flight.icing import Icing
from ..flight.trim import TrimRequest, TrimResult, trim
from ..jsbsim import properties as P
from ..jsbsim.envelope import SAMPLE_EVERY_STEPS, EnvelopeMonitor
from ..jsbsim.model import C208B
from ..jsbsim.recording import Recorder, fly_steps
from ..paper import conditions

SAMPLE_EVERY = SAMPLE_EVERY_STEPS  # recorded and checked at 10 Hz (pyicing.jsbsim.envelope)


def request(airspeed_kcas: float) -> TrimRequest:
    """The Table 3 climb's trim request at ``airspeed_kcas``.

    Parameters
    ----------
    airspeed_kcas : float
        Calibrated airspeed, kn.

    Returns
    -------
    TrimRequest
        The paper's Table 3 condition (``conditions.condition("table3")``) at that airspeed.
    """
    return conditions.condition("table3").with_(airspeed_kts=airspeed_kcas)


def table3_airspeed_kcas() -> float:
    """The Table 3 climb's calibrated airspeed.

    Returns
    -------
    float
        Kn, as :mod:`pyicing.paper.conditions` holds it.
    """
    return conditions.condition("table3").airspeed_kts


def trimmed(icing: Icing, airspeed_kcas: float, throttle: float, root: Path | None) -> tuple[C208B, TrimResult]:
    """A fresh model with ``icing``, trimmed in the Table 3 climb at ``throttle``.

    The fuel burn is off: the paper's climb cases hold the weight, and so do their studies.

    Parameters
    ----------
    icing : Icing
        The ice, set before the trim.
    airspeed_kcas : float
        Calibrated airspeed, kn.
    throttle : float
        The power lever held (0 .. 1); the trim finds the flight-path angle.
    root : Path or None
        The JSBSim root (None: pyicing's own).

    Returns
    -------
    model : C208B
        The model at its trim.
    trim : TrimResult
        The trim.
    """
    model = C208B(root=root)
    icing.apply(model)
    model.set(P.FUEL_BURN_ENABLED, 0)  # the paper's climb cases hold the weight, and so do their studies
    return model, trim(model, request(airspeed_kcas).with_target(throttle=throttle))


def record(model: C208B, props: Sequence, duration_sec: float, every: int = SAMPLE_EVERY):
    """Fly ``duration_sec``, sampling ``props`` and checking the envelope every ``every``
    steps and at the end, through the one flight loop
    (:func:`pyicing.jsbsim.recording.fly_steps`).

    Parameters
    ----------
    model : C208B
        A model at its trim.
    props : sequence of str or Prop
        The properties sampled, each a property of the model.
    duration_sec : float
        Seconds flown (rounded to whole JSBSim steps).
    every : int, optional
        Steps between two samples (default :data:`SAMPLE_EVERY`, 10 Hz).

    Returns
    -------
    samples : numpy.ndarray
        One row per sample, one column per property of ``props``.
    monitor : EnvelopeMonitor
        The envelope, updated at every sample.
    """
    for prop in props:
        model.get(prop)  # checked names (an unknown one is refused before the flight)
    monitor = EnvelopeMonitor(model.fdm)
    columns = {"in_envelope": lambda _fdm: monitor.update(), **{f"column {i}": prop for i, prop in enumerate(props)}}
    samples = Recorder(columns, every=every)
    fly_steps(model.fdm, [samples], steps=round(duration_sec / model.fdm.get_delta_t()))
    return samples.array()[:, 1:], monitor


def fly_climb(icing: Icing, airspeed_kcas: float, throttle: float, duration_sec: float, root: Path | None):
    """Trim iced at ``throttle`` and fly the climb with the climb pilot holding the airspeed.

    Parameters
    ----------
    icing : Icing
        The ice, from the start (no ramp unless ``icing`` has one).
    airspeed_kcas : float
        Calibrated airspeed trimmed and held, kn.
    throttle : float
        The power lever (0 .. 1).
    duration_sec : float
        Seconds flown.
    root : Path or None
        The JSBSim root (None: pyicing's own).

    Returns
    -------
    trim : TrimResult
        The iced trim flown from.
    data : dict of str to numpy.ndarray
        ``time``, ``altitude_ft``, ``roc_fps``, ``alpha_deg``, ``wing_margin`` and
        ``tail_margin`` (deg), sampled at 10 Hz and at the end.
    monitor : EnvelopeMonitor
        The envelope through the flight.
    """
    model, t = trimmed(icing, airspeed_kcas, throttle, root)
    model.set(P.CLIMB_PILOT_ENGAGE, 1.0)
    model.set(P.CLIMB_PILOT_TARGET, airspeed_kcas)
    names = ("time", "altitude_ft", "roc_fps", "alpha_deg", "wing_margin", "tail_margin")
    props = (P.SIM_TIME, P.ALTITUDE, P.CLIMB_RATE, P.ALPHA_DEG, P.WING_STALL_MARGIN, P.TAIL_STALL_MARGIN)
    arr, monitor = record(model, props, duration_sec)
    return t, {n: arr[:, i] for i, n in enumerate(names)}, monitor


@lru_cache(maxsize=8)
def clean_reference(airspeed_kcas: float, duration_sec: float, root: str | None) -> tuple[TrimResult, float]:
    """The clean trim at the paper-climb rate and the clean climb's final altitude
    (``duration_sec`` 0: the trim alone). Deterministic, cached per process."""
    path = Path(root) if root is not None else None
    clean_trim = trim(C208B(root=path), request(airspeed_kcas))
    if duration_sec == 0.0:
        return clean_trim, float("nan")
    data = fly_climb(Icing(), airspeed_kcas, clean_trim.throttle_norm, duration_sec, path)[1]
    return clean_trim, float(data["altitude_ft"][-1])


def references(airspeeds: Sequence[float], duration_sec: float, root: Path | None) -> dict:
    """:func:`clean_reference` per airspeed; a failing trim maps to its message.

    Parameters
    ----------
    airspeeds : sequence of float
        Calibrated airspeeds, kn (each once).
    duration_sec : float
        Seconds of the clean climb (0: the trim alone).
    root : Path or None
        The JSBSim root (None: pyicing's own).

    Returns
    -------
    dict
        Airspeed to (clean trim, final altitude ft), or to the error's message (at most
        500 characters) where the clean trim fails.
    """
    out: dict = {}
    for v in sorted(set(airspeeds)):
        try:
            out[v] = clean_reference(v, duration_sec, None if root is None else str(root))
        except (TrimError, ValueError) as exc:
            out[v] = str(exc)[:500]
    return out


def new_row(columns: Sequence[str], **fields) -> dict:
    """A result row: NaN everywhere but the given fields, status ok until told otherwise.

    Parameters
    ----------
    columns : sequence of str
        The row's columns.
    **fields
        Values set (they may add columns).

    Returns
    -------
    dict
        The row, with ``status`` "ok" and an empty ``message``.
    """
    out: dict = dict.fromkeys(columns, float("nan"))
    out.update(status="ok", message="", **fields)
    return out
