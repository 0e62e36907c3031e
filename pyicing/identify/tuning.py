"""The recursive estimator's settings (:class:`Tuning`), and why the defaults.

**The process noise** (:attr:`Tuning.severity_rate`). A random walk of intensity q
(severity^2 per second) seen with information I (per second) is tracked with a time
constant tau = 1 / sqrt(q I), with an error variance sqrt(q / I) = 1 / (I tau). The two
targets pull q apart: a ramp is followed tau late (the 60 s detection target needs tau
well below 60 s), and the estimate's noise must stay far from 0.3 over an hour (the
no-false-alarm target, over some 3600 / tau independent stretches). In moderate
turbulence the wing's information puts tau at 7-12 s at the default: detection is limited
by the estimate's noise, not its lag (the development runs the default was chosen on:
docs/identify-method.md, "The process noise, and why"). The biases' process noise follows their
own time constant, :attr:`Tuning.bias_time_sec`, relative to each channel's R: 60 s (was 30).
Since the burn-in's joint covariance (issue 22) the residuals' level no longer anchors the
severities, and a faster bias lets the level's slow wander into them: on the clean hours of
tuning seeds 0 and 1 (moderate turbulence) the largest wing estimate was 0.062 and 0.144 at
30 s, 0.037 and 0.102 at 60 s, 0.383 and 5 false alarms (seed 1000) at 20 s. Slower still is
not better: a bias that cannot follow the model's offsets colors the innovations, R grows by
(1 + rho) / (1 - rho) and the wing is held (seed 0's hour: flagged identifiable in 96 % of
the rows at 30 s, 80 % at 45 s, 46 % at 60 s), which the never-confidently-wrong rule allows.

**The rates.** The filter updates at :attr:`Tuning.update_rate_hz` (5 Hz: the residuals'
correlation makes faster updates nearly as informative as fewer); the pitch gust is
reconstructed at :attr:`Tuning.gust_rate_hz` (at the update rate its input aliases).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from ..core.checks import finite
from .flight import check_rate

MIN_RECORD_SEC = 30.0  # the shortest record taken: the burn-in and some filtering after it


@dataclass(frozen=True)
class Tuning:
    """The recursive estimator's settings (module docstring: why these values).

    Validated when made.

    Parameters
    ----------
    update_rate_hz : float, optional
        The filter's update rate, Hz (a divisor of the pitch-rate gyro's rate).
    severity_rate : float, optional
        The square root of the severities' random-walk intensity, severity per sqrt(s).
    bias_time_sec : float, optional
        The biases' tracking time constant, s.
    noise_time_sec : float, optional
        The window of R's (the measurement noise's) estimate, s.
    burn_in_sec : float, optional
        The length of the batch fit the filter starts from, s (below :data:`MIN_RECORD_SEC`).
    prior : tuple of float, optional
        The (wing, tail) severities assumed before the data (default clean until the data
        say otherwise), each in [0, 1].
    prior_sigma : float, optional
        How unsure the prior is, severity (at most 1).
    pitch_gust : bool, optional
        Whether to reconstruct the pitch gust.
    gust_rate_hz : float, optional
        The rate the pitch gust is reconstructed at, Hz (a multiple of the update rate).

    Raises
    ------
    ValueError
        A rate, time or sigma that is not a finite positive number, a rate that does not divide
        the simulation's (:func:`pyicing.identify.flight.check_rate`), a prior that is not two
        severities in [0, 1], a ``prior_sigma`` above 1, or a burn-in not shorter than the
        shortest record.
    """

    update_rate_hz: float = 5.0
    severity_rate: float = 0.012
    bias_time_sec: float = 60.0
    noise_time_sec: float = 20.0
    burn_in_sec: float = 20.0
    prior: tuple[float, float] = (0.0, 0.0)
    prior_sigma: float = 0.5
    pitch_gust: bool = True
    gust_rate_hz: float = 10.0

    def __post_init__(self) -> None:
        names = ("update_rate_hz", "gust_rate_hz", "severity_rate", "bias_time_sec", "noise_time_sec", "burn_in_sec")
        for name in names:
            object.__setattr__(self, name, finite(name, getattr(self, name), positive=True))
        check_rate(self.update_rate_hz)
        check_rate(self.gust_rate_hz)
        if not isinstance(self.pitch_gust, bool):
            raise ValueError(f"pitch_gust must be True or False, got {self.pitch_gust!r}")
        prior = tuple(self.prior)
        if len(prior) != 2 or not all(
            isinstance(v, int | float) and not isinstance(v, bool) and 0.0 <= v <= 1.0 for v in prior
        ):
            raise ValueError(f"prior must be two severities in [0, 1], got {self.prior!r}")
        object.__setattr__(self, "prior", (float(prior[0]), float(prior[1])))
        sigma = finite("prior_sigma", self.prior_sigma, positive=True)
        if sigma > 1.0:
            raise ValueError(f"prior_sigma must be at most 1 (the severities' range), got {sigma!r}")
        if self.burn_in_sec >= MIN_RECORD_SEC:
            raise ValueError(f"burn_in_sec must be below the shortest record, {MIN_RECORD_SEC:g} s")

    def as_dict(self) -> dict:
        """The settings as a plain dict.

        Returns
        -------
        dict
            Each field's name and value.
        """
        return asdict(self)
