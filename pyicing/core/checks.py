"""The one check of a scalar argument, and the command line's option types built on it.

Every function, class and command of pyicing checks its numbers here, before any work, so
that a bad one gets the same one-line message everywhere: ``NAME must be a number``,
``must be finite``, ``must be > 0``, ``must be >= LOW``, ``must lie in [LOW, HIGH]``,
each with the value given (``ValueError``); a count or a seed gets
``NAME must be a whole number >= LOW`` (:func:`whole`). The option types give argparse the same
(``argparse.ArgumentTypeError``; argparse names the option).
"""

from __future__ import annotations

import argparse
import numbers
from collections.abc import Iterable

import numpy as np


def finite(
    name: str,
    value,
    *,
    positive: bool = False,
    minimum: float | None = None,
    bounds: tuple[float, float] | None = None,
) -> float:
    """``value`` as a float, or ``ValueError`` naming ``name`` and what is allowed.

    Parameters
    ----------
    name : str
        The argument as the caller typed it (a Python argument, or an option such as
        ``--duration-sec``).
    value : object
        What was given: a real number (Python's or numpy's; not a bool, not a string).
    positive : bool, optional
        Above zero.
    minimum : float, optional
        At least this.
    bounds : tuple of float, optional
        Within ``[low, high]``.

    Returns
    -------
    float
        ``value`` as a float, finite and within what was asked.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):  # numpy's numbers are Real
        raise ValueError(f"{name} must be a number, got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if positive and value <= 0.0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    if minimum is not None and value < minimum:
        raise ValueError(f"{name} must be >= {minimum:g}, got {value!r}")
    if bounds is not None and not bounds[0] <= value <= bounds[1]:
        raise ValueError(f"{name} must lie in [{bounds[0]:g}, {bounds[1]:g}], got {value!r}")
    return value


def whole(name: str, value, low: int = 0, high: int | None = None) -> int:
    """``value`` as an int, if it is a whole number in ``[low, high]``: a count, a seed, a
    number of steps (a bool or a float is refused, even 2.0: a count is typed as one).

    Parameters
    ----------
    name : str
        What the value is, for the message.
    value : int
        The value (a Python or numpy integer).
    low : int, optional
        The smallest allowed (default 0).
    high : int, optional
        The largest allowed (default: no limit).

    Returns
    -------
    int
        ``value``.

    Raises
    ------
    ValueError
        ``NAME must be a whole number >= LOW`` (or ``in [LOW, HIGH]``), with the value given.
    """
    if (
        isinstance(value, bool)
        or not isinstance(value, numbers.Integral)
        or value < low
        or (high is not None and value > high)
    ):
        allowed = f">= {low}" if high is None else f"in [{low}, {high}]"
        raise ValueError(f"{name} must be a whole number {allowed}, got {value!r}")
    return int(value)


def finite_values(name: str, values: Iterable) -> tuple[float, ...]:
    """Every value of a sequence (a table's column) as a float, or ``ValueError`` naming
    ``name`` and the first row that is not a finite number.

    Parameters
    ----------
    name : str
        The column or argument, as named in the message.
    values : iterable
        The numbers (any shape numpy reads; flattened).

    Returns
    -------
    tuple of float
        Each value as a float, in order.
    """
    try:
        array = np.asarray(values, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numbers, got {values!r}") from None
    if not np.isfinite(array).all():
        raise ValueError(f"{name} must be finite (row {int(np.argmin(np.isfinite(array)))} is not)")
    return tuple(float(v) for v in array)


def severity_option(text: str) -> float:
    """An option's ice severity, 0 (clean) .. 1 (the paper's full ice).

    Parameters
    ----------
    text : str
        The option's value as typed.

    Returns
    -------
    float
        The severity; ``argparse.ArgumentTypeError`` if not a number in [0, 1].
    """
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a severity is a number from 0 to 1, got {text!r}") from None
    if not 0.0 <= value <= 1.0:  # also refuses NaN
        raise argparse.ArgumentTypeError(f"a severity is a number from 0 to 1, got {text!r}")
    return value


def seed_option(text: str, maximum: int | None = None) -> str:
    """An option's seed as typed (a whole number >= 0, at most ``maximum``); kept as text:
    a seed is no quantity. ASCII digits only: ``str.isdigit`` also takes '²', which ``int``
    refuses.

    Parameters
    ----------
    text : str
        The seed, as the command line gives it.
    maximum : int, optional
        The largest seed allowed (none if not given).

    Returns
    -------
    str
        ``text`` itself; ``argparse.ArgumentTypeError`` if it is not such a number.
    """
    whole = text.isascii() and text.isdigit()
    if not whole or (maximum is not None and int(text) > maximum):
        allowed = ">= 0" if maximum is None else f"in [0, {maximum}]"
        raise argparse.ArgumentTypeError(f"a seed is a whole number {allowed}, got {text!r}")
    return text


def positive_int_option(text: str) -> int:
    """An option's whole number above zero (a count of workers, of cases).

    Parameters
    ----------
    text : str
        The count, as the command line gives it (decimal digits).

    Returns
    -------
    int
        The count.

    Raises
    ------
    argparse.ArgumentTypeError
        Not a whole number, or not above 0.
    """
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be above 0, got {value}")
    return value
