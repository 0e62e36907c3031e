"""The powerplant's two fitted constants (pyicing.performance.fit) are the fit's optimum.

Independent of the fit tool's own search: the committed installed efficiency and ITT-limited
power, written into a fresh model, give a weighted sum of squared misses of the published
climb, cruise and ceiling figures that a step of 1 % in either constant, either way, makes
larger. 1 % is above the constants' rounding (0.913 of a fitted 0.9126; 939 of 938.9) and the
measurements' search tolerances (0.01 kn, 1 ft), so a larger sum is the fit's curvature, not
noise.
"""

from __future__ import annotations

from pyicing.performance import fit, powerplant_data


def _cost(efficiency: float, p_ref_hp: float) -> float:
    return float((fit.residuals([efficiency, p_ref_hp]) ** 2).sum())


def test_the_committed_constants_are_the_fits_optimum():
    from pyicing.jsbsim.model import C208B

    model = C208B()
    efficiency = model.get("powerplant/param/installed-efficiency")
    p_ref = model.get("powerplant/param/thermo-power-ref-hp")
    committed = (powerplant_data.INSTALLED_EFFICIENCY, powerplant_data.THERMO_POWER_REF_HP)
    assert (efficiency, p_ref) == committed  # the XML is powerplant_data's
    best = _cost(efficiency, p_ref)
    for step in (0.99, 1.01):
        assert _cost(efficiency * step, p_ref) > best, ("efficiency", step)
        assert _cost(efficiency, p_ref * step) > best, ("thermo-power-ref-hp", step)
    # and the fit meets the figures: each weighted miss within 1.5 weights (25 ft/min, 2 kn, 300 ft)
    assert max(abs(fit.residuals([efficiency, p_ref]))) < 1.5
