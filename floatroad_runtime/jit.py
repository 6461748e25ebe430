"""numba compilation with the on-disk cache where one can be written."""

from __future__ import annotations

from collections.abc import Callable

import numba


def njit_cached(fn: Callable) -> Callable:
    """``numba.njit(cache=True)`` (cache in ``NUMBA_CACHE_DIR``, else next to the module, else
    the user cache directory); compiled once per process where no cache location is writable
    (numba then refuses to decorate)."""
    try:
        return numba.njit(cache=True)(fn)
    except RuntimeError:
        return numba.njit(fn)
