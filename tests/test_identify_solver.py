"""The identification's least-squares solver (pyicing.identify.solver) on synthetic models
whose optimum is known independently: numpy's least squares for an affine model, SciPy's
bounded trust-region least squares for a nonlinear one. One channel, so that the
maximum-likelihood optimum with R estimated is the ordinary least-squares one.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import least_squares

from pyicing.identify import solver

N = 400
_t = np.linspace(0.0, 10.0, N)
SENSITIVITY = np.column_stack([np.sin(1.3 * _t), np.sin(2.1 * _t + 0.4) + 0.3 * np.sin(1.3 * _t)])
NOISE = np.random.default_rng(7).normal(0.0, 0.05, N)


def _affine(theta):
    return (SENSITIVITY @ np.asarray(theta) + 2.0)[:, None]  # a constant offset: the bias


def _demeaned(x):
    return x - x.mean(axis=0)


@pytest.mark.parametrize("truth", [(0.3, 0.7), (0.6, -0.3), (1.2, 0.4)])
def test_an_affine_model_gives_the_bounded_least_squares_optimum(truth):
    measured = _affine(truth) + NOISE[:, None] + 0.5  # a sensor bias the solver projects out
    a, z = _demeaned(SENSITIVITY), _demeaned(measured[:, 0])
    # Independent: the unconstrained optimum, and, where a severity leaves [0, 1], the
    # optimum with that severity held at its bound.
    expected = np.linalg.lstsq(a, z, rcond=None)[0]
    for i in range(2):
        if not 0.0 <= expected[i] <= 1.0:
            bound = float(np.clip(expected[i], 0.0, 1.0))
            other = 1 - i
            rest = z - a[:, i] * bound
            expected = np.zeros(2)
            expected[i] = bound
            expected[other] = float(a[:, other] @ rest / (a[:, other] @ a[:, other]))
    solution = solver.solve(_affine, measured, (0.5, 0.5))
    assert solution.converged
    # STEP_TOLERANCE is where the iteration stops: the answer lies within it.
    assert np.allclose(solution.theta, expected, atol=2 * solver.STEP_TOLERANCE)
    # An affine model needs one step: the first guess and its sensitivities (3), the step
    # (1), the sensitivities at the solution confirming it (2).
    assert solution.evaluations <= 6


def _nonlinear(theta):
    w, t = theta
    return (SENSITIVITY[:, 0] * (w + 0.8 * w * w) + SENSITIVITY[:, 1] * t * (1.0 + 0.5 * w))[:, None]


def test_a_nonlinear_model_gives_scipys_bounded_optimum():
    measured = _nonlinear((0.45, 0.8)) + NOISE[:, None]
    reference = least_squares(
        lambda th: _demeaned(measured[:, 0] - _nonlinear(th)[:, 0]), x0=(0.5, 0.5), bounds=(0.0, 1.0), xtol=1e-12
    )
    solution = solver.solve(_nonlinear, measured, (0.2, 0.2))
    assert solution.converged
    assert np.allclose(solution.theta, reference.x, atol=2 * solver.STEP_TOLERANCE)


def test_refine_stops_at_its_tolerance_and_gives_sensitivities_solve_can_start_from():
    measured = _nonlinear((0.45, 0.8)) + NOISE[:, None]
    near, sensitivities = solver.refine(_nonlinear, measured, (0.2, 0.2), 0.01)
    assert sensitivities.shape == (2, N, 1)
    final = solver.solve(_nonlinear, measured, near, sensitivities=sensitivities)
    assert np.max(np.abs(np.subtract(near, final.theta))) < 0.05
    assert final.converged


def test_a_severity_without_information_does_not_move():
    # The tail's column is zero: the information matrix is singular, the step in that
    # direction zero, and the covariance says so (an unbounded variance is not a number
    # presented as confident).
    def blind(theta):
        return (SENSITIVITY[:, 0] * theta[0])[:, None]

    solution = solver.solve(blind, blind((0.3, 0.9)) + NOISE[:, None], (0.5, 0.5))
    assert solution.theta[1] == 0.5
    assert abs(solution.theta[0] - 0.3) < 0.02
    (wing, _), (_, tail) = solution.covariance
    assert np.isinf(tail) and np.isinf(solution.covariance_white[1][1])
    assert 0.0 < wing < 1e-3


def test_two_indistinguishable_severities_both_have_unbounded_variance():
    # The columns are equal: only their sum is informed; neither severity alone is.
    def twins(theta):
        return (SENSITIVITY[:, 0] * (theta[0] + theta[1]))[:, None]

    solution = solver.solve(twins, twins((0.3, 0.4)) + NOISE[:, None], (0.5, 0.5))
    assert np.isinf(solution.covariance[0][0]) and np.isinf(solution.covariance[1][1])
    assert abs(sum(solution.theta) - 0.7) < 0.02


def test_the_colored_information_is_the_double_sum_it_stands_for():
    # Independent: the formula written out, sum_i sum_j a(i)' W(i - j) Rvv(i - j) a(j), Rvv_kl(lag)
    # the mean of e_k(i) e_l(i + lag) over the pairs both measured, W the Bartlett taper over
    # max_lag; each term summed directly. The solver's is the FFT's: equal to the round-off
    # of sums of a few hundred terms, 1e-15 of the largest, so 1e-12 is wide and still fails
    # for any term, lag or weight wrong.
    rng = np.random.default_rng(3)
    n, k, max_lag = 60, 3, 30
    mask = np.ones((n, k), dtype=bool)
    mask[1::3, 2] = False  # a slower channel
    e = np.where(mask, rng.normal(size=(n, k)), 0.0)
    a = np.where(mask, rng.normal(size=(2, n, k)), 0.0)
    rvv = np.zeros((2 * max_lag + 1, k, k))
    for lag in range(-max_lag, max_lag + 1):
        for kk in range(k):
            for ll in range(k):
                pairs = [(i, i + lag) for i in range(n) if 0 <= i + lag < n and mask[i, kk] and mask[i + lag, ll]]
                rvv[lag + max_lag, kk, ll] = sum(e[i, kk] * e[j, ll] for i, j in pairs) / max(len(pairs), 1)
    expected = np.zeros((2, 2))
    for i in range(n):
        for j in range(n):
            lag = j - i
            if abs(lag) <= max_lag:
                weight = 1.0 - abs(lag) / (max_lag + 1.0)
                expected += weight * a[:, i, :] @ rvv[lag + max_lag] @ a[:, j, :].T
    expected = 0.5 * (expected + expected.T)
    got = solver._colored_information(a, e, mask, max_lag)
    assert np.allclose(got, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())


def _counted(model):
    calls = []

    def predict(theta):
        calls.append(tuple(theta))
        return model(theta)

    return predict, calls


def test_the_linearization_of_an_affine_model_is_its_solution():
    # An affine model's residuals are linear in the severities: the linearized optimum is
    # the optimum and its covariance the solution's (to the solver's step tolerance and the
    # finite differences' round-off: 1e-3 of the covariance is far above both).
    measured = _affine((0.3, 0.7)) + NOISE[:, None]
    predict, calls = _counted(_affine)
    probe = solver.linearized(predict, measured, (0.5, 0.5))
    assert len(calls) == 3 and len(probe.predictions) == 3  # the start and two sensitivities
    solution = solver.solve(_affine, measured, (0.5, 0.5))
    assert np.allclose(probe.theta, solution.theta, atol=2 * solver.STEP_TOLERANCE)
    assert np.allclose(probe.covariance, solution.covariance, rtol=1e-3)
    assert probe.larger_sigma == pytest.approx(np.sqrt(max(np.diag(solution.covariance))), rel=1e-3)


def test_solving_from_a_linearization_reuses_its_predictions_and_changes_nothing():
    # The nonlinear model: the solution with the linearization's predictions given is the
    # one without, bit for bit, made with three predictions fewer.
    measured = _nonlinear((0.45, 0.8)) + NOISE[:, None]
    probe = solver.linearized(_nonlinear, measured, (0.2, 0.3))
    fresh, fresh_calls = _counted(_nonlinear)
    reusing, reusing_calls = _counted(_nonlinear)
    alone = solver.solve(fresh, measured, (0.2, 0.3))
    given = solver.solve(reusing, measured, (0.2, 0.3), predictions=probe.predictions)
    assert given == alone
    assert len(reusing_calls) == len(fresh_calls) - 3
    assert not set(reusing_calls) & set(probe.predictions)


@pytest.mark.parametrize("start", [(1.2, 0.5), (0.5, float("nan")), (0.5,)])
def test_a_bad_linearization_start_is_refused_before_any_prediction(start):
    def no_work(theta):
        raise AssertionError("a prediction was made before the bad start was refused")

    with pytest.raises(ValueError, match="start must be two severities"):
        solver.linearized(no_work, _affine((0.3, 0.7)), start)


def _leverage_problem():
    rng = np.random.default_rng(11)
    n, k, p, max_lag = 40, 3, 2, 20
    mask = np.ones((n, k), dtype=bool)
    mask[1::3, 2] = False  # a slower channel
    j = np.where(mask, rng.normal(size=(p, n, k)), 0.0)
    a = j / np.array([1.0, 2.0, 0.5])  # R^-1 J, R per channel
    e = np.where(mask, rng.normal(size=(n, k)), 0.0)
    pairs = np.rint(solver._correlations(mask.astype(float), mask.astype(float), max_lag))
    rvv = solver._correlations(e, e, max_lag) / np.maximum(pairs, 1.0)
    return n, k, p, max_lag, mask, j, a, rvv, pairs


@pytest.mark.parametrize("prior", [False, True])
def test_the_leverage_correction_is_the_dense_product_it_stands_for(prior, monkeypatch):
    # Independent: the first term of the correction written out with the (N K)^2 matrices: S the
    # Bartlett-tapered correlations as a matrix, W = P + J M^-1 A' (P each channel's mean over its
    # samples), Q = I - W; the correction is each lag's average over the pairs of S - Q S Q' (less
    # J M^-2 J' with a prior, M = J' R^-1 J + I). The solver's is low-rank products by FFT: equal to
    # the round-off (1e-16 of terms of order 0.1 here), so 1e-12 still fails for any term wrong.
    n, k, p, max_lag, mask, j, a, rvv, pairs = _leverage_problem()
    information = np.einsum("ink,jnk->ij", a, j) + (np.eye(p) if prior else 0.0)
    inverse = np.linalg.inv(information)
    weight = 1.0 - np.abs(np.arange(-max_lag, max_lag + 1)) / (max_lag + 1.0)
    index = [(t, c) for t in range(n) for c in range(k)]
    s = np.zeros((n * k, n * k))
    means = np.zeros((n * k, n * k))
    for x, (t, c) in enumerate(index):
        for y, (u, d) in enumerate(index):
            if mask[t, c] and mask[u, d]:
                if abs(u - t) <= max_lag:
                    s[x, y] = weight[u - t + max_lag] * rvv[u - t + max_lag, c, d]
                if c == d:
                    means[x, y] = 1.0 / mask[:, c].sum()
    jj, aa = j.reshape(p, n * k).T, a.reshape(p, n * k).T
    q = np.eye(n * k) - means - jj @ inverse @ aa.T
    t_matrix = s - q @ s @ q.T - (jj @ inverse @ inverse @ jj.T if prior else 0.0)
    expected = np.zeros_like(rvv)
    for lag in range(-max_lag, max_lag + 1):
        for c in range(k):
            for d in range(k):
                total = sum(
                    t_matrix[t * k + c, (t + lag) * k + d]
                    for t in range(n)
                    if 0 <= t + lag < n and mask[t, c] and mask[t + lag, d]
                )
                expected[lag + max_lag, c, d] = total / max(pairs[lag + max_lag, c, d], 1.0)
    monkeypatch.setattr(solver, "LEVERAGE_TERMS", 2)  # the series' first correction only
    got = solver._unbiased_correlations(rvv, weight, j, inverse, a, mask, pairs, prior) - rvv
    assert np.allclose(got, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())


@pytest.mark.parametrize("phi", [0.0, 0.5])
def test_the_colored_covariance_holds_on_a_short_record(phi):
    # Independent: for an affine model, one channel (so that R cancels) and a residual of known
    # covariance S (AR(1), coefficient phi), the estimate's covariance is exactly
    # (J'J)^-1 J' S J (J'J)^-1 (J with its mean removed: the bias). Over 200 draws of the residual
    # the solver's reported variances must average to it. Without the leverage correction they
    # average to 0.52 / 0.68 of it at phi = 0.5 and 0.58 / 0.72 for white residuals (measured on
    # these draws): the fit takes out of the residuals what the sensitivities explain, and with it
    # the correlations the covariance is made of. With it, 0.86 / 0.95 and 0.95 / 1.00: what is left
    # is the Bartlett taper's (the correction's series itself converges to 0.5 %), and a mean of
    # 200 draws has a standard error of 2-3 %. So [0.80, 1.05]: main's code fails by 0.12 or more.
    n, draws = 60, 200
    t = np.linspace(0.0, 10.0, n)
    sensitivity = 0.1 * np.column_stack([np.sin(0.9 * t) + 0.2 * t, np.sin(1.7 * t + 0.4) + 0.3 * np.sin(0.9 * t)])

    def affine(theta):
        return (sensitivity @ np.asarray(theta) + 2.0)[:, None]

    j = _demeaned(sensitivity)
    s = 1e-4 * phi ** np.abs(np.subtract.outer(np.arange(n), np.arange(n)))
    inverse = np.linalg.inv(j.T @ j)
    exact = np.diag(inverse @ j.T @ s @ j @ inverse)
    root = np.linalg.cholesky(s)
    rng = np.random.default_rng(5)
    reported = np.mean(
        [
            np.diag(solver.solve(affine, affine((0.4, 0.6)) + root @ rng.normal(size=(n, 1)), (0.5, 0.5)).covariance)
            for _ in range(draws)
        ],
        axis=0,
    )
    assert np.all(reported / exact >= 0.80) and np.all(reported / exact <= 1.05), reported / exact
