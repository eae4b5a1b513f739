"""Running a parametric study: resumable, parallel, with progress."""

from __future__ import annotations

import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from track.atomic import set_aside

from .evaluate import evaluate_point, tasks_for
from .executors import EXECUTORS
from .points import design_points
from .spec import StudySpec
from .store import Journal, read_points, study_fingerprint, write_points

__all__ = ["StudyResult", "run_study"]


@dataclass(frozen=True)
class StudyResult:
    """Finished points of a study.

    Attributes
    ----------
    spec : StudySpec
        The study.
    records : dict
        ``key -> record`` (see :func:`vtcs.study.evaluate.evaluate_point`).
    series : dict
        ``key -> series name`` (the parameter range the point belongs to).
    path : Path
        The study file.
    computed : int
        Points computed in this run (the rest came from the file).
    """

    spec: StudySpec
    records: dict
    series: dict
    path: Path
    computed: int

    def curve(self, series: str) -> tuple[np.ndarray, np.ndarray]:
        """Parameter values and SBP speeds [m/s] of one series, sorted by value (NaN where failed)."""
        xs, ys = [], []
        for key, rec in self.records.items():
            if self.series[key] != series:
                continue
            xs.append(json.loads(key)["values"][0][1])
            ys.append(rec.get("speed", np.nan) if rec["status"] == "ok" else np.nan)
        order = np.argsort(np.array(xs, float))
        return np.array(xs, float)[order], np.array(ys, float)[order]

    @property
    def failures(self) -> dict[str, str]:
        """``key -> error message`` of points that could not be evaluated."""
        return {k: r["error"] for k, r in self.records.items() if r["status"] == "failed"}

    @property
    def without_sbp(self) -> dict[str, str]:
        """``key -> message`` of points whose range holds no SBP (a result, not an error)."""
        return {k: r["error"] for k, r in self.records.items() if r["status"] == "no_sbp"}

    def plot(self, out_dir: str | Path) -> list[Path]:
        """The study's ``[[figures]]`` in ``out_dir``; returns the files."""
        from ..plotting.study import study_figures

        return study_figures(self, Path(out_dir))


def run_study(spec: StudySpec, out_dir: str | Path, executor: str = "process", workers: int | None = None,
              scheduler=None, progress: bool = True, flush_seconds: float = 2.0) -> StudyResult:
    """Evaluate every point not already in ``out_dir/study.h5``.

    Parameters
    ----------
    spec : StudySpec
        The study (:func:`vtcs.study.load_study`).
    out_dir : str or Path
        Output folder; ``study.h5`` there is read first and extended (resumable).
    executor : str
        A key of :data:`~vtcs.study.executors.EXECUTORS`.
    workers : int, optional
        Local worker processes (default: all cores).
    scheduler : str or distributed.Client, optional
        Dask scheduler for ``executor="dask"``.
    progress : bool
        Show a progress bar.
    flush_seconds : float
        At most this long between rewrites of the study file.

    Returns
    -------
    StudyResult
    """
    if executor not in EXECUTORS:
        raise ValueError(f"unknown executor {executor!r}; known: {', '.join(EXECUTORS)}")
    path = Path(out_dir) / "study.h5"
    points = design_points(spec)
    tasks = tasks_for(spec, points)
    inputs = study_fingerprint(tasks[0])
    records, stale = read_points(path, inputs)
    if stale:      # computed from other inputs: kept beside, never mixed in
        kept = set_aside(path)
        print(f"{path}: not reused ({'; '.join(stale)}); moved to {kept.name}, all points run again",
              file=sys.stderr)
    path.parent.mkdir(parents=True, exist_ok=True)
    journal = Journal(path, inputs)
    records.update(journal.read())      # points finished after the last rewrite of study.h5
    series = {p.key: p.series for p in points}
    series.update({k: json.loads(k)["series"] for k in records if k not in series})
    todo = [t for t in tasks if t.key not in records]
    toml = spec.to_toml()
    last = time.monotonic()
    bar = None
    if progress and todo:
        from tqdm import tqdm

        bar = tqdm(total=len(tasks), initial=len(tasks) - len(todo), desc=spec.study.name, unit="pt")

    def rewrite():
        write_points(path, records, series, toml, inputs, spec.study.analysis)
        journal.clear()

    try:
        for task, rec in EXECUTORS[executor](evaluate_point, todo, workers, scheduler):
            records[task.key] = rec
            journal.append(task.key, rec)
            if bar:
                bar.update()
            if time.monotonic() - last > flush_seconds:
                rewrite()
                last = time.monotonic()
    finally:
        if bar:
            bar.close()
        if todo or journal.path.exists():
            rewrite()
    return StudyResult(spec, records, series, path, len(todo))
