"""Analyses as a registry: what a study point (or a command) computes from a resolved case.

Contract: an :class:`Analysis` has a ``name``, the case ``section`` that holds its settings, and
``evaluate(case, workdir, metrics) -> dict`` that computes the analysis of one resolved
:class:`~vtcs.cases.Case` and returns its outputs (numbers, strings or 1-D arrays; the units are
in ``outputs`` and in the metric specs). A physical "no result" (no stable-to-unstable change in
the range) raises :class:`~vtcs.errors.StabilityError`; bad input raises ``ValueError``.
Registering a new analysis is one function and one :func:`register_analysis`.

Shipped: ``critical_speed`` (smallest bifurcation point of the linear model), ``root_locus`` (the
least damped mode at each speed), ``run`` (a co-simulation and its ``[[study.metrics]]``),
``bifurcation`` (brute force and path-following of the nonlinear lateral model: the nonlinear
critical speed and the lowest fold).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import CaseError

__all__ = ["ANALYSES", "Analysis", "case_vehicle", "check_study", "nominal_value", "point_case", "register_analysis",
           "swept_kind"]


@dataclass(frozen=True)
class Analysis:
    """A registered analysis: its settings section, its own outputs (name -> (unit, description))
    and whether it is a time-domain analysis (which keeps ``[[study.metrics]]``)."""

    name: str
    section: str
    evaluate: Callable
    outputs: dict
    time_domain: bool = False
    description: str = ""


ANALYSES: dict[str, Analysis] = {}


def register_analysis(name: str, section: str, outputs: dict, time_domain: bool = False,
                      description: str = "") -> Callable:
    """Decorator adding ``evaluate(case, workdir, metrics) -> dict`` to :data:`ANALYSES`."""
    def deco(fn: Callable) -> Callable:
        ANALYSES[name] = Analysis(name, section, fn, outputs, time_domain, description)
        return fn
    return deco


def case_vehicle(case):
    """The case's vehicle with its overrides; the parameter files are read once per process and
    content (an edited file is read again, not served from the cache)."""
    from ..results.fingerprint import file_digest
    from ..vehicle import vehicle_files

    source = case.vehicle_source()
    base = _loaded_vehicle(source, tuple(file_digest(f) for f in vehicle_files(source).values()))
    return base.with_parameters(**case.vehicle.parameters) if case.vehicle.parameters else base


@functools.lru_cache(maxsize=8)
def _loaded_vehicle(source: str, _digests: tuple[str, ...]):
    from ..vehicle import load_vehicle

    return load_vehicle(source)


@register_analysis("critical_speed", "critical_speed",
                   {"speed": ("m/s", "smallest bifurcation point"), "frequency": ("Hz", "unstable mode"),
                    "mode": ("", "unstable mode")},
                   description="smallest bifurcation point of the linear model")
def _critical_speed(case, workdir, metrics) -> dict:
    from ..cases.analyses import KMH
    from ..stability import critical_speed

    cs = case.critical_speed
    r = critical_speed(case_vehicle(case), cs.range_ms, cs.method, tol=cs.tol_kmh * KMH)
    return {"speed": r.speed, "frequency": r.frequency_hz, "mode": r.mode}


@register_analysis("root_locus", "root_locus",
                   {"min_damping_ratio": ("1", "damping ratio of the least damped mode per speed"),
                    "frequency": ("Hz", "frequency of the least damped mode per speed")},
                   description="the least damped mode of the linear model at each speed")
def _root_locus(case, workdir, metrics) -> dict:
    from ..stability import growth_rate

    vehicle = case_vehicle(case)
    zeta, freq = [], []
    for v in case.root_locus.speeds():
        re, lam, _ = growth_rate(vehicle, float(v))
        zeta.append(-re / abs(lam))
        freq.append(abs(lam.imag) / (2 * np.pi))
    return {"min_damping_ratio": np.array(zeta), "frequency": np.array(freq)}


@register_analysis("run", "run", {}, time_domain=True,
                   description="co-simulation of the vehicle on the track; outputs are the study's metrics")
def _run(case, workdir, metrics, history: Path | None = None) -> dict:
    from ..cosim.runner import build_simulation
    from .metrics import evaluate_metrics

    sim, conicity = build_simulation(case, Path(workdir))
    res = sim.run(case.run.distance_m, path=history, output_dt=1.0 / case.run.output_rate_hz,
                  case_toml=case.to_toml() if history else "", progress=False)
    values, problems = evaluate_metrics(res, case, metrics)
    return {"equivalent_conicity_3mm": conicity, **values, **({"error": "; ".join(problems)} if problems else {})}


@register_analysis("bifurcation", "bifurcation",
                   {"nonlinear_critical_speed": ("m/s", "lowest speed with an oscillating brute-force attractor or "
                                                        "a stable periodic orbit (BifurcationDiagram.lowest_oscillating)"),
                    "fold_speed": ("m/s", "lowest fold of the path-followed hunting branches (NaN: none followed)")},
                   description="brute force and path-following of the nonlinear lateral model")
def _bifurcation(case, workdir, metrics) -> dict:
    import hashlib

    from ..stability.vehicle_nonlinear.run_case import run_bifurcation_case

    # each point in its own folder (its stored brute-force runs resume like vtcs bifurcation's)
    folder = Path(workdir) / "bifurcation" / hashlib.sha256(case.to_toml().encode()).hexdigest()[:16]
    (res,) = run_bifurcation_case(case, folder, executor="serial", progress=False)
    folds = [info["fold_kmh"] / 3.6 for info in res.summary["path_following"].values()
             if info.get("fold_kmh") is not None]
    return {"nonlinear_critical_speed": res.diagram.lowest_oscillating(), "fold_speed": min(folds, default=np.nan)}


def swept_kind(case, key: str) -> str:
    """``"case"`` for a case key (``"run.speed_kmh"``), ``"vehicle"`` for a vehicle parameter."""
    import dataclasses

    from ..cases import Case

    head = key.split(".", 1)[0]
    return "case" if head in {f.name for f in dataclasses.fields(Case)} and "." in key else "vehicle"


def nominal_value(case, key: str, where: str) -> float:
    """The value a multiplier (``scale``) multiplies: the case's value of a case key, the vehicle's
    (shipped, with the case's overrides) of a vehicle parameter."""
    if swept_kind(case, key) == "vehicle":
        try:
            return float(case_vehicle(case).parameters.value(key))
        except (ValueError, KeyError) as exc:
            raise CaseError(f"{where}: {str(exc).strip(chr(34) + chr(39))}") from None
    value = case.value(key)
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise CaseError(f"{where}: scale on {key!r}, which has no numeric value in the case (have {value!r}); "
                        f"give lower/upper or values instead")
    return float(value)


def point_case(case, values):
    """``case`` with a point's values set: case keys through :meth:`~vtcs.cases.Case.with_values`
    (validated as a whole), vehicle parameters as ``[vehicle] parameters`` overrides (checked against
    their bounds when the vehicle is built, and for every point by :func:`~.points.design_points`)."""
    import dataclasses

    case = dataclasses.replace(case, study=None)
    keys = {k: v for k, v in values if swept_kind(case, k) == "case"}
    params = {k: v for k, v in values if swept_kind(case, k) == "vehicle"}
    if keys:
        case = case.with_values(keys)
    if params:
        case = dataclasses.replace(case, vehicle=dataclasses.replace(
            case.vehicle, parameters={**case.vehicle.parameters, **params}))
    return case


def check_study(case, where: str) -> None:
    """Refuse a ``[study]`` its case cannot run, before any point: the analysis' section, metrics,
    figure metrics, every swept key (vehicle parameters and case keys), multipliers and bounds."""
    from track.parameters import did_you_mean

    study = case.study
    analysis = ANALYSES[study.analysis]
    if getattr(case, analysis.section) is None:
        raise CaseError(f"{where}.analysis = {study.analysis!r} needs a [{analysis.section}] table in the case")
    if analysis.time_domain and not study.metrics:
        raise CaseError(f"{where}: a time-domain study names its [[study.metrics]] (e.g. kind = 'rms', "
                        f"channel = 'carbody/floor_mid/acc_y')")
    if study.metrics and not analysis.time_domain:
        raise CaseError(f"{where}.metrics: analysis {study.analysis!r} has fixed outputs "
                        f"({', '.join(analysis.outputs)}); [[study.metrics]] are for analysis = 'run'")
    known = list(analysis.outputs) + [m.name for m in study.metrics]
    for f in study.figures:
        if f.metric and f.metric not in known:
            raise CaseError(f"{where}: figure {f.title!r} metric = {f.metric!r}: expected one of {', '.join(known)}"
                            + did_you_mean(f.metric, known))
    from .points import design_points

    for variant in case.variants_resolved():
        design_points(variant, f"{where} (variant {variant.variant!r})" if case.variants else where)
