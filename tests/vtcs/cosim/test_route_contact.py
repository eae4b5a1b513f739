"""Wheel-rail contact along a route with turnouts: stations, blending kernel, plain-line identity,
quasi-static and time-domain passage of the No. 18 turnout, and case-file errors."""

import numpy as np
import pytest
from scipy.optimize import brentq, fsolve

import track
from track.profiles import rail_60e1
from turnouts import KeySection, Panel, PlainLine, Rail, Route, Turnout, no18, no18_parameters
from vtcs.cases.route import RouteSpec, TurnoutSpec
from vtcs.cosim.route_case import build_route
from vtcs.cosim.route_contact import RouteContact, mirrored_table
from vtcs.cosim.route_supports import route_supports
from vtcs.cosim.runner import run_variants
from vtcs.cosim.simulation import CoSimulation
from vtcs.errors import CaseError, ModelError

V = 350 / 3.6
GRID = np.linspace(-0.006, 0.006, 25)         # coarse lateral grid (0.5 mm): fast tables


@pytest.fixture(scope="module")
def model(s1002_contact):
    return s1002_contact(n_strips=12, n_cells=12, table_grid=GRID)


@pytest.fixture(scope="module")
def turnout():
    return no18()


@pytest.fixture(scope="module")
def passage(model, turnout):
    """Stations on the key sections of the No. 18 only (no bisection); about 30 s to build."""
    route = Route.sequence([PlainLine(60.0), turnout, PlainLine(60.0)], turnout.plain)
    return route, RouteContact.build(model, route, max_depth=0, section_dy=1e-4)


@pytest.fixture(scope="module")
def refined(model, passage):
    """The stations of ``passage`` with every interval halved."""
    return RouteContact.build(model, passage[0], max_depth=0, subdivide=1, section_dy=1e-4)


def _plain_turnout(length=10.0):
    head = rail_60e1()
    keys = (KeySection(0.0, head), KeySection(0.5 * length, head), KeySection(length, head))
    return Turnout("plain 'turnout'", length, (Panel("switch", 0.0, length),),
                   (Rail("stock", "left", keys), Rail("stock", "right", keys)), head)


def _static_height(contact, load, s=None):
    """Height [m] at which a centred wheelset carries ``load`` [N] (at route position ``s``)."""
    def fz(z):
        state = np.array([0.0, z, 0, 0, 0, 0, 0, 0])
        return (contact.forces(state, V) if s is None else contact.forces(s, state, V)).wheelset[2] - load
    r = getattr(contact, "model", contact).spin_radius
    return brentq(fz, r - 0.005, r + 0.005, xtol=1e-13)


def test_plain_rail_turnout_is_the_plain_line_bit_for_bit(model):
    """Every station of a "turnout" of plain rails is the plain line's own table, and the route
    kernel gives exactly the plain-line forces (same operations on the same numbers)."""
    t = _plain_turnout()
    rc = RouteContact.build(model, Route.sequence([PlainLine(5.0), t, PlainLine(5.0)], t.plain))
    assert np.all(rc.station_table == 0) and len(rc.tables) == 1
    rng = np.random.default_rng(3)
    for _ in range(20):
        z = model.spin_radius - 6e-5 + rng.uniform(-5e-5, 5e-5)
        state = np.array([rng.uniform(-5e-3, 5e-3), z, rng.uniform(-1e-4, 1e-4),
                          rng.uniform(-1e-3, 1e-3), *rng.uniform(-0.01, 0.01, 4)])
        a, b = model.forces(state, V), rc.forces(rng.uniform(0.0, 20.0), state, V)
        np.testing.assert_array_equal(a.wheelset, b.wheelset)
        np.testing.assert_array_equal(a.rail, b.rail)
        np.testing.assert_array_equal(a.diag, b.diag)


@pytest.mark.slow
def test_blending_kernel_matches_a_numpy_composition(model, passage):
    """Between two stations the kernel equals the composition written out with the Python table
    lookup: per wheel the largest interpenetration interpolated linearly, each station evaluated with
    its height shifted to it (the kernel at the station itself), loads blended (1 - t, t)."""
    _, rc = passage
    i = int(np.flatnonzero((rc.station_table[:-1] != rc.station_table[1:]) & (rc.station_table[:-1] != 0))[5])
    s_a, s_b = rc.stations[i], rc.stations[i + 1]
    t = 0.3
    state = np.array([1.5e-3, rc.model.spin_radius - 6e-5, 2e-4, 1e-3, 0.01, -0.002, 0.001, 0.003])
    got = rc.forces(s_a + t * (s_b - s_a), state, V)
    ref_rail, ref_diag = np.zeros((2, 2)), np.zeros((2, 2))
    for w in range(2):
        p = []
        for k in (i, i + 1):
            look = rc.tables[rc.station_table[k]].lookup(state[0], 0.0)
            l0 = look.values["y_track"][w] - state[0]
            dv = (look.z + look.roll * l0) - (state[1] + state[2] * l0) - look.values["gap"][w]
            p.append(np.nanmax(np.where(look.present[w], dv, np.nan)))
        p_blend = (1 - t) * p[0] + t * p[1]
        for weight, k, pk in ((1 - t, i, p[0]), (t, i + 1, p[1])):
            shifted = state.copy()
            shifted[1] += pk - p_blend
            f = rc.forces(rc.stations[k], shifted, V)
            ref_rail[w] += weight * f.rail[w, :2]
            ref_diag[w] += weight * f.diag[w, :2]
    np.testing.assert_allclose(got.rail[:, :2], ref_rail, rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(got.diag[:, :2], ref_diag, rtol=1e-12, atol=1e-6)


@pytest.mark.slow
def test_forces_are_continuous_in_s_at_every_station(model, passage):
    """Centred wheelset at its static height: the wheel loads 1 um before and after every station of
    the No. 18 differ by < 5 N (the rigid-height slope, up to ~0.5 mm/m, gives ~1 N/um): the blending
    has no jump where one station interval ends and the next begins."""
    _, rc = passage
    z = _static_height(model, 2 * 70e3)
    state = np.array([0.0, z, 0, 0, 0, 0, 0, 0])
    for s in rc.stations[1:-1]:
        q = [rc.forces(s + d, state, V).column("Q") for d in (-1e-6, 1e-6)]
        assert np.abs(q[1] - q[0]).max() < 5.0, s


@pytest.mark.slow
def test_load_transfers_from_stock_to_switch_rail_between_35_and_50_mm(model, passage):
    """Quasi-static passage, centred wheelset (height and roll solved) carrying 70 kN per wheel: the right wheel's
    main contact moves from the stock rail to the switch rail once, where the switch rail's top width
    is between 35 and 50 mm (its lowering goes from 2 mm to 0 there, turnouts/data/no18.toml)."""
    _, rc = passage
    p = no18_parameters()
    tip, radius = p.value("switch.tip_s"), p.value("switch.lead_radius")
    s = 60.0 + np.arange(8.0, 14.0, 0.02)
    rails = []
    pose = np.array([_static_height(model, 2 * 70e3), 0.0])
    for x in s:
        def residual(p, x=x):
            return rc.forces(x, np.array([0.0, p[0], p[1], 0, 0, 0, 0, 0]), V).column("Q") / 70e3 - 1.0
        pose = fsolve(residual, pose, xtol=1e-12)
        f = rc.forces(x, np.array([0.0, pose[0], pose[1], 0, 0, 0, 0, 0]), V)
        np.testing.assert_allclose(f.column("Q"), 70e3, rtol=1e-6)
        rails.append(rc.rail_at(x, "right", f.column("y_rail")[1]))
    change = [k for k in range(1, len(rails)) if rails[k] != rails[k - 1]]
    assert [(rails[k - 1], rails[k]) for k in change] == [("stock", "switch")]
    w = (s[change[0]] - 60.0 - tip) ** 2 / (2 * radius)
    assert 0.035 < w < 0.050


def test_mirrored_table_is_the_table_of_the_mirrored_track(model, turnout):
    """The table of the No. 18 passed trailing (left and right exchanged) built directly equals the
    mirror image of the facing one to the contact search's precision (1e-9 m, 1e-9 rad)."""
    from turnouts import section_rails
    from vtcs.contact.contact_table import contact_table
    from vtcs.contact.geometry import TrackProfiles
    from vtcs.cosim.route_contact import _BracketedGeometry

    s = 10.775
    tables = []
    for t, x in ((turnout, s), (turnout.reversed(), turnout.length - s)):
        sec = section_rails(t, x, dy=1e-4)
        trk = TrackProfiles(sec.left.envelope, sec.right.envelope, gauge=sec.gauge, inclination=0.0,
                            gauge_depth=sec.gauge_depth, rail_origin=sec.rail_origin)
        tables.append(contact_table(_BracketedGeometry(model.geometry.wheelset, trk, dy=1e-4, gap_tolerance=1e-3),
                                    GRID[::4]))
    m, direct = mirrored_table(tables[0]), tables[1]
    np.testing.assert_allclose(m.z, direct.z, atol=1e-9)
    np.testing.assert_allclose(m.roll, direct.roll, atol=1e-9)
    names = ("y_wheel", "y_track", "contact_angle", "rolling_radius", "gap")
    for iy in range(m.y.size):      # slots are labels (assigned along y): compare the contacts as sets
        for w in range(2):
            a, b = ([[t.values[n][iy, 0, w, k] for n in names] for k in np.flatnonzero(t.present[iy, 0, w])]
                    for t in (m, direct))
            np.testing.assert_allclose(sorted(a), sorted(b), atol=1e-9)


@pytest.mark.slow
def test_passage_keeps_wheels_loaded_and_refined_stations_agree(car, model, passage, refined):
    """Rigid car through the No. 18 (facing) at 350 km/h on the slab track with the turnout's supports
    (fasteners, slabs, graded transitions): every wheel load stays positive, and halving every
    station interval changes the extremes of the wheel loads, raw (1 kHz) and low-passed at 100 Hz,
    by less than 5 % of the static wheel load (measured: raw 0.3 kN max, 0.2 kN min; low-passed
    1.5 kN max, 1.0 kN min, of 53.5 kN). Before the nose lowering of docs/theory/turnouts.md
    sec. 4.1 the raw nose-impact peaks scattered by +-20 % between spacings: the rigid height had
    an 8.8 mrad kink there, which stations falling differently on it rounded off differently."""
    from vtcs.signals import lowpass

    route, normal = passage
    tm = track.SlabTrack.from_toml("crts2", elements_per_bay=2, rotational_mass_scale=2.0)
    out = []
    for rc in (normal, refined):
        sim = CoSimulation(car, rc.model, tm, V, start=40.0, route_contact=rc, support=route_supports(route, tm))
        res = sim.run(110.0, progress=False)
        q = np.stack([res[f"wheelset{i}/{side}/Q"] for i in range(1, 5) for side in ("left", "right")])
        assert q.min() > 0
        out.append((q, np.array([lowpass(x, 1000.0, 100.0) for x in q])))
    static = 0.5 * float(-sim.f_static[car.dof_names.index("wheelset1.z")])
    for coarse, fine in zip(out[0], out[1]):
        assert abs(coarse.max() - fine.max()) < 0.05 * static
        assert abs(coarse.min() - fine.min()) < 0.05 * static


def test_support_provider_puts_the_turnout_stiffness_under_the_turnout(turnout):
    tm = track.SlabTrack.from_toml("crts2", elements_per_bay=2)
    route = Route.sequence([PlainLine(30.0), turnout, PlainLine(30.0)], turnout.plain)
    s = np.array([10.0, 40.0, 90.0, 120.0])
    k = route_supports(route, tm)(s)["k_z"]
    base = tm.support_arrays().k_z[0, 0]
    np.testing.assert_array_equal(k[:, [0, 3]], base)
    np.testing.assert_array_equal(k[:, [1, 2]], turnout.support("k_z").values[0])


@pytest.mark.slow
def test_plain_rail_turnout_run_equals_the_plain_line_run(car, model):
    """Time domain: a run over a "turnout" of plain rails (route kernel, every station the plain
    table) gives exactly the channels of the run without a route."""
    tm = track.SlabTrack.from_toml("crts2", elements_per_bay=2, rotational_mass_scale=2.0)
    t = _plain_turnout()
    rc = RouteContact.build(model, Route.sequence([PlainLine(55.0), t, PlainLine(80.0)], t.plain))
    runs = [CoSimulation(car, model, tm, V, start=40.0, route_contact=r).run(30.0, progress=False) for r in (None, rc)]
    for name in ("wheelset1/right/Q", "wheelset4/left/Y", "wheelset2/cg/y", "carbody/cg/acc_z", "bogie1/cg/acc_y"):
        np.testing.assert_array_equal(runs[0][name], runs[1][name])


CASE = """
[vehicle]
name = "crh_trailer"
[run]
speed_kmh = 350.0
distance_m = 500.0
[[route.turnouts]]
layout = "A"
start_m = 100.0
"""


def test_route_case_round_trips_and_bad_input_is_named(tmp_path):
    path = tmp_path / "case.toml"
    path.write_text(CASE)
    (case,) = run_variants(path)
    assert case.route.turnouts == [TurnoutSpec("A", 100.0)]
    (tmp_path / "again.toml").write_text(case.to_toml())
    assert run_variants(tmp_path / "again.toml")[0].route == case.route
    path.write_text(CASE.replace('layout = "A"', 'layout = "b"'))
    with pytest.raises(CaseError, match=r"layout = 'b': unknown layout; expected one of A, B.*did you mean 'B'"):
        run_variants(path)
    path.write_text(CASE.replace("start_m", "start"))
    with pytest.raises(CaseError, match=r"unknown key 'start'.*did you mean 'start_m'"):
        run_variants(path)
    path.write_text(CASE.replace("[[route.turnouts]]", "[route]\nstation_tolerance_um = -1\n[[route.turnouts]]"))
    with pytest.raises(CaseError, match=r"station_tolerance_um = -1.0: must be > 0"):
        run_variants(path)


@pytest.mark.slow
def test_route_building_names_overlaps_and_turnouts_outside_the_run():
    """Building the route (the No. 18 layouts, ~5 s): overlap and a turnout beyond the run are named;
    turnouts given out of order are placed in order after the vehicle's start position."""
    overlap = RouteSpec([TurnoutSpec("A", 100.0), TurnoutSpec("B", 150.0)])
    with pytest.raises(CaseError, match=r"turnouts\[1\] \(layout B, start_m = 150\) overlaps route.turnouts\[0\] "
                                        r"\(layout A, 100-169 m\) by 19 m"):
        build_route(overlap, 50.0, 500.0)
    with pytest.raises(CaseError, match=r"ends at 469 m, beyond the run \(run.distance_m = 450 m\)"):
        build_route(RouteSpec([TurnoutSpec("A", 400.0)]), 50.0, 450.0)
    route = build_route(RouteSpec([TurnoutSpec("B", 300.0), TurnoutSpec("A", 100.0)]), 50.0, 500.0)
    starts = [pl.s_start for pl in route.placements if isinstance(pl.section, Turnout)]
    assert starts == [150.0, 350.0]


@pytest.mark.slow
def test_a_turnout_under_the_starting_vehicle_is_refused(car, passage):
    _, rc = passage
    tm = track.SlabTrack.from_toml("crts2", elements_per_bay=2, rotational_mass_scale=2.0)
    with pytest.raises(ModelError, match=r"first turnout section is at s = 62.00 m but a wheelset starts at "
                                         r"s = 65.00 m; the run must start on plain line"):
        CoSimulation(car, rc.model, tm, V, start=55.0, route_contact=rc)
