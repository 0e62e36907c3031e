"""A human pilot for the climb: McRuer's crossover model in pitch and roll, with an
effective time delay, a gain spread, and its own control limits. JSBSim-independent.

McRuer and Jex (1967, "A review of quasi-linear pilot models", IEEE Trans. Human Factors in
Electronics HFE-8(3)) and McRuer and Krendel (1974, "Mathematical models of human pilot
behavior", AGARDograph 188): in a compensatory tracking task a human operator adapts so that
the pilot-plus-airplane open loop is, near the crossover frequency ``omega_c``,
``Y_p Y_c = omega_c exp(-tau_e s) / s``; the pilot itself is a gain, a lead-lag equalizer
and an effective time delay ``tau_e`` of 0.2 to 0.4 s:

    Y_p(s) = K_p (T_L s + 1) / (T_I s + 1) exp(-tau_e s).

The pitch loop is set from the clean airplane's linear model (:func:`pyicing.flight.linearize`
at the Table 3 climb; docs/risk.md, "The pilot"): between the phugoid and the 3.2 rad/s
short period the attitude's response to the elevator is nearly flat in magnitude (about 25
deg of attitude per unit command from 1 to 3 rad/s, its phase -60 to -100 deg), a ``K``
plant, not ``K / s``; McRuer's rule for a ``K`` plant is lag equalization, so the pilot's
pitch equalizer is a lag ``1 / (T_I s + 1)`` with ``T_I`` = 1 s, and its gain, 0.05 per deg,
gives the loop (delay and the 20 Hz hold included) a 45 deg phase margin at a 1.26 rad/s
crossover and a gain margin of 1.56. The roll response is near ``K / s`` below the roll
mode's ``1 / T_R``; the roll loop carries a small lead against that lag, its gain a 1.5
rad/s crossover (0.02 of aileron command gives 1.4 deg/s of roll rate, measured).
An outer loop holds the airspeed through the pitch attitude, as the paper's pilot
holds 113 kn in the climb: ``theta_cmd = theta_ref + K_v (V - V_target) + K_i int(V -
V_target)``, clipped to +/- ``pitch_authority_deg``; the wings are held level, or at a
commanded bank (the hold's standard-rate turn, :func:`pyicing.risk.phases.hold_bank_command_deg`).

The delay is a sample-exact buffer: the pilot acts at ``rate_hz`` and sees each signal
``round(delay_sec * rate_hz)`` samples late (before the first sample it sees the first, the
steady state it starts from). Its commands are then rate-limited and clipped to its travel
and held between its samples.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ..core.checks import finite


@dataclass(frozen=True)
class PilotParameters:
    """The crossover pilot's gains, equalizers, delay and limits (docs/risk.md, "The pilot").

    Parameters
    ----------
    pitch_gain_norm_per_deg : float
        Elevator command per degree of pitch-attitude error at low frequency (0.05: with the
        lag, a 45 deg phase margin on the clean Table 3 climb's linear model).
    pitch_lead_sec, pitch_lag_sec : float
        The pitch equalizer's lead and lag time constants, s (0, 1: McRuer's lag for a K plant).
    roll_gain_norm_per_deg : float
        Aileron command per degree of bank error (0.02: a 1.5 rad/s crossover).
    roll_lead_sec, roll_lag_sec : float
        The roll equalizer's lead and lag, s (0.25 and 0.1: lead against the roll mode).
    speed_gain_deg_per_kt : float
        Pitch attitude commanded per knot of airspeed above the target (0.5).
    speed_integral_deg_per_kt_sec : float
        Its integral term, deg per knot-second (0.05).
    pitch_authority_deg : float
        The outer loop's largest pitch command about the reference, deg (5).
    delay_sec : float
        The effective time delay, s (0.3: the middle of McRuer's 0.2 .. 0.4 s).
    gain_factor : float
        Multiplies both attitude gains (1: nominal; a human's spread about it).
    rate_hz : float
        How often the pilot acts, Hz (20); it must divide the simulation's rate.
    travel_norm : float
        The largest elevator and aileron command the pilot gives, either sign (1: full travel).
    rate_norm_per_sec : float
        The fastest the pilot moves a control, command units per second (2: full travel in
        half a second, a CHOICE).
    """

    pitch_gain_norm_per_deg: float = 0.05
    pitch_lead_sec: float = 0.0
    pitch_lag_sec: float = 1.0
    roll_gain_norm_per_deg: float = 0.02
    roll_lead_sec: float = 0.25
    roll_lag_sec: float = 0.1
    speed_gain_deg_per_kt: float = 0.5
    speed_integral_deg_per_kt_sec: float = 0.05
    pitch_authority_deg: float = 5.0
    delay_sec: float = 0.3
    gain_factor: float = 1.0
    rate_hz: float = 20.0
    travel_norm: float = 1.0
    rate_norm_per_sec: float = 2.0

    def __post_init__(self) -> None:
        for name in ("pitch_gain_norm_per_deg", "roll_gain_norm_per_deg", "rate_hz", "rate_norm_per_sec"):
            finite(name, getattr(self, name), positive=True)
        for name in (
            "pitch_lead_sec",
            "pitch_lag_sec",
            "roll_lead_sec",
            "roll_lag_sec",
            "speed_gain_deg_per_kt",
            "speed_integral_deg_per_kt_sec",
            "pitch_authority_deg",
            "gain_factor",
        ):
            finite(name, getattr(self, name), minimum=0.0)
        finite("delay_sec", self.delay_sec, bounds=(0.0, 2.0))
        finite("travel_norm", self.travel_norm, bounds=(0.0, 1.0))
        for axis in ("pitch", "roll"):
            if getattr(self, f"{axis}_lag_sec") == 0.0 and getattr(self, f"{axis}_lead_sec") != 0.0:
                raise ValueError(f"{axis}_lead_sec needs a {axis}_lag_sec > 0 (a lead alone is not realizable)")

    @property
    def delay_samples(self) -> int:
        """The delay in the pilot's samples: ``round(delay_sec * rate_hz)``."""
        return round(self.delay_sec * self.rate_hz)


class _LeadLag:
    """``K (T_L s + 1) / (T_I s + 1)``, discretized with an exact first-order lag at ``dt``:
    ``K (r e + (1 - r) x)``, ``r = T_L / T_I``, ``x`` the lag of ``e`` (``x += alpha (e - x)``);
    a gain when T_I = 0. Its constants and state; :meth:`command` is one axis's sample."""

    def __init__(self, gain: float, lead_sec: float, lag_sec: float, dt_sec: float) -> None:
        self.gain = gain
        self.ratio = lead_sec / lag_sec if lag_sec > 0.0 else 1.0
        self.alpha = 1.0 - math.exp(-dt_sec / lag_sec) if lag_sec > 0.0 else 1.0
        self.x = 0.0  # the pilot starts at the trim, where every error is zero

    def command(self, error: float, trim: float, previous: float, step: float, travel: float) -> float:
        """The axis's command after one sample of ``error``: the equalizer's output added to
        the trim, moved from ``previous`` by at most ``step`` and clipped to +/- ``travel``
        (normalized; the comparisons written out, one Python call per axis and sample)."""
        self.x += self.alpha * (error - self.x)
        change = trim + self.gain * (self.ratio * error + (1.0 - self.ratio) * self.x) - previous
        moved = previous + (step if change > step else (-step if change < -step else change))
        return travel if moved > travel else (-travel if moved < -travel else moved)


class CrossoverPilot:
    """The climb pilot: holds an airspeed through the pitch attitude, and the wings level or
    a commanded bank (the hold's turn).

    Parameters
    ----------
    parameters : PilotParameters
        Gains, delay and limits.
    target_kcas : float
        The calibrated airspeed held, kn.
    theta_ref_deg : float
        The pitch attitude the outer loop commands about (the trim's), deg.
    elevator_trim_norm, aileron_trim_norm : float
        The commands at the trim: the pilot's corrections are added to them.

    Raises
    ------
    ValueError
        A number that is not finite.
    """

    def __init__(
        self,
        parameters: PilotParameters,
        target_kcas: float,
        theta_ref_deg: float,
        elevator_trim_norm: float,
        aileron_trim_norm: float = 0.0,
    ) -> None:
        if not isinstance(parameters, PilotParameters):
            raise ValueError(f"parameters must be PilotParameters, got {parameters!r}")
        self.p = parameters
        self.target_kcas = finite("target_kcas", target_kcas)
        self.theta_ref_deg = finite("theta_ref_deg", theta_ref_deg)
        self.trim = (finite("elevator_trim_norm", elevator_trim_norm), finite("aileron_trim_norm", aileron_trim_norm))
        self.dt_sec = 1.0 / parameters.rate_hz
        self._seen: deque | None = None
        p = parameters
        k = p.gain_factor
        self._pitch = _LeadLag(k * p.pitch_gain_norm_per_deg, p.pitch_lead_sec, p.pitch_lag_sec, self.dt_sec)
        self._roll = _LeadLag(k * p.roll_gain_norm_per_deg, p.roll_lead_sec, p.roll_lag_sec, self.dt_sec)
        self._speed_integral = 0.0
        self._step = p.rate_norm_per_sec * self.dt_sec  # the most a control moves in one sample
        self._travel = p.travel_norm
        self._speed_gain = p.speed_gain_deg_per_kt
        self._speed_integral_gain = p.speed_integral_deg_per_kt_sec
        self._authority = p.pitch_authority_deg
        self.commands = self.trim

    def step(
        self, theta_deg: float, phi_deg: float, airspeed_kcas: float, phi_cmd_deg: float = 0.0
    ) -> tuple[float, float]:
        """One of the pilot's samples: see the signals, act on those of ``delay_samples`` ago.

        Parameters
        ----------
        theta_deg, phi_deg : float
            Pitch attitude and bank now, deg.
        airspeed_kcas : float
            Calibrated airspeed now, kn.
        phi_cmd_deg : float, optional
            The bank the pilot means to fly now, deg (default 0: wings level). It is the
            pilot's own intention, so it is not delayed; the bank it is compared with is.

        Returns
        -------
        tuple of float
            The elevator and aileron commands (normalized, -1 .. 1), held until the next sample.
        """
        now = (theta_deg, phi_deg, airspeed_kcas)
        seen = self._seen
        if seen is None:  # before the flight the pilot has seen the steady state it starts from
            seen = self._seen = deque([now] * (self.p.delay_samples + 1), maxlen=self.p.delay_samples + 1)
        else:
            seen.append(now)
        theta, phi, speed = seen[0]
        # The equalizers (_LeadLag.command), each command moved by at most a step toward its
        # target and clipped to the travel.
        error_kt = speed - self.target_kcas
        self._speed_integral += error_kt * self.dt_sec
        offset = self._speed_gain * error_kt + self._speed_integral_gain * self._speed_integral
        authority = self._authority
        offset = authority if offset > authority else (-authority if offset < -authority else offset)
        theta_cmd = self.theta_ref_deg + offset
        step, travel = self._step, self._travel
        elevator_trim, aileron_trim = self.trim
        previous_elevator, previous_aileron = self.commands
        # nose above the command: push (elevator +); right wing down (phi > 0): left aileron (-)
        elevator = self._pitch.command(theta - theta_cmd, elevator_trim, previous_elevator, step, travel)
        aileron = self._roll.command(phi_cmd_deg - phi, aileron_trim, previous_aileron, step, travel)
        self.commands = (elevator, aileron)
        return self.commands
