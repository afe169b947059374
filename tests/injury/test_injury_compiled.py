"""The compiled (numba) kernels of hbm_injury against their numpy/scipy forms, on channels of real simulated runs:
the batched CFC filter bit for bit against cfc_filter, the HIC per-lag maxima against the numpy blocks, and
evaluate() / hic() with numba against themselves without it (HBM_INJURY_NO_NUMBA), compared by repr (every float
exactly, NaN too)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import TypeVar

import numpy as np
import pytest
from scipy.signal import lfilter_zi

from hbm_injury import (
    CRITERIA,
    InvalidParameterError,
    InvalidSignalError,
    cfc_filter,
    evaluate,
    head,
    hic,
    jit,
    neck,
    nij,
    vc_series,
)
from hbm_injury.cfc_filter import _rows_kernel, cfc_coefficients, cfc_filter_rows
from hbm_injury.registry import HEAD_AC
from hbm_injury.signals import cumulative_integral, resultant, resultant_g, to_g, uniform_time

T = TypeVar("T")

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


def _compiled_and_plain(monkeypatch: pytest.MonkeyPatch, fn: Callable[[], T]) -> tuple[T, T]:
    """``fn()`` with the compiled kernels, then with HBM_INJURY_NO_NUMBA set (the numpy/scipy forms); the
    compiled choice is restored afterwards."""
    jit.forget()
    fast = fn()
    monkeypatch.setenv(jit.NO_NUMBA_ENV, "1")
    jit.forget()
    try:
        plain = fn()
    finally:
        monkeypatch.delenv(jit.NO_NUMBA_ENV)
        jit.forget()
    return fast, plain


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
    got = cfc_filter_rows(x, 10000.0, [180, 600, 180], rows=[0, 0, 0])  # the NaN row is not picked
    np.testing.assert_array_equal(got, np.stack([cfc_filter(x[0], 10000.0, c) for c in (180, 600, 180)]))
    x[1, 7] = np.inf
    with pytest.raises(InvalidSignalError, match="NaN or Inf"):
        cfc_filter_rows(x, 10000.0, [180, 60], rows=[0, 1])
    with pytest.raises(InvalidSignalError, match="must index"):
        cfc_filter_rows(x, 10000.0, [180], rows=[2])
    huge = np.full((1, 50), 1.7e308)  # finite, but the mirror padding overflows: the same Inf/NaN as cfc_filter
    huge[0, 1::2] = -1.7e308
    with np.errstate(over="ignore", invalid="ignore"):
        np.testing.assert_array_equal(cfc_filter_rows(huge, 10000.0, [180]), cfc_filter(huge, 10000.0, 180))
    with pytest.raises(InvalidSignalError, match="one picked row per class"):
        cfc_filter_rows(x, 10000.0, [180])
    with pytest.raises(InvalidParameterError, match="needs a sample rate above"):
        cfc_filter_rows(np.zeros((1, 50)), 1000.0, [1000])


def test_filter_rows_kernel_finite_flag() -> None:
    """The kernel's flag (from the backward pass's last output) is False exactly when a picked row holds a NaN/Inf
    sample, wherever it is (first, last, inside, either end's mirror source) or an output overflows; when True its rows
    are cfc_filter's bit for bit."""
    pytest.importorskip("numba")
    jit.forget()
    kernel = jit.compiled(_rows_kernel)
    assert kernel is not None
    rng = np.random.default_rng(11)
    fs, classes = 10000.0, (1000, 60, 180, 600)
    coef = np.empty((7, len(classes)))
    for r, cfc in enumerate(classes):
        b, a = cfc_coefficients(fs, cfc)
        zi = lfilter_zi(b, a)
        coef[:, r] = (b[0], b[1], b[2], a[1], a[2], zi[0], zi[1])
    x = rng.normal(size=(5, 400)).cumsum(axis=1)
    pick = np.array([4, 0, 2, 0], dtype=np.intp)
    npad = 100
    out, finite = kernel(x, pick, coef, npad)
    assert finite
    for r, cfc in enumerate(classes):
        np.testing.assert_array_equal(out[r], cfc_filter(x[pick[r]], fs, cfc))
    for bad in (np.nan, np.inf, -np.inf):
        for k in (0, 1, npad, npad + 1, 200, 400 - npad - 2, 398, 399):
            y = x.copy()
            y[2, k] = bad
            assert not kernel(y, pick, coef, npad)[1], (bad, k)
            assert kernel(y, np.array([4, 0, 1, 0], dtype=np.intp), coef, npad)[1]  # the bad row not picked
    huge = np.full((1, 400), 1.7e308)
    huge[0, 1::2] = -1.7e308  # finite samples whose padding and outputs overflow
    with np.errstate(over="ignore", invalid="ignore"):
        assert not kernel(huge, np.zeros(1, dtype=np.intp), coef[:, :1].copy(), npad)[1]


def test_evaluate_with_and_without_numba(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                         monkeypatch: pytest.MonkeyPatch) -> None:
    subject, channels, fs = runs[0]
    broken = dict(channels, **{"11CHST0000HBDSX0": channels["11CHST0000HBDSX0"].copy()})
    broken["11CHST0000HBDSX0"][40] = np.nan  # chest_deflection, Cmax and VC invalid, the others as before
    runs = [*runs, (subject, broken, fs)]
    fast, plain = _compiled_and_plain(monkeypatch,
                                      lambda: [repr(list(evaluate(ch, fs, subject))) for subject, ch, fs in runs])
    assert fast == plain
    ok = [r.count("status='ok'") for r in fast]
    assert ok[0] >= 25 and ok[1] >= 25 and ok[2] >= 4 and fast[3].count("status='invalid'") == 3


def _lag_cases(runs: list[tuple[str, dict[str, np.ndarray], float]]) -> list[tuple[np.ndarray, int]]:
    """Cumulative integrals (g*s) of real resultant head accelerations (CFC 1000) with the HIC15/HIC36 lags,
    and of pulses with many tied differences (flat tops, zeros, a negative stretch)."""
    out = []
    for _, ch, fs in runs:
        a = to_g(resultant([cfc_filter(ch[c], fs, 1000) for c in HEAD_AC]))
        for window_s in (0.015, 0.036):
            out.append((cumulative_integral(a, 1.0 / fs), int(window_s * fs)))
    flat = np.zeros(400)
    flat[50:150] = 40.0
    flat[250:350] = 40.0  # two equal plateaus: every lag up to 100 has ties between them
    flat[360:380] = -5.0
    out += [(cumulative_integral(flat, 1e-4), 150), (cumulative_integral(flat, 1e-4), 399), (np.zeros(10), 9)]
    return out


def test_hic_lag_maxima_compiled_equal_numpy(runs: list[tuple[str, dict[str, np.ndarray], float]]) -> None:
    pytest.importorskip("numba")
    jit.forget()
    kernel = jit.compiled(head._lag_maxima_kernel)
    assert kernel is not None
    for cum, w in _lag_cases(runs):
        np.testing.assert_array_equal(kernel(cum, w), head._lag_maxima(cum, w))
        # the kernel's source run as plain Python on a shorter piece
        short, w_short = cum[:200], min(w, 60, cum.size - 1)
        np.testing.assert_array_equal(head._lag_maxima_kernel(short, w_short), head._lag_maxima(short, w_short))
        # and both against the definition, lag by lag
        for lag in (1, 2, w // 2, w):
            assert head._lag_maxima(cum, w)[lag - 1] == (cum[lag:] - cum[:-lag]).max()


def test_hic_candidate_starts_compiled_equal_numpy(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """_candidate_starts with its compiled scans (window-integral maximum, first/last sample at the level) gives the
    numpy form's starts on real head resultants and on pulses, for the HIC15 and HIC36 windows; the maximum kernel
    is NaN where numpy's max is."""
    pytest.importorskip("numba")
    cases = []
    for _, channels, fs in runs:
        if all(c in channels for c in HEAD_AC):
            a = to_g(resultant([cfc_filter(channels[c], fs, 1000) for c in HEAD_AC]))
            cases.append((a, 1.0 / fs))
    t = np.arange(1500) * 1e-4
    for width in (0.002, 0.01, 0.05):
        cases.append((80.0 * np.exp(-0.5 * ((t - 0.06) / width) ** 2) - 5.0, 1e-4))
    cases.append((np.full(400, -3.0), 1e-4))  # no positive window: every start

    def starts() -> list[tuple[int, int]]:
        return [head._candidate_starts(a, cumulative_integral(a, dt), dt, w)
                for a, dt in cases for w in (150, 360, a.size - 1)]

    fast, plain = _compiled_and_plain(monkeypatch, starts)
    assert fast == plain and len(fast) == 3 * len(cases)
    jit.forget()
    top = jit.compiled(head._window_integral_max)
    assert top is not None
    cum = cumulative_integral(cases[0][0], cases[0][1])
    assert top(cum, 150) == (cum[150:] - cum[:-150]).max()
    assert np.isnan(top(np.array([0.0, np.inf, np.inf, 1.0]), 1))  # inf - inf: NaN, as numpy's max gives


def test_hic_with_and_without_numba(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                    monkeypatch: pytest.MonkeyPatch) -> None:
    cases = _lag_cases(runs)
    t = [np.arange(cum.size) * 1e-4 for cum, _ in cases]
    accel = [np.diff(cum, prepend=0.0) for cum, _ in cases]  # any signal will do: compare the two forms
    fast, plain = _compiled_and_plain(monkeypatch, lambda: [hic(ti, a, 0.036) for ti, a in zip(t, accel, strict=True)])
    assert fast == plain


def test_nij_kernel_equals_numpy(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """Nij's compiled sample loop against its numpy form: real upper-neck loads (CFC 600), random loads with zeros
    (Fz = 0 is tension, My = 0 flexion), loads in one quadrant only; and nij() with and without numba when a
    value overflows (the kernel hands such records to the numpy form)."""
    pytest.importorskip("numba")
    jit.forget()
    kernel = jit.compiled(neck._nij_kernel)
    assert kernel is not None
    ints = (6806.0, 6160.0, 310.0, 135.0)
    rng = np.random.default_rng(17)
    loads = [(cfc_filter(ch["11NECKUP00HBFOZ0"], fs, 600), cfc_filter(ch["11NECKUP00HBMOY0"], fs, 600))
             for _, ch, fs in runs if "11NECKUP00HBFOZ0" in ch]
    fz, my = rng.normal(0.0, 3000.0, 900), rng.normal(0.0, 100.0, 900)
    fz[::40], my[::55] = 0.0, 0.0
    loads += [(fz, my), (np.abs(fz), np.abs(my)), (-np.abs(fz) - 1.0, my), (np.zeros(5), np.zeros(5))]
    for f, m in loads:
        # compiled on the whole record, the kernel's source as plain Python on its first 300 samples
        for got, ref in ((kernel(f, m, *ints), neck._nij_numpy(f, m, *ints)),
                         (neck._nij_kernel(f[:300], m[:300], *ints), neck._nij_numpy(f[:300], m[:300], *ints))):
            assert got[:2] == ref[:2]
            assert list(got[2]) == list(ref[2]) and list(got[3]) == list(ref[3])
    t = np.arange(fz.size) / 10000.0
    tiny = {"tension": 1e-300, "compression": 6160.0, "flexion": 310.0, "extension": 1e-300}
    assert kernel(fz * 1e10, my, 1e-300, 6160.0, 310.0, 1e-300)[0] == -1  # Inf values: left to numpy
    with np.errstate(over="ignore", invalid="ignore"):
        fast, plain = _compiled_and_plain(monkeypatch, lambda: repr(nij(t, fz * 1e10, my, tiny)))
    assert fast == plain


def test_cumulative_integral_compiled_equals_numpy(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    """The compiled cumulative trapezoid equals the numpy cumsum form bit for bit (signs of zero too): real
    channels, random records of 1..300 samples with leading -0.0, strided views."""
    pytest.importorskip("numba")
    rng = np.random.default_rng(23)
    records = [ch[c] for _, ch, _ in runs for c in list(ch)[:4]]
    for _ in range(200):
        x = rng.normal(size=int(rng.integers(1, 300))) * 10.0 ** rng.uniform(-6, 6)
        x[:2] = -0.0
        records += [x, x[::3]]
    fast, plain = _compiled_and_plain(monkeypatch, lambda: [cumulative_integral(x, 1e-4) for x in records])
    for got, ref in zip(fast, plain, strict=True):
        np.testing.assert_array_equal(got, ref)
        np.testing.assert_array_equal(np.signbit(got), np.signbit(ref))


def test_vc_series_compiled_equals_numpy(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                         monkeypatch: pytest.MonkeyPatch) -> None:
    """vc_series (compiled 5-point derivative and VC) equals its numpy form bit for bit: the real chest and abdomen
    deflections (CFC 180) and short random records (5, 6, 7 samples: the end formulas meet)."""
    pytest.importorskip("numba")
    rng = np.random.default_rng(29)
    records = [(cfc_filter(ch[c], fs, 180), fs) for _, ch, fs in runs
               for c in ("11CHST0000HBDSX0", "11CHST0000HBDSY0", "11ABDO0000HBDSX0") if c in ch]
    records += [(np.cumsum(rng.normal(0.0, 1e-3, n)), 10000.0) for n in (5, 6, 7, 40)]
    assert len(records) >= 10

    fast, plain = _compiled_and_plain(
        monkeypatch, lambda: [vc_series(np.arange(d.size) / fs, d, 0.229, 1.3) for d, fs in records])
    for got, ref in zip(fast, plain, strict=True):
        np.testing.assert_array_equal(got, ref)


def test_resultant_g_compiled_equals_numpy(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    """resultant_g with its compiled loop equals to_g(resultant(...)) bit for bit: real filtered head, spine and
    pelvis accelerations, random components over many magnitudes, zeros and signed zeros; other inputs (two
    components, lists, a strided view) go through the numpy form."""
    pytest.importorskip("numba")
    triples = []
    for _, ch, fs in runs:
        for prefix in ("11HEAD0000HBAC", "11THSP0400HBAC", "11PELV0000HBAC"):
            codes = [f"{prefix}{axis}0" for axis in "XYZ"]
            if all(c in ch for c in codes):
                triples.append([cfc_filter(ch[c], fs, 1000) for c in codes])
    rng = np.random.default_rng(31)
    for _ in range(100):
        n = int(rng.integers(1, 400))
        triples.append([rng.normal(size=n) * 10.0 ** rng.uniform(-150, 150) for _ in range(3)])
    triples.append([np.zeros(7), -np.zeros(7), np.array([0.0, -0.0, 1.0, -1.0, 3.0, 4.0, 1e-300])])
    jit.forget()
    for comps in triples:
        np.testing.assert_array_equal(resultant_g(comps), to_g(resultant(comps)))
        assert resultant_g(comps).dtype == np.float64
    x = triples[0][0]
    np.testing.assert_array_equal(resultant_g([x, x]), to_g(resultant([x, x])))
    np.testing.assert_array_equal(resultant_g([x[::2], x[::2], x[::2]]), to_g(resultant([x[::2]] * 3)))
    np.testing.assert_array_equal(resultant_g([list(x[:9])] * 3), to_g(resultant([x[:9]] * 3)))
    fast, plain = _compiled_and_plain(monkeypatch, lambda: [resultant_g(c).tolist() for c in triples])
    assert fast == plain
    with pytest.raises(InvalidSignalError):
        resultant_g([x, x, x[:-1]])


def test_clip_and_bric_kernels_equal_numpy(runs: list[tuple[str, dict[str, np.ndarray], float]],
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    """bric with its compiled search gives the numpy form's results (repr: every float exactly) and clip_3ms
    (cumulative, numpy's selection) the k-th largest sample of a full sort and the first sample at it: real head
    resultants and angular velocities, rounded random records full of ties and signed zeros; a NaN component still
    raises, as before."""
    pytest.importorskip("numba")
    rng = np.random.default_rng(37)
    records = []
    for _, ch, fs in runs:
        if all(c in ch for c in HEAD_AC):
            records.append((to_g(resultant([cfc_filter(ch[c], fs, 1000) for c in HEAD_AC])), 1.0 / fs))
        if "11HEAD0000HBAVX0" in ch:
            records += [(cfc_filter(ch[f"11HEAD0000HBAV{a}0"], fs, 60), 1.0 / fs) for a in "XYZ"]
    for _ in range(60):
        x = np.round(rng.normal(size=int(rng.integers(40, 600))) * 5.0, int(rng.integers(0, 2)))
        x[::11] = -0.0
        records.append((x, 1e-4))

    def results() -> list[str]:
        out = []
        for x, dt in records:
            t = uniform_time(np.arange(x.size) * dt)
            out.append(repr(head.bric(t, x, -x[::-1].copy(), np.roll(x, 3))))
        return out

    for x, dt in records:
        t = uniform_time(np.arange(x.size) * dt)
        for k in (int(round(0.003 / dt)), x.size):  # 3 ms; every sample: the minimum
            level = np.sort(x)[x.size - k]
            got = head.clip_3ms(t, x, duration_s=k * dt)
            assert got.value == level and got.time == t[np.flatnonzero(x >= level)[0]]

    fast, plain = _compiled_and_plain(monkeypatch, results)
    assert fast == plain
    jit.forget()
    x = records[0][0].copy()
    x[5] = np.nan
    with pytest.raises(InvalidSignalError, match="omega_y"):
        head.bric(uniform_time(np.arange(x.size) * 1e-4), records[0][0][: x.size], x, x)
