"""The LTI reference (the paper's method, pyicing/paper/lti/)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import quad_vec
from scipy.linalg import expm

from pyicing.flight.icing import Icing
from pyicing.flight.inputs import PilotInput
from pyicing.flight.linearize import linearize
from pyicing.flight.modal import longitudinal_modes
from pyicing.flight.trim import trim
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions, lti
from pyicing.paper.cases import CASES, run_case
from pyicing.paper.reference import paper_linear_model


def test_discretization_matches_eq_14_and_15_computed_independently():
    a = paper_linear_model("FC1").A
    b = paper_linear_model("FC1").B
    h = 0.01
    phi, gamma = lti.discretize(a, b, h)
    # Eq. (14) by eigendecomposition, Eq. (15) by quadrature of e^(A t) B.
    w, v = np.linalg.eig(a)
    assert np.allclose(phi, (v @ np.diag(np.exp(w * h)) @ np.linalg.inv(v)).real, atol=1e-12)
    integral, _ = quad_vec(lambda t: expm(a * t) @ b, 0.0, h, epsabs=1e-14)
    assert np.allclose(gamma, integral, atol=1e-12)


def test_fc1_reference_is_the_appendix_model():
    cond = lti.fc1_condition()
    assert np.array_equal(cond.a, paper_linear_model("FC1").A)


def test_table3_reference_agrees_with_the_jsbsim_linearization():
    """Both come from the same nondimensional derivatives (the LTI at the paper's trim
    angles, JSBSim at its own): their short periods agree within 10 %."""
    m = C208B()
    t = trim(m, conditions.condition("table3"))
    ours = longitudinal_modes(linearize(m, t).A)["short_period"]
    ref = longitudinal_modes(lti.table3_condition().a)["short_period"]
    assert ref.natural_frequency_rad_sec == pytest.approx(ours.natural_frequency_rad_sec, rel=0.10)
    assert ref.damping_ratio == pytest.approx(ours.damping_ratio, rel=0.10)


@pytest.mark.parametrize(("wing", "tail"), [(1.0, 1.0), (0.7, 0.4)])
def test_eq_16_scales_the_dimensional_derivatives(wing, tail):
    cond = lti.table3_condition()
    _, b, _, eta, _ = lti.iced_model(cond, Icing(wing=wing, tail=tail))
    # The paper's 20 % tail proportion: eta = 0.8 wing + 0.2 tail.
    assert eta == pytest.approx(0.8 * wing + 0.2 * tail)
    # Z_de: the elevator's lift, Table 1's CZde factor (the alpha-dot term changes it by 0.1 %).
    assert b[1, 0] / cond.b[1, 0] == pytest.approx(1 + eta * lti.F_ICE["CZde"], rel=2e-3)


def test_derivatives_alone_leave_the_iced_airplane_at_the_clean_trim():
    """Eq. (16)-(17) as the paper states them change a perturbation model's derivatives,
    not its trim: without an input the iced airplane stays where the clean one was."""
    hands_off = replace(CASES["case1-iced"], climb_pilot=False, duration_sec=30.0)
    data = lti.simulate(lti.table3_condition(), hands_off, trim_forces=False)
    assert np.allclose(data["alpha_deg"], data["alpha_deg"].iloc[0], atol=1e-12)
    assert np.allclose(data["rate_of_climb_fps"], data["rate_of_climb_fps"].iloc[0], atol=1e-12)


def test_trim_forces_raise_the_iced_alpha():
    iced = lti.simulate(lti.table3_condition(), CASES["case1-iced"], end_time_sec=200.0)
    assert iced["alpha_deg"].iloc[-1] > iced["alpha_deg"].iloc[0]


def test_lti_clean_climb_starts_at_the_papers_rate():
    # Table 3's theta - alpha = 0.82 deg at 113 KCAS is 206 ft/min; the paper 210 (15 %).
    data = lti.simulate(lti.table3_condition(), CASES["case1-clean"], end_time_sec=60.0)
    assert data["rate_of_climb_fps"].iloc[0] * 60.0 == pytest.approx(210.0, rel=0.15)


@pytest.fixture(scope="module")
def singlet():
    return run_case("fc1-singlet").reset_index(), lti.simulate(lti.fc1_condition(), CASES["fc1-singlet"])


def _nrms(js, lt, column, horizon):
    mask = js["time_sec"] <= horizon + 1e-9
    a = js[column][mask].to_numpy()
    b = lt[column][: len(a)].to_numpy()
    a, b = a - a[0], b - b[0]
    return np.sqrt(np.mean((a - b) ** 2)) / np.ptp(a)


@pytest.mark.parametrize("column", ["alpha_deg", "q_rad_sec"])
def test_singlet_short_period_response_agrees_with_the_lti(singlet, column):
    # The target: normalized RMS difference under 10 % over 20 s.
    js, lt = singlet
    assert _nrms(js, lt, column, 20.0) < 0.10


@pytest.mark.xfail(
    strict=True,
    reason="the LTI reference is the Appendix model, whose M_u gives a 22 % slower phugoid than the "
    "JSBSim model's (test_linear_model.py): pitch attitude and speed drift apart within the phugoid",
)
def test_singlet_phugoid_response_agrees_with_the_lti(singlet):
    js, lt = singlet
    assert _nrms(js, lt, "theta_deg", 20.0) < 0.10 and _nrms(js, lt, "true_airspeed_kts", 60.0) < 0.15


def test_open_loop_modal_simulation_equals_the_plain_recursion():
    """pyicing.paper.lti.simulate_open_loop against the recursion of Eq. (13) written out."""
    cond = lti.table3_condition()
    h = 0.01
    inputs = np.zeros((3000, 2))  # elevator (rad) and power lever
    inputs[:400, 0] = np.radians(-1.5)
    inputs[1000:1100, 0] = np.radians(0.5)
    inputs[1500:2000, 1] = 0.05
    phi, gamma = lti.discretize(cond.a, cond.b, h)
    x = np.zeros(4)
    expected = [x]
    for k in range(len(inputs)):
        x = phi @ x + gamma @ inputs[k]
        expected.append(x)
    ours = lti.simulate_open_loop(cond.a, cond.b, inputs, h)
    assert np.allclose(ours, np.array(expected), rtol=0, atol=1e-9 * np.abs(expected).max())


def test_open_loop_modal_simulation_with_real_fast_and_unstable_modes():
    """Real modes (a fast one that decays past 1e-200 and is cut off, a slowly divergent
    one) and an oscillatory pair, over 70,000 steps: the modal recursion against the
    plain recursion. The tolerance is rounding in 70,000 steps (about 1e-11 of the
    largest state)."""
    a = np.array([[-40.0, 1.0, 0.0, 0.0], [0.0, 0.002, 0.0, 0.0], [0.0, 0.0, -0.3, 2.0], [0.0, 0.5, -2.0, -0.3]])
    b = np.array([[1.0], [0.1], [0.0], [1.0]])
    h = 0.01
    inputs = np.zeros((70000, 1))
    inputs[:300, 0] = 1.0
    phi, gamma = lti.discretize(a, b, h)
    x = np.zeros(4)
    expected = [x]
    for k in range(len(inputs)):
        x = phi @ x + gamma @ inputs[k]
        expected.append(x)
    expected = np.array(expected)
    ours = lti.simulate_open_loop(a, b, inputs, h)
    assert np.allclose(ours, expected, rtol=0, atol=1e-11 * np.abs(expected).max())


@pytest.mark.parametrize(("case", "paper_loss"), [("case1-iced", 50.0), ("case2-iced", 30.0)])
def test_lti_reproduces_the_papers_rate_of_climb_loss(case, paper_loss):
    """The paper's method (drag increase in X_u and CD, not as a constant force)
    against Section VI's losses: 210 -> 160 and 210 -> 180 ft/min; the issue's 15 ft/min."""
    cond = lti.table3_condition()

    def initial_roc(name):
        d = lti.simulate(cond, CASES[name], end_time_sec=60.0)
        window = d[(d.time_sec >= 30.0) & (d.time_sec <= 60.0)]
        return window.rate_of_climb_fps.mean() * 60.0

    assert initial_roc("case1-clean") - initial_roc(case) == pytest.approx(paper_loss, abs=15.0)


@pytest.mark.parametrize(("case", "paper_deg"), [("case1-iced", 0.7), ("case2-iced", 0.6)])
def test_lti_reproduces_the_papers_trim_alpha_increase(case, paper_deg):
    """Section VI's +0.7 and +0.6 deg, the issue's 0.15 deg: the alpha the LTI settles at
    (last 60 s of 700) above the clean one."""
    cond = lti.table3_condition()
    clean = lti.simulate(cond, CASES["case1-clean"])
    iced = lti.simulate(cond, CASES[case])
    d_alpha = iced.alpha_deg.iloc[-600:].mean() - clean.alpha_deg.iloc[-600:].mean()
    assert d_alpha == pytest.approx(paper_deg, abs=0.15)


def test_drag_as_a_force_costs_the_lti_what_energy_says():
    """With the +15 % drag as a force, the LTI's steady climb loss is the energy figure
    dD V / W (physics): dD is 15 % of the drag plus the induced drag of the higher iced
    alpha, CDalpha dalpha. 5 %: the pilot's speed and the X_u change move it slightly."""
    cond = lti.table3_condition()
    clean = lti.simulate(cond, CASES["case1-clean"], end_time_sec=700.0)
    iced = lti.simulate(cond, CASES["case1-iced"], drag_force=True, end_time_sec=700.0)
    loss = (clean.rate_of_climb_fps.iloc[-600:].mean() - iced.rate_of_climb_fps.iloc[-600:].mean()) * 60.0
    d_alpha = np.radians(iced.alpha_deg.iloc[-600:].mean() - clean.alpha_deg.iloc[-600:].mean())
    d_cd = 0.15 * cond.CD1 + cond.nondimensional["CDalpha"] * d_alpha
    energy = d_cd * cond.qbar_psf * 279.4 * cond.true_airspeed_fps / (cond.mass_slug * 32.174) * 60.0
    assert loss == pytest.approx(energy, rel=0.05)


def test_singlet_theta_and_u_gap_is_the_appendix_M_u():
    """The singlet's theta and u miss the issue's 10 % and 15 % (the strict xfail above).
    Fly the same singlet on the JSBSim model's linearization with the Appendix's single
    M_u entry substituted: every state then agrees with the Appendix model within 2 %
    (NRMS). So the gap is that one entry, not the rest of the model."""
    model = C208B()
    point = trim(model, conditions.condition("FC1"))
    ours = linearize(model, point)
    appendix = lti.fc1_condition()
    a = np.array(ours.A)
    a[2, 0] = appendix.a[2, 0]
    h = 0.01
    inputs = np.zeros((6000, 1))
    inputs[500:600, 0] = np.radians(-2.0)  # the case's singlet: -2 deg for 1 s at 5 s
    x_ours = lti.simulate_open_loop(a, np.array(ours.B)[:, :1], inputs, h)
    x_paper = lti.simulate_open_loop(appendix.a, appendix.b, inputs, h)
    for state, horizon_s in ((1, 20.0), (2, 20.0), (3, 20.0), (0, 60.0)):
        k = int(horizon_s / h) + 1
        diff = x_ours[:k, state] - x_paper[:k, state]
        assert np.sqrt(np.mean(diff**2)) / np.ptp(x_paper[:k, state]) < 0.02


def test_lti_power_step_adds_the_climb_energy_says():
    """A power-lever step of 0.05 in the Table 3 climb, airspeed held by the pilot: the
    climb gained is the excess thrust power, dT V / W (physics), with dT the model's
    thrust per lever. 1 %: the thrust acts along the body axis (cos alpha = 0.997) and
    the speed hold settles within it."""
    cond = lti.table3_condition()
    step = replace(CASES["case1-clean"], pilot_input=PilotInput("step", 0.0, 0.0, 1.0, power_amplitude_norm=0.05))
    base = lti.simulate(cond, CASES["case1-clean"], end_time_sec=400.0)
    more = lti.simulate(cond, step, end_time_sec=400.0)
    gained = (more.rate_of_climb_fps.iloc[-100:].mean() - base.rate_of_climb_fps.iloc[-100:].mean()) * 60.0
    d_thrust = 0.05 * lti.thrust_per_lever_lbs()
    energy = d_thrust * cond.true_airspeed_fps / (cond.mass_slug * 32.174) * 60.0
    assert gained == pytest.approx(energy, rel=0.01)


def test_power_inputs_at_fc1_are_refused():
    # The Appendix's throttle column has no stated unit.
    case = replace(CASES["fc1-singlet"], pilot_input=PilotInput("step", 0.0, 0.0, 1.0, power_amplitude_norm=0.1))
    with pytest.raises(ValueError, match="no power-lever input"):
        lti.simulate(lti.fc1_condition(), case)
