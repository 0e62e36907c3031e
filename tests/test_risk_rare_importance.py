"""Importance sampling from a defensive mixture (issue 25): exact weights, and its interval's coverage.

``pyicing.risk.importance`` runs OpenTURNS' ``ProbabilitySimulationAlgorithm`` on an
``ImportanceSamplingExperiment`` whose instrumental distribution is a mixture of the nominal
and truncations of it. The checks: OpenTURNS' likelihood ratios against the mixture's
closed form (its components' probabilities from scipy, independently of OpenTURNS); the
further levels from the cache equal a run at that level; the coverage of the 95 % interval
and the estimator's unbiasedness on the analytic stand-in of the airplane's shape
(``shape="departure"``), whose probability is exact (docs/risk.md, "Importance sampling").
The coverage studies' seeds (3001-3200, 4001-4200) are fresh: the thresholds below were
committed before they were run; seed 1 was used while writing the module (development).
"""

from __future__ import annotations

import math
from functools import partial

import numpy as np
import pytest
from scipy.stats import binom, norm

from pyicing.risk import importance, inputs
from pyicing.risk.standin import AnalyticFlight, exact_probability

pytest.importorskip("openturns")


def _standin(probability: float):
    return partial(AnalyticFlight, beta=float(-norm.ppf(probability)), shape="departure")


def test_openturns_weights_are_the_mixtures_closed_form():
    import openturns as ot

    recipe = importance.proposals()["departure"]
    nominal, instrumental, probabilities = importance.mixture(recipe)

    # the gain is a log-normal (mu 0, sigma 0.2) truncated to [0.5, 2]: P(1.5 <= g <= 2) and
    # P(1.75 <= g <= 2) from scipy's normal of ln g; the turbulence's severe bin is 1e-3
    # (MIL-F-8785C, the catalog's histogram)
    def gain_tail(low):
        cdf = norm.cdf(np.log([0.5, low, 2.0]) / 0.2)
        return (cdf[2] - cdf[1]) / (cdf[2] - cdf[0])

    assert probabilities == pytest.approx([gain_tail(1.5), gain_tail(1.75), 1e-3], rel=1e-9)
    ot.RandomGenerator.SetSeed(5)
    x = np.array(instrumental.getSample(400))
    names = list(nominal.getDescription())
    gain, turbulence = x[:, names.index("pilot_gain_factor")], x[:, names.index("turbulence_w20_kt")]
    low, high = importance._turbulence_severe_bin()
    ratio = 0.1 + 0.4 * (gain >= 1.5) / probabilities[0] + 0.4 * (gain >= 1.75) / probabilities[1]
    ratio = ratio + 0.1 * ((turbulence >= low) & (turbulence <= high)) / 1e-3
    expected = 1.0 / ratio
    sample = ot.Sample(x)
    got = np.asarray(nominal.computePDF(sample)).ravel() / np.asarray(instrumental.computePDF(sample)).ravel()
    # the same quotient computed two ways: to rounding (rel 1e-9)
    np.testing.assert_allclose(got, expected, rtol=1e-9)
    assert got.max() <= 10.0 * (1 + 1e-12)  # defensive: never above 1 / alpha


def test_the_weight_diagnostics_by_hand():
    d = importance.weight_diagnostics([0.5, 0.5, 10.0, 2.0], [True, True, True, False], 0.1)
    # events 0.5, 0.5, 10: Kish (11)^2 / 100.5 = 1.20398; the largest share 10 / 11; one at 1 / alpha
    assert d["events"] == 3 and d["events_outside_components"] == 1
    assert d["effective_events"] == pytest.approx(121 / 100.5, rel=1e-12)
    assert d["largest_event_weight_share"] == pytest.approx(10 / 11, rel=1e-12)
    assert d["mean_weight"] == pytest.approx(13 / 4, rel=1e-12)


def test_further_levels_equal_a_run_at_that_level_and_the_seed_repeats():
    flight = _standin(1e-3)
    both = importance.estimate(samples=500, seed=7, flight=flight, levels=[0.5])
    again = importance.estimate(samples=500, seed=7, flight=flight, levels=[0.5])
    alone = importance.estimate(samples=500, seed=7, flight=flight, level=0.5)
    assert both.runs == 500  # the second level flew nothing new
    assert both.as_dict() == again.as_dict()  # bit for bit
    entry = both.details["levels"][0]
    assert (entry["probability"], entry["low"], entry["high"]) == (alone.probability, alone.low, alone.high)
    assert entry["probability"] > both.probability  # loc_margin < 0.5 contains loc_margin < 0


def test_no_event_gives_no_upper_bound():
    # A stand-in at P = Phi(-8) ~ 6e-16: 200 runs hold no event (the probability that any
    # does is about 1e-13). OpenTURNS' normal interval is then 0 .. 0, a false certainty;
    # the runs bound nothing from above, so the reported upper end must be infinite.
    result = importance.estimate(samples=200, seed=3, flight=partial(AnalyticFlight, beta=8.0, shape="departure"))
    assert result.details["weights"]["events"] == 0
    assert result.probability == 0.0
    assert (result.low, result.high) == (0.0, math.inf)
    assert result.details["interval"].startswith("none: no run was an event")


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"proposal": "nope"}, "proposal must be one of"),
        ({"level": 1.0}, "level must be below"),
        ({"levels": [0.0, math.nan]}, "level must be finite"),
        ({"samples": 5}, "samples must be"),
        ({"fixed": {"pilot_gain_factor": 1.0}}, "pilot_gain_factor is not a random input"),
    ],
)
def test_bad_arguments_are_refused_before_any_run(kwargs, match):
    class Never:
        def __init__(self, *args, **kwargs):
            raise AssertionError("a run was started")

    with pytest.raises(ValueError, match=match):
        importance.estimate(samples=kwargs.pop("samples", 100), flight=Never, **kwargs)


@pytest.mark.slow
@pytest.mark.parametrize(
    "probability, samples, first_seed",
    [(1e-3, 1000, 3001), (1e-4, 2000, 4001)],
)
def test_the_interval_covers_and_the_estimate_is_unbiased_on_the_stand_in(probability, samples, first_seed):
    # 200 fresh seeds each (thresholds committed before they were run). At a true 95 %
    # coverage, fewer than 180 of 200 holding has probability 0.0012 (binomial); an unbiased
    # estimator's mean of 200 lies beyond 4 standard errors of the exact value with
    # probability 6e-5 (normal: the mean of 200 independent estimates).
    assert binom.cdf(179, 200, 0.95) < 0.002
    flight = _standin(probability)
    exact = exact_probability(float(-norm.ppf(probability)))
    results = [importance.estimate(samples=samples, seed=s, flight=flight) for s in range(first_seed, first_seed + 200)]
    held = sum(r.low <= exact <= r.high for r in results)
    p = np.array([r.probability for r in results])
    assert held >= 180, held
    assert abs(p.mean() - exact) <= 4 * p.std(ddof=1) / math.sqrt(p.size), (p.mean(), exact)


def test_a_proposal_outside_an_inputs_bounds_is_refused():
    bad = importance.Proposal("bad", 0.1, ((0.9, (("pilot_gain_factor", 1.5, 2.5),)),), "")
    with pytest.raises(ValueError, match="not within"):
        bad.check(inputs.names())
    shares = importance.Proposal("bad", 0.5, ((0.6, (("pilot_gain_factor", 1.5, 2.0),)),), "")
    with pytest.raises(ValueError, match="sum to 1"):
        shares.check(inputs.names())


@pytest.fixture(scope="module")
def airplane_importance():
    # 2 s of the climb, 20 runs in blocks of 10: the margins lie near 0.7-0.8 so early (the
    # trimmed airplane's), so the level 0.75 puts runs on each side: JSBSim's path is exercised
    kwargs = {"samples": 20, "seed": 5, "duration_sec": 2.0, "level": 0.75, "block_size": 10, "levels": [0.72]}
    return importance.estimate(**kwargs), importance.estimate(**kwargs)


def test_importance_sampling_on_the_airplane_runs_and_is_deterministic(airplane_importance):
    one, two = airplane_importance
    assert one.details["flight"] == "pyicing.risk.flight.RiskFlight" and one.runs == 20
    assert 0.0 < one.probability < 1.0 and one.low <= one.probability <= one.high
    assert 0 < one.details["weights"]["events"] < 20
    assert one.details["weights"]["mean_weight"] > 0.0
    assert one.as_dict() == two.as_dict()  # the same seed, the same estimate, bit for bit


def test_the_command_refuses_a_bad_proposal_before_any_run(tmp_path, capsys):
    from pyicing.cli.main import main

    out = tmp_path / "never"
    code = main(["risk", "rare", "--method", "importance-mixture", "--proposal", "nope", "--out", str(out)])
    assert code != 0 and not out.exists()
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--proposal must be one of departure" in err[0]
    code = main(["risk", "rare", "--method", "subset", "--levels", "0", "--out", str(out)])
    assert code != 0 and not out.exists()
