"""The propeller's thrust coefficient CT(J, Cp): momentum theory with stated losses.

An actuator disk with an induced-power factor, a blade-element profile-drag term and the
windmill state at the smallest power coefficients (docs/powerplant.md, "Propeller"); its
parameters are in :mod:`pyicing.performance.powerplant_data`, and
:mod:`pyicing.performance.propeller_tables` tabulates it for engine/pt6a-114a.xml.
"""

from __future__ import annotations

import math

from .powerplant_data import CD_LIFT, CD_MIN, INDUCED_POWER_FACTOR, PROP_SOLIDITY

# Coefficients use n [rev/s] and D [ft]:  J = V/(nD), CT = T/(rho n^2 D^4),
# Cp = P/(rho n^3 D^5).  Disk area A = (pi/4) D^2, tip speed Omega R = pi n D,
# tip advance ratio lambda = V/(Omega R) = J/pi.
#
# (a) Actuator disk (Rankine-Froude momentum theory) for the disk thrust T_d:
#       T_d = 2 rho A (V + v) v    ->  v/(nD) = (-J + sqrt(J^2 + 8 CT_d/pi)) / 2
#     Ideal power T_d (V + v); the real induced power is kappa times larger
#     (kappa = INDUCED_POWER_FACTOR).  Columns at or above the profile power at
#     zero disk thrust have T_d >= 0 (propeller state); the net thrust can still
#     be slightly negative at low power and high J (blade drag, see (b)).  The
#     columns below it (Cp 0 and 0.0025) are in the windmill state, (d).
# (b) Blade profile drag from blade-element theory with the section velocity
#     W = sqrt((Omega r)^2 + V^2) (induced velocity neglected in W):
#       torque power  P_0 = rho A (Omega R)^3 (sigma Cd / 2) I_P(lambda),
#                     I_P = int_0^1 x^2 sqrt(x^2 + lambda^2) dx
#       axial drag    D_0 = rho A (Omega R) V (sigma Cd / 2) I_T(lambda),
#                     I_T = int_0^1 sqrt(x^2 + lambda^2) dx
#     with Cd = CD_MIN + CD_LIFT * CL_m^2 and the mean blade lift coefficient
#       CL_m = 6 C_T / (sigma (1 + 3 lambda^2)),  C_T = T_d/(rho A (Omega R)^2)
#     (uniform-CL blade, section dynamic pressure averaged over the span).
#     In propeller coefficients rho A (Omega R)^3 = (pi^4/4) rho n^3 D^5 and
#     rho A (Omega R) V = (pi^2/4) J rho n^2 D^4.
# (c) Power balance  Cp = Cp_induced(CT_d) + Cp_0(CT_d),  net CT = CT_d - CT_0.
#     For each (J, Cp) grid point the balance, monotonic in CT_d >= 0, is solved
#     for CT_d by bisection.  Efficiency eta = CT J / Cp follows; it is below the Froude
#     efficiency of the net thrust because kappa >= 1 and the profile terms >= 0.
# (d) Windmill state, for a shaft power below the profile power at zero disk thrust:
#     the disk takes power from the airstream (T_d < 0, -V/3 <= v < 0, the same
#     momentum relation), recovering only 1/kappa of the ideal power T_d (V + v);
#     the profile power and drag of (b) are unchanged in form.  The most a disk can
#     extract is near v = -V/3 (Betz; windmill_ct_min); between that point and
#     T_d = 0, Cp(T_d) is monotonic and the same bisection solves it.  Below the
#     least power there (small J: the airstream cannot turn the propeller at
#     governed speed) the entry is held at that point's CT, and at J = 0 (no
#     airstream) at CT = 0.  These clamped
#     entries lie where the model's idle power never goes (idle shaft power is
#     near its static value at small J, powerplant_data.py).


def _span_integrals(lam: float) -> tuple[float, float]:
    """Closed forms of I_P and I_T above."""
    s = math.sqrt(1.0 + lam * lam)
    if lam == 0.0:
        return 0.25, 0.5
    ash = math.asinh(1.0 / lam)
    i_p = (2.0 + lam * lam) * s / 8.0 - lam**4 * ash / 8.0
    i_t = 0.5 * (s + lam * lam * ash)
    return i_p, i_t


def _power_and_net_thrust(ct_d: float, j: float) -> tuple[float, float]:
    """Shaft power coefficient needed for disk thrust ct_d at advance ratio j,
    and the resulting net thrust coefficient."""
    sigma = PROP_SOLIDITY
    lam = j / math.pi
    i_p, i_t = _span_integrals(lam)
    v = 0.5 * (-j + math.sqrt(max(0.0, j * j + 8.0 * ct_d / math.pi)))  # induced velocity/(nD)
    if ct_d >= 0.0:  # propeller state: kappa times the ideal power
        cp_induced = INDUCED_POWER_FACTOR * ct_d * (j + v)
    else:  # windmill state: 1/kappa of the ideal extraction
        cp_induced = ct_d * (j + v) / INDUCED_POWER_FACTOR
    ct_rotor = ct_d * 4.0 / math.pi**3  # T_d/(rho A (Omega R)^2)
    cl_mean = 6.0 * ct_rotor / (sigma * (1.0 + 3.0 * lam * lam))
    cd = CD_MIN + CD_LIFT * cl_mean * cl_mean
    cp_profile = math.pi**4 / 4.0 * (sigma * cd / 2.0) * i_p
    ct_profile = math.pi**2 / 4.0 * j * (sigma * cd / 2.0) * i_t
    return cp_induced + cp_profile, ct_d - ct_profile


def windmill_ct_min(j: float) -> float:
    """Disk thrust coefficient of the windmill state at j where the shaft power is least.

    Without profile drag that is the Betz point, v = -V/3, CT_d = -(pi/9) J^2; the blade
    drag, rising with the mean lift coefficient, moves the minimum slightly inside it.
    Cp(CT_d) is unimodal on [Betz, 0]: a ternary search finds the minimum, and Cp is
    monotonic between it and 0.

    Parameters
    ----------
    j : float
        Advance ratio J = V/(nD).

    Returns
    -------
    float
        The disk thrust coefficient CT_d (negative) where the shaft power coefficient is least.
    """
    lo, hi = -math.pi / 9.0 * j * j, 0.0
    for _ in range(200):
        a, b = lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0
        if _power_and_net_thrust(a, j)[0] < _power_and_net_thrust(b, j)[0]:
            hi = b
        else:
            lo = a
    return 0.5 * (lo + hi)


def thrust_coefficient(j: float, cp: float) -> float:
    """Net CT at advance ratio j and power coefficient cp (model above).

    Below the least windmill power the value is held at that point's CT, and at J = 0
    below the profile power at CT = 0 (the module's comment, (d)).

    Parameters
    ----------
    j : float
        Advance ratio J = V/(nD).
    cp : float
        Power coefficient Cp = P/(rho n^3 D^5).

    Returns
    -------
    float
        The net thrust coefficient CT = T/(rho n^2 D^4).

    Raises
    ------
    ValueError
        If ``cp`` needs a disk thrust coefficient outside the bisection's bracket.
    """
    lo, hi = 0.0, 1.0  # disk thrust coefficient bracket (CT of 1 is far beyond use)
    if _power_and_net_thrust(lo, j)[0] > cp:  # below the profile power at zero disk thrust
        if j == 0.0:
            return 0.0  # no airstream to windmill in: held at zero ((d) above)
        lo, hi = windmill_ct_min(j), 0.0
        if _power_and_net_thrust(lo, j)[0] >= cp:
            return _power_and_net_thrust(lo, j)[1]  # below the least windmill power: held there
    f_lo = _power_and_net_thrust(lo, j)[0] - cp
    f_hi = _power_and_net_thrust(hi, j)[0] - cp
    if not (f_lo <= 0.0 <= f_hi):
        raise ValueError(f"Cp={cp} at J={j} is outside the tabulated domain")
    for _ in range(200):  # bisection to machine precision
        mid = 0.5 * (lo + hi)
        if _power_and_net_thrust(mid, j)[0] - cp < 0.0:
            lo = mid
        else:
            hi = mid
    return _power_and_net_thrust(0.5 * (lo + hi), j)[1]


def froude_efficiency(ct: float, j: float) -> float:
    """Ideal actuator-disk efficiency for net CT > 0 at J > 0.

    Parameters
    ----------
    ct : float
        Net thrust coefficient, above 0.
    j : float
        Advance ratio, above 0.

    Returns
    -------
    float
        The Froude efficiency, 2 / (1 + sqrt(1 + 8 CT / (pi J^2))).
    """
    return 2.0 / (1.0 + math.sqrt(1.0 + 8.0 * ct / (math.pi * j * j)))
