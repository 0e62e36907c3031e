"""Section: the verification singlet at FC1 (Fig. 4), JSBSim against the LTI reference."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..numbers import paper
from .rows import Row, nrms

# (column, horizon s, label): the short-period states over 20 s, airspeed over the phugoid.
NRMS_SIGNALS = (
    ("alpha_deg", 20.0, "alpha"),
    ("q_rad_sec", 20.0, "q"),
    ("theta_deg", 20.0, "theta"),
    ("true_airspeed_kts", 60.0, "u"),
)
# The reproduction's bounds on those NRMS differences (targets.py judges them).
NRMS_BOUND = 0.10
NRMS_BOUND_U = 0.15


def nrms_rows(results: dict) -> list[Row]:
    """NRMS difference of each state's change, JSBSim against the LTI (small perturbation).

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    list of Row
        One per signal of :data:`NRMS_SIGNALS`, over its horizon (JSBSim column).
    """
    s_js, s_lti = results["jsbsim"]["fc1-singlet"], results["lti"]["fc1-singlet"]
    rows = []
    for col, horizon, label in NRMS_SIGNALS:
        mask = s_js["time_sec"] <= horizon + 1e-9
        a = s_js[col][mask].to_numpy()
        b = s_lti[col][: len(a)].to_numpy()
        rows.append(
            Row(
                f"FC1 singlet NRMS difference of {label}, JSBSim vs LTI, {horizon:.0f} s",
                "-",
                None,
                nrms(a - a[0], b - b[0]),
                None,
                f"target < {NRMS_BOUND:.2f} (u: < {NRMS_BOUND_U:.2f})",
                row_id=f"singlet.nrms.{label}",
            )
        )
    return rows


def verification_rows(results: dict) -> list[Row]:
    """Fig. 4's simulation-against-flight-test figures. The flight test is not public, so
    the JSBSim column holds the same measure of JSBSim against the LTI reference.

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    list of Row
        The trim alpha, the largest airspeed and angle-of-attack differences, the altitude
        difference and the (CT - CD) offset (no model figure: it needs the flight test).
    """
    ref = paper()
    published = ref.verification
    s_js, s_lti = results["jsbsim"]["fc1-singlet"], results["lti"]["fc1-singlet"]
    n = min(len(s_js), len(s_lti))
    a, b = s_js.iloc[:n], s_lti.iloc[:n]
    note = "paper: its simulation vs flight test (not public); here JSBSim vs the LTI reference"
    at_sec = published.altitude_difference_time_sec
    at = int(np.argmin(np.abs(a["time_sec"].to_numpy() - at_sec)))
    # JSBSim trims FC1 at its own alpha (the zero-lift anchor is Table 3): compare changes.
    da_js, da_lti = a["alpha_deg"] - a["alpha_deg"].iloc[0], b["alpha_deg"] - b["alpha_deg"].iloc[0]
    return [
        Row(
            "FC1 (Table 2) trim alpha",
            "deg",
            ref.fc1.alpha_deg,
            float(a["alpha_deg"].iloc[0]),
            float(b["alpha_deg"].iloc[0]),
            "JSBSim's zero-lift angle is anchored on Table 3, which Table 2 contradicts (README, Choices)",
            row_id="singlet.trim_alpha",
        ),
        Row(
            "FC1 singlet largest airspeed difference",
            "%",
            published.max_airspeed_difference_percent,
            _percent_of(a["true_airspeed_kts"] - b["true_airspeed_kts"], b["true_airspeed_kts"]),
            None,
            note,
            row_id="singlet.airspeed_difference",
        ),
        Row(
            "FC1 singlet largest angle-of-attack difference",
            "%",
            published.max_alpha_difference_percent,
            float((da_js - da_lti).abs().max() / (b["alpha_deg"].iloc[0] + da_lti.abs().max()) * 100),
            None,
            note + "; alpha from each one's trim, over Table 2's trim plus the peak change",
            row_id="singlet.alpha_difference",
        ),
        Row(
            f"FC1 singlet altitude difference at {at_sec:.0f} s",
            "%",
            published.altitude_difference_percent,
            float(abs(a["altitude_ft"].iloc[at] - b["altitude_ft"].iloc[at]) / b["altitude_ft"].iloc[at] * 100),
            None,
            note,
            row_id="singlet.altitude_difference",
        ),
        Row(
            "FC1 singlet (CT - CD) offset from flight test",
            "-",
            published.ct_minus_cd_offset,
            None,
            None,
            "needs the flight-test record (not public)",
            row_id="singlet.ct_minus_cd_offset",
        ),
    ]


def _percent_of(difference: pd.Series, reference: pd.Series) -> float:
    """Largest |difference| as a percentage of the reference at the same instant."""
    return float((difference.abs() / reference).max() * 100)
