"""The human pilot (pyicing.risk.pilot) and one risk run on a resident model (pyicing.risk.flight).

The pilot's tests feed it hand-made signals: its delay, gain, equalizer and limits are
checked against the values its definition gives (McRuer's Y_p = K (T_L s + 1)/(T_I s + 1)
exp(-tau s), the lag discretized exactly), to a few ulps. The flights are short (20 s, or
the interface's 100 s where the climb's hold is judged) and compare runs with each other
or with bounds stated from a pilot's standards, never with our own earlier output.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyicing.risk import flight as F
from pyicing.risk.envelopes import ENVELOPES
from pyicing.risk.pilot import CrossoverPilot, PilotParameters

TRIM_THETA_DEG, TARGET_KCAS, TRIM_ELEVATOR = 5.5, 113.0, 0.003


def pilot(**parameters) -> CrossoverPilot:
    return CrossoverPilot(PilotParameters(**parameters), TARGET_KCAS, TRIM_THETA_DEG, TRIM_ELEVATOR)


# The mechanics tests fly the pitch channel as a pure gain of 0.04 (not the nominal lag), so
# a step's effect is its gain times the error, the sample it is seen.
PURE_GAIN = {"pitch_gain_norm_per_deg": 0.04, "pitch_lag_sec": 0.0}


def test_the_delay_shows_exactly_in_whole_samples():
    # 0.3 s at 20 Hz is 6 samples: a pitch step seen at sample 5 moves the elevator at sample 11, not before.
    p = pilot(**PURE_GAIN, delay_sec=0.3, speed_gain_deg_per_kt=0.0, speed_integral_deg_per_kt_sec=0.0)
    assert p.p.rate_hz == 20.0 and p.p.delay_samples == 6
    theta = [TRIM_THETA_DEG] * 5 + [TRIM_THETA_DEG + 1.0] * 20
    elevator = [p.step(t, 0.0, TARGET_KCAS)[0] for t in theta]
    assert elevator[:11] == [TRIM_ELEVATOR] * 11
    # then the gain: 0.04 per degree of nose above the command (push), within the 0.1-per-sample rate
    assert elevator[11] == pytest.approx(TRIM_ELEVATOR + 0.04, abs=1e-15)


def test_a_zero_delay_acts_on_the_same_sample():
    p = pilot(**PURE_GAIN, delay_sec=0.0, speed_gain_deg_per_kt=0.0, speed_integral_deg_per_kt_sec=0.0)
    assert p.step(TRIM_THETA_DEG, 0.0, TARGET_KCAS)[0] == TRIM_ELEVATOR
    assert p.step(TRIM_THETA_DEG + 0.5, 0.0, TARGET_KCAS)[0] == pytest.approx(TRIM_ELEVATOR + 0.02, abs=1e-15)


def test_the_gain_factor_scales_the_attitude_gains():
    p = pilot(**PURE_GAIN, delay_sec=0.0, gain_factor=0.5, speed_gain_deg_per_kt=0.0, speed_integral_deg_per_kt_sec=0.0)
    p.step(TRIM_THETA_DEG, 0.0, TARGET_KCAS)
    assert p.step(TRIM_THETA_DEG + 1.0, 0.0, TARGET_KCAS)[0] == pytest.approx(TRIM_ELEVATOR + 0.02, abs=1e-15)


def test_the_roll_lead_lag_is_its_transfer_function_sampled():
    # K (T_L s + 1)/(T_I s + 1) on a step of -1 deg of bank error: the first sample is
    # K (r + (1 - r) a), r = T_L / T_I = 2.5, a = 1 - exp(-dt / T_I); it tends to K.
    p = pilot(delay_sec=0.0)
    p.step(TRIM_THETA_DEG, 0.0, TARGET_KCAS)
    a = 1.0 - math.exp(-(1 / 20) / 0.1)
    first = p.step(TRIM_THETA_DEG, -1.0, TARGET_KCAS)[1]  # left wing down: right aileron (+)
    assert first == pytest.approx(0.02 * (2.5 + (1 - 2.5) * a), abs=1e-15)
    for _ in range(200):
        last = p.step(TRIM_THETA_DEG, -1.0, TARGET_KCAS)[1]
    assert last == pytest.approx(0.02, abs=1e-12)


def test_the_pilots_rate_and_travel_limits_hold():
    # A 100 deg error asks 4 of travel: the command moves 2 per second (0.1 a sample) and stops at 0.6.
    p = pilot(delay_sec=0.0, travel_norm=0.6, speed_gain_deg_per_kt=0.0, speed_integral_deg_per_kt_sec=0.0)
    p.step(TRIM_THETA_DEG, 0.0, TARGET_KCAS)
    steps = [p.step(TRIM_THETA_DEG + 100.0, 0.0, TARGET_KCAS)[0] for _ in range(20)]
    assert np.allclose(np.diff([TRIM_ELEVATOR, *steps])[:5], 0.1, atol=1e-12)
    assert max(steps) == 0.6


def test_the_speed_loop_pitches_up_when_fast():
    p = pilot(delay_sec=0.0)
    p.step(TRIM_THETA_DEG, 0.0, TARGET_KCAS)
    assert p.step(TRIM_THETA_DEG, 0.0, TARGET_KCAS + 2.0)[0] < TRIM_ELEVATOR  # pull: the command is above


def test_bad_pilot_parameters_are_refused():
    with pytest.raises(ValueError, match="delay_sec"):
        PilotParameters(delay_sec=-0.1)
    with pytest.raises(ValueError, match="needs a roll_lag_sec"):
        PilotParameters(roll_lag_sec=0.0)


def test_the_nominal_pitch_lag_is_its_transfer_function_sampled():
    # The nominal pitch equalizer is a lag K / (T_I s + 1), T_I = 1 s, discretized exactly: on a
    # step of 1 deg seen at once, sample n gives K (1 - exp(-n dt / T_I)) of push, dt = 1/20 s.
    p = pilot(delay_sec=0.0, speed_gain_deg_per_kt=0.0, speed_integral_deg_per_kt_sec=0.0)
    assert (p.p.pitch_gain_norm_per_deg, p.p.pitch_lead_sec, p.p.pitch_lag_sec) == (0.05, 0.0, 1.0)
    p.step(TRIM_THETA_DEG, 0.0, TARGET_KCAS)
    out = [p.step(TRIM_THETA_DEG + 1.0, 0.0, TARGET_KCAS)[0] for _ in range(3)]
    expected = [TRIM_ELEVATOR + 0.05 * (1.0 - math.exp(-n / 20.0)) for n in (1, 2, 3)]
    assert out == pytest.approx(expected, abs=1e-15)


def _plain_pilot(parameters: PilotParameters, signals: list[tuple[float, float, float, float]]) -> list[tuple]:
    """The pilot's definition (module docstring of pyicing.risk.pilot) written plainly here, one
    operation after another: the delay buffer, the speed loop and its clip, each equalizer
    ``K (r e + (1 - r) x)`` with ``x += a (e - x)``, then the rate step and the travel."""
    p, dt = parameters, 1.0 / parameters.rate_hz
    n = round(p.delay_sec * p.rate_hz)
    seen = [signals[0][:3]] * n + [s[:3] for s in signals]
    x = {"pitch": 0.0, "roll": 0.0}
    commands, integral, out = (TRIM_ELEVATOR, 0.0), 0.0, []

    def lead_lag(axis: str, e: float) -> float:
        gain = p.gain_factor * getattr(p, f"{axis}_gain_norm_per_deg")
        lead, lag = getattr(p, f"{axis}_lead_sec"), getattr(p, f"{axis}_lag_sec")
        r, a = (lead / lag, 1.0 - math.exp(-dt / lag)) if lag > 0.0 else (1.0, 1.0)
        x[axis] += a * (e - x[axis])
        return gain * (r * e + (1.0 - r) * x[axis])

    def limited(previous: float, target: float) -> float:
        step = p.rate_norm_per_sec * dt
        moved = previous + min(step, max(-step, target - previous))
        return min(p.travel_norm, max(-p.travel_norm, moved))

    for k, (_, _, _, phi_cmd) in enumerate(signals):
        theta, phi, speed = seen[k]
        integral += (speed - TARGET_KCAS) * dt
        offset = p.speed_gain_deg_per_kt * (speed - TARGET_KCAS) + p.speed_integral_deg_per_kt_sec * integral
        offset = min(p.pitch_authority_deg, max(-p.pitch_authority_deg, offset))
        elevator = limited(commands[0], TRIM_ELEVATOR + lead_lag("pitch", theta - (TRIM_THETA_DEG + offset)))
        aileron = limited(commands[1], 0.0 + lead_lag("roll", phi_cmd - phi))
        commands = (elevator, aileron)
        out.append(commands)
    return out


@pytest.mark.parametrize("seed", [1, 2])
def test_the_pilot_is_its_definition_written_plainly_bit_for_bit(seed):
    # The pilot's step is written out for speed (one Python call per sample); the runs'
    # bits follow its arithmetic, so it must do the definition's operations in the
    # definition's order. Exact equality: the same IEEE operations in the same order give
    # the same doubles on any machine; a reordered sum (a different last bit) fails here.
    # Seed 2 draws large errors, so the rate limit, the travel and the authority clip act.
    rng = np.random.default_rng(seed)
    scale = 1.0 if seed == 1 else 40.0
    parameters = PilotParameters(
        gain_factor=float(rng.uniform(0.5, 2.0)),
        delay_sec=float(rng.uniform(0.0, 0.6)),
        travel_norm=float(rng.uniform(0.5, 1.0)),
    )
    signals = [
        (
            TRIM_THETA_DEG + scale * float(rng.normal()),
            scale * float(rng.normal()),
            TARGET_KCAS + scale * float(rng.normal()),
            float(rng.uniform(-20.0, 20.0)),
        )
        for _ in range(400)
    ]
    p = CrossoverPilot(parameters, TARGET_KCAS, TRIM_THETA_DEG, TRIM_ELEVATOR)
    got = [p.step(*s) for s in signals]
    assert got == _plain_pilot(parameters, signals)
    assert len({c for c in got}) > 300  # the commands move (not a test of a pilot that holds still)


def _pitch_loop(preset: str, w_rad_sec: np.ndarray) -> np.ndarray:
    """The nominal pilot's pitch open loop on the model's linearization at the Table 3 climb,
    computed here from (A, B) with numpy, not with the pilot's code: the attitude per radian of
    elevator, theta(jw) = [(jw I - A)^-1 B]_theta, times the elevator's 25 deg per unit command
    (c208b.xml's pitch table on the pull side, the larger of its two slopes: the conservative
    one), 57.3 deg per rad of attitude seen, the gain, the lag, and the delay plus half of the
    20 Hz hold. The sign: a push (+) pitches the nose down, the pilot pushes on a nose-up error."""
    from pyicing.flight.icing import Icing
    from pyicing.flight.linearize import linearize
    from pyicing.flight.trim import trim
    from pyicing.jsbsim.model import C208B
    from pyicing.paper import conditions

    nominal = PilotParameters()
    model = C208B()
    Icing.preset(preset).apply(model)
    ss = linearize(model, trim(model, conditions.condition("table3")))
    A, b = np.asarray(ss.A), np.asarray(ss.B)[:, 0]
    theta_per_rad = np.array([np.linalg.solve(1j * w * np.eye(4) - A, b)[3] for w in w_rad_sec])
    delay_sec = nominal.delay_sec + 0.5 / nominal.rate_hz
    pilot_tf = nominal.pitch_gain_norm_per_deg / (1j * w_rad_sec * nominal.pitch_lag_sec + 1.0)
    return -pilot_tf * math.radians(25.0) * math.degrees(1.0) * theta_per_rad * np.exp(-1j * w_rad_sec * delay_sec)


def _margins(loop: np.ndarray, w_rad_sec: np.ndarray) -> tuple[float, float, float]:
    """The highest gain crossover, its phase margin (deg) and the gain margin, from a dense grid."""
    magnitude, phase = np.abs(loop), np.unwrap(np.angle(loop))
    crossings = np.nonzero(np.diff(np.sign(magnitude - 1.0)))[0]
    i = crossings[-1]
    wc = float(np.interp(0.0, np.log(magnitude[[i + 1, i]]), w_rad_sec[[i + 1, i]]))
    margin_deg = 180.0 + math.degrees(float(np.interp(wc, w_rad_sec[i : i + 2], phase[i : i + 2])))
    j = np.nonzero(np.diff(np.sign(phase + math.pi)))[0][0]
    return wc, margin_deg, 1.0 / float(magnitude[j])


def test_the_nominal_pilots_pitch_loop_has_its_stated_margins():
    # docs/risk.md, "The pilot": the gain is chosen so the clean airplane's pitch loop has a
    # 45 deg phase margin (McRuer's crossover model, a margin in the range his subjects kept).
    # Tolerance 1.5 deg: the gain is rounded to 0.05 /deg from the 0.0507 that gives 45.0 exactly
    # (about 1 deg of margin per 0.001 of gain), the grid's interpolation is far finer.
    w = np.logspace(-1.5, 1.5, 6000)
    wc, margin_deg, gain_margin = _margins(_pitch_loop("clean", w), w)
    assert margin_deg == pytest.approx(45.0, abs=1.5)
    assert 1.0 < wc < 2.0  # crossover between the phugoid (0.18 rad/s) and the short period (3.2)
    # The spread's upper tail (the gain factor to 2, inputs.py) can reach instability, the nominal cannot:
    assert 1.3 < gain_margin < 2.0
    _, iced_margin_deg, iced_gain_margin = _margins(_pitch_loop("full", w), w)
    assert iced_margin_deg > 30.0 and 1.0 < iced_gain_margin < 2.0


# --- one run ----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def flight():
    return F.RiskFlight()


def _outcome(row: dict) -> dict:
    return {k: v for k, v in row.items() if k not in (*F.COST_KEYS, F.CPU_KEY)}


def test_a_run_is_deterministic_in_one_model_and_in_a_fresh_one(flight):
    # Asymmetric ice, fin ice, turbulence and a slow pilot exercise every state a reset must clear.
    sample = {
        "wing_severity": 0.6,
        "wing_asymmetry": 0.3,
        "tail_severity": 0.5,
        "vertical_tail_severity": 0.4,
        "turbulence_w20_kt": 30.0,
        "turbulence_seed": 5,
        "pilot_delay_sec": 0.4,
        "weight_lb": 8000.0,
        "cg_percent_mac": 30.0,
    }
    first = flight.run(sample, duration_sec=20.0)
    flight.run({"turbulence_w20_kt": 45.0, "turbulence_seed": 9, "tail_severity": 1.0}, duration_sec=20.0)
    again = flight.run(sample, duration_sec=20.0)
    fresh = F.RiskFlight().run(sample, duration_sec=20.0)
    assert _outcome(first) == _outcome(again) == _outcome(fresh)  # bit for bit (NaN-free rows)
    assert {*F.COST_KEYS, F.CPU_KEY} <= set(first) and all(first[k] >= 0.0 for k in (*F.COST_KEYS, F.CPU_KEY))


def test_an_unknown_key_is_refused_before_any_work(flight):
    flight.run({}, duration_sec=1.0)
    before = flight.model.get("icing/tail/severity-final"), flight.model.get("simulation/sim-time-sec")
    with pytest.raises(ValueError, match="unknown sample keys wing_severty"):
        flight.run({"tail_severity": 1.0, "wing_severty": 0.5})
    with pytest.raises(ValueError, match="wing_severity"):
        flight.run({"tail_severity": 1.0, "wing_severity": 1.5})
    assert (flight.model.get("icing/tail/severity-final"), flight.model.get("simulation/sim-time-sec")) == before
    with pytest.raises(ValueError, match=r"at least one of the pilot's samples, 0\.05 s"):
        flight.run({"tail_severity": 1.0}, duration_sec=0.02)  # rounds to no sample of the 20 Hz pilot
    assert (flight.model.get("icing/tail/severity-final"), flight.model.get("simulation/sim-time-sec")) == before


def test_the_row_has_the_interfaces_fields(flight):
    row = flight.run({}, duration_sec=1.0)
    names = {"status", "loc", "loc_margin", *ENVELOPES, *(f"{n}_sec" for n in ENVELOPES), *F.COST_KEYS}
    names |= {f"{n}_margin" for n in ENVELOPES}
    assert names <= set(row)
    assert all(isinstance(v, str | bool | int | float) for v in row.values())


def test_the_nominal_pilot_holds_the_climb_in_light_turbulence(flight):
    # Development seed 11, light turbulence (15 kn, MIL-F-8785C), 100 s. The bounds are a pilot's
    # standard, not our output: airspeed within 10 kn of the target (the FAA's instrument
    # rating standard), the wings within 10 deg of level; the same airplane with the pilot's
    # gains near zero (0.01) banks further than the pilot lets it (the pilot does the holding).
    row, held = flight.history({"turbulence_w20_kt": 15.0, "turbulence_seed": 11}, duration_sec=100.0)
    assert row["status"] == "ok" and not row["loc"]
    assert np.abs(held["calibrated_airspeed_kts"] - 113.0).max() < 10.0
    assert np.abs(held["phi_deg"]).max() < 10.0
    _, loose = flight.history({"turbulence_w20_kt": 15.0, "turbulence_seed": 11, "pilot_gain_factor": 0.01})
    assert np.abs(loose["phi_deg"]).max() > np.abs(held["phi_deg"]).max()


def test_a_severe_case_exceeds_more_than_the_clean_nominal_one(flight):
    clean = flight.run({}, duration_sec=60.0)
    severe = flight.run(
        {
            "wing_severity": 1.0,
            "tail_severity": 1.0,
            "turbulence_w20_kt": 45.0,
            "turbulence_seed": 3,
            "pilot_delay_sec": 0.6,
            "pilot_gain_factor": 2.0,
        },
        duration_sec=60.0,
    )
    assert clean["envelopes_exceeded_max"] == 0 and not clean["loc"]
    assert severe["envelopes_exceeded_max"] > 0
    assert sum(severe[f"{n}_sec"] for n in ENVELOPES) > sum(clean[f"{n}_sec"] for n in ENVELOPES)
    assert severe["loc_margin"] < clean["loc_margin"]


def test_the_asymmetry_splits_the_wing_and_clips_the_halves():
    ph = F.phase("climb")
    icing = F.icing_of(F.check_sample({"wing_severity": 0.9, "wing_asymmetry": 0.4}, ph))
    assert (icing.left_wing, icing.right_wing) == (1.0, pytest.approx(0.7, abs=1e-15))
    assert not F.icing_of(F.check_sample({"wing_severity": 0.9}, ph)).asymmetric


def test_the_20ft_wind_selects_the_nearest_milspec_level():
    # MIL-F-8785C: 15, 30, 45 kn are light (index 3), moderate (4), severe (6); any wind is at least light.
    index = {w: F.turbulence_properties(w, 1)["atmosphere/turbulence/milspec/severity"] for w in (0, 1, 8, 22, 23, 44)}
    assert index == {0: 0.0, 1: 3.0, 8: 3.0, 22: 3.0, 23: 4.0, 44: 6.0}


def test_the_20ft_wind_sets_the_approachs_turbulence_but_only_its_level_in_the_climb(flight):
    # JSBSim's Milspec: below 1,000 ft AGL sigma_w is 0.1 of the 20 ft wind; at 15,000 ft only
    # the level's index counts (docs/risk.md). 15 and 20 kn are both "light".
    climb = [_outcome(flight.run({"turbulence_w20_kt": w, "turbulence_seed": 2}, 10.0)) for w in (15.0, 20.0)]
    assert climb[0] == climb[1]
    approach = F.RiskFlight("approach")
    low = [approach.run({"turbulence_w20_kt": w, "turbulence_seed": 2}, 10.0) for w in (15.0, 20.0)]
    assert low[0]["adverse_aerodynamics_margin"] != low[1]["adverse_aerodynamics_margin"]


def test_the_approach_extends_its_flaps_at_the_event_and_repeats():
    approach = F.RiskFlight("approach")
    sample = {"turbulence_w20_kt": 20.0, "turbulence_seed": 4, "event_time_sec": 5.0, "tail_severity": 0.5}
    first = approach.run(sample, 8.0)
    # the flaps travel 30 deg in 10 s (c208b.xml): 3 s after the command they are at 9 deg
    assert approach.model.get("fcs/flap-pos-deg") == pytest.approx(9.0, abs=0.1)
    approach.run({"event_time_sec": 1.0}, 8.0)
    assert _outcome(approach.run(sample, 8.0)) == _outcome(first)
    late = approach.run({**sample, "event_time_sec": 20.0}, 8.0)
    assert approach.model.get("fcs/flap-pos-deg") == 0.0 and _outcome(late) != _outcome(first)


def test_a_sample_that_does_not_trim_is_a_row_with_no_flight(flight, monkeypatch):
    from pyicing.core.errors import TrimError

    def fail(*_args, **_kwargs):
        raise TrimError("no trim", condition={}, residuals={})

    monkeypatch.setattr(F, "trim", fail)
    row = flight.run({"wing_severity": 1.0}, 5.0)
    assert row["status"] == "no_trim" and not row["loc"] and math.isnan(row["loc_margin"])
    assert row["flight_sec"] == 0.0 and not any(row[n] for n in ENVELOPES)


def test_a_blown_up_run_counts_as_a_loss_of_control_on_its_finite_part():
    # Hand-made samples of the recorded columns: calm for 4 samples, then NaN (an integration blown up).
    calm = {
        "time_sec": 0.0, "alpha_deg": 4.0, "wing_alpha_stall_rad": math.radians(13.5), "tail_alpha_rad": 0.0,
        "tail_alpha_stall_rad": math.radians(16.0), "beta_deg": 0.0, "phi_deg": 0.0, "theta_deg": 5.0,
        "calibrated_airspeed_kts": 113.0, "nz_g": 1.0, "elevator_cmd_norm": 0.0, "aileron_cmd_norm": 0.0,
        "height_agl_ft": 15000.0,
    }  # fmt: skip
    rows = [[calm[c] for c in F._RECORDED] for _ in range(6)]
    for k, row in enumerate(rows):
        row[0] = k * 0.025
    rows[4][1] = rows[5][1] = math.nan
    out = F._metric_row(np.array(rows), "diverged")
    assert out["status"] == "diverged" and out["loc"] and out["loc_margin"] <= -1.0
    assert out["adverse_aerodynamics_margin"] == pytest.approx(1 - 4.0 / 13.5, abs=1e-12)  # from the finite part
    rows[4][1] = rows[5][1] = 4.0
    rows[5][-1] = 3.0  # the CG 3 ft above the terrain: below the gear's 4.58 ft
    assert F._metric_row(np.array(rows), "ok")["status"] == "crashed"


def test_a_whole_seed_carried_as_a_float_is_that_seed_and_a_fraction_is_refused():
    ph = F.phase("climb")
    assert F.check_sample({"turbulence_seed": 5.0}, ph)["turbulence_seed"] == 5
    with pytest.raises(ValueError, match="turbulence_seed"):
        F.check_sample({"turbulence_seed": 5.5}, ph)
    with pytest.raises(ValueError, match="phase must be one of climb, approach, hold"):
        F.phase("cruise")


# --- the simulation's rate -------------------------------------------------------------


def test_a_rate_the_pilot_does_not_divide_is_refused_before_the_model_loads():
    assert F.SIM_RATE_HZ == 60  # docs/risk.md, "The simulation's rate": the rate validated against 120 Hz
    for rate in (50, 30, 0):  # 20 Hz does not divide 50 or 30; 0 is no rate
        with pytest.raises(ValueError, match="sim_rate_hz"):
            F.RiskFlight(sim_rate_hz=rate)


def test_the_model_steps_at_the_flights_rate_and_the_pilot_between_its_frames():
    # 60 Hz: JSBSim's dt is 1/60 s, and 10 s flown are 600 of its frames (3 per sample of the 20 Hz pilot).
    flight = F.RiskFlight(sim_rate_hz=60)
    assert flight.model.fdm.get_delta_t() == pytest.approx(1.0 / 60.0, rel=1e-15)
    flight.run({}, duration_sec=10.0)
    assert flight.model.get("simulation/frame") == 600
    assert flight.model.get("simulation/sim-time-sec") == pytest.approx(10.0, abs=1e-9)


# --- the hold ---------------------------------------------------------------------------


def test_the_standard_rate_bank_is_the_coordinated_turns():
    # tan(phi) = V omega / g: 120 KTAS = 202.54 ft/s at 3 deg/s (0.05236 rad/s), g = 32.174 ft/s^2,
    # tan(phi) = 0.32961, phi = 18.25 deg (by hand); the pilots' rule of thumb, KTAS / 10 + 7 = 19 deg, is near it.
    assert F.phases.standard_rate_bank_deg(120.0 * 1.6878099) == pytest.approx(18.25, abs=0.01)
    with pytest.raises(ValueError, match="true_airspeed_fps"):
        F.phases.standard_rate_bank_deg(0.0)


def test_the_hold_bank_command_rolls_in_turns_and_rolls_out():
    ph = F.phases
    bank = 20.0  # deg: 4 s of ramp at 5 deg/s, centred on the turn's start (10 s) and end (70 s)
    command = [ph.hold_bank_command_deg(t, bank) for t in (0.0, 7.9, 9.0, 10.0, 12.0, 40.0, 68.0, 70.0, 72.0, 90.0)]
    assert command == pytest.approx([0.0, 0.0, 5.0, 10.0, 20.0, 20.0, 20.0, 10.0, 0.0, 0.0], abs=1e-12)
    # the heading turned, at the standard rate for the full bank and pro rata in the ramps, is 180 deg
    t = np.linspace(0.0, 100.0, 100001)
    full_bank_sec = np.trapezoid([ph.hold_bank_command_deg(x, bank) / bank for x in t], t)
    assert full_bank_sec * ph.HOLD_TURN_RATE_DEG_SEC == pytest.approx(180.0, abs=0.01)


def test_the_clean_calm_hold_turns_180_deg_at_standard_rate_with_no_exceedance():
    # The bounds are the standard's, not our output: the bank within 2 deg of the standard-rate
    # bank through the turn (tan(phi) = V omega / g at the trimmed true airspeed) and the heading
    # turned 180 +/- 10 deg (the 60 s turn at 3 deg/s; 2 deg of bank is 10 % of the turn rate,
    # 9 deg over the turn); the airspeed within 10 kn of the hold's 120 KCAS (the FAA's
    # instrument-rating tolerance). No envelope is exceeded in the clean, calm hold.
    hold = F.RiskFlight("hold")
    row, h = hold.history({}, duration_sec=100.0)
    assert row["status"] == "ok" and row["envelopes_exceeded_max"] == 0 and not row["loc"]
    assert not any(row[n] for n in ENVELOPES)
    heading_deg = hold.model.get("attitude/psi-deg")
    assert heading_deg == pytest.approx(180.0, abs=10.0)  # from 0 (the canonical initial condition), right turn
    assert np.abs(h["calibrated_airspeed_kts"] - F.phases.HOLD_KCAS).max() < 10.0
    # the true airspeed flown (120 KCAS is about 139 KTAS at 10,000 ft) gives the bank: about 21 deg
    standard_deg = F.phases.standard_rate_bank_deg(hold.model.get("velocities/vt-fps"))
    assert 18.0 < standard_deg < 24.0
    assert np.abs(h.loc[20.0:60.0, "phi_deg"] - standard_deg).max() < 2.0
    assert np.abs(h.loc[:5.0, "phi_deg"]).max() < 0.5 and np.abs(h.loc[85.0:, "phi_deg"]).max() < 2.0


def test_the_60hz_flight_agrees_with_120hz_where_the_flight_does_not_depend_on_the_rate():
    # docs/risk.md, "The simulation's rate": in calm air (JSBSim's turbulence is discretized at
    # the step, so at another rate it is another realization), every margin of a run agrees
    # between the risk flight's 60 Hz and JSBSim's default 120 Hz (an independent reference: the
    # rate the model was built and checked at) within 0.02, the tolerance stated there (2 % of
    # the way from an axis's reference to its limit: 1.2 deg of bank, 0.27 deg of the clean
    # wing's alpha). Deterministic excitations: the hold's turn and the approach's flap
    # extension, iced, with a pilot off nominal.
    cases = (
        ("hold", {"wing_severity": 0.8, "tail_severity": 0.6, "pilot_gain_factor": 1.4, "pilot_delay_sec": 0.35}),
        ("approach", {"wing_severity": 0.5, "tail_severity": 0.9, "pilot_gain_factor": 1.2, "event_time_sec": 20.0}),
    )
    for phase, sample in cases:
        reference, fast = (F.RiskFlight(phase, sim_rate_hz=rate).run(sample, 100.0) for rate in (120, 60))
        assert reference["status"] == fast["status"] == "ok"
        for name in ("loc_margin", *(f"{n}_margin" for n in ENVELOPES)):
            assert fast[name] == pytest.approx(reference[name], abs=0.02), (phase, name)
        assert [fast[n] for n in ("loc", *ENVELOPES)] == [reference[n] for n in ("loc", *ENVELOPES)]
