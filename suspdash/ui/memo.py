"""Results memoised per worker process, shared by the requests of every thread.

Each :class:`Memo` is the one owner of its results (``results.PASSIVE``,
``results.PAPERS``, ``family.FAMILIES``); what it holds is read-only
(:func:`freeze`), so no request can change what another is given.
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Callable, Mapping
from dataclasses import fields, is_dataclass
from functools import lru_cache
from typing import Generic, TypeVar

import numpy as np

__all__ = ["Memo", "freeze"]

T = TypeVar("T")


class Memo(Generic[T]):
    """The last ``maxsize`` results of ``make``, a pure function of hashable arguments.

    With ``once``, requests that ask for one result at the same time (the paper tab's
    figures, each a callback of its own) wait for one computation under a lock and share
    it; without it, two threads may compute one result at once and either is kept.
    """

    def __init__(self, make: Callable[..., T], maxsize: int, *, once: bool = False) -> None:
        self._get = lru_cache(maxsize=maxsize)(make)
        self._lock = threading.Lock() if once else contextlib.nullcontext()

    def get(self, *args) -> T:
        """``make(*args)``, computed once while it is among the last ``maxsize``."""
        with self._lock:
            return self._get(*args)

    def clear(self) -> None:
        """Forget every result (a test that counts core calls starts from none)."""
        with self._lock:
            self._get.cache_clear()

    def __len__(self) -> int:
        return self._get.cache_info().currsize


def freeze(*objs) -> None:
    """Every array reachable through ``objs`` (dataclass fields, mappings, tuples and
    lists) made read-only: results shared between requests, that nothing may write into."""
    for obj in objs:
        if isinstance(obj, np.ndarray):
            obj.flags.writeable = False
        elif is_dataclass(obj) and not isinstance(obj, type):
            freeze(*(getattr(obj, f.name) for f in fields(obj)))
        elif isinstance(obj, Mapping):
            freeze(*obj.values())
        elif isinstance(obj, tuple | list):
            freeze(*obj)
