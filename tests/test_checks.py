"""The one check of a scalar argument (pyicing.core.checks): its messages, and that the
package has no second one (issue 21: a count or a seed was checked in five places with
three wordings)."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO

from pyicing.core.checks import finite, whole


@pytest.mark.parametrize(
    ("value", "low", "high", "message"),
    [
        (-1, 0, None, "seed must be a whole number >= 0, got -1"),
        (2.0, 0, None, "seed must be a whole number >= 0, got 2.0"),  # a count is typed as one
        (True, 0, None, "seed must be a whole number >= 0, got True"),  # bool is an int in Python
        ("3", 0, None, "seed must be a whole number >= 0, got '3'"),
        (11, 0, 10, "seed must be a whole number in [0, 10], got 11"),
    ],
)
def test_whole_refuses_with_one_message(value, low, high, message):
    with pytest.raises(ValueError) as info:
        whole("seed", value, low, high)
    assert str(info.value) == message


def test_whole_takes_python_and_numpy_integers():
    assert whole("n", 0) == 0
    assert whole("n", np.int64(7), 1, 7) == 7
    assert type(whole("n", np.int32(3))) is int


@pytest.mark.parametrize(
    ("value", "kwargs", "message"),
    [
        ("1", {}, "x must be a number, got '1'"),
        (math.nan, {}, "x must be finite, got nan"),
        (0.0, {"positive": True}, "x must be > 0, got 0.0"),
    ],
)
def test_finite_refuses_with_one_message(value, kwargs, message):
    with pytest.raises(ValueError) as info:
        finite("x", value, **kwargs)
    assert str(info.value) == message


def test_no_module_checks_a_whole_number_of_its_own():
    # A message "... must be a whole number ..." raised anywhere but core/checks.py is a
    # second validator. (A property's catalog entry saying it "takes whole numbers" is the
    # model's bound on a JSBSim value, a float: jsbsim/properties.py, not an argument check.)
    package = Path(REPO) / "pyicing"
    found = []
    for path in sorted(package.rglob("*.py")):
        if path.relative_to(package).as_posix() == "core/checks.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Raise) and "must be a whole number" in ast.unparse(node):
                found.append(f"{path.relative_to(package)}:{node.lineno}")
    assert not found, "a local whole-number check: " + ", ".join(found)
