"""The airplane's outer dimensions for FlightGear, read from the JSBSim XML.

The numbers the model owns are read from it, never retyped: the wing area, span and
reference chord, the tail area and arm, the aerodynamic reference point and the eye
point (``<metrics>`` of ``aircraft/c208b/c208b.xml``), the gear contact points
(``<ground_reactions>``), the propeller hub (the ``propeller`` force of
``<external_reactions>``), the propeller diameter (``powerplant/param/prop-diameter-ft``
of ``engine/pt6a-114a.xml``) and the wing incidence (:class:`pyicing.paper.derivation.Geometry`).
The rest of the outer shape does not enter the flight model; it is taken from the
208B's public dimensions or estimated, each constant with its source (here the two the
airframe's derived points need, the others in :mod:`.geometry`, which builds the meshes).

Coordinates are the model's structural frame: inches, x aft, y right, z up, the origin
being JSBSim's visual reference point, which is where FlightGear puts the 3D model's
origin.
"""

from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass, field
from pathlib import Path

from ..paper.derivation import Geometry

Vertex = tuple[float, float, float]

IN_PER_FT = 12.0

# --- Public figures and estimates the airframe's derived points need (the rest: .geometry) --
LENGTH_FT = 41.0 + 7.0 / 12.0  # Cessna 208B overall length, 41 ft 7 in (public specification)
SPINNER_AHEAD_OF_HUB_IN = 20.0  # spinner tip ahead of the propeller plane (estimate)


@dataclass(frozen=True)
class Airframe:
    """The dimensions the 3D model is built from (inches, structural frame).

    Read from the model's XML by :func:`read_airframe`. A point is ``(x, y, z)``,
    inches, x aft, y right, z up.

    Parameters
    ----------
    wingspan_in : float
        The wing span (``<metrics> wingspan``), inches.
    wing_area_in2 : float
        The wing reference area (``wingarea``), square inches.
    chord_in : float
        The wing reference chord (``chord``), inches.
    htail_area_in2 : float
        The horizontal tail's area (``htailarea``), square inches.
    htail_arm_in : float
        The horizontal tail's arm (``htailarm``), inches aft of the aerodynamic reference point.
    aero_reference : tuple of float
        The aerodynamic reference point (``AERORP``).
    eyepoint : tuple of float
        The pilot's eye point (``EYEPOINT``).
    nose_gear : tuple of float
        The nose wheel's contact point (``NOSE``).
    main_gear : tuple of float
        The right main wheel's contact point (``RIGHT_MAIN``); the left is its mirror image.
    propeller_hub : tuple of float
        Where the ``propeller`` external force acts.
    propeller_diameter_in : float
        The propeller's diameter (the engine's ``powerplant/param/prop-diameter-ft``), inches.
    wing_incidence_deg : float
        The wing's incidence, degrees (:class:`pyicing.paper.derivation.Geometry`).
    sources : dict of str to str, optional
        Which numbers (key) were read where (value); not compared.
    """

    wingspan_in: float
    wing_area_in2: float
    chord_in: float
    htail_area_in2: float
    htail_arm_in: float
    aero_reference: Vertex
    eyepoint: Vertex
    nose_gear: Vertex
    main_gear: Vertex  # the right wheel; the left is its mirror image
    propeller_hub: Vertex
    propeller_diameter_in: float
    wing_incidence_deg: float
    sources: dict[str, str] = field(default_factory=dict, compare=False)

    @property
    def spinner_tip_x_in(self) -> float:
        return self.propeller_hub[0] - SPINNER_AHEAD_OF_HUB_IN

    @property
    def tail_end_x_in(self) -> float:
        return self.spinner_tip_x_in + LENGTH_FT * IN_PER_FT

    @property
    def ground_z_in(self) -> float:
        return self.main_gear[2]

    @property
    def htail_quarter_chord_x_in(self) -> float:
        return self.aero_reference[0] + self.htail_arm_in


def _location(element: ElementTree.Element) -> Vertex:
    factor = {"IN": 1.0, "FT": IN_PER_FT, "M": 1.0 / 0.0254}[element.get("unit", "IN").upper()]
    return tuple(float(element.findtext(axis)) * factor for axis in ("x", "y", "z"))


def _length_in(element: ElementTree.Element) -> float:
    unit = element.get("unit", "FT").upper()
    return float(element.text) * {"FT": IN_PER_FT, "IN": 1.0, "M": 1.0 / 0.0254}[unit]


def read_airframe(aircraft_xml: Path, engine_xml: Path) -> Airframe:
    """The dimensions of :class:`Airframe` from the aircraft and engine files.

    Parameters
    ----------
    aircraft_xml : Path
        ``aircraft/c208b/c208b.xml``.
    engine_xml : Path
        ``engine/pt6a-114a.xml`` (the propeller diameter).

    Returns
    -------
    Airframe
        With ``sources`` naming where each number was read.

    Raises
    ------
    ValueError
        An element the 3D model needs is missing.
    """
    root = ElementTree.parse(aircraft_xml).getroot()
    metrics = root.find("metrics")
    if metrics is None:
        raise ValueError(f"{aircraft_xml} has no <metrics>")
    locations = {loc.get("name"): _location(loc) for loc in metrics.findall("location")}
    area_factor = {"FT2": IN_PER_FT**2, "IN2": 1.0, "M2": 1.0 / 0.0254**2}
    wing_area = metrics.find("wingarea")
    htail_area = metrics.find("htailarea")
    contacts = {c.get("name"): _location(c.find("location")) for c in root.iter("contact")}
    force = next((f for f in root.iter("force") if f.get("name") == "propeller"), None)
    if force is None or "NOSE" not in contacts or "RIGHT_MAIN" not in contacts:
        raise ValueError(f"{aircraft_xml}: the propeller force or the NOSE and RIGHT_MAIN contacts are missing")
    diameter = next(
        (
            float(p.get("value"))
            for p in ElementTree.parse(engine_xml).getroot().iter("property")
            if (p.text or "").strip() == "powerplant/param/prop-diameter-ft"
        ),
        None,
    )
    if diameter is None:
        raise ValueError(f"{engine_xml} declares no powerplant/param/prop-diameter-ft")
    name = aircraft_xml.name
    return Airframe(
        wingspan_in=_length_in(metrics.find("wingspan")),
        wing_area_in2=float(wing_area.text) * area_factor[wing_area.get("unit", "FT2").upper()],
        chord_in=_length_in(metrics.find("chord")),
        htail_area_in2=float(htail_area.text) * area_factor[htail_area.get("unit", "FT2").upper()],
        htail_arm_in=_length_in(metrics.find("htailarm")),
        aero_reference=locations["AERORP"],
        eyepoint=locations["EYEPOINT"],
        nose_gear=contacts["NOSE"],
        main_gear=contacts["RIGHT_MAIN"],
        propeller_hub=_location(force.find("location")),
        propeller_diameter_in=diameter * IN_PER_FT,
        wing_incidence_deg=Geometry().wing_incidence_deg,
        sources={
            "wingspan, wing area, chord, tail area, tail arm, AERORP, EYEPOINT": f"{name} <metrics>",
            "gear": f"{name} <ground_reactions>",
            "propeller hub": f"{name} <external_reactions> force 'propeller'",
            "propeller diameter": f"{engine_xml.name} powerplant/param/prop-diameter-ft",
            "wing incidence": "pyicing.paper.derivation.Geometry (the paper's Eq. 19)",
        },
    )
