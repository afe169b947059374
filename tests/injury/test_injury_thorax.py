"""Thorax criteria: VC closed form, compression, Cihalova AIS table, rib-fracture AIS, Kent 50 % points, TTI."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hbm_injury import (
    InvalidParameterError,
    InvalidSignalError,
    abdomen_compression,
    abdomen_vc,
    cihalova_ais,
    compression,
    kent2003_c50,
    peak_deflection,
    rib_fracture_ais,
    tti,
    vc_series,
    viscous_criterion,
)

FS = 10000.0


def sine_deflection(amp_m: float, omega: float, duration: float) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(int(duration * FS) + 1) / FS
    return t, amp_m * np.sin(omega * t)


def test_vc_of_analytic_deflection() -> None:
    """D = A sin(w t): VC(t) = SF A^2 w sin(2 w t) / (2 D0), maximal SF A^2 w / (2 D0) at w t = pi/4."""
    amp, omega, d0, sf = 0.06, 2 * math.pi * 12.5, 0.229, 1.3
    t, d = sine_deflection(amp, omega, 0.04)
    r = viscous_criterion(t, d, d0, scale=sf)
    assert r.value == pytest.approx(sf * amp**2 * omega / (2 * d0), rel=1e-6)
    assert r.time == pytest.approx(math.pi / 4 / omega, abs=1.0 / FS)
    series = vc_series(t, d, d0, sf)
    np.testing.assert_allclose(series[2:-2], sf * amp**2 * omega * np.sin(2 * omega * t[2:-2]) / (2 * d0),
                               rtol=0, atol=1e-7)
    # default scale is 1.3 (SAE J1727)
    assert viscous_criterion(t, d, d0).value == pytest.approx(r.value, rel=1e-12)
    assert abdomen_vc(t, d, d0).value == pytest.approx(r.value / sf, rel=1e-12)


def test_vc_of_quadratic_deflection() -> None:
    """D = k t^2 on 0..T: VC = SF * 2 k t * k t^2 / D0 = 2 SF k^2 t^3 / D0, maximal at t = T."""
    k, d0 = 200.0, 0.2
    t = np.arange(301) / FS
    r = viscous_criterion(t, k * t**2, d0, scale=1.0)
    # 5-point rule inside, 2nd-order one-sided differences at the ends: exact for a parabola
    assert r.value == pytest.approx(2 * k**2 * t[-1] ** 3 / d0, rel=1e-9)
    assert r.time == pytest.approx(t[-1])


def test_vc_series_is_the_formula_on_the_5pt_derivative() -> None:
    """vc_series = SF * derivative_5pt(D, dt) * D / D0 evaluated left to right, bit for bit (in place inside)."""
    from hbm_injury.signals import derivative_5pt

    rng = np.random.default_rng(21)
    t = np.arange(700) / FS
    d = np.cumsum(rng.normal(0.0, 1e-4, t.size))
    dt = float(np.diff(t).mean())  # the step check_time gives
    for sf, d0 in ((1.3, 0.229), (1.0, 0.17)):
        np.testing.assert_array_equal(vc_series(t, d, d0, sf), sf * derivative_5pt(d, dt) * d / d0)


def test_peak_deflection_and_compression() -> None:
    t, d = sine_deflection(0.05, 2 * math.pi * 10, 0.05)
    assert peak_deflection(t, d).value == pytest.approx(0.05, rel=1e-6)
    c = compression(t, d, 0.229)
    assert c.value == pytest.approx(0.05 / 0.229, rel=1e-6)
    assert c.time == pytest.approx(0.025, abs=1e-4)
    assert abdomen_compression(t, d, 0.25).value == pytest.approx(0.2, rel=1e-6)


@pytest.mark.parametrize(("cmax", "ais"), [(0.44, 5), (0.41, 4), (0.36, 3), (0.09, 0), (0.16, 0)])
def test_cihalova_table5(cmax: float, ais: int) -> None:
    """Cihalova, table 3 (Cmax of F14, F22, F25, F26, F28) -> table 5 (AIS from compression)."""
    assert cihalova_ais(cmax) == ais


def test_cihalova_formula_edges() -> None:
    assert cihalova_ais(0.0) == 0
    assert cihalova_ais(1.0) == 6          # clamped to the top of the AIS scale
    assert cihalova_ais(0.3200) == 2   # -3.78 + 6.259 = 2.48
    assert cihalova_ais(0.3221) == 3   # 2.52


@pytest.mark.parametrize(
    ("args", "kwargs", "ais"),
    [
        ((0, 0), {}, 0),
        ((1, 0), {}, 1),
        ((2, 0), {}, 2),
        ((3, 0), {}, 2),
        ((0, 0), {"sternum_fracture": True}, 2),
        ((4, 0), {}, 3),
        ((2, 0), {"hemo_pneumothorax": True}, 3),
        ((4, 4), {}, 4),
        ((5, 0), {"hemo_pneumothorax": True}, 4),
        ((3, 0), {"flail_left": True}, 4),
        ((3, 3), {"flail_left": True, "flail_right": True}, 5),
    ],
)
def test_rib_fracture_ais_1990(args: tuple, kwargs: dict, ais: int) -> None:
    """AIS 1990 skeletal thorax rows as tabulated by Cihalova (table 7)."""
    assert rib_fracture_ais(*args, **kwargs) == ais


def test_rib_fracture_ais_reproduces_cihalova_table6_one_sided_rows() -> None:
    """Table 6: F25 4 fractures -> AIS 3, F26/F28 none -> 0 (F14/F22 with 9 and 8 fractures -> AIS 4 need
    fractures on both sides, which her table does not state; with >= 4 on each side the rule gives 4)."""
    assert rib_fracture_ais(4, 0) == 3
    assert rib_fracture_ais(0, 0) == 0
    assert rib_fracture_ais(5, 4) == 4
    assert rib_fracture_ais(4, 4) == 4


def test_kent2003_published_50pct_points() -> None:
    assert kent2003_c50(30.0) == pytest.approx(0.35)
    assert kent2003_c50(70.0) == pytest.approx(0.13)
    assert kent2003_c50(30.0, "severe_gt6_fractures") == pytest.approx(0.43)
    assert kent2003_c50(70.0, "severe_gt6_fractures") == pytest.approx(0.33)
    assert kent2003_c50(50.0) == pytest.approx(0.24)


def test_tti_formula() -> None:
    """TTI = 1.4 AGE + 0.5 (RIBy + T12y) M/75: age 45, 80 g rib, 60 g T12, 75 kg -> 63 + 70 = 133 g."""
    rib = np.array([0.0, -80.0, 30.0])
    t12 = np.array([0.0, 20.0, 60.0])
    assert tti(rib, t12, 45.0, 75.0) == pytest.approx(133.0)
    assert tti(rib, t12, 45.0, 150.0) == pytest.approx(63.0 + 140.0)


def test_thorax_errors() -> None:
    t = np.arange(10) / FS
    with pytest.raises(InvalidParameterError, match="depth_m"):
        viscous_criterion(t, np.zeros(10), 0.0)
    with pytest.raises(InvalidParameterError, match="scale"):
        viscous_criterion(t, np.zeros(10), 0.2, scale=-1.0)
    with pytest.raises(InvalidSignalError, match="at least 5"):
        viscous_criterion(t[:4], np.zeros(4), 0.2)
    with pytest.raises(InvalidSignalError, match="deflection_m contains NaN"):
        compression(t, np.r_[np.zeros(9), np.nan], 0.2)
    with pytest.raises(InvalidParameterError, match="cmax"):
        cihalova_ais(float("nan"))
    with pytest.raises(InvalidParameterError, match="fractures_left"):
        rib_fracture_ais(-1)
    with pytest.raises(InvalidParameterError, match="fractures_right"):
        rib_fracture_ais(1, 2.5)  # type: ignore[arg-type]
    with pytest.raises(InvalidParameterError, match="outcome"):
        kent2003_c50(40.0, "fatal")
    with pytest.raises(InvalidParameterError, match="age_years"):
        kent2003_c50(-3.0)
    with pytest.raises(InvalidParameterError, match="age_years"):
        tti(np.ones(3), np.ones(3), float("nan"), 75.0)
    with pytest.raises(InvalidParameterError, match="mass_kg"):
        tti(np.ones(3), np.ones(3), 40.0, 0.0)
    with pytest.raises(InvalidParameterError, match="standard_mass_kg"):
        tti(np.ones(3), np.ones(3), 40.0, 70.0, standard_mass_kg=-75.0)
