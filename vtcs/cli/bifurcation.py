"""``vtcs bifurcation CASE.toml``: brute-force and path-following bifurcation analysis of a
vehicle on ideal track (docs/theory/nonlinear-stability.md, sections 11-13)."""

from __future__ import annotations

import argparse
from pathlib import Path

from .options import add_quiet


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bifurcation", help="nonlinear hunting: brute force and path-following from a case file")
    p.add_argument("case", type=Path, help="case file (TOML) with [bifurcation] (and [bifurcation.brute_force], "
                                           "[bifurcation.path_following]); [[variants]] optional")
    p.add_argument("-o", "--output", type=Path, default=None, help="output folder (default: results/<case name>); "
                                                                   "finished brute-force runs there are reused")
    p.add_argument("--executor", default="process", help="where brute-force runs go: process (default), serial, dask")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    p.add_argument("--scheduler", default=None, help="Dask scheduler address for --executor dask")
    add_quiet(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..cases import load_case
    from ..stability.vehicle_nonlinear.run_case import run_bifurcation_case

    case = load_case(args.case)
    if case.bifurcation is None:
        raise ValueError(f"{args.case}: no [bifurcation] section for vtcs bifurcation")
    out = args.output or Path("results") / args.case.stem
    for res in run_bifurcation_case(case, out, args.executor, args.workers, args.scheduler, not args.quiet):
        s = res.summary
        print(f"{res.name}: brute force {s['brute_force_s']:.0f} s ({res.computed} jobs computed), "
              f"path-following {s['path_following_s']:.0f} s")
        for start, info in s["path_following"].items():
            if "error" in info:
                print(f"  branch from {start}: {info['error']}")
            else:
                fold = "none" if info["fold_kmh"] is None else f"{info['fold_kmh']:.1f} km/h"
                print(f"  branch from {start}: lowest fold {fold}; ended: {info['reason']}")
        for f in res.files:
            print(f"  wrote {f}")
    return 0
