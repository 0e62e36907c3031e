"""`pyicing reproduce` (the pyicing.paper.report package): end to end shortened (cases cut at
60 s) and full, the targets' row ids, the output checks and the provenance."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time
import tomllib

import pandas as pd
import pytest
from conftest import REPO
from PIL import Image

from pyicing.cli.main import main
from pyicing.core.errors import OutputError
from pyicing.core.outputs import write_atomic as _atomic
from pyicing.paper.numbers import reference_text
from pyicing.paper.report import Row, metrics, run_all, targets
from pyicing.paper.report import commands as report_commands
from pyicing.paper.report.figures import FIGURES
from pyicing.paper.report.rows import cell, fmt
from pyicing.paper.report.targets import GOALS, TARGET_ROW_IDS
from pyicing.paper.report.writers import check_out_dir, report_text

# Every published result of the paper (docs/paper-data.md) that a 60 s run can show, by report row.
EXPECTED_ROWS = (
    "FC1 short period natural frequency",
    "FC1 short period damping",
    "FC1 phugoid natural frequency",
    "FC1 phugoid damping",
    "FC1 singlet NRMS difference of alpha",
    "clean initial rate of climb",
    "case 1 iced initial rate of climb",
    "case 1 initial rate-of-climb loss",
    "case 1 drag increase",
    "case 1 trim alpha increase",
    "case 2 iced initial rate of climb",
    "case 2 drag increase",
    "case 2 trim alpha increase",
    "case 3 iced pitch attitude peak",
    "case 3 iced angle-of-attack peak",
)
PROVENANCE_KEYS = ("pyicing_version", "git_describe", "model_sha256", "jsbsim_version", "parameters")


@pytest.fixture(scope="module")
def full_results():
    """A full run (about 10 s): the only run that has every row."""
    return run_all()


@pytest.fixture(scope="module")
def full_rows(full_results):
    return metrics(full_results)


@pytest.mark.slow
def test_quick_reproduce_writes_report_figures_and_csvs(tmp_path, capsys):
    assert main(["reproduce", "--quick", "--out", str(tmp_path)]) == 0
    report = (tmp_path / "report.md").read_text()
    assert "| quantity | unit | paper | pyicing JSBSim | pyicing LTI |" in report
    for row in EXPECTED_ROWS:
        assert f"| {row}" in report, row
    for name, _, _ in FIGURES:
        assert (tmp_path / name).stat().st_size > 10_000
    assert (tmp_path / "case1-iced-jsbsim.csv").is_file() and (tmp_path / "case1-iced-lti.csv").is_file()
    captured = capsys.readouterr()
    assert "JSBSim case3-iced" in captured.err  # progress on the terminal
    # stdout: the verdict and the summary table, then where the report and figures are; not the report.
    out = captured.out
    assert out.startswith("**") and re.match(r"\*\*\d+ of \d+ targets met", out)
    assert len(out.encode()) < 3072 and "Provenance" not in out and "## Notes" not in out
    assert f"full report: {tmp_path / 'report.md'}" in out and f"figures and CSVs: {tmp_path}" in out
    assert _summary_block(out) == _summary_block(report)
    # The report leads with the verdict and the summary; every row follows.
    headings = re.findall(r"^#+ .*$", report, re.M)
    assert headings[:3] == ["# pyicing reproduce", "## Summary", "## Every row"], headings
    assert not [h for h in headings if "issue" in h.lower()]
    summary = report.index("## Summary")
    verdict = report.index("targets met", summary)
    assert summary < verdict < report.index("| target | unit | paper |") < report.index("## Every row")
    assert report.index("## Every row") < report.index("# pyicing_version") < report.index("| quantity | unit |")
    assert "Quick run: 2 targets need the full cases" in report  # the two 700 s altitude shortfalls
    # Provenance: the report states it, with the run's parameters.
    for key in PROVENANCE_KEYS[:-1]:
        assert f"\n# {key}: " in report, key
    assert "\n# parameters.quick: True\n" in report
    # The drag-against-climb argument is written once; rows point to it.
    assert report.count("## Drag against climb") == 1
    assert report.count("cannot both hold") == 1
    assert 'see "Drag against climb"' in report


@pytest.mark.slow
def test_run_all_frames_and_files_carry_provenance(tmp_path):
    from pyicing.paper.report import write_report

    results = run_all(quick=True)
    frame = results["jsbsim"]["case1-iced"]
    prov = frame.attrs["provenance"]
    assert set(PROVENANCE_KEYS) <= set(prov)
    assert prov["parameters"] == {"quick": True, "case": "case1-iced", "model": "jsbsim"}
    write_report(results, tmp_path)
    path = tmp_path / "case1-iced-jsbsim.csv"
    head = path.read_text().splitlines()[: len(prov) + 2]
    assert head[0] == f"# pyicing_version: {prov['pyicing_version']}"
    assert f"# model_sha256: {prov['model_sha256']}" in head
    # Read back with the project's convention, the data are the run's, to the last bit
    # (the CSV holds repr-exact floats).
    back = pd.read_csv(path, comment="#")
    pd.testing.assert_frame_equal(back, frame, check_dtype=False, check_exact=True)
    with Image.open(tmp_path / "fig5-case1.png") as png:
        assert json.loads(png.text["Description"]) == json.loads(json.dumps(results["provenance"]))
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary left


# Inputs of the maneuvers and times, not results: they set up the runs.
NOT_RESULTS = {
    "wing_severity",
    "tail_severity",
    "elevator_overshoot_deg",
    "overshoot_duration_sec",
    "final_climb_rate_after_sec",
    "altitude_difference_time_sec",
}


@pytest.mark.slow
def test_full_report_holds_every_published_result(full_rows):
    """The report's table holds every published number of the paper ("Published
    results" (stored in paper_reference.toml) and the modal values, each beside a
    JSBSim or LTI figure (or a note saying why there is none)."""
    ref = tomllib.loads(reference_text())  # the TOML read directly, not through pyicing.paper.numbers
    for section in ("modes_fc1", "case1", "case2", "case3", "verification"):
        for key, value in ref[section].items():
            if key in NOT_RESULTS or not isinstance(value, float):
                continue
            scale = 1e4 if "drag" in key else 1.0  # drag in counts in the report
            matching = [r for r in full_rows if r.paper is not None and abs(r.paper - value * scale) < 1e-9]
            assert matching, f"{section}.{key} = {value} has no row"
            assert any(r.jsbsim is not None or r.lti is not None or r.note for r in matching)


@pytest.mark.slow
def test_every_row_id_is_unique(full_rows):
    ids = [r.row_id for r in full_rows]
    assert all(ids), "a row without an id"
    assert sorted(i for i in set(ids) if ids.count(i) > 1) == []


@pytest.mark.slow
def test_every_target_names_a_row_of_the_full_report(full_rows):
    ids = {r.row_id for r in full_rows}
    assert sorted(TARGET_ROW_IDS - ids) == []
    # Each target is judged on the full report: none silently dropped.
    assert len(targets(full_rows)) == len(GOALS)


def _summary_block(text: str) -> list[str]:
    """The verdict line and the summary table's lines, as they open ``text``'s summary."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if re.match(r"\*\*\d+ of \d+ targets met", line))
    end = start + 2
    while end < len(lines) and lines[end].startswith("|"):
        end += 1
    return lines[start:end]


def _summary_table(text: str) -> list[list[str]]:
    """The summary table's body rows as cells (an escaped bar stays in its cell)."""
    block = _summary_block(text)
    assert block[2].startswith("| target | unit | paper | JSBSim | LTI | JSBSim - paper | LTI - paper |")
    return [[c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]] for line in block[4:]]


def _published() -> dict[str, float]:
    """The paper's value of each row a target compares with it, read from the TOML here (in
    the report's units: drag in counts, the rate-of-climb loss as clean minus iced)."""
    ref = tomllib.loads((REPO / "pyicing" / "data" / "paper_reference.toml").read_text(encoding="utf-8"))
    out = {
        "clean.initial_rate_of_climb": ref["case1"]["initial_climb_rate_clean_fpm"],
        "case3.iced_theta_peak": ref["case3"]["iced_theta_peak_deg"],
    }
    for key in ("case1", "case2"):
        c = ref[key]
        out[f"{key}.initial_rate_of_climb_loss"] = c["initial_climb_rate_clean_fpm"] - c["initial_climb_rate_iced_fpm"]
        out[f"{key}.altitude_shortfall"] = c["altitude_shortfall_ft"]
        out[f"{key}.drag_increase"] = c["drag_increase"] * 1e4
        out[f"{key}.trim_alpha_increase"] = c["alpha_increase_deg"]
    return out


def _expected_met(goal, value: float, paper: float | None) -> bool:
    """The bound of ``goal`` recomputed: |value - paper| <= tolerance, or the one-sided bound."""
    if goal.upper is not None:
        return value < goal.upper
    if goal.lower is not None:
        return value > goal.lower
    tolerance = goal.relative * abs(paper) if goal.relative is not None else goal.absolute
    return abs(value - paper) <= tolerance


@pytest.fixture(scope="module")
def full_report(full_results, full_rows):
    """report.md's text of the full run (written in memory: no figures needed)."""
    return report_text(full_results, full_rows, targets(full_rows))


@pytest.mark.slow
def test_the_report_opens_with_the_verdict_and_the_summary(full_report):
    lines = full_report.splitlines()
    first = lines.index("## Summary")
    assert [line for line in lines[:first] if line.startswith("#")] == ["# pyicing reproduce"]
    n = {side: sum(g.side == side for g in GOALS) for side in ("jsbsim", "lti")}
    pattern = rf"\*\*\d+ of {len(GOALS)} targets met \(JSBSim \d+ of {n['jsbsim']}, LTI \d+ of {n['lti']}\)\.\*\*"
    assert re.fullmatch(pattern, lines[first + 2]), lines[first + 2]
    assert lines[first + 4].startswith("| target |")  # the table directly below the verdict
    assert full_report.index("| target |") < full_report.index("| quantity |") < full_report.index("## Notes")


@pytest.mark.slow
def test_every_target_appears_once_in_the_summary(full_report, full_rows):
    labels = [cells[0] for cells in _summary_table(full_report)]
    by_id = {r.row_id: r for r in full_rows}
    for row_id in TARGET_ROW_IDS:
        assert labels.count(cell(by_id[row_id].quantity)) == 1, row_id
    assert len(labels) == len(TARGET_ROW_IDS)


@pytest.mark.slow
def test_the_met_column_agrees_with_the_bounds(full_report, full_rows):
    by_label = {cell(r.quantity): r for r in full_rows}
    goals = {(g.row_id, g.side): g for g in GOALS}
    published = _published()
    met_cells = []
    for cells in _summary_table(full_report):
        row = by_label[cells[0]]
        paper = published.get(row.row_id)
        if paper is not None:
            assert row.paper == pytest.approx(paper, rel=1e-12), row.row_id
        # The numbers shown: paper, each model, each model minus the paper.
        shown = [row.paper, row.jsbsim, row.lti]
        shown += [None if v is None or row.paper is None else v - row.paper for v in (row.jsbsim, row.lti)]
        assert cells[2:7] == ["" if v is None else fmt(v) for v in shown], row.row_id
        for side, met in (("jsbsim", cells[7]), ("lti", cells[8])):
            goal = goals.get((row.row_id, side))
            if goal is None:
                assert met == "", (row.row_id, side)
                continue
            expected = _expected_met(goal, getattr(row, side), paper)
            assert met == ("yes" if expected else "**no**"), (row.row_id, side)
            met_cells.append(expected)
            if not expected:
                assert "missed: " in cells[9] and "not explained" not in cells[9], row.row_id
    assert len(met_cells) == len(GOALS)
    verdict = _summary_block(full_report)[0]
    assert verdict.startswith(f"**{sum(met_cells)} of {len(GOALS)} targets met")


def test_targets_are_judged_against_the_issues_tolerances():
    rows = [
        # 0.14 off: met; 0.16 off: missed
        Row("case 1 trim alpha increase", "deg", 0.7, 0.84, 0.86, row_id="case1.trim_alpha_increase"),
        Row("case 1 drag increase", "counts", 320.0, None, 272.5, row_id="case1.drag_increase"),  # 14.8 % low: met
        Row(  # not below 5
            "case1-iced largest airspeed deviation from 113 KCAS",
            "kn",
            None,
            5.0,
            None,
            row_id="case1-iced.airspeed_deviation",
        ),
        Row(
            "case 3 iced pitch attitude peak, iced minus clean",
            "deg",
            None,
            0.1,
            None,
            row_id="case3.theta_peak_iced_minus_clean",
        ),
    ]
    judged = {(t.quantity, t.side): t.met for t in targets(rows)}
    assert judged == {
        ("case 1 trim alpha increase", "jsbsim"): True,
        ("case 1 trim alpha increase", "lti"): False,
        ("case 1 drag increase", "lti"): True,
        ("case1-iced largest airspeed deviation from 113 KCAS", "jsbsim"): False,
        ("case 3 iced pitch attitude peak, iced minus clean", "jsbsim"): True,
    }


def test_a_reworded_row_keeps_its_target():
    """Targets follow the row id: a new label is judged (and shown) as before."""
    row = Row("iced trim angle, change", "deg", 0.7, 0.84, None, row_id="case1.trim_alpha_increase")
    (judged,) = targets([row])
    assert (judged.quantity, judged.row_id, judged.met) == ("iced trim angle, change", row.row_id, True)


def test_importing_the_report_selects_no_backend():
    """The package must leave matplotlib's backend alone. With MPLBACKEND=svg a forced
    ``matplotlib.use("Agg")`` (the old pyicing.reproduce) turns the backend to agg, so
    this check can fail; with MPLBACKEND unset both would resolve to agg headless."""
    code = (
        "import matplotlib, pyicing.paper.report, pyicing.paper.report.commands, pyicing.paper.report.figures;"
        "print(matplotlib.get_backend())"
    )
    env = {**os.environ, "MPLBACKEND": "svg"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    assert done.stdout.strip() == "svg"


@pytest.fixture
def no_computation(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("the cases were run before --out was checked")

    monkeypatch.setattr(report_commands, "run_all", refuse)


@pytest.mark.parametrize("under", ["", "sub"])
def test_unwritable_out_fails_at_once_before_computing(tmp_path, capsys, no_computation, under):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a directory\n")
    out = blocker / under if under else blocker
    start = time.perf_counter()
    assert main(["reproduce", "--out", str(out)]) == 2
    # Checking a path takes milliseconds; the cases take seconds (a second is generous).
    assert time.perf_counter() - start < 1.0
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("pyicing reproduce: ") and str(out) in err
    assert blocker.read_text() == "not a directory\n"


def test_check_out_dir_creates_a_missing_directory(tmp_path):
    out = tmp_path / "new" / "report"
    assert check_out_dir(out) == out and out.is_dir()
    assert list(out.iterdir()) == []  # the write check leaves nothing behind


def test_a_failed_write_leaves_neither_a_file_nor_a_temporary(tmp_path):
    target = tmp_path / "report.md"

    def fail(tmp):
        tmp.write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        _atomic(target, fail)
    assert list(tmp_path.iterdir()) == []


def test_out_under_a_file_is_an_output_error(tmp_path):
    (tmp_path / "f").write_text("")
    with pytest.raises(OutputError, match="under"):
        check_out_dir(tmp_path / "f" / "x" / "y")
