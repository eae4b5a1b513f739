"""Fuzzed input files: mutants of every shipped input kind through their loaders.

Each mutant deletes or renames a key, or replaces a value by NaN, inf, zero, a negative, 1e300,
a string, a list, a table or a bool, or truncates the file or writes bytes that are not text.
Every mutant must either load or be refused with a user error (the exception types the CLI
reports as "error: ..." with exit 2: ValueError, OSError, KeyError, LookupError); anything
else is an internal error, a bug. A NaN or inf put in place of a number must be refused.
Seeded (``derandomize``), bounded per mutant (``deadline``) and in count; issue 19 asks for >= 1000
mutants per kind (``VTCS_FUZZ_EXAMPLES``, default 1000).
"""

from __future__ import annotations

import math
import os
import shutil
import tomllib
from pathlib import Path

import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = int(os.environ.get("VTCS_FUZZ_EXAMPLES", "1000"))
USER_ERRORS = (ValueError, OSError, KeyError, LookupError)
NUMBERS_OUT = (math.nan, math.inf, -math.inf)


def _load_run(path):
    from vtcs.cosim.runner import run_variants

    return run_variants(path)


def _load_case(path):
    from vtcs.cases import load_case

    return load_case(path).variants_resolved()


def _load_track(path):
    import track

    return track.SlabTrack.from_toml(str(path), n_slabs=4)


def _vehicle_loader(name, which):
    def load(path):
        import vtcs
        from vtcs.vehicle import vehicle_folder

        folder = path.parent / f"{name}_mutant"
        shutil.rmtree(folder, ignore_errors=True)
        shutil.copytree(vehicle_folder(name), folder)
        shutil.copy(path, folder / which)
        return vtcs.load_vehicle(folder)
    return load


KINDS = {
    "run case (diamond)": (REPO / "examples/diamond_mode/case.toml", _load_run),
    "run case (turnouts)": (REPO / "examples/turnout_passage/case.toml", _load_run),
    "stability case": (REPO / "examples/hunting_railhunt/case.toml", _load_case),
    "study": (REPO / "examples/hunting_railhunt/study.toml", _load_case),
    "bifurcation case": (REPO / "examples/bifurcation/cases/railhunt17_s1002_full.toml", _load_case),
    "vehicle parameters": (REPO / "vtcs/data/vehicles/railhunt17/parameters.toml",
                           _vehicle_loader("railhunt17", "parameters.toml")),
    "vehicle topology": (REPO / "vtcs/data/vehicles/crh_trailer/topology.toml",
                         _vehicle_loader("crh_trailer", "topology.toml")),
    "track parameters": (REPO / "track/data/crts2.toml", _load_track),
}


def _leaves(table, path=()):
    """Every (path, value) in a TOML table, lists included."""
    items = table.items() if isinstance(table, dict) else enumerate(table)
    for k, v in items:
        yield path + (k,), v
        if isinstance(v, (dict, list)):
            yield from _leaves(v, path + (k,))


def _set(table, path, value):
    for k in path[:-1]:
        table = table[k]
    if value is _DELETE:
        del table[path[-1]]
    elif value is _RENAME:
        table[f"{path[-1]}x"] = table.pop(path[-1])
    else:
        table[path[-1]] = value


_DELETE, _RENAME = object(), object()
REPLACEMENTS = [_DELETE, _RENAME, math.nan, math.inf, -math.inf, 0, 0.0, -1.0, 1e300, -1e300, "abc", "", [1],
                [], {}, True, "1/0", 42]


@st.composite
def mutants(draw, text: str):
    """``(kind of mutation, bytes of the mutated file, replaced a number by nan/inf)``."""
    how = draw(st.sampled_from(["value", "value", "value", "truncate", "binary"]))
    if how == "truncate":
        cut = draw(st.integers(0, len(text) - 1))
        return "truncated", text[:cut].encode(), False
    if how == "binary":
        return "binary", draw(st.binary(min_size=1, max_size=64)) + b"\xff\xfe\x00", False
    table = tomllib.loads(text)
    leaves = list(_leaves(table))
    path, old = draw(st.sampled_from(leaves))
    new = draw(st.sampled_from(REPLACEMENTS))
    if isinstance(path[-1], int) and new in (_DELETE, _RENAME):
        new = math.nan
    _set(table, path, new)
    non_finite = isinstance(old, (int, float)) and not isinstance(old, bool) and isinstance(new, float) \
        and not math.isfinite(new)
    try:
        body = tomli_w.dumps(table).encode()
    except (TypeError, ValueError):       # e.g. a table put inside an array of numbers
        return "unwritable", text.encode(), False
    return f"{'/'.join(map(str, path))} = {new!r}", body, non_finite


@pytest.mark.slow
@pytest.mark.parametrize("kind", list(KINDS))
def test_mutated_input_is_loaded_or_refused_with_a_user_error(kind, tmp_path_factory):
    source, load = KINDS[kind]
    text = source.read_text()
    folder = tmp_path_factory.mktemp("fuzz")
    # relative names inside the case (a vehicle folder next to it) resolve as for the shipped file
    for sibling in source.parent.iterdir():
        if sibling.is_dir() and not (folder / sibling.name).exists():
            shutil.copytree(sibling, folder / sibling.name)
    seen = {"loaded": 0, "refused": 0}

    @settings(max_examples=EXAMPLES, derandomize=True, deadline=10_000, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(mutants(text))
    def check(mutant):
        what, body, non_finite = mutant
        path = folder / source.name
        path.write_bytes(body)
        try:
            load(path)
        except USER_ERRORS as err:
            assert str(err), f"{kind}: {what}: refused with an empty message"
            seen["refused"] += 1
        except Exception as err:     # noqa: BLE001 - that is what is being looked for
            raise AssertionError(f"{kind}: {what}: internal error {type(err).__name__}: {err}") from err
        else:
            assert not non_finite, f"{kind}: {what}: a non-finite number was accepted"
            seen["loaded"] += 1

    check()
    assert seen["refused"] > 0 and seen["loaded"] > 0, seen
