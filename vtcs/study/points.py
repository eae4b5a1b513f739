"""The points of a study design: which values of which keys each evaluation uses."""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass

import numpy as np

from ..errors import CaseError

__all__ = ["StudyPoint", "design_points"]


@dataclass(frozen=True)
class StudyPoint:
    """One evaluation: its variant, the range it belongs to (``""`` for grids and sampled designs)
    and the values it sets (``(key, value)`` pairs, multipliers already applied)."""

    variant: str
    series: str
    values: tuple[tuple[str, float], ...]

    @property
    def key(self) -> str:
        """Stable identity of the point in the study file (what resuming matches on)."""
        return json.dumps({"variant": self.variant, "series": self.series,
                           "values": [[n, repr(v)] for n, v in self.values]})


def _scaled(case, rng, samples: np.ndarray, where: str) -> list[tuple[tuple[str, float], ...]]:
    """Per sample, the values of every key of the range (multipliers times each key's nominal)."""
    from .analyses import nominal_value

    nominal = [nominal_value(case, n, where) if rng.scale is not None else 1.0 for n in rng.names]
    return [tuple((n, float(s * m)) for n, m in zip(rng.names, nominal)) for s in samples]


def _sampled(case, study, where: str) -> list[tuple[tuple[str, float], ...]]:
    """``samples`` points between the ranges' bounds: Latin hypercube or plain Monte Carlo (seeded)."""
    d = len(study.parameters)
    if study.design == "latin_hypercube":
        from scipy.stats import qmc

        unit = qmc.LatinHypercube(d=d, seed=study.seed).random(study.samples)
    else:
        unit = np.random.default_rng(study.seed).random((study.samples, d))
    per_range = []
    for j, rng in enumerate(study.parameters):
        lo, hi = rng.bounds
        per_range.append(_scaled(case, rng, lo + (hi - lo) * unit[:, j], f"{where}.parameters[{j}]"))
    return [tuple(v for r in rows for v in r) for rows in zip(*per_range)]


def design_points(case, where: str = "study") -> list[StudyPoint]:
    """All points of the case's ``[study]`` for this (resolved) variant: each range alone
    (``one_at_a_time``), their Cartesian product (``grid``) or ``samples`` sampled points. Every point
    is checked before any runs: swept keys exist, values lie in their parameters' bounds."""
    from .analyses import case_vehicle, point_case, swept_kind

    study = case.study
    if study.design == "one_at_a_time":
        points = [StudyPoint(case.variant, r.key, vals) for j, r in enumerate(study.parameters)
                  for vals in _scaled(case, r, r.samples(), f"{where}.parameters[{j}]")]
    elif study.design == "grid":
        axes = [_scaled(case, r, r.samples(), f"{where}.parameters[{j}]") for j, r in enumerate(study.parameters)]
        points = [StudyPoint(case.variant, "", tuple(v for part in combo for v in part))
                  for combo in itertools.product(*axes)]
    else:
        points = [StudyPoint(case.variant, "", vals) for vals in _sampled(case, study, where)]
    bad, parameters = [], None
    for p in points:
        try:
            point_case(case, p.values)
            params = {k: v for k, v in p.values if swept_kind(case, k) == "vehicle"}
            if params:
                parameters = parameters or case_vehicle(case).parameters
                parameters.with_values(**params)      # names and bounds
        except (ValueError, KeyError) as exc:
            bad.append(str(exc).strip("'\""))
    if bad:
        raise CaseError(f"{where}: {len(bad)} of {len(points)} points cannot run, e.g. {bad[0]}")
    return points

