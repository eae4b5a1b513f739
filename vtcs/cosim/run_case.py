"""Run cases: the input of ``vtcs run`` (co-simulation of one or more variants).

Example (``examples/diamond_mode/case.toml``)::

    [vehicle]
    name = "crh_trailer"
    [vehicle.flexible]            # optional: a flexible carbody
    body = "carbody"
    modal_body = "carbody.h5"     # relative to the output folder; built there if missing
    build = "diamond_carbody"
    modes = 30
    [contact]
    wheel = "S1002"               # or "hollow_worn", or a profile file
    rail = "60E1"
    [track]
    name = "crts2"
    [irregularity]
    spectrum = "china-ballastless"
    [run]
    speed_kmh = 350.0
    distance_m = 4000.0
    [[outputs]]
    name = "floor_mid"
    body = "carbody"
    point = [0.0, 1.0, 1.25]
    [[variants]]
    name = "standard"
    [[variants]]
    name = "worn"
    contact = { wheel = "hollow_worn" }

A route with turnouts (``examples/turnout_passage/case.toml``; ``vtcs.cosim.route_case``)::

    [[route.turnouts]]
    layout = "A"                  # paper 002 Fig. 21: A = No. 18 facing, B = trailing
    start_m = 300.0               # turnout start, metres of travel from the vehicle's start

Each variant is the base case with its tables merged in (keys validated the same way).
User-facing units are in the key names (km/h, mm); everything is SI inside.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path

from ..case import VehicleSpec, read_toml
from ..errors import CaseError
from ..schema import check_file_name, check_gauge_mm, check_range, from_table, inclination_ratio, to_table
from .route_case import RouteSpec, TurnoutSpec

__all__ = ["ContactSpec", "FlexibleSpec", "IrregularitySpec", "OutputSpec", "RouteSpec", "RunCase", "RunSpec",
           "TrackSpec", "TurnoutSpec", "load_run_case"]

BUILDERS = ("diamond_carbody",)


@dataclass(frozen=True)
class FlexibleSpec:
    """``[vehicle.flexible]``: a body made flexible by a Craig-Bampton ModalBody."""

    body: str
    modal_body: str
    modes: int | None = None
    node_tolerance: float = 0.005
    build: str = ""
    element_size: float = 0.5

    def validate(self, where: str) -> None:
        if self.build and self.build not in BUILDERS:
            raise CaseError(f"{where}.build = {self.build!r}: expected one of {', '.join(BUILDERS)}")
        if self.modes is not None and self.modes < 1:
            raise CaseError(f"{where}.modes = {self.modes}: must be >= 1")
        if not self.node_tolerance > 0:
            raise CaseError(f"{where}.node_tolerance = {self.node_tolerance}: must be > 0 (m)")


@dataclass(frozen=True)
class RunVehicle:
    """``[vehicle]`` of a run case."""

    name: str
    parameters: dict[str, float] = field(default_factory=dict)
    flexible: FlexibleSpec | None = None


@dataclass(frozen=True)
class ContactSpec:
    """``[contact]``: profiles, set-up and materials of the wheel-rail contact."""

    wheel: str = "S1002"
    rail: str = "60E1"
    wear_depth_mm: float = 1.44
    wear_half_width_mm: float = 20.0
    gauge_mm: float = 1435.0
    inclination: str = "1:40"
    flange_back_mm: float = 1360.0
    mu: float = 0.3
    E: float = 2.1e11
    nu: float = 0.28
    table_half_width_mm: float = 12.0
    n_strips: int = 30
    n_cells: int = 30

    def validate(self, where: str) -> None:
        inclination_ratio(self.inclination, f"{where}.inclination")
        if not 0 < self.mu <= 1:
            raise CaseError(f"{where}.mu = {self.mu}: expected 0 < mu <= 1")
        check_gauge_mm(self.gauge_mm, f"{where}.gauge_mm")
        # flange back below the gauge by two flange thicknesses (about 2 x 20-35 mm: EN 13715)
        check_range(f"{where}.flange_back_mm", self.flange_back_mm, self.gauge_mm - 120.0, self.gauge_mm - 20.0,
                    unit="mm")
        check_range(f"{where}.wear_depth_mm", self.wear_depth_mm, 0.0, 10.0, low_open=False, unit="mm")
        check_range(f"{where}.wear_half_width_mm", self.wear_half_width_mm, 0.0, 60.0, unit="mm")
        check_range(f"{where}.E", self.E, 0.0, 1e13, unit="Pa")
        check_range(f"{where}.nu", self.nu, 0.0, 0.5, low_open=False, high_open=True)
        check_range(f"{where}.table_half_width_mm", self.table_half_width_mm, 0.5, 40.0, low_open=False, unit="mm")
        for key in ("n_strips", "n_cells"):
            check_range(f"{where}.{key}", getattr(self, key), 4, 400, low_open=False)

    @property
    def inclination_value(self) -> float:
        return inclination_ratio(self.inclination, "contact.inclination")


@dataclass(frozen=True)
class TrackSpec:
    """``[track]``: the slab-track parameter set and overrides (``component.quantity``);
    ``n_slabs`` slab periods make the track window that moves with the vehicle (20: 130 m)."""

    name: str = "crts2"
    parameters: dict[str, float] = field(default_factory=dict)
    elements_per_bay: int = 3
    rotational_mass_scale: float = 1.0
    n_slabs: int = 20

    def validate(self, where: str) -> None:
        check_range(f"{where}.elements_per_bay", self.elements_per_bay, 1, 64, low_open=False)
        check_range(f"{where}.rotational_mass_scale", self.rotational_mass_scale, 0.0, 1e3)
        check_range(f"{where}.n_slabs", self.n_slabs, 2, 1000, low_open=False)


@dataclass(frozen=True)
class IrregularitySpec:
    """``[irregularity]``: a spectrum sample (or ``spectrum = "none"``) or a CSV file."""

    spectrum: str = "china-ballastless"
    seed: int = 1
    wavelength_m: list[float] = field(default_factory=lambda: [1.0, 120.0])
    file: str = ""

    def validate(self, where: str) -> None:
        w = self.wavelength_m
        if len(w) != 2 or not 0 < w[0] < w[1] <= 1e4:
            raise CaseError(f"{where}.wavelength_m = {w}: expected [shortest, longest] with 0 < shortest < longest "
                            f"<= 10000 m")
        if self.seed < 0:
            raise CaseError(f"{where}.seed = {self.seed}: expected an integer >= 0")


@dataclass(frozen=True)
class RunSpec:
    """``[run]``: speed, distance, step and output rate."""

    speed_kmh: float = 350.0
    distance_m: float = 4000.0
    dt: float = 1e-4
    output_rate_hz: float = 1000.0
    settle_m: float = 50.0
    #: simulated seconds per write buffer: the file gets a part and a checkpoint this often, so a
    #: killed run loses at most this much (each part costs a fixed time per channel)
    buffer_s: float = 4.0

    def validate(self, where: str) -> None:
        if not self.speed_kmh > 0:
            raise CaseError(f"{where}.speed_kmh = {self.speed_kmh}: must be > 0")
        if not self.distance_m > 0:
            raise CaseError(f"{where}.distance_m = {self.distance_m}: must be > 0")
        if not 0 < self.dt <= 1e-3:
            raise CaseError(f"{where}.dt = {self.dt}: expected 0 < dt <= 1e-3 s")
        if not 0 < self.output_rate_hz <= 1.0 / self.dt:
            raise CaseError(f"{where}.output_rate_hz = {self.output_rate_hz}: must lie in (0, 1/dt]")
        if not 0 <= self.settle_m < self.distance_m:
            raise CaseError(f"{where}.settle_m = {self.settle_m}: must lie in [0, distance_m)")
        check_range(f"{where}.buffer_s", self.buffer_s, 0.0, 60.0, unit="s")


@dataclass(frozen=True)
class OutputSpec:
    """``[[outputs]]``: a recorded point of a body (vehicle frame, m)."""

    name: str
    body: str
    point: list[float]

    def validate(self, where: str) -> None:
        if len(self.point) != 3:
            raise CaseError(f"{where}.point = {self.point}: expected [x, y, z] in m")


@dataclass(frozen=True)
class VariantSpec:
    """``[[variants]]``: a name and tables merged over the base case."""

    name: str
    vehicle: dict = field(default_factory=dict)
    contact: dict = field(default_factory=dict)
    track: dict = field(default_factory=dict)
    irregularity: dict = field(default_factory=dict)
    run: dict = field(default_factory=dict)

    def validate(self, where: str) -> None:
        check_file_name(f"{where}.name", self.name)


@dataclass(frozen=True)
class RunCase:
    """One fully merged variant of a run case."""

    vehicle: RunVehicle
    contact: ContactSpec = field(default_factory=ContactSpec)
    track: TrackSpec = field(default_factory=TrackSpec)
    irregularity: IrregularitySpec = field(default_factory=IrregularitySpec)
    run: RunSpec = field(default_factory=RunSpec)
    outputs: list[OutputSpec] = field(default_factory=list)
    route: RouteSpec | None = None
    title: str = ""
    name: str = "run"

    def to_toml(self) -> str:
        import tomli_w

        return tomli_w.dumps(to_table(self))


def _merge(base: dict, over: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def load_run_case(path: str | Path) -> list[RunCase]:
    """The variants of a run case file, each validated (one variant if none are listed)."""
    path = Path(path)
    table = read_toml(path)
    variants = table.pop("variants", [])
    if not isinstance(variants, list):
        raise CaseError(f"{path}: 'variants' must be an array of tables [[variants]]")
    specs = [from_table(VariantSpec, v, f"{path}: variants[{i}]") for i, v in enumerate(variants)]
    names = [v.name for v in specs]
    if len(set(names)) != len(names):
        raise CaseError(f"{path}: variant names must be unique; got {names}")
    cases = []
    for v in specs or [VariantSpec("run")]:
        merged = _merge(table, {k: getattr(v, k) for k in ("vehicle", "contact", "track", "irregularity", "run")
                                if getattr(v, k)})
        merged["name"] = v.name
        cases.append(from_table(RunCase, merged, f"{path} (variant {v.name!r})"))
    return cases


def vehicle_spec(case: RunCase) -> VehicleSpec:
    """The ``[vehicle]`` name and overrides as a :class:`VehicleSpec`."""
    return VehicleSpec(case.vehicle.name, case.vehicle.parameters)
