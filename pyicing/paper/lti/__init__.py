"""The paper's own method, kept beside the JSBSim model as a reference.

This is the one place where Python computes aerodynamics: it is the paper's LTI method
(Sections II-IV), reconstructed so that JSBSim's results can be compared with it.

* Linear models: the Appendix's A and B at FC1; at Table 3 (for which the paper prints
  no model) the paper's procedure, dimensional stability-axis derivatives from the
  nondimensional ones at that flight condition (Roskam's formulas, Eq. 3-7), with the
  nondimensional derivatives the Appendix implies (pyicing.paper.derivation).
* Discretization, Eq. (13)-(15): Phi = e^(A h), Gamma = (int_0^h e^(A t) dt) B, through
  the matrix exponential of the augmented matrix [[A, B], [0, 0]].
* Icing, Eq. (16)-(17): each dimensional derivative times (1 + eta f_ice), split between
  wing and tail by the paper's 20 % tail proportion (Eq. 18-21), total drag +15 % eta.
  Ice also changes the lift and moment at the trim point, which a perturbation model
  must carry as constant inputs (that is how the iced airplane finds its new trim).
  The +15 % drag enters X_u and the CD output but, as in a perturbation model built the
  paper's way, not the force balance (optional: ``drag_force=True``).
* The same pilot as the JSBSim runs (the climb pilot's PI law on airspeed, the elevator
  inputs), stepped with the same rate.
"""

from .models import (
    CHORD_FT,
    DRAG_INCREASE,
    F_ICE,
    PAPER_TAIL_SHARE,
    WING_AREA_FT2,
    LinearCondition,
    fc1_condition,
    iced_model,
    table3_condition,
    thrust_per_lever_lbs,
)
from .simulation import climb_pilot_gains, discretize, simulate, simulate_open_loop

__all__ = [
    "CHORD_FT",
    "DRAG_INCREASE",
    "F_ICE",
    "PAPER_TAIL_SHARE",
    "WING_AREA_FT2",
    "LinearCondition",
    "climb_pilot_gains",
    "discretize",
    "fc1_condition",
    "iced_model",
    "simulate",
    "simulate_open_loop",
    "table3_condition",
    "thrust_per_lever_lbs",
]
