"""The paper's published numbers, loaded from their one home into typed, frozen values.

The numbers live in ``pyicing/data/paper_reference.toml`` with their units and sources
(Lampton & Valasek 2007, the Appendix, Tables 1-3, Eq. 11-12 and 18-21, Section VI).
:func:`paper` reads them once into :class:`Paper`; every table becomes a frozen
dataclass whose fields are the TOML's keys, so a key missing from the file, or one the
code does not know, fails at load with the table's name rather than later as a
``KeyError`` in a report row.

Examples
--------
>>> from pyicing.paper.numbers import paper
>>> paper().table3.airspeed_kts
113.0
>>> paper().case("case1").wing_severity
1.0
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np

Matrix = tuple[tuple[float, ...], ...]


@dataclass(frozen=True)
class AppendixModel:
    """An Appendix flight condition and its linear model (stability axes,
    x = [u ft/s, alpha rad, q rad/s, theta rad], u = [delta_e rad, delta_T]).

    ``alpha_deg``, ``theta_deg`` and ``qbar_psf`` are Table 2's for FC1; the paper
    prints none for FC2 (``None``)."""

    label: str
    airspeed_true_kts: float
    altitude_ft: float
    weight_lbs: float
    cg_fraction_mac: float
    A: Matrix
    B: Matrix
    alpha_deg: float | None = None
    theta_deg: float | None = None
    qbar_psf: float | None = None

    def a_matrix(self) -> np.ndarray:
        """``A`` as a fresh float array."""
        return np.array(self.A, dtype=float)

    def b_matrix(self) -> np.ndarray:
        """``B`` as a fresh float array."""
        return np.array(self.B, dtype=float)


@dataclass(frozen=True)
class Table3:
    """Table 3: the climb trim of cases 1-4 (airspeed read as calibrated, see docs)."""

    label: str
    airspeed_kts: float
    altitude_ft: float
    weight_lbs: float
    cg_fraction_mac: float
    alpha_deg: float
    theta_deg: float
    qbar_psf: float
    rate_of_climb_fpm: float


@dataclass(frozen=True)
class IcingFactors:
    """Table 1's icing factor f_ice of each derivative, and Section VI's drag factor."""

    CZ0: float
    CZalpha: float
    CZq: float
    CZde: float
    Cm0: float
    Cmalpha: float
    Cmq: float
    Cmde: float
    CD: float

    def as_dict(self) -> dict[str, float]:
        """Every factor by derivative name, the drag factor ``CD`` included."""
        return dataclasses.asdict(self)

    def derivatives(self) -> dict[str, float]:
        """The derivative factors of Table 1 (without the drag factor)."""
        return {k: v for k, v in self.as_dict().items() if k != "CD"}


@dataclass(frozen=True)
class Modes:
    """Eq. (11)-(12): the FC1 short period and phugoid as printed."""

    short_period_real: float
    short_period_imag: float
    short_period_wn_rad_sec: float
    short_period_zeta: float
    phugoid_real: float
    phugoid_imag: float
    phugoid_wn_rad_sec: float
    phugoid_zeta: float


@dataclass(frozen=True)
class Buildup:
    """Eq. (18)-(21): the component buildup that splits the ice between wing and tail."""

    wing_area_ft2: float
    htail_area_ft2: float
    qbar_ratio_tail: float
    wing_incidence_deg: float
    CL0_wf: float
    CLalpha_wf_per_rad: float
    tail_to_wing_lift_ratio: float
    CD0_wing_share: float
    CD0_htail_share: float


@dataclass(frozen=True)
class ClimbCase:
    """Section VI's published effects of ice on the Table 3 climb (cases 1 and 2).

    The fields after ``final_climb_rate_after_sec`` are printed for case 1 only."""

    label: str
    wing_severity: float
    tail_severity: float
    alpha_increase_deg: float
    drag_increase: float
    initial_climb_rate_clean_fpm: float
    initial_climb_rate_iced_fpm: float
    altitude_at_700s_iced_ft: float
    altitude_shortfall_ft: float
    altitude_at_700s_clean_ft: float
    final_climb_rate_below_fpm: float
    final_climb_rate_after_sec: float
    iced_trim_alpha_deg: float | None = None
    max_elevator_change_deg: float | None = None
    drag_increase_at_20_percent: float | None = None


@dataclass(frozen=True)
class OvershootCase:
    """Section VI case 3: the fully iced airplane, a nose-up elevator overshoot."""

    label: str
    elevator_overshoot_deg: float
    overshoot_duration_sec: float
    iced_theta_peak_deg: float
    iced_alpha_peak_deg: float
    iced_alpha_peak_over_trim: float
    drag_peak_above_nominal_iced: float
    drag_peak_above_clean: float


@dataclass(frozen=True)
class Verification:
    """Fig. 4: the FC1 elevator singlet, simulation against flight test."""

    label: str
    max_airspeed_difference_percent: float
    max_alpha_difference_percent: float
    altitude_difference_percent: float
    altitude_difference_time_sec: float
    ct_minus_cd_offset: float


@dataclass(frozen=True)
class Paper:
    """Every published number the project uses, one field per TOML table."""

    fc1: AppendixModel
    fc2: AppendixModel
    table3: Table3
    table1: IcingFactors
    modes_fc1: Modes
    buildup: Buildup
    case1: ClimbCase
    case2: ClimbCase
    case3: OvershootCase
    verification: Verification

    def appendix(self, condition: str) -> AppendixModel:
        """The Appendix model of ``condition`` ('FC1' or 'FC2', any case)."""
        key = condition.lower()
        if key not in ("fc1", "fc2"):
            raise ValueError(f"condition must be FC1 or FC2, got {condition!r}")
        return getattr(self, key)

    def case(self, name: str) -> ClimbCase | OvershootCase:
        """A published case by its TOML name ('case1', 'case2' or 'case3')."""
        if name not in ("case1", "case2", "case3"):
            raise ValueError(f"the paper publishes case1, case2 and case3, not {name!r}")
        return getattr(self, name)


def _tuples(value):
    return tuple(_tuples(v) for v in value) if isinstance(value, list) else value


def _valid(kind: str, value) -> bool:
    def number(v) -> bool:
        return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)

    if kind == "str":
        return isinstance(value, str)
    if kind == "Matrix":
        return isinstance(value, list) and all(isinstance(r, list) and all(map(number, r)) for r in value)
    return number(value)  # "float" and "float | None" (a None is never in TOML)


def _build(cls, name: str, table: dict):
    for f in dataclasses.fields(cls):
        if f.name in table and not _valid(f.type, table[f.name]):
            raise ValueError(f"paper_reference.toml [{name}] {f.name} = {table[f.name]!r}: must be a {f.type}")
    known = {f.name for f in dataclasses.fields(cls)}
    unknown, missing = (
        set(table) - known,
        {
            f.name
            for f in dataclasses.fields(cls)
            if f.name not in table and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
        },
    )
    if unknown or missing:
        raise ValueError(
            f"paper_reference.toml [{name}]: unknown keys {sorted(unknown)}, missing keys {sorted(missing)}"
        )
    return cls(**{k: _tuples(v) for k, v in table.items()})


def parse_paper(text: str) -> Paper:
    """A :class:`Paper` from the TOML ``text`` (every table and key checked)."""
    tables = tomllib.loads(text)
    types = {f.name: f.type for f in dataclasses.fields(Paper)}
    if set(tables) != set(types):
        raise ValueError(f"paper_reference.toml: tables {sorted(tables)}, expected {sorted(types)}")
    classes = {f.name: globals()[f.type] for f in dataclasses.fields(Paper)}
    return Paper(**{name: _build(classes[name], name, tables[name]) for name in types})


def reference_text() -> str:
    """The TOML text of the paper's numbers, as shipped with the package."""
    return resources.files("pyicing").joinpath("data/paper_reference.toml").read_text(encoding="utf-8")


@cache
def paper() -> Paper:
    """The paper's numbers (read once; the value is frozen, so sharing it is safe)."""
    return parse_paper(reference_text())
