"""Running the stability analyses a case file asks for, with files written."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..cases.analyses import KMH
from .critical_speed import CriticalSpeed, critical_speed
from .root_locus import RootLocus, root_locus

__all__ = ["StabilityResult", "run_stability"]


@dataclass(frozen=True)
class StabilityResult:
    """What :func:`run_stability` computed and where it wrote it."""

    root_locus: RootLocus | None
    critical_speed: CriticalSpeed | None
    files: tuple[Path, ...]


def run_stability(case, out_dir: str | Path) -> StabilityResult:
    """Root locus and/or SBP of the vehicle of ``case`` (a resolved :class:`~vtcs.cases.Case`);
    ``stability.h5`` and plots in ``out_dir``."""
    import h5py

    from ..results.hdf5 import atomic_output, write_critical_speed, write_metadata, write_root_locus

    out_dir = Path(out_dir)
    vehicle = case.build_vehicle()
    locus = sbp = None
    if case.root_locus is not None:
        locus = root_locus(vehicle, case.root_locus.speeds())
    if case.critical_speed is not None:
        spec = case.critical_speed
        sbp = critical_speed(vehicle, spec.range_ms, spec.method, tol=spec.tol_kmh * KMH)
    files = [out_dir / "stability.h5"]
    with atomic_output(files[0]) as tmp, h5py.File(tmp, "w") as h5:
        write_metadata(h5, "stability", case.to_toml())
        if locus is not None:
            write_root_locus(h5, locus)
        if sbp is not None:
            write_critical_speed(h5, sbp)
    if locus is not None:
        files.append(out_dir / "root_locus.png")
        locus.plot(files[-1], case.root_locus.max_frequency_hz)
    return StabilityResult(locus, sbp, tuple(files))
