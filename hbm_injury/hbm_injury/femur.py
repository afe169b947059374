"""Femur criteria: peak axial force and the force-duration criterion (ECE R94)."""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import numpy as np

from .data import limits
from .errors import InvalidParameterError
from .results import PeakResult
from .signals import check_signal, check_time

__all__ = ["femur_peak_force", "femur_force_duration"]


def femur_peak_force(time_s: np.ndarray, force_n: np.ndarray) -> PeakResult:
    """Largest |axial force| (N) and its time (s) (the sign convention of the axial channel is not assumed)."""
    t, _ = check_time(time_s)
    f = check_signal(force_n, "force_n", n=t.size)
    i = int(np.abs(f).argmax())
    return PeakResult(float(abs(f[i])), float(t[i]))


def femur_force_duration(time_s: np.ndarray, force_n: np.ndarray,
                         durations_s: Sequence[float] | None = None,
                         forces_n: Sequence[float] | None = None) -> PeakResult:
    """Ratio (dimensionless) of the axial force to the force-duration limit curve, maximised over force levels:
    for each level F, tau(F) = cumulative time with |force| >= F, limit(tau) interpolated in the curve
    (default ECE R94: 9.07 kN at 0 ms to 7.58 kN at >= 10 ms); value > 1 exceeds the criterion.
    time = first time the worst level is reached; window = (0, tau) of that level."""
    t, dt = check_time(time_s)
    f = np.abs(check_signal(force_n, "force_n", n=t.size))
    if durations_s is None and forces_n is None:
        tau, limit = _default_limit(f.size, dt)
    else:
        tau, limit = _limit(f.size, dt, durations_s, forces_n)
    levels = np.sort(f)[::-1]
    ratio = levels / limit
    k = int(ratio.argmax())
    idx = int((f >= levels[k]).argmax())
    return PeakResult(float(ratio[k]), float(t[idx]), (0.0, float(tau[k])))


def _limit(n: int, dt: float, durations_s: Sequence[float] | None,
           forces_n: Sequence[float] | None) -> tuple[np.ndarray, np.ndarray]:
    """(tau = 1..n samples * dt (s), the force limit (N) at each tau) of the curve (default data/limits.yaml)."""
    curve = limits()["femur_force_duration"]
    xs = np.asarray(durations_s if durations_s is not None else curve["durations_s"], dtype=float)
    ys = np.asarray(forces_n if forces_n is not None else curve["forces_n"], dtype=float)
    if xs.ndim != 1 or xs.size < 2 or xs.size != ys.size or np.any(np.diff(xs) <= 0) or np.any(ys <= 0):
        raise InvalidParameterError(
            "force-duration curve needs >= 2 increasing durations and as many forces > 0, "
            f"got durations {xs.tolist()} forces {ys.tolist()}")
    tau = np.arange(1, n + 1, dtype=float) * dt
    return tau, np.interp(tau, xs, ys)


@lru_cache(maxsize=16)
def _default_limit(n: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """_limit of the ECE R94 curve of data/limits.yaml, made once per record length and step (read-only)."""
    tau, limit = _limit(n, dt, None, None)
    tau.flags.writeable = False
    limit.flags.writeable = False
    return tau, limit
