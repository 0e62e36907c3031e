"""Exceptions raised by pyicing, each under the standard exception it refines."""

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
    """Trim did not converge. Carries the condition asked for and the final residuals."""

    def __init__(self, message: str, condition: dict, residuals: dict):
        super().__init__(message)
        self.condition = dict(condition)
        self.residuals = dict(residuals)


class DivergenceError(PyicingError, RuntimeError):
    """A run produced NaN or infinite values. Carries the first time at which it did."""

    def __init__(self, message: str, time_sec: float):
        super().__init__(message)
        self.time_sec = time_sec
