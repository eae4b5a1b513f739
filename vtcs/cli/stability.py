"""``vtcs stability CASE``: root locus and smallest bifurcation point of a case."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("stability", help="root locus and SBP of the vehicle a case file names")
    p.add_argument("case", type=Path, help="case file (TOML) with [root_locus] and/or [critical_speed]")
    p.add_argument("-o", "--output", type=Path, default=None,
                   help="output folder (default: results/<case name>)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..cases import load_case
    from ..stability.analysis import run_stability

    case = load_case(args.case)
    if case.root_locus is None and case.critical_speed is None:
        raise ValueError(f"{args.case}: no [root_locus] or [critical_speed] section for vtcs stability")
    if case.variants:
        raise ValueError(f"{args.case}: vtcs stability runs one case; for [[variants]] use a [study] "
                         f"(vtcs study) or one file per variant")
    out = args.output or Path("results") / args.case.stem
    res = run_stability(case, out)
    if res.critical_speed is not None:
        print(res.critical_speed)
    if res.root_locus is not None:
        rl = res.root_locus
        zeta = rl.damping_ratio
        print(f"root locus: {rl.speeds.size} speeds, {rl.speeds[0] * 3.6:.0f}-{rl.speeds[-1] * 3.6:.0f} km/h")
        for j in rl.curves(max_frequency_hz=case.root_locus.max_frequency_hz):
            print(f"  {rl.labels[j]:<32} f = {rl.frequency_hz[0, j]:6.2f} .. {rl.frequency_hz[-1, j]:6.2f} Hz, "
                  f"min zeta = {float(min(zeta[:, j])):.3f}")
    for f in res.files:
        print(f"wrote {f}")
    return 0
