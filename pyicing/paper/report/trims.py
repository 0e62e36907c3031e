"""Section: the iced trims, the drag and trim alpha increases of cases 1-2 and of the
conclusions' 20 % iced airplane."""

from __future__ import annotations

from ...core.units import COUNTS_PER_UNIT_CD
from ..numbers import paper
from .rows import Row, case_runs


def case_rows(results: dict, case_key: str, label: str) -> list[Row]:
    """Drag increase, trim alpha increase and (case 1) iced trim alpha of ``case_key``.

    JSBSim's figures are read at the trims (t = 0), the LTI's at the end of its runs.

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).
    case_key : str
        "case1" or "case2".
    label : str
        The case's label in the rows' quantities ("case 1").

    Returns
    -------
    list of Row
        The drag increase (counts), the trim alpha increase (deg) and, where the paper
        prints it, the iced trim alpha (deg).
    """
    ref = paper()
    c, clean_js, clean_lti, ij, il = case_runs(results, case_key)
    rows = [
        Row(
            f"{label} drag increase",
            "counts",
            c.drag_increase * COUNTS_PER_UNIT_CD,
            float(ij["CD"].iloc[0] - clean_js["CD"].iloc[0]) * COUNTS_PER_UNIT_CD,
            float(il["CD"].iloc[-1] - clean_lti["CD"].iloc[-1]) * COUNTS_PER_UNIT_CD,
            "JSBSim: at the iced trim; LTI: at the end of the run",
            row_id=f"{case_key}.drag_increase",
        ),
        Row(
            f"{label} trim alpha increase",
            "deg",
            c.alpha_increase_deg,
            float(ij["alpha_deg"].iloc[0] - clean_js["alpha_deg"].iloc[0]),
            float(il["alpha_deg"].iloc[-1] - clean_lti["alpha_deg"].iloc[-1]),
            row_id=f"{case_key}.trim_alpha_increase",
        ),
    ]
    if c.iced_trim_alpha_deg is not None:
        rows.append(
            Row(
                f"{label} iced trim alpha",
                "deg",
                c.iced_trim_alpha_deg,
                float(ij["alpha_deg"].iloc[0]),
                float(il["alpha_deg"].iloc[-1]),
                f"JSBSim: clean trim {clean_js['alpha_deg'].iloc[0]:.2f} (Table 3: {ref.table3.alpha_deg})",
                row_id=f"{case_key}.iced_trim_alpha",
            )
        )
    return rows


def twenty_percent_row(results: dict) -> Row:
    """The conclusions' comparison: the drag increase of the airplane 20 % iced.

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    Row
        The drag increase, counts: JSBSim's between its clean and 20 % iced trims, the
        LTI's at the end of its runs.
    """
    t20 = results["trim_20_percent"]
    lt = results["lti"]
    return Row(
        "drag increase at 20 % ice (wing and tail 0.2)",
        "counts",
        paper().case1.drag_increase_at_20_percent * COUNTS_PER_UNIT_CD,
        (t20["iced"].CD - t20["clean"].CD) * COUNTS_PER_UNIT_CD,
        float(lt["case1-iced-20"]["CD"].iloc[-1] - lt["case1-clean"]["CD"].iloc[-1]) * COUNTS_PER_UNIT_CD,
        "conclusions: case 1's 320 counts are 300 % more; JSBSim at the iced trim, same power",
        row_id="ice20.drag_increase",
    )
