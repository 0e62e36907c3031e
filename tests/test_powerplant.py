"""Tests of the PT6A-114A powerplant system (engine/pt6a-114a.xml).

The system is hosted by a minimal rig aircraft (tests/rig/aircraft/powerplant_rig)
and evaluated by JSBSim itself.  Expectations come from public data (FAA TCDS
A37CE, the 208B POH, 14 CFR 33.73), from momentum theory, or from the model's own
stated algebra; none is a number copied from the XML.  Each check says where its
expectation comes from and why its tolerance is what it is.

Steady evaluations use JSBSim's trim status, as pyicing's C208B.evaluate does: the
system's dynamic states (actuators) then equal their commands.  Dynamic checks fly
the rig with its equations of motion frozen, so the airspeed and atmosphere stay
constant while the engine moves.

Run:  /work/venv/bin/python -m pytest tests/test_powerplant.py -q -W error
"""

from __future__ import annotations

import itertools
import math
import pathlib

import jsbsim
import numpy as np
import pytest
from lxml import etree

from pyicing.performance import propeller_tables as pt

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent
RIG_ROOT = HERE / "rig"
SYSTEM_XML = REPO / "engine" / "pt6a-114a.xml"
XSD_DIR = REPO.parent / "shared" / "jsbsim-xsd"  # outside the project tree

# Public data, independent of the XML -------------------------------------------
# FAA TCDS A37CE, Model 208B with PT6A-114A:
TCDS_SHP = 675.0  # takeoff / maximum continuous shaft power
TCDS_TORQUE_1900 = 1865.0  # ft-lbf at 1900 rpm
TCDS_TORQUE_MAX = 1970.0  # ft-lbf, permitted at reduced propeller speed
TCDS_RPM_MAX = 1900.0
# Propeller: McCauley three-blade, 106 in diameter (208B).
DISK_AREA_FT2 = math.pi / 4.0 * (106.0 / 12.0) ** 2
# Unit conversions (definitions, not model data)
FT_LBF_S_PER_HP = 550.0
FPS_PER_KT = 1852.0 / 0.3048 / 3600.0

OUTPUTS = [
    "prop-rpm",
    "shaft-power-available-hp",
    "shaft-power-hp",
    "torque-lbft",
    "advance-ratio",
    "power-coefficient",
    "thrust-coefficient",
    "prop-efficiency",
    "prop-thrust-lbs",
    "jet-thrust-lbs",
    "thrust-lbs",
    "fuel-flow-pph",
    "gas-power-hp",
    "ng-pct",
    "itt-degc",
]
# The system's dynamic states (actuators), each with its command
STATES = {
    "gg/speed-lag-norm": "gg/speed-cmd-norm",
    "governor/setting-lag-norm": "governor/setting-cmd-norm",
    "governor/power-seen-norm": "gg/power-norm",
    "feather/blade-norm": "feather/command-norm",
    "beta/blade-norm": "beta-norm",
}
# JSBSim's own engine property names (FGEngine, FGTurboProp, FGPropeller) and the
# system output each one publishes
ENGINE_PROPERTIES = {
    "n1": "ng-pct",
    "itt-c": "itt-degc",
    "propeller-rpm": "prop-rpm",
    "power-hp": "shaft-power-hp",
    "propeller-torque-ftlb": "torque-lbft",
    "thrust-lbs": "thrust-lbs",
    "advance-ratio": "advance-ratio",
    "thrust-coefficient": "thrust-coefficient",
    "fuel-flow-rate-pps": "fuel-flow-pps",
}
# Inputs of the system that JSBSim computes (atmosphere and velocities)
JSBSIM_INPUTS = [
    "atmosphere/rho-slugs_ft3",
    "atmosphere/delta",
    "atmosphere/theta",
    "atmosphere/T-R",
    "atmosphere/P-psf",
    "velocities/vt-fps",
    "velocities/mach",
]
FREEZE_INTEGRATORS = [
    "simulation/integrator/rate/rotational",
    "simulation/integrator/rate/translational",
    "simulation/integrator/position/rotational",
    "simulation/integrator/position/translational",
]


# Helpers ---------------------------------------------------------------------


class RecordingLogger(jsbsim.FGLogger):
    """Collects JSBSim log records (level, text) instead of printing them."""

    def __init__(self):
        super().__init__()
        self.records: list[tuple[int, str]] = []
        self._level = None
        self._text = ""

    def set_level(self, level):
        self._level, self._text = level, ""

    def file_location(self, filename, line):
        self._text += f"[{filename}:{line}] "

    def message(self, message):
        self._text += message

    def format(self, format):
        pass

    def flush(self):
        if self._level is not None:
            self.records.append((int(self._level), self._text))
        self._level, self._text = None, ""

    def problems(self) -> list[str]:
        """Non-empty WARN/ERROR/FATAL records.  (JSBSim 1.3.3 emits one empty WARN
        record when it reads a <planet> element, as the rig does, even when it
        has nothing to report; an empty record prints nothing.)"""
        bad = {int(jsbsim.LogLevel.WARN), int(jsbsim.LogLevel.ERROR), int(jsbsim.LogLevel.FATAL)}
        return [t for lvl, t in self.records if lvl in bad and t.strip()]


@pytest.fixture(scope="module")
def logger():
    previous = jsbsim.get_logger()
    rec = RecordingLogger()
    jsbsim.set_logger(rec)
    yield rec
    jsbsim.set_logger(previous)


def new_fdm() -> jsbsim.FGFDMExec:
    fdm = jsbsim.FGFDMExec(str(RIG_ROOT))
    assert fdm.load_model("powerplant_rig"), "rig aircraft failed to load"
    return fdm


@pytest.fixture(scope="module")
def fdm(logger):
    return new_fdm()


def evaluate(fdm, alt_ft, ktas, throttle=1.0, advance=1.0, beta=0.0, feather=0.0) -> dict:
    """Set an ISA initial condition and evaluate the system at dt = 0 under trim
    status (run_ic), as pyicing's C208B.evaluate does: every state at its command."""
    fdm["ic/h-sl-ft"] = alt_ft
    fdm["ic/vt-kts"] = ktas
    fdm["fcs/throttle-cmd-norm"] = throttle
    fdm["fcs/advance-cmd-norm"] = advance
    fdm["fcs/beta-cmd-norm"] = beta
    fdm["fcs/feather-cmd-norm"] = feather
    fdm.set_trim_status(True)
    try:
        assert fdm.run_ic()
    finally:
        fdm.set_trim_status(False)
    out = {name: fdm["powerplant/" + name] for name in OUTPUTS}
    out.update({name: fdm[name] for name in JSBSIM_INPUTS})
    return out


def frozen(alt_ft, ktas, **levers):
    """A fresh rig evaluated (trim status) at the levers, its equations of motion then
    frozen so that dt > 0 frames keep every atmosphere/velocity input bit-constant."""
    fdm = new_fdm()
    evaluate(fdm, alt_ft, ktas, **levers)
    for prop in FREEZE_INTEGRATORS:
        fdm[prop] = 0
    return fdm


def fly(fdm, seconds, names):
    """Run dt > 0 frames for ``seconds``; return times and the named powerplant outputs."""
    t, rows = [], []
    end = fdm.get_sim_time() + seconds
    while fdm.get_sim_time() < end - 1e-9:
        fdm.run()
        t.append(fdm.get_sim_time())
        rows.append([fdm["powerplant/" + n] for n in names])
    return np.array(t), np.array(rows)


def settle(fdm, seconds=40.0):
    """Fly ``seconds``: long enough for every state to come within the settle
    tolerance (1e-9) of its command: the slowest, the gas generator, is rate limited
    for at most 3.3 s and then closes its last gap with a 1 s lag, ln(1e9) x 1 s = 21 s."""
    fly(fdm, seconds, [])


def froude_efficiency(thrust, rho, v, area):
    """Ideal actuator-disk (Rankine-Froude) efficiency for thrust T > 0 at speed V:
    eta_F = 2 / (1 + sqrt(1 + T / (q A))),  q = rho V^2 / 2."""
    return 2.0 / (1.0 + math.sqrt(1.0 + thrust / (0.5 * rho * v * v * area)))


def parse_table(fcs_name):
    """Return the numbers of the <tableData> of fcs_function `fcs_name`."""
    parser = etree.XMLParser(remove_comments=True)
    doc = etree.parse(str(SYSTEM_XML), parser)
    found = doc.xpath(f"//fcs_function[@name='{fcs_name}']//tableData")
    assert len(found) == 1, fcs_name
    lines = [ln.split() for ln in found[0].text.strip().splitlines() if ln.strip()]
    return [[float(x) for x in ln] for ln in lines]


# (a) loading ----------------------------------------------------------------


def test_rig_loads_without_warnings(capfd):
    """(a) The rig, and with it the system, loads and initializes; JSBSim reports no
    warning or error and nothing is written to stdout/stderr."""
    previous = jsbsim.get_logger()
    rec = RecordingLogger()
    jsbsim.set_logger(rec)
    try:
        fdm = new_fdm()
        fdm["ic/h-sl-ft"] = 0.0
        fdm["ic/vt-kts"] = 0.0
        assert fdm.run_ic()
    finally:
        jsbsim.set_logger(previous)
    captured = capfd.readouterr()
    assert rec.problems() == []
    assert captured.out == "" and captured.err == ""
    for name in [*OUTPUTS, "throttle-norm", "advance-norm", *STATES]:
        assert math.isfinite(fdm["powerplant/" + name]), name
    # Declared defaults (interface): power lever 0, propeller lever 1 (1900 rpm), no
    # BETA range, not feathered.
    assert fdm["fcs/throttle-cmd-norm"] == 0.0
    assert fdm["fcs/advance-cmd-norm"] == 1.0
    assert fdm["fcs/beta-cmd-norm"] == 0.0
    assert fdm["fcs/feather-cmd-norm"] == 0.0


def test_system_state_is_held_only_by_actuators():
    """Design rule: the only components with memory are <actuator>s, the states listed
    in STATES; nothing else (lag_filter, integrator, pid, kinematic, filters...).
    An actuator's output equals its input while JSBSim's trim status is set; the other
    stateful components advance by their load-time dt even at dt = 0, so they would
    make trims and linearizations depend on history (docs/powerplant.md)."""
    doc = etree.parse(str(SYSTEM_XML), etree.XMLParser(remove_comments=True))
    elements = [el for ch in doc.getroot().iter("channel") for el in ch]
    assert {el.tag for el in elements} == {"fcs_function", "switch", "actuator"}
    actuators = {el.get("name") for el in elements if el.tag == "actuator"}
    assert actuators == {"powerplant/" + name for name in STATES}
    assert len(list(doc.getroot().iter("channel"))) == 1  # one channel: states and algebra in order
    assert doc.getroot().get("name") == "PT6A-114A powerplant"


# (b) power and torque limits --------------------------------------------------


@pytest.mark.parametrize("alt_ft, ktas", [(0.0, 0.0), (15000.0, 142.0)])
def test_power_and_torque_limits(fdm, alt_ft, ktas):
    """(b) Over all lever settings, shaft power <= 675 shp and torque <= the TCDS
    limit (1865 ft-lbf at 1900 rpm, 1970 ft-lbf at any speed).  Torque must equal
    P/(2 pi n) (definition).  Tolerance 1e-9 relative: pure round-off."""
    for advance in np.linspace(0.0, 1.0, 7):
        for throttle in np.linspace(0.0, 1.0, 11):
            r = evaluate(fdm, alt_ft, ktas, throttle, advance)
            rpm = r["prop-rpm"]
            assert 1600.0 - 1e-9 <= rpm <= TCDS_RPM_MAX + 1e-9
            assert r["shaft-power-hp"] <= TCDS_SHP * (1 + 1e-9)
            assert r["shaft-power-hp"] <= r["shaft-power-available-hp"] * (1 + 1e-12)
            assert r["shaft-power-available-hp"] <= TCDS_SHP * (1 + 1e-9)
            assert r["torque-lbft"] <= TCDS_TORQUE_MAX * (1 + 1e-9)
            if advance == 1.0:
                assert rpm == TCDS_RPM_MAX
                assert r["torque-lbft"] <= TCDS_TORQUE_1900 * (1 + 1e-9)
            q_def = r["shaft-power-hp"] * 33000.0 / (2.0 * math.pi * rpm)
            assert r["torque-lbft"] == pytest.approx(q_def, rel=1e-9)


def test_power_available_levels(fdm):
    """(b) Levels of the available power.
    Sea-level static ISA: the engine is flat rated (TCDS A37CE); at 1900 rpm the
    torque limit gives 1865 x 1900 / 5252.1 = 674.7 shp, so expect 674-675 shp.
    15,000 ft ISA, 142 KTAS: 208B climb charts and pilots report an ITT/torque-
    limited engine giving of the order of 500-600 shp there (brief); expect that
    band, and a torque below the 1865 ft-lbf limit (i.e. not torque limited)."""
    sl = evaluate(fdm, 0.0, 0.0, 1.0, 1.0)
    assert 674.0 <= sl["shaft-power-available-hp"] <= TCDS_SHP
    assert sl["shaft-power-hp"] == sl["shaft-power-available-hp"]
    alt = evaluate(fdm, 15000.0, 142.0, 1.0, 1.0)
    assert 500.0 <= alt["shaft-power-available-hp"] <= 600.0
    assert alt["torque-lbft"] < TCDS_TORQUE_1900
    # Power available never increases with altitude at fixed speed (ISA lapse).
    p = [evaluate(fdm, h, 142.0)["shaft-power-available-hp"] for h in range(0, 25001, 2500)]
    assert all(b <= a for a, b in itertools.pairwise(p))
    # Flight idle is a small positive power (< 10 % of the rating, assumption).
    idle = evaluate(fdm, 0.0, 0.0, 0.0, 1.0)
    assert 0.0 < idle["shaft-power-hp"] < 0.1 * TCDS_SHP


def test_lever_clipping_and_monotonicity(fdm):
    """Inputs are clipped to their ranges inside the system; thrust rises with the
    power lever (more shaft power into a governed propeller)."""
    ref_hi = evaluate(fdm, 5000.0, 120.0, 1.0, 1.0)
    assert evaluate(fdm, 5000.0, 120.0, 1.7, 3.0)["thrust-lbs"] == ref_hi["thrust-lbs"]
    ref_lo = evaluate(fdm, 5000.0, 120.0, 0.0, 0.0)
    assert evaluate(fdm, 5000.0, 120.0, -0.5, -2.0)["thrust-lbs"] == ref_lo["thrust-lbs"]
    assert ref_lo["prop-rpm"] == 1600.0 and ref_hi["prop-rpm"] == 1900.0
    thrust = [evaluate(fdm, 5000.0, 120.0, t, 1.0)["thrust-lbs"] for t in np.linspace(0, 1, 11)]
    assert all(b > a for a, b in itertools.pairwise(thrust))


# (c) self-consistency -------------------------------------------------------------


@pytest.mark.parametrize(
    "alt_ft, ktas, throttle, advance",
    [
        (0.0, 60.0, 1.0, 1.0),
        (0.0, 175.0, 0.3, 1.0),
        (8000.0, 130.0, 0.7, 0.5),
        (15000.0, 142.0, 1.0, 1.0),
        (15000.0, 142.0, 1.0, 0.0),
        (25000.0, 150.0, 0.5, 0.2),
    ],
)
def test_outputs_self_consistent(fdm, alt_ft, ktas, throttle, advance):
    """(c) Thrust = eta x P x 550 / V + jet thrust (definition of efficiency), and
    J, Cp, CT agree with their definitions using JSBSim's own rho and V.
    Tolerance 1e-6 relative (brief); the algebra is exact up to round-off."""
    r = evaluate(fdm, alt_ft, ktas, throttle, advance)
    v = r["velocities/vt-fps"]
    rho = r["atmosphere/rho-slugs_ft3"]
    n = r["prop-rpm"] / 60.0
    d = 106.0 / 12.0
    p = r["shaft-power-hp"] * FT_LBF_S_PER_HP
    expected = r["prop-efficiency"] * p / v + r["jet-thrust-lbs"]
    assert r["thrust-lbs"] == pytest.approx(expected, rel=1e-6)
    assert r["thrust-lbs"] == pytest.approx(r["prop-thrust-lbs"] + r["jet-thrust-lbs"], rel=1e-12)
    assert r["advance-ratio"] == pytest.approx(v / (n * d), rel=1e-6)
    assert r["power-coefficient"] == pytest.approx(p / (rho * n**3 * d**5), rel=1e-6)
    # The table's CT is the isolated propeller's; installed, the thrust is eta_installed times it.
    installed = fdm["powerplant/param/installed-efficiency"]
    assert r["prop-thrust-lbs"] == pytest.approx(installed * r["thrust-coefficient"] * rho * n**2 * d**4, rel=1e-6)
    # The JSBSim velocity is the commanded true airspeed (IC), to 1e-6.
    assert v == pytest.approx(ktas * FPS_PER_KT, rel=1e-6)


def test_fuel_flow_psfc(fdm):
    """Fuel flow is PSFC x shaft power with a PSFC of 0.6-0.65 lb/(shp h), the
    published range for PT6A engines of this class (brief)."""
    for alt, kt, thr in [(0.0, 0.0, 1.0), (15000.0, 142.0, 1.0), (10000.0, 150.0, 0.4)]:
        r = evaluate(fdm, alt, kt, thr)
        psfc = r["fuel-flow-pph"] / r["shaft-power-hp"]
        assert 0.60 <= psfc <= 0.65


def test_jet_thrust_small(fdm):
    """Residual PT6 jet thrust is 'tens of lbf' at maximum power (brief): 10-100 lbf,
    and below 5 % of the total static thrust."""
    r = evaluate(fdm, 0.0, 0.0, 1.0, 1.0)
    assert 10.0 <= r["jet-thrust-lbs"] <= 100.0
    assert r["jet-thrust-lbs"] < 0.05 * r["thrust-lbs"]


# (d) momentum-theory bound on efficiency ------------------------------------


def test_efficiency_below_froude_limit(fdm):
    """(d) For every flight condition with positive propeller thrust, the efficiency
    does not exceed the ideal actuator-disk (Froude) efficiency for the same
    thrust, disk area (106 in propeller) and speed: momentum theory, no tolerance
    beyond round-off (1e-12)."""
    checked = 0
    for alt in (0.0, 5000.0, 10000.0, 15000.0, 20000.0, 25000.0):
        for ktas in (40.0, 80.0, 120.0, 142.0, 175.0, 200.0):
            for throttle in (0.0, 0.2, 0.5, 1.0):
                for advance in (0.0, 0.5, 1.0):
                    r = evaluate(fdm, alt, ktas, throttle, advance)
                    t = r["prop-thrust-lbs"]
                    if t <= 0.0:
                        assert r["prop-efficiency"] <= 0.0
                        continue
                    eta_f = froude_efficiency(t, r["atmosphere/rho-slugs_ft3"], r["velocities/vt-fps"], DISK_AREA_FT2)
                    assert r["prop-efficiency"] <= eta_f + 1e-12, (alt, ktas, throttle, advance)
                    assert r["prop-efficiency"] < 1.0
                    checked += 1
    assert checked > 300


def test_cruise_climb_efficiency_plausible(fdm):
    """At 15,000 ft ISA, 142 KTAS, maximum power: a constant-speed propeller of this
    class runs at 0.70-0.88 efficiency (published propeller charts peak at about
    0.85-0.88), and at 0.75-0.95 of the Froude ideal (profile and swirl losses)."""
    r = evaluate(fdm, 15000.0, 142.0, 1.0, 1.0)
    eta = r["prop-efficiency"]
    assert 0.70 <= eta <= 0.88
    eta_f = froude_efficiency(
        r["prop-thrust-lbs"], r["atmosphere/rho-slugs_ft3"], r["velocities/vt-fps"], DISK_AREA_FT2
    )
    assert 0.75 <= eta / eta_f <= 0.95


# (e) static thrust --------------------------------------------------------------


@pytest.mark.parametrize("advance", [1.0, 0.0])
def test_static_thrust_bounds(fdm, advance):
    """(e) Sea-level static ISA, maximum power: the propeller thrust is below the
    ideal actuator-disk static thrust (2 rho A P^2)^(1/3) (momentum theory), and the
    implied figure of merit FM = T^1.5 / (P sqrt(2 rho A)) lies in 0.6-0.85, the
    range of real propellers and rotors (ideal = 1)."""
    r = evaluate(fdm, 0.0, 0.0, 1.0, advance)
    assert r["advance-ratio"] == 0.0 and r["prop-efficiency"] == 0.0
    rho = r["atmosphere/rho-slugs_ft3"]
    p = r["shaft-power-hp"] * FT_LBF_S_PER_HP
    t = r["prop-thrust-lbs"]
    t_ideal = (2.0 * rho * DISK_AREA_FT2 * p * p) ** (1.0 / 3.0)
    assert 0.0 < t < t_ideal
    fm = t**1.5 / (p * math.sqrt(2.0 * rho * DISK_AREA_FT2))
    assert 0.6 <= fm <= 0.85


# (f) exactness: the steady state of the dynamic powerplant is the algebraic one ------


LEVERS = ("fcs/throttle-cmd-norm", "fcs/advance-cmd-norm", "fcs/beta-cmd-norm", "fcs/feather-cmd-norm")


def _inputs(fdm):
    return tuple(fdm[p] for p in [*JSBSIM_INPUTS, *LEVERS])


def _outputs(fdm):
    return tuple(fdm["powerplant/" + name] for name in OUTPUTS)


def _lever_history(fdm, seconds=60.0, seed=7):
    """dt > 0 frames with random levers, BETA and feather included, changed every 0.5 s."""
    rng = np.random.default_rng(seed)
    end = fdm.get_sim_time() + seconds
    while fdm.get_sim_time() < end:
        fdm["fcs/throttle-cmd-norm"] = rng.uniform()
        fdm["fcs/advance-cmd-norm"] = rng.uniform()
        fdm["fcs/beta-cmd-norm"] = rng.uniform() * (rng.uniform() < 0.3)
        fdm["fcs/feather-cmd-norm"] = float(rng.uniform() < 0.2)
        for _ in range(60):
            fdm.run()
    fdm["fcs/beta-cmd-norm"] = 0.0
    fdm["fcs/feather-cmd-norm"] = 0.0


# Conditions: the paper's (Table 3 climb at 15,000 ft and 142 KTAS, the Appendix's FC1
# at 4,631 ft and 102 KTAS), sea-level static and fast, high altitude; levers inside their
# travel (0.314 and 0.766 were the cases' trims before the drag and propeller fit) and at its edges.
EXACT_POINTS = [
    (15000.0, 142.0, 0.765975975040441, 1.0),
    (15000.0, 142.0, 1.0, 1.0),
    (4631.0, 101.92, 0.31420422787263896, 1.0),
    (0.0, 0.0, 1.0, 0.0),
    (0.0, 175.0, 0.2, 0.5),
    (25000.0, 160.0, 0.55, 0.3),
]


def test_dt0_evaluation_is_history_free_and_algebraic(logger):
    """(f) At dt = 0 (trim status) every state equals its command, whatever the lever
    history: after a minute of random levers (BETA and feather included) in flight,
    evaluations at the paper's conditions and others equal those of a fresh rig, bit
    for bit (difference 0.0), for every output.  And they are the algebraic
    powerplant: the power is idle + lever x (available - idle) and the speed
    1600 + 300 x lever, recomputed here in the same floating-point operations, bit for
    bit; the governor transient, feather and BETA blades are exactly 0."""
    fdm = frozen(5000.0, 120.0)
    _lever_history(fdm)
    # The same initial conditions set in the same order: JSBSim's initial-condition setters
    # convert from the previous ones, so the airspeed's last bit depends on that order.
    fresh = frozen(5000.0, 120.0)
    for alt, kt, thr, adv in EXACT_POINTS:
        after = evaluate(fdm, alt, kt, thr, adv)
        reference = evaluate(fresh, alt, kt, thr, adv)
        assert after == reference, (alt, kt, thr, adv)
        g = {n: fdm["powerplant/" + n] for n in ("idle-power-hp", "shaft-power-available-hp", "throttle-norm")}
        assert after["gas-power-hp"] == g["idle-power-hp"] + g["throttle-norm"] * (
            g["shaft-power-available-hp"] - g["idle-power-hp"]
        )
        assert after["shaft-power-hp"] == after["gas-power-hp"]  # no windmilling deficit from a lever of 0.2 on
        assert after["prop-rpm"] == 1600.0 + 300.0 * fdm["powerplant/advance-norm"]
        assert fdm["powerplant/governor/np-transient-rpm"] == 0.0
        assert fdm["powerplant/feather/blade-norm"] == 0.0 and fdm["powerplant/beta/blade-norm"] == 0.0
        for state, command in STATES.items():
            assert fdm["powerplant/" + state] == fdm["powerplant/" + command], state


@pytest.mark.parametrize("alt_ft, ktas", [(15000.0, 142.0), (0.0, 0.0), (3000.0, 90.0)])
def test_flight_steady_state_equals_dt0_bit_for_bit(logger, alt_ft, ktas):
    """(f) In flight, once the states have settled, the outputs are the dt = 0 ones bit
    for bit: a state within the settle tolerance of its command is taken as at it (a
    lag only converges to its command to the last bits).  The rig's equations of
    motion are frozen, so the inputs stay bit-constant while time advances."""
    fdm = frozen(alt_ft, ktas, throttle=0.8, advance=0.9)
    inputs_ic, outputs_ic = _inputs(fdm), _outputs(fdm)
    # dt = 0 again via suspended integration: identical.
    fdm.suspend_integration()
    for _ in range(3):
        fdm.run()
        assert _outputs(fdm) == outputs_ic
    fdm.resume_integration()
    _lever_history(fdm, seconds=20.0)
    fdm["fcs/throttle-cmd-norm"] = 0.8
    fdm["fcs/advance-cmd-norm"] = 0.9
    t0 = fdm.get_sim_time()
    settle(fdm)
    assert fdm.get_sim_time() > t0 and fdm.get_delta_t() > 0.0
    assert _inputs(fdm) == inputs_ic, "rig state not frozen: the comparison would be void"
    assert _outputs(fdm) == outputs_ic


def test_reset_puts_the_states_at_the_default_levers(logger):
    """JSBSim's reset_to_initial_conditions zeroes every actuator and puts the declared
    levers back to their defaults (power 0, propeller 1, no BETA, no feather).  The
    states are defined so that zero is the equilibrium of those defaults (flight idle,
    1900 rpm, not feathered, at the flight-idle stop): after a reset the system is a
    fresh one, bit for bit, with no evaluation under trim status needed."""
    fdm = new_fdm()
    evaluate(fdm, 5000.0, 120.0, throttle=0.7, advance=0.3, beta=0.4, feather=1.0)
    fly(fdm, 5.0, [])
    fdm.reset_to_initial_conditions(0)
    fresh = new_fdm()
    fresh["ic/h-sl-ft"] = 5000.0
    fresh["ic/vt-kts"] = 120.0
    assert fresh.run_ic()
    assert _inputs(fdm) == _inputs(fresh)
    assert _outputs(fdm) == _outputs(fresh)
    assert all(fdm["powerplant/" + state] == 0.0 for state in STATES)


# (i) dynamics: spool, governor, feather, BETA and reverse, windmilling ---------------

# 15,000 ft ISA and 142 KTAS (113 KCAS, the 208B climb schedule and the paper's Table 3),
# where the maximum power is the thermodynamic (ITT) limit.
CLIMB = (15000.0, 142.0)


def _fraction_times(t, values, start, end, fractions):
    """First time each fraction of the change start -> end is reached."""
    frac = (values - start) / (end - start)
    return [float(t[np.argmax(frac >= f)]) if (frac >= f).any() else math.inf for f in fractions]


@pytest.mark.parametrize("lever_from, lever_to", [(0.0, 1.0), (1.0, 0.0)])
def test_spool_up_and_down_take_seconds(logger, lever_from, lever_to):
    """A power-lever slam at 15,000 ft ISA, 142 KTAS.  Accelerating, 90 % of the power
    change within 2-5 s and 95 % within 5 s: 14 CFR 33.73(b) asks for flight idle to
    95 % of takeoff power in at most 5 s; 2 s is below what the gas generator's 1 s
    lag alone gives for 90 % of the power (P ~ Ng^2 above idle: 90 % of the power is
    95 % of the speed, 3.0 s), so the lower bound fails only if the engine were made
    (nearly) instant.  Decelerating, the same 2-5 s for 90 % of the change.  The
    power moves monotonically (a first order with a rate limit does not overshoot)
    and settles on the dt = 0 value of the new lever, bit for bit."""
    fdm = frozen(*CLIMB, throttle=lever_from)
    target = evaluate(new_fdm(), *CLIMB, throttle=lever_to)
    start = fdm["powerplant/gas-power-hp"]
    end = target["gas-power-hp"]
    assert abs(end - start) > 500.0  # idle <-> 560 shp at this condition
    fdm["fcs/throttle-cmd-norm"] = lever_to
    t0 = fdm.get_sim_time()  # the lever moves here
    t, rows = fly(fdm, 10.0, ["gas-power-hp"])
    power = rows[:, 0]
    t90, t95 = _fraction_times(t - t0, power, start, end, (0.90, 0.95))
    assert 2.0 <= t90 <= 5.0, t90
    if lever_to > lever_from:
        assert t95 <= 5.0, t95
    steps = np.diff(power) * np.sign(end - start)
    assert (steps >= 0.0).all()  # monotonic
    settle(fdm)
    assert fdm["powerplant/gas-power-hp"] == end
    assert fdm["powerplant/thrust-lbs"] == target["thrust-lbs"]


def test_governor_over_and_underspeed_return_to_the_governed_rpm(logger):
    """A power change moves the propeller off speed until the governor catches up:
    over speed accelerating, under speed decelerating, by more than 10 rpm (visible on
    a tachometer) and less than 5 % of 1900 rpm (a governor's transient, well inside
    the over-speed governor's margin; estimate), and back to exactly 1900 rpm
    (TCDS A37CE governed maximum) once settled.  A propeller-lever pull from 1900 to
    1600 rpm moves Np down to within 1 rpm of 1600 in 3 s (150 rpm/s and a 0.5 s lag:
    2.5 s) without undershooting, and settles on 1600 exactly."""
    fdm = frozen(*CLIMB, throttle=0.0)
    fdm["fcs/throttle-cmd-norm"] = 1.0
    _, rows = fly(fdm, 10.0, ["prop-rpm"])
    assert 1900.0 + 10.0 < rows.max() < 1900.0 * 1.05
    settle(fdm)
    assert fdm["powerplant/prop-rpm"] == 1900.0
    fdm["fcs/throttle-cmd-norm"] = 0.0
    _, rows = fly(fdm, 10.0, ["prop-rpm"])
    assert 1900.0 * 0.95 < rows.min() < 1900.0 - 10.0
    settle(fdm)
    assert fdm["powerplant/prop-rpm"] == 1900.0

    fdm["fcs/throttle-cmd-norm"] = 0.8
    settle(fdm)
    fdm["fcs/advance-cmd-norm"] = 0.0
    _, rows = fly(fdm, 3.0, ["prop-rpm"])
    assert abs(rows[-1, 0] - 1600.0) < 1.0 and rows.min() >= 1600.0
    assert (np.diff(rows[:, 0]) <= 0.0).all()
    settle(fdm)
    assert fdm["powerplant/prop-rpm"] == 1600.0


def test_feathering_turns_thrust_into_the_feathered_drag(logger):
    """Power lever at idle, 100 KTAS at sea level: on the feather command the blades
    travel to feather in 5 s (rate-limited, so exactly feathered after it); the
    propeller speed falls monotonically to the feathered speed and no shaft power is
    absorbed; the thrust is the feathered propeller's drag, C q A_disk, plus the jet
    (definition, 1e-9 relative: round-off), negative, and smaller in size than the
    windmilling (unfeathered) idle propeller's drag (why one feathers).  Unfeathering
    returns to the governed state bit for bit."""
    fdm = frozen(0.0, 100.0, throttle=0.0)
    unfeathered = _outputs(fdm)
    windmilling = fdm["powerplant/thrust-lbs"]
    assert windmilling < 0.0  # idle at 100 KTAS windmills (test_windmilling_idle_thrust)
    fdm["fcs/feather-cmd-norm"] = 1.0
    t, rows = fly(fdm, 6.0, ["prop-rpm", "feather/blade-norm"])
    assert (np.diff(rows[:, 0]) <= 0.0).all() and rows[int(np.argmax(t - t[0] >= 1.0)), 0] < 1900.0 - 100.0
    assert rows[int(np.argmax(t - t[0] >= 4.0)), 1] < 1.0  # still travelling after 4 s
    assert fdm["powerplant/feather/blade-norm"] == 1.0
    assert fdm["powerplant/prop-rpm"] == fdm["powerplant/param/prop-rpm-feathered"] < 0.2 * 1900.0
    assert fdm["powerplant/shaft-power-hp"] == 0.0
    rho, v = fdm["atmosphere/rho-slugs_ft3"], fdm["velocities/vt-fps"]
    drag = fdm["powerplant/param/feathered-drag-coefficient"] * 0.5 * rho * v * v * DISK_AREA_FT2
    assert fdm["powerplant/prop-thrust-lbs"] == pytest.approx(-drag, rel=1e-9)
    assert fdm["powerplant/thrust-lbs"] == pytest.approx(-drag + fdm["powerplant/jet-thrust-lbs"], rel=1e-9)
    assert windmilling < fdm["powerplant/thrust-lbs"] < 0.0
    fdm["fcs/feather-cmd-norm"] = 0.0
    settle(fdm)
    assert _outputs(fdm) == unfeathered


@pytest.mark.parametrize("ktas", [0.0, 40.0])
def test_beta_range_gives_progressively_negative_thrust(fdm, ktas):
    """Power lever aft of IDLE on the ground roll (sea level, static and 40 KTAS): the
    thrust falls monotonically with the lever; at the zero-thrust point (0.5) it is
    near zero static (208B POH: "near zero thrust in a static, 52 % idle condition":
    within 5 lbf, against 336 lbf at idle) and the gas generator is still at idle
    (Ng 52 %, POH); at maximum reverse it is negative, and its size is what momentum
    theory allows the reverse power with a figure of merit between 0.3 and the
    forward propeller's 0.72 (reverse-pitch blades work their sections backwards)."""
    levers = np.linspace(0.0, 1.0, 11)
    thrust = [evaluate(fdm, 0.0, ktas, throttle=0.0, beta=b)["thrust-lbs"] for b in levers]
    assert all(b < a for a, b in itertools.pairwise(thrust))
    detent = evaluate(fdm, 0.0, ktas, throttle=0.0, beta=0.5)
    assert detent["ng-pct"] == 52.0
    if ktas == 0.0:
        assert abs(detent["thrust-lbs"]) < 5.0 < thrust[0]
    rev = evaluate(fdm, 0.0, ktas, throttle=0.0, beta=1.0)
    assert rev["thrust-lbs"] < 0.0
    prop = -rev["prop-thrust-lbs"]
    p = rev["shaft-power-hp"] * FT_LBF_S_PER_HP
    fm = prop**1.5 / (p * math.sqrt(2.0 * rev["atmosphere/rho-slugs_ft3"] * DISK_AREA_FT2))
    assert 0.3 < fm < 0.72
    forward_static = evaluate(fdm, 0.0, 0.0, throttle=1.0)["thrust-lbs"]
    assert 0.3 * forward_static < -rev["thrust-lbs"] < 0.7 * forward_static


def test_reverse_builds_up_with_the_gas_generator(logger):
    """From idle, static at sea level, the lever slammed to maximum reverse: the blade
    reaches full reverse in 2 s and the gas generator spools like a forward slam, so
    the thrust is negative within 2.5 s and within 10 % of its final value in 5 s, but
    after 1 s (the blade halfway, the gas generator barely off idle) it has less than
    half of it."""
    fdm = frozen(0.0, 0.0, throttle=0.0)
    final = evaluate(new_fdm(), 0.0, 0.0, throttle=0.0, beta=1.0)["thrust-lbs"]
    fdm["fcs/beta-cmd-norm"] = 1.0
    t, rows = fly(fdm, 5.0, ["thrust-lbs"])
    assert rows[int(np.argmax(t - t[0] >= 2.5)), 0] < 0.0
    assert abs(rows[-1, 0] - final) < 0.1 * abs(final)
    assert rows[int(np.argmax(t - t[0] >= 1.0)), 0] > 0.5 * final  # not instant


def test_windmilling_idle_thrust(fdm):
    """Flight-idle thrust is positive static and at low speed and turns negative at
    higher speed (the airstream drives the propeller): at sea level from 100 KTAS and
    at 15,000 ft from 120 KTAS, up to Vmo (175 KCAS) and beyond.  (The model's zero
    crossing is near 80 KTAS; the bounds leave it room.)  At an advance ratio of 1 and
    above the idle propeller receives no shaft power at all, so its thrust is the
    windmill state's CT(J, 0) rho n^2 D^4 (< 0).  A power lever of 0.2 and above is
    untouched by the windmilling (test (f) holds it bit for bit)."""
    for alt, speeds_pos, speeds_neg in (
        (0.0, (0.0, 40.0, 60.0), (100.0, 140.0, 175.0)),
        (15000.0, (0.0,), (120.0, 142.0, 200.0)),
    ):
        for kt in speeds_pos:
            assert evaluate(fdm, alt, kt, throttle=0.0)["thrust-lbs"] > 0.0, (alt, kt)
        for kt in speeds_neg:
            assert evaluate(fdm, alt, kt, throttle=0.0)["thrust-lbs"] < 0.0, (alt, kt)
    fast = evaluate(fdm, 0.0, 175.0, throttle=0.0)
    assert fast["advance-ratio"] > 1.0
    assert fast["shaft-power-hp"] == 0.0 and fast["power-coefficient"] == 0.0
    assert fast["prop-thrust-lbs"] < 0.0 and fast["prop-efficiency"] == 0.0


def test_itt_ng_and_torque_within_the_published_limits(fdm):
    """At maximum power, 15,000 ft ISA 142 KTAS (ITT-limited there), the ITT is within
    the 805 C maximum (TCDS A37CE, POH) and the Ng within 101.6 % (POH); at sea-level
    static the torque is at its 1865 ft-lbf limit (TCDS) while the ITT and Ng are
    lower (torque limited, not temperature limited); flight idle is at 52 % Ng (POH).
    Neither flag is set at any lever at either condition."""
    climb = evaluate(fdm, *CLIMB, throttle=1.0)
    # ITT-limited there: near the limit (above 700 C) but within it
    assert 700.0 < climb["itt-degc"] <= 805.0 and fdm["powerplant/itt-exceeded"] == 0.0
    assert 95.0 < climb["ng-pct"] <= 101.6
    sea = evaluate(fdm, 0.0, 0.0, throttle=1.0)
    assert sea["torque-lbft"] == pytest.approx(TCDS_TORQUE_1900, rel=1e-9)
    assert sea["itt-degc"] < climb["itt-degc"] and sea["ng-pct"] < climb["ng-pct"]
    assert evaluate(fdm, 0.0, 0.0, throttle=0.0)["ng-pct"] == 52.0
    for alt, kt in (CLIMB, (0.0, 0.0)):
        for thr in np.linspace(0.0, 1.0, 11):
            for adv in (0.0, 1.0):
                evaluate(fdm, alt, kt, throttle=thr, advance=adv)
                assert fdm["powerplant/itt-exceeded"] == 0.0 and fdm["powerplant/torque-exceeded"] == 0.0


def test_limit_flags_fire_above_the_limits():
    """The flags follow their definitions: the ITT flag fires when an engine runs hotter
    than the limit (its climb ITT raised to 850 C), the torque flag when the torque is
    above the limit by more than the margin (the margin set to -1 ft-lbf: at the torque
    limit, sea-level static maximum power, and not at idle)."""
    fdm = new_fdm()
    fdm["powerplant/param/itt-climb-degc"] = 850.0
    evaluate(fdm, *CLIMB, throttle=1.0)
    assert fdm["powerplant/itt-degc"] > 805.0 and fdm["powerplant/itt-exceeded"] == 1.0
    evaluate(fdm, *CLIMB, throttle=0.0)
    assert fdm["powerplant/itt-exceeded"] == 0.0
    fdm["powerplant/param/torque-flag-margin-lbft"] = -1.0
    evaluate(fdm, 0.0, 0.0, throttle=1.0)
    assert fdm["powerplant/torque-exceeded"] == 1.0
    evaluate(fdm, 0.0, 0.0, throttle=0.0)
    assert fdm["powerplant/torque-exceeded"] == 0.0


def test_jsbsim_engine_properties_are_published(fdm):
    """The system publishes JSBSim's own engine property names (FGTurboProp: n1, itt-c,
    power-hp; FGPropeller: propeller-rpm, propeller-torque-ftlb, advance-ratio,
    thrust-coefficient; FGEngine: thrust-lbs, fuel-flow-rate-pps) under
    propulsion/engine[0]/, equal to its own outputs, with no JSBSim engine defined
    (engine 0 and engine name the same node)."""
    assert fdm.get_propulsion().get_num_engines() == 0
    evaluate(fdm, 8000.0, 130.0, throttle=0.6, advance=0.5)
    for name, output in ENGINE_PROPERTIES.items():
        assert fdm[f"propulsion/engine[0]/{name}"] == fdm["powerplant/" + output], name
        assert fdm[f"propulsion/engine/{name}"] == fdm["powerplant/" + output], name
    assert fdm["propulsion/engine[0]/fuel-flow-rate-pps"] == pytest.approx(fdm["powerplant/fuel-flow-pph"] / 3600.0)


def test_c208b_dynamics_run_at_any_time_step():
    """pyicing.jsbsim.model sets JSBSim's time step before loading (each flight-control
    component takes its channel's step when read): the spool-up takes the same time at
    1/60 s as at 1/120 s (within one 0.1 s channel period).  Loaded first and then set,
    the lags would run at half speed at 1/60 s (6.4 s instead of 3.2 s)."""
    from pyicing.jsbsim.model import C208B

    times = []
    for dt in (1.0 / 120.0, 1.0 / 60.0):
        model = C208B(dt_s=dt)
        f = model.fdm
        f["ic/h-sl-ft"], f["ic/vt-kts"], f["fcs/throttle-cmd-norm"] = 15000.0, 142.0, 0.0
        model.evaluate()
        start = f["powerplant/gas-power-hp"]
        for prop in FREEZE_INTEGRATORS:
            f[prop] = 0
        f["fcs/throttle-cmd-norm"] = 1.0
        t, p = [], []
        while f.get_sim_time() < 8.0:
            f.run()
            t.append(f.get_sim_time())
            p.append(f["powerplant/gas-power-hp"])
        assert f.get_delta_t() == dt
        times.append(_fraction_times(np.array(t), np.array(p), start, p[-1], (0.9,))[0])
    assert abs(times[0] - times[1]) <= 0.1 + 1e-9 and 2.0 <= times[0] <= 5.0


# (g) XML tables versus pyicing.performance.propeller_tables ------------------


def test_xml_tables_match_generator():
    """(g) The XML holds exactly what pyicing.performance.propeller_tables computes: the CT and
    torque tables equal the script's arrays to the printed rounding, the printed
    <tableData> blocks appear verbatim in the XML, and so do the constants."""
    tables = pt.compute_tables()
    xml_text = SYSTEM_XML.read_text()

    rows = parse_table("powerplant/thrust-coefficient")
    cp_keys = np.array(rows[0])
    j_keys = np.array([r[0] for r in rows[1:]])
    ct = np.array([r[1:] for r in rows[1:]])
    np.testing.assert_allclose(cp_keys, tables["Cp"], rtol=0, atol=5e-4)
    np.testing.assert_allclose(j_keys, tables["J"], rtol=0, atol=5e-2)
    assert ct.shape == tables["CT"].shape
    half_ulp = 0.5 * 10.0 ** (-pt.CT_DECIMALS)
    np.testing.assert_allclose(ct, tables["CT"], rtol=0, atol=half_ulp * (1 + 1e-9))

    torque = np.array(parse_table("powerplant/torque-limit-lbft"))
    np.testing.assert_array_equal(torque[:, 0], tables["torque_rpm"])
    np.testing.assert_array_equal(torque[:, 1], tables["torque_limit_lbft"])

    assert pt.format_ct_table(tables) in xml_text
    assert pt.format_torque_table(tables) in xml_text
    for line in pt.format_params(tables).splitlines():
        assert line in xml_text, line
    # The actuators' <lag> break frequencies (numbers: JSBSim's schema takes no property there).
    doc = etree.parse(str(SYSTEM_XML), etree.XMLParser(remove_comments=True))
    lags = {el.get("name"): float(el.findtext("lag")) for el in doc.iter("actuator") if el.find("lag") is not None}
    assert lags == tables["lags_per_s"]

    # Table size stays modest (per-step cost, brief).
    assert ct.size <= 400


def test_jsbsim_reads_the_table_as_written(fdm):
    """The comments inside <tableData> do not disturb JSBSim's parser: the CT that
    JSBSim returns equals a bilinear interpolation of the parsed XML table at
    JSBSim's own (J, Cp) (tolerance 1e-12: round-off of the interpolation)."""
    rows = parse_table("powerplant/thrust-coefficient")
    cp_keys = np.array(rows[0])
    j_keys = np.array([r[0] for r in rows[1:]])
    ct = np.array([r[1:] for r in rows[1:]])

    def bilinear(j, cp):
        j = min(max(j, j_keys[0]), j_keys[-1])
        cp = min(max(cp, cp_keys[0]), cp_keys[-1])
        r = min(max(np.searchsorted(j_keys, j), 1), len(j_keys) - 1)
        c = min(max(np.searchsorted(cp_keys, cp), 1), len(cp_keys) - 1)
        fr = (j - j_keys[r - 1]) / (j_keys[r] - j_keys[r - 1])
        fc = (cp - cp_keys[c - 1]) / (cp_keys[c] - cp_keys[c - 1])
        lo = ct[r - 1, c - 1] + fr * (ct[r, c - 1] - ct[r - 1, c - 1])
        hi = ct[r - 1, c] + fr * (ct[r, c] - ct[r - 1, c])
        return lo + fc * (hi - lo)

    for alt, kt, thr, adv in [(0, 0, 1, 1), (15000, 142, 1, 1), (5000, 100, 0.3, 0.4), (0, 170, 0, 1)]:
        r = evaluate(fdm, alt, kt, thr, adv)
        expected = bilinear(r["advance-ratio"], r["power-coefficient"])
        assert r["thrust-coefficient"] == pytest.approx(expected, abs=1e-12)


# (h) schema ----------------------------------------------------------------------


def test_system_file_validates_against_schema():
    """(h) engine/pt6a-114a.xml validates against JSBSim's JSBSimSystem.xsd."""
    xsd = XSD_DIR / "JSBSimSystem.xsd"
    if not xsd.is_file():
        pytest.skip(f"JSBSim schemas not available at {XSD_DIR} (outside the project tree)")
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    doc = etree.parse(str(SYSTEM_XML))
    assert schema.validate(doc), str(schema.error_log)
