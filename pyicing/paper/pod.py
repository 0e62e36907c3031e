"""The cargo pod's zero-lift drag: a component buildup (docs/performance.md, "The cargo pod").

The Super Cargomaster carries an underbelly cargo pod that the paper's Appendix models do
not separate. Its drag is estimated the way a conceptual design would (Raymer, *Aircraft
Design: A Conceptual Approach*, ch. 12, component buildup with DATCOM's turbulent flat-plate
skin friction): skin friction on its wetted area times a form factor and an interference
factor, less the fuselage belly it covers, plus its blunt aft end, plus the usual allowance
for leakage and protuberances. ``aircraft/c208b/c208b.xml``'s ``aero/coefficient/CD0_pod_wf``
is :func:`pod_drag`'s ``delta_cd0`` (``pyicing derive`` prints it, ``tests/test_derivation.py``
holds the XML to it). Nothing here runs at simulation time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..core.units import KTS_TO_FPS, LAPSE_R_PER_FT, T_SL_R, isa_troposphere
from .numbers import paper

# The pod's shape (estimates; Cessna publishes only its volume): it runs under the cabin,
# 18 ft long, 3.8 ft wide and 2.0 ft deep on average; a box 0.8 full for its tapered ends
# holds about the 208 pod's published 111.5 cu ft (0.8 x 18 x 3.8 x 2.0 = 109).
POD_LENGTH_FT = 18.0
POD_WIDTH_FT = 3.8
POD_DEPTH_FT = 2.0
POD_TAPER_FRACTION = 0.85  # of the box's bottom and sides that is wetted (tapered ends)
POD_INTERFERENCE = 1.5  # Raymer: a store mounted directly on the fuselage
POD_BASE_AREA_FT2 = 0.5  # estimate: the blunt aft end
LEAKAGE_ALLOWANCE = 0.10  # Raymer's usual allowance for leakage and protuberances (doors, latches, drains)
# The fuselage whose belly the pod covers: 41.6 ft long (Cessna 208B, 41 ft 7 in, as derivation.Geometry), equivalent
# diameter 5.5 ft (estimate, the 64 x 54 in cabin plus its structure).
FUSELAGE_LENGTH_FT = 41.6
FUSELAGE_DIAMETER_FT = 5.5
# The condition: maximum cruise at 10,000 ft, 175 KTAS (the published figure the pod matters to).
CONDITION_ALTITUDE_FT = 10000.0
CONDITION_KTAS = 175.0

_SUTHERLAND_C_R = 198.72  # Sutherland's constant for air, deg R
_MU_REF_SLUG_FT_S = 3.737e-7  # viscosity of air at 518.67 R (sea-level ISA)


@dataclass(frozen=True)
class PodDrag:
    """The buildup's terms (drag areas D/q in ft²) and its zero-lift drag coefficient on the
    wing area.

    Parameters
    ----------
    reynolds : float
        Reynolds number on the pod's length.
    mach : float
        Mach number.
    skin_friction : float
        The pod's turbulent flat-plate skin friction coefficient.
    form_factor : float
        The pod's form factor (of its fineness, on the equal-area diameter).
    wetted_area_ft2 : float
        The pod's wetted area (bottom and sides), ft².
    pod_ft2 : float
        The pod's friction drag area (with its form and interference factors), ft².
    covered_belly_ft2 : float
        Friction drag area of the fuselage belly the pod covers (subtracted), ft².
    base_ft2 : float
        Drag area of the pod's blunt aft end, ft².
    total_ft2 : float
        Pod less belly plus base, with the leakage allowance, ft².
    delta_cd0 : float
        ``total_ft2`` on the wing area: the zero-lift drag coefficient the pod adds.
    """

    reynolds: float
    mach: float
    skin_friction: float
    form_factor: float
    wetted_area_ft2: float
    pod_ft2: float
    covered_belly_ft2: float
    base_ft2: float
    total_ft2: float
    delta_cd0: float


def skin_friction(reynolds: float, mach: float) -> float:
    """Turbulent flat-plate skin friction (Raymer Eq. 12.27).

    Parameters
    ----------
    reynolds : float
        Reynolds number on the component's length.
    mach : float
        Mach number.

    Returns
    -------
    float
        The skin friction coefficient on the wetted area.
    """
    return 0.455 / (math.log10(reynolds) ** 2.58 * (1.0 + 0.144 * mach * mach) ** 0.65)


def body_form_factor(length_ft: float, diameter_ft: float) -> float:
    """Form factor of a fuselage-like body of that fineness (Raymer Eq. 12.31).

    Parameters
    ----------
    length_ft : float
        The body's length, ft.
    diameter_ft : float
        Its (equivalent) diameter, ft.

    Returns
    -------
    float
        The form factor, 1 + 60/f^3 + f/400 of the fineness f = length / diameter.
    """
    f = length_ft / diameter_ft
    return 1.0 + 60.0 / f**3 + f / 400.0


def base_drag_coefficient(mach: float) -> float:
    """Subsonic base drag coefficient on the base area (Raymer Eq. 12.39).

    Parameters
    ----------
    mach : float
        Mach number.

    Returns
    -------
    float
        The base drag coefficient.
    """
    return 0.139 + 0.419 * (mach - 0.161) ** 2


def pod_drag(altitude_ft: float = CONDITION_ALTITUDE_FT, ktas: float = CONDITION_KTAS) -> PodDrag:
    """The pod's drag buildup at an ISA altitude and true airspeed.

    Parameters
    ----------
    altitude_ft : float
        ISA altitude, ft (by default the maximum-cruise condition's).
    ktas : float
        True airspeed, kn (by default the maximum-cruise condition's).

    Returns
    -------
    PodDrag
        The buildup's terms and the zero-lift drag coefficient on the wing area.
    """
    rho, speed_of_sound = isa_troposphere(altitude_ft)
    temperature_r = T_SL_R - LAPSE_R_PER_FT * altitude_ft
    mu = (
        _MU_REF_SLUG_FT_S
        * (temperature_r / 518.67) ** 1.5
        * (518.67 + _SUTHERLAND_C_R)
        / (temperature_r + _SUTHERLAND_C_R)
    )
    v = ktas * KTS_TO_FPS
    mach = v / speed_of_sound
    re_pod = rho * v * POD_LENGTH_FT / mu
    cf = skin_friction(re_pod, mach)
    diameter = math.sqrt(4.0 * POD_WIDTH_FT * POD_DEPTH_FT / math.pi)  # of the equal-area circle
    ff = body_form_factor(POD_LENGTH_FT, diameter)
    wetted = (POD_WIDTH_FT + 2.0 * POD_DEPTH_FT) * POD_LENGTH_FT * POD_TAPER_FRACTION
    pod = cf * ff * POD_INTERFERENCE * wetted
    covered = POD_WIDTH_FT * POD_LENGTH_FT * POD_TAPER_FRACTION
    cf_fuselage = skin_friction(rho * v * FUSELAGE_LENGTH_FT / mu, mach)
    belly = cf_fuselage * body_form_factor(FUSELAGE_LENGTH_FT, FUSELAGE_DIAMETER_FT) * covered
    base = POD_BASE_AREA_FT2 * base_drag_coefficient(mach)
    total = (pod - belly + base) * (1.0 + LEAKAGE_ALLOWANCE)
    return PodDrag(
        reynolds=re_pod,
        mach=mach,
        skin_friction=cf,
        form_factor=ff,
        wetted_area_ft2=wetted,
        pod_ft2=pod,
        covered_belly_ft2=belly,
        base_ft2=base,
        total_ft2=total,
        delta_cd0=total / paper().buildup.wing_area_ft2,  # paper, Eq. (18)
    )
