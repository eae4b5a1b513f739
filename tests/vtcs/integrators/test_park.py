"""Park's stiffly-stable method: order, spectral radius, start-up, nonlinear forces.

Sources: Park, J. Appl. Mech. 42 (1975) 464-470; docs/theory/integrators.md
(spectral radius 0.98 at omega*dt = 1, 0.43 at omega*dt = 10).
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vtcs.integrators import SecondOrderSystem, get_integrator
from vtcs.integrators.park import amplification_matrix


def oscillator(omega, zeta, force=None):
    f = force or (lambda t, x, v: np.zeros(1))
    return SecondOrderSystem(np.eye(1), np.array([[2 * zeta * omega]]), np.array([[omega**2]]), f)


def test_registered_and_unconditionally_stable():
    cls = get_integrator("park")
    assert not cls.explicit and cls.order == 2
    assert cls(1e-4).stability_limit(1e6, 0.0) == np.inf


@pytest.mark.parametrize("omega_dt, rho", [(1.0, 0.98), (10.0, 0.43)])
def test_spectral_radius_matches_field_notes(omega_dt, rho):
    radius = np.max(np.abs(np.linalg.eigvals(amplification_matrix(omega_dt))))
    assert radius == pytest.approx(rho, abs=0.005)  # field notes quote 2 digits


def test_spectral_radius_below_one_and_decaying_at_high_frequency():
    radii = [np.max(np.abs(np.linalg.eigvals(amplification_matrix(w)))) for w in np.logspace(-2, 4, 40)]
    assert max(radii) <= 1.0 + 1e-12
    assert radii[-1] < 0.05


def test_amplification_matrix_is_the_step():
    omega, zeta, dt = 300.0, 0.03, 2e-3
    s = get_integrator("park")(dt).stepper(oscillator(omega, zeta), np.array([1.0]), np.array([5.0]))
    for _ in range(3):
        s.step()
    old = np.array([*[x[0] for x in s._xh], *[v[0] * dt for v in s._vh]])
    s.step()
    new = np.array([*[x[0] for x in s._xh], *[v[0] * dt for v in s._vh]])
    np.testing.assert_allclose(amplification_matrix(omega * dt, zeta) @ old, new, rtol=1e-10, atol=1e-14)


def test_second_order_from_log_log_slope():
    omega, zeta, t_end = 2 * np.pi, 0.05, 1.0
    wd = omega * np.sqrt(1 - zeta**2)
    steps, errors = [2e-3 / 2**k for k in range(4)], []
    for dt in steps:
        h = get_integrator("park")(dt).integrate(oscillator(omega, zeta), [1.0], [0.0], round(t_end / dt))
        exact = np.exp(-zeta * omega * h.t) * (np.cos(wd * h.t) + zeta * omega / wd * np.sin(wd * h.t))
        errors.append(np.max(np.abs(h.x[:, 0] - exact)))
    slope = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert abs(slope - 2.0) < 0.1


def test_nonlinear_force_by_fixed_point_matches_reference():
    """Hardening spring in f: compare with a tight Runge-Kutta reference."""
    omega, eps = 20.0, 2e4
    force = lambda t, x, v: np.array([-eps * x[0] ** 3 + 5.0 * np.sin(7.0 * t)])
    sysm = oscillator(omega, 0.02, force)
    dt, n = 1e-4, 5000
    h = get_integrator("park")(dt).integrate(sysm, [0.05], [0.0], n)
    rhs = lambda t, y: [y[1], -omega**2 * y[0] - 2 * 0.02 * omega * y[1] - eps * y[0] ** 3 + 5 * np.sin(7 * t)]
    ref = solve_ivp(rhs, (0, n * dt), [0.05, 0.0], t_eval=h.t, rtol=1e-11, atol=1e-13, method="DOP853")
    assert np.max(np.abs(h.x[:, 0] - ref.y[0])) < 1e-3 * 0.05  # 0.1 % of the amplitude at dt = 1e-4 s


def test_stiff_mode_is_damped_not_amplified():
    h = get_integrator("park")(1e-3).integrate(oscillator(1e6, 0.0), [1.0], [0.0], 50)
    assert abs(h.x[-1, 0]) < 1e-3


def test_nonconvergence_raises():
    force = lambda t, x, v: np.array([-1e12 * x[0]])  # stiffness hidden in f far above c0^2/dt^2
    with pytest.raises(RuntimeError, match="did not converge"):
        get_integrator("park")(1e-2, max_iter=5).integrate(oscillator(1.0, 0.0, force), [1.0], [0.0], 3)
