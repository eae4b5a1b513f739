"""``DIR/runs.h5``: the variants of a ``vtcs run`` in the study layer's result store
(:mod:`vtcs.study.store`): one row per variant with its status, message, wall time, origin
(written, resumed, reused), vtcs version and git revision, and every number of its summary with
its unit. The same file layout as a study, so the same tools read both (``vtcs compare``,
``StudyResult.open``, h5py, MATLAB)."""

from __future__ import annotations

import json
from pathlib import Path

__all__ = ["write_runs_store"]


def write_runs_store(runs, summary: dict, path: Path, case) -> Path:
    """Write the store of ``runs`` (:class:`~vtcs.cosim.runner.VariantRun`) with the numbers of
    ``summary`` (the report's, one dict per variant); ``case`` is the base case (its fingerprint
    and text go into the file)."""
    from .._version import __version__
    from ..cases.inputs import case_fingerprint
    from ..results.hdf5 import git_describe
    from ..study.store import write_points

    numbers = {v["variant"]: v for v in summary["variants"]}
    records, units = {}, {"wall_s": ("s", "wall time of this command on the variant")}
    for r in runs:
        key = json.dumps({"variant": r.case.variant, "series": "", "values": []})
        rec = {"status": r.result.status, "error": r.result.message, "origin": r.origin, "wall_s": r.wall_s,
               "version": __version__, "revision": git_describe(), "file": r.path.name}
        for k, v in numbers.get(r.case.variant, {}).items():
            if k != "variant" and isinstance(v, (int, float, str)) and not isinstance(v, bool):
                rec[k] = v
        records[key] = rec
    for k, unit in summary.get("units", {}).items():
        units[k] = (unit, "")
    inputs = case_fingerprint(case, path.parent)
    write_points(path, records, case.to_toml(), inputs, inputs, "run", units)
    return path
