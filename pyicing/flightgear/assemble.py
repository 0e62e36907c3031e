"""The FlightGear aircraft folder, assembled from the repository's JSBSim model.

FlightGear's JSBSim loads ``<aircraft>/<aero>.xml`` and looks for a ``<system
file="NAME">`` in the aircraft folder, then in its ``Systems/`` folder, then in
FlightGear's ``Aircraft/Generic/JSBSim/Systems`` (``FGFCS::FindFullPathName`` in
FlightGear 2020.3's ``src/FDM/JSBSim/models/FGFCS.cpp``). The repository keeps its
systems in the JSBSim root's ``systems/`` and ``engine/`` instead, which FlightGear never
searches. So the folder gets copies: every system file ``c208b.xml`` names goes to
``Systems/``, unchanged, and the copy of ``c208b.xml`` names them ``Systems/NAME``
(found beside the aircraft file, the first place both FlightGear's JSBSim and jsbsim
1.3 look). Nothing else in the XML changes except its header, which gains the license.
The originals are only read.

Around the JSBSim files: the set file (``c208b-set.xml``), the 3D model
(``Models/c208b.ac`` and its animation file, built by :mod:`.geometry` from the
dimensions :mod:`.airframe` reads), the thumbnail, the Nasal script that joins the engine
levers and instruments to the powerplant system (:mod:`.bindings`) and carries the ice
commands, the icing dialog, a HUD, and the license. Assembled for an ICTS pushover
scenario (:mod:`.scenarios`), the folder starts at the scenario script's trim and its Nasal
flies the script's push (a start-up scenario: FlightGear 2020.3's JSBSim cannot trim this
model after a mid-flight reset, docs/flightgear.md). The templates are in
``pyicing/templates/flightgear/``.
"""

from __future__ import annotations

import math
import re
import shutil
import string
from dataclasses import dataclass
from importlib import metadata, resources
from pathlib import Path

from ..core.errors import OutputError
from ..core.outputs import check_output_dir, write_atomic, write_text
from ..core.paths import AIRCRAFT_NAME, jsbsim_root
from ..core.provenance import git_describe, package_version, provenance
from ..flight.trim import TrimRequest, TrimResult, trim
from ..jsbsim import properties as P
from ..jsbsim.model import C208B
from ..paper import conditions
from .ac3d import METRES_PER_INCH, ac3d_text
from .airframe import read_airframe
from .bindings import ENGINE_CONTROLS, ENGINE_INSTRUMENTS, nasal_table, set_file_aliases
from .geometry import Shape, build_shape
from .scenarios import (
    check_scenario_trim,
    hinge_every_frames,
    menu_items,
    nasal_push,
    read_scenario,
    scenario_request,
    start_fields,
)
from .thumbnail import write_thumbnail

TEMPLATES = "templates/flightgear"
SYSTEMS_DIR = "Systems"
SET_FILE = f"{AIRCRAFT_NAME}-set.xml"
MARK = "Written by `pyicing flightgear`"  # in every generated text file: the folder is ours to rewrite
LICENSE_NAME = "LGPL-2.1-or-later"
LICENSE_URL = "https://www.gnu.org/licenses/old-licenses/lgpl-2.1.html"
_SYSTEM_REFERENCE = re.compile(r'(<system\b[^>]*?\bfile=")([^"]+)(")')

# The HUD's lines: (x, y, format, property, blink below this value or None).
HUD_LABELS = (
    (-300, 150, "wing ice %4.2f", "/fdm/jsbsim/icing/wing/severity", None),
    (-300, 136, "tail ice %4.2f", "/fdm/jsbsim/icing/tail/severity", None),
    (-300, 122, "wing stall margin %5.1f deg", "/fdm/jsbsim/aero/wf/stall-margin-deg", 2.0),
    (-300, 108, "tail stall margin %5.1f deg", "/fdm/jsbsim/aero/ht/stall-margin-deg", 2.0),
    (-300, 94, "left half-wing margin %5.1f deg", "/fdm/jsbsim/aero/half-wings/left/stall-margin-deg", 2.0),
    (-300, 80, "right half-wing margin %5.1f deg", "/fdm/jsbsim/aero/half-wings/right/stall-margin-deg", 2.0),
    (-300, 66, "column %+6.1f lbf (push +)", "/fdm/jsbsim/fcs/column-force-lbs", None),
    (150, 94, "nz %+5.2f g", "/fdm/jsbsim/forces/load-factor", None),
    (150, 80, "tail alpha %5.1f deg (hinge)", "/fdm/jsbsim/aero/ht/hinge/alpha-deg", None),
    (-300, 52, "alpha %5.2f deg", "/fdm/jsbsim/aero/alpha-deg", None),
    (-300, 38, "%5.1f KCAS", "/fdm/jsbsim/velocities/vc-kts", None),
    (150, 150, "%4.0f shp", "/fdm/jsbsim/powerplant/shaft-power-hp", None),
    (150, 136, "%4.0f ft lbf", "/fdm/jsbsim/powerplant/torque-lbft", None),
    (150, 122, "%4.0f rpm", "/fdm/jsbsim/powerplant/prop-rpm", None),
    (150, 108, "power lever %4.2f", "/fdm/jsbsim/fcs/throttle-cmd-norm", None),
)


@dataclass(frozen=True)
class Assembled:
    """What :func:`assemble` wrote: the aircraft folder, its files, the trimmed start and
    where each system file came from (name in ``c208b.xml`` -> source file).

    Parameters
    ----------
    folder : Path
        The aircraft folder, ``out_dir/c208b``.
    files : tuple of Path
        Every file written into it, in the order written.
    start : TrimResult
        The trim of the set file's start.
    systems : dict of str to Path
        Each ``<system file=...>`` name of ``c208b.xml`` and the source file it was copied from.
    """

    folder: Path
    files: tuple[Path, ...]
    start: TrimResult
    systems: dict[str, Path]


def default_start() -> TrimRequest:
    """The set file's start: Table 3's altitude, calibrated airspeed and loading (15,000 ft,
    113 KCAS, 8704 lb at 0.340 cbar), in level flight.

    Returns
    -------
    TrimRequest
        The Table 3 condition with a flight path angle of zero as its trim target.
    """
    return conditions.condition("table3").with_target(gamma_deg=0.0)


def start_label(request: TrimRequest) -> str:
    """The start in words, e.g. ``15000 ft, 113 kn calibrated airspeed, 8704 lb at 0.34 cbar, flight path 0 deg``.

    Parameters
    ----------
    request : TrimRequest
        The start: its altitude, airspeed and its type, weight, centre of gravity, and trim
        target (flight path angle, rate of climb or power lever).

    Returns
    -------
    str
        One line, trailing zeros dropped; written into the set file and the provenance.
    """
    target = {
        "gamma_deg": f"flight path {_number(request.gamma_deg or 0.0, 3)} deg",
        "rate_of_climb_fpm": f"climbing at {_number(request.rate_of_climb_fpm or 0.0, 1)} ft/min",
        "throttle": f"power lever {_number(request.throttle or 0.0, 4)}",
    }[request.target]
    return (
        f"{_number(request.altitude_ft, 1)} ft, {_number(request.airspeed_kts, 2)} kn "
        f"{request.airspeed_type} airspeed, {_number(request.weight_lbs, 1)} lb at "
        f"{_number(request.cg_fraction, 4)} cbar, {target}"
    )


def resolve_system(aircraft_xml: Path, name: str, root: Path) -> Path:
    """The file JSBSim loads for ``<system file="name">`` of ``aircraft_xml``: beside it,
    in its ``Systems/``, or in the root's ``systems/`` (``.xml`` appended).

    Parameters
    ----------
    aircraft_xml : Path
        The aircraft file that names the system.
    name : str
        The ``file`` attribute, with or without ``.xml``.
    root : Path
        The JSBSim root, whose ``systems/`` is searched last.

    Returns
    -------
    Path
        The first of those files that exists, resolved; ``FileNotFoundError`` if none does.
    """
    for folder in (aircraft_xml.parent, aircraft_xml.parent / SYSTEMS_DIR, root / "systems"):
        candidate = folder / name
        candidate = candidate if candidate.suffix == ".xml" else candidate.with_name(candidate.name + ".xml")
        if candidate.is_file():
            return candidate.resolve()
    raise FileNotFoundError(f"{aircraft_xml} names a system file {name!r} that JSBSim will not find")


def flightgear_aircraft_xml(text: str, renames: dict[str, str]) -> str:
    """The aircraft file for FlightGear: each ``<system file=...>`` renamed as ``renames``
    says, the license added to the ``<fileheader>``, a comment saying so; nothing else.

    Parameters
    ----------
    text : str
        The repository's ``c208b.xml``; it must have exactly one ``</fileheader>``
        (else ``ValueError``).
    renames : dict of str to str
        Each ``file`` attribute of a ``<system>`` and what it becomes (e.g. ``Systems/NAME``);
        every one named in ``text`` must be a key.

    Returns
    -------
    str
        The new text, the comment right after the XML declaration (or first, without one).
    """

    def rename(match: re.Match) -> str:
        return match.group(1) + renames[match.group(2)] + match.group(3)

    out = _SYSTEM_REFERENCE.sub(rename, text)
    if out.count("</fileheader>") != 1:
        raise ValueError("the aircraft file has no single <fileheader>")
    license_xml = (
        f"  <license>\n      <licenseName>{LICENSE_NAME}</licenseName>\n"
        f"      <licenseURL>{LICENSE_URL}</licenseURL>\n    </license>\n  "
    )
    out = out.replace("</fileheader>", license_xml + "</fileheader>", 1)
    note = (
        f"<!--\n  {MARK} (pyicing {package_version()}) from aircraft/{AIRCRAFT_NAME}/{AIRCRAFT_NAME}.xml:\n"
        f"  only the system file references (now {SYSTEMS_DIR}/...) and the license in the header differ.\n"
        f"  Copyright (C) the pyicing developers. License: {LICENSE_NAME} (LICENSE in this folder).\n-->\n"
    )
    declaration, newline, rest = out.partition("\n")
    if not declaration.startswith("<?xml"):
        return note + out
    return declaration + newline + note + rest


def license_text(root: Path) -> str:
    """The repository's LICENSE: beside the JSBSim root (a checkout), else the installed
    distribution's license file.

    Parameters
    ----------
    root : Path
        The JSBSim root; ``root/LICENSE`` is read if it exists.

    Returns
    -------
    str
        The license's text; ``FileNotFoundError`` if neither place has it.
    """
    if (root / "LICENSE").is_file():
        return (root / "LICENSE").read_text(encoding="utf-8")
    try:
        dist = metadata.distribution("pyicing")
    except metadata.PackageNotFoundError:
        dist = None
    for name in ("licenses/LICENSE", "LICENSE"):
        text = dist.read_text(name) if dist is not None else None
        if text:
            return text
    raise FileNotFoundError("pyicing's LICENSE is neither in the checkout nor in the installed distribution")


def _template(name: str) -> string.Template:
    return string.Template(resources.files("pyicing").joinpath(TEMPLATES, name).read_text(encoding="utf-8"))


def _number(value: float, digits: int = 6) -> str:
    return f"{value:.{digits}f}".rstrip("0").rstrip(".") if math.isfinite(value) else "nan"


def _metres(point: tuple[float, float, float]) -> tuple[str, str, str]:
    return tuple(_number(c * METRES_PER_INCH, 4) for c in point)


def _animations(shape: Shape) -> str:
    blocks = []
    for hinge in shape.hinges:
        (x1, y1, z1), (x2, y2, z2) = _metres(hinge.start), _metres(hinge.end)
        objects = "".join(f"\n    <object-name>{name}</object-name>" for name in hinge.objects)
        blocks.append(
            f"  <animation>\n    <type>rotate</type>{objects}\n"
            f"    <property>{hinge.property}</property>\n    <factor>{_number(hinge.factor)}</factor>\n"
            f"    <axis>\n      <x1-m>{x1}</x1-m>\n      <y1-m>{y1}</y1-m>\n      <z1-m>{z1}</z1-m>\n"
            f"      <x2-m>{x2}</x2-m>\n      <y2-m>{y2}</y2-m>\n      <z2-m>{z2}</z2-m>\n    </axis>\n  </animation>"
        )
    return "\n".join(blocks)


def _hud_labels() -> str:
    blocks = []
    for x, y, fmt, prop, blink_below in HUD_LABELS:
        blink = (
            ""
            if blink_below is None
            else (
                "\n    <blinking>\n      <interval>0.25</interval>\n      <condition>\n        <less-than>\n"
                f"          <property>{prop}</property>\n          <value>{_number(blink_below)}</value>\n"
                "        </less-than>\n      </condition>\n    </blinking>"
            )
        )
        blocks.append(
            f"  <label>\n    <name>{fmt.split('%')[0].strip() or prop}</name>\n    <x>{x}</x>\n    <y>{y}</y>\n"
            f"    <width>140</width>\n    <height>12</height>\n    <format>{fmt}</format>\n"
            f"    <halign>left</halign>\n    <box>false</box>\n    <input>\n      <property>{prop}</property>\n"
            f"    </input>{blink}\n  </label>"
        )
    return "\n".join(blocks)


def _check_destination(folder: Path, root: Path) -> None:
    model_dirs = [(root / sub).resolve() for sub in ("aircraft", "engine", "systems")]
    target = folder.resolve()
    for model_dir in model_dirs:
        if target == model_dir or model_dir in target.parents or target in model_dir.parents:
            raise OutputError(f"{folder} would write over the model's own files ({model_dir}); choose another --out")
    if folder.is_dir() and any(folder.iterdir()):
        set_file = folder / SET_FILE
        if not (set_file.is_file() and MARK in set_file.read_text(encoding="utf-8", errors="replace")):
            raise OutputError(f"{folder} exists and was not written by pyicing flightgear; choose another --out")


def _copy(source: Path, target: Path) -> Path:
    return write_atomic(target, lambda tmp: shutil.copyfile(source, tmp))


def assemble(
    out_dir: Path | str, root: Path | str | None = None, start: TrimRequest | None = None, scenario: str | None = None
) -> Assembled:
    """Write the FlightGear aircraft folder ``out_dir/c208b`` from the JSBSim model.

    Parameters
    ----------
    out_dir : Path or str
        The folder that receives ``c208b/``: FlightGear's ``--fg-aircraft``.
    root : Path or str, optional
        The JSBSim root holding the model (default: pyicing's own). Only read.
    start : TrimRequest, optional
        The trimmed start the set file holds (default: :func:`default_start`).
    scenario : str, optional
        An ICTS pushover scenario (:func:`.scenarios.scenario_names`): the start is its
        script's (``start`` must then be None), the script's ice, tab and flaps are preset
        and the Nasal command ``c208b.pushover()`` flies its push.

    Returns
    -------
    Assembled
        The folder, every file written, the start's trim and the system files' sources.

    Raises
    ------
    OutputError
        ``out_dir/c208b`` would overwrite the model itself, exists and was not written by
        this function, or cannot be written.
    TrimError
        The start cannot be trimmed.
    ValueError
        Both ``start`` and ``scenario``, an unknown scenario, or a scenario script that is
        not the model's trim (written from another model: regenerate the scripts).
    """
    root = Path(root) if root is not None else jsbsim_root()
    out = check_output_dir(out_dir)
    folder = out / AIRCRAFT_NAME
    _check_destination(folder, root)
    source_xml = root / "aircraft" / AIRCRAFT_NAME / f"{AIRCRAFT_NAME}.xml"
    text = source_xml.read_text(encoding="utf-8")
    systems = {m.group(2): resolve_system(source_xml, m.group(2), root) for m in _SYSTEM_REFERENCE.finditer(text)}
    targets = {name: Path(path).stem for name, path in systems.items()}
    if len(set(targets.values())) != len(targets):
        raise ValueError(f"two system files of {source_xml.name} share a name: {sorted(targets.values())}")
    if scenario is not None and start is not None:
        raise ValueError("give a start or a scenario, not both: a scenario starts at its script's trim")
    pushover = read_scenario(root, scenario) if scenario is not None else None
    request = start if start is not None else default_start() if pushover is None else scenario_request(pushover)
    model = C208B(root)
    presets = {} if pushover is None else pushover.presets
    for name, value in presets.items():
        model.set(name, value)
    flaps_norm = 0.0 if pushover is None else pushover.flaps_norm
    model.set(P.FLAP_CMD, flaps_norm)
    result = trim(model, request)
    if pushover is not None:
        check_scenario_trim(pushover, result)
    cg_x_in = model.get(P.CG_X)

    folder.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    renames = {name: f"{SYSTEMS_DIR}/{stem}" for name, stem in targets.items()}
    written.append(write_text(folder / source_xml.name, flightgear_aircraft_xml(text, renames)))
    for name, path in systems.items():
        written.append(_copy(path, folder / SYSTEMS_DIR / f"{targets[name]}.xml"))
    for reset in sorted(source_xml.parent.glob("reset-*.xml")):
        written.append(_copy(reset, folder / reset.name))
    written.append(write_text(folder / "LICENSE", license_text(root)))

    shape = build_shape(read_airframe(source_xml, systems_path(systems, "pt6a-114a")))
    version = package_version()
    label = start_label(request) if pushover is None else f"{start_label(request)}; {pushover.name} ({pushover.label})"
    eye_x, eye_y, eye_z = shape.airframe.eyepoint
    fields = {
        "version": version,
        "git": git_describe() or "not from a git checkout",
        "start_label": label,
        "eye_x_m": _number(eye_y * METRES_PER_INCH, 4),
        "eye_y_m": _number(eye_z * METRES_PER_INCH, 4),
        "eye_z_m": _number(eye_x * METRES_PER_INCH, 4),
        "target_y_m": "0",
        "target_z_m": _number(cg_x_in * METRES_PER_INCH, 4),
        "pitch_deg": _number(result.theta_deg, 9),
        "alpha_deg": _number(result.alpha_deg, 9),
        "vc_kts": _number(result.calibrated_airspeed_kts, 6),
        "elevator_cmd_norm": _number(result.elevator_cmd_norm, 12),
        "throttle_norm": _number(result.throttle_norm, 12),
        "propeller_norm": _number(model.get(P.PROP_LEVER_CMD), 6),
        "shaft_power_hp": _number(result.shaft_power_hp, 2),
        "weight_lbs": _number(request.weight_lbs, 3),
        "cg_fraction": _number(request.cg_fraction, 6),
        "engine_controls": nasal_table(ENGINE_CONTROLS),
        "control_aliases": set_file_aliases(ENGINE_CONTROLS, values=presets),
        "flaps_norm": _number(flaps_norm, 12),
        "pushover_nasal": nasal_push(pushover, hinge_every_frames(systems_path(systems, "c208b-elevator"))),
        "pushover_menu": menu_items(pushover),
        "engine_instruments": nasal_table(ENGINE_INSTRUMENTS),
        "animations": _animations(shape),
        "labels": _hud_labels(),
    }
    if pushover is not None:
        fields.update(start_fields(pushover))
    for name in (
        SET_FILE,
        "Nasal/c208b.nas",
        "gui/dialogs/c208b-icing.xml",
        "Huds/c208b-icing.xml",
        "Models/c208b.xml",
    ):
        written.append(write_text(folder / name, _template(name).substitute(fields)))
    comment = f"Cessna 208B (pyicing {version}), {MARK}; LGPL-2.1-or-later"
    written.append(write_text(folder / "Models" / "c208b.ac", ac3d_text(shape.parts, comment)))
    record = provenance({"command": "flightgear", "start": label}, root)
    written.append(write_thumbnail(folder / "thumbnail.png", shape, record))
    return Assembled(folder, tuple(written), result, systems)


def systems_path(systems: dict[str, Path], stem: str) -> Path:
    """The source of the system file named ``stem`` (the engine, for its propeller diameter).

    Parameters
    ----------
    systems : dict of str to Path
        The system files the aircraft names, as :attr:`Assembled.systems`.
    stem : str
        The file name without ``.xml``, e.g. ``pt6a-114a``.

    Returns
    -------
    Path
        The first source file of that stem; ``FileNotFoundError`` if there is none.
    """
    for path in systems.values():
        if path.stem == stem:
            return path
    raise FileNotFoundError(f"the aircraft names no system file {stem!r}")


def fgfs_command(out_dir: Path | str, start: TrimResult) -> list[str]:
    """The ``fgfs`` command line that flies the assembled aircraft from its trimmed start
    (FlightGear's standard install; add ``--props=PORT`` to script it).

    Parameters
    ----------
    out_dir : Path or str
        The folder that holds ``c208b/`` (``--fg-aircraft``), made absolute.
    start : TrimResult
        The trimmed start: its altitude (ft) and calibrated airspeed (kn) are passed on.

    Returns
    -------
    list of str
        The program and its arguments, for :func:`subprocess.run` or :func:`shlex.join`.
    """
    return [
        "fgfs",
        f"--aircraft={AIRCRAFT_NAME}",
        f"--fg-aircraft={Path(out_dir).absolute()}",
        "--in-air",
        f"--altitude={_number(start.altitude_ft, 1)}",
        f"--vc={_number(start.calibrated_airspeed_kts, 2)}",
    ]
