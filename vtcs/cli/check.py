"""``vtcs check CASE``: validate a case file without running it and print the resolved case."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("check", help="validate a case file and print it resolved (every default filled in)")
    p.add_argument("case", type=Path, help="case file (TOML)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import tomli_w

    from ..cases import load_case

    case = load_case(args.case)
    variants = case.variants_resolved()
    if case.study is not None:
        from ..study.points import design_points

        n = sum(len(design_points(v)) for v in variants)
        print(f"# {args.case}: valid; a [study] of {n} points of analysis {case.study.analysis!r} "
              f"({len(variants)} variant{'s' if len(variants) > 1 else ''})")
    else:
        print(f"# {args.case}: valid; analyses {', '.join(case.analyses)}; {len(variants)} "
              f"variant{'s' if len(variants) > 1 else ''}")
    linear = {"root_locus", "critical_speed"}
    if set(case.analyses) <= linear and case.study is None:
        print("# the linear analyses take the wheel-rail contact from the vehicle parameters (w*.conicity ...): "
              "[contact], [track] and [irregularity] are not used")
    for v in variants:
        table = v.to_table()
        print(f"\n# ---- variant {v.variant!r}, resolved ----")
        print(tomli_w.dumps(table), end="")
    return 0
