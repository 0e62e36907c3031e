"""What a user installs: imports without side effects, the base install without Dask, the
version, the license and the citation.

Expected values come from the specification: pyproject.toml (name, version, license),
the paper's reference (DOI 10.2514/1.25687, JGCD 30(3), 2007, pp. 722-732) and the
FSF's text of the LGPL 2.1; never from what pyicing prints.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import textwrap
import tomllib
import zipfile
from email.parser import HeaderParser
from importlib import metadata
from pathlib import Path

import pytest
import yaml
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

REPO = Path(__file__).resolve().parent.parent
PROJECT = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"]
DASK_ONLY = {"dask", "distributed", "tornado"}  # Dask and the server it runs on
PAPER_DOI = "10.2514/1.25687"

# Prepended to a subprocess's code: Dask and Tornado cannot be imported, as in a base
# install without the extra (this environment has them, for the Dask tests).
NO_DASK = textwrap.dedent(
    f"""
    import importlib.abc, sys

    BLOCKED = {sorted(DASK_ONLY)!r}

    class _NoDask(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name.partition(".")[0] in BLOCKED:
                raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
            return None

    sys.meta_path.insert(0, _NoDask())
    """
)


def _python(code: str, *args: str, cwd: Path = REPO, timeout: float = 120) -> subprocess.CompletedProcess:
    """``code`` in a fresh interpreter, so no earlier test's imports count."""
    return subprocess.run(
        [sys.executable, "-c", code, *args], capture_output=True, text=True, cwd=cwd, timeout=timeout, check=False
    )


# --- imports -----------------------------------------------------------------------------


def test_importing_pyicing_alone_imports_no_dependency():
    code = textwrap.dedent(
        """
        import json, sys
        before = set(sys.modules)
        import pyicing
        new = sorted({m.partition(".")[0] for m in set(sys.modules) - before} - {"pyicing"})
        print(json.dumps({"pyplot": "matplotlib.pyplot" in sys.modules, "new": new, "version": pyicing.__version__}))
        """
    )
    done = _python(code)
    assert done.returncode == 0, done.stderr
    seen = json.loads(done.stdout)
    assert seen["pyplot"] is False
    heavy = {"matplotlib", "jsbsim", "numpy", "pandas", "scipy", "control", "dask", "distributed", "tqdm"}
    assert not heavy & set(seen["new"]), seen["new"]  # `import pyicing` costs nothing
    assert seen["version"] == PROJECT["version"]


def test_every_module_imports_without_dask_and_keeps_the_matplotlib_backend():
    """Walk the whole package with the Dask extra missing, after choosing a backend: no
    module may need Dask to import, and none may select a backend (a library that calls
    ``matplotlib.use`` or imports pyplot would override a notebook's or a server's)."""
    code = NO_DASK + textwrap.dedent(
        """
        import importlib, json, pkgutil
        import matplotlib
        matplotlib.use("svg")
        import pyicing

        def fail(name):
            raise ImportError(f"cannot import {name}")

        names = []
        for info in pkgutil.walk_packages(pyicing.__path__, "pyicing.", onerror=fail):
            if info.name.endswith(".__main__"):
                continue  # `python -m pyicing`: importing it runs the command line
            importlib.import_module(info.name)
            names.append(info.name)
        print(json.dumps({"backend": matplotlib.get_backend(), "modules": names,
                          "dask": sorted(m for m in sys.modules if m.partition(".")[0] in BLOCKED)}))
        """
    )
    done = _python(code)
    assert done.returncode == 0, done.stderr
    seen = json.loads(done.stdout)
    assert seen["backend"] == "svg"
    assert seen["dask"] == []
    # The walk reached the package's layers, subpackages included (a walk that found
    # nothing would pass the checks above).
    for module in (
        "pyicing.jsbsim.model",
        "pyicing.cli.main",
        "pyicing.studies.runner",
        "pyicing.paper.report.figures",
    ):
        assert module in seen["modules"], seen["modules"]


def test_a_dask_scheduler_without_dask_fails_in_one_line_before_any_work(tmp_path):
    out = tmp_path / "out"
    code = NO_DASK + textwrap.dedent(
        """
        from pyicing.cli.main import main
        from pyicing.studies import grid, run_climb_map
        try:
            run_climb_map(grid(1, 1), sys.argv[1], scheduler="tcp://127.0.0.1:9")
        except ValueError as exc:
            print(exc)
        sys.exit(main(["sweep", "--scheduler", "tcp://127.0.0.1:9", "--wing-steps", "1", "--tail-steps", "1",
                       "--out", sys.argv[1]]))
        """
    )
    done = _python(code, str(out), timeout=60)
    assert done.returncode == 2, done.stderr  # a usage error (pyicing.core.errors.EXIT_USAGE)
    assert "pip install 'pyicing[dask]'" in done.stdout  # the Python call's ValueError
    assert "Traceback" not in done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pyicing sweep: "), done.stderr
    assert "pip install 'pyicing[dask]'" in lines[0]
    assert not out.exists()  # refused before the store, or any point, was made


# --- the wheel ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [sys.executable, "-m", "hatchling", "build", "-t", "wheel", "-d", str(out)],
        cwd=REPO,
        check=True,
        capture_output=True,
        timeout=300,
    )
    (path,) = out.glob("pyicing-*.whl")
    return path


@pytest.fixture(scope="module")
def wheel_metadata(wheel):
    with zipfile.ZipFile(wheel) as archive:
        (name,) = [n for n in archive.namelist() if n.endswith(".dist-info/METADATA")]
        return HeaderParser().parsestr(archive.read(name).decode("utf-8"))


def _extras_needing(requirement: Requirement, extras: list[str]) -> set[str]:
    """The extras under which ``requirement`` is installed ("" for the base install)."""
    if requirement.marker is None:
        return {""}
    return {extra for extra in ["", *extras] if requirement.marker.evaluate({"extra": extra})}


def test_the_base_install_requires_no_dask(wheel_metadata):
    extras = wheel_metadata.get_all("Provides-Extra")
    requirements = [Requirement(r) for r in wheel_metadata.get_all("Requires-Dist")]
    base = [r for r in requirements if "" in _extras_needing(r, extras)]
    assert {canonicalize_name(r.name) for r in base} >= {"jsbsim", "numpy", "matplotlib"}  # the base was read
    assert not [str(r) for r in base if canonicalize_name(r.name) in DASK_ONLY]
    dask = [r for r in requirements if canonicalize_name(r.name) in DASK_ONLY]
    assert dask, "no requirement names Dask: the extra is missing"
    for r in dask:
        assert _extras_needing(r, extras) <= {"dask", "test"}, str(r)
    # The dask extra brings what --scheduler imports (distributed), not only dask's core.
    in_extra = [r for r in dask if "dask" in _extras_needing(r, extras)]
    assert any(canonicalize_name(r.name) == "distributed" or "distributed" in r.extras for r in in_extra), in_extra


def test_nothing_the_base_install_pulls_in_requires_dask(wheel_metadata):
    """The base requirements' own requirements, followed through this environment's
    installed distributions, never reach Dask or Tornado."""
    extras = wheel_metadata.get_all("Provides-Extra")
    todo = [Requirement(r) for r in wheel_metadata.get_all("Requires-Dist")]
    todo = [r for r in todo if "" in _extras_needing(r, extras)]
    seen: dict[str, str] = {}  # name -> the requirement that brought it
    while todo:
        requirement = todo.pop()
        name = canonicalize_name(requirement.name)
        if name in seen:
            continue
        seen[name] = str(requirement)
        try:
            dist = metadata.distribution(name)
        except metadata.PackageNotFoundError:  # not for this platform: nothing to follow
            continue
        wanted = {""} | set(requirement.extras)
        for text in dist.requires or []:
            sub = Requirement(text)
            if sub.marker is None or any(sub.marker.evaluate({"extra": e}) for e in wanted):
                todo.append(sub)
    assert {"numpy", "pillow"} <= set(seen)  # the walk went below the direct requirements
    assert not DASK_ONLY & set(seen), {n: seen[n] for n in DASK_ONLY & set(seen)}


def test_the_wheel_carries_the_version_license_and_license_file(wheel, wheel_metadata):
    assert wheel_metadata["Name"] == PROJECT["name"]
    assert wheel_metadata["Version"] == PROJECT["version"]
    assert wheel_metadata["License-Expression"] == PROJECT["license"] == "LGPL-2.1-or-later"
    assert wheel_metadata.get_all("License-File") == ["LICENSE"]
    with zipfile.ZipFile(wheel) as archive:
        (name,) = [n for n in archive.namelist() if n.endswith(".dist-info/licenses/LICENSE")]
        assert archive.read(name) == (REPO / "LICENSE").read_bytes()


def test_version_attribute_and_command_line_give_pyprojects_version():
    done = subprocess.run(
        [sys.executable, "-m", "pyicing", "--version"], capture_output=True, text=True, timeout=60, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout == f"pyicing {PROJECT['version']}\n"
    import pyicing

    assert pyicing.__version__ == PROJECT["version"]


# --- license, citation, changelog --------------------------------------------------------

# SHA-256 of the FSF's LGPL 2.1 as Debian's base-files ships it
# (/usr/share/common-licenses/LGPL-2.1, the FSF's Franklin Street address).
LGPL_2_1_SHA256 = "dc626520dcd53a22f727af3ee42c770e56c97a64fe3adb063799d8ab032fe551"


def test_license_is_the_lgpl_2_1():
    text = (REPO / "LICENSE").read_text(encoding="utf-8")
    lines = [line.strip() for line in text.splitlines()[:2]]
    assert lines == ["GNU LESSER GENERAL PUBLIC LICENSE", "Version 2.1, February 1999"]
    assert "END OF TERMS AND CONDITIONS" in text
    assert hashlib.sha256(text.encode("utf-8")).hexdigest() == LGPL_2_1_SHA256  # the whole text, unedited


# The keys the Citation File Format 1.2.0 schema allows at the top level.
CFF_KEYS = {
    "abstract", "authors", "cff-version", "commit", "contact", "date-released", "doi", "identifiers",
    "keywords", "license", "license-url", "message", "preferred-citation", "references", "repository",
    "repository-artifact", "repository-code", "title", "type", "url", "version",
}  # fmt: skip


def test_citation_names_the_software_and_the_paper():
    cff = yaml.safe_load((REPO / "CITATION.cff").read_text(encoding="utf-8"))
    assert set(cff) <= CFF_KEYS, set(cff) - CFF_KEYS
    assert {"cff-version", "message", "title", "authors"} <= set(cff)  # the schema's required keys
    assert cff["cff-version"] == "1.2.0"
    assert cff["type"] == "software"
    assert cff["authors"] == [{"name": "pyicing developers"}]
    assert cff["version"] == PROJECT["version"]
    assert cff["license"] == PROJECT["license"]
    cited = [cff.get("preferred-citation"), *cff.get("references", [])]
    (paper,) = [work for work in cited if work and work.get("doi") == PAPER_DOI]
    assert paper["type"] == "article"
    assert paper["title"] == "Prediction of Icing Effects on the Dynamic Response of Light Airplanes"
    assert paper["journal"] == "Journal of Guidance, Control, and Dynamics"
    assert [a["family-names"] for a in paper["authors"]] == ["Lampton", "Valasek"]
    assert (paper["year"], paper["volume"], paper["issue"], paper["start"], paper["end"]) == (2007, 30, 3, 722, 732)


def test_changelog_has_an_unreleased_section_and_one_for_this_version():
    text = (REPO / "CHANGELOG.md").read_text(encoding="utf-8")
    headings = [line for line in text.splitlines() if line.startswith("## ")]
    assert headings[0] == "## Unreleased"
    assert any(h.startswith(f"## {PROJECT['version']} ") for h in headings), headings


def test_the_curated_namespace_is_each_names_own_definition():
    """`from pyicing import trim` is pyicing.flight.trim.trim itself (one home, no copy), and
    the namespace lists only what it can give."""
    import importlib

    import pyicing

    for name, module in pyicing._EXPORTS.items():
        assert getattr(pyicing, name) is getattr(importlib.import_module(module), name), name
        assert name in dir(pyicing) and name in pyicing.__all__
    with pytest.raises(AttributeError, match="no attribute 'tirm'"):
        _ = pyicing.tirm
