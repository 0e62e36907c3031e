"""Subset simulation's interval (issue 25): the first level's variance, and the log-normal form.

OpenTURNS' ``SubsetSampling`` sums the coefficient of variation over the conditional levels
only; Au & Beck (2001, eqs. 19 and 29) sum it over every level, the first (Monte Carlo)
one's ``(1 - p_1) / (p_1 N)`` included. ``rare.estimate`` sums every level
(``rare.level_coefficients_of_variation``) and makes the interval log-normal. The checks:
the formula against a hand computation, OpenTURNS' omission recomputed from its own
per-level outputs, and the coverage of the 95 % interval on the analytic stand-in, whose
probability is exact (docs/risk.md, "Rare events").
"""

from __future__ import annotations

import math
from functools import partial

import pytest
from scipy.stats import binom, norm

from pyicing.risk import rare
from pyicing.risk.standin import BETA_1E3, AnalyticFlight, exact_probability

pytest.importorskip("openturns")


def test_the_interval_adds_the_first_level_and_is_log_normal():
    # levels 0.1, 0.1 of it, then 0.1 of that, 500 runs per level, gammas 0 (the first), 2, 1.5:
    # delta_i^2 = 0.9 / 50 = 0.018, 3 * 0.018 = 0.054, 2.5 * 0.018 = 0.045 (by hand)
    deltas = rare.level_coefficients_of_variation([0.1, 0.01, 0.001], [0.0, 2.0, 1.5], 500)
    assert [d * d for d in deltas] == pytest.approx([0.018, 0.054, 0.045], rel=1e-12)
    # delta^2 = 0.1315: sigma = sqrt(ln 1.1315) = 0.351489; z = 1.959964; P exp(-/+ z sigma) =
    # 5.0213e-5, 1.9915e-4 (a calculator's, to the 5 digits written: rel 1e-4)
    low, high = rare.log_normal_interval(1e-4, math.sqrt(0.1315))
    assert low == pytest.approx(5.0213e-5, rel=1e-4) and high == pytest.approx(1.9915e-4, rel=1e-4)
    assert low * high == pytest.approx(1e-8, rel=1e-12)  # symmetric in log space about P
    assert rare.log_normal_interval(0.0, math.inf) == (0.0, math.inf)  # no event: no upper end
    with pytest.raises(ValueError, match="samples"):
        rare.level_coefficients_of_variation([0.1], [0.0], 0)
    with pytest.raises(ValueError, match="one entry per level"):
        rare.level_coefficients_of_variation([0.1, 0.01], [0.0], 500)


def test_openturns_leaves_the_first_level_out_and_the_result_puts_it_back():
    # Au & Beck's sum recomputed from OpenTURNS' own per-level outputs: its conditional
    # probabilities q_i (the ratios of its cumulative estimates) and gammas; OpenTURNS'
    # coefficient of variation equals the sum over levels 2.. only (to rounding), and the
    # result's adds level 1. Were OpenTURNS to count the first level itself, this would fail
    # (and the interval would count it twice).
    samples = 300
    result = rare.estimate("subset", samples=samples, seed=41, flight=partial(AnalyticFlight, beta=BETA_1E3))
    d = result.details
    assert d["levels"] >= 2 and d["coefficient_of_variation_per_level"][0] == 0.0
    cumulative = d["level_probabilities"]
    q = [cumulative[0]] + [cumulative[i] / cumulative[i - 1] for i in range(1, len(cumulative))]
    later = sum((1 + g) * (1 - qi) / (qi * samples) for g, qi in zip(d["gammas"][1:], q[1:], strict=True))
    first = (1 - q[0]) / (q[0] * samples)
    assert d["openturns_coefficient_of_variation"] ** 2 == pytest.approx(later, rel=1e-9)
    assert result.coefficient_of_variation**2 == pytest.approx(later + first, rel=1e-9)
    assert tuple(d["normal_interval"]) != (result.low, result.high)
    # Au & Beck's upper bound (the levels fully correlated): delta <= sum of the delta_i
    terms = [first] + [(1 + g) * (1 - qi) / (qi * samples) for g, qi in zip(d["gammas"][1:], q[1:], strict=True)]
    assert d["bound_coefficient_of_variation"] == pytest.approx(sum(math.sqrt(t) for t in terms), rel=1e-9)
    low, high = d["bound_interval"]
    assert low < result.low and high > result.high


@pytest.mark.slow
def test_the_true_coverage_lies_between_the_two_log_normal_intervals():
    # 200 repetitions on the stand-in at P = 1e-3, 500 runs per level (three levels), fresh
    # seeds 2001-2200, the thresholds written before these seeds were run (docs/risk.md gives
    # this study and the 1e-4 one). The log-normal interval of Au & Beck's coefficient of
    # variation takes the levels' estimates as uncorrelated, a lower bound of the variance:
    # on the 1e-4 study (four or five levels) it held about 89 % (the normal interval about
    # 80 %), so 160 of 200 (80 %) is asked; at a true 89 %, fewer than 160 has probability
    # 7e-5 (binomial). The bound's interval (the levels fully correlated, the upper bound of
    # the variance) should hold at least the nominal 95 %: 180 or more of 200 holds with
    # probability 0.9988 at a true 95 %, so it fails by chance about once in 900 runs.
    assert binom.sf(179, 200, 0.95) > 0.998 and binom.cdf(159, 200, 0.89) < 1e-4
    beta = BETA_1E3
    flight = partial(AnalyticFlight, beta=beta)
    exact = exact_probability(beta)
    assert exact == pytest.approx(1e-3) and norm.cdf(-beta) == pytest.approx(1e-3)
    results = [rare.estimate("subset", samples=500, seed=seed, flight=flight) for seed in range(2001, 2201)]
    held = sum(r.low <= exact <= r.high for r in results)
    bound = sum(r.details["bound_interval"][0] <= exact <= r.details["bound_interval"][1] for r in results)
    assert held >= 160, held
    assert bound >= 180, bound
    assert all(r.low > 0 for r in results)  # never clipped at 0
