"""Evaluating one study point (runs in worker processes)."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..case import KMH

__all__ = ["PointTask", "evaluate_point"]


@dataclass(frozen=True)
class PointTask:
    """Everything a worker needs, picklable: vehicle source, overrides, analysis settings."""

    key: str
    vehicle: str
    base: tuple[tuple[str, float], ...]
    values: tuple[tuple[str, float], ...]
    analysis: str
    range_ms: tuple[float, float] = (0.0, 0.0)
    method: str = "bisection"
    tol_ms: float = 1e-3
    speeds_ms: tuple[float, ...] = ()


def _vehicle(source: str, base: tuple[tuple[str, float], ...]):
    """The study's base vehicle, loaded once per process and content of its files (an edited file is
    read again, not served from the cache)."""
    from ..results.fingerprint import file_digest
    from ..vehicle import vehicle_files

    return _loaded_vehicle(source, base, tuple(file_digest(f) for f in vehicle_files(source).values()))


@functools.lru_cache(maxsize=8)
def _loaded_vehicle(source: str, base: tuple[tuple[str, float], ...], _digests: tuple[str, ...]):
    from ..vehicle import load_vehicle

    v = load_vehicle(source)
    return v.with_parameters(**dict(base)) if base else v


def evaluate_point(task: PointTask) -> dict:
    """Result record of one point; failures are recorded, not raised.

    ``status`` is ``"ok"``, ``"no_sbp"`` (the analysis ran, but the range holds no
    stable-to-unstable change) or ``"failed"`` (the point could not be evaluated).

    ``critical_speed``: ``speed`` [m/s], ``frequency`` [Hz], ``mode``; ``root_locus``:
    least damping ratio and its frequency at each speed.
    """
    from ..errors import StabilityError
    from ..stability import critical_speed, growth_rate

    try:
        vehicle = _vehicle(task.vehicle, task.base).with_parameters(**dict(task.values))
        if task.analysis == "critical_speed":
            r = critical_speed(vehicle, task.range_ms, task.method, tol=task.tol_ms)
            return {"status": "ok", "speed": r.speed, "frequency": r.frequency_hz, "mode": r.mode, "error": ""}
        zeta, freq = [], []
        for v in task.speeds_ms:
            re, lam, _ = growth_rate(vehicle, v)
            zeta.append(-re / abs(lam))
            freq.append(abs(lam.imag) / (2 * np.pi))
        return {"status": "ok", "min_damping_ratio": zeta, "frequency": freq, "error": ""}
    except StabilityError as exc:
        # a physical outcome: no SBP inside the range (or unstable at its lower end)
        return {"status": "no_sbp", "error": str(exc)}
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        return {"status": "failed", "error": str(exc)}


def tasks_for(spec, points) -> list[PointTask]:
    """Worker tasks for the study points."""
    base = tuple(sorted(spec.vehicle.parameters.items()))
    common = {"vehicle": spec.vehicle_source(), "base": base, "analysis": spec.study.analysis}
    if spec.study.analysis == "critical_speed":
        cs = spec.critical_speed
        common.update(range_ms=(cs.range_kmh[0] * KMH, cs.range_kmh[1] * KMH), method=cs.method,
                      tol_ms=cs.tol_kmh * KMH)
    else:
        common.update(speeds_ms=tuple(v * KMH for v in spec.root_locus.speeds_kmh))
    _check_bounds(common["vehicle"], base, points)
    return [PointTask(key=p.key, values=p.values, **common) for p in points]


def _check_bounds(source: str, base, points) -> None:
    """Refuse the study before any point runs if a point lies outside its parameters' bounds (they
    failed one by one after the start before)."""
    from ..errors import CaseError

    params = _vehicle(source, base).parameters
    bad = []
    for p in points:
        try:
            params.with_values(**dict(p.values))
        except ValueError as exc:
            bad.append(str(exc))
    if bad:
        raise CaseError(f"study: {len(bad)} of {len(points)} points lie outside the bounds of their parameters, "
                        f"e.g. {bad[0]}; narrow [[parameters]] lower/upper")
