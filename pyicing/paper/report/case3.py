"""Section: case 3, the fully iced airplane's elevator overshoot."""

from __future__ import annotations

from ...core.units import COUNTS_PER_UNIT_CD
from ..numbers import paper
from .rows import Row


def rows(results: dict) -> list[Row]:
    """Case 3's peaks, iced and clean, against the paper's.

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    list of Row
        The pitch attitude, angle-of-attack and drag peaks of case 3.
    """
    c3 = paper().case3
    js, lt = results["jsbsim"], results["lti"]
    j3, l3 = js["case3-iced"], lt["case3-iced"]
    # The LTI's iced trim: the end of its case 1 iced climb (it starts at the clean trim).
    lti_iced_trim = lt["case1-iced"]
    return [
        Row(
            "case 3 iced pitch attitude peak",
            "deg",
            c3.iced_theta_peak_deg,
            float(j3["theta_deg"].max()),
            float(l3["theta_deg"].max()),
            row_id="case3.iced_theta_peak",
        ),
        Row(
            "case 3 iced pitch attitude peak, LTI with Eq. (16)-(17) on the derivatives only",
            "deg",
            c3.iced_theta_peak_deg,
            None,
            float(results["lti_derivatives_only"]["case3-iced"]["theta_deg"].max()),
            "no trim-point lift and moment change: the iced airplane as if trimmed iced",
            row_id="case3.iced_theta_peak_derivatives_only",
        ),
        Row(
            "case 3 clean pitch attitude peak",
            "deg",
            None,
            float(js["case3-clean"]["theta_deg"].max()),
            float(lt["case3-clean"]["theta_deg"].max()),
            "paper: the iced response is the larger",
            row_id="case3.clean_theta_peak",
        ),
        Row(
            "case 3 iced angle-of-attack peak",
            "deg",
            c3.iced_alpha_peak_deg,
            float(j3["alpha_deg"].max()),
            float(l3["alpha_deg"].max()),
            "read as the peak, 43 % above case 1's iced trim 5.34 (paper_reference.toml)",
            row_id="case3.iced_alpha_peak",
        ),
        Row(
            "case 3 iced angle-of-attack peak over the iced trim alpha",
            "-",
            c3.iced_alpha_peak_over_trim,
            float(j3["alpha_deg"].max() / j3["alpha_deg"].iloc[0]),
            float(l3["alpha_deg"].max() / lti_iced_trim["alpha_deg"].iloc[-1]),
            "paper: almost 50 % greater",
            row_id="case3.iced_alpha_peak_over_trim",
        ),
        Row(
            "case 3 iced pitch attitude peak, iced minus clean",
            "deg",
            None,
            float(j3["theta_deg"].max() - js["case3-clean"]["theta_deg"].max()),
            float(l3["theta_deg"].max() - lt["case3-clean"]["theta_deg"].max()),
            "paper: positive (the iced response is the larger)",
            row_id="case3.theta_peak_iced_minus_clean",
        ),
        Row(
            "case 3 iced drag peak above the nominal iced climb",
            "counts",
            c3.drag_peak_above_nominal_iced * COUNTS_PER_UNIT_CD,
            float(j3["CD"].max() - js["case1-iced"]["CD"].iloc[0]) * COUNTS_PER_UNIT_CD,
            float(l3["CD"].max() - lti_iced_trim["CD"].iloc[-1]) * COUNTS_PER_UNIT_CD,
            "nominal: case 1 iced at its trim",
            row_id="case3.drag_peak_above_nominal_iced",
        ),
        Row(
            "case 3 iced drag peak above the clean airplane before the input",
            "counts",
            c3.drag_peak_above_clean * COUNTS_PER_UNIT_CD,
            float(j3["CD"].max() - js["case3-clean"]["CD"].iloc[0]) * COUNTS_PER_UNIT_CD,
            float(l3["CD"].max() - lt["case3-clean"]["CD"].iloc[0]) * COUNTS_PER_UNIT_CD,
            row_id="case3.drag_peak_above_clean",
        ),
    ]
