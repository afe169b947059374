"""SAE J211-1 channel frequency class (CFC) filter: 4-pole phaseless Butterworth, any sample rate.

The 2-pole Butterworth difference equation of SAE J211-1 Appendix C,
    Y(t) = a0 X(t) + a1 X(t-1) + a2 X(t-2) + b1 Y(t-1) + b2 Y(t-2),
is run forward and then backward (phaseless, 4 poles in total). Coefficients and the design constant
(SAE 2.0775, ISO 6487 25/12) come from data/cfc.yaml. Ends: the record is extended at both ends by an
inverted mirror image (see data/cfc.yaml 'end_treatment'), filtered, and cut back to its length.

:func:`cfc_filter_rows` filters the rows of a table, each with its own class. With numba (jit.py) one compiled
kernel runs every row at once (the rows side by side, so one time step of all rows is a vector operation);
it evaluates the difference equation exactly as scipy's lfilter does (transposed direct form II, the same
products and sums in the same order, no fused multiply-add), so its rows equal :func:`cfc_filter`'s bit for bit.
Without numba the rows are filtered with one :func:`cfc_filter` call per class.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache

import numpy as np
from scipy.signal import lfilter, lfilter_zi

from .data import cfc_data
from .errors import InvalidParameterError, InvalidSignalError
from .jit import compiled

__all__ = ["cfc_coefficients", "cfc_filter", "cfc_filter_rows", "design_constant"]


def design_constant(standard: str = "sae") -> float:
    """K in wd = 2*pi*CFC*K: 'sae' (J211-1, 2.0775) or 'iso' (ISO 6487, 25/12)."""
    table = cfc_data()["design_constant"]
    if standard not in table:
        raise InvalidParameterError(f"standard must be one of {sorted(table)}, got {standard!r}")
    return float(table[standard]["value"])


def cfc_coefficients(sample_rate_hz: float, cfc: float, standard: str = "sae") -> tuple[np.ndarray, np.ndarray]:
    """(b, a) of one 2-pole pass in scipy form: b = [a0, a1, a2], a = [1, -b1, -b2] (J211 names)."""
    if not (isinstance(sample_rate_hz, (int, float)) and math.isfinite(sample_rate_hz) and sample_rate_hz > 0):
        raise InvalidParameterError(f"sample_rate_hz must be a finite number > 0, got {sample_rate_hz!r}")
    if not (isinstance(cfc, (int, float)) and math.isfinite(cfc) and cfc > 0):
        raise InvalidParameterError(f"cfc must be a finite number > 0, got {cfc!r}")
    k = design_constant(standard)
    t = 1.0 / float(sample_rate_hz)
    wd = 2.0 * math.pi * float(cfc) * k
    if wd * t / 2.0 >= math.pi / 2.0:
        raise InvalidParameterError(
            f"cfc {cfc} needs a sample rate above {2.0 * k * cfc:.1f} Hz (design frequency {k * cfc:.1f} Hz "
            f"must stay below Nyquist), got sample_rate_hz={sample_rate_hz}")
    wa = math.sin(wd * t / 2.0) / math.cos(wd * t / 2.0)
    den = 1.0 + math.sqrt(2.0) * wa + wa * wa
    a0 = wa * wa / den
    a1 = 2.0 * a0
    a2 = a0
    b1 = -2.0 * (wa * wa - 1.0) / den
    b2 = (-1.0 + math.sqrt(2.0) * wa - wa * wa) / den
    return np.array([a0, a1, a2]), np.array([1.0, -b1, -b2])


@lru_cache(maxsize=64)
def _design(sample_rate_hz: float, cfc: float, standard: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(b, a, lfilter_zi(b, a), pad duration in s) of one class at one rate, computed once."""
    b, a = cfc_coefficients(sample_rate_hz, cfc, standard)
    pad_s = float(cfc_data()["end_treatment"]["pad_duration_s"])
    return b, a, lfilter_zi(b, a), pad_s


def _pad_length(n: int, sample_rate_hz: float, pad_s: float) -> int:
    return int(min(n - 1, max(2, round(pad_s * sample_rate_hz))))


def cfc_filter(signal: np.ndarray, sample_rate_hz: float, cfc: float, *, standard: str = "sae",
               axis: int = -1) -> np.ndarray:
    """Filter `signal` (any unit; 1-D, or N-D along `axis`) with CFC `cfc` at `sample_rate_hz` (Hz).

    Returns a new float64 array of the same shape. Raises InvalidSignalError for NaN/Inf, empty or
    too short input, InvalidParameterError for a bad rate, class or standard.
    """
    x = np.asarray(signal, dtype=float)
    if x.ndim == 0 or x.size == 0:
        raise InvalidSignalError(f"signal must be a non-empty array, got shape {x.shape}")
    moved = axis not in (-1, x.ndim - 1)
    if moved:
        x = np.moveaxis(x, axis, -1)
    n = x.shape[-1]
    if n < 3:
        raise InvalidSignalError(f"signal needs at least 3 samples along axis {axis}, got {n}")
    if not np.all(np.isfinite(x)):
        raise InvalidSignalError("signal contains NaN or Inf samples")
    try:
        b, a, zi, pad_s = _design(sample_rate_hz, cfc, standard)
    except TypeError:  # an unhashable argument: not a number; cfc_coefficients names it
        cfc_coefficients(sample_rate_hz, cfc, standard)
        raise
    npad = _pad_length(n, sample_rate_hz, pad_s)
    first = x[..., :1]
    last = x[..., -1:]
    head = 2.0 * first - x[..., npad:0:-1]
    tail = 2.0 * last - x[..., -2:-npad - 2:-1]
    ext = np.concatenate([head, x, tail], axis=-1)
    y, _ = lfilter(b, a, ext, axis=-1, zi=zi * ext[..., :1])
    yr = y[..., ::-1]
    z, _ = lfilter(b, a, yr, axis=-1, zi=zi * yr[..., :1])
    out = z[..., ::-1][..., npad:npad + n]
    return np.ascontiguousarray(np.moveaxis(out, -1, axis) if moved else out)


def cfc_filter_rows(table: np.ndarray, sample_rate_hz: float, classes: Sequence[float], *,
                    rows: Sequence[int] | None = None, standard: str = "sae") -> np.ndarray:
    """Rows of the 2-D `table` (any unit per row, samples along axis 1 at `sample_rate_hz` Hz), each filtered with
    its own CFC class: result row r is ``cfc_filter(table[rows[r]], sample_rate_hz, classes[r])`` bit for bit
    (`rows` default: every row of `table` in order; a row may be picked more than once). Returns a new
    (len(classes), n) float64 array. Errors as :func:`cfc_filter` (NaN/Inf only matter in the picked rows)."""
    x = np.asarray(table, dtype=float)
    pick = np.arange(x.shape[0] if x.ndim == 2 else 0) if rows is None else np.asarray(rows, dtype=np.intp)
    if x.ndim != 2 or pick.ndim != 1 or pick.size != len(classes):
        raise InvalidSignalError(f"table must be 2-D with one picked row per class ({len(classes)}), got table "
                                 f"shape {x.shape} and {pick.size} rows")
    if pick.size:
        # a list of row numbers (as evaluate gives) is bounded in Python: cheaper than two numpy reductions
        lo, hi = (min(rows), max(rows)) if type(rows) is list else (int(pick.min()), int(pick.max()))
        if not (0 <= lo and hi < x.shape[0]):
            raise InvalidSignalError(f"rows must index the {x.shape[0]} rows of table, got {pick.tolist()}")
    kernel = compiled(_rows_kernel)
    if kernel is None or pick.size == 0 or x.shape[1] < 3:
        return _rows_by_class(x[pick], sample_rate_hz, classes, standard)  # also raises cfc_filter's errors
    try:
        coef, pad_s = _row_coefficients(sample_rate_hz, tuple(classes), standard)
    except TypeError:  # an unhashable argument: not a number; cfc_coefficients names it
        return _rows_by_class(x[pick], sample_rate_hz, classes, standard)
    contiguous = x if x.flags.c_contiguous else np.ascontiguousarray(x)
    out, finite = kernel(contiguous, pick, coef, _pad_length(x.shape[1], sample_rate_hz, pad_s))
    if not finite:  # NaN/Inf in a picked row (cfc_filter raises on it) or an overflow (it returns the same rows)
        return _rows_by_class(x[pick], sample_rate_hz, classes, standard)
    result: np.ndarray = out
    return result


def _rows_by_class(x: np.ndarray, sample_rate_hz: float, classes: Sequence[float], standard: str) -> np.ndarray:
    """cfc_filter_rows without the kernel: one 2-D cfc_filter call per class."""
    out = np.empty_like(x)
    by_class: dict[float, list[int]] = {}
    for r, cfc in enumerate(classes):
        by_class.setdefault(cfc, []).append(r)
    for cfc, rows in by_class.items():
        out[rows] = cfc_filter(x[rows], sample_rate_hz, cfc, standard=standard)
    return out


@lru_cache(maxsize=64)
def _row_coefficients(sample_rate_hz: float, classes: tuple[float, ...], standard: str) -> tuple[np.ndarray, float]:
    """((7, rows) array of b0, b1, b2, a1, a2 (scipy form, a0 = 1) and the two lfilter_zi values per row, pad
    duration in s) for the kernel, computed once per class list."""
    coef = np.empty((7, len(classes)))
    pad_s = 0.0
    for r, cfc in enumerate(classes):
        b, a, zi, pad_s = _design(sample_rate_hz, cfc, standard)
        coef[:, r] = (b[0], b[1], b[2], a[1], a[2], zi[0], zi[1])
    coef.flags.writeable = False
    return coef, pad_s


def _rows_kernel(x: np.ndarray, pick: np.ndarray, coef: np.ndarray, npad: int) -> tuple[np.ndarray, bool]:
    """The compiled form of cfc_filter over the rows ``x[pick[r]]`` of `x` (table, n), row r with the coefficients
    coef[:, r] (see _row_coefficients), `npad` samples of inverted mirror at each end; also whether the rows it
    returns are finite, which they are exactly when every picked input sample is, barring an overflow near 1e308
    (the caller then falls back to cfc_filter, which raises on NaN/Inf input and gives the same rows otherwise).

    The padded record is stored time-major (ext[k, r]), so the inner loop over rows is a vector operation. Each
    step is scipy lfilter's transposed direct form II for a0 = 1: y = z0 + b0 x; z0 = z1 + x b1 - y a1;
    z1 = x b2 - y a2, starting from zi * (first sample); the backward pass runs the same step from the last sample
    down over the forward output, and stops at the first kept sample (the outputs before it are cut off).

    A NaN/Inf output makes every later output of its pass NaN/Inf (it enters both state terms through a1, a2 != 0
    or as Inf * 0 = NaN, and x + NaN/Inf is not finite), and the backward pass starts from the forward pass's last
    output; so all outputs are finite exactly when the backward pass's last one, at the first kept sample, is.
    """
    rows = pick.size
    n = x.shape[1]
    m = n + 2 * npad
    ext = np.empty((m, rows))
    for k in range(n):
        for r in range(rows):
            ext[npad + k, r] = x[pick[r], k]
    for k in range(npad):
        for r in range(rows):
            ext[k, r] = 2.0 * ext[npad, r] - ext[2 * npad - k, r]  # 2 x[0] - x[npad - k]
            ext[npad + n + k, r] = 2.0 * ext[npad + n - 1, r] - ext[npad + n - 2 - k, r]  # 2 x[n-1] - x[n-2-k]
    b0, b1, b2 = coef[0].copy(), coef[1].copy(), coef[2].copy()
    a1, a2 = coef[3].copy(), coef[4].copy()
    # the two passes as two loops over known ranges (each ~10 % faster than one loop with a step variable)
    z0 = coef[5] * ext[0]
    z1 = coef[6] * ext[0]
    for k in range(m):  # forward
        for r in range(rows):
            xn = ext[k, r]
            yn = z0[r] + b0[r] * xn
            z0[r] = z1[r] + xn * b1[r] - yn * a1[r]
            z1[r] = xn * b2[r] - yn * a2[r]
            ext[k, r] = yn
    z0 = coef[5] * ext[m - 1]
    z1 = coef[6] * ext[m - 1]
    for k in range(m - 1, npad - 1, -1):  # backward, down to the first kept sample
        for r in range(rows):
            xn = ext[k, r]
            yn = z0[r] + b0[r] * xn
            z0[r] = z1[r] + xn * b1[r] - yn * a1[r]
            z1[r] = xn * b2[r] - yn * a2[r]
            ext[k, r] = yn
    out = np.empty((rows, n))
    for k in range(n):
        for r in range(rows):
            out[r, k] = ext[npad + k, r]
    return out, bool(np.isfinite(ext[npad]).all())
