"""The command line, and the trim values the shipped reset files and script carry."""

from __future__ import annotations

import json
import re
import tomllib

import numpy as np
import pandas as pd
import pytest
from conftest import REPO
from lxml import etree

from pyicing.cli.main import main
from pyicing.core.provenance import model_sha256
from pyicing.flight.icing import Icing
from pyicing.flight.linearize import linearize
from pyicing.flight.modal import longitudinal_modes
from pyicing.flight.script_files import trimmed
from pyicing.flight.trim import TRIM_AGREEMENT, WRITTEN_DECIMALS, trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions

# The paper's numbers, read here with tomllib alone (not through pyicing.paper.numbers).
PAPER = tomllib.loads((REPO / "pyicing" / "data" / "paper_reference.toml").read_text(encoding="utf-8"))
# The JSON documents' names of the API's fields that do not carry their unit.
RENAMED = {"cg_fraction": "cg_fraction_mac", "throttle": "throttle_norm", "max_residual": "max_scaled_residual"}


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
        "--cg-fraction-mac",
        "0.34",
        "--throttle-norm",
        "1",
    ]
    assert main(args) == 0
    assert "rate of climb" in capsys.readouterr().out


def test_trim_failure_is_reported_not_raised(capsys):
    args = [
        "trim",
        "--altitude-ft",
        "15000",
        "--airspeed-kts",
        "40",
        "--weight-lbs",
        "8704",
        "--cg-fraction-mac",
        "0.34",
    ]
    assert main(args) == 1  # a computation that failed, not a usage error (2)
    assert "trim failed" in capsys.readouterr().err


def test_reset_file_written_by_the_cli_loads_in_jsbsim(tmp_path, capsys):
    path = tmp_path / "reset.xml"
    assert main(["trim", "--condition", "table2", "--reset-file", str(path)]) == 0
    etree.parse(str(path))  # well-formed (no "--" in comments)
    assert "fcs/throttle-cmd-norm" in capsys.readouterr().out


def _hold_from_reset(path, t, icing: Icing, seconds: float = 5.0) -> float:
    """Fly ``seconds`` from the reset file at ``path`` with ``t``'s controls and loading and
    ``icing``: the largest change of alpha (deg). A trim of that airplane barely moves."""
    model = C208B()
    icing.apply(model)
    for prop, value in ((P.GROSS_WEIGHT, t.weight_lbs), (P.CG_FRACTION, t.cg_fraction), (P.FUEL_BURN_ENABLED, 0.0)):
        model.set(prop, value)
    model.set(P.ELEVATOR_CMD, t.elevator_cmd_norm)
    model.set(P.THROTTLE_CMD, t.throttle_norm)
    assert model.fdm.load_ic(str(path), False)
    model.fdm.run_ic()
    start, worst = model.get(P.ALPHA_DEG), 0.0
    for _ in range(round(seconds / model.fdm.get_delta_t())):
        model.run()
        worst = max(worst, abs(model.get(P.ALPHA_DEG) - start))
    return worst


def test_an_iced_trims_reset_file_holds_the_iced_trim_and_says_so(tmp_path, capsys):
    # `pyicing trim --icing full --reset-file F` prints clean and iced; the file holds the
    # trim of the airplane asked for, the iced one, and its comment says which.
    path = tmp_path / "reset.xml"
    assert main(["trim", "--condition", "table3", "--icing", "full", "--reset-file", str(path)]) == 0
    out = capsys.readouterr().out
    request = conditions.condition("table3")
    clean = trim(C208B(), request)
    iced_model = C208B()
    Icing.preset("full").apply(iced_model)
    iced = trim(iced_model, request)
    # Case 1: ice raises the trim alpha by about 0.7 deg, so the two trims are told apart.
    assert iced.alpha_deg - clean.alpha_deg > 0.5
    written = etree.parse(str(path))
    # the same trim on this machine, written to WRITTEN_DECIMALS places (half a unit of error)
    half_unit = 0.5 * 10.0**-WRITTEN_DECIMALS
    assert float(written.findtext("alpha")) == pytest.approx(iced.alpha_deg, abs=half_unit)
    assert float(written.findtext("gamma")) == pytest.approx(iced.gamma_deg, abs=half_unit)
    comment = written.getroot().getprevious().text
    assert "the iced airplane (wing severity 1, tail severity 1, preset full)" in comment
    assert "icing/wing/severity-final 1" in comment and "icing/tail/severity-final 1" in comment
    # What the command says a script sets are the iced trim's controls and the ice.
    assert "the trim of the iced airplane" in out
    assert f'<property value="{trimmed(iced.throttle_norm)}">fcs/throttle-cmd-norm</property>' in out
    assert '<property value="1.0">icing/tail/severity-final</property>' in out
    # Physics: the file is an equilibrium of the iced airplane (alpha within 0.01 deg over
    # 5 s), not of the clean one, which pitches away from it (about 0.2 deg).
    assert _hold_from_reset(path, iced, Icing.preset("full")) < 0.01
    assert _hold_from_reset(path, iced, Icing()) > 0.05


def test_a_clean_trims_reset_file_says_it_is_clean(tmp_path, capsys):
    path = tmp_path / "reset.xml"
    assert main(["trim", "--condition", "table3", "--reset-file", str(path)]) == 0
    clean = trim(C208B(), conditions.condition("table3"))
    written = etree.parse(str(path))
    assert float(written.findtext("alpha")) == pytest.approx(clean.alpha_deg, abs=1e-9)
    assert "the clean airplane (no ice)" in written.getroot().getprevious().text
    assert "icing/" not in capsys.readouterr().out  # no ice to set


def _reset_value(name: str, tag: str) -> float:
    return float(etree.parse(str(REPO / "aircraft" / "c208b" / f"reset-{name}.xml")).findtext(tag))


@pytest.mark.parametrize("name", ["table2", "table3"])
def test_shipped_reset_files_hold_the_current_trim(model, name):
    """Regenerate with `pyicing generate` when the model changes. A trim computed here
    agrees with the committed one within what the trim guarantees (TRIM_AGREEMENT: its last
    bits follow the machine's BLAS kernel, and the files hold WRITTEN_DECIMALS places)."""
    t = trim(model, conditions.condition(name))
    assert _reset_value(name, "alpha") == pytest.approx(t.alpha_deg, abs=TRIM_AGREEMENT)
    assert _reset_value(name, "gamma") == pytest.approx(t.gamma_deg, abs=TRIM_AGREEMENT)


def test_shipped_script_holds_the_current_trim_controls(model):
    t = trim(model, conditions.condition("table3"))
    run = etree.parse(str(REPO / "scripts" / "c208b-table3-60s.xml")).find("run")
    values = {p.text.strip(): float(p.get("value")) for p in run.findall("property")}
    # as above: within what the trim guarantees; the loading is asked, so exact
    assert values["fcs/elevator-cmd-norm"] == pytest.approx(t.elevator_cmd_norm, abs=TRIM_AGREEMENT)
    assert values["fcs/throttle-cmd-norm"] == pytest.approx(t.throttle_norm, abs=TRIM_AGREEMENT)
    assert values["loading/gross-weight-lbs"] == 8704.0
    assert values["loading/cg-fraction-mac"] == 0.34


def test_trim_with_icing_prints_clean_and_iced_beside_the_papers_change(capsys):
    assert main(["trim", "--condition", "table3-max-power", "--icing", "full"]) == 0
    out = capsys.readouterr().out
    assert "Icing: wing 1, tail 1" in out and "paper change" in out
    assert re.search(r"alpha\s+deg\s+\S+\s+\S+\s+\S+\s+0\.7", out)  # case 1: +0.7 deg


def test_linear_with_icing_prints_derivative_ratios_and_mode_shifts(capsys):
    assert main(["linear", "--condition", "FC1", "--wing-severity", "0.7", "--tail-severity", "0.4"]) == 0
    out = capsys.readouterr().out
    assert "Icing: wing 0.7, tail 0.4" in out and "short_period" in out and "M_de" in out


@pytest.mark.parametrize(
    "args", [["--wing-severity", "1.2"], ["--tail-severity", "nan"], ["--icing", "full", "--wing-severity", "0.5"]]
)
def test_bad_icing_on_the_command_line_is_reported(args, capsys):
    """One line naming the option, exit 2: a severity out of [0, 1] is refused by the one
    severity parser when the line is parsed (argparse exits), a preset with a severity by
    the command."""
    try:
        code = main(["trim", "--condition", "table3", *args])
    except SystemExit as exit_:
        code = exit_.code
    assert code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and ("--wing-severity" in err or "--tail-severity" in err), err


def test_run_writes_a_case_csv_and_refuses_misspelt_properties(tmp_path, capsys):
    assert main(["run", "fc1-singlet", "--out", str(tmp_path), "--set", "pilot/input/amplitude-deg=-1.0"]) == 0
    data = pd.read_csv(tmp_path / "fc1-singlet.csv", comment="#")
    assert data["pilot_elevator_deg"].min() == -1.0  # the override was flown
    assert main(["run", "fc1-singlet", "--out", str(tmp_path), "--set", "pilot/input/amplitude-dge=1"]) == 2
    assert "is not a property" in capsys.readouterr().err


def _document(capsys, argv: list[str]) -> dict:
    """``pyicing ... --json``'s stdout, which must be one JSON document and nothing else."""
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def _renamed(values: dict) -> dict:
    return {RENAMED.get(k, k): v for k, v in values.items()}


def test_trim_json_holds_what_the_api_returns(tmp_path, capsys):
    reset = tmp_path / "reset.xml"
    doc = _document(capsys, ["trim", "--condition", "table3", "--icing", "full", "--json", "--reset-file", str(reset)])
    request = conditions.condition("table3")
    clean = trim(C208B(), request)
    iced_model = C208B()
    Icing.preset("full").apply(iced_model)
    iced = trim(iced_model, request)
    assert doc["command"] == "trim" and doc["condition"] == "table3"
    assert doc["request"] == _renamed(request.as_kwargs())
    case1, table3 = PAPER["case1"], PAPER["table3"]
    assert doc["icing"] == {
        "preset": "full",
        "wing_severity": case1["wing_severity"],
        "tail_severity": case1["tail_severity"],
    }
    for key, result in (("clean", clean), ("iced", iced)):
        assert doc[key] == pytest.approx(_renamed(result.as_dict()), rel=1e-12, abs=1e-15), key
    assert doc["paper"]["trim"] == {
        "alpha_deg": table3["alpha_deg"],
        "theta_deg": table3["theta_deg"],
        "rate_of_climb_fpm": table3["rate_of_climb_fpm"],
    }
    assert doc["paper"]["icing_change"] == pytest.approx(
        {
            "alpha_deg": case1["alpha_increase_deg"],
            "CD": case1["drag_increase"],
            "rate_of_climb_fpm": case1["initial_climb_rate_iced_fpm"] - case1["initial_climb_rate_clean_fpm"],
        }
    )
    assert doc["reset_file"] == str(reset) and doc["reset_file_trim"] == "iced"
    assert float(etree.parse(str(reset)).findtext("alpha")) == pytest.approx(iced.alpha_deg, abs=1e-9)
    assert doc["provenance"]["model_sha256"] == model_sha256()
    assert doc["provenance"]["parameters"]["condition"] == "table3"


def test_linear_json_holds_what_the_api_returns(capsys):
    doc = _document(capsys, ["linear", "--condition", "FC1", "--icing", "full", "--json"])
    model = C208B()
    point = trim(model, conditions.condition("FC1"))
    clean = linearize(model, point)
    Icing.preset("full").apply(model)
    iced = linearize(model, point)  # the same flight state, as the command says
    assert doc["trim"] == pytest.approx(_renamed(point.as_dict()), rel=1e-12, abs=1e-15)
    for key, sys in (("clean", clean), ("iced", iced)):
        entry = doc[key]
        # The paper's variables: x = [u ft/s, alpha rad, q rad/s, theta rad], u = [delta_e rad, delta_T].
        assert entry["states"] == entry["outputs"] == ["u_ft_sec", "alpha_rad", "q_rad_sec", "theta_rad"]
        assert entry["inputs"] == ["delta_e_rad", "delta_T_norm"]
        for name in "ABCD":
            np.testing.assert_allclose(entry[name], getattr(sys, name), rtol=1e-9, atol=1e-12, err_msg=name)
        for mode, m in longitudinal_modes(sys.A).items():
            assert entry["modes"][mode] == pytest.approx(
                {
                    "eigenvalue_real_per_sec": m.eigenvalue.real,
                    "eigenvalue_imag_rad_sec": m.eigenvalue.imag,
                    "natural_frequency_rad_sec": m.natural_frequency_rad_sec,
                    "damping_ratio": m.damping_ratio,
                },
                rel=1e-9,
            )
    assert doc["paper"]["A"] == PAPER["fc1"]["A"] and doc["paper"]["B"] == PAPER["fc1"]["B"]
    assert doc["paper"]["printed_modes"] == PAPER["modes_fc1"]


@pytest.mark.parametrize(
    ("condition", "kind", "column"),
    # Table 3's 113 kn is calibrated, the Appendix's FC1 airspeed true (docs/results.md, choice 1).
    [("table3", "calibrated", "calibrated_airspeed_kts"), ("FC1", "true", "true_airspeed_kts")],
)
def test_an_airspeed_given_with_a_condition_keeps_the_conditions_type(condition, kind, column, capsys):
    doc = _document(capsys, ["trim", "--condition", condition, "--airspeed-kts", "120", "--json"])
    assert doc["request"]["airspeed_type"] == kind
    assert doc["clean"][column] == pytest.approx(120.0, abs=1e-4)  # the other type would be 20-30 kn off
    assert doc["paper"]["trim"] is None  # no longer the paper's condition


@pytest.mark.parametrize(("given", "column"), [([], "true_airspeed_kts"), (["calibrated"], "calibrated_airspeed_kts")])
def test_an_airspeed_without_a_condition_is_true_unless_typed(given, column, capsys):
    argv = ["trim", "--altitude-ft", "15000", "--airspeed-kts", "120", "--weight-lbs", "8704"]
    argv += ["--cg-fraction-mac", "0.34", "--json"] + (["--airspeed-type", *given] if given else [])
    doc = _document(capsys, argv)
    assert doc["request"]["airspeed_type"] == (given or ["true"])[0]
    assert doc["clean"][column] == pytest.approx(120.0, abs=1e-4)  # the other type would be 20-30 kn off


def test_two_flight_path_targets_are_one_line_and_exit_2(capsys):
    # The old --throttle is not in the new options' exclusive group: the command refuses both.
    assert main(["trim", "--condition", "table3", "--throttle", "1", "--gamma-deg", "0"]) == 2
    err = capsys.readouterr().err.splitlines()
    assert err[-1] == "pyicing trim: give at most one of --gamma-deg, --rate-of-climb-fpm and --throttle-norm"
