"""The powerplant's two fitted constants (tools/performance_fit.py) are the fit's optimum.

Independent of the fit tool's own search: the committed installed efficiency and ITT-limited
power, written into a fresh model, give a weighted sum of squared misses of the published
climb, cruise and ceiling figures that a step of 1 % in either constant, either way, makes
larger. 1 % is above the constants' rounding (0.913 of a fitted 0.9126; 939 of 938.9) and the
measurements' search tolerances (0.01 kn, 1 ft), so a larger sum is the fit's curvature, not
noise.
"""

from __future__ import annotations

import importlib.util
import sys

import pytest
from conftest import REPO

TOOLS = REPO / "tools"


@pytest.fixture(scope="module")
def fit():
    sys.path.insert(0, str(TOOLS))  # performance_fit imports propeller_tables beside it
    try:
        spec = importlib.util.spec_from_file_location("performance_fit", TOOLS / "performance_fit.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(TOOLS))
    return module


def _cost(fit, efficiency: float, p_ref_hp: float) -> float:
    return float((fit.residuals([efficiency, p_ref_hp]) ** 2).sum())


def test_the_committed_constants_are_the_fits_optimum(fit):
    from pyicing.jsbsim.model import C208B

    model = C208B()
    efficiency = model.get("powerplant/param/installed-efficiency")
    p_ref = model.get("powerplant/param/thermo-power-ref-hp")
    assert (efficiency, p_ref) == (fit.pt.INSTALLED_EFFICIENCY, fit.pt.THERMO_POWER_REF_HP)  # the XML is the tool's
    best = _cost(fit, efficiency, p_ref)
    for step in (0.99, 1.01):
        assert _cost(fit, efficiency * step, p_ref) > best, ("efficiency", step)
        assert _cost(fit, efficiency, p_ref * step) > best, ("thermo-power-ref-hp", step)
    # and the fit meets the figures: each weighted miss within 1.5 weights (25 ft/min, 2 kn, 300 ft)
    assert max(abs(fit.residuals([efficiency, p_ref]))) < 1.5
