"""The public API's docstrings document every parameter and what is returned
(issue 21; after python-control's control/tests/docstrings_test.py).

Scope: each name of ``pyicing._EXPORTS`` that is a function or a class (``CASES``, a
dict, has no signature), and every public function and class of every module of the
package (``MODULES``, found by walking ``pyicing``; ``pyicing.__main__`` aside): a name not
starting with ``_``, defined in the module itself (not imported into it). For a function,
its signature; for a class, its constructor and each public method defined on it (a name
not starting with ``_``; properties are attributes, read with no argument, and are not
checked). An exception class that defines no ``__init__`` takes Python's own (the
message): its parameters are not checked. Each object is also to have a one-line summary.

The convention is numpydoc's: a class's constructor is documented in the class
docstring, so its ``Parameters`` section names the constructor's parameters, and for a
dataclass those are its fields: under ``Parameters``, numpydoc's section for what the
constructor takes, not ``Attributes`` (which napoleon renders as separate attribute
entries, a second description of each field beside the class signature's). The sections
are read by ``numpydoc.docscrape``.

Each docstring must have

* a ``Parameters`` section naming every parameter of the signature (``self`` and ``cls``
  aside; ``*args`` and ``**kwargs`` by their names) and nothing that is not in it; a
  signature with no parameter needs none;
* a ``Returns`` (or ``Yields``) section if it returns a value: any return annotation
  but ``None`` (a constructor returns its instance, documented by the class itself),
  and none if it is annotated ``-> None``.

On failure the test prints a table: each object, and what is missing or extra.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import warnings
from collections.abc import Callable, Iterator

import pytest
from numpydoc.docscrape import NumpyDocString

import pyicing

# Parameters never documented: the instance and the class of a method.
_IMPLICIT = {"self", "cls"}


def _documented_names(doc: NumpyDocString, section: str) -> list[str]:
    """The names a section documents (``x, y : float`` documents both; stars dropped)."""
    names = []
    for entry in doc[section]:
        names += [name.strip().lstrip("*") for name in entry.name.split(",") if name.strip()]
    return names


def _returns_none(signature: inspect.Signature) -> bool:
    # Modules use ``from __future__ import annotations``: the annotation is a string.
    return signature.return_annotation in (None, "None")


def problems(obj: Callable, *, constructor: bool = False, docstring: str | None = None) -> list[str]:
    """What the docstring of ``obj`` misses or has too many, in words (empty: complete).

    ``constructor``: ``obj`` is a class, checked against its constructor's signature
    (its return is the instance, documented by the class). ``docstring``: the docstring
    to read, if not the object's own.
    """
    text = inspect.getdoc(obj) if docstring is None else docstring
    if not text:
        return ["no docstring"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a malformed section is a problem, not a warning
        try:
            doc = NumpyDocString(text)
        except Exception as exc:
            return [f"docstring not numpydoc: {exc}"]
    try:
        signature = inspect.signature(obj)
    except ValueError:
        # A class whose constructor is a builtin's (an exception defining no __init__):
        # its parameters are Python's (the message), not pyicing's to document.
        if constructor:
            return []
        raise
    wanted = [
        ("*" if p.kind is p.VAR_POSITIONAL else "**" if p.kind is p.VAR_KEYWORD else "") + name
        for name, p in signature.parameters.items()
        if name not in _IMPLICIT
    ]
    bare = [name.lstrip("*") for name in wanted]
    documented = _documented_names(doc, "Parameters")
    found = []
    missing = [name for name, plain in zip(wanted, bare, strict=True) if plain not in documented]
    if missing:
        found.append("Parameters: missing " + ", ".join(missing))
    extra = [name for name in documented if name not in bare]
    if extra:
        found.append("Parameters: not in the signature " + ", ".join(extra))
    duplicated = sorted({name for name in documented if documented.count(name) > 1})
    if duplicated:
        found.append("Parameters: documented twice " + ", ".join(duplicated))
    if not constructor:
        returns = bool(doc["Returns"] or doc["Yields"])
        if _returns_none(signature) and doc["Returns"]:
            found.append("Returns: section on a function annotated -> None")
        elif not _returns_none(signature) and not returns:
            found.append("Returns: missing")
    return found


def _public_methods(cls: type) -> Iterator[tuple[str, Callable]]:
    """The public methods defined on ``cls`` itself (in source order), bound where a
    classmethod, so that ``cls`` drops out of the signature."""
    for name, member in vars(cls).items():
        if name.startswith("_") or isinstance(member, property):
            continue
        if isinstance(member, classmethod | staticmethod):
            yield name, getattr(cls, name)
        elif inspect.isfunction(member):
            yield name, member


# The modules whose every public definition is in scope, beside the namespace.
def _package_modules() -> tuple[str, ...]:
    """Every module of the package (``pyicing.__main__`` aside: importing it runs the CLI)."""
    names = (info.name for info in pkgutil.walk_packages(pyicing.__path__, "pyicing."))
    return tuple(name for name in names if not name.endswith(".__main__"))


MODULES = _package_modules()


def _module_definitions(module_name: str) -> Iterator[tuple[str, object]]:
    """The public functions and classes ``module_name`` defines itself (not those it
    imports), in source order."""
    module = importlib.import_module(module_name)
    for name, obj in vars(module).items():
        if name.startswith("_") or not (inspect.isclass(obj) or inspect.isfunction(obj)):
            continue
        if obj.__module__ == module_name:
            yield name, obj


def _in_scope() -> Iterator[tuple[str, object]]:
    """(name, object) of each namespace export and each public definition of ``MODULES``,
    once each."""
    seen = set()
    named = [(name, getattr(importlib.import_module(module), name)) for name, module in pyicing._EXPORTS.items()]
    for module_name in MODULES:
        named += list(_module_definitions(module_name))
    for name, obj in named:
        if (inspect.isclass(obj) or inspect.isfunction(obj)) and id(obj) not in seen:
            seen.add(id(obj))
            yield name, obj


def public_objects() -> Iterator[tuple[str, Callable, bool]]:
    """(qualified name, object, is a constructor) of everything in scope."""
    for name, obj in _in_scope():
        if inspect.isclass(obj):
            yield name, obj, True
            for method_name, method in _public_methods(obj):
                yield f"{name}.{method_name}", method, False
        elif inspect.isfunction(obj):
            yield name, obj, False


def _table(failures: dict[str, list[str]]) -> str:
    width = max(len("object"), *(len(name) for name in failures))
    rows = [f"{len(failures)} public objects with incomplete numpydoc sections:", f"  {'object':<{width}}  problem"]
    for name, found in failures.items():
        for i, problem in enumerate(found):
            rows.append(f"  {name if i == 0 else '':<{width}}  {problem}")
    return "\n".join(rows)


def test_the_scope_is_the_namespace_and_the_modules():
    # Every export but CASES (a dict) is checked: a new export is covered by adding it.
    checked = {name.split(".")[0] for name, _, _ in public_objects()}
    assert set(pyicing._EXPORTS) - {"CASES"} <= checked
    # And every public definition of the listed modules, none they import.
    defined = {name for module in MODULES for name, _ in _module_definitions(module)}
    assert checked == (set(pyicing._EXPORTS) - {"CASES"}) | defined
    assert {"TrimResult", "Mode", "Case", "linearize_lateral", "fly_trim", "check_write"} <= checked
    # Every room of the package is in scope: a module added anywhere is checked at once.
    rooms = {name.split(".")[1] for name in MODULES if name.count(".") >= 2}
    assert {"core", "jsbsim", "flight", "paper", "performance", "studies", "identify", "flightgear", "cli"} <= rooms
    assert {"pyicing.paper.lti.models", "pyicing.paper.report.rows", "pyicing.jsbsim.recording"} <= set(MODULES)
    assert "C208B" not in {name for name, _ in _module_definitions("pyicing.flight.trim")}  # imported there
    # The methods are in scope too (a class is more than its constructor).
    names = {name for name, _, _ in public_objects()}
    assert {"C208B.evaluate_states", "Icing.from_surfaces", "TrimRequest.with_target", "TrimResult.as_dict"} <= names


def test_every_public_parameter_and_return_is_documented():
    failures = {}
    for name, obj, constructor in public_objects():
        found = problems(obj, constructor=constructor)
        if found:
            failures[name] = found
    if failures:
        pytest.fail(_table(failures), pytrace=False)


# --- the checker can fail ---------------------------------------------------------


def _undocumented(speed_kts: float, altitude_ft: float = 0.0) -> float:
    """A function whose altitude is not documented.

    Parameters
    ----------
    speed_kts : float
        An airspeed, knots.

    Returns
    -------
    float
        The same.
    """
    return speed_kts


def _documented(speed_kts: float, *args: float, **options: float) -> float:
    """A complete one.

    Parameters
    ----------
    speed_kts : float
        An airspeed, knots.
    *args : float
        Anything.
    **options : float
        Anything else.

    Returns
    -------
    float
        The same.
    """
    return speed_kts


def _no_returns(speed_kts: float) -> float:
    """Returns a value, no section.

    Parameters
    ----------
    speed_kts, unknown : float
        An airspeed, knots; and a name not in the signature.
    """
    return speed_kts


def _returns_nothing() -> None:
    """Nothing, nothing documented."""


class _Example:
    """A class; its constructor's parameter is documented here, its method's are not.

    Parameters
    ----------
    weight_lbs : float
        A weight, pounds.
    """

    def __init__(self, weight_lbs: float) -> None:
        self.weight_lbs = weight_lbs

    def scaled(self, factor: float) -> float:
        """The weight times a factor (neither documented)."""
        return self.weight_lbs * factor


def test_an_undocumented_parameter_is_reported():
    assert problems(_undocumented) == ["Parameters: missing altitude_ft"]


def test_a_complete_docstring_passes():
    assert problems(_documented) == []
    assert problems(_returns_nothing) == []
    assert problems(_Example, constructor=True) == []


def test_an_extra_name_and_a_missing_returns_are_reported():
    assert problems(_no_returns) == ["Parameters: not in the signature unknown", "Returns: missing"]


def test_a_method_is_checked_without_self():
    assert problems(_Example.scaled) == ["Parameters: missing factor", "Returns: missing"]
    assert [name for name, _ in _public_methods(_Example)] == ["scaled"]


def test_a_missing_docstring_and_a_malformed_section_are_reported():
    def bare(x: int) -> int:
        return x

    assert problems(bare) == ["no docstring"]
    malformed = "Summary.\n\nParameters\n----------\nx : int\n    A number.\n\nExampels\n--------\n>>> 1\n"
    (found,) = problems(bare, docstring=malformed)
    assert found.startswith("docstring not numpydoc")


def test_the_failure_table_names_each_object_and_problem():
    table = _table({"trim": ["Parameters: missing request", "Returns: missing"], "C208B": ["no docstring"]})
    assert table.splitlines() == [
        "2 public objects with incomplete numpydoc sections:",
        "  object  problem",
        "  trim    Parameters: missing request",
        "          Returns: missing",
        "  C208B   no docstring",
    ]


@pytest.mark.parametrize("name", sorted({name for name, _ in _in_scope()}))
def test_each_object_has_a_summary_line(name):
    obj = dict(_in_scope())[name]
    summary = NumpyDocString(inspect.getdoc(obj) or "")["Summary"]
    assert summary and summary[0].strip(), name
