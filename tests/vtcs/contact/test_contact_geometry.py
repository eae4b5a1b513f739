"""Contact geometry: kernel vs a slow numpy reference, rigid contact, multi-point contact, flags."""


import numpy as np
import pytest

from track.profiles import Profile, rail_60e1, read_simpack, reference_profiles
from vtcs.contact._geometry_kernels import slice_gaps
from vtcs.contact.geometry import ContactGeometry, ContactGeometryError, TrackProfiles, WheelsetProfiles
from vtcs.contact.wheel_profiles import conical_wheel, s1002

PROFILES = reference_profiles()


@pytest.fixture(scope="module")
def s1002_60e1():
    w, r = s1002(), rail_60e1()
    return ContactGeometry(WheelsetProfiles(w, w, 0.46, 1.360), TrackProfiles(r, r, 1.435, 1 / 40))


@pytest.fixture(scope="module")
def manchester():
    """Manchester benchmark set-up (Shackleton & Iwnicki, VSD 46, 2008; data README)."""
    w = read_simpack(PROFILES / "MBench_S1002_v3.prw")
    r = read_simpack(PROFILES / "MBench_UIC60_v3.prr")
    return ContactGeometry(WheelsetProfiles(w, w, 0.46, 1.360), TrackProfiles(r, r, 1.435, 0.0))


def _reference_gaps(eta, radius, pose, y0, dy, z):
    """Slow reference: gap of each slice minimised by brute force over the circle angle."""
    theta = np.linspace(-0.6, 0.6, 40001)
    c, a, d, f = pose
    grid = y0 + dy * np.arange(z.size)
    out = np.empty(eta.size)
    for i in range(eta.size):
        pts = (c + eta[i] * a)[:, None] + radius[i] * (np.cos(theta) * d[:, None] + np.sin(theta) * f[:, None])
        out[i] = np.min(pts[2] - np.interp(pts[1], grid, z))
    return out


def test_kernel_matches_numpy_reference(s1002_60e1):
    wheel = s1002_60e1.wheels[0]
    pose = s1002_60e1._pose(wheel, 0.004, 0.4601, 0.02, 0.003, (0.001, -0.0005, 0.002))  # yaw 20 mrad
    n = wheel.eta.size
    gap, py, pz, th = (np.empty(n) for _ in range(4))
    slice_gaps(wheel.eta, wheel.radius, pose, wheel.rail_y0, wheel.rail_dy, wheel.rail_stack, gap, py, pz, th)
    sel = np.arange(0, n, 19)
    ref = _reference_gaps(wheel.eta[sel], wheel.radius[sel], pose, wheel.rail_y0, wheel.rail_dy, wheel.rail_z)
    ok = np.isfinite(gap[sel]) & (gap[sel] < 5e-3)  # where contact can occur
    assert ok.sum() > 30
    # brute-force angle step 3e-5 rad (own error < 1e-10 m); the kernel's Newton step uses the
    # spline slope of the rail, the reference the piecewise-linear rail: 0.1 um on steep parts
    np.testing.assert_allclose(gap[sel][ok], ref[ok], rtol=0, atol=1e-7)
    flat = ok & (np.abs(np.interp(py[sel], wheel.rail_y0 + wheel.rail_dy * np.arange(wheel.rail_z.size),
                                  wheel.rail_dz)) < 0.5)
    np.testing.assert_allclose(gap[sel][flat], ref[flat], rtol=0, atol=2e-9)
    assert np.abs(th[sel][ok]).max() > 1e-4  # yaw makes the contact lead or lag


def test_centred_wheelset_is_symmetric(s1002_60e1):
    res = s1002_60e1.solve(0.0)
    assert res.delta_r == pytest.approx(0.0, abs=1e-12)
    assert res.roll == pytest.approx(0.0, abs=1e-12)
    (cl,), (cr,) = res.left.contacts, res.right.contacts
    assert cl.y_wheel == pytest.approx(cr.y_wheel, abs=1e-12)
    assert cl.y_track == pytest.approx(-cr.y_track, abs=1e-12)


def test_rigid_contact_closes_both_gaps_and_delta_r_is_odd(s1002_60e1):
    for y in (0.002, 0.0045):
        p, m = s1002_60e1.solve(y), s1002_60e1.solve(-y)
        assert abs(p.left.min_gap) < 1e-9 and abs(p.right.min_gap) < 1e-9
        assert p.delta_r == pytest.approx(-m.delta_r, abs=1e-9)
        assert p.roll == pytest.approx(-m.roll, abs=1e-12)
        assert p.delta_r > 0  # the left wheel runs on the larger radius when shifted left


def test_cone_on_knife_edge_rails_gives_delta_r_of_the_cone():
    """A cone of conicity lambda on knife-edge rails: Delta r = 2 lambda y / (1 - lambda r / e).

    Without roll Delta r = 2 lambda y. The rigid wheelset rolls by phi = Delta r / (2 e) (e: half
    the contact-point spacing); the roll moves both contacts laterally by r phi along the cones,
    adding 2 lambda r phi, hence the factor 1 / (1 - lambda r / e) (3 % for lambda = 0.05).
    """
    lam = 0.05
    y = np.linspace(-0.0075, 0.0075, 751)
    edge = 0.0009  # knife edge: crown R1 mm up to |y| = 0.9 mm, then straight tangent sides
    slope = edge / np.sqrt(0.001**2 - edge**2)
    z = np.where(np.abs(y) <= edge, np.sqrt(0.001**2 - np.minimum(y**2, edge**2)) - 0.001,
                 np.sqrt(0.001**2 - edge**2) - 0.001 - slope * (np.abs(y) - edge))
    knife = Profile(y, z, "knife", "rail")
    cone = conical_wheel(lam, -0.06, 0.03, 1e-4)
    geom = ContactGeometry(WheelsetProfiles(cone, cone, 0.46, 1.360, flange_back=-0.070),
                           TrackProfiles(knife, knife, 1.435, 0.0), dy=1e-5)  # grid resolves the R1 crown
    for y in (0.001, 0.003, 0.006):
        res = geom.solve(y)
        (cl,), (cr,) = res.left.contacts, res.right.contacts
        e = 0.5 * (cl.y_track - cr.y_track)
        r = 0.5 * (cl.rolling_radius + cr.rolling_radius)
        assert res.delta_r == pytest.approx(2 * lam * y / (1 - lam * r / e), rel=1e-4)
        assert res.roll == pytest.approx(res.delta_r / (2 * e), rel=1e-3)


def test_two_point_contact_on_manchester_benchmark(manchester):
    # sweep: yaw = 2.4 * y mrad/mm; the flange-side wheel gets a second contact between
    # about 4.5 and 6.5 mm lateral shift (issue 3, section 8; Shackleton & Iwnicki 2008)
    ys = np.arange(0.0, 0.0101, 0.0005)
    counts = [len(manchester.solve(y, 2.4 * y).left.contacts) for y in ys]
    first = ys[np.flatnonzero(np.array(counts) >= 2)[0]]
    assert 0.0045 <= first <= 0.0065
    res = manchester.solve(first, 2.4 * first)
    tread, flange = res.left.contacts
    assert flange.y_wheel < tread.y_wheel and flange.contact_angle > tread.contact_angle
    assert max(tread.gap, flange.gap) <= manchester.gap_tolerance


def test_flange_contact_has_steep_angle(manchester):
    res = manchester.solve(0.008)
    (c,) = res.left.contacts
    assert 0.8 < c.contact_angle < 1.25  # 46..72 deg on the flange
    assert c.curvature_rail == pytest.approx(1 / 0.013, rel=0.1)  # gauge corner R13


def test_separation_function_is_parabolic_near_a_hertzian_contact():
    # flat cone on a R300 crown: separation ~ s^2 / (2 R) (plus the cone's zero curvature)
    cone = conical_wheel(0.025, -0.03, 0.03, 1e-4)
    r = rail_60e1()
    geom = ContactGeometry(WheelsetProfiles(cone, cone, flange_back=-0.070), TrackProfiles(r, r, 1.435, 1 / 40))
    c = geom.solve(0.0).left.contacts[0]
    assert np.all(c.g >= 0) and c.s.min() < -0.005 and c.s.max() > 0.005
    near = np.abs(c.s) < 0.004
    np.testing.assert_allclose(c.g[near], c.s[near] ** 2 / (2 * 0.300), atol=2e-7)
    np.testing.assert_allclose(c.wheel_radius[np.argmin(np.abs(c.s))], c.rolling_radius, atol=1e-5)


def test_wheel_lift_is_flagged(s1002_60e1):
    res = s1002_60e1.solve(0.001)
    lifted = s1002_60e1.evaluate(0.001, 0.0, res.z + 0.001, res.roll)
    for wheel in (lifted.left, lifted.right):
        assert wheel.lifted and wheel.contacts == () and "lifted" in wheel.message
        assert wheel.min_gap == pytest.approx(0.001, abs=2e-5)
    with pytest.raises(ContactGeometryError, match="left wheel has no contact"):
        lifted.delta_r


def test_flange_climb_beyond_profile_is_flagged():
    # a wheel profile that ends in the middle of the flange: the climbing contact reaches its end
    w = s1002().cropped(y_min=-0.040)
    r = rail_60e1()
    geom = ContactGeometry(WheelsetProfiles(w, w, flange_back=-0.070), TrackProfiles(r, r, 1.435, 1 / 40))
    res = geom.solve(0.012)
    assert res.left.beyond_profile and "beyond the profile" in res.left.message
    assert not geom.solve(0.002).left.beyond_profile


def test_nan_state_names_the_wheel(s1002_60e1):
    with pytest.raises(ContactGeometryError, match=r"'wheelset', left and right wheels: y = nan"):
        s1002_60e1.solve(float("nan"))
    with pytest.raises(ContactGeometryError, match=r"right wheel: rail_dz = nan"):
        s1002_60e1.solve(0.0, rail_right=(0.0, float("nan"), 0.0))


def test_displaced_rail_equals_opposite_wheelset_shift(s1002_60e1):
    # moving both rails by +d is the same as moving the wheelset by -d
    a = s1002_60e1.solve(0.003, rail_left=(0.001, 0.0, 0.0), rail_right=(0.001, 0.0, 0.0))
    b = s1002_60e1.solve(0.002)
    assert a.delta_r == pytest.approx(b.delta_r, abs=1e-9)
    assert a.roll == pytest.approx(b.roll, abs=1e-9)
    assert a.left.contacts[0].y_track == pytest.approx(b.left.contacts[0].y_track + 0.001, abs=1e-9)


def test_raised_rails_raise_the_wheelset(s1002_60e1):
    a = s1002_60e1.solve(0.002, rail_left=(0.0, 0.001, 0.0), rail_right=(0.0, 0.001, 0.0))
    b = s1002_60e1.solve(0.002)
    assert a.z == pytest.approx(b.z + 0.001, abs=1e-9)
    assert a.delta_r == pytest.approx(b.delta_r, abs=1e-9)


def test_rolled_rail_moves_the_contact_along_its_crown():
    """Flat cone on the R300 crown; the left rail rolled by rho (right-hand about x: its field side up).

    Tangency in the track frame: rail slope + rho = cone slope + wheelset roll, so in the rail's own
    frame the contact moves to where the crown is flatter by rho - d(roll), i.e. R (rho - d(roll))
    towards the field side; the contact angle in the track frame stays lambda + roll.
    """
    lam, rho = 0.025, 0.004
    cone = conical_wheel(lam, -0.03, 0.03, 1e-4)
    r = rail_60e1()
    geom = ContactGeometry(WheelsetProfiles(cone, cone, flange_back=-0.070), TrackProfiles(r, r, 1.435, 1 / 40))
    a, b = geom.solve(0.0), geom.solve(0.0, rail_left=(0.0, 0.0, rho))
    ca, cb = a.left.contacts[0], b.left.contacts[0]
    assert cb.y_rail - ca.y_rail == pytest.approx(0.300 * (rho - (b.roll - a.roll)), rel=0.02)
    assert cb.contact_angle == pytest.approx(lam + b.roll, abs=2e-4)
    assert ca.contact_angle == pytest.approx(lam + a.roll, abs=2e-4)
