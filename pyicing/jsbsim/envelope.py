"""The model's envelope: where the C208B's aerodynamic data mean something, and a monitor
that says, each time step, whether a run is still inside it.

The XML (``aircraft/c208b/c208b.xml``) holds no alpha or beta tables: its longitudinal
aerodynamics are linear derivatives up to a stall angle and a straight post-stall break
beyond it; its lateral-directional ones are linear in beta. The limits below are what
those functions can stand for, plus the airplane's published structural and speed limits
and the ground:

=====================  =====================  ===================================================
limit                  value                  source
=====================  =====================  ===================================================
angle of attack        -12 .. +30 deg (body)  XML: no negative stall is modeled; the post-stall
                                              break (40 % of the slope, an assumption) stays near
                                              a flat plate's lift only up to about 30 deg
tail angle of attack   abs <= 30 deg          XML: the same post-stall break on the tail
sideslip               abs <= 15 deg          XML: linear lateral derivatives of a Cessna 182 in
                                              cruise (Roskam Part I, Airplane A)
load factor            -1.52 .. +3.8 g        14 CFR 23.337, normal category, flaps up (208B POH)
calibrated airspeed    <= 175 kt              208B Vmo 175 KIAS (POH; the model has no position
                                              error, so KIAS = KCAS)
ground                 no wheel on the        XML ground_reactions: contact points 55 in below
                       ground (``gear/wow``)  the reference line (the CG is on it)
                       and the CG at least
                       4.58 ft above it
propeller blades       not in BETA or         208B POH Section 2: the BETA range and reverse are
                       reverse in flight      prohibited in flight; the model's reverse thrust is
                                              a static calibration (engine/pt6a-114a.xml)
=====================  =====================  ===================================================

Statuses (:data:`STATUSES`), the worst of a run winning:

* ``ok``: every sample inside the limits, both stall margins >= 0;
* ``stalled``: a stall margin (``aero/wf/stall-margin-deg``, ``aero/ht/stall-margin-deg``)
  below zero while inside the limits: the post-stall break is modeled, so the run is
  still meaningful, but the airplane stalled;
* ``departed``: a sample outside the limits above (the numbers no longer mean anything,
  and the rest of the run, which came through them, is not the model's either);
* ``diverged``: NaN or infinity, or a state out of numeric bounds (:class:`Limits`);
* ``failed``: the point could not be flown (no trim, an invalid request); set by the
  caller with :meth:`EnvelopeMonitor.fail`.

The stall margins are the model's published outputs, computed at 10 Hz
(``systems/c208b-outputs.xml``): a stall is seen within 0.1 s of its start.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from math import isfinite

import numpy as np

STATUSES = ("ok", "stalled", "departed", "diverged", "failed")
# A long run checks the envelope every 12 JSBSim steps (10 Hz at 120 Hz): the rate the
# model publishes its stall margins at, and fast against the short period (2.9 rad/s).
# Every step would double the cost of a run (measured: a 700 s climb, 0.64 s to 1.34 s);
# runs whose peaks are sharp (overshoots) check every step.
SAMPLE_EVERY_STEPS = 12
_RANK = {status: rank for rank, status in enumerate(STATUSES)}


def _at(t: float) -> str:
    """When, in a message: ``at t = 12.3 s`` (formatted only for a sample that is reported)."""
    return f"at t = {t:.1f} s"


def worse(a: str, b: str) -> str:
    """The worse of two statuses (``failed`` > ``diverged`` > ``departed`` > ``stalled`` > ``ok``).

    Parameters
    ----------
    a, b : str
        Two of :data:`STATUSES`.

    Returns
    -------
    str
        ``a`` if it ranks at least as bad as ``b``, else ``b``.

    Raises
    ------
    ValueError
        Either is not a status.
    """
    for status in (a, b):
        if status not in _RANK:
            raise ValueError(f"status must be one of {', '.join(STATUSES)}, got {status!r}")
    return a if _RANK[a] >= _RANK[b] else b


@dataclass(frozen=True)
class Limits:
    """Where the model's data and the airplane's limits hold (module docstring: sources).

    Parameters
    ----------
    alpha_min_deg : float
        Lowest body angle of attack, deg (-12: no negative stall is modeled).
    alpha_max_deg : float
        Highest body angle of attack, deg (30: the post-stall break's end).
    tail_alpha_max_deg : float
        Largest tail angle of attack, either sign, deg (30).
    beta_max_deg : float
        Largest sideslip, either sign, deg (15: linear lateral derivatives).
    load_factor_min_g, load_factor_max_g : float
        Normal load factor range, g (-1.52 .. 3.8, 14 CFR 23.337).
    vmo_kcas : float
        Maximum operating speed, knots calibrated (175).
    gear_height_ft : float
        Least height of the CG above the ground, ft (55 in: the gear's contact points).
    true_airspeed_max_fps : float
        Numeric bound on the true airspeed, ft/s (1000); beyond it, ``diverged``.
    body_rate_max_rad_sec : float
        Numeric bound on each body rate p, q, r, rad/s (10); beyond it, ``diverged``.
    altitude_bounds_ft : tuple of float
        Numeric bounds on the altitude above sea level, ft (-2000, 100000); outside
        them, ``diverged``.
    """

    # The wing's lift in the XML is linear below the stall (aero/wf/alpha-eff-rad = alpha):
    # no negative stall. NACA 230-series sections stall negatively near -12 deg section angle
    # (Abbott and von Doenhoff); at -12 deg body angle (-9.4 deg wing angle with i_W = 2.62 deg)
    # the model's wing CL is -0.74, short of that, so the linear lift still stands there.
    alpha_min_deg: float = -12.0
    # Above the stall the XML's lift falls at 40 % of the pre-stall slope (an assumption).
    # At 30 deg its clean wing CL is 0.90, near a flat plate's 2 sin(a) cos(a) = 0.87
    # (Hoerner's deep-stall lift); beyond, the line heads for zero lift at 56 deg where a
    # real wing holds about 1.0, so its forces mean nothing there.
    alpha_max_deg: float = 30.0
    # The tail (aero/ht/stall-factor) breaks the same way beyond its 16 deg stall.
    tail_alpha_max_deg: float = 30.0
    # Lateral-directional derivatives are Roskam's Airplane A (Cessna 182) in cruise,
    # linear in beta (c208b.xml, axes SIDE/ROLL/YAW): a small-sideslip model; 15 deg is
    # about where a fin's linear lift ends (assumption).
    beta_max_deg: float = 15.0
    # 14 CFR 23.337 normal category, flaps up: +3.8 g / -1.52 g (Cessna 208B POH, Section 2).
    load_factor_min_g: float = -1.52
    load_factor_max_g: float = 3.8
    # Maximum operating speed, Vmo = 175 KIAS (Cessna 208B POH, Section 2; TCDS A37CE).
    vmo_kcas: float = 175.0
    # Gear contact points are 55 in below the reference line (c208b.xml ground_reactions),
    # on which the CG lies: a CG lower than this above the terrain puts a wheel on it.
    gear_height_ft: float = 55.0 / 12.0
    # Numeric bounds (diverged): far beyond anything a 175 KIAS propeller airplane can fly,
    # so a state past them is a blown-up integration, not flight.
    true_airspeed_max_fps: float = 1000.0  # about Mach 0.9 at sea level
    body_rate_max_rad_sec: float = 10.0  # 573 deg/s
    altitude_bounds_ft: tuple[float, float] = (-2000.0, 100000.0)


LIMITS = Limits()

# Node names read each step (JSBSim's own outputs and the model's published ones).
_NODES = {
    "time": "simulation/sim-time-sec",
    "alpha": "aero/alpha-deg",
    "beta": "aero/beta-deg",
    "tail_alpha": "aero/ht/alpha-total-rad",
    "wing_margin": "aero/wf/stall-margin-deg",
    "tail_margin": "aero/ht/stall-margin-deg",
    "nz": "accelerations/Nz",
    "vc": "velocities/vc-kts",
    "vt": "velocities/vt-fps",
    "p": "velocities/p-rad_sec",
    "q": "velocities/q-rad_sec",
    "r": "velocities/r-rad_sec",
    "h_sl": "position/h-sl-ft",
    "h_agl": "position/h-agl-ft",
    "wow": "gear/wow",
    "beta_blade": "powerplant/beta/blade-norm",
}

SAMPLE_NODES = dict(_NODES)  # what a monitor reads: the sample's key -> the property it is read from

_WORST_KEYS = (
    "peak_alpha_deg",
    "min_alpha_deg",
    "peak_abs_beta_deg",
    "peak_abs_tail_alpha_deg",
    "min_wing_stall_margin_deg",
    "min_tail_stall_margin_deg",
    "max_load_factor_g",
    "min_load_factor_g",
    "max_calibrated_airspeed_kts",
)


class EnvelopeMonitor:
    """Watch a running JSBSim model and classify it against :data:`LIMITS`.

    Call :meth:`update` after each step (or at each sample); it returns whether the run is
    still within the envelope (``ok`` or ``stalled``): False from the first sample outside
    it to the end of the run (:attr:`inside`; a departure stays departed). ``status`` is
    the worst so far, ``message`` the first reason for it (value, limit and time).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The model's executive (``C208B.fdm``; a ``C208B`` is accepted too).
    limits : Limits
        The envelope; :data:`LIMITS` unless a study asks for another.
    """

    def __init__(self, fdm, limits: Limits = LIMITS):
        fdm = getattr(fdm, "fdm", fdm)  # a C208B carries its executive
        pm = fdm.get_property_manager()
        missing = [name for name in _NODES.values() if not pm.hasNode(name)]
        if missing:
            raise ValueError(f"EnvelopeMonitor: the model does not define {', '.join(missing)}")
        self.limits = limits
        self._nodes = [(key, pm.get_node(name)) for key, name in _NODES.items()]
        self.status = "ok"
        self.message = ""
        self.first_exit_time_sec = math.nan
        self.first_stall_time_sec = math.nan
        self.samples = 0
        self.worst = dict.fromkeys(_WORST_KEYS, math.nan)
        self.first = {}  # status -> the first message that gave it

    # --- recording ---------------------------------------------------------------
    def _flag(self, status: str, message: str) -> None:
        if status not in self.first:
            self.first[status] = message
        if _RANK[status] > _RANK[self.status]:
            self.status, self.message = status, self.first[status]

    def fail(self, message: str) -> None:
        """Record that the point could not be flown (trim failure, invalid request).

        Parameters
        ----------
        message : str
            Why; it becomes :attr:`message` (``failed`` is the worst status).
        """
        self._flag("failed", message)

    def _track(self, v: dict) -> None:
        # A value replaces the worst so far when it is finite and the worst is NaN or beaten:
        # ``not value <= worst`` is ``max(worst, value)``'s choice, NaN's first fill included
        # (max keeps its first argument on a tie, so a tie keeps the worst as it is).
        w = self.worst
        alpha, nz = v["alpha"], v["nz"]
        if isfinite(alpha):
            if not alpha <= w["peak_alpha_deg"]:
                w["peak_alpha_deg"] = alpha
            if not alpha >= w["min_alpha_deg"]:
                w["min_alpha_deg"] = alpha
        value = abs(v["beta"])
        if isfinite(value) and not value <= w["peak_abs_beta_deg"]:
            w["peak_abs_beta_deg"] = value
        value = abs(math.degrees(v["tail_alpha"]))
        if isfinite(value) and not value <= w["peak_abs_tail_alpha_deg"]:
            w["peak_abs_tail_alpha_deg"] = value
        value = v["wing_margin"]
        if isfinite(value) and not value >= w["min_wing_stall_margin_deg"]:
            w["min_wing_stall_margin_deg"] = value
        value = v["tail_margin"]
        if isfinite(value) and not value >= w["min_tail_stall_margin_deg"]:
            w["min_tail_stall_margin_deg"] = value
        if isfinite(nz):
            if not nz <= w["max_load_factor_g"]:
                w["max_load_factor_g"] = nz
            if not nz >= w["min_load_factor_g"]:
                w["min_load_factor_g"] = nz
        value = v["vc"]
        if isfinite(value) and not value <= w["max_calibrated_airspeed_kts"]:
            w["max_calibrated_airspeed_kts"] = value

    @property
    def inside(self) -> bool:
        """True while no sample so far has left the envelope (a stall inside the data does not count)."""
        return math.isnan(self.first_exit_time_sec)

    def update(self) -> bool:
        """Read the current sample; True while the run is within the envelope (ok or stalled).

        Leaving is for good: from the first sample outside the limits (departed or diverged)
        to the end of the run every update returns False, even when a later sample lies
        inside the limits again, because the state it reached came through data that are
        not the model's. After it, samples still count toward :attr:`worst` and can still
        make the run ``diverged``, but a stall margin below zero no longer says ``stalled``:
        a stall is a statement about the data, and the run has left them.

        Returns
        -------
        bool
            True while every sample so far was inside the limits.
        """
        v = {key: node.get_double_value() for key, node in self._nodes}
        self.samples += 1
        t = v["time"]
        self._track(v)
        reason = self._divergence(v, t)
        status = "diverged"
        if not reason:
            reason, status = self._departure(v, t), "departed"
        if reason:
            self._flag(status, reason)
            if math.isnan(self.first_exit_time_sec):
                self.first_exit_time_sec = t
            return False
        if not self.inside:
            return False  # back within the limits, but not back in the model's data
        for surface, margin in (("wing", v["wing_margin"]), ("tail", v["tail_margin"])):
            if margin < 0.0:
                if "stalled" not in self.first:  # only the first stall's sentence is kept
                    self._flag("stalled", f"{surface} stall margin {margin:.2f} deg below zero {_at(t)}")
                if math.isnan(self.first_stall_time_sec):
                    self.first_stall_time_sec = t
                break
        return True

    def _divergence(self, v: dict, t: float) -> str:
        """Why this sample (at time ``t``, s) is numerically meaningless, as a sentence ('' if it is not)."""
        lim = self.limits
        if not all(map(isfinite, v.values())):
            key, value = next((key, value) for key, value in v.items() if not isfinite(value))
            return f"{_NODES[key]} is {value} {_at(t)}"
        if v["vt"] > lim.true_airspeed_max_fps:
            return f"true airspeed {v['vt']:.0f} ft/s above {lim.true_airspeed_max_fps:g} ft/s {_at(t)}"
        rate = max(abs(v["p"]), abs(v["q"]), abs(v["r"]))
        if rate > lim.body_rate_max_rad_sec:
            return f"body rate {rate:.1f} rad/s above {lim.body_rate_max_rad_sec:g} rad/s {_at(t)}"
        lo, hi = lim.altitude_bounds_ft
        if not lo <= v["h_sl"] <= hi:
            return f"altitude {v['h_sl']:.0f} ft outside [{lo:g}, {hi:g}] ft {_at(t)}"
        return ""

    def _departure(self, v: dict, t: float) -> str:
        """The first limit of :attr:`limits` this sample (at time ``t``, s) is outside, as a
        sentence ('' if none)."""
        lim = self.limits
        tail_deg = abs(math.degrees(v["tail_alpha"]))
        if v["alpha"] > lim.alpha_max_deg:
            return f"alpha {v['alpha']:.1f} deg above the data's {lim.alpha_max_deg:g} deg {_at(t)}"
        if v["alpha"] < lim.alpha_min_deg:
            return f"alpha {v['alpha']:.1f} deg below the data's {lim.alpha_min_deg:g} deg {_at(t)}"
        if tail_deg > lim.tail_alpha_max_deg:
            return f"tail angle of attack {tail_deg:.1f} deg beyond the data's {lim.tail_alpha_max_deg:g} deg {_at(t)}"
        if abs(v["beta"]) > lim.beta_max_deg:
            return f"sideslip {v['beta']:.1f} deg beyond the data's {lim.beta_max_deg:g} deg {_at(t)}"
        if v["nz"] > lim.load_factor_max_g:
            return f"load factor {v['nz']:.2f} g above the {lim.load_factor_max_g:g} g limit {_at(t)}"
        if v["nz"] < lim.load_factor_min_g:
            return f"load factor {v['nz']:.2f} g below the {lim.load_factor_min_g:g} g limit {_at(t)}"
        if v["vc"] > lim.vmo_kcas:
            return f"calibrated airspeed {v['vc']:.1f} kt above Vmo {lim.vmo_kcas:g} kt {_at(t)}"
        if v["wow"] > 0.5 or v["h_agl"] < lim.gear_height_ft:
            return f"on the ground (height {v['h_agl']:.1f} ft, gear {lim.gear_height_ft:.2f} ft) {_at(t)}"
        if v["beta_blade"] > 0.0:
            return (
                f"propeller blades in BETA or reverse in flight (powerplant/beta/blade-norm {v['beta_blade']:.2f}; "
                f"the POH prohibits it, and the model's reverse thrust is a static calibration) {_at(t)}"
            )
        return ""

    # --- results -------------------------------------------------------------------
    def summary(self) -> dict:
        """Status, message, first exit and stall times and the worst values, for a result row.

        Returns
        -------
        dict
            ``status``, ``message``, ``first_exit_time_sec`` and ``first_stall_time_sec``
            (seconds; NaN if never), and the peak and least values seen (units in the keys).
        """
        return {
            "status": self.status,
            "message": self.message,
            "first_exit_time_sec": self.first_exit_time_sec,
            "first_stall_time_sec": self.first_stall_time_sec,
            **self.worst,
        }

    def check(self) -> None:
        """Raise :class:`~pyicing.core.errors.EnvelopeError` unless the run stayed inside the
        envelope (``strict`` runs); a stall inside the data is allowed."""
        from ..core.errors import EnvelopeError

        if _RANK[self.status] >= _RANK["departed"]:
            raise EnvelopeError(self.message, self.first_exit_time_sec, self.status)


def status_of(samples: Mapping[str, np.ndarray], limits: Limits = LIMITS) -> str:
    """The status :class:`EnvelopeMonitor` reaches over recorded samples, at once: what
    :meth:`EnvelopeMonitor.update` at each sample in turn leaves in its ``status``
    (``tests/test_risk_speed.py`` holds the two equal). A sample not finite or beyond the
    numeric bounds makes the run ``diverged``; else one outside the limits ``departed``;
    else a stall margin below zero ``stalled`` (a stall after a departure is none, but the
    departure outranks it). The comparisons are the monitor's on the same doubles (the
    tail angle in degrees by :func:`math.degrees`' product), so the status is the same bit
    for bit. The risk flight records :data:`SAMPLE_NODES` at 5 Hz and calls this after the
    flight, at a small part of the monitor's cost.

    Parameters
    ----------
    samples : mapping of str to numpy.ndarray
        For each key of :data:`SAMPLE_NODES`, its property's samples in time order (one length).
    limits : Limits, optional
        The envelope (default :data:`LIMITS`).

    Returns
    -------
    str
        ``ok``, ``stalled``, ``departed`` or ``diverged``.

    Raises
    ------
    ValueError
        A key of :data:`SAMPLE_NODES` missing, or the samples not 1-D of one non-zero length.
    """
    missing = [key for key in _NODES if key not in samples]
    if missing:
        raise ValueError(f"status_of needs the samples of {', '.join(missing)}")
    v = {key: np.asarray(samples[key], dtype=float) for key in _NODES}
    shapes = {a.shape for a in v.values()}
    if len(shapes) != 1 or len(next(iter(shapes))) != 1 or not next(iter(shapes))[0]:
        raise ValueError(f"status_of needs one-dimensional samples of one non-zero length, got shapes {sorted(shapes)}")
    lim, (lo, hi) = limits, limits.altitude_bounds_ft
    rate = np.maximum(np.maximum(np.abs(v["p"]), np.abs(v["q"])), np.abs(v["r"]))
    diverged = (
        ~np.logical_and.reduce([np.isfinite(a) for a in v.values()])
        | (v["vt"] > lim.true_airspeed_max_fps)
        | (rate > lim.body_rate_max_rad_sec)
        | ~((lo <= v["h_sl"]) & (v["h_sl"] <= hi))
    )
    if diverged.any():
        return "diverged"
    alpha, nz = v["alpha"], v["nz"]
    departed = (
        (alpha > lim.alpha_max_deg)
        | (alpha < lim.alpha_min_deg)
        | (np.abs(np.degrees(v["tail_alpha"])) > lim.tail_alpha_max_deg)
        | (np.abs(v["beta"]) > lim.beta_max_deg)
        | (nz > lim.load_factor_max_g)
        | (nz < lim.load_factor_min_g)
        | (v["vc"] > lim.vmo_kcas)
        | (v["wow"] > 0.5)
        | (v["h_agl"] < lim.gear_height_ft)
        | (v["beta_blade"] > 0.0)
    )
    if departed.any():
        return "departed"
    if ((v["wing_margin"] < 0.0) | (v["tail_margin"] < 0.0)).any():
        return "stalled"
    return "ok"
