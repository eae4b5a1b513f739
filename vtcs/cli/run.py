"""``vtcs run CASE -o DIR``: the co-simulation of every variant of a run case."""

from __future__ import annotations

import argparse
from pathlib import Path

from .options import add_quiet


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="co-simulate the variants of a run case (one HDF5 file per variant + figures)")
    p.add_argument("case", type=Path, help="run case file (TOML)")
    p.add_argument("-o", "--output", type=Path, default=None, help="output folder (default: results/<case name>)")
    p.add_argument("--distance", type=float, default=None, help="override the run distance [m] (short runs)")
    p.add_argument("--table-cache", type=Path, default=None, metavar="DIR",
                   help="folder of cached route contact tables (default: the case's [route] table_cache; "
                        "none if that is not set)")
    p.add_argument("--rerun", action="store_true",
                   help="run every variant again (default: reuse a variant file that is a complete run of the "
                        "same case by the same code)")
    add_quiet(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..cosim.runner import run_case_file

    out = args.output or Path("results") / args.case.parent.name
    runs = run_case_file(args.case, out, progress=not args.quiet, distance_m=args.distance,
                         table_cache=args.table_cache, rerun=args.rerun)
    import json

    summary = json.loads((out / "summary.json").read_text())
    for v in summary["variants"]:
        print(f"variant {v['variant']}: equivalent conicity (3 mm) {v['equivalent_conicity_3mm']:.3f}")
        for key, val in v.items():
            if key not in ("variant", "equivalent_conicity_3mm"):
                print(f"  {key:34s} {val:.4g}" if isinstance(val, float) else f"  {key:34s} {val}")
    if any("real_time_factor" in v for v in summary["variants"]):
        print("  (real_time_factor: simulated time / wall time of the time loop of this run; > 1 is faster than "
              "real time)")
    for r in runs:
        print(f"{r.origin} {r.path}" + (" (a complete run of the same inputs)" if r.origin == "reused" else ""))
    for f in summary["figures"]:
        print(f"wrote {out / f}")
    return 0
