"""HIC: closed forms for half-sine and haversine pulses, a brute-force oracle, the 3 ms clip, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from hbm_injury import InvalidParameterError, InvalidSignalError, clip_3ms, head, hic


def half_sine_hic(amplitude_g: float, duration_s: float, window_s: float) -> float:
    """Closed form: a = A sin(pi t/T). The best window of a symmetric unimodal pulse is centred; with
    u = pi h / T (half-width h), HIC(u) = (2T/pi) A^2.5 sin(u)^2.5 / u^1.5, maximal where tan u = 5u/3,
    or at the window limit u = pi W / (2T) if that is smaller."""
    u_star = brentq(lambda u: math.tan(u) - 5.0 * u / 3.0, 0.5, 1.5)
    u = min(u_star, math.pi * window_s / (2.0 * duration_s))
    return 2.0 * duration_s / math.pi * amplitude_g**2.5 * math.sin(u) ** 2.5 / u**1.5


def haversine_hic(amplitude_g: float, duration_s: float, window_s: float) -> float:
    """Closed form integral: a = A sin^2(pi t/T); over the centred window of half-width h the integral is
    A (h + T/(2 pi) sin(2 pi h/T)); maximise 2h (integral/2h)^2.5 over 0 < h <= min(W, T)/2."""
    def neg(h: float) -> float:
        integral = amplitude_g * (h + duration_s / (2 * math.pi) * math.sin(2 * math.pi * h / duration_s))
        return -(2 * h) * (integral / (2 * h)) ** 2.5
    res = minimize_scalar(neg, bounds=(1e-9, min(window_s, duration_s) / 2), method="bounded",
                          options={"xatol": 1e-12})
    return -float(res.fun)


def brute_force_hic(t: np.ndarray, a: np.ndarray, window_s: float) -> tuple[float, float, float]:
    best = (0.0, t[0], t[0])
    for i in range(t.size):
        for j in range(i + 1, t.size):
            length = t[j] - t[i]
            if length > window_s + 1e-12:
                break
            integral = np.trapezoid(a[i:j + 1], t[i:j + 1])
            if integral <= 0:
                continue
            v = length * (integral / length) ** 2.5
            if v > best[0]:
                best = (v, t[i], t[j])
    return best


def pulse(kind: str, amplitude: float, duration: float, fs: float,
          lead: float = 0.005) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(int(round((duration + 2 * lead) * fs)) + 1) / fs
    s = np.clip((t - lead) / duration, 0.0, 1.0)
    a = amplitude * (np.sin(np.pi * s) if kind == "half_sine" else np.sin(np.pi * s) ** 2)
    return t, a


@pytest.mark.parametrize(("amp", "dur", "window"), [(80.0, 0.010, 0.015), (60.0, 0.030, 0.015),
                                                    (50.0, 0.030, 0.036), (120.0, 0.004, 0.036)])
def test_half_sine_closed_form(amp: float, dur: float, window: float) -> None:
    t, a = pulse("half_sine", amp, dur, 10000.0)
    r = hic(t, a, window)
    # 10 kHz: window ends on the sample grid and trapezoid integration -> a few 1e-3 at most
    assert r.value == pytest.approx(half_sine_hic(amp, dur, window), rel=3e-3)
    centre = 0.005 + dur / 2
    assert (r.t1 + r.t2) / 2 == pytest.approx(centre, abs=1.5e-4)
    assert r.t2 - r.t1 <= window + 1e-12
    # finer sampling converges to the closed form
    t2, a2 = pulse("half_sine", amp, dur, 100000.0)
    assert hic(t2, a2, window).value == pytest.approx(half_sine_hic(amp, dur, window), rel=2e-5)


@pytest.mark.parametrize(("amp", "dur", "window"), [(80.0, 0.010, 0.015), (60.0, 0.040, 0.015),
                                                    (70.0, 0.020, 0.036)])
def test_haversine_closed_form(amp: float, dur: float, window: float) -> None:
    t, a = pulse("haversine", amp, dur, 10000.0)
    assert hic(t, a, window).value == pytest.approx(haversine_hic(amp, dur, window), rel=1e-3)
    t2, a2 = pulse("haversine", amp, dur, 100000.0)
    assert hic(t2, a2, window).value == pytest.approx(haversine_hic(amp, dur, window), rel=2e-5)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_matches_brute_force_on_random_signals(seed: int) -> None:
    rng = np.random.default_rng(seed)
    fs = 10000.0
    t = np.arange(220) / fs
    a = np.convolve(rng.normal(20.0, 40.0, t.size), np.ones(7) / 7, mode="same")  # also negative values
    for window in (0.003, 0.0075, 0.015):
        v, t1, t2 = brute_force_hic(t, a, window)
        r = hic(t, a, window)
        assert r.value == pytest.approx(v, rel=1e-12)
        assert (r.t1, r.t2) == pytest.approx((t1, t2), abs=1e-12)


@pytest.mark.parametrize(("amp", "dur", "window", "expected_len"), [(50.0, 0.030, 0.015, 0.015),
                                                                    (80.0, 0.006, 0.015, 0.006)])
def test_rectangular_pulse_closed_form(amp: float, dur: float, window: float, expected_len: float) -> None:
    """Constant A over a duration T: HIC = min(T, W) * A^2.5 (any window inside the plateau is optimal
    when T >= W; otherwise the whole plateau)."""
    fs = 10000.0
    t = np.arange(int(round(0.05 * fs)) + 1) / fs
    a = np.where((t >= 0.01 - 1e-12) & (t <= 0.01 + dur + 1e-12), amp, 0.0)
    r = hic(t, a, window)
    assert r.value == pytest.approx(expected_len * amp**2.5, rel=1e-9)
    assert r.t2 - r.t1 == pytest.approx(expected_len, abs=1e-12)


def test_hic36_at_least_hic15_and_scaling() -> None:
    t, a = pulse("half_sine", 60.0, 0.05, 10000.0)
    assert hic(t, a, 0.036).value > hic(t, a, 0.015).value
    # HIC scales with A^2.5
    assert hic(t, 2 * a, 0.015).value == pytest.approx(2**2.5 * hic(t, a, 0.015).value, rel=1e-12)
    assert hic(t, np.zeros_like(a), 0.015).value == 0.0


def test_clip_3ms_cumulative_and_continuous() -> None:
    fs = 10000.0
    t = np.arange(400) / fs
    a = np.full(t.size, 20.0)
    a[50:70] = 100.0     # 2 ms at 100 g
    a[200:220] = 100.0   # another 2 ms at 100 g: cumulative 4 ms
    a[300:340] = 50.0    # 4 ms continuous at 50 g
    assert clip_3ms(t, a).value == 100.0
    assert clip_3ms(t, a).time == pytest.approx(0.005)
    cont = clip_3ms(t, a, mode="continuous")
    assert cont.value == 50.0
    assert cont.window == pytest.approx((0.030, 0.030 + 29 / fs))


@pytest.mark.parametrize(
    ("args", "exc", "match"),
    [
        ((np.arange(10) / 1e4, np.ones(10), 0.0), InvalidParameterError, "max_window_s"),
        ((np.arange(10) / 1e4, np.ones(10), 1e-5), InvalidParameterError, "shorter than one sample"),
        ((np.arange(10) / 1e4, np.ones(9), 0.015), InvalidSignalError, "accel_g has 9 samples"),
        ((np.r_[0.0, 1e-4, 3e-4, 4e-4], np.ones(4), 0.015), InvalidSignalError, "uniformly"),
        ((np.r_[0.0, 1e-4, 1e-4, 2e-4], np.ones(4), 0.015), InvalidSignalError, "strictly increasing"),
        ((np.arange(4) / 1e4, np.r_[1.0, np.inf, 1.0, 1.0], 0.015), InvalidSignalError, "NaN or Inf"),
        ((np.arange(4) / 1e4, np.ones((2, 2)), 0.015), InvalidSignalError, "1-D"),
        ((np.arange(1) / 1e4, np.ones(1), 0.015), InvalidSignalError, "at least 2"),
    ],
)
def test_hic_errors(args: tuple, exc: type, match: str) -> None:
    with pytest.raises(exc, match=match):
        hic(*args)


def test_clip_errors() -> None:
    t = np.arange(10) / 1e4
    with pytest.raises(InvalidParameterError, match="mode"):
        clip_3ms(t, np.ones(10), mode="peak")
    with pytest.raises(InvalidParameterError, match="duration_s"):
        clip_3ms(t, np.ones(10), duration_s=-1.0)
    with pytest.raises(InvalidSignalError, match="needs between 1 and 10 samples"):
        clip_3ms(t, np.ones(10), duration_s=0.003)


def _window_peaks(x: np.ndarray, w: int) -> np.ndarray:
    """max(x[i : i + w + 1]) for every start i (the window cut at the end of x), from all windows at once."""
    padded = np.concatenate((x, np.full(w, -np.inf)))
    return np.lib.stride_tricks.sliding_window_view(padded, w + 1).max(axis=1)


@pytest.mark.parametrize("seed", range(8))
def test_candidate_starts_are_the_starts_whose_window_peak_passes_the_bound(seed: int) -> None:
    """_candidate_starts finds the first and last start i whose bound W * max(M_i, 0)^2.5, M_i the peak over
    [i, i + W], reaches the best full-window HIC: pulses, noise, negative stretches, short records."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(20, 3000))
    t = np.arange(n)
    a = rng.uniform(5, 150) * np.exp(-0.5 * ((t - rng.uniform(0, n)) / rng.uniform(3, 400)) ** 2)
    a += rng.normal(0.0, rng.uniform(0.0, 20.0), n)
    dt = 1e-4
    cum = head.cumulative_integral(a, dt)
    for w in sorted({1, 7, 150, 360, n - 1}):
        if w > n - 1:
            continue
        h_lb = w * dt * (max(float((cum[w:] - cum[: n - w]).max()), 0.0) / (w * dt)) ** 2.5
        if not h_lb > 0.0:
            assert head._candidate_starts(a, cum, dt, w) == (0, n - 1)
            continue
        keep = np.flatnonzero(w * dt * np.maximum(_window_peaks(a, w), 0.0) ** 2.5 >= h_lb * (1.0 - 1e-12))
        assert head._candidate_starts(a, cum, dt, w) == (keep[0], keep[-1])


@pytest.mark.parametrize("seed", [3, 4, 5, 6])
@pytest.mark.parametrize("window", [0.015, 0.036])
def test_pruned_search_equals_the_exhaustive_search(seed: int, window: float) -> None:
    """Long records with a crash-like pulse (most starts pruned) and noise: the same value and window as the
    exhaustive search over every start and lag (head._lag_search on the whole record)."""
    rng = np.random.default_rng(seed)
    fs = 10000.0
    t = np.arange(3000) / fs
    centre, width = rng.uniform(0.05, 0.25), rng.uniform(0.003, 0.04)
    a = rng.uniform(40, 150) * np.exp(-0.5 * ((t - centre) / width) ** 2) + np.abs(rng.normal(0.0, 2.0, t.size))
    w = int(round(window * fs))
    lo, hi = head._candidate_starts(a, head.cumulative_integral(a, 1 / fs), 1 / fs, w)
    assert hi - lo < t.size // 2  # the bound does prune here
    value, start, lag = head._lag_search(head.cumulative_integral(a, 1 / fs), 1 / fs, w)
    r = hic(t, a, window)
    assert r.value == value
    assert (r.t1, r.t2) == (t[start], t[start + lag])


@pytest.mark.parametrize("seed", [7, 8, 9, 10])
def test_hic_windows_equal_the_exhaustive_search_of_each_window(seed: int) -> None:
    """head.hic_windows (one search for several windows, what evaluate uses for HIC15 and HIC36) gives for each
    window the value and window of the exhaustive search over every start and lag of the whole record."""
    rng = np.random.default_rng(seed)
    fs = 10000.0
    t = np.arange(int(rng.integers(400, 3000))) / fs
    centre, width = rng.uniform(0.01, t[-1]), rng.uniform(0.002, 0.03)
    a = rng.uniform(40, 150) * np.exp(-0.5 * ((t - centre) / width) ** 2) + rng.normal(0.0, 3.0, t.size)
    windows = (0.015, 0.036, 0.004)
    dt = head.check_time(t)[1]  # the step hic uses (mean of the steps)
    cum = head.cumulative_integral(a, dt)
    for window, r in zip(windows, head.hic_windows(t, a, windows), strict=True):
        value, start, lag = head._lag_search(cum, dt, int(round(window * fs)))
        assert r.value == value
        assert (r.t1, r.t2) == ((t[start], t[start + lag]) if lag else (t[0], t[0]))
        assert hic(t, a, window) == r
    assert head.hic_windows(t, a, ()) == []
    with pytest.raises(InvalidParameterError, match="shorter than one sample step"):
        head.hic_windows(t, a, (0.015, 0.00001))
