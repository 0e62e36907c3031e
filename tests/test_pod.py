"""The cargo pod's drag buildup (pyicing/paper/pod.py) against the textbook formulas' known values."""

from __future__ import annotations

import pytest

from pyicing.paper import pod


def test_skin_friction_is_the_prandtl_schlichting_value():
    # Incompressible Prandtl-Schlichting turbulent flat plate, 0.455 / (log10 Re)^2.58, by
    # hand at Re = 1e7: 7^2.58 = exp(2.58 ln 7) = 151.48, so 0.0030037; compressibility
    # lowers it by (1 + 0.144 M^2)^0.65, 0.7 % at M = 0.27.
    assert pod.skin_friction(1e7, 0.0) == pytest.approx(0.0030037, abs=1e-7)
    assert pod.skin_friction(1e7, 0.27) / pod.skin_friction(1e7, 0.0) == pytest.approx(
        (1 + 0.144 * 0.27**2) ** -0.65, rel=1e-12
    )


def test_form_factor_and_base_drag():
    # Raymer Eq. 12.31 at fineness 6: 1 + 60/216 + 6/400 = 1.2928; Eq. 12.39 at M = 0.161
    # (its minimum): 0.139.
    assert pod.body_form_factor(6.0, 1.0) == pytest.approx(1.2928, abs=1e-4)
    assert pod.base_drag_coefficient(0.161) == pytest.approx(0.139, abs=1e-12)


def test_the_pod_is_tens_of_counts():
    """Bounds from physics, not from our output: the pod's 119 ft² wetted at a skin friction
    of 0.0025-0.003 with form and interference factors 1.2-2 is 0.36-0.71 ft², 13-26 counts
    on 279.4 ft² before the covered belly and the base; and the published figures bound it
    above (a pod that costs the 208B 50 ft/min of climb, the most the published passenger and
    cargo figures allow, is 45-50 counts on the model, docs/performance.md)."""
    d = pod.pod_drag()
    assert 0.0010 < d.delta_cd0 < 0.0040
    # the terms add up as the docstring says
    total = (d.pod_ft2 - d.covered_belly_ft2 + d.base_ft2) * (1 + pod.LEAKAGE_ALLOWANCE)
    assert d.total_ft2 == pytest.approx(total, rel=1e-12)
    # the drag coefficient falls with the Reynolds number (a faster, lower flight)
    assert pod.pod_drag(0.0, 175.0).delta_cd0 < pod.pod_drag(0.0, 98.0).delta_cd0


def test_pyicing_derive_prints_the_buildup(capsys):
    from pyicing.cli.main import main

    assert main(["derive"]) == 0
    out = capsys.readouterr().out
    assert "Cargo pod" in out and f"{pod.pod_drag().delta_cd0:.5g}" in out
