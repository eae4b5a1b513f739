"""Wheel-rail contact on a route whose rail profiles vary along ``s`` (turnouts), for the time loop.

A :class:`RouteContact` holds contact tables at *stations* along a :class:`turnouts.Route`: at
every key section of every turnout, plus stations inserted where the rigid wheel height between
two stations departs from their linear interpolation by more than ``tolerance`` (recursive
bisection), plus optional uniform subdivisions (to check the station spacing). Each station's
table is the rigid contact geometry (:func:`vtcs.contact.contact_table`) on the combined rail
surfaces of the section (:func:`turnouts.section_rails`: several rails per side become several
contact slots per wheel); a station whose rails are the plain rail on both sides uses the plain-line
model's own table, and identical (or mirror-image, e.g. a turnout passed the other way) sections
share one table. With a :class:`vtcs.contact.table_cache.TableCache` the tables of the sections
are read from (and new ones written to) a folder of cached tables; mirrored tables are made from
their (cached or built) original in memory, never stored. The numba kernel (:mod:`vtcs.cosim._route_kernels`) looks up each wheel's two
stations from its own ``s`` and blends them continuously in ``s``. Theory:
``docs/theory/cosimulation.md`` ("Rail profiles varying along s").

The supports along the route (fasteners, slabs, transitions) are :mod:`vtcs.cosim.route_supports`.
"""

from __future__ import annotations

import hashlib
import itertools
import time
from dataclasses import dataclass

import numpy as np

from vtcs.contact.contact_table import ContactTable, contact_table
from vtcs.contact.geometry import ContactGeometry, ContactGeometryError, TrackProfiles
from vtcs.contact.table_cache import TableCache

from ._route_kernels import route_wheelset_forces
from .wheel_rail import (
    DIAG_COLUMNS,
    WheelRailError,
    WheelsetContactModel,
    WheelsetForces,
)

__all__ = ["ROUTE_WORK", "RouteContact", "plain_route_data"]

#: lateral displacements [m] at which the rigid wheel heights decide the station refinement
PROBE_Y = (-0.006, -0.003, 0.0, 0.003, 0.006)


#: index of the first working array of route kernel data (before it: stations and tables)
ROUTE_WORK = 5


def plain_route_data() -> tuple:
    """Route kernel data with no stations: the time loop then uses the plain-line table unchanged."""
    z = np.zeros
    return (z(0), z(0, dtype=np.int64), z((0, 1, 1, 2, 1, 1)), z((0, 1, 1, 2, 1), dtype=np.bool_), z((0, 1, 1, 3)),
            z(8), z(6), z(6), z(len(DIAG_COLUMNS)), z(len(DIAG_COLUMNS)))


def _same(a, b) -> bool:
    return a.y.shape == b.y.shape and np.array_equal(a.y, b.y) and np.array_equal(a.z, b.z)


def _key(*profiles) -> str:
    """Hash of profiles rounded to 1e-10 m (a turnout passed the other way interpolates its
    rails at ``L - s``: the same surfaces up to round-off)."""
    h = hashlib.sha1()
    for p in profiles:
        h.update(np.round(np.concatenate((p.y, p.z)), 10).tobytes())
        h.update(b"|")
    return h.hexdigest()


def mirrored_table(table: ContactTable) -> ContactTable:
    """The table of the mirror-image track (left and right rails exchanged) from ``table``.

    Requires grids symmetric about zero. Per-wheel quantities (positions on the wheel and rail
    profiles, radii, contact angles, curvatures, gaps, separation functions) are kept and the
    wheels exchanged; lateral positions in the track, the roll and Delta r change sign.
    """
    for name, grid in (("y", table.y), ("yaw", table.yaw)):
        if not np.allclose(grid, -grid[::-1], atol=1e-15):
            raise WheelRailError(f"mirrored table: the {name} grid is not symmetric about 0")

    def flip(a):
        return a[::-1, ::-1][:, :, ::-1].copy()

    values = {k: flip(v) for k, v in table.values.items()}
    values["y_track"] = -values["y_track"]
    return ContactTable(table.y.copy(), table.yaw.copy(), table.z[::-1, ::-1].copy(), -table.roll[::-1, ::-1],
                        -table.delta_r[::-1, ::-1], flip(table.present), values, flip(table.separation), table.name)


class _BracketedGeometry(ContactGeometry):
    """:class:`ContactGeometry` whose :meth:`solve` falls back to a bracketed search where Newton's
    iteration cycles (two near-equal gap minima on one wheel of a multi-rail section, e.g. flange
    root on the switch rail and tread on the stock rail): for a roll angle the height at which the
    left wheel touches (Brent's method, the smallest gap falls as the wheelset is lowered), then the
    roll at which the right wheel touches too (Brent's method; the roll raises one wheel and lowers
    the other)."""

    def solve(self, y: float, yaw: float = 0.0, rail_left=(0.0, 0.0, 0.0), rail_right=(0.0, 0.0, 0.0),
              tol: float = 1e-10, max_iter: int = 40):
        try:
            return super().solve(y, yaw, rail_left, rail_right, tol, max_iter)
        except ContactGeometryError:
            pass
        from scipy.optimize import brentq

        rails = (tuple(rail_left), tuple(rail_right))
        r = float(np.mean(self.wheelset.radii()))

        def gap(k, z, roll):
            wheel = self.wheels[k]
            pose = self._pose(wheel, y, z, yaw, roll, rails[k])
            g, py, pz = self._gaps(wheel, pose)
            return self._minimum(wheel, g, py, pz, pose)[0]

        def z_left(roll):
            return brentq(lambda z: gap(0, z, roll), r - 0.05, r + 0.05, xtol=1e-13)

        roll = brentq(lambda a: gap(1, z_left(a), a), -0.02, 0.02, xtol=1e-13)
        return self.evaluate(y, yaw, z_left(roll), roll, rails[0], rails[1])


@dataclass(frozen=True, eq=False)
class _Section:
    s: float
    rails: object            # turnouts.SectionRails, or None for plain line
    key: str                 # "" for plain line


@dataclass(frozen=True, eq=False)
class RouteContact:
    """Contact tables at stations along a route, prepared for the time loop (immutable).

    Build with :meth:`build`. Attributes: ``stations`` [m] (route positions, increasing),
    ``station_table`` (index into ``tables``; 0 is the plain-line model's table), ``tables``,
    ``sections`` (the :class:`turnouts.SectionRails` of each table, None for plain line; the tables
    are views of the stacked arrays of :attr:`kernel_data`, so their numbers are held once),
    ``build_seconds``, :attr:`kernel_data` (the ``route`` argument of the kernels), ``skipped``
    (turnout name, local ``s``) of candidate stations whose interpolated rails were not valid profiles,
    and ``cache_hits`` / ``cache_misses``: section tables read from / built into the table cache
    (both 0 without a cache; mirrored tables and the plain-line table are not counted).
    """

    model: WheelsetContactModel
    route: object
    stations: np.ndarray
    station_table: np.ndarray
    tables: tuple[ContactTable, ...]
    sections: tuple
    build_seconds: float
    kernel_data: tuple
    skipped: tuple = ()
    cache_hits: int = 0
    cache_misses: int = 0

    @classmethod
    def build(cls, model: WheelsetContactModel, route, tolerance: float = 5e-6, max_depth: int = 4,
              subdivide: int = 0, section_dy: float = 5e-5, cache: TableCache | None = None) -> RouteContact:
        """Stations and their tables for ``route`` (a :class:`turnouts.Route`) with the set-up of ``model``.

        Parameters
        ----------
        model : WheelsetContactModel
            The plain-line contact model (wheels, plain rails, grids, contact options).
        route : turnouts.Route
            Its plain rail must be the model's rail on both sides.
        tolerance : float
            Largest departure [m] of the rigid wheel heights (at :data:`PROBE_Y`) at the midpoint of
            two stations from their linear interpolation; larger ones get a station there.
        max_depth : int
            Bisections per key-section interval at most.
        subdivide : int
            Uniform bisections of every interval after that (1 doubles the stations; a check).
        section_dy : float
            Lateral grid of the rail envelopes [m] (:func:`turnouts.section_rails`).
        cache : TableCache, optional
            Folder of cached section tables: a table found there is read, a missing one built and
            stored (identical results either way: the files hold the tables bit for bit).
        """
        from turnouts import Turnout

        t0 = time.perf_counter()
        builder = _Builder(model, route, float(section_dy), cache)
        stations: list[tuple[float, int]] = []
        for pl in route.placements:
            if not isinstance(pl.section, Turnout):
                continue
            local = builder.stations(pl.section, float(tolerance), int(max_depth), int(subdivide))
            stations += [(pl.s_start + s, builder.table_of(sec)) for s, sec in local]
        if not stations:
            stations = [(route.s_start, 0)]
        s = np.array([a for a, _ in stations])
        idx = np.array([b for _, b in stations], dtype=np.int64)
        keep = np.concatenate(([True], np.diff(s) > 1e-9))     # a turnout's end is the next one's start
        s, idx = s[keep], idx[keep]
        data = cls._pack(model, s, idx, builder.tables)
        # the route's tables as views of the stacked kernel arrays: the numbers are held once
        tables = tuple(ContactTable.from_kernel_arrays(t.y, t.yaw, data[2][k], data[3][k], data[4][k], t.name)
                       for k, t in enumerate(builder.tables))
        sections = tuple(builder.table_sections)
        return cls(model, route, s, idx, tables, sections, time.perf_counter() - t0, data, tuple(builder.skipped),
                   builder.hits, builder.misses)

    @staticmethod
    def _pack(model, s, idx, tables) -> tuple:
        arrays = [t.kernel_arrays for t in tables]
        z = np.zeros
        return (np.ascontiguousarray(s), np.ascontiguousarray(idx),
                np.ascontiguousarray(np.stack([a[2] for a in arrays])),
                np.ascontiguousarray(np.stack([a[3] for a in arrays])),
                np.ascontiguousarray(np.stack([a[4] for a in arrays])),
                z(8), z(6), z(6), z(len(DIAG_COLUMNS)), z(len(DIAG_COLUMNS)))

    @property
    def nbytes(self) -> int:
        """Memory of the stacked tables [bytes]."""
        return int(sum(a.nbytes for a in self.kernel_data[2:5]))

    @property
    def turnout_extent(self) -> tuple[float, float]:
        """First and last route position [m] of a station that is not plain line."""
        s = self.stations[self.station_table != 0]
        return (float(s[0]), float(s[-1])) if s.size else (np.inf, -np.inf)

    def forces(self, s: float, rel_state, V: float, s_right: float | None = None) -> WheelsetForces:
        """Forces for a relative wheelset state at route position ``s`` [m] (right wheel at ``s_right``,
        default ``s``); the same kernel as the time loop. Arguments as
        :meth:`WheelsetContactModel.forces`."""
        state = self.model._check_state(rel_state, V)
        for name, value in (("s", s), ("s_right", s if s_right is None else s_right)):
            if not np.isfinite(value):
                raise WheelRailError(f"route contact: {name} = {value} m; expected a finite route position")
        out_ws, out_rail, out_diag = np.zeros(6), np.zeros((2, 3)), np.zeros((2, len(DIAG_COLUMNS)))
        route_wheelset_forces(self.model.kernel_data, self.kernel_data, float(s),
                              float(s if s_right is None else s_right), state, float(V), out_ws, out_rail, out_diag)
        return WheelsetForces(out_ws, out_rail, out_diag)

    def rail_at(self, s: float, side: str, y_rail: float) -> str:
        """Id of the rail carrying a contact at ``y_rail`` [m] (rail-profile frame of the table) on ``side``
        at route position ``s`` [m], from the nearest station's section ("plain" on plain line)."""
        i = int(np.argmin(np.abs(self.stations - s)))
        sec = self.sections[int(self.station_table[i])]
        return "plain" if sec is None else sec.side(side).rail_at(y_rail)


class _Builder:
    """Sections, their geometries and the deduplicated tables of one :meth:`RouteContact.build`."""

    def __init__(self, model: WheelsetContactModel, route, dy: float, cache: TableCache | None = None):
        geo = model.geometry
        track = geo.track
        if not (_same(track.left, route.plain) and _same(track.right, route.plain)):
            raise WheelRailError(f"route contact: the route's plain rail {route.plain.name!r} is not the contact "
                                 f"model's rail ({track.left.name!r}, {track.right.name!r})")
        self.model, self.dy, self.cache = model, dy, cache
        self.hits = self.misses = 0
        self.opts = {"dy": geo.wheels[0].rail_dy, "gap_tolerance": geo.gap_tolerance,
                     "separation_rise": geo.separation_rise, "window": geo.window, "n_s": geo.n_s}
        self.tables: list[ContactTable] = [model.table]
        self.table_sections: list = [None]
        self.keys: dict[str, int] = {}
        self._cache: dict[tuple[int, float], tuple[_Section, np.ndarray]] = {}
        self._content: dict[tuple[str, str], tuple[_Section, np.ndarray]] = {}
        self._geometries: dict[int, tuple[object, ContactGeometry]] = {}     # by id of the SectionRails (kept)
        self.skipped: list[tuple[str, float]] = []

    def section(self, turnout, s: float) -> tuple[_Section, np.ndarray]:
        """The section at local ``s`` and its rigid wheel heights at :data:`PROBE_Y` (cached)."""
        from turnouts import SectionRails, section_rails

        ck = (id(turnout), float(s))
        if ck in self._cache:
            return self._cache[ck]
        plain = turnout.plain
        found = [turnout.rails_at(s, side) for side in ("left", "right")]
        content = ["+".join(i for i, _ in r) + _key(*(p for _, p in r)) for r in found]
        if all(len(r) == 1 and _same(r[0][1], plain) for r in found):
            out = (_Section(s, None, ""), self._heights(self.model.geometry))
        elif tuple(content) in self._content:
            out = self._content[tuple(content)]
        elif tuple(content[::-1]) in self._content:      # the mirror image: a turnout passed the other way
            sec, h = self._content[tuple(content[::-1])]
            r = sec.rails
            mirrored = SectionRails(s, r.right, r.left, r.rail_origin[::-1], r.gauge, r.gauge_depth, r.inclination)
            out = (_Section(s, mirrored, _key(r.right.envelope, r.left.envelope)), h[::-1, ::-1].copy())
        else:
            trk = self.model.geometry.track
            sec = section_rails(turnout, s, gauge=trk.gauge, inclination=trk.inclination,
                                gauge_depth=trk.gauge_depth, dy=self.dy)
            geo = self._geometry(sec)
            out = (_Section(s, sec, _key(sec.left.envelope, sec.right.envelope)), self._heights(geo))
            self._content[tuple(content)] = out
        self._cache[ck] = out
        return out

    def _geometry(self, sec) -> ContactGeometry:
        """The contact geometry on the envelopes of the SectionRails ``sec`` (built once per section)."""
        if id(sec) in self._geometries:
            return self._geometries[id(sec)][1]
        geo = _BracketedGeometry(self.model.geometry.wheelset, TrackProfiles.of_section(sec), **self.opts)
        for a, b in zip(geo.wheels, self.model.geometry.wheels, strict=True):
            if abs(a.rail_origin - b.rail_origin) > 1e-9:
                raise WheelRailError(f"route contact: section at s = {sec.s} m places the {a.side} rail at "
                                     f"{a.rail_origin} m, the plain line at {b.rail_origin} m")
        self._geometries[id(sec)] = (sec, geo)
        return geo

    @staticmethod
    def _heights(geo: ContactGeometry) -> np.ndarray:
        """Rigid height [m] of each wheel at its touching contact, at each probe displacement."""
        out = np.empty((len(PROBE_Y), 2))
        for i, y in enumerate(PROBE_Y):
            pose = geo.solve(y)
            for w, wheel in enumerate((pose.left, pose.right)):
                c = min(wheel.contacts, key=lambda c: c.gap)
                out[i, w] = pose.z + pose.roll * (c.y_track - y)
        return out

    def stations(self, turnout, tol: float, depth: int, subdivide: int) -> list[tuple[float, _Section]]:
        """Local stations of one turnout: key sections, bisection where needed, uniform subdivision."""
        keys = np.unique(np.concatenate([[0.0, turnout.length], *[r.s_keys for r in turnout.rails]]))
        for end in (0.0, turnout.length):
            if self.section(turnout, end)[0].rails is not None:
                raise WheelRailError(f"route contact: turnout {turnout.name!r} does not end on the plain rail at "
                                     f"s = {end} m (both sides); a route needs plain rail at each turnout end")
        pts = [float(keys[0])]
        for a, b in itertools.pairwise(keys):
            pts += self._bisect(turnout, float(a), float(b), tol, depth)
        for _ in range(subdivide):
            mids = [m for m in (0.5 * (a + b) for a, b in itertools.pairwise(pts)) if self._valid(turnout, m)]
            pts = sorted(pts + mids)
        return [(s, self.section(turnout, s)[0]) for s in pts]

    def _valid(self, turnout, s: float) -> bool:
        """Whether the interpolated rails at ``s`` form valid profiles (else the position is recorded in
        ``skipped`` and gets no station: matched arc-length interpolation between key sections cut at
        different widths can fold a switch rail's cut face)."""
        from track.profiles import ProfileError

        try:
            self.section(turnout, s)
        except ProfileError:
            self.skipped.append((turnout.name, s))
            return False
        return True

    def _bisect(self, turnout, a: float, b: float, tol: float, depth: int) -> list[float]:
        """Stations after ``a`` up to ``b``: ``[b]`` if the midpoint is linear within ``tol``."""
        (sa, ha), (sb, hb) = self.section(turnout, a), self.section(turnout, b)
        m = 0.5 * (a + b)
        if depth <= 0 or (sa.rails is None and sb.rails is None) or not self._valid(turnout, m):
            return [b]
        _, hm = self.section(turnout, m)
        if np.abs(hm - 0.5 * (ha + hb)).max() <= tol:
            return [b]
        return self._bisect(turnout, a, m, tol, depth - 1) + self._bisect(turnout, m, b, tol, depth - 1)

    def table_of(self, sec: _Section) -> int:
        """Index of the table of a section (built, shared or mirrored on first use)."""
        if sec.rails is None:
            return 0
        if sec.key in self.keys:
            return self.keys[sec.key]
        mirror = _key(sec.rails.right.envelope, sec.rails.left.envelope)
        m = self.model
        if mirror in self.keys:
            table = mirrored_table(self.tables[self.keys[mirror]])
        else:
            args = (self._geometry(sec.rails), m.table.y, m.table.yaw)
            slots = m.table.present.shape[-1]
            if self.cache is None:
                table = contact_table(*args, max_contacts=slots)
            else:
                table, hit = self.cache.table(*args, max_contacts=slots)
                self.hits, self.misses = self.hits + hit, self.misses + (not hit)
        self.tables.append(table)
        self.table_sections.append(sec.rails)
        self.keys[sec.key] = len(self.tables) - 1
        return self.keys[sec.key]
