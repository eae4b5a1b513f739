"""Profile of one co-simulation step of the diamond-mode case: where the time goes.

Run:  python benchmarks/profile_cosim.py [--variant worn] [--modal-dir DIR] [-o profile.json]

numba has no profiler, so the step is taken apart: the case runs ``--warm`` metres into the
irregular track, then ``--steps`` steps are recorded with every state written (decimation 1).
Each component of the loop body is then timed in isolation in a numba loop over the recorded
inputs (least CPU time of ``--repeat``: the machine is shared, CPU time is what a free core
gives): the wheel-rail loads of the vehicle (and inside them the table look-up,
Kik-Piotrowski normal contact and FASTSIM per patch), the track's Zhai step with its
rail gathers and load scatter, and the vehicle's Park step. The whole chunk kernel is timed on
the same steps, and ``CoSimulation.run`` over ``--distance`` metres for the Python share.
Work is counted: contact slots, patches, strips and cells per step.
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

from track._kernels import gather_rail_response, scatter_wheel_loads, structured_residual, zhai_substeps
from vtcs.contact._geometry_kernels import table_lookup
from vtcs.contact._kernels import _minimum, kp_normal, modified_fastsim_patch
from vtcs.cosim import _kernels
from vtcs.cosim._wheel_rail_kernels import wheelset_forces
from vtcs.cosim.runner import run_variants
from vtcs.cosim.runner import build_simulation


def _best(fn, repeat: int) -> float:
    """Least CPU time of ``repeat`` calls [s] (CPU, not wall: the machine is shared)."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


@njit
def _loads_loop(dofs, z_ref, half_track, xp, vp, resp, s_w, irr_data, V, cd, diag_index, f_static, fz, fy, mx,
                k_n, diag_all):
    f_ext = np.empty(xp.shape[1])
    for k in range(xp.shape[0]):
        f_ext[:] = f_static
        _kernels.wheel_rail_loads(dofs, z_ref, half_track, xp[k], vp[k], resp[k], s_w[k], irr_data, V, cd,
                                  diag_index, f_ext, fz, fy, mx, k_n, diag_all)


@njit
def _rel_loop(dofs, z_ref, half_track, xp, vp, resp, s_w, irr_data, V, rel):
    q6, qd6, irv = np.empty(6), np.empty(6), np.empty(8)
    for k in range(xp.shape[0]):
        for i in range(dofs.shape[0]):
            _kernels.relative_state(dofs[i], z_ref[i], half_track, xp[k], vp[k], resp[k, 2 * i], resp[k, 2 * i + 1],
                                    s_w[k, 2 * i], irr_data, V, q6, qd6, irv, rel[k, i])


@njit
def _wheelset_loop(cd, rel, V, out_ws, out_rail, out_diag):
    for k in range(rel.shape[0]):
        for i in range(rel.shape[1]):
            wheelset_forces(cd, rel[k, i], V, out_ws, out_rail, out_diag)


@njit
def _lookup_loop(cd, rel):
    for k in range(rel.shape[0]):
        for i in range(rel.shape[1]):
            table_lookup(cd[0], cd[1], cd[2], cd[3], cd[4], rel[k, i, 0], cd[1][0], cd[10], cd[11], cd[12])


@njit
def _kp_loop(s, g, inv_r, delta, params, g_fun, dg_fun, patch_y, patch_xl, patch_w, patch_info):
    for k in range(s.shape[0]):
        kp_normal(s[k], g[k], inv_r[k], delta[k], params[0], params[1], params[9], params[10], g_fun, dg_fun,
                  patch_y, patch_xl, patch_w, patch_info)


@njit
def _fastsim_loop(y_rel, xl, w, creep, N, params, ku, kC, px, py, pz, slip, res):
    for k in range(y_rel.shape[0]):
        modified_fastsim_patch(y_rel[k], xl[k], w[k], int(params[5]), creep[k, 0], creep[k, 1], creep[k, 2],
                               params[2], params[3], N[k], int(params[6]), params[13] != 0.0, ku, kC, px, py, pz,
                               slip, res)


@njit
def _track_loop(n_steps, h, psi, phi, op, minv, f, xv, a, a_prev, geom, rails, s_loc, fz, fy, mx, g):
    n = minv.shape[0]
    for _ in range(n_steps):
        for r in range(4):
            gather_rail_response(geom, rails, s_loc, xv[:n], g)
        for r in range(4):
            gather_rail_response(geom, rails, s_loc, xv[:n], g)
        f[:] = 0.0
        scatter_wheel_loads(geom, rails, s_loc, fz, fy, mx, f)
        zhai_substeps(1, h, psi, phi, True, op, minv, f, xv, a, a_prev)


@njit
def _zhai_only(n_steps, h, psi, phi, op, minv, f, xv, a, a_prev):
    for _ in range(n_steps):
        zhai_substeps(1, h, psi, phi, True, op, minv, f, xv, a, a_prev)


@njit
def _residual_only(n_steps, op, minv, f, xv, a):
    for _ in range(n_steps):
        structured_residual(op, minv, f, xv, a)


@njit
def _vehicle_loop(vd, st, dt, f_ext, n_steps):
    for _ in range(n_steps):
        _kernels.vehicle_step(vd, st, 3, dt, f_ext)


def _copy(obj):
    if isinstance(obj, np.ndarray):
        return obj.copy()
    if isinstance(obj, tuple):
        return tuple(_copy(o) for o in obj)
    return obj


def build(args):
    case = next(c for c in run_variants(args.case) if c.variant == args.variant)
    sim, _ = build_simulation(case, Path(args.modal_dir))
    return sim


def record(sim, warm: float, steps: int):
    """Run ``warm`` metres, then ``steps`` steps with every state written."""
    sim.run(warm, progress=False, chunk_seconds=0.25)
    integ, tsim = sim.integrator, sim.track.sim
    nw, n = len(sim.cv.wheelsets), sim.cv.n
    snapshot = (_copy(integ.state), integ.n_hist, _copy((tsim._xv, tsim.a, tsim.a_prev, tsim._f)),
                sim.track.started.copy())
    ox, ov, oa = (np.zeros((steps, n)) for _ in range(3))
    od = np.zeros((steps, nw, 2, 10))
    orl = np.zeros((steps, nw, 2, 3))
    s_now = sim.s_route + sim.speed * round(warm / sim.speed / sim.dt) * sim.dt
    tsim.follow(s_now)
    ws = (*sim.ws, s_now, tsim.origin)
    args = (ws, sim.contact.kernel_data, sim.speed, _track_tuple(sim), sim.irr, sim._diag_index)

    def chunk(out=(ox, ov, oa, od, orl)):
        return _kernels.cosim_chunk(integ.data, integ.state, integ.n_hist, sim.dt, steps, 1, np.full(n, 0.5),
                                    sim.f_static, *args, *out)

    def restore():
        st, nh, trk, started = snapshot
        for dst, src in zip(integ.state, st):
            dst[...] = src
        integ.n_hist = nh
        for dst, src in zip((tsim._xv, tsim.a, tsim.a_prev, tsim._f), trk):
            dst[...] = src
        sim.track.started[...] = started

    code, ran, _, _ = chunk()
    assert code == 0 and ran == steps, (code, ran)
    restore()
    return dict(x=ox, v=ov, a=oa, diag=od, rail=orl, s_now=s_now, chunk=chunk, restore=restore)


def _track_tuple(sim):
    t = sim.track.sim
    return (t.substeps, t.dt / t.substeps, t.psi, t.phi, t._op, t._minv, t._f, t._xv, t.a, t.a_prev, t._geom,
            sim.track.started)


def contact_inputs(sim, rec):
    """Predicted vehicle state, rail response and wheel positions of steps 1.. of the record."""
    dt, V = sim.dt, sim.speed
    xp = rec["x"][:-1] + dt * rec["v"][:-1] + 0.5 * dt * dt * rec["a"][:-1]
    vp = rec["v"][:-1] + dt * rec["a"][:-1]
    nw = len(sim.cv.wheelsets)
    resp = np.ascontiguousarray(rec["rail"][1:].reshape(-1, 2 * nw, 3))
    k = np.arange(2, rec["x"].shape[0] + 1)[:, None]
    s_w = np.repeat(rec["s_now"] + V * k * dt + sim.ws[1][None, :], 2, axis=1)
    return xp, vp, resp, np.ascontiguousarray(s_w)


def profile_contact(sim, rec, repeat):
    xp, vp, resp, s_w = contact_inputs(sim, rec)
    steps, nw = xp.shape[0], len(sim.cv.wheelsets)
    cd, V = sim.contact.kernel_data, sim.speed
    scratch = [np.empty(2 * nw) for _ in range(4)]
    diag_all = np.empty((nw, 2, 10))
    rel = np.zeros((steps, nw, 8))
    _rel_loop(sim.ws[0], sim.ws[2], sim.ws[3], xp, vp, resp, s_w, sim.irr, V, rel)
    def run():
        _loads_loop(sim.ws[0], sim.ws[2], sim.ws[3], xp, vp, resp, s_w, sim.irr, V, cd, sim._diag_index, sim.f_static,
                    *scratch, diag_all)

    t_loads = _best(run, repeat) / steps
    out = (np.empty(6), np.empty((2, 3)), np.empty((2, 10)))
    t_ws = _best(lambda: _wheelset_loop(cd, rel, V, *out), repeat) / steps
    t_look = _best(lambda: _lookup_loop(cd, rel), repeat) / steps
    kp, fs, counts = _capture_patches(cd, rel, V)
    params = cd[5]
    sc = tuple(np.zeros_like(cd[i]) for i in (13, 14, 15, 16))
    t_kp = _best(lambda: _kp_loop(*kp, params, cd[6], cd[7], *sc), repeat)
    fsc = tuple(np.zeros_like(cd[i]) for i in (17, 18, 19, 20))
    t_fs = _best(lambda: _fastsim_loop(*fs, params, cd[8], cd[9], *fsc, np.empty(9)), repeat)
    n_kp, n_fs = kp[0].shape[0], fs[0].shape[0]
    return {
        "wheel_rail_loads_us_per_step": 1e6 * t_loads,
        "wheelset_forces_us_per_step": 1e6 * t_ws,
        "table_lookup_us_per_step": 1e6 * t_look,
        "kp_normal_us_per_slot": 1e6 * t_kp / n_kp,
        "kp_normal_us_per_step": 1e6 * t_kp / steps,
        "modified_fastsim_us_per_patch": 1e6 * t_fs / n_fs,
        "modified_fastsim_us_per_step": 1e6 * t_fs / steps,
        **{k: v / steps for k, v in counts.items()},
    }


def _capture_patches(cd, rel, V):
    """Per loaded slot: separation function and penetration (KP input); per patch: strips and creepages."""
    out = (np.empty(6), np.empty((2, 3)), np.empty((2, 10)))
    kp = ([], [], [], [])
    fs = ([], [], [], [], [])
    counts = {"slots_loaded_per_step": 0.0, "patches_per_step": 0.0, "cells_per_step": 0.0,
              "sliding_cells_per_step": 0.0}
    params = cd[5]
    n_strips, nx = cd[13].shape[1], int(params[5])
    for k in range(rel.shape[0]):
        for i in range(rel.shape[1]):
            wheelset_forces(cd, rel[k, i], V, *out)
            # the scratch arrays hold the last loaded slot of the right wheel (or the left one)
            n_p = int(out[2][1, 7]) or int(out[2][0, 7])
            counts["slots_loaded_per_step"] += int(out[2][0, 7] > 0) + int(out[2][1, 7] > 0)
            counts["patches_per_step"] += out[2][0, 7] + out[2][1, 7]
            counts["cells_per_step"] += (out[2][0, 7] + out[2][1, 7]) * n_strips * nx
            if n_p == 0:
                continue
            s, g, inv_r = cd[23].copy(), cd[24].copy(), cd[25].copy()
            info, op = cd[16], cd[21]
            kmin = int(np.argmin(g))
            delta = info[0, 1] + _minimum(s, g, kmin)[1]
            for lst, val in zip(kp, (s, g, inv_r, delta)):
                lst.append(val)
            for q in range(1):  # row 0 is the last loaded slot's first patch; earlier slots' rows are overwritten
                if not cd[14][q].sum() > 0.0:
                    continue
                y_rel = cd[13][q] - info[q, 2]
                fs[0].append(y_rel)
                fs[1].append(cd[14][q].copy())
                fs[2].append(np.full(n_strips, cd[15][q]))
                fs[3].append(op[q, 4:7].copy())
                fs[4].append(info[q, 0])
                counts["sliding_cells_per_step"] += (1.0 - op[q, 12]) * n_strips * nx
    return tuple(np.array(v) for v in kp), tuple(np.array(v) for v in fs), counts


def profile_track(sim, repeat, steps=2000):
    t = sim.track.sim
    nw = len(sim.cv.wheelsets)
    xv, a, a_prev, f = t._xv.copy(), t.a.copy(), t.a_prev.copy(), t._f.copy()
    rails = np.tile([0, 1], nw).astype(np.int64)
    s_loc = np.repeat(0.5 * t.model.length + sim.ws[1], 2)
    fz = np.full(2 * nw, 7e4)
    g = np.empty((2 * nw, 3))
    h = t.dt / t.substeps
    full = _best(lambda: _track_loop(steps, h, t.psi, t.phi, t._op, t._minv, f, xv, a, a_prev, t._geom, rails,
                                     s_loc, fz, 0 * fz, 0 * fz, g), repeat) / steps
    zhai = _best(lambda: _zhai_only(steps, h, t.psi, t.phi, t._op, t._minv, f, xv, a, a_prev), repeat) / steps
    resid = _best(lambda: _residual_only(steps, t._op, t._minv, f, xv, a), repeat) / steps
    return {"track_dofs": int(t.a.shape[0]), "substeps": int(t.substeps),
            "track_step_with_gathers_us": 1e6 * full, "zhai_step_us": 1e6 * zhai, "residual_us": 1e6 * resid}


def profile_vehicle(sim, repeat, steps=5000):
    integ = sim.integrator
    st = _copy(integ.state)
    f = sim.f_static.copy()
    t = _best(lambda: _vehicle_loop(integ.data, st, sim.dt, f, steps), repeat) / steps
    return {"vehicle_dofs": int(sim.cv.n), "vehicle_step_us": 1e6 * t}


def profile_chunk(rec, steps, repeat):
    def run():
        rec["restore"]()
        rec["chunk"]()
    return {"cosim_chunk_us_per_step": 1e6 * _best(run, repeat) / steps}


def profile_run(args, path=None):
    """``CoSimulation.run`` as the case runs it, and the share of the numba chunk kernel in it."""
    sim = build(args)
    kernel = _kernels.cosim_chunk
    spent = [0.0]

    def timed(*a):
        t0 = time.process_time()
        out = kernel(*a)
        spent[0] += time.process_time() - t0
        return out

    _kernels.cosim_chunk = timed
    try:
        t0, c0 = time.perf_counter(), time.process_time()
        res = sim.run(args.distance, path=path, progress=False)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    finally:
        _kernels.cosim_chunk = kernel
    steps = round(args.distance / sim.speed / sim.dt)
    return {"run_distance_m": args.distance, "run_cpu_us_per_step": 1e6 * cpu / steps,
            "run_kernel_cpu_us_per_step": 1e6 * spent[0] / steps,
            "run_python_cpu_us_per_step": 1e6 * (cpu - spent[0]) / steps,
            "run_real_time_factor_cpu": float(res.time[-1] / cpu),
            "run_real_time_factor_wall": float(res.time[-1] / wall)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="examples/diamond_mode/case.toml")
    ap.add_argument("--variant", default="worn")
    ap.add_argument("--modal-dir", default="results/diamond", help="folder holding (or receiving) carbody.h5")
    ap.add_argument("--warm", type=float, default=100.0, help="metres run before recording")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--distance", type=float, default=100.0, help="metres of the timed CoSimulation.run")
    ap.add_argument("-o", "--output", default=None)
    args = ap.parse_args()
    sim = build(args)
    rec = record(sim, args.warm, args.steps)
    out = {"machine": platform.processor() or platform.machine(), "variant": args.variant}
    out.update(profile_chunk(rec, args.steps, args.repeat))
    rec["restore"]()
    out.update(profile_contact(sim, rec, args.repeat))
    out.update(profile_track(sim, args.repeat))
    out.update(profile_vehicle(sim, args.repeat))
    with tempfile.TemporaryDirectory() as tmp:
        out.update(profile_run(args, Path(tmp) / "run.h5"))
    print(json.dumps(out, indent=2))
    if args.output:
        with open(args.output, "w") as fh:
            json.dump(out, fh, indent=2)


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
