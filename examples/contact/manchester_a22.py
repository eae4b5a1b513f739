"""Manchester Contact Benchmark, case A-2.2: S1002 / UIC60 (canted 1:40), y = 0 ... 10 mm, yaw 2.4 y mrad.

Set-up (Shackleton & Iwnicki, VSD 46, 2008; ``track/data/profiles/NOTICE.md``): benchmark profile files,
gauge 1435 mm at 14 mm below the rail top, flange backs 1360 mm apart (flange back at -70 mm on
the wheel file), nominal radius 460 mm, 10 kN vertical load per wheel, mu = 0.3, G = 82 GPa,
nu = 0.28. Quasi-static rolling at V = 2 m/s (the speed CONTACT's benchmark inputs use) with no
rates: the yaw gives the lateral creepage, the rolling-radius difference and the spin the
longitudinal ones. Per shift the wheelset height and roll are solved for Q = 10 kN on each wheel
and the spin for a zero moment about the axle (free rolling), :func:`vtcs.cosim.steady_rolling`.
Normal contact: Kik-Piotrowski (epsilon = 0.55); tangential: strip-wise FASTSIM (Piotrowski-Kik).

Writes ``manchester_a22.csv`` (one row per contact patch) and ``manchester_a22.png`` (contact
positions and forces vs y) to ``results/manchester_a22/`` (or ``--out``), prints the table and
the shift at which flange contact appears. Run: ``python examples/contact/manchester_a22.py``.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from track.profiles import read_simpack, reference_profiles
from vtcs.cosim import WheelsetContactModel
from vtcs.cosim.steady_rolling import FLANGE_ANGLE, flange_onset, steady_rolling, wheel_models

ROOT = Path(__file__).resolve().parents[2]
PROFILES = reference_profiles()
G, NU, MU = 82e9, 0.28, 0.3
MATERIAL = {"E": 2 * G * (1 + NU), "nu": NU, "mu": MU}
TRACK = {"gauge": 1.435, "inclination": 0.0, "flange_back": 1.360, "r0": 0.46, "flange_back_position": -0.070}
V = 2.0  # rolling speed [m/s]
WHEEL_LOAD = 10e3  # vertical load per wheel [N]
YAW_PER_Y = 2.4  # yaw per lateral shift [rad/m] = 2.4 mrad/mm
Y_GRID = np.arange(0, 21) * 0.5e-3  # lateral shifts [m]
COLUMNS = ("y_mm", "yaw_mrad", "z_mm", "roll_mrad", "spin_rad_s", "wheel", "Q_kN", "patch", "y_wheel_mm",
           "y_rail_mm", "contact_angle_rad", "rolling_radius_mm", "N_kN", "a_mm", "b_mm", "p_max_MPa", "xi",
           "eta", "phi_per_m", "Fx_kN", "Fy_kN", "Mz_Nm")


def build():
    """The benchmark wheelset model (on-line geometry; the table is not used) and its wheel models."""
    wheel = read_simpack(PROFILES / "MBench_S1002_v3.prw")
    rail = read_simpack(PROFILES / "MBench_UIC60_v3.prr")  # already canted 1:40: inclination 0
    model = WheelsetContactModel.build(wheel, wheel, rail, rail, **TRACK, **MATERIAL, table_grid=np.array([0.0, 1e-3]))
    return model, wheel_models(**MATERIAL)


def rows(state) -> list[dict]:
    """CSV rows (mm, mrad, kN, MPa at this user-facing edge) of one steady-rolling state."""
    out = []
    for w, side in enumerate(("left", "right")):
        for k, p in enumerate(state.wheel(side)):
            out.append(dict(zip(COLUMNS, (
                state.y * 1e3, state.yaw * 1e3, state.z * 1e3, state.roll * 1e3, state.spin, side,
                state.forces.column("Q")[w] * 1e-3, k, p.y_wheel * 1e3, p.y_rail * 1e3, p.contact_angle,
                p.rolling_radius * 1e3, p.normal_force * 1e-3, p.a * 1e3, p.b * 1e3, p.p_max * 1e-6, p.xi, p.eta,
                p.phi, p.Fx * 1e-3, p.Fy * 1e-3, p.Mz))))
    return out


def plot(table: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
    panels = (("y_wheel_mm", "contact position on wheel [mm]"), ("y_rail_mm", "contact position on rail [mm]"),
              ("N_kN", "normal force per patch [kN]"), (None, "creep forces per wheel [kN]"))
    for ax, (key, label) in zip(axes.flat, panels):
        for side, marker in (("left", "o"), ("right", "s")):
            sel = [r for r in table if r["wheel"] == side]
            y = np.array([r["y_mm"] for r in sel])
            if key is not None:
                flange = np.array([r["contact_angle_rad"] > FLANGE_ANGLE for r in sel])
                v = np.array([r[key] for r in sel])
                ax.plot(y[~flange], v[~flange], marker, mfc="none", label=f"{side}, tread")
                ax.plot(y[flange], v[flange], marker, label=f"{side}, flange (root)")
            else:
                ys = np.unique(y)
                for name in ("Fx_kN", "Fy_kN"):
                    tot = [sum(r[name] for r in sel if r["y_mm"] == v) for v in ys]
                    ax.plot(ys, tot, marker + "-", label=f"{name.split('_')[0]} {side}")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("lateral shift y [mm] (yaw 2.4 y mrad)")
    fig.suptitle("Manchester benchmark A-2.2: S1002 / UIC60 1:40, 10 kN per wheel, V = 2 m/s, KP + strip FASTSIM")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "manchester_a22", help="output folder")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    model, wheels = build()
    table = []
    for y in Y_GRID:
        table += rows(steady_rolling(model, wheels, y, YAW_PER_Y * y, V, WHEEL_LOAD))
    with open(args.out / "manchester_a22.csv", "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(table)
    plot(table, args.out / "manchester_a22.png")
    print(f"{'y':>5} {'wheel':>5} {'p':>2} {'y_w':>7} {'y_r':>7} {'gamma':>6} {'N':>6} {'a':>5} {'b':>5} "
          f"{'Fx':>6} {'Fy':>6} {'Mz':>6} {'roll':>7} {'spin':>8}")
    print(f"{'mm':>5} {'':>5} {'':>2} {'mm':>7} {'mm':>7} {'rad':>6} {'kN':>6} {'mm':>5} {'mm':>5} "
          f"{'kN':>6} {'kN':>6} {'N m':>6} {'mrad':>7} {'rad/s':>8}")
    for r in table:
        print(f"{r['y_mm']:5.1f} {r['wheel']:>5} {r['patch']:2d} {r['y_wheel_mm']:7.2f} {r['y_rail_mm']:7.2f} "
              f"{r['contact_angle_rad']:6.3f} {r['N_kN']:6.2f} {r['a_mm']:5.2f} {r['b_mm']:5.2f} {r['Fx_kN']:6.2f} "
              f"{r['Fy_kN']:6.2f} {r['Mz_Nm']:6.2f} {r['roll_mrad']:7.4f} {r['spin_rad_s']:8.5f}")
    onset = flange_onset(model, wheels, 4.0e-3, 7.0e-3, YAW_PER_Y, V, WHEEL_LOAD, tol=1e-5)
    print(f"flange contact (a loaded patch with contact angle > {FLANGE_ANGLE} rad on the flange-side wheel) "
          f"appears at y = {onset * 1e3:.2f} mm")
    print(f"wrote {args.out / 'manchester_a22.csv'} and {args.out / 'manchester_a22.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
