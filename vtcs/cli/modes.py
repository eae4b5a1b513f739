"""``vtcs modes``: Craig-Bampton reduction, modal-body info, FE model updating and
off-screen mode renders (front end of the ``fem_modes`` package).

Mode numbers on this command line are 1-based as printed by ``vtcs modes info``
(1-6 are the rigid-body modes).
"""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("modes", help="reduce FE meshes to modal bodies, update them against tests, render modes")
    s = p.add_subparsers(dest="modes_command", metavar="ACTION", required=True)

    r = s.add_parser("reduce", help="Craig-Bampton reduction of a mesh to a modal-body HDF5 file")
    r.add_argument("mesh", help="mesh file (.inp, .bdf, .msh, .vtu, ...)")
    r.add_argument("--sections", help="sections TOML (not needed for decks with sections)")
    r.add_argument("--interfaces", required=True,
                   help="TOML with 'nodes = [labels]' and optionally 'output = \"all\"' or 'output_nodes = [...]'")
    g = r.add_mutually_exclusive_group(required=True)
    g.add_argument("--n-modes", type=int, help="number of fixed-interface modes")
    g.add_argument("--f-max", type=float, help="keep fixed-interface modes up to this frequency [Hz]")
    r.add_argument("--rayleigh", nargs=3, type=float, metavar=("F1_HZ", "F2_HZ", "ZETA"),
                   help="Rayleigh damping meeting ZETA at F1 and F2 (paper 002 eq. 9)")
    r.add_argument("--lumped", action="store_true", help="lumped (HRZ) instead of consistent mass")
    r.add_argument("--free", action="store_true", help="drop springs to ground (e.g. the secondary suspension)")
    r.add_argument("--carbody-names", action="store_true",
                   help="name modes as carbody modes (x along the body; needs output = \"all\")")
    r.add_argument("-o", "--output", required=True, help="modal-body file to write (.h5)")
    r.set_defaults(func=run_reduce)

    i = s.add_parser("info", help="print a modal-body file")
    i.add_argument("body", help="modal-body file (.h5)")
    i.set_defaults(func=run_info)

    u = s.add_parser("update", help="update region properties against measured modes (MAC + frequencies)")
    u.add_argument("mesh")
    u.add_argument("--sections", help="sections TOML")
    u.add_argument("--test", required=True, help="measured modes: CSV (fem_modes layout) or UFF 55/58")
    u.add_argument("--parameters", nargs="+", required=True, metavar="REGION.NAME",
                   help="e.g. underframe.E roof.E side_wall.E end_wall.E")
    u.add_argument("--bounds", nargs="+", metavar="LOW:HIGH", help="absolute bounds per parameter (SI)")
    u.add_argument("--mac-weight", type=float, default=0.2, help="weight of the (1 - MAC) residuals (default 0.2)")
    u.add_argument("-o", "--output", help="write the updated sections to this TOML file")
    u.set_defaults(func=run_update)

    v = s.add_parser("render", help="render a mode of a modal-body file off-screen")
    v.add_argument("body")
    v.add_argument("--mode", type=int, required=True, help="mode number, 1-based (7 = first deformation mode)")
    v.add_argument("--camera", choices=("iso", "side", "end"), default="iso")
    v.add_argument("--gif", action="store_true", help="write an animated GIF instead of a PNG")
    v.add_argument("-o", "--output", help="image file (default: <body>_mode<N>.png/.gif)")
    v.set_defaults(func=run_render)

    x = s.add_parser("export", help="every mode shape of a modal-body file as point data of a .vtu (ParaView)")
    x.add_argument("body", help="modal-body file (.h5, reduced with output = \"all\")")
    x.add_argument("-o", "--output", required=True, help=".vtu file to write")
    x.set_defaults(func=run_export)


def _interfaces(path: str) -> tuple[list[int], object]:
    import tomllib
    from pathlib import Path

    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"interfaces file {path!r} does not exist")
    data = tomllib.loads(p.read_text())
    unknown = set(data) - {"nodes", "output", "output_nodes"}
    if unknown:
        raise ValueError(f"interfaces file {path!r}: unknown keys {sorted(unknown)}; expected nodes, output, "
                         "output_nodes")
    if "nodes" not in data:
        raise ValueError(f"interfaces file {path!r}: 'nodes = [labels]' is missing")
    output = data.get("output_nodes", data.get("output", "interface"))
    return [int(n) for n in data["nodes"]], output


def run_reduce(args: argparse.Namespace) -> int:
    import fem_modes

    model = fem_modes.read_mesh(args.mesh, sections=args.sections)
    if args.free:
        model = model.without_ground_springs()
    nodes, output = _interfaces(args.interfaces)
    damping = fem_modes.Rayleigh(*args.rayleigh) if args.rayleigh else None
    from fem_modes.mode_names import name_body_modes

    body = fem_modes.craig_bampton(model, nodes, n_modes=args.n_modes, f_max=args.f_max, damping=damping,
                                   output_nodes=output, mass="lumped" if args.lumped else "consistent",
                                   mode_names=name_body_modes if args.carbody_names else None)
    body.save(args.output)
    print(body.describe())
    print(f"written {args.output}")
    return 0


def run_info(args: argparse.Namespace) -> int:
    import fem_modes

    print(fem_modes.ModalBody.load(args.body).describe())
    return 0


def run_update(args: argparse.Namespace) -> int:
    from pathlib import Path

    import fem_modes
    from fem_modes.measured_modes import MeasuredModes

    model = fem_modes.read_mesh(args.mesh, sections=args.sections)
    test_path = Path(args.test)
    read = MeasuredModes.from_csv if test_path.suffix.lower() == ".csv" else MeasuredModes.from_uff
    test = read(test_path)
    params = []
    for item in args.parameters:
        region, sep, name = item.rpartition(".")
        if not sep:
            raise ValueError(f"parameter {item!r}: expected REGION.NAME, e.g. underframe.E")
        params.append((region, name))
    bounds = None
    if args.bounds:
        if len(args.bounds) != len(params):
            raise ValueError(f"{len(args.bounds)} bounds given for {len(params)} parameters")
        bounds = [tuple(float(v) for v in b.split(":")) for b in args.bounds]
    result = fem_modes.update(model, test, params, bounds=bounds, mac_weight=args.mac_weight)
    print(result.table())
    print(f"{result.message} ({result.n_evaluations} evaluations)")
    if args.output:
        import dataclasses

        import tomli_w

        regions = {}
        for r, sec in result.model.sections.items():
            d = {k: v for k, v in dataclasses.asdict(sec).items() if v not in (0.0, None)}
            d["orientation"] = list(sec.orientation)
            regions[r] = d
        Path(args.output).write_text(tomli_w.dumps({"regions": regions}))
        print(f"written {args.output}")
    return 0


def run_render(args: argparse.Namespace) -> int:
    from pathlib import Path

    import fem_modes

    body = fem_modes.ModalBody.load(args.body)
    suffix = ".gif" if args.gif else ".png"
    out = args.output or str(Path(args.body).with_suffix("")) + f"_mode{args.mode}{suffix}"
    render = fem_modes.render_mode_gif if args.gif else fem_modes.render_mode
    render(body, args.mode - 1, out, camera=args.camera)
    print(f"written {out}")
    return 0


def run_export(args: argparse.Namespace) -> int:
    from fem_modes import ModalBody
    from fem_modes.export import export_modes

    body = ModalBody.load(args.body)
    path = export_modes(body, args.output)
    print(f"wrote {path}: {body.n_modes} mode shapes as point data (open in ParaView; Warp By Vector shows a mode)")
    return 0
