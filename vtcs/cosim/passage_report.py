"""Post-processing of a turnout passage (paper 002 Sec. 4.2, Figures 21-23): middle-floor
accelerations with their peaks, bogie-frame lateral acceleration and its dominant (hunting)
frequency, wheel-rail forces over switch and crossing with the turnout positions marked, PSD and
CWT of the floor acceleration. The numbers per variant extend :func:`vtcs.cosim.report.variant_summary`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .report import BOGIE, FLOOR, RMS_BAND, _steady, floor_cwt_figures, variant_summary

__all__ = ["passage_report", "passage_summary", "turnout_marks"]

#: the leading wheelset, whose forces are plotted over the turnouts
LEAD = "wheelset1"


def turnout_marks(case) -> list[tuple[float, float, str]]:
    """``(start, end, label)`` [m of travel] of every turnout of a case's route."""
    from .route_case import _layouts

    return [(t.start_m, t.start_m + _layouts()[t.layout].length, t.layout) for t in case.route.turnouts]


def _lead_offset(run) -> float:
    """Longitudinal position [m] of the leading wheelset ahead of the vehicle centre."""
    from ..vehicle import load_vehicle

    v = load_vehicle(run.case.vehicle_source())
    return float(next(b.position[0] for b in v.bodies if b.name == LEAD))


def passage_summary(run) -> dict:
    """:func:`variant_summary` plus the floor acceleration peaks (raw and 0.5-40 Hz band-passed) and
    the peak wheel forces over the turnouts."""
    from ..signals import bandpass

    out = variant_summary(run)
    res, keep, fs = _steady(run)
    for ax, key in (("z", "vertical"), ("y", "lateral")):
        name = f"{FLOOR}/acc_{ax}"
        if name in res.channels:
            a = res[name][keep]
            out[f"floor_peak_{key}"] = float(np.abs(a).max())
            out[f"floor_peak_{key}_band"] = float(np.abs(bandpass(a, fs, RMS_BAND)).max())
    for side in ("left", "right"):
        q = res[f"{LEAD}/{side}/Q"][keep]
        out[f"{LEAD}_{side}_Q_min"] = float(q.min())
        out[f"{LEAD}_{side}_Q_max"] = float(q.max())
        out[f"{LEAD}_{side}_Y_max_abs"] = float(np.abs(res[f"{LEAD}/{side}/Y"][keep]).max())
    for key in ("route_stations", "route_tables", "route_tables_mb", "route_build_seconds", "route_skipped_stations",
                "route_table_cache_hits", "route_table_cache_misses"):
        if key in res.attrs:
            out[key] = float(res.attrs[key])
    return out


def _forces_figure(runs, path: Path) -> None:
    """Q and Y of the leading wheelset over the distance travelled, turnouts shaded."""
    from ..plotting.figures import new_figure, save

    fig, axes = new_figure(4, 1, figsize=(10, 10), sharex=True, squeeze=False)
    x_lead = _lead_offset(runs[0])
    for r in runs:
        res = r.result
        d = res.time * r.case.run.speed_kmh / 3.6 + x_lead
        for k, (side, q) in enumerate((("left", "Q"), ("right", "Q"), ("left", "Y"), ("right", "Y"))):
            axes[k, 0].plot(d, res[f"{LEAD}/{side}/{q}"] * 1e-3, lw=0.6, label=r.case.variant)
            axes[k, 0].set_ylabel(f"{side} {q} [kN]")
    for ax in axes[:, 0]:
        for start, end, label in turnout_marks(runs[0].case):
            ax.axvspan(start, end, color="0.85", zorder=0)
            ax.annotate(label, (0.5 * (start + end), 1.0), xycoords=("data", "axes fraction"), ha="center",
                        va="bottom", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel(f"position of {LEAD} [m of travel]; turnouts shaded (switch toe to heel)")
    save(fig, path)


def _zoom_figure(runs, path: Path) -> None:
    """Q and Y of the leading wheelset's wheels over the switch panel and the crossing panel of the
    first turnout, against the position in the turnout; panels, switch-rail tip and nose tip marked."""
    from turnouts import no18_parameters

    from .route_case import _layouts

    from ..plotting.figures import new_figure, save

    first = runs[0].case.route.turnouts[0]
    turnout = _layouts()[first.layout]
    p = no18_parameters()
    marks = {"switch-rail tip": p.value("switch.tip_s"), "nose tip": p.value("crossing.nose_tip_s")}
    if first.layout == "B":
        marks = {k: turnout.length - v for k, v in marks.items()}
    panels = {pl.name: (pl.s_start, pl.s_end) for pl in turnout.panels}
    fig, axes = new_figure(4, 2, figsize=(12, 10), sharex="col", squeeze=False)
    x_lead = _lead_offset(runs[0])
    for r in runs:
        res = r.result
        local = res.time * r.case.run.speed_kmh / 3.6 + x_lead - first.start_m
        for col, panel in enumerate(("switch", "crossing")):
            lo, hi = panels[panel]
            keep = (local >= lo - 2.0) & (local <= hi + 2.0)
            for row, (side, q) in enumerate((("left", "Q"), ("right", "Q"), ("left", "Y"), ("right", "Y"))):
                axes[row, col].plot(local[keep], res[f"{LEAD}/{side}/{q}"][keep] * 1e-3, lw=0.7, label=r.case.variant)
                axes[row, col].set_ylabel(f"{side} {q} [kN]")
    for col, panel in enumerate(("switch", "crossing")):
        lo, hi = panels[panel]
        for ax in axes[:, col]:
            ax.axvspan(lo, hi, color="0.92", zorder=0)
            for label, x in marks.items():
                if lo - 2.0 <= x <= hi + 2.0:
                    ax.axvline(x, color="0.4", lw=0.8, ls="--")
                    ax.annotate(label, (x, 1.0), xycoords=("data", "axes fraction"), fontsize=7, va="bottom")
            ax.grid(alpha=0.3)
        axes[-1, col].set_xlabel(f"{panel} panel: position of {LEAD} in the first turnout ({first.layout}) [m]")
    axes[0, 0].legend(fontsize=8)
    save(fig, path)


def passage_report(runs, out_dir: Path) -> dict:
    """Figures in ``out_dir`` and the summary of every variant."""
    from ..plotting.signals import psd_comparison_figure, time_history_figure
    from ..signals import welch_psd

    out_dir = Path(out_dir)
    summary = {"variants": [passage_summary(r) for r in runs], "figures": [],
               "turnouts_m": [list(m) for m in turnout_marks(runs[0].case)]}
    times = {r.case.variant: r.result.time for r in runs}
    for ax, key in (("z", "vertical"), ("y", "lateral")):
        name = f"{FLOOR}/acc_{ax}"
        if name not in runs[0].result.channels:
            continue
        hist = {r.case.variant: r.result[name] for r in runs}
        file = f"floor_{key}_time.png"
        time_history_figure(times, hist, out_dir / file, title=f"middle-floor {key} acceleration")
        spectra = {}
        for r in runs:
            res, keep, fs = _steady(r)
            spectra[r.case.variant] = welch_psd(res[name][keep], fs, segment_s=min(4.0, 0.5 * keep.sum() / fs),
                                             name=r.case.variant)
        psd_comparison_figure(spectra, out_dir / f"floor_{key}_psd.png", band=(1.0, 20.0),
                              title=f"middle-floor {key} acceleration PSD")
        summary["figures"] += [file, f"floor_{key}_psd.png"]
    summary["figures"] += floor_cwt_figures(runs, out_dir)
    time_history_figure(times, {r.case.variant: r.result[BOGIE] for r in runs},
                        out_dir / "bogie_lateral_time.png", overlay=False, title="bogie frame lateral acceleration")
    spectra = {}
    for r in runs:
        res, keep, fs = _steady(r)
        spectra[r.case.variant] = welch_psd(res[BOGIE][keep], fs, segment_s=min(4.0, 0.5 * keep.sum() / fs),
                                         name=r.case.variant)
    psd_comparison_figure(spectra, out_dir / "bogie_lateral_psd.png", band=(1.0, 20.0),
                          title="bogie frame lateral acceleration PSD")
    _forces_figure(runs, out_dir / "wheel_rail_forces.png")
    _zoom_figure(runs, out_dir / "wheel_rail_forces_switch_crossing.png")
    summary["figures"] += ["bogie_lateral_time.png", "bogie_lateral_psd.png", "wheel_rail_forces.png",
                           "wheel_rail_forces_switch_crossing.png"]
    return summary
