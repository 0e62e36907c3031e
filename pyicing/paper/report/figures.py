"""The report's figures, in the style of the paper's Figs. 4-7, with the paper's published
values drawn on the panels they belong to.

JSBSim is drawn solid, the LTI reference dashed, clean blue, iced red; every published
value is black (:data:`PAPER_LABEL`): a horizontal dashed segment where the paper gives a
level (a peak, a held airspeed, a rate of climb over the window the report reads it in),
a diamond where it gives one instant (a trim at t = 0, an altitude at 700 s), each with
its number written beside it. The numbers come from :mod:`pyicing.paper.numbers` (never typed
here). Units are the report's: degrees (pitch rate in deg/s), drag in counts, rate of
climb in ft/min, and the airspeed the pilot holds (calibrated in the Table 3 climbs,
true at FC1). Each figure has one legend, below its panels.

matplotlib's object API only: no backend is selected and pyplot is never imported.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ...core.outputs import DEFAULT_DPI, figure_file_name, write_figure
from ...core.units import COUNTS_PER_UNIT_CD, FPS_TO_FPM
from ..cases import CASES
from ..metrics import FINAL_AFTER_SEC, INITIAL_WINDOW_SEC
from ..numbers import paper as published

# (report file, title, the runs it shows); the suffix is replaced by the format written.
FIGURES = (
    ("fig4-fc1-singlet.png", "Fig. 4 style: FC1 elevator singlet", ("fc1-singlet",)),
    ("fig5-case1.png", "Fig. 5 style: case 1, clean and fully iced", ("case1-clean", "case1-iced")),
    ("fig6-case2.png", "Fig. 6 style: case 2, clean and distributed ice", ("case1-clean", "case2-iced")),
    ("fig7-case3.png", "Fig. 7 style: case 3, elevator overshoot", ("case3-clean", "case3-iced")),
)
PAPER_LABEL = "published (paper)"
BOUND_LABEL = "paper's bound, its simulation vs flight test (drawn about the LTI)"
PAPER_COLOR = "black"
ZOOM_SEC = 15.0  # case 3's zoomed panels: the 4 s overshoot and the recovery from it
_COLORS = {"clean": "tab:blue", "iced": "tab:red"}
_TEXT = {
    "fontsize": 7,
    "color": PAPER_COLOR,
    "bbox": {"boxstyle": "square,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.7},
}


@dataclass(frozen=True)
class Panel:
    """One time history: its y label and how to read it from a run (None: not in the run).

    Parameters
    ----------
    key : str
        The panel's name in :data:`PANELS`.
    ylabel : str
        The y axis label, with its unit.
    read : callable
        Takes a run's DataFrame and returns the plotted values, or None if the run lacks them.
    """

    key: str
    ylabel: str
    read: Callable[[pd.DataFrame], np.ndarray | None]


def _column(name: str, scale: float = 1.0) -> Callable[[pd.DataFrame], np.ndarray | None]:
    def read(d: pd.DataFrame) -> np.ndarray | None:
        return d[name].to_numpy(dtype=float) * scale if name in d else None

    return read


PANELS = {
    p.key: p
    for p in (
        Panel("cas", "Calibrated airspeed (kn)", _column("calibrated_airspeed_kts")),
        Panel("tas", "True airspeed (kn)", _column("true_airspeed_kts")),
        Panel("alpha", "Angle of attack (deg)", _column("alpha_deg")),
        Panel("q", "Pitch rate (deg/s)", _column("q_rad_sec", float(np.degrees(1.0)))),
        Panel("theta", "Pitch attitude (deg)", _column("theta_deg")),
        Panel("roc", "Rate of climb (ft/min)", _column("rate_of_climb_fps", FPS_TO_FPM)),
        Panel("CL", "Lift coefficient", _column("CL")),
        Panel("CD", "Drag coefficient (counts)", _column("CD", COUNTS_PER_UNIT_CD)),
        Panel("elevator", "Pilot elevator input (deg)", _column("pilot_elevator_deg")),
        Panel("altitude", "Altitude (ft)", _column("altitude_ft")),
        Panel("shortfall", "Altitude below the clean airplane (ft)", lambda d: None),  # drawn from two runs
    )
}
# The panels of each kind of figure, row by row (two columns).
_LAYOUTS = {
    "singlet": ("tas", "alpha", "q", "theta", "CL", "CD", "elevator", "altitude"),
    "climb": ("cas", "roc", "alpha", "theta", "CD", "CL", "elevator", "q", "altitude", "shortfall"),
    "case3": ("cas", "alpha", "q", "theta", "CL", "CD", "elevator", "altitude"),
}
_ZOOMED = ("theta", "alpha")  # case 3's zoomed panels, above the others


def figure_file(name: str, fmt: str = "png") -> str:
    """A report figure's file name in a format.

    Parameters
    ----------
    name : str
        A name of :data:`FIGURES`.
    fmt : {"png", "svg", "pdf"}
        The format.

    Returns
    -------
    str
        ``name`` with the format's suffix.

    Raises
    ------
    ValueError
        For another format.
    """
    return figure_file_name(name, fmt)


def time_sec(d: pd.DataFrame) -> np.ndarray:
    """A run's time.

    Parameters
    ----------
    d : pandas.DataFrame
        A run, with a ``time_sec`` column or index.

    Returns
    -------
    numpy.ndarray
        Its time, s.
    """
    if "time_sec" in d:
        return d["time_sec"].to_numpy(dtype=float)
    if d.index.name == "time_sec":
        return d.index.to_numpy(dtype=float)
    raise KeyError("a run needs a time_sec column or index")


def _kind(runs: tuple[str, ...]) -> str:
    if "fc1-singlet" in runs:
        return "singlet"
    if any(r.startswith("case3") for r in runs):
        return "case3"
    return "climb"


def _label(name: str) -> str:
    return "iced" if "iced" in name else "clean"


def _clean_run(name: str) -> str:
    return "case3-clean" if name.startswith("case3") else "case1-clean"


def _model_runs(results: dict, name: str) -> list[tuple[str, str, pd.DataFrame]]:
    """(model label, linestyle, frame) of run ``name``: JSBSim solid, the LTI dashed."""
    out = [("JSBSim", "-", results["jsbsim"][name])]
    if name in results.get("lti", {}):
        out.append(("LTI", "--", results["lti"][name]))
    return out


def _draw_runs(ax, panel: Panel, results: dict, runs: tuple[str, ...], end_sec: float | None = None) -> None:
    for name in runs:
        label = _label(name)
        for model, style, d in _model_runs(results, name):
            t = time_sec(d)
            if panel.key == "shortfall":
                if label == "clean":
                    continue
                group = "jsbsim" if model == "JSBSim" else "lti"
                clean = results[group].get(_clean_run(name))
                if clean is None:
                    continue
                y = np.interp(t, time_sec(clean), clean["altitude_ft"]) - d["altitude_ft"].to_numpy(dtype=float)
            else:
                y = panel.read(d)
                if y is None:
                    continue
            if end_sec is not None:
                keep = t <= end_sec + 1e-9
                t, y = t[keep], y[keep]
            ax.plot(t, y, color=_COLORS[label], linestyle=style, label=f"{label} {model}")


# --- the paper's values -----------------------------------------------------------------


class _Paper:
    """Draws published values on a figure's panels (each artist labelled :data:`PAPER_LABEL`,
    or :data:`BOUND_LABEL` for a bound), ``axes`` by panel key as (axes, time span) pairs."""

    def __init__(self, axes: dict[str, list], end_sec: float) -> None:
        self.axes = axes
        self.end_sec = end_sec

    @staticmethod
    def _text(ax, text: str, xy: tuple[float, float], dx: float, dy: float, ha: str, va: str) -> None:
        if text:
            ax.annotate(text, xy, xytext=(dx, dy), textcoords="offset points", ha=ha, va=va, **_TEXT)

    def level(self, key: str, y: float, text: str, start: float = 0.0, stop: float | None = None) -> None:
        """A dashed segment at ``y`` from ``start`` to ``stop`` (the end of the runs), clipped to
        each panel's time span; left out where the runs end before ``start``."""
        for ax, span in self.axes.get(key, []):
            lo, hi = start, min(self.end_sec if stop is None else stop, span)
            if lo >= hi:
                continue
            short = (hi - lo) < 0.2 * span  # a short window: drawn bold to be seen
            ax.plot(
                [lo, hi], [y, y], color=PAPER_COLOR, linestyle="--", linewidth=2.4 if short else 1.2, label=PAPER_LABEL
            )
            self._text(ax, text, (hi if short else lo, y), 2, 2, "left", "bottom")

    def point(self, key: str, t: float, y: float, text: str, marker: str = "D", right: bool = False) -> None:
        """A marker at (``t``, ``y``); left out where the runs end before ``t``."""
        for ax, span in self.axes.get(key, []):
            if t > min(self.end_sec, span) + 1e-6:
                continue
            ax.plot(
                [t], [y], marker=marker, color=PAPER_COLOR, ms=6, ls="none", label=PAPER_LABEL, clip_on=False, zorder=3
            )
            self._text(ax, text, (t, y), -5 if right else 5, 4, "right" if right else "left", "bottom")

    def band(self, key: str, t: np.ndarray, lo: np.ndarray, hi: np.ndarray, text: str) -> None:
        """Dotted bounds ``lo`` and ``hi`` over ``t`` (:data:`BOUND_LABEL`)."""
        for ax, _ in self.axes.get(key, []):
            for y in (lo, hi):
                ax.plot(t, y, color=PAPER_COLOR, linestyle=":", linewidth=1.0, label=BOUND_LABEL)
            self._text(ax, text, (t[-1], hi[-1]), -2, 3, "right", "bottom")

    def bar(self, key: str, t: float, lo: float, hi: float, text: str) -> None:
        """A vertical bound from ``lo`` to ``hi`` at ``t`` (:data:`BOUND_LABEL`)."""
        for ax, span in self.axes.get(key, []):
            if t > min(self.end_sec, span) + 1e-6:
                continue
            ax.plot([t, t], [lo, hi], color=PAPER_COLOR, linestyle=":", marker="_", markersize=10, label=BOUND_LABEL)
            self._text(ax, text, (t, hi), -4, 0, "right", "top")


def _first(results: dict, group: str, name: str, column: str) -> float | None:
    d = results.get(group, {}).get(name)
    return None if d is None or column not in d else float(d[column].iloc[0])


def _singlet_values(paper: _Paper, results: dict) -> None:
    """Fig. 4: Table 2's trim at t = 0 and the paper's simulation-against-flight-test bounds
    (airspeed, alpha, altitude at 50 s), drawn about the LTI (the flight test is not public;
    the alpha bound as the report measures it: a percentage of the trim plus the peak change,
    about the LTI's change from trim)."""
    ref = published()
    fc1, ver = ref.fc1, ref.verification
    paper.point("tas", 0.0, fc1.airspeed_true_kts, f"Appendix: {fc1.airspeed_true_kts:g} kn true")
    paper.point("alpha", 0.0, fc1.alpha_deg, f"Table 2: {fc1.alpha_deg:g}")
    paper.point("theta", 0.0, fc1.theta_deg, f"Table 2: {fc1.theta_deg:g}")
    paper.point("altitude", 0.0, fc1.altitude_ft, f"Table 2: {fc1.altitude_ft:,.0f} ft")
    lti = results.get("lti", {}).get("fc1-singlet")
    if lti is None:
        return
    t = time_sec(lti)
    v = lti["true_airspeed_kts"].to_numpy(dtype=float)
    dv = ver.max_airspeed_difference_percent / 100.0
    paper.band("tas", t, v * (1 - dv), v * (1 + dv), f"+/- {ver.max_airspeed_difference_percent:g} %")
    # Alpha as the report compares it: changes from each one's trim (JSBSim trims FC1 at its
    # own alpha, the zero-lift angle being anchored on Table 3), so the LTI's change is drawn
    # from the JSBSim trim.
    a = lti["alpha_deg"].to_numpy(dtype=float)
    half = ver.max_alpha_difference_percent / 100.0 * (a[0] + np.abs(a - a[0]).max())
    a0 = _first(results, "jsbsim", "fc1-singlet", "alpha_deg")
    centre = a - a[0] + (a[0] if a0 is None else a0)
    text = f"+/- {ver.max_alpha_difference_percent:g} % (LTI change from the JSBSim trim)"
    paper.band("alpha", t, centre - half, centre + half, text)
    at = ver.altitude_difference_time_sec
    h = float(np.interp(at, t, lti["altitude_ft"]))
    dh = h * ver.altitude_difference_percent / 100.0
    paper.bar("altitude", at, h - dh, h + dh, f"+/- {ver.altitude_difference_percent:g} % at {at:g} s")


def _climb_values(paper: _Paper, results: dict, case_key: str) -> None:
    """Figs. 5-6: Table 3's airspeed and trim, the initial and final rates of climb, the iced
    trim alpha, the drag increase (over the JSBSim clean trim), the elevator change, the
    altitudes and the shortfall at the end of the climb."""
    ref = published()
    c, t3 = ref.case(case_key), ref.table3
    climb_sec = CASES["case1-clean"].duration_sec
    paper.level("cas", t3.airspeed_kts, f"Table 3: {t3.airspeed_kts:g} KCAS")
    lo, hi = INITIAL_WINDOW_SEC
    paper.level("roc", c.initial_climb_rate_clean_fpm, f"clean {c.initial_climb_rate_clean_fpm:g}", lo, hi)
    paper.level("roc", c.initial_climb_rate_iced_fpm, f"iced {c.initial_climb_rate_iced_fpm:g}", lo, hi)
    below = c.final_climb_rate_below_fpm
    paper.point("roc", c.final_climb_rate_after_sec, below, f"< {below:g} after {FINAL_AFTER_SEC:g} s", "v", True)
    paper.point("alpha", 0.0, t3.alpha_deg, f"Table 3: {t3.alpha_deg:g}")
    if c.iced_trim_alpha_deg is not None:
        iced, text = c.iced_trim_alpha_deg, f"iced trim {c.iced_trim_alpha_deg:g}"
    else:  # the paper gives the increase only: Table 3's alpha plus it
        iced = t3.alpha_deg + c.alpha_increase_deg
        text = f"iced trim: Table 3 {t3.alpha_deg:g} + {c.alpha_increase_deg:g}"
    paper.level("alpha", iced, text)
    paper.point("theta", 0.0, t3.theta_deg, f"Table 3: {t3.theta_deg:g}")
    clean_cd = _first(results, "jsbsim", "case1-clean", "CD")
    if clean_cd is not None:
        counts = c.drag_increase * COUNTS_PER_UNIT_CD
        paper.level("CD", clean_cd * COUNTS_PER_UNIT_CD + counts, f"JSBSim clean trim + {counts:.0f} counts")
    if c.max_elevator_change_deg is not None:
        de = c.max_elevator_change_deg
        e0 = _first(results, "jsbsim", "case1-clean", "pilot_elevator_deg") or 0.0
        paper.level("elevator", e0 + de, f"largest change {de:g} deg")
        paper.level("elevator", e0 - de, "")
    for which in ("clean", "iced"):
        altitude = getattr(c, f"altitude_at_700s_{which}_ft")
        paper.point("altitude", climb_sec, altitude, f"{which} {altitude:,.0f}", right=True)
    paper.point("shortfall", climb_sec, c.altitude_shortfall_ft, f"{c.altitude_shortfall_ft:g} ft", right=True)


def _case3_values(paper: _Paper, results: dict) -> None:
    """Fig. 7: the iced peaks of pitch attitude and alpha, Table 3's and case 1's trims, the
    drag peak (over the JSBSim clean and iced trims) and the overshoot flown."""
    ref = published()
    c3, c1, t3 = ref.case3, ref.case1, ref.table3
    paper.level("cas", t3.airspeed_kts, f"Table 3: {t3.airspeed_kts:g} KCAS")
    paper.level("theta", c3.iced_theta_peak_deg, f"iced peak {c3.iced_theta_peak_deg:g}")
    paper.point("theta", 0.0, t3.theta_deg, f"Table 3: {t3.theta_deg:g}")
    paper.level("alpha", c3.iced_alpha_peak_deg, f"iced peak {c3.iced_alpha_peak_deg:g}")
    paper.point("alpha", 0.0, t3.alpha_deg, f"Table 3: {t3.alpha_deg:g}")
    paper.point("alpha", 0.0, c1.iced_trim_alpha_deg, f"iced trim (case 1) {c1.iced_trim_alpha_deg:g}")
    for run, key, what in (
        ("case3-clean", "drag_peak_above_clean", "JSBSim clean trim"),
        ("case1-iced", "drag_peak_above_nominal_iced", "JSBSim iced trim"),
    ):
        cd = _first(results, "jsbsim", run, "CD")
        if cd is not None:
            counts = getattr(c3, key) * COUNTS_PER_UNIT_CD
            paper.level("CD", cd * COUNTS_PER_UNIT_CD + counts, f"peak: {what} + {counts:.0f} counts")
    de, dt = c3.elevator_overshoot_deg, c3.overshoot_duration_sec
    paper.level("elevator", de, f"{de:g} deg for {dt:g} s", 0.0, dt)


# --- the figure -------------------------------------------------------------------------


def _legend(fig: Figure, ncols: int = 4) -> None:
    """One legend for the figure, below its panels: every label once."""
    handles: dict[str, object] = {}
    for ax in fig.axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    if PAPER_LABEL in handles:
        handles[PAPER_LABEL] = Line2D([], [], color=PAPER_COLOR, linestyle="--", marker="D", markersize=5)
    fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncols=ncols, fontsize=8)


def figure(results: dict, runs: tuple[str, ...], title: str, fig: Figure | None = None) -> Figure:
    """The time histories of ``runs`` with the paper's published values on their panels.

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (at least ``"jsbsim"`` and ``"lti"``
        DataFrames by run; missing LTI runs or columns are left out).
    runs : tuple of str
        The runs to draw, as in :data:`FIGURES`: the singlet, a climb (clean, iced) or
        case 3 (clean, iced), which also chooses the panels and the paper's values.
    title : str
        The figure's title.
    fig : matplotlib.figure.Figure, optional
        Draw into this (empty) figure; a new one by default.

    Returns
    -------
    matplotlib.figure.Figure
        The figure, one legend below the panels.
    """
    kind = _kind(runs)
    layout = _LAYOUTS[kind]
    rows = len(layout) // 2
    zoom_rows = 1 if kind == "case3" else 0
    if fig is None:
        fig = Figure(figsize=(10, 2.35 * (rows + zoom_rows) + 1.2), layout="constrained")
    elif fig.get_layout_engine() is None:
        fig.set_layout_engine("constrained")
    end_sec = max(float(time_sec(results["jsbsim"][r])[-1]) for r in runs)
    grid = fig.add_gridspec(rows + zoom_rows, 2)
    axes: dict[str, list] = {}
    for i, key in enumerate(_ZOOMED if zoom_rows else ()):
        ax = fig.add_subplot(grid[0, i])
        _draw_runs(ax, PANELS[key], results, runs, ZOOM_SEC)
        ax.set_xlim(-0.02 * ZOOM_SEC, ZOOM_SEC)
        ax.set_title(f"zoom: the first {ZOOM_SEC:g} s", fontsize=9)
        ax.set_xlabel("Time (s)")
        axes.setdefault(key, []).append((ax, ZOOM_SEC))
    first = None
    for i, key in enumerate(layout):
        row, col = divmod(i, 2)
        ax = fig.add_subplot(grid[zoom_rows + row, col], sharex=first)
        first = first or ax
        _draw_runs(ax, PANELS[key], results, runs)
        if row < rows - 1:
            ax.tick_params(labelbottom=False)
        else:
            ax.set_xlabel("Time (s)")
        axes.setdefault(key, []).append((ax, end_sec))
    for key, entries in axes.items():
        for ax, _ in entries:
            ax.set_ylabel(PANELS[key].ylabel)
            ax.grid(True, alpha=0.3)
    paper = _Paper(axes, end_sec)
    if kind == "singlet":
        _singlet_values(paper, results)
    elif kind == "case3":
        _case3_values(paper, results)
    else:
        _climb_values(paper, results, "case2" if "case2-iced" in runs else "case1")
    fig.suptitle(title)
    for entries in axes.values():
        for ax, _ in entries:
            ax.margins(y=0.12)  # room for the paper's numbers above a level at the top
    _legend(fig, ncols=4 if kind == "singlet" else 5)
    return fig


def write_figures(results: dict, out_dir: Path | str, fmt: str = "png", dpi: float = DEFAULT_DPI) -> list[Path]:
    """Write every figure of :data:`FIGURES` into ``out_dir`` as ``fmt``, each with the run's
    provenance in its metadata (:func:`pyicing.core.outputs.write_figure`).

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (``results["provenance"]`` is stored).
    out_dir : Path or str
        The report's folder.
    fmt : {"png", "svg", "pdf"}
        The file format.
    dpi : float
        Resolution (a PNG's pixels per inch); print quality by default.

    Returns
    -------
    list of Path
        The files written, in the order of :data:`FIGURES`.
    """
    out = Path(out_dir)
    names = [figure_file(name, fmt) for name, _, _ in FIGURES]  # checks fmt before any drawing
    return [
        write_figure(out / file, figure(results, runs, title), results["provenance"], dpi)
        for file, (_, title, runs) in zip(names, FIGURES, strict=True)
    ]
