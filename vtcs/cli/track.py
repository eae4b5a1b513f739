"""``vtcs track``: irregularity samples and track receptance plots.

- ``vtcs track irregularity --spectrum china-ballastless --length 4000 -o irr.h5``
  writes a sample (HDF5 or CSV by suffix) and a plot next to it (``irr.png``).
- ``vtcs track receptance CASE -o frf.png`` computes the vertical (or lateral)
  point receptance at a fastener and at mid-span of the track described by
  ``CASE`` (a track parameter TOML file, or a shipped set name such as ``crts2``)
  and writes the FRF plot.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .options import add_quiet


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("track", help="track irregularity samples and receptance plots")
    tsub = p.add_subparsers(dest="track_command", metavar="TRACK_COMMAND", required=True)

    irr = tsub.add_parser("irregularity", help="generate a track irregularity sample from a spectrum")
    irr.add_argument("--spectrum", required=True, help="spectrum name, e.g. china-ballastless, german-low, fra-5")
    irr.add_argument("--length", type=float, required=True, help="sample length [m]")
    irr.add_argument("-o", "--output", required=True, help="output file (.h5 or .csv)")
    irr.add_argument("--seed", type=int, default=None, help="random seed (recorded in the file)")
    irr.add_argument("--dx", type=float, default=0.25, help="sample spacing [m] (default 0.25)")
    irr.add_argument("--band", type=float, nargs=2, metavar=("SHORTEST", "LONGEST"),
                     help="wavelength band [m] (default: the spectrum's band)")
    irr.add_argument("--method", choices=("ifft", "trig"), default="ifft", help="sampling method")
    irr.add_argument("--plot", default=None, help="plot file (default: output with .png)")
    irr.set_defaults(func=run_irregularity)

    rec = tsub.add_parser("receptance", help="plot the rail receptance (FRF) of a track")
    rec.add_argument("case", metavar="CASE", help="track parameter TOML file or shipped set name (crts2)")
    rec.add_argument("-o", "--output", default="frf.png", help="plot file (default frf.png)")
    rec.add_argument("--direction", choices=("vertical", "lateral"), default="vertical")
    rec.add_argument("--fmin", type=float, default=10.0, help="lowest frequency [Hz]")
    rec.add_argument("--fmax", type=float, default=2500.0, help="highest frequency [Hz]")
    rec.add_argument("--points", type=int, default=300, help="number of frequencies (log-spaced)")
    rec.add_argument("--slabs", type=int, default=8, help="slab periods in the model (default 8)")
    add_quiet(rec)
    rec.set_defaults(func=run_receptance)


def run_irregularity(args: argparse.Namespace) -> int:
    from track import irregularity as ir

    out = Path(args.output)
    if out.suffix.lower() not in (".h5", ".hdf5", ".csv"):
        raise ValueError(f"--output {out}: expected a .h5 or .csv file name")
    sample = ir.generate(ir.spectrum(args.spectrum), args.length, seed=args.seed, dx=args.dx,
                         band=tuple(args.band) if args.band else None, method=args.method)
    if out.suffix.lower() == ".csv":
        sample.to_csv(out)
    else:
        sample.to_hdf5(out)
    plot = Path(args.plot) if args.plot else out.with_suffix(".png")
    sample.plot(plot)
    print(f"wrote {out} ({len(sample.s)} points, seed {sample.metadata['seed']}) and {plot}")
    return 0


def run_receptance(args: argparse.Namespace) -> int:
    import numpy as np

    from tqdm import tqdm

    from track import SlabTrack, point_receptances
    from track.analytic import pinned_pinned_frequency

    if not 0 < args.fmin < args.fmax or args.points < 2:
        raise ValueError(f"--fmin {args.fmin} / --fmax {args.fmax} / --points {args.points}: need 0 < fmin < fmax, "
                         "points >= 2")
    model = SlabTrack.from_toml(args.case, n_slabs=args.slabs)
    f = np.geomspace(args.fmin, args.fmax, args.points)
    s_fast = model.fastener_positions()[model.n_fasteners // 2]
    with tqdm(total=f.size, desc="receptance", unit="freq", disable=args.quiet) as bar:
        at_fastener, mid_span = point_receptances(model, [s_fast, s_fast + 0.5 * model.spacing], f, args.direction,
                                                  progress=bar.update)
    curves = {"at fastener": at_fastener, "mid-span": mid_span}
    p = model.p
    f_pp = pinned_pinned_frequency(p("rail.E"), p("rail.G"), p("rail.shear_coefficient"), p("rail.A"),
                                   p("rail.I_y"), p("rail.rho"), model.spacing)
    _plot_frf(Path(args.output), f, curves, f_pp if args.direction == "vertical" else None,
              f"{model.parameters.name}: {args.direction} point receptance")
    print(f"wrote {args.output}")
    return 0


def _plot_frf(path: Path, f, curves: dict, f_pp: float | None, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from track.atomic import atomic_write

    fig, (ax, axp) = plt.subplots(2, 1, sharex=True, figsize=(8, 6), height_ratios=(3, 1))
    for label, r in curves.items():
        ax.loglog(f, np.abs(r), label=label)
        axp.semilogx(f, np.degrees(np.angle(r)), label=label)
    if f_pp:
        ax.axvline(f_pp, color="k", ls=":", label=f"pinned-pinned closed form {f_pp:.0f} Hz")
    ax.set_ylabel("|receptance| [m/N]")
    axp.set_ylabel("phase [deg]")
    axp.set_xlabel("frequency [Hz]")
    ax.set_title(title)
    ax.legend()
    for a in (ax, axp):
        a.grid(alpha=0.3, which="both")
    fig.tight_layout()
    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=110, format=path.suffix.lstrip(".") or "png"))
    plt.close(fig)
