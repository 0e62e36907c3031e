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
    """The Table 3 climb's trim request at ``airspeed_kcas``."""
    return conditions.condition("table3").with_(airspeed_kts=airspeed_kcas)


def table3_airspeed_kcas() -> float:
    return conditions.condition("table3").airspeed_kts


def trimmed(icing: Icing, airspeed_kcas: float, throttle: float, root: Path | None) -> tuple[C208B, TrimResult]:
    """A fresh model with ``icing``, trimmed in the Table 3 climb at ``throttle``."""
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
    """Trim iced at ``throttle`` and fly the climb with the climb pilot: the trim, the time
    histories the metrics need, and the envelope monitor."""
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
    """:func:`clean_reference` per airspeed; a failing trim maps to its message."""
    out: dict = {}
    for v in sorted(set(airspeeds)):
        try:
            out[v] = clean_reference(v, duration_sec, None if root is None else str(root))
        except (TrimError, ValueError) as exc:
            out[v] = str(exc)[:500]
    return out


def new_row(columns: Sequence[str], **fields) -> dict:
    """A result row: NaN everywhere but the given fields, status ok until told otherwise."""
    out: dict = dict.fromkeys(columns, float("nan"))
    out.update(status="ok", message="", **fields)
    return out
