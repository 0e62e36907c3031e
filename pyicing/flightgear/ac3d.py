"""AC3D (``.ac``) text for the 3D model: the format FlightGear loads most directly.

An AC3D file is plain text: the header ``AC3Db``, one ``MATERIAL`` line per material,
then a tree of ``OBJECT`` blocks, each with its name, vertices (``numvert``), surfaces
(``numsurf``, each ``SURF`` flags, ``mat`` index and ``refs`` vertex list) and the
number of children (``kids``). FlightGear turns an AC3D model's y-up frame into its own
z-up one (SimGear's loader rotates it +90 deg about x), so a point of the model's
structural frame (x aft, y right, z up, inches) is written as (x, z, -y) in metres.
"""

from __future__ import annotations

from collections.abc import Sequence

from .geometry import MATERIALS
from .meshes import Part

METRES_PER_INCH = 0.0254
SURF_SHADED = 0x10  # polygon (type 0), smooth-shaded
SURF_TWO_SIDED = 0x20
AMBIENT = 0.6  # a material's ambient colour, as a fraction of its colour


def to_ac(point: tuple[float, float, float]) -> tuple[float, float, float]:
    """A structural-frame point (inches; x aft, y right, z up) in AC3D's frame (metres; x aft, y up, z left).

    Parameters
    ----------
    point : tuple of float
        ``(x, y, z)`` in the model's structural frame, inches.

    Returns
    -------
    tuple of float
        ``(x, z, -y)`` in metres.
    """
    x, y, z = point
    return (x * METRES_PER_INCH, z * METRES_PER_INCH, -y * METRES_PER_INCH)


def _number(value: float) -> str:
    text = f"{value:.5f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def ac3d_text(parts: Sequence[Part], header_comment: str = "") -> str:
    """The AC3D file of ``parts``: one ``OBJECT poly`` per part, named, under ``OBJECT world``.

    Parameters
    ----------
    parts : sequence of Part
        The model's objects; each material they name must be in :data:`MATERIALS`.
    header_comment : str
        Written as the ``data`` block of the world object (AC3D has no comment syntax);
        empty for none.

    Returns
    -------
    str
        The file's text, ``\\n`` line ends.
    """
    names = list(MATERIALS)
    lines = ["AC3Db"]
    for name, (rgb, emission, transparency) in MATERIALS.items():
        r, g, b = rgb
        emis = " ".join(_number(c * emission) for c in rgb)
        amb = " ".join(_number(c * AMBIENT) for c in rgb)
        lines.append(
            f'MATERIAL "{name}" rgb {_number(r)} {_number(g)} {_number(b)}  amb {amb}  emis {emis}  '
            f"spec 0.2 0.2 0.2  shi 16  trans {_number(transparency)}"
        )
    lines += ["OBJECT world", 'name "c208b"']
    if header_comment:
        data = header_comment.encode("utf-8")
        lines += [f"data {len(data)}", header_comment]
    lines.append(f"kids {len(parts)}")
    for part in parts:
        flags = SURF_SHADED | (SURF_TWO_SIDED if part.two_sided else 0)
        lines += ["OBJECT poly", f'name "{part.name}"', "crease 40.0", f"numvert {len(part.vertices)}"]
        lines += [" ".join(_number(c) for c in to_ac(v)) for v in part.vertices]
        lines.append(f"numsurf {len(part.faces)}")
        material = names.index(part.material)
        for face in part.faces:
            lines += [f"SURF 0x{flags:x}", f"mat {material}", f"refs {len(face)}"]
            lines += [f"{i} 0 0" for i in face]
        lines.append("kids 0")
    return "\n".join(lines) + "\n"
