"""Sums over samples of the per-sample terms of three rating errors, in one compiled pass each, equal bit for bit
to the numpy expressions they replace.

- ISO/TS 18571 magnitude error: sum|c_w - r_w| and sum|r_w| over the DTW-warped pair (r_w = r[ir], c_w = c[ic]);
- ISO/TS 18571 slope error: sum|dc - dr| and sum|dr| over the smoothed derivatives;
- MADYMO WiFac: sum W_n (1 - crit_n)^2 and sum W_n, W_n = max(f_n^2, g_n^2), crit_n = max(0, f_n g_n) /
  max(delta, W_n) (madymo_rating).

Each term is the same IEEE operation numpy applies per element (np.maximum(x, y) of two non-NaN values is
``x if x > y else y``: it gives the second on a tie, -0.0 for (0.0, -0.0)); the sums follow numpy's float64
summation of a contiguous array (np.add.reduce: pairwise halving, split points rounded down to a multiple of 8,
blocks of at most 128 terms summed with eight interleaved accumulators ((r0 + r1) + (r2 + r3)) + ((r4 + r5) +
(r6 + r7)) and the remainder added in order, fewer than 8 terms summed in order from 0.0). The kernels are compiled
by numba (see jit.py); without numba the callers keep their numpy expressions.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .jit import compiled, compiled_calling

__all__ = ["abs_error_sums", "wifac_sums", "numpy_sum", "compiled_term_sums", "ABS_ERROR", "WIFAC"]

ABS_ERROR = 0  # terms |a_i - b_i| and |b_i|
WIFAC = 1  # terms W_n (1 - crit_n)^2 and W_n, a = f (reference), b = g (comparison)

_BLOCK = 128  # numpy's PW_BLOCKSIZE: blocks up to this length are summed with eight accumulators


def abs_error_sums(a: NDArray[np.float64], b: NDArray[np.float64], ia: NDArray[np.intp] | None = None,
                   ib: NDArray[np.intp] | None = None) -> tuple[float, float] | None:
    """(sum|a_w - b_w|, sum|b_w|) with a_w = a[ia], b_w = b[ib] (a, b themselves without indices, equal lengths),
    as np.sum of those arrays gives them; None without numba (the caller keeps its numpy form)."""
    kernel = compiled_term_sums()
    if kernel is None:
        return None
    gather = ia is not None and ib is not None
    idx_a = np.ascontiguousarray(ia, dtype=np.intp) if gather else _NO_INDEX
    idx_b = np.ascontiguousarray(ib, dtype=np.intp) if gather else _NO_INDEX
    s1, s2 = kernel(ABS_ERROR, np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64),
                    idx_a, idx_b, gather, 0.0)
    return float(s1), float(s2)


def wifac_sums(f: NDArray[np.float64], g: NDArray[np.float64], delta: float) -> tuple[float, float] | None:
    """(sum W_n (1 - crit_n)^2, sum W_n) of reference f and comparison g (equal lengths) as madymo_rating's numpy
    form gives them; None without numba."""
    kernel = compiled_term_sums()
    if kernel is None:
        return None
    s1, s2 = kernel(WIFAC, np.ascontiguousarray(f, dtype=np.float64), np.ascontiguousarray(g, dtype=np.float64),
                    _NO_INDEX, _NO_INDEX, False, float(delta))
    return float(s1), float(s2)


_NO_INDEX = np.empty(0, dtype=np.intp)

# the compiled kernel :func:`_term_sums_kernel` calls: numba resolves this global when it compiles it
_sum_jit: Any = None  # typed Any: None until the compiled kernel is set


def compiled_term_sums() -> Callable[..., Any] | None:
    """:func:`_term_sums_kernel` compiled, with the summation kernel it calls bound; None without numba. Kernels
    that call _term_sums_kernel call this first (numba compiles them with its compiled form)."""
    return compiled_calling(_term_sums_kernel, globals(), {"_sum_jit": _numpy_sum_kernel})


def numpy_sum(values: NDArray[np.float64]) -> float | None:
    """float(np.add.reduce(values)) of a 1-D float64 array from the compiled summation kernel (the same float);
    None without numba."""
    kernel = compiled(_numpy_sum_kernel)
    return None if kernel is None else float(kernel(np.ascontiguousarray(values, dtype=np.float64)))


def _term_sums_kernel(mode: int, a: NDArray[np.float64], b: NDArray[np.float64], ia: NDArray[np.intp],
                      ib: NDArray[np.intp], gather: bool, delta: float) -> tuple[float, float]:
    """The two term arrays of ``mode`` (ABS_ERROR or WIFAC), then each summed in numpy's order
    (:func:`_numpy_sum_kernel`; compiled by numba)."""
    n = ia.size if gather else a.size
    terms = np.empty((2, n))
    for i in range(n):
        x = a[ia[i]] if gather else a[i]
        y = b[ib[i]] if gather else b[i]
        if mode == ABS_ERROR:
            terms[0, i] = abs(x - y)
            terms[1, i] = abs(y)
        else:
            w = x * x
            g2 = y * y
            w = w if w > g2 else g2  # np.maximum(f^2, g^2)
            crit = x * y
            crit = 0.0 if 0.0 > crit else crit  # np.maximum(0.0, f g)
            crit = crit / (delta if delta > w else w)  # / np.maximum(delta, W)
            crit = 1.0 - crit
            terms[0, i] = w * (crit * crit)
            terms[1, i] = w
    return _sum_jit(terms[0]), _sum_jit(terms[1])


def _numpy_sum_kernel(v: NDArray[np.float64]) -> float:
    """np.add.reduce of a contiguous float64 array, in numpy's order (compiled by numba; see the module doc).

    The pairwise halving is walked with an explicit stack (numba compiles no recursion inside one kernel): a node
    (start, length) longer than the block is split at length // 2 rounded down to a multiple of 8, its left half
    summed first, then its right half, and the two added, as numpy's recursion adds them.
    """
    n = v.size
    stack_start = np.empty(64, dtype=np.intp)
    stack_len = np.empty(64, dtype=np.intp)
    stack_left = np.empty(64)  # the left half's sum once it is known
    stack_state = np.empty(64, dtype=np.intp)  # 0: left half pending, 1: right half pending
    top = 0
    stack_start[0] = 0
    stack_len[0] = n
    stack_state[0] = 0
    done = False
    total = 0.0
    while not done:
        start = stack_start[top]
        length = stack_len[top]
        if length <= _BLOCK:
            # a leaf: numpy's block sum
            if length < 8:
                value = 0.0
                for k in range(length):
                    value += v[start + k]
            else:
                r0, r1, r2, r3 = v[start], v[start + 1], v[start + 2], v[start + 3]
                r4, r5, r6, r7 = v[start + 4], v[start + 5], v[start + 6], v[start + 7]
                k = 8
                stop = length - length % 8
                while k < stop:
                    r0 += v[start + k]
                    r1 += v[start + k + 1]
                    r2 += v[start + k + 2]
                    r3 += v[start + k + 3]
                    r4 += v[start + k + 4]
                    r5 += v[start + k + 5]
                    r6 += v[start + k + 6]
                    r7 += v[start + k + 7]
                    k += 8
                value = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
                while k < length:
                    value += v[start + k]
                    k += 1
            # hand the value up: a parent waiting for its left half goes on to its right half, a parent
            # waiting for its right half is complete (left + right) and hands its own value up
            while True:
                if top == 0:
                    total = value
                    done = True
                    break
                top -= 1
                if stack_state[top] == 0:
                    stack_left[top] = value
                    stack_state[top] = 1
                    half = stack_len[top] // 2
                    half -= half % 8
                    top += 1
                    stack_start[top] = stack_start[top - 1] + half
                    stack_len[top] = stack_len[top - 1] - half
                    stack_state[top] = 0
                    break
                value = stack_left[top] + value
        else:
            half = length // 2
            half -= half % 8
            top += 1
            stack_start[top] = start
            stack_len[top] = half
            stack_state[top] = 0
    return total
