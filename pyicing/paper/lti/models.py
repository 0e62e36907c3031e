"""The paper's linear models: the Appendix's at FC1, the paper's procedure at Table 3,
and Eq. (16)-(17)'s iced derivatives (see :mod:`pyicing.paper.lti`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from ...core.units import G_FTPS2, KTS_TO_FPS, RHO_SL_SLUG_FT3, isa_troposphere
from ...flight.icing import Icing
from ...flight.trim import trim
from ...jsbsim import properties as P
from ...jsbsim.model import C208B
from .. import conditions
from ..derivation import AdoptedModel, Geometry, adopt
from ..numbers import paper

PAPER_TAIL_SHARE = 0.20  # Eq. (18)-(21): the 20 % proportion the paper selects
# Table 1 and the +15 % drag, from the paper data (the one home of the paper's numbers).
F_ICE = MappingProxyType(paper().table1.derivatives())
DRAG_INCREASE = paper().table1.CD
WING_AREA_FT2 = Geometry().wing_area_ft2
CHORD_FT = Geometry().chord_ft


@dataclass(frozen=True)
class LinearCondition:
    """A trim point and its continuous stability-axis model, x = [u, alpha, q, theta].

    Parameters
    ----------
    name : str
        Name of the condition ("table3" or "FC1").
    true_airspeed_fps : float
        True airspeed at the trim, ft/s.
    qbar_psf : float
        Dynamic pressure at the trim, lbf/ft^2.
    mass_slug : float
        Mass, slug.
    iyy_slugft2 : float
        Pitch inertia, slug ft^2 (NaN where not known: FC1 as published).
    alpha1_rad : float
        Trim angle of attack, rad.
    gamma1_rad : float
        Trim flight path angle, rad.
    elevator1_rad : float
        Trim elevator, rad.
    CL1 : float
        Trim lift coefficient.
    CD1 : float
        Trim drag coefficient (NaN where not known).
    sigma : float
        Density ratio, for calibrated airspeed.
    a : numpy.ndarray
        The continuous state matrix (4 x 4, alpha-dot decoupled).
    b : numpy.ndarray
        The continuous input matrix: the elevator's column (per rad), and at Table 3 the
        power lever's (per unit lever).
    derivatives : dict of str to float
        Dimensional derivatives (per rad, ft, s) before the alpha-dot decoupling, for
        icing (empty for FC1).
    nondimensional : dict of str to float
        The nondimensional coefficients they were computed from (empty for FC1).
    """

    name: str
    true_airspeed_fps: float
    qbar_psf: float
    mass_slug: float
    iyy_slugft2: float
    alpha1_rad: float
    gamma1_rad: float
    elevator1_rad: float
    CL1: float
    CD1: float
    sigma: float  # density ratio, for calibrated airspeed
    a: np.ndarray
    b: np.ndarray
    # Dimensional derivatives (per rad, ft, s) before the alpha-dot decoupling, for icing.
    derivatives: dict[str, float]
    nondimensional: dict[str, float]


def _dimensional(nd: dict[str, float], u: float, qbar: float, m: float, iyy: float, c: float) -> dict[str, float]:
    qs = qbar * WING_AREA_FT2
    return {
        "Z_alpha": -(nd["CLalpha"] + nd["CD1"]) * qs / m,
        "Z_q": -nd["CLq"] * qs * c / (2 * m * u),
        "Z_adot": -nd["CLadot"] * qs * c / (2 * m * u),
        "Z_de": -nd["CLde"] * qs / m,
        "Z_u": -2 * nd["CL1"] * qs / (m * u),
        "M_alpha": nd["Cmalpha"] * qs * c / iyy,
        "M_q": nd["Cmq"] * qs * c * c / (2 * u * iyy),
        "M_adot": nd["Cmadot"] * qs * c * c / (2 * u * iyy),
        "M_de": nd["Cmde"] * qs * c / iyy,
        "M_u": 0.0,
        "X_u": -(2 + nd["thrust_speed_exponent"]) * nd["CD1"] * qs / (m * u),
        "X_alpha": -(nd["CDalpha"] - nd["CL1"]) * qs / m,
        "X_de": -nd["CDde"] * qs / m,
    }


def _assemble(d: dict[str, float], u: float, gamma: float) -> tuple[np.ndarray, np.ndarray]:
    """Eq. (3)-(7): the decoupled (primed) A and B from dimensional derivatives."""
    g = G_FTPS2
    e = np.array([[1, 0, 0, 0], [0, 1 - d["Z_adot"] / u, 0, 0], [0, -d["M_adot"], 1, 0], [0, 0, 0, 1]], dtype=float)
    a = np.array(
        [
            [d["X_u"], d["X_alpha"], 0.0, -g * math.cos(gamma)],
            [d["Z_u"] / u, d["Z_alpha"] / u, 1 + d["Z_q"] / u, -g * math.sin(gamma) / u],
            [d["M_u"], d["M_alpha"], d["M_q"], 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    b = np.array([[d["X_de"]], [d["Z_de"] / u], [d["M_de"]], [0.0]])
    if "X_T" in d:  # the power lever, a second input
        b = np.column_stack([b, [d["X_T"], d["Z_T"] / u, d["M_T"], 0.0]])
    e_inv = np.linalg.inv(e)
    return e_inv @ a, e_inv @ b


def thrust_per_lever_lbs(condition: str = "table3") -> float:
    """dT/d(power lever) of the JSBSim model's powerplant at the trim of ``condition``.

    A central difference of +/- 0.01 of lever read from JSBSim. The paper's thrust model
    is a table lookup it does not publish; this is the same derivative of ours.

    Parameters
    ----------
    condition : str
        Name of a condition of :mod:`pyicing.paper.conditions`, trimmed on the model.

    Returns
    -------
    float
        Thrust per unit of power lever, lbf.
    """
    model = C208B()
    point = trim(model, conditions.condition(condition))
    thrust = []
    for lever in (point.throttle_norm + 0.01, point.throttle_norm - 0.01):
        model.set(P.THROTTLE_CMD, lever)
        model.evaluate()
        thrust.append(model.get(P.THRUST))
    return (thrust[0] - thrust[1]) / 0.02


def table3_condition(
    adopted: AdoptedModel | None = None, iyy_slugft2: float = 14694.5, thrust_per_lever: float | None = None
) -> LinearCondition:
    """Table 3 (15,000 ft, 113 KCAS, 8704 lb, 0.340 cbar, alpha 4.66 deg, theta 5.48 deg)
    with the paper's procedure. ``iyy_slugft2`` is the model's pitch inertia at that
    loading (c208b.xml's mass model; the paper does not state it). The second input is
    the power lever: ``thrust_per_lever`` lb per unit lever (by default measured on the
    model, :func:`thrust_per_lever_lbs`), along the body axis through the CG (the
    model's thrust line), so X_T = dT cos(alpha)/m, Z_T = -dT sin(alpha)/m, M_T = 0.

    Parameters
    ----------
    adopted : AdoptedModel or None
        The adopted derivatives; None for :func:`pyicing.paper.derivation.adopt`'s.
    iyy_slugft2 : float
        The model's pitch inertia at Table 3's loading, slug ft^2.
    thrust_per_lever : float or None
        Thrust per unit of power lever, lbf; None to measure it on the model
        (:func:`thrust_per_lever_lbs`).

    Returns
    -------
    LinearCondition
        Table 3's trim and its model, inputs elevator and power lever.
    """
    m_model = adopted or adopt()
    ref = paper().table3
    rho, _ = isa_troposphere(ref.altitude_ft)
    sigma = rho / RHO_SL_SLUG_FT3
    u = ref.airspeed_kts * KTS_TO_FPS / math.sqrt(sigma)  # calibrated ~ equivalent at 113 kn
    qbar = 0.5 * rho * u * u
    mass = ref.weight_lbs / G_FTPS2
    alpha1 = math.radians(ref.alpha_deg)
    gamma1 = math.radians(ref.theta_deg - ref.alpha_deg)
    cl1 = ref.weight_lbs * math.cos(gamma1) / (qbar * WING_AREA_FT2)
    geo = m_model.geometry
    lc = geo.tail_arm_chords
    cl_alpha = m_model.CLalpha_wf + m_model.CLalpha_h
    i_w = math.radians(geo.wing_incidence_deg)
    dh = ref.cg_fraction_mac - geo.aero_reference_fraction
    cd1 = m_model.CD0 + m_model.induced_drag_factor * cl1**2
    nd = {
        "CL1": cl1,
        "CD1": cd1,
        "CLalpha": cl_alpha,
        "CLq": m_model.CLq_wf + m_model.CLq_h,
        "CLadot": m_model.CLadot_h,
        "CLde": m_model.CLde_h,
        "Cmalpha": m_model.Cmalpha_wf - lc * m_model.CLalpha_h + cl_alpha * dh,
        "Cmq": -lc * m_model.CLq_h,
        "Cmadot": -lc * m_model.CLadot_h,
        "Cmde": -lc * m_model.CLde_h,
        "CDalpha": 2 * m_model.induced_drag_factor * cl1 * m_model.CLalpha_wf,
        "CDde": m_model.CDde_h,
        "thrust_speed_exponent": 0.67,  # derivation.MEASURED_THRUST_SPEED_EXPONENT at 15,000 ft
        # Lift and moment (about the CG) at zero body alpha that the surfaces' lift-curve
        # slopes act on, as in the JSBSim model: the wing's CLalpha_WF i_W (Eq. 19) and
        # the tail's incidence lift. Ice scales them with CZalpha's and Cmalpha's factors.
        "CL_slope_offset": m_model.CLalpha_wf * i_w + m_model.CL0_h,
        "Cm_slope_offset": m_model.CLalpha_wf * i_w * dh + m_model.CL0_h * (dh - lc),
    }
    d = _dimensional(nd, u, qbar, mass, iyy_slugft2, geo.chord_ft)
    d_thrust = thrust_per_lever if thrust_per_lever is not None else thrust_per_lever_lbs()
    d.update(X_T=d_thrust * math.cos(alpha1) / mass, Z_T=-d_thrust * math.sin(alpha1) / mass, M_T=0.0)
    a, b = _assemble(d, u, gamma1)
    # Trim elevator: the moment balance of the clean model at alpha1 (Cm0 terms of the buildup).
    cm0 = geo.cm0_wf - lc * m_model.CL0_h + (m_model.CL0_wf + m_model.CL0_h) * dh
    de1 = -(cm0 + nd["Cmalpha"] * alpha1) / nd["Cmde"]
    return LinearCondition("table3", u, qbar, mass, iyy_slugft2, alpha1, gamma1, de1, cl1, cd1, sigma, a, b, d, nd)


def fc1_condition() -> LinearCondition:
    """The Appendix model at FC1 as published (for the verification singlet).

    Returns
    -------
    LinearCondition
        FC1's trim and the Appendix matrices (the elevator column of B only); its pitch
        inertia and drag are NaN, its path angle and trim elevator zero, and it has no
        derivatives (it cannot be iced by :func:`iced_model`).
    """
    ref = paper().fc1
    rho, _ = isa_troposphere(ref.altitude_ft)
    u = ref.airspeed_true_kts * KTS_TO_FPS
    qbar = 0.5 * rho * u * u
    cl1 = ref.weight_lbs / (qbar * WING_AREA_FT2)
    a, b = ref.a_matrix(), ref.b_matrix()[:, :1]
    return LinearCondition(
        "FC1",
        u,
        qbar,
        ref.weight_lbs / G_FTPS2,
        float("nan"),
        math.radians(ref.alpha_deg),
        0.0,
        0.0,
        cl1,
        float("nan"),
        rho / RHO_SL_SLUG_FT3,
        a,
        b,
        {},
        {},
    )


def _effective_severity(icing: Icing, tail_share: float) -> float:
    return (1.0 - tail_share) * icing.wing + tail_share * icing.tail


def iced_model(cond: LinearCondition, icing: Icing, tail_share: float = PAPER_TAIL_SHARE, drag_force: bool = False):
    """Eq. (16)-(17) on the dimensional derivatives, and the constant lift and moment
    changes at the trim point. Returns (A, B, bias, eta, lift change) with bias added to
    x-dot.

    Parameters
    ----------
    cond : LinearCondition
        The clean condition, with its dimensional and nondimensional derivatives.
    icing : Icing
        The wing and tail severities.
    tail_share : float
        Share of the tail in the effective severity eta = (1 - share) wing + share tail.
    drag_force : bool
        Whether the drag increase also enters as a constant force (see below).

    Returns
    -------
    tuple
        ``(A, B, bias, eta, lift change)``: the iced state and input matrices, the
        constant term added to x-dot (in the state's units per s), the effective severity,
        and the change of the lift coefficient at the trim point.

    Notes
    -----
    The +15 % drag enters X_u, X_de and the CD output. ``drag_force=True`` also applies
    it as a constant force, as an energy-consistent model must; by default it is not, as
    in a perturbation model built the paper's way, which "does not see a constant drag
    increment in its dynamics" (docs/results.md, "Not matched, and why"). That default is
    what reproduces the paper's rate-of-climb losses (case 1 -50, case 2 -30 ft/min)."""
    eta = _effective_severity(icing, tail_share)
    d = dict(cond.derivatives)
    scale = {
        "Z_alpha": F_ICE["CZalpha"],
        "Z_q": F_ICE["CZq"],
        "Z_adot": F_ICE["CZq"],
        "Z_de": F_ICE["CZde"],
        "M_alpha": F_ICE["Cmalpha"],
        "M_q": F_ICE["Cmq"],
        "M_adot": F_ICE["Cmq"],
        "M_de": F_ICE["Cmde"],
    }
    for key, f in scale.items():
        d[key] *= 1.0 + eta * f
    d["X_u"] *= 1.0 + DRAG_INCREASE * eta
    d["X_de"] *= 1.0 + DRAG_INCREASE * eta
    a, b = _assemble(d, cond.true_airspeed_fps, cond.gamma1_rad)
    nd, u = cond.nondimensional, cond.true_airspeed_fps
    qs = cond.qbar_psf * WING_AREA_FT2
    # Changes of the total forces at the clean trim: lift of the iced lift-curve slope
    # at alpha1 and of the iced elevator at de1, the moment likewise, and the drag.
    d_lift = eta * (
        F_ICE["CZalpha"] * (nd["CLalpha"] * cond.alpha1_rad + nd["CL_slope_offset"])
        + F_ICE["CZde"] * nd["CLde"] * cond.elevator1_rad
    )
    d_moment = eta * (
        F_ICE["Cmalpha"] * (nd["Cmalpha"] * cond.alpha1_rad + nd["Cm_slope_offset"])
        + F_ICE["Cmde"] * nd["Cmde"] * cond.elevator1_rad
    )
    d_drag = eta * DRAG_INCREASE * nd["CD1"] if drag_force else 0.0
    # Less lift (d_lift < 0) accelerates the airplane down: alpha-dot = -dL / (m U).
    bias_raw = np.array(
        [
            -d_drag * qs / cond.mass_slug,
            -d_lift * qs / (cond.mass_slug * u),
            d_moment * qs * CHORD_FT / cond.iyy_slugft2,
            0.0,
        ]
    )
    e = np.array([[1, 0, 0, 0], [0, 1 - d["Z_adot"] / u, 0, 0], [0, -d["M_adot"], 1, 0], [0, 0, 0, 1]], dtype=float)
    return a, b, np.linalg.solve(e, bias_raw), eta, d_lift
