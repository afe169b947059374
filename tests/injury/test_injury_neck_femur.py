"""Neck (Nij, condyle moment, tension/compression, NIC), BrIC, femur and pelvis criteria, risk curves."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hbm_injury import (
    InvalidParameterError,
    InvalidSignalError,
    bric,
    femur_force_duration,
    femur_peak_force,
    nic,
    nij,
    occipital_condyle_moment,
    peak_compression,
    peak_tension,
    pelvis_compression,
    pelvis_peak_acceleration,
    pelvis_peak_force,
    risk,
    viano1989_tolerances,
)
from hbm_injury.data import subject_params

FS = 10000.0
INT_50M = subject_params("50M")["nij_intercepts"]


def test_nij_intercepts_50m_5f_published() -> None:
    assert INT_50M == {"tension": 6806.0, "compression": 6160.0, "flexion": 310.0, "extension": 135.0}
    assert subject_params("5F")["nij_intercepts"] == {"tension": 4287.0, "compression": 3880.0,
                                                       "flexion": 155.0, "extension": 67.0}


@pytest.mark.parametrize(
    ("fz", "my", "case", "value"),
    [
        (3403.0, 155.0, "tf", 1.0),
        (3403.0, -67.5, "te", 1.0),
        (-3080.0, 155.0, "cf", 1.0),
        (-6160.0, -135.0, "ce", 2.0),
    ],
)
def test_nij_load_cases(fz: float, my: float, case: str, value: float) -> None:
    t = np.arange(5) / FS
    fz_s = np.array([0.0, fz / 2, fz, fz / 2, 0.0])
    my_s = np.array([0.0, my / 2, my, my / 2, 0.0])
    r = nij(t, fz_s, my_s, INT_50M)
    assert r.value == pytest.approx(value, rel=1e-12)
    assert r.load_case == case
    assert r.time == pytest.approx(2 / FS)
    assert r.per_case[case] == pytest.approx(value, rel=1e-12)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_nij_per_case_peaks_are_the_peaks_over_each_quadrant(seed: int) -> None:
    """per_case = the largest Nij(t) among the samples of each sign quadrant of (Fz, My) (Fz = 0 counts as tension,
    My = 0 as flexion); 0.0 for a quadrant no sample falls in (here the last one: no compression-extension)."""
    rng = np.random.default_rng(seed)
    t = np.arange(800) / FS
    fz = rng.normal(0.0, 3000.0, t.size)
    my = rng.normal(0.0, 100.0, t.size)
    fz[::50], my[::70] = 0.0, 0.0
    for allowed in ("all", "no_ce"):
        if allowed == "no_ce":
            my = np.where(fz < 0, np.abs(my), my)
        r = nij(t, fz, my, INT_50M)
        n = (np.where(fz >= 0, fz / INT_50M["tension"], -fz / INT_50M["compression"])
             + np.where(my >= 0, my / INT_50M["flexion"], -my / INT_50M["extension"]))
        for case, mask in (("tf", (fz >= 0) & (my >= 0)), ("te", (fz >= 0) & (my < 0)),
                           ("cf", (fz < 0) & (my >= 0)), ("ce", (fz < 0) & (my < 0))):
            assert r.per_case[case] == (float(n[mask].max()) if mask.any() else 0.0), case
        assert r.value == n.max() and r.per_case[r.load_case] == r.value
    assert r.per_case["ce"] == 0.0


def test_condyle_moment_and_peaks() -> None:
    my = np.array([10.0, 20.0, 30.0])
    fx = np.array([100.0, -200.0, 300.0])
    np.testing.assert_allclose(occipital_condyle_moment(my, fx, 0.01778), my - 0.01778 * fx)
    t = np.arange(4) / FS
    fz = np.array([100.0, -500.0, 2000.0, -50.0])
    assert (peak_tension(t, fz).value, peak_tension(t, fz).time) == (2000.0, pytest.approx(2 / FS))
    assert peak_compression(t, fz).value == 500.0
    assert peak_compression(t, np.abs(fz)).value == 0.0


def test_nic_closed_form() -> None:
    """Constant relative acceleration c from t = 0: NIC(t) = 0.2 c + (c t)^2, maximal at the end."""
    t = np.arange(1001) / FS
    c = 50.0
    r = nic(t, np.full(t.size, c + 3.0), np.full(t.size, 3.0))
    assert r.value == pytest.approx(0.2 * c + (c * t[-1]) ** 2, rel=1e-12)


def test_bric_values() -> None:
    t = np.arange(5) / FS
    wx = np.array([0.0, 33.125, 66.25, 10.0, 0.0])
    z = np.zeros(5)
    assert bric(t, wx, z, z).value == pytest.approx(1.0)          # Takhounts 2013 average critical value
    r = bric(t, wx, -np.array([0, 0, 0, 56.45, 0]), z)
    assert r.value == pytest.approx(math.sqrt(2.0))
    assert bric(t, wx, z, z, method="csdm").value == pytest.approx(66.25 / 66.20)
    assert bric(t, wx, z, z, critical_rad_s=(33.125, 1.0, 1.0)).value == pytest.approx(2.0)


def test_femur_force_duration_ece_r94() -> None:
    t = np.arange(400) / FS
    f = np.zeros(t.size)
    f[100:150] = -8000.0    # 5 ms at 8 kN: limit at 5 ms is 8.325 kN -> ratio 8/8.325
    r = femur_force_duration(t, f)
    assert r.value == pytest.approx(8000.0 / (9070.0 + 0.5 * (7580.0 - 9070.0)), rel=1e-12)
    assert r.window == pytest.approx((0.0, 0.005))
    f[120] = -9500.0        # a single 0.1 ms spike above 9.07 kN dominates
    assert femur_force_duration(t, f).value == pytest.approx(9500.0 / (9070.0 - 0.01 * 1490.0), rel=1e-12)
    assert femur_peak_force(t, f).value == 9500.0
    # the default curve (made once per length and step) and the same curve passed in give the same result
    assert femur_force_duration(t, f) == femur_force_duration(t, f, durations_s=[0.0, 0.01], forces_n=[9070.0, 7580.0])


def test_pelvis_functions_and_viano() -> None:
    t = np.arange(5) / FS
    assert pelvis_peak_force(t, np.array([0, -3000.0, 100, 0, 0])).value == 3000.0
    assert pelvis_peak_acceleration(t, np.array([0, 1, 70.0, 3, 0])).value == 70.0
    assert pelvis_compression(t, np.array([0, 0.01, 0.054, 0, 0]), 0.2).value == pytest.approx(0.27)
    assert viano1989_tolerances() == {"chest_vc_m_s": 1.47, "chest_compression": 0.38, "abdomen_vc_m_s": 1.98,
                                      "abdomen_compression": 0.44, "pelvis_compression": 0.27}


def test_risk_curves_published_values() -> None:
    # Nij = 1.0 is 22 % risk of AIS3+ (NHTSA 2008 curve): 1/(1+exp(3.2269-1.9688))
    assert risk("nij_ais3_nhtsa2008", 1.0) == pytest.approx(1 / (1 + math.exp(1.2581)), rel=1e-12)
    assert risk("nij_ais3_nhtsa2008", 1.0) == pytest.approx(0.22, abs=0.005)
    # HIC15 lognormal AIS3+ at 700: Phi((ln 700 - 7.45231)/0.73998)
    z = (math.log(700.0) - 7.45231) / 0.73998
    assert risk("hic15_ais3_nhtsa", 700.0) == pytest.approx(0.5 * (1 + math.erf(z / math.sqrt(2))), rel=1e-12)
    assert risk("hic15_ais3_nhtsa", 0.0) == 0.0
    # Prasad & Mertz HIC36 AIS3+ at 1000
    assert risk("hic36_ais3_prasad_mertz", 1000.0) == pytest.approx(1 / (1 + math.exp(3.39 + 0.2 - 3.72)))
    # Laituri 2005 at age 35 is the NHTSA 2008 curve with intercept 10.5456
    d = 40.0
    assert risk("chest_deflection_ais3_laituri2005", d, age_years=35.0) == pytest.approx(
        1 / (1 + math.exp(10.5456 - 1.568 * d**0.4612)), rel=1e-4)
    assert risk("femur_ais2_kuppa2001", 10.0) == pytest.approx(1 / (1 + math.exp(5.7949 - 5.196)))


def test_neck_femur_errors() -> None:
    t = np.arange(5) / FS
    with pytest.raises(InvalidParameterError, match="intercept 'flexion'"):
        nij(t, np.ones(5), np.ones(5), {"tension": 1.0, "compression": 1.0, "flexion": 0.0, "extension": 1.0})
    with pytest.raises(InvalidParameterError, match="offset_m"):
        occipital_condyle_moment(np.ones(3), np.ones(3), float("inf"))
    with pytest.raises(InvalidSignalError, match="fx_n has 2 samples"):
        occipital_condyle_moment(np.ones(3), np.ones(2), 0.0)
    with pytest.raises(InvalidParameterError, match="BrIC method"):
        bric(t, np.ones(5), np.ones(5), np.ones(5), method="max")
    with pytest.raises(InvalidParameterError, match="critical_rad_s"):
        bric(t, np.ones(5), np.ones(5), np.ones(5), critical_rad_s=(1.0, 0.0, 1.0))
    with pytest.raises(InvalidParameterError, match="force-duration curve"):
        femur_force_duration(t, np.ones(5), durations_s=[0.01, 0.0], forces_n=[1.0, 2.0])
    with pytest.raises(InvalidParameterError, match="unknown risk curve"):
        risk("hic99", 1.0)
    with pytest.raises(InvalidParameterError, match="must be finite"):
        risk("hic15_ais3_nhtsa", float("nan"))
    with pytest.raises(InvalidParameterError, match="needs age_years"):
        risk("chest_deflection_ais3_laituri2005", 30.0)
