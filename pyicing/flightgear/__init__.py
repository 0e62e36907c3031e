"""The C208B as a FlightGear aircraft, assembled from the repository's JSBSim model.

:func:`assemble` writes a FlightGear aircraft folder ``OUT/c208b`` (``pyicing flightgear
--out OUT``): the JSBSim files laid out as FlightGear's JSBSim looks for them, the set
file with a trimmed start, a 3D model and thumbnail generated from the model's own
geometry (:mod:`.airframe`, :mod:`.meshes`, :mod:`.geometry`, :mod:`.ac3d`,
:mod:`.thumbnail`), the icing dialog, HUD and Nasal script (templates in
``pyicing/templates/flightgear/``), and the license; assembled for an ICTS pushover script
(:mod:`.scenarios`), it starts at that script's trim and its Nasal flies the script's push.
The bindings between FlightGear's
controls and instruments and the model's properties are tables in :mod:`.bindings`.
:class:`~.telnet.PropertyClient` scripts a running FlightGear over its property server.
docs/flightgear.md describes it all.

The model's files are only read: the XML stays the single source of truth.
"""

from __future__ import annotations

from .assemble import Assembled, assemble, default_start, fgfs_command
from .commands import register

__all__ = ["Assembled", "assemble", "default_start", "fgfs_command", "register"]
