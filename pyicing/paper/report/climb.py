"""Section: the Table 3 climbs of cases 1 and 2, clean and iced (rates of climb, altitudes,
airspeed hold, elevator)."""

from __future__ import annotations

from .. import conditions
from ..cases import CASES
from ..metrics import FINAL_AFTER_SEC, INITIAL_WINDOW_SEC
from ..numbers import paper
from . import drag_climb, trims
from .rows import Row, case_runs, elevator_change_deg, final_roc_fpm, initial_roc_fpm

AIRSPEED_DEVIATION_BOUND_KTS = 5.0  # a target of the reproduction (targets.py judges it)
CLIMB_CASES = (("case1", "case 1"), ("case2", "case 2"))


def _climb_sec() -> float:
    return CASES["case1-clean"].duration_sec


def _final_window_text() -> str:
    return f"mean over {FINAL_AFTER_SEC:.0f}-{_climb_sec():.0f} s"


def rows(results: dict) -> list[Row]:
    """Every row of cases 1-2, in the report's order (a quick run leaves out the end of
    the climb).

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    list of Row
        The clean climb's, the airspeed holds', the elevator changes', each iced case's
        and the 20 % iced trim's rows.
    """
    ref = paper()
    js, lt = results["jsbsim"], results["lti"]
    clean_js, clean_lti = js["case1-clean"], lt["case1-clean"]
    climb_sec = _climb_sec()
    out: list[Row] = []
    if not results["quick"]:
        out.append(
            Row(
                f"clean altitude at {climb_sec:.0f} s",
                "ft",
                ref.case1.altitude_at_700s_clean_ft,
                float(clean_js["altitude_ft"].iloc[-1]),
                float(clean_lti["altitude_ft"].iloc[-1]),
                f"paper: 15,940 + 310; its climb rate falls to < 10 ft/min by {FINAL_AFTER_SEC:.0f} s, ours does not",
                row_id="clean.altitude_end",
            )
        )
        out.append(
            Row(
                f"clean rate of climb after {FINAL_AFTER_SEC:.0f} s",
                "ft/min",
                ref.case1.final_climb_rate_below_fpm,
                final_roc_fpm(clean_js),
                final_roc_fpm(clean_lti),
                f"paper: below {ref.case1.final_climb_rate_below_fpm:g}; {_final_window_text()}",
                row_id="clean.final_rate_of_climb",
            )
        )
    speed_kts = conditions.condition("table3").airspeed_kts
    for name in ("case1-clean", "case1-iced", "case2-iced"):
        out.append(
            Row(
                f"{name} largest airspeed deviation from {speed_kts:g} KCAS",
                "kn",
                None,
                float((js[name]["calibrated_airspeed_kts"] - speed_kts).abs().max()),
                float((lt[name]["calibrated_airspeed_kts"] - speed_kts).abs().max()),
                f"paper: held near {speed_kts:g} kn; target < {AIRSPEED_DEVIATION_BOUND_KTS:g}",
                row_id=f"{name}.airspeed_deviation",
            )
        )
    for name in ("case1-clean", "case1-iced"):
        out.append(
            Row(
                f"{name} largest elevator change in the climb",
                "deg",
                ref.case1.max_elevator_change_deg,
                elevator_change_deg(js[name]),
                elevator_change_deg(lt[name]),
                "Fig. 5; the LTI's iced airplane starts at the clean trim and retrims",
                row_id=f"{name}.elevator_change",
            )
        )
    for case_key, label in CLIMB_CASES:
        out += _case_rows(results, case_key, label)
    if not results["quick"]:
        # The paper's comparison: the iced airplane flown with the clean one's elevator.
        replay = js["case1-iced-replay"]
        out.append(
            Row(
                f"case 1 altitude shortfall at {climb_sec:.0f} s, iced flown with the clean elevator history",
                "ft",
                ref.case1.altitude_shortfall_ft,
                float(clean_js["altitude_ft"].iloc[-1] - replay["altitude_ft"].iloc[-1]),
                None,
                "JSBSim; with its own pilot corrections: case 1 altitude shortfall row",
                row_id="case1.altitude_shortfall_replay",
            )
        )
    out.append(trims.twenty_percent_row(results))
    return out


def _case_rows(results: dict, case_key: str, label: str) -> list[Row]:
    """One iced case's climb rows, its trims' and the climb its drag increase costs."""
    c, clean_js, clean_lti, ij, il = case_runs(results, case_key)
    climb_sec = _climb_sec()
    lo, hi = INITIAL_WINDOW_SEC
    out: list[Row] = []
    if case_key == "case1":
        out.append(
            Row(
                "clean initial rate of climb",
                "ft/min",
                c.initial_climb_rate_clean_fpm,
                initial_roc_fpm(clean_js),
                initial_roc_fpm(clean_lti),
                f"mean over {lo:.0f}-{hi:.0f} s; JSBSim is trimmed to {conditions.PAPER_CLIMB_RATE_FPM:.0f} at t = 0 "
                "(the paper-climb power lever)",
                row_id="clean.initial_rate_of_climb",
            )
        )
    out.append(
        Row(
            f"{label} iced initial rate of climb",
            "ft/min",
            c.initial_climb_rate_iced_fpm,
            initial_roc_fpm(ij),
            initial_roc_fpm(il),
            "same power lever as clean",
            row_id=f"{case_key}.iced_initial_rate_of_climb",
        )
    )
    paper_loss = c.initial_climb_rate_clean_fpm - c.initial_climb_rate_iced_fpm
    settled = ""
    if not results["quick"]:
        # The LTI's iced airplane starts at the clean trim and settles within about
        # 100 s, so its initial loss is read while it settles: say what it settles to.
        settled = (
            f"; settled ({FINAL_AFTER_SEC:.0f}-{climb_sec:.0f} s) the LTI loses "
            f"{final_roc_fpm(clean_lti) - final_roc_fpm(il):.0f}"
        )
    out.append(
        Row(
            f"{label} initial rate-of-climb loss",
            "ft/min",
            paper_loss,
            initial_roc_fpm(clean_js) - initial_roc_fpm(ij),
            initial_roc_fpm(clean_lti) - initial_roc_fpm(il),
            f"LTI: the drag increase not a force, as in the paper's method ({drag_climb.SEE})" + settled,
            row_id=f"{case_key}.initial_rate_of_climb_loss",
        )
    )
    out.append(
        Row(
            f"{label} initial rate-of-climb loss, LTI with the drag increase as a force",
            "ft/min",
            paper_loss,
            None,
            initial_roc_fpm(clean_lti) - initial_roc_fpm(results["lti_drag_force"][f"{case_key}-iced"]),
            f"energy-consistent, like the JSBSim model; {drag_climb.SEE}",
            row_id=f"{case_key}.initial_rate_of_climb_loss_drag_force",
        )
    )
    if not results["quick"]:
        out += _shortfall_rows(results, case_key, label)
    out += trims.case_rows(results, case_key, label)
    if not results["quick"]:
        out.append(
            Row(
                f"{label} iced rate of climb after {FINAL_AFTER_SEC:.0f} s",
                "ft/min",
                c.final_climb_rate_below_fpm,
                final_roc_fpm(ij),
                final_roc_fpm(il),
                f"paper: below {c.final_climb_rate_below_fpm:g}; {_final_window_text()}",
                row_id=f"{case_key}.iced_final_rate_of_climb",
            )
        )
    out.append(drag_climb.cost_row(results, case_key, label))
    return out


def _shortfall_rows(results: dict, case_key: str, label: str) -> list[Row]:
    """The iced altitude at the end of the climb and its shortfall, flown and scaled."""
    ref = paper()
    c, clean_js, clean_lti, ij, il = case_runs(results, case_key)
    climb_sec = _climb_sec()
    # The paper's own climb: 210 ft/min at first, 1,250 ft in 700 s, < 10 ft/min at the
    # end. A loss that shrinks with the climb rate, as the paper's do, costs (initial
    # loss) x (climb gained / initial rate); a constant one x 700 s.
    paper_clean_gain = c.altitude_at_700s_clean_ft - ref.table3.altitude_ft
    scale_min = paper_clean_gain / c.initial_climb_rate_clean_fpm
    return [
        Row(
            f"{label} iced altitude at {climb_sec:.0f} s",
            "ft",
            c.altitude_at_700s_iced_ft,
            float(ij["altitude_ft"].iloc[-1]),
            float(il["altitude_ft"].iloc[-1]),
            row_id=f"{case_key}.iced_altitude_end",
        ),
        Row(
            f"{label} altitude shortfall at {climb_sec:.0f} s",
            "ft",
            c.altitude_shortfall_ft,
            float(clean_js["altitude_ft"].iloc[-1] - ij["altitude_ft"].iloc[-1]),
            float(clean_lti["altitude_ft"].iloc[-1] - il["altitude_ft"].iloc[-1]),
            row_id=f"{case_key}.altitude_shortfall",
        ),
        Row(
            f"{label} altitude shortfall, initial loss shrinking like the paper's climb rate",
            "ft",
            c.altitude_shortfall_ft,
            (initial_roc_fpm(clean_js) - initial_roc_fpm(ij)) * scale_min,
            (initial_roc_fpm(clean_lti) - initial_roc_fpm(il)) * scale_min,
            f"initial loss x {scale_min:.2f} min (the paper's climb gain / initial rate): what each model's "
            "loss gives in the paper's decaying climb, not a simulation",
            row_id=f"{case_key}.altitude_shortfall_scaled",
        ),
    ]
