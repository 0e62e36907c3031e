"""The reproduction's targets, each keyed by the row id it judges (not by the row's label,
so a reworded row keeps its target), and the report's summary of them.

A target bounds one model's figure of a row: within a fraction or an amount of the
paper's value, or below or above a bound where the paper gives no number. The bounds are
the reproduction's acceptance targets (:data:`GOALS`); the paper's values are the rows'
(from ``pyicing/data/paper_reference.toml``). :data:`SOURCES` says where each row's
published value or bound comes from, :data:`MISSED_BECAUSE` why a missed one is missed
(one line; the report's notes and docs/results.md give the numbers).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

from .climb import AIRSPEED_DEVIATION_BOUND_KTS
from .drag_climb import ENERGY_BALANCE_BOUND, ENERGY_BALANCE_CASES, SEE
from .rows import Row
from .singlet import NRMS_BOUND, NRMS_BOUND_U

SIDES = ("jsbsim", "lti")
SIDE_LABELS = MappingProxyType({"jsbsim": "JSBSim", "lti": "LTI"})


@dataclass(frozen=True)
class Target:
    """A target of the reproduction: a report row's figure against a bound.

    Parameters
    ----------
    quantity : str
        The row's label, as the report shows it.
    side : str
        "jsbsim" or "lti".
    goal : str
        The bound, with the paper's value where it has one.
    met : bool
        Whether the figure is within the bound.
    value : float
        The model's figure.
    row_id : str
        The judged row's identifier.
    paper : float or None
        The row's published value (None for a bound without one).
    bound : str
        The bound alone, e.g. "+/-15 %", "+/-0.15 deg", "< 5 kn".
    """

    quantity: str  # the row's label, as the report shows it
    side: str  # "jsbsim" or "lti"
    goal: str  # the bound, with the paper's value where it has one
    met: bool
    value: float
    row_id: str
    paper: float | None = None  # the row's published value (None for a bound without one)
    bound: str = ""  # the bound alone, e.g. "+/-15 %", "+/-0.15 deg", "< 5 kn"


@dataclass(frozen=True)
class Goal:
    """A bound on a row's figure: within a fraction or an amount of the paper's, or below
    ``upper``, or above ``lower``.

    The first of ``upper``, ``lower``, ``relative`` that is set is the bound, else
    ``absolute``.

    Parameters
    ----------
    row_id : str
        The judged row's identifier.
    side : str
        The model judged, "jsbsim" or "lti".
    relative : float or None
        Within this fraction of the paper's value.
    absolute : float or None
        Within this amount of the paper's value, in the row's unit.
    upper : float or None
        Below this bound, in the row's unit.
    lower : float or None
        Above this bound, in the row's unit.
    """

    row_id: str
    side: str
    relative: float | None = None
    absolute: float | None = None
    upper: float | None = None
    lower: float | None = None


def _within(value: float, paper: float, tolerance: float, relative: bool) -> bool:
    return abs(value - paper) <= (tolerance * abs(paper) if relative else tolerance)


AIRSPEED_HELD_CASES = ("case1-clean", "case1-iced", "case2-iced")  # the climbs whose speed hold is judged
# Case 3's condition that the iced response is the larger: its own target.
ICED_LARGER_ROW_ID = "case3.theta_peak_iced_minus_clean"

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
    *(Goal(f"{name}.airspeed_deviation", "jsbsim", upper=AIRSPEED_DEVIATION_BOUND_KTS) for name in AIRSPEED_HELD_CASES),
    Goal("case1.trim_alpha_increase", "jsbsim", absolute=0.15),
    Goal("case2.trim_alpha_increase", "jsbsim", absolute=0.15),
    Goal("case3.iced_theta_peak", "jsbsim", absolute=1.5),
    *(Goal(f"{name}.energy_balance", "jsbsim", upper=ENERGY_BALANCE_BOUND) for name in ENERGY_BALANCE_CASES),
    Goal("singlet.nrms.alpha", "jsbsim", upper=NRMS_BOUND),
    Goal("singlet.nrms.q", "jsbsim", upper=NRMS_BOUND),
    Goal("singlet.nrms.theta", "jsbsim", upper=NRMS_BOUND),
    Goal("singlet.nrms.u", "jsbsim", upper=NRMS_BOUND_U),
    Goal(ICED_LARGER_ROW_ID, "jsbsim", lower=0.0),
)
TARGET_ROW_IDS = frozenset(g.row_id for g in GOALS)

_CASE3_MISSED = "Table 1's elevator loss (notes)"
# Where each judged row's published value, or its bound, comes from (the row names its case).
SOURCES = MappingProxyType(
    {
        **dict.fromkeys(
            (
                "clean.initial_rate_of_climb",
                *(
                    f"{case}.{what}"
                    for case in ("case1", "case2")
                    for what in (
                        "initial_rate_of_climb_loss",
                        "altitude_shortfall",
                        "drag_increase",
                        "trim_alpha_increase",
                    )
                ),
                "case3.iced_theta_peak",
            ),
            "Sec. VI",
        ),
        **{f"{n}.airspeed_deviation": "Table 3 speed held" for n in AIRSPEED_HELD_CASES},
        **{f"{n}.energy_balance": "energy conservation" for n in ENERGY_BALANCE_CASES},
        **{f"singlet.nrms.{s}": "vs the Appendix model" for s in ("alpha", "q", "theta", "u")},
        ICED_LARGER_ROW_ID: "Sec. VI: iced larger",
    }
)
# Why a target is missed, for those the model misses (a few words each; the notes explain).
MISSED_BECAUSE = MappingProxyType(
    {
        **{f"{c}.altitude_shortfall": "our climbs do not slow (notes)" for c in ("case1", "case2")},
        **{f"{c}.drag_increase": SEE for c in ("case1", "case2")},
        "case3.iced_theta_peak": _CASE3_MISSED,
        ICED_LARGER_ROW_ID: _CASE3_MISSED,
        **{f"singlet.nrms.{s}": "Appendix M_u (notes)" for s in ("theta", "u")},
    }
)


def _judge(g: Goal, row: Row, value: float) -> tuple[str, str, bool]:
    """(goal with the paper's value, the bound alone, met) of ``value`` against ``g``."""
    unit = "" if row.unit == "-" else f" {row.unit}"
    if g.upper is not None:
        return f"< {g.upper:g}", f"< {g.upper:g}{unit}", value < g.upper
    if g.lower is not None:
        return f"> {g.lower:g}", f"> {g.lower:g}{unit}", value > g.lower
    if g.relative is not None:
        pct = f"{g.relative * 100:.0f} %"
        return f"{row.paper:g} within {pct}", f"+/-{pct}", _within(value, row.paper, g.relative, True)
    return (
        f"{row.paper:g} within {g.absolute:g}",
        f"+/-{g.absolute:g}{unit}",
        _within(value, row.paper, g.absolute, False),
    )


def targets(rows: list[Row]) -> list[Target]:
    """The reproduction's targets, each judged on the report's figure (rows a quick run
    lacks are left out), in the order of :data:`GOALS`.

    Parameters
    ----------
    rows : list of Row
        The report's rows (:func:`pyicing.paper.report.metrics`).

    Returns
    -------
    list of Target
        One per goal whose row and model figure are present.
    """
    by_id = {r.row_id: r for r in rows}
    out = []
    for g in GOALS:
        row = by_id.get(g.row_id)
        value = None if row is None else getattr(row, g.side)
        if value is None:
            continue
        goal, bound, met = _judge(g, row, value)
        out.append(Target(row.quantity, g.side, goal, met, value, g.row_id, row.paper, bound))
    return out


@dataclass(frozen=True)
class SummaryRow:
    """One judged row of the report's summary: the row, each model's target on it (None
    where that model has none) and a line saying the bound, its source and, if missed, why.

    Parameters
    ----------
    row : Row
        The judged row.
    jsbsim, lti : Target or None
        Each model's target on the row (None where that model has none).
    why : str
        The bound, its source and, if missed, why.
    """

    row: Row
    jsbsim: Target | None
    lti: Target | None
    why: str

    def target(self, side: str) -> Target | None:
        """The target of one model.

        Parameters
        ----------
        side : str
            "jsbsim" or "lti".

        Returns
        -------
        Target or None
            That model's target on the row, None if it has none.
        """
        return getattr(self, side)


def summary(rows: list[Row], judged: list[Target]) -> list[SummaryRow]:
    """The report's summary of the targets.

    Parameters
    ----------
    rows : list of Row
        The report's rows (:func:`pyicing.paper.report.metrics`), in its order.
    judged : list of Target
        :func:`targets` of ``rows``.

    Returns
    -------
    list of SummaryRow
        One per row that has a target, in the report's row order.
    """
    by_row: dict[str, dict[str, Target]] = {}
    for t in judged:
        by_row.setdefault(t.row_id, {})[t.side] = t
    out = []
    for row in rows:
        sides = by_row.get(row.row_id)
        if not sides:
            continue
        bounds = {t.bound for t in sides.values()}
        if len(bounds) == 1:
            bound = bounds.pop()
        else:
            bound = ", ".join(f"{SIDE_LABELS[s]} {sides[s].bound}" for s in SIDES if s in sides)
        why = f"{bound}; {SOURCES.get(row.row_id, 'no source recorded')}"
        if not all(t.met for t in sides.values()):
            why += f"; missed: {MISSED_BECAUSE.get(row.row_id, 'not explained')}"
        out.append(SummaryRow(row, sides.get("jsbsim"), sides.get("lti"), why))
    return out


def verdict(judged: list[Target]) -> str:
    """The verdict line's text: how many of ``judged`` are met, in all and per model.

    Parameters
    ----------
    judged : list of Target
        :func:`targets` of the report's rows.

    Returns
    -------
    str
        E.g. ``"16 of 25 targets met (JSBSim 11 of 15, LTI 5 of 10)"``.
    """
    parts = []
    for side in SIDES:
        mine = [t for t in judged if t.side == side]
        parts.append(f"{SIDE_LABELS[side]} {sum(t.met for t in mine)} of {len(mine)}")
    return f"{sum(t.met for t in judged)} of {len(judged)} targets met ({', '.join(parts)})"
