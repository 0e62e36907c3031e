"""The API reference builds from the docstrings with no warning, and documents the public
modules by name (docs/api/, Sphinx with autodoc and napoleon)."""

from __future__ import annotations

import html as html_lib
import importlib
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # a full Sphinx build, about 8 s
REPO = Path(__file__).resolve().parent.parent
SOURCE = REPO / "docs" / "api"
# The public modules the reference must cover (the user-facing API, and the exceptions users catch).
PUBLIC = (
    "jsbsim.model", "flight.icing", "flight.trim", "flight.linearize", "flight.modal",
    "paper.reference", "paper.conditions", "paper.numbers", "jsbsim.columns", "flight.inputs",
    "flight.script_files", "paper.cases", "flight.simulate", "jsbsim.runs", "jsbsim.envelope",
    "jsbsim.properties", "core.units", "paper.metrics", "paper.lti", "studies", "paper.report",
    "core.errors",
)  # fmt: skip


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    """The HTML build (fresh, in its own process), warnings as errors but every page built."""
    out = tmp_path_factory.mktemp("api")
    warnings = out / "warnings.txt"
    command = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-E", "-q", "-b", "html"]
    command += ["-d", str(out / "doctrees"), "-w", str(warnings), str(SOURCE), str(out / "html")]
    done = subprocess.run(
        command,
        capture_output=True,
        text=True,
        cwd=REPO,
        timeout=300,
        check=False,
    )
    return done, warnings.read_text(encoding="utf-8") if warnings.exists() else "", out / "html"


def _page(html: Path, module: str) -> str:
    return (html / f"pyicing.{module}.html").read_text(encoding="utf-8")


def _plain(page: str) -> str:
    """A page's text: tags dropped, entities decoded, white space collapsed."""
    return re.sub(r"\s+", " ", html_lib.unescape(re.sub(r"<[^>]+>", "", page)))


def test_the_reference_builds_without_a_warning(build):
    done, warnings, _ = build
    assert done.returncode == 0 and not warnings.strip(), warnings or done.stderr


@pytest.mark.parametrize("module", PUBLIC)
def test_each_public_module_has_a_page_with_its_docstring(build, module):
    _, _, html = build
    text = _page(html, module)
    assert f'id="module-pyicing.{module}"' in text  # autodoc imported the module
    # The module docstring's first words are on its page.
    first = importlib.import_module(f"pyicing.{module}").__doc__.split()[:3]
    assert " ".join(first).replace("`", "") in _plain(text)


def test_the_index_links_every_module_page_and_gives_pyprojects_version(build):
    _, _, html = build
    index = (html / "index.html").read_text(encoding="utf-8")
    for module in PUBLIC:
        assert f'href="pyicing.{module}.html"' in index, module
    version = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"]["version"]
    assert f"pyicing {version} API reference" in index
    # How to build it, the same command as on the Markdown page.
    command = "python -m sphinx -W --keep-going -b html docs/api build/api"
    assert command in _plain(index)
    assert command in (REPO / "docs" / "api.md").read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("module", "anchor"),
    [
        ("flight.trim", "pyicing.flight.trim.TrimRequest"),
        ("flight.trim", "pyicing.flight.trim.trim"),
        ("jsbsim.model", "pyicing.jsbsim.model.check_write"),
        ("jsbsim.model", "pyicing.jsbsim.model.C208B.check_write"),
        ("flight.icing", "pyicing.flight.icing.Icing"),
        ("studies", "pyicing.studies.run_study"),
        ("paper.report", "pyicing.paper.report.write_report"),
        ("core.errors", "pyicing.core.errors.PyicingError"),
    ],
)
def test_the_api_is_documented_by_name(build, module, anchor):
    _, _, html = build
    assert f'id="{anchor}"' in _page(html, module)


def test_numpydoc_sections_are_rendered(build):
    """napoleon turns a numpydoc Parameters section into a field list, not a heading."""
    _, _, html = build
    text = _page(html, "studies")
    start = text.index('id="pyicing.studies.run_study"')
    entry = text[start : text.index("</dl>", start)]
    assert "Parameters" in entry and "max_new_points" in entry
    assert "----------" not in entry
