"""Section: drag against climb. What a drag increase costs in climb at constant airspeed
(dD V / W), and the JSBSim climbs' energy balance. The argument is written once, in
:data:`SECTION`; the rows' notes point to it."""

from __future__ import annotations

import numpy as np

from ...core.units import COUNTS_PER_UNIT_CD, FPS_TO_FPM, G_FTPS2, KTS_TO_FPS
from .. import lti
from .rows import Row, case_runs

TITLE = "Drag against climb"
SEE = f'see "{TITLE}"'
ENERGY_BALANCE_CASES = ("case1-clean", "case1-iced", "case2-iced")
ENERGY_BALANCE_BOUND = 0.05  # a target of the reproduction (targets.py judges it)
# Samples left out at each end: np.gradient is one-sided there.
ENERGY_BALANCE_EDGE = 10

SECTION = f"""\
## {TITLE}

The paper's drag increases and its rate-of-climb losses cannot both hold in an
energy-consistent model. At constant airspeed a drag-coefficient increase costs
dCD qbar S V / W of climb (rows "rate of climb the drag increase costs"): at Table 3 the
paper's own +320 counts would cost about 640 ft/min of climb; the paper reports
-50 ft/min (about 25 counts). The JSBSim model applies the paper's +15 % total drag (row
"drag increase") and loses what energy says it must at the same power (the JSBSim column
of the same rows); its energy balance closes (rows "energy balance"). 15 % of a drag
coefficient is 320 counts only if CD is about 0.21, several times this airplane's at
Table 3 (the CD panels of Fig. 5). The LTI reference, as the paper's method, puts the
+15 % drag into X_u and the CD output but not into the force balance: with that, its
initial rate-of-climb losses are the paper's (case 1 -50, case 2 -30 ft/min). Carried as
a force (rows "with the drag increase as a force"), the same drag costs the LTI about
what it costs the JSBSim model.
"""


def climb_cost_fpm(delta_cd: float, cond: lti.LinearCondition) -> float:
    """Rate of climb a drag-coefficient increase costs at ``cond`` (its speed, dynamic
    pressure and weight): dCD qbar S V / W.

    Parameters
    ----------
    delta_cd : float
        The drag coefficient increase.
    cond : LinearCondition
        The condition: its true airspeed, dynamic pressure and mass.

    Returns
    -------
    float
        The rate of climb lost, ft/min.
    """
    weight = cond.mass_slug * G_FTPS2
    return delta_cd * cond.qbar_psf * lti.WING_AREA_FT2 * cond.true_airspeed_fps / weight * FPS_TO_FPM


def cost_row(results: dict, case_key: str, label: str) -> Row:
    """The climb ``case_key``'s drag increase costs: the paper's at Table 3, each model's own.

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).
    case_key : str
        "case1" or "case2".
    label : str
        The case's label in the row's quantity ("case 1").

    Returns
    -------
    Row
        The paper's drag increase costed at Table 3, JSBSim's (dD V / W at the iced and
        clean trims) and the LTI's (its CD change at the end of the run).
    """
    c, clean_js, clean_lti, ij, il = case_runs(results, case_key)
    table3 = results["table3_condition"]
    return Row(
        f"{label} rate of climb the drag increase costs, dD V / W",
        "ft/min",
        climb_cost_fpm(c.drag_increase, table3),
        float(
            (ij["drag_lbs"].iloc[0] - clean_js["drag_lbs"].iloc[0])
            * ij["true_airspeed_kts"].iloc[0]
            * KTS_TO_FPS
            / ij["weight_lbs"].iloc[0]
            * FPS_TO_FPM
        ),
        climb_cost_fpm(float(il["CD"].iloc[-1] - clean_lti["CD"].iloc[-1]), table3),
        f"paper column: its own +{c.drag_increase * COUNTS_PER_UNIT_CD:.0f} counts at Table 3; "
        f"each model's: its drag increase; {SEE}",
        row_id=f"{case_key}.drag_climb_cost",
    )


def energy_balance_rows(results: dict) -> list[Row]:
    """How closely each JSBSim climb spends the excess power (T cos(alpha) - D) V / W.

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    list of Row
        One per climb of :data:`ENERGY_BALANCE_CASES`: the largest difference between the
        climb and acceleration used and the excess power, over the largest excess power
        (:data:`ENERGY_BALANCE_EDGE` samples left out at each end).
    """
    rows = []
    for name in ENERGY_BALANCE_CASES:
        d = results["jsbsim"][name]
        v = d["true_airspeed_kts"].to_numpy() * KTS_TO_FPS
        vdot = np.gradient(v, d["time_sec"].to_numpy())
        used = d["rate_of_climb_fps"].to_numpy() + v * vdot / G_FTPS2
        excess = (
            (d["thrust_lbs"] * np.cos(np.radians(d["alpha_deg"])) - d["drag_lbs"]).to_numpy()
            * v
            / d["weight_lbs"].to_numpy()
        )
        inner = slice(ENERGY_BALANCE_EDGE, -ENERGY_BALANCE_EDGE)
        err = float(np.max(np.abs(used[inner] - excess[inner])) / max(np.max(np.abs(excess[inner])), 1e-9))
        rows.append(
            Row(
                f"{name} energy balance, max |climb - (T-D)V/W| / max",
                "-",
                None,
                err,
                None,
                f"JSBSim only; target < {ENERGY_BALANCE_BOUND:.2f}",
                row_id=f"{name}.energy_balance",
            )
        )
    return rows
