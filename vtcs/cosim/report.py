"""Post-processing of co-simulation variants: the diamond-mode study's numbers and figures
(paper 002, Figures 14-18): bogie-frame lateral hunting peak, carbody floor PSD and RMS,
side-beam phase at the diamond frequency, CWT map, Sperling, deformation render."""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["diamond_report", "floor_cwt_figures", "variant_summary"]

FLOOR, BOGIE = "carbody/floor_mid", "bogie1/cg/acc_y"
RMS_BAND = (0.5, 40.0)       # Hz: the floor RMS is of the 0.5-40 Hz band (Sperling's band)


def _steady(run):
    res = run.result
    keep = res.time >= run.case.run.settle_m / (run.case.run.speed_kmh / 3.6)
    return res, keep, 1.0 / float(res.time[1] - res.time[0])


def _phase_at(a: np.ndarray, b: np.ndarray, fs: float, f0: float) -> float:
    """Phase of ``b`` against ``a`` [deg] at ``f0`` from their cross-spectrum (Welch, 2 s)."""
    from scipy.signal import csd

    nper = int(min(len(a), 2 * fs))
    f, p = csd(a, b, fs=fs, nperseg=nper)
    return float(np.degrees(np.angle(p[np.argmin(np.abs(f - f0))])))


def variant_summary(run) -> dict:
    """Numbers of one variant: RMS, PSD peaks, hunting, Sperling, side-beam phases."""
    from ..comfort import hunting_criterion, sperling_index
    from ..signals import bandpass, rms, welch_psd

    res, keep, fs = _steady(run)
    out = {"variant": run.case.variant, "equivalent_conicity_3mm": run.conicity_3mm,
           "speed_kmh": run.case.run.speed_kmh, "distance_m": float(res.attrs.get("distance", np.nan)),
           "real_time_factor": float(res.attrs.get("real_time_factor", np.nan))}
    seg = min(10.0, 0.5 * keep.sum() / fs)
    bog = res[BOGIE][keep]
    psd = welch_psd(bog, fs, segment_s=seg)
    out["psd_resolution_hz"] = psd.resolution       # the peaks below are rounded to it
    out["bogie_hunting_frequency_hz"] = psd.main_frequency((2.0, 15.0))
    h = hunting_criterion(bog, fs)
    out["bogie_lateral_peak_filtered"] = float(h.peak)
    out["hunting_criterion_triggered"] = bool(h.triggered)
    for ax, key in (("z", "vertical"), ("y", "lateral")):
        name = f"{FLOOR}/acc_{ax}"
        if name not in res.channels:
            continue
        a = res[name][keep]
        out[f"floor_rms_{key}"] = rms(bandpass(a, fs, RMS_BAND))
        out[f"floor_psd_peak_{key}_hz"] = welch_psd(a, fs, segment_s=seg).main_frequency((4.0, 15.0))
        if a.size / fs >= 5.0:     # Sperling needs whole 5 s windows (GB/T 5599)
            out[f"sperling_{key}"] = float(sperling_index(a, fs, key).index)
        else:                      # said, not dropped without a word
            out[f"sperling_{key}"] = (f"not computed: the steady record is {a.size / fs:.2f} s, shorter than one "
                                      f"5 s Sperling window (GB/T 5599); run a longer distance")
    f0 = out.get("floor_psd_peak_vertical_hz", 8.0)
    out.update(_side_beams(res, keep, fs, f0))
    out.update(_dominant_mode(run, keep, fs, f0))
    return out


def _side_beams(res, keep, fs: float, f0: float) -> dict:
    """Phase of the right side beam against the left [deg] (vehicle frame: y left, z up) and the
    share of the antisymmetric part ``(L - R)/2`` in ``|(L + R)/2|^2 + |(L - R)/2|^2`` at ``f0``,
    vertically and laterally: 1 is a pure antisymmetric motion (right = -left), 0 a symmetric one."""
    from ..signals import welch_psd

    left, right = "carbody/side_beam_left", "carbody/side_beam_right"
    out = {}
    if f"{left}/acc_z" not in res.channels:
        return out
    for ax, key in (("z", "vertical"), ("y", "lateral")):
        a, b = res[f"{left}/acc_{ax}"][keep], res[f"{right}/acc_{ax}"][keep]
        out[f"side_beams_phase_{key}_deg"] = _phase_at(a, b, fs, f0)
        seg = min(2.0, 0.5 * a.size / fs)
        sym, anti = (welch_psd(c, fs, segment_s=seg) for c in (0.5 * (a + b), 0.5 * (a - b)))
        i = int(np.argmin(np.abs(sym.frequencies - f0)))
        total = sym.density[i] + anti.density[i]
        out[f"side_beams_antisymmetric_share_{key}"] = float(anti.density[i] / total) if total > 0 else float("nan")
    return out


def _dominant_mode(run, keep, fs: float, f0: float) -> dict:
    """The carbody deformation mode with the largest acceleration PSD at ``f0`` and its share of
    the sum over all modes (modal coordinates are mass-normalised: a share of modal energy)."""
    from ..signals import welch_psd

    res = run.result
    names = sorted((k for k in res.channels if k.startswith("carbody/cg/acc_mode")), key=lambda k: int(k[19:]))
    if not names:
        return {}
    seg = min(2.0, 0.5 * keep.sum() / fs)
    psd = [welch_psd(res[k][keep], fs, segment_s=seg) for k in names]
    i = int(np.argmin(np.abs(psd[0].frequencies - f0)))
    at = np.array([p.density[i] for p in psd])
    j = int(np.argmax(at))
    label = names[j].rsplit("/", 1)[1].removeprefix("acc_")
    flex = run.case.vehicle.flexible
    if flex is not None:
        from fem_modes import ModalBody

        path = Path(flex.modal_body)
        body = ModalBody.load(path if path.is_absolute() else run.path.parent / path)
        label = f"{label} ({body.mode_names[body.deformation.start + j]}, "\
                f"{body.frequencies_hz[body.deformation.start + j]:.2f} Hz)"
    return {"carbody_mode_at_floor_peak": label, "carbody_mode_share_at_floor_peak": float(at[j] / at.sum())}


def diamond_report(runs, out_dir: Path) -> dict:
    """Figures in ``out_dir`` and the summary of every variant (returned, and printed by the CLI)."""
    from ..plotting.signals import psd_comparison_figure, time_history_figure
    from ..signals import welch_psd

    out_dir = Path(out_dir)
    summary = {"variants": [variant_summary(r) for r in runs], "figures": []}
    spectra_bogie, spectra_fz, spectra_fy, hist = {}, {}, {}, {}
    for r in runs:
        res, keep, fs = _steady(r)
        seg = min(10.0, 0.5 * keep.sum() / fs)
        name = r.case.variant
        spectra_bogie[name] = welch_psd(res[BOGIE][keep], fs, segment_s=seg, name=f"{name} bogie")
        hist[f"{name}: {BOGIE}"] = res[BOGIE]
        if f"{FLOOR}/acc_z" in res.channels:
            spectra_fz[name] = welch_psd(res[f"{FLOOR}/acc_z"][keep], fs, segment_s=seg, name=name)
            spectra_fy[name] = welch_psd(res[f"{FLOOR}/acc_y"][keep], fs, segment_s=seg, name=name)
    figs = [(psd_comparison_figure, spectra_bogie, "bogie_lateral_psd.png", "bogie frame lateral acceleration PSD"),
            (psd_comparison_figure, spectra_fz, "floor_vertical_psd.png", "middle-floor vertical acceleration PSD"),
            (psd_comparison_figure, spectra_fy, "floor_lateral_psd.png", "middle-floor lateral acceleration PSD")]
    for fn, spectra, file, title in figs:
        if spectra:
            fn(spectra, out_dir / file, band=(1.0, 20.0), title=title)
            summary["figures"].append(file)
    times = {f"{r.case.variant}: {BOGIE}": r.result.time for r in runs}
    time_history_figure(times, hist, out_dir / "bogie_lateral_time.png", overlay=False,
                        title="bogie frame lateral acceleration")
    summary["figures"].append("bogie_lateral_time.png")
    # the variants against the first (reference)
    summary["figures"].extend(floor_cwt_figures(runs[1:] if len(runs) > 1 else runs, out_dir))
    summary["figures"].extend(_render_peak(runs[-1], out_dir))
    return summary


def floor_cwt_figures(runs, out_dir: Path) -> list[str]:
    """Morlet CWT map of the middle-floor vertical acceleration (after settling, 1-20 Hz, resampled
    to ~200 Hz) of each run in ``runs``; returns the file names written in ``out_dir``."""
    from ..plotting.signals import cwt_map_figure
    from ..signals import cwt_morlet

    files = []
    for r in runs:
        res, keep, fs = _steady(r)
        if f"{FLOOR}/acc_z" not in res.channels:
            continue
        step = max(1, int(fs // 200))
        tf = cwt_morlet(res[f"{FLOOR}/acc_z"][keep][::step], fs / step, (1.0, 20.0))
        file = f"floor_vertical_cwt_{r.case.variant}.png"
        cwt_map_figure(tf, Path(out_dir) / file, title=f"{r.case.variant}: middle-floor vertical acceleration, Morlet CWT")
        files.append(file)
    return files


def _render_peak(run, out_dir: Path) -> list[str]:
    """The carbody at its peak deformation (largest modal-coordinate norm after settling), as a
    PNG, and an animation over one 0.5 s window around it (a frame every 5 ms, 10x slow motion)."""
    res, keep, fs = _steady(run)
    names = sorted((k for k in res.channels if k.startswith("carbody/cg/mode")), key=lambda k: int(k[15:]))
    if not names:
        return []
    from fem_modes import ModalBody, render_deformation, render_deformation_gif

    flex = run.case.vehicle.flexible
    path = Path(flex.modal_body)
    body = ModalBody.load(path if path.is_absolute() else run.path.parent / path)
    q = np.column_stack([res[k] for k in names])
    q[~keep] = 0.0
    i = int(np.argmax(np.linalg.norm(q, axis=1)))
    png, gif = f"carbody_deformation_{run.case.variant}.png", f"carbody_deformation_{run.case.variant}.gif"
    render_deformation(body, q[i], out_dir / png, f"{run.case.variant}: carbody at t = {res.time[i]:.2f} s")
    half, step = int(0.25 * fs), max(1, int(0.005 * fs))
    window = np.arange(max(0, i - half), min(len(q), i + half), step)
    render_deformation_gif(body, q[window], res.time[window], out_dir / gif,
                           f"{run.case.variant}: carbody {res.time[window[0]]:.2f}-{res.time[window[-1]]:.2f} s")
    return [png, gif]
