"""Equivalent conicity: analytic cone, EN 15302 Annex E cases E1-E9, methods, profiles, bad input."""

from pathlib import Path

import numpy as np
import pytest

from track.profiles import read_xy, reference_profiles
from vtcs.contact.conicity import (METHODS, ConicityError, conicity_curve, conicity_of_profiles,
                                   equivalent_conicity, equivalent_conicity_from_delta_r, oscillation_centre)

#: EN 15302 Annex E Delta r functions (tests/data/en15302/NOTICE.md: source, MIT licence)
EN15302 = Path(__file__).parents[2] / "data" / "en15302"
PROFILES = reference_profiles()
#: lateral grids [mm] of the Annex E Delta r files (data README)
GRIDS = {"E1": (-6.8, 6.8), "E2": (-6.8, 6.8), "E3": (-6.8, 6.8), "E4": (-7.1, 7.1), "E5": (-6.8, 6.8),
         "E6": (-6.9, 6.8), "E7": (-6.8, 6.7), "E8": (-7.1, 7.0), "E9": (-6.8, 6.8)}
#: EN 15302 Annex E reference tan(gamma_e) at 1..6 mm for the symmetric cases (data README)
REFERENCE = {"E1": (0.125, 0.155, 0.188, 0.216, 0.254, 0.303), "E2": (0.025, 0.025, 0.058, 0.241, 0.283, 0.302),
             "E3": (0.025, 0.025, 0.245, 0.319, 0.306, 0.284), "E4": (0.000, 0.293, 0.489, 0.485, 0.475, 0.447)}
AMPLITUDES = np.arange(1, 7) * 1e-3


def tolerance(tan_gamma):
    """EN 15302 Annex F tolerance: +-min(0.05, 0.5 tan(gamma_e))."""
    return np.minimum(0.05, 0.5 * np.asarray(tan_gamma))


def annex_e(case):
    lo, hi = GRIDS[case]
    y = (lo + 0.1 * np.arange(int(round((hi - lo) / 0.1)) + 1)) * 1e-3
    dr = np.loadtxt(EN15302 / f"dr_{case}.dat") * 1e-3
    assert dr.size == y.size
    return y, dr


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("offset", [0.0, 1e-3])
def test_cone_gives_its_conicity_exactly(method, offset):
    # Delta r = 2 lambda y (+ a radius offset that moves the oscillation centre): tan(gamma_e) = lambda
    y = np.linspace(-0.012, 0.012, 241)
    for a in (0.5e-3, 3e-3, 6e-3):
        assert equivalent_conicity_from_delta_r(y, 2 * 0.15 * y + offset, a, method) == pytest.approx(0.15, rel=1e-6)


@pytest.mark.parametrize("case", sorted(REFERENCE))
def test_annex_e_symmetric_cases_within_tolerance(case):
    y, dr = annex_e(case)
    got = conicity_curve(y, dr, AMPLITUDES)
    ref = np.array(REFERENCE[case])
    assert np.all(np.abs(got - ref) <= tolerance(ref)), (got, ref)
    # the exact integration reproduces the tabulated values to their printed precision
    np.testing.assert_allclose(got, ref, atol=1.5e-3)


def test_case_e4_zero_conicity_on_a_flat_delta_r():
    # Delta r = 0 over |y| < 1.7 mm: no restoring force within a 1 mm oscillation, tan(gamma_e) = 0
    y, dr = annex_e("E4")
    assert equivalent_conicity_from_delta_r(y, dr, 1e-3) == 0.0


def test_asymmetric_cases_find_the_oscillation_centre():
    # E5 = E1 with wheel diameters 920/918 mm: Delta r shifted by about +1 mm, the wheelset oscillates
    # about the zero of Delta r (EN 15302), here near y = -2.7 mm
    y1, dr1 = annex_e("E1")
    y5, dr5 = annex_e("E5")
    y0 = oscillation_centre(y5, dr5)
    assert -3.0e-3 < y0 < -2.4e-3
    assert np.interp(y0, y5, dr5) == pytest.approx(0.0, abs=1e-12)
    # self-consistency: E5 behaves as E1 offset by the 1 mm radius difference, within the tolerance
    for a in (1e-3, 2e-3, 3e-3, 4e-3):
        e5 = equivalent_conicity_from_delta_r(y5, dr5, a)
        shifted = equivalent_conicity_from_delta_r(y1, dr1 + 1e-3, a)
        assert abs(e5 - shifted) <= tolerance(shifted)
        # and differs from the centred E1 value: the centre matters
        assert e5 > equivalent_conicity_from_delta_r(y1, dr1, a) + 0.03


@pytest.mark.parametrize("case", ["E6", "E7", "E8", "E9"])
def test_asymmetric_cases_turning_points_span_twice_the_amplitude(case):
    from vtcs.contact.conicity import _turning_points

    y, dr = annex_e(case)
    for a in (1e-3, 2e-3, 3e-3):
        y0, level, lo, hi, _ = _turning_points(y, dr, a)
        assert hi - lo == pytest.approx(2 * a, abs=1e-12)
        assert lo < y0 < hi
        assert 0 < equivalent_conicity_from_delta_r(y, dr, a) < 2


def test_harmonic_and_klingel_differ_where_the_flange_engages():
    # field notes: EN 15302 case E2 at 3 mm, harmonic 0.092 vs Klingel 0.058 (the standard's value)
    y, dr = annex_e("E2")
    assert equivalent_conicity_from_delta_r(y, dr, 3e-3, "en15302") == pytest.approx(0.058, abs=1e-3)
    assert equivalent_conicity_from_delta_r(y, dr, 3e-3, "harmonic") == pytest.approx(0.092, abs=3e-3)
    # on the smooth E1 function the methods agree within the tolerance
    y, dr = annex_e("E1")
    k = equivalent_conicity_from_delta_r(y, dr, 3e-3)
    assert abs(equivalent_conicity_from_delta_r(y, dr, 3e-3, "harmonic") - k) < 0.005
    assert abs(equivalent_conicity_from_delta_r(y, dr, 3e-3, "regression") - k) <= tolerance(k)


PAIRS = {"E1": ("A", "A", 0.46), "E2": ("B", "B", 0.46), "E3": ("H", "H", 0.46), "E4": ("I", "I", 0.46),
         "E5": ("A", "A", (0.46, 0.459)), "E6": ("B", "B", (0.46, 0.459)), "E7": ("H", "H", (0.46, 0.459)),
         "E8": ("I", "I", (0.46, 0.459)), "E9": ("A", "B", 0.46)}


@pytest.mark.parametrize("case", sorted(PAIRS))
def test_annex_e_from_reference_profiles(case):
    """The EN 15302 benchmark: Delta r from the UIC 519 profiles (gauge 1435.16 mm, rail A, 920 mm wheels,
    920/918 mm for E5-E8) through the contact geometry, conicity within the Annex F tolerance of the
    value from the standard's own Delta r function."""
    left, right, radius = PAIRS[case]
    wheels = {n: read_xy(PROFILES / "uic519" / f"RUIC519{n}.dat", "wheel") for n in {left, right}}
    rail = read_xy(PROFILES / "uic519" / "SUIC519A.dat", "rail")
    amps = AMPLITUDES[:4]
    res = conicity_of_profiles((wheels[left], wheels[right]), rail, amps, gauge=1.43516, inclination=0.0,
                               nominal_radius=radius)
    y, dr = annex_e(case)
    ref = conicity_curve(y, dr, amps)
    assert np.all(np.abs(res.conicity - ref) <= tolerance(ref)), (res.conicity, ref)


def test_s1002_on_60e1_1_40_agrees_with_the_manchester_benchmark_profiles():
    """S1002 / 60E1 1:40, gauge 1435 mm, flange-back 1360 mm, at 3 mm amplitude.

    No citable published number for this exact set-up could be retrieved (see
    docs/theory/contact-geometry.md). The check is against an independent digitisation of the same
    pair: the Manchester Contact Benchmark S1002 / UIC60 1:40 files (CONTACT library), within the
    EN 15302 Annex F tolerance; measured 0.177 (closed forms) vs 0.171 (benchmark files).
    """
    from track.profiles import read_simpack

    tan = equivalent_conicity("S1002", "60E1", 3e-3, gauge=1.435, inclination=1 / 40)
    assert isinstance(tan, float)
    w = read_simpack(PROFILES / "MBench_S1002_v3.prw")
    r = read_simpack(PROFILES / "MBench_UIC60_v3.prr")
    bench = equivalent_conicity(w, r, 3e-3, gauge=1.435, inclination=0.0)
    assert abs(tan - bench) <= tolerance(bench)
    assert 0.15 < tan < 0.20


def test_bad_input():
    y = np.linspace(-0.01, 0.01, 21)
    with pytest.raises(ConicityError, match="millimetres"):
        equivalent_conicity_from_delta_r(y * 1e3, 0.3 * y * 1e3, 3.0)
    with pytest.raises(ConicityError, match="method"):
        equivalent_conicity_from_delta_r(y, 0.3 * y, 3e-3, "klingel")
    with pytest.raises(ConicityError, match="do not cover"):
        equivalent_conicity_from_delta_r(y, 0.3 * y, 0.02)
    with pytest.raises(ConicityError, match="no rising zero"):
        equivalent_conicity_from_delta_r(y, 0.3 * y + 0.01, 3e-3)
