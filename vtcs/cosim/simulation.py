"""The vehicle-track co-simulation: flexible or rigid vehicle on the slab track.

Per step (dt = 1e-4 s by default) the numba loop :func:`vtcs.cosim._kernels.cosim_chunk`
evaluates the wheel-rail contact of every wheelset (Kik-Piotrowski + strip-wise FASTSIM
from the tabulated rigid geometry, :mod:`vtcs.cosim.wheel_rail`) from the vehicle state
and the rail state under the wheels (track displacement plus irregularity), advances the
vehicle by Park's method and the track by Zhai's method with those forces. Python runs
once per chunk: it shifts the track window, derives channels and appends them to the
result file.
"""

from __future__ import annotations

import time as _time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ..errors import DerailmentError, DivergenceError, ModelError
from ..vehicle.bodies import DOF_NAMES
from . import _kernels
from .chunk_rows import output_rows, stored_rows
from .compiled import compile_vehicle
from .result import SimulationResult, load_result
from .result_file import ResultWriter
from .route_contact import ROUTE_WORK
from .static import static_wheelset_loads
from .vehicle_integrator import VehicleIntegrator
from .wheel_rail import DIAG_COLUMNS, FLAG_OFF_TABLE

__all__ = ["CoSimulation", "OutputPoint"]

#: length [m] over which the irregularity fades in at the start of a run
FADE_IN_M = 30.0

_DIAG_UNITS = {"Q": "N", "Y": "N", "normal_force": "N", "y_rail": "m", "xi": "1", "eta": "1", "phi": "1/m",
               "n_patches": "1", "flags": "1", "penetration": "m"}


@dataclass(frozen=True)
class OutputPoint:
    """A point whose motion is recorded: ``<body>/<name>/{disp,vel,acc}_{x,y,z}``.

    ``point`` is in the vehicle frame [m]; on a flexible body it must be an output node.
    """

    name: str
    body: str
    point: tuple[float, float, float]


@dataclass
class _Track:
    sim: object
    data: tuple
    started: np.ndarray = field(default_factory=lambda: np.zeros(1, dtype=np.bool_))


class CoSimulation:
    """A vehicle, its wheel-rail contact and a slab track, ready to run.

    Parameters
    ----------
    vehicle : Vehicle
        Wheelsets need DOFs x (optional), y, z, roll, yaw; linear wheel-rail elements are
        ignored (the contact model replaces them).
    contact : WheelsetContactModel
        Wheel-rail contact of every wheelset (same profiles on all wheelsets).
    track : track.SlabTrack
        The track window (its length sets the memory; it moves with the vehicle).
    speed : float
        Running speed [m/s], > 0.
    irregularity : track.irregularity.IrregularitySample or None
        Rail irregularities along the route (None: ideal track).
    dt : float
        Step of both integrators [s].
    outputs : sequence of OutputPoint
        Points recorded besides the bodies' coordinates and the wheel-rail quantities.
    start : float
        Route position [m] of the vehicle centre at t = 0.
    track_substeps : int or None
        Zhai steps of the track per ``dt``; None chooses the smallest stable count. A count
        that puts ``dt / track_substeps`` above the track's stability limit is refused
        (:class:`track.TrackStabilityError` naming the limit).
    route_contact : RouteContact or None
        Contact tables along a route with turnouts (:mod:`vtcs.cosim.route_contact`), built from
        ``contact``; None: plain line with ``contact``'s table.
    support : callable or None
        Supports along the route for the track (``support(s)`` of
        :class:`track.simulation.TrackSimulation`, e.g. :func:`vtcs.cosim.route_supports.route_supports`).
    """

    def __init__(self, vehicle, contact, track, speed: float, irregularity=None, dt: float = 1e-4,
                 outputs=(), start: float = 0.0, track_substeps: int | None = None, route_contact=None,
                 support=None):
        from track.simulation import TrackSimulation

        if not speed > 0:
            raise ModelError(f"co-simulation: speed = {speed!r} m/s must be > 0")
        self.vehicle, self.contact, self.speed, self.dt = vehicle, contact, float(speed), float(dt)
        self.cv = compile_vehicle(vehicle, speed, linear_contact=False)
        self.f_static = static_wheelset_loads(self.cv)
        cv = self.cv
        bodies = {b.name: b for b in vehicle.bodies}
        x_off = np.array([bodies[w].position[0] for w in cv.wheelsets])
        z_ref = np.array([bodies[w].position[2] for w in cv.wheelsets])
        span = x_off.max() - x_off.min()
        if track.length < span + 4 * track.period:
            raise ModelError(f"co-simulation: the track window ({track.length:.1f} m) is too short for the vehicle "
                             f"(wheelsets span {span:.1f} m); it needs at least {span + 4 * track.period:.1f} m")
        self.origin = float(start) - 0.5 * track.length
        sim = TrackSimulation(track, dt=dt, substeps=track_substeps, origin=self.origin, support=support)
        self.s_route = float(start)
        self.route_contact = route_contact
        self.route_data = self._route_data(route_contact, contact, float(start) + x_off)
        self.track = _Track(sim, ())
        self.irregularity = irregularity
        self._front = float(x_off.max())
        self.irr = self._irregularity_arrays(irregularity)
        self.outputs = tuple(outputs)
        self._point_maps = self._output_maps()
        half_track = 0.5 * float(contact.geometry.wheels[0].rail_origin - contact.geometry.wheels[1].rail_origin)
        self.ws = (cv.wheelset_dofs, x_off, z_ref, abs(half_track))
        self._diag_index = np.array([DIAG_COLUMNS.index("Q"), DIAG_COLUMNS.index("penetration")], dtype=np.int64)
        z_eq = self._equilibrium_heights()
        self._check_contact_step(z_eq)
        rail_sag = self._static_track(z_eq)
        x0 = np.zeros(cv.n)
        x0[cv.wheelset_dofs[:, DOF_NAMES.index("z")]] = z_eq - z_ref - rail_sag
        self.integrator = VehicleIntegrator(cv, dt, x0)
        self.steps_done = 0

    # -- set-up ------------------------------------------------------------------------------
    @staticmethod
    def _route_data(route_contact, contact, s_wheels: np.ndarray) -> tuple:
        from .route_contact import plain_route_data

        if route_contact is None:
            return plain_route_data()
        if route_contact.model is not contact:
            raise ModelError("co-simulation: route_contact was built from another contact model than `contact`")
        first, _ = route_contact.turnout_extent
        if s_wheels.max() >= first:
            raise ModelError(f"co-simulation: the first turnout section is at s = {first:.2f} m but a wheelset "
                             f"starts at s = {s_wheels.max():.2f} m; the run must start on plain line")
        return route_contact.kernel_data

    def _irregularity_arrays(self, sample):
        if sample is None:
            return (np.zeros((4, 2)), -1.0e9, 2.0e9)
        s = sample.s
        ds = float(s[1] - s[0])
        if not np.allclose(np.diff(s), ds, rtol=1e-6):
            raise ModelError("co-simulation: the irregularity sample must be equally spaced")
        # the sample is in the track frame (z down, y to the right; track.irregularity): the
        # kernel takes rail tops up and lateral positions to the left (the vehicle frame)
        rows = -np.vstack([sample.left_vertical, sample.right_vertical, sample.left_lateral, sample.right_lateral])
        # zero under the wheels at the start, then faded in over FADE_IN_M (smoothstep): the run
        # starts on ideal track in static equilibrium, not with the irregularity's penetration
        u = np.clip((s - self.s_route - self._front) / FADE_IN_M, 0.0, 1.0)
        rows = rows * (u * u * (3.0 - 2.0 * u))
        return (np.ascontiguousarray(rows), float(s[0]), ds)

    def _axle_loads(self) -> np.ndarray:
        idx = self.cv.wheelset_dofs[:, DOF_NAMES.index("z")]
        return -self.f_static[idx]

    def _equilibrium_heights(self) -> np.ndarray:
        """Height of each wheelset centre above the rails [m] where the contact carries its static
        axle load (Brent's method on z, centred wheelset)."""
        from scipy.optimize import brentq

        out = np.empty(len(self.cv.wheelsets))
        for i, load in enumerate(self._axle_loads()):
            z_ref = self.ws[2][i]
            lo, hi = z_ref - 0.005, z_ref + 0.005       # deep penetration ... lifted
            if not (self._fz(lo) > load and self._fz(hi) < load):
                raise ModelError(f"co-simulation: no wheelset height within 5 mm of {z_ref} m carries the axle load "
                                 f"{load:.0f} N (check r0 against the wheel profile)")
            out[i] = brentq(lambda z, f=load: self._fz(z) - f, lo, hi, xtol=1e-12)
        return out

    #: largest omega * dt of the wheel-rail contact spring on a rail node: the force is exchanged
    #: once per step from predicted states (explicit), so its limit is the explicit one, 2
    #: (docs/theory/cosimulation.md, "Time step")
    CONTACT_OMEGA_DT = 2.0

    def _check_contact_step(self, z_eq: np.ndarray) -> None:
        """Refuse a time step at which the explicit exchange is unstable: the contact's vertical
        tangent stiffness per wheel (at the static load) against the lightest rail node must keep
        ``omega dt <= CONTACT_OMEGA_DT``, ``omega = sqrt(k / m_node)``.

        The track's own stability check (which sets its sub-steps) does not see the contact spring;
        measured on the 2-element bay mesh (rail node 9.9 kg, contact 1.6 GN/m per wheel):
        ``omega dt`` 1.28 (dt = 1e-4 s) and 1.92 (1.5e-4 s) ran with the same wheel loads (35-74 kN),
        2.57 (2e-4 s) gave 0 to 374 kN."""
        sim, h = self.track.sim, 1e-7
        k_wheel = max(-(self._fz(z + h) - self._fz(z - h)) / (4 * h) for z in z_eq)   # both wheels: / 2
        m = sim.model
        m_rail = float(m.matrices[0][m.rail_dof(0, np.arange(m.n_nodes), "w")].min())
        omega = float(np.sqrt(k_wheel / m_rail))
        if omega * self.dt > self.CONTACT_OMEGA_DT:
            raise ModelError(f"co-simulation: dt = {self.dt:g} s is unstable for the wheel-rail exchange: the contact "
                             f"stiffness {k_wheel:.3g} N/m per wheel on a rail node of {m_rail:.3g} kg gives omega dt = "
                             f"{omega * self.dt:.2f} > {self.CONTACT_OMEGA_DT:g}; expected dt <= "
                             f"{self.CONTACT_OMEGA_DT / omega:.3g} s")

    def _fz(self, z: float) -> float:
        return float(self.contact.forces(np.array([0.0, z, 0, 0, 0, 0, 0, 0]), self.speed).wheelset[2])

    def _static_track(self, z_eq: np.ndarray) -> np.ndarray:
        """Start the track in its static deflection under the static wheel-rail loads (vertical,
        lateral and roll moment of the centred wheelsets at the heights ``z_eq``); returns the
        mean rail deflection under each wheelset [m, downwards]."""
        import scipy.sparse.linalg as spla

        from track._kernels import scatter_wheel_loads

        sim = self.track.sim
        _, K, _ = sim.model.matrices
        nw = len(self.cv.wheelsets)
        s = np.repeat(self.s_route + self.ws[1], 2) - self.origin
        rails = np.tile([0, 1], nw).astype(np.int64)
        # the loop's conversion (cosim._kernels): track frame z down, y right
        rail = np.concatenate([self.contact.forces(np.array([0.0, z, 0, 0, 0, 0, 0, 0]), self.speed).rail
                               for z in z_eq])
        f = np.zeros(sim.model.n_dofs)
        scatter_wheel_loads(sim._geom, rails, s, -rail[:, 0], -rail[:, 1], rail[:, 2].copy(), f)
        from track._kernels import gather_rail_response

        sim.x[:] = spla.spsolve(K.tocsc(), f)
        out = np.empty((2 * nw, 3))
        gather_rail_response(sim._geom, rails, s, sim.x, out)
        return out[:, 0].reshape(nw, 2).mean(axis=1)

    def _output_maps(self):
        from ..vehicle.topology import BuildContext

        v = self.vehicle
        ctx = BuildContext(v.parameters, {b.name: b for b in v.bodies}, v.dof_offsets, v.n_dof, "outputs")
        maps = []
        for p in self.outputs:
            body = ctx.body(p.body, f"{p.name}.body")
            T, _ = ctx.point_maps(body, np.asarray(p.point, float))
            maps.append(T)
        return maps

    # -- channels ------------------------------------------------------------------------------
    def channel_units(self) -> dict[str, str]:
        units = {}
        for dof in self.vehicle.dof_names:
            body, q = dof.rsplit(".", 1)
            u = "m" if q in ("x", "y", "z") else "rad" if q in DOF_NAMES else "1"
            units[f"{body}/cg/{q}"] = u
            units[f"{body}/cg/acc_{q}"] = u + "/s^2"
        for p in self.outputs:
            for ax in "xyz":
                units[f"{p.body}/{p.name}/disp_{ax}"] = "m"
                units[f"{p.body}/{p.name}/acc_{ax}"] = "m/s^2"
        for w in self.cv.wheelsets:
            for side in ("left", "right"):
                for c in DIAG_COLUMNS:
                    units[f"{w}/{side}/{c}"] = _DIAG_UNITS.get(c, "1")
                units[f"{w}/{side}/Y_Q"] = "1"
                units[f"{w}/{side}/unloading"] = "1"
                units[f"{w}/{side}/rail_z"] = "m"
                units[f"{w}/{side}/rail_y"] = "m"
            units[f"{w}/axle/H"] = "N"
        return units

    def _channels(self, x, a, diag, rail) -> dict[str, np.ndarray]:
        out = {}
        for k, dof in enumerate(self.vehicle.dof_names):
            body, q = dof.rsplit(".", 1)
            out[f"{body}/cg/{q}"] = x[:, k]
            out[f"{body}/cg/acc_{q}"] = a[:, k]
        for p, T in zip(self.outputs, self._point_maps):
            d, acc = x @ T.T, a @ T.T
            for j, ax in enumerate("xyz"):
                out[f"{p.body}/{p.name}/disp_{ax}"] = d[:, j]
                out[f"{p.body}/{p.name}/acc_{ax}"] = acc[:, j]
        q_static = 0.5 * self._axle_loads()
        for i, w in enumerate(self.cv.wheelsets):
            for s_i, side in enumerate(("left", "right")):
                for c_i, c in enumerate(DIAG_COLUMNS):
                    out[f"{w}/{side}/{c}"] = diag[:, i, s_i, c_i]
                Q = diag[:, i, s_i, DIAG_COLUMNS.index("Q")]
                Y = diag[:, i, s_i, DIAG_COLUMNS.index("Y")]
                with np.errstate(divide="ignore", invalid="ignore"):
                    out[f"{w}/{side}/Y_Q"] = np.where(Q > 0, Y / np.where(Q > 0, Q, 1.0), np.nan)
                out[f"{w}/{side}/unloading"] = (q_static[i] - Q) / q_static[i]
                out[f"{w}/{side}/rail_z"] = -rail[:, i, s_i, 0]
                out[f"{w}/{side}/rail_y"] = -rail[:, i, s_i, 1]
            out[f"{w}/axle/H"] = (diag[:, i, 0, DIAG_COLUMNS.index("Y")] + diag[:, i, 1, DIAG_COLUMNS.index("Y")])
        return out

    # -- checkpoints -------------------------------------------------------------------------
    def checkpoint(self, chunk_steps: int) -> dict[str, np.ndarray]:
        """Everything that changes while the simulation runs, at the current step: the vehicle
        integrator's state and history, the track window's state and position, the working
        arrays of the contact kernels; with the chunk length, so that :meth:`restore` replays the
        window's shifts exactly as they happened."""
        sim = self.track.sim
        cp = {"steps_done": np.int64(self.steps_done), "chunk_steps": np.int64(chunk_steps),
              "n_hist": np.int64(self.integrator.n_hist), "track_started": self.track.started.copy(),
              "sim_xv": sim._xv.copy(), "sim_a": sim.a.copy(), "sim_a_prev": sim.a_prev.copy(), "sim_f": sim._f.copy(),
              "sim_started": np.bool_(sim._started), "sim_t": np.float64(sim.t), "sim_origin": np.float64(sim.origin),
              "sim_shifts": np.int64(sim.shifts), "sim_substeps": np.int64(sim.substeps)}
        for i, arr in enumerate(self.integrator.state):
            cp[f"vehicle_{i}"] = arr.copy()
        for i, arr in enumerate(self.contact.kernel_data[self.contact.KERNEL_WORK:]):
            cp[f"contact_{i}"] = arr.copy()
        for i, arr in enumerate(self.route_data[ROUTE_WORK:]):
            cp[f"route_{i}"] = arr.copy()
        return cp

    def restore(self, cp: dict[str, np.ndarray]) -> None:
        """Continue from a :meth:`checkpoint` of a simulation built from the same inputs: the track
        window is moved through the same shifts (its supports and slabs along the route follow),
        then every changing array is set back. Raises ModelError if the window ends elsewhere."""
        sim, chunk, done = self.track.sim, int(cp["chunk_steps"]), int(cp["steps_done"])
        for b in range(0, done, chunk):       # the window's moves, as advance() made them
            sim.follow(self.s_route + self.speed * b * self.dt)
        if sim.shifts != int(cp["sim_shifts"]) or sim.origin != float(cp["sim_origin"]) or \
                sim.substeps != int(cp["sim_substeps"]):
            raise ModelError(f"checkpoint at step {done}: the track window replays to origin {sim.origin} m, "
                             f"{sim.shifts} shifts, {sim.substeps} sub-steps, not {float(cp['sim_origin'])} m, "
                             f"{int(cp['sim_shifts'])}, {int(cp['sim_substeps'])}: not the same simulation")
        for i, arr in enumerate(self.integrator.state):
            arr[...] = cp[f"vehicle_{i}"]
        for i, arr in enumerate(self.contact.kernel_data[self.contact.KERNEL_WORK:]):
            arr[...] = cp[f"contact_{i}"]
        for i, arr in enumerate(self.route_data[ROUTE_WORK:]):
            arr[...] = cp[f"route_{i}"]
        self.integrator.n_hist = int(cp["n_hist"])
        self.track.started[...] = cp["track_started"]
        sim._xv[...], sim.a[...], sim.a_prev[...], sim._f[...] = cp["sim_xv"], cp["sim_a"], cp["sim_a_prev"], cp["sim_f"]
        sim._started, sim.t = bool(cp["sim_started"]), float(cp["sim_t"])
        self.steps_done = done

    # -- running -------------------------------------------------------------------------------
    def run(self, distance: float, path: str | Path | None = None, output_dt: float = 1e-3, case_toml: str = "",
            attrs: dict | None = None, progress: bool = True, chunk_seconds: float = 0.25,
            limit: float = 0.5, write_seconds: float = 4.0, resume=None, inputs_digest: str = "") -> SimulationResult:
        """Run over ``distance`` [m]; channels every ``output_dt`` [s] streamed to ``path``.

        The numba loop runs ``chunk_seconds`` at a time (the track window follows the vehicle
        between chunks, so the front wheelset must stay on the window within one); the file
        is appended every ``write_seconds`` of simulated time (each append costs a fixed time
        per channel) and at the end, whatever the end.
        Raises :class:`DivergenceError` (time, body, quantity) if the state stops being
        finite or exceeds ``limit`` [m, rad]; the file keeps everything up to then.
        With ``path`` the memory stays constant in ``distance``: the returned result reads its
        channels from the file (:class:`vtcs.cosim.result.FileChannels`); without, it holds them.
        The file is written in parts, each with a :meth:`checkpoint` (:mod:`.result_file`): a kill
        loses at most the last ``write_seconds``; ``resume`` (a :class:`.result_file.PartsState` of
        a run of the same inputs, ``inputs_digest``) continues from its last checkpoint.
        """
        if not distance > 0:
            raise ModelError(f"co-simulation: distance = {distance!r} m must be > 0")
        dt, V = self.dt, self.speed
        decimate = max(1, int(round(output_dt / dt)))
        chunk = decimate * max(1, int(round(chunk_seconds / dt)) // decimate)
        m = self.track.sim.model
        free = 0.5 * m.length - m.period - self._front - m.element_length
        if V * chunk * dt > free:
            raise ModelError(f"co-simulation: chunk_seconds = {chunk_seconds} s moves the vehicle "
                             f"{V * chunk * dt:.1f} m; the track window lets the front wheelset run {free:.1f} m "
                             f"between window shifts (expected chunk_seconds <= {free / V:.3f} s)")
        total = int(round(distance / V / dt))
        if self.irregularity is not None:     # refused, not extrapolated with its last slope
            s_irr, rear = self.irregularity.s, self.s_route + float(self.ws[1].min())
            need = self.s_route + V * total * dt + self._front
            if s_irr[-1] < need or s_irr[0] > rear:
                raise ModelError(f"co-simulation: the irregularity covers s = {s_irr[0]:.1f} .. {s_irr[-1]:.1f} m; "
                                 f"this run needs {rear:.1f} .. {need:.1f} m (start {self.s_route:.1f} m, distance "
                                 f"{distance:.1f} m, wheelsets {float(self.ws[1].min()):+.1f} .. {self._front:+.1f} m)")
        units = self.channel_units()
        meta = {"speed": V, "dt": dt, "distance": distance, **(attrs or {})}
        if resume is not None:
            if path is None or int(resume.checkpoint["chunk_steps"]) != chunk:
                raise ModelError("co-simulation: resume needs the result path and the same chunk length")
            self.restore(resume.checkpoint)
        writer = ResultWriter(path, units, case_toml, meta, resume, inputs_digest) if path else None
        collected: dict[str, list] = {k: [] for k in units}
        times: list[np.ndarray] = []
        integ = self.integrator
        lim = np.full(self.cv.n, float(limit))
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=round(distance), unit="m", desc=f"{V * 3.6:.0f} km/h",
                       initial=round(V * self.steps_done * dt))
        done, status, message = self.steps_done, "complete", ""
        first = self.steps_done
        pending: list[tuple[np.ndarray, dict]] = []

        def flush():
            if writer and pending:
                writer.append(np.concatenate([p[0] for p in pending]),
                              {key: np.concatenate([p[1][key] for p in pending]) for key in units},
                              self.checkpoint(chunk))
            pending.clear()

        t_wall = _time.perf_counter()
        try:
            while done < total:
                steps = min(chunk, total - done)
                t0 = self.steps_done * dt
                code, ran, bad, (ox, _, oa, od, orl) = self.advance(steps, decimate, lim)
                k, t = stored_rows(code, ran, decimate, bad >= 0, t0, dt)
                ch = self._channels(ox[:k], oa[:k], od[:k], orl[:k])
                if writer:
                    pending.append((t, ch))
                    if sum(len(p[0]) for p in pending) * decimate * dt >= write_seconds - 0.5 * decimate * dt:
                        flush()
                else:
                    times.append(t)
                    for key, val in ch.items():
                        collected[key].append(val)
                done += ran
                if bar:      # from the position, not summed rounded increments (ended at 395 of 400 m)
                    bar.update(round(V * done * dt) - bar.n)
                if code != _kernels.OK:
                    status = "diverged"
                    message = self._divergence(integ.x, self.steps_done * dt, code, bad, limit)
                    break
                off_table = self._off_table(ox[:k], od[:k], t)
                if off_table:
                    status, message = "derailed", off_table
                    break
            flush()     # the last buffer: a failed write here fails the run like any other
        except KeyboardInterrupt:
            status, message = "interrupted", f"interrupted at t = {self.steps_done * dt:.4f} s ({V * self.steps_done * dt:.1f} m)"
            raise
        except BaseException as exc:   # a full disk, a bug: the file must not claim "complete"
            status, message = "failed", f"stopped at t = {self.steps_done * dt:.4f} s: {type(exc).__name__}: {exc}"
            raise
        finally:
            try:        # after an interrupt or an error: what is pending, if it can still be written
                flush()
            except OSError:
                pending.clear()
            if bar:
                bar.close()
            wall = _time.perf_counter() - t_wall
            meta.update(wall_time=wall, real_time_factor=((done - first) * dt) / wall if wall > 0 else np.nan)
            if writer:
                writer.close(status, message, wall_time=meta["wall_time"], real_time_factor=meta["real_time_factor"])
        if writer:   # constant memory: the channels stay in the file
            result = replace(load_result(path), units=units, status=status, message=message, attrs=meta)
        else:
            result = SimulationResult(np.concatenate(times) if times else np.zeros(0),
                                      {k: np.concatenate(v) if v else np.zeros(0) for k, v in collected.items()},
                                      units, status, message, meta, None)
        if status == "diverged":
            raise DivergenceError(message + (f"; results up to then are in {path}" if path else ""))
        if status == "derailed":
            raise DerailmentError(message + (f"; results up to then are in {path}" if path else ""))
        return result

    def _off_table(self, x: np.ndarray, diag: np.ndarray, t: np.ndarray) -> str:
        """Why the run must stop because a wheel left its contact table in these output rows
        (the flange climbed past the table, or the table is narrower than the motion), else ""."""
        flags = diag[..., DIAG_COLUMNS.index("flags")].astype(np.int64) & FLAG_OFF_TABLE
        hit = np.argwhere(flags)
        if hit.size == 0:
            return ""
        row, w, side = (int(v) for v in hit[0])
        iy = int(self.ws[0][w, DOF_NAMES.index("y")])
        y = f" at wheelset y = {1e3 * x[row, iy]:.1f} mm" if iy >= 0 else ""
        return (f"derailed at t = {t[row]:.4f} s: the {('left', 'right')[side]} wheel of {self.cv.wheelsets[w]} left "
                f"the contact table{y} (flange climb past the table's lateral range, or a table too narrow for "
                f"the motion: widen [contact] table_half_width_mm to tell them apart)")

    def advance(self, steps: int, decimate: int = 1, limit=0.5):
        """Advance vehicle and track by ``steps`` steps from the current state (the numba loop).

        Returns ``(code, ran, bad, (x, v, a, diag, rail))``: the kernel's status, the steps
        run, the wheelset whose forces failed (-1 if none) and the states every ``decimate``
        steps (and a diverged state in the row after them: :mod:`.chunk_rows`). ``limit`` [m, rad]
        is a scalar or one value per DOF. Used by :meth:`run` and
        by diagnostics that need the state between steps (:mod:`vtcs.cosim.energy`).
        """
        integ, sim = self.integrator, self.track.sim
        nw, n, dt, V = len(self.cv.wheelsets), self.cv.n, self.dt, self.speed
        rows = output_rows(steps, decimate)
        ox, ov, oa = (np.zeros((rows, n)) for _ in range(3))
        od = np.zeros((rows, nw, 2, len(DIAG_COLUMNS)))
        orl = np.zeros((rows, nw, 2, 3))
        s_now = self.s_route + V * self.steps_done * dt
        sim.follow(s_now)
        ws = (*self.ws, s_now, sim.origin)
        tr = (sim.substeps, sim.dt / sim.substeps, sim.psi, sim.phi, sim._op, sim._minv, sim._f, sim._xv,
              sim.a, sim.a_prev, sim._geom, self.track.started)
        lim = np.broadcast_to(np.asarray(limit, float), (n,)).copy()
        code, ran, integ.n_hist, bad = _kernels.cosim_chunk(
            integ.data, integ.state, integ.n_hist, dt, steps, decimate, lim, self.f_static, ws,
            self.contact.kernel_data, self.route_data, V, tr, self.irr, self._diag_index, ox, ov, oa, od, orl)
        self.steps_done += ran
        return code, ran, bad, (ox, ov, oa, od, orl)

    def _divergence(self, x, t, code, wheelset, limit) -> str:
        if wheelset >= 0:
            return (f"simulation diverged at t = {t:.4f} s: wheel-rail forces of {self.cv.wheelsets[wheelset]} "
                    f"are not finite")
        bad = np.flatnonzero(~np.isfinite(x))
        i = int(bad[0]) if bad.size else int(np.argmax(np.abs(x)))
        body, q = self.vehicle.dof_names[i].rsplit(".", 1)
        what = "is not finite" if code == _kernels.NOT_FINITE else f"= {x[i]:.4g} exceeds the limit {limit:g}"
        return f"simulation diverged at t = {t:.4f} s: {body} {q} {what}"
