#!/usr/bin/env python3
"""Compute every table and derived constant of engine/pt6a-114a.xml.

The powerplant of the Cessna 208B model is a JSBSim <system>: table-driven algebra
with actuator dynamics that are exact at dt = 0 (see docs/powerplant.md).  This
script is the single place where its numbers come from.  Run it to print the XML
fragments (`python tools/propeller_tables.py`), or import it (`compute_tables()`) to
get the arrays; tests/test_powerplant.py checks that the XML holds exactly what this
script prints.

Units are US customary throughout (ft, slug, s, lbf, shp), as in JSBSim.

Contents
--------
1. Public data (FAA TCDS A37CE, 208B with PT6A-114A; the 208B POH; 14 CFR 33.73;
   JSBSim's shipped PT6A files) and engineering estimates, the dynamics included.
2. ISA atmosphere, used only to calibrate the thermodynamic power lapse.
3. Propeller model: actuator-disk momentum theory with an induced-power factor
   and a blade-element profile-drag term, giving CT(J, Cp), the windmill state at
   the smallest Cp; the reverse-thrust factor calibrated to the POH's zero-thrust point.
4. Formatting of the XML <tableData> blocks.

Only numpy is needed.
"""

from __future__ import annotations

import math

import numpy as np

# ---------------------------------------------------------------------------
# 1. Data and assumptions
# ---------------------------------------------------------------------------

# --- Engine: PT6A-114A on the 208B, FAA TCDS A37CE (Model 208B, engine limits)
SHP_FLAT_RATING = 675.0  # shp, takeoff and maximum continuous (TCDS A37CE)
TORQUE_LIMIT_1900_LBFT = 1865.0  # ft-lbf at 1900 rpm propeller speed (TCDS A37CE)
TORQUE_LIMIT_REDUCED_RPM_LBFT = 1970.0  # ft-lbf, climb/cruise at reduced prop speed
#   (TCDS A37CE note).  675 shp at 1800 rpm needs 675*5252.113/1800 = 1969.5 ft-lbf,
#   so 1970 ft-lbf is the torque that keeps the flat rating down to 1800 rpm.  The
#   limit is tabulated 1970 at and below 1800 rpm, 1865 at 1900 rpm, linear between.
PROP_RPM_MIN = 1600.0  # rpm, propeller lever fully aft (brief; usual 208B cruise range)
PROP_RPM_MAX = 1900.0  # rpm, governed maximum (TCDS A37CE)
HP_PER_LBFT_RPM = 2.0 * math.pi / 33000.0  # shp = Q[ft-lbf] * rpm * 2 pi / 33000
RPM_LBFT_PER_HP = 1.0 / HP_PER_LBFT_RPM  # 5252.113 ... (exact definition)

# --- Thermodynamic (ITT-limited) power: engineering estimate.
# P_thermo = P_ref * delta/sqrt(theta) * (1 + 0.2 M^2)^3
#   delta/sqrt(theta): with the gas-generator at a fixed (ITT-limited) turbine
#   temperature, the engine mass flow scales as delta/sqrt(theta); taking the
#   specific work as constant gives power ~ delta/sqrt(theta).  Evaluated with
#   inlet total conditions (isentropic ram, no inlet loss): delta_t/sqrt(theta_t)
#   = delta/sqrt(theta) * (1 + 0.2 M^2)^(3.5 - 0.5).
# P_ref (the sea-level-static ISA thermodynamic power) is not public.  It is fitted,
# with INSTALLED_EFFICIENCY below, to the 208B's published climb, cruise and ceiling
# figures by tools/performance_fit.py (docs/performance.md, "The fit"): 939 shp, which
# gives 577 shp at 15,000 ft ISA, 142 KTAS (about 113 KCAS, the 208B climb schedule),
# inside the 500-600 shp band that 208B climb charts and pilots report there.
THERMO_POWER_REF_HP = 939.0  # fitted, see above

# --- Installed propulsive efficiency: fitted (tools/performance_fit.py).  The thrust
# table below is the isolated propeller's; installed, the slipstream scrubs the blunt
# cowl, the cargo pod, the nose gear and the fuselage, and the cowl blocks the blade
# roots.  The sea-level climb is at the 675 shp flat rating, so only thrust (or drag)
# sets it: the published 925 ft/min needs the governed thrust x 0.913.  It multiplies
# the governed (forward and windmilling) thrust, not the reverse or feathered thrust.
INSTALLED_EFFICIENCY = 0.913  # fitted, see above

# --- Flight idle: engineering estimate.  50 shp at sea-level static ISA (about
# 140 ft-lbf at 1900 rpm, a few percent of the rating), lapsing with altitude like
# the thermodynamic power (idle is a scheduled gas-generator speed).
IDLE_SL_HP = 50.0

# --- Residual jet thrust: engineering estimate.  Equivalent-shaft-power ratings
# of PT6A variants exceed their shaft power by roughly 5 %; with the conventional
# static equivalence of 2.5 lbf of jet thrust per equivalent hp that is about
# 0.12 lbf per shp.  The 208B exhaust stack exits on the right side, canted out
# and aft, so only part acts along the thrust line: take 0.08 lbf/shp
# (54 lbf at 675 shp), scaled with shaft power.  Uncertain by about +-50 %.
JET_THRUST_LBF_PER_SHP = 0.08

# --- Fuel flow: power-specific fuel consumption, published only (no tank drain).
# PT6A-114A SFC at takeoff power is quoted about 0.64 lb/shp/h; part-power SFC
# rise is not modelled.
PSFC_LB_PER_SHP_HR = 0.64

# --- Flight idle while windmilling: engineering estimate.  The idle shaft power
# above is the static one (propeller on its low-pitch stop, below governed speed,
# where a free power turbine gives most torque).  In flight the airstream turns the
# propeller up to governed speed and the power turbine, at idle gas flow, gives less
# and less: JSBSim's shipped PT6A-27 (DHC-6) power table gives 32 hp at idle N1 and
# low propeller speed, 0.1-5 hp near governed speed.  Taken linear in the advance
# ratio: idle shaft power P_idle (1 - J/J_w), none from J_w = 1.0 on (166 KTAS at
# 1900 rpm).  The power lever takes the engine off idle: the deficit fades out
# quadratically over its first 20 % (it is zero from a lever of 0.2 on, so the power
# at every trimmed lever of the paper's cases, 0.36 and above, is unchanged).
WINDMILL_ADVANCE_RATIO = 1.0
WINDMILL_FADE_LEVER = 0.2

# --- Gas generator (Ng) dynamics.  The power lever sets a gas-generator speed, and
# the power follows it.  The state is the gas-generator speed normalised between
# idle (0) and the lever's maximum (1); in steady state the power fraction of the
# idle-to-available range is its square (P - P_idle ~ (Ng - Ng_idle)^2, the usual
# shape of a gas generator's power line), so the state's command is the square
# root of the lever.  Its response: first order with rate limits.
NG_IDLE_PCT = 52.0  # 208B POH (PT6A-114A): BETA range zero thrust "in a static, 52 % idle"; brief: idle ~52 %
NG_CLIMB_PCT = 100.0  # estimate: Ng at the thermodynamic (maximum climb ITT) limit, 1.6 % under the limit
NG_LIMIT_PCT = 101.6  # 208B POH Section 2 and TCDS: maximum gas-generator speed, % (published only)
GG_TAU_S = 1.0  # JSBSim's shipped PT6A files (DHC-6, PC-7): <n1idle_max_delay> 1 s (FGTurboProp N1 lag);
#   a number in the XML's <lag> (JSBSim's schema takes no property there), as 1/tau
GG_RATE_PER_S = 0.30  # estimate: the FCU's acceleration limit, normalised Ng per s (about 15 % Ng/s at
#   altitude), decelerating alike.  Idle to maximum then gives 90 % of the power change in
#   about 3.2 s, 95 % in 3.7 s: inside 14 CFR 33.73(b) (flight idle to 95 % of takeoff power
#   in 5 s), and not instant.

# --- ITT estimate (quasi-steady): linear in the gas generator's share of the
# thermodynamic power, (P - P_idle)/(P_thermo - P_idle), from idle to the limit.
ITT_IDLE_C = 550.0  # estimate: JSBSim's PC-7 PT6A ITT_N1 table, 547 C at its idle N1 (PT6A POHs: idle limit 685 C)
ITT_CLIMB_C = 765.0  # 208B POH Section 2 maximum climb ITT: P_thermo is calibrated to climb data (above)
ITT_LIMIT_C = 805.0  # TCDS A37CE / POH Section 2: maximum (takeoff) ITT; powerplant/itt-exceeded above it
TORQUE_FLAG_MARGIN_LBFT = 0.5  # powerplant/torque-exceeded: torque above the limit by more than this
#   (far above round-off at the limit, far below a torque gauge's resolution)

# --- Propeller governor: estimates.  The governor's reference follows the
# propeller lever with a lag and a rate limit (the PCU resets blade pitch in a
# second or two); a power change makes the propeller over- or underspeed until the
# governor has caught up: Np = reference + K (phi - phi_seen), phi_seen the power
# fraction lagged by the governor's response time (a washout, zero in steady state).
GOV_TAU_S = 0.5  # reference lag, s (a number in the XML's <lag>, as 1/tau)
GOV_RATE_PER_S = 0.5  # reference rate limit, lever travel per s (150 rpm/s)
GOV_WASHOUT_TAU_S = 0.5  # governor response to a power change, s (in the XML's <lag>, as 1/tau)
NP_TRANSIENT_GAIN_RPM = 150.0  # rpm per unit power fraction out of step: about +35 rpm (2 %) on a slam
SETTLE_TOLERANCE = 1e-9  # a state within this of its command (normalised) is at it exactly (docs)

# --- Feathering (fcs/feather-cmd-norm): the blades travel to feather at a constant
# rate; propeller speed and absorbed power fall in proportion.  Estimates.
FEATHER_RATE_PER_S = 0.2  # full travel in 5 s
PROP_RPM_FEATHERED = 200.0  # a feathered propeller turns slowly (a few hundred rpm with the gas generator at
#   idle, near zero shut down); 200 rpm keeps the coefficients finite
FEATHERED_DRAG_COEFFICIENT = 0.006  # drag / (q A_disk): blade planform sigma A with a profile drag
#   coefficient of 0.05 (edge-on twisted blades, shanks, hub): 0.05 x 0.12

# --- BETA range (fcs/beta-cmd-norm, the power lever aft of IDLE; prohibited in
# flight, POH Section 2).  The blade angle follows the lever at a limited rate from
# the flight-idle stop (0) to full reverse (1); the engine stays at idle up to the
# zero-thrust point and is then driven up to the reverse power.  Thrust blends the
# governed propeller's and a reverse thrust from momentum theory,
# T_rev = -k (2 rho A P^2)^(1/3), k = FM_rev^(2/3), with the weight of the blade position.
BETA_RATE_PER_S = 0.5  # estimate: full travel in 2 s (beta valve, blade pitch rate)
BETA_ZERO_THRUST_NORM = 0.5  # lever position of the zero-thrust point (the POH's leaf-spring detent)
REVERSE_POWER_FRACTION = 0.6  # reverse power, fraction of idle-to-available: JSBSim's shipped PT6A files
#   (DHC-6, PC-7) <reversemaxpower> 60 (%)
#   k is calibrated (reverse_thrust_factor) so that the thrust is zero at the zero-thrust point,
#   static, sea-level ISA, idle, 1900 rpm: "near zero thrust in a static, 52 % idle condition"
#   (208B POH Section 4, taxiing).

# --- Propeller: McCauley three-blade constant-speed, 106 in diameter (208B).
PROP_DIAMETER_IN = 106.0
PROP_DIAMETER_FT = PROP_DIAMETER_IN / 12.0
PROP_BLADES = 3
# Loss-model parameters (engineering estimates, see docs/powerplant-derivation.md):
PROP_SOLIDITY = 0.12  # B*c/(pi R): 3 blades, thrust-weighted chord about 6.7 in
INDUCED_POWER_FACTOR = 1.08  # kappa: tip loss, non-uniform inflow, swirl
CD_MIN = 0.009  # blade section minimum profile drag (incl. some tip compressibility)
CD_LIFT = 0.03  # quadratic drag rise with mean blade lift coefficient
#   CD_MIN and CD_LIFT were chosen so that the static figure of merit at maximum
#   sea-level power is about 0.72 and cruise-climb efficiency about 0.85 of the
#   ideal (Froude) efficiency, the usual ranges for propellers of this class.

# --- Table grid (modest size: 19 x 14 points, bilinear lookup in JSBSim)
J_GRID = np.round(np.arange(0.0, 1.8001, 0.1), 10)  # J = V/(n D), static to 1.8
#   J = 1.8 is about 298 KTAS at 1900 rpm, 251 KTAS at 1600 rpm: beyond Vmo.
CP_GRID = np.array([0.0, 0.0025, 0.005, 0.01, 0.02, 0.03, 0.04, 0.06, 0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.21, 0.24])
#   Cp = P/(rho n^3 D^5).  Static flight idle is at about 0.006-0.008; in flight the
#   idle shaft power falls with the advance ratio (windmilling, section 1) down to
#   Cp = 0, where the windmilling propeller takes its profile power from the airstream
#   (columns 0 and 0.0025: the windmill state of the disk, section 3 (d)).  0.24 is
#   above the largest value reachable (about 0.21: 1600 rpm at the altitude where the
#   thermodynamic limit meets the torque limit).  JSBSim clamps outside.

RHO_SL = 0.0023769  # slug/ft^3, ISA sea level
T_SL_R = 518.67  # deg R, ISA sea level
LAPSE_R_PER_FT = 0.00356616  # deg R per ft (6.5 K/km), ISA troposphere
ISA_EXPONENT = 5.255876  # g0/(R L) for the troposphere
R_AIR = 1716.49  # ft lbf/(slug R)
GAMMA_AIR = 1.4
FPS_PER_KT = 1.6878099


# ---------------------------------------------------------------------------
# 2. ISA atmosphere (troposphere) -- used for the P_ref calibration only
# ---------------------------------------------------------------------------


def isa(alt_ft: float) -> dict:
    """ISA troposphere: theta, delta, sigma, density, speed of sound."""
    theta = (T_SL_R - LAPSE_R_PER_FT * alt_ft) / T_SL_R
    delta = theta**ISA_EXPONENT
    temp_r = T_SL_R * theta
    return {
        "theta": theta,
        "delta": delta,
        "sigma": delta / theta,
        "rho": RHO_SL * delta / theta,
        "a_fps": math.sqrt(GAMMA_AIR * R_AIR * temp_r),
    }


def thermo_lapse(delta: float, theta: float, mach: float) -> float:
    """Ratio P_thermo / P_ref (see the comment on P_thermo above)."""
    return delta / math.sqrt(theta) * (1.0 + 0.2 * mach * mach) ** 3


def thermo_power_ref_hp() -> float:
    """Sea-level-static thermodynamic power P_ref (fitted, 0.1 shp)."""
    return THERMO_POWER_REF_HP


# ---------------------------------------------------------------------------
# 3. Propeller model
# ---------------------------------------------------------------------------
#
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
#     near its static value at small J, section 1).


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
    monotonic between it and 0."""
    lo, hi = -math.pi / 9.0 * j * j, 0.0
    for _ in range(200):
        a, b = lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0
        if _power_and_net_thrust(a, j)[0] < _power_and_net_thrust(b, j)[0]:
            hi = b
        else:
            lo = a
    return 0.5 * (lo + hi)


def thrust_coefficient(j: float, cp: float) -> float:
    """Net CT at advance ratio j and power coefficient cp (model above)."""
    lo, hi = 0.0, 1.0  # disk thrust coefficient bracket (CT of 1 is far beyond use)
    if _power_and_net_thrust(lo, j)[0] > cp:  # below the profile power at zero disk thrust
        if j == 0.0:
            return 0.0  # no airstream to windmill in: held at zero (section 3 (d))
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
    """Ideal actuator-disk efficiency for net CT > 0 at J > 0."""
    return 2.0 / (1.0 + math.sqrt(1.0 + 8.0 * ct / (math.pi * j * j)))


# ---------------------------------------------------------------------------
# Public interface
# ---------------------------------------------------------------------------

CT_DECIMALS = 5  # printed rounding of the CT table


def bilinear(table_j: np.ndarray, table_cp: np.ndarray, ct: np.ndarray, j: float, cp: float) -> float:
    """JSBSim's table lookup: bilinear, clamped at the edges."""
    j = min(max(j, table_j[0]), table_j[-1])
    cp = min(max(cp, table_cp[0]), table_cp[-1])
    r = min(max(int(np.searchsorted(table_j, j)), 1), len(table_j) - 1)
    c = min(max(int(np.searchsorted(table_cp, cp)), 1), len(table_cp) - 1)
    fr = (j - table_j[r - 1]) / (table_j[r] - table_j[r - 1])
    fc = (cp - table_cp[c - 1]) / (table_cp[c] - table_cp[c - 1])
    lo = ct[r - 1, c - 1] + fr * (ct[r, c - 1] - ct[r - 1, c - 1])
    hi = ct[r - 1, c] + fr * (ct[r, c] - ct[r - 1, c])
    return lo + fc * (hi - lo)


def reverse_thrust_factor(ct_printed: np.ndarray, p_ref: float, idle_fraction: float) -> float:
    """k = FM_rev^(2/3) such that the blend (1 - b) T_gov + b T_rev is zero at b = 0.5
    (BETA_ZERO_THRUST_NORM) static at sea-level ISA, flight idle, 1900 rpm, with T_gov
    from the table as JSBSim reads it (printed values, bilinear)."""
    n = PROP_RPM_MAX / 60.0
    d = PROP_DIAMETER_FT
    p_ft_lbf_s = idle_fraction * p_ref * 550.0
    cp = p_ft_lbf_s / (RHO_SL * n**3 * d**5)
    t_gov = INSTALLED_EFFICIENCY * bilinear(J_GRID, CP_GRID, ct_printed, 0.0, cp) * RHO_SL * n**2 * d**4
    t_ideal = (2.0 * RHO_SL * math.pi / 4.0 * d * d * p_ft_lbf_s**2) ** (1.0 / 3.0)
    w = BETA_ZERO_THRUST_NORM
    return (1.0 - w) / w * t_gov / t_ideal


def compute_tables() -> dict:
    """All arrays and constants of engine/pt6a-114a.xml (unrounded)."""
    ct = np.array([[thrust_coefficient(j, cp) for cp in CP_GRID] for j in J_GRID])
    p_ref = thermo_power_ref_hp()
    idle_fraction = round(IDLE_SL_HP / p_ref, 6)
    k_rev = reverse_thrust_factor(np.round(ct, CT_DECIMALS), p_ref, idle_fraction)
    return {
        # <lag> break frequencies of the actuators, 1/s (numbers in the XML)
        "lags_per_s": {
            "powerplant/gg/speed-lag-norm": 1.0 / GG_TAU_S,
            "powerplant/governor/setting-lag-norm": 1.0 / GOV_TAU_S,
            "powerplant/governor/power-seen-norm": 1.0 / GOV_WASHOUT_TAU_S,
        },
        "J": J_GRID.copy(),
        "Cp": CP_GRID.copy(),
        "CT": ct,
        "torque_rpm": np.array([PROP_RPM_MIN, 1800.0, PROP_RPM_MAX]),
        "torque_limit_lbft": np.array(
            [TORQUE_LIMIT_REDUCED_RPM_LBFT, TORQUE_LIMIT_REDUCED_RPM_LBFT, TORQUE_LIMIT_1900_LBFT]
        ),
        "params": {
            # property name under powerplant/param/  ->  value
            "shp-flat-rating-hp": SHP_FLAT_RATING,
            "thermo-power-ref-hp": p_ref,
            "idle-power-fraction": idle_fraction,
            "prop-rpm-min": PROP_RPM_MIN,
            "prop-rpm-range": PROP_RPM_MAX - PROP_RPM_MIN,
            "prop-diameter-ft": round(PROP_DIAMETER_FT, 12),
            "installed-efficiency": INSTALLED_EFFICIENCY,
            "jet-thrust-lbf-per-hp": JET_THRUST_LBF_PER_SHP,
            "psfc-lb_hp_hr": PSFC_LB_PER_SHP_HR,
            "prop-disk-area-ft2": round(math.pi / 4.0 * PROP_DIAMETER_FT**2, 9),
            "windmill-advance-ratio": WINDMILL_ADVANCE_RATIO,
            "windmill-fade-lever-norm": WINDMILL_FADE_LEVER,
            "ng-idle-pct": NG_IDLE_PCT,
            "ng-climb-pct": NG_CLIMB_PCT,
            "ng-limit-pct": NG_LIMIT_PCT,
            "gg-rate-per-s": GG_RATE_PER_S,
            "itt-idle-degc": ITT_IDLE_C,
            "itt-climb-degc": ITT_CLIMB_C,
            "itt-limit-degc": ITT_LIMIT_C,
            "torque-flag-margin-lbft": TORQUE_FLAG_MARGIN_LBFT,
            "gov-rate-per-s": GOV_RATE_PER_S,
            "np-transient-gain-rpm": NP_TRANSIENT_GAIN_RPM,
            "settle-tolerance": SETTLE_TOLERANCE,
            "feather-rate-per-s": FEATHER_RATE_PER_S,
            "prop-rpm-feathered": PROP_RPM_FEATHERED,
            "feathered-drag-coefficient": FEATHERED_DRAG_COEFFICIENT,
            "beta-rate-per-s": BETA_RATE_PER_S,
            "beta-zero-thrust-norm": BETA_ZERO_THRUST_NORM,
            "reverse-power-fraction": REVERSE_POWER_FRACTION,
            "reverse-thrust-factor": round(float(k_rev), 6),
        },
    }


def format_torque_table(tables: dict, indent: str = "          ") -> str:
    """<tableData> of the torque limit versus propeller rpm."""
    notes = [
        "TCDS A37CE: 1970 ft-lbf at reduced prop speed",
        "675 shp at 1800 rpm = 1969.5 ft-lbf",
        "TCDS A37CE: 1865 ft-lbf at 1900 rpm",
    ]
    lines = [f"{indent}<tableData>"]
    for rpm, q, note in zip(tables["torque_rpm"], tables["torque_limit_lbft"], notes, strict=True):
        lines.append(f"{indent}  {rpm:6.0f}  {q:6.0f}  <!-- {note} -->")
    lines.append(f"{indent}</tableData>")
    return "\n".join(lines)


def format_ct_table(tables: dict, indent: str = "          ") -> str:
    """<tableData> of CT(J rows, Cp columns), with a comment on every row."""
    nd_1900 = PROP_RPM_MAX / 60.0 * PROP_DIAMETER_FT / FPS_PER_KT  # kt per unit J
    nd_1600 = PROP_RPM_MIN / 60.0 * PROP_DIAMETER_FT / FPS_PER_KT
    width = 9
    lines = [f"{indent}<tableData>"]
    n_max = PROP_RPM_MAX / 60.0
    hp_per_cp = RHO_SL * n_max**3 * PROP_DIAMETER_FT**5 / 550.0  # SL ISA, 1900 rpm
    lines.append(
        f"{indent}  <!-- columns: Cp = P/(rho n^3 D^5); Cp 0.1 = {0.1 * hp_per_cp:.0f} shp at SL ISA, 1900 rpm -->"
    )
    lines.append(f"{indent}      " + "".join(f"{cp:>{width}.4f}" for cp in tables["Cp"]))
    for j, row in zip(tables["J"], tables["CT"], strict=True):
        if j == 0.0:
            note = "J=0: static"
        else:
            note = f"{j * nd_1900:3.0f} KTAS at 1900 rpm, {j * nd_1600:3.0f} at 1600"
        vals = "".join(f"{v:>{width}.{CT_DECIMALS}f}" for v in row)
        lines.append(f"{indent}  {j:4.1f}{vals}  <!-- {note} -->")
    lines.append(f"{indent}</tableData>")
    return "\n".join(lines)


def format_params(tables: dict, indent: str = "  ") -> str:
    """<property> declarations of the constants, as they appear in the XML."""
    return "\n".join(
        f'{indent}<property value="{value!r}">powerplant/param/{name}</property>'
        for name, value in tables["params"].items()
    )


def summary(tables: dict) -> str:
    """Human-readable checks of the model (not part of the XML)."""
    out = []
    p_ref = tables["params"]["thermo-power-ref-hp"]
    for alt in (0.0, 10000.0, 15000.0, 20000.0, 25000.0):
        atm = isa(alt)
        out.append(
            f"ISA {alt:7.0f} ft static: thermodynamic power "
            f"{p_ref * thermo_lapse(atm['delta'], atm['theta'], 0.0):6.1f} shp"
        )
    j0 = 0.0
    ct_s = thrust_coefficient(j0, 0.0915)
    out.append(f"static figure of merit at Cp=0.0915: {ct_s**1.5 / (math.sqrt(math.pi / 2) * 0.0915):.3f}")
    for j, cp in ((0.86, 0.12), (1.2, 0.08), (1.6, 0.06)):
        ct = thrust_coefficient(j, cp)
        eta = ct * j / cp
        out.append(
            f"J={j:.2f} Cp={cp:.3f}: CT={ct:.4f} eta={eta:.3f} eta/eta_Froude={eta / froude_efficiency(ct, j):.3f}"
        )
    return "\n".join(out)


def main() -> None:
    tables = compute_tables()
    print("<!-- powerplant/param constants -->")
    print(format_params(tables))
    print()
    print("<!-- powerplant/torque-limit-lbft: rows = propeller rpm -->")
    print(format_torque_table(tables))
    print()
    print("<!-- powerplant/thrust-coefficient: rows = J, columns = Cp -->")
    print(format_ct_table(tables))
    print()
    print("<!-- checks -->")
    print(summary(tables))


if __name__ == "__main__":
    main()
