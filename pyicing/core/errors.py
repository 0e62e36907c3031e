"""Exceptions raised by pyicing, each under the standard exception it refines, the exit
codes of the command line, and :func:`finite`, the one check of a number argument."""

from __future__ import annotations


class PyicingError(Exception):
    """Base class of every pyicing error."""


class UnknownPropertyError(PyicingError, KeyError):
    """A property name the model (or pyicing's catalog) does not define.

    JSBSim silently creates any property written to it, so a misspelt name would be a
    silent no-op; pyicing refuses it instead.
    """

    def __str__(self) -> str:  # KeyError quotes its argument; keep the message readable
        return str(self.args[0]) if self.args else ""


class ModelLoadError(PyicingError, RuntimeError):
    """JSBSim could not load the aircraft."""


class LoadingError(PyicingError, ValueError):
    """A weight or CG the airplane cannot be loaded to."""


class TrimError(PyicingError, RuntimeError):
    """Trim did not converge. Carries the condition asked for and the final residuals.

    Parameters
    ----------
    message : str
        What failed, as ``str(error)`` gives it.
    condition : dict
        The trim condition asked for (copied, as ``condition``).
    residuals : dict
        The residuals left at the last iterate (copied, as ``residuals``).
    """

    def __init__(self, message: str, condition: dict, residuals: dict):
        super().__init__(message)
        self.condition = dict(condition)
        self.residuals = dict(residuals)

    def __reduce__(self):  # a study's worker process sends it back pickled
        return (type(self), (str(self), self.condition, self.residuals))


class DivergenceError(PyicingError, RuntimeError):
    """A run produced NaN or infinite values. Carries the first time at which it did.

    Parameters
    ----------
    message : str
        What diverged, as ``str(error)`` gives it.
    time_sec : float
        The simulation time of the first non-finite value, seconds (as ``time_sec``).
    """

    def __init__(self, message: str, time_sec: float):
        super().__init__(message)
        self.time_sec = time_sec

    def __reduce__(self):
        return (type(self), (str(self), self.time_sec))


class ReadOnlyPropertyError(PyicingError, ValueError):
    """A write to a property the model computes (an output, or a directory node).

    JSBSim accepts the write and overwrites it on the next step, so the run would be
    the unwritten one; pyicing refuses it and names the input that controls it.
    """


class OutOfBoundsError(PyicingError, ValueError):
    """A value outside the bounds the property catalog gives for an input."""


class EnvelopeError(PyicingError, RuntimeError):
    """A run left the range where the model's aerodynamic data mean something (raised
    only when asked, e.g. ``strict=True`` or ``--strict``; otherwise it is flagged).

    Parameters
    ----------
    message : str
        Which limit was passed, as ``str(error)`` gives it.
    time_sec : float
        The simulation time at which it was, seconds (as ``time_sec``).
    status : str
        The run's worst status, ``departed``, ``diverged`` or ``failed``
        (:data:`pyicing.jsbsim.envelope.STATUSES`; as ``status``).
    """

    def __init__(self, message: str, time_sec: float, status: str):
        super().__init__(message)
        self.time_sec = time_sec
        self.status = status

    def __reduce__(self):
        return (type(self), (str(self), self.time_sec, self.status))


class OutputError(PyicingError, OSError):
    """A result could not be written where asked, or the file read back is not this run's."""


class StoreError(PyicingError, RuntimeError):
    """A study store holds results of another study or model, or cannot be used."""


# Exit codes of the command line: 0 success, 1 a computation that failed, 2 a usage error,
# 130 interrupted.
EXIT_OK = 0
EXIT_COMPUTATION = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it (Ctrl-C; a study store resumes)
COMPUTATION_ERRORS = (TrimError, DivergenceError, EnvelopeError)


class EnvelopeWarning(UserWarning):
    """A run left the model's envelope (flagged, not raised: pass ``strict=True`` to raise)."""
