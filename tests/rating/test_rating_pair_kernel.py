"""hbm_rating.pair_kernel.rate_pair (ISO/TS 18571, CORA and the MADYMO rating of one pair in one compiled call)
against the three methods one by one (iso18571_validated, cora_validated, madymo_validated): the same results,
bit for bit, and None where a method takes another path or raises."""

from __future__ import annotations

import importlib
from pathlib import Path

import numpy as np
import pytest

from hbm_rating.errors import SignalError
from hbm_rating.jit import numba_enabled


def _methods_one_by_one(dt: float, x: np.ndarray, r: np.ndarray, c: np.ndarray) -> tuple[object, object, object]:
    from hbm_rating.cora import cora_parameters, cora_validated
    from hbm_rating.iso18571 import iso18571_parameters, iso18571_validated
    from hbm_rating.madymo_rating import madymo_validated

    return (iso18571_validated(dt, r, c, iso18571_parameters()), cora_validated(r, c, cora_parameters()),
            madymo_validated(x, r, c))


def _fused(dt: float, x: np.ndarray, r: np.ndarray, c: np.ndarray) -> tuple[object, object, object] | None:
    from hbm_rating.cora import cora_parameters
    from hbm_rating.iso18571 import iso18571_parameters

    pair = importlib.import_module("hbm_rating.pair_kernel").rate_pair(dt, x, r, c, iso18571_parameters(),
                                                                       cora_parameters())
    return None if pair is None else (pair.iso18571(), pair.cora(), pair.madymo())


def _pairs() -> list[tuple[float, np.ndarray, np.ndarray, np.ndarray]]:
    """(dt, x, reference, comparison): the Lebarbe 6.7 m/s mean loop against its max and min curves at 1000 arc
    lengths (x and y components), one shifted by 60 samples; random walks and noisy sines of 10..1500 samples."""
    from hbm_rating import load_reference
    from hbm_rating.cross_plot import resample_cross_plot

    ref = load_reference("lebarbe2012_thorax_frontal_6_7")
    out = []
    for other in (ref.upper, ref.lower):
        s, rxs, rys, cxs, cys = resample_cross_plot(*ref.mean, *other, n=1000)
        dt = float(s[1] - s[0])
        out += [(dt, s, rxs, cxs), (dt, s, rys, cys), (dt, s, rys, np.concatenate((cys[60:], cys[-1:].repeat(60))))]
    rng = np.random.default_rng(17)
    for n in (10, 11, 37, 200, 801, 1500):
        t = np.arange(n) * 1e-4
        out.append((1e-4, t, np.cumsum(rng.normal(size=n)), np.cumsum(rng.normal(size=n))))
        sine = np.sin(np.linspace(0.0, 3.0, n))
        out.append((1e-4, t, sine, 0.8 * np.roll(sine, n // 9) + 0.05 * rng.normal(size=n)))
        out.append((1e-4, t, -sine, -1.2 * sine))  # a negative peak: the comparison's minimum
    return out


def test_rate_pair_equals_the_methods_one_by_one(shared_dir: Path) -> None:
    """Every field of the three results equal (==, so also bit for bit for the floats) on the pairs above."""
    if not numba_enabled():
        r = np.sin(np.linspace(0.0, 3.0, 50))
        assert _fused(0.1, np.arange(50) * 0.1, r, 0.9 * r) is None
        pytest.skip("the compiled kernels are not in use (numba absent or HBM_RATING_NO_NUMBA set)")
    for k, (dt, x, r, c) in enumerate(_pairs()):
        got = _fused(dt, x, r, c)
        assert got is not None, k
        assert got == _methods_one_by_one(dt, x, r, c), k  # frozen dataclasses: compared field by field


def test_rate_pair_declines_where_a_method_raises() -> None:
    """An all-zero reference (corridor widths vanish) and a constant pair (no finite correlation): None, and the
    methods one by one raise."""
    if not numba_enabled():
        pytest.skip("the compiled kernels are not in use (numba absent or HBM_RATING_NO_NUMBA set)")
    n = 40
    x = np.arange(n) * 0.01
    for r, c in ((np.zeros(n), np.linspace(0.0, 1.0, n)), (np.full(n, 2.0), np.full(n, 3.0))):
        assert _fused(0.01, x, r, c) is None
        with pytest.raises(SignalError):
            _methods_one_by_one(0.01, x, r, c)


def test_rate_pair_declines_other_parameters() -> None:
    """Corridor parameters that differ between ISO and CORA, or an exponent the corridor kernel does not take:
    None (the methods then compute their corridor scores themselves)."""
    from hbm_rating.cora import cora_parameters
    from hbm_rating.iso18571 import iso18571_parameters

    rate_pair = importlib.import_module("hbm_rating.pair_kernel").rate_pair
    r = np.sin(np.linspace(0.0, 3.0, 50))
    x = np.arange(50) * 0.1
    assert rate_pair(0.1, x, r, 0.9 * r, iso18571_parameters({"inner_corridor_width": 0.1}), cora_parameters()) is None
    assert rate_pair(0.1, x, r, 0.9 * r, iso18571_parameters({"corridor_exponent": 3.0}),
                     cora_parameters({"corridor_exponent": 3.0})) is None
