"""Icing effects on the dynamic response and climb of a Cessna 208B.

pyicing is a JSBSim model of the Cessna 208B Super Cargomaster with per-surface airframe
ice, and a thin Python layer that loads it, trims it, linearizes it, flies the maneuvers
of Lampton & Valasek (2007) [1]_ and compares them with the paper. The airplane, ice
included, is the JSBSim XML; Python sets properties, runs JSBSim and reads it back.

The names most work starts from are here, each loaded when first used (importing
``pyicing`` loads nothing else): :class:`C208B`, :class:`Icing` (with :class:`Ramp` and
:class:`Boots`), :class:`TrimRequest` (the paper's: :func:`condition`) and :func:`trim`, :func:`linearize`,
:func:`longitudinal_modes`, :class:`PilotInput` and :class:`ElevatorTable`,
:func:`simulate`, and :func:`run_case` with :data:`CASES`. The rest is in the rooms:
``pyicing.core``, ``pyicing.jsbsim``, ``pyicing.flight``, ``pyicing.paper``,
``pyicing.performance``, ``pyicing.studies``, ``pyicing.identify``,
``pyicing.flightgear`` and ``pyicing.cli`` (docs/architecture.md).

Attributes
----------
__version__ : str
    The installed distribution's version (``"0+unknown"`` for a source tree that was
    never installed).

See Also
--------
pyicing.jsbsim.model : The JSBSim model, with checked property writes.
pyicing.flight.trim : Trim at one of the paper's conditions or any other.
pyicing.flight.linearize : Linear models about a trim; :mod:`pyicing.flight.modal` gives their modes.
pyicing.paper.cases : The paper's maneuvers; :mod:`pyicing.jsbsim.runs` flies any JSBSim script.
pyicing.studies : Severity maps and overcontrol envelopes.
pyicing.paper.report : The reproduction of the paper (``pyicing reproduce``).

References
----------
.. [1] A. Lampton and J. Valasek, "Prediction of Icing Effects on the Dynamic Response
   of Light Airplanes", Journal of Guidance, Control, and Dynamics 30(3), 2007,
   pp. 722-732, doi:10.2514/1.25687.
"""

from importlib import metadata

# Read here rather than from pyicing.core.provenance, which imports jsbsim: importing the
# package must stay free of that cost.
try:
    __version__ = metadata.version("pyicing")
except metadata.PackageNotFoundError:  # a source tree that was never installed
    __version__ = "0+unknown"

# The curated namespace: each name and the module that defines it (its one home). Loaded
# on first use (PEP 562), so that ``import pyicing`` stays free of JSBSim and SciPy.
_EXPORTS = {
    "C208B": "pyicing.jsbsim.model",
    "Icing": "pyicing.flight.icing",
    "Ramp": "pyicing.flight.icing",
    "Boots": "pyicing.flight.icing",
    "TrimRequest": "pyicing.flight.trim",
    "condition": "pyicing.paper.conditions",
    "trim": "pyicing.flight.trim",
    "linearize": "pyicing.flight.linearize",
    "longitudinal_modes": "pyicing.flight.modal",
    "PilotInput": "pyicing.flight.inputs",
    "ElevatorTable": "pyicing.flight.inputs",
    "simulate": "pyicing.flight.simulate",
    "run_case": "pyicing.paper.cases",
    "CASES": "pyicing.paper.cases",
}
__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str):
    if name in _EXPORTS:
        from importlib import import_module

        value = getattr(import_module(_EXPORTS[name]), name)
        globals()[name] = value  # looked up once
        return value
    raise AttributeError(f"module 'pyicing' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *_EXPORTS})
