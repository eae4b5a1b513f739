"""``vtcs run`` resumes: a variant whose file is a complete run of the same case by the same code is
reused; a changed case, an unfinished file or ``--rerun`` runs it again."""

import h5py
import numpy as np
import pytest

from vtcs.cosim.runner import run_case_file
from vtcs.results import read_attrs

VARIANTS = """
[[variants]]
name = "standard"

[[variants]]
name = "worn"
contact = { wheel = "hollow_worn" }
"""


@pytest.mark.slow
def test_complete_variants_are_reused_and_changed_or_unfinished_ones_rerun(tmp_path, capsys, rigid_car_case):
    CASE = rigid_car_case("rigid car, plain line, two variants, short", rigid_car_case.run(40.0) + VARIANTS)
    case = tmp_path / "case.toml"
    case.write_text(CASE)
    out = tmp_path / "out"
    first = run_case_file(case, out)
    stamp = {r.case.variant: h5py.File(r.path, "r").attrs["created"] for r in first}
    capsys.readouterr()

    again = run_case_file(case, out)                     # nothing changed: both reused, report rebuilt
    assert "standard" in capsys.readouterr().err
    assert {r.case.variant: h5py.File(r.path, "r").attrs["created"] for r in again} == stamp
    assert [r.conicity_3mm for r in again] == [r.conicity_3mm for r in first]
    assert (out / "summary.json").is_file()
    from vtcs.study import StudyResult

    table = StudyResult.open(out / "runs.h5").table()      # the variants in the study layer's store
    assert sorted(table["variant"]) == ["standard", "worn"] and set(table["origin"]) == {"reused"}
    assert set(table["status"]) == {"complete"} and np.all(table["wall_s"] > 0)
    assert sorted(table["equivalent_conicity_3mm"]) == sorted(r.conicity_3mm for r in first)
    import json

    summary = json.loads((out / "summary.json").read_text())        # issue 16: units for every number
    assert set(summary["units"]) == {k for v in summary["variants"] for k in v}
    assert summary["units"]["floor_rms_vertical"] == "m/s^2" and summary["units"]["speed_kmh"] == "km/h"

    with h5py.File(out / "worn.h5", "r+") as h5:         # an interrupted file is run again
        h5.attrs["status"] = "interrupted"
    case.write_text(CASE.replace('name = "standard"', 'name = "standard"\nrun = { speed_kmh = 250.0 }'))
    third = {r.case.variant: r for r in run_case_file(case, out, progress=False)}
    files = {n: read_attrs(r.path) for n, r in third.items()}
    assert all(f["status"] == "complete" and f["created"] >= stamp[n] for n, f in files.items())
    assert "speed_kmh = 250.0" in files["standard"]["case_toml"]      # changed case: run again
    assert files["worn"]["status"] == "complete"                      # unfinished file: run again

    reused = run_case_file(case, out, progress=False)
    assert all(read_attrs(r.path)["created"] == files[r.case.variant]["created"] for r in reused)
    mtimes = {r.case.variant: r.path.stat().st_mtime_ns for r in reused}
    rerun = run_case_file(case, out, progress=False, rerun=True)
    assert all(r.result.status == "complete" and r.path.stat().st_mtime_ns > mtimes[r.case.variant] for r in rerun)
    assert [r.result.time.size for r in rerun] == [r.result.time.size for r in reused]


@pytest.mark.slow
def test_a_result_is_not_reused_after_a_file_it_read_changed(tmp_path, capsys, rigid_car_case):
    # issue 19: the reuse key was the vehicle's name; a user's vehicle folder edited in place (carbody
    # mass 28 -> 80 t) must run again, and the log must say which file changed
    import shutil

    from vtcs.vehicle import vehicle_folder

    car = tmp_path / "my_trailer"
    shutil.copytree(vehicle_folder("crh_trailer"), car)
    case = tmp_path / "case.toml"
    case.write_text(rigid_car_case("stale probe", rigid_car_case.run(30.0)).replace('name = "crh_trailer"', f'name = "{car}"'))
    out = tmp_path / "out"
    first = run_case_file(case, out, progress=False)[0]
    created = read_attrs(first.path)["created"]
    assert read_attrs(first.path)["input_fingerprint"]

    params = car / "parameters.toml"
    text = params.read_text()
    head, tail = text.split('[parameters."c.mass"]', 1)
    old = tail.split("value = ", 1)[1].split("\n", 1)[0]
    params.write_text(head + '[parameters."c.mass"]' + tail.replace(f"value = {old}", "value = 80000.0", 1))
    capsys.readouterr()
    second = run_case_file(case, out)[0]
    err = capsys.readouterr().err
    assert "not reused: the vehicle parameters.toml changed" in err and str(params) in err
    assert read_attrs(second.path)["created"] >= created
    assert second.result.attrs["input_fingerprint"] != first.result.attrs["input_fingerprint"]

    capsys.readouterr()
    third = run_case_file(case, out)[0]                       # unchanged since: reused
    assert "is a complete run of this case; reused" in capsys.readouterr().err
    assert read_attrs(third.path)["created"] == read_attrs(second.path)["created"]


def test_the_fingerprint_names_each_changed_input(tmp_path):
    from vtcs.results.fingerprint import MISSING, Fingerprint, fingerprint

    f = tmp_path / "irr.csv"
    f.write_text("s [m],vertical [mm]\n0,0\n1,1\n")
    a = fingerprint("case = 1", {"irregularity file": f, "modal body": tmp_path / "none.h5"})
    assert a.parts["modal body"] == MISSING
    assert Fingerprint.from_json(a.to_json()) == a and a.changes(Fingerprint.from_json(a.to_json())) == []
    f.write_text("s [m],vertical [mm]\n0,0\n1,2\n")
    b = fingerprint("case = 2", {"irregularity file": f})
    assert b.changes(a) == ["the case settings changed", f"the irregularity file changed ({f})",
                            f"the modal body is no longer an input ({tmp_path / 'none.h5'})"]
    assert b.digest != a.digest
    for junk in ("", "{}", "[1]", '{"parts": {"case": 3}}', b"\x80\x04pickle"):
        assert Fingerprint.from_json(junk) is None
    assert a.changes(None) == ["the stored result records no input fingerprint"]


def test_every_passage_report_key_has_a_unit():
    from vtcs.cosim.summary_units import summary_units

    keys = ["floor_peak_vertical", "floor_peak_lateral_band", "wheelset1_left_Q_min", "wheelset1_right_Y_max_abs",
            "route_tables_mb", "route_build_seconds", "route_table_cache_hits", "sperling_vertical"]
    units = summary_units({"variants": [dict.fromkeys(keys, 0.0)]})
    assert [units[k] for k in keys] == ["m/s^2", "m/s^2", "N", "N", "MB", "s", "1", "1"]
    with pytest.raises(KeyError, match="no unit rule"):
        summary_units({"variants": [{"mystery": 1.0}]})
