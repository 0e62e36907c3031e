"""docs/architecture.md's package diagram is the rule the imports follow.

The diagram is read from the page itself (its one home): each row is a layer, top to
bottom, of modules named by their path in the package (``flight/trim``). A module may
import from any layer below its own and, within its layer, only from a module listed
before it; a subpackage written with a trailing slash (``studies/``, ``paper/report/``)
counts as one node, free inside. Imports inside functions count too. Every module of the
package must be in the diagram, so a new one is placed, not slipped in.
"""

from __future__ import annotations

import ast
import re

import pytest
from conftest import REPO

PACKAGE = REPO / "pyicing"


def _module_of(path, package=PACKAGE) -> list[str]:
    """A file's module as parts below the package (``flight/trim.py``: ["flight", "trim"])."""
    parts = list(path.relative_to(package).with_suffix("").parts)
    return parts[:-1] if parts[-1] == "__init__" else parts


def _free_packages(package=PACKAGE, text: str | None = None) -> set[str]:
    """The subpackages the diagram places whole (written with a trailing "/": free inside)."""
    block = _block(text if text is not None else (REPO / "docs" / "architecture.md").read_text(encoding="utf-8"))
    tokens = {t for line in block.splitlines() if line and not line[0].isspace() for t in line.split()}
    return {t.rstrip("/") for t in tokens if t.endswith("/") and (package / t / "__init__.py").is_file()}


def _node(parts: list[str], free: set[str]) -> str | None:
    """The diagram's node of a module: its free subpackage, else its path (``flight/trim``);
    None for the package itself or a room's ``__init__``."""
    for n in range(len(parts), 0, -1):
        if "/".join(parts[:n]) in free:
            return "/".join(parts[:n])
    return "/".join(parts) if parts else None


def _nodes(package=PACKAGE, free: set[str] | None = None) -> set[str]:
    """Every module of the package (a free subpackage counts as one): what the diagram must place."""
    free = _free_packages(package) if free is None else free
    out = set()
    for path in package.rglob("*.py"):
        if path.name in ("__init__.py", "__main__.py") and _node(_module_of(path, package), free) not in free:
            continue  # a room's __init__ (a docstring) or the package's own
        out.add(_node(_module_of(path, package), free))
    return out


def _block(text: str) -> str:
    return text.split("## Packages and modules", 1)[1].split("```", 2)[1]


def _layers(text: str, nodes: set[str]) -> list[list[str]]:
    layers = []
    for line in _block(text).splitlines():
        if not line or line[0].isspace():
            continue  # a description line ("  |  ...") or blank
        names = []
        for token in line.split():
            if token.rstrip("/") not in nodes:
                break  # the row's description starts
            names.append(token.rstrip("/"))
        if names:
            layers.append(names)
    return layers


def _is_module(parts: list[str], package=PACKAGE) -> bool:
    path = package.joinpath(*parts) if parts else package
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def _imports(path, package=PACKAGE, free: set[str] | None = None) -> set[str]:
    """The nodes of the package a file imports (relative or absolute, anywhere in it)."""
    free = _free_packages(package) if free is None else free
    own = _module_of(path, package)
    here = own if path.name == "__init__.py" else own[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        targets = []
        if isinstance(node, ast.ImportFrom):
            if node.level == 0:
                parts = (node.module or "").split(".")
                if parts[0] != "pyicing":
                    continue
                base = parts[1:]
            else:
                base = here[: len(here) - (node.level - 1)] + (node.module.split(".") if node.module else [])
            # "from package import name": the module name if it is one, else the package
            targets = [[*base, a.name] if _is_module([*base, a.name], package) else base for a in node.names]
        elif isinstance(node, ast.Import):
            targets = [a.name.split(".")[1:] for a in node.names if a.name.split(".")[0] == "pyicing"]
        for parts in targets:
            target = _node(parts, free)
            if target is not None and (target in free or (package.joinpath(*parts).with_suffix(".py")).is_file()):
                found.add(target)
    return found


def _own_node(path, free: set[str]) -> str | None:
    return _node(_module_of(path), free)


def _layers_of_the_page() -> list[list[str]]:
    return _layers((REPO / "docs" / "architecture.md").read_text(encoding="utf-8"), _nodes())


def test_the_diagram_places_every_module_once():
    placed = [name for layer in _layers_of_the_page() for name in layer]
    assert len(placed) == len(set(placed)), f"placed twice: {sorted({n for n in placed if placed.count(n) > 1})}"
    assert set(placed) == _nodes(), f"not in the diagram: {sorted(_nodes() - set(placed))}"


def _violations(layers: list[list[str]]) -> list[str]:
    position = {name: (row, col) for row, layer in enumerate(layers) for col, name in enumerate(layer)}
    free = _free_packages()
    bad = []
    for path in sorted(PACKAGE.rglob("*.py")):
        own = _own_node(path, free)
        if own not in position:
            continue  # the package's __init__ and __main__, a room's __init__
        for target in sorted(_imports(path, free=free) - {own}):
            if target not in position:
                continue  # a name imported from the package itself (e.g. __version__)
            (r_own, c_own), (r_target, c_target) = position[own], position[target]
            if r_target < r_own or (r_target == r_own and c_target > c_own):
                bad.append(f"{path.relative_to(REPO)} imports {target} (layer {r_target}) from layer {r_own}")
    return bad


def test_imports_only_point_down():
    bad = _violations(_layers_of_the_page())
    assert not bad, "imports against docs/architecture.md's diagram:\n" + "\n".join(bad)


def test_the_check_can_fail():
    """The same check on the diagram turned upside down finds the imports that point down."""
    flipped = list(reversed(_layers_of_the_page()))
    assert any(re.search(r"imports (jsbsim/model|core/units|jsbsim/properties) ", v) for v in _violations(flipped))


@pytest.mark.parametrize(
    ("where", "source", "expected"),
    [
        ("flight/probe.py", "from ..jsbsim.model import C208B\n", {"jsbsim/model"}),
        ("flight/probe.py", "from ..jsbsim import properties as P\n", {"jsbsim/properties"}),
        ("flight/probe.py", "from .trim import trim\n", {"flight/trim"}),
        ("flight/probe.py", "from pyicing.flight.trim import trim\n", {"flight/trim"}),
        ("flight/probe.py", "def f():\n    from ..jsbsim.lint import require_clean\n", {"jsbsim/lint"}),
        ("flight/probe.py", "from ..studies.store import Store\n", {"studies"}),
        ("studies/probe.py", "from .store import Store\n", {"studies"}),
    ],
)
def test_imports_are_read_in_every_form(tmp_path, where, source, expected):
    package = tmp_path / "pyicing"
    for folder in ("flight", "jsbsim", "studies"):
        (package / folder).mkdir(parents=True)
        (package / folder / "__init__.py").write_text("", encoding="utf-8")
    for module in ("flight/trim.py", "jsbsim/model.py", "jsbsim/lint.py", "jsbsim/properties.py", "studies/store.py"):
        (package / module).write_text("", encoding="utf-8")
    probe = package / where
    probe.write_text(source, encoding="utf-8")
    assert _imports(probe, package, free={"studies"}) == expected


def test_a_trim_request_runs_down_the_layers_and_never_back_up(capsys):
    """Issue 21: following one TrimRequest from ``pyicing trim`` to JSBSim, every call
    from one module into another goes down the diagram (or left within a row), none climbs
    back up: traced with sys.setprofile on the command itself, iced so that the ice is
    set and trimmed as well."""
    import sys

    from pyicing.cli.main import main

    layers = _layers_of_the_page()
    free = _free_packages()
    position = {name: (row, col) for row, layer in enumerate(layers) for col, name in enumerate(layer)}

    def node(frame) -> str | None:
        module = (frame.f_globals.get("__name__") if frame is not None else None) or ""
        return _node(module.split(".")[1:], free) if module.startswith("pyicing.") else None

    calls = set()

    def profile(frame, event, arg):
        if event == "call":
            callee, caller = node(frame), node(frame.f_back)
            if callee and caller and callee != caller:
                calls.add((caller, callee))

    sys.setprofile(profile)
    try:
        assert main(["trim", "--condition", "table3", "--icing", "full"]) == 0
    finally:
        sys.setprofile(None)
    capsys.readouterr()
    assert {("cli/flight", "flight/trim"), ("flight/trim", "jsbsim/model")} <= calls  # the path was traced
    upward = sorted(
        f"{a} -> {b}"
        for a, b in calls
        if a in position and b in position and (position[b][0], -position[b][1]) < (position[a][0], -position[a][1])
    )
    assert not upward, "calls that climb back up the diagram:\n" + "\n".join(upward)


def test_every_module_over_450_lines_is_named_with_its_reason():
    """Issue 21: no file of the package over 450 lines unless docs/architecture.md names it
    (as `room/module.py` followed by its line count and the reason it is one idea); the
    count stated within 10 % of the file's, so that a file that grew is looked at again."""
    text = (REPO / "docs" / "architecture.md").read_text(encoding="utf-8")
    bad = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel, n = path.relative_to(PACKAGE).as_posix(), len(path.read_text(encoding="utf-8").splitlines())
        if n <= 450:
            continue
        stated = re.search(rf"`{re.escape(rel)}` \((\d+)( lines)?\):", text)
        if stated is None or abs(int(stated.group(1)) - n) > 0.1 * n:
            bad.append(f"{rel}: {n} lines, stated {stated.group(1) if stated else 'nowhere'}")
    assert not bad, "modules over 450 lines not named, with their line count, in docs/architecture.md:\n" + "\n".join(
        bad
    )
