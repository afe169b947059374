"""Lateral (side impact) tolerance values of Viano 1989 for chest, abdomen and pelvis.

Viano 1989 (Stapp 33, SAE 892432), 25 % probability of injury: chest VC 1.47 m/s and compression 38 %,
abdomen VC 1.98 m/s and compression 44 %, pelvis compression 27 %. The numbers live in data/limits.yaml;
the criteria themselves are the thorax/abdomen/pelvis functions applied to lateral (Y) deflections.
`struck_side` tells the struck side of a lateral impact from the spine's lateral acceleration.
"""

from __future__ import annotations

import numpy as np

from .data import limits
from .signals import check_signal

__all__ = ["viano1989_tolerances", "struck_side"]


def viano1989_tolerances() -> dict[str, float]:
    """{'chest_vc_m_s', 'chest_compression', 'abdomen_vc_m_s', 'abdomen_compression', 'pelvis_compression'}."""
    table = limits()["viano1989_lateral"]
    return {k: float(v) for k, v in table.items() if k != "source"}


def struck_side(spine_accel_y: np.ndarray) -> str:
    """'LE' or 'RI': the struck side of a lateral impact from the spine's lateral acceleration (SAE J211 y to the
    right, any unit). A blow on the left pushes the spine to the right, so the largest-magnitude sample is
    positive for a left-side impact ('LE') and negative for a right-side one ('RI')."""
    a = check_signal(spine_accel_y, "spine_accel_y", min_len=1)
    return "LE" if a[int(np.abs(a).argmax())] >= 0.0 else "RI"
