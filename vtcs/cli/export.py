"""``vtcs export RESULT.h5``: a run's carbody deformation as a ParaView time series (.pvd + .vtu)."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("export", help="a run's flexible-body deformation as a ParaView time series (.pvd + .vtu)")
    p.add_argument("result", type=Path, help="result file of vtcs run with a flexible carbody (DIR/<variant>.h5)")
    p.add_argument("--from", dest="t0", type=float, default=None, metavar="T0",
                   help="first time [s] (default: 0.25 s before the largest deformation after settling)")
    p.add_argument("--to", dest="t1", type=float, default=None, metavar="T1",
                   help="last time [s] (default: 0.25 s after it)")
    p.add_argument("--every", type=float, default=0.005, metavar="DT", help="time between frames [s] (default 0.005)")
    p.add_argument("--modal-body", type=Path, default=None,
                   help="modal-body file (default: the run's [vehicle.flexible] modal_body)")
    p.add_argument("-o", "--output", type=Path, required=True, help="output folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from fem_modes import ModalBody
    from fem_modes.export import export_deformation

    from ..cosim.result import load_result
    from ..cosim.result_export import deformation_window

    res = load_result(args.result)
    body_path, times, q = deformation_window(res, args.t0, args.t1, args.every, args.modal_body)
    body = ModalBody.load(body_path)
    pvd = export_deformation(body, times, q, args.output, name=f"{args.result.stem}_deformation")
    print(f"wrote {pvd} ({times.size} frames, {times[0]:.3f}-{times[-1]:.3f} s; open it in ParaView, "
          f"colour by '|u| [mm]', Warp By Vector 'displacement')")
    return 0
