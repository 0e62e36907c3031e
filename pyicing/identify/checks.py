"""The number checks of the estimators' arguments: a finite number, or a positive one, with
a message naming the argument (ValueError)."""

from __future__ import annotations

import math


def number(name: str, value, *, positive: bool = False) -> float:
    """``value`` as a float if it is a finite number (and, with ``positive``, above 0)."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    if positive and value <= 0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return float(value)


def positive(name: str, value) -> float:
    """``value`` as a float if it is a finite number above 0."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a positive number, got {value!r}")
    return float(value)
