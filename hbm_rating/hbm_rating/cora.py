"""CORA (CORrelation and Analysis, PDB): corridor rating and cross-correlation rating.

After Gehre, Gades, Wernicke, "Objective rating of signals using test and simulation responses",
ESV 2009 paper 09-0407, and the CORA 3.6 user's manual; defaults and their status in data/methods.yaml.

- corridor rating C: as the ISO corridor score (inner/outer half-widths a_0, b_0 of max|reference|,
  exponent K between them), averaged over the samples;
- cross-correlation rating, from the shift delta (|delta| <= D_MAX N samples) maximizing the normalized
  cross-correlation K(delta) = sum c(t+delta) r(t) / sqrt(sum c^2 sum r^2) over the overlap:
  phase V = 1 for |delta| <= D_MIN N, 0 for |delta| >= D_MAX N, ((D_MAX N - |delta|) / ((D_MAX - D_MIN) N))^k_V
  between; size G = (q if q <= 1 else 1/q)^k_G with q = sum c^2 / sum r^2 over the shifted overlap;
  progression P = (0.5 (K(delta) + 1))^k_P;
  cross = g_V V + g_G G + g_P P;
- total = g_1 C + g_2 cross.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import ParameterError, SignalError
from .iso18571 import corridor_score
from .lagged_sums import lag_search
from .parameters import parameters_with_overrides
from .signals import as_signal, check_same_length, check_uniform_time

__all__ = ["CoraResult", "cora", "cora_parameters", "cora_validated", "cora_max_lag", "cora_result"]


@dataclass(frozen=True)
class CoraResult:
    """CORA sub-ratings and total, all in [0, 1]."""

    corridor: float
    phase: float
    size: float
    progression: float
    cross_correlation: float
    overall: float
    shift_samples: int

    def sub_scores(self) -> dict[str, float]:
        """Sub-ratings by name: corridor, phase, size, progression, cross_correlation."""
        return {"corridor": self.corridor, "phase": self.phase, "size": self.size,
                "progression": self.progression, "cross_correlation": self.cross_correlation}


def cora_parameters(overrides: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Default CORA parameters (data/methods.yaml) updated by ``overrides``, validated."""
    p = parameters_with_overrides("cora", overrides)
    if not 0.0 <= float(p["min_phase_shift"]) < float(p["max_phase_shift"]) < 1.0:
        raise ParameterError(f"cora: need 0 <= min_phase_shift < max_phase_shift < 1, got "
                             f"{p['min_phase_shift']}, {p['max_phase_shift']}")
    if abs(float(p["weight_corridor"]) + float(p["weight_cross_correlation"]) - 1.0) > 1e-9:
        raise ParameterError(f"cora: weight_corridor + weight_cross_correlation must be 1, got "
                             f"{p['weight_corridor']} + {p['weight_cross_correlation']}")
    w = p["cross_correlation_weights"]
    if set(w) != {"phase", "size", "progression"} or abs(sum(float(v) for v in w.values()) - 1.0) > 1e-9:
        raise ParameterError(f"cora: cross_correlation_weights must be phase/size/progression summing to 1, got {w}")
    return p


def cora(time_s: ArrayLike, reference: ArrayLike, comparison: ArrayLike, *,
         params: Mapping[str, Any] | None = None) -> CoraResult:
    """CORA rating of ``comparison`` against ``reference`` (both (n,), same unit) on uniform ``time_s`` (s)."""
    p = cora_parameters(params)
    t = as_signal(time_s, "time_s", min_length=10)
    r = as_signal(reference, "reference", min_length=10)
    c = as_signal(comparison, "comparison", min_length=10)
    check_same_length(time_s=t, reference=r, comparison=c)
    check_uniform_time(t)
    return cora_validated(r, c, p)


def cora_validated(r: NDArray[np.float64], c: NDArray[np.float64], p: Mapping[str, Any], *,
                   corridor: float | None = None) -> CoraResult:
    """:func:`cora` of signals validated by the caller: reference ``r`` and comparison ``c`` finite 1-D float64
    arrays of one length >= 10 on a uniform time vector, ``p`` from :func:`cora_parameters`. ``corridor``: the
    corridor rating (:func:`corridor_score` of ``r``, ``c`` with ``p``'s widths and exponent) when the caller
    computed it already (the ISO/TS 18571 corridor score with the same three parameters is the same number)."""
    n = r.size
    if corridor is None:
        corridor = corridor_score(r, c, inner=float(p["inner_corridor_width"]),
                                  outer=float(p["outer_corridor_width"]), exponent=float(p["corridor_exponent"]))
    max_lag = cora_max_lag(p, n)
    found = lag_search(r, c, max_lag, pearson=False)
    if not found.finite:
        raise SignalError("reference/comparison: zero energy over every shifted window, cross-correlation undefined")
    return cora_result(p, n, corridor, found.lag, found.value, found.sxx, found.syy)


def cora_max_lag(p: Mapping[str, Any], n: int) -> int:
    """The largest shift (samples) of the cross-correlation of ``n``-sample signals: floor(D_MAX n)."""
    return int(math.floor(float(p["max_phase_shift"]) * n))


def cora_result(p: Mapping[str, Any], n: int, corridor: float, lag: int, k_best: float, sxx: float, syy: float
                ) -> CoraResult:
    """The CORA result of the corridor rating and the best shift ``lag`` of the cross-correlation of ``n``-sample
    signals (its value ``k_best``, the sums of squares ``sxx``, ``syy`` over that shift's overlap), parameters
    ``p``."""
    d_min, d_max = float(p["min_phase_shift"]) * n, float(p["max_phase_shift"]) * n
    if abs(lag) <= d_min:
        v = 1.0
    elif abs(lag) >= d_max:
        v = 0.0
    else:
        v = ((d_max - abs(lag)) / (d_max - d_min)) ** float(p["phase_exponent"])
    q = sxx / syy
    g = (q if q <= 1.0 else 1.0 / q) ** float(p["size_exponent"])
    prog = (0.5 * (k_best + 1.0)) ** float(p["progression_exponent"])
    w = p["cross_correlation_weights"]
    cross = float(w["phase"]) * v + float(w["size"]) * g + float(w["progression"]) * prog
    overall = float(p["weight_corridor"]) * corridor + float(p["weight_cross_correlation"]) * cross
    return CoraResult(corridor=corridor, phase=v, size=g, progression=prog, cross_correlation=cross,
                      overall=overall, shift_samples=lag)
