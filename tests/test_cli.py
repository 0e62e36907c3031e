"""The command line, and the trim values the shipped reset files and script carry."""

from __future__ import annotations

import re

import pandas as pd
import pytest
from conftest import REPO
from lxml import etree

from pyicing import conditions
from pyicing.cli import main
from pyicing.trim import trim


def test_linear_fc1_prints_matrices_beside_the_paper(capsys):
    assert main(["linear", "--condition", "FC1"]) == 0
    out = capsys.readouterr().out
    assert "A matrix at FC1" in out and "B matrix" in out
    # The paper's FC1 entries and Eq. (11)-(12) appear beside ours.
    for text in ("17.4400", "-6.8100", "-6.8600", "paper Eq. (11)-(12)", "2.94", "0.510", "0.065"):
        assert text in out
    assert re.search(r"short_period\s+wn rad/s\s+2\.9\d", out)


def test_linear_fc2(capsys):
    assert main(["linear", "--condition", "FC2"]) == 0
    assert "-8.7100" in capsys.readouterr().out


def test_trim_table3_prints_the_papers_alpha_and_theta(capsys):
    assert main(["trim", "--condition", "table3"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"alpha\s+deg\s+\S+\s+4\.660", out)
    assert re.search(r"theta\s+deg\s+\S+\s+5\.480", out)


def test_trim_from_explicit_arguments(capsys):
    args = [
        "trim",
        "--altitude-ft",
        "15000",
        "--airspeed-kts",
        "113",
        "--airspeed-type",
        "calibrated",
        "--weight-lbs",
        "8704",
        "--cg",
        "0.34",
        "--throttle",
        "1",
    ]
    assert main(args) == 0
    assert "rate of climb" in capsys.readouterr().out


def test_trim_failure_is_reported_not_raised(capsys):
    args = ["trim", "--altitude-ft", "15000", "--airspeed-kts", "40", "--weight-lbs", "8704", "--cg", "0.34"]
    assert main(args) == 1  # a computation that failed, not a usage error (2)
    assert "trim failed" in capsys.readouterr().err


def test_reset_file_written_by_the_cli_loads_in_jsbsim(tmp_path, capsys):
    path = tmp_path / "reset.xml"
    assert main(["trim", "--condition", "table2", "--reset-file", str(path)]) == 0
    etree.parse(str(path))  # well-formed (no "--" in comments)
    assert "fcs/throttle-cmd-norm" in capsys.readouterr().out


def _reset_value(name: str, tag: str) -> float:
    return float(etree.parse(str(REPO / "aircraft" / "c208b" / f"reset-{name}.xml")).findtext(tag))


@pytest.mark.parametrize("name", ["table2", "table3"])
def test_shipped_reset_files_hold_the_current_trim(model, name):
    """Regenerate with `pyicing generate` when the model changes."""
    t = trim(model, **conditions.condition(name))
    assert _reset_value(name, "alpha") == pytest.approx(t.alpha_deg, abs=1e-9)
    assert _reset_value(name, "gamma") == pytest.approx(t.gamma_deg, abs=1e-9)


def test_shipped_script_holds_the_current_trim_controls(model):
    t = trim(model, **conditions.condition("table3"))
    run = etree.parse(str(REPO / "scripts" / "c208b-table3-60s.xml")).find("run")
    values = {p.text.strip(): float(p.get("value")) for p in run.findall("property")}
    assert values["fcs/elevator-cmd-norm"] == pytest.approx(t.elevator_cmd_norm, abs=1e-12)
    assert values["fcs/throttle-cmd-norm"] == pytest.approx(t.throttle_norm, abs=1e-12)
    assert values["loading/gross-weight-lbs"] == 8704.0
    assert values["loading/cg-fraction-mac"] == 0.34


def test_trim_with_icing_prints_clean_and_iced_beside_the_papers_change(capsys):
    assert main(["trim", "--condition", "table3-max-power", "--icing", "full"]) == 0
    out = capsys.readouterr().out
    assert "Icing: wing 1, tail 1" in out and "paper change" in out
    assert re.search(r"alpha\s+deg\s+\S+\s+\S+\s+\S+\s+0\.7", out)  # case 1: +0.7 deg


def test_linear_with_icing_prints_derivative_ratios_and_mode_shifts(capsys):
    assert main(["linear", "--condition", "FC1", "--wing", "0.7", "--tail", "0.4"]) == 0
    out = capsys.readouterr().out
    assert "Icing: wing 0.7, tail 0.4" in out and "short_period" in out and "M_de" in out


@pytest.mark.parametrize("args", [["--wing", "1.2"], ["--tail", "nan"], ["--icing", "full", "--wing", "0.5"]])
def test_bad_icing_on_the_command_line_is_reported(args, capsys):
    assert main(["trim", "--condition", "table3", *args]) == 2
    assert capsys.readouterr().err


def test_run_writes_a_case_csv_and_refuses_misspelt_properties(tmp_path, capsys):
    assert main(["run", "fc1-singlet", "--out", str(tmp_path), "--set", "pilot/input/amplitude-deg=-1.0"]) == 0
    data = pd.read_csv(tmp_path / "fc1-singlet.csv", comment="#")
    assert data["pilot_elevator_deg"].min() == -1.0  # the override was flown
    assert main(["run", "fc1-singlet", "--out", str(tmp_path), "--set", "pilot/input/amplitude-dge=1"]) == 2
    assert "is not a property" in capsys.readouterr().err
