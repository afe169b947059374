"""The compiled (numba) kernels of hbm_injury against their numpy/scipy forms, on channels of real simulated runs:
the batched CFC filter bit for bit against cfc_filter, and evaluate() with numba against evaluate() without it
(HBM_INJURY_NO_NUMBA), compared by repr (every float exactly, NaN too)."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

from hbm_injury import CRITERIA, InvalidParameterError, InvalidSignalError, cfc_filter, evaluate, jit
from hbm_injury.cfc_filter import _rows_kernel, cfc_filter_rows

# Load cases of hbm_sim (frontal thorax impact, side impact with rib channels, frontal sled with head/neck loads),
# shortened where the full case is long: real channels, not synthetic pulses.
RUNS = [("thorax_frontal_lebarbe2012_6_7", "50M", {"duration_s": 0.15}),
        ("thorax_lateral_iso_4_3", "50M", {}),
        ("sled_frontal_nbdl_15g", "50M", {"duration_s": 0.15})]


@pytest.fixture(scope="module")
def runs() -> list[tuple[str, dict[str, np.ndarray], float]]:
    hbm_sim = pytest.importorskip("hbm_sim")
    out = []
    for case, subject, overrides in RUNS:
        r = hbm_sim.run_test(case, subject, overrides)
        out.append((subject, {k: np.asarray(v, dtype=float) for k, v in r.channels.items()}, float(r.sample_rate_hz)))
    return out


@pytest.fixture
def no_numba(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """The numpy/scipy forms for the duration of one test."""
    monkeypatch.setenv(jit.NO_NUMBA_ENV, "1")
    jit.forget()
    yield
    monkeypatch.delenv(jit.NO_NUMBA_ENV)
    jit.forget()


def _criteria_pairs(channels: dict[str, np.ndarray]) -> list[tuple[str, int]]:
    return list(dict.fromkeys((c, cfc) for spec in CRITERIA for c, cfc in spec.cfc.items() if c in channels))


def test_numba_is_used_in_the_rig_venv() -> None:
    pytest.importorskip("numba")
    jit.forget()
    assert jit.numba_enabled() and jit.compiled(_rows_kernel) is not None


def _filter_rows_equal_cfc_filter(runs: list[tuple[str, dict[str, np.ndarray], float]]) -> None:
    for _, channels, fs in runs:
        pairs = _criteria_pairs(channels)
        assert len(pairs) >= 6  # the sled run has the head and neck channels only
        table = np.stack([channels[c] for c, _ in pairs])
        got = cfc_filter_rows(table, fs, [cfc for _, cfc in pairs])
        assert got.shape == table.shape
        for (code, cfc), row in zip(pairs, got, strict=True):
            np.testing.assert_array_equal(row, cfc_filter(channels[code], fs, cfc), err_msg=f"{code} CFC {cfc}")


def test_filter_rows_equal_cfc_filter_bit_for_bit(runs: list[tuple[str, dict[str, np.ndarray], float]]) -> None:
    _filter_rows_equal_cfc_filter(runs)


def test_filter_rows_without_numba(runs: list[tuple[str, dict[str, np.ndarray], float]], no_numba: None) -> None:
    assert jit.compiled(_rows_kernel) is None
    _filter_rows_equal_cfc_filter(runs)


def test_filter_rows_short_records_and_errors() -> None:
    rng = np.random.default_rng(5)
    for n in (3, 4, 20, 150):  # the pad is clipped to n - 1 samples below 10 ms
        x = rng.normal(size=(3, n)).cumsum(axis=1)
        got = cfc_filter_rows(x, 10000.0, [60, 1000, 60])
        for r, cfc in enumerate((60, 1000, 60)):
            np.testing.assert_array_equal(got[r], cfc_filter(x[r], 10000.0, cfc))
    x = rng.normal(size=(2, 50))
    x[1, 7] = np.nan
    with pytest.raises(InvalidSignalError, match="NaN or Inf"):
        cfc_filter_rows(x, 10000.0, [180, 180])
    with pytest.raises(InvalidSignalError, match="one row per class"):
        cfc_filter_rows(x, 10000.0, [180])
    with pytest.raises(InvalidParameterError, match="needs a sample rate above"):
        cfc_filter_rows(np.zeros((1, 50)), 1000.0, [1000])


def test_evaluate_with_and_without_numba(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                         monkeypatch: pytest.MonkeyPatch) -> None:
    subject, channels, fs = runs[0]
    broken = dict(channels, **{"11CHST0000HBDSX0": channels["11CHST0000HBDSX0"].copy()})
    broken["11CHST0000HBDSX0"][40] = np.nan  # chest_deflection, Cmax and VC invalid, the others as before
    runs = [*runs, (subject, broken, fs)]
    jit.forget()
    fast = [repr(list(evaluate(ch, fs, subject))) for subject, ch, fs in runs]
    monkeypatch.setenv(jit.NO_NUMBA_ENV, "1")
    jit.forget()
    try:
        plain = [repr(list(evaluate(ch, fs, subject))) for subject, ch, fs in runs]
    finally:
        monkeypatch.delenv(jit.NO_NUMBA_ENV)
        jit.forget()
    assert fast == plain
    ok = [r.count("status='ok'") for r in fast]
    assert ok[0] >= 25 and ok[1] >= 25 and ok[2] >= 4 and fast[3].count("status='invalid'") == 3
