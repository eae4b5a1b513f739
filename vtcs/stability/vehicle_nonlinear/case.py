"""Bifurcation case files (TOML): vehicle, contact, yaw-damper variants, brute-force and
path-following settings for ``vtcs bifurcation CASE.toml``.

Example (units in the key names; km/h and mm at this user-facing edge)::

    name = "railhunt17_s1002"
    vehicle = "railhunt17"    # a full vehicle (crh_trailer) is projected on its lateral DOFs
    drop_elements = []        # e.g. ["bump_stop"] to leave out crh_trailer's lateral bump stops

    [contact]
    model = "kp_fit"          # kp_fit | spline | conical | table_linear | online_kp_fastsim
    wheel = "S1002"           # S1002 | hollow_worn_S1002

    [[variants]]
    name = "noYD"
    yaw_damper = "none"       # none | linear | blowoff

    [[variants]]
    name = "YD12"
    yaw_damper = "blowoff"
    blowoff_force_kN = 12.0

    [brute_force]
    speed_min_kmh = 150.0
    speed_max_kmh = 600.0
    speeds = 30
    amplitudes_mm = [8.0, 0.5]
    integrator = "auto"       # auto (compiled DOP853) | scipy (solve_ivp, for checks) | compiled

    [path_following]
    speed_min_kmh = 100.0
    speed_max_kmh = 650.0
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ...errors import CaseError
from ...schema import check_gauge_mm, from_table, inclination_ratio, to_table
from ..brute_force.compiled import INTEGRATORS

__all__ = ["BifurcationCase", "BruteForceSpec", "ContactSpec", "PathFollowingSpec", "VariantSpec",
           "load_bifurcation_case"]

CONTACT_MODELS = ("kp_fit", "spline", "conical", "table_linear", "online_kp_fastsim")
WHEELS = ("S1002", "hollow_worn_S1002")
YAW_DAMPERS = ("none", "linear", "blowoff")
SWEEPS = ("independent", "down", "up")
STARTS = ("hopf", "brute_force", "both")


def _choice(where: str, key: str, value: str, options) -> None:
    if value not in options:
        from track.parameters import did_you_mean

        raise CaseError(f"{where}.{key} = {value!r}: expected one of {', '.join(options)}"
                        + did_you_mean(value, options))


def _positive(where: str, **values) -> None:
    for key, v in values.items():
        if not v > 0:
            raise CaseError(f"{where}.{key} = {v!r}: expected > 0")


@dataclass(frozen=True)
class ContactSpec:
    """Wheel-rail contact of every wheelset (rail 60E1; profiles from :mod:`vtcs.contact`).

    Lengths in mm and the inclination as ``'a:b'``, as in ``vtcs run`` cases; the SI values are
    the properties ``gauge``, ``flange_back``, ``r0``, ``half_contact_spacing`` [m] and
    ``inclination_value``.
    """

    model: str = "kp_fit"
    wheel: str = "S1002"
    rail: str = "60E1"
    inclination: str = "1:40"
    gauge_mm: float = 1435.0
    flange_back_mm: float = 1360.0
    r0_mm: float = 430.0
    mu: float = 0.4
    conicity: float = 0.188
    half_contact_spacing_mm: float = 746.5

    def validate(self, where: str) -> None:
        _choice(where, "model", self.model, CONTACT_MODELS)
        _choice(where, "wheel", self.wheel, WHEELS)
        inclination_ratio(self.inclination, f"{where}.inclination")
        _positive(where, gauge_mm=self.gauge_mm, r0_mm=self.r0_mm, mu=self.mu, conicity=self.conicity,
                  flange_back_mm=self.flange_back_mm, half_contact_spacing_mm=self.half_contact_spacing_mm)
        check_gauge_mm(self.gauge_mm, f"{where}.gauge_mm")
        if not 200 < self.r0_mm < 1000:
            raise CaseError(f"{where}.r0_mm = {self.r0_mm}: expected a wheel radius in mm (e.g. 430)")

    @property
    def inclination_value(self) -> float:
        """Rail inclination as a number (1/40 for ``'1:40'``)."""
        return inclination_ratio(self.inclination, "contact.inclination")

    @property
    def gauge(self) -> float:
        """Track gauge [m]."""
        return self.gauge_mm * 1e-3

    @property
    def flange_back(self) -> float:
        """Flange-back distance [m]."""
        return self.flange_back_mm * 1e-3

    @property
    def r0(self) -> float:
        """Nominal rolling radius [m]."""
        return self.r0_mm * 1e-3

    @property
    def half_contact_spacing(self) -> float:
        """Half the lateral distance between the contact points [m] (conical model)."""
        return self.half_contact_spacing_mm * 1e-3


@dataclass(frozen=True)
class VariantSpec:
    """A yaw-damper configuration: removed, linear (the vehicle's), or with a blow-off valve."""

    name: str
    yaw_damper: str = "linear"
    blowoff_force_kN: float = 0.0
    damper_prefix: str = "yaw_damper"

    def validate(self, where: str) -> None:
        from ...schema import check_file_name

        check_file_name(f"{where}.name", self.name)
        _choice(where, "yaw_damper", self.yaw_damper, YAW_DAMPERS)
        if self.yaw_damper == "blowoff":
            _positive(where, blowoff_force_kN=self.blowoff_force_kN)
        elif self.blowoff_force_kN:
            raise CaseError(f"{where}.blowoff_force_kN = {self.blowoff_force_kN!r} is only used with "
                            f"yaw_damper = 'blowoff' (have {self.yaw_damper!r})")


@dataclass(frozen=True)
class BruteForceSpec:
    """Runs after a single lateral span (paper 003) at ``speeds`` speeds, per amplitude, and
    sweeps down (from the largest amplitude) / up (from the smallest) carrying the state;
    ``integrator`` chooses the integrator implementation (:class:`~vtcs.stability.brute_force.
    AttractorSettings`), not the method, so it is not part of :meth:`BifurcationCase.inputs`."""

    speed_min_kmh: float
    speed_max_kmh: float
    speeds: int = 30
    amplitudes_mm: list[float] = field(default_factory=lambda: [8.0, 0.5])
    wavelength_m: float = 10.0
    sweeps: list[str] = field(default_factory=lambda: list(SWEEPS))
    max_time_s: float = 60.0
    period_guess_s: float = 0.2
    integrator: str = "auto"

    def validate(self, where: str) -> None:
        _positive(where, speed_min_kmh=self.speed_min_kmh, speeds=self.speeds, wavelength_m=self.wavelength_m,
                  max_time_s=self.max_time_s, period_guess_s=self.period_guess_s)
        if not self.speed_max_kmh > self.speed_min_kmh:
            raise CaseError(f"{where}: speed_max_kmh = {self.speed_max_kmh} must exceed speed_min_kmh = "
                            f"{self.speed_min_kmh}")
        if not self.amplitudes_mm or any(not (0 < abs(a) < 50) for a in self.amplitudes_mm):
            raise CaseError(f"{where}.amplitudes_mm = {self.amplitudes_mm}: expected values 0 < |a| < 50 mm")
        for k, s in enumerate(self.sweeps):
            _choice(where, f"sweeps[{k}]", s, SWEEPS)
        _choice(where, "integrator", self.integrator, INTEGRATORS)


@dataclass(frozen=True)
class PathFollowingSpec:
    """Hunting branches from the Hopf point and/or through the fastest periodic brute-force cycle."""

    speed_min_kmh: float
    speed_max_kmh: float
    start: str = "both"
    max_points: int = 60
    max_step_kmh: float = 7.2

    def validate(self, where: str) -> None:
        _choice(where, "start", self.start, STARTS)
        _positive(where, speed_min_kmh=self.speed_min_kmh, max_points=self.max_points,
                  max_step_kmh=self.max_step_kmh)
        if not self.speed_max_kmh > self.speed_min_kmh:
            raise CaseError(f"{where}: speed_max_kmh = {self.speed_max_kmh} must exceed speed_min_kmh = "
                            f"{self.speed_min_kmh}")


@dataclass(frozen=True)
class BifurcationCase:
    """A validated bifurcation case; ``to_toml`` round-trips."""

    name: str
    variants: list[VariantSpec]
    vehicle: str = "railhunt17"
    drop_elements: list[str] = field(default_factory=list)
    contact: ContactSpec = field(default_factory=ContactSpec)
    brute_force: BruteForceSpec | None = None
    path_following: PathFollowingSpec | None = None

    def validate(self, where: str) -> None:
        if not self.variants:
            raise CaseError(f"{where}: no [[variants]]")
        names = [v.name for v in self.variants]
        if len(set(names)) != len(names):
            raise CaseError(f"{where}: variant names repeat: {names}")
        if self.brute_force is None and self.path_following is None:
            raise CaseError(f"{where}: nothing to do; add [brute_force] and/or [path_following]")
        if self.path_following is not None and self.contact.model in ("table_linear", "online_kp_fastsim"):
            from .model import require_smooth_contact

            require_smooth_contact(self.contact.model)
        if self.path_following and self.path_following.start == "brute_force" and self.brute_force is None:
            raise CaseError(f"{where}.path_following.start = 'brute_force' needs a [brute_force] table")

    def to_toml(self) -> str:
        import tomli_w

        return tomli_w.dumps(to_table(self))

    def inputs(self, variant: VariantSpec):
        """The :class:`~vtcs.results.fingerprint.Fingerprint` that makes stored runs of ``variant``
        reusable: vehicle (its files' content), contact, variant, brute force, and the code."""
        import json

        from ...results.fingerprint import fingerprint
        from ...vehicle import vehicle_files

        bf = to_table(self.brute_force) if self.brute_force else None
        if bf:
            bf.pop("integrator")      # same method and tolerances: runs of either integrator are reusable
        table = {"vehicle": self.vehicle, "contact": to_table(self.contact), "variant": to_table(variant),
                 "brute_force": bf}
        if self.drop_elements:
            table["drop"] = self.drop_elements
        return fingerprint(json.dumps(table, sort_keys=True), vehicle_files(self.vehicle))


def load_bifurcation_case(path: str | Path) -> BifurcationCase:
    """Load and validate a bifurcation case file (errors name the file and the key, with
    did-you-mean suggestions for misspelt keys and choices)."""
    from ...case import read_toml

    path = Path(path)
    return from_table(BifurcationCase, read_toml(path), str(path))
