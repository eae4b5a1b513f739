"""Zhai's explicit method: order, stability limit, start-up, no weak instability.

Sources: Zhai, IJNME 39 (1996) 4199-4214 (scheme, psi = phi = 1/2, stability
limit omega*dt = 2 undamped); docs/theory/integrators.md "Numerics and
integrators" (damped limits 1.92 / 1.81 / 1.64 at zeta 0.02 / 0.05 / 0.10).
"""

import numpy as np
import pytest
import scipy.sparse as sp

from vtcs.integrators import SecondOrderSystem, get_integrator


def oscillator(omega, zeta, force=None):
    f = force or (lambda t, x, v: np.zeros(1))
    return SecondOrderSystem(np.eye(1), np.array([[2 * zeta * omega]]), np.array([[omega**2]]), f)


def exact_free(t, omega, zeta, x0=1.0):
    wd = omega * np.sqrt(1 - zeta**2)
    return np.exp(-zeta * omega * t) * x0 * (np.cos(wd * t) + zeta * omega / wd * np.sin(wd * t))


def test_registered():
    cls = get_integrator("zhai")
    assert cls.explicit and cls.order == 2


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_second_order_from_log_log_slope(zeta):
    omega, t_end = 2 * np.pi, 1.0
    errors, steps = [], [1e-2 / 2**k for k in range(4)]
    for dt in steps:
        n = round(t_end / dt)
        h = get_integrator("zhai")(dt).integrate(oscillator(omega, zeta), [1.0], [0.0], n)
        errors.append(np.max(np.abs(h.x[:, 0] - exact_free(h.t, omega, zeta))))
    slope = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert abs(slope - 2.0) < 0.1  # theory: second order (Zhai 1996); tolerance per CONVENTIONS 9


@pytest.mark.parametrize("zeta, limit", [(0.0, 2.0), (0.02, 1.92), (0.05, 1.81), (0.10, 1.64)])
def test_stability_limit_matches_field_notes(zeta, limit):
    omega = 1000.0
    dt_max = get_integrator("zhai")(1e-4).stability_limit(omega, zeta)
    assert omega * dt_max == pytest.approx(limit, abs=0.006)  # field notes quote 3 digits


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.10])
def test_time_domain_confirms_limit(zeta):
    omega = 1000.0
    limit = get_integrator("zhai")(1e-4).stability_limit(omega, zeta)
    below = get_integrator("zhai")(0.995 * limit).integrate(oscillator(omega, zeta), [1.0], [0.0], 3000)
    above = get_integrator("zhai")(1.02 * limit).integrate(oscillator(omega, zeta), [1.0], [0.0], 300)
    assert np.max(np.abs(below.x[-300:])) < 2.0
    assert np.max(np.abs(above.x[-30:])) > 1e3


def test_amplification_matrix_is_the_step():
    """The matrix used for the limit reproduces the stepper (after start-up)."""
    omega, zeta, dt = 700.0, 0.07, 1e-3
    integ = get_integrator("zhai")(dt)
    s = integ.stepper(oscillator(omega, zeta), np.array([0.3]), np.array([-20.0]))
    s.step()
    s.step()
    state = np.array([s.x[0], s.v[0] * dt, s.a[0] * dt**2, s.a_prev[0] * dt**2])
    s.step()
    new = np.array([s.x[0], s.v[0] * dt, s.a[0] * dt**2, s.a_prev[0] * dt**2])
    np.testing.assert_allclose(integ.amplification_matrix(omega, zeta) @ state, new, rtol=1e-12, atol=1e-15)


def test_pure_scheme_is_not_weakly_unstable():
    """Field notes: the predictor-corrector 'Zhai' grows x375 in 2000 steps at omega*dt = 0.5."""
    omega = 500.0
    h = get_integrator("zhai")(0.5 / omega).integrate(oscillator(omega, 0.0), [1.0], [0.0], 2000)
    assert np.max(np.abs(h.x)) < 1.05


def test_start_up_step_uses_psi_phi_zero():
    dt, a0 = 0.1, -4.0
    s = get_integrator("zhai")(dt).stepper(oscillator(2.0, 0.0), np.array([1.0]), np.array([0.5]))
    assert s.a[0] == pytest.approx(a0)
    s.step()
    assert s.x[0] == pytest.approx(1.0 + 0.5 * dt + 0.5 * a0 * dt**2)
    assert s.v[0] == pytest.approx(0.5 + a0 * dt)


def test_sparse_and_forced_system_matches_dense():
    k = np.array([[2.0, -1.0], [-1.0, 2.0]]) * 1e4
    force = lambda t, x, v: np.array([np.sin(30 * t), 0.0])
    dense = SecondOrderSystem(np.eye(2), 0.01 * k, k, force)
    sparse = SecondOrderSystem(sp.identity(2, format="csr"), sp.csr_matrix(0.01 * k), sp.csr_matrix(k), force)
    integ = get_integrator("zhai")(1e-3)
    a = integ.integrate(dense, [0, 0], [0, 0], 200)
    b = integ.integrate(sparse, [0, 0], [0, 0], 200)
    np.testing.assert_allclose(a.x, b.x, rtol=1e-12, atol=1e-18)


def test_bad_parameters_are_refused():
    with pytest.raises(ValueError, match="psi"):
        get_integrator("zhai")(1e-4, psi=-0.1)
    with pytest.raises(ValueError, match="omega"):
        get_integrator("zhai")(1e-4).stability_limit(0.0)
