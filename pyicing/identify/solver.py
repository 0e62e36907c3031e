"""Weighted least squares on the two severities: bounded Gauss-Newton with finite-difference
sensitivities, a bias per measured channel, and the Cramér-Rao bound corrected for
colored residuals.

Each step is the end of the relaxation (R re-estimated, weighted step, repeated) on the residuals linearized at the
current estimate, which costs no model evaluation; a step that raises the concentrated likelihood's cost is halved; a
severity at a bound that a step would push out is held there. The sensitivities are kept while the steps succeed (the
model is nearly affine in the severities) and recomputed at the solution to confirm it, so the solution is the cost's
stationary point. A direction without information has an unbounded variance (infinite), never a pseudo-inverse's zero.

The model is a black box (JSBSim, flown or evaluated through pyicing): ``predict(theta)``
returns the model's value of every measured channel at every sample, theta = (wing,
tail) severity in [0, 1]. The cost is the maximum-likelihood output-error cost of Maine &
Iliff and Morelli & Klein (Aircraft System Identification, 2006, ch. 6), with the
measurement-noise covariance R (diagonal) re-estimated from the residuals at each
iteration (the relaxation step), and a constant bias per channel estimated in closed form
(projected out: each residual and sensitivity column has its mean removed), so a
sensor's bias and the trim offsets the ice makes never carry the estimate.

Uncertainty. The Fisher information M = sum J' R^-1 J gives the Cramér-Rao bound M^-1,
which holds for white residuals. Turbulence and model error make residuals colored, and
M^-1 is then too small (Morelli & Klein, "Accuracy of aircraft stability and control
derivative estimates with colored residuals", J. Guidance, Control, and Dynamics 20(1),
1997): the corrected covariance is M^-1 [sum_i sum_j J(i)' R^-1 Rvv(i - j) R^-1 J(j)] M^-1,
with Rvv the residuals' auto- and cross-correlation, estimated from the residuals, here
tapered by a Bartlett window over half the record so that the estimate stays positive.

Calibration biases the model cannot absorb (an airspeed bias scales the dynamic
pressure, which a lift slope cannot be told from) are *considered* (Schmidt's consider
covariance): for each, ``consider`` gives the prediction at the solution with that bias (one RMS of it) applied, and
the covariance adds v v', v = M^-1 J' R^-1 (shifted - prediction), the first-order error such a bias makes in it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

BOUNDS = (0.0, 1.0)  # the severities' range
FD_STEP = 0.02  # finite-difference step of a severity (the model is nearly linear in it)
MAX_ITERATIONS = 20
MAX_RELAXATIONS = 50  # of R and the step on the linearized residuals, per iteration (no model evaluation)
NULL_INFORMATION = 1e-10  # relative eigenvalue of the information below which a direction is uninformed
MAX_HALVINGS = 12  # of a step that raises the cost (the model less linear than the step assumed)
STEP_TOLERANCE = 1e-4  # converged when no severity moves more than this
# A channel's noise floor relative to its signal, so that a noise-free experiment's
# near-zero residuals still give finite weights.
RELATIVE_FLOOR = 1e-9
# The terms of the leverage correction's Neumann series (_unbiased_correlations): measured on
# synthetic AR(1) residuals within 0.5 % of the series' limit (docs/identify-method.md, "Uncertainty").
LEVERAGE_TERMS = 11


@dataclass(frozen=True)
class Solution:
    """The outcome of :func:`solve`: estimates, covariances, residual statistics.

    Parameters
    ----------
    theta : tuple of float
        The estimated (wing, tail) severities, 0 .. 1.
    covariance : tuple of tuple of float
        Their 2 x 2 covariance, corrected for colored residuals (and the considered biases);
        inf where the record has no information.
    covariance_white : tuple of tuple of float
        The plain Cramér-Rao bound, the covariance if the residuals were white.
    residual_rms : tuple of float
        Per channel, the residuals' RMS after the biases, in the channel's unit.
    residual_lag1 : tuple of float
        Per channel, the residuals' lag-one autocorrelation coefficient (0 for white).
    biases : tuple of float
        Per channel, the mean of measured minus model, in the channel's unit.
    cost : float
        The weighted sum of squared residuals at the solution (each channel's over its noise
        variance estimate).
    iterations : int
        The Gauss-Newton iterations taken.
    evaluations : int
        The model's predictions made (distinct severities).
    converged : bool
        Whether the iteration converged.
    message : str
        How the iteration ended.
    location_variances : tuple of float, optional
        The variances at the location threshold (:func:`pyicing.identify.model_error.inflated`); None: the covariance's.
    """

    theta: tuple[float, float]
    covariance: tuple[tuple[float, float], tuple[float, float]]  # corrected for colored residuals
    covariance_white: tuple[tuple[float, float], tuple[float, float]]  # the plain Cramér-Rao bound
    residual_rms: tuple[float, ...]  # per channel, after the biases
    residual_lag1: tuple[float, ...]  # per channel, lag-one autocorrelation coefficient (0 for white)
    biases: tuple[float, ...]  # per channel, measured minus model
    cost: float
    iterations: int
    evaluations: int
    converged: bool
    message: str
    location_variances: tuple[float, float] | None = None


def _demeaned(x: np.ndarray, mask: np.ndarray) -> np.ndarray:
    counts = mask.sum(axis=0)
    means = np.where(mask, x, 0.0).sum(axis=0) / np.maximum(counts, 1)
    return np.where(mask, x - means, 0.0)


def _correlations(x: np.ndarray, y: np.ndarray, max_lag: int) -> np.ndarray:
    """c[max_lag + lag, a, b] = sum_n x[n, a] y[n + lag, b] over the n where both are defined,
    for |lag| <= ``max_lag`` (< N) at once, by the FFT of the zero-padded columns."""
    size = 1 << (2 * x.shape[0] - 1).bit_length()  # >= 2N - 1: the circular correlation is the linear one
    fx, fy = np.fft.rfft(x, size, axis=0), np.fft.rfft(y, size, axis=0)
    c = np.fft.irfft(np.conj(fx)[:, :, None] * fy[:, None, :], size, axis=0)
    return c[np.arange(-max_lag, max_lag + 1) % size]


def _colored_information(
    a: np.ndarray,
    e: np.ndarray,
    mask: np.ndarray,
    max_lag: int,
    leverage: tuple[np.ndarray, np.ndarray] | None = None,
    prior: bool = False,
) -> np.ndarray:
    """sum_i sum_j a(i)' Rvv(i - j) a(j), Rvv from ``e`` (zeros where masked), Bartlett-tapered; ``a``
    (p, N, K) is R^-1 J. Every lag's Rvv and sum_n a(n)' . a(n + lag) at once (the pairs' counts rounded).
    ``leverage`` = (J, M^-1): Rvv corrected for the fit's leverage (:func:`_unbiased_correlations`;
    ``prior``: M includes a unit prior's information)."""
    p, n, k = a.shape
    max_lag = min(max_lag, n - 1)
    pairs = np.rint(_correlations(mask.astype(float), mask.astype(float), max_lag))
    rvv = _correlations(e, e, max_lag) / np.maximum(pairs, 1.0)
    weight = 1.0 - np.abs(np.arange(-max_lag, max_lag + 1)) / (max_lag + 1.0)
    if leverage is not None:
        rvv = _unbiased_correlations(rvv, weight, *leverage, a, mask, pairs, prior)
    flat = a.transpose(1, 0, 2).reshape(n, p * k)  # column i * K + k is a[i, :, k]
    c = _correlations(flat, flat, max_lag).reshape(2 * max_lag + 1, p, k, p, k)
    g = np.einsum("xikjl,xkl,x->ij", c, rvv, weight)
    return 0.5 * (g + g.T)


def _unbiased_correlations(
    rvv: np.ndarray,
    weight: np.ndarray,
    j: np.ndarray,
    inverse: np.ndarray,
    a: np.ndarray,
    mask: np.ndarray,
    pairs: np.ndarray,
    prior: bool = False,
) -> np.ndarray:
    """The residuals' correlations Rvv (per lag, (2 L + 1, K, K)) corrected for the fit's leverage.

    The residuals are e = Q v, v the residual process, Q = I - W, W = P + J M^-1 A' (A = R^-1 J;
    P each channel's mean, the bias projected out). So E[Rvv(lag)] is the lag's average of
    Q S Q' over the pairs, not S(lag): short by the average of B[S] = W S + S W' - W S W'
    (the fit takes out of the residuals what the sensitivities can explain; for white residuals
    it is the familiar N / (N - p) at lag 0; Morelli & Klein 1997 neglect it). The correlations
    returned solve the estimating equation Rvv = X - B[w X] (X what the record's correlations
    would be without the fit, w the Bartlett taper: S the covariance the colored information
    stands for) by its Neumann series to :data:`LEVERAGE_TERMS` terms. With a unit prior
    (``prior``: M = J' R^-1 J + I, the parameters drawn from it) the residuals also carry
    J M^-1 u, u the draw: its J M^-2 J' is taken off.

    W has rank K + p (W = L R', L = [E, J], R = [E, A M^-1], E the channels' indicators, over
    their counts on the right), so each term costs a few FFTs, not an (N K)^2 product."""
    n, k = a.shape[1:]
    max_lag = (rvv.shape[0] - 1) // 2
    counts = np.maximum(mask.sum(axis=0), 1)
    maskf = mask.astype(float)
    eye = np.eye(k)
    left = np.stack([maskf * eye[c] for c in range(k)] + list(j), axis=-1)  # (N, K, r)
    right = np.stack([maskf * eye[c] / counts[c] for c in range(k)] + list(np.einsum("ij,jnk->ink", inverse, a)), -1)
    size = 1 << (n + 2 * max_lag).bit_length()  # >= N + 2 L + 1: the circular products are the linear ones
    lags = np.arange(-max_lag, max_lag + 1) % size
    f_right = np.fft.rfft(right, size, axis=0)
    f_left = np.fft.rfft(left, size, axis=0)
    conj_left, left_t = np.conj(f_left), np.swapaxes(f_left, 1, 2)
    fixed = np.zeros_like(rvv)  # what the prior's draw adds to the residuals' correlations
    if prior:
        columns = np.einsum("ink,ij->nkj", j, inverse)  # the columns of J M^-1
        f = np.fft.rfft(columns, size, axis=0)
        fixed = np.fft.irfft(np.conj(f) @ np.swapaxes(f, 1, 2), size, axis=0)[lags]

    def bias(x: np.ndarray) -> np.ndarray:  # B[w x], each lag's sum over the pairs
        kernel = np.zeros((size, k, k))
        # (S y)(n) = sum over the lags of h(lag) y(n + lag), a convolution with g(d) = h(-d)
        kernel[(-np.arange(-max_lag, max_lag + 1)) % size] = weight[:, None, None] * x
        sr = np.fft.irfft(np.fft.rfft(kernel, axis=0) @ f_right, size, axis=0)[:n]
        sr = sr * maskf[:, :, None]  # S R, (N, K, r)
        middle = right.reshape(n * k, -1).T @ sr.reshape(n * k, -1)  # R' S R
        f_sr = np.fft.rfft(sr, size, axis=0)
        # L (S R)' + (S R) L' - L (R' S R) L', each a sum over the r columns of their lags' products
        product = conj_left @ np.swapaxes(f_sr, 1, 2) + (np.conj(f_sr) - conj_left @ middle) @ left_t
        return np.fft.irfft(product, size, axis=0)[lags] - fixed

    x = rvv
    for _ in range(LEVERAGE_TERMS - 1):
        x = rvv + bias(x) / np.maximum(pairs, 1.0)
    return x


def _bounded_step(theta: np.ndarray, info: np.ndarray, grad: np.ndarray) -> np.ndarray:
    """The Gauss-Newton step ``info`` d = ``grad`` with a severity at a bound that the step
    would push out of it held there (the others solved for without it): a step clipped
    afterwards would move the free one as if the held one had moved. Least squares: in a
    direction without information the step is zero."""
    free = np.ones(len(theta), dtype=bool)
    step = np.zeros(len(theta))
    for _ in range(len(theta)):
        step = np.zeros(len(theta))
        if free.any():
            block = np.ix_(free, free)
            step[free] = np.linalg.lstsq(info[block], grad[free], rcond=1e-12)[0]
        held = free & (((theta <= BOUNDS[0]) & (step < 0)) | ((theta >= BOUNDS[1]) & (step > 0)))
        if not held.any():
            break
        free &= ~held
    return step


class _Problem:
    """The weighted least-squares problem of ``predict`` against ``measured``: the model's
    predictions (cached by theta), the residuals with the biases projected out, the
    finite-difference sensitivities and the Gauss-Newton iteration."""

    def __init__(self, predict: Callable[[tuple[float, float]], np.ndarray], measured: np.ndarray):
        z = np.asarray(measured, dtype=float)
        self.mask = mask = np.isfinite(z)
        if z.ndim != 2 or mask.sum(axis=0).min() < 8:
            raise ValueError("every measured channel needs at least 8 samples")
        self.z0 = np.where(mask, z, 0.0)
        self.predict = predict
        self.cache: dict[tuple[float, float], np.ndarray] = {}
        signal = np.array([np.std(z[mask[:, k], k]) for k in range(z.shape[1])])
        self.floor = (RELATIVE_FLOOR * np.maximum(signal, 1e-12)) ** 2
        self.counts = mask.sum(axis=0)

    def model(self, theta: np.ndarray) -> np.ndarray:
        key = (float(theta[0]), float(theta[1]))
        if key not in self.cache:
            self.remember(key, self.predict(key))
        return self.cache[key]

    def remember(self, key: tuple[float, float], prediction) -> None:  # a prediction, checked
        y = np.asarray(prediction, dtype=float)
        if y.shape != self.z0.shape or not np.isfinite(y[self.mask]).all():
            raise ValueError(f"the model's prediction at {key} is not finite where measured")
        self.cache[(float(key[0]), float(key[1]))] = np.where(self.mask, y, 0.0)

    def residuals(self, theta: np.ndarray) -> np.ndarray:
        return _demeaned(self.z0 - self.model(theta), self.mask)

    def jacobian(self, theta: np.ndarray) -> np.ndarray:
        y0 = self.model(theta)
        columns = []
        for i in range(2):
            step = FD_STEP if theta[i] + FD_STEP <= BOUNDS[1] else -FD_STEP
            moved = theta.copy()
            moved[i] += step
            columns.append(_demeaned((self.model(moved) - y0) / step, self.mask))
        return np.stack(columns)  # (2, N, K): d(model)/d(theta), biases projected out

    def noise(self, e: np.ndarray) -> np.ndarray:
        return np.maximum((e * e).sum(axis=0) / self.counts, self.floor)

    def concentrated(self, e: np.ndarray) -> float:
        # The negative log-likelihood with R at its estimate from the residuals (up to
        # constants): what the relaxation of R and the weighted steps together minimize.
        return float((self.counts * np.log(self.noise(e))).sum())

    def linearized_optimum(self, theta: np.ndarray, e: np.ndarray, j: np.ndarray) -> np.ndarray:
        """The relaxation (R re-estimated, weighted Gauss-Newton step, repeated) run to its
        end on the residuals linearized at ``theta``: no model evaluation."""
        trial = theta.copy()
        for _ in range(MAX_RELAXATIONS):
            e_linear = e - np.einsum("i,ink->nk", trial - theta, j)
            a = j / self.noise(e_linear)
            info = np.einsum("ink,jnk->ij", a, j)
            grad = np.einsum("ink,nk->i", a, e_linear)
            moved = np.clip(trial + _bounded_step(trial, info, grad), *BOUNDS)
            done = float(np.max(np.abs(moved - trial))) < STEP_TOLERANCE / 100.0
            trial = moved
            if done:
                break
        return trial

    def iterate(self, start, sensitivities: np.ndarray | None, tolerance: float, max_iterations: int, confirm: bool):
        """Gauss-Newton from ``start``; the sensitivities are computed once and kept while
        the steps succeed (the model is nearly affine in the severities: they change by
        about 1 % across [0, 1]^2, docs/identify-method.md), or taken from ``sensitivities``.
        ``confirm``: on converging, recompute them at the solution and step once more with
        them, so that the solution is the stationary point of the cost, not of the chord's.

        Returns theta, residuals, the sensitivities and where computed (None if given),
        the iterations, converged, message."""
        theta = np.clip(np.asarray(start, dtype=float), *BOUNDS)
        e = self.residuals(theta)
        j, j_at = (self.jacobian(theta), theta.copy()) if sensitivities is None else (sensitivities, None)
        converged, message, iterations = False, f"stopped after {max_iterations} iterations", 0
        while iterations < max_iterations:
            iterations += 1
            step = self.linearized_optimum(theta, e, j) - theta
            now = self.concentrated(e)
            accepted = False
            for _ in range(MAX_HALVINGS):
                trial = np.clip(theta + step, *BOUNDS)
                moved = float(np.max(np.abs(trial - theta)))
                if moved < tolerance:
                    # Converged on the step the linearization asks for, without evaluating it:
                    # near the optimum the cost differences are of the order of the model's
                    # round-off, and a trial there buys nothing.
                    break
                e_trial = self.residuals(trial)
                if self.concentrated(e_trial) <= now:
                    theta, e, accepted = trial, e_trial, True
                    break
                step = step / 2.0  # the model is less linear than the step assumed
            fresh = j_at is not None and np.array_equal(j_at, theta)
            if moved < tolerance or not accepted:
                if fresh or (not confirm and moved < tolerance):
                    converged = moved < tolerance
                    if converged:
                        message = f"converged: no severity moved more than {tolerance:g}"
                    else:
                        message = "stopped: no step lowered the cost"
                    break
                j, j_at = self.jacobian(theta), theta.copy()  # confirm at the solution, or retry
        return theta, e, j, j_at, iterations, converged, message


def refine(
    predict: Callable[[tuple[float, float]], np.ndarray],
    measured: np.ndarray,
    start: tuple[float, float],
    tolerance: float,
    *,
    max_iterations: int = MAX_ITERATIONS,
) -> tuple[tuple[float, float], np.ndarray]:
    """An intermediate estimate to ``tolerance``: theta and the sensitivities last computed
    (for :func:`solve`'s ``sensitivities``); no covariance.

    Parameters
    ----------
    predict : callable
        ``predict((wing, tail))`` -> array (N samples, K channels), the model's values.
    measured : numpy.ndarray
        (N, K), NaN where a channel has no sample.
    start : tuple of float
        The first guess.
    tolerance : float
        Converged when no severity moves more than this.
    max_iterations : int, optional
        Gauss-Newton iterations at most.

    Returns
    -------
    theta : tuple of float
        The (wing, tail) estimate.
    sensitivities : numpy.ndarray
        (2, N, K) the predictions' finite-difference sensitivities to each severity (biases
        projected out), as last computed.
    """
    theta, _, j, _, _, _, _ = _Problem(predict, measured).iterate(start, None, tolerance, max_iterations, False)
    return (float(theta[0]), float(theta[1])), j


def solve(
    predict: Callable[[tuple[float, float]], np.ndarray],
    measured: np.ndarray,
    start: tuple[float, float] = (0.5, 0.5),
    *,
    max_iterations: int = MAX_ITERATIONS,
    consider: Sequence[Callable[[tuple[float, float]], np.ndarray]] = (),
    sensitivities: np.ndarray | None = None,
    predictions: Mapping[tuple[float, float], np.ndarray] | None = None,
    confirm: bool = True,
) -> Solution:
    """Fit theta = (wing, tail) in [0, 1]^2 so that ``predict(theta)`` matches ``measured``.

    Parameters
    ----------
    predict : callable
        ``predict((wing, tail))`` -> array (N samples, K channels), the model's values.
    measured : numpy.ndarray
        (N, K), NaN where a channel has no sample.
    start : tuple of float
        The first guess.
    max_iterations : int
        Gauss-Newton iterations at most.
    consider : sequence of callables
        Each ``shifted(theta)``: the prediction with one RMS of a calibration bias applied
        (module docstring); its effect is added to the covariance.
    sensitivities : numpy.ndarray, optional
        (2, N, K) sensitivities to start the iteration with (:func:`refine`'s, of a nearby
        problem); the solution's own are computed at the solution (unless ``confirm=False``).
    predictions : mapping, optional
        ``{(wing, tail): predict((wing, tail))}`` already made (a :class:`Linearization`'s): not made again.
    confirm : bool, optional
        True (default): the sensitivities recomputed at the solution to confirm it, the covariance theirs;
        False: the chord's kept to the end (two or three predictions fewer; the model nearly affine).

    Returns
    -------
    Solution
    """
    problem = _Problem(predict, measured)
    for key, value in (predictions or {}).items():
        problem.remember(key, value)
    theta, e, j, j_at, iterations, converged, message = problem.iterate(
        start, sensitivities, STEP_TOLERANCE, max_iterations, confirm
    )
    if confirm and (j_at is None or not np.array_equal(j_at, theta)):
        j = problem.jacobian(theta)
    mask, counts, z0 = problem.mask, problem.counts, problem.z0
    # Covariance at the solution.
    r, a, covariance, inverse, unbounded = _covariance(problem, e, j)
    y = problem.model(theta)
    for shifted in consider:
        change = _demeaned(np.where(mask, np.asarray(shifted(tuple(theta)), dtype=float), 0.0) - y, mask)
        v = inverse @ np.einsum("ink,nk->i", a, change)
        covariance = covariance + np.outer(v, v)
    covariance, inverse = _unbounded(covariance, unbounded), _unbounded(inverse, unbounded)
    lag1 = []
    for k in range(z0.shape[1]):
        valid = e[mask[:, k], k]
        denominator = float(valid @ valid)
        lag1.append(float(valid[:-1] @ valid[1:]) / denominator if denominator > 0 else 0.0)
    biases = np.where(mask, z0 - y, 0.0).sum(axis=0) / counts
    return Solution(
        theta=(float(theta[0]), float(theta[1])),
        covariance=_pair(covariance),
        covariance_white=_pair(inverse),
        residual_rms=tuple(float(math.sqrt(v)) for v in (e * e).sum(axis=0) / counts),
        residual_lag1=tuple(lag1),
        biases=tuple(float(b) for b in biases),
        cost=float(((e * e).sum(axis=0) / r).sum()),
        iterations=iterations,
        evaluations=len(problem.cache),
        converged=converged,
        message=message,
    )


def _covariance(problem: _Problem, e: np.ndarray, j: np.ndarray):
    """R, R^-1 J, the colored-residual covariance, the Cramér-Rao bound, the uninformed severities."""
    r = problem.noise(e)
    a = j / r
    inverse, unbounded = _inverse(np.einsum("ink,jnk->ij", a, j))
    max_lag = max(1, problem.z0.shape[0] // 2)
    colored = _colored_information(a, e, problem.mask, max_lag, leverage=(j, inverse))
    return r, a, inverse @ colored @ inverse, inverse, unbounded


@dataclass(frozen=True)
class Linearization:
    """:func:`linearized`'s outcome: :func:`solve`'s first step from a start, not taken.

    Parameters
    ----------
    theta : tuple of float
        The optimum of the residuals linearized at the start (the relaxation run to its end).
    covariance : tuple of tuple of float
        Theirs there, as :func:`solve`'s without considered biases (which only add).
    predictions : mapping
        ``{(wing, tail): array}`` made: :func:`solve`'s ``predictions``."""

    theta: tuple[float, float]
    covariance: tuple[tuple[float, float], tuple[float, float]]
    predictions: Mapping[tuple[float, float], np.ndarray]

    @property
    def larger_sigma(self) -> float:
        """The larger of the two predicted standard deviations (inf: a direction uninformed)."""
        return math.sqrt(max(self.covariance[0][0], self.covariance[1][1], 0.0))


def linearized(predict: Callable, measured: np.ndarray, start) -> Linearization:
    """What :func:`solve` from ``start`` finds to first order, from its first three predictions.

    Parameters
    ----------
    predict, measured, start
        As :func:`solve`; ``start`` (the severities linearized at) in [0, 1]^2.

    Returns
    -------
    Linearization
        The linearized optimum, its predicted covariance, the predictions made.

    Raises
    ------
    ValueError
        A start outside [0, 1]^2 (before any prediction), or a channel with fewer than 8 samples.
    """
    theta = np.asarray(start, dtype=float)
    if theta.shape != (2,) or not np.all((theta >= BOUNDS[0]) & (theta <= BOUNDS[1])):  # NaN fails too
        raise ValueError(f"start must be two severities in [0, 1], got {start!r}")
    problem = _Problem(predict, measured)
    e, j = problem.residuals(theta), problem.jacobian(theta)
    optimum = problem.linearized_optimum(theta, e, j)
    _, _, covariance, _, unbounded = _covariance(problem, e - np.einsum("i,ink->nk", optimum - theta, j), j)
    return Linearization(tuple(map(float, optimum)), _pair(_unbounded(covariance, unbounded)), dict(problem.cache))


def _unbounded(m: np.ndarray, unbounded: np.ndarray) -> np.ndarray:
    """``m`` with what the record says nothing about unbounded (inf, no covariance)."""
    m[unbounded, :] = 0.0
    m[:, unbounded] = 0.0
    m[unbounded, unbounded] = math.inf
    return m


def _inverse(info: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The inverse of the information matrix on the directions it informs, and which
    severities a direction without information (an eigenvalue below NULL_INFORMATION of
    the largest) touches: their variance is unbounded, not the zero a pseudo-inverse gives."""
    values, vectors = np.linalg.eigh(0.5 * (info + info.T))
    null = values <= NULL_INFORMATION * max(float(values.max()), 0.0)
    kept = vectors[:, ~null]
    inverse = (kept / values[~null]) @ kept.T
    unbounded = (np.abs(vectors[:, null]) > 1e-6).any(axis=1)
    return inverse, unbounded


def _pair(m: np.ndarray) -> tuple[tuple[float, float], tuple[float, float]]:
    return ((float(m[0, 0]), float(m[0, 1])), (float(m[1, 0]), float(m[1, 1])))
