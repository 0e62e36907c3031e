"""The pilot's inputs: the shapes the pilot system (systems/c208b-pilot.xml) generates,
and elevator time histories flown through its replay input."""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import xml.etree.ElementTree as ElementTree
from collections.abc import Callable
from dataclasses import dataclass

import jsbsim
import numpy as np
import pandas as pd

from ..core.checks import finite, finite_values
from ..core.paths import jsbsim_root
from ..jsbsim import properties as P
from ..jsbsim.columns import TIME_INDEX

SHAPES = {"none": 0, "step": 1, "singlet": 2, "doublet": 3, "ramp": 4, "table": 5}
PILOT_SYSTEM = "systems/c208b-pilot.xml"


# Each number of a PilotInput and the pilot system's input it is written to.
_FIELD_INPUTS = {
    "amplitude_deg": P.INPUT_AMPLITUDE,
    "start_time_sec": P.INPUT_START,
    "duration_sec": P.INPUT_DURATION,
    "power_amplitude_norm": P.INPUT_POWER_AMPLITUDE,
}


@dataclass(frozen=True)
class PilotInput:
    """An input of the pilot system's generator: the elevator (degrees, trailing edge
    down positive) and, with the same shape and timing, the power lever (power lever
    units, added to the commanded lever). ``shape="table"`` flies the time history
    ``pilot/input/history`` of systems/c208b-pilot.xml, scaled to the duration.

    Every number is checked when made against the bounds of the pilot system's input it
    is written to (the catalog's, :mod:`pyicing.jsbsim.properties`). :meth:`unit_shape`
    gives the shape as it is flown.

    Parameters
    ----------
    shape : {"none", "step", "singlet", "doublet", "ramp", "table"}, optional
        The generator's shape (default ``"none"``: no input). ``step``: the amplitude
        from the start on; ``singlet``: the amplitude for the duration; ``doublet``:
        the amplitude for the first half of the duration, its opposite for the second;
        ``ramp``: a linear rise to the amplitude over the duration, then held;
        ``table``: the shipped history (a 3-2-1-1) stretched over the duration.
    amplitude_deg : float, optional
        Elevator amplitude, degrees added to the trim elevator, trailing edge down
        positive (a nose-up input is negative); -30 .. 30, default 0.
    start_time_sec : float, optional
        Simulation time the input starts, seconds (>= 0, default 0).
    duration_sec : float, optional
        The input's duration, seconds (>= 0.001, default 1; a step ignores it).
    power_amplitude_norm : float, optional
        Power lever amplitude, in power lever units (0 flight idle .. 1 maximum power),
        flown with the same shape and timing; -1 .. 1, default 0.

    Raises
    ------
    ValueError
        An unknown shape, or a number that is not finite or outside its bounds.
    """

    shape: str = "none"
    amplitude_deg: float = 0.0
    start_time_sec: float = 0.0
    duration_sec: float = 1.0
    power_amplitude_norm: float = 0.0

    def __post_init__(self) -> None:
        """Each field within the bounds of the pilot system's input it is written to (the
        catalog's), so that a bad input is refused when made, naming the field, not by the
        write check or the script's lint once a trim has been solved."""
        if self.shape not in SHAPES:
            raise ValueError(f"shape must be one of {list(SHAPES)}, got {self.shape!r}")
        for name, prop in _FIELD_INPUTS.items():
            object.__setattr__(self, name, finite(name, getattr(self, name), bounds=prop.bounds))

    def unit_shape(self, time_sec: np.ndarray) -> np.ndarray:
        """The shape of unit amplitude at ``time_sec``, as the pilot system flies it (the
        table shape read from the system's XML, so the two cannot differ).

        Parameters
        ----------
        time_sec : numpy.ndarray
            Simulation times, seconds (any array shape; a scalar or a sequence is
            accepted).

        Returns
        -------
        numpy.ndarray
            The shape at each time, of the same array shape: 0 before the start, the
            shape's value for an amplitude of 1 after it (multiply by ``amplitude_deg``
            or ``power_amplitude_norm`` for the input).
        """
        t = np.asarray(time_sec, dtype=float) - self.start_time_sec
        fraction = t / max(self.duration_sec, 1e-6)
        started = t >= 0.0
        if self.shape == "none":
            return np.zeros_like(t)
        if self.shape == "step":
            return started * 1.0
        if self.shape == "singlet":
            return (started & (t < self.duration_sec)) * 1.0
        if self.shape == "doublet":
            return (started & (t < self.duration_sec)) * np.where(2.0 * t < self.duration_sec, 1.0, -1.0)
        if self.shape == "ramp":
            return started * np.minimum(1.0, fraction)
        times, values = input_history_table()
        return started * np.interp(fraction, times, values)


def input_history_table() -> tuple[np.ndarray, np.ndarray]:
    """The pilot system's time history ``pilot/input/history`` (fractions of the
    duration, unit values), read from its XML.

    The table of the ``"history"`` shape of :class:`PilotInput`, read from the pilot
    system file under the JSBSim root each call, so that Python and JSBSim share one.

    Returns
    -------
    times : numpy.ndarray
        The breakpoints, fractions of the input's duration.
    values : numpy.ndarray
        The unit input at each breakpoint (scaled by the input's amplitude).
    """
    tree = ElementTree.parse(jsbsim_root() / PILOT_SYSTEM)
    (data,) = tree.getroot().findall(".//table[@name='pilot/input/history']/tableData")
    rows = np.array([float(v) for v in data.text.split()]).reshape(-1, 2)
    return rows[:, 0], rows[:, 1]


@dataclass(frozen=True)
class ElevatorTable:
    """An elevator time history for the pilot to fly: ``pilot_elevator_deg`` (degrees
    added to the trim elevator, trailing edge down positive, as the output column of the
    same name) at ``time_sec``, linear between rows and held before the first and after
    the last. It is flown through the replay input of systems/c208b-pilot.xml
    (``pilot/replay/elevator-deg``), written before every time step.

    Validated when made: at least two rows, times finite, non-negative and strictly
    increasing, every value finite and within the replay input's bounds (the catalog's,
    which the one write check applies), so that every value written during a run, an
    interpolation between two checked rows, lies within them too.

    Parameters
    ----------
    time_sec : tuple of float
        Simulation times of the rows, seconds (any sequence of numbers; stored as a
        tuple of floats).
    pilot_elevator_deg : tuple of float
        Elevator at each time, degrees added to the trim elevator, trailing edge down
        positive, within the replay input's bounds (-30 .. 30 deg); one per time.

    Raises
    ------
    ValueError
        Fewer than two rows, columns of different lengths, a value that is not finite,
        or times that are negative or not strictly increasing.
    OutOfBoundsError
        An elevator value outside the replay input's bounds.
    """

    time_sec: tuple[float, ...]
    pilot_elevator_deg: tuple[float, ...]

    def __post_init__(self) -> None:
        times = finite_values("time_sec", self.time_sec)
        values = finite_values("pilot_elevator_deg", self.pilot_elevator_deg)
        if len(times) != len(values):
            raise ValueError(f"time_sec has {len(times)} rows but pilot_elevator_deg {len(values)}")
        if len(times) < 2:
            raise ValueError("an elevator table needs at least two rows")
        if times[0] < 0.0 or not all(b > a for a, b in itertools.pairwise(times)):
            raise ValueError("time_sec must be non-negative and strictly increasing")
        P.REPLAY_ELEVATOR.check(min(values))
        P.REPLAY_ELEVATOR.check(max(values))
        object.__setattr__(self, "time_sec", times)
        object.__setattr__(self, "pilot_elevator_deg", values)

    @classmethod
    def from_frame(cls, frame: pd.DataFrame, column: str = "pilot_elevator_deg") -> ElevatorTable:
        """The table of ``frame``'s ``column`` against its time: a ``time_sec`` index (a
        run's output, :func:`run_case` or :func:`pyicing.flight.simulate.simulate`) or column.

        Parameters
        ----------
        frame : pandas.DataFrame
            The history, with its time (seconds) as a ``time_sec`` index or column.
        column : str, optional
            The column flown as the elevator, degrees added to the trim elevator
            (default ``"pilot_elevator_deg"``, a run's output column of that name).

        Returns
        -------
        ElevatorTable
            The table, validated as the constructor validates it.

        Raises
        ------
        ValueError
            No ``time_sec`` index or column, no ``column``, or rows the table refuses.
        """
        if frame.index.name == TIME_INDEX:
            times = frame.index.to_numpy()
        elif TIME_INDEX in frame.columns:
            times = frame[TIME_INDEX].to_numpy()
        else:
            raise ValueError(f"an elevator table needs its time as a {TIME_INDEX!r} index or column")
        if column not in frame.columns:
            raise ValueError(f"an elevator table needs a column {column!r}; got {list(frame.columns)}")
        return cls(tuple(times), tuple(frame[column].to_numpy()))

    def each_step(self) -> Callable[[jsbsim.FGFDMExec], None]:
        """The function :func:`pyicing.jsbsim.runs.run_script` calls before each step: it writes
        to the replay input the table's value at the time the step's models see, the
        simulation time plus one time step (JSBSim advances its clock before it runs its
        models), so the table is flown on time, as the pilot system's own shapes are.

        Returns
        -------
        callable
            ``replay(fdm)``, taking the ``jsbsim.FGFDMExec`` of the run; it writes
            ``pilot/replay/elevator-deg``, interpolated linearly in time and held
            beyond the table's ends.
        """
        times, history = np.asarray(self.time_sec), np.asarray(self.pilot_elevator_deg)

        def replay(fdm: jsbsim.FGFDMExec) -> None:
            at = fdm.get_sim_time() + fdm.get_delta_t()
            fdm[P.REPLAY_ELEVATOR.name] = float(np.interp(at, times, history))

        return replay

    def summary(self) -> dict:
        """A plain, short description (for ``attrs`` and provenance): size, span, range and hash.

        Returns
        -------
        dict
            ``kind`` (``"table"``), ``rows``, ``time_sec`` (first and last time),
            ``pilot_elevator_deg`` (least and greatest value) and ``sha256`` (of the
            two columns' float64 bytes).
        """
        digest = hashlib.sha256(np.asarray([self.time_sec, self.pilot_elevator_deg]).tobytes()).hexdigest()
        return {
            "kind": "table",
            "rows": len(self.time_sec),
            "time_sec": [self.time_sec[0], self.time_sec[-1]],
            "pilot_elevator_deg": [min(self.pilot_elevator_deg), max(self.pilot_elevator_deg)],
            "sha256": digest,
        }


def input_attrs(inputs: PilotInput | ElevatorTable) -> dict:
    """A pilot input as a plain dict (for ``attrs``): the shape and its timing, or a table's summary.

    Parameters
    ----------
    inputs : PilotInput or ElevatorTable
        The pilot input of a run.

    Returns
    -------
    dict
        For a :class:`PilotInput`, ``{"kind": "shape"}`` and its fields; for an
        :class:`ElevatorTable`, its :meth:`ElevatorTable.summary`.
    """
    if isinstance(inputs, ElevatorTable):
        return inputs.summary()
    return {"kind": "shape", **dataclasses.asdict(inputs)}
