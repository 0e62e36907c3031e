"""`pyicing reproduce` (the pyicing.report package): end to end shortened (cases cut at
60 s) and full, the targets' row ids, the output checks and the provenance."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import pandas as pd
import pytest
from PIL import Image

from pyicing.cli import main
from pyicing.errors import OutputError
from pyicing.outputs import write_atomic as _atomic
from pyicing.paper import load_paper_reference
from pyicing.report import Row, metrics, run_all, targets
from pyicing.report import commands as report_commands
from pyicing.report.figures import FIGURES
from pyicing.report.targets import GOALS, TARGET_ROW_IDS
from pyicing.report.writers import check_out_dir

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
def full_rows():
    """The rows of a full run (about 10 s): the only run that has every row."""
    return metrics(run_all())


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
    assert captured.out.startswith("# pyicing reproduce")  # the report on stdout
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
    from pyicing.report import write_report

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
    """The issue: the report's table holds every published number of the paper ("Published
    results" (stored in paper_reference.toml) and the modal values, each beside a
    JSBSim or LTI figure (or a note saying why there is none)."""
    ref = load_paper_reference()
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
    assert len(targets(full_rows)) == len(GOALS) + 1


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
        "import matplotlib, pyicing.report, pyicing.report.commands, pyicing.report.figures;"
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
