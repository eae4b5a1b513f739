"""The HDF5 study file: every finished point, rewritten atomically as the study runs.

Layout (docs/results-format.md): root provenance attributes (``kind = "study"``,
``case_toml`` = the study file) plus ``input_fingerprint`` (:func:`study_fingerprint`); group ``points`` with one
row per finished point: ``key``, ``series``, ``status``, ``error`` (strings) and the
analysis outputs (``speed`` [m/s], ``frequency`` [Hz], ``mode`` for SBP studies;
``min_damping_ratio`` [-] and ``frequency`` [Hz] per speed for root-locus studies).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import CaseError

__all__ = ["read_points", "study_fingerprint", "write_points"]


def study_fingerprint(task):
    """The :class:`~vtcs.results.fingerprint.Fingerprint` that makes two points comparable: the
    analysis settings, the base overrides, the code and the content of the vehicle's files."""
    from ..results.fingerprint import fingerprint
    from ..vehicle import vehicle_files

    settings = json.dumps({"vehicle": task.vehicle, "base": task.base, "analysis": task.analysis,
                           "range": task.range_ms, "method": task.method, "tol": task.tol_ms,
                           "speeds": task.speeds_ms}, sort_keys=True)
    return fingerprint(settings, vehicle_files(task.vehicle))


def read_points(path: Path, expected) -> tuple[dict[str, dict], list[str]]:
    """Finished points of an existing study file and why they cannot be used: ``(records, [])`` when the
    file was computed from the inputs ``expected`` (a Fingerprint) describes, ``({}, reasons)`` when
    not (``({}, [])`` when there is no file)."""
    import h5py

    from ..results.fingerprint import Fingerprint

    if not path.exists():
        return {}, []
    try:
        with h5py.File(path, "r") as h5:
            changes = expected.changes(Fingerprint.from_json(h5.attrs.get("input_fingerprint", "")))
            if changes:
                return {}, changes
            g = h5["points"]
            keys = [k.decode() for k in g["key"][()]]
            records: dict[str, dict] = {}
            for i, key in enumerate(keys):
                rec = {}
                for name, ds in g.items():
                    if name in ("key", "series"):
                        continue
                    v = ds[i]
                    rec[name] = v.decode() if isinstance(v, bytes) else (v.tolist() if isinstance(v, np.ndarray)
                                                                          else v.item())
                records[key] = rec
    except (OSError, KeyError, ValueError) as err:
        raise CaseError(f"{path}: not a readable study file ({err}); move it away or choose another output "
                        f"folder") from None
    return records, []


def write_points(path: Path, records: dict[str, dict], series: dict[str, str], study_toml: str,
                 inputs, analysis: str) -> None:
    """Rewrite the study file with all finished ``records`` (atomically)."""
    import h5py

    from ..results.hdf5 import atomic_output, write_dataset, write_metadata

    keys = list(records)
    with atomic_output(path) as tmp, h5py.File(tmp, "w") as h5:
        write_metadata(h5, "study", study_toml)
        h5.attrs["input_fingerprint"] = inputs.to_json()
        h5.attrs["analysis"] = analysis
        g = h5.create_group("points")
        strings = {"key": keys, "series": [series[k] for k in keys],
                   "status": [records[k]["status"] for k in keys], "error": [records[k]["error"] for k in keys]}
        for name, vals in strings.items():
            write_dataset(g, name, np.array(vals, dtype=str), "")
        ok = [records[k] for k in keys]
        if analysis == "critical_speed":
            write_dataset(g, "speed", [r.get("speed", np.nan) for r in ok], "m/s", "smallest bifurcation point")
            write_dataset(g, "frequency", [r.get("frequency", np.nan) for r in ok], "Hz", "unstable mode")
            write_dataset(g, "mode", np.array([r.get("mode", "") for r in ok], dtype=str), "", "unstable mode")
        else:
            width = max((len(r["min_damping_ratio"]) for r in ok if "min_damping_ratio" in r), default=0)
            nan = [np.nan] * width
            write_dataset(g, "min_damping_ratio", np.array([r.get("min_damping_ratio", nan) for r in ok]),
                          "1", "least damping ratio per speed")
            write_dataset(g, "frequency", np.array([r.get("frequency", nan) for r in ok]), "Hz",
                          "frequency of the least damped mode per speed")
