"""The equations of motion through the model: JSBSim evaluated (dt = 0) at a measured state.

What the equation error of both estimators compares with the accelerometers and the
differentiated pitch rate: for candidate severities, the specific forces and the pitch
acceleration the model computes at the airmass-relative state the vane, gyro and pitot
measure. Python computes no force: :meth:`pyicing.model.C208B.evaluate` runs every JSBSim
model once with dt = 0 at the state written.

A model is prepared once per candidate (:func:`prepared_model`) and evaluated at as many
states as needed (:func:`evaluate_state`); the severities of a prepared model can be moved
with :func:`set_severities` (two checked writes) without loading it again.
"""

from __future__ import annotations

import numpy as np

from .. import properties as P
from ..icing import Icing
from ..model import C208B

# What evaluate_state returns, in order.
OUTPUTS = ("nz_g", "nx_g", "qdot_rad_sec2", "alphadot_rad_sec", "true_airspeed_fps")
_SEVERITY_FINAL = {surface: P.BY_NAME[f"icing/{surface}/severity-final"] for surface in ("wing", "tail")}
_FORCE_X, _FORCE_Z = "forces/fbx-total-lbs", "forces/fbz-total-lbs"


def prepared_model(theta, weight_lbs: float, cg_fraction: float, power_lever: float) -> C208B:
    """A model with the ice ``theta`` = (wing, tail) severity (no ramp, no boots), loaded to
    ``weight_lbs`` at ``cg_fraction``, the elevator command zero (the measured elevator is
    replayed by :func:`evaluate_state`) and the power lever at ``power_lever``."""
    model = C208B()
    Icing(wing=float(theta[0]), tail=float(theta[1])).apply(model)
    model.set_loading(weight_lbs, cg_fraction)
    model.set(P.ELEVATOR_CMD, 0.0)
    model.set(P.THROTTLE_CMD, power_lever)
    return model


def set_severities(model: C208B, theta) -> None:
    """Move a prepared model's ice to ``theta`` = (wing, tail) (its ramp and boots are none:
    the severity the aerodynamics see is the final one)."""
    model.set(_SEVERITY_FINAL["wing"], float(theta[0]))
    model.set(_SEVERITY_FINAL["tail"], float(theta[1]))


def evaluate_state(
    model: C208B,
    alpha_rad: float,
    q_rad_sec: float,
    calibrated_airspeed_kts: float,
    altitude_ft: float,
    elevator_deg: float,
    *,
    p_rad_sec: float = 0.0,
    r_rad_sec: float = 0.0,
    beta_rad: float = 0.0,
    phi_rad: float = 0.0,
    gamma_rad: float = 0.0,
    alphadot_iterations: int = 8,
) -> tuple[float, float, float, float, float]:
    """The model at one measured state (``q_rad_sec`` the airmass-relative pitch rate the
    aerodynamics see; roll and yaw rate, sideslip, bank and flight-path angle zero unless
    given: the specific forces and moments do not depend on the attitude, the inertial
    alpha-dot does, through gravity, :func:`flight_path_angle`): :data:`OUTPUTS`,
    the specific forces (the non-gravitational body force over the weight, as an
    accelerometer at the CG senses it), the pitch acceleration, the inertial alpha-dot and
    the true airspeed. ``alphadot_iterations``: :meth:`pyicing.model.C208B.evaluate`'s."""
    model.set(P.REPLAY_ELEVATOR, elevator_deg)
    model.set(P.IC_ALTITUDE, altitude_ft)
    model.set(P.IC_CALIBRATED_AIRSPEED, calibrated_airspeed_kts)
    model.set(P.IC_BETA, beta_rad)
    model.set(P.IC_PHI, phi_rad)
    model.set(P.IC_P, p_rad_sec)
    model.set(P.IC_R, r_rad_sec)
    model.set(P.IC_Q, q_rad_sec)
    model.set(P.IC_GAMMA, gamma_rad)
    model.set(P.IC_ALPHA, alpha_rad)
    model.evaluate(alphadot_iterations)
    weight = model.get(P.WEIGHT)
    return (
        -model.get(_FORCE_Z) / weight,
        model.get(_FORCE_X) / weight,
        model.get(P.QDOT),
        model.get(P.ALPHADOT),
        model.get(P.TRUE_AIRSPEED_FPS),
    )


def flight_path_angle(alpha_rad, beta_rad, phi_rad, theta_rad):
    """The flight-path angle that gives the pitch attitude ``theta_rad`` with the vane's
    alpha and beta and the bank ``phi_rad`` (JSBSim's initial-condition relation, as
    :func:`evaluate_state` is given it); arrays or numbers, rad."""
    a, b, f, t = (np.asarray(v, dtype=float) for v in (alpha_rad, beta_rad, phi_rad, theta_rad))
    sin_gamma = np.cos(a) * np.cos(b) * np.sin(t) - (
        np.sin(f) * np.sin(b) + np.cos(f) * np.sin(a) * np.cos(b)
    ) * np.cos(t)
    return np.arcsin(np.clip(sin_gamma, -1.0, 1.0))
