"""Optional numba compilation of the rating's inner loops (DTW, lagged sums and the best lag, smoothed
derivative, corridor scores, point-in-polygon, the sums of the magnitude / slope / WiFac error terms, the
arc-length resampling of a cross-plot loop), switched off by ``HBM_RATING_NO_NUMBA``.

``compiled(kernel)`` returns the kernel compiled by ``numba.njit`` (cached on disk, compiled on first
call), or None when numba is not installed or ``HBM_RATING_NO_NUMBA`` is set; callers then use their
numpy implementation. The mechanism is hbm_injury's :class:`hbm_injury.jit.KernelCompiler`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, MutableMapping
from typing import Any

from hbm_injury.jit import KernelCompiler

__all__ = ["compiled", "compiled_calling", "numba_enabled", "NO_NUMBA_ENV"]

NO_NUMBA_ENV = "HBM_RATING_NO_NUMBA"

_RATING = KernelCompiler(NO_NUMBA_ENV)
compiled = _RATING.compiled
numba_enabled = _RATING.numba_enabled


# kernel -> its compiled form whose inner kernels compiled_calling bound (a compiled form made again after
# KernelCompiler.forget is a new object, so its inner kernels are bound again)
_bound: dict[Callable[..., Any], Callable[..., Any]] = {}


def compiled_calling(kernel: Callable[..., Any], namespace: MutableMapping[str, Any],
                     inner: Mapping[str, Callable[..., Any]]) -> Callable[..., Any] | None:
    """`kernel` compiled after the compiled forms of the kernels it calls (`inner`: the global name `kernel`
    calls -> the plain kernel) are bound to those names in `namespace` (the globals of `kernel`'s module, where
    numba looks them up when it compiles `kernel`); None when numba is off or a kernel does not compile. The
    binding is done once per compiled form (later calls: two dictionary lookups)."""
    outer = compiled(kernel)
    if outer is not None and _bound.get(kernel) is outer:
        return outer
    done = {name: compiled(plain) for name, plain in inner.items()}
    if outer is None or any(k is None for k in done.values()):
        return None
    namespace.update(done)
    _bound[kernel] = outer
    return outer
