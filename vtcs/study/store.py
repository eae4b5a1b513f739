"""The HDF5 study file: every finished point, rewritten atomically as the study runs, and its
journal: each point appended and flushed to disk the moment it finishes (:class:`Journal`), so a
killed study computes no finished point again.

Layout (docs/results-format.md): root provenance attributes (``kind = "study"``,
``case_toml`` = the study file) plus ``input_fingerprint`` (:func:`study_fingerprint`); group ``points`` with one
row per finished point: ``key``, ``series``, ``status``, ``error`` (strings) and the
analysis outputs (``speed`` [m/s], ``frequency`` [Hz], ``mode`` for SBP studies;
``min_damping_ratio`` [-] and ``frequency`` [Hz] per speed for root-locus studies).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ..errors import CaseError

__all__ = ["Journal", "read_points", "study_fingerprint", "write_points"]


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


class Journal:
    """``study.h5.journal``: one JSON line per finished point (``inputs`` digest, ``key``, ``record``),
    appended and fsynced as each point finishes; folded into ``study.h5`` when it is rewritten.

    Lines of other inputs, and a last line torn by a kill, are skipped when read.
    """

    def __init__(self, study_path: Path, inputs):
        self.path = Path(study_path).with_name(Path(study_path).name + ".journal")
        self.digest = inputs.digest

    def read(self) -> dict[str, dict]:
        """Points journaled under the same inputs."""
        out: dict[str, dict] = {}
        if not self.path.is_file():
            return out
        foreign = 0
        for line in self.path.read_text(errors="replace").splitlines():
            try:
                row = json.loads(line)
            except ValueError:
                continue      # a line torn by a kill mid-write
            if isinstance(row, dict) and row.get("inputs") == self.digest and isinstance(row.get("record"), dict):
                out[str(row.get("key"))] = row["record"]
            else:
                foreign += 1
        if foreign:           # points of other inputs: kept beside, never mixed in
            from track.atomic import set_aside

            set_aside(self.path)
        return out

    def append(self, key: str, record: dict) -> None:
        """Record one finished point on disk now."""
        line = json.dumps({"inputs": self.digest, "key": key, "record": record}, default=_plain) + "\n"
        with open(self.path, "a") as fh:
            fh.write(line)
            fh.flush()
            os.fsync(fh.fileno())

    def clear(self) -> None:
        """Forget the journal (its points are in ``study.h5`` now)."""
        self.path.unlink(missing_ok=True)


def _plain(v):
    """numpy scalars and arrays as JSON numbers and lists."""
    return v.tolist() if isinstance(v, (np.ndarray, np.generic)) else str(v)
