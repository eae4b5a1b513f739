"""Energy balance of the co-simulation on a run without damping and creep (issue 6, sec. 8)."""

from importlib import resources
from pathlib import Path

import numpy as np
import pytest

import track
import vtcs
from track.profiles import rail_60e1
from vtcs.cases import read_toml
from vtcs.contact import s1002
from vtcs.cosim import WheelsetContactModel
from vtcs.cosim.energy import constraint_power, system_energy
from vtcs.cosim.simulation import CoSimulation
from vtcs.cosim.vehicle_integrator import VehicleIntegrator
from vtcs.cosim.wheel_rail import DIAG_COLUMNS
from vtcs.errors import ModelError
from vtcs.vehicle import Vehicle

UNDAMPED_TRACK = {"fastener.c_z": 0.0, "fastener.c_y": 0.0, "fastener.c_roll": 0.0, "mortar.c_z": 0.0,
                  "mortar.c_y": 0.0}


def conservative_crh_trailer() -> Vehicle:
    """The shipped crh_trailer without its dampers (series dampers, vertical dampers, primary
    damping); bump stops stay (no force within their clearance)."""
    base = vtcs.load_vehicle("crh_trailer")
    root = Path(str(resources.files("vtcs") / "data" / "vehicles" / "crh_trailer"))
    topo = read_toml(root / "topology.toml")
    topo["elements"] = [e for e in topo["elements"]
                        if e["type"] != "maxwell_damper" and not e["name"].startswith("vertical_damper")]
    return Vehicle("crh_conservative", base.parameters.with_values(**{"primary.c_y": 0.0, "primary.c_z": 0.0}), topo)


@pytest.fixture(scope="module")
def undamped_sim_factory():
    car = conservative_crh_trailer()
    w, r = s1002(), rail_60e1()
    # mu = 1e-6: tangential forces below 0.1 N per wheel, i.e. no creep
    contact = WheelsetContactModel.build(w, w, r, r, gauge=1.435, inclination=1 / 40, flange_back=1.360, r0=0.43,
                                         E=2.1e11, nu=0.28, mu=1e-6, n_strips=20, n_cells=20)
    tm = track.SlabTrack.from_toml("crts2", elements_per_bay=2, rotational_mass_scale=2.0)
    tm = tm.with_parameters(**UNDAMPED_TRACK)

    def make(dt=1e-4):
        return CoSimulation(car, contact, tm, 10.0, dt=dt, start=80.0)
    return car, make


@pytest.mark.slow
def test_energy_is_conserved_up_to_the_work_of_the_speed_constraint(undamped_sim_factory):
    """No damping, no creep, ideal track, 10 m/s: the carbody and bogie 1 start with vertical and
    pitch velocities (210 J). Over 0.2 s the vehicle's kinetic energy falls to 36 J (it goes into
    springs, contact and track); the total energy (vehicle kinetic + suspension + weight, track
    kinetic + strain, contact potential) changes by the work of the constant-speed constraint
    ``sum Q V dh/ds`` (up to 3.8 J: without it the balance fails by 1.8 %). Tolerance 0.1 % of
    the initial 210 J: Park's and Zhai's step errors at dt = 1e-4 s and the trapezoidal
    integration of the constraint power sampled every 1 ms (measured 0.04 J, 0.02 %, the same
    at dt = 5e-5 s; with the track started under vertical loads only, the lateral rail loads
    applied at t = 0 gave 0.7 J)."""
    car, make = undamped_sim_factory
    sim = make()
    assert np.abs(sim.cv.C).max() == 0.0
    v0 = np.zeros(sim.cv.n)
    for dof, value in (("carbody.z", 0.1), ("carbody.pitch", 0.01), ("bogie1.z", -0.1)):
        v0[car.dof_names.index(dof)] = value
    sim.integrator = VehicleIntegrator(sim.cv, sim.dt, sim.integrator.x, v0)
    e0 = system_energy(sim)
    injected = 0.5 * v0 @ sim.cv.M @ v0
    assert e0.vehicle_kinetic == pytest.approx(injected, rel=1e-12)
    iq = DIAG_COLUMNS.index("Q")
    chunk, work, p_prev, residuals, changes = 10, 0.0, None, [], []
    for k in range(200):
        code, ran, _, (_, _, _, diag, _) = sim.advance(chunk, decimate=chunk)
        assert code == 0 and ran == chunk
        p = constraint_power(sim, diag[-1, :, :, iq])
        work += 0.5 * chunk * sim.dt * (p + (p if p_prev is None else p_prev))
        p_prev = p
        if (k + 1) % 20 == 0:
            e = system_energy(sim)
            changes.append(e.total - e0.total)
            residuals.append(e.total - e0.total - work)
    assert sim.track.sim.shifts == 0                  # the window did not move: nothing left it
    assert system_energy(sim).vehicle_kinetic < 0.25 * injected
    assert np.max(np.abs(changes)) > 0.01 * injected  # the constraint's work matters at this tolerance
    assert np.max(np.abs(residuals)) < 1e-3 * injected


@pytest.mark.slow
def test_energy_needs_a_centred_wheelset(undamped_sim_factory):
    _, make = undamped_sim_factory
    sim = make()
    x = sim.integrator.x.copy()
    x[sim.cv.wheelset_dofs[0, 1]] = 1e-3            # wheelset 1 displaced 1 mm laterally
    sim.integrator = VehicleIntegrator(sim.cv, sim.dt, x)
    with pytest.raises(ModelError, match="wheelset wheelset1 is not centred"):
        system_energy(sim)
