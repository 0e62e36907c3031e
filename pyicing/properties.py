"""Catalog of every JSBSim property pyicing reads or writes: name, unit and meaning.

The rest of the package uses these constants, never string literals, so a renamed
property in the XML is caught in one place (a test checks every entry exists in the
loaded model).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Prop:
    name: str
    unit: str
    meaning: str
    writable: bool = False

    def __str__(self) -> str:
        return self.name


# --- initial conditions (written before run_ic) -------------------------------
IC_ALTITUDE = Prop("ic/h-sl-ft", "ft", "initial altitude above sea level", True)
IC_TRUE_AIRSPEED = Prop("ic/vt-fps", "ft/s", "initial true airspeed", True)
IC_CALIBRATED_AIRSPEED = Prop("ic/vc-kts", "kn", "initial calibrated airspeed", True)
IC_EQUIVALENT_AIRSPEED = Prop("ic/ve-kts", "kn", "initial equivalent airspeed", True)
IC_ALPHA = Prop("ic/alpha-rad", "rad", "initial angle of attack", True)
IC_BETA = Prop("ic/beta-rad", "rad", "initial sideslip", True)
IC_GAMMA = Prop("ic/gamma-rad", "rad", "initial flight-path angle", True)
IC_TERRAIN_ELEVATION = Prop("ic/terrain-elevation-ft", "ft", "terrain elevation under the airplane", True)
IC_PHI = Prop("ic/phi-rad", "rad", "initial bank angle", True)
IC_PSI = Prop("ic/psi-true-rad", "rad", "initial true heading", True)
IC_P = Prop("ic/p-rad_sec", "rad/s", "initial body roll rate", True)
IC_Q = Prop("ic/q-rad_sec", "rad/s", "initial body pitch rate", True)
IC_R = Prop("ic/r-rad_sec", "rad/s", "initial body yaw rate", True)

# --- pilot controls (written) --------------------------------------------------
ELEVATOR_CMD = Prop("fcs/elevator-cmd-norm", "-", "elevator command, -1 (pull) .. 1 (push)", True)
PITCH_TRIM_CMD = Prop("fcs/pitch-trim-cmd-norm", "-", "pitch trim command, added to the elevator", True)
AILERON_CMD = Prop("fcs/aileron-cmd-norm", "-", "aileron command, -1 .. 1 (right roll +)", True)
RUDDER_CMD = Prop("fcs/rudder-cmd-norm", "-", "rudder command, -1 .. 1", True)
FLAP_CMD = Prop("fcs/flap-cmd-norm", "-", "flap command, 0 (up) .. 1 (30 deg)", True)
THROTTLE_CMD = Prop("fcs/throttle-cmd-norm", "-", "power lever, 0 flight idle .. 1 maximum power", True)
PROP_LEVER_CMD = Prop("fcs/advance-cmd-norm", "-", "propeller lever, 0 (1600 rpm) .. 1 (1900 rpm)", True)

# --- loading (written) -----------------------------------------------------------
GROSS_WEIGHT = Prop("loading/gross-weight-lbs", "lbf", "gross weight asked of the loading system", True)
CG_FRACTION = Prop("loading/cg-fraction-mac", "-", "CG asked of the loading system, fraction of cbar", True)
PAYLOAD_FEASIBLE = Prop("loading/payload-feasible", "bool", "1 when the asked loading is feasible")

# --- read-only outputs -------------------------------------------------------------
WEIGHT = Prop("inertia/weight-lbs", "lbf", "airplane weight")
CG_X = Prop("inertia/cg-x-in", "in", "CG station")
IYY = Prop("inertia/iyy-slugs_ft2", "slug ft^2", "pitch inertia about the CG")
EMPTY_WEIGHT = Prop("inertia/empty-weight-lbs", "lbf", "empty weight")
FUEL_LBS = Prop("loading/fuel-lbs", "lbf", "fuel in both tanks (as of the last evaluation)")
TANK_CONTENTS = (
    Prop("propulsion/tank[0]/contents-lbs", "lbf", "fuel in the left wing tank", True),
    Prop("propulsion/tank[1]/contents-lbs", "lbf", "fuel in the right wing tank", True),
)
ALTITUDE = Prop("position/h-sl-ft", "ft", "altitude above sea level")
TRUE_AIRSPEED_FPS = Prop("velocities/vt-fps", "ft/s", "true airspeed")
TRUE_AIRSPEED_KTS = Prop("velocities/vtrue-kts", "kn", "true airspeed")
CALIBRATED_AIRSPEED = Prop("velocities/vc-kts", "kn", "calibrated airspeed")
EQUIVALENT_AIRSPEED = Prop("velocities/ve-kts", "kn", "equivalent airspeed")
U_BODY = Prop("velocities/u-fps", "ft/s", "body x velocity")
W_BODY = Prop("velocities/w-fps", "ft/s", "body z velocity")
UDOT = Prop("accelerations/udot-ft_sec2", "ft/s^2", "body x acceleration")
WDOT = Prop("accelerations/wdot-ft_sec2", "ft/s^2", "body z acceleration")
QDOT = Prop("accelerations/qdot-rad_sec2", "rad/s^2", "body pitch acceleration")
PDOT = Prop("accelerations/pdot-rad_sec2", "rad/s^2", "body roll acceleration")
RDOT = Prop("accelerations/rdot-rad_sec2", "rad/s^2", "body yaw acceleration")
VDOT_BODY = Prop("accelerations/vdot-ft_sec2", "ft/s^2", "body y acceleration")
ALPHA = Prop("aero/alpha-rad", "rad", "angle of attack")
ALPHA_DEG = Prop("aero/alpha-deg", "deg", "angle of attack")
ALPHADOT = Prop("aero/alphadot-rad_sec", "rad/s", "rate of change of angle of attack")
BETA = Prop("aero/beta-rad", "rad", "sideslip")
THETA = Prop("attitude/theta-rad", "rad", "pitch attitude")
THETA_DEG = Prop("attitude/theta-deg", "deg", "pitch attitude")
PHI = Prop("attitude/phi-rad", "rad", "bank angle")
GAMMA = Prop("flight-path/gamma-rad", "rad", "flight-path angle")
P_BODY = Prop("velocities/p-rad_sec", "rad/s", "body roll rate")
Q_BODY = Prop("velocities/q-rad_sec", "rad/s", "body pitch rate")
R_BODY = Prop("velocities/r-rad_sec", "rad/s", "body yaw rate")
CLIMB_RATE = Prop("velocities/h-dot-fps", "ft/s", "rate of climb")
QBAR = Prop("aero/qbar-psf", "lbf/ft^2", "dynamic pressure")
CL = Prop("aero/CL", "-", "airplane lift coefficient")
CD = Prop("aero/CD", "-", "airplane drag coefficient")
ELEVATOR_POS = Prop("fcs/elevator-pos-rad", "rad", "elevator deflection, trailing edge down +")
ELEVATOR_POS_DEG = Prop("fcs/elevator-pos-deg", "deg", "elevator deflection, trailing edge down +")
AILERON_POS = Prop("fcs/aileron-pos-rad", "rad", "aileron deflection")
RUDDER_POS = Prop("fcs/rudder-pos-rad", "rad", "rudder deflection")
THRUST = Prop("powerplant/thrust-lbs", "lbf", "total thrust (propeller + jet)")
SHAFT_POWER = Prop("powerplant/shaft-power-hp", "hp", "engine shaft power")
SHAFT_POWER_AVAILABLE = Prop("powerplant/shaft-power-available-hp", "hp", "shaft power at full power lever")
PROP_EFFICIENCY = Prop("powerplant/prop-efficiency", "-", "propeller efficiency")
TAIL_ALPHA = Prop("aero/ht/alpha-rad", "rad", "horizontal tail angle of attack")
SIM_TIME = Prop("simulation/sim-time-sec", "s", "simulation time")
WING_STALL_MARGIN = Prop("aero/wf/stall-margin-deg", "deg", "alpha below the (iced) wing stall angle")
TAIL_STALL_MARGIN = Prop("aero/ht/stall-margin-deg", "deg", "tail angle of attack below the (iced) tail stall angle")
THROTTLE_NORM = Prop("powerplant/throttle-norm", "-", "power lever the engine sees: command plus input, clipped")

# --- pilot (systems/c208b-pilot.xml) --------------------------------------------
INPUT_SHAPE = Prop(
    "pilot/input/shape", "-", "input generator: 0 none, 1 step, 2 singlet, 3 doublet, 4 ramp, 5 table", True
)
INPUT_AMPLITUDE = Prop("pilot/input/amplitude-deg", "deg", "input's elevator amplitude, trailing edge down +", True)
INPUT_POWER_AMPLITUDE = Prop("pilot/input/power-amplitude-norm", "-", "input's power lever amplitude", True)
INPUT_START = Prop("pilot/input/start-time-sec", "s", "input start time", True)
INPUT_DURATION = Prop("pilot/input/duration-sec", "s", "input duration (pulse, doublet, ramp, table)", True)
CLIMB_PILOT_ENGAGE = Prop("pilot/climb/engage", "bool", "1: the climb pilot holds airspeed with the elevator", True)
CLIMB_PILOT_START = Prop("pilot/climb/start-time-sec", "s", "time the climb pilot starts holding airspeed", True)
CLIMB_PILOT_TARGET = Prop("pilot/climb/target-kcas", "kn", "calibrated airspeed the climb pilot holds", True)
REPLAY_ELEVATOR = Prop("pilot/replay/elevator-deg", "deg", "replayed elevator, written by Python each step", True)
PILOT_ELEVATOR = Prop("pilot/elevator-offset-deg", "deg", "elevator the pilot system adds to the command")
PILOT_POWER_LEVER = Prop("fcs/throttle-offset-norm", "-", "power lever the pilot system adds to the command")

CATALOG: tuple[Prop, ...] = (*(v for v in dict(globals()).values() if isinstance(v, Prop)), *TANK_CONTENTS)
BY_NAME: dict[str, Prop] = {p.name: p for p in CATALOG}
