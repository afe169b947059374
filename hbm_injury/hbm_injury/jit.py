"""Optional numba compilation of the criteria's inner loops (batched CFC filter, HIC lag search, cumulative
integral, Nij, VC series).

``compiled(kernel)`` returns the kernel compiled by ``numba.njit`` (cached on disk, compiled on first call),
or None when numba is not installed or ``HBM_INJURY_NO_NUMBA`` is set; callers then use their numpy/scipy
implementation, which gives the same numbers (each kernel's module says how, the tests compare both on real
runs). Importing numba takes ~0.3 s, so it happens on first use, not at import.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

__all__ = ["compiled", "forget", "numba_enabled", "NO_NUMBA_ENV"]

NO_NUMBA_ENV = "HBM_INJURY_NO_NUMBA"

_CACHE: dict[Callable[..., Any], Callable[..., Any] | None] = {}


def numba_enabled() -> bool:
    """True when numba is importable and not disabled by ``HBM_INJURY_NO_NUMBA``."""
    if os.environ.get(NO_NUMBA_ENV):
        return False
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def compiled(kernel: Callable[..., Any]) -> Callable[..., Any] | None:
    """``kernel`` compiled with numba (nopython, nogil, disk cache, no fast-math: IEEE arithmetic in source
    order), or None without numba. The choice is made once per kernel and process."""
    if kernel not in _CACHE:
        if numba_enabled():
            import numba

            _CACHE[kernel] = numba.njit(cache=True, nogil=True)(kernel)
        else:
            _CACHE[kernel] = None
    return _CACHE[kernel]


def forget() -> None:
    """Drop the choices made so far, so the next ``compiled`` call reads ``HBM_INJURY_NO_NUMBA`` again (tests
    run both forms in one process)."""
    _CACHE.clear()
