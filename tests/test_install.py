"""A plain (non-editable) install carries the JSBSim model and finds it."""

from __future__ import annotations

import subprocess
import sys
import zipfile

import pytest
from conftest import REPO

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(out), str(REPO)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    (path,) = out.glob("pyicing-*.whl")
    return path


def test_wheel_carries_the_model(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for member in (
        "pyicing/jsbsim_root/aircraft/c208b/c208b.xml",
        "pyicing/jsbsim_root/engine/pt6a-114a.xml",
        "pyicing/jsbsim_root/systems/c208b-loading.xml",
        "pyicing/jsbsim_root/scripts/c208b-table3-60s.xml",
        "pyicing/data/paper_reference.toml",
    ):
        assert member in names


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory):
    """The wheel installed into a folder of its own (no dependencies: they are this venv's)."""
    target = tmp_path_factory.mktemp("site")
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target), str(wheel)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    return target


def test_installed_package_loads_trims_and_linearizes(installed, tmp_path):
    target = installed
    code = (
        "import sys; sys.path.insert(0, sys.argv[1])\n"
        "import pyicing, pathlib\n"
        "from pyicing.core.paths import jsbsim_root\n"
        "from pyicing.jsbsim.model import C208B\n"
        "from pyicing.flight.trim import trim\n"
        "from pyicing.flight.linearize import linearize\n"
        "from pyicing.paper import conditions\n"
        "assert pathlib.Path(pyicing.__file__).is_relative_to(sys.argv[1]), pyicing.__file__\n"
        "root = jsbsim_root()\n"
        "assert root == pathlib.Path(sys.argv[1]).resolve() / 'pyicing' / 'jsbsim_root', root\n"
        "m = C208B()\n"
        "t = trim(m, conditions.condition('FC1'))\n"
        "print(linearize(m, t).A[2, 1])\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code, str(target)], capture_output=True, text=True, cwd=tmp_path, timeout=120
    )
    assert proc.returncode == 0, proc.stderr
    # M_alpha at FC1, the Appendix's -6.81 within 5 %.
    assert float(proc.stdout.strip()) == pytest.approx(-6.81, rel=0.05)


def test_installed_run_writes_a_fresh_csv_from_an_empty_directory(installed, tmp_path):
    """The README's `pyicing run case1-iced --out out`, from a directory that is not the
    JSBSim root, with an older CSV already in `out/`: the file read back is this run's."""
    target = installed
    work = tmp_path / "work"
    (work / "out").mkdir(parents=True)
    stale = work / "out" / "case1-iced.csv"
    stale.write_text("Time,altitude_ft\n0,1\n", encoding="utf-8")
    code = (
        "import sys; sys.path.insert(0, sys.argv[1])\n"
        "from pyicing.cli.main import main\n"
        "sys.exit(main(['run', 'case1-iced', '--out', 'out']))\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code, str(target)], capture_output=True, text=True, cwd=work, timeout=300
    )
    assert proc.returncode == 0, proc.stderr
    text = stale.read_text(encoding="utf-8")
    assert "# pyicing_version:" in text and "# model_sha256:" in text  # provenance of this run
    # An installed copy is not described by any checkout's HEAD.
    assert "# git_describe: none (not run from a git checkout)" in text
    import pandas as pd

    data = pd.read_csv(stale, comment="#")
    assert len(data) == 7001 and data["time_sec"].iloc[-1] == pytest.approx(700.0)  # the case's 700 s at 10 Hz
    assert data["altitude_ft"].iloc[0] == pytest.approx(15000.0, abs=1.0)  # Table 3's altitude, not the stale 1
