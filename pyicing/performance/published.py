"""The 208B's published performance: the figures and their conditions, as the package ships them.

The Cessna 208B's Information Manual and Pilot's Operating Handbook publish, for the cargo
version with its underbelly pod at 8750 lb and ISA: the stall speeds (flaps up and full,
power idle), the maximum rate of climb at sea level, the maximum cruise speed at 10,000
and 20,000 ft and the service ceiling. Those figures, with their sources and the
conditions they are for, are in ``pyicing/data/poh_reference.toml``; this module reads
them, every table and key checked (:func:`parse_poh`), into frozen dataclasses
(:func:`poh`). :mod:`pyicing.performance.measure` measures the same quantities on the model.

Examples
--------
>>> from pyicing.performance.published import poh
>>> round(poh().figure("stall_flaps_up").value)
78
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass
from functools import cache
from importlib import resources

FIGURES = (
    "stall_flaps_up",
    "stall_flaps_full",
    "max_rate_of_climb_sea_level",
    "max_cruise_10000_ft",
    "max_cruise_20000_ft",
    "service_ceiling",
)


@dataclass(frozen=True)
class Conditions:
    """The conditions the published figures are for, and the choices made to measure them
    (``pyicing/data/poh_reference.toml``, table ``conditions``, each key with its source).

    Parameters
    ----------
    weight_lbs : float
        The weight every figure is at, lb.
    delta_t_isa_r : float
        Temperature offset from ISA, deg R.
    stall_cg_fraction_mac : float
        The CG the stall speeds are measured at, fraction of the MAC (the forward end).
    performance_cg_fraction_mac : float
        The CG the climb, cruise and ceiling figures are measured at, fraction of the MAC.
    propeller_rpm : float
        The propeller speed of the climb and maximum-cruise figures, rpm.
    max_climb_itt_c, max_cruise_itt_c : float
        The engine's ITT limits in maximum climb and maximum cruise, deg C.
    cruise_power_fraction : float
        Maximum cruise power over the model's ITT-limited power (a choice, not published).
    service_ceiling_rate_fpm : float
        The maximum rate of climb that defines the service ceiling, ft/min.
    """

    weight_lbs: float
    delta_t_isa_r: float
    stall_cg_fraction_mac: float
    performance_cg_fraction_mac: float
    propeller_rpm: float
    max_climb_itt_c: float
    max_cruise_itt_c: float
    cruise_power_fraction: float
    service_ceiling_rate_fpm: float


@dataclass(frozen=True)
class PublishedFigure:
    """One published figure: its value and unit as printed, the condition it is published
    for, its source, and the resolution it is printed to.

    Parameters
    ----------
    key : str
        The figure's name, one of :data:`FIGURES` (its TOML table).
    label : str
        The figure's description, for tables.
    value : float
        The published value, in ``unit``.
    unit : str
        Its unit as printed (KCAS, ft/min, KTAS, ft).
    condition : str
        The condition it is published for.
    source : str
        Where it is published.
    resolution : float
        The step it is printed to, in ``unit``.
    """

    key: str
    label: str
    value: float
    unit: str
    condition: str
    source: str
    resolution: float


@dataclass(frozen=True)
class POH:
    """The published performance (:func:`poh`).

    Parameters
    ----------
    conditions : Conditions
        The conditions the figures are for.
    figures : tuple of PublishedFigure
        The figures, in the order of :data:`FIGURES`.
    """

    conditions: Conditions
    figures: tuple[PublishedFigure, ...]

    def figure(self, key: str) -> PublishedFigure:
        """The published figure ``key`` (one of :data:`FIGURES`).

        Parameters
        ----------
        key : str
            The figure's name (another is a ValueError).

        Returns
        -------
        PublishedFigure
            The figure.
        """
        for f in self.figures:
            if f.key == key:
                return f
        raise ValueError(f"no published figure {key!r}; known: {', '.join(FIGURES)}")


def _checked(cls, name: str, table: dict, extra: dict | None = None):
    fields = {f.name: f for f in dataclasses.fields(cls)}
    given = {**table, **(extra or {})}
    unknown, missing = set(given) - set(fields), set(fields) - set(given)
    if unknown or missing:
        raise ValueError(f"poh_reference.toml [{name}]: unknown keys {sorted(unknown)}, missing keys {sorted(missing)}")
    for key, value in table.items():
        if fields[key].type == "float":
            if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
                raise ValueError(f"poh_reference.toml [{name}] {key} = {value!r}: must be a number")
            given[key] = float(value)
        elif not isinstance(value, str):
            raise ValueError(f"poh_reference.toml [{name}] {key} = {value!r}: must be a string")
    return cls(**given)


def parse_poh(text: str) -> POH:
    """A :class:`POH` from the TOML ``text`` (every table and key checked).

    Parameters
    ----------
    text : str
        TOML text with a ``conditions`` table and one table per figure of :data:`FIGURES`.

    Returns
    -------
    POH
        The conditions and figures, frozen.

    Raises
    ------
    ValueError
        If a table or key is missing or unknown, or a value is not a finite number or a
        string as its field asks.
    """
    tables = tomllib.loads(text)
    expected = {"conditions", *FIGURES}
    if set(tables) != expected:
        raise ValueError(f"poh_reference.toml: tables {sorted(tables)}, expected {sorted(expected)}")
    figures = tuple(_checked(PublishedFigure, key, tables[key], {"key": key}) for key in FIGURES)
    return POH(_checked(Conditions, "conditions", tables["conditions"]), figures)


def reference_text() -> str:
    """The TOML text of the published performance, as shipped with the package.

    Returns
    -------
    str
        The text of ``pyicing/data/poh_reference.toml``.
    """
    return resources.files("pyicing").joinpath("data/poh_reference.toml").read_text(encoding="utf-8")


@cache
def poh() -> POH:
    """The published performance (read once; the value is frozen)."""
    return parse_poh(reference_text())
