"""The airplane's outer shape for FlightGear: dimensions read from the JSBSim XML, parts built as meshes.

The numbers the model owns are read from it, never retyped: the wing area, span and
reference chord, the tail area and arm, the aerodynamic reference point and the eye
point (``<metrics>`` of ``aircraft/c208b/c208b.xml``), the gear contact points
(``<ground_reactions>``), the propeller hub (the ``propeller`` force of
``<external_reactions>``), the propeller diameter (``powerplant/param/prop-diameter-ft``
of ``engine/pt6a-114a.xml``) and the wing incidence (:class:`pyicing.paper.derivation.Geometry`).
The rest of the outer shape does not enter the flight model; it is taken from the
208B's public dimensions or estimated, each constant below with its source.

Coordinates are the model's structural frame: inches, x aft, y right, z up, the origin
being JSBSim's visual reference point, which is where FlightGear puts the 3D model's
origin. Each part is a closed, outward-oriented triangle and quad mesh (the propeller disc
excepted: a flat disc, drawn two-sided).
"""

from __future__ import annotations

import itertools
import math
import xml.etree.ElementTree as ElementTree
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..paper.derivation import Geometry

Vertex = tuple[float, float, float]

IN_PER_FT = 12.0

# --- The outer shape outside the flight model: public figures and estimates ----------
LENGTH_FT = 41.0 + 7.0 / 12.0  # Cessna 208B overall length, 41 ft 7 in (public specification)
HEIGHT_FT = 15.0 + 1.5 / 12.0  # overall height on its wheels, 15 ft 1.5 in (public specification)
SPINNER_AHEAD_OF_HUB_IN = 20.0  # spinner tip ahead of the propeller plane (estimate)
CABIN_WIDTH_IN = 66.0  # outer width of the cabin (64 in inside, public cabin data, plus the skin)
CABIN_HEIGHT_IN = 80.0  # outer height of the cabin (51 in inside plus floor and roof structure; estimate)
WING_TAPER = (
    0.6  # tip chord over root chord of the model's straight-tapered wing (the real one has a constant inner panel)
)
WING_DIHEDRAL_DEG = 3.0  # estimate
WING_THICKNESS = (0.15, 0.12)  # root and tip thickness ratios (NACA 23017.4 and 23012 on the 208; rounded)
STRUT_SPAN_FRACTION = 0.42  # where the strut meets the wing, fraction of the half span (estimate)
FLAP_SPAN = (0.08, 0.62)  # Fowler flap, fractions of the half span (estimate)
AILERON_SPAN = (0.64, 0.95)  # estimate
FLAP_CHORD = 0.30  # flap and aileron chords, fraction of the local chord (estimates)
AILERON_CHORD = 0.25
# c208b.xml's tail stall comment takes the horizontal tail's aspect ratio as 6: with its
# area that is a 20.5 ft span, the 208's published 20 ft 6 in.
HTAIL_ASPECT_RATIO = 6.0
HTAIL_TAPER = 0.65  # estimate
ELEVATOR_CHORD = 0.35  # fraction of the tail chord (estimate)
FIN_ROOT_CHORD_IN = 84.0  # vertical tail (estimates that give its area, about 45 ft^2, and the published height)
FIN_TIP_CHORD_IN = 42.0
FIN_SWEEP_DEG = 35.0  # leading-edge sweep (estimate)
RUDDER_CHORD = 0.35
POD_LENGTH_IN = 250.0  # the underbelly cargo pod (208B: 111.5 cu ft; estimate of its shape)
POD_DEPTH_IN = 22.0
POD_WIDTH_IN = 52.0
WHEEL_RADIUS_IN = 11.0  # 22 in main tyres (6.50-10 / 8.50-10 class; estimate)

MATERIALS: dict[str, tuple[tuple[float, float, float], float, float]] = {
    # name: (rgb, emission fraction, transparency)
    "paint": ((0.93, 0.93, 0.90), 0.0, 0.0),
    "stripe": ((0.10, 0.22, 0.55), 0.0, 0.0),
    "metal": ((0.55, 0.56, 0.58), 0.0, 0.0),
    "rubber": ((0.08, 0.08, 0.08), 0.0, 0.0),
    "glass": ((0.12, 0.16, 0.22), 0.0, 0.0),
    "nav-red": ((1.0, 0.05, 0.05), 0.8, 0.0),
    "nav-green": ((0.05, 1.0, 0.15), 0.8, 0.0),
    "prop-disc": ((0.25, 0.25, 0.25), 0.0, 0.78),
}


@dataclass(frozen=True)
class Part:
    """One named object of the 3D model: vertices (structural inches) and faces (vertex
    indices, counterclockwise seen from outside), one material."""

    name: str
    material: str
    vertices: tuple[Vertex, ...]
    faces: tuple[tuple[int, ...], ...]
    two_sided: bool = False

    def signed_volume_in3(self) -> float:
        """The enclosed volume by the divergence theorem: positive when every face is wound
        counterclockwise seen from outside (a closed mesh)."""
        v = np.asarray(self.vertices)
        total = 0.0
        for face in self.faces:
            a = v[face[0]]
            for i in range(1, len(face) - 1):
                total += float(np.dot(a, np.cross(v[face[i]], v[face[i + 1]])))
        return total / 6.0


@dataclass(frozen=True)
class Airframe:
    """The dimensions the 3D model is built from (inches, structural frame), read from the
    model's XML by :func:`read_airframe`."""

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


# --- mesh construction ---------------------------------------------------------------


def _oriented(name: str, material: str, vertices: list[Vertex], faces: list[tuple[int, ...]]) -> Part:
    """A closed part whose faces are turned outwards (its signed volume made positive)."""
    part = Part(name, material, tuple(vertices), tuple(faces))
    if part.signed_volume_in3() < 0.0:
        part = Part(name, material, part.vertices, tuple(tuple(reversed(f)) for f in faces))
    return part


def _merge(name: str, material: str, parts: Sequence[Part]) -> Part:
    """Several oriented shells as one object."""
    vertices: list[Vertex] = []
    faces: list[tuple[int, ...]] = []
    for part in parts:
        offset = len(vertices)
        vertices.extend(part.vertices)
        faces.extend(tuple(i + offset for i in f) for f in part.faces)
    return Part(name, material, tuple(vertices), tuple(faces))


def loft(name: str, material: str, sections: Sequence[Sequence[Vertex]]) -> Part:
    """A closed shell through rings of equal size: quads between consecutive rings, each
    end closed by a fan (a ring of one point closes to that point)."""
    ring = max(len(s) for s in sections)
    vertices: list[Vertex] = []
    starts = []
    for section in sections:
        if len(section) not in (1, ring):
            raise ValueError(f"{name}: every ring has {ring} points or one")
        starts.append(len(vertices))
        vertices.extend(tuple(float(c) for c in p) for p in section)
    faces: list[tuple[int, ...]] = []
    for k in range(len(sections) - 1):
        a, b = starts[k], starts[k + 1]
        na, nb = len(sections[k]), len(sections[k + 1])
        for i in range(ring):
            j = (i + 1) % ring
            if na == 1:
                faces.append((a, b + j, b + i))
            elif nb == 1:
                faces.append((a + i, a + j, b))
            else:
                faces.append((a + i, a + j, b + j, b + i))
    for k, reverse in ((0, True), (len(sections) - 1, False)):
        if len(sections[k]) == ring:
            cap = tuple(starts[k] + i for i in range(ring))
            faces.append(tuple(reversed(cap)) if reverse else cap)
    return _oriented(name, material, vertices, faces)


def _ellipse(
    x: float, y: float, z: float, width: float, height: float, n: int = 16, power: float = 2.5
) -> list[Vertex]:
    """A superellipse ring in the plane x = const (a rounded rectangle for power > 2)."""
    ring = []
    for i in range(n):
        t = 2.0 * math.pi * i / n
        c, s = math.cos(t), math.sin(t)
        ring.append(
            (
                x,
                y + 0.5 * width * math.copysign(abs(c) ** (2.0 / power), c),
                z + 0.5 * height * math.copysign(abs(s) ** (2.0 / power), s),
            )
        )
    return ring


def _ring_y(x: float, y: float, z: float, dx: float, dz: float, n: int = 12) -> list[Vertex]:
    """An ellipse in the plane y = const (a wheel, a strut end)."""
    return [
        (x + 0.5 * dx * math.cos(2 * math.pi * i / n), y, z + 0.5 * dz * math.sin(2 * math.pi * i / n))
        for i in range(n)
    ]


def airfoil(thickness: float, camber: float = 0.02, n: int = 9) -> list[tuple[float, float]]:
    """A NACA four-digit section (camber at 40 % chord) as a closed outline of chord
    fractions (x from 0 at the leading edge, z up): upper surface forward to aft, then
    the lower surface back. ``n`` points per surface, cosine spaced."""
    xs = [0.5 * (1.0 - math.cos(math.pi * i / (n - 1))) for i in range(n)]

    def half_thickness(x: float) -> float:
        return 5.0 * thickness * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)

    def mean_line(x: float) -> float:
        p = 0.4
        return camber / p**2 * (2 * p * x - x * x) if x < p else camber / (1 - p) ** 2 * (1 - 2 * p + 2 * p * x - x * x)

    upper = [(x, mean_line(x) + half_thickness(x)) for x in xs]
    lower = [(x, mean_line(x) - half_thickness(x)) for x in reversed(xs[1:-1])]
    return upper + lower


def _chord_slice(outline: list[tuple[float, float]], start: float, end: float) -> list[tuple[float, float]]:
    """The part of a closed section between chord fractions ``start`` and ``end``, closed
    by straight cuts (a wing box forward of a flap, or the flap itself)."""
    n = len(outline)
    half = (n + 2) // 2  # upper surface points (leading edge to trailing edge)
    upper = outline[:half]
    lower = [outline[0], *reversed(outline[half:]), upper[-1]]

    def on(surface: list[tuple[float, float]], x: float) -> tuple[float, float]:
        for (x0, z0), (x1, z1) in itertools.pairwise(surface):
            if x0 <= x <= x1:
                t = 0.0 if x1 == x0 else (x - x0) / (x1 - x0)
                return (x, z0 + t * (z1 - z0))
        return surface[-1]

    def between(surface):
        return [p for p in surface if start < p[0] < end]

    top = [on(upper, start), *between(upper), on(upper, end)]
    bottom = [on(lower, start), *between(lower), on(lower, end)]
    # Same number of points on every slice of a panel: pad the shorter surface.
    while len(bottom) < len(top):
        bottom.insert(1, ((bottom[0][0] + bottom[1][0]) / 2, (bottom[0][1] + bottom[1][1]) / 2))
    while len(top) < len(bottom):
        top.insert(1, ((top[0][0] + top[1][0]) / 2, (top[0][1] + top[1][1]) / 2))
    return top + list(reversed(bottom))[1:-1]


@dataclass(frozen=True)
class Planform:
    """A straight-tapered lifting surface: its quarter-chord line from ``root`` (x, y, z) to
    the tip at ``half_span``, with the chord, incidence and dihedral laws (inches, deg)."""

    root: Vertex
    half_span: float
    root_chord: float
    tip_chord: float
    thickness: tuple[float, float]
    dihedral_deg: float = 0.0
    incidence_deg: float = 0.0
    sweep_qc_deg: float = 0.0
    camber: float = 0.0

    def chord(self, eta: float) -> float:
        return self.root_chord + (self.tip_chord - self.root_chord) * eta

    def section(self, eta: float, side: int, start: float = 0.0, end: float = 1.0) -> list[Vertex]:
        """The section at ``eta`` of the half span on ``side`` (+1 right, -1 left), between
        chord fractions ``start`` and ``end``."""
        c = self.chord(eta)
        thickness = self.thickness[0] + (self.thickness[1] - self.thickness[0]) * eta
        outline = _chord_slice(airfoil(thickness, self.camber), start, end)
        y = side * eta * self.half_span
        x_qc = self.root[0] + eta * self.half_span * math.tan(math.radians(self.sweep_qc_deg))
        z0 = self.root[2] + eta * self.half_span * math.tan(math.radians(self.dihedral_deg))
        inc = math.radians(self.incidence_deg)
        points = []
        for fx, fz in outline:
            dx, dz = (fx - 0.25) * c, fz * c
            # Incidence: leading edge up (a rotation about the quarter chord).
            points.append(
                (
                    x_qc + dx * math.cos(inc) - dz * math.sin(inc),
                    self.root[1] + y,
                    z0 + dx * math.sin(inc) + dz * math.cos(inc),
                )
            )
        return points

    def hinge(self, eta: float, side: int, fraction: float) -> Vertex:
        """The point at chord ``fraction`` on the mean line of the section at ``eta``."""
        c = self.chord(eta)
        x_qc = self.root[0] + eta * self.half_span * math.tan(math.radians(self.sweep_qc_deg))
        z0 = self.root[2] + eta * self.half_span * math.tan(math.radians(self.dihedral_deg))
        inc = math.radians(self.incidence_deg)
        dx = (fraction - 0.25) * c
        return (x_qc + dx * math.cos(inc), self.root[1] + side * eta * self.half_span, z0 + dx * math.sin(inc))

    def panel(self, name: str, material: str, eta0: float, eta1: float, side: int, start=0.0, end=1.0) -> Part:
        return loft(name, material, [self.section(eta0, side, start, end), self.section(eta1, side, start, end)])


@dataclass(frozen=True)
class Fin:
    """The vertical tail: root and tip chords, leading-edge sweep, from ``root_le`` up to ``height``."""

    root_le: Vertex
    height: float
    root_chord: float
    tip_chord: float
    sweep_le_deg: float
    thickness: float = 0.11

    def section(self, eta: float, start: float = 0.0, end: float = 1.0) -> list[Vertex]:
        c = self.root_chord + (self.tip_chord - self.root_chord) * eta
        x_le = self.root_le[0] + eta * self.height * math.tan(math.radians(self.sweep_le_deg))
        z = self.root_le[2] + eta * self.height
        outline = _chord_slice(airfoil(self.thickness, 0.0), start, end)
        return [(x_le + fx * c, self.root_le[1] + fz * c, z) for fx, fz in outline]

    def hinge(self, eta: float, fraction: float) -> Vertex:
        c = self.root_chord + (self.tip_chord - self.root_chord) * eta
        x_le = self.root_le[0] + eta * self.height * math.tan(math.radians(self.sweep_le_deg))
        return (x_le + fraction * c, self.root_le[1], self.root_le[2] + eta * self.height)


@dataclass(frozen=True)
class Hinge:
    """A control surface's hinge line (two points, structural inches) and the property that
    turns it, as FlightGear's rotate animation takes them: a positive ``factor * value``
    turns the surface by the right-hand rule about the line from ``start`` to ``end``."""

    objects: tuple[str, ...]
    property: str
    factor: float
    start: Vertex
    end: Vertex


@dataclass(frozen=True)
class Shape:
    """The 3D model: its parts, its control-surface hinges and the points the set file
    needs (views, the propeller)."""

    airframe: Airframe
    parts: tuple[Part, ...]
    hinges: tuple[Hinge, ...]
    wing: Planform
    htail: Planform
    fin: Fin

    def part(self, name: str) -> Part:
        return next(p for p in self.parts if p.name == name)


def _box(name: str, material: str, center: Vertex, size: Vertex) -> Part:
    cx, cy, cz = center
    dx, dy, dz = (s / 2 for s in size)
    return loft(
        name,
        material,
        [
            [
                (cx - dx, cy - dy, cz - dz),
                (cx - dx, cy + dy, cz - dz),
                (cx - dx, cy + dy, cz + dz),
                (cx - dx, cy - dy, cz + dz),
            ],
            [
                (cx + dx, cy - dy, cz - dz),
                (cx + dx, cy + dy, cz - dz),
                (cx + dx, cy + dy, cz + dz),
                (cx + dx, cy - dy, cz + dz),
            ],
        ],
    )


def _tube(name: str, material: str, a: Vertex, b: Vertex, width: float, depth: float, n: int = 8) -> Part:
    """A strut of elliptical section from ``a`` to ``b``."""
    pa, pb = np.asarray(a, float), np.asarray(b, float)
    axis = (pb - pa) / np.linalg.norm(pb - pa)
    helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    u = np.cross(axis, helper)
    u /= np.linalg.norm(u)
    w = np.cross(axis, u)

    def ring(p):
        return [
            tuple(p + 0.5 * depth * math.cos(2 * math.pi * i / n) * w + 0.5 * width * math.sin(2 * math.pi * i / n) * u)
            for i in range(n)
        ]

    return loft(name, material, [ring(pa), ring(pb)])


def _wheel(name: str, center: Vertex, radius: float, width: float) -> Part:
    x, y, z = center
    return loft(
        name,
        "rubber",
        [_ring_y(x, y - width / 2, z, 2 * radius, 2 * radius), _ring_y(x, y + width / 2, z, 2 * radius, 2 * radius)],
    )


def fuselage_stations(a: Airframe) -> list[tuple[float, float, float, float]]:
    """(x, width, height, z of the centre) of the fuselage's rings, nose to tail (inches)."""
    x0, x1 = a.propeller_hub[0] + 2.0, a.tail_end_x_in
    hub_z = a.propeller_hub[2]
    w, h = CABIN_WIDTH_IN, CABIN_HEIGHT_IN
    cabin_z = hub_z + 16.0
    frac = [  # (fraction of the length behind the hub, width, height, centre z)
        (0.00, 0.55 * w, 0.50 * h, hub_z),
        (0.06, 0.80 * w, 0.68 * h, hub_z + 4.0),
        (0.14, 0.95 * w, 0.85 * h, hub_z + 10.0),
        (0.22, 1.00 * w, 1.00 * h, cabin_z),
        (0.55, 1.00 * w, 0.98 * h, cabin_z),
        (0.72, 0.72 * w, 0.70 * h, cabin_z + 8.0),
        (0.88, 0.40 * w, 0.42 * h, cabin_z + 18.0),
        (1.00, 0.14 * w, 0.18 * h, cabin_z + 24.0),
    ]
    return [(x0 + f * (x1 - x0), fw, fh, fz) for f, fw, fh, fz in frac]


def build_shape(a: Airframe) -> Shape:
    """The parts of the 3D model from the dimensions ``a``.

    The wing's quarter-chord line is unswept at the aerodynamic reference point (the
    reference chord's quarter chord), its root chord and taper give the model's wing area
    and span; the horizontal tail's quarter chord sits one tail arm behind it, with the
    model's tail area; the propeller disc is at the hub, of the engine file's diameter.
    """
    stations = fuselage_stations(a)
    fuselage = loft("fuselage", "paint", [_ellipse(x, 0.0, z, w, h) for x, w, h, z in stations])
    cabin_top = max(z + h / 2 for _, _, h, z in stations)
    belly = min(z - h / 2 for _, _, h, z in stations[3:5])
    hub_x, hub_y, hub_z = a.propeller_hub
    spinner = loft(
        "spinner",
        "metal",
        [
            [(a.spinner_tip_x_in, hub_y, hub_z)],
            _ellipse(hub_x + 2.0, hub_y, hub_z, 0.5 * CABIN_WIDTH_IN * 0.55, 0.5 * CABIN_HEIGHT_IN * 0.5, power=2.0),
        ],
    )
    radius = a.propeller_diameter_in / 2.0
    n = 40
    disc_vertices = [
        (hub_x, hub_y + radius * math.cos(2 * math.pi * i / n), hub_z + radius * math.sin(2 * math.pi * i / n))
        for i in range(n)
    ]
    disc = Part("propeller-disc", "prop-disc", tuple(disc_vertices), (tuple(range(n)),), two_sided=True)

    # Wing: straight taper with the model's area and span, unswept quarter chord at the AERORP.
    half_span = a.wingspan_in / 2.0
    root_chord = 2.0 * a.wing_area_in2 / (a.wingspan_in * (1.0 + WING_TAPER))
    wing = Planform(
        root=(a.aero_reference[0], 0.0, cabin_top + 0.06 * root_chord),
        half_span=half_span,
        root_chord=root_chord,
        tip_chord=WING_TAPER * root_chord,
        thickness=WING_THICKNESS,
        dihedral_deg=WING_DIHEDRAL_DEG,
        incidence_deg=a.wing_incidence_deg,
        camber=0.02,
    )
    wing_parts, parts = [], []
    breaks = sorted({0.0, FLAP_SPAN[0], FLAP_SPAN[1], AILERON_SPAN[0], AILERON_SPAN[1], 1.0})
    for side, label in ((1, "right"), (-1, "left")):
        for eta0, eta1 in itertools.pairwise(breaks):
            mid = 0.5 * (eta0 + eta1)
            if FLAP_SPAN[0] <= mid <= FLAP_SPAN[1]:
                cut = 1.0 - FLAP_CHORD
                parts.append(wing.panel(f"flap-{label}", "paint", eta0, eta1, side, cut, 1.0))
            elif AILERON_SPAN[0] <= mid <= AILERON_SPAN[1]:
                cut = 1.0 - AILERON_CHORD
                parts.append(wing.panel(f"aileron-{label}", "paint", eta0, eta1, side, cut, 1.0))
            else:
                cut = 1.0
            wing_parts.append(wing.panel("wing", "paint", eta0, eta1, side, 0.0, cut))
    parts.insert(0, _merge("wing", "paint", wing_parts))

    # Struts: from the fuselage side below the floor to the wing's lower surface.
    for side, label in ((1, "right"), (-1, "left")):
        top = wing.hinge(STRUT_SPAN_FRACTION, side, 0.3)
        root = (top[0] + 6.0, side * 0.45 * CABIN_WIDTH_IN, belly + 12.0)
        parts.append(_tube(f"strut-{label}", "metal", root, (top[0], top[1], top[2] - 3.0), 7.0, 2.5))

    # Horizontal tail: the model's area, aspect ratio 6, quarter chord one tail arm aft.
    tail_station = min(stations, key=lambda s: abs(s[0] - a.htail_quarter_chord_x_in))
    ht_span = math.sqrt(HTAIL_ASPECT_RATIO * a.htail_area_in2)
    ht_root = 2.0 * a.htail_area_in2 / (ht_span * (1.0 + HTAIL_TAPER))
    htail = Planform(
        root=(a.htail_quarter_chord_x_in, 0.0, tail_station[3] - 0.1 * tail_station[2]),
        half_span=ht_span / 2.0,
        root_chord=ht_root,
        tip_chord=HTAIL_TAPER * ht_root,
        thickness=(0.12, 0.10),
        dihedral_deg=0.0,
    )
    stabilizer, elevator = [], []
    for side in (1, -1):
        stabilizer.append(htail.panel("stabilizer", "paint", 0.0, 1.0, side, 0.0, 1.0 - ELEVATOR_CHORD))
        elevator.append(htail.panel("elevator", "paint", 0.0, 1.0, side, 1.0 - ELEVATOR_CHORD, 1.0))
    parts += [_merge("stabilizer", "paint", stabilizer), _merge("elevator", "paint", elevator)]

    # Vertical tail: from the tail cone to the published height above the ground.
    fin_base = max(z + h / 2 for x, _, h, z in stations if x >= a.htail_quarter_chord_x_in - 60.0) - 4.0
    fin_height = a.ground_z_in + HEIGHT_FT * IN_PER_FT - fin_base
    fin_le_x = a.tail_end_x_in - FIN_ROOT_CHORD_IN - 12.0
    fin = Fin(
        root_le=(fin_le_x, 0.0, fin_base),
        height=fin_height,
        root_chord=FIN_ROOT_CHORD_IN,
        tip_chord=FIN_TIP_CHORD_IN,
        sweep_le_deg=FIN_SWEEP_DEG,
    )
    parts.append(
        loft("fin", "stripe", [fin.section(0.0, 0.0, 1.0 - RUDDER_CHORD), fin.section(1.0, 0.0, 1.0 - RUDDER_CHORD)])
    )
    parts.append(
        loft(
            "rudder", "stripe", [fin.section(0.05, 1.0 - RUDDER_CHORD, 1.0), fin.section(1.0, 1.0 - RUDDER_CHORD, 1.0)]
        )
    )

    # Underbelly cargo pod.
    pod_x0 = a.nose_gear[0] + 16.0
    pod_top = belly + 6.0
    pod_rings = []
    for f, wf, hf in (
        (0.0, 0.35, 0.3),
        (0.08, 0.85, 0.85),
        (0.2, 1.0, 1.0),
        (0.75, 1.0, 1.0),
        (0.92, 0.7, 0.6),
        (1.0, 0.3, 0.2),
    ):
        depth = POD_DEPTH_IN * hf
        pod_rings.append(
            _ellipse(pod_x0 + f * POD_LENGTH_IN, 0.0, pod_top - depth / 2, POD_WIDTH_IN * wf, depth, power=3.0)
        )
    parts.append(loft("cargo-pod", "paint", pod_rings))

    # Fixed tricycle gear at the contact points: legs and wheels.
    gear = []
    nx, ny, nz = a.nose_gear
    gear.append(_wheel("nose-wheel", (nx, ny, nz + WHEEL_RADIUS_IN * 0.8), WHEEL_RADIUS_IN * 0.8, 6.0))
    gear.append(
        _tube("nose-leg", "metal", (nx + 6.0, ny, belly + 14.0), (nx, ny, nz + WHEEL_RADIUS_IN * 0.8), 3.5, 3.5)
    )
    mx, my, mz = a.main_gear
    for side in (1, -1):
        hub = (mx, side * my, mz + WHEEL_RADIUS_IN)
        gear.append(_wheel("main-wheel", hub, WHEEL_RADIUS_IN, 7.5))
        gear.append(
            _tube(
                "main-leg",
                "metal",
                (mx, side * 0.3 * CABIN_WIDTH_IN, belly + 4.0),
                (mx, side * (my - 5.0), mz + WHEEL_RADIUS_IN),
                5.0,
                2.0,
            )
        )
    parts.append(_merge("landing-gear", "metal", [g for g in gear if g.material == "metal"]))
    parts.append(_merge("wheels", "rubber", [g for g in gear if g.material == "rubber"]))

    # Windows: a dark band along the cabin sides and the windshield, just proud of the skin.
    x_wind = stations[2][0] + 8.0
    shield = []
    for side in (1, -1):
        shield.append(
            _box(
                "window",
                "glass",
                (stations[3][0] + 90.0, side * (CABIN_WIDTH_IN / 2 - 1.0), cabin_top - 20.0),
                (170.0, 3.0, 16.0),
            )
        )
    shield.append(
        _box("windshield", "glass", (x_wind + 10.0, 0.0, cabin_top - 8.0), (24.0, 0.8 * CABIN_WIDTH_IN, 10.0))
    )
    parts.append(_merge("windows", "glass", shield))
    parts = [fuselage, *parts, spinner, disc]

    # Navigation lights: red on the left wing tip, green on the right.
    for side, label, material in ((-1, "left", "nav-red"), (1, "right", "nav-green")):
        tip = wing.hinge(1.0, side, 0.1)
        parts.append(_box(f"nav-light-{label}", material, (tip[0], tip[1] + side * 2.0, tip[2]), (4.0, 4.0, 3.0)))

    # Hinges, with FlightGear's rotate animation (right-hand rule about the line from
    # start to end; x aft, y right, z up): about +y a positive angle puts a trailing edge
    # down, about +z it moves a trailing edge right. JSBSim's signs (c208b.xml, Roskam's
    # convention): elevator and flaps trailing edge down positive; a positive aileron rolls
    # right (right trailing edge up, left down); a positive rudder yaws left (trailing
    # edge left).
    root_hinge = htail.hinge(0.0, 1, 1.0 - ELEVATOR_CHORD)
    to_deg = math.degrees(1.0)
    hinges = [
        Hinge(
            ("elevator",),
            "fdm/jsbsim/fcs/elevator-pos-deg",
            1.0,
            (root_hinge[0], -1.0, root_hinge[2]),
            (root_hinge[0], 1.0, root_hinge[2]),
        )
    ]
    for side, label in ((1, "right"), (-1, "left")):
        for surface, span, chord, prop, factor in (
            ("aileron", AILERON_SPAN, AILERON_CHORD, "fdm/jsbsim/fcs/aileron-pos-rad", -side * to_deg),
            ("flap", FLAP_SPAN, FLAP_CHORD, "fdm/jsbsim/fcs/flap-pos-deg", 1.0),
        ):
            inner = wing.hinge(span[0], side, 1.0 - chord)
            outer = wing.hinge(span[1], side, 1.0 - chord)
            start, end = (inner, outer) if side > 0 else (outer, inner)  # each pointing to +y
            hinges.append(Hinge((f"{surface}-{label}",), prop, factor, start, end))
    bottom, top = fin.hinge(0.0, 1.0 - RUDDER_CHORD), fin.hinge(1.0, 1.0 - RUDDER_CHORD)
    hinges.append(Hinge(("rudder",), "fdm/jsbsim/fcs/rudder-pos-rad", -to_deg, bottom, top))
    return Shape(a, tuple(parts), tuple(hinges), wing, htail, fin)
