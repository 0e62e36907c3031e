"""Regression: with zero severity, the icing terms change nothing, bit for bit.

The doublet script (scripts/c208b-table3-doublet.xml) runs twice: on the model as
shipped with zero ice, and on an ice-free copy of it built here, in a temporary JSBSim
root, by taking every icing term out of c208b.xml (each icing factor property removed
from its product, each severity and stall-angle decrement replaced by 0, the icing
system not loaded). An icing factor of exactly 1 and an increment of exactly 0 leave
every floating-point operation unchanged, so the two CSVs must be identical.
"""

from __future__ import annotations

import pytest
from conftest import DOUBLET_SCRIPT, assert_identical, run_script


def test_zero_severity_reproduces_the_ice_free_model_bit_for_bit(tmp_path, ice_free_run):
    assert_identical(ice_free_run, run_script(tmp_path, DOUBLET_SCRIPT))


def test_the_ice_free_model_flies_the_doublet(ice_free_run):
    # The comparison above means something only if the run is a real flight: 60 s of the
    # Table 3 climb (about 210 ft/min, so about 200 ft) with the doublet's pitch response.
    assert ice_free_run["Time"].iloc[-1] == pytest.approx(60.0, abs=0.1)
    gain = ice_free_run["altitude_ft"].iloc[-1] - ice_free_run["altitude_ft"].iloc[0]
    assert 100.0 < gain < 300.0
    assert ice_free_run["q_rad_sec"].abs().max() > 0.01
