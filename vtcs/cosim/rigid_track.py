"""Time integration on rigid, ideal track with the linear wheel-rail model.

The verification path of the co-simulation: the same compiled vehicle and Park
loop, with the linear creep forces in ``C`` and ``K``; the nonlinear suspension
elements (series dampers with blow-off, bump stops) act in full. Its result must
agree with the eigen-analysis (decay below and growth above the SBP).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import DivergenceError
from . import _kernels
from .chunk_rows import output_rows, stored_rows
from .compiled import compile_vehicle
from .result import SimulationResult
from .result_file import ResultWriter
from .vehicle_integrator import VehicleIntegrator

__all__ = ["simulate_rigid_track"]

_QUANTITY = {"x": "m", "y": "m", "z": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}


def _dof_channels(vehicle) -> tuple[list[str], dict[str, str]]:
    names, units = [], {}
    for dof in vehicle.dof_names:
        body, q = dof.rsplit(".", 1)
        u = _QUANTITY.get(q, "1")
        for prefix, suffix in (("", ""), ("vel_", "/s"), ("acc_", "/s^2")):
            name = f"{body}/cg/{prefix}{q}"
            names.append(name)
            units[name] = u + suffix
    return names, units


def simulate_rigid_track(vehicle, speed: float, duration: float, dt: float = 1e-4, x0=None, v0=None, s0=None,
                         output_dt: float = 1e-3, path: str | Path | None = None, case_toml: str = "",
                         chunk_steps: int = 5000, limit: float = 1.0) -> SimulationResult:
    """Simulate ``vehicle`` at ``speed`` [m/s] for ``duration`` [s] on rigid track.

    Parameters
    ----------
    vehicle : Vehicle
        Needs linear wheel-rail elements.
    speed, duration, dt, output_dt : float
        Running speed [m/s], simulated time, time step and output interval [s].
    x0, v0, s0 : ndarray, optional
        Initial coordinates, velocities and series-damper elongations (a disturbance).
    path : str or Path, optional
        Result file, written as the run goes.
    chunk_steps : int
        Steps per numba call between writes.
    limit : float
        Largest admissible coordinate [m or rad]; beyond it the run stops as diverged.

    Returns
    -------
    SimulationResult
        Channels ``<body>/cg/<dof>``, ``vel_<dof>``, ``acc_<dof>``.

    Raises
    ------
    DivergenceError
        With time, body and quantity; the channels up to then are in the file.
    """
    if not duration > 0 or not dt > 0 or not output_dt >= dt:
        raise ValueError(f"simulate_rigid_track: duration = {duration}, dt = {dt}, output_dt = {output_dt}: "
                         f"need duration > 0, dt > 0, output_dt >= dt")
    cv = compile_vehicle(vehicle, speed, linear_contact=True)
    integ = VehicleIntegrator(cv, dt, x0, v0, s0)
    decimate = max(1, int(round(output_dt / dt)))
    chunk = decimate * max(1, chunk_steps // decimate)
    total = int(round(duration / dt))
    names, units = _dof_channels(vehicle)
    n, m = cv.n, cv.mx_rows.shape[0]
    writer = ResultWriter(path, units, case_toml, {"speed": speed, "dt": dt}) if path else None
    times, blocks = [], []
    lim = np.full(n, float(limit))
    done, status, message = 0, "complete", ""
    try:
        while done < total:
            steps = min(chunk, total - done)
            rows = output_rows(steps, decimate)
            out = [np.zeros((rows, n)) for _ in range(3)] + [np.zeros((rows, m))]
            code, ran, integ.n_hist = _kernels.rigid_track_chunk(integ.data, integ.state, integ.n_hist, dt, steps,
                                                                 decimate, lim, *out)
            k, t = stored_rows(code, ran, decimate, False, done * dt, dt)
            block = np.hstack([out[0][:k], out[1][:k], out[2][:k]])
            times.append(t)
            blocks.append(block)
            if writer:
                writer.append(t, _columns(block, names, n))
            done += ran
            if code != _kernels.OK:
                status = "diverged"
                message = _divergence_message(vehicle, integ.x, done * dt, code, limit)
                break
    except KeyboardInterrupt:
        status, message = "interrupted", f"interrupted at t = {done * dt:.4f} s"
        raise
    finally:
        if writer:
            writer.close(status, message)
    time = np.concatenate(times) if times else np.zeros(0)
    data = np.vstack(blocks) if blocks else np.zeros((0, 3 * n))
    result = SimulationResult(time, _columns(data, names, n), units, status, message,
                              {"speed": speed, "dt": dt}, Path(path) if path else None)
    if status == "diverged":
        raise DivergenceError(message + (f"; results up to then are in {path}" if path else ""))
    return result


def _columns(block: np.ndarray, names: list[str], n: int) -> dict[str, np.ndarray]:
    # names are ordered dof-major (x, vel_x, acc_x per dof); block is [x | v | a]
    out = {}
    for i in range(n):
        for j in range(3):
            out[names[3 * i + j]] = block[:, j * n + i]
    return out


def _divergence_message(vehicle, x: np.ndarray, t: float, code: int, limit: float) -> str:
    bad = np.flatnonzero(~np.isfinite(x))
    i = int(bad[0]) if bad.size else int(np.argmax(np.abs(x)))
    body, q = vehicle.dof_names[i].rsplit(".", 1)
    what = "is not finite" if code == _kernels.NOT_FINITE else f"= {x[i]:.4g} exceeds the limit {limit:g}"
    return f"simulation diverged at t = {t:.4f} s: {body} {q} {what}"
