"""Pseudo-arclength continuation of periodic orbits in one parameter (Keller 1977; Seydel 2010,
Sec. 4.5; Kuznetsov 2004, Sec. 10.2.1), with step-size control and special-point location."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from ...errors import StabilityError
from ..rhs import RhsError, checked_rhs
from .branch import BranchPoint, PeriodicBranch
from .flow import FlowSettings
from .shooting import ShootingProblem
from .special_points import crossings, locate

__all__ = ["ContinuationError", "StepControl", "follow_periodic_orbits"]


class ContinuationError(StabilityError):
    """A branch cannot start, or the input of a continuation is invalid."""


@dataclass(frozen=True)
class StepControl:
    """Arclength step control.

    Attributes
    ----------
    initial, minimum, maximum : float
        Steps in the Euclidean norm of ``(z0, [T,] p)``.
    grow, shrink : float
        Factor after a corrector of at most ``fast`` iterations / on a failure.
    fast : int
        Corrector iterations counted as easy.
    max_turn : float
        Largest angle between consecutive tangents [rad]; a larger turn rejects the step
        (it would risk jumping to another branch).
    max_seconds : float
        Wall-time budget of the whole branch [s]: past it the branch ends (``completed = False``)
        with the points found so far and a reason naming where it stopped.
    """

    initial: float = 0.01
    minimum: float = 1e-6
    maximum: float = 0.1
    grow: float = 1.5
    shrink: float = 0.5
    fast: int = 3
    max_turn: float = 0.5
    max_seconds: float = 7200.0

    def __post_init__(self):
        if not 0 < self.max_seconds < float("inf"):
            raise ContinuationError(f"max_seconds = {self.max_seconds}: expected a finite time > 0")
        if not (0 < self.minimum <= self.initial <= self.maximum):
            raise ContinuationError(f"steps minimum = {self.minimum}, initial = {self.initial}, maximum = "
                                    f"{self.maximum}: expected 0 < minimum <= initial <= maximum")
        if not (self.grow > 1 and 0 < self.shrink < 1):
            raise ContinuationError(f"grow = {self.grow}, shrink = {self.shrink}: expected grow > 1, 0 < shrink < 1")


def _validate(z0, period, parameter, parameter_range):
    z0 = np.asarray(z0, dtype=float)
    if z0.ndim != 1 or z0.size == 0 or not np.all(np.isfinite(z0)):
        raise ContinuationError(f"z0 = {z0!r}: expected a finite 1-D state vector")
    if not (np.isfinite(period) and period > 0):
        raise ContinuationError(f"period = {period}: expected a finite value > 0")
    lo, hi = (float(v) for v in parameter_range)
    if not lo < hi:
        raise ContinuationError(f"parameter_range = ({lo}, {hi}) is reversed or empty: expected (low, high) "
                                "with low < high; choose the direction with `direction`")
    if not lo <= parameter <= hi:
        raise ContinuationError(f"parameter = {parameter} is outside parameter_range = ({lo}, {hi})")
    return z0, lo, hi


def _start(problem: ShootingProblem, x0: np.ndarray, start_tangent, direction: int, sp: float):
    """First converged point and its tangent; a ContinuationError with the residual otherwise
    (``sp``: parameter scale, for the message)."""
    z0, _, p = problem.split(x0)
    if start_tangent is not None:
        start_tangent = problem.expand_tangent(x0, start_tangent)
    f_ref = problem.f(0.0, z0, p)
    if start_tangent is None:
        c = np.zeros(problem.size)
        c[-1] = 1.0
        orient = direction * c
        what = f"at fixed parameter {sp * p:.8g}"
    else:
        c = orient = np.asarray(start_tangent, dtype=float) / np.linalg.norm(start_tangent)
        what = "along the start tangent"
    corr = problem.correct(x0, c, f_ref, z0)
    if not corr.converged:
        raise ContinuationError(f"the branch cannot start: Newton {what} from the initial guess failed "
                                f"({corr.message}; residual {corr.residual:.3e} after {corr.iterations} steps)")
    z_ref = problem.split(corr.x)[0]
    t = problem.tangent(corr.x, corr.flow, corr.flow.f_start, z_ref, orient)
    return BranchPoint.from_flow(problem, corr.x, corr.flow, t, corr.iterations)


def _end_point(problem: ShootingProblem, a: BranchPoint, x_out: np.ndarray, bound: float, f_ref):
    """The orbit at the range boundary ``bound``, between ``a`` and an overshooting solution."""
    xa = a.unknowns
    w = (bound - a.parameter) / (x_out[-1] - a.parameter)
    c = np.zeros(problem.size)
    c[-1] = 1.0
    corr = problem.correct(xa + w * (x_out - xa), c, f_ref, a.z0)
    if not corr.converged:
        return None
    t = problem.tangent(corr.x, corr.flow, f_ref, a.z0, a.tangent)
    return BranchPoint.from_flow(problem, corr.x, corr.flow, t, corr.iterations)


def follow_periodic_orbits(rhs: Callable, z0, period: float, parameter: float, parameter_range, *,
                           autonomous: bool = True, direction: int = 1,
                           step: StepControl | None = None, settings: FlowSettings | None = None,
                           max_points: int = 400, tol: float = 1e-9, max_iter: int = 10,
                           min_amplitude: float = 1e-6, max_period: float = np.inf,
                           start_tangent=None, chord: bool = True, segments: int = 1, state_scale=None,
                           parameter_scale: float = 1.0, parameter_name: str = "p",
                           state_names: tuple[str, ...] = ()) -> PeriodicBranch:
    """Follow a branch of periodic orbits of ``dz/dt = rhs(t, z, p)`` in the parameter ``p``.

    Single or multiple shooting (:mod:`.shooting`) corrects each orbit, pseudo-arclength continuation
    (:mod:`.arclength`) predicts the next, Floquet multipliers (:mod:`.floquet`) give stability,
    and folds, period doublings and tori are detected and located (:mod:`.special_points`).

    Parameters
    ----------
    rhs : callable
        ``rhs(t, z, p) -> dz/dt`` (numpy arrays; may be a numba function). Autonomous: ``t``
        unused. Forced (``autonomous=False``): ``period``-periodic in ``t``.
    z0 : array_like (n,)
        A point on (or near) the orbit at ``parameter``.
    period : float
        Its period (autonomous: initial guess; forced: the forcing period, fixed).
    parameter : float
        Parameter value of the first orbit.
    parameter_range : (float, float)
        ``(low, high)``; the branch stops when it leaves it.
    autonomous : bool
        See ``rhs``.
    direction : {+1, -1}
        Initial direction in the parameter (ignored with ``start_tangent``).
    step : StepControl, optional
    settings : FlowSettings, optional
        Integrator, tolerances, monodromy method, analytic Jacobians.
    max_points : int
        Most points on the branch.
    tol : float
        Newton tolerance (see :class:`ShootingProblem`).
    max_iter : int
        Newton steps per correction.
    min_amplitude : float
        Autonomous only: the branch ends (completed) when the largest coordinate amplitude drops
        below it: the orbit has shrunk into the equilibrium at a Hopf point. It also ends when
        the (scaled) amplitude decreases and is below the arclength step, so that the next step
        could pass through the equilibrium; the reason then gives the Hopf parameter from a
        linear extrapolation of the amplitude squared.
    max_period : float
        The branch ends when the period exceeds it (approach to a homoclinic orbit).
    start_tangent : array_like, optional
        Start with an arclength corrector along this direction of ``(z0, [T,] p)`` instead of a
        solve at fixed parameter (used from a Hopf point, :func:`follow_from_hopf`).
    segments : int
        Shooting segments: 1 single shooting, more for strongly unstable orbits (multiple
        shooting; each segment state is an unknown).
    chord : bool
        Correct with chord steps (Jacobian of the previous point, residuals without
        sensitivities) before full Newton; False: full Newton only.
    state_scale : array_like (n,), optional
        Typical size of each state (e.g. 1e-3 for metres of wheelset displacement) and
    parameter_scale : float
        of the parameter (e.g. 10 for a speed in m/s). The continuation runs in the scaled
        unknowns ``z / state_scale``, ``p / parameter_scale``: the arclength norm, the step
        sizes and the Newton tolerance refer to them. Results are in physical units (tangents
        stay scaled).
    parameter_name : str
    state_names : tuple of str

    Returns
    -------
    PeriodicBranch
        Never raises after the first point: a branch that cannot be continued is returned with
        ``completed = False`` and ``reason`` naming the failure and the residual.

    Raises
    ------
    ContinuationError
        Bad input, or the first orbit cannot be converged (message with the residual).
    RhsError
        ``rhs`` returned a wrong shape or a non-finite value (message names the state index).
    """
    z0, lo, hi = _validate(z0, period, parameter, parameter_range)
    if direction not in (1, -1):
        raise ContinuationError(f"direction = {direction}: expected +1 or -1")
    step = step or StepControl()
    S = np.ones(z0.size) if state_scale is None else np.asarray(state_scale, dtype=float)
    sp = float(parameter_scale)
    if S.shape != z0.shape or not np.all(S > 0) or not sp > 0:
        raise ContinuationError(f"state_scale (shape {S.shape}) and parameter_scale = {sp}: expected {z0.shape} "
                                "positive values and a positive scale")
    if not (isinstance(segments, int) and segments >= 1):
        raise ContinuationError(f"segments = {segments!r}: expected an integer >= 1")
    problem = ShootingProblem(_scaled_rhs(checked_rhs(rhs, z0.size), S, sp), z0.size, autonomous, float(period),
                              _scaled_settings(settings or FlowSettings(), S, sp), tol, max_iter, segments)
    lo, hi = lo / sp, hi / sp
    if start_tangent is not None:
        start_tangent = np.asarray(start_tangent, dtype=float) / np.concatenate([S, [1.0, sp] if autonomous else [sp]])
    try:
        x0 = problem.initial(z0 / S, float(period), float(parameter) / sp)
    except RhsError as exc:
        raise ContinuationError(f"the branch cannot start: integrating the initial guess failed: {exc}") from exc
    first = _start(problem, x0, start_tangent, direction, sp)
    points, special = [first], []
    h, reason, completed = step.initial, f"reached max_points = {max_points}", True
    jac = None          # Jacobian at the last accepted point, for chord steps
    hopf_end = np.nan
    started = time.perf_counter()
    while len(points) < max_points:
        a = points[-1]
        if time.perf_counter() - started > step.max_seconds:
            reason = (f"stopped after {time.perf_counter() - started:.0f} s (max_seconds = {step.max_seconds:g}) at "
                      f"{parameter_name} = {sp * a.parameter:.8g}, {len(points)} points")
            completed = False
            break
        xa = a.unknowns
        f_ref = problem.f(0.0, a.z0, a.parameter)
        corr = problem.correct(xa + h * a.tangent, a.tangent, f_ref, a.z0, jac if chord else None)
        why = corr.message
        if corr.converged:
            t = problem.tangent(corr.x, corr.flow, f_ref, a.z0, a.tangent)
            turn = float(np.arccos(np.clip(t @ a.tangent, -1.0, 1.0)))
            if turn > step.max_turn:
                why = f"tangent turned by {turn:.3f} rad > max_turn = {step.max_turn}"
        if not corr.converged or why:
            h *= step.shrink
            if h < step.minimum:
                reason = (f"cannot continue beyond {parameter_name} = {sp * a.parameter:.8g}: step {h:.3e} below "
                          f"minimum {step.minimum:.3e}; last failure: {why}")
                completed = False
                break
            continue
        b = BranchPoint.from_flow(problem, corr.x, corr.flow, t, corr.iterations)
        jac = problem.jacobian(corr.x, corr.flow, corr.flow.f_start, b.z0)
        if not lo <= b.parameter <= hi:
            end = _end_point(problem, a, corr.x, hi if b.parameter > hi else lo, f_ref)
            if end is not None:
                for kind in crossings(a, end):
                    special.append(locate(kind, problem, a, end, len(points) - 1))
                points.append(end)
            reason = f"reached the end of parameter_range at {parameter_name} = {sp * points[-1].parameter:.8g}"
            break
        for kind in crossings(a, b):
            special.append(locate(kind, problem, a, b, len(points) - 1))
        points.append(b)
        hopf = _hopf_end(a, b, step.grow * h) if autonomous else None
        if hopf is not None:
            hopf_end = sp * hopf
            reason = (f"orbit shrinks into the equilibrium: Hopf point at {parameter_name} ~ {sp * hopf:.8g} "
                      f"(amplitude^2 extrapolated linearly to 0 from the last two points)")
            break
        if autonomous and np.max(b.amplitude * S) < min_amplitude:
            reason = (f"orbit shrank to the equilibrium (amplitude {np.max(b.amplitude * S):.3e} < min_amplitude) "
                      f"at {parameter_name} = {sp * b.parameter:.8g}: a Hopf point")
            break
        if b.period > max_period:
            reason = f"period {b.period:.6g} > max_period at {parameter_name} = {sp * b.parameter:.8g}"
            break
        if corr.iterations <= (3 * step.fast if chord else step.fast):
            h = min(h * step.grow, step.maximum)
    meta = {"settings": repr(settings or FlowSettings()), "step": repr(step), "state_scale": S.tolist(),
            "parameter_scale": sp}
    points = [replace(q, parameter=sp * q.parameter, z0=S * q.z0, amplitude=S * q.amplitude) for q in points]
    special = [replace(q, parameter=sp * q.parameter, amplitude=S * q.amplitude, z0=S * q.z0) for q in special]
    return PeriodicBranch(points, special, reason, completed, autonomous, parameter_name, tuple(state_names), meta,
                          hopf_end)


def _hopf_end(a: BranchPoint, b: BranchPoint, h: float) -> float | None:
    """Parameter of the Hopf point when the orbit shrinks so fast that a next step of arclength
    ``h`` would pass through the equilibrium (amplitude extrapolated along the last step reaches
    zero); else None. Near a Hopf point the amplitude squared is linear in the parameter
    (Kuznetsov 2004, Sec. 3.4), which gives the parameter."""
    amp_a, amp_b = float(np.max(a.amplitude)), float(np.max(b.amplitude))
    dist = float(np.linalg.norm(b.unknowns - a.unknowns))
    if not (amp_b < amp_a and amp_b <= h * (amp_a - amp_b) / dist):
        return None
    da = amp_b ** 2 - amp_a ** 2
    return b.parameter - amp_b ** 2 * (b.parameter - a.parameter) / da


def _scaled_rhs(f, S: np.ndarray, sp: float):
    """``f`` in the unknowns ``z / S``, ``p / sp`` (identity for unit scales)."""
    if sp == 1.0 and np.all(S == 1.0):
        return f
    return lambda t, z, p: f(t, S * z, sp * p) / S


def _scaled_settings(settings: FlowSettings, S: np.ndarray, sp: float) -> FlowSettings:
    """User Jacobians transformed to the scaled unknowns."""
    jac, dfdp = settings.jac, settings.dfdp
    return replace(settings,
                   jac=None if jac is None else (lambda t, z, p: jac(t, S * z, sp * p) * S[None, :] / S[:, None]),
                   dfdp=None if dfdp is None else (lambda t, z, p: dfdp(t, S * z, sp * p) * sp / S))
