"""Pelvis criteria: peak force (N), peak resultant acceleration (g), compression (fraction)."""

from __future__ import annotations

import numpy as np

from .results import PeakResult
from .signals import check_signal, check_time
from .thorax import compression

__all__ = ["pelvis_peak_force", "pelvis_peak_acceleration", "pelvis_compression"]


def pelvis_peak_force(time_s: np.ndarray, force_n: np.ndarray) -> PeakResult:
    """Largest |force| (N) and its time (s)."""
    t, _ = check_time(time_s)
    f = check_signal(force_n, "force_n", n=t.size)
    i = int(np.abs(f).argmax())
    return PeakResult(float(abs(f[i])), float(t[i]))


def pelvis_peak_acceleration(time_s: np.ndarray, accel_g: np.ndarray) -> PeakResult:
    """Largest resultant acceleration (g) and its time (s)."""
    t, _ = check_time(time_s)
    a = check_signal(accel_g, "accel_g", n=t.size)
    i = int(a.argmax())
    return PeakResult(float(a[i]), float(t[i]))


def pelvis_compression(time_s: np.ndarray, deflection_m: np.ndarray, breadth_m: float) -> PeakResult:
    """Maximum pelvis compression D/breadth (fraction) (Viano 1989: 27 % for 25 % risk of pelvic fracture)."""
    return compression(time_s, deflection_m, breadth_m)
