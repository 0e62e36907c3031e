"""The FlightGear aircraft folder (``pyicing flightgear``): what it holds, and the real
FlightGear flying it.

Always run (no FlightGear needed): every XML file of the assembled folder parses; every
file the aircraft, set file, 3D model and Nasal script name is there where FlightGear
and JSBSim look; the AC3D file is valid AC3D, read by a parser written here (header,
materials, every object's vertex, surface and child counts) and has the model's
dimensions; the set file names JSBSim and the c208b aero, the thumbnail is a 171 x 128
PNG; the assembled JSBSim files load in jsbsim 1.3 and trim bit for bit as the
repository's; the model's own files are never written.

Slow, where FlightGear 2020.3 is installed (``/usr/games/fgfs``, Debian's ``flightgear``
package) with ``xvfb-run`` and ``dbus-run-session``: one headless FlightGear flies the
folder (about 45 s), and the tests read what it recorded over its property server. It
also takes a screenshot of the airplane in flight from outside (FlightGear's own
``screen-capture``), checked to be a non-blank PNG of the screen's size with the airplane
at its centre; with ``PYICING_SCREENSHOT_DIR`` set, the test copies it there as
``c208b-in-flight.png`` (``docs/flightgear/`` holds the documentation's copy).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import re
import shutil
import signal
import socket
import statistics
import struct
import subprocess
import time
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO
from PIL import Image  # matplotlib's dependency

from pyicing.core.errors import OutputError
from pyicing.flight.icing import Icing
from pyicing.flight.trim import TrimRequest, trim
from pyicing.flightgear import assemble, default_start, fgfs_command, register
from pyicing.flightgear.bindings import ENGINE_CONTROLS, ENGINE_INSTRUMENTS, FLIGHT_CONTROLS
from pyicing.flightgear.telnet import PropertyClient
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B

FGFS = Path("/usr/games/fgfs")  # FlightGear's standard Debian install
FG_ROOT = Path("/usr/share/games/flightgear")
METRES_PER_FT = 0.3048


@pytest.fixture(scope="module")
def root(tmp_path_factory) -> Path:
    """A JSBSim root whose ``aircraft/`` is the FlightGear aircraft folder's parent, so that
    ``C208B(root)`` loads the assembled files."""
    return tmp_path_factory.mktemp("fg")


@pytest.fixture(scope="module")
def assembled(root):
    return assemble(root / "aircraft")


@pytest.fixture(scope="module")
def folder(assembled) -> Path:
    return assembled.folder


def _set(folder: Path) -> ElementTree.Element:
    return ElementTree.parse(folder / "c208b-set.xml").getroot()


# --- the folder -------------------------------------------------------------------------


def test_every_xml_file_parses(folder):
    files = sorted(folder.rglob("*.xml"))
    assert len(files) >= 12
    for path in files:
        ElementTree.parse(path)  # raises on malformed XML


def test_the_aircraft_file_names_its_systems_in_systems_and_each_is_there(folder):
    """FlightGear's JSBSim (2020.3, FGFCS::FindFullPathName) and jsbsim 1.3 both look for a
    system file beside the aircraft file first: Systems/NAME resolves there in both."""
    names = [s.get("file") for s in ElementTree.parse(folder / "c208b.xml").getroot().iter("system")]
    # The repository's aircraft file names them from systems/ and engine/, in this order.
    ours = [
        s.get("file") for s in ElementTree.parse(REPO / "aircraft" / "c208b" / "c208b.xml").getroot().iter("system")
    ]
    assert ours[:5] == ["c208b-loading", "c208b-icing", "../../engine/pt6a-114a", "c208b-pilot", "c208b-outputs"]
    assert names == [f"Systems/{n.rsplit('/', 1)[-1]}" for n in ours]
    for name in names:
        assert (folder / f"{name}.xml").is_file(), name
    # Each a copy of the repository's file, byte for byte.
    sources = {"pt6a-114a": REPO / "engine" / "pt6a-114a.xml"}
    for name in names:
        stem = name.split("/")[1]
        source = sources.get(stem, REPO / "systems" / f"{stem}.xml")
        assert (folder / f"{name}.xml").read_bytes() == source.read_bytes(), stem


def test_the_aircraft_file_differs_from_the_repositorys_only_in_system_paths_and_license(folder):
    original = (REPO / "aircraft" / "c208b" / "c208b.xml").read_text(encoding="utf-8")
    text = (folder / "c208b.xml").read_text(encoding="utf-8")
    declaration, _, rest = text.partition("\n")
    note, _, rest = rest.partition("-->\n")  # the comment saying what was changed
    assert note.startswith("<!--") and "pyicing flightgear" in note
    rest, n = re.subn(r"  <license>\n.*?</license>\n  ", "", rest, count=1, flags=re.S)
    assert n == 1
    back = {
        f"Systems/{Path(s.get('file')).name}": s.get("file") for s in ElementTree.fromstring(original).iter("system")
    }
    rest = re.sub(r'(<system file=")([^"]+)(")', lambda m: m.group(1) + back[m.group(2)] + m.group(3), rest)
    assert declaration + "\n" + rest == original
    header = ElementTree.parse(folder / "c208b.xml").getroot().find("fileheader")
    assert header.findtext("license/licenseName") == "LGPL-2.1-or-later"
    assert (folder / "LICENSE").read_text(encoding="utf-8") == (REPO / "LICENSE").read_text(encoding="utf-8")


def test_the_set_file_names_jsbsim_the_aero_the_author_and_the_license(folder):
    sim = _set(folder).find("sim")
    assert sim.findtext("flight-model") == "jsb"
    assert sim.findtext("aero") == "c208b"
    assert sim.findtext("author") == "pyicing developers"
    assert sim.findtext("status") and sim.findtext("description")
    assert "LGPL-2.1-or-later" in (folder / "c208b-set.xml").read_text(encoding="utf-8")


def test_the_folder_offers_no_icts_pushover(folder):
    # The pushover is a start-up scenario of a folder assembled for it (--scenario,
    # tests/test_flightgear_pushover.py): FlightGear 2020.3's JSBSim cannot run the trim a
    # pushover from mid-flight needs after its reset (docs/flightgear.md, "The ICTS
    # pushover"). The default folder has no pushover dialog, menu item or Nasal function.
    assert not (folder / "gui" / "dialogs" / "c208b-pushover.xml").exists()
    labels = [item.findtext("label") or "" for item in _set(folder).iter("item")]
    assert labels and not any("pushover" in label.lower() for label in labels)
    assert "pushover" not in (folder / "Nasal" / "c208b.nas").read_text(encoding="utf-8").lower()


def test_every_file_the_set_file_and_the_model_name_exists(folder):
    sim = _set(folder).find("sim")

    def in_aircraft(path: str) -> Path:
        assert path.startswith("Aircraft/c208b/"), path
        return folder / path.removeprefix("Aircraft/c208b/")

    model_xml = in_aircraft(sim.findtext("model/path"))
    ac = model_xml.parent / ElementTree.parse(model_xml).getroot().findtext("path")
    assert ac.is_file()
    assert in_aircraft(_set(folder).findtext("nasal/c208b/file")).is_file()
    assert in_aircraft(sim.findtext("hud/path")).is_file()
    assert (folder / sim.findtext("thumbnail")).is_file()
    # The menu's dialog is FlightGear's gui/dialogs/<name>.xml of the aircraft, named as the menu says.
    names = {b.findtext("dialog-name") for b in sim.iter("binding") if b.findtext("command") == "dialog-show"}
    assert names == {"c208b-icing"}
    for name in names:
        dialog = ElementTree.parse(folder / "gui" / "dialogs" / f"{name}.xml").getroot()
        assert dialog.findtext("name") == name
    # Every animated object is an object of the .ac file.
    objects = {o["name"] for o in parse_ac3d(ac.read_text(encoding="utf-8"))["objects"]}
    animated = {n.text for n in ElementTree.parse(model_xml).getroot().iter("object-name")}
    assert animated and animated <= objects, animated - objects


def test_the_thumbnail_is_a_171_by_128_png(folder):
    data = (folder / "thumbnail.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    assert struct.unpack(">II", data[16:24]) == (171, 128)


# --- the 3D model -----------------------------------------------------------------------


def parse_ac3d(text: str) -> dict:
    """An AC3D file read strictly: the header, MATERIAL lines, and the object tree, every
    count checked against what follows it. Returns the materials and a flat list of the
    objects (name, kind, vertices in AC3D's frame, surfaces as (flags, material, refs))."""
    lines = text.splitlines()
    assert re.fullmatch(r"AC3D[0-9a-fA-F]", lines[0]), lines[0]
    material = re.compile(
        r'MATERIAL "[^"]*" rgb( \S+){3}\s+amb( \S+){3}\s+emis( \S+){3}\s+spec( \S+){3}\s+shi \S+\s+trans \S+'
    )
    i = 1
    materials = []
    while lines[i].startswith("MATERIAL"):
        assert material.fullmatch(lines[i]), lines[i]
        materials.append(lines[i])
        i += 1
    objects = []

    def read_object(i: int) -> int:
        kind = re.fullmatch(r"OBJECT (world|poly|group|light)", lines[i])
        assert kind, lines[i]
        obj = {"kind": kind.group(1), "name": None, "vertices": [], "surfaces": []}
        objects.append(obj)
        i += 1
        while True:
            key, _, rest = lines[i].partition(" ")
            if key == "name":
                obj["name"] = rest.strip('"')
            elif key == "data":
                i += 1  # the data string, one line here
                assert len(lines[i].encode()) == int(rest)
            elif key in ("crease", "texture", "texrep", "loc", "rot", "url"):
                pass
            elif key == "numvert":
                for _ in range(int(rest)):
                    i += 1
                    obj["vertices"].append(tuple(float(v) for v in lines[i].split()))
                    assert len(obj["vertices"][-1]) == 3
            elif key == "numsurf":
                for _ in range(int(rest)):
                    i += 1
                    flags = int(re.fullmatch(r"SURF (0x[0-9a-fA-F]+)", lines[i]).group(1), 16)
                    i += 1
                    mat = int(re.fullmatch(r"mat (\d+)", lines[i]).group(1))
                    i += 1
                    count = int(re.fullmatch(r"refs (\d+)", lines[i]).group(1))
                    refs = []
                    for _ in range(count):
                        i += 1
                        index, u, v = lines[i].split()
                        float(u), float(v)
                        refs.append(int(index))
                    assert count >= 3 and all(0 <= r < len(obj["vertices"]) for r in refs), obj["name"]
                    assert mat < len(materials)
                    obj["surfaces"].append((flags, mat, refs))
            elif key == "kids":
                i += 1
                for _ in range(int(rest)):
                    i = read_object(i)
                return i
            else:
                raise AssertionError(f"line {i + 1}: unexpected {lines[i]!r}")
            i += 1

    end = read_object(i)
    assert end == len(lines), "text after the object tree"
    assert objects[0]["kind"] == "world"
    return {"materials": materials, "objects": objects[1:]}


@pytest.fixture(scope="module")
def ac(folder) -> dict:
    return parse_ac3d((folder / "Models" / "c208b.ac").read_text(encoding="utf-8"))


def _structural_ft(vertex) -> tuple[float, float, float]:
    """An AC3D vertex (metres; x aft, y up, z left) in the structural frame (feet; x aft, y right, z up)."""
    x, y, z = vertex
    return (x / METRES_PER_FT, -z / METRES_PER_FT, y / METRES_PER_FT)


def _objects(ac, *names) -> list[dict]:
    found = [o for o in ac["objects"] if o["name"] in names]
    assert {o["name"] for o in found} == set(names)
    return found


def _planform_ft2(objects) -> float:
    """The area the upward-facing surfaces project on the horizontal plane (a wing's planform)."""
    total = 0.0
    for obj in objects:
        v = [_structural_ft(p) for p in obj["vertices"]]
        for _, _, refs in obj["surfaces"]:
            pts = [v[r] for r in refs]
            area = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1], strict=True))
            # Counterclockwise seen from above (x aft, y right: a right-handed view from -z... from +z)
            total += max(area, 0.0)
    return total


def _signed_volume(obj) -> float:
    v = obj["vertices"]
    total = 0.0
    for _, _, refs in obj["surfaces"]:
        a = v[refs[0]]
        for j in range(1, len(refs) - 1):
            b, c = v[refs[j]], v[refs[j + 1]]
            total += (
                a[0] * (b[1] * c[2] - b[2] * c[1])
                - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0])
            )
    return total / 6.0


def test_the_ac_file_has_the_named_parts_of_the_airplane(ac):
    names = [o["name"] for o in ac["objects"]]
    assert len(names) == len(set(names))
    for part in (
        "fuselage", "wing", "strut-left", "strut-right", "stabilizer", "elevator", "fin", "rudder",
        "cargo-pod", "propeller-disc", "aileron-left", "aileron-right", "flap-left", "flap-right",
    ):  # fmt: skip
        assert part in names, part


def test_every_closed_part_faces_outwards(ac):
    for obj in ac["objects"]:
        two_sided = all(flags & 0x20 for flags, _, _ in obj["surfaces"])
        if not two_sided:
            assert _signed_volume(obj) > 0.0, obj["name"]


def test_the_3d_model_has_the_models_wing_tail_and_propeller(ac):
    """Span and areas from c208b.xml's <metrics> (52.16 ft, 279.4 and 70.04 ft^2), the
    propeller's diameter from pt6a-114a.xml (8.833 ft), the wheels on the gear contact points."""
    metrics = ElementTree.parse(REPO / "aircraft" / "c208b" / "c208b.xml").getroot().find("metrics")
    span = float(metrics.findtext("wingspan"))
    wing = _objects(ac, "wing", "flap-left", "flap-right", "aileron-left", "aileron-right")
    assert max(abs(_structural_ft(p)[1]) for o in wing for p in o["vertices"]) == pytest.approx(span / 2, rel=2e-3)
    assert _planform_ft2(wing) == pytest.approx(float(metrics.findtext("wingarea")), rel=0.01)
    tail = _objects(ac, "stabilizer", "elevator")
    assert _planform_ft2(tail) == pytest.approx(float(metrics.findtext("htailarea")), rel=0.01)
    # The tail's quarter chord one tail arm behind the aerodynamic reference point.
    xs = [_structural_ft(p)[0] for o in tail for p in o["vertices"]]
    arm = float(metrics.findtext("htailarm")) + float(metrics.findtext("location[@name='AERORP']/x")) / 12
    assert min(xs) < arm < max(xs)
    (disc,) = _objects(ac, "propeller-disc")
    ys = [_structural_ft(p)[1] for p in disc["vertices"]]
    assert max(ys) - min(ys) == pytest.approx(106.0 / 12, rel=1e-3)
    (wheels,) = _objects(ac, "wheels")
    assert min(_structural_ft(p)[2] for p in wheels["vertices"]) == pytest.approx(-55.0 / 12, abs=0.1)


def _rotated(point, start, end, angle_deg):
    """``point`` turned about the line start->end by the right-hand rule (FlightGear's rotate
    animation: c172p's elevator, axis to the left, turns trailing edge up for a positive angle)."""
    k = [e - s for s, e in zip(start, end, strict=True)]
    norm = math.sqrt(sum(c * c for c in k))
    k = [c / norm for c in k]
    p = [c - s for c, s in zip(point, start, strict=True)]
    a = math.radians(angle_deg)
    cross = (k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0])
    dot = sum(x * y for x, y in zip(k, p, strict=True))
    return [
        s + c * math.cos(a) + x * math.sin(a) + kk * dot * (1 - math.cos(a))
        for s, c, x, kk in zip(start, p, cross, k, strict=True)
    ]


def test_a_positive_surface_deflection_of_the_model_moves_the_3d_surface_its_way(folder, ac):
    """JSBSim's signs (c208b.xml): elevator and flaps trailing edge down, aileron rolls
    right (right trailing edge up), rudder yaws left (trailing edge left)."""
    animations = ElementTree.parse(folder / "Models" / "c208b.xml").getroot().findall("animation")
    expected = {  # object: (axis of the trailing edge's motion, sign) in x aft, y right, z up
        "elevator": (2, -1), "flap-left": (2, -1), "flap-right": (2, -1),
        "aileron-right": (2, 1), "aileron-left": (2, -1), "rudder": (1, -1),
    }  # fmt: skip
    seen = set()
    for anim in animations:
        axis = anim.find("axis")
        start = [float(axis.findtext(f"{c}1-m")) for c in "xyz"]
        end = [float(axis.findtext(f"{c}2-m")) for c in "xyz"]
        factor = float(anim.findtext("factor"))
        for name in (n.text for n in anim.findall("object-name")):
            (obj,) = _objects(ac, name)
            model = [(x, -z, y) for x, y, z in obj["vertices"]]  # AC3D to FlightGear's model frame
            trailing_edge = max(model, key=lambda p: p[0])
            moved = _rotated(trailing_edge, start, end, factor * 0.1)  # a small positive deflection
            component, sign = expected[name]
            assert (moved[component] - trailing_edge[component]) * sign > 0, name
            seen.add(name)
    assert seen == set(expected)


# --- the bindings ----------------------------------------------------------------------


def test_the_nasal_script_and_the_set_file_carry_the_binding_tables(folder):
    nasal = (folder / "Nasal" / "c208b.nas").read_text(encoding="utf-8")
    for b in ENGINE_CONTROLS + ENGINE_INSTRUMENTS:
        assert f'["{b.flightgear}", [' + ", ".join(f'"{m}"' for m in b.model) + "]]" in nasal, b.flightgear
    aliases = {e.get("alias") for e in _set(folder).find("fdm/jsbsim").iter() if e.get("alias")}
    assert aliases == {b.flightgear for b in ENGINE_CONTROLS}


def test_the_documentation_lists_every_binding():
    text = (REPO / "docs" / "flightgear.md").read_text(encoding="utf-8")
    for b in FLIGHT_CONTROLS + ENGINE_CONTROLS + ENGINE_INSTRUMENTS:
        assert f"`{b.flightgear}`" in text, b.flightgear
        for model in b.model:
            assert f"`{model}`" in text, model


def test_every_model_property_flightgear_is_given_exists_in_the_assembled_model(root, folder):
    """The Nasal tables (at least one candidate each), the flight controls, the dialog, the
    HUD and the animations name only properties the loaded model defines."""
    model = C208B(root)
    for b in ENGINE_CONTROLS + ENGINE_INSTRUMENTS:
        if b.flightgear.endswith("/n1"):
            continue  # only where the model has a gas generator
        assert any(model.has(m) for m in b.model), b
    for b in FLIGHT_CONTROLS:
        assert model.has(b.model[0]), b
    texts = [
        (folder / name).read_text(encoding="utf-8")
        for name in (
            "gui/dialogs/c208b-icing.xml",
            "Huds/c208b-icing.xml",
            "Models/c208b.xml",
            "Nasal/c208b.nas",
        )
    ]
    named = {m for text in texts for m in re.findall(r"/?fdm/jsbsim/([\w/\-\[\]]+)", text)}
    surfaces = ("wing", "tail", "left-wing", "right-wing", "vertical-tail")  # the Nasal's ice_surface
    keys = ("onset-time-sec", "transient-time-sec", "severity-final", "boot-time-sec", "boot-period-sec")
    named |= {f"icing/{s}/{k}" for s in surfaces for k in keys} | {"icing/wing/asymmetric"}
    assert len(named) > 15
    missing = sorted(n for n in named if not model.has(n.rstrip("/")))
    assert not missing, missing


# --- JSBSim 1.3 on the assembled files -----------------------------------------------------


@pytest.mark.parametrize("ice", ["clean", "full"])
def test_the_assembled_files_trim_bit_for_bit_as_the_repositorys(root, assembled, ice):
    """jsbsim 1.3 loads the assembled folder as a JSBSim root's aircraft (it finds the
    systems beside the aircraft file), and its trim is the repository model's exactly."""
    results = []
    for source in (root, REPO):
        model = C208B(source)
        Icing.preset(ice).apply(model)
        results.append(trim(model, default_start()).as_dict())
    assert results[0] == results[1]
    assert assembled.start.as_dict() == trim(C208B(), default_start()).as_dict()


# --- assembling -----------------------------------------------------------------------------


def test_the_models_own_folders_are_never_written(tmp_path):
    copy = tmp_path / "root"
    for sub in ("aircraft", "engine", "systems"):
        shutil.copytree(REPO / sub, copy / sub)
    before = {p: p.read_bytes() for p in copy.rglob("*") if p.is_file()}
    with pytest.raises(OutputError, match="write over the model"):
        assemble(copy / "aircraft", root=copy)
    after = {p: p.read_bytes() for p in copy.rglob("*") if p.is_file()}
    assert after == before


def test_a_folder_pyicing_did_not_write_is_refused(tmp_path):
    (tmp_path / "c208b").mkdir()
    (tmp_path / "c208b" / "notes.txt").write_text("mine", encoding="utf-8")
    with pytest.raises(OutputError, match="not written by pyicing"):
        assemble(tmp_path)
    assert sorted(p.name for p in (tmp_path / "c208b").iterdir()) == ["notes.txt"]


def test_the_command_assembles_and_says_how_to_fly(tmp_path, capsys):
    parser = argparse.ArgumentParser(prog="pyicing")
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["flightgear", "--out", str(tmp_path), "--altitude-ft", "10000"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert f"--fg-aircraft={tmp_path}" in out and "--altitude=10000" in out
    sim = _set(tmp_path / "c208b").find("sim")
    trimmed = trim(C208B(), default_start().with_(altitude_ft=10000.0))
    assert float(sim.findtext("presets/pitch-deg")) == pytest.approx(trimmed.theta_deg, abs=1e-8)
    # Assembling again over its own folder is allowed.
    assert args.func(args) == 0


# --- FlightGear -------------------------------------------------------------------------------


def _missing_flightgear() -> str:
    if not FGFS.is_file() or not FG_ROOT.is_dir():
        return f"FlightGear 2020.3 is not installed ({FGFS}, {FG_ROOT})"
    for tool in ("xvfb-run", "dbus-run-session"):
        if shutil.which(tool) is None:
            return f"{tool} is not installed (apt-get install xvfb xauth dbus)"
    return ""


flightgear = pytest.mark.skipif(bool(_missing_flightgear()), reason=_missing_flightgear() or "FlightGear present")

# What makes it start headless and fast: no sound, scenery download, splash, AI, clouds
# or weather fetch, a small window on Xvfb (full screen only for the screenshot), and
# FlightGear's shaders off (Debian 12's llvmpipe crashes compiling the default ones under
# Xvfb). ISA weather with no wind and a start at 0 N 0 E heading north, where pyicing
# trims (JSBSim's default position: the same gravity and Earth rotation; at Keflavik,
# FlightGear's default, gravity is 0.5 % stronger, 0.04 deg of trim alpha). Frozen until
# the test has looked at the start.
FGFS_OPTIONS = (
    "--disable-sound",
    "--disable-terrasync",
    "--disable-splash-screen",
    "--disable-real-weather-fetch",
    "--disable-clouds",
    "--disable-ai-traffic",
    "--prop:/sim/ai/enabled=false",
    "--prop:/sim/rendering/shaders/quality-level=0",
    "--timeofday=noon",
    "--geometry=320x240",
    "--ignore-autosave",
    "--metar=XXXX 012345Z 00000KT 9999 SKC 15/05 A2992",
    "--wind=0@0",
    "--turbulence=0.0",
    "--lat=0",
    "--lon=0",
    "--heading=0",
    "--enable-freeze",
    "--log-level=info",
)
SPEED_UP = 8  # simulated seconds per real second (JSBSim's step stays 1/120 s)
# The test's speed hold: systems/c208b-pilot.xml's climb pilot, with gains that settle
# the speed in about 40 s instead of the paper pilot's several minutes.
CLIMB_PILOT = {"kp-deg_per_kt": 0.5, "ki-deg_per_kt_sec": 0.1, "kd-deg_per_kt_per_sec": 1.5, "authority-deg": 5.0}
# The screenshot: Xvfb's screen, which the window fills for it (FlightGear's
# toggle-fullscreen: at 1024 x 768 Debian's software renderer draws 4-6 frames a second
# against 30-60 at 320 x 240, too slow to fly the whole test in); the helicopter view (1),
# turned to look at the airplane from ahead and to the right, above it, without the HUD.
SCREEN = (1024, 768)
SCREENSHOT_VIEW = {  # set in this order (the view first: the offsets are the current view's)
    "/sim/current-view/view-number": 1,
    "/sim/current-view/z-offset-m": -22.0,  # the distance (its default, /sim/chase-distance-m, is -30)
    "/sim/current-view/goal-heading-offset-deg": 135.0,
    "/sim/current-view/heading-offset-deg": 135.0,
    "/sim/current-view/goal-pitch-offset-deg": 20.0,
    "/sim/current-view/pitch-offset-deg": 20.0,
    "/sim/hud/visibility[1]": False,
}
SCREENSHOT_NAME = "c208b-in-flight.png"
SCREENSHOT_MAX_BYTES = 400_000  # the copy for the documentation
HOLD_SEC = 60.0
SETTLE_SEC = 75.0
WINDOW_SEC = 15.0
BAD_LOG_LINES = re.compile(
    r"exception|nasal (runtime|parse) error|segmentation fault|could not open file|unknown property|"
    r"no node found|cannot modify angle",
    re.I,
)
SAMPLED = {
    "t": "/fdm/jsbsim/simulation/sim-time-sec",
    "vc": "/fdm/jsbsim/velocities/vc-kts",
    "vt": "/fdm/jsbsim/velocities/vt-fps",
    "alpha": "/fdm/jsbsim/aero/alpha-deg",
    "hdot": "/fdm/jsbsim/velocities/h-dot-fps",
    "p": "/fdm/jsbsim/atmosphere/P-psf",
    "T": "/fdm/jsbsim/atmosphere/T-R",
    "h": "/fdm/jsbsim/position/h-sl-ft",
    "wing": "/fdm/jsbsim/icing/wing/severity",
    "tail": "/fdm/jsbsim/icing/tail/severity",
}


@dataclass(frozen=True)
class Window:
    """The means of a stretch of flight (the end of a phase)."""

    alpha_deg: float
    alpha_spread_deg: float
    vc_kts: float
    vt_fps: float
    pressure_psf: float
    temperature_r: float
    climb_fps: float


def _window(rows: list[dict], seconds: float) -> Window:
    last = [r for r in rows if r["t"] >= rows[-1]["t"] - seconds]
    alphas = [r["alpha"] for r in last]
    return Window(
        alpha_deg=statistics.fmean(alphas),
        alpha_spread_deg=max(alphas) - min(alphas),
        vc_kts=statistics.fmean(r["vc"] for r in last),
        vt_fps=statistics.fmean(r["vt"] for r in last),
        pressure_psf=statistics.fmean(r["p"] for r in last),
        temperature_r=statistics.fmean(r["T"] for r in last),
        climb_fps=statistics.fmean(r["hdot"] for r in last),
    )


def predicted_alpha_deg(window: Window, throttle: float, icing: Icing) -> float:
    """pyicing's trim at FlightGear's air: the power lever held, the calibrated airspeed
    flown, the flight path free; the altitude and temperature offset found so that
    JSBSim's atmosphere has the pressure and temperature FlightGear's had."""
    start = default_start()
    model = C208B()
    icing.apply(model)
    altitude, delta_t = start.altitude_ft, 0.0
    for _ in range(50):
        model.set(P.IC_ALTITUDE, altitude)
        model.set(P.IC_TRUE_AIRSPEED, window.vt_fps)
        model.set(P.DELTA_T, delta_t)
        model.evaluate()
        dt_error = window.temperature_r - model.get("atmosphere/T-R")
        p_error = model.get("atmosphere/P-psf") - window.pressure_psf
        if abs(dt_error) < 1e-9 and abs(p_error) < 1e-9:
            break
        delta_t += dt_error
        altitude += p_error / (model.get("atmosphere/rho-slugs_ft3") * 32.174)  # dP/dh = -rho g
    model.set(P.DELTA_T, delta_t)
    request = TrimRequest(altitude, window.vc_kts, start.weight_lbs, start.cg_fraction, "calibrated", throttle=throttle)
    result = trim(model, request)
    assert model.get("atmosphere/P-psf") == pytest.approx(window.pressure_psf, rel=1e-6)
    assert model.get("atmosphere/T-R") == pytest.approx(window.temperature_r, abs=1e-6)
    assert result.calibrated_airspeed_kts == pytest.approx(window.vc_kts, abs=1e-9)
    return result.alpha_deg


def _frames(client: PropertyClient, n: int) -> None:
    """Wait ``n`` frames at least: the property server answers a request per frame at most."""
    for _ in range(n):
        client.get("/sim/time/elapsed-sec")


def _window_size(client: PropertyClient) -> tuple[int, ...]:
    return tuple(int(v) for v in client.get_many(["/sim/startup/xsize", "/sim/startup/ysize"]))


def _screenshot(client: PropertyClient, timeout_sec: float = 20.0) -> dict:
    """FlightGear's own screenshot of the airplane from outside, the window full screen and
    the simulation frozen meanwhile; then the view, the HUD, the window and the simulation
    as they were. What it wrote and how."""
    deadline = time.monotonic() + timeout_sec

    def wait(what: str, done) -> None:
        while not done():
            if time.monotonic() > deadline:
                raise TimeoutError(what)
            time.sleep(0.05)

    before = client.get("/sim/paths/screenshot-last")
    small = _window_size(client)
    restore = dict(zip(SCREENSHOT_VIEW, client.get_many(list(SCREENSHOT_VIEW)), strict=True))
    client.set("/sim/freeze/master", True)
    for path, value in SCREENSHOT_VIEW.items():
        client.set(path, value)
    shot: dict = {"view": client.get("/sim/current-view/name"), "fullscreen": client.run("toggle-fullscreen")}
    wait("the window did not fill the screen", lambda: _window_size(client) != small)
    shot["window"] = _window_size(client)
    _frames(client, 3)  # drawn at its new size
    shot["command"] = client.run("screen-capture")
    wait("no screenshot written", lambda: client.get("/sim/paths/screenshot-last") != before)
    shot["path"] = Path(client.get("/sim/paths/screenshot-last"))
    png_end = b"IEND\xaeB`\x82"
    wait(f"{shot['path']} not written", lambda: shot["path"].is_file() and shot["path"].read_bytes().endswith(png_end))
    shot["signal"] = client.get("/sim/signals/screenshot")
    client.run("toggle-fullscreen")
    wait("the window did not shrink back", lambda: _window_size(client) == small)
    for path, value in reversed(restore.items()):
        client.set(path, value)
    client.set("/sim/freeze/master", False)
    return shot


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def flying(out: Path, start, request, tmp_path_factory, options: tuple[str, ...] = ()):
    """FlightGear flying the aircraft folder below ``out`` from ``start`` (its altitude and
    calibrated airspeed), headless, frozen until told; yields ``(client, process, record)``,
    ``record`` holding the command, the log's path and the screenshot folder, and, once the
    block has left, the log, the return code and the time it all took. FlightGear is asked to
    exit at the end (the block's ``client.exit()``), else terminated."""
    cache = getattr(request.config, "cache", None)
    home = cache.mkdir("flightgear-home") if cache is not None else tmp_path_factory.mktemp("fg-home")
    port = _free_port()
    command = [
        "dbus-run-session",
        "--",
        "xvfb-run",
        "-a",
        "-s",
        f"-screen 0 {SCREEN[0]}x{SCREEN[1]}x24",
        str(FGFS),
        *fgfs_command(out, start)[1:],
        *FGFS_OPTIONS,
        *options,
        f"--props=socket,bi,60,,{port},tcp",
    ]
    log_path = tmp_path_factory.mktemp("fg-log") / "fgfs.log"
    screenshots = tmp_path_factory.mktemp("fg-screenshots")
    command.append(f"--prop:/sim/paths/screenshot-dir={screenshots}")
    record: dict = {"command": command, "log_path": log_path, "screenshot_dir": screenshots}
    started = time.monotonic()
    with open(log_path, "w", encoding="utf-8") as log:
        process = subprocess.Popen(
            command,
            stdout=log,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            env={**os.environ, "FG_HOME": str(home)},
            start_new_session=True,
        )
        client = None
        try:
            while client is None:
                try:
                    client = PropertyClient(port, timeout_sec=30.0)  # FlightGear starves under load
                except OSError:
                    if process.poll() is not None or time.monotonic() - started > 120:
                        raise RuntimeError(f"FlightGear did not open its property server; see {log_path}") from None
                    time.sleep(0.5)
            client.wait_for("/c208b/ready", lambda v: v in ("1", "true"), timeout_sec=120)
            record["ready_after_sec"] = time.monotonic() - started
            record["started"] = started
            yield client, process, record
        finally:
            if client is not None:
                try:
                    client.close()
                except OSError:
                    pass
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGTERM)
                try:
                    process.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    os.killpg(process.pid, signal.SIGKILL)
                    process.wait()
    record["log"] = log_path.read_text(encoding="utf-8", errors="replace")
    record["returncode"] = process.returncode
    record["total_sec"] = time.monotonic() - started


@pytest.fixture(scope="module")
def flight(assembled, request, tmp_path_factory) -> dict:
    """FlightGear flies the assembled folder once; what the tests check is recorded here.

    The phases, in simulated time (8 times real time): the start, frozen, as FlightGear
    initialized it; 60 s hands off with the controls at the set file's trim; then the
    climb pilot holds 113 KCAS with the elevator, the power lever held, while the ice of
    the paper's case 2 (wing 0.7, tail 0.4, written to /fdm/jsbsim/icing/*/severity-final)
    and then case 1 (1.0 and 1.0, through the dialog's Nasal command) settle for 75 s
    each; last, the controls, the instruments, the dialog and a boot cycle."""
    with flying(assembled.folder.parent, assembled.start, request, tmp_path_factory) as (client, process, record):
        for key in ("/sim/flight-model", "/sim/aero", "/sim/fdm-initialized", "/sim/hud/path[1]"):
            record[key] = client.get(key)
        record["bindings"] = {
            kind: [
                tuple(client.get_many([f"{base}/flightgear", f"{base}/model", f"{base}/ok"]))
                for base in (f"/c208b/bindings/{kind}[{i}]" for i in range(len(table)))
            ]
            for kind, table in (("control", ENGINE_CONTROLS), ("instrument", ENGINE_INSTRUMENTS))
        }
        names = list(SAMPLED)

        def sample() -> dict:
            return dict(zip(names, client.get_floats(list(SAMPLED.values())), strict=True))

        record["start"] = sample()
        throttle = client.get_float("/fdm/jsbsim/fcs/throttle-cmd-norm")
        record["throttle"] = throttle
        client.set("/sim/speed-up", SPEED_UP)
        client.set("/sim/freeze/clock", False)
        client.set("/sim/freeze/master", False)

        def fly(seconds: float) -> list[dict]:
            rows = [sample()]
            while rows[-1]["t"] < rows[0]["t"] + seconds:
                time.sleep(0.05)
                rows.append(sample())
                if process.poll() is not None:
                    raise RuntimeError(f"FlightGear exited; see {record['log_path']}")
            return rows

        record["hold"] = fly(HOLD_SEC)
        for name, value in CLIMB_PILOT.items():
            client.set(f"/fdm/jsbsim/pilot/climb/{name}", value)
        client.set("/fdm/jsbsim/pilot/climb/target-kcas", 113.0)
        client.set("/fdm/jsbsim/pilot/climb/engage", 1)
        client.set("/fdm/jsbsim/icing/wing/severity-final", 0.7)
        client.set("/fdm/jsbsim/icing/tail/severity-final", 0.4)
        record["case2"] = fly(SETTLE_SEC)
        record["nasal_ice"] = client.run("nasal", script="c208b.ice(1.0,1.0,0)")
        record["case1"] = fly(SETTLE_SEC)
        record["flown_after_sec"] = time.monotonic() - record["started"]

        # The airplane in flight, seen from outside (the simulation frozen meanwhile).
        record["screenshot"] = _screenshot(client)
        record["screenshot_sec"] = time.monotonic() - record["started"] - record["flown_after_sec"]

        # The controls and the instruments, the climb pilot off.
        client.set("/fdm/jsbsim/pilot/climb/engage", 0)
        controls = {
            "/controls/flight/elevator": 0.05,
            "/controls/flight/elevator-trim": -0.02,
            "/controls/flight/aileron": 0.1,
            "/controls/flight/rudder": 0.1,
            "/controls/flight/flaps": 0.5,
            "/controls/engines/engine[0]/throttle": 0.5,
            "/controls/engines/engine[0]/propeller-pitch": 0.0,
        }
        for path, value in controls.items():
            client.set(path, value)
        fly(3.0)
        model_inputs = [
            "fcs/elevator-cmd-norm", "fcs/pitch-trim-cmd-norm", "fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm",
            "fcs/flap-cmd-norm", "fcs/throttle-cmd-norm", "fcs/advance-cmd-norm", "powerplant/throttle-norm",
            "powerplant/prop-rpm",
        ]  # fmt: skip
        record["controls"] = dict(
            zip(model_inputs, client.get_floats([f"/fdm/jsbsim/{m}" for m in model_inputs]), strict=True)
        )
        record["instruments"] = {
            b.flightgear: tuple(client.get_many([b.flightgear, model])) for b, (_, model, _) in
            zip(ENGINE_INSTRUMENTS, record["bindings"]["instrument"], strict=True) if model
        }  # fmt: skip

        client.set("/controls/engines/engine[0]/feather", True)
        fly(0.5)
        record["feather"] = client.get_many(
            ["/fdm/jsbsim/fcs/feather-cmd-norm", "/fdm/jsbsim/powerplant/feather/command-norm"]
        )
        client.set("/controls/engines/engine[0]/feather", False)

        # The dialog, and the boots of the wing cycled through its Nasal command.
        record["dialog"] = client.run("dialog-show", dialog_name="c208b-icing")
        before = sample()
        record["boot_command"] = client.run("nasal", script='c208b.boot_cycle("wing")')
        record["boot_time"] = client.get_float("/fdm/jsbsim/icing/wing/boot-time-sec")
        record["boot_read_at"] = sample()["t"]  # FlightGear flew on meanwhile, in real time
        record["boots"] = (before, fly(2.0)[-1])
        # The dialog's "One boot failed": each half-wing its own ice, through Nasal.
        record["halves_command"] = client.run("nasal", script="c208b.ice_halves(1.0,0.3,0)")
        fly(1.0)
        halves = ["icing/wing/asymmetric", "icing/left-wing/severity", "icing/right-wing/severity"]
        halves.append("icing/wing/severity")
        record["halves"] = dict(zip(halves, client.get_floats([f"/fdm/jsbsim/{h}" for h in halves]), strict=True))

        record["crashed"] = client.get("/sim/crashed")
        client.exit()
    return record


@pytest.mark.slow
@flightgear
def test_flightgear_loads_the_aircraft_with_jsbsim_and_its_model(flight):
    assert flight["/sim/flight-model"] == "jsb" and flight["/sim/aero"] == "c208b"
    assert flight["/sim/fdm-initialized"] == "true"
    assert flight["/sim/hud/path[1]"] == "Aircraft/c208b/Huds/c208b-icing.xml"
    assert "Loading aircraft -set file from:" in flight["log"] and "/c208b/c208b-set.xml" in flight["log"]
    assert "  loaded aero." in flight["log"]
    bad = [line for line in flight["log"].splitlines() if BAD_LOG_LINES.search(line)]
    assert not bad, bad[:10]
    assert flight["crashed"] in ("false", "0", "")
    assert flight["returncode"] == 0  # it exited when asked
    assert flight["total_sec"] < 180, flight["total_sec"]


@pytest.mark.slow
@flightgear
def test_the_start_is_pyicings_trim(flight, assembled):
    """The set file's initial condition: pyicing's true airspeed and angle of attack, level.
    FlightGear's own JSBSim trim then succeeds (its power is already balanced), and trims
    alpha to FlightGear's air, within a hundredth of a degree."""
    start = flight["start"]
    assert start["vt"] == pytest.approx(assembled.start.true_airspeed_fps, abs=1e-3)
    assert start["alpha"] == pytest.approx(assembled.start.alpha_deg, abs=0.02)
    assert "Trim Failed" not in flight["log"] and "doesn't appear to be trimmable" not in flight["log"]


@pytest.mark.slow
@flightgear
def test_it_flies_60_s_at_trim_within_5_kn_and_at_pyicings_trim_alpha(flight):
    rows = flight["hold"]
    assert rows[-1]["t"] - rows[0]["t"] >= HOLD_SEC
    worst = max(abs(r["vc"] - 113.0) for r in rows)
    assert worst < 5.0, worst
    window = _window(rows, 20.0)
    predicted = predicted_alpha_deg(window, flight["throttle"], Icing())
    assert abs(window.alpha_deg - predicted) < 0.1, (window, predicted)


@pytest.mark.slow
@flightgear
@pytest.mark.parametrize(("case", "wing", "tail"), [("case2", 0.7, 0.4), ("case1", 1.0, 1.0)])
def test_ice_changes_alpha_at_trim_as_pyicings_trim_predicts(flight, case, wing, tail):
    """After 75 s with the power lever held and the climb pilot holding 113 KCAS, the
    airplane flies a steady descent: a trim at that lever and speed with the flight path
    free, pyicing's TrimRequest(throttle=...). Its alpha, and its change from the clean
    hold, agree with pyicing's within 0.1 deg (measured: 0.016 for case 1, because FlightGear
    flies free and burns about 16 lb of fuel while pyicing trims at the loaded weight; within
    0.002 trimmed at the weight flown)."""
    rows = flight[case]
    assert rows[-1]["wing"] == pytest.approx(wing) and rows[-1]["tail"] == pytest.approx(tail)
    window = _window(rows, WINDOW_SEC)
    assert abs(window.vc_kts - 113.0) < 0.3 and window.alpha_spread_deg < 0.05, window  # settled
    predicted = predicted_alpha_deg(window, flight["throttle"], Icing(wing=wing, tail=tail))
    assert abs(window.alpha_deg - predicted) < 0.1, (window, predicted)
    clean = _window(flight["hold"], 20.0)
    clean_predicted = predicted_alpha_deg(clean, flight["throttle"], Icing())
    change, predicted_change = window.alpha_deg - clean.alpha_deg, predicted - clean_predicted
    assert predicted_change > 0.3 and abs(change - predicted_change) < 0.1, (change, predicted_change)
    if case == "case1":
        assert flight["nasal_ice"]


@pytest.mark.slow
@flightgear
def test_flightgears_controls_reach_the_model(flight):
    """The flight controls through FlightGear's JSBSim interface (the rudder and its trim
    negated), the engine levers through the set file's aliases."""
    c = flight["controls"]
    assert c["fcs/elevator-cmd-norm"] == pytest.approx(0.05)
    assert c["fcs/pitch-trim-cmd-norm"] == pytest.approx(-0.02)
    assert c["fcs/aileron-cmd-norm"] == pytest.approx(0.1)
    assert c["fcs/rudder-cmd-norm"] == pytest.approx(-0.1)
    assert c["fcs/flap-cmd-norm"] == pytest.approx(0.5)
    assert c["fcs/throttle-cmd-norm"] == pytest.approx(0.5) and c["powerplant/throttle-norm"] == pytest.approx(0.5)
    assert c["fcs/advance-cmd-norm"] == pytest.approx(0.0)
    # FlightGear's feather control is a bool; the model reads it as 1 through the alias.
    assert flight["feather"][0] == "true" and float(flight["feather"][1]) == 1.0
    assert c["powerplant/prop-rpm"] == pytest.approx(1600.0, abs=5.0)  # the governor at the lever's 1600 rpm
    assert all(ok == "true" for _, model, ok in flight["bindings"]["control"] if model)


@pytest.mark.slow
@flightgear
def test_the_engine_instruments_show_the_powerplants_properties(flight):
    instruments = flight["instruments"]
    assert {"/engines/engine[0]/rpm", "/engines/engine[0]/torque-ftlb", "/engines/engine[0]/thrust_lb"} <= set(
        instruments
    )
    for path, (shown, model_value) in instruments.items():
        assert shown == model_value and shown != "", path
    assert float(instruments["/engines/engine[0]/rpm"][0]) == pytest.approx(1600.0, abs=5.0)


@pytest.mark.slow
@flightgear
def test_the_icing_dialog_opens_and_its_boot_command_sheds_the_wing_ice(flight):
    assert flight["dialog"] and flight["boot_command"]
    before, after = flight["boots"]
    # The boots fired between the sample before the command and the one after reading their
    # time (two property round trips on a loaded machine can take more than a second).
    assert before["t"] <= flight["boot_time"] <= flight["boot_read_at"]
    # Full wing ice, cycled: 20 % left (boot-residual), rebuilt over 60 s.
    assert before["wing"] == pytest.approx(1.0) and after["wing"] < 0.4
    assert after["tail"] == pytest.approx(1.0)


@pytest.mark.slow
@flightgear
def test_the_dialogs_one_boot_failed_command_ices_each_half_wing_its_own(flight):
    """The halves' channels run at 10 Hz (systems/c208b-icing.xml): one second flown is
    ten frames; the severities are the command's exactly (a step, no ramp), the wing's
    own terms seeing their mean (docs/icing.md)."""
    assert flight["halves_command"]
    halves = flight["halves"]
    assert halves["icing/wing/asymmetric"] == 1.0
    assert halves["icing/left-wing/severity"] == pytest.approx(1.0, abs=1e-9)
    assert halves["icing/right-wing/severity"] == pytest.approx(0.3, abs=1e-9)
    assert halves["icing/wing/severity"] == pytest.approx(0.65, abs=1e-9)


def _sky_distance(pixels: np.ndarray, edge: int = 32) -> np.ndarray:
    """Each pixel's distance (RGB, summed) from the sky: FlightGear's sky and haze change
    only with the height in the picture when the view is not rolled, so a row's sky is the
    median of its two ends, which the airplane at the centre does not reach."""
    ends = np.concatenate([pixels[:, :edge], pixels[:, -edge:]], axis=1)
    return np.abs(pixels - np.median(ends, axis=1, keepdims=True)).sum(axis=2)


@pytest.mark.slow
@flightgear
def test_a_screenshot_shows_the_airplane_in_flight(flight):
    """FlightGear's ``screen-capture``, the window filling Xvfb's screen, the helicopter view:
    a PNG of the screen's size, not blank, the airplane at its centre, taken within 20 s (the
    simulation frozen meanwhile; the window, view and HUD restored before the flight goes on)."""
    shot = flight["screenshot"]
    assert shot["fullscreen"] and shot["command"] and shot["signal"] == "true"
    assert shot["view"] == "Helicopter View"
    path = shot["path"]
    assert path.parent == flight["screenshot_dir"] and path.suffix == ".png"
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    assert struct.unpack(">II", data[16:24]) == SCREEN == shot["window"]
    with Image.open(path) as image:
        pixels = np.asarray(image.convert("RGB"), dtype=float)
    assert pixels.shape == (SCREEN[1], SCREEN[0], 3)
    assert pixels.std() > 10.0  # not blank
    # The airplane: a notable part of the picture's middle ninth is not sky.
    h, w = SCREEN[1], SCREEN[0]
    middle = _sky_distance(pixels)[h // 3 : 2 * h // 3, w // 3 : 2 * w // 3]
    airplane = float((middle > 60.0).mean())
    assert airplane > 0.05, airplane
    assert flight["screenshot_sec"] < 20.0, flight["screenshot_sec"]
    target = os.environ.get("PYICING_SCREENSHOT_DIR")
    if target:
        _copy_screenshot(path, Path(target) / SCREENSHOT_NAME)


def _copy_screenshot(source: Path, target: Path) -> None:
    """The screenshot copied for the documentation: as FlightGear wrote it, or, above
    :data:`SCREENSHOT_MAX_BYTES`, quantized to 256 colours (and halved if still too big)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    if source.stat().st_size <= SCREENSHOT_MAX_BYTES:
        shutil.copyfile(source, target)
        return
    with Image.open(source) as image:
        rgb = image.convert("RGB")
    for scale in (1, 2):
        small = rgb.resize((rgb.width // scale, rgb.height // scale), Image.Resampling.LANCZOS)
        small.quantize(256).save(target, optimize=True)
        if target.stat().st_size <= SCREENSHOT_MAX_BYTES:
            return
    raise AssertionError(f"{target}: {target.stat().st_size} bytes, more than {SCREENSHOT_MAX_BYTES}")


def test_the_hud_shows_the_column_force_and_the_pushovers_axes(folder):
    hud = ElementTree.parse(folder / "Huds" / "c208b-icing.xml").getroot()
    shown = {e.findtext("input/property") for e in hud.iter("label")}
    for prop in (P.COLUMN_FORCE, P.LOAD_FACTOR, P.HINGE_TAIL_ALPHA_DEG):
        assert f"/fdm/jsbsim/{prop}" in shown, prop
