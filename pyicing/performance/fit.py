"""Fit the powerplant's two uncertain constants to the 208B's published climb and cruise.

    python -m pyicing.performance.fit            # about 30 s; prints the fit and its residuals

The published figures (pyicing/data/poh_reference.toml): maximum rate of climb at sea
level, maximum cruise at 10,000 and 20,000 ft, service ceiling. The model's drag is fixed
beforehand (the Appendix's polar, docs/model.md, plus the cargo pod's buildup,
pyicing/paper/pod.py); the fit varies only

* ``powerplant/param/installed-efficiency``: the governed thrust over the isolated
  propeller table's (the sea-level climb is at the flat rating, so only thrust sets it);
* ``powerplant/param/thermo-power-ref-hp``: the ITT-limited power at sea-level static,
  which with the lapse law sets the power at altitude (the ceiling, the 20,000 ft cruise);
  ``idle-power-fraction`` follows it (50 shp idle at sea-level static, powerplant_data.py).

Two parameters, four figures: the residuals printed are a test of the model, not zero by
construction. Each figure is weighted by what it can be trusted to (25 ft/min, 2 kn, 300 ft;
a few of the POH's rounding steps). The model is measured through pyicing.performance.measure and the
parameters are written through the model's checked writes: nothing is recomputed here.
The printed values go into pyicing/performance/powerplant_data.py (INSTALLED_EFFICIENCY,
THERMO_POWER_REF_HP), from which pyicing.performance.propeller_tables prints the XML's constants.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from ..jsbsim.model import C208B
from .measure import measure_figure
from .powerplant_data import IDLE_SL_HP, INSTALLED_EFFICIENCY, THERMO_POWER_REF_HP
from .published import poh

FIGURES = ("max_rate_of_climb_sea_level", "max_cruise_10000_ft", "max_cruise_20000_ft", "service_ceiling")
WEIGHTS = {  # what each figure is trusted to (a few POH rounding steps)
    "max_rate_of_climb_sea_level": 25.0,
    "max_cruise_10000_ft": 2.0,
    "max_cruise_20000_ft": 2.0,
    "service_ceiling": 300.0,
}
START = (INSTALLED_EFFICIENCY, THERMO_POWER_REF_HP)


def measured(efficiency: float, p_ref_hp: float) -> dict[str, float]:
    """The four figures on a fresh model with the two constants written.

    The idle power fraction is written to follow ``p_ref_hp`` (the idle sea-level static
    power over it).

    Parameters
    ----------
    efficiency : float
        ``powerplant/param/installed-efficiency``: governed thrust over the isolated
        propeller table's.
    p_ref_hp : float
        ``powerplant/param/thermo-power-ref-hp``: the ITT-limited power at sea-level
        static, shp.

    Returns
    -------
    dict of str to float
        The model's value of each figure of :data:`FIGURES` (ft/min, KTAS, ft).
    """
    model = C208B()
    model.set("powerplant/param/installed-efficiency", efficiency)
    model.set("powerplant/param/thermo-power-ref-hp", p_ref_hp)
    model.set("powerplant/param/idle-power-fraction", IDLE_SL_HP / p_ref_hp)
    return {key: measure_figure(key, model).model for key in FIGURES}


def residuals(x: np.ndarray) -> np.ndarray:
    """The fit's residuals: each figure's model minus published, over its weight.

    Parameters
    ----------
    x : numpy.ndarray
        The installed efficiency and the sea-level-static ITT-limited power (shp).

    Returns
    -------
    numpy.ndarray
        One residual per figure of :data:`FIGURES`, divided by its :data:`WEIGHTS`.
    """
    values = measured(float(x[0]), float(x[1]))
    return np.array([(values[k] - poh().figure(k).value) / WEIGHTS[k] for k in FIGURES])


def main() -> None:
    """Fit the two constants from :data:`START` and print them and each figure's residual."""
    # The searches inside each measurement resolve 0.01 kn and 1 ft: steps of 0.3 % keep the
    # finite differences well above that.
    fit = least_squares(residuals, START, diff_step=3e-3, x_scale=(0.05, 50.0), bounds=((0.7, 700.0), (1.0, 1200.0)))
    efficiency, p_ref = fit.x
    where = "pyicing/performance/powerplant_data.py"
    print(f"installed-efficiency  {efficiency:.4f}  ({where} rounds to {round(efficiency, 3)})")
    print(f"thermo-power-ref-hp   {p_ref:.1f}  (rounds to {round(p_ref)})")
    rounded = measured(round(efficiency, 3), float(round(p_ref)))
    print(f"\n{'figure':<30}{'published':>10}{'model':>10}{'diff':>9}{'weight':>8}")
    for key in FIGURES:
        published = poh().figure(key).value
        print(f"{key:<30}{published:>10.0f}{rounded[key]:>10.1f}{rounded[key] - published:>+9.1f}{WEIGHTS[key]:>8.0f}")


if __name__ == "__main__":
    main()
