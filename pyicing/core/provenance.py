"""Where a result came from: the pyicing version, the model's identity, JSBSim's version.

Every file pyicing writes (CSV, point file, report, figure) and every DataFrame it
returns carries :func:`provenance`; study stores compare :func:`model_sha256` and
:func:`code_sha256` so that a result of another model, or of other code, is never returned
as this one's.
"""

from __future__ import annotations

import hashlib
import platform
import subprocess
from functools import cache
from pathlib import Path

import jsbsim

from .. import __version__
from .paths import jsbsim_root

# The folders of the JSBSim root whose files a run loads (the aircraft, its engine and
# systems); scripts are hashed by the run that uses them.
MODEL_FOLDERS = ("aircraft", "engine", "systems")


def package_version() -> str:
    """The installed pyicing's version (its one home: :data:`pyicing.__version__`).

    Returns
    -------
    str
        The version string.
    """
    return __version__


def _model_files(root: Path) -> list[Path]:
    return sorted(p for folder in MODEL_FOLDERS for p in (root / folder).rglob("*.xml") if p.is_file())


def model_sha256(root: Path | None = None) -> str:
    """SHA-256 over the relative path and bytes of every XML file of the model (read
    afresh each call, so a file changed between two runs changes the hash).

    Parameters
    ----------
    root : Path, optional
        The JSBSim root whose ``aircraft``, ``engine`` and ``systems`` folders are
        hashed (default :func:`pyicing.core.paths.jsbsim_root`).

    Returns
    -------
    str
        The hex digest.
    """
    root = Path(root) if root is not None else jsbsim_root()
    digest = hashlib.sha256()
    for path in _model_files(root):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(b"\0")
        digest.update(path.read_bytes())
        digest.update(b"\0")
    return digest.hexdigest()


def code_sha256() -> str:
    """SHA-256 over the relative path and bytes of pyicing's own code and data (every .py
    and .toml of the installed package, read afresh each call): a study store keys on it,
    so that results computed by other code (an estimator's, a metric's) are never resumed
    as this code's, even at the same version number.

    Returns
    -------
    str
        The hex digest.
    """
    package = Path(__file__).resolve().parent.parent  # pyicing/, above core/
    digest = hashlib.sha256()
    for path in sorted(p for pattern in ("*.py", "*.toml") for p in package.rglob(pattern) if p.is_file()):
        digest.update(path.relative_to(package).as_posix().encode())
        digest.update(b"\0")
        digest.update(path.read_bytes())
        digest.update(b"\0")
    return digest.hexdigest()


def file_sha256(path: Path) -> str:
    """SHA-256 of one file's bytes (a script a run used, for instance).

    Parameters
    ----------
    path : Path
        The file.

    Returns
    -------
    str
        The hex digest.
    """
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@cache
def git_describe() -> str | None:
    """``git describe --always --dirty`` of the checkout pyicing runs from, if it is one.

    Only a package imported from its own source tree (an editable install, or a checkout
    on the path) is described: an installed copy, even in a virtual environment inside a
    checkout, is a snapshot that the checkout's HEAD no longer describes."""
    source_tree = Path(__file__).resolve().parent.parent.parent  # the checkout, above pyicing/core/
    if not (source_tree / ".git").exists():
        return None
    try:
        done = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--tags"],
            cwd=source_tree,
            capture_output=True,
            text=True,
            timeout=10,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip() or None if done.returncode == 0 else None


def provenance(parameters: dict | None = None, root: Path | None = None) -> dict:
    """The identity of a result: versions, the model's hash and the run's parameters.

    Parameters
    ----------
    parameters : dict, optional
        The run's parameters, copied under ``"parameters"`` (default none).
    root : Path, optional
        The JSBSim root whose model is hashed (:func:`model_sha256`).

    Returns
    -------
    dict
        ``pyicing_version``, ``git_describe``, ``model_sha256``, ``jsbsim_version``,
        ``python_version`` and ``parameters``.
    """
    return {
        "pyicing_version": package_version(),
        "git_describe": git_describe() or "none (not run from a git checkout)",
        "model_sha256": model_sha256(root),
        "jsbsim_version": jsbsim.__version__,
        "python_version": platform.python_version(),
        "parameters": dict(parameters or {}),
    }


def comment_lines(record: dict) -> list[str]:
    """``record`` as '# key: value' lines, for the head of a CSV or a Markdown file.

    Parameters
    ----------
    record : dict
        The entries; a dict value gives one ``# key.subkey: value`` line per item.

    Returns
    -------
    list of str
        The lines, without line ends.
    """
    lines = []
    for key, value in record.items():
        if isinstance(value, dict):
            lines += [f"# {key}.{k}: {v}" for k, v in value.items()]
        else:
            lines.append(f"# {key}: {value}")
    return lines
