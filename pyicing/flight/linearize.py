"""Numerical linearization of the JSBSim model about a trim point.

Each column of A and B is a central difference of the state derivatives that JSBSim
computes at a perturbed state (dt = 0 evaluations, see :meth:`C208B.evaluate`).
Longitudinal variables are the paper's: stability axes, x = [u ft/s, alpha rad,
q rad/s, theta rad], inputs [delta_e rad, delta_T]; at the trim point the
stability-axis speed perturbation is the true-airspeed perturbation.

delta_T is the power lever (0 flight idle .. 1 maximum power); the paper's delta_T
has no stated normalisation, so its column is shown beside the paper's but not
compared.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import control
import numpy as np

from ..jsbsim import properties as P
from ..jsbsim.model import C208B
from .trim import TrimResult

# Signal names carry their units (python-control looks signals up by name); delta_T is
# the power lever's normalised travel, 0 flight idle .. 1 maximum power.
LONGITUDINAL_STATES = ("u_ft_sec", "alpha_rad", "q_rad_sec", "theta_rad")
LONGITUDINAL_INPUTS = ("delta_e_rad", "delta_T_norm")
LATERAL_STATES = ("beta_rad", "p_rad_sec", "r_rad_sec", "phi_rad")
LATERAL_INPUTS = ("delta_a_rad", "delta_r_rad")

# Central-difference steps: small against the trim values, large against round-off
# (the model is linear in alpha, q and the controls, so truncation error is nil there).
_STATE_STEPS = (0.5, 1e-3, 1e-3, 1e-3)
_INPUT_STEP = 1e-3


_CONTROL_BOUNDS = {
    "elevator": P.ELEVATOR_CMD.bounds,
    "aileron": P.AILERON_CMD.bounds,
    "rudder": P.RUDDER_CMD.bounds,
    "throttle": P.THROTTLE_CMD.bounds,
}


def _trim_state(model: C208B, trim: TrimResult) -> dict[str, float]:
    return {
        "vt": trim.true_airspeed_fps,
        "h": trim.altitude_ft,
        "alpha": math.radians(trim.alpha_deg),
        "theta": math.radians(trim.theta_deg),
        "beta": 0.0,
        "phi": 0.0,
        "p": 0.0,
        "q": 0.0,
        "r": 0.0,
        "elevator": trim.elevator_cmd_norm,
        "aileron": 0.0,
        "rudder": 0.0,
        "throttle": trim.throttle_norm,
    }


def _apply(model: C208B, s: dict[str, float]) -> None:
    model.set(P.ELEVATOR_CMD, s["elevator"])
    model.set(P.PITCH_TRIM_CMD, 0.0)
    model.set(P.AILERON_CMD, s["aileron"])
    model.set(P.RUDDER_CMD, s["rudder"])
    model.set(P.THROTTLE_CMD, s["throttle"])
    model.set(P.IC_ALTITUDE, s["h"])
    model.set(P.IC_TRUE_AIRSPEED, s["vt"])
    model.set(P.IC_BETA, s["beta"])
    model.set(P.IC_PHI, s["phi"])
    model.set(P.IC_P, s["p"])
    model.set(P.IC_Q, s["q"])
    model.set(P.IC_R, s["r"])
    # JSBSim's IC takes (alpha, gamma); theta = gamma + alpha when wings are level.
    model.set(P.IC_GAMMA, s["theta"] - s["alpha"])
    model.set(P.IC_ALPHA, s["alpha"])
    model.evaluate()


def _longitudinal_derivatives(model: C208B) -> np.ndarray:
    u, w = model.get(P.U_BODY), model.get(P.W_BODY)
    udot, wdot = model.get(P.UDOT), model.get(P.WDOT)
    v2 = u * u + w * w
    vdot = (u * udot + w * wdot) / math.sqrt(v2)
    alphadot = (u * wdot - w * udot) / v2
    return np.array([vdot, alphadot, model.get(P.QDOT), model.get(P.Q_BODY)])


def _lateral_derivatives(model: C208B) -> np.ndarray:
    # Small-perturbation beta-dot at beta = 0 from the body side acceleration (which
    # holds gravity's g sin(phi) cos(theta) and the -r u + p w kinematic terms).
    betadot = model.get(P.VDOT_BODY) / model.get(P.TRUE_AIRSPEED_FPS)
    phidot = model.get(P.P_BODY) + math.tan(model.get(P.THETA)) * model.get(P.R_BODY)
    return np.array([betadot, model.get(P.PDOT), model.get(P.RDOT), phidot])


def _jacobian(
    model: C208B,
    base: dict[str, float],
    keys: tuple[str, ...],
    steps: tuple[float, ...],
    derivatives: Callable[[C208B], np.ndarray],
    measured: dict[str, P.Prop] | None = None,
) -> np.ndarray:
    """Central differences of ``derivatives`` with respect to ``keys``.

    For a key in ``measured``, the column is divided by the change of that property
    (e.g. the elevator angle a command produced) rather than by the step itself.
    """
    columns = []
    for key, step in zip(keys, steps, strict=True):
        plus, minus = dict(base), dict(base)
        # A control at the end of its travel (full power) is differenced one-sided: the
        # model refuses a command beyond the travel, and the engine would clip it anyway.
        lo, hi = _CONTROL_BOUNDS.get(key, (-math.inf, math.inf))
        plus[key] = min(hi, base[key] + step)
        minus[key] = max(lo, base[key] - step)
        _apply(model, plus)
        f_plus = derivatives(model)
        x_plus = model.get(measured[key]) if measured and key in measured else plus[key]
        _apply(model, minus)
        f_minus = derivatives(model)
        x_minus = model.get(measured[key]) if measured and key in measured else minus[key]
        columns.append((f_plus - f_minus) / (x_plus - x_minus))
    _apply(model, base)
    return np.column_stack(columns)


def _state_space(A: np.ndarray, B: np.ndarray, states, inputs, name: str) -> control.StateSpace:
    # Every state is an output: the model a reader compares with the paper's (A, B).
    return control.ss(
        A,
        B,
        np.eye(len(states)),
        np.zeros((len(states), len(inputs))),
        states=list(states),
        inputs=list(inputs),
        outputs=list(states),
        name=name,
    )


def linearize(model: C208B, trim: TrimResult) -> control.StateSpace:
    """Longitudinal small-perturbation model at ``trim`` in the paper's variables.

    The flight state and controls come from ``trim``; the loading and the ice are the
    model's as they stand (so one trim point can be linearized clean and iced). Each
    column of A and B is a central difference of the derivatives JSBSim computes at
    dt = 0 (a control at the end of its travel is differenced one-sided); the elevator
    column is per radian of the elevator deflection the command produced. ``model``
    is left at the trim state.

    Parameters
    ----------
    model : C208B
        The model, loaded (weight and CG) and iced as the linear model should be:
        normally the one :func:`pyicing.flight.trim.trim` just left at ``trim``.
    trim : TrimResult
        The trim point: its true airspeed, altitude, alpha, theta, elevator command
        and power lever (wings level, no rates, no sideslip).

    Returns
    -------
    control.StateSpace
        ``c208b_longitudinal``: x = [u ft/s, alpha rad, q rad/s, theta rad] (named
        :data:`LONGITUDINAL_STATES`, stability axes), inputs [delta_e rad, delta_T]
        (:data:`LONGITUDINAL_INPUTS`; delta_T is the power lever, 0 flight idle .. 1
        maximum power), outputs the states (C the identity, D zero).
    """
    base = _trim_state(model, trim)
    a_keys = ("vt", "alpha", "q", "theta")
    A = _jacobian(model, base, a_keys, _STATE_STEPS, _longitudinal_derivatives)
    B = _jacobian(
        model,
        base,
        ("elevator", "throttle"),
        (_INPUT_STEP, _INPUT_STEP),
        _longitudinal_derivatives,
        measured={"elevator": P.ELEVATOR_POS},
    )
    return _state_space(A, B, LONGITUDINAL_STATES, LONGITUDINAL_INPUTS, "c208b_longitudinal")


def linearize_lateral(model: C208B, trim: TrimResult) -> control.StateSpace:
    """Lateral-directional small-perturbation model at ``trim``: x = [beta rad, p rad/s,
    r rad/s, phi rad], inputs [delta_a rad, delta_r rad] (stability of all axes).

    Made as :func:`linearize` makes the longitudinal one: the flight state and controls
    from ``trim``, the loading and ice the model's as they stand, each column of A and B
    a central difference of JSBSim's derivatives at dt = 0 (one-sided at the end of a
    control's travel). beta-dot is the small-perturbation one at zero sideslip, from the
    body side acceleration; p and r are body rates. The aileron and rudder columns are
    per radian of the deflection the command produced.

    Parameters
    ----------
    model : C208B
        The model, loaded and iced as the linear model should be: normally the one
        :func:`pyicing.flight.trim.trim` just left at ``trim``.
    trim : TrimResult
        The trim point (wings level, no rates, no sideslip).

    Returns
    -------
    control.StateSpace
        ``c208b_lateral``: states and outputs :data:`LATERAL_STATES`, inputs
        :data:`LATERAL_INPUTS` (C the identity, D zero).
    """
    base = _trim_state(model, trim)
    A = _jacobian(model, base, ("beta", "p", "r", "phi"), (1e-3,) * 4, _lateral_derivatives)
    B = _jacobian(
        model,
        base,
        ("aileron", "rudder"),
        (_INPUT_STEP, _INPUT_STEP),
        _lateral_derivatives,
        measured={"aileron": P.AILERON_POS, "rudder": P.RUDDER_POS},
    )
    return _state_space(A, B, LATERAL_STATES, LATERAL_INPUTS, "c208b_lateral")
