"""Benchmark: co-simulation step cost (crh_trailer, 8 wheels KP + FASTSIM, CRTS II window).

Run:  python benchmarks/bench_cosim.py [--flexible car.h5] [-o results.json]
      python benchmarks/bench_cosim.py --case examples/diamond_mode/case.toml --modal-dir DIR
                                       [--distance 4000] [-o results.json]

Without ``--case``: microseconds per step and the real-time factor (simulated / wall time)
for the default discretisation (30 x 30 FASTSIM cells, 3 rail elements per fastener bay) and
the fast one (20 x 20, 2 per bay with rotational mass scaling 2), on the rigid (or
``--flexible``) carbody. With ``--case``: every variant of the run case as ``vtcs run`` builds
it (``DIR/carbody.h5`` is the ModalBody; built there if missing), over ``--distance`` metres.
Each timed run is a fresh simulation after a short one that loads the compiled kernels; CPU
time is reported beside wall time because the machine is shared (on a free core they agree).
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

import track
import vtcs
from track.irregularity import generate, spectrum
from track.profiles import rail_60e1
from vtcs.contact import s1002
from vtcs.cosim import WheelsetContactModel
from vtcs.cosim.simulation import CoSimulation


def _timed_run(sim, distance: float, path=None) -> dict:
    t0, c0 = time.perf_counter(), time.process_time()
    res = sim.run(distance, path=path, progress=False)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    steps = round(distance / sim.speed / sim.dt)
    return {"distance_m": distance, "steps": steps, "us_per_step_wall": 1e6 * wall / steps,
            "us_per_step_cpu": 1e6 * cpu / steps, "real_time_factor_wall": float(res.time[-1] / wall),
            "real_time_factor_cpu": float(res.time[-1] / cpu)}


def measure(car, cells: int, per_bay: int, scale: float, distance: float = 100.0) -> dict:
    w, r = s1002(), rail_60e1()
    cm = WheelsetContactModel.build(w, w, r, r, gauge=1.435, inclination=1 / 40, flange_back=1.360,
                                    r0=car.parameters.value("w1.r0"), E=2.1e11, nu=0.28, mu=0.3,
                                    n_strips=cells, n_cells=cells)
    tm = track.SlabTrack.from_toml("crts2", elements_per_bay=per_bay, rotational_mass_scale=scale)
    V = 350 / 3.6
    irr = generate(spectrum("china-ballastless"), distance + 300, seed=1)

    def make():
        return CoSimulation(car, cm, tm, V, irregularity=irr, start=50.0)

    make().run(5.0, progress=False)                       # compile / load the kernels
    sim = make()
    return {"cells": cells, "elements_per_bay": per_bay, "rotational_mass_scale": scale, "dofs": car.n_dof,
            "track_substeps": sim.track.sim.substeps, **_timed_run(sim, distance)}


def measure_case(case_file: str, modal_dir: str, distance: float | None) -> list[dict]:
    import tempfile

    from vtcs.cosim.runner import run_variants
    from vtcs.cosim.runner import build_simulation

    rows = []
    for case in run_variants(case_file):
        d = case.run.distance_m if distance is None else distance
        build_simulation(case, Path(modal_dir))[0].run(5.0, progress=False)
        sim = build_simulation(case, Path(modal_dir))[0]
        with tempfile.TemporaryDirectory() as tmp:           # with the HDF5 file, as `vtcs run`
            rows.append({"variant": case.variant, "strips_x_cells": f"{case.contact.n_strips} x {case.contact.n_cells}",
                         "dofs": sim.cv.n, **_timed_run(sim, d, Path(tmp) / "run.h5")})
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--flexible", default=None, help="ModalBody file for a flexible carbody (30 modes)")
    ap.add_argument("--case", default=None, help="a run case (e.g. examples/diamond_mode/case.toml)")
    ap.add_argument("--modal-dir", default="results/diamond", help="folder of the case's carbody.h5")
    ap.add_argument("--distance", type=float, default=None, help="metres per timed run (case: its distance)")
    ap.add_argument("-o", "--output", default=None)
    args = ap.parse_args()
    if args.case:
        rows = measure_case(args.case, args.modal_dir, args.distance)
    else:
        car = vtcs.load_vehicle("crh_trailer")
        if args.flexible:
            car = car.with_flexible_body("carbody", args.flexible, 30, None, 0.6)
        d = 100.0 if args.distance is None else args.distance
        rows = [measure(car, 30, 3, 1.0, d), measure(car, 20, 2, 2.0, d)]
    out = {"machine": platform.processor() or platform.machine(), "runs": rows}
    print(json.dumps(out, indent=2))
    if args.output:
        with open(args.output, "w") as fh:
            json.dump(out, fh, indent=2)


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
