"""A trim flown with an elevator history, what the sensors sense recorded during the run.

The runs' output columns (:data:`pyicing.jsbsim.columns.COLUMNS`, 10 Hz) lack the body rates p
and r, the specific forces, sideslip, bank and the power lever, and a research data
system samples faster than 10 Hz. :func:`fly` therefore records :data:`SENSED` itself,
from inside the run, at the rate asked: it flies the trim exactly as
:func:`pyicing.flight.simulate.simulate` does (the script and reset file written from the trim by
:func:`pyicing.flight.script_files.flight_script_text` and :func:`~pyicing.flight.script_files.reset_file_text`,
run by :func:`pyicing.jsbsim.runs.run_script`: linted, every write through the model's one write
check, the envelope sampled, the output checked), with one more
:class:`~pyicing.jsbsim.recording.Recorder` (:func:`recorder`) sampled by the run's one flight
loop before every step it is due, the elevator history replayed as
:meth:`pyicing.flight.inputs.ElevatorTable.each_step` replays it (:func:`replay_each_step`:
interpolated once per flight, written through the property's node).
The output error's predictions fly the same airplane and inputs without the script, in the trim's
own model (:func:`fly_trimmed`): no script, reset file, lint, second model or CSV per prediction.
Python computes no force.

The specific forces (what an accelerometer at the CG senses) are JSBSim's total
non-gravitational body force over the weight: ``-forces/fbz-total-lbs / inertia/weight-lbs``
and ``forces/fbx-total-lbs / inertia/weight-lbs``. JSBSim's ``accelerations/Nz`` is
computed by FGAuxiliary from the previous step's accelerations, so, read between two
steps, it is one step (1/120 s) behind the state it is read with (measured: 0.012 g
during a 3 deg doublet).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from types import MappingProxyType

import numpy as np
import pandas as pd

from ..core.checks import finite
from ..core.errors import DivergenceError, EnvelopeWarning
from ..core.provenance import provenance
from ..flight.icing import Icing
from ..flight.inputs import SHAPES, ElevatorTable, PilotInput
from ..flight.script_files import fly_trim
from ..flight.trim import TrimResult
from ..jsbsim import properties as P
from ..jsbsim.columns import DT_S, TIME_INDEX
from ..jsbsim.envelope import SAMPLE_EVERY_STEPS, EnvelopeMonitor
from ..jsbsim.model import C208B
from ..jsbsim.recording import Recorder, fly_steps

SIM_RATE_HZ = round(1.0 / DT_S)  # 120 Hz: the rate every recording rate divides

# What the sensors sense: column (unit in its name) and the JSBSim property, or None for
# a specific force (below).
SENSED: tuple[tuple[str, str | None], ...] = (
    ("p_rad_sec", "velocities/p-rad_sec"),
    ("q_rad_sec", "velocities/q-rad_sec"),
    ("r_rad_sec", "velocities/r-rad_sec"),
    ("nx_g", None),
    ("nz_g", None),
    ("alpha_deg", "aero/alpha-deg"),
    ("beta_deg", "aero/beta-deg"),
    ("calibrated_airspeed_kts", "velocities/vc-kts"),
    ("altitude_ft", "position/h-sl-ft"),
    ("theta_deg", "attitude/theta-deg"),
    ("phi_deg", "attitude/phi-deg"),
    ("elevator_deg", "fcs/elevator-pos-deg"),
    ("power_lever_norm", P.THROTTLE_NORM.name),
)
# Recorded beside them, for the experiment's truth (never a measurement).
TRUTH: tuple[tuple[str, str], ...] = (
    ("wing_severity", "icing/wing/severity"),
    ("tail_severity", "icing/tail/severity"),
    ("wing_stall_margin_deg", P.WING_STALL_MARGIN.name),
    ("tail_stall_margin_deg", P.TAIL_STALL_MARGIN.name),
    ("turbulence_down_fps", "atmosphere/turb-down-fps"),
    ("turbulence_q_rad_sec", "atmosphere/q-turb-rad_sec"),
)
SENSED_COLUMNS = tuple(c for c, _ in SENSED)
# Every identification flight (the experiments' truth and the output error's predictions)
# integrates the body rates and the attitude as JSBSim integrates the translational ones
# (Adams-Bashforth 2 and 3) instead of by its rotational default, rectangular Euler. With
# Euler the sampled attitude, and so the vane's alpha, lags its own derivative by half a
# step (4 ms): a continuous airplane's sensors do not see that, and the equation error read
# it as a pitch gust, 0.026 to 0.076 of tail severity in noise-free calm air (0 with these).
INTEGRATORS: Mapping[str, float] = MappingProxyType(
    {P.INTEGRATOR_ROTATIONAL_RATE.name: 3.0, P.INTEGRATOR_ROTATIONAL_POSITION.name: 4.0}
)
FORCE_X, FORCE_Z, WEIGHT = "forces/fbx-total-lbs", "forces/fbz-total-lbs", P.WEIGHT.name


class _SpecificForce:
    """A specific force's reader, ``sign * force / weight`` in g: the two properties' nodes bound
    on the first read of each run (the doubles ``fdm[name]`` reads, without a name's look-up
    per sample). A recorder holds its run's ``fdm`` until it starts on the next, so two runs
    read by one recorder never share an ``id``."""

    def __init__(self, force: str, sign: float) -> None:
        self.force, self.sign = force, sign
        self._bound: tuple | None = None

    def __call__(self, fdm) -> float:
        if self._bound is None or self._bound[0] != id(fdm):
            manager = fdm.get_property_manager()
            nodes = (manager.get_node(self.force).get_double_value, manager.get_node(WEIGHT).get_double_value)
            self._bound = (id(fdm), *nodes)
        _, force, weight = self._bound
        return self.sign * force() / weight()  # the sign's product exact: -F / W as written


def replay_each_step(elevator: ElevatorTable, duration_sec: float) -> Callable:
    """The elevator table's replay, as :meth:`pyicing.flight.inputs.ElevatorTable.each_step`
    writes it (``pilot/replay/elevator-deg`` at the simulation time plus one step, linearly
    interpolated by ``numpy.interp``), with the values at the times a run from t = 0 asks
    for interpolated at once: JSBSim's clock adds its step to the time before each frame, so
    those times are known before the run. A time not among them (a run whose clock differs)
    is interpolated as ``each_step`` interpolates it: the same value bit for bit either way,
    written through the property's node (the double ``fdm[name] = value`` writes, without the
    name's look-up per step).

    Parameters
    ----------
    elevator : ElevatorTable
        The table flown.
    duration_sec : float
        The run's length, seconds (the times asked before it).

    Returns
    -------
    callable
        ``replay(fdm)``, called before every step.
    """
    times, history = np.asarray(elevator.time_sec), np.asarray(elevator.pilot_elevator_deg)
    asked, clock = [], 0.0
    for _ in range(round(duration_sec / DT_S) + 2):
        asked.append(clock + DT_S)
        clock += DT_S
    table = dict(zip(asked, np.interp(np.asarray(asked), times, history).tolist(), strict=True))
    name = P.REPLAY_ELEVATOR.name
    # The run's id and its node's writer (the double ``fdm[name] = value`` writes, without the name's
    # look-up per step); not the fdm itself: run_script closes its output by dropping the last reference.
    bound: list = [None, None]

    def replay(fdm) -> None:
        at = fdm.get_sim_time() + fdm.get_delta_t()
        value = table.get(at)
        if bound[0] != id(fdm):
            bound[:] = [id(fdm), fdm.get_property_manager().get_node(name).set_double_value]
        bound[1](value if value is not None else float(np.interp(at, times, history)))

    replay.precomputed = table  # the times interpolated before the run (for the tests)
    return replay


def check_rate(rate_hz: float) -> int:
    """``rate_hz`` as the number of JSBSim steps between two samples; it must divide 120 Hz.

    Parameters
    ----------
    rate_hz : float
        A sample rate, Hz.

    Returns
    -------
    int
        JSBSim steps between two samples.

    Raises
    ------
    ValueError
        ``rate_hz`` is not a number dividing the simulation's rate.
    """
    if isinstance(rate_hz, bool) or not isinstance(rate_hz, int | float) or not math.isfinite(rate_hz):
        raise ValueError(f"a sample rate must be a number of Hz, got {rate_hz!r}")
    every = SIM_RATE_HZ / rate_hz if rate_hz > 0 else math.inf
    if rate_hz <= 0 or every != round(every):
        raise ValueError(f"a sample rate must divide the simulation's {SIM_RATE_HZ} Hz, got {rate_hz!r} Hz")
    return round(every)


def recorder(every: int, captions: Sequence[str] | None = None) -> Recorder:
    """What an identification flight records: ``time_sec``, :data:`SENSED` then :data:`TRUTH`
    (or of them the ``captions`` asked, in that order), before every ``every``-th step from t = 0
    (a data system's grid: no extra sample at the end).

    Parameters
    ----------
    every : int
        JSBSim steps between two samples (:func:`check_rate`).
    captions : sequence of str, optional
        The columns of :data:`SENSED` and :data:`TRUTH` recorded (default all).

    Returns
    -------
    Recorder
        For :func:`pyicing.jsbsim.runs.run_script`'s ``recorders``.

    Raises
    ------
    ValueError
        A caption neither sensed nor a truth column.
    """
    known = (*SENSED, *TRUTH)
    wanted = tuple(c for c, _ in known) if captions is None else tuple(captions)
    unknown = sorted(set(wanted) - {c for c, _ in known})
    if unknown:
        raise ValueError(f"an identification flight records no {unknown}")
    columns: dict = {TIME_INDEX: lambda fdm: fdm.get_sim_time()}
    for caption, prop in known:
        if caption not in wanted:
            continue
        if caption == "nx_g":
            columns[caption] = _SpecificForce(FORCE_X, 1.0)
        elif caption == "nz_g":
            columns[caption] = _SpecificForce(FORCE_Z, -1.0)
        else:
            columns[caption] = prop
    return Recorder(columns, every=every, final=False)


def fly(
    start: TrimResult,
    elevator: ElevatorTable | None,
    duration_sec: float,
    icing: Icing | None = None,
    *,
    rate_hz: float = 40.0,
    properties: Mapping[str, float] | None = None,
    controller: Callable[[Recorder], Callable] | None = None,
) -> pd.DataFrame:
    """Fly ``start`` for ``duration_sec`` with ``elevator`` and record :data:`SENSED` (and
    :data:`TRUTH`) at ``rate_hz``, from t = 0 to the end.

    Parameters
    ----------
    start : TrimResult
        The trim flown (a result of :func:`pyicing.flight.trim.trim`, with its request).
    elevator : ElevatorTable or None
        Elevator (deg, trailing edge down positive) added to the trim elevator, flown
        through the pilot system's replay input; None: the trim's controls held.
    duration_sec : float
        Seconds to fly.
    icing : Icing, optional
        The ice flown (default: the trim's; a different one starts out of trim).
    rate_hz : float
        Recording rate, a divisor of 120 Hz (default 40 Hz).
    properties : dict, optional
        Other model inputs (turbulence, ...), each through the model's one write check.
    controller : callable, optional
        An input decided in flight (:mod:`pyicing.identify.probes`): ``controller(recorder)``,
        given the flight's :func:`recorder` (its rows so far, the samples up to now), returns
        the ``each_step(fdm)`` the run calls before every step; refused with ``elevator``.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``time_sec``; the columns of :data:`SENSED_COLUMNS` then :data:`TRUTH`;
        ``attrs``: ``provenance`` (of the run and of this call), ``envelope``.
    """
    if controller is not None and elevator is not None:
        raise ValueError("fly takes an elevator table or a controller, not both")
    every = check_rate(rate_hz)
    if not isinstance(start, TrimResult) or start.request is None:
        raise ValueError(f"start must be a TrimResult of pyicing.flight.trim.trim (with its request), got {start!r}")
    finite("duration_sec", duration_sec, positive=True)
    flown_icing = icing if icing is not None else (start.icing if start.icing is not None else Icing())
    sensed = recorder(every)
    each_step = controller(sensed) if controller is not None else None
    extra = {P.REPLAY_ELEVATOR.name: elevator.pilot_elevator_deg[0]} if elevator is not None else None
    data = fly_trim(
        start,
        caller="identify",
        icing=flown_icing,
        pilot_input=PilotInput(),
        duration_sec=float(duration_sec),
        extra=extra,
        properties={**INTEGRATORS, **(properties or {})},
        each_step=replay_each_step(elevator, duration_sec) if elevator is not None else each_step,
        recorders=[sensed],
    )
    frame = sensed.frame().set_index(TIME_INDEX)
    frame.index = np.round(frame.index.to_numpy() * SIM_RATE_HZ) / SIM_RATE_HZ  # exact multiples of 1/120 s
    frame.index.name = TIME_INDEX
    frame.attrs = {
        "provenance": provenance(
            {
                "function": "pyicing.identify.flight.fly",
                "trim": start.as_dict(),
                "icing": flown_icing.as_dict(),
                "elevator": None if elevator is None else elevator.summary(),
                "duration_sec": float(duration_sec),
                "rate_hz": float(rate_hz),
                "properties": {**INTEGRATORS, **(properties or {})},
                "run": data.attrs["provenance"],
            }
        ),
        "envelope": data.attrs["envelope"],
    }
    return frame


def _replay_in_step_order(fdm, elevator: ElevatorTable, duration_sec: float) -> Callable:
    """:func:`replay_each_step`'s replay for a run starting now, at t = 0 with JSBSim's 1/120 s
    step: its values written in step order, each step the next (the times it precomputed are the
    clock's own sums, so the value at step k is the one it would look up; the same doubles,
    tested), without the clock read and the look-up per step. Any other start: the replay itself."""
    replay = replay_each_step(elevator, duration_sec)
    if fdm.get_sim_time() != 0.0 or fdm.get_delta_t() != DT_S:
        return replay
    values = iter(replay.precomputed.values())  # in the order asked: step 0, 1, ...
    write = fdm.get_property_manager().get_node(P.REPLAY_ELEVATOR.name).set_double_value

    def replay_next(_fdm) -> None:
        write(next(values))

    return replay_next


def _script_run_properties(elevator: ElevatorTable) -> dict[str, float]:
    """The ``<run>`` properties :func:`fly`'s script sets besides the trim's loading, controls, tab
    and ice (:func:`pyicing.flight.script_files.flight_script_text` for ``caller="identify"``): the
    fuel burned, the climb pilot off, no input of the pilot system's generator, the replay's
    first value."""
    none = PilotInput()
    return {
        P.FUEL_BURN_ENABLED.name: 1.0,
        P.CLIMB_PILOT_ENGAGE.name: 0.0,
        P.CLIMB_PILOT_START.name: 0.0,
        P.INPUT_SHAPE.name: float(SHAPES[none.shape]),
        P.INPUT_AMPLITUDE.name: none.amplitude_deg,
        P.INPUT_START.name: none.start_time_sec,
        P.INPUT_DURATION.name: none.duration_sec,
        P.INPUT_POWER_AMPLITUDE.name: none.power_amplitude_norm,
        P.REPLAY_ELEVATOR.name: elevator.pilot_elevator_deg[0],
    }


def fly_trimmed(
    model: C208B,
    elevator: ElevatorTable,
    duration_sec: float,
    *,
    rate_hz: float = 40.0,
    properties: Mapping[str, float] | None = None,
    captions: Sequence[str] | None = None,
) -> np.ndarray:
    """Fly ``model`` from the trim it was just left at (:func:`pyicing.flight.trim.trim`: its
    initial condition, controls, tab and ice) for ``duration_sec`` with ``elevator``, and return
    :func:`recorder`'s rows at ``rate_hz`` from t = 0 to ``duration_sec`` inclusive: the output
    error's prediction flight (:class:`pyicing.identify.output_error.OutputError`).

    The flight :func:`fly` flies, without its script: the same ``<run>`` properties
    (:func:`_script_run_properties`), :data:`INTEGRATORS` and ``properties`` written through the
    model's one write check, the same recorder, replay and flight loop
    (:func:`pyicing.jsbsim.recording.fly_steps`), the envelope sampled and a run that leaves it
    warned of as :func:`pyicing.jsbsim.runs.run_script` warns. No script, reset file, lint, second
    model, CSV or provenance: the state flown from is the trim's own, unrounded (a script holds it
    to :data:`pyicing.flight.trim.WRITTEN_DECIMALS` places), with the alpha-dot the trim converged
    (a script's first frame starts from no previous acceleration). Not bit for bit :func:`fly`'s,
    then: 2.5e-4 of each rate's, specific force's and alpha's excursion over a maneuver, 1.5e-3 of
    the airspeed's and altitude's, which integrate the start's difference (measured;
    tests/test_identify_speed_trimmed.py). JSBSim computes every number; Python none.

    Parameters
    ----------
    model : pyicing.jsbsim.model.C208B
        A model :func:`pyicing.flight.trim.trim` has just trimmed (with its ice applied before);
        it is flown, so it is left at the flight's end.
    elevator : ElevatorTable
        Elevator (deg, trailing edge down positive) added to the trim elevator, through the
        pilot system's replay input.
    duration_sec : float
        Seconds to fly; the last sample is at ``duration_sec`` (a sample of the rate's grid).
    rate_hz : float
        Recording rate, a divisor of 120 Hz (default 40 Hz).
    properties : dict, optional
        Other model inputs, each through the model's one write check.
    captions : sequence of str, optional
        The columns recorded (:func:`recorder`'s; default all).

    Returns
    -------
    numpy.ndarray
        One row per sample: ``time_sec`` (exact multiples of 1/120 s), then the columns recorded
        (:data:`SENSED_COLUMNS` then :data:`TRUTH`, or of them the ``captions``, in that order).

    Raises
    ------
    ValueError
        A rate that does not divide 120 Hz, a duration off the rate's grid or not positive, a
        caption not recorded, or a write the model's check refuses.
    DivergenceError
        The flight's samples hold NaN or infinite values.
    """
    every = check_rate(rate_hz)
    finite("duration_sec", duration_sec, positive=True)
    steps = round(duration_sec / DT_S)
    if steps % every or abs(steps * DT_S - duration_sec) > 1e-9:
        raise ValueError(f"duration_sec={duration_sec!r} is not on the {rate_hz:g} Hz grid of the simulation's steps")
    for name, value in {**_script_run_properties(elevator), **INTEGRATORS, **(properties or {})}.items():
        model.set(name, value)
    fdm = model.fdm
    fdm.run_ic()
    monitor = EnvelopeMonitor(fdm)
    envelope = Recorder({"in_envelope": lambda _f: monitor.update()}, every=SAMPLE_EVERY_STEPS)
    sensed = recorder(every, captions)
    # One step past duration_sec's: the sample at duration_sec is taken before it, as a script
    # ending at duration_sec samples it (its last frame).
    fly_steps(fdm, [envelope, sensed], steps=steps + 1, each_step=_replay_in_step_order(fdm, elevator, duration_sec))
    rows = sensed.array()
    if not np.isfinite(rows).all():
        at = float(rows[int(np.argmax(~np.isfinite(rows).all(axis=1))), 0])
        raise DivergenceError(f"the output error's flight diverged: NaN or infinite values from t = {at} s", at)
    rows[:, 0] = np.round(rows[:, 0] * SIM_RATE_HZ) / SIM_RATE_HZ  # exact multiples of 1/120 s
    if monitor.status not in ("ok", "stalled"):
        warnings.warn(f"the output error's flight: {monitor.status}: {monitor.message}", EnvelopeWarning, stacklevel=2)
    return rows
