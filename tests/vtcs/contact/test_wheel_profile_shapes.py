"""Wheel profiles: S1002 closed form, cone, hollow-worn generator, names without public data."""


import numpy as np
import pytest

from track.profiles import ProfileError, read_simpack, reference_profiles
from vtcs.contact.wheel_profiles import _S1002_BOUNDS, conical_wheel, hollow_worn_wheel, s1002, s1002_height, wheel_profile

PROFILES = reference_profiles()


def test_s1002_sections_join_continuously():
    for b in _S1002_BOUNDS[1:-1]:
        left, right = s1002_height(np.array([b - 1e-9, b + 1e-9]))
        assert left == pytest.approx(right, abs=2e-4)  # mm; the published coefficients have 10 digits


def test_s1002_matches_the_manchester_benchmark_file():
    # independent digitisation of S1002 (CONTACT library, Manchester benchmark v3): within 2 um
    w, f = s1002(), read_simpack(PROFILES / "MBench_S1002_v3.prw")
    order = np.argsort(f.y)
    assert np.abs(np.interp(f.y[order], w.y, w.z) - f.z[order]).max() < 2e-6
    assert s1002_height(np.array([0.0]))[0] == 0.0  # z = 0 on the nominal rolling circle
    assert w.z.min() == pytest.approx(-0.028, abs=1e-6)  # flange height 28 mm
    with pytest.raises(ProfileError, match="outside"):
        s1002_height(np.array([61.0]))


def test_cone_and_hollow_wear():
    c = conical_wheel(0.1)
    np.testing.assert_allclose(c.z, 0.1 * c.y)
    w = s1002()
    h = hollow_worn_wheel(w)  # paper 002: 1.44 mm deep within +-20 mm
    wear = h.z - w.z
    assert wear.max() == pytest.approx(1.44e-3, rel=1e-6)
    assert w.y[np.argmax(wear)] == pytest.approx(0.0, abs=1e-4)
    assert np.all(wear[np.abs(w.y) >= 0.020] == 0.0)
    with pytest.raises(ProfileError, match="depth"):
        hollow_worn_wheel(w, depth=0.02)


def test_wheel_profile_names():
    assert wheel_profile("s1002").name == "S1002"
    with pytest.raises(ProfileError, match="no published coordinates"):
        wheel_profile("LMA")
    with pytest.raises(ProfileError, match="not a known name"):
        wheel_profile("no_such_wheel.dat")
