"""The paper's published linear models (the Appendix), as python-control systems."""

from __future__ import annotations

import control
import numpy as np

from ..flight.linearize import LONGITUDINAL_INPUTS, LONGITUDINAL_STATES
from .numbers import paper

CONDITIONS = ("FC1", "FC2")


def paper_linear_model(condition: str) -> control.StateSpace:
    """Appendix model of the paper at ``condition``, its signals named as ``linearize`` names them.

    The names are those of :func:`pyicing.flight.linearize.linearize`.

    Parameters
    ----------
    condition : str
        'FC1' or 'FC2' (anything else is a ValueError).

    Returns
    -------
    control.StateSpace
        The Appendix A and B, every state an output (C the identity, D zero).
    """
    if condition not in CONDITIONS:
        raise ValueError(f"condition must be one of {CONDITIONS}, got {condition!r}")
    ref = paper().appendix(condition)
    return control.ss(
        ref.a_matrix(),
        ref.b_matrix(),
        np.eye(4),
        np.zeros((4, 2)),
        states=list(LONGITUDINAL_STATES),
        inputs=list(LONGITUDINAL_INPUTS),
        outputs=list(LONGITUDINAL_STATES),
        name=f"paper_{condition.lower()}",
    )
