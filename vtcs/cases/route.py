"""``[route]``: turnouts placed along a run, plain line elsewhere (``vtcs run``;
:func:`vtcs.cosim.route_case.build_route` builds the route).

Example (``examples/turnout_passage/case.toml``)::

    [route]
    station_tolerance_um = 20.0   # station refinement (vtcs.cosim.route_contact.RouteContact.build)
    table_cache = "tables"        # optional: folder of cached contact tables, relative to the case file

    [[route.turnouts]]
    layout = "A"                  # "A": No. 18 passed facing, "B": passed trailing (paper 002 Fig. 21)
    start_m = 300.0               # turnout start [m of travel of the vehicle centre from its start]

``table_cache`` (default ``""``: no cache) names a folder where the section contact tables are
kept between runs (:class:`vtcs.contact.table_cache.TableCache`; ``vtcs run --table-cache DIR``
overrides it). Positions are metres of travel from where the vehicle centre starts; the turnouts must lie inside
the run and not overlap, and the run starts on plain line (checked when the route is built).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from track.parameters import did_you_mean

from ..errors import CaseError

__all__ = ["LAYOUTS", "RouteSpec", "TurnoutSpec"]

#: turnout layouts of paper 002 Fig. 21 (turnouts.layout_a / layout_b)
LAYOUTS = ("A", "B")


@dataclass(frozen=True)
class TurnoutSpec:
    """``[[route.turnouts]]``: a layout and the position of its start along the run."""

    layout: str
    start_m: float

    def validate(self, where: str) -> None:
        if self.layout not in LAYOUTS:
            raise CaseError(f"{where}.layout = {self.layout!r}: unknown layout; expected one of "
                            f"{', '.join(LAYOUTS)}" + did_you_mean(self.layout.upper(), LAYOUTS))
        if not self.start_m >= 0:
            raise CaseError(f"{where}.start_m = {self.start_m}: must be >= 0 (m of travel from the start)")


@dataclass(frozen=True)
class RouteSpec:
    """``[route]``: turnouts along the run, the station refinement of the contact tables and the folder
    of cached tables (``""``: none; a relative path is relative to the case file)."""

    turnouts: list[TurnoutSpec] = field(default_factory=list)
    station_tolerance_um: float = 20.0
    station_depth: int = 2
    station_subdivide: int = 0
    table_cache: str = ""

    def validate(self, where: str) -> None:
        if not self.station_tolerance_um > 0:
            raise CaseError(f"{where}.station_tolerance_um = {self.station_tolerance_um}: must be > 0 (um)")
        for name in ("station_depth", "station_subdivide"):
            if not 0 <= getattr(self, name) <= 6:
                raise CaseError(f"{where}.{name} = {getattr(self, name)}: expected 0..6")
