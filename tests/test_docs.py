"""The README and docs/ hold to the tree: links resolve, the README's test command is CI's,
nothing points outside the repository, the README stays a front page and its example runs."""

from __future__ import annotations

import pathlib
import re
import subprocess
import sys
import unicodedata

import pytest

REPO = pathlib.Path(__file__).resolve().parent.parent
README = REPO / "README.md"
PAGES = [README, *sorted((REPO / "docs").glob("*.md"))]

_FENCE = re.compile(r"^(```|~~~).*?^\1[^\n]*$", re.S | re.M)
_INLINE_CODE = re.compile(r"`[^`\n]*`")
_LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def _prose(text: str) -> str:
    """Text without code blocks and inline code, where a bracket is not a link."""
    return _INLINE_CODE.sub("", _FENCE.sub("", text))


def _slug(heading: str) -> str:
    """GitHub's anchor for a heading: lower case, markup and punctuation dropped, spaces to
    hyphens (hyphens and underscores kept)."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link keeps its text
    text = text.replace("`", "").replace("*", "").strip().lower()
    kept = []
    for ch in text:
        if ch in " -_" or unicodedata.category(ch)[0] in "LN":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def anchors(path: pathlib.Path) -> set[str]:
    """Every heading anchor of a Markdown file, duplicates numbered -1, -2 as GitHub does."""
    seen: dict[str, int] = {}
    out = set()
    for line in _FENCE.sub("", path.read_text(encoding="utf-8")).splitlines():
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        slug = _slug(m.group(1))
        n = seen.get(slug, 0)
        out.add(slug if n == 0 else f"{slug}-{n}")
        seen[slug] = n + 1
    return out


def relative_links(path: pathlib.Path) -> list[str]:
    return [t for t in _LINK.findall(_prose(path.read_text(encoding="utf-8"))) if not re.match(r"[a-z]+:", t)]


def test_slug_follows_github():
    # Expected anchors written by hand from GitHub's rule (lower case, punctuation and
    # backticks dropped, each space a hyphen), so a wrong slug function fails here.
    assert _slug("The paper's maneuvers, the LTI reference and `pyicing reproduce`") == (
        "the-papers-maneuvers-the-lti-reference-and-pyicing-reproduce"
    )
    assert _slug("Choices where the paper is silent or inconsistent") == (
        "choices-where-the-paper-is-silent-or-inconsistent"
    )
    assert _slug("What `pyicing reproduce` writes") == "what-pyicing-reproduce-writes"
    assert _slug("Powerplant: PT6A-114A and McCauley propeller (`engine/pt6a-114a.xml`)") == (
        "powerplant-pt6a-114a-and-mccauley-propeller-enginept6a-114axml"
    )


def test_pages_exist():
    # The README links every page; a page list of one would make the link test trivially pass.
    assert len(PAGES) >= 10


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(REPO).as_posix())
def test_relative_links_resolve(page: pathlib.Path):
    broken = []
    for target in relative_links(page):
        file_part, _, anchor = target.partition("#")
        dest = (page.parent / file_part).resolve() if file_part else page
        if not dest.exists():
            broken.append(f"{target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            broken.append(f"{target}: no heading with anchor #{anchor}")
    assert not broken, f"{page.name}: " + "; ".join(broken)


def test_readme_links_every_docs_page():
    linked = {(README.parent / t.partition("#")[0]).resolve() for t in relative_links(README)}
    missing = [p.name for p in PAGES[1:] if p.resolve() not in linked]
    assert not missing, f"README does not link {missing}"


def _readme_commands() -> list[str]:
    lines = README.read_text(encoding="utf-8").splitlines()
    return [line.strip() for line in lines if line.startswith("    python3 -m venv")]


def test_readme_opens_with_the_two_commands():
    # Byte for byte the commands users and CI copy; any edit must be deliberate.
    assert _readme_commands()[:2] == [
        "python3 -m venv .venv && . .venv/bin/activate && pip install . && pyicing reproduce --out out",
        "python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[test]' && python -m pytest",
    ]


def test_ci_runs_the_readme_test_command():
    ci = (REPO / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    commands = [line for line in ci if line.strip() and not line.startswith("#") and line.startswith("python3 ")]
    assert commands == [_readme_commands()[1]]


_SUITE_TIME = re.compile(r"about (\d+(?:\.\d+)?) minutes on (?:a )?2[- ]cores?")


def test_readme_and_testing_md_state_the_same_suite_time():
    """One measured time, said twice: the README's test command and docs/testing.md."""
    readme = _SUITE_TIME.findall(README.read_text(encoding="utf-8"))
    testing = _SUITE_TIME.findall((REPO / "docs" / "testing.md").read_text(encoding="utf-8"))
    assert readme and testing and readme[0] == testing[0], (readme, testing)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(REPO).as_posix())
def test_no_reference_outside_the_repository(page: pathlib.Path):
    text = page.read_text(encoding="utf-8")
    hits = [m.group(0) for m in re.finditer(r"\S*shared/\S*", text)]
    assert not hits, f"{page.name} refers outside the repository: {hits}"


def test_readme_is_a_front_page():
    assert len(README.read_text(encoding="utf-8").splitlines()) < 200


@pytest.mark.slow
def test_readme_python_example_runs():
    blocks = re.findall(r"^```python\n(.*?)^```", README.read_text(encoding="utf-8"), re.S | re.M)
    assert len(blocks) == 1
    # A fresh interpreter, as a reader would run it; the example prints the iced alpha
    # change and the short-period mode.
    done = subprocess.run([sys.executable, "-c", blocks[0]], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert done.returncode == 0, done.stderr
    assert "alpha +" in done.stdout and "short_period" in done.stdout
