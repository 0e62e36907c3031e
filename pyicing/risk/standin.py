"""An analytic stand-in for :class:`pyicing.risk.flight.RiskFlight`: the same interface, exact probabilities.

Each input ``x_i`` is mapped to a standard normal ``z_i = Phi^-1(F_i(x_i))`` through its
catalog distribution (:mod:`pyicing.risk.inputs`; an absent key is the median, z = 0), and
every margin is linear in ``z``: ``loc_margin = beta - a . z`` with ``|a| = 1``, so
``P(LOC) = Phi(-beta)`` exactly, the Sobol indices of ``loc_margin`` are ``a_i^2`` (first
and total order alike: an additive function of independent inputs), and the probability
of LOC at a fixed wing severity ``s`` is ``Phi(-(beta - a_w Phi^-1(s)) / sqrt(1 - a_w^2))``.
Each envelope's margin is ``beta_k - a . z`` with its own ``beta_k``. It checks the
campaign, the rare-event methods and the sensitivity analysis against numbers known
exactly; it is no airplane. ``loc`` here is ``loc_margin < 0``, not three envelopes at once.
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.special import ndtri
from scipy.stats import norm

from .envelopes import ENVELOPES
from .inputs import catalog, names
from .phases import PHASES

# The weights of the inputs in every margin (normalised to |a| = 1 below): the ice first,
# then turbulence; arbitrary, chosen only so that every input matters and none equally.
WEIGHTS = {
    "wing_severity": 0.6,
    "tail_severity": 0.5,
    "wing_asymmetry": 0.2,
    "vertical_tail_severity": 0.1,
    "turbulence_w20_kt": 0.4,
    "turbulence_seed": 0.2,
    "weight_lb": 0.15,
    "cg_percent_mac": 0.25,
    "pilot_gain_factor": 0.15,
    "pilot_delay_sec": 0.3,
    "event_time_sec": 0.05,
}
# A second shape, like the airplane's departures: the brute-force campaign's losses of control
# (docs/risk.md, "Rare events on the airplane") are pilots of a high gain factor (1.6-2.0),
# mostly an aft CG and a long delay; here the gain dominates, the CG and delay follow, the
# rest is small. Arbitrary beyond that ordering; it checks importance sampling's proposal
# (pyicing.risk.importance) on a failure domain of the airplane's shape, the answer exact.
DEPARTURE_WEIGHTS = {
    "wing_severity": 0.05,
    "tail_severity": 0.05,
    "wing_asymmetry": 0.02,
    "vertical_tail_severity": 0.02,
    "turbulence_w20_kt": 0.1,
    "turbulence_seed": 0.05,
    "weight_lb": 0.05,
    "cg_percent_mac": 0.3,
    "pilot_gain_factor": 0.9,
    "pilot_delay_sec": 0.2,
    "event_time_sec": 0.0,
}
SHAPES = {"ice": WEIGHTS, "departure": DEPARTURE_WEIGHTS}
ENVELOPE_BETAS = (2.0, 2.5, 3.0, 2.2, 2.8)  # each envelope's beta_k: P = Phi(-beta_k)
BETA_1E3 = float(-norm.ppf(1e-3))  # beta of P(LOC) = 1e-3


def weights(shape: str = "ice") -> np.ndarray:
    """The weights ``a`` of the inputs, in catalog order, normalised to unit length.

    Parameters
    ----------
    shape : str, optional
        ``ice`` (default: :data:`WEIGHTS`) or ``departure`` (:data:`DEPARTURE_WEIGHTS`).

    Returns
    -------
    numpy.ndarray
        ``a``, ``|a| = 1``.

    Raises
    ------
    ValueError
        An unknown shape.
    """
    if shape not in SHAPES:
        raise ValueError(f"shape must be one of {', '.join(SHAPES)}, got {shape!r}")
    a = np.array([SHAPES[shape][n] for n in names()], dtype=float)
    return a / np.linalg.norm(a)


def exact_probability(beta: float) -> float:
    """``P(beta - a . z < 0) = Phi(-beta)`` for standard normal ``z`` and ``|a| = 1``.

    Parameters
    ----------
    beta : float
        The margin's constant.

    Returns
    -------
    float
        The exact probability.
    """
    return float(norm.cdf(-beta))


def exact_probability_at(name: str, value: float, beta: float) -> float:
    """The exact probability of LOC with input ``name`` held at ``value``, the others random.

    Parameters
    ----------
    name : str
        A catalog input.
    value : float
        Its value.
    beta : float
        The margin's constant.

    Returns
    -------
    float
        ``Phi(-(beta - a_i z_i) / sqrt(1 - a_i^2))``.
    """
    k = names().index(name)
    a = weights()
    z = float(norm.ppf(catalog()[k].probabilities(np.array([value]))[0]))
    return float(norm.cdf(-(beta - a[k] * z) / math.sqrt(1.0 - a[k] ** 2)))


class AnalyticFlight:
    """The stand-in run: ``RiskFlight``'s interface, its margins linear in the inputs' normal scores.

    Parameters
    ----------
    phase : str, optional
        Recorded only (one of :data:`pyicing.risk.phases.PHASES`).
    root : Path, optional
        Ignored (there is no model).
    beta : float, optional
        ``loc_margin = beta - a . z``: P(LOC) = Phi(-beta) (default 1e-3).
    sleep_sec : float, optional
        Seconds to wait per run (a slow run, for the interruption tests); default 0.
    shape : str, optional
        The weights ``a``: ``ice`` (default) or ``departure`` (:func:`weights`).
    """

    def __init__(
        self, phase: str = "climb", root=None, beta: float = BETA_1E3, sleep_sec: float = 0.0, shape: str = "ice"
    ):
        if phase not in PHASES:
            raise ValueError(f"phase must be one of {', '.join(PHASES)}, got {phase!r}")
        self._a = weights(shape)
        self.phase = phase
        self.beta = float(beta)
        self.sleep_sec = float(sleep_sec)
        self._inputs = catalog()
        self._cdfs = [None if e.kind == "seed" else e.distribution().computeCDF for e in self._inputs]

    def scores(self, sample: dict) -> np.ndarray:
        """The inputs' standard normal scores ``z`` (absent: 0; ``ValueError`` for an unknown key).

        Parameters
        ----------
        sample : dict
            Input name to value.

        Returns
        -------
        numpy.ndarray
            ``z`` in catalog order.
        """
        unknown = sorted(set(sample) - set(names()))
        if unknown:
            raise ValueError(f"unknown sample keys {unknown}; the inputs are {', '.join(names())}")
        p = np.full(len(self._inputs), 0.5)  # an absent input is at its median
        for k, entry in enumerate(self._inputs):
            if entry.name in sample:
                x = float(sample[entry.name])
                p[k] = float(entry.probabilities(np.array([x]))[0]) if self._cdfs[k] is None else self._cdfs[k](x)
        return ndtri(np.clip(p, 1e-300, 1.0 - 1e-16))

    def margin_history(self, sample: dict, duration_sec: float = 100.0):
        """Each envelope's margin over time: from ``beta_k`` at 0 straight to the run's margin at the end.

        Parameters
        ----------
        sample : dict
            Input name to value.
        duration_sec : float, optional
            The time axis' length, s.

        Returns
        -------
        pandas.DataFrame
            Indexed by ``time_sec`` (41 samples), one column per envelope.
        """
        import pandas as pd

        row = self.run(sample, duration_sec)
        fraction = np.linspace(0.0, 1.0, 41)
        return pd.DataFrame(
            {
                name: beta_k + fraction * (row[f"{name}_margin"] - beta_k)
                for name, beta_k in zip(ENVELOPES, ENVELOPE_BETAS, strict=True)
            },
            index=pd.Index(fraction * duration_sec, name="time_sec"),
        )

    def run(self, sample: dict, duration_sec: float = 100.0) -> dict:
        """One stand-in run: the interface's row.

        Parameters
        ----------
        sample : dict
            Input name to value.
        duration_sec : float, optional
            Recorded in nothing; the margins do not depend on it.

        Returns
        -------
        dict
            ``status``, ``loc``, ``loc_margin``, per envelope ``<name>``, ``<name>_sec`` and
            ``<name>_margin``, and the cost parts.
        """
        start = time.perf_counter()
        z = self.scores(sample)
        if self.sleep_sec:
            time.sleep(self.sleep_sec)
        load = float(self._a @ z)
        row: dict = {"status": "ok", "loc": bool(self.beta - load < 0.0), "loc_margin": self.beta - load}
        for name, beta_k in zip(ENVELOPES, ENVELOPE_BETAS, strict=True):
            margin = beta_k - load
            row[name] = bool(margin < 0.0)
            row[f"{name}_sec"] = 10.0 * max(0.0, -margin)  # a made-up time exceeded, growing with the overshoot
            row[f"{name}_margin"] = margin
        row.update(reset_sec=0.0, trim_sec=0.0, flight_sec=time.perf_counter() - start, metric_sec=0.0)
        return row
