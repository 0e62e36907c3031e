"""`pyicing reproduce`: every published number of the paper beside the JSBSim model's and
the LTI reference's, with figures and CSVs."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; no display
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from . import conditions, lti
from .cases import CASES, run_case, trim_case
from .icing import Icing
from .linearize import linearize
from .modal import longitudinal_modes
from .model import C208B
from .paper import load_paper_reference
from .trim import trim

G = 32.174
KTS_TO_FPS = 1.6878099
INITIAL_WINDOW_SEC = (30.0, 60.0)  # "initial rate of climb": mean over this window


@dataclass(frozen=True)
class Row:
    quantity: str
    unit: str
    paper: float | None
    jsbsim: float | None
    lti: float | None
    note: str = ""


def _fmt(v: float | None, digits: int = 3) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.{digits}g}" if abs(v) < 1000 else f"{v:.0f}"


def _cell(text: str) -> str:
    """Text for a Markdown table cell: a bar would end the cell."""
    return text.replace("|", "\\|")


def _initial_roc_fpm(d: pd.DataFrame) -> float:
    lo, hi = INITIAL_WINDOW_SEC
    window = d[(d["time_sec"] >= lo) & (d["time_sec"] <= hi)]
    if window.empty:  # a shortened run
        window = d.tail(1)
    return float(window["rate_of_climb_fps"].mean() * 60.0)


def _final_roc_fpm(d: pd.DataFrame) -> float:
    return float(d[d["time_sec"] >= 690.0 - 1e-9]["rate_of_climb_fps"].mean() * 60.0)


def _elevator_change_deg(d: pd.DataFrame) -> float:
    e = d["pilot_elevator_deg"]
    return float((e - e.iloc[0]).abs().max())


def _climb_cost_fpm(delta_cd: float, cond: lti.LinearCondition) -> float:
    """Rate of climb a drag-coefficient increase costs at ``cond`` (its speed, dynamic
    pressure and weight): dCD qbar S V / W."""
    weight = cond.mass_slug * G
    return delta_cd * cond.qbar_psf * lti.WING_AREA_FT2 * cond.true_airspeed_fps / weight * 60.0


def _verification_rows(paper: dict, s_js: pd.DataFrame, s_lti: pd.DataFrame) -> list[Row]:
    """Fig. 4's simulation-against-flight-test figures. The flight test is not public, so
    the JSBSim column holds the same measure of JSBSim against the LTI reference."""
    n = min(len(s_js), len(s_lti))
    a, b = s_js.iloc[:n], s_lti.iloc[:n]
    note = "paper: its simulation vs flight test (not public); here JSBSim vs the LTI reference"
    at = int(np.argmin(np.abs(a["time_sec"].to_numpy() - paper["altitude_difference_time_sec"])))
    # JSBSim trims FC1 at its own alpha (the zero-lift anchor is Table 3): compare changes.
    da_js, da_lti = a["alpha_deg"] - a["alpha_deg"].iloc[0], b["alpha_deg"] - b["alpha_deg"].iloc[0]
    return [
        Row(
            "FC1 (Table 2) trim alpha",
            "deg",
            load_paper_reference()["fc1"]["alpha_deg"],
            float(a["alpha_deg"].iloc[0]),
            float(b["alpha_deg"].iloc[0]),
            "JSBSim's zero-lift angle is anchored on Table 3, which Table 2 contradicts (README, Choices)",
        ),
        Row(
            "FC1 singlet largest airspeed difference",
            "%",
            paper["max_airspeed_difference_percent"],
            float(((a["true_airspeed_kts"] - b["true_airspeed_kts"]).abs() / b["true_airspeed_kts"]).max() * 100),
            None,
            note,
        ),
        Row(
            "FC1 singlet largest angle-of-attack difference",
            "%",
            paper["max_alpha_difference_percent"],
            float((da_js - da_lti).abs().max() / (b["alpha_deg"].iloc[0] + da_lti.abs().max()) * 100),
            None,
            note + "; alpha from each one's trim, over Table 2's trim plus the peak change",
        ),
        Row(
            "FC1 singlet altitude difference at 50 s",
            "%",
            paper["altitude_difference_percent"],
            float(abs(a["altitude_ft"].iloc[at] - b["altitude_ft"].iloc[at]) / b["altitude_ft"].iloc[at] * 100),
            None,
            note,
        ),
        Row(
            "FC1 singlet (CT - CD) offset from flight test",
            "-",
            paper["ct_minus_cd_offset"],
            None,
            None,
            "needs the flight-test record (not public)",
        ),
    ]


def _nrms(reference: np.ndarray, other: np.ndarray) -> float:
    """RMS difference over the reference's peak-to-peak excursion."""
    span = np.ptp(reference)
    return float(np.sqrt(np.mean((reference - other) ** 2)) / span) if span > 0 else float("nan")


def run_all(quick: bool = False, progress: Callable[[str], None] | None = None) -> dict:
    """Run the modal analysis, the singlet and cases 1-3 in JSBSim and the LTI reference."""
    say = progress or (lambda _msg: None)
    end = 60.0 if quick else None
    out: dict = {"quick": quick, "jsbsim": {}, "lti": {}, "lti_derivatives_only": {}, "lti_drag_force": {}}
    say("modal analysis at FC1 and FC2")
    out["modes"] = {}
    for name in ("FC1", "FC2"):
        m = C208B()
        t = trim(m, **conditions.condition(name))
        out["modes"][name] = longitudinal_modes(linearize(m, t).A)
    table3 = lti.table3_condition()
    fc1 = lti.fc1_condition()
    for name, c in CASES.items():
        say(f"JSBSim {name}")
        out["jsbsim"][name] = run_case(name, end_time_sec=end)
        say(f"LTI {name}")
        cond = fc1 if name == "fc1-singlet" else table3
        out["lti"][name] = lti.simulate(cond, c, end_time_sec=end)
        if not c.icing.is_clean:
            out["lti_derivatives_only"][name] = lti.simulate(cond, c, trim_forces=False, end_time_sec=end)
            out["lti_drag_force"][name] = lti.simulate(cond, c, drag_force=True, end_time_sec=end)
    say("20 % iced trim (the conclusions' comparison)")
    mild = dataclasses.replace(CASES["case1-iced"], name="case1-iced-20", icing=Icing(wing=0.2, tail=0.2))
    out["trim_20_percent"] = {"clean": trim_case(CASES["case1-clean"]), "iced": trim_case(mild)}
    out["lti"]["case1-iced-20"] = lti.simulate(table3, mild, end_time_sec=end)
    say("iced airplane flown with the clean elevator history")
    out["jsbsim"]["case1-iced-replay"] = run_case(
        "case1-iced", replay_elevator=out["jsbsim"]["case1-clean"], end_time_sec=end
    )
    out["lti_modes"] = {"FC1": longitudinal_modes(fc1.a), "table3": longitudinal_modes(table3.a)}
    out["table3_condition"] = table3
    return out


def metrics(results: dict) -> list[Row]:
    ref = load_paper_reference()
    js, lt = results["jsbsim"], results["lti"]
    rows: list[Row] = []
    printed = ref["modes_fc1"]
    m_js, m_lti = results["modes"]["FC1"], results["lti_modes"]["FC1"]
    for key, label in (("short_period", "short period"), ("phugoid", "phugoid")):
        rows.append(
            Row(
                f"FC1 {label} natural frequency",
                "rad/s",
                printed[f"{key}_wn_rad_sec"],
                m_js[key].natural_frequency_rad_sec,
                m_lti[key].natural_frequency_rad_sec,
                "LTI = the Appendix model" + ("; JSBSim lacks the Appendix's M_u" if key == "phugoid" else ""),
            )
        )
        rows.append(
            Row(
                f"FC1 {label} damping",
                "-",
                printed[f"{key}_zeta"],
                m_js[key].damping_ratio,
                m_lti[key].damping_ratio,
                "Eq. (11)-(12)",
            )
        )
        for part, attr in (("real", "real"), ("imaginary", "imag")):
            rows.append(
                Row(
                    f"FC1 {label} eigenvalue, {part} part",
                    "1/s",
                    printed[f"{key}_{attr}"],
                    getattr(m_js[key].eigenvalue, attr),
                    getattr(m_lti[key].eigenvalue, attr),
                    "Eq. (11)-(12)",
                )
            )
    # Verification singlet: JSBSim against the LTI reference (small perturbation).
    s_js, s_lti = js["fc1-singlet"], lt["fc1-singlet"]
    for col, horizon, label in (
        ("alpha_deg", 20.0, "alpha"),
        ("q_rad_sec", 20.0, "q"),
        ("theta_deg", 20.0, "theta"),
        ("true_airspeed_kts", 60.0, "u"),
    ):
        mask = s_js["time_sec"] <= horizon + 1e-9
        a = s_js[col][mask].to_numpy()
        b = s_lti[col][: len(a)].to_numpy()
        rows.append(
            Row(
                f"FC1 singlet NRMS difference of {label}, JSBSim vs LTI, {horizon:.0f} s",
                "-",
                None,
                _nrms(a - a[0], b - b[0]),
                None,
                "target < 0.10 (u: < 0.15)",
            )
        )
    appendix_fc2 = longitudinal_modes(np.array(ref["fc2"]["A"], dtype=float))
    for key, label in (("short_period", "short period"), ("phugoid", "phugoid")):
        for attr, name, unit in (
            ("natural_frequency_rad_sec", "natural frequency", "rad/s"),
            ("damping_ratio", "damping", "-"),
        ):
            rows.append(
                Row(
                    f"FC2 {label} {name}",
                    unit,
                    getattr(appendix_fc2[key], attr),
                    getattr(results["modes"]["FC2"][key], attr),
                    None,
                    "paper: eigenvalues of the Appendix FC2 model (the paper prints no FC2 modes)",
                )
            )
    rows += _verification_rows(ref["verification"], s_js, s_lti)
    clean_js, clean_lti = js["case1-clean"], lt["case1-clean"]
    if not results["quick"]:
        rows.append(
            Row(
                "clean altitude at 700 s",
                "ft",
                ref["case1"]["altitude_at_700s_clean_ft"],
                float(clean_js["altitude_ft"].iloc[-1]),
                float(clean_lti["altitude_ft"].iloc[-1]),
                "paper: 15,940 + 310; its climb rate falls to < 10 ft/min by 690 s, ours does not",
            )
        )
        rows.append(
            Row(
                "clean rate of climb after 690 s",
                "ft/min",
                ref["case1"]["final_climb_rate_below_fpm"],
                _final_roc_fpm(clean_js),
                _final_roc_fpm(clean_lti),
                "paper: below 10; mean over 690-700 s",
            )
        )
    for name in ("case1-clean", "case1-iced", "case2-iced"):
        deviation = float((js[name]["calibrated_airspeed_kts"] - 113.0).abs().max())
        rows.append(
            Row(
                f"{name} largest airspeed deviation from 113 KCAS",
                "kn",
                None,
                deviation,
                float((lt[name]["calibrated_airspeed_kts"] - 113.0).abs().max()),
                "paper: held near 113 kn; target < 5",
            )
        )
    for name in ("case1-clean", "case1-iced"):
        rows.append(
            Row(
                f"{name} largest elevator change in the climb",
                "deg",
                ref["case1"]["max_elevator_change_deg"],
                _elevator_change_deg(js[name]),
                _elevator_change_deg(lt[name]),
                "Fig. 5; the LTI's iced airplane starts at the clean trim and retrims",
            )
        )
    for case_key, iced_name in (("case1", "case1-iced"), ("case2", "case2-iced")):
        c = ref[case_key]
        ij, il = js[iced_name], lt[iced_name]
        label = "case 1" if case_key == "case1" else "case 2"
        if case_key == "case1":
            rows.append(
                Row(
                    "clean initial rate of climb",
                    "ft/min",
                    c["initial_climb_rate_clean_fpm"],
                    _initial_roc_fpm(clean_js),
                    _initial_roc_fpm(clean_lti),
                    "mean over 30-60 s; JSBSim is trimmed to 210 at t = 0 (the paper-climb power lever)",
                )
            )
        rows.append(
            Row(
                f"{label} iced initial rate of climb",
                "ft/min",
                c["initial_climb_rate_iced_fpm"],
                _initial_roc_fpm(ij),
                _initial_roc_fpm(il),
                "same power lever as clean",
            )
        )
        paper_loss = c["initial_climb_rate_clean_fpm"] - c["initial_climb_rate_iced_fpm"]
        settled = ""
        if not results["quick"]:
            # The LTI's iced airplane starts at the clean trim and settles within about
            # 100 s, so its 30-60 s loss is read while it settles: say what it settles to.
            settled = f"; settled (690-700 s) the LTI loses {_final_roc_fpm(clean_lti) - _final_roc_fpm(il):.0f}"
        rows.append(
            Row(
                f"{label} initial rate-of-climb loss",
                "ft/min",
                paper_loss,
                _initial_roc_fpm(clean_js) - _initial_roc_fpm(ij),
                _initial_roc_fpm(clean_lti) - _initial_roc_fpm(il),
                "LTI: the drag increase not a force, as in the paper's method" + settled,
            )
        )
        il_force = results["lti_drag_force"][iced_name]
        rows.append(
            Row(
                f"{label} initial rate-of-climb loss, LTI with the drag increase as a force",
                "ft/min",
                paper_loss,
                None,
                _initial_roc_fpm(clean_lti) - _initial_roc_fpm(il_force),
                "energy-consistent, like the JSBSim model",
            )
        )
        if not results["quick"]:
            rows.append(
                Row(
                    f"{label} iced altitude at 700 s",
                    "ft",
                    c["altitude_at_700s_iced_ft"],
                    float(ij["altitude_ft"].iloc[-1]),
                    float(il["altitude_ft"].iloc[-1]),
                )
            )
            rows.append(
                Row(
                    f"{label} altitude shortfall at 700 s",
                    "ft",
                    c["altitude_shortfall_ft"],
                    float(clean_js["altitude_ft"].iloc[-1] - ij["altitude_ft"].iloc[-1]),
                    float(clean_lti["altitude_ft"].iloc[-1] - il["altitude_ft"].iloc[-1]),
                )
            )
            # The paper's own climb: 210 ft/min at first, 1,250 ft in 700 s, < 10 ft/min at
            # the end. A loss that shrinks with the climb rate, as the paper's do, costs
            # (initial loss) x (climb gained / initial rate); a constant one x 700 s.
            paper_clean_gain = c["altitude_at_700s_clean_ft"] - ref["table3"]["altitude_ft"]
            scale_min = paper_clean_gain / c["initial_climb_rate_clean_fpm"]
            rows.append(
                Row(
                    f"{label} altitude shortfall, initial loss shrinking like the paper's climb rate",
                    "ft",
                    c["altitude_shortfall_ft"],
                    (_initial_roc_fpm(clean_js) - _initial_roc_fpm(ij)) * scale_min,
                    (_initial_roc_fpm(clean_lti) - _initial_roc_fpm(il)) * scale_min,
                    f"initial loss x {scale_min:.2f} min (the paper's climb gain / initial rate): what each model's "
                    "loss gives in the paper's decaying climb, not a simulation",
                )
            )
        rows.append(
            Row(
                f"{label} drag increase",
                "counts",
                c["drag_increase"] * 1e4,
                float(ij["CD"].iloc[0] - clean_js["CD"].iloc[0]) * 1e4,
                float(il["CD"].iloc[-1] - clean_lti["CD"].iloc[-1]) * 1e4,
                "JSBSim: at the iced trim; LTI: at the end of the run",
            )
        )
        rows.append(
            Row(
                f"{label} trim alpha increase",
                "deg",
                c["alpha_increase_deg"],
                float(ij["alpha_deg"].iloc[0] - clean_js["alpha_deg"].iloc[0]),
                float(il["alpha_deg"].iloc[-1] - clean_lti["alpha_deg"].iloc[-1]),
            )
        )
        if "iced_trim_alpha_deg" in c:
            rows.append(
                Row(
                    f"{label} iced trim alpha",
                    "deg",
                    c["iced_trim_alpha_deg"],
                    float(ij["alpha_deg"].iloc[0]),
                    float(il["alpha_deg"].iloc[-1]),
                    f"JSBSim: clean trim {clean_js['alpha_deg'].iloc[0]:.2f} (Table 3: {ref['table3']['alpha_deg']})",
                )
            )
        if not results["quick"]:
            rows.append(
                Row(
                    f"{label} iced rate of climb after 690 s",
                    "ft/min",
                    c["final_climb_rate_below_fpm"],
                    _final_roc_fpm(ij),
                    _final_roc_fpm(il),
                    "paper: below 10; mean over 690-700 s",
                )
            )
        # Energy balance: the climb a drag increase costs at constant airspeed, dD V / W.
        paper_cost = _climb_cost_fpm(c["drag_increase"], results["table3_condition"])
        rows.append(
            Row(
                f"{label} rate of climb the drag increase costs, dD V / W",
                "ft/min",
                paper_cost,
                float(
                    (ij["drag_lbs"].iloc[0] - clean_js["drag_lbs"].iloc[0])
                    * ij["true_airspeed_kts"].iloc[0]
                    * KTS_TO_FPS
                    / ij["weight_lbs"].iloc[0]
                    * 60.0
                ),
                _climb_cost_fpm(float(il["CD"].iloc[-1] - clean_lti["CD"].iloc[-1]), results["table3_condition"]),
                f"paper column: its own +{c['drag_increase'] * 1e4:.0f} counts at Table 3, against its reported "
                f"loss of {paper_loss:.0f}; each model's: its drag increase",
            )
        )
    if not results["quick"]:
        # The paper's comparison: the iced airplane flown with the clean one's elevator.
        replay = js["case1-iced-replay"]
        rows.append(
            Row(
                "case 1 altitude shortfall at 700 s, iced flown with the clean elevator history",
                "ft",
                ref["case1"]["altitude_shortfall_ft"],
                float(clean_js["altitude_ft"].iloc[-1] - replay["altitude_ft"].iloc[-1]),
                None,
                "JSBSim; with its own pilot corrections: case 1 altitude shortfall row",
            )
        )
    t20 = results["trim_20_percent"]
    rows.append(
        Row(
            "drag increase at 20 % ice (wing and tail 0.2)",
            "counts",
            ref["case1"]["drag_increase_at_20_percent"] * 1e4,
            (t20["iced"].CD - t20["clean"].CD) * 1e4,
            float(lt["case1-iced-20"]["CD"].iloc[-1] - clean_lti["CD"].iloc[-1]) * 1e4,
            "conclusions: case 1's 320 counts are 300 % more; JSBSim at the iced trim, same power",
        )
    )
    c3 = ref["case3"]
    rows.append(
        Row(
            "case 3 iced pitch attitude peak",
            "deg",
            c3["iced_theta_peak_deg"],
            float(js["case3-iced"]["theta_deg"].max()),
            float(lt["case3-iced"]["theta_deg"].max()),
        )
    )
    rows.append(
        Row(
            "case 3 iced pitch attitude peak, LTI with Eq. (16)-(17) on the derivatives only",
            "deg",
            c3["iced_theta_peak_deg"],
            None,
            float(results["lti_derivatives_only"]["case3-iced"]["theta_deg"].max()),
            "no trim-point lift and moment change: the iced airplane as if trimmed iced",
        )
    )
    rows.append(
        Row(
            "case 3 clean pitch attitude peak",
            "deg",
            None,
            float(js["case3-clean"]["theta_deg"].max()),
            float(lt["case3-clean"]["theta_deg"].max()),
            "paper: the iced response is the larger",
        )
    )
    rows.append(
        Row(
            "case 3 iced angle-of-attack peak",
            "deg",
            c3["iced_alpha_peak_deg"],
            float(js["case3-iced"]["alpha_deg"].max()),
            float(lt["case3-iced"]["alpha_deg"].max()),
            "read as the peak, 43 % above case 1's iced trim 5.34 (paper_reference.toml)",
        )
    )
    j3, l3 = js["case3-iced"], lt["case3-iced"]
    lti_iced_trim = lt["case1-iced"]
    rows.append(
        Row(
            "case 3 iced angle-of-attack peak over the iced trim alpha",
            "-",
            c3["iced_alpha_peak_over_trim"],
            float(j3["alpha_deg"].max() / j3["alpha_deg"].iloc[0]),
            float(l3["alpha_deg"].max() / lti_iced_trim["alpha_deg"].iloc[-1]),
            "paper: almost 50 % greater",
        )
    )
    rows.append(
        Row(
            "case 3 iced pitch attitude peak, iced minus clean",
            "deg",
            None,
            float(j3["theta_deg"].max() - js["case3-clean"]["theta_deg"].max()),
            float(l3["theta_deg"].max() - lt["case3-clean"]["theta_deg"].max()),
            "paper: positive (the iced response is the larger)",
        )
    )
    rows.append(
        Row(
            "case 3 iced drag peak above the nominal iced climb",
            "counts",
            c3["drag_peak_above_nominal_iced"] * 1e4,
            float(j3["CD"].max() - js["case1-iced"]["CD"].iloc[0]) * 1e4,
            float(l3["CD"].max() - lti_iced_trim["CD"].iloc[-1]) * 1e4,
            "nominal: case 1 iced at its trim",
        )
    )
    rows.append(
        Row(
            "case 3 iced drag peak above the clean airplane before the input",
            "counts",
            c3["drag_peak_above_clean"] * 1e4,
            float(j3["CD"].max() - js["case3-clean"]["CD"].iloc[0]) * 1e4,
            float(l3["CD"].max() - lt["case3-clean"]["CD"].iloc[0]) * 1e4,
        )
    )
    # Energy balance in the JSBSim climbs.
    for name in ("case1-clean", "case1-iced", "case2-iced"):
        d = js[name]
        v = d["true_airspeed_kts"].to_numpy() * 1.6878099
        vdot = np.gradient(v, d["time_sec"].to_numpy())
        used = d["rate_of_climb_fps"].to_numpy() + v * vdot / G
        excess = (
            (d["thrust_lbs"] * np.cos(np.radians(d["alpha_deg"])) - d["drag_lbs"]).to_numpy()
            * v
            / d["weight_lbs"].to_numpy()
        )
        inner = slice(10, -10)
        err = float(np.max(np.abs(used[inner] - excess[inner])) / max(np.max(np.abs(excess[inner])), 1e-9))
        rows.append(
            Row(
                f"{name} energy balance, max |climb - (T-D)V/W| / max",
                "-",
                None,
                err,
                None,
                "JSBSim only; target < 0.05",
            )
        )
    return rows


@dataclass(frozen=True)
class Target:
    """A target of the reproduction: a report row's figure against a bound."""

    quantity: str  # the report row
    side: str  # "jsbsim" or "lti"
    goal: str  # as the issue states it
    met: bool
    value: float


def _within(value: float, paper: float, tolerance: float, relative: bool) -> bool:
    return abs(value - paper) <= (tolerance * abs(paper) if relative else tolerance)


# (row, side, paper-relative tolerance or None, absolute tolerance or None, upper bound or None)
_TARGETS: tuple[tuple[str, str, float | None, float | None, float | None], ...] = (
    ("clean initial rate of climb", "lti", 0.15, None, None),
    ("case 1 initial rate-of-climb loss", "lti", None, 15.0, None),
    ("case 2 initial rate-of-climb loss", "lti", None, 15.0, None),
    ("case 1 altitude shortfall at 700 s", "lti", 0.30, None, None),
    ("case 2 altitude shortfall at 700 s", "lti", 0.30, None, None),
    ("case 1 drag increase", "lti", 0.15, None, None),
    ("case 2 drag increase", "lti", 0.15, None, None),
    ("case 1 trim alpha increase", "lti", None, 0.15, None),
    ("case 2 trim alpha increase", "lti", None, 0.15, None),
    ("case 3 iced pitch attitude peak", "lti", None, 1.5, None),
    ("clean initial rate of climb", "jsbsim", 0.15, None, None),
    ("case1-clean largest airspeed deviation from 113 KCAS", "jsbsim", None, None, 5.0),
    ("case1-iced largest airspeed deviation from 113 KCAS", "jsbsim", None, None, 5.0),
    ("case2-iced largest airspeed deviation from 113 KCAS", "jsbsim", None, None, 5.0),
    ("case 1 trim alpha increase", "jsbsim", None, 0.15, None),
    ("case 2 trim alpha increase", "jsbsim", None, 0.15, None),
    ("case 3 iced pitch attitude peak", "jsbsim", None, 1.5, None),
    ("case1-clean energy balance, max |climb - (T-D)V/W| / max", "jsbsim", None, None, 0.05),
    ("case1-iced energy balance, max |climb - (T-D)V/W| / max", "jsbsim", None, None, 0.05),
    ("case2-iced energy balance, max |climb - (T-D)V/W| / max", "jsbsim", None, None, 0.05),
    ("FC1 singlet NRMS difference of alpha, JSBSim vs LTI, 20 s", "jsbsim", None, None, 0.10),
    ("FC1 singlet NRMS difference of q, JSBSim vs LTI, 20 s", "jsbsim", None, None, 0.10),
    ("FC1 singlet NRMS difference of theta, JSBSim vs LTI, 20 s", "jsbsim", None, None, 0.10),
    ("FC1 singlet NRMS difference of u, JSBSim vs LTI, 60 s", "jsbsim", None, None, 0.15),
)


def targets(rows: list[Row]) -> list[Target]:
    """The issue's targets, each judged on the report's figure (rows a quick run lacks
    are left out). The iced-larger condition of case 3 is its own target."""
    by_name = {r.quantity: r for r in rows}
    out = []
    for name, side, rel, absolute, upper in _TARGETS:
        row = by_name.get(name)
        value = None if row is None else getattr(row, side)
        if value is None:
            continue
        if upper is not None:
            goal, met = f"< {upper:g}", value < upper
        elif rel is not None:
            goal, met = f"{row.paper:g} within {rel * 100:.0f} %", _within(value, row.paper, rel, True)
        else:
            goal, met = f"{row.paper:g} within {absolute:g}", _within(value, row.paper, absolute, False)
        out.append(Target(name, side, goal, met, value))
    larger = by_name.get("case 3 iced pitch attitude peak, iced minus clean")
    if larger is not None:
        out.append(Target(larger.quantity, "jsbsim", "> 0 (iced larger)", larger.jsbsim > 0.0, larger.jsbsim))
    return out


_FIGURE_PANELS = (
    ("true_airspeed_kts", "Airspeed (kn, true)"),
    ("alpha_deg", "Angle of attack (deg)"),
    ("q_rad_sec", "Pitch rate (rad/s)"),
    ("theta_deg", "Pitch attitude (deg)"),
    ("CL", "Lift coefficient"),
    ("CD", "Drag coefficient"),
    ("pilot_elevator_deg", "Pilot elevator input (deg)"),
    ("altitude_ft", "Altitude (ft)"),
)


def figure(results: dict, pair: tuple[str, str], title: str, path: Path) -> None:
    """A figure in the style of the paper's Figs. 4-7: JSBSim solid, LTI dashed."""
    fig, axes = plt.subplots(4, 2, figsize=(10, 11), sharex=True)
    colors = {"clean": "tab:blue", "iced": "tab:red"}
    for name in pair:
        label = "iced" if "iced" in name else "clean"
        js, lt = results["jsbsim"][name], results["lti"][name]
        for ax, (col, ylabel) in zip(axes.flat, _FIGURE_PANELS, strict=True):
            ax.plot(js["time_sec"], js[col], color=colors[label], label=f"{label} JSBSim")
            if col in lt:
                ax.plot(lt["time_sec"], lt[col], color=colors[label], linestyle="--", label=f"{label} LTI")
            ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("Time (s)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(results: dict, out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    for engine in ("jsbsim", "lti"):
        for name, data in results[engine].items():
            data.to_csv(out_dir / f"{name}-{engine}.csv", index=False)
    figs = [
        (("fc1-singlet",), "Fig. 4 style: FC1 elevator singlet", "fig4-fc1-singlet.png"),
        (("case1-clean", "case1-iced"), "Fig. 5 style: case 1, clean and fully iced", "fig5-case1.png"),
        (("case1-clean", "case2-iced"), "Fig. 6 style: case 2, clean and distributed ice", "fig6-case2.png"),
        (("case3-clean", "case3-iced"), "Fig. 7 style: case 3, elevator overshoot", "fig7-case3.png"),
    ]
    for pair, title, name in figs:
        figure(results, pair, title, out_dir / name)
    rows = metrics(results)
    lines = [
        "# pyicing reproduce",
        "",
        "Lampton & Valasek (2007) against the pyicing JSBSim model and the LTI reference (the paper's method"
        " reconstructed, `pyicing/lti.py`)." + (" **Quick run: cases cut at 60 s.**" if results["quick"] else ""),
        "",
        "| quantity | unit | paper | pyicing JSBSim | pyicing LTI | JSBSim - paper | note |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        diff = r.jsbsim - r.paper if (r.jsbsim is not None and r.paper is not None) else None
        lines.append(
            f"| {_cell(r.quantity)} | {r.unit} | {_fmt(r.paper)} | {_fmt(r.jsbsim)} | {_fmt(r.lti)} | "
            f"{_fmt(diff)} | {_cell(r.note)} |"
        )
    judged = targets(rows)
    lines += [
        "",
        "## The issue's targets",
        "",
        f"{sum(t.met for t in judged)} of {len(judged)} met. Each missed one is explained in the notes below.",
        "",
        "| quantity | model | target | value | met |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {_cell(t.quantity)} | {'JSBSim' if t.side == 'jsbsim' else 'LTI'} | {t.goal} | {_fmt(t.value)} | "
        f"{'yes' if t.met else '**no**'} |"
        for t in judged
    ]
    lines += ["", "## Figures", ""] + [f"![{title}]({name})" for _, title, name in figs]
    lines += ["", "## Notes", "", NOTES]
    path = out_dir / "report.md"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


NOTES = """\
* **Drag and climb cannot both match.** Rows "rate of climb the drag increase costs":
  at Table 3 the paper's own +320 counts would cost about 640 ft/min of climb in an
  energy-consistent model; the paper reports -50 ft/min (about 25 counts). The JSBSim
  model applies the paper's +15 % total drag (row "drag increase") and loses what energy
  says it must at the same power (the JSBSim column of the same rows); its energy
  balance closes (last rows). 15 % of a drag coefficient is 320 counts only if CD is
  about 0.21, several times this airplane's at Table 3 (the CD panels of Fig. 5).
* **The LTI reference** is the paper's perturbation model at Table 3, built by the paper's
  procedure from the nondimensional derivatives its Appendix implies, iced by Eq. (16)-(17)
  with the paper's 20 % tail proportion. Applied to the derivatives alone, Eq. (16)-(17)
  change nothing until the airplane is perturbed (an iced LTI model at the clean trim
  stays there); the reference therefore also carries the lift and moment changes the
  iced derivatives make at the trim point, as constant inputs, each lift slope acting on
  its surface's own angle (the wing's alpha + i_W of Eq. 19). The +15 % drag enters X_u
  and the CD output but not the force balance: with that, the LTI's initial rate-of-climb
  losses are the paper's (case 1 -50, case 2 -30 ft/min). They are read at 30-60 s,
  while its iced airplane settles from the clean trim; settled, it loses more (the
  notes of those rows), the induced drag of its higher alpha. Carried as a force (rows
  "with the drag increase as a force"), the same drag costs the LTI about what it costs
  the JSBSim model.
* **Altitude shortfall.** The paper's clean and iced climbs both slow to under 10 ft/min
  by 690 s (1,250 ft gained from 210 ft/min at first): its losses shrink with its climb
  rate. Ours do not: the JSBSim airplane's PT6 lapses slowly with height, the LTI has no
  altitude in its states. Rows "initial loss shrinking like the paper's climb rate"
  show what each model's initial loss would give in the paper's decaying climb.
* **Case 3.** Table 1 takes the same 10 % off the elevator's power as off the static
  stability, so from its own trim the iced airplane answers the same pull with the same
  alpha and, with 10 % less lift slope, a smaller flight-path change: no reading of
  Table 1 we tried makes the iced pitch response the larger. The LTI's iced airplane
  starts at the clean trim with 9 % less lift than its weight: it sinks, its alpha
  rises and its stability pitches the nose down, against the pull. The climb pilot
  holds airspeed only after the 4 s overshoot.
* **Singlet theta and u.** They part from the Appendix model within the phugoid, which
  the Appendix's M_u = -0.0031 slows by 22 %; no physical source of this airplane gives
  a tenth of it. With that one entry put into the JSBSim model's linearization, all four
  NRMS differences fall under 2 % (tests/test_lti.py).
* **Verification (Fig. 4)**: the paper compares its simulation with a flight test that is
  not public; the rows hold the same measures of JSBSim against the LTI reference.
* "Initial rate of climb" is the mean over 30-60 s of each run; the JSBSim iced cases
  start trimmed iced at the clean power lever, the LTI iced cases at the clean trim.
"""
