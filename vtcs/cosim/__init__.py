"""Time-domain vehicle-track co-simulation (``docs/theory/cosimulation.md``): wheel-rail forces
of a wheelset (``docs/theory/wheel-rail-time-domain.md``), the Park/Zhai loop, the runner of
a case's variants (``vtcs run``), result files and the diamond-mode report; contact tables along a route with turnouts
(``RouteContact``) and the turnout-passage report."""

from .result import SimulationResult, load_result
from .route_contact import RouteContact
from .route_supports import route_supports
from .simulation import CoSimulation, OutputPoint
from .wheel_rail import (DIAG_COLUMNS, FLAG_BEYOND_PROFILE, FLAG_INVALID_STATE, FLAG_LIFT, FLAG_OFF_TABLE,
                         FLAG_RATIO_CLAMPED, REL_STATE, WheelRailError, WheelsetContactModel, WheelsetForces,
                         wheelset_forces)

__all__ = ["DIAG_COLUMNS", "FLAG_BEYOND_PROFILE", "FLAG_INVALID_STATE", "FLAG_LIFT", "FLAG_OFF_TABLE", "FLAG_RATIO_CLAMPED",
           "REL_STATE", "CoSimulation", "OutputPoint", "RouteContact", "SimulationResult", "WheelRailError",
           "WheelsetContactModel", "WheelsetForces", "load_result", "route_supports",
           "wheelset_forces"]
