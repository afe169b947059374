"""Banded dynamic time warping (DTW) of two equal-length signals: the optimal warping path.

Squared-difference cost, steps (1, 1), (1, 0), (0, 1) with unit weight, Sakoe-Chiba band
|i - j| <= radius (Sakoe & Chiba 1978, IEEE Trans. ASSP 26(1)); the recurrence
D[i, j] = cost[i, j] + min(D[i-1, j-1], D[i-1, j], D[i, j-1]). Backtracking from (m-1, m-1)
prefers the diagonal, then (i-1, j), then (i, j-1), on equal accumulated distances.

Two implementations of the same recurrence: a compiled one (numba, when it is installed: the rig's
venv has it; anti-diagonal by anti-diagonal, storing only the step directions for the backtrack) and a
numpy one (each band row vectorized through D[i, j] = min_k<=j (A[k] - C[k]) + C[j],
A: row cost plus the best of the two upper neighbours, C: cumulative row cost). They agree on the
path except where two accumulated distances tie to the last few bits (the numpy form sums in another
order); ``uses_numba()`` says which one :func:`dtw_path` uses. Set ``HBM_RATING_NO_NUMBA=1`` to force
the numpy one.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from .errors import SignalError
from .jit import compiled

__all__ = ["dtw_path", "dtw_path_numpy", "uses_numba"]


def _band(m: int, radius: int) -> int:
    return max(0, min(int(radius), m - 1))


def dtw_path_numpy(x: NDArray[np.float64], y: NDArray[np.float64],
                   radius: int) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Index pairs (ix, iy) of the optimal banded DTW path, numpy implementation (see module doc)."""
    m = x.size
    w = _band(m, radius)
    width = 2 * w + 1
    ypad = np.concatenate((np.zeros(w), y, np.zeros(w)))
    # the band is stored skewed: cell (i, t) is (i, j = i - w + t). prefix[i, t] = sum of cost[i, :t];
    # cells outside 0 <= j < m get a finite dummy cost, the head cells (j < 0) stay at +inf through the
    # recursion and the tail cells (j >= m) never feed a valid one.
    prefix = np.empty((m, width + 1))
    prefix[:, 0] = 0.0
    cost = np.subtract(x[:, None], np.lib.stride_tricks.sliding_window_view(ypad, width)[:m])
    np.square(cost, out=cost)
    np.cumsum(cost, axis=1, out=prefix[:, 1:])
    excl, incl = prefix[:, :-1], prefix[:, 1:]
    dist = np.empty((m, width))
    dist[0, :w] = np.inf
    dist[0, w:] = incl[0, w:] - incl[0, w - 1] if w else incl[0, w:]
    best = np.empty(width)
    for i in range(1, m):
        prev = dist[i - 1]
        np.minimum(prev[:-1], prev[1:], out=best[:-1])  # min(diagonal (i-1, j-1), up (i-1, j))
        best[-1] = prev[-1]
        np.subtract(best, excl[i], out=best)
        np.minimum.accumulate(best, out=best)
        np.add(best, incl[i], out=dist[i])
    flat = dist.ravel()
    item = flat.item
    inf = math.inf
    ix: list[int] = [m - 1]
    iy: list[int] = [m - 1]
    i = j = m - 1
    while i > 0 or j > 0:
        t = j - i + w
        k = i * width + t
        d_diag = item(k - width) if i > 0 and j > 0 else inf
        d_up = item(k - width + 1) if i > 0 and t + 1 < width else inf
        d_left = item(k - 1) if j > 0 and t > 0 else inf
        if d_diag <= d_up and d_diag <= d_left:
            i -= 1
            j -= 1
        elif d_up <= d_left:
            i -= 1
        else:
            j -= 1
        ix.append(i)
        iy.append(j)
    return np.asarray(ix[::-1], dtype=np.intp), np.asarray(iy[::-1], dtype=np.intp)


def _dtw_kernel(x: NDArray[np.float64], y: NDArray[np.float64], w: int) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """The recurrence by anti-diagonals, then the backtrack through stored step directions (compiled by numba).

    Cells (i, j) with i + j = s depend only on the anti-diagonals s - 1 (up (i-1, j), left (i, j-1)) and
    s - 2 (diagonal (i-1, j-1)), so each anti-diagonal is one loop without a carried dependency (it
    vectorizes). The operations per cell are those of the row-by-row form: D = (x_i - y_j)^2 + min of the
    three (a minimum is exact in any order), so D and the path are bit-identical. Three rolling rows hold
    D of anti-diagonals s, s-1, s-2, indexed by i + 1, with +inf just outside each anti-diagonal's valid
    cells (band and grid); ``step[s, i - lo(s)]`` keeps the backtrack's choice at each cell, made with
    the same tie rule (0 diagonal, 1 up, 2 left), so the backtrack needs no D matrix.
    """
    m = x.size
    inf = np.inf
    y_rev = y[::-1].copy()  # y[s - i] = y_rev[m - 1 - s + i]: ascending in i along an anti-diagonal
    rows = np.full((3, m + 2), inf)
    step = np.empty((2 * m - 1, w + 1), dtype=np.int8)  # at most w + 1 band cells per anti-diagonal
    d = x[0] - y[0]
    rows[0, 1] = d * d
    for s in range(1, 2 * m - 1):
        lo = max(0, s - (m - 1))  # valid i: 0 <= i, j < m and |i - j| <= w
        if s > w:
            lo = max(lo, (s - w + 1) // 2)
        hi = min(m - 1, s, (s + w) // 2)
        cur = rows[s % 3]
        prev = rows[(s - 1) % 3]
        cur[lo] = inf  # i = lo - 1 and hi + 1: the only cells outside [lo, hi] that s + 1 and s + 2 read
        cur[hi + 2] = inf
        xs = x[lo:hi + 1]
        ys = y_rev[m - 1 - s + lo:m - s + hi]
        diag = rows[(s - 2) % 3][lo:hi + 1]  # (i-1, j-1)
        up = prev[lo:hi + 1]  # (i-1, j)
        left = prev[lo + 1:hi + 2]  # (i, j-1)
        out = cur[lo + 1:hi + 2]
        choice = step[s]
        for q in range(hi - lo + 1):
            if up[q] <= left[q]:
                best = up[q]
                c = 1
            else:
                best = left[q]
                c = 2
            if diag[q] <= best:
                best = diag[q]
                c = 0
            d = xs[q] - ys[q]
            out[q] = d * d + best
            choice[q] = c
    ix = np.empty(2 * m, dtype=np.intp)
    iy = np.empty(2 * m, dtype=np.intp)
    n = 0
    i = m - 1
    j = m - 1
    ix[0] = i
    iy[0] = j
    while i > 0 or j > 0:
        s = i + j
        lo = max(0, s - (m - 1))
        if s > w:
            lo = max(lo, (s - w + 1) // 2)
        c = step[s, i - lo]
        if c == 0:
            i -= 1
            j -= 1
        elif c == 1:
            i -= 1
        else:
            j -= 1
        n += 1
        ix[n] = i
        iy[n] = j
    return ix[n::-1].copy(), iy[n::-1].copy()


def uses_numba() -> bool:
    """True when :func:`dtw_path` runs the compiled kernel (numba importable, not disabled)."""
    return compiled(_dtw_kernel) is not None


def dtw_path(x: NDArray[np.float64], y: NDArray[np.float64],
             radius: int) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Index pairs (ix, iy) of the optimal DTW path between equal-length x and y, band half-width ``radius``
    samples (clipped to [0, m - 1]). Compiled when numba is available, else numpy (see module doc)."""
    m = x.size
    if y.size != m:
        raise SignalError(f"dtw_warp: x and y must have the same length, got {m} and {y.size}")
    kernel = compiled(_dtw_kernel)
    if kernel is None:
        return dtw_path_numpy(x, y, radius)
    return kernel(np.ascontiguousarray(x, dtype=np.float64), np.ascontiguousarray(y, dtype=np.float64),
                   _band(m, radius))
