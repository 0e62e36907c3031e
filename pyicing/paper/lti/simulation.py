"""Flying the paper's linear models: Eq. (13)-(15)'s discretization and the same pilot
and inputs as the JSBSim runs, stepped at the same rate (see :mod:`pyicing.paper.lti`)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy.linalg import expm
from scipy.signal import lfilter

from ...core.paths import AIRCRAFT_NAME, jsbsim_root
from ...core.units import KTS_TO_FPS
from ...flight.icing import Icing
from ...jsbsim.properties import model_interface
from ..cases import Case
from ..numbers import paper
from .models import CHORD_FT, DRAG_INCREASE, F_ICE, PAPER_TAIL_SHARE, LinearCondition, iced_model


def discretize(a: np.ndarray, b: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Eq. (14)-(15): Phi = e^(A h) and Gamma = (int_0^h e^(A t) dt) B.

    Both come from one matrix exponential of the augmented matrix [[A, B], [0, 0]].

    Parameters
    ----------
    a : numpy.ndarray
        Continuous state matrix, n x n.
    b : numpy.ndarray
        Continuous input matrix, n x m.
    h : float
        Time step, s.

    Returns
    -------
    tuple of numpy.ndarray
        Phi (n x n) and Gamma (n x m).
    """
    n, m = a.shape[0], b.shape[1]
    augmented = np.zeros((n + m, n + m))
    augmented[:n, :n] = a
    augmented[:n, n:] = b
    e = expm(augmented * h)
    return e[:n, :n], e[:n, n:]


def climb_pilot_gains() -> dict[str, float]:
    """The climb pilot's gains as the JSBSim model declares them (one home: the pilot XML).

    Returns
    -------
    dict of str to float
        ``kp`` (deg per kt), ``ki`` (deg per kt s), ``kd`` (deg per kt/s) and
        ``authority_deg`` (deg), read from the model's declared inputs.
    """
    declared = model_interface(jsbsim_root() / "aircraft" / AIRCRAFT_NAME / f"{AIRCRAFT_NAME}.xml").declared_inputs
    return {
        "kp": declared["pilot/climb/kp-deg_per_kt"],
        "ki": declared["pilot/climb/ki-deg_per_kt_sec"],
        "kd": declared["pilot/climb/kd-deg_per_kt_per_sec"],
        "authority_deg": declared["pilot/climb/authority-deg"],
    }


def simulate(
    cond: LinearCondition,
    case: Case,
    icing: Icing | None = None,
    dt_s: float = 1.0 / 120.0,
    output_every: int = 12,
    kp: float | None = None,
    ki: float | None = None,
    kd: float | None = None,
    authority_deg: float | None = None,
    tail_share: float = PAPER_TAIL_SHARE,
    trim_forces: bool = True,
    drag_force: bool = False,
    end_time_sec: float | None = None,
) -> pd.DataFrame:
    """March the discretized model (Eq. 13) through ``case``'s pilot inputs.

    The climb pilot (a PID on the calibrated-airspeed deviation, its integral frozen while
    the command is at its authority) flies from ``case.climb_pilot_start_sec`` when the case
    has one. The altitude is the condition's altitude (Table 3's or FC1's) plus the
    integrated rate of climb.

    Parameters
    ----------
    cond : LinearCondition
        The clean linear model and its trim.
    case : Case
        The case flown: its pilot inputs, climb pilot and duration.
    icing : Icing or None
        The icing applied; None for the case's own.
    dt_s : float
        Time step of the discretization, s.
    output_every : int
        Keep one step in this many in the output.
    kp, ki, kd : float or None
        The climb pilot's gains (deg per kt, deg per kt s, deg per kt/s); None for those of
        the JSBSim pilot (systems/c208b-pilot.xml, :func:`climb_pilot_gains`).
    authority_deg : float or None
        The climb pilot's elevator authority, deg; None for the JSBSim pilot's.
    tail_share : float
        Share of the tail in the effective severity (see ``iced_model``).
    trim_forces : bool
        False applies Eq. (16)-(17) to the derivatives only, as the paper states them: the
        iced airplane then feels no change until it is perturbed.
    drag_force : bool
        True adds the drag increase as a constant force (see ``iced_model``).
    end_time_sec : float or None
        Stop at this time, s, if before the case's end; None to fly the whole case.

    Returns
    -------
    pandas.DataFrame
        One row per kept step: ``time_sec``, ``altitude_ft``, ``true_airspeed_kts``,
        ``calibrated_airspeed_kts``, ``alpha_deg``, ``q_rad_sec``, ``theta_deg``,
        ``gamma_deg``, ``rate_of_climb_fps``, ``pilot_elevator_deg``,
        ``pilot_power_lever_norm``, and ``CL``, ``CD`` when the condition has its
        nondimensional derivatives.

    Raises
    ------
    ValueError
        If the case moves the power lever and the model has no power-lever input (FC1).
    """
    gains = climb_pilot_gains()
    kp = gains["kp"] if kp is None else kp
    ki = gains["ki"] if ki is None else ki
    kd = gains["kd"] if kd is None else kd
    authority_deg = gains["authority_deg"] if authority_deg is None else authority_deg
    icing = icing if icing is not None else case.icing
    if icing.is_clean:
        a, b, bias, eta, d_lift = cond.a, cond.b, np.zeros(4), 0.0, 0.0
    else:
        a, b, bias, eta, d_lift = iced_model(cond, icing, tail_share, drag_force)
        if not trim_forces:
            bias, d_lift = np.zeros(4), 0.0
    phi, gamma_d = discretize(a, np.column_stack([b, bias]), dt_s)
    x = np.zeros(4)
    integral = 0.0
    previous_error = 0.0
    pilot_started = False
    h = 0.0
    u1 = cond.true_airspeed_fps
    nd = cond.nondimensional
    rows = []
    duration = case.duration_sec if end_time_sec is None else min(case.duration_sec, end_time_sec)
    steps = round(duration / dt_s)
    inp = case.pilot_input
    if inp.power_amplitude_norm != 0.0 and b.shape[1] < 2:
        raise ValueError(
            f"{cond.name} has no power-lever input (the Appendix's throttle column has no stated unit); "
            "power-lever inputs are flown at Table 3"
        )
    shape = inp.unit_shape(np.arange(steps + 1) * dt_s)
    for k in range(steps + 1):
        t = k * dt_s
        pilot = inp.amplitude_deg * shape[k]
        power = inp.power_amplitude_norm * shape[k]
        if case.climb_pilot and t >= case.climb_pilot_start_sec - 1e-9:
            error_kts = x[0] / KTS_TO_FPS * math.sqrt(cond.sigma)  # calibrated-airspeed deviation
            if not pilot_started:  # the speed trend starts from the first sample, no jump
                previous_error, pilot_started = error_kts, True
            pid = kp * error_kts + ki * integral + kd * (error_kts - previous_error) / dt_s
            previous_error = error_kts
            if abs(pid) < authority_deg:
                integral += error_kts * dt_s
            pilot += max(-authority_deg, min(authority_deg, -pid))
        de = math.radians(pilot)
        gamma = cond.gamma1_rad + x[3] - x[1]
        roc = (u1 + x[0]) * math.sin(gamma)
        if k % output_every == 0:
            row = {
                "time_sec": t,
                "altitude_ft": h,
                "true_airspeed_kts": (u1 + x[0]) / KTS_TO_FPS,
                "calibrated_airspeed_kts": (u1 + x[0]) * math.sqrt(cond.sigma) / KTS_TO_FPS,
                "alpha_deg": math.degrees(cond.alpha1_rad + x[1]),
                "q_rad_sec": x[2],
                "theta_deg": math.degrees(cond.alpha1_rad + cond.gamma1_rad + x[3]),
                "gamma_deg": math.degrees(gamma),
                "rate_of_climb_fps": roc,
                "pilot_elevator_deg": pilot,
                "pilot_power_lever_norm": power,
            }
            if nd:
                qhat = x[2] * CHORD_FT / (2 * u1)
                row["CL"] = (
                    cond.CL1
                    + d_lift
                    + nd["CLalpha"] * (1 + eta * F_ICE["CZalpha"]) * x[1]
                    + nd["CLq"] * (1 + eta * F_ICE["CZq"]) * qhat
                    + nd["CLde"] * (1 + eta * F_ICE["CZde"]) * de
                )
                row["CD"] = cond.CD1 * (1 + DRAG_INCREASE * eta) + nd["CDalpha"] * x[1] + nd["CDde"] * de
            rows.append(row)
        x = phi @ x + gamma_d @ (np.array([de, power, 1.0]) if b.shape[1] == 2 else np.array([de, 1.0]))
        h += roc * dt_s
    out = pd.DataFrame(rows)
    out["altitude_ft"] += (paper().table3 if cond.name == "table3" else paper().fc1).altitude_ft
    return out


def simulate_open_loop(a: np.ndarray, b: np.ndarray, inputs: np.ndarray, dt_s: float) -> np.ndarray:
    """States of x_(k+1) = Phi x_k + Gamma u_k from x_0 = 0 for a known input history
    (``inputs``: steps x m); returns (steps + 1) x n.

    Parameters
    ----------
    a : numpy.ndarray
        Continuous state matrix, n x n.
    b : numpy.ndarray
        Continuous input matrix, n x m.
    inputs : numpy.ndarray
        The input history, steps x m (row k is u_k).
    dt_s : float
        Time step, s.

    Returns
    -------
    numpy.ndarray
        The states x_0 ... x_steps, (steps + 1) x n.

    Notes
    -----
    In modal coordinates, Phi = V diag(lambda) V^-1: each mode is the first-order
    recursion z_(k+1) = lambda z_k + (V^-1 Gamma u)_k, run by scipy's lfilter in compiled
    code (complex for an oscillatory mode; of a conjugate pair only one is run, the pair
    adds 2 Re(v z)). A mode's recursion stops once lambda^j, counted from the last
    nonzero input, is below 1e-200: what is left is zero to double precision, and
    stopping keeps the arithmetic out of the slow subnormal range."""
    phi, gamma = discretize(a, b, dt_s)
    eigenvalues, vectors = np.linalg.eig(phi)
    u = np.asarray(inputs, dtype=float)
    steps, n_states = u.shape[0], a.shape[0]
    nonzero = np.flatnonzero(np.any(u != 0.0, axis=1))
    support = int(nonzero[-1]) + 1 if nonzero.size else 0  # x_support: the last forced state
    if support == 0:
        return np.zeros((steps + 1, n_states))
    modal_input = np.linalg.solve(vectors, gamma)  # modes x m, complex
    forcing = np.zeros((len(eigenvalues), steps + 1), dtype=complex)
    forcing[:, :support] = modal_input @ u[:support].T
    series = np.zeros((n_states, steps + 1))  # real modal coordinates: Re z, Im z of a pair
    weights = np.zeros((n_states, n_states))  # x = weights @ series
    row = 0
    for i, paired in _mode_pairs(eigenvalues):
        lam = eigenvalues[i]
        log_r = math.log(abs(lam))
        horizon = steps + 1 if log_r >= 0 else min(steps + 1, support + 1 + math.ceil(math.log(1e-200) / log_r))
        if paired is None:  # real mode
            series[row, :horizon] = lfilter([0.0, 1.0], [1.0, -lam.real], forcing[i, :horizon].real)
            weights[:, row] = vectors[:, i].real
            row += 1
            continue
        z = lfilter([0.0, 1.0], [1.0, -lam], forcing[i, :horizon])
        series[row, :horizon], series[row + 1, :horizon] = z.real, z.imag
        weights[:, row], weights[:, row + 1] = 2.0 * vectors[:, i].real, -2.0 * vectors[:, i].imag
        row += 2
    # einsum, not BLAS: a threaded BLAS product this size leaves OpenBLAS's threads
    # spinning, which slows the next small matrix operations several times over.
    return np.einsum("ij,jk->ki", weights, series)


def _mode_pairs(eigenvalues: np.ndarray) -> list[tuple[int, int | None]]:
    """Each real eigenvalue alone, each complex one with its conjugate: (index, partner)."""
    done = np.zeros(len(eigenvalues), dtype=bool)
    out = []
    for i, lam in enumerate(eigenvalues):
        if done[i]:
            continue
        done[i] = True
        if abs(lam.imag) < 1e-14:
            out.append((i, None))
            continue
        j = int(np.argmin(np.abs(eigenvalues - lam.conjugate()) + done * 1e9))
        done[j] = True
        out.append((i, j))
    return out
