"""Figures of signal and comfort analyses: time histories, PSD comparison, CWT map, Sperling per window.

matplotlib loads lazily through :func:`vtcs.plotting.figures.new_figure` (Agg backend).
Each function returns the figure, saved to ``path`` when given.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .figures import new_figure, save

__all__ = ["cwt_map_figure", "psd_comparison_figure", "sperling_figure", "time_history_figure"]


def time_history_figure(times: np.ndarray | Mapping[str, np.ndarray], channels: Mapping[str, np.ndarray], path=None,
                        unit: str = "m/s^2", overlay: bool = True, title: str | None = None):
    """Time histories of ``channels`` (name -> samples [unit]) over ``times`` [s] (one array for all,
    or name -> array for runs of different lengths): all on one axis (``overlay``) or one axis per
    channel, sharing the time axis."""
    n_axes = 1 if overlay else len(channels)
    fig, axes = new_figure(n_axes, 1, figsize=(9, 2.2 + 1.6 * n_axes), sharex=True, squeeze=False)
    for k, (name, values) in enumerate(channels.items()):
        ax = axes[0 if overlay else k, 0]
        ax.plot(times[name] if isinstance(times, Mapping) else times, values, lw=0.7, label=name)
        ax.set_ylabel(f"[{unit}]" if overlay else f"{name}\n[{unit}]")
        ax.grid(alpha=0.3)
    if overlay:
        axes[0, 0].legend(fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    if title:
        axes[0, 0].set_title(title)
    return save(fig, path)


def psd_comparison_figure(spectra: Mapping[str, object], path=None, band: tuple[float, float] | None = None,
                          title: str | None = None):
    """PSDs (name -> :class:`vtcs.signals.Spectrum`) on one axis, logarithmic density; each
    legend entry names the peak frequency within ``band`` (whole range if None) to the PSD's
    resolution, which it states."""
    fig, ax = new_figure(figsize=(8, 4.5))
    for name, spectrum in spectra.items():
        f, p = spectrum.frequencies, spectrum.density
        keep = slice(None) if band is None else (f >= band[0]) & (f <= band[1])
        ax.semilogy(f[keep], p[keep], lw=1.0, label=f"{name} (peak {spectrum.main_frequency(band):g} Hz, "
                                                    f"resolution {spectrum.resolution:.2g} Hz)")
    unit = next(iter(spectra.values())).unit if spectra else "unit"
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"PSD [({unit})$^2$/Hz]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    return save(fig, path)


def cwt_map_figure(tf_map, path=None, title: str | None = None, max_points: int = 2000):
    """Time-frequency map |W| (or |STFT|) [unit] of a :class:`vtcs.signals.TimeFrequencyMap`;
    logarithmic frequency axis for a CWT. Long records are thinned to ``max_points`` times for drawing."""
    step = max(1, len(tf_map.times) // max_points)
    times, magnitude = tf_map.times[::step], tf_map.magnitude[::step]
    fig, ax = new_figure(figsize=(9, 4.5))
    mesh = ax.pcolormesh(times, tf_map.frequencies, magnitude.T, shading="nearest", cmap="viridis")
    if tf_map.method == "cwt":
        ax.set_yscale("log")
    fig.colorbar(mesh, ax=ax, label=f"|{'W' if tf_map.method == 'cwt' else 'STFT'}| [{tf_map.unit}]")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("frequency [Hz]")
    if title:
        ax.set_title(title)
    return save(fig, path)


def sperling_figure(results: Mapping[str, object], path=None, title: str | None = None):
    """Sperling index per window (name -> :class:`vtcs.comfort.SperlingResult`) as grouped bars,
    with the grade limits 2.5 / 2.75 / 3.0 drawn as lines."""
    from ..comfort.sperling import SPERLING_GRADES

    fig, ax = new_figure(figsize=(9, 4))
    width = 0.8 / max(len(results), 1)
    for k, (name, result) in enumerate(results.items()):
        x = np.arange(result.per_window.size) + (k - (len(results) - 1) / 2) * width
        ax.bar(x, result.per_window, width=width, label=f"{name} (max {result.index:.2f}, {result.grade})")
    for grade, limit in SPERLING_GRADES:
        ax.axhline(limit, color="k", lw=0.8, ls="--")
        ax.annotate(grade, (1.0, limit), xycoords=("axes fraction", "data"), fontsize=7, ha="right", va="bottom")
    first = next(iter(results.values()))
    ax.set_xlabel(f"window ({first.window_s:g} s each)")
    ax.set_ylabel("Sperling index W [-]")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3, axis="y")
    if title:
        ax.set_title(title)
    return save(fig, path)
