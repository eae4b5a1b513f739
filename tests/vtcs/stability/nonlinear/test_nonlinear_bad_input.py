"""Bad input and failures of the nonlinear-stability engine: clear messages, never a silent stop."""

import numpy as np
import pytest

from vtcs.errors import StabilityError
from vtcs.stability.brute_force import AttractorSettings, bracket_unstable, find_attractor, stepwise_ramp
from vtcs.stability.continuation import (
    ContinuationError,
    FlowSettings,
    StepControl,
    follow_from_attractor,
    follow_from_hopf,
    follow_periodic_orbits,
)
from vtcs.stability.model_systems import bautin
from vtcs.stability.rhs import RhsError

BAUTIN = AttractorSettings(period_guess=2 * np.pi)


def outer_cycle(mu):
    return np.array([np.sqrt((1 + np.sqrt(1 + 4 * mu)) / 2), 0.0])


def test_reversed_parameter_range():
    with pytest.raises(ContinuationError, match=r"parameter_range = \(0.5, -0.5\) is reversed"):
        follow_periodic_orbits(bautin, outer_cycle(0.0), 2 * np.pi, 0.0, (0.5, -0.5))


def test_start_outside_range_and_bad_settings():
    with pytest.raises(ContinuationError, match="outside parameter_range"):
        follow_periodic_orbits(bautin, outer_cycle(0.0), 2 * np.pi, 0.7, (-0.5, 0.5))
    with pytest.raises(ContinuationError, match="minimum = 0.1, initial = 0.01"):
        StepControl(minimum=0.1)
    with pytest.raises(ValueError, match="monodromy = 'fd'"):
        FlowSettings(monodromy="fd")


def test_branch_cannot_start_names_the_residual():
    """No periodic orbit near a point far outside every cycle at mu = -0.4 (no cycles there)."""
    with pytest.raises(ContinuationError, match=r"cannot start: Newton at fixed parameter -0.4.*residual"):
        follow_periodic_orbits(bautin, [0.9, 0.0], 2 * np.pi, -0.4, (-0.5, 0.5))


def test_non_finite_rhs_names_the_state_index():
    def bad(t, z, p):
        out = bautin(t, z, p)
        out[1] = np.nan
        return out

    with pytest.raises(RhsError, match=r"not finite at state index 1"):
        follow_periodic_orbits(bad, outer_cycle(0.0), 2 * np.pi, 0.0, (-0.5, 0.5))
    with pytest.raises(RhsError, match=r"not finite at state index 1"):
        find_attractor(bad, [1.0, 0.0], 0.0, BAUTIN)


def test_wrong_shape_rhs():
    with pytest.raises(RhsError, match=r"returned shape \(3,\); expected \(2,\)"):
        find_attractor(lambda t, z, p: np.zeros(3), [1.0, 0.0], 0.0, BAUTIN)


def test_branch_that_cannot_be_continued_reports_last_point_and_reason():
    """The rhs blows up (inf) for mu > 0.2: the branch stops before it, completed = False, with
    the last converged point and the failure in the reason."""
    def clipped(t, z, p):
        return bautin(t, z, p) if p <= 0.2 else np.full(2, np.inf)

    br = follow_periodic_orbits(clipped, outer_cycle(0.0), 2 * np.pi, 0.0, (-0.5, 0.5),
                                step=StepControl(minimum=1e-4))
    assert not br.completed
    assert br.points[-1].parameter <= 0.2
    assert "cannot continue beyond p =" in br.reason and "below minimum" in br.reason
    assert "not finite at state index 0" in br.reason


def test_hopf_start_input():
    with pytest.raises(ContinuationError, match="exactly one of jacobian= or eigenpair="):
        follow_from_hopf(bautin, np.zeros(2), 0.0, (-0.5, 0.5))
    with pytest.raises(ContinuationError, match="no complex eigenvalue pair"):
        follow_from_hopf(bautin, np.zeros(2), 0.0, (-0.5, 0.5), jacobian=-np.eye(2))
    with pytest.raises(ContinuationError, match="expected Im > 0"):
        follow_from_hopf(bautin, np.zeros(2), 0.0, (-0.5, 0.5), eigenpair=(-1j, np.array([1, 1j])))


def test_path_following_refuses_non_periodic_attractor():
    a = find_attractor(bautin, [0.2, 0.0], -0.1, BAUTIN)
    with pytest.raises(ContinuationError, match="'stationary': path-following needs a periodic one"):
        follow_from_attractor(bautin, a, (-0.5, 0.5))


def test_brute_force_input():
    with pytest.raises(StabilityError, match="period_guess = 0"):
        AttractorSettings(period_guess=0)
    with pytest.raises(StabilityError, match=r"outputs \[5\] are not state indices 0..1"):
        find_attractor(bautin, [1.0, 0.0], 0.0, AttractorSettings(period_guess=6.0, outputs=(5,)))
    with pytest.raises(StabilityError, match="decays to the stationary state"):
        bracket_unstable(bautin, -0.1, [0.0, 0.0], [1.0, 0.0], (0.01, 0.2), BAUTIN, tol=1e-2)
    with pytest.raises(StabilityError, match="already leads to periodic"):
        bracket_unstable(bautin, -0.1, [0.0, 0.0], [1.0, 0.0], (0.5, 1.0), BAUTIN, tol=1e-2)
    rest = find_attractor(bautin, [0.2, 0.0], -0.1, BAUTIN)
    with pytest.raises(StabilityError, match="must start from an oscillating attractor"):
        stepwise_ramp(bautin, rest, -0.5, 0.05, BAUTIN)


def test_an_integration_that_turns_stiff_stops_at_its_budget_with_the_time_reached():
    # issue 19: a Newton step into a stiff region integrated on for 25 minutes; now each
    # integration has a budget and says where it stopped (the shooting then rejects the step)
    from vtcs.stability.continuation.flow import end_state

    def stiff(t, z, p):      # z' = -k(t) (z - cos t): stiffness grows without bound in time
        return -1e3 * np.exp(10 * t) * (z - np.cos(t))

    settings = FlowSettings(max_rhs_calls=5_000)
    with pytest.raises(RhsError, match=r"stopped at t = .* after 5000 right-hand-side calls .*stiff or exploding"):
        end_state(stiff, np.array([1.0]), 2.0, 0.0, settings)
    with pytest.raises(RhsError, match=r"after 0.2 s \(max_seconds\)"):
        end_state(stiff, np.array([1.0]), 2.0, 0.0, FlowSettings(max_seconds=0.2, max_rhs_calls=10**9))
    with pytest.raises(ValueError, match="max_seconds = inf"):
        FlowSettings(max_seconds=float("inf"))


def test_a_branch_ends_at_its_wall_time_budget_with_the_points_found():
    branch = follow_from_hopf(bautin, np.zeros(2), 0.0, (-0.5, 0.5), jacobian=np.array([[0.0, -1.0], [1.0, 0.0]]),
                              max_points=10_000, step=StepControl(max_seconds=1.0))
    assert not branch.completed and branch.reason.startswith("stopped after")
    assert "max_seconds = 1" in branch.reason and len(branch.points) >= 2
    with pytest.raises(ValueError, match="max_seconds"):
        StepControl(max_seconds=float("inf"))
