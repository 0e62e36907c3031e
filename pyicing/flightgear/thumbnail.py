"""The aircraft's thumbnail: a three-view silhouette of the 3D model's own parts.

FlightGear's launcher shows a 171 x 128 pixel thumbnail per aircraft. This one draws
every face of every part, projected on the top, side and front planes, with
matplotlib's object API (no pyplot state), so it is the same shape as the 3D model.
"""

from __future__ import annotations

from pathlib import Path

from .geometry import Shape

THUMBNAIL_PX = (171, 128)
_DPI = 100
_INK = "#1d2b4f"
_BACKGROUND = "#e8edf2"


def _projected(shape: Shape, axes: tuple[int, int], flip: tuple[int, int]) -> list[list[tuple[float, float]]]:
    polygons = []
    for part in shape.parts:
        if part.material == "prop-disc":
            continue
        for face in part.faces:
            polygons.append([(flip[0] * part.vertices[i][axes[0]], flip[1] * part.vertices[i][axes[1]]) for i in face])
    return polygons


def thumbnail_figure(shape: Shape):
    """The thumbnail as a :class:`matplotlib.figure.Figure` of exactly :data:`THUMBNAIL_PX`
    at 100 dpi: the top view on the left, the side view above the front view on the right.

    Parameters
    ----------
    shape : Shape
        The 3D model (:func:`pyicing.flightgear.geometry.build_shape`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.collections import PolyCollection
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle

    width, height = THUMBNAIL_PX
    fig = Figure(figsize=(width / _DPI, height / _DPI), dpi=_DPI, facecolor=_BACKGROUND)
    views = (
        # (axes rectangle, projected coordinates (index, sign) of x and y, title)
        ((0.01, 0.02, 0.50, 0.96), (1, 0), (1, -1)),  # top: span across, nose up
        ((0.52, 0.52, 0.47, 0.46), (0, 2), (-1, 1)),  # side: nose to the left
        ((0.52, 0.02, 0.47, 0.46), (1, 2), (1, 1)),  # front: span across
    )
    radius = shape.airframe.propeller_diameter_in / 2.0
    hub = shape.airframe.propeller_hub
    for rect, axes, flip in views:
        ax = fig.add_axes(rect)
        ax.set_axis_off()
        ax.set_aspect("equal")
        ax.add_collection(
            PolyCollection(_projected(shape, axes, flip), facecolors=_INK, edgecolors=_INK, linewidths=0.2)
        )
        if axes == (1, 2):  # the propeller disc, seen from ahead
            ax.add_patch(Circle((hub[1], hub[2]), radius, facecolor="none", edgecolor=_INK, linewidth=0.5))
        ax.autoscale_view()
    return fig


def write_thumbnail(path: Path, shape: Shape, provenance: dict) -> Path:
    """Write the thumbnail PNG (provenance in its metadata) through :func:`pyicing.core.outputs.write_figure`.

    Parameters
    ----------
    path : Path
        The PNG file to write (``thumbnail.png`` of the aircraft folder).
    shape : Shape
        The 3D model drawn (:func:`thumbnail_figure`).
    provenance : dict
        The run's provenance, written into the PNG's metadata.

    Returns
    -------
    Path
        ``path``.
    """
    from ..core.outputs import write_figure

    return write_figure(path, thumbnail_figure(shape), provenance, dpi=_DPI)
