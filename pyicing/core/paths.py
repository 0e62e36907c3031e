"""Where the JSBSim root (aircraft/, engine/, systems/, scripts/) is.

From a checkout or an editable install it is the repository root; a wheel carries the
same folders inside the package as ``pyicing/jsbsim_root``.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent.parent  # pyicing/, above core/
AIRCRAFT_NAME = "c208b"


def _is_root(path: Path) -> bool:
    return (path / "aircraft" / AIRCRAFT_NAME / f"{AIRCRAFT_NAME}.xml").is_file() and (path / "engine").is_dir()


def jsbsim_root() -> Path:
    """The JSBSim root directory holding the C208B model.

    Returns
    -------
    Path
        The wheel's ``pyicing/jsbsim_root`` if it holds the model, else the checkout's root.

    Raises
    ------
    FileNotFoundError
        Neither holds ``aircraft/c208b/c208b.xml`` and ``engine/``.
    """
    for candidate in (_PACKAGE_DIR / "jsbsim_root", _PACKAGE_DIR.parent):
        if _is_root(candidate):
            return candidate
    raise FileNotFoundError(
        "pyicing cannot find its JSBSim model: neither "
        f"{_PACKAGE_DIR / 'jsbsim_root'} (installed wheel) nor {_PACKAGE_DIR.parent} "
        "(checkout) holds aircraft/c208b/c208b.xml"
    )


def resolve_script(script: str | Path, root: Path | str | None = None) -> Path:
    """The file a script argument names: as given if it exists, else below the JSBSim root.

    Parameters
    ----------
    script : str or Path
        The script, as a path from the current directory or (relative) from the root.
    root : Path or str, optional
        The JSBSim root (default :func:`jsbsim_root`).

    Returns
    -------
    Path
        The script file found.

    Raises
    ------
    FileNotFoundError
        Neither exists.
    """
    root = Path(root) if root is not None else jsbsim_root()
    path = Path(script)
    if path.is_file():
        return path
    if not path.is_absolute() and (root / path).is_file():
        return root / path
    raise FileNotFoundError(f"no script {script} (looked in the current directory and below the JSBSim root {root})")
