"""The model flown 60 s at 15,000 ft from Python and from the standalone jsbsim program."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import jsbsim
import numpy as np
import pandas as pd
import pytest
from conftest import REPO

from pyicing.flight.trim import trim
from pyicing.jsbsim import properties as P
from pyicing.paper import conditions

SCRIPT = "scripts/c208b-table3-60s.xml"
CSV = "c208b-table3-60s.csv"
# Physics: a steady climb at Table 3's 210 ft/min gains 210 ft in 60 s. Thrust lapses
# with altitude and the start excites a small phugoid, so allow 10 %.
EXPECTED_GAIN_FT = 210.0


def _jsbsim_command() -> list[str]:
    exe = shutil.which("jsbsim", path=str(Path(sys.executable).parent))
    return [exe] if exe else [sys.executable, "-m", "jsbsim.script"]


def test_python_api_flies_60_s_at_15000_ft(model):
    trim(model, conditions.condition("table3"))
    altitude0 = model.get(P.ALTITUDE)
    while model.get(P.SIM_TIME) < 60.0 - 1e-9:
        assert model.run()
    gain = model.get(P.ALTITUDE) - altitude0
    assert gain == pytest.approx(EXPECTED_GAIN_FT, rel=0.10)
    assert model.get(P.CALIBRATED_AIRSPEED) == pytest.approx(113.0, abs=1.0)


@pytest.mark.slow
def test_standalone_jsbsim_runs_the_script(tmp_path):
    proc = subprocess.run(
        [*_jsbsim_command(), f"--root={REPO}", f"--script={SCRIPT}", f"--outputpath={tmp_path}", "--nohighlight"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    data = pd.read_csv(tmp_path / CSV)
    assert data["Time"].iloc[-1] == pytest.approx(60.0, abs=0.1)
    assert not data.isna().any().any()
    gain = data["altitude_ft"].iloc[-1] - data["altitude_ft"].iloc[0]
    assert gain == pytest.approx(EXPECTED_GAIN_FT, rel=0.10)
    assert data["calibrated_airspeed_kts"].sub(113.0).abs().max() < 1.0


@pytest.mark.slow
def test_script_gives_the_same_trajectory_from_python_and_from_jsbsim(tmp_path):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    cli_dir.mkdir()
    py_dir.mkdir()
    subprocess.run(
        [*_jsbsim_command(), f"--root={REPO}", f"--script={SCRIPT}", f"--outputpath={cli_dir}", "--nohighlight"],
        capture_output=True,
        check=True,
        timeout=120,
        cwd=tmp_path,
    )
    jsbsim.FGJSBBase().debug_lvl = 0
    fdm = jsbsim.FGFDMExec(str(REPO))
    fdm.set_output_path(str(py_dir))
    fdm.load_script(SCRIPT)
    fdm.run_ic()
    while fdm.run():
        pass
    del fdm  # flushes the CSV
    cli, py = pd.read_csv(cli_dir / CSV), pd.read_csv(py_dir / CSV)
    assert cli.shape == py.shape
    diff = np.abs(cli.to_numpy() - py.to_numpy())
    assert diff.max() <= 1e-9
