"""Rating of cross-plot signals (e.g. force vs deflection loops), which are not functions of time.

Both curves are re-parameterized by their normalized arc length s in [0, 1] (each axis scaled by the
reference's range, so force and deflection weigh alike) and resampled at the same s; then each
component x(s), y(s) is rated with a time-history method using s as the independent variable, so the
loading and the unloading branches are both compared. The sub-scores and the overall rating are the
means over the two components.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .content_cache import cached_by_content
from .errors import SignalError
from .jit import compiled, compiled_calling
from .signals import as_signal, check_same_length, check_uniform_time

__all__ = ["CrossPlotResult", "arc_length_resample", "truncate_unloading", "rate_cross_plot", "resample_cross_plot",
           "rate_resampled", "cross_plot_means", "resampled_loops", "clipped_resampled_loops"]


@dataclass(frozen=True)
class CrossPlotResult:
    """Component results (x(s) and y(s)) and their means."""

    x: Any
    y: Any
    sub_scores: dict[str, float]
    overall: float


def arc_length_resample(x: ArrayLike, y: ArrayLike, n: int, *, scale: tuple[float, float] = (1.0, 1.0)
                        ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """(s, x(s), y(s)) at n uniform normalized arc lengths; arc length measured on (x/scale_x, y/scale_y)."""
    xx, yy = as_signal(x, "x"), as_signal(y, "y")
    check_same_length(x=xx, y=yy)
    if n < 2:
        raise SignalError(f"n: need at least 2 resampling points, got {n}")
    sx, sy = scale
    if not (sx > 0 and sy > 0):
        raise SignalError(f"scale: both axis scales must be > 0, got {scale}")
    u = np.linspace(0.0, 1.0, n)
    return (u, *_resampled_at(xx, yy, u, sx, sy))


def _resampled_at(xx: NDArray[np.float64], yy: NDArray[np.float64], u: NDArray[np.float64], sx: float, sy: float
                  ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(x(u), y(u)) of a validated curve at normalized arc lengths u, arc length on (x/sx, y/sy), sx, sy > 0.
    Compiled when numba is available (the same operations: numba's np.hypot and np.interp give numpy's values),
    else numpy."""
    x_u, y_u, _ = _resampled_rows(xx, yy, u, sx, sy)
    return x_u, y_u


def _resampled_rows(xx: NDArray[np.float64], yy: NDArray[np.float64], u: NDArray[np.float64], sx: float, sy: float
                    ) -> tuple[NDArray[np.float64], NDArray[np.float64], bool]:
    """:func:`_resampled_at` and whether every resampled value is finite (so the loop needs no finiteness check)."""
    kernel = compiled(_resampled_at_kernel)
    if kernel is not None:
        xy, ok, finite = kernel(np.ascontiguousarray(xx, dtype=np.float64),
                                np.ascontiguousarray(yy, dtype=np.float64),
                                np.ascontiguousarray(u, dtype=np.float64), float(sx), float(sy))
        if not ok:
            raise SignalError("x/y: the curve has zero length")
        return xy[0], xy[1], finite
    seg = np.hypot(np.diff(xx) / sx, np.diff(yy) / sy)
    s = np.concatenate(([0.0], np.cumsum(seg)))
    if s[-1] <= 0.0:
        raise SignalError("x/y: the curve has zero length")
    keep = np.concatenate(([True], seg > 0))  # drop repeated points so s is strictly increasing
    s = s[keep] / s[-1]
    x_u, y_u = np.interp(u, s, xx[keep]), np.interp(u, s, yy[keep])
    return x_u, y_u, bool(np.isfinite(x_u).all() and np.isfinite(y_u).all())


def _resampled_at_kernel(xx: NDArray[np.float64], yy: NDArray[np.float64], u: NDArray[np.float64], sx: float,
                         sy: float) -> tuple[NDArray[np.float64], bool, bool]:
    """:func:`_resampled_at`'s numpy form point by point (compiled by numba): segment lengths hypot(dx / sx,
    dy / sy), their sequential cumulative sum, the points after a zero-length segment dropped, the arc lengths
    divided by the total, np.interp of x and y. Returns ((2, u.size) rows x(u), y(u); False when the total length
    is <= 0, where the numpy form raises; whether every x(u), y(u) is finite)."""
    n = xx.size
    s = np.empty(n)
    keep = np.empty(n, dtype=np.intp)  # indices of the points kept: the first, and each after a segment > 0
    s[0] = 0.0
    keep[0] = 0
    kept = 1
    for i in range(1, n):
        seg = np.hypot((xx[i] - xx[i - 1]) / sx, (yy[i] - yy[i - 1]) / sy)
        s[i] = s[i - 1] + seg
        if seg > 0:
            keep[kept] = i
            kept += 1
    out = np.empty((2, u.size))
    total = s[n - 1]
    if total <= 0.0:
        return out, False, False
    sk = np.empty(kept)
    xk = np.empty(kept)
    yk = np.empty(kept)
    for k in range(kept):
        sk[k] = s[keep[k]] / total
        xk[k] = xx[keep[k]]
        yk[k] = yy[keep[k]]
    out[0] = np.interp(u, sk, xk)
    out[1] = np.interp(u, sk, yk)
    finite = True
    for k in range(u.size):
        finite = finite and np.isfinite(out[0, k]) and np.isfinite(out[1, k])
    return out, True, finite


def truncate_unloading(x: ArrayLike, y: ArrayLike, y_end: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Cut a loading-unloading curve after its largest x at the first point where y <= y_end.

    Used when a reference loop stops before the force returns to zero (e.g. Lebarbe & Petit 2012
    end at 0.5-1.2 kN): the comparison is rated over the same part of its unloading.
    """
    xx, yy = as_signal(x, "x"), as_signal(y, "y")
    check_same_length(x=xx, y=yy)
    i_max = int(xx.argmax())
    below = yy[i_max:] <= y_end
    first = int(below.argmax())  # the first point at or below y_end after the largest x (0 when there is none)
    stop = i_max + first + 1 if below[first] else xx.size
    return xx[:stop], yy[:stop]


def resample_cross_plot(ref_x: ArrayLike, ref_y: ArrayLike, cmp_x: ArrayLike, cmp_y: ArrayLike, *, n: int = 1000
                        ) -> tuple[NDArray[np.float64], ...]:
    """(s, ref x(s), ref y(s), cmp x(s), cmp y(s)): both loops at n normalized arc lengths, each axis scaled by the
    reference's range (what :func:`rate_cross_plot` rates; compute once when rating one pair with several methods)."""
    rx, ry = as_signal(ref_x, "ref_x"), as_signal(ref_y, "ref_y")
    cx, cy = as_signal(cmp_x, "cmp_x"), as_signal(cmp_y, "cmp_y")
    scale = (float(np.ptp(rx)), float(np.ptp(ry)))
    if not (scale[0] > 0 and scale[1] > 0):
        raise SignalError(f"ref_x/ref_y: the reference curve has no extent in one axis (ranges {scale})")
    s, rxs, rys = _reference_resampled(rx, ry, n, scale)  # checks n and scale as arc_length_resample does
    check_same_length(x=cx, y=cy)
    cxs, cys = _resampled_at(cx, cy, s, *scale)  # what arc_length_resample(cx, cy, n, scale=scale) computes
    return s, rxs, rys, cxs, cys


def resampled_loops(ref_x: ArrayLike, ref_y: ArrayLike, cmp_x: ArrayLike, cmp_y: ArrayLike, *, n: int = 1000,
                    comparison_validated: bool = False
                    ) -> tuple[tuple[NDArray[np.float64], ...], float | None, bool]:
    """:func:`resample_cross_plot`'s loops (same values, same errors in the same order), the uniform step of s
    (check_uniform_time; None when it fails, so the caller's own check raises) and whether both resampled loops
    are finite (then they need no finiteness check), for callers that only read them: s and the reference loop
    are the cached read-only arrays, computed once per reference content. ``comparison_validated``: cmp_x, cmp_y
    are finite 1-D float64 arrays already (as_signal gave them), not checked again."""
    rx, ry = as_signal(ref_x, "ref_x"), as_signal(ref_y, "ref_y")
    if comparison_validated:
        cx, cy = cast("NDArray[np.float64]", cmp_x), cast("NDArray[np.float64]", cmp_y)  # no runtime subscript
    else:
        cx, cy = as_signal(cmp_x, "cmp_x"), as_signal(cmp_y, "cmp_y")
    s, rxs, rys, sx, sy, step, ref_finite = _reference_loop(rx, ry, n)
    check_same_length(x=cx, y=cy)
    cxs, cys, cmp_finite = _resampled_rows(cx, cy, s, sx, sy)
    return (s, rxs, rys, cxs, cys), (None if math.isnan(step) else step), ref_finite and cmp_finite


def clipped_resampled_loops(ref_x: NDArray[np.float64], ref_y: NDArray[np.float64], x: NDArray[np.float64],
                            y: NDArray[np.float64], *, n: int = 1000
                            ) -> tuple[tuple[NDArray[np.float64], ...], float | None, bool, int, int] | None:
    """rate_run's cross-plot steps in one compiled call: the comparison (x, y) from its first sample at or beyond
    ref_x[0] (from sample 0 when none is), cut by :func:`truncate_unloading` at ref_y[-1], and
    :func:`resampled_loops` of the reference and that clipped loop (the same numbers). Returns (loops, step of s,
    both loops finite, first sample, samples of the clipped loop); None without numba or wherever a step would
    raise or take another path (an invalid reference, a non-finite or too short comparison, a zero-length loop):
    then take the steps one by one, which raise as before. ``ref_x``, ``ref_y``: 1-D float arrays; ``x``, ``y``:
    1-D float64 arrays of one length."""
    kernel = compiled_calling(_clipped_loop_kernel, globals(), {"_resample_jit": _resampled_at_kernel})
    if kernel is None or x.dtype != np.float64 or y.dtype != np.float64 or x.ndim != 1 or x.shape != y.shape:
        return None
    try:
        s, rxs, rys, sx, sy, step, ref_finite = _checked_reference_loop(ref_x, ref_y, n)
    except (SignalError, TypeError):
        return None
    usable, start, size, xy, finite = kernel(np.ascontiguousarray(x), np.ascontiguousarray(y), float(ref_x[0]),
                                             float(ref_y[-1]), s, sx, sy)
    if not usable:
        return None
    return (s, rxs, rys, xy[0], xy[1]), (None if math.isnan(step) else step), ref_finite and finite, start, size


# the compiled kernel :func:`_clipped_loop_kernel` calls: numba resolves this global when it compiles it (its disk
# cache holds that kernel's code too, invalidated by edits to this file, where both are)
_resample_jit: Any = None  # typed Any: None until the compiled kernel is set


def _clipped_loop_kernel(x: NDArray[np.float64], y: NDArray[np.float64], x_start: float, y_end: float,
                         u: NDArray[np.float64], sx: float, sy: float
                         ) -> tuple[bool, int, int, NDArray[np.float64], bool]:
    """The first sample with x >= x_start (0 when none), truncate_unloading of the rest at y_end, then
    :func:`_resampled_at_kernel` of the clipped loop (compiled by numba): (usable: the clipped part finite, >= 10
    samples and of nonzero length, start, samples, (2, u.size) x(u), y(u), whether they are finite)."""
    n = x.size
    empty = np.empty((2, 0))
    start = 0
    for i in range(n):
        if x[i] >= x_start:
            start = i
            break
    i_max = start  # xx.argmax() of the rest: its first maximum (the rest is finite, checked here)
    for i in range(start, n):
        if not (np.isfinite(x[i]) and np.isfinite(y[i])):
            return False, 0, 0, empty, False
        if x[i] > x[i_max]:
            i_max = i
    stop = n
    for i in range(i_max, n):  # the first point at or below y_end after the largest x
        if y[i] <= y_end:
            stop = i + 1
            break
    size = stop - start
    if size < 10:
        return False, 0, 0, empty, False
    xy, ok, finite = _resample_jit(x[start:stop], y[start:stop], u, sx, sy)
    if not ok:
        return False, 0, 0, empty, False
    return True, start, size, xy, finite


@cached_by_content(maxsize=64, copies=False)
def _checked_reference_loop(rx: NDArray[np.float64], ry: NDArray[np.float64], n: int
                            ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float, float,
                                       float, bool]:
    """:func:`_reference_loop` of a reference loop validated here (as_signal), once per content (errors raised,
    not cached)."""
    return _reference_loop(as_signal(rx, "ref_x"), as_signal(ry, "ref_y"), n)


@cached_by_content(maxsize=64, copies=False)
def _reference_loop(rx: NDArray[np.float64], ry: NDArray[np.float64], n: int
                    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float, float, float,
                               bool]:
    """(s, ref x(s), ref y(s), range of x, range of y, uniform step of s or NaN, whether x(s), y(s) are finite) of a
    validated reference loop, with resample_cross_plot's checks of the ranges (raised, not cached); once per loop
    content, read-only."""
    scale = (float(np.ptp(rx)), float(np.ptp(ry)))
    if not (scale[0] > 0 and scale[1] > 0):
        raise SignalError(f"ref_x/ref_y: the reference curve has no extent in one axis (ranges {scale})")
    s, rxs, rys = arc_length_resample(rx, ry, n, scale=scale)
    try:
        step = check_uniform_time(as_signal(s, "time_s", min_length=10))
    except SignalError:
        step = math.nan
    finite = bool(np.isfinite(rxs).all() and np.isfinite(rys).all())
    return s, rxs, rys, scale[0], scale[1], step, finite


@cached_by_content(maxsize=64)
def _reference_resampled(x: NDArray[np.float64], y: NDArray[np.float64], n: int, scale: tuple[float, float]
                         ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """:func:`arc_length_resample` of a reference loop, computed once per loop content (the same for every run)."""
    return arc_length_resample(x, y, n, scale=scale)


def rate_resampled(resampled: tuple[NDArray[np.float64], ...],
                   method: Callable[[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]], Any]
                   ) -> CrossPlotResult:
    """``method(s, ref, cmp)`` on each component of a :func:`resample_cross_plot` result, and the means."""
    s, rxs, rys, cxs, cys = resampled
    res_x = method(s, rxs, cxs)
    return cross_plot_means(res_x, method(s, rys, cys))


def cross_plot_means(res_x: Any, res_y: Any) -> CrossPlotResult:
    """The cross-plot result of the component results x(s), y(s): sub-scores and overall are their means."""
    sx, sy = res_x.sub_scores(), res_y.sub_scores()
    subs = {k: 0.5 * (sx[k] + sy[k]) for k in sx}
    return CrossPlotResult(x=res_x, y=res_y, sub_scores=subs, overall=0.5 * (res_x.overall + res_y.overall))


def rate_cross_plot(ref_x: ArrayLike, ref_y: ArrayLike, cmp_x: ArrayLike, cmp_y: ArrayLike,
                    method: Callable[[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]], Any], *,
                    n: int = 1000) -> CrossPlotResult:
    """Rate the comparison loop against the reference loop with ``method(s, ref, cmp)`` per component.

    ``method`` returns an object with ``sub_scores()`` and ``overall`` (iso18571, cora, madymo_rating).
    """
    return rate_resampled(resample_cross_plot(ref_x, ref_y, cmp_x, cmp_y, n=n), method)
