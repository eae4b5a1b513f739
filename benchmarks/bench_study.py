"""Benchmark: study throughput per core and the overhead per point, on 1 and 2 workers.

Run:  python benchmarks/bench_study.py [-o results.json]

Two studies, each on the process pool with 1 and with 2 workers (fresh output folders):

- ``linear``: 1000 critical-speed points (the Railhunt case, railhunt17, one at a time: 250
  values each of the conicity of wheelsets 1-4);
- ``runs``: 40 co-simulations of 50 m (the ride-study case with S1002 wheels: rigid crh_trailer,
  20 x 20 FASTSIM, speed 200-395 km/h).

Reported per study and worker count: wall time, points per second, per-core throughput relative
to one worker (scaling = rate(2) / (2 rate(1))), and the overhead per point: wall x workers minus
the sum of the points' own ``wall_s``, over the number of points (pool start-up, pickling, the
journal and the study file).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

from vtcs.cases import load_case
from vtcs.study import run_study

REPO = Path(__file__).resolve().parents[1]


def linear_study():
    """The Railhunt case (examples/hunting_railhunt/case.toml) swept over 4 x 250 conicities."""
    table = load_case(REPO / "examples/hunting_railhunt/case.toml").to_table()
    table.pop("root_locus")
    table["critical_speed"].update(range_kmh=[10.0, 1200.0], tol_kmh=0.1)
    table["study"] = {"name": "linear", "analysis": "critical_speed",
                      "parameters": [{"name": f"w{i}.conicity", "lower": 0.05, "upper": 0.4, "count": 250}
                                     for i in range(1, 5)]}
    return table


def runs_study():
    """The ride-study case (examples/ride_study/study.toml) as 40 runs of 50 m over speed."""
    table = load_case(REPO / "examples/ride_study/study.toml").to_table()
    table["contact"]["wheel"] = "S1002"
    table["run"].update(distance_m=50.0, settle_m=10.0)
    table["study"] = {"name": "runs", "analysis": "run", "design": "one_at_a_time",
                      "parameters": [{"name": "run.speed_kmh", "lower": 200.0, "upper": 395.0, "count": 40}],
                      "metrics": [{"name": "floor_ay_rms", "kind": "rms", "channel": "carbody/floor_mid/acc_y"}]}
    return table


def measure(table: dict, workers: int) -> dict:
    import tomli_w

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "study.toml"
        path.write_text(tomli_w.dumps(table))
        case = load_case(path)
        t0 = time.perf_counter()
        res = run_study(case, Path(folder) / "out", executor="process", workers=workers, progress=False)
        wall = time.perf_counter() - t0
    own = sum(r["wall_s"] for r in res.records.values())
    n = len(res.records)
    return {"points": n, "workers": workers, "wall_s": wall, "points_per_s": n / wall,
            "sum_point_wall_s": own, "overhead_per_point_s": (wall * workers - own) / n,
            "failed": len(res.failures)}


def main() -> dict:
    out = {"machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
                       "python": platform.python_version()}}
    for name, table in (("linear", linear_study()), ("runs", runs_study())):
        one, two = measure(table, 1), measure(table, 2)
        out[name] = {"1": one, "2": two, "scaling": two["points_per_s"] / (2 * one["points_per_s"])}
        print(name, json.dumps(out[name], indent=1), flush=True)
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, default=None)
    args = ap.parse_args()
    result = main()
    if args.output:
        args.output.write_text(json.dumps(result, indent=1))
