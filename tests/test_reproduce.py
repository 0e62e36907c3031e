"""`pyicing reproduce` end to end, shortened (cases cut at 60 s)."""

from __future__ import annotations

import pytest

from pyicing.cli import main
from pyicing.paper import load_paper_reference
from pyicing.reproduce import Row, metrics, run_all, targets

pytestmark = pytest.mark.slow

# Every published result of READING-NOTES.md that a 60 s run can show, by report row.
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


def test_quick_reproduce_writes_report_figures_and_csvs(tmp_path, capsys):
    assert main(["reproduce", "--quick", "--out", str(tmp_path)]) == 0
    report = (tmp_path / "report.md").read_text()
    assert "| quantity | unit | paper | pyicing JSBSim | pyicing LTI |" in report
    for row in EXPECTED_ROWS:
        assert f"| {row}" in report, row
    for fig in ("fig4-fc1-singlet.png", "fig5-case1.png", "fig6-case2.png", "fig7-case3.png"):
        assert (tmp_path / fig).stat().st_size > 10_000
    assert (tmp_path / "case1-iced-jsbsim.csv").is_file() and (tmp_path / "case1-iced-lti.csv").is_file()
    assert "JSBSim case3-iced" in capsys.readouterr().err  # progress on the terminal


# Inputs of the maneuvers and times, not results: they set up the runs.
NOT_RESULTS = {
    "wing_severity",
    "tail_severity",
    "elevator_overshoot_deg",
    "overshoot_duration_sec",
    "final_climb_rate_after_sec",
    "altitude_difference_time_sec",
}


def test_full_report_holds_every_published_result():
    """The issue: the report's table holds every number of READING-NOTES.md's "Published
    results" (stored in paper_reference.toml) and the modal values, each beside a
    JSBSim or LTI figure (or a note saying why there is none)."""
    rows = metrics(run_all())
    ref = load_paper_reference()
    for section in ("modes_fc1", "case1", "case2", "case3", "verification"):
        for key, value in ref[section].items():
            if key in NOT_RESULTS or not isinstance(value, float):
                continue
            scale = 1e4 if "drag" in key else 1.0  # drag in counts in the report
            matching = [r for r in rows if r.paper is not None and abs(r.paper - value * scale) < 1e-9]
            assert matching, f"{section}.{key} = {value} has no row"
            assert any(r.jsbsim is not None or r.lti is not None or r.note for r in matching)


def test_targets_are_judged_against_the_issues_tolerances():
    rows = [
        Row("case 1 trim alpha increase", "deg", 0.7, 0.84, 0.86),  # 0.14 off: met; 0.16 off: missed
        Row("case 1 drag increase", "counts", 320.0, None, 272.5),  # 14.8 % low: met
        Row("case1-iced largest airspeed deviation from 113 KCAS", "kn", None, 5.0, None),  # not below 5
        Row("case 3 iced pitch attitude peak, iced minus clean", "deg", None, 0.1, None),
    ]
    judged = {(t.quantity, t.side): t.met for t in targets(rows)}
    assert judged == {
        ("case 1 trim alpha increase", "jsbsim"): True,
        ("case 1 trim alpha increase", "lti"): False,
        ("case 1 drag increase", "lti"): True,
        ("case1-iced largest airspeed deviation from 113 KCAS", "jsbsim"): False,
        ("case 3 iced pitch attitude peak, iced minus clean", "jsbsim"): True,
    }
