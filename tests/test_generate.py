"""Generated files (pyicing.paper.generate): the icing system from its template and Table 1."""

from __future__ import annotations

import argparse
import re
import shutil
import tomllib
from pathlib import Path

import pytest
from conftest import REPO
from lxml import etree

from pyicing.core.errors import OutputError
from pyicing.paper import generate
from pyicing.paper.generate import (
    F_ICE_NAMES,
    ICING_SYSTEM,
    generated_files,
    icing_system_text,
    stale_files,
    write_files,
)
from pyicing.paper.numbers import parse_paper, reference_text


def _with_table1_value(text: str, name: str, value: float) -> str:
    """The TOML text with ``name = ...`` of its [table1] section (only) set to ``value``."""
    start = text.index("\n[table1]\n")
    end = text.index("\n[", start + 1)
    section, n = re.subn(rf"^{name} = [^\n]*$", f"{name} = {value!r}", text[start:end], flags=re.M)
    assert n == 1, name
    return text[:start] + section + text[end:]


def _defaults(text: str) -> dict[str, float]:
    """Every ``<property value=...>`` default of a system's XML, by property name."""
    root = etree.fromstring(text.encode())
    return {p.text.strip(): float(p.get("value")) for p in root.iter("property") if p.get("value") is not None}


def _run_cli(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="pyicing")
    generate.register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return args.func(args)


@pytest.fixture
def root_copy(tmp_path: Path) -> Path:
    for sub in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO / sub, tmp_path / sub)
    return tmp_path


def test_committed_icing_system_is_what_the_generator_writes():
    """Regenerate with `pyicing generate` (or pyicing.paper.generate.write_files())."""
    assert (REPO / ICING_SYSTEM).read_bytes() == icing_system_text().encode("utf-8")
    assert stale_files(REPO, only=[ICING_SYSTEM]) == []


def test_f_ice_defaults_are_the_papers_table1():
    # Independent of the generator's code: the TOML read with tomllib, the XML with lxml.
    table1 = tomllib.loads(reference_text())["table1"]
    defaults = _defaults((REPO / ICING_SYSTEM).read_text(encoding="utf-8"))
    assert {n: defaults[f"icing/f-ice/{n}"] for n in table1} == table1
    assert set(table1) == set(F_ICE_NAMES)


def test_system_defines_every_icing_property_the_aerodynamics_read():
    # A factor the aerodynamics read but the system does not define would be created by
    # JSBSim as 0 and silently zero that derivative.
    aircraft = etree.parse(str(REPO / "aircraft" / "c208b" / "c208b.xml"))
    read = {p.text.strip() for p in aircraft.iter("property") if (p.text or "").strip().startswith("icing/")}
    system = etree.fromstring(icing_system_text().encode())
    defined = {f.get("name") for f in system.iter("fcs_function")} | set(_defaults(icing_system_text()))
    assert read, "the aerodynamics read no icing property"
    assert read <= defined, sorted(read - defined)
    # Both surfaces, every derivative of Table 1 and the drag.
    assert {f"icing/{s}/k-{n}" for s in ("wing", "tail") for n in F_ICE_NAMES} <= defined


@pytest.mark.parametrize("name", F_ICE_NAMES)
def test_an_f_ice_of_the_toml_changes_exactly_its_default(name):
    new_value = 0.123456789  # in no row of Table 1, and its repr differs from each
    paper = parse_paper(_with_table1_value(reference_text(), name, new_value))
    before = icing_system_text().splitlines()
    after = icing_system_text(paper).splitlines()
    assert len(after) == len(before)
    changed = [i for i, (a, b) in enumerate(zip(before, after, strict=True)) if a != b]
    assert len(changed) == 1
    assert after[changed[0]].strip() == f'<property value="{new_value!r}">icing/f-ice/{name}</property>'
    assert _defaults("\n".join(after))[f"icing/f-ice/{name}"] == new_value


def test_stale_files_finds_a_changed_file_and_check_names_it(root_copy, capsys):
    reset = Path("aircraft") / "c208b" / "reset-case1-iced.xml"
    assert reset in generate.generated_paths()
    assert _run_cli(["generate", "--check", "--root", str(root_copy)]) == 0
    assert capsys.readouterr().out == ""

    system = root_copy / ICING_SYSTEM
    system.write_text(system.read_text(encoding="utf-8").replace('value="0.2"', 'value="0.25"', 1), encoding="utf-8")
    (root_copy / reset).write_text((root_copy / reset).read_text(encoding="utf-8") + "\n", encoding="utf-8")
    assert stale_files(root_copy) == [ICING_SYSTEM, reset]
    assert stale_files(root_copy, only=[ICING_SYSTEM]) == [ICING_SYSTEM]
    assert _run_cli(["generate", "--check", "--root", str(root_copy)]) == 1
    out, err = capsys.readouterr()
    assert out.splitlines() == [ICING_SYSTEM.as_posix(), reset.as_posix()]
    assert "2 generated file(s) stale" in err
    assert system.read_text(encoding="utf-8").count('value="0.25"') == 1  # --check wrote nothing

    assert _run_cli(["generate", "--root", str(root_copy)]) == 0
    assert capsys.readouterr().out.splitlines() == [f"wrote {ICING_SYSTEM.as_posix()}", f"wrote {reset.as_posix()}"]
    assert system.read_bytes() == (REPO / ICING_SYSTEM).read_bytes()
    assert stale_files(root_copy) == []
    assert write_files(root_copy) == []  # current files are not rewritten
    assert not list(root_copy.rglob("*.tmp"))


def test_write_files_creates_a_missing_file(tmp_path):
    assert write_files(tmp_path, only=[ICING_SYSTEM]) == [ICING_SYSTEM]
    assert (tmp_path / ICING_SYSTEM).read_bytes() == icing_system_text().encode("utf-8")
    assert [p.name for p in (tmp_path / "systems").iterdir()] == [ICING_SYSTEM.name]


def test_write_under_a_regular_file_raises_before_writing(tmp_path):
    (tmp_path / "systems").write_text("not a folder", encoding="utf-8")
    with pytest.raises(OutputError, match="systems is not a directory"):
        write_files(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["systems"]  # no other folder or file made


def _table1_edited(edit) -> str:
    """The package's TOML text with its [table1] section's lines passed through ``edit``."""
    text = reference_text()
    start = text.index("\n[table1]\n") + len("\n[table1]\n")
    end = text.index("\n\n", start)
    return text[:start] + "\n".join(edit(text[start:end].splitlines())) + text[end:]


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda lines: [ln for ln in lines if not ln.startswith("Cmq ")], r"\[table1\]: .*missing keys \['Cmq'\]"),
        (lambda lines: [*lines, "Cnbeta = 0.1"], r"\[table1\]: unknown keys \['Cnbeta'\]"),
        (
            lambda lines: [ln if not ln.startswith("CD ") else "CD = nan" for ln in lines],
            r"\[table1\] CD = nan: must be",
        ),
        (lambda lines: [ln if not ln.startswith("CZq ") else 'CZq = "-0.014"' for ln in lines], r"CZq = '-0.014'"),
    ],
)
def test_bad_paper_data_is_one_line_naming_it(edit, match):
    with pytest.raises(ValueError, match=match) as info:
        parse_paper(_table1_edited(edit))
    assert "\n" not in str(info.value)


def test_a_missing_paper_table_is_one_line_naming_it():
    text = reference_text().replace("\n[table1]\n", "\n[table_one]\n")
    with pytest.raises(ValueError, match=r"tables .*'table_one'.*expected .*'table1'") as info:
        parse_paper(text)
    assert "\n" not in str(info.value)


def test_bad_root_or_file_is_refused(tmp_path):
    with pytest.raises(ValueError, match="not a directory"):
        generated_files(tmp_path / "absent")
    with pytest.raises(ValueError, match=r"not generated files: \['systems/c208b-pilot.xml'\]"):
        stale_files(REPO, only=["systems/c208b-pilot.xml"])
    with pytest.raises(ValueError, match="not a directory"):
        _run_cli(["generate", "--check", "--root", str(tmp_path / "absent")])


def test_the_trim_points_and_the_scripts_flying_them_are_generated_and_current():
    """reset-table2/3.xml and the three scripts flying the Table 3 trim come from one trim
    each: the committed files are what the generator writes, and the scripts' controls are
    the reset file's trim (read back from the files, not from the generator)."""
    paths = [
        Path("aircraft/c208b/reset-table2.xml"),
        Path("aircraft/c208b/reset-table3.xml"),
        Path("scripts/c208b-table3-60s.xml"),
        Path("scripts/c208b-table3-doublet.xml"),
        Path("scripts/c208b-icing-encounter.xml"),
    ]
    assert set(paths) <= set(generate.generated_paths())
    assert generate.stale_files(REPO, only=paths) == []
    controls = set()
    for name in ("c208b-table3-60s", "c208b-table3-doublet", "c208b-icing-encounter"):
        run = etree.parse(str(REPO / "scripts" / f"{name}.xml")).find("run")
        values = {p.text.strip(): p.get("value") for p in run.findall("property")}
        controls.add((values["fcs/elevator-cmd-norm"], values["fcs/throttle-cmd-norm"]))
    assert len(controls) == 1  # one trim, written once per script
