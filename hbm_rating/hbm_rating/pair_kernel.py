"""ISO/TS 18571, CORA and the MADYMO rating of one signal pair with one compiled call.

``rate_run`` rates each pair (a time history, or one component of a cross-plot) with all three methods. Their
compiled steps (corridor scores, the ISO phase search, the shifted pair's DTW and error sums, the CORA
cross-correlation, the WiFac sums), each a separate dispatch with its Python wrapper in ``iso18571``, ``cora``
and ``madymo_rating``, run here as one compiled call of the same kernels in the same order, so the numbers
are the same bit for bit; the results are then made by the same functions (``iso_result``, ``cora_result``,
``madymo_of_parts``). Only the usual case is taken: default-like parameters under which every kernel would be
used, a reference that is not all zero and finite correlations; otherwise :func:`rate_pair` returns None and the
caller rates the pair method by method (which raises the errors those methods raise, where they raise them).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .cora import CoraResult, cora_max_lag, cora_result
from .error_sums import WIFAC, _numpy_sum_kernel, _term_sums_kernel
from .iso18571 import (
    ISO18571Result,
    _compiled_warped_errors,
    _corridor_values_kernel,
    _error_score,
    _warped_errors_kernel,
    iso_result,
)
from .jit import compiled_calling
from .lagged_sums import _compiled_lag_search, _lag_grid, _lag_search_kernel, preferred_lag_order
from .madymo_rating import MadymoResult, madymo_of_parts, wifac_delta

__all__ = ["RatedPair", "rate_pair"]

# the compiled kernels :func:`_pair_kernel` calls: numba resolves these globals when it compiles it. numba's disk
# cache of that kernel holds their code too and is invalidated by edits to this file only: after editing a kernel
# of iso18571.py, lagged_sums.py, dtw.py or error_sums.py, touch this file (or remove its __pycache__/*.nb*);
# test_rate_pair_equals_the_methods_one_by_one compares the fused call with the methods
_corridor_jit: Any = None  # typed Any: None until the compiled kernel is set
_lag_jit: Any = None  # typed Any: None until the compiled kernel is set
_warped_jit: Any = None  # typed Any: None until the compiled kernel is set
_sums_jit: Any = None  # typed Any: None until the compiled kernel is set
_sum_jit: Any = None  # typed Any: None until the compiled kernel is set


def _compiled_pair() -> Callable[..., Any] | None:
    """:func:`_pair_kernel` compiled, with the kernels it calls; None without numba."""
    if _compiled_lag_search() is None or _compiled_warped_errors() is None:  # (binds the kernels these two call)
        return None
    return compiled_calling(_pair_kernel, globals(), {
        "_corridor_jit": _corridor_values_kernel, "_lag_jit": _lag_search_kernel,
        "_warped_jit": _warped_errors_kernel, "_sums_jit": _term_sums_kernel, "_sum_jit": _numpy_sum_kernel})


def _pair_kernel(r: NDArray[np.float64], c: NDArray[np.float64], inner: float, outer: float, square: bool,
                 iso_lag: int, iso_m: NDArray[np.float64],
                 iso_order: NDArray[np.intp], dtw_window: float, dt: float, points: int, cora_lag: int,
                 cora_m: NDArray[np.float64], cora_order: NDArray[np.intp], delta: float
                 ) -> tuple[bool, float, int, float, float, float, float, float, int, float, float, float, int, int,
                            float, float]:
    """The compiled steps of iso18571_validated, cora_validated and madymo_validated on one pair (compiled by numba):
    (usable, corridor score, ISO best lag index, its correlation, the four warped error sums, CORA best lag index,
    its value, sxx, syy, reference peak index, comparison peak index, the two WiFac sums). ``usable`` False: a case
    the methods handle otherwise (all-zero reference, no finite correlation, an unusable width), the rest unset.
    The means (corridor score, the phase search's centring) are mean_of's: numpy's sum divided by the size."""
    n = r.size
    norm = 0.0
    i_f = 0
    for i in range(n):  # np.maximum.reduce(np.abs(r)) and np.abs(r).argmax() (the first maximum)
        a = abs(r[i])
        if a > norm:
            norm = a
            i_f = i
    if norm == 0.0 or not inner * norm < outer * norm:
        return False, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0.0, 0.0, 0.0, 0, 0, 0.0, 0.0
    corridor = _sum_jit(_corridor_jit(r, c, inner * norm, outer * norm, square)) / n
    best, rho, finite, _, _ = _lag_jit(r, c, iso_lag, True, _sum_jit(r) / n, _sum_jit(c) / n, iso_m, iso_order, True)
    if not finite:
        return False, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0.0, 0.0, 0.0, 0, 0, 0.0, 0.0
    lag = best - iso_lag  # lags -iso_lag .. iso_lag
    if lag >= 0:
        c_s, r_s = c[lag:], r[:n - lag]
    else:
        c_s, r_s = c[:n + lag], r[-lag:]
    m = r_s.size
    radius = int(math.ceil(dtw_window * m)) - 1
    if m < 2:
        return False, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0.0, 0.0, 0.0, 0, 0, 0.0, 0.0
    m1, m2, s1, s2 = _warped_jit(c_s, r_s, max(0, min(radius, m - 1)), dt, points)
    c_best, k_best, c_finite, sxx, syy = _lag_jit(r, c, cora_lag, False, 0.0, 0.0, cora_m, cora_order, False)
    if not c_finite:
        return False, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0.0, 0.0, 0.0, 0, 0, 0.0, 0.0
    i_g = 0
    if r[i_f] > 0:  # g.argmax() (the first maximum), else g.argmin() (the first minimum)
        for i in range(1, n):
            if c[i] > c[i_g]:
                i_g = i
    else:
        for i in range(1, n):
            if c[i] < c[i_g]:
                i_g = i
    no_index = np.empty(0, dtype=np.intp)
    w1, w2 = _sums_jit(WIFAC, r, c, no_index, no_index, False, delta)
    return (True, corridor, best, rho, m1, m2, s1, s2, c_best, k_best, sxx, syy, i_f, i_g, w1, w2)


class RatedPair:
    """The numbers :func:`rate_pair` computed for one pair, made into each method's result when it is asked for
    (by the functions the methods themselves use: a MADYMO band error is raised where madymo_validated raises
    it)."""

    __slots__ = ("_x", "_r", "_c", "_iso_p", "_cora_p", "_parts")

    def __init__(self, x: NDArray[np.float64], r: NDArray[np.float64], c: NDArray[np.float64],
                 iso_p: Mapping[str, Any], cora_p: Mapping[str, Any], parts: tuple[Any, ...]) -> None:
        """``parts``: (corridor score, ISO shift, its phase score and correlation, magnitude and slope errors, CORA
        shift, its value, sxx, syy, peak indices of reference and comparison, the two WiFac sums)."""
        self._x, self._r, self._c = x, r, c
        self._iso_p, self._cora_p = iso_p, cora_p
        self._parts = parts

    def iso18571(self) -> ISO18571Result:
        """iso18571_validated(dt, r, c, iso_p)."""
        z, lag, e_p, rho, e_mag, e_slope = self._parts[:6]
        return iso_result(self._iso_p, z, e_p, lag, rho, e_mag, e_slope)

    def cora(self) -> CoraResult:
        """cora_validated(r, c, cora_p)."""
        z = self._parts[0]
        lag, k_best, sxx, syy = self._parts[6:10]
        return cora_result(self._cora_p, self._r.size, z, lag, k_best, sxx, syy)

    def madymo(self) -> MadymoResult:
        """madymo_validated(x, r, c)."""
        i_f, i_g, w1, w2 = self._parts[10:]
        return madymo_of_parts(self._x, self._r, self._c, i_f, i_g, w1, w2)


def rate_pair(dt: float, x: NDArray[np.float64], r: NDArray[np.float64], c: NDArray[np.float64],
              iso_p: Mapping[str, Any], cora_p: Mapping[str, Any]) -> RatedPair | None:
    """The numbers of iso18571_validated(dt, r, c, iso_p), cora_validated(r, c, cora_p) and madymo_validated(x, r,
    c), the same, from one compiled call; None without numba or where a method would take another path or raise
    (then rate the pair method by method). ``x``, ``r``, ``c``: finite 1-D float64 arrays of one length >= 10,
    ``x`` uniform with step ``dt`` s."""
    n = r.size
    key = (float(iso_p["inner_corridor_width"]), float(iso_p["outer_corridor_width"]),
           float(iso_p["corridor_exponent"]))
    if key != (float(cora_p["inner_corridor_width"]), float(cora_p["outer_corridor_width"]),
               float(cora_p["corridor_exponent"])) or key[2] not in (1.0, 2.0):
        return None  # the corridor kernel and one corridor score for both methods: as _Signals.corridor
    limit = float(iso_p["max_phase_shift"]) * n
    iso_lag = int(math.floor(limit))
    cora_lag = cora_max_lag(cora_p, n)
    if not (c.size == n and x.size == n and 0 <= iso_lag < n and 0 <= cora_lag < n and dt != 0.0):
        return None
    kernel = _compiled_pair()
    if kernel is None or not (r.flags.c_contiguous and c.flags.c_contiguous):
        return None
    (usable, corridor, best, rho, m1, m2, s1, s2, c_best, k_best, sxx, syy, i_f, i_g, w1,
     w2) = kernel(r, c, key[0], key[1], key[2] == 2.0, iso_lag, _lag_grid(n, iso_lag)[1],
                  preferred_lag_order(iso_lag), float(iso_p["dtw_window"]), float(dt),
                  int(iso_p["slope_smoothing_points"]), cora_lag, _lag_grid(n, cora_lag)[1],
                  preferred_lag_order(cora_lag), wifac_delta())
    if not usable:
        return None
    lag = int(best) - iso_lag
    e_p = 1.0 if lag == 0 else _error_score(abs(lag), limit, float(iso_p["phase_exponent"]))
    return RatedPair(x, r, c, iso_p, cora_p, (float(corridor), lag, e_p, float(rho), m1 / m2, s1 / s2,
                                              int(c_best) - cora_lag, float(k_best), float(sxx), float(syy),
                                              int(i_f), int(i_g), float(w1), float(w2)))
