"""``vtcs study CASE``: the case's ``[study]`` (resumable; process pool or Dask)."""

from __future__ import annotations

import argparse
from pathlib import Path

from .options import add_quiet


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("study", help="run the [study] of a case file (resumable; process pool or Dask)")
    p.add_argument("study", type=Path, help="case file (TOML) with a [study] section")
    p.add_argument("-o", "--output", type=Path, default=None, help="output folder (default: results/<study name>)")
    p.add_argument("-j", "--workers", type=int, default=None, help="local worker processes (default: all cores)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", default=None, help="Dask scheduler address, e.g. tcp://host:8786")
    where.add_argument("--dask-local", type=int, default=None, metavar="N",
                       help="start a local Dask cluster of N worker processes and run there")
    where.add_argument("--serial", action="store_true", help="run in this process (debugging)")
    again = p.add_mutually_exclusive_group()
    again.add_argument("--restart", action="store_true",
                       help="set aside a study.h5 of other inputs and run every point again")
    again.add_argument("--extend", action="store_true",
                       help="keep the points of a study.h5 whose case differs only in the design; add the new ones")
    add_quiet(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..cases import load_case
    from ..plotting.study import summary_table
    from ..study import run_study

    case = load_case(args.study)
    if case.study is None:
        raise ValueError(f"{args.study}: no [study] section (vtcs run / stability / bifurcation run the other "
                         f"analyses)")
    out = args.output or Path("results") / case.study.name
    executor = "dask" if args.scheduler or args.dask_local else "serial" if args.serial else "process"
    cluster = None
    scheduler = args.scheduler
    if args.dask_local:
        from ..study.executors import local_cluster

        cluster = local_cluster(args.dask_local)
        scheduler = cluster.scheduler_address
    try:
        res = run_study(case, out, executor=executor, workers=args.workers, scheduler=scheduler,
                        progress=not args.quiet, restart=args.restart, extend=args.extend)
    finally:
        if cluster is not None:
            cluster.close()
    print(f"{len(res.records)} points in {res.path} ({res.computed} computed now, "
          f"{len(res.records) - res.computed} from the file)")
    if case.study.analysis == "critical_speed" and case.study.design == "one_at_a_time":
        print(f"{'parameter':<28} {'SBP at lower':>13} {'SBP at upper':>13} {'change':>8}")
        for name, lo, hi, pct in summary_table(res):
            print(f"{name:<28} {lo:10.1f} km/h {hi:10.1f} km/h {pct:7.1f} %")
    for f in res.plot(out):
        print(f"wrote {f}")
    for key, msg in list(res.without_sbp.items())[:10]:
        print(f"no SBP in range: {key}: {msg}")
    for key, err in list(res.failures.items())[:10]:
        print(f"failed: {key}: {err}")
    for key, msg in list(res.incomplete.items())[:10]:
        print(f"incomplete: {key}: {msg}")
    return 0 if not res.failures else 3
