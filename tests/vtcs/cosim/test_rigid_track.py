"""Time domain on rigid track with linear contact against the eigen-analysis, and the
numba Park loop against the reference Park stepper (issue 6, section 8)."""

import h5py
import numpy as np
import pytest

import vtcs
from vtcs.cosim.rigid_track import simulate_rigid_track
from vtcs.errors import DivergenceError


@pytest.fixture(scope="module")
def car():
    return vtcs.load_vehicle("railhunt17")


@pytest.fixture(scope="module")
def sbp(car):
    return vtcs.stability.critical_speed(car, (10 / 3.6, 500 / 3.6), tol=1e-3).speed


def unstable_mode_start(car, speed, amplitude=1e-3):
    """Initial state on the least-damped eigenvector, so the run shows that mode alone."""
    _, lam, vec = vtcs.stability.growth_rate(car, speed)
    n = car.n_dof
    z = np.real(vec / vec[:n][np.argmax(np.abs(vec[:n]))]) * amplitude
    return z[:n], z[n:2 * n], z[2 * n:], lam


def envelope_growth(t, y):
    """Growth rate [1/s] from a log-linear fit to the peaks of |y|."""
    peaks = [i for i in range(1, len(y) - 1) if abs(y[i]) >= abs(y[i - 1]) and abs(y[i]) > abs(y[i + 1])]
    return np.polyfit(t[peaks], np.log(np.abs(y[peaks])), 1)[0]


@pytest.mark.slow
@pytest.mark.parametrize("factor", [0.98, 1.02])
def test_perturbation_decays_below_and_grows_above_the_sbp(car, sbp, factor):
    """2 % below the eigen-analysis SBP the motion decays, 2 % above it grows (issue 6, sec. 8)."""
    speed = factor * sbp
    x0, v0, s0, lam = unstable_mode_start(car, speed)
    res = simulate_rigid_track(car, speed, 6.0, dt=1e-4, x0=x0, v0=v0, s0=s0)
    y = res["wheelset1/cg/y"]
    rate = envelope_growth(res.time, y)
    assert np.sign(rate) == np.sign(factor - 1.0)
    # the envelope follows Re(lambda) of that mode: within 2 % of the rate or 0.005 1/s
    assert rate == pytest.approx(lam.real, rel=0.02, abs=0.005)


def test_numba_park_loop_matches_an_accurate_reference(car):
    """The numba Park loop (with the implicit series-damper states) against scipy's RK45 at
    rtol 1e-10 on the same linear first-order system z' = A z."""
    v = car.with_parameters(**{"yaw_damper.k_series": 1e7})
    speed, dt, steps = 40.0, 1e-4, 2000
    x0, v0, s0, _ = unstable_mode_start(v, speed)
    res = simulate_rigid_track(v, speed, steps * dt, dt=dt, x0=x0, v0=v0, s0=s0, output_dt=dt)
    # reference: the first-order system z' = A z integrated by scipy at tight tolerance
    from scipy.integrate import solve_ivp

    A = v.linear_system(speed).A
    z0 = np.concatenate([x0, v0, s0])
    ref = solve_ivp(lambda t, z: A @ z, (0, steps * dt), z0, t_eval=res.time, rtol=1e-10, atol=1e-14)
    y_ref = ref.y[v.dof_names.index("wheelset1.y")]
    y = res["wheelset1/cg/y"]
    # second-order method at dt = 1e-4 on a ~5 Hz motion: 0.2 % of the amplitude
    np.testing.assert_allclose(y, y_ref, atol=2e-3 * np.abs(y_ref).max())


def test_park_loop_converges_at_second_order(car):
    """Halving dt divides the error against the reference by ~4 (log-log slope 2 +- 0.2)."""
    from scipy.integrate import solve_ivp

    speed, T = 40.0, 0.2
    x0, v0, s0, _ = unstable_mode_start(car, speed)
    A = car.linear_system(speed).A
    z0 = np.concatenate([x0, v0, s0])
    i = car.dof_names.index("wheelset1.y")
    errors = []
    for dt in (4e-4, 2e-4, 1e-4):
        res = simulate_rigid_track(car, speed, T, dt=dt, x0=x0, v0=v0, s0=s0, output_dt=dt)
        ref = solve_ivp(lambda t, z: A @ z, (0, T), z0, t_eval=res.time, rtol=1e-12, atol=1e-15, method="DOP853")
        errors.append(np.max(np.abs(res["wheelset1/cg/y"] - ref.y[i])))
    slope = np.polyfit(np.log([4e-4, 2e-4, 1e-4]), np.log(errors), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.2)


def test_divergence_stops_with_time_body_and_quantity_and_keeps_the_file(car, tmp_path):
    speed = 140.0   # far above the SBP: the motion grows exponentially
    x0, v0, s0, _ = unstable_mode_start(car, speed, 1e-3)
    path = tmp_path / "run.h5"
    with pytest.raises(DivergenceError, match=r"diverged at t = .* s: \w+ \w+ .*exceeds the limit") as info:
        simulate_rigid_track(car, speed, 30.0, dt=1e-4, x0=x0, v0=v0, s0=s0, path=path, limit=0.01)
    assert str(path) in str(info.value)
    with h5py.File(path) as h5:
        assert h5.attrs["status"] == "diverged"
        assert h5["time"].shape[0] > 100
        assert h5["channels/wheelset1/cg/y"].attrs["units"] == "m"
        # issue 19: the last row is the state that diverged, at its time (it was zeros before)
        t_div = float(str(info.value).split("diverged at t = ", 1)[1].split(" s", 1)[0])
        time = h5["time"][()]
        assert time[-1] == pytest.approx(t_div, abs=5e-5) and np.all(np.diff(time) > 0)
        body, q, _, value = str(info.value).split(" s: ", 1)[1].split()[:4]     # "<body> <dof> = <value>"
        assert h5[f"channels/{body}/cg/{q}"][-1] == pytest.approx(float(value), rel=1e-3)
        assert abs(float(value)) > 0.01
