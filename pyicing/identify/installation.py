"""Where the sensors sit on the airplane, and their readings moved to the CG.

A vane or pitot off the CG sees the local air velocity, V + omega x r; an accelerometer off
it senses the CG's specific force plus omega-dot x r + omega x (omega x r). The estimators'
model is the CG's, so a record taken off the CG is first moved there (:func:`to_cg`), with
the sensors' positions from the installation (data a crew has, carried in the record's
``attrs["installation"]``). :func:`increments` is the one statement of the kinematics: the
truth model (:mod:`pyicing.identify.truth_model`) adds them to fly the sensors where they
are, :func:`to_cg` takes them off.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..core.checks import finite
from ..core.units import G_FTPS2, KTS_TO_FPS, isa_density_ratio

# The channels the positions move: the vane's, the pitot's and the accelerometers'.
MOVED = ("alpha_deg", "beta_deg", "calibrated_airspeed_kts", "nx_g", "nz_g")
RATES = ("p_rad_sec", "q_rad_sec", "r_rad_sec")


@dataclass(frozen=True)
class Installation:
    """The positions of the air-data boom (vane and pitot) and of the accelerometers.

    Parameters
    ----------
    vane_position_ft : tuple of float
        (x, y, z) of the boom's vanes and pitot from the CG, ft, body axes (x forward, y
        right, z down).
    accelerometer_position_ft : tuple of float
        (x, y, z) of the accelerometers from the CG, ft, body axes.

    Raises
    ------
    ValueError
        A position is not three finite numbers.
    """

    vane_position_ft: tuple[float, float, float] = (0.0, 0.0, 0.0)
    accelerometer_position_ft: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for what in ("vane_position_ft", "accelerometer_position_ft"):
            value = tuple(getattr(self, what))
            if len(value) != 3:
                raise ValueError(f"{what} must be (x, y, z) in ft, got {value!r}")
            object.__setattr__(self, what, tuple(finite(f"{what}[{i}]", v) for i, v in enumerate(value)))

    @property
    def at_cg(self) -> bool:
        """True if every sensor is at the CG (nothing to move)."""
        return self.vane_position_ft == (0.0, 0.0, 0.0) and self.accelerometer_position_ft == (0.0, 0.0, 0.0)

    def as_dict(self) -> dict:
        """The positions, as lists (for a record's attrs and JSON).

        Returns
        -------
        dict
            ``vane_position_ft`` and ``accelerometer_position_ft``.
        """
        return {
            "vane_position_ft": list(self.vane_position_ft),
            "accelerometer_position_ft": list(self.accelerometer_position_ft),
        }

    @classmethod
    def from_attrs(cls, attrs: Mapping) -> Installation:
        """The installation a record's ``attrs`` name (at the CG if they name none).

        Parameters
        ----------
        attrs : mapping
            A measurement frame's attrs; ``attrs["installation"]`` as :meth:`as_dict` writes it.

        Returns
        -------
        Installation
        """
        given = attrs.get("installation") or {}
        return cls(**{k: tuple(v) for k, v in given.items()})


def true_airspeed_fps(calibrated_kts: np.ndarray, altitude_ft: np.ndarray) -> np.ndarray:
    """True airspeed from calibrated airspeed and altitude in the standard atmosphere, the
    calibrated taken as equivalent (at 125 KCAS and 15,000 ft they differ by 0.3 %, which
    moves the kinematic terms by as much of themselves).

    Parameters
    ----------
    calibrated_kts, altitude_ft : numpy.ndarray
        Calibrated airspeed, kn, and pressure altitude, ft (troposphere).

    Returns
    -------
    numpy.ndarray
        True airspeed, ft/s.
    """
    density_ratio = isa_density_ratio(np.asarray(altitude_ft, dtype=float))
    return np.asarray(calibrated_kts, dtype=float) * KTS_TO_FPS / np.sqrt(density_ratio)


def increments(
    rates: np.ndarray,
    rate_derivatives: np.ndarray,
    calibrated_kts: np.ndarray,
    altitude_ft: np.ndarray,
    vane_ft: Sequence[float],
    accelerometer_ft: Sequence[float],
) -> dict[str, np.ndarray]:
    """What each moved channel reads at its sensor beyond the CG's value, by rigid-body kinematics.

    The vane reads alpha + (p y - q x) / V and beta + (r x - p z) / V, the pitot V + (q z - r y)
    (its u-component, in calibrated knots); an accelerometer at r senses the CG's specific
    force plus omega-dot x r + omega x (omega x r): nz (up) loses its z component, nx gains
    its x component, over g.

    Parameters
    ----------
    rates : numpy.ndarray
        (n, 3) body rates p, q, r, rad/s.
    rate_derivatives : numpy.ndarray
        (n, 3) their time derivatives, rad/s^2.
    calibrated_kts, altitude_ft : numpy.ndarray
        (n,) calibrated airspeed, kn, and altitude, ft.
    vane_ft, accelerometer_ft : sequence of float
        (x, y, z) of the boom and of the accelerometers, ft from the CG, body axes.

    Returns
    -------
    dict of str to numpy.ndarray
        For each channel of :data:`MOVED`, the increment (in the channel's unit).
    """
    p, q, r = rates[:, 0], rates[:, 1], rates[:, 2]
    speed = true_airspeed_fps(calibrated_kts, altitude_ft)
    x, y, z = (float(v) for v in vane_ft)
    ratio = np.asarray(calibrated_kts, dtype=float) * KTS_TO_FPS / speed  # calibrated over true
    at = np.asarray([float(v) for v in accelerometer_ft])
    extra = np.cross(rate_derivatives, at) + np.cross(rates, np.cross(rates, np.broadcast_to(at, rates.shape)))
    return {
        "alpha_deg": np.degrees((p * y - q * x) / speed),
        "beta_deg": np.degrees((r * x - p * z) / speed),
        "calibrated_airspeed_kts": (q * z - r * y) * ratio / KTS_TO_FPS,
        "nx_g": extra[:, 0] / G_FTPS2,
        "nz_g": -extra[:, 2] / G_FTPS2,
    }


def _on_times(frame: pd.DataFrame, channel: str, times: np.ndarray) -> np.ndarray:
    """``channel``'s own samples (its NaNs, the rows it was not sampled at, left out),
    interpolated linearly at ``times``."""
    kept = frame[channel].notna().to_numpy()
    t = frame.index.to_numpy(dtype=float)[kept]
    return np.interp(times, t, frame[channel].to_numpy(dtype=float)[kept])


def to_cg(measurements: pd.DataFrame, installation: Installation) -> pd.DataFrame:
    """The record's vane, pitot and accelerometer readings moved to the CG.

    Each moved channel keeps its own samples (a NaN stays a NaN); the rates, the airspeed
    and the altitude it needs are each channel's own samples interpolated at its times,
    the rates' derivatives their central differences on the gyros' own grid. The increments
    are evaluated with the measured airspeed (the pitot's own, off the CG: the difference is
    second order).

    Parameters
    ----------
    measurements : pandas.DataFrame
        A record indexed by ``time_sec`` with the rates, the moved channels, the airspeed and
        the altitude.
    installation : Installation
        Where the sensors are.

    Returns
    -------
    pandas.DataFrame
        A copy, its moved channels at the CG (the same frame's copy if every sensor is at
        the CG); attrs kept.
    """
    out = measurements.copy()
    if installation.at_cg:
        return out
    t_all = measurements.index.to_numpy(dtype=float)
    derivative = {}
    for rate in RATES:
        kept = measurements[rate].notna().to_numpy()
        t = t_all[kept]
        values = measurements[rate].to_numpy(dtype=float)[kept]
        derivative[rate] = (t, np.gradient(values, t) if len(t) > 2 else np.zeros_like(values))
    for channel in MOVED:
        rows = measurements[channel].notna().to_numpy()
        times = t_all[rows]
        rates = np.stack([_on_times(measurements, rate, times) for rate in RATES], axis=1)
        rate_dots = np.stack([np.interp(times, *derivative[rate]) for rate in RATES], axis=1)
        add = increments(
            rates,
            rate_dots,
            _on_times(measurements, "calibrated_airspeed_kts", times),
            _on_times(measurements, "altitude_ft", times),
            installation.vane_position_ft,
            installation.accelerometer_position_ft,
        )[channel]
        column = out[channel].to_numpy(dtype=float).copy()
        column[rows] -= add
        out[channel] = column
    return out
