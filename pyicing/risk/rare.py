"""Rare events: P(loc_margin < level) by OpenTURNS' subset simulation, importance sampling or Monte Carlo.

The limit state is the flight's ``loc_margin`` (< 0 iff loss of control) over the random
inputs' joint distribution (:func:`pyicing.risk.inputs.joint_distribution`); the event is
``loc_margin < level`` (default 0: a loss of control; a level above 0 is a stated
shortfall of margin, a shallower event on the same margin, :func:`check_level`). The
estimators are OpenTURNS' own:

* ``subset``: ``ot.SubsetSampling`` (Au & Beck 2001), conditional probability 0.1,
  ``samples`` runs per level;
* ``importance``: ``ot.FORM`` (Cobyla, from the median) for the design point, then
  ``ot.PostAnalyticalImportanceSampling`` around it, ``samples`` runs;
* ``monte-carlo``: ``ot.ProbabilitySimulationAlgorithm`` on a Monte Carlo experiment,
  ``samples`` runs: the brute force the others are checked against where it reaches.

:func:`from_campaign` is the brute force from a campaign's store instead (its Clopper-Pearson
interval; one campaign answers every level, and it resumes after a kill).

A run without a margin (NaN: not trimmed) counts as no loss of control, as its ``loc``
does in a campaign (OpenTURNS gets +inf; ``details["runs_without_margin"]`` counts them).
The interval of importance sampling and Monte Carlo is OpenTURNS'
(``getProbabilityDistribution()``: a normal of the estimate's standard deviation, its
bilateral 95 % interval, the low end clipped at 0). Subset simulation's is log-normal
(:func:`log_normal_interval`), its coefficient of variation Au & Beck's over every level,
the chains' correlation counted (:func:`level_coefficients_of_variation`: OpenTURNS leaves
the first level out); OpenTURNS' normal interval is kept in ``details["normal_interval"]``
and Au & Beck's upper bound in ``details["bound_interval"]``. The seed is OpenTURNS' random generator's,
set before the run: the same seed, the same estimate bit for bit. Runs are evaluated in
blocks (``block_size``) on a resident flight in this process (``workers=1``) or on a
local pool or a Dask cluster (:func:`pyicing.risk.campaign.fly_chunk`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.checks import finite, whole
from ..studies.runner import DaskPool, LocalPool, check_workers
from . import inputs
from .campaign import PHASES, default_flight, flight_name, fly_chunk, resident_flight
from .probabilities import CONFIDENCE

METHODS = ("subset", "importance", "monte-carlo")
CONDITIONAL_PROBABILITY = 0.1  # subset simulation's level probability (Au & Beck's usual 0.1)
# loc_margin is at most 1 (every axis margin is 1 at its reference and less elsewhere,
# pyicing.risk.envelopes), so loc_margin < 1 holds in (almost) every run: no rare event.
MARGIN_MAX = 1.0


def level_coefficients_of_variation(level_probabilities, gammas, samples: int) -> list[float]:
    """Each subset level's coefficient of variation, ``delta_i`` (Au & Beck 2001, eq. 29).

    Au & Beck (2001, Probabilistic Engineering Mechanics 16, 263-277, eqs. 19 and 29) give
    the estimate's squared coefficient of variation as the sum of ``delta_i^2`` over every
    level (the levels' estimates taken as uncorrelated: the lower bound; the upper, fully
    correlated, is ``(sum delta_i)^2``). OpenTURNS' ``SubsetSampling`` (1.28) sums the
    conditional levels only (its first entry in ``getCoefficientOfVariationPerStep`` is 0
    whenever a second level follows), so :func:`estimate` sums these instead.

    Parameters
    ----------
    level_probabilities : sequence of float
        OpenTURNS' cumulative estimates after each level (``getProbabilityEstimatePerStep``);
        the conditional probabilities ``q_i`` are their ratios.
    gammas : sequence of float
        Each level's chain-correlation factor (``getGammaPerStep``; 0 for the first).
    samples : int
        Runs per level, ``N``.

    Returns
    -------
    list of float
        ``delta_i = sqrt((1 + gamma_i) (1 - q_i) / (q_i N))``, the first level's with
        ``gamma_1 = 0`` (plain Monte Carlo).

    Raises
    ------
    ValueError
        Lengths that differ, or a level probability not in (0, 1].
    """
    whole("samples", samples, 1)
    cumulative = [float(v) for v in level_probabilities]
    gammas = [float(v) for v in gammas]
    if len(cumulative) != len(gammas) or not cumulative:
        raise ValueError(
            f"level_probabilities and gammas must have one entry per level, got {len(cumulative)} and {len(gammas)}"
        )
    q = [cumulative[0]] + [cumulative[i] / cumulative[i - 1] for i in range(1, len(cumulative))]
    if not all(0.0 < v <= 1.0 for v in q):
        raise ValueError(f"each level's conditional probability must be in (0, 1], got {q}")
    gammas[0] = 0.0
    return [float(np.sqrt((1.0 + g) * (1.0 - v) / (v * samples))) for g, v in zip(gammas, q, strict=True)]


def log_normal_interval(probability: float, delta: float, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """``P exp(-/+ z sigma)``, ``sigma^2 = ln(1 + delta^2)``: the log-normal interval of an estimate.

    Parameters
    ----------
    probability : float
        The estimate ``P`` (0 gives ``(0, inf)``: no upper end from it).
    delta : float
        Its coefficient of variation.
    confidence : float, optional
        The coverage (default 0.95).

    Returns
    -------
    tuple of float
        ``(low, high)``.
    """
    from scipy.stats import norm

    alpha = 1.0 - finite("confidence", confidence, bounds=(0.0, 1.0))
    if not probability > 0.0:
        return 0.0, float("inf")
    sigma = float(np.sqrt(np.log1p(float(delta) ** 2)))
    z = float(norm.ppf(1.0 - alpha / 2.0))
    return probability * float(np.exp(-z * sigma)), probability * float(np.exp(z * sigma))


def check_level(level) -> float:
    """The event's level: ``loc_margin < level`` is the event, ``level`` finite and below 1.

    Parameters
    ----------
    level : float
        The margin below which a run is an event (0: a loss of control).

    Returns
    -------
    float
        ``level``.

    Raises
    ------
    ValueError
        ``level`` not a finite number below :data:`MARGIN_MAX` (one line).
    """
    level = finite("level", level)
    if not level < MARGIN_MAX:
        raise ValueError(f"level must be below {MARGIN_MAX:g} (loc_margin is at most 1: every run), got {level!r}")
    return level


@dataclass
class RareResult:
    """A rare-event estimate.

    Parameters
    ----------
    method : str
        One of :data:`METHODS`.
    probability : float
        The estimate of P(loc_margin < level) (``details["level"]``).
    low, high : float
        Its 95 % interval (module docstring).
    coefficient_of_variation : float
        The estimate's standard deviation over it (subset simulation: every level's,
        :func:`level_coefficients_of_variation`).
    runs : int
        Flights evaluated.
    seed : int
        OpenTURNS' seed.
    details : dict
        Method-specific: subset simulation's levels (thresholds, probabilities); FORM's
        design point and reliability index.
    """

    method: str
    probability: float
    low: float
    high: float
    coefficient_of_variation: float
    runs: int
    seed: int
    details: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        """The result as a JSON-ready dict.

        Returns
        -------
        dict
            Every field.
        """
        return {
            "method": self.method,
            "probability": self.probability,
            "low": self.low,
            "high": self.high,
            "coefficient_of_variation": self.coefficient_of_variation,
            "runs": self.runs,
            "seed": self.seed,
            "details": self.details,
        }


class _Evaluator:
    """loc_margin of a block of input vectors, in this process or on a pool."""

    def __init__(self, flight, phase, root, duration_sec, fixed, workers, scheduler, block_size):
        self.flight, self.phase, self.root, self.duration_sec = flight, phase, root, duration_sec
        self.fixed = fixed
        self.names = [i.name for i in inputs.random_inputs(fixed)]
        self.block_size = block_size
        self.pool = None
        if scheduler is not None:
            self.pool = DaskPool(scheduler)
        elif workers > 1:
            self.pool = LocalPool(workers)
        self.runs = 0
        self.not_ok = 0

    def samples(self, x: np.ndarray) -> list[dict]:
        """The samples at OpenTURNS' input vectors (a seed's uniform made its whole number)."""
        out = []
        for row in x:
            sample = {}
            for entry in inputs.catalog():
                if entry.name in self.fixed:
                    sample[entry.name] = self.fixed[entry.name]
                else:
                    value = float(row[self.names.index(entry.name)])
                    sample[entry.name] = int(entry.values(np.array([value]))[0]) if entry.kind == "seed" else value
            out.append(sample)
        return out

    def __call__(self, x) -> list[list[float]]:
        x = np.asarray(x, dtype=float)
        samples = self.samples(x)
        self.runs += len(samples)
        if self.pool is None:
            model = resident_flight(self.flight, self.phase, self.root)
            rows = [model.run(s, duration_sec=self.duration_sec) for s in samples]
        else:
            step = max(1, -(-len(samples) // self.pool.capacity))
            futures = [
                self.pool.submit(
                    fly_chunk, self.flight, self.phase, self.root, samples[k : k + step], self.duration_sec
                )
                for k in range(0, len(samples), step)
            ]
            rows = [row for f in futures for row in f.result()]
        margins = [float(r["loc_margin"]) for r in rows]
        # a run with no margin (not trimmed: NaN) is no loss of control, as its ``loc`` says in
        # the campaign; OpenTURNS is handed +inf for it, and the runs are counted
        self.not_ok += sum(not np.isfinite(m) for m in margins)
        return [[m if np.isfinite(m) else float("inf")] for m in margins]

    def close(self):
        if self.pool is not None:
            self.pool.close()


def estimate(
    method: str = "subset",
    *,
    samples: int = 1000,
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
) -> RareResult:
    """P(loc_margin < level) by ``method``, with its 95 % interval.

    Parameters
    ----------
    method : str, optional
        ``subset`` (default), ``importance`` or ``monte-carlo``.
    samples : int, optional
        Runs per subset level, or the importance / Monte Carlo sample size.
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
        Runs handed to the flights at once.
    level : float, optional
        The event is ``loc_margin < level`` (default 0: a loss of control; :func:`check_level`).

    Returns
    -------
    RareResult
        The estimate, its interval, the runs it took.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    whole("samples", samples, 10)
    whole("seed", seed, 0)
    if phase not in PHASES:
        raise ValueError(f"phase must be one of {', '.join(PHASES)}, got {phase!r}")
    finite("duration_sec", duration_sec, positive=True)
    fixed = inputs.check_fixed(fixed)
    workers = check_workers(workers)
    whole("block_size", block_size, 1)
    level = check_level(level)
    import openturns as ot

    flight = default_flight() if flight is None else flight
    evaluator = _Evaluator(flight, phase, root, duration_sec, fixed, workers, scheduler, block_size)
    try:
        distribution = inputs.joint_distribution(fixed)
        dimension = distribution.getDimension()
        g = ot.PythonFunction(dimension, 1, func_sample=evaluator)
        g = ot.MemoizeFunction(g)
        event = ot.ThresholdEvent(ot.CompositeRandomVector(g, ot.RandomVector(distribution)), ot.Less(), level)
        ot.RandomGenerator.SetSeed(seed)
        details: dict = {}
        if method == "subset":
            algo = ot.SubsetSampling(event)
            algo.setMaximumOuterSampling(samples)
            algo.setBlockSize(1)
            algo.setConditionalProbability(CONDITIONAL_PROBABILITY)
            algo.run()
            details = {
                "levels": int(algo.getStepsNumber()),
                "thresholds": [float(v) for v in algo.getThresholdPerStep()],
                "level_probabilities": [float(v) for v in algo.getProbabilityEstimatePerStep()],
                # OpenTURNS' cumulative coefficient of variation after each level, and each
                # level's chain-correlation factor gamma (Au & Beck 2001, eq. 29)
                "coefficient_of_variation_per_level": [float(v) for v in algo.getCoefficientOfVariationPerStep()],
                "gammas": [float(v) for v in algo.getGammaPerStep()],
                "samples_per_level": samples,
                "conditional_probability": CONDITIONAL_PROBABILITY,
            }
        else:
            if method == "importance":
                solver = ot.Cobyla()
                solver.setStartingPoint(distribution.getMean())
                form = ot.FORM(solver, event)
                form.run()
                design = form.getResult()
                details = {
                    "design_point": dict(
                        zip(
                            distribution.getDescription(),
                            (float(v) for v in design.getPhysicalSpaceDesignPoint()),
                            strict=True,
                        )
                    ),
                    "reliability_index": float(design.getHasoferReliabilityIndex()),
                    "form_probability": float(design.getEventProbability()),
                    "form_runs": evaluator.runs,
                }
                algo = ot.PostAnalyticalImportanceSampling(design)
            else:
                algo = ot.ProbabilitySimulationAlgorithm(event, ot.MonteCarloExperiment())
            algo.setMaximumOuterSampling(max(1, samples // block_size))
            algo.setBlockSize(block_size)
            algo.setMaximumCoefficientOfVariation(-1.0)  # run every sample asked for
            algo.run()
        result = algo.getResult()
    finally:
        evaluator.close()
    p = float(result.getProbabilityEstimate())
    interval = result.getProbabilityDistribution().computeBilateralConfidenceInterval(CONFIDENCE)
    low, high = max(0.0, float(interval.getLowerBound()[0])), float(interval.getUpperBound()[0])
    cov = float(result.getCoefficientOfVariation()) if p > 0 else float("inf")
    if method == "subset":
        # the result's interval is log-normal, every level counted (OpenTURNS leaves out the
        # first); OpenTURNS' normal one is kept, and Au & Beck's upper bound (sum of delta_i)
        details["normal_interval"] = [low, high]
        details["openturns_coefficient_of_variation"] = cov
        deltas = [float("inf")]
        if p > 0:
            deltas = level_coefficients_of_variation(details["level_probabilities"], details["gammas"], samples)
        cov = float(np.sqrt(np.sum(np.square(deltas))))
        low, high = log_normal_interval(p, cov, CONFIDENCE)
        details["interval"] = "log-normal, every level counted"
        details["bound_coefficient_of_variation"] = float(np.sum(deltas))
        details["bound_interval"] = list(log_normal_interval(p, float(np.sum(deltas)), CONFIDENCE))
    else:
        details["interval"] = "normal (OpenTURNS), low end clipped at 0"
    low, high = interval_of_no_event(p, low, high, details)
    details["flight"] = flight_name(flight)
    details["runs_without_margin"] = evaluator.not_ok
    details["level"] = level
    return RareResult(method, p, low, high, cov, evaluator.runs, seed, details)


def interval_of_no_event(probability: float, low: float, high: float, details: dict) -> tuple[float, float]:
    """The interval, opened upward when no run was an event.

    With no event every method's interval is OpenTURNS' zero-width 0 .. 0 (a normal of a
    zero standard deviation; the log-normal of an estimate of 0), which would read as a
    certainty. The runs bound nothing from above then: the upper end is made infinite and
    ``details["interval"]`` says so.

    Parameters
    ----------
    probability, low, high : float
        The estimate and its interval as computed.
    details : dict
        The result's details, annotated in place when there is no event.

    Returns
    -------
    low, high : float
        The interval to report.
    """
    if probability > 0:
        return low, high
    details["interval"] = "none: no run was an event, so the runs give no upper bound"
    return 0.0, float("inf")


def from_campaign(table, level: float = 0.0, seed: int | None = None) -> RareResult:
    """P(loc_margin < level) by brute force: the share of a campaign's runs below the level,
    with its 95 % Clopper-Pearson interval (:func:`pyicing.risk.probabilities.interval`).

    A run without a margin (NaN: not trimmed) is no event, as in :func:`estimate`. The
    campaign's store keeps every run's margin, so one campaign answers any level.

    Parameters
    ----------
    table : pandas.DataFrame
        A campaign's table (:func:`pyicing.risk.campaign.run_campaign`), with ``loc_margin``.
    level : float, optional
        The event is ``loc_margin < level`` (:func:`check_level`; default 0).
    seed : int, optional
        The campaign's seed, recorded in the result.

    Returns
    -------
    RareResult
        Method ``monte-carlo``; ``details`` holds ``events``, ``interval``
        (``clopper-pearson``), ``runs_without_margin`` and ``level``. The coefficient of
        variation is the binomial one, ``sqrt((1 - p) / (n p))`` (inf at no event).

    Raises
    ------
    ValueError
        A bad level, or a table without runs or without ``loc_margin``.
    """
    from .probabilities import interval

    level = check_level(level)
    if "loc_margin" not in getattr(table, "columns", ()) or len(table) == 0:
        raise ValueError("the campaign's table must hold runs with a loc_margin column")
    margin = np.asarray(table["loc_margin"], dtype=float)
    runs = int(margin.size)
    events = int(np.sum(margin < level))  # NaN < level is False: no margin, no event
    p = events / runs
    low, high = interval(events, runs)
    cov = float(np.sqrt((1.0 - p) / (runs * p))) if events else float("inf")
    details = {
        "events": events,
        "interval": "clopper-pearson",
        "runs_without_margin": int(np.sum(~np.isfinite(margin))),
        "level": level,
    }
    return RareResult("monte-carlo", p, float(low), float(high), cov, runs, -1 if seed is None else seed, details)
