"""The report's and the studies' figures: the paper's values drawn where they belong, units,
one legend per figure, heat-map cells centred on the grid, marked failures, and the files
in every format with their provenance. Built from small synthetic tables (no JSBSim), and
one test from short real runs. Expected values come from the paper's data, never from our
output."""

from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import QuadMesh
from matplotlib.figure import Figure
from PIL import Image

from pyicing.core.errors import OutputError
from pyicing.core.outputs import DEFAULT_DPI, FIGURE_FORMATS, write_figure
from pyicing.core.units import COUNTS_PER_UNIT_CD, FPS_TO_FPM
from pyicing.paper.cases import CASES
from pyicing.paper.metrics import INITIAL_WINDOW_SEC
from pyicing.paper.numbers import paper
from pyicing.paper.report.figures import BOUND_LABEL, FIGURES, PAPER_LABEL, ZOOM_SEC, figure, figure_file, write_figures
from pyicing.studies.plots import (
    MAP_PANELS,
    STATUS_MARKS,
    cell_edges,
    plot_envelope,
    plot_maps,
    write_envelope,
    write_maps,
)
from pyicing.studies.plots import PAPER_LABEL as MAP_PAPER_LABEL

REF = paper()
REPO = Path(__file__).resolve().parent.parent
PROVENANCE = {"pyicing_version": "0+test", "model_sha256": "ab" * 32, "parameters": {"quick": False, "note": "(x)"}}
CLIMB_SEC = CASES["case1-clean"].duration_sec

# --- synthetic runs ----------------------------------------------------------------------


def _run(
    end_sec: float, dt: float, *, alpha: float, cd: float, lti: bool = False, singlet: bool = False
) -> pd.DataFrame:
    """A run with the report's columns: smooth, plausible and not the paper's numbers."""
    t = np.arange(0.0, end_sec + dt / 2, dt)
    wave = np.sin(2 * np.pi * t / 20.0) * np.exp(-t / 30.0)
    frame = pd.DataFrame(
        {
            "time_sec": t,
            "altitude_ft": 9000.0 + 1.5 * t,
            "true_airspeed_kts": 140.0 + 0.005 * t + wave,
            "calibrated_airspeed_kts": 110.0 + 0.1 * wave,
            "alpha_deg": alpha + 0.5 * wave,
            "q_rad_sec": 0.02 * wave,
            "theta_deg": alpha + 1.0 + wave,
            "gamma_deg": 1.0 + 0 * t,
            "rate_of_climb_fps": 2.5 - 0.001 * t,
            "pilot_elevator_deg": -0.1 * wave,
            "pilot_power_lever_norm": 0.7 + 0 * t,
        }
    )
    if not (lti and singlet):  # the LTI's singlet has no CL or CD, as in the real runs
        frame["CL"] = 0.6 + 0.01 * wave
        frame["CD"] = cd + 0.001 * wave
    return frame


def _results(climb_end: float = CLIMB_SEC) -> dict:
    runs = {
        "fc1-singlet": (60.0, 0.1, 6.0, 0.07),
        "case1-clean": (climb_end, 1.0, 4.0, 0.05),
        "case1-iced": (climb_end, 1.0, 4.8, 0.06),
        "case2-iced": (climb_end, 1.0, 4.5, 0.055),
        "case3-clean": (100.0, 0.1, 4.0, 0.05),
        "case3-iced": (100.0, 0.1, 4.8, 0.06),
    }
    out = {"provenance": PROVENANCE, "jsbsim": {}, "lti": {}}
    for name, (end, dt, alpha, cd) in runs.items():
        singlet = name == "fc1-singlet"
        out["jsbsim"][name] = _run(end, dt, alpha=alpha, cd=cd, singlet=singlet)
        out["lti"][name] = _run(end, dt, alpha=alpha + 0.1, cd=cd + 0.001, lti=True, singlet=singlet)
    return out


@pytest.fixture(scope="module")
def results() -> dict:
    return _results()


@pytest.fixture(scope="module")
def figures(results) -> dict[str, Figure]:
    return {name: figure(results, runs, title) for name, title, runs in FIGURES}


def _axes(fig: Figure, ylabel: str) -> list:
    found = [ax for ax in fig.axes if ax.get_ylabel() == ylabel]
    assert found, f"no panel {ylabel!r} in {[ax.get_ylabel() for ax in fig.axes]}"
    return found


def _paper_lines(ax, label: str = PAPER_LABEL) -> list:
    return [line for line in ax.get_lines() if line.get_label() == label]


def _has_level(ax, y: float, label: str = PAPER_LABEL) -> bool:
    """A paper artist of ``ax`` at height ``y`` (a level or a point)."""
    return any(np.allclose(line.get_ydata(), y) for line in _paper_lines(ax, label))


def _has_point(ax, t: float, y: float) -> bool:
    return any(np.allclose(line.get_xdata(), [t]) and np.allclose(line.get_ydata(), [y]) for line in _paper_lines(ax))


# --- the report's figures ----------------------------------------------------------------


def test_case3_figure_draws_the_published_peaks_and_a_zoom(figures):
    fig = figures["fig7-case3.png"]
    c3, t3, c1 = REF.case3, REF.table3, REF.case1
    thetas = _axes(fig, "Pitch attitude (deg)")
    alphas = _axes(fig, "Angle of attack (deg)")
    assert len(thetas) == len(alphas) == 2  # the 100 s panel and the zoom
    for ax in thetas:
        assert _has_level(ax, c3.iced_theta_peak_deg)
        assert _has_point(ax, 0.0, t3.theta_deg)
    for ax in alphas:
        assert _has_level(ax, c3.iced_alpha_peak_deg)
        assert _has_point(ax, 0.0, c1.iced_trim_alpha_deg)
    # The zoom shows the overshoot: its axis ends well before the run, and covers the 4 s.
    zooms = [ax for ax in thetas if ax.get_xlim()[1] < 50.0]
    assert len(zooms) == 1
    assert zooms[0].get_xlim()[1] == pytest.approx(ZOOM_SEC)
    assert ZOOM_SEC > 2 * c3.overshoot_duration_sec
    # The overshoot flown, as the paper gives it, on the elevator panel.
    (elevator,) = _axes(fig, "Pilot elevator input (deg)")
    (segment,) = [line for line in _paper_lines(elevator) if np.allclose(line.get_ydata(), c3.elevator_overshoot_deg)]
    assert np.allclose(segment.get_xdata(), [0.0, c3.overshoot_duration_sec])
    (cas,) = _axes(fig, "Calibrated airspeed (kn)")
    assert _has_level(cas, t3.airspeed_kts)


def test_case3_drag_peak_is_drawn_in_counts_over_the_jsbsim_trims(results, figures):
    c3 = REF.case3
    (ax,) = _axes(figures["fig7-case3.png"], "Drag coefficient (counts)")
    clean = results["jsbsim"]["case3-clean"]["CD"].iloc[0]
    iced = results["jsbsim"]["case1-iced"]["CD"].iloc[0]
    assert _has_level(ax, (clean + c3.drag_peak_above_clean) * COUNTS_PER_UNIT_CD)
    assert _has_level(ax, (iced + c3.drag_peak_above_nominal_iced) * COUNTS_PER_UNIT_CD)
    # The runs themselves in counts.
    ys = np.concatenate([line.get_ydata() for line in ax.get_lines() if line.get_label() == "iced JSBSim"])
    assert np.allclose(ys, results["jsbsim"]["case3-iced"]["CD"] * COUNTS_PER_UNIT_CD)


@pytest.mark.parametrize(("name", "key"), [("fig5-case1.png", "case1"), ("fig6-case2.png", "case2")])
def test_climb_figures_draw_the_published_climb(figures, results, name, key):
    fig, c, t3 = figures[name], REF.case(key), REF.table3
    (roc,) = _axes(fig, "Rate of climb (ft/min)")
    for value in (c.initial_climb_rate_clean_fpm, c.initial_climb_rate_iced_fpm):
        (line,) = [ln for ln in _paper_lines(roc) if np.allclose(ln.get_ydata(), value)]
        assert np.allclose(line.get_xdata(), INITIAL_WINDOW_SEC)  # where the report reads it
    assert _has_point(roc, c.final_climb_rate_after_sec, c.final_climb_rate_below_fpm)
    (altitude,) = _axes(fig, "Altitude (ft)")
    assert _has_point(altitude, CLIMB_SEC, c.altitude_at_700s_iced_ft)
    assert _has_point(altitude, CLIMB_SEC, c.altitude_at_700s_clean_ft)
    (shortfall,) = _axes(fig, "Altitude below the clean airplane (ft)")
    assert _has_point(shortfall, CLIMB_SEC, c.altitude_shortfall_ft)
    (cas,) = _axes(fig, "Calibrated airspeed (kn)")
    assert _has_level(cas, t3.airspeed_kts)
    assert not [ax for ax in fig.axes if "true" in ax.get_ylabel().lower()]  # the hold is calibrated
    (alpha,) = _axes(fig, "Angle of attack (deg)")
    assert _has_point(alpha, 0.0, t3.alpha_deg)
    iced_alpha = c.iced_trim_alpha_deg or t3.alpha_deg + c.alpha_increase_deg
    assert _has_level(alpha, iced_alpha)
    (theta,) = _axes(fig, "Pitch attitude (deg)")
    assert _has_point(theta, 0.0, t3.theta_deg)
    (drag,) = _axes(fig, "Drag coefficient (counts)")
    clean_cd = results["jsbsim"]["case1-clean"]["CD"].iloc[0]
    assert _has_level(drag, (clean_cd + c.drag_increase) * COUNTS_PER_UNIT_CD)


def test_case1_figure_draws_the_largest_elevator_change(figures):
    (ax,) = _axes(figures["fig5-case1.png"], "Pilot elevator input (deg)")
    de = REF.case1.max_elevator_change_deg
    assert _has_level(ax, de) and _has_level(ax, -de)


def test_singlet_figure_draws_table2_and_the_verification_bounds(figures, results):
    fig, fc1, ver = figures["fig4-fc1-singlet.png"], REF.fc1, REF.verification
    (tas,) = _axes(fig, "True airspeed (kn)")  # FC1 is a true airspeed
    assert _has_point(tas, 0.0, fc1.airspeed_true_kts)
    lti = results["lti"]["fc1-singlet"]
    bounds = _paper_lines(tas, BOUND_LABEL)
    dv = ver.max_airspeed_difference_percent / 100
    assert {tuple(np.round(b.get_ydata()[:3], 9)) for b in bounds} == {
        tuple(np.round(lti["true_airspeed_kts"].to_numpy()[:3] * (1 + s * dv), 9)) for s in (-1, 1)
    }
    (alpha,) = _axes(fig, "Angle of attack (deg)")
    assert _has_point(alpha, 0.0, fc1.alpha_deg) and len(_paper_lines(alpha, BOUND_LABEL)) == 2
    (theta,) = _axes(fig, "Pitch attitude (deg)")
    assert _has_point(theta, 0.0, fc1.theta_deg)
    (altitude,) = _axes(fig, "Altitude (ft)")
    (bar,) = _paper_lines(altitude, BOUND_LABEL)
    assert np.allclose(bar.get_xdata(), ver.altitude_difference_time_sec)
    span = np.ptp(bar.get_ydata()) / 2 / np.mean(bar.get_ydata()) * 100
    assert span == pytest.approx(ver.altitude_difference_percent)


def test_units_are_the_reports(figures, results):
    for name, fig in figures.items():
        labels = [ax.get_ylabel() for ax in fig.axes]
        assert "Pitch rate (deg/s)" in labels, name
        assert "Drag coefficient (counts)" in labels, name
        assert not [label for label in labels if "rad" in label], name
    (q,) = _axes(figures["fig7-case3.png"], "Pitch rate (deg/s)")
    (line,) = [ln for ln in q.get_lines() if ln.get_label() == "iced JSBSim"]
    assert np.allclose(line.get_ydata(), np.degrees(results["jsbsim"]["case3-iced"]["q_rad_sec"]))
    (roc,) = _axes(figures["fig5-case1.png"], "Rate of climb (ft/min)")
    (line,) = [ln for ln in roc.get_lines() if ln.get_label() == "clean JSBSim"]
    assert np.allclose(line.get_ydata(), results["jsbsim"]["case1-clean"]["rate_of_climb_fps"] * FPS_TO_FPM)


def test_one_legend_per_figure_naming_the_paper(figures):
    for name, fig in figures.items():
        assert len(fig.legends) == 1, name
        assert not [ax for ax in fig.axes if ax.get_legend() is not None], name
        texts = [t.get_text() for t in fig.legends[0].get_texts()]
        assert PAPER_LABEL in texts and "clean JSBSim" in texts, name
        assert len(texts) == len(set(texts)), name


def test_a_short_run_leaves_out_the_values_after_its_end():
    results = _results(climb_end=60.0)
    fig = figure(results, ("case1-clean", "case1-iced"), "quick")
    (altitude,) = _axes(fig, "Altitude (ft)")
    assert not _paper_lines(altitude)  # 700 s values: not on a 60 s axis
    assert altitude.get_xlim()[1] < 100.0
    (roc,) = _axes(fig, "Rate of climb (ft/min)")
    assert _has_level(roc, REF.case1.initial_climb_rate_clean_fpm)


def test_figure_draws_into_a_given_figure(results):
    fig = Figure()
    _, title, runs = FIGURES[3]
    assert figure(results, runs, title, fig=fig) is fig
    assert fig.get_suptitle() == title and len(fig.axes) == 10


@pytest.mark.slow
def test_case3_figure_from_short_real_runs():
    from pyicing.paper import lti
    from pyicing.paper.cases import run_case

    end = ZOOM_SEC
    results = {"jsbsim": {}, "lti": {}}
    for name in ("case3-clean", "case3-iced"):
        results["jsbsim"][name] = run_case(name, end_time_sec=end)
        results["lti"][name] = lti.simulate(lti.table3_condition(), CASES[name], end_time_sec=end)
    fig = figure(results, ("case3-clean", "case3-iced"), "case 3, short")
    for ax in _axes(fig, "Pitch attitude (deg)"):
        assert _has_level(ax, REF.case3.iced_theta_peak_deg)
        # The published peak lies inside the panel's range: a reader sees the gap.
        assert ax.get_ylim()[0] < REF.case3.iced_theta_peak_deg < ax.get_ylim()[1]
    (cas,) = _axes(fig, "Calibrated airspeed (kn)")
    (line,) = [ln for ln in cas.get_lines() if ln.get_label() == "iced JSBSim"]
    assert np.allclose(line.get_ydata(), results["jsbsim"]["case3-iced"]["calibrated_airspeed_kts"])
    assert len(fig.legends) == 1


# --- the studies' figures ----------------------------------------------------------------


def _map_table(steps: int = 3) -> pd.DataFrame:
    ws = np.linspace(0.0, 1.0, steps)
    rows = []
    for w in ws:
        for t in ws:
            ok = not (w == 1.0 and t == 1.0)
            rows.append(
                {
                    "wing_severity": w,
                    "tail_severity": t,
                    "status": "ok" if ok else "failed",
                    "duration_sec": CLIMB_SEC,
                    "initial_rate_of_climb_fpm": 200.0 - 100 * w - 50 * t if ok else np.nan,
                    "altitude_shortfall_ft": 800 * w + 300 * t if ok else np.nan,
                    "drag_increase_counts": 90 * w + 10 * t if ok else np.nan,
                    "trim_alpha_increase_deg": 0.8 * w + 0.1 * t if ok else np.nan,
                    "min_wing_stall_margin_deg": 5.0 - 3 * w if ok else np.nan,
                    "min_tail_stall_margin_deg": 8.0 - 4 * t if ok else np.nan,
                }
            )
    rows[1]["status"] = "stalled"
    table = pd.DataFrame(rows)
    table.attrs["provenance"] = PROVENANCE
    return table


def _overshoot_table() -> pd.DataFrame:
    rows = []
    for sev in (0.0, 0.5, 1.0):
        for dur in (1.0, 4.0):
            for size in (1.0, 2.0, 3.0):
                status = "ok" if size <= 3 - 2 * sev else "stalled"
                if sev == 1.0 and size == 3.0 and dur == 4.0:
                    status = "diverged"
                rows.append(
                    {
                        "overshoot_deg": -size,
                        "overshoot_duration_sec": dur,
                        "wing_severity": sev,
                        "tail_severity": sev,
                        "status": status,
                        "peak_alpha_deg": np.nan if status == "diverged" else 5 + size + sev,
                    }
                )
    table = pd.DataFrame(rows)
    table.attrs["provenance"] = PROVENANCE
    return table


def test_cell_edges_are_half_a_step_outside_the_grid():
    assert np.allclose(cell_edges([0.0, 0.5, 1.0]), [-0.25, 0.25, 0.75, 1.25])
    assert np.allclose(cell_edges([1.0, 2.0, 4.0]), [0.5, 1.5, 3.0, 5.0])
    assert np.allclose(cell_edges([0.3]), [-0.2, 0.8])


def _column_of(ax) -> str:
    """The table column a map panel shows, by its title."""
    (col,) = [c for c, title, unit in MAP_PANELS if ax.get_title() == f"{title} ({unit})"]
    return col


def test_heat_map_cells_are_centred_on_the_grid_with_severities_on_the_axes():
    table = _map_table(3)
    grid = np.array([0.0, 0.5, 1.0])
    fig = plot_maps(table)
    maps = [ax for ax in fig.axes if ax.get_xlabel() == "wing severity"]
    assert len(maps) == 6
    for ax in maps:
        assert ax.get_ylabel() == "tail severity"
        (mesh,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
        coords = mesh.get_coordinates()  # (rows + 1, cols + 1, 2) corners
        xs, ys = coords[0, :, 0], coords[:, 0, 1]
        step = grid[1] - grid[0]
        assert np.allclose(xs, np.concatenate(([grid[0] - step / 2], grid + step / 2)))
        assert np.allclose(ys, xs)
        assert np.allclose(ax.get_xticks(), grid) and np.allclose(ax.get_yticks(), grid)
        # Cell (row tail, column wing) holds that point's value.
        values = mesh.get_array().reshape(3, 3)
        col = _column_of(ax)
        expected = table.set_index(["tail_severity", "wing_severity"])[col]
        assert values[0, 2] == pytest.approx(expected[(0.0, 1.0)])
        assert np.ma.is_masked(values[2, 2])  # the failed point has no value
    colorbar_labels = {ax.get_ylabel() for ax in fig.axes if ax not in maps}
    assert {"ft/min", "ft", "counts", "deg"} <= colorbar_labels
    assert len(fig.legends) == 1 and not [ax for ax in fig.axes if ax.get_legend() is not None]


def test_failed_and_stalled_points_are_marked():
    fig = plot_maps(_map_table(3))
    failed_label = STATUS_MARKS["failed"][1]
    stalled_label = STATUS_MARKS["stalled"][1]
    for ax in [ax for ax in fig.axes if ax.get_xlabel() == "wing severity"]:
        (failed,) = [ln for ln in ax.get_lines() if ln.get_label() == failed_label]
        assert failed.get_marker() == "x"
        assert (list(failed.get_xdata()), list(failed.get_ydata())) == ([1.0], [1.0])
        (stalled,) = [ln for ln in ax.get_lines() if ln.get_label() == stalled_label]
        assert (list(stalled.get_xdata()), list(stalled.get_ydata())) == ([0.0], [0.5])
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert failed_label in texts and stalled_label in texts


def test_heat_maps_carry_the_papers_cases():
    fig = plot_maps(_map_table(3))
    (ax,) = [ax for ax in fig.axes if ax.get_title().startswith("Initial rate of climb")]
    stars = [ln for ln in ax.get_lines() if ln.get_label() == MAP_PAPER_LABEL]
    where = {(float(s.get_xdata()[0]), float(s.get_ydata()[0])) for s in stars}
    assert where == {(REF.case(k).wing_severity, REF.case(k).tail_severity) for k in ("case1", "case2")}
    texts = " ".join(t.get_text() for t in ax.texts)
    assert f"{REF.case1.initial_climb_rate_iced_fpm:g}" in texts
    # The shortfall is the paper's only when the map flew its 700 s climb.
    short = _map_table(3).assign(duration_sec=60.0)
    fig = plot_maps(short)
    (ax,) = [ax for ax in fig.axes if ax.get_title().startswith("Altitude shortfall")]
    assert not [ln for ln in ax.get_lines() if ln.get_label() == MAP_PAPER_LABEL]


def test_envelope_maps_are_centred_and_mark_diverged_points():
    table = _overshoot_table()
    fig = plot_envelope(table)
    maps = [ax for ax in fig.axes if ax.get_title().startswith("Peak alpha")]
    assert len(maps) == 2
    for ax in maps:
        (mesh,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
        coords = mesh.get_coordinates()
        assert np.allclose(coords[0, :, 0], [-0.25, 0.25, 0.75, 1.25])  # severity 0, 0.5, 1
        assert np.allclose(coords[:, 0, 1], [0.5, 1.5, 2.5, 3.5])  # sizes 1, 2, 3 deg
        assert np.allclose(ax.get_xticks(), [0.0, 0.5, 1.0]) and np.allclose(ax.get_yticks(), [1.0, 2.0, 3.0])
    (held4,) = [ax for ax in maps if "held 4 s" in ax.get_title()]
    (diverged,) = [ln for ln in held4.get_lines() if ln.get_label() == STATUS_MARKS["diverged"][1]]
    assert diverged.get_marker() == "x" and list(diverged.get_ydata()) == [3.0]
    # The paper's case 3 on the map of its duration, at its overshoot.
    c3 = REF.case3
    assert c3.overshoot_duration_sec == 4.0  # the synthetic table has that duration
    (star,) = [ln for ln in held4.get_lines() if ln.get_label() == MAP_PAPER_LABEL]
    assert list(star.get_ydata()) == [abs(c3.elevator_overshoot_deg)]
    assert f"{c3.iced_alpha_peak_deg:g}" in " ".join(t.get_text() for t in held4.texts)
    # The colour bar has its unit; the line panel has the severities as ticks.
    assert "peak alpha (deg)" in {ax.get_ylabel() for ax in fig.axes}
    (lines,) = [ax for ax in fig.axes if ax.get_title() == "Largest safe overshoot"]
    assert np.allclose(lines.get_xticks(), [0.0, 0.5, 1.0])
    assert len(fig.legends) == 1 and not [ax for ax in fig.axes if ax.get_legend() is not None]


def test_a_papers_case_outside_the_map_is_left_out():
    table = _map_table(3)
    table = table[table["wing_severity"] == 0.0]  # one wing severity: cells -0.5 .. 0.5
    fig = plot_maps(table)
    for ax in [ax for ax in fig.axes if ax.get_xlabel() == "wing severity"]:
        assert not [ln for ln in ax.get_lines() if ln.get_label() == MAP_PAPER_LABEL]
        assert np.allclose(ax.get_xlim(), [-0.5, 0.5])


@pytest.mark.slow
def test_study_commands_write_the_format_and_dpi_asked(tmp_path):
    from pyicing.cli.main import main

    sweep = tmp_path / "sweep"
    common = ["--workers", "1", "--format", "svg", "--dpi", "50"]
    assert (
        main(["sweep", "--wing-steps", "1", "--tail-steps", "2", "--duration-sec", "5", "--out", str(sweep), *common])
        == 0
    )
    assert _provenance_of(sweep / "severity-maps.svg")["parameters"]["duration_sec"] == 5.0
    over = tmp_path / "overshoot"
    args = ["overshoot", "--sizes-deg", "-1", "--durations-sec", "1", "--severities", "0", "--run-time-sec", "2"]
    assert main([*args, "--out", str(over), "--workers", "1", "--format", "pdf"]) == 0
    assert "model_sha256" in _provenance_of(over / "overshoot-envelope.pdf")
    assert not list(tmp_path.rglob("*.png"))


def test_study_plots_draw_into_a_given_figure():
    fig = Figure()
    assert plot_maps(_map_table(2), fig=fig) is fig
    fig = Figure()
    assert plot_envelope(_overshoot_table(), fig=fig) is fig


# --- the files ---------------------------------------------------------------------------


def _small_figure() -> Figure:
    fig = Figure(figsize=(2, 2))
    fig.subplots().plot([0, 1], [0, 1])
    return fig


def _provenance_of(path) -> dict:
    """The provenance stored in a figure file, read back by the format's own means."""
    fmt = path.suffix[1:]
    if fmt == "png":
        with Image.open(path) as png:
            assert png.format == "PNG"
            return json.loads(png.text["Description"])
    if fmt == "svg":
        root = ET.parse(path).getroot()
        assert root.tag == "{http://www.w3.org/2000/svg}svg"
        (description,) = root.iter("{http://purl.org/dc/elements/1.1/}description")
        return json.loads(description.text)
    data = path.read_bytes()
    assert data.startswith(b"%PDF-")
    return json.loads(_pdf_string(data, b"/Subject"))


def _pdf_string(data: bytes, key: bytes) -> str:
    """The literal string after ``key`` in a PDF's document information (its escapes undone)."""
    i = data.index(key + b" (") + len(key) + 2
    out = bytearray()
    while data[i : i + 1] != b")":
        if data[i : i + 1] == b"\\":
            i += 1
        out += data[i : i + 1]
        i += 1
    return out.decode("ascii")


@pytest.mark.parametrize("fmt", FIGURE_FORMATS)
def test_write_figure_writes_each_format_with_its_provenance(tmp_path, fmt):
    path = write_figure(tmp_path / f"f.{fmt}", _small_figure(), PROVENANCE, dpi=50)
    assert _provenance_of(path) == PROVENANCE
    assert [p.name for p in tmp_path.iterdir()] == [f"f.{fmt}"]  # no temporary left
    if fmt == "pdf":
        assert "provenance" in _pdf_string(path.read_bytes(), b"/Keywords")


def test_dpi_sets_a_pngs_pixels(tmp_path):
    assert DEFAULT_DPI == 300
    for dpi in (50, 100):
        with Image.open(write_figure(tmp_path / f"{dpi}.png", _small_figure(), PROVENANCE, dpi)) as png:
            assert png.size == (2 * dpi, 2 * dpi)
    with Image.open(write_figure(tmp_path / "default.png", _small_figure(), PROVENANCE)) as png:
        assert png.size == (2 * DEFAULT_DPI, 2 * DEFAULT_DPI)


@pytest.mark.parametrize(("name", "dpi"), [("f.jpg", 100), ("f", 100), ("f.png", 0), ("f.png", float("nan"))])
def test_write_figure_refuses_other_formats_and_bad_dpi(tmp_path, name, dpi):
    with pytest.raises(OutputError):
        write_figure(tmp_path / name, _small_figure(), PROVENANCE, dpi)
    assert not list(tmp_path.iterdir())


def test_report_figures_are_written_in_the_format_asked(tmp_path, results):
    paths = write_figures(results, tmp_path, "svg", dpi=50)
    assert [p.name for p in paths] == [figure_file(name, "svg") for name, _, _ in FIGURES]
    for path in paths:
        assert _provenance_of(path) == PROVENANCE
    with pytest.raises(ValueError):
        write_figures(results, tmp_path, "gif")


def test_study_figures_are_written_in_the_format_asked(tmp_path):
    maps = write_maps(_map_table(2), tmp_path, "pdf", dpi=50)
    envelope = write_envelope(_overshoot_table(), tmp_path, "png", dpi=50)
    assert (maps.name, envelope.name) == ("severity-maps.pdf", "overshoot-envelope.png")
    assert _provenance_of(maps) == _provenance_of(envelope) == PROVENANCE


def test_no_backend_is_selected(tmp_path):
    """Importing the figure modules, drawing and writing every format leave the backend as
    the user set it (MPLBACKEND=svg here)."""
    code = (
        "import matplotlib\n"
        "before = matplotlib.get_backend()\n"
        "import pyicing.paper.report.figures, pyicing.studies.plots, pyicing.studies.commands\n"
        "from matplotlib.figure import Figure\n"
        "from pyicing.core.outputs import write_figure\n"
        "fig = Figure()\n"
        "fig.subplots().plot([0, 1])\n"
        "for fmt in ('png', 'svg', 'pdf'):\n"
        f"    write_figure({str(tmp_path)!r} + '/f.' + fmt, fig, {{}}, 20)\n"
        "assert matplotlib.get_backend() == before == 'svg', (before, matplotlib.get_backend())\n"
    )
    env = {**os.environ, "MPLBACKEND": "svg"}
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_the_package_never_imports_pyplot_nor_selects_a_backend():
    """By its source: python-control imports pyplot itself, so the process cannot show it."""
    offenders = []
    for path in sorted((REPO / "pyicing").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [f"{node.module}.{a.name}" for a in node.names]
            elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "use":
                names = [ast.unparse(node.func)]
            offenders += [f"{path.name}:{node.lineno}: {n}" for n in names if "pyplot" in n or n == "matplotlib.use"]
    assert not offenders
