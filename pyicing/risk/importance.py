"""Rare events by importance sampling from a defensive mixture: OpenTURNS' estimator, exact weights.

``estimate`` gives P(loc_margin < level) by ``ot.ProbabilitySimulationAlgorithm`` on an
``ot.ImportanceSamplingExperiment`` whose instrumental distribution is an ``ot.Mixture``
of the nominal joint distribution (:func:`pyicing.risk.inputs.joint_distribution`) and a
few *shifted* copies of it, each the nominal with some inputs' marginals truncated to a
tail range (``ot.TruncatedDistribution`` of the nominal marginal). The likelihood ratio
OpenTURNS computes, ``w = f / q``, is then exactly

    w(x) = 1 / (alpha + sum_k c_k 1{x in R_k} / P_k)

(``alpha`` the nominal's share, ``c_k`` a component's, ``R_k`` its ranges, ``P_k`` their
nominal probability), at most ``1 / alpha`` anywhere: the nominal share makes it
*defensive* (Hesterberg 1995, Technometrics 37(2)): a failure outside every shifted range
costs variance but never an unbounded weight. The samples are independent draws from the
mixture, so the estimate is unbiased and OpenTURNS' interval (a normal of the estimate's
standard deviation, its bilateral 95 %, the low end clipped at 0) is a plain Monte Carlo
interval of the weighted indicator.

:data:`PROPOSALS` names the mixtures. ``departure`` (the airplane's) is chosen from the
development brute force (campaign seed 7001, docs/risk.md "Importance sampling"): every one
of its losses of control is a pilot of gain factor 1.61 or more, so two components truncate
the gain to its nominal's upper tail (at 1.5 and 1.75), and one puts the turbulence in its
severe bin, where the highest-intensity runs had the lowest margins at a nominal gain.

Beside the estimate, ``details`` holds the weight diagnostics (:func:`weight_diagnostics`):
the events, their weights' effective sample size (Kish), the largest event weight's share,
the events outside every shifted component, and the mean weight over all samples (1 in
expectation: a check of the proposal). ``levels`` asks for the estimate at further margins
from the same runs: OpenTURNS is run again with the same seed, so it draws the same inputs,
and the flights are cached (no run flown twice).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.checks import finite, whole
from ..studies.runner import check_workers
from . import inputs
from .campaign import PHASES, default_flight, flight_name
from .probabilities import CONFIDENCE
from .rare import RareResult, _Evaluator, check_level, interval_of_no_event

METHOD = "importance-mixture"


@dataclass(frozen=True)
class Proposal:
    """A defensive mixture: the nominal with share ``nominal_share``, and shifted components.

    Parameters
    ----------
    name : str
        Its name in :data:`PROPOSALS`.
    nominal_share : float
        ``alpha``, the nominal distribution's share of the mixture (in (0, 1)).
    components : tuple
        ``(share, ((input, low, high), ...))`` per shifted component: the nominal with each
        named input's marginal truncated to ``[low, high]``; the shares with
        ``nominal_share`` sum to 1.
    reason : str
        Why these ranges (where they come from).
    """

    name: str
    nominal_share: float
    components: tuple
    reason: str

    def check(self, names) -> Proposal:
        """The proposal if its shares and inputs are valid, or ``ValueError`` (one line).

        Parameters
        ----------
        names : sequence of str
            The random inputs' names (the held ones left out).

        Returns
        -------
        Proposal
            ``self``.
        """
        shares = [self.nominal_share] + [c[0] for c in self.components]
        if not 0.0 < self.nominal_share < 1.0 or any(s <= 0.0 for s in shares) or abs(sum(shares) - 1.0) > 1e-12:
            raise ValueError(f"proposal {self.name}: the shares must be > 0 and sum to 1, got {shares}")
        for _, ranges in self.components:
            for name, low, high in ranges:
                if name not in names:
                    raise ValueError(f"proposal {self.name}: {name} is not a random input (held, or unknown)")
                entry = inputs.by_name(name)
                if not entry.bounds[0] <= low < high <= entry.bounds[1]:
                    raise ValueError(
                        f"proposal {self.name}: {name}'s range [{low}, {high}] is not within {entry.bounds}"
                    )
        return self


def _turbulence_severe_bin() -> tuple[float, float]:
    edges = inputs.by_name("turbulence_w20_kt").parameters[:4]
    return float(edges[2]), float(edges[3])  # the moderate wind to the severe one: P = 1e-3 (MIL-F-8785C)


def proposals() -> dict[str, Proposal]:
    """The named proposals.

    Returns
    -------
    dict of str to Proposal
        ``departure``: the airplane's (module docstring; docs/risk.md "Importance sampling").
    """
    return {
        "departure": Proposal(
            "departure",
            0.1,
            (
                (0.4, (("pilot_gain_factor", 1.5, 2.0),)),
                (0.4, (("pilot_gain_factor", 1.75, 2.0),)),
                (0.1, (("turbulence_w20_kt", *_turbulence_severe_bin()),)),
            ),
            "brute force seed 7001 (development): every loss of control at a gain factor of 1.61 or more "
            "(1.5: below all of them; 1.75: the deeper ones); the severe-turbulence bin for the lowest margins "
            "at a nominal gain; the nominal 10 % bounds every weight by 10",
        ),
    }


PROPOSALS = tuple(proposals())


def mixture(proposal: Proposal, fixed: dict | None = None):
    """The proposal as OpenTURNS distributions: the nominal and the instrumental mixture.

    Parameters
    ----------
    proposal : Proposal
        The mixture's recipe.
    fixed : dict, optional
        Inputs held at a value (left out).

    Returns
    -------
    tuple
        ``(nominal, instrumental, probabilities)``: the ``JointDistribution``, the
        ``ot.Mixture``, and each shifted component's nominal probability ``P_k``.
    """
    import openturns as ot

    nominal = inputs.joint_distribution(fixed)
    names = list(nominal.getDescription())
    proposal.check(names)
    joint = getattr(ot, "JointDistribution", None) or ot.ComposedDistribution
    components, probabilities = [nominal], []
    for _, ranges in proposal.components:
        marginals = [nominal.getMarginal(k) for k in range(len(names))]
        p = 1.0
        for name, low, high in ranges:
            k = names.index(name)
            base = marginals[k]
            p *= float(base.computeCDF(high) - base.computeCDF(low))
            marginals[k] = ot.TruncatedDistribution(base, ot.Interval(low, high))
        shifted = joint(marginals)
        shifted.setDescription(names)
        components.append(shifted)
        probabilities.append(p)
    instrumental = ot.Mixture(components, [proposal.nominal_share] + [c[0] for c in proposal.components])
    instrumental.setDescription(names)
    return nominal, instrumental, probabilities


def weight_diagnostics(weights, events, nominal_share: float) -> dict:
    """The weights' diagnostics: how much the estimate rests on how few runs.

    Parameters
    ----------
    weights : array_like
        Every sample's likelihood ratio ``f / q``.
    events : array_like of bool
        Which samples are events.
    nominal_share : float
        ``alpha``: a weight of ``1 / alpha`` is a sample outside every shifted component.

    Returns
    -------
    dict
        ``events``; ``effective_events`` (Kish: ``(sum w)^2 / sum w^2`` over the events);
        ``largest_event_weight_share`` (the largest event weight over their sum; None
        without an event);
        ``events_outside_components`` (weight ``1 / alpha``); ``mean_weight`` (over every
        sample: 1 in expectation); ``effective_samples`` (Kish over every sample).
    """
    w = np.asarray(weights, dtype=float)
    hit = np.asarray(events, dtype=bool)
    we = w[hit]
    outside = np.isclose(we, 1.0 / nominal_share, rtol=1e-9, atol=0.0)
    return {
        "events": int(hit.sum()),
        "effective_events": float(we.sum() ** 2 / np.sum(we**2)) if we.size else 0.0,
        "largest_event_weight_share": float(we.max() / we.sum()) if we.size else None,
        "events_outside_components": int(outside.sum()),
        "mean_weight": float(w.mean()),
        "effective_samples": float(w.sum() ** 2 / np.sum(w**2)),
    }


class _Cached:
    """The flights' margins, each input vector flown once (OpenTURNS' runs at further levels hit it)."""

    def __init__(self, evaluator: _Evaluator):
        self.evaluator = evaluator
        self.margins: dict[bytes, float] = {}
        self.order: list[bytes] = []
        self.points: list[np.ndarray] = []

    def __call__(self, x) -> list[list[float]]:
        x = np.asarray(x, dtype=float)
        keys = [row.tobytes() for row in x]
        new = [k for k, key in enumerate(keys) if key not in self.margins]
        if new:
            for k, value in zip(new, self.evaluator(x[new]), strict=True):
                self.margins[keys[k]] = value[0]
                self.order.append(keys[k])
                self.points.append(x[k].copy())
        return [[self.margins[key]] for key in keys]


def check_levels(levels) -> tuple[float, ...]:
    """Further levels for the same runs, each as :func:`pyicing.risk.rare.check_level` allows.

    Parameters
    ----------
    levels : sequence of float or None
        The margins.

    Returns
    -------
    tuple of float
        The levels.
    """
    return tuple(check_level(v) for v in (levels or ()))


def estimate(
    *,
    samples: int = 4000,
    seed: int = 0,
    phase: str = "climb",
    duration_sec: float = 100.0,
    fixed: dict | None = None,
    flight=None,
    workers: int = 1,
    scheduler=None,
    root: Path | None = None,
    block_size: int = 100,
    level: float = 0.0,
    proposal: str = "departure",
    levels=None,
) -> RareResult:
    """P(loc_margin < level) by importance sampling from the defensive mixture ``proposal``.

    Parameters
    ----------
    samples : int, optional
        Runs (rounded down to a whole number of blocks).
    seed : int, optional
        OpenTURNS' seed.
    phase : str, optional
        The flight phase.
    duration_sec : float, optional
        Time flown per run, s.
    fixed : dict, optional
        Inputs held at a value.
    flight : type or functools.partial, optional
        The run class (default ``RiskFlight``).
    workers : int, optional
        Local processes (1: this process).
    scheduler : str or distributed.Client, optional
        A Dask scheduler instead.
    root : Path, optional
        The JSBSim root.
    block_size : int, optional
        Runs handed to the flights at once (OpenTURNS' block size).
    level : float, optional
        The event is ``loc_margin < level`` (default 0: a loss of control).
    proposal : str, optional
        One of :data:`PROPOSALS`.
    levels : sequence of float, optional
        Further levels estimated from the same runs (``details["levels"]``).

    Returns
    -------
    RareResult
        Method ``importance-mixture``: the estimate, OpenTURNS' interval, the runs;
        ``details`` the proposal, the weight diagnostics and any further levels.

    Raises
    ------
    ValueError
        A bad argument (one line, before any run).
    """
    whole("samples", samples, 10)
    whole("seed", seed, 0)
    if phase not in PHASES:
        raise ValueError(f"phase must be one of {', '.join(PHASES)}, got {phase!r}")
    finite("duration_sec", duration_sec, positive=True)
    fixed = inputs.check_fixed(fixed)
    workers = check_workers(workers)
    whole("block_size", block_size, 1)
    level = check_level(level)
    extra = check_levels(levels)
    if proposal not in PROPOSALS:
        raise ValueError(f"proposal must be one of {', '.join(PROPOSALS)}, got {proposal!r}")
    recipe = proposals()[proposal]
    import openturns as ot

    nominal, instrumental, probabilities = mixture(recipe, fixed)  # checks the proposal first
    flight = default_flight() if flight is None else flight
    evaluator = _Evaluator(flight, phase, root, duration_sec, fixed, workers, scheduler, block_size)
    cached = _Cached(evaluator)
    block = min(block_size, samples)
    outer = samples // block
    g = ot.PythonFunction(nominal.getDimension(), 1, func_sample=cached)
    vector = ot.CompositeRandomVector(g, ot.RandomVector(nominal))

    def run(at: float) -> tuple[float, float, float, float]:
        ot.RandomGenerator.SetSeed(seed)
        algo = ot.ProbabilitySimulationAlgorithm(
            ot.ThresholdEvent(vector, ot.Less(), at), ot.ImportanceSamplingExperiment(instrumental)
        )
        algo.setMaximumOuterSampling(outer)
        algo.setBlockSize(block)
        algo.setMaximumCoefficientOfVariation(-1.0)  # run every sample asked for
        algo.run()
        result = algo.getResult()
        p = float(result.getProbabilityEstimate())
        interval = result.getProbabilityDistribution().computeBilateralConfidenceInterval(CONFIDENCE)
        cov = float(result.getCoefficientOfVariation()) if p > 0 else float("inf")
        return p, max(0.0, float(interval.getLowerBound()[0])), float(interval.getUpperBound()[0]), cov

    try:
        p, low, high, cov = run(level)
        further = []
        for at in extra:
            q, lo, hi, c = run(at)
            further.append({"level": at, "probability": q, "low": lo, "high": hi, "coefficient_of_variation": c})
    finally:
        evaluator.close()
    x = ot.Sample(np.array(cached.points))
    w = np.asarray(nominal.computePDF(x), dtype=float).ravel() / np.asarray(instrumental.computePDF(x)).ravel()
    margins = np.array([cached.margins[key] for key in cached.order])
    details = {
        "proposal": recipe.name,
        "proposal_components": [
            {"share": share, "ranges": [list(r) for r in ranges], "nominal_probability": pk}
            for (share, ranges), pk in zip(recipe.components, probabilities, strict=True)
        ],
        "nominal_share": recipe.nominal_share,
        "interval": "normal (OpenTURNS), low end clipped at 0",
        "weights": weight_diagnostics(w, margins < level, recipe.nominal_share),
        "levels": [
            {**entry, "weights": weight_diagnostics(w, margins < entry["level"], recipe.nominal_share)}
            for entry in further
        ],
        "flight": flight_name(flight),
        "runs_without_margin": evaluator.not_ok,
        "level": level,
    }
    low, high = interval_of_no_event(p, low, high, details)
    for entry in details["levels"]:
        if entry["probability"] == 0:
            entry["high"] = float("inf")
    return RareResult(METHOD, p, low, high, cov, evaluator.runs, seed, details)
