"""The flow ``z(z0, T, p)`` of ``dz/dt = f(t, z, p)`` with its sensitivities: the monodromy
matrix ``dz(T)/dz0`` and ``dz(T)/dp`` (Seydel 2010, Sec. 7.1; Kuznetsov 2004, Sec. 10.3).

Two ways, same result object:

- ``"variational"``: z, the n x n sensitivity ``Phi`` and ``psi = dz/dp`` integrated together,
  ``Phi' = J Phi``, ``psi' = J psi + f_p``, ``Phi(0) = I``, ``psi(0) = 0``, with the same
  error control on all (one integration of n + n^2 + n states);
- ``"finite_difference"``: n + 1 extra integrations from perturbed initial states / parameter.

``J`` and ``f_p`` come from the user's ``jac`` / ``dfdp`` when given, else forward differences.
With forward differences the sensitivity right-hand side carries noise of ~1e-8 (relative),
which an error estimator with ``rtol = 1e-10`` would chase with ever smaller steps; so by default
the sensitivities enter the step-size control with the looser absolute tolerance
``sensitivity_atol`` (1e-6; they are O(1) at the start). Leaving them out entirely (the
``errconS = false`` choice of CVODES, Hindmarsh et al. 2005) fails when ``z`` itself is trivial
(an orbit at an equilibrium, a linear system): the steps then grow without bound.
``sensitivity_error_control = True`` controls them with ``atol`` like ``z`` (for an analytic
``jac``).
The integrator is ``scipy.integrate.solve_ivp`` (default DOP853, ``rtol = 1e-10``,
``atol = 1e-12``): an error-controlled high-order method whose tolerance bounds the error of the
monodromy matrix as well, which a fixed-step scheme of our own would not.

Every integration has a budget (``max_rhs_calls``, ``max_seconds``): a trajectory that turns stiff
or explodes (the step size collapses) is stopped with :class:`~vtcs.stability.rhs.RhsError` naming
the time reached, and the caller (a Newton correction of the shooting) rejects the step instead of
integrating on for ever.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from ..rhs import FD_STEP, RhsError, fd_jacobian, fd_parameter_derivative

__all__ = ["MONODROMY_METHODS", "Flow", "FlowSettings", "end_state", "flow"]

MONODROMY_METHODS = ("variational", "finite_difference")


@dataclass(frozen=True)
class FlowSettings:
    """Integration settings of the shooting.

    Attributes
    ----------
    method : str
        ``solve_ivp`` method (``"DOP853"``, ``"RK45"``, ``"Radau"``, ...).
    rtol, atol : float
        Integration tolerances.
    monodromy : {"variational", "finite_difference"}
        How the sensitivities are computed.
    samples : int
        Points per period stored for amplitudes (extrema refined by parabolas).
    jac : callable or None
        ``jac(t, z, p) -> (n, n)`` analytic Jacobian; finite differences when None.
    dfdp : callable or None
        ``dfdp(t, z, p) -> (n,)``; finite differences when None.
    sensitivity_error_control : bool
        Control the sensitivities' error with ``atol`` like ``z`` ("variational" only).
    sensitivity_atol : float
        Otherwise, their absolute tolerance.
    max_rhs_calls : int
        Budget of right-hand-side calls of one integration (of the augmented system).
    max_seconds : float
        Budget of wall time of one integration [s].
    """

    method: str = "DOP853"
    rtol: float = 1e-10
    atol: float = 1e-12
    monodromy: str = "variational"
    samples: int = 128
    jac: Callable | None = None
    dfdp: Callable | None = None
    sensitivity_error_control: bool = False
    sensitivity_atol: float = 1e-6
    max_rhs_calls: int = 2_000_000
    max_seconds: float = 300.0

    def __post_init__(self):
        if not (self.max_rhs_calls >= 100 and 0 < self.max_seconds < float("inf")):
            raise ValueError(f"max_rhs_calls = {self.max_rhs_calls}, max_seconds = {self.max_seconds}: expected "
                             ">= 100 calls and a finite time > 0")
        if self.monodromy not in MONODROMY_METHODS:
            raise ValueError(f"monodromy = {self.monodromy!r}: expected one of {MONODROMY_METHODS}")
        if self.samples < 8:
            raise ValueError(f"samples = {self.samples}: expected >= 8 points per period")
        if not (0 < self.rtol < 1 and self.atol > 0):
            raise ValueError(f"rtol = {self.rtol}, atol = {self.atol}: expected 0 < rtol < 1, atol > 0")


@dataclass(frozen=True)
class Flow:
    """The flow over ``[0, T]`` from ``z0`` at parameter ``p``.

    Attributes
    ----------
    z_end : ndarray (n,)
        ``z(T)``.
    monodromy : ndarray (n, n)
        ``dz(T)/dz0``.
    dz_dp : ndarray (n,)
        ``dz(T)/dp``.
    f_end, f_start : ndarray (n,)
        ``f(T, z(T), p)`` and ``f(0, z0, p)``.
    samples : ndarray (samples, n)
        ``z`` at equally spaced times on ``[0, T)``.
    nfev : int
        Right-hand-side evaluations of the integrator (augmented system for "variational").
    segments : tuple of Flow
        Multiple shooting: the flows of the segments this one composes (empty otherwise).
    """

    z_end: np.ndarray
    monodromy: np.ndarray
    dz_dp: np.ndarray
    f_end: np.ndarray
    f_start: np.ndarray
    samples: np.ndarray
    nfev: int = field(default=0)
    segments: tuple = ()


class _OverBudget(Exception):
    """An integration used up its budget (raised inside solve_ivp's loop, caught around it)."""


def _integrate(fun, y0, T, settings, t_eval, atol=None, t0=0.0):
    calls, start, reached = 0, time.perf_counter(), [t0]

    def guarded(t, y):
        nonlocal calls
        calls += 1
        reached[0] = t
        if calls > settings.max_rhs_calls:
            raise _OverBudget(f"{calls - 1} right-hand-side calls (max_rhs_calls)")
        if time.perf_counter() - start > settings.max_seconds:
            raise _OverBudget(f"{settings.max_seconds:g} s (max_seconds)")
        return fun(t, y)

    try:
        sol = solve_ivp(guarded, (t0, t0 + T), y0, method=settings.method, rtol=settings.rtol,
                        atol=settings.atol if atol is None else atol, t_eval=t_eval)
    except _OverBudget as exc:
        raise RhsError(f"integration over [{t0:.6g}, {t0 + T:.6g}] stopped at t = {reached[0]:.6g} after {exc}: the "
                       f"trajectory is stiff or exploding there") from None
    if sol.status != 0:
        raise RhsError(f"integration over [{t0:.6g}, {t0 + T:.6g}] failed: {sol.message}")
    return sol


def _variational(f, z0, T, p, settings, t_eval, t0):
    n = z0.size
    jac = settings.jac
    dfdp = settings.dfdp

    def aug(t, y):
        z = y[:n]
        fz = f(t, z, p)
        J = np.asarray(jac(t, z, p), dtype=float) if jac is not None else fd_jacobian(f, t, z, p, fz)
        fp = np.asarray(dfdp(t, z, p), dtype=float) if dfdp is not None else fd_parameter_derivative(f, t, z, p, fz)
        phi = y[n:n + n * n].reshape(n, n)
        psi = y[n + n * n:]
        return np.concatenate([fz, (J @ phi).ravel(), J @ psi + fp])

    y0 = np.concatenate([z0, np.eye(n).ravel(), np.zeros(n)])
    atol = np.full(y0.size, settings.atol)
    if not settings.sensitivity_error_control:
        atol[n:] = settings.sensitivity_atol
    sol = _integrate(aug, y0, T, settings, t_eval, atol, t0)
    y = sol.y[:, -1]
    return y[:n], y[n:n + n * n].reshape(n, n), y[n + n * n:], sol.y[:n, :-1].T, sol.nfev


def _finite_difference(f, z0, T, p, settings, t_eval, t0):
    n = z0.size
    base = _integrate(lambda t, z: f(t, z, p), z0, T, settings, t_eval, None, t0)
    z_end = base.y[:, -1]
    # the step must dominate the integration error: sqrt of the tolerance
    h = np.sqrt(max(settings.rtol, FD_STEP ** 2)) * np.maximum(1.0, np.abs(z0))
    mono = np.empty((n, n))
    nfev = base.nfev
    for j in range(n):
        zj = z0.copy()
        zj[j] += h[j]
        sol = _integrate(lambda t, z: f(t, z, p), zj, T, settings, None, None, t0)
        mono[:, j] = (sol.y[:, -1] - z_end) / h[j]
        nfev += sol.nfev
    hp = np.sqrt(max(settings.rtol, FD_STEP ** 2)) * max(1.0, abs(p))
    sol = _integrate(lambda t, z: f(t, z, p + hp), z0, T, settings, None, None, t0)
    nfev += sol.nfev
    return z_end, mono, (sol.y[:, -1] - z_end) / hp, base.y[:, :-1].T, nfev


def flow(f, z0: np.ndarray, T: float, p: float, settings: FlowSettings, t0: float = 0.0) -> Flow:
    """Integrate ``f`` (a checked rhs) from ``z0`` over ``[t0, t0 + T]`` with sensitivities.

    Parameters
    ----------
    f : callable
        ``f(t, z, p)``, already wrapped by :func:`vtcs.stability.rhs.checked_rhs`.
    z0 : ndarray (n,)
        Initial state.
    T : float
        Integration time (the period) [time unit of ``f``], > 0.
    p : float
        Parameter value.
    settings : FlowSettings
    t0 : float
        Start time (non-autonomous systems; segments of multiple shooting).

    Returns
    -------
    Flow
    """
    if not (np.isfinite(T) and T > 0):
        raise RhsError(f"period T = {T}: expected a finite value > 0")
    t_eval = np.linspace(t0, t0 + T, settings.samples + 1)
    run = _variational if settings.monodromy == "variational" else _finite_difference
    z_end, mono, dz_dp, samples, nfev = run(f, np.asarray(z0, dtype=float), T, p, settings, t_eval, t0)
    return Flow(z_end, mono, dz_dp, f(t0 + T, z_end, p), f(t0, z0, p), samples, nfev)


def end_state(f, z0: np.ndarray, T: float, p: float, settings: FlowSettings, t0: float = 0.0) -> np.ndarray:
    """``z(t0 + T)`` alone, without sensitivities (the residual of a chord-Newton step)."""
    if not (np.isfinite(T) and T > 0):
        raise RhsError(f"period T = {T}: expected a finite value > 0")
    return _integrate(lambda t, z: f(t, z, p), np.asarray(z0, dtype=float), T, settings, None, None, t0).y[:, -1]
