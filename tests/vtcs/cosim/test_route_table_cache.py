"""Route contact with a table cache: a second build reads every section table and gives the same kernel
data and forces bit for bit; a changed gauge or rail profile misses; a damaged file is rebuilt with a
warning; the case key and the folder it names."""

import numpy as np
import pytest

from track.profiles import rail_60e1
from turnouts import KeySection, Panel, PlainLine, Rail, Route, Turnout
from vtcs.cli import build_parser
from vtcs.contact import s1002
from vtcs.contact.table_cache import TableCache, TableCacheWarning
from vtcs.cosim import WheelsetContactModel
from vtcs.cosim.route_contact import RouteContact
from vtcs.cosim.runner import run_variants
from vtcs.cosim.runner import table_cache_folder
from vtcs.errors import CaseError

V = 350 / 3.6
GRID = np.linspace(-0.006, 0.006, 13)         # coarse lateral grid (1 mm): tables in a few 10 ms


def _model(gauge=1.435):
    w, r = s1002(), rail_60e1()
    return WheelsetContactModel.build(w, w, r, r, gauge=gauge, inclination=1 / 40, flange_back=1.360, r0=0.43,
                                      E=2.1e11, nu=0.28, mu=0.3, n_strips=12, n_cells=12, table_grid=GRID)


@pytest.fixture(scope="module")
def model():
    return _model()


def _route(dip=3e-4):
    """A 6 m "turnout" whose right rail dips by ``dip`` [m] between 2 and 4 m, then the same passed
    the other way (its sections the mirror images: mirrored tables)."""
    head = rail_60e1()
    low = head.transformed(dz=-dip, name="dipped 60E1")

    def keys(p):
        return KeySection(0.0, head), KeySection(2.0, p), KeySection(4.0, p), KeySection(6.0, head)

    t = Turnout("dip", 6.0, (Panel("switch", 0.0, 6.0),), (Rail("stock", "left", keys(head)),
                                                            Rail("stock", "right", keys(low))), head)
    return Route.sequence([PlainLine(5.0), t, PlainLine(5.0), t.reversed(), PlainLine(5.0)], t.plain)


def _build(model, route, folder):
    return RouteContact.build(model, route, max_depth=1, cache=None if folder is None else TableCache(folder))


def _forces(rc):
    """Wheelset, rail and diagnostic forces at positions through both turnouts, several states."""
    out = []
    for s in np.linspace(4.0, 23.0, 39):
        for y in (-4e-3, 0.0, 2.5e-3):
            f = rc.forces(s, np.array([y, rc.model.spin_radius - 6e-5, 1e-4, 0, 0.01, 0, 0, 0]), V)
            out += [f.wheelset, f.rail, f.diag]
    return out


def _same_kernel_data(a, b):
    assert len(a.kernel_data) == len(b.kernel_data)
    for x, y in zip(a.kernel_data, b.kernel_data, strict=True):
        assert x.dtype == y.dtype and x.shape == y.shape and np.array_equal(x, y, equal_nan=True)


def test_second_build_reads_every_table_and_is_identical(model, tmp_path):
    route = _route()
    plain = _build(model, route, None)
    cold = _build(model, route, tmp_path)
    warm = _build(model, route, tmp_path)
    built = len(list(tmp_path.glob("*.h5")))
    # two dipped sections (2 m, 4 m of the first turnout) plus a bisection midpoint; the reversed turnout
    # takes their mirror images, which are not stored
    assert (cold.cache_hits, cold.cache_misses) == (0, built) and built >= 2
    assert (warm.cache_hits, warm.cache_misses) == (built, 0)
    assert len(warm.tables) == 1 + 2 * built                     # plain-line table, originals, mirrors
    assert (plain.cache_hits, plain.cache_misses) == (0, 0)
    for other in (cold, warm):
        _same_kernel_data(plain, other)
        np.testing.assert_array_equal(other.stations, plain.stations)
        np.testing.assert_array_equal(other.station_table, plain.station_table)
    for a, b in zip(_forces(plain), _forces(warm), strict=True):
        np.testing.assert_array_equal(a, b)
    # the route's tables are views of the stacked kernel arrays (memory held once)
    assert all(np.shares_memory(t.kernel_arrays[2], warm.kernel_data[2]) for t in warm.tables)
    assert warm.nbytes == sum(sum(a.nbytes for a in t.kernel_arrays[2:]) for t in warm.tables)


def test_a_changed_gauge_or_rail_profile_misses(model, tmp_path):
    first = _build(model, _route(), tmp_path)
    n = first.cache_misses
    other_rail = _build(model, _route(dip=2e-4), tmp_path)
    assert other_rail.cache_hits == 0 and other_rail.cache_misses >= 2
    other_gauge = _build(_model(gauge=1.436), _route(), tmp_path)
    assert other_gauge.cache_hits == 0 and other_gauge.cache_misses == n
    assert _build(model, _route(), tmp_path).cache_hits == n       # the original tables are still there


def test_a_truncated_cache_file_is_a_miss_with_a_warning(model, tmp_path):
    reference = _build(model, _route(), tmp_path)
    victim = min(tmp_path.glob("*.h5"))
    victim.write_bytes(victim.read_bytes()[:5000])
    with pytest.warns(TableCacheWarning, match=rf"contact table file {victim}: unreadable.*rebuilding {victim}"):
        rebuilt = _build(model, _route(), tmp_path)
    assert (rebuilt.cache_hits, rebuilt.cache_misses) == (reference.cache_misses - 1, 1)
    _same_kernel_data(reference, rebuilt)
    assert _build(model, _route(), tmp_path).cache_misses == 0


CASE = """
[vehicle]
name = "crh_trailer"
[run]
distance_m = 500.0
[route]
table_cache = "tables"
[[route.turnouts]]
layout = "A"
start_m = 100.0
"""


def test_case_key_names_the_folder_relative_to_the_case_file(tmp_path):
    path = tmp_path / "study" / "case.toml"
    path.parent.mkdir()
    path.write_text(CASE)
    (case,) = run_variants(path)
    assert case.route.table_cache == "tables"
    assert table_cache_folder(case, path) == tmp_path / "study" / "tables"
    assert table_cache_folder(case, path, tmp_path / "cli") == tmp_path / "cli"     # vtcs run --table-cache
    path.write_text(CASE.replace('"tables"', f'"{tmp_path / "abs"}"'))
    assert table_cache_folder(run_variants(path)[0], path) == tmp_path / "abs"
    path.write_text(CASE.replace('table_cache = "tables"\n', ""))
    assert table_cache_folder(run_variants(path)[0], path) is None          # no cache unless asked
    path.write_text(CASE.replace("table_cache", "table_cahce"))
    with pytest.raises(CaseError, match=r"unknown key 'table_cahce'.*did you mean 'table_cache'"):
        run_variants(path)
    args = build_parser().parse_args(["run", str(path), "--table-cache", "somewhere"])
    assert str(args.table_cache) == "somewhere"
