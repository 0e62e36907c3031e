"""Mesh building for the 3D model: closed, outward-oriented shells lofted through rings,
airfoil sections, tapered lifting surfaces and the fin, boxes and struts.

Coordinates are the model's structural frame (inches, x aft, y right, z up; see
:mod:`.airframe`). Each part is a closed, outward-oriented triangle and quad mesh (the
propeller disc excepted: a flat disc, drawn two-sided). Which parts the airplane has, and
where, is :mod:`.geometry`'s.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .airframe import Vertex


@dataclass(frozen=True)
class Part:
    """One named object of the 3D model: vertices (structural inches) and faces (vertex
    indices, counterclockwise seen from outside), one material.

    Parameters
    ----------
    name : str
        The object's name in the AC3D file (what a hinge animation names).
    material : str
        A key of :data:`pyicing.flightgear.geometry.MATERIALS`.
    vertices : tuple of tuple of float
        The points ``(x, y, z)``, structural frame, inches.
    faces : tuple of tuple of int
        Each face's vertex indices, counterclockwise seen from outside.
    two_sided : bool, optional
        Drawn from both sides (the propeller disc).
    """

    name: str
    material: str
    vertices: tuple[Vertex, ...]
    faces: tuple[tuple[int, ...], ...]
    two_sided: bool = False

    def signed_volume_in3(self) -> float:
        """The enclosed volume by the divergence theorem: positive when every face is wound
        counterclockwise seen from outside (a closed mesh).

        Returns
        -------
        float
            The signed volume, cubic inches (meaningful for a closed mesh only).
        """
        v = np.asarray(self.vertices)
        total = 0.0
        for face in self.faces:
            a = v[face[0]]
            for i in range(1, len(face) - 1):
                total += float(np.dot(a, np.cross(v[face[i]], v[face[i + 1]])))
        return total / 6.0


def _oriented(name: str, material: str, vertices: list[Vertex], faces: list[tuple[int, ...]]) -> Part:
    """A closed part whose faces are turned outwards (its signed volume made positive)."""
    part = Part(name, material, tuple(vertices), tuple(faces))
    if part.signed_volume_in3() < 0.0:
        part = Part(name, material, part.vertices, tuple(tuple(reversed(f)) for f in faces))
    return part


def merge(name: str, material: str, parts: Sequence[Part]) -> Part:
    """Several oriented shells as one object.

    Parameters
    ----------
    name : str
        The merged object's name.
    material : str
        Its material (the parts' own are dropped).
    parts : sequence of Part
        The shells, their faces kept as they are (not re-oriented), indices shifted.

    Returns
    -------
    Part
        One part holding every vertex and face of ``parts``, in order.
    """
    vertices: list[Vertex] = []
    faces: list[tuple[int, ...]] = []
    for part in parts:
        offset = len(vertices)
        vertices.extend(part.vertices)
        faces.extend(tuple(i + offset for i in f) for f in part.faces)
    return Part(name, material, tuple(vertices), tuple(faces))


def loft(name: str, material: str, sections: Sequence[Sequence[Vertex]]) -> Part:
    """A closed shell through rings of equal size: quads between consecutive rings, each
    end closed by a fan (a ring of one point closes to that point).

    Parameters
    ----------
    name : str
        The part's name.
    material : str
        Its material.
    sections : sequence of sequence of tuple of float
        The rings, in order, each of the same number of points or of one point (else
        ``ValueError``); points ``(x, y, z)``, inches.

    Returns
    -------
    Part
        The shell, its faces turned outwards (positive signed volume).
    """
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


def ellipse(x: float, y: float, z: float, width: float, height: float, n: int = 16, power: float = 2.5) -> list[Vertex]:
    """A superellipse ring in the plane x = const (a rounded rectangle for power > 2).

    Parameters
    ----------
    x, y, z : float
        The ring's centre, inches.
    width : float
        Its extent along y, inches.
    height : float
        Its extent along z, inches.
    n : int, optional
        The number of points.
    power : float, optional
        The superellipse exponent: 2 an ellipse, larger squarer.

    Returns
    -------
    list of tuple of float
        ``n`` points ``(x, y, z)``, evenly spaced in the parameter angle.
    """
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


def ring_y(x: float, y: float, z: float, dx: float, dz: float, n: int = 12) -> list[Vertex]:
    """An ellipse in the plane y = const (a wheel, a strut end).

    Parameters
    ----------
    x, y, z : float
        The ellipse's centre, inches.
    dx : float
        Its extent along x, inches.
    dz : float
        Its extent along z, inches.
    n : int, optional
        The number of points.

    Returns
    -------
    list of tuple of float
        ``n`` points ``(x, y, z)``, evenly spaced in angle.
    """
    return [
        (x + 0.5 * dx * math.cos(2 * math.pi * i / n), y, z + 0.5 * dz * math.sin(2 * math.pi * i / n))
        for i in range(n)
    ]


def airfoil(thickness: float, camber: float = 0.02, n: int = 9) -> list[tuple[float, float]]:
    """A NACA four-digit section (camber at 40 % chord) as a closed outline of chord
    fractions (x from 0 at the leading edge, z up): upper surface forward to aft, then
    the lower surface back. ``n`` points per surface, cosine spaced.

    Parameters
    ----------
    thickness : float
        The thickness ratio, a fraction of the chord.
    camber : float, optional
        The maximum camber, a fraction of the chord.
    n : int, optional
        Points per surface, leading and trailing edges included.

    Returns
    -------
    list of tuple of float
        ``(x, z)`` chord fractions: the ``n`` upper-surface points, then the lower surface's
        ``n - 2`` inner points, aft to forward.
    """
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
    the tip at ``half_span``, with the chord, incidence and dihedral laws (inches, deg).

    Parameters
    ----------
    root : tuple of float
        The root section's quarter-chord point ``(x, y, z)``, inches.
    half_span : float
        The span of one side, inches.
    root_chord, tip_chord : float
        The chords at the root and the tip, inches (linear in between).
    thickness : tuple of float
        The thickness ratios at the root and the tip (linear in between).
    dihedral_deg : float, optional
        The dihedral angle, degrees.
    incidence_deg : float, optional
        The incidence, degrees, leading edge up (a rotation about the quarter chord).
    sweep_qc_deg : float, optional
        The quarter-chord line's sweep, degrees.
    camber : float, optional
        The sections' maximum camber, a fraction of the chord.
    """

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
        """The chord at ``eta`` of the half span.

        Parameters
        ----------
        eta : float
            The spanwise station, a fraction of the half span (0 root, 1 tip).

        Returns
        -------
        float
            The chord, inches.
        """
        return self.root_chord + (self.tip_chord - self.root_chord) * eta

    def section(self, eta: float, side: int, start: float = 0.0, end: float = 1.0) -> list[Vertex]:
        """The section at ``eta`` of the half span on ``side`` (+1 right, -1 left), between
        chord fractions ``start`` and ``end``.

        Parameters
        ----------
        eta : float
            The spanwise station, a fraction of the half span (0 root, 1 tip).
        side : int
            +1 for the right side, -1 for the left.
        start, end : float, optional
            The chord fractions that bound the slice (e.g. a flap aft of ``1 - flap chord``).

        Returns
        -------
        list of tuple of float
            The slice's closed outline, points ``(x, y, z)``, inches.
        """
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
        """The point at chord ``fraction`` on the mean line of the section at ``eta``.

        Parameters
        ----------
        eta : float
            The spanwise station, a fraction of the half span (0 root, 1 tip).
        side : int
            +1 for the right side, -1 for the left.
        fraction : float
            The chordwise position, a fraction of the local chord from the leading edge.

        Returns
        -------
        tuple of float
            The point ``(x, y, z)``, inches, on the section's chord line (incidence
            included, camber not).
        """
        c = self.chord(eta)
        x_qc = self.root[0] + eta * self.half_span * math.tan(math.radians(self.sweep_qc_deg))
        z0 = self.root[2] + eta * self.half_span * math.tan(math.radians(self.dihedral_deg))
        inc = math.radians(self.incidence_deg)
        dx = (fraction - 0.25) * c
        return (x_qc + dx * math.cos(inc), self.root[1] + side * eta * self.half_span, z0 + dx * math.sin(inc))

    def panel(self, name: str, material: str, eta0: float, eta1: float, side: int, start=0.0, end=1.0) -> Part:
        """A spanwise panel: the shell lofted between the sections at ``eta0`` and ``eta1``.

        Parameters
        ----------
        name : str
            The part's name.
        material : str
            Its material.
        eta0, eta1 : float
            The panel's inner and outer stations, fractions of the half span.
        side : int
            +1 for the right side, -1 for the left.
        start, end : float, optional
            The chord fractions that bound it (e.g. a control surface aft of its hinge).

        Returns
        -------
        Part
            The closed panel.
        """
        return loft(name, material, [self.section(eta0, side, start, end), self.section(eta1, side, start, end)])


@dataclass(frozen=True)
class Fin:
    """The vertical tail: root and tip chords, leading-edge sweep, from ``root_le`` up to ``height``.

    Parameters
    ----------
    root_le : tuple of float
        The root section's leading edge ``(x, y, z)``, inches.
    height : float
        The fin's height above its root, inches.
    root_chord, tip_chord : float
        The chords at the root and the tip, inches (linear in between).
    sweep_le_deg : float
        The leading edge's sweep, degrees.
    thickness : float, optional
        The thickness ratio (a symmetric section).
    """

    root_le: Vertex
    height: float
    root_chord: float
    tip_chord: float
    sweep_le_deg: float
    thickness: float = 0.11

    def section(self, eta: float, start: float = 0.0, end: float = 1.0) -> list[Vertex]:
        """The fin's section at ``eta`` of its height, between chord fractions ``start`` and ``end``.

        Parameters
        ----------
        eta : float
            The station, a fraction of the height (0 root, 1 tip).
        start, end : float, optional
            The chord fractions that bound the slice (e.g. the rudder aft of its hinge).

        Returns
        -------
        list of tuple of float
            The slice's closed outline in the plane z = const, points ``(x, y, z)``, inches.
        """
        c = self.root_chord + (self.tip_chord - self.root_chord) * eta
        x_le = self.root_le[0] + eta * self.height * math.tan(math.radians(self.sweep_le_deg))
        z = self.root_le[2] + eta * self.height
        outline = _chord_slice(airfoil(self.thickness, 0.0), start, end)
        return [(x_le + fx * c, self.root_le[1] + fz * c, z) for fx, fz in outline]

    def hinge(self, eta: float, fraction: float) -> Vertex:
        """The point at chord ``fraction`` on the fin's plane of symmetry at ``eta`` of its height.

        Parameters
        ----------
        eta : float
            The station, a fraction of the height (0 root, 1 tip).
        fraction : float
            The chordwise position, a fraction of the local chord from the leading edge.

        Returns
        -------
        tuple of float
            The point ``(x, y, z)``, inches.
        """
        c = self.root_chord + (self.tip_chord - self.root_chord) * eta
        x_le = self.root_le[0] + eta * self.height * math.tan(math.radians(self.sweep_le_deg))
        return (x_le + fraction * c, self.root_le[1], self.root_le[2] + eta * self.height)


def box(name: str, material: str, center: Vertex, size: Vertex) -> Part:
    """An axis-aligned box.

    Parameters
    ----------
    name : str
        The part's name.
    material : str
        Its material.
    center : tuple of float
        Its centre ``(x, y, z)``, inches.
    size : tuple of float
        Its extents along x, y and z, inches.

    Returns
    -------
    Part
        The closed box.
    """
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


def tube(name: str, material: str, a: Vertex, b: Vertex, width: float, depth: float, n: int = 8) -> Part:
    """A strut of elliptical section from ``a`` to ``b``.

    Parameters
    ----------
    name : str
        The part's name.
    material : str
        Its material.
    a, b : tuple of float
        The strut's ends ``(x, y, z)``, inches (distinct points).
    width, depth : float
        The section's two axes, inches: ``width`` square to the strut's axis and to x (to z
        for a strut along x), ``depth`` square to the axis and to ``width``.
    n : int, optional
        Points per end ring.

    Returns
    -------
    Part
        The closed strut.
    """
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
