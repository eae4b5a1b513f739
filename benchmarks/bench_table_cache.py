"""Route contact tables of the turnout passage study with a cold and a warm table cache (plain timed
script, not a test).

Builds the :class:`~vtcs.cosim.route_contact.RouteContact` of one variant of
``examples/turnout_passage/case.toml`` (default ``standard``) twice into a fresh cache folder: cold
(every section table built and written) and warm (every table read). Checks that both give the same
kernel data bit for bit, then times reading every cached file and writing the tables again. No time
stepping. Prints and writes JSON (``bench_table_cache.json``).

The cold build takes minutes: run it once, pinned to one core::

    PYTHONPATH=. taskset -c 1 python benchmarks/bench_table_cache.py [variant]
"""

import json
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from vtcs.contact.table_cache import TableCache
from vtcs.contact.table_file import load_table, save_table
from vtcs.cosim.runner import run_variants
from vtcs.cosim.runner import build_route_contact, contact_model
from vtcs.vehicle import load_vehicle

CASE = Path(__file__).parents[1] / "examples" / "turnout_passage" / "case.toml"


def table_memory(rc) -> int:
    """Bytes of the distinct buffers behind every array of a route's tables and kernel data (a view
    counts as its base array, once)."""
    bases = {}
    for t in rc.tables:
        for a in (t.y, t.yaw, t.z, t.roll, t.delta_r, t.present, t.separation, *t.values.values(),
                  *t.kernel_arrays[2:]):
            while a.base is not None:
                a = a.base
            bases[id(a)] = a.nbytes
    for a in rc.kernel_data:
        bases.setdefault(id(a), a.nbytes)
    return sum(bases.values())


def main(variant: str = "standard") -> dict:
    (case,) = [c for c in run_variants(CASE) if c.variant == variant]
    r0 = load_vehicle(case.vehicle.name).parameters.value("w1.r0")
    model = contact_model(case, r0)
    out = {"variant": variant}
    with tempfile.TemporaryDirectory() as folder:
        runs = {}
        for label in ("cold", "warm"):
            t0 = time.perf_counter()
            rc = build_route_contact(case, model, Path(folder))
            runs[label] = rc
            out[f"{label}_seconds"] = time.perf_counter() - t0
            out[f"{label}_hits"], out[f"{label}_misses"] = rc.cache_hits, rc.cache_misses
            print(label, out[f"{label}_seconds"], rc.cache_hits, rc.cache_misses, flush=True)
        cold, warm = runs["cold"], runs["warm"]
        out["identical_kernel_data"] = all(np.array_equal(a, b, equal_nan=True) and a.dtype == b.dtype
                                           for a, b in zip(cold.kernel_data, warm.kernel_data, strict=True))
        files = sorted(Path(folder).glob("*.h5"))
        out["files"] = len(files)
        out["cache_mb"] = sum(f.stat().st_size for f in files) / 1e6
        t0 = time.perf_counter()
        tables = [load_table(f) for f in files]
        out["read_all_seconds"] = time.perf_counter() - t0
        again = TableCache(Path(folder) / "again")
        t0 = time.perf_counter()
        for k, t in enumerate(tables):
            save_table(t, again.path(str(k)))
        out["write_all_seconds"] = time.perf_counter() - t0
    out.update(stations=int(warm.stations.size), tables=len(warm.tables), kernel_tables_mb=warm.nbytes / 1e6,
               route_memory_mb=table_memory(warm) / 1e6,
               peak_rss_mb=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3)
    print(json.dumps(out, indent=2))
    with open("bench_table_cache.json", "w") as fh:
        json.dump(out, fh, indent=2)
    return out


if __name__ == "__main__":
    main(*sys.argv[1:])
