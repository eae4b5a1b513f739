"""Brute-force attractor run of railhunt17 with the compiled DOP853 integrator vs solve_ivp.

One find_attractor run above the Hopf point (limit cycle) and one below (decay), both
integrators, CPU time (time.process_time) and speed-up; prints JSON. Run pinned to one core:
``taskset -c 0 python benchmarks/bench_compiled_attractor.py``. With ``--full``: also the
brute-force part of ``examples/bifurcation/cases/railhunt17_s1002_full.toml``'s YD12 variant
(120 attractor runs, serial executor, compiled integrator) into a temporary folder.
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from vtcs.stability.brute_force import find_attractor
from vtcs.stability.vehicle_nonlinear import NonlinearVehicle, conical_contact_functions
from vtcs.stability.vehicle_nonlinear.analysis import attractor_settings
from vtcs.vehicle.library import load_vehicle


def model():
    """railhunt17 with conical contact (Hopf point 61.36 m/s, tests/vtcs/stability/vehicle)."""
    return NonlinearVehicle(load_vehicle("railhunt17"), conical_contact_functions(0.188, 0.43, 0.7465))


def run(m, speed: float, integrator: str, max_time: float):
    s = attractor_settings(m, max_time=max_time, integrator=integrator)
    z0 = np.zeros(m.n_state)
    z0[m.index("wheelset1.y")] = 3e-3
    t = time.process_time()
    a = find_attractor(m, z0, speed, s)
    return a, time.process_time() - t


def full_yd12() -> dict:
    """Brute-force part of the full railhunt17 case, variant YD12, serial (one process)."""
    from vtcs.cases import load_case
    from vtcs.stability.vehicle_nonlinear.run_case import run_bifurcation_case

    path = Path(__file__).parents[1] / "examples" / "bifurcation" / "cases" / "railhunt17_s1002_full.toml"
    case = load_case(path)
    case = replace(case, variants=[v for v in case.variants if v["name"] == "YD12"],
                   bifurcation=replace(case.bifurcation, path_following=None))
    with tempfile.TemporaryDirectory() as out:
        t = time.process_time()
        res = run_bifurcation_case(case, out, executor="serial", progress=False)[0]
        cpu = time.process_time() - t
    runs = [a for s in res.diagram.series for a in s.attractors]
    return {"variant": "YD12", "brute_force_wall_s": res.summary["brute_force_s"], "cpu_s": cpu,
            "runs": len(runs), "not_judged": sum(not a.reached for a in runs),
            "kinds": {k: sum(a.kind == k for a in runs) for k in sorted({a.kind for a in runs})}}


def main() -> dict:
    m = model()
    t = time.process_time()
    run(m, 70.0, "compiled", 1.0)           # numba compile or cache load
    warm = time.process_time() - t
    out = {"first_call_s": warm, "runs": []}
    for speed in (70.0, 50.0):
        a_c, t_c = run(m, speed, "compiled", 300.0)
        a_s, t_s = run(m, speed, "scipy", 300.0)
        out["runs"].append({"speed_m_s": speed, "kind": [a_c.kind, a_s.kind], "t_end_s": [a_c.t_end, a_s.t_end],
                            "amplitude_mm": [1e3 * a_c.amplitude[0], 1e3 * a_s.amplitude[0]],
                            "cpu_compiled_s": t_c, "cpu_scipy_s": t_s, "speedup": t_s / t_c})
    if "--full" in sys.argv:
        out["full_yd12"] = full_yd12()
    print(json.dumps(out, indent=1))
    return out


if __name__ == "__main__":
    main()
