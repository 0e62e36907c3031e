"""Running a JSBSim script from Python, with every guarantee pyicing gives a run.

:func:`run_script` lints the script against the model, checks every override through the
model's one write check, has JSBSim write into a fresh temporary folder, checks the output
is this run's and complete, samples the model's envelope (flown by :func:`pyicing.jsbsim.recording.fly_steps`, the one
flight loop), and only then moves the CSV,
with its provenance, into place (docs/errors.md).
"""

from __future__ import annotations

import tempfile
import warnings
import xml.etree.ElementTree as ElementTree
from collections.abc import Callable, Sequence
from pathlib import Path

import jsbsim
import numpy as np
import pandas as pd

from ..core.checks import finite
from ..core.errors import DivergenceError, EnvelopeWarning, OutputError, UnknownPropertyError
from ..core.outputs import check_output_dir, write_csv
from ..core.paths import jsbsim_root, resolve_script
from ..core.provenance import file_sha256, provenance
from .envelope import SAMPLE_EVERY_STEPS, EnvelopeMonitor
from .model import check_write
from .recording import Recorder, fly_steps


def _script_variables(script: Path) -> frozenset[str]:
    """Names a script declares in its <run> section (``<property value=...>``)."""
    root = ElementTree.parse(script).getroot()
    return frozenset(
        (el.text or "").strip() for run in root.iter("run") for el in run.findall("property") if el.get("value")
    )


def run_script(
    script: str | Path,
    out_dir: Path | None = None,
    properties: dict[str, float] | None = None,
    end_time_sec: float | None = None,
    each_step: Callable[[jsbsim.FGFDMExec], None] | None = None,
    recorders: Sequence[Recorder] = (),
    strict: bool = False,
    lint: bool = True,
    root: Path | None = None,
) -> pd.DataFrame:
    """Run any JSBSim script and return its first output as a DataFrame, time in
    ``time_sec`` and a column ``in_envelope`` (1 while the airplane is inside the model's
    envelope, :mod:`pyicing.jsbsim.envelope`; 0 from the first sample outside it to the end of
    the run, even where a later sample is within the limits again).

    JSBSim writes into a fresh temporary directory this call made, so the data read back
    are this run's.

    Parameters
    ----------
    script : str or Path
        The JSBSim script: a path as given, or below the JSBSim root.
    out_dir : Path, optional
        Where the CSV (provenance in ``#`` comment lines, then the data) is moved,
        atomically, once the run is complete; checked before the run. Default: no file.
    properties : dict of str to float, optional
        Values set after loading, before the initial condition, each through the
        model's one write check (an input of the model or a variable the script
        declares, finite and within its bounds).
    end_time_sec : float, optional
        Stop at this simulation time, seconds (> 0); default: where the script ends.
    each_step : callable, optional
        ``each_step(fdm)`` is called with the ``jsbsim.FGFDMExec`` before every step.
    recorders : sequence of Recorder, optional
        More :class:`~pyicing.jsbsim.recording.Recorder` s sampled through the run, before
        ``each_step`` (what the output's columns and rate lack); their rows are theirs to read.
    strict : bool, optional
        Raise :class:`EnvelopeError` for a run that left the envelope, instead of a
        warning; default False.
    lint : bool, optional
        Lint the script first (:func:`pyicing.jsbsim.lint.lint_script`); default True.
    root : Path, optional
        The JSBSim root (pyicing's own unless given, e.g. a copy with a new aircraft
        file or script).

    Returns
    -------
    pandas.DataFrame
        The script's first output, ``Time`` renamed ``time_sec``, plus ``in_envelope``;
        ``attrs["provenance"]`` and ``attrs["envelope"]`` describe the run, and
        ``attrs["output_path"]`` names the CSV written to ``out_dir``.

    Raises
    ------
    ValueError
        The script has a lint problem, cannot be loaded or writes no output.
    UnknownPropertyError
        A name of ``properties`` is no property of the model or the script.
    DivergenceError
        The output holds NaN or infinite values.
    EnvelopeError
        With ``strict=True``, the run left the envelope (otherwise an
        :class:`EnvelopeWarning`, and ``attrs["envelope"]``).
    OutputError
        JSBSim's output is missing or not this run's complete one, or the CSV
        cannot be written.
    """
    root = Path(root).absolute() if root is not None else jsbsim_root()
    path = resolve_script(script, root).absolute()
    directory = check_output_dir(out_dir) if out_dir is not None else None
    if end_time_sec is not None:
        finite("end_time_sec", end_time_sec, positive=True)
    if lint:
        from .lint import require_clean

        require_clean(path, root)
    script_inputs = _script_variables(path)
    with tempfile.TemporaryDirectory(prefix="pyicing-run-") as tmp:
        jsbsim.FGJSBBase().debug_lvl = 0
        fdm = jsbsim.FGFDMExec(str(root))
        fdm.set_debug_level(0)
        fdm.set_output_path(str(Path(tmp).resolve()))
        if not fdm.load_script(str(path)):
            raise ValueError(f"JSBSim could not load the script {script}")
        manager = fdm.get_property_manager()
        aircraft = ElementTree.parse(path).getroot().find("use").get("aircraft")
        aircraft_xml = root / "aircraft" / aircraft / f"{aircraft}.xml"
        checked = {}
        for name, value in (properties or {}).items():
            if not manager.hasNode(name):
                raise UnknownPropertyError(f"{name!r} is not a property of this model or script")
            checked[name] = check_write(fdm, name, value, aircraft_xml, script_inputs)
        for name, value in checked.items():
            fdm[name] = value
        output = Path(fdm.get_output_filename(0)).name  # "" when the script has no <output>
        if not output:
            raise ValueError(f"the script {script} writes no output")
        fdm.run_ic()
        monitor = EnvelopeMonitor(fdm)
        envelope = Recorder(
            {"time_sec": lambda f: f.get_sim_time(), "in_envelope": lambda _f: monitor.update()},
            every=SAMPLE_EVERY_STEPS,
        )
        last_time = fly_steps(fdm, [envelope, *recorders], end_time_sec=end_time_sec, each_step=each_step).time_sec
        samples = envelope.array()
        sample_times, flags = samples[:, 0], samples[:, 1].astype(int)
        del fdm  # flushes and closes the CSV
        written = Path(tmp) / output
        if not written.is_file():
            raise OutputError(f"JSBSim wrote no output {output} for {script}")
        data = pd.read_csv(written).rename(columns={"Time": "time_sec"})
    if data.empty or abs(float(data["time_sec"].iloc[-1]) - last_time) > 1.0:
        raise OutputError(
            f"the output of {script} ends at {data['time_sec'].iloc[-1] if len(data) else 'no row'} s "
            f"but the run ended at {last_time:.3f} s: not this run's complete output"
        )
    # Each row takes the flag of the latest envelope sample at or before it. The monitor's
    # flag never comes back once it fell (a departure stays departed), so neither does the
    # column: 0 from the first sample outside the envelope to the last row.
    at = np.searchsorted(sample_times, data["time_sec"].to_numpy() + 1e-9, side="right") - 1
    data["in_envelope"] = flags[np.clip(at, 0, None)]
    values = data.to_numpy(dtype=float)
    bad = ~np.isfinite(values).all(axis=1)
    if bad.any():
        t = float(data["time_sec"].iloc[int(np.argmax(bad))])
        raise DivergenceError(f"the run of {script} diverged: NaN or infinite values from t = {t} s", t)
    parameters = {
        "script": str(script),
        "script_sha256": file_sha256(path),
        "properties": dict(checked),
        "end_time_sec": end_time_sec,
    }
    data.attrs["provenance"] = provenance(parameters, root)
    data.attrs["envelope"] = monitor.summary()
    if monitor.status not in ("ok", "stalled"):
        if strict:
            monitor.check()
        warnings.warn(f"{script}: {monitor.status}: {monitor.message}", EnvelopeWarning, stacklevel=2)
    if directory is not None:
        data.attrs["output_path"] = str(write_csv(directory / output, data, data.attrs["provenance"]))
    return data
