"""Generated files of the JSBSim root, and ``pyicing generate`` that writes or checks them.

Two kinds of files below the JSBSim root are generated, never edited by hand:

- ``systems/c208b-icing.xml``, the icing system: one per-surface template
  (``pyicing/templates/c208b-icing/``) filled in for each surface of :data:`SURFACES`
  (the wing-fuselage, the horizontal tail, the two wing halves and the vertical tail),
  the wing halves' channel after them (the wing-fuselage's severity, the mean of the
  halves, and its factors), with the f_ice of the paper's Table 1 and the lateral ones
  read from ``pyicing/data/paper_reference.toml`` (sections ``table1`` and
  ``lateral_ice``), the lateral factors' shares from :mod:`pyicing.paper.lateral`, and
  each per-surface number kept once, with its source;
- each case's script and reset file (:func:`pyicing.paper.cases.case_files`), which hold a
  trim (a few seconds to compute);
- the trim points of Tables 2 and 3 (``aircraft/c208b/reset-table2.xml``,
  ``reset-table3.xml``) and the hand-made scripts flying the Table 3 trim
  (``pyicing/templates/scripts/``: the 60 s climb, the doublet, the icing encounter), whose
  ``<run>`` section gets the trim's loading and controls.

The icing system is generated before the case files are trimmed, so that
:func:`write_files` trims on the system it has just written. The case files are trimmed
on the package's model (:func:`pyicing.core.paths.jsbsim_root`), whatever ``root`` is:
:func:`pyicing.paper.cases.case_files` takes no root.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import re
import string
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from ..core.errors import OutputError
from ..core.outputs import write_text
from ..core.paths import jsbsim_root
from ..flight import script_files
from ..flight.trim import TRIM_AGREEMENT
from . import cases
from .lateral import lateral_factors_text
from .numbers import IcingFactors, LateralIceFactors, Paper
from .numbers import paper as published

ICING_SYSTEM = Path("systems") / "c208b-icing.xml"
_TEMPLATE_DIR = "templates/c208b-icing"

# The derivatives of Table 1 that the aerodynamics of aircraft/c208b/c208b.xml scale (each
# by icing/<surface>/k-<name>), in the order the system lists them; CD is Section VI's
# drag factor, written after them with its own source.
# The factors' names are the fields of the paper's Table 1 (pyicing.paper.numbers.IcingFactors).
F_ICE_NAMES = tuple(f.name for f in dataclasses.fields(IcingFactors))
DRAG = "CD"
TABLE1_DERIVATIVES = tuple(n for n in F_ICE_NAMES if n != DRAG)


# The lateral-directional icing factors (issue 23; section lateral_ice of the TOML).
LATERAL_NAMES = tuple(f.name for f in dataclasses.fields(LateralIceFactors))


@dataclass(frozen=True)
class Surface:
    """The numbers and names that differ between the iced surfaces; the rest of a
    surface's channel is the template. ``delta_alpha_stall_source`` is the source of
    ``delta_alpha_stall_deg``, written next to it in the XML.

    Parameters
    ----------
    name : str
        The property folder, ``icing/<name>/``.
    title : str
        The component's name in the channel's name and banner.
    delta_alpha_stall_deg : float or None
        Reduction of the stall angle of attack with full ice, deg; None for a surface
        whose stall is not modeled (the wing halves, the fin).
    delta_alpha_stall_source : str
        The source of ``delta_alpha_stall_deg``, written next to it in the XML.
    severity_output : str, optional
        The name, below ``icing/<name>/``, of the severity its ramp and boots give
        (default ``"severity"``: the one the aerodynamics see).
    factors : tuple of str, optional
        The derivatives whose factors ``icing/<name>/k-<derivative>`` its channel computes.
    execute : str or None, optional
        A property that switches the channel on (JSBSim's ``execute``): off, it costs
        nothing per step, and the wing halves' channel does not read its output. None
        (default): always on.
    gated : bool, optional
        Run the channel only while its surface can be iced (the gate channel, templates gates.xml): at the
        10 Hz frames (and every trim evaluation) while ``severity-final`` is not 0, or
        once more after it returns to 0 (default False: at every 10 Hz frame).
    """

    name: str  # the property folder, icing/<name>/
    title: str  # the component's name in the channel's name and banner
    delta_alpha_stall_deg: float | None
    delta_alpha_stall_source: str
    severity_output: str = "severity"
    factors: tuple[str, ...] = ()
    execute: str | None = None
    gated: bool = False


SURFACES: tuple[Surface, ...] = (
    # The wing's ramp and boots give its symmetric severity; the wing halves' channel
    # (after the others) makes icing/wing/severity and the wing's factors from it.
    Surface(
        "wing",
        "Wing-fuselage",
        4.0,
        "engineering assumption within the 3-8 deg reported for leading-edge ice shapes "
        "(Lee and Bragg, paper ref. [10]; Bragg, ref. [14]).",
        severity_output="severity-symmetric",
        gated=True,
    ),
    Surface(
        "tail",
        "Horizontal tail",
        6.0,
        "larger than the wing's because the tail's thinner, smaller-chord section collects "
        "relatively more ice (NASA Twin Otter tailplane icing program); engineering assumption.",
        factors=F_ICE_NAMES,
        gated=True,
    ),
    # The halves run only with asymmetric ice, the fin only with a fin severity: the
    # wing halves' channel reads their output only then (and the fin's severity is 0
    # when its final severity is, as its ramp and boots would give). Switched on in
    # flight, a channel gives its first severity at its next 10 Hz frame.
    Surface("left-wing", "Left wing half", None, "", severity_output="severity-own", execute="icing/wing/asymmetric"),
    Surface("right-wing", "Right wing half", None, "", severity_output="severity-own", execute="icing/wing/asymmetric"),
    Surface(
        "vertical-tail",
        "Vertical tail",
        None,
        "",
        severity_output="severity-own",
        execute="icing/vertical-tail/severity-final",
    ),
)


def _template(name: str) -> string.Template:
    text = resources.files("pyicing").joinpath(f"{_TEMPLATE_DIR}/{name}").read_text(encoding="utf-8")
    return string.Template(text)


def _number(value: float) -> str:
    # repr is the shortest text that reads back as the same double, so JSBSim (strtod)
    # loads exactly the TOML's value.
    return repr(float(value))


def icing_system_text(paper: Paper | None = None) -> str:
    """The text of ``systems/c208b-icing.xml``, from the templates, :data:`SURFACES` and ``paper.table1``.

    Parameters
    ----------
    paper : Paper or None
        Paper data whose ``table1`` (the f_ice factors) is written; None for the package's
        ``paper_reference.toml`` (:func:`pyicing.paper.numbers.paper`).

    Returns
    -------
    str
        The XML text of the icing system.
    """
    data = published() if paper is None else paper
    f_ice = data.table1.as_dict()
    lateral = data.lateral_ice.as_dict()
    factor = _template("factor.xml")
    properties = _template("surface-properties.xml")
    channel = _template("surface-channel.xml")
    stall = _template("stall-property.xml")
    table1 = "\n".join(
        f'  <property value="{_number(f_ice[n])}">icing/f-ice/{n}</property>' for n in TABLE1_DERIVATIVES
    )
    lateral_properties = "\n".join(
        f'  <property value="{_number(lateral[n])}">icing/f-ice/{n}</property>' for n in LATERAL_NAMES
    )

    def factors_text(surface: str, names: tuple[str, ...]) -> str:
        if not names:
            return ""
        head = (
            "\n\n    <!-- Factors 1 + severity * f_ice (Eq. 1, 16, 17), one per derivative part this\n"
            "         surface owns (Table 1, the drag of Section VI, the lateral_ice factors). -->\n"
        )
        return head + "".join(factor.substitute(surface=surface, derivative=n) for n in names).rstrip("\n")

    surface_properties, surface_channels = [], []
    for s in SURFACES:
        execute = f"icing/{s.name}/due" if s.gated else s.execute
        fields = {
            "surface": s.name,
            "title": s.title,
            "severity_output": s.severity_output,
            # A gated channel runs at every frame its due flag is up (the 10 Hz frames
            # it is needed in: the gate channel raises it, the clear channel drops it).
            "execrate": "1" if s.gated else "12",
            "execute": "" if execute is None else f' execute="{execute}"',
            "clean_done": _template("clean-done.xml").substitute(surface=s.name).rstrip("\n") if s.gated else "",
        }
        stall_text = ""
        if s.delta_alpha_stall_deg is not None:
            stall_text = stall.substitute(
                surface=s.name,
                delta_alpha_stall_deg=_number(s.delta_alpha_stall_deg),
                delta_alpha_stall_source=s.delta_alpha_stall_source,
            ).rstrip("\n")
        surface_properties.append(properties.substitute(fields, stall_property=stall_text).rstrip("\n"))
        surface_channels.append(channel.substitute(fields, factors=factors_text(s.name, s.factors)).rstrip("\n"))
    halves = _template("wing-halves.xml").substitute(
        factors=factors_text("wing", F_ICE_NAMES) + lateral_factors_text(lateral)
    )
    gated = [s.name for s in SURFACES if s.gated]
    gates = _template("gates.xml").substitute(
        gate_properties="\n".join(f'  <property value="0">icing/{n}/due</property>' for n in [*gated, "halves"]),
        gate_functions="\n".join(_template("gate.xml").substitute(surface=n).rstrip("\n") for n in gated),
    )
    clear = _template("gates-clear.xml").substitute(
        outputs="\n".join(f"      <output>icing/{n}/due</output>" for n in [*gated, "halves"]),
    )
    return _template("system.xml").substitute(
        table1_properties=table1,
        f_ice_CD=_number(f_ice[DRAG]),
        lateral_properties=lateral_properties,
        surface_properties="\n\n".join(surface_properties),
        surface_channels="\n\n".join([gates.rstrip("\n"), *surface_channels, halves.rstrip("\n"), clear.rstrip("\n")]),
    )


TRIM_POINTS = ("table2", "table3")
TRIM_SCRIPTS = ("c208b-table3-60s", "c208b-table3-doublet", "c208b-icing-encounter")  # fly the Table 3 trim


def trim_point_files() -> dict[Path, str]:
    """The reset files of :data:`TRIM_POINTS` and the scripts of :data:`TRIM_SCRIPTS`.

    Each trim point is trimmed on the package's model; the scripts get Table 3's trim.

    Returns
    -------
    dict of pathlib.Path to str
        Each file's text, keyed by its path below the JSBSim root.
    """
    from ..flight.trim import trim
    from ..jsbsim.model import C208B
    from . import conditions

    files: dict[Path, str] = {}
    trims = {}
    for name in TRIM_POINTS:
        request = conditions.condition(name)
        trims[name] = (trim(C208B(), request), request)
        files[Path("aircraft") / "c208b" / f"reset-{name}.xml"] = script_files.trim_reset_text(*trims[name])
    properties = script_files.trim_properties_text(*trims["table3"])
    for name in TRIM_SCRIPTS:
        text = resources.files("pyicing").joinpath(f"templates/scripts/{name}.xml").read_text(encoding="utf-8")
        files[Path("scripts") / f"{name}.xml"] = string.Template(text).substitute(trim_properties=properties)
    return files


def _producers(paper: Paper | None) -> list[tuple[tuple[Path, ...], Callable[[], dict[Path, str]]]]:
    """Each generator with the paths it writes (known without running it, so that a
    check of some files runs only their generators). The icing system comes first."""
    producers: list[tuple[tuple[Path, ...], Callable[[], dict[Path, str]]]] = [
        ((ICING_SYSTEM,), lambda: {ICING_SYSTEM: icing_system_text(paper)})
    ]
    for c in cases.CASES.values():
        paths = (Path("aircraft") / "c208b" / f"{c.reset}.xml", Path(c.script))

        def produce(c: cases.Case = c, paths: tuple[Path, ...] = paths) -> dict[Path, str]:
            files = cases.case_files(c)
            if set(files) != set(paths):  # pyicing.paper.cases renamed its files: say so, never write elsewhere
                got, expected = sorted(map(str, files)), sorted(map(str, paths))
                raise RuntimeError(f"case {c.name} writes {got}, expected {expected}")
            return files

        producers.append((paths, produce))
    trim_paths = (
        *(Path("aircraft") / "c208b" / f"reset-{n}.xml" for n in TRIM_POINTS),
        *(Path("scripts") / f"{n}.xml" for n in TRIM_SCRIPTS),
    )
    producers.append((trim_paths, trim_point_files))
    return producers


def generated_paths() -> list[Path]:
    """Every generated file, as a path below the JSBSim root (nothing is computed).

    Returns
    -------
    list of pathlib.Path
        The paths, in generation order (the icing system first).
    """
    return [p for paths, _ in _producers(None) for p in paths]


def _select(only: Iterable[str | Path] | None) -> set[Path] | None:
    if only is None:
        return None
    known = generated_paths()
    wanted = {Path(p) for p in ([only] if isinstance(only, str | Path) else only)}
    unknown = sorted(str(p) for p in wanted - set(known))
    if unknown:
        raise ValueError(f"not generated files: {unknown}; generated: {[str(p) for p in known]}")
    return wanted


def generated_files(
    root: Path | str | None = None, only: Iterable[str | Path] | None = None, paper: Paper | None = None
) -> dict[Path, str]:
    """The text of every generated file (or of those in ``only``), keyed by its path below the JSBSim root.

    The texts do not depend on ``root`` (the cases are trimmed on the package's model).

    Parameters
    ----------
    root : pathlib.Path or str or None
        The JSBSim root; None for the package's own (:func:`pyicing.core.paths.jsbsim_root`).
        It is checked to be a directory (ValueError if not).
    only : iterable of str or pathlib.Path, or str or pathlib.Path, or None
        Generated files to restrict to, as paths below the JSBSim root (only their
        generators run); None for all. A path that is not generated is a ValueError.
    paper : Paper or None
        Paper data replacing the package's (its ``table1``) for the icing system; None
        for the package's ``paper_reference.toml``.

    Returns
    -------
    dict of pathlib.Path to str
        Each file's text, keyed by its path below the JSBSim root, in generation order.
    """
    _root(root)
    wanted = _select(only)
    out: dict[Path, str] = {}
    for paths, produce in _producers(paper):
        if wanted is None or wanted & set(paths):
            out.update({p: t for p, t in produce().items() if wanted is None or p in wanted})
    return out


def _root(root: Path | str | None) -> Path:
    path = Path(root) if root is not None else jsbsim_root()
    if not path.is_dir():
        raise ValueError(f"root {path}: not a directory (a JSBSim root holds aircraft/, engine/, systems/, scripts/)")
    return path


# A decimal number in a generated file's text (in a value, a comment or a name alike).
_NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def _last_place(token: str) -> float:
    """One unit in the last decimal place ``token`` is written to (0.0581: 1e-4)."""
    mantissa, _, exponent = token.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 10.0 ** (int(exponent or 0) - decimals)


def trim_text_difference(committed: str, generated: str, agreement: float = TRIM_AGREEMENT) -> str | None:
    """Where two texts of a file that holds a trim differ beyond what the trim means, or None if they agree.

    They agree with the same text between the numbers, and each number within
    ``agreement`` of the other, plus one unit in the last place of the coarser (two
    roundings of values within ``agreement`` differ by up to that: a comment's ``0.0581``
    against ``0.0582``). The trim's last bits differ between machines, so such files are
    compared as numbers, never as text to the bit.

    Parameters
    ----------
    committed : str
        The file's text as it is.
    generated : str
        The text the generator writes.
    agreement : float
        Allowed difference of two numbers (before the last-place unit);
        :data:`pyicing.flight.trim.TRIM_AGREEMENT` by default.

    Returns
    -------
    str or None
        The first difference (its line and what differs), or None if the texts agree.
    """
    a_parts, b_parts = _NUMBER.split(committed), _NUMBER.split(generated)
    if a_parts != b_parts:
        lines = zip(committed.splitlines(), generated.splitlines(), strict=False)
        line = next((i for i, (x, y) in enumerate(lines, 1) if _NUMBER.split(x) != _NUMBER.split(y)), None)
        where = f"line {line}" if line is not None else "the line count"
        return f"{where}: the text differs, not only its numbers"
    for a, b in zip(_NUMBER.finditer(committed), _NUMBER.finditer(generated), strict=True):
        x, y = float(a.group()), float(b.group())
        allowed = agreement + max(_last_place(a.group()), _last_place(b.group()))
        if not (math.isfinite(x) and math.isfinite(y) and abs(x - y) <= allowed):
            line = committed.count("\n", 0, a.start()) + 1
            return (
                f"line {line}: {a.group()} against {b.group()} generated here, "
                f"{abs(x - y):.3g} apart (they may differ by {allowed:.3g})"
            )
    return None


def _difference(rel: Path, path: Path, text: str) -> str | None:
    """Why the file at ``path`` is not what the generator writes (None: it is current).
    The icing system holds data and is compared to the byte; a file holding a trim is
    compared as :func:`trim_text_difference` does."""
    if not path.is_file():
        return "missing"
    data = path.read_bytes()
    if data == text.encode("utf-8"):
        return None
    if rel == ICING_SYSTEM:
        return "differs from what the generator writes"
    try:
        committed = data.decode("utf-8")
    except UnicodeDecodeError:
        return "not UTF-8 text"
    if "\r" in committed:  # Bytes, not text: a file with other line endings is stale too.
        return "has other line endings"
    return trim_text_difference(committed, text)


def _is_current(rel: Path, path: Path, text: str) -> bool:
    return _difference(rel, path, text) is None


def stale_files(
    root: Path | str | None = None, only: Iterable[str | Path] | None = None, paper: Paper | None = None
) -> list[Path]:
    """The generated files below ``root`` that are missing or differ from what the generator writes.

    A file holding a trim is current when its numbers agree within the trim's precision
    (:func:`trim_text_difference`), the icing system when it is the same to the byte.

    Parameters
    ----------
    root : pathlib.Path or str or None
        The JSBSim root; None for the package's own (:func:`pyicing.core.paths.jsbsim_root`).
        It is checked to be a directory (ValueError if not).
    only : iterable of str or pathlib.Path, or str or pathlib.Path, or None
        Generated files to restrict to, as paths below the JSBSim root (only their
        generators run); None for all. A path that is not generated is a ValueError.
    paper : Paper or None
        Paper data replacing the package's (its ``table1``) for the icing system; None
        for the package's ``paper_reference.toml``.

    Returns
    -------
    list of pathlib.Path
        The stale files, as paths relative to the root, in generation order.
    """
    return list(stale_file_reasons(root, only, paper))


def stale_file_reasons(
    root: Path | str | None = None, only: Iterable[str | Path] | None = None, paper: Paper | None = None
) -> dict[Path, str]:
    """:func:`stale_files` with the reason each is stale (missing, or its first difference).

    Parameters
    ----------
    root : pathlib.Path or str or None
        The JSBSim root; None for the package's own (:func:`pyicing.core.paths.jsbsim_root`).
        It is checked to be a directory (ValueError if not).
    only : iterable of str or pathlib.Path, or str or pathlib.Path, or None
        Generated files to restrict to, as paths below the JSBSim root (only their
        generators run); None for all. A path that is not generated is a ValueError.
    paper : Paper or None
        Paper data replacing the package's (its ``table1``) for the icing system; None
        for the package's ``paper_reference.toml``.

    Returns
    -------
    dict of pathlib.Path to str
        Each stale file (relative to the root, in generation order) and why it is stale.
    """
    base = _root(root)
    reasons = {}
    for rel, text in generated_files(base, only, paper).items():
        reason = _difference(rel, base / rel, text)
        if reason is not None:
            reasons[rel] = reason
    return reasons


def _check_writable(base: Path, rel: Path) -> None:
    """Raise :class:`OutputError` if ``base / rel`` cannot be a file: a folder on its
    path is a file, or the path is a folder."""
    target = base / rel
    for parent in reversed((target.parent, *target.parent.parents)):
        if parent.exists() and not parent.is_dir():
            raise OutputError(f"cannot write {rel}: {parent} is not a directory")
    if target.is_dir():
        raise OutputError(f"cannot write {rel}: {target} is a directory")


def write_files(
    root: Path | str | None = None, only: Iterable[str | Path] | None = None, paper: Paper | None = None
) -> list[Path]:
    """Write the stale generated files below ``root`` and return them; current files are left untouched.

    Each file is written to a temporary name, then moved into place. Each generator
    writes before the next runs, so the cases are trimmed on the icing system just written
    when ``root`` is the package's JSBSim root. Every generated path is checked to be
    writable (:class:`OutputError` if not) before anything is written.

    Parameters
    ----------
    root : pathlib.Path or str or None
        The JSBSim root; None for the package's own (:func:`pyicing.core.paths.jsbsim_root`).
        It is checked to be a directory (ValueError if not).
    only : iterable of str or pathlib.Path, or str or pathlib.Path, or None
        Generated files to restrict to, as paths below the JSBSim root (only their
        generators run); None for all. A path that is not generated is a ValueError.
    paper : Paper or None
        Paper data replacing the package's (its ``table1``) for the icing system; None
        for the package's ``paper_reference.toml``.

    Returns
    -------
    list of pathlib.Path
        The files written, relative to the root, in generation order.
    """
    base = _root(root)
    wanted = _select(only)
    for rel in generated_paths():
        _check_writable(base, rel)
    written = []
    for paths, produce in _producers(paper):
        if wanted is not None and not wanted & set(paths):
            continue
        for rel, text in produce().items():
            if (wanted is None or rel in wanted) and not _is_current(rel, base / rel, text):
                write_text(base / rel, text)
                written.append(rel)
    return written


def _cmd_generate(args: argparse.Namespace) -> int:
    root = _root(args.root)
    if args.check:
        stale = stale_file_reasons(root)
        for rel, reason in stale.items():
            print(rel.as_posix())
            print(f"pyicing generate: {rel.as_posix()}: {reason}", file=sys.stderr)
        if stale:
            message = f"{len(stale)} generated file(s) stale below {root}; run pyicing generate"
            print(f"pyicing generate: {message}", file=sys.stderr)
            return 1
        print(f"pyicing generate: every generated file below {root} is current", file=sys.stderr)
        return 0
    for rel in write_files(root):
        print(f"wrote {rel.as_posix()}")
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``pyicing generate`` to the command line's subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The subparsers of the ``pyicing`` parser.
    """
    p = subparsers.add_parser(
        "generate",
        help="write the generated model files (icing system, case scripts and reset files), or check them",
        description=(
            "Write the generated files of the JSBSim root that are stale: systems/c208b-icing.xml "
            "(from pyicing/templates/c208b-icing and Table 1 of pyicing/data/paper_reference.toml) "
            "and each case's script and reset file (trimmed: a few seconds). With --check, write nothing, "
            "print each stale file and exit 1 if there is any."
        ),
    )
    p.add_argument("--check", action="store_true", help="write nothing; print the stale files; exit 1 if any")
    p.add_argument("--root", metavar="DIR", help="the JSBSim root (default: pyicing's own)")
    p.set_defaults(func=_cmd_generate)
