"""Building the :class:`turnouts.Route` of a case's ``[route]`` (:mod:`vtcs.cases.route`)."""

from __future__ import annotations

import functools

from ..cases.route import RouteSpec
from ..errors import CaseError

__all__ = ["build_route"]


@functools.cache
def _layouts() -> dict:
    """The immutable turnouts of :data:`vtcs.cases.route.LAYOUTS` (built once per process)."""
    from turnouts import layout_a

    a = layout_a()
    return {"A": a, "B": a.reversed()}


def build_route(spec: RouteSpec, s_start: float, distance: float):
    """The :class:`turnouts.Route` of ``spec`` for a run whose vehicle centre starts at route position
    ``s_start`` [m] and travels ``distance`` [m]: plain line, the turnouts, plain line.

    Raises
    ------
    CaseError
        If two turnouts overlap or a turnout is not inside the run.
    """
    from turnouts import PlainLine, Route

    layouts = _layouts()
    a = layouts["A"]
    placed = sorted(((t.start_m, i, layouts[t.layout]) for i, t in enumerate(spec.turnouts)), key=lambda p: p[0])
    items, s = [], 0.0
    for k, (start, i, turnout) in enumerate(placed):
        where = f"route.turnouts[{i}] (layout {spec.turnouts[i].layout}, start_m = {start:g})"
        if start + turnout.length > distance:
            raise CaseError(f"{where}: the turnout ends at {start + turnout.length:g} m, beyond the run "
                            f"(run.distance_m = {distance:g} m)")
        if k and start < s:
            prev = placed[k - 1]
            raise CaseError(f"{where} overlaps route.turnouts[{prev[1]}] (layout {spec.turnouts[prev[1]].layout}, "
                            f"{prev[0]:g}-{s:g} m) by {s - start:g} m")
        if start > s:
            items.append(PlainLine(start - s if k else start - s + s_start))
        elif k == 0:
            items.append(PlainLine(s_start))
        items.append(turnout)
        s = start + turnout.length
    items.append(PlainLine(distance - s + 200.0))
    return Route.sequence(items, a.plain)
