"""Manchester Contact Benchmark case A-2.2 (S1002 / UIC60 1:40, y = 0..10 mm, yaw 2.4 y mrad) with
Kik-Piotrowski + strip-wise FASTSIM in steady free rolling (vtcs.cosim.steady_rolling).

Sources: set-up Shackleton & Iwnicki, VSD 46 (2008) and track/data/profiles/NOTICE.md; reference values
of a participating code: the CONTACT library's A-2.2 inputs (github eve70a/CONTACT,
examples/mbench_a22_left.inp, Apache-2.0), whose wheelset roll was solved by CONTACT for 10 kN
on each wheel and whose pitch velocity for a zero net pitch moment at V = 2 m/s (CONTACT user
guide, section "The Manchester wheel-rail benchmark"; same guide: two patches on the
flange-side wheel at y = 5 mm). The benchmark paper's own result curves were not available.
"""

import math

import numpy as np
import pytest

from track.profiles import read_simpack, reference_profiles
from vtcs.contact.geometry import ContactGeometry, TrackProfiles, WheelsetProfiles
from vtcs.cosim import WheelsetContactModel
from vtcs.cosim.steady_rolling import (FLANGE_ANGLE, SteadyRollingError, flange_onset, steady_rolling,
                                       wheel_models)

PROFILES = reference_profiles()
G, NU, MU = 82e9, 0.28, 0.3
MATERIAL = {"E": 2 * G * (1 + NU), "nu": NU, "mu": MU}
TRACK = {"gauge": 1.435, "inclination": 0.0, "flange_back": 1.360, "r0": 0.46, "flange_back_position": -0.070}
V, W, YAW_PER_Y = 2.0, 10e3, 2.4  # m/s, N per wheel, rad/m

# CONTACT, mbench_a22_left.inp: y [mm] -> (|roll| [mrad], |pitch velocity| [rad/s])
CONTACT_A22 = {1.0: (0.05049, 4.34657520), 3.0: (0.18030, 4.34515030), 5.0: (0.35540, 4.33536370),
               6.0: (0.62720, 4.32937180), 8.0: (8.60600, 4.25348570), 10.0: (11.26431, 4.24363750)}

# ~4 s in all (about 30 steady-rolling solutions of ~0.15 s each, numba cache warm): not marked slow


@pytest.fixture(scope="module")
def bench():
    wheel = read_simpack(PROFILES / "MBench_S1002_v3.prw")
    rail = read_simpack(PROFILES / "MBench_UIC60_v3.prr")  # canted 1:40 in the file
    model = WheelsetContactModel.build(wheel, wheel, rail, rail, **TRACK, **MATERIAL, table_grid=np.array([0.0, 1e-3]))
    return model, wheel_models(**MATERIAL)


@pytest.fixture(scope="module")
def sweep(bench):
    return {y: steady_rolling(*bench, y * 1e-3, YAW_PER_Y * y * 1e-3, V, W) for y in CONTACT_A22}


def _wheel_loads(state, side):
    """Vertical force and lateral force (track axes) on one wheel from its patches' N, Fy and angle."""
    sign = 1 if side == "left" else -1
    q = sum(p.normal_force * math.cos(p.contact_angle) + sign * p.Fy * math.sin(p.contact_angle)
            for p in state.wheel(side))
    fy = sum(p.Fy * math.cos(p.contact_angle) - sign * p.normal_force * math.sin(p.contact_angle)
             for p in state.wheel(side))
    return q, fy


def test_flange_contact_appears_between_4_5_and_6_5_mm(bench):
    # issue 3 section 8; CONTACT finds two patches on the flange-side wheel at 5 mm (user guide).
    # Measured: 4.76 mm (the flange-root patch, contact angle 0.29 rad, takes load from zero)
    onset = flange_onset(*bench, 4.5e-3, 6.5e-3, YAW_PER_Y, V, W, tol=2e-5)
    assert 4.5e-3 < onset < 6.5e-3


def test_wheel_loads_are_10_kN_and_normal_forces_positive(sweep):
    for state in sweep.values():
        assert state.residual < 1e-3
        assert abs(state.axle_moment) < 1e-3 * W * 0.46  # free rolling
        for w, side in enumerate(("left", "right")):
            patches = state.wheel(side)
            assert patches and all(p.normal_force > 0 for p in patches)
            q, _ = _wheel_loads(state, side)  # recomposed from the patches, independent of the solver
            assert q == pytest.approx(W, rel=0.01)
            assert q == pytest.approx(state.forces.column("Q")[w], rel=1e-9)
            assert sum(p.normal_force for p in patches) == pytest.approx(state.forces.column("normal_force")[w],
                                                                         rel=1e-9)


def test_patch_breakdown_equals_the_wheelset_kernel(sweep):
    # the per-slot evaluation (vtcs.contact.WheelContactModel) sums to the wheelset kernel's loads
    for state in sweep.values():
        assert sum(p.Fx for p in state.patches) == pytest.approx(state.forces.wheelset[0], rel=1e-9, abs=1e-6)
        fy = sum(_wheel_loads(state, side)[1] for side in ("left", "right"))
        assert fy == pytest.approx(state.forces.wheelset[1], rel=1e-9, abs=1e-6)


def test_roll_and_spin_agree_with_contact(sweep):
    # roll (geometry of the contact positions under 10 kN per wheel): measured within 0.6 % (1 mm),
    # <= 0.15 % elsewhere; spin: <= 0.006 % on the tread and flange root (y <= 6 mm), 0.6-1.0 % in
    # flange contact (8, 10 mm), where the longitudinal creep forces of strip-wise FASTSIM and of
    # CONTACT's exact theory differ
    for y, (roll, spin) in CONTACT_A22.items():
        state = sweep[y]
        assert state.roll * 1e3 == pytest.approx(roll, rel=0.01)
        assert state.spin == pytest.approx(spin, rel=5e-4 if y <= 6 else 0.015)


def test_contact_positions_against_contact(sweep):
    # CONTACT: two patches on the flange-side wheel at 5 mm; the flange flank takes over between
    # 6.0 and 6.5 mm (its roll jumps from 0.63 to 4.38 mrad). Ours: tread + flange root at 5 mm;
    # flange root (0.41 rad) at 6 mm, flange flank (0.95, 0.80 rad) at 8 and 10 mm
    five = [p.contact_angle for p in sweep[5.0].wheel("left")]
    assert len(five) == 2 and five[0] < FLANGE_ANGLE < five[1]
    assert max(p.contact_angle for p in sweep[6.0].wheel("left")) < 0.7
    for y in (8.0, 10.0):
        assert max(p.contact_angle for p in sweep[y].wheel("left")) > 0.7
        assert all(p.contact_angle < FLANGE_ANGLE for p in sweep[y].wheel("right"))


def test_forces_continuous_where_the_second_patch_appears(bench):
    # fine grid (0.01 mm) across the two-point threshold (4.76 mm): the flange-root patch comes in
    # with ~7 N. Measured steps: total normal force of the flange-side wheel <= 4.7 N (0.05 % of W),
    # lateral force of the wheelset 5.8 N across the threshold and <= 73 N per 0.01 mm afterwards,
    # as the new patch takes the load over (0.73 % of W). Tolerances: 0.1 % of W across the
    # threshold, 1 % of W per step anywhere on the grid
    ys = np.arange(4.70, 4.821, 0.01) * 1e-3
    states = [steady_rolling(*bench, y, YAW_PER_Y * y, V, W) for y in ys]
    n_patches = np.array([len(s.wheel("left")) for s in states])
    assert n_patches[0] == 1 and n_patches[-1] == 2 and np.all(np.diff(n_patches) >= 0)
    k = int(np.argmax(n_patches == 2))
    for values in (np.array([s.forces.column("normal_force")[0] for s in states]),
                   np.array([s.forces.wheelset[1] for s in states]),
                   np.array([s.forces.wheelset[0] for s in states]),
                   np.array([s.forces.column("Y")[0] for s in states])):
        steps = np.abs(np.diff(values))
        assert steps[k - 1] < 1e-3 * W
        assert steps.max() < 1e-2 * W


def test_flange_back_position_reaches_the_geometry():
    # defect fixed in WheelsetContactModel.build: the benchmark wheel file's innermost point is at
    # -69.61 mm, its flange back at -70 mm (CONTACT input FBPOS = -70); without the option the
    # wheels sat 0.39 mm further out and the flange came in ~0.4 mm later
    wheel = read_simpack(PROFILES / "MBench_S1002_v3.prw")
    rail = read_simpack(PROFILES / "MBench_UIC60_v3.prr")
    assert wheel.y.min() == pytest.approx(-0.06961, abs=1e-5)
    model = WheelsetContactModel.build(wheel, wheel, rail, rail, **TRACK, **MATERIAL, table_grid=np.array([0.0, 1e-3]))
    ref = ContactGeometry(WheelsetProfiles(wheel, wheel, 0.46, 1.360, flange_back=-0.070),
                          TrackProfiles(rail, rail, 1.435, 0.0), gap_tolerance=1e-3)
    got, want = model.geometry.solve(6e-3, 14.4e-3), ref.solve(6e-3, 14.4e-3)
    assert got.roll == pytest.approx(want.roll, rel=1e-12)
    assert got.left.contacts[0].y_wheel == pytest.approx(want.left.contacts[0].y_wheel, abs=1e-12)


def test_bad_input(bench):
    with pytest.raises(SteadyRollingError, match="V"):
        steady_rolling(*bench, 1e-3, 2.4e-3, 0.0, W)
    with pytest.raises(SteadyRollingError, match="y"):
        steady_rolling(*bench, 5.0, 0.0, V, W)  # millimetres given as metres
    with pytest.raises(SteadyRollingError, match="does not contain"):
        flange_onset(*bench, 1e-3, 2e-3, YAW_PER_Y, V, W)
