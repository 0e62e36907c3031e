"""How FlightGear's controls reach the model, and the model's powerplant reaches FlightGear's instruments.

Three kinds, one table each:

* :data:`FLIGHT_CONTROLS`: FlightGear's JSBSim interface (``FGJSBsim::copy_to_JSBsim``)
  copies these itself, every frame, into JSBSim's own flight-control commands; nothing
  to do but to name them (the model reads exactly those ``fcs/*-cmd-norm`` inputs);
* :data:`ENGINE_CONTROLS`: FlightGear copies the engine levers only to JSBSim
  ``<engine>`` objects, and the model has none (its powerplant is a system,
  docs/powerplant.md). The aircraft's Nasal script makes each model input an *alias*
  of the FlightGear control once the FDM is up, so the model reads the lever itself,
  with no copy and no lag;
* :data:`ENGINE_INSTRUMENTS`: FlightGear fills ``/engines/engine[n]/*`` only from
  JSBSim engine objects; the script makes each instrument node an alias of the model's
  output. Each entry lists candidate model properties, the first the loaded model has
  wins: JSBSim's standard engine names (``propulsion/engine[0]/...``) first, then the
  powerplant system's own (``powerplant/...``).

To bind another property, add a row; :func:`nasal_table` writes the rows into the
generated Nasal script, and docs/flightgear.md lists them.
"""

from __future__ import annotations

from dataclasses import dataclass

JSBSIM_ROOT = "/fdm/jsbsim"


@dataclass(frozen=True)
class Binding:
    """One FlightGear property and the model property (below ``/fdm/jsbsim``) it is joined to.

    Parameters
    ----------
    flightgear : str
        The FlightGear property, an absolute path (e.g. ``/controls/flight/elevator``).
    model : tuple of str
        Candidate model properties, relative to ``/fdm/jsbsim``: the first one the loaded
        model defines is used (the set file's alias takes the first alone).
    meaning : str
        What it is, in words, with its range or unit; for the documentation.
    """

    flightgear: str
    model: tuple[str, ...]
    meaning: str


FLIGHT_CONTROLS: tuple[Binding, ...] = (
    Binding("/controls/flight/elevator", ("fcs/elevator-cmd-norm",), "elevator, -1 pull .. 1 push"),
    Binding("/controls/flight/elevator-trim", ("fcs/pitch-trim-cmd-norm",), "pitch trim, added to the elevator"),
    Binding("/controls/flight/aileron", ("fcs/aileron-cmd-norm",), "aileron, 1 rolls right"),
    Binding("/controls/flight/aileron-trim", ("fcs/roll-trim-cmd-norm",), "roll trim"),
    Binding("/controls/flight/rudder", ("fcs/rudder-cmd-norm",), "rudder; FlightGear writes its negative"),
    Binding("/controls/flight/rudder-trim", ("fcs/yaw-trim-cmd-norm",), "yaw trim; FlightGear writes its negative"),
    Binding("/controls/flight/flaps", ("fcs/flap-cmd-norm",), "flaps, 0 up .. 1 (30 deg)"),
)

ENGINE_CONTROLS: tuple[Binding, ...] = (
    Binding(
        "/controls/engines/engine[0]/throttle",
        ("fcs/throttle-cmd-norm",),
        "power lever, 0 flight idle .. 1 maximum power",
    ),
    Binding(
        "/controls/engines/engine[0]/propeller-pitch",
        ("fcs/advance-cmd-norm",),
        "propeller lever, 0 (1600 rpm) .. 1 (1900 rpm)",
    ),
    Binding("/controls/engines/engine[0]/feather", ("fcs/feather-cmd-norm",), "propeller lever in FEATHER (true)"),
)

ENGINE_INSTRUMENTS: tuple[Binding, ...] = (
    Binding("/engines/engine[0]/rpm", ("propulsion/engine[0]/propeller-rpm", "powerplant/prop-rpm"), "propeller rpm"),
    Binding(
        "/engines/engine[0]/thruster/rpm",
        ("propulsion/engine[0]/propeller-rpm", "powerplant/prop-rpm"),
        "propeller rpm",
    ),
    Binding(
        "/engines/engine[0]/torque-ftlb",
        ("propulsion/engine[0]/propeller-torque-ftlb", "powerplant/torque-lbft"),
        "shaft torque, ft lbf",
    ),
    Binding(
        "/engines/engine[0]/thruster/torque",
        ("propulsion/engine[0]/propeller-torque-ftlb", "powerplant/torque-lbft"),
        "shaft torque, ft lbf",
    ),
    Binding(
        "/engines/engine[0]/shaft-power-hp",
        ("propulsion/engine[0]/power-hp", "powerplant/shaft-power-hp"),
        "shaft power, hp",
    ),
    Binding(
        "/engines/engine[0]/thrust_lb", ("propulsion/engine[0]/thrust-lbs", "powerplant/thrust-lbs"), "thrust, lbf"
    ),
    Binding("/engines/engine[0]/fuel-flow_pph", ("powerplant/fuel-flow-pph",), "fuel flow, lb/h"),
    Binding("/engines/engine[0]/n1", ("propulsion/engine[0]/n1",), "gas generator speed, % (if the model has it)"),
)


def set_file_aliases(
    bindings: tuple[Binding, ...], indent: str = "      ", values: dict[str, float] | None = None
) -> str:
    """XML for the set file's ``<fdm><jsbsim>`` section: each binding's first model
    property made an alias of its FlightGear property before the FDM loads (JSBSim then
    finds the node defined and reads through it from its first frame, its own trim
    included), and each of ``values`` preset (JSBSim keeps the value of a node it finds).

    Parameters
    ----------
    bindings : tuple of Binding
        The bindings to alias (the model properties' folders become nested elements).
    indent : str, optional
        Prefix of every line, to sit inside the set file's ``<jsbsim>``.
    values : dict of str to float, optional
        Model properties (below ``/fdm/jsbsim``) and their preset values, in the same tree
        as the aliases (FlightGear would number a folder written twice as two nodes).

    Returns
    -------
    str
        One ``<leaf alias="/flightgear/path"/>`` element per binding and one
        ``<leaf type="double">value</leaf>`` per value, nested in their folders, no
        trailing newline.

    Raises
    ------
    ValueError
        A value for a property that is also an alias, or a folder that is also a leaf.
    """
    tree: dict = {}
    leaves = [(b.model[0], b.flightgear) for b in bindings] + [(k, float(v)) for k, v in (values or {}).items()]
    for name, leaf_value in leaves:
        *folders, leaf = name.split("/")
        node = tree
        for folder in folders:
            node = node.setdefault(folder, {})
            if not isinstance(node, dict):
                raise ValueError(f"{name}: {folder} is a property, not a folder")
        if leaf in node:
            raise ValueError(f"{name} is set twice in the set file")
        node[leaf] = leaf_value

    def render(node: dict, depth: int) -> list[str]:
        pad = indent + "  " * depth
        lines = []
        for name, value in node.items():
            if isinstance(value, dict):
                lines += [f"{pad}<{name}>", *render(value, depth + 1), f"{pad}</{name}>"]
            elif isinstance(value, float):
                lines.append(f'{pad}<{name} type="double">{value!r}</{name}>')
            else:
                lines.append(f'{pad}<{name} alias="{value}"/>')
        return lines

    return "\n".join(render(tree, 0))


def _nasal_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def nasal_table(bindings: tuple[Binding, ...]) -> str:
    """``bindings`` as the body of a Nasal vector: one ``[flightgear, [candidates...]]`` per line.

    Parameters
    ----------
    bindings : tuple of Binding
        The rows to write, each followed by its meaning as a comment.

    Returns
    -------
    str
        The rows, quoted as Nasal strings, no trailing newline.
    """
    rows = []
    for b in bindings:
        candidates = ", ".join(_nasal_string(m) for m in b.model)
        rows.append(f"    [{_nasal_string(b.flightgear)}, [{candidates}]],  # {b.meaning}")
    return "\n".join(rows)
