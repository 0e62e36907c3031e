"""Modal analysis of a linear model: eigenvalues, natural frequency, damping, and
which mode is which."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Mode:
    """One mode of a linear model: a real root or a complex pair of its state matrix.

    Made by :func:`longitudinal_modes` and :func:`lateral_modes`.

    Parameters
    ----------
    name : str
        The mode's name (e.g. ``"phugoid"``, ``"dutch_roll"``, ``"mode_1"``).
    eigenvalue : complex
        The eigenvalue, 1/s; of a pair, the one with the non-negative imaginary part.
    natural_frequency_rad_sec : float
        The natural frequency ``|lambda|``, rad/s.
    damping_ratio : float
        ``-Re(lambda) / |lambda|`` (1 for a zero root).
    """

    name: str
    eigenvalue: complex  # the one with non-negative imaginary part
    natural_frequency_rad_sec: float
    damping_ratio: float

    @property
    def oscillatory(self) -> bool:
        return abs(self.eigenvalue.imag) > 0.0


def _mode(name: str, lam: complex) -> Mode:
    wn = abs(lam)
    zeta = -lam.real / wn if wn > 0 else 1.0
    return Mode(name, complex(lam.real, abs(lam.imag)), float(wn), float(zeta))


def _distinct_roots(a: np.ndarray) -> list[complex]:
    """One eigenvalue per real root or complex pair, sorted by magnitude."""
    lam = np.linalg.eigvals(np.asarray(a, dtype=float))
    roots = [complex(v) for v in lam if v.imag >= 0.0]
    return sorted(roots, key=abs)


def longitudinal_modes(a: np.ndarray) -> dict[str, Mode]:
    """Phugoid (the slower pair) and short period (the faster pair) of a 4x4
    longitudinal A.

    Each root (one per real eigenvalue or complex pair) is sorted by magnitude. Where a
    pair has split into real roots, no pair name is claimed: every root is keyed by its
    place from slowest to fastest, ``real_<i>`` for a real root and ``pair_<i>`` for a
    pair (``i`` from 1), and the mode is named ``mode_<i>``.

    Parameters
    ----------
    a : numpy.ndarray
        The state matrix, 4x4 (e.g. ``linearize(model, trim).A``: x = [u, alpha, q,
        theta], time in seconds).

    Returns
    -------
    dict of str to Mode
        ``{"phugoid": ..., "short_period": ...}`` when there are two complex pairs,
        else the roots keyed as above. Each :class:`Mode` holds the eigenvalue with the
        non-negative imaginary part (1/s), the natural frequency ``|lambda|`` (rad/s)
        and the damping ratio ``-Re(lambda) / |lambda|`` (1 for a zero root).
    """
    roots = _distinct_roots(a)
    pairs = [r for r in roots if r.imag > 0]
    if len(pairs) == 2:
        return {"phugoid": _mode("phugoid", pairs[0]), "short_period": _mode("short_period", pairs[1])}
    return {f"real_{i}" if r.imag == 0 else f"pair_{i}": _mode(f"mode_{i}", r) for i, r in enumerate(roots, 1)}


def lateral_modes(a: np.ndarray) -> dict[str, Mode]:
    """Spiral (slowest real root), roll (fastest real root) and Dutch roll (the pair).

    The roots are one per real eigenvalue or complex pair; a mode not found (no pair, or
    fewer than two real roots for the roll) is left out of the result.

    Parameters
    ----------
    a : numpy.ndarray
        The state matrix, 4x4 (e.g. ``linearize_lateral(model, trim).A``: x = [beta, p,
        r, phi], time in seconds).

    Returns
    -------
    dict of str to Mode
        ``"dutch_roll"`` (the slowest complex pair), ``"spiral"`` (the real root of the
        least magnitude) and ``"roll"`` (of the greatest), each where there is one.
    """
    roots = _distinct_roots(a)
    reals = sorted((r for r in roots if r.imag == 0), key=abs)
    pairs = [r for r in roots if r.imag > 0]
    out: dict[str, Mode] = {}
    if pairs:
        out["dutch_roll"] = _mode("dutch_roll", pairs[0])
    if reals:
        out["spiral"] = _mode("spiral", reals[0])
        if len(reals) > 1:
            out["roll"] = _mode("roll", reals[-1])
    return out
