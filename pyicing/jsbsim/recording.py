"""The one recorder: what a flight samples, and the one loop that steps JSBSim and samples it.

Every flight pyicing flies steps JSBSim through :func:`fly_steps`: the scripts' runs
(:func:`pyicing.jsbsim.runs.run_script`, so every case, ``simulate`` and the identification's
flights), the studies' climbs and the engine flown in the airplane. What each flight keeps is a
:class:`Recorder`: named columns (a property, or a function of the ``FGFDMExec``), sampled
every ``every`` steps before the step (so at the state the step starts from) and, if asked,
once more at the final state.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from functools import partial
from itertools import chain
from operator import call

import jsbsim
import numpy as np
import pandas as pd

from ..core.checks import whole
from ..core.errors import UnknownPropertyError

Column = Callable[[jsbsim.FGFDMExec], float]


def _as_float(column: Column, fdm: jsbsim.FGFDMExec) -> float:
    """A function column's value at ``fdm``, as a float (a monitor's bool is 0.0 or 1.0)."""
    return float(column(fdm))


class Recorder:
    """Named columns sampled from a running JSBSim, every ``every`` steps.

    Parameters
    ----------
    columns : mapping of str to str, Prop or callable
        Caption to what is read: a property of the model (its name or its catalog entry,
        :mod:`pyicing.jsbsim.properties`), read from its node, or ``f(fdm)`` returning a
        number (a value computed from several properties, or a monitor's update).
    every : int, optional
        Sample before every ``every``-th step, counting from the first (default 1: every
        step).
    final : bool, optional
        Sample the final state too, after the last step (default True). A recorder that
        samples only on its own grid (a data system's rate) says False.

    Raises
    ------
    ValueError
        ``every`` is not a whole number >= 1.
    """

    def __init__(self, columns: Mapping[str, object], every: int = 1, final: bool = True) -> None:
        whole("a recorder's every (steps between samples)", every, 1)
        self.columns = dict(columns)
        self.every = every
        self.final = final
        self.rows: list[list[float]] = []
        self._readers: list[Column] | None = None

    def start(self, fdm: jsbsim.FGFDMExec) -> None:
        """Bind the columns to ``fdm`` (each property name checked) and forget earlier rows.

        Parameters
        ----------
        fdm : jsbsim.FGFDMExec
            The JSBSim instance about to be flown.

        Raises
        ------
        UnknownPropertyError
            A column names a property ``fdm`` does not define (JSBSim would read 0).
        """
        manager = fdm.get_property_manager()
        # Each column bound to a call without arguments that returns a float, the cheapest
        # Python has: a node's own reader (the double JSBSim holds, as fdm[name] reads it), or
        # the function with fdm bound and its value made a float.
        readers: list[Callable[[], float]] = []
        for caption, source in self.columns.items():
            if callable(source):
                readers.append(partial(_as_float, source, fdm))
                continue
            name = str(getattr(source, "name", source))
            if not manager.hasNode(name):
                raise UnknownPropertyError(f"recorded column {caption!r}: {name!r} is not a property of this model")
            readers.append(manager.get_node(name).get_double_value)
        self._readers = readers
        self.rows = []

    def sample(self) -> None:
        """Append one row: every column read now."""
        readers = self._readers
        if readers is None:
            raise RuntimeError("a recorder samples only once started (Recorder.start, or fly_steps)")
        # Each reader called in the columns' order from C (map), no Python frame per column.
        self.rows.append(list(map(call, readers)))

    def array(self) -> np.ndarray:
        """The rows so far.

        Returns
        -------
        numpy.ndarray
            One row per sample, one column per caption, in the order given.
        """
        # The floats taken one by one in row order (np.fromiter: no search of the rows' shape
        # and types, which np.array makes of a list of lists); the same doubles.
        width = len(self.columns)
        values = np.fromiter(chain.from_iterable(self.rows), dtype=float, count=len(self.rows) * width)
        return values.reshape(len(self.rows), width)

    def frame(self) -> pd.DataFrame:
        """The rows so far as a DataFrame.

        Returns
        -------
        pandas.DataFrame
            The captions as columns.
        """
        return pd.DataFrame(self.array(), columns=list(self.columns))


@dataclass(frozen=True)
class FlightEnd:
    """How :func:`fly_steps` ended.

    Parameters
    ----------
    steps : int
        Steps flown.
    time_sec : float
        JSBSim's simulation time at the end, seconds.
    stopped : bool
        True if JSBSim said to stop (a script's end or a termination) before the steps or
        the end time asked were reached.
    """

    steps: int
    time_sec: float
    stopped: bool


def fly_steps(
    fdm: jsbsim.FGFDMExec,
    recorders: Iterable[Recorder] = (),
    *,
    steps: int | None = None,
    end_time_sec: float | None = None,
    each_step: Callable[[jsbsim.FGFDMExec], None] | None = None,
    frames_per_step: int = 1,
) -> FlightEnd:
    """Step ``fdm`` from its current state, sampling ``recorders``: the one flight loop.

    Before step k (k = 0, 1, ...) each recorder whose ``every`` divides k samples, then
    ``each_step(fdm)`` is called (a pilot's input, a replayed table), then JSBSim steps.
    The loop ends after ``steps`` steps, at ``end_time_sec``, or when JSBSim says to stop
    (a script's end), whichever is first; then each recorder with ``final`` samples the
    state reached.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A JSBSim instance at its initial condition (or wherever the flight starts).
    recorders : iterable of Recorder, optional
        Started here on ``fdm`` (earlier rows are dropped).
    steps : int, optional
        The number of steps to fly. With neither it nor ``end_time_sec`` the flight goes on
        until JSBSim stops it: give one of them unless a script is loaded.
    end_time_sec : float, optional
        Stop once the simulation time has reached this, seconds.
    each_step : callable, optional
        Called with ``fdm`` before every step, after the samples.
    frames_per_step : int, optional
        JSBSim frames per step (default 1): a step of the loop is that many of JSBSim's
        frames, run with no Python between them (a pilot acting at a fraction of JSBSim's
        rate, :mod:`pyicing.risk.flight`); ``steps`` and the recorders' ``every`` count
        the loop's steps.

    Returns
    -------
    FlightEnd
        The steps flown, the final time and whether JSBSim stopped the flight.
    """
    whole("frames_per_step", frames_per_step, 1)
    step = fdm.run
    frames = range(frames_per_step)
    active = list(recorders)
    for recorder in active:
        recorder.start(fdm)
    # Each recorder's sample (Recorder.sample) done here in place, with no call per sample:
    # its row appended to its rows, every reader called in order (the same reads, in the
    # same order, as the method makes); a subclass's own sample is called as it is.
    plan = [
        (recorder.every, recorder.rows.append, recorder._readers)
        if type(recorder).sample is Recorder.sample
        else (recorder.every, None, recorder.sample)
        for recorder in active
    ]
    k = 0
    stopped = False
    while steps is None or k < steps:
        for every, append, readers in plan:
            if not k % every:
                if append is None:
                    readers()  # the subclass's sample
                else:
                    append(list(map(call, readers)))
        if each_step is not None:
            each_step(fdm)
        k += 1
        for _ in frames:  # stops at the first frame JSBSim says to stop at
            if not step():
                stopped = True
                break
        if stopped or (end_time_sec is not None and fdm.get_sim_time() >= end_time_sec - 1e-9):
            break
    for recorder in active:
        if recorder.final:
            recorder.sample()
    return FlightEnd(k, float(fdm.get_sim_time()), stopped)
