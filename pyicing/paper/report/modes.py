"""Section: the longitudinal modes at FC1 (Eq. 11-12) and FC2 (the Appendix model)."""

from __future__ import annotations

from ...flight.modal import longitudinal_modes
from ..numbers import paper
from .rows import Row

MODES = (("short_period", "short period"), ("phugoid", "phugoid"))


def fc1_rows(results: dict) -> list[Row]:
    """FC1's natural frequencies, damping and eigenvalues against Eq. (11)-(12).

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    list of Row
        For the short period and the phugoid: natural frequency, damping ratio and the
        eigenvalue's real and imaginary parts (JSBSim's and the LTI's modes).
    """
    printed = paper().modes_fc1
    m_js, m_lti = results["modes"]["FC1"], results["lti_modes"]["FC1"]
    rows = []
    for key, label in MODES:
        rows.append(
            Row(
                f"FC1 {label} natural frequency",
                "rad/s",
                getattr(printed, f"{key}_wn_rad_sec"),
                m_js[key].natural_frequency_rad_sec,
                m_lti[key].natural_frequency_rad_sec,
                "LTI = the Appendix model" + ("; JSBSim lacks the Appendix's M_u" if key == "phugoid" else ""),
                row_id=f"fc1.{key}.natural_frequency",
            )
        )
        rows.append(
            Row(
                f"FC1 {label} damping",
                "-",
                getattr(printed, f"{key}_zeta"),
                m_js[key].damping_ratio,
                m_lti[key].damping_ratio,
                "Eq. (11)-(12)",
                row_id=f"fc1.{key}.damping",
            )
        )
        for part, attr in (("real", "real"), ("imaginary", "imag")):
            rows.append(
                Row(
                    f"FC1 {label} eigenvalue, {part} part",
                    "1/s",
                    getattr(printed, f"{key}_{attr}"),
                    getattr(m_js[key].eigenvalue, attr),
                    getattr(m_lti[key].eigenvalue, attr),
                    "Eq. (11)-(12)",
                    row_id=f"fc1.{key}.eigenvalue_{attr}",
                )
            )
    return rows


def fc2_rows(results: dict) -> list[Row]:
    """FC2's modes against the eigenvalues of the Appendix FC2 model (the paper prints none).

    Parameters
    ----------
    results : dict
        :func:`pyicing.paper.report.run_all`'s results (the runs by case under
        ``"jsbsim"`` and ``"lti"``, the modes, ``"quick"``, ...).

    Returns
    -------
    list of Row
        For the short period and the phugoid: natural frequency and damping ratio of the
        JSBSim model, the paper column holding the Appendix model's.
    """
    appendix_fc2 = longitudinal_modes(paper().fc2.a_matrix())
    rows = []
    for key, label in MODES:
        for attr, name, unit in (
            ("natural_frequency_rad_sec", "natural frequency", "rad/s"),
            ("damping_ratio", "damping", "-"),
        ):
            rows.append(
                Row(
                    f"FC2 {label} {name}",
                    unit,
                    getattr(appendix_fc2[key], attr),
                    getattr(results["modes"]["FC2"][key], attr),
                    None,
                    "paper: eigenvalues of the Appendix FC2 model (the paper prints no FC2 modes)",
                    row_id=f"fc2.{key}.{name.replace(' ', '_')}",
                )
            )
    return rows
