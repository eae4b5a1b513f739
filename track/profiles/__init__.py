"""Wheel and rail cross-section profiles: the :class:`Profile` value class, readers for
two-column and SIMPACK files, EN 13674-1 rail heads (60E1, 60E2), rail inclination and a
ground/worn rail generator. Coordinates in metres, ``y`` to the field side, ``z`` up."""

from .profile import Profile, ProfileError, ProfileGraph
from .rails import RAIL_ARCS, ground_rail, inclined, rail_60e1, rail_60e2, rail_name, rail_profile
from .readers import read_profile, read_simpack, read_xy, reference_profiles

__all__ = ["RAIL_ARCS", "Profile", "ProfileError", "ProfileGraph", "ground_rail", "inclined", "rail_60e1",
           "rail_60e2", "rail_name", "rail_profile", "read_profile", "read_simpack", "read_xy", "reference_profiles"]
