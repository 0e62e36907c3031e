"""One risk run on a resident model: reset, ice, turbulence, loading, trim, the human pilot
flying the phase, and the five envelopes evaluated (docs/risk.md, "One run and its cost").

:class:`RiskFlight` loads the C208B once (a campaign's worker keeps it) and
:meth:`RiskFlight.run` flies one sample of a phase (:mod:`pyicing.risk.phases`): the initial
condition loaded to a fresh model's (:data:`CANONICAL_IC`), JSBSim's ``ResetToInitialConditions``
(every model re-initialized, the simulation time 0), the ice through :class:`pyicing.flight.icing.Icing`
(per surface; the asymmetry through the wing halves), JSBSim's own Milspec turbulence, the
weight and CG through the trim's request, the trim (:func:`pyicing.flight.trim.trim`), then
the flight through the package's one flight loop (:func:`pyicing.jsbsim.recording.fly_steps`),
JSBSim at :data:`SIM_RATE_HZ` (60 Hz; docs/risk.md, "The simulation's rate") and three of its
frames to each sample of the 20 Hz pilot of :mod:`pyicing.risk.pilot`, which writes the
elevator and aileron commands (and flies the hold's bank command), and
the metric of :mod:`pyicing.risk.envelopes` on the recorded histories. Python computes no
force. The same sample gives the same row, bit for bit, in one RiskFlight or a fresh one
(the cost parts ``*_sec`` of wall and CPU time aside).
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from ..core.checks import finite, whole
from ..core.errors import TrimError
from ..flight.trim import trim
from ..jsbsim import properties as P
from ..jsbsim.envelope import LIMITS as MODEL_LIMITS
from ..jsbsim.envelope import SAMPLE_NODES, status_of
from ..jsbsim.model import C208B
from ..jsbsim.recording import Recorder, fly_steps
from . import phases
from .envelopes import ENVELOPES, SIGNALS, evaluate
from .phases import (
    APPROACH_FLAP_CMD_NORM,
    KEYS,
    PHASES,
    Phase,
    check_sample,
    icing_of,
    phase,
    turbulence_properties,
)
from .pilot import CrossoverPilot, PilotParameters

__all__ = [
    "COST_KEYS",
    "CPU_KEY",
    "KEYS",
    "PHASES",
    "STATUSES",
    "Phase",
    "RiskFlight",
    "check_sample",
    "icing_of",
    "phase",
]
__all__ += ["MONITOR_RATE_HZ", "SIM_RATE_HZ", "turbulence_properties"]

COST_KEYS = ("reset_sec", "trim_sec", "flight_sec", "metric_sec")  # wall time of the run's parts
CPU_KEY = "cpu_sec"  # the process's CPU time over the whole run (what a loaded machine changes least)
STATUSES = ("ok", "no_trim", "crashed", "diverged")
# The risk flight's simulation rate (docs/risk.md, "The simulation's rate"): 60 Hz, half of
# JSBSim's default 120 Hz, validated against 120 Hz on the campaign's own samples (calm air
# run by run, turbulence by the probabilities). The model is loaded at this rate (C208B's
# dt_s: each flight-control component takes its channel's step when it is read).
SIM_RATE_HZ = 60
# The envelopes' signals are sampled at the pilot's rate (PilotParameters.rate_hz, 20 Hz:
# 44 samples over the short period's 2.2 s), once before each of the pilot's samples; the
# model's own envelope monitor (pyicing.jsbsim.envelope) at 5 Hz: the rate the model
# publishes its stall margins at when it runs at 60 Hz (execrate 12, systems/c208b-outputs.xml).
MONITOR_RATE_HZ = 5
# The initial condition every run starts from, loaded before JSBSim's reset: exactly a freshly
# loaded model's (at the origin, level, no velocity). JSBSim's initial-condition setters
# work from the current initial condition (a speed keeps the current velocity's direction,
# the wind is the difference of two velocities), so a trim begun from the previous run's
# would differ from a fresh model's in the last bits (measured: 1e-12 of alpha), and a run
# would depend on the runs before it. A version-2 reset file sets the position, the
# orientation and the velocity outright (JSBSim's FGInitialCondition::Load_v2); this is it.
CANONICAL_IC = Path(__file__).resolve().parent.parent / "data" / "risk_canonical_ic.xml"


# What the run records for the envelopes: caption -> property (radians converted after).
_RECORDED = {
    "time_sec": P.SIM_TIME.name,
    "alpha_deg": "aero/alpha-deg",
    "wing_alpha_stall_rad": "aero/wf/alpha-stall-rad",
    "tail_alpha_rad": "aero/ht/alpha-total-rad",
    "tail_alpha_stall_rad": "aero/ht/alpha-stall-rad",
    "beta_deg": "aero/beta-deg",
    "phi_deg": "attitude/phi-deg",
    "theta_deg": "attitude/theta-deg",
    "calibrated_airspeed_kts": "velocities/vc-kts",
    "nz_g": "accelerations/Nz",
    "elevator_cmd_norm": P.ELEVATOR_CMD.name,
    "aileron_cmd_norm": P.AILERON_CMD.name,
    "height_agl_ft": "position/h-agl-ft",
}
_COLUMN = {caption: k for k, caption in enumerate(_RECORDED)}  # caption -> its column in a recorded row
# The model envelope's samples (pyicing.jsbsim.envelope.status_of, the monitor's status at
# MONITOR_RATE_HZ): those the run records for the envelopes are taken from its rows, the
# others recorded at the monitor's rate by a second recorder.
_SHARED = {key: caption for key, name in SAMPLE_NODES.items() for caption, n in _RECORDED.items() if n == name}
_WATCHED = {key: name for key, name in SAMPLE_NODES.items() if key not in _SHARED}
# The envelopes' signals recorded in radians.
_DEGREES = {
    "wing_alpha_stall_deg": "wing_alpha_stall_rad",
    "tail_alpha_deg": "tail_alpha_rad",
    "tail_alpha_stall_deg": "tail_alpha_stall_rad",
}


class RiskFlight:
    """The C208B loaded once, flying one risk sample per :meth:`run`.

    Parameters
    ----------
    phase : str, optional
        One of :data:`PHASES` (default ``"climb"``, the paper's Table 3 climb).
    root : Path or str, optional
        The JSBSim root (default: pyicing's own).
    sim_rate_hz : int, optional
        JSBSim's rate, Hz (default :data:`SIM_RATE_HZ`, 60; 120 is JSBSim's default, the
        reference the 60 Hz flight was validated against). The pilot's rate
        (:class:`pyicing.risk.pilot.PilotParameters`) and :data:`MONITOR_RATE_HZ` must divide it.

    Raises
    ------
    ValueError
        An unknown phase, or a rate the pilot's and the monitor's do not divide.
    ModelLoadError
        JSBSim could not load the model.
    """

    def __init__(self, phase: str = "climb", root: Path | str | None = None, sim_rate_hz: int = SIM_RATE_HZ) -> None:
        self.phase = phases.phase(phase)
        pilot_hz = PilotParameters().rate_hz
        whole("sim_rate_hz", sim_rate_hz, 1)
        if sim_rate_hz % pilot_hz or pilot_hz % MONITOR_RATE_HZ:
            raise ValueError(
                f"sim_rate_hz must be a multiple of the pilot's {pilot_hz:g} Hz"
                f" (itself one of the monitor's {MONITOR_RATE_HZ} Hz), got {sim_rate_hz}"
            )
        self.sim_rate_hz = sim_rate_hz
        self.model = C208B(root=root, dt_s=1.0 / sim_rate_hz)
        fdm = self.model.fdm
        manager = fdm.get_property_manager()
        for name in _RECORDED.values():
            self.model.get(name)  # every recorded name checked once, before any run
        self._nodes = {k: manager.get_node(self.model._check(n)) for k, n in _RECORDED.items()}
        for prop in (P.ELEVATOR_CMD, P.AILERON_CMD):
            self.model.check_write(prop, 0.0)  # the pilot writes these nodes directly, within their bounds

    def run(self, sample: Mapping[str, float], duration_sec: float = 100.0) -> dict:
        """Reset and fly one sample; the row of its outcome.

        Parameters
        ----------
        sample : mapping of str to float
            Some of :data:`KEYS` (the rest take the phase's nominal values).
        duration_sec : float, optional
            Seconds flown (default 100).

        Returns
        -------
        dict
            A flat row of JSON scalars: ``status`` (one of :data:`STATUSES`),
            ``model_envelope`` (the worst of :data:`pyicing.jsbsim.envelope.STATUSES`: where the
            model's data still hold), ``loc``, ``loc_margin``, ``loc_sec``,
            ``envelopes_exceeded_max``, for each envelope ``<name>``, ``<name>_sec``,
            ``<name>_margin`` (:func:`pyicing.risk.envelopes.evaluate`), and the cost parts
            :data:`COST_KEYS` (wall time, s) and :data:`CPU_KEY` (the run's CPU time, s).

        Raises
        ------
        ValueError
            An unknown key or a bad value (before any work), or a bad ``duration_sec`` (not
            a positive number, or shorter than one of the pilot's samples: the duration is
            flown in whole samples of the 20 Hz pilot, rounded).
        """
        return self._fly(sample, duration_sec)[0]

    def history(self, sample: Mapping[str, float], duration_sec: float = 100.0) -> tuple[dict, pd.DataFrame]:
        """:meth:`run`, and the time histories the envelopes were evaluated on.

        Parameters
        ----------
        sample : mapping of str to float
            As :meth:`run`.
        duration_sec : float, optional
            As :meth:`run` (default 100).

        Returns
        -------
        row : dict
            As :meth:`run`.
        histories : pandas.DataFrame
            Indexed by ``time_sec`` (the pilot's 20 Hz and the final state): the signals of
            :data:`pyicing.risk.envelopes.SIGNALS` and ``height_agl_ft``; empty if the sample
            does not trim.

        Raises
        ------
        ValueError
            As :meth:`run`.
        """
        row, array = self._fly(sample, duration_sec)
        frame = pd.DataFrame(array, columns=list(_RECORDED))
        for name, source in _DEGREES.items():
            frame[name] = np.degrees(frame.pop(source))
        return row, frame.set_index("time_sec")[[*SIGNALS, "height_agl_ft"]]

    def _fly(self, sample: Mapping[str, float], duration_sec: float) -> tuple[dict, np.ndarray]:
        values = check_sample(sample, self.phase)
        finite("duration_sec", duration_sec, positive=True)
        icing = icing_of(values)
        pilot_parameters = PilotParameters(gain_factor=values["pilot_gain_factor"], delay_sec=values["pilot_delay_sec"])
        if round(duration_sec * pilot_parameters.rate_hz) < 1:
            raise ValueError(
                f"duration_sec must be at least one of the pilot's samples, {1.0 / pilot_parameters.rate_hz:g} s"
                f" (the flight is flown in whole samples), got {duration_sec!r}"
            )
        request = self.phase.request.with_(weight_lbs=values["weight_lb"], cg_fraction=values["cg_percent_mac"] / 100.0)
        model, fdm = self.model, self.model.fdm
        cpu = time.process_time()
        clock = time.perf_counter()
        fdm.get_ic().load(str(CANONICAL_IC), False)
        fdm.reset_to_initial_conditions(0)
        icing.apply(model)
        model.set(P.FUEL_BURN_ENABLED, 0)  # the paper's climb holds the weight
        turbulence = turbulence_properties(values["turbulence_w20_kt"], values["turbulence_seed"])
        seed = turbulence.pop(P.TURB_RANDOM_SEED.name)
        for name, value in turbulence.items():
            model.set(name, value)
        model.set(P.AILERON_CMD, 0.0)
        model.set(P.RUDDER_CMD, 0.0)
        model.set(P.FLAP_CMD, 0.0)  # every phase starts flaps up
        costs = {"reset_sec": time.perf_counter() - clock}
        clock = time.perf_counter()
        try:
            start = trim(model, request)
        except TrimError:
            costs.update(trim_sec=time.perf_counter() - clock, flight_sec=0.0, metric_sec=0.0)
            costs[CPU_KEY] = time.process_time() - cpu
            return _no_trim_row(costs), np.empty((0, len(_RECORDED)))
        costs["trim_sec"] = time.perf_counter() - clock
        clock = time.perf_counter()
        # Seeded after the trim: FGWinds draws its random numbers at every evaluation the trim
        # makes (at dt = 0 they move nothing), and their count follows the trim's path.
        model.set(P.TURB_RANDOM_SEED, seed)
        pilot = CrossoverPilot(pilot_parameters, self.phase.target_kcas, start.theta_deg, start.elevator_cmd_norm, 0.0)
        pilot_rate_hz = pilot_parameters.rate_hz
        frames = round(self.sim_rate_hz / pilot_rate_hz)  # JSBSim steps per pilot sample
        nodes = self._nodes
        elevator, aileron = nodes["elevator_cmd_norm"].set_double_value, nodes["aileron_cmd_norm"].set_double_value
        signals = Recorder(dict(_RECORDED))
        theta, phi, speed = (_COLUMN[name] for name in ("theta_deg", "phi_deg", "calibrated_airspeed_kts"))
        count = 0
        hold = self.phase.name == "hold"
        turn_bank_deg = phases.standard_rate_bank_deg(model.get(P.TRUE_AIRSPEED_FPS)) if hold else 0.0
        # the approach's flap extension at the pilot's sample nearest event_time_sec
        flap_sample = round(values["event_time_sec"] * pilot_rate_hz) if self.phase.name == "approach" else -1
        step = pilot.step

        def each_sample(_fdm) -> None:
            nonlocal count
            if count == flap_sample:
                model.set(P.FLAP_CMD, APPROACH_FLAP_CMD_NORM)
            bank_cmd = phases.hold_bank_command_deg(count / pilot_rate_hz, turn_bank_deg) if hold else 0.0
            now = signals.rows[-1]  # the row just recorded: fly_steps samples before each_step
            e, a = step(now[theta], now[phi], now[speed], bank_cmd)
            elevator(e)
            aileron(a)
            count += 1

        every = round(pilot_rate_hz / MONITOR_RATE_HZ)
        watch = Recorder(_WATCHED, every=every)
        samples = round(duration_sec * pilot_rate_hz)  # the duration in the pilot's samples
        fly_steps(fdm, [signals, watch], steps=samples, each_step=each_sample, frames_per_step=frames)
        costs["flight_sec"] = time.perf_counter() - clock
        clock = time.perf_counter()
        array = signals.array()
        row = _metric_row(array, _model_envelope(array, watch.array(), every))
        costs["metric_sec"] = time.perf_counter() - clock
        costs[CPU_KEY] = time.process_time() - cpu
        row.update(costs)
        return row, array


def _no_trim_row(costs: dict) -> dict:
    """The row of a sample that does not trim: no flight, no envelope, margins NaN."""
    row: dict = {"status": "no_trim", "model_envelope": "failed", "loc": False, "loc_margin": math.nan}
    row.update(loc_sec=0.0, envelopes_exceeded_max=0)
    for name in ENVELOPES:
        row.update({name: False, f"{name}_sec": 0.0, f"{name}_margin": math.nan})
    row.update(costs)
    return row


def _model_envelope(array: np.ndarray, watched: np.ndarray, every: int) -> str:
    """The model envelope's status (:func:`pyicing.jsbsim.envelope.status_of`) over the
    monitor's samples: every ``every``-th recorded row and the final one, with ``watched``
    (the rows of :data:`_WATCHED`, recorded at those samples)."""
    flown = array.shape[0] - 1  # the recorded rows: one before each step flown, and the final state
    at = [*range(0, flown, every), flown]
    if len(at) != watched.shape[0]:
        raise RuntimeError(f"{watched.shape[0]} envelope samples for {len(at)} sampling times")  # not reached
    samples = {key: array[at, _COLUMN[caption]] for key, caption in _SHARED.items()}
    samples.update({key: watched[:, k] for k, key in enumerate(_WATCHED)})
    return status_of(samples)


def _metric_row(array: np.ndarray, model_envelope: str) -> dict:
    """The envelopes' metric of the recorded samples, and the run's status."""
    columns = {caption: array[:, k] for k, caption in enumerate(_RECORDED)}
    finite_rows = np.all(np.isfinite(array), axis=1)
    n = int(np.argmin(finite_rows)) if not finite_rows.all() else array.shape[0]
    status = "ok" if n == array.shape[0] else "diverged"
    n = max(n, 1)
    signals = {name: columns[_DEGREES.get(name, name)][:n] for name in SIGNALS}
    for name, source in _DEGREES.items():
        signals[name] = np.degrees(columns[source][:n])
    row = {"status": status, "model_envelope": model_envelope}
    row.update(evaluate(columns["time_sec"][:n], signals))
    if status == "ok" and np.any(columns["height_agl_ft"] < MODEL_LIMITS.gear_height_ft):
        row["status"] = "crashed"
    if row["status"] != "ok":  # a crash or a blown-up integration is a loss of control
        row["loc"] = True
        row["loc_margin"] = min(row["loc_margin"], -1.0)
    return row
