"""Time-step and track-window convergence of the diamond-mode study's outputs (plain timed script).

Runs one variant of a run case (default: the hollow-worn wheel of examples/diamond_mode) at
dt = 1e-4 s and 5e-5 s, and with the track window lengthened (``n_slabs`` 20 -> 30), and
prints/writes the relative differences of the outputs of interest (middle-floor vertical and
lateral RMS in 0.5-40 Hz, leading-wheel load scatter, bogie-frame lateral RMS) over records of
growing length. A difference that shrinks as the record grows is statistical (a chaotic-looking
lateral motion sampled over a few cycles); one that stays is a time-step error.

    PYTHONPATH=. python benchmarks/bench_cosim_convergence.py [CASE] [--variant worn] [--distance 2000] [-o out.json]
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

OUTPUTS = {"floor_rms_vertical": "carbody/floor_mid/acc_z", "floor_rms_lateral": "carbody/floor_mid/acc_y",
           "bogie_rms_lateral": "bogie1/cg/acc_y", "wheel_load_scatter": "wheelset1/left/Q"}


def metrics(result, settle_s: float, record_s: float) -> dict[str, float]:
    """RMS values over ``[settle_s, settle_s + record_s]``: accelerations band-passed 0.5-40 Hz,
    the wheel load as its standard deviation."""
    from vtcs.signals import bandpass, rms

    t = result.time
    fs = 1.0 / float(t[1] - t[0])
    keep = (t >= settle_s) & (t <= settle_s + record_s)
    out = {}
    for key, name in OUTPUTS.items():
        x = result[name][keep]
        out[key] = float(np.std(x)) if name.endswith("/Q") else rms(bandpass(x, fs, (0.5, 40.0)))
    return out


def run(case, out_dir: Path, distance: float, dt: float, n_slabs: int):
    from vtcs.cosim.runner import build_simulation

    case = replace(case, run=replace(case.run, dt=dt, distance_m=distance),
                   track=replace(case.track, n_slabs=n_slabs))
    sim, _ = build_simulation(case, out_dir)
    t0 = time.perf_counter()
    res = sim.run(distance, output_dt=1e-3, progress=False)
    return res, time.perf_counter() - t0


def main() -> None:
    from vtcs.cosim.runner import run_variants

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default="examples/diamond_mode/case.toml")
    ap.add_argument("--variant", default="worn")
    ap.add_argument("--distance", type=float, default=2000.0, help="run length [m]")
    ap.add_argument("--work", type=Path, default=Path("results/convergence"), help="folder of carbody.h5")
    ap.add_argument("-o", "--output", type=Path, default=None, help="JSON file")
    args = ap.parse_args()
    case = next(c for c in run_variants(args.case) if c.variant == args.variant)
    V = case.run.speed_kmh / 3.6
    settle = case.run.settle_m / V
    runs = {"dt=1e-4": (1e-4, 20), "dt=5e-5": (5e-5, 20), "n_slabs=30": (1e-4, 30)}
    results, walls = {}, {}
    for name, (dt, n_slabs) in runs.items():
        results[name], walls[name] = run(case, args.work, args.distance, dt, n_slabs)
        print(f"{name}: {args.distance:.0f} m in {walls[name]:.1f} s wall", flush=True)
    records = [r for r in (200.0, 500.0, 1000.0, 2000.0, 4000.0) if r <= args.distance - case.run.settle_m]
    table = []
    for rec in records:
        m = {k: metrics(r, settle, rec / V) for k, r in results.items()}
        row = {"record_m": rec, "values": m}
        for other in ("dt=5e-5", "n_slabs=30"):
            row[f"rel_diff {other}"] = {q: abs(m[other][q] / m["dt=1e-4"][q] - 1.0) for q in OUTPUTS}
        table.append(row)
        print(f"record {rec:6.0f} m: " + "  ".join(
            f"{q} dt {row['rel_diff dt=5e-5'][q] * 100:.2f} % / window {row['rel_diff n_slabs=30'][q] * 100:.2f} %"
            for q in OUTPUTS), flush=True)
    out = {"case": args.case, "variant": args.variant, "speed_kmh": case.run.speed_kmh, "wall_s": walls,
           "table": table}
    if args.output:
        args.output.write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
