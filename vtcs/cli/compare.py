"""``vtcs compare STUDY.h5 ... --metric M --against KEY``: several studies' results on one figure."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("compare", help="superimpose a metric of several study files against a swept key")
    p.add_argument("studies", type=Path, nargs="+", help="study files (study.h5 of vtcs study)")
    p.add_argument("--metric", required=True, help="an output or metric of the studies (e.g. speed, floor_ay_rms)")
    p.add_argument("--against", required=True, help="a swept key (e.g. run.speed_kmh, w1.conicity)")
    p.add_argument("-o", "--output", type=Path, default=Path("comparison.png"), help="figure file (.png, .svg, .pdf)")
    p.add_argument("--title", default="", help="figure title")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..plotting.study import compare_studies
    from ..schema import check_file_name
    from ..study import StudyResult

    check_file_name("--output", args.output.name, (".png", ".svg", ".pdf"))
    results = [StudyResult.open(p) for p in args.studies]
    for path, r in zip(args.studies, results):
        known = set(r.table())
        for name, what in ((args.metric, "--metric"), (args.against, "--against")):
            if name not in known:
                from track.parameters import did_you_mean

                raise ValueError(f"{path}: {what} {name!r} is not a column of this study"
                                 + did_you_mean(name, sorted(known)))
    print(f"wrote {compare_studies(results, args.metric, args.against, args.output, args.title)}")
    return 0
