"""Study files: a vehicle, parameters to vary with bounds and sampling, an analysis.

Example (``examples/hunting_railhunt/study.toml``)::

    [study]
    name = "railhunt"
    design = "one_at_a_time"          # or "grid"
    analysis = "critical_speed"       # or "root_locus"

    [vehicle]
    name = "railhunt17"

    [critical_speed]
    range_kmh = [10.0, 900.0]

    [[parameters]]
    name = "w1.conicity"              # or a list: varied together
    lower = 0.05
    upper = 0.40
    count = 8                         # or step = 0.05

    [[figures]]
    title = "SBP vs wheelset conicity"
    file = "conicity.png"
    parameters = ["w1.conicity", "w2.conicity", "w3.conicity", "w4.conicity"]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..case import CriticalSpeedSpec, VehicleSpec, read_toml
from ..errors import CaseError
from ..schema import check_file_name, from_table, to_table

__all__ = ["FigureSpec", "ParameterRange", "RootLocusPoints", "StudyHeader", "StudySpec", "load_study"]

DESIGNS = ("one_at_a_time", "grid")
ANALYSES = ("critical_speed", "root_locus")


@dataclass(frozen=True)
class StudyHeader:
    """``[study]``."""

    name: str
    analysis: str = "critical_speed"
    design: str = "one_at_a_time"

    def validate(self, where: str) -> None:
        check_file_name(f"{where}.name", self.name)
        if self.design not in DESIGNS:
            raise CaseError(f"{where}.design = {self.design!r}: expected one of {', '.join(DESIGNS)}")
        if self.analysis not in ANALYSES:
            raise CaseError(f"{where}.analysis = {self.analysis!r}: expected one of {', '.join(ANALYSES)}")


@dataclass(frozen=True)
class ParameterRange:
    """``[[parameters]]``: one parameter (or several varied together) and its sampling."""

    name: str | list[str]
    lower: float
    upper: float
    count: int | None = None
    step: float | None = None
    label: str = ""

    @property
    def names(self) -> list[str]:
        return [self.name] if isinstance(self.name, str) else list(self.name)

    @property
    def key(self) -> str:
        """How figures and result files refer to this range."""
        return self.label or "+".join(self.names)

    def validate(self, where: str) -> None:
        if not self.names:
            raise CaseError(f"{where}.name: give at least one parameter name")
        if not self.lower < self.upper:
            raise CaseError(f"{where}: lower = {self.lower} must be below upper = {self.upper}")
        if (self.count is None) == (self.step is None):
            raise CaseError(f"{where}: give exactly one of 'count' or 'step'")
        if self.count is not None and self.count < 2:
            raise CaseError(f"{where}.count = {self.count}: need at least 2 samples")
        if self.step is not None and not 0 < self.step <= self.upper - self.lower:
            raise CaseError(f"{where}.step = {self.step}: must be > 0 and at most upper - lower")

    def values(self) -> np.ndarray:
        """Sample values, both bounds included."""
        if self.count is not None:
            return np.linspace(self.lower, self.upper, self.count)
        n = int(np.floor((self.upper - self.lower) / self.step + 1e-9))
        vals = self.lower + self.step * np.arange(n + 1)
        return vals if np.isclose(vals[-1], self.upper) else np.append(vals, self.upper)


@dataclass(frozen=True)
class RootLocusPoints:
    """``[root_locus]`` of a study: speeds at which the least-damped mode is recorded."""

    speeds_kmh: list[float]

    def validate(self, where: str) -> None:
        if not self.speeds_kmh or min(self.speeds_kmh) <= 0:
            raise CaseError(f"{where}.speeds_kmh = {self.speeds_kmh}: give positive speeds")


@dataclass(frozen=True)
class FigureSpec:
    """``[[figures]]``: result sets superimposed on one plot (paper 000, Figure 7 style)."""

    title: str
    file: str
    parameters: list[str]
    x: str = "value"

    def validate(self, where: str) -> None:
        check_file_name(f"{where}.file", self.file, (".png", ".svg", ".pdf"))
        if self.x not in ("value", "relative"):
            raise CaseError(f"{where}.x = {self.x!r}: expected 'value' or 'relative'")


@dataclass(frozen=True)
class StudySpec:
    """A validated study; ``to_toml`` round-trips."""

    study: StudyHeader
    vehicle: VehicleSpec
    parameters: list[ParameterRange]
    critical_speed: CriticalSpeedSpec | None = None
    root_locus: RootLocusPoints | None = None
    figures: list[FigureSpec] = field(default_factory=list)
    path: Path | None = field(default=None, compare=False)

    def to_toml(self) -> str:
        import tomli_w

        table = to_table(self)
        table.pop("path", None)
        return tomli_w.dumps(table)

    def vehicle_source(self) -> str:
        """The vehicle name, resolved against the study file's folder when it is a directory."""
        if self.path is not None and (self.path.parent / self.vehicle.name).is_dir():
            return str((self.path.parent / self.vehicle.name).resolve())
        return self.vehicle.name


def load_study(path: str | Path) -> StudySpec:
    """Load and validate a study file (errors name the file and key)."""
    path = Path(path)
    table = read_toml(path)
    if "path" in table:
        raise CaseError(f"{path}: unknown key 'path'")
    spec = from_table(StudySpec, table, str(path))
    if not spec.parameters:
        raise CaseError(f"{path}: no [[parameters]] to vary")
    if spec.study.analysis == "critical_speed" and spec.critical_speed is None:
        spec = StudySpec(spec.study, spec.vehicle, spec.parameters, CriticalSpeedSpec(), spec.root_locus,
                         spec.figures)
    if spec.study.analysis == "root_locus" and spec.root_locus is None:
        raise CaseError(f"{path}: analysis 'root_locus' needs a [root_locus] table with speeds_kmh")
    keys = [p.key for p in spec.parameters]
    for f in spec.figures:
        for name in f.parameters:
            if name not in keys:
                from track.parameters import did_you_mean

                raise CaseError(f"{path}: figure {f.title!r} names {name!r}, which no [[parameters]] entry varies"
                                + did_you_mean(name, keys))
    return StudySpec(spec.study, spec.vehicle, spec.parameters, spec.critical_speed, spec.root_locus,
                     spec.figures, path)
