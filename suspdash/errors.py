"""The one exception the core raises for bad input.

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = ["ParameterError", "check_array", "check_instance", "check_scalar"]


class ParameterError(ValueError):
    """A parameter is outside its allowed range, not finite, or not a number.

    The message names the parameter, its unit, the allowed range and the value
    received, e.g. ``m must be a finite number > 0 [kg], got -3.0``.
    """

    def __init__(self, name: str, unit: str, allowed: str, value: object):
        self.name, self.unit, self.allowed, self.value = name, unit, allowed, value
        super().__init__(f"{name} must be {allowed} [{unit}], got {_show(value)}")


def _show(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _describe(lower: float | None, strict: bool) -> str:
    if lower is None:
        return "a finite number"
    return f"a finite number {'>' if strict else '>='} {lower:g}"


def check_instance(value, cls: type, name: str):
    """Return ``value`` if it is a ``cls``, else raise TypeError naming ``name``.

    An object argument (a :class:`~suspdash.Suspension`, a result) of the wrong type is a
    programming error, not a bad number: TypeError, e.g. ``s must be a Suspension, got dict``.
    """
    if not isinstance(value, cls):
        raise TypeError(f"{name} must be a {cls.__name__}, got {type(value).__name__}")
    return value


def check_scalar(value, name: str, unit: str, *, lower: float | None = None,
                 strict: bool = False) -> float:
    """Return ``value`` as a float, or raise ParameterError naming ``name`` and ``unit``."""
    allowed = _describe(lower, strict)
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ParameterError(name, unit, allowed, value)
    x = float(value)
    if not math.isfinite(x) or (lower is not None and (x <= lower if strict else x < lower)):
        raise ParameterError(name, unit, allowed, value)
    return x


def check_array(value, name: str, unit: str, *, lower: float | None = None,
                strict: bool = False) -> np.ndarray:
    """Return ``value`` as a float array of ndim <= 1, or raise ParameterError."""
    allowed = _describe(lower, strict)
    try:
        scalar = np.ndim(value) == 0
        if not scalar:
            arr = np.asarray(value)
    except (TypeError, ValueError):   # ragged or unconvertible sequences
        raise ParameterError(name, unit, allowed + " or a 1-D array of them", value) from None
    if scalar:
        return np.asarray(check_scalar(value, name, unit, lower=lower, strict=strict))
    if arr.ndim != 1 or arr.size == 0 or arr.dtype.kind not in "iuf":
        raise ParameterError(name, unit, allowed + " or a non-empty 1-D array of them", value)
    arr = arr.astype(float)
    bad = ~np.isfinite(arr)
    if lower is not None:
        bad |= (arr <= lower) if strict else (arr < lower)
    if bad.any():
        first = arr[np.argmax(bad)]
        raise ParameterError(name, unit, allowed + " (every element)", float(first))
    return arr
