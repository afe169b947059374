"""Optional numba compilation of the rating's inner loops (DTW, lagged sums and the best lag, smoothed
derivative, corridor scores, point-in-polygon).

``compiled(kernel)`` returns the kernel compiled by ``numba.njit`` (cached on disk, compiled on first
call), or None when numba is not installed or ``HBM_RATING_NO_NUMBA`` is set; callers then use their
numpy implementation. Importing numba takes ~0.3 s, so it happens on first use, not at import.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

__all__ = ["compiled", "numba_enabled"]

_CACHE: dict[Callable[..., Any], Callable[..., Any] | None] = {}


def numba_enabled() -> bool:
    """True when numba is importable and not disabled by ``HBM_RATING_NO_NUMBA``."""
    if os.environ.get("HBM_RATING_NO_NUMBA"):
        return False
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def compiled(kernel: Callable[..., Any]) -> Callable[..., Any] | None:
    """``kernel`` compiled with numba (nopython, nogil, disk cache), or None without numba."""
    if kernel not in _CACHE:
        if numba_enabled():
            import numba

            _CACHE[kernel] = numba.njit(cache=True, nogil=True)(kernel)
        else:
            _CACHE[kernel] = None
    return _CACHE[kernel]
