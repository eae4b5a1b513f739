"""``[vehicle]``: which vehicle set, its parameter overrides and an optional flexible body."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import CaseError

__all__ = ["BUILDERS", "FlexibleSpec", "VehicleSpec"]

#: carbody meshes vtcs can build into a modal body when the file is missing
BUILDERS = ("diamond_carbody",)


@dataclass(frozen=True)
class FlexibleSpec:
    """``[vehicle.flexible]``: a body made flexible by a Craig-Bampton ModalBody (``vtcs run`` only)."""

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
class VehicleSpec:
    """``[vehicle]``: a shipped set name or a folder (relative to the case file), overrides in SI units."""

    name: str
    parameters: dict[str, float] = field(default_factory=dict)
    flexible: FlexibleSpec | None = None
