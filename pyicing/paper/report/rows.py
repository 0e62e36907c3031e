"""A row of the report's table, and the measures several sections share."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..metrics import final_rate_of_climb_fpm, initial_rate_of_climb_fpm
from ..numbers import ClimbCase, paper


@dataclass(frozen=True)
class Row:
    """One quantity: the paper's figure, the JSBSim model's and the LTI reference's.

    ``row_id`` is the row's stable identifier (targets name it); ``quantity`` is only
    its display label and may be reworded freely.

    Parameters
    ----------
    quantity : str
        The row's display label.
    unit : str
        Unit of the figures ("-" for none).
    paper : float or None
        The paper's value (None where the paper gives none).
    jsbsim : float or None
        The JSBSim model's figure (None where it has none).
    lti : float or None
        The LTI reference's figure (None where it has none).
    note : str
        A note shown beside the row.
    row_id : str
        The row's stable identifier, keyword only (targets name it).
    """

    quantity: str
    unit: str
    paper: float | None
    jsbsim: float | None
    lti: float | None
    note: str = ""
    row_id: str = field(kw_only=True)


def fmt(v: float | None, digits: int = 3) -> str:
    """A table cell's number: three significant digits, whole numbers from 1000 up.

    Parameters
    ----------
    v : float or None
        The number; None or NaN is written "-".
    digits : int
        Significant digits below 1000.

    Returns
    -------
    str
        The cell's text.
    """
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.{digits}g}" if abs(v) < 1000 else f"{v:.0f}"


def cell(text: str) -> str:
    """Text for a Markdown table cell: a bar would end the cell.

    Parameters
    ----------
    text : str
        The cell's text.

    Returns
    -------
    str
        ``text`` with each ``|`` escaped.
    """
    return text.replace("|", "\\|")


def nrms(reference: np.ndarray, other: np.ndarray) -> float:
    """RMS difference over the reference's peak-to-peak excursion.

    Parameters
    ----------
    reference : numpy.ndarray
        The reference time history.
    other : numpy.ndarray
        The compared one, sampled alike.

    Returns
    -------
    float
        The normalised RMS difference; NaN if the reference does not vary.
    """
    span = np.ptp(reference)
    return float(np.sqrt(np.mean((reference - other) ** 2)) / span) if span > 0 else float("nan")


def elevator_change_deg(d: pd.DataFrame) -> float:
    """Largest pilot elevator excursion from its value at t = 0.

    Parameters
    ----------
    d : pandas.DataFrame
        A run, with its ``pilot_elevator_deg`` column.

    Returns
    -------
    float
        The largest absolute excursion, deg.
    """
    e = d["pilot_elevator_deg"]
    return float((e - e.iloc[0]).abs().max())


def initial_roc_fpm(d: pd.DataFrame) -> float:
    """The run's initial rate of climb (:func:`pyicing.paper.metrics.initial_rate_of_climb_fpm`).

    Parameters
    ----------
    d : pandas.DataFrame
        A run, with its ``time_sec`` and ``rate_of_climb_fps`` columns.

    Returns
    -------
    float
        The initial rate of climb, ft/min.
    """
    return initial_rate_of_climb_fpm(d["time_sec"], d["rate_of_climb_fps"])


def final_roc_fpm(d: pd.DataFrame) -> float:
    """The run's final rate of climb (:func:`pyicing.paper.metrics.final_rate_of_climb_fpm`).

    Parameters
    ----------
    d : pandas.DataFrame
        A run, with its ``time_sec`` and ``rate_of_climb_fps`` columns.

    Returns
    -------
    float
        The final rate of climb, ft/min (NaN for a run too short).
    """
    return final_rate_of_climb_fpm(d["time_sec"], d["rate_of_climb_fps"])


def case_runs(results: dict, case_key: str) -> tuple[ClimbCase, pd.DataFrame, pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """The paper's numbers of ``case_key`` ("case1", "case2") and its four runs: the clean
    climb (JSBSim, LTI) and the iced one (JSBSim, LTI).

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).
    case_key : str
        "case1" or "case2".

    Returns
    -------
    tuple
        The paper's :class:`ClimbCase`, then the clean climb in JSBSim and in the LTI
        (case 1's, which both cases share) and the iced climb in JSBSim and in the LTI.
    """
    js, lt = results["jsbsim"], results["lti"]
    return (
        paper().case(case_key),
        js["case1-clean"],
        lt["case1-clean"],
        js[f"{case_key}-iced"],
        lt[f"{case_key}-iced"],
    )
