"""Choosing what of a run's result to export: the flexible body's coordinates over a time window."""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np

from ..errors import CaseError

__all__ = ["deformation_window"]


def _case(result) -> dict:
    try:
        return tomllib.loads(result.attrs.get("case_toml", ""))
    except tomllib.TOMLDecodeError as exc:
        raise CaseError(f"{result.path}: the stored case is not valid TOML ({exc})") from None


def _modal_body(result, case: dict, given: Path | None) -> Path:
    if given is not None:
        return Path(given)
    try:
        path = Path(case["vehicle"]["flexible"]["modal_body"])
    except KeyError:
        raise CaseError(f"{result.path}: the run's case names no [vehicle.flexible] modal body; give --modal-body"
                        ) from None
    return path if path.is_absolute() else Path(result.path).parent / path


def deformation_window(result, t0: float | None, t1: float | None, every: float, modal_body: Path | None = None):
    """``(modal-body path, times, coordinates)`` of a run's flexible carbody between ``t0`` and ``t1``
    [s] every ``every`` s; without a window, 0.25 s either side of the largest deformation after
    the settling distance (``[run] settle_m`` of the stored case)."""
    names = sorted((k for k in result.channels if k.startswith("carbody/cg/mode")), key=lambda k: int(k[15:]))
    if not names:
        raise CaseError(f"{result.path}: no flexible-body coordinates (carbody/cg/mode*): the run's carbody is rigid")
    if not every > 0:
        raise CaseError(f"--every {every}: must be > 0 s")
    case = _case(result)
    t = np.asarray(result.time)
    q = np.column_stack([np.asarray(result[k]) for k in names])
    if t0 is None or t1 is None:
        run = case.get("run", {})
        settle = run.get("settle_m", 0.0) / (run["speed_kmh"] / 3.6) if "speed_kmh" in run else 0.0
        peak = t[int(np.argmax(np.where(t >= settle, np.linalg.norm(q, axis=1), -1.0)))]
        t0 = max(t[0], peak - 0.25) if t0 is None else t0
        t1 = min(t[-1], peak + 0.25) if t1 is None else t1
    if not t[0] - 1e-9 <= t0 < t1 <= t[-1] + 1e-9:
        raise CaseError(f"--from {t0:g} --to {t1:g}: expected {t[0]:g} <= from < to <= {t[-1]:g} s (the run)")
    step = max(1, int(round(every / (t[1] - t[0]))))
    pick = np.flatnonzero((t >= t0 - 1e-12) & (t <= t1 + 1e-12))[::step]
    return _modal_body(result, case, modal_body), t[pick], q[pick]
