"""Trust that travels: the committed trims hold on any machine, not only the one that wrote them.

A trim's last bits follow the BLAS kernel under SciPy's least-squares solver (4.605117939307291
deg of alpha with one OpenBLAS kernel, ...523 with another), so the generated files are
written to the precision the trim guarantees (pyicing.flight.trim.WRITTEN_DECIMALS) and checked as
numbers within what the trim means (TRIM_AGREEMENT), never as text to the bit. These tests
compute that guarantee from JSBSim, and emulate another machine without touching the BLAS
settings: a trim started elsewhere and stopped sooner (as a different kernel's rounding
would leave it), under which `pyicing generate --check` and the comparisons with committed
results must still pass.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import REPO, committed_trim
from lxml import etree

import pyicing.flight.trim as trim_module
from pyicing.cli.main import main
from pyicing.flight.script_files import trimmed
from pyicing.flight.trim import TOLERANCE, TRIM_AGREEMENT, WRITTEN_DECIMALS
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions, generate
from pyicing.paper.cases import CASES, trim_case
from pyicing.paper.generate import stale_files, trim_text_difference

G_FTPS2 = 32.174


def _scaled_residuals(model: C208B) -> np.ndarray:
    """Trim's residuals restated from JSBSim's body accelerations: (V-dot / g, alpha-dot, q-dot)."""
    u, w = model.get(P.U_BODY), model.get(P.W_BODY)
    udot, wdot = model.get(P.UDOT), model.get(P.WDOT)
    v2 = u * u + w * w
    return np.array([(u * udot + w * wdot) / math.sqrt(v2) / G_FTPS2, (u * wdot - w * udot) / v2, model.get(P.QDOT)])


def _jacobian(model: C208B, t, solve_gamma: bool) -> tuple[np.ndarray, np.ndarray]:
    """d(residuals)/d(alpha rad, elevator, gamma rad or power lever) at trim ``t``, and
    d(residuals)/d(power lever) (the input of a power-lever trim), by central differences."""
    base = {
        "alpha": math.radians(t.alpha_deg),
        "elevator": t.elevator_cmd_norm,
        "gamma": math.radians(t.gamma_deg),
        "throttle": t.throttle_norm,
    }

    def residuals(**change: float) -> np.ndarray:
        x = {**base, **change}
        model.set(P.ELEVATOR_CMD, x["elevator"])
        model.set(P.PITCH_TRIM_CMD, 0.0)
        model.set(P.THROTTLE_CMD, x["throttle"])
        model.set(P.IC_ALTITUDE, t.altitude_ft)
        model.set(P.IC_TRUE_AIRSPEED, t.true_airspeed_fps)
        for prop in (P.IC_BETA, P.IC_PHI, P.IC_P, P.IC_Q, P.IC_R):
            model.set(prop, 0.0)
        model.set(P.IC_GAMMA, x["gamma"])
        model.set(P.IC_ALPHA, x["alpha"])
        model.evaluate()
        return _scaled_residuals(model)

    def column(name: str, h: float) -> np.ndarray:
        return (residuals(**{name: base[name] + h}) - residuals(**{name: base[name] - h})) / (2.0 * h)

    unknowns = ("alpha", "elevator", "gamma" if solve_gamma else "throttle")
    return np.column_stack([column(n, 1e-6) for n in unknowns]), column("throttle", 1e-6)


def _guaranteed(case_name: str | None, condition: str | None = None) -> dict[str, float]:
    """How far the unknowns of a generated trim may be from the exact trim when each
    residual is within TOLERANCE: |J^-1| times the residual bound (linear: the
    residuals are smooth there). A power-lever trim (the iced cases: the clean trim's
    power) also carries the clean trim's power-lever bound through d(residuals)/d(power)."""
    if case_name is None:
        model, request = C208B(), conditions.condition(condition)
        t = trim_module.trim(model, request)
        c = None
    else:
        c = CASES[case_name]
        t = trim_case(c)
        model = C208B()
        c.icing.apply(model)
        request = t.request
    solve_gamma = request.throttle is not None
    jacobian, d_throttle = _jacobian(model, t, solve_gamma)
    bound = np.full(3, TOLERANCE)
    if solve_gamma:
        clean = _guaranteed(None, c.condition)
        bound = bound + np.abs(d_throttle) * clean["throttle"]
    alpha, elevator, third = np.abs(np.linalg.inv(jacobian)) @ bound
    out = {"alpha_deg": math.degrees(alpha), "elevator": elevator}
    if solve_gamma:
        out["gamma_deg"] = math.degrees(third)
        out["throttle"] = clean["throttle"]
    else:
        out["throttle"] = third
    return out


@pytest.mark.parametrize(
    ("case_name", "condition"),
    [*((name, None) for name in CASES), *((None, name) for name in generate.TRIM_POINTS)],
)
def test_the_trim_tolerance_holds_each_unknown_well_within_the_agreement(case_name, condition):
    """The bound trim.py's comment states (alpha 7e-6 deg, elevator 4e-7, power lever 2e-6,
    gamma 3e-5 deg), computed here from JSBSim's own accelerations, and TRIM_AGREEMENT at
    least three times above it: two machines' trims of a request agree within it."""
    bound = _guaranteed(case_name, condition)
    stated = {"alpha_deg": 7e-6, "elevator": 4e-7, "throttle": 2e-6, "gamma_deg": 3e-5}
    for name, value in bound.items():
        assert 0.0 < value <= stated[name], (name, value)
        assert value <= TRIM_AGREEMENT / 3.0, (name, value)


def test_rounding_to_the_written_decimals_leaves_each_residual_far_below_the_tolerance():
    """WRITTEN_DECIMALS: the written state is still a trim. Half a unit in the last place
    moves alpha, the elevator and the power lever; the residuals move by at most the
    Jacobian times that, which must stay well under TOLERANCE (trim.py: 50 times)."""
    model = C208B()
    t = trim_module.trim(model, conditions.condition("table3"))
    jacobian, _ = _jacobian(model, t, solve_gamma=False)
    half_unit = 0.5 * 10.0**-WRITTEN_DECIMALS
    step = np.array([math.radians(half_unit), half_unit, half_unit])  # alpha is written in degrees
    assert np.max(np.abs(jacobian) @ step) < TOLERANCE / 20.0


def _start_of(case_name: str) -> C208B:
    """A model at the committed start of a case: its script's <run> properties (loading,
    controls, ice) with no pilot input, and its reset file's state, evaluated by JSBSim."""
    c = CASES[case_name]
    model = C208B()
    run = etree.parse(str(REPO / c.script)).find("run")
    for prop in run.findall("property"):
        model.set(prop.text.strip(), float(prop.get("value")))
    model.set(P.INPUT_AMPLITUDE, 0.0)  # case 3's overshoot starts at 0 s: the trim is before it
    reset = etree.parse(str(REPO / "aircraft" / "c208b" / f"{c.reset}.xml"))
    model.set(P.IC_ALTITUDE, float(reset.findtext("altitudeMSL")))
    if reset.find("vc") is not None:
        model.set(P.IC_CALIBRATED_AIRSPEED, float(reset.findtext("vc")))
    else:
        model.set(P.IC_TRUE_AIRSPEED, float(reset.findtext("vt")))
    for prop in (P.IC_BETA, P.IC_PHI, P.IC_P, P.IC_Q, P.IC_R):
        model.set(prop, 0.0)
    model.set(P.IC_GAMMA, math.radians(float(reset.findtext("gamma"))))
    model.set(P.IC_ALPHA, math.radians(float(reset.findtext("alpha"))))
    model.evaluate()
    return model


@pytest.mark.parametrize("case_name", list(CASES))
def test_each_committed_start_is_a_trim_at_the_written_precision(case_name):
    """What the files hold, read back and evaluated by JSBSim, is steady flight: every
    residual within TOLERANCE, as a trim is, though rounded to WRITTEN_DECIMALS."""
    residuals = _scaled_residuals(_start_of(case_name))
    assert np.max(np.abs(residuals)) < TOLERANCE, residuals


_TRIMMED_TAGS = ("alpha", "gamma", "vt")
_TRIMMED_PROPERTIES = ("fcs/elevator-cmd-norm", "fcs/throttle-cmd-norm")


def _trimmed_numbers() -> list[tuple[str, str]]:
    """(file, text) of every trimmed number in the committed generated files."""
    out = []
    for rel in generate.generated_paths():
        if rel == generate.ICING_SYSTEM:
            continue
        tree = etree.parse(str(REPO / rel))
        for tag in _TRIMMED_TAGS:
            out += [(str(rel), node.text.strip()) for node in tree.iter(tag)]
        out += [
            (str(rel), node.get("value"))
            for node in tree.iter("property")
            if node.get("value") is not None and (node.text or "").strip() in _TRIMMED_PROPERTIES
        ]
    return out


def test_the_committed_files_hold_trims_to_the_written_decimals():
    """No committed number carries digits below what the trim guarantees: another
    machine's last bits are not in the repository."""
    numbers = _trimmed_numbers()
    # 8 reset files with alpha and gamma (the two at a true airspeed with vt too), 9 scripts with two controls
    assert len(numbers) == 8 * 2 + 2 + 9 * 2
    for rel, text in numbers:
        decimals = len(text.partition(".")[2])
        assert "e" not in text.lower() and decimals <= WRITTEN_DECIMALS, (rel, text)


def test_trimmed_rounds_to_the_written_decimals_without_a_negative_zero():
    assert trimmed(4.605117939307291) == "4.605117939"  # the Table 3 alpha of one kernel ...
    assert trimmed(4.605117939307523) == "4.605117939"  # ... and of another: the same text
    assert trimmed(-2.4849587868221115e-14) == "0.0"  # a level trim's flight path, noise
    assert float(trimmed(0.8461936375722197)) == round(0.8461936375722197, WRITTEN_DECIMALS)


def test_trim_text_difference_allows_the_trims_precision_and_nothing_more():
    committed = '<alpha unit="DEG"> 5.3985739 </alpha>\n<!-- elevator 0.0581 deg, rate 0.00 ft/min -->\n'
    # another machine: the last written digit, a comment's last place, a sign of zero
    other = '<alpha unit="DEG"> 5.39857391 </alpha>\n<!-- elevator 0.0582 deg, rate -0.00 ft/min -->\n'
    assert trim_text_difference(committed, other) is None
    # a change of the model: alpha 1e-3 deg away is reported, with its line and numbers
    moved = committed.replace("5.3985739", "5.3995739")
    assert trim_text_difference(committed, moved) == (
        "line 1: 5.3985739 against 5.3995739 generated here, 0.001 apart (they may differ by 0.0001)"
    )
    # a comment's number beyond its last place plus the agreement
    assert trim_text_difference(committed, committed.replace("0.0581", "0.0584")).startswith("line 2: 0.0581")
    # words are compared to the letter
    assert trim_text_difference(committed, committed.replace("elevator", "aileron")) == (
        "line 2: the text differs, not only its numbers"
    )
    assert trim_text_difference(committed, committed + "\n") is not None
    assert trim_text_difference(committed, committed.replace("5.3985739", "nan")) is not None


def _another_machine(monkeypatch) -> None:
    """A trim as another machine may leave it: started elsewhere in the search box and
    stopped at a looser solver tolerance, its converged unknowns differ from this
    machine's around 1e-9 (a different BLAS kernel differs around 1e-13): a stronger
    perturbation than any kernel's, still a trim within TOLERANCE."""
    monkeypatch.setattr(trim_module, "INITIAL_ALPHA_RAD", math.radians(6.0))
    monkeypatch.setattr(trim_module, "INITIAL_ELEVATOR_CMD", -0.05)
    monkeypatch.setattr(trim_module, "INITIAL_THROTTLE", 0.8)
    monkeypatch.setattr(trim_module, "SOLVER_TOLERANCE", 1e-10)


@pytest.mark.slow
def test_generate_check_passes_on_an_emulated_machine(monkeypatch, capsys):
    """On today's code before this change the check compared text to the bit and named
    the files this emulation changes stale. Here: the emulated machine writes other digits
    in some files, and the check still finds every file current."""
    fresh = generate.generated_files()
    _another_machine(monkeypatch)
    emulated = generate.generated_files()
    changed = [rel for rel in fresh if fresh[rel] != emulated[rel]]
    assert changed, "the emulation must change some written digit, or it shows nothing"
    for rel in changed:  # ... and its trims agree with this machine's within the agreement
        assert trim_text_difference(fresh[rel], emulated[rel]) is None, rel
    assert stale_files(REPO) == []
    assert main(["generate", "--check"]) == 0
    assert "every generated file" in capsys.readouterr().err


@pytest.mark.slow
def test_the_committed_trims_agree_with_an_emulated_machines(monkeypatch):
    """The committed cases' unknowns against a trim computed on the emulated machine:
    within TRIM_AGREEMENT (what the tests that compare with committed files allow)."""
    _another_machine(monkeypatch)
    for name in CASES:
        committed, fresh = committed_trim(name), trim_case(CASES[name])
        for field in ("alpha_deg", "gamma_deg", "elevator_cmd_norm", "throttle_norm"):
            assert abs(getattr(committed, field) - getattr(fresh, field)) <= TRIM_AGREEMENT, (name, field)
