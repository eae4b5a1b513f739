"""Study figures: result sets superimposed (paper 000, Figures 7-12 style; paper 001, Fig. 10, 12)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .figures import new_figure, save

__all__ = ["compare_studies", "study_figures", "summary_table"]


def _nominal(result, series: str) -> float:
    from ..study.analyses import nominal_value

    rng = next(r for r in result.spec.parameters if r.key == series)
    return nominal_value(result.case.variants_resolved()[0], rng.names[0], "figure")


def _axis(result, metric: str) -> tuple[float, str]:
    """Scale and label of a metric's axis (SBP speeds in km/h at this edge)."""
    from ..study.runner import output_units

    unit, description = output_units(result.case).get(metric, ("", ""))
    if unit == "m/s":
        return 3.6, f"{description or metric} [km/h]"
    return 1.0, f"{metric} [{unit or '-'}]"


def _by_against(result, key: str, metric: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Curves of ``metric`` against swept key ``key``, one per variant and value of the other keys."""
    curves: dict[str, list] = {}
    for k, rec in result.records.items():
        m = json.loads(k)
        values = {n: float(v) for n, v in m["values"]}
        if key not in values:
            continue
        rest = ", ".join(f"{n} = {v:.4g}" for n, v in values.items() if n != key)
        label = ", ".join(s for s in ((m["variant"] if len(result.case.variants) else ""), rest) if s)
        y = rec.get(metric, np.nan) if rec["status"] == "ok" else np.nan
        curves.setdefault(label or metric, []).append((values[key], y))
    out = {}
    for label, pts in curves.items():
        pts.sort()
        out[label] = (np.array([p[0] for p in pts], float), np.array([p[1] for p in pts], float))
    return out


def study_figures(result, out_dir: Path) -> list[Path]:
    """One figure per ``[[study.figures]]`` entry; returns the paths."""
    files = []
    for spec in result.spec.figures:
        metric = spec.metric or result.main_output
        scale, ylabel = _axis(result, metric)
        fig, ax = new_figure(figsize=(6.4, 4.4))
        if spec.against:
            for label, (x, y) in _by_against(result, spec.against, metric).items():
                ax.plot(x, y * scale, marker="o", ms=3, lw=1.4, label=label)
            ax.set_xlabel(spec.against)
        else:
            for series in spec.parameters:
                x, y = result.curve(series, metric)
                if spec.x == "relative":
                    x = x / _nominal(result, series)
                ax.plot(x, y * scale, marker="o", ms=3, lw=1.4, label=series)
            rng = next(r for r in result.spec.parameters if r.key == spec.parameters[0])
            ax.set_xlabel("parameter / nominal [-]" if spec.x == "relative" else
                          f"{rng.names[0]} [{_unit(result, rng.names[0])}]")
        ax.set_ylabel(ylabel)
        ax.set_title(spec.title)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        files.append(out_dir / spec.file)
        save(fig, files[-1])
    return files


def _unit(result, name: str) -> str:
    from ..study.analyses import case_vehicle, swept_kind

    case = result.case.variants_resolved()[0]
    if swept_kind(case, name) == "case":
        return name.rsplit("_", 1)[-1] if "_" in name else "-"
    return case_vehicle(case).parameters[name].unit


def compare_studies(results, metric: str, against: str, path: str | Path, title: str = "") -> Path:
    """Several studies on one figure: ``metric`` against the swept key ``against``, one curve per
    study, variant and value of the other keys (paper 000's superimposed result sets)."""
    fig, ax = new_figure(figsize=(6.4, 4.4))
    for r in results:
        scale, ylabel = _axis(r, metric)
        for label, (x, y) in _by_against(r, against, metric).items():
            ax.plot(x, y * scale, marker="o", ms=3, lw=1.4, label=f"{r.spec.name}: {label}")
    ax.set_xlabel(against)
    ax.set_ylabel(ylabel)
    ax.set_title(title or f"{metric} against {against}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, Path(path))
    return Path(path)


def summary_table(result) -> list[tuple[str, float, float, float]]:
    """Per series: name, SBP at the lower and upper bound [km/h], and the change [%]."""
    rows = []
    for rng in result.spec.parameters:
        _, y = result.curve(rng.key)
        lo, hi = y[0] * 3.6, y[-1] * 3.6
        rows.append((rng.key, lo, hi, 100 * (hi - lo) / lo if np.isfinite(lo) and lo else np.nan))
    return rows
