"""The issue's targets, each keyed by the row id it judges (not by the row's label, so a
reworded row keeps its target)."""

from __future__ import annotations

from dataclasses import dataclass

from .climb import AIRSPEED_DEVIATION_BOUND_KTS
from .drag_climb import ENERGY_BALANCE_BOUND, ENERGY_BALANCE_CASES
from .rows import Row
from .singlet import NRMS_BOUND, NRMS_BOUND_U


@dataclass(frozen=True)
class Target:
    """A target of the reproduction: a report row's figure against a bound."""

    quantity: str  # the row's label, as the report shows it
    side: str  # "jsbsim" or "lti"
    goal: str  # as the issue states it
    met: bool
    value: float
    row_id: str


@dataclass(frozen=True)
class Goal:
    """A bound on a row's figure: within a fraction or an amount of the paper's, or below."""

    row_id: str
    side: str
    relative: float | None = None
    absolute: float | None = None
    upper: float | None = None


def _within(value: float, paper: float, tolerance: float, relative: bool) -> bool:
    return abs(value - paper) <= (tolerance * abs(paper) if relative else tolerance)


GOALS: tuple[Goal, ...] = (
    Goal("clean.initial_rate_of_climb", "lti", relative=0.15),
    Goal("case1.initial_rate_of_climb_loss", "lti", absolute=15.0),
    Goal("case2.initial_rate_of_climb_loss", "lti", absolute=15.0),
    Goal("case1.altitude_shortfall", "lti", relative=0.30),
    Goal("case2.altitude_shortfall", "lti", relative=0.30),
    Goal("case1.drag_increase", "lti", relative=0.15),
    Goal("case2.drag_increase", "lti", relative=0.15),
    Goal("case1.trim_alpha_increase", "lti", absolute=0.15),
    Goal("case2.trim_alpha_increase", "lti", absolute=0.15),
    Goal("case3.iced_theta_peak", "lti", absolute=1.5),
    Goal("clean.initial_rate_of_climb", "jsbsim", relative=0.15),
    *(
        Goal(f"{name}.airspeed_deviation", "jsbsim", upper=AIRSPEED_DEVIATION_BOUND_KTS)
        for name in ("case1-clean", "case1-iced", "case2-iced")
    ),
    Goal("case1.trim_alpha_increase", "jsbsim", absolute=0.15),
    Goal("case2.trim_alpha_increase", "jsbsim", absolute=0.15),
    Goal("case3.iced_theta_peak", "jsbsim", absolute=1.5),
    *(Goal(f"{name}.energy_balance", "jsbsim", upper=ENERGY_BALANCE_BOUND) for name in ENERGY_BALANCE_CASES),
    Goal("singlet.nrms.alpha", "jsbsim", upper=NRMS_BOUND),
    Goal("singlet.nrms.q", "jsbsim", upper=NRMS_BOUND),
    Goal("singlet.nrms.theta", "jsbsim", upper=NRMS_BOUND),
    Goal("singlet.nrms.u", "jsbsim", upper=NRMS_BOUND_U),
)
# Case 3's condition that the iced response is the larger: its own target.
ICED_LARGER_ROW_ID = "case3.theta_peak_iced_minus_clean"
TARGET_ROW_IDS = frozenset(g.row_id for g in GOALS) | {ICED_LARGER_ROW_ID}


def targets(rows: list[Row]) -> list[Target]:
    """The issue's targets, each judged on the report's figure (rows a quick run lacks
    are left out). The iced-larger condition of case 3 is its own target."""
    by_id = {r.row_id: r for r in rows}
    out = []
    for g in GOALS:
        row = by_id.get(g.row_id)
        value = None if row is None else getattr(row, g.side)
        if value is None:
            continue
        if g.upper is not None:
            goal, met = f"< {g.upper:g}", value < g.upper
        elif g.relative is not None:
            goal, met = f"{row.paper:g} within {g.relative * 100:.0f} %", _within(value, row.paper, g.relative, True)
        else:
            goal, met = f"{row.paper:g} within {g.absolute:g}", _within(value, row.paper, g.absolute, False)
        out.append(Target(row.quantity, g.side, goal, met, value, g.row_id))
    larger = by_id.get(ICED_LARGER_ROW_ID)
    if larger is not None:
        out.append(
            Target(larger.quantity, "jsbsim", "> 0 (iced larger)", larger.jsbsim > 0.0, larger.jsbsim, larger.row_id)
        )
    return out
