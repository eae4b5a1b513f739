"""``[track]`` and ``[irregularity]``: the slab track under the run and its vertical/lateral
irregularity (``vtcs run``; the stability analyses assume an ideal rigid track)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import CaseError
from ..schema import check_range

__all__ = ["IrregularitySpec", "TrackSpec"]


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
