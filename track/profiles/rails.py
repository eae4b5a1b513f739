"""Rail head profiles from their arc definitions, inclination and a ground/worn rail generator.

The head of a Vignole rail is a chain of tangent circular arcs from the crown to the gauge
corner, followed by the flank, a straight line inclined 1:20 to the vertical. The radii and
the lateral extents of the arcs are those of EN 13674-1 (Annex A drawings), as transcribed in
the open EN13674 profile library (github rohrbecka/EN13674, ``P60E1.swift``, ``P60E2.swift``):

- 60E1 (UIC 60): R300 to |y| = 10.228 mm, R80 to |y| = 26.0265 mm, R13 to the flank;
- 60E2: R200 to |y| = 11.889 mm, R70 to |y| = 24.4565 mm, R16 to |y| = 35.387 mm, R8 to the flank.

Only the head down to ``depth`` below the crown is generated (contact never reaches lower).
No public coordinate data were found for the Chinese CHN60 rail (see docs/theory/contact-geometry.md);
it is not provided rather than approximated.
"""

from __future__ import annotations

import math

import numpy as np

from .profile import Profile, ProfileError

__all__ = ["RAIL_ARCS", "ground_rail", "inclined", "rail_60e1", "rail_60e2", "rail_profile"]

#: (radius, lateral end |y| or None for "until the 1:20 flank") [m], crown first
RAIL_ARCS = {
    "60E1": ((0.300, 0.020456 / 2), (0.080, 0.052053 / 2), (0.013, None)),
    "60E2": ((0.200, 0.023778 / 2), (0.070, 0.048913 / 2), (0.016, 0.070774 / 2), (0.008, None)),
}
_FLANK = 1.0 / 20.0  # flank inclination dy/dz of the head side


def _half_head(arcs, depth: float, step: float) -> tuple[np.ndarray, np.ndarray]:
    """Gauge-side half (y <= 0) of a head of tangent arcs, from the crown outwards."""
    ys, zs = [np.array([0.0])], [np.array([0.0])]
    py, pz = 0.0, 0.0
    cy, cz = 0.0, -arcs[0][0]
    radius_prev = arcs[0][0]
    for k, (radius, y_end) in enumerate(arcs):
        if k > 0:  # tangent continuation: the new centre lies on the normal through the current point
            cy, cz = py + (cy - py) * radius / radius_prev, pz + (cz - pz) * radius / radius_prev
        a0 = math.atan2(pz - cz, py - cy)
        a1 = math.acos((-y_end - cy) / radius) if y_end is not None else math.pi - math.atan(_FLANK)
        n = max(int(abs(a1 - a0) * radius / step), 2)
        a = np.linspace(a0, a1, n + 1)[1:]
        ys.append(cy + radius * np.cos(a))
        zs.append(cz + radius * np.sin(a))
        py, pz = float(ys[-1][-1]), float(zs[-1][-1])
        radius_prev = radius
    length = (pz + depth) / math.cos(math.atan(_FLANK))
    if length <= 0:
        raise ProfileError(f"rail head depth {depth * 1e3:.1f} mm ends above the flank")
    t = np.linspace(0.0, length, max(int(length / step), 2) + 1)[1:]
    ys.append(py - t * math.sin(math.atan(_FLANK)))
    zs.append(pz - t * math.cos(math.atan(_FLANK)))
    return np.concatenate(ys), np.concatenate(zs)


def rail_name(name: str) -> str | None:
    """The shipped rail head ``name`` stands for (``"60E1"``, ``"60E2"``; ``"UIC60"`` is 60E1), or None."""
    key = {"UIC60": "60E1"}.get(name.upper(), name.upper())
    return key if key in RAIL_ARCS else None


def rail_profile(name: str, depth: float = 0.035, step: float = 2e-4) -> Profile:
    """A new rail head profile from its arc definition, vertical (not inclined).

    Parameters
    ----------
    name : {"60E1", "60E2"} (``"UIC60"`` is accepted for 60E1)
    depth : float
        Depth of the generated head below the crown [m].
    step : float
        Point spacing along the profile [m].
    """
    key = rail_name(name)
    if key is None:
        raise ProfileError(f"rail profile {name!r}: unknown; known are {sorted(RAIL_ARCS)} and 'UIC60' "
                           "(CHN60 has no public coordinate data; read a measured file instead)")
    y, z = _half_head(RAIL_ARCS[key], depth, step)
    y = np.concatenate((y[::-1], -y[1:]))
    z = np.concatenate((z[::-1], z[1:]))
    return Profile(y, z, key, "rail", f"EN 13674-1 {key} arc definition (head to {depth * 1e3:g} mm)")


def rail_60e1(depth: float = 0.035) -> Profile:
    """60E1 (UIC 60) rail head, vertical; see :func:`rail_profile`."""
    return rail_profile("60E1", depth)


def rail_60e2(depth: float = 0.035) -> Profile:
    """60E2 rail head, vertical; see :func:`rail_profile`."""
    return rail_profile("60E2", depth)


def inclined(rail: Profile, inclination: float) -> Profile:
    """The rail tilted towards the track centre by ``inclination`` (e.g. 1/40, 1/20; 0 for none).

    The head rotates about the crown so that the gauge side (negative ``y``) goes down.
    """
    if not 0.0 <= inclination <= 0.2:
        raise ProfileError(f"rail inclination {inclination}: expected a slope in [0, 0.2], e.g. 1/40 = 0.025")
    if inclination == 0.0:
        return rail
    return rail.transformed(angle=math.atan(inclination), name=f"{rail.name} 1:{1 / inclination:g}")


def _bump(u: np.ndarray, width: float) -> np.ndarray:
    """C2 polynomial bump (1 - (2u/width)^2)^3 on |u| < width/2, zero outside."""
    x = np.clip(2.0 * u / width, -1.0, 1.0)
    return (1.0 - x**2) ** 3


def ground_rail(rail: Profile, depth: float, centre: float, width: float, name: str | None = None) -> Profile:
    """A ground (or worn) rail: material removed vertically around ``centre`` [m].

    The running surface is lowered by ``depth * (1 - (2 (y - centre) / width)^2)^3`` for
    ``|y - centre| < width / 2`` (a curvature-continuous bump). A centre on the gauge side
    (e.g. -20 mm for 60E1) lowers the gauge shoulder as rail grinding does (paper 002, Sec. 4.1).

    Parameters
    ----------
    depth, centre, width : float
        Maximum vertical lowering, lateral centre and total width of the removed zone [m].
    """
    if not 0 < depth < 0.01:
        raise ProfileError(f"ground rail depth {depth} m: expected 0 < depth < 0.01 m")
    if not 0 < width < 0.1:
        raise ProfileError(f"ground rail width {width} m: expected 0 < width < 0.1 m")
    z = rail.z - depth * _bump(rail.y - centre, width)
    label = f"{rail.name} ground"
    note = f"ground: {depth * 1e3:g} mm over {width * 1e3:g} mm around y = {centre * 1e3:g} mm"
    return Profile(rail.y, z, name or label, "rail", f"{rail.source}; {note}")
